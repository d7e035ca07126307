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

unsigned rmk_slots_fan_wraps(const rmk_mesh2 *m, rmk_index w)
{
    rmk_index e0 = m->vtri[w];
    rmk_index e = e0;
    const rmk_real *pw = &m->xy[2u * (size_t)w];
    unsigned wraps = 0u;
    size_t k;
    for (k = 0u; k < (size_t)m->nt; k++) { /* bound: a fan has at most nt triangles */
        wraps += rmk_slots_corner_east(pw, &m->xy[2u * (size_t)rmk_edge_dest(m, e)],
                                       &m->xy[2u * (size_t)m->tri[rmk_edge_prev(e)]]);
        e = rmk_edge_turn_ccw(m, e);
        if (e == RMK_NONE || e == e0) {
            break;
        }
    }
    return wraps;
}

/* The fan of w, joined to boundary vertex v by a boundary edge, with v
 * moved from its place in the mesh to q: only w's corner (w, a, b) in the
 * triangle on that edge (v is a or b) turned, so w's count of corners
 * covering +x changed by corner_east with v at q minus with v in place.
 * It was at most 1; it can only pass 1 if that corner went from 0 to 1,
 * and only then is w's fan walked. */
static bool edge_neighbour_ok(const rmk_mesh2 *m, rmk_index w, rmk_index a, rmk_index b,
                              rmk_index v, const rmk_real q[2])
{
    const rmk_real *pw = &m->xy[2u * (size_t)w];
    unsigned before = rmk_slots_corner_east(pw, &m->xy[2u * (size_t)a], &m->xy[2u * (size_t)b]);
    unsigned after = rmk_slots_corner_east(pw, pos_with(m, a, v, q), pos_with(m, b, v, q));
    return after <= before || winds_once(m, w, v, q);
}

/* The counts that can change when boundary vertex v moves to q (see
 * move_ok): v's own (wraps, from the walk at q) and those of its first
 * neighbour b1 and last neighbour cl, the far ends of its boundary edges,
 * in the first triangle (v, b1, c1) and the last (v, bl, cl). If b1 and
 * cl are one vertex (a boundary loop of two edges), both its corners
 * changed: then its whole fan is walked. */
bool rmk_slots_boundary_windings_ok(const rmk_mesh2 *m, rmk_index v, const rmk_real q[2],
                                    unsigned wraps, rmk_index bl, rmk_index cl)
{
    rmk_index e0 = m->vtri[v];
    rmk_index b1 = rmk_edge_dest(m, e0);
    rmk_index c1 = m->tri[rmk_edge_prev(e0)];
    if (wraps > 1u) {
        return false;
    }
    if (b1 == cl) {
        return winds_once(m, b1, v, q);
    }
    /* at b1 the first triangle's corner is (b1, c1, v), at cl the last's (cl, v, bl) */
    return edge_neighbour_ok(m, b1, c1, v, v, q) && edge_neighbour_ok(m, cl, v, bl, v, q);
}

/* May v move to q? Every triangle of v's fan must stay strictly
 * counter-clockwise, and no fan may wind around its vertex more than
 * rmk_mesh2_check allows (once inside, at most once on the boundary),
 * which orientations alone do not rule out: a move can fold a boundary
 * fan, or jump far enough to wrap one. Which fans can change (the mesh
 * valid before, all of v's triangles counter-clockwise after):
 *   - interior v: its link (the neighbours' polygon) is simple and
 *     star-shaped from v (a fan of counter-clockwise triangles that winds
 *     once); a point that sees every link edge counter-clockwise lies in
 *     that polygon's kernel, so the fan winds once again;
 *   - a neighbour w joined to v by an interior edge: the two triangles on
 *     that edge cover, at w, the angle from one outer neighbour to the
 *     other, in (0, 2 pi) before and after, so w's angle sum, first and
 *     last directions, hence its count, stay;
 *   - so only a boundary v and the two neighbours joined to it by
 *     boundary edges (the first and the last of its fan) need recounting.
 * Interior v: one walk. Boundary v: one walk, two corner tests before
 * and after, and a neighbour's walk only where a corner turns 0 -> 1. */
bool rmk_slots_move_ok_flags(const rmk_mesh2 *m, rmk_index v, const rmk_real q[2],
                             unsigned *nbr_flags)
{
    unsigned wraps;
    rmk_index bl;
    rmk_index cl;
    if ((m->vflag[v] & RMK_VF_BOUNDARY) == 0u) {
        return rmk_slots_fan_ccw_wraps(m, v, q, false, &wraps, &bl, &cl, nbr_flags);
    }
    if (!rmk_slots_fan_ccw_wraps(m, v, q, true, &wraps, &bl, &cl, nbr_flags)) {
        return false;
    }
    return rmk_slots_boundary_windings_ok(m, v, q, wraps, bl, cl);
}

bool rmk_slots_move_ok(const rmk_mesh2 *m, rmk_index v, const rmk_real q[2])
{
    unsigned nbr_flags;
    return rmk_slots_move_ok_flags(m, v, q, &nbr_flags);
}

void rmk_slots_mark_star(const rmk_mesh2 *m, rmk_index v, uint8_t *bytes, unsigned bits)
{
    (void)rmk_slots_mark_star_fan(m, v, bytes, bits, NULL);
}

size_t rmk_slots_mark_star_fan(const rmk_mesh2 *m, rmk_index v, uint8_t *bytes, unsigned bits,
                               rmk_index *tris)
{
    rmk_index e0 = m->vtri[v];
    rmk_index e = e0;
    unsigned k;
    bytes[v] = (uint8_t)(bytes[v] | bits);
    for (k = 0u; k < RMK_OPS_MAX_DEGREE; k++) { /* bound: RMK_OPS_MAX_DEGREE triangles */
        rmk_index next = rmk_edge_turn_ccw(m, e);
        rmk_index d = rmk_edge_dest(m, e);
        bytes[d] = (uint8_t)(bytes[d] | bits);
        if (tris != NULL) {
            tris[k] = rmk_edge_tri(e);
        }
        if (next == RMK_NONE) {
            rmk_index last = m->tri[rmk_edge_prev(e)]; /* a boundary fan's last neighbour */
            bytes[last] = (uint8_t)(bytes[last] | bits);
            return (size_t)k + 1u;
        }
        if (next == e0) {
            return (size_t)k + 1u;
        }
        e = next;
    }
    return (size_t)RMK_OPS_MAX_DEGREE;
}
