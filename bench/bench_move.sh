#!/usr/bin/env bash
# bench_move.sh - the moving-mesh demos of issue 6 (docs/move_demos.md),
# long runs: each demo for 1000 periods at the default scale (~500
# vertices), no work budget, one JSON line per demo:
#
#   rmk move rotating_ellipse --steps 1000 --every 100 -o build/bench/move/rotating_ellipse
#   rmk move piston           --steps 1000 --every 100 -o build/bench/move/piston
#
# Each line: min_q (the lowest min q over the 1001 meshes, step 0 = the
# initial mesh included) and the step where it was, recovery_steps (steps
# after the motion stopped at step 800 until min q > 0.6; null if never),
# final_min_q / final_mean_q, max_vertices and capacity, max_work /
# mean_work / p99_work (work units per period) and work_bound (the
# header's worst case for the capacities), time_per_step_us (rmk's own
# clock around the periods only) and wall_s (the whole command, with the
# mesh checks and the SVG frames), invalid (meshes failing rmk_mesh2_check),
# errors, the final mesh hash (double, 32-bit indices) and "pass": no
# invalid mesh, min q >= 0.3, recovery within 20 steps, vertices within the
# capacity (the issue's bars).
#
#   bash bench/bench_move.sh         (RMK=path/to/rmk to use another binary,
#                                     STEPS=N for another length)
set -uo pipefail
cd "$(dirname "$0")/.."
rmk=${RMK:-build/host/rmk}
out=${BENCH_OUT:-build/bench/move}
steps=${STEPS:-1000}
mkdir -p "$out"
fail=0

now() { date +%s.%N; }

# jget KEY JSON: the value of a top-level number or string key.
jget() {
    printf '%s' "$2" | sed -n "s/.*\"$1\":\"\{0,1\}\([^,\"}]*\).*/\1/p"
}

for c in rotating_ellipse piston; do
    t0=$(now)
    "$rmk" move "$c" --steps "$steps" --every 100 -o "$out/$c" >"$out/$c.jsonl" 2>"$out/$c.err"
    rc=$?
    t1=$(now)
    summary=$(grep '"summary":true' "$out/$c.jsonl" | tail -n 1)
    if [ -z "$summary" ]; then
        echo "{\"bench\":\"move_$c\",\"error\":\"$(tr -d '"\\' <"$out/$c.err" | head -n 1)\",\"status\":$rc}"
        fail=1
        continue
    fi
    # the 99th percentile of the work per period (steps 1..N)
    p99=$(grep '"step":' "$out/$c.jsonl" | sed -n 's/.*"work":\([0-9]*\).*/\1/p' | tail -n +2 | sort -n |
          awk '{ w[NR] = $1 } END { k = int(0.99 * NR + 0.999999); if (k < 1) k = 1; print (NR ? w[k] : 0) }')
    awk -v c="$c" -v rc="$rc" -v wall="$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }')" \
        -v steps="$(jget steps "$summary")" -v minq="$(jget min_q "$summary")" \
        -v minqs="$(jget min_q_step "$summary")" -v rec="$(jget recovery_steps "$summary")" \
        -v fminq="$(jget final_min_q "$summary")" -v fmeanq="$(jget final_mean_q "$summary")" \
        -v maxv="$(jget max_vertices "$summary")" -v cap="$(jget capacity "$summary")" \
        -v v0="$(jget initial_vertices "$summary")" \
        -v maxw="$(jget max_work "$summary")" -v meanw="$(jget mean_work "$summary")" -v p99="$p99" \
        -v bound="$(jget work_bound "$summary")" -v tps="$(jget time_per_step_us "$summary")" \
        -v inv="$(jget invalid "$summary")" -v err="$(jget errors "$summary")" \
        -v ncu="$(jget not_caught_up "$summary")" -v hash="$(jget hash "$summary")" 'BEGIN {
        pass = (rc == 0 && inv == 0 && err == 0 && minq >= 0.3 && rec != "null" && rec <= 20 && maxv <= cap)
        printf "{\"bench\":\"move_%s\",\"steps\":%s,\"min_q\":%s,\"min_q_step\":%s,\"recovery_steps\":%s,", c, steps, minq, minqs, rec
        printf "\"final_min_q\":%s,\"final_mean_q\":%s,\"initial_vertices\":%s,\"max_vertices\":%s,\"capacity\":%s,", fminq, fmeanq, v0, maxv, cap
        printf "\"max_work\":%s,\"mean_work\":%s,\"p99_work\":%s,\"work_bound\":%s,\"not_caught_up\":%s,", maxw, meanw, p99, bound, ncu
        printf "\"time_per_step_us\":%s,\"wall_s\":%s,\"invalid\":%s,\"errors\":%s,\"hash\":\"%s\",\"pass\":%s}\n", tps, wall, inv, err, hash, pass ? "true" : "false"
    }'
    [ "$rc" -eq 0 ] || fail=1
done
exit $fail
