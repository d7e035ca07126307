#!/usr/bin/env bash
# fuzz-check.sh NAME:CORPUS... - the short fixed-seed pass of `make fuzz-check`.
# Runs build/fuzz/fuzz_NAME with -seed=1 on the seed corpus fuzz/corpus/CORPUS/
# for a fixed number of runs (FUZZ_CHECK_RUNS, default per fuzzer below; a
# time cap FUZZ_CHECK_SECONDS, default 12, keeps the whole pass under ~90 s
# on two cores). New inputs go to a scratch directory that is emptied first,
# so every run starts from the same corpus. A fuzzer passes if it ends
# without a crash, a leak, a timeout or a broken property; the last line is
# "N passed, N failed" (one per fuzzer). Logs: $FUZZ_DIR/check/NAME.log.
set -u
cd "$(dirname "$0")/.."
FUZZ_DIR=${FUZZ_DIR:-build/fuzz}
SECS=${FUZZ_CHECK_SECONDS:-12}
pass=0
fail=0
mkdir -p "$FUZZ_DIR/check"
for spec in "$@"; do
    name=${spec%%:*}
    corpus=${spec#*:}
    case $name in
    msh | medit) runs=${FUZZ_CHECK_RUNS:-30000} ;;
    import*) runs=${FUZZ_CHECK_RUNS:-100000} ;;
    *) runs=${FUZZ_CHECK_RUNS:-20000} ;;
    esac
    work="$FUZZ_DIR/check/$name.corpus"
    art="$FUZZ_DIR/check/$name.artifacts"
    log="$FUZZ_DIR/check/$name.log"
    rm -rf "$work" "$art"
    mkdir -p "$work" "$art"
    start=$SECONDS
    "./$FUZZ_DIR/fuzz_$name" -seed=1 -runs="$runs" -max_total_time="$SECS" -timeout=10 \
        -print_final_stats=1 -artifact_prefix="$art/" "$work" "fuzz/corpus/$corpus" >"$log" 2>&1
    rc=$?
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
    if [ "$rc" -eq 0 ]; then
        pass=$((pass + 1))
        echo "fuzz_$name: ok (${execs:-?} runs, $((SECONDS - start)) s)"
    else
        fail=$((fail + 1))
        echo "fuzz_$name: FAILED (exit $rc, $((SECONDS - start)) s) - $log, reproducer in $art/:"
        grep -E 'ERROR|fuzz property|SUMMARY|runtime error' "$log" | head -n 8 | sed 's/^/    /'
    fi
done
# Every input that once broke a property (fuzz/crashes/<fuzzer>_*.bin)
# is replayed: a fixed bug must stay fixed.
for f in fuzz/crashes/*.bin; do
    [ -e "$f" ] || continue
    base=$(basename "$f")
    name=""
    for spec in "$@"; do
        n=${spec%%:*}
        case $base in "$n"_*) name=$n ;; esac
    done
    if [ -z "$name" ]; then
        echo "replay $base: FAILED (no fuzzer named by its prefix)"
        fail=$((fail + 1))
    elif "./$FUZZ_DIR/fuzz_$name" -runs=1 "$f" >"$FUZZ_DIR/check/replay-$base.log" 2>&1; then
        echo "replay $base: ok"
        pass=$((pass + 1))
    else
        echo "replay $base: FAILED - $FUZZ_DIR/check/replay-$base.log"
        fail=$((fail + 1))
    fi
done
echo "fuzz: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
