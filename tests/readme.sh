#!/bin/sh
# readme.sh - the README stays a tour: at most 220 lines, none over 120 characters; its Quick
# start is two commands, the second the one .ci/run runs; every file it links to exists.
# (tests/docs.sh runs its '$ ./splane' samples.)
. "$(dirname "$0")/lib.sh"
readme="$top_srcdir/README.md"
max_lines=220
max_cols=120

# too_long FILE: prints 'LINE: CHARACTERS' for each line over max_cols characters (UTF-8:
# the continuation bytes are not counted), and fails if there is one
too_long() {
    sed "s/$(printf '[\200-\277]')//g" "$1" |
        awk -v m=$max_cols 'length > m { print NR ": " length " characters"; bad = 1 } END { exit bad }'
}

n=$(wc -l <"$readme")
[ "$n" -le $max_lines ] && ok "the README has at most $max_lines lines ($n)" ||
    notok "the README has at most $max_lines lines" "it has $n: the reference belongs in doc/commands.md"
too_long "$readme" >"$TMPD/long" && ok "no README line is over $max_cols characters" ||
    notok "no README line is over $max_cols characters" "$(head -5 "$TMPD/long")"

# the checks can fail: a line of 121 characters (some of them two bytes) is found, one of 120
# with as many bytes as 180 is not
{
    printf 'α%.0s' $(seq 60); printf 'x%.0s' $(seq 60); echo
    printf 'x%.0s' $(seq 121); echo
} >"$TMPD/planted"
too_long "$TMPD/planted" >"$TMPD/found" || true
[ "$(cat "$TMPD/found")" = "2: 121 characters" ] && ok "the length check counts characters, not bytes" ||
    notok "the length check counts characters, not bytes" "$(cat "$TMPD/found")"

# Quick start: the block after its heading holds exactly two commands
awk '/^## Quick start/ { q = 1; next } q && /^```/ { if (b) exit; b = 1; next } b { print }' "$readme" \
    >"$TMPD/quick"
[ "$(wc -l <"$TMPD/quick")" -eq 2 ] && ok "the Quick start is two commands" ||
    notok "the Quick start is two commands" "$(cat "$TMPD/quick")"
second=$(sed -n 2p "$TMPD/quick")
if [ ! -f "$top_srcdir/.ci/run" ]; then
    ok "CI runs the Quick start's second command # SKIP no .ci/run (a tarball)"
elif grep -qxF "$second 2>&1 | tee \"\$log\"" "$top_srcdir/.ci/run"; then
    ok "CI runs the Quick start's second command"
else
    notok "CI runs the Quick start's second command" "'$second' is not in .ci/run"
fi

# links and pictures: every relative target exists
grep -o '](\([^)#]*\)[)#]' "$readme" | sed 's/^](//; s/.$//' | grep -v '^[a-z]*:' | sort -u >"$TMPD/links"
missing=$(while read -r f; do [ -e "$top_srcdir/$f" ] || echo "$f"; done <"$TMPD/links")
[ -s "$TMPD/links" ] && [ -z "$missing" ] && ok "every file the README links to exists ($(wc -l <"$TMPD/links"))" ||
    notok "every file the README links to exists" "missing: $missing"
for f in doc/commands.md doc/vehicle-format.md doc/theory.md doc/performance.md doc/hacking.md doc/splane.1; do
    grep -qF "]($f" "$readme" && ok "the README links to $f" || notok "the README links to $f"
done
finish
