/* rmk_geom.c - implicit geometry as data (see rmk_geom.h, docs/geometry.md). */
#include "rmk_geom.h"
#include "rmk_math.h"
#include "rmk_predicates.h"

#define R0 RMK_R(0.0)
#define R1 RMK_R(1.0)

/* ------------------------------------------------------------ helpers */

static bool fin2(rmk_real a, rmk_real b) { return rmk_isfinite(a) && rmk_isfinite(b); }

static int check_rotation(rmk_real c, rmk_real s)
{
    if (!fin2(c, s)) {
        return RMK_E_NONFINITE;
    }
    if (rmk_abs(c * c + s * s - R1) > RMK_GEOM_ROT_TOL) {
        return RMK_E_GEOM_PARAM;
    }
    return RMK_OK;
}

/* Local coordinates of p in a frame at (ox, oy) with x axis (c, s). */
static void to_local(const rmk_real p[2], rmk_real ox, rmk_real oy, rmk_real c, rmk_real s,
                     rmk_real *lx, rmk_real *ly)
{
    rmk_real dx = p[0] - ox;
    rmk_real dy = p[1] - oy;
    *lx = c * dx + s * dy;
    *ly = c * dy - s * dx;
}

/* The body of rmk_geom_seg_dist2, inlined into the polygon and capsule
 * loops (the call and the feature test cost about a quarter of an edge). */
static inline rmk_real seg_dist2(const rmk_real p[2], const rmk_real a[2], const rmk_real b[2],
                                 unsigned *feature)
{
    rmk_real ex = b[0] - a[0];
    rmk_real ey = b[1] - a[1];
    rmk_real wx = p[0] - a[0];
    rmk_real wy = p[1] - a[1];
    rmk_real dot = wx * ex + wy * ey;
    rmk_real len2 = ex * ex + ey * ey;
    rmk_real dx;
    rmk_real dy;
    unsigned f;
    if (dot <= R0 || len2 == R0) {
        dx = wx;
        dy = wy;
        f = 0u;
    } else if (dot >= len2) {
        dx = p[0] - b[0];
        dy = p[1] - b[1];
        f = 2u;
    } else {
        rmk_real t = dot / len2;
        dx = wx - t * ex;
        dy = wy - t * ey;
        f = 1u;
    }
    if (feature != NULL) {
        *feature = f;
    }
    return dx * dx + dy * dy;
}

/* seg_dist2 with the feature always and the vector (*ox, *oy) = p minus
 * the nearest point, whose squared length it returns: the same operations
 * in the same order, so the same bits (the gradient entry points use it;
 * a separate copy so that seg_dist2 stays as cheap for phi; the tests
 * compare the results bit for bit). */
static inline rmk_real seg_vec(const rmk_real p[2], const rmk_real a[2], const rmk_real b[2],
                               unsigned *feature, rmk_real *ox, rmk_real *oy)
{
    rmk_real ex = b[0] - a[0];
    rmk_real ey = b[1] - a[1];
    rmk_real wx = p[0] - a[0];
    rmk_real wy = p[1] - a[1];
    rmk_real dot = wx * ex + wy * ey;
    rmk_real len2 = ex * ex + ey * ey;
    rmk_real dx;
    rmk_real dy;
    if (dot <= R0 || len2 == R0) {
        dx = wx;
        dy = wy;
        *feature = 0u;
    } else if (dot >= len2) {
        dx = p[0] - b[0];
        dy = p[1] - b[1];
        *feature = 2u;
    } else {
        rmk_real t = dot / len2;
        dx = wx - t * ex;
        dy = wy - t * ey;
        *feature = 1u;
    }
    *ox = dx;
    *oy = dy;
    return dx * dx + dy * dy;
}

rmk_real rmk_geom_seg_dist2(const rmk_real p[2], const rmk_real a[2], const rmk_real b[2],
                            unsigned *feature)
{
    return seg_dist2(p, a, b, feature);
}

/* Do the closed segments [a, b] and [c, d] share a point? Exact. */
static bool on_segment(const rmk_real *a, const rmk_real *b, const rmk_real *q)
{
    /* q is collinear with a, b: inside their bounding box? */
    return rmk_min(a[0], b[0]) <= q[0] && q[0] <= rmk_max(a[0], b[0]) &&
           rmk_min(a[1], b[1]) <= q[1] && q[1] <= rmk_max(a[1], b[1]);
}

static bool segments_touch(const rmk_real *a, const rmk_real *b, const rmk_real *c,
                           const rmk_real *d)
{
    int o1 = rmk_orient2d(a, b, c);
    int o2 = rmk_orient2d(a, b, d);
    int o3 = rmk_orient2d(c, d, a);
    int o4 = rmk_orient2d(c, d, b);
    if (o1 * o2 < 0 && o3 * o4 < 0) {
        return true;
    }
    return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) ||
           (o3 == 0 && on_segment(c, d, a)) || (o4 == 0 && on_segment(c, d, b));
}

static int check_points(const rmk_real *xy, size_t n)
{
    size_t i;
    for (i = 0u; i < n; i++) { /* bound: n points */
        if (!fin2(xy[2u * i], xy[2u * i + 1u])) {
            return RMK_E_NONFINITE;
        }
    }
    for (i = 0u; i + 1u < n; i++) { /* bound: n - 1 consecutive pairs */
        if (xy[2u * i] == xy[2u * i + 2u] && xy[2u * i + 1u] == xy[2u * i + 3u]) {
            return RMK_E_DEGENERATE;
        }
    }
    return RMK_OK;
}

static int check_polygon(const rmk_real *xy, size_t n)
{
    size_t i;
    size_t j;
    int st;
    if (xy == NULL) {
        return RMK_E_ARG;
    }
    if (n < 3u) {
        return RMK_E_GEOM_VERTICES;
    }
    st = check_points(xy, n);
    if (st != RMK_OK) {
        return st;
    }
    if (xy[0] == xy[2u * (n - 1u)] && xy[1] == xy[2u * (n - 1u) + 1u]) {
        return RMK_E_DEGENERATE; /* closing edge of length 0 */
    }
    /* Adjacent edges (a, b), (b, c) overlap iff collinear and folding back. */
    for (i = 0u; i < n; i++) { /* bound: n vertices */
        const rmk_real *a = xy + 2u * ((i + n - 1u) % n);
        const rmk_real *b = xy + 2u * i;
        const rmk_real *c = xy + 2u * ((i + 1u) % n);
        if (rmk_orient2d(a, b, c) == 0 &&
            (b[0] - a[0]) * (c[0] - b[0]) + (b[1] - a[1]) * (c[1] - b[1]) < R0) {
            return RMK_E_DEGENERATE;
        }
    }
    /* Non-adjacent edges must not share a point; bound: n (n - 3) / 2 pairs. */
    for (i = 0u; i < n; i++) {
        for (j = i + 2u; j < n; j++) { /* bound: n - i - 2 later edges */
            if (i == 0u && j == n - 1u) {
                continue; /* adjacent through the closing edge */
            }
            if (segments_touch(xy + 2u * i, xy + 2u * ((i + 1u) % n), xy + 2u * j,
                               xy + 2u * ((j + 1u) % n))) {
                return RMK_E_DEGENERATE;
            }
        }
    }
    return RMK_OK;
}

static bool is_op(rmk_geom_kind k)
{
    return k == RMK_GEOM_UNION || k == RMK_GEOM_DIFFERENCE || k == RMK_GEOM_INTERSECTION;
}

static int check_node(const rmk_geom_node *nd)
{
    int st;
    switch (nd->kind) {
    case RMK_GEOM_CIRCLE: {
        const rmk_geom_circle *c = &nd->u.circle;
        if (!fin2(c->cx, c->cy) || !rmk_isfinite(c->r)) {
            return RMK_E_NONFINITE;
        }
        return c->r > R0 ? RMK_OK : RMK_E_GEOM_PARAM;
    }
    case RMK_GEOM_ELLIPSE: {
        const rmk_geom_ellipse *e = &nd->u.ellipse;
        if (!fin2(e->cx, e->cy) || !fin2(e->a, e->b)) {
            return RMK_E_NONFINITE;
        }
        st = check_rotation(e->c, e->s);
        if (st != RMK_OK) {
            return st;
        }
        return (e->a > R0 && e->b > R0) ? RMK_OK : RMK_E_GEOM_PARAM;
    }
    case RMK_GEOM_BOX: {
        const rmk_geom_box *b = &nd->u.box;
        if (!fin2(b->cx, b->cy) || !fin2(b->hx, b->hy)) {
            return RMK_E_NONFINITE;
        }
        st = check_rotation(b->c, b->s);
        if (st != RMK_OK) {
            return st;
        }
        return (b->hx > R0 && b->hy > R0) ? RMK_OK : RMK_E_GEOM_PARAM;
    }
    case RMK_GEOM_POLYGON:
        return check_polygon(nd->u.polygon.xy, nd->u.polygon.n);
    case RMK_GEOM_CAPSULE: {
        const rmk_geom_capsule *c = &nd->u.capsule;
        if (c->xy == NULL) {
            return RMK_E_ARG;
        }
        if (c->n < 2u) {
            return RMK_E_GEOM_VERTICES;
        }
        if (!rmk_isfinite(c->r)) {
            return RMK_E_NONFINITE;
        }
        st = check_points(c->xy, c->n);
        if (st != RMK_OK) {
            return st;
        }
        return c->r >= R0 ? RMK_OK : RMK_E_GEOM_PARAM;
    }
    case RMK_GEOM_NACA4: {
        const rmk_geom_naca4 *a = &nd->u.naca4;
        if (!fin2(a->x0, a->y0) || !fin2(a->chord, a->t)) {
            return RMK_E_NONFINITE;
        }
        st = check_rotation(a->c, a->s);
        if (st != RMK_OK) {
            return st;
        }
        return (a->chord > R0 && a->t > R0 && a->t <= R1) ? RMK_OK : RMK_E_GEOM_PARAM;
    }
    case RMK_GEOM_UNION:
    case RMK_GEOM_DIFFERENCE:
    case RMK_GEOM_INTERSECTION:
        return RMK_OK;
    default:
        return RMK_E_ARG;
    }
}

/* ------------------------------------------------------------ builder */

int rmk_geom_init(rmk_geom *g, rmk_geom_node *nodes, size_t capacity)
{
    if (g == NULL || nodes == NULL || capacity == 0u) {
        return RMK_E_ARG;
    }
    g->node = nodes;
    g->capacity = capacity;
    g->n = 0u;
    g->depth = 0u;
    g->ready = false;
    return RMK_OK;
}

/* Member-wise copy (a struct assignment may become a memcpy call). */
static void copy_node(rmk_geom_node *dst, const rmk_geom_node *src)
{
    dst->kind = src->kind;
    switch (src->kind) {
    case RMK_GEOM_CIRCLE:
        dst->u.circle.cx = src->u.circle.cx;
        dst->u.circle.cy = src->u.circle.cy;
        dst->u.circle.r = src->u.circle.r;
        break;
    case RMK_GEOM_ELLIPSE:
        dst->u.ellipse.cx = src->u.ellipse.cx;
        dst->u.ellipse.cy = src->u.ellipse.cy;
        dst->u.ellipse.a = src->u.ellipse.a;
        dst->u.ellipse.b = src->u.ellipse.b;
        dst->u.ellipse.c = src->u.ellipse.c;
        dst->u.ellipse.s = src->u.ellipse.s;
        break;
    case RMK_GEOM_BOX:
        dst->u.box.cx = src->u.box.cx;
        dst->u.box.cy = src->u.box.cy;
        dst->u.box.hx = src->u.box.hx;
        dst->u.box.hy = src->u.box.hy;
        dst->u.box.c = src->u.box.c;
        dst->u.box.s = src->u.box.s;
        break;
    case RMK_GEOM_POLYGON:
        dst->u.polygon.xy = src->u.polygon.xy;
        dst->u.polygon.n = src->u.polygon.n;
        break;
    case RMK_GEOM_CAPSULE:
        dst->u.capsule.xy = src->u.capsule.xy;
        dst->u.capsule.n = src->u.capsule.n;
        dst->u.capsule.r = src->u.capsule.r;
        break;
    case RMK_GEOM_NACA4:
        dst->u.naca4.x0 = src->u.naca4.x0;
        dst->u.naca4.y0 = src->u.naca4.y0;
        dst->u.naca4.chord = src->u.naca4.chord;
        dst->u.naca4.t = src->u.naca4.t;
        dst->u.naca4.c = src->u.naca4.c;
        dst->u.naca4.s = src->u.naca4.s;
        break;
    default: /* operators carry no payload */
        break;
    }
}

/* Checks nd and the stack, then appends it. */
static int append(rmk_geom *g, const rmk_geom_node *nd)
{
    int st;
    unsigned depth;
    if (g == NULL || g->node == NULL) {
        return RMK_E_ARG;
    }
    if (g->n >= g->capacity) {
        return RMK_E_CAPACITY;
    }
    st = check_node(nd);
    if (st != RMK_OK) {
        return st;
    }
    if (is_op(nd->kind)) {
        if (g->depth < 2u) {
            return RMK_E_GEOM_TREE;
        }
        depth = g->depth - 1u;
    } else {
        if (g->depth >= RMK_GEOM_MAX_DEPTH) {
            return RMK_E_GEOM_TREE;
        }
        depth = g->depth + 1u;
    }
    copy_node(&g->node[g->n], nd);
    g->n++;
    g->depth = depth;
    g->ready = false;
    return RMK_OK;
}

int rmk_geom_add_circle(rmk_geom *g, rmk_real cx, rmk_real cy, rmk_real r)
{
    rmk_geom_node nd;
    nd.kind = RMK_GEOM_CIRCLE;
    nd.u.circle.cx = cx;
    nd.u.circle.cy = cy;
    nd.u.circle.r = r;
    return append(g, &nd);
}

int rmk_geom_add_ellipse(rmk_geom *g, rmk_real cx, rmk_real cy, rmk_real a, rmk_real b,
                         rmk_real c, rmk_real s)
{
    rmk_geom_node nd;
    nd.kind = RMK_GEOM_ELLIPSE;
    nd.u.ellipse.cx = cx;
    nd.u.ellipse.cy = cy;
    nd.u.ellipse.a = a;
    nd.u.ellipse.b = b;
    nd.u.ellipse.c = c;
    nd.u.ellipse.s = s;
    return append(g, &nd);
}

int rmk_geom_add_rotated_box(rmk_geom *g, rmk_real cx, rmk_real cy, rmk_real hx, rmk_real hy,
                             rmk_real c, rmk_real s)
{
    rmk_geom_node nd;
    nd.kind = RMK_GEOM_BOX;
    nd.u.box.cx = cx;
    nd.u.box.cy = cy;
    nd.u.box.hx = hx;
    nd.u.box.hy = hy;
    nd.u.box.c = c;
    nd.u.box.s = s;
    return append(g, &nd);
}

int rmk_geom_add_box(rmk_geom *g, rmk_real x0, rmk_real y0, rmk_real x1, rmk_real y1)
{
    if (g == NULL) {
        return RMK_E_ARG;
    }
    if (!fin2(x0, y0) || !fin2(x1, y1)) {
        return RMK_E_NONFINITE;
    }
    if (!(x0 < x1) || !(y0 < y1)) {
        return RMK_E_GEOM_PARAM;
    }
    return rmk_geom_add_rotated_box(g, RMK_R(0.5) * (x0 + x1), RMK_R(0.5) * (y0 + y1),
                                    RMK_R(0.5) * (x1 - x0), RMK_R(0.5) * (y1 - y0), R1, R0);
}

int rmk_geom_add_polygon(rmk_geom *g, const rmk_real *xy, size_t n)
{
    rmk_geom_node nd;
    nd.kind = RMK_GEOM_POLYGON;
    nd.u.polygon.xy = xy;
    nd.u.polygon.n = n;
    return append(g, &nd);
}

int rmk_geom_add_capsule(rmk_geom *g, const rmk_real *xy, size_t n, rmk_real r)
{
    rmk_geom_node nd;
    nd.kind = RMK_GEOM_CAPSULE;
    nd.u.capsule.xy = xy;
    nd.u.capsule.n = n;
    nd.u.capsule.r = r;
    return append(g, &nd);
}

int rmk_geom_add_naca4(rmk_geom *g, rmk_real x0, rmk_real y0, rmk_real chord, rmk_real t,
                       rmk_real c, rmk_real s)
{
    rmk_geom_node nd;
    nd.kind = RMK_GEOM_NACA4;
    nd.u.naca4.x0 = x0;
    nd.u.naca4.y0 = y0;
    nd.u.naca4.chord = chord;
    nd.u.naca4.t = t;
    nd.u.naca4.c = c;
    nd.u.naca4.s = s;
    return append(g, &nd);
}

int rmk_geom_add_op(rmk_geom *g, rmk_geom_kind kind)
{
    rmk_geom_node nd;
    if (!is_op(kind)) {
        return RMK_E_ARG;
    }
    nd.kind = kind;
    return append(g, &nd);
}

/* Checks all nodes and the stack discipline; *depth_out = values left. */
static int validate(const rmk_geom *g, size_t *bad_node)
{
    size_t i;
    unsigned depth = 0u;
    for (i = 0u; i < g->n; i++) { /* bound: n <= capacity nodes */
        const rmk_geom_node *nd = &g->node[i];
        int st = check_node(nd);
        if (st == RMK_OK) {
            if (is_op(nd->kind)) {
                if (depth < 2u) {
                    st = RMK_E_GEOM_TREE;
                } else {
                    depth--;
                }
            } else if (depth >= RMK_GEOM_MAX_DEPTH) {
                st = RMK_E_GEOM_TREE;
            } else {
                depth++;
            }
        }
        if (st != RMK_OK) {
            if (bad_node != NULL) {
                *bad_node = i;
            }
            return st;
        }
    }
    if (depth != 1u) {
        if (bad_node != NULL) {
            *bad_node = g->n;
        }
        return RMK_E_GEOM_TREE;
    }
    return RMK_OK;
}

int rmk_geom_validate(const rmk_geom *g, size_t *bad_node)
{
    if (g == NULL || g->node == NULL || g->n > g->capacity) {
        return RMK_E_ARG;
    }
    return validate(g, bad_node);
}

int rmk_geom_finish(rmk_geom *g, size_t *bad_node)
{
    int st = rmk_geom_validate(g, bad_node);
    if (st != RMK_OK) {
        return st;
    }
    g->depth = 1u;
    g->ready = true;
    return RMK_OK;
}

/* ------------------------------------------------------------ primitives */

/* Signed distance to the ellipse x^2/a^2 + y^2/b^2 = 1 from (x0, y0),
 * x0, y0 >= 0, a >= b > 0. The nearest point is X = P - lambda grad F / 2
 * for F = x^2/a^2 + y^2/b^2 - 1; with lambda = (w - 1) b^2 and
 * r0 = a^2 / b^2 it is X = (x0 r0 / (w + c), y0 / w), c = r0 - 1, where
 * w > 0 is the unique root of N(w) = 1 for
 *     N(w)^2 = U(w) + V(w),  U = (r0 z0 / (w + c))^2,  V = (z1 / w)^2,
 * z = (x0/a, y0/b); N decreases on w > 0. Then the signed distance is
 * (w - 1) |(x0 / (w + c), y0 / w)|.
 *
 * Safeguarded Newton from the left. Two functions of w are increasing and
 * concave on the relevant range and vanish at the root:
 *   h(w)  = 1/N(w) - 1 (as More and Sorensen solve the trust-region
 *           equation; exactly linear when one of U, V is negligible), and
 *   hy(w) = w - z1 / sqrt(1 - U(w)), for U < 1 (exactly linear when U
 *           is constant: w << c, flat ellipses near their tips).
 * A Newton step on a concave increasing function from a point left of
 * the root lands between that point and the root, so both steps are
 * lower bounds of the root and the larger one is taken: the iterates rise
 * monotonically, quadratically at the end, and never overshoot (but for
 * rounding). The start is a point left of the root (see below). The
 * bracket [lo, hi] starts as [0, hi] and shrinks with the sign of N - 1
 * at every iterate; a step beyond hi is clamped to hi, and a step from
 * the right of the root (rounding) that falls below lo is replaced by a
 * bisection step (geometric midpoint while the bracket spans more than a
 * factor 4, arithmetic after, which keeps relative precision when w is
 * tiny: points near the major axis, inside). The iteration stops after a
 * step below RMK_GEOM_ELLIPSE_STOP w (the error left is of the order of
 * the square of that), when N - 1 is at the rounding level, on N = 1
 * exactly, or when nothing changes in rmk_real. *steps (may be NULL) =
 * iterates evaluated.
 *
 * nv (may be NULL: phi alone) gets nv[0..1] = the outward normal of the
 * ellipse at the nearest point X, not normalised, and nv[2] = its length
 * where it is at hand, else 0. It is the gradient direction of the signed
 * distance on both sides: P - X = (w - 1) (x0 / (w + c), y0 / w), so the
 * gradient (P - X) / phi is (x0 / (w + c), y0 / w) over its length, the
 * vector whose length the distance already needs; for the closed forms,
 * the direction to (from) the nearest point. */
static rmk_real ellipse_quadrant(rmk_real a, rmk_real b, rmk_real x0, rmk_real y0,
                                 unsigned *steps, rmk_real nv[3])
{
    rmk_real z0;
    rmk_real z1;
    rmk_real r0;
    rmk_real rm1;
    rmk_real t0;
    rmk_real lo;
    rmk_real hi;
    rmk_real w;
    rmk_real u;
    rmk_real v;
    unsigned k;
    if (steps != NULL) {
        *steps = 0u;
    }
    z1 = y0 / b;
    if (z1 == R0) { /* on the major axis (or within an underflow of it) */
        rmk_real a2b2 = a * a - b * b;
        if (x0 * a < a2b2) { /* inside, below the evolute's cusp: nearest point off the axis */
            rmk_real xe = a * a * x0 / a2b2;
            rmk_real q = xe / a;
            rmk_real ye = b * rmk_sqrt(rmk_max(R0, R1 - q * q));
            rmk_real dx = xe - x0;
            rmk_real d = rmk_sqrt(dx * dx + ye * ye);
            if (nv != NULL) {
                nv[0] = dx; /* X - P over the distance (phi < 0); of the nearest points (xe, +-ye) the upper */
                nv[1] = ye;
                nv[2] = d;
            }
            return -d;
        }
        if (nv != NULL) {
            nv[0] = R1; /* nearest point (a, 0) */
            nv[1] = R0;
            nv[2] = R1;
        }
        return x0 - a;
    }
    if (x0 == R0) {
        if (nv != NULL) {
            nv[0] = R0; /* nearest point (0, b) */
            nv[1] = R1;
            nv[2] = R1;
        }
        return y0 - b;
    }
    z0 = x0 / a;
    r0 = (a / b) * (a / b);
    rm1 = r0 - R1;
    t0 = r0 * z0;
    /* Start: N(w) >= 1 at w = max(z1, t0 - c) (one term alone reaches 1
     * there) and, outside, at w = 1 (N(1) = |z|). Upper end: N <= 1 at 1
     * (inside) or at |(t0, z1)| (outside). The lower end of the bracket is
     * only set by evaluated points: the start may be off by rounding. */
    w = rmk_max(z1, t0 - rm1);
    lo = R0;
    {
        rmk_real g = z0 * z0 + z1 * z1 - R1;
        if (g == R0) {
            if (nv != NULL) { /* on the ellipse: its normal (x0 / a^2, y0 / b^2) times b */
                nv[0] = z0 * (b / a);
                nv[1] = z1;
                nv[2] = R0;
            }
            return R0;
        }
        if (g < R0) {
            hi = R1;
        } else {
            hi = rmk_sqrt(t0 * t0 + z1 * z1);
            w = rmk_max(w, R1);
        }
    }
    w = rmk_min(w, hi);
    /* bound: RMK_GEOM_ELLIPSE_ITERS steps (measured at most 19 float / 10 double, see
     * docs/geometry.md) */
    for (k = 0u; k < RMK_GEOM_ELLIPSE_ITERS; k++) {
        rmk_real iw = R1 / w;
        rmk_real iwc = R1 / (w + rm1);
        rmk_real uu;
        rmk_real vv;
        rmk_real n2;
        rmk_real wn;
        rmk_real dw;
        u = t0 * iwc;
        v = z1 * iw;
        uu = u * u;
        vv = v * v;
        n2 = uu + vv;
        if (n2 > R1) {
            lo = w;
        } else if (n2 < R1) {
            hi = w;
        } else {
            break; /* the root, in rmk_real */
        }
        /* Newton on h: dw = -h / h' = (N - 1) N^2 / (U / (w + c) + V / w). */
        wn = w + (rmk_sqrt(n2) - R1) * n2 / (uu * iwc + vv * iw);
        if (n2 > R1 && uu < R1) {
            /* Newton on hy, with s2 = 1 - U, s = sqrt(s2):
             * dw = (z1 - w s) s2 / (s s2 + z1 U / (w + c)). */
            rmk_real s2 = R1 - uu;
            rmk_real s = rmk_sqrt(s2);
            wn = rmk_max(wn, w + (z1 - w * s) * s2 / (s * s2 + z1 * uu * iwc));
        }
        wn = rmk_min(wn, hi);
        dw = wn - w;
        if (rmk_abs(dw) <= RMK_GEOM_ELLIPSE_STOP * w ||
            rmk_abs(n2 - R1) <= RMK_R(4.0) * RMK_REAL_EPSILON) {
            if (wn > lo) {
                w = wn;
            }
            break; /* converged */
        }
        if (!(wn > lo)) {
            wn = (lo > R0 && hi > RMK_R(4.0) * lo) ? rmk_sqrt(lo) * rmk_sqrt(hi)
                                                    : RMK_R(0.5) * (lo + hi);
            if (!(wn > lo && wn < hi)) {
                break; /* the bracket cannot shrink in rmk_real */
            }
        }
        w = wn;
    }
    if (steps != NULL) {
        *steps = (k < RMK_GEOM_ELLIPSE_ITERS) ? k + 1u : k;
    }
    u = x0 / (w + rm1);
    v = y0 / w;
    {
        rmk_real len = rmk_sqrt(u * u + v * v);
        if (nv != NULL) {
            nv[0] = u;
            nv[1] = v;
            nv[2] = len;
        }
        return (w - R1) * len;
    }
}

static rmk_real ellipse_local(rmk_real a, rmk_real b, rmk_real lx, rmk_real ly, unsigned *steps)
{
    rmk_real x = rmk_abs(lx);
    rmk_real y = rmk_abs(ly);
    if (a >= b) {
        return ellipse_quadrant(a, b, x, y, steps, NULL);
    }
    return ellipse_quadrant(b, a, y, x, steps, NULL);
}

rmk_real rmk_geom_ellipse_dist(rmk_real a, rmk_real b, rmk_real x, rmk_real y, unsigned *steps)
{
    return ellipse_local(a, b, x, y, steps);
}

static rmk_real phi_ellipse(const rmk_geom_ellipse *e, const rmk_real p[2])
{
    rmk_real lx;
    rmk_real ly;
    to_local(p, e->cx, e->cy, e->c, e->s, &lx, &ly);
    return ellipse_local(e->a, e->b, lx, ly, NULL);
}

static rmk_real phi_box(const rmk_geom_box *b, const rmk_real p[2])
{
    rmk_real lx;
    rmk_real ly;
    rmk_real qx;
    rmk_real qy;
    rmk_real ox;
    rmk_real oy;
    to_local(p, b->cx, b->cy, b->c, b->s, &lx, &ly);
    qx = rmk_abs(lx) - b->hx;
    qy = rmk_abs(ly) - b->hy;
    ox = rmk_max(qx, R0);
    oy = rmk_max(qy, R0);
    return rmk_sqrt(ox * ox + oy * oy) + rmk_min(rmk_max(qx, qy), R0);
}

static rmk_real phi_polygon(const rmk_geom_polygon *pg, const rmk_real p[2])
{
    rmk_real best = RMK_REAL_MAX;
    bool inside = false;
    size_t i;
    for (i = 0u; i < pg->n; i++) { /* bound: n edges */
        const rmk_real *a = pg->xy + 2u * i;
        const rmk_real *b = pg->xy + 2u * ((i + 1u == pg->n) ? 0u : i + 1u);
        rmk_real d2 = seg_dist2(p, a, b, NULL);
        best = rmk_min(best, d2);
        /* Crossing number of the ray from p towards +x, half-open in y;
         * which side of the edge p is on is decided exactly. */
        if (a[1] <= p[1] && p[1] < b[1]) {
            if (rmk_orient2d(a, b, p) > 0) {
                inside = !inside;
            }
        } else if (b[1] <= p[1] && p[1] < a[1]) {
            if (rmk_orient2d(a, b, p) < 0) {
                inside = !inside;
            }
        } else {
            /* the edge does not cross the horizontal line through p */
        }
    }
    best = rmk_sqrt(best);
    return inside ? -best : best;
}

static rmk_real phi_capsule(const rmk_geom_capsule *c, const rmk_real p[2])
{
    rmk_real best = RMK_REAL_MAX;
    size_t i;
    for (i = 0u; i + 1u < c->n; i++) { /* bound: n - 1 segments */
        best = rmk_min(best, seg_dist2(p, c->xy + 2u * i, c->xy + 2u * i + 2u, NULL));
    }
    return rmk_sqrt(best) - c->r;
}

/* DistMesh's NACA0012 function, with the coefficients scaled by 5 t
 * (t = 0.12 gives DistMesh's 0.6): in chord units (u, v),
 * f = (|v| - (a1 u + a2 u^2 + a3 u^3 + a4 u^4))^2 - a0^2 u,
 * zero on |v| = half thickness. Returned as chord * f. */
static rmk_real phi_naca4(const rmk_geom_naca4 *n, const rmk_real p[2])
{
    rmk_real lx;
    rmk_real ly;
    rmk_real u;
    rmk_real v;
    rmk_real k = RMK_R(5.0) * n->t;
    rmk_real a0 = k * RMK_R(0.2969);
    rmk_real poly;
    rmk_real w;
    to_local(p, n->x0, n->y0, n->c, n->s, &lx, &ly);
    u = lx / n->chord;
    v = rmk_abs(ly) / n->chord;
    poly = k * (u * (RMK_R(-0.1260) + u * (RMK_R(-0.3516) + u * (RMK_R(0.2843) + u * RMK_R(-0.1036)))));
    w = v - poly;
    return n->chord * (w * w - a0 * a0 * u);
}

rmk_real rmk_geom_node_phi(const rmk_geom_node *nd, const rmk_real p[2])
{
    switch (nd->kind) {
    case RMK_GEOM_CIRCLE: {
        rmk_real dx = p[0] - nd->u.circle.cx;
        rmk_real dy = p[1] - nd->u.circle.cy;
        return rmk_sqrt(dx * dx + dy * dy) - nd->u.circle.r;
    }
    case RMK_GEOM_ELLIPSE: return phi_ellipse(&nd->u.ellipse, p);
    case RMK_GEOM_BOX: return phi_box(&nd->u.box, p);
    case RMK_GEOM_POLYGON: return phi_polygon(&nd->u.polygon, p);
    case RMK_GEOM_CAPSULE: return phi_capsule(&nd->u.capsule, p);
    case RMK_GEOM_NACA4: return phi_naca4(&nd->u.naca4, p);
    default: return RMK_REAL_MAX;
    }
}

/* ------------------------------------------------------------ gradients */

/* g = (x, y) / l, where l = |(x, y)| if the caller has it (l > 0), else
 * 0. A zero, non-finite or underflowing vector is scaled first or, if
 * that cannot help, replaced by (1, 0): g is always finite, and a unit
 * vector but for rounding. */
static void set_dir(rmk_real x, rmk_real y, rmk_real l, rmk_real g[2])
{
    rmk_real m;
    rmk_real sx;
    rmk_real sy;
    rmk_real sl;
    if (l > R0 && l <= RMK_REAL_MAX) {
        g[0] = x / l;
        g[1] = y / l;
        return;
    }
    m = rmk_max(rmk_abs(x), rmk_abs(y));
    if (!fin2(x, y) || !(m > R0)) {
        g[0] = R1;
        g[1] = R0;
        return;
    }
    sx = x / m;
    sy = y / m;
    sl = rmk_sqrt(sx * sx + sy * sy); /* in [1, sqrt 2] */
    g[0] = sx / sl;
    g[1] = sy / sl;
}

/* World gradient from the gradient (gx, gy) of the first-quadrant frame:
 * the signs of the local coordinates (lx, ly) put back (-0 counts as +),
 * then the frame's rotation (c, s) undone. */
static void to_world(rmk_real lx, rmk_real ly, rmk_real c, rmk_real s, rmk_real gx, rmk_real gy,
                     rmk_real g[2])
{
    rmk_real x = lx < R0 ? -gx : gx;
    rmk_real y = ly < R0 ? -gy : gy;
    g[0] = c * x - s * y;
    g[1] = s * x + c * y;
}

static rmk_real grad_circle(const rmk_geom_circle *c, const rmk_real p[2], rmk_real g[2])
{
    rmk_real dx = p[0] - c->cx;
    rmk_real dy = p[1] - c->cy;
    rmk_real d = rmk_sqrt(dx * dx + dy * dy);
    set_dir(dx, dy, d, g); /* at the centre: (1, 0) */
    return d - c->r;
}

/* The value as phi_ellipse computes it; the gradient is the outward
 * normal at the nearest point (ellipse_quadrant's nv). */
static rmk_real grad_ellipse(const rmk_geom_ellipse *e, const rmk_real p[2], rmk_real g[2])
{
    rmk_real lx;
    rmk_real ly;
    rmk_real nv[3];
    rmk_real q[2];
    rmk_real phi;
    to_local(p, e->cx, e->cy, e->c, e->s, &lx, &ly);
    if (e->a >= e->b) {
        phi = ellipse_quadrant(e->a, e->b, rmk_abs(lx), rmk_abs(ly), NULL, nv);
        set_dir(nv[0], nv[1], nv[2], q);
    } else {
        phi = ellipse_quadrant(e->b, e->a, rmk_abs(ly), rmk_abs(lx), NULL, nv);
        set_dir(nv[1], nv[0], nv[2], q);
    }
    to_world(lx, ly, e->c, e->s, q[0], q[1], g);
    return phi;
}

/* The value as phi_box computes it. Gradient in the first quadrant:
 * outside (qx > 0 or qy > 0) the direction from the nearest point,
 * (max(qx, 0), max(qy, 0)) normalised; inside the outward normal of the
 * nearer side, the x side where both are as near (the diagonal). */
static rmk_real grad_box(const rmk_geom_box *b, const rmk_real p[2], rmk_real g[2])
{
    rmk_real lx;
    rmk_real ly;
    rmk_real qx;
    rmk_real qy;
    rmk_real ox;
    rmk_real oy;
    rmk_real len;
    rmk_real q[2];
    to_local(p, b->cx, b->cy, b->c, b->s, &lx, &ly);
    qx = rmk_abs(lx) - b->hx;
    qy = rmk_abs(ly) - b->hy;
    ox = rmk_max(qx, R0);
    oy = rmk_max(qy, R0);
    len = rmk_sqrt(ox * ox + oy * oy);
    if (qx > R0 || qy > R0) {
        set_dir(ox, oy, len, q);
    } else if (qy > qx) {
        q[0] = R0;
        q[1] = R1;
    } else {
        q[0] = R1;
        q[1] = R0;
    }
    to_world(lx, ly, b->c, b->s, q[0], q[1], g);
    return len + rmk_min(rmk_max(qx, qy), R0);
}

/* Unit normal of the segment [a, b] on its left or, if !left, on its
 * right (outward for a counter-clockwise polygon). */
static void seg_normal(const rmk_real *a, const rmk_real *b, bool left, rmk_real g[2])
{
    rmk_real ex = b[0] - a[0];
    rmk_real ey = b[1] - a[1];
    rmk_real len = rmk_sqrt(ex * ex + ey * ey);
    if (left) {
        set_dir(-ey, ex, len, g);
    } else {
        set_dir(ey, -ex, len, g);
    }
}

/* Is the simple polygon pg clockwise (signed area < 0)? One pass. */
static bool polygon_cw(const rmk_geom_polygon *pg)
{
    rmk_real area2 = R0;
    size_t i;
    for (i = 0u; i < pg->n; i++) { /* bound: n edges */
        const rmk_real *a = pg->xy + 2u * i;
        const rmk_real *b = pg->xy + 2u * ((i + 1u == pg->n) ? 0u : i + 1u);
        area2 += a[0] * b[1] - b[0] * a[1];
    }
    return area2 < R0;
}

/* The value as phi_polygon computes it. Gradient, from the first edge k
 * at the least distance and its nearest feature:
 *   the open edge: the edge's outward normal (= (p - X) / |p - X|
 *     outside, its negative inside, but accurate also within rounding of
 *     the edge); which side is outward from the exact side of p and the
 *     crossing number, or, with p exactly on the edge's line, from the
 *     signed area (a second pass);
 *   a vertex V: (p - V) / |p - V|, negated inside; at V itself the sum
 *     of the two edges' outward normals, normalised (the pseudo-normal:
 *     it points out of the polygon at convex and reflex vertices alike;
 *     signed area pass). */
static rmk_real grad_polygon(const rmk_geom_polygon *pg, const rmk_real p[2], rmk_real g[2])
{
    rmk_real best = RMK_REAL_MAX;
    rmk_real bx = R0;
    rmk_real by = R0;
    size_t k = pg->n; /* the nearest edge (n: none yet) */
    unsigned kf = 1u; /* its nearest feature */
    bool inside = false;
    size_t i;
    for (i = 0u; i < pg->n; i++) { /* bound: n edges */
        const rmk_real *a = pg->xy + 2u * i;
        const rmk_real *b = pg->xy + 2u * ((i + 1u == pg->n) ? 0u : i + 1u);
        rmk_real dx;
        rmk_real dy;
        unsigned f;
        rmk_real d2 = seg_vec(p, a, b, &f, &dx, &dy);
        if (d2 < best) { /* best = rmk_min(best, d2), as phi_polygon */
            best = d2;
            bx = dx;
            by = dy;
            k = i;
            kf = f;
        }
        if (a[1] <= p[1] && p[1] < b[1]) {
            if (rmk_orient2d(a, b, p) > 0) {
                inside = !inside;
            }
        } else if (b[1] <= p[1] && p[1] < a[1]) {
            if (rmk_orient2d(a, b, p) < 0) {
                inside = !inside;
            }
        } else {
            /* the edge does not cross the horizontal line through p */
        }
    }
    best = rmk_sqrt(best);
    if (k >= pg->n) {
        k = 0u; /* no edge compared below RMK_REAL_MAX: p is NaN; edge 0's normal */
        kf = 1u;
    }
    {
        const rmk_real *a = pg->xy + 2u * k;
        const rmk_real *b = pg->xy + 2u * ((k + 1u == pg->n) ? 0u : k + 1u);
        if (kf == 1u) {
            int o = rmk_orient2d(a, b, p);
            bool left = (o != 0) ? ((o > 0) != inside) : polygon_cw(pg);
            seg_normal(a, b, left, g);
        } else if (best > R0) {
            set_dir(inside ? -bx : bx, inside ? -by : by, best, g);
        } else {
            /* p is the vertex V = a (feature 0) or b (2): edges (V-, V), (V, V+) */
            size_t v = (kf == 0u) ? k : ((k + 1u == pg->n) ? 0u : k + 1u);
            const rmk_real *vp = pg->xy + 2u * ((v == 0u) ? pg->n - 1u : v - 1u);
            const rmk_real *vv = pg->xy + 2u * v;
            const rmk_real *vn = pg->xy + 2u * ((v + 1u == pg->n) ? 0u : v + 1u);
            bool cw = polygon_cw(pg);
            rmk_real n1[2];
            rmk_real n2[2];
            seg_normal(vp, vv, cw, n1);
            seg_normal(vv, vn, cw, n2);
            set_dir(n1[0] + n2[0], n1[1] + n2[1], R0, g);
        }
    }
    return inside ? -best : best;
}

/* The value as phi_capsule computes it. Gradient, from the first nearest
 * segment: its normal on the side of p (the left one where p is on the
 * segment's line: the polyline is a medial axis) for the open segment,
 * (p - V) / |p - V| for an end point V (at V itself the left normal). */
static rmk_real grad_capsule(const rmk_geom_capsule *c, const rmk_real p[2], rmk_real g[2])
{
    rmk_real best = RMK_REAL_MAX;
    rmk_real bx = R0;
    rmk_real by = R0;
    size_t k = c->n; /* the nearest segment (n: none yet) */
    unsigned kf = 1u;
    size_t i;
    for (i = 0u; i + 1u < c->n; i++) { /* bound: n - 1 segments */
        rmk_real dx;
        rmk_real dy;
        unsigned f;
        rmk_real d2 = seg_vec(p, c->xy + 2u * i, c->xy + 2u * i + 2u, &f, &dx, &dy);
        if (d2 < best) { /* best = rmk_min(best, d2), as phi_capsule */
            best = d2;
            bx = dx;
            by = dy;
            k = i;
            kf = f;
        }
    }
    best = rmk_sqrt(best);
    if (c->n < 2u) {
        g[0] = R1; /* no segment: a broken node */
        g[1] = R0;
    } else {
        const rmk_real *a;
        const rmk_real *b;
        if (k >= c->n) {
            k = 0u; /* p is NaN */
            kf = 1u;
        }
        a = c->xy + 2u * k;
        b = c->xy + 2u * k + 2u;
        if (kf != 1u && best > R0) {
            set_dir(bx, by, best, g);
        } else {
            rmk_real cr = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
            seg_normal(a, b, !(cr < R0), g);
        }
    }
    return best - c->r;
}

/* The value as phi_naca4 computes it, and its exact gradient (a
 * polynomial: no differences needed). With u = lx / chord,
 * v = |ly| / chord, w = v - poly(u): d/dlx = -(2 w poly'(u) + a0^2),
 * d/dly = 2 w sign(ly) (+ at ly = 0). Not a unit vector: the function is
 * not a distance. Where it overflows (|p| far beyond the chord) or p is
 * NaN, the local (1, 0). */
static rmk_real grad_naca4(const rmk_geom_naca4 *n, const rmk_real p[2], rmk_real g[2])
{
    rmk_real lx;
    rmk_real ly;
    rmk_real u;
    rmk_real v;
    rmk_real k = RMK_R(5.0) * n->t;
    rmk_real a0 = k * RMK_R(0.2969);
    rmk_real poly;
    rmk_real dpoly;
    rmk_real w;
    rmk_real gu;
    rmk_real gv;
    to_local(p, n->x0, n->y0, n->c, n->s, &lx, &ly);
    u = lx / n->chord;
    v = rmk_abs(ly) / n->chord;
    poly = k * (u * (RMK_R(-0.1260) + u * (RMK_R(-0.3516) + u * (RMK_R(0.2843) + u * RMK_R(-0.1036)))));
    dpoly = k * (RMK_R(-0.1260) +
                 u * (RMK_R(-0.7032) + u * (RMK_R(0.8529) + u * RMK_R(-0.4144)))); /* 2, 3, 4 times */
    w = v - poly;
    gu = -(RMK_R(2.0) * w * dpoly + a0 * a0);
    gv = RMK_R(2.0) * w;
    if (!fin2(gu, gv)) {
        gu = R1;
        gv = R0;
    }
    to_world(R0, ly, n->c, n->s, gu, gv, g); /* only v is mirrored */
    return n->chord * (w * w - a0 * a0 * u);
}

rmk_real rmk_geom_node_phi_grad(const rmk_geom_node *nd, const rmk_real p[2], rmk_real g[2])
{
    switch (nd->kind) {
    case RMK_GEOM_CIRCLE: return grad_circle(&nd->u.circle, p, g);
    case RMK_GEOM_ELLIPSE: return grad_ellipse(&nd->u.ellipse, p, g);
    case RMK_GEOM_BOX: return grad_box(&nd->u.box, p, g);
    case RMK_GEOM_POLYGON: return grad_polygon(&nd->u.polygon, p, g);
    case RMK_GEOM_CAPSULE: return grad_capsule(&nd->u.capsule, p, g);
    case RMK_GEOM_NACA4: return grad_naca4(&nd->u.naca4, p, g);
    default:
        g[0] = R1;
        g[1] = R0;
        return RMK_REAL_MAX;
    }
}

/* ------------------------------------------------------------ evaluation */

/* May operator op, whose left operand has the value a, keep a without the
 * value of its right operand, the primitive nd, at p? Only an ellipse is
 * worth the test (its distance is an iteration): the ellipse lies between
 * the discs of radius min(a, b) and max(a, b) about its centre, so with
 * d = |p - centre| its phi is in [d - max, d - min], inside and outside.
 * Widened by RMK_GEOM_KEEP_MARGIN (far above the iteration's error), a
 * bound that decides the operator decides it for the computed value too:
 * a union keeps a where phi > a (rmk_min), an intersection where phi < a
 * and a difference where -phi < a (rmk_max keeps a unless the other value
 * is strictly larger), the same value and gradient as the full
 * evaluation. false for a value that is not finite. */
static bool keeps_left(const rmk_geom_node *nd, rmk_geom_kind op, rmk_real a,
                       const rmk_real p[2])
{
    const rmk_geom_ellipse *e;
    rmk_real dx;
    rmk_real dy;
    rmk_real d;
    rmk_real big;
    rmk_real margin;
    if (nd->kind != RMK_GEOM_ELLIPSE || !(rmk_abs(a) <= RMK_REAL_MAX)) {
        return false;
    }
    e = &nd->u.ellipse;
    dx = p[0] - e->cx;
    dy = p[1] - e->cy;
    d = rmk_sqrt(dx * dx + dy * dy);
    if (!(d <= RMK_REAL_MAX)) {
        return false; /* not finite */
    }
    big = rmk_max(e->a, e->b);
    margin = RMK_GEOM_KEEP_MARGIN * (d + big + rmk_abs(a));
    if (op == RMK_GEOM_INTERSECTION) {
        return d - rmk_min(e->a, e->b) + margin < a;
    }
    if (op == RMK_GEOM_UNION) {
        return d - big - margin > a;
    }
    return -(d - big - margin) < a; /* difference */
}

/* Is node i (of n) a primitive whose operator, node i + 1, keeps its left
 * operand, the top of the value stack (sp values), at p (keeps_left)? */
static bool skip_operand(const rmk_geom *g, size_t i, size_t n, const rmk_real *stack,
                         unsigned sp, const rmk_real p[2])
{
    return sp >= 1u && i + 1u < n && is_op(g->node[i + 1u].kind) &&
           keeps_left(&g->node[i], g->node[i + 1u].kind, stack[sp - 1u], p); /* sp, i: the caller's test too */
}

rmk_real rmk_geom_eval(const rmk_geom *g, const rmk_real p[2])
{
    rmk_real stack[RMK_GEOM_MAX_DEPTH];
    unsigned sp = 0u;
    size_t i;
    size_t n = g->n < g->capacity ? g->n : g->capacity;
    bool kept = false; /* the last primitive was left out: its operator keeps the top */
    for (i = 0u; i < n; i++) { /* bound: n <= capacity nodes, one pass */
        const rmk_geom_node *nd = &g->node[i];
        if (kept) {
            kept = false; /* this operator's result is the top as it is */
        } else if (is_op(nd->kind)) {
            rmk_real a;
            rmk_real b;
            if (sp < 2u) {
                return RMK_REAL_MAX; /* unreachable for a validated geometry */
            }
            b = stack[--sp];
            a = stack[sp - 1u];
            if (nd->kind == RMK_GEOM_UNION) {
                a = rmk_min(a, b);
            } else if (nd->kind == RMK_GEOM_INTERSECTION) {
                a = rmk_max(a, b);
            } else {
                a = rmk_max(a, -b);
            }
            stack[sp - 1u] = a;
        } else if (sp >= 1u && i + 1u < n && skip_operand(g, i, n, stack, sp, p)) {
            kept = true;
        } else {
            if (sp >= RMK_GEOM_MAX_DEPTH) {
                return RMK_REAL_MAX; /* unreachable for a validated geometry */
            }
            stack[sp++] = rmk_geom_node_phi(nd, p);
        }
    }
    return sp == 1u ? stack[0] : RMK_REAL_MAX;
}

rmk_real rmk_geom_phi(const rmk_real p[2], void *ctx)
{
    return rmk_geom_eval((const rmk_geom *)ctx, p);
}

/* rmk_geom_eval with a gradient stack beside the value stack: a primitive
 * pushes its phi and gradient, an operator keeps the operand whose value
 * it keeps (the same comparisons as rmk_min / rmk_max, so the value is
 * rmk_geom_eval's bit for bit; on a tie the left operand), the gradient
 * negated where the value is (the subtrahend of a difference). */
rmk_real rmk_geom_eval_grad(const rmk_geom *g, const rmk_real p[2], rmk_real grad[2])
{
    rmk_real stack[RMK_GEOM_MAX_DEPTH];
    rmk_real gs[RMK_GEOM_MAX_DEPTH][2];
    unsigned sp = 0u;
    size_t i;
    size_t n = g->n < g->capacity ? g->n : g->capacity;
    bool kept = false; /* the last primitive was left out: its operator keeps the top */
    grad[0] = R1; /* for the unreachable exits */
    grad[1] = R0;
    for (i = 0u; i < n; i++) { /* bound: n <= capacity nodes, one pass */
        const rmk_geom_node *nd = &g->node[i];
        if (kept) {
            kept = false; /* this operator's result is the top as it is */
        } else if (is_op(nd->kind)) {
            rmk_real a;
            rmk_real b;
            rmk_real *ga;
            const rmk_real *gb;
            if (sp < 2u) {
                return RMK_REAL_MAX; /* unreachable for a validated geometry */
            }
            sp--;
            b = stack[sp];
            gb = gs[sp];
            a = stack[sp - 1u];
            ga = gs[sp - 1u];
            if (nd->kind == RMK_GEOM_UNION) {
                if (b < a) { /* rmk_min(a, b) */
                    stack[sp - 1u] = b;
                    ga[0] = gb[0];
                    ga[1] = gb[1];
                }
            } else if (nd->kind == RMK_GEOM_INTERSECTION) {
                if (b > a) { /* rmk_max(a, b) */
                    stack[sp - 1u] = b;
                    ga[0] = gb[0];
                    ga[1] = gb[1];
                }
            } else {
                rmk_real nb = -b;
                if (nb > a) { /* rmk_max(a, -b) */
                    stack[sp - 1u] = nb;
                    ga[0] = -gb[0];
                    ga[1] = -gb[1];
                }
            }
        } else if (sp >= 1u && i + 1u < n && skip_operand(g, i, n, stack, sp, p)) {
            kept = true;
        } else {
            if (sp >= RMK_GEOM_MAX_DEPTH) {
                return RMK_REAL_MAX; /* unreachable for a validated geometry */
            }
            stack[sp] = rmk_geom_node_phi_grad(nd, p, gs[sp]);
            sp++;
        }
    }
    if (sp != 1u) {
        return RMK_REAL_MAX;
    }
    grad[0] = gs[0][0];
    grad[1] = gs[0][1];
    return stack[0];
}

rmk_real rmk_geom_phi_grad(const rmk_real p[2], rmk_real g[2], void *ctx)
{
    return rmk_geom_eval_grad((const rmk_geom *)ctx, p, g);
}

int rmk_geom_sdf(rmk_geom *g, rmk_sdf *sdf)
{
    if (g == NULL || sdf == NULL) {
        return RMK_E_ARG;
    }
    if (!g->ready) {
        return RMK_E_GEOM_TREE;
    }
    sdf->phi = rmk_geom_phi;
    sdf->ctx = g;
    return RMK_OK;
}

/* ------------------------------------------------------------ corners */

/* The largest |x| + |y| of any point a primitive's parameters name
 * (centres, vertices), plus its size: the scale of the rounding errors of
 * phi at a point on its boundary. */
static rmk_real node_scale(const rmk_geom_node *nd)
{
    rmk_real sc = R0;
    size_t k;
    switch (nd->kind) {
    case RMK_GEOM_CIRCLE:
        sc = rmk_abs(nd->u.circle.cx) + rmk_abs(nd->u.circle.cy) + nd->u.circle.r;
        break;
    case RMK_GEOM_ELLIPSE:
        sc = rmk_abs(nd->u.ellipse.cx) + rmk_abs(nd->u.ellipse.cy) +
             rmk_max(nd->u.ellipse.a, nd->u.ellipse.b);
        break;
    case RMK_GEOM_BOX:
        sc = rmk_abs(nd->u.box.cx) + rmk_abs(nd->u.box.cy) + nd->u.box.hx + nd->u.box.hy;
        break;
    case RMK_GEOM_POLYGON:
        for (k = 0u; k < nd->u.polygon.n; k++) { /* bound: n vertices */
            const rmk_real *v = nd->u.polygon.xy + 2u * k;
            sc = rmk_max(sc, rmk_abs(v[0]) + rmk_abs(v[1]));
        }
        break;
    case RMK_GEOM_CAPSULE:
        for (k = 0u; k < nd->u.capsule.n; k++) { /* bound: n points */
            const rmk_real *v = nd->u.capsule.xy + 2u * k;
            sc = rmk_max(sc, rmk_abs(v[0]) + rmk_abs(v[1]));
        }
        sc += nd->u.capsule.r;
        break;
    case RMK_GEOM_NACA4:
        sc = rmk_abs(nd->u.naca4.x0) + rmk_abs(nd->u.naca4.y0) + nd->u.naca4.chord;
        break;
    default: /* operators */
        break;
    }
    return sc;
}

/* The search state of rmk_geom_corner_fn. */
typedef struct corner_search {
    const rmk_geom *g;
    rmk_real p[2];
    rmk_real best;  /* squared distance to beat (radius^2 until one is found) */
    rmk_real tol;   /* |phi| at most this on the boundary; < 0: not computed yet */
    rmk_real out[2];
    bool have;
} corner_search;

/* Is a candidate at squared distance d2 nearer than the best so far (or
 * the first within the radius)? */
static inline bool corner_near(const corner_search *cs, rmk_real x, rmk_real y, rmk_real *d2)
{
    rmk_real dx = x - cs->p[0];
    rmk_real dy = y - cs->p[1];
    *d2 = dx * dx + dy * dy;
    return *d2 < cs->best || (!cs->have && *d2 <= cs->best);
}

/* Takes the near candidate (x, y) if it lies on the boundary of the whole
 * geometry. The tolerance is computed at the first need: one pass over
 * the nodes and polygon/capsule points. */
static void corner_take(corner_search *cs, rmk_real x, rmk_real y, rmk_real d2)
{
    rmk_real c[2];
    if (cs->tol < R0) {
        rmk_real scale = R0;
        size_t i;
        for (i = 0u; i < cs->g->n; i++) { /* bound: n <= capacity nodes (and their points) */
            scale = rmk_max(scale, node_scale(&cs->g->node[i]));
        }
        cs->tol = RMK_GEOM_CORNER_TOL * scale;
    }
    c[0] = x;
    c[1] = y;
    if (rmk_abs(rmk_geom_eval(cs->g, c)) <= cs->tol) {
        cs->best = d2;
        cs->out[0] = x;
        cs->out[1] = y;
        cs->have = true;
    }
}

/* Does the polygon turn by more than RMK_GEOM_CORNER_DEG at vertex k?
 * With e1 = b - a, e2 = c - b: cos(turn) = e1.e2 / (|e1| |e2|) below
 * cos(threshold), decided without a root: e1.e2 <= 0 (90 degrees or
 * more) or (e1.e2)^2 < cos^2 |e1|^2 |e2|^2. */
static bool polygon_corner(const rmk_geom_polygon *pg, size_t k)
{
    const rmk_real *a = pg->xy + 2u * ((k == 0u) ? pg->n - 1u : k - 1u);
    const rmk_real *b = pg->xy + 2u * k;
    const rmk_real *c = pg->xy + 2u * ((k + 1u == pg->n) ? 0u : k + 1u);
    rmk_real e1x = b[0] - a[0];
    rmk_real e1y = b[1] - a[1];
    rmk_real e2x = c[0] - b[0];
    rmk_real e2y = c[1] - b[1];
    rmk_real dot = e1x * e2x + e1y * e2y;
    rmk_real l1 = e1x * e1x + e1y * e1y;
    rmk_real l2 = e2x * e2x + e2y * e2y;
    return dot <= R0 || dot * dot < RMK_GEOM_CORNER_COS2 * (l1 * l2);
}

int rmk_geom_corner_fn(const rmk_real p[2], rmk_real radius, rmk_real out[2], bool *found,
                       void *ctx)
{
    const rmk_geom *g = (const rmk_geom *)ctx;
    corner_search cs;
    size_t i;
    size_t k;
    rmk_real d2;
    if (p == NULL || out == NULL || found == NULL || g == NULL || g->node == NULL ||
        !g->ready || g->n > g->capacity) {
        return RMK_E_ARG;
    }
    if (!fin2(p[0], p[1]) || !rmk_isfinite(radius)) {
        return RMK_E_NONFINITE;
    }
    if (!(radius > R0)) {
        return RMK_E_ARG;
    }
    cs.g = g;
    cs.p[0] = p[0];
    cs.p[1] = p[1];
    cs.best = radius * radius;
    cs.tol = -R1;
    cs.out[0] = R0;
    cs.out[1] = R0;
    cs.have = false;
    /* bound: n <= capacity nodes; at most one rmk_geom_eval per candidate */
    for (i = 0u; i < g->n; i++) {
        const rmk_geom_node *nd = &g->node[i];
        if (nd->kind == RMK_GEOM_BOX) {
            const rmk_geom_box *b = &nd->u.box;
            for (k = 0u; k < 4u; k++) { /* bound: 4 corners, counter-clockwise from (-hx, -hy) */
                rmk_real lx = (k == 1u || k == 2u) ? b->hx : -b->hx;
                rmk_real ly = (k >= 2u) ? b->hy : -b->hy;
                rmk_real x = b->cx + (b->c * lx - b->s * ly);
                rmk_real y = b->cy + (b->s * lx + b->c * ly);
                if (corner_near(&cs, x, y, &d2)) {
                    corner_take(&cs, x, y, d2);
                }
            }
        } else if (nd->kind == RMK_GEOM_POLYGON) {
            const rmk_geom_polygon *pg = &nd->u.polygon;
            for (k = 0u; k < pg->n; k++) { /* bound: n vertices */
                rmk_real x = pg->xy[2u * k];
                rmk_real y = pg->xy[2u * k + 1u];
                if (corner_near(&cs, x, y, &d2) && polygon_corner(pg, k)) {
                    corner_take(&cs, x, y, d2);
                }
            }
        } else if (nd->kind == RMK_GEOM_NACA4) {
            const rmk_geom_naca4 *a = &nd->u.naca4;
            rmk_real x = a->x0 + a->c * a->chord;
            rmk_real y = a->y0 + a->s * a->chord;
            if (corner_near(&cs, x, y, &d2)) {
                corner_take(&cs, x, y, d2);
            }
        } else {
            /* circles, ellipses, capsules (round ends) and operators: no corners */
        }
    }
    *found = cs.have;
    if (cs.have) {
        out[0] = cs.out[0];
        out[1] = cs.out[1];
    }
    return RMK_OK;
}

/* ------------------------------------------------------------ bounding box */

/* Box of the rotated rectangle [-hx, hx] x [-hy, hy] about its centre. */
static void rotated_extent(rmk_real hx, rmk_real hy, rmk_real c, rmk_real s, rmk_real *ex,
                           rmk_real *ey)
{
    *ex = hx * rmk_abs(c) + hy * rmk_abs(s);
    *ey = hx * rmk_abs(s) + hy * rmk_abs(c);
}

static void points_box(const rmk_real *xy, size_t n, rmk_real grow, rmk_real box[4])
{
    size_t i;
    box[0] = xy[0];
    box[2] = xy[0];
    box[1] = xy[1];
    box[3] = xy[1];
    for (i = 1u; i < n; i++) { /* bound: n points */
        box[0] = rmk_min(box[0], xy[2u * i]);
        box[2] = rmk_max(box[2], xy[2u * i]);
        box[1] = rmk_min(box[1], xy[2u * i + 1u]);
        box[3] = rmk_max(box[3], xy[2u * i + 1u]);
    }
    box[0] -= grow;
    box[1] -= grow;
    box[2] += grow;
    box[3] += grow;
}

static void node_box(const rmk_geom_node *nd, rmk_real box[4])
{
    rmk_real cx = R0;
    rmk_real cy = R0;
    rmk_real ex = R0;
    rmk_real ey = R0;
    switch (nd->kind) {
    case RMK_GEOM_CIRCLE:
        cx = nd->u.circle.cx;
        cy = nd->u.circle.cy;
        ex = nd->u.circle.r;
        ey = nd->u.circle.r;
        break;
    case RMK_GEOM_ELLIPSE: {
        const rmk_geom_ellipse *e = &nd->u.ellipse;
        /* Support function of the rotated ellipse: exact half-extents. */
        rmk_real ac = e->a * e->c;
        rmk_real as = e->a * e->s;
        rmk_real bc = e->b * e->c;
        rmk_real bs = e->b * e->s;
        cx = e->cx;
        cy = e->cy;
        ex = rmk_sqrt(ac * ac + bs * bs);
        ey = rmk_sqrt(as * as + bc * bc);
        break;
    }
    case RMK_GEOM_BOX:
        cx = nd->u.box.cx;
        cy = nd->u.box.cy;
        rotated_extent(nd->u.box.hx, nd->u.box.hy, nd->u.box.c, nd->u.box.s, &ex, &ey);
        break;
    case RMK_GEOM_POLYGON:
        points_box(nd->u.polygon.xy, nd->u.polygon.n, R0, box);
        return;
    case RMK_GEOM_CAPSULE:
        points_box(nd->u.capsule.xy, nd->u.capsule.n, nd->u.capsule.r, box);
        return;
    case RMK_GEOM_NACA4: {
        /* The zero set lies in u in [0, 1], |v| <= 0.50006 t (chord units). */
        const rmk_geom_naca4 *a = &nd->u.naca4;
        rmk_real hx = RMK_R(0.5) * a->chord;
        rmk_real hy = RMK_R(0.6) * a->t * a->chord;
        cx = a->x0 + a->c * hx;
        cy = a->y0 + a->s * hx;
        rotated_extent(hx, hy, a->c, a->s, &ex, &ey);
        break;
    }
    default:
        break;
    }
    box[0] = cx - ex;
    box[1] = cy - ey;
    box[2] = cx + ex;
    box[3] = cy + ey;
}

int rmk_geom_bbox(const rmk_geom *g, rmk_real box[4])
{
    rmk_real stack[RMK_GEOM_MAX_DEPTH][4];
    unsigned sp = 0u;
    size_t i;
    if (g == NULL || box == NULL) {
        return RMK_E_ARG;
    }
    if (!g->ready || g->n > g->capacity) {
        return RMK_E_GEOM_TREE;
    }
    for (i = 0u; i < g->n; i++) { /* bound: n <= capacity nodes, one pass */
        const rmk_geom_node *nd = &g->node[i];
        if (is_op(nd->kind)) {
            rmk_real *a;
            const rmk_real *b;
            if (sp < 2u) {
                return RMK_E_GEOM_TREE;
            }
            b = stack[--sp];
            a = stack[sp - 1u];
            if (nd->kind == RMK_GEOM_UNION) {
                a[0] = rmk_min(a[0], b[0]);
                a[1] = rmk_min(a[1], b[1]);
                a[2] = rmk_max(a[2], b[2]);
                a[3] = rmk_max(a[3], b[3]);
            } else if (nd->kind == RMK_GEOM_INTERSECTION) {
                a[0] = rmk_max(a[0], b[0]);
                a[1] = rmk_max(a[1], b[1]);
                a[2] = rmk_min(a[2], b[2]);
                a[3] = rmk_min(a[3], b[3]);
            } else {
                /* difference: the left operand's box */
            }
        } else {
            if (sp >= RMK_GEOM_MAX_DEPTH) {
                return RMK_E_GEOM_TREE;
            }
            node_box(nd, stack[sp]);
            sp++;
        }
    }
    if (sp != 1u) {
        return RMK_E_GEOM_TREE;
    }
    box[0] = stack[0][0];
    box[1] = stack[0][1];
    box[2] = stack[0][2];
    box[3] = stack[0][3];
    return RMK_OK;
}

/* ------------------------------------------------------------ sin, cos */

/* pi/2 = P1 + P2 + P3: P1 and P2 have few enough bits that k P1 and k P2
 * are exact for |k| < 2^10 (|angle| <= 1024). */
#if RMK_REAL_DOUBLE
#define RMK_PIO2_1 1.5707963267341256e+00   /* 33 bits */
#define RMK_PIO2_2 6.077100506303966e-11    /* next 33 bits */
#define RMK_PIO2_3 2.0222662487959506e-21
#define RMK_2OPI 0.6366197723675814
#else
#define RMK_PIO2_1 1.5703125f               /* 12 bits */
#define RMK_PIO2_2 4.837512969970703e-4f    /* next 12 bits */
#define RMK_PIO2_3 7.549789954891882e-8f
#define RMK_2OPI 0.63661975f
#endif

/* Taylor series on |r| <= pi/4 (plus rounding). Truncation error below
 * 0.1 ulp: (pi/4)^19/19! for double sin, (pi/4)^11/11! for float. */
static rmk_real sin_poly(rmk_real r)
{
    rmk_real r2 = r * r;
#if RMK_REAL_DOUBLE
    rmk_real p = 2.8114572543455206e-15;                 /* 1/17! */
    p = p * r2 - 7.6471637318198164e-13;                 /* 1/15! */
    p = p * r2 + 1.6059043836821613e-10;                 /* 1/13! */
    p = p * r2 - 2.5052108385441720e-08;                 /* 1/11! */
    p = p * r2 + 2.7557319223985893e-06;                 /* 1/9!  */
    p = p * r2 - 1.9841269841269841e-04;                 /* 1/7!  */
    p = p * r2 + 8.3333333333333333e-03;                 /* 1/5!  */
    p = p * r2 - 1.6666666666666667e-01;                 /* 1/3!  */
#else
    rmk_real p = 2.7557319e-06f;                         /* 1/9! */
    p = p * r2 - 1.9841270e-04f;
    p = p * r2 + 8.3333333e-03f;
    p = p * r2 - 1.6666667e-01f;
#endif
    return r + r * (r2 * p);
}

static rmk_real cos_poly(rmk_real r)
{
    rmk_real r2 = r * r;
#if RMK_REAL_DOUBLE
    rmk_real p = 4.7794773323873853e-14;                 /* 1/16! */
    p = p * r2 - 1.1470745597729725e-11;                 /* 1/14! */
    p = p * r2 + 2.0876756987868099e-09;                 /* 1/12! */
    p = p * r2 - 2.7557319223985891e-07;                 /* 1/10! */
    p = p * r2 + 2.4801587301587302e-05;                 /* 1/8!  */
    p = p * r2 - 1.3888888888888889e-03;                 /* 1/6!  */
    p = p * r2 + 4.1666666666666667e-02;                 /* 1/4!  */
    p = p * r2 - 0.5;                                    /* 1/2!  */
#else
    rmk_real p = -2.7557319e-07f;                        /* 1/10! */
    p = p * r2 + 2.4801587e-05f;
    p = p * r2 - 1.3888889e-03f;
    p = p * r2 + 4.1666667e-02f;
    p = p * r2 - 0.5f;
#endif
    return R1 + r2 * p;
}

int rmk_geom_sincos(rmk_real angle, rmk_real *s, rmk_real *c)
{
    rmk_real kf;
    rmk_real r;
    rmk_real sr;
    rmk_real cr;
    int k;
    if (s == NULL || c == NULL) {
        return RMK_E_ARG;
    }
    if (!rmk_isfinite(angle)) {
        return RMK_E_NONFINITE;
    }
    if (rmk_abs(angle) > RMK_GEOM_ANGLE_MAX) {
        return RMK_E_RANGE;
    }
    /* Nearest integer to angle * 2/pi (|k| <= 652 fits an int). */
    kf = angle * RMK_2OPI;
    k = (int)(kf + (kf >= R0 ? RMK_R(0.5) : RMK_R(-0.5)));
    kf = (rmk_real)k;
    r = ((angle - kf * RMK_PIO2_1) - kf * RMK_PIO2_2) - kf * RMK_PIO2_3;
    sr = sin_poly(r);
    cr = cos_poly(r);
    switch (((k % 4) + 4) % 4) { /* quadrant, also for negative k */
    case 0: *s = sr; *c = cr; break;
    case 1: *s = cr; *c = -sr; break;
    case 2: *s = -sr; *c = -cr; break;
    default: *s = -cr; *c = sr; break;
    }
    return RMK_OK;
}
