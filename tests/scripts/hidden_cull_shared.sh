# A piece hidden in its bucket is culled before it is diced even when other
# buckets' regions reach it too (render/reyes.c, cache_cull_piece): a
# sphere behind a wall that covers the frame, in 16-pixel buckets so that
# its pieces span several, dices no point (the frame's diced points are the
# wall's alone), and the image is the same bits as with culling off, on one
# thread or two. Grids other buckets cache from such a piece stop waiting
# for the bucket that culled it: the second scene puts a ball half in front
# of the wall, so its pieces are hidden in some buckets and cached for
# others, and must render as with culling off.
. tests/scripts/lib.inc
expect_checks 5
scene() {   # scene NAME CULL SPHERE BALL
    {
        cat <<RIB
Option "limits" "bucketsize" [16 16]
Option "render" "occlusioncull" [$2]
Format 64 48 1
PixelSamples 2 2
ShadingRate 1
Display "$1.exr" "openexr" "rgba" "string exrpixeltype" "float"
Projection "perspective" "fov" [40]
WorldBegin
  LightSource "distantlight" 1 "from" [0 1 -1] "to" [0 0 0]
  Surface "matte"
  Color [0.5 0.6 0.7]
  Polygon "P" [-4 -3 4  4 -3 4  4 3 4  -4 3 4]
RIB
        [ "$3" = 1 ] && printf '  Color [0.9 0.2 0.1]\n  AttributeBegin\n  Translate 0 0 9\n  Sphere 3 -3 3 360\n  AttributeEnd\n'
        [ "$4" = 1 ] && printf '  Color [0 1 0]\n  AttributeBegin\n  Translate 0.7 0.2 4\n  Sphere 0.8 -0.8 0.8 360\n  AttributeEnd\n'
        echo WorldEnd
    } >"$TMP/$1.rib"
}
diced() {   # diced NAME [ARGS]: the diced points of a render
    (cd "$TMP" && "$RENDRIB" --stats "$@" "$1.rib" 2>"$TMP/$1.err" >/dev/null)
    sed -n 's/^  diced points  *\([0-9]*\) .*/\1/p' "$TMP/$1.err"
}
scene wall 1 0 0
scene behind 1 1 0
scene behind_off 0 1 0
wall=$(diced wall -t 1)
behind=$(diced behind -t 1)
[ -n "$wall" ] && [ "$wall" -gt 0 ] && [ "$behind" = "$wall" ] && pass hidden_shared_piece_not_diced ||
    fail hidden_shared_piece_not_diced "diced points: the wall alone '$wall', with the sphere behind it '$behind'" "$(cat "$TMP/behind.err")"
diced behind_off -t 1 >/dev/null
cmp -s "$TMP/behind.exr" "$TMP/behind_off.exr" && pass hidden_shared_same_image ||
    fail hidden_shared_same_image "culling on and off give different images"
scene ball 1 1 1
scene ball_off 0 1 1
diced ball -t 1 >/dev/null
cp "$TMP/ball.exr" "$TMP/ball1.exr"
diced ball_off -t 1 >/dev/null
cmp -s "$TMP/ball1.exr" "$TMP/ball_off.exr" && pass hidden_shared_ball_same_image ||
    fail hidden_shared_ball_same_image "culling on and off give different images with the ball"
diced ball -t 2 >/dev/null
cmp -s "$TMP/ball1.exr" "$TMP/ball.exr" && pass hidden_shared_ball_2_threads ||
    fail hidden_shared_ball_2_threads "one thread and two give different images"
# the ball is seen: where it stands in front of the wall the image is green
r=$(stat ball1.exr mean_r 44 16 50 22) w=$(stat behind.exr mean_r 44 16 50 22)
awk -v r="$r" -v w="$w" 'BEGIN { exit !(r < 0.05 && w > 0.1) }' && pass hidden_shared_ball_seen ||
    fail hidden_shared_ball_seen "mean red over the ball '$r', the wall there '$w'"
