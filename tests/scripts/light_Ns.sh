# A light that reads Ns sees the surface's N through rendrib even when the
# surface shader itself never reads N: an ambient light whose colour is
# -zcomp(Ns) on a sphere facing the eye makes the centre pixel about 1
# (the pole's normal points at the eye, z -1 in camera space), not 0.
. tests/scripts/lib.inc
expect_checks 1
cat > "$TMP/amb.sl" <<'SL'
surface amb() { Ci = ambient(); Oi = 1; }
SL
cat > "$TMP/nslight.sl" <<'SL'
light nslight() { Cl = -zcomp(Ns); }
SL
(cd "$TMP" && "$SLC" amb.sl nslight.sl 2>"$TMP/err") || fail light_Ns_compile "$(cat "$TMP/err")"
cat > "$TMP/ns.rib" <<'RIB'
Format 16 16 1
PixelFilter "box" 1 1
Display "ns.exr" "openexr" "rgba" "string exrpixeltype" "float"
Projection "orthographic"
ScreenWindow -2 2 -2 2
Translate 0 0 5
WorldBegin
LightSource "nslight" 1
Surface "amb"
Sphere 1 -1 1 360
WorldEnd
RIB
if (cd "$TMP" && "$RENDRIB" --searchpath "$TMP" ns.rib 2>"$TMP/err"); then
    c=$("$IMGTOOL" pixel "$TMP/ns.exr" 8 8)
    echo "$c" | awk '{ exit !($1 > 0.95 && $1 <= 1.0001) }' && pass light_Ns_from_rendrib ||
        fail light_Ns_from_rendrib "pixel (8, 8) is $c, want about 1"
else fail light_Ns_from_rendrib "$(cat "$TMP/err")"; fi
