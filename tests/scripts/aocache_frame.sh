# The frame's occlusion records (vm/aocache.c): the closed-form scene of
# aocache.sh (the sphere of radius 1 at height 1.5 over the ground) at
# 256x256 with 64 rays a traced point, where records on raster lattices
# are shared by every grid of the frame. Its RMS error against the closed
# form (every point traced: 0.0188) at three error bounds: at most 0.015 at
# "maxerror" 0.6 (measured 0.0119), 0.013 at 0.3 (0.0100) and 0.012 at 0.1
# (0.0094), the mean error within half of each; and the rays cast, under
# 40,000 at 0.6 (10,985; the cache of each grid alone cast 106,240) and
# under 80,000 at 0.3 (31,460; alone 130,560). The image is the same bits
# on 1 and 2 threads and with buckets of 16 and 64 pixels (records do not
# depend on which grid made them first).
# The bicubic blend of a cell's 4 x 4 records: with 1024 rays at maxerror
# 0.6 the RMS error is at most 0.0029 (measured 0.00269; the bilinear blend
# of the four corners gave 0.00315) from under 260,000 rays (222,425; the
# bilinear blend needed 306,475), the same bits on 2 threads. The records'
# noise bounds the refining: with 16 rays at 0.6, under 20,000 rays (2,873;
# refining on the third differences of noise alone cast 205,771) at RMS
# error at most 0.035 (0.0272; every point traced 0.0376).
# On curved surfaces (tests/scenes/golden_aocache.rib: a sphere, a torus
# and a cylinder over the ground, 16 rays, maxerror 0.3), where some cells'
# points are all within Ward's bound of their records and others not, the
# image is the golden reference's bits (tests/golden/golden_aocache.exr),
# on 1 and 2 threads.
. tests/scripts/lib.inc
expect_checks 13
cat > "$TMP/aoc.sl" <<'SL'
surface aocache(float samples = 64; float maxerror = 0)
{
    normal Nf = faceforward(normalize(N), I);
    Ci = 1 - occlusion(P, Nf, samples, "maxerror", maxerror);
    Oi = 1;
}
SL
(cd "$TMP" && "$SLC" aoc.sl 2>"$TMP/aoc.err") || fail aocache_frame_compile "$(cat "$TMP/aoc.err")"
# run NAME MAXERROR THREADS [BUCKET [SAMPLES]]: ao_sphere.rib at 256x256
# into $TMP/NAME.exr, its --stats in $TMP/NAME.err
run() {
    bucket=${4:-32}
    sed -e "s/Surface \"occlusion\" \"float samples\" \[256\]/Surface \"aocache\" \"maxerror\" [$2] \"samples\" [${5:-64}]/" \
        -e "s/^Format 48 48 1/Format 256 256 1\nOption \"limits\" \"bucketsize\" [$bucket $bucket]/" \
        -e "s/ao_sphere.exr/$1.exr/" "$SCENES/ao_sphere.rib" > "$TMP/$1.rib"
    (cd "$TMP" && "$RENDRIB" -t "$3" --stats --searchpath "$TMP" "$1.rib" 2>"$TMP/$1.err")
}
rays() { awk '/rays cast/ { print $3 }' "$TMP/$1.err"; }
# check NAME MAXERROR RMS [RAYS]: the closed form within RMS, under RAYS rays
check() {
    if run "$1" "$2" 1; then
        "$IMGTOOL" aosphere "$TMP/$1.exr" 1 1.5 3 64 --rms "$3" --name "occlusion_records_closed_form_$2"
        [ -n "$4" ] || return 0
        r=$(rays "$1")
        if [ -n "$r" ] && [ "$r" -lt "$4" ]; then pass "occlusion_records_rays_$2"
        else fail "occlusion_records_rays_$2" "rays cast $r at maxerror $2 (want under $4)"; fi
    else
        fail "occlusion_records_closed_form_$2" "render failed: $(cat "$TMP/$1.err")"
        [ -z "$4" ] || fail "occlusion_records_rays_$2" "render failed"
    fi
}
check loose 0.6 0.015 40000
check mid 0.3 0.013 80000
check tight 0.1 0.012
if run two 0.3 2 && cmp -s "$TMP/two.exr" "$TMP/mid.exr" && run b16 0.3 1 16 &&
    cmp -s "$TMP/b16.exr" "$TMP/mid.exr" && run b64 0.3 2 64 && cmp -s "$TMP/b64.exr" "$TMP/mid.exr"; then
    pass occlusion_records_order_independent
else fail occlusion_records_order_independent "1 and 2 threads, or buckets of 16, 32 and 64, differ"; fi
# check_rays NAME SAMPLES RMS RAYS: maxerror 0.6 with SAMPLES rays a record
check_rays() {
    if run "$1" 0.6 1 32 "$2"; then
        "$IMGTOOL" aosphere "$TMP/$1.exr" 1 1.5 3 "$2" --rms "$3" --name "occlusion_records_closed_form_$2_rays"
        r=$(rays "$1")
        if [ -n "$r" ] && [ "$r" -lt "$4" ]; then pass "occlusion_records_rays_$2_rays"
        else fail "occlusion_records_rays_$2_rays" "rays cast $r with $2 rays at maxerror 0.6 (want under $4)"; fi
    else
        fail "occlusion_records_closed_form_$2_rays" "render failed: $(cat "$TMP/$1.err")"
        fail "occlusion_records_rays_$2_rays" "render failed"
    fi
}
check_rays cubic 1024 0.0029 260000
check_rays noisy 16 0.035 20000
if run cubic2 0.6 2 32 1024 && cmp -s "$TMP/cubic2.exr" "$TMP/cubic.exr"; then
    pass occlusion_records_bicubic_threads_identical
else fail occlusion_records_bicubic_threads_identical "1 and 2 threads differ with 1024 rays"; fi
(cd "$TMP" && "$SLC" "$SCENES/aocache.sl" 2>"$TMP/g.err") || echo "  aocache.sl: $(cat "$TMP/g.err")"
if (cd "$TMP" && mkdir g1 g2 && cd g1 && "$RENDRIB" -t 1 --searchpath "$TMP" "$SCENES/golden_aocache.rib" 2>"$TMP/g.err" &&
    cd ../g2 && "$RENDRIB" -t 2 --searchpath "$TMP" "$SCENES/golden_aocache.rib" 2>"$TMP/g.err"); then
    "$IMGTOOL" diff "$TMP/g1/golden_aocache.exr" "$ROOT/tests/golden/golden_aocache.exr" --rms 0 --max 0 \
        --name occlusion_cache_golden
    "$IMGTOOL" diff "$TMP/g2/golden_aocache.exr" "$TMP/g1/golden_aocache.exr" --rms 0 --max 0 \
        --name occlusion_cache_golden_threads_identical
else
    fail occlusion_cache_golden "render failed: $(cat "$TMP/g.err")"
    fail occlusion_cache_golden_threads_identical "render failed"
fi
