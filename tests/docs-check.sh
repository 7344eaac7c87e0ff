#!/bin/sh
# tests/docs-check.sh — the example outputs in README.md and the man pages, rerun and compared.
#
#   docs-check.sh            TAP: one test per marked block (run by `make check`, `make docs-check`)
#   docs-check.sh --update   rewrite every marked block with fresh output (`make docs-update`)
#
# Marks.  README.md: a line "<!-- docs-check -->" before a fenced block whose lines
# "$ COMMAND" are run, each followed by its expected output (standard output and error);
# or "<!-- docs-check: COMMAND -->" before a Markdown table, which COMMAND prints whole.
# Man pages: a line '.\" docs-check' before an .EX block, the same "$ COMMAND" layout,
# roff-escaped.  Commands run under sh in a scratch directory holding a link to the
# source tree's examples/, with the built impcontact (and api-example) first in PATH;
# "$ cc ..." lines are not rerun (the build compiled that program).
#
# What may differ: run times (the numbers after "time", "time_s" and
# "time_microgeometry_s") and blank space (man pages wrap long messages); and what
# compilers and libraries (Debian 12 against 13: SUNDIALS, SuiteSparse, GSL, libm) change
# in the last digits: two numbers both below 5e-12 in magnitude (errors at the rounding
# level), figures of one or two significant digits (estimates, errors) and the JSON
# error_estimate and rcond members within 20 %, other
# non-integers within 1e-11 relative (the answers themselves differ by about 1e-13; a
# stale answer, 1.770275557654 for 1.770275557542, is 6e-11 off).  Integers (n, KINSOL's
# iteration counts) and messages must match exactly.
#
# Environment: IMPCONTACT (the program), srcdir (the source tree), TOP_BUILDDIR.
set -u
srcdir=${srcdir:-.}
top=${TOP_BUILDDIR:-.}
IMPCONTACT=${IMPCONTACT:-$top/src/impcontact}
update=0
[ "${1:-}" = --update ] && update=1
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
mkdir "$tmp/bin" "$tmp/run"
ln -s "$(cd "$srcdir" && pwd)/examples" "$tmp/run/examples"
printf '#!/bin/sh\nexec "%s" "$@"\n' "$IMPCONTACT" > "$tmp/bin/impcontact"
ln -s "$(cd "$top" && pwd)/examples/api-example" "$tmp/run/api-example" 2> /dev/null
chmod +x "$tmp/bin/impcontact"
PATH=$tmp/bin:$PATH
export PATH
T=0
FAILED=0

# The output of one "$ COMMAND" (as written in the document, unescaped).
run_cmd() {
  case $1 in cc\ *|gnuplot\ *) return 0 ;; esac
  (cd "$tmp/run" && sh -c "$1" 2>&1 < /dev/null)
}

# Normalised text: roff escapes undone (man), times masked, blank space collapsed.
norm() {
  sed -e 's/\\-/-/g; s/\\(aq/'"'"'/g; s/\\(em/--/g; s/\\e/\\/g; s/^\\&//' \
      -e 's/\(time  *\)[0-9.e+-]*\( s\)/\1T\2/g' \
      -e 's/\("time[a-z_]*_s": \)[0-9.e+-]*/\1T/g' |
    tr -s ' \t\n' '   '
}

# Compare two normalised texts number by number (see the header for the tolerance).
same() {
  awk -v a="$1" -v b="$2" '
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
    function sig(t,   m) { # significant digits of a number as printed
      m = t; sub(/[eE].*/, "", m); gsub(/[^0-9]/, "", m); sub(/^0+/, "", m)
      return length(m)
    }
    BEGIN {
      na = split_nums(a, x); nb = split_nums(b, y)
      if (na != nb) exit 1
      est = 0
      for (i = 1; i <= na; i++) {
        # JSON error figures printed to 17 digits: within the estimates ("error_estimate": {...})
        # and rcond, which rounding moves in their fifth digit
        if (substr(x[i], 1, 1) == "T") {
          if (x[i] ~ /error_estimate/) est = 1
          else if (x[i] ~ /}/) est = 0
          fig = est || x[i] ~ /"rcond": *$/
        }
        if (x[i] == y[i]) continue
        if (substr(x[i], 1, 1) != "N" || substr(y[i], 1, 1) != "N") exit 1
        p = substr(x[i], 2); q = substr(y[i], 2)
        if (p !~ /[.eE]/ || q !~ /[.eE]/) exit 1 # integers (n, counts) match exactly
        u = p + 0; v = q + 0; au = u < 0 ? -u : u; av = v < 0 ? -v : v
        if (au < 5e-12 && av < 5e-12) continue # errors at the rounding level
        if (u * v <= 0) exit 1
        d = au > av ? au - av : av - au; m = au > av ? au : av
        # a figure of one or two significant digits (an estimate, an error) within 25 %
        if ((sig(p) <= 2 && sig(q) <= 2) || fig) { if (d <= 0.2 * m) continue; exit 1 }
        if (d <= 1e-11 * m) continue # a value: the last digits a library may change
        exit 1
      }
    }'
}

roff_escape() { # for --update of man pages (hand-wrapped lines still compare equal)
  sed -e 's/\\/\\e/g; s/-/\\-/g; s/'"'"'/\\(aq/g; s/^\([.'"'"']\)/\\\&\1/'
}

# check_file FILE KIND (md or man): walk the file, check or rewrite each marked block.
check_file() {
  f=$1 kind=$2
  out=$tmp/new
  : > "$out"
  state=text cmd= expect=
  finish_cmd() { # the command collected in $cmd with its expected lines in $tmp/exp
    [ -n "$cmd" ] || return 0
    run_cmd "$cmd" > "$tmp/got"
    if [ $update = 1 ]; then # unchanged but for times and wrapping: keep the text as it is
      if same "$(norm < "$tmp/exp")" "$(norm < "$tmp/got")"; then cat "$tmp/exp" >> "$out"
      elif [ "$kind" = man ]; then roff_escape < "$tmp/got" >> "$out"
      else cat "$tmp/got" >> "$out"; fi
    else
      T=$((T + 1))
      e=$(norm < "$tmp/exp"); g=$(norm < "$tmp/got")
      if same "$e" "$g"; then echo "ok $T - ${f##*/}: \$ $cmd"
      else
        echo "not ok $T - ${f##*/}: \$ $cmd: the documented output is stale"
        diff "$tmp/exp" "$tmp/got" | sed 's/^/# /' | head -n 30
        FAILED=1
      fi
    fi
    cmd=
  }
  while IFS= read -r line || [ -n "$line" ]; do
    case $state in
    text)
      printf '%s\n' "$line" >> "$out"
      case $line in
      '<!-- docs-check -->') state=mark ;;
      '.\" docs-check') state=mark ;;
      '<!-- docs-check: '*' -->')
        tcmd=${line#'<!-- docs-check: '}; tcmd=${tcmd%' -->'}; state=table; : > "$tmp/exp" ;;
      esac ;;
    mark)
      printf '%s\n' "$line" >> "$out"
      case $line in '```'*|.EX) state=block; : > "$tmp/exp" ;; esac ;;
    table)
      case $line in
      '|'*) printf '%s\n' "$line" >> "$tmp/exp"; continue ;;
      esac
      (cd "$srcdir" && sh "$srcdir/tests/docs-table.sh" ${tcmd#sh tests/docs-table.sh }) > "$tmp/got" 2>&1
      if [ $update = 1 ]; then
        if same "$(norm < "$tmp/exp")" "$(norm < "$tmp/got")"; then cat "$tmp/exp" >> "$out"
        else cat "$tmp/got" >> "$out"; fi
      else
        T=$((T + 1))
        if same "$(norm < "$tmp/exp")" "$(norm < "$tmp/got")"; then echo "ok $T - ${f##*/}: table from $tcmd"
        else
          echo "not ok $T - ${f##*/}: table from $tcmd: the documented figures are stale"
          diff "$tmp/exp" "$tmp/got" | sed 's/^/# /'
          FAILED=1
        fi
        cat "$tmp/exp" >> "$out"
      fi
      printf '%s\n' "$line" >> "$out"
      state=text ;;
    block)
      case $line in
      '```'|.EE)
        finish_cmd; printf '%s\n' "$line" >> "$out"; state=text ;;
      '$ '*)
        finish_cmd; printf '%s\n' "$line" >> "$out"
        cmd=$(printf '%s\n' "${line#'$ '}" | sed 's/\\-/-/g; s/\\(aq/'"'"'/g; s/\\e/\\/g')
        : > "$tmp/exp" ;;
      *)
        if [ -n "$cmd" ]; then printf '%s\n' "$line" >> "$tmp/exp"; [ $update = 1 ] || printf '%s\n' "$line" >> "$out"
        else printf '%s\n' "$line" >> "$out"; fi ;;
      esac ;;
    esac
  done < "$f"
  if [ $update = 1 ] && ! cmp -s "$f" "$out"; then
    cat "$out" > "$f" && echo "docs-update: rewrote ${f#"$srcdir"/}"
  fi
}

# DOCS_FILES (relative to srcdir) narrows the files, for the checker's own test (tests/ux.sh).
for f in ${DOCS_FILES:-README.md man/impcontact.1 man/impcontact.5 man/libimpcontact.3}; do
  case $f in *.md) k=md ;; *) k=man ;; esac
  check_file "$srcdir/$f" $k
done
if [ $update = 0 ]; then
  echo "1..$T"
  [ $T -gt 0 ] || { echo "not ok - no docs-check marks found"; exit 1; }
fi
exit $FAILED
