#!/bin/sh
# tests/premises.sh — warnings on absurd physics: modulus, load, a0 against R, p_max against E.
: "${IMPCONTACT:=../src/impcontact}"
n=0; failed=0
ok() { n=$((n+1)); if [ "$1" = 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; failed=$((failed+1)); fi; }
exec < /dev/null # whatever the harness's stdin holds, no note on it here
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
warnings() { sed -n 's/^  "warnings": \[\(.*\)\]$/\1/p' "$1"; }

# ---- the issue's reproductions on the default scene
# E = 70 (GPa typed into a key in Pa): the solve takes many seconds, the
# warning must come before it.  The forced progress line (shown at once with
# the delay 0) marks the start of the solve; wait for it, then stop the solve.
IMPCONTACT_PROGRESS_DELAY=0 "$IMPCONTACT" --progress -s material.E=70 > /dev/null 2> "$tmp/e70" & pid=$!
i=0
while [ $i -lt 600 ] && ! grep -q 'solving' "$tmp/e70" && kill -0 $pid 2> /dev/null; do
  sleep 0.1; i=$((i+1))
done
kill $pid 2> /dev/null; wait $pid 2> /dev/null
head -1 "$tmp/e70" | grep -q "warning: the elastic modulus E = 70 Pa .*did you mean 70 GPa (7e+10 Pa)"
ok $? "-s material.E=70 warns first, naming the likely slip: $(head -1 "$tmp/e70")"
w=$(grep -n 'elastic modulus' "$tmp/e70" | head -1 | cut -d: -f1); s=$(grep -n 'solving' "$tmp/e70" | head -1 | cut -d: -f1)
[ -n "$w" ] && [ -n "$s" ] && [ "$w" -lt "$s" ]; ok $? "... before the long solve starts (warning on line $w, solve on line $s)"

# The same physics at a load scaled with E solves at once: the answer's warnings.
"$IMPCONTACT" --format=json -s material.E=70 -s load.P=0.0333 > "$tmp/j" 2> "$tmp/e"; rc=$?
w=$(warnings "$tmp/j")
[ $rc = 0 ] && case "$w" in *"elastic modulus E = 70 Pa"*"a0 > R/10"*"p_max > E/100"*) true;; *) false;; esac
ok $? "E = 70 Pa: JSON warnings name the modulus, a0 > R/10 and p_max > E/100 (rc $rc)"
[ "$(grep -c 'elastic modulus' "$tmp/e")" = 1 ]
ok $? "the early warning is not repeated after the solve ($(grep -c 'elastic modulus' "$tmp/e") times)"

"$IMPCONTACT" --format=json -s load.P=2e10 > "$tmp/j" 2> "$tmp/e"; rc=$?
w=$(warnings "$tmp/j")
[ $rc = 0 ] && case "$w" in *"load P = 2e+10 N/m is 9.52 times E R"*"a0 > R/10"*"p_max > E/100"*) true;; *) false;; esac
ok $? "load.P = 2e10: the load, a0 against R and p_max against E are warned of (rc $rc)"
grep -q 'warning: the load P = 2e+10' "$tmp/e"; ok $? "... on standard error too"

# ---- the other ends, and silence where the physics is sound
"$IMPCONTACT" -s material.E=1e14 > /dev/null 2> "$tmp/e"
grep -q 'E = 1e+14 Pa is orders of magnitude above' "$tmp/e"; ok $? "E = 1e14 Pa: above any solid"
"$IMPCONTACT" -s surface.profile=none -s load.P=1e-12 > /dev/null 2> "$tmp/e"
grep -q 'a_H = 2.35e-13 m, below atomic dimensions' "$tmp/e"; ok $? "load.P = 1e-12: a contact below atomic size"
"$IMPCONTACT" -s load.a0=1e-10 > /dev/null 2> "$tmp/e"
grep -q 'load.a0 = 1e-10 m is below atomic dimensions' "$tmp/e"; ok $? "load.a0 = 1e-10 m: below atomic size"
: > "$tmp/e" # emptied here, not by the child: the loop must not see the last test's warning
"$IMPCONTACT" -s material.mu=30 > /dev/null 2> "$tmp/e" & pid=$!
i=0; while [ $i -lt 600 ] && ! grep -q warning "$tmp/e" && kill -0 $pid 2> /dev/null; do sleep 0.1; i=$((i+1)); done
kill $pid 2> /dev/null; wait $pid 2> /dev/null
grep -q 'E = 78 Pa' "$tmp/e"; ok $? "material.mu = 30 Pa is judged by its E = 2 mu (1 + nu)"
"$IMPCONTACT" > /dev/null 2> "$tmp/e"; rc=$?
[ $rc = 0 ] && [ ! -s "$tmp/e" ]; ok $? "the default steel scene raises no warning: $(cat "$tmp/e")"
"$IMPCONTACT" -s material.E=1e6 -s load.P=1 > /dev/null 2> "$tmp/e"; rc=$?
! grep -q 'elastic modulus\|a0 > R/10\|p_max > E/100' "$tmp/e"
ok $? "rubber (E = 1e6 Pa) at a light load: no premise warning"
"$IMPCONTACT" -q --format=json -s load.P=2e10 > "$tmp/j" 2> "$tmp/e"
[ ! -s "$tmp/e" ] && warnings "$tmp/j" | grep -q 'load P'; ok $? "-q silences stderr, JSON keeps the warnings"
"$IMPCONTACT" --no-progress --format=json -s load.P=0.0333 --sweep material.E=70,2.1e11 > "$tmp/j" 2> "$tmp/e"; rc=$?
[ $rc = 0 ] && [ "$(grep -c 'elastic modulus E = 70 Pa' "$tmp/j")" = 1 ]
ok $? "a sweep row carries the premise warning of its own point (rc $rc)"

# ---- punches other than the cylinder: the slope of the profile at the contact's ends, not
# a0 against R (a flat's R is its corners' radius: (a0 - b)/R = 0.05 here)
"$IMPCONTACT" -q --format=json -s punch.profile=flat -s punch.flat_halfwidth=5e-4 -s punch.R=5e-4 \
  -s load.P=1e6 -s solver.tol=1e-3 > "$tmp/j" 2> /dev/null
w=$(warnings "$tmp/j")
case "$w" in *"a0 > R/10"*|*"punch's slope"*) false;; *) true;; esac
ok $? "a flat punch (b = R = 0.5 mm, a0 = 0.525 mm): no warning of a0 against its corner radius"
"$IMPCONTACT" -q --format=json -s punch.profile=power -s punch.exponent=1 -s punch.coefficient=0.2 \
  -s solver.tol=1e-3 > "$tmp/j" 2> /dev/null
w=$(warnings "$tmp/j")
case "$w" in *"punch's slope at the contact's ends, 0.2, is not small"*) true;; *) false;; esac
ok $? "a wedge of slope 0.2: its slope is warned of"

# ---- the model's own baseline: the same layer under a flat boundary (output.flat_layer)
"$IMPCONTACT" -q --format=json > "$tmp/j" 2> /dev/null
"$IMPCONTACT" -q --format=json -s surface.amplitude=0 -s output.flat_layer=no > "$tmp/j0" 2> /dev/null
fl=$(sed -n 's/^  "a0_flat_layer": \([^,]*\),$/\1/p' "$tmp/j"); z=$(sed -n 's/^  "a0": \([^,]*\),$/\1/p' "$tmp/j0")
[ -n "$fl" ] && [ "$fl" = "$z" ]
ok $? "the default scene's a0_flat_layer ($fl m) is the a0 of the same scene at surface.amplitude = 0 ($z m)"
"$IMPCONTACT" -q > "$tmp/t" 2> /dev/null
grep -q "^  flat layer       a0 = 9.007097041e-05 m: the same layer of depth H under a flat boundary" "$tmp/t" &&
  grep -q "undulations move a0 by +0.258 %, the layer alone +21.3 % from Hertz" "$tmp/t" &&
  grep -q "so surface.H and surface.decay, not the undulations, make most of" "$tmp/t"
ok $? "the text report gives the flat-layer baseline, and says the layer, not the 1 um undulations, makes most of a0/a_H"
"$IMPCONTACT" -q --format=json "${srcdir:-$(dirname "$0")/..}/examples/measured.scene" > "$tmp/j" 2> /dev/null
"$IMPCONTACT" -q --format=json -s surface.profile=sine -s surface.amplitude=0 -s surface.period=1e-5 -s output.flat_layer=no \
  "${srcdir:-$(dirname "$0")/..}/examples/measured.scene" > "$tmp/j0" 2> /dev/null
fl=$(sed -n 's/^  "a0_flat_layer": \([^,]*\),$/\1/p' "$tmp/j"); z=$(sed -n 's/^  "a0": \([^,]*\),$/\1/p' "$tmp/j0")
[ -n "$fl" ] && [ "$fl" = "$z" ]
ok $? "a table profile's baseline is the flat boundary over the same layer ($fl m)"
"$IMPCONTACT" -q --format=json -s output.flat_layer=no > "$tmp/j" 2> /dev/null
! grep -q a0_flat_layer "$tmp/j"; ok $? "output.flat_layer = no leaves it out"

echo "1..$n"
[ $failed = 0 ]
