#!/usr/bin/env python3
"""move-trace-cuts.py [--ops [--motion N]] FILE: where the mover's calls
leave the mesh, or (--ops) which periods cost what.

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

With --ops (runs without a deadline, e.g. `make bench-cortex-m4f` built
with BENCH_EXTRA=-DBENCH_MV_TRACE) it splits the first N periods of each
run (--motion N, default 800: the motion of the 1000-step demos) by
whether the period, or it and the one before, made any split, collapse,
flip or polish, and prints per group the periods, the mean and the most
instructions and the periods over the 168,000 goal (docs/move.md,
round 19).
"""
import json
import sys

MOTION = 800
SKIP = 5
LOW = 3000  # min q 0.3, x10000
GOAL = 168000  # instructions a period (issue 6)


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


def operates(d):
    """Did the period make any operation?"""
    return d["splits"] + d["collapses"] + d["flips"] + d["polished"] > 0


def ops_report(all_runs, motion):
    """The instructions of the first `motion` periods of each run without
    a deadline, by the operations of the period and the one before.
    Returns the runs reported."""
    reported = 0
    for s, trace in all_runs:
        if s["deadline_instr"] != 0:
            continue
        reported += 1
        part = trace[:motion]
        groups = [("no operation in the period", []),
                  ("none in it nor the one before", []),
                  ("the others", [])]
        for i, d in enumerate(part):
            now = operates(d)
            before = i > 0 and operates(part[i - 1])
            if not now:
                groups[0][1].append(d["n"])
            if not now and not before:
                groups[1][1].append(d["n"])
            else:
                groups[2][1].append(d["n"])
        print("%s, max_substeps %d, %d periods" % (s["case"], s["max_substeps"], len(part)))
        for name, n in groups:
            if n:
                print("  %-30s periods %4d  mean %7d  max %7d  over %d"
                      % (name, len(n), sum(n) // len(n), max(n), sum(x > GOAL for x in n)))
    return reported


def main():
    args = sys.argv[1:]
    ops = False
    motion = MOTION
    if args[:1] == ["--ops"]:
        ops = True
        args = args[1:]
        if args[:1] == ["--motion"] and len(args) >= 2 and args[1].isdigit():
            motion = int(args[1])
            args = args[2:]
    if len(args) != 1 or args[0].startswith("--"):
        sys.stderr.write("usage: move-trace-cuts.py [--ops [--motion N]] FILE\n")
        return 2
    all_runs = runs(args[0])
    if not all_runs or "mesh_q_x10000" not in (all_runs[0][1] or [{}])[0]:
        sys.stderr.write("move-trace-cuts.py: no trace lines with mesh_q_x10000\n")
        return 1
    if ops:
        if ops_report(all_runs, motion) == 0:
            sys.stderr.write("move-trace-cuts.py: --ops: no run without a deadline\n")
            return 1
        return 0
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
