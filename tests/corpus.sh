#!/bin/sh
# tests/corpus.sh — the regression corpus: every problem, model, scheme and output format
# of impcontact, run and compared with the outputs recorded in tests/corpus/expected/.
#
#   corpus.sh            TAP: one test per case of tests/corpus/cases.txt (`make check`)
#   corpus.sh --update   record fresh outputs (after a change that is meant to change them)
#
# A case's record is its standard output, its standard error and its exit status.  Run
# times are masked (the numbers after "time", the "time*_s" members and columns, the
# convergence table's last column).  Integers (n, iteration counts), words and messages must
# match exactly.  Floating-point numbers are compared to what the libraries underneath fix,
# the same on every machine: the BLAS that UMFPACK calls (whichever libblas.so.3 the
# alternatives system selects: the reference BLAS or OpenBLAS, invisible in any package
# version), libm and SUNDIALS move the last digits of every answer.  Values must agree within
# 1e-11 relative; figures (error estimates, errors and rcond, by their column or JSON member,
# and numbers printed to three digits or fewer: differences of close numbers) within 25 %;
# both below 5e-12 count as equal.  doc/validation.md gives the deviations measured across
# Debian 12 and 13 with either BLAS (`CORPUS_MEASURE=1 sh tests/corpus.sh` prints them).
# tests/corpus/expected/PLATFORM says where the corpus was recorded, for the reader only.
#
# Environment: IMPCONTACT (the program), srcdir (the source tree).
set -u
srcdir=${srcdir:-.}
top=${TOP_BUILDDIR:-.}
IMPCONTACT=${IMPCONTACT:-$top/src/impcontact}
dir=$srcdir/tests/corpus
update=0
[ "${1:-}" = --update ] && update=1
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
mkdir "$tmp/run"
ln -s "$(cd "$srcdir" && pwd)/examples" "$tmp/run/examples"
ln -s "$(cd "$dir" && pwd)" "$tmp/run/corpus"

platform() {
  printf 'arch %s\n' "$(uname -m)"
  printf 'cc %s\n' "$(${CC:-cc} -dumpfullversion 2> /dev/null || echo unknown)"
  for p in libsundials-dev libsuitesparse-dev libgsl-dev; do
    printf '%s %s\n' "$p" "$(dpkg-query -W -f '${Version}' "$p" 2> /dev/null || echo unknown)"
  done
  printf 'libblas.so.3 %s\n' "$(readlink -f /usr/lib/"$(uname -m)"-linux-gnu/libblas.so.3 2> /dev/null || echo unknown)"
}

run_case() { # NAME ARGS: the record of one case on standard output
  (cd "$tmp/run" && eval "set -- $2" && "$IMPCONTACT" --no-progress "$@" > "$tmp/o" 2> "$tmp/e" < /dev/null
   echo "--- exit $?" > "$tmp/x")
  cat "$tmp/o"; echo "--- stderr"; cat "$tmp/e"; cat "$tmp/x"
}

# Times masked: "time 0.0018 s", "time_s": x, a time_s column of a TSV table, the last
# column of the text convergence table.
mask() {
  sed -e 's/\(time  *\)[0-9.e+-]*\( s\)/\1T\2/g' \
      -e 's/\("time[a-z_]*_s": *\)[0-9.e+-]*/\1T/g' |
  awk -F '\t' -v OFS='\t' '
    /^method +n +value/ { conv = 1; print; next }
    conv && NF == 1 && $0 ~ /^[a-z]+ +[0-9]+ / { sub(/[^ ]+$/, "T"); print; next }
    NF > 1 { for (i = 1; i <= NF; i++) if ($i ~ /^time[a-z_]*_s$/) tc[i] = 1; else if (i in tc && $i ~ /^[-+0-9.eE]+$/) $i = "T" }
    NF == 1 { # a text table: blank-separated columns, one of them time_s
      nw = split($0, w, / +/)
      for (i = 1; i <= nw; i++) if (w[i] == "time_s") { tw = i; tn = nw }
      if (tw && nw == tn && w[tw] ~ /^[-+0-9.eE]+$/) {
        line = ""; rest = $0
        for (i = 1; i <= nw; i++) {
          match(rest, /^ */); lead = substr(rest, 1, RLENGTH); rest = substr(rest, RLENGTH + 1)
          match(rest, /^[^ ]+/); word = substr(rest, 1, RLENGTH); rest = substr(rest, RLENGTH + 1)
          line = line lead (i == tw ? "T" : word)
        }
        $0 = line rest
      }
    }
    { print }'
}

same() { # EXPECTED GOT: a reason on standard output when they differ; CORPUS_MEASURE=1
  # appends the largest relative deviations of values and of figures ("# dev value|figure R")
  awk -v measure="${CORPUS_MEASURE:-0}" '
    function split_nums(s, out,   n, re) {
      n = 0; re = "[-+]?[0-9]+([.][0-9]*)?([eE][-+]?[0-9]+)?"
      while (match(s, re)) {
        if (RSTART > 1) out[++n] = "T" substr(s, 1, RSTART - 1)
        out[++n] = "N" substr(s, RSTART, RLENGTH)
        s = substr(s, RSTART + RLENGTH)
      }
      if (s != "") out[++n] = "T" s
      return n
    }
    function sig(t,   m) { m = t; sub(/[eE].*/, "", m); gsub(/[^0-9]/, "", m); sub(/^0+/, "", m); return length(m) }
    function isnum(t) { return t ~ /^[-+]?[0-9]+([.][0-9]*)?([eE][-+]?[0-9]+)?$/ }
    # Do two printed numbers agree?  Integers exactly; figures (estimates, errors, rcond:
    # fig) within 25 %, values within 1e-11, both below 5e-12 equal.
    function agree(p, q, fig,   u, v, au, av, d, m) {
      if (p == q) return 1
      # two integers (counts) must be equal; a float that rounds to a whole number prints
      # as one ("2"), so an integer against a float is compared as floats
      if (p !~ /[.eE]/ && q !~ /[.eE]/) return 0
      u = p + 0; v = q + 0; au = u < 0 ? -u : u; av = v < 0 ? -v : v
      d = au > av ? au - av : av - au; m = au > av ? au : av
      if (au < 5e-12 && av < 5e-12) return 1
      if (u * v <= 0) return 0
      if (fig) { if (d / m > devf) devf = d / m } else if (d / m > devv) devv = d / m
      return fig ? d <= 0.25 * m : d <= 1e-11 * m
    }
    function fail(l, x, y) { print "# line " l ": " x " expected, " y " got"; print "# - " a[l]; print "# + " b[l]; exit 1 }
    FNR == NR { a[FNR] = $0; na = FNR; next }
    { b[FNR] = $0; nb = FNR }
    END {
      devv = 0; devf = 0
      if (na != nb) { print "# " na " lines expected, " nb " got"; exit 1 }
      for (l = 1; l <= na; l++) {
        if (a[l] ~ /\t/) { # a table row: the column header names the figures
          nx = split(a[l], x, "\t"); ny = split(b[l], y, "\t")
          if (!isnum(x[1]) && x[1] != "NA") { hdr = 1; for (i = 1; i <= nx; i++) if (isnum(x[i])) hdr = 0; if (hdr) { nh = nx; for (i = 1; i <= nx; i++) h[i] = x[i] } }
          if (a[l] == b[l]) continue
          if (nx != ny) fail(l, nx " columns", ny)
          for (i = 1; i <= nx; i++)
            if (x[i] != y[i] && !(isnum(x[i]) && isnum(y[i]) && agree(x[i], y[i], i <= nh && h[i] ~ /estimate|rcond|error/))) fail(l, x[i], y[i])
          continue
        }
        if (a[l] == b[l]) continue
        nx = split_nums(a[l], x); ny = split_nums(b[l], y)
        if (nx != ny) fail(l, "(" nx " tokens)", "(" ny ")")
        est = 0
        for (i = 1; i <= nx; i++) {
          if (substr(x[i], 1, 1) == "T") { if (x[i] ~ /error_estimate|estimate/) est = 1; fig = est || x[i] ~ /rcond/ }
          if (x[i] == y[i]) continue
          tx = x[i]; ty = y[i]; gsub(/  +/, " ", tx); gsub(/  +/, " ", ty) # a column padded to its width
          if (substr(x[i], 1, 1) == "T" && tx == ty) continue
          if (substr(x[i], 1, 1) != "N" || substr(y[i], 1, 1) != "N") fail(l, x[i], y[i])
          p = substr(x[i], 2); q = substr(y[i], 2)
          if (!agree(p, q, fig || (sig(p) <= 3 && sig(q) <= 3))) fail(l, p, q)
        }
      }
      if (measure) printf "# dev value %.3g\n# dev figure %.3g\n", devv, devf
    }' "$1" "$2"
}

# Cases whose Newton stops at the rounding level (the panel scheme's on the fretting pad: its
# highest enrichment functions carry rounding amplified to about 1e-7, doc/validation.md): the
# iteration counts, and whether Brent polishes, follow the last bits of the platform's libraries
# (30 Newton iterations on the recording host, 29 in a fresh Debian 12 root), so their KINSOL
# line is masked; their values are compared as every case's.
volatile_newton="fretting-text"
newton_mask() {
  case " $volatile_newton " in
  *" $1 "*) sed -e 's/^\(  KINSOL  *\).*/\1N/' ;;
  *) cat ;;
  esac
}

if [ $update = 1 ]; then platform > "$dir/expected/PLATFORM"
else echo "# recorded on: $(tr '\n' ' ' < "$dir/expected/PLATFORM")"; echo "# this machine: $(platform | tr '\n' ' ')"; fi
T=0
FAILED=0
while IFS='	' read -r name args || [ -n "$name" ]; do
  case $name in ''|'#'*) continue ;; esac
  run_case "$name" "$args" | mask | newton_mask "$name" > "$tmp/got"
  if [ $update = 1 ]; then cp "$tmp/got" "$dir/expected/$name.out"; continue; fi
  T=$((T + 1))
  if [ ! -f "$dir/expected/$name.out" ]; then
    echo "not ok $T - $name: no recorded output"; FAILED=1
  elif same "$dir/expected/$name.out" "$tmp/got" > "$tmp/why"; then
    echo "ok $T - $name"; [ "${CORPUS_MEASURE:-0}" = 0 ] || cat "$tmp/why"
  else
    echo "not ok $T - $name: impcontact $args"; cat "$tmp/why"; FAILED=1
  fi
done < "$dir/cases.txt"
[ $update = 1 ] && exit 0
echo "1..$T"
exit $FAILED
