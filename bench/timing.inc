# bench/timing.inc: the timer of the scripts that time whole renderer
# processes (peers/run.sh, ao_cache.sh), sourced by them.
#
# timed OUT CMD...: runs CMD and writes "CPU WALL RSS" to OUT (CPU user +
# system seconds to the microsecond, WALL seconds, RSS peak KiB) with
# bench/cputime.c: $CPUTIME, else build/bench/cputime (make bench-peers and
# make bench-ao build it), else compiled here with ${CC:-cc} into the
# folder timing_setup is given (the scripts run from the top of the tree).
#
# nruns T: how many runs a figure gets when the shortest frame of its first
# round (every renderer once) took T CPU seconds: RUNS when T is at
# least SHORT_CPU (0.3 s), otherwise enough runs to spend about
# REPEAT_CPU (2) CPU seconds a renderer, at least RUNS and at most
# MAX_RUNS (41), an odd number (one middle run). The renderers then alternate run by
# run (A B A B ...), so a change in the machine's load falls on both.
#
# median: the median of the numbers on standard input, one a line.

SHORT_CPU=${SHORT_CPU:-0.3}
REPEAT_CPU=${REPEAT_CPU:-2}
MAX_RUNS=${MAX_RUNS:-41}

timing_setup() { # SCRATCH-DIR
    if [ -z "${CPUTIME:-}" ]; then
        CPUTIME=$(pwd)/build/bench/cputime
        if [ ! -x "$CPUTIME" ]; then
            CPUTIME=$1/cputime
            ${CC:-cc} -O2 -o "$CPUTIME" bench/cputime.c || {
                echo "error: cannot build bench/cputime.c" >&2; exit 1; }
        fi
    fi
    case $CPUTIME in /*) ;; *) CPUTIME=$(pwd)/$CPUTIME ;; esac
    [ -x "$CPUTIME" ] || { echo "error: no timer $CPUTIME" >&2; exit 1; }
}

timed() { "$CPUTIME" "$@"; }

nruns() {
    awk -v t="$1" -v runs="${RUNS:-3}" -v short="$SHORT_CPU" -v budget="$REPEAT_CPU" \
        -v most="$MAX_RUNS" 'BEGIN {
        n = runs
        if (t < short) {
            k = (t > 0) ? int(budget / t + 0.999) : most
            if (k > n) n = k
            if (n % 2 == 0) n++
            if (n > most) n = most
        }
        print n
    }'
}

median() { sort -g | awk '{ v[NR] = $1 } END { if (NR == 0) print "fail"; else print v[int((NR + 1) / 2)] }'; }
