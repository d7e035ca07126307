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
#include "rmk_math.h"

/* +1 if a, b, c turn counter-clockwise, -1 if clockwise, 0 if collinear.
 * Exact. At most 16 error-free products and 256 error-free sums on the
 * slow path; no loops without a fixed bound; about 400 bytes of stack. */
int rmk_orient2d(const rmk_real *a, const rmk_real *b, const rmk_real *c);

/* Do the closed segments ab and cd meet (a common point, an end on the
 * other segment or an overlap on one line)? Exact: a box test, then the
 * signs of rmk_orient2d. Shared by rmk_mesh2_boundary_crossings and the
 * mover's crossing guard (rmk_bgrid), so both decide the same way. */
bool rmk_segments_meet(const rmk_real *a, const rmk_real *b, const rmk_real *c,
                       const rmk_real *d);

/* Half an ulp of 1 in rmk_real, and Shewchuk's first-stage error bound of
 * the orientation determinant: with left = (ax - cx)(by - cy) and
 * right = (ay - cy)(bx - cx), each difference and product rounded once,
 * |fl(left - right) - exact det| <= RMK_ORIENT2D_ERRBOUND (|left| + |right|)
 * (round to nearest, no overflow or underflow). */
#if RMK_REAL_DOUBLE
#define RMK_PRED_EPS RMK_R(1.1102230246251565e-16)  /* 2^-53 */
#else
#define RMK_PRED_EPS RMK_R(5.9604644775390625e-08)  /* 2^-24 */
#endif
#define RMK_ORIENT2D_ERRBOUND ((RMK_R(3.0) + RMK_R(16.0) * RMK_PRED_EPS) * RMK_PRED_EPS)

/* |x| inside the error bound, where the sign of a zero cannot change a
 * decision (the bound is only compared with): the FPU's one-instruction
 * absolute value (a sign-bit clear in software) where the compiler has it. */
static inline rmk_real rmk_pred_abs(rmk_real x)
{
#if defined(__GNUC__) && RMK_REAL_DOUBLE
    return __builtin_fabs(x);
#elif defined(__GNUC__)
    return __builtin_fabsf(x);
#else
    return rmk_abs(x);
#endif
}

/* The floating-point stage of rmk_orient2d(a, b, c), inline, from the
 * differences acx = a[0] - c[0], acy = a[1] - c[1], bcx = b[0] - c[0],
 * bcy = b[1] - c[1] as rmk_real computes them: +1 or -1 when that is
 * certainly the sign of the exact determinant, 0 when only the exact
 * rmk_orient2d can tell. For loops that test many triangles sharing a
 * point (a vertex's fan: the differences to the shared point are formed
 * once per neighbour); rmk_orient2d starts with the same test. */
static inline int rmk_orient2d_filter(rmk_real acx, rmk_real acy, rmk_real bcx, rmk_real bcy)
{
    rmk_real left = acx * bcy;
    rmk_real right = acy * bcx;
    rmk_real det = left - right;
    rmk_real bound = RMK_ORIENT2D_ERRBOUND * (rmk_pred_abs(left) + rmk_pred_abs(right));
    if (det > bound) {
        return 1;
    }
    if (-det > bound) {
        return -1;
    }
    return 0;
}

/* For counter-clockwise a, b, c: +1 if d is certainly inside their
 * circumcircle, -1 if certainly outside, 0 if rounding cannot tell. */
int rmk_incircle_certain(const rmk_real *a, const rmk_real *b, const rmk_real *c, const rmk_real *d);

#endif /* RMK_PREDICATES_H */
