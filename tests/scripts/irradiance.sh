# environment(map, N, "irradiance", 1) against the exact diffuse light of
# the map, E(N)/pi summed over every texel (reportcalc irradiance), on the
# four maps of tests/scenes/skies.sl at 256 x 128: a smooth sky, a
# 5-degree sun at 50x and at 1000x, a detailed outdoor map. The error is
# the relative RMS over the sphere of normals (64 x 32 directions at the
# texel centres of a lat-long grid, each weighted by its solid angle):
# within 1% on the first two maps, 3% on the others (measured: 0.011%,
# 0.012%, 0.075%, 0.045%). The integrator itself is checked against the
# closed form of the smooth sky, E(n)/pi = 1 + 2/3 n.z (measured 2.3e-5).
# The chapter's stand-in, a lookup blurred 30%, is off by more than 5% on
# the smooth sky (measured 12.2%). The float form reads the map's first
# channel, and so does a render on two threads as on one. A map made from
# six cube faces by MakeCubeFaceEnvironment has the same exact mode: faces
# of L = 1 + z^2 (seen through any face, z^2 is a squared face coordinate
# over |c|^2, so no face's orientation can hide) against the closed form
# E(n)/pi = 1.25 + n.z^2 / 4, within 1% (measured 0.011%).
. tests/scripts/lib.inc
expect_checks 9
RC="$ROOT/$BIN/reportcalc"
SLSHADE="$ROOT/$BIN/slshade"
cd "$TMP" || exit 1
cat > look.sl <<'SL'
/* The map's diffuse light (irr 1) or its blurred lookup along the
 * directions of a lat-long grid's texel centres. */
surface look(string envMap = ""; float blur = 0; float irr = 0; float grey = 0;)
{
    float phi = 2 * PI * s - PI, theta = PI * t;
    vector d = vector(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta));
    if (grey != 0)
        Ci = float environment(envMap, d, "irradiance", 1);
    else if (irr != 0)
        Ci = color environment(envMap, d, "irradiance", 1);
    else
        Ci = color environment(envMap, d, "blur", blur, "filter", "gaussian");
    Oi = 1;
}
SL
cat > linear.sl <<'SL'
surface linear() { Ci = 1 + 2.0 / 3 * cos(PI * t); Oi = 1; }
SL
"$SLC" "$ROOT/tests/scenes/skies.sl" look.sl linear.sl 2>err || fail compile "$(cat err)"
for k in 0 1 2 3; do
    "$SLSHADE" -g 256 128 -param kind $k -o Ci sky$k.exr skies.slo 2>>err &&
        "$RC" irradiance sky$k.exr 64 32 truth$k.exr 2>>err
done
"$SLSHADE" -g 64 32 -o Ci linear.exr linear.slo 2>>err
rel() { "$RC" latlong-rmse "$1" "$2" | awk '{ print $2 }'; }
below() { [ -n "$1" ] && awk -v a="$1" -v b="$2" 'BEGIN { exit !(a < b) }'; }
r=$(rel truth0.exr linear.exr)
below "$r" 1e-4 && pass irradiance_integrator_closed_form || fail irradiance_integrator_closed_form "relative RMS $r" "$(cat err)"
names="smooth_sky sun_50x sun_1000x detailed"
lim="0.01 0.01 0.03 0.03"
for k in 0 1 2 3; do
    name=$(echo $names | cut -d' ' -f$((k + 1))); l=$(echo $lim | cut -d' ' -f$((k + 1)))
    "$SLSHADE" -g 64 32 -param envMap sky$k.exr -param irr 1 -o Ci exact$k.exr look.slo 2>>err
    r=$(rel exact$k.exr truth$k.exr)
    below "$r" "$l" && pass irradiance_$name || fail irradiance_$name "relative RMS $r (limit $l)" "$(cat err)"
done
"$SLSHADE" -g 64 32 -param envMap sky0.exr -param blur 0.3 -o Ci blur0.exr look.slo 2>>err
r=$(rel blur0.exr truth0.exr)
below 0.05 "$r" && pass irradiance_blur_is_not_it || fail irradiance_blur_is_not_it "relative RMS $r"
# the float form: channel 0 of the colour form
"$SLSHADE" -g 64 32 -param envMap sky3.exr -param grey 1 -o Ci grey3.exr look.slo 2>>err
d=$("$RC" rmse grey3.exr exact3.exr 0 0)
[ "$d" = 0 ] && pass irradiance_float_form || fail irradiance_float_form "rmse against channel 0: $d" "$(cat err)"
# rendrib on one thread and on two: the map is convolved once, by
# whichever thread asks first, and every pixel is the same
cat > face.sl <<'SL'
/* cube face k (px nx py ny pz nz) of the sky L = 1 + z^2, 90 degrees */
surface face(float k = 0)
{
    float x = 2 * s - 1, y = 1 - 2 * t;
    float c = k < 2 ? x : k < 4 ? y : 1;
    Ci = 1 + c * c / (x * x + y * y + 1);
    Oi = 1;
}
SL
cat > facetruth.sl <<'SL'
surface facetruth() { float z = cos(PI * t); Ci = 1.25 + 0.25 * z * z; Oi = 1; }
SL
cat > cube.rib <<'RIB'
MakeCubeFaceEnvironment "c_px.exr" "c_nx.exr" "c_py.exr" "c_ny.exr" "c_pz.exr" "c_nz.exr" "cube.tx" 90 "gaussian" 1 1
WorldBegin
WorldEnd
RIB
"$SLC" face.sl facetruth.sl 2>>err
k=0
for f in px nx py ny pz nz; do
    "$SLSHADE" -g 64 64 -param k $k -o Ci c_$f.exr face.slo 2>>err; k=$((k + 1))
done
r=
"$RENDRIB" cube.rib 2>>err &&
    "$SLSHADE" -g 64 32 -param envMap cube.tx -param irr 1 -o Ci cubeexact.exr look.slo 2>>err &&
    "$SLSHADE" -g 64 32 -o Ci cubetruth.exr facetruth.slo 2>>err && r=$(rel cubeexact.exr cubetruth.exr)
below "$r" 0.01 && pass irradiance_cube_faces || fail irradiance_cube_faces "relative RMS $r" "$(cat err)"
cat > irr.rib <<'RIB'
Display "THREADS.exr" "openexr" "rgba"
Format 48 32 1
Projection "perspective" "fov" [40]
Translate 0 0 4
WorldBegin
  Surface "irrlook" "string envMap" ["sky3.exr"]
  Sphere 1 -1 1 360
  Translate 0 0 -1.5
  Sphere 0.3 -0.3 0.3 360
WorldEnd
RIB
cat > irrlook.sl <<'SL'
surface irrlook(string envMap = "") { Ci = color environment(envMap, vtransform("world", N), "irradiance", 1); Oi = 1; }
SL
"$SLC" irrlook.sl 2>>err
sed 's/THREADS/one/' irr.rib > one.rib; sed 's/THREADS/two/' irr.rib > two.rib
"$RENDRIB" -t 1 one.rib 2>>err && "$RENDRIB" -t 2 two.rib 2>>err
d=$("$RC" rmse one.exr two.exr 0 2)
m=$(stat one.exr max)
[ "$d" = 0 ] && below 0.1 "$m" && pass irradiance_threads || fail irradiance_threads "rmse between 1 and 2 threads: $d, max $m" "$(cat err)"
