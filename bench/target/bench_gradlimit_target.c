/*
 * bench_gradlimit_target.c - instructions per vertex of rmk_gradlimit on
 * jittered grids of the unit square (the target-side counterpart of
 * bench/bench_gradlimit.c), for two steep size fields:
 *   "point": h0 = 0.5 everywhere but 0.002 at the vertex nearest
 *            (0.37, 0.61) (slope ~250 against g = 0.3);
 *   "band":  the steep case of the tests and of the host benchmark:
 *            0.002 in the disk of radius 0.15 around (0.43, 0.52), a linear
 *            ramp to 0.2 across a band of width 0.02 (slope ~10).
 * Grids of n x n cells, n = 31 and 63 (1024 and 4096 vertices), interior
 * vertices moved by up to 0.25 of the spacing, alternating diagonals.
 * Everything is computed with basic IEEE operations of rmk_real (and the
 * correctly rounded rmk_sqrt), so the mesh, h0 and the result are the same
 * bits on every target of one real type: "h_hash" (FNV-1a of the result
 * bytes) lets the targets be compared with each other and with the host.
 * Everything lives in static arrays sized for the largest grid. One JSON
 * line per grid and field.
 */
#include "bench_target.h"
#include "rmk.h"
#include "rmk_gradlimit.h"
#include "rmk_math.h"

#define BENCH_GL_NMAX 63u
#define BENCH_GL_VMAX ((BENCH_GL_NMAX + 1u) * (BENCH_GL_NMAX + 1u))
#define BENCH_GL_TMAX (2u * BENCH_GL_NMAX * BENCH_GL_NMAX)
#define BENCH_GL_ARENA \
    (RMK_MESH2_BYTES(BENCH_GL_VMAX, BENCH_GL_TMAX) + \
     RMK_MESH2_IMPORT_SCRATCH_BYTES(BENCH_GL_VMAX, BENCH_GL_TMAX) + \
     RMK_GRADLIMIT_SCRATCH_BYTES(BENCH_GL_VMAX))

static rmk_real bench_gl_xy[2u * BENCH_GL_VMAX];
static rmk_index bench_gl_tri[3u * BENCH_GL_TMAX];
static rmk_real bench_gl_h0[BENCH_GL_VMAX];
static rmk_real bench_gl_h[BENCH_GL_VMAX];
static uint64_t bench_gl_buf[(BENCH_GL_ARENA + 7u) / 8u];

/* A jitter in [-0.25, 0.25) from a 32-bit LCG: 16 bits of it, exact in
 * every real type. */

static void bench_gl_field(const rmk_mesh2 *m, int band)
{
    uint32_t v, src = 0u;
    rmk_real best = RMK_REAL_MAX;
    for (v = 0u; v < (uint32_t)m->nv; v++) {
        rmk_real dx = m->xy[2u * v] - (band ? RMK_R(0.43) : RMK_R(0.37));
        rmk_real dy = m->xy[2u * v + 1u] - (band ? RMK_R(0.52) : RMK_R(0.61));
        rmk_real d2 = dx * dx + dy * dy;
        if (band) {
            rmk_real f = (rmk_sqrt(d2) - RMK_R(0.15)) / RMK_R(0.02);
            f = f < RMK_R(0.0) ? RMK_R(0.0) : (f > RMK_R(1.0) ? RMK_R(1.0) : f);
            bench_gl_h0[v] = RMK_R(0.002) + RMK_R(0.198) * f;
        } else {
            bench_gl_h0[v] = RMK_R(0.5);
            if (d2 < best) {
                best = d2;
                src = v;
            }
        }
    }
    if (!band) {
        bench_gl_h0[src] = RMK_R(0.002);
    }
}

static uint32_t bench_gl_hash(const rmk_real *h, uint32_t n)
{
    const unsigned char *b = (const unsigned char *)h;
    uint32_t x = 2166136261u;
    uint32_t i;
    for (i = 0u; i < n * (uint32_t)sizeof(rmk_real); i++) {
        x ^= b[i];
        x *= 16777619u;
    }
    return x;
}

static void bench_gl_one(uint32_t n, int band)
{
    uint32_t nv = (n + 1u) * (n + 1u), nt = 2u * n * n;
    uint32_t instr;
    size_t bytes = RMK_MESH2_BYTES(nv, nt) + RMK_MESH2_IMPORT_SCRATCH_BYTES(nv, nt) +
                   RMK_GRADLIMIT_SCRATCH_BYTES(nv);
    size_t before;
    rmk_arena arena;
    rmk_mesh2 mesh;
    rmk_gradlimit_report rep;
    int rc;

    bench_jittered_grid(n, 12345u, bench_gl_xy, bench_gl_tri);
    if (rmk_arena_init(&arena, bench_gl_buf, bytes) != RMK_OK ||
        rmk_mesh2_init(&mesh, &arena, nv, nt) != RMK_OK ||
        rmk_mesh2_import(&mesh, &arena, bench_gl_xy, nv, bench_gl_tri, nt, NULL) != RMK_OK) {
        bench_fail("gradlimit", "mesh set-up failed");
        return;
    }
    bench_gl_field(&mesh, band);
    before = rmk_arena_used(&arena);
    bench_start();
    rc = rmk_gradlimit(&mesh, &arena, RMK_R(0.3), bench_gl_h0, bench_gl_h, &rep);
    instr = bench_stop();
    if (rc != RMK_OK || rep.pops < nv || rmk_arena_used(&arena) != before) {
        bench_fail("gradlimit", "rmk_gradlimit failed");
        return;
    }

    bench_json_begin("gradlimit");
    bench_json_str("field", band ? "band" : "point");
    bench_json_u32("grid", n);
    bench_json_u32("vertices", nv);
    bench_json_u32("triangles", nt);
    bench_json_u32("instr", instr);
    bench_json_ratio("instr_per_vertex", instr, nv);
    bench_json_u32("pops", (uint32_t)rep.pops);
    bench_json_u32("reopened", (uint32_t)rep.reopened);
    bench_json_u32("lowered", (uint32_t)rep.lowered);
    bench_json_u32("from_cone", (uint32_t)rep.from_cone);
    bench_json_u32("scratch_bytes", (uint32_t)RMK_GRADLIMIT_SCRATCH_BYTES(nv));
    bench_json_str("h_hash_fmt", "fnv1a32");
    bench_json_u32("h_hash", bench_gl_hash(bench_gl_h, nv));
    bench_json_end();
}

void bench_gradlimit(void)
{
    static const uint32_t sizes[] = { 31u, BENCH_GL_NMAX };
    unsigned k;
    int band;
    for (k = 0u; k < sizeof sizes / sizeof sizes[0]; k++) {
        for (band = 0; band < 2; band++) {
            bench_gl_one(sizes[k], band);
        }
    }
}
