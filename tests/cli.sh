#!/bin/sh
# tests/cli.sh — command-line behaviour: default scene, overrides, JSON keys, exit codes.
: "${IMPCONTACT:=../src/impcontact}"
n=0; failed=0
ok() { n=$((n+1)); if [ "$1" = 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; failed=$((failed+1)); fi; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

"$IMPCONTACT" > "$tmp/out" 2> "$tmp/err"; ok $? "default scene exits 0"
grep -q 'a0/a_H' "$tmp/out"; ok $? "default scene prints a0/a_H"
grep -q 'Hertz' "$tmp/out"; ok $? "default scene prints Hertz values beside"

"$IMPCONTACT" --format=json -s model.alpha0=0.5 -s model.beta0=2 -s solver.n=1023 -s solver.method=paper > "$tmp/j" 2>&1; ok $? "paper n=1023 json exits 0"
for key in problem model alpha0 beta0 lam P_over_PH a0_over_aH method n error_estimate time_s stages; do
  grep -q "\"$key\"" "$tmp/j"; ok $? "json has key $key"
done
lam=$(sed -n 's/.*"lam": \([0-9.e+-]*\).*/\1/p' "$tmp/j")
awk -v l="$lam" 'BEGIN{d=(l-1.77027555755)/1.77027555755; if(d<0)d=-d; exit !(d<1e-6)}'; ok $? "paper n=1023: lam $lam within 1e-6 of 1.77027555755"

"$IMPCONTACT" --format=json -s model.alpha0=0.5 -s model.beta0=0 > "$tmp/h" 2>&1; ok $? "beta0 = 0 exits 0"
grep -q '"lam": 1,' "$tmp/h"; ok $? "beta0 = 0 gives lam = 1 exactly"
grep -q '"hertz"' "$tmp/h"; ok $? "beta0 = 0 runs the closed-form Hertz stage"

printf '[model]\nalpha0 = 0.5\nbeta0 = 2\n[solver]\nn = 64\nbogus = 1\n' > "$tmp/bad.scene"
"$IMPCONTACT" "$tmp/bad.scene" > "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 2 ]; ok $? "unknown key exits 2 (got $rc)"
grep -q "bad.scene:6: solver.bogus" "$tmp/e"; ok $? "message names file, line and key: $(cat "$tmp/e")"
[ ! -s "$tmp/o" ]; ok $? "no partial output on error"

"$IMPCONTACT" -s model.alpha0=-1 -s model.beta0=2 > /dev/null 2> "$tmp/e"; rc=$?
[ $rc = 2 ] && grep -q 'model.alpha0' "$tmp/e"; ok $? "negative alpha0 exits 2 naming the key"

"$IMPCONTACT" -s load.a0=1e-4 > /dev/null 2> "$tmp/e"; rc=$?
[ $rc = 0 ]; ok $? "load.a0 override replaces the default load.P (rc $rc) $(cat "$tmp/e")"

printf '[load]\nP = 1e5\na0 = 1e-4\n[material]\nE=1e9\nnu=0.3\n[punch]\nR=1\n' > "$tmp/both.scene"
"$IMPCONTACT" "$tmp/both.scene" > /dev/null 2> "$tmp/e"; rc=$?
[ $rc = 2 ] && grep -q 'conflicts' "$tmp/e"; ok $? "a0 and P together exit 2: $(cat "$tmp/e")"

"$IMPCONTACT" --help > "$tmp/o"; ok $? "--help exits 0"
"$IMPCONTACT" --version | grep -q impcontact; ok $? "--version"
"$IMPCONTACT" --format=xml > /dev/null 2>&1; [ $? = 2 ]; ok $? "bad --format exits 2"
printf '[model]\nalpha0 = 0.5\nbeta0 = 2\n' | "$IMPCONTACT" --format=json - > "$tmp/o"; ok $? "scene from stdin"

echo "1..$n"
[ $failed = 0 ]
