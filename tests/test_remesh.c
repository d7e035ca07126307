/*
 * test_remesh.c - the driver (kernel/rmk_remesh.h) and mesh generation
 * (kernel/rmk_generate.h): the unit disc from nothing against the bars of
 * CASES.md, resumability at any budget, a graded remesh of a square
 * against its own boundary, fixed points, memory, bad input.
 */
#include "fixtures.h"
#include "rmk_remesh.h"
#include "rmk_generate.h"
#include "rmk_geom.h"
#include "rmk_bsdf.h"
#include "rmk_predicates.h"
#include "rmk_math.h"

static rmk_arena tr_arena;
static rmk_mesh2 tr_mesh;
static rmk_remesh tr_r;
static rmk_geom tr_g;
static rmk_geom_node tr_nodes[4];
static rmk_bsdf tr_b;

typedef struct tr_measure {
    rmk_mesh2_stats stats;
    double mean_lh;       /* mean over edges of l / h_mid */
    double max_phi;       /* largest |phi| of a boundary vertex */
} tr_measure;

static void tr_measure_mesh(const rmk_mesh2 *m, const rmk_sdf *sdf, tr_measure *out)
{
    size_t e;
    size_t v;
    size_t ne = 0u;
    double sum = 0.0;
    rmk_mesh2_stats_compute(m, &out->stats);
    for (e = 0u; e < 3u * (size_t)m->nt; e++) {
        rmk_index a;
        rmk_index b;
        double dx;
        double dy;
        double l2;
        if (m->tri[3u * (e / 3u)] == RMK_NONE ||
            (m->adj[e] != RMK_NONE && (size_t)m->adj[e] < e)) {
            continue;
        }
        a = m->tri[e];
        b = rmk_edge_dest(m, (rmk_index)e);
        dx = (double)(m->xy[2u * (size_t)b] - m->xy[2u * (size_t)a]);
        dy = (double)(m->xy[2u * (size_t)b + 1u] - m->xy[2u * (size_t)a + 1u]);
        l2 = dx * dx + dy * dy;
        sum += (double)rmk_sqrt((rmk_real)l2) / (0.5 * (double)(m->h[a] + m->h[b]));
        ne++;
    }
    out->mean_lh = ne > 0u ? sum / (double)ne : 0.0;
    out->max_phi = 0.0;
    for (v = 0u; v < (size_t)m->nv; v++) {
        if (rmk_mesh2_vertex_live(m, (rmk_index)v) && (m->vflag[v] & RMK_VF_BOUNDARY) != 0u) {
            double d = (double)sdf->phi(&m->xy[2u * v], sdf->ctx);
            d = d < 0.0 ? -d : d;
            if (d > out->max_phi) {
                out->max_phi = d;
            }
        }
    }
}

/* The shared arena, zeroed first: the mesh hashes cover the unused slots
 * too, which must not depend on what earlier tests left in the buffer. */
static void tr_fresh_arena(void)
{
    unsigned char *b = fx_arena_buffer();
    size_t i;
    for (i = 0u; i < FX_ARENA_BYTES; i++) {
        b[i] = 0u;
    }
    rmk_arena_init(&tr_arena, b, FX_ARENA_BYTES);
}

static void tr_print(const char *name, const rmk_remesh_report *rr, const tr_measure *ms)
{
    rmk_test_puts("  ");
    rmk_test_puts(name);
    rmk_test_puts(": ");
    rmk_test_puts(rmk_remesh_stop_str(rr->stop));
    rmk_test_puts(", iterations ");
    rmk_test_putu(rr->iterations);
    rmk_test_puts(", splits ");
    rmk_test_putu(rr->splits);
    rmk_test_puts(", collapses ");
    rmk_test_putu(rr->collapses);
    rmk_test_puts(", flips ");
    rmk_test_putu(rr->flips);
    rmk_test_puts(", vertices ");
    rmk_test_putu(ms->stats.vertices);
    rmk_test_puts(", triangles ");
    rmk_test_putu(ms->stats.triangles);
    rmk_test_puts(", min q ");
    rmk_test_putd((double)ms->stats.min_q, 4);
    rmk_test_puts(", mean q ");
    rmk_test_putd((double)ms->stats.mean_q, 4);
    rmk_test_puts(", mean l/h ");
    rmk_test_putd(ms->mean_lh, 4);
    rmk_test_puts("\n");
}

static int tr_circle(rmk_sdf *sdf)
{
    int st = rmk_geom_init(&tr_g, tr_nodes, 4u);
    if (st == RMK_OK) {
        st = rmk_geom_add_circle(&tr_g, RMK_R(0.0), RMK_R(0.0), RMK_R(1.0));
    }
    if (st == RMK_OK) {
        st = rmk_geom_finish(&tr_g, NULL);
    }
    if (st == RMK_OK) {
        st = rmk_geom_sdf(&tr_g, sdf);
    }
    return st;
}

static void tr_disc_params(rmk_generate_params *gp, const rmk_sdf *sdf, rmk_real h)
{
    gp->sdf = sdf;
    gp->box[0] = RMK_R(-1.0);
    gp->box[1] = RMK_R(-1.0);
    gp->box[2] = RMK_R(1.0);
    gp->box[3] = RMK_R(1.0);
    gp->size.fn = NULL;
    gp->size.ctx = NULL;
    gp->h0 = h;
    gp->fixed = NULL;
    gp->n_fixed = 0u;
    gp->max_lattice = 0u;
}

/* Runs the driver with `budget` per call, checking the mesh after every
 * call (every `check_every`-th call). Returns the final status. */
static int tr_drive(rmk_test *t, size_t budget, size_t check_every, rmk_remesh_report *rr,
                    size_t *calls_out)
{
    size_t calls = 0u;
    int st;
    do { /* the driver stops by itself (max_iter); the cap guards the test */
        st = rmk_remesh_step(&tr_r, budget, rr);
        calls++;
        if (calls % check_every == 0u || st != RMK_E_BUDGET) {
            if (!RMK_CHECK_INT(t, rmk_mesh2_check(&tr_mesh, NULL), RMK_OK)) {
                return RMK_E_INVALID;
            }
        }
    } while (st == RMK_E_BUDGET && calls < 50000000u);
    if (calls_out != NULL) {
        *calls_out = calls;
    }
    return st;
}

static void test_unit_disc_from_nothing_meets_the_distmesh_bars(rmk_test *t)
{
    rmk_sdf sdf;
    rmk_generate_params gp;
    rmk_generate_info gi;
    rmk_remesh_params rp;
    rmk_remesh_report rr;
    tr_measure ms;
    if (!RMK_CHECK_INT(t, tr_circle(&sdf), RMK_OK)) {
        return;
    }
    tr_fresh_arena();
    RMK_CHECK_INT(t, rmk_mesh2_init(&tr_mesh, &tr_arena, 400u, 800u), RMK_OK);
    tr_disc_params(&gp, &sdf, RMK_R(0.2));
    if (!RMK_CHECK_INT(t, rmk_generate_start(&tr_mesh, &tr_arena, &gp, &gi), RMK_OK)) {
        return;
    }
    RMK_CHECK_INT(t, rmk_mesh2_check(&tr_mesh, NULL), RMK_OK);
    rmk_remesh_defaults(&rp, &sdf);
    if (!RMK_CHECK_INT(t, rmk_remesh_init(&tr_r, &tr_mesh, &tr_arena, &rp), RMK_OK)) {
        return;
    }
    RMK_CHECK_INT(t, tr_drive(t, 500u, 1u, &rr, NULL), RMK_OK);
    RMK_CHECK_INT(t, rmk_remesh_end(&tr_r), RMK_OK);
    tr_measure_mesh(&tr_mesh, &sdf, &ms);
    tr_print("circle h=0.2", &rr, &ms);
    RMK_CHECK_INT(t, rr.stop, RMK_REMESH_CONVERGED);
    RMK_CHECK(t, ms.max_phi <= 1e-5);
    RMK_CHECK_INT(t, ms.stats.inverted + ms.stats.degenerate, 0);
    /* CASES.md: DistMesh 0.730 / 0.962, Gmsh 0.882 / 0.974: the bar is
     * the better of the two on each (docs/remesh.md, "Round 4": the
     * valence insertion, the compass search and the mean sweeps). */
    RMK_CHECK(t, ms.stats.min_q >= RMK_R(0.882));
    RMK_CHECK(t, ms.stats.mean_q >= RMK_R(0.974));
    RMK_CHECK(t, rr.repairs >= 1u); /* the boundary count correction removed some */
    RMK_CHECK(t, rr.inserted >= 1u); /* and the valence insertion added some */
    RMK_CHECK(t, ms.mean_lh >= 0.9 && ms.mean_lh <= 1.1);
    RMK_CHECK(t, ms.stats.vertices >= 88u && ms.stats.vertices <= 130u);
    rmk_test_bits("remesh_circle", fx_mesh_hash(&tr_mesh));
}

static void test_any_budget_gives_a_valid_mesh_and_the_same_result(rmk_test *t)
{
    static const size_t budgets[4] = {1u, 10u, 100u, RMK_REMESH_NO_BUDGET};
    rmk_sdf sdf;
    rmk_generate_params gp;
    rmk_remesh_params rp;
    rmk_remesh_report rr;
    uint32_t hash[4];
    size_t calls[4];
    size_t units = 0u;
    unsigned k;
    if (!RMK_CHECK_INT(t, tr_circle(&sdf), RMK_OK)) {
        return;
    }
    for (k = 0u; k < 4u; k++) {
        tr_fresh_arena();
        RMK_CHECK_INT(t, rmk_mesh2_init(&tr_mesh, &tr_arena, 100u, 200u), RMK_OK);
        tr_disc_params(&gp, &sdf, RMK_R(0.4));
        if (!RMK_CHECK_INT(t, rmk_generate_start(&tr_mesh, &tr_arena, &gp, NULL), RMK_OK)) {
            return;
        }
        rmk_remesh_defaults(&rp, &sdf);
        rp.max_iter = t->quick ? 30u : 60u;
        if (!RMK_CHECK_INT(t, rmk_remesh_init(&tr_r, &tr_mesh, &tr_arena, &rp), RMK_OK)) {
            return;
        }
        RMK_CHECK_INT(t, tr_drive(t, budgets[k], 1u, &rr, &calls[k]), RMK_OK);
        RMK_CHECK(t, rr.stop != RMK_REMESH_RUNNING);
        /* Calls after the stop do nothing and say so. */
        RMK_CHECK_INT(t, rmk_remesh_step(&tr_r, 5u, NULL), RMK_OK);
        RMK_CHECK_INT(t, rmk_remesh_end(&tr_r), RMK_OK);
        hash[k] = fx_mesh_hash(&tr_mesh);
        if (k == 0u) {
            units = rr.units;
        } else {
            RMK_CHECK_INT(t, rr.units, units);
        }
    }
    RMK_CHECK_INT(t, hash[1], hash[0]);
    RMK_CHECK_INT(t, hash[2], hash[0]);
    RMK_CHECK_INT(t, hash[3], hash[0]);
    RMK_CHECK_INT(t, calls[3], 1u);
    /* Budget 1: about one call per unit (a listing charge spends more). */
    RMK_CHECK(t, calls[0] > calls[1] && calls[1] > calls[2] && calls[2] > calls[3]);
}

/* The grid of [0,1]^2 (spacing 1/n), jittered, its own boundary as the
 * domain, a size that drops by `jump` along the row y = 1/2, limited with
 * g = 0.3, remeshed. */
static void test_remesh_square_with_a_size_jump_stays_valid_and_good(rmk_test *t)
{
    unsigned n = 10u;
    rmk_real hmax = RMK_R(0.1);
    rmk_real jump = t->quick ? RMK_R(5.0) : RMK_R(10.0);
    rmk_rng rng;
    rmk_sdf sdf;
    rmk_remesh_params rp;
    rmk_remesh_report rr;
    tr_measure ms;
    size_t v;
    size_t ne = 0u;
    size_t mark;
    rmk_rng_seed(&rng, 77u);
    fx_grid(&fx_a, n, n);
    fx_jitter(&fx_a, n, n, &rng, 0.12);
    for (v = 0u; v < 2u * fx_a.nv; v++) {
        fx_a.xy[v] /= (rmk_real)n;
    }
    tr_fresh_arena();
    RMK_CHECK_INT(t, rmk_mesh2_init(&tr_mesh, &tr_arena, 1800u, 3600u), RMK_OK);
    if (!RMK_CHECK_INT(t, rmk_mesh2_import(&tr_mesh, &tr_arena, fx_a.xy, fx_a.nv, fx_a.tri,
                                           fx_a.nt, NULL), RMK_OK)) {
        return;
    }
    for (v = 0u; v < fx_a.nv; v++) {
        rmk_real y = tr_mesh.xy[2u * v + 1u];
        rmk_real d = y > RMK_R(0.5) ? y - RMK_R(0.5) : RMK_R(0.5) - y;
        tr_mesh.h[v] = d < RMK_R(0.02) ? hmax / jump : hmax;
    }
    mark = rmk_arena_mark(&tr_arena);
    RMK_CHECK_INT(t, rmk_gradlimit(&tr_mesh, &tr_arena, RMK_R(0.3), tr_mesh.h, tr_mesh.h, NULL),
                  RMK_OK);
    RMK_CHECK_INT(t, rmk_arena_mark(&tr_arena), mark);
    RMK_CHECK_INT(t, rmk_bsdf_boundary_edges(&tr_mesh, &ne), RMK_OK);
    if (!RMK_CHECK_INT(t, rmk_bsdf_build(&tr_b, &tr_mesh, &tr_arena, 4u * ne), RMK_OK)) {
        return;
    }
    rmk_bsdf_sdf(&tr_b, &sdf);
    RMK_CHECK_INT(t, rmk_bsdf_flag_corners(&tr_mesh, RMK_R(0.5235987755982988), NULL), RMK_OK);
    rmk_remesh_defaults(&rp, &sdf);
    if (!RMK_CHECK_INT(t, rmk_remesh_init(&tr_r, &tr_mesh, &tr_arena, &rp), RMK_OK)) {
        return;
    }
    RMK_CHECK_INT(t, tr_drive(t, 5000u, 1u, &rr, NULL), RMK_OK);
    RMK_CHECK_INT(t, rmk_remesh_end(&tr_r), RMK_OK);
    tr_measure_mesh(&tr_mesh, &sdf, &ms);
    tr_print(t->quick ? "square, size jump 5x" : "square, size jump 10x", &rr, &ms);
    RMK_CHECK(t, rr.stop != RMK_REMESH_RUNNING);
    RMK_CHECK(t, !rr.capacity_full);
    RMK_CHECK(t, ms.max_phi <= 1e-4);
    RMK_CHECK_INT(t, ms.stats.inverted + ms.stats.degenerate, 0);
    RMK_CHECK(t, ms.stats.min_q >= RMK_R(0.5));
    RMK_CHECK(t, ms.stats.mean_q >= RMK_R(0.93));
    if (!t->quick) { /* reached 0.776 / 0.959 with the polish */
        RMK_CHECK(t, ms.stats.min_q >= RMK_R(0.75));
        RMK_CHECK(t, ms.stats.mean_q >= RMK_R(0.955));
        /* The 10x jump's first passes split more than one edge per
         * RMK_REMESH_DENSITY_BIG vertex slots, so the next ones came
         * RMK_REMESH_DENSITY_SOON iterations later: more passes than
         * density_every alone allows in the whole run. Such a density phase
         * takes the early stall test (RMK_REMESH_STALL_EARLY_GAP), which stops
         * it before the regular test at RMK_REMESH_STALL_FROM; without it
         * the run went to 50 (36 with the test taken after a phase of 20
         * iterations, "Round 6"; 200 before "Round 3"). */
        RMK_CHECK(t, (rr.density_passes - 1u) * rp.density_every > rr.iterations);
        RMK_CHECK(t, rr.stop == RMK_REMESH_CONVERGED);
        RMK_CHECK(t, rr.iterations < (size_t)RMK_REMESH_STALL_FROM);
    }
    RMK_CHECK(t, ms.mean_lh >= 0.8 && ms.mean_lh <= 1.2);
    /* The corners are still there. */
    {
        unsigned corners = 0u;
        for (v = 0u; v < (size_t)tr_mesh.nv; v++) {
            if (rmk_mesh2_vertex_live(&tr_mesh, (rmk_index)v) &&
                (tr_mesh.vflag[v] & RMK_VF_CORNER) != 0u) {
                corners++;
            }
        }
        RMK_CHECK_INT(t, corners, 4u);
    }
}

static void test_fixed_points_become_fixed_vertices_that_stay(rmk_test *t)
{
    static const rmk_real fixed[8] = {RMK_R(0.0), RMK_R(0.0), RMK_R(1.0), RMK_R(0.0),
                                      RMK_R(1.0), RMK_R(1.0), RMK_R(0.0), RMK_R(1.0)};
    rmk_sdf sdf;
    rmk_generate_params gp;
    rmk_generate_info gi;
    rmk_remesh_params rp;
    rmk_remesh_report rr;
    tr_measure ms;
    unsigned k;
    size_t v;
    RMK_CHECK_INT(t, rmk_geom_init(&tr_g, tr_nodes, 4u), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_box(&tr_g, RMK_R(0.0), RMK_R(0.0), RMK_R(1.0), RMK_R(1.0)),
                  RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_finish(&tr_g, NULL), RMK_OK);
    rmk_geom_sdf(&tr_g, &sdf);
    tr_fresh_arena();
    RMK_CHECK_INT(t, rmk_mesh2_init(&tr_mesh, &tr_arena, 300u, 600u), RMK_OK);
    gp.sdf = &sdf;
    gp.box[0] = RMK_R(0.0);
    gp.box[1] = RMK_R(0.0);
    gp.box[2] = RMK_R(1.0);
    gp.box[3] = RMK_R(1.0);
    gp.size.fn = NULL;
    gp.size.ctx = NULL;
    gp.h0 = RMK_R(0.15);
    gp.fixed = fixed;
    gp.n_fixed = 4u;
    gp.max_lattice = 0u;
    rmk_remesh_defaults(&rp, &sdf);
    RMK_CHECK_INT(t, rmk_generate(&tr_mesh, &tr_arena, &gp, &rp, &gi, &rr), RMK_OK);
    RMK_CHECK_INT(t, rmk_mesh2_check(&tr_mesh, NULL), RMK_OK);
    tr_measure_mesh(&tr_mesh, &sdf, &ms);
    tr_print("unit square h=0.15, corners fixed", &rr, &ms);
    for (k = 0u; k < 4u; k++) {
        unsigned found = 0u;
        for (v = 0u; v < (size_t)tr_mesh.nv; v++) {
            if (rmk_mesh2_vertex_live(&tr_mesh, (rmk_index)v) &&
                (tr_mesh.vflag[v] & RMK_VF_FIXED) != 0u && tr_mesh.xy[2u * v] == fixed[2u * k] &&
                tr_mesh.xy[2u * v + 1u] == fixed[2u * k + 1u]) {
                found++;
            }
        }
        RMK_CHECK_INT(t, found, 1u);
    }
    RMK_CHECK(t, ms.max_phi <= 1e-5);
    RMK_CHECK(t, ms.stats.min_q >= RMK_R(0.6));
    RMK_CHECK(t, ms.stats.mean_q >= RMK_R(0.93));
    /* reached 0.822 / 0.968 with the polish */
    RMK_CHECK(t, ms.stats.min_q >= RMK_R(0.80));
    RMK_CHECK(t, ms.stats.mean_q >= RMK_R(0.960));
}

static void test_memory_stays_within_the_bar(rmk_test *t)
{
    /* A mesh of nv vertices has about 2 nv triangles. */
    size_t nv = 1000u;
    size_t total = RMK_MESH2_BYTES(nv, 2u * nv) + RMK_REMESH_BYTES(nv, 2u * nv);
    rmk_test_puts("  bytes per vertex, mesh + driver: ");
    rmk_test_putu(total / nv);
    rmk_test_puts(" (driver ");
    rmk_test_putu(RMK_REMESH_BYTES(nv, 2u * nv) / nv);
    rmk_test_puts(")\n");
#if RMK_REAL_DOUBLE == 0 && RMK_INDEX_BITS == 16
    RMK_CHECK(t, total <= 64u * nv);
    RMK_CHECK(t, RMK_REMESH_BYTES(nv, 2u * nv) <= 25u * nv);
#endif
    RMK_CHECK(t, total > 0u);
}

/* The scratch of a lattice start is what RMK_GENERATE_SCRATCH_BYTES's
 * phase (a) says for the counts imported, and never above the macro. */
static void test_generation_scratch_is_the_documented_bound(rmk_test *t)
{
    rmk_sdf sdf;
    rmk_generate_params gp;
    rmk_generate_info gi;
    size_t base;
    size_t need;
    const size_t mv = 200u;
    const size_t mt = 400u;
    if (!RMK_CHECK_INT(t, tr_circle(&sdf), RMK_OK)) {
        return;
    }
    tr_fresh_arena();
    RMK_CHECK_INT(t, rmk_mesh2_init(&tr_mesh, &tr_arena, mv, mt), RMK_OK);
    tr_disc_params(&gp, &sdf, RMK_R(0.2));
    base = rmk_arena_used(&tr_arena);
    if (!RMK_CHECK_INT(t, rmk_generate_start(&tr_mesh, &tr_arena, &gp, &gi), RMK_OK)) {
        return;
    }
    need = rmk_arena_peak(&tr_arena) - base;
    RMK_CHECK(t, !gi.graded);
    RMK_CHECK_INT(t, need, RMK_GENERATE_ARRAY_BYTES(4u * mv, mv, mt) +
                               RMK_MESH2_IMPORT_SCRATCH_BYTES(gi.vertices, gi.triangles));
    RMK_CHECK(t, need <= RMK_GENERATE_SCRATCH_BYTES(4u * mv, mv, mt));
    RMK_CHECK_INT(t, rmk_arena_used(&tr_arena), base);
}

/* The NACA case of CASES.md at half its size: a thin hole that a lattice
 * at the capacity's spacing misses. h grows from the leading and the
 * trailing edge. */
static rmk_real tr_naca_h(const rmk_real p[2], void *ctx)
{
    rmk_real dx = p[0] - RMK_R(1.0);
    rmk_real a = RMK_R(0.02) + RMK_R(0.3) * rmk_sqrt(p[0] * p[0] + p[1] * p[1]);
    rmk_real b = RMK_R(0.05) + RMK_R(0.3) * rmk_sqrt(dx * dx + p[1] * p[1]);
    (void)ctx;
    return rmk_min(rmk_min(a, b), RMK_R(0.4));
}

/* Do boundary edges (a, b) and (c, d) with four distinct ends cross? */
static bool tr_cross(const rmk_mesh2 *m, rmk_index a, rmk_index b, rmk_index c, rmk_index d)
{
    const rmk_real *pa = &m->xy[2u * (size_t)a];
    const rmk_real *pb = &m->xy[2u * (size_t)b];
    const rmk_real *pc = &m->xy[2u * (size_t)c];
    const rmk_real *pd = &m->xy[2u * (size_t)d];
    if (a == c || a == d || b == c || b == d) {
        return false;
    }
    return rmk_orient2d(pa, pb, pc) * rmk_orient2d(pa, pb, pd) < 0 &&
           rmk_orient2d(pc, pd, pa) * rmk_orient2d(pc, pd, pb) < 0;
}

static void test_graded_start_resolves_a_thin_hole(rmk_test *t)
{
    rmk_real fixed[24];
    rmk_real fx = RMK_R(1.0);
    rmk_real step = RMK_R(1.0);
    unsigned k;
    rmk_sdf sdf;
    rmk_generate_params gp;
    rmk_generate_info gi;
    rmk_remesh_params rp;
    rmk_remesh_report rr;
    tr_measure ms;
    size_t e;
    size_t f;
    size_t crossings = 0u;
    size_t on_foil = 0u;
    /* DistMesh's (tools/cases.c): leading and trailing edge, five points on
     * each side of the thin trailing edge */
    fixed[0] = RMK_R(0.0);
    fixed[1] = RMK_R(0.0);
    fixed[2] = RMK_R(1.0);
    fixed[3] = RMK_R(0.0);
    for (k = 0u; k < 5u; k++) {
        rmk_real fy;
        fx -= RMK_R(0.04) * step;
        step *= RMK_R(1.3);
        fy = RMK_R(0.6) * (RMK_R(0.2969) * rmk_sqrt(fx) +
                           fx * (RMK_R(-0.1260) +
                                 fx * (RMK_R(-0.3516) + fx * (RMK_R(0.2843) + fx * RMK_R(-0.1036)))));
        fixed[4u + 4u * k] = fx;
        fixed[5u + 4u * k] = fy;
        fixed[6u + 4u * k] = fx;
        fixed[7u + 4u * k] = -fy;
    }
    RMK_CHECK_INT(t, rmk_geom_init(&tr_g, tr_nodes, 4u), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_circle(&tr_g, RMK_R(0.5), RMK_R(0.0), RMK_R(2.0)), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_naca4(&tr_g, RMK_R(0.0), RMK_R(0.0), RMK_R(1.0), RMK_R(0.12),
                                        RMK_R(1.0), RMK_R(0.0)),
                  RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_op(&tr_g, RMK_GEOM_DIFFERENCE), RMK_OK);
    if (!RMK_CHECK_INT(t, rmk_geom_finish(&tr_g, NULL), RMK_OK)) {
        return;
    }
    rmk_geom_sdf(&tr_g, &sdf);
    tr_fresh_arena();
    RMK_CHECK_INT(t, rmk_mesh2_init(&tr_mesh, &tr_arena, 800u, 1600u), RMK_OK);
    gp.sdf = &sdf;
    gp.box[0] = RMK_R(-1.5);
    gp.box[1] = RMK_R(-2.0);
    gp.box[2] = RMK_R(2.5);
    gp.box[3] = RMK_R(2.0);
    gp.size.fn = tr_naca_h;
    gp.size.ctx = NULL;
    gp.h0 = RMK_R(0.0);
    gp.fixed = fixed;
    gp.n_fixed = 12u;
    gp.max_lattice = 0u;
    rmk_remesh_defaults(&rp, &sdf);
    if (!RMK_CHECK_INT(t, rmk_generate(&tr_mesh, &tr_arena, &gp, &rp, &gi, &rr), RMK_OK)) {
        return;
    }
    RMK_CHECK_INT(t, rmk_mesh2_check(&tr_mesh, NULL), RMK_OK);
    tr_measure_mesh(&tr_mesh, &sdf, &ms);
    tr_print(gi.graded ? "naca, graded start" : "naca, lattice start", &rr, &ms);
    /* every fan turns once (the checker), and the boundary loops are simple */
    for (e = 0u; e < 3u * (size_t)tr_mesh.nt; e++) {
        rmk_index he = (rmk_index)e;
        const rmk_real *p;
        if (!rmk_mesh2_triangle_live(&tr_mesh, rmk_edge_tri(he)) || tr_mesh.adj[he] != RMK_NONE) {
            continue;
        }
        p = &tr_mesh.xy[2u * (size_t)tr_mesh.tri[he]];
        on_foil += (p[0] * p[0] + p[1] * p[1] < RMK_R(2.0)) ? 1u : 0u;
        for (f = e + 1u; f < 3u * (size_t)tr_mesh.nt; f++) {
            rmk_index hf = (rmk_index)f;
            if (rmk_mesh2_triangle_live(&tr_mesh, rmk_edge_tri(hf)) &&
                tr_mesh.adj[hf] == RMK_NONE &&
                tr_cross(&tr_mesh, tr_mesh.tri[he], rmk_edge_dest(&tr_mesh, he),
                         tr_mesh.tri[hf], rmk_edge_dest(&tr_mesh, hf))) {
                crossings++;
            }
        }
    }
    RMK_CHECK(t, gi.graded);
    RMK_CHECK_INT(t, crossings, 0u);
    /* the airfoil's perimeter is about 2 at h 0.02 .. 0.35: well resolved */
    RMK_CHECK(t, on_foil >= 20u);
    RMK_CHECK(t, ms.max_phi <= 1e-3);
    RMK_CHECK(t, ms.stats.min_q >= RMK_R(0.6));
    RMK_CHECK(t, ms.stats.mean_q >= RMK_R(0.94));
}

static void test_bad_input_is_refused_and_takes_nothing(rmk_test *t)
{
    rmk_sdf sdf;
    rmk_generate_params gp;
    rmk_remesh_params rp;
    size_t used;
    uint32_t h0;
    if (!RMK_CHECK_INT(t, tr_circle(&sdf), RMK_OK)) {
        return;
    }
    tr_fresh_arena();
    RMK_CHECK_INT(t, rmk_mesh2_init(&tr_mesh, &tr_arena, 100u, 200u), RMK_OK);
    tr_disc_params(&gp, &sdf, RMK_R(0.0));
    RMK_CHECK_INT(t, rmk_generate_start(&tr_mesh, &tr_arena, &gp, NULL), RMK_E_ARG);
    gp.h0 = RMK_R(0.4);
    gp.box[2] = RMK_R(-2.0);
    RMK_CHECK_INT(t, rmk_generate_start(&tr_mesh, &tr_arena, &gp, NULL), RMK_E_ARG);
    gp.box[2] = RMK_R(1.0);
    gp.h0 = RMK_R(0.01); /* far too fine for 100 vertices: the spacing grows */
    RMK_CHECK_INT(t, rmk_generate_start(&tr_mesh, &tr_arena, &gp, NULL), RMK_OK);
    RMK_CHECK_INT(t, rmk_mesh2_check(&tr_mesh, NULL), RMK_OK);
    RMK_CHECK(t, tr_mesh.nv <= 100u);
    used = rmk_arena_used(&tr_arena);
    h0 = fx_mesh_hash(&tr_mesh);
    RMK_CHECK_INT(t, rmk_remesh_defaults(NULL, &sdf), RMK_E_ARG);
    rmk_remesh_defaults(&rp, &sdf);
    rp.dptol = RMK_R(0.0);
    RMK_CHECK_INT(t, rmk_remesh_init(&tr_r, &tr_mesh, &tr_arena, &rp), RMK_E_ARG);
    rp.dptol = RMK_R(1e-3);
    rp.beta = RMK_R(1.0); /* alpha < 2 beta */
    RMK_CHECK_INT(t, rmk_remesh_init(&tr_r, &tr_mesh, &tr_arena, &rp), RMK_E_ARG);
    rp.beta = RMK_DENSITY_BETA;
    {
        rmk_real keep = tr_mesh.h[3];
        tr_mesh.h[3] = RMK_R(-1.0);
        RMK_CHECK_INT(t, rmk_remesh_init(&tr_r, &tr_mesh, &tr_arena, &rp), RMK_E_HRANGE);
        tr_mesh.h[3] = keep;
    }
    {
        rmk_arena small;
        size_t need = RMK_REMESH_BYTES(tr_mesh.max_vertices, tr_mesh.max_triangles);
        rmk_arena_init(&small, fx_arena_buffer() + FX_ARENA_BYTES / 2u, need - 8u);
        RMK_CHECK_INT(t, rmk_remesh_init(&tr_r, &tr_mesh, &small, &rp), RMK_E_NOMEM);
        RMK_CHECK_INT(t, rmk_arena_used(&small), 0u);
    }
    RMK_CHECK_INT(t, rmk_remesh_step(NULL, 1u, NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_arena_used(&tr_arena), used);
    RMK_CHECK_INT(t, fx_mesh_hash(&tr_mesh), h0);
}

/* Boundary vertices (not fixed, not corners) with two triangles. */
static size_t tr_two_triangle_boundary_vertices(const rmk_mesh2 *m)
{
    size_t v;
    size_t n = 0u;
    for (v = 0u; v < (size_t)m->nv; v++) {
        rmk_index e1;
        if (!rmk_mesh2_vertex_live(m, (rmk_index)v) || (m->vflag[v] & RMK_VF_BOUNDARY) == 0u ||
            (m->vflag[v] & (RMK_VF_FIXED | RMK_VF_CORNER)) != 0u) {
            continue;
        }
        e1 = rmk_edge_turn_ccw(m, m->vtri[v]);
        if (e1 != RMK_NONE && rmk_edge_turn_ccw(m, e1) == RMK_NONE) {
            n++;
        }
    }
    return n;
}

/* The unit disc at h = 0.2 from the lattice, remeshed with rp (tr_mesh). */
static int tr_disc_run_h(rmk_test *t, const rmk_sdf *sdf, const rmk_remesh_params *rp,
                         rmk_remesh_report *rr, rmk_real h)
{
    rmk_generate_params gp;
    tr_fresh_arena();
    if (!RMK_CHECK_INT(t, rmk_mesh2_init(&tr_mesh, &tr_arena, 400u, 800u), RMK_OK)) {
        return RMK_E_NOMEM;
    }
    tr_disc_params(&gp, sdf, h);
    if (!RMK_CHECK_INT(t, rmk_generate_start(&tr_mesh, &tr_arena, &gp, NULL), RMK_OK)) {
        return RMK_E_INVALID;
    }
    if (!RMK_CHECK_INT(t, rmk_remesh_init(&tr_r, &tr_mesh, &tr_arena, rp), RMK_OK)) {
        return RMK_E_INVALID;
    }
    if (!RMK_CHECK_INT(t, tr_drive(t, 2000u, 1u, rr, NULL), RMK_OK)) {
        return RMK_E_INVALID;
    }
    return rmk_remesh_end(&tr_r);
}

static int tr_disc_run(rmk_test *t, const rmk_sdf *sdf, const rmk_remesh_params *rp,
                       rmk_remesh_report *rr)
{
    return tr_disc_run_h(t, sdf, rp, rr, RMK_R(0.2));
}

/* The active set (rmk_remesh_params.active_tol): the same disc, finer (its
 * lattice interior is near equilibrium), with and without it. With it the
 * spring iterations after the density phase gather the forces at the
 * vertices that moved and their neighbours only and the flip sweeps test
 * only the edges around them, so the run needs fewer units; the mesh is
 * valid and as good as the CASES.md bar of the disc (Gmsh) either way. */
static void test_active_set_needs_fewer_units_and_keeps_the_quality(rmk_test *t)
{
    rmk_sdf sdf;
    rmk_remesh_params rp;
    rmk_remesh_report off;
    rmk_remesh_report on;
    rmk_mesh2_stats s_off;
    rmk_mesh2_stats s_on;
    if (!RMK_CHECK_INT(t, tr_circle(&sdf), RMK_OK)) {
        return;
    }
    rmk_remesh_defaults(&rp, &sdf);
    RMK_CHECK(t, rp.active_tol > RMK_R(0.0)); /* on by default */
    rp.active_tol = RMK_R(0.0);
    if (tr_disc_run_h(t, &sdf, &rp, &off, RMK_R(0.12)) != RMK_OK) {
        return;
    }
    RMK_CHECK_INT(t, rmk_mesh2_stats_compute(&tr_mesh, &s_off), RMK_OK);
    rmk_remesh_defaults(&rp, &sdf);
    if (tr_disc_run_h(t, &sdf, &rp, &on, RMK_R(0.12)) != RMK_OK) {
        return;
    }
    RMK_CHECK_INT(t, rmk_mesh2_check(&tr_mesh, NULL), RMK_OK);
    RMK_CHECK_INT(t, rmk_mesh2_stats_compute(&tr_mesh, &s_on), RMK_OK);
    rmk_test_puts("  disc h = 0.12: units ");
    rmk_test_putu(off.units);
    rmk_test_puts(" without the active set (min / mean q ");
    rmk_test_putd((double)s_off.min_q, 4);
    rmk_test_puts(" / ");
    rmk_test_putd((double)s_off.mean_q, 4);
    rmk_test_puts("), ");
    rmk_test_putu(on.units);
    rmk_test_puts(" with it (");
    rmk_test_putd((double)s_on.min_q, 4);
    rmk_test_puts(" / ");
    rmk_test_putd((double)s_on.mean_q, 4);
    rmk_test_puts(")\n");
    RMK_CHECK(t, on.units < off.units);
    RMK_CHECK(t, on.stop == RMK_REMESH_CONVERGED && off.stop == RMK_REMESH_CONVERGED);
    RMK_CHECK(t, s_on.min_q >= RMK_R(0.882) && s_on.mean_q >= RMK_R(0.974));
    RMK_CHECK(t, s_off.min_q >= RMK_R(0.882) && s_off.mean_q >= RMK_R(0.974));
}

/* On the disc the springs leave boundary vertices with two triangles
 * (about 84 degrees each at the vertex: q <= 0.884 whatever the
 * positions); the valence insertion gives them a third, so without it
 * there are some left and with it fewer, and the min q is higher. */
static void test_valence_insertion_removes_two_triangle_boundary_vertices(rmk_test *t)
{
    rmk_sdf sdf;
    rmk_remesh_params rp;
    rmk_remesh_report rr;
    rmk_mesh2_stats off;
    rmk_mesh2_stats on;
    size_t n_off;
    size_t n_on;
    if (!RMK_CHECK_INT(t, tr_circle(&sdf), RMK_OK)) {
        return;
    }
    rmk_remesh_defaults(&rp, &sdf);
    rp.valence_every = 0u;
    if (tr_disc_run(t, &sdf, &rp, &rr) != RMK_OK) {
        return;
    }
    RMK_CHECK_INT(t, rr.inserted, 0u);
    n_off = tr_two_triangle_boundary_vertices(&tr_mesh);
    RMK_CHECK_INT(t, rmk_mesh2_stats_compute(&tr_mesh, &off), RMK_OK);
    rmk_remesh_defaults(&rp, &sdf);
    if (tr_disc_run(t, &sdf, &rp, &rr) != RMK_OK) {
        return;
    }
    RMK_CHECK_INT(t, rmk_mesh2_check(&tr_mesh, NULL), RMK_OK);
    n_on = tr_two_triangle_boundary_vertices(&tr_mesh);
    RMK_CHECK_INT(t, rmk_mesh2_stats_compute(&tr_mesh, &on), RMK_OK);
    rmk_test_puts("  two-triangle boundary vertices on the disc: ");
    rmk_test_putu(n_off);
    rmk_test_puts(" without the valence insertion (min q ");
    rmk_test_putd((double)off.min_q, 4);
    rmk_test_puts("), ");
    rmk_test_putu(n_on);
    rmk_test_puts(" with it (min q ");
    rmk_test_putd((double)on.min_q, 4);
    rmk_test_puts(", ");
    rmk_test_putu(rr.inserted);
    rmk_test_puts(" inserted)\n");
    RMK_CHECK(t, n_off >= 1u);
    RMK_CHECK(t, n_on < n_off);
    RMK_CHECK(t, rr.inserted >= 1u && rr.inserted <= rr.splits);
    RMK_CHECK(t, on.min_q > off.min_q);
}

/* The mean sweeps move a vertex only when its fan's sum of q rises with
 * no fan triangle below the min q when they start: the same run without
 * them (all before them is the same, bit for bit) ends with a lower mean q
 * and no higher min q. */
static void test_mean_sweeps_raise_the_mean_and_keep_the_min(rmk_test *t)
{
    rmk_sdf sdf;
    rmk_remesh_params rp;
    rmk_remesh_report rr;
    rmk_mesh2_stats off;
    rmk_mesh2_stats on;
    size_t moves_off;
    if (!RMK_CHECK_INT(t, tr_circle(&sdf), RMK_OK)) {
        return;
    }
    rmk_remesh_defaults(&rp, &sdf);
    rp.mean_sweeps = 0u;
    if (tr_disc_run(t, &sdf, &rp, &rr) != RMK_OK) {
        return;
    }
    moves_off = rr.polish_moves;
    RMK_CHECK_INT(t, rmk_mesh2_stats_compute(&tr_mesh, &off), RMK_OK);
    rmk_remesh_defaults(&rp, &sdf);
    if (tr_disc_run(t, &sdf, &rp, &rr) != RMK_OK) {
        return;
    }
    RMK_CHECK_INT(t, rmk_mesh2_stats_compute(&tr_mesh, &on), RMK_OK);
    RMK_CHECK(t, rr.polish_moves > moves_off);
    RMK_CHECK(t, on.min_q >= off.min_q);
    RMK_CHECK(t, on.mean_q > off.mean_q);
    RMK_CHECK_INT(t, on.triangles, off.triangles);
    RMK_CHECK_INT(t, on.inverted + on.degenerate, 0);
    /* and the result reports what the mesh has */
    RMK_CHECK(t, rr.min_q == on.min_q);
}

void suite_remesh(rmk_test *t)
{
    RMK_TEST_RUN(t, test_unit_disc_from_nothing_meets_the_distmesh_bars);
    RMK_TEST_RUN(t, test_any_budget_gives_a_valid_mesh_and_the_same_result);
    RMK_TEST_RUN(t, test_remesh_square_with_a_size_jump_stays_valid_and_good);
    RMK_TEST_RUN(t, test_fixed_points_become_fixed_vertices_that_stay);
    RMK_TEST_RUN(t, test_memory_stays_within_the_bar);
    RMK_TEST_RUN(t, test_generation_scratch_is_the_documented_bound);
    RMK_TEST_RUN(t, test_graded_start_resolves_a_thin_hole);
    RMK_TEST_RUN(t, test_bad_input_is_refused_and_takes_nothing);
    RMK_TEST_RUN(t, test_valence_insertion_removes_two_triangle_boundary_vertices);
    RMK_TEST_RUN(t, test_mean_sweeps_raise_the_mean_and_keep_the_min);
    RMK_TEST_RUN(t, test_active_set_needs_fewer_units_and_keeps_the_quality);
}
