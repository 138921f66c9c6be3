# Memory follows the buckets in flight, not the frame: the film streams its
# rows to the displays band by band, so frames whose whole film would not
# fit render in a process held to little memory (ulimit -v; under
# AddressSanitizer, whose shadow memory needs more address space, one
# allocation is held to a size the whole film's would pass instead).
# Held whole, the middle one of three frames, 16384 x 16384 (5.4 GB of
# film) with a small CropWindow, would be refused as out of memory; here
# it renders in 1 GB and writes its pixels, and --stats says the film held
# two bands at most. A 2048 x 2048 frame with eight output variables (400
# MB held whole) writes all nine images in 450 MB.
. tests/scripts/lib.inc
expect_checks 5
frame() {   # number, size, crop window
    printf 'FrameBegin %s\nFormat %s %s 1\nCropWindow %s\nDisplay "f%s.exr" "openexr" "rgba"\nWorldBegin\nSphere 1 -1 1 360\nWorldEnd\nFrameEnd\n' \
        "$1" "$2" "$2" "$3" "$1"
}
{ frame 1 16 "0 1 0 1"; frame 2 16384 "0.5 0.502 0.5 0.502"; frame 3 16 "0 1 0 1"; } > "$TMP/big.rib"
limited() {   # KB of address space, MB of one allocation under ASan, RIB file
    case "$SAN" in
    *address*)
        (cd "$TMP" && ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}allocator_may_return_null=1:max_allocation_size_mb=$2" \
            "$RENDRIB" --stats -t 2 "$3" 2>err) ;;
    *)
        (cd "$TMP" && ulimit -v "$1" && "$RENDRIB" --stats -t 2 "$3" 2>err) ;;
    esac
}
limited 1000000 200 big.rib; rc=$?
[ $rc -eq 0 ] && pass big_format_renders_in_1GB || fail big_format_renders_in_1GB "status $rc" "$(cat "$TMP/err")"
[ -s "$TMP/f1.exr" ] && [ -s "$TMP/f2.exr" ] && [ -s "$TMP/f3.exr" ] && pass big_format_frames_written ||
    fail big_format_frames_written "$(ls "$TMP")"
# the middle frame's crop spans 2 bands of 32 rows, 16384 pixels of 5 floats
held=$(grep "film held" "$TMP/err" | sed -n 2p | awk '{ print $3 }')
[ -n "$held" ] && [ "$held" -le $((2 * 16384 * 32 * 20)) ] && [ "$held" -gt 0 ] &&
    pass big_format_holds_two_bands || fail big_format_holds_two_bands "held: $held" "$(grep 'film held' "$TMP/err")"
{ printf 'Format 2048 2048 1\nPixelSamples 1 1\nCropWindow 0 1 0 0.05\nDisplay "beauty.exr" "openexr" "rgba"\n'
  for v in N P Ng dPdu dPdv Cs Os I; do printf 'Display "+%s.exr" "openexr" "%s"\n' $v $v; done
  printf 'WorldBegin\nWorldEnd\n'; } > "$TMP/aov.rib"
limited 450000 100 aov.rib; rc=$?
[ $rc -eq 0 ] && ! grep -q "out of memory" "$TMP/err" && pass aovs_render_in_450MB ||
    fail aovs_render_in_450MB "status $rc" "$(cat "$TMP/err")"
n=0; for v in beauty N P Ng dPdu dPdv Cs Os I; do [ -s "$TMP/$v.exr" ] && n=$((n + 1)); done
[ $n -eq 9 ] && pass aovs_all_written || fail aovs_all_written "$n of 9" "$(ls "$TMP")"
