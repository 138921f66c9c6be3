#!/bin/sh
# Speed against error for ray-traced ambient occlusion: renders the
# closed-form scene of tests/scenes/ao_sphere.rib (ground point accessibility
# 1 - r^2 h / d^3) at increasing sample counts and prints, per count, the
# render's CPU time (the whole process, bench/timing.inc) and the error
# against the closed form, first for Listing
# 5.3's shader (its own loop over rayhittest), then for PRMan 11's
# occlusion() builtin (1 - occlusion(P, N, samples)). The RMS error should
# fall as 1/sqrt(samples) until it meets the bias floor (sphere
# tessellation, shading interpolation). Each runs with the independent
# sampler (the default) and with Option "render" "sampler" "lowdiscrepancy";
# the last line compares, for Listing 5.3, the time the independent sampler
# takes to its RMS error at 64 samples with the time of the fewest
# low-discrepancy samples that reach that error, on this 48x48 frame and
# on one of FRAME x FRAME (192 unless set) by CPU time. Run from the top of
# the tree after `make` (and make build/bench/cputime):
# sh bench/ao_convergence.sh [threads]
set -e
T=${1:-1}
ROOT=$(pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. bench/timing.inc
timing_setup "$tmp"
cat > "$tmp/aoprman.sl" <<'SL'
surface aoprman(float samples = 256)
{
    normal Nf = faceforward(normalize(N), I);
    Ci = 1 - occlusion(P, Nf, samples);
    Oi = 1;
}
SL
"$ROOT/bin/slc" -o "$tmp/aoprman.slo" "$tmp/aoprman.sl"
for sampler in independent lowdiscrepancy; do
for shader in listing occlusion; do
    echo "$shader, $sampler sampler:"
    printf '%8s %9s %11s %11s %12s\n' samples cpu_s mean_error rms_error rms_sigma_1pt
    for n in 16 32 64 256 1024 4096; do
        if [ "$shader" = listing ]; then
            sed "s/\[256\]/[$n]/" tests/scenes/ao_sphere.rib > "$tmp/s.rib"
        else
            sed "s/Surface \"occlusion\" \"float samples\" \[256\]/Surface \"aoprman\" \"samples\" [$n]/" \
                tests/scenes/ao_sphere.rib > "$tmp/s.rib"
        fi
        sed -i "s/^WorldBegin/Option \"render\" \"sampler\" \"$sampler\"\nWorldBegin/" "$tmp/s.rib"
        (cd "$tmp" && timed "$tmp/cpu" "$ROOT/bin/rendrib" -t "$T" --searchpath "$tmp" s.rib 2>/dev/null)
        "$ROOT/build/testtools/imgtool" aosphere "$tmp/ao_sphere.exr" 1 1.5 3 "$n" |
            sed -n 's/.*mean error \([-0-9.]*\).*rms error \([0-9.]*\) (rms sigma of one point \([0-9.]*\)).*/\1 \2 \3/p' |
            awk -v n="$n" -v t="$(cut -d' ' -f1 "$tmp/cpu")" '{ printf "%8d %9.3f %11.5f %11.5f %12.5f\n", n, t, $1, $2, $3 }' |
            tee -a "$tmp/$shader.$sampler"
    done
done
done
# Listing 5.3: the independent sampler's time and error at 64 samples against
# the fewest low-discrepancy samples whose error is no larger
awk -v f="$tmp/listing.lowdiscrepancy" '$1 == 64 { t = $2; e = $4 }
    END { while ((getline line < f) > 0) { split(line, a); if (a[4] <= e) { printf "listing 5.3: independent 64 samples rms %.5f in %.3f s cpu; lowdiscrepancy %d samples rms %.5f in %.3f s cpu: %.2f times faster\n", e, t, a[1], a[4], a[2], t / a[2]; exit } } }' \
    "$tmp/listing.independent"
# The same comparison on a frame of FRAME x FRAME pixels (192: 16 times the
# pixels above), where the occlusion rays take most of the time rather than
# what a frame costs whatever its samples (start-up, parsing, the BVH,
# dicing: about 0.03 s), timed by the whole process's CPU seconds
# the low-discrepancy counts from 16 to 32 in steps of 4.
F=${FRAME:-192}
frame() { # SAMPLER N: "N CPU RMS" of Listing 5.3 at F x F
    sed -e "s/\[256\]/[$2]/" -e "s/^Format 48 48 1/Format $F $F 1/" \
        -e "s/^WorldBegin/Option \"render\" \"sampler\" \"$1\"\nWorldBegin/" \
        tests/scenes/ao_sphere.rib > "$tmp/f.rib"
    (cd "$tmp" && timed "$tmp/cpu" "$ROOT/bin/rendrib" -t "$T" --searchpath "$tmp" f.rib 2>/dev/null)
    rms=$("$ROOT/build/testtools/imgtool" aosphere "$tmp/ao_sphere.exr" 1 1.5 3 "$2" |
        sed -n 's/.*rms error \([0-9.]*\).*/\1/p')
    echo "$2 $(cut -d' ' -f1 "$tmp/cpu") $rms"
}
frame independent 64 > "$tmp/big.independent"
for n in 16 20 24 28 32; do frame lowdiscrepancy "$n"; done > "$tmp/big.lowdiscrepancy"
awk -v f="$tmp/big.lowdiscrepancy" -v F="$F" '{ t = $2; e = $3 }
    END { while ((getline line < f) > 0) { split(line, a); if (a[3] <= e) { printf "listing 5.3 at %dx%d: independent 64 samples rms %.5f in %.3f s cpu; lowdiscrepancy %d samples rms %.5f in %.3f s cpu: %.2f times faster\n", F, F, e, t, a[1], a[3], a[2], t / a[2]; exit } }
          printf "listing 5.3 at %dx%d: no low-discrepancy count up to 32 reaches rms %.5f\n", F, F, e }' \
    "$tmp/big.independent"
