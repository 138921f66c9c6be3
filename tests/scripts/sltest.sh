# bin/sltest, the users' golden-image tests of their own shaders: the
# README's worked example (examples/sltest) passes; a changed shader fails
# with a difference image of |test - golden|, counted as Debian's idiff
# counts; the metric a golden states decides; --update re-blesses one
# test's golden and prints how far it moved; --junit writes valid JUnit
# XML; expected compile errors and runtime warnings are checked; and the
# project's own shader tests pass under sltest as under shadertest (one
# runner for both).
. tests/scripts/lib.inc
expect_checks 14
SLTEST="$ROOT/$BIN/sltest"
EX=examples/sltest

out=$("$SLTEST" --out "$TMP/o" $EX); rc=$?
[ $rc -eq 0 ] && [ "$(echo "$out" | tail -n 1)" = "3 passed, 0 failed" ] &&
    echo "$out" | grep -qx "PASS rings" && echo "$out" | grep -qx "PASS glow" &&
    echo "$out" | grep -qx "PASS falloff" && [ -f "$TMP/o/glow/glow.exr" ] && pass sltest_example_passes ||
    fail sltest_example_passes "status $rc" "$out"

# The README shows the example's files as they are: each block that follows
# a line "`examples/sltest/FILE`:" is that file.
ok=1
for f in rings.sl glow.sl glow.rib falloff.sl; do
    awk -v want="\`$EX/$f\`:" '$0 == want { on = 1; next } on && /^```/ { if (in_block) exit; in_block = 1; next }
        on && in_block { print }' README.md >"$TMP/readme_$f"
    cmp -s "$TMP/readme_$f" "$EX/$f" || { ok=0; echo "README's $f differs from $EX/$f:"; diff "$TMP/readme_$f" "$EX/$f" | head -5; }
done
grep -q "^bin/sltest $EX\$" README.md || { ok=0; echo "README does not run bin/sltest $EX"; }
[ $ok = 1 ] && pass sltest_readme_example_is_the_tested_one || fail sltest_readme_example_is_the_tested_one

# A changed shader: the golden fails, with the figures and the difference image.
cp -r $EX "$TMP/t"
sed -i 's/color(0.1, 0.2, 0.5)/color(0.1, 0.2, 0.52)/' "$TMP/t/rings.sl"
out=$("$SLTEST" --out "$TMP/o" "$TMP/t/rings.sl"); rc=$?
d=$("$IMGTOOL" pixel "$TMP/o/rings/rings.exr.diff.exr" 4 0 2>&1); a=$("$IMGTOOL" pixel "$TMP/o/rings/rings.exr" 4 0)
g=$("$IMGTOOL" pixel "$TMP/t/golden/rings.exr" 4 0)
ok=$(echo "$d $a $g" | awk '{ ok = NF == 12; for (c = 1; c <= 4; c++) { e = $(c + 4) - $(c + 8);
    if (e < 0) e = -e; if ((e - $c)^2 > 1e-12) ok = 0 } print ok }')
[ $rc -eq 1 ] && [ "$ok" = 1 ] && echo "$out" | grep -q "^FAIL rings: rings.exr differs from $TMP/t/golden/rings.exr: .*(too many pixels over the threshold); difference image $TMP/o/rings/rings.exr.diff.exr$" &&
    [ "$(echo "$out" | wc -l)" = 2 ] && pass sltest_failure_writes_difference_image ||
    fail sltest_failure_writes_difference_image "status $rc; difference $d, test $a, golden $g" "$out"

# Its counts are idiff's: the pixels over the threshold and the largest difference.
id=$(idiff -fail 0.002 "$TMP/o/rings/rings.exr" "$TMP/t/golden/rings.exr" 2>&1)
n_id=$(echo "$id" | sed -n 's/^ *\([0-9]*\) pixels .* over 0.002$/\1/p')
max_id=$(echo "$id" | sed -n 's/^ *Max error *= *\([^ ]*\) @ (\([0-9]*\), \([0-9]*\),.*/\1 at pixel \2,\3/p')
[ -n "$n_id" ] && echo "$out" | grep -q "max $max_id, $n_id of 2304 pixels over 0.002 " &&
    pass sltest_counts_as_idiff || fail sltest_counts_as_idiff "idiff: $id" "sltest: $out"

# The metric as stated: every pixel may fail with failpercent 100, but
# then an RMS limit below the change fails it, and a max limit above it passes.
sed -i 's|^// golden: rings.exr .*|// golden: rings.exr fail 0.002 failpercent 100|' "$TMP/t/rings.sl"
o1=$("$SLTEST" --out "$TMP/o" "$TMP/t/rings.sl")
sed -i 's|^// golden: rings.exr .*|// golden: rings.exr fail 0.002 failpercent 100 rms 0.001|' "$TMP/t/rings.sl"
o2=$("$SLTEST" --out "$TMP/o" "$TMP/t/rings.sl")
sed -i 's|^// golden: rings.exr .*|// golden: rings.exr failpercent 100 max 0.021|' "$TMP/t/rings.sl"
o3=$("$SLTEST" --out "$TMP/o" "$TMP/t/rings.sl")
sed -i 's|^// golden: rings.exr .*|// golden: rings.exr failpercent 100 max 0.019|' "$TMP/t/rings.sl"
o4=$("$SLTEST" --out "$TMP/o" "$TMP/t/rings.sl")
echo "$o1" | grep -qx "PASS rings" && echo "$o2" | grep -q "^FAIL rings: .*(rms over its limit)" &&
    echo "$o3" | grep -qx "PASS rings" && echo "$o4" | grep -q "^FAIL rings: .*(max over its limit)" &&
    pass sltest_metric_as_stated || fail sltest_metric_as_stated "$o1" "$o2" "$o3" "$o4"

# --update NAME runs that test alone and blesses its images, printing the change.
sed -i 's|^// golden: rings.exr .*|// golden: rings.exr fail 0.002|' "$TMP/t/rings.sl"
out=$("$SLTEST" --out "$TMP/o" --update rings "$TMP/t"); rc=$?
again=$("$SLTEST" --out "$TMP/o" "$TMP/t")
[ $rc -eq 0 ] && [ "$(echo "$out" | head -n 1)" = "updated $TMP/t/golden/rings.exr: rms 0.00650384, max 0.02 at pixel 4,0, 1432 of 2304 pixels over 0.002 (62.2%)" ] &&
    [ "$(echo "$out" | tail -n 2)" = "PASS rings
1 passed, 0 failed" ] && [ "$(echo "$again" | tail -n 1)" = "3 passed, 0 failed" ] &&
    cmp -s "$TMP/t/golden/glow.exr" $EX/golden/glow.exr && pass sltest_update_one ||
    fail sltest_update_one "status $rc" "$out" "then: $again"
out=$("$SLTEST" --out "$TMP/o" --update rings "$TMP/t")
echo "$out" | head -n 1 | grep -qx "updated $TMP/t/golden/rings.exr: rms 0, max 0 at pixel 0,0, 0 of 2304 pixels over 0.002 (0%)" &&
    pass sltest_update_unchanged || fail sltest_update_unchanged "$out"
"$SLTEST" --out "$TMP/o" --update nosuch "$TMP/t" >/dev/null 2>"$TMP/err"
[ $? -eq 2 ] && grep -q "^sltest: --update nosuch: no test of that name among those given$" "$TMP/err" &&
    pass sltest_update_unknown_name || fail sltest_update_unknown_name "$(cat "$TMP/err")"

# A golden nobody blessed yet fails and says how to bless it.
rm "$TMP/t/golden/glow.exr"
out=$("$SLTEST" --out "$TMP/o" "$TMP/t/glow.sl")
[ "$out" = "FAIL glow: no golden $TMP/t/golden/glow.exr (sltest --update glow blesses $TMP/o/glow/glow.exr)
0 passed, 1 failed" ] && pass sltest_missing_golden || fail sltest_missing_golden "$out"
cp $EX/golden/glow.exr "$TMP/t/golden/"

# Expected compile errors; a wrong expectation fails naming what came instead.
mkdir "$TMP/e"
cat >"$TMP/e/typo.sl" <<'SL'
// expect error: 4:10 unknown function 'smoothstp'
surface typo()
{
    Ci = smoothstp(0, 1, s);
}
SL
sed 's/4:10/4:11/' "$TMP/e/typo.sl" >"$TMP/e/typo_wrong.sl"
out=$("$SLTEST" --out "$TMP/o" "$TMP/e"); rc=$?
[ $rc -eq 1 ] && [ "$(echo "$out" | sed -n 1p)" = "PASS typo" ] &&
    echo "$out" | sed -n 2p | grep -q "^FAIL typo_wrong: expected diagnostic $TMP/e/typo_wrong.sl:4:11: error: unknown function 'smoothstp'$" &&
    pass sltest_expected_error || fail sltest_expected_error "status $rc" "$out"

# --junit: valid XML with one testcase per test and the failure's reason.
"$SLTEST" --out "$TMP/o" --junit "$TMP/r.xml" "$TMP/t" "$TMP/e" >/dev/null
x() { xmllint --xpath "$1" "$TMP/r.xml" 2>&1; }
xmllint --noout "$TMP/r.xml" 2>"$TMP/err" && [ "$(x 'count(//testsuite/testcase)')" = 5 ] &&
    [ "$(x 'string(/testsuites/@failures)')" = 1 ] && [ "$(x 'string(//testcase[failure]/@name)')" = typo_wrong ] &&
    x 'string(//testcase[@name="typo_wrong"]/failure)' | grep -q "got$" &&
    [ "$(x 'count(//testcase[@name="glow" and @classname="'"$TMP/t"'"])')" = 1 ] && pass sltest_junit_xml ||
    fail sltest_junit_xml "$(cat "$TMP/err" "$TMP/r.xml")"

# A scene test checks the runtime warnings of its shader in the render: an
# unexpected one fails, an expected one passes.
mkdir "$TMP/w"
cat >"$TMP/w/tex.sl" <<'SL'
// scene: tex.rib
surface tex() { Ci = texture("missing.tx", s, t); Oi = 1; }
SL
cat >"$TMP/w/tex.rib" <<'RIB'
Format 8 8 1
Display "tex.exr" "openexr" "rgba"
Translate 0 0 5
WorldBegin
Surface "tex"
Sphere 1 -1 1 360
WorldEnd
RIB
o1=$("$SLTEST" --out "$TMP/o" "$TMP/w")
sed -i '1a // expect warning: 3 cannot read map '"'"'missing.tx'"'" "$TMP/w/tex.sl"
o2=$("$SLTEST" --out "$TMP/o" "$TMP/w")
echo "$o1" | grep -q "^FAIL tex: unexpected runtime diagnostics: $TMP/w/tex.sl:2: warning: texture: cannot read map 'missing.tx'" &&
    [ "$(echo "$o2" | head -n 1)" = "PASS tex" ] && pass sltest_scene_warnings || fail sltest_scene_warnings "$o1" "$o2"

# A file without a directive is no test: it fails, saying so.
printf 'surface plain() { Ci = Cs; }\n' >"$TMP/plain.sl"
out=$("$SLTEST" --out "$TMP/o" "$TMP/plain.sl")
echo "$out" | grep -q '^FAIL plain: no expectations' && pass sltest_no_expectations || fail sltest_no_expectations "$out"

# The project's own shader tests pass under sltest: the same directives, the same grid.
n=$(ls tests/shaders/lang/*.sl | wc -l)
out=$("$SLTEST" --out "$TMP/o" tests/shaders/lang)
[ "$(echo "$out" | tail -n 1)" = "$n passed, 0 failed" ] && pass sltest_runs_project_shader_tests ||
    fail sltest_runs_project_shader_tests "$(echo "$out" | grep -v '^PASS' | head -5)"
