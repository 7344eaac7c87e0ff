#!/bin/sh
# tests/ux.sh — what a user reads and sees: the example scene, reports, tables, sweeps over
# choice keys, CSV tables, --list-keys, unused-key warnings.  TAP output.
: "${IMPCONTACT:=../src/impcontact}"
: "${srcdir:=..}"
n=0; failed=0
ok() { n=$((n+1)); if [ "$1" = 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; failed=$((failed+1)); fi; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
notime() { sed 's/^\(  time  *\).*/\1T/'; }

# ---- examples/steel.scene is the built-in default scene written out
"$IMPCONTACT" -q | notime > "$tmp/def"
"$IMPCONTACT" -q "$srcdir/examples/steel.scene" | notime > "$tmp/steel"
cmp -s "$tmp/def" "$tmp/steel"; ok $? "examples/steel.scene gives the default scene's report ($(wc -l < "$tmp/steel" | tr -d ' ') lines)"

# ---- text reports carry the warnings (also in a file written with -o)
"$IMPCONTACT" -q -s load.P=100 -o "$tmp/r.txt"; rc=$?
[ $rc = 0 ] && grep -q '^  warning  *period l = 1e-05 m is not small against the contact half-width' "$tmp/r.txt"
ok $? "text report (-o r.txt) includes the premise warning (rc $rc)"

# ---- sweep tables: shortest round-trip values, units in headers, one format per column
"$IMPCONTACT" -q -f tsv --sweep model.alpha0=0:0.2:5 -s model.beta0=2 > "$tmp/a.tsv"
cut -f1 "$tmp/a.tsv" | tr '\n' ' ' > "$tmp/col"
[ "$(cat "$tmp/col")" = "model.alpha0 0 0.05 0.1 0.15 0.2 " ]; ok $? "swept values as written: $(cat "$tmp/col")"
"$IMPCONTACT" -q -f tsv --sweep load.P=0.05,100,1e5,1e8 > "$tmp/p.tsv"
head -1 "$tmp/p.tsv" | tr '\t' '\n' > "$tmp/h"
for c in load.P_N_per_m a0_m a_H_m P_N_per_m p_max_Pa p_H_max_Pa t_N_per_m k_Pa_per_m ell_m E_Pa R_m time_s; do
  grep -qx "$c" "$tmp/h"; ok $? "sweep TSV header has $c"
done
[ "$(cut -f1 "$tmp/p.tsv" | tr '\n' ' ')" = "load.P_N_per_m 0.05 100 100000 100000000 " ]
ok $? "load.P = 0.05 and 1e8 print as written ($(cut -f1 "$tmp/p.tsv" | tr '\n' ' '))"
"$IMPCONTACT" -q --sweep load.P=1e2:1e8:7:log > "$tmp/p.txt"
awk 'NR == 2 { for (i = 1; i <= NF; i++) c[$i] = i }
     NR > 2 { if ($c["error_estimate.lam"] !~ /^[0-9]\.[0-9]e-[0-9][0-9]$/) bad = bad " est:" $c["error_estimate.lam"]
              if ($c["time_s"] !~ /^[0-9]\.[0-9][0-9]e[-+][0-9][0-9]$/) bad = bad " time:" $c["time_s"]
              if ($c["lam"] !~ /^[0-9]\.[0-9]+$/ || length($c["lam"]) != 14) bad = bad " lam:" $c["lam"]
              if ($c["a0_m"] !~ /^[0-9]\.[0-9]+e-[0-9][0-9]$/ || length($c["a0_m"]) != 16) bad = bad " a0:" $c["a0_m"] }
     END { if (bad != "") { print bad; exit 1 } }' "$tmp/p.txt" > "$tmp/bad"
ok $? "text sweep table: one number format per column $(cat "$tmp/bad")"

"$IMPCONTACT" -q -f json --sweep load.P=1e3,1e5 > "$tmp/u.json"
grep -q '^{"problem": "full", "units": {"load.P": "N/m", "a0": "m", .*"p_max": "Pa"' "$tmp/u.json"
ok $? "JSON sweep lists the units of its keys once"

# ---- JSON pressure in physical units beside p* for physical scenes
"$IMPCONTACT" -q -f json -s output.pressure=yes -s output.points=5 > "$tmp/j"
"$IMPCONTACT" -q -f tsv -s output.points=5 | awk 'NR > 1 { print $1 }' > "$tmp/x.tsv"
sed -n 's/.*"pressure_physical": {"x_m": \[\([^]]*\)\], "p_Pa": \[\([^]]*\)\]}.*/\1/p' "$tmp/j" | tr ',' '\n' |
  awk '{ printf "%.10g\n", $1 }' > "$tmp/x.json"
[ -s "$tmp/x.json" ] && cmp -s "$tmp/x.json" "$tmp/x.tsv" && grep -q '"pressure": \[\[-1, 0\]' "$tmp/j"
ok $? "JSON pressure_physical.x_m equals the TSV's x_m, pressure [s, p*] kept"
"$IMPCONTACT" -q -f json -s model.alpha0=0.5 -s model.beta0=2 -s output.pressure=yes > "$tmp/jn"
! grep -q pressure_physical "$tmp/jn"; ok $? "nondimensional scenes have no pressure_physical"

# ---- sweeps over choice keys
"$IMPCONTACT" -q -f tsv --sweep surface.profile=sine,triangle > "$tmp/c.tsv"; rc=$?
[ $rc = 0 ] && [ "$(cut -f1 "$tmp/c.tsv" | tr '\n' ' ')" = "surface.profile sine triangle " ]
ok $? "--sweep surface.profile=sine,triangle: two rows named by the choice (rc $rc)"
a=$(awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "a0_m") c = i } NR == 3 { print $c }' "$tmp/c.tsv")
b=$("$IMPCONTACT" -q -f json -s surface.profile=triangle | sed -n 's/^  "a0": \(.*\),$/\1/p')
[ -n "$a" ] && awk -v a="$a" -v b="$b" 'BEGIN { d = (a - b) / b; exit !(d < 1e-9 && d > -1e-9) }'
ok $? "the triangle row is the single solve (a0 $a, $b)"
"$IMPCONTACT" -q -f json --sweep solver.method=enriched,spectral -s model.alpha0=0.5 -s model.beta0=2 > "$tmp/c.json"
grep -q '"solver.method": "spectral"' "$tmp/c.json"; ok $? "JSON sweep rows carry the choice as a string"

# ---- profile tables: CSV, a header line
awk '!/^#/ { printf "%s,%s\n", $1, $2 }' "$srcdir/examples/measured.tab" > "$tmp/m.csv"
{ echo "x1_m,h0_m"; cat "$tmp/m.csv"; } > "$tmp/mh.csv"
want=$("$IMPCONTACT" -q "$srcdir/examples/measured.scene" | grep 'a0/a_H')
for t in m.csv mh.csv; do
  sed "s|measured.tab|$tmp/$t|" "$srcdir/examples/measured.scene" > "$tmp/s.scene"
  got=$("$IMPCONTACT" -q "$tmp/s.scene" 2>&1 | grep 'a0/a_H')
  [ -n "$want" ] && [ "$got" = "$want" ]; ok $? "table $t (CSV$( [ $t = mh.csv ] && echo ', header line')) gives the blank-separated table's answer"
done

# ---- --list-keys shows units
"$IMPCONTACT" --list-keys > "$tmp/keys"
grep -q '^material.E  *Pa  ' "$tmp/keys" && grep -q '^load.P  *N/m  ' "$tmp/keys" &&
  grep -q '^model.alpha0  *-  ' "$tmp/keys"; ok $? "--list-keys has a unit column (Pa, N/m, - for dimensionless)"

# ---- keys that the scene makes irrelevant
"$IMPCONTACT" -s surface.profile=none -s surface.amplitude=2e-6 > "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 0 ] && grep -q 'warning: -s: surface.amplitude = 2e-6 has no effect: the surface is plane' "$tmp/e"
ok $? "surface.amplitude with profile = none warns (rc $rc): $(cat "$tmp/e")"
printf '0 0\n2.5e-6 1e-6\n5e-6 2e-6\n7.5e-6 1e-6\n1e-5 0\n' > "$tmp/t.tab"
"$IMPCONTACT" -q -f json -s surface.profile=table -s surface.table="$tmp/t.tab" -s surface.amplitude=1e-6 > "$tmp/j" 2>&1
grep -q 'surface.amplitude = 1e-6 has no effect: surface.profile = table' "$tmp/j"
ok $? "surface.amplitude with profile = table: a warning in JSON"
"$IMPCONTACT" -s surface.amplitude=1e-6 > /dev/null 2> "$tmp/e"
! grep -q 'no effect' "$tmp/e"; ok $? "no such warning when the key is used"

# ---- the docs checker itself: a stale block fails, times and wrapping do not
mkdir -p "$tmp/doc/man"
ver=$("$IMPCONTACT" -V)
printf '<!-- docs-check -->\n```\n$ impcontact -V\n%s\n```\n' "$ver" > "$tmp/doc/README.md"
printf '.\\" docs-check\n.EX\n$ impcontact \\-s model.alfa0=1\nimpcontact: \\-s: model.alfa0 = 1:\nunknown key (did you mean\nmodel.alpha0?)\n.EE\n' > "$tmp/doc/man/x.1"
DOCS_FILES="README.md man/x.1" srcdir="$tmp/doc" TOP_BUILDDIR="${TOP_BUILDDIR:-..}" sh "$srcdir/tests/docs-check.sh" > "$tmp/dc" 2>&1
ok $? "docs-check passes current output (wrapped roff included): $(grep -c '^ok' "$tmp/dc") ok"
printf '<!-- docs-check -->\n```\n$ impcontact -s model.alpha0=0.5 -s model.beta0=2\nimpcontact: simplified problem\n```\n' > "$tmp/doc/README.md"
DOCS_FILES=README.md srcdir="$tmp/doc" TOP_BUILDDIR="${TOP_BUILDDIR:-..}" sh "$srcdir/tests/docs-check.sh" > "$tmp/dc" 2>&1
[ $? != 0 ] && grep -q '^not ok 1 .*stale' "$tmp/dc"; ok $? "docs-check fails on a stale block"
cp "$tmp/doc/README.md" "$tmp/doc/stale.md"
DOCS_FILES=README.md srcdir="$tmp/doc" TOP_BUILDDIR="${TOP_BUILDDIR:-..}" sh "$srcdir/tests/docs-check.sh" --update > /dev/null 2>&1
grep -q '^  lam = P_H/P  ' "$tmp/doc/README.md" && DOCS_FILES=README.md srcdir="$tmp/doc" \
  TOP_BUILDDIR="${TOP_BUILDDIR:-..}" sh "$srcdir/tests/docs-check.sh" > /dev/null 2>&1
ok $? "docs-check --update rewrites the stale block, which then passes"

# the digits a library may move pass, a stale answer (6e-11 relative, the issue's
# 1.770275557654 for 1.770275557542) fails
c='impcontact -s model.alpha0=0.5 -s model.beta0=2 -s solver.tol=1e-10 | grep "lam ="'
got=$("$IMPCONTACT" -s model.alpha0=0.5 -s model.beta0=2 -s solver.tol=1e-10 | grep "lam =")
for f in 1.0000000000001 1.00000000006; do
  bumped=$(printf '%s\n' "$got" | awk -v f=$f '{ k = index($0, $NF); print substr($0, 1, k - 1) sprintf("%.15g", $NF * f) }')
  printf '<!-- docs-check -->\n```\n$ %s\n%s\n```\n' "$c" "$bumped" > "$tmp/doc/README.md"
  DOCS_FILES=README.md srcdir="$tmp/doc" TOP_BUILDDIR="${TOP_BUILDDIR:-..}" sh "$srcdir/tests/docs-check.sh" > "$tmp/dc" 2>&1
  echo "$? $f" >> "$tmp/dcs"
done
[ "$(cat "$tmp/dcs")" = "0 1.0000000000001
1 1.00000000006" ]; ok $? "docs-check: a value 1e-13 off passes, one 6e-11 off is stale ($(tr '\n' ' ' < "$tmp/dcs"))"

echo "1..$n"
[ $failed = 0 ]
