# Arbitrary output variables: a Display whose mode names a global ("N") or
# a surface shader's parameter ("color bent", an output) writes that
# variable of the nearest opaque surface, filtered like the colour; an
# unknown name is a warning and black. A comma list of variables writes
# them side by side in one image: up to four channels as R, G, B, A (the
# chapter's occlusion map: occlusion in channel 0, the bent normal in 1-3,
# read back by texture() through NDC), beyond that by their names.
. tests/scripts/lib.inc
expect_checks 5
cat > "$TMP/aovs.sl" <<'SL'
surface aovs(output varying color bent = 0; output varying float occ = 0;)
{
    bent = color(s, t, 0.5);
    occ = 1 - s;
    Ci = 1;
    Oi = 1;
}
SL
"$SLC" -o "$TMP/aovs.slo" "$TMP/aovs.sl"
cat > "$TMP/aov.rib" <<'RIB'
Format 16 16 1
PixelFilter "box" 1 1
Projection "orthographic"
ScreenWindow -1 1 -1 1
Display "beauty.exr" "openexr" "rgba" "string exrpixeltype" "float"
Display "+bent.exr" "openexr" "varying color bent" "string exrpixeltype" "float"
Display "+occ.exr" "openexr" "float occ" "string exrpixeltype" "float"
Display "+nrm.exr" "openexr" "N" "string exrpixeltype" "float"
Display "+none.exr" "openexr" "nosuch" "string exrpixeltype" "float"
Translate 0 0 5
WorldBegin
Surface "aovs"
Polygon "P" [-1 -1 0  1 -1 0  1 1 0  -1 1 0] "st" [0 1  1 1  1 0  0 0]
WorldEnd
RIB
if (cd "$TMP" && "$RENDRIB" --searchpath "$TMP" aov.rib 2>"$TMP/err"); then
    # pixel (12, 4) is centred at x = 0.5625, y = 0.4375: s = 0.78125, t = 0.28125
    b=$("$IMGTOOL" pixel "$TMP/bent.exr" 12 4); o=$("$IMGTOOL" pixel "$TMP/occ.exr" 12 4)
    n=$("$IMGTOOL" pixel "$TMP/nrm.exr" 12 4); z=$(stat none.exr max)
    # a float variable is one channel: occ's pixel prints one number
    ok=$(echo "$b $o $n" | awk '{ print (NF == 7 && ($1 - 0.78125)^2 < 4e-4 && ($2 - 0.28125)^2 < 4e-4 &&
        ($3 - 0.5)^2 < 1e-8 && ($4 - 0.21875)^2 < 4e-4 && $7^2 > 0.99) ? 1 : 0 }')
    [ "$ok" = 1 ] && [ "$z" = 0 ] && grep -q "output variable 'nosuch'" "$TMP/err" && pass aov_displays ||
        fail aov_displays "bent $b, occ $o, N $n, nosuch max $z" "$(cat "$TMP/err")"
else fail aov_displays "$(cat "$TMP/err")"; fi
# Grids shared between small buckets carry their AOVs: the same bits with
# 4-pixel buckets on 2 threads.
sed 's/^Format 16 16 1/Format 16 16 1\nOption "limits" "bucketsize" [4 4]/; s/"+bent.exr"/"+bent4.exr"/' "$TMP/aov.rib" > "$TMP/aov4.rib"
if (cd "$TMP" && "$RENDRIB" -t 2 --searchpath "$TMP" aov4.rib 2>/dev/null); then
    "$IMGTOOL" diff "$TMP/bent4.exr" "$TMP/bent.exr" --rms 0 --max 0 --name aov_shared_grids
else fail aov_shared_grids "render failed"; fi
# Side by side: "float occ,color bent" is one RGBA image, occ in R.
cat > "$TMP/readback.sl" <<'SL'
surface readback(string map = ""; output varying float occ = 0;)
{
    point p = transform("NDC", P);
    occ = float texture(map[0], xcomp(p), ycomp(p), "filter", "point");
    Ci = color texture(map[1], xcomp(p), ycomp(p), "filter", "point");
    Oi = 1;
}
SL
"$SLC" -o "$TMP/readback.slo" "$TMP/readback.sl"
sed 's/^Display "beauty.exr".*/Display "four.exr" "openexr" "float occ, color bent" "string exrpixeltype" "float"/; /^Display "+/d' \
    "$TMP/aov.rib" > "$TMP/four.rib"
sed 's/"aovs"/"readback" "map" "four.exr"/; s/^Display "beauty.exr".*/Display "back.exr" "openexr" "rgb" "string exrpixeltype" "float"\
Display "+backocc.exr" "openexr" "occ" "string exrpixeltype" "float"/; /^Display "+/d' \
    "$TMP/aov.rib" > "$TMP/back.rib"
if (cd "$TMP" && "$RENDRIB" --searchpath "$TMP" four.rib 2>"$TMP/err" &&
    "$RENDRIB" --searchpath "$TMP" back.rib 2>>"$TMP/err"); then
    f=$("$IMGTOOL" pixel "$TMP/four.exr" 12 4)
    ok=$(echo "$f" | awk '{ print (NF == 4 && ($1 - 0.21875)^2 < 4e-4 && ($2 - 0.78125)^2 < 4e-4 &&
        ($3 - 0.28125)^2 < 4e-4 && ($4 - 0.5)^2 < 1e-8) ? 1 : 0 }')
    [ "$ok" = 1 ] && pass aov_side_by_side || fail aov_side_by_side "occ,bent at (12, 4): $f"
    bk=$("$IMGTOOL" pixel "$TMP/back.exr" 12 4); bo=$("$IMGTOOL" pixel "$TMP/backocc.exr" 12 4)
    # channel 0 is occ = 1 - s and channels 1-3 bent = (s, t, 0.5) as written
    # (the read is filtered again, so near the written values, not equal)
    ok=$(echo "$f $bk $bo" | awk '{ print (NF == 8 && ($8 + $5 - 1)^2 < 1e-8 && ($7 - 0.5)^2 < 1e-8 &&
        ($5 - $2)^2 < 0.0025 && ($6 - $3)^2 < 0.0025 && ($8 - $1)^2 < 0.0025) ? 1 : 0 }')
    [ "$ok" = 1 ] && pass aov_side_by_side_read_back ||
        fail aov_side_by_side_read_back "written $f, read back by texture(): bent $bk, occ $bo"
else fail aov_side_by_side "$(cat "$TMP/err")"; fi
# Beyond four channels each keeps its name (an EXR only); more than eight
# cannot be one image.
sed 's/^Display "beauty.exr".*/Display "seven.exr" "openexr" "occ,bent,N" "string exrpixeltype" "float"/; /^Display "+/d' \
    "$TMP/aov.rib" > "$TMP/seven.rib"
sed 's/^Display "beauty.exr".*/Display "nine.exr" "openexr" "bent,N,P"/; /^Display "+/d' \
    "$TMP/aov.rib" > "$TMP/nine.rib"
(cd "$TMP" && "$RENDRIB" --searchpath "$TMP" seven.rib 2>"$TMP/err7")
(cd "$TMP" && "$RENDRIB" --searchpath "$TMP" nine.rib 2>"$TMP/err9"); rc9=$?
s7=$("$IMGTOOL" pixel "$TMP/seven.exr" 12 4 2>&1)
# read back in name order: N.B N.G N.R bent.B bent.G bent.R occ
ok=$(echo "$s7" | awk '{ print (NF == 7 && $1^2 > 0.99 && ($4 - 0.5)^2 < 1e-8 && ($5 - 0.28125)^2 < 4e-4 &&
    ($6 - 0.78125)^2 < 4e-4 && ($7 - 0.21875)^2 < 4e-4) ? 1 : 0 }')
[ "$ok" = 1 ] && [ "$rc9" != 0 ] && [ ! -e "$TMP/nine.exr" ] && grep -q 'nine.rib:5: error:.*9 channels' "$TMP/err9" &&
    pass aov_many_channels || fail aov_many_channels "seven: $s7 $(cat "$TMP/err7")" "nine: rc $rc9 $(cat "$TMP/err9")"
