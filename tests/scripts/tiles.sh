# Tiles of a frame: an image of part of the frame (a CropWindow) records
# where it lies, so tools assemble it without being told offsets: an EXR's
# data window inside a display window of the whole frame, a TIFF's origin
# and the frame's size, a PNG's origin (oFFs); the whole frame's image keeps
# a data window equal to its display window.
. tests/scripts/lib.inc
expect_checks 4
cat >"$TMP/crop.rib" <<'RIB'
Format 64 48 1
PixelSamples 2 2
CropWindow 0.25 0.75 0.5 1
Display "c.exr" "openexr" "rgba"
Display "+c.png" "png" "rgba"
Display "+c.tif" "tiff" "rgba"
Projection "perspective" "fov" [40]
Translate 0 0 5
WorldBegin
Surface "matte"
Sphere 1 -1 1 360
WorldEnd
RIB
grep -v CropWindow "$TMP/crop.rib" >"$TMP/whole.rib"
info() { oiiotool --info -v "$TMP/$1" | grep -E 'x   .*channel|pixel data origin|full/display size'; }
if (cd "$TMP" && "$RENDRIB" crop.rib 2>"$TMP/err"); then
    info c.exr >"$TMP/exr"
    grep -q '32 x   24' "$TMP/exr" && grep -q 'pixel data origin: x=16, y=24' "$TMP/exr" &&
        grep -q 'full/display size: 64 x 48' "$TMP/exr" && pass tiles_crop_exr_data_window ||
        fail tiles_crop_exr_data_window "$(cat "$TMP/exr")"
    info c.tif >"$TMP/tif"
    grep -q 'pixel data origin: x=16, y=24' "$TMP/tif" &&
        grep -q 'full/display size: 64 x 48' "$TMP/tif" && pass tiles_crop_tiff_origin ||
        fail tiles_crop_tiff_origin "$(cat "$TMP/tif")"
    info c.png >"$TMP/png"
    grep -q 'pixel data origin: x=16, y=24' "$TMP/png" && pass tiles_crop_png_origin ||
        fail tiles_crop_png_origin "$(cat "$TMP/png")"
else
    for t in exr_data_window tiff_origin png_origin; do fail tiles_crop_$t "$(cat "$TMP/err")"; done
fi
if (cd "$TMP" && "$RENDRIB" whole.rib 2>"$TMP/err"); then
    info c.exr >"$TMP/exr"
    ! grep -q 'pixel data origin' "$TMP/exr" && grep -q '64 x   48' "$TMP/exr" &&
        pass tiles_whole_exr_window || fail tiles_whole_exr_window "$(cat "$TMP/exr")"
else fail tiles_whole_exr_window "$(cat "$TMP/err")"; fi
