# A light's __nondiffuse and __nonspecular (vm/kernels_light.c): a light
# whose uniform float __nondiffuse is not 0 adds nothing to diffuse() and
# still to specular(); __nonspecular the other way round; both given in
# the shader's defaults or as parameters of the instance. slshade's grid
# of one point faces the light at the eye: diffuse() and specular() are
# both above 0.1 when nothing is set.
. tests/scripts/lib.inc
expect_checks 4
SLSHADE="$ROOT/$BIN/slshade"
cd "$TMP" || exit 1
cat > ll.sl <<'SL'
light ll(float __nondiffuse = 0; float __nonspecular = 0) { illuminate(point(0, 0, 0)) Cl = 1; }
SL
cat > fill.sl <<'SL'
light fill(output uniform float __nonspecular = 1) { illuminate(point(0, 0, 0)) Cl = 1; }
SL
cat > dd.sl <<'SL'
surface dd() { Ci = diffuse(normalize(N)); }
SL
cat > ss.sl <<'SL'
surface ss() { Ci = specular(normalize(N), -normalize(I), 1); }
SL
"$SLC" ll.sl fill.sl dd.sl ss.sl || exit 1
# ci SURFACE LIGHT-ARGS...: the red of Ci at the one point
ci() { s=$1; shift; "$SLSHADE" -g 1 1 "$@" -p Ci $s.slo | awk '{ print $5 }'; }
d0=$(ci dd -light ll.slo) s0=$(ci ss -light ll.slo)
d1=$(ci dd -light ll.slo -lparam __nondiffuse 1) s1=$(ci ss -light ll.slo -lparam __nondiffuse 1)
d2=$(ci dd -light ll.slo -lparam __nonspecular 1) s2=$(ci ss -light ll.slo -lparam __nonspecular 1)
d3=$(ci dd -light fill.slo) s3=$(ci ss -light fill.slo)
ok() { awk -v a="$1" 'BEGIN { exit !(a > 0.1) }'; }
ok "$d0" && ok "$s0" && pass lights_lit_by_default || fail lights_lit_by_default "diffuse $d0 specular $s0"
[ "$d1" = 0 ] && [ "$s1" = "$s0" ] && pass nondiffuse_leaves_diffuse || fail nondiffuse_leaves_diffuse "diffuse $d1 specular $s1 (want 0, $s0)"
[ "$s2" = 0 ] && [ "$d2" = "$d0" ] && pass nonspecular_leaves_specular || fail nonspecular_leaves_specular "diffuse $d2 specular $s2 (want $d0, 0)"
[ "$s3" = 0 ] && [ "$d3" = "$d0" ] && pass nonspecular_default || fail nonspecular_default "diffuse $d3 specular $s3 (want $d0, 0)"
