/* test_mesh2_import.c - init and import: exact memory, adjacency, and every
 * refusal leaving the mesh as it was. */
#include "fixtures.h"

static void test_init_takes_exactly_the_documented_bytes(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    static const size_t caps[][2] = { { 1u, 1u }, { 3u, 1u }, { 7u, 5u }, { 100u, 180u }, { 1001u, 1999u } };
    size_t i;
    for (i = 0u; i < sizeof caps / sizeof caps[0]; i++) {
        size_t before;
        RMK_CHECK_INT(t, rmk_arena_init(&a, fx_arena_buffer() + 8, FX_ARENA_BYTES - 8u), RMK_OK);
        RMK_CHECK(t, rmk_arena_alloc(&a, 8u * (i + 1u), 8u) != NULL); /* an arbitrary offset */
        before = rmk_arena_used(&a);
        RMK_CHECK_INT(t, rmk_mesh2_init(&m, &a, caps[i][0], caps[i][1]), RMK_OK);
        RMK_CHECK_INT(t, rmk_arena_used(&a) - before, RMK_MESH2_BYTES(caps[i][0], caps[i][1]));
        /* The arrays do not overlap and lie inside what was taken. */
        RMK_CHECK(t, (unsigned char *)m.xy >= fx_arena_buffer() + 8 + before);
        RMK_CHECK(t, (unsigned char *)(m.adj + 3u * caps[i][1]) <= fx_arena_buffer() + 8 + rmk_arena_used(&a));
        RMK_CHECK(t, m.nv == 0u && m.nt == 0u && m.free_vertex == RMK_NONE && m.free_triangle == RMK_NONE);
    }
}

static void test_init_refuses_bad_capacities_and_small_arenas(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    size_t need = RMK_MESH2_BYTES(10u, 12u);
    RMK_CHECK_INT(t, rmk_arena_init(&a, fx_arena_buffer(), need - 8u), RMK_OK);
    RMK_CHECK_INT(t, rmk_mesh2_init(NULL, &a, 10u, 12u), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_mesh2_init(&m, NULL, 10u, 12u), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_mesh2_init(&m, &a, 0u, 12u), RMK_E_CAPACITY);
    RMK_CHECK_INT(t, rmk_mesh2_init(&m, &a, 10u, 0u), RMK_E_CAPACITY);
    RMK_CHECK_INT(t, rmk_mesh2_init(&m, &a, RMK_MESH2_MAX_VERTICES + 1u, 12u), RMK_E_CAPACITY);
    RMK_CHECK_INT(t, rmk_mesh2_init(&m, &a, 10u, RMK_MESH2_MAX_TRIANGLES + 1u), RMK_E_CAPACITY);
    RMK_CHECK_INT(t, rmk_mesh2_init(&m, &a, 10u, 12u), RMK_E_NOMEM);
    RMK_CHECK_INT(t, rmk_arena_used(&a), 0);
    RMK_CHECK_INT(t, rmk_arena_init(&a, fx_arena_buffer(), need), RMK_OK);
    RMK_CHECK_INT(t, rmk_mesh2_init(&m, &a, 10u, 12u), RMK_OK);
    RMK_CHECK_INT(t, rmk_arena_left(&a), 0);
}

/* Vertices of the grid on the boundary: 2 (nx + ny). Triangles: 2 nx ny. */
static void test_import_grid_builds_valid_adjacency(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_mesh2_import_info info;
    rmk_mesh2_check_report rep;
    size_t v;
    size_t nb = 0u;
    size_t before;
    fx_grid(&fx_a, 7u, 5u);
    RMK_CHECK_INT(t, rmk_arena_init(&a, fx_arena_buffer(), FX_ARENA_BYTES), RMK_OK);
    RMK_CHECK_INT(t, rmk_mesh2_init(&m, &a, fx_a.nv, fx_a.nt), RMK_OK);
    before = rmk_arena_used(&a);
    RMK_CHECK_INT(t, rmk_mesh2_import(&m, &a, fx_a.xy, fx_a.nv, fx_a.tri, fx_a.nt, &info), RMK_OK);
    RMK_CHECK_INT(t, rmk_arena_used(&a), before); /* the scratch went back */
    RMK_CHECK_INT(t, rmk_arena_peak(&a) - before, RMK_MESH2_IMPORT_SCRATCH_BYTES(fx_a.nv, fx_a.nt));
    RMK_CHECK_INT(t, rmk_mesh2_check(&m, &rep), RMK_OK);
    RMK_CHECK_INT(t, m.nv, 48);
    RMK_CHECK_INT(t, m.nt, 70);
    RMK_CHECK_INT(t, info.reoriented, 0);
    RMK_CHECK_INT(t, info.boundary_edges, 2u * (7u + 5u));
    for (v = 0u; v < fx_a.nv; v++) {
        unsigned i = (unsigned)(v % 8u);
        unsigned j = (unsigned)(v / 8u);
        int on_boundary = (i == 0u || i == 7u || j == 0u || j == 5u);
        nb += (m.vflag[v] & RMK_VF_BOUNDARY) != 0u ? 1u : 0u;
        RMK_CHECK(t, ((m.vflag[v] & RMK_VF_BOUNDARY) != 0u) == (on_boundary != 0));
        RMK_CHECK(t, m.tri[m.vtri[v]] == (rmk_index)v);
    }
    RMK_CHECK_INT(t, nb, 2u * (7u + 5u));
}

/* Every interior edge has a neighbour that shares its two vertices. */
static void test_import_pairs_every_interior_edge(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    size_t e;
    size_t interior = 0u;
    fx_grid(&fx_a, 12u, 9u);
    RMK_CHECK_INT(t, fx_mesh_from(&a, &m, &fx_a, fx_a.nv, fx_a.nt), RMK_OK);
    for (e = 0u; e < 3u * (size_t)m.nt; e++) {
        rmk_index o = m.adj[e];
        if (o != RMK_NONE) {
            interior++;
            RMK_CHECK(t, m.tri[o] == m.tri[rmk_edge_next((rmk_index)e)] &&
                         m.tri[rmk_edge_next(o)] == m.tri[e]);
        }
    }
    /* 3 nt = 2 interior + boundary half-edges. */
    RMK_CHECK_INT(t, interior, 3u * (size_t)m.nt - 2u * (12u + 9u));
}

static void test_import_reorients_clockwise_triangles(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_mesh2_import_info info;
    size_t i;
    size_t flipped = 0u;
    fx_grid(&fx_a, 6u, 6u);
    for (i = 0u; i < fx_a.nt; i += 3u) {
        rmk_index tmp = fx_a.tri[3u * i + 1u];
        fx_a.tri[3u * i + 1u] = fx_a.tri[3u * i + 2u];
        fx_a.tri[3u * i + 2u] = tmp;
        flipped++;
    }
    RMK_CHECK_INT(t, rmk_arena_init(&a, fx_arena_buffer(), FX_ARENA_BYTES), RMK_OK);
    RMK_CHECK_INT(t, rmk_mesh2_init(&m, &a, fx_a.nv, fx_a.nt), RMK_OK);
    RMK_CHECK_INT(t, rmk_mesh2_import(&m, &a, fx_a.xy, fx_a.nv, fx_a.tri, fx_a.nt, &info), RMK_OK);
    RMK_CHECK_INT(t, info.reoriented, flipped);
    RMK_CHECK_INT(t, rmk_mesh2_check(&m, NULL), RMK_OK);
    for (i = 0u; i < fx_a.nt; i++) {
        RMK_CHECK(t, rmk_tri_area2(&m.xy[2u * m.tri[3u * i]], &m.xy[2u * m.tri[3u * i + 1u]],
                                   &m.xy[2u * m.tri[3u * i + 2u]]) > RMK_R(0.0));
    }
}

static void test_import_any_numbering_of_jittered_grids(rmk_test *t)
{
    rmk_rng rng;
    unsigned round;
    rmk_rng_seed(&rng, 2024u);
    for (round = 0u; round < (t->quick ? 4u : 30u); round++) {
        rmk_arena a;
        rmk_mesh2 m;
        rmk_mesh2_stats st;
        unsigned nx = 2u + rmk_rng_below(&rng, 28u);
        unsigned ny = 1u + rmk_rng_below(&rng, (unsigned)(FX_MAX_V / (nx + 1u)) - 1u);
        if (ny > 30u) {
            ny = 30u;
        }
        fx_grid(&fx_a, nx, ny);
        fx_jitter(&fx_a, nx, ny, &rng, 0.12); /* small enough to invert nothing */
        fx_shuffle(&fx_a, &rng);
        if (!RMK_CHECK_INT(t, fx_mesh_from(&a, &m, &fx_a, fx_a.nv + 3u, fx_a.nt + 5u), RMK_OK)) {
            return;
        }
        RMK_CHECK_INT(t, rmk_mesh2_check(&m, NULL), RMK_OK);
        RMK_CHECK_INT(t, rmk_mesh2_stats_compute(&m, &st), RMK_OK);
        RMK_CHECK_INT(t, st.boundary_edges, 2u * (nx + ny));
        RMK_CHECK_INT(t, st.triangles, 2u * nx * ny);
    }
}

/* Each malformed input gets its own status, points at the culprit, and the
 * mesh (holding a previous valid import) is byte for byte unchanged. */
static void expect_refusal(rmk_test *t, rmk_mesh2 *m, rmk_arena *a, const fx_arrays *in, int status,
                           size_t where, const char *name)
{
    rmk_mesh2_import_info info;
    uint32_t h0 = fx_mesh_hash(m);
    size_t used = rmk_arena_used(a);
    int st = rmk_mesh2_import(m, a, in->xy, in->nv, in->tri, in->nt, &info);
    if (!RMK_CHECK_INT(t, st, status) || !RMK_CHECK_INT(t, info.index, where)) {
        rmk_test_puts("    case: ");
        rmk_test_puts(name);
        rmk_test_puts("\n");
    }
    RMK_CHECK(t, fx_mesh_hash(m) == h0);
    RMK_CHECK_INT(t, rmk_arena_used(a), used);
    RMK_CHECK_INT(t, rmk_mesh2_check(m, NULL), RMK_OK);
}

static void test_import_refuses_each_malformed_input(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_real zero = RMK_R(0.0);
    fx_grid(&fx_b, 4u, 4u); /* the valid mesh that must survive */
    RMK_CHECK_INT(t, fx_mesh_from(&a, &m, &fx_b, 40u, 40u), RMK_OK);

    fx_grid(&fx_a, 4u, 4u);
    fx_a.xy[2u * 7u + 1u] = zero / zero;
    expect_refusal(t, &m, &a, &fx_a, RMK_E_NONFINITE, 7u, "NaN");
    fx_grid(&fx_a, 4u, 4u);
    fx_a.xy[2u * 3u] = RMK_R(1.0) / zero;
    expect_refusal(t, &m, &a, &fx_a, RMK_E_NONFINITE, 3u, "Inf");
    fx_grid(&fx_a, 4u, 4u);
    fx_a.xy[2u * 5u] = -RMK_MESH2_COORD_MAX * RMK_R(2.0);
    expect_refusal(t, &m, &a, &fx_a, RMK_E_RANGE, 5u, "huge coordinate");
    fx_grid(&fx_a, 4u, 4u);
    fx_a.tri[3u * 9u + 2u] = (rmk_index)fx_a.nv;
    expect_refusal(t, &m, &a, &fx_a, RMK_E_INDEX, 9u, "index = nv");
    fx_grid(&fx_a, 4u, 4u);
    fx_a.tri[3u * 4u + 1u] = fx_a.tri[3u * 4u];
    expect_refusal(t, &m, &a, &fx_a, RMK_E_REPEATED, 4u, "repeated index");
    fx_grid(&fx_a, 4u, 4u);
    fx_a.tri[3u * 6u] = 0u; fx_a.tri[3u * 6u + 1u] = 1u; fx_a.tri[3u * 6u + 2u] = 2u; /* collinear */
    expect_refusal(t, &m, &a, &fx_a, RMK_E_DEGENERATE, 6u, "zero area");
    /* A third triangle on the edge (0,1): apex below the grid. */
    fx_grid(&fx_a, 4u, 4u);
    fx_a.xy[2u * fx_a.nv] = RMK_R(0.5); fx_a.xy[2u * fx_a.nv + 1u] = RMK_R(-1.0);
    fx_a.xy[2u * fx_a.nv + 2u] = RMK_R(0.5); fx_a.xy[2u * fx_a.nv + 3u] = RMK_R(-2.0);
    fx_a.tri[3u * fx_a.nt] = 0u; fx_a.tri[3u * fx_a.nt + 1u] = (rmk_index)fx_a.nv; fx_a.tri[3u * fx_a.nt + 2u] = 1u;
    fx_a.tri[3u * fx_a.nt + 3u] = 0u; fx_a.tri[3u * fx_a.nt + 4u] = (rmk_index)(fx_a.nv + 1u); fx_a.tri[3u * fx_a.nt + 5u] = 1u;
    fx_a.nv += 2u;
    fx_a.nt += 2u;
    expect_refusal(t, &m, &a, &fx_a, RMK_E_NONMANIFOLD, fx_a.nt - 1u, "edge in three triangles");
    /* A triangle folded over its neighbour: both run the edge (0,1) the same way. */
    fx_a.nv = 4u;
    fx_a.nt = 2u;
    {
        static const rmk_real xy[8] = { 0, 0, 1, 0, RMK_R(0.5), 1, RMK_R(0.5), RMK_R(0.5) };
        static const rmk_index tri[6] = { 0, 1, 2, 0, 1, 3 };
        size_t i;
        for (i = 0u; i < 8u; i++) fx_a.xy[i] = xy[i];
        for (i = 0u; i < 6u; i++) fx_a.tri[i] = tri[i];
    }
    expect_refusal(t, &m, &a, &fx_a, RMK_E_FOLDED, 1u, "folded neighbour");
    /* The same triangle twice, in another corner order. */
    fx_a.nv = 3u;
    fx_a.nt = 2u;
    fx_a.tri[3] = 1u; fx_a.tri[4] = 2u; fx_a.tri[5] = 0u;
    expect_refusal(t, &m, &a, &fx_a, RMK_E_FOLDED, 1u, "duplicate triangle");
    /* Two squares touching at one corner (vertex 2 of the 2-wide strip). */
    fx_a.nv = 7u;
    fx_a.nt = 4u;
    {
        static const rmk_real xy[14] = { 0, 0, 1, 0, 1, 1, 0, 1, 2, 1, 2, 2, 1, 2 };
        static const rmk_index tri[12] = { 0, 1, 2, 0, 2, 3, 2, 4, 5, 2, 5, 6 };
        size_t i;
        for (i = 0u; i < 14u; i++) fx_a.xy[i] = xy[i];
        for (i = 0u; i < 12u; i++) fx_a.tri[i] = tri[i];
    }
    expect_refusal(t, &m, &a, &fx_a, RMK_E_NONMANIFOLD_VERTEX, 2u, "bow tie");
    /* Six triangles of 120 degrees each around vertex 0: every one turns
     * counter-clockwise, every edge is shared correctly, but the fan winds
     * around vertex 0 twice (the ring vertices alternate radius 1 and 2). */
    {
        /* cos/sin of k * 120 degrees, k = 0..5, radius 1, 2, 1, 2, 1, 2 */
        static const rmk_real c120[6][2] = { { 1, 0 }, { RMK_R(-1.0), RMK_R(1.7320508075688772) },
                                             { RMK_R(-0.5), RMK_R(-0.8660254037844386) }, { 2, 0 },
                                             { RMK_R(-0.5), RMK_R(0.8660254037844386) },
                                             { RMK_R(-1.0), RMK_R(-1.7320508075688772) } };
        size_t i;
        fx_a.nv = 7u;
        fx_a.nt = 6u;
        fx_a.xy[0] = 0;
        fx_a.xy[1] = 0;
        for (i = 0u; i < 6u; i++) {
            fx_a.xy[2u * (i + 1u)] = c120[i][0];
            fx_a.xy[2u * (i + 1u) + 1u] = c120[i][1];
            fx_a.tri[3u * i] = 0u;
            fx_a.tri[3u * i + 1u] = (rmk_index)(1u + i);
            fx_a.tri[3u * i + 2u] = (rmk_index)(1u + (i + 1u) % 6u);
        }
        for (i = 0u; i < 6u; i++) { /* the premise: each triangle is counter-clockwise */
            RMK_CHECK_INT(t, rmk_orient2d(&fx_a.xy[0], &fx_a.xy[2u * fx_a.tri[3u * i + 1u]],
                                          &fx_a.xy[2u * fx_a.tri[3u * i + 2u]]), 1);
        }
    }
    expect_refusal(t, &m, &a, &fx_a, RMK_E_FOLDED_VERTEX, 0u, "fan winding twice");
    fx_grid(&fx_a, 4u, 4u);
    fx_a.xy[2u * fx_a.nv] = RMK_R(9.0);
    fx_a.xy[2u * fx_a.nv + 1u] = RMK_R(9.0);
    fx_a.nv += 1u;
    expect_refusal(t, &m, &a, &fx_a, RMK_E_ISOLATED, fx_a.nv - 1u, "isolated vertex");
    fx_grid(&fx_a, 7u, 6u);
    expect_refusal(t, &m, &a, &fx_a, RMK_E_CAPACITY, 0u, "over capacity");
    fx_grid(&fx_a, 4u, 4u); /* control: the valid input itself is accepted */
    expect_refusal(t, &m, &a, &fx_a, RMK_OK, 0u, "control: valid input");
}

static void test_import_refuses_null_and_empty_input(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    fx_grid(&fx_a, 2u, 2u);
    RMK_CHECK_INT(t, fx_mesh_from(&a, &m, &fx_a, 9u, 8u), RMK_OK);
    RMK_CHECK_INT(t, rmk_mesh2_import(NULL, &a, fx_a.xy, 9u, fx_a.tri, 8u, NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_mesh2_import(&m, NULL, fx_a.xy, 9u, fx_a.tri, 8u, NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_mesh2_import(&m, &a, NULL, 9u, fx_a.tri, 8u, NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_mesh2_import(&m, &a, fx_a.xy, 9u, NULL, 8u, NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_mesh2_import(&m, &a, fx_a.xy, 0u, fx_a.tri, 8u, NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_mesh2_import(&m, &a, fx_a.xy, 9u, fx_a.tri, 0u, NULL), RMK_E_ARG);
}

/* With one byte less than the documented scratch, import refuses with
 * RMK_E_NOMEM and changes nothing; with exactly the scratch it succeeds. */
static void test_import_needs_exactly_the_documented_scratch(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    size_t mesh_bytes;
    size_t scratch;
    uint32_t h0;
    fx_grid(&fx_a, 9u, 7u);
    mesh_bytes = RMK_MESH2_BYTES(fx_a.nv, fx_a.nt);
    scratch = RMK_MESH2_IMPORT_SCRATCH_BYTES(fx_a.nv, fx_a.nt);
    RMK_CHECK_INT(t, rmk_arena_init(&a, fx_arena_buffer(), mesh_bytes + scratch - 1u), RMK_OK);
    RMK_CHECK_INT(t, rmk_mesh2_init(&m, &a, fx_a.nv, fx_a.nt), RMK_OK);
    m.nv = 0u;
    h0 = fx_mesh_hash(&m);
    RMK_CHECK_INT(t, rmk_mesh2_import(&m, &a, fx_a.xy, fx_a.nv, fx_a.tri, fx_a.nt, NULL), RMK_E_NOMEM);
    RMK_CHECK(t, fx_mesh_hash(&m) == h0);
    RMK_CHECK_INT(t, rmk_arena_used(&a), mesh_bytes);
    RMK_CHECK_INT(t, rmk_arena_init(&a, fx_arena_buffer(), mesh_bytes + scratch), RMK_OK);
    RMK_CHECK_INT(t, rmk_mesh2_init(&m, &a, fx_a.nv, fx_a.nt), RMK_OK);
    RMK_CHECK_INT(t, rmk_mesh2_import(&m, &a, fx_a.xy, fx_a.nv, fx_a.tri, fx_a.nt, NULL), RMK_OK);
    RMK_CHECK_INT(t, rmk_mesh2_check(&m, NULL), RMK_OK);
}

void suite_mesh2_import(rmk_test *t)
{
    RMK_TEST_RUN(t, test_init_takes_exactly_the_documented_bytes);
    RMK_TEST_RUN(t, test_init_refuses_bad_capacities_and_small_arenas);
    RMK_TEST_RUN(t, test_import_grid_builds_valid_adjacency);
    RMK_TEST_RUN(t, test_import_pairs_every_interior_edge);
    RMK_TEST_RUN(t, test_import_reorients_clockwise_triangles);
    RMK_TEST_RUN(t, test_import_any_numbering_of_jittered_grids);
    RMK_TEST_RUN(t, test_import_refuses_each_malformed_input);
    RMK_TEST_RUN(t, test_import_refuses_null_and_empty_input);
    RMK_TEST_RUN(t, test_import_needs_exactly_the_documented_scratch);
}
