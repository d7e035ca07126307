/*
 * rmk_gradlimit.c - the ordered gradient limiter; see rmk_gradlimit.h and
 * docs/gradlimit.md.
 *
 * State per vertex slot v (all in the caller's scratch arena):
 *   h[v]   the current value (starts at h0[v], only ever decreases);
 *   src[v] the vertex whose cone h0[src] + g |x - x_src| the value came
 *          from (src[v] = v at the start);
 *   pos[v] v's slot in the heap, RMK_NONE when v is not in it. A live vertex
 *          not in the heap is "frozen".
 * The heap holds vertex indices ordered by (h, index): a strict total order,
 * so the pop sequence, and with it every result bit, depends only on the
 * input values and the vertex numbering, never on the platform.
 */
#include "rmk_gradlimit.h"
#include "rmk_math.h"

#if RMK_REAL_DOUBLE
#define GL_REOPEN_TOL_DEFAULT RMK_R(1e-6)
#else
#define GL_REOPEN_TOL_DEFAULT RMK_R(1e-5)
#endif

typedef struct gl_state {
    const rmk_mesh2 *m;
    const rmk_real *h0;
    rmk_real *h;
    rmk_index *src;
    rmk_real *h2;       /* the cone of src2 at the vertex, RMK_REAL_MAX if none */
    rmk_index *src2;    /* the best other source seen, RMK_NONE if none */
    rmk_index *heap;
    rmk_real *hkey;     /* hkey[k] = h[heap[k]] */
    rmk_index *pos;
    size_t n;           /* entries in the heap */
    rmk_real g;
    rmk_real tol;
    size_t reopen_left; /* re-openings still allowed */
    size_t reopened;
    rmk_gradlimit_method method;
} gl_state;

/* ------------------------------------------------------------ the heap */

/* Heap order (key, vertex): keys are copied into the heap (hkey) so the
 * sifts read contiguous memory. */
static bool gl_before(rmk_real ha, rmk_index a, rmk_real hb, rmk_index b)
{
    return ha < hb || (ha == hb && a < b);
}

static void gl_place(gl_state *s, size_t i, rmk_real key, rmk_index v)
{
    s->hkey[i] = key;
    s->heap[i] = v;
    s->pos[v] = (rmk_index)i;
}

/* Moves vertex v with key `key` from slot i up to its place. At most
 * log2(n) + 1 steps: every step halves i. */
static void gl_sift_up(gl_state *s, size_t i, rmk_real key, rmk_index v)
{
    while (i > 0u) { /* bound: log2(n) halvings */
        size_t parent = (i - 1u) / 2u;
        if (!gl_before(key, v, s->hkey[parent], s->heap[parent])) {
            break;
        }
        gl_place(s, i, s->hkey[parent], s->heap[parent]);
        i = parent;
    }
    gl_place(s, i, key, v);
}

/* Moves the entry at slot i down to its place. At most log2(n) + 1 steps:
 * every step doubles i (plus one) until it passes n. */
static void gl_sift_down(gl_state *s, size_t i)
{
    rmk_real key = s->hkey[i];
    rmk_index v = s->heap[i];
    for (;;) { /* bound: log2(n) doublings */
        size_t c = 2u * i + 1u;
        if (c >= s->n) {
            break;
        }
        if (c + 1u < s->n && gl_before(s->hkey[c + 1u], s->heap[c + 1u], s->hkey[c], s->heap[c])) {
            c++;
        }
        if (!gl_before(s->hkey[c], s->heap[c], key, v)) {
            break;
        }
        gl_place(s, i, s->hkey[c], s->heap[c]);
        i = c;
    }
    gl_place(s, i, key, v);
}

static rmk_index gl_pop(gl_state *s)
{
    rmk_index v = s->heap[0];
    s->n--;
    if (s->n > 0u) {
        gl_place(s, 0u, s->hkey[s->n], s->heap[s->n]);
        gl_sift_down(s, 0u);
    }
    s->pos[v] = RMK_NONE;
    return v;
}

static void gl_push(gl_state *s, rmk_index v)
{
    s->n++;
    gl_sift_up(s, s->n - 1u, s->h[v], v);
}

/* ------------------------------------------------------------ geometry */

static rmk_real gl_dist(const rmk_real *p, const rmk_real *q)
{
    rmk_real dx = q[0] - p[0];
    rmk_real dy = q[1] - p[1];
    return rmk_sqrt(dx * dx + dy * dy);
}

/* Does the direction from xi to xs lie in the closed angle of the
 * counter-clockwise triangle (xi, xp, xq) at xi? Both tests are exact
 * antisymmetric cross products, so the sectors of the triangles around a
 * vertex cover every direction once (a direction on a shared edge passes
 * in both triangles). */
static bool gl_in_sector(const rmk_real *xi, const rmk_real *xp, const rmk_real *xq,
                         const rmk_real *xs)
{
    rmk_real ax = xp[0] - xi[0], ay = xp[1] - xi[1];
    rmk_real bx = xq[0] - xi[0], by = xq[1] - xi[1];
    rmk_real wx = xs[0] - xi[0], wy = xs[1] - xi[1];
    return ax * wy - ay * wx >= RMK_R(0.0) && wx * by - wy * bx >= RMK_R(0.0);
}

/* The triangle update: the least of f(t) = hj + t (hk - hj) + g |xj + t (xk - xj) - xi|
 * over t in (0, 1) (DESIGN step 2). Returns false when the minimum is at an
 * end point (those are the edge candidates) or the edge is degenerate;
 * else the value in *out and the parameter in *t_out. */
static bool gl_tri_update(const rmk_real *xi, const rmk_real *xj, const rmk_real *xk, rmk_real hj,
                          rmk_real hk, rmk_real g, rmk_real *out, rmk_real *t_out)
{
    rmk_real dx = xj[0] - xi[0], dy = xj[1] - xi[1];
    rmk_real ex = xk[0] - xj[0], ey = xk[1] - xj[1];
    rmk_real ee = ex * ex + ey * ey;
    rmk_real le;
    rmk_real sl;
    rmk_real dh = hk - hj;
    rmk_real delta;
    rmk_real t;
    rmk_real px, py;
    if (!(ee > RMK_R(0.0))) {
        return false;
    }
    le = rmk_sqrt(ee);
    sl = dh / (g * le);
    if (!(sl > RMK_R(-1.0) && sl < RMK_R(1.0))) {
        return false; /* |dh| >= g |e|: the best point is an end */
    }
    delta = rmk_abs(dx * ey - dy * ex) / le; /* distance from xi to the line */
    t = -(dx * ex + dy * ey) / ee - sl * delta / (le * rmk_sqrt(RMK_R(1.0) - sl * sl));
    if (!(t > RMK_R(0.0) && t < RMK_R(1.0))) {
        return false;
    }
    px = dx + t * ex;
    py = dy + t * ey;
    *out = hj + t * dh + g * rmk_sqrt(px * px + py * py);
    *t_out = t;
    return true;
}

/* ------------------------------------------------------------ relaxation */

/* The two best candidates for one vertex with distinct sources. */
typedef struct gl_pair {
    rmk_real c1;
    rmk_index s1;
    rmk_real c2; /* RMK_REAL_MAX when there is none */
    rmk_index s2;
} gl_pair;

static void gl_pair_add(gl_pair *b, rmk_real c, rmk_index sv)
{
    if (c < b->c1) {
        if (sv != b->s1) {
            b->c2 = b->c1;
            b->s2 = b->s1;
        }
        b->c1 = c;
        b->s1 = sv;
    } else if (sv != b->s1 && c < b->c2) {
        b->c2 = c;
        b->s2 = sv;
    }
}

/* Merges the candidates b into vertex i. A trial vertex takes any lower
 * value (and moves up the heap); a frozen one is re-opened only when the
 * drop exceeds tol * h and the cap allows, else the candidate is dropped.
 * The second source of a vertex is a hint for its neighbours only, so it
 * is kept up to date for trial vertices alone. */
static void gl_offer(gl_state *s, rmk_index i, const gl_pair *b)
{
    rmk_real hi = s->h[i];
    bool trial = s->pos[i] != RMK_NONE;
    gl_pair cur;
    if (!trial) {
        if (!(b->c1 < hi - s->tol * hi) || s->reopen_left == 0u) {
            return;
        }
        s->reopen_left--;
        s->reopened++;
    } else if (!(b->c1 < hi) && !(b->c1 < s->h2[i] || b->c2 < s->h2[i])) {
        return;
    }
    cur.c1 = hi;
    cur.s1 = s->src[i];
    cur.c2 = s->h2[i];
    cur.s2 = s->src2[i];
    gl_pair_add(&cur, b->c1, b->s1);
    if (b->c2 < cur.c2) {
        gl_pair_add(&cur, b->c2, b->s2);
    }
    s->h[i] = cur.c1;
    s->src[i] = cur.s1;
    s->h2[i] = cur.c2;
    s->src2[i] = cur.s2;
    if (!trial) {
        gl_push(s, i);
    } else if (cur.c1 < hi) {
        gl_sift_up(s, s->pos[i], cur.c1, i);
    }
}

/* Offers the cone of source sv at xi to b if it is lower than what b has
 * and the straight line from sv reaches xi through the triangle
 * (xi, xp, xq): sector test at xi. */
static void gl_try_cone(const gl_state *s, gl_pair *b, const rmk_real *xi, const rmk_real *xp,
                        const rmk_real *xq, rmk_index sv)
{
    const rmk_real *xs;
    rmk_real c;
    if (sv == RMK_NONE || sv == b->s1 || sv == b->s2) {
        return;
    }
    xs = &s->m->xy[2u * (size_t)sv];
    c = s->h0[sv] + s->g * gl_dist(xi, xs);
    if (c < b->c2 && gl_in_sector(xi, xp, xq, xs)) {
        gl_pair_add(b, c, sv);
    }
}

/* Relaxes corner i of the counter-clockwise triangle (i, p, q) from the
 * vertex just frozen, which is p (p_popped) or q. opp is the twin of the
 * edge (p, q) opposite i, RMK_NONE on the boundary: a straight line from a
 * source can only reach i through this triangle across an interior edge. */
static void gl_relax(gl_state *s, rmk_index i, rmk_index p, rmk_index q, bool p_popped,
                     rmk_index opp)
{
    const rmk_real *xy = s->m->xy;
    rmk_index j = p_popped ? p : q;
    rmk_index k = p_popped ? q : p;
    const rmk_real *xi = &xy[2u * (size_t)i];
    const rmk_real *xj = &xy[2u * (size_t)j];
    const rmk_real *xk = &xy[2u * (size_t)k];
    bool k_frozen = s->pos[k] == RMK_NONE;
    bool i_frozen = s->pos[i] == RMK_NONE;
    gl_pair b;
    rmk_real c;
    rmk_real t;
    if (i_frozen && s->reopen_left == 0u) {
        return; /* nothing could change it */
    }
    b.c1 = s->h[j] + s->g * gl_dist(xi, xj);
    b.s1 = s->src[j];
    b.c2 = RMK_REAL_MAX;
    b.s2 = RMK_NONE;
    if (s->method == RMK_GRADLIMIT_CONE) {
        const rmk_real *xp = &xy[2u * (size_t)p];
        const rmk_real *xq = &xy[2u * (size_t)q];
        rmk_index sj = s->src[j];
        rmk_real cj = s->h0[sj] + s->g * gl_dist(xi, &xy[2u * (size_t)sj]);
        /* The triangle update, floored by the lower of the cones of the
         * sources of j and k (seen through this triangle or not), so it
         * never goes below the brute-force value. */
        if (k_frozen && gl_tri_update(xi, xj, xk, s->h[j], s->h[k], s->g, &c, &t)) {
            rmk_index sk = s->src[k];
            rmk_real ck = s->h0[sk] + s->g * gl_dist(xi, &xy[2u * (size_t)sk]);
            rmk_real low = cj;
            rmk_index lsrc = sj;
            if (ck < cj) {
                low = ck;
                lsrc = sk;
            }
            gl_pair_add(&b, c < low ? low : c, lsrc);
        }
        if (opp != RMK_NONE) {
            rmk_index o = s->m->tri[rmk_edge_prev(opp)];
            if (cj < b.c2 && gl_in_sector(xi, xp, xq, &xy[2u * (size_t)sj])) {
                gl_pair_add(&b, cj, sj);
            }
            /* A frozen corner is re-opened by what changed: j's value and
             * source and the triangle update; the other candidates were
             * offered before it froze. */
            if (i_frozen) {
                gl_offer(s, i, &b);
                return;
            }
            gl_try_cone(s, &b, xi, xp, xq, s->src2[j]);
            if (k_frozen) {
                gl_try_cone(s, &b, xi, xp, xq, s->src[k]);
                gl_try_cone(s, &b, xi, xp, xq, s->src2[k]);
            }
            /* One triangle further: the apex o across (p, q). A line from
             * o (or its sources) that passes the sector test crosses (p, q)
             * and stays inside the two triangles. */
            if (s->pos[o] == RMK_NONE) {
                const rmk_real *xo = &xy[2u * (size_t)o];
                c = s->h[o] + s->g * gl_dist(xi, xo);
                if (c < b.c2 && gl_in_sector(xi, xp, xq, xo)) {
                    gl_pair_add(&b, c, s->src[o]);
                }
                gl_try_cone(s, &b, xi, xp, xq, s->src[o]);
                gl_try_cone(s, &b, xi, xp, xq, s->src2[o]);
            }
        }
    } else if (s->method == RMK_GRADLIMIT_TRIANGLE && k_frozen &&
               gl_tri_update(xi, xj, xk, s->h[j], s->h[k], s->g, &c, &t) && c < b.c1) {
        b.c1 = c;
        b.s1 = t < RMK_R(0.5) ? s->src[j] : s->src[k];
    }
    gl_offer(s, i, &b);
}

/* The twin of half-edge e, or RMK_NONE on the boundary (also for a twin
 * out of range, so an invalid adjacency cannot make the solver read
 * outside the arrays). */
static rmk_index gl_twin(const rmk_mesh2 *m, rmk_index e)
{
    rmk_index o = m->adj[e];
    if (o == RMK_NONE || (size_t)o >= 3u * (size_t)m->nt || m->tri[rmk_edge_prev(o)] >= m->nv) {
        return RMK_NONE;
    }
    return o;
}

/* Walks the fan of v (frozen just now) and relaxes the two other corners
 * of each triangle. At most nt + 1 steps; a walk that does not end is an
 * invalid mesh. */
static int gl_relax_fan(gl_state *s, rmk_index v)
{
    const rmk_mesh2 *m = s->m;
    size_t ne = 3u * (size_t)m->nt;
    rmk_index e0 = m->vtri[v];
    rmk_index e = e0;
    size_t steps;
    for (steps = 0u; steps <= (size_t)m->nt; steps++) { /* bound: a fan has <= nt triangles */
        rmk_index en;
        rmk_index ep;
        rmk_index a;
        rmk_index b;
        if ((size_t)e >= ne || m->tri[e] != v || !rmk_mesh2_triangle_live(m, rmk_edge_tri(e))) {
            return RMK_E_INVALID;
        }
        en = rmk_edge_next(e);
        ep = rmk_edge_prev(e);
        a = m->tri[en];
        b = m->tri[ep];
        if (a >= m->nv || b >= m->nv) {
            return RMK_E_INVALID;
        }
        /* Triangle (v, a, b): a sees (a, b, v), opposite edge b->v = ep;
         * b sees (b, v, a), opposite edge v->a = e. */
        gl_relax(s, a, b, v, false, gl_twin(m, ep));
        gl_relax(s, b, v, a, true, gl_twin(m, e));
        e = rmk_edge_turn_ccw(m, e);
        if (e == RMK_NONE || e == e0) {
            return RMK_OK;
        }
    }
    return RMK_E_INVALID;
}

/* ------------------------------------------------------------ public */

int rmk_gradlimit_defaults(rmk_gradlimit_options *opt, rmk_real g)
{
    if (opt == NULL) {
        return RMK_E_ARG;
    }
    opt->g = g;
    opt->method = RMK_GRADLIMIT_CONE;
    opt->max_reopen = RMK_GRADLIMIT_REOPEN_AUTO;
    opt->reopen_tol = GL_REOPEN_TOL_DEFAULT;
    opt->max_pops = 0u;
    return RMK_OK;
}

static void gl_report_clear(rmk_gradlimit_report *r)
{
    if (r != NULL) {
        r->pops = 0u;
        r->reopened = 0u;
        r->lowered = 0u;
        r->from_cone = 0u;
        r->index = 0u;
    }
}

int rmk_gradlimit_run(const rmk_mesh2 *mesh, rmk_arena *scratch, const rmk_gradlimit_options *opt,
                      const rmk_real *h0, rmk_real *h_out, rmk_gradlimit_report *report)
{
    gl_state s;
    size_t nv;
    size_t v;
    size_t live = 0u;
    size_t pops = 0u;
    size_t mark;
    int st = RMK_OK;
    gl_report_clear(report);
    if (mesh == NULL || scratch == NULL || opt == NULL || h0 == NULL || h_out == NULL) {
        return RMK_E_ARG;
    }
    if (!rmk_isfinite(opt->g) || !(opt->g > RMK_R(0.0)) || !rmk_isfinite(opt->reopen_tol) ||
        !(opt->reopen_tol >= RMK_R(0.0)) ||
        (opt->method != RMK_GRADLIMIT_CONE && opt->method != RMK_GRADLIMIT_TRIANGLE &&
         opt->method != RMK_GRADLIMIT_EDGE)) {
        return RMK_E_ARG;
    }
    if (mesh->nv > mesh->max_vertices || mesh->nt > mesh->max_triangles) {
        return RMK_E_INVALID;
    }
    nv = (size_t)mesh->nv;
    /* Check everything before any work: h0 at the live vertices, and that
     * each live vertex starts a live triangle. */
    for (v = 0u; v < nv; v++) { /* bound: nv */
        rmk_index e;
        if (!rmk_mesh2_vertex_live(mesh, (rmk_index)v)) {
            continue;
        }
        if (!rmk_isfinite(h0[v]) || !(h0[v] > RMK_R(0.0))) {
            if (report != NULL) {
                report->index = v;
            }
            return rmk_isfinite(h0[v]) ? RMK_E_ARG : RMK_E_NONFINITE;
        }
        e = mesh->vtri[v];
        if ((size_t)e >= 3u * (size_t)mesh->nt || mesh->tri[e] != (rmk_index)v ||
            !rmk_mesh2_triangle_live(mesh, rmk_edge_tri(e))) {
            return RMK_E_INVALID;
        }
        live++;
    }
    if (live == 0u) {
        return RMK_OK; /* nothing to limit, nothing to write */
    }
    mark = rmk_arena_mark(scratch);
    s.h = (rmk_real *)rmk_arena_alloc(scratch, nv * sizeof(rmk_real), RMK_ARENA_ALIGN);
    s.src = (rmk_index *)rmk_arena_alloc(scratch, nv * sizeof(rmk_index), RMK_ARENA_ALIGN);
    s.heap = (rmk_index *)rmk_arena_alloc(scratch, nv * sizeof(rmk_index), RMK_ARENA_ALIGN);
    s.pos = (rmk_index *)rmk_arena_alloc(scratch, nv * sizeof(rmk_index), RMK_ARENA_ALIGN);
    s.hkey = (rmk_real *)rmk_arena_alloc(scratch, nv * sizeof(rmk_real), RMK_ARENA_ALIGN);
    s.h2 = (rmk_real *)rmk_arena_alloc(scratch, nv * sizeof(rmk_real), RMK_ARENA_ALIGN);
    s.src2 = (rmk_index *)rmk_arena_alloc(scratch, nv * sizeof(rmk_index), RMK_ARENA_ALIGN);
    if (s.h == NULL || s.src == NULL || s.heap == NULL || s.pos == NULL || s.hkey == NULL || s.h2 == NULL ||
        s.src2 == NULL) {
        (void)rmk_arena_rollback(scratch, mark);
        return RMK_E_NOMEM;
    }
    s.m = mesh;
    s.h0 = h0;
    s.g = opt->g;
    s.tol = opt->reopen_tol;
    s.method = opt->method;
    s.reopen_left = opt->max_reopen == RMK_GRADLIMIT_REOPEN_AUTO ? live : opt->max_reopen;
    s.reopened = 0u;
    s.n = 0u;
    for (v = 0u; v < nv; v++) { /* bound: nv */
        s.pos[v] = RMK_NONE;
        s.src[v] = (rmk_index)v;
        s.h2[v] = RMK_REAL_MAX;
        s.src2[v] = RMK_NONE;
        if (rmk_mesh2_vertex_live(mesh, (rmk_index)v)) {
            s.h[v] = h0[v];
            s.heap[s.n] = (rmk_index)v;
            s.hkey[s.n] = h0[v];
            s.pos[v] = (rmk_index)s.n;
            s.n++;
        }
    }
    for (v = s.n / 2u; v > 0u; v--) { /* bound: n/2 sift-downs (heapify) */
        gl_sift_down(&s, v - 1u);
    }
    /* Each pop freezes one vertex; a vertex comes back only through a
     * re-opening, so pops <= live + max_reopen. */
    while (s.n > 0u) { /* bound: live + reopen cap pops */
        rmk_index u;
        if (opt->max_pops != 0u && pops >= opt->max_pops) {
            st = RMK_E_BUDGET;
            break;
        }
        u = gl_pop(&s);
        pops++;
        st = gl_relax_fan(&s, u);
        if (st != RMK_OK) {
            break;
        }
    }
    if (st == RMK_OK) {
        size_t lowered = 0u;
        size_t from_cone = 0u;
        /* Count first, write second: h_out may be h0. */
        for (v = 0u; v < nv; v++) { /* bound: nv */
            rmk_index sv = s.src[v];
            if (rmk_mesh2_vertex_live(mesh, (rmk_index)v)) {
                lowered += s.h[v] < h0[v] ? 1u : 0u;
                from_cone += (s.h[v] == h0[sv] + s.g * gl_dist(&mesh->xy[2u * v],
                                                                 &mesh->xy[2u * (size_t)sv])) ? 1u : 0u;
            }
        }
        for (v = 0u; v < nv; v++) { /* bound: nv */
            if (rmk_mesh2_vertex_live(mesh, (rmk_index)v)) {
                h_out[v] = s.h[v];
            }
        }
        if (report != NULL) {
            report->lowered = lowered;
            report->from_cone = from_cone;
        }
    }
    if (report != NULL) {
        report->pops = pops;
        report->reopened = s.reopened;
    }
    (void)rmk_arena_rollback(scratch, mark);
    return st;
}

int rmk_gradlimit(const rmk_mesh2 *mesh, rmk_arena *scratch, rmk_real g, const rmk_real *h0,
                  rmk_real *h_out, rmk_gradlimit_report *report)
{
    rmk_gradlimit_options opt;
    (void)rmk_gradlimit_defaults(&opt, g);
    return rmk_gradlimit_run(mesh, scratch, &opt, h0, h_out, report);
}
