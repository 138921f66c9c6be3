#!/bin/sh
# envstored.sh [WIDTH]: what storing an environment map's convolved tables
# ahead of time (render/texture.h) costs and saves, on the detailed sky of
# tests/scenes/skies.sl at WIDTH x WIDTH/2 (default 1024). For the
# irradiance table, the 26 glossy levels and the 24 blur levels: the CPU
# time (user + system, /usr/bin/time) MakeLatLongEnvironment takes with
# and without storing them and the size of MAP.envconv; then the CPU time
# of a one-pixel render whose shader makes one lookup, irradiance, glossy
# at m = 0.3 (two levels) and at m = 0.02 (the narrowest) or blurred at
# 0.1, with the tables stored and without (convolved at the first
# lookup). CPU time, not elapsed, so a busy machine shows less; the
# renders' shared start-up (OpenImageIO, the shader) is in every figure.
# Run from the top of the tree after make; the machine's CPU is printed
# first.
set -e
W=${1:-1024}
H=$((W / 2))
root=$(pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
grep -m1 "model name" /proc/cpuinfo || true
cd "$tmp"
cat > look.sl <<'SL'
surface look(string envMap = ""; float kind = 0; float v = 0)
{
    vector n = vector(0, 0, 1);
    if (kind == 0)
        Ci = color environment(envMap, n, "irradiance", 1);
    else if (kind == 1)
        Ci = color environment(envMap, n, "glossy", v);
    else
        Ci = color environment(envMap, n, "blur", v);
    Oi = 1;
}
SL
"$root/bin/slc" "$root/tests/scenes/skies.sl" look.sl
"$root/bin/slshade" -g $W $H -param kind 3 -o Ci sky.exr skies.slo
cpu() { /usr/bin/time -f "%U %S" -o t "$@" >/dev/null 2>&1; awk '{ printf "%.2f", $1 + $2 }' t; }
make_map() {
    echo "MakeLatLongEnvironment \"sky.exr\" \"$1\" \"gaussian\" 1 1 $2" > make.rib
    cpu "$root/bin/rendrib" make.rib
}
echo "map ${W} x ${H}: make (CPU s), MAP.envconv (bytes)"
printf '  plain          %6s s\n' "$(make_map plain.tx '"irradiance" [0]')"
printf '  + irradiance   %6s s  %10s\n' "$(make_map irr.tx '')" "$(wc -c < irr.tx.envconv)"
printf '  + glossy       %6s s  %10s\n' "$(make_map gl.tx '"irradiance" [0] "glossy" [1]')" "$(wc -c < gl.tx.envconv)"
printf '  + blur         %6s s  %10s\n' "$(make_map bl.tx '"irradiance" [0] "blur" [1]')" "$(wc -c < bl.tx.envconv)"
printf '  map itself               %10s\n' "$(wc -c < plain.tx)"
look() {
    cat > r.rib <<RIB
Format 1 1 1
PixelSamples 1 1
Display "r.exr" "openexr" "rgba"
Projection "orthographic"
WorldBegin
  Surface "look" "string envMap" ["$1"] "float kind" [$2] "float v" [$3]
  Polygon "P" [-1 -1 1  1 -1 1  1 1 1  -1 1 1]
WorldEnd
RIB
    cpu "$root/bin/rendrib" r.rib
}
echo "one-pixel render, one lookup (CPU s): stored / convolved at the first lookup"
printf '  irradiance       %6s / %6s\n' "$(look irr.tx 0 0)" "$(look plain.tx 0 0)"
printf '  glossy m = 0.3   %6s / %6s\n' "$(look gl.tx 1 0.3)" "$(look plain.tx 1 0.3)"
printf '  glossy m = 0.02  %6s / %6s\n' "$(look gl.tx 1 0.02)" "$(look plain.tx 1 0.02)"
printf '  blur 0.1         %6s / %6s\n' "$(look bl.tx 2 0.1)" "$(look plain.tx 2 0.1)"
printf '  plain lookup     %6s\n' "$(look plain.tx 2 0)"
