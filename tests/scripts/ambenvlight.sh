# shaders/ambenvlight.sl, the Ambient Environment as a light: the scene of
# tests/scenes/ambenv_passes.rib at half size, its occlusion and bent-normal passes (Listing 5.3) plus the
# normal N of the occlusion pass as an output variable, then the fill from
# the sky map two ways: the surface shader ambientenv with only its
# ambient-environment term (Ka 1, Kd 0, Ks 0), and the standard matte
# (Ka 0) lit by ambenvlight alone. Metric: RMS and largest difference over
# RGBA; tolerance RMS 0.01 (measured 0.005), max 0.25 (0.10: silhouette
# pixels, where the normal pass blends two surfaces' normals); the image
# must not be black (mean above 0.1). Then message passing: a surface
# reading the light's __ambOcclusion with lightsource() inside illuminance
# sees the occlusion map the light read, within RMS 0.01, max 0.1 of the
# surface reading the same map at the same NDC itself. With envIrradiance
# 1 the light gives the map's exact diffuse light: on slshade's grid,
# whose normal map faces -z, under the sky L = 1 + z, E/pi = 1/3 (the
# 30%-blurred lookup it replaces gives 0.10).
. tests/scripts/lib.inc
expect_checks 3
EX="$ROOT/examples/ambenv"
cd "$TMP" || exit 1
cp "$EX/sky.sl" .
cp "$SCENES/ambenv_passes.rib" ambenv.rib
cat > readocc.sl <<'EOF'
surface readocc() { float o = -1; illuminance(P) { lightsource("__ambOcclusion", o); } Ci = o; Oi = 1; }
EOF
cat > readref.sl <<'EOF'
surface readref(string map = "")
{
    point Pndc = transform("NDC", P);
    Ci = float texture(map, xcomp(Pndc), ycomp(Pndc), "width", 0);
    Oi = 1;
}
EOF
for s in sky readocc readref; do "$SLC" $s.sl 2>>err || fail "compile_$s" "$(cat err)"; done
"$ROOT/$BIN/slshade" -g 64 32 -o Ci sky.exr sky.slo
sed 's/^  Format 240 180 1/  Format 120 90 1/; s/"float samples" \[32\]/"float samples" [16]/; /+ambenv.png/d' \
    ambenv.rib > passes.rib
# frames 1 and 2 (the passes) with the normal as an output variable of the first
awk '/^FrameBegin 3/ { exit } { print }
     /Display "ao.exr"/ { print "  Display \"+aoN.exr\" \"openexr\" \"N\" \"string exrpixeltype\" \"float\"" }' passes.rib > scene.rib
# frame 3 without the key light, as the reference, the light's frame and the message frames
awk '/^FrameBegin 3/ { on = 1 } on' passes.rib |
    awk '/LightSource "distantlight"/ { getline; next } { print }' > beauty.rib
sed 's/"expandDynRange" \[2\]/"Kd" [0] "Ks" [0]/; s/ambenv.exr/ref.exr/' beauty.rib >> scene.rib
LIGHT='    LightSource "ambenvlight" 1 "normalMap" "aoN.exr" "envMap" "sky.exr" "environmentSpace" "envspace" "ambOcclMap" "ao.exr" "bentNormalMap" "bent.exr"'
for f in "lit matte \"Ka\" [0]" "occ readocc" "occref readref \"map\" \"ao.exr\""; do
    set -- $f
    img=$1 srf=$2; shift 2
    awk -v light="$LIGHT" -v srf="    Surface \"$srf\" $*" -v img="$img.exr" '
        /Surface "ambientenv"/ { print light; print srf; getline; next }
        { sub("ambenv.exr", img); print }' beauty.rib >> scene.rib
done
if "$RENDRIB" --searchpath "$TMP" scene.rib 2>err; then
    if "$IMGTOOL" diff lit.exr ref.exr --rms 0.01 --max 0.25 >out &&
            [ "$(stat lit.exr mean | awk '{ print ($1 > 0.1) }')" = 1 ]; then
        pass ambenvlight_matches_surface_form
    else fail ambenvlight_matches_surface_form "$(cat out)" "mean $(stat lit.exr mean)"; fi
    "$IMGTOOL" --name ambenvlight_message_passing diff occ.exr occref.exr --rms 0.01 --max 0.1
else fail ambenvlight_matches_surface_form "$(cat err)"; fail ambenvlight_message_passing; fi
cat > nz.sl <<'EOF'
surface nz() { Ci = color(0, 0, -1); Oi = 1; }
EOF
cat > linsky.sl <<'EOF'
surface linsky() { Ci = 1 + cos(PI * t); Oi = 1; }
EOF
"$SLC" nz.sl 2>>err && "$SLC" linsky.sl 2>>err && "$SLC" "$ROOT/shaders/ambenvlight.sl" "$ROOT/shaders/matte.sl" 2>>err
"$ROOT/$BIN/slshade" -g 4 2 -o Ci nz.exr nz.slo && "$ROOT/$BIN/slshade" -g 128 64 -o Ci lin.exr linsky.slo
v=$("$ROOT/$BIN/slshade" -g 4 2 -p Ci -light ambenvlight.slo -lparam envMap lin.exr -lparam envIrradiance 1 \
    -lparam normalMap nz.exr -param Ka 0 -param Kd 1 matte.slo 2>>err | awk '{ print $5 }' | sort -u | tr '\n' ' ')
ok=$(echo "$v" | awk '{ d = $1 - 1 / 3; print (NF == 1 && d < 1e-3 && d > -1e-3) ? 1 : 0 }')
[ "$ok" = 1 ] && pass ambenvlight_irradiance || fail ambenvlight_irradiance "E/pi $v, expected 1/3" "$(cat err)"
