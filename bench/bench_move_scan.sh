#!/usr/bin/env bash
# bench_move_scan.sh - the moving-mesh demos under work budgets far below
# one cycle per period (docs/move.md, "Quality"): each demo for 1000
# periods at every budget of SCAN_BUDGETS (default 300, 350, .., 1500
# units; a cycle is ~5,000), in double (build/host/rmk) and in float
# (build-f16/host/rmk, the cortex-m4f bits), so 100 runs:
#
#   rmk move CASE --steps 1000 --budget B --every 1000 -o DIR [SCAN_ARGS]
#
# One budget starves the mesh differently from the next, and the minimum
# during the motion of one run is chaotic (docs/move.md, round 11), so
# the figures of merit are over the scan. One JSON line per run:
# {"bench":"move_scan","case","real","budget","min_q","low_steps" (steps
# with min q < 0.3),"final_min_q","recovered" (final min q > 0.6),
# "invalid"}, then one summary line per case and real type: runs,
# recovered, and over the budgets from 800 units (3 to 6 periods a
# cycle, what a 1 ms deadline gives on cortex-m4f): the mean of the
# minima, the runs whose minimum stays >= 0.3 and the steps below 0.3;
# then {"bench":"move_scan_total"} with all runs recovered and invalid.
#
#   bash bench/bench_move_scan.sh            (SCAN_ARGS="--mend 0" to compare
#                                              the mover without its mend;
#                                              SCAN_BUDGETS="800 1000" for fewer)
#
# Exit status 1 when a mesh was invalid or a run failed. About a minute.
set -uo pipefail
cd "$(dirname "$0")/.." || exit 2
budgets=${SCAN_BUDGETS:-$(seq 300 50 1500)}
extra=${SCAN_ARGS:-}
out=${BENCH_OUT:-build/bench/move_scan}
mkdir -p "$out"
make -s build/host/rmk >/dev/null || exit 1
make -s BUILD=build-f16 TOOL_CFG=f16 build-f16/host/rmk >/dev/null || exit 1

fail=0
runs="$out/runs.jsonl"
: >"$runs"
for tool in build/host/rmk:double build-f16/host/rmk:float; do
    bin=${tool%%:*}
    real=${tool#*:}
    for c in rotating_ellipse piston; do
        for b in $budgets; do
            # shellcheck disable=SC2086  # SCAN_ARGS is a list of options
            "$bin" move "$c" --steps 1000 --budget "$b" --every 1000 -o "$out/frames" $extra \
                >"$out/run.jsonl" 2>"$out/run.err"
            rc=$?
            summary=$(grep '"summary":true' "$out/run.jsonl" | tail -n 1)
            if [ -z "$summary" ]; then
                echo "{\"bench\":\"move_scan\",\"case\":\"$c\",\"real\":\"$real\",\"budget\":$b,\"error\":\"$(tr -d '"\\' <"$out/run.err" | head -n 1)\",\"status\":$rc}" |
                    tee -a "$runs"
                fail=1
                continue
            fi
            low=$(grep '"step":' "$out/run.jsonl" | sed -n 's/.*"min_q":\([0-9.]*\).*/\1/p' |
                  awk '$1 < 0.3 { n++ } END { print n + 0 }')
            printf '%s\n' "$summary" | awk -v c="$c" -v real="$real" -v b="$b" -v low="$low" -v rc="$rc" '
                function num(k,   m) { if (match($0, "\"" k "\":[-0-9.e]+")) { m = substr($0, RSTART, RLENGTH); sub(/.*:/, "", m); return m } return "null" }
                { fq = num("final_min_q"); inv = num("invalid")
                  printf "{\"bench\":\"move_scan\",\"case\":\"%s\",\"real\":\"%s\",\"budget\":%d,\"min_q\":%s,\"low_steps\":%d,\"final_min_q\":%s,\"recovered\":%s,\"invalid\":%s,\"status\":%d}\n",
                         c, real, b, num("min_q"), low, fq, (fq > 0.6 ? "true" : "false"), inv, rc }' |
                tee -a "$runs"
            if [ "$rc" -ne 0 ]; then
                fail=1
            fi
        done
    done
done
awk '
    function num(k,   m) { if (match($0, "\"" k "\":[-0-9.e]+")) { m = substr($0, RSTART, RLENGTH); sub(/.*:/, "", m); return m + 0 } return -1 }
    function str(k,   m) { if (match($0, "\"" k "\":\"[^\"]*\"")) { m = substr($0, RSTART, RLENGTH); sub(/^[^:]*:"/, "", m); sub(/"$/, "", m); return m } return "" }
    /"bench":"move_scan"/ {
        k = str("case") SUBSEP str("real"); keys[k] = 1; n[k]++; total++
        if ($0 ~ /"error"/) { bad++; next }
        if ($0 ~ /"recovered":true/) { rec[k]++; recall++ }
        if (num("invalid") > 0) { inv++ }
        if (num("budget") >= 800) { m[k]++; s[k] += num("min_q"); if (num("min_q") >= 0.3) ok[k]++; low[k] += num("low_steps") }
    }
    END {
        for (k in keys) {
            split(k, p, SUBSEP)
            printf "{\"bench\":\"move_scan_summary\",\"case\":\"%s\",\"real\":\"%s\",\"runs\":%d,\"recovered\":%d,\"from_800_runs\":%d,\"from_800_mean_min_q\":%.3f,\"from_800_runs_min_q_ge_0_3\":%d,\"from_800_low_steps\":%d}\n",
                   p[1], p[2], n[k], rec[k] + 0, m[k] + 0, (m[k] ? s[k] / m[k] : 0), ok[k] + 0, low[k] + 0
        }
        printf "{\"bench\":\"move_scan_total\",\"runs\":%d,\"recovered\":%d,\"invalid\":%d,\"failed\":%d}\n", total, recall + 0, inv + 0, bad + 0
    }' "$runs" | sort
if grep -q '"invalid":[1-9]' "$runs"; then
    fail=1
fi
exit "$fail"
