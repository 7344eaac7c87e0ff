#!/bin/sh
# tests/docs-table.sh — prints the README's measured tables from fresh runs, so that
# tests/docs-check.sh can compare them (and `make docs-update` rewrite them).
#   docs-table.sh published     the solver.tol = 1e-10 runs against the published values
#   docs-table.sh convergence   relative error of lam against n, per scheme
# Runs `impcontact` from PATH (docs-check.sh puts the built one first).
set -u
case ${1:-} in
published)
  echo "| scene | scheme, n | lam | estimate | vs. published lam |"
  echo "|---|---|---|---|---|"
  for case in "0.5 2 1.77027555755" "0.1 0.5 1.01873168696"; do
    set -- $case
    impcontact -q -f json -s solver.tol=1e-10 -s model.alpha0="$1" -s model.beta0="$2" |
      awk -v a="$1" -v b="$2" -v pub="$3" '
        /"method"/ { gsub(/[",]/, "", $2); m = $2 }
        /^  "n"/ { gsub(/,/, "", $2); n = $2 }
        /^  "lam"/ { gsub(/,/, "", $2); lam = $2 }
        /"error_estimate"/ { gsub(/[,}]/, "", $3); est = $3 }
        END {
          d = (lam - pub) / pub; if (d < 0) d = -d
          printf "| `-s model.alpha0=%s -s model.beta0=%s` | %s, %s | %.14g | %.2g | %s: %.2g relative |\n",
            a, b, m, n, lam, est, pub, d
        }'
  done ;;
convergence)
  impcontact -q -f tsv --convergence -s model.alpha0=0.5 -s model.beta0=2 |
    awk -F'\t' '
      NR == 1 { next }
      { err[$1] = err[$1] sep[$1] sprintf("%.2g (%s)", $5, $2); sep[$1] = ", " }
      END {
        print "| scheme | relative error of `lam` (at n) |"
        print "|---|---|"
        print "| `enriched` (default) | " err["enriched"] " |"
        print "| `mapped` | " err["mapped"] " |"
        print "| `spectral` | " err["spectral"] " |"
        print "| `paper` | " err["paper"] " |"
      }' ;;
*) echo "usage: docs-table.sh published|convergence" >&2; exit 2 ;;
esac
