#!/usr/bin/env python3
"""Writes a uniform triangle mesh of the square [-1,1]^2 with a per-node size
field "h0" that jumps across a thin curved band, as Gmsh MSH 2.2 ASCII: the
input of `make demo` (scripts/demo.sh) and of bench/bench_remesh.sh (the
remeshing setup of CASES.md, "Larger work, for speed").

The mesh: rows of nodes h * sqrt(3)/2 apart, h apart within a row, every
other row shifted by h/2 (with the square's sides kept as nodes), the strip
between two rows triangulated by a merge (the shorter diagonal first): near-equilateral triangles of
edge h, ~ 4 / (0.433 h^2) of them (h = 0.01: ~93k).

The size field: h0 = HIN at the nodes within BAND of the circle of radius
RADIUS about the origin, HOUT elsewhere.

Standard library only.

Usage: python3 tools/gen_demo.py OUT.msh [--h H] [--radius R] [--band B]
                                 [--hin A] [--hout B]
  defaults: --h 0.025 --radius 0.6 --band 0.015 --hin 0.004 --hout 0.2 (the demo)
  the CASES.md remeshing setup: --h 0.01 --radius 0.5 --band 0.005
                                --hin 0.001 --hout 0.1
"""
import argparse
import math
import sys


def build(h):
    dy_target = h * math.sqrt(3.0) / 2.0
    ny = max(1, int(round(2.0 / dy_target)))
    nx = max(1, int(round(2.0 / h)))
    dx = 2.0 / nx
    rows = []   # per row: list of node indices, left to right
    xs, ys = [], []
    for j in range(ny + 1):
        y = -1.0 + 2.0 * j / ny
        if j == ny:
            y = 1.0
        if j % 2 == 0:
            rx = [-1.0 + i * dx for i in range(nx + 1)]
        else:
            rx = [-1.0] + [-1.0 + (i + 0.5) * dx for i in range(nx)] + [1.0]
        rx[0], rx[-1] = -1.0, 1.0
        row = []
        for x in rx:
            row.append(len(xs))
            xs.append(x)
            ys.append(y)
        rows.append(row)
    tris = []
    for j in range(ny):
        a, b = rows[j], rows[j + 1]          # bottom, top
        i = k = 0
        while i < len(a) - 1 or k < len(b) - 1:
            if i == len(a) - 1:
                adv_bottom = False
            elif k == len(b) - 1:
                adv_bottom = True
            else:   # the shorter new diagonal
                d_bottom = (xs[a[i + 1]] - xs[b[k]]) ** 2 + (ys[a[i + 1]] - ys[b[k]]) ** 2
                d_top = (xs[b[k + 1]] - xs[a[i]]) ** 2 + (ys[b[k + 1]] - ys[a[i]]) ** 2
                adv_bottom = d_bottom <= d_top
            if adv_bottom:
                tris.append((a[i], a[i + 1], b[k]))      # counter-clockwise
                i += 1
            else:
                tris.append((a[i], b[k + 1], b[k]))
                k += 1
    return xs, ys, tris


def size_field(xs, ys, radius, band, hin, hout):
    return [hin if abs(math.hypot(x, y) - radius) <= band else hout for x, y in zip(xs, ys)]


def write_msh(path, xs, ys, tris, h0):
    out = []
    out.append("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n")
    out.append("$Nodes\n%d\n" % len(xs))
    out.extend("%d %.17g %.17g 0\n" % (k + 1, x, y) for k, (x, y) in enumerate(zip(xs, ys)))
    out.append("$EndNodes\n$Elements\n%d\n" % len(tris))
    out.extend("%d 2 2 1 1 %d %d %d\n" % (k + 1, t[0] + 1, t[1] + 1, t[2] + 1) for k, t in enumerate(tris))
    out.append("$EndElements\n")
    out.append('$NodeData\n1\n"h0"\n1\n0\n3\n0\n1\n%d\n' % len(xs))
    out.extend("%d %.17g\n" % (k + 1, v) for k, v in enumerate(h0))
    out.append("$EndNodeData\n")
    with open(path, "w") as f:
        f.write("".join(out))


def main(argv):
    p = argparse.ArgumentParser(description="uniform mesh of [-1,1]^2 with a jumping size field h0 (MSH 2.2)")
    p.add_argument("out")
    p.add_argument("--h", type=float, default=0.025, help="edge length of the uniform mesh")
    p.add_argument("--radius", type=float, default=0.6, help="radius of the circle of the band")
    p.add_argument("--band", type=float, default=0.015, help="half width of the band")
    p.add_argument("--hin", type=float, default=0.004, help="h0 in the band")
    p.add_argument("--hout", type=float, default=0.2, help="h0 elsewhere")
    a = p.parse_args(argv)
    if not (a.h > 0 and a.band >= 0 and a.hin > 0 and a.hout > 0):
        p.error("sizes must be > 0")
    xs, ys, tris = build(a.h)
    h0 = size_field(xs, ys, a.radius, a.band, a.hin, a.hout)
    write_msh(a.out, xs, ys, tris, h0)
    nin = sum(1 for v in h0 if v == a.hin)
    sys.stderr.write("gen_demo: %s: %d nodes, %d triangles, %d nodes in the band (h0 %g), h0 %g elsewhere\n"
                     % (a.out, len(xs), len(tris), nin, a.hin, a.hout))


if __name__ == "__main__":
    main(sys.argv[1:])
