#!/bin/sh
# tests/layering.sh — the library's modules (the folders of src/) call one another in one
# direction, read from the object files' symbol tables: a file A "uses" B when A's object
# leaves undefined a function that B's object defines.
#   1. no call cycle between files;
#   2. a folder uses only the folders below it in the order of doc/architecture.md
#      (the list below), never one above it: the pipeline's stages stay layered;
#   3. a folder's sources include the headers of their own folder and of those below it only;
#   4. no file tests the identity of a punch type, a scheme or a problem kind outside its
#      own module (src/punch, src/scheme, src/problem): they are asked what they are.
set -u
top=${TOP_BUILDDIR:-.}
# lowest first; the program (src/cli) is not in the library
order="util scene micro punch basis linalg nonlinear disc plan level result adapt scheme problem
pipeline output study explicit batch"
objs=$(ls "$top"/src/*/.libs/*.o 2> /dev/null || ls "$top"/src/*/*.o 2> /dev/null)
objs=$(printf '%s\n' $objs | grep -v '/src/cli/')
if [ -z "$objs" ] || ! command -v nm > /dev/null; then
  echo "1..0 # SKIP no object files or no nm"; exit 0
fi
nm -A $objs 2> /dev/null | awk -v order="$order" '
  BEGIN { nf = split(order, o, /[ \n]+/); for (i = 1; i <= nf; i++) rank[o[i]] = i }
  { split($1, p, ":"); f = p[1]; sub(/\/\.libs\//, "/", f); sub(/\.o$/, "", f)
    sub(/.*\/src\//, "", f); sub(/\/lib[a-z_]*_la-/, "/", f)   # folder/name
    if ($(NF - 1) == "T") def[$NF] = f
    else if ($(NF - 1) == "U") use[f, $NF] = 1 }
  END {
    for (k in use) { split(k, q, SUBSEP); if (q[2] in def && def[q[2]] != q[1]) edge[q[1], def[q[2]]] = q[2] }
    for (k in edge) { split(k, q, SUBSEP); n[q[1]] = 1; n[q[2]] = 1 }
    # Warshall: the transitive closure; a file that reaches itself is on a cycle
    for (k in edge) reach[k] = 1
    for (m in n) for (a in n) if ((a, m) in reach) for (b in n) if ((m, b) in reach) reach[a, b] = 1
    bad = 0
    for (a in n) if ((a, a) in reach) { bad = 1; cyc = cyc " " a }
    ne = 0; for (k in edge) ne++
    printf "%s 1 - %d source files, %d uses between them, no call cycle%s\n", bad ? "not ok" : "ok", length(n), ne, bad ? ": files on a cycle:" cyc : ""
    up = ""; unknown = ""
    for (k in edge) {
      split(k, q, SUBSEP); fa = q[1]; fb = q[2]; sub(/\/.*/, "", fa); sub(/\/.*/, "", fb)
      if (!(fa in rank)) unknown = unknown " " fa
      else if (!(fb in rank)) unknown = unknown " " fb
      else if (rank[fa] < rank[fb]) up = up sprintf(" %s -> %s (%s)", q[1], q[2], edge[k])
    }
    bad2 = up != "" || unknown != ""
    printf "%s 2 - %d folders, each uses only those below it%s%s\n", bad2 ? "not ok" : "ok", nf,
      up != "" ? ": upward:" up : "", unknown != "" ? "; folders not in the order:" unknown : ""
    exit bad || bad2
  }'
st=$?
src=${srcdir:-.}/src
incs=$(grep -rnE '^#include "[a-z_]+/[a-z_]+\.h"' "$src" --include='*.c' --include='*.h' 2> /dev/null |
  awk -v order="$order cli" -F: '
    BEGIN { nf = split(order, o, /[ \n]+/); for (i = 1; i <= nf; i++) rank[o[i]] = i }
    { f = $1; sub(/.*\/src\//, "", f); m = f; sub(/\/.*/, "", m)
      h = $3; sub(/^#include "/, "", h); sub(/"$/, "", h); hm = h; sub(/\/.*/, "", hm)
      if ((m in rank) && (hm in rank) && rank[hm] > rank[m]) printf "%s:%s includes %s; ", f, $2, h }')
if [ -z "$incs" ]; then
  echo "ok 3 - each folder includes only its own headers and those of the folders below it"
else
  echo "not ok 3 - upward includes: $incs"; st=1
fi
hits=$(grep -rnE '[=!]= *&ic_(punch_type|disc|kind)_[a-z_]+|&ic_(punch_type|disc|kind)_[a-z_]+ *[=!]=' \
  "$src" --include='*.c' --include='*.h' 2> /dev/null |
  awk -F: '{ f = $1; sub(/.*\/src\//, "", f); m = f; sub(/\/.*/, "", m)
             if ($0 ~ /ic_punch_type_/ && m == "punch") next
             if ($0 ~ /ic_disc_/ && m == "scheme") next
             if ($0 ~ /ic_kind_/ && m == "problem") next
             print f ":" $2 }' | tr '\n' ' ')
if [ -z "$hits" ]; then
  echo "ok 4 - no identity test of a punch type, scheme or problem kind outside its module"
else
  echo "not ok 4 - identity tests outside their module: $hits"; st=1
fi
echo "1..4"
exit $st
