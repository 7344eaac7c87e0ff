#!/bin/sh
# tests/python.sh — the Python package's pytest suite (python/tests) against the freshly built
# extension and library: PYTHONPATH is the build's python/ (all-local links the extension
# there), whose extension finds the build's libimpcontact by its run path.  TAP output, one
# line per pytest test; the whole suite skips where configure left the package out
# (--enable-python=auto without Python's headers or NumPy) or pytest is missing.
#
# Environment: TOP_BUILDDIR, srcdir, IMPCONTACT (as make check sets them), PYTHON and
# PYTHON_EXT_SUFFIX (configure's).
: "${TOP_BUILDDIR:=.}"
: "${srcdir:=$(dirname "$0")/..}"
ext=$TOP_BUILDDIR/python/impcontact/_impcontact${PYTHON_EXT_SUFFIX:-.so}
if [ -z "${PYTHON:-}" ] || [ ! -e "$ext" ]; then
  echo "1..0 # SKIP the Python package is not built (configure: --enable-python, Python's headers and NumPy)"
  exit 0
fi
if [ -n "${IC_SAN_CFLAGS:-}" ]; then
  # the interpreter is not built with ASan, whose runtime must come first in a process
  echo "1..0 # SKIP built with --enable-sanitizers: python3 cannot load an ASan extension"
  exit 0
fi
if ! "$PYTHON" -c 'import pytest' > /dev/null 2>&1; then
  echo "1..0 # SKIP $PYTHON has no pytest (Debian: python3-pytest)"
  exit 0
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/ic-python.XXXXXX") || { echo "Bail out! mktemp failed"; exit 99; }
trap 'rm -rf "$tmp"' EXIT
PYTHONPATH=$(cd "$TOP_BUILDDIR/python" && pwd)${PYTHONPATH:+:$PYTHONPATH}
LD_LIBRARY_PATH=$(cd "$TOP_BUILDDIR" && pwd)/.libs${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
MPLBACKEND=Agg
PYTHONDONTWRITEBYTECODE=1
export PYTHONPATH LD_LIBRARY_PATH MPLBACKEND PYTHONDONTWRITEBYTECODE srcdir IMPCONTACT
# -p no:cacheprovider: nothing written into the (possibly read-only) source tree
(cd "$tmp" && "$PYTHON" -m pytest -p no:cacheprovider -rA -q --tb=short "$srcdir/python/tests") > "$tmp/log" 2>&1
rc=$?
awk -v rc="$rc" '
  { sub(/[^ ]*python\/tests\//, "python/tests/") }
  /^PASSED / { n++; sub(/^PASSED /, ""); print "ok " n " - " $0; next }
  /^(FAILED|ERROR) / { n++; t = $1; sub(/^(FAILED|ERROR) /, ""); print "not ok " n " - " $0 " (" t ")"; bad++; next }
  /^SKIPPED / { n++; sub(/^SKIPPED \[[0-9]+\] /, ""); print "ok " n " - " $0 " # SKIP"; next }
  END { if (rc != 0 && !bad) { n++; print "not ok " n " - pytest exited with status " rc }
        print "1.." n }' "$tmp/log"
[ $rc = 0 ] || sed 's/^/# /' "$tmp/log"
exit 0
