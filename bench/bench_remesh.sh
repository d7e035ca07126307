#!/usr/bin/env bash
# bench_remesh.sh - the "Larger work, for speed" runs of CASES.md, one JSON
# line each:
#
#   remesh_band  a uniform mesh of [-1,1]^2 at h = 0.01 (~93k triangles,
#                tools/gen_demo.py) with h0 = 0.001 at the nodes within 0.005
#                of the circle r = 0.5 and 0.1 elsewhere, remeshed by
#                `rmk remesh IN -g 0.3` (mmg2d 5.8 -hgrad 1.35: 0.8 s, 21 MB,
#                min q 0.52, mean q 0.93)
#   disc_h0.01   `rmk mesh circle -s 0.05`  (uniform unit disc, h = 0.01)
#   disc_h0.005  `rmk mesh circle -s 0.025` (h = 0.005)
#   disc_h0.0025 `rmk mesh circle -s 0.0125` (h = 0.0025, ~1.16M triangles)
#
# Each line: time_s (rmk's own, without file I/O), wall_s (the whole
# command, with reading and writing the files), triangles, triangles_per_s
# (output triangles / time_s), min_q, mean_q, arena_peak_bytes,
# bytes_per_vertex, and the run's full JSON summary under "rmk".
# The remesh needs python3 (standard library) for its input; without it
# that line is an error line.
#
#   bash bench/bench_remesh.sh         (RMK=path/to/rmk to use another binary)
set -uo pipefail
cd "$(dirname "$0")/.."
rmk=${RMK:-build/host/rmk}
out=${BENCH_OUT:-build/bench/remesh}
mkdir -p "$out"
fail=0

now() { date +%s.%N; }

# jget KEY JSON: the value of a top-level number or string key.
jget() {
    printf '%s' "$2" | sed -n "s/.*\"$1\":\"\{0,1\}\([^,\"}]*\).*/\1/p"
}

# report NAME INPUT_TRIANGLES WALL JSON
report() {
    local name=$1 nin=$2 wall=$3 json=$4
    local t tri
    t=$(jget time_s "$json")
    tri=$(jget triangles "$json")
    awk -v n="$name" -v nin="$nin" -v w="$wall" -v t="$t" -v tri="$tri" \
        -v minq="$(jget min_q "$json")" -v meanq="$(jget mean_q "$json")" \
        -v peak="$(jget arena_peak_bytes "$json")" -v bpv="$(jget bytes_per_vertex "$json")" \
        -v stop="$(jget stop "$json")" -v it="$(jget iterations "$json")" -v js="$json" 'BEGIN {
        printf "{\"bench\":\"%s\",", n
        if (nin != "") printf "\"input_triangles\":%s,", nin
        printf "\"time_s\":%s,\"wall_s\":%.3f,\"triangles\":%s,\"triangles_per_s\":%.0f,", t, w, tri, (t > 0 ? tri / t : 0)
        printf "\"min_q\":%s,\"mean_q\":%s,\"stop\":\"%s\",\"iterations\":%s,", minq, meanq, stop, it
        printf "\"arena_peak_bytes\":%s,\"bytes_per_vertex\":%s,\"rmk\":%s}\n", peak, bpv, js
    }'
}

# run NAME INPUT_TRIANGLES CMD...: runs, then reports or prints an error line.
run() {
    local name=$1 nin=$2 t0 t1 json
    shift 2
    t0=$(now)
    if ! json=$("$@" 2>"$out/$name.err"); then
        echo "{\"bench\":\"$name\",\"error\":\"$(tr -d '"\\' <"$out/$name.err" | head -n 1)\"}"
        fail=1
        return
    fi
    t1=$(now)
    report "$name" "$nin" "$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')" "$json"
}

# 1. The remeshing setup.
in=$out/band_in.msh
if command -v python3 >/dev/null 2>&1 &&
    python3 tools/gen_demo.py "$in" --h 0.01 --radius 0.5 --band 0.005 --hin 0.001 --hout 0.1 2>"$out/gen.err"; then
    nin=$(sed -n '/^\$Elements/{n;p;q}' "$in")
    run remesh_band "$nin" "$rmk" remesh "$in" -g 0.3 --quiet -o "$out/band_out.msh"
else
    echo "{\"bench\":\"remesh_band\",\"error\":\"no input: python3 missing or tools/gen_demo.py failed\"}"
    fail=1
fi

# 2. The uniform unit disc (case circle, h = 0.2 x SCALE).
run disc_h0.01 "" "$rmk" mesh circle -s 0.05 --quiet -o "$out/disc_h0.01.msh"
run disc_h0.005 "" "$rmk" mesh circle -s 0.025 --quiet -o "$out/disc_h0.005.msh"
# the size of the issue's bar (~1M triangles; Triangle 1.6 -pq30: 1.84M in 2.2 s)
run disc_h0.0025 "" "$rmk" mesh circle -s 0.0125 --quiet -o "$out/disc_h0.0025.msh"
exit $fail
