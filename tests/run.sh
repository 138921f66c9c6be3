#!/bin/sh
# Runs every test, TEST_JOBS (default 2) at a time, and prints one summary
# line: "N passed, M failed", with ", K skipped" when a script skipped checks
# it cannot make on this machine ("SKIP name: why" lines, listed before it).
#
# A test program ($BUILD/tests/test_*) prints "PASS name" / "FAIL name"
# lines; a program that exits non-zero without printing a FAIL line counts
# as one failure. Scripts in tests/scripts/*.sh follow the same protocol
# (they may use $BIN and $BUILD) and also print "CHECKS N", the number of
# checks they make (expect_checks in tests/scripts/lib.inc): a script whose
# PASS and FAIL lines do not add up to N stopped early or ran a check twice,
# and counts as one more failure.
#
# Each test's output goes to its own file; when all have finished, their
# FAIL lines and details are printed test by test, each line prefixed with
# "[test name]". Tests start longest first, by the times of the previous
# run ($BUILD/.test-times), so the slowest do not finish last.
BUILD=${BUILD:-build}
BIN=${BIN:-bin}
export BUILD BIN

# run.sh --one DIR NAME COMMAND...: run one test into DIR/NAME.{out,rc,ms}
if [ "$1" = --one ]; then
    dir=$2 name=$3; shift 3
    t0=$(date +%s%N)
    "$@" >"$dir/$name.out" 2>&1
    echo $? >"$dir/$name.rc"
    echo "$name $((($(date +%s%N) - t0) / 1000000))" >"$dir/$name.ms"
    exit 0
fi

dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
times="$BUILD/.test-times"
for t in "$BUILD"/tests/test_*; do
    [ -x "$t" ] && echo "$(basename "$t") $t"
done >"$dir/jobs"
for s in "${TEST_SCRIPTS:-tests/scripts}"/*.sh; do
    [ -f "$s" ] && echo "$(basename "$s") sh $s"
done >>"$dir/jobs"
awk -v tf="$times" 'BEGIN { while ((getline l < tf) > 0) { split(l, f, " "); ms[f[1]] = f[2] } }
    { print ($1 in ms ? ms[$1] : 1e9), $0 }' "$dir/jobs" |
    sort -k1,1nr | cut -d' ' -f2- >"$dir/order"
mkdir "$dir/out"
xargs -P "${TEST_JOBS:-2}" -L 1 sh tests/run.sh --one "$dir/out" <"$dir/order"
cat "$dir"/out/*.ms >"$times" 2>/dev/null

: >"$dir/all"
while read -r name cmd; do
    out="$dir/out/$name.out"
    [ -f "$out" ] || : >"$out"
    rc=$(cat "$dir/out/$name.rc" 2>/dev/null || echo "not run")
    grep -E '^(PASS|FAIL|SKIP) ' "$out" >>"$dir/all"
    grep -E '^FAIL |^  ' "$out" | sed "s|^|[$name] |"
    if [ "$rc" != 0 ] && ! grep -q '^FAIL ' "$out"; then
        echo "FAIL $name (exit $rc)" >>"$dir/all"
        echo "[$name] exited with status $rc:"; tail -n 15 "$out" | sed 's/^/    /'
    fi
    case "$name" in *.sh)
        want=$(sed -n 's/^CHECKS //p' "$out" | tail -n 1)
        got=$(grep -cE '^(PASS|FAIL|SKIP) ' "$out")
        if [ -z "$want" ]; then
            echo "FAIL $name (no expect_checks)" >>"$dir/all"
            echo "[$name] states no number of checks (expect_checks N in tests/scripts/lib.inc)"
        elif [ "$got" != "$want" ]; then
            echo "FAIL $name (checks)" >>"$dir/all"
            echo "[$name] made $got checks, expects $want:"; tail -n 5 "$out" | sed 's/^/    /'
        fi
    esac
done <"$dir/jobs"
pass=$(grep -c '^PASS ' "$dir/all")
fail=$(grep -c '^FAIL ' "$dir/all")
skip=$(grep -c '^SKIP ' "$dir/all")
grep '^SKIP ' "$dir/all"
echo "$pass passed, $fail failed$([ "$skip" -gt 0 ] && echo ", $skip skipped")"
[ "$fail" -eq 0 ] && [ "$pass" -gt 0 ]
