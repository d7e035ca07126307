/*
 * rmk_bgmesh.h - a size field given on an old mesh, kept as the background
 * of the remesh: h(p) = the linear interpolation of the old per-vertex
 * sizes in the old triangle that contains p. docs/bgmesh.md has the
 * method, the memory formula and the measurements.
 *
 * rmk_bgmesh_init copies what the lookup needs out of the old mesh into
 * arena memory (so the old mesh may then be remeshed in place): the vertex
 * coordinates, one size per vertex, the triangle corners and their
 * adjacency, the list of boundary half-edges, and a uniform grid of seed
 * triangles over the bounding box. A query
 *   1. takes the seed triangle of p's grid cell (fixed at init: a query
 *      never depends on earlier queries) and walks along the straight line
 *      from the seed's centroid to p (exact orientation tests, at most nt
 *      steps) to the triangle that contains p;
 *   2. if the line leaves the old mesh through a boundary edge first, asks
 *      the old boundary's distance function (an rmk_bsdf built from the
 *      same old mesh, which the remesh has as its domain anyway) for the
 *      nearest old boundary edge: p outside (phi >= 0) is clamped onto it
 *      (the size at the nearest point of that edge); p inside (a hole or a
 *      concave part of the boundary lay on the line) walks again from the
 *      triangle of that edge; if that walk is blocked too, every triangle
 *      is tested (the exact fallback, never needed in the tests' meshes
 *      but bounded: nt triangles).
 * The value in the triangle that contains p:
 *   - p a corner: that corner's size, exactly;
 *   - p on an edge (an exact orientation is 0): (1 - s) h_a + s h_b with s
 *     the projection parameter of p from the lower-numbered end a, clamped
 *     to [0, 1] (the same formula whichever triangle of the edge was found,
 *     and the same as the clamp of a point outside a boundary edge);
 *   - otherwise the barycentric mean sum(w_i h_i) / sum(w_i), w_i >= 0 the
 *     sub-triangle areas.
 * So h(p) is a pure function of p and the old mesh (with its bsdf): it
 * does not depend on the grid, the seeds or the order of queries, and
 * gives the same bits on every target for a given rmk_real. It is finite
 * and > 0 for every finite p (a convex combination of the old sizes).
 *
 * Work per query: one grid lookup, at most 2 walks of at most nt steps
 * (two exact orientation tests per step), at most one rmk_bsdf_query,
 * and in the exact fallback nt triangle tests; typically a few walk steps.
 *
 * Memory: exactly RMK_BGMESH_BYTES(nv, nt, nb, cells) bytes from the arena
 * (nv, nt the old mesh's vertex and triangle slots, nb its boundary
 * half-edges, cells = bg->nx * bg->ny); they stay taken until the caller
 * rolls the arena back. The bsdf is the caller's and is not counted.
 */
#ifndef RMK_BGMESH_H
#define RMK_BGMESH_H

#include <stddef.h>
#include <stdint.h>
#include "rmk_config.h"
#include "rmk_status.h"
#include "rmk_arena.h"
#include "rmk_mesh2.h"
#include "rmk_bsdf.h"
#include "rmk_density.h"

/* The copied arrays: per vertex slot 2 reals (xy) + 1 real (h), per
 * triangle slot 3 + 3 indices (corners, adjacency), per boundary
 * half-edge 1 index; each array rounded up to RMK_ARENA_ALIGN. */
#define RMK_BGMESH_ARRAYS_BYTES(nv, nt, nb) \
    (RMK_ARENA_ARRAY_BYTES(2u * (size_t)(nv), sizeof(rmk_real)) + \
     RMK_ARENA_ARRAY_BYTES((nv), sizeof(rmk_real)) + \
     2u * RMK_ARENA_ARRAY_BYTES(3u * (size_t)(nt), sizeof(rmk_index)) + \
     RMK_ARENA_ARRAY_BYTES((nb), sizeof(rmk_index)))

/* Everything rmk_bgmesh_init takes: the arrays and one index per grid cell. */
#define RMK_BGMESH_BYTES(nv, nt, nb, cells) \
    (RMK_BGMESH_ARRAYS_BYTES((nv), (nt), (nb)) + RMK_ARENA_ARRAY_BYTES((cells), sizeof(rmk_index)))

/* Largest grid (cell counts are uint32 per direction). */
#define RMK_BGMESH_MAX_CELLS ((size_t)1 << 28)

/* Grid cells when max_cells is 0: one per two triangle slots. */
#define RMK_BGMESH_DEFAULT_CELLS(nt) (((size_t)(nt) + 1u) / 2u)

/* How a query found its value. */
typedef enum rmk_bgmesh_how {
    RMK_BGMESH_INTERIOR = 0, /* strictly inside an old triangle */
    RMK_BGMESH_EDGE = 1,     /* on an old edge */
    RMK_BGMESH_VERTEX = 2,   /* on an old vertex */
    RMK_BGMESH_OUTSIDE = 3   /* outside the old mesh: clamped onto the nearest boundary edge */
} rmk_bgmesh_how;

/* What one query did (rmk_bgmesh_locate). */
typedef struct rmk_bgmesh_hit {
    rmk_real h;              /* the size at p */
    rmk_index triangle;      /* the old triangle that contains p, or the one of the
                                boundary edge p was clamped onto */
    rmk_bgmesh_how how;
    uint32_t steps;          /* walk steps (triangles entered), both walks */
    uint32_t walks;          /* 1, or 2 when the walk restarted at the boundary */
    uint32_t boundary;       /* rmk_bsdf queries: 0 or 1 */
    uint32_t scanned;        /* triangles tested by the exact fallback */
} rmk_bgmesh_hit;

/* The background mesh. The fields are read-only after init; they are here
 * so the caller can own the struct. */
typedef struct rmk_bgmesh {
    size_t nv;               /* vertex slots copied */
    size_t nt;               /* triangle slots copied */
    size_t nb;               /* boundary half-edges */
    uint32_t nx, ny;         /* grid cells per direction */
    rmk_real x0, y0;         /* grid origin: the lower-left corner of the old mesh's box */
    rmk_real sx, sy;         /* cells per unit length: nx / width, ny / height */
    rmk_real *xy;            /* [2 nv] old coordinates */
    rmk_real *h;             /* [nv] old sizes */
    rmk_index *tri;          /* [3 nt] old corners (RMK_NONE in a free slot) */
    rmk_index *adj;          /* [3 nt] old adjacency */
    rmk_index *bnd;          /* [nb] boundary half-edges, ascending (= bsdf segment order) */
    rmk_index *seed;         /* [nx ny] seed triangle of each cell */
    const rmk_bsdf *bsdf;    /* the old boundary (the caller's) */
} rmk_bgmesh;

/* The largest cell count that keeps RMK_BGMESH_BYTES of `old` within
 * `bytes` (capped at RMK_BGMESH_MAX_CELLS), or 0 when the arrays alone do
 * not fit or old is NULL. For a budget per old vertex (docs/bgmesh.md:
 * 40 B for float/uint16, 72 B for double/uint32) pass budget * old->nv.
 * Time O(nt) (counts the boundary half-edges). */
size_t rmk_bgmesh_cells_within(const rmk_mesh2 *old, size_t bytes);

/* Builds the background mesh from `old` (which must pass rmk_mesh2_check),
 * with the sizes h[0 .. old->nv) (NULL: old->h; read at the live
 * vertices) and `bsdf`, which must have been built from `old` as it is now
 * (rmk_bsdf_build) and must stay unchanged while bg is used. The grid gets
 * at most max_cells cells (0: RMK_BGMESH_DEFAULT_CELLS(old->nt)), fewer if
 * the arena has fewer bytes left after the arrays: at least one cell must
 * fit. Takes RMK_BGMESH_BYTES(old->nv, old->nt, nb, bg->nx * bg->ny) bytes
 * and does not change old or bsdf; afterwards old may change freely.
 * Errors (nothing taken, *bg untouched):
 *   RMK_E_ARG        NULL bg, arena, old or bsdf; old without vertices or
 *                    triangles; max_cells above RMK_BGMESH_MAX_CELLS; a
 *                    bsdf that was not built from old (boundary edges or
 *                    points differ)
 *   RMK_E_NONFINITE  a live vertex's coordinate or size is NaN or infinite
 *   RMK_E_RANGE      a coordinate beyond RMK_MESH2_COORD_MAX
 *   RMK_E_HRANGE     a live vertex's size is <= 0
 *   RMK_E_INVALID    old fails rmk_mesh2_check
 *   RMK_E_NOMEM      the arena has fewer than RMK_BGMESH_BYTES(.., 1) bytes left
 *   RMK_E_DEGENERATE no triangle's rounded centroid lies strictly inside it
 *                    (every triangle is a sliver at the rounding level)
 * Time O(nv + nt + cells) plus rmk_mesh2_check. */
int rmk_bgmesh_init(rmk_bgmesh *bg, rmk_arena *arena, const rmk_mesh2 *old, const rmk_real *h,
                    const rmk_bsdf *bsdf, size_t max_cells);

/* The size at p with what the query did. Reads only (reentrant).
 * Errors (*hit untouched): RMK_E_ARG (NULL), RMK_E_NONFINITE (p). */
int rmk_bgmesh_locate(const rmk_bgmesh *bg, const rmk_real p[2], rmk_bgmesh_hit *hit);

/* rmk_size_fn over a built rmk_bgmesh (ctx): the h of rmk_bgmesh_locate.
 * Writes nothing. A NaN or infinite p gives NaN, which the remesher
 * reports as RMK_E_NONFINITE; a NULL ctx or p gives 0 (RMK_E_HRANGE). */
rmk_real rmk_bgmesh_size(const rmk_real p[2], void *ctx);

/* size = { rmk_bgmesh_size, bg }, for rmk_remesh_params.size or
 * rmk_density_options.size. Errors: RMK_E_ARG (NULL). */
int rmk_bgmesh_size_fn(rmk_bgmesh *bg, rmk_density_size *size);

#endif /* RMK_BGMESH_H */
