#!/usr/bin/env bash
# bench_move_deadline.sh - the moving-mesh demos on cortex-m4f (QEMU,
# -icount shift=0) under a deadline of 100,000, 120,000, .. 300,000
# instructions a period (the mover's defaults, learning its costs, no work
# budget; bench/target/bench_move_target.c built with
# BENCH_MV_DEADLINE_SCAN): what the quality during the motion is when the
# period is cut, as a firmware cuts it. The minimum of one run is chaotic
# (the cuts fall where the timer's phase puts them), so the figures of
# merit are over the scan (docs/move.md, round 14).
#
# One JSON line per run: {"bench":"move_deadline","case","deadline_instr",
# "instr_max","instr_mean","min_q","final_min_q","recovery_steps"
# (4294967295: never above 0.6),"periods_over_deadline","invalid",
# "errors"}, then per case over the deadlines from 140,000: the runs, the
# mean of the minima, the runs whose minimum stays >= 0.3 and the runs
# that recovered; then {"bench":"move_deadline_total"}.
#
#   bash bench/bench_move_deadline.sh     (about a minute; needs the
#                                          cortex-m4f tools, as make check)
#
# DEADLINE_EXTRA adds flags to the bench, e.g. another grid:
# DEADLINE_EXTRA="-DBENCH_MV_SCAN_FROM=130000u -DBENCH_MV_SCAN_TO=290000u";
# DEADLINE_BUILD the build directory (default build-deadline).
#
# Exit status 1 when the bench failed or a mesh was invalid.
set -uo pipefail
cd "$(dirname "$0")/.." || exit 2
build=${DEADLINE_BUILD:-build-deadline}
out="$build/bench"
mkdir -p "$out"
lines="$out/move_deadline.jsonl"
# the flag is not a make dependency: the bench object is built again
rm -f "$build/cortex-m4f/obj/bench/target/bench_move_target.o"
if ! make -s BUILD="$build" BENCH_TGT_NAMES=move BENCH_EXTRA="-DBENCH_MV_DEADLINE_SCAN ${DEADLINE_EXTRA:-}" \
        bench-cortex-m4f >"$out/raw.jsonl"; then
    echo '{"bench":"move_deadline_total","error":"the cortex-m4f bench failed"}'
    exit 1
fi
grep '"bench":"move"' "$out/raw.jsonl" | awk '
    function num(k,   m) { if (match($0, "\"" k "\":[-0-9.e]+")) { m = substr($0, RSTART, RLENGTH); sub(/.*:/, "", m); return m } return "null" }
    function str(k,   m) { if (match($0, "\"" k "\":\"[^\"]*\"")) { m = substr($0, RSTART, RLENGTH); sub(/^[^:]*:"/, "", m); sub(/"$/, "", m); return m } return "" }
    { printf "{\"bench\":\"move_deadline\",\"case\":\"%s\",\"deadline_instr\":%s,\"instr_max\":%s,\"instr_mean\":%s,\"min_q\":%.4f,\"final_min_q\":%.4f,\"recovery_steps\":%s,\"periods_over_deadline\":%s,\"invalid\":%s,\"errors\":%s}\n",
             str("case"), num("deadline_instr"), num("instr_max"), num("instr_mean"),
             num("min_q_x10000") / 10000.0, num("final_min_q_x10000") / 10000.0,
             num("recovery_steps"), num("periods_over_deadline"), num("invalid"), num("errors") }' |
    tee "$lines"
fail=0
if [ ! -s "$lines" ] || grep -q '"invalid":[1-9]\|"errors":[1-9]' "$lines"; then
    fail=1
fi
awk '
    function num(k,   m) { if (match($0, "\"" k "\":[-0-9.e]+")) { m = substr($0, RSTART, RLENGTH); sub(/.*:/, "", m); return m + 0 } return -1 }
    function str(k,   m) { if (match($0, "\"" k "\":\"[^\"]*\"")) { m = substr($0, RSTART, RLENGTH); sub(/^[^:]*:"/, "", m); sub(/"$/, "", m); return m } return "" }
    {
        c = str("case"); total++
        if (num("invalid") > 0 || num("errors") > 0) { bad++ }
        if (num("deadline_instr") < 140000) { next }
        keys[c] = 1; n[c]++; s[c] += num("min_q")
        if (num("min_q") >= 0.3) { ok[c]++ }
        if (num("recovery_steps") != 4294967295) { rec[c]++ }
    }
    END {
        for (c in keys) {
            printf "{\"bench\":\"move_deadline_summary\",\"case\":\"%s\",\"from_140000_runs\":%d,\"mean_min_q\":%.3f,\"runs_min_q_ge_0_3\":%d,\"recovered\":%d}\n",
                   c, n[c], s[c] / n[c], ok[c] + 0, rec[c] + 0
        }
        printf "{\"bench\":\"move_deadline_total\",\"runs\":%d,\"failed\":%d}\n", total, bad + 0
    }' "$lines" | sort
exit "$fail"
