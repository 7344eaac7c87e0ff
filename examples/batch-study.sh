#!/bin/sh
# examples/batch-study.sh — write a Monte-Carlo study as JSON Lines for impcontact --batch.
#
#   batch-study.sh LINES SEED SECTION.KEY=LO:HI [SECTION.KEY=LO:HI ...] > study.jsonl
#
# Line i is {"id": i, "section.key": value, ...}, each value uniform in [LO, HI]
# (awk's rand(), seeded: the same SEED writes the same study with the same awk).
# Example: 100,000 nondimensional scenes over the grid of the accuracy tests,
#   batch-study.sh 100000 1 model.alpha0=0.05:2 model.beta0=0.5:5 > study.jsonl
#   impcontact -s solver.tol=1e-8 --batch study.jsonl --jobs 0 > results.jsonl
if [ $# -lt 3 ]; then
  echo "usage: $0 LINES SEED SECTION.KEY=LO:HI [SECTION.KEY=LO:HI ...]" >&2
  exit 2
fi
lines=$1 seed=$2
shift 2
exec awk -v lines="$lines" -v seed="$seed" '
BEGIN {
  if (lines !~ /^[0-9]+$/ || seed !~ /^[0-9]+$/) { print "batch-study.sh: LINES and SEED are whole numbers" > "/dev/stderr"; exit 2 }
  for (i = 1; i < ARGC; i++) {
    if (ARGV[i] !~ /^[a-z_]+\.[A-Za-z0-9_]+=[^:]+:[^:]+$/) { print "batch-study.sh: " ARGV[i] ": expected SECTION.KEY=LO:HI" > "/dev/stderr"; exit 2 }
    split(ARGV[i], kv, "="); split(kv[2], r, ":")
    key[i] = kv[1]; lo[i] = r[1] + 0; hi[i] = r[2] + 0
  }
  nk = ARGC - 1; ARGC = 1
  srand(seed)
  for (n = 1; n <= lines; n++) {
    printf "{\"id\": %d", n
    for (i = 1; i <= nk; i++) printf ", \"%s\": %.6g", key[i], lo[i] + (hi[i] - lo[i]) * rand()
    printf "}\n"
  }
}' "$@"
