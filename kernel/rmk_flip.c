/*
 * rmk_flip.c - edge flip and the two rules that ask for one. See rmk_ops.h.
 *
 * e = a -> b in t1 = (a, b, c) with n1 = next(e) = b -> c, p1 = prev(e) =
 * c -> a; twin o = b -> a in t2 = (b, a, d) with n2 = a -> d, p2 = d -> b.
 * After the flip the same six slots hold
 *   t1: e = d -> c, n1 = c -> a, p1 = a -> d      (triangle (c, a, d))
 *   t2: o = c -> d, n2 = d -> b, p2 = b -> c      (triangle (d, b, c))
 * so e <-> o stay twins, and each outer side moves to the slot that now
 * runs the same way: c -> a from p1 to n1, a -> d from n2 to p1, d -> b
 * from p2 to n2, b -> c from n1 to p2. A vertex whose link was one of the
 * six half-edges moves to the slot now leaving it along the same outer
 * side (or the new diagonal), which keeps boundary links on the boundary.
 */
#include "rmk_ops.h"
#include "rmk_slots.h"
#include "rmk_math.h"
#include "rmk_predicates.h"

typedef struct quad {
    rmk_index e, n1, p1, o, n2, p2;
    rmk_index a, b, c, d;
} quad;

static int read_quad(const rmk_mesh2 *m, rmk_index e, quad *q, rmk_op_why *why)
{
    if (m == NULL) {
        return rmk_slots_result(why, RMK_WHY_ARG, RMK_E_ARG);
    }
    if (!rmk_slots_edge_live(m, e)) {
        return rmk_slots_result(why, RMK_WHY_BAD_EDGE, RMK_E_INDEX);
    }
    q->e = e;
    q->o = m->adj[e];
    if (q->o == RMK_NONE) {
        return rmk_slots_result(why, RMK_WHY_BOUNDARY_EDGE, RMK_E_REFUSED);
    }
    q->n1 = rmk_edge_next(e);
    q->p1 = rmk_edge_prev(e);
    q->n2 = rmk_edge_next(q->o);
    q->p2 = rmk_edge_prev(q->o);
    q->a = m->tri[e];
    q->b = m->tri[q->n1];
    q->c = m->tri[q->p1];
    q->d = m->tri[q->p2];
    return rmk_slots_result(why, RMK_WHY_NONE, RMK_OK);
}

static const rmk_real *pos(const rmk_mesh2 *m, rmk_index v) { return &m->xy[2u * (size_t)v]; }

/* Is there an edge v - target? Walks v's fan (at most RMK_OPS_MAX_DEGREE
 * triangles). Returns 1 yes, 0 no, -1 fan too long to tell. */
static int joined(const rmk_mesh2 *m, rmk_index v, rmk_index target)
{
    rmk_index start = m->vtri[v];
    rmk_index h = start;
    unsigned k;
    for (k = 0u; k < RMK_OPS_MAX_DEGREE; k++) { /* at most RMK_OPS_MAX_DEGREE steps */
        rmk_index next;
        if (rmk_edge_dest(m, h) == target) {
            return 1;
        }
        next = rmk_edge_turn_ccw(m, h);
        if (next == RMK_NONE) { /* open fan: one more neighbour behind the last triangle */
            return m->tri[rmk_edge_prev(h)] == target ? 1 : 0;
        }
        if (next == start) {
            return 0;
        }
        h = next;
    }
    return -1;
}

static int flip_check(const rmk_mesh2 *m, const quad *q, rmk_op_why *why)
{
    /* Topology first: c - d must not exist yet. (In a mesh that does not
     * overlap itself a strictly convex quad cannot have it, but the checker
     * only guarantees orientation, not embedding.) */
    int j = joined(m, q->c, q->d);
    if (j < 0) {
        j = joined(m, q->d, q->c);
    }
    if (j < 0) {
        return rmk_slots_result(why, RMK_WHY_DEGREE, RMK_E_REFUSED);
    }
    if (j > 0) {
        return rmk_slots_result(why, RMK_WHY_EDGE_EXISTS, RMK_E_REFUSED);
    }
    /* Both new triangles exactly counter-clockwise = quad strictly convex. */
    if (rmk_orient2d(pos(m, q->c), pos(m, q->a), pos(m, q->d)) <= 0 ||
        rmk_orient2d(pos(m, q->d), pos(m, q->b), pos(m, q->c)) <= 0) {
        return rmk_slots_result(why, RMK_WHY_NOT_CONVEX, RMK_E_REFUSED);
    }
    return rmk_slots_result(why, RMK_WHY_NONE, RMK_OK);
}

static void set_adj(rmk_mesh2 *m, rmk_index slot, rmk_index twin)
{
    m->adj[slot] = twin;
    if (twin != RMK_NONE) {
        m->adj[twin] = slot;
    }
}

static void flip_apply(rmk_mesh2 *m, const quad *q)
{
    rmk_index x_ca = m->adj[q->p1];
    rmk_index x_ad = m->adj[q->n2];
    rmk_index x_db = m->adj[q->p2];
    rmk_index x_bc = m->adj[q->n1];
    m->tri[q->e] = q->d;
    m->tri[q->n1] = q->c;
    m->tri[q->p1] = q->a;
    m->tri[q->o] = q->c;
    m->tri[q->n2] = q->d;
    m->tri[q->p2] = q->b;
    set_adj(m, q->n1, x_ca);
    set_adj(m, q->p1, x_ad);
    set_adj(m, q->n2, x_db);
    set_adj(m, q->p2, x_bc);
    /* e <-> o are still twins. Links: */
    if (m->vtri[q->a] == q->e || m->vtri[q->a] == q->n2) {
        m->vtri[q->a] = q->p1; /* a -> d */
    }
    if (m->vtri[q->b] == q->o || m->vtri[q->b] == q->n1) {
        m->vtri[q->b] = q->p2; /* b -> c */
    }
    if (m->vtri[q->c] == q->p1) {
        m->vtri[q->c] = q->n1; /* c -> a */
    }
    if (m->vtri[q->d] == q->p2) {
        m->vtri[q->d] = q->n2; /* d -> b */
    }
}

int rmk_mesh2_flip(rmk_mesh2 *m, rmk_index e, rmk_op_why *why)
{
    quad q;
    int st = read_quad(m, e, &q, why);
    if (st != RMK_OK) {
        return st;
    }
    st = flip_check(m, &q, why);
    if (st != RMK_OK) {
        return st;
    }
    flip_apply(m, &q);
    return RMK_OK;
}

int rmk_mesh2_flip_wanted_delaunay(const rmk_mesh2 *m, rmk_index e, bool *wanted)
{
    quad q;
    int st;
    if (wanted == NULL) {
        return RMK_E_ARG;
    }
    *wanted = false;
    st = read_quad(m, e, &q, NULL);
    if (st == RMK_E_REFUSED) { /* boundary edge */
        return RMK_OK;
    }
    if (st != RMK_OK) {
        return st;
    }
    *wanted = rmk_incircle_certain(pos(m, q.a), pos(m, q.b), pos(m, q.c), pos(m, q.d)) > 0;
    return RMK_OK;
}

int rmk_mesh2_flip_wanted_quality(const rmk_mesh2 *m, rmk_index e, rmk_real margin, bool *wanted)
{
    quad q;
    int st;
    rmk_real before;
    rmk_real after;
    if (wanted == NULL || !(margin >= RMK_R(0.0)) || !rmk_isfinite(margin)) {
        return RMK_E_ARG;
    }
    *wanted = false;
    st = read_quad(m, e, &q, NULL);
    if (st == RMK_E_REFUSED) {
        return RMK_OK;
    }
    if (st != RMK_OK) {
        return st;
    }
    before = rmk_min(rmk_tri_quality_inline(pos(m, q.a), pos(m, q.b), pos(m, q.c)),
                     rmk_tri_quality_inline(pos(m, q.b), pos(m, q.a), pos(m, q.d)));
    after = rmk_min(rmk_tri_quality_inline(pos(m, q.c), pos(m, q.a), pos(m, q.d)),
                    rmk_tri_quality_inline(pos(m, q.d), pos(m, q.b), pos(m, q.c)));
    *wanted = after > before + margin;
    return RMK_OK;
}

int rmk_mesh2_flip_if(rmk_mesh2 *m, rmk_index e, rmk_flip_rule rule, rmk_real margin,
                      bool *flipped, rmk_op_why *why)
{
    bool wanted = false;
    int st;
    if (flipped != NULL) {
        *flipped = false;
    }
    if (rule == RMK_FLIP_DELAUNAY) {
        st = rmk_mesh2_flip_wanted_delaunay(m, e, &wanted);
    } else if (rule == RMK_FLIP_QUALITY) {
        st = rmk_mesh2_flip_wanted_quality(m, e, margin, &wanted);
    } else {
        st = RMK_E_ARG;
    }
    if (st != RMK_OK) {
        return rmk_slots_result(why, st == RMK_E_INDEX ? RMK_WHY_BAD_EDGE : RMK_WHY_ARG, st);
    }
    if (!wanted) {
        return rmk_slots_result(why, RMK_WHY_NOT_WANTED, RMK_OK);
    }
    st = rmk_mesh2_flip(m, e, why);
    if (st == RMK_E_REFUSED) {
        return RMK_OK; /* *why holds the rule */
    }
    if (st == RMK_OK && flipped != NULL) {
        *flipped = true;
    }
    return st;
}
