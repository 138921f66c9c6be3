#!/bin/sh
# figures.sh: renders every figure of figures/figures.list and writes one
# HTML page showing them, each with its chapter figure, caption, render
# time, where that time went (rendrib --stats, summed over the figure's
# renders) and the RIB, shaders and command that made it.
#
#   sh tools/figures.sh [--quick] [-o DIR] [-l LIST]   (from the top of the tree, after make)
#
# BIN (default bin) names the folder of the built tools; LIST defaults to
# figures/figures.list.
# Each figure renders in DIR/ID/ (default build/figures) from copies of its
# files, with bin/ on the PATH; DIR/ID/stats holds its times, DIR/index.html
# is the page. --quick renders every RIB at a quarter of its resolution
# with one sample a pixel (the test of the list and the page). Exits 1
# when a figure fails (the page still shows the rest and names it).
set -u
OUT=build/figures
QUICK=0
LIST=
while [ $# -gt 0 ]; do
    case $1 in
        --quick) QUICK=1 ;;
        -o) OUT=$2; shift ;;
        -l) LIST=$(cd "$(dirname "$2")" && pwd)/$(basename "$2"); shift ;;
        *) echo "usage: sh tools/figures.sh [--quick] [-o DIR] [-l LIST]" >&2; exit 2 ;;
    esac
    shift
done
ROOT=$(pwd)
LIST=${LIST:-$ROOT/figures/figures.list}
BIN=${BIN:-bin}
[ -x "$ROOT/$BIN/rendrib" ] || { echo "figures.sh: run make first (no $BIN/rendrib)" >&2; exit 2; }
mkdir -p "$OUT" && OUT=$(cd "$OUT" && pwd)
PATH="$ROOT/$BIN:$PATH"
export PATH

html() { sed 's/&/\&amp;/g; s/</\&lt;/g; s/>/\&gt;/g'; }
now() { date +%s.%N; }

failed=0
rows="$OUT/rows.html"
: > "$rows"
grep -v '^#' "$LIST" | grep -v '^ *$' > "$OUT/list"
while IFS='|' read -r id fig image files cmd caption; do
    id=$(echo $id); fig=$(echo $fig); image=$(echo $image); cmd=$(echo "$cmd" | sed 's/^ *//; s/ *$//')
    caption=$(echo "$caption" | sed 's/^ *//; s/ *$//')
    dir="$OUT/$id"
    rm -rf "$dir" && mkdir -p "$dir"
    for f in $files; do
        cp "$ROOT/$f" "$dir/" || failed=1
    done
    if [ "$QUICK" = 1 ]; then
        for r in "$dir"/*.rib; do
            [ -e "$r" ] || continue
            awk '$1 == "Format" { $2 = int($2 / 4); $3 = int($3 / 4) } $1 == "PixelSamples" { $2 = 1; $3 = 1 } { print }' \
                "$r" > "$r.q" && mv "$r.q" "$r"
        done
    fi
    echo "figure $id: $cmd" >&2
    t0=$(now)
    (cd "$dir" && sh -c "$cmd") > "$dir/log" 2>&1
    rc=$?
    t1=$(now)
    ok=1
    if [ "$rc" != 0 ] || [ ! -s "$dir/$image" ]; then
        ok=0; failed=1
        echo "figures.sh: figure $id failed (exit $rc; see $dir/log)" >&2
    fi
    # the times of its renders, summed: rendrib --stats prints one line a frame
    awk -v wall="$(echo "$t1 $t0" | awk '{ print $1 - $2 }')" -v ok="$ok" '
        /time \(s\):/ { for (i = 1; i < NF; i++) if ($i ~ /^(parse|bvh|dice|shade|trace|texture|hide|filter|output|total)$/) t[$i] += $(i + 1); frames++ }
        /rays cast/ { rays += $3 }
        END { printf "wall %.3f frames %d rays %d ok %d", wall, frames, rays, ok
              n = split("parse bvh dice shade trace texture hide filter output total", k, " ")
              for (i = 1; i <= n; i++) printf " %s %.3f", k[i], t[k[i]]
              printf "\n" }' "$dir/log" > "$dir/stats"
    {
        echo "<section id=\"$id\">"
        if [ "$ok" = 1 ]; then
            echo "<img src=\"$id/$image\" alt=\"$id\">"
        else
            echo "<p class=\"fail\">did not render: see $id/log</p>"
        fi
        echo "<h2>Figure $fig <small>($id)</small></h2>"
        echo "<p>$(echo "$caption" | html)</p>"
        awk '{ for (i = 1; i < NF; i += 2) v[$i] = $(i + 1) }
             END { other = v["shade"] - v["trace"] - v["texture"]
                   printf "<p class=\"time\">%.2f s in all (%d frame%s; %d rays). rendrib, summed over threads: dice %.2f s, shade %.2f s (of which trace %.2f s, texture %.2f s), hide %.2f s, filter %.2f s</p>\n",
                          v["wall"], v["frames"], v["frames"] == 1 ? "" : "s", v["rays"], v["dice"], v["shade"], v["trace"], v["texture"], v["hide"], v["filter"] }' "$dir/stats"
        printf '<p class="src">'
        for f in $files; do b=$(basename "$f"); printf '<a href="%s/%s">%s</a> ' "$id" "$b" "$b"; done
        printf '</p>\n<pre>%s</pre>\n</section>\n' "$(echo "$cmd" | html)"
    } >> "$rows"
done < "$OUT/list"

{
    cat <<'HEAD'
<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>Production-Ready Global Illumination: the figures</title>
<style>
body { font-family: sans-serif; max-width: 60em; margin: 1em auto; }
section { display: inline-block; vertical-align: top; width: 27em; margin: 0 1em 2em 0; }
img { image-rendering: pixelated; width: 26em; border: 1px solid #888; }
h2 { font-size: 1em; margin: 0.3em 0; } p { margin: 0.3em 0; font-size: 0.9em; }
.time { color: #555; } .fail { color: #b00; } pre { font-size: 0.75em; white-space: pre-wrap; }
</style></head><body>
<h1>Production-Ready Global Illumination: the figures</h1>
<p>Each technique of Hayden Landis's chapter (SIGGRAPH 2002 course 16), rendered by rendrib from the RIB
and shaders linked under it with the command shown. Times are elapsed wall-clock seconds of the whole
command on the machine that made this page; the breakdown comes from <code>rendrib --stats</code>.</p>
HEAD
    [ "$QUICK" = 1 ] && echo "<p>Quick run: every RIB at a quarter of its resolution, one sample a pixel.</p>"
    cat "$rows"
    echo "</body></html>"
} > "$OUT/index.html"
rm -f "$rows"
echo "figures.sh: wrote $OUT/index.html" >&2
exit $failed
