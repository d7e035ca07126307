/*
 * bench_remesh_target.c - a whole remesh of ~1000 vertices inside one
 * static 64 KiB arena (issue 5, "On cortex-m4f under QEMU").
 *
 * Problem: the unit square (rmk_geom box as the domain, its four corners
 * RMK_VF_FIXED), an analytic size callback and no background mesh:
 *     h(x) = min(hmax, hmin + 0.3 |x - c|),  c = (0.3, 0.4),
 *     hmin = 0.01 s, hmax = 0.036 s,
 * s = 1 with the f16 configuration (float, uint16): ~990 vertices of the
 * 1170 slots that fit. With d32 (double, uint32: cortex-m7) the same
 * 64 KiB hold about half the vertex slots (571), so there s = 1.5 (about
 * 2.25x fewer vertices), which makes it a different problem; both are
 * reported.
 * Input: a jittered 12 x 12 grid of the square (interior vertices moved by
 * up to 0.25 of the spacing, alternating diagonals), imported into the
 * arena, then remeshed with the defaults of rmk_remesh_defaults (springs,
 * density control, flips, polish) and the size callback.
 *
 * Arena (everything lives in it: the mesh arrays, the input arrays of the
 * import, the import's scratch, the driver's buffers, the spring buffer):
 * the capacities are the largest max_vertices, with max_triangles =
 * 2 max_vertices, for which every phase fits in BENCH_RM_ARENA_BYTES by the
 * documented macros:
 *   import: RMK_MESH2_BYTES + input xy, tri + RMK_MESH2_IMPORT_SCRATCH_BYTES
 *   remesh: RMK_MESH2_BYTES + RMK_REMESH_BYTES
 *   springs alone: RMK_MESH2_BYTES + RMK_SMOOTH_BYTES (smaller than remesh)
 * (rmk_generate from nothing would need RMK_MESH2_BYTES +
 * RMK_GENERATE_SCRATCH_BYTES, which at the same arena allows far fewer
 * vertices: reported as generate_max_vertices.)
 *
 * Measured: the import; the remesh (rmk_remesh_init, rmk_remesh_step in
 * slices of BENCH_RM_BUDGET work units, rmk_remesh_end: the same work as
 * rmk_remesh_run, measured per call because a 32-bit count of the whole
 * remesh wraps on the soft-float targets; summed in 64 bits and printed as
 * "n.00" with bench_json_ratio); then BENCH_RM_SPRINGS plain spring
 * iterations (rmk_smooth_iteration, same size, domain and spring
 * parameters) on the result, each measured alone:
 * spring_instr_per_iter_edge = their sum / (iterations x live edges).
 * Then one more iteration split into its phases by budgets of exactly
 * one phase's slots (rmk_smooth_step: phase changes are free, so each call
 * does one phase): instructions per vertex / edge / triangle slot
 * for the clear, sums, forces, move and quality sweeps. Then the cheaper
 * variants a caller can choose (rmk_smooth.h), one iteration each:
 * forward_per_iter_edge with forward-difference projection
 * (RMK_SMOOTH_DIFF_FORWARD); lean_per_iter_edge a continuing
 * iteration as a driver runs it between topology changes: forward
 * differences, rmk_smooth_restart_lagged (no sums sweep) and
 * rmk_smooth_skip_quality; lean_hv_per_iter_edge the same with the
 * vertex sizes mesh->h (size.fn NULL) instead of the size callback.
 * JSON lines "remesh" and "remesh_springs" (these details).
 */
#include "bench_target.h"
#include "rmk.h"
#include "rmk_math.h"

#define BENCH_RM_ARENA_BYTES (64u * 1024u)
#define BENCH_RM_GRID 12u /* input cells per side */
#define BENCH_RM_SPRINGS 5u
#define BENCH_RM_BUDGET 20000u /* work units per measured rmk_remesh_step call */

#if RMK_REAL_DOUBLE
#define BENCH_RM_HSCALE RMK_R(1.5)
#else
#define BENCH_RM_HSCALE RMK_R(1.0)
#endif
#define BENCH_RM_HMIN (RMK_R(0.01) * BENCH_RM_HSCALE)
#define BENCH_RM_HMAX (RMK_R(0.036) * BENCH_RM_HSCALE)
#define BENCH_RM_GRAD RMK_R(0.3)
#define BENCH_RM_CX RMK_R(0.3)
#define BENCH_RM_CY RMK_R(0.4)

#define BENCH_RM_NV0 ((BENCH_RM_GRID + 1u) * (BENCH_RM_GRID + 1u))
#define BENCH_RM_NT0 (2u * BENCH_RM_GRID * BENCH_RM_GRID)
#define BENCH_RM_INPUT_BYTES \
    (RMK_ARENA_ARRAY_BYTES(2u * (size_t)BENCH_RM_NV0, sizeof(rmk_real)) + \
     RMK_ARENA_ARRAY_BYTES(3u * (size_t)BENCH_RM_NT0, sizeof(rmk_index)))

static uint64_t bench_rm_buf[BENCH_RM_ARENA_BYTES / 8u];
static rmk_arena bench_rm_arena;
static rmk_mesh2 bench_rm_mesh;
static rmk_remesh bench_rm_r;
static rmk_geom bench_rm_geom;
static rmk_geom_node bench_rm_nodes[1];

/* h(x) = min(hmax, hmin + g |x - c|). */
static rmk_real bench_rm_size(const rmk_real p[2], void *ctx)
{
    rmk_real dx = p[0] - BENCH_RM_CX;
    rmk_real dy = p[1] - BENCH_RM_CY;
    rmk_real h = BENCH_RM_HMIN + BENCH_RM_GRAD * rmk_sqrt(dx * dx + dy * dy);
    (void)ctx;
    return h < BENCH_RM_HMAX ? h : BENCH_RM_HMAX;
}

static size_t bench_rm_need_import(size_t mv, size_t mt)
{
    return RMK_MESH2_BYTES(mv, mt) + BENCH_RM_INPUT_BYTES +
           RMK_MESH2_IMPORT_SCRATCH_BYTES(BENCH_RM_NV0, BENCH_RM_NT0);
}

static size_t bench_rm_need_remesh(size_t mv, size_t mt)
{
    size_t a = RMK_MESH2_BYTES(mv, mt) + RMK_REMESH_BYTES(mv, mt);
    size_t b = RMK_MESH2_BYTES(mv, mt) + RMK_SMOOTH_BYTES(mv);
    return a > b ? a : b;
}

static size_t bench_rm_need(size_t mv)
{
    size_t a = bench_rm_need_import(mv, 2u * mv);
    size_t b = bench_rm_need_remesh(mv, 2u * mv);
    return a > b ? a : b;
}

/* Largest max_vertices (max_triangles = 2 max_vertices) that fits. */
static size_t bench_rm_capacity(void)
{
    size_t mv = BENCH_RM_ARENA_BYTES / 8u;
    while (mv > 0u && bench_rm_need(mv) > BENCH_RM_ARENA_BYTES) {
        mv--;
    }
    return mv;
}

/* The same for rmk_generate (lattice of the default 4 max_vertices), for
 * comparison only. */
static size_t bench_rm_generate_capacity(void)
{
    size_t mv = BENCH_RM_ARENA_BYTES / 8u;
    while (mv > 0u && RMK_MESH2_BYTES(mv, 2u * mv) +
                              RMK_GENERATE_SCRATCH_BYTES(4u * mv, mv, 2u * mv) >
                          BENCH_RM_ARENA_BYTES) {
        mv--;
    }
    return mv;
}

/* A jitter in [-0.25, 0.25) from a 32-bit LCG (16 bits, exact in every
 * real type), as bench_gradlimit_target.c. */

static uint32_t bench_rm_q(rmk_real q)
{
    return (uint32_t)(q * RMK_R(10000.0) + RMK_R(0.5));
}

/* One spring iteration, each of its five phases measured alone: the
 * budget of each call is exactly the slot count of one phase (nv, 3 nt,
 * 3 nt, nv, nt), and phase changes cost no unit. */
static int bench_rm_phases(rmk_mesh2 *m, const rmk_smooth_params *sp, uint32_t t[5])
{
    static rmk_smooth s;
    size_t len[5];
    unsigned k;
    int rc = rmk_smooth_begin(&s, m, &bench_rm_arena, sp);
    len[0] = (size_t)m->nv;
    len[1] = 3u * (size_t)m->nt;
    len[2] = 3u * (size_t)m->nt;
    len[3] = (size_t)m->nv;
    len[4] = (size_t)m->nt;
    for (k = 0u; k < 5u && (rc == RMK_OK || rc == RMK_E_BUDGET); k++) { /* five phases */
        bench_start();
        rc = rmk_smooth_step(&s, len[k], NULL);
        t[k] = bench_stop();
    }
    if (rc != RMK_OK) {
        return rc == RMK_E_BUDGET ? RMK_E_INVALID : rc;
    }
    return rmk_smooth_end(&s, &bench_rm_arena);
}

/* One continuing iteration (rmk_smooth_restart_lagged, skip_quality)
 * after an unmeasured one that gives it its scale; *t its instructions. */
static int bench_rm_lean(rmk_mesh2 *m, const rmk_smooth_params *sp, uint32_t *t)
{
    static rmk_smooth s;
    int rc = rmk_smooth_begin(&s, m, &bench_rm_arena, sp);
    if (rc == RMK_OK) {
        rc = rmk_smooth_step(&s, RMK_SMOOTH_NO_BUDGET, NULL);
    }
    if (rc == RMK_OK) {
        rc = rmk_smooth_restart_lagged(&s);
    }
    if (rc == RMK_OK) {
        rc = rmk_smooth_skip_quality(&s);
    }
    if (rc == RMK_OK) {
        bench_start();
        rc = rmk_smooth_step(&s, RMK_SMOOTH_NO_BUDGET, NULL);
        *t = bench_stop();
    }
    if (rc != RMK_OK) {
        return rc;
    }
    return rmk_smooth_end(&s, &bench_rm_arena);
}

void bench_remesh(void)
{
    static rmk_remesh_params rp;
    static rmk_remesh_report rr;
    static rmk_smooth_params sp;
    static rmk_smooth_report sr;
    static rmk_mesh2_stats st;
    rmk_sdf sdf;
    rmk_mesh2 *m = &bench_rm_mesh;
    size_t mv = bench_rm_capacity(), mt = 2u * mv, mark;
    rmk_real *in_xy;
    rmk_index *in_tri;
    uint32_t t_import, calls, edges = 0u;
    uint64_t t_remesh, t_springs = 0u;
    uint32_t t_phase[5], t_forward, t_lean, t_lean_hv;
    unsigned k;
    int rc;

    if (rmk_geom_init(&bench_rm_geom, bench_rm_nodes, 1u) != RMK_OK ||
        rmk_geom_add_box(&bench_rm_geom, RMK_R(0.0), RMK_R(0.0), RMK_R(1.0), RMK_R(1.0)) !=
            RMK_OK ||
        rmk_geom_finish(&bench_rm_geom, NULL) != RMK_OK ||
        rmk_geom_sdf(&bench_rm_geom, &sdf) != RMK_OK) {
        bench_fail("remesh", "geometry set-up failed");
        return;
    }
    if (mv == 0u || mv > (size_t)RMK_NONE - 1u ||
        rmk_arena_init(&bench_rm_arena, bench_rm_buf, BENCH_RM_ARENA_BYTES) != RMK_OK ||
        rmk_mesh2_init(m, &bench_rm_arena, mv, mt) != RMK_OK) {
        bench_fail("remesh", "arena or mesh init failed");
        return;
    }

    /* The input lives in the arena too, above the mesh, until imported. */
    mark = rmk_arena_mark(&bench_rm_arena);
    in_xy = (rmk_real *)rmk_arena_alloc(&bench_rm_arena,
                                        2u * BENCH_RM_NV0 * sizeof(rmk_real), sizeof(rmk_real));
    in_tri = (rmk_index *)rmk_arena_alloc(&bench_rm_arena,
                                          3u * BENCH_RM_NT0 * sizeof(rmk_index),
                                          sizeof(rmk_index));
    if (in_xy == NULL || in_tri == NULL) {
        bench_fail("remesh", "no room for the input");
        return;
    }
    bench_jittered_grid(BENCH_RM_GRID, 4242u, in_xy, in_tri);
    bench_start();
    rc = rmk_mesh2_import(m, &bench_rm_arena, in_xy, BENCH_RM_NV0, in_tri, BENCH_RM_NT0, NULL);
    t_import = bench_stop();
    if (rc != RMK_OK || rmk_arena_rollback(&bench_rm_arena, mark) != RMK_OK) {
        bench_fail("remesh", "import failed");
        return;
    }
    m->vflag[0] |= RMK_VF_FIXED;
    m->vflag[BENCH_RM_GRID] |= RMK_VF_FIXED;
    m->vflag[BENCH_RM_GRID * (BENCH_RM_GRID + 1u)] |= RMK_VF_FIXED;
    m->vflag[BENCH_RM_NV0 - 1u] |= RMK_VF_FIXED;
    for (k = 0u; k < BENCH_RM_NV0; k++) {
        m->h[k] = bench_rm_size(&m->xy[2u * k], NULL);
    }

    if (rmk_remesh_defaults(&rp, &sdf) != RMK_OK) {
        bench_fail("remesh", "rmk_remesh_defaults failed");
        return;
    }
    rp.size.fn = bench_rm_size;
    rp.size.ctx = NULL;
    /* rmk_remesh_run = init, step without budget, end; here the steps get
     * a budget so that each measured call stays far below 2^32
     * instructions (the counters are 32-bit; the whole remesh is more on
     * the soft-float targets) and the sum is kept in 64 bits. The slices
     * do exactly the work of one unbudgeted step (rmk_remesh.h). */
    calls = 0u;
    bench_start();
    rc = rmk_remesh_init(&bench_rm_r, m, &bench_rm_arena, &rp);
    t_remesh = bench_stop();
    while (rc == RMK_OK || rc == RMK_E_BUDGET) {
        bench_start();
        rc = rmk_remesh_step(&bench_rm_r, BENCH_RM_BUDGET, &rr);
        t_remesh += bench_stop();
        calls++;
        if (rc == RMK_OK) {
            break;
        }
    }
    if (rc == RMK_OK) {
        bench_start();
        rc = rmk_remesh_end(&bench_rm_r);
        t_remesh += bench_stop();
    }
    if (rc != RMK_OK || rmk_mesh2_check(m, NULL) != RMK_OK ||
        rmk_mesh2_stats_compute(m, &st) != RMK_OK || st.inverted + st.degenerate != 0u) {
        bench_fail("remesh", "rmk_remesh_run failed or left a bad mesh");
        return;
    }

    /* Plain spring iterations on the result, each measured alone. */
    if (rmk_smooth_defaults(&sp) != RMK_OK) {
        bench_fail("remesh", "rmk_smooth_defaults failed");
        return;
    }
    sp.fscale = rp.fscale;
    sp.dt = rp.dt;
    sp.halvings = rp.halvings;
    sp.size = rp.size;
    sp.sdf = &sdf;
    for (k = 0u; k < BENCH_RM_SPRINGS; k++) {
        bench_start();
        rc = rmk_smooth_iteration(m, &bench_rm_arena, &sp, &sr);
        t_springs += bench_stop();
        if (rc != RMK_OK || (k > 0u && sr.edges != edges)) {
            bench_fail("remesh", "rmk_smooth_iteration failed");
            return;
        }
        edges = (uint32_t)sr.edges;
    }
    if (rmk_mesh2_check(m, NULL) != RMK_OK) {
        bench_fail("remesh", "the spring iterations left a bad mesh");
        return;
    }
    if (bench_rm_phases(m, &sp, t_phase) != RMK_OK || rmk_mesh2_check(m, NULL) != RMK_OK) {
        bench_fail("remesh", "the phase-split spring iteration failed");
        return;
    }
    sp.project_diff = RMK_SMOOTH_DIFF_FORWARD;
    bench_start();
    rc = rmk_smooth_iteration(m, &bench_rm_arena, &sp, &sr);
    t_forward = bench_stop();
    if (rc != RMK_OK || bench_rm_lean(m, &sp, &t_lean) != RMK_OK) {
        bench_fail("remesh", "the forward-difference spring iterations failed");
        return;
    }
    sp.size.fn = NULL; /* the vertex sizes the remesh left in m->h */
    sp.size.ctx = NULL;
    if (bench_rm_lean(m, &sp, &t_lean_hv) != RMK_OK || rmk_mesh2_check(m, NULL) != RMK_OK) {
        bench_fail("remesh", "the lean spring iterations failed");
        return;
    }

    bench_json_begin("remesh");
    bench_json_str("domain", "unit square");
    bench_json_str("size", "min(hmax, hmin + 0.3 |x - (0.3,0.4)|)");
    bench_json_u32("hmin_x1e4", bench_rm_q(BENCH_RM_HMIN));
    bench_json_u32("hmax_x1e4", bench_rm_q(BENCH_RM_HMAX));
    bench_json_u32("arena_bytes", BENCH_RM_ARENA_BYTES);
    bench_json_u32("max_vertices", (uint32_t)mv);
    bench_json_u32("max_triangles", (uint32_t)mt);
    bench_json_u32("mesh_bytes", (uint32_t)RMK_MESH2_BYTES(mv, mt));
    bench_json_u32("remesh_bytes", (uint32_t)RMK_REMESH_BYTES(mv, mt));
    bench_json_u32("import_need_bytes", (uint32_t)bench_rm_need_import(mv, mt));
    bench_json_u32("generate_max_vertices", (uint32_t)bench_rm_generate_capacity());
    bench_json_u32("input_vertices", BENCH_RM_NV0);
    bench_json_u32("input_triangles", BENCH_RM_NT0);
    bench_json_u32("import_instr", t_import);
    /* 64-bit counts are printed with bench_json_ratio(n, 1): "n.00". */
    bench_json_ratio("remesh_instr", t_remesh, 1u);
    bench_json_ratio("total_instr", t_import + t_remesh, 1u);
    bench_json_u32("remesh_step_calls", calls);
    bench_json_str("stop", rmk_remesh_stop_str(rr.stop));
    bench_json_u32("iterations", (uint32_t)rr.iterations);
    bench_json_u32("density_passes", (uint32_t)rr.density_passes);
    bench_json_u32("splits", (uint32_t)rr.splits);
    bench_json_u32("collapses", (uint32_t)rr.collapses);
    bench_json_u32("flips", (uint32_t)rr.flips);
    bench_json_bool("capacity_full", rr.capacity_full);
    bench_json_u32("vertices", (uint32_t)st.vertices);
    bench_json_u32("triangles", (uint32_t)st.triangles);
    bench_json_u32("edges", edges);
    bench_json_u32("min_q_x1e4", bench_rm_q(st.min_q));
    bench_json_u32("mean_q_x1e4", bench_rm_q(st.mean_q));
    bench_json_ratio("remesh_instr_per_iter_edge", t_remesh, (uint64_t)rr.iterations * edges);
    bench_json_u32("spring_iterations", BENCH_RM_SPRINGS);
    bench_json_ratio("spring_instr", t_springs, 1u);
    bench_json_ratio("spring_instr_per_iter_edge", t_springs,
                     (uint64_t)BENCH_RM_SPRINGS * edges);
    bench_json_u32("arena_peak_bytes", (uint32_t)rmk_arena_peak(&bench_rm_arena));
    bench_json_end();

    /* The spring iteration in detail (a second line: one line holds at
     * most 1 KiB). Per phase: instructions / slots of that phase. */
    bench_json_begin("remesh_springs");
    bench_json_u32("vertices", (uint32_t)st.vertices);
    bench_json_u32("edges", edges);
    bench_json_u32("triangles", (uint32_t)st.triangles);
    bench_json_ratio("instr_per_iter_edge", t_springs, (uint64_t)BENCH_RM_SPRINGS * edges);
    bench_json_ratio("clear_per_vertex", t_phase[0], st.vertices);
    bench_json_ratio("sums_per_edge", t_phase[1], edges);
    bench_json_ratio("forces_per_edge", t_phase[2], edges);
    bench_json_ratio("move_per_vertex", t_phase[3], st.vertices);
    bench_json_ratio("quality_per_triangle", t_phase[4], st.triangles);
    bench_json_ratio("phases_per_edge",
                     (uint64_t)t_phase[0] + t_phase[1] + t_phase[2] + t_phase[3] + t_phase[4],
                     edges);
    bench_json_ratio("forward_per_iter_edge", t_forward, edges);
    bench_json_ratio("lean_per_iter_edge", t_lean, edges);
    bench_json_ratio("lean_hv_per_iter_edge", t_lean_hv, edges);
    bench_json_end();
}
