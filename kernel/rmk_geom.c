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

rmk_real rmk_geom_seg_dist2(const rmk_real p[2], const rmk_real a[2], const rmk_real b[2],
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
    for (i = 0u; i < n; i++) { /* n points */
        if (!fin2(xy[2u * i], xy[2u * i + 1u])) {
            return RMK_E_NONFINITE;
        }
    }
    for (i = 0u; i + 1u < n; i++) { /* n - 1 consecutive pairs */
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
    for (i = 0u; i < n; i++) { /* n vertices */
        const rmk_real *a = xy + 2u * ((i + n - 1u) % n);
        const rmk_real *b = xy + 2u * i;
        const rmk_real *c = xy + 2u * ((i + 1u) % n);
        if (rmk_orient2d(a, b, c) == 0 &&
            (b[0] - a[0]) * (c[0] - b[0]) + (b[1] - a[1]) * (c[1] - b[1]) < R0) {
            return RMK_E_DEGENERATE;
        }
    }
    /* Non-adjacent edges must not share a point: n (n - 3) / 2 pairs. */
    for (i = 0u; i < n; i++) {
        for (j = i + 2u; j < n; j++) {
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
    for (i = 0u; i < g->n; i++) { /* n nodes */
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
 * r0 = a^2 / b^2 it is X = (x0 r0 / (w + r0 - 1), y0 / w), where w > 0 is
 * the unique root of
 *     G(w) = (r0 z0 / (w + r0 - 1))^2 + (z1 / w)^2 - 1,  z = (x0/a, y0/b),
 * which decreases on w > 0. Then P - X = (w - 1) (x0 / (w + r0 - 1), y0 / w)
 * and the signed distance is (w - 1) |(x0 / (w + r0 - 1), y0 / w)|.
 * Bisection for w keeps relative precision when w is tiny (points near
 * the major axis, inside): geometric midpoints while the bracket spans
 * more than a factor 4, arithmetic ones after. */
static rmk_real ellipse_quadrant(rmk_real a, rmk_real b, rmk_real x0, rmk_real y0)
{
    rmk_real z0;
    rmk_real z1;
    rmk_real r0;
    rmk_real rm1;
    rmk_real lo;
    rmk_real hi;
    rmk_real w;
    rmk_real u;
    rmk_real v;
    unsigned k;
    if (y0 == R0) {
        rmk_real a2b2 = a * a - b * b;
        if (x0 * a < a2b2) { /* inside, below the evolute's cusp: nearest point off the axis */
            rmk_real xe = a * a * x0 / a2b2;
            rmk_real q = xe / a;
            rmk_real ye = b * rmk_sqrt(rmk_max(R0, R1 - q * q));
            rmk_real dx = xe - x0;
            return -rmk_sqrt(dx * dx + ye * ye);
        }
        return x0 - a;
    }
    if (x0 == R0) {
        return y0 - b;
    }
    z0 = x0 / a;
    z1 = y0 / b;
    r0 = (a / b) * (a / b);
    rm1 = r0 - R1;
    /* Bracket: G(lo) >= 0 (one term alone reaches 1 there), G(hi) <= 0. */
    lo = rmk_max(z1, r0 * (z0 - R1) + R1);
    {
        rmk_real g = z0 * z0 + z1 * z1 - R1;
        if (g == R0) {
            return R0;
        }
        if (g < R0) {
            hi = R1;
        } else {
            rmk_real w0 = r0 * z0;
            hi = rmk_sqrt(w0 * w0 + z1 * z1);
        }
    }
    w = lo;
    for (k = 0u; k < RMK_GEOM_ELLIPSE_ITERS; k++) { /* fixed bound, see header */
        rmk_real n0;
        rmk_real n1;
        rmk_real gw;
        w = (hi > RMK_R(4.0) * lo) ? rmk_sqrt(lo) * rmk_sqrt(hi) : RMK_R(0.5) * (lo + hi);
        if (!(w > lo && w < hi)) {
            break; /* the bracket cannot shrink in rmk_real */
        }
        n0 = r0 * z0 / (w + rm1);
        n1 = z1 / w;
        gw = (n0 * n0 + n1 * n1) - R1;
        if (gw > R0) {
            lo = w;
        } else if (gw < R0) {
            hi = w;
        } else {
            break;
        }
    }
    u = x0 / (w + rm1);
    v = y0 / w;
    return (w - R1) * rmk_sqrt(u * u + v * v);
}

static rmk_real phi_ellipse(const rmk_geom_ellipse *e, const rmk_real p[2])
{
    rmk_real lx;
    rmk_real ly;
    to_local(p, e->cx, e->cy, e->c, e->s, &lx, &ly);
    lx = rmk_abs(lx);
    ly = rmk_abs(ly);
    if (e->a >= e->b) {
        return ellipse_quadrant(e->a, e->b, lx, ly);
    }
    return ellipse_quadrant(e->b, e->a, ly, lx);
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
    for (i = 0u; i < pg->n; i++) { /* n edges */
        const rmk_real *a = pg->xy + 2u * i;
        const rmk_real *b = pg->xy + 2u * ((i + 1u == pg->n) ? 0u : i + 1u);
        rmk_real d2 = rmk_geom_seg_dist2(p, a, b, NULL);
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
    for (i = 0u; i + 1u < c->n; i++) { /* n - 1 segments */
        best = rmk_min(best, rmk_geom_seg_dist2(p, c->xy + 2u * i, c->xy + 2u * i + 2u, NULL));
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

/* ------------------------------------------------------------ evaluation */

rmk_real rmk_geom_eval(const rmk_geom *g, const rmk_real p[2])
{
    rmk_real stack[RMK_GEOM_MAX_DEPTH];
    unsigned sp = 0u;
    size_t i;
    size_t n = g->n < g->capacity ? g->n : g->capacity;
    for (i = 0u; i < n; i++) { /* one pass over the nodes */
        const rmk_geom_node *nd = &g->node[i];
        if (is_op(nd->kind)) {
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
    for (i = 1u; i < n; i++) { /* n points */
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
    for (i = 0u; i < g->n; i++) { /* one pass over the nodes */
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
