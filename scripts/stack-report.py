#!/usr/bin/env python3
"""stack-report.py [--target NAME] FILE.ci... - worst-case stack of every public rmk function.

Reads the call graphs GCC writes with -fstack-usage -fcallgraph-info=su
(one VCG file per object, `.ci`). Each defined function is a node whose label
ends in "N bytes (static|dynamic|dynamic,bounded)"; a callee that is only
declared in that object is a node without a size; an edge is a call.
Static functions are titled "file:name", global ones "name", so the files
join into one graph by title.

worst(f) = frame(f) + max(worst(callee) for each callee of f)

Public functions are the global ones whose name starts with rmk_. Exit status
is 1 when the call graph has a cycle (recursion is forbidden in rmk) or a
function has an unbounded dynamic frame (alloca, VLA). Calls through function
pointers (GCC's __indirect_call placeholder) and calls to functions outside
the given objects (port hooks, libgcc helpers) cannot be bounded here: they
are flagged in the table and counted as 0 bytes. Exit 0 otherwise.
"""
import re
import os
import sys

NODE_RE = re.compile(r'node:\s*\{\s*title:\s*"((?:[^"\\]|\\.)*)"\s*label:\s*"((?:[^"\\]|\\.)*)"')
EDGE_RE = re.compile(r'edge:\s*\{\s*sourcename:\s*"((?:[^"\\]|\\.)*)"\s*targetname:\s*"((?:[^"\\]|\\.)*)"')
SIZE_RE = re.compile(r'(\d+) bytes \(([a-z,]+)\)')
INDIRECT = "__indirect_call"


def parse(paths):
    frames = {}    # title -> (bytes, qualifier)
    callees = {}   # title -> set of titles
    for path in paths:
        try:
            with open(path, encoding="utf-8", errors="replace") as fh:
                text = fh.read()
        except OSError as err:
            sys.exit("stack-report: cannot read %s: %s" % (path, err))
        for title, label in NODE_RE.findall(text):
            m = SIZE_RE.search(label.replace("\\n", "\n"))
            if m:
                frames[title] = (int(m.group(1)), m.group(2))
        for src, dst in EDGE_RE.findall(text):
            callees.setdefault(src, set()).add(dst)
    return frames, callees


def main(argv):
    args = argv[1:]
    target = "cortex-m4f"
    if len(args) >= 2 and args[0] == "--target":
        target, args = args[1], args[2:]
    if not args:
        print("usage: stack-report.py [--target NAME] FILE.ci...", file=sys.stderr)
        return 2
    frames, callees = parse(args)
    if not frames:
        print("stack-report: no functions found in the .ci files", file=sys.stderr)
        return 1

    worst = {}      # title -> (bytes, path list, flags set)
    errors = []
    # Iterative DFS with colours: 0 new, 1 on the stack, 2 done.
    colour = {}
    for root in sorted(frames):
        if colour.get(root) == 2:
            continue
        stack = [(root, iter(sorted(callees.get(root, ()))))]
        colour[root] = 1
        while stack:
            node, it = stack[-1]
            advanced = False
            for c in it:
                if c not in frames:
                    continue  # external or indirect: handled when node is finished
                if colour.get(c) == 1:
                    cyc = [n for n, _ in stack]
                    cyc = cyc[cyc.index(c):] + [c]
                    errors.append("recursion: " + " -> ".join(cyc))
                    continue
                if colour.get(c) != 2:
                    colour[c] = 1
                    stack.append((c, iter(sorted(callees.get(c, ())))))
                    advanced = True
                    break
            if advanced:
                continue
            stack.pop()
            own, qual = frames[node]
            flags = set()
            if qual == "dynamic":
                flags.add("dynamic")
                errors.append("unbounded dynamic stack in %s" % node)
            elif qual != "static":
                flags.add(qual)
            best, best_path = 0, []
            for c in sorted(callees.get(node, ())):
                if c == INDIRECT:
                    flags.add("indirect-call")
                elif c not in frames:
                    flags.add("calls:" + c)
                elif c in worst:
                    cb, cp, cf = worst[c]
                    flags |= cf
                    if cb > best:
                        best, best_path = cb, cp
            worst[node] = (own + best, [node] + best_path, flags)
            colour[node] = 2

    public = sorted(t for t in frames if ":" not in t and t.startswith("rmk_"))
    name_w = max([len("function")] + [len(t) for t in public])
    print("worst-case stack per public function (%s, -Os; bytes)" % target)
    print("%-*s %6s %8s  %s" % (name_w, "function", "frame", "worst", "deepest path / flags"))
    for t in public:
        total, path, flags = worst.get(t, (frames[t][0], [t], set()))
        short = [p.split(":")[-1] for p in path]
        note = " > ".join(short[1:]) if len(short) > 1 else "-"
        if flags:
            note += "  [" + ", ".join(sorted(flags)) + "]"
        print("%-*s %6d %8d  %s" % (name_w, t, frames[t][0], total, note))
    if public:
        top = max(public, key=lambda t: worst[t][0])
        print("largest: %s = %d bytes (%d public functions)" % (top, worst[top][0], len(public)))
    else:
        print("no public rmk_ functions found")
    unbounded = sorted({f for t in public for f in worst[t][2]
                        if f == "indirect-call" or f.startswith("calls:")})
    if unbounded:
        print("not bounded here (counted as 0): " + ", ".join(unbounded))
    # The budget, set from measurement (docs/footprint.md): the largest public
    # call measured 1560 bytes on the day it was set; 2048 leaves room for
    # growth and still fits the smallest stack a firmware would reserve.
    budget = int(os.environ.get("RMK_STACK_BUDGET", "2048"))
    over = [t for t in public if worst[t][0] > budget]
    for t in over:
        errors.append("%s needs %d bytes of stack, over the budget of %d" % (t, worst[t][0], budget))
    print("stack budget: %d bytes, %s" % (budget, "exceeded" if over else "kept"))
    for e in errors:
        print("stack-report: ERROR: " + e, file=sys.stderr)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
