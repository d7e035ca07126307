/* test_mesh2_check.c - the checker names each broken invariant and where. */
#include "fixtures.h"

static rmk_arena arena;
static rmk_mesh2 mesh;

/* A fresh 5 x 4 jitter-free grid in `mesh`. */
static int fresh(rmk_test *t)
{
    fx_grid(&fx_a, 5u, 4u);
    return RMK_CHECK_INT(t, fx_mesh_from(&arena, &mesh, &fx_a, fx_a.nv + 4u, fx_a.nt + 4u), RMK_OK);
}

static void expect_fault(rmk_test *t, rmk_mesh2_fault fault, size_t where)
{
    rmk_mesh2_check_report rep;
    RMK_CHECK_INT(t, rmk_mesh2_check(&mesh, &rep), RMK_E_INVALID);
    if (!RMK_CHECK_INT(t, rep.fault, fault)) {
        rmk_test_puts("    got fault: ");
        rmk_test_puts(rmk_mesh2_fault_str(rep.fault));
        rmk_test_puts("\n");
    }
    RMK_CHECK_INT(t, rep.where, where);
}

static void test_check_accepts_a_valid_mesh(rmk_test *t)
{
    rmk_mesh2_check_report rep;
    if (!fresh(t)) return;
    RMK_CHECK_INT(t, rmk_mesh2_check(&mesh, &rep), RMK_OK);
    RMK_CHECK_INT(t, rep.fault, RMK_MF_NONE);
    RMK_CHECK_INT(t, rmk_mesh2_check(NULL, &rep), RMK_E_ARG);
}

static void test_check_finds_counts_above_capacity(rmk_test *t)
{
    if (!fresh(t)) return;
    mesh.nt = (rmk_index)(mesh.max_triangles + 1u);
    expect_fault(t, RMK_MF_COUNTS, 0u);
}

static void test_check_finds_bad_and_repeated_corners(rmk_test *t)
{
    if (!fresh(t)) return;
    mesh.tri[3u * 7u + 1u] = (rmk_index)mesh.nv;
    expect_fault(t, RMK_MF_VERTEX_INDEX, 7u);
    if (!fresh(t)) return;
    mesh.tri[3u * 5u + 2u] = mesh.tri[3u * 5u];
    expect_fault(t, RMK_MF_REPEATED, 5u);
}

static void test_check_finds_an_inverted_triangle(rmk_test *t)
{
    rmk_index v;
    if (!fresh(t)) return;
    v = mesh.tri[3u * 12u];
    mesh.xy[2u * v] += RMK_R(3.0); /* drag a corner across */
    {
        rmk_mesh2_check_report rep;
        RMK_CHECK_INT(t, rmk_mesh2_check(&mesh, &rep), RMK_E_INVALID);
        RMK_CHECK_INT(t, rep.fault, RMK_MF_ORIENTATION);
    }
}

static void test_check_finds_broken_adjacency(rmk_test *t)
{
    rmk_index e;
    rmk_index o;
    size_t k;
    if (!fresh(t)) return;
    for (k = 0u; mesh.adj[k] == RMK_NONE; k++) {
    }
    e = (rmk_index)k;
    o = mesh.adj[e];
    mesh.adj[e] = (rmk_index)(3u * (size_t)mesh.nt + 1u);
    expect_fault(t, RMK_MF_ADJ_RANGE, e);
    mesh.adj[e] = e; /* itself */
    expect_fault(t, RMK_MF_ADJ_RANGE, e);
    mesh.adj[e] = o;
    mesh.adj[o] = RMK_NONE; /* one-sided */
    expect_fault(t, RMK_MF_ADJ_SYMMETRY, e);
    if (!fresh(t)) return;
    /* Point both half-edges of one interior edge to another pair's triangles. */
    {
        rmk_index e2;
        size_t k2;
        for (k2 = 0u; k2 < 3u * (size_t)mesh.nt; k2++) {
            if (mesh.adj[k2] != RMK_NONE && rmk_edge_tri(mesh.adj[k2]) != rmk_edge_tri(e) &&
                rmk_edge_tri((rmk_index)k2) != rmk_edge_tri(e) && rmk_edge_tri((rmk_index)k2) != rmk_edge_tri(o) &&
                rmk_edge_tri(mesh.adj[k2]) != rmk_edge_tri(o)) {
                break;
            }
        }
        e2 = (rmk_index)k2;
        {
            rmk_index o2 = mesh.adj[e2];
            size_t first = e < e2 ? e : e2;
            mesh.adj[e] = o2;
            mesh.adj[o2] = e;
            mesh.adj[e2] = o;
            mesh.adj[o] = e2;
            (void)first;
            {
                rmk_mesh2_check_report rep;
                RMK_CHECK_INT(t, rmk_mesh2_check(&mesh, &rep), RMK_E_INVALID);
                RMK_CHECK_INT(t, rep.fault, RMK_MF_ADJ_VERTICES);
            }
        }
    }
}

static void test_check_finds_bad_vertex_links(rmk_test *t)
{
    size_t v;
    if (!fresh(t)) return;
    mesh.vtri[3] = rmk_edge_next(mesh.vtri[3]); /* a half-edge that does not leave vertex 3 */
    expect_fault(t, RMK_MF_VTRI, 3u);
    if (!fresh(t)) return;
    mesh.vtri[2] = RMK_NONE;
    expect_fault(t, RMK_MF_VTRI, 2u);
    if (!fresh(t)) return;
    /* Boundary vertex 1 (bottom row) linked to an interior half-edge leaving it. */
    v = 1u;
    mesh.vtri[v] = rmk_edge_turn_ccw(&mesh, mesh.vtri[v]);
    RMK_CHECK(t, mesh.vtri[v] != RMK_NONE);
    expect_fault(t, RMK_MF_VTRI_BOUNDARY, v);
}

static void test_check_finds_wrong_boundary_flags(rmk_test *t)
{
    if (!fresh(t)) return;
    mesh.vflag[8] |= RMK_VF_BOUNDARY; /* vertex 8 = (2,1) is interior */
    expect_fault(t, RMK_MF_BOUNDARY_FLAG, 8u);
    if (!fresh(t)) return;
    mesh.vflag[0] = 0u;
    expect_fault(t, RMK_MF_BOUNDARY_FLAG, 0u);
}

static void test_check_finds_nonfinite_values(rmk_test *t)
{
    rmk_real zero = RMK_R(0.0);
    if (!fresh(t)) return;
    mesh.h[4] = zero / zero;
    expect_fault(t, RMK_MF_NONFINITE, 4u);
    if (!fresh(t)) return;
    mesh.xy[2u * 9u] = RMK_R(1.0) / zero;
    expect_fault(t, RMK_MF_NONFINITE, 9u);
}

static void test_check_finds_broken_free_lists(rmk_test *t)
{
    if (!fresh(t)) return;
    mesh.free_vertex = 5u; /* a live vertex on the free list */
    expect_fault(t, RMK_MF_FREE_LIST, 5u);
    if (!fresh(t)) return;
    mesh.free_triangle = 2u;
    expect_fault(t, RMK_MF_FREE_LIST, 2u);
    if (!fresh(t)) return;
    /* An extra dead vertex slot that no list holds. */
    mesh.vflag[mesh.nv] = RMK_VF_DELETED;
    mesh.nv++;
    expect_fault(t, RMK_MF_FREE_LIST, 0u);
    /* Put it on the list: valid again. */
    mesh.vtri[mesh.nv - 1u] = RMK_NONE;
    mesh.free_vertex = (rmk_index)(mesh.nv - 1u);
    RMK_CHECK_INT(t, rmk_mesh2_check(&mesh, NULL), RMK_OK);
}

/* A hexagon fan imported validly, then its ring stretched to 120-degree
 * steps: every triangle still turns counter-clockwise, the adjacency is
 * intact, but the fan winds around the centre twice. */
static void test_check_finds_a_fan_winding_twice(rmk_test *t)
{
    static const rmk_real hex[7][2] = { { 0, 0 }, { 2, 0 }, { 1, RMK_R(1.7320508075688772) },
                                        { -1, RMK_R(1.7320508075688772) }, { -2, 0 },
                                        { -1, RMK_R(-1.7320508075688772) }, { 1, RMK_R(-1.7320508075688772) } };
    static const rmk_real c120[6][2] = { { 1, 0 }, { RMK_R(-1.0), RMK_R(1.7320508075688772) },
                                         { RMK_R(-0.5), RMK_R(-0.8660254037844386) }, { 2, 0 },
                                         { RMK_R(-0.5), RMK_R(0.8660254037844386) },
                                         { RMK_R(-1.0), RMK_R(-1.7320508075688772) } };
    size_t i;
    fx_a.nv = 7u;
    fx_a.nt = 6u;
    for (i = 0u; i < 7u; i++) {
        fx_a.xy[2u * i] = hex[i][0];
        fx_a.xy[2u * i + 1u] = hex[i][1];
    }
    for (i = 0u; i < 6u; i++) {
        fx_a.tri[3u * i] = 0u;
        fx_a.tri[3u * i + 1u] = (rmk_index)(1u + i);
        fx_a.tri[3u * i + 2u] = (rmk_index)(1u + (i + 1u) % 6u);
    }
    if (!RMK_CHECK_INT(t, fx_mesh_from(&arena, &mesh, &fx_a, 7u, 6u), RMK_OK)) return;
    RMK_CHECK_INT(t, rmk_mesh2_check(&mesh, NULL), RMK_OK);
    for (i = 0u; i < 6u; i++) {
        mesh.xy[2u * (i + 1u)] = c120[i][0];
        mesh.xy[2u * (i + 1u) + 1u] = c120[i][1];
    }
    expect_fault(t, RMK_MF_WINDING, 0u);
}

/* The 5 x 4 grid has no boundary crossing. Its corner 0 moved to (3, -1):
 * its boundary edge to vertex 6 at (0, 1) crosses the boundary edge from
 * (1, 0) to (2, 0) at x = 1.5, and nothing else (its other edge ends at
 * (1, 0), a common vertex): one pair. Moved to (1.5, 0), on that edge:
 * the edge to (0, 1) touches it, one pair again. Back home: none. */
static void test_boundary_crossings_are_found(rmk_test *t)
{
    size_t pairs = 99u;
    if (!fresh(t)) return;
    RMK_CHECK_INT(t, rmk_mesh2_boundary_crossings(&mesh, &pairs), RMK_OK);
    RMK_CHECK_INT(t, pairs, 0u);
    mesh.xy[0] = RMK_R(3.0);
    mesh.xy[1] = RMK_R(-1.0);
    RMK_CHECK_INT(t, rmk_mesh2_boundary_crossings(&mesh, &pairs), RMK_OK);
    RMK_CHECK_INT(t, pairs, 1u);
    mesh.xy[0] = RMK_R(1.5);
    mesh.xy[1] = RMK_R(0.0);
    RMK_CHECK_INT(t, rmk_mesh2_boundary_crossings(&mesh, &pairs), RMK_OK);
    RMK_CHECK_INT(t, pairs, 1u);
    mesh.xy[0] = RMK_R(0.0);
    RMK_CHECK_INT(t, rmk_mesh2_boundary_crossings(&mesh, &pairs), RMK_OK);
    RMK_CHECK_INT(t, pairs, 0u);
    RMK_CHECK_INT(t, rmk_mesh2_boundary_crossings(NULL, &pairs), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_mesh2_boundary_crossings(&mesh, NULL), RMK_E_ARG);
}

void suite_mesh2_check(rmk_test *t)
{
    RMK_TEST_RUN(t, test_boundary_crossings_are_found);
    RMK_TEST_RUN(t, test_check_finds_a_fan_winding_twice);
    RMK_TEST_RUN(t, test_check_accepts_a_valid_mesh);
    RMK_TEST_RUN(t, test_check_finds_counts_above_capacity);
    RMK_TEST_RUN(t, test_check_finds_bad_and_repeated_corners);
    RMK_TEST_RUN(t, test_check_finds_an_inverted_triangle);
    RMK_TEST_RUN(t, test_check_finds_broken_adjacency);
    RMK_TEST_RUN(t, test_check_finds_bad_vertex_links);
    RMK_TEST_RUN(t, test_check_finds_wrong_boundary_flags);
    RMK_TEST_RUN(t, test_check_finds_nonfinite_values);
    RMK_TEST_RUN(t, test_check_finds_broken_free_lists);
}
