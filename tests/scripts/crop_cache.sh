# A grid shaded once and kept for the other buckets its bound reaches
# (render/reyes.c's grid cache) counts only the buckets that will sample it.
# A bucket outside the CropWindow samples nothing, so it holds no claim: a
# crop window that cuts through a sphere's and a floor's grids leaves no grid
# kept when the last bucket finishes (--stats "grid cache ... still kept at
# the frame's end"), on one thread or two, as with no crop window; and the
# cropped image is the whole frame's pixels there.
. tests/scripts/lib.inc
expect_checks 4
cat >"$TMP/whole.rib" <<'RIB'
Option "limits" "bucketsize" [16 16]
Format 64 64 1
PixelSamples 2 2
Display "whole.exr" "openexr" "rgba" "string exrpixeltype" "float"
Projection "perspective" "fov" [40]
Translate 0 0 5
WorldBegin
  LightSource "distantlight" 1 "from" [0 1 -1] "to" [0 0 0]
  Surface "matte"
  Sphere 1.5 -1.5 1.5 360
  Patch "bilinear" "P" [-3 -3 2  3 -3 2  -3 3 2  3 3 2]
WorldEnd
RIB
sed 's/^Format/CropWindow 0 0.4 0 1\nFormat/; s/whole\.exr/crop.exr/' "$TMP/whole.rib" >"$TMP/crop.rib"
kept() {   # kept NAME ARGS: "PEAK LEFT" of a render's grid cache
    n=$1; shift
    (cd "$TMP" && "$RENDRIB" --stats "$@" "$n.rib" 2>"$TMP/$n.err" >/dev/null) || echo failed
    sed -n "s/^  grid cache  *[0-9]* bytes at most (\([0-9]*\) grids .*; \([0-9]*\) still kept.*/\1 \2/p" \
        "$TMP/$n.err"
}
set -- $(kept crop -t 1)
[ -n "$1" ] && [ "$1" -gt 0 ] && [ "$2" = 0 ] && pass crop_cache_released ||
    fail crop_cache_released "grids shared at most '$1', at the frame's end '$2'" "$(cat "$TMP/crop.err")"
cp "$TMP/crop.exr" "$TMP/crop1.exr"
set -- $(kept crop -t 2)
[ -n "$1" ] && [ "$1" -gt 0 ] && [ "$2" = 0 ] && pass crop_cache_released_2_threads ||
    fail crop_cache_released_2_threads "grids shared at most '$1', at the frame's end '$2'" "$(cat "$TMP/crop.err")"
set -- $(kept whole -t 1)
[ -n "$1" ] && [ "$1" -gt 0 ] && [ "$2" = 0 ] && pass whole_cache_released ||
    fail whole_cache_released "grids shared at most '$1', at the frame's end '$2'" "$(cat "$TMP/whole.err")"
(cd "$TMP" && oiiotool whole.exr --cut 26x64+0+0 -o cut.exr && oiiotool crop1.exr --origin +0+0 -o c0.exr &&
    oiiotool --diff --fail 0 --warn 0 c0.exr cut.exr) >"$TMP/diff" 2>&1 && pass crop_cache_pixels ||
    fail crop_cache_pixels "the cropped image is not the whole frame's pixels there" "$(cat "$TMP/diff")"
