#!/bin/sh
# tests/docs-lists.sh — the lists that the manual pages, the README and examples/README.md
# give, checked against the program's own: its version, the example files (EXAMPLE_FILES),
# the figures of `make figures`, the schemes of the convergence study, the methods a result
# names (ic_result_method) and the named values (ic_result_get: the JSON report's numbers)
# of a set of scenes covering every kind of problem.  TAP output.
#
# Environment: IMPCONTACT  the command-line tool (default ../src/impcontact)
#              srcdir      the top of the source tree (default: this script's ..)
: "${IMPCONTACT:=../src/impcontact}"
: "${srcdir:=$(dirname "$0")/..}"
man1=$srcdir/man/impcontact.1
man3=$srcdir/man/libimpcontact.3
n=0; failed=0
ok() { n=$((n+1)); if [ "$1" = 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; failed=$((failed+1)); fi; }
tmp=$(mktemp -d) || exit 99
trap 'rm -rf "$tmp"' EXIT
# roff to plain words: \- is "-", font escapes and \& vanish
plain() { sed -e 's/\\-/-/g' -e 's/\\f[BIRP]//g' -e 's/\\f(..//g' -e 's/\\&//g' -e 's/^\.[A-Z][A-Z]* //' -e 's/"//g' "$@"; }
# the words of a Makefile.am variable (continuation lines joined)
mkvar() { sed -e ':a' -e '/\\$/N; s/\\\n//; ta' "$srcdir/Makefile.am" | sed -n "s/^$1 = //p" | head -1; }
# the words of FILE missing from TEXT-FILE, on one line
missing() { m=; for w in $1; do grep -qF -- "$w" "$2" || m="$m $w"; done; echo "$m"; }

# ---- the version in every manual page's footer
v=$("$IMPCONTACT" --version | sed -n '1s/^impcontact \([^ ]*\).*/\1/p')
for page in "$srcdir"/man/*.[0-9]; do
  grep -q "^\.TH .*\"impcontact $v\"" "$page"
  ok $? "$(basename "$page"): footer says impcontact $v ($(sed -n 's/^\.TH .*"\(impcontact [^"]*\)".*/\1/p' "$page"))"
done

# ---- every example file named in examples/README.md and in impcontact(1)'s FILES
examples=$(for f in $(mkvar EXAMPLE_FILES) examples/api-example.c; do case $f in */README.md|*.gp) ;; *) basename "$f";; esac; done)
m=$(missing "$examples" "$srcdir/examples/README.md"); [ -z "$m" ]
ok $? "examples/README.md names every example file${m:+; not:$m}"
grep -qF '`*.gp`' "$srcdir/examples/README.md"; ok $? "examples/README.md names the gnuplot scripts (*.gp)"
sed -n '/^\.SH FILES/,/^\.SH/p' "$man1" | plain > "$tmp/files"
m=$(missing "$examples" "$tmp/files"); [ -z "$m" ]
ok $? "impcontact(1) FILES names every example file${m:+; not:$m}"

# ---- the figures of make figures, in impcontact(1) and the README
figs=$(for f in $(mkvar FIGURE_SCENES) pressure $(mkvar FIGURE_PUNCH_SCENES); do echo "$f.png"; done)
[ "$(echo "$figs" | wc -l)" -ge 4 ]; ok $? "make figures draws $(echo "$figs" | wc -l) figures (the Makefile.am parser finds them)"
plain "$man1" > "$tmp/man1"
m=$(missing "$figs" "$tmp/man1"); [ -z "$m" ]
ok $? "impcontact(1) names every figure of make figures${m:+; not:$m}"

# ---- the schemes of the convergence study, in impcontact(1)'s --convergence
"$IMPCONTACT" --convergence -s model.alpha0=0.5 -s model.beta0=2 2> /dev/null |
  awk 'NR > 1 && $1 ~ /^[a-z]+$/ { print $1 }' | sort -u > "$tmp/conv"
sed -n '/^\.B \\-\\-convergence$/,/^\.TP/p' "$man1" | plain > "$tmp/convdoc"
# each with its ladder of n ("mapped 8, 12, ...")
m=; for w in $(cat "$tmp/conv"); do tr '\n' ' ' < "$tmp/convdoc" | grep -qE "$w [0-9]" || m="$m $w"; done
[ -s "$tmp/conv" ] && [ -z "$m" ]
ok $? "impcontact(1) --convergence gives the ladder of every scheme it runs ($(tr '\n' ' ' < "$tmp/conv"))${m:+; not:$m}"

# ---- the methods and the named values of every kind of problem, in libimpcontact(3)
: > "$tmp/json"
while read -r args; do
  (cd "$srcdir" && eval "set -- $args" && "$IMPCONTACT" --no-progress -q -f json "$@") >> "$tmp/json" 2> /dev/null
done <<'SCENES'

-s model.alpha0=0.5 -s model.beta0=2
-s model.alpha0=0 -s model.beta0=0
-s model.alpha0=0.5 -s model.beta0=2 -s solver.method=mapped
-s model.alpha0=0.5 -s model.beta0=2 -s solver.method=spectral
-s model.alpha0=0.5 -s model.beta0=2 -s solver.method=paper -s solver.tol=1e-4
examples/winkler.scene
examples/measured.scene
examples/tilted-cylinder.scene
examples/elastic-punch.scene
examples/moment-flat.scene
examples/sharp-flat.scene
examples/fretting-pad.scene
examples/wedge.scene
SCENES
sed -n 's/^  "method": "\([a-z-]*\)".*/\1/p' "$tmp/json" | sort -u > "$tmp/methods"
sed -n '/^\.BR ic_result_method ()$/,/^\.PP/p' "$man3" | plain > "$tmp/methoddoc"
m=$(missing "$(cat "$tmp/methods")" "$tmp/methoddoc"); [ "$(wc -l < "$tmp/methods")" -ge 6 ] && [ -z "$m" ]
ok $? "libimpcontact(3) ic_result_method() names every method ($(tr '\n' ' ' < "$tmp/methods"))${m:+; not:$m}"
# numbers at the top level of the reports, and the error estimates' members
{ sed -n 's/^  "\([A-Za-z_0-9]*\)": -\{0,1\}[0-9].*/\1/p' "$tmp/json"
  sed -n 's/^  "error_estimate": {\(.*\)}.*/\1/p' "$tmp/json" | tr ',' '\n' |
    sed -n 's/^ *"\([A-Za-z_0-9]*\)":.*/error_estimate.\1/p'; } | sort -u > "$tmp/names"
sed -n '/^\.BR ic_result_get ()$/,/^\.SS/p' "$man3" | plain > "$tmp/namedoc"
m=$(missing "$(cat "$tmp/names")" "$tmp/namedoc"); [ "$(wc -l < "$tmp/names")" -ge 30 ] && [ -z "$m" ]
ok $? "libimpcontact(3) ic_result_get() names every value the reports carry ($(wc -l < "$tmp/names") names)${m:+; not:$m}"

# ---- the README's list of what quickstart.sh installs is the script's own list
qs=$(sed -n '/^apt-get install -y -qq --no-install-recommends \\$/,/>\/dev\/null$/p' "$srcdir/quickstart.sh" |
  sed '1d; s/>\/dev\/null//; s/\\//' | tr ' ' '\n' | sed '/^$/d' | sort)
rd=$(tr '\n' ' ' < "$srcdir/README.md" | sed -n 's/.*`quickstart.sh` installs `\([^`]*\)`.*/\1/p' | tr ' ' '\n' | sed '/^$/d' | sort)
[ -n "$qs" ] && [ "$qs" = "$rd" ]; ok $? "the README names the packages quickstart.sh installs ($(echo $qs | wc -w) packages)"

# ---- the README reads the pages with a program the quick start installs
# (mandoc, which quickstart.sh installs; man -l needs man-db, which it does not)
grep -q 'mandoc -l man/impcontact.1' "$srcdir/README.md" && grep -q ' mandoc' "$srcdir/quickstart.sh"
ok $? "the README reads the uninstalled pages with mandoc, which the quick start installs"

# ---- the gnuplot scripts draw any user's data: no scene's material or load in a fixed title
m=$(grep -lE '^set title ".*(steel|aluminium|P = [0-9])' "$srcdir"/examples/*.gp | sed 's#.*/##' | tr '\n' ' ')
[ -z "$m" ]; ok $? "the gnuplot scripts' titles name no fixed scene${m:+: $m}"

echo "1..$n"
exit $((failed > 0))
