#!/bin/sh
# examples/batch-parallel.sh — a study on one machine's cores (or, with parallel's --sshlogin,
# on several machines sharing the directory) by GNU parallel: JOBS processes, process K
# taking shard K/JOBS of the study, each resumable.
#
#   batch-parallel.sh STUDY.jsonl OUTDIR JOBS [IMPCONTACT ARGUMENTS: a scene, -s ...]
#
# writes OUTDIR/part-K.jsonl.  Run it again after an interruption: each part continues
# where it stopped.  The whole study, in id order:  sort -t, -k1,1 -V OUTDIR/part-*.jsonl
# (or any order: the lines are independent).  The core of it is one command line:
#   parallel -q impcontact --batch study.jsonl --shard {}/4 --resume out/part-{}.jsonl ::: 1 2 3 4
if [ $# -lt 3 ]; then
  echo "usage: $0 STUDY.jsonl OUTDIR JOBS [impcontact arguments]" >&2
  exit 2
fi
study=$1 outdir=$2 jobs=$3
shift 3
mkdir -p "$outdir" || exit 2
# --halt never: a shard with bad lines (exit 2) must not stop the others.
exec parallel --halt never -j "$jobs" -q "${IMPCONTACT:-impcontact}" "$@" --batch "$study" \
  --shard "{}/$jobs" --resume "$outdir/part-{}.jsonl" ::: $(seq "$jobs")
