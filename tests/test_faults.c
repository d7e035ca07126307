/*
 * test_faults.c - fault injection (issue 7): every public operation that
 * takes an arena runs with the arena cut at every allocation point (every
 * size from 0 to the bytes it needs, in steps of RMK_ARENA_ALIGN, all
 * allocations being multiples of it, and the exact size), and every
 * operation with a work budget runs with every budget from 0 to what it
 * needs. After each run:
 *   - the call returned a status (RMK_E_NOMEM below the need, RMK_OK at it;
 *     RMK_E_BUDGET below the work, RMK_OK at it);
 *   - the mesh passes rmk_mesh2_check;
 *   - a failed call left the mesh byte for byte as before (fx_mesh_hash),
 *     its outputs untouched and the arena's `used` as before;
 *   - except where the header documents a weaker guarantee for a budgeted
 *     step (density, springs, remesh driver: the mesh valid, the work done
 *     counted, the steps together giving the bits of one unbounded call);
 *     docs/bad_inputs.md lists those guarantees.
 * Each sweep counts its runs and asserts the count, so a sweep cannot
 * silently shrink; the counts are printed as "faults: ..." lines.
 *
 * The cut arena lies at the very end of a static buffer: a write past the
 * arena's end runs off the buffer, which the ASan build reports.
 */
#include "fixtures.h"

#define FT_BUF_BYTES (48u * 1024u)
#define FT_PRE 8u /* bytes allocated before the call: `used` must come back to it */

static uint64_t ft_buf[FT_BUF_BYTES / sizeof(uint64_t)];
static rmk_arena ft_ma; /* the mesh's arena (fixtures buffer) */
static rmk_mesh2 ft_m;
static rmk_real ft_h0[FX_MAX_V];
static rmk_real ft_hout[FX_MAX_V];
static rmk_real ft_href[FX_MAX_V];

/* An arena of FT_PRE + k bytes ending at the end of ft_buf, with FT_PRE
 * bytes already taken. k is a multiple of RMK_ARENA_ALIGN. */
static int ft_cut(rmk_arena *a, size_t k)
{
    size_t total = FT_PRE + k;
    unsigned char *base;
    if (total > FT_BUF_BYTES) {
        return 0;
    }
    base = (unsigned char *)ft_buf + (FT_BUF_BYTES - total);
    if (rmk_arena_init(a, base, total) != RMK_OK) {
        return 0;
    }
    return rmk_arena_alloc(a, FT_PRE, RMK_ARENA_ALIGN) != NULL;
}

static uint32_t ft_bytes_hash(const void *p, size_t n)
{
    const unsigned char *b = (const unsigned char *)p;
    uint32_t h = 2166136261u;
    size_t i;
    for (i = 0u; i < n; i++) {
        h ^= b[i];
        h *= 16777619u;
    }
    return h;
}

static void ft_fill(void *p, size_t n, unsigned char v)
{
    unsigned char *b = (unsigned char *)p;
    size_t i;
    for (i = 0u; i < n; i++) {
        b[i] = v;
    }
}

static void ft_print(const char *op, const char *kind, size_t runs, size_t need)
{
    rmk_test_puts("faults: ");
    rmk_test_puts(op);
    rmk_test_puts(" ");
    rmk_test_puts(kind);
    rmk_test_puts(" runs=");
    rmk_test_putu(runs);
    rmk_test_puts(" need=");
    rmk_test_putu(need);
    rmk_test_puts("\n");
}

/* Runs in an arena sweep: sizes 0, 8, ..., need (need a multiple of 8). */
static size_t ft_arena_runs(size_t need) { return need / RMK_ARENA_ALIGN + 1u; }

/* A jittered nx x ny grid in the mesh arena with room to grow, sizes h. */
static int ft_grid(unsigned nx, unsigned ny, size_t extra_v, size_t extra_t, rmk_real h,
                   uint32_t seed)
{
    rmk_rng rng;
    size_t v;
    int st;
    rmk_rng_seed(&rng, seed);
    fx_grid(&fx_a, nx, ny);
    fx_jitter(&fx_a, nx, ny, &rng, 0.12);
    st = fx_mesh_from(&ft_ma, &ft_m, &fx_a, fx_a.nv + extra_v, fx_a.nt + extra_t);
    if (st != RMK_OK) {
        return st;
    }
    for (v = 0u; v < fx_a.nv; v++) {
        ft_m.h[v] = h;
    }
    ft_m.vflag[0] |= RMK_VF_CORNER;
    ft_m.vflag[nx] |= RMK_VF_CORNER;
    ft_m.vflag[(size_t)ny * (nx + 1u)] |= RMK_VF_CORNER;
    ft_m.vflag[(size_t)(ny + 1u) * (nx + 1u) - 1u] |= RMK_VF_CORNER;
    return RMK_OK;
}

/* The rectangle [x0, x1] x [y0, y1] as a geometry. */
static rmk_geom_node ft_nodes[2];
static rmk_geom ft_g;
static int ft_box(rmk_sdf *sdf, rmk_real x0, rmk_real y0, rmk_real x1, rmk_real y1)
{
    int st = rmk_geom_init(&ft_g, ft_nodes, 2u);
    if (st == RMK_OK) st = rmk_geom_add_box(&ft_g, x0, y0, x1, y1);
    if (st == RMK_OK) st = rmk_geom_finish(&ft_g, NULL);
    if (st == RMK_OK) st = rmk_geom_sdf(&ft_g, sdf);
    return st;
}
static int ft_circle(rmk_sdf *sdf, rmk_real cx, rmk_real cy, rmk_real r)
{
    int st = rmk_geom_init(&ft_g, ft_nodes, 2u);
    if (st == RMK_OK) st = rmk_geom_add_circle(&ft_g, cx, cy, r);
    if (st == RMK_OK) st = rmk_geom_finish(&ft_g, NULL);
    if (st == RMK_OK) st = rmk_geom_sdf(&ft_g, sdf);
    return st;
}

/* The checks after a run that must have failed without a trace. */
#define FT_UNCHANGED(t, st, want, hash_before, a)                                   \
    (RMK_CHECK_INT((t), (st), (want)) &&                                          \
     RMK_CHECK(t, fx_mesh_hash(&ft_m) == (hash_before)) &&                        \
     RMK_CHECK_INT((t), rmk_arena_used(a), FT_PRE) &&                             \
     RMK_CHECK_INT((t), rmk_mesh2_check(&ft_m, NULL), RMK_OK))

/* ------------------------------------------------------------ mesh init */

static void test_fault_mesh2_init_every_arena_size(rmk_test *t)
{
    static const size_t caps[3][2] = { { 1u, 1u }, { 13u, 17u }, { 37u, 61u } };
    size_t c;
    for (c = 0u; c < 3u; c++) {
        size_t need = RMK_MESH2_BYTES(caps[c][0], caps[c][1]);
        size_t k;
        size_t runs = 0u;
        for (k = 0u; k <= need; k += RMK_ARENA_ALIGN) {
            rmk_arena a;
            rmk_mesh2 m;
            uint32_t before;
            int st;
            if (!RMK_CHECK(t, ft_cut(&a, k))) {
                return;
            }
            ft_fill(&m, sizeof m, 0xA5u);
            before = ft_bytes_hash(&m, sizeof m);
            st = rmk_mesh2_init(&m, &a, caps[c][0], caps[c][1]);
            runs++;
            if (k < need) {
                if (!(RMK_CHECK_INT(t, st, RMK_E_NOMEM) &&
                      RMK_CHECK(t, ft_bytes_hash(&m, sizeof m) == before) &&
                      RMK_CHECK_INT(t, rmk_arena_used(&a), FT_PRE) &&
                      RMK_CHECK_INT(t, rmk_arena_failures(&a), 1))) {
                    return;
                }
            } else {
                RMK_CHECK_INT(t, st, RMK_OK);
                RMK_CHECK_INT(t, rmk_arena_used(&a), FT_PRE + need);
                RMK_CHECK_INT(t, rmk_mesh2_check(&m, NULL), RMK_OK);
            }
        }
        RMK_CHECK_INT(t, runs, ft_arena_runs(need));
        if (c == 2u) {
            ft_print("mesh2_init", "arena", runs, need);
        }
    }
}

/* ---------------------------------------------------------- mesh import */

static void test_fault_mesh2_import_every_arena_size(rmk_test *t)
{
    size_t need;
    size_t k;
    size_t runs = 0u;
    /* The mesh holds a valid 3 x 2 grid; the 6 x 5 grid replaces it. */
    fx_grid(&fx_b, 6u, 5u);
    fx_grid(&fx_a, 3u, 2u);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&ft_ma, &ft_m, &fx_a, fx_b.nv, fx_b.nt), RMK_OK)) {
        return;
    }
    need = RMK_MESH2_IMPORT_SCRATCH_BYTES(fx_b.nv, fx_b.nt);
    for (k = 0u; k <= need; k += RMK_ARENA_ALIGN) {
        rmk_arena a;
        uint32_t before = fx_mesh_hash(&ft_m);
        int st;
        if (!RMK_CHECK(t, ft_cut(&a, k))) {
            return;
        }
        st = rmk_mesh2_import(&ft_m, &a, fx_b.xy, fx_b.nv, fx_b.tri, fx_b.nt, NULL);
        runs++;
        if (k < need) {
            if (!FT_UNCHANGED(t, st, RMK_E_NOMEM, before, &a)) {
                return;
            }
        } else {
            RMK_CHECK_INT(t, st, RMK_OK);
            RMK_CHECK_INT(t, rmk_arena_used(&a), FT_PRE);
            RMK_CHECK_INT(t, rmk_mesh2_check(&ft_m, NULL), RMK_OK);
            RMK_CHECK_INT(t, ft_m.nv, fx_b.nv);
        }
    }
    RMK_CHECK_INT(t, runs, ft_arena_runs(need));
    ft_print("mesh2_import", "arena", runs, need);
}

/* ------------------------------------------------------------ gradlimit */

static int ft_gradlimit_setup(void)
{
    size_t v;
    int st = ft_grid(6u, 5u, 0u, 0u, RMK_R(1.0), 11u);
    if (st != RMK_OK) {
        return st;
    }
    for (v = 0u; v < (size_t)ft_m.nv; v++) {
        ft_h0[v] = RMK_R(2.0) + (rmk_real)(v % 5u) * RMK_R(0.25);
    }
    ft_h0[17] = RMK_R(0.02); /* a point source: most vertices are lowered */
    ft_h0[30] = RMK_R(0.05);
    return RMK_OK;
}

static void test_fault_gradlimit_every_arena_size_and_pop_budget(rmk_test *t)
{
    rmk_gradlimit_options o;
    rmk_gradlimit_report r;
    rmk_arena a;
    size_t need;
    size_t nv;
    size_t k;
    size_t runs = 0u;
    size_t pops;
    uint32_t ref;
    if (!RMK_CHECK_INT(t, ft_gradlimit_setup(), RMK_OK)) {
        return;
    }
    nv = ft_m.nv;
    need = RMK_GRADLIMIT_SCRATCH_BYTES(nv);
    RMK_CHECK(t, ft_cut(&a, FT_BUF_BYTES - FT_PRE));
    RMK_CHECK_INT(t, rmk_gradlimit(&ft_m, &a, RMK_R(0.3), ft_h0, ft_href, &r), RMK_OK);
    RMK_CHECK_INT(t, rmk_arena_peak(&a) - FT_PRE, need);
    RMK_CHECK(t, r.lowered > nv / 2u);
    pops = r.pops;
    ref = ft_bytes_hash(ft_href, nv * sizeof(rmk_real));
    for (k = 0u; k <= need; k += RMK_ARENA_ALIGN) {
        uint32_t before = fx_mesh_hash(&ft_m);
        int st;
        size_t v;
        for (v = 0u; v < nv; v++) {
            ft_hout[v] = RMK_R(-7.0);
        }
        if (!RMK_CHECK(t, ft_cut(&a, k))) {
            return;
        }
        st = rmk_gradlimit(&ft_m, &a, RMK_R(0.3), ft_h0, ft_hout, &r);
        runs++;
        if (k < need) {
            if (!FT_UNCHANGED(t, st, RMK_E_NOMEM, before, &a)) {
                return;
            }
            for (v = 0u; v < nv; v++) {
                if (!RMK_CHECK(t, ft_hout[v] == RMK_R(-7.0))) {
                    return;
                }
            }
        } else {
            RMK_CHECK_INT(t, st, RMK_OK);
            RMK_CHECK_INT(t, rmk_arena_used(&a), FT_PRE);
            RMK_CHECK(t, ft_bytes_hash(ft_hout, nv * sizeof(rmk_real)) == ref);
        }
    }
    RMK_CHECK_INT(t, runs, ft_arena_runs(need));
    ft_print("gradlimit", "arena", runs, need);
    /* Budgets 0 (none), 1 .. pops. */
    runs = 0u;
    (void)rmk_gradlimit_defaults(&o, RMK_R(0.3));
    for (k = 0u; k <= pops; k++) {
        uint32_t before = fx_mesh_hash(&ft_m);
        int st;
        size_t v;
        for (v = 0u; v < nv; v++) {
            ft_hout[v] = RMK_R(-7.0);
        }
        if (!RMK_CHECK(t, ft_cut(&a, need))) {
            return;
        }
        o.max_pops = k;
        st = rmk_gradlimit_run(&ft_m, &a, &o, ft_h0, ft_hout, &r);
        runs++;
        if (k > 0u && k < pops) {
            if (!FT_UNCHANGED(t, st, RMK_E_BUDGET, before, &a)) {
                return;
            }
            for (v = 0u; v < nv; v++) {
                if (!RMK_CHECK(t, ft_hout[v] == RMK_R(-7.0))) {
                    return;
                }
            }
        } else {
            RMK_CHECK_INT(t, st, RMK_OK);
            RMK_CHECK_INT(t, rmk_arena_used(&a), FT_PRE);
            RMK_CHECK(t, ft_bytes_hash(ft_hout, nv * sizeof(rmk_real)) == ref);
        }
    }
    RMK_CHECK_INT(t, runs, pops + 1u);
    ft_print("gradlimit", "max_pops", runs, pops);
}

/* ------------------------------------------------------- geometric size */

static void test_fault_size_geometric_every_arena_size(rmk_test *t)
{
    rmk_size_geom_params p;
    rmk_size_geom_report rep;
    rmk_sdf sdf;
    rmk_arena a;
    size_t need;
    size_t nv;
    size_t k;
    size_t v;
    size_t runs = 0u;
    uint32_t ref;
    if (!RMK_CHECK_INT(t, ft_grid(6u, 5u, 0u, 0u, RMK_R(1.0), 12u), RMK_OK) ||
        !RMK_CHECK_INT(t, ft_circle(&sdf, RMK_R(3.0), RMK_R(2.5), RMK_R(2.5)), RMK_OK)) {
        return;
    }
    (void)rmk_size_geom_params_default(&p);
    p.hmin = RMK_R(0.01);
    nv = ft_m.nv;
    need = RMK_SIZE_GEOM_SCRATCH_BYTES(nv);
    for (v = 0u; v < nv; v++) {
        ft_href[v] = RMK_R(3.0);
    }
    RMK_CHECK(t, ft_cut(&a, need));
    RMK_CHECK_INT(t, rmk_size_geometric(&ft_m, &sdf, &p, &a, ft_href, &rep), RMK_OK);
    RMK_CHECK(t, rep.lowered > 0u);
    ref = ft_bytes_hash(ft_href, nv * sizeof(rmk_real));
    for (k = 0u; k <= need; k += RMK_ARENA_ALIGN) {
        uint32_t before = fx_mesh_hash(&ft_m);
        int st;
        for (v = 0u; v < nv; v++) {
            ft_hout[v] = RMK_R(3.0);
        }
        if (!RMK_CHECK(t, ft_cut(&a, k))) {
            return;
        }
        st = rmk_size_geometric(&ft_m, &sdf, &p, &a, ft_hout, &rep);
        runs++;
        if (k < need) {
            if (!FT_UNCHANGED(t, st, RMK_E_NOMEM, before, &a)) {
                return;
            }
            for (v = 0u; v < nv; v++) {
                if (!RMK_CHECK(t, ft_hout[v] == RMK_R(3.0))) {
                    return;
                }
            }
        } else {
            RMK_CHECK_INT(t, st, RMK_OK);
            RMK_CHECK_INT(t, rmk_arena_used(&a), FT_PRE);
            RMK_CHECK(t, ft_bytes_hash(ft_hout, nv * sizeof(rmk_real)) == ref);
        }
    }
    RMK_CHECK_INT(t, runs, ft_arena_runs(need));
    ft_print("size_geometric", "arena", runs, need);
}

/* ------------------------------------------------------------ bsdf build */

static void test_fault_bsdf_build_every_arena_size(rmk_test *t)
{
    static rmk_bsdf b;
    rmk_arena a;
    size_t ne = 0u;
    size_t need;
    size_t k;
    size_t runs = 0u;
    static const size_t cells = 24u;
    if (!RMK_CHECK_INT(t, ft_grid(6u, 5u, 0u, 0u, RMK_R(1.0), 13u), RMK_OK) ||
        !RMK_CHECK_INT(t, rmk_bsdf_boundary_edges(&ft_m, &ne), RMK_OK)) {
        return;
    }
    RMK_CHECK_INT(t, ne, 22);
    need = RMK_BSDF_BYTES(ne, cells);
    for (k = 0u; k <= need; k += RMK_ARENA_ALIGN) {
        uint32_t before = fx_mesh_hash(&ft_m);
        uint32_t bb;
        int st;
        ft_fill(&b, sizeof b, 0x5Au);
        bb = ft_bytes_hash(&b, sizeof b);
        if (!RMK_CHECK(t, ft_cut(&a, k))) {
            return;
        }
        st = rmk_bsdf_build(&b, &ft_m, &a, cells);
        runs++;
        if (k < need) {
            if (!FT_UNCHANGED(t, st, RMK_E_NOMEM, before, &a) ||
                !RMK_CHECK(t, ft_bytes_hash(&b, sizeof b) == bb)) {
                return;
            }
        } else {
            rmk_real p[2] = { RMK_R(3.0), RMK_R(-1.0) };
            rmk_bsdf_hit hit;
            RMK_CHECK_INT(t, st, RMK_OK);
            RMK_CHECK_INT(t, rmk_arena_used(&a), FT_PRE + need);
            RMK_CHECK_INT(t, rmk_bsdf_query(&b, p, &hit), RMK_OK);
            RMK_CHECK_NEAR(t, hit.phi, 1.0, 1e-6);
        }
    }
    RMK_CHECK_INT(t, runs, ft_arena_runs(need));
    ft_print("bsdf_build", "arena", runs, need);
}

/* ---------------------------------------------------------- projection */

static void test_fault_project_mesh_every_arena_size(rmk_test *t)
{
    rmk_project_params prm;
    rmk_project_mesh_report rep;
    rmk_sdf sdf;
    rmk_arena a;
    size_t need;
    size_t k;
    size_t runs = 0u;
    uint32_t start;
    uint32_t ref;
    /* The box is 0.05 wider than the grid: every boundary vertex but the
     * corners moves out onto it. */
    if (!RMK_CHECK_INT(t, ft_grid(6u, 5u, 0u, 0u, RMK_R(1.0), 14u), RMK_OK) ||
        !RMK_CHECK_INT(t, ft_box(&sdf, RMK_R(-0.05), RMK_R(-0.05), RMK_R(6.05), RMK_R(5.05)),
                       RMK_OK)) {
        return;
    }
    prm.h = RMK_R(1.0);
    prm.tol = RMK_R(1e-4);
    prm.max_iter = 4u;
    need = RMK_PROJECT_SCRATCH_BYTES(ft_m.nv);
    start = fx_mesh_hash(&ft_m);
    RMK_CHECK(t, ft_cut(&a, need));
    RMK_CHECK_INT(t, rmk_project_mesh(&ft_m, &sdf, &prm, &a, &rep), RMK_OK);
    RMK_CHECK_INT(t, rep.boundary_moved, 18);
    ref = fx_mesh_hash(&ft_m);
    RMK_CHECK(t, ref != start);
    for (k = 0u; k <= need; k += RMK_ARENA_ALIGN) {
        uint32_t before;
        int st;
        if (!RMK_CHECK_INT(t, ft_grid(6u, 5u, 0u, 0u, RMK_R(1.0), 14u), RMK_OK) ||
            !RMK_CHECK(t, ft_cut(&a, k))) {
            return;
        }
        before = fx_mesh_hash(&ft_m);
        st = rmk_project_mesh(&ft_m, &sdf, &prm, &a, &rep);
        runs++;
        if (k < need) {
            if (!FT_UNCHANGED(t, st, RMK_E_NOMEM, before, &a)) {
                return;
            }
        } else {
            RMK_CHECK_INT(t, st, RMK_OK);
            RMK_CHECK_INT(t, rmk_arena_used(&a), FT_PRE);
            RMK_CHECK(t, fx_mesh_hash(&ft_m) == ref);
            RMK_CHECK_INT(t, rmk_mesh2_check(&ft_m, NULL), RMK_OK);
        }
    }
    RMK_CHECK_INT(t, runs, ft_arena_runs(need));
    ft_print("project_mesh", "arena", runs, need);
}

/* ------------------------------------------------------- density control */

/* Fine on the left, coarse on the right: both phases have work. */
static int ft_density_setup(void)
{
    size_t v;
    int st = ft_grid(6u, 5u, 80u, 160u, RMK_R(1.0), 15u);
    if (st != RMK_OK) {
        return st;
    }
    for (v = 0u; v < (size_t)ft_m.nv; v++) {
        ft_m.h[v] = ft_m.xy[2u * v] < RMK_R(2.5) ? RMK_R(0.45) : RMK_R(2.5);
    }
    return RMK_OK;
}

static void test_fault_density_every_arena_size(rmk_test *t)
{
    rmk_density_options o;
    rmk_density_report r;
    rmk_density d;
    rmk_arena a;
    size_t need;
    size_t k;
    size_t runs_pass = 0u;
    size_t runs_begin = 0u;
    uint32_t ref;
    (void)rmk_density_defaults(&o);
    if (!RMK_CHECK_INT(t, ft_density_setup(), RMK_OK)) {
        return;
    }
    need = RMK_DENSITY_BYTES(ft_m.max_vertices, ft_m.max_triangles);
    RMK_CHECK(t, ft_cut(&a, need));
    RMK_CHECK_INT(t, rmk_density_pass(&ft_m, &a, &o, &r), RMK_OK);
    RMK_CHECK(t, r.splits > 0u && r.collapses > 0u);
    RMK_CHECK_INT(t, rmk_arena_peak(&a) - FT_PRE, need);
    ref = fx_mesh_hash(&ft_m);
    for (k = 0u; k <= need; k += RMK_ARENA_ALIGN) {
        uint32_t before;
        int st;
        if (!RMK_CHECK_INT(t, ft_density_setup(), RMK_OK) || !RMK_CHECK(t, ft_cut(&a, k))) {
            return;
        }
        before = fx_mesh_hash(&ft_m);
        /* begin alone: nothing taken on failure */
        st = rmk_density_begin(&d, &ft_m, &a, &o);
        runs_begin++;
        if (k < need) {
            if (!FT_UNCHANGED(t, st, RMK_E_NOMEM, before, &a)) {
                return;
            }
        } else {
            RMK_CHECK_INT(t, st, RMK_OK);
            RMK_CHECK_INT(t, rmk_arena_used(&a), FT_PRE + need);
            RMK_CHECK(t, fx_mesh_hash(&ft_m) == before); /* begin does not change the mesh */
            RMK_CHECK_INT(t, rmk_density_end(&d, &a), RMK_OK);
            RMK_CHECK_INT(t, rmk_arena_used(&a), FT_PRE);
        }
        /* the whole pass */
        st = rmk_density_pass(&ft_m, &a, &o, &r);
        runs_pass++;
        if (k < need) {
            if (!FT_UNCHANGED(t, st, RMK_E_NOMEM, before, &a)) {
                return;
            }
        } else {
            RMK_CHECK_INT(t, st, RMK_OK);
            RMK_CHECK_INT(t, rmk_arena_used(&a), FT_PRE);
            RMK_CHECK(t, fx_mesh_hash(&ft_m) == ref);
            RMK_CHECK_INT(t, rmk_mesh2_check(&ft_m, NULL), RMK_OK);
        }
    }
    RMK_CHECK_INT(t, runs_begin, ft_arena_runs(need));
    RMK_CHECK_INT(t, runs_pass, ft_arena_runs(need));
    ft_print("density_begin", "arena", runs_begin, need);
    ft_print("density_pass", "arena", runs_pass, need);
}

/* rmk_density_pass with max_visits = 1 .. V (documented: RMK_E_BUDGET, the
 * rest of the pass dropped, the mesh valid, the bytes back) and
 * rmk_density_step with budget 0 .. V from begin (RMK_E_BUDGET with exactly
 * `budget` visits counted, then the rest in one call gives the bits of the
 * unbounded pass). */
static void test_fault_density_every_budget(rmk_test *t)
{
    rmk_density_options o;
    rmk_density_report r;
    rmk_density d;
    rmk_arena a;
    size_t need;
    size_t visits;
    size_t b;
    size_t runs_pass = 0u;
    size_t runs_step = 0u;
    uint32_t ref;
    (void)rmk_density_defaults(&o);
    if (!RMK_CHECK_INT(t, ft_density_setup(), RMK_OK)) {
        return;
    }
    need = RMK_DENSITY_BYTES(ft_m.max_vertices, ft_m.max_triangles);
    RMK_CHECK(t, ft_cut(&a, need));
    RMK_CHECK_INT(t, rmk_density_pass(&ft_m, &a, &o, &r), RMK_OK);
    visits = r.visited;
    ref = fx_mesh_hash(&ft_m);
    RMK_CHECK(t, visits > 10u);
    for (b = 1u; b <= visits; b++) {
        int st;
        if (!RMK_CHECK_INT(t, ft_density_setup(), RMK_OK) || !RMK_CHECK(t, ft_cut(&a, need))) {
            return;
        }
        o.max_visits = b;
        st = rmk_density_pass(&ft_m, &a, &o, &r);
        runs_pass++;
        if (!RMK_CHECK_INT(t, rmk_mesh2_check(&ft_m, NULL), RMK_OK) ||
            !RMK_CHECK_INT(t, rmk_arena_used(&a), FT_PRE)) {
            return;
        }
        if (b < visits) {
            if (!RMK_CHECK_INT(t, st, RMK_E_BUDGET) || !RMK_CHECK_INT(t, r.visited, b) ||
                !RMK_CHECK(t, !r.done)) {
                return;
            }
        } else {
            RMK_CHECK_INT(t, st, RMK_OK);
            RMK_CHECK(t, r.done);
            RMK_CHECK(t, fx_mesh_hash(&ft_m) == ref);
        }
    }
    o.max_visits = 0u;
    for (b = 0u; b <= visits; b++) {
        uint32_t before;
        int st;
        if (!RMK_CHECK_INT(t, ft_density_setup(), RMK_OK) || !RMK_CHECK(t, ft_cut(&a, need))) {
            return;
        }
        before = fx_mesh_hash(&ft_m);
        if (!RMK_CHECK_INT(t, rmk_density_begin(&d, &ft_m, &a, &o), RMK_OK)) {
            return;
        }
        st = rmk_density_step(&d, b, &r);
        runs_step++;
        if (!RMK_CHECK_INT(t, rmk_mesh2_check(&ft_m, NULL), RMK_OK)) {
            return;
        }
        if (b < visits) {
            if (!RMK_CHECK_INT(t, st, RMK_E_BUDGET) || !RMK_CHECK_INT(t, r.visited, b)) {
                return;
            }
            if (b == 0u) {
                RMK_CHECK(t, fx_mesh_hash(&ft_m) == before); /* budget 0 does nothing */
            }
            st = rmk_density_step(&d, RMK_DENSITY_NO_BUDGET, &r);
        }
        RMK_CHECK_INT(t, st, RMK_OK);
        RMK_CHECK_INT(t, r.visited, visits);
        if (!RMK_CHECK(t, fx_mesh_hash(&ft_m) == ref)) {
            return;
        }
        RMK_CHECK_INT(t, rmk_density_end(&d, &a), RMK_OK);
        RMK_CHECK_INT(t, rmk_arena_used(&a), FT_PRE);
    }
    RMK_CHECK_INT(t, runs_pass, visits);
    RMK_CHECK_INT(t, runs_step, visits + 1u);
    ft_print("density_pass", "max_visits", runs_pass, visits);
    ft_print("density_step", "budget", runs_step, visits);
}

/* -------------------------------------------------------------- springs */

static rmk_sdf ft_smooth_sdf;
static int ft_smooth_setup(rmk_smooth_params *prm)
{
    int st = ft_grid(6u, 5u, 0u, 0u, RMK_R(1.0), 16u);
    if (st == RMK_OK) st = ft_box(&ft_smooth_sdf, RMK_R(0.0), RMK_R(0.0), RMK_R(6.0), RMK_R(5.0));
    if (st == RMK_OK) st = rmk_smooth_defaults(prm);
    prm->sdf = &ft_smooth_sdf;
    return st;
}

static void test_fault_smooth_every_arena_size_and_budget(rmk_test *t)
{
    rmk_smooth_params prm;
    rmk_smooth_report r;
    rmk_smooth s;
    rmk_arena a;
    size_t need;
    size_t units;
    size_t k;
    size_t runs_begin = 0u;
    size_t runs_iter = 0u;
    size_t runs_step = 0u;
    uint32_t start;
    uint32_t ref;
    if (!RMK_CHECK_INT(t, ft_smooth_setup(&prm), RMK_OK)) {
        return;
    }
    need = RMK_SMOOTH_BYTES(ft_m.max_vertices);
    /* documented: nv + 3 nt + 3 nt + nv + nt units per iteration */
    units = 2u * (size_t)ft_m.nv + 7u * (size_t)ft_m.nt;
    start = fx_mesh_hash(&ft_m);
    RMK_CHECK(t, ft_cut(&a, need));
    RMK_CHECK_INT(t, rmk_smooth_iteration(&ft_m, &a, &prm, &r), RMK_OK);
    RMK_CHECK_INT(t, r.units, units);
    RMK_CHECK(t, r.moved > 0u);
    ref = fx_mesh_hash(&ft_m);
    RMK_CHECK(t, ref != start);
    for (k = 0u; k <= need; k += RMK_ARENA_ALIGN) {
        uint32_t before;
        int st;
        if (!RMK_CHECK_INT(t, ft_smooth_setup(&prm), RMK_OK) || !RMK_CHECK(t, ft_cut(&a, k))) {
            return;
        }
        before = fx_mesh_hash(&ft_m);
        st = rmk_smooth_begin(&s, &ft_m, &a, &prm);
        runs_begin++;
        if (k < need) {
            if (!FT_UNCHANGED(t, st, RMK_E_NOMEM, before, &a)) {
                return;
            }
        } else {
            RMK_CHECK_INT(t, st, RMK_OK);
            RMK_CHECK_INT(t, rmk_arena_used(&a), FT_PRE + need);
            RMK_CHECK_INT(t, rmk_smooth_end(&s, &a), RMK_OK);
            RMK_CHECK_INT(t, rmk_arena_used(&a), FT_PRE);
        }
        st = rmk_smooth_iteration(&ft_m, &a, &prm, &r);
        runs_iter++;
        if (k < need) {
            if (!FT_UNCHANGED(t, st, RMK_E_NOMEM, before, &a)) {
                return;
            }
        } else {
            RMK_CHECK_INT(t, st, RMK_OK);
            RMK_CHECK_INT(t, rmk_arena_used(&a), FT_PRE);
            RMK_CHECK(t, fx_mesh_hash(&ft_m) == ref);
        }
    }
    RMK_CHECK_INT(t, runs_begin, ft_arena_runs(need));
    RMK_CHECK_INT(t, runs_iter, ft_arena_runs(need));
    ft_print("smooth_begin", "arena", runs_begin, need);
    ft_print("smooth_iteration", "arena", runs_iter, need);
    /* Budgets 0 .. units for the first call, then the rest in one call. */
    for (k = 0u; k <= units; k++) {
        uint32_t before;
        int st;
        if (!RMK_CHECK_INT(t, ft_smooth_setup(&prm), RMK_OK) || !RMK_CHECK(t, ft_cut(&a, need))) {
            return;
        }
        before = fx_mesh_hash(&ft_m);
        if (!RMK_CHECK_INT(t, rmk_smooth_begin(&s, &ft_m, &a, &prm), RMK_OK)) {
            return;
        }
        st = rmk_smooth_step(&s, k, &r);
        runs_step++;
        if (!RMK_CHECK_INT(t, rmk_mesh2_check(&ft_m, NULL), RMK_OK)) {
            return;
        }
        if (k < units) {
            if (!RMK_CHECK_INT(t, st, RMK_E_BUDGET) || !RMK_CHECK_INT(t, r.units, k)) {
                return;
            }
            if (k == 0u) {
                RMK_CHECK(t, fx_mesh_hash(&ft_m) == before);
            }
            st = rmk_smooth_step(&s, RMK_SMOOTH_NO_BUDGET, &r);
        }
        RMK_CHECK_INT(t, st, RMK_OK);
        RMK_CHECK_INT(t, r.units, units);
        if (!RMK_CHECK(t, fx_mesh_hash(&ft_m) == ref)) {
            return;
        }
        RMK_CHECK_INT(t, rmk_smooth_end(&s, &a), RMK_OK);
        RMK_CHECK_INT(t, rmk_arena_used(&a), FT_PRE);
    }
    RMK_CHECK_INT(t, runs_step, units + 1u);
    ft_print("smooth_step", "budget", runs_step, units);
}

/* ------------------------------------------------------- remesh driver */

static rmk_sdf ft_remesh_sdf;
static int ft_remesh_setup(rmk_remesh_params *rp)
{
    int st = ft_grid(4u, 3u, 40u, 80u, RMK_R(0.8), 17u);
    if (st == RMK_OK) st = ft_box(&ft_remesh_sdf, RMK_R(0.0), RMK_R(0.0), RMK_R(4.0), RMK_R(3.0));
    if (st == RMK_OK) st = rmk_remesh_defaults(rp, &ft_remesh_sdf);
    rp->max_iter = 6u;
    rp->density_every = 2u;
    rp->density_until = 4u;
    rp->polish_rounds = 1u;
    return st;
}

static void test_fault_remesh_every_arena_size_and_budget(rmk_test *t)
{
    static rmk_remesh r;
    rmk_remesh_params rp;
    rmk_remesh_report rr;
    rmk_arena a;
    size_t need;
    size_t units;
    size_t k;
    size_t calls = 0u;
    size_t runs_init = 0u;
    size_t runs_step = 0u;
    size_t stride;
    size_t overrun;
    uint32_t ref;
    int st;
    if (!RMK_CHECK_INT(t, ft_remesh_setup(&rp), RMK_OK)) {
        return;
    }
    need = RMK_REMESH_BYTES(ft_m.max_vertices, ft_m.max_triangles);
    overrun = 6u * (size_t)ft_m.max_triangles; /* one listing charge */
    /* Reference: the whole remesh in exactly the documented bytes. */
    RMK_CHECK(t, ft_cut(&a, need));
    if (!RMK_CHECK_INT(t, rmk_remesh_init(&r, &ft_m, &a, &rp), RMK_OK)) {
        return;
    }
    RMK_CHECK_INT(t, rmk_remesh_step(&r, RMK_REMESH_NO_BUDGET, &rr), RMK_OK);
    RMK_CHECK_INT(t, rmk_remesh_end(&r), RMK_OK);
    RMK_CHECK_INT(t, rmk_arena_used(&a), FT_PRE);
    RMK_CHECK(t, rmk_arena_peak(&a) - FT_PRE <= need);
    RMK_CHECK_INT(t, rmk_mesh2_check(&ft_m, NULL), RMK_OK);
    RMK_CHECK(t, rr.splits > 0u);
    units = rr.units;
    ref = fx_mesh_hash(&ft_m);
    /* init with every arena size: nothing taken on failure */
    for (k = 0u; k <= need; k += RMK_ARENA_ALIGN) {
        uint32_t before;
        if (!RMK_CHECK_INT(t, ft_remesh_setup(&rp), RMK_OK) || !RMK_CHECK(t, ft_cut(&a, k))) {
            return;
        }
        before = fx_mesh_hash(&ft_m);
        st = rmk_remesh_init(&r, &ft_m, &a, &rp);
        runs_init++;
        if (k < need) {
            if (!FT_UNCHANGED(t, st, RMK_E_NOMEM, before, &a)) {
                return;
            }
        } else {
            RMK_CHECK_INT(t, st, RMK_OK);
            RMK_CHECK_INT(t, rmk_remesh_end(&r), RMK_OK);
            RMK_CHECK_INT(t, rmk_arena_used(&a), FT_PRE);
            RMK_CHECK(t, fx_mesh_hash(&ft_m) == before);
        }
    }
    RMK_CHECK_INT(t, runs_init, ft_arena_runs(need));
    ft_print("remesh_init", "arena", runs_init, need);
    /* Every cut point in one run: budget 1 per call, the mesh checked
     * after every return, the same bits at the end. */
    if (!RMK_CHECK_INT(t, ft_remesh_setup(&rp), RMK_OK) || !RMK_CHECK(t, ft_cut(&a, need)) ||
        !RMK_CHECK_INT(t, rmk_remesh_init(&r, &ft_m, &a, &rp), RMK_OK)) {
        return;
    }
    rr.units = 0u;
    do {
        size_t u0 = rr.units;
        st = rmk_remesh_step(&r, 1u, &rr);
        calls++;
        if (!RMK_CHECK_INT(t, rmk_mesh2_check(&ft_m, NULL), RMK_OK) ||
            !RMK_CHECK(t, rr.units - u0 <= 1u + overrun)) {
            return;
        }
    } while (st == RMK_E_BUDGET && calls <= units + 1u);
    RMK_CHECK_INT(t, st, RMK_OK);
    RMK_CHECK_INT(t, rr.units, units);
    RMK_CHECK(t, fx_mesh_hash(&ft_m) == ref);
    RMK_CHECK(t, calls <= units + 1u);
    RMK_CHECK_INT(t, rmk_remesh_end(&r), RMK_OK);
    RMK_CHECK_INT(t, rmk_arena_used(&a), FT_PRE);
    ft_print("remesh_step", "budget-1 calls", calls, units);
    /* A first call with every budget 0 .. units (a stride on the slow
     * targets), then the rest in one call. */
    stride = t->quick ? 1u + units / 24u : 1u;
    for (k = 0u; k <= units; k += stride) {
        uint32_t before;
        if (!RMK_CHECK_INT(t, ft_remesh_setup(&rp), RMK_OK) || !RMK_CHECK(t, ft_cut(&a, need)) ||
            !RMK_CHECK_INT(t, rmk_remesh_init(&r, &ft_m, &a, &rp), RMK_OK)) {
            return;
        }
        before = fx_mesh_hash(&ft_m);
        st = rmk_remesh_step(&r, k, &rr);
        runs_step++;
        if (!RMK_CHECK_INT(t, rmk_mesh2_check(&ft_m, NULL), RMK_OK) ||
            !RMK_CHECK(t, rr.units <= k + overrun)) {
            return;
        }
        if (k == 0u) {
            RMK_CHECK_INT(t, st, RMK_E_BUDGET);
            RMK_CHECK_INT(t, rr.units, 0);
            RMK_CHECK(t, fx_mesh_hash(&ft_m) == before);
        }
        if (st == RMK_E_BUDGET) {
            st = rmk_remesh_step(&r, RMK_REMESH_NO_BUDGET, &rr);
        }
        RMK_CHECK_INT(t, st, RMK_OK);
        RMK_CHECK_INT(t, rr.units, units);
        if (!RMK_CHECK(t, fx_mesh_hash(&ft_m) == ref)) {
            rmk_test_puts("    first budget ");
            rmk_test_putu(k);
            rmk_test_puts("\n");
            return;
        }
        RMK_CHECK_INT(t, rmk_remesh_end(&r), RMK_OK);
        RMK_CHECK_INT(t, rmk_arena_used(&a), FT_PRE);
    }
    RMK_CHECK_INT(t, runs_step, units / stride + 1u);
    ft_print("remesh_step", "first budget", runs_step, units);
}

/* ----------------------------------------------------------- generation */

/* A fresh, empty mesh of 60 / 120 slots at the same place, every array
 * cleared, so two runs can be compared by fx_mesh_hash. */
static int ft_gen_fresh(void)
{
    int st = rmk_arena_init(&ft_ma, fx_arena_buffer(), FX_ARENA_BYTES);
    if (st == RMK_OK) st = rmk_mesh2_init(&ft_m, &ft_ma, 60u, 120u);
    if (st != RMK_OK) {
        return st;
    }
    ft_fill(ft_m.xy, 2u * 60u * sizeof(rmk_real), 0u);
    ft_fill(ft_m.h, 60u * sizeof(rmk_real), 0u);
    ft_fill(ft_m.tri, 3u * 120u * sizeof(rmk_index), 0u);
    ft_fill(ft_m.adj, 3u * 120u * sizeof(rmk_index), 0u);
    ft_fill(ft_m.vtri, 60u * sizeof(rmk_index), 0u);
    ft_fill(ft_m.vflag, 60u, 0u);
    return RMK_OK;
}

static void test_fault_generate_start_every_arena_size(rmk_test *t)
{
    rmk_generate_params gp;
    rmk_generate_info gi;
    rmk_sdf sdf;
    rmk_arena a;
    size_t need;
    size_t k;
    size_t runs = 0u;
    uint32_t ref;
    static const rmk_real fixed[2] = { RMK_R(1.0), RMK_R(0.0) };
    if (!RMK_CHECK_INT(t, ft_circle(&sdf, RMK_R(0.0), RMK_R(0.0), RMK_R(1.0)), RMK_OK) ||
        !RMK_CHECK_INT(t, ft_gen_fresh(), RMK_OK)) {
        return;
    }
    gp.sdf = &sdf;
    gp.box[0] = RMK_R(-1.1);
    gp.box[1] = RMK_R(-1.1);
    gp.box[2] = RMK_R(1.1);
    gp.box[3] = RMK_R(1.1);
    gp.size.fn = NULL;
    gp.size.ctx = NULL;
    gp.h0 = RMK_R(0.4);
    gp.fixed = fixed; /* one fixed point, snapped onto the vertex nearest (1, 0) */
    gp.n_fixed = 1u;
    gp.max_lattice = 0u;
    /* The need, measured (the documented macro is an upper bound). */
    RMK_CHECK(t, ft_cut(&a, FT_BUF_BYTES - FT_PRE));
    RMK_CHECK_INT(t, rmk_generate_start(&ft_m, &a, &gp, &gi), RMK_OK);
    RMK_CHECK_INT(t, rmk_mesh2_check(&ft_m, NULL), RMK_OK);
    RMK_CHECK(t, gi.vertices > 10u);
    need = rmk_arena_peak(&a) - FT_PRE;
    RMK_CHECK(t, need <= RMK_GENERATE_SCRATCH_BYTES(4u * 60u, 60u, 120u));
    RMK_CHECK_INT(t, rmk_arena_used(&a), FT_PRE);
    ref = fx_mesh_hash(&ft_m);
    for (k = 0u; k <= need; k += RMK_ARENA_ALIGN) {
        uint32_t before;
        int st;
        if (!RMK_CHECK_INT(t, ft_gen_fresh(), RMK_OK) || !RMK_CHECK(t, ft_cut(&a, k))) {
            return;
        }
        before = fx_mesh_hash(&ft_m);
        st = rmk_generate_start(&ft_m, &a, &gp, &gi);
        runs++;
        if (k < need) {
            if (!FT_UNCHANGED(t, st, RMK_E_NOMEM, before, &a)) {
                rmk_test_puts("    arena bytes ");
                rmk_test_putu(k);
                rmk_test_puts("\n");
                return;
            }
        } else {
            RMK_CHECK_INT(t, st, RMK_OK);
            RMK_CHECK_INT(t, rmk_arena_used(&a), FT_PRE);
            RMK_CHECK(t, fx_mesh_hash(&ft_m) == ref);
        }
    }
    RMK_CHECK_INT(t, runs, ft_arena_runs(need));
    ft_print("generate_start", "arena", runs, need);
}

void suite_faults(rmk_test *t)
{
    RMK_TEST_RUN(t, test_fault_mesh2_init_every_arena_size);
    RMK_TEST_RUN(t, test_fault_mesh2_import_every_arena_size);
    RMK_TEST_RUN(t, test_fault_gradlimit_every_arena_size_and_pop_budget);
    RMK_TEST_RUN(t, test_fault_size_geometric_every_arena_size);
    RMK_TEST_RUN(t, test_fault_bsdf_build_every_arena_size);
    RMK_TEST_RUN(t, test_fault_project_mesh_every_arena_size);
    RMK_TEST_RUN(t, test_fault_density_every_arena_size);
    RMK_TEST_RUN(t, test_fault_density_every_budget);
    RMK_TEST_RUN(t, test_fault_smooth_every_arena_size_and_budget);
    RMK_TEST_RUN(t, test_fault_remesh_every_arena_size_and_budget);
    RMK_TEST_RUN(t, test_fault_generate_start_every_arena_size);
}
