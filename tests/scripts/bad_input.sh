# Bad input of every kind: a located message, a non-zero exit where the run
# cannot go on, never a crash (exit status >= 128) or a hang (timeout).
. tests/scripts/lib.inc
expect_checks 26
BAD="$ROOT/tests/bad"
# expect NAME WANT_STATUS(0|nonzero) PATTERN -- COMMAND...: run in $TMP with a
# 20 s limit; stderr must match PATTERN (grep -E)
expect() {
    name=$1; want=$2; pat=$3; shift 4
    (cd "$TMP" && timeout 20 "$@" >"$TMP/out" 2>"$TMP/err")
    rc=$?
    if [ $rc -ge 124 ]; then fail "$name" "crashed or hung (status $rc)" "$(tail -n 5 "$TMP/err")"; return; fi
    case "$want" in
        0) [ $rc -eq 0 ] || { fail "$name" "status $rc, want 0" "$(tail -n 5 "$TMP/err")"; return; } ;;
        *) [ $rc -ne 0 ] || { fail "$name" "status 0, want non-zero"; return; } ;;
    esac
    if grep -Eq "$pat" "$TMP/err"; then pass "$name"
    else fail "$name" "stderr does not match /$pat/:" "$(tail -n 5 "$TMP/err")"; fi
}
expect rib_missing_file nonzero 'nosuch\.rib' -- "$RENDRIB" nosuch.rib
expect rib_malformed nonzero 'malformed\.rib:4: error' -- "$RENDRIB" "$BAD/malformed.rib"
expect rib_unknown_request 0 'unknown_request\.rib:3: warning: .*FooBar' -- "$RENDRIB" "$BAD/unknown_request.rib"
expect rib_unterminated_string nonzero 'unterminated\.rib:4: error' -- "$RENDRIB" "$BAD/unterminated.rib"
expect slo_garbage 0 'garbage\.slo' -- "$RENDRIB" --searchpath "$BAD" "$BAD/badslo.rib"
"$SLC" -o "$TMP/runaway.slo" "$BAD/runaway.sl" 2>/dev/null
expect vm_runaway_loop nonzero 'runaway\.sl:[0-9]+: error: .*runaway loop' -- "$RENDRIB" --searchpath "$TMP" "$BAD/runaway.rib"
if [ -f "$TMP/runaway.exr" ] && [ "$(stat runaway.exr nonfinite)" = 0 ]; then pass vm_runaway_output_finite
else fail vm_runaway_output_finite "no image or non-finite pixels"; fi
expect slc_missing_file nonzero 'nosuch\.sl' -- "$SLC" nosuch.sl
expect slc_empty_file nonzero 'empty\.sl.*error' -- "$SLC" "$BAD/empty.sl"
expect slc_binary_garbage nonzero 'binary\.sl:[0-9]+:[0-9]+: error' -- "$SLC" "$BAD/binary.sl"
expect slc_unterminated_comment nonzero 'unterminated_comment\.sl:1:1: error: unterminated comment' -- "$SLC" "$BAD/unterminated_comment.sl"
expect slc_duplicate_shader nonzero 'duplicate\.sl:2:[0-9]+: error' -- "$SLC" -o "$TMP/d.slo" "$BAD/duplicate.sl"
printf 'Format 65536 65536 1\nDisplay "o.exr" "openexr" "rgb"\nWorldBegin\nWorldEnd\n' > "$TMP/big.rib"
expect rib_format_too_large nonzero 'big\.rib:1: error: .Format' -- "$RENDRIB" big.rib
printf 'ScreenWindow -1e-30 1e-30 -1e-30 1e-30\nDisplay "o.exr" "openexr" "rgb"\nWorldBegin\nWorldEnd\n' > "$TMP/sw.rib"
expect rib_screenwindow_degenerate nonzero 'sw\.rib:1: error: .ScreenWindow' -- "$RENDRIB" sw.rib
# A loop that traces rays forever is stopped too, and the render stops with
# it. Its budget is small (--runaway: 1e5 units of work, not the default
# 2e8, which takes seconds of tracing): the run stops within it, and an
# instruction costs at least 1, so at most 1e5 instructions ran.
printf 'Format 8 6 1\nDisplay "inf.exr" "openexr" "rgb"\nTranslate 0 0 5\nWorldBegin\nSurface "occlusion" "float samples" [1e38]\nSphere 1 -1 1 360\nWorldEnd\n' > "$TMP/inf.rib"
# ran_within NAME BUDGET: the runaway error in $TMP/err counts at most BUDGET instructions
ran_within() {
    n=$(sed -n 's/.*runaway loop: stopped after \([0-9]*\) instructions.*/\1/p' "$TMP/err" | head -n 1)
    [ -n "$n" ] && [ "$n" -le "$2" ] && pass "$1" || fail "$1" "stopped after '$n' instructions, budget $2" "$(cat "$TMP/err")"
}
expect vm_runaway_tracing_loop nonzero 'occlusion\.sl:[0-9]+: error: runaway loop' -- "$RENDRIB" --runaway 100000 inf.rib
ran_within vm_runaway_flag_budget 100000
# The same budget from RIB, Option "limits" "runaway" [n]; --runaway overrides it.
sed 's/^Format 8 6 1/&\nOption "limits" "runaway" [50000]/' "$TMP/inf.rib" > "$TMP/inf_opt.rib"
(cd "$TMP" && timeout 20 "$RENDRIB" inf_opt.rib 2>"$TMP/err")
ran_within vm_runaway_option 50000
grep -q 'error: runaway loop: stopped after [0-9]* instructions on a grid of [0-9]* points (limit 50000; raise it with Option "limits" "runaway" \[n\] or rendrib --runaway N)' "$TMP/err" &&
    pass vm_runaway_names_the_option || fail vm_runaway_names_the_option "$(cat "$TMP/err")"
(cd "$TMP" && timeout 20 "$RENDRIB" --runaway 2000 inf_opt.rib 2>"$TMP/err")
ran_within vm_runaway_flag_overrides_option 2000
# Light shaders run under it too.
printf 'light spinlight() { uniform float i; float x = 0; for (i = 0; i < 1e9; i += 1) x += 1;\n  illuminate(point(0, 0, 0)) Cl = x; }\n' > "$TMP/spinlight.sl"
"$SLC" -o "$TMP/spinlight.slo" "$TMP/spinlight.sl"
sed 's/^Surface "occlusion".*/LightSource "spinlight" 1\nSurface "matte"/' "$TMP/inf_opt.rib" > "$TMP/inf_light.rib"
(cd "$TMP" && timeout 20 "$RENDRIB" inf_light.rib 2>"$TMP/err")
grep -q "spinlight.sl:1: error: runaway loop" "$TMP/err" && ran_within vm_runaway_option_light 50000 ||
    fail vm_runaway_option_light "$(cat "$TMP/err")"
sed 's/^Format 8 6 1/&\nOption "limits" "runaway" [0]/' "$TMP/inf.rib" > "$TMP/inf_zero.rib"
expect rib_runaway_out_of_range nonzero 'inf_zero\.rib:2: error: runaway limit 0 out of range' -- "$RENDRIB" inf_zero.rib
expect rendrib_runaway_needs_number nonzero "'--runaway' needs a positive whole number" -- "$RENDRIB" --runaway 1e5 inf.rib
# Scale: 100,000 declarations in one scope compile in well under the limit
# (scope lookups and constant interning are hashed, not linear); the limit
# is processor time, which a loaded machine does not stretch.
awk 'BEGIN { printf "surface many() { "; for (i = 0; i < 100000; i++) printf "float v%d = %d; ", i, i; print "Ci = v99999; }" }' > "$TMP/many.sl"
if (cd "$TMP" && ulimit -t 10 && timeout 600 "$SLC" -o many.slo many.sl 2>"$TMP/err"); then pass slc_many_declarations
else fail slc_many_declarations "status $? $(tail -n 3 "$TMP/err")"; fi
# An empty array where numbers are expected (this once passed a NULL to memcpy).
printf 'Display "o.exr" "openexr" "rgb"\nWorldBegin\nLightSource "pointlight" 1\nIlluminate 1 []\nWorldEnd\n' > "$TMP/empty.rib"
expect rib_empty_array_numbers nonzero 'empty\.rib:4: error: .Illuminate. expects 1 number' -- "$RENDRIB" empty.rib
# A NUL byte inside a string would cut the name short ("nul" for
# "nul\0disp.exr"): a located error, and nothing is written under either name.
printf 'Display "nul\000disp.exr" "openexr" "rgb"\nFormat 8 8 1\nWorldBegin\nWorldEnd\n' > "$TMP/nul.rib"
expect rib_nul_in_string nonzero 'nul\.rib:1: error: a string holds a NUL byte' -- "$RENDRIB" nul.rib
[ ! -e "$TMP/nul" ] && [ ! -e "$TMP/nuldisp.exr" ] && pass rib_nul_writes_nothing ||
    fail rib_nul_writes_nothing "an image was written"
