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
