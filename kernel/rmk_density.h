/*
 * rmk_density.h - density control (DESIGN step 3): bring a mesh near a
 * wanted size field h by edge splits and collapses, without caring about
 * quality yet. docs/density.md has the method, the choice of alpha and
 * beta and the measurements.
 *
 * One pass over the mesh, with l the length of an edge and h the size at
 * its midpoint:
 *   1. split phase: every edge with l > alpha h at the start of the pass,
 *      longest relative length l/h first, is split once (rmk_mesh2_split);
 *   2. collapse phase: every edge with l < beta h after the split phase
 *      that touches no vertex created in this pass, shortest l/h first,
 *      is collapsed (rmk_mesh2_collapse) unless that would make an edge
 *      with l > alpha h (so a collapse never asks for a split later) or an
 *      operator rule refuses it.
 * The order is "bucket by l/h into RMK_DENSITY_BINS bins of one octave of
 * (l/h)^2, highest priority bin first, inside a bin by half-edge index at
 * the time the list was made": it depends only on the input, never on the
 * platform. No edge is split then collapsed back in the same pass (vertices
 * created in the pass are never collapsed), and with alpha >= 2 beta the
 * halves of a split edge are not short (docs/density.md: with a size field
 * of gradient g they stay above beta h when alpha (1/2 - beta g/4) >= beta).
 *
 * Size field (rmk_density_size): fn == NULL uses the vertex sizes mesh->h,
 * h at an edge's midpoint = (h[a] + h[b]) / 2, the value the split
 * operator gives the new vertex; otherwise fn(midpoint, ctx), and a new
 * vertex gets h = fn(midpoint) (taken before a boundary projection moves
 * it). Sizes must be finite and > 0.
 *
 * Two ways to run a pass:
 *   - rmk_density_pass(): one call; the scratch goes back before it returns.
 *   - rmk_density_begin() / rmk_density_step() / rmk_density_end(): the pass
 *     state lives in the caller's arena between calls, so a pass can be cut
 *     into steps of any work budget, and the steps together do exactly the
 *     operations of one unbounded step, in the same order (same bits). The
 *     mesh must not be changed by anything else between begin and end.
 *
 * Capacity: when a split finds no free vertex or triangle slot the pass
 * stops splitting (the remaining split candidates are skipped and counted),
 * sets report.capacity_full, goes on with the collapses and returns RMK_OK:
 * a full mesh is an expected outcome of density control, not a failure,
 * and the mesh is valid. Memory: RMK_DENSITY_BYTES(max_vertices,
 * max_candidates) from the arena (the candidate list and one byte per
 * vertex slot); nothing else, no scratch while a step runs.
 */
#ifndef RMK_DENSITY_H
#define RMK_DENSITY_H

#include <stddef.h>
#include <stdint.h>
#include <stdbool.h>
#include "rmk_config.h"
#include "rmk_status.h"
#include "rmk_arena.h"
#include "rmk_mesh2.h"
#include "rmk_sdf.h"
#include "rmk_ops.h"

/* Default thresholds (docs/density.md, "Choosing alpha and beta"). */
#define RMK_DENSITY_ALPHA RMK_R(1.5)
#define RMK_DENSITY_BETA RMK_R(0.5)

/* Priority bins: bin k holds (l/h)^2 / alpha^2 in [2^k, 2^(k+1)) for a
 * split, beta^2 / (l/h)^2 in [2^k, 2^(k+1)) for a collapse; the last bin
 * takes everything beyond (l/h 2^16 times away from the threshold). */
#define RMK_DENSITY_BINS 32u

/* Work budget of rmk_density_step meaning "no limit". */
#define RMK_DENSITY_NO_BUDGET ((size_t)-1)

/* Bytes rmk_density_begin takes: the candidate list (two vertex indices
 * per edge) and one mark byte per vertex slot. */
#define RMK_DENSITY_BYTES(max_vertices, max_candidates) \
    (RMK_ARENA_ARRAY_BYTES(2u * (size_t)(max_candidates), sizeof(rmk_index)) + \
     RMK_ARENA_ARRAY_BYTES((max_vertices), 1u))

/* A size function: pure in (p, ctx), finite and > 0 wherever it is asked. */
typedef rmk_real (*rmk_size_fn)(const rmk_real p[2], void *ctx);

/* The size field: fn == NULL means the vertex sizes mesh->h. */
typedef struct rmk_density_size {
    rmk_size_fn fn;
    void *ctx;
} rmk_density_size;

typedef struct rmk_density_options {
    rmk_real alpha;          /* split when l > alpha h; finite, alpha >= 2 beta */
    rmk_real beta;           /* collapse when l < beta h; finite, > 0 */
    rmk_density_size size;   /* the size field */
    const rmk_sdf *sdf;      /* NULL, or the domain: boundary split vertices are
                                projected onto phi = 0 (rmk_mesh2_split) */
    size_t max_candidates;   /* list capacity per phase; 0 = mesh->max_triangles.
                                Candidates beyond it (lowest priority first) are
                                left for the next pass and counted in `dropped`. */
    size_t max_visits;       /* rmk_density_pass only: the work budget; 0 = none */
    uint8_t *mark;           /* NULL (default), or [max_vertices] bytes: after each
                                split the new vertex and after each collapse the kept
                                one get mark_bits ORed in, with their neighbours (the
                                driver's active set: the fans that changed) */
    unsigned mark_bits;
} rmk_density_options;

/* What a pass did (rmk_density_step: since rmk_density_begin). */
typedef struct rmk_density_report {
    size_t visited;          /* candidates examined: what the budget counts */
    size_t splits;
    size_t collapses;
    size_t refused;          /* candidates left as they were (the two below) */
    size_t split_refused;    /* split refused by the operator (why[] says why) */
    size_t collapse_refused; /* neither end could go (operator rule or long edge) */
    size_t collapse_long;    /* directions refused because an edge would get l > alpha h */
    size_t stale;            /* candidates whose edge no longer exists */
    size_t split_candidates; /* listed for the split phase */
    size_t collapse_candidates; /* listed for the collapse phase */
    size_t dropped;          /* candidates beyond max_candidates (both phases) */
    size_t skipped_full;     /* split candidates not tried once the mesh was full */
    size_t why[RMK_WHY_NOT_WANTED + 1]; /* operator refusals by reason (the
                                first failing direction of a collapse) */
    size_t index;            /* a bad size: the vertex (mesh->h) or half-edge */
    bool capacity_full;      /* a split found no free slot */
    bool done;               /* the pass is complete */
} rmk_density_report;

/* The state of a pass between rmk_density_begin and rmk_density_end. The
 * fields are private; they are here so the caller can own the struct. */
typedef struct rmk_density {
    rmk_mesh2 *mesh;
    rmk_density_options opt;
    rmk_index *pairs;        /* [2 * cap] the candidate edges (a, b) of the phase */
    uint8_t *fresh;          /* [mesh->max_vertices] 1 = created in this pass */
    size_t cap;              /* candidate list capacity */
    size_t count;            /* candidates listed for the current phase */
    size_t cursor;           /* next candidate */
    size_t arena_mark;       /* the arena's fill level before begin */
    int phase;               /* 0 splits, 1 collapses, 2 done */
    rmk_density_report report;
} rmk_density;

/* alpha = RMK_DENSITY_ALPHA, beta = RMK_DENSITY_BETA, vertex sizes, no
 * sdf, default list capacity, no budget. Errors: RMK_E_ARG (NULL). */
int rmk_density_defaults(rmk_density_options *opt);

/* Starts a pass over `mesh` (which must pass rmk_mesh2_check): checks the
 * options and, with vertex sizes, every live vertex's h; takes
 * RMK_DENSITY_BYTES(mesh->max_vertices, cap) bytes from `arena`
 * (cap = opt->max_candidates or mesh->max_triangles) and lists the split
 * candidates (two sweeps over the half-edges, 2 size evaluations per edge).
 * Does not change the mesh. Errors (nothing taken, *d unusable):
 *   RMK_E_ARG       NULL pointer, alpha/beta not finite, beta <= 0,
 *                   alpha < 2 beta, sdf without phi
 *   RMK_E_INVALID   nv or nt above the mesh's capacity
 *   RMK_E_NONFINITE a size NaN or infinite (report index in d->report.index)
 *   RMK_E_HRANGE    a size <= 0 (same)
 *   RMK_E_NOMEM     the arena has fewer bytes left than needed.
 * Time O(nv + nt) plus the size evaluations. */
int rmk_density_begin(rmk_density *d, rmk_mesh2 *mesh, rmk_arena *arena,
                      const rmk_density_options *opt);

/* Goes on with the pass for at most `budget` candidate visits (each at
 * most one split or one collapse, O(RMK_OPS_MAX_DEGREE^2) work and at most
 * RMK_OPS_MAX_DEGREE + 1 size evaluations) and at most one rebuild of the
 * candidate list (at the change to the collapse phase, as in begin).
 * Budget 0 does nothing. *report (may be NULL) receives the counts since
 * begin. Returns
 *   RMK_OK          the pass is complete (report->done)
 *   RMK_E_BUDGET    the budget ran out first; call again to go on
 *   RMK_E_ARG       d NULL or not begun
 *   RMK_E_NONFINITE, RMK_E_HRANGE  the size function gave a bad value
 *                   (report->index = the half-edge); the pass ends there.
 * After every return the mesh passes rmk_mesh2_check; the operations done
 * before an error stay done (they are counted in the report). */
int rmk_density_step(rmk_density *d, size_t budget, rmk_density_report *report);

/* Ends the pass: rolls `arena` back to its fill level before begin (which
 * also frees anything allocated after it). Errors: RMK_E_ARG. */
int rmk_density_end(rmk_density *d, rmk_arena *arena);

/* One pass: begin, step with budget opt->max_visits (0 = none), end. The
 * bytes are back in the arena when it returns. Returns RMK_OK (pass done),
 * RMK_E_BUDGET (budget spent, the rest of this pass is dropped: the next
 * call starts a new pass), or an error of begin / step. `report` may be
 * NULL. */
int rmk_density_pass(rmk_mesh2 *mesh, rmk_arena *arena, const rmk_density_options *opt,
                     rmk_density_report *report);

/* How the edges compare with the size field. */
typedef struct rmk_density_stats {
    size_t edges;
    size_t short_edges;      /* l < beta h */
    size_t long_edges;       /* l > alpha h */
    rmk_real min_ratio;      /* smallest l / h (0 for an empty mesh) */
    rmk_real max_ratio;      /* largest l / h */
} rmk_density_stats;

/* Counts the edges against opt->alpha, opt->beta and opt->size. Reads only.
 * Errors: RMK_E_ARG (NULL, thresholds as in begin), RMK_E_NONFINITE /
 * RMK_E_HRANGE (a bad size). Time O(nt), one size evaluation per edge. */
int rmk_density_measure(const rmk_mesh2 *mesh, const rmk_density_options *opt,
                        rmk_density_stats *stats);

/* The size at the midpoint of (a, b): with vertex sizes the mean of h[a]
 * and h[b] (the split operator's formula), else size->fn(midpoint).
 * Returns RMK_OK, RMK_E_NONFINITE or RMK_E_HRANGE for a bad size (*h
 * holds it). Shared by density control and the mover. */
int rmk_density_size_mid(const rmk_mesh2 *m, const rmk_density_size *size, rmk_index a,
                         rmk_index b, rmk_real *h);

/* Would collapsing half-edge e's edge by removing u into w make an edge
 * longer than alpha h? Walks u's fan (bound: RMK_OPS_MAX_DEGREE
 * triangles); the opposite vertices of e's triangles are already joined
 * to w and are skipped. *too_long is also true when the fan is too long to
 * walk (the operator refuses that anyway). Returns RMK_OK or the status
 * of a bad size. Reads only. Shared by density control and the mover. */
int rmk_density_collapse_makes_long(const rmk_mesh2 *m, const rmk_density_size *size,
                                    rmk_real alpha, rmk_index e, rmk_index u, rmk_index w,
                                    bool *too_long);

#endif /* RMK_DENSITY_H */
