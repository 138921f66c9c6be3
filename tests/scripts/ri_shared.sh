# lib/libri.so, the C API as a shared library: examples/api/ao.c links it
# with -lri alone (the libraries it uses come with it) and renders
# examples/ao's scene at the golden test's size to the bytes rendrib
# renders from tests/scenes/golden_ao.rib; the library exports the API
# (Ri calls, RI_ tokens) and nothing of the renderer inside.
. tests/scripts/lib.inc
expect_checks 3
LIBRI_SO=${LIBRI_SO:-lib/libri.so}
libdir=$(dirname "$ROOT/$LIBRI_SO")
# shellcheck disable=SC2086
if "${CC:-cc}" $SAN -std=c11 -Wall -Wextra -Werror "$ROOT/examples/api/ao.c" -I"$ROOT/include" \
        -L"$libdir" -Wl,-rpath,"$libdir" -lri -o "$TMP/ao" 2>"$TMP/cc.err" &&
    ldd "$TMP/ao" | grep -q "$libdir/libri.so"; then
    pass ri_shared_links
else
    fail ri_shared_links "$(cat "$TMP/cc.err")" "$(ldd "$TMP/ao" 2>&1 | grep libri)"
fi
mkdir "$TMP/api" "$TMP/rib"
(cd "$TMP/api" && "$TMP/ao" -g 2>"$TMP/api.err") || echo "  ao -g: $(cat "$TMP/api.err")"
(cd "$TMP/rib" && "$RENDRIB" "$SCENES/golden_ao.rib" 2>"$TMP/rib.err") || echo "  golden_ao.rib: $(cat "$TMP/rib.err")"
if [ -s "$TMP/api/golden_ao_bent.exr" ] && cmp -s "$TMP/api/golden_ao.exr" "$TMP/rib/golden_ao.exr" &&
    cmp -s "$TMP/api/golden_ao_bent.exr" "$TMP/rib/golden_ao_bent.exr"; then
    pass ri_shared_renders_as_rib
else
    fail ri_shared_renders_as_rib "the images of ao linked with libri.so differ from rendrib's"
fi
nm -D --defined-only "$ROOT/$LIBRI_SO" | awk '{ print $3 }' | grep -v '^Ri\|^RI_' >"$TMP/extra"
n=$(nm -D --defined-only "$ROOT/$LIBRI_SO" | grep -c ' Ri')
if [ "$n" -gt 150 ] && [ ! -s "$TMP/extra" ]; then
    pass ri_shared_exports_api_only
else
    fail ri_shared_exports_api_only "$n Ri symbols; others: $(head -n 5 "$TMP/extra" | tr '\n' ' ')"
fi
