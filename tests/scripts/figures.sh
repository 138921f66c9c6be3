# make figures: tools/figures.sh renders every line of figures/figures.list
# (here --quick: a quarter of the resolution, one sample a pixel) and the
# page shows exactly those figures: each listed id renders its image, has
# one section of the page with that image, its caption and its render
# time, and the page shows nothing that is not listed.
. tests/scripts/lib.inc
expect_checks 3
LIST="$ROOT/figures/figures.list"
grep -v '^#' "$LIST" | grep -v '^ *$' | awk -F'|' '{ gsub(/ /, "", $1); gsub(/ /, "", $3); print $1, $3 }' > "$TMP/ids"
if BIN=$BIN sh tools/figures.sh --quick -o "$TMP/fig" 2>"$TMP/err"; then
    bad=""
    while read -r id image; do
        [ -s "$TMP/fig/$id/$image" ] && grep -q "^wall .* ok 1 " "$TMP/fig/$id/stats" || bad="$bad $id"
    done < "$TMP/ids"
    [ -z "$bad" ] && [ -s "$TMP/ids" ] && pass figures_all_render || fail figures_all_render "not rendered:$bad"
else
    fail figures_all_render "$(grep 'failed' "$TMP/err")"
fi
page="$TMP/fig/index.html"
bad=""
while read -r id image; do
    caption=$(awk -F'|' -v id="$id" '{ k = $1; gsub(/ /, "", k) } k == id { c = $6; sub(/^ */, "", c); print substr(c, 1, 30) }' "$LIST" |
        sed 's/&/\&amp;/g; s/</\&lt;/g; s/>/\&gt;/g')
    [ "$(grep -c "<section id=\"$id\">" "$page")" = 1 ] && grep -q "<img src=\"$id/$image\"" "$page" &&
        grep -qF "$caption" "$page" || bad="$bad $id"
done < "$TMP/ids"
[ -z "$bad" ] && pass figures_page_shows_each || fail figures_page_shows_each "missing or twice:$bad"
shown=$(sed -n 's/.*<section id="\([^"]*\)">.*/\1/p' "$page" | sort)
listed=$(awk '{ print $1 }' "$TMP/ids" | sort)
[ "$shown" = "$listed" ] && [ "$(grep -c '<p class="time">[0-9.]* s in all' "$page")" = "$(wc -l < "$TMP/ids")" ] &&
    pass figures_page_only_listed || fail figures_page_only_listed "shown: $shown" "listed: $listed"
