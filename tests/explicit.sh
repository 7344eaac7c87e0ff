#!/bin/sh
# tests/explicit.sh — impcontact --explicit: the JSON report's "explicit" object and its
# members, the text and TSV reports, the refusals and their exit status.
: "${IMPCONTACT:=../src/impcontact}"
n=0; failed=0
ok() { n=$((n+1)); if [ "$1" = 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; failed=$((failed+1)); fi; }
exec < /dev/null
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$IMPCONTACT" --no-progress --explicit -f json -s explicit.load_curve=2 > "$tmp/j" 2> "$tmp/e"; rc=$?
ok $rc "the default steel scene's comparison in one command (JSON, rc $rc)"
# the object "explicit" on its own line, the model's members before it
line=$(grep '^  "explicit": {' "$tmp/j")
[ -n "$line" ]; ok $? "JSON has the object explicit"
for m in a0 contact_left contact_right spots contact_fraction a_moment p_max p_period_max grid_points \
  error_estimate H_match; do
  printf '%s\n' "$line" | grep -q "[{ ]\"$m\": " ; ok $? "explicit has $m"
done
for m in '"error_estimate": {"a0": ' '"contact_left": ' '"a_moment": ' '"p_period_max": '; do
  printf '%s\n' "$line" | grep -q "$m" ; ok $? "explicit.error_estimate has ${m%%:*}"
done
for m in '"problem": "full"' '"a0": ' '"a_moment": ' '"p_max": ' '"error_estimate": {"lam"'; do
  grep -q "^  $m" "$tmp/j"; ok $? "the model's member ${m%%:*} stays"
done
grep -q '^  "comparison": {"a0": {"model": ' "$tmp/j"; ok $? "JSON has the comparison"
grep -q '"load_curve": \[{"P": 50000, ' "$tmp/j"; ok $? "the load curve starts at P/2"
tail -1 "$tmp/j" | grep -q '^}$'; ok $? "JSON closes"
"$IMPCONTACT" --no-progress --explicit -s explicit.load_curve=0 > "$tmp/t"; rc=$?
[ $rc = 0 ] && grep -q '^explicit solution' "$tmp/t" && grep -q '^  H_match  ' "$tmp/t"
ok $? "text: the explicit section and H_match (rc $rc)"
"$IMPCONTACT" --no-progress --explicit -f tsv -s explicit.load_curve=0 > "$tmp/s"; rc=$?
[ $rc = 0 ] && head -1 "$tmp/s" | grep -q '^quantity	unit	model	explicit	difference	error_estimate$'
ok $? "TSV: the table of quantities (rc $rc)"
"$IMPCONTACT" --no-progress --explicit -f tsv -s explicit.load_curve=0 -s output.pressure=yes > "$tmp/s"; rc=$?
[ $rc = 0 ] && head -1 "$tmp/s" | grep -q '^x_m	p_Pa	p_period_Pa	p_model_Pa$' && [ "$(wc -l < "$tmp/s")" = 1601 ]
ok $? "TSV with output.pressure: the pressures on the 1600 cells (rc $rc)"
# refusals: input errors, exit status 2, the reason named
"$IMPCONTACT" --no-progress --explicit -s surface.profile=none > "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 2 ] && [ ! -s "$tmp/o" ] && grep -q 'surface.profile = none: the explicit solution needs a surface profile' "$tmp/e"
ok $? "no profile: exit 2 with the reason (rc $rc: $(cat "$tmp/e"))"
"$IMPCONTACT" --no-progress --explicit -s model.alpha0=0.3 -s model.beta0=2 > "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 2 ] && grep -q 'nondimensional' "$tmp/e"; ok $? "nondimensional scene: exit 2 (rc $rc: $(cat "$tmp/e"))"
"$IMPCONTACT" --no-progress --explicit -s load.a0=8e-5 > "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 2 ] && grep -q 'load.P' "$tmp/e"; ok $? "simplified problem: exit 2 (rc $rc)"
"$IMPCONTACT" --no-progress --explicit --sweep load.P=1e4,1e5 > "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 2 ] && grep -q 'not with a sweep' "$tmp/e"; ok $? "--explicit with a sweep: usage error (rc $rc)"
"$IMPCONTACT" --no-progress --explicit -s explicit.points_per_period=30 > "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 2 ] && grep -q 'multiple of 4' "$tmp/e"; ok $? "points_per_period not a multiple of 4: exit 2 (rc $rc)"
# --jobs: the explicit solve's FFTW threads (not only batch mode's); --shard still needs --batch
"$IMPCONTACT" --no-progress --explicit --jobs 2 -f json -s explicit.load_curve=0 > "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 0 ] && grep -q '^  "explicit": {"a0": ' "$tmp/o"; ok $? "--explicit --jobs 2 solves (rc $rc)"
"$IMPCONTACT" --no-progress --explicit --shard 1/2 > "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 2 ] && grep -q -- '--shard and --resume need --batch' "$tmp/e"; ok $? "--explicit --shard: usage error (rc $rc)"
"$IMPCONTACT" --jobs 2 > "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 2 ] && grep -q -- '--jobs needs --batch or --explicit' "$tmp/e"; ok $? "--jobs alone: usage error (rc $rc)"
# the progress line: the explicit solve's level and iteration, only when asked (or on a
# terminal); not with standard error a file, as under CI.  The line is redrawn every 0.2 s:
# a solve of about a second (56320 cells) to be sure it shows during the levels
IMPCONTACT_PROGRESS_DELAY=0 "$IMPCONTACT" --progress --explicit -s explicit.load_curve=0 -s explicit.points_per_period=1024 \
  -s surface.period=4e-6 -s surface.amplitude=8e-8 -o "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 0 ] && tr '\r' '\n' < "$tmp/e" | grep -q 'solving the default scene (explicit: level [0-9]*/[0-9]*, [0-9]* cells, iteration [0-9]*, [0-9]* %) \.\.\. [0-9.]* s'
ok $? "--progress: the explicit solve's line names level, cells, iteration and share (rc $rc)"
tail -c 2 "$tmp/e" | od -An -c | grep -q ' \\r'; ok $? "... and is erased at the end"
IMPCONTACT_PROGRESS_DELAY=0 CI=true "$IMPCONTACT" --explicit -s explicit.load_curve=0 -s explicit.points_per_period=256 \
  -o "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 0 ] && [ ! -s "$tmp/e" ]; ok $? "standard error not a terminal (CI=true): nothing on it (rc $rc)"
echo "1..$n"
[ $failed = 0 ]
