/*
 * test_move.c - the mover (kernel/rmk_move.h): a piston that compresses a
 * channel to a third of its length and back stays valid and good after
 * every period, each call stays within its budget and within the
 * documented worst case, small budgets and fast motions keep the mesh
 * valid and let it recover, and bad input gets its status.
 */
#include "fixtures.h"
#include "rmk_move.h"
#include "rmk_demo_move.h"
#include "rmk_slots.h"
#include "rmk_bgrid.h"

static rmk_arena tm_arena;
static rmk_mesh2 tm_mesh;
static rmk_mover tm_mover;
static rmk_geom tm_geom;
static rmk_geom_node tm_nodes[2];
static rmk_sdf tm_sdf;

#define TM_NX 12u
#define TM_NY 4u
#define TM_H 0.25
#define TM_MAX_V 200u
#define TM_MAX_T 400u

/* The channel [0, len] x [0, 1]. */
static void tm_set_length(rmk_real len)
{
    tm_nodes[0].u.box.cx = RMK_R(0.5) * len;
    tm_nodes[0].u.box.hx = RMK_R(0.5) * len;
}

/* The corner of the channel nearest to p within radius. */
static int tm_corner(const rmk_real p[2], rmk_real radius, rmk_real out[2], bool *found, void *ctx)
{
    const rmk_geom_box *b = &((const rmk_geom *)ctx)->node[0].u.box;
    rmk_real best = radius * radius;
    unsigned i;
    *found = false;
    for (i = 0u; i < 4u; i++) {
        rmk_real cx = b->cx + ((i & 1u) != 0u ? b->hx : -b->hx);
        rmk_real cy = b->cy + ((i & 2u) != 0u ? b->hy : -b->hy);
        rmk_real dx = cx - p[0];
        rmk_real dy = cy - p[1];
        rmk_real d2 = dx * dx + dy * dy;
        if (d2 <= best) {
            best = d2;
            out[0] = cx;
            out[1] = cy;
            *found = true;
        }
    }
    return RMK_OK;
}

/* The (TM_NX x TM_NY) grid scaled to [0, 3] x [0, 1], h = TM_H, the four
 * corners flagged, and the channel geometry of length 3. */
static int tm_setup(void)
{
    size_t v;
    int st;
    fx_grid(&fx_a, TM_NX, TM_NY);
    for (v = 0u; v < 2u * fx_a.nv; v++) {
        fx_a.xy[v] = (rmk_real)((double)fx_a.xy[v] * TM_H);
    }
    st = fx_mesh_from(&tm_arena, &tm_mesh, &fx_a, TM_MAX_V, TM_MAX_T);
    if (st != RMK_OK) {
        return st;
    }
    for (v = 0u; v < fx_a.nv; v++) {
        tm_mesh.h[v] = (rmk_real)TM_H;
    }
    tm_mesh.vflag[0] |= RMK_VF_CORNER;
    tm_mesh.vflag[TM_NX] |= RMK_VF_CORNER;
    tm_mesh.vflag[(size_t)TM_NY * (TM_NX + 1u)] |= RMK_VF_CORNER;
    tm_mesh.vflag[(size_t)(TM_NY + 1u) * (TM_NX + 1u) - 1u] |= RMK_VF_CORNER;
    st = rmk_geom_init(&tm_geom, tm_nodes, 2u);
    if (st == RMK_OK) {
        st = rmk_geom_add_box(&tm_geom, RMK_R(0.0), RMK_R(0.0), RMK_R(3.0), RMK_R(1.0));
    }
    if (st == RMK_OK) {
        st = rmk_geom_finish(&tm_geom, NULL);
    }
    if (st == RMK_OK) {
        st = rmk_geom_sdf(&tm_geom, &tm_sdf);
    }
    return st;
}

/* The mover's defaults over the channel, with the channel's corners. */
static int tm_params(rmk_mover_params *prm)
{
    int st = rmk_mover_defaults(prm, &tm_sdf);
    prm->corner = tm_corner;
    prm->corner_ctx = &tm_geom;
    return st;
}

/* The mover over tm_mesh (as tm_setup left it, or changed since), with
 * tm_params. */
static int tm_start(rmk_mover_params *prm)
{
    int st = tm_params(prm);
    if (st != RMK_OK) {
        return st;
    }
    return rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, prm);
}

static int tm_init(rmk_mover_params *prm)
{
    int st = tm_setup();
    if (st != RMK_OK) {
        return st;
    }
    return tm_start(prm);
}

/* Length of the channel at step k of n: 3 -> 1 -> 3 over the first 80%
 * (a smooth profile: a piecewise quadratic ease), then at rest. */
static rmk_real tm_length(size_t k, size_t n)
{
    size_t moving = (n * 4u) / 5u;
    double s;
    double e;
    if (k >= moving) {
        return RMK_R(3.0);
    }
    s = 2.0 * (double)k / (double)moving; /* 0 .. 2 */
    if (s > 1.0) {
        s = 2.0 - s;
    }
    e = s < 0.5 ? 2.0 * s * s : 1.0 - 2.0 * (1.0 - s) * (1.0 - s);
    return (rmk_real)(3.0 - 2.0 * e);
}

/* FNV-1a over the live part of the mesh only (positions, flags and sizes
 * of live vertices, corners and neighbours of live triangles): the bytes
 * the computation wrote, whatever the arena held before. */
static uint32_t tm_fnv(uint32_t h, const void *p, size_t n)
{
    const unsigned char *b = (const unsigned char *)p;
    size_t i;
    for (i = 0u; i < n; i++) {
        h = (h ^ b[i]) * 16777619u;
    }
    return h;
}

static uint32_t tm_live_hash(const rmk_mesh2 *m)
{
    uint32_t h = 2166136261u;
    size_t i;
    h = tm_fnv(h, &m->nv, sizeof m->nv);
    h = tm_fnv(h, &m->nt, sizeof m->nt);
    for (i = 0u; i < (size_t)m->nv; i++) {
        if (rmk_mesh2_vertex_live(m, (rmk_index)i)) {
            h = tm_fnv(h, &m->xy[2u * i], 2u * sizeof(rmk_real));
            h = tm_fnv(h, &m->h[i], sizeof(rmk_real));
            h = tm_fnv(h, &m->vflag[i], 1u);
        }
    }
    for (i = 0u; i < (size_t)m->nt; i++) {
        if (rmk_mesh2_triangle_live(m, (rmk_index)i)) {
            h = tm_fnv(h, &m->tri[3u * i], 3u * sizeof(rmk_index));
            h = tm_fnv(h, &m->adj[3u * i], 3u * sizeof(rmk_index));
        }
    }
    return h;
}

/* Largest |phi| of a boundary vertex. */
static double tm_boundary_gap(void)
{
    double gap = 0.0;
    size_t v;
    for (v = 0u; v < (size_t)tm_mesh.nv; v++) {
        if (rmk_mesh2_vertex_live(&tm_mesh, (rmk_index)v) &&
            (tm_mesh.vflag[v] & RMK_VF_BOUNDARY) != 0u) {
            double d = (double)rmk_geom_phi(&tm_mesh.xy[2u * v], &tm_geom);
            d = d < 0.0 ? -d : d;
            gap = d > gap ? d : gap;
        }
    }
    return gap;
}

/* Runs n periods with the budget; checks every period. Returns the
 * number of periods whose mesh failed a check. */
static void tm_run(rmk_test *t, const rmk_mover_params *prm, size_t n, size_t budget,
                   double min_q_floor, size_t *recovered_after)
{
    size_t k;
    size_t bad = 0u;
    size_t over = 0u;
    size_t low = 0u;
    size_t moving = (n * 4u) / 5u;
    double worst = 1.0;
    *recovered_after = (size_t)-1;
    for (k = 0u; k < n; k++) {
        rmk_mover_report r;
        int st;
        size_t bound;
        tm_set_length(tm_length(k + 1u, n));
        st = rmk_mover_period(&tm_mover, budget, &r);
        if (st != RMK_OK && st != RMK_E_BUDGET) {
            RMK_CHECK_INT(t, st, RMK_OK);
            return;
        }
        if (rmk_mesh2_check(&tm_mesh, NULL) != RMK_OK) {
            bad++;
        }
        bound = rmk_mover_max_units(prm, tm_mover.ncorners, tm_mesh.nv, tm_mesh.nt);
        if (r.work > budget || r.work > bound) {
            over++;
        }
        if (r.q_measured) {
            if ((double)r.min_q < worst) {
                worst = (double)r.min_q;
            }
            if ((double)r.min_q < min_q_floor) {
                low++;
            }
            if (k >= moving && *recovered_after == (size_t)-1 && (double)r.min_q > 0.6) {
                *recovered_after = k - moving;
            }
        }
    }
    RMK_CHECK_INT(t, (int64_t)bad, 0);
    RMK_CHECK_INT(t, (int64_t)over, 0);
    RMK_CHECK_INT(t, (int64_t)low, 0);
    RMK_CHECK(t, tm_mesh.nv <= TM_MAX_V);
    if (!t->quick) {
        rmk_test_write("    piston: worst min q ");
        rmk_test_putd(worst, 3);
        rmk_test_write(", vertices ");
        rmk_test_putu(tm_mesh.nv);
        rmk_test_write(", recovered after ");
        rmk_test_putu(*recovered_after);
        rmk_test_write(" steps\n");
    }
}

static void test_piston_stays_valid_and_good_and_recovers(rmk_test *t)
{
    rmk_mover_params prm;
    size_t rec;
    size_t end_slots;
    RMK_CHECK_INT(t, tm_init(&prm), RMK_OK);
    tm_run(t, &prm, 200u, RMK_MOVE_NO_BUDGET, 0.3, &rec);
    RMK_CHECK(t, rec <= 5u);
    /* at rest the boundary is on the channel's sides again */
    RMK_CHECK(t, tm_boundary_gap() < 1e-3 * TM_H);
    end_slots = tm_mesh.nv;
    RMK_CHECK(t, end_slots > 0u);
    rmk_test_bits("move_piston", tm_live_hash(&tm_mesh));
    RMK_CHECK_INT(t, rmk_mover_end(&tm_mover), RMK_OK);
}

/* With a budget far below one spring iteration every call is cut, the
 * mesh is valid after each, and the work spreads over the calls. */
static void test_small_budget_cuts_calls_and_keeps_the_mesh_valid(rmk_test *t)
{
    rmk_mover_params prm;
    size_t k;
    size_t cut = 0u;
    size_t bad = 0u;
    size_t over = 0u;
    size_t iters = 0u;
    RMK_CHECK_INT(t, tm_init(&prm), RMK_OK);
    for (k = 0u; k < 400u; k++) {
        rmk_mover_report r;
        int st;
        tm_set_length(RMK_R(3.0) - RMK_R(0.002) * (rmk_real)k);
        st = rmk_mover_period(&tm_mover, 37u, &r);
        if (st == RMK_E_BUDGET) {
            cut++;
            RMK_CHECK(t, r.budget_out);
        } else if (st != RMK_OK) {
            RMK_CHECK_INT(t, st, RMK_OK);
            return;
        }
        iters += r.spring_iterations;
        if (r.work > 37u) {
            over++;
        }
        if (rmk_mesh2_check(&tm_mesh, NULL) != RMK_OK) {
            bad++;
        }
    }
    RMK_CHECK(t, cut > 300u);
    RMK_CHECK(t, iters > 10u);
    RMK_CHECK_INT(t, (int64_t)bad, 0);
    RMK_CHECK_INT(t, (int64_t)over, 0);
    /* then, with room, it catches up */
    for (k = 0u; k < 40u; k++) {
        rmk_mover_report r;
        RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r), RMK_OK);
    }
    RMK_CHECK(t, tm_boundary_gap() < 1e-3 * TM_H);
    RMK_CHECK_INT(t, rmk_mover_end(&tm_mover), RMK_OK);
}

/* A jump of 1.2 h in one period: the mover splits it into sub-steps, the
 * mesh stays valid, and the next periods bring the quality back. */
static void test_fast_motion_takes_substeps_and_recovers(rmk_test *t)
{
    rmk_mover_params prm;
    rmk_mover_report r;
    size_t k;
    size_t bad = 0u;
    double last_q = 0.0;
    RMK_CHECK_INT(t, tm_init(&prm), RMK_OK);
    tm_set_length(RMK_R(3.0) - (rmk_real)(1.2 * TM_H));
    RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r), RMK_OK);
    RMK_CHECK(t, r.substeps > 1u);
    RMK_CHECK_INT(t, rmk_mesh2_check(&tm_mesh, NULL), RMK_OK);
    for (k = 0u; k < 30u; k++) {
        RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r), RMK_OK);
        if (rmk_mesh2_check(&tm_mesh, NULL) != RMK_OK) {
            bad++;
        }
        last_q = (double)r.min_q;
    }
    RMK_CHECK_INT(t, (int64_t)bad, 0);
    RMK_CHECK(t, r.caught_up);
    RMK_CHECK(t, last_q > 0.6);
    RMK_CHECK(t, tm_boundary_gap() < 1e-3 * TM_H);
    RMK_CHECK_INT(t, rmk_mover_end(&tm_mover), RMK_OK);
}

/* Sub-steps and spring iterations at their caps: the work bound holds. */
static void test_work_bound_holds_at_the_caps(rmk_test *t)
{
    rmk_mover_params prm;
    rmk_mover_report r;
    size_t k;
    size_t over = 0u;
    RMK_CHECK_INT(t, tm_setup(), RMK_OK);
    RMK_CHECK_INT(t, tm_params(&prm), RMK_OK);
    prm.max_substeps = 3u;
    prm.spring_iters = 2u;
    prm.max_step = RMK_R(0.05); /* every corner move is cut: all sub-steps run */
    RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, &prm), RMK_OK);
    for (k = 0u; k < 20u; k++) {
        tm_set_length(RMK_R(3.0) - RMK_R(0.05) * (rmk_real)(k + 1u));
        RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r), RMK_OK);
        RMK_CHECK_INT(t, (int64_t)r.substeps, 3);
        RMK_CHECK_INT(t, (int64_t)r.spring_iterations, 6);
        if (r.work > rmk_mover_max_units(&prm, tm_mover.ncorners, tm_mesh.nv, tm_mesh.nt)) {
            over++;
        }
    }
    RMK_CHECK_INT(t, (int64_t)over, 0);
    RMK_CHECK_INT(t, rmk_mover_end(&tm_mover), RMK_OK);
}

static rmk_real tm_nan_size(const rmk_real p[2], void *ctx)
{
    volatile double z = 0.0;
    (void)p;
    (void)ctx;
    return (rmk_real)(z / z);
}

static int tm_bad_corner(const rmk_real p[2], rmk_real radius, rmk_real out[2], bool *found,
                         void *ctx)
{
    (void)p;
    (void)radius;
    (void)out;
    (void)ctx;
    *found = false;
    return RMK_E_GEOM_PARAM;
}

static void test_bad_input_gets_its_status(rmk_test *t)
{
    rmk_mover_params prm;
    rmk_mover_params bad;
    rmk_mover_report r;
    uint32_t h0;
    size_t used;
    RMK_CHECK_INT(t, tm_setup(), RMK_OK);
    RMK_CHECK_INT(t, rmk_mover_defaults(NULL, &tm_sdf), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_mover_defaults(&prm, &tm_sdf), RMK_OK);
    h0 = fx_mesh_hash(&tm_mesh);
    used = rmk_arena_used(&tm_arena);
    bad = prm;
    bad.sdf = NULL;
    RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, &bad), RMK_E_ARG);
    bad = prm;
    bad.max_substeps = 0u;
    RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, &bad), RMK_E_ARG);
    bad = prm;
    bad.alpha = RMK_R(1.0); /* < 2 beta */
    RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, &bad), RMK_E_ARG);
    bad = prm;
    bad.fscale = RMK_R(0.5);
    RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, &bad), RMK_E_ARG);
    bad = prm;
    bad.max_step = tm_nan_size(NULL, NULL);
    RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, &bad), RMK_E_ARG);
    bad = prm;
    bad.active_tol = RMK_R(-0.001);
    RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, &bad), RMK_E_ARG);
    bad.active_tol = tm_nan_size(NULL, NULL);
    RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, &bad), RMK_E_ARG);
    bad = prm;
    bad.active_full = 0u;
    RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, &bad), RMK_E_ARG);
    bad = prm;
    bad.mend_q = RMK_R(-0.1);
    RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, &bad), RMK_E_ARG);
    bad.mend_q = RMK_R(1.5);
    RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, &bad), RMK_E_ARG);
    bad.mend_q = tm_nan_size(NULL, NULL);
    RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, &bad), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_mover_init(NULL, &tm_mesh, &tm_arena, &prm), RMK_E_ARG);
    /* a vertex size <= 0, then NaN */
    tm_mesh.h[3] = RMK_R(0.0);
    RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, &prm), RMK_E_HRANGE);
    tm_mesh.h[3] = tm_nan_size(NULL, NULL);
    RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, &prm), RMK_E_NONFINITE);
    tm_mesh.h[3] = (rmk_real)TM_H;
    /* a broken mesh */
    tm_mesh.adj[0] = tm_mesh.adj[1];
    RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, &prm), RMK_E_INVALID);
    RMK_CHECK_INT(t, tm_setup(), RMK_OK);
    h0 = fx_mesh_hash(&tm_mesh);
    used = rmk_arena_used(&tm_arena);
    RMK_CHECK(t, fx_mesh_hash(&tm_mesh) == h0 && rmk_arena_used(&tm_arena) == used);
    /* a NaN size field: the call stops with it, and so does every later call */
    bad = prm;
    bad.size.fn = tm_nan_size;
    RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, &bad), RMK_OK);
    RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r), RMK_E_NONFINITE);
    RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r), RMK_E_NONFINITE);
    RMK_CHECK_INT(t, rmk_mesh2_check(&tm_mesh, NULL), RMK_OK);
    RMK_CHECK_INT(t, rmk_mover_end(&tm_mover), RMK_OK);
    RMK_CHECK(t, rmk_arena_used(&tm_arena) == used);
    /* a vertex size that goes bad between calls once the active set is in
     * use: the size of boundary vertex 1 (always in the active set), then
     * that of its neighbour above; the force gather finds either, and the
     * call stops with its status, the mesh valid */
    {
        unsigned pass;
        for (pass = 0u; pass < 2u; pass++) {
            size_t k;
            RMK_CHECK_INT(t, tm_setup(), RMK_OK);
            RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, &prm), RMK_OK);
            for (k = 0u; k < 3u; k++) {
                RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r), RMK_OK);
            }
            if (pass == 0u) {
                tm_mesh.h[1] = RMK_R(-1.0);
            } else {
                tm_mesh.h[TM_NX + 2u] = tm_nan_size(NULL, NULL);
            }
            RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r),
                          pass == 0u ? RMK_E_HRANGE : RMK_E_NONFINITE);
            tm_mesh.h[1] = (rmk_real)TM_H; /* the sizes good again: the mesh as the call left it */
            tm_mesh.h[TM_NX + 2u] = (rmk_real)TM_H;
            RMK_CHECK_INT(t, rmk_mesh2_check(&tm_mesh, NULL), RMK_OK);
            RMK_CHECK_INT(t, rmk_mover_end(&tm_mover), RMK_OK);
        }
    }
    /* a failing corner function: its status comes back */
    bad = prm;
    bad.corner = tm_bad_corner;
    RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, &bad), RMK_OK);
    RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r), RMK_E_GEOM_PARAM);
    RMK_CHECK_INT(t, rmk_mover_end(&tm_mover), RMK_OK);
    RMK_CHECK_INT(t, rmk_mover_period(NULL, 10u, &r), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, 10u, &r), RMK_E_ARG); /* ended */
    RMK_CHECK_INT(t, rmk_mover_end(NULL), RMK_E_ARG);
}

/* Every arena size below the need: RMK_E_NOMEM and nothing taken. */
static void test_arena_too_small_at_every_size(rmk_test *t)
{
    rmk_mover_params prm;
    rmk_arena small;
    static uint64_t buf[(RMK_MOVE_BYTES(TM_MAX_V, TM_MAX_T) + 64u) / sizeof(uint64_t) + 1u];
    size_t need;
    size_t n;
    size_t fails = 0u;
    RMK_CHECK_INT(t, tm_setup(), RMK_OK);
    RMK_CHECK_INT(t, rmk_mover_defaults(&prm, &tm_sdf), RMK_OK);
    need = RMK_MOVE_BYTES(TM_MAX_V, TM_MAX_T);
    for (n = 1u; n < need; n++) {
        int st;
        if (rmk_arena_init(&small, buf, n) != RMK_OK) {
            RMK_CHECK_INT(t, rmk_arena_init(&small, buf, n), RMK_OK);
            return;
        }
        st = rmk_mover_init(&tm_mover, &tm_mesh, &small, &prm);
        if (st == RMK_OK) {
            /* fits below the documented need: fine if it is the corner list's slack
             * (an index and a place counted for every vertex slot) */
            RMK_CHECK(t, n + RMK_ARENA_ARRAY_BYTES(TM_MAX_V, sizeof(rmk_index)) +
                                 RMK_ARENA_ARRAY_BYTES(2u * TM_MAX_V, sizeof(rmk_real)) >= need);
            RMK_CHECK_INT(t, rmk_mover_end(&tm_mover), RMK_OK);
            break;
        }
        if (st != RMK_E_NOMEM || rmk_arena_used(&small) != 0u) {
            fails++;
        }
    }
    RMK_CHECK_INT(t, (int64_t)fails, 0);
    RMK_CHECK_INT(t, rmk_arena_init(&small, buf, need), RMK_OK);
    RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &small, &prm), RMK_OK);
    RMK_CHECK(t, rmk_arena_used(&small) <= need);
    RMK_CHECK_INT(t, rmk_mover_end(&tm_mover), RMK_OK);
    RMK_CHECK(t, rmk_arena_used(&small) == 0u);
}

/* A deadline of one cycle stops the call before the first chunk: the mesh
 * is valid and untouched. */
static void test_deadline_stops_the_call(rmk_test *t)
{
    rmk_mover_params prm;
    rmk_mover_report r;
    uint32_t h0;
    size_t k;
    size_t out = 0u;
    RMK_CHECK_INT(t, tm_setup(), RMK_OK);
    RMK_CHECK_INT(t, rmk_mover_defaults(&prm, &tm_sdf), RMK_OK);
    prm.deadline = 1u;
    RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, &prm), RMK_OK);
    h0 = fx_mesh_hash(&tm_mesh);
    for (k = 0u; k < 20u; k++) {
        int st = rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r);
        RMK_CHECK(t, st == RMK_OK || st == RMK_E_BUDGET);
        if (r.deadline_out) {
            out++;
        }
    }
    RMK_CHECK(t, out > 0u);
    RMK_CHECK_INT(t, rmk_mesh2_check(&tm_mesh, NULL), RMK_OK);
    if (out == 20u) {
        RMK_CHECK(t, fx_mesh_hash(&tm_mesh) == h0);
    }
    RMK_CHECK_INT(t, rmk_mover_end(&tm_mover), RMK_OK);
}

/* The two demos of `rmk move` (demo/rmk_demo_move.c), short: scale 2
 * (~130 vertices), 100 steps (the motion per period is 5 times that of
 * the 1000-step default runs). Every period valid, within its work bound
 * and the capacity; the hash of the final mesh is compared across the
 * targets by make check (scripts/compare-bits.sh). */
static rmk_demo_move tm_demo;

static void tm_run_demo(rmk_test *t, rmk_demo_move_case kind, const char *bits)
{
    rmk_mover_report warm;
    rmk_arena arena;
    size_t bytes = rmk_demo_move_bytes(kind, RMK_R(2.0));
    size_t k;
    size_t bad = 0u;
    size_t over = 0u;
    size_t pairs = 0u;
    RMK_CHECK(t, bytes > 0u && bytes <= FX_ARENA_BYTES);
    if (bytes == 0u || bytes > FX_ARENA_BYTES) {
        return;
    }
    RMK_CHECK_INT(t, rmk_arena_init(&arena, fx_arena_buffer(), FX_ARENA_BYTES), RMK_OK);
    RMK_CHECK_INT(t, rmk_demo_move_warm_up(NULL, NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_demo_move_setup(&tm_demo, kind, RMK_R(2.0), 100u, NULL, &arena), RMK_OK);
    /* the warm-up, as `rmk move` and the bench run it: the first, whole
     * cycle, so the first step does less work */
    RMK_CHECK_INT(t, rmk_demo_move_warm_up(&tm_demo, &warm), RMK_OK);
    for (k = 0u; k < 100u; k++) {
        rmk_mover_report r;
        int st = rmk_demo_move_step(&tm_demo, RMK_MOVE_NO_BUDGET, &r);
        if (st != RMK_OK) {
            RMK_CHECK_INT(t, st, RMK_OK);
            return;
        }
        if (k == 0u) {
            RMK_CHECK(t, r.work < warm.work);
            /* only before the first step */
            RMK_CHECK_INT(t, rmk_demo_move_warm_up(&tm_demo, NULL), RMK_E_ARG);
        }
        if (rmk_mesh2_check(&tm_demo.mesh, NULL) != RMK_OK ||
            rmk_mesh2_boundary_crossings(&tm_demo.mesh, &pairs) != RMK_OK || pairs != 0u) {
            bad++;
        }
        if (r.work > rmk_mover_max_units(&tm_demo.prm, tm_demo.mover.ncorners, tm_demo.mesh.nv,
                                         tm_demo.mesh.nt)) {
            over++;
        }
    }
    RMK_CHECK_INT(t, (int64_t)bad, 0);
    RMK_CHECK_INT(t, (int64_t)over, 0);
    RMK_CHECK(t, tm_demo.mesh.nv <= tm_demo.mesh.max_vertices);
    rmk_test_bits(bits, rmk_demo_move_hash(&tm_demo.mesh));
    RMK_CHECK_INT(t, rmk_demo_move_end(&tm_demo), RMK_OK);
}

#define TM_BOX_STEPS 200u
/* rmk_mover_set_moving_box: each demo (scale 2, 200 steps: a motion slow
 * enough that parts of the moving boundary rest at times) with the box
 * its steps give (the default) and without: the mesh hash after every
 * step is the same, and only the run with the box passes rest tests
 * (report.rests_passed). A wrong box, one that leaves the piston's face
 * out, makes 199 of the 200 hashes differ (checked). A box that is not
 * finite or not ordered, or no mover: RMK_E_ARG. */
static void test_moving_box_passes_rest_tests_and_changes_nothing(rmk_test *t)
{
    static uint32_t hash[TM_BOX_STEPS];
    unsigned kind;
    for (kind = 0u; kind < RMK_DEMO_MOVE_NCASES; kind++) {
        unsigned pass;
        size_t passed[2] = { 0u, 0u };
        size_t differ = 0u;
        for (pass = 0u; pass < 2u; pass++) { /* 0: with the box, 1: without */
            rmk_arena arena;
            size_t k;
            RMK_CHECK_INT(t, rmk_arena_init(&arena, fx_arena_buffer(), FX_ARENA_BYTES), RMK_OK);
            if (!RMK_CHECK_INT(t, rmk_demo_move_setup(&tm_demo, (rmk_demo_move_case)kind, RMK_R(2.0),
                                                      TM_BOX_STEPS, NULL, &arena),
                               RMK_OK)) {
                return;
            }
            RMK_CHECK(t, tm_demo.moving_box);
            tm_demo.moving_box = pass == 0u;
            RMK_CHECK_INT(t, rmk_demo_move_warm_up(&tm_demo, NULL), RMK_OK);
            for (k = 0u; k < TM_BOX_STEPS; k++) { /* bound: TM_BOX_STEPS steps */
                rmk_mover_report r;
                uint32_t h;
                RMK_CHECK_INT(t, rmk_demo_move_step(&tm_demo, RMK_MOVE_NO_BUDGET, &r), RMK_OK);
                passed[pass] += r.rests_passed;
                h = rmk_demo_move_hash(&tm_demo.mesh);
                if (pass == 0u) {
                    hash[k] = h;
                } else if (h != hash[k]) {
                    differ++;
                }
            }
            RMK_CHECK_INT(t, rmk_mesh2_check(&tm_demo.mesh, NULL), RMK_OK);
            if (pass == 0u) {
                const rmk_real bad[4] = { RMK_R(1.0), RMK_R(0.0), RMK_R(0.0), RMK_R(1.0) };
                rmk_real nan[4] = { RMK_R(0.0), RMK_R(0.0), RMK_R(1.0), RMK_R(1.0) };
                nan[2] = nan[2] / nan[0]; /* inf */
                RMK_CHECK_INT(t, rmk_mover_set_moving_box(NULL, bad), RMK_E_ARG);
                RMK_CHECK_INT(t, rmk_mover_set_moving_box(&tm_demo.mover, bad), RMK_E_ARG);
                RMK_CHECK_INT(t, rmk_mover_set_moving_box(&tm_demo.mover, nan), RMK_E_ARG);
                RMK_CHECK(t, tm_demo.mover.still_set); /* the box in force stays */
                RMK_CHECK_INT(t, rmk_mover_set_moving_box(&tm_demo.mover, NULL), RMK_OK);
                RMK_CHECK(t, !tm_demo.mover.still_set);
            }
            RMK_CHECK_INT(t, rmk_demo_move_end(&tm_demo), RMK_OK);
        }
        RMK_CHECK(t, passed[0] > 0u);
        RMK_CHECK_INT(t, (int64_t)passed[1], 0);
        RMK_CHECK_INT(t, (int64_t)differ, 0);
    }
}

static void test_demos_run_the_same_on_every_target(rmk_test *t)
{
    tm_run_demo(t, RMK_DEMO_MOVE_ROTATING_ELLIPSE, "move_demo_rotating_ellipse");
    tm_run_demo(t, RMK_DEMO_MOVE_PISTON, "move_demo_piston");
}

/* The full-size rotating ellipse (scale 1, ~500 vertices, the 1000-step
 * run of `rmk move`), its first 400 periods: min q never below 0.3. In
 * float a sweep collapse left q 0.25 at period 334 until the collapse got
 * its quality test (rmk_move.c collapse_keeps_quality). Host full runs
 * only (--quick and the targets skip it: 400 periods of 500 vertices). */
static void test_full_size_ellipse_keeps_min_q_above_0_3(rmk_test *t)
{
    rmk_arena arena;
    size_t bytes = rmk_demo_move_bytes(RMK_DEMO_MOVE_ROTATING_ELLIPSE, RMK_R(1.0));
    size_t k;
    size_t low = 0u;
    size_t measured = 0u;
    if (t->quick) {
        return;
    }
    RMK_CHECK(t, bytes > 0u && bytes <= FX_ARENA_BYTES);
    if (bytes == 0u || bytes > FX_ARENA_BYTES) {
        return;
    }
    RMK_CHECK_INT(t, rmk_arena_init(&arena, fx_arena_buffer(), FX_ARENA_BYTES), RMK_OK);
    RMK_CHECK_INT(t, rmk_demo_move_setup(&tm_demo, RMK_DEMO_MOVE_ROTATING_ELLIPSE, RMK_R(1.0),
                                         1000u, NULL, &arena),
                  RMK_OK);
    for (k = 0u; k < 400u; k++) {
        rmk_mover_report r;
        int st = rmk_demo_move_step(&tm_demo, RMK_MOVE_NO_BUDGET, &r);
        if (st != RMK_OK) {
            RMK_CHECK_INT(t, st, RMK_OK);
            return;
        }
        if (r.q_measured) {
            measured++;
            if (r.min_q < RMK_R(0.3)) {
                low++;
            }
        }
    }
    RMK_CHECK_INT(t, (int64_t)measured, 400);
    RMK_CHECK_INT(t, (int64_t)low, 0);
    RMK_CHECK_INT(t, rmk_demo_move_end(&tm_demo), RMK_OK);
}

/* The active set (active_tol > 0): the demos at scale 2 and the motion
 * per period of the 1000-step runs, 251 periods (101 quick): valid,
 * within the work bound and above q 0.3, the report's min q and mean q
 * those of the mesh bit for bit (the quality stage reuses the sweep's q
 * of the triangles it left as they were); and in period 250 (100 quick:
 * the geometry moving either way) fewer
 * than three quarters of the vertices that move without an active set
 * move with it (those near the motion; at scale 2 most are near). */
static rmk_real tm_xy_before[2u * FX_MAX_V];

/* The mover's report of q, recomputed from the mesh as the period left
 * it: *lo = the lowest q, *slot_mean = the mean summed in slot order (the
 * quality stage's order) and *sweep_mean = the mean summed in the order
 * of the last sweep (its first slot on, wrapping to 0 where it did: the
 * report's order when the sweep changed nothing). */
/* The largest |mean q - the slot-order mean| tm_q_differs saw after the
 * quality stage's short path (printed by the active-set test). */
static rmk_real tm_mean_dev;

static void tm_q_recount(const rmk_mover *mv, rmk_real *lo, rmk_real *slot_mean,
                         rmk_real *sweep_mean)
{
    const rmk_mesh2 *m = mv->mesh;
    rmk_real sum = RMK_R(0.0);
    size_t n = 0u;
    size_t pass;
    size_t t;
    *lo = RMK_R(1.0);
    for (t = 0u; t < (size_t)m->nt; t++) {
        if (rmk_mesh2_triangle_live(m, (rmk_index)t)) {
            rmk_real q = rmk_mesh2_triangle_quality(m, (rmk_index)t);
            *lo = q < *lo ? q : *lo;
            sum += q;
            n++;
        }
    }
    *slot_mean = n > 0u ? sum / (rmk_real)n : RMK_R(0.0);
    sum = RMK_R(0.0);
    n = 0u;
    for (pass = 0u; pass < 2u; pass++) {
        size_t from = pass == 0u ? mv->qc_from : 0u;
        size_t to = pass == 0u ? (mv->qc_wrap == 0u ? mv->sweep_cursor : mv->qc_wrap)
                               : (mv->qc_wrap == 0u ? 0u : mv->sweep_cursor);
        for (t = from; t < to && t < (size_t)m->nt; t++) {
            if (rmk_mesh2_triangle_live(m, (rmk_index)t)) {
                sum += rmk_mesh2_triangle_quality(m, (rmk_index)t);
                n++;
            }
        }
    }
    *sweep_mean = n > 0u ? sum / (rmk_real)n : RMK_R(0.0);
}

/* Does report r's q differ from the demo mesh's (tm_q_recount)? Only for
 * a report with q_measured. min q bit for bit always. mean q bit for bit
 * when the quality stage walked the slots or took the sweep's sums; after
 * its short path (q_refreshed > 0: the sweep's sum less the q of the
 * triangles it changed, plus their new q) within the rounding of two
 * orders of summation, 2 (nt + 2 RMK_MOVE_QFIX_MAX) eps of the mean. */
static bool tm_q_differs(const rmk_mover_report *r)
{
    rmk_real lo;
    rmk_real slot_mean;
    rmk_real sweep_mean;
    rmk_real d;
    rmk_real tol;
    tm_q_recount(&tm_demo.mover, &lo, &slot_mean, &sweep_mean);
    if (r->min_q != lo) {
        return true;
    }
    if (r->q_refreshed == 0u) {
        return r->mean_q != slot_mean && r->mean_q != sweep_mean;
    }
    d = r->mean_q - slot_mean;
    d = d < RMK_R(0.0) ? -d : d;
    tol = RMK_R(2.0) * (rmk_real)(tm_demo.mesh.nt + 2u * RMK_MOVE_QFIX_MAX) * RMK_REAL_EPSILON;
    if (d > tm_mean_dev) {
        tm_mean_dev = d;
    }
    return !(d <= tol);
}

/* The fixture's arena and the mover's defaults without a domain (the
 * demo sets its own). */
static void tm_arena_defaults(rmk_test *t, rmk_arena *arena, rmk_mover_params *prm)
{
    static const rmk_sdf none = { NULL, NULL };
    RMK_CHECK_INT(t, rmk_arena_init(arena, fx_arena_buffer(), FX_ARENA_BYTES), RMK_OK);
    RMK_CHECK_INT(t, rmk_mover_defaults(prm, &none), RMK_OK);
}

static void tm_active_run(rmk_test *t, rmk_demo_move_case kind, rmk_real tol, size_t *moved_at,
                          size_t *refreshed)
{
    size_t at = t->quick ? 100u : 250u; /* the period compared (the geometry moving) */
    rmk_arena arena;
    rmk_mover_params prm;
    size_t k;
    size_t bad = 0u;
    size_t over = 0u;
    size_t low = 0u;
    size_t q_off = 0u;
    *moved_at = 0u;
    *refreshed = 0u;
    tm_arena_defaults(t, &arena, &prm);
    prm.active_tol = tol;
    prm.active_full = 8u;
    if (!RMK_CHECK_INT(t, rmk_demo_move_setup(&tm_demo, kind, RMK_R(2.0), 1000u, &prm, &arena),
                       RMK_OK)) {
        return;
    }
    for (k = 0u; k < at + 1u; k++) {
        rmk_mover_report r;
        size_t v;
        int st;
        if (k == at) {
            for (v = 0u; v < 2u * (size_t)tm_demo.mesh.nv; v++) {
                tm_xy_before[v] = tm_demo.mesh.xy[v];
            }
        }
        st = rmk_demo_move_step(&tm_demo, RMK_MOVE_NO_BUDGET, &r);
        if (st != RMK_OK) {
            RMK_CHECK_INT(t, st, RMK_OK);
            return;
        }
        if (rmk_mesh2_check(&tm_demo.mesh, NULL) != RMK_OK) {
            bad++;
        }
        if (r.work > rmk_mover_max_units(&tm_demo.prm, tm_demo.mover.ncorners, tm_demo.mesh.nv,
                                         tm_demo.mesh.nt)) {
            over++;
        }
        if (r.q_measured && r.min_q < RMK_R(0.3)) {
            low++;
        }
        if (r.q_measured && tm_q_differs(&r)) {
            /* the report's q is the mesh's (the quality stage takes the
             * sweep's q of the triangles it left) */
            q_off++;
        }
        if (r.q_refreshed > 0u) {
            (*refreshed)++;
        }
        if (k == at) {
            for (v = 0u; v < (size_t)tm_demo.mesh.nv && 2u * v + 1u < 2u * FX_MAX_V; v++) {
                if (rmk_mesh2_vertex_live(&tm_demo.mesh, (rmk_index)v) &&
                    (tm_demo.mesh.xy[2u * v] != tm_xy_before[2u * v] ||
                     tm_demo.mesh.xy[2u * v + 1u] != tm_xy_before[2u * v + 1u])) {
                    (*moved_at)++;
                }
            }
        }
    }
    RMK_CHECK_INT(t, (int64_t)bad, 0);
    RMK_CHECK_INT(t, (int64_t)over, 0);
    RMK_CHECK_INT(t, (int64_t)low, 0);
    RMK_CHECK_INT(t, (int64_t)q_off, 0);
    RMK_CHECK_INT(t, rmk_demo_move_end(&tm_demo), RMK_OK);
}

static void test_active_set_moves_only_near_the_motion(rmk_test *t)
{
    size_t all;
    size_t some;
    size_t fixed_all;
    size_t fixed;
    unsigned c;
    for (c = 0u; c < 2u; c++) {
        rmk_demo_move_case kind = c == 0u ? RMK_DEMO_MOVE_ROTATING_ELLIPSE : RMK_DEMO_MOVE_PISTON;
        tm_active_run(t, kind, RMK_R(0.0), &all, &fixed_all);
        tm_active_run(t, kind, RMK_R(0.01), &some, &fixed);
        RMK_CHECK(t, some > 0u);
        RMK_CHECK(t, 4u * some < 3u * all);
        /* the quality stage's short path needs the active set's qc; with
         * it, the periods whose sweep changed the mesh take it */
        RMK_CHECK_INT(t, (int64_t)fixed_all, 0);
        RMK_CHECK(t, fixed > 0u);
        if (!t->quick) {
            rmk_test_write("    active set, period 250: vertices moved ");
            /* (quick runs, the targets: period 100) */
            rmk_test_putu(some);
            rmk_test_write(" of ");
            rmk_test_putu(all);
            rmk_test_write("; quality's short path in ");
            rmk_test_putu(fixed);
            rmk_test_write(" periods, mean q off by at most ");
            rmk_test_putu((size_t)(tm_mean_dev / RMK_REAL_EPSILON));
            rmk_test_write(" eps\n");
        }
    }
}

/* A q the sweep measured is taken again while no corner of its triangle
 * moved (the q cache). The caller may change the mesh between calls with
 * rmk's operators; a collapse changes the slot counts or free lists, so
 * the mover measures every triangle again. Piston demo, scale 2, the
 * defaults, the geometry held (most of the mesh at rest, its q from the
 * cache): after 20 periods the caller collapses an interior edge between
 * two calls; the next call's sweep takes no q from the cache (the one
 * after it does again), and every report after it (each call a whole
 * cycle) gives the mesh's min q and mean q bit for bit. */
static void test_q_after_the_callers_collapse_is_the_meshes(rmk_test *t)
{
    rmk_arena arena;
    rmk_mover_params prm;
    size_t k;
    size_t q_off = 0u;
    size_t measured = 0u;
    bool collapsed = false;
    tm_arena_defaults(t, &arena, &prm);
    if (!RMK_CHECK_INT(t, rmk_demo_move_setup(&tm_demo, RMK_DEMO_MOVE_PISTON, RMK_R(2.0), 1000u,
                                              &prm, &arena),
                       RMK_OK)) {
        return;
    }
    for (k = 0u; k < 30u; k++) {
        rmk_mover_report r;
        int st;
        if (k == 20u) {
            /* an interior edge the collapse takes, in the part of the
             * mesh at rest (no active-set byte but ON at either end: the
             * q of their triangles would be taken from the cache) */
            rmk_mesh2 *m = &tm_demo.mesh;
            const uint8_t *act = tm_demo.mover.act;
            size_t e;
            for (e = 0u; e < 3u * (size_t)m->nt && !collapsed; e++) { /* bound: 3 nt half-edges */
                rmk_index a = m->tri[e];
                rmk_index b = m->tri[rmk_edge_next((rmk_index)e)];
                if (a != RMK_NONE && m->adj[e] != RMK_NONE &&
                    ((m->vflag[a] | m->vflag[b]) & RMK_VF_BOUNDARY) == 0u &&
                    ((act[a] | act[b]) & ~RMK_SMOOTH_ACT_ON) == 0u) {
                    collapsed = rmk_mesh2_collapse(m, (rmk_index)e, RMK_COLLAPSE_ORG, NULL, NULL) ==
                                RMK_OK;
                }
            }
        }
        st = rmk_mover_period(&tm_demo.mover, RMK_MOVE_NO_BUDGET, &r);
        if (!RMK_CHECK_INT(t, st, RMK_OK)) {
            break;
        }
        if (k == 20u) {
            /* the call saw the change: its sweep took no q from the cache */
            RMK_CHECK(t, !tm_demo.mover.qc_use);
        } else if (k == 19u || k == 21u) {
            RMK_CHECK(t, tm_demo.mover.qc_use); /* at rest it does */
        } else {
            /* the periods before and after */
        }
        if (k >= 20u && r.q_measured) {
            measured++;
            q_off += tm_q_differs(&r) ? 1u : 0u;
        }
    }
    RMK_CHECK(t, collapsed);
    RMK_CHECK_INT(t, (int64_t)measured, 10);
    RMK_CHECK_INT(t, (int64_t)q_off, 0);
    RMK_CHECK_INT(t, rmk_demo_move_end(&tm_demo), RMK_OK);
}

/* The boundary in the active set: a boundary vertex joins the spring
 * iteration only when the moved phi = 0 is more than active_tol h away
 * from it (or it or a neighbour moved, or its slice comes). The ellipse
 * demo (scale 2, the defaults) first rests for 40 periods with its
 * geometry held, so the set decays to the slices; then the ellipse turns.
 * Over the turning periods every boundary vertex but a corner stays
 * within 2 active_tol h of phi = 0 (each step moves the ellipse's tips by
 * ~0.02 h, so its vertices, which rested, must be the ones phi calls
 * in), and over those periods at most 60% of the boundary vertices were
 * in the iterations (46% measured): the box does not move (all of them
 * were, before this rule). */
static void test_boundary_rests_where_the_geometry_stays(rmk_test *t)
{
    size_t n = t->quick ? 100u : 250u;
    static const rmk_sdf none = { NULL, NULL };
    rmk_arena arena;
    rmk_mover_params prm;
    rmk_real worst = RMK_R(0.0);
    size_t k;
    size_t nb = 0u;
    size_t on = 0u;
    RMK_CHECK_INT(t, rmk_arena_init(&arena, fx_arena_buffer(), FX_ARENA_BYTES), RMK_OK);
    RMK_CHECK_INT(t, rmk_mover_defaults(&prm, &none), RMK_OK);
    if (!RMK_CHECK_INT(t, rmk_demo_move_setup(&tm_demo, RMK_DEMO_MOVE_ROTATING_ELLIPSE, RMK_R(2.0),
                                              1000u, &prm, &arena),
                       RMK_OK)) {
        return;
    }
    for (k = 0u; k < 40u; k++) { /* the geometry held at step 0 */
        rmk_mover_report r;
        if (!RMK_CHECK_INT(t, rmk_mover_period(&tm_demo.mover, RMK_MOVE_NO_BUDGET, &r), RMK_OK)) {
            break;
        }
    }
    for (k = 0u; k < n; k++) {
        const rmk_mesh2 *m = &tm_demo.mesh;
        rmk_mover_report r;
        size_t v;
        if (!RMK_CHECK_INT(t, rmk_demo_move_step(&tm_demo, RMK_MOVE_NO_BUDGET, &r), RMK_OK)) {
            break;
        }
        for (v = 0u; v < (size_t)m->nv; v++) {
            uint8_t fl = m->vflag[v];
            rmk_real f;
            if ((fl & (RMK_VF_DELETED | RMK_VF_BOUNDARY | RMK_VF_CORNER)) != RMK_VF_BOUNDARY) {
                continue;
            }
            f = tm_demo.sdf.phi(&m->xy[2u * v], tm_demo.sdf.ctx) / m->h[v];
            f = f < RMK_R(0.0) ? -f : f;
            worst = f > worst ? f : worst;
            nb++;
            on += (tm_demo.mover.act[v] & RMK_SMOOTH_ACT_ON) != 0u ? 1u : 0u;
        }
    }
    RMK_CHECK(t, worst <= RMK_R(2.0) * prm.active_tol);
    RMK_CHECK(t, nb > 0u);
    RMK_CHECK(t, 5u * on <= 3u * nb);
    if (!t->quick) {
        rmk_test_write("    boundary vertices in the iterations: ");
        rmk_test_putu(on);
        rmk_test_write(" of ");
        rmk_test_putu(nb);
        rmk_test_write("\n");
    }
    RMK_CHECK_INT(t, rmk_demo_move_end(&tm_demo), RMK_OK);
}

/* Edges of tm_mesh longer than alpha h (rmk_density_measure with the
 * mover's thresholds and the vertex sizes). */
static size_t tm_long_edges(const rmk_mover_params *prm)
{
    rmk_density_options o;
    rmk_density_stats ds;
    (void)rmk_density_defaults(&o);
    o.alpha = prm->alpha;
    o.beta = prm->beta;
    if (rmk_density_measure(&tm_mesh, &o, &ds) != RMK_OK) {
        return (size_t)-1;
    }
    return ds.long_edges;
}

/* min q of tm_mesh (rmk_mesh2_stats_compute; 0 if it fails). */
static rmk_real tm_min_q(void)
{
    rmk_mesh2_stats st;
    return rmk_mesh2_stats_compute(&tm_mesh, &st) == RMK_OK ? st.min_q : RMK_R(0.0);
}

/* The grid of tm_setup at rest, changed by the caller, under `budget`
 * units per call (RMK_MOVE_NO_BUDGET for the control): one cycle, i.e.
 * calls until one returns RMK_OK (at most 40000 calls). False when a
 * call fails (a failed check) or the cycle does not end. */
static bool tm_rest_cycle(rmk_test *t, size_t budget)
{
    size_t k;
    for (k = 0u; k < 40000u; k++) { /* bound: 40000 calls */
        rmk_mover_report r;
        int st = rmk_mover_period(&tm_mover, budget, &r);
        if (st == RMK_OK) {
            return true;
        }
        if (st != RMK_E_BUDGET) {
            RMK_CHECK_INT(t, st, RMK_OK);
            return false;
        }
    }
    return false; /* the caller counts the cycles that ended */
}

/* A split the call cannot pay waits for the next call. The grid at rest
 * with two neighbouring vertices wanting 0.6 h, so that some of their
 * edges are longer than alpha h; 30 cycles under each budget of 3 .. 80
 * units per call (below 1 + RMK_MOVE_OP_UNITS = 9 no operation fits in
 * a call: each waits once, then goes on without it; those budgets only
 * have to complete their 30 cycles, a valid mesh). At rest every cycle's
 * work before the sweep is the same, so the calls end at the same places
 * cycle after cycle: a triangle the sweep reaches with fewer units left
 * than an operation costs was passed over for good (budgets 12, 13 and 26
 * ended 14, 11 and 13 cycles in a row with a long edge, to the end, and
 * budget 9 all 30). Now
 * it waits: no budget ends more than 3 cycles in a row with an edge
 * longer than alpha h (a split's polish can stretch an edge the sweep has
 * passed; measured: at most 1), as without a budget (the control, budget
 * 2 here). */
static void test_split_the_call_cannot_pay_waits_for_the_next(rmk_test *t)
{
    size_t budget;
    size_t worst = 0u;
    size_t worst_budget = 0u;
    for (budget = 2u; budget <= 80u; budget++) {
        rmk_mover_params prm;
        size_t cycles;
        size_t run = 0u;
        size_t b = budget == 2u ? RMK_MOVE_NO_BUDGET : budget;
        rmk_index v0 = (rmk_index)(2u * (TM_NX + 1u) + 5u); /* interior, row 2 */
        if (!RMK_CHECK_INT(t, tm_setup(), RMK_OK)) {
            return;
        }
        tm_mesh.h[v0] = (rmk_real)(0.6 * TM_H);
        tm_mesh.h[v0 + 1u] = (rmk_real)(0.6 * TM_H);
        if (!RMK_CHECK_INT(t, tm_start(&prm), RMK_OK)) {
            return;
        }
        RMK_CHECK(t, tm_long_edges(&prm) > 0u);
        for (cycles = 0u; cycles < 30u && tm_rest_cycle(t, b); cycles++) {
            run = tm_long_edges(&prm) > 0u ? run + 1u : 0u;
            if (budget >= 1u + RMK_MOVE_OP_UNITS && run > worst) {
                worst = run;
                worst_budget = budget;
            }
        }
        RMK_CHECK_INT(t, (int64_t)cycles, 30);
        RMK_CHECK_INT(t, rmk_mesh2_check(&tm_mesh, NULL), RMK_OK);
        RMK_CHECK_INT(t, rmk_mover_end(&tm_mover), RMK_OK);
    }
    RMK_CHECK(t, worst <= 3u);
    if (worst > 3u) {
        rmk_test_write("    long edges for cycles in a row: ");
        rmk_test_putu(worst);
        rmk_test_write(" at budget ");
        rmk_test_putu(worst_budget);
        rmk_test_write("\n");
    }
}

/* A flip or polish the call cannot pay waits for the next call too. The
 * grid at rest with one interior vertex held (RMK_VF_FIXED) 0.42 h right
 * and 0.4 h up of its place, so its triangles are poor (min q 0.06) and
 * only flips and the polish of the others can mend them; 30 cycles under
 * each budget of 3 .. 80 units (the mends from 9 on, as above). Without
 * a budget min q ends at 0.71.
 * Before, the calls ended at the same places cycle after cycle and 19 of
 * the budgets 9 .. 80 ended more than 0.01 lower, the lowest at 0.000;
 * now every budget ends within 0.01 of the run without a budget
 * (measured: the same 0.710). */
static void test_flip_the_call_cannot_pay_waits_for_the_next(rmk_test *t)
{
    size_t budget;
    size_t off = 0u;
    rmk_real control = RMK_R(0.0);
    rmk_real worst = RMK_R(1.0);
    for (budget = 2u; budget <= 80u; budget++) {
        rmk_mover_params prm;
        size_t cycles;
        size_t b = budget == 2u ? RMK_MOVE_NO_BUDGET : budget;
        rmk_index v0 = (rmk_index)(2u * (TM_NX + 1u) + 5u); /* interior, row 2 */
        rmk_real q;
        if (!RMK_CHECK_INT(t, tm_setup(), RMK_OK)) {
            return;
        }
        tm_mesh.xy[2u * v0] += (rmk_real)(0.42 * TM_H);
        tm_mesh.xy[2u * v0 + 1u] += (rmk_real)(0.40 * TM_H);
        tm_mesh.vflag[v0] |= RMK_VF_FIXED;
        if (!RMK_CHECK_INT(t, tm_start(&prm), RMK_OK)) {
            return;
        }
        RMK_CHECK(t, tm_min_q() < RMK_R(0.1));
        cycles = 0u;
        while (cycles < 30u && tm_rest_cycle(t, b)) {
            cycles++;
        }
        RMK_CHECK_INT(t, (int64_t)cycles, 30);
        RMK_CHECK_INT(t, rmk_mesh2_check(&tm_mesh, NULL), RMK_OK);
        q = tm_min_q();
        if (budget == 2u) {
            control = q;
        } else if (budget >= 1u + RMK_MOVE_OP_UNITS && q < control - RMK_R(0.01)) {
            off++;
            worst = q < worst ? q : worst;
        } else {
            /* below one operation per call: only the 30 cycles count */
        }
        RMK_CHECK_INT(t, rmk_mover_end(&tm_mover), RMK_OK);
    }
    RMK_CHECK(t, control > RMK_R(0.6));
    RMK_CHECK_INT(t, (int64_t)off, 0);
    if (off > 0u) {
        rmk_test_write("    budgets ending below the control's min q: ");
        rmk_test_putu(off);
        rmk_test_write(", lowest x1000 ");
        rmk_test_putu((size_t)(worst * RMK_R(1000.0)));
        rmk_test_write("\n");
    }
}

/* ------------------------------------------------ the caps of the mover */

/* The corner at the origin wants to go (0.5, 0.5) = 2 h into the mesh,
 * past its neighbours; the other corners stay. */
static int tm_corner_inward(const rmk_real p[2], rmk_real radius, rmk_real out[2], bool *found,
                            void *ctx)
{
    (void)radius;
    (void)ctx;
    /* asked from the corner's start or from the place found there (the
     * mover searches from where it last found the place) */
    *found = (p[0] == RMK_R(0.0) && p[1] == RMK_R(0.0)) ||
             (p[0] == RMK_R(0.5) && p[1] == RMK_R(0.5));
    if (*found) {
        out[0] = RMK_R(0.5);
        out[1] = RMK_R(0.5);
    }
    return RMK_OK;
}

/* A corner whose move would fold its fan, with no halving allowed: every
 * sub-step's one try is refused, so the corner waits where it is and the
 * sub-steps run to max_substeps (RMK_MOVE_MAX_SUBSTEPS, the longest
 * cycle); the call returns RMK_OK with the corner lagging, not caught up,
 * within its work bound, the mesh valid. The control, 4 halvings and one
 * sub-step: the corner moves by the wanted step halved j times, 1 <= j <= 4. */
static void test_corner_that_cannot_move_waits_at_its_halving_cap(rmk_test *t)
{
    unsigned pass;
    for (pass = 0u; pass < 2u; pass++) {
        rmk_mover_params prm;
        rmk_mover_report r;
        rmk_real dx = RMK_R(0.5);
        rmk_real dy = RMK_R(0.5);
        bool halved = false;
        unsigned j;
        RMK_CHECK_INT(t, tm_setup(), RMK_OK);
        RMK_CHECK(t, tm_mesh.xy[0] == RMK_R(0.0) && tm_mesh.xy[1] == RMK_R(0.0));
        RMK_CHECK_INT(t, rmk_mover_defaults(&prm, &tm_sdf), RMK_OK);
        prm.corner = tm_corner_inward;
        prm.max_step = RMK_R(4.0); /* the whole 2.8 h in one try */
        prm.halvings = pass == 0u ? 0u : 4u;
        prm.max_substeps = pass == 0u ? RMK_MOVE_MAX_SUBSTEPS : 1u;
        if (!RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, &prm), RMK_OK)) {
            return;
        }
        RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r), RMK_OK);
        RMK_CHECK_INT(t, rmk_mesh2_check(&tm_mesh, NULL), RMK_OK);
        RMK_CHECK_INT(t, (int64_t)r.corners_lagging, 1);
        RMK_CHECK(t, !r.caught_up);
        RMK_CHECK_INT(t, (int64_t)r.substeps, (int64_t)prm.max_substeps);
        RMK_CHECK(t, r.work <= rmk_mover_max_units(&prm, tm_mover.ncorners, tm_mesh.nv, tm_mesh.nt));
        if (pass == 0u) {
            RMK_CHECK(t, tm_mesh.xy[0] == RMK_R(0.0) && tm_mesh.xy[1] == RMK_R(0.0));
        } else {
            for (j = 1u; j <= prm.halvings; j++) {
                dx *= RMK_R(0.5);
                dy *= RMK_R(0.5);
                if (tm_mesh.xy[0] == dx && tm_mesh.xy[1] == dy) {
                    halved = true;
                }
            }
            RMK_CHECK(t, halved);
        }
        RMK_CHECK_INT(t, rmk_mover_end(&tm_mover), RMK_OK);
    }
}

/* Is the interior edge e not locally Delaunay? */
static size_t tm_non_delaunay(void)
{
    size_t n = 0u;
    rmk_index e;
    for (e = 0u; e < 3u * (rmk_index)tm_mesh.nt; e++) {
        bool wanted = false;
        if (rmk_mesh2_triangle_live(&tm_mesh, rmk_edge_tri(e)) && tm_mesh.adj[e] != RMK_NONE &&
            e < tm_mesh.adj[e] && rmk_mesh2_flip_wanted_delaunay(&tm_mesh, e, &wanted) == RMK_OK &&
            wanted) {
            n++;
        }
    }
    return n;
}

/* The regular n-gon (n = 6 or 12) on the unit circle, triangulated as a
 * fan from vertex 0 (every triangle on the same circle), sizes h. */
static int tm_polygon_fan(unsigned n, rmk_real h)
{
    static const double c12[12] = { 1.0, 0.8660254037844386, 0.5, 0.0, -0.5, -0.8660254037844386,
                                    -1.0, -0.8660254037844386, -0.5, 0.0, 0.5, 0.8660254037844386 };
    unsigned step = 12u / n;
    unsigned i;
    size_t v;
    int st;
    fx_a.nv = n;
    fx_a.nt = n - 2u;
    for (i = 0u; i < n; i++) {
        fx_a.xy[2u * i] = (rmk_real)c12[(i * step) % 12u];
        fx_a.xy[2u * i + 1u] = (rmk_real)c12[(i * step + 9u) % 12u]; /* sin = cos(a - 90) */
    }
    for (i = 0u; i + 2u < n; i++) {
        fx_a.tri[3u * i] = 0u;
        fx_a.tri[3u * i + 1u] = (rmk_index)(i + 1u);
        fx_a.tri[3u * i + 2u] = (rmk_index)(i + 2u);
    }
    st = fx_mesh_from(&tm_arena, &tm_mesh, &fx_a, TM_MAX_V, TM_MAX_T);
    for (v = 0u; v < fx_a.nv; v++) {
        tm_mesh.h[v] = h;
    }
    if (st == RMK_OK) {
        st = rmk_geom_init(&tm_geom, tm_nodes, 2u);
    }
    if (st == RMK_OK) {
        st = rmk_geom_add_circle(&tm_geom, RMK_R(0.0), RMK_R(0.0), RMK_R(1.0));
    }
    if (st == RMK_OK) {
        st = rmk_geom_finish(&tm_geom, NULL);
    }
    if (st == RMK_OK) {
        st = rmk_geom_sdf(&tm_geom, &tm_sdf);
    }
    return st;
}

/* A split inside a fan of one circle: every edge of the new vertex's link
 * that is not on the boundary wants a Delaunay flip, one after the other.
 * In the 12-gon (8 flips to finish) the clean-up stops at
 * RMK_MOVE_LEGALIZE flips, non-Delaunay edges stay for later cycles, the
 * call is RMK_OK and the mesh valid; in the hexagon (2 flips) it finishes.
 * One split per cycle (max_ops 1: the sweep adds at most one flip). */
static void test_split_clean_up_stops_at_its_flip_cap(rmk_test *t)
{
    unsigned n;
    for (n = 6u; n <= 12u; n += 6u) {
        rmk_mover_params prm;
        rmk_mover_report r;
        rmk_mesh2_stats stats;
        /* diagonal (0, 2) longer than alpha h, the sides neither long nor short */
        rmk_real h = n == 6u ? RMK_R(1.0) : RMK_R(0.5);
        if (!RMK_CHECK_INT(t, tm_polygon_fan(n, h), RMK_OK)) {
            return;
        }
        RMK_CHECK_INT(t, rmk_mover_defaults(&prm, &tm_sdf), RMK_OK);
        prm.max_ops = 1u;
        if (!RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, &prm), RMK_OK)) {
            return;
        }
        RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r), RMK_OK);
        RMK_CHECK_INT(t, rmk_mesh2_check(&tm_mesh, NULL), RMK_OK);
        (void)rmk_mesh2_stats_compute(&tm_mesh, &stats);
        RMK_CHECK_INT(t, stats.inverted + stats.degenerate, 0);
        RMK_CHECK_INT(t, (int64_t)r.splits, 1);
        RMK_CHECK(t, r.flips <= RMK_MOVE_LEGALIZE + prm.max_ops);
        if (n == 12u) {
            RMK_CHECK(t, r.flips >= RMK_MOVE_LEGALIZE);
            RMK_CHECK(t, tm_non_delaunay() > 0u);
        } else {
            RMK_CHECK(t, r.flips < RMK_MOVE_LEGALIZE);
            RMK_CHECK_INT(t, (int64_t)tm_non_delaunay(), 0);
        }
        RMK_CHECK_INT(t, rmk_mover_end(&tm_mover), RMK_OK);
    }
}

/* Triangles around v (a walk of its fan, at most nt steps). */
static size_t tm_degree(rmk_index v)
{
    rmk_index e0 = tm_mesh.vtri[v];
    rmk_index e = e0;
    size_t n = 0u;
    size_t k;
    for (k = 0u; k < (size_t)tm_mesh.nt; k++) {
        n++;
        e = rmk_edge_turn_ccw(&tm_mesh, e);
        if (e == RMK_NONE || e == e0) {
            break;
        }
    }
    return n;
}

/* Size 1 within 0.75 of the origin, *ctx (the rim's) from 0.95 on,
 * linear between: the hubs' spokes are neither long nor short, nor are
 * the rim's edges. */
static rmk_real tm_hub_size(const rmk_real p[2], void *ctx)
{
    rmk_real r = rmk_sqrt(p[0] * p[0] + p[1] * p[1]);
    rmk_real rim = *(const rmk_real *)ctx;
    if (r <= RMK_R(0.75)) {
        return RMK_R(1.0);
    }
    if (r >= RMK_R(0.95)) {
        return rim;
    }
    return RMK_R(1.0) - (RMK_R(1.0) - rim) * (r - RMK_R(0.75)) / RMK_R(0.2);
}

static rmk_index tm_max_degree_vertex(void)
{
    rmk_index best = 0u;
    size_t most = 0u;
    rmk_index v;
    for (v = 0u; v < (rmk_index)tm_mesh.nv; v++) {
        if (rmk_mesh2_vertex_live(&tm_mesh, v) && tm_degree(v) > most) {
            most = tm_degree(v);
            best = v;
        }
    }
    return best;
}

/* The box [-1, 1] x [y0, 1] as the domain, its corners flagged. */
static int tm_box(rmk_real y0)
{
    size_t v;
    int st = rmk_geom_init(&tm_geom, tm_nodes, 2u);
    if (st == RMK_OK) {
        st = rmk_geom_add_box(&tm_geom, RMK_R(-1.0), y0, RMK_R(1.0), RMK_R(1.0));
    }
    if (st == RMK_OK) {
        st = rmk_geom_finish(&tm_geom, NULL);
    }
    if (st == RMK_OK) {
        st = rmk_geom_sdf(&tm_geom, &tm_sdf);
    }
    for (v = 0u; v < (size_t)tm_mesh.nv; v++) {
        const rmk_real *p = &tm_mesh.xy[2u * v];
        if ((p[0] == RMK_R(-1.0) || p[0] == RMK_R(1.0)) && (p[1] == y0 || p[1] == RMK_R(1.0))) {
            tm_mesh.vflag[v] |= RMK_VF_CORNER;
        }
    }
    return st;
}

/* Rim point i of 4k on the square [-1, 1]^2, counter-clockwise from (1, -1). */
static void tm_rim(unsigned k, unsigned i, rmk_real *p)
{
    rmk_real s = (rmk_real)(i % k) * RMK_R(2.0) / (rmk_real)k - RMK_R(1.0);
    switch ((i / k) % 4u) {
    case 0u: p[0] = RMK_R(1.0); p[1] = s; break;
    case 1u: p[0] = -s; p[1] = RMK_R(1.0); break;
    case 2u: p[0] = RMK_R(-1.0); p[1] = -s; break;
    default: p[0] = s; p[1] = RMK_R(-1.0); break;
    }
}

/* Two hubs A = 0 at (-0.01, 0) and B = 1 at (0.01, 0) inside a square
 * rim of 4k vertices (2 ..): B takes the rim's right half, A the left,
 * the edge A - B is in the two triangles listed first (to the rim's top
 * and bottom middle). Each hub has 2k + 2 triangles. */
static void tm_two_hubs(unsigned k)
{
    unsigned n = 4u * k;
    unsigned top = k + k / 2u;
    unsigned bottom = 3u * k + k / 2u;
    unsigned i;
    size_t t = 0u;
    fx_a.nv = n + 2u;
    fx_a.xy[0] = RMK_R(-0.01);
    fx_a.xy[1] = RMK_R(0.0);
    fx_a.xy[2] = RMK_R(0.01);
    fx_a.xy[3] = RMK_R(0.0);
    for (i = 0u; i < n; i++) {
        tm_rim(k, i, &fx_a.xy[2u * (i + 2u)]);
    }
    fx_a.tri[0] = 0u; fx_a.tri[1] = 1u; fx_a.tri[2] = (rmk_index)(2u + top);
    fx_a.tri[3] = 1u; fx_a.tri[4] = 0u; fx_a.tri[5] = (rmk_index)(2u + bottom);
    t = 2u;
    for (i = 0u; i < n; i++) {
        /* the edge (i, i + 1) is B's from the bottom middle to the top middle */
        bool right = i >= bottom || i < top;
        fx_a.tri[3u * t] = right ? 1u : 0u;
        fx_a.tri[3u * t + 1u] = (rmk_index)(2u + i);
        fx_a.tri[3u * t + 2u] = (rmk_index)(2u + (i + 1u) % n);
        t++;
    }
    fx_a.nt = t;
}

/* Fans at and above RMK_OPS_MAX_DEGREE in the mover; the sweep does
 * density control only (flip_q 0: no flips, no polish), the springs
 * hardly move (dt 1e-4), the domain's top rises 0.001 per period, so the
 * boundary moves and the carry has motion to spread. (k = 16) The short
 * edge between two hubs of 34 triangles is collapsed into a fan of
 * exactly RMK_OPS_MAX_DEGREE: the clean-up walk after the collapse
 * (legalize) and, in the next cycles, the carry's walk of that fan run
 * their whole RMK_OPS_MAX_DEGREE steps. (k = 17) Hubs of 36: the merged
 * fan would have 68, the collapse refuses (its degree cap) and the sweep
 * goes on. (boundary) A boundary vertex of 72 triangles: its tangent
 * walk stops at the cap, so the carry does not slide it and its motion is
 * kept whole. (interior) A hub of 80 spokes: the carry's walk of its fan
 * stops at the cap, the hub takes the mean motion of its first
 * RMK_OPS_MAX_DEGREE neighbours. Every call RMK_OK, every mesh valid. */
static void test_fans_at_the_degree_cap_keep_the_mover_valid(rmk_test *t)
{
    static rmk_real rim;
    unsigned part;
    for (part = 0u; part < 4u; part++) {
        rmk_mover_params prm;
        rmk_mover_report r;
        size_t bad = 0u;
        size_t k;
        size_t v;
        if (part < 2u) {
            tm_two_hubs(part == 0u ? 16u : 17u);
        } else if (part == 3u) {
            unsigned i;
            unsigned n = 80u;
            fx_a.nv = n + 1u;
            fx_a.nt = n;
            fx_a.xy[0] = RMK_R(0.0);
            fx_a.xy[1] = RMK_R(0.0);
            for (i = 0u; i < n; i++) {
                tm_rim(n / 4u, i, &fx_a.xy[2u * (i + 1u)]);
                fx_a.tri[3u * i] = 0u;
                fx_a.tri[3u * i + 1u] = (rmk_index)(i + 1u);
                fx_a.tri[3u * i + 2u] = (rmk_index)((i + 1u) % n + 1u);
            }
        } else {
            /* hub 0 at the origin on the bottom side of [-1, 1] x [0, 1],
             * the rim (1, 0) -> (1, 1) -> (-1, 1) -> (-1, 0) in 72 pieces */
            unsigned i;
            unsigned m = 18u;
            fx_a.nv = 4u * m + 2u;
            fx_a.nt = 4u * m;
            fx_a.xy[0] = RMK_R(0.0);
            fx_a.xy[1] = RMK_R(0.0);
            for (i = 0u; i <= 4u * m; i++) {
                rmk_real *p = &fx_a.xy[2u * (i + 1u)];
                rmk_real s = (rmk_real)(i % m) / (rmk_real)m;
                if (i < m) {
                    p[0] = RMK_R(1.0); p[1] = s;
                } else if (i < 3u * m) {
                    p[0] = RMK_R(1.0) - (rmk_real)(i - m) / (rmk_real)m; p[1] = RMK_R(1.0);
                } else {
                    p[0] = RMK_R(-1.0); p[1] = RMK_R(1.0) - (rmk_real)(i - 3u * m) / (rmk_real)m;
                }
                if (i < 4u * m) {
                    fx_a.tri[3u * i] = 0u;
                    fx_a.tri[3u * i + 1u] = (rmk_index)(i + 1u);
                    fx_a.tri[3u * i + 2u] = (rmk_index)(i + 2u);
                }
            }
        }
        if (!RMK_CHECK_INT(t, fx_mesh_from(&tm_arena, &tm_mesh, &fx_a, TM_MAX_V, TM_MAX_T),
                           RMK_OK) ||
            !RMK_CHECK_INT(t, tm_box(part == 2u ? RMK_R(0.0) : RMK_R(-1.0)), RMK_OK)) {
            return;
        }
        /* rim edges 2 / k (1 / 18 for the boundary hub): within [beta h, alpha h] */
        rim = part == 2u ? RMK_R(0.08) : RMK_R(0.1);
        for (v = 0u; v < fx_a.nv; v++) {
            tm_mesh.h[v] = tm_hub_size(&tm_mesh.xy[2u * v], &rim);
        }
        RMK_CHECK_INT(t, rmk_mover_defaults(&prm, &tm_sdf), RMK_OK);
        prm.size.fn = tm_hub_size;
        prm.size.ctx = &rim;
        prm.dt = RMK_R(1e-4);
        prm.carry = RMK_R(0.9); /* the carry's walks are the point */
        prm.flip_q = RMK_R(0.0);
        prm.polish_q = RMK_R(0.0);
        if (!RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, &prm), RMK_OK)) {
            return;
        }
        if (part < 2u) {
            RMK_CHECK_INT(t, tm_degree(0u), tm_degree(1u));
            RMK_CHECK(t, tm_degree(0u) < RMK_OPS_MAX_DEGREE);
        } else {
            RMK_CHECK(t, tm_degree(0u) > RMK_OPS_MAX_DEGREE);
            RMK_CHECK(t, ((tm_mesh.vflag[0] & RMK_VF_BOUNDARY) != 0u) == (part == 2u));
        }
        for (k = 0u; k < 3u; k++) {
            int st;
            tm_nodes[0].u.box.cy += RMK_R(0.0005);
            tm_nodes[0].u.box.hy += RMK_R(0.0005);
            st = rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r);
            if (!RMK_CHECK_INT(t, st, RMK_OK)) {
                break;
            }
            if (rmk_mesh2_check(&tm_mesh, NULL) != RMK_OK) {
                bad++;
            }
            if (k == 0u && part == 0u) {
                /* the hubs are one, with their 64 triangles */
                RMK_CHECK(t, r.collapses >= 1u);
                RMK_CHECK_INT(t, tm_degree(tm_max_degree_vertex()), RMK_OPS_MAX_DEGREE);
            }
        }
        if (part == 1u) {
            RMK_CHECK(t, rmk_mesh2_vertex_live(&tm_mesh, 0u) && rmk_mesh2_vertex_live(&tm_mesh, 1u));
        }
        if (part >= 2u) {
            RMK_CHECK(t, tm_degree(0u) > RMK_OPS_MAX_DEGREE); /* still a hub at the end */
        }
        RMK_CHECK_INT(t, (int64_t)bad, 0);
        RMK_CHECK_INT(t, rmk_mover_end(&tm_mover), RMK_OK);
    }
}

/* The spring stage's chunks: with a deadline (one that never runs out)
 * every spring iteration is run in chunks of RMK_MOVE_CHUNK units, many
 * passes of run_springs' loop; without one in a single pass. The loop's
 * pass cap (one pass per unit of an iteration, plus one) is never met:
 * both runs end every call with RMK_OK, and give the same mesh. */
static void test_spring_chunks_give_the_same_mesh(rmk_test *t)
{
    uint32_t h[2];
    unsigned pass;
    for (pass = 0u; pass < 2u; pass++) {
        rmk_mover_params prm;
        size_t k;
        size_t out = 0u;
        RMK_CHECK_INT(t, tm_init(&prm), RMK_OK);
        RMK_CHECK_INT(t, rmk_mover_end(&tm_mover), RMK_OK);
        prm.deadline = pass == 0u ? 0u : 0xFFFFFFFFu;
        RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, &prm), RMK_OK);
        for (k = 0u; k < 10u; k++) {
            rmk_mover_report r;
            tm_set_length(RMK_R(3.0) - RMK_R(0.02) * (rmk_real)(k + 1u));
            RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r), RMK_OK);
            if (r.deadline_out || r.budget_out) {
                out++;
            }
        }
        RMK_CHECK_INT(t, (int64_t)out, 0);
        RMK_CHECK_INT(t, rmk_mesh2_check(&tm_mesh, NULL), RMK_OK);
        h[pass] = tm_live_hash(&tm_mesh);
        RMK_CHECK_INT(t, rmk_mover_end(&tm_mover), RMK_OK);
    }
    RMK_CHECK(t, h[0] == h[1]);
}

/* rmk_mover_set_deadline: refused without a mover; a deadline of one
 * cycle cuts the calls (deadline_out), none lets them complete again. */
static void test_set_deadline(rmk_test *t)
{
    rmk_mover_params prm;
    rmk_mover_report r;
    size_t k;
    size_t out = 0u;
    RMK_CHECK_INT(t, rmk_mover_set_deadline(NULL, 1u), RMK_E_ARG);
    RMK_CHECK_INT(t, tm_init(&prm), RMK_OK);
    RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r), RMK_OK);
    RMK_CHECK_INT(t, rmk_mover_set_deadline(&tm_mover, 1u), RMK_OK);
    for (k = 0u; k < 10u; k++) {
        int st = rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r);
        RMK_CHECK(t, st == RMK_OK || st == RMK_E_BUDGET);
        if (st == RMK_E_BUDGET && r.deadline_out && !r.budget_out) {
            out++;
        }
    }
    RMK_CHECK(t, out > 0u);
    RMK_CHECK_INT(t, rmk_mover_set_deadline(&tm_mover, 0u), RMK_OK);
    RMK_CHECK(t, tm_rest_cycle(t, RMK_MOVE_NO_BUDGET));
    RMK_CHECK_INT(t, rmk_mesh2_check(&tm_mesh, NULL), RMK_OK);
    RMK_CHECK_INT(t, rmk_mover_end(&tm_mover), RMK_OK);
    RMK_CHECK_INT(t, rmk_mover_set_deadline(&tm_mover, 1u), RMK_E_ARG);
}

/* A deadline plans with the costs the mover measured (unit_cycles per
 * unit, op_cycles per operation), which a caller may preset. With a
 * deadline of 10^9 cycles (1 s of the host's clock, never reached here):
 * - a unit cost above half the deadline: no unit fits, the call does
 *   nothing (work 0, deadline_out, the same mesh);
 * - an operation cost above the deadline: the channel squeezed to 0.7 of
 *   its length over 40 periods does its springs but no split, collapse,
 *   flip or polish, and the calls that wanted one say deadline_out; the
 *   same run without the preset does operations (so the test can fail);
 *   the calls that waited for an operation make cycles span periods, so
 *   there are fewer spring iterations than periods, but some;
 * - the costs measured are kept and only grow; each stage's rate
 *   (stage_cycles, the most per unit of its stretches of
 *   RMK_MOVE_RATE_UNITS units or more, which plans that stage's
 *   stretches with its burst) is at most unit_cycles, and at least three
 *   stages have one. */
static void test_deadline_plans_with_the_measured_costs(rmk_test *t)
{
    rmk_mover_params prm;
    rmk_mover_report r;
    uint32_t h0;
    unsigned pass;
    RMK_CHECK_INT(t, tm_init(&prm), RMK_OK);
    RMK_CHECK_INT(t, rmk_mover_set_deadline(&tm_mover, 1000000000u), RMK_OK);
    tm_mover.unit_cycles = 600000000u;
    h0 = tm_live_hash(&tm_mesh);
    RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r), RMK_E_BUDGET);
    RMK_CHECK_INT(t, (int64_t)r.work, 0);
    RMK_CHECK(t, r.deadline_out && !r.budget_out);
    RMK_CHECK(t, tm_live_hash(&tm_mesh) == h0);
    RMK_CHECK_INT(t, rmk_mover_end(&tm_mover), RMK_OK);
    for (pass = 0u; pass < 2u; pass++) {
        size_t k;
        size_t ops = 0u;
        size_t out = 0u;
        size_t springs = 0u;
        size_t staged = 0u;
        unsigned i;
        uint32_t unit0;
        RMK_CHECK_INT(t, tm_init(&prm), RMK_OK);
        RMK_CHECK_INT(t, rmk_mover_set_deadline(&tm_mover, 1000000000u), RMK_OK);
        if (pass == 1u) {
            tm_mover.op_cycles = 2000000000u;
        }
        unit0 = tm_mover.unit_cycles;
        for (k = 0u; k < 40u; k++) { /* bound: 40 periods */
            int st;
            tm_set_length(RMK_R(3.0) - RMK_R(0.0225) * (rmk_real)(k + 1u));
            st = rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r);
            RMK_CHECK(t, st == RMK_OK || st == RMK_E_BUDGET);
            RMK_CHECK(t, !r.budget_out);
            ops += r.splits + r.collapses + r.flips + r.polished;
            springs += r.spring_iterations;
            if (r.deadline_out) {
                out++;
            }
            RMK_CHECK(t, tm_mover.unit_cycles >= unit0);
            unit0 = tm_mover.unit_cycles;
            for (i = 0u; i < RMK_MOVE_STAGES; i++) { /* bound: RMK_MOVE_STAGES stages */
                /* a stage's rate is one of the stretches unit_cycles saw */
                RMK_CHECK(t, tm_mover.stage_cycles[i] <= tm_mover.unit_cycles);
                if (k == 39u && tm_mover.stage_cycles[i] > 0u) {
                    staged++;
                }
            }
        }
        RMK_CHECK(t, staged >= 3u); /* the springs, the sweep and another stage measured */
        RMK_CHECK_INT(t, rmk_mesh2_check(&tm_mesh, NULL), RMK_OK);
        RMK_CHECK(t, springs > 0u);
        RMK_CHECK(t, tm_mover.unit_cycles > 0u); /* measured */
        if (pass == 0u) {
            RMK_CHECK(t, ops > 0u);
            RMK_CHECK_INT(t, (int64_t)out, 0);
            RMK_CHECK(t, tm_mover.op_cycles > 0u); /* measured */
        } else {
            RMK_CHECK_INT(t, (int64_t)ops, 0);
            RMK_CHECK(t, out > 0u);
            RMK_CHECK(t, tm_mover.op_cycles == 2000000000u);
        }
        RMK_CHECK_INT(t, rmk_mover_end(&tm_mover), RMK_OK);
    }
}

/* The squeeze hold (prm.squeeze_q 0.45; off by default): the channel with one interior vertex
 * held (RMK_VF_FIXED) 0.2 h below the top wall, so its triangles with the
 * wall's vertices are flat (q ~0.27); then the top wall comes down by
 * 0.04 h, which flattens them further. In a cycle that starts after one
 * spread over two calls (the mesh lags) the wall vertices' moves that
 * would do it are held once; with squeeze_q 0 (the default), or when the
 * mesh follows (no cycle spread over calls), none is. The mesh stays
 * valid in all. */
static void test_squeeze_hold_acts_only_while_the_mesh_lags(rmk_test *t)
{
    unsigned pass;
    size_t held[3];
    for (pass = 0u; pass < 3u; pass++) { /* 0: lagging, 1: lagging and off, 2: following */
        rmk_mover_params prm;
        rmk_mover_report r;
        rmk_index w = (rmk_index)(3u * (TM_NX + 1u) + 6u); /* row 3, x = 1.5 */
        if (!RMK_CHECK_INT(t, tm_setup(), RMK_OK)) {
            return;
        }
        tm_mesh.xy[2u * w + 1u] = (rmk_real)(1.0 - 0.2 * TM_H);
        tm_mesh.vflag[w] |= RMK_VF_FIXED;
        RMK_CHECK_INT(t, tm_params(&prm), RMK_OK);
        RMK_CHECK(t, prm.squeeze_q == RMK_R(0.0)); /* off by default */
        if (pass != 1u) {
            prm.squeeze_q = RMK_R(0.45);
        }
        if (!RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, &prm), RMK_OK)) {
            return;
        }
        RMK_CHECK(t, tm_min_q() < RMK_R(0.45));
        RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r), RMK_OK);
        RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, pass == 2u ? RMK_MOVE_NO_BUDGET : 20u, &r),
                      pass == 2u ? RMK_OK : RMK_E_BUDGET);
        if (pass != 2u) {
            RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r), RMK_OK);
        }
        tm_nodes[0].u.box.cy = (rmk_real)(0.5 - 0.02 * TM_H); /* the top at 1 - 0.04 h */
        tm_nodes[0].u.box.hy = (rmk_real)(0.5 - 0.02 * TM_H);
        RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r), RMK_OK);
        held[pass] = r.squeezes_held;
        RMK_CHECK_INT(t, rmk_mesh2_check(&tm_mesh, NULL), RMK_OK);
        RMK_CHECK_INT(t, rmk_mover_end(&tm_mover), RMK_OK);
    }
    RMK_CHECK(t, held[0] > 0u);
    RMK_CHECK_INT(t, (int64_t)held[1], 0);
    RMK_CHECK_INT(t, (int64_t)held[2], 0);
}

/* One run of the mend's test: the full-size ellipse (scale 1, the 1000-step
 * motion) after the warm-up, `steps` calls of `budget` units (0: none)
 * with mend_q = q. Counts the steps after which the mesh has a triangle
 * below 0.3 (*low), the lowest min q (*lo), the mend's visits (*mends),
 * the calls that failed, left an invalid mesh or passed their budget or
 * rmk_mover_max_units (*bad), the calls with visits and no budget
 * (*mends_unbudgeted); *hash the mesh's at the end. */
typedef struct tm_mend_run {
    size_t low, mends, bad, mends_unbudgeted;
    rmk_real lo;
    uint32_t hash;
} tm_mend_run;

static void tm_mend_run_at(rmk_test *t, rmk_real scale, size_t steps, size_t budget, rmk_real q,
                           tm_mend_run *out)
{
    rmk_arena arena;
    rmk_mover_params prm;
    rmk_mover_report r;
    size_t bytes = rmk_demo_move_bytes(RMK_DEMO_MOVE_ROTATING_ELLIPSE, scale);
    size_t k;
    out->low = 0u;
    out->mends = 0u;
    out->bad = 0u;
    out->mends_unbudgeted = 0u;
    out->lo = RMK_R(1.0);
    out->hash = 0u;
    RMK_CHECK(t, bytes > 0u && bytes <= FX_ARENA_BYTES);
    if (bytes == 0u || bytes > FX_ARENA_BYTES) {
        out->bad++;
        return;
    }
    RMK_CHECK_INT(t, rmk_arena_init(&arena, fx_arena_buffer(), FX_ARENA_BYTES), RMK_OK);
    RMK_CHECK_INT(t, rmk_mover_defaults(&prm, NULL), RMK_OK);
    prm.mend_q = q;
    RMK_CHECK_INT(t, rmk_demo_move_setup(&tm_demo, RMK_DEMO_MOVE_ROTATING_ELLIPSE, scale, 1000u,
                                         &prm, &arena),
                  RMK_OK);
    RMK_CHECK_INT(t, rmk_demo_move_warm_up(&tm_demo, &r), RMK_OK);
    for (k = 0u; k < steps; k++) {
        rmk_mesh2_stats stats;
        size_t most;
        int st = rmk_demo_move_step(&tm_demo, budget == 0u ? RMK_MOVE_NO_BUDGET : budget, &r);
        most = rmk_mover_max_units(&tm_demo.prm, tm_demo.mover.ncorners, tm_demo.mesh.nv,
                                   tm_demo.mesh.nt);
        if ((st != RMK_OK && st != RMK_E_BUDGET) || rmk_mesh2_check(&tm_demo.mesh, NULL) != RMK_OK ||
            rmk_mesh2_stats_compute(&tm_demo.mesh, &stats) != RMK_OK || r.work > most ||
            (budget != 0u && r.work > budget)) {
            out->bad++;
            break;
        }
        out->mends += r.mends;
        if (budget == 0u && r.mends > 0u) {
            out->mends_unbudgeted++;
        }
        if (stats.min_q < RMK_R(0.3)) {
            out->low++;
        }
        if (stats.min_q < out->lo) {
            out->lo = stats.min_q;
        }
    }
    out->hash = rmk_demo_move_hash(&tm_demo.mesh);
    RMK_CHECK_INT(t, rmk_demo_move_end(&tm_demo), RMK_OK);
}

/* The mend (prm.mend_q, 0.3 by default): the full-size ellipse under work
 * budgets of 700 .. 1200 units (a cycle spread over 4 to 8 periods),
 * the first 400 steps (quick: 700 and 800 units, 150 steps), with the
 * mend and without (mend_q 0): without it the tip of the turning
 * ellipse leaves a triangle below 0.3 after some calls (20 of the 2400
 * steps in float, 24 in double; quick 2 or 3 of 300), with it after none,
 * the lowest min q 0.301 (quick 0.311); the mend visits some triangles
 * (23 / 26 visits; quick 3 or 4) and every call is valid and within its
 * budget and rmk_mover_max_units. It fails when a spring stretch may
 * spend the units an earlier stretch of the call kept for the visits
 * (one step at 0.284; docs/move.md, round 14). Without a budget
 * (scale 2, 100 steps) the mesh follows, nothing is noted and the mesh is
 * the same bits with and without the mend. */
static void test_mend_keeps_a_lagging_ellipse_above_0_3(rmk_test *t)
{
    static const size_t budgets[6] = {700u, 800u, 900u, 1000u, 1100u, 1200u};
    size_t nb = t->quick ? 2u : 6u;
    size_t steps = t->quick ? 150u : 400u;
    size_t low[2] = {0u, 0u};
    size_t mends[2] = {0u, 0u};
    rmk_real lo[2] = {RMK_R(1.0), RMK_R(1.0)};
    tm_mend_run run;
    uint32_t hash_off;
    size_t i;
    unsigned on;
    for (on = 0u; on < 2u; on++) {
        for (i = 0u; i < nb; i++) {
            tm_mend_run_at(t, RMK_R(1.0), steps, budgets[i], on != 0u ? RMK_R(0.3) : RMK_R(0.0),
                           &run);
            RMK_CHECK_INT(t, (int64_t)run.bad, 0);
            low[on] += run.low;
            mends[on] += run.mends;
            lo[on] = rmk_min(lo[on], run.lo);
        }
    }
    RMK_CHECK_INT(t, (int64_t)mends[0], 0);
    RMK_CHECK(t, low[0] > 0u); /* the control: without the mend it dips */
    RMK_CHECK(t, mends[1] > 0u);
    RMK_CHECK_INT(t, (int64_t)low[1], 0);
    RMK_CHECK(t, lo[1] >= RMK_R(0.3));
    rmk_test_write("    mend: steps below q 0.3 without / with ");
    rmk_test_putu(low[0]);
    rmk_test_write(" / ");
    rmk_test_putu(low[1]);
    rmk_test_write(", lowest min q ");
    rmk_test_putd((double)lo[0], 3);
    rmk_test_write(" / ");
    rmk_test_putd((double)lo[1], 3);
    rmk_test_write(", visits ");
    rmk_test_putu(mends[1]);
    rmk_test_write("\n");
    tm_mend_run_at(t, RMK_R(2.0), 100u, 0u, RMK_R(0.0), &run);
    RMK_CHECK_INT(t, (int64_t)run.bad, 0);
    hash_off = run.hash;
    tm_mend_run_at(t, RMK_R(2.0), 100u, 0u, RMK_R(0.3), &run);
    RMK_CHECK_INT(t, (int64_t)run.bad, 0);
    RMK_CHECK_INT(t, (int64_t)run.mends_unbudgeted, 0);
    RMK_CHECK_INT(t, (int64_t)run.hash, (int64_t)hash_off);
}

/* A call the budget or the deadline cuts turns the mend on
 * (lag_cycles), whatever the span of its cycle: a cut leaves the mesh
 * between its springs and its sweep, also in a cycle begun late in a call
 * (docs/move.md, round 17). The ellipse at scale 2 after its warm-up for
 * 120 periods, first without a budget (every cycle in its own period, so
 * the mend stays off: the mesh of mend_q 0), then with a budget one unit
 * below that run's dearest period: the two runs are the same bits up to
 * the first cut, which therefore comes while the mend is off; every cut
 * call ends with lag_cycles = RMK_MOVE_LAG_CYCLES, and every call is
 * valid and within its budget. Fails without the rule (the first cut
 * leaves lag_cycles 0). */
static void test_a_cut_call_turns_the_mend_on(rmk_test *t)
{
    size_t most = 0u;
    size_t lagged = 0u;
    size_t cuts = 0u;
    size_t cuts_off = 0u; /* cuts while the mend was off before the call */
    unsigned pass;
    for (pass = 0u; pass < 2u; pass++) {
        rmk_arena arena;
        rmk_mover_params prm;
        rmk_mover_report r;
        size_t k;
        size_t budget = pass == 0u ? RMK_MOVE_NO_BUDGET : most - 1u;
        size_t bytes = rmk_demo_move_bytes(RMK_DEMO_MOVE_ROTATING_ELLIPSE, RMK_R(2.0));
        RMK_CHECK(t, bytes > 0u && bytes <= FX_ARENA_BYTES);
        if (bytes == 0u || bytes > FX_ARENA_BYTES || (pass == 1u && most < 2u)) {
            return;
        }
        RMK_CHECK_INT(t, rmk_arena_init(&arena, fx_arena_buffer(), FX_ARENA_BYTES), RMK_OK);
        RMK_CHECK_INT(t, rmk_mover_defaults(&prm, NULL), RMK_OK);
        RMK_CHECK_INT(t, rmk_demo_move_setup(&tm_demo, RMK_DEMO_MOVE_ROTATING_ELLIPSE, RMK_R(2.0),
                                             1000u, &prm, &arena),
                      RMK_OK);
        RMK_CHECK_INT(t, rmk_demo_move_warm_up(&tm_demo, &r), RMK_OK);
        for (k = 0u; k < 120u; k++) { /* bound: 120 periods */
            bool off = tm_demo.mover.lag_cycles == 0u;
            int st = rmk_demo_move_step(&tm_demo, budget, &r);
            RMK_CHECK(t, st == RMK_OK || (pass == 1u && st == RMK_E_BUDGET));
            RMK_CHECK_INT(t, rmk_mesh2_check(&tm_demo.mesh, NULL), RMK_OK);
            RMK_CHECK(t, r.work <= budget);
            if (pass == 0u) {
                most = r.work > most ? r.work : most;
                lagged += tm_demo.mover.lag_cycles > 0u ? 1u : 0u;
            } else if (st == RMK_E_BUDGET) {
                cuts++;
                cuts_off += off ? 1u : 0u;
                RMK_CHECK_INT(t, (int64_t)tm_demo.mover.lag_cycles, (int64_t)RMK_MOVE_LAG_CYCLES);
            } else {
                /* a call that completed its cycle */
            }
        }
        RMK_CHECK_INT(t, rmk_demo_move_end(&tm_demo), RMK_OK);
    }
    RMK_CHECK_INT(t, (int64_t)lagged, 0);
    RMK_CHECK(t, cuts > 0u);
    RMK_CHECK(t, cuts_off > 0u);
}

/* Under a deadline, a call that completes a cycle begun in an earlier call
 * starts the next one instead of leaving the rest of its period idle;
 * without a deadline it returns at the cycle's end. The channel at rest,
 * a deadline of 10^9 cycles (never reached here) or none:
 * - a cycle begun and completed in one call: that call does one cycle;
 * - a cycle cut by a budget of 20 units, then a call without a budget:
 *   two cycles under the deadline (the second whole), one without;
 * - calls of 50 units each: under the deadline some call completes a
 *   cycle and is cut in the next (RMK_E_BUDGET with cycles 1); without,
 *   every call that completes one returns RMK_OK;
 * and every call within its budget and rmk_mover_max_units. */
static void test_deadline_call_goes_on_with_the_next_cycle(rmk_test *t)
{
    unsigned pass;
    for (pass = 0u; pass < 2u; pass++) {
        rmk_mover_params prm;
        rmk_mover_report r;
        size_t k;
        size_t went_on = 0u;
        size_t ended = 0u;
        RMK_CHECK_INT(t, tm_init(&prm), RMK_OK);
        RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r), RMK_OK);
        RMK_CHECK_INT(t, (int64_t)r.cycles, 1);
        if (pass == 1u) {
            RMK_CHECK_INT(t, rmk_mover_set_deadline(&tm_mover, 1000000000u), RMK_OK);
        }
        RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r), RMK_OK);
        RMK_CHECK_INT(t, (int64_t)r.cycles, 1);
        RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, 20u, &r), RMK_E_BUDGET);
        RMK_CHECK_INT(t, (int64_t)r.cycles, 0);
        RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r), RMK_OK);
        RMK_CHECK_INT(t, (int64_t)r.cycles, pass == 1u ? 2 : 1);
        RMK_CHECK(t, r.work <= rmk_mover_max_units(&prm, tm_mover.ncorners, tm_mesh.nv, tm_mesh.nt));
        for (k = 0u; k < 200u; k++) { /* bound: 200 periods */
            int st = rmk_mover_period(&tm_mover, 50u, &r);
            RMK_CHECK(t, st == RMK_OK || st == RMK_E_BUDGET);
            RMK_CHECK(t, r.work <= 50u);
            if (r.cycles > 0u && st == RMK_E_BUDGET) {
                went_on++;
            }
            if (r.cycles > 0u) {
                ended++;
            }
        }
        RMK_CHECK(t, ended > 0u);
        if (pass == 1u) {
            RMK_CHECK(t, went_on > 0u);
        } else {
            RMK_CHECK_INT(t, (int64_t)went_on, 0);
        }
        RMK_CHECK_INT(t, rmk_mesh2_check(&tm_mesh, NULL), RMK_OK);
        RMK_CHECK_INT(t, rmk_mover_end(&tm_mover), RMK_OK);
    }
}

/* The piston at scale 2 (~130 vertices, a cycle ~1,200 units) for 1000
 * periods of `budget` units each: the periods with a mesh rmk_mesh2_check
 * refuses, cut by the budget, with boundary crossings (tested every
 * `every`-th period, 0: never; O(nb^2) each), the last min q and the
 * lowest. */
typedef struct tm_budget_run {
    size_t bad, cut, crossed, over, refused, notches;
    size_t span2;    /* periods whose last cycle began two periods before */
    size_t lag_on;   /* periods that end with the mend on (lag_cycles) */
    size_t notch_on; /* periods that end with the notch repairs on (notch_cycles) */
    rmk_real final_q, min_q;
} tm_budget_run;

/* The piston at `scale` for 1000 periods of `budget` units each, the
 * crossing guard on or off (the defaults otherwise); also the calls past
 * their work bound and the guard's refusals. */
static void tm_piston_budget_run_at(rmk_test *t, rmk_real scale, size_t budget, size_t every,
                                    bool guard, tm_budget_run *out)
{
    rmk_arena arena;
    rmk_mover_params prm;
    size_t bytes = rmk_demo_move_bytes(RMK_DEMO_MOVE_PISTON, scale);
    size_t k;
    size_t pairs = 0u;
    out->bad = 0u;
    out->cut = 0u;
    out->crossed = 0u;
    out->over = 0u;
    out->refused = 0u;
    out->notches = 0u;
    out->span2 = 0u;
    out->lag_on = 0u;
    out->notch_on = 0u;
    out->final_q = RMK_R(0.0);
    out->min_q = RMK_R(1.0);
    RMK_CHECK(t, bytes > 0u && bytes <= FX_ARENA_BYTES);
    if (bytes == 0u || bytes > FX_ARENA_BYTES) {
        return;
    }
    RMK_CHECK_INT(t, rmk_arena_init(&arena, fx_arena_buffer(), FX_ARENA_BYTES), RMK_OK);
    RMK_CHECK_INT(t, rmk_mover_defaults(&prm, &tm_sdf), RMK_OK); /* the demo sets its own sdf */
    prm.crossing_guard = guard;
    RMK_CHECK_INT(t, rmk_demo_move_setup(&tm_demo, RMK_DEMO_MOVE_PISTON, scale, 1000u, &prm, &arena),
                  RMK_OK);
    for (k = 0u; k < 1000u; k++) {
        rmk_mover_report r;
        int st = rmk_demo_move_step(&tm_demo, budget, &r);
        if (st != RMK_OK && st != RMK_E_BUDGET) {
            RMK_CHECK_INT(t, st, RMK_OK);
            return;
        }
        if (st == RMK_E_BUDGET) {
            out->cut++;
        }
        if (rmk_mesh2_check(&tm_demo.mesh, NULL) != RMK_OK) {
            out->bad++;
        }
        if (every != 0u && k % every == 0u &&
            (rmk_mesh2_boundary_crossings(&tm_demo.mesh, &pairs) != RMK_OK || pairs != 0u)) {
            out->crossed++;
        }
        if (r.q_measured) {
            out->final_q = r.min_q;
            if (r.min_q < out->min_q) {
                out->min_q = r.min_q;
            }
        }
        if (r.work > rmk_mover_max_units(&tm_demo.prm, tm_demo.mover.ncorners, tm_demo.mesh.nv,
                                         tm_demo.mesh.nt)) {
            out->over++;
        }
        out->refused += r.crossings_refused;
        out->notches += r.notches;
        out->span2 += tm_demo.mover.span == 2u ? 1u : 0u;
        out->lag_on += tm_demo.mover.lag_cycles > 0u ? 1u : 0u;
        out->notch_on += tm_demo.mover.notch_cycles > 0u ? 1u : 0u;
    }
    RMK_CHECK_INT(t, rmk_demo_move_end(&tm_demo), RMK_OK);
}

/* A budget run that stayed sound: no mesh rmk_mesh2_check refused, no
 * boundary crossing where tested, no call past its work bound. */
static void tm_budget_run_sound(rmk_test *t, const tm_budget_run *run)
{
    RMK_CHECK_INT(t, (int64_t)run->bad, 0);
    RMK_CHECK_INT(t, (int64_t)run->crossed, 0);
    RMK_CHECK_INT(t, (int64_t)run->over, 0);
}

static void tm_piston_budget_run(rmk_test *t, size_t budget, size_t every, tm_budget_run *out)
{
    tm_piston_budget_run_at(t, RMK_R(2.0), budget, every, true, out);
}

/* 100 units per period (a twelfth of a cycle, the mesh far behind the
 * geometry): every period ends with a mesh rmk_mesh2_check accepts.
 * Found this way: a boundary split whose projected midpoint folded the
 * fan of an end of the split edge, every triangle counter-clockwise
 * (rmk_mesh2_split now counts the windings). And it recovers after the
 * motion stops: a cycle spread over several periods moves its corners
 * and boundary that many times max_step, takes no second sub-step, and
 * each corner keeps the place it was last found at (before these the
 * last min q was 0: a corner more than corner_radius behind lost its
 * place for good, and the lagging face folded onto a wall). At 300 units
 * min q stays above 0.3 (before: 0). At 50 units (a twenty-fourth of a
 * cycle) the mover zips slits of the boundary (notch fills; it recovers
 * in float, not in double: a fold is left on a wall); without the crossing
 * guard it lies over itself in about 40% of the periods (boundary crossings,
 * which rmk_mesh2_check does not look for: docs/move.md); with it (the
 * default) in none (tested every period on the host, every 10th on the
 * targets; the host also runs the unguarded control, which must cross,
 * or the set-up would prove nothing). */
static void test_piston_under_a_small_budget_never_folds_a_fan(rmk_test *t)
{
    tm_budget_run run;
    tm_piston_budget_run(t, 100u, t->quick ? 10u : 1u, &run);
    tm_budget_run_sound(t, &run);
    RMK_CHECK(t, run.cut > 500u); /* the budget did cut most calls */
    RMK_CHECK(t, run.final_q > RMK_R(0.6)); /* recovered */
    tm_piston_budget_run(t, 300u, t->quick ? 10u : 1u, &run);
    RMK_CHECK_INT(t, (int64_t)run.bad, 0);
    RMK_CHECK_INT(t, (int64_t)run.crossed, 0);
    RMK_CHECK(t, run.cut > 200u);
    RMK_CHECK(t, run.notch_on > 900u); /* cycles over 4 or 5 periods: the repairs on */
    RMK_CHECK(t, run.min_q > RMK_R(0.3));
    RMK_CHECK(t, run.final_q > RMK_R(0.6));
    tm_piston_budget_run(t, 50u, t->quick ? 10u : 1u, &run);
    tm_budget_run_sound(t, &run);
    RMK_CHECK(t, run.refused > 0u); /* the guard did act */
    RMK_CHECK(t, run.notches > 0u); /* slits were zipped */
    if (!t->quick) {
        tm_piston_budget_run_at(t, RMK_R(2.0), 50u, 1u, false, &run);
        RMK_CHECK_INT(t, (int64_t)run.bad, 0);
        RMK_CHECK(t, run.crossed > 0u); /* the control: the set-up does cross */
        rmk_test_write("    piston at 50 units per period, no crossing guard: periods with boundary crossings ");
        rmk_test_putu(run.crossed);
        rmk_test_write("\n");
    }
}

/* Fault injection over the work budget (issue 7): from the same start
 * (the channel shortened by a quarter h, so every stage has work), one
 * call with budget B for B = 0 .. 64 and then every 13th unit up to the
 * units of the whole cycle: each call returns RMK_OK or RMK_E_BUDGET,
 * spends at most B units and leaves a valid mesh; budget 0 changes
 * nothing; and the call with the whole cycle's units completes it. */
static void test_every_budget_leaves_a_valid_mesh(rmk_test *t)
{
    rmk_mover_params prm;
    rmk_mover_report r;
    size_t full;
    size_t b;
    size_t bad = 0u;
    size_t over = 0u;
    size_t wrong = 0u;
    size_t runs = 0u;
    RMK_CHECK_INT(t, tm_init(&prm), RMK_OK);
    tm_set_length(RMK_R(3.0) - (rmk_real)(0.25 * TM_H));
    RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r), RMK_OK);
    full = r.work;
    RMK_CHECK_INT(t, rmk_mover_end(&tm_mover), RMK_OK);
    RMK_CHECK(t, full > 64u);
    for (b = 0u; b <= full; b += (b < 64u ? 1u : 13u)) {
        uint32_t before;
        int st;
        if (tm_init(&prm) != RMK_OK) {
            RMK_CHECK(t, false);
            return;
        }
        tm_set_length(RMK_R(3.0) - (rmk_real)(0.25 * TM_H));
        before = tm_live_hash(&tm_mesh);
        st = rmk_mover_period(&tm_mover, b, &r);
        runs++;
        if (st != RMK_OK && st != RMK_E_BUDGET) {
            wrong++;
        }
        if (r.work > b) {
            over++;
        }
        if (rmk_mesh2_check(&tm_mesh, NULL) != RMK_OK) {
            bad++;
        }
        if (b == 0u) {
            RMK_CHECK_INT(t, st, RMK_E_BUDGET);
            RMK_CHECK(t, tm_live_hash(&tm_mesh) == before);
        }
        (void)rmk_mover_end(&tm_mover);
    }
    RMK_CHECK(t, runs > 64u);
    RMK_CHECK_INT(t, (int64_t)wrong, 0);
    RMK_CHECK_INT(t, (int64_t)over, 0);
    RMK_CHECK_INT(t, (int64_t)bad, 0);
    /* the whole cycle's units: the cycle completes */
    RMK_CHECK_INT(t, tm_init(&prm), RMK_OK);
    tm_set_length(RMK_R(3.0) - (rmk_real)(0.25 * TM_H));
    RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, full, &r), RMK_OK);
    RMK_CHECK_INT(t, rmk_mover_end(&tm_mover), RMK_OK);
}

/* ------------------------------------- the geometry the demos evaluate */

static bool tm_same_bits(rmk_real a, rmk_real b)
{
    const unsigned char *pa = (const unsigned char *)&a;
    const unsigned char *pb = (const unsigned char *)&b;
    size_t i;
    for (i = 0u; i < sizeof(rmk_real); i++) {
        if (pa[i] != pb[i]) {
            return false;
        }
    }
    return true;
}

/* rmk_geom_eval and rmk_geom_eval_grad leave out an ellipse where bounds
 * of its distance decide its operator (RMK_GEOM_KEEP_MARGIN): a box and
 * an ellipse (either axis the longer, four rotations) under each
 * operator, at random points of [-1.5, 1.5]^2 (and of a band around the
 * box's side, where the box's value is small), give the bits of the full
 * evaluation: the operator applied to both nodes' own values (the rule
 * of rmk_min / rmk_max, the left operand on a tie) and gradients. */
static void test_geometry_left_out_ellipse_changes_no_bit(rmk_test *t)
{
    static const rmk_geom_kind ops[3] = { RMK_GEOM_DIFFERENCE, RMK_GEOM_UNION,
                                          RMK_GEOM_INTERSECTION };
    static const rmk_real rot[4][2] = { { RMK_R(1.0), RMK_R(0.0) }, { RMK_R(0.0), RMK_R(1.0) },
                                        { RMK_R(0.6), RMK_R(0.8) }, { RMK_R(0.8), RMK_R(-0.6) } };
    size_t per = t->quick ? 100u : 4000u; /* points per geometry */
    uint32_t seed = 12345u;
    size_t bad = 0u;
    size_t n = 0u;
    unsigned o;
    unsigned r;
    unsigned ax;
    for (o = 0u; o < 3u; o++) {
        for (r = 0u; r < 4u; r++) {
            for (ax = 0u; ax < 2u; ax++) {
                rmk_geom_node nodes[3];
                rmk_geom g;
                size_t k;
                int st = rmk_geom_init(&g, nodes, 3u);
                if (st == RMK_OK) {
                    st = rmk_geom_add_box(&g, RMK_R(-1.0), RMK_R(-1.0), RMK_R(1.0), RMK_R(1.0));
                }
                if (st == RMK_OK) {
                    st = rmk_geom_add_ellipse(&g, RMK_R(0.1), RMK_R(-0.05),
                                              ax == 0u ? RMK_R(0.5) : RMK_R(0.2),
                                              ax == 0u ? RMK_R(0.2) : RMK_R(0.5), rot[r][0],
                                              rot[r][1]);
                }
                if (st == RMK_OK) {
                    st = rmk_geom_add_op(&g, ops[o]);
                }
                if (st == RMK_OK) {
                    st = rmk_geom_finish(&g, NULL);
                }
                if (!RMK_CHECK_INT(t, st, RMK_OK)) {
                    return;
                }
                for (k = 0u; k < per; k++) {
                    rmk_real p[2];
                    rmk_real ga[2];
                    rmk_real gb[2];
                    rmk_real gg[2];
                    rmk_real a;
                    rmk_real b;
                    rmk_real want;
                    const rmk_real *gw = ga;
                    rmk_real sign = RMK_R(1.0);
                    rmk_real v;
                    unsigned i;
                    for (i = 0u; i < 2u; i++) {
                        seed = seed * 1664525u + 1013904223u;
                        p[i] = (rmk_real)((double)(seed >> 8) / 16777216.0 * 3.0 - 1.5);
                    }
                    if ((k & 1u) != 0u) {
                        p[0] = RMK_R(0.9) + (p[0] + RMK_R(1.5)) / RMK_R(15.0); /* 0.9 .. 1.1 */
                    }
                    a = rmk_geom_node_phi_grad(&nodes[0], p, ga);
                    b = rmk_geom_node_phi_grad(&nodes[1], p, gb);
                    want = a;
                    if (ops[o] == RMK_GEOM_DIFFERENCE && -b > a) {
                        want = -b;
                        gw = gb;
                        sign = RMK_R(-1.0);
                    } else if (ops[o] == RMK_GEOM_UNION && b < a) {
                        want = b;
                        gw = gb;
                    } else if (ops[o] == RMK_GEOM_INTERSECTION && b > a) {
                        want = b;
                        gw = gb;
                    } else {
                        /* the left operand */
                    }
                    v = rmk_geom_eval_grad(&g, p, gg);
                    if (!tm_same_bits(rmk_geom_eval(&g, p), want) || !tm_same_bits(v, want) ||
                        !tm_same_bits(gg[0], sign * gw[0]) || !tm_same_bits(gg[1], sign * gw[1])) {
                        bad++;
                    }
                    n++;
                }
            }
        }
    }
    RMK_CHECK(t, n == 24u * per);
    RMK_CHECK_INT(t, (int64_t)bad, 0);
}

/* A budget a little below one cycle, so that most cycles take two
 * periods, as a 1 ms deadline gives the full-size demos on cortex-m4f:
 * the mend is on (the cycles lag), the fold test and the notch fill are
 * not (RMK_MOVE_NOTCH_SPAN); the mesh stays valid, its boundary never
 * crosses itself (tested every period: the fold test is off), min q stays
 * above 0.3 and it recovers. At 300 units (cycles over 4 or 5 periods) the
 * repairs are on. */
static void test_two_period_cycles_leave_the_notch_repairs_off(rmk_test *t)
{
    tm_budget_run run;
    tm_piston_budget_run(t, 700u, t->quick ? 10u : 1u, &run);
    tm_budget_run_sound(t, &run);
    RMK_CHECK(t, run.span2 > 900u);  /* most cycles took two periods */
    RMK_CHECK(t, run.lag_on > 900u); /* the mend was on */
    /* the repairs only after the odd cycle over three periods (a wait for
     * an operation); with them tied to the mend: as often as it */
    RMK_CHECK(t, 10u * run.notch_on < run.lag_on);
    RMK_CHECK(t, run.min_q > RMK_R(0.3));
    RMK_CHECK(t, run.final_q > RMK_R(0.6));
    rmk_test_write("    piston at 700 units (cycles over two periods): periods with the notch repairs on ");
    rmk_test_putu(run.notch_on);
    rmk_test_write(", with the mend on ");
    rmk_test_putu(run.lag_on);
    rmk_test_write("\n");
}

/* The full-size piston (scale 1, ~500 vertices) under 600 units per call
 * (a ninth of a cycle): without the crossing guard its boundary crosses
 * itself in about half of the periods (docs/move.md: the springs'
 * boundary moves, boundary splits, corner moves and collapses made the
 * crossings); with it no period ends with a crossing, every call stays
 * within its work bound, and it recovers after the motion stops (before
 * the notch fill and the guard's fold test: min q 0 at the end); at 900
 * units too (before the span rule of rmk_move.h: min q 0 at the end). Host
 * full runs only (the targets and --quick skip it: 1000 periods of 500
 * vertices, a crossing count of O(nb^2) after each). */
static void test_full_size_piston_under_a_small_budget(rmk_test *t)
{
    tm_budget_run run;
    if (t->quick) {
        return;
    }
    tm_piston_budget_run_at(t, RMK_R(1.0), 600u, 1u, true, &run);
    tm_budget_run_sound(t, &run);
    RMK_CHECK(t, run.refused > 0u);
    RMK_CHECK(t, run.final_q > RMK_R(0.6)); /* recovered */
    tm_piston_budget_run_at(t, RMK_R(1.0), 600u, 1u, false, &run);
    RMK_CHECK(t, run.crossed > 0u); /* the control: the set-up does cross */
    rmk_test_write("    full-size piston at 600 units, no crossing guard: periods with crossings ");
    rmk_test_putu(run.crossed);
    rmk_test_write("\n");
    tm_piston_budget_run_at(t, RMK_R(1.0), 900u, 0u, true, &run);
    RMK_CHECK_INT(t, (int64_t)run.bad, 0);
    RMK_CHECK_INT(t, (int64_t)run.over, 0);
    RMK_CHECK(t, run.final_q > RMK_R(0.6)); /* recovered */
}

/* The U: [0, 5]^2 less the slot [2, 3] x [2, 5], unit squares of two
 * triangles each (fx_grid), h = 1; the U's eight corners fixed. */
#define TM_U_MAX_V 64u
#define TM_U_MAX_T 128u
#define TM_U_VERTEX(i, j) ((rmk_index)((j) * 6u + (i)))

static int tm_u_setup(void)
{
    size_t k;
    size_t n = 0u;
    size_t v;
    int st;
    static const unsigned corner[8][2] = { { 0, 0 }, { 5, 0 }, { 5, 5 }, { 3, 5 },
                                           { 3, 2 }, { 2, 2 }, { 2, 5 }, { 0, 5 } };
    fx_grid(&fx_a, 5u, 5u);
    for (k = 0u; k < fx_a.nt; k++) {
        const rmk_index *c = &fx_a.tri[3u * k];
        double cx = ((double)fx_a.xy[2u * c[0]] + (double)fx_a.xy[2u * c[1]] +
                     (double)fx_a.xy[2u * c[2]]) / 3.0;
        double cy = ((double)fx_a.xy[2u * c[0] + 1u] + (double)fx_a.xy[2u * c[1] + 1u] +
                     (double)fx_a.xy[2u * c[2] + 1u]) / 3.0;
        if (cx > 2.0 && cx < 3.0 && cy > 2.0) {
            continue; /* the slot */
        }
        fx_a.tri[3u * n] = c[0];
        fx_a.tri[3u * n + 1u] = c[1];
        fx_a.tri[3u * n + 2u] = c[2];
        n++;
    }
    fx_a.nt = n;
    st = fx_mesh_from(&tm_arena, &tm_mesh, &fx_a, TM_U_MAX_V, TM_U_MAX_T);
    if (st != RMK_OK) {
        return st;
    }
    for (v = 0u; v < fx_a.nv; v++) {
        tm_mesh.h[v] = RMK_R(1.0);
    }
    for (k = 0u; k < 8u; k++) {
        tm_mesh.vflag[TM_U_VERTEX(corner[k][0], corner[k][1])] |= RMK_VF_FIXED;
    }
    return RMK_OK;
}

/* The grid's answer for boundary vertex v moved to c (its neighbours
 * staying), checked against the whole boundary: v is put at c and
 * rmk_mesh2_boundary_crossings counts the pairs (0 before, so any pair
 * is one of v's new edges). Returns true when they agree; *clear = the
 * grid's answer. */
static bool tm_grid_agrees(rmk_bgrid *g, rmk_index v, const rmk_real c[2], bool *clear)
{
    rmk_index a;
    rmk_index b;
    rmk_real old[2];
    size_t pairs = 1u;
    if (!rmk_bgrid_ends(&tm_mesh, v, &a, &b)) {
        return false;
    }
    *clear = rmk_bgrid_path_clear(g, &tm_mesh, &tm_mesh.xy[2u * (size_t)a], c,
                                  &tm_mesh.xy[2u * (size_t)b], a, RMK_NONE, b, v);
    old[0] = tm_mesh.xy[2u * (size_t)v];
    old[1] = tm_mesh.xy[2u * (size_t)v + 1u];
    tm_mesh.xy[2u * (size_t)v] = c[0];
    tm_mesh.xy[2u * (size_t)v + 1u] = c[1];
    (void)rmk_mesh2_boundary_crossings(&tm_mesh, &pairs);
    tm_mesh.xy[2u * (size_t)v] = old[0];
    tm_mesh.xy[2u * (size_t)v + 1u] = old[1];
    return *clear == (pairs == 0u);
}

/* The boundary grid (rmk_bgrid.h) says a moved boundary vertex's new
 * edges are clear exactly when the whole-boundary count finds no
 * crossing: for every boundary vertex of the U and a lattice of places
 * over the U and around it (places on the walls' lines included: the
 * touches count), on the grid as built and again after random moves
 * that rmk_bgrid_move let through (its zones' free test or its query),
 * none of which may make a crossing. The crafted move of the slot's left
 * wall across its right wall is refused, a short one is not. */
static void test_boundary_grid_finds_every_crossing_of_a_moved_vertex(rmk_test *t)
{
    rmk_bgrid g;
    rmk_rng rng;
    size_t pairs = 1u;
    size_t n = 0u;
    size_t agree = 0u;
    size_t refused = 0u;
    unsigned steps = t->quick ? 7u : 13u;
    unsigned round;
    size_t moves = 0u;
    size_t crossed = 0u;
    rmk_real c[2];
    bool clear = false;
    RMK_CHECK_INT(t, tm_u_setup(), RMK_OK);
    RMK_CHECK_INT(t, rmk_bgrid_init(&g, &tm_arena, tm_mesh.max_vertices), RMK_OK);
    rmk_bgrid_build(&g, &tm_mesh);
    RMK_CHECK_INT(t, rmk_mesh2_boundary_crossings(&tm_mesh, &pairs), RMK_OK);
    RMK_CHECK_INT(t, (int64_t)pairs, 0);
    c[0] = RMK_R(3.5);
    c[1] = RMK_R(4.0);
    RMK_CHECK(t, tm_grid_agrees(&g, TM_U_VERTEX(2u, 4u), c, &clear));
    RMK_CHECK(t, !clear);
    c[0] = RMK_R(2.3);
    RMK_CHECK(t, tm_grid_agrees(&g, TM_U_VERTEX(2u, 4u), c, &clear));
    RMK_CHECK(t, clear);
    c[0] = RMK_R(3.0); /* onto the right wall: a touch */
    RMK_CHECK(t, tm_grid_agrees(&g, TM_U_VERTEX(2u, 4u), c, &clear));
    RMK_CHECK(t, !clear);
    rmk_rng_seed(&rng, 6u);
    for (round = 0u; round < 2u; round++) {
        size_t v;
        for (v = 0u; v < (size_t)tm_mesh.nv; v++) {
            unsigned i;
            unsigned j;
            if ((tm_mesh.vflag[v] & RMK_VF_BOUNDARY) == 0u) {
                continue;
            }
            for (j = 0u; j < steps; j++) {
                for (i = 0u; i < steps; i++) {
                    c[0] = (rmk_real)(-0.5 + 6.0 * (double)i / (double)(steps - 1u));
                    c[1] = (rmk_real)(-0.5 + 6.0 * (double)j / (double)(steps - 1u));
                    n++;
                    if (tm_grid_agrees(&g, (rmk_index)v, c, &clear)) {
                        agree++;
                    }
                    if (!clear) {
                        refused++;
                    }
                }
            }
        }
        /* random guarded moves of the boundary as the mover makes them
         * (rmk_bgrid_move: the zones' free test or the query, the grid
         * updated), large and small ones: no move may make a crossing */
        for (v = 0u; v < (t->quick ? 400u : 2000u); v++) {
            rmk_index u = (rmk_index)rmk_rng_below(&rng, (uint32_t)tm_mesh.nv);
            double size = rmk_rng_below(&rng, 2u) == 0u ? 0.8 : 0.04;
            rmk_index a;
            rmk_index b;
            if ((tm_mesh.vflag[u] & (RMK_VF_BOUNDARY | RMK_VF_FIXED)) != RMK_VF_BOUNDARY ||
                !rmk_bgrid_ends(&tm_mesh, u, &a, &b)) {
                continue;
            }
            c[0] = tm_mesh.xy[2u * (size_t)u] + (rmk_real)(size * (rmk_rng_unit(&rng) - 0.5));
            c[1] = tm_mesh.xy[2u * (size_t)u + 1u] + (rmk_real)(size * (rmk_rng_unit(&rng) - 0.5));
            if (rmk_slots_move_ok(&tm_mesh, u, c) && rmk_bgrid_move(&g, &tm_mesh, u, a, b, c)) {
                tm_mesh.xy[2u * (size_t)u] = c[0];
                tm_mesh.xy[2u * (size_t)u + 1u] = c[1];
                moves++;
                if (rmk_mesh2_boundary_crossings(&tm_mesh, &pairs) != RMK_OK || pairs != 0u) {
                    crossed++;
                }
            }
        }
        RMK_CHECK_INT(t, rmk_mesh2_check(&tm_mesh, NULL), RMK_OK);
    }
    RMK_CHECK_INT(t, (int64_t)agree, (int64_t)n);
    RMK_CHECK(t, refused > 0u && refused < n);
    RMK_CHECK(t, moves > 100u);
    RMK_CHECK_INT(t, (int64_t)crossed, 0);
}

/* phi of the U: the square less the slot (a box's distance: exact
 * outside, the larger side distance inside). */
static rmk_real tm_box_phi(const rmk_real p[2], rmk_real x0, rmk_real y0, rmk_real x1, rmk_real y1)
{
    rmk_real dx = rmk_max(x0 - p[0], p[0] - x1);
    rmk_real dy = rmk_max(y0 - p[1], p[1] - y1);
    if (dx > RMK_R(0.0) || dy > RMK_R(0.0)) {
        rmk_real ox = rmk_max(dx, RMK_R(0.0));
        rmk_real oy = rmk_max(dy, RMK_R(0.0));
        return rmk_sqrt(ox * ox + oy * oy);
    }
    return rmk_max(dx, dy);
}

static rmk_real tm_u_phi(const rmk_real p[2], void *ctx)
{
    (void)ctx;
    return rmk_max(tm_box_phi(p, RMK_R(0.0), RMK_R(0.0), RMK_R(5.0), RMK_R(5.0)),
                   -tm_box_phi(p, RMK_R(2.0), RMK_R(2.0), RMK_R(3.0), RMK_R(6.0)));
}

/* The corner at (2, 4) on the slot's left wall is sent to (3.6, 4), past
 * the right wall. */
static int tm_u_corner(const rmk_real p[2], rmk_real radius, rmk_real out[2], bool *found,
                       void *ctx)
{
    (void)p;
    (void)radius;
    (void)ctx;
    out[0] = RMK_R(3.6);
    out[1] = RMK_R(4.0);
    *found = true;
    return RMK_OK;
}

/* Six periods of the mover on the U with that corner; the periods whose
 * mesh crosses itself, and the corner's x at the end. */
static void tm_u_run(rmk_test *t, bool guard, size_t *crossed, size_t *refused, rmk_real *x)
{
    rmk_mover_params prm;
    rmk_sdf sdf;
    rmk_index v = TM_U_VERTEX(2u, 4u);
    size_t k;
    *crossed = 0u;
    *refused = 0u;
    *x = RMK_R(0.0);
    RMK_CHECK_INT(t, tm_u_setup(), RMK_OK);
    tm_mesh.vflag[v] |= RMK_VF_CORNER;
    sdf.phi = tm_u_phi;
    sdf.ctx = NULL;
    RMK_CHECK_INT(t, rmk_mover_defaults(&prm, &sdf), RMK_OK);
    prm.corner = tm_u_corner;
    prm.crossing_guard = guard;
    RMK_CHECK_INT(t, rmk_mover_init(&tm_mover, &tm_mesh, &tm_arena, &prm), RMK_OK);
    for (k = 0u; k < 6u; k++) {
        rmk_mover_report r;
        size_t pairs = 1u;
        RMK_CHECK_INT(t, rmk_mover_period(&tm_mover, RMK_MOVE_NO_BUDGET, &r), RMK_OK);
        RMK_CHECK_INT(t, rmk_mesh2_check(&tm_mesh, NULL), RMK_OK);
        RMK_CHECK(t, r.work <= rmk_mover_max_units(&prm, tm_mover.ncorners, tm_mesh.nv, tm_mesh.nt));
        RMK_CHECK_INT(t, rmk_mesh2_boundary_crossings(&tm_mesh, &pairs), RMK_OK);
        if (pairs != 0u) {
            (*crossed)++;
        }
        *refused += r.crossings_refused;
    }
    *x = tm_mesh.xy[2u * (size_t)v];
    RMK_CHECK_INT(t, rmk_mover_end(&tm_mover), RMK_OK);
}

/* A corner pulled across the slot of the U: without the crossing guard
 * its edges cross the slot's other wall (the control); with it the move
 * stops short of the wall, no period ends with a crossing, and the
 * refusals are counted. */
static void test_crossing_guard_stops_a_corner_at_the_other_wall(rmk_test *t)
{
    size_t crossed;
    size_t refused;
    rmk_real x;
    tm_u_run(t, false, &crossed, &refused, &x);
    RMK_CHECK(t, crossed > 0u);
    RMK_CHECK(t, x > RMK_R(3.0));
    RMK_CHECK_INT(t, (int64_t)refused, 0);
    tm_u_run(t, true, &crossed, &refused, &x);
    RMK_CHECK_INT(t, (int64_t)crossed, 0);
    RMK_CHECK(t, x < RMK_R(3.0));
    RMK_CHECK(t, refused > 0u);
}

void suite_move(rmk_test *t)
{
    RMK_TEST_RUN(t, test_piston_stays_valid_and_good_and_recovers);
    RMK_TEST_RUN(t, test_small_budget_cuts_calls_and_keeps_the_mesh_valid);
    RMK_TEST_RUN(t, test_fast_motion_takes_substeps_and_recovers);
    RMK_TEST_RUN(t, test_full_size_ellipse_keeps_min_q_above_0_3);
    RMK_TEST_RUN(t, test_active_set_moves_only_near_the_motion);
    RMK_TEST_RUN(t, test_q_after_the_callers_collapse_is_the_meshes);
    RMK_TEST_RUN(t, test_boundary_rests_where_the_geometry_stays);
    RMK_TEST_RUN(t, test_split_the_call_cannot_pay_waits_for_the_next);
    RMK_TEST_RUN(t, test_flip_the_call_cannot_pay_waits_for_the_next);
    RMK_TEST_RUN(t, test_work_bound_holds_at_the_caps);
    RMK_TEST_RUN(t, test_bad_input_gets_its_status);
    RMK_TEST_RUN(t, test_arena_too_small_at_every_size);
    RMK_TEST_RUN(t, test_deadline_stops_the_call);
    RMK_TEST_RUN(t, test_set_deadline);
    RMK_TEST_RUN(t, test_deadline_plans_with_the_measured_costs);
    RMK_TEST_RUN(t, test_deadline_call_goes_on_with_the_next_cycle);
    RMK_TEST_RUN(t, test_squeeze_hold_acts_only_while_the_mesh_lags);
    RMK_TEST_RUN(t, test_mend_keeps_a_lagging_ellipse_above_0_3);
    RMK_TEST_RUN(t, test_a_cut_call_turns_the_mend_on);
    RMK_TEST_RUN(t, test_moving_box_passes_rest_tests_and_changes_nothing);
    RMK_TEST_RUN(t, test_demos_run_the_same_on_every_target);
    RMK_TEST_RUN(t, test_corner_that_cannot_move_waits_at_its_halving_cap);
    RMK_TEST_RUN(t, test_split_clean_up_stops_at_its_flip_cap);
    RMK_TEST_RUN(t, test_fans_at_the_degree_cap_keep_the_mover_valid);
    RMK_TEST_RUN(t, test_spring_chunks_give_the_same_mesh);
    RMK_TEST_RUN(t, test_piston_under_a_small_budget_never_folds_a_fan);
    RMK_TEST_RUN(t, test_two_period_cycles_leave_the_notch_repairs_off);
    RMK_TEST_RUN(t, test_every_budget_leaves_a_valid_mesh);
    RMK_TEST_RUN(t, test_geometry_left_out_ellipse_changes_no_bit);
    RMK_TEST_RUN(t, test_full_size_piston_under_a_small_budget);
    RMK_TEST_RUN(t, test_boundary_grid_finds_every_crossing_of_a_moved_vertex);
    RMK_TEST_RUN(t, test_crossing_guard_stops_a_corner_at_the_other_wall);
}
