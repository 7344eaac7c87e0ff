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
lam=$(sed -n 's/^  "lam": \([0-9.e+-]*\).*/\1/p' "$tmp/j")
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

# the issue's own check: the default method at n = 1023
"$IMPCONTACT" --format=json -s model.alpha0=0.5 -s model.beta0=2 -s solver.n=1023 > "$tmp/j2" 2>&1
lam=$(sed -n 's/^  "lam": \([0-9.e+-]*\).*/\1/p' "$tmp/j2")
awk -v l="$lam" 'BEGIN{d=(l-1.77027555755)/1.77027555755; if(d<0)d=-d; exit !(d<1e-6)}'; ok $? "default method n=1023: lam $lam within 1e-6 of 1.77027555755"
"$IMPCONTACT" --format=json -s model.alpha0=0.5 -s model.beta0=2 -s solver.tol=1e-10 > "$tmp/j3" 2>&1
lam=$(sed -n 's/^  "lam": \([0-9.e+-]*\).*/\1/p' "$tmp/j3")
awk -v l="$lam" 'BEGIN{d=(l-1.77027555755)/1.77027555755; if(d<0)d=-d; exit !(d<1e-10)}'; ok $? "solver.tol=1e-10: lam $lam reproduces 1.77027555755 to 1e-10"
"$IMPCONTACT" --format=json -s model.alpha0=0.1 -s model.beta0=0.5 -s solver.tol=1e-10 > "$tmp/j3" 2>&1
lam=$(sed -n 's/^  "lam": \([0-9.e+-]*\).*/\1/p' "$tmp/j3"); p0=$(sed -n 's/^  "pstar_max": \([0-9.e+-]*\).*/\1/p' "$tmp/j3")
awk -v l="$lam" -v p="$p0" 'BEGIN{d=(l-1.01873168696)/1.01873168696; if(d<0)d=-d; e=(p-0.63841754834)/0.63841754834; if(e<0)e=-e; exit !(d<1e-10 && e<1e-10)}'
ok $? "solver.tol=1e-10: (0.1, 0.5) lam $lam and p*(0) $p0 reproduce doc/theory.md 5 to 1e-10"

# ---- -o FILE writes atomically: complete on success, untouched on failure
"$IMPCONTACT" -o "$tmp/out.json" --format=json -s model.alpha0=0.5 -s model.beta0=2 > "$tmp/stdout"; rc=$?
[ $rc = 0 ] && [ ! -s "$tmp/stdout" ] && grep -q '"lam"' "$tmp/out.json" && tail -1 "$tmp/out.json" | grep -q '^}'
ok $? "-o FILE: the report goes to FILE, complete, nothing on stdout"
cp "$tmp/out.json" "$tmp/before.json"
"$IMPCONTACT" -o "$tmp/out.json" -s model.alpha0=0.5 -s model.beta0=2 -s solver.tol=1e-12 -s solver.n_max=16 2> "$tmp/e"; rc=$?
[ $rc = 1 ] && cmp -s "$tmp/out.json" "$tmp/before.json"; ok $? "-o FILE: a solver failure (exit $rc) leaves the existing file untouched"
"$IMPCONTACT" -o "$tmp/new.json" -s model.alpha0=-1 -s model.beta0=2 2> /dev/null; rc=$?
[ $rc = 2 ] && [ ! -e "$tmp/new.json" ]; ok $? "-o FILE: an input error (exit $rc) creates no file"
[ -z "$(ls "$tmp" | grep 'tmp[A-Za-z0-9]\{6\}$')" ]; ok $? "-o FILE: no temporary file left behind"
"$IMPCONTACT" -o "$tmp/no/such/dir/x.json" > /dev/null 2> "$tmp/e"; rc=$?
[ $rc != 0 ] && grep -q 'cannot create output file' "$tmp/e"; ok $? "-o into a missing directory fails with a message (exit $rc)"

# ---- stages: the scene decides what runs
stages() { "$IMPCONTACT" --format=json "$@" 2>/dev/null | sed -n 's/^  "stages": \[\(.*\)\],*$/\1/p'; }
st=$(stages -s surface.profile=none)
case "$st" in *'"hertz"'*) case "$st" in *discretisation*|*newton*|*microgeometry*) false;; *) true;; esac;; *) false;; esac
ok $? "plane boundary: closed-form Hertz, no matrix, no Newton, no averaging ($st)"
st=$(stages -s model.alpha0=0.5 -s model.beta0=0)
case "$st" in *'"hertz"'*) case "$st" in *discretisation*) false;; *) true;; esac;; *) false;; esac
ok $? "beta0 = 0: closed-form Hertz ($st)"
st=$(stages)
case "$st" in *microgeometry*newton*) true;; *) false;; esac
ok $? "default scene: averaging and Newton run ($st)"
st=$(stages -s load.a0=1e-4)
case "$st" in *microgeometry*linear-solve*) case "$st" in *newton*) false;; *) true;; esac;; *) false;; esac
ok $? "prescribed a0: no Newton ($st)"
printf '[material]\nE = 210e9\nnu = 0.3\n[punch]\nR = 0.01\n[load]\nP = 1e5\n[layer]\nt = 1.3e6\nk = 2.8e15\n' > "$tmp/tk.scene"
st=$(stages "$tmp/tk.scene")
case "$st" in *microgeometry*) false;; *newton*) true;; *) false;; esac
ok $? "[layer] t, k given: no averaging ($st)"
printf '[material]\nE = 210e9\nnu = 0.3\n[punch]\nR = 0.01\n[load]\nP = 1e5\n[layer]\nt = 0\nk = 2.8e15\n' > "$tmp/w.scene"
"$IMPCONTACT" --format=json "$tmp/w.scene" > "$tmp/w.json" 2>&1
grep -q '"model": "winkler"' "$tmp/w.json" && grep -q '"method": "winkler"' "$tmp/w.json" && ! grep -q '"alpha0"' "$tmp/w.json"
ok $? "t = 0: the Winkler path, no exponential kernel (no alpha0)"
"$IMPCONTACT" "$tmp/tk.scene" > "$tmp/t.txt" 2>&1
! grep -q 'micro-geometry' "$tmp/t.txt" && ! grep -q 'p (Pa)' "$tmp/t.txt" && grep -q 'given' "$tmp/t.txt"
ok $? "text output shows only what the scene asked for (no averaging line, no pressure table)"
"$IMPCONTACT" -s output.pressure=yes -s output.points=5 "$tmp/tk.scene" > "$tmp/t.txt" 2>&1
[ "$(grep -c 'e-0' "$tmp/t.txt")" -ge 5 ] && grep -q 'p (Pa)' "$tmp/t.txt"
ok $? "output.pressure = yes adds the pressure table to the text output"

# ---- the Winkler model is the limit t -> 0 of the two-parameter model (a0 prescribed)
lam() { "$IMPCONTACT" --format=json -s material.E=210e9 -s material.nu=0.3 -s punch.R=0.01 -s load.a0=1e-4 -s layer.k=2.8e15 -s layer.t="$1" | sed -n 's/^  "lam": \([^,]*\),/\1/p'; }
lw=$(lam 0); l5=$(lam 1e5); l4=$(lam 1e4); l3=$(lam 1e3)
awk -v w="$lw" -v a="$l5" -v b="$l4" -v c="$l3" 'BEGIN{d1=w-a; d2=w-b; d3=w-c; exit !(d1>0 && d2>0 && d3>0 && d2<0.6*d1 && d3<0.6*d2 && d3<0.05*w)}'
ok $? "t = 1e5, 1e4, 1e3 N/m: lam = $l5, $l4, $l3 approaches the Winkler lam = $lw"

# ---- the asymmetric contact's TSV plane column: the tilted plane contact's pressure (solved
# with the layer off), finite and carrying the load P = 1e5 N/m (trapezoid over 2001 samples)
"$IMPCONTACT" -f tsv -s output.points=2001 "${srcdir:-.}/examples/moment-flat.scene" > "$tmp/mf.tsv" 2> "$tmp/e"; rc=$?
res=$(awk 'NR>1{if($3=="nan")bad=1; if(NR>2)I+=($1-x)*($3+q)/2; x=$1;q=$3} END{d=(I-1e5)/1e5; if(d<0)d=-d; printf "%s %.8g %d", bad?"nan":"finite", I, (!bad && d<1e-4)}' "$tmp/mf.tsv")
[ $rc = 0 ] && [ "${res##* }" = 1 ]; ok $? "moment-loaded flat: the TSV plane column is the plane contact's pressure ($res: its integral against P)"

echo "1..$n"
[ $failed = 0 ]
