#!/bin/sh
# interrupt.sh - signals during long commands. Ctrl-C (SIGINT) during a plot, a run of sims
# and a sweep at the prompt and during a plot and a sweep in the screen (tmux), and during a
# sweep, a grid and a contour plot in a script: the command is cancelled with a
# message, the session goes on; in a script (-f, with or without -k): the script stops with
# status 1 and a message. SIGTERM and SIGHUP during save, record and a plot, in a script and
# at the prompt: death by that signal, the files replaced whole or not at all. In every
# case no temporary file is left (beside the target, in TMPDIR) and an existing plot file
# is intact.
. "$(dirname "$0")/lib.sh"
cd "$top_srcdir"
. "$top_srcdir/tests/tmuxlib.sh"
export XDG_STATE_HOME="$TMPD/state"
W="$TMPD/w"
# gnuplot takes seconds over 200001 points of two models: time enough to interrupt
LONGPLOT="plot time initial lat beta=5deg with dr dt 0.001 tmax 200 out/p.png"
SIM="sim initial lat beta=5deg dt 0.001 tmax 200"
# a sweep of a million points takes seconds: time enough to interrupt
SWEEP="sweep Nr -0.1 -5 1000000 lat"
# fresh: $W with the vehicle, out/p.png (an older plot, to stay intact), an empty TMPDIR
fresh() {
    rm -rf "$W"
    mkdir -p "$W/out" "$W/tmp"
    vcopy vehicles/bizjet.veh "$W/bizjet.veh"
    printf 'an older plot\n' >"$W/out/p.png"
}
# no_temp WHAT: nothing left in TMPDIR, no hidden temporary file beside the targets
no_temp() {
    left=$(cd "$W" && ls -A tmp; ls -A out | grep '^\.' || true; ls -A . | grep '^\.' || true)
    [ -z "$left" ] && ok "$1: no temporary file left" || notok "$1: no temporary file left" "$left"
}
intact() {
    [ "$(cat "$W/out/p.png")" = "an older plot" ] && ok "$1: the existing plot file is intact" ||
        notok "$1: the existing plot file is intact" "$(ls -la "$W/out")"
}
# bg ARGS...: splane in $W in the background, SIGINT not ignored (an asynchronous list
# ignores it otherwise), TMPDIR private; its pid in $pid
bg() {
    (cd "$W" && exec env --default-signal=INT TMPDIR="$W/tmp" "$SPLANE" "$@" >"$TMPD/out" 2>"$TMPD/err") &
    pid=$!
    echo "$pid" >>"$TMPD/pids"
}
# finish_bg: waits for it; its status in $rc
finish_bg() {
    watch_exit "$pid" 5
    rc=0
    wait "$pid" || rc=$?
}
# gp_running: gnuplot (a child of $pid) is at work (10 s at most; /proc, no procps needed)
gp_running() {
    i=0
    while [ $i -lt 200 ]; do
        for c in $(cat "/proc/$pid/task/$pid/children" 2>/dev/null); do
            [ "$(cat "/proc/$c/comm" 2>/dev/null)" = gnuplot ] && return 0
        done
        sleep 0.05
        i=$((i + 1))
    done
    return 1
}

# ---- Ctrl-C in a script ----------------------------------------------------------------
fresh
printf 'load bizjet.veh\n%s\necho after\n' "$LONGPLOT" >"$W/s.spl"
bg -f s.spl
gp_running || true
sleep 0.5
kill -INT "$pid"
finish_bg
[ $rc = 1 ] && ok "Ctrl-C in a script: status 1" || notok "Ctrl-C in a script: status 1" "status $rc; $(cat "$TMPD/err")"
grep -q "s.spl:2: plot: interrupted" "$TMPD/err" && grep -q "splane: interrupted; stopped" "$TMPD/err" &&
    ok "Ctrl-C in a script: the plot is cancelled and the script stops, with messages" ||
    notok "Ctrl-C in a script: the plot is cancelled and the script stops, with messages" "$(cat "$TMPD/err")"
grep -q after "$TMPD/out" && notok "Ctrl-C in a script: nothing after it runs" "$(cat "$TMPD/out")" ||
    ok "Ctrl-C in a script: nothing after it runs"
no_temp "Ctrl-C in a script"
intact "Ctrl-C in a script"

# -k does not go on after Ctrl-C; a run of sims is stopped as well
fresh
{ echo "load bizjet.veh"; i=0; while [ $i -lt 200 ]; do echo "$SIM"; i=$((i + 1)); done; echo "echo after"; } >"$W/s.spl"
bg -k -f s.spl
sleep 0.5
kill -INT "$pid"
finish_bg
n=$(grep -c "200001 points" "$TMPD/out" || true)
[ $rc = 1 ] && [ "$n" -lt 200 ] && ! grep -q after "$TMPD/out" && grep -q "interrupted" "$TMPD/err" &&
    ok "Ctrl-C in a script with -k: the sims stop (after $n of 200), status 1" ||
    notok "Ctrl-C in a script with -k: the sims stop, status 1" "status $rc, $n sims; $(cat "$TMPD/err")"

# Ctrl-C during a long sweep in a script: the sweep is cancelled, the script stops, the
# vehicle is as it was (nothing half-swept left behind)
fresh
printf 'load bizjet.veh\n%s\necho after\n' "$SWEEP" >"$W/s.spl"
bg -f s.spl
sleep 1
kill -INT "$pid"
finish_bg
[ $rc = 1 ] && grep -q "s.spl:2: sweep: interrupted" "$TMPD/err" && ! grep -q after "$TMPD/out" &&
    ! grep -q "swept from" "$TMPD/out" &&
    ok "Ctrl-C during a sweep in a script: the sweep is cancelled, the script stops" ||
    notok "Ctrl-C during a sweep in a script: the sweep is cancelled, the script stops" "status $rc; $(cat "$TMPD/err" "$TMPD/out")"

# Ctrl-C during a grid of two parameters (a sweep per row) and its contour plot in a
# script: cancelled within 0.5 s, the script stops. The time runs to the process's end: an
# AddressSanitizer build's leak scan at exit is not the cancellation, and on a loaded
# machine it took the time past the bound, so it is off here (the sweep's cancellation
# above is leak-checked, as every other test of that build is)
asan_saved=${ASAN_OPTIONS-}
if grep -q __asan_init "$SPLANE" 2>/dev/null; then
    export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
fi
for grid in "sweep Nr -0.1 -3 600 Lp -0.5 -2 600 of lat dutch_roll zeta" \
    "plot contour Nr -0.1 -3 600 Lp -0.5 -2 600 lat dutch_roll zeta out/c.png"; do
    fresh
    printf 'load bizjet.veh\n%s\necho after\n' "$grid" >"$W/s.spl"
    bg -f s.spl
    sleep 1
    sig_start=$(($(date +%s%N) / 1000000))
    kill -INT "$pid"
    finish_bg
    ms=$(($(date +%s%N) / 1000000 - sig_start))
    cmd=${grid%% *}
    [ $rc = 1 ] && [ $ms -le 500 ] && grep -q "s.spl:2: $cmd: interrupted" "$TMPD/err" && ! grep -q after "$TMPD/out" &&
        [ ! -e "$W/out/c.png" ] &&
        ok "Ctrl-C during a grid's $cmd in a script: cancelled within 0.5 s ($ms ms), the script stops" ||
        notok "Ctrl-C during a grid's $cmd in a script: cancelled within 0.5 s, the script stops" "status $rc, $ms ms; $(cat "$TMPD/err")"
done
if [ -n "$asan_saved" ]; then export ASAN_OPTIONS="$asan_saved"; else unset ASAN_OPTIONS; fi

# ---- SIGTERM and SIGHUP in a script: save, record, plot ---------------------------------
for sig in TERM HUP; do
    case $sig in TERM) want=143 ;; *) want=129 ;; esac
    fresh
    printf 'load bizjet.veh\nrecord out/j.spl\nset Nr -0.3\nsave\n%s\necho after\n' "$LONGPLOT" >"$W/s.spl"
    bg -f s.spl
    gp_running || true
    sleep 0.5
    kill -$sig "$pid"
    finish_bg
    [ $rc = $want ] && grep -q "splane: SIG$sig; stopped" "$TMPD/err" &&
        ok "SIG$sig during a plot in a script: splane dies of it (status $want), saying so" ||
        notok "SIG$sig during a plot in a script: splane dies of it (status $want), saying so" "status $rc; $(cat "$TMPD/err")"
    no_temp "SIG$sig in a script"
    intact "SIG$sig in a script"
    (cd "$W" && "$SPLANE" -c 'load bizjet.veh; show derivatives') 2>&1 | grep -Eq '^ *Nr +-0\.3 ' &&
        ok "SIG$sig in a script: the saved vehicle file is whole" || notok "SIG$sig in a script: the saved vehicle file is whole"
    # (the journal keeps the save as a comment: a replay never saves)
    (cd "$W" && "$SPLANE" -f out/j.spl) >"$TMPD/replay" 2>&1 && grep -q "^Nr = -0.3" "$TMPD/replay" &&
        grep -q "^# save .*(not replayed" "$W/out/j.spl" &&
        ok "SIG$sig in a script: the journal is whole and replays" || notok "SIG$sig in a script: the journal is whole and replays" "$(cat "$W/out/j.spl" "$TMPD/replay")"
done

# SIGTERM in a run of saves: the file is replaced whole or not at all
fresh
{ echo "load bizjet.veh"; i=0; while [ $i -lt 2000 ]; do echo "set Nr *= 1.0001; save"; i=$((i + 1)); done; } >"$W/s.spl"
bg -f s.spl
sleep 0.4
kill -TERM "$pid"
finish_bg
[ $rc = 143 ] && ok "SIGTERM during saves: status 143" || notok "SIGTERM during saves: status 143" "status $rc; $(tail -3 "$TMPD/err")"
no_temp "SIGTERM during saves"
(cd "$W" && "$SPLANE" -c 'load bizjet.veh') >/dev/null 2>&1 && ok "SIGTERM during saves: the vehicle file loads" ||
    notok "SIGTERM during saves: the vehicle file loads"

# ---- Ctrl-C at the prompt (tmux: the terminal sends SIGINT to splane and gnuplot) --------
fresh
start "cd '$W'; TERM=xterm TMPDIR='$W/tmp' '$SPLANE' bizjet.veh; echo PROMPT-EXITED \$?; sleep 30"
wait_for "splane bizjet>" || true
keys "$LONGPLOT" Enter
sleep 1
keys C-c
wait_for "plot: interrupted" && ok "Ctrl-C at the prompt cancels a plot, with a message" ||
    notok "Ctrl-C at the prompt cancels a plot, with a message" "$(cat "$TMPD/pane")"
keys "echo still here" Enter
wait_re "^still here" && ok "the session goes on after the cancelled plot" || notok "the session goes on after the cancelled plot" "$(cat "$TMPD/pane")"
no_temp "Ctrl-C in a plot at the prompt"
intact "Ctrl-C in a plot at the prompt"
# a line of 100 sims (some 5 s): Ctrl-C stops the sim running and the rest of the line
line="$SIM"
i=1
while [ $i -lt 100 ]; do line="$line; $SIM"; i=$((i + 1)); done
keys C-l "$line" Enter
sleep 0.5
keys C-c
keys "echo sims done" Enter
wait_re "^sims done" || true
$T capture-pane -t s -p -S - >"$TMPD/all"
n=$(grep -c "200001 points" "$TMPD/all" || true)
grep -q "interrupted" "$TMPD/all" && [ "$n" -lt 100 ] && ok "Ctrl-C at the prompt stops a line of sims (after $n of 100)" ||
    notok "Ctrl-C at the prompt stops a line of sims" "$n sims; $(tail -5 "$TMPD/all")"
# Ctrl-C during a long sweep at the prompt cancels the sweep, not the session, and
# leaves the vehicle as it was
keys C-l "$SWEEP" Enter
sleep 1.5
keys C-c
wait_for "sweep: interrupted" && ok "Ctrl-C at the prompt cancels a sweep, with a message" ||
    notok "Ctrl-C at the prompt cancels a sweep, with a message" "$(cat "$TMPD/pane")"
keys C-l "show derivatives" Enter
wait_re "^ *Nr  *-0\.1079 " && ok "the session goes on after the cancelled sweep, Nr as it was" ||
    notok "the session goes on after the cancelled sweep, Nr as it was" "$(cat "$TMPD/pane")"

keys "quit" Enter
wait_for "PROMPT-EXITED 1" && ok "the prompt quits normally afterwards (status 1: commands were cancelled)" || notok "the prompt quits normally afterwards" "$(cat "$TMPD/pane")"

# SIGTERM during a plot at the prompt, with an unsaved edit
fresh
start "cd '$W'; TERM=xterm TMPDIR='$W/tmp' sh -c 'echo \$\$ >\"$TMPD/pid\"; exec \"$SPLANE\" bizjet.veh 2>\"$TMPD/err\"'; echo \$? >'$TMPD/status'; sleep 30"
wait_file "$TMPD/pid" && pid=$(cat "$TMPD/pid") && echo "$pid" >>"$TMPD/pids"
wait_for "splane bizjet>" || true
keys "set Nr -0.3" Enter "$LONGPLOT" Enter
gp_running || true
sleep 0.5
kill -TERM "$pid"
wait_file "$TMPD/status" && [ "$(cat "$TMPD/status")" = 143 ] && ok "SIGTERM during a plot at the prompt: status 143" ||
    notok "SIGTERM during a plot at the prompt: status 143" "status $(cat "$TMPD/status" 2>/dev/null); $(cat "$TMPD/err")"
no_temp "SIGTERM during a plot at the prompt"
intact "SIGTERM during a plot at the prompt"
[ -f "$W/bizjet.veh.splane-recover" ] && ok "SIGTERM during a plot at the prompt: the edit is kept" ||
    notok "SIGTERM during a plot at the prompt: the edit is kept" "$(cat "$TMPD/err")"

# ---- Ctrl-C in the screen --------------------------------------------------------------
fresh
start "cd '$W'; TERM=xterm TMPDIR='$W/tmp' '$SPLANE' --tui bizjet.veh; echo TUI-EXITED \$?; sleep 30"
wait_for "j/k select" || true
keys C-c
wait_for "Ctrl-C cancels a running command" && ok "Ctrl-C in the idle screen only says what it does" ||
    notok "Ctrl-C in the idle screen only says what it does" "$(cat "$TMPD/pane")"
keys ":$LONGPLOT" Enter
sleep 1
keys C-c
wait_for "interrupted" && ok "Ctrl-C in the screen cancels a plot, with a message" ||
    notok "Ctrl-C in the screen cancels a plot, with a message" "$(cat "$TMPD/pane")"
keys ":set Nr -0.4" Enter
wait_for "0.183" && ok "the screen goes on after the cancelled plot" || notok "the screen goes on after the cancelled plot" "$(cat "$TMPD/pane")"
no_temp "Ctrl-C in a plot in the screen"
intact "Ctrl-C in a plot in the screen"
# Ctrl-C during a long sweep in the screen: cancelled with a message, the vehicle as it was
keys ":$SWEEP" Enter
sleep 1.5
keys C-c
wait_for "sweep: interrupted" && ok "Ctrl-C in the screen cancels a sweep, with a message" ||
    notok "Ctrl-C in the screen cancels a sweep, with a message" "$(cat "$TMPD/pane")"
keys ":diff" Enter
wait_re "Nr  *-0\.1079 *-0\.4\|Nr.*-0\.4" && ok "the screen goes on after the cancelled sweep, the edit as it was" ||
    notok "the screen goes on after the cancelled sweep, the edit as it was" "$(cat "$TMPD/pane")"
keys q # closes diff's popup
wait_for "j/k select" || true
keys q
wait_for "quit anyway?" || true
keys y Enter
wait_for "TUI-EXITED 0" && ok "the screen quits normally afterwards" || notok "the screen quits normally afterwards" "$(cat "$TMPD/pane")"
finish
