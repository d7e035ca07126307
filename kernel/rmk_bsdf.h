/*
 * rmk_bsdf.h - the domain of a mesh given only by the mesh itself: the
 * signed distance to its boundary polyline (DESIGN step 5).
 *
 * rmk_bsdf_build copies the mesh's boundary edges (half-edges with
 * adj == RMK_NONE; one closed loop per boundary component, holes included)
 * into arena memory, so the old boundary stays the domain while the mesh's
 * vertices move. Then
 *
 *     phi(p) = +-min over boundary segments of |p - segment|,
 *
 * negative inside the mesh. The distance is the exact minimum of
 * rmk_geom_seg_dist2 over all segments, square-rooted once (the same
 * formula and operations as a brute-force scan, so the same bits).
 *
 * Sign: of the nearest feature (Baerentzen-Aanaes). Nearest point inside a
 * segment: the exact side of the segment (rmk_orient2d; the mesh lies to
 * the left of each boundary half-edge). Nearest point a vertex: the sign of
 * (p - v) . n_v with the pseudo-normal n_v = sum of the two unit outward
 * normals of the segments at v (in 2-D the angle-weighted pseudo-normal is
 * this plain sum: both "angles" are pi). This is correct for every p whose
 * nearest boundary point is found, convex or reflex vertex alike.
 *
 * Search: a uniform grid of nx * ny <= n_cells square cells over the
 * boundary's bounding box; each segment is listed once, in the cell of its
 * midpoint (counting sort: exactly one entry per segment). A query visits
 * rings of cells around its own cell (clamped into the grid) outwards and
 * stops when the ring's distance from p, less half the longest segment,
 * is at least the best distance found. Work per query: at most
 * nx * ny cells and ne segments (all rings), typically a few cells and a
 * few segments near the boundary; rmk_bsdf_stats counts both. Cell size
 * cs = max(mean segment length, sqrt(box area / n_cells)), grown by 1.25
 * until nx * ny <= n_cells (at most 64 times).
 */
#ifndef RMK_BSDF_H
#define RMK_BSDF_H

#include <stdint.h>
#include <stddef.h>
#include "rmk_config.h"
#include "rmk_status.h"
#include "rmk_arena.h"
#include "rmk_mesh2.h"
#include "rmk_sdf.h"

/* Bytes rmk_bsdf_build takes from the arena for ne boundary edges and a
 * grid of at most nc cells: per segment its start point and the
 * pseudo-normal at it (2 + 2 reals), next/previous segment and the cell
 * list entry (3 indices); per cell its start in the list (nc + 1 uint32). */
#define RMK_BSDF_BYTES(ne, nc) \
    (2u * RMK_ARENA_ARRAY_BYTES(2u * (size_t)(ne), sizeof(rmk_real)) + \
     3u * RMK_ARENA_ARRAY_BYTES((ne), sizeof(rmk_index)) + \
     RMK_ARENA_ARRAY_BYTES((size_t)(nc) + 1u, sizeof(uint32_t)))

/* Largest cell budget (cell ids and list offsets are uint32). */
#define RMK_BSDF_MAX_CELLS ((size_t)1 << 28)

/* Counters; rmk_bsdf_phi adds to bsdf->stats, rmk_bsdf_query reports one
 * query. */
typedef struct rmk_bsdf_stats {
    uint32_t queries;
    uint32_t cells_visited;
    uint32_t segments_examined;
    uint32_t max_segments;  /* most segments one query examined */
} rmk_bsdf_stats;

typedef struct rmk_bsdf {
    size_t ne;            /* boundary segments (= boundary vertices) */
    uint32_t nx, ny;      /* grid cells per direction, nx * ny <= n_cells */
    rmk_real x0, y0;      /* grid origin (lower-left corner) */
    rmk_real cs, inv_cs;  /* cell size and its inverse */
    rmk_real slack;       /* half the longest segment, plus 1% of a cell for rounding */
    rmk_real box[4];      /* boundary bounding box xmin ymin xmax ymax */
    rmk_real *xy;         /* [2 ne] segment i runs from xy[2i] to xy[2 next[i]] */
    rmk_real *vn;         /* [2 ne] pseudo-normal at the start of segment i */
    rmk_index *next;      /* [ne] following segment of the same loop */
    rmk_index *prev;      /* [ne] preceding segment */
    rmk_index *items;     /* [ne] segments sorted by cell */
    uint32_t *cell_start; /* [nx ny + 1] cell c lists items[cell_start[c] .. cell_start[c+1]) */
    rmk_bsdf_stats stats; /* accumulated by rmk_bsdf_phi */
} rmk_bsdf;

/* What one query found. */
typedef struct rmk_bsdf_hit {
    rmk_real phi;       /* signed distance */
    rmk_index segment;  /* nearest segment */
    unsigned feature;   /* 0: its start vertex, 1: its interior, 2: its end vertex */
    uint32_t cells;     /* cells visited */
    uint32_t segments;  /* segments examined */
} rmk_bsdf_hit;

/* Number of boundary edges of a mesh (for sizing). Errors: RMK_E_ARG. O(nt). */
int rmk_bsdf_boundary_edges(const rmk_mesh2 *mesh, size_t *ne);

/* Copies the boundary of `mesh` and builds the grid; takes exactly
 * RMK_BSDF_BYTES(ne, n_cells) from the arena (ne = boundary edges).
 * Needs the mesh invariants (rmk_mesh2_check): each boundary vertex's vtri
 * is its boundary half-edge, so the loops are linked without scratch.
 * Time O(nt + ne log ne + n_cells).
 * Errors: RMK_E_ARG (NULL, n_cells 0 or above RMK_BSDF_MAX_CELLS, no
 * boundary), RMK_E_NONFINITE (a boundary coordinate), RMK_E_INVALID (the
 * boundary links are broken), RMK_E_NOMEM (nothing taken). On error *bsdf
 * and the arena are unchanged. */
int rmk_bsdf_build(rmk_bsdf *bsdf, const rmk_mesh2 *mesh, rmk_arena *arena, size_t n_cells);

/* One query; reads only (reentrant). `hit` receives the result. Errors:
 * RMK_E_ARG (NULL), RMK_E_NONFINITE (p). */
int rmk_bsdf_query(const rmk_bsdf *bsdf, const rmk_real p[2], rmk_bsdf_hit *hit);

/* rmk_sdf_fn over a built rmk_bsdf (ctx): phi of rmk_bsdf_query, and adds
 * the query's counts to bsdf->stats (the only thing it writes; use
 * rmk_bsdf_query from concurrent contexts). Non-finite p gives +max. */
rmk_real rmk_bsdf_phi(const rmk_real p[2], void *ctx);

/* sdf = { rmk_bsdf_phi, bsdf }. Errors: RMK_E_ARG. */
int rmk_bsdf_sdf(rmk_bsdf *bsdf, rmk_sdf *sdf);

/* Sets RMK_VF_CORNER on every boundary vertex where the boundary turns by
 * more than max_turn radians (0 < max_turn < pi; e.g. 30 degrees =
 * 0.5236): the angle between the incoming and the outgoing boundary edge
 * directions, either way (convex or reflex). Flags already set stay set.
 * *n_corners (may be NULL) = boundary vertices that turn more than
 * max_turn. Checks every boundary fan before it writes: on error nothing
 * changes. Time O(nv + nt) (each fan walk is bounded by nt).
 * Errors: RMK_E_ARG (NULL, max_turn out of range), RMK_E_INVALID (a
 * boundary vertex whose vtri is not a boundary half-edge, or a fan walk
 * longer than nt). */
int rmk_bsdf_flag_corners(rmk_mesh2 *mesh, rmk_real max_turn, size_t *n_corners);

#endif /* RMK_BSDF_H */
