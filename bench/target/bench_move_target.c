/*
 * bench_move_target.c - the moving-mesh demos on the target (issue 6,
 * "Real-time figures"): each demo of demo/rmk_demo_move.c at the default
 * scale (about 500 vertices) for BENCH_MV_STEPS periods, with the mover's
 * defaults (one spring iteration per sub-step, projection, flips, density
 * control; no work budget, no deadline), the same code as `rmk move` and
 * tests/test_move.c; then each demo again with max_substeps 1 (one spring
 * iteration per period: the period of the goal).
 *
 * Measured: the instructions of each period, i.e. of one call of
 * rmk_demo_move_step (the geometry's update to the next step, a few
 * hundred instructions, and rmk_mover_period). The initial mesh
 * (rmk_generate) is not measured; the mover's warm-up (its first, whole
 * cycle and RMK_DEMO_MOVE_REST_PERIODS periods at rest,
 * rmk_demo_move_warm_up, run before the control loop) is measured
 * apart (instr_warm_up, work_warm_up). After each period, outside the
 * measurement: rmk_mesh2_check and the quality statistics.
 * One JSON line per demo ("move"): instr_max, instr_p99, instr_p50,
 * instr_mean (x100 rounded, as a ratio) over the periods, the step of the
 * maximum, instr_goal (168000: 1 ms at 168 MHz) and whether the maximum
 * meets it, the periods above it (periods_over_goal), the mean of the
 * periods of the motion and of those at rest after it and the latter's
 * maximum (instr_mean_motion, instr_mean_rest, instr_max_rest), work
 * units max / mean and instructions per work unit (the
 * sums' ratio: what a work budget costs), vertices at the start and at most,
 * min q over the run (x10000), the invalid meshes, and the final mesh
 * hash (rmk_demo_move_hash, FNV-1a 32): the same real type gives the same
 * hash on every target and on the host.
 *
 * Then each demo under the deadline: after the warm-up (under a
 * deadline that never cuts, UINT32_MAX, so the mover has measured its
 * cycles per unit) rmk_mover_set_deadline gives every period BENCH_MV_GOAL
 * instructions, in the port's cycles (rmk_port_cycles: under QEMU the
 * cortex-m port falls back to SysTick, one count per 40 instructions; the
 * bench's documented factor, instr_per_port_cycle), no work budget. The
 * same keys, and: the deadline in port cycles, the calls the deadline cut
 * (calls_cut), the mover's measured cycles per unit at the end
 * (unit_cycles), the last min q and the periods after the motion stopped
 * until min q > 0.6 (recovery_steps; 4294967295: never), and the periods
 * past the deadline with the most one passed it by. Each demo twice: a
 * mover that learns its costs as it goes (the warm-up's measurement only),
 * then one preset with the costs the first run ended with
 * (unit_cycles, op_cycles: a calibration, as a firmware would keep one from
 * an earlier run; preset 1). Last, each demo under the deadline again,
 * learning, with the squeeze hold on (prm.squeeze_q 0.45, off by default;
 * key squeeze_q_x100). The result depends on the speed of the machine, so
 * these hashes are not compared across targets.
 *
 * BENCH_MV_DEADLINE_SCAN (bench/bench_move_deadline.sh): instead of the
 * lines above, each demo with the mover's defaults under the deadlines
 * BENCH_MV_SCAN_FROM, + BENCH_MV_SCAN_STEP, .. BENCH_MV_SCAN_TO
 * instructions (learning): how the quality during the motion depends on
 * the time a period has. One run is chaotic (its cuts fall where the
 * timer's phase puts them); the scan is the statistic.
 */
#include "bench_target.h"
#include "rmk.h"
#include "rmk_demo_move.h"

/* BENCH_MV_PROFILE (scripts/profile-move.sh): one demo only
 * (BENCH_MV_PROFILE_CASE, BENCH_MV_PROFILE_SUBSTEPS), the first
 * BENCH_MV_STEPS (120) periods of its 1000-step motion, and
 * bench_mv_prof_on / bench_mv_prof_off around each period after the
 * first BENCH_MV_PROF_FROM (20): the script counts the instructions QEMU
 * executes between them. BENCH_MV_TRACE (any build) prints a "trace"
 * line per period: its instructions, work and operations, and after the
 * call the mesh's own min q (mesh_q_x10000: also when the call was cut
 * and the report has none), the stage the mover stands in (rmk_move.c's
 * ST_ numbers), whether the deadline cut the call and lag_cycles (the
 * mend on): where a cut leaves the mesh (docs/move.md, round 17). The
 * lines without a deadline keep their hashes; under a deadline the
 * writes between periods may move the port timer's phase, so the cuts
 * may differ. */
#ifdef BENCH_MV_PROFILE
#ifndef BENCH_MV_STEPS
#define BENCH_MV_STEPS 120u
#endif
#ifndef BENCH_MV_MOTION_STEPS /* e.g. 1000000u: periods at (nearly) rest */
#define BENCH_MV_MOTION_STEPS 1000u
#endif
#ifndef BENCH_MV_PROF_FROM
#define BENCH_MV_PROF_FROM 20u
#endif
#ifndef BENCH_MV_PROFILE_CASE
#define BENCH_MV_PROFILE_CASE RMK_DEMO_MOVE_ROTATING_ELLIPSE
#endif
#ifndef BENCH_MV_PROFILE_SUBSTEPS
#define BENCH_MV_PROFILE_SUBSTEPS 1u
#endif
#endif
#ifndef BENCH_MV_STEPS
#define BENCH_MV_STEPS 1000u
#endif
#ifndef BENCH_MV_MOTION_STEPS
#define BENCH_MV_MOTION_STEPS BENCH_MV_STEPS /* the steps the demo's motion spans */
#endif
#ifndef BENCH_MV_SCAN_FROM
#define BENCH_MV_SCAN_FROM 100000u
#endif
#ifndef BENCH_MV_SCAN_TO
#define BENCH_MV_SCAN_TO 300000u
#endif
#ifndef BENCH_MV_SCAN_STEP
#define BENCH_MV_SCAN_STEP 20000u
#endif
#if BENCH_MV_SCAN_STEP < 1
#error "BENCH_MV_SCAN_STEP must be at least 1"
#endif
#define BENCH_MV_ARENA_BYTES (512u * 1024u)
#define BENCH_MV_GOAL 168000u
/* BENCH_MV_SCALE (e.g. -DBENCH_MV_SCALE=1.6f): the demos' scale, h = the
 * case's h x scale (about 500 vertices at 1, 220 at 1.6; docs/move.md,
 * round 20). Key scale_x100. */
#ifndef BENCH_MV_SCALE
#define BENCH_MV_SCALE RMK_R(1.0)
#endif
#define BENCH_MV_NEVER 0xFFFFFFFFu
#define BENCH_MV_RECOVER_Q RMK_R(0.6)

#ifdef BENCH_MV_PROFILE
/* The profile's markers: the script finds them by name in the ELF. */
__attribute__((noinline)) void bench_mv_prof_on(void)
{
    __asm__ volatile("nop");
}
__attribute__((noinline)) void bench_mv_prof_off(void)
{
    __asm__ volatile("nop");
}
#define BENCH_MV_PROF(k, f) \
    do { \
        if ((k) >= BENCH_MV_PROF_FROM) { \
            f(); \
        } \
    } while (0)
#else
#define BENCH_MV_PROF(k, f) ((void)0)
#endif

static uint64_t bench_mv_buf[BENCH_MV_ARENA_BYTES / 8u];
static uint32_t bench_mv_instr[BENCH_MV_STEPS];
static uint32_t bench_mv_sorted[BENCH_MV_STEPS];
static rmk_demo_move bench_mv_demo;
static rmk_arena bench_mv_arena;

static uint32_t bench_mv_q(rmk_real q)
{
    return (uint32_t)(q * RMK_R(10000.0) + RMK_R(0.5));
}

/* Insertion sort of n counts (n <= BENCH_MV_STEPS: at most n^2 / 2 moves). */
static void bench_mv_sort(uint32_t *a, size_t n)
{
    size_t i;
    for (i = 1u; i < n; i++) { /* bound: n - 1 insertions */
        uint32_t x = a[i];
        size_t j = i;
        while (j > 0u && a[j - 1u] > x) { /* bound: at most i moves */
            a[j] = a[j - 1u];
            j--;
        }
        a[j] = x;
    }
}

/* The count at quantile k / 100 (nearest rank). */
static uint32_t bench_mv_rank(const uint32_t *sorted, size_t n, size_t k)
{
    size_t r = (k * n + 99u) / 100u;
    if (r < 1u) {
        r = 1u;
    }
    return sorted[r - 1u];
}

static void bench_mv_hex(uint32_t h, char out[11])
{
    static const char digits[] = "0123456789abcdef";
    unsigned i;
    out[0] = '0';
    out[1] = 'x';
    for (i = 0u; i < 8u; i++) { /* bound: 8 nibbles */
        out[2u + i] = digits[(h >> (28u - 4u * i)) & 0xFu];
    }
    out[10] = '\0';
}

/* One demo for BENCH_MV_STEPS periods; substeps 0: the mover's defaults
 * (max_substeps 4), else that max_substeps (1: each period one spring
 * iteration with its projection, the flips and the density control, the
 * period the goal names; a motion the mesh did not catch up with
 * goes on in the next period). deadline: 0 none, else the instructions
 * each period may take (after the warm-up, see above); preset 1: the
 * mover starts with the costs the last deadline run learned; squeeze_q:
 * prm.squeeze_q (0: off, the mover's default). */
static uint32_t bench_mv_unit_cycles; /* the last deadline run's learned costs */
static uint32_t bench_mv_op_cycles;

static void bench_mv_case(rmk_demo_move_case kind, unsigned substeps, uint32_t deadline,
                          unsigned preset, rmk_real squeeze_q)
{
    static const rmk_sdf none = { NULL, NULL }; /* the demo sets its own domain */
    rmk_mover_params prm;
    rmk_demo_move *d = &bench_mv_demo;
    rmk_mesh2_stats st;
    rmk_mover_report rep;
    size_t bytes = rmk_demo_move_bytes(kind, BENCH_MV_SCALE);
    size_t k;
    uint64_t sum = 0u;
    uint64_t work_sum = 0u;
    uint32_t max = 0u;
    uint32_t max_step = 0u;
    uint32_t max_later = 0u;
    uint32_t work_max = 0u;
    uint32_t invalid = 0u;
    uint32_t errors = 0u;
    uint32_t v0;
    uint32_t vmax;
    uint32_t warm = 0u;
    size_t rep_warm_work = 0u;
    uint32_t ratio = 0u;
    uint32_t port_deadline = 0u;
    uint32_t cut = 0u;
    uint32_t cycles = 0u; /* periods whose call ended a cycle (its q measured) */
    uint32_t recovery = BENCH_MV_NEVER;
    uint32_t over = 0u;
    uint32_t over_max = 0u;
    uint32_t over_goal = 0u; /* periods above BENCH_MV_GOAL */
    uint64_t sum_motion = 0u;
    uint64_t sum_rest = 0u;
    uint32_t n_motion = 0u;
    uint32_t n_rest = 0u;
    uint32_t max_rest = 0u;
    rmk_real final_q;
    rmk_real min_q;
    char hex[11];
    int rc;
    if (bytes == 0u || bytes > BENCH_MV_ARENA_BYTES) {
        bench_fail("move", "the demo does not fit the arena");
        return;
    }
    rc = rmk_arena_init(&bench_mv_arena, bench_mv_buf, BENCH_MV_ARENA_BYTES);
    if (rc == RMK_OK) {
        rc = rmk_mover_defaults(&prm, &none);
    }
    if (rc == RMK_OK) {
        if (substeps > 0u) {
            prm.max_substeps = substeps;
        }
        prm.squeeze_q = squeeze_q;
        rc = rmk_demo_move_setup(d, kind, BENCH_MV_SCALE, BENCH_MV_MOTION_STEPS, &prm,
                                 &bench_mv_arena);
    }
    if (rc == RMK_OK && deadline != 0u) {
        /* the warm-up under a deadline that never cuts: the same mesh as
         * without one (the same units in stretches), and the mover
         * measures its cycles per unit before the first control period */
        rc = rmk_mover_set_deadline(&d->mover, UINT32_MAX);
        if (preset != 0u) {
            d->mover.unit_cycles = bench_mv_unit_cycles;
            d->mover.op_cycles = bench_mv_op_cycles;
        }
    }
    if (rc == RMK_OK) {
        /* the mover's first, whole cycle and the periods at rest, before
         * the control loop as a firmware runs it: measured apart
         * (instr_warm_up) */
        bench_start();
        rc = rmk_demo_move_warm_up(d, &rep);
        warm = bench_stop();
        rep_warm_work = rep.work;
    }
    if (rc == RMK_OK && deadline != 0u) {
        ratio = bench_port_factor();
        port_deadline = deadline / ratio;
        rc = rmk_mover_set_deadline(&d->mover, port_deadline);
    }
    if (rc != RMK_OK || rmk_mesh2_stats_compute(&d->mesh, &st) != RMK_OK) {
        bench_fail("move", "demo set-up failed");
        return;
    }
    v0 = (uint32_t)st.vertices;
    vmax = v0;
    min_q = st.min_q;
    final_q = st.min_q;
    for (k = 0u; k < BENCH_MV_STEPS; k++) { /* bound: BENCH_MV_STEPS periods */
        uint32_t n;
        rep.work = 0u;
        BENCH_MV_PROF(k, bench_mv_prof_on);
        bench_start();
        rc = rmk_demo_move_step(d, RMK_MOVE_NO_BUDGET, &rep);
        n = bench_stop();
        BENCH_MV_PROF(k, bench_mv_prof_off);
        bench_mv_instr[k] = n;
        sum += n;
        if (deadline != 0u && n > deadline) {
            over++;
            if (n - deadline > over_max) {
                over_max = n - deadline;
            }
        }
        if (n > max) {
            max = n;
            max_step = (uint32_t)(k + 1u);
        }
        if (k > 0u && n > max_later) {
            max_later = n;
        }
        if (rc == RMK_E_BUDGET && deadline != 0u) {
            cut++; /* the deadline cut the call (no work budget) */
        } else if (rc != RMK_OK) {
            errors++;
        }
        if (rep.q_measured) {
            cycles++;
        }
        work_sum += rep.work;
        if ((uint32_t)rep.work > work_max) {
            work_max = (uint32_t)rep.work;
        }
        if (rmk_mesh2_check(&d->mesh, NULL) != RMK_OK) {
            invalid++;
        }
        if (rmk_mesh2_stats_compute(&d->mesh, &st) == RMK_OK) {
            if (st.min_q < min_q) {
                min_q = st.min_q;
            }
            final_q = st.min_q;
            if (k + 1u >= d->motion_steps && recovery == BENCH_MV_NEVER &&
                st.min_q > BENCH_MV_RECOVER_Q) {
                recovery = (uint32_t)(k + 1u - d->motion_steps);
            }
            if ((uint32_t)st.vertices > vmax) {
                vmax = (uint32_t)st.vertices;
            }
        }
#ifdef BENCH_MV_TRACE
        bench_json_begin("trace");
        bench_json_u32("k", (uint32_t)k);
        bench_json_u32("n", n);
        bench_json_u32("work", (uint32_t)rep.work);
        bench_json_u32("splits", (uint32_t)rep.splits);
        bench_json_u32("collapses", (uint32_t)rep.collapses);
        bench_json_u32("flips", (uint32_t)rep.flips);
        bench_json_u32("polished", (uint32_t)rep.polished);
        bench_json_u32("notches", (uint32_t)rep.notches);
        bench_json_u32("held", (uint32_t)rep.held);
        bench_json_u32("q_refreshed", (uint32_t)rep.q_refreshed);
        bench_json_u32("min_q_x10000", bench_mv_q(rep.min_q));
        bench_json_u32("mesh_q_x10000", bench_mv_q(st.min_q));
        bench_json_u32("stage", (uint32_t)d->mover.stage);
        bench_json_u32("deadline_out", rep.deadline_out ? 1u : 0u);
        bench_json_u32("lag_cycles", (uint32_t)d->mover.lag_cycles);
        bench_json_end();
#endif
    }
    for (k = 0u; k < BENCH_MV_STEPS; k++) { /* bound: BENCH_MV_STEPS counts */
        uint32_t n = bench_mv_instr[k];
        bench_mv_sorted[k] = n;
        if (n > BENCH_MV_GOAL) {
            over_goal++;
        }
        /* period k moves the geometry to step k + 1: the motion's when
         * that step is at most motion_steps, else the rest's */
        if (k + 1u <= d->motion_steps) {
            sum_motion += n;
            n_motion++;
        } else {
            sum_rest += n;
            n_rest++;
            if (n > max_rest) {
                max_rest = n;
            }
        }
    }
    bench_mv_sort(bench_mv_sorted, BENCH_MV_STEPS);
    bench_mv_hex(rmk_demo_move_hash(&d->mesh), hex);

    bench_json_begin("move");
    bench_json_str("case", rmk_demo_move_name(kind));
    bench_json_u32("steps", BENCH_MV_STEPS);
    bench_json_u32("scale_x100", (uint32_t)(BENCH_MV_SCALE * RMK_R(100.0) + RMK_R(0.5)));
    bench_json_u32("max_substeps", prm.max_substeps);
    bench_json_u32("deadline_instr", deadline);
    bench_json_u32("squeeze_q_x100", (uint32_t)(squeeze_q * RMK_R(100.0) + RMK_R(0.5)));
    if (deadline != 0u) {
        bench_json_u32("deadline_port_cycles", port_deadline);
        bench_json_u32("instr_per_port_cycle", ratio);
        bench_json_u32("calls_cut", cut);
        bench_json_u32("preset", preset);
        bench_json_u32("unit_cycles", d->mover.unit_cycles);
        bench_json_u32("op_cycles", d->mover.op_cycles);
        bench_json_u32("periods_over_deadline", over);
        bench_json_u32("instr_over_max", over_max);
        bench_mv_unit_cycles = d->mover.unit_cycles;
        bench_mv_op_cycles = d->mover.op_cycles;
    }
    bench_json_u32("arena_bytes", (uint32_t)bytes);
    bench_json_u32("capacity", (uint32_t)d->max_vertices);
    bench_json_u32("vertices_start", v0);
    bench_json_u32("vertices_max", vmax);
    bench_json_u32("instr_max", max);
    bench_json_u32("instr_max_step", max_step);
    /* the first period after the warm-up apart too (the first in which
     * the geometry moves) */
    bench_json_u32("instr_max_after_first", max_later);
    bench_json_u32("instr_first", bench_mv_instr[0]);
    bench_json_u32("instr_warm_up", warm);
    bench_json_u32("work_warm_up", (uint32_t)rep_warm_work);
    bench_json_u32("instr_p99", bench_mv_rank(bench_mv_sorted, BENCH_MV_STEPS, 99u));
    bench_json_u32("instr_p50", bench_mv_rank(bench_mv_sorted, BENCH_MV_STEPS, 50u));
    bench_json_ratio("instr_mean", sum, BENCH_MV_STEPS);
    bench_json_u32("instr_goal", BENCH_MV_GOAL);
    bench_json_bool("meets_goal", max <= BENCH_MV_GOAL);
    bench_json_u32("periods_over_goal", over_goal);
    /* the periods of the motion and those at rest after it apart: the
     * motion's mean is what a flat period would have to cost */
    bench_json_ratio("instr_mean_motion", sum_motion, n_motion > 0u ? n_motion : 1u);
    bench_json_ratio("instr_mean_rest", sum_rest, n_rest > 0u ? n_rest : 1u);
    bench_json_u32("instr_max_rest", max_rest);
    bench_json_u32("work_max", work_max);
    bench_json_u32("cycles_done", cycles);
    bench_json_ratio("work_mean", work_sum, BENCH_MV_STEPS);
    bench_json_ratio("instr_per_unit", sum, work_sum);
    bench_json_u32("min_q_x10000", bench_mv_q(min_q));
    bench_json_u32("final_min_q_x10000", bench_mv_q(final_q));
    bench_json_u32("recovery_steps", recovery);
    bench_json_u32("invalid", invalid);
    bench_json_u32("errors", errors);
    bench_json_str("hash", hex);
    bench_json_end();
    if (invalid != 0u || errors != 0u) {
        bench_fail("move", "an invalid mesh or a mover error (see the move line)");
    }
    (void)rmk_demo_move_end(d);
}

void bench_move(void)
{
#if defined(BENCH_MV_PROFILE)
#if !defined(BENCH_MV_PROFILE_DEADLINE)
#define BENCH_MV_PROFILE_DEADLINE 0u /* instructions a period; 0: none */
#endif
    bench_mv_case(BENCH_MV_PROFILE_CASE, BENCH_MV_PROFILE_SUBSTEPS, BENCH_MV_PROFILE_DEADLINE, 0u,
                  RMK_R(0.0));
#elif defined(BENCH_MV_DEADLINE_SCAN)
    uint32_t dl;
    /* bound: (TO - FROM) / STEP + 1 deadlines */
    for (dl = BENCH_MV_SCAN_FROM; dl <= BENCH_MV_SCAN_TO; dl += BENCH_MV_SCAN_STEP) {
        bench_mv_case(RMK_DEMO_MOVE_ROTATING_ELLIPSE, 0u, dl, 0u, RMK_R(0.0));
        bench_mv_case(RMK_DEMO_MOVE_PISTON, 0u, dl, 0u, RMK_R(0.0));
    }
#else
    bench_mv_case(RMK_DEMO_MOVE_ROTATING_ELLIPSE, 0u, 0u, 0u, RMK_R(0.0));
    bench_mv_case(RMK_DEMO_MOVE_PISTON, 0u, 0u, 0u, RMK_R(0.0));
    bench_mv_case(RMK_DEMO_MOVE_ROTATING_ELLIPSE, 1u, 0u, 0u, RMK_R(0.0));
    bench_mv_case(RMK_DEMO_MOVE_PISTON, 1u, 0u, 0u, RMK_R(0.0));
    bench_mv_case(RMK_DEMO_MOVE_ROTATING_ELLIPSE, 0u, BENCH_MV_GOAL, 0u, RMK_R(0.0));
    bench_mv_case(RMK_DEMO_MOVE_ROTATING_ELLIPSE, 0u, BENCH_MV_GOAL, 1u, RMK_R(0.0));
    bench_mv_case(RMK_DEMO_MOVE_PISTON, 0u, BENCH_MV_GOAL, 0u, RMK_R(0.0));
    bench_mv_case(RMK_DEMO_MOVE_PISTON, 0u, BENCH_MV_GOAL, 1u, RMK_R(0.0));
    /* the squeeze hold (prm.squeeze_q, off by default) under the deadline */
    bench_mv_case(RMK_DEMO_MOVE_ROTATING_ELLIPSE, 0u, BENCH_MV_GOAL, 0u, RMK_R(0.45));
    bench_mv_case(RMK_DEMO_MOVE_PISTON, 0u, BENCH_MV_GOAL, 0u, RMK_R(0.45));
#endif
}
