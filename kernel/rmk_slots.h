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

/* Would every triangle around v stay strictly counter-clockwise (exact
 * rmk_orient2d) with v at q? Walks from vtri[v] counter-clockwise; at most
 * nt steps. Reads only. */
bool rmk_slots_fan_ccw_at(const rmk_mesh2 *m, rmk_index v, const rmk_real q[2]);

/* May vertex v move to q? Every triangle of its fan stays strictly
 * counter-clockwise (rmk_slots_fan_ccw_at) and the fans of v and of each
 * neighbour wind once (interior) or at most once (boundary), counted with
 * rmk_slots_corner_east: a move can fold a boundary fan, or jump far
 * enough to wrap one, while every triangle stays counter-clockwise. For
 * an interior v the counter-clockwise fan implies the rest (rmk_slots.c).
 * bound: deg(v) + 2 fan walks of at most nt steps each (one for an
 * interior v). Reads only. */
bool rmk_slots_move_ok(const rmk_mesh2 *m, rmk_index v, const rmk_real q[2]);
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
