/*
 * rmk_project.h - projection of nodes onto the boundary phi = 0
 * (DESIGN step 5).
 *
 * Newton's method on phi along its gradient:
 *
 *     p <- p - phi(p) grad phi(p) / |grad phi(p)|^2,
 *
 * the gradient by central differences with step delta = sqrt(eps) h
 * (eps = RMK_REAL_EPSILON, h the caller's length scale: the local element
 * size), divided by the distance the two evaluated points really are
 * apart. For an exact signed distance one step lands on the boundary up
 * to the difference error; for other implicit functions (the NACA
 * airfoil) it converges quadratically near the boundary. At most max_iter
 * steps, stopping as soon as |phi| <= tol. Work per point: at most
 * 1 + RMK_PROJECT_PHI_PER_STEP * max_iter phi evaluations.
 */
#ifndef RMK_PROJECT_H
#define RMK_PROJECT_H

#include <stdint.h>
#include <stddef.h>
#include <stdbool.h>
#include "rmk_config.h"
#include "rmk_status.h"
#include "rmk_arena.h"
#include "rmk_mesh2.h"
#include "rmk_sdf.h"

/* Largest max_iter accepted. */
#define RMK_PROJECT_MAX_ITER 16u
/* phi evaluations per Newton step: four for the gradient, one at the new point. */
#define RMK_PROJECT_PHI_PER_STEP 5u
/* Scratch rmk_project_mesh takes from the arena while it runs and returns
 * on every path: the new positions of all vertex slots. */
#define RMK_PROJECT_SCRATCH_BYTES(nv) RMK_ARENA_ARRAY_BYTES(2u * (size_t)(nv), sizeof(rmk_real))

typedef struct rmk_project_params {
    rmk_real h;        /* length scale > 0, finite: difference step sqrt(eps) h */
    rmk_real tol;      /* done when |phi| <= tol; >= 0, finite */
    unsigned max_iter; /* Newton steps, 1 .. RMK_PROJECT_MAX_ITER */
} rmk_project_params;

typedef struct rmk_project_result {
    rmk_real phi;         /* phi at the returned point */
    unsigned steps;       /* Newton steps taken */
    unsigned evaluations; /* phi evaluations */
    bool converged;       /* |phi| <= tol */
} rmk_project_result;

/* Projects p onto phi = 0: out = the point after the steps taken (also
 * when not converged: res->converged says). out may alias p.
 * Errors (out and *res untouched): RMK_E_ARG (NULL, sdf->phi NULL,
 * parameters out of range), RMK_E_NONFINITE (p, or phi not finite at a
 * point it needs, or a step leaves the finite range), RMK_E_GRADIENT (the
 * difference gradient is 0: a flat phi, or a step below the resolution of
 * p's coordinates). res may be NULL. */
int rmk_project_point(const rmk_sdf *sdf, const rmk_real p[2], const rmk_project_params *prm,
                      rmk_real out[2], rmk_project_result *res);

typedef struct rmk_project_mesh_report {
    size_t boundary_moved;  /* boundary vertices projected onto phi = 0 (|phi| was > tol) */
    size_t boundary_on;     /* boundary vertices already within tol */
    size_t interior_moved;  /* interior vertices that had left (phi > tol), projected back */
    size_t skipped;         /* boundary vertices with RMK_VF_CORNER or _FIXED, and fixed interior ones */
    size_t not_converged;   /* moved vertices still at |phi| > tol after max_iter steps */
    size_t evaluations;     /* phi evaluations in all */
    rmk_real max_abs_phi;   /* largest |phi| over the boundary and moved vertices afterwards */
} rmk_project_mesh_report;

/* Moves every live boundary vertex (RMK_VF_BOUNDARY without _CORNER or
 * _FIXED) onto phi = 0, and every interior vertex with phi > tol (it left
 * the domain; not _FIXED) back onto phi = 0, as DistMesh does. All new
 * positions go to scratch first; then every triangle with a moved corner
 * must stay strictly counter-clockwise (exact rmk_orient2d) and every
 * coordinate within RMK_MESH2_COORD_MAX; only then is the mesh written.
 * Takes RMK_PROJECT_SCRATCH_BYTES(nv) from the arena and returns them.
 * Work: at most nv (1 + 5 max_iter) phi evaluations and nt orientation
 * tests. rep may be NULL.
 * Errors (mesh unchanged): those of rmk_project_point (RMK_E_ARG also for
 * a mesh with no vertex), RMK_E_INVALID (nv or nt above the capacity, as
 * rmk_mesh2_check calls a corrupt count; a live corner >= nv), RMK_E_NOMEM,
 * RMK_E_REFUSED (a triangle would invert or degenerate), RMK_E_RANGE. */
int rmk_project_mesh(rmk_mesh2 *mesh, const rmk_sdf *sdf, const rmk_project_params *prm,
                     rmk_arena *arena, rmk_project_mesh_report *rep);

#endif /* RMK_PROJECT_H */
