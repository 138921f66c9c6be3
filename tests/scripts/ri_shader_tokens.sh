# The C API types a parameter that only the shader declares (no
# RiDeclare, no inline type) as the RIB reader does, from the shader's
# .slo along the shader search path: a program passes bare tokens to
# RiSurface, RiDisplacement, RiAtmosphere, RiImager, RiLightSource and
# RiAreaLightSource (floats, colors, a point, a float[2], a string), the
# shaders found through Option "searchpath"; tsurf's "color Ka" beats the
# standard "float Ka". Rendered in process, the image equals rendrib's of
# the same scene written by hand with the same bare tokens, byte for byte;
# written as RIB (the tokens then declared inline, "color tint"), the file
# renders to the same bytes again.
. tests/scripts/lib.inc
expect_checks 5
LIBRI=${LIBRI:-lib/libri.a}
LIBRI_LIBS=${LIBRI_LIBS:--lOpenEXRCore-3_1 -lpng16 -ltiff -lz -lmicrohttpd -lm -lpthread -ldl}
mkdir "$TMP/shaders" "$TMP/api" "$TMP/rib" "$TMP/back" "$TMP/w"
cat >"$TMP/shaders/tsurf.sl" <<'SL'
surface tsurf(color tint = 1; float gain = 1; string mode = "lit"; float w[2] = {0, 0};
              color Ka = 0)
{
    normal Nf = faceforward(normalize(N), I);
    color c = tint * gain * diffuse(Nf);
    if (mode == "flat")
        c = tint;
    Ci = Os * (c + Ka + w[0] * s + w[1] * t);
    Oi = Os;
}
SL
cat >"$TMP/shaders/tdisp.sl" <<'SL'
displacement tdisp(float lift = 0)
{
    P += lift * normalize(N);
    N = calculatenormal(P);
}
SL
cat >"$TMP/shaders/tfog.sl" <<'SL'
volume tfog(float reach = 10; color haze = 0)
{
    float d = 1 - exp(-length(I) / reach);
    Ci = mix(Ci, haze, d);
    Oi = mix(Oi, color(1, 1, 1), d);
}
SL
cat >"$TMP/shaders/tunder.sl" <<'SL'
imager tunder(color under = 0)
{
    Ci += (1 - alpha) * under;
    Oi = 1;
}
SL
cat >"$TMP/shaders/tlight.sl" <<'SL'
light tlight(float power = 1; point origin = point "shader" (0, 0, 0))
{
    illuminate(origin)
        Cl = power / (L . L);
}
SL
cat >"$TMP/shaders/tarea.sl" <<'SL'
light tarea(float glow = 1)
{
    illuminate(P, N, PI / 2)
        Cl = glow / (1 + L . L);
}
SL
for s in "$TMP"/shaders/*.sl; do
    "$SLC" -o "${s%.sl}.slo" "$s" || echo "  slc $s failed"
done

cat >"$TMP/tokens.rib" <<'RIB'
Option "searchpath" "shader" "../shaders:@"
Format 32 24 1
PixelSamples 2 2
Display "tokens.exr" "openexr" "rgba" "string exrpixeltype" "float"
Imager "tunder" "under" [0.1 0.2 0.3]
Projection "perspective" "fov" [40]
Translate 0 0 4
WorldBegin
  LightSource "tlight" 1 "power" [6] "origin" [1 2 -2]
  AttributeBegin
    Translate 0 1.5 0
    Rotate 90 1 0 0
    AreaLightSource "tarea" 2 "glow" [3]
    Disk 0 0.3 360
  AttributeEnd
  Atmosphere "tfog" "reach" [8] "haze" [0.2 0.3 0.4]
  Attribute "displacementbound" "sphere" [0.2]
  Displacement "tdisp" "lift" [0.15]
  Surface "tsurf" "tint" [1 0.8 0.6] "gain" [0.9] "w" [0.2 0.1] "Ka" [0.05 0.02 0]
  Sphere 1 -1 1 360
  Surface "tsurf" "mode" "flat" "tint" [0.5 0.5 0.5]
  Translate 0 0 2
  Polygon "P" [-3 -1 0  3 -1 0  3 -1.2 -3  -3 -1.2 -3]
WorldEnd
RIB

cat >"$TMP/tokens.c" <<'C'
/* tokens.rib's scene through the C API: tokens.c [FILE.rib] */
#include <ri.h>

int main(int argc, char **argv)
{
    RtString path = "../shaders:@", flat = "flat";
    RtFloat fov = 40, power = 6, glow = 3, reach = 8, lift = 0.15f, gain = 0.9f;
    RtFloat bound = 0.2f, w[2] = {0.2f, 0.1f};
    RtColor under = {0.1f, 0.2f, 0.3f}, haze = {0.2f, 0.3f, 0.4f}, tint = {1, 0.8f, 0.6f},
            grey = {0.5f, 0.5f, 0.5f};
    RtPoint origin = {1, 2, -2};
    RtPoint quad[4] = {{-3, -1, 0}, {3, -1, 0}, {3, -1.2f, -3}, {-3, -1.2f, -3}};
    RtString pixeltype = "float";
    RtColor ka = {0.05f, 0.02f, 0};
    RtToken tokens[4] = {"tint", "gain", "w", "Ka"};
    RtPointer parms[4] = {tint, &gain, w, ka};

    RiBegin(argc > 1 ? argv[1] : RI_NULL);
    RiOption("searchpath", "shader", &path, RI_NULL);
    RiFormat(32, 24, 1);
    RiPixelSamples(2, 2);
    RiDisplay("tokens.exr", "openexr", RI_RGBA, "string exrpixeltype", &pixeltype, RI_NULL);
    RiImager("tunder", "under", under, RI_NULL);
    RiProjection(RI_PERSPECTIVE, RI_FOV, &fov, RI_NULL);
    RiTranslate(0, 0, 4);
    RiWorldBegin();
    RiLightSource("tlight", "power", &power, "origin", origin, RI_NULL);
    RiAttributeBegin();
    RiTranslate(0, 1.5f, 0);
    RiRotate(90, 1, 0, 0);
    RiAreaLightSource("tarea", "glow", &glow, RI_NULL);
    RiDisk(0, 0.3f, 360, RI_NULL);
    RiAttributeEnd();
    RiAtmosphere("tfog", "reach", &reach, "haze", haze, RI_NULL);
    RiAttribute("displacementbound", "float sphere", &bound, RI_NULL);
    RiDisplacement("tdisp", "lift", &lift, RI_NULL);
    RiSurfaceV("tsurf", 4, tokens, parms);
    RiSphere(1, -1, 1, 360, RI_NULL);
    RiSurface("tsurf", "mode", &flat, "tint", grey, RI_NULL);
    RiTranslate(0, 0, 2);
    RiPolygon(4, RI_P, quad, RI_NULL);
    RiWorldEnd();
    RiEnd();
    return RiLastError != RIE_NOERROR;
}
C
# shellcheck disable=SC2086
if "${CC:-cc}" $SAN -std=c11 -Wall -Wextra -Werror "$TMP/tokens.c" -I"$ROOT/include" \
        "$ROOT/$LIBRI" $LIBRI_LIBS -o "$TMP/tokens" 2>"$TMP/cc.err"; then
    pass ri_tokens_program_builds
else
    fail ri_tokens_program_builds "$(cat "$TMP/cc.err")"
fi
same() {  # NAME A B: files A and B have the same bytes
    if [ -s "$2" ] && cmp -s "$2" "$3"; then pass "$1"; else fail "$1" "$2 and $3 differ"; fi
}
(cd "$TMP/rib" && "$RENDRIB" ../tokens.rib 2>"$TMP/rib.err") || echo "  tokens.rib: $(cat "$TMP/rib.err")"
(cd "$TMP/api" && "$TMP/tokens" 2>"$TMP/api.err"); api_rc=$?
if [ "$api_rc" = 0 ] && [ ! -s "$TMP/api.err" ] && ! grep -q 'error\|warning' "$TMP/rib.err"; then
    same ri_shader_tokens_render_as_rib "$TMP/api/tokens.exr" "$TMP/rib/tokens.exr"
else
    fail ri_shader_tokens_render_as_rib "exit $api_rc: $(cat "$TMP/api.err" "$TMP/rib.err")"
fi
(cd "$TMP/w" && "$TMP/tokens" ../x.rib 2>"$TMP/w.err"); w_rc=$?
for d in under tint gain 'float\[2\] w' mode reach haze lift power origin glow Ka; do
    case $d in under|tint|haze|Ka) t=color ;; mode) t=string ;; origin) t=point ;; *) t=float ;; esac
    case $d in float*) pat="\"$d\"" ;; *) pat="\"$t $d\"" ;; esac
    grep -q "$pat" "$TMP/x.rib" 2>/dev/null || echo "  x.rib lacks $pat"
done >"$TMP/decl.err"
if [ "$w_rc" = 0 ] && [ ! -s "$TMP/w.err" ] && [ ! -s "$TMP/decl.err" ]; then
    pass ri_written_tokens_declared_inline
else
    fail ri_written_tokens_declared_inline "exit $w_rc: $(cat "$TMP/w.err" "$TMP/decl.err")"
fi
(cd "$TMP/back" && "$RENDRIB" ../x.rib 2>"$TMP/back.err") || echo "  x.rib: $(cat "$TMP/back.err")"
same ri_written_tokens_render_same "$TMP/back/tokens.exr" "$TMP/api/tokens.exr"
# the values reached the shaders: the imager's "under" fills the corner
# exactly, and "tint" (1 0.8 0.6) outweighs the blue haze on the sphere
bg=$("$IMGTOOL" pixel "$TMP/api/tokens.exr" 0 0)
c=$("$IMGTOOL" pixel "$TMP/api/tokens.exr" 16 12)
if [ "$bg" = "0.1 0.2 0.3 1" ] && echo "$c" | awk '{ exit !($1 > $2 && $2 > $3) }'; then
    pass ri_tokens_reach_shaders
else
    fail ri_tokens_reach_shaders "corner $bg (want 0.1 0.2 0.3 1), sphere centre $c (want r > g > b)"
fi
