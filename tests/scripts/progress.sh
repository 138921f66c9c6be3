# rendrib --progress and Option "statistics" "progress" [1]: away from a
# terminal, one plain line each time another tenth of the frame's buckets
# is done, in order whatever the threads, with the time elapsed and the
# estimate of what is left (the elapsed time scaled by the buckets to come);
# on a terminal (script(1) gives one) one bar redrawn in place; nothing
# without either. A crop window counts only its buckets.
. tests/scripts/lib.inc
expect_checks 7
cat >"$TMP/busy.sl" <<'SL'
surface busy() { float x = s; uniform float i; for (i = 0; i < 3000; i += 1) x += sin(x + i); Ci = Cs + 0 * x; Oi = 1; }
SL
(cd "$TMP" && "$SLC" busy.sl) || fail progress_setup "slc failed"
scene() {  # SURFACE OPTIONS...: a 64x64 frame of 16 buckets
    surf=$1; shift
    cat <<RIB
Format 64 64 1
Option "limits" "bucketsize" [16 16]
$*
Display "p.exr" "openexr" "rgba"
Translate 0 0 5
WorldBegin
Surface "$surf"
Sphere 1.5 -1.5 1.5 360
WorldEnd
RIB
}
scene busy >"$TMP/busy.rib"
scene matte >"$TMP/p.rib"
scene matte 'Option "statistics" "progress" [1]' >"$TMP/opt.rib"
scene matte 'CropWindow 0 0.5 0 0.5' >"$TMP/crop.rib"
run() { (cd "$TMP" && "$RENDRIB" --searchpath "$TMP" "$@" 2>&1 >/dev/null); }
want="12 2 16
25 4 16
31 5 16
43 7 16
50 8 16
62 10 16
75 12 16
81 13 16
93 15 16
100 16 16"
# the "N% (D of T buckets)" figures of the plain lines
figures() { sed -n 's/^rendrib: [^ ]*: \([0-9]*\)% (\([0-9]*\) of \([0-9]*\) buckets), .*/\1 \2 \3/p'; }

out=$(run --progress busy.rib)
[ "$(echo "$out" | figures)" = "$want" ] && ! echo "$out" | grep -q "$(printf '\r')" &&
    [ "$(echo "$out" | grep -c 'buckets')" = 10 ] && pass progress_plain_lines ||
    fail progress_plain_lines "$out"

# The estimate: left = elapsed (T - D) / D, each printed to 0.1 s; the last
# says 0 (the busy shader takes some tenths of a second).
echo "$out" | awk '/ buckets\), / { d = $4; sub(/\(/, "", d); t = $6; e = $8; l = $12
        want = e * (t - d) / d; tol = 0.05 * (t - d) / d + 0.051; n++
        if (l - want > tol || want - l > tol || e < last) bad = bad " " $0; last = e; final = l }
    END { if (n != 10 || final != "0.0" || last < 0.1 || bad != "") { print "bad:" bad; exit 1 } }' >"$TMP/est" &&
    pass progress_estimate || fail progress_estimate "$(cat "$TMP/est")" "$out"

out=$(run p.rib)
echo "$out" | grep -q 'buckets' && fail progress_off_by_default "$out" || pass progress_off_by_default

out=$(run opt.rib)
[ "$(echo "$out" | figures)" = "$want" ] && pass progress_option || fail progress_option "$out"

out=$(run --progress -t 2 p.rib)
[ "$(echo "$out" | figures)" = "$want" ] && pass progress_two_threads_in_order || fail progress_two_threads_in_order "$out"

out=$(run --progress crop.rib)
[ "$(echo "$out" | figures)" = "25 1 4
50 2 4
75 3 4
100 4 4" ] && pass progress_crop_window || fail progress_crop_window "$out"

# On a terminal: the bar, redrawn after a carriage return, ends full at 100%
# with a newline; no plain lines.
if command -v script >/dev/null 2>&1; then
    (cd "$TMP" && script -qec "'$RENDRIB' --searchpath '$TMP' --progress p.rib" /dev/null >"$TMP/tty" 2>&1)
    full=$(printf '\rrendrib: p.rib [##############################] 100%%  16/16 buckets  ')
    grep -qF "$full" "$TMP/tty" && grep -q "$(printf '\r')rendrib: p.rib \[#*-*\] " "$TMP/tty" &&
        ! grep -q '% (.* buckets)' "$TMP/tty" && grep -q "done in" "$TMP/tty" && pass progress_terminal_bar ||
        fail progress_terminal_bar "$(cat -v "$TMP/tty")"
else
    fail progress_terminal_bar "script(1) from util-linux is needed to give rendrib a terminal"
fi
