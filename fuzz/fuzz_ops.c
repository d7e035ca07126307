/*
 * fuzz_ops.c - libFuzzer target: a sequence of kernel operations decoded
 * from the input on a small valid mesh (a jittered grid), built once per
 * tested configuration (fuzz_ops_f16, fuzz_ops_d32). docs/fuzzing.md.
 *
 * Start: an (nx+1) x (ny+1) grid on [0,nx] x [0,ny], nx, ny in 2..6, the
 * interior vertices jittered by < 0.15 (no triangle can turn), capacities
 * a little above the grid's, h > 0 per vertex, optionally the four corners
 * RMK_VF_CORNER and some vertices RMK_VF_FIXED; the domain (when an
 * operation uses one) is the box, or a disc that does not fit the mesh.
 *
 * Operations (one byte each, then their arguments): split, collapse (with
 * collapse_check first), flip, flip_if, the flip rules, a density pass cut
 * into budgeted steps, a smoothing iteration cut into budgeted steps,
 * gradient limiting of a random field (in place or not), vertex
 * optimisation, boundary projection, setting a size or a flag, measures.
 * Arguments are sometimes out of range on purpose.
 *
 * Properties, after every operation:
 *   - rmk_mesh2_check passes;
 *   - the arena is back at its level (every begin/end pair, every scratch);
 *   - a refused or failed operator (split, collapse, flip, flip_if error,
 *     vertex_opt error, project_mesh error, density/smooth begin error,
 *     gradlimit) leaves the mesh byte for byte unchanged; read-only calls
 *     (collapse_check, flip_wanted_*, measure, stats) never change it;
 *   - collapse returns what collapse_check said (status, why, kept);
 *   - density and smoothing steps return RMK_OK / RMK_E_BUDGET, or a size
 *     error only when a size is bad; bounded number of steps finishes them;
 *   - gradlimit: 0 < h <= h0 and finite at live vertices on success, the
 *     output untouched on error.
 */
#include <math.h>
#include "fuzz_util.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define GMAX 6u
#define MAXV ((GMAX + 1u) * (GMAX + 1u) + 48u)
#define MAXT (2u * GMAX * GMAX + 96u)
#define MAX_OPS 48u

static rmk_real gxy[2u * MAXV];
static rmk_index gtri[3u * MAXT];
static rmk_real field[MAXV], out[MAXV];

typedef struct domain {
    rmk_real w, hgt;    /* box [0,w] x [0,hgt] */
    rmk_real cx, cy, r; /* disc */
} domain;

static rmk_real box_phi(const rmk_real p[2], void *ctx)
{
    const domain *d = (const domain *)ctx;
    rmk_real v = -p[0];
    v = rmk_max(v, p[0] - d->w);
    v = rmk_max(v, -p[1]);
    v = rmk_max(v, p[1] - d->hgt);
    return v;
}

static rmk_real disc_phi(const rmk_real p[2], void *ctx)
{
    const domain *d = (const domain *)ctx;
    rmk_real x = p[0] - d->cx, y = p[1] - d->cy;
    return rmk_sqrt(x * x + y * y) - d->r;
}

/* A size function: finite and > 0 everywhere. */
static rmk_real size_fn(const rmk_real p[2], void *ctx)
{
    const rmk_real *k = (const rmk_real *)ctx;
    return k[0] + k[1] * rmk_abs(p[0]) + k[2] * rmk_abs(p[1]);
}

static rmk_real pick(fuzz_in *in, const double *table, unsigned n)
{
    return (rmk_real)table[fuzz_u8(in) % n];
}

/* Is any live vertex's h not finite or <= 0? */
static int bad_sizes(const rmk_mesh2 *m)
{
    size_t v;
    for (v = 0; v < m->nv; v++)
        if (rmk_mesh2_vertex_live(m, (rmk_index)v) && !(m->h[v] > 0 && isfinite(m->h[v]))) return 1;
    return 0;
}

static size_t level;          /* the arena's fill level between operations */
/* RMK_FUZZ_OPS_SKIP=LIST (letters): s = no smoothing iterations, v = no
 * vertex optimisation, p = no projection; to fuzz past a known finding. */
static const char *skip_ops;
static fuzz_mesh_snap snap;

static void expect_same(const rmk_mesh2 *m, const char *what, int st)
{
    FUZZ_REQUIRE(fuzz_mesh_snap_same(&snap, m), "%s returned %s but changed the mesh", what,
                 rmk_status_str(st));
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const double sizes[] = { 0.25, 0.5, 1.0, 2.0, 0.1, 3.0, 0.0, -1.0, 1e-30, 1e30 };
    fuzz_in in;
    unsigned nx, ny, i, j, ops, mode;
    size_t nv = 0, nt = 0, max_v, max_t, v, bytes;
    unsigned char *buf;
    rmk_arena arena;
    rmk_mesh2 mesh;
    domain dom;
    rmk_sdf box, disc;
    rmk_real sk[3];
    int st;

    if (skip_ops == NULL) {
        skip_ops = getenv("RMK_FUZZ_OPS_SKIP");
        if (skip_ops == NULL) skip_ops = "";
    }
    fuzz_in_init(&in, data, size);
    mode = fuzz_u8(&in);
    nx = 2u + fuzz_u8(&in) % (GMAX - 1u);
    ny = 2u + fuzz_u8(&in) % (GMAX - 1u);
    for (j = 0; j <= ny; j++)
        for (i = 0; i <= nx; i++) {
            v = (size_t)j * (nx + 1u) + i;
            gxy[2 * v] = (rmk_real)i;
            gxy[2 * v + 1] = (rmk_real)j;
            if (i > 0 && i < nx && j > 0 && j < ny) {
                gxy[2 * v] += (rmk_real)((double)(int8_t)fuzz_u8(&in) / 128.0 * 0.14);
                gxy[2 * v + 1] += (rmk_real)((double)(int8_t)fuzz_u8(&in) / 128.0 * 0.14);
            }
        }
    for (j = 0; j < ny; j++)
        for (i = 0; i < nx; i++) {
            rmk_index a = (rmk_index)(j * (nx + 1u) + i), b = (rmk_index)(a + 1u);
            rmk_index c = (rmk_index)(a + nx + 1u), d = (rmk_index)(c + 1u);
            if ((i + j) & 1u) {
                gtri[3 * nt] = a; gtri[3 * nt + 1] = b; gtri[3 * nt + 2] = d; nt++;
                gtri[3 * nt] = a; gtri[3 * nt + 1] = d; gtri[3 * nt + 2] = c; nt++;
            } else {
                gtri[3 * nt] = a; gtri[3 * nt + 1] = b; gtri[3 * nt + 2] = c; nt++;
                gtri[3 * nt] = b; gtri[3 * nt + 1] = d; gtri[3 * nt + 2] = c; nt++;
            }
        }
    nv = (size_t)(nx + 1u) * (ny + 1u);
    max_v = nv + fuzz_u8(&in) % 48u;
    max_t = nt + fuzz_u8(&in) % 96u;

    bytes = RMK_MESH2_BYTES(max_v, max_t) + RMK_MESH2_IMPORT_SCRATCH_BYTES(nv, nt);
    {
        /* Room for the largest pass; with mode bit 0x80 less (the
         * begin calls and gradlimit may then be refused with RMK_E_NOMEM). */
        size_t need = RMK_DENSITY_BYTES(max_v, max_t);
        if (RMK_SMOOTH_BYTES(max_v) > need) need = RMK_SMOOTH_BYTES(max_v);
        if (RMK_GRADLIMIT_SCRATCH_BYTES(max_v) > need) need = RMK_GRADLIMIT_SCRATCH_BYTES(max_v);
        if (RMK_PROJECT_SCRATCH_BYTES(max_v) > need) need = RMK_PROJECT_SCRATCH_BYTES(max_v);
        if (mode & 0x80u) need = need * (fuzz_u8(&in) % 8u) / 8u;
        if (bytes < RMK_MESH2_BYTES(max_v, max_t) + need) bytes = RMK_MESH2_BYTES(max_v, max_t) + need;
    }
    buf = (unsigned char *)malloc(bytes);
    if (buf == NULL) abort();
    memset(buf, 0xA5, bytes);
    FUZZ_REQUIRE(rmk_arena_init(&arena, buf, bytes) == RMK_OK, "arena");
    FUZZ_REQUIRE(rmk_mesh2_init(&mesh, &arena, max_v, max_t) == RMK_OK, "init");
    st = rmk_mesh2_import(&mesh, &arena, gxy, nv, gtri, nt, NULL);
    FUZZ_REQUIRE(st == RMK_OK, "import of the jittered grid: %s", rmk_status_str(st));
    for (v = 0; v < nv; v++) mesh.h[v] = (rmk_real)(0.3 + (double)fuzz_u8(&in) / 255.0 * 2.7);
    if (mode & 1u) {
        mesh.vflag[0] |= RMK_VF_CORNER;
        mesh.vflag[nx] |= RMK_VF_CORNER;
        mesh.vflag[(size_t)ny * (nx + 1u)] |= RMK_VF_CORNER;
        mesh.vflag[nv - 1u] |= RMK_VF_CORNER;
    }
    if (mode & 2u) {
        unsigned k, nf = fuzz_u8(&in) % 4u;
        for (k = 0; k < nf; k++) mesh.vflag[fuzz_u8(&in) % nv] |= RMK_VF_FIXED;
    }
    fuzz_mesh_valid(&mesh, "the start mesh");
    level = rmk_arena_used(&arena);

    dom.w = (rmk_real)nx;
    dom.hgt = (rmk_real)ny;
    dom.cx = (rmk_real)nx / 2;
    dom.cy = (rmk_real)ny / 2;
    dom.r = (rmk_real)(nx < ny ? nx : ny) / 2;
    box.phi = box_phi;
    box.ctx = &dom;
    disc.phi = disc_phi;
    disc.ctx = &dom;
    sk[0] = RMK_R(0.4);
    sk[1] = RMK_R(0.1);
    sk[2] = RMK_R(0.05);

    for (ops = 0; ops < MAX_OPS && fuzz_in_left(&in); ops++) {
        uint8_t op = fuzz_u8(&in);
        const rmk_sdf *sdf = (op & 0x40u) ? ((op & 0x20u) ? &disc : &box) : NULL;
        size_t ne = 3u * (size_t)mesh.max_triangles + 2u;
        rmk_index e = (rmk_index)(fuzz_u16(&in) % ne);
        rmk_op_why why = RMK_WHY_NONE;
        const char *what = "?";
        fuzz_mesh_snap_take(&snap, &mesh);
        if ((op % 13u == 6u && strchr(skip_ops, 's')) || (op % 13u == 8u && strchr(skip_ops, 'v')) ||
            (op % 13u == 9u && strchr(skip_ops, 'p')))
            continue;
        switch (op % 13u) {
        case 0: {
            rmk_index nvx = RMK_NONE;
            what = "split";
            st = rmk_mesh2_split(&mesh, e, sdf, &nvx, &why);
            if (st != RMK_OK) expect_same(&mesh, what, st);
            else FUZZ_REQUIRE(nvx < mesh.nv && rmk_mesh2_vertex_live(&mesh, nvx), "split vertex %u", (unsigned)nvx);
            break;
        }
        case 1: {
            rmk_collapse_dir dir = (rmk_collapse_dir)(fuzz_u8(&in) % 4u);
            rmk_index kc = RMK_NONE, kept = RMK_NONE;
            rmk_op_why wc = RMK_WHY_NONE;
            int sc;
            what = "collapse";
            sc = rmk_mesh2_collapse_check(&mesh, e, dir, &kc, &wc);
            expect_same(&mesh, "collapse_check", sc);
            st = rmk_mesh2_collapse(&mesh, e, dir, &kept, &why);
            FUZZ_REQUIRE(st == sc && why == wc && (st != RMK_OK || kept == kc),
                         "collapse %s/%s kept %u, collapse_check said %s/%s kept %u", rmk_status_str(st),
                         rmk_op_why_str(why), (unsigned)kept, rmk_status_str(sc), rmk_op_why_str(wc),
                         (unsigned)kc);
            if (st != RMK_OK) expect_same(&mesh, what, st);
            else FUZZ_REQUIRE(rmk_mesh2_vertex_live(&mesh, kept), "collapse kept a dead vertex");
            break;
        }
        case 2:
            what = "flip";
            st = rmk_mesh2_flip(&mesh, e, &why);
            if (st != RMK_OK) expect_same(&mesh, what, st);
            break;
        case 3: {
            static const double margins[] = { 0.0, 0.02, 0.2, -1.0 };
            bool flipped = false;
            rmk_flip_rule rule = (rmk_flip_rule)(fuzz_u8(&in) % 3u);
            rmk_real margin = pick(&in, margins, 4u);
            what = "flip_if";
            st = rmk_mesh2_flip_if(&mesh, e, rule, margin, &flipped, &why);
            if (st != RMK_OK || !flipped) expect_same(&mesh, what, st);
            break;
        }
        case 4: {
            bool w1 = false, w2 = false;
            what = "flip_wanted";
            st = rmk_mesh2_flip_wanted_delaunay(&mesh, e, &w1);
            (void)rmk_mesh2_flip_wanted_quality(&mesh, e, RMK_R(0.01), &w2);
            expect_same(&mesh, what, st);
            break;
        }
        case 5: { /* density pass in budgeted steps */
            static const double alphas[] = { 1.5, 1.5, 2.0, 1.2, 0.5, 1e30 };
            static const double betas[] = { 0.5, 0.5, 0.6, 0.25, 0.0, -1.0 };
            rmk_density_options opt;
            rmk_density d;
            rmk_density_report rep;
            size_t budget = 1u + fuzz_u8(&in) % 24u, steps;
            uint8_t how = fuzz_u8(&in);
            what = "density";
            rmk_density_defaults(&opt);
            if (how & 1u) { opt.alpha = pick(&in, alphas, 6u); opt.beta = pick(&in, betas, 6u); }
            if (how & 2u) { opt.size.fn = size_fn; opt.size.ctx = sk; }
            opt.sdf = sdf;
            opt.max_candidates = fuzz_u8(&in) % 12u;
            if (how & 4u) {
                opt.max_visits = (how & 8u) ? 0u : budget;
                st = rmk_density_pass(&mesh, &arena, &opt, &rep);
                FUZZ_REQUIRE(st == RMK_OK || st == RMK_E_BUDGET || st == RMK_E_ARG || st == RMK_E_NOMEM ||
                                 ((st == RMK_E_HRANGE || st == RMK_E_NONFINITE) && !(how & 2u) && bad_sizes(&mesh)),
                             "density_pass: %s", rmk_status_str(st));
                if (st != RMK_OK && st != RMK_E_BUDGET) expect_same(&mesh, "density_pass (begin error)", st);
                break;
            }
            st = rmk_density_begin(&d, &mesh, &arena, &opt);
            if (st != RMK_OK) {
                FUZZ_REQUIRE(st == RMK_E_ARG || st == RMK_E_NOMEM ||
                                 ((st == RMK_E_HRANGE || st == RMK_E_NONFINITE) && bad_sizes(&mesh)),
                             "density_begin: %s", rmk_status_str(st));
                expect_same(&mesh, "density_begin", st);
                break;
            }
            expect_same(&mesh, "density_begin", st);
            for (steps = 0; steps < 100000u; steps++) {
                st = rmk_density_step(&d, budget, &rep);
                if (steps < 32u || steps % 32u == 0u || st != RMK_E_BUDGET) fuzz_mesh_valid(&mesh, "density_step");
                if (st != RMK_E_BUDGET) break;
            }
            FUZZ_REQUIRE(st == RMK_OK && rep.done, "density_step: %s after %zu steps", rmk_status_str(st), steps);
            FUZZ_REQUIRE(rep.visited <= rep.split_candidates + rep.collapse_candidates,
                         "density visited %zu > %zu + %zu candidates", rep.visited, rep.split_candidates,
                         rep.collapse_candidates);
            FUZZ_REQUIRE(rmk_density_end(&d, &arena) == RMK_OK, "density_end");
            break;
        }
        case 6: { /* a smoothing iteration in budgeted steps */
            static const double fscales[] = { 1.2, 1.2, 1.5, 1.01, 3.0 }; /* fscale > 1 */
            static const double dts[] = { 0.2, 0.2, 1.0, 0.05, 0.0 };
            rmk_smooth_params prm;
            rmk_smooth s;
            rmk_smooth_report rep;
            size_t budget = 1u + fuzz_u16(&in) % 256u, steps;
            uint8_t how = fuzz_u8(&in);
            unsigned iters = 1u + (how >> 6), it;
            what = "smooth";
            rmk_smooth_defaults(&prm);
            if (how & 1u) { prm.fscale = pick(&in, fscales, 5u); prm.dt = pick(&in, dts, 5u); }
            if (how & 2u) { prm.halvings = fuzz_u8(&in) % 18u; prm.project_steps = fuzz_u8(&in) % 18u; }
            if (how & 4u) { prm.size.fn = size_fn; prm.size.ctx = sk; }
            if (how & 8u) prm.project_diff = RMK_SMOOTH_DIFF_FORWARD;
            prm.sdf = sdf;
            st = rmk_smooth_begin(&s, &mesh, &arena, &prm);
            if (st != RMK_OK) {
                FUZZ_REQUIRE(st == RMK_E_ARG || st == RMK_E_NOMEM, "smooth_begin: %s", rmk_status_str(st));
                expect_same(&mesh, "smooth_begin", st);
                break;
            }
            expect_same(&mesh, "smooth_begin", st);
            for (it = 0; it < iters; it++) {
                if (it > 0) FUZZ_REQUIRE(rmk_smooth_restart(&s) == RMK_OK, "smooth_restart");
                for (steps = 0; steps < 100000u; steps++) {
                    st = rmk_smooth_step(&s, budget, &rep);
                    if (steps < 32u || steps % 32u == 0u || st != RMK_E_BUDGET) fuzz_mesh_valid(&mesh, "smooth_step");
                    if (st != RMK_E_BUDGET) break;
                }
                if (st == RMK_E_HRANGE || st == RMK_E_NONFINITE) {
                    FUZZ_REQUIRE(!(how & 4u) && bad_sizes(&mesh), "smooth_step: %s with good sizes",
                                 rmk_status_str(st));
                    break;
                }
                FUZZ_REQUIRE(st == RMK_OK, "smooth_step: %s after %zu steps", rmk_status_str(st), steps);
                FUZZ_REQUIRE(rep.min_q >= 0 && rep.min_q <= rep.mean_q + RMK_R(1e-5) && rep.mean_q <= RMK_R(1.00001),
                             "smooth report min_q %.9g mean_q %.9g", (double)rep.min_q, (double)rep.mean_q);
            }
            FUZZ_REQUIRE(rmk_smooth_end(&s, &arena) == RMK_OK, "smooth_end");
            break;
        }
        case 7: { /* gradient limiting of a random field */
            static const double gs[] = { 0.3, 0.3, 0.05, 2.0, 0.0, -1.0 };
            rmk_gradlimit_options opt;
            rmk_gradlimit_report rep;
            uint8_t how = fuzz_u8(&in);
            int inplace = (how & 1u) != 0u, badh = 0;
            rmk_real *h0 = inplace ? mesh.h : field, *ho = inplace ? mesh.h : out;
            what = "gradlimit";
            rmk_gradlimit_defaults(&opt, pick(&in, gs, 6u));
            opt.method = (rmk_gradlimit_method)(fuzz_u8(&in) % 4u);
            if (how & 2u) opt.max_reopen = fuzz_u8(&in) % 4u;
            if (how & 4u) opt.max_pops = fuzz_u8(&in) % 64u;
            if (!inplace) {
                for (v = 0; v < mesh.nv; v++) {
                    uint8_t b = fuzz_u8(&in);
                    field[v] = b < 250u ? (rmk_real)(0.05 + (double)b / 25.0) : pick(&in, sizes, 10u);
                    out[v] = RMK_R(-7.0);
                }
            }
            for (v = 0; v < mesh.nv; v++)
                if (rmk_mesh2_vertex_live(&mesh, (rmk_index)v) && !(h0[v] > 0)) badh = 1;
            {
                rmk_real keep[MAXV];
                memcpy(keep, h0, mesh.nv * sizeof(rmk_real));
                st = rmk_gradlimit_run(&mesh, &arena, &opt, h0, ho, &rep);
                if (st == RMK_OK) {
                    for (v = 0; v < mesh.nv; v++) {
                        if (!rmk_mesh2_vertex_live(&mesh, (rmk_index)v)) continue;
                        FUZZ_REQUIRE(ho[v] > 0 && ho[v] <= keep[v] && isfinite(ho[v]),
                                     "gradlimit v %zu h0 %.9g h %.9g", v, (double)keep[v], (double)ho[v]);
                    }
                    FUZZ_REQUIRE(!badh, "gradlimit accepted h0 <= 0");
                } else {
                    FUZZ_REQUIRE(st == RMK_E_ARG || st == RMK_E_NOMEM || st == RMK_E_BUDGET,
                                 "gradlimit on a valid mesh: %s", rmk_status_str(st));
                    if (inplace) expect_same(&mesh, "gradlimit (in place)", st);
                    else
                        for (v = 0; v < mesh.nv; v++)
                            FUZZ_REQUIRE(out[v] == RMK_R(-7.0), "gradlimit error wrote h[%zu]", v);
                }
                if (!inplace || st != RMK_OK) expect_same(&mesh, what, st);
            }
            break;
        }
        case 8: {
            rmk_index vx = (rmk_index)(fuzz_u16(&in) % ((size_t)mesh.max_vertices + 2u));
            bool moved = false;
            what = "smooth_vertex_opt";
            st = rmk_smooth_vertex_opt(&mesh, sdf, vx, &moved);
            if (st != RMK_OK || !moved) expect_same(&mesh, what, st);
            break;
        }
        case 9: {
            rmk_project_params prm;
            rmk_project_mesh_report rep;
            what = "project_mesh";
            prm.h = RMK_R(1.0);
            prm.tol = RMK_R(1e-6);
            prm.max_iter = 1u + fuzz_u8(&in) % 8u;
            st = rmk_project_mesh(&mesh, sdf ? sdf : &disc, &prm, &arena, &rep);
            if (st != RMK_OK) expect_same(&mesh, what, st);
            break;
        }
        case 10: { /* a size at a vertex */
            size_t vx = fuzz_u8(&in) % mesh.nv;
            what = "set h";
            mesh.h[vx] = pick(&in, sizes, 10u);
            break;
        }
        case 11: { /* toggle a flag */
            size_t vx = fuzz_u8(&in) % mesh.nv;
            what = "set flag";
            if (rmk_mesh2_vertex_live(&mesh, (rmk_index)vx))
                mesh.vflag[vx] ^= (op & 0x80u) ? RMK_VF_CORNER : RMK_VF_FIXED;
            break;
        }
        default: {
            rmk_density_options opt;
            rmk_density_stats ds;
            rmk_mesh2_stats ms;
            if ((op & 0x80u) != 0u) { /* the notch fill at e's origin */
                rmk_index tt = RMK_NONE;
                what = "fill_notch";
                st = rmk_mesh2_fill_notch(&mesh, e, &tt, &why);
                if (st != RMK_OK) expect_same(&mesh, what, st);
                else FUZZ_REQUIRE(rmk_mesh2_triangle_live(&mesh, tt), "fill made a dead triangle %u", (unsigned)tt);
                break;
            }
            what = "measure";
            rmk_density_defaults(&opt);
            (void)rmk_density_measure(&mesh, &opt, &ds);
            st = rmk_mesh2_stats_compute(&mesh, &ms);
            FUZZ_REQUIRE(st == RMK_OK, "stats: %s", rmk_status_str(st));
            expect_same(&mesh, what, st);
            break;
        }
        }
        fuzz_mesh_valid(&mesh, what);
        FUZZ_REQUIRE(rmk_arena_used(&arena) == level, "%s left %zu bytes in the arena (level %zu)", what,
                     rmk_arena_used(&arena), level);
    }
    fuzz_mesh_snap_free(&snap);
    free(buf);
    return 0;
}
