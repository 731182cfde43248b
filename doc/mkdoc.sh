#!/bin/sh
# mkdoc.sh GENDOC SRCDIR OUTDIR - writes vehicle-format.md, commands.md and splane.1 from the
# program's tables into OUTDIR (the Makefile's 'make doc' uses SRCDIR/doc). commands.md ends
# with a part written by hand, from its marker line on: kept from SRCDIR/doc/commands.md.
set -eu
gendoc=$1 src=$2 out=$3
"$gendoc" params >"$out/params.tmp"
sed -e "/<!-- params -->/r $out/params.tmp" -e "/<!-- params -->/d" \
    "$src/doc/vehicle-format.md.in" >"$out/vehicle-format.md"
rm -f "$out/params.tmp"
mark='^<!-- Written by hand from here to the end'
grep -q "$mark" "$src/doc/commands.md" || { echo "mkdoc.sh: no hand-written part in $src/doc/commands.md" >&2; exit 1; }
sed -n "/$mark/,\$p" "$src/doc/commands.md" >"$out/commands.hand.tmp"
"$gendoc" commands >"$out/commands.tmp"
{ cat "$out/commands.tmp"; echo; cat "$out/commands.hand.tmp"; } >"$out/commands.md"
rm -f "$out/commands.tmp" "$out/commands.hand.tmp"
# the man page's date: SOURCE_DATE_EPOCH (reproducible builds), else the last commit's, else today
if [ -n "${SOURCE_DATE_EPOCH:-}" ]; then
    date=$(date -u -d "@$SOURCE_DATE_EPOCH" +%Y-%m-%d)
else
    date=$(git -C "$src" log -1 --format=%cs 2>/dev/null || true)
    [ -n "$date" ] || date=$(date -u +%Y-%m-%d)
fi
"$gendoc" man "$date" >"$out/splane.1"
