/*
 * rmk_demo_move.h - the moving-mesh demos of issue 6, portable: the same
 * code runs in `rmk move` (host), in tests/test_move.c (host and the QEMU
 * targets) and in bench/target/bench_move_target.c, so the mesh hashes
 * they print can be compared. Freestanding C99, kernel API only, no libc,
 * no globals; all memory comes from the caller's arena. docs/move_demos.md
 * has the cases, the commands and the figures.
 *
 * Cases (k = 0 .. N is the step, M = floor(4 N / 5) >= 1 the steps with
 * motion, u = min(k, M) / M):
 *   rotating_ellipse  the box [-1,1]^2 minus the ellipse of semi-axes 0.5
 *                     and 0.2 centred at the origin, turned by the angle
 *                     2 pi u: one full turn at constant speed over the
 *                     first 80% of the steps, at rest for the last 20%.
 *                     Uniform h = 0.1 x scale.
 *   piston            the channel [0, L] x [0, 1], L = 2 + cos(2 pi u): the
 *                     piston face x = L goes from 3 to 1 (a third of the
 *                     length) and back with a cosine profile (no jump in
 *                     speed at the ends), then rests. Uniform
 *                     h = 0.0875 x scale.
 * The four corners of each box are RMK_VF_CORNER vertices; the corner
 * function rmk_demo_move_corner gives the nearest corner of the current
 * geometry within the search radius (the piston's two moving ones follow
 * the face). At scale 1 each case has about 500 vertices.
 *
 * Use:
 *     rmk_demo_move d;                       (caller-owned, ~1 KB)
 *     bytes = rmk_demo_move_bytes(kind, scale);
 *     rmk_arena_init(&arena, buffer, bytes);  (buffer aligned to RMK_ARENA_ALIGN)
 *     rmk_demo_move_setup(&d, kind, scale, N, NULL, &arena);
 *     rmk_demo_move_warm_up(&d, &report);     (before the control loop)
 *     for (k = 1; k <= N; k++) rmk_demo_move_step(&d, budget, &report);
 *     ... d.mesh is the mesh after each step ...
 *     rmk_demo_move_end(&d);
 *
 * Determinism: everything is computed in rmk_real in a fixed order, so
 * the same real type gives the same mesh bits on every target when the
 * budget is a work budget (no deadline). rmk_demo_move_hash hashes the
 * used slots of the mesh (not the unused capacity, whose bytes are
 * whatever the arena held).
 */
#ifndef RMK_DEMO_MOVE_H
#define RMK_DEMO_MOVE_H

#include <stddef.h>
#include <stdint.h>
#include <stdbool.h>
#include "rmk.h"
#include "rmk_move.h"

typedef enum rmk_demo_move_case {
    RMK_DEMO_MOVE_ROTATING_ELLIPSE = 0,
    RMK_DEMO_MOVE_PISTON = 1
} rmk_demo_move_case;
#define RMK_DEMO_MOVE_NCASES 2u

/* Geometry nodes and corners of a case. */
#define RMK_DEMO_MOVE_NODES 3u
#define RMK_DEMO_MOVE_CORNERS 4u

/* The smallest and largest scale accepted (h = the case's h x scale). */
#define RMK_DEMO_MOVE_SCALE_MIN RMK_R(0.25)
#define RMK_DEMO_MOVE_SCALE_MAX RMK_R(8.0)

typedef struct rmk_demo_move {
    rmk_demo_move_case kind;
    rmk_real h;                  /* the uniform size */
    size_t steps;                /* N */
    size_t motion_steps;         /* M: the geometry is at rest from step M on */
    size_t step;                 /* the step the geometry and the mesh are at */
    rmk_geom geom;               /* the domain now (its nodes are edited per step) */
    rmk_geom_node nodes[RMK_DEMO_MOVE_NODES];
    rmk_sdf sdf;                 /* rmk_geom_phi over geom */
    rmk_real corner_xy[2u * RMK_DEMO_MOVE_CORNERS]; /* the corners now */
    size_t max_vertices, max_triangles; /* the mesh capacities */
    rmk_arena *arena;
    rmk_mesh2 mesh;              /* the moving mesh */
    rmk_generate_info gen_info;  /* of the initial mesh */
    rmk_remesh_report gen_report;
    rmk_mover_params prm;        /* as given to rmk_mover_init */
    rmk_mover mover;
    bool mover_on;               /* the mover is initialised */
    bool moving_box;             /* each step tells the mover where the geometry moves
                                  (rmk_mover_set_moving_box; true from setup) */
} rmk_demo_move;

/* The case called `name` (NUL-terminated): RMK_OK and *kind, or RMK_E_ARG. */
int rmk_demo_move_find(const char *name, rmk_demo_move_case *kind);
/* The name and a one-line description of a case; NULL for a bad one. */
const char *rmk_demo_move_name(rmk_demo_move_case kind);
const char *rmk_demo_move_what(rmk_demo_move_case kind);

/* The uniform size of a case at a scale, 0 for bad arguments. */
rmk_real rmk_demo_move_h(rmk_demo_move_case kind, rmk_real scale);

/* The mesh capacities setup uses: from the largest area A of the domain
 * over the motion and its perimeter P, nt ~ A / (sqrt(3)/4 h^2) and
 * nv ~ nt / 2 + P / (2 h); max_vertices = 3 nv / 2 + 32 and
 * max_triangles = 2 max_vertices + 32. Errors: RMK_E_ARG (bad kind, scale
 * outside [RMK_DEMO_MOVE_SCALE_MIN, RMK_DEMO_MOVE_SCALE_MAX] or not
 * finite), RMK_E_CAPACITY (beyond this build's index type). */
int rmk_demo_move_capacity(rmk_demo_move_case kind, rmk_real scale, size_t *max_v, size_t *max_t);

/* Arena bytes rmk_demo_move_setup needs (the mesh, the generator's scratch
 * and its driver, then the mover); 0 for bad arguments. Add
 * RMK_ARENA_ALIGN if the buffer may be unaligned. */
size_t rmk_demo_move_bytes(rmk_demo_move_case kind, rmk_real scale);

/* Builds case `kind` at `scale` for a run of `steps` >= 1 steps: the
 * geometry at step 0, the mesh (rmk_mesh2_init with the capacities above,
 * then rmk_generate with the four box corners as fixed points and the
 * uniform h, the driver's defaults), its corner vertices turned from
 * RMK_VF_FIXED into RMK_VF_CORNER, and the mover (rmk_mover_init; prm
 * NULL: rmk_mover_defaults; else a copy of *prm; either way the demo sets
 * sdf, corner and corner_ctx, and the size to the vertex sizes).
 * Errors: RMK_E_ARG, RMK_E_CAPACITY, RMK_E_NOMEM, and those of
 * rmk_generate and rmk_mover_init; *d is then unusable, the arena may hold
 * the mesh (roll it back yourself). */
int rmk_demo_move_setup(rmk_demo_move *d, rmk_demo_move_case kind, rmk_real scale, size_t steps,
                        const rmk_mover_params *prm, rmk_arena *arena);

/* Sets the geometry (nodes and corners) to step k (k > N is the rest
 * position of step N) and d->step = k; the mesh is not touched. Errors:
 * RMK_E_ARG, those of rmk_geom_sincos / rmk_geom_validate. */
int rmk_demo_move_geometry(rmk_demo_move *d, size_t k);

/* One period: the geometry to step d->step + 1, then rmk_mover_period
 * with `budget` (report may be NULL). Returns what rmk_mover_period
 * returns (RMK_OK, RMK_E_BUDGET: the mesh is valid, ...). */
int rmk_demo_move_step(rmk_demo_move *d, size_t budget, rmk_mover_report *report);

/* The warm-up a firmware runs before its control loop, with the geometry
 * still at step 0 and no budget: one period of the mover, then
 * RMK_DEMO_MOVE_REST_PERIODS periods at rest. The first cycle after
 * rmk_mover_init is the whole one (every vertex in the spring iteration,
 * every triangle in the sweep's tests; ~1.8x a later period on the
 * demos, docs/move.md), and it leaves most vertices in the active set;
 * the periods at rest let the set decay to what the mesh at rest wants
 * (one slice round, active_full cycles), so no control period pays for
 * either (without them the first periods of the motion were the dearest
 * of the run, docs/move.md "Round 10"). `rmk move`, the bench and the
 * demos' test run it; without it the first steps do that work. Only
 * before the first step (d->step 0). Returns the first failing status of
 * rmk_mover_period, else RMK_OK; *report is the last period's, with
 * report->work the units of all the warm-up's periods. RMK_E_ARG for a
 * demo not set up or past step 0. */
#define RMK_DEMO_MOVE_REST_PERIODS 16u
int rmk_demo_move_warm_up(rmk_demo_move *d, rmk_mover_report *report);

/* rmk_corner_fn (ctx = the rmk_demo_move): the nearest corner of the
 * current geometry within radius of p (ties: the first in the list). */
int rmk_demo_move_corner(const rmk_real p[2], rmk_real radius, rmk_real out[2], bool *found,
                         void *ctx);

/* FNV-1a (32 bit) of the mesh's counts and free-list heads and of the used
 * slots: xy, h, vtri, vflag of [0, nv), tri and adj of [0, nt). 0 for
 * NULL. */
uint32_t rmk_demo_move_hash(const rmk_mesh2 *mesh);

/* Ends the mover (its bytes go back to the arena; the mesh stays).
 * Errors: RMK_E_ARG. */
int rmk_demo_move_end(rmk_demo_move *d);

#endif /* RMK_DEMO_MOVE_H */
