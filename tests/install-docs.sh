#!/bin/sh
# tests/install-docs.sh — `make install DESTDIR=...` installs the theory document and the
# bash completion (tests/install.sh covers the rest of the installation).  TAP output.
: "${TOP_BUILDDIR:=..}"
: "${MAKE:=make}"
n=0; failed=0
ok() { n=$((n+1)); if [ "$1" = 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; failed=$((failed+1)); fi; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
# a sub-make of its own: nothing inherited from the `make check` that runs this script
env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL $MAKE -C "$TOP_BUILDDIR" install-data DESTDIR="$tmp/dest" \
  > "$tmp/log" 2>&1; rc=$?
ok $rc "make install-data DESTDIR=... (rc $rc)"
doc=$(find "$tmp/dest" -path '*/doc/impcontact/theory.md' | head -n 1)
[ -n "$doc" ] && cmp -s "$doc" "${srcdir:-..}/doc/theory.md"; ok $? "theory.md installed in docdir (${doc#"$tmp/dest"})"
cff=$(find "$tmp/dest" -path '*/doc/impcontact/CITATION.cff' | head -n 1)
[ -n "$cff" ] && cmp -s "$cff" "${srcdir:-..}/CITATION.cff"; ok $? "CITATION.cff installed in docdir (${cff#"$tmp/dest"})"
comp=$(find "$tmp/dest" -path '*/bash-completion/completions/impcontact' | head -n 1)
[ -n "$comp" ]; ok $? "bash completion installed (${comp#"$tmp/dest"})"
! grep -rq 'shared/\|MATH\.md' "$tmp/dest"; ok $? "nothing installed refers to shared/ or MATH.md"
echo "1..$n"
[ $failed = 0 ]
