#!/bin/sh
# editing.sh - editing through the real program: save FILE names the new
# session file, saved numbers are the shortest that read back, journals replay from any
# folder and never save on replay, load asks about unsaved edits, error locations, -o
# created, implausible flight conditions noted, one set of rules for every file written.
. "$(dirname "$0")/lib.sh"
cd "$top_srcdir"
W="$TMPD/w"
mkdir -p "$W"
cp vehicles/bizjet.veh "$W/b.veh"
chmod 644 "$W/b.veh" # writable even from a read-only source tree (distcheck)
# has RE FILE: FILE holds a line matching the extended regular expression RE
has() { grep -Eq -- "$1" "$2"; }

# 1. save FILE says that FILE is now the session's file
"$SPLANE" -c "load $W/b.veh; set Nr -0.3; save $W/other.veh; save" >"$TMPD/o" 2>"$TMPD/e" || true
has "^saved $W/other.veh; it is now the session's file" "$TMPD/o" && [ "$(grep -c '^saved ' "$TMPD/o")" = 2 ] &&
    has "^saved $W/other.veh\$" "$TMPD/o" &&
    ok "save FILE says FILE is now the session's file; the plain save writes there" ||
    notok "save FILE says FILE is now the session's file" "$(cat "$TMPD/o" "$TMPD/e")"

# 2. saved values: the shortest text that reads back (exponents without '+' or leading
# zeros); a longer value pushes the comment only as far as needed, a shorter one keeps it
cp vehicles/bizjet.veh "$W/n.veh"
chmod 644 "$W/n.veh"
"$SPLANE" -c "load $W/n.veh; set Nbeta 12.0912345678; set Nr 2; set Yp -1e-5; set Lr *= 1.1; save; show derivatives" >"$TMPD/o1" 2>"$TMPD/e" || true
"$SPLANE" -c "load $W/n.veh; show derivatives" 2>>"$TMPD/e" | sed -n '/: derivatives/,$p' >"$TMPD/o2.d" || true
col() { awk -v k="$1" '$1 == k { print index($0, ";") }' "$2"; }
c0=$(col Nbeta vehicles/bizjet.veh) c1=$(col Nbeta "$W/n.veh") r0=$(col Nr vehicles/bizjet.veh) r1=$(col Nr "$W/n.veh")
has '^Nbeta  = 12.0912345678 ;' "$W/n.veh" && [ "$c1" -gt "$c0" ] && [ "$r1" = "$r0" ] &&
    ok "a longer value pushes the comment by what it needs; a shorter one keeps the column" ||
    notok "the comment column" "$c0 $c1 $r0 $r1: $(grep -E '^(Nbeta|Nr) ' "$W/n.veh")"
has '^Yp *= -1e-5( |$)' "$W/n.veh" && has '^Lr *= 0.27511 ' "$W/n.veh" &&
    sed -n '/: derivatives/,$p' "$TMPD/o1" | cmp -s - "$TMPD/o2.d" &&
    ok "values are the shortest text that reads back (-1e-5, not -1e-05)" ||
    notok "values are the shortest text that reads back" "$(cat "$TMPD/e"; grep -E '^(Yp|Lr) ' "$W/n.veh")"

# 5. -c locations say which -c when there are several; scripts keep FILE:LINE
set +e
"$SPLANE" -k -c "set nosuch 1" -c "echo a; set Nr x" vehicles/bizjet.veh >/dev/null 2>"$TMPD/e"
"$SPLANE" -c "echo a; set nosuch 1" vehicles/bizjet.veh >/dev/null 2>>"$TMPD/e"
printf 'echo a\nset nosuch 1\n' >"$W/s.spl"
"$SPLANE" -f "$W/s.spl" vehicles/bizjet.veh >/dev/null 2>>"$TMPD/e"
set -e
has "^-c#1:1: set: unknown parameter 'nosuch'" "$TMPD/e" && has "^-c#2:2: set: malformed number 'x'" "$TMPD/e" &&
    ok "several -c: errors name which, -c#N:M" || notok "several -c: errors name which, -c#N:M" "$(cat "$TMPD/e")"
has "^-c:2: set: unknown parameter" "$TMPD/e" && ok "one -c: errors read -c:M" || notok "one -c: errors read -c:M" "$(cat "$TMPD/e")"
has "^$W/s.spl:2: set: unknown parameter" "$TMPD/e" && ok "scripts keep FILE:LINE:" || notok "scripts keep FILE:LINE:" "$(cat "$TMPD/e")"

# 4. load over unsaved edits in a script (no one to ask): loads, with a note; -f: silently
"$SPLANE" -c "load $W/b.veh; set Nr -0.3; load $W/b.veh; diff; set Nr -0.3; load -f $W/b.veh" >"$TMPD/o" 2>"$TMPD/e" || true
[ "$(grep -c "note: the unsaved edits of 'bizjet' are dropped" "$TMPD/e")" = 1 ] && has "bizjet: no changes since it was loaded" "$TMPD/o" &&
    [ "$(grep -c '^loaded bizjet' "$TMPD/o")" = 3 ] &&
    ok "a script's load over unsaved edits loads, with a note on stderr; load -f without" ||
    notok "a script's load over unsaved edits loads, with a note on stderr" "$(cat "$TMPD/o" "$TMPD/e")"

# 6. the -o folder is made when missing (mkdir -p); a clear error when it cannot be
"$SPLANE" -o "$W/out/a/b/" -c "load vehicles/bizjet.veh; set plot.dryrun on; plot splane lat s.png" >"$TMPD/o" 2>"$TMPD/e" &&
    [ -d "$W/out/a/b" ] && [ -f "$W/out/a/b/s.png.gp" ] && ok "-o makes a missing folder and its parents" ||
    notok "-o makes a missing folder and its parents" "$(cat "$TMPD/e"; ls -R "$W/out" 2>&1)"
: >"$W/plain"
set +e
"$SPLANE" -o "$W/plain/sub" -c "echo x" >"$TMPD/o" 2>"$TMPD/e"
rc=$?
set -e
[ $rc = 2 ] && has "^splane: --outdir: cannot create folder '$W/plain/sub': '$W/plain' exists and is not a folder" "$TMPD/e" &&
    ok "-o under a file: a usage error that names the file" || notok "-o under a file: a usage error that names the file" "exit $rc: $(cat "$TMPD/e")"

# 3. a journal replays from any folder (absolute file names) and never saves on replay
mkdir -p "$W/rec" "$W/elsewhere"
cp vehicles/bizjet.veh "$W/rec/v.veh"
chmod 644 "$W/rec/v.veh"
printf 'set Nbeta 2\n' >"$W/rec/more.spl"
(cd "$W/rec" && "$SPLANE" -c "load v.veh; record j.spl; set Nr -0.3; source more.spl; save ./v2.veh; set Nr -0.4; save; set plot.dryrun on; plot splane lat p.png; modes lat; record off") >"$TMPD/live" 2>"$TMPD/e" || true
echo "changed by hand" >"$W/rec/v2.veh"
(cd "$W/elsewhere" && "$SPLANE" -f ../rec/j.spl) >"$TMPD/replay" 2>>"$TMPD/e" || true
sed -n '/modes of lat/,$p' "$TMPD/live" | grep -v '^stopped recording' >"$TMPD/l2"
sed -n '/modes of lat/,$p' "$TMPD/replay" >"$TMPD/r2"
cmp -s "$TMPD/l2" "$TMPD/r2" && [ -s "$TMPD/l2" ] && ok "a journal replays from another folder" ||
    notok "a journal replays from another folder" "$(cat "$TMPD/e" "$W/rec/j.spl"; diff "$TMPD/l2" "$TMPD/r2" | head)"
has "^load $W/rec/v.veh\$" "$W/rec/j.spl" && has "^source $W/rec/more.spl\$" "$W/rec/j.spl" &&
    has "^plot splane lat $W/rec/p.png\$" "$W/rec/j.spl" &&
    ok "the journal records absolute paths of load, source and plot files" || notok "the journal records absolute paths" "$(cat "$W/rec/j.spl")"
has "^# save $W/rec/v2.veh   \(not replayed: saving is left to you\)\$" "$W/rec/j.spl" &&
    [ "$(cat "$W/rec/v2.veh")" = "changed by hand" ] && ! has '^save' "$W/rec/j.spl" &&
    ok "save is recorded commented out with a note; the replay overwrote nothing" ||
    notok "save is recorded commented out; the replay overwrote nothing" "$(cat "$W/rec/j.spl" "$W/rec/v2.veh")"

# 7. an implausible flight condition for the unit system: a note in text and JSON
"$SPLANE" --json -c "load tests/data/us-no-units.veh" >"$TMPD/o" 2>"$TMPD/e" || true
has '"notes":\["rho = 0.002377 kg/m\^3 is implausible for air in SI units.*units = US' "$TMPD/o" &&
    ok "a US file without units = US: a note in JSON" || notok "a US file without units = US: a note in JSON" "$(cat "$TMPD/o" "$TMPD/e")"
"$SPLANE" --json -c "load vehicles/bizjet.veh" >"$TMPD/o" 2>"$TMPD/e" || true
! has '"notes"' "$TMPD/o" && ok "a plausible vehicle: no notes" || notok "a plausible vehicle: no notes" "$(cat "$TMPD/o")"

# 8. every file splane writes goes through one set of rules (base/fsutil.h, fs_check_target):
# the same refusal, in the same words, from save, record, a plot and a plot's script
mkdir -p "$W/rules"
cp vehicles/bizjet.veh "$W/rules/t.veh"
chmod 644 "$W/rules/t.veh"
for f in s.veh j.spl p.png q.png.gp; do ln -s "$W/rules/t.veh" "$W/rules/$f"; done
"$SPLANE" -k -c "load vehicles/bizjet.veh; save -f $W/rules/s.veh; record -f $W/rules/j.spl; plot splane lat $W/rules/p.png; set plot.dryrun on; plot splane lat $W/rules/q.png" >"$TMPD/o" 2>"$TMPD/e" || true
n=$(grep -c "cannot [a-z ]* '$W/rules/[a-z.]*': it is not a regular file but a symbolic link (to '$W/rules/t.veh')" "$TMPD/e" || true)
[ "$n" = 4 ] && cmp -s "$W/rules/t.veh" vehicles/bizjet.veh &&
    ok "a symbolic link: save, record, plot and its script refuse it alike" ||
    notok "a symbolic link: save, record, plot and its script refuse it alike" "$n: $(cat "$TMPD/e")"
rm -f "$W/rules/"*.veh "$W/rules/"*.spl "$W/rules/"*.png "$W/rules/"*.gp
echo old >"$W/rules/r.png.gp"
chmod 444 "$W/rules/r.png.gp"
cp vehicles/bizjet.veh "$W/rules/r.veh"
chmod 444 "$W/rules/r.veh"
"$SPLANE" -k -c "load $W/rules/r.veh; set Nr -0.3; save; set plot.dryrun on; plot splane lat $W/rules/r.png" >"$TMPD/o" 2>"$TMPD/e" || true
has "cannot save to '$W/rules/r.veh': it is read-only \(mode 0444\)" "$TMPD/e" &&
    has "cannot write '$W/rules/r.png.gp': it is read-only \(mode 0444\)" "$TMPD/e" && [ "$(cat "$W/rules/r.png.gp")" = old ] &&
    ok "a read-only file: save and a plot's script refuse it alike" ||
    notok "a read-only file: save and a plot's script refuse it alike" "$(cat "$TMPD/e")"
chmod 644 "$W/rules/r.png.gp"
ln "$W/rules/r.png.gp" "$W/rules/h.png.gp"
"$SPLANE" -c "load vehicles/bizjet.veh; set plot.dryrun on; plot splane lat $W/rules/h.png" >"$TMPD/o" 2>"$TMPD/e" || true
has "cannot write '$W/rules/h.png.gp': it has 2 hard links, which keep the old text when it is replaced" "$TMPD/e" &&
    [ "$(cat "$W/rules/r.png.gp")" = old ] && ok "a file with other hard links: a plot refuses it as save does" ||
    notok "a file with other hard links: a plot refuses it as save does" "$(cat "$TMPD/e")"

finish
