# Grids and pieces hidden behind what a bucket has drawn are not shaded
# (render/reyes.c), and the image is the same bits as with every grid
# shaded (Option "render" "occlusioncull" [0]), on one thread or two. The
# scene draws a ground plane listed first, a sphere, a box and a second
# sphere behind the first, in 16-pixel buckets so that pieces and cached
# grids span several buckets; a red square and a mesh whose first face is
# the same square in green, at the same depth, and whose second face is
# nearer (so a bucket drawn front to back meets the mesh first: the red
# square, listed first, must still win every sample at that depth); and a
# hidden patch whose shader prints, which is shaded all the same. Last, a
# diamond behind a larger one, whose raster rectangle reaches past the
# front diamond though each of its micropolygons is hidden: no point of it
# is shaded.
. tests/scripts/lib.inc
expect_checks 7
cat > "$TMP/say.sl" <<'SL'
surface say() { printf("shaded\n"); Ci = Cs; Oi = Os; }
SL
"$SLC" -o "$TMP/say.slo" "$TMP/say.sl"
scene() {   # scene NAME CULL
    cat > "$TMP/$1.rib" <<RIB
Option "searchpath" "shader" ["$TMP:&"]
Option "limits" "bucketsize" [16 16]
Option "render" "occlusioncull" [$2]
Format 96 64 1
PixelSamples 2 2
ShadingRate 2
Display "$1.exr" "openexr" "rgba" "string exrpixeltype" "float"
Projection "perspective" "fov" [40]
Translate 0 -1 6
Rotate -15 1 0 0
WorldBegin
  Color [0.6 0.6 0.5]
  Polygon "P" [-10 0 -10  -10 0 10  10 0 10  10 0 -10]
  AttributeBegin
    Color [0.8 0.3 0.2]
    Translate -0.8 1 -0.5
    Sphere 1 -1 1 360
  AttributeEnd
  AttributeBegin
    Color [0.2 0.4 0.8]
    Translate 1.2 0.5 0.3
    Rotate 30 0 1 0
    Scale 0.5 0.5 0.5
    PointsPolygons [4 4 4 4 4 4]
      [0 2 3 1   4 5 7 6   0 1 5 4   2 6 7 3   0 4 6 2   1 3 7 5]
      "P" [-1 -1 -1   1 -1 -1   -1 1 -1   1 1 -1
           -1 -1  1   1 -1  1   -1 1  1   1 1  1]
  AttributeEnd
  AttributeBegin
    Color [0.3 0.8 0.3]
    Translate -0.6 1.2 3
    Sphere 1.2 -1.2 1.2 360
  AttributeEnd
  AttributeBegin
    Surface "say"
    Translate -0.8 1 1.5
    Patch "bilinear" "P" [-0.3 -0.3 0  0.3 -0.3 0  -0.3 0.3 0  0.3 0.3 0]
  AttributeEnd
  AttributeBegin
    Translate 2.2 1.6 -1
    Color [1 0 0]
    Polygon "P" [-0.5 -0.5 0  0.5 -0.5 0  0.5 0.5 0  -0.5 0.5 0]
    Color [0 1 0]
    PointsPolygons [4 4] [0 1 2 3  4 5 6 7]
      "P" [-0.5 -0.5 0  0.5 -0.5 0  0.5 0.5 0  -0.5 0.5 0
           0.6 -0.5 -1.5  1.1 -0.5 -1.5  1.1 0 -1.5  0.6 0 -1.5]
  AttributeEnd
WorldEnd
RIB
}
scene on 1
scene off 0
stats() {   # stats NAME [ARGS]: the shaded points and hidden counts of a render
    (cd "$TMP" && "$RENDRIB" --stats "$@" "$1.rib" 2>"$TMP/$1.err" >"$TMP/$1.out")
    sed -n 's/^  shaded points  *\([0-9]*\)$/\1/p; s/^  hidden culled  *\([0-9]*\) .*/\1/p' "$TMP/$1.err" |
        tr '\n' ' '
}
set -- $(stats on -t 1)
on_points=$1 on_hidden=$2
cp "$TMP/on.exr" "$TMP/on1.exr"
set -- $(stats off -t 1)
off_points=$1 off_hidden=$2
cmp -s "$TMP/on1.exr" "$TMP/off.exr" && pass hidden_cull_same_image ||
    fail hidden_cull_same_image "culling on and off give different images" "$(cat "$TMP/on.err")"
stats on -t 2 >/dev/null
cmp -s "$TMP/on1.exr" "$TMP/on.exr" && pass hidden_cull_same_image_2_threads ||
    fail hidden_cull_same_image_2_threads "one thread and two give different images"
[ -n "$on_hidden" ] && [ "$on_hidden" -gt 0 ] && [ "$off_hidden" = 0 ] && pass hidden_cull_counts ||
    fail hidden_cull_counts "hidden culled: on '$on_hidden', off '$off_hidden'"
[ -n "$on_points" ] && [ -n "$off_points" ] && [ "$on_points" -lt "$off_points" ] &&
    pass hidden_cull_fewer_points ||
    fail hidden_cull_fewer_points "shaded points: on '$on_points', off '$off_points'"
# the printing shader runs on its hidden patch either way
non=$(grep -c shaded "$TMP/on.out") noff=$(grep -c shaded "$TMP/off.out")
[ "$non" -gt 0 ] && [ "$non" = "$noff" ] && pass hidden_cull_keeps_printing_shaders ||
    fail hidden_cull_keeps_printing_shaders "printed lines: on $non, off $noff"
# the red square, listed first, keeps every sample it ties with the green face
r=$(stat on1.exr mean_r 80 8 92 26) g=$(stat on1.exr mean_g 80 8 92 26)
awk -v r="$r" -v g="$g" 'BEGIN { exit !(r > 0.3 && g < 0.01) }' &&
    pass hidden_cull_tie_keeps_scene_order ||
    fail hidden_cull_tie_keeps_scene_order "square: mean_r '$r' mean_g '$g'"
diamonds() {   # diamonds NAME BACK: a front diamond, and the back one when BACK is 1
    {
        cat <<'RIB'
Option "limits" "bucketsize" [16 16]
Format 64 64 1
PixelSamples 2 2
Display "d.exr" "openexr" "rgba" "string exrpixeltype" "float"
Projection "perspective" "fov" [40]
WorldBegin
  Polygon "P" [0 0.9 5  0.9 0 5  0 -0.9 5  -0.9 0 5]
RIB
        [ "$2" = 1 ] && echo '  Patch "bilinear" "P" [-0.6 0 6  0 0.6 6  0 -0.6 6  0.6 0 6]'
        echo WorldEnd
    } >"$TMP/$1.rib"
}
diamonds front 0
diamonds both 1
set -- $(stats front -t 1)
front_points=$1
set -- $(stats both -t 1)
[ -n "$front_points" ] && [ "$1" = "$front_points" ] && [ "$2" -gt 0 ] &&
    pass hidden_cull_micropolygons_behind ||
    fail hidden_cull_micropolygons_behind "shaded points: front diamond alone '$front_points'," \
        "with the back one '$1' (hidden culled '$2')"
