# The slc command line: flags in the conventions of the field, output named
# after the shader, several inputs, deterministic bytes, exit status.
. tests/scripts/lib.inc
expect_checks 28
CLI="$ROOT/tests/cli"
# check NAME COMMAND...: PASS when the command succeeds (run in $TMP)
check() {
    name=$1; shift
    if (cd "$TMP" && eval "$@") >"$TMP/log" 2>&1; then pass "$name"
    else fail "$name" "$(tail -n 5 "$TMP/log")"; fi
}
check slc_cli_named_after_shader '"$SLC" "$CLI/refloctl.sl" && test -f reflOccl_srf.slo && ! test -f refloctl.slo'
check slc_cli_deterministic '"$SLC" -o a.slo "$CLI/refloctl.sl" && "$SLC" -o b.slo "$CLI/refloctl.sl" && cmp a.slo b.slo'
check slc_cli_deterministic_S '"$SLC" -S "$CLI/refloctl.sl" >a.s && "$SLC" -S "$CLI/refloctl.sl" >b.s && cmp a.s b.s && grep -q reflOccl_srf a.s'
check slc_cli_define '"$SLC" -S -DBLUR=7 "$CLI/refloctl.sl" | grep -q "float = 7$" && ! "$SLC" -S "$CLI/refloctl.sl" | grep -q "float = 7$"'
check slc_cli_define_flag '"$SLC" -S -D TINT "$CLI/refloctl.sl" | grep -q triple && ! "$SLC" -S "$CLI/refloctl.sl" | grep -q triple'
check slc_cli_undef '"$SLC" -S -DTINT -UTINT "$CLI/refloctl.sl" >u.s && ! grep -q triple u.s'
# BMRT is predefined; -U BMRT takes a shader's other path
printf 'surface d()\n{\n#ifdef BMRT\n    printf("bmrt");\n#else\n    printf("other");\n#endif\n}\n' >"$TMP/d.sl"
check slc_cli_undef_predefined '"$SLC" -S d.sl >b.s && grep -q bmrt b.s && "$SLC" -S -UBMRT d.sl >o.s && grep -q other o.s && ! grep -q bmrt o.s'
check slc_cli_include_dir '"$SLC" -I "$CLI/inc" "$CLI/uses_inc.sl" && test -f uses_inc.slo && ! "$SLC" "$CLI/uses_inc.sl" 2>err && grep -q "cli_inc.h" err'
check slc_cli_include_joined '"$SLC" -I"$CLI/inc" -o j.slo "$CLI/uses_inc.sl" && test -f j.slo'
check slc_cli_several_inputs '"$SLC" "$CLI/two.sl" "$CLI/refloctl.sl" && test -f first_srf.slo && test -f second_srf.slo && test -f reflOccl_srf.slo'
# Two inputs defining one shader name: an error at the second, a note at
# the first, and the first's output is kept.
check slc_cli_same_shader_two_files 'mkdir one && (cd one && "$SLC" "$CLI/two.sl") && ! "$SLC" "$CLI/two.sl" "$CLI/two_again.sl" 2>err && grep -q "two_again.sl:3:7: error: redefinition of .second_srf." err && grep -q "two.sl:3:9: note: .second_srf. was first defined here" err && cmp second_srf.slo one/second_srf.slo'
check slc_cli_same_file_twice '"$SLC" "$CLI/two.sl" "$CLI/two.sl" 2>err; test $? -eq 1 && test $(grep -c "error: redefinition of" err) -eq 2 && grep -q "2 errors generated" err'
check slc_cli_o_needs_one_input '"$SLC" -o x.slo "$CLI/two.sl" "$CLI/refloctl.sl" 2>err; test $? -eq 2 && grep -q "one output" err && ! test -f x.slo'
check slc_cli_o_needs_one_shader '! "$SLC" -o y.slo "$CLI/two.sl" 2>err && grep -q "several shaders" err'
check slc_cli_error_exit '"$SLC" "$CLI/broken.sl" "$CLI/refloctl.sl" 2>err; test $? -eq 1 && grep -q "broken.sl:1:25: error" err'
check slc_cli_O0_differs '"$SLC" -S -O0 "$CLI/refloctl.sl" >o0.s && "$SLC" -S -O2 "$CLI/refloctl.sl" >o2.s && ! cmp -s o0.s o2.s'
check slc_cli_help '"$SLC" --help | grep -q -- "-I dir" && "$SLC" --help | grep -q -- "-O0"'
check slc_cli_unknown_option '"$SLC" --bogus "$CLI/refloctl.sl" 2>err; test $? -eq 2 && grep -q "unknown option" err'
check slc_cli_no_input '"$SLC" 2>err; test $? -eq 2 && grep -q "no input" err'
check slc_cli_error_limit '! "$SLC" "$CLI/many_errors.sl" 2>err && test $(grep -c ": error: " err) -eq 20 && grep -q "5 more errors not shown" err && grep -q "25 errors generated" err'
check slc_cli_register_reuse '"$SLC" -S -O2 "$CLI/reuse.sl" >r2.s && test $(grep -c "^  r[0-9]*: v float$" r2.s) -le 4 && "$SLC" -S -O0 "$CLI/reuse.sl" >r0.s && test $(grep -c "^  r[0-9]*: v float$" r0.s) -ge 60'
check slc_cli_dash_is_stdout '"$SLC" -o - "$CLI/refloctl.sl" >c.slo && "$SLC" -o d.slo "$CLI/refloctl.sl" && cmp c.slo d.slo && "$SLC" -S -o - "$CLI/refloctl.sl" | grep -q reflOccl_srf && ! test -e ./-'
# The standard headers (stdlib/include: entropy.h, filterwidth.h,
# patterns.h) are found without -I, after the -I folders.
printf '#include "entropy.h"\n#include "patterns.h"\nsurface inc() { Ci = filteredpulse(0, 1, s, filterwidth(s)); }\n' > "$TMP/inc.sl"
(cd "$TMP" && "$SLC" inc.sl 2>"$TMP/err") && [ -f "$TMP/inc.slo" ] && pass slc_standard_headers ||
    fail slc_standard_headers "$(cat "$TMP/err")"
# A long flat chain of operators is not nesting: 100000 operands compile
# and add up as written; 5000 brackets or 5000 nested ifs are rejected
# with one error, not a crash.
awk 'BEGIN { printf "// expect: 100000 0.5\nsurface longchain() {\n    float x = 1";
             for (i = 1; i < 100000; i++) printf " + 1"; printf ";\n    float y = 0";
             for (i = 0; i < 50000; i++) printf " + u - u + 0.00001"; printf ";\n";
             printf "    printf(\"%%g %%.3g\\n\", x, y);\n}\n" }' > "$TMP/longchain.sl"
if "$BUILD"/testtools/shadertest "$TMP/longchain.sl" >"$TMP/log" 2>&1 &&
   "$BUILD"/testtools/shadertest -O2 "$TMP/longchain.sl" >>"$TMP/log" 2>&1; then pass slc_cli_long_chain
else fail slc_cli_long_chain "$(head -c 400 "$TMP/log")"; fi
awk 'BEGIN { printf "surface deep() { Ci = "; for (i = 0; i < 5000; i++) printf "(";
             printf "1"; for (i = 0; i < 5000; i++) printf ")"; printf "; }\n" }' > "$TMP/parens.sl"
awk 'BEGIN { printf "surface deepif() {\n"; for (i = 0; i < 5000; i++) printf "if (u > 0) ";
             printf "Ci = 1;\n}\n" }' > "$TMP/ifs.sl"
check slc_cli_deep_nesting_rejected '! "$SLC" parens.sl 2>err1 && grep -q "nested too deeply" err1 && grep -q "^1 error generated" err1 && ! "$SLC" ifs.sl 2>err2 && grep -q "nested too deeply" err2 && grep -q "^1 error generated" err2'
check slc_cli_warnings_with_errors '! "$SLC" "$CLI/warn_and_error.sl" 2>err && grep -q "warn_and_error.sl:5:14: error: unknown identifier .Kdd.; did you mean .Kd.?" err && grep -q "warn_and_error.sl:5:10: warning: variable .x. is read before it is set" err && grep -q "warn_and_error.sl:3:31: warning: unused parameter .Ks." err && test $(grep -c ": warning: " err) -eq 2 && grep -q "^2 errors generated" err'
# A call passes as many arguments as the 16-bit operand count of the
# bytecode holds (65533, after the import and the result): the widest spline
# compiles, loads and runs; one argument more is one error naming the call.
awk -v n=65532 'BEGIN { printf "// expect: 1\nsurface widecall() {\n    printf(\"%%g\\n\", spline(0.5";
                        for (i = 0; i < n; i++) printf ", 1"; printf "));\n}\n" }' > "$TMP/widecall.sl"
if "$BUILD"/testtools/shadertest "$TMP/widecall.sl" >"$TMP/log" 2>&1; then pass slc_cli_widest_call
else fail slc_cli_widest_call "$(head -c 400 "$TMP/log")"; fi
awk -v n=65533 'BEGIN { printf "surface toowide() {\n    Ci = spline(0.5";
                        for (i = 0; i < n; i++) printf ", 1"; printf ");\n}\n" }' > "$TMP/toowide.sl"
check slc_cli_call_too_wide '! "$SLC" toowide.sl 2>err && grep -q "toowide.sl:2:10: error: .spline. is given 65534 arguments; a call passes at most 65533" err && grep -q "^1 error generated" err'
