#!/bin/sh
# quickstart.sh — install the build dependencies (Debian 12 or 13, as root), build, and solve the
# built-in default scene, with the program and (python3-dev, python3-numpy: the Python package)
# from Python.  Used by the README's first quick-start command and by .ci/run.
set -eu
cd "$(dirname "$0")"
export DEBIAN_FRONTEND=noninteractive
# Tested on Debian 12 (SUNDIALS 6.4, SuiteSparse 5.12) and 13 (SUNDIALS 7.1, SuiteSparse 7.10);
# elsewhere the same packages may exist, so carry on after saying so.
if [ -r /etc/os-release ]; then
  os=$(. /etc/os-release && echo "${ID:-}:${VERSION_ID:-}:${PRETTY_NAME:-}")
  case $os in
    debian:12:*|debian:13:*) ;;
    *) echo "quickstart.sh: tested on Debian 12 and 13, this is ${os##*:}; trying anyway" >&2 ;;
  esac
fi
apt-get update -qq
# libblas-dev and liblapack-dev (Debian's reference BLAS and LAPACK) before libsundials-dev:
# they satisfy the "libopenblas-dev | libblas-dev" of the PETSc, hypre and SuperLU development
# packages that libsundials-dev pulls in, which would otherwise install OpenBLAS and make it
# libblas.so.3 for every program on the machine.  Loading OpenBLAS costs each process some
# 4 ms of CPU (its relocations and thread pool), more than a solve, and a runtime install of
# the packages gets the reference BLAS anyway.  With OpenBLAS selected the library still runs
# UMFPACK's BLAS at one thread per solve (README, "MPI and the BLAS").
apt-get install -y -qq --no-install-recommends \
  build-essential autoconf automake libtool pkg-config libblas-dev liblapack-dev \
  libsundials-dev libsuitesparse-dev libgsl-dev libfftw3-dev gnuplot-nox mandoc \
  python3-dev python3-numpy python3-pytest >/dev/null
# A SUNDIALS built with MPI (Debian's) needs the MPI compile flags once its headers include
# <mpi.h> (SUNDIALS 7, Debian 13): configure takes them from the MPI development package's
# pkg-config module.  libsundials-dev pulls that package in today; do not rely on it.
if grep -q '^#define SUNDIALS_MPI_ENABLED 1' /usr/include/sundials/sundials_config.h 2>/dev/null; then
  apt-get install -y -qq --no-install-recommends mpi-default-dev >/dev/null
fi
autoreconf -fi
./configure --quiet
make -j"$(nproc)"
./src/impcontact
# The Python package, built where configure found Python's headers and NumPy: from the top of
# the build tree `import impcontact` finds it (make links impcontact -> python/impcontact here).
if [ -d impcontact ] && [ -x /usr/bin/python3 ]; then
  /usr/bin/python3 -c 'import impcontact; print("python3: impcontact.solve().a0 =", impcontact.solve().a0, "m")'
fi
