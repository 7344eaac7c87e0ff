#!/bin/sh
# tests/output.sh — -o FILE never destroys what the path names: modes, symlinks, fifos, failures.
#
# Everything is made in a temporary directory; the one device used is /dev/full,
# opened for writing directly (the code path for devices never renames).
: "${IMPCONTACT:=../src/impcontact}"
n=0; failed=0
ok() { n=$((n+1)); if [ "$1" = 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; failed=$((failed+1)); fi; }
skip() { n=$((n+1)); echo "ok $n - $1 # SKIP $2"; }
exec < /dev/null # whatever the harness's stdin holds, no note on it here
tmp=$(mktemp -d); trap 'chmod -R u+rwx "$tmp" 2>/dev/null; rm -rf "$tmp"' EXIT
quick="-s model.alpha0=0.5 -s model.beta0=2 --format=json"
fail="-s model.alpha0=0.5 -s model.beta0=2 -s solver.tol=1e-12 -s solver.n_max=16"
mode() { stat -c %a "$1"; }
complete() { grep -q '"lam"' "$1" && tail -1 "$1" | grep -q '^}'; }
no_temps() { [ -z "$(find "$tmp" -name '*.tmp??????')" ]; }

# ---- regular files and new paths: atomic, with the modes `>` would give
(umask 027; "$IMPCONTACT" $quick -o "$tmp/new.json"); rc=$?
[ $rc = 0 ] && complete "$tmp/new.json" && [ "$(mode "$tmp/new.json")" = 640 ]
ok $? "a new file gets 0666 minus the umask (umask 027: $(mode "$tmp/new.json"), not mkstemp's 600)"
(umask 002; "$IMPCONTACT" $quick -o "$tmp/new2.json")
[ "$(mode "$tmp/new2.json")" = 664 ]; ok $? "umask 002: mode 664 (got $(mode "$tmp/new2.json"))"
echo old > "$tmp/old.json"; chmod 604 "$tmp/old.json"
(umask 077; "$IMPCONTACT" $quick -o "$tmp/old.json"); rc=$?
[ $rc = 0 ] && complete "$tmp/old.json" && [ "$(mode "$tmp/old.json")" = 604 ]
ok $? "an existing file is replaced and keeps its mode 604 (got $(mode "$tmp/old.json"), rc $rc)"

# ---- symbolic links: written through to the target, the link stays
echo old > "$tmp/target.json"; ln -s target.json "$tmp/link.json"
"$IMPCONTACT" $quick -o "$tmp/link.json"; rc=$?
[ $rc = 0 ] && [ -L "$tmp/link.json" ] && [ "$(readlink "$tmp/link.json")" = target.json ] && complete "$tmp/target.json"
ok $? "a symlink stays a symlink and its target gets the report (rc $rc)"
mkdir "$tmp/sub"; ln -s ../target.json "$tmp/sub/rel"; ln -s "$tmp/sub/rel" "$tmp/chain"
echo old > "$tmp/target.json"
(cd / && "$IMPCONTACT" $quick -o "$tmp/chain"); rc=$?
[ $rc = 0 ] && [ -L "$tmp/chain" ] && [ -L "$tmp/sub/rel" ] && complete "$tmp/target.json"
ok $? "a chain of links, one relative to its own directory, reaches the target (rc $rc)"
ln -s dangling.json "$tmp/dangle"
"$IMPCONTACT" $quick -o "$tmp/dangle"; rc=$?
[ $rc = 0 ] && [ -L "$tmp/dangle" ] && complete "$tmp/dangling.json"
ok $? "a dangling symlink creates its target, as \`>\` does (rc $rc)"
ln -s loop2 "$tmp/loop1"; ln -s loop1 "$tmp/loop2"
"$IMPCONTACT" $quick -o "$tmp/loop1" > "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 2 ] && grep -q "$tmp/loop1: .*symbolic links" "$tmp/e" && [ -L "$tmp/loop1" ] && [ ! -s "$tmp/o" ]
ok $? "a symlink loop exits 2 naming the path: $(cat "$tmp/e")"
echo old > "$tmp/target.json"
"$IMPCONTACT" --no-progress --format=tsv -s model.alpha0=0.5 --sweep model.beta0=1,2 -o "$tmp/link.json"; rc=$?
[ $rc = 0 ] && [ -L "$tmp/link.json" ] && [ "$(wc -l < "$tmp/target.json")" = 3 ]
ok $? "a sweep's table goes the same way: through the link (rc $rc)"

# a link to this process's standard output (as /dev/stdout is): its link
# text ("pipe:[...]") is no path, but what it reaches is a pipe, or the file
# the shell opened, perhaps for appending
if [ -e /proc/self/fd/1 ]; then
  ln -s /proc/self/fd/1 "$tmp/self1"
  "$IMPCONTACT" $quick -o "$tmp/self1" | cat > "$tmp/piped"; rc=$?
  [ -L "$tmp/self1" ] && complete "$tmp/piped"; ok $? "-o a link to /proc/self/fd/1 writes into the pipe on standard output"
  echo prior > "$tmp/appended"
  "$IMPCONTACT" $quick -o "$tmp/self1" >> "$tmp/appended"; rc=$?
  [ $rc = 0 ] && [ "$(head -1 "$tmp/appended")" = prior ] && complete "$tmp/appended"
  ok $? "... and appends to the file standard output appends to (rc $rc)"
else
  skip "-o a link to /proc/self/fd/1 (a pipe)" "no /proc/self/fd"
  skip "-o a link to /proc/self/fd/1 (appending)" "no /proc/self/fd"
fi

# ---- fifos: written directly, never renamed over
mkfifo "$tmp/fifo"
timeout 60 cat "$tmp/fifo" > "$tmp/from-fifo" & reader=$!
"$IMPCONTACT" $quick -o "$tmp/fifo"; rc=$?
wait $reader; rrc=$?
[ $rc = 0 ] && [ $rrc = 0 ] && [ -p "$tmp/fifo" ] && complete "$tmp/from-fifo"
ok $? "a fifo's reader gets the whole report and the fifo stays a fifo (rc $rc, reader $rrc)"
timeout 60 cat "$tmp/fifo" > "$tmp/from-fifo" & reader=$!
"$IMPCONTACT" $fail -o "$tmp/fifo" 2> "$tmp/e"; rc=$?
wait $reader; rrc=$?
[ $rc = 1 ] && [ $rrc = 0 ] && [ ! -s "$tmp/from-fifo" ] && [ -p "$tmp/fifo" ]
ok $? "a solver failure gives the fifo's reader end-of-file and no output, not a hang (rc $rc, reader $rrc)"
# 1 byte read, then the reader is gone: the report (about 0.8 MB) cannot all fit in the pipe
timeout 60 head -c 1 "$tmp/fifo" > /dev/null & reader=$!
"$IMPCONTACT" -s output.pressure=yes -s output.points=20000 --format=tsv -o "$tmp/fifo" 2> "$tmp/e"; rc=$?
wait $reader
[ $rc = 2 ] && grep -q "^impcontact: $tmp/fifo: write error: Broken pipe" "$tmp/e"
ok $? "a reader that goes away: exit 2 naming the fifo and the cause: $(cat "$tmp/e")"

# ---- devices: written directly; a full device is a write error with exit 2
if [ -c /dev/full ]; then
  ln -s /dev/full "$tmp/full"
  "$IMPCONTACT" $quick -o "$tmp/full" 2> "$tmp/e"; rc=$?
  [ $rc = 2 ] && grep -q "^impcontact: $tmp/full: write error: No space left on device" "$tmp/e" && [ -c /dev/full ]
  ok $? "-o a link to /dev/full: exit 2, ENOSPC named, the device node intact: $(cat "$tmp/e")"
else
  skip "-o /dev/full: ENOSPC" "no /dev/full"
fi

# ---- what cannot be written: exit 2, the path and the real cause, nothing left behind
mkdir "$tmp/adir"
"$IMPCONTACT" $quick -o "$tmp/adir" > "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 2 ] && grep -q "^impcontact: $tmp/adir: Is a directory" "$tmp/e" && [ -d "$tmp/adir" ] && [ ! -s "$tmp/o" ]
ok $? "-o a directory exits 2 (was 1): $(cat "$tmp/e")"
"$IMPCONTACT" $quick -o '' > "$tmp/o" 2> "$tmp/e"; rc=$?
[ $rc = 2 ] && grep -q "empty" "$tmp/e" && [ ! -s "$tmp/o" ]; ok $? "-o '' exits 2 (was 1): $(cat "$tmp/e")"
echo x > "$tmp/plain"
"$IMPCONTACT" $quick -o "$tmp/plain/x" 2> "$tmp/e"; rc=$?
[ $rc = 2 ] && grep -q "$tmp/plain/x: .*Not a directory" "$tmp/e"; ok $? "-o below a file exits 2: $(cat "$tmp/e")"
# Permissions do not bind root (as in CI): there the cases run as nobody through
# setpriv(1), in a directory everyone may enter; skipped only if that is impossible.
ro=$tmp/rodir; mkdir "$ro" "$ro/ro"; chmod 755 "$tmp" "$ro"
echo keep > "$ro/ro/kept"; chmod 666 "$ro/ro/kept"; chmod 555 "$ro/ro"
as_user() { "$@"; }
if touch "$ro/ro/probe" 2> /dev/null; then
  rm -f "$ro/ro/probe"
  as_user() { setpriv --reuid=65534 --regid=65534 --clear-groups -- "$@"; }
  as_user "$IMPCONTACT" --version > /dev/null 2>&1 && ! as_user touch "$ro/ro/probe" 2> /dev/null || as_user() { return 77; }
fi
as_user "$IMPCONTACT" $quick -o "$ro/ro/new" 2> "$tmp/e"; rc=$?
if [ $rc = 77 ]; then
  skip "-o into a read-only directory" "root, and setpriv cannot run the program as nobody"
  skip "-o over a file in a read-only directory" "root, and setpriv cannot run the program as nobody"
else
  [ $rc = 2 ] && grep -q "^impcontact: $ro/ro/new: cannot create output file: Permission denied" "$tmp/e" && [ ! -e "$ro/ro/new" ]
  ok $? "-o a new file in a read-only directory exits 2: $(cat "$tmp/e")"
  as_user "$IMPCONTACT" $quick -o "$ro/ro/kept" 2> "$tmp/e"; rc=$?
  [ $rc = 2 ] && grep -q "^impcontact: $ro/ro/kept: cannot be replaced: .*Permission denied" "$tmp/e" \
    && [ "$(cat "$ro/ro/kept")" = keep ] && ! grep -q 'tmp[A-Za-z0-9]\{6\}' "$tmp/e"
  ok $? "-o a writable file in a read-only directory exits 2, the file kept: $(cat "$tmp/e")"
fi
chmod 755 "$ro/ro"; chmod 700 "$tmp"
if [ -f /proc/version ]; then
  "$IMPCONTACT" $quick -o /proc/version 2> "$tmp/e"; rc=$?
  [ $rc = 2 ] && grep -q "^impcontact: /proc/version: cannot be replaced: .* in /proc: " "$tmp/e" \
    && ! grep -q 'tmp[A-Za-z0-9]\{6\}' "$tmp/e"
  ok $? "-o /proc/version exits 2 with the real cause, its directory, not a temporary file: $(cat "$tmp/e")"
else
  skip "-o /proc/version" "no /proc"
fi
# checked before the solve: a bad -o costs no solve (this solve would fail with exit 1)
"$IMPCONTACT" $fail -o "$tmp/adir" 2> "$tmp/e"; rc=$?
[ $rc = 2 ] && ! grep -q 'not met' "$tmp/e"; ok $? "a bad -o is reported before the solve (rc $rc)"
no_temps; ok $? "no temporary file left behind"

echo "1..$n"
[ $failed = 0 ]
