#!/usr/bin/env bash
# bench_cases.sh - `rmk mesh CASE --quiet` for the six CASES.md cases, one
# JSON line each (vertices, triangles, min/mean q, mean l/h, stop,
# iterations, time_s, arena peak, the bar and meets_bar). A case that fails
# prints {"command":"mesh","case":...,"error":...} and the script goes on;
# the exit status is 1 if any case failed.
#
#   bash bench/bench_cases.sh          (RMK=path/to/rmk to use another binary)
set -uo pipefail
cd "$(dirname "$0")/.."
rmk=${RMK:-build/host/rmk}
out=${BENCH_OUT:-build/bench/cases}
mkdir -p "$out"
fail=0
for c in circle rect_hole polygon ellipse square_sources naca; do
    if ! json=$("$rmk" mesh "$c" --quiet -o "$out/$c.msh" 2>"$out/$c.err"); then
        msg=$(tr -d '"\\' <"$out/$c.err" | head -n 1)
        echo "{\"command\":\"mesh\",\"case\":\"$c\",\"error\":\"$msg\"}"
        fail=1
        continue
    fi
    echo "$json"
done
exit $fail
