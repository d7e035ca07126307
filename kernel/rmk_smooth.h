/*
 * rmk_smooth.h - one iteration of force equilibrium (DESIGN steps 4-5):
 * repulsive springs on the edges, a forward Euler step, projection onto
 * the domain, and a per-vertex guard that never lets a triangle invert.
 *
 * The iteration, for a mesh whose edges have lengths l and wanted sizes
 * h_mid at their midpoints:
 *   1. scale = fscale * sqrt(sum l^2 / sum h_mid^2) over all live edges
 *      (each interior edge once: half-edges e with adj[e] == RMK_NONE or
 *      e < adj[e]); after rmk_smooth_restart_lagged the sums of the
 *      previous iteration's force sweep (its positions before the move);
 *   2. every edge with l < l0 = scale * h_mid pushes its two ends apart
 *      with force (l0 - l) (k = 1; longer edges pull nothing); the forces
 *      are summed at the nodes (Jacobi: all from the positions at step 1);
 *   3. each vertex that is neither RMK_VF_FIXED nor RMK_VF_CORNER, in
 *      increasing slot order, gets the candidate p' = p + dt F (an
 *      interior one plus the caller's drift, rmk_smooth_set_drift); with a
 *      domain (sdf) a RMK_VF_BOUNDARY vertex's candidate is projected onto
 *      phi = 0 (Newton; with a gradient function prm.grad one call per
 *      step, at most project_steps: the point after the last step is not
 *      evaluated; else difference step sqrt(eps) h, at most
 *      project_steps steps, stop at |phi| <= 16 eps (h + |x| + |y|)):
 *      by default with rmk_project_point's central differences (at most
 *      1 + 5 project_steps phi calls), with project_diff =
 *      RMK_SMOOTH_DIFF_FORWARD with forward differences from the phi value
 *      the step has anyway (at most 1 + 3 project_steps; exact for a
 *      straight side, on curves an O(delta) gradient error next to the
 *      rounding error both have; the six cases of bench/bench_cases.sh
 *      end with the same min / mean q to four digits either way);
 *   4. the move d = p' - p is applied only if every triangle of the
 *      vertex's fan stays exactly counter-clockwise (orientation > 0, the
 *      neighbours at their current positions: vertices earlier in the
 *      order have already moved), no fan winds around its vertex more
 *      than rmk_mesh2_check allows, and, for an interior vertex with a
 *      domain, the new point is strictly inside (phi < 0; with inside =
 *      RMK_SMOOTH_INSIDE_NEAR only for a vertex with a boundary neighbour:
 *      one that has none moves inside the polygon of its neighbours, all
 *      interior, so inside the mesh, which leaves the domain only between
 *      a boundary edge and the curve it cuts, in the triangles on the
 *      boundary edges while the boundary is resolved: sagitta below the
 *      height of those triangles; the guard runs first and names the
 *      neighbours' flags, so such a vertex costs no phi call); otherwise d is
 *      halved up to `halvings` times, and if no fraction works the vertex
 *      stays. Each accepted move leaves a mesh that passes rmk_mesh2_check,
 *      so the mesh is valid after every vertex.
 *      The guard's cost: one walk of the fan, each orientation decided by
 *      rmk_orient2d_filter (Shewchuk's first-stage bound, the differences
 *      to the moving point formed once per neighbour) and only an
 *      uncertain one by the exact rmk_orient2d. The winding counts need no
 *      walk for an interior vertex: its link is a simple polygon
 *      star-shaped from it, a point that sees every link edge
 *      counter-clockwise lies in the polygon's kernel, so its fan winds
 *      once again; a neighbour joined by an interior edge keeps its angle
 *      sum and its first and last directions, so its count. Only a
 *      boundary vertex's own count (taken in the same walk) and those of
 *      the two neighbours at the far ends of its boundary edges can
 *      change, each by one corner, whose before/after test is two
 *      comparisons; only a corner turning from 0 to 1 costs that
 *      neighbour's fan walk. tests/test_smooth.c checks the result bit for
 *      bit against the iteration with rmk_mesh2_check as the guard, on
 *      meshes whose boundary fans fold.
 *      Why interior vertices are not projected onto phi = 0 as in DistMesh:
 *      DistMesh re-triangulates, so a node that reaches the boundary
 *      becomes a boundary node. rmk keeps the connectivity; an interior
 *      vertex pushed onto the boundary would sit on a boundary edge and
 *      make a flat triangle (measured: q = 0.000 in the square tests).
 *      Keeping it inside leaves the springs to push it back.
 *      An interior vertex that is already outside (the domain moved over
 *      it between a mover's periods) has no inside candidate within a
 *      spring step; it is sent RMK_SMOOTH_RESCUE_DEPTH h(v) inside along
 *      -grad phi (prm.grad, or forward differences: 2 more phi calls), and
 *      that move, or a halved fraction of it, is taken when the guard
 *      passes and phi there is below phi at the vertex (report.rescued).
 *      With max_boundary_step > 0 a boundary vertex's move (projection
 *      included) is shortened to at most max_boundary_step h(v)
 *      (report.boundary_limited): a mover sets it to its corner step, so a
 *      mesh that lags behind a fast geometry follows it as one piece.
 *      With boundary_ok (NULL by default) a boundary vertex's try that
 *      passed every test above is also given to boundary_ok(boundary_ctx,
 *      mesh, v, c), last; false refuses the try as the guard does (the
 *      mover's crossing guard, rmk_move.h). NULL changes nothing.
 *   5. min and mean q over the live triangles of the result.
 * Everything runs in a fixed order; the same rmk_real gives the same bits
 * on every target.
 *
 * Size source (rmk_density_size, shared with density control): fn == NULL
 * uses the vertex sizes mesh->h (h_mid = (h[a] + h[b]) / 2, the size at a
 * vertex is h[v]); else fn(p, ctx) at the midpoint / at the vertex. Sizes
 * must be finite and > 0 (RMK_E_HRANGE / RMK_E_NONFINITE otherwise).
 *
 * Work units (the budget of rmk_smooth_step): one unit is one slot visited
 * in one of the sweeps: a vertex slot when the forces are cleared, a
 * half-edge slot in the sums and in the forces (at most 1 size evaluation
 * each: only the half-edge that names its edge evaluates), a vertex slot
 * in the move (at most 1 + 5 project_steps phi evaluations for a boundary
 * vertex, 1 + 3 project_steps with forward differences, 1 + halvings for
 * an interior one; 1 + halvings fan walks of deg(v) orientations, for a
 * boundary vertex at most two more walks of a neighbour's fan per try; 1
 * size evaluation), a triangle slot in the quality sweep.
 * One whole iteration is nv + 3 nt + 3 nt + nv + nt units (nv + 3 nt +
 * nv + nt after rmk_smooth_restart_lagged: no sums sweep); the changes
 * of phase cost nothing, so a call that spends its last unit on the last
 * slot completes the iteration. With vertex sizes every h is checked in
 * the sums sweep, before anything moves.
 *
 * Memory: RMK_SMOOTH_BYTES(max_vertices): the force (2 reals) per vertex
 * slot; nothing else (the candidate position lives on the stack while its
 * vertex is processed).
 *
 * Cost (cortex-m4f, float, 16-bit index, QEMU -icount; the remeshed unit
 * square of bench/target/bench_remesh_target.c, 988 vertices, 2852 edges,
 * a size callback with a square root, docs/remesh.md): one whole
 * iteration about 490 instructions per edge (1317 before the guard and
 * the sweeps were reworked): sums 105 and forces 136 per edge, the move
 * about 590 per vertex, the quality sweep 69 per triangle. A continuing
 * iteration (rmk_smooth_restart_lagged, rmk_smooth_skip_quality, forward
 * differences) about 340 per edge, with vertex sizes (size.fn NULL) 325.
 */
#ifndef RMK_SMOOTH_H
#define RMK_SMOOTH_H

#include <stddef.h>
#include <stdint.h>
#include <stdbool.h>
#include "rmk_config.h"
#include "rmk_status.h"
#include "rmk_arena.h"
#include "rmk_mesh2.h"
#include "rmk_sdf.h"
#include "rmk_density.h"

#define RMK_SMOOTH_FSCALE RMK_R(1.2)
#define RMK_SMOOTH_DT RMK_R(0.2)
#define RMK_SMOOTH_HALVINGS 4u
#define RMK_SMOOTH_MAX_HALVINGS 16u
/* An interior vertex found outside the domain is sent this many h(v)
 * inside the boundary (step 4). */
#define RMK_SMOOTH_RESCUE_DEPTH RMK_R(0.5)
#define RMK_SMOOTH_PROJECT_STEPS 3u
/* Gradients of the boundary projection (rmk_smooth_params.project_diff). */
#define RMK_SMOOTH_DIFF_CENTRAL 0u /* rmk_project_point: <= 1 + 5 project_steps phi calls */
#define RMK_SMOOTH_DIFF_FORWARD 1u /* forward differences: <= 1 + 3 project_steps */
/* Which interior vertices must stay strictly inside (phi < 0)
 * (rmk_smooth_params.inside). */
#define RMK_SMOOTH_INSIDE_ALL 0u  /* every one: one phi call per interior move */
#define RMK_SMOOTH_INSIDE_NEAR 1u /* those with a boundary neighbour only (see step 4) */
#define RMK_SMOOTH_NO_BUDGET ((size_t)-1)

/* Bytes rmk_smooth_begin takes: the force per vertex slot. */
#define RMK_SMOOTH_BYTES(max_vertices) \
    RMK_ARENA_ARRAY_BYTES(2u * (size_t)(max_vertices), sizeof(rmk_real))

/* An optional last test of a boundary vertex's move (rmk_smooth_params.
 * boundary_ok): v would go to c, and every other test has passed; true
 * lets the move be made (at once, with no other test after it), false
 * refuses this try as the guard does (the move is halved, up to
 * halvings times, then v stays). Must be pure but for the caller's own
 * records of the accepted move, and bounded. (The mover's test that the
 * boundary does not cross itself, rmk_move.h.) */
typedef bool (*rmk_smooth_boundary_fn)(void *ctx, const rmk_mesh2 *m, rmk_index v,
                                       const rmk_real c[2]);

typedef struct rmk_smooth_params {
    rmk_real fscale;         /* > 1 (springs slightly compressed), finite; 1.2
                                (rmk_smooth_begin refuses <= 1) */
    rmk_real dt;             /* Euler step, 0 < dt <= 1; 0.2 */
    unsigned halvings;       /* tries with d/2, d/4, ...: 0 .. RMK_SMOOTH_MAX_HALVINGS; 4 */
    unsigned project_steps;  /* Newton steps, 1 .. RMK_PROJECT_MAX_ITER; 3 */
    unsigned project_diff;   /* RMK_SMOOTH_DIFF_CENTRAL (default) or _FORWARD */
    unsigned inside;         /* RMK_SMOOTH_INSIDE_ALL (default) or _NEAR */
    rmk_density_size size;   /* the size field */
    const rmk_sdf *sdf;      /* the domain, or NULL: no projection at all */
    rmk_sdf_grad_fn grad;    /* phi with its gradient for the same domain (sdf->ctx),
                                or NULL (default): difference quotients */
    rmk_real max_boundary_step; /* a boundary vertex moves at most this many h(v)
                                per iteration (its projected candidate is
                                shortened to that); 0 (default): no limit */
    rmk_smooth_boundary_fn boundary_ok; /* a last test of each boundary move, or NULL
                                (default): none */
    void *boundary_ctx;      /* boundary_ok's context */
    bool wake_by_reach;      /* active set: an interior vertex without a boundary
                                neighbour that moved by d h(v) > tol marks its
                                neighbours NEXT only when dt d > tol (their pushes
                                change by about d, so their moves by about dt d), else
                                only itself; false (default): every move above tol
                                marks the neighbours */
} rmk_smooth_params;

typedef struct rmk_smooth_report {
    size_t edges;            /* live edges */
    size_t pushing;          /* edges with l < l0 */
    size_t moved;            /* vertices that moved (full or shortened move) */
    size_t shortened;        /* moved by a halved step */
    size_t held;             /* wanted to move but every fraction would invert */
    size_t rescued;          /* interior vertices found outside the domain and
                                sent inwards (step 4) */
    size_t boundary_limited; /* boundary moves shortened to max_boundary_step */
    size_t projected;        /* boundary candidates projected onto phi = 0 */
    size_t project_failed;   /* projections that failed (the vertex stayed) */
    size_t triangles;        /* live triangles in the quality sweep */
    rmk_real scale;          /* fscale * sqrt(sum l^2 / sum h^2) */
    rmk_real max_move;       /* largest wanted interior move dt |F| / h(v) */
    rmk_real max_moved;      /* largest interior move actually made / h(v) */
    rmk_real max_boundary;   /* largest boundary-vertex move actually made / h(v)
                                (after projection: the slide along phi = 0) */
    rmk_real min_q;          /* after the iteration */
    rmk_real mean_q;
    size_t index;            /* a bad size: the vertex or half-edge */
    size_t units;            /* work units spent on this iteration so far */
} rmk_smooth_report;

/* The state of an iteration between calls; fields private. */
typedef struct rmk_smooth {
    rmk_mesh2 *mesh;
    rmk_smooth_params prm;
    rmk_real *force;         /* [2 * mesh->max_vertices] */
    size_t arena_mark;
    size_t cursor;
    int phase;               /* 0 clear, 1 sums, 2 forces, 3 move, 4 quality, 5 done */
    rmk_real sum_l2, sum_h2;
    rmk_real next_scale;     /* scale of the positions at the last force sweep (0: none) */
    bool lagged;             /* this iteration takes next_scale, no sums sweep */
    bool no_quality;         /* this iteration skips the quality sweep */
    bool act_all;            /* with act: this iteration moves every vertex (and marks) */
    const rmk_real *drift;   /* [2 max_vertices] added to interior candidates, or NULL */
    uint8_t *act;            /* [max_vertices] active-set bytes (rmk_smooth_set_active), or NULL */
    rmk_index *on_list;      /* [max_vertices] the ON slots, ascending (rmk_smooth_set_active_list),
                                or NULL */
    size_t n_on;             /* entries of on_list (the clear sweep's so far) */
    size_t on_at;            /* the force or move sweep's next entry */
    rmk_real act_tol;        /* a move above act_tol h(v) marks the vertex */
    rmk_real sum_q;
    rmk_smooth_report report;
} rmk_smooth;

/* fscale 1.2, dt 0.2, 4 halvings, 3 Newton steps with central
 * differences, vertex sizes, no sdf. Errors: RMK_E_ARG. */
int rmk_smooth_defaults(rmk_smooth_params *prm);

/* Checks the parameters, takes RMK_SMOOTH_BYTES(mesh->max_vertices) from
 * the arena and starts an iteration. The mesh must pass rmk_mesh2_check
 * and must not be changed by anything else until the iteration is done
 * (rmk_smooth_restart may follow changes made between iterations).
 * Errors (nothing taken): RMK_E_ARG (NULL, parameters out of range: fscale
 * <= 1 or not finite, dt outside (0, 1], halvings or project_steps out of
 * range, an unknown project_diff; sdf without phi), RMK_E_INVALID (counts
 * above capacity), RMK_E_NOMEM. */
int rmk_smooth_begin(rmk_smooth *s, rmk_mesh2 *mesh, rmk_arena *arena,
                     const rmk_smooth_params *prm);

/* Starts a new iteration with the same buffer (the mesh may have been
 * changed by the operators since the last one). Errors: RMK_E_ARG. */
int rmk_smooth_restart(rmk_smooth *s);

/* As rmk_smooth_restart, but step 1 takes the scale of the positions the
 * previous iteration's force sweep saw (summed there) instead of a sums
 * sweep of its own (0 slots): one iteration is then nv + 3 nt + nv + nt
 * units. For a caller that has not changed the mesh's edges since (the
 * driver after an iteration without flips, repairs or density pass); the
 * scale then lags one Euler step. Without a previous force sweep it is
 * rmk_smooth_restart. Errors: RMK_E_ARG. */
int rmk_smooth_restart_lagged(rmk_smooth *s);

/* After a restart: this iteration skips the quality sweep (0 slots; the
 * report's min_q, mean_q and triangles stay 0). For a caller that needs q
 * only now and then (the driver). Errors: RMK_E_ARG. */
int rmk_smooth_skip_quality(rmk_smooth *s);

/* After a restart: this iteration adds drift[2 v], drift[2 v + 1] to the
 * candidate p + dt F of every interior vertex v (not boundary, fixed or
 * corner vertices) before the guard, so a motion the caller wants on top
 * of the springs (the mover's carry) costs no guard of its own; the
 * halvings halve the sum. The array (2 reals per vertex slot, finite) is
 * the caller's and must stay unchanged until the iteration is complete;
 * NULL (what a restart sets) adds nothing. Errors: RMK_E_ARG. */
int rmk_smooth_set_drift(rmk_smooth *s, const rmk_real *drift);

/* Active set (for the driver, which opts in; without this call nothing
 * changes). The bits of the caller's byte per vertex slot: */
#define RMK_SMOOTH_ACT_ON 1u    /* moved in this iteration (set by the clear sweep) */
#define RMK_SMOOTH_ACT_NEXT 2u  /* to be ON in the next iteration: set here for a vertex
                                   that moved by more than tol h(v), its neighbours and a
                                   held vertex; the caller may set it (a changed fan) */
#define RMK_SMOOTH_ACT_MOVED 4u /* moved by more than tol h(v); set here, cleared by the caller */
#define RMK_SMOOTH_ACT_PLACED 8u /* moved at all; set here, cleared by the caller (whose
                                    cached measures of v's triangles it makes stale) */
/* After a restart: this iteration uses act ([mesh->max_vertices] bytes,
 * the caller's, unchanged by anything else until the iteration is done).
 * Its clear sweep sets ON from NEXT and clears NEXT (all: ON everywhere);
 * the move sweep moves only ON vertices and marks as above (all: every
 * vertex, exactly as without an active set, so the same bits). Unless
 * all, the force sweep gathers at each ON vertex (not fixed, not a
 * corner) the pushes of its own edges over the vertex slots (nv units
 * instead of 3 nt; an edge between two ON vertices is evaluated from both
 * ends, the same force as the edge sweep's; the forces of the others are
 * not written), the iteration takes the scale of the last force sweep
 * that saw every edge (as rmk_smooth_restart_lagged: no sums sweep; if
 * there was none yet, the iteration is an all one), does not update that
 * scale, and its counts (edges, pushing, max_move) are of the ON part: nv
 * + nv + nv + nt units (nt: the quality sweep, unless skipped). A vertex
 * left out moved by at most tol h(v) when it was last ON (and was not
 * held) and no neighbour moved by more since: near equilibrium (the
 * interior of a uniform lattice) most vertices are.
 * Errors: RMK_E_ARG (NULL, no iteration, set after the iteration began,
 * tol not finite or < 0). */
int rmk_smooth_set_active(rmk_smooth *s, uint8_t *act, rmk_real tol, bool all);

/* With an active set that is not an all one (after rmk_smooth_set_active,
 * before the iteration's first unit): the clear sweep also lists the ON
 * slots in `list` (room for mesh->max_vertices indices, the caller's), and
 * the force and move sweeps walk that list instead of testing every
 * slot's byte. The same vertices in the same order, the same units and
 * the same bits; a slot whose ON bit the caller cleared meanwhile is
 * passed as before. rmk_smooth_restart forgets the list. Errors:
 * RMK_E_ARG (NULL, no iteration, no active set, set after the iteration
 * began). */
int rmk_smooth_set_active_list(rmk_smooth *s, rmk_index *list);

/* Goes on for at most `budget` units (see above; budget 0 does no unit
 * but may finish an iteration whose slots are all done). Returns RMK_OK when the
 * iteration is complete (then *report has its results), RMK_E_BUDGET when
 * the budget ran out first (call again), RMK_E_ARG, or RMK_E_HRANGE /
 * RMK_E_NONFINITE for a bad size (report->index; the iteration stops, the
 * moves made stay). After every return the mesh passes rmk_mesh2_check:
 * the mesh is only written by single-vertex moves that keep every triangle
 * counter-clockwise. report may be NULL. */
int rmk_smooth_step(rmk_smooth *s, size_t budget, rmk_smooth_report *report);

/* Rolls the arena back to its level before begin. Errors: RMK_E_ARG. */
int rmk_smooth_end(rmk_smooth *s, rmk_arena *arena);

/* One whole iteration: begin, step without budget, end. The bytes are
 * back in the arena when it returns. Same statuses. */
int rmk_smooth_iteration(rmk_mesh2 *mesh, rmk_arena *arena, const rmk_smooth_params *prm,
                         rmk_smooth_report *report);

/* Quality-guarded optimisation of one vertex (the polish phase of the
 * driver): with v's fan of triangles (v, b_i, c_i), the candidates are
 * (1) the mean of the "ideal" points, the apex of the equilateral triangle
 * on each opposite edge (b_i, c_i) on v's side, (2) the mean of the
 * neighbours (Laplacian), then (3, 4) the halfway points of both. A
 * RMK_VF_BOUNDARY vertex's candidate is projected onto phi = 0 (needs
 * sdf, else it stays); a fixed or corner vertex never moves. The first
 * candidate (in that order) that keeps every fan triangle exactly
 * counter-clockwise, keeps an interior vertex strictly inside (phi < 0)
 * and raises the fan's min q (or keeps it and raises the fan's sum of q)
 * is taken (the winding counts tested as in the spring guard). *moved (may
 * be NULL) says whether v moved. Work: at most 5 fan walks of deg(v) <=
 * RMK_OPS_MAX_DEGREE triangles (for a boundary vertex up to two more
 * walks of a neighbour's fan each), 4 projections (at most 1 + 5
 * RMK_SMOOTH_PROJECT_STEPS phi calls each) and 4 phi calls.
 * Errors (mesh unchanged): RMK_E_ARG (NULL mesh), RMK_E_INDEX (v out of
 * range or deleted). The mesh stays valid. */
int rmk_smooth_vertex_opt(rmk_mesh2 *mesh, const rmk_sdf *sdf, rmk_index v, bool *moved);

/* A q_skip above every q (q <= 1): no vertex is left alone. */
#define RMK_SMOOTH_OPT_ALWAYS RMK_R(2.0)

/* rmk_smooth_vertex_opt, but a vertex whose fan's min q is already at
 * least q_skip stays without trying a candidate (one fan walk): the
 * driver's polish leaves fans that good alone. rmk_smooth_vertex_opt is
 * this with q_skip = RMK_SMOOTH_OPT_ALWAYS. Same errors. */
int rmk_smooth_vertex_opt_below(rmk_mesh2 *mesh, const rmk_sdf *sdf, rmk_index v, rmk_real q_skip,
                                bool *moved);

/* rmk_smooth_vertex_opt_below with a boundary vertex's candidates
 * projected by Newton steps with grad (phi and its gradient in one call,
 * sdf's ctx; rmk_sdf_grad_fn) instead of central differences: at most
 * RMK_SMOOTH_PROJECT_STEPS grad calls per candidate instead of 1 + 5
 * RMK_SMOOTH_PROJECT_STEPS phi calls (the mover's polish: docs/move.md,
 * round 12). The same stop (|phi| <= the tolerance, or the last step) and
 * the same rules otherwise; grad NULL is rmk_smooth_vertex_opt_below.
 * Same errors. */
int rmk_smooth_vertex_opt_grad(rmk_mesh2 *mesh, const rmk_sdf *sdf, rmk_sdf_grad_fn grad,
                               rmk_index v, rmk_real q_skip, bool *moved);

/* The candidate places rmk_smooth_vertex_opt tries for v, for a caller
 * that judges them by another rule (the driver's mean sweeps): targets
 * writes, in the order they are tried, the mean apex of the equilateral
 * triangles on v's opposite edges, the mean of its neighbours and the
 * points halfway from v to each (false for a fan longer than
 * RMK_OPS_MAX_DEGREE); candidate gives target k as it may be tried (a
 * boundary vertex's projected onto phi = 0 with rmk_project_point, an
 * interior one's only if strictly inside, both finite, in range and not
 * v's own place), or false. Neither checks the fan: the caller's guard
 * does. Read only. */
bool rmk_smooth_opt_targets(const rmk_mesh2 *m, rmk_index v, rmk_real tg[4][2]);
bool rmk_smooth_opt_candidate(const rmk_mesh2 *m, const rmk_sdf *sdf, rmk_index v,
                              const rmk_real tg[4][2], unsigned k, rmk_real c[2]);

#endif /* RMK_SMOOTH_H */
