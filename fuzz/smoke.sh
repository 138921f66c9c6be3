# make fuzz-smoke: each fuzzer of $FUZZERS over its seeds and then
# $FUZZ_RUNS mutated inputs from a fixed seed, in a fresh scratch corpus
# (the seeds in the tree are never written). A crash, a sanitizer report, a
# leak or a hang (20 s on one input) fails it; libFuzzer saves the input
# in $BUILD/fuzz/ as crash-*, leak-* or timeout-*.
set -e
out="$BUILD/fuzz"
for f in $FUZZERS; do
    case $f in
    slc) seeds=fuzz/corpus/slc; dict=fuzz/slc.dict ;;
    slo) seeds="$out/seeds/slo"; dict=fuzz/slo.dict ;;
    rib) seeds=fuzz/corpus/rib; dict=fuzz/rib.dict ;;
    esac
    rm -rf "$out/work/$f" && mkdir -p "$out/work/$f"
    echo "fuzz-smoke: $f ($FUZZ_RUNS inputs)"
    (cd "$out" && ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}intercept_tls_get_addr=0" \
        "./fuzz_$f" -runs="$FUZZ_RUNS" -seed=1 -max_len=4096 -timeout=20 -rss_limit_mb=2048 \
        -dict="$(cd "$OLDPWD" && pwd)/$dict" -print_final_stats=1 \
        "work/$f" "$(cd "$OLDPWD" && cd "$seeds" && pwd)" 2>"work/$f.log") || {
        tail -n 40 "$out/work/$f.log"; echo "fuzz-smoke: $f failed (log: $out/work/$f.log)"; exit 1; }
    grep -E "^stat::(number_of_executed_units|peak_rss_mb)" "$out/work/$f.log" | sed "s/^/  /"
done
