#!/bin/sh
# bench/explicit-study.sh — the model against the explicit solution (impcontact --explicit)
# on the default steel scene (E = 210 GPa, nu = 0.3, R = 10 mm, P = 1e5 N/m, H = 0.1 mm,
# a_H = 74.3 um), for l/a_H from 1 down to 1e-2 and A/l from 0 up to 0.05 (surface slope
# 2 pi A/l up to 0.31), sine and triangle profiles.  Prints a Markdown table (doc/explicit.md)
# of the model's and the explicit a0 and a_moment, their relative differences, and H_match.
#
#   IMPCONTACT=src/impcontact sh bench/explicit-study.sh > study.md
#
# A progress line goes to standard error when it is a terminal.
: "${IMPCONTACT:=src/impcontact}"
aH=7.427901023e-05
get() { # FILE MEMBER: the model's top-level member
  sed -n "s/^  \"$2\": \([^,]*\),*$/\1/p" "$1"
}
xget() { # FILE MEMBER: a member of the object "explicit"
  sed -n 's/^  "explicit": {//p' "$1" | tr ',' '\n' | sed -n "s/^ *\"$2\": \([^}]*\)}*$/\1/p" | head -1
}
tmp=$(mktemp); trap 'rm -f "$tmp"' EXIT
echo "| profile | l/a_H | A/l | a0 model (um) | a0 explicit (um) | a0 diff | a_moment model (um) | a_moment explicit (um) | a_moment diff | explicit est. a0 | spots | H_match (um) |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
total=$((2 * 5 * 4)); k=0
for prof in sine triangle; do
  for r in 1 0.3 0.1 0.03 0.01; do
    for al in 0 0.002 0.01 0.05; do
      k=$((k + 1))
      [ -t 2 ] && printf '\rexplicit-study: %d/%d  %s l/a_H = %s A/l = %s   ' $k $total $prof $r $al >&2
      l=$(awk -v r=$r -v a=$aH 'BEGIN { printf "%.10g", r * a }')
      A=$(awk -v l=$l -v al=$al 'BEGIN { printf "%.10g", l * al }')
      if ! "$IMPCONTACT" --no-progress -q --explicit -f json -s surface.profile=$prof -s surface.period=$l \
          -s surface.amplitude=$A -s explicit.load_curve=0 > "$tmp" 2> /dev/null; then
        echo "| $prof | $r | $al | (failed) |||||||||"; continue
      fi
      awk -v p=$prof -v r=$r -v al=$al -v a0m="$(get "$tmp" a0)" -v a0x="$(xget "$tmp" a0)" \
          -v amm="$(get "$tmp" a_moment)" -v amx="$(xget "$tmp" a_moment)" -v sp="$(xget "$tmp" spots)" \
          -v est="$(sed -n 's/.*"error_estimate": {"a0": \([^,]*\),.*/\1/p' "$tmp" | tail -1)" \
          -v hm="$(xget "$tmp" H_match)" 'BEGIN {
        printf "| %s | %s | %s | %.4f | %.4f | %+.4f | %.4f | %.4f | %+.4f | %.2g | %d | %s |\n", p, r, al,
          a0m * 1e6, a0x * 1e6, a0m / a0x - 1, amm * 1e6, amx * 1e6, amm / amx - 1, est, sp,
          hm == "" ? "none" : sprintf("%.3g", hm * 1e6) }'
    done
  done
done
[ -t 2 ] && printf '\r%60s\r' '' >&2
exit 0
