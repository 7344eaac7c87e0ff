#!/bin/sh
# tests/fuzz/run.sh — build the libFuzzer harnesses and run them (what `make fuzz` does).
#
# Builds tests/fuzz/fuzz_scene.c and fuzz_table.c with clang -fsanitize=fuzzer,address,undefined
# against the library's sources (not the installed library: the harnesses use internal headers
# and the sanitizers must see the library's code), replays tests/fuzz/regressions/ once, then
# runs both harnesses side by side for FUZZ_SECONDS each.  New corpus entries go to
# OUTDIR/work_scene and OUTDIR/work_table (kept between runs; delete them to start afresh);
# the seed corpora in the source tree are only read.  A crash, hang (> 10 s per input), leak
# or sanitizer report fails the run and leaves the input in OUTDIR/artifacts/.
#
# Environment (set by Makefile.am):
#   FUZZ_CC        clang (default clang)
#   FUZZ_CFLAGS    compiler flags (default -g -O1 -fsanitize=fuzzer,address,undefined ...)
#   FUZZ_CPPFLAGS  include flags: the build directory (config.h), include/, src/, GSL's
#   FUZZ_SOURCES   the library's .c files (the CLI's main excluded)
#   FUZZ_LIBS      SUNDIALS, UMFPACK, GSL, -lm
#   FUZZ_SRCDIR    the source top directory
#   FUZZ_OUTDIR    where binaries, work corpora, logs and artifacts go (default tests/fuzz)
#   FUZZ_SECONDS   run time of each harness (default 60)
set -u
: "${FUZZ_CC:=clang}"
: "${FUZZ_CFLAGS:=-g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined}"
: "${FUZZ_SECONDS:=60}"
: "${FUZZ_SRCDIR:=.}"
: "${FUZZ_OUTDIR:=tests/fuzz}"
fz=$FUZZ_SRCDIR/tests/fuzz
out=$FUZZ_OUTDIR
mkdir -p "$out/artifacts" "$out/work_scene" "$out/work_table" || exit 1

# ---- is clang with libFuzzer there?
if ! command -v "$FUZZ_CC" > /dev/null 2>&1; then
  echo "make fuzz: $FUZZ_CC not found: install clang (Debian 12: apt-get install clang libclang-rt-14-dev)" >&2
  exit 1
fi
probe=$out/probe.c
echo 'int LLVMFuzzerTestOneInput(const unsigned char *d, unsigned long n) { (void)d; (void)n; return 0; }' > "$probe"
if ! $FUZZ_CC $FUZZ_CFLAGS "$probe" -o "$out/probe" > "$out/probe.log" 2>&1; then
  echo "make fuzz: $FUZZ_CC cannot link a libFuzzer program with: $FUZZ_CFLAGS" >&2
  sed 's/^/  /' "$out/probe.log" >&2
  echo "make fuzz: libFuzzer and the sanitizer runtimes are in libclang-rt-14-dev on Debian 12" \
    "(apt-get install libclang-rt-14-dev)" >&2
  rm -f "$probe" "$out/probe" "$out/probe.log"
  exit 1
fi
rm -f "$probe" "$out/probe" "$out/probe.log"

# ---- build
for h in scene table; do
  echo "  FUZZCC   $out/fuzz_$h"
  # shellcheck disable=SC2086
  $FUZZ_CC -std=c11 $FUZZ_CFLAGS ${FUZZ_CPPFLAGS:-} -DFUZZ_TABLE_DIR="\"$fz/tables\"" \
    "$fz/fuzz_$h.c" $FUZZ_SOURCES ${FUZZ_LIBS:-} -o "$out/fuzz_$h" || {
    echo "make fuzz: building fuzz_$h failed" >&2
    exit 1
  }
done

# ---- replay the regressions once (each file is one input)
status=0
for h in scene table; do
  if [ $h = scene ]; then ext=scene; else ext=tab; fi
  set --
  for f in "$fz"/regressions/*."$ext"; do
    [ -f "$f" ] && set -- "$@" "$f"
  done
  [ $# = 0 ] && continue
  if "$out/fuzz_$h" -timeout=10 -artifact_prefix="$out/artifacts/$h-" "$@" > "$out/replay_$h.log" 2>&1; then
    echo "fuzz_$h: $# regression inputs replay cleanly"
  else
    echo "fuzz_$h: a regression input fails again; see $out/replay_$h.log" >&2
    status=1
  fi
done
[ $status = 0 ] || exit 1

# ---- fuzz both at once
echo "fuzzing fuzz_scene and fuzz_table for $FUZZ_SECONDS s each (logs: $out/fuzz_*.log)"
"$out/fuzz_scene" -max_total_time="$FUZZ_SECONDS" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -dict="$fz/scene.dict" -artifact_prefix="$out/artifacts/scene-" \
  "$out/work_scene" "$fz/corpus_scene" > "$out/fuzz_scene.log" 2>&1 &
pid_scene=$!
"$out/fuzz_table" -max_total_time="$FUZZ_SECONDS" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$out/artifacts/table-" \
  "$out/work_table" "$fz/corpus_table" > "$out/fuzz_table.log" 2>&1 &
pid_table=$!
wait $pid_scene
rc_scene=$?
wait $pid_table
rc_table=$?

for h in scene table; do
  eval rc=\$rc_$h
  log=$out/fuzz_$h.log
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  cov=$(grep -E '^#[0-9]+' "$log" | tail -n 1 | sed -n 's/.*\(cov: [0-9]*\).*\(corp: [^ ]*\).*/\1 \2/p')
  if [ "$rc" = 0 ]; then
    echo "fuzz_$h: ${runs:-?} executions, no failure ($cov)"
  else
    status=1
    echo "fuzz_$h: FAILED (exit $rc) after ${runs:-?} executions; the end of $log:" >&2
    grep -E 'ERROR|SUMMARY|runtime error|Test unit written|artifact' "$log" | head -n 20 | sed 's/^/  /' >&2
    echo "  minimise with: $out/fuzz_$h -minimize_crash=1 -max_total_time=60 ARTIFACT; then" \
      "fix it and copy the input to tests/fuzz/regressions/ (NAME.scene or NAME.tab)" >&2
  fi
done
exit $status
