# rendrib --stats splits the shading time: trace (ray queries) and
# texture (texture(), environment() and shadow() lookups) are parts of
# shade. A scene that reads a map spends some of its shading time in
# texture, never more than all of it; one that reads none spends none.
. tests/scripts/lib.inc
expect_checks 2
cd "$TMP" || exit 1
cat > lookup.sl <<'SL'
surface lookup(string map = "") { Ci = 0; if (map != "") Ci = color texture(map, s, t, "blur", 0.1); Oi = 1; }
SL
"$SLC" lookup.sl 2>err || fail compile_lookup "$(cat err)"
"$ROOT/$BIN/slshade" -g 32 32 -o s map.exr lookup.slo 2>>err
for m in map.exr ""; do
    cat <<RIB
FrameBegin 1
Format 64 64 1
Display "m$m.exr" "openexr" "rgba"
Projection "perspective" "fov" [40]
Translate 0 0 3
WorldBegin
Surface "lookup" "map" "$m"
Polygon "P" [-1 -1 0  1 -1 0  1 1 0  -1 1 0]
WorldEnd
FrameEnd
RIB
done > scene.rib
if "$RENDRIB" --stats --searchpath "$TMP" scene.rib 2>err; then
    sed -n 's/.* shade \([0-9.]*\) .* texture \([0-9.]*\) .*/\1 \2/p' err > times
    ok=$(awk 'NR == 1 { print ($2 > 0 && $2 <= $1) ? 1 : 0 }' times)
    [ "$ok" = 1 ] && pass stats_texture_time || fail stats_texture_time "shade, texture: $(cat times)"
    ok=$(awk 'NR == 2 { print ($2 == 0) ? 1 : 0 }' times)
    [ "$ok" = 1 ] && pass stats_no_texture_no_time || fail stats_no_texture_no_time "shade, texture: $(cat times)"
else fail stats_texture_time "$(cat err)"; fail stats_no_texture_no_time; fi
