# environment(map, R, "glossy", m): the map's light averaged over the
# Phong lobe cos^n about R as wide as a Beckmann distribution of
# roughness m (n = 2 / m^2 - 2), against that lobe integrated over every
# texel (reportcalc glossy), whose own sum is checked against the closed
# form of the sky L = 1 + z, 1 + R.z (n + 1) / (n + 2) (measured 5e-6).
# On tests/scenes/skies.sl at 256 x 128, over 64 x 32 directions: within
# 2% relative RMS with the 5-degree sun at 50x (roughness 0.15) and on the
# detailed map (0.4), measured 0.16% and 0.87%. Roughness 0 is the plain
# lookup to the bit; a roughness that varies from point to point gives
# each point what that roughness gives alone (to 1e-4).
. tests/scripts/lib.inc
expect_checks 5
RC="$ROOT/$BIN/reportcalc"
SLSHADE="$ROOT/$BIN/slshade"
cd "$TMP" || exit 1
cat > gl.sl <<'SL'
/* The map over a glossy lobe along the directions of a lat-long grid's
 * texel centres; vary 1: the roughness runs from 0.05 to 0.95 along s,
 * at the direction of texel (4, 3) of an 8 x 8 grid; plain 1: no lobe. */
surface gl(string envMap = ""; float m = 0.3; float vary = 0; float plain = 0;)
{
    float phi = 2 * PI * s - PI, theta = PI * t, r = m;
    if (vary != 0) {
        phi = 2 * PI * 4.5 / 8 - PI;
        theta = PI * 3.5 / 8;
        r = 0.05 + 0.9 * s;
    }
    vector d = vector(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta));
    if (plain != 0)
        Ci = color environment(envMap, d);
    else
        Ci = color environment(envMap, d, "glossy", r);
    Oi = 1;
}
SL
cat > closed.sl <<'SL'
surface closed(float m = 0.3) { float n = 2 / (m * m) - 2; Ci = 1 + cos(PI * t) * (n + 1) / (n + 2); Oi = 1; }
SL
"$SLC" "$ROOT/tests/scenes/skies.sl" gl.sl closed.sl 2>err || fail compile "$(cat err)"
for k in 0 1 3; do "$SLSHADE" -g 256 128 -param kind $k -o Ci sky$k.exr skies.slo 2>>err; done
rel() { "$RC" latlong-rmse "$1" "$2" | awk '{ print $2 }'; }
below() { [ -n "$1" ] && awk -v a="$1" -v b="$2" 'BEGIN { exit !(a < b) }'; }
"$RC" glossy sky0.exr 0.3 32 16 t0.exr 2>>err
"$SLSHADE" -g 32 16 -param m 0.3 -o Ci closed.exr closed.slo 2>>err
r=$(rel t0.exr closed.exr)
below "$r" 1e-4 && pass glossy_integrator_closed_form || fail glossy_integrator_closed_form "relative RMS $r" "$(cat err)"
for km in "1 0.15 sun_50x" "3 0.4 detailed"; do
    set -- $km
    "$RC" glossy sky$1.exr $2 64 32 truth$1.exr 2>>err
    "$SLSHADE" -g 64 32 -param envMap sky$1.exr -param m $2 -o Ci g$1.exr gl.slo 2>>err
    r=$(rel g$1.exr truth$1.exr)
    below "$r" 0.02 && pass glossy_$3 || fail glossy_$3 "relative RMS $r at roughness $2" "$(cat err)"
done
vals() { "$SLSHADE" "$@" gl.slo 2>>err | awk '{ print $5, $6, $7 }'; }
a=$(vals -g 8 8 -p Ci -param m 0 -param envMap sky3.exr | tr '\n' ' ')
b=$(vals -g 8 8 -p Ci -param plain 1 -param envMap sky3.exr | tr '\n' ' ')
[ -n "$a" ] && [ "$a" = "$b" ] && pass glossy_zero_is_the_mirror || fail glossy_zero_is_the_mirror "roughness 0: $a" "plain: $b"
# lanes 1 and 6 of 8: roughness 0.05 + 0.9 (i + 0.5) / 8
v=$(vals -g 8 1 -p Ci -param vary 1 -param envMap sky3.exr | sed -n '2p;7p' | tr '\n' ' ')
u1=$(vals -g 8 8 -p Ci -param m 0.21875 -param envMap sky3.exr | sed -n 29p)
u6=$(vals -g 8 8 -p Ci -param m 0.78125 -param envMap sky3.exr | sed -n 29p)
ok=$(echo "$v $u1 $u6" | awk '{ for (i = 1; i <= 6; i++) { d = $i - $(i + 6); d = d < 0 ? -d : d; if (!(d <= 1e-4 * $(i + 6))) bad = 1 }
    print (NF == 12 && !bad && $1 != $4) ? 1 : 0 }')
[ "$ok" = 1 ] && pass glossy_varying_roughness || fail glossy_varying_roughness "varying: $v" "uniform: $u1, $u6" "$(cat err)"
