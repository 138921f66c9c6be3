# The ray tracer's SIMD paths against the golden images: examples/ao at test
# size rendered with the traversal capped at portable C and at AVX2
# (SL_BVH_ISA, render/tribvh.h) must give the goldens' bits, as the best
# path this processor has does in golden.sh. On a processor without AVX2
# the capped run is the portable one again.
. tests/scripts/lib.inc
expect_checks 4
for isa in generic avx2; do
    if SL_BVH_ISA=$isa render golden_ao.rib; then
        for img in golden_ao golden_ao_bent; do
            if "$IMGTOOL" diff "$TMP/$img.exr" "$ROOT/tests/golden/$img.exr" --rms 0 --max 0 --name "$isa $img" >/dev/null; then
                pass "$isa $img"
            else
                fail "$isa $img" "differs from tests/golden/$img.exr"
            fi
        done
    else
        fail "$isa golden_ao" "render failed: $(cat "$TMP/err")"
        fail "$isa golden_ao_bent" "not rendered"
    fi
done
