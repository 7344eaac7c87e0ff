#!/bin/sh
# quickstart.sh — install the build dependencies (Debian 12, as root), build, and solve the
# built-in default scene.  Used by the README's first quick-start command and by .ci/run.
set -eu
cd "$(dirname "$0")"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends \
  build-essential autoconf automake libtool pkg-config \
  libsundials-dev libsuitesparse-dev libgsl-dev gnuplot-nox mandoc >/dev/null
autoreconf -fi
./configure --quiet
make -j"$(nproc)"
./src/impcontact
