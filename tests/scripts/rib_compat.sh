# RIB written for PRMan and BMRT, as rendrib maps it: BMRT's ray-traced
# shadows ("light" "shadows" "on") and "render" "casts_shadows"; a shader
# source beside the scene that would lose to a standard shader of its
# name; a texture file OpenImageIO cannot read (PRMan's txmake writes
# such files) named with its remedy.
. tests/scripts/lib.inc
expect_checks 16
# A plane lit by a point light at (-2, 0, -2) past a sphere at the origin:
# the sphere's shadow falls at x = 1 on the plane (pixel 12, 8), beside it.
# LIGHT names the light shader (pointlight unless set).
shadow_scene() {
    cat <<RIB
Format 16 16 1
PixelSamples 1 1
PixelFilter "box" 1 1
Projection "orthographic"
ScreenWindow -2 2 -2 2
Display "$1" "openexr" "rgba" "string exrpixeltype" "float"
Translate 0 0 5
WorldBegin
$2
LightSource "${LIGHT:-pointlight}" 1 "from" [-2 0 -2] "intensity" 10
Surface "matte"
AttributeBegin
$3
Sphere 0.5 -0.5 0.5 360
AttributeEnd
Polygon "P" [-3 -3 1  3 -3 1  3 3 1  -3 3 1]
WorldEnd
RIB
}
shadow_scene off.exr "" "" > "$TMP/off.rib"
shadow_scene on.exr 'Attribute "light" "shadows" ["on"]' "" > "$TMP/on.rib"
shadow_scene none.exr 'Attribute "light" "string shadows" "on"' 'Attribute "render" "casts_shadows" ["none"]' > "$TMP/none.rib"
ok=1
for s in off on none; do (cd "$TMP" && "$RENDRIB" $s.rib 2>"$TMP/err_$s") || ok=0; done
if [ $ok = 1 ]; then
    off=$("$IMGTOOL" pixel "$TMP/off.exr" 12 8 | cut -d' ' -f1)
    on=$("$IMGTOOL" pixel "$TMP/on.exr" 12 8 | cut -d' ' -f1)
    none=$("$IMGTOOL" pixel "$TMP/none.exr" 12 8 | cut -d' ' -f1)
    awk -v a="$off" -v b="$on" 'BEGIN { exit !(a > 0.05 && b < 0.1 * a) }' && ! grep -q warning "$TMP/err_on" &&
        pass bmrt_light_shadows_on || fail bmrt_light_shadows_on "lit $off, shadowed $on" "$(cat "$TMP/err_on")"
    [ "$none" = "$off" ] && ! grep -q warning "$TMP/err_none" &&
        pass bmrt_casts_shadows_none || fail bmrt_casts_shadows_none "$none, want $off" "$(cat "$TMP/err_none")"
else fail bmrt_light_shadows_on "$(cat "$TMP"/err_*)"; fail bmrt_casts_shadows_none "render failed"; fi

# A light shader that traces no shadows itself (no "shadowname", as BMRT's
# own lights): with "shadows" "on" the renderer shadows its light, as BMRT
# does, and without it the plane is lit
printf 'light bare(float intensity = 1; point from = point "shader" (0, 0, 0);)\n{ illuminate(from) Cl = intensity / (L . L); }\n' > "$TMP/bare.sl"
(cd "$TMP" && "$SLC" bare.sl) || fail bmrt_shadows_without_shadowname "compile"
LIGHT=bare shadow_scene bare_off.exr "" "" > "$TMP/bare_off.rib"
LIGHT=bare shadow_scene bare_on.exr 'Attribute "light" "shadows" ["on"]' "" > "$TMP/bare_on.rib"
if (cd "$TMP" && "$RENDRIB" bare_off.rib 2>"$TMP/err" && "$RENDRIB" bare_on.rib 2>>"$TMP/err"); then
    off=$("$IMGTOOL" pixel "$TMP/bare_off.exr" 12 8 | cut -d' ' -f1)
    on=$("$IMGTOOL" pixel "$TMP/bare_on.exr" 12 8 | cut -d' ' -f1)
    beside=$("$IMGTOOL" pixel "$TMP/bare_on.exr" 12 2 | cut -d' ' -f1)
    awk -v a="$off" -v b="$on" -v c="$beside" 'BEGIN { exit !(a > 0.05 && b < 0.1 * a && c > 0.05) }' &&
        ! grep -q warning "$TMP/err" &&
        pass bmrt_shadows_without_shadowname || fail bmrt_shadows_without_shadowname "lit $off, shadowed $on, beside $beside" "$(cat "$TMP/err")"
else fail bmrt_shadows_without_shadowname "$(cat "$TMP/err")"; fi

# plastic.sl beside the scene, not compiled: the standard plastic is used,
# and a warning names both files; an uncompiled shader of a new name is
# named as such
mkdir -p "$TMP/scn"
printf 'surface plastic() { Ci = color(1, 0, 1); }\n' > "$TMP/scn/plastic.sl"
printf 'surface mine() { Ci = 1; }\n' > "$TMP/scn/mine.sl"
printf 'WorldBegin\nSurface "plastic"\nSurface "mine"\nWorldEnd\n' > "$TMP/scn/s.rib"
(cd "$TMP" && "$RENDRIB" scn/s.rib 2>"$TMP/err")
grep -q "scn/s.rib:2: warning: shader 'plastic' is '.*/plastic.slo', but 'scn/plastic.sl' beside the scene is not compiled" "$TMP/err" &&
    grep -q "scn/s.rib:3: warning: shader 'mine' is not compiled: 'scn/mine.sl' has no 'mine.slo'" "$TMP/err" &&
    pass uncompiled_shader_beside_scene || fail uncompiled_shader_beside_scene "$(cat "$TMP/err")"
# a plastic.sl that defines another shader (RCPlastic, as the RenderMan
# Companion's) is no source of "plastic": nothing warns
mkdir -p "$TMP/rc"
printf '/* plastic */\nsurface\nRCPlastic(float Ks = .5) { Ci = 1; }\n' > "$TMP/rc/plastic.sl"
printf 'WorldBegin\nSurface "plastic"\nWorldEnd\n' > "$TMP/rc/s.rib"
(cd "$TMP" && "$RENDRIB" rc/s.rib 2>"$TMP/err")
! grep -q "'plastic'" "$TMP/err" && pass source_of_another_shader_beside_scene ||
    fail source_of_another_shader_beside_scene "$(cat "$TMP/err")"
(cd "$TMP/scn" && "$SLC" plastic.sl && "$RENDRIB" s.rib 2>"$TMP/err")
! grep -q "'plastic'" "$TMP/err" && pass compiled_shader_beside_scene || fail compiled_shader_beside_scene "$(cat "$TMP/err")"
# the .slo found on the path was compiled (elsewhere) from that very .sl:
# it is the scene's shader, and nothing warns
rm -f "$TMP/scn/plastic.slo"
mkdir -p "$TMP/pool"
(cd "$TMP/pool" && "$SLC" "$TMP/scn/plastic.sl")
(cd "$TMP" && "$RENDRIB" --searchpath "$TMP/pool" scn/s.rib 2>"$TMP/err")
! grep -q "shader 'plastic'" "$TMP/err" && pass shader_compiled_elsewhere_from_the_scenes_source ||
    fail shader_compiled_elsewhere_from_the_scenes_source "$(cat "$TMP/err")"

# A file that is no image OIIO knows, as PRMan's txmake .tex files are
printf 'surface tex(string map = "") { Ci = texture(map, s, t); }\n' > "$TMP/tex.sl"
"$SLC" -o "$TMP/tex.slo" "$TMP/tex.sl"
printf '\200\002\376\355prman texture\000\000\000\001' > "$TMP/brick.tex"
"$ROOT/$BIN/slshade" -param map "$TMP/brick.tex" "$TMP/tex.slo" >/dev/null 2>"$TMP/err"
[ "$(grep -c "'$TMP/brick.tex' cannot be read by OpenImageIO (a texture made by PRMan's txmake?): make it from its source image with MakeTexture or maketx" "$TMP/err")" = 1 ] &&
    pass txmake_texture_named_with_remedy || fail txmake_texture_named_with_remedy "$(cat "$TMP/err")"

# TIFF "compression" values reach the file (OIIO's TIFF codes: lzw 5,
# packbits 32773, deflate = zip 8, none 1); an unknown one warns
printf 'Format 4 4 1\nWorldBegin\nSphere 1 -1 1 360\nWorldEnd\n' > "$TMP/cbody.rib"
: > "$TMP/cerr"
for c in lzw:5 packbits:32773 deflate:8 zip:8 none:1; do
    name=${c%%:*}; code=${c#*:}
    { echo "Display \"c_$name.tif\" \"tiff\" \"rgb\" \"compression\" \"$name\""; cat "$TMP/cbody.rib"; } > "$TMP/c.rib"
    (cd "$TMP" && "$RENDRIB" c.rib 2>>"$TMP/cerr")
    got=$(iinfo -v "$TMP/c_$name.tif" 2>&1 | awk '/tiff:Compression:/ { print $2 }')
    [ "$got" = "$code" ] || echo "$name: tiff:Compression '$got', want $code" >> "$TMP/cbad"
done
{ echo 'Display "c_x.tif" "tiff" "rgb" "compression" "jpeg2000"'; cat "$TMP/cbody.rib"; } > "$TMP/c.rib"
(cd "$TMP" && "$RENDRIB" c.rib 2>"$TMP/err") && [ -f "$TMP/c_x.tif" ] &&
    grep -q "c.rib:1: warning: unknown compression 'jpeg2000'" "$TMP/err" || echo "jpeg2000: $(cat "$TMP/err")" >> "$TMP/cbad"
[ ! -s "$TMP/cbad" ] && ! grep -q warning "$TMP/cerr" && pass tiff_compression ||
    fail tiff_compression "$(cat "$TMP/cbad" "$TMP/cerr" 2>/dev/null)"

# A "zfile" display named shad.map writes a depth TIFF with the view's
# matrices; MakeShadow turns it into a map, and shadow() reads either: the
# plane behind the sphere (pixel 8, 8) is in shadow, its edge (1, 8) lit.
cat > "$TMP/depth.rib" <<'RIB'
Format 32 32 1
PixelSamples 1 1
PixelFilter "box" 1 1
Display "shad.map" "zfile" "z"
Projection "perspective" "fov" 60
Translate 0 0 4
WorldBegin
Sphere 0.5 -0.5 0.5 360
Polygon "P" [-3 -3 1  3 -3 1  3 3 1  -3 3 1]
WorldEnd
MakeShadow "shad.map" "shad.tex"
RIB
(cd "$TMP" && "$RENDRIB" depth.rib 2>"$TMP/err") || fail zfile_depth_map "$(cat "$TMP/err")"
: > "$TMP/zbad"
for m in shad.tex shad.map; do
    cat > "$TMP/beauty.rib" <<RIB
Format 16 16 1
PixelSamples 1 1
PixelFilter "box" 1 1
Projection "perspective" "fov" 60
Display "b_$m.exr" "openexr" "rgba" "string exrpixeltype" "float"
Translate 0 0 4
WorldBegin
LightSource "spotlight" 1 "from" [0 0 -4] "to" [0 0 0] "coneangle" 1 "intensity" 16 "shadowname" "$m"
Surface "matte"
Polygon "P" [-3 -3 1  3 -3 1  3 3 1  -3 3 1]
WorldEnd
RIB
    if (cd "$TMP" && "$RENDRIB" beauty.rib 2>"$TMP/err"); then
        in=$("$IMGTOOL" pixel "$TMP/b_$m.exr" 8 8 | cut -d' ' -f1)
        out=$("$IMGTOOL" pixel "$TMP/b_$m.exr" 1 8 | cut -d' ' -f1)
        awk -v a="$in" -v b="$out" 'BEGIN { exit !(b > 0.2 && a < 0.1 * b) }' ||
            echo "$m: shadowed $in, lit $out" >> "$TMP/zbad"
        grep -q warning "$TMP/err" && cat "$TMP/err" >> "$TMP/zbad"
    else cat "$TMP/err" >> "$TMP/zbad"; fi
done
iinfo -v "$TMP/shad.map" 2>&1 | grep -q "float tiff" && iinfo -v "$TMP/shad.map" | grep -q "worldtoscreen" ||
    echo "shad.map: $(iinfo -v "$TMP/shad.map" 2>&1)" >> "$TMP/zbad"
[ ! -s "$TMP/zbad" ] && pass zfile_depth_map || fail zfile_depth_map "$(cat "$TMP/zbad")"
printf 'Display "s.z" "shadow" "rgba"\nWorldBegin\nSphere 1 -1 1 360\nWorldEnd\n' > "$TMP/sh.rib"
(cd "$TMP" && "$RENDRIB" sh.rib 2>"$TMP/err") && iinfo "$TMP/s.z" 2>&1 | grep -q "1 channel, float tiff" &&
    grep -q "sh.rib:1: warning: a 'shadow' display writes depth: mode 'rgba' is taken as \"z\"" "$TMP/err" &&
    pass shadow_display_writes_depth || fail shadow_display_writes_depth "$(cat "$TMP/err")"

# MakeCubeFaceEnvironment: six faces of a sky whose colour is its world
# direction (d / 2 + 0.5), each rendered by the camera RISpec turns for
# it, become one lat-long map; environment() then gives each direction's
# colour back (axes and two slanted directions; the map's filtering blurs
# the smooth sky a little).
cat > "$TMP/dircol.sl" <<'SL'
surface dircol() { vector d = normalize(vector transform("world", P)); Ci = color(xcomp(d), ycomp(d), zcomp(d)) * 0.5 + 0.5; }
SL
cat > "$TMP/envdir.sl" <<'SL'
surface envdir(string map = ""; vector dir = vector(0, 0, 1)) { Ci = color environment(map, dir); }
SL
(cd "$TMP" && "$SLC" dircol.sl && "$SLC" envdir.sl) || fail cube_face_environment "compile"
: > "$TMP/cubeerr"
for f in "px:Rotate -90 0 1 0" "nx:Rotate 90 0 1 0" "py:Rotate 90 1 0 0" "ny:Rotate -90 1 0 0" "pz:" "nz:Rotate 180 0 1 0"; do
    cat > "$TMP/face.rib" <<RIB
Format 32 32 1
PixelSamples 1 1
PixelFilter "box" 1 1
Projection "perspective" "fov" 90
Display "${f%%:*}.exr" "openexr" "rgb" "string exrpixeltype" "float"
${f#*:}
WorldBegin
Surface "dircol"
Sphere 10 -10 10 360
WorldEnd
RIB
    (cd "$TMP" && "$RENDRIB" face.rib 2>>"$TMP/cubeerr") || echo "face ${f%%:*} failed" >> "$TMP/cubeerr"
done
dirs="1 0 0|-1 0 0|0 1 0|0 -1 0|0 0 1|0 0 -1|1 1 1|-1 0.5 -0.3"
{ cat <<'RIB'
MakeCubeFaceEnvironment "px.exr" "nx.exr" "py.exr" "ny.exr" "pz.exr" "nz.exr" "sky.env" 90 "gaussian" 2 2
Format 8 1 1
PixelSamples 1 1
PixelFilter "box" 1 1
Projection "orthographic"
ScreenWindow 0 8 -0.5 0.5
Display "dirs.exr" "openexr" "rgb" "string exrpixeltype" "float"
Translate 0 0 1
WorldBegin
RIB
  echo "$dirs" | tr '|' '\n' | awk '{ printf "Surface \"envdir\" \"map\" \"sky.env\" \"vector dir\" [%s]\n", $0;
      printf "Polygon \"P\" [%d 1 0  %d 1 0  %d -1 0  %d -1 0]\n", NR - 1, NR, NR, NR - 1 }'
  echo WorldEnd; } > "$TMP/cube.rib"
if (cd "$TMP" && "$RENDRIB" cube.rib 2>>"$TMP/cubeerr"); then
    awk -v dirs="$dirs" 'BEGIN { n = split(dirs, D, "|");
                 for (i = 1; i <= n; i++) { split(D[i], v, " "); l = sqrt(v[1]^2 + v[2]^2 + v[3]^2);
                     printf "%d %g %g %g\n", i - 1, v[1]/l/2 + .5, v[2]/l/2 + .5, v[3]/l/2 + .5 } }' |
    while read x r g b; do
        p=$("$IMGTOOL" pixel "$TMP/dirs.exr" "$x" 0)
        echo "$p" | awk -v r="$r" -v g="$g" -v b="$b" '{ d = ($1-r)^2 + ($2-g)^2 + ($3-b)^2; exit !(d < 0.03^2) }' ||
            echo "direction $x: got $p, want $r $g $b" >> "$TMP/cubeerr"
    done
fi
! grep -q "warning\|error\|want\|failed" "$TMP/cubeerr" && pass cube_face_environment || fail cube_face_environment "$(cat "$TMP/cubeerr")"

# TextureCoordinates 1 0 0 0 1 1 0 1 mirrors s across a bilinear patch and
# across a whole bicubic patch mesh; t is unchanged (within the jitter of
# one sample a pixel, 1/16 of the range).
printf 'surface stcol() { Ci = color(s, t, 0); }\n' > "$TMP/stcol.sl"
(cd "$TMP" && "$SLC" stcol.sl) || fail texture_coordinates "compile"
cat > "$TMP/tc.rib" <<'RIB'
Format 16 8 1
PixelSamples 1 1
PixelFilter "box" 1 1
Projection "orthographic"
ScreenWindow -2 2 -1 1
Display "tc.exr" "openexr" "rgb" "string exrpixeltype" "float"
Translate 0 0 5
WorldBegin
Surface "stcol"
TextureCoordinates 1 0 0 0 1 1 0 1
Patch "bilinear" "P" [-2 1 0  0 1 0  -2 -1 0  0 -1 0]
Basis "bezier" 3 "bezier" 3
PatchMesh "bicubic" 7 "nonperiodic" 4 "nonperiodic" "P" [
  0 1 0  0.333 1 0  0.667 1 0  1 1 0  1.333 1 0  1.667 1 0  2 1 0
  0 0.333 0  0.333 0.333 0  0.667 0.333 0  1 0.333 0  1.333 0.333 0  1.667 0.333 0  2 0.333 0
  0 -0.333 0  0.333 -0.333 0  0.667 -0.333 0  1 -0.333 0  1.333 -0.333 0  1.667 -0.333 0  2 -0.333 0
  0 -1 0  0.333 -1 0  0.667 -1 0  1 -1 0  1.333 -1 0  1.667 -1 0  2 -1 0]
WorldEnd
RIB
if (cd "$TMP" && "$RENDRIB" tc.rib 2>"$TMP/err"); then
    : > "$TMP/tcbad"
    for xy in "0 1 0.9375 0.1875" "7 6 0.0625 0.8125" "8 1 0.9375 0.1875" "15 6 0.0625 0.8125"; do
        set -- $xy
        p=$("$IMGTOOL" pixel "$TMP/tc.exr" "$1" "$2")
        echo "$p" | awk -v s="$3" -v t="$4" '{ exit !(($1-s)^2 < 0.07^2 && ($2-t)^2 < 0.07^2) }' ||
            echo "pixel $1 $2: '$p', want s $3 t $4" >> "$TMP/tcbad"
    done
    ! grep -q "warning\|error" "$TMP/err" || echo "warnings: $(cat "$TMP/err")" >> "$TMP/tcbad"
    [ ! -s "$TMP/tcbad" ] && pass texture_coordinates || fail texture_coordinates "$(cat "$TMP/tcbad")"
else fail texture_coordinates "$(cat "$TMP/err")"; fi

# A quadric is parametric, so TextureCoordinates maps its (u, v) corners as
# a patch's: under 0.25 0.5  0.5 0.5  0.25 1  0.5 1, s becomes 0.25 + s/4
# and t 0.5 + t/2 at every sample, so the means of the premultiplied colour
# follow (alpha a): r' = 0.25 a + r/4, g' = 0.5 a + g/2. The sphere and the
# other quadrics are primitives of their own.
: > "$TMP/tqbad"
for q in "Sphere 0.8 -0.6 0.8 300" "Rotate 80 1 0 0 Hyperboloid 0.3 0 -0.8 0.8 0.2 0.8 330" \
         "Rotate 70 1 0 0 Torus 0.6 0.25 0 360 300"; do
    for tc in "" "TextureCoordinates 0.25 0.5 0.5 0.5 0.25 1 0.5 1"; do
        printf 'Format 32 32 1\nPixelSamples 2 2\nProjection "orthographic"\nScreenWindow -1 1 -1 1\nDisplay "tq.exr" "openexr" "rgba" "string exrpixeltype" "float"\nTranslate 0 0 5\nWorldBegin\nSurface "stcol"\n%s\n%s\nWorldEnd\n' \
            "$tc" "$q" > "$TMP/tq.rib"
        (cd "$TMP" && "$RENDRIB" tq.rib 2>>"$TMP/tqerr") || echo "$q: render failed" >> "$TMP/tqbad"
        "$IMGTOOL" stats "$TMP/tq.exr" >> "$TMP/tq.stats"
    done
    tail -n 2 "$TMP/tq.stats" | awk -v q="$q" '{ for (i = 1; i < NF; i++) v[NR, $i] = $(i + 1) }
        END { a = v[1, "mean_a"]; r = 0.25 * a + v[1, "mean_r"] / 4; g = 0.5 * a + v[1, "mean_g"] / 2
              if (!(a > 0.2) || (r - v[2, "mean_r"])^2 > 1e-8 || (g - v[2, "mean_g"])^2 > 1e-8)
                  printf "%s: mean r %s g %s, want %g %g (alpha %s)\n", q, v[2, "mean_r"], v[2, "mean_g"], r, g, a }' >> "$TMP/tqbad"
done
grep -q "warning\|error" "$TMP/tqerr" && echo "warnings: $(cat "$TMP/tqerr")" >> "$TMP/tqbad"
[ ! -s "$TMP/tqbad" ] && pass texture_coordinates_quadrics || fail texture_coordinates_quadrics "$(cat "$TMP/tqbad")"

# A name whose extension is no image format's (a frame number) is written
# in the format its type names
printf 'Format 4 4 1\nDisplay "dof.0154" "tiff" "rgba"\nDisplay "+dof.z.0154" "tiff" "z"\nWorldBegin\nSphere 1 -1 1 360\nWorldEnd\n' > "$TMP/frame.rib"
(cd "$TMP" && "$RENDRIB" frame.rib 2>"$TMP/err") && iinfo "$TMP/dof.0154" 2>&1 | grep -q "4 channel, uint16 tiff" &&
    iinfo "$TMP/dof.z.0154" 2>&1 | grep -q "1 channel, float tiff" &&
    pass display_type_decides_format || fail display_type_decides_format "$(cat "$TMP/err")" "$(iinfo "$TMP/dof.0154" 2>&1)"

# Another renderer's matte.slo beside the scene is passed over with a
# warning, and the standard matte is found further along the path
mkdir -p "$TMP/foreign"
printf 'Surface "matte" 1.0 0.0\n' > "$TMP/foreign/matte.slo"
printf 'WorldBegin\nSurface "matte"\nSphere 1 -1 1 360\nWorldEnd\n' > "$TMP/foreign/f.rib"
(cd "$TMP/foreign" && "$RENDRIB" f.rib 2>"$TMP/err") &&
    grep -q "f.rib:2: warning: './matte.slo' is not a shader compiled by slc (another renderer's .slo?): passed over" "$TMP/err" &&
    ! grep -q "cannot load\|not found" "$TMP/err" && pass foreign_slo_passed_over || fail foreign_slo_passed_over "$(cat "$TMP/err")"
