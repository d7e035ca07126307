/*
 * rmk_size_error.h - "size from error" (DESIGN step 1): wanted element sizes
 * from an error indicator by equidistribution.
 *
 * Per live triangle T with error indicator eta_T > 0 and old size h_T:
 *
 *     h_new,T = h_T * (tol / eta_T)^(1/p)
 *
 * limited per cycle to [h_T / max_shrink, h_T * max_grow], then clamped to
 * [hmin, hmax] (the absolute bounds win over the change limit). tol is
 * given, or chosen so that the predicted total error meets a target; the
 * error model (docs/size_from_error.md): an element refined from h_T to h
 * has error eta_T (h / h_T)^p, and (h_T / h)^2 new elements replace it, so
 *
 *     E(tol)^q = sum_T (h_T / h_new,T)^2 * (eta_T (h_new,T / h_T)^p)^q,
 *
 * q = 1 sums the errors, q = 2 (default) is the root-sum-square (energy
 * norm) model. Without clamps tol = (E^q / sum_T eta_T^(2/p))^(1/(q - 2/p)),
 * which needs p q > 2; with clamps tol is found by a safeguarded iteration
 * on log2 tol that solves each clamp pattern in closed form (at most
 * max_iter passes over the triangles, typically 2 to 4).
 *
 * Old size (h_old_tri == NULL): the side of the equilateral triangle of
 * the same area, h_T = sqrt(4 A_T / sqrt 3), which makes (h_T / h)^2 the
 * number of equilateral triangles of side h that tile T.
 *
 * Vertex sizes (h_vertex_out != NULL): RMK_SIZE_VERTEX_MIN (default) takes
 * the minimum over the incident triangles (never coarser than any of
 * them: safe for refinement); RMK_SIZE_VERTEX_AREA_MEAN the area-weighted
 * mean (smoother). Pass mesh->h to write the mesh's own sizes.
 *
 * Arrays are indexed by slot: eta_tri, h_old_tri and h_tri_out have nt
 * entries (mesh->nt), eta_vertex and h_vertex_out nv (mesh->nv); dead
 * triangle slots (tri[3t] == RMK_NONE) and deleted vertex slots
 * (vflag & RMK_VF_DELETED) are neither read nor written.
 *
 * Precondition: the mesh passes rmk_mesh2_check (adjacency and vtri are
 * followed without further checks).
 * Memory: none (no arena; a few dozen bytes of stack). Work: O(nt + nv)
 * for the checks and the output; for a target, at most max_iter + 1 more
 * passes over the triangles with two rmk_log2 and one rmk_exp2 each; the
 * area mean walks each vertex fan once (3 nt half-edges in all), the
 * minimum loops over the triangles once.
 */
#ifndef RMK_SIZE_ERROR_H
#define RMK_SIZE_ERROR_H

#include <stddef.h>
#include "rmk_config.h"
#include "rmk_status.h"
#include "rmk_mesh2.h"

typedef enum rmk_size_vertex_rule {
    RMK_SIZE_VERTEX_MIN = 0,      /* minimum over the incident triangles */
    RMK_SIZE_VERTEX_AREA_MEAN = 1 /* area-weighted mean over the incident triangles */
} rmk_size_vertex_rule;

typedef struct rmk_size_error_params {
    rmk_real order;      /* p > 0: eta ~ h^p. Default 2 (P1, error per element). */
    rmk_real tol;        /* > 0: the wanted error per new element. Default 0. */
    rmk_real target;     /* > 0 (and tol == 0): the predicted total error to meet. Default 0. */
    rmk_real norm;       /* q > 0 of the total: 1 = sum, 2 = root-sum-square. Default 2. */
    rmk_real hmin;       /* >= 0, default 0 */
    rmk_real hmax;       /* >= hmin, > 0, default RMK_REAL_MAX (+inf is taken as RMK_REAL_MAX) */
    rmk_real max_grow;   /* >= 1: h_new <= max_grow h_old before the [hmin, hmax] clamp. Default 4. */
    rmk_real max_shrink; /* >= 1: h_new >= h_old / max_shrink before the clamp. Default 8. */
    rmk_real eta_floor;  /* >= 0: indicators below it are raised to it; 0 (default)
                          * makes eta = 0 an error (RMK_E_ERROR_ZERO) */
    unsigned max_iter;   /* >= 1: passes allowed to find tol for a target. Default 64. */
    rmk_size_vertex_rule vertex_rule; /* default RMK_SIZE_VERTEX_MIN */
} rmk_size_error_params;

typedef enum rmk_size_tol_result {
    RMK_SIZE_TOL_GIVEN = 0,    /* params->tol was used */
    RMK_SIZE_TARGET_MET = 1,   /* the predicted total equals the target (to rounding) */
    RMK_SIZE_TARGET_FLOOR = 2, /* even the finest allowed sizes predict more than the target:
                                * every triangle is at its lower bound */
    RMK_SIZE_TARGET_CEILING = 3, /* even the coarsest allowed sizes predict less: every
                                  * triangle is at its upper bound */
    RMK_SIZE_TARGET_ITER = 4   /* max_iter passes were spent; tol is the last estimate */
} rmk_size_tol_result;

typedef struct rmk_size_error_report {
    rmk_real tol;              /* the tol used */
    rmk_real predicted;        /* E of the model above for the sizes returned */
    rmk_real h_min, h_max;     /* extremes of the new triangle sizes */
    size_t triangles;          /* live triangles */
    size_t clamped_low;        /* triangles held at h_old / max_shrink or hmin */
    size_t clamped_high;       /* triangles held at h_old * max_grow or hmax */
    unsigned iterations;       /* passes spent on finding tol */
    rmk_size_tol_result result;
    size_t index;              /* on error: the triangle (or vertex for eta_vertex) at fault */
} rmk_size_error_report;

/* Sets the defaults above. Errors: RMK_E_ARG (NULL). */
int rmk_size_error_params_default(rmk_size_error_params *params);

/* New sizes from one error indicator per triangle slot (eta_tri[nt]).
 * h_old_tri: old size per triangle slot, or NULL for the equilateral size.
 * h_tri_out[nt], h_vertex_out[nv], report: each may be NULL.
 * Checks everything before it writes: on error no output (and no report
 * field but `index`) is written.
 * Errors: RMK_E_ARG (mesh, eta or params NULL; no live triangle; norm not
 *   finite > 0; tol or target negative or not finite, both > 0 or both 0;
 *   max_grow or max_shrink not finite >= 1; eta_floor negative or not
 *   finite; max_iter 0; unknown vertex_rule),
 * RMK_E_ORDER (order not finite > 0; with a target, order * norm <= 2),
 * RMK_E_HRANGE (hmin < 0 or not finite, hmax <= 0 or NaN, hmin > hmax;
 *   an old size <= 0),
 * RMK_E_NONFINITE (an indicator or an old size NaN or infinite),
 * RMK_E_ERROR_NEGATIVE (an indicator < 0),
 * RMK_E_ERROR_ZERO (an indicator == 0 and eta_floor == 0),
 * RMK_E_DEGENERATE (h_old_tri == NULL and a triangle has area <= 0).
 * report->index names the triangle for the last four. */
int rmk_size_from_error(const rmk_mesh2 *mesh, const rmk_real *eta_tri,
                        const rmk_real *h_old_tri, const rmk_size_error_params *params,
                        rmk_real *h_tri_out, rmk_real *h_vertex_out,
                        rmk_size_error_report *report);

/* The same from one error indicator per vertex slot (eta_vertex[nv]): a
 * triangle's indicator is the mean of its three corners' (the indicator of
 * the linear interpolant). Errors as above; NONFINITE and ERROR_NEGATIVE
 * name the vertex in report->index, ERROR_ZERO the triangle whose three
 * corners are all 0. */
int rmk_size_from_vertex_error(const rmk_mesh2 *mesh, const rmk_real *eta_vertex,
                               const rmk_real *h_old_tri, const rmk_size_error_params *params,
                               rmk_real *h_tri_out, rmk_real *h_vertex_out,
                               rmk_size_error_report *report);

#endif /* RMK_SIZE_ERROR_H */
