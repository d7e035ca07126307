/*
 * rmk_fill.c - notch fill: a new triangle over two boundary edges that
 * turn sharply outwards, the vertex between them becomes interior. See
 * rmk_ops.h for the contract.
 *
 * Layout for the boundary half-edge e = (t -> n) and the boundary
 * half-edge pe = (p -> t) ending at t (the far end of t's fan), with T the
 * new slot:
 *
 *   T: 3T = t -> p (twin pe), 3T+1 = p -> n (boundary), 3T+2 = n -> t (twin e)
 *
 * vtri: t becomes interior and keeps e; p's boundary half-edge was pe,
 * now 3T+1 (p -> n); n's boundary half-edge leaving it is unchanged.
 * Flags: t loses RMK_VF_BOUNDARY. Nothing else changes.
 */
#include "rmk_ops.h"
#include "rmk_slots.h"
#include "rmk_predicates.h"

/* Walks v's fan counter-clockwise from vtri[v]: the triangles (at most
 * RMK_OPS_MAX_DEGREE, else false), how often their corners at v cover +x
 * (rmk_slots_corner_east), the last half-edge leaving v, and whether
 * `other` is one of v's neighbours. */
static bool fan_count(const rmk_mesh2 *m, rmk_index v, rmk_index other, unsigned *count,
                      unsigned *wraps, rmk_index *last, bool *has_other)
{
    rmk_index e = m->vtri[v];
    const rmk_real *pv = &m->xy[2u * (size_t)v];
    unsigned k;
    *count = 0u;
    *wraps = 0u;
    *has_other = false;
    *last = e;
    for (k = 0u; k < RMK_OPS_MAX_DEGREE; k++) { /* bound: RMK_OPS_MAX_DEGREE triangles */
        rmk_index b = m->tri[rmk_edge_next(e)];
        rmk_index c = m->tri[rmk_edge_prev(e)];
        *wraps += rmk_slots_corner_east(pv, &m->xy[2u * (size_t)b], &m->xy[2u * (size_t)c]);
        *count = k + 1u;
        *last = e;
        if (b == other || c == other) {
            *has_other = true;
        }
        e = rmk_edge_turn_ccw(m, e);
        if (e == RMK_NONE || e == m->vtri[v]) {
            return true;
        }
    }
    return false;
}

int rmk_mesh2_fill_notch(rmk_mesh2 *m, rmk_index e, rmk_index *new_triangle, rmk_op_why *why)
{
    rmk_index t;
    rmk_index n;
    rmk_index p;
    rmk_index pe;
    rmk_index last;
    rmk_index tt;
    rmk_index f;
    unsigned count;
    unsigned wraps_t;
    unsigned wraps_p;
    unsigned wraps_n;
    bool has;
    const rmk_real *pt;
    const rmk_real *pp;
    const rmk_real *pn;

    if (m == NULL) {
        return rmk_slots_result(why, RMK_WHY_ARG, RMK_E_ARG);
    }
    if (!rmk_slots_edge_live(m, e)) {
        return rmk_slots_result(why, RMK_WHY_BAD_EDGE, RMK_E_INDEX);
    }
    t = m->tri[e];
    n = rmk_edge_dest(m, e);
    if (m->adj[e] != RMK_NONE || m->vtri[t] != e) {
        return rmk_slots_result(why, RMK_WHY_ARG, RMK_E_ARG); /* not t's boundary half-edge */
    }
    if ((m->vflag[t] & RMK_VF_CORNER) != 0u) {
        return rmk_slots_result(why, RMK_WHY_CORNER, RMK_E_REFUSED);
    }
    if ((m->vflag[t] & RMK_VF_FIXED) != 0u) {
        return rmk_slots_result(why, RMK_WHY_FIXED, RMK_E_REFUSED);
    }

    /* 1. t's fan to its other boundary edge p -> t. */
    if (!fan_count(m, t, RMK_NONE, &count, &wraps_t, &last, &has) || count >= RMK_OPS_MAX_DEGREE) {
        return rmk_slots_result(why, RMK_WHY_DEGREE, RMK_E_REFUSED);
    }
    pe = rmk_edge_prev(last);
    if (m->adj[pe] != RMK_NONE) {
        return rmk_slots_result(why, RMK_WHY_ARG, RMK_E_ARG); /* t is not on the boundary */
    }
    p = m->tri[pe];

    /* 2. p -> n must be a new edge (else T would lie on a triangle there or
     * make an edge three triangles share), and p's and n's fans short
     * enough to grow by one. */
    if (p == n) {
        return rmk_slots_result(why, RMK_WHY_EDGE_EXISTS, RMK_E_REFUSED);
    }
    if (!fan_count(m, p, n, &count, &wraps_p, &last, &has) || count >= RMK_OPS_MAX_DEGREE) {
        return rmk_slots_result(why, RMK_WHY_DEGREE, RMK_E_REFUSED);
    }
    if (has) {
        return rmk_slots_result(why, RMK_WHY_EDGE_EXISTS, RMK_E_REFUSED);
    }
    /* (p's walk has told whether p - n exists: n's is for its winding) */
    if (!fan_count(m, n, RMK_NONE, &count, &wraps_n, &last, &has) || count >= RMK_OPS_MAX_DEGREE) {
        return rmk_slots_result(why, RMK_WHY_DEGREE, RMK_E_REFUSED);
    }

    /* 3. T = (t, p, n) exactly counter-clockwise, and no fan winds more than
     * rmk_mesh2_check allows: t's (interior now) exactly once, p's and n's
     * (still on the boundary) at most once. */
    pt = &m->xy[2u * (size_t)t];
    pp = &m->xy[2u * (size_t)p];
    pn = &m->xy[2u * (size_t)n];
    if (rmk_orient2d(pt, pp, pn) <= 0) {
        return rmk_slots_result(why, RMK_WHY_INVERTS, RMK_E_REFUSED);
    }
    if (wraps_t + rmk_slots_corner_east(pt, pp, pn) != 1u ||
        wraps_p + rmk_slots_corner_east(pp, pn, pt) > 1u ||
        wraps_n + rmk_slots_corner_east(pn, pt, pp) > 1u) {
        return rmk_slots_result(why, RMK_WHY_INVERTS, RMK_E_REFUSED);
    }

    /* 4. Slot. */
    if (!rmk_slots_triangles_available(m, 1u)) {
        return rmk_slots_result(why, RMK_WHY_NO_TRIANGLE_SLOT, RMK_E_CAPACITY);
    }

    /* 5. Write. */
    tt = rmk_slots_take_triangle(m);
    f = (rmk_index)(3u * (size_t)tt);
    m->tri[f] = t;
    m->tri[f + 1u] = p;
    m->tri[f + 2u] = n;
    m->adj[f] = pe;
    m->adj[pe] = f;
    m->adj[f + 1u] = RMK_NONE;
    m->adj[f + 2u] = e;
    m->adj[e] = (rmk_index)(f + 2u);
    m->vtri[p] = (rmk_index)(f + 1u);
    m->vflag[t] = (uint8_t)(m->vflag[t] & ~RMK_VF_BOUNDARY);
    if (new_triangle != NULL) {
        *new_triangle = tt;
    }
    return rmk_slots_result(why, RMK_WHY_NONE, RMK_OK);
}
