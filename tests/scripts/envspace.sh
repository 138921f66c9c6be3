# environment() indexes its map by the direction's components as given:
# a shader turns R into the space the map was made in itself, as PRMan's
# and BMRT's shaders do (vtransform("world", R); Advanced RenderMan's
# reflections.h, Tal Lancaster's TL_rglass). Six faces of one colour each
# make a cube map; under a camera turned 90 degrees about y (so current
# space is not world space), the world direction -z turned to world by
# the shader finds the -z face (cyan), and the current-space vector
# (0, 0, -1) passed as it stands finds it too; turned into world space
# (again) by the lookup, both would find +x (red). A lookup inside
# arithmetic with a float, added into a colour (`ev += environment(m, D) *
# w`, Ivan DeWolf's tooledsteel), reads the colour form: cyan, not the
# map's first channel in grey. shadow() still takes a point in current
# space.
. tests/scripts/lib.inc
expect_checks 4
cd "$TMP" || exit 1
cat > flat.sl <<'EOF'
surface flat(color c = 1) { Ci = c; Oi = 1; }
EOF
cat > envdir.sl <<'EOF'
surface envdir(string map = ""; float world = 1)
{
    vector d = vector "world" (0, 0, -1);
    if (world == 0)
        d = vector(0, 0, -1);
    else
        d = vtransform("world", d);
    Ci = color environment(map, d, "width", 0);
    Oi = 1;
}
EOF
cat > envsum.sl <<'EOF'
surface envsum(string map = "")
{
    color ev = 0;
    ev += environment(map, vtransform("world", vector "world" (0, 0, -1)), "width", 0) * 0.5;
    Ci = 2 * ev;
    Oi = 1;
}
EOF
"$SLC" flat.sl envdir.sl envsum.sl 2>err || fail envspace_compile "$(cat err)"
i=0
for c in "1 0 0" "0 1 0" "0 0 1" "1 1 0" "1 0 1" "0 1 1"; do
    i=$((i + 1))
    cat > face$i.rib <<EOF
Display "face$i.exr" "file" "rgb"
Format 8 8 1
Projection "orthographic"
WorldBegin
Translate 0 0 1
Surface "flat" "color c" [$c]
Patch "bilinear" "P" [-2 2 0 2 2 0 -2 -2 0 2 -2 0]
WorldEnd
EOF
    "$RENDRIB" face$i.rib 2>>err || fail envspace_faces "$(cat err)"
done
cat > look.rib <<'EOF'
MakeCubeFaceEnvironment "face1.exr" "face2.exr" "face3.exr" "face4.exr" "face5.exr" "face6.exr" "cube.tx" 90 "box" 1 1
FrameBegin 1
Display "world.exr" "file" "rgb"
Format 4 4 1
Projection "orthographic"
Rotate 90 0 1 0
WorldBegin
Surface "envdir" "string map" "cube.tx" "float world" 1
Sphere 10 -10 10 360
WorldEnd
FrameEnd
FrameBegin 2
Display "given.exr" "file" "rgb"
Format 4 4 1
Projection "orthographic"
Rotate 90 0 1 0
WorldBegin
Surface "envdir" "string map" "cube.tx" "float world" 0
Sphere 10 -10 10 360
WorldEnd
FrameEnd
FrameBegin 3
Display "sum.exr" "file" "rgb"
Format 4 4 1
Projection "orthographic"
Rotate 90 0 1 0
WorldBegin
Surface "envsum" "string map" "cube.tx"
Sphere 10 -10 10 360
WorldEnd
FrameEnd
EOF
"$RENDRIB" look.rib 2>>err || fail envspace_render "$(cat err)"
for f in world given sum; do
    px=$("$IMGTOOL" pixel "$f.exr" 2 2 | awk '{printf "%.2f %.2f %.2f", $1, $2, $3}')
    if [ "$px" = "0.00 1.00 1.00" ]; then pass "envspace_$f"
    else fail "envspace_$f" "the -z face is cyan (0 1 1); got $px" "$(cat err)"; fi
done
# shadow(): a point in current space, looked up in world space, where the
# light's matrices lead: the floor under a square blocker is dark right
# under it and lit beside it under the same turned camera
cat > shad.sl <<'EOF'
surface shad(string map = "") { Ci = 1 - shadow(map, P); Oi = 1; }
EOF
"$SLC" shad.sl 2>>err || fail envspace_compile_shadow "$(cat err)"
cat > shadow.rib <<'EOF'
FrameBegin 1
Display "depth.z" "zfile" "z"
Format 32 32 1
Projection "orthographic"
ScreenWindow -2 2 -2 2
Translate 0 0 5
Rotate -90 1 0 0
WorldBegin
Surface "flat"
Patch "bilinear" "P" [-0.5 1 0.5 0.5 1 0.5 -0.5 1 -0.5 0.5 1 -0.5]
WorldEnd
FrameEnd
MakeShadow "depth.z" "depth.shd"
FrameBegin 2
Display "lit.exr" "file" "rgb"
Format 32 32 1
Projection "orthographic"
ScreenWindow -2 2 -2 2
Translate 0 0 5
Rotate -90 1 0 0
Rotate 90 0 1 0
WorldBegin
Surface "shad" "string map" "depth.shd"
Patch "bilinear" "P" [-2 0 2 2 0 2 -2 0 -2 2 0 -2]
WorldEnd
FrameEnd
EOF
if "$RENDRIB" shadow.rib 2>>err; then
    under=$("$IMGTOOL" pixel lit.exr 16 16 | awk '{print $1}')
    beside=$("$IMGTOOL" pixel lit.exr 2 16 | awk '{print $1}')
    if awk -v u="$under" -v b="$beside" 'BEGIN { exit !(u < 0.1 && b > 0.9) }'; then pass envspace_shadow_point
    else fail envspace_shadow_point "under the blocker $under (want < 0.1), beside it $beside (want > 0.9)"; fi
else fail envspace_shadow_point "$(cat err)"; fi
