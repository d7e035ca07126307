#!/usr/bin/env bash
# check-all.sh - everything `make check` runs, in order. Each part writes its
# log to build/logs/; the part's own "N passed, N failed" line counts in the
# total, a part without one (a build or a proof) counts as one test. A part
# that fails does not stop the others; the script fails at the end if any did.
set -u
cd "$(dirname "$0")/.."
MAKE=${MAKE:-make}
LOGS=build/logs
mkdir -p "$LOGS"
total_pass=0
total_fail=0
failed_parts=()

# part NAME COMMAND...: runs COMMAND, keeps its output in $LOGS/NAME.log.
part() {
    local name=$1
    shift
    local log="$LOGS/$name.log"
    local start=$SECONDS
    "$@" >"$log" 2>&1
    local rc=$?
    record "$name" "$rc" "$log" $((SECONDS - start))
}

record() {
    local name=$1 rc=$2 log=$3 secs=$4
    local line p f
    line=$(grep -E '^([A-Za-z-]+: )?[0-9]+ passed, [0-9]+ failed' "$log" | tail -n 1)
    if [ -n "$line" ]; then
        p=$(sed -E 's/^([A-Za-z-]+: )?([0-9]+) passed, ([0-9]+) failed.*/\2/' <<<"$line")
        f=$(sed -E 's/^([A-Za-z-]+: )?([0-9]+) passed, ([0-9]+) failed.*/\3/' <<<"$line")
        if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then
            f=1 # it crashed or hung after its summary
        fi
    elif [ "$rc" -eq 0 ]; then
        p=1 f=0
    else
        p=0 f=1
    fi
    total_pass=$((total_pass + p))
    total_fail=$((total_fail + f))
    if [ "$rc" -ne 0 ] || [ "$f" -ne 0 ]; then
        failed_parts+=("$name")
        printf '%-22s FAILED (%s passed, %s failed, %ss) - last lines of %s:\n' "$name" "$p" "$f" "$secs" "$log"
        tail -n 25 "$log" | sed 's/^/    /'
    else
        printf '%-22s ok     (%s passed, %s failed, %ss)\n' "$name" "$p" "$f" "$secs"
    fi
}

echo "rmk make check: logs in $LOGS/"
part build "$MAKE" -j2 all
for c in f16 d32 f32 d16; do
    part "host-$c" ./build/host/$c/tests
done
part build-asan "$MAKE" -j2 build/asan/f16/tests build/asan/d32/tests
for c in f16 d32; do
    part "asan-$c" ./build/asan/$c/tests
done
part tools "$MAKE" -j2 check-tools
part valgrind bash scripts/valgrind-tests.sh ./build/host/f16/tests ./build/host/d32/tests
part freestanding "$MAKE" freestanding
part stack-bound "$MAKE" stack
part cmake bash scripts/check-cmake.sh
part static-analysis bash scripts/static-analysis.sh
part loop-bounds bash scripts/check-loop-bounds.sh
part fuzz-tools bash scripts/ensure-fuzz-tools.sh
part fuzz "$MAKE" fuzz-check

# The four QEMU targets, two at a time (two cores).
part ensure-tools bash scripts/ensure-tools.sh
part build-targets "$MAKE" -j2 targets
run_target() {
    local t=$1
    local log="$LOGS/target-$t.log"
    local start=$SECONDS
    bash scripts/run-qemu.sh "$t" "build/$t/tests.elf" >"$log" 2>&1
    echo "$? $((SECONDS - start))" >"$LOGS/target-$t.rc"
}
targets=(cortex-m3 cortex-m4f cortex-m7 rv32imac)
for pair in "0 1" "2 3"; do
    set -- $pair
    run_target "${targets[$1]}" &
    run_target "${targets[$2]}" &
    wait
done
for t in "${targets[@]}"; do
    read -r rc secs <"$LOGS/target-$t.rc"
    record "target-$t" "$rc" "$LOGS/target-$t.log" "$secs"
done

# The same real type gives the same bits everywhere (rmk_test_bits lines).
part bits-float bash scripts/compare-bits.sh "$LOGS/host-f16.log" "$LOGS/target-cortex-m3.log" \
    "$LOGS/target-cortex-m4f.log" "$LOGS/target-rv32imac.log"
part bits-double bash scripts/compare-bits.sh "$LOGS/host-d32.log" "$LOGS/target-cortex-m7.log"

echo
if [ ${#failed_parts[@]} -ne 0 ]; then
    echo "failed parts: ${failed_parts[*]}"
fi
echo "total: $total_pass passed, $total_fail failed"
[ ${#failed_parts[@]} -eq 0 ] && [ "$total_fail" -eq 0 ]
