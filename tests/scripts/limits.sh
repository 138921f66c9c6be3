# Input without end is refused, not read for ever: a RIB file, an archive,
# a program's output and a .slo past their byte limit are each an error
# naming the file (the RIB ones the line reached and the option that
# raises the limit), with exit status 1; each run is given 20 seconds.
# A token or a request that never ends is refused at its own limit (1 MiB
# and 64 MiB by default), long before the input limit, naming the line
# where it began; a binary array longer than the token limit is no
# runaway token.
. tests/scripts/lib.inc
expect_checks 16
SLTELL="$ROOT/$BIN/sltell"
SLSHADE="$ROOT/$BIN/slshade"
check() {
    name=$1; shift
    if (cd "$TMP" && eval "$@") >"$TMP/log" 2>&1; then pass "$name"
    else fail "$name" "$(tail -n 8 "$TMP/log")"; fi
}
check rib_file_past_limit 'timeout 20 "$RENDRIB" --max-input 100000 /dev/zero 2>err; test $? -eq 1 &&
    grep -q "^/dev/zero: error: cannot read RIB file: more than 100000 bytes (line 1 reached), the input limit (rendrib --max-input BYTES or Option \"limits\" \"inputsize\" \[bytes\] raises it)" err'
printf 'Option "limits" "inputsize" [100000]\nWorldBegin\n\nReadArchive "/dev/zero"\nWorldEnd\n' >"$TMP/zero.rib"
check archive_past_limit 'timeout 20 "$RENDRIB" zero.rib 2>err; test $? -eq 1 &&
    grep -q "^zero.rib:4: error: .ReadArchive.: cannot read ./dev/zero.: more than 100000 bytes" err'
awk 'BEGIN { for (i = 0; i < 3000; i++) print "Sphere 1 -1 1 360" }' >"$TMP/long.rib"
printf 'WorldBegin\nReadArchive "long.rib"\nWorldEnd\n' >"$TMP/long_top.rib"
check archive_limit_from_command_line 'timeout 20 "$RENDRIB" --max-input 30000 long_top.rib 2>err; test $? -eq 1 &&
    grep -q "^long_top.rib:2: error: .ReadArchive.: cannot read .long.rib.: more than 30000 bytes (line 1667 reached)" err'
printf 'Format 8 8 1\nDisplay "p.exr" "openexr" "rgba"\nOption "limits" "inputsize" [100000]\nWorldBegin\nProcedural "RunProgram" ["yes Sphere" ""] [-1 1 -1 1 -1 1]\nWorldEnd\n' >"$TMP/prog.rib"
check program_output_past_limit 'timeout 20 "$RENDRIB" prog.rib 2>err; test $? -eq 1 &&
    grep -q "^prog.rib:5: error: .Procedural. \"RunProgram\" .yes Sphere.: its output has more than 100000 bytes" err'
printf 'WorldBegin\nSphere 1 -1 1 360\nWorldEnd\n' >"$TMP/small.rib"
check rib_within_limit 'timeout 20 "$RENDRIB" --max-input 40 small.rib 2>err && ! grep -q error err'
check sltell_dev_zero 'timeout 20 "$SLTELL" /dev/zero 2>err; test $? -eq 1 && grep -q "^sltell: error: /dev/zero: bad magic" err'
check slshade_dev_zero 'timeout 20 "$SLSHADE" -g 2 2 /dev/zero 2>err; test $? -eq 1 && grep -q "^slshade: error: /dev/zero: bad magic" err'
# a .slo whose header is right and whose data never ends
check sltell_endless_slo '(cat "$ROOT/$BUILD/shaders/matte.slo"; cat /dev/zero) | timeout 20 "$SLTELL" --max-size 100000 /dev/stdin 2>err; test $? -eq 1 &&
    grep -q "^sltell: error: /dev/stdin: more than 100000 bytes, larger than any .slo file (the limit)" err'
check slshade_endless_slo '(cat "$ROOT/$BUILD/shaders/matte.slo"; cat /dev/zero) | timeout 20 "$SLSHADE" -g 2 2 -maxsize 100000 /dev/stdin 2>err; test $? -eq 1 &&
    grep -q "^slshade: error: /dev/stdin: more than 100000 bytes" err'
check dev_zero_stops_at_token_limit 'timeout 20 "$RENDRIB" /dev/zero 2>err; test $? -eq 1 &&
    grep -q "^/dev/zero: error: cannot read RIB file: a token of more than 1048576 bytes (from line 1), the token limit (rendrib --max-token BYTES or Option \"limits\" \"tokensize\" \[bytes\] raises it)" err'
printf 'WorldBegin\nReadArchive "/dev/zero"\nWorldEnd\n' >"$TMP/zero_default.rib"
check archive_dev_zero_stops_at_token_limit 'timeout 20 "$RENDRIB" zero_default.rib 2>err; test $? -eq 1 &&
    grep -q "^zero_default.rib:2: error: .ReadArchive.: cannot read ./dev/zero.: a token of more than 1048576 bytes (from line 1)" err'
{ printf 'WorldBegin\n\nSurface "'; awk 'BEGIN { for (i = 0; i < 300; i++) printf "abcdefghij" }'; printf '"\nWorldEnd\n'; } >"$TMP/longstr.rib"
check long_string_past_max_token 'timeout 20 "$RENDRIB" --max-token 2000 longstr.rib 2>err; test $? -eq 1 &&
    grep -q "^longstr.rib: error: cannot read RIB file: a token of more than 2000 bytes (from line 3)" err'
printf 'Option "limits" "tokensize" [2000]\nWorldBegin\nReadArchive "longstr.rib"\nWorldEnd\n' >"$TMP/longstr_top.rib"
check archive_past_tokensize_option 'timeout 20 "$RENDRIB" longstr_top.rib 2>err; test $? -eq 1 &&
    grep -q "^longstr_top.rib:3: error: .ReadArchive.: cannot read .longstr.rib.: a token of more than 2000 bytes (from line 3)" err'
check endless_request_stops 'yes 1 | timeout 20 "$RENDRIB" --max-request 100000 - 2>err; test $? -eq 1 &&
    grep -q "^-: error: cannot read RIB file: a request of more than 100000 bytes (from line 1), the request limit (rendrib --max-request BYTES or Option \"limits\" \"requestsize\" \[bytes\] raises it)" err'
printf 'Option "limits" "requestsize" [100000]\nWorldBegin\nProcedural "RunProgram" ["echo Sphere; yes 1" ""] [-1 1 -1 1 -1 1]\nWorldEnd\n' >"$TMP/endless_prog.rib"
check program_request_past_requestsize 'timeout 20 "$RENDRIB" endless_prog.rib 2>err; test $? -eq 1 &&
    grep -q "^endless_prog.rib:3: error: .Procedural. \"RunProgram\" .echo Sphere; yes 1.: its output has a request of more than 100000 bytes (from line 1)" err'
# 3000 floats of 0 as one binary array (0311, a 2-byte count): 12000 bytes
# of NUL with no space, read as an array, not as a token past 2000 bytes
{ printf 'Format 8 8 1\nDisplay "bin.exr" "openexr" "rgba"\nWorldBegin\nTranslate 0 0 5\nPoints "P" \311\013\270'
  head -c 12000 /dev/zero; printf ' "constantwidth" [0.5]\nWorldEnd\n'; } >"$TMP/binarray.rib"
check binary_array_is_no_runaway_token 'timeout 20 "$RENDRIB" --max-token 2000 binarray.rib 2>err && test -s bin.exr && ! grep -q error err'
