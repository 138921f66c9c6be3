# Running footage in an environment (section 5.5, Figure 5.16;
# examples/footage): one RIB of several frames (FrameBegin/FrameEnd), each
# lighting the scene with shaders/ambenvlight.sl from its own environment
# map. Closed form: a top view of a matte ground under three constant maps
# c1 = 0.2, c2 = (0.9, 0.3, 0.1), c3 = 0.5 (any blur gives c) with only the
# ground's normal pass: each frame's image is its own map's colour,
# 16 pixels four or more from the edge each channel within 1e-4, so the
# frames differ as their maps do.
. tests/scripts/lib.inc
expect_checks 3
SLSHADE="$ROOT/$BIN/slshade"
cd "$TMP" || exit 1
cat > const.sl <<'SL'
surface const(color c = 0) { Ci = c; Oi = 1; }
SL
"$SLC" const.sl || exit 1
"$SLSHADE" -g 4 4 -param c "0 0 -1" -o Ci n.exr const.slo >/dev/null || exit 1
i=1
for c in "0.2 0.2 0.2" "0.9 0.3 0.1" "0.5 0.5 0.5"; do
    "$SLSHADE" -g 8 4 -param c "$c" -o Ci env_$i.exr const.slo >/dev/null || exit 1
    cat >> frames.rib <<RIB
FrameBegin $i
  Format 16 16 1
  PixelSamples 1 1
  PixelFilter "box" 1 1
  Projection "orthographic"
  ScreenWindow -2 2 -2 2
  Display "frame_$i.exr" "openexr" "rgb" "string exrpixeltype" "float"
  Rotate -90 1 0 0
  Translate 0 -10 0
  WorldBegin
    LightSource "ambenvlight" 1 "envMap" "env_$i.exr" "normalMap" "n.exr"
    Surface "matte"
    Polygon "P" [-5 0 -5  -5 0 5  5 0 5  5 0 -5]
  WorldEnd
FrameEnd
RIB
    i=$((i + 1))
done
# near IMAGE R G B: 16 interior pixels each within 1e-4 of (R, G, B)
near() {
    for y in 4 7 9 11; do for x in 4 7 9 11; do "$IMGTOOL" pixel "$1" $x $y; done; done |
        awk -v r="$2" -v g="$3" -v b="$4" '{ for (k = 1; k <= 3; k++) { v = k == 1 ? r : k == 2 ? g : b;
            e = $k - v; e = e < 0 ? -e : e; if (e > w) w = e } } END { print w; exit !(NR == 16 && w <= 1e-4) }'
}
if "$RENDRIB" frames.rib 2>err; then
    w=$(near frame_1.exr 0.2 0.2 0.2) && pass footage_frame1_its_map || fail footage_frame1_its_map "largest error $w"
    w=$(near frame_2.exr 0.9 0.3 0.1) && pass footage_frame2_its_map || fail footage_frame2_its_map "largest error $w"
    w=$(near frame_3.exr 0.5 0.5 0.5) && pass footage_frame3_its_map || fail footage_frame3_its_map "largest error $w"
else
    for t in footage_frame1_its_map footage_frame2_its_map footage_frame3_its_map; do fail $t "$(cat err)"; done
fi
