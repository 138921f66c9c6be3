#!/bin/sh
# Shading only what is seen (render/reyes.c, "hidden surfaces"): for the
# occlusion pass of examples/ao (its frame 1) and for examples/classic,
# rendered with hidden culling on (the default) and off (Option "render"
# "occlusioncull" [0]) on 1 and 2 threads, prints the shaded points, the
# shaded points per pixel sample and the median wall time of RUNS renders
# (on and off alternating), and fails unless the image is the same bits
# every way. The scenes are the examples' own but for their PNG displays
# (the EXR is written as float, so the bytes compare). Run from the top of
# the tree after `make`: sh bench/cull_bench.sh [RUNS] (default 3)
set -e
N=${1:-3}
ROOT=$(pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sed -n '/^FrameBegin 1/,/^FrameEnd/p' examples/ao/ao.rib | grep -v '"+ao.png"' >"$tmp/ao.rib"
grep -v '"+classic.png"' examples/classic/classic.rib |
    sed 's/^Display "classic.exr" "openexr" "rgba"$/& "string exrpixeltype" "float"/' >"$tmp/classic.rib"
median() { sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
printf '%-8s %7s %4s %13s %16s %14s\n' scene threads cull shaded_points per_pixel_sample median_wall_s
for scene in ao classic; do
    for t in 1 2; do
        for cull in 1 0; do
            { echo "Option \"render\" \"occlusioncull\" [$cull]"; cat "$tmp/$scene.rib"; } \
                >"$tmp/$scene.$cull.rib"
            : >"$tmp/times.$cull"
        done
        i=0
        while [ "$i" -lt "$N" ]; do
            for cull in 1 0; do
                t0=$(date +%s%N)
                (cd "$tmp" && "$ROOT/bin/rendrib" --stats -t "$t" "$scene.$cull.rib" \
                    2>"$tmp/stats.$cull" >/dev/null)
                echo "$(( $(date +%s%N) - t0 ))" >>"$tmp/times.$cull"
                mv "$tmp/$scene.exr" "$tmp/$scene.$t.$cull.exr"
            done
            cmp -s "$tmp/$scene.$t.1.exr" "$tmp/$scene.$t.0.exr" ||
                { echo "error: $scene on $t threads: culling changed the image" >&2; exit 1; }
            cmp -s "$tmp/$scene.$t.1.exr" "$tmp/$scene.1.1.exr" ||
                { echo "error: $scene: $t threads and 1 give different images" >&2; exit 1; }
            i=$((i + 1))
        done
        for cull in 1 0; do
            pts=$(sed -n 's/^  shaded points  *\([0-9]*\)$/\1/p' "$tmp/stats.$cull")
            per=$(sed -n 's/^  shaded points per pixel sample \([0-9.]*\)$/\1/p' "$tmp/stats.$cull")
            wall=$(median <"$tmp/times.$cull" | awk '{ printf "%.3f", $1 / 1e9 }')
            printf '%-8s %7s %4s %13s %16s %14s\n' "$scene" "$t" "$cull" "$pts" "$per" "$wall"
        done
    done
done
echo "images identical with culling on and off, on 1 and 2 threads"
