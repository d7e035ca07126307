/*
 * rmk_size_error.c - size from error by equidistribution (see the header
 * and docs/size_from_error.md).
 *
 * Finding tol for a target works in logarithms (base 2), so that no
 * intermediate overflows whatever the scale of eta and h: with
 * a = log2 eta, b = log2 h_old, tau = log2 tol, an unclamped triangle has
 * log2 h_new = b + (tau - a) / p and contributes
 *     2^(q a + (p q - 2)(log2 h_new - b)) = 2^((2/p) a + gamma tau),
 * gamma = q - 2/p > 0; a clamped one contributes a constant. Dividing by
 * E^q, F(tau) = 2^kappa(tau) A + B must reach 1, where A sums the
 * unclamped 2^((2/p)(a - a_max)) and B the clamped terms (both sums of
 * bounded terms), kappa = gamma tau + (2/p) a_max - q log2 E. F is
 * continuous and increasing in tau. For a fixed clamp pattern the root is
 * closed form; the iteration keeps a bracket [tauL, tauH] with
 * F(tauL) < 1 < F(tauH), jumps to the closed-form root of the pattern it
 * just saw when that lies inside the bracket, and bisects otherwise or
 * when two such jumps did not halve the bracket. It stops when a jump
 * lands on itself (the same pattern gives the same bits, so the root of
 * that pattern is the root of F), when the bracket cannot shrink, or
 * after max_iter passes.
 */
#include "rmk_size_error.h"
#include "rmk_math.h"
#include "rmk_elem.h"

typedef struct se_ctx {
    const rmk_mesh2 *m;
    const rmk_real *eta_tri;    /* one of the two */
    const rmk_real *eta_vertex;
    const rmk_real *h_old;      /* NULL: equilateral size */
    rmk_real p, inv_p, q;
    rmk_real hmin, hmax;        /* hmax <= RMK_REAL_MAX */
    rmk_real grow, shrink;
    rmk_real floor;
    rmk_real equi;              /* 2 / sqrt 3 */
} se_ctx;

/* Neumaier's compensated sum; +inf terms make the sum +inf. */
typedef struct se_sum { rmk_real s, c; int inf; } se_sum;

static void se_sum_init(se_sum *a) { a->s = RMK_R(0.0); a->c = RMK_R(0.0); a->inf = 0; }

static void se_sum_add(se_sum *a, rmk_real x)
{
    rmk_real t;
    if (a->inf || !rmk_isfinite(x)) {
        a->inf = 1;
        return;
    }
    t = a->s + x;
    if (!rmk_isfinite(t)) {
        a->inf = 1;
        return;
    }
    if (rmk_abs(a->s) >= rmk_abs(x)) {
        a->c += (a->s - t) + x;
    } else {
        a->c += (x - t) + a->s;
    }
    a->s = t;
}

static rmk_real se_sum_value(const se_sum *a)
{
    return a->inf ? rmk_exp2(RMK_REAL_MAX) : a->s + a->c; /* exp2(max) = +inf */
}

static rmk_real se_clamp(rmk_real x, rmk_real lo, rmk_real hi)
{
    return rmk_min(rmk_max(x, lo), hi);
}

static const rmk_real *se_xy(const se_ctx *c, rmk_index v) { return &c->m->xy[2u * (size_t)v]; }

static rmk_real se_area2(const se_ctx *c, size_t t)
{
    const rmk_index *tri = &c->m->tri[3u * t];
    return rmk_tri_area2(se_xy(c, tri[0]), se_xy(c, tri[1]), se_xy(c, tri[2]));
}

/* The indicator of live triangle t (validated), floored. */
static rmk_real se_eta(const se_ctx *c, size_t t)
{
    rmk_real e;
    if (c->eta_tri != NULL) {
        e = c->eta_tri[t];
    } else {
        const rmk_index *tri = &c->m->tri[3u * t];
        /* eta_vertex is not NULL here: both entry points set exactly one of
         * eta_tri and eta_vertex (and reject NULL); the analyzer, starting
         * at se_validate, cannot know. */
        /* NOLINTNEXTLINE(clang-analyzer-core.NullDereference) */
        e = c->eta_vertex[tri[0]] / RMK_R(3.0) + c->eta_vertex[tri[1]] / RMK_R(3.0) +
            c->eta_vertex[tri[2]] / RMK_R(3.0);
    }
    return e < c->floor ? c->floor : e;
}

static rmk_real se_h_old(const se_ctx *c, size_t t)
{
    if (c->h_old != NULL) {
        return c->h_old[t];
    }
    return rmk_sqrt(se_area2(c, t) * c->equi);
}

/* New size of live triangle t for tol; *kind = -1 / 0 / +1 for held at
 * the lower bound / free / held at the upper bound. */
static rmk_real se_tri_size(const se_ctx *c, size_t t, rmk_real tol, int *kind)
{
    rmk_real h0 = se_h_old(c, t);
    rmk_real lo = se_clamp(h0 / c->shrink, c->hmin, c->hmax);
    rmk_real hi = se_clamp(h0 * c->grow, c->hmin, c->hmax);
    rmk_real h = h0 * rmk_pow(tol / se_eta(c, t), c->inv_p);
    if (h <= lo) {
        *kind = -1;
        return lo;
    }
    if (h >= hi) {
        *kind = 1;
        return hi;
    }
    *kind = 0;
    return h;
}

/* log2 quantities of live triangle t for the tol search. */
typedef struct se_logs { rmk_real a, b, lo, hi; } se_logs;

static void se_tri_logs(const se_ctx *c, size_t t, rmk_real lg_shrink, rmk_real lg_grow,
                        rmk_real lg_hmin, rmk_real lg_hmax, se_logs *l)
{
    l->a = rmk_log2(se_eta(c, t));
    l->b = rmk_log2(se_h_old(c, t));
    l->lo = se_clamp(l->b - lg_shrink, lg_hmin, lg_hmax);
    l->hi = se_clamp(l->b + lg_grow, lg_hmin, lg_hmax);
}

typedef struct se_search {
    rmk_real lg_shrink, lg_grow, lg_hmin, lg_hmax;
    rmk_real a_max, lg_target, gamma, two_p;
} se_search;

/* F(tau) = 2^kappa A + B as described at the top; returns F. */
static rmk_real se_eval(const se_ctx *c, const se_search *s, rmk_real tau,
                        rmk_real *a_out, rmk_real *b_out)
{
    const rmk_mesh2 *m = c->m;
    se_sum A, B;
    size_t t;
    rmk_real kappa;
    se_sum_init(&A);
    se_sum_init(&B);
    for (t = 0u; t < (size_t)m->nt; t++) { /* bound: nt triangles */
        se_logs l;
        rmk_real x;
        if (!rmk_mesh2_triangle_live(m, (rmk_index)t)) {
            continue;
        }
        se_tri_logs(c, t, s->lg_shrink, s->lg_grow, s->lg_hmin, s->lg_hmax, &l);
        x = l.b + (tau - l.a) * c->inv_p;
        if (x > l.lo && x < l.hi) {
            se_sum_add(&A, rmk_exp2(s->two_p * (l.a - s->a_max)));
        } else {
            rmk_real lh = x <= l.lo ? l.lo : l.hi;
            se_sum_add(&B, rmk_exp2(c->q * (l.a - s->lg_target) +
                                    (c->p * c->q - RMK_R(2.0)) * (lh - l.b)));
        }
    }
    *a_out = se_sum_value(&A);
    *b_out = se_sum_value(&B);
    kappa = s->gamma * tau + s->two_p * s->a_max - c->q * s->lg_target;
    if (*a_out == RMK_R(0.0)) {
        return *b_out;
    }
    return rmk_exp2(kappa + rmk_log2(*a_out)) + *b_out;
}

/* The root of F for the clamp pattern (A, B); 0 if there is none. */
static int se_pattern_root(const se_ctx *c, const se_search *s, rmk_real a, rmk_real b,
                           rmk_real *tau)
{
    rmk_real kappa;
    if (!(a > RMK_R(0.0)) || !(b < RMK_R(1.0)) || !rmk_isfinite(a)) {
        return 0;
    }
    kappa = rmk_log2(RMK_R(1.0) - b) - rmk_log2(a);
    *tau = (kappa - s->two_p * s->a_max + c->q * s->lg_target) / s->gamma;
    return rmk_isfinite(*tau);
}

/* Finds log2 tol for the target. Returns the result kind. */
static rmk_size_tol_result se_find_tol(const se_ctx *c, rmk_real target, unsigned max_iter,
                                       rmk_real *tau_out, unsigned *iterations)
{
    const rmk_mesh2 *m = c->m;
    se_search s;
    se_sum A0, Fmin, Fmax;
    rmk_real tau_lo = RMK_REAL_MAX, tau_hi = -RMK_REAL_MAX;
    rmk_real tau, width_ref;
    unsigned it, since_bisect = 0u;
    size_t t;
    s.lg_shrink = rmk_log2(c->shrink);
    s.lg_grow = rmk_log2(c->grow);
    s.lg_hmin = rmk_log2(c->hmin);            /* -inf for hmin = 0 */
    s.lg_hmax = rmk_log2(c->hmax);
    s.lg_target = rmk_log2(target);
    s.two_p = RMK_R(2.0) * c->inv_p;
    s.gamma = c->q - s.two_p;
    s.a_max = -RMK_REAL_MAX;
    for (t = 0u; t < (size_t)m->nt; t++) {    /* bound: nt triangles; a_max */
        if (rmk_mesh2_triangle_live(m, (rmk_index)t)) {
            s.a_max = rmk_max(s.a_max, rmk_log2(se_eta(c, t)));
        }
    }
    /* Bracket, the all-free root and the two all-clamped totals. */
    se_sum_init(&A0);
    se_sum_init(&Fmin);
    se_sum_init(&Fmax);
    for (t = 0u; t < (size_t)m->nt; t++) {    /* bound: nt triangles */
        se_logs l;
        rmk_real pq2 = c->p * c->q - RMK_R(2.0);
        rmk_real base;
        if (!rmk_mesh2_triangle_live(m, (rmk_index)t)) {
            continue;
        }
        se_tri_logs(c, t, s.lg_shrink, s.lg_grow, s.lg_hmin, s.lg_hmax, &l);
        tau_lo = rmk_min(tau_lo, l.a + c->p * (l.lo - l.b));
        tau_hi = rmk_max(tau_hi, l.a + c->p * (l.hi - l.b));
        base = c->q * (l.a - s.lg_target);
        se_sum_add(&A0, rmk_exp2(s.two_p * (l.a - s.a_max)));
        se_sum_add(&Fmin, rmk_exp2(base + pq2 * (l.lo - l.b)));
        se_sum_add(&Fmax, rmk_exp2(base + pq2 * (l.hi - l.b)));
    }
    *iterations = 0u;
    /* Beyond the bracket every triangle is held; one unit (a factor 2 in
     * tol) past it keeps rounding from freeing the triangle that defines it. */
    if (se_sum_value(&Fmin) >= RMK_R(1.0)) {
        *tau_out = tau_lo - RMK_R(1.0);
        return RMK_SIZE_TARGET_FLOOR;
    }
    if (se_sum_value(&Fmax) <= RMK_R(1.0)) {
        *tau_out = tau_hi + RMK_R(1.0);
        return RMK_SIZE_TARGET_CEILING;
    }
    if (!se_pattern_root(c, &s, se_sum_value(&A0), RMK_R(0.0), &tau) ||
        !(tau > tau_lo && tau < tau_hi)) {
        tau = tau_lo + (tau_hi - tau_lo) * RMK_R(0.5);
    }
    width_ref = tau_hi - tau_lo;
    for (it = 0u; it < max_iter; it++) {      /* at most max_iter passes */
        rmk_real a, b, f, cand, next;
        bool bisect;
        f = se_eval(c, &s, tau, &a, &b);
        *iterations = it + 1u;
        if (f == RMK_R(1.0)) {
            break;
        }
        if (f < RMK_R(1.0)) {
            tau_lo = tau;
        } else {
            tau_hi = tau;
        }
        if (se_pattern_root(c, &s, a, b, &cand) && cand == tau) {
            break;                             /* the root of this pattern is the root */
        }
        bisect = !se_pattern_root(c, &s, a, b, &cand) || !(cand > tau_lo && cand < tau_hi) ||
                 (since_bisect >= 2u && tau_hi - tau_lo > RMK_R(0.5) * width_ref);
        if (bisect) {
            next = tau_lo + (tau_hi - tau_lo) * RMK_R(0.5);
            width_ref = tau_hi - tau_lo;
            since_bisect = 0u;
        } else {
            next = cand;
            since_bisect++;
        }
        if (!(next > tau_lo && next < tau_hi)) {
            break;                             /* the bracket cannot shrink further */
        }
        tau = next;
        if (it + 1u == max_iter) {
            *tau_out = tau;
            return RMK_SIZE_TARGET_ITER;
        }
    }
    *tau_out = tau;
    return RMK_SIZE_TARGET_MET;
}

static int se_check_params(const rmk_size_error_params *p)
{
    if (!(rmk_isfinite(p->order) && p->order > RMK_R(0.0))) {
        return RMK_E_ORDER;
    }
    if (!(rmk_isfinite(p->norm) && p->norm > RMK_R(0.0)) ||
        !(rmk_isfinite(p->tol) && p->tol >= RMK_R(0.0)) ||
        !(rmk_isfinite(p->target) && p->target >= RMK_R(0.0)) ||
        ((p->tol > RMK_R(0.0)) == (p->target > RMK_R(0.0))) ||
        !(rmk_isfinite(p->max_grow) && p->max_grow >= RMK_R(1.0)) ||
        !(rmk_isfinite(p->max_shrink) && p->max_shrink >= RMK_R(1.0)) ||
        !(rmk_isfinite(p->eta_floor) && p->eta_floor >= RMK_R(0.0)) ||
        p->max_iter == 0u ||
        (p->vertex_rule != RMK_SIZE_VERTEX_MIN && p->vertex_rule != RMK_SIZE_VERTEX_AREA_MEAN)) {
        return RMK_E_ARG;
    }
    if (p->target > RMK_R(0.0) && !(p->order * p->norm > RMK_R(2.0))) {
        return RMK_E_ORDER;
    }
    if (!(rmk_isfinite(p->hmin) && p->hmin >= RMK_R(0.0)) || !(p->hmax > RMK_R(0.0)) ||
        p->hmin > p->hmax) {
        return RMK_E_HRANGE;
    }
    return RMK_OK;
}

/* An indicator value's status. */
static int se_check_eta(rmk_real e, rmk_real floor)
{
    if (!rmk_isfinite(e)) {
        return RMK_E_NONFINITE;
    }
    if (e < RMK_R(0.0)) {
        return RMK_E_ERROR_NEGATIVE;
    }
    if (e == RMK_R(0.0) && floor == RMK_R(0.0)) {
        return RMK_E_ERROR_ZERO;
    }
    return RMK_OK;
}

/* Everything the call reads, before it writes anything. */
static int se_validate(const se_ctx *c, size_t *where, size_t *live)
{
    const rmk_mesh2 *m = c->m;
    size_t t;
    *live = 0u;
    if (c->eta_vertex != NULL) {
        size_t v;
        for (v = 0u; v < (size_t)m->nv; v++) { /* bound: nv vertices */
            int st;
            if (!rmk_mesh2_vertex_live(m, (rmk_index)v)) {
                continue;
            }
            st = se_check_eta(c->eta_vertex[v], RMK_R(1.0)); /* zeros are judged per triangle */
            if (st != RMK_OK) {
                *where = v;
                return st;
            }
        }
    }
    for (t = 0u; t < (size_t)m->nt; t++) {     /* bound: nt triangles */
        int st;
        if (!rmk_mesh2_triangle_live(m, (rmk_index)t)) {
            continue;
        }
        (*live)++;
        *where = t;
        if (c->eta_tri != NULL) {
            st = se_check_eta(c->eta_tri[t], c->floor);
        } else {
            st = se_check_eta(se_eta(c, t), c->floor);
        }
        if (st != RMK_OK) {
            return st;
        }
        if (c->h_old != NULL) {
            if (!rmk_isfinite(c->h_old[t])) {
                return RMK_E_NONFINITE;
            }
            if (!(c->h_old[t] > RMK_R(0.0))) {
                return RMK_E_HRANGE;
            }
        } else {
            rmk_real a2 = se_area2(c, t);
            if (!rmk_isfinite(a2)) {
                return RMK_E_NONFINITE;
            }
            if (!(a2 > RMK_R(0.0))) {
                return RMK_E_DEGENERATE;
            }
        }
    }
    *where = 0u;
    return *live == 0u ? RMK_E_ARG : RMK_OK;
}

/* Area-weighted mean of the new sizes around live vertex v, walking its
 * fan from vtri[v]: at most nt steps (each triangle once). */
static rmk_real se_vertex_mean(const se_ctx *c, rmk_index v, rmk_real tol, const rmk_real *h_tri,
                               int *ok)
{
    const rmk_mesh2 *m = c->m;
    rmk_index e0 = m->vtri[v];
    rmk_index e = e0;
    rmk_real sw = RMK_R(0.0), swh = RMK_R(0.0);
    size_t steps = 0u;
    *ok = 0;
    if (e0 == RMK_NONE) {
        return RMK_R(0.0);
    }
    do {                                      /* bounded by nt */
        size_t t = (size_t)rmk_edge_tri(e);
        rmk_real w = se_area2(c, t);
        rmk_real h;
        int kind;
        h = h_tri != NULL ? h_tri[t] : se_tri_size(c, t, tol, &kind);
        sw += w;
        swh += w * h;
        e = rmk_edge_turn_ccw(m, e);
        steps++;
    } while (e != RMK_NONE && e != e0 && steps < (size_t)m->nt);
    *ok = sw > RMK_R(0.0);
    return *ok ? swh / sw : RMK_R(0.0);
}

static int se_run(se_ctx *c, const rmk_size_error_params *p, rmk_real *h_tri_out,
                  rmk_real *h_vertex_out, rmk_size_error_report *rep)
{
    /* cppcheck-suppress ctuuninitvar ; both callers set m, eta_tri, eta_vertex and h_old; se_run
     * sets every other field before se_validate reads it. A whole-program finding: listed in
     * tools/cppcheck/misra-deviations.txt too (cppcheck 2.10 ignores this mark for those). */
    const rmk_mesh2 *m = c->m;
    rmk_size_error_report r;
    rmk_real tol;
    rmk_real tau = RMK_R(0.0);
    rmk_real a_max = -RMK_REAL_MAX;
    se_sum pred;
    size_t t, v, where = 0u, live = 0u;
    int st = se_check_params(p);
    if (st == RMK_OK) {
        c->p = p->order;
        c->inv_p = RMK_R(1.0) / p->order;
        c->q = p->norm;
        c->hmin = p->hmin;
        c->hmax = rmk_min(p->hmax, RMK_REAL_MAX);
        c->grow = p->max_grow;
        c->shrink = p->max_shrink;
        c->floor = p->eta_floor;
        c->equi = RMK_R(2.0) / rmk_sqrt(RMK_R(3.0));
        st = se_validate(c, &where, &live);
    }
    if (st != RMK_OK) {
        if (rep != NULL) {
            rep->index = where;
        }
        return st;
    }
    r.triangles = live;
    r.iterations = 0u;
    r.clamped_low = 0u;
    r.clamped_high = 0u;
    r.h_min = RMK_REAL_MAX;
    r.h_max = RMK_R(0.0);
    r.index = 0u;
    if (p->tol > RMK_R(0.0)) {
        tol = p->tol;
        r.result = RMK_SIZE_TOL_GIVEN;
    } else {
        r.result = se_find_tol(c, p->target, p->max_iter, &tau, &r.iterations);
        tol = rmk_exp2(tau);
    }
    r.tol = tol;
    /* Write: triangle sizes, vertex minimum, predicted total. */
    if (h_vertex_out != NULL && p->vertex_rule == RMK_SIZE_VERTEX_MIN) {
        for (v = 0u; v < (size_t)m->nv; v++) { /* bound: nv vertices */
            if (rmk_mesh2_vertex_live(m, (rmk_index)v)) {
                h_vertex_out[v] = c->hmax;
            }
        }
    }
    for (t = 0u; t < (size_t)m->nt; t++) {     /* bound: nt; a_max for the predicted total */
        if (rmk_mesh2_triangle_live(m, (rmk_index)t)) {
            a_max = rmk_max(a_max, rmk_log2(se_eta(c, t)));
        }
    }
    se_sum_init(&pred);
    for (t = 0u; t < (size_t)m->nt; t++) {     /* bound: nt triangles */
        int kind;
        rmk_real h;
        if (!rmk_mesh2_triangle_live(m, (rmk_index)t)) {
            continue;
        }
        h = se_tri_size(c, t, tol, &kind);
        r.clamped_low += (kind < 0) ? 1u : 0u;
        r.clamped_high += (kind > 0) ? 1u : 0u;
        r.h_min = rmk_min(r.h_min, h);
        r.h_max = rmk_max(r.h_max, h);
        se_sum_add(&pred, rmk_exp2(c->q * (rmk_log2(se_eta(c, t)) - a_max) +
                                   (c->p * c->q - RMK_R(2.0)) *
                                   (rmk_log2(h) - rmk_log2(se_h_old(c, t)))));
        if (h_tri_out != NULL) {
            h_tri_out[t] = h;
        }
        if (h_vertex_out != NULL && p->vertex_rule == RMK_SIZE_VERTEX_MIN) {
            const rmk_index *tri = &m->tri[3u * t];
            unsigned k;
            for (k = 0u; k < 3u; k++) {        /* bound: 3 corners */
                h_vertex_out[tri[k]] = rmk_min(h_vertex_out[tri[k]], h);
            }
        }
    }
    r.predicted = rmk_exp2(a_max + rmk_log2(se_sum_value(&pred)) / c->q);
    if (h_vertex_out != NULL && p->vertex_rule == RMK_SIZE_VERTEX_AREA_MEAN) {
        for (v = 0u; v < (size_t)m->nv; v++) { /* bound: nv fan walks, 3 nt steps in all */
            int ok;
            rmk_real h;
            if (!rmk_mesh2_vertex_live(m, (rmk_index)v)) {
                continue;
            }
            h = se_vertex_mean(c, (rmk_index)v, tol, h_tri_out, &ok);
            if (ok != 0) {
                h_vertex_out[v] = h;
            }
        }
    }
    if (rep != NULL) {
        *rep = r;
    }
    return RMK_OK;
}

int rmk_size_error_params_default(rmk_size_error_params *params)
{
    if (params == NULL) {
        return RMK_E_ARG;
    }
    params->order = RMK_R(2.0);
    params->tol = RMK_R(0.0);
    params->target = RMK_R(0.0);
    params->norm = RMK_R(2.0);
    params->hmin = RMK_R(0.0);
    params->hmax = RMK_REAL_MAX;
    params->max_grow = RMK_R(4.0);
    params->max_shrink = RMK_R(8.0);
    params->eta_floor = RMK_R(0.0);
    params->max_iter = 64u;
    params->vertex_rule = RMK_SIZE_VERTEX_MIN;
    return RMK_OK;
}

int rmk_size_from_error(const rmk_mesh2 *mesh, const rmk_real *eta_tri,
                        const rmk_real *h_old_tri, const rmk_size_error_params *params,
                        rmk_real *h_tri_out, rmk_real *h_vertex_out,
                        rmk_size_error_report *report)
{
    se_ctx c;
    if (mesh == NULL || eta_tri == NULL || params == NULL) {
        return RMK_E_ARG;
    }
    c.m = mesh;
    c.eta_tri = eta_tri;
    c.eta_vertex = NULL;
    c.h_old = h_old_tri;
    return se_run(&c, params, h_tri_out, h_vertex_out, report);
}

int rmk_size_from_vertex_error(const rmk_mesh2 *mesh, const rmk_real *eta_vertex,
                               const rmk_real *h_old_tri, const rmk_size_error_params *params,
                               rmk_real *h_tri_out, rmk_real *h_vertex_out,
                               rmk_size_error_report *report)
{
    se_ctx c;
    if (mesh == NULL || eta_vertex == NULL || params == NULL) {
        return RMK_E_ARG;
    }
    c.m = mesh;
    c.eta_tri = NULL;
    c.eta_vertex = eta_vertex;
    c.h_old = h_old_tri;
    return se_run(&c, params, h_tri_out, h_vertex_out, report);
}
