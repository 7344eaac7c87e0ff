#!/bin/sh
#SBATCH --job-name=impcontact-study
#SBATCH --array=1-16
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
#SBATCH --requeue
#SBATCH --output=impcontact-%A_%a.log
# examples/batch-slurm.sh — a study as a Slurm job array: array task K of N solves shard K/N
# of the study on its CPUs, appending to results/part-K.jsonl; a pre-empted or requeued task
# resumes where it stopped.
#
#   sbatch examples/batch-slurm.sh study.jsonl [IMPCONTACT ARGUMENTS: a scene, -s ...]
#
# The array must be numbered 1..N (--array=1-N): shards count from 1.  OUT_DIR (default
# results) is the output directory.  Merge with:  cat results/part-*.jsonl > results.jsonl
study=${1:?usage: sbatch batch-slurm.sh STUDY.jsonl [impcontact arguments]}
shift
out=${OUT_DIR:-results}
mkdir -p "$out" || exit 2
exec "${IMPCONTACT:-impcontact}" "$@" --batch "$study" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" \
  --resume "$out/part-$SLURM_ARRAY_TASK_ID.jsonl"
