# The three lights of section 5.5 (examples/rig) share the surfaces' light
# loop: the key reaches diffuse() and specular(), the reflection
# environment (shaders/reflenvlight.sl) specular() only, the ambient
# environment (shaders/ambenvlight.sl) diffuse() only.
#
# Closed form: a top view of the ground under a constant environment map
# c = (0.2, 0.4, 0.6) (any blur gives c), with constant passes (the
# ground's normal, an occlusion or reflection occlusion of 0.5): the
# reflection light gives specular() 0.5 c at full weight (the light lies on
# the mirror direction) and diffuse() 0; the ambient light diffuse() 0.5 c
# and specular() 0. 16 pixels four or more from the edge (where the passes'
# lookups reach past the images), each channel within 1e-4.
. tests/scripts/lib.inc
expect_checks 4
SLSHADE="$ROOT/$BIN/slshade"
cd "$TMP" || exit 1
cat > const.sl <<'SL'
surface const(color c = 0) { Ci = c; Oi = 1; }
SL
cat > spec.sl <<'SL'
surface spec() { normal Nf = faceforward(normalize(N), I); Ci = specular(Nf, -normalize(I), 0.1); Oi = 1; }
SL
cat > diff.sl <<'SL'
surface diff() { normal Nf = faceforward(normalize(N), I); Ci = diffuse(Nf); Oi = 1; }
SL
"$SLC" const.sl spec.sl diff.sl || exit 1
"$SLSHADE" -g 8 4 -param c "0.2 0.4 0.6" -o Ci env.exr const.slo >/dev/null &&
"$SLSHADE" -g 4 4 -param c "0 0 -1" -o Ci n.exr const.slo >/dev/null &&
"$SLSHADE" -g 4 4 -param c "0.5 0.5 0.5" -o Ci half.exr const.slo >/dev/null || exit 1
# scene IMAGE SURFACE LIGHTSOURCE
scene() {
    cat <<RIB
Format 16 16 1
PixelSamples 1 1
PixelFilter "box" 1 1
Projection "orthographic"
ScreenWindow -2 2 -2 2
Display "$1" "openexr" "rgb" "string exrpixeltype" "float"
Rotate -90 1 0 0
Translate 0 -10 0
WorldBegin
  $3
  Surface "$2"
  Polygon "P" [-5 0 -5  -5 0 5  5 0 5  5 0 -5]
WorldEnd
RIB
}
REFL='LightSource "reflenvlight" 1 "envMap" "env.exr" "envBlur" [0.1] "normalMap" "n.exr" "reflOcclMap" "half.exr"'
AMB='LightSource "ambenvlight" 1 "envMap" "env.exr" "normalMap" "n.exr" "ambOcclMap" "half.exr"'
scene rs.exr spec "$REFL" > rs.rib
scene rd.exr diff "$REFL" > rd.rib
scene as.exr spec "$AMB" > as.rib
scene ad.exr diff "$AMB" > ad.rib
# near IMAGE R G B: 16 interior pixels each within 1e-4 of (R, G, B)
near() {
    for y in 4 7 9 11; do for x in 4 7 9 11; do "$IMGTOOL" pixel "$1" $x $y; done; done |
        awk -v r="$2" -v g="$3" -v b="$4" '{ for (k = 1; k <= 3; k++) { v = k == 1 ? r : k == 2 ? g : b;
            e = $k - v; e = e < 0 ? -e : e; if (e > w) w = e } } END { print w; exit !(NR == 16 && w <= 1e-4) }'
}
ok=1
for s in rs rd as ad; do "$RENDRIB" --searchpath "$TMP" $s.rib 2>err || { ok=0; echo "$s: $(cat err)"; }; done
if [ $ok = 1 ]; then
    w=$(near rs.exr 0.1 0.2 0.3) && pass reflenvlight_specular_closed_form ||
        fail reflenvlight_specular_closed_form "largest error $w"
    w=$(near rd.exr 0 0 0) && pass reflenvlight_not_diffuse || fail reflenvlight_not_diffuse "largest value $w"
    w=$(near ad.exr 0.1 0.2 0.3) && pass ambenvlight_diffuse_closed_form ||
        fail ambenvlight_diffuse_closed_form "largest error $w"
    w=$(near as.exr 0 0 0) && pass ambenvlight_not_specular || fail ambenvlight_not_specular "largest value $w"
else
    for t in reflenvlight_specular_closed_form reflenvlight_not_diffuse ambenvlight_diffuse_closed_form \
             ambenvlight_not_specular; do fail $t "render failed"; done
fi
