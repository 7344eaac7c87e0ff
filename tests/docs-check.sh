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
# "time_microgeometry_s") and blank space (man pages wrap long messages); two numbers
# both below 1e-12 in magnitude (errors at the rounding level, which differ between
# compilers and libraries) count as equal.  Everything else — digits, n, KINSOL's
# iteration counts, messages — must match.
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
    BEGIN {
      na = split_nums(a, x); nb = split_nums(b, y)
      if (na != nb) exit 1
      for (i = 1; i <= na; i++) {
        if (x[i] == y[i]) continue
        if (substr(x[i], 1, 1) != "N" || substr(y[i], 1, 1) != "N") exit 1
        u = substr(x[i], 2) + 0; v = substr(y[i], 2) + 0
        if ((u < 0 ? -u : u) < 1e-12 && (v < 0 ? -v : v) < 1e-12) continue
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
