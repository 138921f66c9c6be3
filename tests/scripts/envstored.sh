# Stored convolved tables (render/texture.h): MakeLatLongEnvironment,
# MakeCubeFaceEnvironment and mkenv write the map's irradiance table
# beside it (MAP.envconv; mkenv --glossy also its glossy levels), a render
# that looks the map up reads the table and convolves nothing (rendrib
# --stats counts both), and its pixels are the bits of the render that
# convolves the map at its first lookup. A map without the file, a file
# cut short, one damaged (a flipped bit), one that is no such file, one
# written on a machine of the other byte order (its head's numbers byte
# swapped: named as such, not as another version of the map) and one made
# for an earlier version of the map each give a warning naming the file
# (but the first), are convolved at the first lookup and give the
# same pixels, none of them NaN. "irradiance" 0 stores nothing and removes
# a stale file; a table that cannot be written is a warning, the map made.
. tests/scripts/lib.inc
expect_checks 15
RC="$ROOT/$BIN/reportcalc"
SLSHADE="$ROOT/$BIN/slshade"
MKENV="$ROOT/$BIN/mkenv"
cd "$TMP" || exit 1
cat > look.sl <<'SL'
surface look(string envMap = ""; float gl = 0)
{
    vector n = vtransform("world", N);
    if (gl > 0)
        Ci = color environment(envMap, n, "glossy", gl);
    else
        Ci = color environment(envMap, n, "irradiance", 1);
    Oi = 1;
}
SL
"$SLC" "$ROOT/tests/scenes/skies.sl" look.sl 2>err || fail compile "$(cat err)"
"$SLSHADE" -g 64 32 -param kind 3 -o Ci sky.exr skies.slo 2>>err
"$SLSHADE" -g 32 32 -param kind 2 -o Ci ball.exr skies.slo 2>>err
# render NAME MAP [GL]: a sphere looking MAP up into NAME.exr, --stats
# into NAME.err
render_map() {
    cat > "$1.rib" <<RIB
Display "$1.exr" "openexr" "rgba"
Format 24 16 1
Projection "perspective" "fov" [40]
Translate 0 0 4
WorldBegin
  Surface "look" "string envMap" ["$2"] "float gl" [${3:-0}]
  Sphere 1 -1 1 360
WorldEnd
RIB
    "$RENDRIB" --stats "$1.rib" 2>"$1.err"
}
# counts NAME: "convolved stored" of a render's --stats
counts() { awk '/^  environments/ { print $2, $8 }' "$1.err"; }
same() { [ "$("$RC" rmse "$1.exr" "$2.exr" 0 2)" = 0 ] && [ "$(stat "$1.exr" nonfinite)" = 0 ]; }
cat > make.rib <<'RIB'
MakeLatLongEnvironment "sky.exr" "sky.tx" "gaussian" 1 1
MakeLatLongEnvironment "sky.exr" "none.tx" "gaussian" 1 1 "irradiance" 0
RIB
"$RENDRIB" make.rib 2>>err
[ -s sky.tx.envconv ] && [ ! -e none.tx.envconv ] && pass stored_latlong ||
    fail stored_latlong "sky.tx.envconv or none.tx.envconv not as asked" "$(ls)" "$(cat err)"
render_map stored sky.tx
[ "$(counts stored)" = "0 1" ] && pass stored_read_not_convolved ||
    fail stored_read_not_convolved "convolved, stored: $(counts stored)" "$(cat stored.err)"
render_map fresh none.tx
[ "$(counts fresh)" = "1 0" ] && ! grep -q "warning:" fresh.err && pass stored_none_convolves ||
    fail stored_none_convolves "convolved, stored: $(counts fresh)" "$(cat fresh.err)"
same stored fresh && pass stored_same_bits || fail stored_same_bits "rmse $("$RC" rmse stored.exr fresh.exr 0 2)"
# damage: each case warns naming the file, convolves, and gives the same bits
cp sky.tx.envconv good
damaged() {
    render_map "$1" sky.tx
    if [ "$(counts "$1")" = "1 0" ] && grep -q "warning: sky.tx.envconv.*$2" "$1.err" && same "$1" fresh; then
        pass "stored_$1"
    else
        fail "stored_$1" "convolved, stored: $(counts "$1")" "$(cat "$1.err")"
    fi
}
head -c 50000 good > sky.tx.envconv
damaged truncated "cut short"
python3 -c "import sys; d = bytearray(open('good', 'rb').read()); d[40001] ^= 0x40; open('sky.tx.envconv', 'wb').write(d)"
damaged flipped "damaged"
printf 'not a table' > sky.tx.envconv
damaged junk "not a file of stored tables"
# the head (magic, table count, the map's two 64-bit signature words) as a
# machine of the other byte order writes it
python3 -c "
import struct, sys
d = bytearray(open('good', 'rb').read())
n, a, b = struct.unpack_from('=IQQ', d, 8)
struct.pack_into(('>' if sys.byteorder == 'little' else '<') + 'IQQ', d, 8, n, a, b)
open('sky.tx.envconv', 'wb').write(d)"
damaged swapped "written on a machine of the other byte order"
# the map remade from another picture, the old file put back
cp ball.exr sky.exr
cat > remake.rib <<'RIB'
MakeLatLongEnvironment "sky.exr" "sky.tx" "gaussian" 1 1
RIB
"$RENDRIB" remake.rib 2>>err && render_map remade sky.tx && cp good sky.tx.envconv
render_map stale sky.tx
[ "$(counts stale)" = "1 0" ] && grep -q "warning: sky.tx.envconv was made for another version" stale.err &&
    same stale remade && pass stored_stale ||
    fail stored_stale "convolved, stored: $(counts stale)" "$(cat stale.err)"
cat > clean.rib <<'RIB'
MakeLatLongEnvironment "sky.exr" "sky.tx" "gaussian" 1 1 "irradiance" [0]
RIB
"$RENDRIB" clean.rib 2>>err
[ ! -e sky.tx.envconv ] && pass stored_off_removes || fail stored_off_removes "sky.tx.envconv still there"
mkdir blocked.tx.envconv
cat > blocked.rib <<'RIB'
MakeLatLongEnvironment "sky.exr" "blocked.tx" "gaussian" 1 1
RIB
"$RENDRIB" blocked.rib 2>blocked.err && [ -s blocked.tx ] &&
    grep -q "warning: 'MakeLatLongEnvironment': blocked.tx.envconv: cannot be replaced" blocked.err &&
    pass stored_unwritable_warns || fail stored_unwritable_warns "$(cat blocked.err)"
# MakeCubeFaceEnvironment
for f in px nx py ny pz nz; do cp ball.exr c_$f.exr; done
cat > cube.rib <<'RIB'
MakeCubeFaceEnvironment "c_px.exr" "c_nx.exr" "c_py.exr" "c_ny.exr" "c_pz.exr" "c_nz.exr" "cube.tx" 90 "gaussian" 1 1
RIB
"$RENDRIB" cube.rib 2>>err && render_map cube cube.tx
[ -s cube.tx.envconv ] && [ "$(counts cube)" = "0 1" ] && pass stored_cube ||
    fail stored_cube "convolved, stored: $(counts cube)" "$(cat cube.err)" "$(cat err)"
# mkenv: irradiance by default; --glossy its glossy levels, read and the
# same bits as convolved
"$MKENV" --size 64 -o m.tx ball.exr 2>>err && render_map menv m.tx
[ "$(counts menv)" = "0 1" ] && pass stored_mkenv || fail stored_mkenv "convolved, stored: $(counts menv)" "$(cat menv.err)" "$(cat err)"
"$MKENV" --size 64 --glossy -o g.tx ball.exr 2>>err && render_map glossy g.tx 0.3
mv g.tx.envconv g.keep
render_map glossyfresh g.tx 0.3
[ "$(counts glossy)" = "0 2" ] && [ "$(counts glossyfresh)" = "2 0" ] && same glossy glossyfresh &&
    pass stored_mkenv_glossy ||
    fail stored_mkenv_glossy "convolved, stored: $(counts glossy) / $(counts glossyfresh)" "$(cat glossy.err)"
"$MKENV" --size 64 --no-irradiance -o n.tx ball.exr 2>>err
[ -e n.tx ] && [ ! -e n.tx.envconv ] && pass stored_mkenv_none || fail stored_mkenv_none "$(ls)" "$(cat err)"
