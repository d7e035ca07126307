/*
 * rmk_size_geom.h - the geometric limits of the wanted element size
 * (DESIGN step 1): boundary curvature and the thickness of thin parts,
 * both read from the signed distance function phi of the domain.
 *
 *   curvature (boundary vertices):  h_curv = 1 / (kappa * n_per_radian),
 *       kappa = |Laplacian phi| by the 5-point stencil;
 *   feature (near the medial axis): h_feat = T / n_layers,
 *       T = the local thickness (2 |phi| on the medial axis) where the unit
 *       gradients of phi at the ends of an edge point against each other;
 *   result: h_v = min(h_v, max(hmin, min(h_curv, h_feat))).
 *
 * docs/size_geometric.md derives the formulas, the finite-difference steps
 * and their error, the medial-axis rule and the measured accuracy.
 *
 * Stencil at a vertex p with step eps = fd_frac * (shortest live edge at p):
 * phi at p, p +- eps e_x, p +- eps e_y: exactly RMK_SIZE_GEOM_PHI_PER_VERTEX
 * evaluations per vertex that lies in a live triangle, none elsewhere. The
 * same five values give the gradient (central differences) and the
 * Laplacian.
 */
#ifndef RMK_SIZE_GEOM_H
#define RMK_SIZE_GEOM_H

#include <stdint.h>
#include <stddef.h>
#include "rmk_config.h"
#include "rmk_status.h"
#include "rmk_arena.h"
#include "rmk_mesh2.h"
#include "rmk_sdf.h"

/* phi evaluations per vertex (centre and four neighbours). */
#define RMK_SIZE_GEOM_PHI_PER_VERTEX 5u

/* Scratch bytes rmk_size_geometric takes from the arena while it runs and
 * returns on every path: five arrays of nv reals (curvature limit, feature
 * limit, the two components of the unit gradient, phi). */
#define RMK_SIZE_GEOM_SCRATCH_BYTES(nv) (5u * RMK_ARENA_ARRAY_BYTES((nv), sizeof(rmk_real)))

/* Which limits to apply (rmk_size_geom_params.limits). */
#define RMK_SIZE_GEOM_CURVATURE 0x1u
#define RMK_SIZE_GEOM_FEATURE   0x2u

/* Default stencil step as a fraction of the shortest edge at a vertex.
 * On a circle of radius R the relative error of kappa is at most
 * 0.375 (eps/R)^2 (truncation) + 4 u (R/eps)^2 (rounding of the five phi
 * values, u = unit roundoff), smallest at eps/R = (10.7 u)^(1/4): 1/35 for
 * float, 1/5400 for double. Where the curvature limit matters the edges
 * are about R/8 (h = R / n_per_radian), so float takes eps = l/4
 * (eps/R ~ 1/32, error ~ 6e-4) and double l/16 (eps/R ~ 1/128, error
 * ~ 2e-5: far below what a size needs, a smaller step buys nothing).
 * See docs/size_geometric.md. */
#if RMK_REAL_DOUBLE
#define RMK_SIZE_GEOM_FD_FRAC_DEFAULT RMK_R(0.0625)
#else
#define RMK_SIZE_GEOM_FD_FRAC_DEFAULT RMK_R(0.25)
#endif

typedef struct rmk_size_geom_params {
    rmk_real n_per_radian; /* elements per radian of boundary arc: > 0, finite */
    rmk_real n_layers;     /* element layers across a thin part: > 0, finite */
    rmk_real hmin;         /* no geometric limit goes below: > 0, finite */
    rmk_real hmax;         /* limits above it are ignored: >= hmin, may be +inf */
    rmk_real fd_frac;      /* stencil step / shortest edge at the vertex: (0, 0.5] */
    rmk_real cos_medial;   /* an edge crosses the medial axis when the unit
                              gradients at its ends have dot < cos_medial:
                              [-1, 1); default -0.5 (angle above 120 deg) */
    rmk_real grad_min;     /* a vertex whose |grad phi| (central differences)
                              is below this has a stencil straddling the
                              medial axis: [0, 1]; default 0.5 */
    unsigned limits;       /* RMK_SIZE_GEOM_CURVATURE | RMK_SIZE_GEOM_FEATURE, not 0 */
    uint8_t skip_flags;    /* vertices with any of these RMK_VF_* bits get no
                              limit and take no part in the feature test;
                              default RMK_VF_CORNER | RMK_VF_FIXED */
} rmk_size_geom_params;

/* Why a call failed (rmk_size_geom_report.fault). */
typedef enum rmk_size_geom_fault {
    RMK_SGF_NONE = 0,
    RMK_SGF_NULL,          /* RMK_E_ARG: a NULL pointer (m, sdf, sdf->phi, p, scratch, h) */
    RMK_SGF_N_PER_RADIAN,  /* RMK_E_ARG: n_per_radian <= 0, NaN or infinite */
    RMK_SGF_N_LAYERS,      /* RMK_E_ARG: n_layers <= 0, NaN or infinite */
    RMK_SGF_HMIN,          /* RMK_E_ARG: hmin <= 0, NaN or infinite */
    RMK_SGF_HMAX,          /* RMK_E_ARG: hmax < hmin or NaN */
    RMK_SGF_FD_FRAC,       /* RMK_E_ARG: fd_frac outside (0, 0.5] or NaN */
    RMK_SGF_COS_MEDIAL,    /* RMK_E_ARG: cos_medial outside [-1, 1) or NaN */
    RMK_SGF_GRAD_MIN,      /* RMK_E_ARG: grad_min outside [0, 1] or NaN */
    RMK_SGF_LIMITS,        /* RMK_E_ARG: limits is 0 or has unknown bits */
    RMK_SGF_MESH,          /* RMK_E_INVALID: counts, a corner or adj out of range, or a
                              live triangle names a deleted vertex (`vertex`: the triangle) */
    RMK_SGF_H_IN,          /* h_inout[vertex] is NaN (RMK_E_NONFINITE) or <= 0 (RMK_E_ARG) */
    RMK_SGF_STEP,          /* RMK_E_RANGE: the stencil step vanishes in rmk_real at `vertex` */
    RMK_SGF_PHI            /* RMK_E_NONFINITE: phi (or a difference of it) is NaN or
                              infinite at a stencil point of `vertex` */
} rmk_size_geom_fault;

typedef struct rmk_size_geom_report {
    rmk_size_geom_fault fault; /* RMK_SGF_NONE on success */
    size_t vertex;             /* where the fault was found (vertex or triangle), else 0 */
    size_t lowered;            /* vertices whose h decreased */
    size_t lowered_curvature;  /* vertices where max(hmin, h_curv) < h_in */
    size_t lowered_feature;    /* vertices where max(hmin, h_feat) < h_in */
    size_t clamped;            /* vertices where a limit below hmin was raised to hmin and lowered h */
    size_t kinks;              /* boundary vertices whose |Laplacian| * eps >= 1 (a corner the
                                  flags do not mark): h_curv = hmin there */
    size_t skipped;            /* live vertices left alone because of skip_flags */
    size_t medial_vertices;    /* vertices with |grad phi| < grad_min */
    size_t medial_edges;       /* edges whose unit gradients differ by more than the threshold */
    size_t phi_evals;          /* calls of sdf->phi */
} rmk_size_geom_report;

/* The stencil at one point. */
typedef struct rmk_size_geom_point {
    rmk_real phi;       /* phi(p) */
    rmk_real grad[2];   /* central differences */
    rmk_real laplacian; /* 5-point stencil (steps as rounded in rmk_real) */
} rmk_size_geom_point;

/* Fills *p with the defaults: n_per_radian 4, n_layers 2, hmin RMK_REAL_MIN
 * (set your own: it is in the mesh's length unit), hmax RMK_REAL_MAX,
 * fd_frac RMK_SIZE_GEOM_FD_FRAC_DEFAULT, cos_medial -0.5, grad_min 0.5,
 * both limits, skip_flags RMK_VF_CORNER | RMK_VF_FIXED.
 * Errors: RMK_E_ARG (p NULL). */
int rmk_size_geom_params_default(rmk_size_geom_params *p);

/* Evaluates phi at p and p +- eps e_x, p +- eps e_y (5 calls, in that
 * order) and gives the value, gradient and Laplacian. The steps actually
 * used are fl(x + eps) - x etc., so rounding of the coordinates does not
 * bias the differences. Writes *out only on success.
 * Errors: RMK_E_ARG (NULL, eps <= 0 or not finite, p not finite),
 * RMK_E_RANGE (a step vanishes: eps below half an ulp of p),
 * RMK_E_NONFINITE (phi or a difference not finite). */
int rmk_size_geom_stencil(const rmk_sdf *sdf, const rmk_real p[2], rmk_real eps,
                          rmk_size_geom_point *out);

/* Lowers h_inout[v] (nv = m->nv entries; m->h may be passed) by the
 * geometric limits at every live vertex that lies in a live triangle:
 *   h_v = min(h_v, max(hmin, min(h_curv(v), h_feat(v)))),
 * limits above hmax count as none. h never increases; an input below hmin
 * stays as it is. Deleted vertices and vertices in no live triangle are
 * neither read nor written; dead triangles (tri[3t] == RMK_NONE) are
 * skipped.
 *   h_curv (boundary vertices, RMK_VF_BOUNDARY, not skipped, with
 *     |phi| <= the shortest edge at the vertex: a mesh boundary away from
 *     phi = 0, such as a cut, gets none): kappa = |Laplacian|; kappa below the rounding noise 32 RMK_REAL_EPSILON S /
 *     eps^2 (S = max(|x|, |y|, |phi|)) gives no limit; kappa * eps >= 1 is
 *     a kink: h_curv = hmin (counted in kinks).
 *   h_feat: an edge (v, w) whose unit gradients have dot < cos_medial gives
 *     both ends T / n_layers with T = |phi_v| + |phi_w| +
 *     max(0, (x_v - x_w) . (g_v - g_w) / 2) (exact for a slab); a vertex
 *     with |grad| < grad_min gives itself and its neighbours
 *     2 |phi_v| / n_layers.
 * Work: RMK_SIZE_GEOM_PHI_PER_VERTEX phi calls per such vertex, plus
 * O(nv + nt) arithmetic (one pass over the triangles for the edge lengths,
 * one over the vertices for the stencils, one over the edges for the
 * feature test, one over the vertices to write).
 * Memory: RMK_SIZE_GEOM_SCRATCH_BYTES(m->nv) from `scratch`, returned on
 * every path. Nothing is written to h_inout before everything is computed:
 * on error h_inout and the mesh are untouched.
 * `rep` may be NULL; when given it is written on every return: on success
 * the counts and fault RMK_SGF_NONE, on error the fault and where it was
 * found (counts 0).
 * Errors, checked in this order: RMK_E_ARG (NULL; bad parameter, see
 * rmk_size_geom_fault), RMK_E_INVALID (mesh out of range), RMK_E_NOMEM
 * (scratch too small; nothing taken), RMK_E_NONFINITE / RMK_E_ARG (h_inout
 * NaN / <= 0 at a live vertex, the lowest such index), RMK_E_RANGE and
 * RMK_E_NONFINITE (stencil, the lowest vertex index where it happens). */
int rmk_size_geometric(const rmk_mesh2 *m, const rmk_sdf *sdf, const rmk_size_geom_params *p,
                       rmk_arena *scratch, rmk_real *h_inout, rmk_size_geom_report *rep);

#endif /* RMK_SIZE_GEOM_H */
