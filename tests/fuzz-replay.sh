#!/bin/sh
# tests/fuzz-replay.sh — replay the fuzz corpora and regression inputs through the CLI (TAP).
#
# Every input of tests/fuzz/corpus_scene/ and tests/fuzz/regressions/*.scene is run as a
# scene file; every input of tests/fuzz/corpus_table/ and tests/fuzz/regressions/*.tab as
# the surface.table of a small scene and, in a second run, as its surface.shape_table.  Each
# run must exit 0, 1 or 2 (never by a signal, never a sanitizer report) within
# REPLAY_TIMEOUT seconds (default 20) and 2 GiB of address space (not under ASan); a
# regression input listed in tests/fuzz/regressions/EXPECT must give the status listed there.  Scenes run from a scratch directory holding copies
# of tests/fuzz/tables/, so relative table paths resolve as they do in the fuzz harness.
#
# Environment: IMPCONTACT  the program (default ../src/impcontact)
#              srcdir      the source top directory (default: this script's dir/..)

: "${IMPCONTACT:=../src/impcontact}"
: "${REPLAY_TIMEOUT:=20}"
if [ -z "${srcdir:-}" ]; then
  srcdir=$(dirname "$0")/..
fi
fz=$srcdir/tests/fuzz

n=0
failed=0
pass() { n=$((n + 1)); echo "ok $n - $1"; }
fail() { n=$((n + 1)); failed=$((failed + 1)); echo "not ok $n - $1: $2"; }

if [ ! -d "$fz/corpus_scene" ] || [ ! -d "$fz/tables" ]; then
  echo "1..0 # SKIP cannot find $fz (set srcdir)"
  exit 0
fi
if [ ! -x "$IMPCONTACT" ]; then
  echo "Bail out! IMPCONTACT=$IMPCONTACT is not an executable"
  exit 1
fi
to=
if command -v timeout > /dev/null 2>&1; then to="timeout -s KILL $REPLAY_TIMEOUT"; fi

work=$(mktemp -d "${TMPDIR:-/tmp}/fuzz-replay.XXXXXX") || {
  echo "Bail out! mktemp failed"
  exit 1
}
trap 'rm -rf "$work"' EXIT
cp "$fz"/tables/* "$work"/

# Address space per run, so that an input that makes the program take memory without bound
# fails here instead of exhausting the machine; not under AddressSanitizer, which reserves
# terabytes of address space (detected: the program cannot start under the limit).
vlimit=$((2 * 1024 * 1024)) # KiB
if ! (ulimit -v $vlimit && "$IMPCONTACT" --version) > /dev/null 2>&1; then vlimit=; fi

# A sanitizer build (--enable-sanitizers) must not hide a report behind exit status 1.
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}exitcode=86"
UBSAN_OPTIONS="${UBSAN_OPTIONS:+$UBSAN_OPTIONS:}halt_on_error=1:exitcode=86:print_stacktrace=1"
export ASAN_OPTIONS UBSAN_OPTIONS

# The exit status a regression input must give, and a fragment its message must contain, if
# tests/fuzz/regressions/EXPECT names it ("FILE STATUS [FRAGMENT...]" lines; '#' comments);
# otherwise any of 0, 1, 2.
expected() {
  [ -r "$fz/regressions/EXPECT" ] || return 0
  awk -v f="$1" '!/^#/ && $1 == f {print $2; exit}' "$fz/regressions/EXPECT"
}
expected_msg() {
  [ -r "$fz/regressions/EXPECT" ] || return 0
  awk -v f="$1" '!/^#/ && $1 == f {sub(/^[^ ]+ +[^ ]+ */, ""); print; exit}' "$fz/regressions/EXPECT"
}

# run NAME SCENE-FILE [EXPECTED-STATUS [EXPECTED-FRAGMENT]]: one CLI run, judged.
run() {
  name=$1
  scene=$2
  want=${3:-}
  wantmsg=${4:-}
  start=$(date +%s)
  (
    if [ -n "$vlimit" ]; then ulimit -v $vlimit; fi
    exec $to "$IMPCONTACT" -q "$scene"
  ) > "$work/out" 2> "$work/err"
  rc=$?
  secs=$(($(date +%s) - start))
  if grep -q -e 'runtime error:' -e 'Sanitizer' "$work/err"; then
    fail "$name" "sanitizer report (rc $rc): $(head -c 600 "$work/err")"
  elif [ $rc -gt 2 ]; then
    if [ -n "$to" ] && [ $rc = 137 ] && [ "$secs" -ge "$REPLAY_TIMEOUT" ]; then
      fail "$name" "did not finish within $REPLAY_TIMEOUT s"
    else
      fail "$name" "exit status $rc (signal or crash): $(head -c 300 "$work/err")"
    fi
  elif [ -n "$want" ] && [ "$rc" != "$want" ]; then
    fail "$name" "exit status $rc, expected $want: $(head -c 300 "$work/err")"
  elif [ -n "$wantmsg" ] && ! grep -qF -e "$wantmsg" "$work/err"; then
    fail "$name" "message lacks '$wantmsg': $(head -c 300 "$work/err")"
  else
    pass "$name exits $rc in ${secs}s"
  fi
}

for f in "$fz"/corpus_scene/* "$fz"/regressions/*.scene; do
  [ -f "$f" ] || continue
  cp "$f" "$work/input.scene"
  run "scene $(basename "$(dirname "$f")")/$(basename "$f")" "$work/input.scene" \
    "$(expected "$(basename "$f")")" "$(expected_msg "$(basename "$f")")"
done

for f in "$fz"/corpus_table/* "$fz"/regressions/*.tab; do
  [ -f "$f" ] || continue
  cp "$f" "$work/input.tab"
  cat > "$work/profile.scene" << 'EOF'
[material]
E = 210e9
nu = 0.3
[punch]
R = 0.01
[load]
P = 1e5
[surface]
profile = table
table = input.tab
H = 1e-4
EOF
  want=$(expected "$(basename "$f")")
  wantmsg=$(expected_msg "$(basename "$f")")
  run "table $(basename "$(dirname "$f")")/$(basename "$f") as surface.table" "$work/profile.scene" \
    "$want" "$wantmsg"
  cat > "$work/shape.scene" << 'EOF'
[material]
E = 210e9
nu = 0.3
[punch]
R = 0.01
[load]
P = 1e5
[surface]
profile = sine
amplitude = 1e-6
H = 1e-4
shape = table
shape_table = input.tab
EOF
  # the period is the table's span, which a sine profile needs to be told
  span=$(awk '{sub(/#.*/, "")} NF >= 1 && $1 + 0 == $1 {if (!seen) {x0 = $1; seen = 1} x1 = $1}
              END {if (seen) printf "%.17g", x1 - x0}' "$f" 2> /dev/null)
  case $span in
    '' | 0 | -* | *[!0-9eE.+-]*) span=1e-5 ;;
  esac
  printf 'period = %s\n' "$span" >> "$work/shape.scene"
  run "table $(basename "$(dirname "$f")")/$(basename "$f") as surface.shape_table" "$work/shape.scene" \
    "$want" "$wantmsg"
done

echo "1..$n"
[ $failed = 0 ]
