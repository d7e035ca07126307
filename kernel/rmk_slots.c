/*
 * rmk_slots.c - free-list slot management shared by the local operators
 * (see rmk_slots.h), and the names of the operators' reasons.
 */
#include "rmk_slots.h"
#include "rmk_predicates.h"

bool rmk_slots_vertex_available(const rmk_mesh2 *m)
{
    return m->free_vertex != RMK_NONE || m->nv < m->max_vertices;
}

bool rmk_slots_triangles_available(const rmk_mesh2 *m, unsigned k)
{
    rmk_index x = m->free_triangle;
    size_t above = (size_t)m->max_triangles - (size_t)m->nt; /* never-used slots */
    unsigned listed = 0u;
    while (x != RMK_NONE && listed < k) { /* at most k <= 2 steps */
        listed++;
        x = m->adj[3u * (size_t)x];
    }
    return (size_t)listed + above >= (size_t)k;
}

rmk_index rmk_slots_take_vertex(rmk_mesh2 *m)
{
    rmk_index v = m->free_vertex;
    if (v != RMK_NONE) {
        m->free_vertex = m->vtri[v];
    } else {
        v = m->nv;
        m->nv = (rmk_index)(m->nv + 1u);
    }
    return v;
}

rmk_index rmk_slots_take_triangle(rmk_mesh2 *m)
{
    rmk_index t = m->free_triangle;
    if (t != RMK_NONE) {
        m->free_triangle = m->adj[3u * (size_t)t];
    } else {
        t = m->nt;
        m->nt = (rmk_index)(m->nt + 1u);
    }
    return t;
}

void rmk_slots_release_vertex(rmk_mesh2 *m, rmk_index v)
{
    m->vflag[v] = (uint8_t)RMK_VF_DELETED;
    m->vtri[v] = m->free_vertex;
    m->free_vertex = v;
}

void rmk_slots_release_triangle(rmk_mesh2 *m, rmk_index t)
{
    size_t b = 3u * (size_t)t;
    m->tri[b] = RMK_NONE;
    m->tri[b + 1u] = RMK_NONE;
    m->tri[b + 2u] = RMK_NONE;
    m->adj[b] = m->free_triangle;
    m->adj[b + 1u] = RMK_NONE;
    m->adj[b + 2u] = RMK_NONE;
    m->free_triangle = t;
}

bool rmk_slots_edge_live(const rmk_mesh2 *m, rmk_index e)
{
    return (size_t)e < 3u * (size_t)m->nt && rmk_mesh2_triangle_live(m, rmk_edge_tri(e));
}

const char *rmk_op_why_str(rmk_op_why why)
{
    switch (why) {
    case RMK_WHY_NONE: return "done";
    case RMK_WHY_ARG: return "bad argument";
    case RMK_WHY_BAD_EDGE: return "half-edge out of range or dead";
    case RMK_WHY_NO_VERTEX_SLOT: return "no free vertex slot";
    case RMK_WHY_NO_TRIANGLE_SLOT: return "no free triangle slot";
    case RMK_WHY_PROJECTION: return "boundary projection failed";
    case RMK_WHY_INVERTS: return "a triangle would invert or flatten";
    case RMK_WHY_CORNER: return "would remove a corner";
    case RMK_WHY_FIXED: return "would remove a fixed vertex";
    case RMK_WHY_OFF_BOUNDARY: return "boundary vertex would leave the boundary";
    case RMK_WHY_BOUNDARY_CHORD: return "interior edge joins two boundary vertices";
    case RMK_WHY_LINK: return "link condition fails";
    case RMK_WHY_DEGREE: return "vertex degree above RMK_OPS_MAX_DEGREE";
    case RMK_WHY_BOUNDARY_EDGE: return "boundary edge cannot flip";
    case RMK_WHY_NOT_CONVEX: return "quad not strictly convex";
    case RMK_WHY_EDGE_EXISTS: return "flipped edge already exists";
    case RMK_WHY_NOT_WANTED: return "flip not wanted by the rule";
    default: return "unknown reason";
    }
}

bool rmk_slots_fan_ccw_at(const rmk_mesh2 *m, rmk_index v, const rmk_real q[2])
{
    rmk_index e0 = m->vtri[v];
    rmk_index e = e0;
    size_t k;
    for (k = 0u; k < (size_t)m->nt; k++) { /* a fan has at most nt triangles */
        rmk_index b = rmk_edge_dest(m, e);
        rmk_index c = m->tri[rmk_edge_prev(e)];
        if (rmk_orient2d(q, &m->xy[2u * (size_t)b], &m->xy[2u * (size_t)c]) <= 0) {
            return false;
        }
        e = rmk_edge_turn_ccw(m, e);
        if ((e == RMK_NONE) || (e == e0)) {
            return true;
        }
    }
    return false;
}

/* The position of vertex x when vertex v is tried at q. */
static const rmk_real *slots_pos_with(const rmk_mesh2 *m, rmk_index x, rmk_index v,
                                      const rmk_real q[2])
{
    return x == v ? q : &m->xy[2u * (size_t)x];
}

/* Does the fan of w wind once (interior) or at most once (boundary) with
 * v at q? */
static bool slots_winds_once(const rmk_mesh2 *m, rmk_index w, rmk_index v, const rmk_real q[2])
{
    rmk_index e0 = m->vtri[w];
    rmk_index e = e0;
    const rmk_real *pw = slots_pos_with(m, w, v, q);
    unsigned wraps = 0u;
    size_t k;
    for (k = 0u; k < (size_t)m->nt; k++) { /* bound: a fan has at most nt triangles */
        const rmk_real *a = slots_pos_with(m, rmk_edge_dest(m, e), v, q);
        const rmk_real *b = slots_pos_with(m, m->tri[rmk_edge_prev(e)], v, q);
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

bool rmk_slots_move_ok(const rmk_mesh2 *m, rmk_index v, const rmk_real q[2])
{
    rmk_index e0 = m->vtri[v];
    rmk_index e = e0;
    size_t k;
    if (!rmk_slots_fan_ccw_at(m, v, q)) {
        return false;
    }
    if ((m->vflag[v] & RMK_VF_BOUNDARY) == 0u) {
        /* An interior vertex whose fan stays counter-clockwise sees every
         * edge of its link (a closed polygon) counter-clockwise, so it lies
         * in the link's kernel and its fan winds once; each neighbour is
         * joined to it by an interior edge, and only two triangles of the
         * neighbour's fan change, each angle staying in (0, pi), so the
         * neighbour's angle sum cannot change by 2 pi: its count stays. */
        return true;
    }
    if (!slots_winds_once(m, v, v, q)) {
        return false;
    }
    for (k = 0u; k < (size_t)m->nt; k++) { /* bound: a fan has at most nt triangles */
        rmk_index next;
        if (!slots_winds_once(m, rmk_edge_dest(m, e), v, q)) {
            return false;
        }
        next = rmk_edge_turn_ccw(m, e);
        if (next == e0) {
            return true;
        }
        if (next == RMK_NONE) { /* a boundary fan: its last neighbour too */
            return slots_winds_once(m, m->tri[rmk_edge_prev(e)], v, q);
        }
        e = next;
    }
    return false;
}
