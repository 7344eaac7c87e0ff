#!/bin/sh
# tests/tables.sh — surface tables as instruments and scripts write them: evenly spaced samples
# of one period without the repeated end (the FFT convention) with surface.period given, a
# closing row off by instrument noise, and the refusals that remain.  The reference is the
# analytic sine profile of the default scene (A = 1 um, l = 10 um).  TAP output.
#
# Environment: IMPCONTACT  the command-line tool (default ../src/impcontact)
: "${IMPCONTACT:=../src/impcontact}"
n=0; failed=0
ok() { n=$((n+1)); if [ "$1" = 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; failed=$((failed+1)); fi; }
exec < /dev/null
tmp=$(mktemp -d) || exit 99
trap 'rm -rf "$tmp"' EXIT
a0() { sed -n 's/^  "a0": \([^,]*\),$/\1/p'; }
# sine samples: table N CLOSED OFFSET (the last row's error, m)
table() { awk -v N="$1" -v closed="$2" -v off="$3" 'BEGIN { pi = atan2(0, -1); l = 1e-5; A = 1e-6
  for (i = 0; i < N + closed; i++) { x = i * l / N; y = A * (1 - cos(2 * pi * x / l)); if (i == N) y += off
    printf "%.15e %.15e\n", x, y } }'; }
ref=$("$IMPCONTACT" -q -f json | a0)
rel() { awk -v a="$1" -v b="$2" 'BEGIN { d = (a - b) / b; if (d < 0) d = -d; printf "%.2g", d }'; }
below() { awk -v x="$1" -v t="$2" 'BEGIN { exit !(x <= t) }'; }

table 64 0 0 > "$tmp/fft.tab"
got=$("$IMPCONTACT" -q -f json -s surface.profile=table -s surface.table="$tmp/fft.tab" -s surface.period=1e-5 | a0)
e=$(rel "$got" "$ref"); below "$e" 1e-10
ok $? "64 evenly spaced samples over [0, l), no repeated end, surface.period = l: a0 within $e of the analytic sine's"

table 64 1 1e-9 > "$tmp/noisy.tab"
got=$("$IMPCONTACT" -q -f json -s surface.profile=table -s surface.table="$tmp/noisy.tab" | a0)
e=$(rel "$got" "$ref"); below "$e" 1e-9
ok $? "a closing row 1 nm off (5e-4 of the range) is accepted: a0 within $e of the analytic sine's"

table 64 1 2e-7 > "$tmp/off.tab"
"$IMPCONTACT" -q -s surface.profile=table -s surface.table="$tmp/off.tab" > "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 2 ] && [ ! -s "$tmp/o" ] && grep -q "differs from the first .* by more than 1 % of the table's range" "$tmp/e"
ok $? "a closing row 10 % of the range off is refused, naming the rule (exit $rc)"

"$IMPCONTACT" -q -s surface.profile=table -s surface.table="$tmp/fft.tab" -s surface.period=1.1e-5 > "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 2 ] && grep -q "must cover exactly one period" "$tmp/e"
ok $? "the same samples with another surface.period are refused (exit $rc)"

# a scene that gives no period: evenly spaced samples that do not close cannot be told apart
# from one period without its end, so they are refused with the remedy
cp "$tmp/fft.tab" "$tmp/open.tab"
printf '[material]\nE = 210e9\nnu = 0.3\n[punch]\nR = 0.01\n[load]\nP = 1e5\n[surface]\nprofile = table\ntable = open.tab\nH = 1e-4\n' > "$tmp/open.scene"
"$IMPCONTACT" -q "$tmp/open.scene" > "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 2 ] && grep -q "need surface.period = n dx" "$tmp/e"
ok $? "without surface.period an evenly spaced open table is refused with the remedy (exit $rc)"
printf 'period = 1e-5\n' >> "$tmp/open.scene"
got=$("$IMPCONTACT" -q -f json "$tmp/open.scene" | a0)
e=$(rel "$got" "$ref"); below "$e" 1e-10
ok $? "... and with surface.period = 1e-5 in the scene it is solved (a0 within $e)"

# a scan longer than one period, as a profilometer writes it: 5.3 periods from an arbitrary
# start, 50 samples per period (the spacing does not divide l), a tilt of 2e-3 and +-2 nm of
# noise; surface.fold averages its 5 whole periods, surface.detrend removes the tilt
scan() { awk -v tilt="$1" -v noise="$2" 'BEGIN { pi = atan2(0, -1); l = 1e-5; A = 1e-6; srand(7)
  for (i = 0; i < 265; i++) { x = 3.3e-6 + i * l / 50.3; y = A * (1 - cos(2 * pi * x / l)) + tilt * x
    y += noise * (2 * rand() - 1); printf "%.15e %.15e\n", x, y } }'; }
scan 0 0 > "$tmp/scan.tab"
got=$("$IMPCONTACT" -q -f json -s surface.profile=table -s surface.table="$tmp/scan.tab" -s surface.period=1e-5 -s surface.fold=yes | a0)
e=$(rel "$got" "$ref"); below "$e" 1e-6
ok $? "a clean scan of 5.3 periods, folded: a0 within $e of the analytic sine's"
scan 2e-3 2e-9 > "$tmp/tilted.tab"
scan 1e-2 0 > "$tmp/steep.tab" # its periods end 1e-7 m (5 % of the range) from where they start
"$IMPCONTACT" -q -s surface.profile=table -s surface.table="$tmp/steep.tab" -s surface.period=1e-5 -s surface.fold=yes > "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 2 ] && [ ! -s "$tmp/o" ] && grep -q "does not close.*surface.detrend = yes" "$tmp/e"
ok $? "a scan tilted by 1e-2 folded without detrend does not close: refused with the remedy (exit $rc)"
got=$("$IMPCONTACT" -q -f json -s surface.profile=table -s surface.table="$tmp/tilted.tab" -s surface.period=1e-5 -s surface.fold=yes -s surface.detrend=yes | a0)
e=$(rel "$got" "$ref"); below "$e" 1e-4
ok $? "the tilted, noisy scan folded and detrended: a0 within $e of the analytic sine's"
sed 's/^table = open.tab$/table = scan.tab\nfold = yes/; /^period/d' "$tmp/open.scene" > "$tmp/fold.scene"
"$IMPCONTACT" -q "$tmp/fold.scene" > "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 2 ] && grep -q "surface.period" "$tmp/e"; ok $? "surface.fold without surface.period is refused naming it (exit $rc: $(cat "$tmp/e"))"
"$IMPCONTACT" -q -s surface.profile=table -s surface.table="$tmp/scan.tab" -s surface.period=1e-4 -s surface.fold=yes > "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 2 ] && grep -q "less than one surface.period" "$tmp/e"; ok $? "a scan shorter than one period is refused (exit $rc)"
# one tilted period whose last row repeats the first: detrend removes the ramp through the ends
awk 'BEGIN { pi = atan2(0, -1); l = 1e-5; A = 1e-6
  for (i = 0; i <= 64; i++) { x = i * l / 64; printf "%.15e %.15e\n", x, A * (1 - cos(2 * pi * x / l)) + 1e-2 * x } }' > "$tmp/ramp.tab"
got=$("$IMPCONTACT" -q -f json -s surface.profile=table -s surface.table="$tmp/ramp.tab" -s surface.detrend=yes | a0)
e=$(rel "$got" "$ref"); below "$e" 1e-10
ok $? "one tilted period, detrended: a0 within $e of the analytic sine's"
echo "1..$n"
exit $((failed > 0))
