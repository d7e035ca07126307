/*
 * cli_move.c - `rmk move CASE --steps N`: runs a moving-mesh demo
 * (demo/rmk_demo_move.c, the same code as the target benchmark and the
 * portable test) and reports every period: one JSON object per step on
 * stdout, SVG frames coloured by quality into DIR, a summary at the end.
 */
#define _POSIX_C_SOURCE 200809L
#include "rmk_cli.h"
#include "cli_svg.h"
#include "kmesh.h"
#include "meshio.h"
#include "rmk_demo_move.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#define EXIT_USAGE 2
#define MOVE_MAX_STEPS 10000000.0
#define MOVE_RECOVER_Q 0.6

const char rmk_usage_move[] =
    "usage: rmk move CASE --steps N [--budget B] [-s SCALE] [--every K]\n"
    "                [--substeps S] [--iters I] [--carry C] [--sweep N]\n"
    "                [--active TOL] [--full K] [--squeeze Q] [--mend Q] [--mesh FILE]\n"
    "                -o DIR\n"
    "\n"
    "Runs a moving-mesh demo (docs/move_demos.md): the initial mesh of CASE, the\n"
    "mover's warm-up (no budget, the geometry at its start: the first, whole\n"
    "cycle and 16 periods at rest, which a firmware runs before its control\n"
    "loop), then\n"
    "N control periods of the mover (rmk_mover_period), the geometry moving over\n"
    "the first 80% of the steps and at rest for the rest. After each period the\n"
    "mesh is checked (rmk_mesh2_check) and one JSON object is printed on stdout:\n"
    "  {\"step\":K, \"status\":..., \"valid\":B, \"min_q\":Q, \"mean_q\":Q, \"work\":U,\n"
    "   \"vertices\":N, \"triangles\":N, \"caught_up\":B, \"substeps\":N, \"splits\":N,\n"
    "   \"collapses\":N, \"flips\":N, \"corners_lagging\":N, \"budget_out\":B,\n"
    "   \"crossings_refused\":N, \"crossings\":N}\n"
    "(step 0 is the mesh after the warm-up, work 0: the summary has the\n"
    "warm-up's; crossings: pairs of boundary edges that meet,\n"
    "rmk_mesh2_boundary_crossings, 0 for a mesh that does not lie over itself),\n"
    "then a summary object (\"summary\":true) with the lowest min q, the steps\n"
    "after the motion stopped until min q > 0.6 (recovery_steps, null if never),\n"
    "the largest vertex count and the capacity, the work of the warm-up and per\n"
    "period, the number of invalid meshes and of steps with crossings and the\n"
    "final mesh hash.\n"
    "DIR gets frame_KKKK.svg (K = the step) every K-th step and at the last one,\n"
    "triangles coloured by quality.\n"
    "\n"
    "  --steps N      periods to run, N >= 1\n"
    "  --budget B     work units per period, B >= 1 (default: no budget)\n"
    "  -s SCALE       multiplies the case's h (0.25 .. 8; default 1: ~500 vertices)\n"
    "  --every K      an SVG frame every K steps, K >= 1 (default 1)\n"
    "  --substeps S   the mover's max_substeps (1 .. 64; default 4)\n"
    "  --iters I      the mover's spring iterations per sub-step (1 .. 64; default 1)\n"
    "  --carry C      the mover's carry, 0 .. 1 (default: the demo's)\n"
    "  --sweep N      triangle slots the mover's sweep visits per cycle, N >= 1\n"
    "                 (default: the demo's; 0 in rmk_mover_params = all)\n"
    "  --active TOL   the mover's active_tol in h, >= 0: vertices that moved by\n"
    "                 at most TOL h rest (0: every vertex; default: the demo's)\n"
    "  --full K       the mover's active_full: each cycle takes one slot slice in\n"
    "                 whole, every vertex seen every K cycles (K >= 1)\n"
    "  --squeeze Q    the mover's squeeze_q, 0 .. 1: while the mesh lags, a boundary\n"
    "                 move that flattens a triangle below Q is held once (default 0:\n"
    "                 off; helps a turning part, harms a squeezed channel)\n"
    "  --mend Q       the mover's mend_q, 0 .. 1: while the mesh lags, a triangle a\n"
    "                 boundary move or split leaves below Q is mended at once\n"
    "                 (default 0.3; 0: off)\n"
    "  --mesh FILE    the last step's mesh into FILE too (.msh, .mesh, .vtk or .svg)\n"
    "\n"
    "Exit status 1 if a mesh fails its check or the mover fails.\n"
    "\n"
    "cases:\n";

static int move_usage(FILE *err, const char *what, const char *arg)
{
    fprintf(err, "rmk: %s%s%s\n", what, arg ? " " : "", arg ? arg : "");
    fputs(rmk_usage_move, err);
    return EXIT_USAGE;
}

/* A whole number in [lo, hi]. */
static int parse_count(const char *s, double lo, double hi, double *out)
{
    char *end;
    errno = 0;
    *out = strtod(s, &end);
    return end != s && *end == '\0' && errno == 0 && isfinite(*out) && *out == floor(*out) && *out >= lo &&
           *out <= hi;
}

static int parse_real(const char *s, double *out)
{
    char *end;
    errno = 0;
    *out = strtod(s, &end);
    return end != s && *end == '\0' && errno == 0 && isfinite(*out);
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static const char *status_name(int st)
{
    if (st == RMK_OK) return "ok";
    if (st == RMK_E_BUDGET) return "budget";
    return rmk_status_str(st);
}

static int write_frame(const char *dir, const rmk_demo_move *d, FILE *err)
{
    char path[4096], title[128];
    meshio_mesh o;
    meshio_error e;
    meshio_svg_opts so;
    int rc;
    snprintf(path, sizeof path, "%s/frame_%04zu.svg", dir, d->step);
    snprintf(title, sizeof title, "%s step %zu / %zu", rmk_demo_move_name(d->kind), d->step, d->steps);
    if (tool_kmesh_export(&d->mesh, &o) != 0) {
        fprintf(err, "rmk: out of memory\n");
        return -1;
    }
    memset(&so, 0, sizeof so);
    so.title = title;
    so.edges = 1;
    rc = meshio_write_svg_opts(path, &o, &so, &e);
    if (rc != 0) fprintf(err, "rmk: %s\n", e.msg);
    meshio_free(&o);
    return rc;
}

int rmk_cmd_move(int argc, char **argv, const char *prog, FILE *out, FILE *err)
{
    const char *name = NULL, *dir = NULL, *mesh_path = NULL;
    double steps = 0.0, budget = 0.0, scale = 1.0, every = 1.0, substeps = 0.0, iters = 0.0, carry = -1.0, sweep = 0.0, active = -1.0, full = 0.0, squeeze = -1.0, mend = -1.0;
    double t_periods = 0.0, min_q = 2.0, sum_work = 0.0;
    int i, have_steps = 0, st, ret = 0;
    rmk_demo_move_case kind;
    rmk_demo_move *d = NULL;
    rmk_mover_params prm;
    rmk_mover_report warm;
    rmk_arena arena;
    void *buf = NULL;
    size_t bytes, k, n, m_steps, max_work = 0, max_vertices = 0, invalid = 0, errors = 0, frames = 0;
    size_t min_q_step = 0, initial_vertices = 0, not_caught_up = 0, budget_outs = 0, max_substeps_used = 0, work_bound;
    size_t crossing_steps = 0, refused_total = 0;
    long recovery = -1;
    rmk_mesh2_stats stats;
    (void)prog;
    for (i = 0; i < argc; i++) {
        const char *a = argv[i];
        int nx = i + 1 < argc;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            unsigned c;
            fputs(rmk_usage_move, out);
            for (c = 0; c < RMK_DEMO_MOVE_NCASES; c++)
                fprintf(out, "  %-17s %s\n", rmk_demo_move_name((rmk_demo_move_case)c),
                        rmk_demo_move_what((rmk_demo_move_case)c));
            return 0;
        } else if (strcmp(a, "--steps") == 0 && nx) {
            if (!parse_count(argv[++i], 1.0, MOVE_MAX_STEPS, &steps))
                return move_usage(err, "--steps needs a whole number N, 1 <= N <= 10000000, not", argv[i]);
            have_steps = 1;
        } else if (strcmp(a, "--budget") == 0 && nx) {
            if (!parse_count(argv[++i], 1.0, 4294967295.0, &budget))
                return move_usage(err, "--budget needs a whole number of work units >= 1, not", argv[i]);
        } else if (strcmp(a, "-s") == 0 && nx) {
            if (!parse_real(argv[++i], &scale) || !(scale >= (double)RMK_DEMO_MOVE_SCALE_MIN) ||
                !(scale <= (double)RMK_DEMO_MOVE_SCALE_MAX))
                return move_usage(err, "-s needs a scale from 0.25 to 8, not", argv[i]);
        } else if (strcmp(a, "--every") == 0 && nx) {
            if (!parse_count(argv[++i], 1.0, MOVE_MAX_STEPS, &every))
                return move_usage(err, "--every needs a whole number K >= 1, not", argv[i]);
        } else if (strcmp(a, "--substeps") == 0 && nx) {
            if (!parse_count(argv[++i], 1.0, (double)RMK_MOVE_MAX_SUBSTEPS, &substeps))
                return move_usage(err, "--substeps needs a whole number from 1 to 64, not", argv[i]);
        } else if (strcmp(a, "--iters") == 0 && nx) {
            if (!parse_count(argv[++i], 1.0, (double)RMK_MOVE_MAX_ITERS, &iters))
                return move_usage(err, "--iters needs a whole number from 1 to 64, not", argv[i]);
        } else if (strcmp(a, "--carry") == 0 && nx) {
            if (!parse_real(argv[++i], &carry) || !(carry >= 0.0) || !(carry <= 1.0))
                return move_usage(err, "--carry needs a number from 0 to 1, not", argv[i]);
        } else if (strcmp(a, "--sweep") == 0 && nx) {
            if (!parse_count(argv[++i], 1.0, MOVE_MAX_STEPS, &sweep))
                return move_usage(err, "--sweep needs a whole number N >= 1, not", argv[i]);
        } else if (strcmp(a, "--active") == 0 && nx) {
            if (!parse_real(argv[++i], &active) || !(active >= 0.0) || !(active <= 1.0))
                return move_usage(err, "--active needs a tolerance from 0 to 1 (in h), not", argv[i]);
        } else if (strcmp(a, "--full") == 0 && nx) {
            if (!parse_count(argv[++i], 1.0, 1000000.0, &full))
                return move_usage(err, "--full needs a whole number K >= 1, not", argv[i]);
        } else if (strcmp(a, "--squeeze") == 0 && nx) {
            if (!parse_real(argv[++i], &squeeze) || !(squeeze >= 0.0) || !(squeeze <= 1.0))
                return move_usage(err, "--squeeze needs a q from 0 to 1, not", argv[i]);
        } else if (strcmp(a, "--mend") == 0 && nx) {
            if (!parse_real(argv[++i], &mend) || !(mend >= 0.0) || !(mend <= 1.0))
                return move_usage(err, "--mend needs a q from 0 to 1, not", argv[i]);
        } else if (strcmp(a, "--mesh") == 0 && nx) {
            mesh_path = argv[++i];
        } else if (strcmp(a, "-o") == 0 && nx) {
            dir = argv[++i];
        } else if (a[0] == '-') {
            return move_usage(err, "unknown or incomplete option", a);
        } else if (name == NULL) {
            name = a;
        } else {
            return move_usage(err, "unexpected argument", a);
        }
    }
    if (name == NULL) return move_usage(err, "move needs CASE (rmk move --help lists them)", NULL);
    if (rmk_demo_move_find(name, &kind) != RMK_OK) return move_usage(err, "unknown case", name);
    if (!have_steps) return move_usage(err, "move needs --steps N", NULL);
    if (dir == NULL) return move_usage(err, "move needs -o DIR", NULL);
    if (mesh_path != NULL && !meshio_can_write(meshio_format_of(mesh_path)))
        return move_usage(err, "--mesh needs a file ending in .msh, .mesh, .vtk or .svg, not", mesh_path);
    if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
        fprintf(err, "rmk: %s: cannot create the directory: %s\n", dir, strerror(errno));
        return 1;
    }
    n = (size_t)steps;
    bytes = rmk_demo_move_bytes(kind, (rmk_real)scale);
    if (bytes == 0) {
        fprintf(err, "rmk: %s at scale %g: too many vertices for this build\n", name, scale);
        return 1;
    }
    d = calloc(1, sizeof *d);
    buf = calloc(1, bytes + RMK_ARENA_ALIGN);
    if (d == NULL || buf == NULL) {
        fprintf(err, "rmk: out of memory\n");
        ret = 1;
        goto done;
    }
    {
        uintptr_t p = (uintptr_t)buf, al = (p + (RMK_ARENA_ALIGN - 1u)) & ~(uintptr_t)(RMK_ARENA_ALIGN - 1u);
        st = rmk_arena_init(&arena, (void *)al, bytes);
    }
    {
        static const rmk_sdf none = { NULL, NULL }; /* the demo sets its own domain */
        if (st == RMK_OK) st = rmk_mover_defaults(&prm, &none);
    }
    if (substeps > 0.0) prm.max_substeps = (unsigned)substeps;
    if (iters > 0.0) prm.spring_iters = (unsigned)iters;
    if (carry >= 0.0) prm.carry = (rmk_real)carry;
    if (squeeze >= 0.0) prm.squeeze_q = (rmk_real)squeeze;
    if (mend >= 0.0) prm.mend_q = (rmk_real)mend;
    if (sweep > 0.0) prm.sweep_slots = (size_t)sweep;
    if (active >= 0.0) prm.active_tol = (rmk_real)active;
    if (full > 0.0) prm.active_full = (unsigned)full;
    if (st == RMK_OK) st = rmk_demo_move_setup(d, kind, (rmk_real)scale, n, &prm, &arena);
    memset(&warm, 0, sizeof warm);
    if (st == RMK_OK) st = rmk_demo_move_warm_up(d, &warm);
    if (st != RMK_OK) {
        fprintf(err, "rmk: %s: setting the demo up failed: %s\n", name, rmk_status_str(st));
        ret = 1;
        goto done;
    }
    m_steps = d->motion_steps;
    work_bound = rmk_mover_max_units(&d->prm, RMK_DEMO_MOVE_CORNERS, d->max_vertices, d->max_triangles);
    for (k = 0; k <= n; k++) { /* step 0: the initial mesh */
        rmk_mover_report rep;
        size_t crossings = 0;
        int valid;
        memset(&rep, 0, sizeof rep);
        st = RMK_OK;
        if (k > 0) {
            double t0 = now_s();
            st = rmk_demo_move_step(d, budget > 0.0 ? (size_t)budget : RMK_MOVE_NO_BUDGET, &rep);
            t_periods += now_s() - t0;
        }
        valid = rmk_mesh2_check(&d->mesh, NULL) == RMK_OK;
        if (rmk_mesh2_boundary_crossings(&d->mesh, &crossings) != RMK_OK) crossings = 0;
        if (crossings > 0) crossing_steps++;
        refused_total += rep.crossings_refused;
        rmk_mesh2_stats_compute(&d->mesh, &stats);
        if (!valid) invalid++;
        if (st != RMK_OK && st != RMK_E_BUDGET) errors++;
        if ((double)stats.min_q < min_q) {
            min_q = (double)stats.min_q;
            min_q_step = k;
        }
        if (k >= m_steps && recovery < 0 && (double)stats.min_q > MOVE_RECOVER_Q) recovery = (long)(k - m_steps);
        if (stats.vertices > max_vertices) max_vertices = stats.vertices;
        if (k == 0) initial_vertices = stats.vertices;
        if (k > 0) {
            sum_work += (double)rep.work;
            if (rep.work > max_work) max_work = rep.work;
            if (!rep.caught_up) not_caught_up++;
            if (rep.budget_out || rep.deadline_out) budget_outs++;
            if (rep.substeps > max_substeps_used) max_substeps_used = rep.substeps;
        }
        fprintf(out,
                "{\"step\":%zu,\"status\":\"%s\",\"valid\":%s,\"min_q\":%.6f,\"mean_q\":%.6f,\"work\":%zu,"
                "\"vertices\":%zu,\"triangles\":%zu,\"caught_up\":%s,\"substeps\":%zu,\"splits\":%zu,"
                "\"collapses\":%zu,\"flips\":%zu,\"corners_lagging\":%zu,\"budget_out\":%s,"
                "\"crossings_refused\":%zu,\"crossings\":%zu}\n",
                k, status_name(st), valid ? "true" : "false", (double)stats.min_q, (double)stats.mean_q, rep.work,
                stats.vertices, stats.triangles, (k == 0 || rep.caught_up) ? "true" : "false", rep.substeps,
                rep.splits, rep.collapses, rep.flips, rep.corners_lagging, rep.budget_out ? "true" : "false",
                rep.crossings_refused, crossings);
        if (k % (size_t)every == 0 || k == n) {
            if (write_frame(dir, d, err) != 0) {
                ret = 1;
                break;
            }
            frames++;
        }
        if (st != RMK_OK && st != RMK_E_BUDGET) {
            fprintf(err, "rmk: %s: step %zu: the mover failed: %s\n", name, k, rmk_status_str(st));
            break;
        }
        if (!valid) fprintf(err, "rmk: %s: step %zu: the mesh fails its check\n", name, k);
    }
    if (mesh_path != NULL && tool_kmesh_write(&d->mesh, mesh_path, err) != 0) ret = 1;
    fprintf(out,
            "{\"summary\":true,\"case\":\"%s\",\"steps\":%zu,\"scale\":%g,\"h\":%.6g,\"budget\":",
            name, n, scale, (double)d->h);
    if (budget > 0.0) fprintf(out, "%.0f", budget);
    else fputs("null", out);
    fprintf(out,
            ",\"max_substeps\":%u,\"spring_iters\":%u,\"motion_steps\":%zu,\"initial_vertices\":%zu,"
            "\"min_q\":%.6f,\"min_q_step\":%zu,\"final_min_q\":%.6f,\"final_mean_q\":%.6f,\"recovery_steps\":",
            d->prm.max_substeps, d->prm.spring_iters, m_steps, initial_vertices, min_q, min_q_step,
            (double)stats.min_q, (double)stats.mean_q);
    if (recovery >= 0) fprintf(out, "%ld", recovery);
    else fputs("null", out);
    fprintf(out,
            ",\"max_vertices\":%zu,\"capacity\":%zu,\"max_triangles\":%zu,\"invalid\":%zu,"
            "\"crossing_steps\":%zu,\"crossings_refused\":%zu,\"errors\":%zu,"
            "\"warm_up_work\":%zu,\"max_work\":%zu,\"mean_work\":%.1f,\"work_bound\":%zu,\"not_caught_up\":%zu,\"budget_outs\":%zu,"
            "\"max_substeps_used\":%zu,\"time_s\":%.4f,\"time_per_step_us\":%.2f,\"frames\":%zu,"
            "\"hash\":\"0x%08lx\",\"real\":\"%s\",\"index_bits\":%d}\n",
            max_vertices, d->max_vertices, d->max_triangles, invalid, crossing_steps, refused_total, errors,
            warm.work, max_work,
            n ? sum_work / (double)n : 0.0, work_bound, not_caught_up, budget_outs, max_substeps_used, t_periods,
            n ? 1e6 * t_periods / (double)n : 0.0, frames, (unsigned long)rmk_demo_move_hash(&d->mesh),
            RMK_REAL_NAME, RMK_INDEX_BITS);
    if (invalid > 0 || errors > 0) ret = 1;
    rmk_demo_move_end(d);
done:
    free(buf);
    free(d);
    return ret;
}
