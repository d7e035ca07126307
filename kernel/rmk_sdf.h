/*
 * rmk_sdf.h - the domain as a signed distance function.
 *
 * phi(p) < 0 inside the domain, 0 on its boundary, > 0 outside, and
 * |grad phi| = 1 near the boundary (a true distance, or close to one).
 * For now the domain is a callback; the geometry issue adds descriptions
 * as data (circles, polygons, their unions ...) evaluated by rmk itself
 * that plug into the same type.
 */
#ifndef RMK_SDF_H
#define RMK_SDF_H

#include "rmk_config.h"

/* Must be a pure function of (p, ctx), return a finite value for every
 * finite p and take bounded time. */
typedef rmk_real (*rmk_sdf_fn)(const rmk_real p[2], void *ctx);

/* phi and its gradient at p in one call, for the same domain as a phi
 * function: returns phi(p) (the same value the phi function gives, bit for
 * bit) and writes grad phi at p into g (finite; where phi has no gradient,
 * on a medial axis or a corner, one of the one-sided ones). Optional: code
 * that projects onto phi = 0 uses it where given (one call per Newton step
 * instead of difference quotients), else differences of phi. Same rules
 * as rmk_sdf_fn: pure, finite for finite p, bounded time. */
typedef rmk_real (*rmk_sdf_grad_fn)(const rmk_real p[2], rmk_real g[2], void *ctx);

typedef struct rmk_sdf {
    rmk_sdf_fn phi;
    void *ctx;
} rmk_sdf;

#endif /* RMK_SDF_H */
