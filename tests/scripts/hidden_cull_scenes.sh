# Culling hidden pieces and grids (render/reyes.c, "hidden surfaces") and
# drawing opaque buckets nearest first never change an image: every output
# file of each scene is the same bytes with culling on (two threads) and off
# (Option "render" "occlusioncull" [0], one thread). The scenes: the two
# frames of examples/ao and examples/classic at a smaller size and sample
# count, a displaced sphere in front of others, half-transparent and
# shader-transparent surfaces, a Matte object, several Displays with AOVs,
# primitives split once for the whole image (a 1e30 ground polygon and a
# backdrop sphere around the camera), and a decal 1e-4 of its depth in front
# of a wall drawn before it (a mesh's faces keep their order), which a depth
# test without its margin's sign right would cull. Each scene must also cull
# something, or the check would hold trivially. A small red decal lies just
# above the ground of the made-up scenes.
. tests/scripts/lib.inc
expect_checks 16
cat > "$TMP/wave.sl" <<'SL'
displacement wave(float Km = 0.08) { P += Km * sin(20 * s) * normalize(N); N = calculatenormal(P); }
SL
cat > "$TMP/fade.sl" <<'SL'
surface fade() { Oi = Os * (0.3 + 0.7 * t); Ci = Cs * Oi; }
SL
"$SLC" -o "$TMP/wave.slo" "$TMP/wave.sl" && "$SLC" -o "$TMP/fade.slo" "$TMP/fade.sl" ||
    echo "cannot compile the test shaders"
small() {   # small FILE: an example at 64 x 48, 2 x 2 samples, 4 AO samples, 16-pixel buckets
    echo 'Option "limits" "bucketsize" [16 16]'
    sed -e 's/^\( *\)Format [0-9]* [0-9]* 1/\1Format 64 48 1/' \
        -e 's/PixelSamples 3 3/PixelSamples 2 2/' \
        -e 's/"float samples" \[64\]/"float samples" [4]/' "$1"
}
head_of() {   # the options every made-up scene starts with
    cat <<RIB
Option "searchpath" "shader" ["$TMP:&"]
Option "limits" "bucketsize" [16 16]
Format 64 48 1
PixelSamples 2 2
ShadingRate 2
Projection "perspective" "fov" [40]
RIB
}
world() {   # a ground plane with a decal just above it, a sphere and a box
    cat <<'RIB'
  Color [0.6 0.6 0.5]
  Polygon "P" [-10 0 -10  -10 0 10  10 0 10  10 0 -10]
  AttributeBegin
    Color [1 0 0]
    Polygon "P" [0.1 0.003 -1.6  0.1 0.003 -1.2  0.5 0.003 -1.2  0.5 0.003 -1.6]
  AttributeEnd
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
RIB
}
mkdir "$TMP/ao" "$TMP/classic" "$TMP/displaced" "$TMP/transparent" "$TMP/matte" "$TMP/aov" \
      "$TMP/presplit" "$TMP/decal"
small examples/ao/ao.rib >"$TMP/ao/scene.rib"
small examples/classic/classic.rib >"$TMP/classic/scene.rib"
{ head_of; cat <<'RIB'
Display "d.exr" "openexr" "rgbaz" "string exrpixeltype" "float"
Translate 0 -1 6
Rotate -15 1 0 0
WorldBegin
RIB
world; cat <<'RIB'
  AttributeBegin
    Attribute "displacementbound" "sphere" [0.1]
    Displacement "wave"
    Translate -0.6 1.2 3
    Sphere 1.2 -1.2 1.2 360
  AttributeEnd
  AttributeBegin
    Translate 0.3 1 1.5
    Sphere 0.4 -0.4 0.4 360
  AttributeEnd
WorldEnd
RIB
} >"$TMP/displaced/scene.rib"
{ head_of; cat <<'RIB'
Display "t.exr" "openexr" "rgba" "string exrpixeltype" "float"
Translate 0 -1 6
Rotate -15 1 0 0
WorldBegin
RIB
world; cat <<'RIB'
  AttributeBegin
    Opacity [0.5 0.5 0.5]
    Translate -0.6 1.2 3
    Sphere 0.8 -0.8 0.8 360
  AttributeEnd
  AttributeBegin
    Surface "fade"
    Translate 1 1 2
    Patch "bilinear" "P" [-0.6 -0.6 0  0.6 -0.6 0  -0.6 0.6 0  0.6 0.6 0]
  AttributeEnd
  AttributeBegin
    Translate -0.6 1.2 3.5
    Sphere 1.2 -1.2 1.2 360
  AttributeEnd
WorldEnd
RIB
} >"$TMP/transparent/scene.rib"
{ head_of; cat <<'RIB'
Display "m.exr" "openexr" "rgba" "string exrpixeltype" "float"
Translate 0 -1 6
Rotate -15 1 0 0
WorldBegin
RIB
world; cat <<'RIB'
  AttributeBegin
    Matte 1
    Translate -0.6 1.2 3
    Sphere 1.2 -1.2 1.2 360
  AttributeEnd
WorldEnd
RIB
} >"$TMP/matte/scene.rib"
{ head_of; cat <<'RIB'
Display "a.exr" "openexr" "rgbaz" "string exrpixeltype" "float"
Display "+a.png" "png" "rgb"
Display "+n.exr" "openexr" "N"
Translate 0 -1 6
Rotate -15 1 0 0
WorldBegin
RIB
world; cat <<'RIB'
  AttributeBegin
    Surface "plastic"
    Translate -0.6 1.2 3
    Sphere 1.2 -1.2 1.2 360
  AttributeEnd
WorldEnd
RIB
} >"$TMP/aov/scene.rib"
{ head_of; cat <<'RIB'
Display "p.exr" "openexr" "rgba" "string exrpixeltype" "float"
Translate 0 -1 6
Rotate -10 1 0 0
WorldBegin
  AttributeBegin
    Color [0.3 0.5 0.9]
    Sphere 50 -50 50 360
  AttributeEnd
  Color [0.6 0.6 0.5]
  Polygon "P" [-1e30 0 -1e30  -1e30 0 1e30  1e30 0 1e30  1e30 0 -1e30]
  AttributeBegin
    Color [0.8 0.3 0.2]
    Translate -0.8 1 -0.5
    Sphere 1 -1 1 360
  AttributeEnd
  AttributeBegin
    Translate 0.5 0.8 2
    Sphere 0.6 -0.6 0.6 360
  AttributeEnd
WorldEnd
RIB
} >"$TMP/presplit/scene.rib"
{ head_of; cat <<'RIB'
Display "w.exr" "openexr" "rgbaz" "string exrpixeltype" "float"
WorldBegin
  Color [0.5 0.5 0.6]
  PointsPolygons [4 4] [0 1 2 3  4 5 6 7]
    "P" [-4 -3 8  4 -3 8  4 3 8  -4 3 8
         -0.5 -0.5 7.9992  0.5 -0.5 7.9992  0.5 0.5 7.9992  -0.5 0.5 7.9992]
  Color [0 1 0]
  Polygon "P" [1 -1 9  2 -1 9  2 1 9  1 1 9]
WorldEnd
RIB
} >"$TMP/decal/scene.rib"
# run DIR SUFFIX CULL ARGS...: render DIR's scene with culling CULL; its
# outputs renamed *.SUFFIX, the hidden-culled counts added up in DIR/SUFFIX.hidden
run() {
    d=$TMP/$1 suffix=$2 cull=$3; shift 3
    { echo "Option \"render\" \"occlusioncull\" [$cull]"; cat "$d/scene.rib"; } >"$d/run.rib"
    rm -f "$d"/*.exr "$d"/*.png "$d"/*.z
    (cd "$d" && "$RENDRIB" --stats "$@" run.rib 2>"$d/$suffix.err" >/dev/null)
    sed -n 's/^  hidden culled  *\([0-9]*\) .*/\1/p' "$d/$suffix.err" |
        awk '{ n += $1 } END { print n + 0 }' >"$d/$suffix.hidden"
    for f in "$d"/*.exr "$d"/*.png "$d"/*.z; do
        [ -f "$f" ] && mv "$f" "$f.$suffix"
    done
}
for s in ao classic displaced transparent matte aov presplit decal; do
    run $s on 1 -t 2
    run $s off 0 -t 1
    d=$TMP/$s same=1 n=0
    for f in "$d"/*.off; do
        [ -f "$f" ] || continue
        n=$((n + 1))
        cmp -s "$f" "${f%.off}.on" || same=0
    done
    [ "$n" -gt 0 ] && [ "$same" = 1 ] && pass "hidden_cull_same_bits_$s" ||
        fail "hidden_cull_same_bits_$s" "$n outputs, same=$same" "$(tail -n 5 "$d/on.err")"
    on=$(cat "$d/on.hidden") off=$(cat "$d/off.hidden")
    [ "$on" -gt 0 ] && [ "$off" = 0 ] && pass "hidden_cull_culls_$s" ||
        fail "hidden_cull_culls_$s" "hidden culled: on $on, off $off"
done
