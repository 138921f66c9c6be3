# Display "framebuffer" served as a web page (render/webfb.h), in a real
# browser: headless Chromium loads the page while rendrib waits for it
# (Option "framebuffer" "wait"), receives every bucket as it lands and then
# the final image; its screenshot of the canvas is the frame's EXR (8 bits
# over black), and the value the page shows for a pixel is the EXR's. The
# URL is printed on start, the server listens on localhost only, "time per
# bucket" tints the buckets, and the display's file is still written (for
# batch runs) without the warning that there is no viewer. rendrib loads
# libmicrohttpd only when a framebuffer display starts, not with itself.
. tests/scripts/lib.inc
expect_checks 8
libs=$(ldd "$RENDRIB" 2>&1)
echo "$libs" | grep -q 'libc\.so' && ! echo "$libs" | grep -q libmicrohttpd &&
    pass webfb_library_loaded_on_demand || fail webfb_library_loaded_on_demand "$libs"
CHROMIUM=$(command -v chromium || command -v chromium-browser)
cat >"$TMP/busy.sl" <<'SL'
surface busy() { float x = s; uniform float i; for (i = 0; i < 40; i += 1) x += sin(x + i);
    Ci = Cs * (0.3 + 0.7 * t) + 0 * x; Oi = 1; }
SL
(cd "$TMP" && "$SLC" busy.sl)
cat >"$TMP/fb.rib" <<'RIB'
Format 64 48 1
Option "limits" "bucketsize" [16 16]
Option "framebuffer" "wait" [60]
PixelSamples 2 2
Display "fb.exr" "openexr" "rgba" "string exrpixeltype" "float"
Display "+fb" "framebuffer" "rgb"
Translate 0 0 5
WorldBegin
Color [0.9 0.5 0.2]
Surface "busy"
Sphere 1.6 -1.6 1.6 360
WorldEnd
RIB
# serve: renders fb.rib in the background; its URL in $url, its pid in $pid
serve() {
    (cd "$TMP" && exec "$RENDRIB" --searchpath "$TMP" fb.rib 2>"$TMP/err.$1") & pid=$!
    url=
    for i in $(seq 100); do
        url=$(sed -n 's|^rendrib: framebuffer: \(http://127.0.0.1:[0-9]*/\)$|\1|p' "$TMP/err.$1")
        [ -n "$url" ] && break
        sleep 0.1
    done
}
browse() {  # ARGS... URL: headless Chromium, at most 120 s
    timeout 120 "$CHROMIUM" --headless --no-sandbox --disable-gpu --force-device-scale-factor=1 \
        --force-color-profile=srgb --hide-scrollbars --user-data-dir="$TMP/profile" "$@" 2>/dev/null
}
if [ -z "$CHROMIUM" ]; then
    for c in webfb_url_printed webfb_localhost_only webfb_buckets_live webfb_page_value webfb_screenshot_is_exr \
        webfb_heat_map webfb_file_written_without_warning; do
        fail $c "no chromium (tools/install-deps.sh installs Debian's)"
    done
    exit 0
fi

serve dom
[ -n "$url" ] && pass webfb_url_printed || fail webfb_url_printed "$(cat "$TMP/err.dom")"
port=${url#http://127.0.0.1:}; port=${port%/}
# localhost only: the port is bound to 127.0.0.1, not to every address
grep -qE "^ *[0-9]+: 0+:$(printf '%04X' "$port") 0+:0000 0A" /proc/net/tcp /proc/net/tcp6 2>/dev/null &&
    fail webfb_localhost_only "port $port is open on every address" ||
    { grep -q "^ *[0-9]*: 0100007F:$(printf '%04X' "$port") 00000000:0000 0A" /proc/net/tcp &&
      pass webfb_localhost_only || fail webfb_localhost_only "$(cat /proc/net/tcp)"; }
dom=$(browse --virtual-time-budget=10000 --dump-dom "${url}?probe=32,20")
wait $pid; rc=$?
log=$(echo "$dom" | sed -n '/<pre id="log"/,/<\/pre>/p')
nb=$(echo "$log" | grep -c '^bucket [0-9]* [0-9]* [0-9]* [0-9]* [0-9]*/12$')
[ $rc -eq 0 ] && echo "$log" | grep -q 'frame 64 48' && [ "$nb" = 12 ] && echo "$log" | grep -q '^final$' &&
    [ "$(echo "$log" | grep '^bucket' | sed 's|.* \([0-9]*\)/12$|\1|' | tr '\n' ' ')" = "1 2 3 4 5 6 7 8 9 10 11 12 " ] &&
    pass webfb_buckets_live || fail webfb_buckets_live "status $rc, $nb buckets" "$log" "$(cat "$TMP/err.dom")"
shown=$(echo "$dom" | sed -n 's|.*<span id="value">32,20: \([^<]*\)</span>.*|\1|p')
exr=$("$IMGTOOL" pixel "$TMP/fb.exr" 32 20)
echo "$shown $exr" | awk '{ ok = NF == 8; for (c = 1; c <= 4; c++) { d = $c - $(c + 4); if (d < 0) d = -d;
    if (d > 5e-4 * ($(c + 4) > 1 ? $(c + 4) : 1)) ok = 0 } exit !ok }' && pass webfb_page_value ||
    fail webfb_page_value "page shows '$shown', fb.exr has '$exr'"

serve shot
browse --virtual-time-budget=10000 --window-size=400,300 --screenshot="$TMP/shot.png" "$url" >/dev/null
wait $pid
oiiotool "$TMP/shot.png" --ch R,G,B --cut 64x48+0+0 -o "$TMP/shot_c.png" 2>"$TMP/oerr" &&
    oiiotool "$TMP/fb.exr" --ch R,G,B --clamp:min=0:max=1 -d uint8 -o "$TMP/exr8.png" 2>>"$TMP/oerr" &&
    idiff -fail 0 "$TMP/shot_c.png" "$TMP/exr8.png" >"$TMP/idiff" 2>&1 && pass webfb_screenshot_is_exr ||
    fail webfb_screenshot_is_exr "$(cat "$TMP/oerr" "$TMP/idiff" "$TMP/err.shot")"
# ?heat=1: every bucket tinted by its time, from blue (quickest) to red
# (slowest): over the orange frame, where red exceeds blue in every bucket
# of the plain page, some bucket turns blue and some stays red.
serve heat
browse --virtual-time-budget=10000 --window-size=400,300 --screenshot="$TMP/heat.png" "${url}?heat=1" >/dev/null
wait $pid
oiiotool "$TMP/heat.png" --ch R,G,B --cut 64x48+0+0 -o "$TMP/heat_c.png" 2>"$TMP/oerr"
tints() {  # IMAGE: "blue" or "red" for each bucket, by its mean colour
    for y in 0 16 32; do for x in 0 16 32 48; do
        "$IMGTOOL" stats "$1" $x $y $((x + 16)) $((y + 16)) |
            awk '{ for (i = 1; i < NF; i++) v[$i] = $(i + 1); print (v["mean_b"] > v["mean_r"] ? "blue" : "red") }'
    done; done | sort | uniq -c | awk '{ printf "%s %s ", $1, $2 }'
}
plain=$(tints "$TMP/shot_c.png"); heat=$(tints "$TMP/heat_c.png")
[ "$plain" = "12 red " ] && echo "$heat" | grep -q "blue" && echo "$heat" | grep -q "red" && pass webfb_heat_map ||
    fail webfb_heat_map "plain page: $plain; heat map: $heat" "$(cat "$TMP/oerr" "$TMP/err.heat")"
[ -f "$TMP/fb.tif" ] && ! grep -q "no viewer" "$TMP/err.dom" && pass webfb_file_written_without_warning ||
    fail webfb_file_written_without_warning "$(ls "$TMP")" "$(cat "$TMP/err.dom")"
