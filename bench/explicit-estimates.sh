#!/bin/sh
# bench/explicit-estimates.sh — the explicit solution's error estimates against its true errors
# on undulated surfaces (issue #30): the default steel scene's cylinder on sine and triangle
# profiles, each quantity at explicit.points_per_period = 32, 64 (the default) and 128
# against a solve at REF points per period (default 1024).  Prints a Markdown table
# (doc/validation.md) of "error / estimate" per quantity; "!" marks an estimate below its
# error that still claims a digit (below 1); "none": no estimate (the triangle's p_max).
#
#   IMPCONTACT=src/impcontact sh bench/explicit-estimates.sh > estimates.md    (about 30 s)
: "${IMPCONTACT:=src/impcontact}"
: "${REF:=1024}"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
solve() { # OUT M KEYS...: the TSV comparison at M points per period
  out=$1 m=$2; shift 2
  "$IMPCONTACT" -q --no-progress --explicit -f tsv -s explicit.load_curve=0 -s explicit.points_per_period="$m" "$@" > "$out" ||
    { echo "explicit-estimates: impcontact failed at $m points per period: $*" >&2; exit 1; }
}
echo "| profile | l (um) | A/l | points per period | a0 | contact_left | spots | contact_fraction | a_moment | p_period_max | p_max (local) |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
for scene in "sine 1e-5 1e-6" "sine 1e-5 1e-7" "sine 4e-6 8e-8" "triangle 1e-5 1e-6" "triangle 1e-5 1e-7"; do
  set -- $scene
  keys="-s surface.profile=$1 -s surface.period=$2 -s surface.amplitude=$3"
  solve "$tmp/ref" "$REF" $keys
  for m in 32 64 128; do
    solve "$tmp/m" "$m" $keys
    awk -F '\t' -v prof="$1" -v l="$2" -v A="$3" -v m="$m" '
      NR == FNR { ref[$1] = $4; next }
      FNR > 1 { val[$1] = $4; est[$1] = $6 }
      END {
        n = split("a0 contact_left spots contact_fraction a_moment p_max p_local_max", q, " ")
        row = sprintf("| %s | %g | %g | %d |", prof, l * 1e6, A / l, m)
        for (i = 1; i <= n; i++) {
          k = q[i]; e = val[k] - ref[k]; if (e < 0) e = -e; r = ref[k] < 0 ? -ref[k] : ref[k]
          e = r > 0 ? e / r : e
          if (est[k] == "NA") cell = sprintf("%.2g / none", e)
          else cell = sprintf("%.2g / %.2g%s", e, est[k], e > est[k] + 0 && est[k] + 0 < 1 ? " !" : "")
          row = row " " cell " |"
        }
        print row
      }' "$tmp/ref" "$tmp/m"
  done
done
