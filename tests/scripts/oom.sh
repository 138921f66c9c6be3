# Out of memory is an error, not an abort: the middle one of three frames
# asks for a 16384 x 16384 film (5 GB) in a process held to 2.5 GB of
# address space (under AddressSanitizer, whose shadow memory needs more,
# allocations past 2 GB fail instead); rendrib names the film and its size,
# renders and writes the two frames that fit, and exits 1. A 2048 x 2048
# frame whose eight output variables (400 MB) do not fit in 450 MB (300 MB
# allocations under AddressSanitizer) writes its beauty image and names the
# output variables' images that were not rendered.
. tests/scripts/lib.inc
expect_checks 5
frame() {   # number, size
    printf 'FrameBegin %s\nFormat %s %s 1\nDisplay "f%s.exr" "openexr" "rgba"\nWorldBegin\nSphere 1 -1 1 360\nWorldEnd\nFrameEnd\n' \
        "$1" "$2" "$2" "$1"
}
{ frame 1 16; frame 2 16384; frame 3 16; } > "$TMP/oom.rib"
limited() {   # KB of address space, MB of one allocation under ASan, RIB file
    case "$SAN" in
    *address*)
        (cd "$TMP" && ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}allocator_may_return_null=1:max_allocation_size_mb=$2" \
            "$RENDRIB" "$3" 2>err) ;;
    *)
        (cd "$TMP" && ulimit -v "$1" && "$RENDRIB" "$3" 2>err) ;;
    esac
}
limited 2500000 2000 oom.rib; rc=$?
[ $rc -eq 1 ] && pass oom_exit_status_1 || fail oom_exit_status_1 "status $rc" "$(cat "$TMP/err")"
grep -q "^rendrib: oom.rib: error: out of memory for the 16384x16384 film (5368709120 bytes: 4 floats and a depth a pixel): the frame is not rendered$" "$TMP/err" &&
    pass oom_names_the_film || fail oom_names_the_film "$(cat "$TMP/err")"
[ -s "$TMP/f1.exr" ] && [ -s "$TMP/f3.exr" ] && [ ! -e "$TMP/f2.exr" ] && pass oom_other_frames_written ||
    fail oom_other_frames_written "$(ls "$TMP")"
{ printf 'Format 2048 2048 1\nPixelSamples 1 1\nDisplay "beauty.exr" "openexr" "rgba"\n'
  for v in N P Ng dPdu dPdv Cs Os I; do printf 'Display "+%s.exr" "openexr" "%s"\n' $v $v; done
  printf 'WorldBegin\nWorldEnd\n'; } > "$TMP/aov.rib"
limited 450000 300 aov.rib; rc=$?
[ $rc -eq 1 ] && grep -q "^rendrib: error: out of memory for the images of 8 output variables (402653184 bytes): they are not rendered$" "$TMP/err" &&
    grep -q "^N.exr: error: no output variable 'N' was rendered" "$TMP/err" && pass oom_aovs_named ||
    fail oom_aovs_named "status $rc" "$(cat "$TMP/err")"
[ -s "$TMP/beauty.exr" ] && [ ! -e "$TMP/N.exr" ] && pass oom_beauty_written || fail oom_beauty_written "$(ls "$TMP")"
