#!/bin/sh
# tests/header-functions.sh — print, sorted, the functions a C header declares (the ABI of
# libimpcontact is the list this prints for include/impcontact.h).
#
# Usage: header-functions.sh [--api] HEADER
#   --api  only the declarations that carry IC_API (the exported ones)
# A declaration is a line starting at column 0 with a type and then NAME( ; comments,
# preprocessor lines, typedefs of function pointers and continuation lines do not count.
api=no
[ "${1-}" = --api ] && { api=yes; shift; }
[ $# = 1 ] && [ -r "$1" ] || { echo "usage: $0 [--api] HEADER" >&2; exit 2; }
if [ $api = yes ]; then
  sed -n 's/^IC_API [A-Za-z][^(]*[ *]\(ic_[a-z0-9_]*\)(.*/\1/p' "$1"
else
  sed -n 's/^[A-Za-z][^(]*[ *]\(ic_[a-z0-9_]*\)(.*/\1/p' "$1"
fi | LC_ALL=C sort -u
