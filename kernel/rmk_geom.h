/*
 * rmk_geom.h - implicit geometry as data: signed distance primitives and
 * their unions, differences and intersections, evaluated by rmk itself.
 *
 * A geometry is a flat array of nodes in postfix order (operands before
 * their operator), owned by the caller:
 *
 *     rmk_geom_node nodes[3];
 *     rmk_geom g;
 *     rmk_geom_init(&g, nodes, 3);
 *     rmk_geom_add_box(&g, -1, -1, 1, 1);         node 0
 *     rmk_geom_add_circle(&g, 0, 0, 0.5);         node 1
 *     rmk_geom_add_op(&g, RMK_GEOM_DIFFERENCE);   node 2 = node 0 minus node 1
 *     rmk_geom_finish(&g, NULL);
 *     rmk_geom_sdf(&g, &sdf);                     plugs into rmk_sdf
 *
 * Evaluation is one forward pass over the nodes with a value stack of
 * RMK_GEOM_MAX_DEPTH reals on the C stack: a primitive pushes its phi, an
 * operator pops two and pushes one. No recursion, no mutable state, so
 * rmk_geom_phi is reentrant. The builder tracks the stack depth, so every
 * finished geometry evaluates without underflow or overflow.
 *
 * Signs: phi < 0 inside, > 0 outside. CSG (as DistMesh):
 *   union A | B        = min(phi_A, phi_B)
 *   difference A \ B   = max(phi_A, -phi_B)
 *   intersection A & B = max(phi_A, phi_B)
 * The zero set and the sign are exact. The value is the true distance
 * outside a union and inside an intersection or difference (when the
 * operands are distances); elsewhere |phi| is a lower bound of the
 * distance (see docs/geometry.md).
 *
 * Changing parameters at run time (a moving part). Between calls the
 * caller may write any numeric field of a node (centres, radii, semi-axes,
 * rotation, the polygon's vertex coordinates in its own array) without
 * rebuilding, as long as the new values keep the rules the builder checks:
 * finite, sizes > 0 (capsule radius >= 0), rotation (c, s) of unit length
 * within RMK_GEOM_ROT_TOL, a polygon still simple. rmk_geom_validate
 * re-checks all of that without changing anything. Never change a node's
 * kind, the node count, or a polygon's pointer or vertex count: that is a
 * new geometry (rebuild it). Evaluation never reads outside the node array
 * and never divides by zero even if these rules are broken, but phi is
 * then meaningless.
 */
#ifndef RMK_GEOM_H
#define RMK_GEOM_H

#include <stdint.h>
#include <stddef.h>
#include <stdbool.h>
#include "rmk_config.h"
#include "rmk_status.h"
#include "rmk_sdf.h"

/* Largest number of values on the evaluation stack (compile-time; the
 * stack costs RMK_GEOM_MAX_DEPTH reals of C stack in rmk_geom_phi and 4x
 * that in rmk_geom_bbox). A left-deep chain "A B op C op D op ..." needs
 * depth 2 whatever its length. */
#define RMK_GEOM_MAX_DEPTH 16u

/* |c^2 + s^2 - 1| allowed for a rotation (c, s). */
#define RMK_GEOM_ROT_TOL (RMK_R(64.0) * RMK_REAL_EPSILON)

/* Ellipse distance: hard cap on the steps of its safeguarded Newton
 * iteration (each step a Newton step, or a bisection step where Newton
 * would leave the bracket). Typical points take 2-3 steps; the measured
 * maximum is 19 (float) / 10 (double), at the evolute's cusp
 * (docs/geometry.md). The cap is what bisection alone would need. */
#if RMK_REAL_DOUBLE
#define RMK_GEOM_ELLIPSE_ITERS 72u
#else
#define RMK_GEOM_ELLIPSE_ITERS 40u
#endif
/* The iteration stops after a step below this fraction of w: about
 * sqrt(eps), since the error left after a Newton step is of the order of
 * the square of the step (measured: the result stays within 2.6 ulp of
 * the scale, as with a tighter stop). */
#if RMK_REAL_DOUBLE
#define RMK_GEOM_ELLIPSE_STOP RMK_R(1.4901161193847656e-08) /* 2^-26 */
#else
#define RMK_GEOM_ELLIPSE_STOP RMK_R(2.44140625e-04) /* 2^-12 */
#endif

/* rmk_geom_eval / rmk_geom_eval_grad leave out an ellipse whose operator
 * keeps its left operand whatever the ellipse's value within bounds of
 * it (d - max(a, b) <= phi <= d - min(a, b), d the distance to its
 * centre) widened by this fraction of d + max(a, b) + |left value|, over
 * 3,000 times the iteration's largest measured error (2.6 ulp in float
 * of the scale max(a, b, |x|, |y|) <= d + max(a, b); docs/geometry.md),
 * so the operator's result is the one the full evaluation gives, bit for
 * bit. */
#define RMK_GEOM_KEEP_MARGIN RMK_R(0.0009765625) /* 2^-10 */

/* Corners (rmk_geom_corner_fn): a polygon vertex is a corner where the
 * polygon turns by more than RMK_GEOM_CORNER_DEG degrees;
 * RMK_GEOM_CORNER_COS2 = cos^2 of that angle. A corner lies on the
 * boundary if |phi| <= RMK_GEOM_CORNER_TOL times the geometry's scale. */
#define RMK_GEOM_CORNER_DEG 10
#define RMK_GEOM_CORNER_COS2 RMK_R(0.96984631039295421) /* cos^2(10 deg) = (1 + cos 20 deg) / 2 */
#define RMK_GEOM_CORNER_TOL (RMK_R(64.0) * RMK_REAL_EPSILON)

/* Largest |angle| rmk_geom_sincos accepts (radians). */
#define RMK_GEOM_ANGLE_MAX RMK_R(1024.0)

typedef enum rmk_geom_kind {
    RMK_GEOM_CIRCLE = 1,     /* |p - c| - r */
    RMK_GEOM_ELLIPSE = 2,    /* exact signed distance (safeguarded Newton, capped) */
    RMK_GEOM_BOX = 3,        /* rectangle, optionally rotated: exact */
    RMK_GEOM_POLYGON = 4,    /* simple polygon: exact distance, exact sign */
    RMK_GEOM_CAPSULE = 5,    /* distance to an open polyline minus r >= 0 */
    RMK_GEOM_NACA4 = 6,      /* symmetric NACA 4-digit airfoil, DistMesh's implicit function (not a distance) */
    RMK_GEOM_UNION = 16,
    RMK_GEOM_DIFFERENCE = 17,  /* (second-to-last value) minus (last value) */
    RMK_GEOM_INTERSECTION = 18
} rmk_geom_kind;

/* Rotations are (c, s) = (cos t, sin t): the shape's local x axis points
 * along (c, s). Axis-aligned: c = 1, s = 0. rmk_geom_sincos computes them. */
typedef struct rmk_geom_circle { rmk_real cx, cy, r; } rmk_geom_circle;
/* Semi-axis a along the local x axis, b along local y; a, b > 0. */
typedef struct rmk_geom_ellipse { rmk_real cx, cy, a, b, c, s; } rmk_geom_ellipse;
/* Centre, half-widths hx, hy > 0 along local x and y, rotation. */
typedef struct rmk_geom_box { rmk_real cx, cy, hx, hy, c, s; } rmk_geom_box;
/* xy[2n] = x0 y0 x1 y1 ..., n >= 3, closed implicitly, either orientation.
 * The array stays the caller's: rmk reads it at every evaluation. */
typedef struct rmk_geom_polygon { const rmk_real *xy; size_t n; } rmk_geom_polygon;
/* Open polyline xy[2n], n >= 2, and radius r >= 0 (r = 0: the unsigned
 * distance to the polyline, an empty domain but a useful size input). */
typedef struct rmk_geom_capsule { const rmk_real *xy; size_t n; rmk_real r; } rmk_geom_capsule;
/* Leading edge (x0, y0), chord length > 0 along (c, s), thickness t as a
 * fraction of the chord, 0 < t <= 1 (NACA0012: t = 0.12). */
typedef struct rmk_geom_naca4 { rmk_real x0, y0, chord, t, c, s; } rmk_geom_naca4;

typedef struct rmk_geom_node {
    rmk_geom_kind kind;
    /* cppcheck-suppress misra-c2012-19.2 ; a tagged union: the members are the parameters of the
     * node kind, selected by kind, never punned */
    union {
        rmk_geom_circle circle;
        rmk_geom_ellipse ellipse;
        rmk_geom_box box;
        rmk_geom_polygon polygon;
        rmk_geom_capsule capsule;
        rmk_geom_naca4 naca4;
    /* cppcheck-suppress misra-c2012-19.2 ; see the union above */
    } u; /* unused for the operators */
} rmk_geom_node;

typedef struct rmk_geom {
    rmk_geom_node *node; /* [capacity], postfix order, caller-owned */
    size_t capacity;
    size_t n;            /* nodes in use: the k-th successful add is node k-1 */
    unsigned depth;      /* values the nodes [0, n) leave on the stack */
    bool ready;          /* rmk_geom_finish succeeded (cleared by any add) */
} rmk_geom;

/* Makes g an empty geometry over nodes[capacity]. Errors: RMK_E_ARG
 * (NULL, capacity 0). A caller may also fill nodes[] directly, set g->n
 * and call rmk_geom_finish, which checks everything. */
int rmk_geom_init(rmk_geom *g, rmk_geom_node *nodes, size_t capacity);

/* Each add appends one node after checking it; on error g is unchanged.
 * Common errors: RMK_E_ARG (NULL), RMK_E_CAPACITY (no free node),
 * RMK_E_NONFINITE (a NaN or infinite number), RMK_E_GEOM_PARAM (a size
 * <= 0, box x0 >= x1 or y0 >= y1, rotation not unit, t outside (0, 1]),
 * RMK_E_GEOM_TREE (a primitive would push beyond RMK_GEOM_MAX_DEPTH). */
int rmk_geom_add_circle(rmk_geom *g, rmk_real cx, rmk_real cy, rmk_real r);
int rmk_geom_add_ellipse(rmk_geom *g, rmk_real cx, rmk_real cy, rmk_real a, rmk_real b,
                         rmk_real c, rmk_real s);
/* Axis-aligned [x0, x1] x [y0, y1]. */
int rmk_geom_add_box(rmk_geom *g, rmk_real x0, rmk_real y0, rmk_real x1, rmk_real y1);
int rmk_geom_add_rotated_box(rmk_geom *g, rmk_real cx, rmk_real cy, rmk_real hx, rmk_real hy,
                             rmk_real c, rmk_real s);
/* Also RMK_E_GEOM_VERTICES (n < 3) and RMK_E_DEGENERATE (two consecutive
 * vertices equal, or the polygon is not simple: two edges touch or cross,
 * decided exactly with rmk_orient2d). Checking simplicity takes
 * n (n - 3) / 2 segment pairs. The array xy is kept, not copied. */
int rmk_geom_add_polygon(rmk_geom *g, const rmk_real *xy, size_t n);
/* Also RMK_E_GEOM_VERTICES (n < 2), RMK_E_DEGENERATE (two consecutive
 * points equal), RMK_E_GEOM_PARAM (r < 0). */
int rmk_geom_add_capsule(rmk_geom *g, const rmk_real *xy, size_t n, rmk_real r);
int rmk_geom_add_naca4(rmk_geom *g, rmk_real x0, rmk_real y0, rmk_real chord, rmk_real t,
                       rmk_real c, rmk_real s);
/* kind: RMK_GEOM_UNION, _DIFFERENCE or _INTERSECTION (else RMK_E_ARG).
 * RMK_E_GEOM_TREE if fewer than two values are on the stack. */
int rmk_geom_add_op(rmk_geom *g, rmk_geom_kind kind);

/* Checks every node (as the adds do) and the structure: the program
 * leaves exactly one value and never needs more than RMK_GEOM_MAX_DEPTH.
 * On error *bad_node (may be NULL) is the first faulty node (n for "more
 * than one value left") and g is unchanged. Errors: those of the adds,
 * RMK_E_GEOM_TREE. Time O(n + sum of polygon n^2). validate changes
 * nothing; finish also sets g->depth and g->ready. */
int rmk_geom_validate(const rmk_geom *g, size_t *bad_node);
int rmk_geom_finish(rmk_geom *g, size_t *bad_node);

/* phi of a finished geometry (ctx = the rmk_geom *), matching rmk_sdf_fn.
 * Time: O(number of nodes + polygon/capsule vertices), the ellipse at most
 * RMK_GEOM_ELLIPSE_ITERS steps (typically 2-3). */
rmk_real rmk_geom_phi(const rmk_real p[2], void *ctx);
rmk_real rmk_geom_eval(const rmk_geom *g, const rmk_real p[2]);
/* phi of one primitive node (RMK_REAL_MAX for an operator). */
rmk_real rmk_geom_node_phi(const rmk_geom_node *nd, const rmk_real p[2]);

/* phi and its gradient in one pass (rmk_sdf_grad_fn; ctx = the finished
 * const rmk_geom *). The returned phi is rmk_geom_phi's at p bit for bit
 * (the same operations; the gradient is computed beside them), grad =
 * grad phi, always finite, written on every call:
 *   circle     (p - c) / |p - c|; at the centre (1, 0)
 *   ellipse    the outward normal at the nearest point X that the Newton
 *              iteration finds (= (P - X) / phi), also on the ellipse; at
 *              the centre (0, +-1) towards the nearer vertex (a circle:
 *              (1, 0) in its frame)
 *   box        outside from the nearest point, inside the outward normal
 *              of the nearer side (the x side on the diagonal)
 *   polygon    of the first nearest edge: its outward normal where the
 *              nearest point is inside the edge, (p - V) / |p - V|
 *              (negated inside) where it is a vertex V; at V itself the
 *              sum of the two edges' outward normals, normalised
 *   capsule    of the first nearest segment: its normal on p's side, or
 *              (p - V) / |p - V| at an end point V; on the polyline the
 *              segment's left normal
 *   NACA4      the exact gradient of its polynomial (not unit length)
 * rotated back to world axes; unit length within a few eps but for the
 * airfoil. CSG: the gradient of the operand whose value the min / max
 * keeps (negated for a difference's right operand); on a tie, the left
 * operand's. On a medial axis, a kink or a corner: one of the one-sided
 * gradients, chosen as stated. A NaN coordinate gives the phi rmk_geom_phi
 * gives and some finite unit vector. Same cost bound as rmk_geom_phi;
 * stack: 3 RMK_GEOM_MAX_DEPTH reals. Bit-identical across targets. */
rmk_real rmk_geom_phi_grad(const rmk_real p[2], rmk_real g[2], void *ctx);
rmk_real rmk_geom_eval_grad(const rmk_geom *g, const rmk_real p[2], rmk_real grad[2]);
/* phi and gradient of one primitive node (RMK_REAL_MAX and (1, 0) for an
 * operator). */
rmk_real rmk_geom_node_phi_grad(const rmk_geom_node *nd, const rmk_real p[2], rmk_real g[2]);

/* Signed distance from (x, y) to the ellipse (x/a)^2 + (y/b)^2 = 1 (axes
 * along x and y, centre at the origin; a, b > 0 and x, y finite, not
 * checked): the function RMK_GEOM_ELLIPSE nodes evaluate in their own
 * frame. *steps (may be NULL) = iterations taken, 0 for the closed forms
 * (a point on an axis or exactly on the ellipse), at most
 * RMK_GEOM_ELLIPSE_ITERS. For tests and benchmarks; pure. */
rmk_real rmk_geom_ellipse_dist(rmk_real a, rmk_real b, rmk_real x, rmk_real y, unsigned *steps);

/* sdf = { rmk_geom_phi, g }. Errors: RMK_E_ARG (NULL), RMK_E_GEOM_TREE
 * (not finished). */
int rmk_geom_sdf(rmk_geom *g, rmk_sdf *sdf);

/* Corners of a geometry, for moving corner vertices (rmk_corner_fn of
 * rmk_move.h; ctx = the finished const rmk_geom *).
 *
 * Candidates: the 4 corners of every box (rotated ones too), the vertices
 * of every polygon where it turns by more than RMK_GEOM_CORNER_DEG
 * degrees (either way), the trailing edge (x0, y0) + chord (c, s) of
 * every airfoil. Circles, ellipses and capsules have none. A candidate
 * counts only if it lies on the boundary of the whole description:
 * |rmk_geom_eval(g, corner)| <= RMK_GEOM_CORNER_TOL S, where S is the
 * largest |x| + |y| of a centre or vertex plus the size of its primitive
 * over all nodes (so a box corner inside another shape, or cut away by a
 * difference, is ignored). Corners made by CSG where two boundaries cross
 * are not candidates.
 *
 * *found = true and out = the counting corner nearest to p within
 * distance radius (|corner - p|^2 <= radius^2; of equally near ones, the
 * first in node order, boxes' corners counter-clockwise from (-hx, -hy),
 * polygon vertices in their order), else *found = false and out is
 * untouched. Pure, no recursion, bit-identical across targets.
 * Work: one pass over the candidates; one rmk_geom_eval for each that is
 * within the radius and nearer than the best so far; at the first such,
 * one pass over the nodes and polygon/capsule points for S. A caller who
 * moves a part edits the node's numbers as for phi (see the top of this
 * file; rmk_geom_finish or rmk_geom_validate re-checks them).
 * Errors (nothing written): RMK_E_ARG (a NULL pointer, g not finished by
 * rmk_geom_finish, or radius <= 0), RMK_E_NONFINITE (a coordinate of p or
 * radius NaN or infinite). */
int rmk_geom_corner_fn(const rmk_real p[2], rmk_real radius, rmk_real out[2], bool *found,
                       void *ctx);

/* box[4] = xmin, ymin, xmax, ymax containing every point with phi <= 0:
 * primitives' boxes (exact for circle, ellipse, box, polygon, capsule; the
 * airfoil's is [0, chord] x [-0.6 t chord, 0.6 t chord] rotated) combined
 * by union = box union, intersection = box intersection, difference = box
 * of the left operand. An empty intersection gives xmin > xmax or
 * ymin > ymax. Errors: RMK_E_ARG, RMK_E_GEOM_TREE (not finished). */
int rmk_geom_bbox(const rmk_geom *g, rmk_real box[4]);

/* Squared distance from p to the segment [a, b], with the feature that is
 * nearest: 0 = a, 1 = the open segment, 2 = b. The formula (shared by the
 * polygon, the capsule and the mesh-boundary SDF, see docs/geometry.md):
 *   e = b - a, w = p - a, dot = w.e, len2 = e.e;
 *   dot <= 0 or len2 == 0: |w|^2;  dot >= len2: |p - b|^2;
 *   else t = dot / len2 and |w - t e|^2. */
rmk_real rmk_geom_seg_dist2(const rmk_real p[2], const rmk_real a[2], const rmk_real b[2],
                            unsigned *feature);

/* sin and cos of |angle| <= RMK_GEOM_ANGLE_MAX without libc: Cody-Waite
 * reduction by pi/2 (three-part constant, exact first two products) and
 * Taylor polynomials on [-pi/4, pi/4] (degree 17/16 for double, 9/10 for
 * float); measured error at most 1.5 ulp (double) / 1.4 ulp (float).
 * Errors: RMK_E_ARG (NULL), RMK_E_NONFINITE,
 * RMK_E_RANGE (|angle| too large); outputs untouched on error. */
int rmk_geom_sincos(rmk_real angle, rmk_real *s, rmk_real *c);

#endif /* RMK_GEOM_H */
