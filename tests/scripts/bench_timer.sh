# The timer of the benchmarks that time whole processes (bench/cputime.c,
# bench/timing.inc): a run's CPU seconds to the microsecond, not in the
# hundredths /usr/bin/time prints; the command's exit status passed on,
# and no figure for a run that failed; the number of runs a short frame
# gets, and the median of the runs.
. tests/scripts/lib.inc
expect_checks 6
. "$ROOT/bench/timing.inc"
CPUTIME=$TMP/cputime
if ${CC:-cc} -O2 -o "$CPUTIME" "$ROOT/bench/cputime.c" 2>"$TMP/err"; then
    pass cputime_builds
else
    fail cputime_builds "$(cat "$TMP/err")"
fi
# three short busy runs: a figure of hundredths would end in 0000 in all three
: > "$TMP/cpus"
for r in 1 2 3; do
    timed "$TMP/t" sh -c 'i=0; while [ $i -lt 3000 ]; do i=$((i + 1)); done' &&
        cat "$TMP/t" >> "$TMP/cpus"
done
ok=$(awk 'NF == 3 && $1 ~ /^[0-9]+\.[0-9][0-9][0-9][0-9][0-9][0-9]$/ && $1 > 0 && $1 < 10 && $2 > 0 && $3 > 0 { n++
          if ($1 * 1e6 % 10000 != 0) fine = 1 }
          END { print (n == 3 && fine) ? 1 : 0 }' "$TMP/cpus")
[ "$ok" = 1 ] && pass cputime_microseconds || fail cputime_microseconds "runs: $(cat "$TMP/cpus")"
rm -f "$TMP/f"
timed "$TMP/f" sh -c 'exit 3'
st=$?
[ "$st" = 3 ] && [ ! -e "$TMP/f" ] && pass cputime_failed_run ||
    fail cputime_failed_run "status $st (want 3), figure file: $(cat "$TMP/f" 2>&1)"
timed "$TMP/f" sh -c 'kill -TERM $$'
st=$?
timed "$TMP/f" "$TMP/no-such-program" 2>"$TMP/err"
st2=$?
[ "$st" = 143 ] && [ "$st2" = 127 ] && grep -q 'cannot run' "$TMP/err" && pass cputime_signal_missing ||
    fail cputime_signal_missing "killed: $st (want 143), missing: $st2 (want 127), $(cat "$TMP/err")"
# RUNS 3: a long frame 3 runs, a short one about 2 CPU seconds' worth (odd,
# at most 41)
got=$(RUNS=3; for t in 1.5 0.3 0.29 0.25 0.1 0.06 0.01 0; do printf '%s ' "$(nruns "$t")"; done)
[ "$got" = "3 3 7 9 21 35 41 41 " ] && pass nruns_short_frames || fail nruns_short_frames "got $got"
got=$(printf '0.1\n0.05\n0.2\n1e-3\n0.07\n' | median)
[ "$got" = 0.07 ] && pass median_of_runs || fail median_of_runs "got $got (want 0.07)"
