#!/bin/sh
# tests/man.sh - the manual pages: mandoc lint, every scene key documented in
# impcontact(5), every long option documented in impcontact(1), and the example
# program of libimpcontact(3) identical to examples/api-example.c.  TAP output.
#
# Environment: IMPCONTACT  the command-line tool (default ../src/impcontact)
#              srcdir      the top of the source tree (default: this script's ..)
: "${IMPCONTACT:=../src/impcontact}"
: "${srcdir:=$(dirname "$0")/..}"
man1=$srcdir/man/impcontact.1
man5=$srcdir/man/impcontact.5
man3=$srcdir/man/libimpcontact.3
example=$srcdir/examples/api-example.c

n=0; failed=0
ok() { n=$((n+1)); if [ "$1" = 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; failed=$((failed+1)); fi; }
diag() { sed 's/^/# /'; }
tmp=$(mktemp -d) || exit 99
trap 'rm -rf "$tmp"' EXIT

# Roff source to plain text, enough to compare names: \- is "-", font escapes
# and the zero-width \& vanish.
plain() { sed -e 's/\\-/-/g' -e 's/\\f[BIRP]//g' -e 's/\\f(..//g' -e 's/\\&//g' "$@"; }

# ---- (a) mandoc -Tlint -W warning reports nothing
for page in "$man1" "$man5" "$man3"; do
  name=$(basename "$page")
  if ! command -v mandoc > /dev/null 2>&1; then
    n=$((n+1)); echo "ok $n - # SKIP mandoc not installed"
    continue
  fi
  if [ ! -r "$page" ]; then ok 1 "$name: lint (page missing)"; continue; fi
  mandoc -Tlint -W warning "$page" > "$tmp/lint" 2>&1; rc=$?
  [ $rc = 0 ] && [ ! -s "$tmp/lint" ]; ok $? "$name: mandoc -Tlint -W warning is clean (rc $rc)"
  diag < "$tmp/lint"
done

# ---- (b) the keys of --list-keys are exactly the ".TP" / ".B section.key" entries of impcontact(5)
"$IMPCONTACT" --list-keys > "$tmp/list" 2> "$tmp/err"; rc=$?
awk '{ print $1 }' "$tmp/list" | sort > "$tmp/keys.cli"
[ $rc = 0 ] && [ -s "$tmp/keys.cli" ]; ok $? "--list-keys exits 0 and lists $(wc -l < "$tmp/keys.cli" | tr -d ' ') keys (rc $rc)"
diag < "$tmp/err"

if [ -r "$man5" ]; then
  awk 'prev == ".TP" && /^\.B [A-Za-z0-9_]+\.[A-Za-z0-9_]+[ \t]*$/ { print $2 } { prev = $0 }' "$man5" \
    | sort > "$tmp/keys.man.all"
else
  : > "$tmp/keys.man.all"
fi
sort -u "$tmp/keys.man.all" > "$tmp/keys.man"
comm -23 "$tmp/keys.cli" "$tmp/keys.man" > "$tmp/missing"
comm -13 "$tmp/keys.cli" "$tmp/keys.man" > "$tmp/extra"
[ -s "$tmp/keys.man" ] && [ ! -s "$tmp/missing" ] && [ ! -s "$tmp/extra" ]
ok $? "impcontact.5 documents exactly the keys of --list-keys ($(wc -l < "$tmp/keys.man" | tr -d ' ') entries)"
sed 's/^/missing from impcontact.5: /' "$tmp/missing" | diag
sed 's/^/in impcontact.5 but not in --list-keys: /' "$tmp/extra" | diag

uniq -d "$tmp/keys.man.all" > "$tmp/dups"
[ ! -s "$tmp/dups" ]; ok $? "impcontact.5 documents each key once"
sed 's/^/documented more than once: /' "$tmp/dups" | diag

# ---- (c) every long option of --help is an item of OPTIONS in impcontact(1)
"$IMPCONTACT" --help > "$tmp/help" 2> "$tmp/err"; rc=$?
grep -o -- '--[a-z][a-z-]*' "$tmp/help" | sort -u > "$tmp/longopts"
[ $rc = 0 ] && [ -s "$tmp/longopts" ]; ok $? "--help exits 0 and lists $(wc -l < "$tmp/longopts" | tr -d ' ') long options (rc $rc)"
diag < "$tmp/err"

# The tag lines of .TP items (the line after each .TP), as plain text.
if [ -r "$man1" ]; then
  plain "$man1" | awk 'prev == ".TP" { print } { prev = $0 }' > "$tmp/tags"
else
  : > "$tmp/tags"
fi
while read -r opt; do
  # the short option paired with it in --help ("  -s, --set ..."), if any
  short=$(sed -n "s/^ *\(-[A-Za-z]\), $opt\([^a-z-].*\)\{0,1\}$/\1/p" "$tmp/help" | head -n 1)
  awk -v o="$opt" -v s="$short" '
    function has(line, w,   i, rest, c1, c2) {
      rest = line
      while ((i = index(rest, w)) > 0) {
        c1 = i > 1 ? substr(rest, i - 1, 1) : " "
        c2 = substr(rest, i + length(w), 1)
        if (c1 !~ /[A-Za-z0-9-]/ && c2 !~ /[A-Za-z0-9-]/) return 1
        rest = substr(rest, i + length(w))
      }
      return 0
    }
    has($0, o) && (s == "" || has($0, s)) { found = 1 }
    END { exit !found }' "$tmp/tags"
  ok $? "impcontact.1 documents ${short:+$short, }$opt in OPTIONS"
done < "$tmp/longopts"

# ---- (d) the example of libimpcontact(3) is examples/api-example.c
if [ -r "$man3" ] && [ -r "$example" ]; then
  sed -n '/^\.\\" BEGIN examples\/api-example\.c/,/^\.\\" END examples\/api-example\.c/p' "$man3" \
    | sed -e '1d' -e '$d' \
    | sed -e 's/\\-/-/g' -e 's/^\\&//' -e 's/\\e/\\/g' > "$tmp/example.c"
  [ -s "$tmp/example.c" ] && cmp -s "$tmp/example.c" "$example"
  ok $? "libimpcontact.3 EXAMPLES is examples/api-example.c"
  diff "$example" "$tmp/example.c" 2>&1 | head -n 20 | diag
else
  ok 1 "libimpcontact.3 EXAMPLES is examples/api-example.c (file missing)"
fi

echo "1..$n"
[ $failed = 0 ]
