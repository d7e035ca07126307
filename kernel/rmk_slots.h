/*
 * rmk_slots.h - internal to the local operators (not part of the API):
 * taking and releasing vertex and triangle slots through the free lists,
 * the checks every operator starts with, and the fan tests shared by the
 * code that moves vertices (springs, generation) and by the checker.
 *
 * Free lists (the conventions of rmk_mesh2.h, verified by rmk_mesh2_check):
 *   - a dead vertex has vflag == RMK_VF_DELETED and links the next free
 *     vertex through vtri[v]; the list starts at free_vertex;
 *   - a dead triangle has tri[3t..3t+2] == RMK_NONE and links the next free
 *     triangle through adj[3t]; the list starts at free_triangle.
 * Slots are taken from the head of a list (the most recently freed), and
 * only when the list is empty from nv / nt, which then grow by one.
 * Every function here is O(1).
 */
#ifndef RMK_SLOTS_H
#define RMK_SLOTS_H

#include <stdbool.h>
#include "rmk_mesh2.h"
#include "rmk_ops.h"
#include "rmk_predicates.h"

/* Is a vertex slot available? */
bool rmk_slots_vertex_available(const rmk_mesh2 *m);
/* Are k triangle slots available (k <= 2)? Looks at most k list entries. */
bool rmk_slots_triangles_available(const rmk_mesh2 *m, unsigned k);
/* Take a slot; the caller checked availability first and fills the slot
 * (the vertex's xy, h, vflag, vtri; the triangle's tri and adj). */
rmk_index rmk_slots_take_vertex(rmk_mesh2 *m);
rmk_index rmk_slots_take_triangle(rmk_mesh2 *m);
/* Put a live slot on its free list (marks it dead). */
void rmk_slots_release_vertex(rmk_mesh2 *m, rmk_index v);
void rmk_slots_release_triangle(rmk_mesh2 *m, rmk_index t);

/* Does the corner (v, a, b) of a counter-clockwise triangle, a sector of
 * less than pi at v, cover the direction +x? Exactly when a lies on or below
 * v's horizontal and b strictly above it. Comparisons only, so exact;
 * summed over a fan it counts how often the fan winds around v (one for an
 * embedded interior vertex, at most one on the boundary). */
static inline unsigned rmk_slots_corner_east(const rmk_real *v, const rmk_real *a, const rmk_real *b)
{
    return (a[1] <= v[1] && b[1] > v[1]) ? 1u : 0u;
}

/* May vertex v move to q? Every triangle of its fan stays strictly
 * counter-clockwise (rmk_orient2d_filter, the exact rmk_orient2d where it
 * is unsure) and no fan winds around its vertex more than rmk_mesh2_check
 * allows (once inside, at most once on the boundary), counted with
 * rmk_slots_corner_east: a move can fold a boundary fan, or jump far
 * enough to wrap one, while every triangle stays counter-clockwise. Which
 * fans can change is argued in rmk_slots.c: for an interior v one walk of
 * its fan decides; for a boundary v that walk counts v's own winding, and
 * only the two neighbours at the far ends of its boundary edges are
 * recounted, each with two corner tests, a walk of its fan only where a
 * corner turns from 0 to 1. bound: three fan walks of at most nt steps.
 * The one guard of every single-vertex move (springs, carry, corners,
 * generation's snap); tests/test_smooth.c checks it against
 * rmk_mesh2_check on meshes whose boundary fans fold. Reads only. */
bool rmk_slots_move_ok(const rmk_mesh2 *m, rmk_index v, const rmk_real q[2]);
/* rmk_slots_move_ok that also gives, when it says yes, the bitwise OR of
 * the vflag of v's neighbours (all of them for an interior v; for a
 * boundary v all but the first): a move that is allowed tells whether v
 * touches the boundary (RMK_VF_BOUNDARY) at no extra walk. */
bool rmk_slots_move_ok_flags(const rmk_mesh2 *m, rmk_index v, const rmk_real q[2],
                             unsigned *nbr_flags);
/* Every triangle (v, b, c) of v's fan strictly counter-clockwise with v at
 * q? One walk from vtri[v]: b - q is formed once per neighbour (c of one
 * triangle is b of the next), the orientation of (b, c, q) - a cyclic
 * shift, so the same exact sign - is decided by rmk_orient2d_filter, and
 * only an uncertain one by the exact rmk_orient2d. With `count`, *wraps
 * gets the number of corners covering +x from q (rmk_slots_corner_east);
 * (*lb, *lc) are b and c of the last triangle of the walk. At most nt
 * steps. Inline with a constant `count`: one loop for interior vertices
 * and one for boundary vertices. Here for rmk_slots_move_ok_flags and
 * rmk_slots_move_ok_inline. (*nflags: the OR of the vflag of c over the
 * walk.) */
static inline bool rmk_slots_fan_ccw_wraps(const rmk_mesh2 *m, rmk_index v, const rmk_real q[2],
                                           bool count, unsigned *wraps, rmk_index *lb, rmk_index *lc,
                                           unsigned *nflags)
{
    const rmk_index *tri = m->tri;
    const rmk_index *adj = m->adj;
    const rmk_real *xy = m->xy;
    const uint8_t *vflag = m->vflag;
    size_t nt = (size_t)m->nt;
    size_t e0 = (size_t)m->vtri[v];
    size_t e = e0;
    rmk_real qx = q[0];
    rmk_real qy = q[1];
    rmk_index b = tri[e % 3u == 2u ? e - 2u : e + 1u];
    const rmk_real *pb = &xy[2u * (size_t)b];
    rmk_real bx = pb[0] - qx;
    rmk_real by = pb[1] - qy;
    unsigned w = 0u;
    unsigned nf = 0u;
    size_t k;
    for (k = 0u; k < nt; k++) { /* bound: a fan has at most nt triangles */
        size_t pe = e % 3u == 0u ? e + 2u : e - 1u; /* the half-edge c -> v */
        rmk_index c = tri[pe];
        nf |= (unsigned)vflag[c];
        const rmk_real *pc = &xy[2u * (size_t)c];
        rmk_real cx = pc[0] - qx;
        rmk_real cy = pc[1] - qy;
        rmk_index next = adj[pe];
        int o = rmk_orient2d_filter(bx, by, cx, cy);
        if (o == 0) {
            o = rmk_orient2d(q, pb, pc);
        }
        if (o <= 0) {
            return false;
        }
        if (count) {
            w += rmk_slots_corner_east(q, pb, pc);
        }
        if (next == RMK_NONE || (size_t)next == e0) {
            *wraps = w;
            *lb = b;
            *lc = c;
            *nflags = nf;
            return true;
        }
        e = (size_t)next;
        b = c;
        pb = pc;
        bx = cx;
        by = cy;
    }
    return false;
}

/* rmk_slots_move_ok_flags with the walk of an interior v inline (the
 * springs' moves, one guard per try): the same walk, so the same answer
 * and flags; a boundary v goes to rmk_slots_move_ok_flags. */
static inline bool rmk_slots_move_ok_inline(const rmk_mesh2 *m, rmk_index v, const rmk_real q[2],
                                            unsigned *nbr_flags)
{
    if ((m->vflag[v] & RMK_VF_BOUNDARY) == 0u) {
        unsigned wraps;
        rmk_index bl;
        rmk_index cl;
        return rmk_slots_fan_ccw_wraps(m, v, q, false, &wraps, &bl, &cl, nbr_flags);
    }
    return rmk_slots_move_ok_flags(m, v, q, nbr_flags);
}

/* The winding part of rmk_slots_move_ok for a boundary vertex v tried at
 * q, after a walk of v's fan at q found every triangle counter-clockwise:
 * wraps is the walk's count of v's corners covering +x (rmk_slots_corner_east),
 * (bl, cl) the last triangle's other corners. For walks that compute more
 * than the guard (rmk_smooth_vertex_opt's fan quality). */
bool rmk_slots_boundary_windings_ok(const rmk_mesh2 *m, rmk_index v, const rmk_real q[2],
                                    unsigned wraps, rmk_index bl, rmk_index cl);
/* How often the fan of w, as it is, winds around w: its corners covering
 * +x (rmk_slots_corner_east); 1 for an interior vertex of a valid mesh, at
 * most 1 on the boundary. For operators that turn one corner of w's fan
 * and must know whether the count passes 1. bound: a fan has at most nt
 * triangles. Reads only. */
unsigned rmk_slots_fan_wraps(const rmk_mesh2 *m, rmk_index w);

/* bytes[v] and bytes[u] of every neighbour u of v |= bits (the marks of
 * the active sets and the polish: v moved or its fan changed). One walk
 * of v's fan, at most RMK_OPS_MAX_DEGREE triangles; v must be live. */
void rmk_slots_mark_star(const rmk_mesh2 *m, rmk_index v, uint8_t *bytes, unsigned bits);

/* rmk_slots_mark_star, and in the same walk the slot of every triangle
 * of v's fan into tris (room for RMK_OPS_MAX_DEGREE, or NULL). Returns
 * the triangles of the fan walked (those listed). */
size_t rmk_slots_mark_star_fan(const rmk_mesh2 *m, rmk_index v, uint8_t *bytes, unsigned bits,
                               rmk_index *tris);
/* Is e a half-edge of a live triangle? */
bool rmk_slots_edge_live(const rmk_mesh2 *m, rmk_index e);

/* Stores `why` when the pointer is not NULL and returns `status`. Inline,
 * so that the path-sensitive analysis (clang-analyzer) sees that a refusal
 * returns its status and never RMK_OK. */
static inline int rmk_slots_result(rmk_op_why *out, rmk_op_why why, int status)
{
    if (out != NULL) {
        *out = why;
    }
    return status;
}

#endif /* RMK_SLOTS_H */
