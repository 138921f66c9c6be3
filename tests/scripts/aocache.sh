# The interpolating cache of occlusion() and indirectdiffuse() ("maxerror"
# > 0, vm/aocache.c) on the closed-form scene of ao_accuracy.sh: the sphere
# of radius 1 at height 1.5 over the ground, 48x48, 256 rays a traced
# point. Its error against the closed form, as the RMS over the image
# (pixels that share traced points are not independent, so the per-pixel
# sigma test of ao_accuracy.sh does not apply): at most 0.008 at
# "maxerror" 0.3 (measured 0.0048; every point traced, 0.0095), and the
# mean error within half that. "maxerror" 0 traces every point to the
# same bits as a call without it, and so does a value that is not >= 0,
# with a warning; the cache gives the same bits on 1 and 2 threads.
. tests/scripts/lib.inc
expect_checks 11
cat > "$TMP/aoc.sl" <<'SL'
surface aocache(float samples = 256; float maxerror = 0; float maxpixeldist = 20)
{
    normal Nf = faceforward(normalize(N), I);
    Ci = 1 - occlusion(P, Nf, samples, "maxerror", maxerror, "maxpixeldist", maxpixeldist);
    Oi = 1;
}
surface aoplain(float samples = 256)
{
    normal Nf = faceforward(normalize(N), I);
    Ci = 1 - occlusion(P, Nf, samples);
    Oi = 1;
}
surface idcache(float samples = 256; float maxerror = 0)
{
    normal Nf = faceforward(normalize(N), I);
    Ci = 1 - indirectdiffuse(P, Nf, samples, "maxerror", maxerror);
    Oi = 1;
}
SL
cat > "$TMP/badname.sl" <<'SL'
surface badname() { Ci = occlusion(P, N, 16, "maxerror", "high"); }
SL
(cd "$TMP" && "$SLC" aoc.sl 2>"$TMP/aoc.err") || fail aocache_compile "$(cat "$TMP/aoc.err")"
if (cd "$TMP" && "$SLC" badname.sl 2>"$TMP/slc.err"); then slc_rc=0; else slc_rc=1; fi
# run NAME SURFACE THREADS: ao_sphere.rib under SURFACE (a quoted RIB
# Surface tail) into $TMP/NAME.exr, its --stats in $TMP/NAME.err
run() {
    sed "s/Surface \"occlusion\" \"float samples\" \[256\]/Surface $2/" "$SCENES/ao_sphere.rib" |
        sed "s/ao_sphere.exr/$1.exr/" > "$TMP/$1.rib"
    (cd "$TMP" && "$RENDRIB" -t "$3" --stats --searchpath "$TMP" "$1.rib" 2>"$TMP/$1.err")
}
rays() { awk '/rays cast/ { print $3 }' "$TMP/$1.err"; }
run plain '"aoplain"' 1 || fail occlusion_plain_render "$(cat "$TMP/plain.err")"
if run cached '"aocache" "maxerror" [0.3]' 1; then
    "$IMGTOOL" aosphere "$TMP/cached.exr" 1 1.5 3 256 --rms 0.008 --name occlusion_cache_closed_form
    a=$(rays cached); b=$(rays plain)
    if [ -n "$a" ] && [ -n "$b" ] && [ "$((a * 4))" -lt "$b" ]; then pass occlusion_cache_traces_fewer
    else fail occlusion_cache_traces_fewer "rays cast $a with the cache, $b without (want under a quarter)"; fi
else
    fail occlusion_cache_closed_form "render failed: $(cat "$TMP/cached.err")"
    fail occlusion_cache_traces_fewer "render failed"
fi
# a smaller error bound traces more points and comes nearer the closed form
if run tight '"aocache" "maxerror" [0.05]' 1 && [ "$(rays tight)" -gt "$(rays cached)" ]; then
    "$IMGTOOL" aosphere "$TMP/tight.exr" 1 1.5 3 256 --rms 0.005 --name occlusion_cache_tighter_bound
else fail occlusion_cache_tighter_bound "rays $(rays tight) at maxerror 0.05, $(rays cached) at 0.3"; fi
# maxpixeldist bounds the distance in pixels a value is carried
if run near '"aocache" "maxerror" [0.3] "maxpixeldist" [2]' 1 && [ "$(rays near)" -gt "$(rays cached)" ]; then
    pass occlusion_cache_maxpixeldist
else fail occlusion_cache_maxpixeldist "rays $(rays near) at maxpixeldist 2, $(rays cached) at 20"; fi
if run zero '"aocache" "maxerror" [0]' 1 && cmp -s "$TMP/zero.exr" "$TMP/plain.exr"; then
    pass occlusion_maxerror_0_is_uncached
else fail occlusion_maxerror_0_is_uncached "the images differ"; fi
if run two '"aocache" "maxerror" [0.3]' 2 && cmp -s "$TMP/two.exr" "$TMP/cached.exr"; then
    pass occlusion_cache_threads_identical
else fail occlusion_cache_threads_identical "1 and 2 threads differ"; fi
if run neg '"aocache" "maxerror" [-1]' 1 && cmp -s "$TMP/neg.exr" "$TMP/plain.exr" &&
    grep -q '"maxerror" must be a number >= 0; every point is traced' "$TMP/neg.err"; then
    pass occlusion_maxerror_negative
else fail occlusion_maxerror_negative "$(cat "$TMP/neg.err")"; fi
if run badpd '"aocache" "maxerror" [0.3] "maxpixeldist" [-3]' 1 && cmp -s "$TMP/badpd.exr" "$TMP/cached.exr" &&
    grep -q '"maxpixeldist" must be a number > 0; 20 is used' "$TMP/badpd.err"; then
    pass occlusion_maxpixeldist_negative
else fail occlusion_maxpixeldist_negative "$(cat "$TMP/badpd.err")"; fi
if [ "$slc_rc" = 1 ] && grep -q "badname.sl:1:58: error: cannot convert 'string' to 'float' in the value of 'occlusion' parameter \"maxerror\"" "$TMP/slc.err"; then
    pass occlusion_maxerror_string_rejected
else fail occlusion_maxerror_string_rejected "slc said: $(cat "$TMP/slc.err")"; fi
# indirectdiffuse of the white sphere is its occlusion: the same closed form
run idplain '"idcache"' 1 || fail indirectdiffuse_plain_render "$(cat "$TMP/idplain.err")"
if run idcached '"idcache" "maxerror" [0.3]' 1; then
    "$IMGTOOL" aosphere "$TMP/idcached.exr" 1 1.5 3 256 --rms 0.008 --name indirectdiffuse_cache_closed_form
    a=$(rays idcached); b=$(rays idplain)
    if [ -n "$a" ] && [ -n "$b" ] && [ "$((a * 4))" -lt "$b" ]; then pass indirectdiffuse_cache_traces_fewer
    else fail indirectdiffuse_cache_traces_fewer "rays cast $a with the cache, $b without"; fi
else
    fail indirectdiffuse_cache_closed_form "render failed: $(cat "$TMP/idcached.err")"
    fail indirectdiffuse_cache_traces_fewer "render failed"
fi
