#!/bin/sh
# tests/version.sh - one version everywhere: IC_VERSION_* in impcontact.h (the source),
# configure's PACKAGE_VERSION, ic_version() through `impcontact --version`, the top entry
# of NEWS and of debian/changelog, and CITATION.cff's version.  TAP output.
#
# Environment: IMPCONTACT    the command-line tool (default ../src/impcontact)
#              TOP_BUILDDIR  the configured build directory (default: .)
#              srcdir        the top of the source tree (default: this script's ..)
: "${IMPCONTACT:=../src/impcontact}"
: "${TOP_BUILDDIR:=.}"
: "${srcdir:=$(dirname "$0")/..}"
header=$srcdir/include/impcontact.h

n=0; failed=0
ok() { n=$((n+1)); if [ "$1" = 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; failed=$((failed+1)); fi; }
skip() { n=$((n+1)); echo "ok $n - $1 # SKIP $2"; }

hv() { sed -n "s/^#define IC_VERSION_$1 \([0-9]*\).*/\1/p" "$header"; }
v=$(hv MAJOR).$(hv MINOR).$(hv PATCH)
case $v in [0-9]*.[0-9]*.[0-9]*) r=0 ;; *) r=1 ;; esac
ok $r "impcontact.h: IC_VERSION_MAJOR.MINOR.PATCH = $v"

got=$(sed -n 's/^PACKAGE_VERSION = //p' "$TOP_BUILDDIR/Makefile" 2>/dev/null)
[ "$got" = "$v" ]; ok $? "configure's PACKAGE_VERSION = $v (got '$got'; if not, rerun autoreconf)"

got=$("$IMPCONTACT" --version 2>&1)
[ "$got" = "impcontact $v" ]; ok $? "impcontact --version prints 'impcontact $v' (got '$got')"

got=$(sed -n 's/^\* Version \([0-9.]*\).*/\1/p' "$srcdir/NEWS" | sed -n 1p)
[ "$got" = "$v" ]; ok $? "the top entry of NEWS is Version $v (got '$got')"

if [ -f "$srcdir/debian/changelog" ]; then
  got=$(sed -n '1s/^impcontact (\([^)]*\)).*/\1/p' "$srcdir/debian/changelog")
  [ "$got" = "$v" ]; ok $? "debian/changelog's top entry is $v (got '$got')"
else
  skip "debian/changelog's top entry is $v" "no debian/ directory"
fi

if [ -f "$srcdir/CITATION.cff" ]; then
  got=$(sed -n 's/^version: *//p' "$srcdir/CITATION.cff")
  [ "$got" = "$v" ]; ok $? "CITATION.cff's version is $v (got '$got')"
else
  ok 1 "CITATION.cff exists"
fi

echo "1..$n"
[ "$failed" = 0 ]
