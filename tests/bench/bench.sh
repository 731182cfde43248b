#!/bin/sh
# bench.sh - 'make bench': medians and ratios against baselines run in the same script.
#  1. splane --version, and load + modes + compare of the business jet (whole process)
#  2. in-process: analysis and edit latency against a bare dgeev (bench_core); the nonlinear
#     engine's trim, linearization and 60 s responses (bench_nonlin), the F-16's against
#     GNU Octave (tests/bench/octave-f16.m) when installed; a tracked 100,000-point
#     sweep against a dgeev loop, and sens in eig-equivalents (bench_sweep; bench_sens: the
#     engine and the 'sens lat' command); the same sweep as a whole process against the
#     dgeev floor as a process and GNU Octave (tests/bench/octave-sweep.m) when octave-cli
#     is installed, in one run; the numeric job against an empty program with the same
#     shared libraries (tests/bench/empty.c)
#  3. plots: a splane script rendering the two demo PNGs through its persistent gnuplot,
#     against gnuplot rendering the same two dry-run scripts in one process, and one
#     gnuplot process per plot. Goal: splane <= 1.3x gnuplot's own time.
set -eu
: "${top_srcdir:=$(cd "$(dirname "$0")/../.." && pwd)}"
: "${top_builddir:=$top_srcdir}"
SPLANE="$top_builddir/splane"
N=${BENCH_RUNS:-11}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cd "$top_srcdir"

# med CMD...: median wall time of N runs of CMD, in ms
med() {
    i=0
    : >"$T/times"
    while [ $i -lt "$N" ]; do
        s=$(date +%s%N)
        "$@" >/dev/null 2>&1
        e=$(date +%s%N)
        echo $(((e - s) / 1000)) >>"$T/times"
        i=$((i + 1))
    done
    sort -n "$T/times" | awk '{a[NR]=$1} END {printf "%.2f", a[int((NR+1)/2)]/1000}'
}
ratio() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.2f", a/b}'; }

# per-run cost of a command: N runs back to back (100 unless $RUNS says), divided; the
# median of 5 such batches (one batch per date call, so the timer's own fork costs nothing
# per run), in ms
per_run() {
    n=${RUNS:-100}
    : >"$T/batches"
    for b in 1 2 3 4 5; do
        s=$(date +%s%N)
        i=0
        while [ $i -lt "$n" ]; do
            "$@" >/dev/null 2>&1
            i=$((i + 1))
        done
        e=$(date +%s%N)
        echo $(((e - s) / n)) >>"$T/batches"
    done
    sort -n "$T/batches" | awk '{a[NR]=$1} END {printf "%.2f", a[3]/1000000}'
}
echo "== process timings (median of 5 batches of 100 runs, ms per run)"
tn=$(per_run /bin/true)
v=$(per_run "$SPLANE" --version)
t=$(per_run "$SPLANE" -c "load vehicles/bizjet.veh; modes lat; compare lat")
net() { awk -v a="$1" -v b="$2" 'BEGIN{printf "%.2f", a-b}'; }
echo "/bin/true (process start baseline)       $tn ms"
echo "splane --version                         $v ms   net $(net "$v" "$tn") ms (target < 5 ms)"
echo "load + modes + compare (bizjet)          $t ms   net $(net "$t" "$tn") ms"
# the same in GNU Octave with the control package (when installed: it is not a dependency)
# the two linkings (make bench relinks splane both ways from this build's objects): shared
# libraries, the default, and static archives (--enable-static-deps)
case "${STATIC_DEPS:-}" in
yes) echo "(this build links its dependencies statically: --enable-static-deps)" ;;
no) echo "(this build links its dependencies as shared libraries, the default)" ;;
esac
for k in shared static; do
    b="$top_builddir/tests/bench/splane-$k"
    if [ -x "$b" ]; then
        kv=$(per_run "$b" --version)
        kt=$(per_run "$b" -c "load vehicles/bizjet.veh; modes lat; compare lat")
        printf '%-40s %s ms   net %s ms; load + modes + compare %s ms\n' "splane --version, $k libraries" \
            "$kv" "$(net "$kv" "$tn")" "$kt"
    else
        echo "splane --version, $k libraries: not built (its archives do not link: see configure)"
    fi
done
if command -v octave-cli >/dev/null 2>&1 && octave-cli --norc -q --eval 'pkg load control' >/dev/null 2>&1; then
    oct='pkg load control; F=[-0.1079 1.9011 0.0566 0; -1 -0.1567 0 0.0958; 0.2501 -2.408 -1.1616 0; 0 0 1 0]; G=[0 -1.1196; 0 0; 2.3106 0; 0 0]; damp(ss(F,G,eye(4),0)); damp(ss(F(1:2,1:2),G(1:2,2),eye(2),0)); damp(ss(F(3:4,3:4),G(3:4,1),eye(2),0));'
    o=$(RUNS=5 per_run octave-cli --norc -q --eval "$oct")
    echo "GNU Octave + control, the same           $o ms   net $(net "$o" "$tn") ms   Octave/splane (net) $(ratio "$(net "$o" "$tn")" "$(net "$t" "$tn")")x (target >= 100x)"
else
    echo "GNU Octave + control: not installed (a 232 ms measured before gives Octave/splane (net) $(ratio 232 "$(net "$t" "$tn")")x; target >= 100x)"
fi

echo "== in-process timings"
"$top_builddir/tests/bench/bench_core" vehicles/bizjet.veh
# a coefficient vehicle: its edits also rebuild full12, lon6, lat6 (doc/performance.md)
"$top_builddir/tests/bench/bench_core" tests/data/coef6.veh Cnr
# the nonlinear engine: trim + linearization, 60 s nonlinear responses at 100 Hz (CPU time)
"$top_builddir/tests/bench/bench_nonlin" tests/data/coef6.veh
# the F-16 of Stevens & Lewis (tabulated): trim + linearization, goal < 1 ms
"$top_builddir/tests/bench/bench_nonlin" vehicles/f16.veh || true
# ... at xcg 0.35 its pitch divergence (+0.098 1/s) takes a 0.01 rad doublet through the
# vertical at t = 42 s (theta -90 deg) and stalls the integrator near +90 deg at 49 s: the
# same responses at the stable xcg 0.30, and at 0.35 with a 0.001 rad doublet
XCG=0.30 "$top_builddir/tests/bench/bench_nonlin" vehicles/f16.veh || true
AMP=0.001 "$top_builddir/tests/bench/bench_nonlin" vehicles/f16.veh || true
# the F-16 against GNU Octave (tests/bench/octave-f16.m: an independent model of Stevens &
# Lewis's equations, reading the same tables), when installed: trim + linearization at 502
# ft/s and a 60 s elevator doublet (0.01 rad, 1 s) at 100 Hz output, rkf45 against ode45
# at 1e-8, CPU time, both at xcg 0.30 (stable; at 0.35 the 60 s response diverges)
if command -v octave-cli >/dev/null 2>&1; then
    sed 's/^xcg .*/xcg = 0.30/' vehicles/f16.veh >"$T/f16-30.veh"
    "$top_builddir/tests/bench/bench_nonlin" "$T/f16-30.veh" >"$T/nl.txt" 2>&1 || true
    st=$(sed -n 's/^trim + linearize (f16): \([0-9.]*\) ms.*/\1/p' "$T/nl.txt")
    sd=$(sed -n 's/.*rkf45, elevator doublet: median \([0-9.]*\) ms.*/\1/p' "$T/nl.txt")
    octave-cli --norc -q tests/bench/octave-f16.m vehicles/f16.veh bench xcg=0.30 runs="$N" \
        out="$T/o16.csv" >"$T/oct.txt" 2>/dev/null || true
    ot=$(sed -n 's/^octave trim + linearize[^:]*: \([0-9.]*\) ms.*/\1/p' "$T/oct.txt")
    od=$(sed -n 's/^octave nonlinear 60 s.*median \([0-9.]*\) ms.*/\1/p' "$T/oct.txt")
    "$SPLANE" -c "load $T/f16-30.veh; export -f csv $T/s16.csv sim nonlinear doublet dE 0.01rad 1 tmax 60 dt 0.01" >/dev/null 2>&1 || true
    dth=$(awk -F, 'NR == FNR { if ($1 ~ /^[0-9]/) s[$1 + 0] = $5; next }
        FNR == 1 { t0 = $2 } { d = $2 - t0 - s[$1 + 0]; if (d < 0) d = -d; if (d > m) m = d }
        END { printf "%.2g", m }' "$T/s16.csv" "$T/o16.csv" 2>/dev/null || echo "?")
    echo "the F-16 at xcg 0.30 against GNU Octave (tests/bench/octave-f16.m), CPU time, medians:"
    if [ -n "$st" ] && [ -n "$ot" ]; then
        echo "  trim + linearization (502 ft/s)        splane $st ms, Octave $ot ms   splane/Octave $(awk -v a="$st" -v b="$ot" 'BEGIN {printf "%.2g", a/b}') (Octave/splane $(ratio "$ot" "$st")x)"
    else
        echo "  trim + linearization: a figure is missing (bench_nonlin: '$st', Octave: '$ot')"
    fi
    if [ -n "$sd" ] && [ -n "$od" ]; then
        echo "  60 s doublet at 100 Hz (rkf45, ode45)  splane $sd ms, Octave $od ms   splane/Octave $(awk -v a="$sd" -v b="$od" 'BEGIN {printf "%.2g", a/b}') (Octave/splane $(ratio "$od" "$sd")x)"
        echo "  the two responses' theta agree to $dth deg"
    else
        echo "  60 s doublet: a figure is missing (bench_nonlin: '$sd', Octave: '$od')"
    fi
else
    echo "the F-16 against GNU Octave: octave-cli not installed"
fi
"$top_builddir/tests/bench/bench_sweep" vehicles/bizjet.veh
# the same sweep as whole processes, in rounds that take each in turn (a load that comes
# and goes then weighs on all three alike), medians of 5: splane (load, tracked sweep on
# both cores, CSV), the floor (bench_sweep ... floor: the same matrices' eigenvalues by a
# bare dgeev loop in C, one thread, nothing written) and GNU Octave's loop of eig and
# dlmwrite (tests/bench/octave-sweep.m) when installed
# once TAG CMD...: one run of CMD, its wall time (and with /usr/bin/time its CPU time, user
# + system, both threads' of splane) in ms appended to $T/w.TAG ($T/c.TAG)
once() {
    tag=$1
    shift
    s=$(date +%s%N)
    if [ -x /usr/bin/time ]; then
        /usr/bin/time -f "%U %S" -o "$T/cpu" "$@" >/dev/null 2>&1
        awk '{printf "%d\n", ($1 + $2) * 1000000}' "$T/cpu" >>"$T/c.$tag"
    else
        "$@" >/dev/null 2>&1
    fi
    e=$(date +%s%N)
    echo $(((e - s) / 1000)) >>"$T/w.$tag"
}
medf() { [ -s "$1" ] && sort -n "$1" | awk '{a[NR]=$1} END {printf "%.1f", a[int((NR+1)/2)]/1000}' || echo "?"; }
have_octave=0
command -v octave-cli >/dev/null 2>&1 && have_octave=1
rm -f "$T"/w.* "$T"/c.*
for r in 1 2 3 4 5; do
    once splane "$SPLANE" -c "load vehicles/bizjet.veh; export -f csv $T/s.csv sweep Nbeta 0.5 3 100000 lat"
    once floor "$top_builddir/tests/bench/bench_sweep" vehicles/bizjet.veh 100000 floor
    [ $have_octave = 1 ] && once octave octave-cli --norc -q tests/bench/octave-sweep.m "$T/o.csv"
done
echo "sweep Nbeta 0.5 3 100000 lat to CSV, whole processes, interleaved, median of 5 (ms):"
echo "                                            wall      CPU (user + system)"
ws=$(medf "$T/w.splane")
cs=$(medf "$T/c.splane")
wf=$(medf "$T/w.floor")
cf=$(medf "$T/c.floor")
printf '  splane (tracked, both cores, CSV)  %9s  %9s   (%s bytes of CSV)\n' "$ws" "$cs" "$(wc -c <"$T/s.csv")"
printf '  floor: dgeev loop, same matrices   %9s  %9s   splane/floor wall %s\n' "$wf" "$cf" "$(ratio "$ws" "$wf")"
echo "    (C, one thread, nothing written: bench_sweep FILE N floor)"
if [ $have_octave = 1 ]; then
    wo=$(medf "$T/w.octave")
    co=$(medf "$T/c.octave")
    printf '  GNU Octave (eig loop, dlmwrite)    %9s  %9s\n' "$wo" "$co"
    echo "  Octave/splane: wall $(ratio "$wo" "$ws")x, CPU $([ "$cs" != "?" ] && ratio "$co" "$cs" || echo "?")x (goal >= 5x)"
else
    echo "  GNU Octave: octave-cli not installed"
fi
# the numeric job as a process against an empty program linked with the same shared
# libraries (tests/bench/empty.c): what splane adds to the dynamic loader's start-up
job="load vehicles/bizjet.veh; compare lat; tf lat p dA; modes"
te=$(per_run "$top_builddir/tests/bench/empty")
tj=$(per_run "$SPLANE" -c "$job")
echo "numeric job '$job', median of 5 batches of 100 runs:"
echo "  empty program, the same shared libraries  $te ms"
echo "  splane                                    $tj ms   splane/empty $(ratio "$tj" "$te") (goal <= 1.2)"
# sens of every parameter of lat in eig-equivalents, the engine and the command
"$top_builddir/tests/bench/bench_sens" vehicles/bizjet.veh

if command -v gnuplot >/dev/null 2>&1; then
    echo "== plots: the two demo PNGs (median of $N runs, ms)"
    cat >"$T/plots.spl" <<EOS
load vehicles/bizjet.veh
plot splane $T/a.png
plot time initial lat beta=5deg with dr tmax 20 $T/b.png
EOS
    "$SPLANE" -c "load vehicles/bizjet.veh; set plot.dryrun on; plot splane $T/a.png; plot time initial lat beta=5deg with dr tmax 20 $T/b.png" >/dev/null
    sp=$(med "$SPLANE" -f "$T/plots.spl")
    g1=$(med gnuplot "$T/a.png.gp" "$T/b.png.gp")
    g2=$(med sh -c "gnuplot '$T/a.png.gp'; gnuplot '$T/b.png.gp'")
    gs=$(med sh -c "echo | gnuplot")
    echo "splane script (load, sim, 2 PNGs)        $sp ms"
    echo "gnuplot, both dry-run scripts, 1 process $g1 ms   ratio splane/gnuplot $(ratio "$sp" "$g1")  (goal <= 1.3)"
    echo "gnuplot, one process per plot           $g2 ms   ratio splane/that    $(ratio "$sp" "$g2")"
    echo "gnuplot start alone                      $gs ms"
fi

# peak memory of a session with plots, the gnuplot child excluded: VmHWM of splane itself,
# read while it waits on its input after the plots
if command -v gnuplot >/dev/null 2>&1 && [ -r /proc/self/status ]; then
    { printf 'load vehicles/bizjet.veh\nplot splane %s/m1.png\nplot time initial lat beta=5deg %s/m2.png\nmodes\ncompare\n' "$T" "$T"; sleep 2; } | "$SPLANE" >/dev/null 2>&1 &
    sleep 1.5
    pid=$(pgrep -n -x splane || true)
    if [ -n "$pid" ] && [ -r "/proc/$pid/status" ]; then
        hwm=$(awk '/VmHWM/ {print $2}' "/proc/$pid/status")
        echo "== memory: peak RSS of a session with two plots: $((hwm / 1024)) MB ($hwm kB; target < 20 MB)"
    fi
    wait
fi
