/*
 * test_bad_inputs.c - the kernel side of the bad input catalogue
 * (docs/bad_inputs.md) that no other suite covers: coincident vertices,
 * the largest coordinate, bad parameters of the springs, the remesh
 * driver, generation, projection and density control, meshes whose counts
 * exceed their capacity, and the names of out-of-range codes. Every
 * refusal must return its status, leave the mesh byte for byte as it was
 * (fx_mesh_hash) and the arena's `used` as it was.
 */
#include "fixtures.h"

static rmk_arena bi_a;   /* the mesh's arena, also the scratch */
static rmk_mesh2 bi_m;

static rmk_real bi_nan(void)
{
    volatile rmk_real z = RMK_R(0.0);
    return z / z;
}

static rmk_real bi_inf(void)
{
    volatile rmk_real z = RMK_R(0.0);
    return RMK_R(1.0) / z;
}

/* A jittered n x n grid [0, n]^2, sizes h = 1, corners flagged, room to grow. */
static int bi_grid(unsigned n)
{
    rmk_rng rng;
    size_t v;
    int st;
    rmk_rng_seed(&rng, 77u);
    fx_grid(&fx_a, n, n);
    fx_jitter(&fx_a, n, n, &rng, 0.1);
    st = fx_mesh_from(&bi_a, &bi_m, &fx_a, fx_a.nv + 40u, fx_a.nt + 80u);
    if (st != RMK_OK) {
        return st;
    }
    for (v = 0u; v < fx_a.nv; v++) {
        bi_m.h[v] = RMK_R(1.0);
    }
    bi_m.vflag[0] |= RMK_VF_CORNER;
    bi_m.vflag[n] |= RMK_VF_CORNER;
    bi_m.vflag[(size_t)n * (n + 1u)] |= RMK_VF_CORNER;
    bi_m.vflag[(size_t)(n + 1u) * (n + 1u) - 1u] |= RMK_VF_CORNER;
    return RMK_OK;
}

static rmk_geom_node bi_nodes[2];
static rmk_geom bi_g;
static int bi_square_sdf(rmk_sdf *sdf, rmk_real n)
{
    int st = rmk_geom_init(&bi_g, bi_nodes, 2u);
    if (st == RMK_OK) st = rmk_geom_add_box(&bi_g, RMK_R(0.0), RMK_R(0.0), n, n);
    if (st == RMK_OK) st = rmk_geom_finish(&bi_g, NULL);
    if (st == RMK_OK) st = rmk_geom_sdf(&bi_g, sdf);
    return st;
}

static rmk_real bi_phi_nan(const rmk_real p[2], void *ctx)
{
    (void)p;
    (void)ctx;
    return bi_nan();
}
static rmk_real bi_phi_outside(const rmk_real p[2], void *ctx)
{
    (void)p;
    (void)ctx;
    return RMK_R(1.0); /* nothing is inside */
}
static rmk_real bi_size_const(const rmk_real p[2], void *ctx)
{
    (void)p;
    return *(const rmk_real *)ctx;
}

/* The refusal checks: status, mesh unchanged, arena unchanged, mesh valid. */
static int bi_refused(rmk_test *t, int st, int want, uint32_t hash, size_t used, const char *what)
{
    int ok = RMK_CHECK_INT(t, st, want);
    ok = RMK_CHECK(t, fx_mesh_hash(&bi_m) == hash) && ok;
    ok = RMK_CHECK_INT(t, rmk_arena_used(&bi_a), used) && ok;
    ok = RMK_CHECK_INT(t, rmk_mesh2_check(&bi_m, NULL), RMK_OK) && ok;
    if (!ok) {
        rmk_test_puts("    case: ");
        rmk_test_puts(what);
        rmk_test_puts("\n");
    }
    return ok;
}

/* ------------------------------------------------------ duplicated points */

/* Two vertex indices at the same point in one triangle: zero area. */
static void test_bad_coincident_vertices_in_one_triangle_are_degenerate(rmk_test *t)
{
    rmk_mesh2_import_info info;
    uint32_t h;
    size_t used;
    fx_grid(&fx_b, 3u, 3u);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&bi_a, &bi_m, &fx_b, 40u, 40u), RMK_OK)) {
        return;
    }
    h = fx_mesh_hash(&bi_m);
    used = rmk_arena_used(&bi_a);
    fx_grid(&fx_a, 3u, 3u);
    /* vertex 16 is a copy of the corner of triangle 4 named second */
    fx_a.xy[2u * 16u] = fx_a.xy[2u * fx_a.tri[3u * 4u + 1u]];
    fx_a.xy[2u * 16u + 1u] = fx_a.xy[2u * fx_a.tri[3u * 4u + 1u] + 1u];
    fx_a.tri[3u * 4u + 2u] = 16u;
    fx_a.nv = 17u;
    bi_refused(t, rmk_mesh2_import(&bi_m, &bi_a, fx_a.xy, fx_a.nv, fx_a.tri, fx_a.nt, &info),
               RMK_E_DEGENERATE, h, used, "coincident corners");
    RMK_CHECK_INT(t, info.index, 4);
}

/* Two vertex indices at the same point, in different triangles: import
 * accepts it (it checks topology and orientation, not overlap), the mesh
 * has a zero-width crack: 4 more boundary half-edges, and both copies are
 * boundary vertices. Documented in docs/bad_inputs.md. */
static void test_bad_coincident_vertices_in_two_triangles_make_a_crack(rmk_test *t)
{
    rmk_mesh2_import_info info;
    rmk_index v = (rmk_index)(3u * 7u + 3u); /* (3, 3) in a 6 x 6 grid: all neighbours interior */
    size_t tr;
    size_t c;
    size_t copy;
    fx_grid(&fx_a, 6u, 6u);
    copy = fx_a.nv;
    fx_a.xy[2u * copy] = fx_a.xy[2u * v];
    fx_a.xy[2u * copy + 1u] = fx_a.xy[2u * v + 1u];
    fx_a.nv++;
    for (tr = 0u; tr < fx_a.nt; tr++) { /* the first triangle at v takes the copy */
        for (c = 0u; c < 3u; c++) {
            if (fx_a.tri[3u * tr + c] == v) {
                break;
            }
        }
        if (c < 3u) {
            fx_a.tri[3u * tr + c] = (rmk_index)copy;
            break;
        }
    }
    if (!RMK_CHECK_INT(t, rmk_arena_init(&bi_a, fx_arena_buffer(), FX_ARENA_BYTES), RMK_OK) ||
        !RMK_CHECK_INT(t, rmk_mesh2_init(&bi_m, &bi_a, fx_a.nv, fx_a.nt), RMK_OK)) {
        return;
    }
    RMK_CHECK_INT(t, rmk_mesh2_import(&bi_m, &bi_a, fx_a.xy, fx_a.nv, fx_a.tri, fx_a.nt, &info),
                  RMK_OK);
    RMK_CHECK_INT(t, rmk_mesh2_check(&bi_m, NULL), RMK_OK);
    RMK_CHECK_INT(t, info.boundary_edges, 4u * 6u + 4u);
    RMK_CHECK(t, (bi_m.vflag[v] & RMK_VF_BOUNDARY) != 0u);
    RMK_CHECK(t, (bi_m.vflag[copy] & RMK_VF_BOUNDARY) != 0u);
}

/* The same point twice with no triangle on the copy: RMK_E_ISOLATED names it. */
static void test_bad_coincident_unused_copy_is_isolated(rmk_test *t)
{
    rmk_mesh2_import_info info;
    uint32_t h;
    size_t used;
    fx_grid(&fx_b, 3u, 3u);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&bi_a, &bi_m, &fx_b, 40u, 40u), RMK_OK)) {
        return;
    }
    h = fx_mesh_hash(&bi_m);
    used = rmk_arena_used(&bi_a);
    fx_grid(&fx_a, 3u, 3u);
    fx_a.xy[2u * 16u] = fx_a.xy[2u * 5u];
    fx_a.xy[2u * 16u + 1u] = fx_a.xy[2u * 5u + 1u];
    fx_a.nv = 17u;
    bi_refused(t, rmk_mesh2_import(&bi_m, &bi_a, fx_a.xy, fx_a.nv, fx_a.tri, fx_a.nt, &info),
               RMK_E_ISOLATED, h, used, "unused copy");
    RMK_CHECK_INT(t, info.index, 16);
}

/* ------------------------------------------------------ huge coordinates */

/* |x| = RMK_MESH2_COORD_MAX is accepted and the mesh is valid; beyond it
 * RMK_E_RANGE (test_import_refuses_each_malformed_input, "huge coordinate"). */
static void test_bad_largest_coordinate_is_accepted(rmk_test *t)
{
    const rmk_real c = RMK_MESH2_COORD_MAX;
    rmk_real xy[8];
    static const rmk_index tri[6] = { 0u, 1u, 2u, 0u, 2u, 3u };
    rmk_real beyond[8];
    size_t i;
    xy[0] = -c; xy[1] = -c; xy[2] = c; xy[3] = -c; xy[4] = c; xy[5] = c; xy[6] = -c; xy[7] = c;
    if (!RMK_CHECK_INT(t, rmk_arena_init(&bi_a, fx_arena_buffer(), FX_ARENA_BYTES), RMK_OK) ||
        !RMK_CHECK_INT(t, rmk_mesh2_init(&bi_m, &bi_a, 4u, 2u), RMK_OK)) {
        return;
    }
    RMK_CHECK_INT(t, rmk_mesh2_import(&bi_m, &bi_a, xy, 4u, tri, 2u, NULL), RMK_OK);
    RMK_CHECK_INT(t, rmk_mesh2_check(&bi_m, NULL), RMK_OK);
    for (i = 0u; i < 8u; i++) {
        beyond[i] = xy[i];
    }
    beyond[4] = c * RMK_R(1.0000002); /* the next floats above the limit */
    {
        uint32_t h = fx_mesh_hash(&bi_m);
        size_t used = rmk_arena_used(&bi_a);
        bi_refused(t, rmk_mesh2_import(&bi_m, &bi_a, beyond, 4u, tri, 2u, NULL), RMK_E_RANGE, h,
                   used, "just beyond RMK_MESH2_COORD_MAX");
    }
}

/* -------------------------------------------- counts beyond the capacity */

/* A mesh struct whose nv / nt exceed its capacities (a corrupted struct):
 * each operation refuses before it reads an array. */
static void test_bad_counts_above_capacity_are_refused_by_every_operation(rmk_test *t)
{
    rmk_density_options dopt;
    rmk_density d;
    rmk_smooth_params sp;
    rmk_smooth s;
    rmk_remesh_params rp;
    static rmk_remesh r;
    rmk_project_params pp;
    rmk_sdf sdf;
    unsigned k;
    if (!RMK_CHECK_INT(t, bi_grid(4u), RMK_OK) || !RMK_CHECK_INT(t, bi_square_sdf(&sdf, RMK_R(4.0)), RMK_OK)) {
        return;
    }
    (void)rmk_density_defaults(&dopt);
    (void)rmk_smooth_defaults(&sp);
    (void)rmk_remesh_defaults(&rp, &sdf);
    pp.h = RMK_R(1.0);
    pp.tol = RMK_R(1e-4);
    pp.max_iter = 3u;
    for (k = 0u; k < 2u; k++) {
        rmk_index keep_nv = bi_m.nv;
        rmk_index keep_nt = bi_m.nt;
        size_t used = rmk_arena_used(&bi_a);
        if (k == 0u) {
            bi_m.nv = (rmk_index)(bi_m.max_vertices + 1u);
        } else {
            bi_m.nt = (rmk_index)(bi_m.max_triangles + 1u);
        }
        RMK_CHECK_INT(t, rmk_mesh2_check(&bi_m, NULL), RMK_E_INVALID);
        RMK_CHECK_INT(t, rmk_density_begin(&d, &bi_m, &bi_a, &dopt), RMK_E_INVALID);
        RMK_CHECK_INT(t, rmk_density_pass(&bi_m, &bi_a, &dopt, NULL), RMK_E_INVALID);
        RMK_CHECK_INT(t, rmk_smooth_begin(&s, &bi_m, &bi_a, &sp), RMK_E_INVALID);
        RMK_CHECK_INT(t, rmk_smooth_iteration(&bi_m, &bi_a, &sp, NULL), RMK_E_INVALID);
        RMK_CHECK_INT(t, rmk_remesh_init(&r, &bi_m, &bi_a, &rp), RMK_E_INVALID);
        RMK_CHECK_INT(t, rmk_project_mesh(&bi_m, &sdf, &pp, &bi_a, NULL), RMK_E_INVALID);
        RMK_CHECK_INT(t, rmk_arena_used(&bi_a), used);
        bi_m.nv = keep_nv;
        bi_m.nt = keep_nt;
    }
    RMK_CHECK_INT(t, rmk_mesh2_check(&bi_m, NULL), RMK_OK);
}

/* ------------------------------------------------------------- springs */

static void test_bad_smooth_parameters_are_refused(rmk_test *t)
{
    rmk_smooth_params prm;
    rmk_smooth_params bad;
    rmk_sdf sdf;
    rmk_sdf nophi;
    uint32_t h;
    size_t used;
    unsigned k;
    if (!RMK_CHECK_INT(t, bi_grid(4u), RMK_OK) || !RMK_CHECK_INT(t, bi_square_sdf(&sdf, RMK_R(4.0)), RMK_OK)) {
        return;
    }
    (void)rmk_smooth_defaults(&prm);
    prm.sdf = &sdf;
    nophi.phi = NULL;
    nophi.ctx = NULL;
    h = fx_mesh_hash(&bi_m);
    used = rmk_arena_used(&bi_a);
    for (k = 0u; k < 15u; k++) {
        bad = prm;
        switch (k) {
        case 14: bad.inside = 2u; break; /* neither RMK_SMOOTH_INSIDE_ALL nor _NEAR */
        case 0: bad.fscale = bi_nan(); break;
        case 1: bad.fscale = bi_inf(); break;
        case 2: bad.fscale = RMK_R(0.0); break;
        case 11: bad.fscale = RMK_R(0.5); break; /* the header says fscale > 1 */
        case 12: bad.fscale = RMK_R(1.0); break;
        case 13: bad.project_diff = 2u; break;
        case 3: bad.dt = bi_nan(); break;
        case 4: bad.dt = RMK_R(0.0); break;
        case 5: bad.dt = RMK_R(1.5); break;
        case 6: bad.halvings = RMK_SMOOTH_MAX_HALVINGS + 1u; break;
        case 7: bad.project_steps = 0u; break;
        case 8: bad.project_steps = RMK_PROJECT_MAX_ITER + 1u; break;
        case 9: bad.sdf = &nophi; break;
        default: bad.dt = -bi_inf(); break;
        }
        if (!bi_refused(t, rmk_smooth_iteration(&bi_m, &bi_a, &bad, NULL), RMK_E_ARG, h, used,
                        "smooth parameter")) {
            rmk_test_puts("    k = ");
            rmk_test_putu(k);
            rmk_test_puts("\n");
        }
    }
    /* a size function that gives NaN / 0 (the mesh's own h are covered in
     * test_smooth.c) */
    {
        rmk_real bad_h = bi_nan();
        rmk_smooth_report rep;
        bad = prm;
        bad.size.fn = bi_size_const;
        bad.size.ctx = &bad_h;
        RMK_CHECK_INT(t, rmk_smooth_iteration(&bi_m, &bi_a, &bad, &rep), RMK_E_NONFINITE);
        bad_h = RMK_R(0.0);
        RMK_CHECK_INT(t, rmk_smooth_iteration(&bi_m, &bi_a, &bad, &rep), RMK_E_HRANGE);
        bad_h = -RMK_R(1.0);
        RMK_CHECK_INT(t, rmk_smooth_iteration(&bi_m, &bi_a, &bad, &rep), RMK_E_HRANGE);
        /* documented: the iteration stops, the moves made stay; the mesh is valid */
        RMK_CHECK_INT(t, rmk_mesh2_check(&bi_m, NULL), RMK_OK);
        RMK_CHECK_INT(t, rmk_arena_used(&bi_a), used);
    }
}

/* --------------------------------------------------------- remesh driver */

static void test_bad_remesh_parameters_and_sizes_are_refused(rmk_test *t)
{
    static rmk_remesh r;
    rmk_remesh_params rp;
    rmk_remesh_params bad;
    rmk_sdf sdf;
    rmk_sdf nophi;
    uint32_t h;
    size_t used;
    unsigned k;
    if (!RMK_CHECK_INT(t, bi_grid(4u), RMK_OK) || !RMK_CHECK_INT(t, bi_square_sdf(&sdf, RMK_R(4.0)), RMK_OK)) {
        return;
    }
    (void)rmk_remesh_defaults(&rp, &sdf);
    nophi.phi = NULL;
    nophi.ctx = NULL;
    h = fx_mesh_hash(&bi_m);
    used = rmk_arena_used(&bi_a);
    RMK_CHECK_INT(t, rmk_remesh_init(&r, &bi_m, NULL, &rp), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_remesh_init(&r, &bi_m, &bi_a, NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_remesh_init(NULL, &bi_m, &bi_a, &rp), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_remesh_init(&r, NULL, &bi_a, &rp), RMK_E_ARG);
    for (k = 0u; k < 18u; k++) {
        bad = rp;
        switch (k) {
        case 0: bad.max_iter = 0u; break;
        case 1: bad.dptol = bi_nan(); break;
        case 2: bad.dptol = -RMK_R(1e-3); break;
        case 3: bad.dptol = bi_inf(); break;
        case 4: bad.density_every = 0u; break;
        case 5: bad.alpha = bi_nan(); break;
        case 6: bad.beta = RMK_R(0.0); break;
        case 7: bad.beta = bi_inf(); break;
        case 8: bad.flip_passes = 0u; break;
        case 9: bad.flip_rule = (rmk_flip_rule)7; break;
        case 10: bad.flip_margin = -RMK_R(0.01); break;
        case 11: bad.flip_margin = bi_nan(); break;
        case 12: bad.q_min_goal = bi_nan(); break;
        case 13: bad.sdf = &nophi; break;
        case 14: bad.fscale = bi_nan(); break;  /* checked by the springs' begin */
        case 15: bad.dt = RMK_R(2.0); break;
        case 17: bad.fscale = RMK_R(1.0); break; /* fscale > 1, also through the driver */
        default: bad.halvings = RMK_SMOOTH_MAX_HALVINGS + 1u; break;
        }
        if (!bi_refused(t, rmk_remesh_init(&r, &bi_m, &bi_a, &bad), RMK_E_ARG, h, used,
                        "remesh parameter")) {
            rmk_test_puts("    k = ");
            rmk_test_putu(k);
            rmk_test_puts("\n");
        }
    }
    /* A vertex size NaN / +inf (0 and < 0: test_bad_input_is_refused_and_takes_nothing)
     * gets RMK_E_NONFINITE, as the header lists. */
    for (k = 0u; k < 2u; k++) {
        bi_m.h[7] = k == 0u ? bi_nan() : bi_inf();
        h = fx_mesh_hash(&bi_m);
        RMK_CHECK_INT(t, rmk_remesh_init(&r, &bi_m, &bi_a, &rp), RMK_E_NONFINITE);
        RMK_CHECK(t, fx_mesh_hash(&bi_m) == h);
        RMK_CHECK_INT(t, rmk_arena_used(&bi_a), used);
    }
    bi_m.h[7] = RMK_R(1.0);
    /* an inverted triangle (a moved vertex): the driver checks the mesh */
    {
        rmk_real keep = bi_m.xy[2u * 6u];
        bi_m.xy[2u * 6u] = RMK_R(-3.0);
        RMK_CHECK_INT(t, rmk_remesh_init(&r, &bi_m, &bi_a, &rp), RMK_E_INVALID);
        RMK_CHECK_INT(t, rmk_arena_used(&bi_a), used);
        bi_m.xy[2u * 6u] = keep;
    }
    /* a size function giving NaN: refused at the first density pass, after
     * which every call returns the same error and the mesh stays valid */
    {
        rmk_real bad_h = bi_nan();
        rmk_remesh_report rr;
        int st;
        bad = rp;
        bad.size.fn = bi_size_const;
        bad.size.ctx = &bad_h;
        st = rmk_remesh_init(&r, &bi_m, &bi_a, &bad);
        if (st == RMK_OK) {
            st = rmk_remesh_step(&r, RMK_REMESH_NO_BUDGET, &rr);
            RMK_CHECK_INT(t, st, RMK_E_NONFINITE);
            RMK_CHECK_INT(t, rmk_remesh_step(&r, RMK_REMESH_NO_BUDGET, &rr), RMK_E_NONFINITE);
            RMK_CHECK_INT(t, rmk_mesh2_check(&bi_m, NULL), RMK_OK);
            RMK_CHECK_INT(t, rmk_remesh_end(&r), RMK_OK);
        } else {
            RMK_CHECK_INT(t, st, RMK_E_NONFINITE);
        }
        RMK_CHECK_INT(t, rmk_arena_used(&bi_a), used);
    }
}

/* ----------------------------------------------------------- generation */

static void test_bad_generate_parameters_are_refused(rmk_test *t)
{
    rmk_generate_params gp;
    rmk_generate_params bad;
    rmk_sdf sdf;
    rmk_sdf nophi;
    rmk_sdf nan_sdf;
    rmk_sdf empty_sdf;
    rmk_real size_v = RMK_R(0.0);
    uint32_t h;
    size_t used;
    unsigned k;
    static const int want[19] = {
        RMK_E_ARG, RMK_E_ARG, RMK_E_ARG, RMK_E_ARG, RMK_E_ARG, RMK_E_ARG, RMK_E_ARG,
        RMK_E_ARG, RMK_E_ARG, RMK_E_ARG, RMK_E_ARG, RMK_E_ARG, RMK_E_NONFINITE, RMK_E_HRANGE,
        RMK_E_HRANGE, RMK_E_NONFINITE, RMK_E_CAPACITY, RMK_E_ARG, RMK_E_ARG
    };
    if (!RMK_CHECK_INT(t, bi_square_sdf(&sdf, RMK_R(1.0)), RMK_OK) ||
        !RMK_CHECK_INT(t, rmk_arena_init(&bi_a, fx_arena_buffer(), FX_ARENA_BYTES), RMK_OK) ||
        !RMK_CHECK_INT(t, rmk_mesh2_init(&bi_m, &bi_a, 80u, 160u), RMK_OK)) {
        return;
    }
    nophi.phi = NULL;
    nophi.ctx = NULL;
    nan_sdf.phi = bi_phi_nan;
    nan_sdf.ctx = NULL;
    empty_sdf.phi = bi_phi_outside;
    empty_sdf.ctx = NULL;
    gp.sdf = &sdf;
    gp.box[0] = RMK_R(-0.1);
    gp.box[1] = RMK_R(-0.1);
    gp.box[2] = RMK_R(1.1);
    gp.box[3] = RMK_R(1.1);
    gp.size.fn = NULL;
    gp.size.ctx = NULL;
    gp.h0 = RMK_R(0.25);
    gp.fixed = NULL;
    gp.n_fixed = 0u;
    gp.max_lattice = 0u;
    /* the mesh before: a valid empty mesh with its arrays cleared */
    {
        size_t i;
        for (i = 0u; i < 2u * 80u; i++) bi_m.xy[i] = RMK_R(0.0);
        for (i = 0u; i < 80u; i++) { bi_m.h[i] = RMK_R(0.0); bi_m.vtri[i] = 0u; bi_m.vflag[i] = 0u; }
        for (i = 0u; i < 3u * 160u; i++) { bi_m.tri[i] = 0u; bi_m.adj[i] = 0u; }
    }
    h = fx_mesh_hash(&bi_m);
    used = rmk_arena_used(&bi_a);
    RMK_CHECK_INT(t, rmk_generate_start(NULL, &bi_a, &gp, NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_generate_start(&bi_m, NULL, &gp, NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_generate_start(&bi_m, &bi_a, NULL, NULL), RMK_E_ARG);
    for (k = 0u; k < 19u; k++) {
        bad = gp;
        switch (k) {
        case 0: bad.sdf = NULL; break;
        case 1: bad.sdf = &nophi; break;
        case 2: bad.box[0] = bi_nan(); break;
        case 3: bad.box[3] = bi_inf(); break;
        case 4: bad.box[2] = bad.box[0]; break;          /* empty box */
        case 5: bad.box[1] = RMK_R(2.0); break;          /* ymin > ymax */
        case 6: bad.h0 = RMK_R(0.0); break;
        case 7: bad.h0 = -RMK_R(0.25); break;
        case 8: bad.h0 = bi_nan(); break;
        case 9: bad.h0 = bi_inf(); break;
        case 10: bad.n_fixed = 1u; break;                /* fixed NULL */
        case 11: bad.box[0] = -bi_inf(); break;
        case 12: size_v = bi_nan(); bad.size.fn = bi_size_const; bad.size.ctx = &size_v; break;
        case 13: size_v = RMK_R(0.0); bad.size.fn = bi_size_const; bad.size.ctx = &size_v; break;
        case 14: size_v = -RMK_R(1.0); bad.size.fn = bi_size_const; bad.size.ctx = &size_v; break;
        case 15: bad.sdf = &nan_sdf; break;              /* phi NaN everywhere */
        case 16: bad.sdf = &empty_sdf; break;            /* nothing inside */
        case 17: bad.box[2] = bi_nan(); break;
        default: bad.box[1] = bi_nan(); break;
        }
        if (!bi_refused(t, rmk_generate_start(&bi_m, &bi_a, &bad, NULL), want[k], h, used,
                        "generate parameter")) {
            rmk_test_puts("    k = ");
            rmk_test_putu(k);
            rmk_test_puts("\n");
        }
    }
    /* control: the good parameters work */
    RMK_CHECK_INT(t, rmk_generate_start(&bi_m, &bi_a, &gp, NULL), RMK_OK);
    RMK_CHECK_INT(t, rmk_mesh2_check(&bi_m, NULL), RMK_OK);
}

/* ----------------------------------------------------------- projection */

static void test_bad_project_mesh_parameters_and_phi_are_refused(rmk_test *t)
{
    rmk_project_params pp;
    rmk_project_params bad;
    rmk_sdf sdf;
    rmk_sdf nophi;
    rmk_sdf nan_sdf;
    uint32_t h;
    size_t used;
    unsigned k;
    if (!RMK_CHECK_INT(t, bi_grid(4u), RMK_OK) ||
        !RMK_CHECK_INT(t, bi_square_sdf(&sdf, RMK_R(4.0)), RMK_OK)) {
        return;
    }
    nophi.phi = NULL;
    nophi.ctx = NULL;
    nan_sdf.phi = bi_phi_nan;
    nan_sdf.ctx = NULL;
    pp.h = RMK_R(1.0);
    pp.tol = RMK_R(1e-4);
    pp.max_iter = 3u;
    h = fx_mesh_hash(&bi_m);
    used = rmk_arena_used(&bi_a);
    RMK_CHECK_INT(t, rmk_project_mesh(NULL, &sdf, &pp, &bi_a, NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_project_mesh(&bi_m, NULL, &pp, &bi_a, NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_project_mesh(&bi_m, &nophi, &pp, &bi_a, NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_project_mesh(&bi_m, &sdf, NULL, &bi_a, NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_project_mesh(&bi_m, &sdf, &pp, NULL, NULL), RMK_E_ARG);
    for (k = 0u; k < 8u; k++) {
        bad = pp;
        switch (k) {
        case 0: bad.h = RMK_R(0.0); break;
        case 1: bad.h = -RMK_R(1.0); break;
        case 2: bad.h = bi_nan(); break;
        case 3: bad.h = bi_inf(); break;
        case 4: bad.tol = -RMK_R(1e-4); break;
        case 5: bad.tol = bi_nan(); break;
        case 6: bad.max_iter = 0u; break;
        default: bad.max_iter = RMK_PROJECT_MAX_ITER + 1u; break;
        }
        if (!bi_refused(t, rmk_project_mesh(&bi_m, &sdf, &bad, &bi_a, NULL), RMK_E_ARG, h, used,
                        "project parameter")) {
            rmk_test_puts("    k = ");
            rmk_test_putu(k);
            rmk_test_puts("\n");
        }
    }
    bi_refused(t, rmk_project_mesh(&bi_m, &nan_sdf, &pp, &bi_a, NULL), RMK_E_NONFINITE, h, used,
               "phi NaN");
    /* an empty mesh (no vertex) */
    {
        rmk_index keep_nv = bi_m.nv;
        bi_m.nv = 0u;
        RMK_CHECK_INT(t, rmk_project_mesh(&bi_m, &sdf, &pp, &bi_a, NULL), RMK_E_ARG);
        bi_m.nv = keep_nv;
    }
}

/* ------------------------------------------------------- density control */

static void test_bad_density_options_not_covered_elsewhere(rmk_test *t)
{
    rmk_density_options o;
    rmk_density_options bad;
    rmk_density_report r;
    rmk_sdf nophi;
    rmk_real size_v;
    uint32_t h;
    size_t used;
    unsigned k;
    if (!RMK_CHECK_INT(t, bi_grid(4u), RMK_OK)) {
        return;
    }
    (void)rmk_density_defaults(&o);
    nophi.phi = NULL;
    nophi.ctx = NULL;
    h = fx_mesh_hash(&bi_m);
    used = rmk_arena_used(&bi_a);
    for (k = 0u; k < 5u; k++) {
        bad = o;
        switch (k) {
        case 0: bad.sdf = &nophi; break;
        case 1: bad.alpha = bi_inf(); break;
        case 2: bad.beta = bi_nan(); break;
        case 3: bad.beta = -RMK_R(0.5); break;
        default: bad.alpha = RMK_R(0.9); break; /* < 2 beta */
        }
        if (!bi_refused(t, rmk_density_pass(&bi_m, &bi_a, &bad, &r), RMK_E_ARG, h, used,
                        "density option")) {
            rmk_test_puts("    k = ");
            rmk_test_putu(k);
            rmk_test_puts("\n");
        }
    }
    /* a size function that gives 0 or +inf when the candidates are listed */
    bad = o;
    bad.size.fn = bi_size_const;
    bad.size.ctx = &size_v;
    size_v = RMK_R(0.0);
    bi_refused(t, rmk_density_pass(&bi_m, &bi_a, &bad, &r), RMK_E_HRANGE, h, used, "size fn 0");
    size_v = bi_inf();
    bi_refused(t, rmk_density_pass(&bi_m, &bi_a, &bad, &r), RMK_E_NONFINITE, h, used, "size fn inf");
}

/* ------------------------------------------------- boundary SDF, corners */

static void test_bad_bsdf_cells_and_turn_angles_are_refused(rmk_test *t)
{
    static rmk_bsdf b;
    uint32_t h;
    size_t used;
    size_t n = 0u;
    if (!RMK_CHECK_INT(t, bi_grid(4u), RMK_OK)) {
        return;
    }
    h = fx_mesh_hash(&bi_m);
    used = rmk_arena_used(&bi_a);
    bi_refused(t, rmk_bsdf_build(&b, &bi_m, &bi_a, RMK_BSDF_MAX_CELLS + 1u), RMK_E_ARG, h, used,
               "n_cells above the maximum");
    bi_refused(t, rmk_bsdf_flag_corners(&bi_m, RMK_R(0.0), &n), RMK_E_ARG, h, used, "turn 0");
    bi_refused(t, rmk_bsdf_flag_corners(&bi_m, RMK_R(3.2), &n), RMK_E_ARG, h, used, "turn > pi");
    bi_refused(t, rmk_bsdf_flag_corners(&bi_m, bi_nan(), &n), RMK_E_ARG, h, used, "turn NaN");
    RMK_CHECK_INT(t, rmk_bsdf_flag_corners(NULL, RMK_R(0.5), &n), RMK_E_ARG);
    /* an empty mesh has no boundary */
    {
        rmk_index keep_nv = bi_m.nv;
        rmk_index keep_nt = bi_m.nt;
        bi_m.nv = 0u;
        bi_m.nt = 0u;
        RMK_CHECK_INT(t, rmk_bsdf_build(&b, &bi_m, &bi_a, 16u), RMK_E_ARG);
        RMK_CHECK_INT(t, rmk_arena_used(&bi_a), used);
        bi_m.nv = keep_nv;
        bi_m.nt = keep_nt;
    }
}

/* ------------------------------------------------------ size from error */

/* A flat triangle (a vertex moved after import, so the mesh breaks the
 * precondition) with h_old_tri NULL: RMK_E_DEGENERATE names it, no output
 * is written. */
static void test_bad_size_from_error_flat_triangle_is_degenerate(rmk_test *t)
{
    static rmk_real eta[8];
    static rmk_real hv[9];
    rmk_size_error_params p;
    rmk_size_error_report rep;
    size_t i;
    fx_grid(&fx_a, 2u, 2u);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&bi_a, &bi_m, &fx_a, 9u, 8u), RMK_OK)) {
        return;
    }
    bi_m.xy[2u * 4u] = RMK_R(1.5); /* triangle 0 = (0, 1, 4): (0,0) (1,0) (1.5,0) */
    bi_m.xy[2u * 4u + 1u] = RMK_R(0.0);
    for (i = 0u; i < 8u; i++) {
        eta[i] = RMK_R(1.0);
    }
    for (i = 0u; i < 9u; i++) {
        hv[i] = RMK_R(-7.0);
    }
    (void)rmk_size_error_params_default(&p);
    p.tol = RMK_R(0.5);
    RMK_CHECK_INT(t, rmk_size_from_error(&bi_m, eta, NULL, &p, NULL, hv, &rep), RMK_E_DEGENERATE);
    RMK_CHECK_INT(t, rep.index, 0);
    for (i = 0u; i < 9u; i++) {
        RMK_CHECK(t, hv[i] == RMK_R(-7.0));
    }
}

/* ---------------------------------------------------------------- names */

static int bi_nonempty(const char *s) { return s != NULL && s[0] != '\0'; }

static void test_bad_codes_still_have_names(rmk_test *t)
{
    int c;
    for (c = -40; c <= 5; c++) {
        RMK_CHECK(t, bi_nonempty(rmk_status_str(c)));
    }
    RMK_CHECK(t, bi_nonempty(rmk_mesh2_fault_str((rmk_mesh2_fault)99)));
    RMK_CHECK(t, bi_nonempty(rmk_op_why_str((rmk_op_why)99)));
    RMK_CHECK(t, bi_nonempty(rmk_remesh_stop_str((rmk_remesh_stop)99)));
}

void suite_bad_inputs(rmk_test *t)
{
    RMK_TEST_RUN(t, test_bad_coincident_vertices_in_one_triangle_are_degenerate);
    RMK_TEST_RUN(t, test_bad_coincident_vertices_in_two_triangles_make_a_crack);
    RMK_TEST_RUN(t, test_bad_coincident_unused_copy_is_isolated);
    RMK_TEST_RUN(t, test_bad_largest_coordinate_is_accepted);
    RMK_TEST_RUN(t, test_bad_counts_above_capacity_are_refused_by_every_operation);
    RMK_TEST_RUN(t, test_bad_smooth_parameters_are_refused);
    RMK_TEST_RUN(t, test_bad_remesh_parameters_and_sizes_are_refused);
    RMK_TEST_RUN(t, test_bad_generate_parameters_are_refused);
    RMK_TEST_RUN(t, test_bad_project_mesh_parameters_and_phi_are_refused);
    RMK_TEST_RUN(t, test_bad_density_options_not_covered_elsewhere);
    RMK_TEST_RUN(t, test_bad_bsdf_cells_and_turn_angles_are_refused);
    RMK_TEST_RUN(t, test_bad_size_from_error_flat_triangle_is_degenerate);
    RMK_TEST_RUN(t, test_bad_codes_still_have_names);
}
