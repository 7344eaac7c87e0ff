#!/bin/sh
# tests/bad-inputs.sh — run the catalogue of bad inputs in tests/bad-inputs.tsv (TAP).
#
# Every row names a bad input, the exit status impcontact must give, a fragment of
# the message it must print on standard error, and the arguments.  Each case also
# checks that nothing is written to standard output and that the program did not
# die from a signal.  Fixtures that cannot live in git (NUL bytes, control
# characters, an overlong line, a file over 1 MiB, a path below a non-directory, a
# mode-000 file) are generated in a temporary directory, GENDIR.
#
# Environment: IMPCONTACT  the program (default ../src/impcontact)
#              srcdir      the source top directory (default: this script's dir/..)

: "${IMPCONTACT:=../src/impcontact}"
if [ -z "${srcdir:-}" ]; then
  srcdir=$(dirname "$0")/..
fi
scenedir=$srcdir/tests/bad
tsv=$srcdir/tests/bad-inputs.tsv

n=0
failed=0
pass() { n=$((n + 1)); echo "ok $n - $1"; }
fail() { n=$((n + 1)); failed=$((failed + 1)); echo "not ok $n - $1: $2"; }
skip() { n=$((n + 1)); echo "ok $n - $1 # SKIP $2"; }

if [ ! -r "$tsv" ] || [ ! -d "$scenedir" ]; then
  echo "1..0 # SKIP cannot find $tsv or $scenedir (set srcdir)"
  exit 0
fi
if [ ! -x "$IMPCONTACT" ]; then
  echo "Bail out! IMPCONTACT=$IMPCONTACT is not an executable"
  exit 1
fi

gendir=$(mktemp -d "${TMPDIR:-/tmp}/bad-inputs.XXXXXX") || {
  echo "Bail out! mktemp failed"
  exit 1
}
trap 'chmod -R u+rwx "$gendir" 2>/dev/null; rm -rf "$gendir"' EXIT
trap 'exit 130' INT TERM HUP

# ---- generated fixtures
printf '[model]\nalpha0 = 0.5\000\nbeta0 = 2\n' > "$gendir/nul.scene"
printf '[model]\nalpha0 = 0.5\001\nbeta0 = 2\n' > "$gendir/control.scene"
{
  printf '[model]\nalpha0 = 0.5\nbeta0 = 2\n# '
  awk 'BEGIN { for (i = 0; i < 5000; i++) printf "x"; printf "\n" }'
} > "$gendir/long-line.scene"
{
  printf '[model]\nalpha0 = 0.5\nbeta0 = 2\n'
  awk 'BEGIN { for (i = 0; i < 40000; i++)
                 print "# padding to make the scene file larger than one mebibyte" }'
} > "$gendir/too-large.scene"
: > "$gendir/not-a-dir" # a regular file: "not-a-dir/x" cannot be opened (ENOTDIR)
printf '[model]\nalpha0 = 0.5\nbeta0 = 2\n' > "$gendir/mode000.scene"
chmod 000 "$gendir/mode000.scene"
mode000_readable=0
if [ -r "$gendir/mode000.scene" ]; then mode000_readable=1; fi # root reads it anyway

out=$gendir/stdout
err=$gendir/stderr

# Replace SCENEDIR and GENDIR in a fragment by the directories, as fixed strings.
expand_fragment() {
  SD=$scenedir GD=$gendir awk '
    function rep(s, word, by,   out, i) {
      out = ""
      while ((i = index(s, word)) > 0) {
        out = out substr(s, 1, i - 1) by
        s = substr(s, i + length(word))
      }
      return out s
    }
    { print rep(rep($0, "SCENEDIR", ENVIRON["SD"]), "GENDIR", ENVIRON["GD"]) }'
}

# Does $err contain every " ... "-separated part of fragment $1, in order?
has_fragments() {
  FRAG=$1 awk '
    BEGIN { text = "" }
    { text = text $0 "\n" }
    END {
      f = ENVIRON["FRAG"]
      while (f != "") {
        i = index(f, " ... ")
        if (i > 0) { part = substr(f, 1, i - 1); f = substr(f, i + 5) }
        else { part = f; f = "" }
        j = index(text, part)
        if (j == 0) exit 1
        text = substr(text, j + length(part))
      }
      exit 0
    }' "$err"
}

# ---- controls: the valid fixtures the bad ones are derived from
for good in base.scene table-good.scene; do
  "$IMPCONTACT" "$scenedir/$good" < /dev/null > "$out" 2> "$err"
  rc=$?
  if [ $rc = 0 ] && [ -s "$out" ]; then
    pass "control: $good is valid"
  else
    fail "control: $good is valid" "exit $rc, stderr: $(head -c 300 "$err")"
  fi
done

# ---- the catalogue
tab=$(printf '\t')
while IFS=$tab read -r name code frag args; do
  case $name in '' | '#'*) continue ;; esac
  if [ -z "$args" ] || [ -z "$frag" ]; then
    fail "$name" "malformed catalogue row (need 4 tab-separated columns)"
    continue
  fi
  case $args in
  *GENDIR/mode000.scene*)
    if [ $mode000_readable = 1 ]; then
      skip "$name" "a mode-000 file is readable here (running as root)"
      continue
    fi
    ;;
  esac
  cmd=$(printf '%s\n' "$args" | sed 's|SCENEDIR|"$scenedir"|g; s|GENDIR|"$gendir"|g')
  want=$(printf '%s\n' "$frag" | expand_fragment)
  eval "\"\$IMPCONTACT\" $cmd" < /dev/null > "$out" 2> "$err"
  rc=$?
  why=""
  if [ $rc -gt 128 ]; then
    why="killed by signal $((rc - 128))"
  elif [ "$rc" != "$code" ]; then
    why="exit $rc, expected $code"
  fi
  if [ -s "$out" ]; then
    why="${why:+$why; }wrote $(wc -c < "$out" | tr -d ' ') bytes to stdout"
  fi
  if ! has_fragments "$want"; then
    why="${why:+$why; }stderr lacks '$want'"
  fi
  if [ -z "$why" ]; then
    pass "$name"
  else
    fail "$name" "$why; stderr was: $(head -c 400 "$err" | tr '\n' ' ')"
  fi
done < "$tsv"

echo "1..$n"
[ $failed = 0 ]
