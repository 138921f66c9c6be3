#!/bin/sh
# bench/peers/run.sh (make bench-peers): rendrib against Pixie and Aqsis on
# the scenes of bench/peers/, each renderer with the shaders its own
# compiler makes of the same sources (the project's shaders/ and
# bench/peers/shaders/). For every scene and thread count the renderers run
# in turn (A B C A B C ...), RUNS times, or more where one of the frames
# takes under 0.3 CPU seconds (bench/timing.inc: about 2 CPU seconds a renderer, at
# most 41 runs), each run timed as a whole process by bench/cputime.c (its
# CPU time, user + system, to the microsecond); the medians give per scene
# the CPU time and wall ratios, ours over the peer's, and the peak RSS of
# each. The last lines are the worst CPU ratios at 1 thread:
#   ours/pixie worst ratio: R
#   ours/aqsis worst ratio: R
#
# Peers: PIXIE_HOME and AQSIS_HOME name installed trees (bin/rndr, bin/sdrc;
# bin/aqsis, bin/aqsl). Without them and with PEER_SCRIPTS (the folder of
# build_pixie.sh and build_aqsis.sh) and sources, PIXIE_SRC (a git repository
# of Pixie) or AQSIS_SRC and PARTIO_SRC, they are built first into
# $PEERS_PREFIX (default build/peers). A peer that is absent is left out.
# RENDRIB and SLC name another build of the project to measure; BASE_RENDRIB
# and BASE_SLC name one more, run in turn with the others as the peer
# "base" (its column's ratio is ours over it: a change's before and after,
# side by side under the same load). RUNS
# (default 3), THREADS (default "1 2") and SCENES (default all) narrow
# a run. Aqsis has no threads (it runs on one in every row) and no ray
# tracing (its ao and occlusion rows say "norays").
set -eu
TOP=$(pwd)
OURS=${RENDRIB:-$TOP/bin/rendrib}
SLC=${SLC:-$TOP/bin/slc}
RUNS=${RUNS:-3}
THREADS=${THREADS:-1 2}
SCENES=${SCENES:-ao occlusion classic wood stucco teapots}
PEERS_PREFIX=${PEERS_PREFIX:-$TOP/build/peers}
STANDARD="plastic matte metal marble wood brick screen ambientlight distantlight pointlight spotlight"

[ -x "$OURS" ] && [ -x "$SLC" ] || { echo "error: run make first (no $OURS)" >&2; exit 1; }

if [ -z "${PIXIE_HOME:-}" ] && [ -n "${PIXIE_SRC:-}" ] && [ -n "${PEER_SCRIPTS:-}" ]; then
    PIXIE_HOME=$PEERS_PREFIX/pixie
    [ -x "$PIXIE_HOME/bin/rndr" ] || sh "$PEER_SCRIPTS/build_pixie.sh" "$PIXIE_SRC" "$PIXIE_HOME" "$PEERS_PREFIX/pixie-src"
fi
if [ -z "${AQSIS_HOME:-}" ] && [ -n "${AQSIS_SRC:-}" ] && [ -n "${PARTIO_SRC:-}" ] && [ -n "${PEER_SCRIPTS:-}" ]; then
    AQSIS_HOME=$PEERS_PREFIX/aqsis
    [ -x "$AQSIS_HOME/bin/aqsis" ] || sh "$PEER_SCRIPTS/build_aqsis.sh" "$AQSIS_SRC" "$PARTIO_SRC" "$AQSIS_HOME" "$PEERS_PREFIX/aqsis-src"
fi
PEERS=""
[ -n "${BASE_RENDRIB:-}" ] && [ -x "$BASE_RENDRIB" ] && [ -x "${BASE_SLC:-}" ] && PEERS="base"
[ -n "${PIXIE_HOME:-}" ] && [ -x "$PIXIE_HOME/bin/rndr" ] && PEERS="$PEERS pixie"
[ -n "${AQSIS_HOME:-}" ] && [ -x "$AQSIS_HOME/bin/aqsis" ] && PEERS="$PEERS aqsis"
[ -n "$PEERS" ] || echo "warning: no peer renderer (set PIXIE_HOME / AQSIS_HOME, or PEER_SCRIPTS with sources)" >&2

WORK=$(mktemp -d /tmp/bench_peers_XXXXXX)
if [ -n "${KEEP:-}" ]; then echo "images and shaders kept in $WORK"; else trap 'rm -rf "$WORK"' EXIT INT TERM; fi
. "$TOP/bench/timing.inc"
timing_setup "$WORK"

# One folder a renderer: the scenes, and the shaders its compiler made.
compile() { # renderer source.sl -> 0 when compiled
    case $1 in
    ours) "$SLC" -o "$WORK/ours/$(basename "$2" .sl).slo" "$2" ;;
    base) "$BASE_SLC" -o "$WORK/base/$(basename "$2" .sl).slo" "$2" ;;
    pixie) (cd "$WORK/pixie" && PIXIEHOME=$PIXIE_HOME "$PIXIE_HOME/bin/sdrc" "$2") ;;
    aqsis) (cd "$WORK/aqsis" && "$AQSIS_HOME/bin/aqsl" "$2") ;;
    esac
}
for r in ours $PEERS; do
    mkdir -p "$WORK/$r"
    for f in "$TOP"/bench/peers/*.rib; do
        # the shaders of this folder first (Pixie's and Aqsis's own copies of
        # the standard shaders come after)
        if head -n 1 "$f" | grep -q '^##RenderMan RIB'; then
            { echo 'Option "searchpath" "shader" [".:&"]'; cat "$f"; } >"$WORK/$r/$(basename "$f")"
        else
            cp "$f" "$WORK/$r/"   # an archive
        fi
    done
    for s in "$TOP"/bench/peers/shaders/*.sl; do
        compile "$r" "$s" >"$WORK/$r/compile.log" 2>&1 || echo "note: $r cannot compile $(basename "$s")" >&2
    done
    if [ "$r" != ours ]; then
        for s in $STANDARD; do
            compile "$r" "$TOP/shaders/$s.sl" >>"$WORK/$r/compile.log" 2>&1 ||
                echo "note: $r cannot compile shaders/$s.sl" >&2
        done
    fi
done

run_one() { # renderer scene threads -> "cpu wall rss_kib" or "fail"
    dir=$WORK/$1 who=$1 scene=$2
    case $who:$scene in aqsis:ao | aqsis:occlusion) echo norays; return ;; esac
    case $1 in
    ours) set -- "$OURS" -t "$3" "$2.rib" ;;
    base) set -- "$BASE_RENDRIB" -t "$3" "$2.rib" ;;
    pixie) set -- env PIXIEHOME="$PIXIE_HOME" "$PIXIE_HOME/bin/rndr" -t:"$3" "$2.rib" ;;
    aqsis) set -- "$AQSIS_HOME/bin/aqsis" "$2.rib" ;;
    esac
    rm -f "$dir/$scene"*.tif
    if (cd "$dir" && timed "$WORK/time" "$@" >"$WORK/out" 2>&1) &&
        ls "$dir/$scene"*.tif >/dev/null 2>&1; then
        awk '{ printf "%.4f %.4f %d\n", $1, $2, $3 }' "$WORK/time"
    else
        echo "note: $who failed on $scene.rib: $(tail -n 2 "$WORK/out" | tr '\n' ' ')" >&2
        echo fail
    fi
}

echo "machine: $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'), $(nproc) CPUs, load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "runs per figure: $RUNS, more under $SHORT_CPU s (about $REPEAT_CPU s a renderer, at most $MAX_RUNS: column runs; medians); cpu = user + system seconds; ratio = ours / peer"
printf '%-10s %3s %4s %8s %7s' scene thr runs "ours cpu" "MiB"
for p in $PEERS; do printf ' | %-6s %7s %7s %9s %7s' "$p" cpu MiB "cpu ratio" wall; done
echo
: >"$WORK/worst"
for scene in $SCENES; do
    for t in $THREADS; do
        for r in ours $PEERS; do : >"$WORK/$r.runs"; done
        for r in ours $PEERS; do run_one "$r" "$scene" "$t" >>"$WORK/$r.runs"; done
        n=$(nruns "$(cat "$WORK"/*.runs | awk '$1 + 0 > 0 && (m == "" || $1 + 0 < m) { m = $1 + 0 } END { print m + 0 }')")
        i=1
        while [ "$i" -lt "$n" ]; do
            for r in ours $PEERS; do run_one "$r" "$scene" "$t" >>"$WORK/$r.runs"; done
            i=$((i + 1))
        done
        for r in ours $PEERS; do
            if grep -q norays "$WORK/$r.runs"; then
                echo "norays - -" >"$WORK/$r.med"
            elif grep -q fail "$WORK/$r.runs"; then
                echo "fail fail fail" >"$WORK/$r.med"
            else
                for k in 1 2 3; do awk -v k="$k" '{ print $k }' "$WORK/$r.runs" | median; done |
                    tr '\n' ' ' >"$WORK/$r.med"
                echo >>"$WORK/$r.med"
            fi
        done
        read -r oc ow om <"$WORK/ours.med"
        printf '%-10s %3s %4s %8s %7s' "$scene" "$t" "$n" "$oc" "$(echo "$om" | awk '$1 != "fail" { printf "%.1f", $1 / 1024 } $1 == "fail" { print "fail" }')"
        for p in $PEERS; do
            read -r pc pw pm <"$WORK/$p.med"
            if [ "$pc" = fail ] || [ "$pc" = norays ] || [ "$oc" = fail ]; then
                printf ' | %-6s %7s %7s %9s %7s' "$p" "$pc" - - -
            else
                cr=$(awk -v a="$oc" -v b="$pc" 'BEGIN { printf "%.2f", (b > 0) ? a / b : 0 }')
                wr=$(awk -v a="$ow" -v b="$pw" 'BEGIN { printf "%.2f", (b > 0) ? a / b : 0 }')
                printf ' | %-6s %7s %7s %9s %7s' "$p" "$pc" "$(awk -v m="$pm" 'BEGIN { printf "%.1f", m / 1024 }')" "$cr" "$wr"
                echo "$p $t $cr" >>"$WORK/worst"
            fi
        done
        echo
    done
done
for p in $PEERS; do
    for t in $THREADS; do
        [ "$t" = 1 ] && continue
        w=$(awk -v p="$p" -v t="$t" '$1 == p && $2 == t { if ($3 > w) w = $3 } END { print w + 0 }' "$WORK/worst")
        echo "ours/$p worst ratio at $t threads: $w"
    done
done
for p in $PEERS; do
    w=$(awk -v p="$p" '$1 == p && $2 == 1 { if ($3 > w) w = $3 } END { print w + 0 }' "$WORK/worst")
    echo "ours/$p worst ratio: $w"
done
