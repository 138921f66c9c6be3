# Opacity seen by rays: transparent and opacity-mapped surfaces do not occlude
# fully (section 5.4.4), and glass may be seen by the camera and not by rays.
#
# Closed form: the ground under a sphere of radius 1 centred 1.5 above it
# (tests/scenes/ao_sphere.rib); a ray that meets the sphere passes two of
# its surfaces, so a sphere of opacity o takes 1 - (1 - o)^2 of it: at
# o = 0.5 the occlusion is 0.75 r^2 h / d^3 ("imgtool aosphere --scale",
# 256 rays, every pixel within 5 sigma, the mean within 4 sigma of it).
# Listing 5.3's rayhittest, and a gather that only counts its hits, take
# each surface as a hit with the probability of its opacity; PRMan's occlusion() counts the fraction of each ray the
# surfaces take, so with the same rays it is 0.75 of the opaque sphere's,
# but for grazing rays that meet both sides of the sphere within the ray
# bias of each other and count one surface (0.5): RMS 1e-4, max 2e-3, two
# of a pixel's 256 rays (measured 4.4e-5 and 7.7e-4). transmission "shader" runs the sphere's
# shader at the hits and gives the same bits as its Opacity; "opaque" and
# "transparent" block fully and not at all. Coloured glass between a light
# and the ground passes (1 - Os) of each channel of a traced shadow;
# trace() goes on through a half-transparent surface and composites what
# lies beyond; glass seen by the camera but not by rays shows in the
# image and casts no occlusion.
. tests/scripts/lib.inc
expect_checks 10
cd "$TMP" || exit 1
cat > aok.sl <<'SL'
surface aok(float samples = 256; float k = 1)
{
    normal Nf = faceforward(normalize(N), I);
    Ci = 1 - k * occlusion(P, Nf, samples);
    Oi = 1;
}
SL
cat > gatherocc.sl <<'SL'
surface gatherocc(float samples = 256)
{
    normal Nf = faceforward(normalize(N), I);
    float hits = 0;
    gather("", P, Nf, PI / 2, samples, "distribution", "cosine") { hits += 1; }
    Ci = 1 - hits / samples;
    Oi = 1;
}
SL
cat > halfop.sl <<'SL'
surface halfop() { Oi = 0.5; Ci = Oi * Cs; }
SL
"$SLC" aok.sl halfop.sl gatherocc.sl || exit 1
# scene SURFACE SPHERE-ATTRIBUTES
scene() {
    sed -e "s/Surface \"occlusion\" \"float samples\" \[256\]/$1/" \
        -e "s/Translate 0 1.5 0/Translate 0 1.5 0 $2/" "$SCENES/ao_sphere.rib"
}
run() { "$RENDRIB" --searchpath "$TMP" "$1" 2>"$TMP/err" && mv ao_sphere.exr "$2"; }

scene 'Surface "occlusion" "float samples" [256]' 'Opacity [0.5 0.5 0.5]' > l53.rib
if run l53.rib l53.exr; then
    "$IMGTOOL" aosphere l53.exr 1 1.5 3 256 --scale 0.75 --name listing53_half_opaque_sphere
else fail listing53_half_opaque_sphere "render failed: $(cat err)"; fi

scene 'Surface "gatherocc"' 'Opacity [0.5 0.5 0.5]' > gather.rib
if run gather.rib gather.exr; then
    "$IMGTOOL" aosphere gather.exr 1 1.5 3 256 --scale 0.75 --name gather_half_opaque_sphere
else fail gather_half_opaque_sphere "render failed: $(cat err)"; fi

scene 'Surface "aok" "float k" [0.75]' '' > full.rib
scene 'Surface "aok"' 'Opacity [0.5 0.5 0.5]' > half.rib
scene 'Surface "aok"' 'Surface "halfop" Attribute "visibility" "transmission" "shader"' > shader.rib
scene 'Surface "aok"' 'Opacity [0.5 0.5 0.5] Attribute "visibility" "transmission" "opaque"' > opaque.rib
scene 'Surface "aok"' 'Attribute "visibility" "transmission" "transparent"' > transp.rib
scene 'Surface "aok"' '' > solid.rib
ok=1
for s in full half shader opaque transp solid; do run $s.rib $s.exr || { ok=0; fail render_$s "$(cat err)"; }; done
if [ $ok = 1 ]; then
    "$IMGTOOL" aosphere half.exr 1 1.5 3 256 --scale 0.75 --name occlusion_half_opaque_sphere
    "$IMGTOOL" diff half.exr full.exr --rms 1e-4 --max 2e-3 --name occlusion_is_075_of_opaque
    "$IMGTOOL" diff shader.exr half.exr --rms 0 --max 0 --name transmission_shader_is_its_Oi
    "$IMGTOOL" diff opaque.exr solid.exr --rms 0 --max 0 --name transmission_opaque_blocks
    "$IMGTOOL" stats transp.exr | awk '{ for (i = 1; i < NF; i++) if ($i == "min") m = $(i + 1) }
        END { exit !(m == 1) }' && pass transmission_transparent_passes ||
        fail transmission_transparent_passes "$("$IMGTOOL" stats transp.exr)"
else
    for t in occlusion_half_opaque_sphere occlusion_is_075_of_opaque transmission_shader_is_its_Oi \
             transmission_opaque_blocks transmission_transparent_passes; do fail $t "render failed"; done
fi

# Coloured glass over the ground, lit from above with traced shadows: the
# shadow is (1 - Os) of the light, channel by channel.
cat > glass.rib <<'RIB'
Format 16 16 1
PixelSamples 1 1
PixelFilter "box" 1 1
Projection "orthographic"
ScreenWindow -2 2 -2 2
Display "glass.exr" "openexr" "rgb" "string exrpixeltype" "float"
Rotate -90 1 0 0
Translate 0 -10 0
WorldBegin
  LightSource "distantlight" 1 "from" [0 10 0] "to" [0 0 0] "string shadowname" "raytrace"
  Surface "matte"
  Polygon "P" [-5 0 -5  -5 0 5  5 0 5  5 0 -5]
  AttributeBegin
    Attribute "visibility" "camera" [0]
    Opacity [0.5 0.25 1]
    Polygon "P" [-1 1 -5  -1 1 5  5 1 5  5 1 -5]
  AttributeEnd
WorldEnd
RIB
if "$RENDRIB" glass.rib 2>err; then
    lit=$("$IMGTOOL" pixel glass.exr 2 8)
    under=$("$IMGTOOL" pixel glass.exr 12 8)
    echo "$lit / $under" | awk '{ split($0, a, " / "); split(a[1], l, " "); split(a[2], u, " ");
        exit !(l[1] > 0.1 && u[1] - 0.5 * l[1] < 1e-5 && 0.5 * l[1] - u[1] < 1e-5 &&
               u[2] - 0.75 * l[2] < 1e-5 && 0.75 * l[2] - u[2] < 1e-5 && u[3] == 0) }' &&
        pass coloured_glass_shadow || fail coloured_glass_shadow "lit $lit, under the glass $under"
else fail coloured_glass_shadow "render failed: $(cat err)"; fi

# trace() through a half-transparent red sheet in front of a green wall:
# the mirror sees 0.5 red over 0.5 of the green.
cat > mirror.sl <<'SL'
surface mirror() { Ci = trace(P, reflect(normalize(I), normalize(N))); Oi = 1; }
SL
cat > flat.sl <<'SL'
surface flat(float o = 1) { Oi = o; Ci = Oi * Cs; }
SL
"$SLC" mirror.sl flat.sl || exit 1
cat > cont.rib <<'RIB'
Format 8 8 1
PixelSamples 1 1
PixelFilter "box" 1 1
Projection "orthographic"
ScreenWindow -1 1 -1 1
Display "cont.exr" "openexr" "rgb" "string exrpixeltype" "float"
Translate 0 0 5
WorldBegin
  Surface "mirror"
  Polygon "P" [-3 -3 0  -3 3 0  3 3 0  3 -3 0]
  Attribute "visibility" "camera" [0]
  Color [1 0 0]
  Surface "flat" "o" [0.5]
  Polygon "P" [-3 -3 -1  3 -3 -1  3 3 -1  -3 3 -1]
  Color [0 1 0]
  Surface "flat"
  Polygon "P" [-3 -3 -2  3 -3 -2  3 3 -2  -3 3 -2]
WorldEnd
RIB
if "$RENDRIB" --searchpath "$TMP" cont.rib 2>err; then
    px=$("$IMGTOOL" pixel cont.exr 4 4)
    echo "$px" | awk '{ exit !($1 > 0.4999 && $1 < 0.5001 && $2 > 0.4999 && $2 < 0.5001 && $3 == 0) }' &&
        pass trace_continues_through_opacity || fail trace_continues_through_opacity "pixel $px, want 0.5 0.5 0"
else fail trace_continues_through_opacity "render failed: $(cat err)"; fi

# Glass seen by the camera and by no ray: it shows in the image (blue) and
# the ground beside it, occluded by 0.2 by an opaque sphere, is not.
scene 'Surface "aok"' 'Attribute "visibility" "camera" [1] "trace" [0] "transmission" "transparent" Color [0 0 1] Surface "constant"' > seen.rib
if run seen.rib seen.exr; then
    c=$("$IMGTOOL" pixel seen.exr 24 24 | cut -d' ' -f1-3)
    e=$("$IMGTOOL" pixel seen.exr 34 24 | cut -d' ' -f1)
    [ "$c" = "0 0 1" ] && [ "$e" = 1 ] && pass glass_seen_by_camera_not_rays ||
        fail glass_seen_by_camera_not_rays "centre $c (want 0 0 1), ground beside it $e (want 1)"
else fail glass_seen_by_camera_not_rays "render failed: $(cat err)"; fi
