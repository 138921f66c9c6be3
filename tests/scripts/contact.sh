# Contact shadows (section 5.4.6, Figure 5.13; examples/contact): a pass
# of the ground's occlusion with the caster hidden from the camera and seen
# by rays, applied in the beauty by shaders/contactmatte.sl.
#
# Closed form: the top view of tests/scenes/ao_sphere.rib (a sphere of
# radius 1 centred 1.5 above the ground, hidden from the camera): the pass
# is 1 - r^2 h / d^3 everywhere, under the sphere too ("imgtool aosphere",
# 256 rays). The beauty under an ambient light of intensity 1 (Ka 1, Kd 0)
# is the pass read back where the ground shows: 60 pixels outside the
# sphere's silhouette within 5 sigma of the closed form plus 0.02 (the
# lookup filters the pass over about a pixel, whose neighbours differ by
# the slope of the closed form, up to 0.015 a pixel); the sphere, visible
# in it, covers the centre in its own colour; and the beauty casts no ray.
. tests/scripts/lib.inc
expect_checks 4
cd "$TMP" || exit 1
sed 's/ao_sphere.exr/pass.exr/' "$SCENES/ao_sphere.rib" > pass.rib
sed -e 's/ao_sphere.exr/beauty.exr/' \
    -e 's/Surface "occlusion" "float samples" \[256\]/LightSource "ambientlight" 1 Surface "contactmatte" "Kd" [0] "contactMap" "pass.exr"/' \
    -e 's/Attribute "visibility" "camera" \[0\]/Color [1 0 0] Surface "constant"/' "$SCENES/ao_sphere.rib" > beauty.rib
if "$RENDRIB" pass.rib 2>err && "$RENDRIB" --stats beauty.rib 2>err2; then
    "$IMGTOOL" aosphere pass.exr 1 1.5 3 256 --name contact_pass_closed_form
    for y in 2 10 18 30 38 45; do for x in 1 5 9 14 34 38 42 46 24 20; do
        echo "$x $y $("$IMGTOOL" pixel beauty.exr $x $y | cut -d' ' -f1)"
    done; done | awk '{
        gx = -3 + 6 * ($1 + 0.5) / 48; gz = 3 - 6 * ($2 + 0.5) / 48
        if (gx * gx + gz * gz < 1.44) next
        d = sqrt(gx * gx + gz * gz + 2.25); p = 1 - 1.5 / (d * d * d)
        s = sqrt(p * (1 - p) / 256); e = $3 - p; e = e < 0 ? -e : e
        n++; if (e > 5 * s + 0.02) { bad++; print "pixel", $1, $2, $3, "closed form", p }
        } END { if (n < 40) print "only", n, "ground pixels"; exit !(n >= 40 && !bad) }' > out &&
        pass contact_applied_in_beauty || fail contact_applied_in_beauty "$(cat out)"
    c=$("$IMGTOOL" pixel beauty.exr 24 24 | cut -d' ' -f1-3)
    [ "$c" = "1 0 0" ] && pass contact_caster_visible_in_beauty || fail contact_caster_visible_in_beauty "centre $c"
    grep -q "rays cast  *0$" err2 && pass contact_beauty_casts_no_ray || fail contact_beauty_casts_no_ray "$(cat err2)"
else
    fail contact_pass_closed_form "render failed: $(cat err err2)"
    for t in contact_applied_in_beauty contact_caster_visible_in_beauty contact_beauty_casts_no_ray; do fail $t; done
fi
