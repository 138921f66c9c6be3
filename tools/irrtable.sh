#!/bin/sh
# irrtable.sh: the diffuse light of an environment map, the chapter's
# stand-in (section 5.4.3: one lookup along the normal blurred 25-30%)
# against environment(map, N, "irradiance", 1), both measured against the
# exact E(N)/pi of the map (reportcalc irradiance: the sum over every
# texel), on the four maps of tests/scenes/skies.sl at 512 x 256: a
# smooth sky L = 1 + z, a 5-degree sun at 50x and at 1000x, a detailed
# outdoor map. The errors are over the sphere of normals (96 x 48
# directions at the texel centres of a lat-long grid, each weighted by its
# solid angle; none of them on a node of the 128 x 64 table the exact mode
# interpolates): the relative RMS (RMS error / RMS irradiance) and, in
# parentheses, the largest relative error of one direction. The blurred
# lookup is the one of shaders/ambenvlight.sl ("filter" "gaussian"); the
# best blur is the smallest error over a sweep of blurs.
#
#   sh tools/irrtable.sh [-o DIR]    (from the top of the tree, after make)
#
# Prints the table (Markdown) on stdout and writes it, with every image it
# measured, to DIR (default: a temporary folder, removed). BIN names the
# built tools (default bin).
set -eu
OUT=
while [ $# -gt 0 ]; do
    case $1 in
        -o) OUT=$2; shift ;;
        *) echo "usage: sh tools/irrtable.sh [-o DIR]" >&2; exit 2 ;;
    esac
    shift
done
ROOT=$(pwd)
B=${BIN:-bin}
case $B in /*) ;; *) B="$ROOT/$B" ;; esac
[ -x "$B/slshade" ] && [ -x "$B/reportcalc" ] && [ -x "$B/slc" ] ||
    { echo "irrtable.sh: run make first" >&2; exit 2; }
if [ -z "$OUT" ]; then
    OUT=$(mktemp -d)
    trap 'rm -rf "$OUT"' EXIT
fi
mkdir -p "$OUT" && cd "$OUT"
cat > look.sl <<'SL'
/* The map looked up along the directions of a lat-long grid's texel
 * centres: its diffuse light (irr 1) or blurred by "blur". */
surface look(string envMap = ""; float blur = 0; float irr = 0;)
{
    float phi = 2 * PI * s, theta = PI * t;
    vector d = vector(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta));
    if (irr != 0)
        Ci = color environment(envMap, d, "irradiance", 1);
    else
        Ci = color environment(envMap, d, "blur", blur, "filter", "gaussian");
    Oi = 1;
}
SL
"$B/slc" "$ROOT/tests/scenes/skies.sl" look.sl >/dev/null
pct() { awk -v v="$1" 'BEGIN { printf "%.1f%%", 100 * v }'; }
pct3() { awk -v v="$1" 'BEGIN { printf "%.3f%%", 100 * v }'; }
rel() { "$B/reportcalc" latlong-rmse "$1" "$2" | awk '{ print $2 }'; }
worst() { "$B/reportcalc" latlong-max "$1" "$2"; }
{
echo "| map | blur 0.25 rel RMS | blur 0.3 rel RMS (max) | best blur (its RMS) | \"irradiance\" rel RMS (max) |"
echo "|---|---|---|---|---|"
k=0
for name in "smooth sky, L = 1 + z" "sky with a 5° sun at 50x" "the same sun at 1000x" "a detailed outdoor map"; do
    "$B/slshade" -g 512 256 -param kind $k -o Ci sky$k.exr skies.slo >/dev/null
    "$B/reportcalc" irradiance sky$k.exr 96 48 truth$k.exr
    : > blur$k.dat
    for b in 0.1 0.15 0.2 0.25 0.3 0.35 0.375 0.4 0.45 0.5 0.55 0.6 0.7 0.8; do
        "$B/slshade" -g 96 48 -param envMap sky$k.exr -param blur $b -o Ci look${k}_$b.exr look.slo >/dev/null
        echo "$b $(rel look${k}_$b.exr truth$k.exr)" >> blur$k.dat
    done
    "$B/slshade" -g 96 48 -param envMap sky$k.exr -param irr 1 -o Ci exact$k.exr look.slo >/dev/null
    b25=$(awk '$1 == 0.25 { print $2 }' blur$k.dat)
    b30=$(awk '$1 == 0.3 { print $2 }' blur$k.dat)
    best=$(sort -k2 -g blur$k.dat | head -1)
    echo "| $name | $(pct "$b25") | $(pct "$b30") ($(pct "$(worst look${k}_0.3.exr truth$k.exr)")) |" \
        "$(echo "$best" | awk '{ print $1 }') ($(pct "$(echo "$best" | awk '{ print $2 }')")) |" \
        "$(pct3 "$(rel exact$k.exr truth$k.exr)") ($(pct3 "$(worst exact$k.exr truth$k.exr)")) |"
    k=$((k + 1))
done
} | tee table.md
