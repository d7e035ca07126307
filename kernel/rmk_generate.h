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
 *      makes no triangle of its fan clockwise or flat (exact) and no fan
 *      near it wind twice (rmk_slots_move_ok) (the nearest boundary vertex
 *      if |phi(point)| <= 1e-2 s, else the nearest vertex), which gets
 *      RMK_VF_FIXED; a vertex already fixed is not taken twice.
 *   7. with a size function, steps 2-5 are graded instead (a lattice at the
 *      spacing the capacity allows misses thin parts where h is small: the
 *      NACA airfoil; measured in docs/remesh.md): the whole box lattice, with about
 *      max_vertices / RMK_GENERATE_REFINE_COARSE points (not finer than
 *      step 1's s), is imported uncut and refined to the size field (up to
 *      RMK_GENERATE_REFINE_ROUNDS rounds of one density pass, Delaunay
 *      flip sweeps and RMK_GENERATE_REFINE_SPRINGS spring iterations that
 *      hold the lattice's outline), then cut by step 3's rule per
 *      triangle (corners, three points per edge, centroid; geps = 1e-3
 *      times its longest edge), fixed up by step 4 on the mesh's fans,
 *      imported again, and step 6 runs (info->graded). A refused snap:
 *      the mesh is fitted (the lattice is too coarse there): up to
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
 * Memory: rmk_generate_start takes at most RMK_GENERATE_SCRATCH_BYTES(L,
 * mv, mt) while it runs (L = max_lattice, mv, mt the mesh capacities) and
 * returns it: the largest of (a) the arrays (keep flags: max(2 L, mt)
 * bytes; numbering: max(L, mv) indices; the import's 2 mv reals and 3 mt
 * indices) plus the import's scratch, (b) a density pass, (c) a spring
 * iteration; the phases never overlap.
 *
 * Errors leave the mesh unchanged except RMK_E_REFUSED for a fixed point
 * (the mesh is then the valid imported mesh with the points before it
 * fixed), a bad size met by the graded refinement at a new point
 * (RMK_E_NONFINITE / RMK_E_HRANGE: the mesh is the valid refined box mesh)
 * and errors of rmk_remesh (the mesh valid, as the driver left it).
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

/* The graded start (a size function): rounds of refinement of the uncut
 * box lattice (one density pass, Delaunay flip sweeps, spring iterations)
 * before the cut, at most ROUNDS; FLIPS sweeps at most per round; the
 * lattice starts with about max_vertices / COARSE vertices. */
#ifndef RMK_GENERATE_REFINE_ROUNDS
#define RMK_GENERATE_REFINE_ROUNDS 16u
#endif
#define RMK_GENERATE_REFINE_FLIPS 8u
#ifndef RMK_GENERATE_REFINE_SPRINGS
#define RMK_GENERATE_REFINE_SPRINGS 2u
#endif
#ifndef RMK_GENERATE_REFINE_COARSE
#define RMK_GENERATE_REFINE_COARSE 4u
#endif

/* The keep flags (one per lattice triangle, then one per triangle slot
 * of the refined mesh) and the numbering (one per lattice point, then per
 * vertex slot). */
#define RMK_GENERATE_MAXZ(a, b) ((size_t)(a) > (size_t)(b) ? (size_t)(a) : (size_t)(b))
#define RMK_GENERATE_KEEP_BYTES(max_lattice, max_t) \
    RMK_GENERATE_MAXZ(2u * (size_t)(max_lattice), (max_t))
#define RMK_GENERATE_VMAP_COUNT(max_lattice, max_v) RMK_GENERATE_MAXZ((max_lattice), (max_v))

/* The arrays of steps 2-5 (and of the graded cut): keep flags,
 * numbering, the import's coordinates and triangles. */
#define RMK_GENERATE_ARRAY_BYTES(max_lattice, max_v, max_t) \
    (RMK_ARENA_ARRAY_BYTES(RMK_GENERATE_KEEP_BYTES((max_lattice), (max_t)), 1u) + \
     RMK_ARENA_ARRAY_BYTES(RMK_GENERATE_VMAP_COUNT((max_lattice), (max_v)), sizeof(rmk_index)) + \
     RMK_ARENA_ARRAY_BYTES(2u * (size_t)(max_v), sizeof(rmk_real)) + \
     RMK_ARENA_ARRAY_BYTES(3u * (size_t)(max_t), sizeof(rmk_index)))

/* The scratch rmk_generate_start needs: the largest of its three phases,
 * which never overlap: (a) the arrays with the import's scratch (the
 * lattice import, and the import of the graded cut); (b) a density pass
 * (the graded refinement, the pre-fit); (c) a spring iteration (same).
 * Exact when an import fills the mesh (its scratch is taken for the
 * imported counts, here bounded by the capacities); tested against the
 * arena's peak in tests/test_remesh.c. */
#define RMK_GENERATE_SCRATCH_BYTES(max_lattice, max_v, max_t) \
    RMK_GENERATE_MAXZ(RMK_GENERATE_ARRAY_BYTES((max_lattice), (max_v), (max_t)) + \
                          RMK_MESH2_IMPORT_SCRATCH_BYTES((max_v), (max_t)), \
                      RMK_GENERATE_MAXZ(RMK_DENSITY_BYTES((max_v), (max_t)), RMK_SMOOTH_BYTES(max_v)))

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
    bool graded;             /* the box lattice was refined before the cut (step 7) */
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
