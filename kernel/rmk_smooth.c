/* rmk_smooth.c - one spring iteration (see rmk_smooth.h). */
#include "rmk_smooth.h"
#include "rmk_slots.h"
#include "rmk_math.h"
#include "rmk_predicates.h"
#include "rmk_project.h"

#define R0 RMK_R(0.0)

enum { PH_CLEAR = 0, PH_SUMS = 1, PH_FORCES = 2, PH_MOVE = 3, PH_QUALITY = 4, PH_DONE = 5 };

int rmk_smooth_defaults(rmk_smooth_params *prm)
{
    if (prm == NULL) {
        return RMK_E_ARG;
    }
    prm->fscale = RMK_SMOOTH_FSCALE;
    prm->dt = RMK_SMOOTH_DT;
    prm->halvings = RMK_SMOOTH_HALVINGS;
    prm->project_steps = RMK_SMOOTH_PROJECT_STEPS;
    prm->project_diff = RMK_SMOOTH_DIFF_CENTRAL;
    prm->inside = RMK_SMOOTH_INSIDE_ALL;
    prm->grad = NULL;
    prm->max_boundary_step = R0;
    prm->boundary_ok = NULL;
    prm->boundary_ctx = NULL;
    prm->wake_by_reach = false;
    prm->size.fn = NULL;
    prm->size.ctx = NULL;
    prm->sdf = NULL;
    return RMK_OK;
}

static bool params_ok(const rmk_smooth_params *p)
{
    return rmk_isfinite(p->fscale) && p->fscale > RMK_R(1.0) && rmk_isfinite(p->dt) &&
           p->dt > R0 && p->dt <= RMK_R(1.0) && p->halvings <= RMK_SMOOTH_MAX_HALVINGS &&
           p->project_steps >= 1u && p->project_steps <= RMK_PROJECT_MAX_ITER &&
           (p->project_diff == RMK_SMOOTH_DIFF_CENTRAL ||
            p->project_diff == RMK_SMOOTH_DIFF_FORWARD) &&
           (p->inside == RMK_SMOOTH_INSIDE_ALL || p->inside == RMK_SMOOTH_INSIDE_NEAR) &&
           rmk_isfinite(p->max_boundary_step) && p->max_boundary_step >= R0 &&
           (p->sdf == NULL || p->sdf->phi != NULL);
}

static void report_clear(rmk_smooth_report *r)
{
    r->edges = 0u;
    r->pushing = 0u;
    r->moved = 0u;
    r->shortened = 0u;
    r->held = 0u;
    r->rescued = 0u;
    r->boundary_limited = 0u;
    r->projected = 0u;
    r->project_failed = 0u;
    r->triangles = 0u;
    r->scale = R0;
    r->max_move = R0;
    r->max_moved = R0;
    r->max_boundary = R0;
    r->min_q = R0;
    r->mean_q = R0;
    r->index = 0u;
    r->units = 0u;
}

static void report_copy(rmk_smooth_report *dst, const rmk_smooth_report *src)
{
    /* Field by field: a struct assignment may become a memcpy call. */
    dst->edges = src->edges;
    dst->pushing = src->pushing;
    dst->moved = src->moved;
    dst->shortened = src->shortened;
    dst->held = src->held;
    dst->rescued = src->rescued;
    dst->boundary_limited = src->boundary_limited;
    dst->projected = src->projected;
    dst->project_failed = src->project_failed;
    dst->triangles = src->triangles;
    dst->scale = src->scale;
    dst->max_move = src->max_move;
    dst->max_moved = src->max_moved;
    dst->max_boundary = src->max_boundary;
    dst->min_q = src->min_q;
    dst->mean_q = src->mean_q;
    dst->index = src->index;
    dst->units = src->units;
}

/* A size value must be finite and > 0. The common case first: a value in
 * (0, RMK_REAL_MAX] is both (NaN fails either comparison), two
 * comparisons; only a bad value tells which status. */
/* A vertex size that needs no status test where two are averaged: in
 * (0, RMK_REAL_MAX / 2], so finite and > 0, the sum of two cannot
 * overflow and half of it cannot vanish: edge_size's h, status RMK_OK.
 * The sweeps' common case (sweep_edges, sweep_gather). */
static inline bool size_plain(rmk_real h)
{
    return h > R0 && h <= RMK_REAL_MAX * RMK_R(0.5);
}

static inline int size_ok(rmk_real h)
{
    if (h > R0 && h <= RMK_REAL_MAX) {
        return RMK_OK;
    }
    if (!rmk_isfinite(h)) {
        return RMK_E_NONFINITE;
    }
    return RMK_E_HRANGE;
}


/* Finite and within RMK_MESH2_COORD_MAX (false for NaN and infinities). */
static bool coord_ok(rmk_real x)
{
    return x <= RMK_MESH2_COORD_MAX && x >= -RMK_MESH2_COORD_MAX;
}

int rmk_smooth_restart_lagged(rmk_smooth *s)
{
    int st = rmk_smooth_restart(s);
    if (st == RMK_OK && s->next_scale > R0) {
        s->lagged = true;
    }
    return st;
}

int rmk_smooth_set_drift(rmk_smooth *s, const rmk_real *drift)
{
    if (s == NULL || s->mesh == NULL || s->force == NULL) {
        return RMK_E_ARG;
    }
    s->drift = drift;
    return RMK_OK;
}

int rmk_smooth_set_active(rmk_smooth *s, uint8_t *act, rmk_real tol, bool all)
{
    if (s == NULL || s->mesh == NULL || s->force == NULL || act == NULL ||
        s->phase != PH_CLEAR || s->cursor != 0u || !rmk_isfinite(tol) || tol < R0) {
        return RMK_E_ARG;
    }
    s->act = act;
    s->act_tol = tol;
    s->act_all = all || !(s->next_scale > R0); /* no whole scale yet: an all iteration */
    if (!s->act_all) {
        s->lagged = true; /* the scale of the last whole force sweep */
    }
    return RMK_OK;
}

int rmk_smooth_set_active_list(rmk_smooth *s, rmk_index *list)
{
    if (s == NULL || s->mesh == NULL || s->force == NULL || list == NULL || s->act == NULL ||
        s->phase != PH_CLEAR || s->cursor != 0u) {
        return RMK_E_ARG;
    }
    s->on_list = list;
    s->n_on = 0u;
    s->on_at = 0u;
    return RMK_OK;
}

/* The next ON slot at or after v and before `to` of a part iteration
 * (act not all): from the list (on_list, its cursor *at past the entry
 * returned, n entries), or by testing each slot's byte; `to` when there
 * is none. A listed slot whose ON bit was cleared since is passed. */
static inline size_t next_on(const uint8_t *act, const rmk_index *list, size_t n, size_t *at,
                             size_t v, size_t to)
{
    if (list != NULL) {
        size_t k = *at;
        /* bound: n entries in all over the sweep (k only grows) */
        while (k < n) {
            size_t w = (size_t)list[k];
            if (w >= to) {
                break;
            }
            k++;
            if (w >= v && (act[w] & RMK_SMOOTH_ACT_ON) != 0u) {
                *at = k;
                return w;
            }
        }
        *at = k;
        return to;
    }
    {
        size_t u = v;
        while (u < to && (act[u] & RMK_SMOOTH_ACT_ON) == 0u) { /* bound: to - v slots */
            u++;
        }
        return u;
    }
}

/* Marks v and its neighbours NEXT (an active-set move above tol); at most
 * RMK_OPS_MAX_DEGREE + 1 vertices. */
static void act_mark_star(const rmk_mesh2 *m, uint8_t *act, size_t v)
{
    const rmk_index *tri = m->tri; /* in locals: the byte stores may alias m */
    const rmk_index *adj = m->adj;
    size_t e0 = (size_t)m->vtri[v];
    size_t e = e0;
    unsigned k;
    act[v] = (uint8_t)(act[v] | RMK_SMOOTH_ACT_NEXT | RMK_SMOOTH_ACT_MOVED);
    for (k = 0u; k < RMK_OPS_MAX_DEGREE; k++) { /* bound: RMK_OPS_MAX_DEGREE triangles */
        size_t i = e % 3u;
        size_t ep = i == 0u ? e + 2u : e - 1u; /* the half-edge into v */
        size_t w = (size_t)tri[i == 2u ? e - 2u : e + 1u];
        size_t n = (size_t)adj[ep];
        act[w] = (uint8_t)(act[w] | RMK_SMOOTH_ACT_NEXT);
        if (n == (size_t)RMK_NONE) {
            w = (size_t)tri[ep]; /* a boundary fan's last neighbour */
            act[w] = (uint8_t)(act[w] | RMK_SMOOTH_ACT_NEXT);
            return;
        }
        if (n == e0) {
            return;
        }
        e = n;
    }
}

int rmk_smooth_skip_quality(rmk_smooth *s)
{
    if (s == NULL || s->mesh == NULL || s->force == NULL) {
        return RMK_E_ARG;
    }
    s->no_quality = true;
    return RMK_OK;
}

int rmk_smooth_restart(rmk_smooth *s)
{
    if (s == NULL || s->mesh == NULL || s->force == NULL) {
        return RMK_E_ARG;
    }
    s->lagged = false;
    s->no_quality = false;
    s->drift = NULL;
    s->act = NULL;
    s->act_tol = R0;
    s->act_all = true;
    s->on_list = NULL;
    s->n_on = 0u;
    s->on_at = 0u;
    s->phase = PH_CLEAR;
    s->cursor = 0u;
    s->sum_l2 = R0;
    s->sum_h2 = R0;
    s->sum_q = R0;
    report_clear(&s->report);
    return RMK_OK;
}

int rmk_smooth_begin(rmk_smooth *s, rmk_mesh2 *mesh, rmk_arena *arena,
                     const rmk_smooth_params *prm)
{
    size_t mark;
    rmk_real *f;
    if (s == NULL || mesh == NULL || arena == NULL || prm == NULL || !params_ok(prm)) {
        return RMK_E_ARG;
    }
    if (mesh->nv > mesh->max_vertices || mesh->nt > mesh->max_triangles) {
        return RMK_E_INVALID;
    }
    mark = rmk_arena_mark(arena);
    f = (rmk_real *)rmk_arena_alloc(arena, RMK_SMOOTH_BYTES(mesh->max_vertices), RMK_ARENA_ALIGN);
    if (f == NULL) {
        return RMK_E_NOMEM;
    }
    s->mesh = mesh;
    s->prm.fscale = prm->fscale;
    s->prm.dt = prm->dt;
    s->prm.halvings = prm->halvings;
    s->prm.project_steps = prm->project_steps;
    s->prm.project_diff = prm->project_diff;
    s->prm.inside = prm->inside;
    s->prm.grad = prm->grad;
    s->prm.max_boundary_step = prm->max_boundary_step;
    s->prm.boundary_ok = prm->boundary_ok;
    s->prm.boundary_ctx = prm->boundary_ctx;
    s->prm.wake_by_reach = prm->wake_by_reach;
    s->prm.size.fn = prm->size.fn;
    s->prm.size.ctx = prm->size.ctx;
    s->prm.sdf = prm->sdf;
    s->force = f;
    s->arena_mark = mark;
    s->next_scale = R0;
    return rmk_smooth_restart(s);
}

int rmk_smooth_end(rmk_smooth *s, rmk_arena *arena)
{
    int st;
    if (s == NULL || arena == NULL || s->force == NULL) {
        return RMK_E_ARG;
    }
    st = rmk_arena_rollback(arena, s->arena_mark);
    s->force = NULL;
    return st;
}

/* phi's gradient at x by forward differences from d = phi(x): g[i] =
 * (phi(x + delta e_i) - d) / (the real distance of the two points);
 * false when a value is not finite or a step vanishes in rounding. Two
 * phi calls. */
static bool forward_gradient(const rmk_sdf *sdf, const rmk_real x[2], rmk_real d, rmk_real delta,
                             rmk_real g[2])
{
    rmk_real y[2];
    rmk_real fx;
    rmk_real fy;
    rmk_real sx;
    rmk_real sy;
    y[0] = x[0] + delta;
    y[1] = x[1];
    fx = sdf->phi(y, sdf->ctx);
    sx = y[0] - x[0]; /* the real distance of the two points */
    y[0] = x[0];
    y[1] = x[1] + delta;
    fy = sdf->phi(y, sdf->ctx);
    sy = y[1] - x[1];
    if (!rmk_isfinite(fx) || !rmk_isfinite(fy) || !(sx > R0) || !(sy > R0)) {
        return false;
    }
    g[0] = (fx - d) / sx;
    g[1] = (fy - d) / sy;
    return true;
}

/* Newton's method on phi as rmk_project_point (same step sqrt(eps) h,
 * same stop |phi| <= tol, at most max_iter steps, the same failures), the
 * gradient by forward differences (phi(x + delta e_i) - phi(x)) / (the
 * real distance of the two points), phi(x) being the value the step
 * needs anyway: at most 1 + 3 max_iter phi calls instead of 1 + 5
 * max_iter. Exact for a phi that is linear near x (a straight side);
 * otherwise the gradient's error is O(delta |phi''|) instead of
 * O(delta^2), next to the rounding error of phi / delta that both have.
 * q is written only on success. */
static bool project_forward(const rmk_sdf *sdf, rmk_real q[2], rmk_real h, rmk_real tol,
                            unsigned max_iter)
{
    rmk_real delta = rmk_sqrt(RMK_REAL_EPSILON) * h;
    rmk_real x[2];
    rmk_real d;
    unsigned k;
    x[0] = q[0];
    x[1] = q[1];
    if (!rmk_isfinite(x[0]) || !rmk_isfinite(x[1]) || !rmk_isfinite(tol)) {
        return false;
    }
    d = sdf->phi(x, sdf->ctx);
    k = 0u;
    while (k < max_iter && rmk_isfinite(d) && rmk_abs(d) > tol) { /* bound: max_iter steps */
        rmk_real g[2];
        rmk_real gx;
        rmk_real gy;
        rmk_real g2;
        if (!forward_gradient(sdf, x, d, delta, g)) {
            return false;
        }
        gx = g[0];
        gy = g[1];
        g2 = gx * gx + gy * gy;
        if (!(g2 > R0) || !rmk_isfinite(g2)) {
            return false;
        }
        x[0] -= d * gx / g2;
        x[1] -= d * gy / g2;
        if (!rmk_isfinite(x[0]) || !rmk_isfinite(x[1])) {
            return false;
        }
        d = sdf->phi(x, sdf->ctx);
        k++;
    }
    if (!rmk_isfinite(d)) {
        return false;
    }
    q[0] = x[0];
    q[1] = x[1];
    return true;
}

/* Newton's method on phi with the gradient from grad (one call per step,
 * with sdf's ctx): the same stop |phi| <= tol and at most max_iter steps
 * as the others, but the point after the last allowed step is not
 * evaluated (no further step could use it): at most max_iter calls, so
 * one step (exact for a true distance: p - phi grad phi is the nearest
 * boundary point) is one call. q is written only on success. */
static bool project_grad(rmk_sdf_grad_fn grad, const rmk_sdf *sdf, rmk_real q[2], rmk_real tol,
                         unsigned max_iter)
{
    rmk_real x[2];
    rmk_real g[2];
    rmk_real d;
    unsigned k;
    x[0] = q[0];
    x[1] = q[1];
    if (!rmk_isfinite(x[0]) || !rmk_isfinite(x[1]) || !rmk_isfinite(tol)) {
        return false;
    }
    d = grad(x, g, sdf->ctx);
    k = 0u;
    while (k < max_iter && rmk_isfinite(d) && rmk_abs(d) > tol) { /* bound: max_iter steps */
        rmk_real g2 = g[0] * g[0] + g[1] * g[1];
        if (!(g2 > R0) || !rmk_isfinite(g2)) {
            return false;
        }
        x[0] -= d * g[0] / g2;
        x[1] -= d * g[1] / g2;
        if (!rmk_isfinite(x[0]) || !rmk_isfinite(x[1])) {
            return false;
        }
        k++;
        if (k == max_iter) {
            break; /* the last step is not evaluated: nothing would follow it */
        }
        d = grad(x, g, sdf->ctx);
    }
    if (!rmk_isfinite(d)) {
        return false;
    }
    q[0] = x[0];
    q[1] = x[1];
    return true;
}

/* Projects the candidate q of boundary vertex v (size hv) onto phi = 0;
 * returns false when the projection failed. */
static bool project_candidate(rmk_smooth *s, rmk_real hv, rmk_real q[2])
{
    rmk_project_params pp;
    rmk_project_result res;
    pp.h = hv;
    /* |phi| down to a few ulps of the coordinates and of h. */
    pp.tol = RMK_R(16.0) * RMK_REAL_EPSILON * (hv + rmk_abs(q[0]) + rmk_abs(q[1]));
    pp.max_iter = s->prm.project_steps;
    if (s->prm.grad != NULL) {
        if (!project_grad(s->prm.grad, s->prm.sdf, q, pp.tol, pp.max_iter)) {
            return false;
        }
    } else if (s->prm.project_diff == RMK_SMOOTH_DIFF_FORWARD) {
        if (!project_forward(s->prm.sdf, q, pp.h, pp.tol, pp.max_iter)) {
            return false;
        }
    } else if (rmk_project_point(s->prm.sdf, q, &pp, q, &res) != RMK_OK) {
        return false;
    }
    s->report.projected++;
    return true;
}

/* An interior vertex at p (size hv) whose candidate is not inside: if p
 * itself is not inside either (phi(p) >= 0: the domain moved over it),
 * *limit = phi(p), (*dx, *dy) = the move to RMK_SMOOTH_RESCUE_DEPTH hv
 * inside the boundary along -grad phi (one Newton step to phi = -depth hv:
 * prm.grad once, or phi at two more points for forward differences) and
 * true. false (nothing written) when p is inside, or on a non-finite value
 * or a zero gradient. */
static bool rescue_candidate(const rmk_smooth *s, const rmk_real p[2], rmk_real hv,
                             rmk_real *limit, rmk_real *dx, rmk_real *dy)
{
    const rmk_sdf *sdf = s->prm.sdf;
    rmk_real x[2];
    rmk_real g[2];
    rmk_real d;
    rmk_real g2;
    rmk_real t;
    x[0] = p[0];
    x[1] = p[1];
    if (s->prm.grad != NULL) {
        d = s->prm.grad(x, g, sdf->ctx);
    } else {
        d = sdf->phi(x, sdf->ctx);
        if (!(d >= R0) || !rmk_isfinite(d) ||
            !forward_gradient(sdf, x, d, rmk_sqrt(RMK_REAL_EPSILON) * hv, g)) {
            return false; /* inside (no gradient needed), or no gradient */
        }
    }
    if (!(d >= R0) || !rmk_isfinite(d)) {
        return false; /* inside: the candidate's own halvings decide */
    }
    g2 = g[0] * g[0] + g[1] * g[1];
    if (!(g2 > R0) || !rmk_isfinite(g2)) {
        return false;
    }
    t = (d + RMK_SMOOTH_RESCUE_DEPTH * hv) / g2;
    if (!rmk_isfinite(t) || !rmk_isfinite(t * g[0]) || !rmk_isfinite(t * g[1])) {
        return false;
    }
    *limit = d;
    *dx = -t * g[0];
    *dy = -t * g[1];
    return true;
}

/* The moves of the vertex slots [from, to) (phase PH_MOVE); *next is the
 * first slot not done. The parameters and the report's counters live in
 * locals for the sweep. */
static int sweep_move(rmk_smooth *s, size_t from, size_t to, size_t *next)
{
    rmk_mesh2 *m = s->mesh;
    const rmk_sdf *sdf = s->prm.sdf;
    rmk_size_fn fn = s->prm.size.fn;
    void *ctx = s->prm.size.ctx;
    rmk_real dt = s->prm.dt;
    unsigned halvings = s->prm.halvings;
    rmk_real max_step = s->prm.max_boundary_step;
    rmk_smooth_boundary_fn bok = s->prm.boundary_ok;
    /* the move (in h(v)) above which an interior vertex without a boundary
     * neighbour wakes its neighbours: tol, or tol / dt (wake_by_reach) */
    rmk_real wake = s->prm.wake_by_reach ? s->act_tol / dt : s->act_tol;
    bool near_only = s->prm.inside == RMK_SMOOTH_INSIDE_NEAR;
    const rmk_real *drift = s->drift;
    uint8_t *act = s->act;
    bool part = act != NULL && !s->act_all; /* only the ON vertices move */
    const rmk_index *list = s->on_list;
    size_t n_on = s->n_on;
    size_t at = s->on_at;
    rmk_smooth_report *r = &s->report;
    size_t moved = r->moved;
    size_t shortened = r->shortened;
    size_t held = r->held;
    size_t rescued = r->rescued;
    rmk_real max_move = r->max_move;
    rmk_real max_moved = r->max_moved;
    size_t u = from;
    int st = RMK_OK;
    while (u < to && st == RMK_OK) { /* bound: to - from vertex slots, one per pass */
        size_t v;
        unsigned fl;
        rmk_real *p;
        bool boundary;
        rmk_real fx;
        rmk_real fy;
        rmk_real q[2];
        rmk_real dx;
        rmk_real dy;
        rmk_real hv;
        rmk_real limit;
        bool rescue;
        unsigned k;
        /* the slots out of the set: from the list, or in a tight loop */
        if (part) {
            u = next_on(act, list, n_on, &at, u, to);
            if (u == to) {
                break;
            }
        }
        v = u++; /* ON, or every slot (not part): the loop above passed the others */
        fl = m->vflag[v];
        p = &m->xy[2u * v];
        boundary = (fl & RMK_VF_BOUNDARY) != 0u;
        if ((fl & (RMK_VF_DELETED | RMK_VF_FIXED | RMK_VF_CORNER)) != 0u) {
            continue;
        }
        hv = fn == NULL ? m->h[v] : fn(p, ctx);
        st = size_ok(hv);
        if (st != RMK_OK) {
            r->index = v; /* the slot is spent: u is past it */
            break;
        }
        fx = s->force[2u * v];
        fy = s->force[2u * v + 1u];
        q[0] = p[0] + dt * fx;
        q[1] = p[1] + dt * fy;
        if (!boundary) {
            rmk_real want = dt * rmk_sqrt(fx * fx + fy * fy) / hv;
            if (want > max_move) {
                max_move = want;
            }
            if (drift != NULL) {
                q[0] += drift[2u * v];
                q[1] += drift[2u * v + 1u];
            }
        } else if (sdf != NULL && !project_candidate(s, hv, q)) {
            r->project_failed++;
            continue;
        } else {
            /* a boundary vertex without a domain moves freely */
        }
        dx = q[0] - p[0];
        dy = q[1] - p[1];
        if (boundary && max_step > R0) {
            /* a boundary far from its vertices (the geometry moved faster
             * than the cycles came) is followed at most max_step h per
             * iteration, as the corners are: the mesh lags but stays one
             * piece, and catches up when the motion slows */
            rmk_real len = rmk_sqrt(dx * dx + dy * dy);
            rmk_real most = max_step * hv;
            if (len > most) {
                rmk_real f = most / len;
                dx *= f;
                dy *= f;
                r->boundary_limited++;
            }
        }
        if (dx == R0 && dy == R0) {
            continue;
        }
        rescue = false;
        limit = R0;
        k = 0u;
        /* bound: halvings + 1 tries, twice at most: k restarts from 0 only
         * when rescue turns true, which it does once */
        while (k <= halvings) {
            rmk_real c[2];
            c[0] = p[0] + dx;
            c[1] = p[1] + dy;
            unsigned nf = 0u;
            bool ok;
            /* the guard first: it gives the neighbours' flags, so with
             * RMK_SMOOTH_INSIDE_NEAR a vertex away from the boundary needs
             * no phi call (both tests are pure: the order changes nothing
             * else) */
            ok = coord_ok(c[0]) && coord_ok(c[1]) && rmk_slots_move_ok_inline(m, (rmk_index)v, c, &nf);
            if (ok && !boundary && sdf != NULL && !(near_only && (nf & RMK_VF_BOUNDARY) == 0u)) {
                ok = sdf->phi(c, sdf->ctx) < limit; /* false for NaN */
                if (!ok && !rescue && rescue_candidate(s, p, hv, &limit, &dx, &dy)) {
                    /* the vertex itself is outside (the domain moved over
                     * it): it may go to the inward candidate, and to any
                     * fraction of it that lowers phi */
                    rescue = true;
                    rescued++;
                    k = 0u;
                    continue;
                }
            }
            if (ok && boundary && bok != NULL) {
                ok = bok(s->prm.boundary_ctx, m, (rmk_index)v, c); /* last: true = made */
            }
            if (ok) {
                rmk_real len = rmk_sqrt(dx * dx + dy * dy) / hv;
                p[0] = c[0];
                p[1] = c[1];
                moved++;
                if (k > 0u) {
                    shortened++;
                }
                if (!boundary && len > max_moved) {
                    max_moved = len;
                }
                if (boundary && len > r->max_boundary) {
                    r->max_boundary = len;
                }
                if (act != NULL) {
                    act[v] = (uint8_t)(act[v] | RMK_SMOOTH_ACT_PLACED);
                    if (!(len > s->act_tol)) {
                        /* below tol: v stays out of the next iteration */
                    } else if (boundary || (nf & RMK_VF_BOUNDARY) != 0u || len > wake) {
                        act_mark_star(m, act, v);
                    } else {
                        /* moved, but too little for a neighbour's answer to
                         * pass tol: only v goes on */
                        act[v] = (uint8_t)(act[v] | RMK_SMOOTH_ACT_NEXT | RMK_SMOOTH_ACT_MOVED);
                    }
                }
                break;
            }
            dx *= RMK_R(0.5);
            dy *= RMK_R(0.5);
            k++;
        }
        if (k > halvings) {
            held++;
            if (act != NULL) {
                act[v] = (uint8_t)(act[v] | RMK_SMOOTH_ACT_NEXT); /* still wants to go */
            }
        }
    }
    r->moved = moved;
    r->shortened = shortened;
    r->held = held;
    r->rescued = rescued;
    r->max_move = max_move;
    r->max_moved = max_moved;
    s->on_at = at;
    *next = u;
    return st;
}

/* Slots of the current phase. */
static size_t phase_len(const rmk_smooth *s)
{
    switch (s->phase) {
    case PH_CLEAR:
    case PH_MOVE:
        return (size_t)s->mesh->nv;
    case PH_SUMS:
        return s->lagged ? 0u : 3u * (size_t)s->mesh->nt;
    case PH_FORCES: /* an active-set iteration gathers at the ON vertex slots */
        return s->act != NULL && !s->act_all ? (size_t)s->mesh->nv : 3u * (size_t)s->mesh->nt;
    case PH_QUALITY:
        return s->no_quality ? 0u : (size_t)s->mesh->nt;
    default:
        return 0u;
    }
}

/* The size at the midpoint of edge (a, b) whose ends are at pa and pb, for
 * the sweeps, which have the coordinates at hand (as size_mid). */
static inline int edge_size(const rmk_real *hv, rmk_size_fn fn, void *ctx, rmk_index a, rmk_index b,
                     const rmk_real *pa, const rmk_real *pb, rmk_real *h)
{
    if (fn == NULL) {
        /* Both ends checked, so a bad vertex size stops the sums sweep,
         * before anything moves. */
        int st = size_ok(hv[a]);
        if (st == RMK_OK) {
            st = size_ok(hv[b]);
        }
        if (st != RMK_OK) {
            return st;
        }
        *h = (hv[a] + hv[b]) * RMK_R(0.5);
    } else {
        rmk_real p[2];
        p[0] = (pa[0] + pb[0]) * RMK_R(0.5);
        p[1] = (pa[1] + pb[1]) * RMK_R(0.5);
        *h = fn(p, ctx);
    }
    return size_ok(*h);
}

/* The edge sweeps (sums: forces == false; forces: true) over the half-edge
 * slots [from, to). A triangle's slots are taken together: one liveness
 * test per triangle, its corners by local index (no division per slot),
 * the sums and counters in locals. The same operations in the same order
 * as one slot at a time, so the same bits. Returns the status; *next is
 * the first slot not done (on a bad size the one after it; report.index
 * names it). Inline with a constant flag: one specialised loop each. */
static inline int sweep_edges(rmk_smooth *s, bool forces, size_t from, size_t to, size_t *next)
{
    const rmk_mesh2 *m = s->mesh;
    const rmk_index *adj = m->adj;
    const rmk_real *xy = m->xy;
    const rmk_real *hv = m->h;
    rmk_real *f = s->force;
    rmk_size_fn fn = s->prm.size.fn;
    void *ctx = s->prm.size.ctx;
    rmk_real scale = s->report.scale;
    rmk_real sl = s->sum_l2;
    rmk_real sh = s->sum_h2;
    size_t edges = s->report.edges;
    size_t pushing = s->report.pushing;
    bool count = !forces || s->lagged; /* the sweep that counts the edges */
    size_t t = from / 3u;
    size_t i = from - 3u * t; /* local index of slot e in triangle t */
    size_t e = from;
    int st = RMK_OK;
    while (e < to && st == RMK_OK) { /* bound: to - from slots, one triangle per pass */
        const rmk_index *c = &m->tri[3u * t];
        size_t stop;
        if (c[0] == RMK_NONE) {
            /* a run of dead triangles (the free slots of a mesh that
             * shrank) skipped at one test each: e goes to the first slot
             * of the next live one, or to `to` */
            size_t tend = (to - 1u) / 3u + 1u; /* past the triangle of slot to - 1 (to > e) */
            t++;
            while (t < tend && m->tri[3u * t] == RMK_NONE) { /* bound: tend - t triangles */
                t++;
            }
            e = 3u * t < to ? 3u * t : to;
            i = 0u;
            continue;
        }
        stop = e + (3u - i) < to ? e + (3u - i) : to;
        for (; e < stop; e++) { /* bound: the 3 slots of one triangle */
            rmk_index tw = adj[e];
            rmk_index a;
            rmk_index b;
            const rmk_real *pa;
            const rmk_real *pb;
            rmk_real dx;
            rmk_real dy;
            rmk_real l2;
            rmk_real h;
            size_t k = i;
            i++;
            if ((size_t)tw < e) { /* RMK_NONE is the largest index: boundary halves pass */
                continue; /* the edge is named by its other half */
            }
            a = c[k];
            b = c[k == 2u ? 0u : k + 1u];
            pa = &xy[2u * (size_t)a];
            pb = &xy[2u * (size_t)b];
            dx = pb[0] - pa[0];
            dy = pb[1] - pa[1];
            l2 = dx * dx + dy * dy;
            if (fn == NULL && size_plain(hv[a]) && size_plain(hv[b])) {
                /* the common case of the vertex sizes: edge_size's h and
                 * status */
                h = (hv[a] + hv[b]) * RMK_R(0.5);
            } else {
                st = edge_size(hv, fn, ctx, a, b, pa, pb, &h);
                if (st != RMK_OK) {
                    s->report.index = e;
                    break;
                }
            }
            sl += l2;
            sh += h * h;
            if (count) {
                edges++;
            }
            if (forces) {
                rmk_real l = rmk_sqrt(l2);
                rmk_real l0 = scale * h;
                if (l < l0 && l > R0) {
                    rmk_real g = (l0 - l) / l; /* force (l0 - l) along the unit vector */
                    rmk_real gx = g * dx;
                    rmk_real gy = g * dy;
                    f[2u * (size_t)b] += gx;
                    f[2u * (size_t)b + 1u] += gy;
                    f[2u * (size_t)a] -= gx;
                    f[2u * (size_t)a + 1u] -= gy;
                    pushing++;
                }
            }
        }
        if (st != RMK_OK) {
            e++; /* the failing slot is spent */
        }
        t++;
        i = 0u;
    }
    s->sum_l2 = sl;
    s->sum_h2 = sh;
    s->report.edges = edges;
    s->report.pushing = pushing;
    *next = e;
    return st;
}

/* The push of edge (a, w) on a (the force of sweep_edges' edge, with the
 * sign for a), added to *fx, *fy; the status of the size. a is at
 * (ax, ay); with the vertex sizes (vsize: fn NULL) its size ha was checked
 * by the caller. The operations of edge_size and sweep_edges, so the same
 * bits and statuses. */
static inline int gather_edge(const rmk_real *xy, const rmk_real *hv, bool vsize, rmk_size_fn fn,
                              void *ctx, rmk_real scale, rmk_real ax, rmk_real ay, rmk_real ha,
                              size_t w, rmk_real *fx, rmk_real *fy, size_t *pushing)
{
    const rmk_real *pb = &xy[2u * w];
    rmk_real dx = pb[0] - ax;
    rmk_real dy = pb[1] - ay;
    rmk_real l;
    rmk_real h;
    int st;
    if (vsize) {
        rmk_real hw = hv[w];
        st = size_ok(hw);
        if (st != RMK_OK) {
            return st;
        }
        h = (ha + hw) * RMK_R(0.5);
    } else {
        rmk_real p[2];
        p[0] = (ax + pb[0]) * RMK_R(0.5);
        p[1] = (ay + pb[1]) * RMK_R(0.5);
        h = fn(p, ctx);
    }
    st = size_ok(h);
    if (st != RMK_OK) {
        return st;
    }
    l = rmk_sqrt(dx * dx + dy * dy);
    if (l < scale * h && l > R0) {
        rmk_real g = (scale * h - l) / l; /* force (l0 - l) along the unit vector */
        *fx -= g * dx;
        *fy -= g * dy;
        (*pushing)++;
    }
    return RMK_OK;
}

/* One step of a walk around a's fan: e is a half-edge from a; *w = its
 * other end, *ep = the half-edge before it in its triangle (into a: the
 * turn, or at the boundary the incoming boundary edge, whose origin
 * tri[*ep] is the fan's last neighbour). Returns adj[*ep], the next
 * half-edge from a, or RMK_NONE. One local index for both. */
static inline size_t fan_step(const rmk_index *tri, const rmk_index *adj, size_t e, size_t *w,
                              size_t *ep)
{
    size_t i = e % 3u;
    size_t en = i == 2u ? e - 2u : e + 1u;
    *ep = i == 0u ? e + 2u : e - 1u;
    *w = (size_t)tri[en];
    return (size_t)adj[*ep];
}

/* The forces of sweep_gather (below) at ON vertex a, any size field,
 * every status checked as edge_size does: *fx, *fy the sum, *edges and
 * *pushing counted on, report.index set on a bad size. */
static int gather_vertex(rmk_smooth *s, size_t a, rmk_real *fx, rmk_real *fy, size_t *edges,
                         size_t *pushing)
{
    const rmk_mesh2 *m = s->mesh;
    rmk_size_fn fn = s->prm.size.fn;
    void *ctx = s->prm.size.ctx;
    rmk_real scale = s->report.scale;
    bool vsize = fn == NULL;
    size_t e0 = (size_t)m->vtri[a];
    size_t e = e0;
    rmk_real ax = m->xy[2u * a];
    rmk_real ay = m->xy[2u * a + 1u];
    rmk_real ha = R0;
    int st;
    unsigned k;
    *fx = R0;
    *fy = R0;
    if (vsize) {
        /* a's size once for its fan (edge_size checks it first) */
        ha = m->h[a];
        st = size_ok(ha);
        if (st != RMK_OK) {
            s->report.index = e0;
            return st;
        }
    }
    for (k = 0u; k < RMK_OPS_MAX_DEGREE; k++) { /* bound: RMK_OPS_MAX_DEGREE triangles */
        size_t w;
        size_t ep;
        size_t n = fan_step(m->tri, m->adj, e, &w, &ep);
        st = gather_edge(m->xy, m->h, vsize, fn, ctx, scale, ax, ay, ha, w, fx, fy, pushing);
        if (st != RMK_OK) {
            s->report.index = e;
            return st;
        }
        (*edges)++;
        if (n == (size_t)RMK_NONE) {
            /* a boundary fan: the last neighbour, across the incoming
             * boundary edge */
            st = gather_edge(m->xy, m->h, vsize, fn, ctx, scale, ax, ay, ha, (size_t)m->tri[ep],
                             fx, fy, pushing);
            if (st != RMK_OK) {
                s->report.index = ep;
            } else {
                (*edges)++;
            }
            return st;
        }
        if (n == e0) {
            return RMK_OK;
        }
        e = n;
    }
    return RMK_OK;
}

/* The force sweep of an active-set iteration over the vertex slots
 * [from, to): an ON vertex (not fixed or a corner) sums the pushes of its
 * edges (the same force per edge as sweep_edges) into its own force only,
 * so an edge between two ON vertices is evaluated from both ends and no
 * vertex left out is written (a fan longer than RMK_OPS_MAX_DEGREE, which
 * the operators do not make, counts its first RMK_OPS_MAX_DEGREE edges).
 * The size checks and report.index as sweep_edges (index: the half-edge
 * from the vertex, or the boundary edge into it).
 *
 * With the vertex sizes the walk here takes the common case: the sizes of
 * a and of each neighbour size_plain, so no status can be other than
 * RMK_OK and h, hence each push, is edge_size's. A vertex with any other
 * size is done again from its start by gather_vertex, which checks each. */
static int sweep_gather(rmk_smooth *s, size_t from, size_t to, size_t *next)
{
    const rmk_mesh2 *m = s->mesh;
    const rmk_index *tri = m->tri;
    const rmk_index *adj = m->adj;
    const rmk_real *xy = m->xy;
    const rmk_real *hv = m->h;
    const uint8_t *vflag = m->vflag;
    const uint8_t *act = s->act;
    rmk_real *f = s->force;
    bool vsize = s->prm.size.fn == NULL;
    rmk_real scale = s->report.scale;
    size_t edges = s->report.edges;
    size_t pushing = s->report.pushing;
    const rmk_index *list = s->on_list;
    size_t n_on = s->n_on;
    size_t at = s->on_at;
    size_t v = from;
    int st = RMK_OK;
    while (v < to && st == RMK_OK) { /* bound: to - from vertex slots, one per pass */
        size_t a;
        rmk_real fx = R0;
        rmk_real fy = R0;
        rmk_real ha;
        bool fast;
        /* the slots out of the set: from the list, or in a tight loop */
        v = next_on(act, list, n_on, &at, v, to);
        if (v == to) {
            break;
        }
        a = v++; /* ON: the loop above passed the others */
        if ((vflag[a] & (RMK_VF_DELETED | RMK_VF_FIXED | RMK_VF_CORNER)) != 0u) {
            continue;
        }
        ha = hv[a];
        fast = vsize && size_plain(ha);
        if (fast) {
            size_t e0 = (size_t)m->vtri[a];
            size_t e = e0;
            rmk_real ax = xy[2u * a];
            rmk_real ay = xy[2u * a + 1u];
            size_t ne = 0u;
            size_t np = 0u;
            unsigned k;
            for (k = 0u; k < RMK_OPS_MAX_DEGREE; k++) { /* bound: RMK_OPS_MAX_DEGREE triangles */
                size_t w;
                size_t ep;
                size_t n = fan_step(tri, adj, e, &w, &ep);
                bool last = n == (size_t)RMK_NONE;
                unsigned j;
                /* the edge to w, and at the boundary the one to the last
                 * neighbour too; bound: 2 edges */
                for (j = 0u; j < (last ? 2u : 1u) && fast; j++) {
                    size_t b = j == 0u ? w : (size_t)tri[ep];
                    const rmk_real *pb = &xy[2u * b];
                    rmk_real hb = hv[b];
                    rmk_real dx = pb[0] - ax;
                    rmk_real dy = pb[1] - ay;
                    if (size_plain(hb)) {
                        rmk_real l0 = scale * ((ha + hb) * RMK_R(0.5));
                        rmk_real l = rmk_sqrt(dx * dx + dy * dy);
                        if (l < l0 && l > R0) {
                            rmk_real g = (l0 - l) / l; /* force (l0 - l) along the unit vector */
                            fx -= g * dx;
                            fy -= g * dy;
                            np++;
                        }
                        ne++;
                    } else {
                        fast = false; /* a size to check: the whole fan again */
                    }
                }
                if (last || n == e0 || !fast) {
                    break;
                }
                e = n;
            }
            if (fast) {
                edges += ne;
                pushing += np;
            }
        }
        if (!fast) {
            st = gather_vertex(s, a, &fx, &fy, &edges, &pushing);
        }
        f[2u * a] = fx;
        f[2u * a + 1u] = fy;
    }
    s->report.edges = edges;
    s->report.pushing = pushing;
    s->on_at = at;
    *next = v;
    return st;
}

/* The quality sweep over the triangle slots [from, to). */
static void sweep_quality(rmk_smooth *s, size_t from, size_t to)
{
    const rmk_mesh2 *m = s->mesh;
    const rmk_index *tri = m->tri;
    const rmk_real *xy = m->xy;
    rmk_real lo = s->report.min_q;
    rmk_real sum = s->sum_q;
    size_t n = s->report.triangles;
    size_t t;
    for (t = from; t < to; t++) { /* bound: to - from triangle slots */
        const rmk_index *c = &tri[3u * t];
        rmk_real q;
        if (c[0] == RMK_NONE) {
            continue;
        }
        q = rmk_tri_quality_inline(&xy[2u * (size_t)c[0]], &xy[2u * (size_t)c[1]],
                                   &xy[2u * (size_t)c[2]]);
        if (n == 0u || q < lo) {
            lo = q;
        }
        sum += q;
        n++;
    }
    s->report.min_q = lo;
    s->sum_q = sum;
    s->report.triangles = n;
}

int rmk_smooth_step(rmk_smooth *s, size_t budget, rmk_smooth_report *report)
{
    size_t used = 0u;
    int st = RMK_OK;
    if (s == NULL || s->mesh == NULL || s->force == NULL) {
        return RMK_E_ARG;
    }
    /* Each pass of this loop does the slots of the current phase that the
     * budget allows, or changes phase; there are five phases of nv, 3 nt,
     * 3 nt, nv and nt slots, so at most 10 passes. */
    while (s->phase != PH_DONE && st == RMK_OK) {
        size_t n = phase_len(s);
        size_t from = s->cursor;
        if (from < n) {
            size_t lim;
            if (used >= budget) {
                break; /* a unit is needed; phase changes are free */
            }
            /* the slots this budget allows */
            lim = budget - used < n - from ? from + (budget - used) : n;
            switch (s->phase) {
            case PH_CLEAR: {
                size_t v;
                rmk_real *force = s->force;
                bool all = s->act_all; /* in locals: the byte stores below may alias s */
                bool clear = s->act == NULL || all;
                /* bound: lim - from slots (none in an active-set iteration) */
                for (v = from; v < lim && clear; v++) {
                    force[2u * v] = R0;
                    force[2u * v + 1u] = R0;
                }
                if (s->act != NULL) { /* (an active-set force sweep writes, not adds) */
                    uint8_t *act = s->act;
                    rmk_index *list = all ? NULL : s->on_list;
                    size_t n_on = s->n_on;
                    for (v = from; v < lim; v++) { /* bound: lim - from slots */
                        unsigned a = act[v];
                        unsigned b = a & ~(RMK_SMOOTH_ACT_ON | RMK_SMOOTH_ACT_NEXT);
                        if (all || (a & RMK_SMOOTH_ACT_NEXT) != 0u) {
                            b |= RMK_SMOOTH_ACT_ON;
                            if (list != NULL) {
                                list[n_on] = (rmk_index)v; /* n_on <= v < max_vertices */
                                n_on++;
                            }
                        }
                        act[v] = (uint8_t)b;
                    }
                    s->n_on = n_on;
                }
                s->cursor = lim;
                break;
            }
            case PH_SUMS: /* two calls with constant flags: two specialised loops */
                st = sweep_edges(s, false, from, lim, &s->cursor);
                break;
            case PH_FORCES:
                if (s->act != NULL && !s->act_all) {
                    st = sweep_gather(s, from, lim, &s->cursor);
                } else {
                    st = sweep_edges(s, true, from, lim, &s->cursor);
                }
                break;
            case PH_MOVE:
                st = sweep_move(s, from, lim, &s->cursor);
                break;
            default: /* PH_QUALITY */
                sweep_quality(s, from, lim);
                s->cursor = lim;
                break;
            }
            used += s->cursor - from;
            if (st != RMK_OK) {
                s->phase = PH_DONE;
            }
            continue;
        }
        /* the phase is done: its closing step, then the next phase */
        switch (s->phase) {
        case PH_CLEAR:
            s->phase = PH_SUMS;
            break;
        case PH_SUMS:
            if (s->lagged) {
                s->report.scale = s->next_scale;
            } else {
                s->report.scale = s->sum_h2 > R0 ? s->prm.fscale * rmk_sqrt(s->sum_l2 / s->sum_h2)
                                                 : R0;
            }
            s->sum_l2 = R0;
            s->sum_h2 = R0;
            s->phase = PH_FORCES;
            break;
        case PH_FORCES:
            /* the scale of these positions, for a lagged next iteration
             * (only from a sweep that saw every edge) */
            if (s->act == NULL || s->act_all) {
                s->next_scale = s->sum_h2 > R0 ? s->prm.fscale * rmk_sqrt(s->sum_l2 / s->sum_h2)
                                               : R0;
            }
            s->on_at = 0u; /* the move sweep walks the list again */
            s->phase = PH_MOVE;
            break;
        case PH_MOVE:
            s->phase = PH_QUALITY;
            break;
        default: /* PH_QUALITY */
            if (s->report.triangles > 0u) {
                s->report.mean_q = s->sum_q / (rmk_real)s->report.triangles;
            }
            s->phase = PH_DONE;
            break;
        }
        s->cursor = 0u;
    }
    s->report.units += used;
    if (report != NULL) {
        report_copy(report, &s->report);
    }
    if (st != RMK_OK) {
        return st;
    }
    return s->phase == PH_DONE ? RMK_OK : RMK_E_BUDGET;
}

int rmk_smooth_iteration(rmk_mesh2 *mesh, rmk_arena *arena, const rmk_smooth_params *prm,
                         rmk_smooth_report *report)
{
    rmk_smooth s;
    int st = rmk_smooth_begin(&s, mesh, arena, prm);
    int st2;
    if (st != RMK_OK) {
        return st;
    }
    st = rmk_smooth_step(&s, RMK_SMOOTH_NO_BUDGET, report);
    st2 = rmk_smooth_end(&s, arena);
    return st != RMK_OK ? st : st2;
}

/* ------------------------------------------------- quality-guarded moves */

#define OPT_MAX_FAN 64u /* RMK_OPS_MAX_DEGREE: longer fans are left alone */

/* min q and sum of q over v's fan with v at p; false if a triangle would
 * not be strictly counter-clockwise or the fan is longer than
 * OPT_MAX_FAN. The spoke v -> c of one triangle is the spoke v -> b of the
 * next one (rmk_edge_turn_ccw), so each spoke's difference and length are
 * formed once. The q are rmk_tri_quality(p, b, c) =
 * rmk_tri_quality_sides_inline(|c - b|, |p - c|, |b - p|) bit for bit (the sign
 * of a difference does not change its square); the orientation is the
 * exact sign of rmk_orient2d(p, b, c), from rmk_orient2d_filter on the
 * spokes (b - p, c - p: orient(b, c, p), the same determinant) and
 * rmk_orient2d where the filter cannot tell. (Keeping the link lengths
 * |c - b| of the first call for the candidates' calls took more
 * instructions than measuring them again, and a fan-sized array.) */
static bool fan_quality(const rmk_mesh2 *m, rmk_index v, const rmk_real p[2], rmk_real floor,
                        rmk_real *qmin, rmk_real *qsum)
{
    rmk_index e0 = m->vtri[v];
    rmk_index e = e0;
    size_t k;
    unsigned wraps = 0u;
    rmk_real lo = RMK_R(2.0);
    rmk_real sum = R0;
    const rmk_real *b0 = &m->xy[2u * (size_t)rmk_edge_dest(m, e0)];
    rmk_real bx = b0[0] - p[0]; /* b - p of the current triangle */
    rmk_real by = b0[1] - p[1];
    rmk_real sb = rmk_sqrt(bx * bx + by * by); /* |b - p| */
    for (k = 0u; k < OPT_MAX_FAN; k++) { /* at most OPT_MAX_FAN triangles */
        rmk_index bi = rmk_edge_dest(m, e);
        rmk_index ci = m->tri[rmk_edge_prev(e)];
        const rmk_real *b = &m->xy[2u * (size_t)bi];
        const rmk_real *c = &m->xy[2u * (size_t)ci];
        rmk_real cx = c[0] - p[0];
        rmk_real cy = c[1] - p[1];
        rmk_real sc;
        rmk_real q;
        int o = rmk_orient2d_filter(bx, by, cx, cy);
        if (o == 0) {
            o = rmk_orient2d(p, b, c);
        }
        if (o <= 0) {
            return false;
        }
        wraps += rmk_slots_corner_east(p, b, c);
        {
            rmk_real ex = c[0] - b[0];
            rmk_real ey = c[1] - b[1];
            sc = rmk_sqrt(cx * cx + cy * cy); /* |p - c|: the next triangle's |b - p| */
            q = rmk_tri_quality_sides_inline(rmk_sqrt(ex * ex + ey * ey), sc, sb);
        }
        if (q < floor) {
            return false; /* the fan's min would be below floor: the caller refuses it */
        }
        if (q < lo) {
            lo = q;
        }
        sum += q;
        bx = cx;
        by = cy;
        sb = sc;
        e = rmk_edge_turn_ccw(m, e);
        if (e == RMK_NONE || e == e0) {
            *qmin = lo;
            *qsum = sum;
            /* which fans can change: see rmk_slots_move_ok */
            return (m->vflag[v] & RMK_VF_BOUNDARY) == 0u ||
                   rmk_slots_boundary_windings_ok(m, v, p, wraps, bi, ci);
        }
    }
    return false;
}

/* The two targets of v: the mean apex of the equilateral triangles on the
 * opposite edges, and the mean of the neighbours (each neighbour once: b
 * of every triangle, plus the last c of a boundary fan). */
static bool fan_targets(const rmk_mesh2 *m, rmk_index v, rmk_real ideal[2], rmk_real lap[2])
{
    rmk_index e0 = m->vtri[v];
    rmk_index e = e0;
    size_t k;
    size_t n = 0u;
    size_t nb = 0u;
    rmk_real ix = R0, iy = R0, lx = R0, ly = R0;
    for (k = 0u; k < OPT_MAX_FAN; k++) { /* at most OPT_MAX_FAN triangles */
        const rmk_real *b = &m->xy[2u * (size_t)rmk_edge_dest(m, e)];
        const rmk_real *c = &m->xy[2u * (size_t)m->tri[rmk_edge_prev(e)]];
        rmk_real ex = c[0] - b[0];
        rmk_real ey = c[1] - b[1];
        /* (v, b, c) is counter-clockwise, so v is left of b -> c: the
         * apex is the midpoint plus (sqrt(3)/2) times the left normal. */
        ix += (b[0] + c[0]) * RMK_R(0.5) - RMK_R(0.86602540378443864676) * ey;
        iy += (b[1] + c[1]) * RMK_R(0.5) + RMK_R(0.86602540378443864676) * ex;
        lx += b[0];
        ly += b[1];
        n++;
        nb++;
        e = rmk_edge_turn_ccw(m, e);
        if (e == RMK_NONE) {
            lx += c[0];
            ly += c[1];
            nb++;
            break;
        }
        if (e == e0) {
            break;
        }
    }
    if (n == 0u || k >= OPT_MAX_FAN) {
        return false;
    }
    ideal[0] = ix / (rmk_real)n;
    ideal[1] = iy / (rmk_real)n;
    lap[0] = lx / (rmk_real)nb;
    lap[1] = ly / (rmk_real)nb;
    return true;
}

bool rmk_smooth_opt_targets(const rmk_mesh2 *m, rmk_index v, rmk_real tg[4][2])
{
    const rmk_real *p = &m->xy[2u * (size_t)v];
    if (!fan_targets(m, v, tg[0], tg[1])) {
        return false;
    }
    tg[2][0] = (p[0] + tg[0][0]) * RMK_R(0.5);
    tg[2][1] = (p[1] + tg[0][1]) * RMK_R(0.5);
    tg[3][0] = (p[0] + tg[1][0]) * RMK_R(0.5);
    tg[3][1] = (p[1] + tg[1][1]) * RMK_R(0.5);
    return true;
}

/* rmk_smooth_opt_candidate; with inside false an interior candidate's
 * phi < 0 is left to the caller (who tests the fan first: both are pure,
 * so the order decides nothing). */
static bool opt_candidate(const rmk_mesh2 *m, const rmk_sdf *sdf, rmk_sdf_grad_fn grad,
                          rmk_index v, const rmk_real tg[4][2], unsigned k, bool inside,
                          rmk_real c[2]);

bool rmk_smooth_opt_candidate(const rmk_mesh2 *m, const rmk_sdf *sdf, rmk_index v,
                              const rmk_real tg[4][2], unsigned k, rmk_real c[2])
{
    return opt_candidate(m, sdf, NULL, v, tg, k, true, c);
}

/* With grad, a boundary candidate is projected by project_grad (at most
 * RMK_SMOOTH_PROJECT_STEPS grad calls), else by rmk_project_point. */
static bool opt_candidate(const rmk_mesh2 *m, const rmk_sdf *sdf, rmk_sdf_grad_fn grad,
                          rmk_index v, const rmk_real tg[4][2], unsigned k, bool inside,
                          rmk_real c[2])
{
    const rmk_real *p = &m->xy[2u * (size_t)v];
    c[0] = tg[k][0];
    c[1] = tg[k][1];
    if ((m->vflag[v] & RMK_VF_BOUNDARY) != 0u) {
        rmk_project_params pp;
        rmk_real dx = c[0] - p[0];
        rmk_real dy = c[1] - p[1];
        rmk_real hl = rmk_sqrt(dx * dx + dy * dy);
        if (!(hl > R0) || sdf == NULL || sdf->phi == NULL) {
            return false;
        }
        pp.h = hl;
        pp.tol = RMK_R(16.0) * RMK_REAL_EPSILON * (hl + rmk_abs(c[0]) + rmk_abs(c[1]));
        pp.max_iter = RMK_SMOOTH_PROJECT_STEPS;
        if (grad != NULL) {
            if (!project_grad(grad, sdf, c, pp.tol, pp.max_iter)) {
                return false;
            }
        } else if (rmk_project_point(sdf, c, &pp, c, NULL) != RMK_OK) {
            return false;
        }
    } else if (inside && sdf != NULL && sdf->phi != NULL && !(sdf->phi(c, sdf->ctx) < R0)) {
        return false;
    } else {
        /* an interior candidate without a domain, or strictly inside it */
    }
    return coord_ok(c[0]) && coord_ok(c[1]) && !(c[0] == p[0] && c[1] == p[1]);
}

int rmk_smooth_vertex_opt(rmk_mesh2 *m, const rmk_sdf *sdf, rmk_index v, bool *moved)
{
    return rmk_smooth_vertex_opt_grad(m, sdf, NULL, v, RMK_SMOOTH_OPT_ALWAYS, moved);
}

int rmk_smooth_vertex_opt_below(rmk_mesh2 *m, const rmk_sdf *sdf, rmk_index v, rmk_real q_skip,
                                bool *moved)
{
    return rmk_smooth_vertex_opt_grad(m, sdf, NULL, v, q_skip, moved);
}

int rmk_smooth_vertex_opt_grad(rmk_mesh2 *m, const rmk_sdf *sdf, rmk_sdf_grad_fn grad,
                               rmk_index v, rmk_real q_skip, bool *moved)
{
    rmk_real *p;
    rmk_real tg[4][2];
    rmk_real q0;
    rmk_real s0;
    bool boundary;
    unsigned k;
    if (moved != NULL) {
        *moved = false;
    }
    if (m == NULL) {
        return RMK_E_ARG;
    }
    if ((size_t)v >= (size_t)m->nv || !rmk_mesh2_vertex_live(m, v)) {
        return RMK_E_INDEX;
    }
    if ((m->vflag[v] & (RMK_VF_FIXED | RMK_VF_CORNER)) != 0u) {
        return RMK_OK;
    }
    boundary = (m->vflag[v] & RMK_VF_BOUNDARY) != 0u;
    if (boundary && (sdf == NULL || sdf->phi == NULL)) {
        return RMK_OK;
    }
    p = &m->xy[2u * (size_t)v];
    if (!fan_quality(m, v, p, RMK_R(-1.0), &q0, &s0) || !(q0 < q_skip) ||
        !rmk_smooth_opt_targets(m, v, tg)) {
        return RMK_OK;
    }
    for (k = 0u; k < 4u; k++) { /* bound: four candidates */
        rmk_real c[2];
        rmk_real q1;
        rmk_real s1;
        if (!opt_candidate(m, sdf, grad, v, tg, k, false, c)) {
            continue;
        }
        if (!fan_quality(m, v, c, q0, &q1, &s1)) { /* q1 < q0 is refused below anyway */
            continue;
        }
        if (!boundary && sdf != NULL && sdf->phi != NULL && !(sdf->phi(c, sdf->ctx) < R0)) {
            continue; /* an interior vertex stays strictly inside */
        }
        if (q1 > q0 || (q1 == q0 && s1 > s0)) {
            p[0] = c[0];
            p[1] = c[1];
            if (moved != NULL) {
                *moved = true;
            }
            return RMK_OK;
        }
    }
    return RMK_OK;
}
