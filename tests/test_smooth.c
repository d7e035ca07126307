/*
 * test_smooth.c - one spring iteration (kernel/rmk_smooth.h): it never
 * inverts a triangle, accepts exactly the moves after which the checker
 * passes (against the iteration written down with rmk_mesh2_check as the
 * guard), holds fixed and corner nodes, keeps boundary nodes on phi = 0
 * (also with forward differences, for fewer phi calls), gives the same
 * bits whatever the budget slices, and refuses bad input without touching
 * the mesh.
 */
#include "fixtures.h"
#include "rmk_smooth.h"
#include "rmk_math.h"
#include "rmk_predicates.h"
#include "rmk_project.h"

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

/* The defaults with the square [0, n]^2 (ts_square, its side in *side) as
 * the domain. */
static void ts_square_params(unsigned n, rmk_real *side, rmk_sdf *sdf, rmk_smooth_params *prm)
{
    *side = (rmk_real)n;
    sdf->phi = ts_square;
    sdf->ctx = side;
    rmk_smooth_defaults(prm);
    prm->sdf = sdf;
}

/* The square [0, c]^2 of a ts_disc's c (ts_square's phi), counting calls. */
typedef struct ts_disc ts_disc;
static rmk_real ts_count_square(const rmk_real p[2], void *ctx);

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

/* ------------------------------------------- the iteration by its definition */

#define TS_REF_N 10u /* grid cells per side of the reference tests */
#define TS_REF_V ((TS_REF_N + 1u) * (TS_REF_N + 1u) + TS_REF_N) /* with a slit */
static rmk_real ts_ref_f[2u * TS_REF_V];
static rmk_real ts_ref_xy[2u * TS_REF_V];

/* The size at the midpoint of (a, b), as rmk_smooth.h defines it. */
static rmk_real ts_ref_hmid(const rmk_mesh2 *m, const rmk_smooth_params *prm, rmk_index a,
                            rmk_index b)
{
    rmk_real p[2];
    if (prm->size.fn == NULL) {
        return (m->h[a] + m->h[b]) * RMK_R(0.5);
    }
    p[0] = (m->xy[2u * (size_t)a] + m->xy[2u * (size_t)b]) * RMK_R(0.5);
    p[1] = (m->xy[2u * (size_t)a + 1u] + m->xy[2u * (size_t)b + 1u]) * RMK_R(0.5);
    return prm->size.fn(p, prm->size.ctx);
}

/* Are all triangles with corner v counter-clockwise (exact), found by a
 * scan of every triangle rather than by a fan walk? */
static bool ts_ref_ccw(const rmk_mesh2 *m, rmk_index v)
{
    size_t tt;
    for (tt = 0u; tt < (size_t)m->nt; tt++) { /* nt triangles */
        const rmk_index *c = &m->tri[3u * tt];
        if (c[0] != RMK_NONE && (c[0] == v || c[1] == v || c[2] == v) &&
            rmk_orient2d(&m->xy[2u * (size_t)c[0]], &m->xy[2u * (size_t)c[1]],
                         &m->xy[2u * (size_t)c[2]]) <= 0) {
            return false;
        }
    }
    return true;
}

/* One spring iteration written down from rmk_smooth.h, slowly: the same
 * arithmetic in the same order, but as the guard of each tried move the
 * whole-mesh checker (rmk_mesh2_check) with the vertex put there. *folds
 * counts the tries where every triangle stayed counter-clockwise and the
 * checker still refused (a fan that winds twice). */
static void ts_ref_iteration(rmk_mesh2 *m, const rmk_smooth_params *prm, size_t *folds)
{
    rmk_real sl = RMK_R(0.0);
    rmk_real sh = RMK_R(0.0);
    rmk_real scale;
    size_t e;
    size_t v;
    for (e = 0u; e < 3u * (size_t)m->nt; e++) { /* 3 nt half-edges: the sums */
        rmk_index he = (rmk_index)e;
        rmk_index tw = m->adj[he];
        if (m->tri[3u * (e / 3u)] != RMK_NONE && (tw == RMK_NONE || he < tw)) {
            rmk_index a = rmk_edge_org(m, he);
            rmk_index b = rmk_edge_dest(m, he);
            rmk_real dx = m->xy[2u * (size_t)b] - m->xy[2u * (size_t)a];
            rmk_real dy = m->xy[2u * (size_t)b + 1u] - m->xy[2u * (size_t)a + 1u];
            rmk_real h = ts_ref_hmid(m, prm, a, b);
            sl += dx * dx + dy * dy;
            sh += h * h;
        }
    }
    scale = sh > RMK_R(0.0) ? prm->fscale * rmk_sqrt(sl / sh) : RMK_R(0.0);
    for (v = 0u; v < 2u * (size_t)m->nv; v++) { /* 2 nv force components */
        ts_ref_f[v] = RMK_R(0.0);
    }
    for (e = 0u; e < 3u * (size_t)m->nt; e++) { /* 3 nt half-edges: the forces */
        rmk_index he = (rmk_index)e;
        rmk_index tw = m->adj[he];
        if (m->tri[3u * (e / 3u)] != RMK_NONE && (tw == RMK_NONE || he < tw)) {
            rmk_index a = rmk_edge_org(m, he);
            rmk_index b = rmk_edge_dest(m, he);
            rmk_real dx = m->xy[2u * (size_t)b] - m->xy[2u * (size_t)a];
            rmk_real dy = m->xy[2u * (size_t)b + 1u] - m->xy[2u * (size_t)a + 1u];
            rmk_real l = rmk_sqrt(dx * dx + dy * dy);
            rmk_real l0 = scale * ts_ref_hmid(m, prm, a, b);
            if (l < l0 && l > RMK_R(0.0)) {
                rmk_real c = (l0 - l) / l;
                ts_ref_f[2u * (size_t)b] += c * dx;
                ts_ref_f[2u * (size_t)b + 1u] += c * dy;
                ts_ref_f[2u * (size_t)a] -= c * dx;
                ts_ref_f[2u * (size_t)a + 1u] -= c * dy;
            }
        }
    }
    for (v = 0u; v < (size_t)m->nv; v++) { /* nv vertices: the moves */
        rmk_real *p = &m->xy[2u * v];
        rmk_real q[2];
        rmk_real dx;
        rmk_real dy;
        rmk_real hv;
        bool interior = (m->vflag[v] & RMK_VF_BOUNDARY) == 0u;
        unsigned k;
        if ((m->vflag[v] & (RMK_VF_DELETED | RMK_VF_FIXED | RMK_VF_CORNER)) != 0u) {
            continue;
        }
        hv = prm->size.fn == NULL ? m->h[v] : prm->size.fn(p, prm->size.ctx);
        q[0] = p[0] + prm->dt * ts_ref_f[2u * v];
        q[1] = p[1] + prm->dt * ts_ref_f[2u * v + 1u];
        if (!interior && prm->sdf != NULL) {
            rmk_project_params pp;
            pp.h = hv;
            pp.tol = RMK_R(16.0) * RMK_REAL_EPSILON * (hv + rmk_abs(q[0]) + rmk_abs(q[1]));
            pp.max_iter = prm->project_steps;
            if (rmk_project_point(prm->sdf, q, &pp, q, NULL) != RMK_OK) {
                continue;
            }
        }
        dx = q[0] - p[0];
        dy = q[1] - p[1];
        for (k = 0u; k <= prm->halvings && (dx != RMK_R(0.0) || dy != RMK_R(0.0)); k++) {
            rmk_real old[2];
            bool ok;
            old[0] = p[0];
            old[1] = p[1];
            p[0] = old[0] + dx;
            p[1] = old[1] + dy;
            ok = rmk_abs(p[0]) <= RMK_MESH2_COORD_MAX && rmk_abs(p[1]) <= RMK_MESH2_COORD_MAX &&
                 (!interior || prm->sdf == NULL || prm->sdf->phi(p, prm->sdf->ctx) < RMK_R(0.0));
            if (ok && rmk_mesh2_check(m, NULL) != RMK_OK) {
                *folds += ts_ref_ccw(m, (rmk_index)v) ? 1u : 0u;
                ok = false;
            }
            if (ok) {
                break;
            }
            p[0] = old[0];
            p[1] = old[1];
            dx *= RMK_R(0.5);
            dy *= RMK_R(0.5);
        }
    }
}

/* ts_setup's grid with a slit: along the row y = n/2 from the centre to
 * the right side the vertices are doubled, the triangles below take the
 * copies. The two lips start on top of each other and the tip's fan
 * covers a full turn; springs push the lips across each other, which
 * folds the fans at the tip while every triangle stays counter-clockwise.
 * rmk_mesh2_check sees a fold there when the crossing lip passes the
 * tip's horizontal: the tip is put tip_dy below the lips' row (> 0: the
 * upper lip must come down, < 0: the lower lip must go up). */
static int ts_slit_setup(unsigned n, uint32_t seed, double jitter, double tip_dy)
{
    size_t lo = n / 2u + 1u; /* the doubled columns lo .. n */
    size_t hi = n;
    rmk_rng rng;
    size_t nv0;
    size_t i;
    size_t row = (size_t)(n / 2u) * (n + 1u);
    int st;
    rmk_rng_seed(&rng, seed);
    fx_grid(&fx_a, n, n);
    fx_jitter(&fx_a, n, n, &rng, jitter);
    nv0 = fx_a.nv;
    fx_a.xy[2u * (row + n / 2u) + 1u] = (rmk_real)((double)(n / 2u) - tip_dy);
    for (i = lo; i <= hi; i++) { /* the lips on one row, copies of the slit's vertices */
        fx_a.xy[2u * (row + i) + 1u] = (rmk_real)(n / 2u);
    }
    for (i = lo; i <= hi; i++) {
        size_t c = fx_a.nv++;
        fx_a.xy[2u * c] = fx_a.xy[2u * (row + i)];
        fx_a.xy[2u * c + 1u] = fx_a.xy[2u * (row + i) + 1u];
    }
    for (i = 0u; i < 3u * fx_a.nt; i++) { /* the triangles below the slit row */
        size_t v = (size_t)fx_a.tri[i];
        size_t first = 3u * (i / 3u);
        bool below = fx_a.tri[first] < row || fx_a.tri[first + 1u] < row ||
                     fx_a.tri[first + 2u] < row;
        if (below && v >= row + lo && v <= row + hi) {
            fx_a.tri[i] = (rmk_index)(nv0 + (v - row - lo));
        }
    }
    st = fx_mesh_from(&ts_arena, &ts_mesh, &fx_a, fx_a.nv, fx_a.nt);
    if (st != RMK_OK) {
        return st;
    }
    for (i = 0u; i < fx_a.nv; i++) {
        ts_mesh.h[i] = (rmk_real)(0.5 + 1.5 * rmk_rng_unit(&rng));
    }
    return RMK_OK;
}

/* The guard that rmk_smooth uses (one fan walk for an interior vertex, the
 * counts that can change for a boundary one) accepts exactly the moves
 * after which rmk_mesh2_check passes: with strong pushes (dt up to 1,
 * fscale 2), on the square with its domain, and on slit grids without a
 * domain (the boundary vertices move freely, the lips cross, the fans at
 * the tip fold), rmk_smooth_iteration gives the same bits as the
 * iteration written down with the checker as its guard; and that guard
 * refused folded moves whose triangles all stayed counter-clockwise, so
 * the winding counts were really tested. */
static void test_guard_accepts_exactly_the_moves_the_checker_accepts(rmk_test *t)
{
    static const rmk_real dts[2] = {RMK_R(0.6), RMK_R(1.0)};
    unsigned n = t->quick ? 6u : TS_REF_N;
    rmk_real side = (rmk_real)n;
    rmk_sdf sdf;
    size_t folds = 0u;
    unsigned k;
    sdf.phi = ts_square;
    sdf.ctx = &side;
    for (k = 0u; k < 6u; k++) { /* dt 0.6 / 1; the square with its domain, two slits */
        rmk_smooth_params prm;
        unsigned it;
        int st = k < 2u ? ts_setup(n, 21u + k, 0.3)
                        : ts_slit_setup(n, 21u + k, 0.3, k < 4u ? 0.2 : -0.2);
        if (!RMK_CHECK_INT(t, st, RMK_OK)) {
            return;
        }
        rmk_smooth_defaults(&prm);
        prm.dt = dts[k % 2u];
        prm.fscale = RMK_R(2.0);
        prm.sdf = k < 2u ? &sdf : NULL;
        for (it = 0u; it < (t->quick ? 3u : 6u); it++) {
            size_t i;
            bool same = true;
            for (i = 0u; i < 2u * (size_t)ts_mesh.nv; i++) {
                ts_xy0[i] = ts_mesh.xy[i];
            }
            if (!RMK_CHECK_INT(t, rmk_smooth_iteration(&ts_mesh, &ts_arena, &prm, NULL), RMK_OK)) {
                return;
            }
            for (i = 0u; i < 2u * (size_t)ts_mesh.nv; i++) {
                ts_ref_xy[i] = ts_mesh.xy[i];
                ts_mesh.xy[i] = ts_xy0[i];
            }
            ts_ref_iteration(&ts_mesh, &prm, &folds);
            for (i = 0u; i < 2u * (size_t)ts_mesh.nv; i++) {
                same = same && ts_mesh.xy[i] == ts_ref_xy[i];
            }
            RMK_CHECK(t, same);
            RMK_CHECK_INT(t, rmk_mesh2_check(&ts_mesh, NULL), RMK_OK);
        }
    }
    RMK_CHECK(t, folds > 0u);
}

/* A disc of radius r about (c, c) as a signed distance, counting its calls. */
struct ts_disc {
    rmk_real c;
    rmk_real r;
    size_t calls;
};

static rmk_real ts_disc_phi(const rmk_real p[2], void *ctx)
{
    ts_disc *d = (ts_disc *)ctx;
    rmk_real dx = p[0] - d->c;
    rmk_real dy = p[1] - d->c;
    d->calls++;
    return rmk_sqrt(dx * dx + dy * dy) - d->r;
}

/* ts_setup's grid mapped onto the disc inscribed in the square (each point
 * scaled about the centre by max(|dx|, |dy|) / |d|, so the sides land on
 * the circle); the four corners stay RMK_VF_CORNER. */
static int ts_disc_setup(unsigned n, uint32_t seed, ts_disc *d)
{
    size_t v;
    int st = ts_setup(n, seed, 0.1);
    d->c = (rmk_real)n * RMK_R(0.5);
    d->r = d->c;
    d->calls = 0u;
    for (v = 0u; v < (size_t)ts_mesh.nv && st == RMK_OK; v++) {
        rmk_real *p = &ts_mesh.xy[2u * v];
        rmk_real dx = p[0] - d->c;
        rmk_real dy = p[1] - d->c;
        rmk_real len = rmk_sqrt(dx * dx + dy * dy);
        rmk_real k = len > RMK_R(0.0) ? rmk_max(rmk_abs(dx), rmk_abs(dy)) / len : RMK_R(1.0);
        p[0] = d->c + dx * k;
        p[1] = d->c + dy * k;
    }
    return st == RMK_OK ? rmk_mesh2_check(&ts_mesh, NULL) : st;
}

static rmk_real ts_count_square(const rmk_real p[2], void *ctx)
{
    ts_disc *d = (ts_disc *)ctx;
    d->calls++;
    return ts_square(p, &d->c);
}

/* The largest |phi| over the boundary vertices that may move. */
static rmk_real ts_disc_worst(ts_disc *disc)
{
    rmk_real worst = RMK_R(0.0);
    size_t v;
    for (v = 0u; v < (size_t)ts_mesh.nv; v++) {
        if ((ts_mesh.vflag[v] & (RMK_VF_BOUNDARY | RMK_VF_CORNER)) == RMK_VF_BOUNDARY) {
            worst = rmk_max(worst, rmk_abs(ts_disc_phi(&ts_mesh.xy[2u * v], disc)));
        }
    }
    return worst;
}

/* Forward differences (RMK_SMOOTH_DIFF_FORWARD) on the disc: the same
 * projections as the default central ones (as many, none failed, the mesh
 * valid, the boundary vertices as close to phi = 0 over ten iterations:
 * not exactly on it, a halved move of a boundary vertex ends on a chord)
 * for fewer phi calls: at most 1 + 3 project_steps per projection instead
 * of 1 + 5 project_steps. */
static void test_forward_differences_project_with_fewer_phi_calls(rmk_test *t)
{
    unsigned n = 8u;
    ts_disc disc;
    rmk_sdf sdf;
    rmk_smooth_params prm;
    rmk_smooth_report rep[2];
    size_t calls[2];
    rmk_real worst[2];
    unsigned k;
    sdf.phi = ts_disc_phi;
    sdf.ctx = &disc;
    for (k = 0u; k < 2u; k++) { /* central, forward */
        unsigned it;
        rmk_smooth_defaults(&prm);
        prm.sdf = &sdf;
        prm.project_diff = k == 0u ? RMK_SMOOTH_DIFF_CENTRAL : RMK_SMOOTH_DIFF_FORWARD;
        if (!RMK_CHECK_INT(t, ts_disc_setup(n, 31u, &disc), RMK_OK)) {
            return;
        }
        RMK_CHECK_INT(t, rmk_smooth_iteration(&ts_mesh, &ts_arena, &prm, &rep[k]), RMK_OK);
        calls[k] = disc.calls;
        for (it = 0u; it < 10u; it++) {
            RMK_CHECK_INT(t, rmk_smooth_iteration(&ts_mesh, &ts_arena, &prm, NULL), RMK_OK);
        }
        RMK_CHECK_INT(t, rmk_mesh2_check(&ts_mesh, NULL), RMK_OK);
        worst[k] = ts_disc_worst(&disc);
    }
    RMK_CHECK(t, rep[1].projected > 0u && rep[1].projected == rep[0].projected);
    RMK_CHECK_INT(t, rep[1].project_failed, 0u);
    RMK_CHECK_INT(t, rep[0].project_failed, 0u);
    RMK_CHECK(t, calls[1] < calls[0]);
    /* one phi call per try of an interior vertex, at most 1 + 3 per step of a projection */
    RMK_CHECK(t, calls[1] <= (size_t)ts_mesh.nv * (1u + prm.halvings) +
                                 rep[1].projected * (1u + 3u * prm.project_steps));
    RMK_CHECK(t, worst[1] <= RMK_R(2.0) * worst[0] + RMK_R(16.0) * RMK_REAL_EPSILON * disc.r);
}

/* The disc's phi with its exact gradient (d - c) / |d - c|, counting calls. */
static rmk_real ts_disc_grad(const rmk_real p[2], rmk_real g[2], void *ctx)
{
    ts_disc *d = (ts_disc *)ctx;
    rmk_real dx = p[0] - d->c;
    rmk_real dy = p[1] - d->c;
    rmk_real len = rmk_sqrt(dx * dx + dy * dy);
    d->calls++;
    g[0] = len > RMK_R(0.0) ? dx / len : RMK_R(1.0);
    g[1] = len > RMK_R(0.0) ? dy / len : RMK_R(0.0);
    return len - d->r;
}

/* A gradient function (prm.grad) projects the boundary with one call per
 * Newton step: the same projections as with differences (none failed,
 * every boundary vertex that may move as close to phi = 0), at most
 * project_steps calls of grad per projection and no phi call for
 * them. */
static void test_gradient_projection_needs_one_call_per_step(rmk_test *t)
{
    unsigned n = 8u;
    ts_disc disc;
    ts_disc gdisc;
    rmk_sdf sdf;
    rmk_smooth_params prm;
    rmk_smooth_report rep[2];
    size_t calls[2];
    size_t gcalls = 0u;
    rmk_real worst[2];
    unsigned k;
    sdf.phi = ts_disc_phi;
    for (k = 0u; k < 2u; k++) { /* differences, gradient */
        rmk_smooth_defaults(&prm);
        prm.sdf = &sdf;
        prm.project_diff = RMK_SMOOTH_DIFF_FORWARD;
        if (!RMK_CHECK_INT(t, ts_disc_setup(n, 31u, &disc), RMK_OK)) {
            return;
        }
        gdisc = disc;
        sdf.ctx = &disc;
        if (k == 1u) {
            /* the same disc, its calls counted apart: grad gets sdf.ctx */
            prm.grad = ts_disc_grad;
            sdf.ctx = &gdisc;
        }
        RMK_CHECK_INT(t, rmk_smooth_iteration(&ts_mesh, &ts_arena, &prm, &rep[k]), RMK_OK);
        RMK_CHECK_INT(t, rmk_mesh2_check(&ts_mesh, NULL), RMK_OK);
        calls[k] = k == 0u ? disc.calls : gdisc.calls;
        worst[k] = ts_disc_worst(&disc);
        gcalls = gdisc.calls;
    }
    RMK_CHECK(t, rep[1].projected > 0u && rep[1].projected == rep[0].projected);
    RMK_CHECK_INT(t, rep[1].project_failed, 0u);
    RMK_CHECK(t, calls[1] < calls[0]);
    /* the interior tries call phi of gdisc too (the sdf's ctx): at most
     * 1 + halvings each; the projections at most project_steps each */
    RMK_CHECK(t, gcalls <= (size_t)ts_mesh.nv * (1u + prm.halvings) +
                              rep[1].projected * prm.project_steps);
    RMK_CHECK(t, worst[1] <= RMK_R(2.0) * worst[0] + RMK_R(16.0) * RMK_REAL_EPSILON * disc.r);
}

/* A gradient function whose Newton step never converges (phi 1 and
 * gradient (h, 0) everywhere: each step moves 1 / h to the left, phi
 * stays 1): every projection stops at its cap after exactly project_steps
 * calls (the point after the last step is not evaluated), and the vertex
 * ends where the guard allows, the mesh valid. */
static size_t ts_grad_calls;

static rmk_real ts_grad_never(const rmk_real p[2], rmk_real g[2], void *ctx)
{
    const ts_disc *d = (const ts_disc *)ctx;
    (void)p;
    ts_grad_calls++;
    g[0] = d->r;
    g[1] = RMK_R(0.0);
    return RMK_R(1.0);
}

static void test_gradient_projection_stops_at_its_step_cap(rmk_test *t)
{
    unsigned n = 8u;
    unsigned steps;
    for (steps = 1u; steps <= 3u; steps += 2u) {
        ts_disc disc;
        rmk_sdf sdf;
        rmk_smooth_params prm;
        rmk_smooth_report rep;
        if (!RMK_CHECK_INT(t, ts_disc_setup(n, 31u, &disc), RMK_OK)) {
            return;
        }
        ts_grad_calls = 0u;
        sdf.phi = ts_disc_phi;
        sdf.ctx = &disc;
        rmk_smooth_defaults(&prm);
        prm.sdf = &sdf;
        prm.grad = ts_grad_never;
        prm.project_steps = steps;
        prm.inside = RMK_SMOOTH_INSIDE_NEAR;
        RMK_CHECK_INT(t, rmk_smooth_iteration(&ts_mesh, &ts_arena, &prm, &rep), RMK_OK);
        RMK_CHECK_INT(t, rmk_mesh2_check(&ts_mesh, NULL), RMK_OK);
        RMK_CHECK(t, rep.projected > 0u);
        RMK_CHECK_INT(t, rep.project_failed, 0u);
        /* the point after the last step is not evaluated */
        RMK_CHECK_INT(t, (int64_t)ts_grad_calls, (int64_t)(rep.projected * steps));
    }
}

/* ts_disc_grad, its calls counted in ts_grad_calls instead of the disc's
 * (the disc's count is phi's alone). */
static rmk_real ts_disc_grad_apart(const rmk_real p[2], rmk_real g[2], void *ctx)
{
    ts_disc *d = (ts_disc *)ctx;
    size_t phi_calls = d->calls;
    rmk_real f = ts_disc_grad(p, g, ctx);
    d->calls = phi_calls;
    ts_grad_calls++;
    return f;
}

/* The polish with a gradient (rmk_smooth_vertex_opt_grad, the mover's):
 * one sweep over the disc's vertices with central differences (grad NULL)
 * and one with the disc's exact gradient, from the same mesh. Both keep
 * the mesh valid, never lower its min q and move boundary vertices; with
 * the gradient no boundary vertex calls phi, each calls grad at most
 * RMK_SMOOTH_PROJECT_STEPS times per candidate (4), the sweep makes fewer
 * calls in all and its boundary ends as close to phi = 0. */
static void test_vertex_opt_with_a_gradient_projects_with_fewer_calls(rmk_test *t)
{
    ts_disc disc;
    rmk_sdf sdf;
    size_t calls[2];
    size_t moved_boundary[2];
    rmk_real worst[2];
    unsigned k;
    sdf.phi = ts_disc_phi;
    sdf.ctx = &disc;
    for (k = 0u; k < 2u; k++) { /* differences, gradient */
        rmk_mesh2_stats s0;
        rmk_mesh2_stats s1;
        size_t v;
        if (!RMK_CHECK_INT(t, ts_disc_setup(8u, 41u, &disc), RMK_OK)) {
            return;
        }
        ts_grad_calls = 0u;
        moved_boundary[k] = 0u;
        rmk_mesh2_stats_compute(&ts_mesh, &s0);
        for (v = 0u; v < (size_t)ts_mesh.nv; v++) {
            bool moved = false;
            bool boundary = (ts_mesh.vflag[v] & RMK_VF_BOUNDARY) != 0u;
            size_t phi0 = disc.calls;
            size_t grad0 = ts_grad_calls;
            rmk_sdf_grad_fn grad = k == 0u ? NULL : ts_disc_grad_apart;
            RMK_CHECK_INT(t, rmk_smooth_vertex_opt_grad(&ts_mesh, &sdf, grad, (rmk_index)v,
                                                        RMK_SMOOTH_OPT_ALWAYS, &moved),
                          RMK_OK);
            if (boundary && moved) {
                moved_boundary[k]++;
            }
            if (boundary && k == 1u) {
                RMK_CHECK_INT(t, disc.calls - phi0, 0u);
                RMK_CHECK(t, ts_grad_calls - grad0 <= 4u * RMK_SMOOTH_PROJECT_STEPS);
            }
        }
        RMK_CHECK_INT(t, rmk_mesh2_check(&ts_mesh, NULL), RMK_OK);
        rmk_mesh2_stats_compute(&ts_mesh, &s1);
        RMK_CHECK(t, s1.min_q >= s0.min_q);
        calls[k] = disc.calls + ts_grad_calls;
        worst[k] = ts_disc_worst(&disc);
    }
    RMK_CHECK(t, moved_boundary[0] > 0u && moved_boundary[1] > 0u);
    RMK_CHECK(t, calls[1] < calls[0]);
    RMK_CHECK_INT(t, rmk_smooth_vertex_opt_grad(NULL, &sdf, ts_disc_grad_apart, 0u,
                                                RMK_SMOOTH_OPT_ALWAYS, NULL),
                  RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_smooth_vertex_opt_grad(&ts_mesh, &sdf, ts_disc_grad_apart, ts_mesh.nv,
                                                RMK_SMOOTH_OPT_ALWAYS, NULL),
                  RMK_E_INDEX);
    RMK_CHECK(t, worst[1] <= RMK_R(2.0) * worst[0] + RMK_R(16.0) * RMK_REAL_EPSILON * disc.r);
}

/* RMK_SMOOTH_INSIDE_NEAR on the square (straight sides: an interior
 * vertex can only leave the domain across a boundary edge, so only a
 * vertex with a boundary neighbour can): the same bits as the default
 * test of every interior move, for fewer phi calls. */
static void test_inside_test_near_the_boundary_only_gives_the_same_mesh(rmk_test *t)
{
    unsigned n = 10u;
    rmk_real side = (rmk_real)n;
    rmk_sdf sdf;
    rmk_smooth_params prm;
    size_t calls[2];
    uint32_t bits[2];
    unsigned k;
    for (k = 0u; k < 2u; k++) {
        unsigned it;
        ts_disc sq;
        if (!RMK_CHECK_INT(t, ts_setup(n, 5u, 0.3), RMK_OK)) {
            return;
        }
        sq.c = side; /* the square [0, n]^2, its calls counted */
        sq.r = RMK_R(0.0);
        sq.calls = 0u;
        sdf.phi = ts_count_square;
        sdf.ctx = &sq;
        rmk_smooth_defaults(&prm);
        prm.sdf = &sdf;
        prm.inside = k == 0u ? RMK_SMOOTH_INSIDE_ALL : RMK_SMOOTH_INSIDE_NEAR;
        for (it = 0u; it < 5u; it++) {
            RMK_CHECK_INT(t, rmk_smooth_iteration(&ts_mesh, &ts_arena, &prm, NULL), RMK_OK);
        }
        RMK_CHECK_INT(t, rmk_mesh2_check(&ts_mesh, NULL), RMK_OK);
        calls[k] = sq.calls;
        bits[k] = fx_mesh_hash(&ts_mesh);
    }
    RMK_CHECK(t, bits[0] == bits[1]);
    RMK_CHECK(t, calls[1] < calls[0]);
}

/* A drift (rmk_smooth_set_drift) adds to the candidate of every interior
 * vertex and of no other: with a small drift that no guard halves, each
 * interior vertex ends exactly at (its place without drift) + drift, the
 * boundary, fixed and corner vertices where they end without it. */
static void test_drift_moves_interior_vertices_on_top_of_the_springs(rmk_test *t)
{
    static rmk_real drift[2u * FX_MAX_V];
    unsigned n = 8u;
    rmk_smooth s;
    rmk_smooth_params prm;
    rmk_smooth_report rep[2];
    size_t v;
    size_t moved = 0u;
    bool exact = true;
    unsigned k;
    for (k = 0u; k < 2u; k++) {
        if (!RMK_CHECK_INT(t, ts_setup(n, 9u, 0.1), RMK_OK)) {
            return;
        }
        rmk_smooth_defaults(&prm);
        if (!RMK_CHECK_INT(t, rmk_smooth_begin(&s, &ts_mesh, &ts_arena, &prm), RMK_OK)) {
            return;
        }
        if (k == 1u) {
            for (v = 0u; v < 2u * (size_t)ts_mesh.nv; v++) {
                drift[v] = RMK_R(0.01) * (rmk_real)((v * 7u) % 5u) - RMK_R(0.02);
            }
            RMK_CHECK_INT(t, rmk_smooth_set_drift(&s, drift), RMK_OK);
        }
        RMK_CHECK_INT(t, rmk_smooth_step(&s, RMK_SMOOTH_NO_BUDGET, &rep[k]), RMK_OK);
        RMK_CHECK_INT(t, rmk_smooth_end(&s, &ts_arena), RMK_OK);
        RMK_CHECK_INT(t, rmk_mesh2_check(&ts_mesh, NULL), RMK_OK);
        if (k == 0u) {
            ts_save();
        }
    }
    RMK_CHECK_INT(t, rep[1].shortened, 0u);
    RMK_CHECK_INT(t, rep[1].held, 0u);
    for (v = 0u; v < (size_t)ts_mesh.nv; v++) {
        bool interior = (ts_mesh.vflag[v] & (RMK_VF_BOUNDARY | RMK_VF_FIXED | RMK_VF_CORNER)) == 0u;
        rmk_real ex = interior ? ts_xy0[2u * v] + drift[2u * v] : ts_xy0[2u * v];
        rmk_real ey = interior ? ts_xy0[2u * v + 1u] + drift[2u * v + 1u] : ts_xy0[2u * v + 1u];
        if (ts_mesh.xy[2u * v] != ex || ts_mesh.xy[2u * v + 1u] != ey) {
            exact = false;
        }
        if (interior && (drift[2u * v] != RMK_R(0.0) || drift[2u * v + 1u] != RMK_R(0.0))) {
            moved++;
        }
    }
    RMK_CHECK(t, exact);
    RMK_CHECK(t, moved > 0u);
    RMK_CHECK_INT(t, rmk_smooth_set_drift(NULL, drift), RMK_E_ARG);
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

/* The domain moved over part of the mesh: the square [0, n - 1.5]^2 over
 * the grid [0, n]^2. An interior vertex deep outside (phi > 0.5) has no
 * inside candidate within a spring step; it must still move inwards
 * (phi lower), no inside vertex may leave, and the mesh stays valid. */
static void test_interior_vertices_outside_the_domain_move_inwards(rmk_test *t)
{
    unsigned n = 8u;
    rmk_real side = (rmk_real)n - RMK_R(1.5);
    rmk_real phi0[FX_MAX_V];
    rmk_sdf sdf;
    rmk_smooth_params prm;
    rmk_smooth_report rep;
    size_t deep = 0u;
    size_t inwards = 0u;
    size_t left = 0u;
    size_t v;
    sdf.phi = ts_square;
    sdf.ctx = &side;
    if (!RMK_CHECK_INT(t, ts_setup(n, 21u, 0.1), RMK_OK)) {
        return;
    }
    for (v = 0u; v < (size_t)ts_mesh.nv; v++) {
        phi0[v] = ts_square(&ts_mesh.xy[2u * v], &side);
    }
    rmk_smooth_defaults(&prm);
    prm.sdf = &sdf;
    if (!RMK_CHECK_INT(t, rmk_smooth_iteration(&ts_mesh, &ts_arena, &prm, &rep), RMK_OK)) {
        return;
    }
    RMK_CHECK_INT(t, rmk_mesh2_check(&ts_mesh, NULL), RMK_OK);
    for (v = 0u; v < (size_t)ts_mesh.nv; v++) {
        rmk_real d = ts_square(&ts_mesh.xy[2u * v], &side);
        if ((ts_mesh.vflag[v] & RMK_VF_BOUNDARY) != 0u) {
            continue;
        }
        if (phi0[v] > RMK_R(0.5)) {
            deep++;
            if (d < phi0[v]) {
                inwards++;
            }
        }
        if (phi0[v] < R0_TS && !(d < R0_TS)) {
            left++;
        }
    }
    RMK_CHECK(t, deep > 0u);
    RMK_CHECK(t, inwards > 0u);
    RMK_CHECK(t, rep.rescued >= inwards);
    RMK_CHECK_INT(t, left, 0u);
}

/* The domain's right and top sides moved in by 1 (sizes 0.5 .. 2): with
 * max_boundary_step 0.25 no boundary vertex moves more than 0.25 h(v) in
 * an iteration; without it some do (so the limit is what holds them). */
static void test_boundary_moves_are_limited_to_max_boundary_step(rmk_test *t)
{
    unsigned n = 8u;
    rmk_real side = (rmk_real)n - RMK_R(1.0);
    rmk_sdf sdf;
    rmk_smooth_params prm;
    rmk_smooth_report rep;
    unsigned k;
    sdf.phi = ts_square;
    sdf.ctx = &side;
    for (k = 0u; k < 2u; k++) {
        rmk_real worst = R0_TS;
        size_t v;
        if (!RMK_CHECK_INT(t, ts_setup(n, 22u, 0.1), RMK_OK)) {
            return;
        }
        ts_save();
        rmk_smooth_defaults(&prm);
        prm.sdf = &sdf;
        prm.max_boundary_step = k == 0u ? RMK_R(0.25) : R0_TS;
        if (!RMK_CHECK_INT(t, rmk_smooth_iteration(&ts_mesh, &ts_arena, &prm, &rep), RMK_OK)) {
            return;
        }
        RMK_CHECK_INT(t, rmk_mesh2_check(&ts_mesh, NULL), RMK_OK);
        for (v = 0u; v < (size_t)ts_mesh.nv; v++) {
            rmk_real dx = ts_mesh.xy[2u * v] - ts_xy0[2u * v];
            rmk_real dy = ts_mesh.xy[2u * v + 1u] - ts_xy0[2u * v + 1u];
            rmk_real r = rmk_sqrt(dx * dx + dy * dy) / ts_mesh.h[v];
            if ((ts_mesh.vflag[v] & RMK_VF_BOUNDARY) != 0u && r > worst) {
                worst = r;
            }
        }
        if (k == 0u) {
            RMK_CHECK(t, worst <= RMK_R(0.25) * (RMK_R(1.0) + RMK_R(1e-5)));
            RMK_CHECK(t, rep.boundary_limited > 0u);
        } else {
            RMK_CHECK(t, worst > RMK_R(0.25));
            RMK_CHECK_INT(t, rep.boundary_limited, 0u);
        }
    }
    prm.max_boundary_step = -RMK_R(1.0);
    RMK_CHECK_INT(t, rmk_smooth_iteration(&ts_mesh, &ts_arena, &prm, &rep), RMK_E_ARG);
}

static void test_budget_slices_give_the_same_bits_as_one_call(rmk_test *t)
{
    unsigned n = 6u;
    rmk_real side;
    rmk_sdf sdf;
    rmk_smooth_params prm;
    rmk_smooth s;
    rmk_smooth_report rep;
    uint32_t h_one;
    size_t calls = 0u;
    int st;
    ts_square_params(n, &side, &sdf, &prm);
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
    rmk_real side;
    rmk_sdf sdf;
    rmk_smooth_params prm;
    rmk_smooth s;
    rmk_smooth_report rep;
    rmk_smooth_report rep2;
    size_t e;
    rmk_real sl = RMK_R(0.0);
    rmk_real sh = RMK_R(0.0);
    ts_square_params(n, &side, &sdf, &prm);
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

/* rmk_smooth_set_active: an iteration with all = true moves exactly as a
 * plain one (the same bits) and marks every vertex that moved by more
 * than tol h(v) (NEXT and MOVED) and its neighbours (NEXT), and no vertex
 * that did not move; then an iteration with one vertex ON moves that
 * vertex only, gathers its force over the vertex slots (nv units instead
 * of the 3 nt of the edge sweep, no sums sweep) and takes the scale of
 * the last whole sweep. */
static uint8_t ts_act[FX_MAX_V];
static rmk_real ts_xy1[2u * FX_MAX_V];
static void test_active_set_moves_only_the_on_vertices(rmk_test *t)
{
    unsigned n = 6u;
    rmk_real side;
    rmk_real tol = RMK_R(1e-3);
    rmk_sdf sdf;
    rmk_smooth_params prm;
    rmk_smooth s;
    rmk_smooth_report rep;
    rmk_smooth_report rep2;
    size_t v;
    size_t nv;
    size_t marked = 0u;
    size_t v0 = RMK_NONE;
    bool same = true;
    bool marks = true;
    ts_square_params(n, &side, &sdf, &prm);
    /* the plain iteration */
    if (!RMK_CHECK_INT(t, ts_setup(n, 21u, 0.14), RMK_OK) ||
        !RMK_CHECK_INT(t, rmk_smooth_iteration(&ts_mesh, &ts_arena, &prm, NULL), RMK_OK)) {
        return;
    }
    nv = (size_t)ts_mesh.nv;
    for (v = 0u; v < 2u * nv; v++) {
        ts_xy1[v] = ts_mesh.xy[v];
    }
    /* the same with an active set, every vertex on */
    if (!RMK_CHECK_INT(t, ts_setup(n, 21u, 0.14), RMK_OK)) {
        return;
    }
    ts_save();
    if (!RMK_CHECK_INT(t, rmk_smooth_begin(&s, &ts_mesh, &ts_arena, &prm), RMK_OK)) {
        return;
    }
    for (v = 0u; v < nv; v++) {
        ts_act[v] = 0u;
    }
    RMK_CHECK_INT(t, rmk_smooth_set_active(&s, ts_act, RMK_R(-1.0), true), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_smooth_set_active(&s, ts_act, tol, true), RMK_OK);
    RMK_CHECK_INT(t, rmk_smooth_step(&s, RMK_SMOOTH_NO_BUDGET, &rep), RMK_OK);
    for (v = 0u; v < 2u * nv; v++) {
        same = same && ts_mesh.xy[v] == ts_xy1[v];
    }
    RMK_CHECK(t, same);
    for (v = 0u; v < nv; v++) {
        rmk_real dx = ts_mesh.xy[2u * v] - ts_xy0[2u * v];
        rmk_real dy = ts_mesh.xy[2u * v + 1u] - ts_xy0[2u * v + 1u];
        rmk_real len = rmk_sqrt(dx * dx + dy * dy) / ts_mesh.h[v];
        bool moved = (ts_act[v] & RMK_SMOOTH_ACT_MOVED) != 0u;
        if (len > RMK_R(2.0) * tol) {
            marks = marks && moved;
        }
        if (len == RMK_R(0.0)) {
            marks = marks && !moved;
        }
        if (moved) {
            rmk_index e0 = ts_mesh.vtri[v];
            rmk_index e = e0;
            unsigned k;
            marked++;
            marks = marks && (ts_act[v] & RMK_SMOOTH_ACT_NEXT) != 0u;
            for (k = 0u; k < 64u; k++) { /* the fan */
                marks = marks && (ts_act[rmk_edge_dest(&ts_mesh, e)] & RMK_SMOOTH_ACT_NEXT) != 0u;
                e = rmk_edge_turn_ccw(&ts_mesh, e);
                if (e == RMK_NONE || e == e0) {
                    break;
                }
            }
            if (v0 == RMK_NONE && (ts_mesh.vflag[v] & (RMK_VF_BOUNDARY | RMK_VF_CORNER)) == 0u) {
                v0 = v; /* an interior vertex that moved */
            }
        }
    }
    RMK_CHECK(t, marks);
    RMK_CHECK(t, marked > 0u && v0 != RMK_NONE);
    if (v0 == RMK_NONE) {
        (void)rmk_smooth_end(&s, &ts_arena);
        return;
    }
    /* one vertex on */
    for (v = 0u; v < nv; v++) {
        ts_act[v] = (uint8_t)(v == v0 ? RMK_SMOOTH_ACT_NEXT : 0u);
    }
    ts_save();
    RMK_CHECK_INT(t, rmk_smooth_restart(&s), RMK_OK);
    RMK_CHECK_INT(t, rmk_smooth_set_active(&s, ts_act, tol, false), RMK_OK);
    RMK_CHECK_INT(t, rmk_smooth_step(&s, RMK_SMOOTH_NO_BUDGET, &rep2), RMK_OK);
    same = true;
    for (v = 0u; v < nv; v++) {
        if (v != v0) {
            same = same && ts_mesh.xy[2u * v] == ts_xy0[2u * v] &&
                   ts_mesh.xy[2u * v + 1u] == ts_xy0[2u * v + 1u];
        }
    }
    RMK_CHECK(t, same);
    RMK_CHECK(t, ts_mesh.xy[2u * v0] != ts_xy0[2u * v0] ||
                     ts_mesh.xy[2u * v0 + 1u] != ts_xy0[2u * v0 + 1u]);
    RMK_CHECK(t, (ts_act[v0] & RMK_SMOOTH_ACT_ON) != 0u);
    RMK_CHECK_INT(t, rep2.units, 3u * nv + (size_t)ts_mesh.nt);
    RMK_CHECK(t, rep2.scale == rep.scale);
    RMK_CHECK_INT(t, rmk_mesh2_check(&ts_mesh, NULL), RMK_OK);
    RMK_CHECK_INT(t, rmk_smooth_end(&s, &ts_arena), RMK_OK);
}

/* One part iteration of ts_mesh (after an all one, for the scale) with
 * the ON set `on` (every third vertex slot from 1), in calls of `slice`
 * units; before the force sweep the ON bit of `drop` is cleared, as the
 * mover's mend does; with `list` the ON slots are listed
 * (rmk_smooth_set_active_list). The positions go to out, the report to
 * *rep, the places before the part iteration to ts_xy0. */
static rmk_index ts_on_list[FX_MAX_V];
static rmk_real ts_xy_list[2u * FX_MAX_V];
static void ts_part_run(rmk_test *t, bool list, size_t slice, size_t drop, rmk_real *out,
                        rmk_smooth_report *rep)
{
    unsigned n = 8u;
    rmk_real side;
    rmk_real tol = RMK_R(1e-3);
    rmk_sdf sdf;
    rmk_smooth_params prm;
    rmk_smooth s;
    size_t v;
    size_t k;
    int st = RMK_E_BUDGET;
    ts_square_params(n, &side, &sdf, &prm);
    if (!RMK_CHECK_INT(t, ts_setup(n, 33u, 0.14), RMK_OK) ||
        !RMK_CHECK_INT(t, rmk_smooth_begin(&s, &ts_mesh, &ts_arena, &prm), RMK_OK)) {
        return;
    }
    for (v = 0u; v < (size_t)ts_mesh.nv; v++) {
        ts_act[v] = 0u;
    }
    RMK_CHECK_INT(t, rmk_smooth_set_active(&s, ts_act, tol, true), RMK_OK);
    RMK_CHECK_INT(t, rmk_smooth_step(&s, RMK_SMOOTH_NO_BUDGET, NULL), RMK_OK);
    ts_save(); /* the places before the part iteration */
    for (v = 0u; v < (size_t)ts_mesh.nv; v++) {
        ts_act[v] = (uint8_t)(v % 3u == 1u ? RMK_SMOOTH_ACT_NEXT : 0u);
    }
    RMK_CHECK_INT(t, rmk_smooth_restart(&s), RMK_OK);
    /* the list wants an active set first */
    RMK_CHECK_INT(t, rmk_smooth_set_active_list(&s, ts_on_list), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_smooth_set_active(&s, ts_act, tol, false), RMK_OK);
    RMK_CHECK_INT(t, rmk_smooth_set_active_list(&s, NULL), RMK_E_ARG);
    if (list) {
        RMK_CHECK_INT(t, rmk_smooth_set_active_list(&s, ts_on_list), RMK_OK);
    }
    /* bound: the iteration's units, at least one per call */
    for (k = 0u; k < 100000u && st == RMK_E_BUDGET; k++) {
        if (drop < (size_t)ts_mesh.nv && s.phase == 2 && (ts_act[drop] & RMK_SMOOTH_ACT_ON) != 0u) {
            ts_act[drop] = (uint8_t)(ts_act[drop] & ~RMK_SMOOTH_ACT_ON);
        }
        st = rmk_smooth_step(&s, slice, rep);
        if (k == 0u) {
            /* begun: too late for a list */
            RMK_CHECK_INT(t, rmk_smooth_set_active_list(&s, ts_on_list), RMK_E_ARG);
        }
    }
    RMK_CHECK_INT(t, st, RMK_OK);
    for (v = 0u; v < 2u * (size_t)ts_mesh.nv; v++) {
        out[v] = ts_mesh.xy[v];
    }
    RMK_CHECK_INT(t, rmk_mesh2_check(&ts_mesh, NULL), RMK_OK);
    RMK_CHECK_INT(t, rmk_smooth_end(&s, &ts_arena), RMK_OK);
}

/* rmk_smooth_set_active_list: the part iteration that walks the list of
 * the ON slots moves the same vertices to the same places (the same
 * bits), with the same report and units, as the one that tests every
 * slot's byte, in one call and in calls of a few units; a vertex whose ON
 * bit is cleared after the clear sweep stays where it was in both. */
static void test_active_list_gives_the_same_iteration(rmk_test *t)
{
    static const size_t slices[3] = {RMK_SMOOTH_NO_BUDGET, 7u, 1u};
    unsigned i;
    for (i = 0u; i < 3u; i++) { /* bound: 3 slicings */
        /* ON (40 mod 3 == 1), interior in the 9 x 9 grid; dropped between
         * calls, so not in the one-call run */
        size_t drop = i == 0u ? (size_t)RMK_NONE : 40u;
        rmk_smooth_report a;
        rmk_smooth_report b;
        size_t v;
        size_t moved = 0u;
        bool same = true;
        bool rest = true;
        ts_part_run(t, false, slices[i], drop, ts_xy1, &a);
        ts_part_run(t, true, slices[i], drop, ts_xy_list, &b);
        for (v = 0u; v < 2u * (size_t)ts_mesh.nv; v++) {
            same = same && ts_xy1[v] == ts_xy_list[v];
        }
        RMK_CHECK(t, same);
        RMK_CHECK_INT(t, (int64_t)a.units, (int64_t)b.units);
        RMK_CHECK_INT(t, (int64_t)a.moved, (int64_t)b.moved);
        RMK_CHECK_INT(t, (int64_t)a.edges, (int64_t)b.edges);
        RMK_CHECK(t, a.max_move == b.max_move && a.min_q == b.min_q && a.mean_q == b.mean_q);
        /* ON vertices moved; the others and the dropped one stayed */
        for (v = 0u; v < (size_t)ts_mesh.nv; v++) {
            bool still = ts_xy_list[2u * v] == ts_xy0[2u * v] &&
                         ts_xy_list[2u * v + 1u] == ts_xy0[2u * v + 1u];
            if (v % 3u != 1u || v == drop) {
                rest = rest && still;
            } else if (!still) {
                moved++;
            }
        }
        RMK_CHECK(t, rest);
        RMK_CHECK(t, moved > 0u && moved == b.moved);
    }
}

/* Do all neighbours of v (its fan's other ends) have a bit of mask in
 * their byte (act or vflag)? none? */
static void ts_fan_bits(const uint8_t *bytes, unsigned mask, rmk_index v, bool *all, bool *none)
{
    rmk_index e0 = ts_mesh.vtri[v];
    rmk_index e = e0;
    unsigned k;
    *all = true;
    *none = true;
    for (k = 0u; k < 64u; k++) { /* the fan */
        bool set = (bytes[rmk_edge_dest(&ts_mesh, e)] & mask) != 0u;
        *all = *all && set;
        *none = *none && !set;
        e = rmk_edge_turn_ccw(&ts_mesh, e);
        if (e == RMK_NONE || e == e0) {
            break;
        }
    }
}

/* wake_by_reach: one interior vertex moves alone (the only ON vertex) by
 * L h. For v0, without a boundary neighbour: with tol = L / 2 its
 * neighbours' answer (about dt L = L / 5) stays below tol, so only v0 is
 * marked NEXT; without wake_by_reach its neighbours are too; with
 * tol = L / 10 (dt L above it) they are in both. For v1, next to the
 * boundary, the neighbours are marked at tol = L / 2 with the flag too.
 * The vertex is MOVED each time, and its move is the same in all runs
 * (the flag changes marks only). */
static void test_wake_by_reach_spares_the_neighbours_of_a_short_move(rmk_test *t)
{
    unsigned n = 6u;
    rmk_real side;
    rmk_sdf sdf;
    rmk_smooth_params prm;
    rmk_smooth s;
    rmk_smooth_report rep;
    size_t pick[2] = {RMK_NONE, RMK_NONE}; /* v0: no boundary neighbour; v1: one */
    size_t v;
    size_t nv;
    unsigned which;
    ts_square_params(n, &side, &sdf, &prm);
    RMK_CHECK(t, !prm.wake_by_reach);
    if (!RMK_CHECK_INT(t, ts_setup(n, 21u, 0.14), RMK_OK) ||
        !RMK_CHECK_INT(t, rmk_smooth_begin(&s, &ts_mesh, &ts_arena, &prm), RMK_OK)) {
        return;
    }
    nv = (size_t)ts_mesh.nv;
    /* a whole iteration first: the scale the others take */
    for (v = 0u; v < nv; v++) {
        ts_act[v] = 0u;
    }
    RMK_CHECK_INT(t, rmk_smooth_set_active(&s, ts_act, RMK_R(1e-3), true), RMK_OK);
    RMK_CHECK_INT(t, rmk_smooth_step(&s, RMK_SMOOTH_NO_BUDGET, &rep), RMK_OK);
    for (v = 0u; v < nv; v++) {
        bool all;
        bool far;
        bool near;
        if ((ts_mesh.vflag[v] & (RMK_VF_BOUNDARY | RMK_VF_CORNER)) != 0u) {
            continue;
        }
        ts_fan_bits(ts_mesh.vflag, RMK_VF_BOUNDARY, (rmk_index)v, &all, &far);
        near = !far;
        if (pick[near ? 1u : 0u] == RMK_NONE) {
            pick[near ? 1u : 0u] = v;
        }
    }
    if (!RMK_CHECK(t, pick[0] != RMK_NONE && pick[1] != RMK_NONE)) {
        (void)rmk_smooth_end(&s, &ts_arena);
        return;
    }
    ts_save();
    for (which = 0u; which < 2u; which++) {
        size_t v0 = pick[which];
        rmk_real len = RMK_R(0.0);
        rmk_real xy1[2] = {RMK_R(0.0), RMK_R(0.0)};
        unsigned run;
        /* run 0 measures the move; 1: tol L / 2 with the flag; 2: the
         * same without; 3: tol L / 10 with the flag */
        for (run = 0u; run < 4u; run++) {
            rmk_real tol = run == 0u ? RMK_R(1e-9)
                                     : (run == 3u ? len / RMK_R(10.0) : len / RMK_R(2.0));
            bool all;
            bool none;
            for (v = 0u; v < 2u * nv; v++) {
                ts_mesh.xy[v] = ts_xy0[v];
            }
            for (v = 0u; v < nv; v++) {
                ts_act[v] = (uint8_t)(v == v0 ? RMK_SMOOTH_ACT_NEXT : 0u);
            }
            s.prm.wake_by_reach = run != 2u;
            RMK_CHECK_INT(t, rmk_smooth_restart(&s), RMK_OK);
            RMK_CHECK_INT(t, rmk_smooth_set_active(&s, ts_act, tol, false), RMK_OK);
            RMK_CHECK_INT(t, rmk_smooth_step(&s, RMK_SMOOTH_NO_BUDGET, &rep), RMK_OK);
            if (run == 0u) {
                rmk_real dx = ts_mesh.xy[2u * v0] - ts_xy0[2u * v0];
                rmk_real dy = ts_mesh.xy[2u * v0 + 1u] - ts_xy0[2u * v0 + 1u];
                len = rmk_sqrt(dx * dx + dy * dy) / ts_mesh.h[v0];
                xy1[0] = ts_mesh.xy[2u * v0];
                xy1[1] = ts_mesh.xy[2u * v0 + 1u];
                RMK_CHECK(t, len > RMK_R(1e-6));
                continue;
            }
            RMK_CHECK(t, ts_mesh.xy[2u * v0] == xy1[0] && ts_mesh.xy[2u * v0 + 1u] == xy1[1]);
            RMK_CHECK(t, (ts_act[v0] & (RMK_SMOOTH_ACT_NEXT | RMK_SMOOTH_ACT_MOVED)) ==
                             (RMK_SMOOTH_ACT_NEXT | RMK_SMOOTH_ACT_MOVED));
            ts_fan_bits(ts_act, RMK_SMOOTH_ACT_NEXT, (rmk_index)v0, &all, &none);
            if (run == 1u && which == 0u) {
                RMK_CHECK(t, none);
            } else {
                RMK_CHECK(t, all);
            }
        }
    }
    for (v = 0u; v < 2u * nv; v++) {
        ts_mesh.xy[v] = ts_xy0[v];
    }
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
    RMK_TEST_RUN(t, test_guard_accepts_exactly_the_moves_the_checker_accepts);
    RMK_TEST_RUN(t, test_forward_differences_project_with_fewer_phi_calls);
    RMK_TEST_RUN(t, test_gradient_projection_needs_one_call_per_step);
    RMK_TEST_RUN(t, test_gradient_projection_stops_at_its_step_cap);
    RMK_TEST_RUN(t, test_vertex_opt_with_a_gradient_projects_with_fewer_calls);
    RMK_TEST_RUN(t, test_inside_test_near_the_boundary_only_gives_the_same_mesh);
    RMK_TEST_RUN(t, test_drift_moves_interior_vertices_on_top_of_the_springs);
    RMK_TEST_RUN(t, test_fixed_and_corner_nodes_do_not_move_boundary_stays_on_phi_zero);
    RMK_TEST_RUN(t, test_interior_vertices_outside_the_domain_move_inwards);
    RMK_TEST_RUN(t, test_boundary_moves_are_limited_to_max_boundary_step);
    RMK_TEST_RUN(t, test_budget_slices_give_the_same_bits_as_one_call);
    RMK_TEST_RUN(t, test_lagged_restart_skips_the_sums_sweep);
    RMK_TEST_RUN(t, test_active_set_moves_only_the_on_vertices);
    RMK_TEST_RUN(t, test_active_list_gives_the_same_iteration);
    RMK_TEST_RUN(t, test_wake_by_reach_spares_the_neighbours_of_a_short_move);
    RMK_TEST_RUN(t, test_bad_input_is_refused_and_changes_nothing);
    RMK_TEST_RUN(t, test_forces_take_the_documented_bytes);
}
