#!/bin/sh
# tests/completion.sh — completion/impcontact covers every option of --help and, through
# --list-keys at completion time, every scene key and the values of choice keys.  TAP.
: "${IMPCONTACT:=../src/impcontact}"
: "${srcdir:=..}"
n=0; failed=0
ok() { n=$((n+1)); if [ "$1" = 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; failed=$((failed+1)); fi; }
comp=$srcdir/completion/impcontact
if ! command -v bash > /dev/null 2>&1; then echo "1..0 # SKIP bash not found"; exit 0; fi
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

# Complete LINE as bash would (the cursor at its end); the replies, one a line.
complete_line() {
  IC="$IMPCONTACT" LINE="$1" bash -c '
    . "$0" || exit 1
    COMP_LINE=$LINE; COMP_POINT=${#LINE}; COMP_WORDS=("$IC"); COMP_CWORD=1
    _impcontact; printf "%s\n" "${COMPREPLY[@]}"' "$comp"
}

"$IMPCONTACT" --help | grep -o -- '--[a-z][a-z-]*' | sort -u > "$tmp/help"
complete_line "impcontact --" | sort -u > "$tmp/opts"
comm -23 "$tmp/help" "$tmp/opts" > "$tmp/missing"
[ -s "$tmp/help" ] && [ ! -s "$tmp/missing" ]
ok $? "every long option of --help completes ($(wc -l < "$tmp/help" | tr -d ' ') options; missing: $(tr '\n' ' ' < "$tmp/missing"))"
"$IMPCONTACT" --help | grep -o -- ' -[a-zA-Z],' | tr -d ' ,' | sort -u > "$tmp/short"
complete_line "impcontact -" | sort -u > "$tmp/sopts"
[ -z "$(comm -23 "$tmp/short" "$tmp/sopts")" ]; ok $? "every short option of --help completes"

"$IMPCONTACT" --list-keys | awk '{ print $1 "=" }' | sort > "$tmp/keys"
complete_line "impcontact -s " | sort > "$tmp/ckeys"
[ -s "$tmp/keys" ] && cmp -s "$tmp/keys" "$tmp/ckeys"; ok $? "-s completes every key of --list-keys ($(wc -l < "$tmp/ckeys" | tr -d ' '))"
[ "$(complete_line "impcontact --sweep surface.pro")" = "surface.profile=" ]; ok $? "--sweep surface.pro completes to surface.profile="
got=$(complete_line "impcontact -s surface.profile=" | tr '\n' ' ')
[ "$got" = "none sine triangle table " ]; ok $? "choice values after '=': $got"
got=$(complete_line "impcontact -s solver.method=" | tr '\n' ' ')
[ "$got" = "auto enriched mapped spectral paper panel " ]; ok $? "solver.method values: $got"
got=$(complete_line "impcontact --format=j")
[ "$got" = json ]; ok $? "--format=j completes to json"
echo "1..$n"
[ $failed = 0 ]
