/*
 * test_smooth.c - one spring iteration (kernel/rmk_smooth.h): it never
 * inverts a triangle, holds fixed and corner nodes, keeps boundary nodes
 * on phi = 0, gives the same bits whatever the budget slices, and refuses
 * bad input without touching the mesh.
 */
#include "fixtures.h"
#include "rmk_smooth.h"

static rmk_arena ts_arena;
static rmk_mesh2 ts_mesh;
static rmk_real ts_xy0[2u * FX_MAX_V];

/* The square [0, n]^2 as a signed distance (exact inside and on the sides). */
static rmk_real ts_square(const rmk_real p[2], void *ctx)
{
    rmk_real n = *(const rmk_real *)ctx;
    rmk_real dx = p[0] < n - p[0] ? -p[0] : p[0] - n;
    rmk_real dy = p[1] < n - p[1] ? -p[1] : p[1] - n;
    return dx > dy ? dx : dy;
}

/* A jittered n x n grid with sizes that vary by 4x, corners flagged. */
static int ts_setup(unsigned n, uint32_t seed, double jitter)
{
    rmk_rng rng;
    size_t v;
    int st;
    rmk_rng_seed(&rng, seed);
    fx_grid(&fx_a, n, n);
    fx_jitter(&fx_a, n, n, &rng, jitter);
    st = fx_mesh_from(&ts_arena, &ts_mesh, &fx_a, fx_a.nv, fx_a.nt);
    if (st != RMK_OK) {
        return st;
    }
    for (v = 0u; v < fx_a.nv; v++) {
        ts_mesh.h[v] = (rmk_real)(0.5 + 1.5 * rmk_rng_unit(&rng));
    }
    ts_mesh.vflag[0] |= RMK_VF_CORNER;
    ts_mesh.vflag[n] |= RMK_VF_CORNER;
    ts_mesh.vflag[(size_t)n * (n + 1u)] |= RMK_VF_CORNER;
    ts_mesh.vflag[(size_t)(n + 1u) * (n + 1u) - 1u] |= RMK_VF_CORNER;
    return RMK_OK;
}

#define R0_TS RMK_R(0.0)

static rmk_real ts_inf(void)
{
    volatile double x = 1e300;
    return (rmk_real)(x * x);
}

static void ts_save(void)
{
    size_t i;
    for (i = 0u; i < 2u * (size_t)ts_mesh.nv; i++) {
        ts_xy0[i] = ts_mesh.xy[i];
    }
}

static void test_spring_iterations_never_invert_a_triangle(rmk_test *t)
{
    static const rmk_real dts[3] = {RMK_R(0.2), RMK_R(0.6), RMK_R(1.0)};
    unsigned n = t->quick ? 8u : 14u;
    unsigned it;
    unsigned k;
    size_t held = 0u;
    size_t shortened = 0u;
    rmk_real side = (rmk_real)n;
    rmk_sdf sdf;
    sdf.phi = ts_square;
    sdf.ctx = &side;
    for (k = 0u; k < 3u; k++) {
        rmk_smooth_params prm;
        if (!RMK_CHECK_INT(t, ts_setup(n, 11u + k, 0.14), RMK_OK)) {
            return;
        }
        rmk_smooth_defaults(&prm);
        prm.dt = dts[k];
        prm.fscale = RMK_R(2.0); /* strong pushes: many moves must be cut */
        prm.sdf = &sdf;
        for (it = 0u; it < 20u; it++) {
            rmk_smooth_report rep;
            rmk_mesh2_stats stats;
            if (!RMK_CHECK_INT(t, rmk_smooth_iteration(&ts_mesh, &ts_arena, &prm, &rep), RMK_OK)) {
                return;
            }
            RMK_CHECK_INT(t, rmk_mesh2_check(&ts_mesh, NULL), RMK_OK);
            rmk_mesh2_stats_compute(&ts_mesh, &stats);
            RMK_CHECK_INT(t, stats.inverted + stats.degenerate, 0);
            held += rep.held;
            shortened += rep.shortened;
        }
    }
    /* The guard really worked: some moves had to be shortened or refused. */
    RMK_CHECK(t, held + shortened > 0u);
}

static void test_fixed_and_corner_nodes_do_not_move_boundary_stays_on_phi_zero(rmk_test *t)
{
    unsigned n = 8u;
    unsigned it;
    size_t v;
    rmk_real side = (rmk_real)n;
    rmk_sdf sdf;
    rmk_smooth_params prm;
    sdf.phi = ts_square;
    sdf.ctx = &side;
    if (!RMK_CHECK_INT(t, ts_setup(n, 5u, 0.1), RMK_OK)) {
        return;
    }
    for (v = 0u; v < (size_t)ts_mesh.nv; v += 7u) {
        ts_mesh.vflag[v] |= RMK_VF_FIXED;
    }
    ts_save();
    rmk_smooth_defaults(&prm);
    prm.sdf = &sdf;
    for (it = 0u; it < 10u; it++) {
        RMK_CHECK_INT(t, rmk_smooth_iteration(&ts_mesh, &ts_arena, &prm, NULL), RMK_OK);
    }
    for (v = 0u; v < (size_t)ts_mesh.nv; v++) {
        uint8_t f = ts_mesh.vflag[v];
        if ((f & (RMK_VF_FIXED | RMK_VF_CORNER)) != 0u) {
            RMK_CHECK(t, ts_mesh.xy[2u * v] == ts_xy0[2u * v] &&
                             ts_mesh.xy[2u * v + 1u] == ts_xy0[2u * v + 1u]);
        } else if ((f & RMK_VF_BOUNDARY) != 0u) {
            rmk_real d = ts_square(&ts_mesh.xy[2u * v], &side);
            RMK_CHECK(t, d <= RMK_R(1e-5) * side && d >= -RMK_R(1e-5) * side);
        }
    }
    RMK_CHECK_INT(t, rmk_mesh2_check(&ts_mesh, NULL), RMK_OK);
}

static void test_budget_slices_give_the_same_bits_as_one_call(rmk_test *t)
{
    unsigned n = 6u;
    rmk_real side = (rmk_real)n;
    rmk_sdf sdf;
    rmk_smooth_params prm;
    rmk_smooth s;
    rmk_smooth_report rep;
    uint32_t h_one;
    size_t calls = 0u;
    int st;
    sdf.phi = ts_square;
    sdf.ctx = &side;
    rmk_smooth_defaults(&prm);
    prm.sdf = &sdf;
    if (!RMK_CHECK_INT(t, ts_setup(n, 9u, 0.14), RMK_OK)) {
        return;
    }
    RMK_CHECK_INT(t, rmk_smooth_iteration(&ts_mesh, &ts_arena, &prm, &rep), RMK_OK);
    h_one = fx_mesh_hash(&ts_mesh);
    RMK_CHECK_INT(t, rep.units, 2u * ts_mesh.nv + 7u * ts_mesh.nt);
    ts_setup(n, 9u, 0.14);
    if (!RMK_CHECK_INT(t, rmk_smooth_begin(&s, &ts_mesh, &ts_arena, &prm), RMK_OK)) {
        return;
    }
    do { /* one unit per call: at most 2 nv + 7 nt calls */
        st = rmk_smooth_step(&s, 1u, &rep);
        calls++;
        if (calls % 13u == 0u) {
            RMK_CHECK_INT(t, rmk_mesh2_check(&ts_mesh, NULL), RMK_OK);
        }
    } while (st == RMK_E_BUDGET && calls < 100000u);
    RMK_CHECK_INT(t, st, RMK_OK);
    RMK_CHECK_INT(t, calls, 2u * ts_mesh.nv + 7u * ts_mesh.nt);
    RMK_CHECK_INT(t, rmk_smooth_end(&s, &ts_arena), RMK_OK);
    RMK_CHECK_INT(t, fx_mesh_hash(&ts_mesh), h_one);
    RMK_CHECK_INT(t, rmk_smooth_step(&s, 0u, NULL), RMK_E_ARG); /* ended */
    rmk_test_bits("smooth_grid6", h_one);
}

/* rmk_smooth_restart_lagged: without a previous force sweep it is a plain
 * restart; after one, the iteration skips the sums sweep (nv + 3 nt + nv +
 * nt units), takes the scale of the positions that force sweep saw, and
 * keeps the mesh valid. */
static void test_lagged_restart_skips_the_sums_sweep(rmk_test *t)
{
    unsigned n = 6u;
    rmk_real side = (rmk_real)n;
    rmk_sdf sdf;
    rmk_smooth_params prm;
    rmk_smooth s;
    rmk_smooth_report rep;
    rmk_smooth_report rep2;
    size_t e;
    rmk_real sl = RMK_R(0.0);
    rmk_real sh = RMK_R(0.0);
    sdf.phi = ts_square;
    sdf.ctx = &side;
    rmk_smooth_defaults(&prm);
    prm.sdf = &sdf;
    if (!RMK_CHECK_INT(t, ts_setup(n, 9u, 0.14), RMK_OK)) {
        return;
    }
    if (!RMK_CHECK_INT(t, rmk_smooth_begin(&s, &ts_mesh, &ts_arena, &prm), RMK_OK)) {
        return;
    }
    RMK_CHECK_INT(t, rmk_smooth_restart_lagged(&s), RMK_OK); /* none yet: plain */
    /* the sums of the positions before the first move */
    for (e = 0u; e < 3u * (size_t)ts_mesh.nt; e++) { /* 3 nt half-edges */
        rmk_index he = (rmk_index)e;
        rmk_index tw = ts_mesh.adj[he];
        if (tw == RMK_NONE || he < tw) {
            rmk_index a = rmk_edge_org(&ts_mesh, he);
            rmk_index b = rmk_edge_dest(&ts_mesh, he);
            rmk_real dx = ts_mesh.xy[2u * (size_t)b] - ts_mesh.xy[2u * (size_t)a];
            rmk_real dy = ts_mesh.xy[2u * (size_t)b + 1u] - ts_mesh.xy[2u * (size_t)a + 1u];
            rmk_real h = (ts_mesh.h[a] + ts_mesh.h[b]) * RMK_R(0.5);
            sl += dx * dx + dy * dy;
            sh += h * h;
        }
    }
    RMK_CHECK_INT(t, rmk_smooth_step(&s, RMK_SMOOTH_NO_BUDGET, &rep), RMK_OK);
    RMK_CHECK_INT(t, rep.units, 2u * ts_mesh.nv + 7u * ts_mesh.nt);
    RMK_CHECK_INT(t, rmk_smooth_restart_lagged(&s), RMK_OK);
    RMK_CHECK_INT(t, rmk_smooth_step(&s, RMK_SMOOTH_NO_BUDGET, &rep2), RMK_OK);
    RMK_CHECK_INT(t, rep2.units, 2u * ts_mesh.nv + 4u * ts_mesh.nt);
    RMK_CHECK_INT(t, rep2.edges, rep.edges);
    RMK_CHECK(t, rep.scale > RMK_R(0.0) && rep2.scale == rep.scale);
    RMK_CHECK(t, rmk_abs(rep.scale - prm.fscale * rmk_sqrt(sl / sh)) <=
                     RMK_R(64.0) * RMK_REAL_EPSILON * rep.scale);
    RMK_CHECK_INT(t, rmk_mesh2_check(&ts_mesh, NULL), RMK_OK);
    RMK_CHECK_INT(t, rmk_smooth_end(&s, &ts_arena), RMK_OK);
}

static void test_bad_input_is_refused_and_changes_nothing(rmk_test *t)
{
    rmk_smooth_params prm;
    rmk_smooth_report rep;
    uint32_t h0;
    size_t used;
    rmk_arena tiny;
    static uint64_t tiny_buf[4];
    if (!RMK_CHECK_INT(t, ts_setup(4u, 3u, 0.1), RMK_OK)) {
        return;
    }
    h0 = fx_mesh_hash(&ts_mesh);
    used = rmk_arena_used(&ts_arena);
    RMK_CHECK_INT(t, rmk_smooth_defaults(NULL), RMK_E_ARG);
    rmk_smooth_defaults(&prm);
    prm.dt = RMK_R(0.0);
    RMK_CHECK_INT(t, rmk_smooth_iteration(&ts_mesh, &ts_arena, &prm, NULL), RMK_E_ARG);
    prm.dt = RMK_R(0.2);
    prm.halvings = RMK_SMOOTH_MAX_HALVINGS + 1u;
    RMK_CHECK_INT(t, rmk_smooth_iteration(&ts_mesh, &ts_arena, &prm, NULL), RMK_E_ARG);
    prm.halvings = 4u;
    RMK_CHECK_INT(t, rmk_smooth_iteration(NULL, &ts_arena, &prm, NULL), RMK_E_ARG);
    rmk_arena_init(&tiny, tiny_buf, sizeof tiny_buf);
    RMK_CHECK_INT(t, rmk_smooth_iteration(&ts_mesh, &tiny, &prm, NULL), RMK_E_NOMEM);
    RMK_CHECK_INT(t, fx_mesh_hash(&ts_mesh), h0);
    /* A bad size is met in the sums sweep, before anything moves. */
    ts_mesh.h[5] = RMK_R(0.0);
    h0 = fx_mesh_hash(&ts_mesh);
    RMK_CHECK_INT(t, rmk_smooth_iteration(&ts_mesh, &ts_arena, &prm, &rep), RMK_E_HRANGE);
    RMK_CHECK_INT(t, fx_mesh_hash(&ts_mesh), h0);
    ts_mesh.h[5] = ts_inf();
    h0 = fx_mesh_hash(&ts_mesh);
    RMK_CHECK_INT(t, rmk_smooth_iteration(&ts_mesh, &ts_arena, &prm, &rep), RMK_E_NONFINITE);
    RMK_CHECK_INT(t, fx_mesh_hash(&ts_mesh), h0);
    RMK_CHECK_INT(t, rmk_arena_used(&ts_arena), used);
}

static void test_forces_take_the_documented_bytes(rmk_test *t)
{
    rmk_smooth s;
    rmk_smooth_params prm;
    size_t before;
    if (!RMK_CHECK_INT(t, ts_setup(4u, 3u, 0.1), RMK_OK)) {
        return;
    }
    rmk_smooth_defaults(&prm);
    before = rmk_arena_used(&ts_arena);
    RMK_CHECK_INT(t, rmk_smooth_begin(&s, &ts_mesh, &ts_arena, &prm), RMK_OK);
    RMK_CHECK_INT(t, rmk_arena_used(&ts_arena) - before, RMK_SMOOTH_BYTES(ts_mesh.max_vertices));
    RMK_CHECK_INT(t, rmk_smooth_end(&s, &ts_arena), RMK_OK);
    RMK_CHECK_INT(t, rmk_arena_used(&ts_arena), before);
}

/* The quality-guarded vertex move: on a strongly jittered grid, sweeps of
 * rmk_smooth_vertex_opt never lower the fan's min q (so never the mesh's
 * min q), keep the mesh valid, hold fixed/corner vertices, keep boundary
 * vertices on the square's sides, and raise min q. */
static void test_vertex_opt_raises_min_q_and_keeps_the_mesh_valid(rmk_test *t)
{
    rmk_real n = RMK_R(6.0);
    rmk_sdf sdf;
    rmk_mesh2_stats st0;
    rmk_mesh2_stats st1;
    size_t v;
    unsigned k;
    size_t moves = 0u;
    if (!RMK_CHECK_INT(t, ts_setup(6u, 11u, 0.3), RMK_OK)) {
        return;
    }
    sdf.phi = ts_square;
    sdf.ctx = &n;
    ts_mesh.vflag[8] |= RMK_VF_FIXED;
    ts_save();
    rmk_mesh2_stats_compute(&ts_mesh, &st0);
    for (k = 0u; k < 6u; k++) {
        rmk_real prev = R0_TS;
        rmk_mesh2_stats sk;
        rmk_mesh2_stats_compute(&ts_mesh, &sk);
        prev = sk.min_q;
        for (v = 0u; v < (size_t)ts_mesh.nv; v++) {
            bool moved = false;
            RMK_CHECK_INT(t, rmk_smooth_vertex_opt(&ts_mesh, &sdf, (rmk_index)v, &moved), RMK_OK);
            if (moved) {
                moves++;
            }
        }
        RMK_CHECK_INT(t, rmk_mesh2_check(&ts_mesh, NULL), RMK_OK);
        rmk_mesh2_stats_compute(&ts_mesh, &sk);
        RMK_CHECK(t, sk.min_q >= prev);
    }
    rmk_mesh2_stats_compute(&ts_mesh, &st1);
    RMK_CHECK(t, moves > 0u);
    RMK_CHECK(t, st1.min_q > st0.min_q);
    RMK_CHECK(t, st1.mean_q > st0.mean_q);
    RMK_CHECK_INT(t, st1.inverted + st1.degenerate, 0);
    for (v = 0u; v < (size_t)ts_mesh.nv; v++) {
        if ((ts_mesh.vflag[v] & (RMK_VF_FIXED | RMK_VF_CORNER)) != 0u) {
            RMK_CHECK(t, ts_mesh.xy[2u * v] == ts_xy0[2u * v] &&
                             ts_mesh.xy[2u * v + 1u] == ts_xy0[2u * v + 1u]);
        } else if ((ts_mesh.vflag[v] & RMK_VF_BOUNDARY) != 0u) {
            rmk_real d = ts_square(&ts_mesh.xy[2u * v], &n);
            RMK_CHECK(t, d <= RMK_R(1e-5) && d >= RMK_R(-1e-5));
        }
    }
    RMK_CHECK_INT(t, rmk_smooth_vertex_opt(NULL, &sdf, 0u, NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_smooth_vertex_opt(&ts_mesh, &sdf, ts_mesh.nv, NULL), RMK_E_INDEX);
}

void suite_smooth(rmk_test *t)
{
    RMK_TEST_RUN(t, test_vertex_opt_raises_min_q_and_keeps_the_mesh_valid);
    RMK_TEST_RUN(t, test_spring_iterations_never_invert_a_triangle);
    RMK_TEST_RUN(t, test_fixed_and_corner_nodes_do_not_move_boundary_stays_on_phi_zero);
    RMK_TEST_RUN(t, test_budget_slices_give_the_same_bits_as_one_call);
    RMK_TEST_RUN(t, test_lagged_restart_skips_the_sums_sweep);
    RMK_TEST_RUN(t, test_bad_input_is_refused_and_changes_nothing);
    RMK_TEST_RUN(t, test_forces_take_the_documented_bytes);
}
