/* test_bsdf.c - the domain of a mesh given by its own boundary: distance
 * equal to a brute-force scan of the boundary segments, sign inside /
 * outside / in the hole, a local search, corners flagged; and the
 * projection of mesh vertices onto phi = 0, refused when it would invert. */
#include "fixtures.h"
#include "rmk_bsdf.h"
#include "rmk_geom.h"
#include "rmk_project.h"

#ifndef TB_VERBOSE
#define TB_VERBOSE 0
#endif

#define TB_PI 3.14159265358979323846

/* ------------------------------------------------------------ meshes */

static void tb_sincos(double x, double *s, double *c)
{
    double ts = x, tc = 1.0, ss = x, cc = 1.0;
    int k;
    while (x > TB_PI) { x -= 2.0 * TB_PI; }
    while (x < -TB_PI) { x += 2.0 * TB_PI; }
    ts = ss = x;
    for (k = 1; k <= 30; k++) {
        ts *= -x * x / ((2.0 * k) * (2.0 * k + 1.0));
        tc *= -x * x / ((2.0 * k - 1.0) * (2.0 * k));
        ss += ts;
        cc += tc;
    }
    *s = ss;
    *c = cc;
}

static double tb_abs(double x) { return x < 0.0 ? -x : x; }

/* [0,n]^2 grid minus the cells [h0,h1)^2, unused vertices dropped. */
static void tb_holed_grid(fx_arrays *a, unsigned n, unsigned h0, unsigned h1)
{
    static rmk_index remap[FX_MAX_V];
    size_t t, k = 0u, v;
    fx_grid(a, n, n);
    for (t = 0u; t < a->nt; t++) {
        size_t cell = t / 2u;
        unsigned i = (unsigned)(cell % n), j = (unsigned)(cell / n);
        if (i >= h0 && i < h1 && j >= h0 && j < h1) {
            continue;
        }
        a->tri[3u * k] = a->tri[3u * t];
        a->tri[3u * k + 1u] = a->tri[3u * t + 1u];
        a->tri[3u * k + 2u] = a->tri[3u * t + 2u];
        k++;
    }
    a->nt = k;
    for (v = 0u; v < a->nv; v++) {
        remap[v] = RMK_NONE;
    }
    for (t = 0u; t < 3u * a->nt; t++) {
        remap[a->tri[t]] = 0u;
    }
    k = 0u;
    for (v = 0u; v < a->nv; v++) {
        if (remap[v] != RMK_NONE) {
            remap[v] = (rmk_index)k;
            a->xy[2u * k] = a->xy[2u * v];
            a->xy[2u * k + 1u] = a->xy[2u * v + 1u];
            k++;
        }
    }
    a->nv = k;
    for (t = 0u; t < 3u * a->nt; t++) {
        a->tri[t] = remap[a->tri[t]];
    }
}

static void tb_tri(fx_arrays *a, size_t p, size_t q, size_t r)
{
    a->tri[3u * a->nt] = (rmk_index)p;
    a->tri[3u * a->nt + 1u] = (rmk_index)q;
    a->tri[3u * a->nt + 2u] = (rmk_index)r;
    a->nt++;
}

/* Rings k = k0..nr of m vertices at radius r(k), ring k rotated by k/2
 * sectors; with_centre adds the centre (k0 = 1, r(k) = k / nr), else an
 * annulus r(k) = r0 + (r1 - r0) k / nr from k = 0. */
static void tb_polar(fx_arrays *a, unsigned m, unsigned nr, int with_centre, double r0, double r1)
{
    unsigned k, j, k0 = with_centre ? 1u : 0u;
    size_t base = with_centre ? 1u : 0u;
    a->nv = 0u;
    a->nt = 0u;
    if (with_centre) {
        a->xy[0] = 0;
        a->xy[1] = 0;
        a->nv = 1u;
    }
    for (k = k0; k <= nr; k++) {
        double r = with_centre ? (double)k / nr : r0 + (r1 - r0) * k / nr;
        for (j = 0u; j < m; j++) {
            double s, c;
            tb_sincos(2.0 * TB_PI * ((double)j + 0.5 * k) / m, &s, &c);
            a->xy[2u * a->nv] = (rmk_real)(r * c);
            a->xy[2u * a->nv + 1u] = (rmk_real)(r * s);
            a->nv++;
        }
    }
#define TB_V(k, j) (base + (size_t)((k) - k0) * m + ((j) % m))
    if (with_centre) {
        for (j = 0u; j < m; j++) {
            tb_tri(a, 0u, TB_V(1u, j), TB_V(1u, j + 1u));
        }
    }
    for (k = k0; k < nr; k++) {
        for (j = 0u; j < m; j++) {
            tb_tri(a, TB_V(k, j), TB_V(k + 1u, j), TB_V(k, j + 1u));
            tb_tri(a, TB_V(k, j + 1u), TB_V(k + 1u, j), TB_V(k + 1u, j + 1u));
        }
    }
#undef TB_V
}

/* ------------------------------------------------------------ reference */

/* The documented segment formula, in rmk_real, written out again. */
static rmk_real tb_seg2(const rmk_real *p, const rmk_real *a, const rmk_real *b)
{
    rmk_real ex = b[0] - a[0], ey = b[1] - a[1];
    rmk_real wx = p[0] - a[0], wy = p[1] - a[1];
    rmk_real dot = wx * ex + wy * ey, len2 = ex * ex + ey * ey;
    rmk_real dx, dy;
    if (dot <= 0 || len2 == 0) {
        dx = wx; dy = wy;
    } else if (dot >= len2) {
        dx = p[0] - b[0]; dy = p[1] - b[1];
    } else {
        rmk_real t = dot / len2;
        dx = wx - t * ex; dy = wy - t * ey;
    }
    return dx * dx + dy * dy;
}

/* Unsigned distance to the mesh boundary by scanning every half-edge. */
static rmk_real tb_brute(const rmk_mesh2 *m, const rmk_real *p, size_t *ne)
{
    rmk_real best = RMK_REAL_MAX;
    size_t e, n = 0u;
    for (e = 0u; e < 3u * (size_t)m->nt; e++) {
        if (m->adj[e] == RMK_NONE) {
            rmk_index a = m->tri[e];
            rmk_index b = m->tri[e % 3u == 2u ? e - 2u : e + 1u];
            rmk_real d = tb_seg2(p, m->xy + 2u * (size_t)a, m->xy + 2u * (size_t)b);
            best = d < best ? d : best;
            n++;
        }
    }
    *ne = n;
    return rmk_sqrt(best);
}

static double tb_uniform(rmk_rng *r, double lo, double hi) { return lo + (hi - lo) * rmk_rng_unit(r); }

static rmk_arena tb_arena;
static rmk_mesh2 tb_mesh;
static rmk_bsdf tb_b;

/* ------------------------------------------------------------ tests */

static void test_boundary_sdf_equals_brute_force_on_a_square_with_a_hole(rmk_test *t)
{
    rmk_rng rng;
    size_t ne = 0u, ne_ref = 0u, mark;
    unsigned i, n = t->quick ? 1500u : 20000u, diff = 0u, wrong_sign = 0u, in_hole = 0u, in_dom = 0u;
    tb_holed_grid(&fx_a, 30u, 10u, 20u);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_arena, &tb_mesh, &fx_a, fx_a.nv, fx_a.nt), RMK_OK)) {
        return;
    }
    RMK_CHECK_INT(t, rmk_bsdf_boundary_edges(&tb_mesh, &ne), RMK_OK);
    RMK_CHECK_INT(t, ne, 4u * 30u + 4u * 10u);
    mark = rmk_arena_used(&tb_arena);
    if (!RMK_CHECK_INT(t, rmk_bsdf_build(&tb_b, &tb_mesh, &tb_arena, 4u * ne), RMK_OK)) {
        return;
    }
    RMK_CHECK_INT(t, rmk_arena_used(&tb_arena) - mark, RMK_BSDF_BYTES(ne, 4u * ne));
    RMK_CHECK(t, (size_t)tb_b.nx * tb_b.ny <= 4u * ne);
    rmk_rng_seed(&rng, 21u);
    for (i = 0u; i < n; i++) {
        rmk_real p[2], got, want;
        double x, y;
        int inside;
        if (i % 5u == 0u) { /* in the hole */
            p[0] = (rmk_real)tb_uniform(&rng, 10.0, 20.0);
            p[1] = (rmk_real)tb_uniform(&rng, 10.0, 20.0);
        } else if (i % 97u == 0u) { /* exactly on the boundary */
            p[0] = (rmk_real)(10u + rmk_rng_below(&rng, 11u));
            p[1] = RMK_R(10.0);
        } else {
            p[0] = (rmk_real)tb_uniform(&rng, -8.0, 38.0);
            p[1] = (rmk_real)tb_uniform(&rng, -8.0, 38.0);
        }
        got = rmk_bsdf_phi(p, &tb_b);
        want = tb_brute(&tb_mesh, p, &ne_ref);
        diff += (got < 0 ? -got : got) != want ? 1u : 0u;
        x = (double)p[0];
        y = (double)p[1];
        inside = x > 0.0 && x < 30.0 && y > 0.0 && y < 30.0 && !(x > 10.0 && x < 20.0 && y > 10.0 && y < 20.0);
        if (want == 0) {
            wrong_sign += got != 0 ? 1u : 0u;
        } else {
            wrong_sign += ((got < 0) != (inside != 0)) ? 1u : 0u;
        }
        in_hole += (x > 10.0 && x < 20.0 && y > 10.0 && y < 20.0) ? 1u : 0u;
        in_dom += inside ? 1u : 0u;
    }
    RMK_CHECK_INT(t, diff, 0);
    RMK_CHECK_INT(t, wrong_sign, 0);
    RMK_CHECK(t, in_hole > n / 10u && in_dom > n / 4u);
    RMK_CHECK_INT(t, tb_b.stats.queries, n);
    /* Local search: on average far fewer segments than a scan. */
    RMK_CHECK(t, tb_b.stats.segments_examined < (uint32_t)(n * (ne / 8u)));
    if (TB_VERBOSE) {
        rmk_test_puts("bsdf: ne "); rmk_test_putu(ne);
        rmk_test_puts(" grid "); rmk_test_putu(tb_b.nx); rmk_test_puts("x"); rmk_test_putu(tb_b.ny);
        rmk_test_puts(" mean segments/query "); rmk_test_putd((double)tb_b.stats.segments_examined / n, 2);
        rmk_test_puts(" mean cells/query "); rmk_test_putd((double)tb_b.stats.cells_visited / n, 2);
        rmk_test_puts(" max segments "); rmk_test_putu(tb_b.stats.max_segments); rmk_test_puts("\n");
    }
}

/* The copy is the domain: moving the mesh does not move phi. */
static void test_boundary_sdf_keeps_the_old_boundary_while_vertices_move(rmk_test *t)
{
    rmk_real p[2] = { RMK_R(-1.0), RMK_R(5.0) };
    rmk_real before, after;
    size_t v;
    tb_holed_grid(&fx_a, 30u, 10u, 20u);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_arena, &tb_mesh, &fx_a, fx_a.nv, fx_a.nt), RMK_OK) ||
        !RMK_CHECK_INT(t, rmk_bsdf_build(&tb_b, &tb_mesh, &tb_arena, 256u), RMK_OK)) {
        return;
    }
    before = rmk_bsdf_phi(p, &tb_b);
    for (v = 0u; v < 2u * (size_t)tb_mesh.nv; v++) {
        tb_mesh.xy[v] += RMK_R(0.25);
    }
    after = rmk_bsdf_phi(p, &tb_b);
    RMK_CHECK(t, before == RMK_R(1.0) && after == before);
}

static void test_boundary_sdf_on_an_annulus_is_exact_and_signed(rmk_test *t)
{
    rmk_rng rng;
    size_t ne = 0u, ne_ref;
    unsigned i, n = t->quick ? 1000u : 10000u, diff = 0u, wrong_sign = 0u, checked = 0u;
    double cmin = 0.0;
    tb_polar(&fx_a, 48u, 4u, 0, 1.0, 2.0);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_arena, &tb_mesh, &fx_a, fx_a.nv, fx_a.nt), RMK_OK)) {
        return;
    }
    RMK_CHECK_INT(t, rmk_bsdf_boundary_edges(&tb_mesh, &ne), RMK_OK);
    RMK_CHECK_INT(t, ne, 96u);
    if (!RMK_CHECK_INT(t, rmk_bsdf_build(&tb_b, &tb_mesh, &tb_arena, 2u * ne), RMK_OK)) {
        return;
    }
    {
        double s, c;
        tb_sincos(TB_PI / 48.0, &s, &c);
        cmin = c; /* the inscribed 48-gon lies between radius 2 cos(pi/48) and 2 */
    }
    rmk_rng_seed(&rng, 22u);
    for (i = 0u; i < n; i++) {
        rmk_real p[2], got, want;
        double r;
        p[0] = (rmk_real)tb_uniform(&rng, -3.0, 3.0);
        p[1] = (rmk_real)tb_uniform(&rng, -3.0, 3.0);
        got = rmk_bsdf_phi(p, &tb_b);
        want = tb_brute(&tb_mesh, p, &ne_ref);
        diff += (got < 0 ? -got : got) != want ? 1u : 0u;
        r = (double)p[0] * (double)p[0] + (double)p[1] * (double)p[1];
        r = (double)rmk_sqrt((rmk_real)r);
        if (r < cmin - 1e-3 || (r > 1.0 + 1e-3 && r < 2.0 * cmin - 1e-3) || r > 2.0 + 1e-3) {
            int inside = r > 1.0 && r < 2.0;
            wrong_sign += ((got < 0) != inside) ? 1u : 0u;
            checked++;
        }
    }
    RMK_CHECK_INT(t, diff, 0);
    RMK_CHECK_INT(t, wrong_sign, 0);
    RMK_CHECK(t, checked > n / 2u);
}

/* Near a sharp vertex (a 20 degree spike) the sign comes from the
 * vertex's pseudo-normal: the side of either edge's line would be wrong
 * in part of the vertex's region. */
static void test_boundary_sdf_sign_is_right_around_a_sharp_vertex(rmk_test *t)
{
    static const double v[6] = { 0.0, 0.0, 1.0, 0.0, 0.0, 0.36 };
    rmk_rng rng;
    unsigned i, n = t->quick ? 2000u : 20000u, wrong = 0u, vertex_hits = 0u;
    fx_a.nv = 3u;
    fx_a.nt = 1u;
    for (i = 0u; i < 6u; i++) {
        fx_a.xy[i] = (rmk_real)v[i];
    }
    fx_a.tri[0] = 0u; fx_a.tri[1] = 1u; fx_a.tri[2] = 2u;
    if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_arena, &tb_mesh, &fx_a, 3u, 1u), RMK_OK) ||
        !RMK_CHECK_INT(t, rmk_bsdf_build(&tb_b, &tb_mesh, &tb_arena, 16u), RMK_OK)) {
        return;
    }
    rmk_rng_seed(&rng, 25u);
    for (i = 0u; i < n; i++) {
        rmk_real p[2];
        rmk_bsdf_hit hit;
        double x, y;
        int inside;
        p[0] = (rmk_real)tb_uniform(&rng, 0.7, 1.3);
        p[1] = (rmk_real)tb_uniform(&rng, -0.3, 0.3);
        if (!RMK_CHECK_INT(t, rmk_bsdf_query(&tb_b, p, &hit), RMK_OK)) {
            return;
        }
        x = (double)p[0];
        y = (double)p[1];
        /* inside the triangle: y > 0, x > 0, below the hypotenuse */
        inside = y > 0.0 && x > 0.0 && 0.36 * x + y < 0.36;
        if (tb_abs((double)hit.phi) > 1e-6) {
            wrong += ((hit.phi < 0) != inside) ? 1u : 0u;
        }
        vertex_hits += hit.feature != 1u ? 1u : 0u;
    }
    RMK_CHECK_INT(t, wrong, 0);
    RMK_CHECK(t, vertex_hits > n / 4u);
}

static void test_corners_of_the_square_are_flagged_and_the_annulus_has_none(rmk_test *t)
{
    size_t n = 99u, v, flagged = 0u, right = 0u;
    tb_holed_grid(&fx_a, 30u, 10u, 20u);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_arena, &tb_mesh, &fx_a, fx_a.nv, fx_a.nt), RMK_OK)) {
        return;
    }
    RMK_CHECK_INT(t, rmk_bsdf_flag_corners(&tb_mesh, RMK_R(0.5235987755982988), &n), RMK_OK);
    RMK_CHECK_INT(t, n, 8);
    for (v = 0u; v < tb_mesh.nv; v++) {
        if ((tb_mesh.vflag[v] & RMK_VF_CORNER) != 0u) {
            rmk_real x = tb_mesh.xy[2u * v], y = tb_mesh.xy[2u * v + 1u];
            flagged++;
            right += ((x == 0 || x == 30 || x == 10 || x == 20) && (y == 0 || y == 30 || y == 10 || y == 20) &&
                      ((x == 10 || x == 20) == (y == 10 || y == 20))) ? 1u : 0u;
        }
    }
    RMK_CHECK_INT(t, flagged, 8);
    RMK_CHECK_INT(t, right, 8);
    /* A turn of 90 degrees is not above a 100 degree threshold. */
    RMK_CHECK_INT(t, rmk_bsdf_flag_corners(&tb_mesh, RMK_R(1.745), &n), RMK_OK);
    RMK_CHECK_INT(t, n, 0);
    RMK_CHECK_INT(t, rmk_bsdf_flag_corners(&tb_mesh, RMK_R(0.0), &n), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_bsdf_flag_corners(&tb_mesh, RMK_R(4.0), &n), RMK_E_ARG);
    /* The annulus turns by 7.5 degrees per vertex. */
    tb_polar(&fx_a, 48u, 4u, 0, 1.0, 2.0);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_arena, &tb_mesh, &fx_a, fx_a.nv, fx_a.nt), RMK_OK)) {
        return;
    }
    RMK_CHECK_INT(t, rmk_bsdf_flag_corners(&tb_mesh, RMK_R(0.5235987755982988), &n), RMK_OK);
    RMK_CHECK_INT(t, n, 0);
    RMK_CHECK_INT(t, rmk_bsdf_flag_corners(&tb_mesh, RMK_R(0.1), &n), RMK_OK); /* 5.7 degrees */
    RMK_CHECK_INT(t, n, 96);
}

static void test_boundary_sdf_build_refuses_and_takes_nothing(rmk_test *t)
{
    static uint64_t small[64];
    rmk_arena a;
    rmk_bsdf before;
    size_t used;
    unsigned char *p = (unsigned char *)&tb_b, *q = (unsigned char *)&before;
    size_t k, same = 1u;
    tb_polar(&fx_a, 48u, 4u, 0, 1.0, 2.0);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_arena, &tb_mesh, &fx_a, fx_a.nv, fx_a.nt), RMK_OK)) {
        return;
    }
    for (k = 0u; k < sizeof tb_b; k++) {
        p[k] = (unsigned char)(k * 7u);
    }
    for (k = 0u; k < sizeof tb_b; k++) {
        q[k] = p[k];
    }
    RMK_CHECK_INT(t, rmk_arena_init(&a, small, sizeof small), RMK_OK);
    RMK_CHECK_INT(t, rmk_bsdf_build(&tb_b, &tb_mesh, &a, 100u), RMK_E_NOMEM);
    RMK_CHECK_INT(t, rmk_arena_used(&a), 0);
    used = rmk_arena_used(&tb_arena);
    RMK_CHECK_INT(t, rmk_bsdf_build(&tb_b, &tb_mesh, &tb_arena, 0u), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_bsdf_build(NULL, &tb_mesh, &tb_arena, 10u), RMK_E_ARG);
    /* A broken boundary link (vtri of a boundary vertex not its boundary edge). */
    {
        size_t v = 0u;
        rmk_index keep;
        while (v < tb_mesh.nv && (tb_mesh.vflag[v] & RMK_VF_BOUNDARY) == 0u) {
            v++;
        }
        keep = tb_mesh.vtri[v];
        tb_mesh.vtri[v] = tb_mesh.adj[rmk_edge_prev(keep)];
        RMK_CHECK_INT(t, rmk_bsdf_build(&tb_b, &tb_mesh, &tb_arena, 10u), RMK_E_INVALID);
        RMK_CHECK_INT(t, rmk_bsdf_flag_corners(&tb_mesh, RMK_R(0.5), NULL), RMK_E_INVALID);
        tb_mesh.vtri[v] = keep;
    }
    RMK_CHECK_INT(t, rmk_arena_used(&tb_arena), used);
    for (k = 0u; k < sizeof tb_b; k++) {
        same = same && p[k] == q[k];
    }
    RMK_CHECK(t, same);
    {
        rmk_real pt[2] = { RMK_R(0.0), RMK_R(0.0) };
        rmk_bsdf_hit hit;
        volatile rmk_real z = RMK_R(0.0);
        RMK_CHECK_INT(t, rmk_bsdf_build(&tb_b, &tb_mesh, &tb_arena, 10u), RMK_OK);
        RMK_CHECK_INT(t, rmk_bsdf_query(&tb_b, pt, &hit), RMK_OK);
        RMK_CHECK(t, hit.phi > RMK_R(0.98) && hit.phi <= RMK_R(1.0)); /* in the hole */
        pt[0] = z / z;
        RMK_CHECK_INT(t, rmk_bsdf_query(&tb_b, pt, &hit), RMK_E_NONFINITE);
    }
}

/* ------------------------------------------------------------ projection */

static void test_projection_restores_a_perturbed_disc_boundary(rmk_test *t)
{
    rmk_geom_node nodes[1];
    rmk_geom g;
    rmk_sdf sdf;
    rmk_rng rng;
    rmk_project_params prm;
    rmk_project_mesh_report rep;
    rmk_mesh2_check_report cr;
    size_t v, nb = 0u, off = 0u;
    double worst = 0.0;
#if RMK_REAL_DOUBLE
    const rmk_real tol = RMK_R(1e-12);
#else
    const rmk_real tol = RMK_R(2e-6);
#endif
    tb_polar(&fx_a, 32u, 5u, 1, 0.0, 1.0);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_arena, &tb_mesh, &fx_a, fx_a.nv, fx_a.nt), RMK_OK)) {
        return;
    }
    rmk_geom_init(&g, nodes, 1u);
    rmk_geom_add_circle(&g, 0, 0, 1);
    rmk_geom_finish(&g, NULL);
    rmk_geom_sdf(&g, &sdf);
    rmk_rng_seed(&rng, 23u);
    for (v = 0u; v < tb_mesh.nv; v++) {
        if ((tb_mesh.vflag[v] & RMK_VF_BOUNDARY) != 0u) {
            rmk_real f = (rmk_real)(1.0 + tb_uniform(&rng, -0.03, 0.03));
            tb_mesh.xy[2u * v] *= f;
            tb_mesh.xy[2u * v + 1u] *= f;
            nb++;
        }
    }
    RMK_CHECK_INT(t, nb, 32);
    prm.h = RMK_R(0.2);
    prm.tol = tol;
    prm.max_iter = 3u;
    if (!RMK_CHECK_INT(t, rmk_project_mesh(&tb_mesh, &sdf, &prm, &tb_arena, &rep), RMK_OK)) {
        return;
    }
    RMK_CHECK_INT(t, rep.boundary_moved + rep.boundary_on, 32);
    RMK_CHECK_INT(t, rep.interior_moved, 0);
    RMK_CHECK_INT(t, rep.not_converged, 0);
    RMK_CHECK(t, rep.max_abs_phi <= tol);
    for (v = 0u; v < tb_mesh.nv; v++) {
        rmk_real d = rmk_geom_eval(&g, tb_mesh.xy + 2u * v);
        if ((tb_mesh.vflag[v] & RMK_VF_BOUNDARY) != 0u) {
            worst = tb_abs((double)d) > worst ? tb_abs((double)d) : worst;
            off += rmk_abs(d) > tol ? 1u : 0u;
        }
    }
    RMK_CHECK_INT(t, off, 0);
    RMK_CHECK_INT(t, rmk_mesh2_check(&tb_mesh, &cr), RMK_OK);
    if (TB_VERBOSE) { rmk_test_puts("disc projection max |phi| "); rmk_test_putd(worst * 1e15, 3); rmk_test_puts("e-15\n"); }
}

/* Boundary vertices pushed off the square-with-hole come back onto the
 * mesh's own old boundary; its corners stay where they are. */
static void test_projection_onto_the_mesh_boundary_keeps_corners(rmk_test *t)
{
    rmk_sdf sdf;
    rmk_rng rng;
    rmk_project_params prm;
    rmk_project_mesh_report rep;
    rmk_mesh2_check_report cr;
    size_t v, ncorner = 0u, off = 0u, corners_moved = 0u, moved = 0u;
#if RMK_REAL_DOUBLE
    const rmk_real tol = RMK_R(1e-10);
#else
    const rmk_real tol = RMK_R(2e-5);
#endif
    tb_holed_grid(&fx_a, 30u, 10u, 20u);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_arena, &tb_mesh, &fx_a, fx_a.nv, fx_a.nt), RMK_OK) ||
        !RMK_CHECK_INT(t, rmk_bsdf_build(&tb_b, &tb_mesh, &tb_arena, 512u), RMK_OK) ||
        !RMK_CHECK_INT(t, rmk_bsdf_flag_corners(&tb_mesh, RMK_R(0.5235987755982988), &ncorner), RMK_OK) ||
        !RMK_CHECK_INT(t, rmk_bsdf_sdf(&tb_b, &sdf), RMK_OK)) {
        return;
    }
    rmk_rng_seed(&rng, 24u);
    for (v = 0u; v < tb_mesh.nv; v++) {
        if ((tb_mesh.vflag[v] & RMK_VF_BOUNDARY) != 0u && (tb_mesh.vflag[v] & RMK_VF_CORNER) == 0u) {
            tb_mesh.xy[2u * v] += (rmk_real)tb_uniform(&rng, -0.2, 0.2);
            tb_mesh.xy[2u * v + 1u] += (rmk_real)tb_uniform(&rng, -0.2, 0.2);
        }
    }
    for (v = 0u; v < 2u * (size_t)tb_mesh.nv; v++) {
        fx_b.xy[v] = tb_mesh.xy[v];
    }
    prm.h = RMK_R(1.0);
    prm.tol = tol;
    prm.max_iter = 4u;
    if (!RMK_CHECK_INT(t, rmk_project_mesh(&tb_mesh, &sdf, &prm, &tb_arena, &rep), RMK_OK)) {
        return;
    }
    RMK_CHECK_INT(t, rep.skipped, 8);
    RMK_CHECK_INT(t, rep.not_converged, 0);
    for (v = 0u; v < tb_mesh.nv; v++) {
        int b = (tb_mesh.vflag[v] & RMK_VF_BOUNDARY) != 0u;
        int c = (tb_mesh.vflag[v] & RMK_VF_CORNER) != 0u;
        int m = tb_mesh.xy[2u * v] != fx_b.xy[2u * v] || tb_mesh.xy[2u * v + 1u] != fx_b.xy[2u * v + 1u];
        if (b) {
            off += rmk_abs(rmk_bsdf_phi(tb_mesh.xy + 2u * v, &tb_b)) > tol ? 1u : 0u;
        }
        corners_moved += (c && m) ? 1u : 0u;
        moved += (!b && m) ? 1u : 0u;
    }
    RMK_CHECK_INT(t, off, 0);
    RMK_CHECK_INT(t, corners_moved, 0);
    RMK_CHECK_INT(t, moved, 0); /* interior vertices were inside: untouched */
    RMK_CHECK_INT(t, rmk_mesh2_check(&tb_mesh, &cr), RMK_OK);
}

/* An interior vertex that left the domain is pulled back onto phi = 0;
 * fixed boundary vertices are skipped. */
static void test_projection_pulls_back_an_interior_vertex_that_left(rmk_test *t)
{
    rmk_geom_node nodes[1];
    rmk_geom g;
    rmk_sdf sdf;
    rmk_project_params prm = { RMK_R(0.1), RMK_R(1e-5), 4u };
    rmk_project_mesh_report rep;
    size_t v, w = RMK_NONE;
    tb_polar(&fx_a, 32u, 5u, 1, 0.0, 1.0);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_arena, &tb_mesh, &fx_a, fx_a.nv, fx_a.nt), RMK_OK)) {
        return;
    }
    rmk_geom_init(&g, nodes, 1u);
    rmk_geom_add_circle(&g, 0, 0, RMK_R(0.98));
    rmk_geom_finish(&g, NULL);
    rmk_geom_sdf(&g, &sdf);
    for (v = 0u; v < tb_mesh.nv; v++) {
        rmk_real *p = tb_mesh.xy + 2u * v;
        if ((tb_mesh.vflag[v] & RMK_VF_BOUNDARY) != 0u) {
            tb_mesh.vflag[v] |= RMK_VF_FIXED;
        } else if (w == RMK_NONE && p[0] * p[0] + p[1] * p[1] > RMK_R(0.63)) { /* a ring-4 vertex */
            w = v;
            p[0] *= RMK_R(0.99) / RMK_R(0.8);
            p[1] *= RMK_R(0.99) / RMK_R(0.8);
        }
    }
    if (!RMK_CHECK(t, w != RMK_NONE)) {
        return;
    }
    RMK_CHECK_INT(t, rmk_project_mesh(&tb_mesh, &sdf, &prm, &tb_arena, &rep), RMK_OK);
    RMK_CHECK_INT(t, rep.skipped, 32);
    RMK_CHECK_INT(t, rep.interior_moved, 1);
    RMK_CHECK_INT(t, rep.boundary_moved, 0);
    RMK_CHECK(t, rmk_abs(rmk_geom_eval(&g, tb_mesh.xy + 2u * w)) <= RMK_R(1e-5));
}

/* Projecting everything onto one line would flatten every triangle:
 * refused, and the mesh is bit-for-bit as before. */
static void test_projection_that_would_invert_is_refused_and_changes_nothing(rmk_test *t)
{
    rmk_geom_node nodes[1];
    rmk_geom g;
    rmk_sdf sdf;
    rmk_project_params prm = { RMK_R(0.1), RMK_R(1e-5), 4u };
    rmk_project_mesh_report rep;
    uint32_t h;
    size_t used;
    fx_grid(&fx_a, 2u, 1u);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&tb_arena, &tb_mesh, &fx_a, fx_a.nv, fx_a.nt), RMK_OK)) {
        return;
    }
    rmk_geom_init(&g, nodes, 1u);
    rmk_geom_add_box(&g, -1, -1, 3, RMK_R(-0.5));
    rmk_geom_finish(&g, NULL);
    rmk_geom_sdf(&g, &sdf);
    h = fx_mesh_hash(&tb_mesh);
    used = rmk_arena_used(&tb_arena);
    rep.skipped = 12345u;
    RMK_CHECK_INT(t, rmk_project_mesh(&tb_mesh, &sdf, &prm, &tb_arena, &rep), RMK_E_REFUSED);
    RMK_CHECK(t, fx_mesh_hash(&tb_mesh) == h);
    RMK_CHECK_INT(t, rmk_arena_used(&tb_arena), used);
    RMK_CHECK_INT(t, rep.skipped, 12345);
    /* With the far side fixed the rest moves down validly. */
    {
        size_t v;
        for (v = 0u; v < tb_mesh.nv; v++) {
            if (tb_mesh.xy[2u * v + 1u] == RMK_R(1.0)) {
                tb_mesh.vflag[v] |= RMK_VF_FIXED;
            }
        }
        RMK_CHECK_INT(t, rmk_project_mesh(&tb_mesh, &sdf, &prm, &tb_arena, &rep), RMK_OK);
        RMK_CHECK_INT(t, rep.boundary_moved, 3);
        RMK_CHECK_INT(t, rmk_arena_used(&tb_arena), used);
    }
}

void suite_bsdf(rmk_test *t)
{
    RMK_TEST_RUN(t, test_boundary_sdf_equals_brute_force_on_a_square_with_a_hole);
    RMK_TEST_RUN(t, test_boundary_sdf_keeps_the_old_boundary_while_vertices_move);
    RMK_TEST_RUN(t, test_boundary_sdf_on_an_annulus_is_exact_and_signed);
    RMK_TEST_RUN(t, test_boundary_sdf_sign_is_right_around_a_sharp_vertex);
    RMK_TEST_RUN(t, test_corners_of_the_square_are_flagged_and_the_annulus_has_none);
    RMK_TEST_RUN(t, test_boundary_sdf_build_refuses_and_takes_nothing);
    RMK_TEST_RUN(t, test_projection_restores_a_perturbed_disc_boundary);
    RMK_TEST_RUN(t, test_projection_onto_the_mesh_boundary_keeps_corners);
    RMK_TEST_RUN(t, test_projection_pulls_back_an_interior_vertex_that_left);
    RMK_TEST_RUN(t, test_projection_that_would_invert_is_refused_and_changes_nothing);
}
