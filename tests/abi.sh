#!/bin/sh
# tests/abi.sh - the shared library's ABI is exactly the public header: every function
# declared in impcontact.h carries IC_API, `nm -D` of the built libimpcontact.so lists those
# functions and nothing else, the SONAME is libimpcontact.so.0, debian/libimpcontact0.symbols
# names the same functions (`make symbols` rewrites it), and the command-line tool, the
# example and the benchmark call nothing but public functions.  TAP output.
#
# Environment: TOP_BUILDDIR  the configured build directory (default: .)
#              srcdir        the top of the source tree (default: this script's ..)
#              MAKE          make program (default: make)
: "${TOP_BUILDDIR:=.}"
: "${srcdir:=$(dirname "$0")/..}"
: "${MAKE:=make}"
header=$srcdir/include/impcontact.h
symbols=$srcdir/debian/libimpcontact0.symbols
soname=libimpcontact.so.0

n=0; failed=0
ok() { n=$((n+1)); if [ "$1" = 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; failed=$((failed+1)); fi; }
skip() { n=$((n+1)); echo "ok $n - $1 # SKIP $2"; }
diag() { sed 's/^/# /'; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/ic-abi.XXXXXX") || { echo "Bail out! mktemp failed"; exit 99; }
trap 'rm -rf "$tmp"' EXIT

sh "$srcdir/tests/header-functions.sh" "$header" > "$tmp/public"
sh "$srcdir/tests/header-functions.sh" --api "$header" > "$tmp/api"
[ "$(wc -l < "$tmp/public")" -ge 20 ]
ok $? "impcontact.h declares $(wc -l < "$tmp/public") functions (the parser still finds them)"
comm -23 "$tmp/public" "$tmp/api" > "$tmp/noapi"
[ ! -s "$tmp/noapi" ]; ok $? "every function declared in impcontact.h carries IC_API"
sed 's/^/no IC_API: /' "$tmp/noapi" | diag

# ---- the built shared library (libtool puts it in .libs)
so=$TOP_BUILDDIR/.libs/$soname
if [ -f "$so" ] && command -v nm > /dev/null 2>&1; then
  nm -D --defined-only "$so" > "$tmp/nm" 2> "$tmp/nm.err"; rc=$?
  diag < "$tmp/nm.err"
  # Type letters: T/W text, D/B/R/G/S/V data, A absolute (version nodes, none expected).
  awk 'NF >= 3 { print $3 }' "$tmp/nm" | sed 's/@.*//' | LC_ALL=C sort -u > "$tmp/exported"
  [ $rc = 0 ] && cmp -s "$tmp/public" "$tmp/exported"
  ok $? "nm -D of $soname lists exactly the functions of impcontact.h ($(wc -l < "$tmp/exported") exported)"
  comm -13 "$tmp/public" "$tmp/exported" | sed 's/^/exported but not public: /' | diag
  comm -23 "$tmp/public" "$tmp/exported" | sed 's/^/public but not exported: /' | diag
  if command -v objdump > /dev/null 2>&1; then
    got=$(objdump -p "$so" | awk '$1 == "SONAME" { print $2 }')
    [ "$got" = "$soname" ]; ok $? "SONAME is $soname (got $got)"
  else
    skip "SONAME is $soname" "no objdump"
  fi
else
  skip "nm -D lists exactly the public functions" "no $so (--disable-shared?) or no nm"
  skip "SONAME is $soname" "no shared library"
fi

# ---- debian/libimpcontact0.symbols (not in the release tarball, only in the git tree)
if [ -f "$symbols" ]; then
  sed -n 's/^ \(ic_[a-z0-9_]*\)@Base .*/\1/p' "$symbols" | LC_ALL=C sort -u > "$tmp/deb"
  cmp -s "$tmp/public" "$tmp/deb"
  ok $? "debian/libimpcontact0.symbols lists the functions of impcontact.h (if not: make symbols)"
  comm -23 "$tmp/public" "$tmp/deb" | sed 's/^/missing from the symbols file: /' | diag
  comm -13 "$tmp/public" "$tmp/deb" | sed 's/^/in the symbols file, not in the header: /' | diag
  [ "$(sed -n '1s/ .*//p' "$symbols")" = "$soname" ]
  ok $? "debian/libimpcontact0.symbols is for $soname"
else
  skip "debian/libimpcontact0.symbols matches impcontact.h" "no debian/ directory"
  skip "debian/libimpcontact0.symbols names $soname" "no debian/ directory"
fi

# ---- the programs built on the library use only its public functions
submake() { env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL "$MAKE" -C "$TOP_BUILDDIR" "$@"; }
# the program is the objects of src/cli/ together (names one of them defines for another are
# its own); the example and the benchmark are one object each
cli=$(cd "$srcdir" && ls src/cli/*.c | sed 's/\.c$/.o/' | tr '\n' ' ')
for prog in "$cli" examples/api-example.o bench/bench.o; do
  have=1
  for obj in $prog; do
    [ -f "$TOP_BUILDDIR/$obj" ] || submake "$obj" > "$tmp/make.log" 2>&1 || diag < "$tmp/make.log"
    [ -f "$TOP_BUILDDIR/$obj" ] || have=0
  done
  label=$prog; [ "$prog" = "$cli" ] && label="the program (src/cli/*.o)"
  if [ "$have" = 1 ] && command -v nm > /dev/null 2>&1; then
    objs=$(for obj in $prog; do printf '%s ' "$TOP_BUILDDIR/$obj"; done)
    nm $objs | awk '$1 ~ /^[TDRB]$/ || $2 ~ /^[TDRB]$/ { print $NF }' | LC_ALL=C sort -u > "$tmp/own"
    nm -u $objs | awk '{ print $NF }' | grep '^ic_' | LC_ALL=C sort -u | comm -23 - "$tmp/own" > "$tmp/used"
    comm -23 "$tmp/used" "$tmp/public" > "$tmp/internal"
    [ -s "$tmp/used" ] && [ ! -s "$tmp/internal" ]
    ok $? "$label calls only public functions ($(wc -l < "$tmp/used") of them)"
    sed 's/^/internal: /' "$tmp/internal" | diag
  else
    skip "$label calls only public functions" "no objects or no nm"
  fi
done

echo "1..$n"
[ "$failed" = 0 ]
