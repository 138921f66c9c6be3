# tools/compat.sh over a corpus made here: one shader that compiles, one
# that fails, one RSL 2.0 class shader (left out), a scene using the good
# shader (shipped with an image of its own), a scene naming the broken one,
# one naming a standard shader whose broken source sits beside it,
# a scene using the standard matte (which a light named matte in another
# collection must not shadow) and a request rendrib does not know, a scene
# lit by the standard pointlight (which another folder's pointlight in the
# same collection must not shadow), a scene
# whose only image is a depth file of no image extension (it rendered), and
# an archive; scenes that render nowhere as stored (a shader no .sl
# defines, an archive only another collection holds) and a template; a scene whose
# "./"-named image ships beside it (kept as shipped, and the one it is paired
# with rather than a .tif of its name), and one that needs a
# depth file another scene of its folder writes; the RMS difference of a
# rendered image and the one shipped with it (tools/compat_rmse.sh), marked
# where the scene could not read its maps and where it gave its shader a
# parameter the shader lacks; then a one-scene corpus
# under a renderer that crashes, one that hangs (on a scene and on an
# animation, which may take a limit for each ten frames) and one that
# writes into the corpus.
. tests/scripts/lib.inc
expect_checks 15
C="$TMP/corpus/coll/a"
mkdir -p "$C"
cat >"$C/good.sl" <<'EOF'
surface good(color tint = 1) { Ci = tint * Cs; Oi = 1; }
EOF
cat >"$C/bad.sl" <<'EOF'
surface bad() { Ci = undeclared_thing; }
EOF
cat >"$C/cls.sl" <<'EOF'
class cls() { public void surface(output color Ci, Oi) { Ci = 1; } }
EOF
cat >"$C/scene.rib" <<'EOF'
Format 8 8 1
Display "scene.tif" "file" "rgba"
Projection "perspective" "fov" 40
WorldBegin
Surface "good"
Translate 0 0 5
Sphere 1 -1 1 360
WorldEnd
EOF
sed 's/"good"/"bad"/; s/scene.tif/other.tif/' "$C/scene.rib" >"$C/other.rib"
sed 's/"good"/"matte"/; s/scene.tif/std.tif/; s/^WorldEnd/FooRequest 1\nWorldEnd/' "$C/scene.rib" >"$C/std.rib"
sed 's/^Display .*/Display "depth.shd" "zfile" "z"/' "$C/scene.rib" >"$C/depth.rib"
mkdir -p "$TMP/corpus/coll2"
printf 'light matte() { }\n' >"$TMP/corpus/coll2/matte.sl"
printf 'Sphere 1 -1 1 360\n' >"$TMP/corpus/coll2/elsewhere.dat"
printf 'Sphere 1 -1 1 360\n' >"$C/piece.rib"
mkdir -p "$TMP/corpus/coll/b"
printf 'light pointlight(float intensity = 1) { illuminate(point "camera" (0,0,0)) Cl = color(intensity, 0, 0); }\n' >"$TMP/corpus/coll/b/pointlight.sl"
sed 's/^Surface "good"/LightSource "pointlight" 1 "from" [0 0 0] "intensity" 20\nSurface "matte"/; s/scene.tif/lit.tif/' "$C/scene.rib" >"$C/lit.rib"
printf 'shipped' >"$C/scene.tif"
sed 's/"good"/"nowhere_shader"/; s/scene.tif/absent.tif/' "$C/scene.rib" >"$C/absent.rib"
sed 's/^Surface .*/ReadArchive "elsewhere.dat"/; s/scene.tif/noarch.tif/' "$C/scene.rib" >"$C/noarch.rib"
sed 's/^Surface .*/$(surface_here)/; s/scene.tif/tmpl.tif/' "$C/scene.rib" >"$C/tmpl.rib"
sed 's|scene.tif|./dot.tiff|' "$C/scene.rib" >"$C/dot.rib"
printf 'shipped' >"$C/dot.tiff"
printf 'another' >"$C/dot.tif"
sed 's/"good"/"matte"/; s/scene.tif/same.tif/' "$C/scene.rib" >"$C/same.rib"
sed 's/"good"/"paintedplastic" "texturename" "nomap.tx" "float smokevary" 3/; s/scene.tif/tex.tif/' "$C/scene.rib" >"$C/tex.rib"
(cd "$C" && "$RENDRIB" same.rib 2>/dev/null && "$RENDRIB" tex.rib 2>/dev/null)
printf 'surface plastic() { Ci = nothing_here; }\n' >"$C/plastic.sl"
sed 's/"good"/"plastic"/; s/scene.tif/plas.tif/' "$C/scene.rib" >"$C/plas.rib"
sed 's/^Display .*/Display "pass.z" "zfile" "z"/' "$C/scene.rib" >"$C/pass.rib"
{ echo 'MakeShadow "pass.z" "pass.shd"'; sed 's/scene.tif/beauty.tif/' "$C/scene.rib"; } >"$C/beauty.rib"
run_compat() { NICE=0 STDSHADERS="$ROOT/$BUILD/shaders" SLC="$SLC" RENDRIB=${FAKE:-$RENDRIB} bash tools/compat.sh -j 1 -t ${LIMIT:-30} -o "$TMP/out" "${CORPUS:-$TMP/corpus}" >"$TMP/sum" 2>"$TMP/err"; }
run_compat
LOG="$TMP/out/compat.log"
if [ "$(tail -n 1 "$TMP/sum")" = "compat: shaders 3/5 compiled, scenes 9/14 rendered with all their own shaders; 9/11 of the scenes whose files are all present" ]
then pass compat_summary_line; else fail compat_summary_line "$(cat "$TMP/sum" "$TMP/err")"; fi
# -S sums up the same results again without rendering; -R -f renders one
# scene again and keeps the others' results
cp "$TMP/sum" "$TMP/sum1"
NICE=0 RENDRIB=/bin/false bash tools/compat.sh -S -o "$TMP/out" "$TMP/corpus" >"$TMP/sum2" 2>&1
NICE=0 STDSHADERS="$ROOT/$BUILD/shaders" SLC="$SLC" RENDRIB="$RENDRIB" bash tools/compat.sh -R -f '/std\.rib$' -j 1 -o "$TMP/out" "$TMP/corpus" >"$TMP/sum3" 2>&1
if [ "$(tail -n 1 "$TMP/sum2")" = "$(tail -n 1 "$TMP/sum1")" ] && [ -s "$TMP/out/scenes/coll%a%scene.rib/scene.tif" ] &&
   [ "$(tail -n 1 "$TMP/sum3")" = "$(tail -n 1 "$TMP/sum1")" ] && [ -s "$TMP/out/scenes/coll%a%std.rib/std.tif" ] &&
   [ "$TMP/out/res/rib/coll%a%std.rib" -nt "$TMP/out/res/rib/coll%a%scene.rib" ]
then pass compat_summary_again; else fail compat_summary_again "$(cat "$TMP/sum2" "$TMP/sum3")"; fi
if grep -q "^fail	$C/bad.sl	$C/bad.sl:1:22: error: .*undeclared_thing" "$LOG" &&
   grep -qE "^noshader	$C/other.rib	.*shader 'bad' (not found|is not compiled)" "$LOG" &&
   grep -q "^ok	$C/std.rib	" "$LOG" &&
   grep -q "^noshader	$C/plas.rib	.*shader 'plastic' is '.*', but '.*plastic.sl' beside the scene is not compiled" "$LOG"
then pass compat_log_first_error; else fail compat_log_first_error "$(cat "$LOG")"; fi
if grep -q "1 RSL 2.0 class shaders" "$TMP/sum" && grep -q "1 RIB archives" "$TMP/sum" &&
   grep -q "^skip-rsl2	$C/cls.sl" "$LOG" && grep -q "^archive	$C/piece.rib" "$LOG"
then pass compat_left_out; else fail compat_left_out "$(cat "$TMP/sum")"; fi
if grep -q "^$C/scene.rib	$C/scene.tif$" "$LOG" && [ "$(cat "$C/scene.tif")" = shipped ] &&
   [ -s "$TMP/out/scenes/coll%a%scene.rib/scene.tif" ] && ! [ -e "$C/other.tif" ]
then pass compat_shipped_image_kept; else fail compat_shipped_image_kept "$(ls -l "$C" "$TMP/out/scenes/"*)"; fi

if grep -q "^absent	$C/absent.rib	shader 'nowhere_shader': no .sl in the corpus defines it$" "$LOG" &&
   grep -q "^absent	$C/noarch.rib	'elsewhere.dat' is not in its collection$" "$LOG" &&
   grep -q "^template	$C/tmpl.rib	not RIB but a template: \$(surface_here)$" "$LOG" &&
   grep -q "2 naming a file the corpus lacks, 1 templates" "$TMP/sum"
then pass compat_absent_and_templates; else fail compat_absent_and_templates "$(cat "$TMP/sum")" "$(grep -E '^(absent|template)' "$LOG")"; fi
if [ "$(cat "$C/dot.tiff")" = shipped ] && [ "$(cat "$C/dot.tif")" = another ] && grep -q "^ok	$C/dot.rib	" "$LOG" &&
   [ -z "$(sed -n '/^== corpus files written/,$p' "$LOG" | tail -n +2)" ] && ! grep -q "corpus files written" "$TMP/sum"
then pass compat_corpus_untouched; else fail compat_corpus_untouched "$(grep -A3 '^== corpus files' "$LOG")"; fi
# of a .tif and a .tiff of its name, a scene pairs with the one it writes
if grep -q "^$C/dot.rib	$C/dot.tiff$" "$LOG"
then pass compat_pair_displayed_image; else fail compat_pair_displayed_image "$(grep dot "$LOG")"; fi
if grep -q "^ok	$C/beauty.rib	" "$LOG" && [ "$(cat "$TMP/out/scenes/coll%a%beauty.rib/.passes")" = pass.rib ]
then pass compat_passes_first; else fail compat_passes_first "$(grep beauty "$LOG")"; fi

# image agreement: the scene shipped with the image rendrib makes of it
# agrees exactly; the shipped files that are no images are named so
if [ "$(grep -c . "$TMP/out/rmse.txt")" = 4 ] && grep -q "^0.0000	1	$C/same.rib	.*/same.tif	$C/same.tif$" "$TMP/out/rmse.txt" &&
   grep -q "^0.0000	1	$C/tex.rib	.*/tex.tif	$C/tex.tif (maps it could not read: nomap.tx) (parameters its shaders lack, so perhaps not its own shaders: paintedplastic.smokevary)$" "$TMP/out/rmse.txt" &&
   grep -q "^unreadable	-	$C/scene.rib	" "$TMP/out/rmse.txt" && [ -s "$TMP/out/rmse/coll%a%same.rib.png" ] &&
   grep -q "^rmse: 2 pairs compared (median 0.0000, 2 under 0.05; 2 unreadable)" "$TMP/sum"
then pass compat_rmse_per_scene; else fail compat_rmse_per_scene "$(cat "$TMP/sum" "$TMP/out/rmse.txt")"; fi

# a standard name resolves to the standard shader before the collection's
lit=$("$IMGTOOL" pixel "$TMP/out/scenes/coll%a%lit.rib/lit.tif" 4 4 2>&1)
if grep -q "^ok	$C/lit.rib	" "$LOG" && echo "$lit" | awk '{ exit !($1 > 0.05 && $2 > 0.5 * $1) }'
then pass compat_standard_before_collection; else fail compat_standard_before_collection "pixel (r g b a): $lit" "$(grep lit "$LOG")"; fi

if grep -q "rendered but skipping unknown requests (objects may be missing): 1" "$TMP/sum" &&
   grep -q "^$C/std.rib	FooRequest$" "$LOG"
then pass compat_skipped_requests_listed; else fail compat_skipped_requests_listed "$(cat "$TMP/sum")"; fi

mkdir -p "$TMP/one/x" && cp "$C/scene.rib" "$TMP/one/x/"
printf '#!/bin/sh\nkill -SEGV $$\n' >"$TMP/crash.sh"
printf '#!/bin/sh\nwhile :; do :; done\n' >"$TMP/hang.sh"
chmod +x "$TMP/crash.sh" "$TMP/hang.sh"
FAKE="$TMP/crash.sh" CORPUS="$TMP/one" run_compat
if grep -q "crashes: 1, timeouts: 0" "$TMP/sum" && grep -q "^crash	$TMP/one/x/scene.rib	signal 11" "$LOG" &&
   grep -q "scenes 0/1 rendered" "$TMP/sum"
then pass compat_crash_detected; else fail compat_crash_detected "$(cat "$TMP/sum")"; fi
# an animation of 20 frames may take twice the limit
mkdir -p "$TMP/hang/x" && cp "$C/scene.rib" "$TMP/hang/x/"
{ for i in $(seq 20); do printf 'FrameBegin %d\nWorldBegin\nWorldEnd\nFrameEnd\n' "$i"; done; } >"$TMP/hang/x/anim.rib"
FAKE="$TMP/hang.sh" CORPUS="$TMP/hang" LIMIT=1 run_compat
# (on a loaded machine the clock's limit, ten times as long, may come first)
if grep -q "crashes: 0, timeouts: 2" "$TMP/sum" &&
   grep -qE "^timeout	$TMP/hang/x/scene.rib	no result after (1 s of processor time|10 s)" "$LOG" &&
   grep -qE "^timeout	$TMP/hang/x/anim.rib	no result after (2 s of processor time|20 s)" "$LOG"
then pass compat_timeout_detected; else fail compat_timeout_detected "$(cat "$TMP/sum")" "$(grep ^timeout "$LOG")"; fi
printf '#!/bin/sh\nfor a; do :; done\nprintf x >"$(dirname "$(readlink -f "$a")")/written.tif"\n' >"$TMP/writer.sh"
chmod +x "$TMP/writer.sh"
FAKE="$TMP/writer.sh" CORPUS="$TMP/one" run_compat
if grep -q "corpus files written during runs: 1" "$TMP/sum" && grep -q "^$TMP/one/x/scene.rib	$TMP/one/x/written.tif$" "$LOG"
then pass compat_corpus_write_listed; else fail compat_corpus_write_listed "$(cat "$TMP/sum")"; fi
