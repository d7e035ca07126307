/*
 * bench_ops_target.c - instructions per local operation (split, collapse,
 * flip, Delaunay flip_if) and per density-pass operation on the targets,
 * the target-side counterpart of bench/bench_ops.c. A 40 x 40 grid (3200
 * triangles) in static memory: 800 splits (every 4th edge slot), the 800
 * new vertices collapsed back, then an unconditional flip and a Delaunay
 * flip_if on every half-edge. The density pass runs the convergence case
 * of tests/test_density.c (4 x 4 grid of the unit square, h = min(0.25,
 * 0.0025 + 0.3 |x - c|)) until nothing changes. One JSON line each.
 */
#include "bench_target.h"
#include "rmk.h"
#include "rmk_ops.h"
#include "rmk_density.h"

#define BOPS_N 40u
#define BOPS_NV0 ((BOPS_N + 1u) * (BOPS_N + 1u))
#define BOPS_NT0 (2u * BOPS_N * BOPS_N)
#define BOPS_K (BOPS_NT0 / 4u)
#define BOPS_MAXV (BOPS_NV0 + BOPS_K + 16u)
#define BOPS_MAXT (BOPS_NT0 + 2u * BOPS_K + 16u)
#define BOPS_ARENA (RMK_MESH2_BYTES(BOPS_MAXV, BOPS_MAXT) + \
                    RMK_MESH2_IMPORT_SCRATCH_BYTES(BOPS_NV0, BOPS_NT0) + \
                    RMK_DENSITY_BYTES(BOPS_MAXV, BOPS_MAXT) + 64u)

static rmk_real bops_xy[2u * BOPS_NV0];
static rmk_index bops_tri[3u * BOPS_NT0];
static rmk_index bops_newv[BOPS_K];
static uint64_t bops_buf[(BOPS_ARENA + 7u) / 8u];

/* n x n grid of cells of size s, alternating diagonals, corners flagged. */
static int bops_mesh(rmk_arena *a, rmk_mesh2 *m, uint32_t n, rmk_real s, rmk_real shear)
{
    uint32_t i, j, t = 0u, nv = (n + 1u) * (n + 1u);
    for (j = 0u; j <= n; j++) {
        for (i = 0u; i <= n; i++) {
            uint32_t v = j * (n + 1u) + i;
            bops_xy[2u * v] = s * ((rmk_real)i + shear * (rmk_real)j / (rmk_real)n);
            bops_xy[2u * v + 1u] = s * (rmk_real)j;
        }
    }
    for (j = 0u; j < n; j++) {
        for (i = 0u; i < n; i++) {
            rmk_index p = (rmk_index)(j * (n + 1u) + i), q = (rmk_index)(p + 1u);
            rmk_index r = (rmk_index)(p + n + 1u), u = (rmk_index)(r + 1u);
            if (((i + j) & 1u) == 0u) {
                bops_tri[3u * t] = p; bops_tri[3u * t + 1u] = q; bops_tri[3u * t + 2u] = u; t++;
                bops_tri[3u * t] = p; bops_tri[3u * t + 1u] = u; bops_tri[3u * t + 2u] = r; t++;
            } else {
                bops_tri[3u * t] = p; bops_tri[3u * t + 1u] = q; bops_tri[3u * t + 2u] = r; t++;
                bops_tri[3u * t] = q; bops_tri[3u * t + 1u] = u; bops_tri[3u * t + 2u] = r; t++;
            }
        }
    }
    if (rmk_arena_init(a, bops_buf, sizeof bops_buf) != RMK_OK ||
        rmk_mesh2_init(m, a, BOPS_MAXV, BOPS_MAXT) != RMK_OK ||
        rmk_mesh2_import(m, a, bops_xy, nv, bops_tri, t, NULL) != RMK_OK) {
        return -1;
    }
    for (i = 0u; i < nv; i++) {
        m->h[i] = RMK_R(1.0);
    }
    m->vflag[0] |= RMK_VF_CORNER;
    m->vflag[n] |= RMK_VF_CORNER;
    m->vflag[n * (n + 1u)] |= RMK_VF_CORNER;
    m->vflag[nv - 1u] |= RMK_VF_CORNER;
    return 0;
}

static void bops_operators(void)
{
    rmk_arena a;
    rmk_mesh2 m;
    uint32_t e, nsplit = 0u, ncoll = 0u, nflip = 0u, flip_calls = 0u, del_calls = 0u, del_flips = 0u;
    uint32_t t_split, t_coll, t_flip, t_del, i;
    if (bops_mesh(&a, &m, BOPS_N, RMK_R(1.0), RMK_R(0.3)) != 0) {
        bench_fail("ops", "mesh setup failed");
        return;
    }
    bench_start();
    for (e = 0u; e < 3u * BOPS_NT0 && nsplit < BOPS_K; e += 12u) {
        rmk_index v;
        if (rmk_mesh2_split(&m, (rmk_index)e, NULL, &v, NULL) == RMK_OK) {
            bops_newv[nsplit++] = v;
        }
    }
    t_split = bench_stop();
    bench_start();
    for (i = 0u; i < nsplit; i++) {
        if (rmk_mesh2_collapse(&m, m.vtri[bops_newv[i]], RMK_COLLAPSE_ORG, NULL, NULL) == RMK_OK) {
            ncoll++;
        }
    }
    t_coll = bench_stop();
    bench_start();
    for (e = 0u; e < 3u * (uint32_t)m.nt; e++) {
        if (rmk_mesh2_triangle_live(&m, (rmk_index)(e / 3u))) {
            flip_calls++;
            if (rmk_mesh2_flip(&m, (rmk_index)e, NULL) == RMK_OK) {
                nflip++;
            }
        }
    }
    t_flip = bench_stop();
    bench_start();
    for (e = 0u; e < 3u * (uint32_t)m.nt; e++) {
        bool fl = false;
        if (rmk_mesh2_triangle_live(&m, (rmk_index)(e / 3u))) {
            del_calls++;
            if (rmk_mesh2_flip_if(&m, (rmk_index)e, RMK_FLIP_DELAUNAY, RMK_R(0.0), &fl, NULL) == RMK_OK && fl) {
                del_flips++;
            }
        }
    }
    t_del = bench_stop();
    if (nsplit != BOPS_K || ncoll != nsplit || rmk_mesh2_check(&m, NULL) != RMK_OK) {
        bench_fail("ops", "operators failed");
        return;
    }
    bench_json_begin("ops");
    bench_json_u32("triangles", BOPS_NT0);
    bench_json_u32("splits", nsplit);
    bench_json_ratio("split_instr", t_split, nsplit);
    bench_json_u32("collapses", ncoll);
    bench_json_ratio("collapse_instr", t_coll, ncoll);
    bench_json_u32("flip_calls", flip_calls);
    bench_json_u32("flips", nflip);
    bench_json_ratio("flip_instr_per_call", t_flip, flip_calls);
    bench_json_u32("delaunay_calls", del_calls);
    bench_json_u32("delaunay_flips", del_flips);
    bench_json_ratio("delaunay_instr_per_call", t_del, del_calls);
    bench_json_end();
}

typedef struct bops_ramp { rmk_real cx, cy, h0, g, hmax; } bops_ramp;

static rmk_real bops_ramp_h(const rmk_real p[2], void *ctx)
{
    const bops_ramp *r = (const bops_ramp *)ctx;
    rmk_real dx = p[0] - r->cx;
    rmk_real dy = p[1] - r->cy;
    rmk_real h = r->h0 + r->g * rmk_sqrt(dx * dx + dy * dy);
    return h < r->hmax ? h : r->hmax;
}

static void bops_density(void)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_density_options o;
    bops_ramp ramp;
    uint32_t instr = 0u, splits = 0u, coll = 0u, visits = 0u, passes, live = 0u, t;
    ramp.cx = RMK_R(0.37);
    ramp.cy = RMK_R(0.41);
    ramp.h0 = RMK_R(0.0025);
    ramp.g = RMK_R(0.3);
    ramp.hmax = RMK_R(0.25);
    if (bops_mesh(&a, &m, 4u, RMK_R(0.25), RMK_R(0.0)) != 0) {
        bench_fail("density", "mesh setup failed");
        return;
    }
    (void)rmk_density_defaults(&o);
    o.size.fn = bops_ramp_h;
    o.size.ctx = &ramp;
    for (passes = 0u; passes < 30u; passes++) {
        rmk_density_report r;
        int st;
        bench_start();
        st = rmk_density_pass(&m, &a, &o, &r);
        instr += bench_stop();
        if (st != RMK_OK) {
            bench_fail("density", "pass failed");
            return;
        }
        splits += (uint32_t)r.splits;
        coll += (uint32_t)r.collapses;
        visits += (uint32_t)r.visited;
        if (r.splits + r.collapses == 0u) {
            break;
        }
    }
    if (rmk_mesh2_check(&m, NULL) != RMK_OK) {
        bench_fail("density", "mesh invalid");
        return;
    }
    for (t = 0u; t < (uint32_t)m.nt; t++) {
        live += rmk_mesh2_triangle_live(&m, (rmk_index)t) ? 1u : 0u;
    }
    bench_json_begin("density");
    bench_json_u32("start_triangles", 32u);
    bench_json_u32("end_triangles", live);
    bench_json_u32("passes", passes);
    bench_json_u32("splits", splits);
    bench_json_u32("collapses", coll);
    bench_json_u32("visits", visits);
    bench_json_u32("instr", instr);
    bench_json_ratio("instr_per_op", instr, (uint64_t)splits + coll);
    bench_json_ratio("instr_per_visit", instr, visits);
    bench_json_ratio("instr_per_end_triangle", instr, live);
    bench_json_end();
}

void bench_ops(void)
{
    bops_operators();
    bops_density();
}
