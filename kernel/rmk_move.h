/*
 * rmk_move.h - moving meshes under a deadline: one call per control period
 * keeps a mesh of a moving domain valid and good, in bounded work.
 *
 * The geometry is the caller's: an rmk_sdf whose parameters the caller
 * changes between calls (an rmk_geom description whose nodes it edits, or
 * a callback reading a time in its context). Corners that move with the
 * geometry (the ends of a piston face) are placed by an optional corner
 * function (rmk_corner_fn; rmk_geom_corner_fn finds the nearest corner of
 * an rmk_geom). The mesh's previous state is the start of the next period.
 *
 * The work of a period is one cycle of stages; a call goes on with the
 * cycle from where the last call stopped and returns when the cycle is
 * complete (RMK_OK) or when the budget or the deadline would be passed
 * (RMK_E_BUDGET; the next call goes on from there, so a budget below one
 * cycle spreads the cycle over several calls and the mesh follows late
 * but stays valid). Under a deadline a call that completes a cycle begun
 * in an earlier call starts the next one at once, in the same call, and
 * so returns RMK_E_BUDGET when the deadline cuts that one (the period's
 * time left is not idle while the mesh lags; report.cycles counts the
 * cycles completed). The stages:
 *   1. save: the positions at the start of the cycle;
 *   then up to max_substeps sub-steps, each:
 *   2. corners: every RMK_VF_CORNER vertex is moved towards the place the
 *      corner function gives for it, by at most max_step h per sub-step,
 *      only if its fan stays counter-clockwise and winds once (else the
 *      move is halved up to `halvings` times, else it waits); the
 *      function is asked from where that corner's place was last found
 *      (at init: the vertex), so a corner that lags by more than
 *      corner_radius h still follows its own place;
 *   3. (first sub-step only, carry > 0 only) carry: each interior vertex
 *      gets carry times the mean motion of its neighbours in the last
 *      cycle (the boundary vertices' motion is what the geometry did to
 *      them), Gauss-Seidel in slot order, as a drift the first spring
 *      iteration adds to its candidate (rmk_smooth_set_drift: one guard
 *      for the carry and the springs); a boundary vertex slides along the
 *      boundary by its boundary neighbours' slide, guarded. The boundary's
 *      motion so spreads into the mesh, towards its harmonic extension.
 *      Off by default (carry 0; docs/move.md has the measurements); then
 *      the save and motion stages are skipped too;
 *   4. (first sub-step only) sweep: the triangle slots, continuing where
 *      the last sweep stopped (a rolling cursor): an edge longer than
 *      alpha h is split (then the edges opposite the new vertex get their
 *      Delaunay flips, at most RMK_MOVE_LEGALIZE, and the vertex a better
 *      place, rmk_smooth_vertex_opt), one shorter than beta h collapsed
 *      unless that makes an edge longer than alpha h (local density
 *      control where the motion stretched or squeezed the mesh); the edges
 *      of a triangle with q < flip_q are flipped when the Delaunay rule
 *      wants it, and when none is and q < polish_q its corners are moved to
 *      better places (rmk_smooth_vertex_opt_grad with prm.grad); at most max_ops splits and
 *      collapses, at most max_ops flips and at most max_ops moves per
 *      cycle; with sweep_slots the sweep visits only that many slots per
 *      cycle (the rolling cursor goes on from there next time); a
 *      triangle that wants an operation (a split, collapse, fill, or the
 *      flip or polish of a poor one) that the call's units left cannot pay
 *      ends the call there, and the next call begins with it (a call that
 *      began at it goes on without the operation): under a budget the calls
 *      end at the same places cycle after cycle at rest, so a triangle
 *      passed over once was passed over for good;
 *   5. spring_iters spring iterations (rmk_smooth): push-only springs,
 *      forward Euler, boundary vertices projected onto the moved phi = 0
 *      (Newton with forward differences, or one call of prm.grad per
 *      step), the per-vertex guard that never inverts a triangle. The
 *      scale of the springs comes from the previous iteration's force
 *      sweep (rmk_smooth_restart_lagged; the sweep's splits and collapses
 *      in between change it a little), and only interior vertices next to
 *      the boundary are tested against phi (RMK_SMOOTH_INSIDE_NEAR).
 *   Active set (active_tol > 0, the default 0.05, docs/move.md round
 *   14): after the first, whole cycle, each spring iteration moves only
 *   the vertices that moved by more than active_tol h in the last one,
 *   their neighbours, every
 *   boundary vertex off the moved phi = 0 by more than active_tol h (one
 *   phi call per boundary vertex: where the geometry did not move, the
 *   boundary rests like the interior and lies within active_tol h of
 *   phi = 0; none for a resting one outside the caller's moving box,
 *   rmk_mover_set_moving_box), the vertices the mover changed (corners, splits,
 *   collapses, flips, polish) and a rolling slice of the vertex slots
 *   (slot mod active_full = cycle mod active_full), rmk_smooth_set_active;
 *   the sweep tests only the triangles with such a vertex and the same
 *   slice of triangle slots (it still measures every triangle's q); so
 *   every vertex and triangle is seen at least every active_full cycles.
 *   The springs' scale stays that of the first cycle. One pass over the
 *   vertex slots before each iteration (the boundary marks) and one
 *   before the sweep (which vertices changed) are the cost. The first
 *   cycle after init, the whole one, costs about 1.8 later periods on the
 *   demos: a firmware runs one period before its control loop starts,
 *   with the geometry at its start (the demos' rmk_demo_move_warm_up), so
 *   that no control period pays for it.
 *   A new sub-step follows while the motion is not caught up: a corner is
 *   still away from its place, or the last spring iteration moved a
 *   boundary vertex by more than max_step / 2 h (the geometry still
 *   moves fast). So a large motion is split into sub-steps of at most
 *   max_step h for the corners, each followed by spring iterations that
 *   make room; the guard halves what would still invert.
 *   Starved cycles (a budget below one cycle): a cycle that began in an
 *   earlier period takes no further sub-step (the geometry has moved on
 *   meanwhile, and the sweep's collapses would only come later), and a
 *   cycle that starts k periods after the one before moves its corners
 *   and boundary vertices up to min(k, RMK_MOVE_SPAN_MAX) max_step h in
 *   its first sub-step: the geometry moved k periods' worth. Without a
 *   budget every cycle is one period and neither rule acts.
 *   6. motion: the motion of each boundary vertex over the cycle, for the
 *      next cycle's carry.
 *   Mend (mend_q > 0, the default 0.3): while the mesh lags (a cycle
 *   spread over periods, or a call cut, within RMK_MOVE_LAG_CYCLES
 *   cycles), a boundary vertex's spring move that leaves a triangle of
 *   its fan below mend_q and lower than before (the tip of a turning
 *   part running into an interior vertex), and a projected boundary
 *   split whose new vertex's fan has a triangle below mend_q (the
 *   projection landing next to the vertex across), note that triangle
 *   (at most RMK_MOVE_MEND_MAX at a time). The call visits the noted
 *   triangles as the sweep visits a poor one, without waiting for the
 *   sweep, which may be periods away when the cycles are spread or the
 *   call was cut: after each stretch of the springs (and
 *   at the start of the next call if it could not pay them) the flip and
 *   polish, between spring iterations and in the sweep the density
 *   control too. A polished vertex moves no more in the spring iteration
 *   under way (its force is of its old place). Each visit is charged
 *   RMK_MOVE_OP_UNITS and counted with the sweep's vertex moves (max_ops
 *   per cycle), so the work bound below is unchanged; report.mends
 *   counts the visits. While the cycles keep up with the periods nothing
 *   is noted: the results are those of mend_q 0.
 *
 * Crossing guard (crossing_guard, on by default): rmk_mesh2_check's
 * invariants are local, and a mesh far behind its geometry can pass them
 * while its boundary crosses itself (docs/move.md). So every change the
 * mover makes to a boundary edge is refused, exactly as the other guards
 * refuse (the mesh stays as it was; a move is halved and tried again), when
 * a new boundary edge would meet a boundary edge it shares no vertex with:
 * a boundary vertex's spring move (rmk_smooth_params.boundary_ok), a
 * corner move, a carry slide, a polish move (rmk_smooth_vertex_opt, undone
 * when refused), a boundary split (a projected one when the rhombus that
 * holds every place the projection may give is clear, else one at the
 * midpoint when its two halves are, else none) and the collapse of a
 * boundary vertex. The test is exact (rmk_orient2d) against the edges a
 * bucket grid over the boundary edges names (rmk_bgrid.h, kept up to date
 * by every accepted change; most moves are let through by the grid's
 * zones with no search at all); report.crossings_refused counts the
 * refusals. The grid is built at init and rebuilt at the start of a cycle
 * when its long list has grown or the caller changed the mesh between
 * calls (the slot counts or free lists differ from the last return; until
 * that rebuild every boundary change is refused). Without a budget the
 * demos' meshes are the same bits as without the guard (it refuses
 * nothing there).
 * While the mesh lags far (after a cycle spread over more than
 * RMK_MOVE_NOTCH_SPAN periods, and RMK_MOVE_LAG_CYCLES cycles after) two
 * more repairs run, for a boundary
 * that the lagging geometry folded: the guard also refuses a boundary
 * vertex's move that makes the angle between two boundary edges at it or
 * at a neighbour smaller than acos RMK_MOVE_FOLD_COS (5 degrees) and
 * smaller than it was (chains lying on each other do not cross exactly,
 * their coordinates differ by rounding), and the sweep fills a notch of
 * the outside (the boundary turning back by less than 15 degrees around a
 * wedge whose centroid is inside the domain: a slit the mesh does not
 * cover) with rmk_mesh2_fill_notch, its new short boundary edge then
 * collapsed by the density control: so a slit is zipped shut from its
 * tip; report.notches counts them.
 *
 * Work units: a vertex slot in save, carry (one fan walk; a boundary
 * vertex at most halvings + 1 guarded tries) and motion; a corner (one corner function
 * call, at most halvings + 1 guarded tries); a triangle slot of the sweep
 * (three edges, at most 3 size evaluations, 3 flip tests, and while the
 * mesh lags 3 notch tests: a dot product, an orientation and one phi
 * call each; a fill is an operation and shares max_ops with the splits
 * and collapses); a vertex
 * slot of the boundary marks and of the sweep's preparation (active set:
 * one byte each); each split,
 * collapse, flip or vertex move of the sweep RMK_MOVE_OP_UNITS more; a
 * vertex slot or cell of a rebuild of the crossing guard's grid (at most
 * 4 nv per cycle: rmk_bgrid.h); and the units of rmk_smooth_step. A
 * crossing test is part of the unit of the operation it guards: it reads
 * at most RMK_BGRID_VISIT cells and edges (beyond that it refuses).
 * Worst case of one call, with nc corners, nv vertex slots and nt
 * triangle slots (after the call: slot counts only grow):
 *   units <= budget, and
 *   units <= RMK_MOVE_MAX_UNITS = 8 nv + 2 nt + 3 RMK_MOVE_OP_UNITS max_ops
 *                                 + S (nc + I W(nv, nt))
 * with S = max_substeps, I = spring_iters and W = 4 nv + 7 nt the units
 * of one spring iteration (rmk_smooth.h: at most 2 nv + 7 nt, or 3 nv +
 * nt with an active set) and its boundary marks (nv), and 4 nv of them
 * the grid's rebuild: a call never does more than the rest of one cycle
 * (under a deadline, the cycle it starts after that gets what is left of
 * this bound, so the bound holds for the call), and never starts a unit
 * it cannot pay for
 * (rmk_mover_max_units computes the bound; tests/test_move.c checks both
 * on every call).
 *
 * Deadline: with prm.deadline != 0 the call reads rmk_port_cycles() at its
 * start and then after each stretch of units it allowed itself: as many
 * units as fit the cycles left at RMK_MOVE_RATE_MARGIN times the most
 * cycles per unit this mover has measured between two reads
 * (m->unit_cycles, at least 1), at most RMK_MOVE_CHUNK. A stretch stays
 * within one stage of the cycle, and once a stage has a rate (the most
 * cycles per unit of its stretches of RMK_MOVE_RATE_UNITS units or more,
 * m->stage_cycles) its stretch is planned at that rate for all units but
 * one, plus the stage's burst (the most cycles any of its stretches took
 * beyond its rate, m->stage_burst), plus the one unit at m->unit_cycles:
 * a sweep slot costs a fraction of a boundary vertex's spring move, and
 * planning every unit at the dearest read the clock ~380 times a period
 * (docs/move.md, rounds 14 and 15).
 * An operation of
 * the sweep (RMK_MOVE_OP_UNITS units) reads the clock before it and is
 * timed alone: it starts only if the cycles left exceed the most one has
 * taken (m->op_cycles; before the first, its units at the planned rate).
 * A unit or an operation that does not fit is not started
 * (report.deadline_out; an operation waits for the next call, as under a
 * budget). So a call passes the deadline only when it meets a stretch
 * that takes more than RMK_MOVE_RATE_MARGIN times what its stage's rate
 * and burst and the dearest unit measured so far say, or an operation
 * costlier than any this mover measured before; the first
 * stretch of its first call, before any measurement, is RMK_MOVE_CHUNK
 * units. The two costs only grow; a caller may preset them (from an
 * earlier run, or from a warm-up under a deadline of UINT32_MAX, which
 * never cuts and gives the mesh of no deadline). The result depends on
 * the machine's speed: for results that are the same on every target use
 * the work budget alone (deadline 0). A firmware runs the warm-up without
 * a deadline, or under UINT32_MAX, and sets its own after
 * (rmk_mover_set_deadline).
 *
 * Validity: after every return the mesh passes rmk_mesh2_check (every
 * change is an atomic operator or a guarded single-vertex move). The
 * vertex count stays within the mesh's capacity: a split that finds no
 * slot is refused and counted (report.capacity_full).
 *
 * Memory: RMK_MOVE_BYTES(mesh->max_vertices, mesh->max_triangles) from
 * the arena at init, kept until rmk_mover_end: the spring forces, the
 * corner list with each corner's last found place (counted for every
 * vertex slot, as any vertex may be a corner; taken for the corners
 * only), the motion of the last cycle, the positions at the cycle's
 * start, the active-set byte and the spring iteration's list of its ON
 * slots (f16: 6 reals, two indices and one byte per vertex slot, 29
 * bytes; d32: 57 bytes), one real and one byte per
 * triangle slot (the sweep's q of each triangle, which the next sweep
 * takes again where no corner moved and the quality stage where the sweep
 * changed nothing, and the byte that says the sweep changed it), and the
 * crossing guard's grid,
 * RMK_BGRID_BYTES(max_v): 6 indices and one real per vertex slot (f16 16
 * bytes, d32 32), allocated with the guard off too.
 */
#ifndef RMK_MOVE_H
#define RMK_MOVE_H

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
#include "rmk_bgrid.h"

#define RMK_MOVE_NO_BUDGET ((size_t)-1)
/* Units charged for each split, collapse or flip of the sweep. */
#define RMK_MOVE_OP_UNITS 8u
/* Flips after a split at most (rmk_move.c legalize); charged in the
 * split's RMK_MOVE_OP_UNITS. */
#define RMK_MOVE_LEGALIZE 4u
/* A boundary edge is split at its midpoint projected onto phi = 0 when
 * both ends are within this many h of phi = 0, else at the midpoint. */
#define RMK_MOVE_SPLIT_LAG RMK_R(0.05)
/* A cycle that took k periods (a budget below one cycle) lets its first
 * sub-step move the corners and the boundary min(k, this) times max_step
 * h: the geometry moved k periods' worth meanwhile. */
/* The crossing guard also refuses a boundary change that folds the
 * boundary back on itself: two boundary edges at an angle below acos of
 * this (5 degrees) that was not as small before. */
#ifndef RMK_MOVE_FOLD_COS
#define RMK_MOVE_FOLD_COS RMK_R(0.9961946980917455)
#endif
/* A boundary vertex where the boundary turns back outwards by less than
 * acos of this (15 degrees) around a notch whose centroid is inside the
 * domain gets the notch filled (rmk_move.c try_fill). */
#ifndef RMK_MOVE_NOTCH_COS
#define RMK_MOVE_NOTCH_COS RMK_R(0.9659258262890683)
#endif
/* The squeeze hold (prm.squeeze_q): only while a cycle spans at most this
 * many periods (a mesh that lags further follows its boundary first). */
#ifndef RMK_MOVE_SQUEEZE_SPAN
#define RMK_MOVE_SQUEEZE_SPAN 6u
#endif
/* The mend (prm.mend_q): the triangles noted and not yet visited, at
 * most (a note past it is dropped; the sweep still visits the triangle). */
#ifndef RMK_MOVE_MEND_MAX
#define RMK_MOVE_MEND_MAX 4u
#endif
#if RMK_MOVE_MEND_MAX < 1 || RMK_MOVE_MEND_MAX > 64
#error "RMK_MOVE_MEND_MAX must be 1 .. 64 (the mover's list of noted triangles)"
#endif
/* The mend runs while the cycles are spread over several periods (a
 * budget or a deadline below one cycle), from any call the budget or the
 * deadline cut, and for this many cycles after;
 * the fold test of the crossing guard and the notch fill the same, but
 * only after a cycle spread over more than RMK_MOVE_NOTCH_SPAN periods: a
 * mesh whose cycles keep up with the periods was not seen to fold its
 * boundary (docs/move.md, round 7), and the tests cost about 10% of a
 * period on cortex-m4f. */
#ifndef RMK_MOVE_LAG_CYCLES
#define RMK_MOVE_LAG_CYCLES 8u
#endif
/* A cycle over two periods (a deadline a little below one cycle, the
 * demos' state under 1 ms on cortex-m4f) moves the boundary by twice
 * max_step; the fold test and the notch fill are left off there: without
 * them such a period does 12% (ellipse) to 23% (piston) more units, and
 * the deadline scans found the quality no worse (docs/move.md, round
 * 15). */
#ifndef RMK_MOVE_NOTCH_SPAN
#define RMK_MOVE_NOTCH_SPAN 2u
#endif
#ifndef RMK_MOVE_SPAN_MAX
#define RMK_MOVE_SPAN_MAX 8u
#endif
/* A boundary edge longer than 2 beta h whose midpoint is farther than
 * this many edge lengths from phi = 0 is split too (a chord that cuts a
 * bend of the boundary the size field does not resolve). */
#define RMK_MOVE_CHORD RMK_R(0.06)
/* The sweep's collapse is refused when it leaves a triangle below this
 * q that is also below the worst of the removed vertex's fan now. */
#define RMK_MOVE_COLLAPSE_Q RMK_R(0.5)
/* Deadline: the most units between two reads of the cycle counter. */
#define RMK_MOVE_CHUNK 64u
/* Deadline: a stretch is planned at this many times the most cycles per
 * unit measured so far (a stretch's rate is its mean: one costlier unit
 * in it is not seen alone). */
#define RMK_MOVE_RATE_MARGIN 2u
/* Deadline: a stage's rate (stage_cycles) is measured over its stretches
 * of at least this many units; a shorter one (a run of boundary vertices,
 * the end of a period) adds to its burst (stage_burst) instead. */
#define RMK_MOVE_RATE_UNITS 16u
/* The stages of a cycle (the table above), for the deadline's costs per
 * stage. */
#define RMK_MOVE_STAGES 13u
/* The triangle slots a sweep may change after it counted their q and
 * still leave to the quality stage's short path (ST_QFIX, rmk_move.c):
 * more, and that stage walks every slot as before. A period's operations
 * change a few fans (max_ops 8 each of splits, collapses, flips and
 * polishes, each a fan of ~6 triangles, most of them not yet counted). */
#ifndef RMK_MOVE_QFIX_MAX
#define RMK_MOVE_QFIX_MAX 96u
#endif
/* The sweep keeps its lowest counted q (at least 1): when an operation
 * takes the lowest out of the sums, the next lowest is known, and the
 * quality stage's short path still gives the exact min q. */
#ifndef RMK_MOVE_QLOW
#define RMK_MOVE_QLOW 4u
#endif
#if RMK_MOVE_QLOW < 1
#error "RMK_MOVE_QLOW must be at least 1"
#endif
/* Largest max_substeps and spring_iters. */
#define RMK_MOVE_MAX_SUBSTEPS 64u
#define RMK_MOVE_MAX_ITERS 64u

/* Where the corner whose place was last at p has to be now: *found =
 * true and out = the corner's place within `radius` of p, or *found =
 * false (the corner stays). Must be pure and bounded. Return RMK_OK, or an error status
 * (the call then stops with it). */
typedef int (*rmk_corner_fn)(const rmk_real p[2], rmk_real radius, rmk_real out[2], bool *found,
                             void *ctx);

typedef struct rmk_mover_params {
    const rmk_sdf *sdf;        /* the domain now; required (read at every call) */
    rmk_sdf_grad_fn grad;      /* phi with its gradient for sdf (same ctx), or NULL:
                                  the projections (the springs' and the polish's,
                                  rmk_smooth_vertex_opt_grad) take differences of phi */
    rmk_density_size size;     /* the wanted size (fn NULL: the vertex sizes mesh->h) */
    rmk_corner_fn corner;      /* NULL: corners stay where they are */
    void *corner_ctx;
    rmk_real corner_radius;    /* search radius of the corner function, in h; 4 */
    rmk_real carry;            /* motion an interior vertex takes from its neighbours'
                                  mean motion of the last period, 0 .. 1; 0 */
    unsigned max_substeps;     /* 1 .. RMK_MOVE_MAX_SUBSTEPS; 4 */
    unsigned spring_iters;     /* per sub-step, 1 .. RMK_MOVE_MAX_ITERS; 1 */
    rmk_real max_step;         /* largest corner move per sub-step, in h, > 0; 0.25 */
    rmk_real alpha, beta;      /* split above alpha h, collapse below beta h; 1.5, 0.6 */
    rmk_real flip_q;           /* flip test for triangles below this q, 0 .. 1; 0.8 */
    rmk_real squeeze_q;        /* while the mesh lags (a cycle over 2 ..
                                  RMK_MOVE_SQUEEZE_SPAN periods): a boundary vertex's
                                  spring move that leaves a triangle of its fan below
                                  this q, lower and flatter than before, is held once
                                  (halved; the next try passes), 0 .. 1; 0 = off, the
                                  default (0.45 helps a turning part under a deadline
                                  and harms a squeezed channel: docs/move.md, round 11) */
    rmk_real mend_q;           /* while the mesh lags: a boundary spring move or a
                                  projected boundary split that leaves a triangle below
                                  this q (and, for a move, lower than before) is mended
                                  at once, as the sweep would mend it (below), 0 .. 1;
                                  0 = off; 0.3 (docs/move.md, round 13) */
    rmk_real polish_q;         /* no flip and q below this: its corners get
                                  rmk_smooth_vertex_opt, 0 .. flip_q; 0.65 */
    unsigned max_ops;          /* per cycle: splits + collapses, flips, and
                                  vertex moves of the sweep, each at most; 8 */
    size_t sweep_slots;        /* triangle slots the sweep visits per cycle
                                  (0: all nt); the rolling cursor goes on from
                                  there in the next cycle */
    rmk_real fscale, dt;       /* springs: 1.2, 0.2 */
    unsigned halvings;         /* guard halvings: 4 */
    unsigned project_steps;    /* Newton steps of the boundary projection, 1 ..
                                  RMK_PROJECT_MAX_ITER: 2 */
    uint32_t deadline;         /* cycles of rmk_port_cycles() per call; 0 = none */
    rmk_real active_tol;       /* 0: every vertex in every spring iteration and every
                                  triangle in every sweep; > 0: an active set (above),
                                  a vertex that moved by at most this many h rests;
                                  finite; 0.05 */
    unsigned active_full;      /* with active_tol: each cycle takes the slots of one
                                  slice (slot mod active_full) whole, so every vertex
                                  and triangle is seen every active_full cycles, >= 1; 16 */
    bool crossing_guard;       /* true (default): a move or split of the boundary that
                                  would make it cross itself is refused (above); false:
                                  no such test, the results of the rounds before */
} rmk_mover_params;

typedef struct rmk_mover_report {
    size_t period;             /* calls so far, this one included */
    size_t work;               /* units spent by this call */
    size_t substeps;           /* sub-steps started */
    size_t spring_iterations;  /* spring iterations completed in this call */
    size_t cycles;             /* cycles completed in this call: 0 or 1, 2 under a
                                  deadline (one begun earlier, then a whole one) */
    size_t splits, collapses, flips;
    size_t polished;           /* vertices moved by rmk_smooth_vertex_opt */
    size_t notches;            /* boundary notches filled (rmk_mesh2_fill_notch) */
    size_t corners_lagging;    /* corners not at their place after the call */
    size_t held;               /* spring moves refused (last iteration) */
    bool caught_up;            /* the geometry is followed: no corner lagging and
                                  the last iteration moved the boundary by < max_step/2 h */
    bool capacity_full;        /* a split found the mesh full */
    bool budget_out;           /* stopped by the work budget */
    bool deadline_out;         /* stopped by the deadline */
    bool q_measured;           /* min_q / mean_q are of the mesh as it is now */
    rmk_real min_q, mean_q;    /* with q_measured, of the mesh as the call leaves it: min q
                                  exactly; mean q the slot-order mean, or within a few eps
                                  of it after the quality stage's short path
                                  (q_refreshed > 0) */
    rmk_real max_boundary;     /* largest boundary move of the last iteration, in h */
    size_t index;              /* a bad size: where (rmk_smooth / sweep) */
    size_t crossings_refused;  /* boundary moves (each try), splits and collapses the
                                  crossing guard refused in this call */
    size_t squeezes_held;      /* boundary spring moves held once by the squeeze rule
                                  (prm.squeeze_q) in this call */
    size_t mends;              /* triangles the mend visited in this call (prm.mend_q) */
    size_t rests_passed;       /* boundary rest tests passed in this call: the vertex
                                  rested, outside the moving box (rmk_mover_set_moving_box) */
    size_t q_refreshed;        /* triangles the quality stage measured again in this call
                                  on its short path: those the sweep changed after it had
                                  counted them (0 when it walked every slot, or the sweep's
                                  sums held) */
} rmk_mover_report;

/* The mover's state; fields private. */
typedef struct rmk_mover {
    rmk_mesh2 *mesh;
    rmk_arena *arena;
    size_t arena_mark;
    rmk_mover_params prm;
    rmk_smooth smooth;
    rmk_index *corners;        /* [ncorners] corner vertex slots */
    rmk_real *corner_at;       /* [2 ncorners] where each corner's place was last found */
    rmk_real *vel;             /* [2 max_vertices] motion of the last period */
    rmk_real *prev;            /* [2 max_vertices] positions at the call's start */
    size_t ncorners;
    size_t sweep_cursor;       /* next triangle slot of the rolling sweep */
    size_t sweep_n;            /* slots the current sweep visits */
    int stage;                 /* where the cycle stands (rmk_move.c) */
    size_t cursor;             /* the stage's next slot */
    unsigned sub;              /* sub-step of the cycle */
    unsigned iter;             /* spring iteration of the sub-step */
    size_t lagging;            /* corners not at their place in this sub-step */
    bool caught_up;            /* of the last completed sub-step */
    bool still_set;            /* a moving box was given (still_box) */
    bool moved_all[2];         /* [k]: the calls of moved_box[k] may have moved the
                                  geometry anywhere */
    rmk_real max_boundary;     /* of the last completed spring iteration */
    rmk_real min_q, sum_q;     /* the sweep's or the quality stage's sums so far */
    size_t nq;
    rmk_real low_q[RMK_MOVE_QLOW]; /* the sweep: the lowest q it counted, ascending */
    rmk_index low_t[RMK_MOVE_QLOW]; /* their slots */
    unsigned nlow;             /* entries of low_q */
    rmk_real low_th;           /* a q below this enters low_q (its largest when full) */
    rmk_real low_bound;        /* every counted q not in low_q is at least this */
    rmk_index qfix[RMK_MOVE_QFIX_MAX]; /* the sweep: slots it changed after counting
                                  their q, taken out of the sums (rmk_move.c, qfix_slot) */
    unsigned nqfix;            /* entries of qfix */
    bool qfix_over;            /* the sweep changed more than RMK_MOVE_QFIX_MAX such slots */
    bool sweep_changed;        /* the current sweep changed the mesh */
    bool qc_use;               /* the current sweep may take qc of a triangle no corner of
                                  which moved (ACT_STALE, ACT_MARK): the last one measured
                                  every slot and the caller changed nothing meanwhile */
    bool qc_whole;             /* the sweep under way visits every slot (no sweep_slots cut)
                                  and the caller changed nothing during it */
    uint8_t *act;              /* [max_vertices] active-set bytes (rmk_smooth_set_active) */
    rmk_index *on_list;        /* [max_vertices] the spring iteration's ON slots
                                  (rmk_smooth_set_active_list) */
    rmk_real *qc;              /* [max_triangles] active set: each slot's q as the sweep measured it */
    uint8_t *qt;               /* [max_triangles] active set: 1 = the slot's triangle may have
                                  changed since its q was measured (a fan mark_star walked) */
    size_t qc_from;            /* the sweep's first slot */
    size_t qc_wrap;            /* the slot count where the sweep wrapped to slot 0; 0: not yet */
    size_t cycles;             /* cycles started */
    size_t slice;              /* active set: the slot slice this cycle refreshes */
    bool full;                 /* this cycle is a whole one (no active set) */
    bool smooth_started;       /* rmk_smooth_begin has run */
    uint32_t unit_cycles;      /* deadline: the most cycles per unit measured between two
                                  clock reads (rounded up) */
    uint32_t stage_cycles[RMK_MOVE_STAGES]; /* deadline: per stage of the cycle, the most
                                  cycles per unit of its stretches of at least
                                  RMK_MOVE_RATE_UNITS units (0: none measured yet; a
                                  stretch then plans with unit_cycles) */
    uint32_t stage_burst[RMK_MOVE_STAGES]; /* deadline: per stage, the most cycles any of
                                  its stretches took beyond stage_cycles per unit */
    uint32_t op_cycles;        /* deadline: the most cycles one operation has taken */
    size_t periods;
    size_t cycle_period;       /* the period in which the current cycle started */
    unsigned span;             /* periods since the cycle before started (1 .. RMK_MOVE_SPAN_MAX) */
    unsigned lag_cycles;       /* > 0: the mesh lagged within the last RMK_MOVE_LAG_CYCLES
                                  cycles: a cycle spanned periods or a call was cut
                                  (the mend on) */
    unsigned notch_cycles;     /* > 0: a cycle spread over more than RMK_MOVE_NOTCH_SPAN
                                  periods within the last RMK_MOVE_LAG_CYCLES cycles
                                  (fold test and notch fill on) */
    int error;                 /* a failed call's status; the mover refuses to go on */
    rmk_bgrid grid;            /* crossing guard: the boundary edges (rmk_bgrid.h) */
    bool grid_stale;           /* the caller changed the mesh: the guard refuses every
                                  boundary change until the next rebuild */
    unsigned gphase;           /* the rebuild's part: 0 none, 1 measure, 2 clear, 3 file, 4 zones */
    size_t gcells;             /* cells the rebuild clears */
    size_t refused;            /* crossing refusals of this call */
    size_t squeezed;           /* squeezing boundary moves held once in this call */
    rmk_index mend[RMK_MOVE_MEND_MAX]; /* triangle slots noted for the mend (prm.mend_q) */
    unsigned nmend;            /* entries of mend */
    size_t mended;             /* mend visits of this call */
    rmk_real still_box[4];     /* rmk_mover_set_moving_box: x0, y0, x1, y1 */
    rmk_real moved_box[2][4];  /* the union of the boxes of the calls since the boundary
                                  marks' pass began [0], and of the pass before [1] */
    rmk_index sig[4];          /* nv, nt and the free-list heads at the last return */
} rmk_mover;

/* Bytes rmk_mover_init takes for a mesh of max_v vertex and max_t
 * triangle slots. */
#define RMK_MOVE_BYTES(max_v, max_t) \
    (RMK_SMOOTH_BYTES(max_v) + 2u * RMK_ARENA_ARRAY_BYTES((max_v), sizeof(rmk_index)) + \
     3u * RMK_ARENA_ARRAY_BYTES(2u * (size_t)(max_v), sizeof(rmk_real)) + \
     RMK_ARENA_ARRAY_BYTES((max_v), 1u) + RMK_ARENA_ARRAY_BYTES((max_t), sizeof(rmk_real)) + \
     RMK_ARENA_ARRAY_BYTES((max_t), 1u) + \
     RMK_BGRID_BYTES(max_v))

/* The largest number of units one call can spend (see above), for nc
 * corners and the current slot counts; for the worst case over a run use
 * the capacities. */
size_t rmk_mover_max_units(const rmk_mover_params *prm, size_t nc, size_t nv, size_t nt);

/* Defaults above for the domain sdf (vertex sizes, no corner function).
 * Errors: RMK_E_ARG. */
int rmk_mover_defaults(rmk_mover_params *prm, const rmk_sdf *sdf);

/* Checks the parameters and the mesh (rmk_mesh2_check; with vertex sizes
 * every live h finite and > 0), takes RMK_MOVE_BYTES(mesh->max_vertices,
 * mesh->max_triangles) and lists the corners. Errors (nothing taken):
 * RMK_E_ARG, RMK_E_INVALID (mesh check), RMK_E_NONFINITE / RMK_E_HRANGE
 * (a vertex size), RMK_E_NOMEM. Between init and end nothing else may
 * allocate from the arena; the caller may change the mesh between calls
 * only through rmk's operators (the corner list is kept: corners are
 * never removed). A change that alters the slot counts or the free lists
 * (a split, a collapse, a fill) is seen at the next call: that cycle's
 * sweep measures every triangle again. A flip or a vertex move of the
 * caller's is not: like the active set, the report's q (taken from the
 * last measure where no corner moved) sees it when the triangle's slot
 * slice comes, within active_full cycles. */
int rmk_mover_init(rmk_mover *m, rmk_mesh2 *mesh, rmk_arena *arena, const rmk_mover_params *prm);

/* One control period (see above) within `budget` units and the deadline.
 * Returns RMK_OK when the cycle is complete (report->caught_up says
 * whether the geometry is followed; under a deadline, the cycle the call
 * started after completing one begun earlier), RMK_E_BUDGET when the
 * budget or the deadline cut it (report->budget_out / deadline_out; the mesh is valid,
 * the next call goes on with the cycle), RMK_E_ARG, or an error of the size field
 * (RMK_E_NONFINITE, RMK_E_HRANGE; report->index), of the sdf
 * (RMK_E_NONFINITE) or of the corner function; after an error the mover
 * returns that error on every later call. report may be NULL. */
int rmk_mover_period(rmk_mover *m, size_t budget, rmk_mover_report *report);

/* Sets prm.deadline (cycles of rmk_port_cycles() per call, 0 = none) for
 * the next calls: e.g. none for the warm-up, then the control period's.
 * Errors: RMK_E_ARG (m not initialised). */
int rmk_mover_set_deadline(rmk_mover *m, uint32_t cycles);

/* States where the geometry may move until the next call: box = x0, y0,
 * x1, y1 (x0 <= x1, y0 <= y1, finite), or NULL for anywhere (the default).
 * The caller promises that outside the box the domain's boundary did not
 * move since the last call, and the sizes did not change there. The
 * boundary marks of the active set (one phi call per boundary vertex per
 * spring iteration, the rest test) then pass a boundary vertex outside
 * the box that rested at its last test and has not moved or changed since
 * (not in the last iteration's set, no mark of the mover's, not placed by
 * the carry): it rests, as its test would find. The caller sets the box
 * before each call whose motion it bounds (a piston: from the face's last
 * place to its next, a few h wide); a call after the caller changed the
 * mesh's slots tests every boundary vertex (a vertex the caller only moved
 * is tested again when its slot slice comes, within active_full cycles,
 * as for the q cache above). RMK_E_ARG: no mover, or a box that is not
 * finite or not ordered (the box in force stays). */
int rmk_mover_set_moving_box(rmk_mover *m, const rmk_real box[4]);

/* Gives the bytes back (rolls the arena back to its level before init).
 * Errors: RMK_E_ARG. */
int rmk_mover_end(rmk_mover *m);

#endif /* RMK_MOVE_H */
