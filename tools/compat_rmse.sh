#!/bin/bash
# Image agreement over a compat run: for each scene that rendered and was
# shipped with an image its own renderer made (the pairs of OUT/compat.log),
# the RMS difference of the two pictures after matching gamma, one line a
# scene, worst first, in OUT/rmse.txt:
#   rmse <tab> gamma <tab> scene <tab> our image <tab> shipped image
# and both pictures side by side (ours left) in OUT/rmse/KEY.png.
#
#   tools/compat_rmse.sh [-w width] OUT
#
# Both images are read by OpenImageIO's oiiotool, reduced to their first
# three channels (a grey image's one channel thrice; alpha is dropped, our
# colours being premultiplied, as over black) and resized to the shipped
# image's shape, at most `width` pixels wide (320 unless set). Ours is
# then raised to 1/gamma for gamma 1, 2.2 and 1/2.2 (book figures are often
# gamma-encoded, renderers' own files linear), and the smallest RMS error
# over the three channels, values 0..1, is the scene's figure. Pictures of
# other shapes are compared squeezed to the shipped shape and marked so, and
# a scene whose log says it could not read maps is marked with their names
# (its picture cannot agree), and one that gave its shaders parameters they
# lack with the first few (shader.parameter): a shader of that name from
# elsewhere in the corpus may not be the one it was rendered with.
set -u
W=320
while getopts "w:" opt; do
    case $opt in
    w) W=$OPTARG ;;
    *) echo "usage: compat_rmse.sh [-w width] OUT" >&2; exit 2 ;;
    esac
done
shift $((OPTIND - 1))
if [ $# -ne 1 ] || [ ! -d "$1/res/pair" ]; then
    echo "usage: compat_rmse.sh [-w width] OUT (the output folder of a compat run)" >&2
    exit 2
fi
OUT=$(cd "$1" && pwd)
OIIO=${OIIOTOOL:-oiiotool}
command -v "$OIIO" >/dev/null || { echo "compat_rmse.sh: needs oiiotool (openimageio-tools)" >&2; exit 2; }

# The width, height and channel count of an image, or nothing.
shape() { "$OIIO" --wildcardoff --info "$1" 2>/dev/null | sed -nE '1s/.*: *([0-9]+) x +([0-9]+), ([0-9]+) channel.*/\1 \2 \3/p'; }
# The oiiotool arguments that make an image three channels.
rgb() { if [ "$1" -ge 3 ]; then echo "--ch 0,1,2"; else echo "--ch 0,0,0"; fi; }

rm -rf "$OUT/rmse" && mkdir -p "$OUT/rmse"
: >"$OUT/rmse.tmp"
for pair in "$OUT"/res/pair/*; do
    [ -e "$pair" ] || continue
    k=${pair##*/}
    IFS=$'\t' read -r scene shipped <"$pair"
    IFS=$'\t' read -r st _ ours <"$OUT/res/rib/$k"
    [ "$st" = ok ] && [ -f "$ours" ] || continue
    read -r rw rh rc <<<"$(shape "$shipped")"
    read -r ow oh oc <<<"$(shape "$ours")"
    if [ -z "${rc:-}" ] || [ -z "${oc:-}" ]; then
        printf 'unreadable\t-\t%s\t%s\t%s\n' "$scene" "$ours" "$shipped" >>"$OUT/rmse.tmp"
        continue
    fi
    w=$rw h=$rh
    if [ "$w" -gt "$W" ]; then h=$(( (h * W + w / 2) / w )); w=$W; fi
    [ "$h" -ge 1 ] || h=1
    note=
    [ $((ow * rh)) -ne $((oh * rw)) ] && note=" (shapes differ: ${ow}x$oh against ${rw}x$rh)"
    maps=$(grep -hoE "cannot read map '[^']+'" "$OUT/scenes/$k/.log" 2>/dev/null | cut -d"'" -f2 | sort -u | head -n 3 | tr '\n' ' ')
    [ -n "$maps" ] && note="$note (maps it could not read: ${maps% })"
    lack=$(sed -nE "s/.*shader '([^']+)' has no parameter '([^']+)'.*/\1.\2/p" "$OUT/scenes/$k/.log" 2>/dev/null |
        sort -u | head -n 3 | tr '\n' ' ')
    [ -n "$lack" ] && note="$note (parameters its shaders lack, so perhaps not its own shaders: ${lack% })"
    best= bg=
    for g in 1 2.2 0.454545; do
        e=$("$OIIO" --wildcardoff "$ours" $(rgb "$oc") --resize "${w}x$h" --powc "$(awk -v g=$g 'BEGIN { printf "%g", 1 / g }')" \
                "$shipped" $(rgb "$rc") --resize "${w}x$h" --diff 2>&1 |
            sed -nE -e 's/.*RMS error = ([0-9.eE+-]+).*/\1/p' -e 's/^PASS$/0/p' | head -n 1)
        [ -n "$e" ] || continue
        if [ -z "$best" ] || awk -v a="$e" -v b="$best" 'BEGIN { exit !(a < b) }'; then best=$e bg=$g; fi
    done
    if [ -z "$best" ]; then
        printf 'unreadable\t-\t%s\t%s\t%s\n' "$scene" "$ours" "$shipped" >>"$OUT/rmse.tmp"
        continue
    fi
    printf '%.4f\t%s\t%s\t%s\t%s%s\n' "$best" "$bg" "$scene" "$ours" "$shipped" "$note" >>"$OUT/rmse.tmp"
    "$OIIO" --wildcardoff "$ours" $(rgb "$oc") --resize "${w}x$h" --powc "$(awk -v g=$bg 'BEGIN { printf "%g", 1 / g }')" \
        "$shipped" $(rgb "$rc") --resize "${w}x$h" --mosaic 2x1 -d uint8 -o "$OUT/rmse/$k.png" 2>/dev/null
done
sort -t$'\t' -k1,1gr "$OUT/rmse.tmp" >"$OUT/rmse.txt" && rm -f "$OUT/rmse.tmp"
n=$(grep -cv '^unreadable' "$OUT/rmse.txt")
med=$(grep -v '^unreadable' "$OUT/rmse.txt" | cut -f1 | sort -g | awk '{ v[NR] = $1 } END { if (NR) print v[int((NR + 1) / 2)]; else print "-" }')
under=$(grep -v '^unreadable' "$OUT/rmse.txt" | awk -F'\t' '$1 < 0.05' | wc -l)
echo "rmse: $n pairs compared (median $med, $under under 0.05; $(grep -c '^unreadable' "$OUT/rmse.txt") unreadable), per scene in $OUT/rmse.txt"
