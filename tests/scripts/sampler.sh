# Option "render" "sampler" "lowdiscrepancy": random() and occlusion()'s
# directions from a scrambled low-discrepancy sequence (vm/sampling.h). On
# the closed-form ambient-occlusion scene (tests/scenes/ao_sphere.rib, see
# ao_accuracy.sh) at 64 samples, Listing 5.3 (its random() calls) and
# occlusion() both stay within imgtool aosphere's bounds of the closed form
# (no bias) with an RMS error under 0.6 of the independent sampler's; the
# default is the independent one, and an unknown sampler name is a warning
# naming the line.
. tests/scripts/lib.inc
expect_checks 6
cat > "$TMP/aoprman.sl" <<'SL'
surface aoprman(float samples = 64)
{
    normal Nf = faceforward(normalize(N), I);
    Ci = 1 - occlusion(P, Nf, samples);
    Oi = 1;
}
SL
"$SLC" -o "$TMP/aoprman.slo" "$TMP/aoprman.sl"
rms() {   # rms SHADER SAMPLER [NAME]: the RMS error of a 64-sample render
    sed -e "s/^WorldBegin/Option \"render\" \"sampler\" \"$2\"\nWorldBegin/" \
        -e "s/\"float samples\" \[256\]/\"float samples\" [64]/" \
        -e "s/Surface \"occlusion\"/Surface \"$1\"/" "$SCENES/ao_sphere.rib" > "$TMP/s.rib"
    (cd "$TMP" && "$RENDRIB" --searchpath "$TMP:&" s.rib 2>"$TMP/err") || { echo render-failed; return; }
    "$IMGTOOL" aosphere "$TMP/ao_sphere.exr" 1 1.5 3 64 ${3:+--name $3} > "$TMP/aos"
    sed -n 's/.*rms error \([0-9.]*\) .*/\1/p' "$TMP/aos"
}
for shader in occlusion aoprman; do
    i=$(rms $shader independent) l=$(rms $shader lowdiscrepancy sampler_lds_closed_form_$shader)
    grep -E '^(PASS|FAIL)' "$TMP/aos"
    awk -v i="$i" -v l="$l" 'BEGIN { exit !(l + 0 > 0 && l < 0.6 * i) }' &&
        pass sampler_lds_lower_error_$shader ||
        fail sampler_lds_lower_error_$shader "rms error: independent '$i', lowdiscrepancy '$l'"
done
# the default is the independent sampler: the same bits as naming it
sed "s/\[256\]/[16]/" "$SCENES/ao_sphere.rib" > "$TMP/d.rib"
sed "s/^WorldBegin/Option \"render\" \"sampler\" \"independent\"\nWorldBegin/; s/ao_sphere.exr/named.exr/" \
    "$TMP/d.rib" > "$TMP/n.rib"
(cd "$TMP" && "$RENDRIB" d.rib 2>/dev/null && "$RENDRIB" n.rib 2>/dev/null)
cmp -s "$TMP/ao_sphere.exr" "$TMP/named.exr" && pass sampler_default_independent ||
    fail sampler_default_independent "the default and \"independent\" differ"
sed "s/^WorldBegin/Option \"render\" \"sampler\" \"halton\"\nWorldBegin/" "$TMP/d.rib" > "$TMP/b.rib"
(cd "$TMP" && "$RENDRIB" b.rib 2>"$TMP/err")
grep -q "b.rib:[0-9]*:.*render sampler 'halton' is neither 'independent' nor 'lowdiscrepancy'" "$TMP/err" &&
    pass sampler_unknown_warns || fail sampler_unknown_warns "$(cat "$TMP/err")"
