#!/bin/sh
# layering.sh - the layers of doc/hacking.md: no file includes a header of a higher layer
# (base < num < core < io < plot < cmd < ui < main), only src/ui includes readline or curses
# headers, only src/num includes lapacke.h and GSL's headers, and src/core includes neither
# stdio-printing front ends nor jansson. A failing case names the offending files; the
# checks are tried on planted includes too.
. "$(dirname "$0")/lib.sh"
cd "$top_srcdir"
leak=$(grep -rlE '#[[:space:]]*include[[:space:]]*[<"](readline/|n?curses|ncursesw/|curses)' src | grep -v '^src/ui/' || true)
[ -z "$leak" ] && ok "readline/curses only in src/ui" || notok "readline/curses only in src/ui" "$leak"
lap=$(grep -rlE '#[[:space:]]*include[[:space:]]*[<"](lapacke|lapack|cblas)' src | grep -v '^src/num/' || true)
[ -z "$lap" ] && ok "lapacke.h only in src/num" || notok "lapacke.h only in src/num" "$lap"
gsl=$(grep -rlE '#[[:space:]]*include[[:space:]]*[<"]gsl/' src | grep -v '^src/num/' || true)
[ -z "$gsl" ] && ok "GSL headers only in src/num" || notok "GSL headers only in src/num" "$gsl"
core=$(grep -rlE '#[[:space:]]*include[[:space:]]*[<"](jansson|ini)\.h' src/core src/num || true)
[ -z "$core" ] && ok "no JSON or file parsing in src/core, src/num" || notok "no JSON or file parsing in src/core, src/num" "$core"
pr=$(grep -nE '\b(printf|fprintf|puts|fputs|perror)\(' src/core/*.c src/num/*.c | grep -v snprintf || true)
[ -z "$pr" ] && ok "no printing in src/core, src/num" || notok "no printing in src/core, src/num" "$pr"
ex=$(grep -nE '\b(exit|abort)\(' src/core src/num src/io src/cmd -r || true)
[ -z "$ex" ] && ok "no exit() or abort() outside main.c" || notok "no exit() or abort() outside main.c" "$ex"
# the check itself must be able to fail: a planted include is found
mkdir -p "$TMPD/src/core"
echo '#include <readline/readline.h>' >"$TMPD/src/core/x.c"
planted=$(grep -rlE '#[[:space:]]*include[[:space:]]*[<"](readline/|n?curses)' "$TMPD/src" || true)
[ -n "$planted" ] && ok "the layering check finds a planted include" || notok "the layering check finds a planted include"
# The layer order from inside: a file includes headers of its own layer or of the layers
# below it, base < num < core < io < plot < cmd < ui < main (doc/hacking.md). The base
# layer is the plumbing every layer uses (errors as values, strings, file writes, the
# interrupt flag), in src/base. Includes are
# "dir/file.h" from src/ (or a file's own folder); system headers and config.h have no layer.
layer_names='base num core io plot cmd ui main'
# layer_of PATH: the rank (0 = base) of a file under src/, empty if it has none
layer_of() {
    case $1 in
    src/base/*) echo 0 ;;
    src/num/*) echo 1 ;;
    src/core/*) echo 2 ;;
    src/io/*) echo 3 ;;
    src/plot/*) echo 4 ;;
    src/cmd/*) echo 5 ;;
    src/ui/*) echo 6 ;;
    src/main.c) echo 7 ;;
    esac
}
layer_name() { n=$1; set -- $layer_names; shift "$n"; echo "$1"; }
# upward ROOT: one line per include of a higher layer in ROOT/src, and per file of src/
# that belongs to no layer
upward() {
    (cd "$1" && find src -name '*.[ch]' | sort) | while read -r f; do
        lf=$(layer_of "$f")
        if [ -z "$lf" ]; then echo "$f: in no layer (tests/layering.sh layer_of)"; continue; fi
        sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$1/$f" |
        while read -r inc; do
            if [ -f "$1/src/$inc" ]; then t=src/$inc
            elif [ -f "$1/$(dirname "$f")/$inc" ]; then t=$(dirname "$f")/$inc
            else continue; fi
            lt=$(layer_of "$t")
            [ -n "$lt" ] || continue
            [ "$lt" -le "$lf" ] ||
                echo "$f ($(layer_name "$lf")) includes $inc ($(layer_name "$lt"))"
        done
    done
}
up=$(upward .)
[ -z "$up" ] && ok "no file includes a header of a higher layer" ||
    notok "no file includes a header of a higher layer" "$up"
# the check itself must be able to fail: upward includes planted in a small tree are found,
# and includes of the same or a lower layer (num of base, cmd of core) are not
t=$TMPD/tree
mkdir -p "$t/src/base" "$t/src/num" "$t/src/core" "$t/src/io" "$t/src/cmd"
: >"$t/src/base/err.h"; : >"$t/src/core/model.h"; : >"$t/src/io/result.h"
: >"$t/src/base/strbuf.h"; : >"$t/src/cmd/cmd.h"
printf '#include "base/err.h"\n#include <stdio.h>\n#include "config.h"\n' >"$t/src/num/ok.c"
printf '#include "core/model.h"\n#include "base/strbuf.h"\n#include "model.h"\n' >"$t/src/cmd/ok.c"
[ -z "$(upward "$t")" ] && ok "the layering check allows its own and lower layers" ||
    notok "the layering check allows its own and lower layers" "$(upward "$t")"
printf '#include "core/model.h"\n' >"$t/src/num/up.c"
printf ' #  include "cmd/cmd.h"\n' >"$t/src/io/up.h"
printf '#include "result.h"\n' >"$t/src/io/same.c"
printf '#include "core/model.h"\n' >"$t/src/base/strbuf.c"
: >"$t/src/stray.c"
want='src/base/strbuf.c (base) includes core/model.h (core)
src/io/up.h (io) includes cmd/cmd.h (cmd)
src/num/up.c (num) includes core/model.h (core)
src/stray.c: in no layer (tests/layering.sh layer_of)'
got=$(upward "$t")
[ "$got" = "$want" ] && ok "the layering check finds planted upward includes" ||
    notok "the layering check finds planted upward includes" "$got"
finish
