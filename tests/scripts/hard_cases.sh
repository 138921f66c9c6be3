# The listing's hard cases, rendered through rendrib.
. tests/scripts/lib.inc
expect_checks 13

# A flat unoccluded plane gets accessibility exactly 1: no self-hits.
if render flat_plane.rib; then
    mn=$(stat flat_plane.exr min); mx=$(stat flat_plane.exr max); nf=$(stat flat_plane.exr nonfinite)
    if [ "$mn" = 1 ] && [ "$mx" = 1 ] && [ "$nf" = 0 ]; then pass flat_plane_exactly_one
    else fail flat_plane_exactly_one "min $mn max $mx nonfinite $nf (want exactly 1)"; fi
else fail flat_plane_exactly_one "render failed: $(cat "$TMP/err")"; fi

# A frame-filling plane at one sample a pixel through a one-pixel box: no
# pixel may miss its sample (one lying on its pixel's edge once made a hole).
if render pinhole_plane.rib; then
    mn=$(stat pinhole_plane.exr min); nf=$(stat pinhole_plane.exr nonfinite)
    if [ "$mn" = 1 ] && [ "$nf" = 0 ]; then pass box_one_sample_no_pinhole
    else fail box_one_sample_no_pinhole "min $mn nonfinite $nf (want every channel of every pixel 1)"; fi
else fail box_one_sample_no_pinhole "render failed: $(cat "$TMP/err")"; fi

# N parallel to up: rotate about a null axis returns Q, one warning naming
# the shader file and the line of the rotate call, no NaN.
line=$(grep -n 'rotate(NN,theta' shaders/occlusion.sl | cut -d: -f1)
if render null_axis.rib; then
    nw=$(grep -c 'warning' "$TMP/err")
    named=$(grep -c "occlusion.sl:$line: warning: .*rotate" "$TMP/err")
    nf=$(stat null_axis.exr nonfinite)
    if [ "$nw" = 1 ] && [ "$named" = 1 ] && [ "$nf" = 0 ]; then pass null_axis_one_warning
    else fail null_axis_one_warning "warnings $nw, naming occlusion.sl:$line $named, nonfinite $nf" "$(cat "$TMP/err")"; fi
else fail null_axis_one_warning "render failed: $(cat "$TMP/err")"; fi

# Every ray blocked: normalize(0) = 0, so the bent pass is (0 - N + 1) / 2
# with N facing the camera at the centre of the sphere: blue near 1, red
# and green near 0.5. The renderer would replace a NaN by 0 with a
# "non-finite" warning: there must be none.
if render all_blocked.rib; then
    nf=$(stat all_blocked.exr nonfinite); r=$(stat all_blocked.exr mean_r)
    g=$(stat all_blocked.exr mean_g); b=$(stat all_blocked.exr mean_b)
    ok=$(awk -v r="$r" -v g="$g" -v b="$b" 'BEGIN { print (r > 0.45 && r < 0.55 && g > 0.45 && g < 0.55 && b > 0.85) ? 1 : 0 }')
    if [ "$nf" = 0 ] && [ "$ok" = 1 ] && ! grep -q 'non-finite' "$TMP/err"; then pass all_blocked_finite
    else fail all_blocked_finite "nonfinite $nf, means $r $g $b (want ~0.5 0.5 >0.85)" "$(cat "$TMP/err")"; fi
else fail all_blocked_finite "render failed: $(cat "$TMP/err")"; fi

# Bent normals point away from the occluder (sphere at x = 0): red < 0.5 on
# its left (world x in [-2,-1]), > 0.5 on its right (x in [1,2]).
if render bent.rib; then
    left=$(stat bent.exr mean_r 12 9 18 15); right=$(stat bent.exr mean_r 30 9 36 15)
    ok=$(awk -v l="$left" -v r="$right" 'BEGIN { print (l < 0.47 && r > 0.53) ? 1 : 0 }')
    if [ "$ok" = 1 ]; then pass bent_normal_points_away
    else fail bent_normal_points_away "mean red left $left right $right"; fi
else fail bent_normal_points_away "render failed: $(cat "$TMP/err")"; fi

# Only what a scene needs: no BVH is built when no shader traces rays.
cat > "$TMP/matte.rib" <<'RIB'
Format 16 12 1
Display "matte.exr" "openexr" "rgb"
Translate 0 0 5
WorldBegin
Surface "matte"
Sphere 1 -1 1 360
WorldEnd
RIB
if (cd "$TMP" && "$RENDRIB" --stats matte.rib 2>"$TMP/err") &&
   grep -q 'BVH triangles *none' "$TMP/err" && grep -q 'rays cast *0$' "$TMP/err"; then
    pass no_bvh_without_tracing
else fail no_bvh_without_tracing "$(cat "$TMP/err")"; fi
# A light that can trace (the standard ones, for their shadows) builds the
# BVH only when it casts a ray: not with its shadows off, yes with them on.
for sh in '' raytrace; do
    cat > "$TMP/lit$sh.rib" <<RIB
Format 16 12 1
Display "lit$sh.exr" "openexr" "rgb"
Translate 0 0 5
WorldBegin
LightSource "pointlight" 1 "from" [0 0 -3] "intensity" [9] "shadowname" "$sh"
Surface "matte"
Sphere 1 -1 1 360
WorldEnd
RIB
done
if (cd "$TMP" && "$RENDRIB" --stats lit.rib 2>"$TMP/err") && grep -q 'BVH triangles *none' "$TMP/err" &&
   (cd "$TMP" && "$RENDRIB" --stats litraytrace.rib 2>"$TMP/err2") &&
   grep -Eq 'BVH triangles +[1-9]' "$TMP/err2" && grep -Eq 'rays cast +[1-9]' "$TMP/err2"; then
    pass bvh_only_when_a_light_traces
else fail bvh_only_when_a_light_traces "$(cat "$TMP/err" "$TMP/err2")"; fi
if render flat_plane.rib --stats && grep -Eq 'BVH triangles +[1-9]' "$TMP/err"; then
    pass bvh_built_for_tracing
else fail bvh_built_for_tracing "$(cat "$TMP/err")"; fi

# Scenes that once broke the dicer: a ground plane far larger than the view
# keeps its near half, a polygon at 1e30 and a sphere of radius 1e30 around
# the camera finish with a warning instead of crashing or hanging.  A hang
# is told by processor time (20 s), not by the clock, which a loaded machine
# stretches.
cat > "$TMP/huge_ground.rib" <<'RIB'
Format 64 48 1
Projection "perspective" "fov" [40]
Display "huge_ground.exr" "openexr" "rgb"
Rotate -10 1 0 0
Translate 0 -1 5
WorldBegin
LightSource "distantlight" 1 "from" [0 1 0] "to" [0 0 0]
Surface "matte"
Polygon "P" [-1e6 0 -1e6 -1e6 0 1e6 1e6 0 1e6 1e6 0 -1e6]
WorldEnd
RIB
if (cd "$TMP" && ulimit -t 20 && timeout 600 "$RENDRIB" huge_ground.rib 2>"$TMP/err"); then
    mn=$(stat huge_ground.exr min 0 36 64 48)
    awk -v m="$mn" 'BEGIN { exit !(m > 0.3) }' && pass huge_ground_plane_near_half ||
        fail huge_ground_plane_near_half "bottom rows min $mn (want the lit plane, > 0.3)"
else fail huge_ground_plane_near_half "render failed or hung: $(cat "$TMP/err")"; fi
cat > "$TMP/extreme.rib" <<'RIB'
Format 16 12 1
Display "extreme.exr" "openexr" "rgb"
Translate 0 0 5
WorldBegin
Surface "matte"
Polygon "P" [-1e30 -1e30 0 1e30 -1e30 0 1e30 1e30 0 -1e30 1e30 0]
Sphere 1e30 -1e30 1e30 360
WorldEnd
RIB
(cd "$TMP" && ulimit -t 20 && timeout 600 "$RENDRIB" extreme.rib 2>"$TMP/err")
rc=$?
if [ $rc -eq 0 ] && [ "$(stat extreme.exr nonfinite)" = 0 ]; then pass extreme_geometry_terminates
else fail extreme_geometry_terminates "status $rc" "$(tail -n 3 "$TMP/err")"; fi

# Listing 5.2, reflection occlusion: exactly 1 on an open plane; behind a
# sphere standing on it, the ground in front of the sphere (seen at the
# image centre's lower part) reflects the sphere and goes dark.
if render refl_open.rib; then
    mn=$(stat refl_open.exr min); mx=$(stat refl_open.exr max)
    [ "$mn" = 1 ] && [ "$mx" = 1 ] && pass reflection_occlusion_open_plane ||
        fail reflection_occlusion_open_plane "min $mn max $mx (want exactly 1)"
else fail reflection_occlusion_open_plane "render failed: $(cat "$TMP/err")"; fi
sed 's|WorldEnd|AttributeBegin Translate 0 1 0 Sphere 1 -1 1 360 AttributeEnd WorldEnd|; s|refl_open.exr|refl_sphere.exr|' \
    "$SCENES/refl_open.rib" > "$TMP/refl_sphere.rib"
if (cd "$TMP" && "$RENDRIB" refl_sphere.rib 2>"$TMP/err"); then
    far=$(stat refl_sphere.exr mean 0 0 4 4); near=$(stat refl_sphere.exr max 13 16 19 19)
    awk -v f="$far" -v n="$near" 'BEGIN { exit !(f > 0.99 && n < 0.2) }' && pass reflection_occlusion_sees_sphere ||
        fail reflection_occlusion_sees_sphere "open corner mean $far (want ~1), ground before the sphere max $near (want < 0.2)"
else fail reflection_occlusion_sees_sphere "render failed: $(cat "$TMP/err")"; fi
# A point light lying on the surface it lights (L = 0 there, 1/0 in the
# falloff) and a spot light with a zero cone: every pixel stays finite.
cat > "$TMP/lighton.rib" <<'RIB'
Format 16 12 1
Display "lighton.exr" "openexr" "rgb"
Projection "orthographic"
ScreenWindow -1 1 -1 1
Translate 0 0 5
WorldBegin
LightSource "pointlight" 1 "from" [0 0 0] "intensity" [1]
LightSource "spotlight" 2 "from" [0 0 -1] "to" [0 0 -1] "coneangle" [0] "conedeltaangle" [0]
Surface "plastic"
Polygon "P" [-2 -2 0  2 -2 0  2 2 0  -2 2 0]
WorldEnd
RIB
if (cd "$TMP" && "$RENDRIB" lighton.rib 2>"$TMP/err") && [ "$(stat lighton.exr nonfinite)" = 0 ] &&
   ! grep -q "non-finite" "$TMP/err"; then pass light_on_surface_finite
else fail light_on_surface_finite "$(cat "$TMP/err")"; fi
