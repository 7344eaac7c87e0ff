#!/bin/sh
# tests/valgrind.sh — the test programs and a few CLI runs under valgrind (TAP); `make check-valgrind`.
#
# Each program given as an argument, and each CLI invocation below, runs under
#   valgrind --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect
# and passes when valgrind reports no memory error and no definite or indirect leak and the
# program itself exits as expected.  Not part of `make check` (slow); needs a build without
# --enable-sanitizers (valgrind and ASan do not mix).
#
# Environment: VALGRIND    valgrind (default: valgrind)
#              IMPCONTACT  the CLI (default ../src/impcontact); a libtool wrapper script is
#                          run through "$LIBTOOL --mode=execute"
#              LIBTOOL     libtool of the build tree (default ./libtool, then libtool)
#              srcdir      the source top directory (default: this script's dir/..)
#              VALGRIND_FLAGS   more valgrind options (e.g. --track-origins=yes: twice as slow)
#              VALGRIND_LOGDIR  where the logs go (default: a temporary directory, removed)

: "${VALGRIND:=valgrind}"
: "${IMPCONTACT:=../src/impcontact}"
if [ -z "${srcdir:-}" ]; then
  srcdir=$(dirname "$0")/..
fi
export srcdir
if [ -z "${LIBTOOL:-}" ]; then
  if [ -x ./libtool ]; then LIBTOOL="$(pwd)/libtool"; else LIBTOOL=libtool; fi
fi

n=0
failed=0
if ! command -v "$VALGRIND" > /dev/null 2>&1; then
  echo "1..0 # SKIP valgrind not found (apt-get install valgrind)"
  exit 77
fi

if [ -n "${VALGRIND_LOGDIR:-}" ]; then
  logdir=$VALGRIND_LOGDIR
  mkdir -p "$logdir" || exit 1
else
  logdir=$(mktemp -d "${TMPDIR:-/tmp}/valgrind.XXXXXX") || exit 1
  trap 'rm -rf "$logdir"' EXIT
fi

vg="$VALGRIND -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect --num-callers=30 ${VALGRIND_FLAGS:-}"

# is_wrapper PROG: a libtool wrapper script rather than the binary?
is_wrapper() {
  case $(head -c 2 "$1" 2> /dev/null) in
    '#!') return 0 ;;
    *) return 1 ;;
  esac
}

# check NAME EXPECTED-STATUSES COMMAND...: one run under valgrind.
check() {
  name=$1
  want=$2
  shift 2
  n=$((n + 1))
  log=$logdir/$n.log
  prog=$1
  shift
  start=$(date +%s)
  if is_wrapper "$prog"; then
    $LIBTOOL --mode=execute $vg --log-file="$log" "$prog" "$@" > "$logdir/$n.out" 2> "$logdir/$n.err"
  else
    $vg --log-file="$log" "$prog" "$@" > "$logdir/$n.out" 2> "$logdir/$n.err"
  fi
  rc=$?
  secs=$(($(date +%s) - start))
  case " $want " in
    *" $rc "*)
      if [ -s "$log" ]; then
        failed=$((failed + 1))
        echo "not ok $n - $name: valgrind output (rc $rc):"
        sed 's/^/# /' "$log" | head -n 60
      else
        echo "ok $n - $name (rc $rc, ${secs}s)"
      fi
      ;;
    *)
      failed=$((failed + 1))
      if [ "$rc" = 99 ]; then
        echo "not ok $n - $name: valgrind found errors:"
        sed 's/^/# /' "$log" | head -n 60
      else
        echo "not ok $n - $name: exit status $rc, expected one of $want"
        sed 's/^/# /' "$logdir/$n.err" | tail -n 20
        sed 's/^/# /' "$logdir/$n.out" | grep '^# not ok' | head -n 20
      fi
      ;;
  esac
}

for prog in "$@"; do
  check "$prog" 0 "$prog"
done

if [ -x "$IMPCONTACT" ]; then
  check "impcontact (default scene, full problem, KINSOL)" 0 "$IMPCONTACT"
  check "impcontact --format=json nondimensional, paper's scheme" 0 "$IMPCONTACT" --format=json \
    -s model.alpha0=0.5 -s model.beta0=2 -s solver.method=paper -s solver.n=255
  check "impcontact --format=tsv Winkler, pressure table" 0 "$IMPCONTACT" --format=tsv \
    -s model.kappa=0.3 -s output.points=11
  check "impcontact bracket solver" 0 "$IMPCONTACT" -s solver.nonlinear=bracket
  if [ -d "$srcdir/tests/fuzz/corpus_scene" ]; then
    check "impcontact table scene (tables, sinh decay)" 0 "$IMPCONTACT" \
      "$srcdir/tests/fuzz/corpus_scene/table.scene" -s surface.table="$srcdir/tests/fuzz/tables/prof.tab" \
      -s surface.shape_table="$srcdir/tests/fuzz/tables/shape.tab"
  fi
  check "impcontact --convergence" 0 "$IMPCONTACT" --convergence -s model.alpha0=0.5 -s model.beta0=2
  check "impcontact complete contact of a sharp flat (JSON, pressure)" 0 "$IMPCONTACT" --format=json \
    -s solver.tol=1e-3 -s output.pressure=1 "$srcdir/examples/sharp-flat.scene"
  check "impcontact power punch, exponent 0.5" 0 "$IMPCONTACT" -s punch.profile=power -s punch.exponent=0.5 \
    -s punch.coefficient=0.005 -s solver.tol=1e-3
  ln -s report.txt "$logdir/link"
  IMPCONTACT_PROGRESS_DELAY=0; export IMPCONTACT_PROGRESS_DELAY # the progress thread at once
  check "impcontact -o through a link, premise warnings, the progress thread" 0 "$IMPCONTACT" --progress \
    -s load.P=2e10 -o "$logdir/link"
  unset IMPCONTACT_PROGRESS_DELAY
  printf '[model]\nalpha0 = 0.5\nbeta0 = 2\nbogus = 1\n' > "$logdir/bad.scene"
  check "impcontact fixed n below the resolution floor (estimate against a resolved solve)" 0 \
    "$IMPCONTACT" -s model.alpha0=0.01 -s model.beta0=5 -s solver.n=11
  check "impcontact sweep with the method column" 0 "$IMPCONTACT" --format=tsv \
    -s model.alpha0=0.0365 --sweep model.beta0=50,3.65 -s solver.tol=1e-4
  printf '{"id": 1, "model.alpha0": 0.5, "model.beta0": 2}\n{"id": 2, "model.alfa0": 1}\n' > "$logdir/b.jsonl"
  check "impcontact --batch on two threads, a bad line" 2 "$IMPCONTACT" -s model.alpha0=1 -s model.beta0=1 \
    --batch "$logdir/b.jsonl" --jobs 2
  check "impcontact on a bad scene (error path)" 2 "$IMPCONTACT" "$logdir/bad.scene"
  check "impcontact tolerance not met (exit 1 path)" 1 "$IMPCONTACT" -s solver.tol=1e-15 -s solver.n_max=16
  check "impcontact missing table file (error path)" 2 "$IMPCONTACT" -s surface.profile=table \
    -s surface.table=/nonexistent/table
else
  echo "# IMPCONTACT=$IMPCONTACT is not an executable: CLI runs skipped"
fi

echo "1..$n"
[ $failed = 0 ]
