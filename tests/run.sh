#!/bin/sh
# Runs every test and prints one summary line: "N passed, M failed".
# A test program prints "PASS name" / "FAIL name" lines; a program that
# exits non-zero without printing a FAIL line counts as one failure.
# Scripts in tests/scripts/*.sh follow the same protocol (they may use
# $BIN and $BUILD).
BUILD=${BUILD:-build}
BIN=${BIN:-bin}
export BUILD BIN
out=$(mktemp)
status=0
run() {
    name=$1; shift
    "$@" >"$out" 2>&1
    rc=$?
    grep -E '^(PASS|FAIL) ' "$out" >>"$out.all"
    grep -E '^FAIL |^  ' "$out" | sed "s|^|[$name] |"
    if [ $rc -ne 0 ] && ! grep -q '^FAIL ' "$out"; then
        echo "FAIL $name (exit $rc)" >>"$out.all"
        echo "[$name] exited with status $rc:"; tail -n 15 "$out" | sed 's/^/    /'
    fi
}
: >"$out.all"
for t in "$BUILD"/tests/test_*; do
    [ -x "$t" ] && run "$(basename "$t")" "$t"
done
for s in tests/scripts/*.sh; do
    [ -f "$s" ] && run "$(basename "$s")" sh "$s"
done
pass=$(grep -c '^PASS ' "$out.all")
fail=$(grep -c '^FAIL ' "$out.all")
rm -f "$out" "$out.all"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ] && [ "$pass" -gt 0 ]
