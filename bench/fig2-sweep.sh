#!/bin/sh
# bench/fig2-sweep.sh — whole-process time of the paper's Fig. 2 sweep (41 x 4 points,
# default tolerance 1e-8): median of 7 runs.  Target: under 0.5 s.
: "${IMPCONTACT:=impcontact}"
scene=${1:-examples/fig2.scene}
times=""
for i in 1 2 3 4 5 6 7; do
  t0=$(date +%s.%N)
  "$IMPCONTACT" --no-progress --format=tsv "$scene" > /dev/null || exit 1
  t1=$(date +%s.%N)
  times="$times $(awk -v a="$t0" -v b="$t1" 'BEGIN{print b-a}')"
done
echo "$times" | tr ' ' '\n' | grep . | sort -n | awk '{a[NR]=$1} END{printf "fig2 sweep (164 points, tol 1e-8), whole process: median %.3f s (min %.3f, max %.3f) of %d runs\n", a[int((NR+1)/2)], a[1], a[NR], NR}'
