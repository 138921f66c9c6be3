# Texture maps end to end: a map written by slshade's EXR writer (Ci =
# (s, t, 0) on a 16 x 8 grid, so texel (i, j) holds ((i+.5)/16, (j+.5)/8))
# is looked up by slshade and, as a lat-long map, by rendrib; rendrib loads
# the OIIO bridge for it, and a render that reads no texture never loads
# it. (Each process that loads OIIO pays ~0.4 s: few of them here.)
. tests/scripts/lib.inc
expect_checks 15
SLSHADE="$ROOT/$BIN/slshade"
cat > "$TMP/stgrad.sl" <<'EOF'
surface stgrad() { Ci = color(s, t, 0); }
EOF
cat > "$TMP/envlook.sl" <<'EOF'
surface envlook(string map = ""; vector dir = vector(0, 0, 1))
{
    float e = environment(map, vtransform("world", dir));
    Ci = e;
}
EOF
cat > "$TMP/plain.sl" <<'EOF'
surface plain() { Ci = 0.5; }
EOF
cat > "$TMP/texlook.sl" <<'EOF'
surface texlook(string map = ""; float chan = 0; float width = 1)
{
    Ci = texture(map[chan], s, t, "width", width);
}
EOF
cat > "$TMP/checker.sl" <<'EOF'
surface checker() { Ci = mod(floor(s * 16) + floor(t * 16), 2); }
EOF
cat > "$TMP/texplane.sl" <<'EOF'
surface texplane(string map = "") { Ci = texture(map); }
EOF
for s in stgrad envlook plain texlook checker texplane; do "$SLC" -o "$TMP/$s.slo" "$TMP/$s.sl" || fail "compile_$s"; done
"$SLSHADE" -g 16 8 -o Ci "$TMP/env.exr" "$TMP/stgrad.slo" >/dev/null

# The direction of texel (5, 2): longitude 2pi 5.5/16 - pi from +x (envmap.h), colatitude pi 2.5/8.
dir=$(awk 'BEGIN { pi = atan2(0, -1); p = 2 * pi * 5.5 / 16 - pi; t = pi * 2.5 / 8;
               printf "%.7f %.7f %.7f", sin(t) * cos(p), sin(t) * sin(p), cos(t) }')
near() { [ -n "$1" ] && awk -v a="$1" -v b="$2" 'BEGIN { d = a - b; exit !(d < 1e-3 && d > -1e-3) }'; }

"$SLSHADE" -param map "$TMP/nosuch.exr" "$TMP/envlook.slo" >"$TMP/out" 2>"$TMP/err"
[ $? -eq 0 ] && [ "$(grep -c "cannot read map '$TMP/nosuch.exr'" "$TMP/err")" = 1 ] &&
    grep -q "Ci = 0 0 0" "$TMP/out" && pass texture_slshade_missing_map ||
    fail texture_slshade_missing_map "$(cat "$TMP/out" "$TMP/err")"

# texture(map[chan], s, t) at the texel centres, point footprints: the
# map comes back exactly; channel 1 on gives (G, B, A) = (t, 0, 1).
if "$SLSHADE" -g 16 8 -param map "$TMP/env.exr" -param width 0 -o Ci "$TMP/back.exr" \
        "$TMP/texlook.slo" 2>"$TMP/err"; then
    "$IMGTOOL" diff "$TMP/back.exr" "$TMP/env.exr" --rms 1e-6 --max 1e-6 >"$TMP/out" &&
        pass texture_slshade_texel_centres || fail texture_slshade_texel_centres "$(cat "$TMP/out")"
else fail texture_slshade_texel_centres "$(cat "$TMP/err")"; fi
"$SLSHADE" -g 16 8 -param map "$TMP/env.exr" -param width 0 -param chan 1 -o Ci "$TMP/g.exr" \
    "$TMP/texlook.slo" 2>"$TMP/err"
[ "$("$IMGTOOL" pixel "$TMP/g.exr" 3 2)" = "0.3125 0 1 1" ] && pass texture_slshade_channel ||
    fail texture_slshade_channel "got $("$IMGTOOL" pixel "$TMP/g.exr" 3 2), want 0.3125 0 1 1"

# A channel past the map's last (env.exr has 4) gives the fill value, with
# one warning naming the map, instead of OpenImageIO's assertion.
if "$SLSHADE" -g 16 8 -param map "$TMP/env.exr" -param width 0 -param chan 4 -o Ci "$TMP/c4.exr" \
        "$TMP/texlook.slo" 2>"$TMP/err"; then
    px=$("$IMGTOOL" pixel "$TMP/c4.exr" 3 2)
    [ "$px" = "0 0 0 1" ] && [ "$(grep -c "env.exr': channel 4 asked, but the map's channels are 0..3" "$TMP/err")" = 1 ] &&
        pass texture_channel_past_last || fail texture_channel_past_last "pixel $px" "$(cat "$TMP/err")"
else fail texture_channel_past_last "exit $?: $(cat "$TMP/err")"; fi

# A map name that varies per point (a varying ?: between two maps): each
# point reads its own map, as the same shader with if/else around two
# calls does. Maps of 0.25 and 0.75 everywhere; u = 0, 1/3, 2/3, 1.
cat > "$TMP/flat.sl" <<'EOF2'
surface flat(float v = 0) { Ci = v; }
EOF2
cat > "$TMP/pick.sl" <<'EOF2'
surface pick(string a = ""; string b = "")
{
    string m = u > 0.5 ? b : a;
    Ci = texture(m, s, t);
}
EOF2
cat > "$TMP/pick2.sl" <<'EOF2'
surface pick2(string a = ""; string b = "")
{
    if (u > 0.5)
        Ci = texture(b, s, t);
    else
        Ci = texture(a, s, t);
}
EOF2
for f in flat pick pick2; do "$SLC" -o "$TMP/$f.slo" "$TMP/$f.sl" || fail "compile_$f"; done
"$SLSHADE" -g 4 4 -param v 0.25 -o Ci "$TMP/qa.exr" "$TMP/flat.slo" >/dev/null
"$SLSHADE" -g 4 4 -param v 0.75 -o Ci "$TMP/qb.exr" "$TMP/flat.slo" >/dev/null
if "$SLSHADE" -g 4 1 -param a "$TMP/qa.exr" -param b "$TMP/qb.exr" -o Ci "$TMP/pick.exr" "$TMP/pick.slo" 2>"$TMP/err" &&
   "$SLSHADE" -g 4 1 -param a "$TMP/qa.exr" -param b "$TMP/qb.exr" -o Ci "$TMP/pick2.exr" "$TMP/pick2.slo" 2>>"$TMP/err"; then
    row=$(for x in 0 1 2 3; do "$IMGTOOL" pixel "$TMP/pick.exr" $x 0 | cut -d' ' -f1; done | tr '\n' ' ')
    [ "$row" = "0.25 0.25 0.75 0.75 " ] && "$IMGTOOL" diff "$TMP/pick.exr" "$TMP/pick2.exr" --rms 0 --max 0 >/dev/null &&
        pass texture_varying_map_name || fail texture_varying_map_name "row $row" "$(cat "$TMP/err")"
else fail texture_varying_map_name "$(cat "$TMP/err")"; fi

# rendrib: the camera is turned; "dir", given in world space at the Surface
# call, reaches the shader in current space, and only the shader's
# vtransform back into world space (the lookup takes it as given) finds
# texel (5, 2).
cat > "$TMP/env.rib" <<RIB
Format 4 4 1
Display "envr.exr" "openexr" "rgb"
PixelFilter "box" 1 1
Rotate 90 0 0 1
Rotate 30 1 0 0
Translate 0 0 5
WorldBegin
  Surface "envlook" "string map" ["env.exr"] "vector dir" [$dir]
  Polygon "P" [-9 -9 0  9 -9 0  9 9 0  -9 9 0]
WorldEnd
RIB
sed -e 's/"envlook" "string map" \["env.exr"\] "vector dir" \[[^]]*\]/"plain"/' \
    -e 's/envr.exr/plain.exr/' "$TMP/env.rib" > "$TMP/plain.rib"
if (cd "$TMP" && LD_DEBUG=files "$RENDRIB" --searchpath "$TMP" env.rib 2>"$TMP/err"); then
    v=$("$IMGTOOL" pixel "$TMP/envr.exr" 1 1 | awk '{ print $1 }')
    near "$v" 0.34375 && pass texture_rendrib_world_space || fail texture_rendrib_world_space "got $v, want 0.34375"
    grep -q "file=.*liboiiobridge" "$TMP/err" && pass texture_rendrib_loads_bridge ||
        fail texture_rendrib_loads_bridge "the bridge was not loaded"
else fail texture_rendrib_world_space "render failed: $(tail -5 "$TMP/err")"; fi
if (cd "$TMP" && LD_DEBUG=files "$RENDRIB" --searchpath "$TMP" plain.rib 2>"$TMP/err"); then
    ! grep -q "liboiiobridge\|libOpenImageIO" "$TMP/err" && pass texture_exr_render_skips_bridge ||
        fail texture_exr_render_skips_bridge "an EXR render without textures loaded OIIO"
else fail texture_exr_render_skips_bridge "render failed: $(tail -5 "$TMP/err")"; fi

# A fine checker on a plane receding to the horizon: the image is the
# same on one thread and two (each thread has its own texture record).
"$SLSHADE" -g 64 64 -o Ci "$TMP/checker.exr" "$TMP/checker.slo" >/dev/null
cat > "$TMP/plane.rib" <<'RIB'
Format 32 24 1
PixelSamples 2 2
ShadingRate 1
Projection "perspective" "fov" [50]
Display "plane.exr" "openexr" "rgb"
WorldBegin
  Surface "texplane" "string map" ["checker.exr"]
  Polygon "P" [-40 -1 1  40 -1 1  40 -1 400  -40 -1 400] "st" [0 0  1 0  1 1  0 1]
WorldEnd
RIB
if (cd "$TMP" && "$RENDRIB" -t 1 --searchpath "$TMP" plane.rib 2>"$TMP/err" && mv plane.exr plane1.exr &&
    "$RENDRIB" -t 2 --searchpath "$TMP" plane.rib 2>>"$TMP/err"); then
    "$IMGTOOL" diff "$TMP/plane.exr" "$TMP/plane1.exr" --rms 0 --max 0 >"$TMP/out" &&
        pass texture_render_threads_agree || fail texture_render_threads_agree "$(cat "$TMP/out")"
    m=$(stat plane.exr mean_r 0 12 32 24)
    awk -v m="$m" 'BEGIN { exit !(m > 0.35 && m < 0.65) }' && pass texture_render_checker_mean ||
        fail texture_render_checker_mean "ground mean $m, want about 0.5"
else fail texture_render_threads_agree "render failed: $(tail -5 "$TMP/err")"; fi

# MakeTexture in RIB turns the checker picture into a MIP-mapped texture
# that reads back the same texels (black outside, as the picture read
# directly is; the wrap modes are tested below); a missing picture is a
# located error.
sed 's/^WorldBegin/MakeTexture "checker.exr" "checker.tx" "black" "black" "box" 1 1\nWorldBegin/;
     s/checker.exr"\]/checker.tx"]/; s/plane.exr/planetx.exr/' "$TMP/plane.rib" > "$TMP/planetx.rib"
if (cd "$TMP" && "$RENDRIB" --searchpath "$TMP" planetx.rib 2>"$TMP/err") && [ -f "$TMP/checker.tx" ]; then
    "$IMGTOOL" diff "$TMP/planetx.exr" "$TMP/plane.exr" --rms 0.01 --max 0.5 >"$TMP/out" &&
        pass rib_maketexture || fail rib_maketexture "$(cat "$TMP/out")"
else fail rib_maketexture "$(tail -5 "$TMP/err")"; fi
printf 'MakeTexture "nosuch.exr" "x.tx" "periodic" "periodic" "box" 1 1\n' > "$TMP/mk.rib"
(cd "$TMP" && "$RENDRIB" mk.rib 2>"$TMP/err")
grep -q "mk.rib:1: error: 'MakeTexture'.*nosuch.exr" "$TMP/err" && pass rib_maketexture_missing ||
    fail rib_maketexture_missing "$(cat "$TMP/err")"

# textureinfo's "type" as a string and "resolution" as a float[2]: the
# texture made above is a 64 x 64 "texture"; a missing file gives 0 and
# leaves the string.
cat > "$TMP/tinfo.sl" <<'SL'
surface tinfo(string map = "")
{
    string ty = "none", miss = "kept";
    float res[2] = {0, 0};
    float a = textureinfo(map, "type", ty), b = textureinfo("nosuch.tx", "type", miss);
    float r = textureinfo(map, "resolution", res);
    printf("%g %s %g %s %g %g %g\n", a, ty, b, miss, r, res[0], res[1]);
}
SL
"$SLC" -o "$TMP/tinfo.slo" "$TMP/tinfo.sl"
out=$(cd "$TMP" && "$SLSHADE" -param map checker.tx "$TMP/tinfo.slo" 2>"$TMP/err" | head -1)
[ "$out" = "1 texture 0 kept 1 64 64" ] && pass textureinfo_type_string || fail textureinfo_type_string "got: $out" "$(cat "$TMP/err")"

# MakeTexture's wrap modes reach the file (RISpec 7.1: periodic repeats,
# clamp holds the edge texel, black is 0 outside), and a name OIIO has no
# format for (prman's .tex) is written as TIFF. texture(map, 1.03125,
# 1.0625) reads texel (0, 0) periodic, the last texel clamped, 0 black.
cat > "$TMP/outside.sl" <<'EOF2'
surface outside(string map = "") { printf("%c\n", color texture(map, 1.03125, 1.0625)); }
EOF2
"$SLC" -o "$TMP/outside.slo" "$TMP/outside.sl"
"$SLSHADE" -g 16 8 -o Ci "$TMP/st.exr" "$TMP/stgrad.slo" >/dev/null
cat > "$TMP/wrap.rib" <<'RIB'
MakeTexture "st.exr" "p.tx" "periodic" "periodic" "box" 1 1
MakeTexture "st.exr" "c.tex" "clamp" "clamp" "box" 1 1
MakeTexture "st.exr" "b.tx" "black" "black" "box" 1 1
RIB
if (cd "$TMP" && "$RENDRIB" wrap.rib 2>"$TMP/err"); then
    got=$(cd "$TMP" && for m in p.tx c.tex b.tx; do "$SLSHADE" -g 1 1 -param map $m outside.slo | head -1; done | tr '\n' '|')
    [ "$got" = "0.03125 0.0625 0|0.96875 0.9375 0|0 0 0|" ] && pass maketexture_wrap_modes ||
        fail maketexture_wrap_modes "periodic|clamp|black gave: $got"
else fail maketexture_wrap_modes "$(cat "$TMP/err")"; fi

# A missing map warns once per call site, however many threads look it up
# (each thread's first lookup used to word OIIO's complaint differently).
cat > "$TMP/gone.sl" <<'EOF2'
surface gone() { Ci = texture("gone.tx", s, t); }
EOF2
"$SLC" -o "$TMP/gone.slo" "$TMP/gone.sl"
cat > "$TMP/gone.rib" <<'RIB'
Format 64 64 1
Option "limits" "bucketsize" [8 8]
Display "gone.exr" "openexr" "rgba"
Projection "perspective" "fov" [40]
Translate 0 0 3
WorldBegin
Option "searchpath" "shader" ["."]
Surface "gone"
Sphere 1 -1 1 360
WorldEnd
RIB
if (cd "$TMP" && "$RENDRIB" -t 2 gone.rib 2>"$TMP/err"); then
    [ "$(grep -c "gone.tx" "$TMP/err")" = 1 ] && grep -q "No such file" "$TMP/err" &&
        pass missing_map_warns_once_across_threads || fail missing_map_warns_once_across_threads "$(cat "$TMP/err")"
else fail missing_map_warns_once_across_threads "$(cat "$TMP/err")"; fi
