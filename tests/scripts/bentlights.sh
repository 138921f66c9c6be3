# The bent-normal lights of section 5.4.5 (shaders/bentpointlight.sl,
# bentspotlight.sl): a point or spot light shading with the bent normal
# and attenuated by the occlusion, with no shadow.
#
# Against the standard lights: over an unoccluded ground, with only the
# normal pass (no occlusion, no bending), each is the standard light with
# ray-traced shadows: every pixel within 1e-5 relatively (the normal read
# back from the pass differs from the grid's in the last bits).
# Closed form: with constant passes (accessibility 0.5, the bent normal
# normalize(N + (0.3, 0, 0)) in camera space) the ground of a top view is
# lit as 0.5 * I * max(0, b . Ln) / d^2 for the point light and that
# times cos(angle)^2 inside a wide spot's cone, at the point each pixel's
# sample shaded (its P output variable): 36 pixels four or more from the
# edge (where the passes' lookups reach past the images) each within 2e-3
# relatively (measured 7e-4 and 1.2e-3: the colour is interpolated across
# micropolygons a sixteenth of a unit wide, the closed form is not linear).
. tests/scripts/lib.inc
expect_checks 4
SLSHADE="$ROOT/$BIN/slshade"
cd "$TMP" || exit 1
cat > const.sl <<'SL'
surface const(color c = 0) { Ci = c; Oi = 1; }
SL
"$SLC" const.sl || exit 1
# the ground's normal in the camera of the top view below is (0, 0, -1)
"$SLSHADE" -g 4 4 -param c "0 0 -1" -o Ci n.exr const.slo >/dev/null &&
"$SLSHADE" -g 4 4 -param c "0.5 0.5 0.5" -o Ci occ.exr const.slo >/dev/null &&
"$SLSHADE" -g 4 4 -param c "0.65 0.5 0.5" -o Ci bend.exr const.slo >/dev/null || exit 1
# scene IMAGE LIGHTSOURCE...
scene() {
    img=$1; shift
    cat <<RIB
Format 32 32 1
PixelSamples 1 1
ShadingRate 0.25
PixelFilter "box" 1 1
Projection "orthographic"
ScreenWindow -2 2 -2 2
Display "$img" "openexr" "rgb" "string exrpixeltype" "float"
Display "+p$img" "openexr" "P" "string exrpixeltype" "float"
Rotate -90 1 0 0
Translate 0 -10 0
WorldBegin
  $*
  Surface "matte"
  Polygon "P" [-5 0 -5  -5 0 5  5 0 5  5 0 -5]
WorldEnd
RIB
}
PT='"intensity" [4] "from" [0.5 2 -0.3]'
SP='"intensity" [4] "from" [0.5 2 -0.3] "to" [0.5 0 -0.3] "coneangle" [1.2] "conedeltaangle" [0.2]'
scene pt.exr "LightSource \"pointlight\" 1 $PT \"shadowname\" \"raytrace\"" > pt.rib
scene bpt.exr "LightSource \"bentpointlight\" 1 $PT \"normalMap\" \"n.exr\"" > bpt.rib
scene sp.exr "LightSource \"spotlight\" 1 $SP \"shadowname\" \"raytrace\"" > sp.rib
scene bsp.exr "LightSource \"bentspotlight\" 1 $SP \"normalMap\" \"n.exr\"" > bsp.rib
PASSES='"normalMap" "n.exr" "ambOcclMap" "occ.exr" "bentNormalMap" "bend.exr"'
scene cpt.exr "LightSource \"bentpointlight\" 1 $PT $PASSES" > cpt.rib
scene csp.exr "LightSource \"bentspotlight\" 1 $SP $PASSES" > csp.rib
ok=1
for s in pt bpt sp bsp cpt csp; do "$RENDRIB" $s.rib 2>err || { ok=0; echo "$s: $(cat err)"; }; done
# relmax A B: the largest relative difference of the red channels
relmax() {
    for y in 6 10 14 18 22 25; do for x in 6 10 14 18 22 25; do
        echo "$("$IMGTOOL" pixel "$1" $x $y | cut -d' ' -f1) $("$IMGTOOL" pixel "$2" $x $y | cut -d' ' -f1)"
    done; done | awk '{ d = $1 - $2; d = d < 0 ? -d : d; m = $2 > 1e-3 ? d / $2 : d; if (m > w) w = m; if ($2 > 0.01) lit++ }
        END { printf "%g %d\n", w, lit }'
}
# closed: 36 pixels of $img against the closed form at the point each
# sample shaded (the P output variable beside it: camera x, y are the
# world's x, z)
closed() {
    for y in 6 10 14 18 22 25; do for x in 6 10 14 18 22 25; do
        echo "$("$IMGTOOL" pixel "$img" $x $y | cut -d' ' -f1) $("$IMGTOOL" pixel "p$img" $x $y)"
    done; done | awk -v spot="$spot" '{
        x = $2; z = $3
        lx = 0.5 - x; ly = 2; lz = -0.3 - z; d2 = lx * lx + ly * ly + lz * lz; d = sqrt(d2)
        bx = 0.3; by = 1; bl = sqrt(bx * bx + by * by)
        c = (bx * lx + by * ly) / (bl * d); c = c > 0 ? c : 0
        v = 0.5 * 4 * c / d2
        if (spot) { ca = ly / d; v *= ca * ca }
        e = ($1 - v) / v; e = e < 0 ? -e : e; if (e > w) w = e
        } END { printf "%g\n", w; exit !(w < 2e-3) }'
}
if [ $ok = 1 ]; then
    set -- $(relmax bpt.exr pt.exr)
    [ "$(echo "$1 $2" | awk '{ print ($1 < 1e-5 && $2 > 10) }')" = 1 ] && pass bentpointlight_unbent_is_pointlight ||
        fail bentpointlight_unbent_is_pointlight "largest relative difference $1, lit pixels $2"
    set -- $(relmax bsp.exr sp.exr)
    [ "$(echo "$1 $2" | awk '{ print ($1 < 1e-5 && $2 > 10) }')" = 1 ] && pass bentspotlight_unbent_is_spotlight ||
        fail bentspotlight_unbent_is_spotlight "largest relative difference $1, lit pixels $2"
    img=cpt.exr spot=0
    w=$(closed) && pass bentpointlight_closed_form || fail bentpointlight_closed_form "largest relative error $w"
    img=csp.exr spot=1
    w=$(closed) && pass bentspotlight_closed_form || fail bentspotlight_closed_form "largest relative error $w"
else
    for t in bentpointlight_unbent_is_pointlight bentspotlight_unbent_is_spotlight \
             bentpointlight_closed_form bentspotlight_closed_form; do fail $t "render failed"; done
fi
