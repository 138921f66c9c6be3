# bin/slshade: a shader on a grid without the renderer.
. tests/scripts/lib.inc
expect_checks 23
SLSHADE="$ROOT/$BIN/slshade"
"$SLC" -o "$TMP/ramp.slo" tests/slshade/ramp.sl && "$SLC" -o "$TMP/warn.slo" tests/slshade/warn.sl
out=$("$SLSHADE" -g 2 2 -param gain 2 -param tint "1 0.5 1" "$TMP/ramp.slo")
want="0 0: Ci = 0.5 0.25 0
1 0: Ci = 1.5 0.25 0
0 1: Ci = 0.5 0.75 0
1 1: Ci = 1.5 0.75 0"
[ "$out" = "$want" ] && pass slshade_params_and_grid || fail slshade_params_and_grid "got:" "$out"
out=$("$SLSHADE" -g 4 2 -param tint 1,0,1 -p u "$TMP/ramp.slo" | tr '\n' '|')
[ "$out" = "0 0: u = 0.125|1 0: u = 0.375|2 0: u = 0.625|3 0: u = 0.875|0 1: u = 0.125|1 1: u = 0.375|2 1: u = 0.625|3 1: u = 0.875|" ] &&
    pass slshade_print_global || fail slshade_print_global "got: $out"
if "$SLSHADE" -g 4 3 -o Ci "$TMP/ramp.exr" "$TMP/ramp.slo" >/dev/null; then
    r=$(stat ramp.exr mean_r); g=$(stat ramp.exr mean_g); b=$(stat ramp.exr mean_b)
    [ "$r" = 0.5 ] && [ "$b" = 0 ] && awk -v g="$g" 'BEGIN { exit !(g > 0.4999 && g < 0.5001) }' &&
        pass slshade_writes_exr || fail slshade_writes_exr "means $r $g $b, want 0.5 0.5 0"
else fail slshade_writes_exr "slshade failed"; fi
"$SLSHADE" -g 8 8 "$TMP/warn.slo" >/dev/null 2>"$TMP/err"
[ "$(grep -c 'warn.sl:4: warning: rotate' "$TMP/err")" = 1 ] && pass slshade_warns_once ||
    fail slshade_warns_once "$(cat "$TMP/err")"
"$SLSHADE" -g 2 2 -param nosuch 1 "$TMP/ramp.slo" 2>"$TMP/err"
[ $? -eq 1 ] && grep -q "has no parameter 'nosuch'" "$TMP/err" && pass slshade_unknown_param ||
    fail slshade_unknown_param "$(cat "$TMP/err")"
"$SLSHADE" -g 2 2 -param gain abc "$TMP/ramp.slo" 2>"$TMP/err"
[ $? -eq 1 ] && grep -q "not a number" "$TMP/err" && pass slshade_bad_value || fail slshade_bad_value "$(cat "$TMP/err")"
"$SLSHADE" "$TMP/nosuch.slo" 2>"$TMP/err"
[ $? -eq 1 ] && grep -q "nosuch.slo" "$TMP/err" && pass slshade_missing_file || fail slshade_missing_file "$(cat "$TMP/err")"
"$SLSHADE" -g 0 3 "$TMP/ramp.slo" 2>"$TMP/err"
[ $? -eq 2 ] && pass slshade_bad_grid || fail slshade_bad_grid "$(cat "$TMP/err")"
"$SLC" -o "$TMP/arr.slo" tests/slshade/arr.sl
out=$("$SLSHADE" "$TMP/arr.slo"; "$SLSHADE" -param w "4 5 6" -param c "0 0 0 0 7 0" "$TMP/arr.slo")
[ "$out" = "0 0: Ci = 321 1 1
0 0: Ci = 654 7 0" ] && pass slshade_array_params || fail slshade_array_params "got: $out"
cat > "$TMP/arr.rib" <<'RIB'
Format 4 4 1
Display "arr.exr" "openexr" "rgb"
PixelFilter "box" 1 1
Translate 0 0 5
WorldBegin
  Surface "arr" "float[3] w" [0.5 0.25 0.125] "color c[2]" [0.5 0 0  0 0.25 0]
  Polygon "P" [-9 -9 0  9 -9 0  9 9 0  -9 9 0]
WorldEnd
RIB
if (cd "$TMP" && "$RENDRIB" --searchpath "$TMP" arr.rib 2>"$TMP/err"); then
    v=$("$IMGTOOL" pixel "$TMP/arr.exr" 1 1)
    [ "$v" = "15.5 0.25 0.5" ] && pass rib_array_params || fail rib_array_params "got $v, want 15.5 0.25 0.5"
else fail rib_array_params "render failed: $(cat "$TMP/err")"; fi
# The shader-writer's spelling "float w[3]" is accepted too.
sed 's/"float\[3\] w"/"float w[3]"/' "$TMP/arr.rib" > "$TMP/arr2.rib"
if (cd "$TMP" && "$RENDRIB" --searchpath "$TMP" arr2.rib 2>"$TMP/err") &&
   [ "$("$IMGTOOL" pixel "$TMP/arr.exr" 1 1)" = "15.5 0.25 0.5" ]; then pass rib_array_param_name_brackets
else fail rib_array_param_name_brackets "$(cat "$TMP/err")"; fi
# -light: a point light at the eye over the plane z = 1 gives matte
# Ci = Kd / |P|^3 (Cl = 1/|P|^2 times the cosine 1/|P|); -lparam scales it;
# two lights add.
SH="$ROOT/$BUILD/shaders"
out=$("$SLSHADE" -g 2 1 -light "$SH/pointlight.slo" -lparam intensity 2 -param Ka 0 "$SH/matte.slo" 2>"$TMP/err")
ok=$(echo "$out" | awk '{ u = ($1 + 0.5) / 2; want = 2 / (u * u + 0.25 + 1) ^ 1.5;
    d = $5 - want; if (d > 1e-5 || d < -1e-5) bad = 1 } END { print NR == 2 && !bad }')
[ "$ok" = 1 ] && pass slshade_light_closed_form || fail slshade_light_closed_form "got: $out" "$(cat "$TMP/err")"
two=$("$SLSHADE" -g 1 1 -light "$SH/ambientlight.slo" -lparam intensity 0.25 \
      -light "$SH/ambientlight.slo" -lparam intensity 0.5 "$SH/matte.slo")
[ "$two" = "0 0: Ci = 0.75 0.75 0.75" ] && pass slshade_two_lights || fail slshade_two_lights "got: $two"
"$SLSHADE" -lparam intensity 1 "$SH/matte.slo" 2>"$TMP/err"
[ $? -eq 2 ] && grep -q "before any -light" "$TMP/err" && pass slshade_lparam_needs_light ||
    fail slshade_lparam_needs_light "$(cat "$TMP/err")"
"$SLSHADE" -light "$SH/matte.slo" "$SH/matte.slo" 2>"$TMP/err"
[ $? -eq 1 ] && grep -q "not a light" "$TMP/err" && pass slshade_light_type ||
    fail slshade_light_type "$(cat "$TMP/err")"
# -p and -o take a shader's parameters too, as the run left them (its
# output parameters: the AOVs a renderer would write).
cat > "$TMP/aov.sl" <<'SL'
surface aov(output varying color bent = 0; output varying float occ = 0; string label = "x";)
{
    bent = color(u, v, 0.5);
    occ = u * 2;
    Ci = 1;
    if (label == "") Ci = 0;
}
SL
"$SLC" -o "$TMP/aov.slo" "$TMP/aov.sl"
out=$("$SLSHADE" -g 2 1 -p occ -p label "$TMP/aov.slo")
[ "$out" = "0 0: occ = 0.5
1 0: occ = 1.5
0 0: label = x
1 0: label = x" ] && pass slshade_prints_output_params || fail slshade_prints_output_params "got: $out"
if "$SLSHADE" -g 2 2 -o bent "$TMP/bent.exr" "$TMP/aov.slo" &&
   [ "$("$IMGTOOL" pixel "$TMP/bent.exr" 1 1)" = "0.75 0.75 0.5 1" ]; then pass slshade_writes_output_params
else fail slshade_writes_output_params "pixel $("$IMGTOOL" pixel "$TMP/bent.exr" 1 1)"; fi
"$SLSHADE" -p nosuch "$TMP/aov.slo" 2>"$TMP/err"
[ $? -eq 2 ] && grep -q "'nosuch' is neither a shader global nor a parameter of 'aov'" "$TMP/err" &&
    pass slshade_unknown_output || fail slshade_unknown_output "$(cat "$TMP/err")"
# The grid is alone in the world: world, object and shader space are current
# space (no warning); NDC needs a camera, so it warns and leaves the point.
cat > "$TMP/spaces.sl" <<'SL'
surface spaces() { printf("%p %p %p\n", transform("world", point(1, 2, 3)),
    vtransform("object", "shader", vector(4, 5, 6)), transform("NDC", point(7, 8, 9))); }
SL
"$SLC" -o "$TMP/spaces.slo" "$TMP/spaces.sl"
out=$("$SLSHADE" -g 1 1 -p u "$TMP/spaces.slo" 2>"$TMP/err" | head -1)
[ "$out" = "1 2 3 4 5 6 7 8 9" ] && [ "$(grep -c warning "$TMP/err")" = 1 ] &&
    grep -q 'unknown coordinate system.*NDC' "$TMP/err" && pass slshade_spaces_are_current ||
    fail slshade_spaces_are_current "got: $out" "$(cat "$TMP/err")"

# -runaway N: the VM's work budget. A loop of 10000 steps finishes under the
# default; with a budget of 1000 it stops with a located error, exit 1,
# after at most 1000 instructions. A light's run has the same budget.
cat > "$TMP/steps.sl" <<'SL'
surface steps() { float x = 0; uniform float i; for (i = 0; i < 10000; i += 1) x += 1; Ci = x; }
light lsteps() { float x = 0; uniform float i; for (i = 0; i < 10000; i += 1) x += 1;
    illuminate(point(0, 0, 0)) Cl = x; }
SL
(cd "$TMP" && "$SLC" steps.sl)
out=$("$SLSHADE" -g 2 2 "$TMP/steps.slo" 2>"$TMP/err" | head -n 1)
[ "$out" = "0 0: Ci = 10000 10000 10000" ] && [ ! -s "$TMP/err" ] && pass slshade_default_budget ||
    fail slshade_default_budget "got: $out" "$(cat "$TMP/err")"
"$SLSHADE" -g 2 2 -runaway 1000 "$TMP/steps.slo" >/dev/null 2>"$TMP/err"
rc=$?
n=$(sed -n 's/^.*steps.sl:1: error: runaway loop: stopped after \([0-9]*\) instructions.*/\1/p' "$TMP/err")
[ $rc -eq 1 ] && [ -n "$n" ] && [ "$n" -le 1000 ] && grep -q "(limit 1000; raise it with slshade -runaway N)" "$TMP/err" &&
    pass slshade_runaway_budget ||
    fail slshade_runaway_budget "status $rc" "$(cat "$TMP/err")"
"$SLSHADE" -g 2 2 -runaway 1000 -light "$TMP/lsteps.slo" "$ROOT/$BUILD/shaders/matte.slo" >/dev/null 2>"$TMP/err"
rc=$?
n=$(sed -n 's/^.*steps.sl:2: error: runaway loop: stopped after \([0-9]*\) instructions.*/\1/p' "$TMP/err")
[ $rc -eq 1 ] && [ -n "$n" ] && [ "$n" -le 1000 ] && pass slshade_runaway_budget_light ||
    fail slshade_runaway_budget_light "status $rc" "$(cat "$TMP/err")"
"$SLSHADE" -g 2 2 -runaway 0 "$TMP/steps.slo" >/dev/null 2>"$TMP/err"
[ $? -eq 2 ] && grep -q -- "-runaway needs a positive whole number, not '0'" "$TMP/err" &&
    pass slshade_runaway_bad_value || fail slshade_runaway_bad_value "$(cat "$TMP/err")"
