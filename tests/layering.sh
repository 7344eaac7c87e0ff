#!/bin/sh
# tests/layering.sh — the library's source files call one another without cycles (each
# pipeline stage uses the ones below it, never the stage that uses it), read from the
# object files' symbol tables: a file A "uses" B when A's object leaves undefined a
# function that B's object defines.
set -u
top=${TOP_BUILDDIR:-.}
objs=$(ls "$top"/src/.libs/*.o "$top"/src/explicit/.libs/*.o 2> /dev/null || ls "$top"/src/*.o "$top"/src/explicit/*.o 2> /dev/null)
if [ -z "$objs" ] || ! command -v nm > /dev/null; then
  echo "1..0 # SKIP no object files or no nm"; exit 0
fi
nm -A $objs 2> /dev/null | awk '
  { split($1, p, ":"); f = p[1]; sub(/.*\//, "", f); sub(/\.o$/, "", f)
    if ($(NF - 1) == "T") def[$NF] = f
    else if ($(NF - 1) == "U") use[f, $NF] = 1 }
  END {
    for (k in use) { split(k, q, SUBSEP); if (q[2] in def && def[q[2]] != q[1]) edge[q[1], def[q[2]]] = 1 }
    for (k in edge) { split(k, q, SUBSEP); n[q[1]] = 1; n[q[2]] = 1 }
    # Warshall: the transitive closure; a file that reaches itself is on a cycle
    for (k in edge) reach[k] = 1
    for (m in n) for (a in n) if ((a, m) in reach) for (b in n) if ((m, b) in reach) reach[a, b] = 1
    t = 0; bad = 0
    for (a in n) if ((a, a) in reach) { bad = 1; cyc = cyc " " a }
    ne = 0; for (k in edge) ne++
    printf "%s 1 - %d source files, %d uses between them, no call cycle%s\n", bad ? "not ok" : "ok", length(n), ne, bad ? ": files on a cycle:" cyc : ""
    print "1..1"
    exit bad
  }'
