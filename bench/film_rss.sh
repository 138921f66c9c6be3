#!/bin/sh
# film_rss.sh RENDRIB [BASELINE]: the peak resident memory of a frame at
# 1K, 2K and 4K (1024, 2048 and 4096 pixels square), as /usr/bin/time -f %M
# reports it, for rendrib and, when given, a baseline rendrib (another
# build), with their ratio. The frame: a sphere under the default surface,
# 1 sample a pixel, shading rate 4, two threads, written as a half RGBA
# EXR with a float Z and one output variable (N) EXR: the film's 4 + 1 + 3
# floats a pixel, and what the displays keep besides. (Only EXR, which
# OpenEXRCore writes: a TIFF, PNG or zfile display loads OpenImageIO, whose
# ~130 MB would hide the film's share.)
# The machine's CPU is printed first (memory does not depend on it, time
# does).
set -e
[ -x "$1" ] || { echo "usage: film_rss.sh RENDRIB [BASELINE_RENDRIB]" >&2; exit 1; }
abs() { echo "$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"; }
new=$(abs "$1") base=${2:+$(abs "$2")}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
grep -m1 "model name" /proc/cpuinfo || true
printf '%-6s %14s' size "rendrib (MB)"
[ -n "$base" ] && printf ' %14s %8s' "baseline (MB)" ratio
echo
for n in 1024 2048 4096; do
    cat >"$tmp/f.rib" <<RIB
Format $n $n 1
PixelSamples 1 1
ShadingRate 4
Option "render" "threads" [2]
Display "beauty.exr" "openexr" "rgbaz"
Display "+N.exr" "openexr" "N"
Projection "perspective" "fov" [40]
WorldBegin
Translate 0 0 5
Sphere 1.5 -1.5 1.5 360
WorldEnd
RIB
    rss() { (cd "$tmp" && /usr/bin/time -f %M "$1" f.rib 2>&1 >/dev/null | tail -n 1); }
    a=$(rss "$new")
    printf '%-6s %14.1f' "$n" "$(echo "$a" | awk '{ print $1 / 1024 }')"
    if [ -n "$base" ]; then
        b=$(rss "$base")
        printf ' %14.1f %8.3f' "$(echo "$b" | awk '{ print $1 / 1024 }')" \
            "$(awk -v a="$a" -v b="$b" 'BEGIN { print a / b }')"
    fi
    echo
done
