# Baked occlusion (section 5.4.4): shaders/bakeocclusion.sl (Listing 5.3's
# loop) bakes the accessibility and the bent-normal offset of a ground
# plane under a sphere with bake(file, s, t, value); bin/bake2tex makes
# each bake file a texture; texture() reads it back.
#
# Closed form: the plane y = 0 over [-3, 3]^2 (s along x, t from z = 3 to
# z = -3) under a sphere of radius 1 centred 1.5 above the origin; a point
# at distance d from the centre has accessibility 1 - r^2 h / d^3. The
# 32 x 32 texture read at its texel centres must meet "imgtool aosphere"'s
# bounds for 256 rays (every texel within 5 sigma of one shading point's
# Monte-Carlo deviation, the mean within 4 sigma of the mean; a texel
# averages about 2.6 shading points, so the per-texel bound is loose by
# that much). Gap filling: a smooth function baked at 9 x 9 points into a
# 64 x 64 texture comes back within RMS 0.01, max 0.03 (measured 0.005
# and 0.019, the largest at the border). A beauty pass of two instances
# in another scene reads the baked map and casts no ray.
. tests/scripts/lib.inc
expect_checks 17
SLSHADE="$ROOT/$BIN/slshade"
BAKE2TEX="$ROOT/$BIN/bake2tex"
cd "$TMP" || exit 1
cat > look.sl <<'EOF'
surface look(string map = ""; float chan = 0) { Ci = color texture(map[chan], s, t, "width", 0); }
EOF
cat > lookf.sl <<'EOF'
surface lookf(string map = "") { Ci = float texture(map, s, t, "width", 0); }
EOF
cat > bakefn.sl <<'EOF'
surface bakefn(string file = ""; float ds = 0)
{
    float f = 0.5 + 0.3 * sin(3 * s) * cos(2 * t);
    if (file != "")
        bake(file, s + ds, t, f);
    Ci = f;
}
EOF
cat > bakeboth.sl <<'EOF'
surface bakeboth(string file = "")
{
    bake(file, s, t, 1);
    bake(file, s, t, color(s, t, 0));
}
EOF
cat > baked.sl <<'EOF'
surface baked(string occlMap = "") { Ci = Cs * float texture(occlMap, s, t); Oi = 1; }
EOF
for s in look lookf bakefn bakeboth baked; do "$SLC" $s.sl 2>>err || fail "compile_$s" "$(cat err)"; done
cat > bake.rib <<'EOF'
Format 48 48 1
PixelSamples 1 1
PixelFilter "box" 1 1
ShadingRate 1
Projection "orthographic"
ScreenWindow -3 3 -3 3
Display "bakepass.exr" "openexr" "rgba"
Rotate -90 1 0 0
Translate 0 -10 0
WorldBegin
  Surface "bakeocclusion" "float samples" [256] "string occlFile" "occl.bake" "string bentFile" "bent.bake"
  Patch "bilinear" "P" [-3 0 3  3 0 3  -3 0 -3  3 0 -3]
  AttributeBegin
    Attribute "visibility" "camera" [0]
    Translate 0 1.5 0
    Sphere 1 -1 1 360
  AttributeEnd
WorldEnd
EOF
# the same view at 16 x 16 pixels, ShadingRate 4: 9 x 9 shading points
sed 's/^Format 48 48 1/Format 16 16 1/; s/ShadingRate 1/ShadingRate 4/; s/^  Surface .*/  Surface "bakefn" "string file" "fn.bake"/' \
    bake.rib > sparse.rib
cat > beauty.rib <<'EOF'
Format 64 32 1
PixelSamples 1 1
Display "beauty.exr" "openexr" "rgba"
Projection "perspective" "fov" [40]
Translate 0 0 16
Rotate -60 1 0 0
WorldBegin
  ObjectBegin 1
    Surface "baked" "string occlMap" "occl.tx"
    Patch "bilinear" "P" [-3 0 3  3 0 3  -3 0 -3  3 0 -3]
    Surface "matte"
    TransformBegin
      Translate 0 1.5 0
      Sphere 1 -1 1 360
    TransformEnd
  ObjectEnd
  AttributeBegin
    Translate -3.5 0 0
    ObjectInstance 1
  AttributeEnd
  AttributeBegin
    Translate 3.5 0 0
    Rotate 30 0 1 0
    ObjectInstance 1
  AttributeEnd
WorldEnd
EOF

if "$RENDRIB" -t 2 bake.rib 2>err && "$BAKE2TEX" --size 32 occl.bake occl.tx 2>>err &&
        "$SLSHADE" -g 32 32 -param map occl.tx -o Ci occl.exr lookf.slo 2>>err; then
    "$IMGTOOL" --name bake_occlusion_closed_form aosphere occl.exr 1 1.5 3 256
else fail bake_occlusion_closed_form "$(cat err)"; fi

# one thread or two, the same bake files, bit for bit
cp occl.bake occl2.bake && cp bent.bake bent2.bake
"$RENDRIB" -t 1 bake.rib 2>err && cmp -s occl.bake occl2.bake && cmp -s bent.bake bent2.bake &&
    pass bake_files_deterministic || fail bake_files_deterministic "$(cat err)"

# The bent-normal offset (object space, (offset + 1) / 2): beside the
# sphere it leans away from it (+x at x = 1.56, -z at z = -1.56), far
# away it is nearly 0.
if "$BAKE2TEX" bent.bake bent.tx 2>err && "$SLSHADE" -g 48 48 -param map bent.tx -o Ci bent.exr look.slo 2>>err; then
    east=$("$IMGTOOL" pixel bent.exr 36 24) south=$("$IMGTOOL" pixel bent.exr 24 36) far=$("$IMGTOOL" pixel bent.exr 2 2)
    echo "$east $south $far" | awk '{ ok = $1 > 0.54 && $2 < 0.5 && $7 < 0.46 && $6 < 0.5;
            for (k = 9; k <= 11; k++) ok = ok && $k > 0.48 && $k < 0.52; exit !ok }' &&
        pass bake_bent_normal || fail bake_bent_normal "east $east, south $south, far $far"
else fail bake_bent_normal "$(cat err)"; fi

# both files in one texture, occlusion in channel 0 and the offset in
# channels 1-3 (Listing 5.4's layout), each the same as made alone
if "$BAKE2TEX" --size 32 occl.bake bent.bake both.tx 2>err && "$BAKE2TEX" --size 32 bent.bake bent32.tx 2>>err &&
        "$SLSHADE" -g 32 32 -param map both.tx -o Ci both0.exr lookf.slo 2>>err &&
        "$SLSHADE" -g 32 32 -param map both.tx -param chan 1 -o Ci both1.exr look.slo 2>>err &&
        "$SLSHADE" -g 32 32 -param map bent32.tx -o Ci bent32.exr look.slo 2>>err &&
        "$IMGTOOL" diff both0.exr occl.exr --rms 1e-6 --max 1e-6 >out && "$IMGTOOL" diff both1.exr bent32.exr --rms 1e-6 --max 1e-6 >>out; then
    pass bake2tex_channels_side_by_side
else fail bake2tex_channels_side_by_side "$(cat err out)"; fi

if "$RENDRIB" sparse.rib 2>err && "$BAKE2TEX" --size 64 fn.bake fn.tx 2>>err &&
        "$SLSHADE" -g 64 64 -param map fn.tx -o Ci fn.exr lookf.slo 2>>err &&
        "$SLSHADE" -g 64 64 -o Ci fnref.exr bakefn.slo 2>>err; then
    if [ "$(head -n 1 fn.bake)" = "slbake 1 1 81" ]; then
        "$IMGTOOL" --name bake_fills_gaps diff fn.exr fnref.exr --rms 0.01 --max 0.03
    else fail bake_fills_gaps "not 81 samples: $(head -n 1 fn.bake)"; fi
else fail bake_fills_gaps "$(cat err)"; fi

# the beauty pass: two instances read the baked map, no ray is cast
if "$RENDRIB" --stats beauty.rib 2>err; then
    grep -q "rays cast  *0$" err && grep -q "BVH triangles *none" err && [ "$(stat beauty.exr nonfinite)" = 0 ] &&
        pass bake_instances_cast_no_rays || fail bake_instances_cast_no_rays "$(cat err)"
else fail bake_instances_cast_no_rays "$(cat err)"; fi

# slshade keeps no bake files: one warning, the shader runs on
"$SLSHADE" -g 4 4 -param file x.bake -o Ci x.exr bakefn.slo 2>err
[ $? = 0 ] && [ "$(grep -c "bake: the renderer keeps no bake files" err)" = 1 ] && [ ! -e x.bake ] &&
    pass bake_slshade_warns || fail bake_slshade_warns "$(cat err)"

# one file baked with a float and a color: a warning, the float kept
sed 's/^  Surface .*/  Surface "bakeboth" "string file" "both.bake"/' sparse.rib > both.rib
"$RENDRIB" both.rib 2>err
[ $? = 0 ] && grep -q "both.bake: baked with 1 channel and now 3" err && [ "$(head -n 1 both.bake)" = "slbake 1 1 81" ] &&
    pass bake_channel_mismatch || fail bake_channel_mismatch "$(cat err)"

# a bake file that cannot be written fails the render, naming it
sed 's/^  Surface .*/  Surface "bakefn" "string file" "nodir\/fn.bake"/' sparse.rib > nodir.rib
"$RENDRIB" nodir.rib 2>err
[ $? != 0 ] && grep -q "cannot write bake file 'nodir/fn.bake'" err &&
    pass bake_unwritable || fail bake_unwritable "$(cat err)"

bad() {
    name=$1 want=$2; shift 2
    "$BAKE2TEX" "$@" bad.tx 2>err
    rc=$?
    [ $rc = 1 ] && grep -q "$want" err && [ ! -e bad.tx ] && pass "$name" ||
        fail "$name" "exit $rc, want 1 and '$want'" "$(cat err)"
}
bad bake2tex_missing "nosuch.bake: No such file" nosuch.bake
echo "not a bake" > junk.bake
bad bake2tex_not_a_bake_file "junk.bake: not a bake file" junk.bake
head -c 100 occl.bake > short.bake
bad bake2tex_truncated "short.bake: truncated" short.bake
sed 's/"string file" "fn.bake"/"string file" "off.bake" "float ds" [2]/' sparse.rib > off.rib
"$RENDRIB" off.rib 2>err
bad bake2tex_no_samples_inside "off.bake: no samples inside" off.bake

# shaders/ambocclenv.sl, Listing 5.4 as printed, on the baked map (both.tx,
# read at (s, t)), the plane seen from above as in the bake pass. Under a
# white environment its colour is the occlusion: the closed form again
# (same bounds, 32 x 32 pixels). Under an environment (0.5 + 0.5 x, .5, .5)
# the red over green ratio shows the bent normal's x: above 1.1 east of the
# sphere, below 0.9 west, within 0.05 of 1 far away (measured 1.16, 0.82,
# 0.99). The listing's four-direction form agrees with its one-direction
# form within RMS 0.01, max 0.05 (measured 0.002, 0.023).
cat > white.sl <<'EOF'
surface white() { Ci = 1; }
EOF
cat > xramp.sl <<'EOF'
surface xramp()
{
    float phi = 2 * PI * s - PI, th = PI * t;
    Ci = color(0.5 + 0.5 * sin(th) * cos(phi), 0.5, 0.5);
}
EOF
"$SLC" white.sl && "$SLC" xramp.sl && "$SLSHADE" -g 8 4 -o Ci white.exr white.slo &&
    "$SLSHADE" -g 128 64 -o Ci xramp.exr xramp.slo
sed 's/^Format 48 48 1/Format 32 32 1/; s/^  Surface .*/  Surface "ambocclenv" "ambOcclMap" "both.tx" "ambOcclST" [1] "envMap" "white.exr" "blurAmount" [0]/; s/bakepass.exr/l54w.exr/' \
    bake.rib > l54w.rib
sed 's/white.exr/xramp.exr/; s/l54w.exr/l54.exr/; s/^Format 32 32 1/Format 48 48 1/' l54w.rib > l54.rib
sed 's/"blurAmount" \[0\]/"blurAmount" [0] "envCorners" [1]/; s/l54.exr/l54c.exr/' l54.rib > l54c.rib
if "$RENDRIB" l54w.rib 2>err; then
    "$IMGTOOL" --name listing54_baked_occlusion aosphere l54w.exr 1 1.5 3 256
else fail listing54_baked_occlusion "$(cat err)"; fi
if "$RENDRIB" l54.rib 2>err && "$RENDRIB" l54c.rib 2>>err; then
    east=$("$IMGTOOL" pixel l54.exr 36 24) west=$("$IMGTOOL" pixel l54.exr 12 24) far=$("$IMGTOOL" pixel l54.exr 2 2)
    echo "$east $west $far" | awk '{ e = $1 / $2; w = $5 / $6; f = $9 / $10; exit !(e > 1.1 && w < 0.9 && f > 0.95 && f < 1.05) }' &&
        pass listing54_bent_normal || fail listing54_bent_normal "east $east, west $west, far $far"
    "$IMGTOOL" --name listing54_four_direction_form diff l54c.exr l54.exr --rms 0.01 --max 0.05
else fail listing54_bent_normal "$(cat err)"; fail listing54_four_direction_form; fi

# examples/baked as make demo runs it, smaller: the beauty casts no ray and
# shows the model (not black, every pixel finite)
cp "$ROOT/examples/baked/bake.rib" "$ROOT/examples/baked/beauty.rib" "$ROOT/examples/ambenv/sky.sl" .
sed -i 's/^Format 128 128 1/Format 48 48 1/; s/"float samples" \[128\]/"float samples" [16]/' bake.rib
sed -i 's/^Format 320 200 1/Format 80 50 1/; /+baked.png/d' beauty.rib
if "$RENDRIB" bake.rib 2>err && "$BAKE2TEX" --size 32 occl.bake bent.bake tile_occl.tx 2>>err && "$SLC" sky.sl 2>>err &&
        "$SLSHADE" -g 64 32 -o Ci sky.exr sky.slo 2>>err && "$RENDRIB" --stats beauty.rib 2>err; then
    grep -q "rays cast  *0$" err && [ "$(stat baked.exr nonfinite)" = 0 ] &&
        [ "$(stat baked.exr mean | awk '{ print ($1 > 0.02) }')" = 1 ] &&
        pass bake_example || fail bake_example "$(cat err)" "mean $(stat baked.exr mean)"
else fail bake_example "$(cat err)"; fi
