#!/bin/sh
# Speed against error for ray-traced ambient occlusion: renders the
# closed-form scene of tests/scenes/ao_sphere.rib (ground point accessibility
# 1 - r^2 h / d^3) at increasing sample counts and prints, per count, the
# render time and the error against the closed form. The RMS error should
# fall as 1/sqrt(samples) until it meets the bias floor (sphere
# tessellation, shading interpolation). Run from the top of the tree after
# `make`: sh bench/ao_convergence.sh [threads]
set -e
T=${1:-1}
ROOT=$(pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '%8s %9s %11s %11s %12s\n' samples seconds mean_error rms_error rms_sigma_1pt
for n in 16 64 256 1024 4096; do
    sed "s/\[256\]/[$n]/" tests/scenes/ao_sphere.rib > "$tmp/s.rib"
    t0=$(date +%s.%N)
    (cd "$tmp" && "$ROOT/bin/rendrib" -t "$T" s.rib 2>/dev/null)
    t1=$(date +%s.%N)
    "$ROOT/build/testtools/imgtool" aosphere "$tmp/ao_sphere.exr" 1 1.5 3 "$n" |
        sed -n 's/.*mean error \([-0-9.]*\).*rms error \([0-9.]*\) (rms sigma of one point \([0-9.]*\)).*/\1 \2 \3/p' |
        awk -v n="$n" -v t="$(echo "$t1 - $t0" | bc)" '{ printf "%8d %9.3f %11.5f %11.5f %12.5f\n", n, t, $1, $2, $3 }'
done
