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
    prm->size.fn = NULL;
    prm->size.ctx = NULL;
    prm->sdf = NULL;
    return RMK_OK;
}

static bool params_ok(const rmk_smooth_params *p)
{
    return rmk_isfinite(p->fscale) && p->fscale > RMK_R(0.0) && rmk_isfinite(p->dt) &&
           p->dt > R0 && p->dt <= RMK_R(1.0) && p->halvings <= RMK_SMOOTH_MAX_HALVINGS &&
           p->project_steps >= 1u && p->project_steps <= RMK_PROJECT_MAX_ITER &&
           (p->sdf == NULL || p->sdf->phi != NULL);
}

static void report_clear(rmk_smooth_report *r)
{
    r->edges = 0u;
    r->pushing = 0u;
    r->moved = 0u;
    r->shortened = 0u;
    r->held = 0u;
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

/* A size value must be finite and > 0. */
static int size_ok(rmk_real h)
{
    if (!rmk_isfinite(h)) {
        return RMK_E_NONFINITE;
    }
    if (!(h > R0)) {
        return RMK_E_HRANGE;
    }
    return RMK_OK;
}

static int size_mid(const rmk_mesh2 *m, const rmk_density_size *sz, rmk_index a, rmk_index b,
                    rmk_real *h)
{
    if (sz->fn == NULL) {
        /* Both ends checked, so a bad vertex size stops the sums sweep,
         * before anything moves. */
        int st = size_ok(m->h[a]);
        if (st == RMK_OK) {
            st = size_ok(m->h[b]);
        }
        if (st != RMK_OK) {
            return st;
        }
        *h = (m->h[a] + m->h[b]) * RMK_R(0.5);
    } else {
        rmk_real p[2];
        p[0] = (m->xy[2u * (size_t)a] + m->xy[2u * (size_t)b]) * RMK_R(0.5);
        p[1] = (m->xy[2u * (size_t)a + 1u] + m->xy[2u * (size_t)b + 1u]) * RMK_R(0.5);
        *h = sz->fn(p, sz->ctx);
    }
    return size_ok(*h);
}

static int size_at(const rmk_mesh2 *m, const rmk_density_size *sz, rmk_index v, rmk_real *h)
{
    if (sz->fn == NULL) {
        *h = m->h[v];
    } else {
        *h = sz->fn(&m->xy[2u * (size_t)v], sz->ctx);
    }
    return size_ok(*h);
}

/* Is half-edge e the one that names its edge in the sweeps? */
static bool edge_rep(const rmk_mesh2 *m, rmk_index e)
{
    rmk_index tw = m->adj[e];
    return rmk_mesh2_triangle_live(m, rmk_edge_tri(e)) && (tw == RMK_NONE || e < tw);
}

/* The position of vertex x when vertex v is tried at q. */
static const rmk_real *pos_with(const rmk_mesh2 *m, rmk_index x, rmk_index v, const rmk_real q[2])
{
    return x == v ? q : &m->xy[2u * (size_t)x];
}

/* Does the fan of w wind around it exactly once (interior) or at most once
 * (boundary) with v at q? The corners covering +x from w are counted with
 * comparisons only, as the checker does (RMK_MF_WINDING): every triangle
 * turning counter-clockwise does not rule out a fan that wraps twice. At
 * most nt steps. */
static bool winds_once(const rmk_mesh2 *m, rmk_index w, rmk_index v, const rmk_real q[2])
{
    rmk_index e0 = m->vtri[w];
    rmk_index e = e0;
    const rmk_real *pw = pos_with(m, w, v, q);
    unsigned wraps = 0u;
    size_t k;
    for (k = 0u; k < (size_t)m->nt; k++) { /* at most nt triangles in a fan */
        const rmk_real *a = pos_with(m, rmk_edge_dest(m, e), v, q);
        const rmk_real *b = pos_with(m, m->tri[rmk_edge_prev(e)], v, q);
        wraps += rmk_slots_corner_east(pw, a, b);
        e = rmk_edge_turn_ccw(m, e);
        if (e == RMK_NONE) {
            return wraps <= 1u;
        }
        if (e == e0) {
            return wraps == 1u;
        }
    }
    return false;
}

/* With v at q: v's fan and the fan of each neighbour of v wind once. A
 * move can fold a fan at the boundary (or jump far enough to wrap one)
 * while every triangle stays counter-clockwise. At most deg(v) + 1 fan
 * walks of at most nt steps each. */
static bool windings_ok(const rmk_mesh2 *m, rmk_index v, const rmk_real q[2])
{
    rmk_index e0 = m->vtri[v];
    rmk_index e = e0;
    size_t k;
    if (!winds_once(m, v, v, q)) {
        return false;
    }
    for (k = 0u; k < (size_t)m->nt; k++) { /* at most nt triangles in a fan */
        rmk_index next;
        if (!winds_once(m, rmk_edge_dest(m, e), v, q)) {
            return false;
        }
        next = rmk_edge_turn_ccw(m, e);
        if (next == e0) {
            return true;
        }
        if (next == RMK_NONE) { /* a boundary fan: its last neighbour too */
            return winds_once(m, m->tri[rmk_edge_prev(e)], v, q);
        }
        e = next;
    }
    return false;
}

/* Would every triangle around v stay strictly counter-clockwise with v at q,
 * and no fan near v wind twice? */
static bool fan_ok(const rmk_mesh2 *m, rmk_index v, const rmk_real q[2])
{
    return rmk_slots_fan_ccw_at(m, v, q) && windings_ok(m, v, q);
}

static bool coord_ok(rmk_real x)
{
    return rmk_isfinite(x) && rmk_abs(x) <= RMK_MESH2_COORD_MAX;
}

int rmk_smooth_restart_lagged(rmk_smooth *s)
{
    int st = rmk_smooth_restart(s);
    if (st == RMK_OK && s->next_scale > R0) {
        s->lagged = true;
    }
    return st;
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
    if (rmk_project_point(s->prm.sdf, q, &pp, q, &res) != RMK_OK) {
        return false;
    }
    s->report.projected++;
    return true;
}

/* An interior vertex must stay strictly inside the domain. */
static bool inside(const rmk_smooth *s, const rmk_real c[2])
{
    rmk_real d;
    if (s->prm.sdf == NULL) {
        return true;
    }
    d = s->prm.sdf->phi(c, s->prm.sdf->ctx);
    return d < R0; /* false for NaN too */
}

/* The move of one vertex (phase PH_MOVE). */
static int move_vertex(rmk_smooth *s, rmk_index v)
{
    rmk_mesh2 *m = s->mesh;
    rmk_real *p = &m->xy[2u * (size_t)v];
    rmk_real fx = s->force[2u * (size_t)v];
    rmk_real fy = s->force[2u * (size_t)v + 1u];
    rmk_real q[2];
    rmk_real dx;
    rmk_real dy;
    rmk_real hv;
    rmk_real want;
    bool interior = (m->vflag[v] & RMK_VF_BOUNDARY) == 0u;
    unsigned k;
    int st;
    if (!rmk_mesh2_vertex_live(m, v) || (m->vflag[v] & (RMK_VF_FIXED | RMK_VF_CORNER)) != 0u) {
        return RMK_OK;
    }
    st = size_at(m, &s->prm.size, v, &hv);
    if (st != RMK_OK) {
        s->report.index = (size_t)v;
        return st;
    }
    q[0] = p[0] + s->prm.dt * fx;
    q[1] = p[1] + s->prm.dt * fy;
    want = s->prm.dt * rmk_sqrt(fx * fx + fy * fy) / hv;
    if (interior && want > s->report.max_move) {
        s->report.max_move = want;
    }
    if (!interior && s->prm.sdf != NULL && !project_candidate(s, hv, q)) {
        s->report.project_failed++;
        return RMK_OK;
    }
    dx = q[0] - p[0];
    dy = q[1] - p[1];
    if (dx == R0 && dy == R0) {
        return RMK_OK;
    }
    for (k = 0u; k <= s->prm.halvings; k++) { /* at most halvings + 1 tries */
        rmk_real c[2];
        c[0] = p[0] + dx;
        c[1] = p[1] + dy;
        if (coord_ok(c[0]) && coord_ok(c[1]) && (!interior || inside(s, c)) &&
            fan_ok(m, v, c)) {
            rmk_real moved = rmk_sqrt(dx * dx + dy * dy) / hv;
            p[0] = c[0];
            p[1] = c[1];
            s->report.moved++;
            if (k > 0u) {
                s->report.shortened++;
            }
            if (interior && moved > s->report.max_moved) {
                s->report.max_moved = moved;
            }
            if (!interior && moved > s->report.max_boundary) {
                s->report.max_boundary = moved;
            }
            return RMK_OK;
        }
        dx *= RMK_R(0.5);
        dy *= RMK_R(0.5);
    }
    s->report.held++;
    return RMK_OK;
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
    case PH_FORCES:
        return 3u * (size_t)s->mesh->nt;
    case PH_QUALITY:
        return s->no_quality ? 0u : (size_t)s->mesh->nt;
    default:
        return 0u;
    }
}

int rmk_smooth_step(rmk_smooth *s, size_t budget, rmk_smooth_report *report)
{
    rmk_mesh2 *m;
    size_t used = 0u;
    int st = RMK_OK;
    if (s == NULL || s->mesh == NULL || s->force == NULL) {
        return RMK_E_ARG;
    }
    m = s->mesh;
    /* Each pass of this loop spends one unit or changes phase; there are
     * five phases of nv, 3 nt, 3 nt, nv and nt slots. */
    while (s->phase != PH_DONE) {
        size_t n;
        if (used >= budget && s->cursor < phase_len(s)) {
            break; /* a unit is needed; phase changes are free */
        }
        switch (s->phase) {
        case PH_CLEAR:
            n = (size_t)m->nv;
            if (s->cursor < n) {
                /* a tight loop over the slots this budget allows */
                size_t lim = budget - used < n - s->cursor ? s->cursor + (budget - used) : n;
                while (s->cursor < lim && st == RMK_OK) { /* at most n slots */
                    s->force[2u * s->cursor] = R0;
                    s->force[2u * s->cursor + 1u] = R0;
                    s->cursor++;
                    used++;
                }
            } else {
                s->phase = PH_SUMS;
                s->cursor = 0u;
            }
            break;
        case PH_SUMS:
            n = s->lagged ? 0u : 3u * (size_t)m->nt;
            if (s->cursor < n) {
                /* a tight loop over the slots this budget allows */
                size_t lim = budget - used < n - s->cursor ? s->cursor + (budget - used) : n;
                while (s->cursor < lim && st == RMK_OK) { /* at most n slots */
                    rmk_index e = (rmk_index)s->cursor;
                    s->cursor++;
                    used++;
                    if (edge_rep(m, e)) {
                        rmk_index a = rmk_edge_org(m, e);
                        rmk_index b = rmk_edge_dest(m, e);
                        rmk_real dx = m->xy[2u * (size_t)b] - m->xy[2u * (size_t)a];
                        rmk_real dy = m->xy[2u * (size_t)b + 1u] - m->xy[2u * (size_t)a + 1u];
                        rmk_real h;
                        st = size_mid(m, &s->prm.size, a, b, &h);
                        if (st != RMK_OK) {
                            s->report.index = (size_t)e;
                            s->phase = PH_DONE;
                            break;
                        }
                        s->sum_l2 += dx * dx + dy * dy;
                        s->sum_h2 += h * h;
                        s->report.edges++;
                    }
                }
            } else {
                if (s->lagged) {
                    s->report.scale = s->next_scale;
                } else {
                    s->report.scale = s->sum_h2 > R0
                                          ? s->prm.fscale * rmk_sqrt(s->sum_l2 / s->sum_h2)
                                          : R0;
                }
                s->sum_l2 = R0;
                s->sum_h2 = R0;
                s->phase = PH_FORCES;
                s->cursor = 0u;
            }
            break;
        case PH_FORCES:
            n = 3u * (size_t)m->nt;
            if (s->cursor < n) {
                /* a tight loop over the slots this budget allows */
                size_t lim = budget - used < n - s->cursor ? s->cursor + (budget - used) : n;
                while (s->cursor < lim && st == RMK_OK) { /* at most n slots */
                    rmk_index e = (rmk_index)s->cursor;
                    s->cursor++;
                    used++;
                    if (edge_rep(m, e)) {
                        rmk_index a = rmk_edge_org(m, e);
                        rmk_index b = rmk_edge_dest(m, e);
                        rmk_real dx = m->xy[2u * (size_t)b] - m->xy[2u * (size_t)a];
                        rmk_real dy = m->xy[2u * (size_t)b + 1u] - m->xy[2u * (size_t)a + 1u];
                        rmk_real l = rmk_sqrt(dx * dx + dy * dy);
                        rmk_real h;
                        rmk_real l0;
                        st = size_mid(m, &s->prm.size, a, b, &h);
                        if (st != RMK_OK) {
                            s->report.index = (size_t)e;
                            s->phase = PH_DONE;
                            break;
                        }
                        s->sum_l2 += dx * dx + dy * dy;
                    s->sum_h2 += h * h;
                    if (s->lagged) {
                        s->report.edges++;
                    }
                    l0 = s->report.scale * h;
                        if (l < l0 && l > R0) {
                            rmk_real c = (l0 - l) / l; /* force (l0 - l) along the unit vector */
                            rmk_real gx = c * dx;
                            rmk_real gy = c * dy;
                            s->force[2u * (size_t)b] += gx;
                            s->force[2u * (size_t)b + 1u] += gy;
                            s->force[2u * (size_t)a] -= gx;
                            s->force[2u * (size_t)a + 1u] -= gy;
                            s->report.pushing++;
                        }
                    }
                }
            } else {
                /* the scale of these positions, for a lagged next iteration */
                s->next_scale = s->sum_h2 > R0
                                    ? s->prm.fscale * rmk_sqrt(s->sum_l2 / s->sum_h2)
                                    : R0;
                s->phase = PH_MOVE;
                s->cursor = 0u;
            }
            break;
        case PH_MOVE:
            n = (size_t)m->nv;
            if (s->cursor < n) {
                /* a tight loop over the slots this budget allows */
                size_t lim = budget - used < n - s->cursor ? s->cursor + (budget - used) : n;
                while (s->cursor < lim && st == RMK_OK) { /* at most n slots */
                    rmk_index v = (rmk_index)s->cursor;
                    s->cursor++;
                    used++;
                    st = move_vertex(s, v);
                    if (st != RMK_OK) {
                        s->phase = PH_DONE;
                    }
                }
            } else {
                s->phase = PH_QUALITY;
                s->cursor = 0u;
            }
            break;
        case PH_QUALITY:
            n = s->no_quality ? 0u : (size_t)m->nt;
            if (s->cursor < n) {
                /* a tight loop over the slots this budget allows */
                size_t lim = budget - used < n - s->cursor ? s->cursor + (budget - used) : n;
                while (s->cursor < lim && st == RMK_OK) { /* at most n slots */
                    size_t t = s->cursor;
                    s->cursor++;
                    used++;
                    if (m->tri[3u * t] != RMK_NONE) {
                        const rmk_index *c = &m->tri[3u * t];
                        rmk_real q = rmk_tri_quality(&m->xy[2u * (size_t)c[0]],
                                                     &m->xy[2u * (size_t)c[1]],
                                                     &m->xy[2u * (size_t)c[2]]);
                        if (s->report.triangles == 0u || q < s->report.min_q) {
                            s->report.min_q = q;
                        }
                        s->sum_q += q;
                        s->report.triangles++;
                    }
                }
            } else {
                if (s->report.triangles > 0u) {
                    s->report.mean_q = s->sum_q / (rmk_real)s->report.triangles;
                }
                s->phase = PH_DONE;
            }
            break;
        default:
            s->phase = PH_DONE;
            break;
        }
        if (st != RMK_OK) {
            break;
        }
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
 * OPT_MAX_FAN. */
static bool fan_quality(const rmk_mesh2 *m, rmk_index v, const rmk_real p[2], rmk_real *qmin,
                        rmk_real *qsum)
{
    rmk_index e0 = m->vtri[v];
    rmk_index e = e0;
    size_t k;
    rmk_real lo = RMK_R(2.0);
    rmk_real sum = R0;
    for (k = 0u; k < OPT_MAX_FAN; k++) { /* at most OPT_MAX_FAN triangles */
        const rmk_real *b = &m->xy[2u * (size_t)rmk_edge_dest(m, e)];
        const rmk_real *c = &m->xy[2u * (size_t)m->tri[rmk_edge_prev(e)]];
        rmk_real q;
        if (rmk_orient2d(p, b, c) <= 0) {
            return false;
        }
        q = rmk_tri_quality(p, b, c);
        if (q < lo) {
            lo = q;
        }
        sum += q;
        e = rmk_edge_turn_ccw(m, e);
        if (e == RMK_NONE || e == e0) {
            *qmin = lo;
            *qsum = sum;
            return windings_ok(m, v, p);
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

int rmk_smooth_vertex_opt(rmk_mesh2 *m, const rmk_sdf *sdf, rmk_index v, bool *moved)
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
    if (!fan_quality(m, v, p, &q0, &s0) || !fan_targets(m, v, tg[0], tg[1])) {
        return RMK_OK;
    }
    tg[2][0] = (p[0] + tg[0][0]) * RMK_R(0.5);
    tg[2][1] = (p[1] + tg[0][1]) * RMK_R(0.5);
    tg[3][0] = (p[0] + tg[1][0]) * RMK_R(0.5);
    tg[3][1] = (p[1] + tg[1][1]) * RMK_R(0.5);
    for (k = 0u; k < 4u; k++) { /* four candidates */
        rmk_real c[2];
        rmk_real q1;
        rmk_real s1;
        c[0] = tg[k][0];
        c[1] = tg[k][1];
        if (boundary) {
            rmk_project_params pp;
            rmk_real dx = c[0] - p[0];
            rmk_real dy = c[1] - p[1];
            rmk_real hl = rmk_sqrt(dx * dx + dy * dy);
            if (!(hl > R0)) {
                continue;
            }
            pp.h = hl;
            pp.tol = RMK_R(16.0) * RMK_REAL_EPSILON * (hl + rmk_abs(c[0]) + rmk_abs(c[1]));
            pp.max_iter = RMK_SMOOTH_PROJECT_STEPS;
            if (rmk_project_point(sdf, c, &pp, c, NULL) != RMK_OK) {
                continue;
            }
        } else if (sdf != NULL && sdf->phi != NULL && !(sdf->phi(c, sdf->ctx) < R0)) {
            continue;
        }
        if (!coord_ok(c[0]) || !coord_ok(c[1]) || (c[0] == p[0] && c[1] == p[1])) {
            continue;
        }
        if (!fan_quality(m, v, c, &q1, &s1)) {
            continue;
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
