#!/bin/sh
# externs.sh - the program's extern symbols that no other file of the program uses, from
# the built objects (nm): "tests only" (beyond its own file, only tests/ or doc/gendoc use
# it: an internal function the tests reach into, or dead code with a test) and "own file
# only" (could be static, or is dead where its own file does not use it either). -Wunused
# cannot see these: an extern function always counts as used. A handler reached only
# through its own file's descriptor (cmd_desc_*) is listed too. Run after make check, from
# the build folder: sh scripts/externs.sh [BUILDDIR]
set -eu
cd "${1:-.}"
[ -f libsplane.a ] || { echo "externs.sh: no libsplane.a here (build first)" >&2; exit 1; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/externs.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
# the program's objects: the library's members and the front end's (not the OOM build's)
nm -A -g libsplane.a src/ui/splane-*.o src/splane-main.o 2>/dev/null >"$tmp/prog"
awk '$2 ~ /^[TDRBC]$/ { f = $1; sub(/:[^:]*$/, "", f); print $3, f }' "$tmp/prog" |
    sort -u >"$tmp/defs"
awk '$2 == "U" { f = $1; sub(/:[^:]*$/, "", f); print $3, f }' "$tmp/prog" | sort -u >"$tmp/uses"
# what the tests, the fuzz targets, the benchmarks and gendoc use
find tests doc -name '*.o' 2>/dev/null | xargs -r nm -u 2>/dev/null |
    awk 'NF == 2 { print $2 }' | sort -u >"$tmp/tuses"
while read -r sym file; do
    [ "$sym" = main ] && continue
    awk -v s="$sym" -v f="$file" '$1 == s && $2 != f { found = 1 } END { exit !found }' \
        "$tmp/uses" && continue
    if grep -qx "$sym" "$tmp/tuses"; then
        echo "tests only:    $sym ($file)"
    else
        echo "own file only: $sym ($file)"
    fi
done <"$tmp/defs" | sort
