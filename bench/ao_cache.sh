#!/bin/sh
# Error against time for the occlusion cache ("maxerror", vm/aocache.c) and
# for Pixie's irradiance cache, on the closed-form scene of
# tests/scenes/ao_sphere.rib (a sphere of radius 1 at height 1.5 over the
# ground, orthographic top view; a ground point's accessibility is
# 1 - r^2 h / d^3) at RES x RES pixels, one thread. For each renderer,
# each ray count and each maxerror it prints the CPU time (user + system,
# the best of RUNS runs, one where every point is traced), the rays cast
# (ours) and the mean and RMS error of the image against the closed form,
# then the CPU time of the same
# frame under a shader that casts no ray (each renderer's fixed cost). The
# last lines compare, for every point Pixie reaches, the fastest of ours
# whose RMS error is no larger: `ours/pixie at equal rmse: R` per point and
# `ours/pixie worst ratio at equal rmse: R`. With gnuplot it writes the
# plot (RMS error against CPU time) to $OUT/ao_cache.png.
#
# Pixie is run when PIXIEHOME names its install (bin/rndr, bin/sdrc: see
# the peers' build recipes); otherwise only our side is printed. Run from
# the top of the tree after `make`: sh bench/ao_cache.sh [RES] [RUNS]
set -e
RES=${1:-256}
RUNS=${2:-3}
ROOT=$(pwd)
OUT=${OUT:-$ROOT/build/bench}
mkdir -p "$OUT"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
IMGTOOL="$ROOT/build/testtools/imgtool"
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
"$ROOT/bin/slc" -o "$tmp/aocache.slo" "$tmp/aocache.sl"
"$ROOT/bin/slc" -o "$tmp/flat.slo" "$tmp/flat.sl"

# scene SURFACE-LINE FILE DISPLAY-LINE: the closed-form scene at RES
scene() {
    sed -e "s/^  Surface .*/  $1/" -e "s/^Format 48 48 1/Format $RES $RES 1/" \
        -e "s/^Display .*/$3/" "$ROOT/tests/scenes/ao_sphere.rib" > "$2"
}
# best CMD...: the least user + system CPU seconds of RUNS runs of CMD (one
# run where every point is traced: $e is 0)
best() {
    b=""
    k=$RUNS
    [ "$e" = 0 ] && k=1
    for r in $(seq "$k"); do
        /usr/bin/time -o "$tmp/time" -f "%U %S" "$@" >/dev/null 2>"$tmp/stderr" || {
            cat "$tmp/stderr" >&2; exit 1; }
        t=$(awk '{ printf "%.3f", $1 + $2 }' "$tmp/time")
        b=$(echo "$t ${b:-$t}" | awk '{ print ($1 < $2) ? $1 : $2 }')
    done
    echo "$b"
}
errors() {
    "$IMGTOOL" aosphere "$1" 1 1.5 3 256 |
        sed -n 's/.*mean error \([-0-9.]*\).*rms error \([0-9.]*\).*/\1 \2/p'
}

echo "occlusion cache, ${RES}x${RES}, 1 thread, CPU seconds best of $RUNS" \
     "($(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'), load $(cut -d' ' -f1 /proc/loadavg))"
printf '%-6s %7s %8s %8s %10s %10s %9s\n' who samples maxerror cpu_s rays mean_err rms_err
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
floor_ours=$(cd "$tmp" && best "$ROOT/bin/rendrib" -t 1 --searchpath "$tmp" flat.rib)
floor_pixie=""
if [ -n "$PIXIE" ]; then
    pscene 'Surface "flat"' "$tmp/px/flat.rib"
    floor_pixie=$(cd "$tmp/px" && best rndr -t:1 flat.rib)
fi
# ours and Pixie alternate, configuration by configuration, so a change in
# the machine's load falls on both
for n in $SAMPLES; do
    for e in 0 $ERRORS; do
        scene "Surface \"aocache\" \"samples\" [$n] \"maxerror\" [$e]" "$tmp/s.rib" "$DISP"
        t=$(cd "$tmp" && best "$ROOT/bin/rendrib" -t 1 --searchpath "$tmp" s.rib)
        (cd "$tmp" && "$ROOT/bin/rendrib" -t 1 --stats --searchpath "$tmp" s.rib 2>"$tmp/stats")
        rays=$(awk '/rays cast/ { print $3 }' "$tmp/stats")
        set -- $(errors "$tmp/ao.exr")
        printf '%-6s %7d %8s %8s %10s %10s %9s\n' ours "$n" "$e" "$t" "$rays" "$1" "$2"
        echo "$n $e $t $2" >> "$tmp/ours"
        [ -n "$PIXIE" ] || continue
        pscene "Surface \"aocache\" \"samples\" [$n] \"maxerror\" [$e]" "$tmp/px/s.rib"
        t=$(cd "$tmp/px" && best rndr -t:1 s.rib)
        set -- $(errors "$tmp/px/ao.tif")
        printf '%-6s %7d %8s %8s %10s %10s %9s\n' pixie "$n" "$e" "$t" - "$1" "$2"
        echo "$n $e $t $2" >> "$tmp/pixie"
    done
done
echo "fixed cost (no rays): ours $floor_ours s${floor_pixie:+, pixie $floor_pixie s}"
if [ -s "$tmp/pixie" ]; then
    # for each of Pixie's cached points, our fastest with no larger error
    awk -v fo="$floor_ours" -v fp="$floor_pixie" '
        NR == FNR { n++; ot[n] = $3; oe[n] = $4; next }
        $2 != 0 {
            b = -1
            for (i = 1; i <= n; i++) if (oe[i] <= $4 && (b < 0 || ot[i] < ot[b])) b = i
            if (b < 0) { printf "pixie %d rays maxerror %s rms %s in %s s: none of ours is as accurate\n", $1, $2, $4, $3; worst = 1e9; next }
            r = (ot[b] > 0.01 ? ot[b] : 0.01) / ($3 > 0.01 ? $3 : 0.01); ra = (ot[b] - fo) / ($3 - fp > 0.001 ? $3 - fp : 0.001)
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
