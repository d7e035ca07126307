#!/usr/bin/env python3
"""Writes the sample meshes data/square_hole.msh (MSH 2.2) and
data/square_hole_41.msh (MSH 4.1, the same mesh): the square [0,1]^2 with a
circular hole of radius 0.25 at its centre, an O-grid of NA x NR quads split
into triangles, boundary lines and corner points as Gmsh writes them, and a
$NodeData field "h0" (a size growing away from the hole).

Usage: python3 tools/gen_sample.py [OUTDIR]   (default: data)
"""
import math
import os
import sys

NA, NR = 32, 6          # angular and radial divisions
R, C = 0.25, 0.5        # hole radius, centre


def build():
    nodes = []          # (x, y)
    for j in range(NR + 1):
        s = j / NR
        for i in range(NA):
            t = 2 * math.pi * i / NA
            dx, dy = math.cos(t), math.sin(t)
            k = 0.5 / max(abs(dx), abs(dy))        # ray to the square side
            # snap the square point exactly (corners and sides)
            ox, oy = C + k * dx, C + k * dy
            ox = min(1.0, max(0.0, round(ox, 15)))
            oy = min(1.0, max(0.0, round(oy, 15)))
            ix, iy = C + R * dx, C + R * dy
            nodes.append(((1 - s) * ix + s * ox, (1 - s) * iy + s * oy))

    def nid(i, j):
        return j * NA + (i % NA)

    tris = []
    for j in range(NR):
        for i in range(NA):
            a, b, c, d = nid(i, j), nid(i + 1, j), nid(i + 1, j + 1), nid(i, j + 1)
            pair = [(a, b, c), (a, c, d)] if (i + j) % 2 == 0 else [(a, b, d), (b, c, d)]
            for t in pair:
                p, q, r = (nodes[v] for v in t)
                area2 = (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
                tris.append(t if area2 > 0 else (t[0], t[2], t[1]))
    inner = [(nid(i, 0), nid(i + 1, 0)) for i in range(NA)]
    outer = [(nid(i, NR), nid(i + 1, NR)) for i in range(NA)]
    corners = [nid(i, NR) for i in range(NA) if (8 * i) % NA == 0 and (8 * i // NA) % 2 == 1]
    h0 = [0.03 + 0.12 * (math.hypot(x - C, y - C) - R) for (x, y) in nodes]
    return nodes, tris, inner, outer, corners, h0


def write22(path, nodes, tris, inner, outer, corners, h0):
    with open(path, "w") as f:
        f.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n")
        f.write('$PhysicalNames\n4\n0 1 "corner"\n1 2 "hole"\n1 3 "outer"\n2 4 "domain"\n$EndPhysicalNames\n')
        f.write("$Nodes\n%d\n" % len(nodes))
        for k, (x, y) in enumerate(nodes):
            f.write("%d %.17g %.17g 0\n" % (k + 1, x, y))
        f.write("$EndNodes\n")
        els = [(15, 1, 1, (v,)) for v in corners]
        els += [(1, 2, 2, e) for e in inner] + [(1, 3, 3, e) for e in outer]
        els += [(2, 4, 5, t) for t in tris]
        f.write("$Elements\n%d\n" % len(els))
        for k, (typ, phys, geo, vs) in enumerate(els):
            f.write("%d %d 2 %d %d %s\n" % (k + 1, typ, phys, geo, " ".join(str(v + 1) for v in vs)))
        f.write("$EndElements\n")
        f.write('$NodeData\n1\n"h0"\n1\n0\n3\n0\n1\n%d\n' % len(nodes))
        for k, h in enumerate(h0):
            f.write("%d %.17g\n" % (k + 1, h))
        f.write("$EndNodeData\n")


def write41(path, nodes, tris, inner, outer, corners, h0):
    n = len(nodes)
    with open(path, "w") as f:
        f.write("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n")
        f.write("$Entities\n0 2 1 0\n"
                "2 0 0 0 1 1 1 0 0\n3 0 0 0 1 1 1 0 0\n"
                "5 0 0 1 1 1 4 2 2 3\n$EndEntities\n")
        # nodes: inner ring on curve 2, outer ring on curve 3, rest on surface 5
        blocks = [(1, 2, list(range(0, NA))), (1, 3, list(range(NR * NA, n))),
                  (2, 5, list(range(NA, NR * NA)))]
        f.write("$Nodes\n%d %d %d %d\n" % (len(blocks), n, 1, n))
        for dim, tag, vs in blocks:
            f.write("%d %d 0 %d\n" % (dim, tag, len(vs)))
            for v in vs:
                f.write("%d\n" % (v + 1))
            for v in vs:
                f.write("%.17g %.17g 0\n" % nodes[v])
        f.write("$EndNodes\n")
        eb = [(1, 2, 1, inner), (1, 3, 1, outer), (2, 5, 2, tris)]
        ne = sum(len(b[3]) for b in eb)
        f.write("$Elements\n%d %d 1 %d\n" % (len(eb), ne, ne))
        k = 1
        for dim, tag, typ, els in eb:
            f.write("%d %d %d %d\n" % (dim, tag, typ, len(els)))
            for e in els:
                f.write("%d %s\n" % (k, " ".join(str(v + 1) for v in e)))
                k += 1
        f.write("$EndElements\n")
        f.write('$NodeData\n1\n"h0"\n1\n0\n3\n0\n1\n%d\n' % n)
        for k, h in enumerate(h0):
            f.write("%d %.17g\n" % (k + 1, h))
        f.write("$EndNodeData\n")


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "data"
    os.makedirs(out, exist_ok=True)
    mesh = build()
    write22(os.path.join(out, "square_hole.msh"), *mesh)
    write41(os.path.join(out, "square_hole_41.msh"), *mesh)
    print("%d nodes, %d triangles" % (len(mesh[0]), len(mesh[1])))


if __name__ == "__main__":
    main()
