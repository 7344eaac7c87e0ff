#!/bin/sh
# tests/sweep.sh — sweeps: the paper's Fig. 2 trends from examples/fig2.scene, list forms,
# JSON rows, continuation agreeing with independent solves, and bad sweep input.
: "${IMPCONTACT:=../src/impcontact}"
: "${srcdir:=$(dirname "$0")/..}"
n=0; failed=0
ok() { n=$((n+1)); if [ "$1" = 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; failed=$((failed+1)); fi; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

"$IMPCONTACT" --no-progress --format=tsv "$srcdir/examples/fig2.scene" > "$tmp/fig2.tsv" 2> "$tmp/err"
ok $? "fig2.scene sweep exits 0 $(cat "$tmp/err")"
rows=$(($(wc -l < "$tmp/fig2.tsv") - 1))
[ "$rows" = 164 ]; ok $? "fig2.scene: 41 x 4 = 164 rows (got $rows)"
# columns by name
col() { head -1 "$tmp/fig2.tsv" | tr '\t' '\n' | grep -n -x "$1" | cut -d: -f1; }
cb=$(col model.beta0); ca=$(col model.alpha0); cr=$(col P_over_PH)
awk -F'\t' -v a="$ca" -v r="$cr" 'NR>1 && $a==0 && $r!=1 {bad=1} END{exit bad}' "$tmp/fig2.tsv"
ok $? "P/P_H = 1 at alpha0 = 0 for every beta0 (plane boundary)"
awk -F'\t' -v a="$ca" -v b="$cb" -v r="$cr" 'NR>1 { if ($b==pb && $r > pr + 1e-12) bad=1; pb=$b; pr=$r } END{exit bad}' "$tmp/fig2.tsv"
ok $? "P/P_H falls with alpha0 along every curve"
awk -F'\t' -v a="$ca" -v b="$cb" -v r="$cr" 'NR>1 && $a>0 { if (seen[$a] != "" && $r >= seen[$a]) bad=1; seen[$a]=$r } END{exit bad}' "$tmp/fig2.tsv"
ok $? "at every alpha0 > 0, P/P_H is smaller for larger beta0 (steeper fall)"
awk -F'\t' -v a="$ca" -v b="$cb" -v r="$cr" 'NR>1 && $a==0.05 { v[$b]=$r } END{ exit !(1-v[5] > 1-v[0.5]) }' "$tmp/fig2.tsv"
ok $? "the drop near alpha0 -> 0 is steeper for beta0 = 5 than for 0.5"

# continuation gives the same numbers as independent solves (to the tolerance)
line=$(awk -F'\t' -v a="$ca" -v b="$cb" -v r="$cr" 'NR>1 && $a==1 && $b==2 {print $r}' "$tmp/fig2.tsv")
single=$("$IMPCONTACT" --format=json -s model.alpha0=1 -s model.beta0=2 | sed -n 's/^  "P_over_PH": \([^,]*\),/\1/p')
awk -v x="$line" -v y="$single" 'BEGIN{d=(x-y)/y; if(d<0)d=-d; exit !(d<1e-8)}'
ok $? "sweep point (1, 2) = single solve: $line vs $single"

# list forms
"$IMPCONTACT" --no-progress --format=tsv --sweep load.P=1e2:1e8:7:log > "$tmp/lw.tsv"; ok $? "log sweep over load.P exits 0"
first=$(awk -F'\t' 'NR==2{print $1}' "$tmp/lw.tsv"); last=$(awk -F'\t' 'END{print $1}' "$tmp/lw.tsv")
[ "$first" = 100 ] && [ "$last" = 100000000 ]; ok $? "log sweep ends exactly at 1e2 and 1e8 ($first, $last)"
"$IMPCONTACT" --no-progress --format=json -s model.alpha0=0.5 -s model.beta0=2 --sweep model.alpha0=0.25,0.5 > "$tmp/j.json"
grep -q '"rows": \[' "$tmp/j.json" && [ "$(grep -c '"model.alpha0"' "$tmp/j.json")" = 2 ]; ok $? "JSON sweep: {\"rows\": [...]} with 2 rows"
printf '[model]\nalpha0 = 0.5\nbeta0 = 2\n[sweep]\nmodel.alpha0 = 0:1:3\n' > "$tmp/s.scene"
"$IMPCONTACT" --no-progress --format=tsv "$tmp/s.scene" > "$tmp/s.tsv"; r=$?
[ $r = 0 ] && [ "$(wc -l < "$tmp/s.tsv")" = 4 ]; ok $? "[sweep] section in a scene file: 3 rows"
"$IMPCONTACT" --no-progress "$tmp/s.scene" 2> "$tmp/err" > /dev/null; ! grep -q '\[' "$tmp/err"; ok $? "no progress bar with --no-progress"

# bad sweep input: exit 2, a message naming the key, nothing on stdout
for bad in "model.alfa0=1,2:unknown key" "solver.method=1,2:not a numeric key" "model.alpha0=1:2:x:bad list" \
            "model.alpha0=-1,2:out of range" "model.alpha0=1e-3:1:5:lin:expected" "model.alpha0=0:1:5:log:log sweep needs"; do
  arg=${bad%:*}; frag=${bad##*:}
  "$IMPCONTACT" -s model.alpha0=0.5 -s model.beta0=2 --sweep "$arg" > "$tmp/o" 2> "$tmp/e"; rc=$?
  [ $rc = 2 ] && [ ! -s "$tmp/o" ] && grep -q "${arg%%=*}" "$tmp/e"; ok $? "--sweep $arg: exit 2 naming the key ($(cat "$tmp/e"))"
done
# the summary of the points' warnings says where each point's are, in the format given
for f in text json tsv; do "$IMPCONTACT" -f $f --sweep load.P=1e9,2e10 > /dev/null 2> "$tmp/w$f"; done
grep -q "json or tsv lists each point's" "$tmp/wtext" && ! grep -q "warnings column" "$tmp/wtext" &&
  grep -q "see the warnings column" "$tmp/wtsv" && grep -q 'each point.s "warnings"' "$tmp/wjson"
ok $? "a sweep's warning summary points where each format has them (text: no warnings column)"
# a point that makes the scene invalid (2A > H at points 2 and 4) is refused before any point
# is solved: exit 2, every invalid point named, the batch mode offered, nothing on stdout
"$IMPCONTACT" --sweep surface.amplitude=1e-6,6e-5,2e-6,7e-5 > "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 2 ] && [ ! -s "$tmp/o" ] && grep -q "sweep point 2 (surface.amplitude = 6e-05)" "$tmp/e" &&
  grep -q "2 of 4 sweep points are invalid (points 2, 4) and none was solved" "$tmp/e" && grep -q -- "--batch" "$tmp/e"
ok $? "an invalid sweep point is refused before any solve, naming every invalid point ($(cat "$tmp/e"))"
echo "1..$n"
[ $failed = 0 ]
