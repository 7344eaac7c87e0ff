#!/bin/sh
# tests/install.sh - install the built tree into a staging directory (DESTDIR) and
# use it the way a client would: pkg-config finds the library, the documented
# example builds and runs against the staged copy, the header is accepted by a
# C++ compiler, the shared library exports exactly the header's functions, the examples
# are installed under the documentation directory, and
# `make uninstall` leaves nothing but empty directories.  TAP output.
#
# Environment: TOP_BUILDDIR  the configured build directory (default: .)
#              srcdir        the top of the source tree (default: this script's ..)
#              MAKE          make program (default: make)
#              CC, CXX       compilers (default: CC from the build's Makefile, g++)
: "${TOP_BUILDDIR:=.}"
: "${srcdir:=$(dirname "$0")/..}"
: "${MAKE:=make}"
example=$srcdir/examples/api-example.c
header=$srcdir/include/impcontact.h

n=0; failed=0
ok() { n=$((n+1)); if [ "$1" = 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; failed=$((failed+1)); fi; }
skip() { n=$((n+1)); echo "ok $n - $1 # SKIP $2"; }
diag() { sed 's/^/# /'; }
finish() { echo "1..$n"; [ "$failed" = 0 ]; exit $?; }

if [ ! -f "$TOP_BUILDDIR/Makefile" ]; then
  echo "1..0 # SKIP no Makefile in TOP_BUILDDIR=$TOP_BUILDDIR"
  exit 0
fi
TOP_BUILDDIR=$(cd "$TOP_BUILDDIR" && pwd)

# A value substituted by configure into the build's Makefile ("NAME = value").
mkvar() { sed -n "s/^$1 = //p" "$TOP_BUILDDIR/Makefile" | sed -n 1p; }
: "${CC:=$(mkvar CC)}"
: "${CC:=cc}"
: "${CXX:=g++}"
san_cflags=$(mkvar SAN_CFLAGS)
san_ldflags=$(mkvar SAN_LDFLAGS)
version=$(mkvar PACKAGE_VERSION)

tmp=$(mktemp -d "${TMPDIR:-/tmp}/ic-install.XXXXXX") || { echo "Bail out! mktemp failed"; exit 99; }
trap 'rm -rf "$tmp"' EXIT
dest=$tmp/root
mkdir "$dest"

# The sub-make runs on its own: no jobserver or command-line variables (such as a
# DESTDIR) inherited from the `make check` that runs this script.
submake() { env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL "$MAKE" -C "$TOP_BUILDDIR" "$@"; }

# ---- install
submake install DESTDIR="$dest" > "$tmp/install.log" 2>&1; rc=$?
ok $rc "make install DESTDIR=... (rc $rc)"
[ $rc = 0 ] || { tail -n 30 "$tmp/install.log" | diag; finish; }

pc=$(find "$dest" -name impcontact.pc -path '*/pkgconfig/*' | sed -n 1p)
[ -n "$pc" ]; ok $? "impcontact.pc installed (${pc#"$dest"})"
[ -n "$pc" ] || finish
pcdir=$(dirname "$pc")
libdir=$(dirname "$pcdir")     # staged: $dest/<libdir>
so=$libdir/libimpcontact.so
[ -f "$so" ] || so=$(find "$libdir" -maxdepth 1 -name 'libimpcontact.so.*' -type f | sed -n 1p)
[ -n "$so" ] && [ -f "$so" ]; ok $? "shared library installed in the pkg-config libdir (${libdir#"$dest"})"
inc=$(find "$dest" -name impcontact.h -path '*/include/*' | sed -n 1p)
[ -n "$inc" ] && cmp -s "$inc" "$header"; ok $? "impcontact.h installed (${inc#"$dest"})"
for page in man1/impcontact.1 man5/impcontact.5 man3/libimpcontact.3; do
  [ -n "$(find "$dest" -path "*/man/$page" -type f)" ]; ok $? "manual page $page installed"
done
[ -n "$(find "$dest" -path '*/bin/impcontact' -type f)" ]; ok $? "program impcontact installed"
# The examples, for users of an installed copy: under the documentation directory.
exdir=$(find "$dest" -type d -path '*/share/doc/*/examples' | sed -n 1p)
missing=
for f in README.md fig2.scene steel.scene measured.scene measured.tab fig2.gp pressure.gp api-example.c; do
  [ -n "$exdir" ] && [ -f "$exdir/$f" ] || missing="$missing $f"
done
[ -n "$exdir" ] && [ -z "$missing" ]
ok $? "examples installed under the documentation directory (${exdir#"$dest"})${missing:+, missing:$missing}"

# ---- pkg-config against the staged tree (system directories kept in the output,
# since a --prefix=/usr build stages into $dest/usr/lib/...).  A copy of the staged
# impcontact.pc with its absolute directories moved into $dest, rather than
# PKG_CONFIG_SYSROOT_DIR: that would move the dependencies' absolute library paths
# (SuiteSparse 7's CHOLMOD.pc lists /usr/lib/.../libgomp.so) into $dest as well.
if command -v pkg-config > /dev/null 2>&1; then
  mkdir "$tmp/pc"
  sed -e "s#^prefix=/#prefix=$dest/#" -e "s#^exec_prefix=/#exec_prefix=$dest/#" \
    -e "s#^libdir=/#libdir=$dest/#" -e "s#^includedir=/#includedir=$dest/#" "$pc" > "$tmp/pc/impcontact.pc"
  pkgc() {
    env PKG_CONFIG_PATH="$tmp/pc${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}" \
      PKG_CONFIG_ALLOW_SYSTEM_CFLAGS=1 PKG_CONFIG_ALLOW_SYSTEM_LIBS=1 pkg-config "$@"
  }
  mv=$(pkgc --modversion impcontact 2>&1)
  [ "$mv" = "$version" ]; ok $? "pkg-config --modversion impcontact = $version (got $mv)"
  flags=$(pkgc --cflags --libs impcontact 2>"$tmp/pkgerr"); rc=$?
  diag < "$tmp/pkgerr"
  echo "pkg-config --cflags --libs: $flags" | diag
  [ $rc = 0 ]; ok $? "pkg-config --cflags --libs impcontact (rc $rc)"
  case " $flags " in *" -I$dest/"*) r=0 ;; *) r=1 ;; esac
  ok $r "Cflags point into the staged tree"
  case " $flags " in *" -L$dest/"*) r=0 ;; *) r=1 ;; esac
  ok $r "Libs point into the staged tree"

  # ---- the documented example, built and run against the staged library
  # shellcheck disable=SC2086  # word splitting of compiler flags is intended
  $CC -std=c11 -Wall -Wextra $san_cflags "$example" -o "$tmp/api-example" $flags \
    $san_ldflags -Wl,-rpath,"$libdir" > "$tmp/cc.log" 2>&1; rc=$?
  diag < "$tmp/cc.log"
  ok $rc "examples/api-example.c builds with pkg-config flags (rc $rc)"
  if [ $rc = 0 ]; then
    "$tmp/api-example" > "$tmp/ex.out" 2> "$tmp/ex.err"; rc=$?
    diag < "$tmp/ex.out"; diag < "$tmp/ex.err"
    [ $rc = 0 ] && grep -q '^lam = ' "$tmp/ex.out"; ok $? "api-example runs and prints lam (rc $rc)"
    if command -v ldd > /dev/null 2>&1; then
      ldd "$tmp/api-example" | grep 'libimpcontact' > "$tmp/ldd"
      diag < "$tmp/ldd"
      grep -q " $dest/" "$tmp/ldd"; ok $? "api-example loads the staged libimpcontact"
    else
      skip "api-example loads the staged libimpcontact" "no ldd"
    fi
  else
    skip "api-example runs" "it did not build"
    skip "api-example loads the staged libimpcontact" "it did not build"
  fi

  # ---- static linking: Libs.private and Requires.private complete
  if [ -f "$libdir/libimpcontact.a" ]; then
    sflags=$(pkgc --static --libs impcontact | sed "s|-limpcontact||")
    cflags=$(pkgc --cflags impcontact)
    echo "pkg-config --static --libs, less -limpcontact: $sflags" | diag
    # shellcheck disable=SC2086
    $CC -std=c11 $san_cflags $cflags "$example" -o "$tmp/api-example-static" \
      "$libdir/libimpcontact.a" $sflags $san_ldflags > "$tmp/cc.log" 2>&1; rc=$?
    diag < "$tmp/cc.log"
    [ $rc = 0 ] && "$tmp/api-example-static" > /dev/null 2>&1; r=$?
    ok $r "api-example links with libimpcontact.a and pkg-config --static --libs, and runs"
  else
    skip "static link with pkg-config --static" "no libimpcontact.a installed (--disable-static)"
  fi
else
  for t in modversion flags cflags-staged libs-staged example-build example-run example-ldd static; do
    skip "pkg-config $t" "pkg-config not installed"
  done
  cflags=""
fi

# ---- C++: the header is accepted, and extern "C" gives C linkage
if command -v "$CXX" > /dev/null 2>&1; then
  cat > "$tmp/cxx.cc" <<'EOF'
#include <impcontact.h>
#include <cstdio>
int main() {
  ic_scene *sc = nullptr;
  int st = ic_scene_new(&sc);
  if (st == IC_OK) st = ic_scene_load_default(sc);
  std::printf("%s %s\n", ic_version(), ic_strerror(st));
  ic_scene_free(sc);
  ic_format f = IC_FORMAT_JSON;
  return st == IC_OK && f == IC_FORMAT_JSON ? 0 : 1;
}
EOF
  incdir=$(dirname "$inc")
  "$CXX" -x c++ -std=c++11 -Wall -Wextra -pedantic -Werror -fsyntax-only -I"$incdir" "$tmp/cxx.cc" \
    > "$tmp/cxx.log" 2>&1; rc=$?
  diag < "$tmp/cxx.log"
  ok $rc "$CXX -x c++ -fsyntax-only accepts impcontact.h (rc $rc)"
  # shellcheck disable=SC2086
  "$CXX" -x c++ -std=c++11 $san_cflags -I"$incdir" "$tmp/cxx.cc" -o "$tmp/cxx" -L"$libdir" -limpcontact \
    $san_ldflags -Wl,-rpath,"$libdir" > "$tmp/cxx.log" 2>&1 && "$tmp/cxx" > /dev/null 2>&1; rc=$?
  diag < "$tmp/cxx.log"
  ok $rc "a C++ program links against libimpcontact (extern \"C\") and runs (rc $rc)"
else
  skip "C++ accepts impcontact.h" "no $CXX"
  skip "C++ program links (extern \"C\")" "no $CXX"
fi

# ---- exported symbols: exactly the functions of impcontact.h (tests/abi.sh checks the
# built copy the same way; this is the installed one)
if command -v nm > /dev/null 2>&1 && [ -n "$so" ] && [ -f "$so" ]; then
  nm -D --defined-only "$so" > "$tmp/nm" 2>&1; rc=$?
  # Type letters: A absolute (version nodes), T/W text, D/B/R/G/S/V data.
  awk 'NF >= 3 { print $3 }' "$tmp/nm" | sed 's/@.*//' | LC_ALL=C sort -u > "$tmp/exported"
  sh "$srcdir/tests/header-functions.sh" "$header" > "$tmp/public"
  [ $rc = 0 ] && [ -s "$tmp/public" ] && cmp -s "$tmp/public" "$tmp/exported"
  ok $? "nm -D --defined-only: the installed library exports exactly the $(wc -l < "$tmp/public") functions of impcontact.h ($(wc -l < "$tmp/exported") exported)"
  comm -13 "$tmp/public" "$tmp/exported" | sed 's/^/exported, not in impcontact.h: /' | diag
  comm -23 "$tmp/public" "$tmp/exported" | sed 's/^/in impcontact.h, not exported: /' | diag
else
  skip "the installed library exports exactly the functions of impcontact.h" "no nm or no shared library"
fi

# ---- uninstall: nothing but empty directories left
submake uninstall DESTDIR="$dest" > "$tmp/uninstall.log" 2>&1; rc=$?
ok $rc "make uninstall DESTDIR=... (rc $rc)"
[ $rc = 0 ] || tail -n 30 "$tmp/uninstall.log" | diag
find "$dest" ! -type d > "$tmp/left"
[ ! -s "$tmp/left" ]; ok $? "make uninstall leaves only empty directories"
sed "s|^$dest|left: |" "$tmp/left" | diag

finish
