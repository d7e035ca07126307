/*
 * test_bounds.c - every capped loop of the kernel driven to its cap
 * (docs/bounds.md lists which test drives which cap; the caps other suites
 * already reach are named there). At the cap a call must return a clean
 * status and leave a valid mesh: refusals change nothing, a result at an
 * iteration cap is the last iterate and says so in its report.
 */
#include "fixtures.h"
#include "rmk_math.h"

static rmk_arena tb_a;
static rmk_mesh2 tb_m;

/* The half-edge a -> b of tb_m, or RMK_NONE. */
static rmk_index tb_half_edge(rmk_index a, rmk_index b)
{
    rmk_index e;
    for (e = 0u; e < 3u * (rmk_index)tb_m.nt; e++) {
        if (rmk_mesh2_triangle_live(&tb_m, rmk_edge_tri(e)) && tb_m.tri[e] == a &&
            rmk_edge_dest(&tb_m, e) == b) {
            return e;
        }
    }
    return RMK_NONE;
}

static void tb_sizes(rmk_real h)
{
    size_t v;
    for (v = 0u; v < (size_t)tb_m.nv; v++) {
        tb_m.h[v] = h;
    }
}

static rmk_geom_node tb_nodes[1];
static rmk_geom tb_g;

/* The square [0, n]^2 as a geometry. */
static int tb_square(unsigned n, rmk_sdf *sdf)
{
    rmk_real side = (rmk_real)n;
    int st = rmk_geom_init(&tb_g, tb_nodes, 1u);
    if (st == RMK_OK) st = rmk_geom_add_box(&tb_g, RMK_R(0.0), RMK_R(0.0), side, side);
    if (st == RMK_OK) st = rmk_geom_finish(&tb_g, NULL);
    if (st == RMK_OK) st = rmk_geom_sdf(&tb_g, sdf);
    return st;
}

static int tb_disc(rmk_sdf *sdf)
{
    int st = rmk_geom_init(&tb_g, tb_nodes, 1u);
    if (st == RMK_OK) st = rmk_geom_add_circle(&tb_g, RMK_R(0.0), RMK_R(0.0), RMK_R(1.0));
    if (st == RMK_OK) st = rmk_geom_finish(&tb_g, NULL);
    if (st == RMK_OK) st = rmk_geom_sdf(&tb_g, sdf);
    return st;
}

/* A wheel: hub 0 at (hx, hy), rim vertices 1 .. 4k on the boundary of the
 * square [-1, 1]^2, k per side, counter-clockwise from (1, -1); triangle
 * (0, i, i + 1) for each rim vertex i, listed in reverse order when
 * `reversed` (then every spoke but one is named by its half-edge leaving
 * the hub). The hub has degree 4k. */
static void tb_wheel(fx_arrays *a, unsigned k, rmk_real hx, rmk_real hy, int reversed)
{
    unsigned n = 4u * k;
    unsigned i;
    a->nv = n + 1u;
    a->nt = n;
    a->xy[0] = hx;
    a->xy[1] = hy;
    for (i = 0u; i < n; i++) {
        rmk_real s = (rmk_real)(i % k) * RMK_R(2.0) / (rmk_real)k - RMK_R(1.0);
        rmk_real *p = &a->xy[2u * (i + 1u)];
        size_t tix = reversed ? (size_t)(n - 1u - i) : (size_t)i;
        switch (i / k) {
        case 0u: p[0] = RMK_R(1.0); p[1] = s; break;
        case 1u: p[0] = -s; p[1] = RMK_R(1.0); break;
        case 2u: p[0] = RMK_R(-1.0); p[1] = -s; break;
        default: p[0] = s; p[1] = RMK_R(-1.0); break;
        }
        a->tri[3u * tix] = 0u;
        a->tri[3u * tix + 1u] = (rmk_index)(i + 1u);
        a->tri[3u * tix + 2u] = (rmk_index)((i + 1u) % n + 1u);
    }
}

/* Two wheels of 4k rim vertices: the one above (hub 0 at the origin) and
 * its mirror image below y = -1 (hub 4k + 1 at (0, -2)), sharing the k + 1
 * rim vertices on y = -1. Both hubs have degree 4k. */
static void tb_two_wheels(fx_arrays *a, unsigned k)
{
    static rmk_index map[FX_MAX_V];
    unsigned n = 4u * k;
    size_t nv;
    size_t t;
    size_t v;
    tb_wheel(a, k, RMK_R(0.0), RMK_R(0.0), 0);
    nv = a->nv;
    map[0] = (rmk_index)nv; /* the lower hub */
    a->xy[2u * nv] = RMK_R(0.0);
    a->xy[2u * nv + 1u] = RMK_R(-2.0);
    nv++;
    for (v = 1u; v <= n; v++) {
        if (a->xy[2u * v + 1u] == RMK_R(-1.0)) {
            map[v] = (rmk_index)v; /* on the shared side */
        } else {
            map[v] = (rmk_index)nv;
            a->xy[2u * nv] = a->xy[2u * v];
            a->xy[2u * nv + 1u] = RMK_R(-2.0) - a->xy[2u * v + 1u];
            nv++;
        }
    }
    for (t = 0u; t < n; t++) { /* the mirror turns clockwise: swap two corners */
        a->tri[3u * (n + t)] = map[a->tri[3u * t]];
        a->tri[3u * (n + t) + 1u] = map[a->tri[3u * t + 2u]];
        a->tri[3u * (n + t) + 2u] = map[a->tri[3u * t + 1u]];
    }
    a->nv = nv;
    a->nt = 2u * n;
}

/* ------------------------------------------- RMK_OPS_MAX_DEGREE fan walks */

/* Flip of an edge whose two opposite vertices both have degree 80: the
 * flip cannot tell within RMK_OPS_MAX_DEGREE steps whether the new edge
 * exists, and refuses (the collapse cap: test_ops.c). */
static void test_flip_between_two_hubs_above_the_degree_cap_is_refused(rmk_test *t)
{
    unsigned k = 20u;
    rmk_index e;
    rmk_op_why why = RMK_WHY_NONE;
    uint32_t h;
    tb_two_wheels(&fx_a, k);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_a, &tb_m, &fx_a, fx_a.nv + 4u, fx_a.nt + 8u), RMK_OK)) {
        return;
    }
    RMK_CHECK(t, 4u * k > RMK_OPS_MAX_DEGREE);
    /* a shared rim edge: the upper hub on one side, the lower on the other */
    e = tb_half_edge((rmk_index)(3u * k + 6u), (rmk_index)(3u * k + 7u));
    if (!RMK_CHECK(t, e != RMK_NONE && tb_m.adj[e] != RMK_NONE)) {
        return;
    }
    RMK_CHECK_INT(t, tb_m.tri[rmk_edge_prev(e)], 0);
    RMK_CHECK_INT(t, tb_m.tri[rmk_edge_prev(tb_m.adj[e])], 4u * k + 1u);
    h = fx_mesh_hash(&tb_m);
    RMK_CHECK_INT(t, rmk_mesh2_flip(&tb_m, e, &why), RMK_E_REFUSED);
    RMK_CHECK_INT(t, why, RMK_WHY_DEGREE);
    RMK_CHECK(t, fx_mesh_hash(&tb_m) == h);
    RMK_CHECK_INT(t, rmk_mesh2_check(&tb_m, NULL), RMK_OK);
}

/* The quality-guarded move leaves a vertex of degree above the cap alone;
 * the same hub off-centre with 40 triangles is moved. */
static void test_vertex_opt_leaves_a_fan_above_the_cap_alone(rmk_test *t)
{
    unsigned k;
    for (k = 10u; k <= 20u; k += 10u) {
        bool moved = true;
        uint32_t h;
        tb_wheel(&fx_a, k, RMK_R(0.3), RMK_R(0.2), 0);
        if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_a, &tb_m, &fx_a, fx_a.nv, fx_a.nt), RMK_OK)) {
            return;
        }
        tb_sizes(RMK_R(1.0));
        h = fx_mesh_hash(&tb_m);
        RMK_CHECK_INT(t, rmk_smooth_vertex_opt(&tb_m, NULL, 0u, &moved), RMK_OK);
        RMK_CHECK_INT(t, rmk_mesh2_check(&tb_m, NULL), RMK_OK);
        if (4u * k > RMK_OPS_MAX_DEGREE) {
            RMK_CHECK(t, !moved);
            RMK_CHECK(t, fx_mesh_hash(&tb_m) == h);
        } else {
            RMK_CHECK(t, moved); /* the control: below the cap it does move */
        }
    }
}

/* Density control on a hub of degree 80 whose rim is fixed and whose
 * spokes are all short: a spoke found within RMK_OPS_MAX_DEGREE steps of
 * the hub's fan is refused by the collapse's degree cap, one beyond the
 * reach of the edge search counts as stale. Nothing changes. */
static void test_density_pass_around_a_hub_above_the_cap_changes_nothing(rmk_test *t)
{
    rmk_density_options opt;
    rmk_density_report rep;
    uint32_t h;
    size_t v;
    tb_wheel(&fx_a, 20u, RMK_R(0.0), RMK_R(0.0), 1);
    /* room for every edge in the candidate list (its length is max_triangles) */
    if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_a, &tb_m, &fx_a, fx_a.nv + 8u, 3u * fx_a.nt), RMK_OK)) {
        return;
    }
    tb_sizes(RMK_R(4.0)); /* beta h above every edge, alpha h too: collapses only */
    for (v = 1u; v < (size_t)tb_m.nv; v++) {
        tb_m.vflag[v] |= RMK_VF_FIXED;
    }
    h = fx_mesh_hash(&tb_m);
    (void)rmk_density_defaults(&opt);
    RMK_CHECK_INT(t, rmk_density_pass(&tb_m, &tb_a, &opt, &rep), RMK_OK);
    RMK_CHECK_INT(t, rep.collapses + rep.splits, 0);
    RMK_CHECK_INT(t, rep.dropped, 0);
    RMK_CHECK(t, rep.why[RMK_WHY_DEGREE] > 0u);
    RMK_CHECK(t, rep.stale > 0u);
    RMK_CHECK(t, fx_mesh_hash(&tb_m) == h);
    RMK_CHECK_INT(t, rmk_mesh2_check(&tb_m, NULL), RMK_OK);
}

/* -------------------------------------------------- fan walks of nt steps */

/* A boundary fan that turns in a circle (one adjacency entry pointing back
 * at its own half-edge): the corner search stops after nt steps with
 * RMK_E_INVALID and flags nothing. */
static void test_corner_search_stops_on_a_fan_that_never_ends(rmk_test *t)
{
    rmk_index e;
    rmk_index p;
    rmk_index keep;
    uint32_t h;
    size_t n = 99u;
    fx_grid(&fx_a, 3u, 3u);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_a, &tb_m, &fx_a, fx_a.nv, fx_a.nt), RMK_OK)) {
        return;
    }
    e = tb_m.vtri[1]; /* vertex 1: on the bottom side, not a corner */
    if (!RMK_CHECK(t, e != RMK_NONE && tb_m.adj[e] == RMK_NONE)) {
        return;
    }
    p = rmk_edge_prev(e);
    keep = tb_m.adj[p];
    tb_m.adj[p] = e; /* turning counter-clockwise from e gives e again */
    RMK_CHECK_INT(t, rmk_edge_turn_ccw(&tb_m, e), e);
    h = fx_mesh_hash(&tb_m);
    RMK_CHECK_INT(t, rmk_bsdf_flag_corners(&tb_m, RMK_R(0.5), &n), RMK_E_INVALID);
    RMK_CHECK(t, fx_mesh_hash(&tb_m) == h);
    RMK_CHECK_INT(t, n, 99);
    tb_m.adj[p] = keep;
    RMK_CHECK_INT(t, rmk_bsdf_flag_corners(&tb_m, RMK_R(0.5), &n), RMK_OK);
}

/* Two flat triangles far apart: the boundary is short against its box, so
 * the grid's cell size grows 64 times without fitting 4 cells and the
 * grid falls back to one cell; every query is still exact (the brute-force
 * minimum over all segments). The same triangles closer get a real grid. */
static void test_boundary_sdf_grid_falls_back_to_one_cell_at_its_growth_cap(rmk_test *t)
{
    static rmk_bsdf b;
    rmk_real far_x;
    unsigned pass;
    for (pass = 0u; pass < 2u; pass++) {
        static const rmk_real probe[3][2] = {
            { RMK_R(0.25), RMK_R(0.5) }, { RMK_R(500.0), RMK_R(-2.0) }, { RMK_R(3e7), RMK_R(1.0) }
        };
        rmk_bsdf_hit hit;
        unsigned k;
        far_x = pass == 0u ? RMK_R(1e8) : RMK_R(1e3);
        fx_a.nv = 6u;
        fx_a.nt = 2u;
        fx_a.xy[0] = RMK_R(0.0);  fx_a.xy[1] = RMK_R(0.0);
        fx_a.xy[2] = RMK_R(1.0);  fx_a.xy[3] = RMK_R(0.0);
        fx_a.xy[4] = RMK_R(0.0);  fx_a.xy[5] = RMK_R(1e-6);
        fx_a.xy[6] = far_x;       fx_a.xy[7] = RMK_R(0.0);
        fx_a.xy[8] = far_x + RMK_R(8.0); fx_a.xy[9] = RMK_R(0.0);
        fx_a.xy[10] = far_x;      fx_a.xy[11] = RMK_R(1e-6);
        for (k = 0u; k < 6u; k++) {
            fx_a.tri[k] = (rmk_index)k;
        }
        if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_a, &tb_m, &fx_a, fx_a.nv, fx_a.nt), RMK_OK) ||
            !RMK_CHECK_INT(t, rmk_bsdf_build(&b, &tb_m, &tb_a, 4u), RMK_OK)) {
            return;
        }
        if (pass == 0u) {
            RMK_CHECK(t, b.nx == 1u && b.ny == 1u);
        } else {
            RMK_CHECK(t, b.nx > 1u); /* the control: the growth fits a grid */
        }
        for (k = 0u; k < 3u; k++) {
            rmk_real best = RMK_REAL_MAX;
            rmk_index e;
            for (e = 0u; e < 6u; e++) {
                const rmk_real *a = &tb_m.xy[2u * (size_t)tb_m.tri[e]];
                const rmk_real *c = &tb_m.xy[2u * (size_t)rmk_edge_dest(&tb_m, e)];
                best = rmk_min(best, rmk_geom_seg_dist2(probe[k], a, c, NULL));
            }
            if (RMK_CHECK_INT(t, rmk_bsdf_query(&b, probe[k], &hit), RMK_OK)) {
                RMK_CHECK(t, rmk_abs(hit.phi) == rmk_sqrt(best));
            }
        }
    }
}

/* Free lists that loop: the checker's walk stops after dead + 1 steps. */
static void test_checker_stops_on_free_lists_that_loop(rmk_test *t)
{
    rmk_mesh2_check_report r;
    rmk_index x;
    fx_grid(&fx_a, 3u, 3u);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_a, &tb_m, &fx_a, fx_a.nv + 2u, fx_a.nt + 2u), RMK_OK)) {
        return;
    }
    /* A dead vertex slot whose link names itself. */
    x = tb_m.nv;
    tb_m.vflag[x] = RMK_VF_DELETED;
    tb_m.vtri[x] = x;
    tb_m.nv++;
    tb_m.free_vertex = x;
    RMK_CHECK_INT(t, rmk_mesh2_check(&tb_m, &r), RMK_E_INVALID);
    RMK_CHECK_INT(t, r.fault, RMK_MF_FREE_LIST);
    tb_m.vtri[x] = RMK_NONE;
    RMK_CHECK_INT(t, rmk_mesh2_check(&tb_m, NULL), RMK_OK);
    /* A dead triangle slot whose link names itself. */
    x = tb_m.nt;
    tb_m.tri[3u * x] = RMK_NONE;
    tb_m.adj[3u * x] = x;
    tb_m.nt++;
    tb_m.free_triangle = x;
    RMK_CHECK_INT(t, rmk_mesh2_check(&tb_m, &r), RMK_E_INVALID);
    RMK_CHECK_INT(t, r.fault, RMK_MF_FREE_LIST);
    tb_m.adj[3u * x] = RMK_NONE;
    RMK_CHECK_INT(t, rmk_mesh2_check(&tb_m, NULL), RMK_OK);
}

/* ------------------------------------------------------- Newton step caps */

/* phi = sign(x - c) sqrt|x - c|: Newton's step lands at the mirror image
 * x - c -> c - x, so |phi| never shrinks and every projection runs to its
 * step cap. */
static rmk_real tb_phi_mirror(const rmk_real p[2], void *ctx)
{
    rmk_real d = p[0] - *(const rmk_real *)ctx;
    rmk_real r = rmk_sqrt(rmk_abs(d));
    return d < RMK_R(0.0) ? -r : r;
}

static void test_projection_that_never_converges_stops_at_max_iter(rmk_test *t)
{
    static rmk_real c = RMK_R(1.5);
    rmk_sdf sdf;
    rmk_project_params prm;
    rmk_project_result res;
    rmk_project_mesh_report rep;
    rmk_real p[2] = { RMK_R(1.0), RMK_R(0.25) };
    rmk_real q[2];
    unsigned it;
    sdf.phi = tb_phi_mirror;
    sdf.ctx = &c;
    prm.h = RMK_R(1.0);
    prm.tol = RMK_R(1e-3);
    for (it = 1u; it <= RMK_PROJECT_MAX_ITER; it += RMK_PROJECT_MAX_ITER - 1u) {
        prm.max_iter = it;
        if (!RMK_CHECK_INT(t, rmk_project_point(&sdf, p, &prm, q, &res), RMK_OK)) {
            return;
        }
        RMK_CHECK_INT(t, res.steps, it);
        RMK_CHECK(t, !res.converged);
        RMK_CHECK_INT(t, res.evaluations, 1u + RMK_PROJECT_PHI_PER_STEP * it);
        RMK_CHECK(t, rmk_isfinite(q[0]) && rmk_isfinite(q[1]));
        RMK_CHECK(t, rmk_abs(res.phi) > prm.tol);
        RMK_CHECK(t, q[1] == p[1]); /* phi does not depend on y */
    }
    /* A whole mesh: with an even step count every vertex comes back near
     * where it was, so nothing inverts; all moved vertices are unconverged. */
    fx_grid(&fx_a, 3u, 3u);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_a, &tb_m, &fx_a, fx_a.nv, fx_a.nt), RMK_OK)) {
        return;
    }
    prm.max_iter = RMK_PROJECT_MAX_ITER;
    RMK_CHECK_INT(t, RMK_PROJECT_MAX_ITER % 2u, 0);
    RMK_CHECK_INT(t, rmk_project_mesh(&tb_m, &sdf, &prm, &tb_a, &rep), RMK_OK);
    RMK_CHECK(t, rep.boundary_moved + rep.interior_moved > 0u);
    RMK_CHECK_INT(t, rep.not_converged, rep.boundary_moved + rep.interior_moved);
    RMK_CHECK_INT(t, rmk_mesh2_check(&tb_m, NULL), RMK_OK);
}

/* A boundary split whose projection cannot converge: the new vertex is
 * the last of RMK_SPLIT_PROJECT_STEPS iterates, the mesh stays valid. */
static void test_split_projection_stops_at_its_step_cap(rmk_test *t)
{
    static rmk_real c = RMK_R(1.55);
    rmk_sdf sdf;
    rmk_index e;
    rmk_index mv = RMK_NONE;
    sdf.phi = tb_phi_mirror;
    sdf.ctx = &c;
    fx_grid(&fx_a, 3u, 3u);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_a, &tb_m, &fx_a, fx_a.nv + 2u, fx_a.nt + 2u), RMK_OK)) {
        return;
    }
    e = tb_half_edge(1u, 2u); /* (1, 0) -> (2, 0): midpoint x = 1.5, phi != 0 */
    if (!RMK_CHECK(t, e != RMK_NONE && tb_m.adj[e] == RMK_NONE)) {
        return;
    }
    RMK_CHECK_INT(t, rmk_mesh2_split(&tb_m, e, &sdf, &mv, NULL), RMK_OK);
    if (!RMK_CHECK(t, mv != RMK_NONE)) {
        return;
    }
    RMK_CHECK(t, tb_m.xy[2u * (size_t)mv + 1u] == RMK_R(0.0));
    /* an odd number of mirror steps: on the far side of c, inside the edge */
    RMK_CHECK(t, tb_m.xy[2u * (size_t)mv] > c && tb_m.xy[2u * (size_t)mv] < RMK_R(2.0));
    RMK_CHECK(t, rmk_abs(tb_phi_mirror(&tb_m.xy[2u * (size_t)mv], &c)) > RMK_R(0.0));
    RMK_CHECK_INT(t, rmk_mesh2_check(&tb_m, NULL), RMK_OK);
}

/* ------------------------------------------------------ iteration caps */

/* The tol search for a target with clamps active, cut to one pass:
 * RMK_SIZE_TARGET_ITER, sizes within the change limits. */
static void test_size_from_error_stops_at_max_iter(rmk_test *t)
{
    static rmk_real eta[FX_MAX_T];
    static rmk_real h_tri[FX_MAX_T];
    rmk_size_error_params p;
    rmk_size_error_report rep;
    size_t tt;
    fx_grid(&fx_a, 6u, 6u);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_a, &tb_m, &fx_a, fx_a.nv, fx_a.nt), RMK_OK)) {
        return;
    }
    for (tt = 0u; tt < (size_t)tb_m.nt; tt++) {
        eta[tt] = RMK_R(1e-3) * (rmk_real)(1u + (tt * 37u) % 50u);
    }
    (void)rmk_size_error_params_default(&p);
    p.max_grow = RMK_R(2.0);
    p.max_shrink = RMK_R(2.0);
    /* The target: the total predicted for a given tol inside the clamp range. */
    p.tol = RMK_R(1e-2);
    if (!RMK_CHECK_INT(t, rmk_size_from_error(&tb_m, eta, NULL, &p, NULL, NULL, &rep), RMK_OK)) {
        return;
    }
    RMK_CHECK(t, rep.clamped_low + rep.clamped_high > 0u);
    RMK_CHECK(t, rep.clamped_low + rep.clamped_high < rep.triangles);
    p.target = rep.predicted;
    p.tol = RMK_R(0.0);
    RMK_CHECK_INT(t, rmk_size_from_error(&tb_m, eta, NULL, &p, NULL, NULL, &rep), RMK_OK);
    RMK_CHECK_INT(t, rep.result, RMK_SIZE_TARGET_MET);
    RMK_CHECK(t, rep.iterations > 1u);
    p.max_iter = 1u;
    if (!RMK_CHECK_INT(t, rmk_size_from_error(&tb_m, eta, NULL, &p, h_tri, NULL, &rep), RMK_OK)) {
        return;
    }
    RMK_CHECK_INT(t, rep.result, RMK_SIZE_TARGET_ITER);
    RMK_CHECK_INT(t, rep.iterations, 1);
    RMK_CHECK(t, rmk_isfinite(rep.tol) && rep.tol > RMK_R(0.0));
    for (tt = 0u; tt < (size_t)tb_m.nt; tt++) {
        /* h_old is the equilateral size of the area 1/2: within [h/2, 2h] */
        RMK_CHECK(t, rmk_isfinite(h_tri[tt]) && h_tri[tt] > RMK_R(0.0));
        RMK_CHECK(t, h_tri[tt] == rep.h_min || h_tri[tt] > rep.h_min);
        RMK_CHECK(t, h_tri[tt] == rep.h_max || h_tri[tt] < rep.h_max);
    }
    RMK_CHECK(t, rep.h_max <= RMK_R(4.0) * rep.h_min);
}

/* Springs with no halving allowed: a move that would invert is held, not
 * shortened; the mesh stays valid. */
static void test_springs_without_halvings_hold_the_moves_that_invert(rmk_test *t)
{
    rmk_sdf sdf;
    rmk_smooth_params prm;
    rmk_rng rng;
    size_t held = 0u;
    unsigned it;
    unsigned n = 8u;
    rmk_rng_seed(&rng, 5u);
    fx_grid(&fx_a, n, n);
    fx_jitter(&fx_a, n, n, &rng, 0.14);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_a, &tb_m, &fx_a, fx_a.nv, fx_a.nt), RMK_OK)) {
        return;
    }
    tb_sizes(RMK_R(1.0));
    if (!RMK_CHECK_INT(t, tb_square(n, &sdf), RMK_OK)) {
        return;
    }
    (void)rmk_smooth_defaults(&prm);
    prm.halvings = 0u;
    prm.dt = RMK_R(1.0);
    prm.fscale = RMK_R(2.0);
    prm.sdf = &sdf;
    for (it = 0u; it < 10u; it++) {
        rmk_smooth_report rep;
        rmk_mesh2_stats stats;
        if (!RMK_CHECK_INT(t, rmk_smooth_iteration(&tb_m, &tb_a, &prm, &rep), RMK_OK)) {
            return;
        }
        RMK_CHECK_INT(t, rep.shortened, 0);
        held += rep.held;
        RMK_CHECK_INT(t, rmk_mesh2_check(&tb_m, NULL), RMK_OK);
        (void)rmk_mesh2_stats_compute(&tb_m, &stats);
        RMK_CHECK_INT(t, stats.inverted + stats.degenerate, 0);
    }
    RMK_CHECK(t, held > 0u);
}

/* Edges 2^20 times longer than their size saturate the split bins (all
 * in the last one); the pass still splits each of them and leaves a valid
 * mesh. */
static void test_density_bins_saturate_on_a_huge_edge(rmk_test *t)
{
    rmk_density_options opt;
    rmk_density_report rep;
    int st;
    fx_grid(&fx_a, 2u, 2u);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_a, &tb_m, &fx_a, fx_a.nv + 24u, fx_a.nt + 48u),
                       RMK_OK)) {
        return;
    }
    tb_sizes(RMK_R(1.0) / RMK_R(1048576.0)); /* 2^-20 */
    (void)rmk_density_defaults(&opt);
    {
        /* (alpha h)^2 2^(BINS - 1) is still below 1, the shortest squared
         * edge: every edge is in the last bin */
        rmk_real s = opt.alpha * tb_m.h[0] * opt.alpha * tb_m.h[0];
        unsigned k;
        for (k = 1u; k < RMK_DENSITY_BINS; k++) {
            s *= RMK_R(2.0);
        }
        RMK_CHECK(t, s < RMK_R(1.0));
    }
    st = rmk_density_pass(&tb_m, &tb_a, &opt, &rep);
    RMK_CHECK_INT(t, st, RMK_OK);
    RMK_CHECK(t, rep.splits > 0u);
    RMK_CHECK_INT(t, rep.splits, rep.split_candidates); /* a midpoint split never inverts */
    RMK_CHECK(t, !rep.capacity_full);
    RMK_CHECK_INT(t, rmk_mesh2_check(&tb_m, NULL), RMK_OK);
}

/* ------------------------------------- the springs' projection step cap */

/* The mirror phi of tb_phi_mirror with a call counter and the last point
 * and value it gave. */
typedef struct tb_counted {
    rmk_real c;
    unsigned calls;
    rmk_real last[2];
    rmk_real last_phi;
} tb_counted;

static rmk_real tb_phi_counted(const rmk_real p[2], void *ctx)
{
    tb_counted *k = (tb_counted *)ctx;
    rmk_real d = tb_phi_mirror(p, &k->c);
    k->calls++;
    k->last[0] = p[0];
    k->last[1] = p[1];
    k->last_phi = d;
    return d;
}

/* One spring iteration in which only boundary vertex 1 of a 2 x 2 grid may
 * move, against a phi whose Newton step never converges: with forward
 * differences (project_forward) and with central ones (rmk_project_point)
 * the projection runs all project_steps steps (1 + 3 resp. 1 + 5 phi calls
 * per step count, the documented worst case), its last iterate is the
 * candidate (the vertex ends there, at a halved step towards it, or stays),
 * the projection counts as done, not failed, and the mesh stays valid. */
static void test_spring_projection_stops_at_its_step_cap(rmk_test *t)
{
    static tb_counted k;
    rmk_sdf sdf;
    unsigned diff;
    sdf.phi = tb_phi_counted;
    sdf.ctx = &k;
    for (diff = 0u; diff < 2u; diff++) {
        unsigned steps;
        for (steps = 1u; steps <= RMK_PROJECT_MAX_ITER; steps += RMK_PROJECT_MAX_ITER - 1u) {
            rmk_smooth_params prm;
            rmk_smooth_report rep;
            rmk_mesh2_stats stats;
            rmk_real p[2];
            rmk_real dx;
            rmk_real dy;
            unsigned per_step = diff == 0u ? RMK_PROJECT_PHI_PER_STEP : 3u;
            unsigned j;
            bool on_path = false;
            size_t v;
            fx_grid(&fx_a, 2u, 2u);
            if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_a, &tb_m, &fx_a, fx_a.nv, fx_a.nt), RMK_OK)) {
                return;
            }
            tb_sizes(RMK_R(1.0));
            for (v = 0u; v < (size_t)tb_m.nv; v++) {
                if (v != 1u) {
                    tb_m.vflag[v] |= RMK_VF_FIXED;
                }
            }
            RMK_CHECK(t, (tb_m.vflag[1] & RMK_VF_BOUNDARY) != 0u);
            p[0] = tb_m.xy[2];
            p[1] = tb_m.xy[3];
            k.c = RMK_R(1.25);
            k.calls = 0u;
            (void)rmk_smooth_defaults(&prm);
            prm.sdf = &sdf;
            prm.project_steps = steps;
            prm.project_diff = diff == 0u ? RMK_SMOOTH_DIFF_CENTRAL : RMK_SMOOTH_DIFF_FORWARD;
            if (!RMK_CHECK_INT(t, rmk_smooth_iteration(&tb_m, &tb_a, &prm, &rep), RMK_OK)) {
                return;
            }
            RMK_CHECK_INT(t, k.calls, 1u + per_step * steps);
            RMK_CHECK(t, rmk_abs(k.last_phi) > RMK_R(0.1)); /* far from converged */
            RMK_CHECK_INT(t, rep.projected, 1);
            RMK_CHECK_INT(t, rep.project_failed, 0);
            RMK_CHECK_INT(t, rep.moved + rep.held, 1);
            /* where the vertex ended: p + (last - p) / 2^j, j <= halvings, or p */
            dx = k.last[0] - p[0];
            dy = k.last[1] - p[1];
            for (j = 0u; j <= prm.halvings; j++) {
                if (tb_m.xy[2] == p[0] + dx && tb_m.xy[3] == p[1] + dy) {
                    on_path = true;
                }
                dx *= RMK_R(0.5);
                dy *= RMK_R(0.5);
            }
            if (rep.held == 1u) {
                RMK_CHECK(t, tb_m.xy[2] == p[0] && tb_m.xy[3] == p[1]);
            } else {
                RMK_CHECK(t, on_path);
            }
            RMK_CHECK_INT(t, rmk_mesh2_check(&tb_m, NULL), RMK_OK);
            (void)rmk_mesh2_stats_compute(&tb_m, &stats);
            RMK_CHECK_INT(t, stats.inverted + stats.degenerate, 0);
        }
    }
}

/* ----------------------------------------- the polish's fan quality cap */

/* A hub (vertex 0 at the origin) with 4k spokes to a square rim of
 * half-size 1 (k rim vertices per side, 2 .. 4k + 1, counter-clockwise
 * from (1, -1)), a strip of triangles around the rim out to half-size 1.3
 * (outer vertices 4k + 2 .. 8k + 1), and, in the strip's place at the rim
 * edge `gap` (mid-side 0), one flat triangle: boundary vertex 1 just
 * outside that edge's midpoint. Every vertex fixed. */
static void tb_hub_with_ear(fx_arrays *a, unsigned k)
{
    unsigned n = 4u * k;
    unsigned gap = k / 2u;
    unsigned j;
    size_t t = 0u;
    tb_wheel(a, k, RMK_R(0.0), RMK_R(0.0), 0);
    /* rim vertex i of the wheel (1 + i) becomes 2 + i: make room for vertex 1 */
    for (j = n; j >= 1u; j--) {
        a->xy[2u * (j + 1u)] = a->xy[2u * j];
        a->xy[2u * (j + 1u) + 1u] = a->xy[2u * j + 1u];
    }
    for (j = 0u; j < n; j++) {
        a->xy[2u * (n + 2u + j)] = RMK_R(1.3) * a->xy[2u * (2u + j)];
        a->xy[2u * (n + 2u + j) + 1u] = RMK_R(1.3) * a->xy[2u * (2u + j) + 1u];
    }
    /* the flat ear's apex: 1 % of the edge's length outside its midpoint (x = 1) */
    a->xy[2] = RMK_R(1.0) + RMK_R(0.01) * (a->xy[2u * (3u + gap) + 1u] - a->xy[2u * (2u + gap) + 1u]);
    a->xy[3] = RMK_R(0.5) * (a->xy[2u * (2u + gap) + 1u] + a->xy[2u * (3u + gap) + 1u]);
    for (j = 0u; j < n; j++) {
        rmk_index r0 = (rmk_index)(2u + j);
        rmk_index r1 = (rmk_index)(2u + (j + 1u) % n);
        rmk_index o0 = (rmk_index)(n + 2u + j);
        rmk_index o1 = (rmk_index)(n + 2u + (j + 1u) % n);
        a->tri[3u * t] = 0u; a->tri[3u * t + 1u] = r0; a->tri[3u * t + 2u] = r1; t++;
        if (j == gap) {
            a->tri[3u * t] = r1; a->tri[3u * t + 1u] = r0; a->tri[3u * t + 2u] = 1u; t++;
        } else {
            a->tri[3u * t] = r1; a->tri[3u * t + 1u] = r0; a->tri[3u * t + 2u] = o0; t++;
            a->tri[3u * t] = r1; a->tri[3u * t + 1u] = o0; a->tri[3u * t + 2u] = o1; t++;
        }
    }
    a->nv = 2u * (size_t)n + 2u;
    a->nt = t;
}

/* Does the mesh have the edge a - b? */
static bool tb_has_edge(rmk_index a, rmk_index b)
{
    return tb_half_edge(a, b) != RMK_NONE || tb_half_edge(b, a) != RMK_NONE;
}

/* The polish's flip relaxation at boundary vertex 1 (one flat triangle)
 * would flip the rim edge under it to the edge 1 - hub: the two halves of
 * the spoke replace the flat triangle and the spoke, the four fans' min q
 * rises, their sum of q falls. With 40 spokes it is kept (the min rose).
 * With 80 the hub's fan is longer than RMK_OPS_MAX_DEGREE and counts as
 * q = 0 before and after, so only the sum decides: not kept, the flat
 * triangle stays. Nothing else may change anything (all vertices fixed,
 * no density control, the flip sweeps' quality rule with a margin no flip
 * meets); the mesh stays valid either way. */
static void test_polish_flip_relaxation_at_a_hub_above_the_cap_decides_by_the_sum(rmk_test *t)
{
    unsigned k;
    for (k = 10u; k <= 20u; k += 10u) {
        rmk_remesh_params rp;
        rmk_remesh_report rr;
        rmk_real q_ear;
        size_t v;
        tb_hub_with_ear(&fx_a, k);
        if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_a, &tb_m, &fx_a, fx_a.nv + 8u, fx_a.nt + 16u),
                           RMK_OK)) {
            return;
        }
        tb_sizes(RMK_R(1.0));
        for (v = 0u; v < (size_t)tb_m.nv; v++) {
            tb_m.vflag[v] |= RMK_VF_FIXED;
        }
        RMK_CHECK(t, (tb_m.vflag[1] & RMK_VF_BOUNDARY) != 0u);
        RMK_CHECK(t, rmk_edge_turn_ccw(&tb_m, tb_m.vtri[1]) == RMK_NONE); /* one triangle */
        RMK_CHECK(t, !tb_has_edge(0u, 1u));
        {
            const rmk_index *c = &tb_m.tri[3u * (size_t)rmk_edge_tri(tb_m.vtri[1])];
            q_ear = rmk_tri_quality(&tb_m.xy[2u * (size_t)c[0]], &tb_m.xy[2u * (size_t)c[1]],
                                    &tb_m.xy[2u * (size_t)c[2]]);
        }
        (void)rmk_remesh_defaults(&rp, NULL);
        rp.density_until = 0u;
        rp.flip_rule = RMK_FLIP_QUALITY;
        rp.flip_margin = RMK_R(2.0);
        rp.polish_rounds = 1u;
        if (!RMK_CHECK_INT(t, rmk_remesh_run(&tb_m, &tb_a, &rp, &rr), RMK_OK)) {
            return;
        }
        RMK_CHECK_INT(t, rmk_mesh2_check(&tb_m, NULL), RMK_OK);
        RMK_CHECK_INT(t, rr.splits + rr.collapses, 0);
        if (4u * k > RMK_OPS_MAX_DEGREE) {
            RMK_CHECK(t, !tb_has_edge(0u, 1u));
            RMK_CHECK(t, rmk_edge_turn_ccw(&tb_m, tb_m.vtri[1]) == RMK_NONE);
        } else {
            /* the control: the flip is kept, and the worst triangle is better than the ear */
            RMK_CHECK(t, tb_has_edge(0u, 1u));
            RMK_CHECK(t, rr.min_q > q_ear);
        }
    }
}

static void tb_generate_params(rmk_generate_params *gp, const rmk_sdf *sdf)
{
    gp->sdf = sdf;
    gp->box[0] = RMK_R(-1.1);
    gp->box[1] = RMK_R(-1.1);
    gp->box[2] = RMK_R(1.1);
    gp->box[3] = RMK_R(1.1);
    gp->size.fn = NULL;
    gp->size.ctx = NULL;
    gp->h0 = RMK_R(0.3);
    gp->fixed = NULL;
    gp->n_fixed = 0u;
    gp->max_lattice = 0u;
}

/* A lattice limit no lattice meets (every lattice has at least 4 x 4
 * points): all RMK_GENERATE_GROW growths are tried, then RMK_E_CAPACITY
 * with nothing changed. */
static void test_generation_gives_up_after_its_growth_cap(rmk_test *t)
{
    rmk_sdf sdf;
    rmk_generate_params gp;
    rmk_generate_info info;
    uint32_t h;
    size_t used;
    if (!RMK_CHECK_INT(t, tb_disc(&sdf), RMK_OK) ||
        !RMK_CHECK_INT(t, rmk_arena_init(&tb_a, fx_arena_buffer(), FX_ARENA_BYTES), RMK_OK) ||
        !RMK_CHECK_INT(t, rmk_mesh2_init(&tb_m, &tb_a, 400u, 800u), RMK_OK)) {
        return;
    }
    tb_generate_params(&gp, &sdf);
    h = fx_mesh_hash(&tb_m);
    used = rmk_arena_used(&tb_a);
    gp.max_lattice = 15u;
    RMK_CHECK_INT(t, rmk_generate_start(&tb_m, &tb_a, &gp, &info), RMK_E_CAPACITY);
    RMK_CHECK(t, fx_mesh_hash(&tb_m) == h);
    RMK_CHECK_INT(t, rmk_arena_used(&tb_a), used);
    /* the control: with the default limit the same call succeeds */
    gp.max_lattice = 0u;
    RMK_CHECK_INT(t, rmk_generate_start(&tb_m, &tb_a, &gp, &info), RMK_OK);
    RMK_CHECK_INT(t, rmk_mesh2_check(&tb_m, NULL), RMK_OK);
}

/* The same fixed point twice: the second can never be snapped (the only
 * vertex there is already fixed), so the pre-fit runs all
 * RMK_GENERATE_PREFIT_ROUNDS rounds and the call ends RMK_E_REFUSED,
 * naming that point, with a valid mesh that holds the first. */
static void test_generation_prefit_stops_at_its_round_cap(rmk_test *t)
{
    static const rmk_real fixed[4] = { RMK_R(0.1), RMK_R(0.2), RMK_R(0.1), RMK_R(0.2) };
    rmk_sdf sdf;
    rmk_generate_params gp;
    rmk_generate_info info;
    size_t used;
    size_t v;
    size_t at = 0u;
    if (!RMK_CHECK_INT(t, tb_disc(&sdf), RMK_OK) ||
        !RMK_CHECK_INT(t, rmk_arena_init(&tb_a, fx_arena_buffer(), FX_ARENA_BYTES), RMK_OK) ||
        !RMK_CHECK_INT(t, rmk_mesh2_init(&tb_m, &tb_a, 400u, 800u), RMK_OK)) {
        return;
    }
    tb_generate_params(&gp, &sdf);
    gp.fixed = fixed;
    gp.n_fixed = 2u;
    used = rmk_arena_used(&tb_a);
    RMK_CHECK_INT(t, rmk_generate_start(&tb_m, &tb_a, &gp, &info), RMK_E_REFUSED);
    RMK_CHECK_INT(t, info.index, 1);
    RMK_CHECK_INT(t, rmk_arena_used(&tb_a), used);
    RMK_CHECK_INT(t, rmk_mesh2_check(&tb_m, NULL), RMK_OK);
    for (v = 0u; v < (size_t)tb_m.nv; v++) {
        if (rmk_mesh2_vertex_live(&tb_m, (rmk_index)v) && tb_m.xy[2u * v] == fixed[0] &&
            tb_m.xy[2u * v + 1u] == fixed[1]) {
            at++;
            RMK_CHECK(t, (tb_m.vflag[v] & RMK_VF_FIXED) != 0u);
        }
    }
    RMK_CHECK_INT(t, at, 1);
}

/* ------------------------------------------- the graded refinement rounds */

/* h = max(floor, |p| / 2): every edge at the vertex nearest the origin is
 * longer than alpha h at its midpoint (alpha / 4 < 1) until h reaches the
 * floor there, so each refinement round splits there again. */
static rmk_real tb_size_cone(const rmk_real p[2], void *ctx)
{
    rmk_real r = rmk_sqrt(p[0] * p[0] + p[1] * p[1]);
    return rmk_max(*(const rmk_real *)ctx, RMK_R(0.5) * r);
}

/* The largest l / h_mid over the live edges (vertex sizes) and the
 * distance of the vertex nearest the origin. */
static void tb_refinement(rmk_real *ratio, rmk_real *nearest)
{
    size_t e;
    size_t v;
    *ratio = RMK_R(0.0);
    *nearest = RMK_REAL_MAX;
    for (e = 0u; e < 3u * (size_t)tb_m.nt; e++) {
        rmk_index a = tb_m.tri[e];
        rmk_index b;
        rmk_real dx;
        rmk_real dy;
        if (!rmk_mesh2_triangle_live(&tb_m, rmk_edge_tri((rmk_index)e))) {
            continue;
        }
        b = rmk_edge_dest(&tb_m, (rmk_index)e);
        dx = tb_m.xy[2u * (size_t)a] - tb_m.xy[2u * (size_t)b];
        dy = tb_m.xy[2u * (size_t)a + 1u] - tb_m.xy[2u * (size_t)b + 1u];
        *ratio = rmk_max(*ratio, RMK_R(2.0) * rmk_sqrt(dx * dx + dy * dy) /
                                     (tb_m.h[a] + tb_m.h[b]));
    }
    for (v = 0u; v < (size_t)tb_m.nv; v++) {
        if (rmk_mesh2_vertex_live(&tb_m, (rmk_index)v)) {
            const rmk_real *p = &tb_m.xy[2u * v];
            *nearest = rmk_min(*nearest, rmk_sqrt(p[0] * p[0] + p[1] * p[1]));
        }
    }
}

/* A graded start whose size has a cone tip of h = 1e-20 at the origin:
 * every refinement round splits there (about 20 splits a round, the mesh
 * far from full), so the rounds stop at RMK_GENERATE_REFINE_ROUNDS with
 * the tip unresolved; the cut of that mesh is returned: RMK_OK, graded, a
 * valid mesh with no inverted or flat triangle. The control, floor 0.02,
 * ends its rounds by itself with every edge near its size. */
static void test_generation_refinement_stops_at_its_round_cap(rmk_test *t)
{
    static rmk_real floor_h;
    unsigned pass;
    for (pass = 0u; pass < 2u; pass++) {
        rmk_sdf sdf;
        rmk_generate_params gp;
        rmk_generate_info info;
        rmk_mesh2_stats stats;
        rmk_real ratio;
        rmk_real nearest;
        floor_h = pass == 0u ? RMK_R(1e-20) : RMK_R(0.02);
        if (!RMK_CHECK_INT(t, tb_disc(&sdf), RMK_OK) ||
            !RMK_CHECK_INT(t, rmk_arena_init(&tb_a, fx_arena_buffer(), FX_ARENA_BYTES), RMK_OK) ||
            !RMK_CHECK_INT(t, rmk_mesh2_init(&tb_m, &tb_a, 600u, 1200u), RMK_OK)) {
            return;
        }
        tb_generate_params(&gp, &sdf);
        gp.size.fn = tb_size_cone;
        gp.size.ctx = &floor_h;
        if (!RMK_CHECK_INT(t, rmk_generate_start(&tb_m, &tb_a, &gp, &info), RMK_OK)) {
            return;
        }
        RMK_CHECK(t, info.graded);
        RMK_CHECK_INT(t, rmk_mesh2_check(&tb_m, NULL), RMK_OK);
        (void)rmk_mesh2_stats_compute(&tb_m, &stats);
        RMK_CHECK_INT(t, stats.inverted + stats.degenerate, 0);
        tb_refinement(&ratio, &nearest);
        if (pass == 0u) {
            /* the cone's tip is not resolved: the edges at the vertex
             * nearest the origin are still about 4 h long, and h there
             * is far above the floor */
            RMK_CHECK(t, ratio > RMK_R(2.0) * RMK_DENSITY_ALPHA);
            RMK_CHECK(t, RMK_R(0.5) * nearest > RMK_R(1e6) * floor_h);
        } else {
            /* the control: with a floor the rounds end by themselves */
            RMK_CHECK(t, ratio < RMK_R(2.0) * RMK_DENSITY_ALPHA);
        }
    }
}

/* The driver at its iteration cap (it cannot settle: dptol is tiny and
 * density control stays on): RMK_OK, stop = RMK_REMESH_ITER_CAP, exactly
 * max_iter iterations; one flip sweep per iteration and one polish round. */
static void test_remesh_stops_at_its_iteration_cap(rmk_test *t)
{
    rmk_sdf sdf;
    rmk_remesh_params rp;
    rmk_remesh_report rr;
    rmk_mesh2_stats stats;
    rmk_rng rng;
    unsigned n = 6u;
    rmk_rng_seed(&rng, 9u);
    fx_grid(&fx_a, n, n);
    fx_jitter(&fx_a, n, n, &rng, 0.14);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_a, &tb_m, &fx_a, 3u * fx_a.nv, 3u * fx_a.nt), RMK_OK)) {
        return;
    }
    tb_sizes(RMK_R(0.7));
    if (!RMK_CHECK_INT(t, tb_square(n, &sdf), RMK_OK)) {
        return;
    }
    (void)rmk_remesh_defaults(&rp, &sdf);
    rp.max_iter = 3u;
    rp.dptol = RMK_R(1e-30);
    rp.flip_passes = 1u;
    rp.polish_rounds = 1u;
    if (!RMK_CHECK_INT(t, rmk_remesh_run(&tb_m, &tb_a, &rp, &rr), RMK_OK)) {
        return;
    }
    RMK_CHECK_INT(t, rr.stop, RMK_REMESH_ITER_CAP);
    RMK_CHECK_INT(t, rr.iterations, rp.max_iter);
    RMK_CHECK_INT(t, rmk_mesh2_check(&tb_m, NULL), RMK_OK);
    (void)rmk_mesh2_stats_compute(&tb_m, &stats);
    RMK_CHECK_INT(t, stats.inverted + stats.degenerate, 0);
}

void suite_bounds(rmk_test *t)
{
    RMK_TEST_RUN(t, test_flip_between_two_hubs_above_the_degree_cap_is_refused);
    RMK_TEST_RUN(t, test_vertex_opt_leaves_a_fan_above_the_cap_alone);
    RMK_TEST_RUN(t, test_density_pass_around_a_hub_above_the_cap_changes_nothing);
    RMK_TEST_RUN(t, test_corner_search_stops_on_a_fan_that_never_ends);
    RMK_TEST_RUN(t, test_boundary_sdf_grid_falls_back_to_one_cell_at_its_growth_cap);
    RMK_TEST_RUN(t, test_checker_stops_on_free_lists_that_loop);
    RMK_TEST_RUN(t, test_projection_that_never_converges_stops_at_max_iter);
    RMK_TEST_RUN(t, test_split_projection_stops_at_its_step_cap);
    RMK_TEST_RUN(t, test_size_from_error_stops_at_max_iter);
    RMK_TEST_RUN(t, test_springs_without_halvings_hold_the_moves_that_invert);
    RMK_TEST_RUN(t, test_density_bins_saturate_on_a_huge_edge);
    RMK_TEST_RUN(t, test_generation_gives_up_after_its_growth_cap);
    RMK_TEST_RUN(t, test_generation_prefit_stops_at_its_round_cap);
    RMK_TEST_RUN(t, test_remesh_stops_at_its_iteration_cap);
    RMK_TEST_RUN(t, test_spring_projection_stops_at_its_step_cap);
    RMK_TEST_RUN(t, test_polish_flip_relaxation_at_a_hub_above_the_cap_decides_by_the_sum);
    RMK_TEST_RUN(t, test_generation_refinement_stops_at_its_round_cap);
}
