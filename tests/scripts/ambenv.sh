# The chapter's Ambient Environment workflow end to end (examples/ambenv at
# half size): one occlusion pass of Listing 5.3's loop writing occlusion
# and bent normal as the four channels of one image, then Listing 5.4 as
# printed (shaders/ambocclenv.sl) reading it back through NDC and lighting
# from a blurred sky lookup along the bent normal. Under the sphere, where
# the passes found the floor occluded, it must be much darker than the
# open floor; the open floor takes the sky's blue. The pass holds there
# an occlusion well below the open floor's and an offset bent away from
# the sphere (the point lies in front of it, towards the camera, and the
# floor's object space is the world's: the offset leans along -z, channel
# 3), and the beauty reads it: with
# ambOcclDensity 0 (no occlusion mixed in) that point is brighter.
. tests/scripts/lib.inc
expect_checks 4
EX="$ROOT/examples/ambenv"
cp "$EX/sky.sl" "$TMP/"
sed 's/^  Format 240 180 1/  Format 120 90 1/; s/"float samples" \[32\]/"float samples" [16]/; /+ambenv.png/d' \
    "$EX/ambenv.rib" > "$TMP/ambenv.rib"
if (cd "$TMP" && "$SLC" sky.sl && "$ROOT/$BIN/slshade" -g 64 32 -o Ci sky.exr sky.slo &&
    "$RENDRIB" ambenv.rib 2>"$TMP/err"); then
    under=$("$IMGTOOL" pixel "$TMP/ambenv.exr" 37 59)
    open=$("$IMGTOOL" pixel "$TMP/ambenv.exr" 100 85)
    ok=$(printf '%s\n%s\n' "$under" "$open" | awk 'NR == 1 { u = $1 + $2 + $3 } NR == 2 { o = $1 + $2 + $3; b = $3 > $1 }
        END { print (u < 0.75 * o && b) ? 1 : 0 }')
    [ "$ok" = 1 ] && pass ambient_environment_passes ||
        fail ambient_environment_passes "under the sphere $under, open floor $open"
    [ "$(stat ambenv.exr nonfinite)" = 0 ] && pass ambient_environment_finite ||
        fail ambient_environment_finite "non-finite pixels"
    po=$("$IMGTOOL" pixel "$TMP/occl.exr" 37 59); pf=$("$IMGTOOL" pixel "$TMP/occl.exr" 100 85)
    ok=$(printf '%s\n%s\n' "$po" "$pf" | awk 'NR == 1 { o = $1; bz = 2 * $4 - 1 } NR == 2 { f = $1; fz = 2 * $4 - 1 }
        END { print (NF == 4 && o < 0.6 * f && f > 0.85 && bz < -0.2 && fz^2 < 0.01) ? 1 : 0 }')
    [ "$ok" = 1 ] && pass ambient_environment_four_channel_pass ||
        fail ambient_environment_four_channel_pass "occl,bent under the sphere $po, open floor $pf"
    sed 's/"ambOcclMap" "occl.exr"/"ambOcclMap" "occl.exr" "ambOcclDensity" [0]/; s/"ambenv.exr"/"nodensity.exr"/' \
        "$TMP/ambenv.rib" | awk '/^FrameBegin 2/ { on = 1 } on' > "$TMP/nodensity.rib"
    (cd "$TMP" && "$RENDRIB" nodensity.rib 2>>"$TMP/err")
    nd=$("$IMGTOOL" pixel "$TMP/nodensity.exr" 37 59)
    ok=$(printf '%s\n%s\n' "$under" "$nd" | awk 'NR == 1 { u = $1 + $2 + $3 } NR == 2 { n = $1 + $2 + $3 }
        END { print (n > 1.3 * u) ? 1 : 0 }')
    [ "$ok" = 1 ] && pass ambient_environment_reads_occlusion ||
        fail ambient_environment_reads_occlusion "under the sphere $under, without the occlusion $nd"
else fail ambient_environment_passes "$(cat "$TMP/err")"; fi
