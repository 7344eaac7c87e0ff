#!/bin/sh
# tests/terminal.sh — the note on an ignored standard input, and the progress line of long solves.
: "${IMPCONTACT:=../src/impcontact}"
: "${srcdir:=$(dirname "$0")/..}"
n=0; failed=0
ok() { n=$((n+1)); if [ "$1" = 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; failed=$((failed+1)); fi; }
skip() { n=$((n+1)); echo "ok $n - $1 # SKIP $2"; }
exec < /dev/null # whatever the harness's stdin holds, no note on it here
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
scene=$srcdir/examples/steel.scene

# ---- `impcontact < scene` solves the default scene: it must say so
"$IMPCONTACT" < "$scene" > "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 0 ] && grep -q "^impcontact: note: standard input is ignored .*'-' reads the scene from it" "$tmp/e"
ok $? "impcontact < scene: a note that stdin is ignored and '-' reads it: $(cat "$tmp/e")"
"$IMPCONTACT" - < "$scene" > "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 0 ] && ! grep -q 'note' "$tmp/e"; ok $? "impcontact - < scene: no note (rc $rc)"
"$IMPCONTACT" < /dev/null > "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 0 ] && [ ! -s "$tmp/e" ]; ok $? "an empty standard input (/dev/null) is no cause for a note"
: > "$tmp/empty"
"$IMPCONTACT" < "$tmp/empty" > "$tmp/o" 2> "$tmp/e"
[ ! -s "$tmp/e" ]; ok $? "nor is an empty file"
"$IMPCONTACT" -q < "$scene" > "$tmp/o" 2> "$tmp/e"
[ ! -s "$tmp/e" ]; ok $? "-q silences the note"

# ---- progress of a single solve: only on a terminal, erased when done.
# IMPCONTACT_PROGRESS_DELAY=0 shows the line at once instead of after a second;
# the paper's scheme at n = 511 solves in about 0.3 s, a fixed amount of work (the load 2e10
# used here before now solves in milliseconds, too fast for the line to show).
long="-q -s solver.method=paper -s solver.n=511"
IMPCONTACT_PROGRESS_DELAY=0 "$IMPCONTACT" $long -o "$tmp/r" 2> "$tmp/e"; rc=$?
[ $rc = 0 ] && [ ! -s "$tmp/e" ]; ok $? "standard error not a terminal: no progress line (rc $rc)"
IMPCONTACT_PROGRESS_DELAY=0 "$IMPCONTACT" --progress $long -o "$tmp/r" 2> "$tmp/e"; rc=$?
[ $rc = 0 ] && grep -q 'solving the default scene \.\.\. [0-9.]* s' "$tmp/e"
ok $? "--progress forces the line: $(tr '\r' '|' < "$tmp/e")"
# the line is erased: it ends with a carriage return after blanks
tail -c 2 "$tmp/e" | od -An -c | grep -q ' \\r'; ok $? "... and erases it when the solve ends"
if command -v script > /dev/null 2>&1 && script -qec true /dev/null > /dev/null 2>&1; then
  IMPCONTACT_PROGRESS_DELAY=0 script -qec "'$IMPCONTACT' $long -o '$tmp/r'" /dev/null > "$tmp/tty" 2>&1; rc=$?
  [ $rc = 0 ] && grep -q 'solving the default scene' "$tmp/tty"
  ok $? "on a terminal (script(1)) the line shows by default (rc $rc)"
  IMPCONTACT_PROGRESS_DELAY=0 script -qec "'$IMPCONTACT' --no-progress $long -o '$tmp/r'" /dev/null > "$tmp/tty" 2>&1; rc=$?
  [ $rc = 0 ] && ! grep -q 'solving' "$tmp/tty"; ok $? "--no-progress: never (rc $rc)"
  script -qec "'$IMPCONTACT' -s model.alpha0=0.5 -s model.beta0=2 -o '$tmp/r'" /dev/null > "$tmp/tty" 2>&1; rc=$?
  [ $rc = 0 ] && ! grep -q 'solving' "$tmp/tty"; ok $? "a solve of some 0.05 s, inside the 1 s delay, shows nothing"
else
  skip "progress on a terminal" "no script(1)"
  skip "--no-progress on a terminal" "no script(1)"
  skip "a short solve on a terminal" "no script(1)"
fi

echo "1..$n"
[ $failed = 0 ]
