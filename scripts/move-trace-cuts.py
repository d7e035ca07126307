#!/usr/bin/env python3
"""move-trace-cuts.py FILE: where the mover's calls leave the mesh.

FILE is the output of the cortex-m4f bench built with BENCH_MV_TRACE (one
"trace" line per period, then the run's "move" line), e.g. a deadline
scan with traces:

  make -s BUILD=build-tr BENCH_TGT_NAMES=move \\
      BENCH_EXTRA="-DBENCH_MV_TRACE -DBENCH_MV_DEADLINE_SCAN" \\
      bench-cortex-m4f > trace.txt
  python3 scripts/move-trace-cuts.py trace.txt

For each case it groups the periods of the motion (the first 800, after
the first 5) by how the call ended: "done" (the deadline did not cut it)
or the stage the cut left the mover in (rmk_move.c's ST_ numbers), and
prints per group the periods, the lowest mesh min q after the call and
the periods below 0.3 (docs/move.md, round 17). Then the runs whose
minimum fell below 0.3, with the period and the stage of that minimum.
"""
import json
import sys

MOTION = 800
SKIP = 5
LOW = 3000  # min q 0.3, x10000


def runs(path):
    """(summary, [trace lines]) per run, in file order."""
    out = []
    cur = []
    with open(path) as f:
        for line in f:
            if line.startswith('{"bench":"trace"'):
                cur.append(json.loads(line))
            elif line.startswith('{"bench":"move"'):
                out.append((json.loads(line), cur))
                cur = []
    return out


def main():
    if len(sys.argv) != 2:
        sys.stderr.write("usage: move-trace-cuts.py FILE\n")
        return 2
    all_runs = runs(sys.argv[1])
    if not all_runs or "mesh_q_x10000" not in (all_runs[0][1] or [{}])[0]:
        sys.stderr.write("move-trace-cuts.py: no trace lines with mesh_q_x10000\n")
        return 1
    cases = sorted({s["case"] for s, _ in all_runs})
    for case in cases:
        groups = {}
        for s, trace in all_runs:
            if s["case"] != case:
                continue
            for d in trace[SKIP:MOTION]:
                key = "stage %d" % d["stage"] if d["deadline_out"] else "done"
                groups.setdefault(key, []).append(d["mesh_q_x10000"])
        print(case)
        for key in sorted(groups):
            q = groups[key]
            print("  %-9s periods %6d  lowest %.4f  below 0.3 %d"
                  % (key, len(q), min(q) / 10000.0, sum(x < LOW for x in q)))
    for s, trace in all_runs:
        part = trace[:MOTION]
        if not part:
            continue
        low = min(part, key=lambda d: d["mesh_q_x10000"])
        if low["mesh_q_x10000"] < LOW:
            how = "stage %d" % low["stage"] if low["deadline_out"] else "done"
            print("%s deadline %d: min q %.4f at period %d (%s, lag_cycles %d)"
                  % (s["case"], s["deadline_instr"], low["mesh_q_x10000"] / 10000.0,
                     low["k"], how, low["lag_cycles"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
