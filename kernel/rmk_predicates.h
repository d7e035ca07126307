/*
 * rmk_predicates.h - geometric predicates that decide topology.
 *
 * rmk_orient2d is exact: its sign is the sign of the true determinant of
 * the rmk_real inputs, so "this triangle is counter-clockwise" never
 * depends on rounding. A floating-point filter answers almost every call;
 * only nearly collinear points take the exact path (expansion arithmetic
 * after Shewchuk: error-free sums and products in rmk_real itself, no wider
 * type, so float targets need no double).
 *
 * rmk_incircle_certain is filtered but never guessed: it answers +1 or -1
 * only when the floating-point value is farther from 0 than its proven
 * error bound, and 0 ("cannot tell") otherwise. A flip taken only on a
 * certain +1 can never be undone by the same test (the flipped pair's true
 * determinant has the opposite sign), so Delaunay flipping terminates
 * without exact in-circle arithmetic. See docs/predicates.md.
 *
 * Validity: round-to-nearest IEEE arithmetic without overflow. Inputs within
 * RMK_MESH2_COORD_MAX keep every intermediate finite. Exactness of
 * rmk_orient2d also needs the products of coordinate differences to stay
 * above the underflow threshold (about 1e-30 for float, 1e-290 for double)
 * or be zero; points that close together are below any meshing resolution.
 */
#ifndef RMK_PREDICATES_H
#define RMK_PREDICATES_H

#include "rmk_config.h"

/* +1 if a, b, c turn counter-clockwise, -1 if clockwise, 0 if collinear.
 * Exact. At most 16 error-free products and 256 error-free sums on the
 * slow path; no loops without a fixed bound; about 400 bytes of stack. */
int rmk_orient2d(const rmk_real *a, const rmk_real *b, const rmk_real *c);

/* For counter-clockwise a, b, c: +1 if d is certainly inside their
 * circumcircle, -1 if certainly outside, 0 if rounding cannot tell. */
int rmk_incircle_certain(const rmk_real *a, const rmk_real *b, const rmk_real *c, const rmk_real *d);

#endif /* RMK_PREDICATES_H */
