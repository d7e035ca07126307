/*
 * rmk_generate.h - a mesh from nothing: a domain (rmk_sdf and a bounding
 * box) and a size, DistMesh style, but with a fixed capacity and no
 * Delaunay triangulation.
 *
 * rmk_generate_start builds the starting mesh:
 *   1. spacing s: the uniform h0, or the smallest size fn gives on a
 *      17 x 17 sample grid of the box (inside points only, if any), grown
 *      by 1.25 (at most RMK_GENERATE_GROW times) while the lattice has
 *      more than max_lattice points or the kept part does not fit the
 *      mesh's capacities;
 *   2. an equilateral lattice over the box (rows s sqrt(3)/2 apart, odd
 *      rows shifted by s/2, one row and column of margin), 2 triangles per
 *      lattice cell;
 *   3. a triangle is kept iff its centroid has phi < -geps and its three
 *      corners phi < geps, geps = 1e-3 s (DistMesh's rule);
 *   4. fix-up: a lattice vertex whose kept triangles form more than one
 *      fan keeps only its largest fan (the first in counter-clockwise
 *      order from the +x axis on a tie), repeated until every vertex has
 *      one fan (each sweep that changes something drops a triangle, so at
 *      most `kept` sweeps of the lattice);
 *   5. unused lattice vertices are dropped, the rest numbered in lattice
 *      order and imported (rmk_mesh2_import validates), h = the size at
 *      each vertex;
 *   6. fixed points: each is snapped onto the nearest vertex whose snap
 *      makes no triangle of its fan clockwise or flat (exact) (the nearest
 *      boundary vertex if |phi(point)| <= 1e-2 s, else the nearest vertex),
 *      which gets RMK_VF_FIXED; a vertex already fixed is not taken twice.
 *      A snap that would make a triangle of the vertex's fan clockwise or
 *      flat (exact) is not made; then the mesh is fitted first (the
 *      lattice is too coarse there, e.g. at a thin trailing edge): up to
 *      RMK_GENERATE_PREFIT_ROUNDS rounds of one density pass and
 *      RMK_GENERATE_PREFIT_SPRINGS spring iterations with the points so
 *      far fixed, retrying the snaps after each round; still refused:
 *      RMK_E_REFUSED, info->index = the point.
 * Boundary vertices are not projected here: the driver's spring
 * iterations project every boundary vertex onto phi = 0, guarded against
 * inversions (so the first iterations pull the staircase onto the curve).
 *
 * rmk_generate runs rmk_generate_start and then the driver (rmk_remesh)
 * with the same size, so density control refines or coarsens to h and
 * the springs fit the boundary. For time slices call rmk_generate_start,
 * then rmk_remesh_init / rmk_remesh_step yourself.
 *
 * Memory: rmk_generate_start takes RMK_GENERATE_SCRATCH_BYTES(L, mv, mt)
 * while it runs (L = max_lattice, mv, mt the mesh capacities) and returns
 * it: 1 byte per lattice triangle (2 L), 1 index per lattice vertex, the
 * imported arrays (2 mv reals, 3 mt indices) and the import's scratch.
 *
 * Errors leave the mesh unchanged except RMK_E_REFUSED for a fixed point
 * (the mesh is then the valid imported mesh with the points before it
 * fixed) and errors of rmk_remesh (the mesh valid, as the driver left it).
 */
#ifndef RMK_GENERATE_H
#define RMK_GENERATE_H

#include <stddef.h>
#include <stdint.h>
#include <stdbool.h>
#include "rmk_config.h"
#include "rmk_status.h"
#include "rmk_arena.h"
#include "rmk_mesh2.h"
#include "rmk_sdf.h"
#include "rmk_density.h"
#include "rmk_remesh.h"
#include "rmk_smooth.h"

/* Times the spacing may grow by 1.25 to fit the capacities. */
#define RMK_GENERATE_GROW 48u
/* Samples per side of the box for the smallest size. */
#define RMK_GENERATE_SAMPLES 17u

/* Fit rounds before a refused fixed point is tried again, and spring
 * iterations per round (see step 6). */
#define RMK_GENERATE_PREFIT_ROUNDS 12u
#define RMK_GENERATE_PREFIT_SPRINGS 4u

#define RMK_GENERATE_SCRATCH_BYTES(max_lattice, max_v, max_t) \
    (RMK_DENSITY_BYTES((max_v), (max_t)) + RMK_SMOOTH_BYTES(max_v) + \
     RMK_ARENA_ARRAY_BYTES(2u * (size_t)(max_lattice), 1u) + \
     RMK_ARENA_ARRAY_BYTES((max_lattice), sizeof(rmk_index)) + \
     RMK_ARENA_ARRAY_BYTES(2u * (size_t)(max_v), sizeof(rmk_real)) + \
     RMK_ARENA_ARRAY_BYTES(3u * (size_t)(max_t), sizeof(rmk_index)) + \
     RMK_MESH2_IMPORT_SCRATCH_BYTES((max_v), (max_t)))

typedef struct rmk_generate_params {
    const rmk_sdf *sdf;      /* the domain, required */
    rmk_real box[4];         /* xmin ymin xmax ymax, containing phi <= 0 */
    rmk_density_size size;   /* fn, or fn == NULL for the uniform h0 */
    rmk_real h0;             /* the uniform size (fn == NULL), finite, > 0 */
    const rmk_real *fixed;   /* [2 n_fixed] points to keep, or NULL */
    size_t n_fixed;
    size_t max_lattice;      /* lattice points at most; 0 = 4 * mesh->max_vertices */
} rmk_generate_params;

typedef struct rmk_generate_info {
    rmk_real spacing;        /* the lattice spacing s used */
    size_t lattice_vertices;
    size_t lattice_triangles;
    size_t kept;             /* triangles inside after step 3 */
    size_t dropped;          /* triangles removed by the fan fix-up */
    size_t vertices;         /* of the imported mesh */
    size_t triangles;
    size_t index;            /* RMK_E_REFUSED: the fixed point */
} rmk_generate_info;

/* Builds the starting mesh in `mesh` (initialised by rmk_mesh2_init with
 * its capacities; its content is replaced). Errors: RMK_E_ARG (NULL,
 * no phi, empty or non-finite box, h0 <= 0 without fn, fixed NULL with
 * n_fixed > 0), RMK_E_NONFINITE / RMK_E_HRANGE (a bad size), RMK_E_CAPACITY
 * (nothing fits even after growing the spacing, or nothing is inside),
 * RMK_E_NOMEM, errors of rmk_mesh2_import, RMK_E_REFUSED (a fixed point).
 * Work: O(L) lattice work, 4 phi calls per lattice triangle, the fix-up
 * sweeps, O(nv) per fixed point. info may be NULL. */
int rmk_generate_start(rmk_mesh2 *mesh, rmk_arena *arena, const rmk_generate_params *gp,
                       rmk_generate_info *info);

/* rmk_generate_start, then rmk_remesh_run with rp (NULL: the defaults of
 * rmk_remesh_defaults) whose sdf and size are replaced by gp's (a uniform
 * h0 becomes the vertex sizes). The driver needs
 * RMK_REMESH_BYTES(mesh capacities) more. Errors: those of both. */
int rmk_generate(rmk_mesh2 *mesh, rmk_arena *arena, const rmk_generate_params *gp,
                 const rmk_remesh_params *rp, rmk_generate_info *info,
                 rmk_remesh_report *report);

#endif /* RMK_GENERATE_H */
