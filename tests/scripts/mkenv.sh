# bin/mkenv, a chrome-sphere image to a lat-long environment map, by round
# trip: a mirror sphere is rendered (orthographic, the camera looking along
# world +x with +z up, mkenv's default view) inside a known smooth
# environment, unwrapped by mkenv, and the map looked up by environment()
# along the directions of a 64 x 32 lat-long grid is compared with the
# environment's own values there. Metric: RMS and largest difference over
# RGB, values in 0..1.6, every direction more than 60 degrees from the
# direction the sphere hides (+x, whose neighbourhood squeezes into the
# sphere's rim) counted and the rest zero in both; tolerance RMS 0.01, max
# 0.05 (measured 0.003 and 0.02; a camera tilted by 3 degrees gives 0.015
# and 0.054, a wrong handedness 0.6). Then the same for cube faces made
# into a map by MakeCubeFaceEnvironment, bracketed exposures merged,
# Listing 5.1's expansion against the listing computed in a shader, and
# bad input.
. tests/scripts/lib.inc
expect_checks 12
SLSHADE="$ROOT/$BIN/slshade"
MKENV="$ROOT/$BIN/mkenv"
cd "$TMP" || exit 1
cat > envsrc.sl <<'EOF'
/* the environment of direction (s, t) of a lat-long grid; 0 within the
 * angle of +x whose cosine is hidecos */
surface envsrc(float hidecos = 2)
{
    float phi = 2 * PI * s - PI, th = PI * t;
    float x = sin(th) * cos(phi), y = sin(th) * sin(phi), z = cos(th);
    Ci = color(1 + x, 1 + y, 1 + z) * (0.75 + 0.25 * (3 * x * x * y - y * y * y));
    if (x > hidecos)
        Ci = 0;
}
EOF
cat > envback.sl <<'EOF'
/* a map looked up along the directions envsrc computes */
surface envback(string map = ""; float hidecos = 2; float width = 1)
{
    float phi = 2 * PI * s - PI, th = PI * t;
    vector d = vector(sin(th) * cos(phi), sin(th) * sin(phi), cos(th));
    Ci = color environment(map, d, "width", width);
    if (xcomp(d) > hidecos)
        Ci = 0;
}
EOF
cat > mirror.sl <<'EOF'
surface mirror(string map = "")
{
    Ci = color environment(map, vtransform("world", reflect(normalize(I), normalize(N))));
    Oi = 1;
}
EOF
cat > expose.sl <<'EOF'
/* an exposure of k times an image, clipped at 1 as a camera does */
surface expose(string map = ""; float k = 1)
{
    Ci = min(color texture(map, s, t, "width", 0) * k, color(1));
}
EOF
cat > expand.sl <<'EOF'
/* Listing 5.1 on a map's texels (the mix held at 1 past lum 1, as mkenv does) */
surface expand(string map = ""; float expandDynRange = 4; float dynRangeStartLum = 0.5;
               float dynRangeExponent = 2)
{
    float phi = 2 * PI * s - PI, th = PI * t;
    vector d = vector(sin(th) * cos(phi), sin(th) * sin(phi), cos(th));
    color Cenv = color environment(map, d, "width", 0);
    float lum = 0.3*comp(Cenv,0)+0.59*comp(Cenv,1)+0.11*comp(Cenv,2);
    if (lum > dynRangeStartLum) {
        lum = (lum - dynRangeStartLum)/(1.0 - dynRangeStartLum);
        float dynMix = min(pow(lum,dynRangeExponent), 1);
        Cenv = mix(Cenv, Cenv*expandDynRange, dynMix);
    }
    Ci = Cenv;
}
EOF
cat > sphere.rib <<'EOF'
Format 128 128 1
PixelSamples 2 2
PixelFilter "box" 1 1
Display "sphere.exr" "file" "rgba"
Projection "orthographic"
ScreenWindow -1 1 -1 1
Translate 0 0 5
# world x is the camera's z (the view), world y its x, world z its y
ConcatTransform [0 0 1 0  1 0 0 0  0 1 0 0  0 0 0 1]
WorldBegin
  Surface "mirror" "string map" "env.exr"
  Sphere 1 -1 1 360
WorldEnd
EOF
cat > cube.rib <<'EOF'
MakeCubeFaceEnvironment "c_px.exr" "c_nx.exr" "c_py.exr" "c_ny.exr" "c_pz.exr" "c_nz.exr" "cube.tx" 90 "gaussian" 1 1
WorldBegin
WorldEnd
EOF
for s in envsrc envback mirror expose expand; do "$SLC" $s.sl 2>>err || fail "compile_$s" "$(cat err)"; done
"$SLSHADE" -g 256 128 -o Ci env.exr envsrc.slo &&
    "$SLSHADE" -g 64 32 -param hidecos 0.5 -o Ci ref.exr envsrc.slo &&
    "$RENDRIB" sphere.rib 2>>err || fail mkenv_setup "$(cat err)"

# lookup MAP OUT [NU NV]: envback over the grid with the hidden cone zeroed
lookup() { "$SLSHADE" -g "${3:-64}" "${4:-32}" -param hidecos 0.5 -param map "$1" -o Ci "$2" envback.slo; }

if "$MKENV" -o back.tx --size 128 --cube c_ sphere.exr 2>err && lookup back.tx back.exr; then
    "$IMGTOOL" --name mkenv_round_trip diff back.exr ref.exr --rms 0.01 --max 0.05
else fail mkenv_round_trip "$(cat err)"; fi
# the metric sees orientation: the camera turned upside down is far off
if "$MKENV" -o flip.tx --size 128 --up 0 0 -1 sphere.exr 2>err && lookup flip.tx flip.exr &&
        ! "$IMGTOOL" diff flip.exr ref.exr --rms 0.1 --max 0.5 >out; then
    pass mkenv_orientation_matters
else fail mkenv_orientation_matters "$(cat err out)"; fi
if "$RENDRIB" cube.rib 2>err && lookup cube.tx cube.exr; then
    "$IMGTOOL" --name mkenv_cube_faces diff cube.exr ref.exr --rms 0.01 --max 0.05
else fail mkenv_cube_faces "$(cat err)"; fi

# Brackets of 1/4, 1 and 4 times the sphere (values to 1.6, clipped at 1)
# merge back to the sphere itself: same map, to float rounding; the 4x
# exposure alone (clipped) is far off.
for k in 0.25 1 4; do "$SLSHADE" -g 128 128 -param map sphere.exr -param k $k -o Ci b$k.exr expose.slo; done
if "$MKENV" -o merged.tx --size 128 b0.25.exr:1/4 b1.exr b4.exr:4 2>err &&
        "$MKENV" -o clipped.tx --size 128 b4.exr:4 2>>err &&
        lookup merged.tx merged.exr && lookup clipped.tx clipped.exr; then
    "$IMGTOOL" --name mkenv_brackets_merge diff merged.exr back.exr --rms 1e-5 --max 1e-5
    ! "$IMGTOOL" diff clipped.exr back.exr --rms 0.1 --max 0.5 >out &&
        pass mkenv_one_clipped_bracket_differs || fail mkenv_one_clipped_bracket_differs "$(cat out)"
else fail mkenv_brackets_merge "$(cat err)"; fail mkenv_one_clipped_bracket_differs; fi

# --expand 4 --start 0.5 --exponent 2 against Listing 5.1 applied in a
# shader to the unexpanded map, at the map's texel centres (no filtering)
if "$MKENV" -o ex.tx --size 128 --expand 4 --start 0.5 --exponent 2 sphere.exr 2>err &&
        "$SLSHADE" -g 128 64 -param map ex.tx -param width 0 -o Ci ex.exr envback.slo &&
        "$SLSHADE" -g 128 64 -param map back.tx -o Ci exref.exr expand.slo; then
    "$IMGTOOL" --name mkenv_expand_listing_5_1 diff ex.exr exref.exr --rms 1e-4 --max 1e-4
else fail mkenv_expand_listing_5_1 "$(cat err)"; fi

# bad input: exit 1 and a message naming the file, no output written
"$SLSHADE" -g 64 32 -o Ci rect.exr envsrc.slo
"$SLSHADE" -g 64 64 -o Ci small.exr envsrc.slo
echo junk > junk.exr
bad() {
    name=$1 want=$2; shift 2
    "$MKENV" -o bad.tx "$@" 2>err
    rc=$?
    [ $rc = 1 ] && grep -q "$want" err && [ ! -e bad.tx ] && pass "$name" ||
        fail "$name" "exit $rc, want 1 and '$want'" "$(cat err)"
}
bad mkenv_missing_file "nosuch.exr: No such file" nosuch.exr
bad mkenv_not_square "rect.exr: 64x32 is not square" rect.exr
bad mkenv_bracket_sizes "small.exr: 64x64, but sphere.exr is 128x128" sphere.exr small.exr:2
bad mkenv_not_an_image "junk.exr: " junk.exr
bad mkenv_bad_time "sphere.exr:abc: the exposure time" sphere.exr:abc
bad mkenv_view_along_up "view must be a direction not parallel" --view 0 0 2 sphere.exr
