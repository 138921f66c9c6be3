# Frames and tiles (render/frames.h, render/merge.h). An image of part of
# the frame (a CropWindow) records where it lies, so tools assemble it
# without being told offsets: an EXR's data window inside a display window
# of the whole frame, a TIFF's origin and the frame's size, a PNG's origin
# (oFFs); the whole frame's image keeps a data window equal to its display
# window. A three-frame RIB names its images by frame number, --frames
# renders some of them (a range outside the file is an error naming its
# frames), --tile I/N renders one tile and --merge-tiles joins them: the
# EXR byte for byte the frame rendered whole, TIFF and PNG pixel for pixel,
# for any number of tiles and threads, with ray-traced occlusion, a crop
# window and dithering. --merge joins tiles of any sizes; a missing,
# overlapping or broken tile is named and nothing is written.
. tests/scripts/lib.inc
expect_checks 20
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

# the sequence: occlusion (rays, random directions) on a sphere that moves
cat >"$TMP/seq.rib" <<'RIB'
Format 48 36 1
PixelSamples 2 2
Option "limits" "bucketsize" [16 16]
Display "beauty.%04d.exr" "openexr" "rgba"
Display "+beauty.%04d.tif" "tiff" "rgba"
Display "+rgb.%d.png" "png" "rgb"
Projection "perspective" "fov" [40]
FrameBegin 1
Translate 0 0 5
WorldBegin
Surface "occlusion" "float samples" [8]
Polygon "P" [-9 -1 -9  -9 -1 9  9 -1 9  9 -1 -9]
Sphere 1 -1 1 360
WorldEnd
FrameEnd
FrameBegin 2
Translate 0.4 0 5
WorldBegin
Surface "occlusion" "float samples" [8]
Polygon "P" [-9 -1 -9  -9 -1 9  9 -1 9  9 -1 -9]
Sphere 1 -1 1 360
WorldEnd
FrameEnd
FrameBegin 3
Translate 0.8 0 5
WorldBegin
Surface "occlusion" "float samples" [8]
Polygon "P" [-9 -1 -9  -9 -1 9  9 -1 9  9 -1 -9]
Sphere 1 -1 1 360
WorldEnd
FrameEnd
RIB
W="$TMP/whole" S="$TMP/sel" T="$TMP/tiles"
mkdir "$W" "$S" "$T"
names="beauty.0001.exr beauty.0002.exr beauty.0003.exr beauty.0001.tif rgb.1.png rgb.3.png"
if (cd "$W" && "$RENDRIB" "$TMP/seq.rib" 2>"$TMP/err"); then
    ok=1; for n in $names; do [ -f "$W/$n" ] || ok=0; done
    [ $ok = 1 ] && pass frames_names_by_number || fail frames_names_by_number "$(ls "$W")"
else fail frames_names_by_number "$(cat "$TMP/err")"; fi
(cd "$S" && "$RENDRIB" --frames 2-3 "$TMP/seq.rib" 2>"$TMP/err") &&
    [ -f "$S/beauty.0002.exr" ] && [ -f "$S/rgb.3.png" ] && [ ! -f "$S/beauty.0001.exr" ] &&
    cmp -s "$S/beauty.0003.exr" "$W/beauty.0003.exr" && pass frames_range_selects ||
    fail frames_range_selects "$(ls "$S"; cat "$TMP/err")"
rm -f "$S"/*
if (cd "$S" && "$RENDRIB" --frames 5-9 "$TMP/seq.rib" 2>"$TMP/err"); then
    fail frames_range_outside "exit 0"
else
    grep -q "seq.rib: error: --frames 5-9: frames 5-9 are not in the file (its frames: 1-3)" \
        "$TMP/err" && [ -z "$(ls "$S")" ] && pass frames_range_outside ||
        fail frames_range_outside "$(cat "$TMP/err")" "$(ls "$S")"
fi
(cd "$S" && "$RENDRIB" --outputs --frames 3 --tile 2/4 "$TMP/seq.rib" >"$TMP/out" 2>"$TMP/err") &&
    [ "$(cat "$TMP/out")" = "$(printf '3\tbeauty.0003.tile2of4.exr\n3\tbeauty.0003.tile2of4.tif\n3\trgb.3.tile2of4.png')" ] &&
    [ -z "$(ls "$S")" ] && pass frames_outputs_listed ||
    fail frames_outputs_listed "$(cat "$TMP/out" "$TMP/err")"

# N tiles of frame 2 (threads alternating 1 and 2) joined: the whole frame's
# bits. same DIR IMAGE...: each merged image equals the whole render's
same() {
    d=$1; shift
    for img in "$@"; do
        case $img in
        *.exr) cmp "$d/$img" "$W/$img" || return 1 ;;
        *) idiff -fail 0 -failpercent 0 "$d/$img" "$W/$img" >"$TMP/idiff" || { cat "$TMP/idiff"; return 1; } ;;
        esac
    done
}
for n in 2 3 7; do
    rm -f "$T"/*
    i=1; ok=1
    while [ $i -le $n ]; do
        (cd "$T" && "$RENDRIB" -t $((i % 2 + 1)) --frames 2 --tile $i/$n "$TMP/seq.rib" 2>"$TMP/err") || ok=0
        i=$((i + 1))
    done
    [ $ok = 1 ] && (cd "$T" && "$RENDRIB" --merge-tiles $n beauty.0002.exr beauty.0002.tif rgb.2.png 2>"$TMP/err") &&
        same "$T" beauty.0002.exr beauty.0002.tif rgb.2.png >"$TMP/same" 2>&1 &&
        [ ! -f "$T/beauty.0002.exr.part" ] && pass tiles_merge_exact_$n ||
        fail tiles_merge_exact_$n "$(cat "$TMP/err" "$TMP/same")"
done
# oiiotool assembles the tiles by the places they record, given no offsets
rm -f "$T"/*
for i in 1 2 3 4; do (cd "$T" && "$RENDRIB" --frames 1 --tile $i/4 "$TMP/seq.rib" 2>/dev/null); done
oiiotool "$T/beauty.0001.tile1of4.tif" "$T/beauty.0001.tile2of4.tif" --over \
    "$T/beauty.0001.tile3of4.tif" --over "$T/beauty.0001.tile4of4.tif" --over -o "$T/over.tif" &&
    idiff -fail 0 -failpercent 0 "$T/over.tif" "$W/beauty.0001.tif" >"$TMP/idiff" &&
    pass tiles_oiiotool_assembles || fail tiles_oiiotool_assembles "$(cat "$TMP/idiff")"

# a missing tile, overlapping tiles, a broken tile: named, nothing written
rm "$T/beauty.0001.tile3of4.exr"
if (cd "$T" && "$RENDRIB" --merge-tiles 4 beauty.0001.exr 2>"$TMP/err"); then
    fail merge_missing_tile "exit 0"
else
    grep -q "beauty.0001.tile3of4.exr: error: cannot read the tile" "$TMP/err" &&
        grep -q "beauty.0001.exr: error: not written" "$TMP/err" &&
        [ ! -e "$T/beauty.0001.exr" ] && [ ! -e "$T/beauty.0001.exr.part" ] &&
        pass merge_missing_tile || fail merge_missing_tile "$(cat "$TMP/err")"
fi
if (cd "$T" && "$RENDRIB" --merge o.exr beauty.0001.tile1of4.exr beauty.0001.tile2of4.exr \
        beauty.0001.tile1of4.exr beauty.0001.tile4of4.exr 2>"$TMP/err"); then
    fail merge_overlap "exit 0"
else
    grep -q "tile1of4.exr: error: its pixels 0,0-.* overlap those of beauty.0001.tile1of4.exr" \
        "$TMP/err" && [ ! -e "$T/o.exr" ] && pass merge_overlap ||
        fail merge_overlap "$(cat "$TMP/err")"
fi
if (cd "$T" && "$RENDRIB" --merge o.exr beauty.0001.tile1of4.exr beauty.0001.tile2of4.exr \
        beauty.0001.tile4of4.exr 2>"$TMP/err"); then
    fail merge_uncovered "exit 0"
else
    grep -q "o.exr: error: the 3 tiles leave .* uncovered: a tile is missing" "$TMP/err" &&
        [ ! -e "$T/o.exr" ] && pass merge_uncovered || fail merge_uncovered "$(cat "$TMP/err")"
fi
head -c 300 "$T/beauty.0001.tile2of4.tif" >"$T/cut.tif"
if (cd "$T" && "$RENDRIB" --merge o.tif beauty.0001.tile1of4.tif cut.tif \
        beauty.0001.tile3of4.tif beauty.0001.tile4of4.tif 2>"$TMP/err"); then
    fail merge_broken_tile "exit 0"
else
    grep -q "o.tif: error: cannot join the tiles: cut.tif: " "$TMP/err" && [ ! -e "$T/o.tif" ] &&
        [ ! -e "$T/o.tif.part" ] && pass merge_broken_tile || fail merge_broken_tile "$(cat "$TMP/err")"
fi

# tiles of different sizes, cut by CropWindows, joined by --merge; the same
# with Quantize's dither, which follows the frame's pixel, not the tile's
crops() {  # the scene of frame 3 with CropWindow $1 and Quantize $2
    sed -n '1,7p' "$TMP/seq.rib"
    echo "$1"
    echo "$2"
    sed -n '/FrameBegin 3/,$p' "$TMP/seq.rib"
}
rm -f "$T"/*
dither='Quantize "rgba" 255 0 255 0.5'
ok=1
for c in "0 0.3 0 1" "0.3 1 0 0.4" "0.3 1 0.4 1" "0 1 0 1"; do
    for q in "" "$dither"; do
        k=$(echo "$c$q" | tr -c 'a-z0-9\n' _)
        crops "CropWindow $c" "$q" >"$T/c.rib"
        mkdir -p "$T/$k"
        (cd "$T/$k" && "$RENDRIB" "$T/c.rib" 2>"$TMP/err") || ok=0
    done
done
t1=$(echo "0 0.3 0 1" | tr -c 'a-z0-9\n' _) t2=$(echo "0.3 1 0 0.4" | tr -c 'a-z0-9\n' _)
t3=$(echo "0.3 1 0.4 1" | tr -c 'a-z0-9\n' _) all=$(echo "0 1 0 1" | tr -c 'a-z0-9\n' _)
[ $ok = 1 ] && oiiotool --info "$T/$t1/beauty.0003.exr" "$T/$t2/beauty.0003.exr" | grep -q "15 x   36" &&
    (cd "$T" && "$RENDRIB" --merge m.exr $t1/beauty.0003.exr $t2/beauty.0003.exr \
        $t3/beauty.0003.exr 2>"$TMP/err") && cmp "$T/m.exr" "$W/beauty.0003.exr" &&
    pass merge_sizes || fail merge_sizes "$(cat "$TMP/err")"
d1=$(echo "0 0.3 0 1$dither" | tr -c 'a-z0-9\n' _) d2=$(echo "0.3 1 0 0.4$dither" | tr -c 'a-z0-9\n' _)
d3=$(echo "0.3 1 0.4 1$dither" | tr -c 'a-z0-9\n' _) dall=$(echo "0 1 0 1$dither" | tr -c 'a-z0-9\n' _)
(cd "$T" && "$RENDRIB" --merge m.tif $d1/beauty.0003.tif $d2/beauty.0003.tif $d3/beauty.0003.tif 2>"$TMP/err") &&
    idiff -fail 0 -failpercent 0 "$T/m.tif" "$T/$dall/beauty.0003.tif" >"$TMP/idiff" &&
    ! idiff -fail 0 -failpercent 0 "$T/m.tif" "$T/$all/beauty.0003.tif" >/dev/null &&
    pass merge_dithered_crops || fail merge_dithered_crops "$(cat "$TMP/err" "$TMP/idiff")"

# tiles of a crop window: the crop window's image; more tiles than pixels refused
crops "CropWindow 0.2 0.9 0.1 0.7" "" >"$T/cw.rib"
mkdir "$T/cw" "$T/cwt"
(cd "$T/cw" && "$RENDRIB" "$T/cw.rib" 2>/dev/null)
for i in 1 2 3 4 5 6; do (cd "$T/cwt" && "$RENDRIB" --tile $i/6 "$T/cw.rib" 2>/dev/null); done
(cd "$T/cwt" && "$RENDRIB" --merge-tiles 6 beauty.0003.exr 2>"$TMP/err") &&
    cmp "$T/cwt/beauty.0003.exr" "$T/cw/beauty.0003.exr" && pass tiles_of_crop_window ||
    fail tiles_of_crop_window "$(cat "$TMP/err")"
if (cd "$T/cwt" && "$RENDRIB" --tile 1/1999 "$T/cw.rib" 2>"$TMP/err"); then
    fail tiles_too_many "exit 0"
else
    grep -q "error: --tile 1/1999: the 34x22 pixels of the frame's crop window cannot be cut into 1999 tiles" \
        "$TMP/err" && pass tiles_too_many || fail tiles_too_many "$(cat "$TMP/err")"
fi
