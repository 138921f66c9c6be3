# The listing's hard cases, rendered through rendrib.
. tests/scripts/lib.inc

# A flat unoccluded plane gets accessibility exactly 1: no self-hits.
if render flat_plane.rib; then
    mn=$(stat flat_plane.exr min); mx=$(stat flat_plane.exr max); nf=$(stat flat_plane.exr nonfinite)
    if [ "$mn" = 1 ] && [ "$mx" = 1 ] && [ "$nf" = 0 ]; then pass flat_plane_exactly_one
    else fail flat_plane_exactly_one "min $mn max $mx nonfinite $nf (want exactly 1)"; fi
else fail flat_plane_exactly_one "render failed: $(cat "$TMP/err")"; fi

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

# Every ray blocked: normalize(0) = 0, the bent pass stays finite.
if render all_blocked.rib; then
    nf=$(stat all_blocked.exr nonfinite); mx=$(stat all_blocked.exr max)
    if [ "$nf" = 0 ] && [ -n "$mx" ]; then pass all_blocked_finite
    else fail all_blocked_finite "nonfinite $nf max $mx"; fi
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
if render flat_plane.rib --stats && grep -Eq 'BVH triangles +[1-9]' "$TMP/err"; then
    pass bvh_built_for_tracing
else fail bvh_built_for_tracing "$(cat "$TMP/err")"; fi
