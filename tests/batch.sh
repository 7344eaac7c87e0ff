#!/bin/sh
# tests/batch.sh — impcontact --batch: JSON Lines in and out, the same bytes for every --jobs,
# shards, --resume over a torn line, malformed lines, TSV, -o, option errors, and the
# examples (study generator, Slurm array script, GNU parallel recipe when parallel is installed).
: "${IMPCONTACT:=../src/impcontact}"
: "${srcdir:=$(dirname "$0")/..}"
n=0; failed=0
ok() { n=$((n+1)); if [ "$1" = 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; failed=$((failed+1)); fi; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
ex=$srcdir/examples
# run times differ from run to run: everything else must not
notime() { sed 's/"time_\([a-z_]*\)s": [^,]*, //g' "$@"; }
# each line ends by echoing its input's overrides, "inputs": {...} (tested on its own below)
noinputs() { sed 's/, "inputs": {[^{}]*}}$/}/' "$@"; }

# a small study: nondimensional lines and physical full-problem lines (default scene)
sh "$ex/batch-study.sh" 40 7 model.alpha0=0.05:2 model.beta0=0.5:5 > "$tmp/nd.jsonl"; ok $? "batch-study.sh writes a study"
[ "$(wc -l < "$tmp/nd.jsonl")" = 40 ] && head -1 "$tmp/nd.jsonl" | grep -q '^{"id": 1, "model.alpha0": [0-9.e+-]*, "model.beta0": [0-9.e+-]*}$'
ok $? "batch-study.sh: 40 lines of {\"id\": i, key: value, ...}"
sh "$ex/batch-study.sh" 12 3 load.P=2e4:3e5 surface.amplitude=5e-7:1.5e-6 > "$tmp/ph.jsonl"

"$IMPCONTACT" -s solver.tol=1e-8 --batch "$tmp/nd.jsonl" > "$tmp/nd1" 2> "$tmp/err"; rc=$?
[ $rc = 0 ] && [ "$(wc -l < "$tmp/nd1")" = 40 ]; ok $? "40 nondimensional lines: exit 0, 40 output lines ($(cat "$tmp/err"))"
grep -q 'batch: 40 lines solved, 0 without a trustworthy answer, 0 with an input error' "$tmp/err"
ok $? "summary on stderr"
noinputs "$tmp/nd1" | awk '{ if ($0 !~ /^\{"id": [0-9]+, "problem": "simplified", .*"lam": .*"warnings": \[[^]]*\]\}$/) bad=1; if ($2 != NR ",") bad=1 } END{exit bad}' 
ok $? "each output line: {\"id\": ..., the --format=json keys} in input order"

# the members are exactly those of --format=json
line=$(sed -n 5p "$tmp/nd.jsonl")
a=$(echo "$line" | sed 's/.*"model.alpha0": \([^,]*\),.*/\1/'); b=$(echo "$line" | sed 's/.*"model.beta0": \([^}]*\)}.*/\1/')
"$IMPCONTACT" -f json -s solver.tol=1e-8 -s model.alpha0="$a" -s model.beta0="$b" | tr -d '\n' |
  sed 's/^{ *//; s/}$//; s/,  */, /g; s/\[ */[/g' | notime > "$tmp/single"
sed -n 5p "$tmp/nd1" | noinputs | sed 's/^{"id": 5, //; s/}$//' | notime > "$tmp/line5"
[ "$(cat "$tmp/single")" = "$(cat "$tmp/line5")" ]; ok $? "line 5 = the --format=json report of the same scene, on one line"

# --jobs: byte for byte the same output (but the run times)
notime "$tmp/nd1" > "$tmp/nd1.n"
for j in 2 4; do
  "$IMPCONTACT" -q -s solver.tol=1e-8 --batch "$tmp/nd.jsonl" --jobs $j | notime > "$tmp/nd$j.n"
  cmp -s "$tmp/nd1.n" "$tmp/nd$j.n"; ok $? "--jobs $j: the same bytes as --jobs 1 (nondimensional)"
done
"$IMPCONTACT" -q --batch "$tmp/ph.jsonl" | notime > "$tmp/ph1.n"
grep -q '"problem": "full"' "$tmp/ph1.n" && grep -q '"kinsol": {' "$tmp/ph1.n"; ok $? "physical lines: full problem by KINSOL"
for j in 2 4 0; do
  "$IMPCONTACT" -q --batch "$tmp/ph.jsonl" --jobs $j | notime > "$tmp/ph$j.n"
  cmp -s "$tmp/ph1.n" "$tmp/ph$j.n"; ok $? "--jobs $j: the same bytes as --jobs 1 (full problem)"
done

# --shard: the shards' lines, sorted, are the unsharded lines, sorted
for k in 1 2 3; do "$IMPCONTACT" -q -s solver.tol=1e-8 --batch "$tmp/nd.jsonl" --shard $k/3 > "$tmp/sh$k"; done
[ "$(wc -l < "$tmp/sh1")" = 14 ] && [ "$(wc -l < "$tmp/sh3")" = 13 ] && head -2 "$tmp/sh2" | cut -d, -f1 | tr '\n' ' ' | grep -q '{"id": 2 {"id": 5'
ok $? "--shard 2/3 takes lines 2, 5, 8, ... (14 + 13 + 13 lines)"
cat "$tmp/sh1" "$tmp/sh2" "$tmp/sh3" | notime | sort > "$tmp/sh.sorted"
sort "$tmp/nd1.n" > "$tmp/nd1.sorted"
cmp -s "$tmp/sh.sorted" "$tmp/nd1.sorted"; ok $? "shards 1/3, 2/3, 3/3 concatenated and sorted = the unsharded output sorted"

# --resume: a torn last line is cut away, the rest continues without duplicates
head -6 "$tmp/nd1" > "$tmp/res"
sed -n 7p "$tmp/nd1" | head -c 50 >> "$tmp/res"
"$IMPCONTACT" -s solver.tol=1e-8 --batch "$tmp/nd.jsonl" --resume "$tmp/res" > "$tmp/o" 2> "$tmp/err"; rc=$?
[ $rc = 0 ] && [ ! -s "$tmp/o" ]; ok $? "--resume: exit 0, nothing on standard output"
notime "$tmp/res" | cmp -s - "$tmp/nd1.n"; ok $? "--resume over 6 lines and a torn 7th = the whole run"
grep -q '34 lines solved.*6 skipped' "$tmp/err"; ok $? "--resume: 34 solved, 6 skipped ($(cat "$tmp/err"))"
cp "$tmp/res" "$tmp/res.before"
"$IMPCONTACT" -s solver.tol=1e-8 --batch "$tmp/nd.jsonl" --resume "$tmp/res" 2> "$tmp/err"
cmp -s "$tmp/res" "$tmp/res.before" && grep -q '0 lines solved.*40 skipped' "$tmp/err"; ok $? "--resume of a finished run adds nothing"
rm -f "$tmp/new"
"$IMPCONTACT" -q -s solver.tol=1e-8 --batch "$tmp/nd.jsonl" --shard 1/3 --resume "$tmp/new" 2> /dev/null
notime "$tmp/new" | cmp -s - "$(notime "$tmp/sh1" > "$tmp/sh1.n"; echo "$tmp/sh1.n")"; ok $? "--resume creates a missing OUT (with --shard)"
echo 'garbage' > "$tmp/bad.out"
"$IMPCONTACT" --batch "$tmp/nd.jsonl" --resume "$tmp/bad.out" > /dev/null 2> "$tmp/err"; rc=$?
[ $rc = 2 ] && grep -q 'bad.out: line 1: not a batch output line' "$tmp/err" && [ "$(cat "$tmp/bad.out")" = garbage ]
ok $? "--resume onto a file that is not batch output: exit 2, file untouched"

# malformed lines: each reported, the good lines finished
cat > "$tmp/mixed.jsonl" <<'EOF'
{"id": "a", "model.alpha0": 0.5, "model.beta0": 2}
{"id": "b", "model.alpha0": 0.5, "model.beta0": 2
{"id": "c", "model.alfa0": 0.5, "model.beta0": 2}
{"id": "d", "model.alpha0": -1, "model.beta0": 2}
{"id": "a", "model.alpha0": 1, "model.beta0": 2}

{"id": "f", "model.alpha0": "0.25", "model.beta0": 1, "output.pressure": true, "output.points": 5}
{"id": "g", "model.alpha0": 0.5, "model.alpha0": 1, "model.beta0": 2}
{"id": "h", "model.alpha0": [1], "model.beta0": 2}
{"id": "i", "model.alpha0": 0.5, "model.beta0": null}
{"id": "j\u00e9\ud83d\ude00", "model.alpha0": 0.5, "model.beta0": 2}
{"id": "k\ud83d", "model.alpha0": 0.5, "model.beta0": 2}
{"id": true, "model.alpha0": 0.5, "model.beta0": 2}
{"model.alpha0": 0.5, "model.beta0": 2}
{"id": "n", "model.alpha0": 0.5, "model.beta0": 2} x
{"id": "o", "solver.method": "fast", "model.alpha0": 0.5, "model.beta0": 2}
EOF
"$IMPCONTACT" --batch "$tmp/mixed.jsonl" > "$tmp/mo" 2> "$tmp/err"; rc=$?
[ $rc = 2 ]; ok $? "malformed lines: exit 2 after the whole batch (got $rc)"
[ "$(wc -l < "$tmp/mo")" = 16 ]; ok $? "malformed lines: one output line per input line (16)"
expect() { # line, id, pattern
  sed -n "$1p" "$tmp/mo" | noinputs | grep -q "^{\"id\": $2, $3"; ok $? "line $1: $3 ($(sed -n "$1p" "$tmp/mo" | cut -c1-150))"; }
expect 1 '"a"' '"problem": "simplified"'
expect 2 2 "\"error\": \".*mixed.jsonl:2: bad JSON: expected ',' or '}' at column 50\", \"status\": 2}"
expect 3 '"c"' '"error": ".*mixed.jsonl:3: model.alfa0 = 0.5: unknown key (did you mean model.alpha0?)", "status": 2}'
expect 4 '"d"' '"error": ".*mixed.jsonl:4: model.alpha0 = -1: out of range.*", "status": 2}'
expect 5 '"a"' '"error": ".*mixed.jsonl:5: duplicate id \\"a\\" (an earlier line has it)", "status": 2}'
expect 6 6 '"error": ".*mixed.jsonl:6: empty line", "status": 2}'
expect 7 '"f"' '"problem": "simplified".*"pressure": \[\[-1, 0\], \[-0.5, '
expect 8 8 '"error": ".*mixed.jsonl:8: model.alpha0: duplicate key", "status": 2}'
expect 9 9 '"error": ".*model.alpha0: nested arrays are not supported.*", "status": 2}'
expect 10 '"i"' '"error": ".*model.beta0 = null: not a value.*", "status": 2}'
expect 11 '"jé😀"' '"problem"'
expect 12 12 '"error": ".*high surrogate.*", "status": 2}'
expect 13 13 '"error": ".*id: expected a number or a string", "status": 2}'
expect 14 14 '"problem"'
expect 15 15 '"error": ".*text after the object.*", "status": 2}'
expect 16 '"o"' '"error": ".*mixed.jsonl:16: solver.method = fast: unknown value.*", "status": 2}'
[ "$(noinputs "$tmp/mo" | grep -c '"status": 2}')" = 12 ] && [ "$(grep -c '^impcontact: .*mixed.jsonl:[0-9]*: ' "$tmp/err")" = 12 ]
ok $? "12 bad lines, each named on stderr with its line"
grep -q 'batch: 4 lines solved, 0 without a trustworthy answer, 12 with an input error' "$tmp/err"; ok $? "summary counts 4 + 12"
! grep -q '"pressure"' "$tmp/nd1"; ok $? "no pressure unless output.pressure is asked for"

# shards and resume keep their promises with bad lines and a duplicate id (lines 1 and 5)
notime "$tmp/mo" > "$tmp/mo.n"
for k in 1 2 3; do "$IMPCONTACT" -q --batch "$tmp/mixed.jsonl" --shard $k/3 2> /dev/null; done | notime | sort > "$tmp/msh"
sort "$tmp/mo.n" | cmp -s - "$tmp/msh"; ok $? "malformed lines, shards 1/3..3/3 sorted = unsharded sorted (the duplicate id is caught across shards)"
head -3 "$tmp/mo" > "$tmp/mres"; printf '{"id": "d", "err' >> "$tmp/mres"
"$IMPCONTACT" -q --batch "$tmp/mixed.jsonl" --resume "$tmp/mres" 2> /dev/null
notime "$tmp/mres" | cmp -s - "$tmp/mo.n"; ok $? "malformed lines, resumed after line 3 = the whole run"
head -4 "$tmp/mo" > "$tmp/mres"
"$IMPCONTACT" -q --batch "$tmp/mixed.jsonl" --resume "$tmp/mres" 2> /dev/null
"$IMPCONTACT" -q --batch "$tmp/mixed.jsonl" --resume "$tmp/mres" 2> /dev/null
notime "$tmp/mres" | cmp -s - "$tmp/mo.n"; ok $? "malformed lines, resumed after line 4 and again = the whole run (duplicate id reported once)"

# a line without a trustworthy answer: status 1, exit 1 (no input error)
printf '{"id": 1, "model.alpha0": 0.5, "model.beta0": 2}\n{"id": 2, "model.alpha0": 0.5, "model.beta0": 2, "solver.tol": 1e-15, "solver.n_max": 8}\n' > "$tmp/tol.jsonl"
"$IMPCONTACT" -q --batch "$tmp/tol.jsonl" > "$tmp/to" 2> "$tmp/err"; rc=$?
[ $rc = 1 ] && sed -n 2p "$tmp/to" | noinputs | grep -q '^{"id": 2, "error": ".*tol.jsonl:2: .*", "status": 1}$' && sed -n 1p "$tmp/to" | grep -q '"lam"'
ok $? "a line that cannot meet its tolerance: status 1, exit 1 ($(sed -n 2p "$tmp/to" | cut -c1-120))"

# standard input, TSV, -o
"$IMPCONTACT" -q -s solver.tol=1e-8 --batch - < "$tmp/nd.jsonl" | notime | cmp -s - "$tmp/nd1.n"; ok $? "--batch - reads standard input"
"$IMPCONTACT" -q --format=tsv --batch "$tmp/mixed.jsonl" > "$tmp/t.tsv" 2> /dev/null; rc=$?
[ $rc = 2 ] && [ "$(wc -l < "$tmp/t.tsv")" = 17 ] && head -1 "$tmp/t.tsv" | grep -q '^id	status	error	problem	model	method	alpha0	beta0	.*	warnings	inputs$'
ok $? "--format=tsv: a header and one row per line"
awk -F'\t' 'NR==1{nf=NF} NF!=nf{bad=1} NR==2 && !($1=="a" && $2==0 && $3=="" && $4=="simplified") {bad=1} NR==4 && !($1=="c" && $2==2 && $3 ~ /unknown key/ && $4=="NA") {bad=1} END{exit bad}' "$tmp/t.tsv"
ok $? "--format=tsv: rows as wide as the header; id, status, error, values"
# every line echoes its overrides as given (the id aside), so results need no join back to
# the input: as the last JSON member and as the last TSV column (JSON text); none where the
# line did not parse
sed -n 7p "$tmp/mo" | grep -q ', "inputs": {"model.alpha0": "0.25", "model.beta0": 1, "output.pressure": true, "output.points": 5}}$' &&
  sed -n 3p "$tmp/mo" | grep -q '"status": 2, "inputs": {"model.alfa0": 0.5, "model.beta0": 2}}$' &&
  sed -n 2p "$tmp/mo" | grep -vq '"inputs"'
ok $? "JSON lines echo each line's inputs as given (and none for a line that did not parse)"
awk -F'\t' 'NR==2 && $NF != "{\"model.alpha0\": 0.5, \"model.beta0\": 2}" {bad=1} NR==3 && $NF != "NA" {bad=1} END{exit bad}' "$tmp/t.tsv"
ok $? "TSV rows end with the inputs column ($(sed -n 2p "$tmp/t.tsv" | awk -F'\t' '{print $NF}'))"
"$IMPCONTACT" -q -s solver.tol=1e-8 --batch "$tmp/nd.jsonl" -o "$tmp/o.jsonl"
notime "$tmp/o.jsonl" | cmp -s - "$tmp/nd1.n" && [ -z "$(ls "$tmp" | grep 'o.jsonl.tmp')" ]; ok $? "-o FILE: the same lines, written whole at the end"

# option errors: exit 2 before anything runs
for args in "--jobs 2" "--jobs 1" "--shard 1/2" "--resume y" "--batch x --shard 0/2" "--batch x --shard 3/2" "--batch x --shard 1/" \
            "--batch x --jobs -1" "--batch x --jobs two" "--batch x --resume y -o z" "--batch x --format=text" \
            "--batch x --sweep model.alpha0=1,2" "--batch x --convergence" "--batch x --format=tsv --resume y"; do
  # shellcheck disable=SC2086
  "$IMPCONTACT" $args > "$tmp/o" 2> "$tmp/e" < /dev/null; rc=$?
  [ $rc = 2 ] && [ ! -s "$tmp/o" ] && [ -s "$tmp/e" ] && [ ! -e y ] && [ ! -e z ]; ok $? "$args: exit 2 ($(head -1 "$tmp/e"))"
done
"$IMPCONTACT" --batch "$tmp/missing.jsonl" > /dev/null 2> "$tmp/e"; rc=$?
[ $rc = 2 ] && grep -q 'missing.jsonl: cannot open' "$tmp/e"; ok $? "a missing batch file: exit 2"
printf '[model]\nalpha0 = 0.5\nbeta0 = 2\n[sweep]\nmodel.alpha0 = 0:1:3\n' > "$tmp/s.scene"
"$IMPCONTACT" --batch "$tmp/nd.jsonl" "$tmp/s.scene" > "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 2 ] && [ ! -s "$tmp/o" ] && grep -q 'sweep axes' "$tmp/e"; ok $? "a base scene with a [sweep] section: exit 2"
"$IMPCONTACT" --help | grep -q -- '--batch FILE'; ok $? "--help lists --batch"

# the library example: in libimpcontact(3) verbatim, and it runs in order on two threads
sed -n '/^\.\\" BEGIN examples\/batch-example\.c/,/^\.\\" END examples\/batch-example\.c/p' "$srcdir/man/libimpcontact.3" |
  sed -e '1d' -e '$d' | sed -e 's/\\-/-/g' -e 's/^\\&//' -e 's/\\e/\\/g' > "$tmp/example.c"
cmp -s "$tmp/example.c" "$ex/batch-example.c"; ok $? "libimpcontact.3 shows examples/batch-example.c verbatim"
if [ -x "${TOP_BUILDDIR:-..}/examples/batch-example" ]; then
  "${TOP_BUILDDIR:-..}/examples/batch-example" > "$tmp/bx"; rc=$?
  [ $rc = 0 ] && [ "$(wc -l < "$tmp/bx")" = 10 ] && [ "$(cut -c10-13 "$tmp/bx" | tr -d ' ' | tr '\n' ,)" = "0.2,0.4,0.6,0.8,1,1.2,1.4,1.6,1.8,2," ] &&
    [ "$(sed -n 5p "$tmp/bx")" = "alpha0 = 1    lam = 2.4459160972" ]
  ok $? "examples/batch-example: ten lines in input order"
else
  n=$((n+1)); echo "ok $n - # SKIP examples/batch-example not built"
fi

# the Slurm array script, with the array's environment as Slurm sets it
for k in 1 2 3; do
  SLURM_ARRAY_TASK_ID=$k SLURM_ARRAY_TASK_COUNT=3 SLURM_CPUS_PER_TASK=2 OUT_DIR="$tmp/slurm" IMPCONTACT=$IMPCONTACT \
    sh "$ex/batch-slurm.sh" "$tmp/nd.jsonl" -q -s solver.tol=1e-8
done
cat "$tmp/slurm"/part-*.jsonl | notime | sort | cmp -s - "$tmp/nd1.sorted"; ok $? "batch-slurm.sh: three array tasks = the whole study"

# other punches: one header for every line; a flat's and a power law's line fill a_plane and
# p_plane_max (the cylinder's says NA there: its references are a_H and p_H_max); a sharp flat
# (punch.R = 0) fills the complete contact's edge_coefficient and p_centre
cat > "$tmp/punches.jsonl" <<'EOF2'
{"id": "cyl"}
{"id": "flat", "punch.profile": "flat", "punch.flat_halfwidth": 2e-4, "punch.R": 0.01, "solver.tol": 1e-3}
{"id": "power", "punch.profile": "power", "punch.exponent": 3, "punch.coefficient": 1e3, "solver.tol": 1e-4}
{"id": "sharp", "punch.profile": "flat", "punch.flat_halfwidth": 2e-4, "punch.R": 0, "solver.tol": 1e-3}
EOF2
"$IMPCONTACT" --batch "$tmp/punches.jsonl" --format=tsv -q "$ex/steel.scene" > "$tmp/punches.tsv" 2> "$tmp/e"; rc=$?
awk -F'\t' 'NR==1{nf=NF; for(i=1;i<=NF;i++) c[$i]=i; if(!c["a_plane"]||!c["p_plane_max"]||!c["edge_coefficient"]||!c["p_centre"]) bad=1; next}
  NF!=nf{bad=1}
  $1=="cyl" && !($(c["a_plane"])=="NA" && $(c["a_H"])!="NA" && $(c["edge_coefficient"])=="NA") {bad=1}
  ($1=="flat"||$1=="power") && !($(c["a_plane"])==$(c["a_H"]) && $(c["p_plane_max"])==$(c["p_H_max"]) && $(c["p_plane_max"])>0) {bad=1}
  $1=="sharp" && !($(c["method"])=="complete" && $(c["a0"])==0.0002 && $(c["edge_coefficient"])>0 && $(c["p_centre"])>0) {bad=1}
  END{exit bad || NR!=5}' "$tmp/punches.tsv"
r2=$?; [ $rc = 0 ] && [ $r2 = 0 ]; ok $? "batch TSV: a_plane, p_plane_max for flat and power lines, edge_coefficient for a sharp flat, one header (exit $rc)"
# a sweep over a punch key, for the flat and for the power law
"$IMPCONTACT" --sweep punch.R=0.005,0.01 -s punch.profile=flat -s punch.flat_halfwidth=2e-4 -s solver.tol=1e-3 --format=tsv "$ex/steel.scene" > "$tmp/sw1" 2> "$tmp/e"; rc=$?
[ $rc = 0 ] && [ "$(wc -l < "$tmp/sw1")" = 3 ] && head -1 "$tmp/sw1" | grep -q 'a_plane_m' && awk -F'\t' 'NR>1 && $1+0 <= 0 {bad=1} END{exit bad}' "$tmp/sw1"; ok $? "sweep over punch.R of a flat (exit $rc)"
"$IMPCONTACT" --sweep punch.exponent=3,4 -s punch.profile=power -s punch.coefficient=1e3 -s solver.tol=1e-4 --format=tsv "$ex/steel.scene" > "$tmp/sw2" 2> "$tmp/e"; rc=$?
[ $rc = 0 ] && [ "$(wc -l < "$tmp/sw2")" = 3 ] && head -1 "$tmp/sw2" | grep -q 'a_plane_m'; ok $? "sweep over punch.exponent of a power law (exit $rc)"

# the GNU parallel recipe
if command -v parallel > /dev/null 2>&1; then
  IMPCONTACT=$IMPCONTACT sh "$ex/batch-parallel.sh" "$tmp/nd.jsonl" "$tmp/par" 3 -q -s solver.tol=1e-8 2> "$tmp/e"; rc=$?
  cat "$tmp/par"/part-*.jsonl | notime | sort | cmp -s - "$tmp/nd1.sorted"
  r2=$?; [ $rc = 0 ] && [ $r2 = 0 ]; ok $? "batch-parallel.sh: three parallel shards = the whole study (exit $rc)"
else
  n=$((n+1)); echo "ok $n - # SKIP GNU parallel is not installed (Debian: apt-get install parallel)"
fi
echo "1..$n"
[ $failed = 0 ]
