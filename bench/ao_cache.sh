#!/bin/sh
# Error against time for the occlusion cache ("maxerror", vm/aocache.c) and
# for Pixie's irradiance cache, on the closed-form scene of
# tests/scenes/ao_sphere.rib (a sphere of radius 1 at height 1.5 over the
# ground, orthographic top view; a ground point's accessibility is
# 1 - r^2 h / d^3) at RES x RES pixels, one thread. For each renderer,
# each ray count and each maxerror it prints the CPU time (user + system,
# to the microsecond by bench/cputime.c: the median of RUNS runs, or of
# more where a frame takes under 0.3 s, bench/timing.inc; one run where
# every point is traced and the frame takes longer), ours and Pixie's runs
# alternating, the rays cast (ours) and the mean and RMS error of the
# image against the closed form, then the CPU time of the same frame under
# a shader that casts no ray (each renderer's fixed cost). The
# last lines compare, for every point Pixie reaches, the fastest of ours
# whose RMS error is no larger: `ours/pixie at equal rmse: R` per point and
# `ours/pixie worst ratio at equal rmse: R`. With gnuplot it writes the
# plot (RMS error against CPU time) to $OUT/ao_cache.png.
#
# Pixie is run when PIXIEHOME names its install (bin/rndr, bin/sdrc: see
# the peers' build recipes); otherwise only our side is printed. RENDRIB
# and SLC name another build to measure; BASE_RENDRIB names one more, run
# in turn with the others and printed as "base" (a change's before and
# after under the same load). Run from the top of the tree after `make`:
# sh bench/ao_cache.sh [RES] [RUNS]
set -e
RES=${1:-256}
RUNS=${2:-3}
ROOT=$(pwd)
OUT=${OUT:-$ROOT/build/bench}
mkdir -p "$OUT"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
IMGTOOL="$ROOT/build/testtools/imgtool"
RENDRIB=${RENDRIB:-$ROOT/bin/rendrib}
SLC=${SLC:-$ROOT/bin/slc}
SAMPLES=${SAMPLES:-"16 64 256 1024"}
ERRORS=${ERRORS:-"0.6 0.3 0.1 0.03"}

cat > "$tmp/aocache.sl" <<'SL'
surface aocache(float samples = 256; float maxerror = 0)
{
    normal Nf = faceforward(normalize(N), I);
    Ci = 1 - occlusion(P, Nf, samples, "maxerror", maxerror);
    Oi = 1;
}
SL
cat > "$tmp/flat.sl" <<'SL'
surface flat() { Ci = 1; Oi = 1; }
SL
"$SLC" -o "$tmp/aocache.slo" "$tmp/aocache.sl"
"$SLC" -o "$tmp/flat.slo" "$tmp/flat.sl"
mkdir -p "$tmp/base"
cp "$tmp/aocache.slo" "$tmp/flat.slo" "$tmp/base/"

# scene SURFACE-LINE FILE DISPLAY-LINE: the closed-form scene at RES
scene() {
    sed -e "s/^  Surface .*/  $1/" -e "s/^Format 48 48 1/Format $RES $RES 1/" \
        -e "s/^Display .*/$3/" "$ROOT/tests/scenes/ao_sphere.rib" > "$2"
}
. "$ROOT/bench/timing.inc"
timing_setup "$tmp"
# run_ours RIB, run_base RIB, run_pixie RIB: one timed run, its CPU
# seconds appended to $tmp/ours.runs, base.runs or pixie.runs
run_ours() {
    (cd "$tmp" && timed "$tmp/time" "$RENDRIB" -t 1 --searchpath "$tmp" "$1") \
        >/dev/null 2>"$tmp/stderr" || { cat "$tmp/stderr" >&2; exit 1; }
    cut -d' ' -f1 "$tmp/time" >> "$tmp/ours.runs"
}
run_base() {
    [ -n "${BASE_RENDRIB:-}" ] || return 0
    cp "$tmp/$1" "$tmp/base/$1"
    (cd "$tmp/base" && timed "$tmp/time" "$BASE_RENDRIB" -t 1 --searchpath "$tmp/base" "$1") \
        >/dev/null 2>"$tmp/stderr" || { cat "$tmp/stderr" >&2; exit 1; }
    cut -d' ' -f1 "$tmp/time" >> "$tmp/base.runs"
}
run_pixie() {
    (cd "$tmp/px" && timed "$tmp/time" rndr -t:1 "$1") >/dev/null 2>"$tmp/stderr" || {
        cat "$tmp/stderr" >&2; exit 1; }
    cut -d' ' -f1 "$tmp/time" >> "$tmp/pixie.runs"
}
# pair OURS-RIB [PIXIE-RIB]: ours, the base build and Pixie in turn (each
# when given), as many rounds as nruns gives for the shortest frame of the
# first (one when every point is traced, $e is 0, and all take longer than
# SHORT_CPU); the medians into $t_ours, $t_base and $t_pixie
pair() {
    : > "$tmp/ours.runs"; : > "$tmp/base.runs"; : > "$tmp/pixie.runs"
    run_ours "$1"
    run_base "$1"
    [ -z "${2:-}" ] || run_pixie "$2"
    fast=$(cat "$tmp/ours.runs" "$tmp/base.runs" "$tmp/pixie.runs" |
        awk '$1 > 0 && (m == "" || $1 < m) { m = $1 } END { print m + 0 }')
    k=$(nruns "$fast")
    if [ "$e" = 0 ] && awk -v t="$fast" -v s="$SHORT_CPU" 'BEGIN { exit !(t >= s) }'; then k=1; fi
    r=1
    while [ "$r" -lt "$k" ]; do
        run_ours "$1"
        run_base "$1"
        [ -z "${2:-}" ] || run_pixie "$2"
        r=$((r + 1))
    done
    runs=$k
    t_ours=$(median < "$tmp/ours.runs" | awk '{ printf "%.4f", $1 }')
    t_base=$(median < "$tmp/base.runs" | awk '$1 != "fail" { printf "%.4f", $1 }')
    t_pixie=$(median < "$tmp/pixie.runs" | awk '$1 != "fail" { printf "%.4f", $1 }')
}
errors() {
    "$IMGTOOL" aosphere "$1" 1 1.5 3 256 |
        sed -n 's/.*mean error \([-0-9.]*\).*rms error \([0-9.]*\).*/\1 \2/p'
}

echo "occlusion cache, ${RES}x${RES}, 1 thread, CPU seconds: median of $RUNS runs, more under $SHORT_CPU s" \
     "(about $REPEAT_CPU s a renderer, at most $MAX_RUNS: column runs)" \
     "($(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'), load $(cut -d' ' -f1 /proc/loadavg))"
printf '%-6s %7s %8s %8s %4s %10s %10s %9s\n' who samples maxerror cpu_s runs rays mean_err rms_err
: > "$tmp/ours" ; : > "$tmp/pixie"
DISP='Display "ao.exr" "openexr" "rgba" "string exrpixeltype" "float"'
scene 'Surface "flat"' "$tmp/flat.rib" "$DISP"
PIXIE=""
if [ -n "$PIXIEHOME" ] && [ -x "$PIXIEHOME/bin/rndr" ]; then
    PIXIE=1
    export PIXIEHOME PATH="$PIXIEHOME/bin:$PATH"
    mkdir -p "$tmp/px"
    cp "$tmp/aocache.sl" "$tmp/flat.sl" "$tmp/px/"
    (cd "$tmp/px" && sdrc aocache.sl >/dev/null 2>&1 && sdrc flat.sl >/dev/null 2>&1)
fi
# Pixie writes float TIFF; its rays see the sphere through "diffuse" and
# "transmission" visibility
PDISP='Quantize "rgba" 0 0 0 0\nDisplay "ao.tif" "file" "rgba"'
pscene() {
    scene "$1" "$2" "$PDISP"
    sed -i 's/^    Attribute "visibility" "camera" \[0\]/    Attribute "visibility" "camera" [0]\n    Attribute "visibility" "diffuse" [1]\n    Attribute "visibility" "transmission" [1]/' "$2"
}
e=flat
if [ -n "$PIXIE" ]; then
    pscene 'Surface "flat"' "$tmp/px/flat.rib"
    pair flat.rib flat.rib
else
    pair flat.rib
fi
floor_ours=$t_ours floor_base=$t_base floor_pixie=$t_pixie floor_runs=$runs
# ours and Pixie alternate, configuration by configuration, so a change in
# the machine's load falls on both
for n in $SAMPLES; do
    for e in 0 $ERRORS; do
        scene "Surface \"aocache\" \"samples\" [$n] \"maxerror\" [$e]" "$tmp/s.rib" "$DISP"
        if [ -n "$PIXIE" ]; then
            pscene "Surface \"aocache\" \"samples\" [$n] \"maxerror\" [$e]" "$tmp/px/s.rib"
            pair s.rib s.rib
        else
            pair s.rib
        fi
        (cd "$tmp" && "$RENDRIB" -t 1 --stats --searchpath "$tmp" s.rib 2>"$tmp/stats")
        rays=$(awk '/rays cast/ { print $3 }' "$tmp/stats")
        set -- $(errors "$tmp/ao.exr")
        printf '%-6s %7d %8s %8s %4s %10s %10s %9s\n' ours "$n" "$e" "$t_ours" "$runs" "$rays" "$1" "$2"
        echo "$n $e $t_ours $2" >> "$tmp/ours"
        if [ -n "${BASE_RENDRIB:-}" ]; then
            (cd "$tmp/base" && "$BASE_RENDRIB" -t 1 --stats --searchpath "$tmp/base" s.rib 2>"$tmp/stats")
            rays=$(awk '/rays cast/ { print $3 }' "$tmp/stats")
            set -- $(errors "$tmp/base/ao.exr")
            printf '%-6s %7d %8s %8s %4s %10s %10s %9s\n' base "$n" "$e" "$t_base" "$runs" "$rays" "$1" "$2"
        fi
        [ -n "$PIXIE" ] || continue
        set -- $(errors "$tmp/px/ao.tif")
        printf '%-6s %7d %8s %8s %4s %10s %10s %9s\n' pixie "$n" "$e" "$t_pixie" "$runs" - "$1" "$2"
        echo "$n $e $t_pixie $2" >> "$tmp/pixie"
    done
done
echo "fixed cost (no rays): ours $floor_ours s${floor_base:+, base $floor_base s}${floor_pixie:+, pixie $floor_pixie s} ($floor_runs runs)"
if [ -s "$tmp/pixie" ]; then
    # for each of Pixie's cached points, our fastest with no larger error
    awk -v fo="$floor_ours" -v fp="$floor_pixie" '
        NR == FNR { n++; ot[n] = $3; oe[n] = $4; next }
        $2 != 0 {
            b = -1
            for (i = 1; i <= n; i++) if (oe[i] <= $4 && (b < 0 || ot[i] < ot[b])) b = i
            if (b < 0) { printf "pixie %d rays maxerror %s rms %s in %s s: none of ours is as accurate\n", $1, $2, $4, $3; worst = 1e9; next }
            r = (ot[b] > 0.001 ? ot[b] : 0.001) / ($3 > 0.001 ? $3 : 0.001); ra = (ot[b] - fo) / ($3 - fp > 0.001 ? $3 - fp : 0.001)
            printf "ours/pixie at equal rmse: %.2f (above each fixed cost %.2f): pixie %d rays maxerror %s rms %s in %s s, ours rms %s in %s s\n", r, ra, $1, $2, $4, $3, oe[b], ot[b]
            if (r > worst) worst = r
        }
        END { printf "ours/pixie worst ratio at equal rmse: %.2f\n", worst }' "$tmp/ours" "$tmp/pixie"
fi
if command -v gnuplot >/dev/null 2>&1; then
    {
        echo 'set terminal pngcairo size 1000,560 noenhanced'
        echo "set output '$OUT/ao_cache.png'"
        echo "set title 'occlusion() against the closed form, ${RES}x${RES}, 1 thread'"
        echo 'set logscale xy; set xlabel "CPU seconds"; set ylabel "RMS error"; set grid'
        echo 'set key outside right top'
        printf 'plot '
        sep=""
        for who in ours pixie; do
            [ -s "$tmp/$who" ] || continue
            style="lw 2 pt 7"
            [ "$who" = pixie ] && style="dt 2 pt 4"
            k=0
            for n in $SAMPLES; do
                k=$((k + 1))
                awk -v n="$n" '$1 == n && $2 != 0' "$tmp/$who" > "$tmp/$who.$n"
                awk -v n="$n" '$1 == n && $2 == 0' "$tmp/$who" > "$tmp/$who.$n.0"
                printf "%s'%s' using 3:4 with linespoints lc %d %s title '%s %s rays, maxerror %s'" \
                    "$sep" "$tmp/$who.$n" "$k" "$style" "$who" "$n" "$(echo $ERRORS | tr ' ' '/')"
                sep=", "
                printf "%s'%s' using 3:4 with points lc %d pt %s ps 1.5 title '%s %s rays, every point'" \
                    "$sep" "$tmp/$who.$n.0" "$k" "$([ "$who" = pixie ] && echo 12 || echo 5)" "$who" "$n"
            done
        done
        echo
    } > "$tmp/plot.gp"
    gnuplot "$tmp/plot.gp" && echo "plot: $OUT/ao_cache.png"
fi
