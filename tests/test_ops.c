/* test_ops.c - the local operators one by one on small meshes: what each
 * does, each refusal rule (with the mesh byte for byte unchanged), and
 * slot reuse through the free lists. */
#include "fixtures.h"
#include "rmk_ops.h"

static rmk_arena arena;
static rmk_mesh2 mesh;

/* Loads nv points and nt triangles into `mesh` with some spare capacity. */
static int load(rmk_test *t, const rmk_real *xy, size_t nv, const rmk_index *tri, size_t nt,
                size_t max_v, size_t max_t)
{
    size_t i;
    fx_a.nv = nv;
    fx_a.nt = nt;
    for (i = 0u; i < 2u * nv; i++) {
        fx_a.xy[i] = xy[i];
    }
    for (i = 0u; i < 3u * nt; i++) {
        fx_a.tri[i] = tri[i];
    }
    return RMK_CHECK_INT(t, fx_mesh_from(&arena, &mesh, &fx_a, max_v, max_t), RMK_OK);
}

static int load_grid(rmk_test *t, unsigned nx, unsigned ny, size_t spare_v, size_t spare_t)
{
    fx_grid(&fx_a, nx, ny);
    return RMK_CHECK_INT(t, fx_mesh_from(&arena, &mesh, &fx_a, fx_a.nv + spare_v, fx_a.nt + spare_t),
                         RMK_OK);
}

/* The half-edge a -> b, or RMK_NONE. */
static rmk_index half_edge(rmk_index a, rmk_index b)
{
    size_t e;
    for (e = 0u; e < 3u * (size_t)mesh.nt; e++) {
        if (rmk_mesh2_triangle_live(&mesh, rmk_edge_tri((rmk_index)e)) && mesh.tri[e] == a &&
            rmk_edge_dest(&mesh, (rmk_index)e) == b) {
            return (rmk_index)e;
        }
    }
    return RMK_NONE;
}

static size_t live_triangles(void)
{
    size_t t;
    size_t n = 0u;
    for (t = 0u; t < (size_t)mesh.nt; t++) {
        n += rmk_mesh2_triangle_live(&mesh, (rmk_index)t) ? 1u : 0u;
    }
    return n;
}

static size_t live_vertices(void)
{
    size_t v;
    size_t n = 0u;
    for (v = 0u; v < (size_t)mesh.nv; v++) {
        n += rmk_mesh2_vertex_live(&mesh, (rmk_index)v) ? 1u : 0u;
    }
    return n;
}

static int valid(rmk_test *t)
{
    rmk_mesh2_check_report rep;
    int st = rmk_mesh2_check(&mesh, &rep);
    if (!RMK_CHECK_INT(t, st, RMK_OK)) {
        rmk_test_puts("    fault: ");
        rmk_test_puts(rmk_mesh2_fault_str(rep.fault));
        rmk_test_puts(" at ");
        rmk_test_putu(rep.where);
        rmk_test_puts("\n");
        return 0;
    }
    return 1;
}

/* Is there an edge between a and b (either direction)? */
static int has_edge(rmk_index a, rmk_index b)
{
    return half_edge(a, b) != RMK_NONE || half_edge(b, a) != RMK_NONE;
}

static void expect_fill_refused(rmk_test *t, rmk_index e, int status, rmk_op_why why);

/* ------------------------------------------------------------------ split */

/* 2 x 2 grid: vertex (i, j) is 3j + i; 4 is the centre. */
static void test_split_interior_edge_makes_four_triangles(rmk_test *t)
{
    rmk_index e;
    rmk_index v = RMK_NONE;
    rmk_op_why why = RMK_WHY_ARG;
    if (!load_grid(t, 2u, 2u, 1u, 2u)) return;
    mesh.h[0] = RMK_R(1.0);
    mesh.h[4] = RMK_R(2.0);
    e = half_edge(0u, 4u);
    RMK_CHECK(t, e != RMK_NONE && mesh.adj[e] != RMK_NONE);
    RMK_CHECK_INT(t, rmk_mesh2_split(&mesh, e, NULL, &v, &why), RMK_OK);
    RMK_CHECK_INT(t, why, RMK_WHY_NONE);
    RMK_CHECK_INT(t, v, 9);
    if (!valid(t)) return;
    RMK_CHECK_INT(t, live_triangles(), 10);
    RMK_CHECK_INT(t, live_vertices(), 10);
    RMK_CHECK(t, mesh.xy[2u * v] == RMK_R(0.5) && mesh.xy[2u * v + 1u] == RMK_R(0.5));
    RMK_CHECK(t, mesh.h[v] == RMK_R(1.5));
    RMK_CHECK_INT(t, mesh.vflag[v], 0);
    /* m is joined to both ends and both opposite vertices (1 and 3). */
    RMK_CHECK(t, has_edge(v, 0u) && has_edge(v, 4u) && has_edge(v, 1u) && has_edge(v, 3u));
    RMK_CHECK(t, !has_edge(0u, 4u));
    RMK_CHECK_INT(t, mesh.tri[e], 0); /* e keeps running from a, now to m */
    RMK_CHECK_INT(t, rmk_edge_dest(&mesh, e), v);
}

static rmk_real circle_phi(const rmk_real p[2], void *ctx)
{
    rmk_real r = *(const rmk_real *)ctx;
    return rmk_sqrt(p[0] * p[0] + p[1] * p[1]) - r;
}

static void test_split_boundary_edge_makes_two_and_flags_the_vertex(rmk_test *t)
{
    rmk_index e;
    rmk_index v = RMK_NONE;
    if (!load_grid(t, 2u, 2u, 1u, 1u)) return;
    e = half_edge(0u, 1u);
    RMK_CHECK(t, e != RMK_NONE && mesh.adj[e] == RMK_NONE);
    RMK_CHECK_INT(t, rmk_mesh2_split(&mesh, e, NULL, &v, NULL), RMK_OK);
    if (!valid(t)) return;
    RMK_CHECK_INT(t, live_triangles(), 9);
    RMK_CHECK(t, mesh.xy[2u * v] == RMK_R(0.5) && mesh.xy[2u * v + 1u] == RMK_R(0.0));
    RMK_CHECK_INT(t, mesh.vflag[v], RMK_VF_BOUNDARY);
    RMK_CHECK(t, mesh.adj[mesh.vtri[v]] == RMK_NONE); /* its link is the boundary half-edge */
    RMK_CHECK(t, has_edge(v, 4u));
}

/* A hexagon around its centre; the boundary is the unit circle. */
static const rmk_real hex_xy[14] = {
    0, 0, 1, 0, RMK_R(0.5), RMK_R(0.8660254037844386), RMK_R(-0.5), RMK_R(0.8660254037844386),
    -1, 0, RMK_R(-0.5), RMK_R(-0.8660254037844386), RMK_R(0.5), RMK_R(-0.8660254037844386)
};
static const rmk_index hex_tri[18] = { 0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 6, 0, 6, 1 };

static void test_split_projects_a_boundary_vertex_onto_the_domain(rmk_test *t)
{
    rmk_real r = RMK_R(1.0);
    rmk_sdf sdf;
    rmk_index v = RMK_NONE;
    rmk_real mid[2];
    sdf.phi = circle_phi;
    sdf.ctx = &r;
    if (!load(t, hex_xy, 7u, hex_tri, 6u, 8u, 7u)) return;
    RMK_CHECK_INT(t, rmk_mesh2_split(&mesh, half_edge(1u, 2u), &sdf, &v, NULL), RMK_OK);
    if (!valid(t)) return;
    mid[0] = mesh.xy[2u * v];
    mid[1] = mesh.xy[2u * v + 1u];
    RMK_CHECK_NEAR(t, circle_phi(mid, &r), 0.0, 1e-5);
    /* The midpoint of (1, 0) and (1/2, sqrt 3 / 2) pushed out along the bisector. */
    RMK_CHECK_NEAR(t, mid[0], 0.86602540378443865, 1e-5);
    RMK_CHECK_NEAR(t, mid[1], 0.5, 1e-5);
    RMK_CHECK_INT(t, mesh.vflag[v], RMK_VF_BOUNDARY);
}

static rmk_real line_phi(const rmk_real p[2], void *ctx)
{
    (void)ctx;
    return p[1] - RMK_R(0.5); /* "inside" below y = 0.5 */
}

static rmk_real nan_phi(const rmk_real p[2], void *ctx)
{
    rmk_real zero = *(const rmk_real *)ctx;
    (void)p;
    return zero / zero;
}

static rmk_real flat_phi(const rmk_real p[2], void *ctx)
{
    (void)p;
    (void)ctx;
    return RMK_R(1.0);
}

static void expect_split_refused(rmk_test *t, rmk_index e, const rmk_sdf *sdf, int status, rmk_op_why why)
{
    uint32_t h0 = fx_mesh_hash(&mesh);
    rmk_op_why got = RMK_WHY_NONE;
    rmk_index v = 12345u;
    RMK_CHECK_INT(t, rmk_mesh2_split(&mesh, e, sdf, &v, &got), status);
    RMK_CHECK_INT(t, got, why);
    RMK_CHECK(t, v == 12345u);
    RMK_CHECK(t, fx_mesh_hash(&mesh) == h0);
}

static void test_split_refuses_a_projection_that_inverts_and_bad_distance_functions(rmk_test *t)
{
    /* (a, b, c) with a flat apex: the boundary edge a -> b at y = 0, apex at
     * y = 0.1; projecting the midpoint up to y = 0.5 passes the apex. */
    static const rmk_real xy[6] = { -1, 0, 1, 0, 0, RMK_R(0.1) };
    static const rmk_index tri[3] = { 0, 1, 2 };
    rmk_real zero = RMK_R(0.0);
    rmk_sdf sdf;
    if (!load(t, xy, 3u, tri, 1u, 4u, 4u)) return;
    sdf.ctx = &zero;
    sdf.phi = line_phi;
    expect_split_refused(t, half_edge(0u, 1u), &sdf, RMK_E_REFUSED, RMK_WHY_INVERTS);
    sdf.phi = nan_phi;
    expect_split_refused(t, half_edge(0u, 1u), &sdf, RMK_E_NONFINITE, RMK_WHY_PROJECTION);
    sdf.phi = flat_phi;
    expect_split_refused(t, half_edge(0u, 1u), &sdf, RMK_E_REFUSED, RMK_WHY_PROJECTION);
    sdf.phi = NULL;
    expect_split_refused(t, half_edge(0u, 1u), &sdf, RMK_E_ARG, RMK_WHY_ARG);
    /* The same split without a distance function is fine. */
    RMK_CHECK_INT(t, rmk_mesh2_split(&mesh, half_edge(0u, 1u), NULL, NULL, NULL), RMK_OK);
    valid(t);
}

static void test_split_refuses_when_capacity_is_full(rmk_test *t)
{
    rmk_index interior;
    rmk_index boundary;
    /* Exactly full. */
    if (!load_grid(t, 2u, 2u, 0u, 0u)) return;
    interior = half_edge(0u, 4u);
    boundary = half_edge(0u, 1u);
    expect_split_refused(t, interior, NULL, RMK_E_CAPACITY, RMK_WHY_NO_VERTEX_SLOT);
    /* A vertex but no triangle. */
    if (!load_grid(t, 2u, 2u, 1u, 0u)) return;
    expect_split_refused(t, boundary, NULL, RMK_E_CAPACITY, RMK_WHY_NO_TRIANGLE_SLOT);
    /* One triangle: enough for a boundary edge, not for an interior one. */
    if (!load_grid(t, 2u, 2u, 1u, 1u)) return;
    expect_split_refused(t, interior, NULL, RMK_E_CAPACITY, RMK_WHY_NO_TRIANGLE_SLOT);
    RMK_CHECK_INT(t, rmk_mesh2_split(&mesh, boundary, NULL, NULL, NULL), RMK_OK);
    valid(t);
    expect_split_refused(t, interior, NULL, RMK_E_CAPACITY, RMK_WHY_NO_VERTEX_SLOT);
}

static void test_operators_refuse_bad_half_edges(rmk_test *t)
{
    uint32_t h0;
    rmk_op_why why = RMK_WHY_NONE;
    bool b = true;
    if (!load_grid(t, 2u, 2u, 4u, 4u)) return;
    /* Make a dead triangle: collapse the centre onto 1. */
    RMK_CHECK_INT(t, rmk_mesh2_collapse(&mesh, half_edge(4u, 1u), RMK_COLLAPSE_ORG, NULL, NULL), RMK_OK);
    RMK_CHECK(t, mesh.free_triangle != RMK_NONE);
    h0 = fx_mesh_hash(&mesh);
    {
        rmk_index bad[3];
        unsigned i;
        bad[0] = (rmk_index)(3u * mesh.nt);
        bad[1] = RMK_NONE;
        bad[2] = (rmk_index)(3u * mesh.free_triangle + 1u);
        for (i = 0u; i < 3u; i++) {
            RMK_CHECK_INT(t, rmk_mesh2_split(&mesh, bad[i], NULL, NULL, &why), RMK_E_INDEX);
            RMK_CHECK_INT(t, why, RMK_WHY_BAD_EDGE);
            RMK_CHECK_INT(t, rmk_mesh2_collapse(&mesh, bad[i], RMK_COLLAPSE_EITHER, NULL, &why), RMK_E_INDEX);
            RMK_CHECK_INT(t, why, RMK_WHY_BAD_EDGE);
            RMK_CHECK_INT(t, rmk_mesh2_flip(&mesh, bad[i], &why), RMK_E_INDEX);
            RMK_CHECK_INT(t, why, RMK_WHY_BAD_EDGE);
            RMK_CHECK_INT(t, rmk_mesh2_flip_wanted_delaunay(&mesh, bad[i], &b), RMK_E_INDEX);
            RMK_CHECK_INT(t, rmk_mesh2_flip_wanted_quality(&mesh, bad[i], RMK_R(0.0), &b), RMK_E_INDEX);
            RMK_CHECK_INT(t, rmk_mesh2_flip_if(&mesh, bad[i], RMK_FLIP_DELAUNAY, RMK_R(0.0), &b, &why), RMK_E_INDEX);
        }
    }
    RMK_CHECK_INT(t, rmk_mesh2_split(NULL, 0u, NULL, NULL, &why), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_mesh2_collapse(NULL, 0u, RMK_COLLAPSE_ORG, NULL, NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_mesh2_collapse(&mesh, 0u, (rmk_collapse_dir)7, NULL, &why), RMK_E_ARG);
    RMK_CHECK_INT(t, why, RMK_WHY_ARG);
    RMK_CHECK_INT(t, rmk_mesh2_flip(NULL, 0u, NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_mesh2_flip_wanted_quality(&mesh, 0u, RMK_R(-1.0), &b), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_mesh2_flip_wanted_delaunay(&mesh, 0u, NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_mesh2_flip_if(&mesh, 0u, (rmk_flip_rule)9, RMK_R(0.0), &b, NULL), RMK_E_ARG);
    RMK_CHECK(t, fx_mesh_hash(&mesh) == h0);
}

/* --------------------------------------------------------------- collapse */

static void expect_collapse_refused(rmk_test *t, rmk_index e, rmk_collapse_dir dir, rmk_op_why why)
{
    uint32_t h0 = fx_mesh_hash(&mesh);
    rmk_op_why got = RMK_WHY_NONE;
    rmk_index kept = 777u;
    RMK_CHECK(t, e != RMK_NONE);
    RMK_CHECK_INT(t, rmk_mesh2_collapse_check(&mesh, e, dir, &kept, &got), RMK_E_REFUSED);
    RMK_CHECK_INT(t, got, why);
    got = RMK_WHY_NONE;
    RMK_CHECK_INT(t, rmk_mesh2_collapse(&mesh, e, dir, &kept, &got), RMK_E_REFUSED);
    if (!RMK_CHECK_INT(t, got, why)) {
        rmk_test_puts("    got: ");
        rmk_test_puts(rmk_op_why_str(got));
        rmk_test_puts("\n");
    }
    RMK_CHECK(t, kept == 777u);
    RMK_CHECK(t, fx_mesh_hash(&mesh) == h0);
}

static void test_collapse_interior_vertex_onto_a_neighbour(rmk_test *t)
{
    rmk_index kept = RMK_NONE;
    rmk_index e;
    uint32_t h0;
    if (!load_grid(t, 2u, 2u, 0u, 0u)) return;
    e = half_edge(4u, 1u);
    h0 = fx_mesh_hash(&mesh);
    RMK_CHECK_INT(t, rmk_mesh2_collapse_check(&mesh, e, RMK_COLLAPSE_ORG, &kept, NULL), RMK_OK);
    RMK_CHECK_INT(t, kept, 1);
    RMK_CHECK(t, fx_mesh_hash(&mesh) == h0); /* the check only reads */
    kept = RMK_NONE;
    RMK_CHECK_INT(t, rmk_mesh2_collapse(&mesh, e, RMK_COLLAPSE_ORG, &kept, NULL), RMK_OK);
    RMK_CHECK_INT(t, kept, 1);
    if (!valid(t)) return;
    RMK_CHECK_INT(t, live_triangles(), 6);
    RMK_CHECK_INT(t, live_vertices(), 8);
    RMK_CHECK(t, !rmk_mesh2_vertex_live(&mesh, 4u));
    RMK_CHECK_INT(t, mesh.free_vertex, 4);
    RMK_CHECK(t, mesh.xy[2u] == RMK_R(1.0) && mesh.xy[3u] == RMK_R(0.0)); /* w did not move */
    RMK_CHECK(t, has_edge(1u, 8u) && has_edge(1u, 6u) && has_edge(1u, 3u) && has_edge(1u, 5u));
    /* Vertex 1 is still on the boundary with its link on it. */
    RMK_CHECK(t, (mesh.vflag[1] & RMK_VF_BOUNDARY) != 0u && mesh.adj[mesh.vtri[1]] == RMK_NONE);
}

/* The same edge named by its other half-edge with RMK_COLLAPSE_DEST. */
static void test_collapse_dest_and_either_pick_the_allowed_end(rmk_test *t)
{
    rmk_index kept = RMK_NONE;
    rmk_op_why why = RMK_WHY_ARG;
    if (!load_grid(t, 2u, 2u, 0u, 0u)) return;
    /* 1 -> 4: removing 1 (boundary) along an interior edge is refused, so
     * EITHER removes 4. */
    expect_collapse_refused(t, half_edge(1u, 4u), RMK_COLLAPSE_ORG, RMK_WHY_OFF_BOUNDARY);
    RMK_CHECK_INT(t, rmk_mesh2_collapse(&mesh, half_edge(1u, 4u), RMK_COLLAPSE_EITHER, &kept, &why), RMK_OK);
    RMK_CHECK_INT(t, kept, 1);
    RMK_CHECK_INT(t, why, RMK_WHY_NONE);
    valid(t);
    if (!load_grid(t, 2u, 2u, 0u, 0u)) return;
    RMK_CHECK_INT(t, rmk_mesh2_collapse(&mesh, half_edge(1u, 4u), RMK_COLLAPSE_DEST, &kept, NULL), RMK_OK);
    RMK_CHECK_INT(t, kept, 1);
    RMK_CHECK(t, !rmk_mesh2_vertex_live(&mesh, 4u));
    valid(t);
}

static void test_collapse_boundary_edge_slides_along_the_boundary(rmk_test *t)
{
    rmk_index e;
    rmk_index kept = RMK_NONE;
    if (!load_grid(t, 3u, 2u, 0u, 0u)) return; /* vertex (i, j) = 4j + i */
    e = half_edge(1u, 2u); /* bottom side, both ends boundary, not corners */
    RMK_CHECK(t, e != RMK_NONE && mesh.adj[e] == RMK_NONE);
    /* Remove dest(e) = 2 onto 1: the boundary half-edge runs kept -> removed. */
    RMK_CHECK_INT(t, rmk_mesh2_collapse(&mesh, e, RMK_COLLAPSE_DEST, &kept, NULL), RMK_OK);
    RMK_CHECK_INT(t, kept, 1);
    if (!valid(t)) return;
    RMK_CHECK_INT(t, live_triangles(), 11);
    RMK_CHECK(t, has_edge(1u, 3u));
    RMK_CHECK(t, (mesh.vflag[1] & RMK_VF_BOUNDARY) != 0u && mesh.adj[mesh.vtri[1]] == RMK_NONE);
    /* And the other way on the top side: org 9 onto dest 10? the top side
     * runs right to left (counter-clockwise): 10 -> 9. */
    e = half_edge(10u, 9u);
    RMK_CHECK(t, e != RMK_NONE && mesh.adj[e] == RMK_NONE);
    RMK_CHECK_INT(t, rmk_mesh2_collapse(&mesh, e, RMK_COLLAPSE_ORG, &kept, NULL), RMK_OK);
    RMK_CHECK_INT(t, kept, 9);
    valid(t);
}

static void test_collapse_refuses_corner_and_fixed_vertices(rmk_test *t)
{
    if (!load_grid(t, 2u, 2u, 0u, 0u)) return;
    mesh.vflag[0] |= RMK_VF_CORNER;
    mesh.vflag[4] |= RMK_VF_FIXED;
    expect_collapse_refused(t, half_edge(0u, 1u), RMK_COLLAPSE_ORG, RMK_WHY_CORNER);
    expect_collapse_refused(t, half_edge(4u, 1u), RMK_COLLAPSE_ORG, RMK_WHY_FIXED);
    expect_collapse_refused(t, half_edge(1u, 4u), RMK_COLLAPSE_DEST, RMK_WHY_FIXED);
    /* EITHER reports the reason for removing org(e) when both ends fail. */
    expect_collapse_refused(t, half_edge(0u, 4u), RMK_COLLAPSE_EITHER, RMK_WHY_CORNER);
    /* The corner can stay while its neighbour goes. */
    RMK_CHECK_INT(t, rmk_mesh2_collapse(&mesh, half_edge(0u, 1u), RMK_COLLAPSE_DEST, NULL, NULL), RMK_OK);
    valid(t);
}

static void test_collapse_refuses_to_pull_a_boundary_vertex_inside(rmk_test *t)
{
    if (!load_grid(t, 2u, 2u, 0u, 0u)) return;
    expect_collapse_refused(t, half_edge(1u, 4u), RMK_COLLAPSE_ORG, RMK_WHY_OFF_BOUNDARY);
    expect_collapse_refused(t, half_edge(4u, 3u), RMK_COLLAPSE_DEST, RMK_WHY_OFF_BOUNDARY);
}

/* 2 x 1 grid: every vertex on the boundary; 1 - 4 is an interior chord. */
static void test_collapse_refuses_an_interior_edge_between_boundary_vertices(rmk_test *t)
{
    rmk_index e;
    if (!load_grid(t, 2u, 1u, 0u, 0u)) return;
    e = half_edge(1u, 4u);
    if (e == RMK_NONE) e = half_edge(4u, 1u);
    RMK_CHECK(t, e != RMK_NONE && mesh.adj[e] != RMK_NONE);
    expect_collapse_refused(t, e, RMK_COLLAPSE_ORG, RMK_WHY_BOUNDARY_CHORD);
    expect_collapse_refused(t, e, RMK_COLLAPSE_DEST, RMK_WHY_BOUNDARY_CHORD);
    expect_collapse_refused(t, e, RMK_COLLAPSE_EITHER, RMK_WHY_BOUNDARY_CHORD);
}

/* Triangle (u, p, q) split by an inner vertex w: u and p share the
 * neighbour q, which is not opposite the edge u - p. */
static void test_collapse_refuses_when_the_link_condition_fails(rmk_test *t)
{
    static const rmk_real xy[8] = { 0, 0, 2, 0, 1, 2, 1, RMK_R(0.7) };
    static const rmk_index tri[9] = { 0, 1, 3, 1, 2, 3, 2, 0, 3 };
    if (!load(t, xy, 4u, tri, 3u, 4u, 3u)) return;
    expect_collapse_refused(t, half_edge(0u, 1u), RMK_COLLAPSE_ORG, RMK_WHY_LINK);
    expect_collapse_refused(t, half_edge(0u, 1u), RMK_COLLAPSE_EITHER, RMK_WHY_LINK);
    /* The inner vertex can go (its three triangles become one). */
    RMK_CHECK_INT(t, rmk_mesh2_collapse(&mesh, half_edge(3u, 0u), RMK_COLLAPSE_ORG, NULL, NULL), RMK_OK);
    if (!valid(t)) return;
    RMK_CHECK_INT(t, live_triangles(), 1);
    /* A lone triangle cannot lose anything: every edge is an ear. */
    {
        rmk_index e;
        for (e = 0u; e < 3u * (rmk_index)mesh.nt; e++) {
            if (rmk_mesh2_triangle_live(&mesh, rmk_edge_tri(e))) {
                expect_collapse_refused(t, e, RMK_COLLAPSE_ORG, RMK_WHY_LINK);
                expect_collapse_refused(t, e, RMK_COLLAPSE_DEST, RMK_WHY_LINK);
            }
        }
    }
}

static void test_collapse_refuses_to_invert_or_flatten(rmk_test *t)
{
    if (!load_grid(t, 2u, 2u, 0u, 0u)) return;
    /* Centre onto the corner 0: (1, 2, 4) would become (1, 2, 0), flat. */
    expect_collapse_refused(t, half_edge(4u, 0u), RMK_COLLAPSE_ORG, RMK_WHY_INVERTS);
    /* Push the centre so that moving it to 0 turns a triangle over. */
    mesh.xy[2u * 4u] = RMK_R(1.3);
    mesh.xy[2u * 4u + 1u] = RMK_R(1.2);
    RMK_CHECK_INT(t, rmk_mesh2_check(&mesh, NULL), RMK_OK);
    expect_collapse_refused(t, half_edge(4u, 0u), RMK_COLLAPSE_ORG, RMK_WHY_INVERTS);
}

/* A fan of 80 triangles around one centre, rim on the square [-1, 1]^2. */
static void test_operators_refuse_fans_above_the_degree_cap(rmk_test *t)
{
    unsigned n = 80u;
    unsigned i;
    fx_a.nv = n + 1u;
    fx_a.nt = n;
    fx_a.xy[0] = RMK_R(0.0);
    fx_a.xy[1] = RMK_R(0.0);
    for (i = 0u; i < n; i++) { /* 20 points per side, counter-clockwise from (1, -1) */
        rmk_real s = (rmk_real)(i % 20u) / RMK_R(10.0) - RMK_R(1.0);
        rmk_real *p = &fx_a.xy[2u * (i + 1u)];
        switch (i / 20u) {
        case 0u: p[0] = RMK_R(1.0); p[1] = s; break;
        case 1u: p[0] = -s; p[1] = RMK_R(1.0); break;
        case 2u: p[0] = RMK_R(-1.0); p[1] = -s; break;
        default: p[0] = s; p[1] = RMK_R(-1.0); break;
        }
        fx_a.tri[3u * i] = 0u;
        fx_a.tri[3u * i + 1u] = (rmk_index)(i + 1u);
        fx_a.tri[3u * i + 2u] = (rmk_index)((i + 1u) % n + 1u);
    }
    if (!RMK_CHECK_INT(t, fx_mesh_from(&arena, &mesh, &fx_a, fx_a.nv + 2u, fx_a.nt + 4u), RMK_OK)) return;
    expect_collapse_refused(t, half_edge(0u, 5u), RMK_COLLAPSE_ORG, RMK_WHY_DEGREE);
    /* (A rim vertex onto the centre fails earlier, by the boundary rule.) */
    expect_collapse_refused(t, half_edge(5u, 0u), RMK_COLLAPSE_ORG, RMK_WHY_OFF_BOUNDARY);
    /* Splits and flips need no long walk of both ends. */
    RMK_CHECK_INT(t, rmk_mesh2_split(&mesh, half_edge(0u, 5u), NULL, NULL, NULL), RMK_OK);
    valid(t);
    /* Without the last triangle the centre is a boundary vertex with a
     * notch between 80 = (0.9, -1) and 1 = (1, -1), and a fan of 79: the
     * fill's walk stops at the cap. */
    fx_a.nt = n - 1u;
    if (!RMK_CHECK_INT(t, fx_mesh_from(&arena, &mesh, &fx_a, fx_a.nv + 2u, fx_a.nt + 4u), RMK_OK)) return;
    expect_fill_refused(t, half_edge(0u, 1u), RMK_E_REFUSED, RMK_WHY_DEGREE);
}

/* ------------------------------------------------------------------- flip */

/* A thin quad: a = 0, b = 1 on the x axis, c = 2 above, d = 3 below. */
static const rmk_real thin_xy[8] = { 0, 0, 4, 0, 2, RMK_R(0.5), 2, RMK_R(-0.5) };
static const rmk_index thin_tri[6] = { 0, 1, 2, 1, 0, 3 };

static void expect_flip_refused(rmk_test *t, rmk_index e, rmk_op_why why)
{
    uint32_t h0 = fx_mesh_hash(&mesh);
    rmk_op_why got = RMK_WHY_NONE;
    RMK_CHECK(t, e != RMK_NONE);
    RMK_CHECK_INT(t, rmk_mesh2_flip(&mesh, e, &got), RMK_E_REFUSED);
    if (!RMK_CHECK_INT(t, got, why)) {
        rmk_test_puts("    got: ");
        rmk_test_puts(rmk_op_why_str(got));
        rmk_test_puts("\n");
    }
    RMK_CHECK(t, fx_mesh_hash(&mesh) == h0);
}

static void test_flip_delaunay_flips_a_non_delaunay_quad_once(rmk_test *t)
{
    rmk_index e;
    bool wanted = false;
    bool flipped = false;
    rmk_op_why why = RMK_WHY_ARG;
    if (!load(t, thin_xy, 4u, thin_tri, 2u, 4u, 2u)) return;
    e = half_edge(0u, 1u);
    RMK_CHECK_INT(t, rmk_mesh2_flip_wanted_delaunay(&mesh, e, &wanted), RMK_OK);
    RMK_CHECK(t, wanted);
    RMK_CHECK_INT(t, rmk_mesh2_flip_wanted_quality(&mesh, e, RMK_R(0.1), &wanted), RMK_OK);
    RMK_CHECK(t, wanted);
    RMK_CHECK_INT(t, rmk_mesh2_flip_if(&mesh, e, RMK_FLIP_DELAUNAY, RMK_R(0.0), &flipped, &why), RMK_OK);
    RMK_CHECK(t, flipped);
    RMK_CHECK_INT(t, why, RMK_WHY_NONE);
    if (!valid(t)) return;
    RMK_CHECK(t, has_edge(2u, 3u) && !has_edge(0u, 1u));
    /* The same slots, and the new edge is Delaunay: no flip back. */
    RMK_CHECK_INT(t, mesh.tri[e], 3);
    RMK_CHECK_INT(t, rmk_edge_dest(&mesh, e), 2);
    RMK_CHECK_INT(t, rmk_mesh2_flip_wanted_delaunay(&mesh, e, &wanted), RMK_OK);
    RMK_CHECK(t, !wanted);
    RMK_CHECK_INT(t, rmk_mesh2_flip_wanted_quality(&mesh, e, RMK_R(0.0), &wanted), RMK_OK);
    RMK_CHECK(t, !wanted);
    RMK_CHECK_INT(t, rmk_mesh2_flip_if(&mesh, e, RMK_FLIP_QUALITY, RMK_R(0.0), &flipped, &why), RMK_OK);
    RMK_CHECK(t, !flipped);
    RMK_CHECK_INT(t, why, RMK_WHY_NOT_WANTED);
    /* An unconditional flip is still valid and goes back. */
    RMK_CHECK_INT(t, rmk_mesh2_flip(&mesh, e, NULL), RMK_OK);
    valid(t);
    RMK_CHECK(t, has_edge(0u, 1u));
}

static void test_flip_quality_margin_decides(rmk_test *t)
{
    bool wanted = true;
    rmk_real before;
    rmk_real after;
    rmk_index e;
    if (!load(t, thin_xy, 4u, thin_tri, 2u, 4u, 2u)) return;
    e = half_edge(0u, 1u);
    before = rmk_min(rmk_tri_quality(&mesh.xy[0], &mesh.xy[2], &mesh.xy[4]),
                     rmk_tri_quality(&mesh.xy[2], &mesh.xy[0], &mesh.xy[6]));
    after = rmk_min(rmk_tri_quality(&mesh.xy[4], &mesh.xy[0], &mesh.xy[6]),
                    rmk_tri_quality(&mesh.xy[6], &mesh.xy[2], &mesh.xy[4]));
    RMK_CHECK(t, after > before);
    RMK_CHECK_INT(t, rmk_mesh2_flip_wanted_quality(&mesh, e, (after - before) * RMK_R(1.01), &wanted), RMK_OK);
    RMK_CHECK(t, !wanted);
    RMK_CHECK_INT(t, rmk_mesh2_flip_wanted_quality(&mesh, e, (after - before) * RMK_R(0.99), &wanted), RMK_OK);
    RMK_CHECK(t, wanted);
}

static void test_flip_refuses_boundary_edges(rmk_test *t)
{
    bool wanted = true;
    bool flipped = true;
    rmk_op_why why = RMK_WHY_ARG;
    if (!load(t, thin_xy, 4u, thin_tri, 2u, 4u, 2u)) return;
    expect_flip_refused(t, half_edge(1u, 2u), RMK_WHY_BOUNDARY_EDGE);
    RMK_CHECK_INT(t, rmk_mesh2_flip_wanted_delaunay(&mesh, half_edge(1u, 2u), &wanted), RMK_OK);
    RMK_CHECK(t, !wanted);
    RMK_CHECK_INT(t, rmk_mesh2_flip_if(&mesh, half_edge(1u, 2u), RMK_FLIP_DELAUNAY, RMK_R(0.0), &flipped, &why), RMK_OK);
    RMK_CHECK(t, !flipped);
    RMK_CHECK_INT(t, why, RMK_WHY_NOT_WANTED);
}

static void test_flip_refuses_non_convex_quads(rmk_test *t)
{
    /* b = 1 is a reflex corner of the quad a d b c. */
    static const rmk_real xy[8] = { 0, 0, 4, 0, 2, 1, 8, -1 };
    /* Exactly flat at b: c, b, d collinear. */
    static const rmk_real flat[8] = { 0, 0, 4, 0, 2, 1, 6, -1 };
    if (!load(t, xy, 4u, thin_tri, 2u, 4u, 2u)) return;
    expect_flip_refused(t, half_edge(0u, 1u), RMK_WHY_NOT_CONVEX);
    if (!load(t, flat, 4u, thin_tri, 2u, 4u, 2u)) return;
    expect_flip_refused(t, half_edge(0u, 1u), RMK_WHY_NOT_CONVEX);
    expect_flip_refused(t, half_edge(1u, 0u), RMK_WHY_NOT_CONVEX);
}

/* An inner vertex of degree 3: flipping one of its edges would make the
 * edge between the two opposite vertices twice. */
static void test_flip_refuses_to_duplicate_an_edge(rmk_test *t)
{
    static const rmk_real xy[8] = { 0, 0, 2, 0, 1, 2, 1, RMK_R(0.7) };
    static const rmk_index tri[9] = { 0, 1, 3, 1, 2, 3, 2, 0, 3 };
    if (!load(t, xy, 4u, tri, 3u, 4u, 3u)) return;
    expect_flip_refused(t, half_edge(3u, 0u), RMK_WHY_EDGE_EXISTS);
    expect_flip_refused(t, half_edge(1u, 3u), RMK_WHY_EDGE_EXISTS);
}

/* Flips keep links, boundary flags and adjacency right all over a grid. */
static void test_flip_every_interior_edge_of_a_grid(rmk_test *t)
{
    size_t e;
    unsigned flipped = 0u;
    if (!load_grid(t, 4u, 3u, 0u, 0u)) return;
    for (e = 0u; e < 3u * (size_t)mesh.nt; e++) {
        rmk_op_why why;
        int st = rmk_mesh2_flip(&mesh, (rmk_index)e, &why);
        if (st == RMK_OK) {
            flipped++;
            if (!valid(t)) return;
        } else {
            RMK_CHECK_INT(t, st, RMK_E_REFUSED);
        }
    }
    RMK_CHECK(t, flipped > 10u);
}

/* ------------------------------------------------------------ notch fill */

/* A fan around 0 = (0, 0) over 1 = (1, 0.1) ... 9 = (1, -0.1): the
 * boundary turns back at 0 by 11.4 degrees, a notch of the outside. With
 * `tris` < 8 only the first triangles. */
static int load_notch(rmk_test *t, size_t tris, size_t spare_t)
{
    static const rmk_real xy[20] = { 0, 0,  1, RMK_R(0.1), 1, 1, 0, 1, -1, 1,
                                     -1, 0, -1, -1, 0, -1, 1, -1, 1, RMK_R(-0.1) };
    static const rmk_index tri[24] = { 0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5,
                                       0, 5, 6, 0, 6, 7, 0, 7, 8, 0, 8, 9 };
    return load(t, xy, tris + 2u, tri, tris, tris + 2u, tris + spare_t);
}

static void expect_fill_refused(rmk_test *t, rmk_index e, int status, rmk_op_why why)
{
    uint32_t h0 = fx_mesh_hash(&mesh);
    rmk_op_why got = RMK_WHY_NONE;
    rmk_index tt = 12345u;
    RMK_CHECK_INT(t, rmk_mesh2_fill_notch(&mesh, e, &tt, &got), status);
    RMK_CHECK_INT(t, got, why);
    RMK_CHECK(t, tt == 12345u);
    RMK_CHECK(t, fx_mesh_hash(&mesh) == h0);
}

static void test_fill_notch_closes_the_fan(rmk_test *t)
{
    rmk_index tt = RMK_NONE;
    rmk_index b;
    if (!load_notch(t, 8u, 1u)) return;
    RMK_CHECK(t, (mesh.vflag[0] & RMK_VF_BOUNDARY) != 0u);
    RMK_CHECK(t, !has_edge(9u, 1u));
    RMK_CHECK_INT(t, rmk_mesh2_fill_notch(&mesh, half_edge(0u, 1u), &tt, NULL), RMK_OK);
    valid(t);
    RMK_CHECK_INT(t, (int64_t)live_triangles(), 9);
    RMK_CHECK(t, tt == 8u); /* the spare slot */
    RMK_CHECK(t, (mesh.vflag[0] & RMK_VF_BOUNDARY) == 0u);
    b = half_edge(9u, 1u);
    RMK_CHECK(t, b != RMK_NONE && mesh.adj[b] == RMK_NONE); /* the new boundary edge */
    RMK_CHECK(t, half_edge(1u, 0u) != RMK_NONE && half_edge(0u, 9u) != RMK_NONE);
    RMK_CHECK(t, (mesh.vflag[1] & RMK_VF_BOUNDARY) != 0u && (mesh.vflag[9] & RMK_VF_BOUNDARY) != 0u);
}

/* The 4 x 2 grid with a slit along y = 1 from x = 2 to the right side:
 * the cells above it use copies of (3, 1) and (4, 1) raised to y = 1.05
 * (15 and 16), so the tip is (2, 1) = 7. A fill at the tip and the
 * collapse of the short new edge, twice, zip the slit shut: the grid's
 * topology is back (15 vertices, 16 triangles, the 12 edges of the outer
 * boundary), the tip and the first merged vertex inside. */
static void test_fill_notch_and_collapse_zip_a_slit(rmk_test *t)
{
    rmk_real xy[34];
    rmk_index tri[48];
    size_t n = 0u;
    size_t k;
    unsigned i;
    unsigned j;
    rmk_index e;
    rmk_index kept = RMK_NONE;
    for (j = 0u; j <= 2u; j++) {
        for (i = 0u; i <= 4u; i++) {
            xy[2u * (5u * j + i)] = (rmk_real)i;
            xy[2u * (5u * j + i) + 1u] = (rmk_real)j;
        }
    }
    xy[30] = 3;
    xy[31] = RMK_R(1.05);
    xy[32] = 4;
    xy[33] = RMK_R(1.05);
    for (j = 0u; j < 2u; j++) {
        for (i = 0u; i < 4u; i++) {
            rmk_index a = (rmk_index)(5u * j + i);
            rmk_index b = (rmk_index)(a + 1u);
            rmk_index c = (rmk_index)(b + 5u);
            rmk_index d = (rmk_index)(a + 5u);
            if (j == 1u && i >= 2u) { /* above the slit: the raised copies */
                a = i == 2u ? a : 15u;
                b = i == 2u ? 15u : 16u;
            }
            tri[3u * n] = a;
            tri[3u * n + 1u] = b;
            tri[3u * n + 2u] = c;
            tri[3u * n + 3u] = a;
            tri[3u * n + 4u] = c;
            tri[3u * n + 5u] = d;
            n += 2u;
        }
    }
    if (!load(t, xy, 17u, tri, n, 17u, 18u)) return;
    RMK_CHECK(t, (mesh.vflag[7] & RMK_VF_BOUNDARY) != 0u);
    /* the tip 7: 8 -> 7 -> 15 */
    RMK_CHECK_INT(t, rmk_mesh2_fill_notch(&mesh, half_edge(7u, 15u), NULL, NULL), RMK_OK);
    valid(t);
    e = half_edge(8u, 15u);
    RMK_CHECK(t, e != RMK_NONE && mesh.adj[e] == RMK_NONE);
    RMK_CHECK_INT(t, rmk_mesh2_collapse(&mesh, e, RMK_COLLAPSE_ORG, &kept, NULL), RMK_OK);
    RMK_CHECK(t, kept == 15u);
    valid(t);
    /* the new tip 15: 9 -> 15 -> 16 */
    RMK_CHECK_INT(t, rmk_mesh2_fill_notch(&mesh, half_edge(15u, 16u), NULL, NULL), RMK_OK);
    valid(t);
    e = half_edge(9u, 16u);
    RMK_CHECK(t, e != RMK_NONE && mesh.adj[e] == RMK_NONE);
    RMK_CHECK_INT(t, rmk_mesh2_collapse(&mesh, e, RMK_COLLAPSE_ORG, &kept, NULL), RMK_OK);
    valid(t);
    RMK_CHECK_INT(t, (int64_t)live_vertices(), 15);
    RMK_CHECK_INT(t, (int64_t)live_triangles(), 16);
    RMK_CHECK(t, (mesh.vflag[7] & RMK_VF_BOUNDARY) == 0u && (mesh.vflag[15] & RMK_VF_BOUNDARY) == 0u);
    n = 0u;
    for (k = 0u; k < 3u * (size_t)mesh.nt; k++) {
        if (rmk_mesh2_triangle_live(&mesh, rmk_edge_tri((rmk_index)k)) && mesh.adj[k] == RMK_NONE) {
            n++;
        }
    }
    RMK_CHECK_INT(t, (int64_t)n, 12);
}

static void test_fill_notch_refusals_change_nothing(rmk_test *t)
{
    /* no free triangle slot */
    if (!load_notch(t, 8u, 0u)) return;
    expect_fill_refused(t, half_edge(0u, 1u), RMK_E_CAPACITY, RMK_WHY_NO_TRIANGLE_SLOT);
    /* a corner or a fixed vertex stays on the boundary */
    if (!load_notch(t, 8u, 1u)) return;
    mesh.vflag[0] = (uint8_t)(mesh.vflag[0] | RMK_VF_CORNER);
    expect_fill_refused(t, half_edge(0u, 1u), RMK_E_REFUSED, RMK_WHY_CORNER);
    mesh.vflag[0] = (uint8_t)((mesh.vflag[0] & ~RMK_VF_CORNER) | RMK_VF_FIXED);
    expect_fill_refused(t, half_edge(0u, 1u), RMK_E_REFUSED, RMK_WHY_FIXED);
    /* an interior half-edge, one past the triangle slots */
    if (!load_notch(t, 8u, 1u)) return;
    expect_fill_refused(t, half_edge(0u, 2u), RMK_E_ARG, RMK_WHY_ARG);
    expect_fill_refused(t, 3u * (size_t)mesh.nt, RMK_E_INDEX, RMK_WHY_BAD_EDGE);
    /* the outside wedge wider than pi: (0, 5, 1) would be clockwise */
    if (!load_notch(t, 4u, 1u)) return;
    expect_fill_refused(t, half_edge(0u, 1u), RMK_E_REFUSED, RMK_WHY_INVERTS);
    /* one triangle: its far ends are already joined */
    if (!load_notch(t, 1u, 1u)) return;
    expect_fill_refused(t, half_edge(0u, 1u), RMK_E_REFUSED, RMK_WHY_EDGE_EXISTS);
}

/* -------------------------------------------------------------- free list */

/* Collapses free slots; the splits after them take the freed slots (no
 * growth of nv / nt) until the lists are empty, then grow. */
static void test_splits_reuse_the_slots_collapses_freed(rmk_test *t)
{
    rmk_rng rng;
    unsigned collapsed = 0u;
    unsigned tries;
    rmk_index nv0;
    rmk_index nt0;
    size_t free_v = 0u;
    size_t free_t = 0u;
    size_t lv;
    size_t lt;
    rmk_rng_seed(&rng, 77u);
    if (!load_grid(t, 10u, 10u, 40u, 80u)) return;
    for (tries = 0u; tries < 2000u && collapsed < 30u; tries++) {
        rmk_index e = (rmk_index)rmk_rng_below(&rng, 3u * (uint32_t)mesh.nt);
        if (!rmk_mesh2_triangle_live(&mesh, rmk_edge_tri(e))) continue;
        if (rmk_mesh2_collapse(&mesh, e, RMK_COLLAPSE_EITHER, NULL, NULL) == RMK_OK) {
            collapsed++;
            if (!valid(t)) return;
        }
    }
    RMK_CHECK_INT(t, collapsed, 30);
    nv0 = mesh.nv;
    nt0 = mesh.nt;
    lv = live_vertices();
    lt = live_triangles();
    free_v = (size_t)nv0 - lv;
    free_t = (size_t)nt0 - lt;
    RMK_CHECK_INT(t, free_v, 30);
    RMK_CHECK(t, free_t >= 30u);
    /* Splits until both lists are empty: the high-water marks stay. */
    for (tries = 0u; tries < 4000u; tries++) {
        rmk_index e = (rmk_index)rmk_rng_below(&rng, 3u * (uint32_t)mesh.nt);
        bool interior;
        if (!rmk_mesh2_triangle_live(&mesh, rmk_edge_tri(e))) continue;
        interior = mesh.adj[e] != RMK_NONE;
        if (mesh.free_vertex == RMK_NONE || mesh.free_triangle == RMK_NONE) break;
        if (interior && mesh.adj[3u * (size_t)mesh.free_triangle] == RMK_NONE) continue; /* needs 2 */
        if (!RMK_CHECK_INT(t, rmk_mesh2_split(&mesh, e, NULL, NULL, NULL), RMK_OK)) return;
        if (!valid(t)) return;
        RMK_CHECK_INT(t, mesh.nv, nv0);
        RMK_CHECK_INT(t, mesh.nt, nt0);
    }
    RMK_CHECK(t, mesh.free_vertex == RMK_NONE || mesh.free_triangle == RMK_NONE);
    /* Now a split grows at least one high-water mark. */
    {
        rmk_index e = 0u;
        while (!rmk_mesh2_triangle_live(&mesh, rmk_edge_tri(e))) e++;
        RMK_CHECK_INT(t, rmk_mesh2_split(&mesh, e, NULL, NULL, NULL), RMK_OK);
        RMK_CHECK(t, mesh.nv > nv0 || mesh.nt > nt0);
        valid(t);
    }
}

void suite_ops(rmk_test *t)
{
    RMK_TEST_RUN(t, test_split_interior_edge_makes_four_triangles);
    RMK_TEST_RUN(t, test_split_boundary_edge_makes_two_and_flags_the_vertex);
    RMK_TEST_RUN(t, test_split_projects_a_boundary_vertex_onto_the_domain);
    RMK_TEST_RUN(t, test_split_refuses_a_projection_that_inverts_and_bad_distance_functions);
    RMK_TEST_RUN(t, test_split_refuses_when_capacity_is_full);
    RMK_TEST_RUN(t, test_operators_refuse_bad_half_edges);
    RMK_TEST_RUN(t, test_collapse_interior_vertex_onto_a_neighbour);
    RMK_TEST_RUN(t, test_collapse_dest_and_either_pick_the_allowed_end);
    RMK_TEST_RUN(t, test_collapse_boundary_edge_slides_along_the_boundary);
    RMK_TEST_RUN(t, test_collapse_refuses_corner_and_fixed_vertices);
    RMK_TEST_RUN(t, test_collapse_refuses_to_pull_a_boundary_vertex_inside);
    RMK_TEST_RUN(t, test_collapse_refuses_an_interior_edge_between_boundary_vertices);
    RMK_TEST_RUN(t, test_collapse_refuses_when_the_link_condition_fails);
    RMK_TEST_RUN(t, test_collapse_refuses_to_invert_or_flatten);
    RMK_TEST_RUN(t, test_operators_refuse_fans_above_the_degree_cap);
    RMK_TEST_RUN(t, test_flip_delaunay_flips_a_non_delaunay_quad_once);
    RMK_TEST_RUN(t, test_flip_quality_margin_decides);
    RMK_TEST_RUN(t, test_flip_refuses_boundary_edges);
    RMK_TEST_RUN(t, test_flip_refuses_non_convex_quads);
    RMK_TEST_RUN(t, test_flip_refuses_to_duplicate_an_edge);
    RMK_TEST_RUN(t, test_flip_every_interior_edge_of_a_grid);
    RMK_TEST_RUN(t, test_fill_notch_closes_the_fan);
    RMK_TEST_RUN(t, test_fill_notch_refusals_change_nothing);
    RMK_TEST_RUN(t, test_fill_notch_and_collapse_zip_a_slit);
    RMK_TEST_RUN(t, test_splits_reuse_the_slots_collapses_freed);
}
