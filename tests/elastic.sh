#!/bin/sh
# tests/elastic.sh — an elastic punch (punch.E, punch.nu): the composite plane-strain modulus
# 1/E*_c = (1 - nu^2)/E + (1 - nu_p^2)/E_p in Hertz, in the plane references and in the
# Cauchy term, the boundary layer (t, k) the half-space's own.  TAP output.
#
# Environment: IMPCONTACT  the command-line tool (default ../src/impcontact)
: "${IMPCONTACT:=../src/impcontact}"
n=0; failed=0
ok() { n=$((n+1)); if [ "$1" = 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; failed=$((failed+1)); fi; }
exec < /dev/null
tmp=$(mktemp -d) || exit 99
trap 'rm -rf "$tmp"' EXIT
# value of a top-level JSON member
jv() { sed -n "s/^  \"$1\": \([^,]*\),*$/\1/p" "$2"; }
# relative difference ("none" when a value is missing), and whether it is at most t
rel() { awk -v a="$1" -v b="$2" 'BEGIN { if (a == "" || b == "" || b + 0 == 0) { print "none"; exit }
  d = (a - b) / b; if (d < 0) d = -d; printf "%.2g", d }'; }
below() { [ "$1" != none ] && awk -v x="$1" -v t="$2" 'BEGIN { exit !(x <= t) }'; }
steel="-s material.E=210e9 -s material.nu=0.3"
same="-s punch.E=210e9 -s punch.nu=0.3"

# the same material: E*_c = E*/2 (E* = E/(1 - nu^2))
"$IMPCONTACT" -q -f json $steel $same > "$tmp/e.json"; ok $? "an elastic steel punch on steel solves"
Ec=$(jv E_composite "$tmp/e.json")
e=$(rel "$Ec" "$(awk 'BEGIN { printf "%.17g", 0.5 * 210e9 / (1 - 0.09) }')"); below "$e" 1e-15
ok $? "identical materials halve the composite modulus: E_composite = E*/2 within $e"

# Hertz on the plane boundary: a = sqrt(4 P R / (pi E*_c)), for the cylinder (closed form) and
# through a scheme (solver.method = enriched on the plane boundary: beta0 = 0)
for m in auto enriched; do
  "$IMPCONTACT" -q -f json $steel $same -s surface.profile=none -s solver.method=$m > "$tmp/h.json"
  got=$(jv a0 "$tmp/h.json")
  e=$(rel "$got" "$(awk 'BEGIN { pi = atan2(0, -1); Ec = 1 / ((1 - 0.09) / 210e9 * 2); printf "%.17g", sqrt(4 * 1e5 * 0.01 / (pi * Ec)) }')")
  below "$e" 1e-14; ok $? "Hertz with the composite modulus (method $m): a0 within $e of sqrt(4PR/(pi E*_c))"
done

# the plane boundary sees only E*_c: an elastic punch on steel is a rigid punch on a softer
# half-space of the same E*, for a punch without closed form too (a flat with rounded corners)
flat="-s punch.profile=flat -s punch.flat_halfwidth=5e-5 -s punch.R=0.01 -s surface.profile=none -s solver.tol=1e-4"
"$IMPCONTACT" -q -f json $steel $same $flat > "$tmp/f1.json"
"$IMPCONTACT" -q -f json -s material.E=105e9 -s material.nu=0.3 $flat > "$tmp/f2.json"
e=$(rel "$(jv a0 "$tmp/f1.json")" "$(jv a0 "$tmp/f2.json")"); below "$e" 1e-14
ok $? "flat punch on the plane: elastic on steel = rigid on E = 105 GPa (a0 within $e)"

# the asymmetric contact (a tilted cylinder) on the plane: the Hertz width with E*_c, the
# centre at tilt R whatever the moduli
"$IMPCONTACT" -q -f json $steel $same -s punch.tilt=2e-3 -s surface.profile=none > "$tmp/t.json"
e=$(rel "$(jv a0 "$tmp/t.json")" "$(jv a0 "$tmp/h.json")"); e2=$(rel "$(jv centre "$tmp/t.json")" 2e-5)
below "$e" 1e-12 && below "$e2" 1e-12; ok $? "tilted cylinder on the plane: a0 the composite Hertz width within $e, centre tilt R within $e2"

# on the layer: t and k stay the half-space's, beta0 = a0 E*_c / (8 t)
"$IMPCONTACT" -q -f json $steel > "$tmp/r.json"
[ "$(jv t "$tmp/e.json")" = "$(jv t "$tmp/r.json")" ] && [ "$(jv k "$tmp/e.json")" = "$(jv k "$tmp/r.json")" ]
ok $? "the boundary layer is the half-space's: t and k as for a rigid punch"
b=$(awk -v a="$(jv a0 "$tmp/e.json")" -v E="$Ec" -v t="$(jv t "$tmp/e.json")" 'BEGIN { printf "%.17g", a * E / (8 * t) }')
e=$(rel "$(jv beta0 "$tmp/e.json")" "$b"); below "$e" 1e-14
ok $? "beta0 = a0 E*_c / (8 t) within $e"
a_el=$(jv a0 "$tmp/e.json"); a_r=$(jv a0 "$tmp/r.json")
awk -v a="$a_el" -v b="$a_r" 'BEGIN { exit !(a > b) }'; ok $? "a softer pair of bodies widens the contact ($a_el > $a_r m)"

# the reports say which: the text report's bodies line, the JSON members
"$IMPCONTACT" -q $steel $same > "$tmp/e.txt"
grep -q "elastic punch E = 2.1e+11 Pa, nu = 0.3: composite E\* = " "$tmp/e.txt" && ! "$IMPCONTACT" -q $steel | grep -q "elastic punch"
ok $? "the text report names an elastic punch and its composite modulus (and a rigid one's says nothing)"
[ -n "$(jv E_punch "$tmp/e.json")" ] && [ -n "$(jv nu_punch "$tmp/e.json")" ] && [ -z "$(jv E_punch "$tmp/r.json")" ]
ok $? "JSON: E_punch, nu_punch and E_composite for an elastic punch only"

# input errors
"$IMPCONTACT" -q -s punch.E=210e9 > "$tmp/o" 2> "$tmp/err"; rc=$?
[ $rc = 2 ] && [ ! -s "$tmp/o" ] && grep -q "punch.nu: missing key" "$tmp/err"; ok $? "punch.E without punch.nu: exit 2 naming punch.nu"
"$IMPCONTACT" -q -s punch.E=210e9 -s punch.nu=0.5 > "$tmp/o" 2> "$tmp/err"; rc=$?
[ $rc = 2 ] && grep -q "punch.nu" "$tmp/err"; ok $? "punch.nu = 0.5 is out of range: exit 2"
"$IMPCONTACT" -s punch.nu=0.3 > /dev/null 2> "$tmp/err"
grep -q "punch.nu = 0.3 has no effect: punch.E is not given: the punch is rigid" "$tmp/err"; ok $? "punch.nu alone: a warning, the punch stays rigid"

echo "1..$n"
exit $((failed > 0))
