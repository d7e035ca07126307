/*
 * test_bgmesh.c - the background size field (kernel/rmk_bgmesh.h): a
 * linear field is reproduced, the walk finds the triangle that contains
 * the point, corners and edges give their canonical values, points
 * outside are clamped onto the nearest boundary edge (also inside a
 * hole), bad input and small arenas are refused without taking anything,
 * results depend neither on the query order nor on the grid, the bytes
 * follow the formula, and a remesh through the driver follows the field.
 */
#include "fixtures.h"
#include "rmk_bgmesh.h"
#include "rmk_bsdf.h"
#include "rmk_remesh.h"

static rmk_arena tb_arena;
static rmk_mesh2 tb_mesh;
static rmk_bsdf tb_bsdf;
static rmk_bgmesh tb_bg;
static rmk_bgmesh tb_bg2;
static rmk_remesh tb_r;
static rmk_real tb_h[FX_MAX_V];

#define TB_POINTS 400u
static rmk_real tb_pts[2u * TB_POINTS];
static rmk_real tb_vals[TB_POINTS];

/* The bits of a real, for exact comparisons and the cross-target hash. */
typedef union tb_pun {
    rmk_real r;
#if RMK_REAL_DOUBLE
    uint64_t u;
#else
    uint32_t u;
#endif
} tb_pun;

static uint32_t tb_hash(uint32_t h, rmk_real x)
{
    tb_pun p;
    unsigned i;
    p.r = x;
    for (i = 0u; i < (unsigned)sizeof p.u; i++) {
        h ^= (uint32_t)((p.u >> (8u * i)) & 0xffu);
        h *= 16777619u;
    }
    return h;
}

static int tb_same(rmk_real a, rmk_real b)
{
    tb_pun pa;
    tb_pun pb;
    pa.r = a;
    pb.r = b;
    return pa.u == pb.u;
}

/* An n x n grid of [0, 1]^2 (jittered inside by `jitter` cells), scaled by
 * 1/n (a power of two keeps the unjittered grid exact). */
static void tb_square(unsigned n, double jitter, uint32_t seed)
{
    rmk_rng rng;
    size_t v;
    rmk_rng_seed(&rng, seed);
    fx_grid(&fx_a, n, n);
    if (jitter > 0.0) {
        fx_jitter(&fx_a, n, n, &rng, jitter);
    }
    for (v = 0u; v < 2u * fx_a.nv; v++) {
        fx_a.xy[v] /= (rmk_real)n;
    }
}

/* Drops the triangles whose centroid lies in (lo, hi)^2 (a square hole)
 * and the vertices left without a triangle. */
static void tb_cut_hole(double lo, double hi)
{
    static rmk_index map[FX_MAX_V];
    size_t t;
    size_t v;
    size_t nt = 0u;
    size_t nv = 0u;
    for (v = 0u; v < fx_a.nv; v++) {
        map[v] = RMK_NONE;
    }
    for (t = 0u; t < fx_a.nt; t++) {
        double cx = 0.0;
        double cy = 0.0;
        unsigned c;
        for (c = 0u; c < 3u; c++) {
            cx += (double)fx_a.xy[2u * (size_t)fx_a.tri[3u * t + c]] / 3.0;
            cy += (double)fx_a.xy[2u * (size_t)fx_a.tri[3u * t + c] + 1u] / 3.0;
        }
        if (cx > lo && cx < hi && cy > lo && cy < hi) {
            continue;
        }
        for (c = 0u; c < 3u; c++) {
            fx_a.tri[3u * nt + c] = fx_a.tri[3u * t + c];
            map[fx_a.tri[3u * t + c]] = 0u;
        }
        nt++;
    }
    for (v = 0u; v < fx_a.nv; v++) {
        if (map[v] != RMK_NONE) {
            map[v] = (rmk_index)nv;
            fx_a.xy[2u * nv] = fx_a.xy[2u * v];
            fx_a.xy[2u * nv + 1u] = fx_a.xy[2u * v + 1u];
            nv++;
        }
    }
    for (t = 0u; t < 3u * nt; t++) {
        fx_a.tri[t] = map[fx_a.tri[t]];
    }
    fx_a.nv = nv;
    fx_a.nt = nt;
}

static rmk_real tb_linear(const rmk_real *p)
{
    return RMK_R(1.0) + RMK_R(2.0) * p[0] + RMK_R(3.0) * p[1];
}

/* Imports fx_a into tb_mesh (capacity max_v, max_t), sets tb_h from
 * `field` (NULL: the linear one) and builds the bsdf. */
static int tb_load(rmk_test *t, size_t max_v, size_t max_t, rmk_real (*field)(const rmk_real *))
{
    size_t v;
    size_t ne = 0u;
    if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_arena, &tb_mesh, &fx_a, max_v, max_t), RMK_OK)) {
        return 0;
    }
    for (v = 0u; v < fx_a.nv; v++) {
        tb_h[v] = field != NULL ? field(&tb_mesh.xy[2u * v]) : tb_linear(&tb_mesh.xy[2u * v]);
        tb_mesh.h[v] = tb_h[v];
    }
    RMK_CHECK_INT(t, rmk_bsdf_boundary_edges(&tb_mesh, &ne), RMK_OK);
    return RMK_CHECK_INT(t, rmk_bsdf_build(&tb_bsdf, &tb_mesh, &tb_arena, 4u * ne), RMK_OK);
}

/* Does the closed triangle t of m contain p (exact)? */
static int tb_contains(const rmk_mesh2 *m, rmk_index t, const rmk_real p[2])
{
    const rmk_real *a;
    const rmk_real *b;
    const rmk_real *c;
    if (t >= m->nt || m->tri[3u * (size_t)t] == RMK_NONE) {
        return 0;
    }
    a = &m->xy[2u * (size_t)m->tri[3u * (size_t)t]];
    b = &m->xy[2u * (size_t)m->tri[3u * (size_t)t + 1u]];
    c = &m->xy[2u * (size_t)m->tri[3u * (size_t)t + 2u]];
    return rmk_orient2d(a, b, p) >= 0 && rmk_orient2d(b, c, p) >= 0 && rmk_orient2d(c, a, p) >= 0;
}

static void tb_random_point(rmk_rng *rng, double lo, double hi, rmk_real p[2])
{
    p[0] = (rmk_real)(lo + (hi - lo) * rmk_rng_unit(rng));
    p[1] = (rmk_real)(lo + (hi - lo) * rmk_rng_unit(rng));
}

static void test_a_linear_field_is_reproduced_inside_the_containing_triangle(rmk_test *t)
{
    rmk_rng rng;
    rmk_bgmesh_hit hit;
    size_t k;
    size_t n = t->quick ? 500u : 4000u;
    size_t wrong_triangle = 0u;
    size_t outside = 0u;
    uint32_t max_steps = 0u;
    double max_err = 0.0;
    double tol = 16.0 * (double)RMK_REAL_EPSILON * 6.0; /* |f| <= 6 on [0,1]^2 */
    tb_square(16u, 0.14, 5u);
    if (!tb_load(t, fx_a.nv, fx_a.nt, NULL)) {
        return;
    }
    if (!RMK_CHECK_INT(t, rmk_bgmesh_init(&tb_bg, &tb_arena, &tb_mesh, tb_h, &tb_bsdf, 0u),
                       RMK_OK)) {
        return;
    }
    rmk_rng_seed(&rng, 11u);
    for (k = 0u; k < n; k++) {
        rmk_real p[2];
        double err;
        tb_random_point(&rng, 0.0, 1.0, p);
        if (!RMK_CHECK_INT(t, rmk_bgmesh_locate(&tb_bg, p, &hit), RMK_OK)) {
            return;
        }
        err = (double)hit.h - (double)tb_linear(p);
        err = err < 0.0 ? -err : err;
        max_err = err > max_err ? err : max_err;
        wrong_triangle += tb_contains(&tb_mesh, hit.triangle, p) ? 0u : 1u;
        outside += hit.how == RMK_BGMESH_OUTSIDE ? 1u : 0u;
        max_steps = hit.steps > max_steps ? hit.steps : max_steps;
        RMK_CHECK(t, tb_same(rmk_bgmesh_size(p, &tb_bg), hit.h));
    }
    rmk_test_puts("  linear field: max |h - f| ");
    rmk_test_putd(max_err / (double)RMK_REAL_EPSILON, 2);
    rmk_test_puts(" eps, longest walk ");
    rmk_test_putu(max_steps);
    rmk_test_puts(" steps\n");
    RMK_CHECK(t, max_err <= tol);
    RMK_CHECK_INT(t, wrong_triangle, 0);
    RMK_CHECK_INT(t, outside, 0);
}

static void test_corners_and_edges_give_the_same_bits_from_every_triangle(rmk_test *t)
{
    /* Unjittered 8 x 8 grid scaled by 1/8: every vertex, edge midpoint and
     * quarter point is exact, so the points lie exactly on the edges. */
    size_t e;
    size_t v;
    size_t differ = 0u;
    size_t pairs = 0u;
    rmk_bgmesh_hit h1;
    rmk_bgmesh_hit h2;
    tb_square(8u, 0.0, 1u);
    if (!tb_load(t, fx_a.nv, fx_a.nt, NULL)) {
        return;
    }
    /* Two grids: one cell (every walk from the same seed), and many. */
    if (!RMK_CHECK_INT(t, rmk_bgmesh_init(&tb_bg, &tb_arena, &tb_mesh, tb_h, &tb_bsdf, 1u),
                       RMK_OK) ||
        !RMK_CHECK_INT(t, rmk_bgmesh_init(&tb_bg2, &tb_arena, &tb_mesh, tb_h, &tb_bsdf, 400u),
                       RMK_OK)) {
        return;
    }
    for (v = 0u; v < (size_t)tb_mesh.nv; v++) {
        const rmk_real *p = &tb_mesh.xy[2u * v];
        RMK_CHECK_INT(t, rmk_bgmesh_locate(&tb_bg, p, &h1), RMK_OK);
        RMK_CHECK_INT(t, h1.how, RMK_BGMESH_VERTEX);
        RMK_CHECK(t, tb_same(h1.h, tb_h[v]));
    }
    for (e = 0u; e < 3u * (size_t)tb_mesh.nt; e++) {
        unsigned q;
        const rmk_real *a = &tb_mesh.xy[2u * (size_t)tb_mesh.tri[e]];
        const rmk_real *b = &tb_mesh.xy[2u * (size_t)rmk_edge_dest(&tb_mesh, (rmk_index)e)];
        for (q = 1u; q <= 3u; q++) {
            rmk_real f = (rmk_real)q * RMK_R(0.25);
            rmk_real p[2];
            double want;
            p[0] = a[0] + f * (b[0] - a[0]);
            p[1] = a[1] + f * (b[1] - a[1]);
            want = (double)tb_linear(p);
            RMK_CHECK_INT(t, rmk_bgmesh_locate(&tb_bg, p, &h1), RMK_OK);
            RMK_CHECK_INT(t, rmk_bgmesh_locate(&tb_bg2, p, &h2), RMK_OK);
            RMK_CHECK_INT(t, h1.how, RMK_BGMESH_EDGE);
            RMK_CHECK(t, tb_same(h1.h, h2.h));
            RMK_CHECK_NEAR(t, h1.h, want, 16.0 * (double)RMK_REAL_EPSILON * 6.0);
            if (tb_mesh.adj[e] != RMK_NONE) {
                pairs++;
                differ += h1.triangle != h2.triangle ? 1u : 0u;
            }
        }
    }
    /* The two grids found the other triangle of an interior edge often:
     * the equal bits above are not one triangle's twice. */
    rmk_test_puts("  edge points: ");
    rmk_test_putu(differ);
    rmk_test_puts(" of ");
    rmk_test_putu(pairs);
    rmk_test_puts(" found in the other triangle by the other grid\n");
    RMK_CHECK(t, differ > 0u);
}

static void test_points_outside_are_clamped_onto_the_nearest_boundary_edge(rmk_test *t)
{
    rmk_rng rng;
    rmk_bgmesh_hit hit;
    rmk_bgmesh_hit on;
    size_t k;
    size_t corner;
    tb_square(8u, 0.1, 3u);
    if (!tb_load(t, fx_a.nv, fx_a.nt, NULL) ||
        !RMK_CHECK_INT(t, rmk_bgmesh_init(&tb_bg, &tb_arena, &tb_mesh, tb_h, &tb_bsdf, 0u),
                       RMK_OK)) {
        return;
    }
    rmk_rng_seed(&rng, 4u);
    for (k = 0u; k < 200u; k++) {
        /* Below the bottom side: the value at the foot point (x, 0). */
        rmk_real p[2];
        rmk_real q[2];
        q[0] = (rmk_real)(0.02 + 0.96 * rmk_rng_unit(&rng));
        q[1] = RMK_R(0.0);
        p[0] = q[0];
        p[1] = (rmk_real)(-0.3 * rmk_rng_unit(&rng) - 1e-3);
        RMK_CHECK_INT(t, rmk_bgmesh_locate(&tb_bg, p, &hit), RMK_OK);
        RMK_CHECK_INT(t, rmk_bgmesh_locate(&tb_bg, q, &on), RMK_OK);
        RMK_CHECK_INT(t, hit.how, RMK_BGMESH_OUTSIDE);
        RMK_CHECK_INT(t, hit.boundary, 1);
        RMK_CHECK(t, on.how == RMK_BGMESH_EDGE || on.how == RMK_BGMESH_VERTEX);
        RMK_CHECK(t, tb_same(hit.h, on.h));
    }
    /* Beyond a corner: that corner's size exactly. */
    for (corner = 0u; corner < 4u; corner++) {
        rmk_real p[2];
        size_t v;
        size_t at = RMK_NONE;
        rmk_real cx = (corner & 1u) != 0u ? RMK_R(1.0) : RMK_R(0.0);
        rmk_real cy = (corner & 2u) != 0u ? RMK_R(1.0) : RMK_R(0.0);
        for (v = 0u; v < (size_t)tb_mesh.nv; v++) {
            if (tb_mesh.xy[2u * v] == cx && tb_mesh.xy[2u * v + 1u] == cy) {
                at = v;
            }
        }
        if (!RMK_CHECK(t, at != (size_t)RMK_NONE)) {
            return;
        }
        p[0] = cx + (cx > RMK_R(0.5) ? RMK_R(50.0) : RMK_R(-0.2));
        p[1] = cy + (cy > RMK_R(0.5) ? RMK_R(0.3) : RMK_R(-70.0));
        RMK_CHECK_INT(t, rmk_bgmesh_locate(&tb_bg, p, &hit), RMK_OK);
        RMK_CHECK_INT(t, hit.how, RMK_BGMESH_OUTSIDE);
        RMK_CHECK(t, tb_same(hit.h, tb_h[at]));
    }
}

static void test_a_hole_is_walked_around_and_its_inside_is_clamped(rmk_test *t)
{
    rmk_rng rng;
    rmk_bgmesh_hit hit;
    rmk_bgmesh_hit on;
    size_t k;
    size_t cells;
    size_t restarts = 0u;
    size_t scans = 0u;
    size_t in_hole = 0u;
    /* A 12 x 12 grid of [0,1]^2 without the block (4/12, 8/12)^2. */
    const double lo = 4.0 / 12.0;
    const double hi = 8.0 / 12.0;
    /* The hole's sides as the grid has them: (rmk_real)i / (rmk_real)12. */
    const rmk_real lo_r = RMK_R(4.0) / RMK_R(12.0);
    const rmk_real hi_r = RMK_R(8.0) / RMK_R(12.0);
    tb_square(12u, 0.0, 1u);
    tb_cut_hole(lo, hi);
    if (!tb_load(t, fx_a.nv, fx_a.nt, NULL)) {
        return;
    }
    for (cells = 1u; cells <= 64u; cells *= 4u) {
        /* Coarse grids: many walks start on the far side of the hole. */
        if (!RMK_CHECK_INT(t, rmk_bgmesh_init(&tb_bg, &tb_arena, &tb_mesh, tb_h, &tb_bsdf, cells),
                           RMK_OK)) {
            return;
        }
        rmk_rng_seed(&rng, 9u);
        for (k = 0u; k < (t->quick ? 300u : 1500u); k++) {
            rmk_real p[2];
            double x;
            double y;
            int hole;
            tb_random_point(&rng, 0.0, 1.0, p);
            x = (double)p[0];
            y = (double)p[1];
            hole = x > lo - 1e-6 && x < hi + 1e-6 && y > lo - 1e-6 && y < hi + 1e-6;
            RMK_CHECK_INT(t, rmk_bgmesh_locate(&tb_bg, p, &hit), RMK_OK);
            restarts += hit.walks > 1u ? 1u : 0u;
            scans += hit.scanned > 0u ? 1u : 0u;
            if (hole && x > lo + 1e-6 && x < hi - 1e-6 && y > lo + 1e-6 && y < hi - 1e-6) {
                /* Strictly in the hole: clamped onto the hole's nearest side. */
                rmk_real q[2];
                double dl = x - lo;
                double dr = hi - x;
                double db = y - lo;
                double dt = hi - y;
                double m = dl < dr ? dl : dr;
                m = db < m ? db : m;
                m = dt < m ? dt : m;
                q[0] = p[0];
                q[1] = p[1];
                if (m == dl || m == dr) {
                    q[0] = m == dl ? lo_r : hi_r;
                } else {
                    q[1] = m == db ? lo_r : hi_r;
                }
                in_hole++;
                RMK_CHECK_INT(t, hit.how, RMK_BGMESH_OUTSIDE);
                RMK_CHECK_INT(t, rmk_bgmesh_locate(&tb_bg, q, &on), RMK_OK);
                RMK_CHECK(t, on.how == RMK_BGMESH_EDGE || on.how == RMK_BGMESH_VERTEX);
                RMK_CHECK(t, tb_same(hit.h, on.h));
            } else if (!hole) {
                RMK_CHECK(t, hit.how != RMK_BGMESH_OUTSIDE);
                RMK_CHECK(t, tb_contains(&tb_mesh, hit.triangle, p));
                RMK_CHECK_NEAR(t, hit.h, tb_linear(p), 16.0 * (double)RMK_REAL_EPSILON * 6.0);
            } else {
                /* within rounding of the hole's sides: either answer */
            }
        }
    }
    rmk_test_puts("  hole: ");
    rmk_test_putu(in_hole);
    rmk_test_puts(" points in the hole, ");
    rmk_test_putu(restarts);
    rmk_test_puts(" walks restarted at the boundary, ");
    rmk_test_putu(scans);
    rmk_test_puts(" exact scans\n");
    RMK_CHECK(t, in_hole > 0u);
    RMK_CHECK(t, restarts > 0u); /* the restart path ran */
}

/* Fills tb_pts with points inside, outside, on vertices and on edges. */
static void tb_mixed_points(rmk_rng *rng)
{
    size_t k;
    for (k = 0u; k < TB_POINTS; k++) {
        rmk_real *p = &tb_pts[2u * k];
        unsigned kind = rmk_rng_below(rng, 4u);
        if (kind == 0u) {
            tb_random_point(rng, -0.5, 1.5, p);
        } else if (kind == 1u) {
            size_t v = rmk_rng_below(rng, (uint32_t)tb_mesh.nv);
            p[0] = tb_mesh.xy[2u * v];
            p[1] = tb_mesh.xy[2u * v + 1u];
        } else if (kind == 2u) {
            size_t e = rmk_rng_below(rng, 3u * (uint32_t)tb_mesh.nt);
            const rmk_real *a = &tb_mesh.xy[2u * (size_t)tb_mesh.tri[e]];
            const rmk_real *b = &tb_mesh.xy[2u * (size_t)rmk_edge_dest(&tb_mesh, (rmk_index)e)];
            p[0] = RMK_R(0.5) * (a[0] + b[0]);
            p[1] = RMK_R(0.5) * (a[1] + b[1]);
        } else {
            tb_random_point(rng, 0.0, 1.0, p);
        }
    }
}

static void test_results_depend_neither_on_query_order_nor_on_the_grid(rmk_test *t)
{
    static const size_t cells[5] = {1u, 3u, 17u, 0u, 5000u};
    rmk_rng rng;
    rmk_bgmesh_hit hit;
    size_t k;
    size_t c;
    size_t v;
    uint32_t hash = 2166136261u;
    tb_square(10u, 0.12, 21u);
    if (!tb_load(t, fx_a.nv, fx_a.nt, NULL)) {
        return;
    }
    /* A field that is not linear: the triangle matters. */
    rmk_rng_seed(&rng, 8u);
    for (v = 0u; v < fx_a.nv; v++) {
        tb_h[v] = (rmk_real)(0.5 + 1.5 * rmk_rng_unit(&rng));
    }
    if (!RMK_CHECK_INT(t, rmk_bgmesh_init(&tb_bg, &tb_arena, &tb_mesh, tb_h, &tb_bsdf, 0u),
                       RMK_OK)) {
        return;
    }
    tb_mixed_points(&rng);
    for (k = 0u; k < TB_POINTS; k++) {
        tb_vals[k] = rmk_bgmesh_size(&tb_pts[2u * k], &tb_bg);
        RMK_CHECK(t, tb_vals[k] > RMK_R(0.0));
        hash = tb_hash(hash, tb_vals[k]);
    }
    rmk_test_bits("bgmesh_queries", hash);
    /* Backwards, and in a stride order. */
    for (k = TB_POINTS; k > 0u; k--) {
        RMK_CHECK(t, tb_same(rmk_bgmesh_size(&tb_pts[2u * (k - 1u)], &tb_bg), tb_vals[k - 1u]));
    }
    for (k = 0u; k < TB_POINTS; k++) {
        size_t j = (k * 7u) % TB_POINTS;
        RMK_CHECK(t, tb_same(rmk_bgmesh_size(&tb_pts[2u * j], &tb_bg), tb_vals[j]));
    }
    /* The old mesh may change after init: the copy answers. */
    for (v = 0u; v < 2u * (size_t)tb_mesh.nv; v++) {
        tb_mesh.xy[v] = -tb_mesh.xy[v];
    }
    for (v = 0u; v < fx_a.nv; v++) {
        tb_h[v] = RMK_R(7.0);
    }
    for (k = 0u; k < TB_POINTS; k++) {
        RMK_CHECK(t, tb_same(rmk_bgmesh_size(&tb_pts[2u * k], &tb_bg), tb_vals[k]));
    }
    /* Other grids (other seeds, other walks), same bits. */
    for (v = 0u; v < 2u * (size_t)tb_mesh.nv; v++) {
        tb_mesh.xy[v] = -tb_mesh.xy[v];
    }
    for (v = 0u; v < fx_a.nv; v++) {
        tb_h[v] = tb_bg.h[v];
    }
    for (c = 0u; c < 5u; c++) {
        size_t same = 0u;
        if (!RMK_CHECK_INT(t, rmk_bgmesh_init(&tb_bg2, &tb_arena, &tb_mesh, tb_h, &tb_bsdf,
                                              cells[c]), RMK_OK)) {
            return;
        }
        for (k = 0u; k < TB_POINTS; k++) {
            RMK_CHECK_INT(t, rmk_bgmesh_locate(&tb_bg2, &tb_pts[2u * k], &hit), RMK_OK);
            same += tb_same(hit.h, tb_vals[k]) ? 1u : 0u;
        }
        RMK_CHECK_INT(t, same, TB_POINTS);
    }
    /* Non-finite points: NaN from the size function, an error from locate. */
    {
        rmk_real p[2];
        rmk_real big = RMK_REAL_MAX;
        rmk_real s;
        p[0] = big * RMK_R(4.0);
        p[1] = RMK_R(0.5);
        s = rmk_bgmesh_size(p, &tb_bg);
        RMK_CHECK(t, s != s);
        RMK_CHECK_INT(t, rmk_bgmesh_locate(&tb_bg, p, &hit), RMK_E_NONFINITE);
        RMK_CHECK(t, rmk_bgmesh_size(p, NULL) == RMK_R(0.0));
    }
}

/* The bytes of *bg, to show a refused init left it alone. */
static uint32_t tb_struct_hash(const rmk_bgmesh *bg)
{
    const unsigned char *b = (const unsigned char *)bg;
    uint32_t h = 2166136261u;
    size_t i;
    for (i = 0u; i < sizeof *bg; i++) {
        h ^= b[i];
        h *= 16777619u;
    }
    return h;
}

/* init must fail with `want`, taking nothing and changing nothing. */
static void tb_refused(rmk_test *t, const rmk_mesh2 *m, const rmk_real *h, const rmk_bsdf *bs,
                       size_t cells, int want)
{
    size_t used = rmk_arena_used(&tb_arena);
    uint32_t before = tb_struct_hash(&tb_bg2);
    uint32_t mh = m != NULL ? fx_mesh_hash(m) : 0u;
    RMK_CHECK_INT(t, rmk_bgmesh_init(&tb_bg2, &tb_arena, m, h, bs, cells), want);
    RMK_CHECK_INT(t, rmk_arena_used(&tb_arena), used);
    RMK_CHECK(t, tb_struct_hash(&tb_bg2) == before);
    if (m != NULL) {
        RMK_CHECK(t, fx_mesh_hash(m) == mh);
    }
}

static void test_bad_input_is_refused_with_its_status_and_takes_nothing(rmk_test *t)
{
    static rmk_mesh2 other;
    static rmk_bsdf other_bsdf;
    static const rmk_index one[3] = {0u, 1u, 2u};
    rmk_real sliver[6];
    rmk_real keep;
    size_t ne = 0u;
    size_t v;
    tb_square(6u, 0.1, 2u);
    if (!tb_load(t, fx_a.nv, fx_a.nt, NULL)) {
        return;
    }
    v = 8u; /* an interior vertex */
    tb_refused(t, NULL, tb_h, &tb_bsdf, 0u, RMK_E_ARG);
    tb_refused(t, &tb_mesh, tb_h, NULL, 0u, RMK_E_ARG);
    tb_refused(t, &tb_mesh, tb_h, &tb_bsdf, RMK_BGMESH_MAX_CELLS + 1u, RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_bgmesh_init(NULL, &tb_arena, &tb_mesh, tb_h, &tb_bsdf, 0u), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_bgmesh_init(&tb_bg2, NULL, &tb_mesh, tb_h, &tb_bsdf, 0u), RMK_E_ARG);
    /* Sizes: NaN, infinite, 0, negative. */
    keep = tb_h[v];
    tb_h[v] = RMK_REAL_MAX * RMK_R(2.0);
    tb_refused(t, &tb_mesh, tb_h, &tb_bsdf, 0u, RMK_E_NONFINITE);
    tb_h[v] = tb_h[v] - tb_h[v];
    tb_refused(t, &tb_mesh, tb_h, &tb_bsdf, 0u, RMK_E_NONFINITE);
    tb_h[v] = RMK_R(0.0);
    tb_refused(t, &tb_mesh, tb_h, &tb_bsdf, 0u, RMK_E_HRANGE);
    tb_h[v] = RMK_R(-1.0);
    tb_refused(t, &tb_mesh, tb_h, &tb_bsdf, 0u, RMK_E_HRANGE);
    tb_h[v] = keep;
    /* Coordinates: NaN, beyond the range. */
    keep = tb_mesh.xy[2u * v];
    tb_mesh.xy[2u * v] = RMK_REAL_MAX * RMK_R(2.0);
    tb_mesh.xy[2u * v] = tb_mesh.xy[2u * v] - tb_mesh.xy[2u * v];
    tb_refused(t, &tb_mesh, tb_h, &tb_bsdf, 0u, RMK_E_NONFINITE);
    tb_mesh.xy[2u * v] = (rmk_real)RMK_MESH2_COORD_MAX * RMK_R(2.0);
    tb_refused(t, &tb_mesh, tb_h, &tb_bsdf, 0u, RMK_E_RANGE);
    tb_mesh.xy[2u * v] = keep;
    /* A corner index out of range: the mesh check refuses it. */
    {
        rmk_index k0 = tb_mesh.tri[3];
        tb_mesh.tri[3] = (rmk_index)(tb_mesh.nv + 3u);
        tb_refused(t, &tb_mesh, tb_h, &tb_bsdf, 0u, RMK_E_INVALID);
        tb_mesh.tri[3] = k0;
    }
    /* A bsdf of another mesh, and one of this mesh moved afterwards. */
    {
        size_t mark = rmk_arena_mark(&tb_arena);
        size_t one_ne = 0u;
        rmk_real tri_xy[6];
        tri_xy[0] = RMK_R(0.0);
        tri_xy[1] = RMK_R(0.0);
        tri_xy[2] = RMK_R(1.0);
        tri_xy[3] = RMK_R(0.0);
        tri_xy[4] = RMK_R(0.0);
        tri_xy[5] = RMK_R(1.0);
        RMK_CHECK_INT(t, rmk_mesh2_init(&other, &tb_arena, 3u, 1u), RMK_OK);
        RMK_CHECK_INT(t, rmk_mesh2_import(&other, &tb_arena, tri_xy, 3u, one, 1u, NULL), RMK_OK);
        RMK_CHECK_INT(t, rmk_bsdf_boundary_edges(&other, &one_ne), RMK_OK);
        RMK_CHECK_INT(t, rmk_bsdf_build(&other_bsdf, &other, &tb_arena, 4u), RMK_OK);
        tb_refused(t, &tb_mesh, tb_h, &other_bsdf, 0u, RMK_E_ARG);
        keep = tb_mesh.xy[0]; /* vertex 0 is a boundary corner */
        tb_mesh.xy[0] = keep - RMK_R(0.01);
        tb_refused(t, &tb_mesh, tb_h, &tb_bsdf, 0u, RMK_E_ARG);
        tb_mesh.xy[0] = keep;
        /* Empty mesh. */
        other.nt = 0u;
        tb_refused(t, &other, NULL, &other_bsdf, 0u, RMK_E_ARG);
        RMK_CHECK_INT(t, rmk_arena_rollback(&tb_arena, mark), RMK_OK);
    }
    /* Every triangle a sliver at the rounding level: the one triangle
     * (L, 0), (L + u, 0), (L, 1) with u = ulp(L) has its rounded centroid
     * on its edge x = L. */
    {
        size_t mark = rmk_arena_mark(&tb_arena);
        rmk_real L = RMK_R(1048576.0);
        rmk_real hh[3];
        sliver[0] = L;
        sliver[1] = RMK_R(0.0);
        sliver[2] = L + L * RMK_REAL_EPSILON;
        sliver[3] = RMK_R(0.0);
        sliver[4] = L;
        sliver[5] = RMK_R(1.0);
        hh[0] = RMK_R(1.0);
        hh[1] = RMK_R(1.0);
        hh[2] = RMK_R(1.0);
        RMK_CHECK_INT(t, rmk_mesh2_init(&other, &tb_arena, 3u, 1u), RMK_OK);
        RMK_CHECK_INT(t, rmk_mesh2_import(&other, &tb_arena, sliver, 3u, one, 1u, NULL), RMK_OK);
        RMK_CHECK_INT(t, rmk_bsdf_boundary_edges(&other, &ne), RMK_OK);
        RMK_CHECK_INT(t, rmk_bsdf_build(&other_bsdf, &other, &tb_arena, 4u), RMK_OK);
        tb_refused(t, &other, hh, &other_bsdf, 0u, RMK_E_DEGENERATE);
        RMK_CHECK_INT(t, rmk_arena_rollback(&tb_arena, mark), RMK_OK);
    }
    /* And the intact input is accepted. */
    RMK_CHECK_INT(t, rmk_bgmesh_init(&tb_bg2, &tb_arena, &tb_mesh, tb_h, &tb_bsdf, 0u), RMK_OK);
}

static void test_a_small_arena_is_refused_at_every_size_and_nothing_taken(rmk_test *t)
{
    static uint64_t buf[1024];
    rmk_arena small;
    rmk_rng rng;
    size_t nb = 0u;
    size_t need;
    size_t least;
    size_t s;
    size_t k;
    size_t refused = 0u;
    size_t fewer = 0u;
    tb_square(4u, 0.1, 6u);
    if (!tb_load(t, fx_a.nv, fx_a.nt, NULL)) {
        return;
    }
    RMK_CHECK_INT(t, rmk_bsdf_boundary_edges(&tb_mesh, &nb), RMK_OK);
    need = RMK_BGMESH_BYTES(tb_mesh.nv, tb_mesh.nt, nb, RMK_BGMESH_DEFAULT_CELLS(tb_mesh.nt));
    least = RMK_BGMESH_BYTES(tb_mesh.nv, tb_mesh.nt, nb, 1u);
    if (!RMK_CHECK(t, need <= sizeof buf)) {
        return;
    }
    /* The reference answers, from the arena with room to spare. */
    RMK_CHECK_INT(t, rmk_bgmesh_init(&tb_bg, &tb_arena, &tb_mesh, tb_h, &tb_bsdf, 0u), RMK_OK);
    rmk_rng_seed(&rng, 3u);
    tb_mixed_points(&rng);
    for (k = 0u; k < 40u; k++) {
        tb_vals[k] = rmk_bgmesh_size(&tb_pts[2u * k], &tb_bg);
    }
    /* Size 0: an arena with everything handed out. */
    RMK_CHECK_INT(t, rmk_arena_init(&small, buf, 8u), RMK_OK);
    RMK_CHECK(t, rmk_arena_alloc(&small, 8u, 8u) != NULL);
    RMK_CHECK_INT(t, rmk_bgmesh_init(&tb_bg2, &small, &tb_mesh, tb_h, &tb_bsdf, 0u), RMK_E_NOMEM);
    RMK_CHECK_INT(t, rmk_arena_used(&small), 8u);
    for (s = 1u; s <= need; s++) {
        int st;
        uint32_t before = tb_struct_hash(&tb_bg2);
        RMK_CHECK_INT(t, rmk_arena_init(&small, buf, s), RMK_OK);
        st = rmk_bgmesh_init(&tb_bg2, &small, &tb_mesh, tb_h, &tb_bsdf, 0u);
        if (s < least) {
            refused++;
            RMK_CHECK_INT(t, st, RMK_E_NOMEM);
            RMK_CHECK_INT(t, rmk_arena_used(&small), 0u);
            RMK_CHECK_INT(t, rmk_arena_failures(&small), 0u);
            RMK_CHECK(t, tb_struct_hash(&tb_bg2) == before);
        } else {
            size_t cells;
            if (!RMK_CHECK_INT(t, st, RMK_OK)) {
                return;
            }
            cells = (size_t)tb_bg2.nx * tb_bg2.ny;
            fewer += cells < RMK_BGMESH_DEFAULT_CELLS(tb_mesh.nt) ? 1u : 0u;
            RMK_CHECK_INT(t, rmk_arena_used(&small), RMK_BGMESH_BYTES(tb_mesh.nv, tb_mesh.nt, nb,
                                                                       cells));
            RMK_CHECK(t, rmk_arena_used(&small) <= s);
            for (k = 0u; k < 40u; k++) { /* a smaller grid, the same answers */
                RMK_CHECK(t, tb_same(rmk_bgmesh_size(&tb_pts[2u * k], &tb_bg2), tb_vals[k]));
            }
        }
    }
    RMK_CHECK_INT(t, refused, least - 1u);
    RMK_CHECK(t, fewer > 0u);
}

/* The bars: bytes per old vertex with the grid that fits. */
static void test_bytes_per_old_vertex_follow_the_formula(rmk_test *t)
{
#if RMK_REAL_DOUBLE == 0 && RMK_INDEX_BITS == 16
    const size_t bar = 40u;
#elif RMK_REAL_DOUBLE == 1 && RMK_INDEX_BITS == 32
    const size_t bar = 72u;
#else
    const size_t bar = 0u; /* no bar for the mixed configurations */
#endif
    size_t nb = 0u;
    size_t cells;
    size_t used;
    size_t mark;
    size_t n;
    rmk_rng rng;
    rmk_bgmesh_hit hit;
    size_t k;
    uint32_t steps = 0u;
    tb_square(24u, 0.12, 13u);
    if (!tb_load(t, fx_a.nv, fx_a.nt, NULL)) {
        return;
    }
    RMK_CHECK_INT(t, rmk_bsdf_boundary_edges(&tb_mesh, &nb), RMK_OK);
    n = tb_mesh.nv;
    /* The default grid. */
    mark = rmk_arena_mark(&tb_arena);
    RMK_CHECK_INT(t, rmk_bgmesh_init(&tb_bg, &tb_arena, &tb_mesh, tb_h, &tb_bsdf, 0u), RMK_OK);
    used = rmk_arena_used(&tb_arena) - mark;
    RMK_CHECK_INT(t, used, RMK_BGMESH_BYTES(n, tb_mesh.nt, nb, (size_t)tb_bg.nx * tb_bg.ny));
    rmk_test_puts("  bytes per old vertex: default grid ");
    rmk_test_putd((double)used / (double)n, 2);
    RMK_CHECK_INT(t, rmk_arena_rollback(&tb_arena, mark), RMK_OK);
    /* The grid that keeps everything within the bar (or 40 B/vertex). */
    cells = rmk_bgmesh_cells_within(&tb_mesh, (bar != 0u ? bar : 40u) * n);
    if (bar != 0u) {
        RMK_CHECK(t, cells > 0u);
    }
    if (cells > 0u) {
        RMK_CHECK_INT(t, rmk_bgmesh_init(&tb_bg, &tb_arena, &tb_mesh, tb_h, &tb_bsdf, cells),
                      RMK_OK);
        used = rmk_arena_used(&tb_arena) - mark;
        RMK_CHECK_INT(t, used, RMK_BGMESH_BYTES(n, tb_mesh.nt, nb, (size_t)tb_bg.nx * tb_bg.ny));
        RMK_CHECK(t, (size_t)tb_bg.nx * tb_bg.ny <= cells);
        /* One more cell would not fit. */
        RMK_CHECK(t, RMK_BGMESH_BYTES(n, tb_mesh.nt, nb, cells + 1u) > (bar != 0u ? bar : 40u) * n);
        rmk_test_puts(", within the bar ");
        rmk_test_putd((double)used / (double)n, 2);
        rmk_test_puts(" (");
        rmk_test_putu((uint64_t)tb_bg.nx * tb_bg.ny);
        rmk_test_puts(" cells for ");
        rmk_test_putu(tb_mesh.nt);
        rmk_test_puts(" triangles)");
        if (bar != 0u) {
            RMK_CHECK(t, used <= bar * n);
        }
        rmk_rng_seed(&rng, 2u);
        for (k = 0u; k < 300u; k++) {
            rmk_real p[2];
            tb_random_point(&rng, 0.0, 1.0, p);
            RMK_CHECK_INT(t, rmk_bgmesh_locate(&tb_bg, p, &hit), RMK_OK);
            steps += hit.steps;
        }
        rmk_test_puts(", mean walk ");
        rmk_test_putd((double)steps / 300.0, 2);
        rmk_test_puts(" steps");
        RMK_CHECK_INT(t, rmk_arena_rollback(&tb_arena, mark), RMK_OK);
    }
    rmk_test_puts("\n");
}

static rmk_real tb_graded(const rmk_real *p)
{
    return RMK_R(0.05) + RMK_R(0.12) * p[0] * p[0];
}

static void test_a_remesh_against_the_background_follows_its_size(rmk_test *t)
{
    rmk_sdf sdf;
    rmk_remesh_params rp;
    rmk_remesh_report rr;
    rmk_mesh2_stats ms;
    size_t e;
    size_t ne = 0u;
    size_t calls = 0u;
    double sum = 0.0;
    double mean;
    int st;
    tb_square(10u, 0.12, 77u);
    if (!tb_load(t, 1400u, 2800u, tb_graded)) {
        return;
    }
    RMK_CHECK_INT(t, rmk_bsdf_sdf(&tb_bsdf, &sdf), RMK_OK);
    RMK_CHECK_INT(t, rmk_bsdf_flag_corners(&tb_mesh, RMK_R(0.5235987755982988), NULL), RMK_OK);
    /* The old mesh becomes the background, then is remeshed in place. */
    if (!RMK_CHECK_INT(t, rmk_bgmesh_init(&tb_bg, &tb_arena, &tb_mesh, NULL, &tb_bsdf, 0u),
                       RMK_OK)) {
        return;
    }
    RMK_CHECK_INT(t, rmk_remesh_defaults(&rp, &sdf), RMK_OK);
    RMK_CHECK_INT(t, rmk_bgmesh_size_fn(&tb_bg, &rp.size), RMK_OK);
    if (t->quick) {
        rp.max_iter = 60u;
    }
    if (!RMK_CHECK_INT(t, rmk_remesh_init(&tb_r, &tb_mesh, &tb_arena, &rp), RMK_OK)) {
        return;
    }
    do { /* the driver stops by itself (max_iter); the cap guards the test */
        st = rmk_remesh_step(&tb_r, 20000u, &rr);
        calls++;
        RMK_CHECK_INT(t, rmk_mesh2_check(&tb_mesh, NULL), RMK_OK);
    } while (st == RMK_E_BUDGET && calls < 100000u);
    RMK_CHECK_INT(t, st, RMK_OK);
    RMK_CHECK_INT(t, rmk_remesh_end(&tb_r), RMK_OK);
    RMK_CHECK_INT(t, rmk_mesh2_stats_compute(&tb_mesh, &ms), RMK_OK);
    ne = 0u;
    for (e = 0u; e < 3u * (size_t)tb_mesh.nt; e++) {
        rmk_real m[2];
        const rmk_real *a;
        const rmk_real *b;
        double dx;
        double dy;
        if (tb_mesh.tri[3u * (e / 3u)] == RMK_NONE ||
            (tb_mesh.adj[e] != RMK_NONE && (size_t)tb_mesh.adj[e] < e)) {
            continue;
        }
        a = &tb_mesh.xy[2u * (size_t)tb_mesh.tri[e]];
        b = &tb_mesh.xy[2u * (size_t)rmk_edge_dest(&tb_mesh, (rmk_index)e)];
        m[0] = RMK_R(0.5) * (a[0] + b[0]);
        m[1] = RMK_R(0.5) * (a[1] + b[1]);
        dx = (double)(b[0] - a[0]);
        dy = (double)(b[1] - a[1]);
        sum += (double)rmk_sqrt((rmk_real)(dx * dx + dy * dy)) /
               (double)rmk_bgmesh_size(m, &tb_bg);
        ne++;
    }
    mean = ne > 0u ? sum / (double)ne : 0.0;
    rmk_test_puts("  remesh against the background: ");
    rmk_test_puts(rmk_remesh_stop_str(rr.stop));
    rmk_test_puts(", iterations ");
    rmk_test_putu(rr.iterations);
    rmk_test_puts(", vertices ");
    rmk_test_putu(ms.vertices);
    rmk_test_puts(" (old 121), min q ");
    rmk_test_putd((double)ms.min_q, 4);
    rmk_test_puts(", mean q ");
    rmk_test_putd((double)ms.mean_q, 4);
    rmk_test_puts(", mean l/h ");
    rmk_test_putd(mean, 4);
    rmk_test_puts("\n");
    RMK_CHECK(t, rr.stop != RMK_REMESH_RUNNING);
    RMK_CHECK(t, !rr.capacity_full);
    RMK_CHECK_INT(t, ms.inverted + ms.degenerate, 0);
    RMK_CHECK(t, ms.vertices > 121u); /* the field asks for more nodes than the old mesh had */
    RMK_CHECK(t, mean >= 0.85 && mean <= 1.15);
    RMK_CHECK(t, ms.min_q >= RMK_R(0.5));
}

/* The half-edge a -> b of tb_mesh's live triangles, or RMK_NONE. */
static rmk_index tb_half_edge(rmk_index a, rmk_index b)
{
    rmk_index e;
    for (e = 0u; e < 3u * (rmk_index)tb_mesh.nt; e++) {
        if (rmk_mesh2_triangle_live(&tb_mesh, rmk_edge_tri(e)) && tb_mesh.tri[e] == a &&
            rmk_edge_dest(&tb_mesh, e) == b) {
            return e;
        }
    }
    return RMK_NONE;
}

/* A linear field > 0 on the three triangles below. */
static rmk_real tb_positive(const rmk_real *p)
{
    return RMK_R(4.0) + p[0] + p[1];
}

/* The walk's step cap (nt steps). Three triangles in a row, T1 = (a, b, c)
 * (the only seed: one grid cell), T2 = (b, a, d), T3 = (b, d, x), and p =
 * T3's centroid; the background's adjacency is then broken so that T2's
 * edge d -> b leads back into T1 and T1's edge b -> c into T2: the line
 * from T1's centroid to p never reaches p, the walk turns between T1 and
 * T2 until its nt steps are spent, and the exact fallback (every triangle
 * tested) finds T3. The answer is the intact background's, bit for bit;
 * the intact one walks there in 2 steps without the fallback. */
static void test_a_walk_that_turns_in_a_circle_stops_at_nt_steps(rmk_test *t)
{
    static const double pts[5][2] = { { -1.0, 0.0 }, { 1.0, -1.0 }, { 1.0, 1.0 }, { 2.0, -0.5 },
                                      { 3.0, 1.0 } }; /* c a b d x */
    static const rmk_index tris[9] = { 1u, 2u, 0u, 2u, 1u, 3u, 2u, 3u, 4u };
    rmk_bgmesh_hit hit;
    rmk_bgmesh_hit ref;
    rmk_real p[2] = { RMK_R(2.0), RMK_R(0.5) };
    rmk_index db;
    rmk_index ab;
    rmk_index bc;
    rmk_index ba;
    size_t k;
    fx_a.nv = 5u;
    fx_a.nt = 3u;
    for (k = 0u; k < 5u; k++) {
        fx_a.xy[2u * k] = (rmk_real)pts[k][0];
        fx_a.xy[2u * k + 1u] = (rmk_real)pts[k][1];
    }
    for (k = 0u; k < 9u; k++) {
        fx_a.tri[k] = tris[k];
    }
    if (!tb_load(t, fx_a.nv, fx_a.nt, tb_positive) ||
        !RMK_CHECK_INT(t, rmk_bgmesh_init(&tb_bg, &tb_arena, &tb_mesh, tb_h, &tb_bsdf, 1u),
                       RMK_OK) ||
        !RMK_CHECK_INT(t, rmk_bgmesh_init(&tb_bg2, &tb_arena, &tb_mesh, tb_h, &tb_bsdf, 1u),
                       RMK_OK)) {
        return;
    }
    db = tb_half_edge(3u, 2u);
    ab = tb_half_edge(1u, 2u);
    bc = tb_half_edge(2u, 0u);
    ba = tb_half_edge(2u, 1u);
    if (!RMK_CHECK(t, db != RMK_NONE && ab != RMK_NONE && bc != RMK_NONE && ba != RMK_NONE) ||
        !RMK_CHECK(t, tb_bg.nx * tb_bg.ny == 1u && tb_bg.seed[0] == rmk_edge_tri(ab))) {
        return;
    }
    RMK_CHECK_INT(t, rmk_bgmesh_locate(&tb_bg2, p, &ref), RMK_OK);
    RMK_CHECK_INT(t, ref.steps, 2);
    RMK_CHECK_INT(t, ref.scanned, 0);
    RMK_CHECK(t, tb_contains(&tb_mesh, ref.triangle, p));
    tb_bg.adj[db] = ab;
    tb_bg.adj[bc] = ba;
    if (!RMK_CHECK_INT(t, rmk_bgmesh_locate(&tb_bg, p, &hit), RMK_OK)) {
        return;
    }
    RMK_CHECK_INT(t, hit.steps, tb_bg.nt);
    RMK_CHECK_INT(t, hit.walks, 1);
    RMK_CHECK_INT(t, hit.boundary, 0);
    RMK_CHECK_INT(t, hit.scanned, 3);
    RMK_CHECK_INT(t, hit.triangle, ref.triangle);
    RMK_CHECK_INT(t, hit.how, ref.how);
    RMK_CHECK(t, tb_same(hit.h, ref.h));
    RMK_CHECK(t, tb_same(rmk_bgmesh_size(p, &tb_bg), ref.h));
}

void suite_bgmesh(rmk_test *t)
{
    RMK_TEST_RUN(t, test_a_linear_field_is_reproduced_inside_the_containing_triangle);
    RMK_TEST_RUN(t, test_corners_and_edges_give_the_same_bits_from_every_triangle);
    RMK_TEST_RUN(t, test_points_outside_are_clamped_onto_the_nearest_boundary_edge);
    RMK_TEST_RUN(t, test_a_hole_is_walked_around_and_its_inside_is_clamped);
    RMK_TEST_RUN(t, test_results_depend_neither_on_query_order_nor_on_the_grid);
    RMK_TEST_RUN(t, test_bad_input_is_refused_with_its_status_and_takes_nothing);
    RMK_TEST_RUN(t, test_a_small_arena_is_refused_at_every_size_and_nothing_taken);
    RMK_TEST_RUN(t, test_bytes_per_old_vertex_follow_the_formula);
    RMK_TEST_RUN(t, test_a_remesh_against_the_background_follows_its_size);
    RMK_TEST_RUN(t, test_a_walk_that_turns_in_a_circle_stops_at_nt_steps);
}
