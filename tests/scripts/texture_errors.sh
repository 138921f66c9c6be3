# A texture file that cannot be read in full is said once, naming the
# file: a TIFF cut short, stored in scanlines (OIIO reads its missing strips
# as black without a word) or in tiles (each failed tile has its own OIIO
# message), looked up on two threads, gives one warning; the whole file
# gives none. (Two processes load OIIO per case: four cases.)
. tests/scripts/lib.inc
expect_checks 4
cat > "$TMP/texplane.sl" <<'EOF'
surface texplane(string map = "") { Ci = texture(map); }
EOF
"$SLC" -o "$TMP/texplane.slo" "$TMP/texplane.sl" || fail compile_texplane
(cd "$TMP" && oiiotool --pattern noise:type=uniform 128x128 3 -d uint8 --compression none -o strips.tif &&
    oiiotool strips.tif --compression none --tile 32 32 -o tiles.tif &&
    head -c 30000 strips.tif >strips_cut.tif && head -c 30000 tiles.tif >tiles_cut.tif) ||
    fail make_maps
plane() {   # name map
    cat > "$TMP/$1.rib" <<RIB
Format 32 32 1
PixelSamples 1 1
Option "limits" "bucketsize" [8 8]
Display "$1.exr" "openexr" "rgba"
Projection "orthographic"
WorldBegin
Surface "texplane" "map" "$2"
Patch "bilinear" "P" [-1 -1 1  1 -1 1  -1 1 1  1 1 1]
WorldEnd
RIB
    (cd "$TMP" && "$RENDRIB" -t 2 --searchpath "$TMP" "$1.rib" 2>"$TMP/$1.err")
}
once() {    # name map
    plane "$1" "$2"
    n=$(grep -c "warning: texture: cannot read map '$2': " "$TMP/$1.err")
    [ "$n" = 1 ] && [ "$(grep -c warning "$TMP/$1.err")" = 1 ] && pass "$1" || fail "$1" "$n warnings:" "$(cat "$TMP/$1.err")"
}
once texture_strips_cut_warns_once strips_cut.tif
once texture_tiles_cut_warns_once tiles_cut.tif
plane texture_whole_strips strips.tif && ! grep -q warning "$TMP/texture_whole_strips.err" &&
    pass texture_whole_strips_no_warning || fail texture_whole_strips_no_warning "$(cat "$TMP/texture_whole_strips.err")"
plane texture_whole_tiles tiles.tif && ! grep -q warning "$TMP/texture_whole_tiles.err" &&
    pass texture_whole_tiles_no_warning || fail texture_whole_tiles_no_warning "$(cat "$TMP/texture_whole_tiles.err")"
