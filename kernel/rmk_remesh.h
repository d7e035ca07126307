/*
 * rmk_remesh.h - the resumable remeshing driver (DESIGN steps 3-7):
 * density control, flips and spring iterations, interleaved, until the
 * nodes settle, cut into slices of a work budget so that a firmware can
 * spread one remesh over many time slices. docs/remesh.md has the method,
 * the parameters and the measurements.
 *
 * One iteration:
 *   1. density pass (rmk_density_*) density_every iterations after the
 *      last one (the first at iteration 0; RMK_REMESH_DENSITY_SOON after
 *      a pass that changed much, RMK_REMESH_DENSITY_BIG), while the
 *      density phase lasts: it ends at the first pass that changes next to
 *      nothing (RMK_REMESH_DENSITY_QUIET), or after density_until
 *      iterations, whichever comes first (DistMesh-like: first get the
 *      node count right, then let the springs settle without changes);
 *   2. flip sweeps with flip_rule (rmk_mesh2_flip_if), until a sweep
 *      flips nothing or after flip_passes sweeps: over all edges after a
 *      density pass (or with active_tol 0, or when more than a quarter of
 *      the vertices are marked), else over the vertex slots, testing the
 *      edges around each vertex that moved by more than active_tol h since
 *      the last sweep, a topology change touched or a flip of this sweep
 *      involved (see RMK_REMESH_ACTIVE_TOL);
 *   2b. boundary repair sweep over the vertex slots, each boundary
 *      vertex's outgoing boundary edge (with a domain): a triangle with
 *      q < RMK_REMESH_REPAIR_Q on a boundary edge
 *      whose third vertex c is interior (the springs pressed c against the
 *      boundary) is replaced by splitting the edge at m on phi = 0 and
 *      collapsing c into m, so c's place becomes a boundary vertex (what
 *      DistMesh's re-triangulation does); a refused collapse undoes the
 *      split when it can;
 *   (steps 2 and 2b are skipped in an iteration without a density pass
 *   while the moves since the last sweep sum to less than
 *   RMK_REMESH_FLIP_TTOL h; that spring iteration then reuses the scale of
 *   the last one, rmk_smooth_restart_lagged);
 *   2c. once, at the first iteration after the density phase: the
 *   boundary count correction (boundary_fix in rmk_remesh.c, see
 *   RMK_REMESH_BFIX_*), charged 6 nt units;
 *   2d. at the first iteration after the density phase and then every
 *   valence_every iterations: the boundary valence insertion (a boundary
 *   vertex with two triangles where the boundary turns by less than 20
 *   degrees gets a new vertex in the layer inside it; see
 *   RMK_REMESH_VALENCE_EVERY), charged nv units;
 *   3. one spring iteration (rmk_smooth_*), which also measures q; after
 *      the density phase with the active set (rmk_smooth_set_active) when
 *      at most half of the vertices are marked.
 * Stop (report.stop): after an iteration with no density phase left and
 * either the largest wanted interior move below dptol * h, or (from
 * iteration RMK_REMESH_STALL_FROM on, checked every RMK_REMESH_STALL_EVERY)
 * a stalled q (see RMK_REMESH_STALL_GAIN):
 *   RMK_REMESH_CONVERGED  and min q >= q_min_goal, mean q >= q_mean_goal;
 *   RMK_REMESH_SETTLED    but the quality goal is missed (more iterations
 *                         would not move the nodes, so the driver stops);
 *   RMK_REMESH_ITER_CAP   max_iter iterations done without settling.
 *
 * After the stop (report.stop stays RUNNING until all of it is done):
 * polish_rounds rounds of the polish (degree clean-up: interior vertices
 * with three or four triangles, flip-and-relax at boundary vertices with
 * one or two and at interior edges whose flip evens out the degrees; quality
 * flip sweeps; rmk_smooth_vertex_opt moves), then 3 rounds of a compass
 * search at the vertices whose fan is within 0.02 of the mesh's min q,
 * then mean_sweeps sweeps of moves that raise a fan's sum of q without
 * taking a triangle below the min q, then one quality sweep. No step of it
 * lowers the mesh's min q. With polish_rounds = 0 only the quality sweep.
 *
 * Work units (the budget of rmk_remesh_step): a density candidate visit
 * (one split or collapse at most), a half-edge slot in a whole flip sweep
 * (one flip_if), a vertex slot in an active-set flip sweep (a marked
 * vertex: at most RMK_OPS_MAX_DEGREE walks of its fan, 2 flip_if per
 * triangle) or in the repair sweep (at most one split and two
 * collapses), and the units of rmk_smooth_step (one slot of a sweep); in
 * the polish a vertex or triangle slot of a sweep (a clean-up, a flip, a
 * move: at most a few flip-and-relax tries of O(RMK_OPS_MAX_DEGREE) each;
 * the first marks: one quality per triangle slot), plus one unit per fan
 * evaluation of the compass search (at most 1 + 6 x 4 x 8 per vertex).
 * The valence insertion and the boundary count correction are charged
 * when they run (nv and 6 nt units), and so are the counts of marked
 * vertices before an active-set flip sweep and spring iteration and the
 * first marks of the mean sweeps (nv each). The
 * start of a density pass and its change to the collapse phase list the
 * candidates in one go (two sweeps over the half-edges, 2 size calls per
 * edge each); that is charged as 6 nt units when it happens, so a call can
 * overrun its budget by one such charge. Budget 0 does nothing.
 *
 * Memory: RMK_REMESH_BYTES(max_vertices, max_triangles) bytes from the
 * arena: the spring forces and one active-set byte per vertex slot (taken
 * at init, kept until rmk_remesh_end) and
 * room for a density pass (taken at the start of each pass and returned at
 * its end; the polish takes one byte per vertex slot of that room for its
 * dirty marks, docs/remesh.md). init checks that the arena has all of it. Between init and end
 * nothing else may allocate from this arena, and the mesh must not be
 * changed by anything but the driver.
 *
 * Validity: after every return of rmk_remesh_step the mesh passes
 * rmk_mesh2_check (the operators are atomic, a spring move is applied
 * vertex by vertex only when it inverts nothing). On an error the work
 * done before it stays done; the driver then refuses to go on.
 */
#ifndef RMK_REMESH_H
#define RMK_REMESH_H

#include <stddef.h>
#include <stdint.h>
#include <stdbool.h>
#include "rmk_config.h"
#include "rmk_status.h"
#include "rmk_arena.h"
#include "rmk_mesh2.h"
#include "rmk_sdf.h"
#include "rmk_ops.h"
#include "rmk_density.h"
#include "rmk_smooth.h"

#define RMK_REMESH_NO_BUDGET ((size_t)-1)

/* Boundary repair threshold: a triangle on a boundary edge whose third
 * vertex is interior and whose q is below this is repaired (see step 2b). */
#define RMK_REMESH_REPAIR_Q RMK_R(0.3)

/* The driver's default collapse threshold (rmk_density beta): 0.65
 * rather than the density module's 0.5, which left graded meshes at mean
 * l/h 0.86-0.89 (too many nodes); see docs/remesh.md. */
#define RMK_REMESH_BETA RMK_R(0.65)

/* Flip / repair sweeps are skipped in an iteration without a density pass
 * while the vertices have moved less than this (relative to h, summed over
 * the iterations since the last sweep: the largest interior plus the
 * largest boundary move of each) - DistMesh's ttol retriangulation rule. */
#define RMK_REMESH_FLIP_TTOL RMK_R(0.1)

/* Stall stop: with no density phase left, every RMK_REMESH_STALL_EVERY
 * iterations the mean q is compared with its value that many iterations
 * before; a gain below RMK_REMESH_STALL_GAIN stops the driver as settled
 * (large meshes relax by diffusion: the largest move falls below dptol
 * only after O(sqrt nv) or more iterations while q no longer changes).
 * The min q is not compared any more: during the springs it jumps with
 * single triangles (a valence insertion, a flip; on the disc of 72k
 * triangles 0.33 -> 0.53 from iteration 30 to 40, which ran it 10
 * iterations longer), and the polish, not the springs, sets the final min
 * q (docs/remesh.md, "Round 4"). */
#ifndef RMK_REMESH_STALL_EVERY
#define RMK_REMESH_STALL_EVERY 10u
#endif

/* Boundary count correction (rmk_remesh.c boundary_fix): runs when the
 * boundary has more than EXCESS times the vertices the interior spacing
 * wants; skips a vertex next to an edge longer than LONG rho h. */
#define RMK_REMESH_BFIX_EXCESS RMK_R(1.05)
#define RMK_REMESH_BFIX_LONG RMK_R(1.3)
/* Stall thresholds (docs/remesh.md, "Round 3"): a mean gain below 1e-3
 * per 10 iterations, checked from iteration 40 (the density phase's
 * default end) on. 1e-4 from 100 on ran the 93k-triangle remesh to the
 * cap of 200 for a mean q gain of 0.003; starting at 20 or 30 stopped the
 * unit square (corners fixed) at min q 0.69-0.72 instead of 0.825; a gain
 * of 2e-3 cost square_sources its mean q bar. */
#ifndef RMK_REMESH_STALL_GAIN
#define RMK_REMESH_STALL_GAIN RMK_R(1e-3)
#endif
/* ... or below RMK_REMESH_STALL_REL of what is left to 1 (1 - mean q):
 * a graded mesh far from its final mean (the 93k-triangle band, mean
 * 0.935 at iteration 40) gains 1e-3 per 10 iterations for 80 more
 * iterations that the polish makes up for (docs/remesh.md, "Round 5"). */
#ifndef RMK_REMESH_STALL_REL
#define RMK_REMESH_STALL_REL RMK_R(0.05)
#endif
#ifndef RMK_REMESH_STALL_FROM
#define RMK_REMESH_STALL_FROM 40u
#endif
/* A density pass that splits and collapses at most one edge per
 * RMK_REMESH_DENSITY_QUIET vertex slots ends the density phase as one
 * that found nothing would (0: only a pass that found nothing). The
 * 93k-triangle band's passes at iterations 0 - 20 made 37708, 16360,
 * 8044, 1016, 26 and 14 changes (47k slots): the last two passes and
 * the four spring iterations between them changed the result by less
 * than 0.001 in min and mean q (docs/remesh.md, "Round 8"). */
#ifndef RMK_REMESH_DENSITY_QUIET
#define RMK_REMESH_DENSITY_QUIET 512u
#endif
/* A density pass that splits and collapses more than one edge per
 * RMK_REMESH_DENSITY_BIG vertex slots is followed by the next one after
 * RMK_REMESH_DENSITY_SOON iterations instead of density_every: a pass
 * halves or doubles an edge at most once, so such a mesh is still far
 * from its sizes, and one spring iteration in between spreads the new
 * vertices enough for the next pass. A quiet pass (above) that came that
 * soon does not end the density phase: the springs had no time to show
 * what is still too long or short (a band twice as wide ended its phase
 * so and kept mean l/h 1.12). The band's first two passes are big; no
 * pass of the six CASES.md cases at scale 1 (graded start lattices) or of
 * the uniform discs is (docs/remesh.md, "Round 8"). */
#ifndef RMK_REMESH_DENSITY_BIG
#define RMK_REMESH_DENSITY_BIG 4u
#endif
#ifndef RMK_REMESH_DENSITY_SOON
#define RMK_REMESH_DENSITY_SOON 1u
#endif
/* Early stall test: a density phase with a big pass
 * (RMK_REMESH_DENSITY_BIG: the mesh was far from its sizes, as the band
 * and tests/test_remesh.c's 10x jump are) takes the mean q of the first
 * iteration after the boundary count correction as a reference and runs
 * the stall test (same gain) every STALL_EARLY_GAP iterations from then
 * on, before STALL_FROM: such a mesh gets its quality from the polish
 * (docs/remesh.md, "Rounds 6 and 8"; until round 8 the test was taken
 * once, after a density phase that ended at iteration 20 or later). Other
 * meshes (the six CASES.md cases at scales 0.9 - 1.1, the uniform discs)
 * are not affected. */
#ifndef RMK_REMESH_STALL_EARLY_GAP
#define RMK_REMESH_STALL_EARLY_GAP 2u
#endif

/* Default polish rounds (rmk_remesh_params.polish_rounds): on the
 * 93k-triangle band the min q stopped rising after round 4 of 8 while
 * every round cost the same (the moves go on everywhere); 2 rounds and 3
 * mean sweeps keep the six CASES.md cases above their bars, also at the
 * scales 0.9 - 1.1 as often as 8 and 6 did (docs/remesh.md, "Round 6").
 * The rounds after the first work only near the worst triangles (within
 * RMK_REMESH_LOW_BAND of the min q after the first, rmk_remesh.c):
 * they are there for the min q ("Round 8"). */
#ifndef RMK_REMESH_POLISH_ROUNDS
#define RMK_REMESH_POLISH_ROUNDS 2u
#endif

/* Default mean sweeps after the polish rounds (rmk_remesh_params.mean_sweeps):
 * moves that raise the sum of q over a vertex's fan while no triangle of
 * it drops below the mesh's min q. docs/remesh.md, "Round 4". */
#ifndef RMK_REMESH_MEAN_SWEEPS
#define RMK_REMESH_MEAN_SWEEPS 3u
#endif

/* Boundary valence insertion (rmk_remesh_params.valence_every, default
 * RMK_REMESH_VALENCE_EVERY iterations): a boundary vertex (not fixed, not a
 * corner) with two triangles whose interior neighbour is not on the
 * boundary and whose interior angle exceeds 160 degrees (the boundary turns
 * there by less than 20 degrees; RMK_REMESH_VALENCE_COS2 = cos^2 20 deg;
 * three triangles of 53 degrees or more fit, two have 80-90 degree angles
 * at it, q <= 0.89) gets a vertex at the midpoint of the longer of its two
 * interior link edges: the layer of vertices inside the boundary had one
 * too few there. docs/remesh.md, "Round 4". */
#ifndef RMK_REMESH_VALENCE_EVERY
#define RMK_REMESH_VALENCE_EVERY 5u
#endif
#define RMK_REMESH_VALENCE_COS2 RMK_R(0.8830222215594891) /* cos^2(20 deg) */

/* Active set (rmk_remesh_params.active_tol, default RMK_REMESH_ACTIVE_TOL):
 * after the density phase a spring iteration moves only the vertices that
 * moved by more than active_tol h in the last one, their neighbours and
 * the vertices whose fans a topology change touched (rmk_smooth_set_active),
 * and a flip sweep tests only the edges whose quad has a vertex that moved
 * by more than active_tol h since the last sweep or was part of a flip in
 * it (the spokes and link edges of those vertices). 5e-3: 1e-3 left the
 * 93k-triangle band as slow as before (a graded mesh moves everywhere by
 * more), 1e-2 cost the six CASES.md cases at other scales some mean q
 * (vertices that creep stop early); docs/remesh.md, "Round 5". 0 = off:
 * every vertex and every edge, as before. */
#ifndef RMK_REMESH_ACTIVE_TOL
#define RMK_REMESH_ACTIVE_TOL RMK_R(5e-3)
#endif

/* Bytes the driver needs from the arena (see above). f16: 8 B per vertex
 * slot (forces) + 1 B per vertex slot (active set) + 1 B per vertex slot
 * + 4 B per triangle slot (density). */
#define RMK_REMESH_BYTES(max_v, max_t) \
    (RMK_SMOOTH_BYTES(max_v) + RMK_ARENA_ARRAY_BYTES((size_t)(max_v), 1u) + \
     RMK_DENSITY_BYTES((max_v), (max_t)))

typedef enum rmk_remesh_stop {
    RMK_REMESH_RUNNING = 0,
    RMK_REMESH_CONVERGED = 1,
    RMK_REMESH_SETTLED = 2,
    RMK_REMESH_ITER_CAP = 3
} rmk_remesh_stop;

typedef struct rmk_remesh_params {
    const rmk_sdf *sdf;       /* the domain (NULL: no projection, boundary vertices
                                 move freely; not recommended) */
    rmk_density_size size;    /* fn == NULL: the vertex sizes mesh->h */
    size_t max_iter;          /* iteration cap, >= 1; default 200 */
    rmk_real dptol;           /* settled when max interior move < dptol h; 1e-3 */
    unsigned density_every;   /* a density pass k iterations after the last one
                                 (RMK_REMESH_DENSITY_SOON after a big one), >= 1; 4 */
    size_t density_until;     /* no density pass from this iteration on; 40 */
    rmk_real alpha, beta;     /* density thresholds (rmk_density_options); 1.5, 0.65 */
    unsigned flip_passes;     /* flip sweeps per iteration, cap; 8 */
    rmk_flip_rule flip_rule;  /* RMK_FLIP_DELAUNAY */
    rmk_real flip_margin;     /* for RMK_FLIP_QUALITY; 0.01 */
    rmk_real q_min_goal;      /* 0 = no goal */
    rmk_real q_mean_goal;     /* 0 = no goal */
    rmk_real fscale, dt;      /* springs: 1.2, 0.2 */
    unsigned halvings;        /* rmk_smooth_params.halvings: 4 */
    unsigned polish_rounds;   /* polish after the stop: rounds of (degree clean-up and
                                 flip-and-relax at boundary vertices with one or two
                                 triangles and interior vertices with four, quality
                                 flips, quality-guarded vertex moves); 8 */
    unsigned mean_sweeps;     /* after the polish rounds: sweeps of moves that raise
                                 the fan's sum of q above the min q floor; 6 (0 = none) */
    unsigned valence_every;   /* boundary valence insertion after the density phase,
                                 every so many iterations (0 = never); 5 */
    rmk_real active_tol;      /* active set after the density phase (springs and flip
                                 sweeps), the move that counts, relative to h;
                                 RMK_REMESH_ACTIVE_TOL (0 = off: whole sweeps) */
} rmk_remesh_params;

typedef struct rmk_remesh_report {
    rmk_remesh_stop stop;     /* RUNNING until the polish and the final q sweep are done */
    size_t iterations;        /* spring iterations completed */
    size_t density_passes;
    size_t splits, collapses, flips;
    size_t held, shortened;   /* spring moves refused / halved, summed */
    size_t units;             /* work units spent since init */
    bool capacity_full;       /* a density pass found the mesh full */
    rmk_real max_move;        /* of the last spring iteration (relative to h) */
    rmk_real min_q, mean_q;   /* after the last spring iteration */
    size_t index;             /* a bad size: where (see rmk_density / rmk_smooth) */
    size_t repairs;           /* interior vertices moved onto the boundary (split +
                                 collapse, counted in splits and collapses too) and
                                 flat boundary ears removed (a collapse) */
    size_t polish_moves;      /* vertices moved by the polish (the mean sweeps included) */
    size_t inserted;          /* boundary valence insertions (counted in splits too) */
} rmk_remesh_report;

/* The driver's state; fields private. */
typedef struct rmk_remesh {
    rmk_mesh2 *mesh;
    rmk_arena *arena;
    rmk_remesh_params prm;
    rmk_density_options dopt;
    rmk_density dens;
    rmk_smooth smooth;
    int stage;
    int error;
    bool density_on;
    bool dens_active;
    bool flip_full;           /* the next flip sweep tests every edge (after a density pass) */
    bool act_all_next;        /* the next spring iteration moves every vertex (a stop test) */
    size_t flip_cursor;
    unsigned flip_pass;
    size_t flips_in_pass;
    unsigned polish_round;
    uint8_t *dirty;           /* polish: [max_vertices] marks, or NULL (rmk_remesh.c) */
    uint8_t *act;             /* [max_vertices] active-set bytes (rmk_remesh.c), taken at init */
    size_t dirty_mark;        /* the arena's level before them */
    rmk_real moved_acc;       /* moves since the last flip sweep (RMK_REMESH_FLIP_TTOL) */
    rmk_real stall_q;         /* mean q at the last stall check (< 0: none yet) */
    size_t density_next;      /* the iteration of the next density pass */
    bool density_soon;        /* it comes RMK_REMESH_DENSITY_SOON after a big one */
    bool density_big;         /* a pass of this density phase was big (RMK_REMESH_DENSITY_BIG) */
    bool bfix_done;           /* the boundary count correction has run */
    bool dens_ended;          /* a density phase with a big pass has ended: the early
                                 stall test's reference follows (RMK_REMESH_STALL_EARLY_GAP) */
    rmk_real early_q;         /* mean q of that reference */
    size_t early_at;          /* the iteration of the early stall test (0: none) */
    size_t valence_next;      /* iteration of the next valence insertion (0: not yet) */
    rmk_remesh_stop stop_why; /* the stop, published in report.stop after the polish */
    rmk_real sum_q;
    rmk_real floor_q;         /* the mean sweeps' floor: min q when they start */
    rmk_real low_q;           /* min q after the first polish round (ST_PLOW) */
    bool low_marking;         /* ST_PLOW: the marking sweep (else the min sweep) */
    unsigned worst_round;     /* compass-search rounds done */
    size_t nq;
    rmk_remesh_report report;
} rmk_remesh;

/* The defaults above for domain sdf and vertex sizes. Errors: RMK_E_ARG. */
int rmk_remesh_defaults(rmk_remesh_params *prm, const rmk_sdf *sdf);

/* Checks the parameters and the mesh (rmk_mesh2_check, and with vertex
 * sizes every live h finite and > 0), takes the spring buffer and checks
 * that RMK_REMESH_BYTES(mesh->max_vertices, mesh->max_triangles) fit.
 * Errors (nothing taken): RMK_E_ARG, RMK_E_INVALID (mesh check fails),
 * RMK_E_NONFINITE / RMK_E_HRANGE (a vertex size), RMK_E_NOMEM. */
int rmk_remesh_init(rmk_remesh *r, rmk_mesh2 *mesh, rmk_arena *arena,
                    const rmk_remesh_params *prm);

/* Works for at most `budget` units (plus one listing charge, see above).
 * Returns RMK_OK when the remesh has stopped (report->stop says why; more
 * calls return RMK_OK at once), RMK_E_BUDGET when the budget ran out
 * first, RMK_E_ARG, or an error of density control / the springs (a bad
 * size: RMK_E_NONFINITE, RMK_E_HRANGE; RMK_E_NOMEM), after which every
 * call returns the same error. The mesh is valid after every return.
 * report may be NULL. */
int rmk_remesh_step(rmk_remesh *r, size_t budget, rmk_remesh_report *report);

/* Returns the driver's bytes to the arena (also in the middle of a pass:
 * the mesh stays as valid as it is). Errors: RMK_E_ARG. */
int rmk_remesh_end(rmk_remesh *r);

/* init, step without budget, end. Same statuses. */
int rmk_remesh_run(rmk_mesh2 *mesh, rmk_arena *arena, const rmk_remesh_params *prm,
                   rmk_remesh_report *report);

const char *rmk_remesh_stop_str(rmk_remesh_stop stop);

#endif /* RMK_REMESH_H */
