# The RenderMan C API as a program uses it: examples/api/ao.c compiled
# against include/ri.h and the installed library ($LIBRI, lib/libri.a),
# building examples/ao's scene at the golden test's size. Its images equal
# rendrib's of the same scene read from RIB (tests/scenes/golden_ao.rib)
# byte for byte; the RIB it writes instead (ao -g x.rib) renders to the
# same bytes again, and reads as the same requests as golden_ao.rib once
# comments, brackets and number spellings are normalised. README's example
# program builds and runs.
. tests/scripts/lib.inc
expect_checks 8
LIBRI=${LIBRI:-lib/libri.a}
LIBRI_LIBS=${LIBRI_LIBS:--lOpenEXRCore-3_1 -lpng16 -ltiff -lz -lmicrohttpd -lm -lpthread -ldl}
# shellcheck disable=SC2086
if "${CC:-cc}" $SAN -std=c11 -Wall -Wextra -Werror "$ROOT/examples/api/ao.c" -I"$ROOT/include" \
        "$ROOT/$LIBRI" $LIBRI_LIBS -o "$TMP/ao" 2>"$TMP/cc.err"; then
    pass ri_example_builds
else
    fail ri_example_builds "$(cat "$TMP/cc.err")"
fi
mkdir "$TMP/api" "$TMP/rib" "$TMP/back"
(cd "$TMP/api" && "$TMP/ao" -g 2>"$TMP/api.err"); api_rc=$?
(cd "$TMP/rib" && "$RENDRIB" "$SCENES/golden_ao.rib" 2>"$TMP/rib.err") || echo "  golden_ao.rib: $(cat "$TMP/rib.err")"
same() {  # NAME A B: files A and B have the same bytes
    if [ -s "$2" ] && cmp -s "$2" "$3"; then pass "$1"; else fail "$1" "$2 and $3 differ"; fi
}
same ri_ao_equals_rib "$TMP/api/golden_ao.exr" "$TMP/rib/golden_ao.exr"
same ri_ao_bent_equals_rib "$TMP/api/golden_ao_bent.exr" "$TMP/rib/golden_ao_bent.exr"

(cd "$TMP" && "$TMP/ao" -g x.rib 2>"$TMP/w.err") || echo "  ao -g x.rib: $(cat "$TMP/w.err")"
(cd "$TMP/back" && "$RENDRIB" "$TMP/x.rib" 2>"$TMP/back.err") || echo "  x.rib: $(cat "$TMP/back.err")"
same ri_written_rib_renders_same "$TMP/back/golden_ao.exr" "$TMP/api/golden_ao.exr"
same ri_written_rib_bent_renders_same "$TMP/back/golden_ao_bent.exr" "$TMP/api/golden_ao_bent.exr"

# One request a line: no comments, no version, no brackets, numbers as %.7g.
norm() {
    sed 's/#.*//; /^version /d; s/[][]/ /g' "$1" | tr '\n\t' '  ' | awk '{
        for (i = 1; i <= NF; i++) {
            t = $i
            if (t ~ /^-?[0-9.]+([eE][-+]?[0-9]+)?$/) t = sprintf("%.7g", t)
            if (t ~ /^[A-Z][A-Za-z]*$/) printf "%s%s", (i > 1 ? "\n" : ""), t
            else printf " %s", t
        }
        print ""
    }'
}
norm "$SCENES/golden_ao.rib" >"$TMP/a.norm"
norm "$TMP/x.rib" >"$TMP/b.norm"
if [ "$(wc -l <"$TMP/a.norm")" -gt 40 ] && diff "$TMP/a.norm" "$TMP/b.norm" >"$TMP/d"; then
    pass ri_written_rib_same_requests
else
    fail ri_written_rib_same_requests "$(head -n 20 "$TMP/d")"
fi
# a clean run says nothing and exits 0
if [ "$api_rc" = 0 ] && [ ! -s "$TMP/api.err" ]; then pass ri_renders_in_process
else fail ri_renders_in_process "exit $api_rc: $(cat "$TMP/api.err")"; fi
# README's example program builds and renders its sphere: matte Kd 0.8
# under a distant light of intensity 1 is 0.8 where it faces the light;
# its link line names every library the build links the API's programs with
awk '/^## The RenderMan C API/ { on = 1 } on && /^```$/ && c { exit } c { print } on && /^```c$/ { c = 1 }' \
    "$ROOT/README.md" >"$TMP/readme.c"
awk '/^## The RenderMan C API/ { on = 1 } on && /^cc sphere.c/ { c = 1 } c { print } c && !/\\$/ { exit }' \
    "$ROOT/README.md" >"$TMP/readme.cc"
for l in $LIBRI_LIBS; do
    grep -q -- "$l" "$TMP/readme.cc" || echo "README's cc line lacks $l"
done >"$TMP/readme.libs"
# shellcheck disable=SC2086
if [ -s "$TMP/readme.c" ] && [ -s "$TMP/readme.cc" ] && [ ! -s "$TMP/readme.libs" ] && "${CC:-cc}" $SAN "$TMP/readme.c" -I"$ROOT/include" "$ROOT/$LIBRI" $LIBRI_LIBS \
        -o "$TMP/readme" 2>"$TMP/cc2.err" && (cd "$TMP" && ./readme 2>"$TMP/readme.err") &&
    awk -v m="$(stat sphere.exr max)" 'BEGIN { exit !(m > 0.79 && m <= 0.8) }'; then
    pass ri_readme_example
else
    fail ri_readme_example "$(cat "$TMP/readme.libs" "$TMP/cc2.err" "$TMP/readme.err" 2>/dev/null)"
fi
