/*
 * rmk_mesh2.h - the 2-D triangle mesh: fixed capacities, flat index arrays.
 *
 * Vocabulary (as in Triangle and the DESIGN notes):
 *   - triangle t has corners tri[3t+0..2], counter-clockwise;
 *   - half-edge (or "edge slot") e = 3t+i runs from corner i to corner
 *     next(i) = (i+1)%3 of triangle t; rmk_edge_tri(e) = e/3, rmk_edge_local(e) = e%3;
 *   - adj[e] is the half-edge of the neighbour triangle across e (it runs the
 *     other way), or RMK_NONE on the boundary;
 *   - vtri[v] is a half-edge that starts at v. For a boundary vertex it is
 *     the boundary half-edge leaving v, so turning counter-clockwise around
 *     v with rmk_edge_turn_ccw() visits all its triangles from there;
 *   - vflag[v] holds RMK_VF_* bits, h[v] the wanted element size at v.
 *
 * Capacities: vertices and triangles live in slots [0, nv) and [0, nt).
 * Because half-edge ids 3t+i and RMK_NONE must fit in rmk_index,
 * max_triangles <= RMK_MESH2_MAX_TRIANGLES.
 *
 * Memory: rmk_mesh2_init takes exactly RMK_MESH2_BYTES(max_v, max_t) bytes
 * from the arena (the formula is below and tested). rmk_mesh2_import needs
 * RMK_MESH2_IMPORT_SCRATCH_BYTES(nv, nt) more while it runs and returns them.
 */
#ifndef RMK_MESH2_H
#define RMK_MESH2_H

#include <stdint.h>
#include <stddef.h>
#include <stdbool.h>
#include "rmk_config.h"
#include "rmk_status.h"
#include "rmk_arena.h"
#include "rmk_math.h"

/* Vertex flags. */
#define RMK_VF_BOUNDARY 0x01u /* on a boundary edge (kept consistent with adj) */
#define RMK_VF_CORNER   0x02u /* a boundary corner: never moves, never removed */
#define RMK_VF_FIXED    0x04u /* set by the caller: never moves, never removed */
#define RMK_VF_DELETED  0x80u /* a free slot (on the free list) */

/* Largest triangle capacity: 3*max_t - 1 must stay below RMK_NONE. */
#define RMK_MESH2_MAX_TRIANGLES ((size_t)RMK_INDEX_MAX / 3u - 1u)
/* Largest |coordinate| import accepts (RMK_E_RANGE beyond): the in-circle
 * predicate forms fourth powers of coordinate differences, which must not
 * overflow rmk_real: 2^6 * RMK_MESH2_COORD_MAX^4 < RMK_REAL_MAX. */
#if RMK_REAL_DOUBLE
#define RMK_MESH2_COORD_MAX 1e75
#else
#define RMK_MESH2_COORD_MAX 1e9f
#endif
/* Largest vertex capacity (RMK_NONE is reserved). */
#define RMK_MESH2_MAX_VERTICES ((size_t)RMK_INDEX_MAX - 1u)

/* Bytes rmk_mesh2_init takes from the arena:
 *   per vertex:   2 reals (xy) + 1 real (h) + 1 index (vtri) + 1 byte (vflag)
 *   per triangle: 3 indices (tri) + 3 indices (adj)
 * each array rounded up to RMK_ARENA_ALIGN. */
#define RMK_MESH2_BYTES(max_v, max_t) \
    (RMK_ARENA_ARRAY_BYTES(2u * (size_t)(max_v), sizeof(rmk_real)) + \
     RMK_ARENA_ARRAY_BYTES((max_v), sizeof(rmk_real)) + \
     RMK_ARENA_ARRAY_BYTES((max_v), sizeof(rmk_index)) + \
     RMK_ARENA_ARRAY_BYTES((max_v), 1u) + \
     2u * RMK_ARENA_ARRAY_BYTES(3u * (size_t)(max_t), sizeof(rmk_index)))

/* Scratch bytes rmk_mesh2_import uses (and returns) for nv vertices and nt
 * triangles: the oriented copy of the triangles and the new adjacency
 * (3 nt indices each), the new vertex links (nv indices), and for the
 * two-pass counting sort of the 3 nt edge keys two permutations (3 nt
 * uint32 each) and a bucket table (nv + 1 uint32). */
#define RMK_MESH2_IMPORT_SCRATCH_BYTES(nv, nt) \
    (2u * RMK_ARENA_ARRAY_BYTES(3u * (size_t)(nt), sizeof(rmk_index)) + \
     RMK_ARENA_ARRAY_BYTES((nv), sizeof(rmk_index)) + \
     RMK_ARENA_ARRAY_BYTES((nv), 1u) + \
     2u * RMK_ARENA_ARRAY_BYTES(3u * (size_t)(nt), sizeof(uint32_t)) + \
     RMK_ARENA_ARRAY_BYTES((size_t)(nv) + 1u, sizeof(uint32_t)))

typedef struct rmk_mesh2 {
    rmk_index max_vertices;  /* capacity of the vertex arrays */
    rmk_index max_triangles; /* capacity of the triangle arrays */
    rmk_index nv;            /* vertex slots in use: [0, nv) */
    rmk_index nt;            /* triangle slots in use: [0, nt) */
    rmk_index free_vertex;   /* head of the free vertex list, RMK_NONE if empty */
    rmk_index free_triangle; /* head of the free triangle list, RMK_NONE if empty */
    rmk_real *xy;            /* [2 * max_vertices] x0 y0 x1 y1 ... */
    rmk_real *h;             /* [max_vertices] wanted size at each vertex */
    rmk_index *tri;          /* [3 * max_triangles] corners, counter-clockwise */
    rmk_index *adj;          /* [3 * max_triangles] neighbour half-edge or RMK_NONE */
    rmk_index *vtri;         /* [max_vertices] a half-edge leaving the vertex */
    uint8_t *vflag;          /* [max_vertices] RMK_VF_* bits */
} rmk_mesh2;

/* Topological primitives. */
static inline rmk_index rmk_edge_tri(rmk_index e) { return (rmk_index)(e / 3u); }
static inline unsigned rmk_edge_local(rmk_index e) { return (unsigned)e % 3u; }
static inline rmk_index rmk_edge_next(rmk_index e) /* next half-edge of the same triangle */
{ return (rmk_index)((e % 3u == 2u) ? e - 2u : e + 1u); }
static inline rmk_index rmk_edge_prev(rmk_index e) /* previous half-edge of the same triangle */
{ return (rmk_index)((e % 3u == 0u) ? e + 2u : e - 1u); }
static inline rmk_index rmk_edge_org(const rmk_mesh2 *m, rmk_index e) { return m->tri[e]; }
static inline rmk_index rmk_edge_dest(const rmk_mesh2 *m, rmk_index e) { return m->tri[rmk_edge_next(e)]; }
/* The next half-edge leaving the same origin, counter-clockwise, or
 * RMK_NONE at the boundary. */
static inline rmk_index rmk_edge_turn_ccw(const rmk_mesh2 *m, rmk_index e)
{ return m->adj[rmk_edge_prev(e)]; }
static inline bool rmk_mesh2_triangle_live(const rmk_mesh2 *m, rmk_index t)
{ return m->tri[3u * (size_t)t] != RMK_NONE; }
static inline bool rmk_mesh2_vertex_live(const rmk_mesh2 *m, rmk_index v)
{ return (m->vflag[v] & RMK_VF_DELETED) == 0u; }

/* Takes RMK_MESH2_BYTES(max_vertices, max_triangles) bytes from `arena`
 * and makes `mesh` an empty mesh of those capacities.
 * Errors: RMK_E_ARG (NULL), RMK_E_CAPACITY (a capacity is 0 or above
 * RMK_MESH2_MAX_VERTICES / RMK_MESH2_MAX_TRIANGLES), RMK_E_NOMEM (arena too
 * small; nothing is taken). Time O(1). */
int rmk_mesh2_init(rmk_mesh2 *mesh, rmk_arena *arena, size_t max_vertices, size_t max_triangles);

/* What rmk_mesh2_import found. On error `index` locates the fault: the
 * offending triangle (RMK_E_INDEX, _REPEATED, _DEGENERATE, _NONMANIFOLD,
 * _FOLDED) or vertex (RMK_E_NONFINITE, _NONMANIFOLD_VERTEX, _FOLDED_VERTEX,
 * _ISOLATED). */
typedef struct rmk_mesh2_import_info {
    size_t reoriented; /* clockwise triangles turned counter-clockwise */
    size_t boundary_edges;
    size_t index;      /* where the error was found, else 0 */
} rmk_mesh2_import_info;

/* Replaces the content of `mesh` by nv vertices (xy[2*nv]) and nt
 * triangles (tri[3*nt], indices into the vertices, either orientation).
 * Builds the adjacency in O(nv + nt) time with a two-pass counting sort of
 * the edges, sets vtri and the boundary flags, h = 0 and no other flag.
 * Clockwise triangles are reoriented and counted in info->reoriented.
 * Validates everything before it writes: on any error the mesh is exactly
 * as before and the scratch is returned to the arena.
 * Errors: RMK_E_ARG (NULL pointer, nv or nt 0), RMK_E_CAPACITY (nv or nt
 * above the mesh's capacity), RMK_E_NOMEM (arena has less than
 * RMK_MESH2_IMPORT_SCRATCH_BYTES(nv, nt) left), RMK_E_NONFINITE, RMK_E_INDEX,
 * RMK_E_REPEATED, RMK_E_DEGENERATE, RMK_E_NONMANIFOLD, RMK_E_FOLDED,
 * RMK_E_NONMANIFOLD_VERTEX, RMK_E_FOLDED_VERTEX (all triangles turn
 * counter-clockwise but wind around a vertex twice), RMK_E_ISOLATED. `info`
 * may be NULL. */
int rmk_mesh2_import(rmk_mesh2 *mesh, rmk_arena *arena, const rmk_real *xy, size_t nv,
                     const rmk_index *tri, size_t nt, rmk_mesh2_import_info *info);

/* Which invariant rmk_mesh2_check found broken. */
typedef enum rmk_mesh2_fault {
    RMK_MF_NONE = 0,
    RMK_MF_COUNTS,        /* nv/nt above capacity */
    RMK_MF_VERTEX_INDEX,  /* a live triangle names a vertex out of range or deleted */
    RMK_MF_REPEATED,      /* a triangle names a vertex twice */
    RMK_MF_ORIENTATION,   /* a live triangle has area <= 0 */
    RMK_MF_ADJ_RANGE,     /* adj points out of range or to a dead triangle */
    RMK_MF_ADJ_SYMMETRY,  /* adj[adj[e]] != e */
    RMK_MF_ADJ_VERTICES,  /* neighbours across e do not share e's two vertices */
    RMK_MF_VTRI,          /* vtri[v] does not start at v or is dead */
    RMK_MF_VTRI_BOUNDARY, /* a boundary vertex's vtri is not its boundary half-edge */
    RMK_MF_FAN,           /* the triangles around a vertex are not one fan */
    RMK_MF_BOUNDARY_FLAG, /* RMK_VF_BOUNDARY disagrees with the adjacency */
    RMK_MF_NONFINITE,     /* a coordinate or size is NaN or infinite */
    RMK_MF_FREE_LIST,     /* a free list is broken */
    RMK_MF_WINDING        /* the fan of a vertex winds around it more than once (folded) */
} rmk_mesh2_fault;

typedef struct rmk_mesh2_check_report {
    rmk_mesh2_fault fault; /* the first broken invariant, RMK_MF_NONE if none */
    size_t where;          /* the triangle, half-edge or vertex where it broke */
} rmk_mesh2_check_report;

/* Verifies every invariant listed in rmk_mesh2_fault. Returns RMK_OK, or
 * RMK_E_INVALID with the first fault in *report (may be NULL), or RMK_E_ARG.
 * Reads only; time O(nv + nt) (each fan walk is bounded by the vertex's
 * triangle count, the fan walks together visit each half-edge once). */
int rmk_mesh2_check(const rmk_mesh2 *mesh, rmk_mesh2_check_report *report);

/* Does the boundary cross itself? rmk_mesh2_check's invariants are local
 * (every triangle counter-clockwise, every fan winds once); a mesh can
 * pass them and still lie over itself where two parts of its boundary
 * cross (a mover far behind its geometry: docs/move.md). *pairs = the
 * number of pairs of boundary edges without a common vertex that meet (a
 * crossing or a touch, exact orientation tests). Reads only; time
 * O(nb^2) for nb boundary edges (each pair once, a box test first), no
 * memory. Returns RMK_OK or RMK_E_ARG (NULL, or counts above the
 * capacities). */
int rmk_mesh2_boundary_crossings(const rmk_mesh2 *mesh, size_t *pairs);
const char *rmk_mesh2_fault_str(rmk_mesh2_fault fault);

/* Triangle quality q = 2 r_in / r_out = (b+c-a)(c+a-b)(a+b-c) / (abc):
 * 1 for an equilateral triangle, 0 for a degenerate one. Computed from the
 * edge lengths, so it is >= 0 whatever the orientation; see signed area. */
rmk_real rmk_tri_quality(const rmk_real *p0, const rmk_real *p1, const rmk_real *p2);
/* The same q from the side lengths a, b, c (a opposite p0: |p2 - p1|, b =
 * |p0 - p2|, c = |p1 - p0|, each the correctly rounded root of dx^2 + dy^2
 * as rmk_tri_quality takes them: the same bits). */
rmk_real rmk_tri_quality_sides(rmk_real a, rmk_real b, rmk_real c);
/* Twice the signed area, > 0 for counter-clockwise. */
rmk_real rmk_tri_area2(const rmk_real *p0, const rmk_real *p1, const rmk_real *p2);
/* rmk_tri_quality_sides and rmk_tri_quality inline, for the sweeps that
 * measure every triangle or fan (the same operations: the same bits). */
static inline rmk_real rmk_tri_quality_sides_inline(rmk_real a, rmk_real b, rmk_real c)
{
    rmk_real den = a * b * c;
    rmk_real q;
    if (!(den > RMK_R(0.0))) {
        return RMK_R(0.0);
    }
    q = (b + c - a) * (c + a - b) * (a + b - c) / den;
    /* Rounding can push a flat triangle's q below 0 or a perfect one above 1. */
    if (q < RMK_R(0.0)) {
        q = RMK_R(0.0);
    }
    if (q > RMK_R(1.0)) {
        q = RMK_R(1.0);
    }
    return q;
}
static inline rmk_real rmk_tri_side(const rmk_real *a, const rmk_real *b)
{
    rmk_real dx = b[0] - a[0];
    rmk_real dy = b[1] - a[1];
    return rmk_sqrt(dx * dx + dy * dy);
}
static inline rmk_real rmk_tri_quality_inline(const rmk_real *p0, const rmk_real *p1,
                                              const rmk_real *p2)
{
    return rmk_tri_quality_sides_inline(rmk_tri_side(p1, p2), rmk_tri_side(p2, p0),
                                        rmk_tri_side(p0, p1));
}
/* rmk_tri_quality of the live triangle slot t, at its corners' places. */
static inline rmk_real rmk_mesh2_triangle_quality(const rmk_mesh2 *m, rmk_index t)
{
    const rmk_index *c = &m->tri[3u * (size_t)t];
    return rmk_tri_quality_inline(&m->xy[2u * (size_t)c[0]], &m->xy[2u * (size_t)c[1]],
                                  &m->xy[2u * (size_t)c[2]]);
}

#define RMK_QUALITY_BINS 10
typedef struct rmk_mesh2_stats {
    size_t vertices;          /* live vertices */
    size_t triangles;         /* live triangles */
    size_t boundary_edges;
    size_t inverted;          /* area < 0 */
    size_t degenerate;        /* area == 0 */
    rmk_real min_q;           /* over live triangles; 0 for an empty mesh */
    rmk_real mean_q;
    size_t histogram[RMK_QUALITY_BINS]; /* bin k counts q in [k/10, (k+1)/10), q = 1 in bin 9 */
} rmk_mesh2_stats;

/* Quality statistics of the live triangles. Errors: RMK_E_ARG. O(nt). */
int rmk_mesh2_stats_compute(const rmk_mesh2 *mesh, rmk_mesh2_stats *stats);

#endif /* RMK_MESH2_H */
