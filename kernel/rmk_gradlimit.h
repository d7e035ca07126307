/*
 * rmk_gradlimit.h - gradient limiting of a vertex size field (DESIGN step 2).
 *
 * Given wanted sizes h0 at the vertices of an rmk_mesh2 and a limit g > 0,
 * computes h <= h0 with |grad h| <= g in the sense of the Hopf-Lax formula
 *     h(x) = min_y ( h0(y) + g dist(x, y) ),
 * dist measured inside the domain (straight on a convex one). The solver is
 * an ordered (Dijkstra-like) one on the mesh itself: every live vertex starts
 * "trial" with h = h0 (in a queue sorted once by h0; a vertex moves to a
 * 4-ary heap when its value drops); the smallest is popped and frozen,
 * and each of its neighbours is relaxed once, over the two triangles of
 * the fan it is a corner of. Each value carries
 * the vertex it came from (its "source" s), so the main candidate is the
 * exact cone h0(s) + g |x - x_s|; it is accepted only when the straight line
 * from x_s reaches x through the triangle being relaxed (so sizes do not
 * leak across slits or around reflex corners). Edge relaxations
 * h_j + g |x_i - x_j| and the triangle (segment minimisation) update cover
 * what the cones miss. docs/gradlimit.md has the method, the accuracy
 * measured against brute force and the proof of the work bound.
 *
 * Guarantees, for every live vertex v (not RMK_VF_DELETED):
 *   - h_out[v] <= h0[v]; h_out[v] == h0[v] bit for bit when no candidate is
 *     smaller, in particular when the P1 interpolant of h0 has |grad| < g on
 *     every triangle and the domain is convex;
 *   - h_out[v] > 0 and finite;
 *   - the same bits on every target for a given rmk_real (ties in the heap
 *     are broken by (h, vertex index); no evaluation-order freedom).
 *
 * Memory: RMK_GRADLIMIT_SCRATCH_BYTES(mesh->nv) bytes of `scratch`, taken
 * and returned before the call returns (on every path). Nothing else.
 *
 * Work: a sort of the live vertices by h0 (radix, 3 or 6 passes of O(nv)),
 * then at most P = (live vertices) + max_reopen pops (max_reopen is
 * an option, by default the number of live vertices, so P <= 2 nv); each pop
 * walks the fan of the popped vertex once (degree d steps) and relaxes its
 * d (d + 1 on the boundary) neighbours, each O(1) plus at most one heap
 * sift of <= log4(nv) + 1 levels. Without re-openings
 * the walks together visit every live triangle 3 times: O(nt log nv) total;
 * with them, O((nt + max_reopen * max_degree) log nv). A budget max_pops
 * stops earlier with RMK_E_BUDGET.
 */
#ifndef RMK_GRADLIMIT_H
#define RMK_GRADLIMIT_H

#include <stddef.h>
#include <stdint.h>
#include "rmk_config.h"
#include "rmk_status.h"
#include "rmk_arena.h"
#include "rmk_mesh2.h"

/* Bytes of the state of one vertex slot: two reals (the working size and
 * the cone of the second source), three indices (the source, the second
 * source and the queue position) and a flag, padded to a multiple of a
 * real. */
#define RMK_GRADLIMIT_VERT_BYTES \
    ((2u * sizeof(rmk_real) + 3u * sizeof(rmk_index) + sizeof(bool) + sizeof(rmk_real) - 1u) / \
     sizeof(rmk_real) * sizeof(rmk_real))

/* Scratch bytes for a mesh with nv vertex slots: per slot its state and two
 * indices (a heap slot and a slot of the sorted queue); 40 B for
 * double/uint32, 20 B for float/uint16. */
#define RMK_GRADLIMIT_SCRATCH_BYTES(nv) \
    (RMK_ARENA_ARRAY_BYTES((nv), RMK_GRADLIMIT_VERT_BYTES) + \
     2u * RMK_ARENA_ARRAY_BYTES((nv), sizeof(rmk_index)))

/* max_reopen value meaning "as many as there are live vertices". */
#define RMK_GRADLIMIT_REOPEN_AUTO ((size_t)-1)

/* Which candidates the solver uses. Only RMK_GRADLIMIT_CONE is meant for
 * production; the other two are the classic methods, kept so the accuracy
 * comparison in docs/gradlimit.md and the tests is made with the same code. */
typedef enum rmk_gradlimit_method {
    RMK_GRADLIMIT_CONE = 0,     /* source cones + edges + triangle update (default) */
    RMK_GRADLIMIT_TRIANGLE = 1, /* edges + triangle update (fast marching style) */
    RMK_GRADLIMIT_EDGE = 2      /* edges only: a graph Dijkstra */
} rmk_gradlimit_method;

typedef struct rmk_gradlimit_options {
    rmk_real g;                  /* the gradient limit, finite and > 0 */
    rmk_gradlimit_method method; /* RMK_GRADLIMIT_CONE */
    /* A frozen vertex that a later update lowers by more than
     * reopen_tol * h goes back into the heap, at most max_reopen times in
     * all (RMK_GRADLIMIT_REOPEN_AUTO = the number of live vertices; 0 = never).
     * Smaller lowerings of frozen vertices are dropped. reopen_tol must be
     * finite and >= 0; default 1e-6 (double) / 1e-5 (float). */
    size_t max_reopen;
    rmk_real reopen_tol;
    /* Work budget: at most this many heap pops, else RMK_E_BUDGET with the
     * outputs untouched. 0 = no budget beyond the bound above. */
    size_t max_pops;
} rmk_gradlimit_options;

/* What the solver did, and on a refused h0 where. */
typedef struct rmk_gradlimit_report {
    size_t pops;       /* heap pops, <= live vertices + reopened */
    size_t reopened;   /* frozen vertices put back into the heap */
    size_t lowered;    /* live vertices with h_out < h0 */
    size_t from_cone;  /* final values that are an exact source cone (CONE method) */
    size_t index;      /* RMK_E_NONFINITE / RMK_E_ARG on h0: the vertex; else 0 */
} rmk_gradlimit_report;

/* The default options for limit g. Errors: RMK_E_ARG (opt NULL). */
int rmk_gradlimit_defaults(rmk_gradlimit_options *opt, rmk_real g);

/* Limits h0 (one value per vertex slot, mesh->nv of them) into h_out
 * (the same length). h_out may be the same array as h0 (for example
 * mesh->h for both); otherwise they must not overlap. Slots of deleted
 * vertices are neither read nor written. The mesh is only read; it must
 * be valid (rmk_mesh2_check); the fan walks check what they step on and
 * report RMK_E_INVALID instead of running away.
 * Returns RMK_OK, or, with h_out untouched and the scratch returned:
 *   RMK_E_ARG       a NULL pointer, opt->g not finite or <= 0, an unknown
 *                   method, reopen_tol negative or not finite; or h0[v] <= 0
 *                   at a live vertex v (report->index = v)
 *   RMK_E_NONFINITE h0[v] NaN or infinite at a live vertex v (report->index = v)
 *   RMK_E_INVALID   nv/nt above capacity, a live vertex without a live
 *                   triangle, a fan that does not close (or that closes
 *                   although vtri is a boundary half-edge), whose
 *                   triangles do not chain or whose walk leaves the arrays
 *   RMK_E_NOMEM     fewer than RMK_GRADLIMIT_SCRATCH_BYTES(mesh->nv) bytes left
 *   RMK_E_BUDGET    opt->max_pops pops were not enough
 * `report` may be NULL. */
int rmk_gradlimit_run(const rmk_mesh2 *mesh, rmk_arena *scratch, const rmk_gradlimit_options *opt,
                      const rmk_real *h0, rmk_real *h_out, rmk_gradlimit_report *report);

/* rmk_gradlimit_run with rmk_gradlimit_defaults(g). Same statuses. */
int rmk_gradlimit(const rmk_mesh2 *mesh, rmk_arena *scratch, rmk_real g, const rmk_real *h0,
                  rmk_real *h_out, rmk_gradlimit_report *report);

#endif /* RMK_GRADLIMIT_H */
