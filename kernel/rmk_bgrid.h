/*
 * rmk_bgrid.h - a bucket grid over a mesh's current boundary edges, for
 * a guard that keeps the boundary from crossing itself (the mover,
 * docs/move.md "A mesh that lies over itself").
 *
 * rmk_mesh2_check's invariants are local; a boundary that crosses itself
 * (two boundary edges without a common vertex meeting) passes them. An
 * operation that moves or creates boundary edges is safe when each new
 * edge meets no boundary edge it shares no vertex with; this grid finds
 * the boundary edges near the new ones in O(1) expected time.
 *
 * What is stored: each boundary edge once, named by its origin v (the
 * boundary half-edge vtri[v] leaves v; its end is read from the mesh at
 * query time), in the cell of the low corner of its bounding box, when the
 * box's sides are at most half the cell side c and the corner lies in the
 * grid's box; otherwise in one "long" list that every query reads. A
 * query over the box B visits the cells from the one of B's low corner
 * less one, in x and in y, to the one of B's high corner, so it sees every
 * filed edge whose box meets B (the low corner of such an edge lies at
 * most c/2 below B's, that is at most one cell: the cell index is a
 * monotone floor of (x - x0) / c, exact to far below half a cell for the
 * grid sizes allowed), and the long list. The tests are exact
 * (rmk_orient2d), with a box test first.
 *
 * The owner keeps it up to date: after every change of a boundary edge
 * (a boundary vertex moved, an edge split, a boundary vertex removed)
 * rmk_bgrid_file / _refile / _unfile for the edges that changed (the
 * moved vertex and its boundary predecessor; a split's two ends of the
 * new edges; a collapse's removed vertex and both neighbours). A stale
 * grid answers wrongly without any error: it is the owner's contract.
 *
 * Memory: RMK_BGRID_BYTES(max_v): one index per vertex slot for each of
 * the cell heads (at most max_v cells), the next and previous edge of a
 * cell's list, each edge's cell, its end and (per end) its origin, and
 * one real per vertex slot (each edge's zone). Build: rmk_bgrid_measure over the
 * vertex slots (the boundary's box and largest edge), rmk_bgrid_layout,
 * rmk_bgrid_clear_cells over the cells (at most nv of them),
 * rmk_bgrid_file_slots and rmk_bgrid_zone_slots over the vertex slots
 * (the second one query per boundary edge): 4 nv slots in all, each
 * O(1); rmk_bgrid_build does them all at once.
 *
 * Zones (what makes most moves free): an edge may have a zone, its box
 * widened by clr (at most cap = RMK_BGRID_ZONE c) on every side, and the
 * zones of two edges without a common vertex never meet (an edge without
 * a zone counts as its own segment). A move of a vertex by at most d in
 * x and in y keeps each of its two edges within its old box widened by
 * d; so when both edges' zones are wider than d the move is safe with
 * no query at all, and the zones shrink by d (rmk_bgrid_move; d widened
 * by 2^-10 against rounding, as every zone test is). Every
 * query (a move that is not so covered, a split, a collapse) shrinks the
 * zones it meets clear of the new edges' boxes (to half the gap: a
 * shrink is always safe) and tests the new edges exactly against the
 * edges left without a zone; a move's new edges get zones of half their
 * least gap to the zones around them (at most cap). An edge moves without
 * being filed again only within its zone, so it is at most cap from its
 * filed box: the queries read the cells 3 cap around their boxes (a new
 * zone of cap must clear the others' zones of cap, which may have
 * drifted cap).
 *
 * Queries read at most RMK_BGRID_VISIT cells and RMK_BGRID_VISIT edges;
 * beyond that they answer "not clear" (a refusal, never a wrong "clear").
 * No loop without a bound, no recursion, no memory beyond the arena's.
 */
#ifndef RMK_BGRID_H
#define RMK_BGRID_H

#include <stddef.h>
#include <stdint.h>
#include <stdbool.h>
#include "rmk_config.h"
#include "rmk_arena.h"
#include "rmk_mesh2.h"

/* Bytes rmk_bgrid_init takes for a mesh of max_v vertex slots. */
#define RMK_BGRID_BYTES(max_v) \
    (6u * RMK_ARENA_ARRAY_BYTES((max_v), sizeof(rmk_index)) + \
     RMK_ARENA_ARRAY_BYTES((max_v), sizeof(rmk_real)))
/* Cells and edges one query reads at most (each); more: "not clear". */
#define RMK_BGRID_VISIT 256u
/* Edges in the long list above which rmk_bgrid_wants_rebuild says yes. */
#define RMK_BGRID_LONG_MAX 8u
/* The cell side c is this many times the largest boundary edge's box
 * side at the build, or twice the mean side if that is less (edges may
 * stretch by a quarter before they are long: c / 2 = 1.25 times that
 * side; the longer ones go to the long list). */
#define RMK_BGRID_CELL RMK_R(2.5)
/* The widest zone (below), in cells. */
#define RMK_BGRID_ZONE RMK_R(0.125)

typedef struct rmk_bgrid {
    rmk_index *head;   /* [max_v] first edge (origin vertex) of each cell, RMK_NONE */
    rmk_index *next;   /* [max_v] next edge in v's list, RMK_NONE */
    rmk_index *prev;   /* [max_v] previous edge in v's list, RMK_NONE at the head */
    rmk_index *cell;   /* [max_v] v's cell, long_id for the long list, RMK_NONE: not filed */
    rmk_index *succ;   /* [max_v] the end of v's edge when it was filed */
    rmk_index *pred;   /* [max_v] the origin of the last edge filed that ends at v */
    rmk_real *clr;     /* [max_v] the zone of v's edge (below), < 0: none */
    size_t max_v;
    size_t nx, ny;     /* cells of the current layout (nx ny <= max_v) */
    rmk_index long_id; /* the long list's cell id (max_v) */
    rmk_index long_head;
    size_t nlong;      /* edges in the long list */
    size_t nlong_built; /* of them at the end of the last build */
    rmk_real x0, y0, x1, y1; /* the grid's box */
    rmk_real inv;      /* 1 / c */
    rmk_real half;     /* c / 2: the largest box side of an edge filed in a cell */
    rmk_real cap;      /* the widest zone: RMK_BGRID_ZONE c */
    rmk_real bx0, by0, bx1, by1, ext; /* rmk_bgrid_measure's running box and largest side */
    rmk_real sum_ext;  /* and the sum of the sides */
    size_t nb;         /* boundary edges measured */
    size_t visits;     /* edges the queries have read (statistics) */
    size_t queries;    /* queries made (statistics) */
    size_t free_moves; /* moves rmk_bgrid_move let through on the zones alone (statistics) */
    size_t layouts;    /* builds (statistics) */
    size_t capped;     /* queries refused at RMK_BGRID_VISIT (statistics) */
} rmk_bgrid;

/* Takes RMK_BGRID_BYTES(max_v) from the arena; an empty grid (no cell,
 * every edge in the long list until a build). Errors: RMK_E_ARG,
 * RMK_E_NOMEM (nothing taken). */
int rmk_bgrid_init(rmk_bgrid *g, rmk_arena *arena, size_t max_v);

/* The build in parts (each O(1) per slot; the mesh must not change
 * between the first and the last): */
void rmk_bgrid_measure_begin(rmk_bgrid *g);
/* the boundary vertices of slots [from, to): box and largest edge side */
void rmk_bgrid_measure(rmk_bgrid *g, const rmk_mesh2 *m, size_t from, size_t to);
/* the cell side and the cells (at most max(nv, 1) and max_v); returns
 * the number of cells the clear must visit */
size_t rmk_bgrid_layout(rmk_bgrid *g, size_t nv);
/* cells [from, to) emptied */
void rmk_bgrid_clear_cells(rmk_bgrid *g, size_t from, size_t to);
/* slots [from, to): each boundary vertex's edge filed, every other slot unfiled */
void rmk_bgrid_file_slots(rmk_bgrid *g, const rmk_mesh2 *m, size_t from, size_t to);
/* slots [from, to): each filed edge's zone, 0.4 of its gap to the
 * other edges' boxes (at most cap; one query each) */
void rmk_bgrid_zone_slots(rmk_bgrid *g, const rmk_mesh2 *m, size_t from, size_t to);
/* All five over the whole mesh. */
void rmk_bgrid_build(rmk_bgrid *g, const rmk_mesh2 *m);
/* The build is complete (after the parts above): the long list's length
 * now is the one rmk_bgrid_wants_rebuild compares with. */
void rmk_bgrid_built(rmk_bgrid *g);
/* Has the long list grown by more than RMK_BGRID_LONG_MAX edges since
 * the last build (a build would make the queries cheaper again)? */
bool rmk_bgrid_wants_rebuild(const rmk_bgrid *g);

/* Files the edge of boundary vertex v to its boundary successor w, with
 * its ends at pv and pw (where they are or are about to be); moves it
 * from the list it is in, if any. */
void rmk_bgrid_file(rmk_bgrid *g, rmk_index v, rmk_index w, const rmk_real pv[2],
                    const rmk_real pw[2]);
/* v's edge out of the grid (v no longer a boundary vertex, or removed). */
void rmk_bgrid_unfile(rmk_bgrid *g, rmk_index v);
/* rmk_bgrid_file of v's edge as the mesh has it now (without a zone),
 * or unfile when v is not a live boundary vertex. */
void rmk_bgrid_refile(rmk_bgrid *g, const rmk_mesh2 *m, rmk_index v);

/* The boundary neighbours of boundary vertex v: *a -> v -> *b; false
 * when v is not a live boundary vertex or its fan is longer than
 * RMK_OPS_MAX_DEGREE. One walk of v's fan. */
bool rmk_bgrid_ends(const rmk_mesh2 *m, rmk_index v, rmk_index *a, rmk_index *b);
/* The same from the grid's records when they name them (O(1): v's edge
 * and an edge filed into v, both still filed), else rmk_bgrid_ends. The
 * grid must be up to date (as for the queries). */
bool rmk_bgrid_filed_ends(const rmk_bgrid *g, const rmk_mesh2 *m, rmk_index v, rmk_index *a,
                          rmk_index *b);

/* May boundary vertex v (boundary neighbours a -> v -> b) go to c?
 * True when its new edges a -> c and c -> b meet no boundary edge they
 * share no vertex with (the zones' free test, else the exact query of
 * rmk_bgrid_path_clear); then the grid is updated for the move, which
 * the caller must make (v's place is still the old one during the call).
 * False: refused, nothing to undo. */
bool rmk_bgrid_move(rmk_bgrid *g, const rmk_mesh2 *m, rmk_index v, rmk_index a, rmk_index b,
                    const rmk_real c[2]);

/* v's edge loses its zone (a neighbouring edge changed in a way no query
 * saw). */
void rmk_bgrid_drop_zone(rmk_bgrid *g, rmk_index v);

/* Is the path p0 -> p1 (-> p2 when p2 != NULL) clear of the boundary?
 * True when no filed boundary edge (s, t) meets a segment it shares no
 * vertex with: an edge with s or t == skip is left out (the vertex that
 * moves: its edges are the ones replaced); one with an end in {v0, v1}
 * is not tested against p0 p1, one with an end in {v1, v2} not against
 * p1 p2 (v0, v1, v2 name the points' vertices, RMK_NONE for a new
 * point). Exact. Reads the mesh's current places of the edges; the zones
 * it meets are shrunk clear of the path's boxes (so the caller may then
 * make the edges, refiled with rmk_bgrid_refile: no zone). */
bool rmk_bgrid_path_clear(rmk_bgrid *g, const rmk_mesh2 *m, const rmk_real p0[2],
                          const rmk_real p1[2], const rmk_real p2[2], rmk_index v0, rmk_index v1,
                          rmk_index v2, rmk_index skip);

/* Is the closed convex quadrilateral q[0..3] (counter-clockwise) clear of
 * every filed boundary edge without an end in {v0, v2}? Exact for the
 * quadrilateral as given. (The guard of a projected boundary split: the
 * new vertex lies within a known disc, the quadrilateral holds every
 * place of the new edges.) */
bool rmk_bgrid_quad_clear(rmk_bgrid *g, const rmk_mesh2 *m, rmk_real q[4][2], rmk_index v0,
                          rmk_index v2);

#endif /* RMK_BGRID_H */
