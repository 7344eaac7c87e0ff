#!/bin/sh
# bench/punch-orders.sh — the observed order in n of a0 and p_max for the punch profiles
# (doc/theory.md, "Orders per profile"): the spectral scheme at fixed n = 32..256, errors
# relative to the plane-boundary closed forms (surface.profile = none: a_plane, p_plane_max)
# or, on the micro-undulated boundary of examples/steel.scene (beta0 about 2-6), to n = 1024.
# Prints: case, boundary, quantity, the errors at each n, the orders log2(e_n/e_2n).
#   sh bench/punch-orders.sh [path/to/impcontact]
IC=${1:-./src/impcontact}
scene=${SCENE:-$(dirname "$0")/../examples/steel.scene}
val() { sed -n "s/^  \"$1\": \([^,]*\),*$/\1/p"; }
run() { "$IC" --format=json -q -s solver.method=spectral "$@" "$scene" 2> /dev/null; }
cases='wedge:punch.profile=power:punch.exponent=1:punch.coefficient=0.02:load.P=5e5
k1.5:punch.profile=power:punch.exponent=1.5:punch.coefficient=0.36
hertz:punch.profile=power:punch.exponent=2:punch.coefficient=50
k3:punch.profile=power:punch.exponent=3:punch.coefficient=2.4e5
k4:punch.profile=power:punch.exponent=4:punch.coefficient=2e9
flat-b/R=0.02:punch.profile=flat:punch.flat_halfwidth=2e-4:punch.R=0.01
flat-b/R=0.2:punch.profile=flat:punch.flat_halfwidth=2e-4:punch.R=0.001'
printf 'case\tboundary\tquantity\te32\te64\te128\te256\tq64\tq128\tq256\n'
echo "$cases" | while IFS= read -r c; do
  name=${c%%:*}; sets=$(echo "${c#*:}" | tr ':' '\n' | sed 's/^/-s /' | tr '\n' ' ')
  for bnd in plane layer; do
    extra=; [ $bnd = plane ] && extra="-s surface.profile=none"
    if [ $bnd = plane ]; then
      out=$(run $sets $extra -s solver.n=32); ra=$(echo "$out" | val a_plane); rp=$(echo "$out" | val p_plane_max)
    else
      out=$(run $sets $extra -s solver.n=1024); ra=$(echo "$out" | val a0); rp=$(echo "$out" | val p_max)
    fi
    ea=; ep=
    for n in 32 64 128 256; do
      out=$(run $sets $extra -s solver.n=$n)
      ea="$ea $(echo "$out" | val a0)"; ep="$ep $(echo "$out" | val p_max)"
    done
    for q in a0 p_max; do
      vals=$ea; ref=$ra; [ $q = p_max ] && vals=$ep && ref=$rp
      echo "$vals" | awk -v c="$name" -v b="$bnd" -v q="$q" -v r="$ref" '{
        printf "%s\t%s\t%s", c, b, q
        for (i = 1; i <= NF; i++) { e[i] = (r == "" || r == "null") ? -1 : ($i - r) / r; if (e[i] < 0) e[i] = -e[i]; printf "\t%.2e", e[i] }
        for (i = 2; i <= NF; i++) printf "\t%s", (e[i] > 0 && e[i-1] > 0) ? sprintf("%.2f", log(e[i-1]/e[i])/log(2)) : "-"
        printf "\n" }'
    done
  done
done
