#!/usr/bin/env python3
"""gen_seeds.py - writes the seed corpus of fuzz/corpus/ (docs/fuzzing.md).

msh/ and medit/ take copies of the test data (tests/tools/data/, data/) and
two Medit meshes with sizes written by the rmk tool; import/ and ops/ are
byte strings in the input layout of fuzz_import.c and fuzz_ops.c. Run from
the repository root: python3 fuzz/gen_seeds.py [path to build/host/rmk].
"""
import os
import shutil
import subprocess
import sys

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
corpus = os.path.join(root, "fuzz", "corpus")
data = os.path.join(root, "tests", "tools", "data")
SEP = b"\n%%SOL%%\n"


def put(sub, name, blob):
    d = os.path.join(corpus, sub)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(blob)


def read(path):
    with open(path, "rb") as f:
        return f.read()


# MSH: the valid test meshes, one sample of each version, a few bad ones.
for n in ["small22.msh", "small41.msh", "ed22.msh", "ed41.msh", "degenerate.msh",
          "bad_nonfinite.msh", "bad41_truncated.msh", "bad_duplicate_tag.msh",
          "bad_ed_ncomp.msh", "bad_nodedata_tag.msh", "bad_short_element.msh"]:
    put("msh", n, read(os.path.join(data, n)))
put("msh", "square_hole_41.msh", read(os.path.join(root, "data", "square_hole_41.msh")))

# Medit: .mesh [+ SEP + .sol].
put("medit", "medit3d", read(os.path.join(data, "medit3d.mesh")) + SEP +
    read(os.path.join(data, "medit3d.sol")))
put("medit", "medit3d_nosol", read(os.path.join(data, "medit3d.mesh")))
put("medit", "bad_sol", read(os.path.join(data, "bad_medit_sol.mesh")) + SEP +
    read(os.path.join(data, "bad_medit_sol.sol")))
for n in ["bad_medit_index.mesh", "bad_medit_nonplanar.mesh", "bad_medit_truncated.mesh"]:
    put("medit", n[:-5], read(os.path.join(data, n)))
rmk = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build", "host", "rmk")
tmp = os.path.join(root, "build", "tmp", "fuzz-seeds")
os.makedirs(tmp, exist_ok=True)
if os.path.exists(rmk):
    for src, name in [("small22.msh", "small2d"), ("ed22.msh", "ed2d")]:
        out = os.path.join(tmp, name + ".mesh")
        subprocess.run([rmk, "gradlimit", os.path.join(data, src), "-g", "0.3", "-o", out],
                       check=False, capture_output=True)
        if not os.path.exists(out):
            subprocess.run([rmk, "convert", os.path.join(data, src), out], check=True)
        blob = read(out)
        sol = out[:-5] + ".sol"
        if os.path.exists(sol):
            blob += SEP + read(sol)
        put("medit", name, blob)
shutil.rmtree(tmp, ignore_errors=True)

# import: mode byte, then (structured) nx ny mutations ... or (random) nv nt
# coordinates indices; see fuzz_import.c.
M_PRELOAD, M_STRUCT, M_TIGHT, M_DEFICIT, M_NOINFO, M_ZERO = 1, 2, 4, 8, 16, 32
seeds = {
    "grid2x2": bytes([M_STRUCT, 1, 1, 0, 0, 0]),
    "grid5x3_preload": bytes([M_STRUCT | M_PRELOAD, 4, 2, 0, 1, 2, 8]),
    "grid_swap": bytes([M_STRUCT | M_PRELOAD, 3, 3, 1, 1, 4, 0, 0, 0, 0, 0]),
    "grid_dup": bytes([M_STRUCT, 2, 2, 1, 2, 1, 0, 3, 0, 0, 0]),
    "grid_badindex": bytes([M_STRUCT | M_PRELOAD, 2, 2, 1, 0, 2, 0, 0, 0, 0xF1, 0, 0]),
    "grid_nan": bytes([M_STRUCT, 2, 2, 1, 4, 0, 0, 0, 0, 4, 0, 0xC2, 0, 0]),
    "grid_tight": bytes([M_STRUCT | M_TIGHT, 2, 2, 0, 3, 5]),
    "grid_deficit": bytes([M_STRUCT | M_DEFICIT | M_PRELOAD, 2, 2, 0, 0, 0, 5, 0]),
    "grid_zero": bytes([M_STRUCT | M_ZERO, 1, 1, 0, 1, 0, 0, 0]),
    # random arrays: 4 vertices (unit square), 2 triangles
    "random_square": bytes([M_NOINFO, 3, 1]) + bytes([32, 32, 36, 32, 36, 36, 32, 36]) +
                     bytes([0, 1, 2, 0, 2, 3]) + bytes([0, 0]),
    "random_folded": bytes([M_PRELOAD, 3, 1]) + bytes([32, 32, 36, 32, 36, 36, 32, 36]) +
                     bytes([0, 1, 2, 0, 1, 3]) + bytes([0, 0]),
}
for name, blob in seeds.items():
    put("import", name, blob)

# ops: mode nx ny jitter... max_v max_t h... [fixed] then operations.
def ops_seed(mode, nx, ny, ops):
    gx, gy = 2 + nx, 2 + ny
    interior = (gx - 1) * (gy - 1)
    b = bytes([mode, nx, ny]) + bytes([(17 * i) & 0xFF for i in range(2 * interior)])
    b += bytes([20, 40])
    b += bytes([(37 * i) & 0xFF for i in range((gx + 1) * (gy + 1))])
    if mode & 2:
        b += bytes([2, 5, 9])
    for op in ops:
        b += bytes(op)
    return b

put("ops", "splits", ops_seed(1, 1, 1, [[0, 3, 0], [0, 10, 0], [0x40, 1, 0], [2, 7, 0], [1, 4, 0, 2]]))
put("ops", "density", ops_seed(1, 2, 2, [[5, 2, 0, 8, 3, 0], [5, 4, 2, 0], [12, 0, 0]]))
put("ops", "smooth", ops_seed(3, 3, 1, [[6, 30, 0, 0x40], [0x46, 10, 0, 0x41, 0, 0, 1, 3], [8, 5, 0]]))
put("ops", "gradlimit", ops_seed(0, 2, 3, [[7, 0, 0, 0, 0] + [i * 7 % 250 for i in range(40)],
                                          [7, 0, 1, 0, 1], [10, 3, 7], [5, 0, 0, 0, 0]]))
put("ops", "project", ops_seed(1, 4, 4, [[0x49, 0, 0, 3], [0x69, 0, 0, 3], [3, 5, 0, 1, 1], [4, 9, 0]]))
put("ops", "collapse", ops_seed(2, 0, 0, [[1, i, 0, i % 3] for i in range(12)] + [[11, 4, 0, 0]]))
