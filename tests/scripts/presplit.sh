# A primitive that crosses the eye plane or covers many buckets is split
# once, not again in every bucket: a 1e30 ground polygon under a sphere
# (beyond float range: its pieces are capped, with a warning) dices the
# same grids, and renders the same image, with 64 buckets or one; and an
# ordinary ground plane under the camera gives the same bits with 8x8
# buckets as with one bucket.
. tests/scripts/lib.inc
expect_checks 3
scene() {   # name, bucket size, ground half-size
    cat > "$TMP/$1.rib" <<RIB
Format 64 64 1
PixelSamples 1 1
Option "limits" "bucketsize" [$2 $2]
Display "$1.exr" "openexr" "rgba"
Projection "perspective" "fov" [40]
Translate 0 0 5
WorldBegin
LightSource "distantlight" 1
Surface "matte"
Sphere 1 -1 1 360
Polygon "P" [-$3 -1 -$3  $3 -1 -$3  $3 -1 $3  -$3 -1 $3]
WorldEnd
RIB
    (cd "$TMP" && "$RENDRIB" --stats "$1.rib" 2>"$1.err" >/dev/null)
    awk '$1 == "grids" { print $2 }' "$TMP/$1.err"
}
g8=$(scene huge8 8 1e30)
g64=$(scene huge64 64 1e30)
[ -n "$g8" ] && [ "$g8" = "$g64" ] && pass huge_split_once ||
    fail huge_split_once "grids with 8x8-pixel buckets: '$g8', with one bucket: '$g64'" "$(cat "$TMP/huge8.err")"
out=$("$IMGTOOL" diff "$TMP/huge8.exr" "$TMP/huge64.exr" --rms 0 --max 0 2>&1) && pass huge_same_image ||
    fail huge_same_image "$out"
scene ground8 8 100 >/dev/null
scene ground64 64 100 >/dev/null
out=$("$IMGTOOL" diff "$TMP/ground8.exr" "$TMP/ground64.exr" --rms 0 --max 0 2>&1) && pass ground_same_image ||
    fail ground_same_image "$out"
