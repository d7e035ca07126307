/*
 * rmk_split.c - edge split: a new vertex on an edge, 2 triangles become 4
 * (boundary: 1 becomes 2). See rmk_ops.h for the contract.
 *
 * Layout after splitting e = (a -> b) of t = (a, b, c) [twin o = (b -> a)
 * of t' = (b, a, d)] at the new vertex m, with t1, t2 new slots:
 *
 *   t : e = a -> m, next(e) = m -> c, prev(e) = c -> a   (only b replaced by m)
 *   t1: 3t1 = m -> b, 3t1+1 = b -> c, 3t1+2 = c -> m
 *   t': o = b -> m, next(o) = m -> d, prev(o) = d -> b   (only a replaced by m)
 *   t2: 3t2 = m -> a, 3t2+1 = a -> d, 3t2+2 = d -> m
 *
 * Twins: e <-> 3t2, o <-> 3t1, next(e) <-> 3t1+2, next(o) <-> 3t2+2, and
 * the outer twins of the old b -> c, a -> d move to 3t1+1, 3t2+1.
 * Boundary: no t', t2; e and 3t1 are boundary half-edges.
 * vtri: only the old half-edges b -> c (now m -> c) and a -> d (now m -> d)
 * changed their origin, so a vertex linked to one of them moves to its
 * copy in t1 / t2; this keeps boundary links on the boundary because the
 * copy inherits the outer twin. m links to 3t1 (m -> b), which is the
 * boundary half-edge leaving m on a boundary edge.
 */
#include "rmk_ops.h"
#include "rmk_slots.h"
#include "rmk_math.h"
#include "rmk_predicates.h"

/* Newton projection of p onto phi = 0 (see rmk_ops.h). len > 0 is the edge
 * length, which scales the difference step and the stopping tolerance. */
static int project(const rmk_sdf *sdf, rmk_real p[2], rmk_real len)
{
    /* The step is sqrt(eps) * len, but never below 16 ulps of the point,
     * so that phi's differences are not all rounding on short edges. */
    rmk_real scale = rmk_abs(p[0]) + rmk_abs(p[1]);
    rmk_real step = rmk_max(rmk_sqrt(RMK_REAL_EPSILON) * len, RMK_R(16.0) * RMK_REAL_EPSILON * scale);
    rmk_real tol = RMK_REAL_EPSILON * (len + scale);
    unsigned it;
    for (it = 0u; it < RMK_SPLIT_PROJECT_STEPS; it++) { /* bound: RMK_SPLIT_PROJECT_STEPS */
        rmk_real q[2];
        rmk_real f = sdf->phi(p, sdf->ctx);
        rmk_real fxp;
        rmk_real fxm;
        rmk_real fyp;
        rmk_real fym;
        rmk_real gx;
        rmk_real gy;
        rmk_real g2;
        if (!rmk_isfinite(f)) {
            return RMK_E_NONFINITE;
        }
        if (rmk_abs(f) <= tol) {
            break;
        }
        q[0] = p[0] + step; q[1] = p[1]; fxp = sdf->phi(q, sdf->ctx);
        q[0] = p[0] - step; fxm = sdf->phi(q, sdf->ctx);
        q[0] = p[0]; q[1] = p[1] + step; fyp = sdf->phi(q, sdf->ctx);
        q[1] = p[1] - step; fym = sdf->phi(q, sdf->ctx);
        gx = (fxp - fxm) / (RMK_R(2.0) * step);
        gy = (fyp - fym) / (RMK_R(2.0) * step);
        g2 = gx * gx + gy * gy;
        if (!rmk_isfinite(g2)) {
            return RMK_E_NONFINITE;
        }
        if (!(g2 > RMK_R(0.0))) {
            return RMK_E_REFUSED; /* flat phi: no direction to the boundary */
        }
        p[0] -= f * gx / g2;
        p[1] -= f * gy / g2;
        if (!rmk_isfinite(p[0]) || !rmk_isfinite(p[1])) {
            return RMK_E_NONFINITE;
        }
    }
    if (rmk_abs(p[0]) > RMK_MESH2_COORD_MAX || rmk_abs(p[1]) > RMK_MESH2_COORD_MAX) {
        return RMK_E_RANGE;
    }
    return RMK_OK;
}

static bool ccw(const rmk_mesh2 *m, rmk_index a, const rmk_real *p, rmk_index c)
{
    return rmk_orient2d(&m->xy[2u * (size_t)a], p, &m->xy[2u * (size_t)c]) > 0;
}

/* A boundary split whose new vertex p is off the chord (a, b) changes the
 * corner of a in (a, b, c) to (a, p, c) and that of b in (b, c, a) to
 * (b, c, p); with every triangle counter-clockwise a's or b's fan can
 * still fold (wind twice) when such a corner turns from not covering +x
 * to covering it. Only then is that fan counted (one walk). c keeps its
 * count: its two new corners together cover the sector from a to b that
 * its old corner covered, less than 2 pi. The new vertex's fan has two
 * corners of less than pi each, so it winds at most once. */
static bool split_windings_ok(const rmk_mesh2 *m, rmk_index a, rmk_index b, rmk_index c,
                              const rmk_real p[2])
{
    const rmk_real *pa = &m->xy[2u * (size_t)a];
    const rmk_real *pb = &m->xy[2u * (size_t)b];
    const rmk_real *pc = &m->xy[2u * (size_t)c];
    unsigned before_a = rmk_slots_corner_east(pa, pb, pc);
    unsigned after_a = rmk_slots_corner_east(pa, p, pc);
    unsigned before_b = rmk_slots_corner_east(pb, pc, pa);
    unsigned after_b = rmk_slots_corner_east(pb, pc, p);
    if (after_a > before_a && rmk_slots_fan_wraps(m, a) + after_a - before_a > 1u) {
        return false;
    }
    return !(after_b > before_b && rmk_slots_fan_wraps(m, b) + after_b - before_b > 1u);
}

int rmk_mesh2_split(rmk_mesh2 *m, rmk_index e, const rmk_sdf *sdf, rmk_index *new_vertex,
                    rmk_op_why *why)
{
    rmk_index o;
    rmk_index a;
    rmk_index b;
    rmk_index c;
    rmk_index d = RMK_NONE;
    rmk_index en;
    rmk_index on = RMK_NONE;
    rmk_index x_bc;
    rmk_index x_ad = RMK_NONE;
    rmk_index v;
    rmk_index t1;
    rmk_index t2 = RMK_NONE;
    rmk_real p[2];
    bool boundary;

    if (m == NULL || (sdf != NULL && sdf->phi == NULL)) {
        return rmk_slots_result(why, RMK_WHY_ARG, RMK_E_ARG);
    }
    if (!rmk_slots_edge_live(m, e)) {
        return rmk_slots_result(why, RMK_WHY_BAD_EDGE, RMK_E_INDEX);
    }
    o = m->adj[e];
    boundary = (o == RMK_NONE);
    en = rmk_edge_next(e);
    a = m->tri[e];
    b = m->tri[en];
    c = m->tri[rmk_edge_prev(e)];
    if (!boundary) {
        on = rmk_edge_next(o);
        d = m->tri[rmk_edge_prev(o)];
    }

    /* 1. Slots. */
    if (!rmk_slots_vertex_available(m)) {
        return rmk_slots_result(why, RMK_WHY_NO_VERTEX_SLOT, RMK_E_CAPACITY);
    }
    if (!rmk_slots_triangles_available(m, boundary ? 1u : 2u)) {
        return rmk_slots_result(why, RMK_WHY_NO_TRIANGLE_SLOT, RMK_E_CAPACITY);
    }

    /* 2. Position: the midpoint, projected onto the boundary. */
    {
        const rmk_real *pa = &m->xy[2u * (size_t)a];
        const rmk_real *pb = &m->xy[2u * (size_t)b];
        p[0] = RMK_R(0.5) * (pa[0] + pb[0]);
        p[1] = RMK_R(0.5) * (pa[1] + pb[1]);
        if (boundary && sdf != NULL) {
            rmk_real dx = pb[0] - pa[0];
            rmk_real dy = pb[1] - pa[1];
            rmk_real l2 = dx * dx + dy * dy;
            rmk_real mx = p[0];
            rmk_real my = p[1];
            int st = project(sdf, p, rmk_sqrt(l2));
            if (st != RMK_OK) {
                return rmk_slots_result(why, RMK_WHY_PROJECTION, st);
            }
            /* A projection that lands farther than l/4 from the chord's
             * midpoint (a chord longer than the boundary's diameter of
             * curvature, or a mesh boundary away from phi = 0) can fold a
             * fan whose new triangles are all counter-clockwise (found by
             * fuzz_ops_d32, docs/fuzzing.md): refused. */
            mx -= p[0];
            my -= p[1];
            if (RMK_R(16.0) * (mx * mx + my * my) > l2) {
                return rmk_slots_result(why, RMK_WHY_PROJECTION, RMK_E_REFUSED);
            }
        }
    }

    /* 3. Every new triangle exactly counter-clockwise. (a, m, c) and
     * (m, b, c) are tested as (a, p, c) and (b, c, p) rotated. */
    if (!ccw(m, a, p, c) || !ccw(m, c, p, b) ||
        (!boundary && (!ccw(m, b, p, d) || !ccw(m, d, p, a)))) {
        return rmk_slots_result(why, RMK_WHY_INVERTS, RMK_E_REFUSED);
    }
    /* 3b. No fan folds (found by the mover under a work budget: a
     * projected boundary split folded its neighbour's fan). */
    if (boundary && !split_windings_ok(m, a, b, c, p)) {
        return rmk_slots_result(why, RMK_WHY_INVERTS, RMK_E_REFUSED);
    }

    /* 4. Write. */
    x_bc = m->adj[en];
    if (!boundary) {
        x_ad = m->adj[on];
    }
    v = rmk_slots_take_vertex(m);
    t1 = rmk_slots_take_triangle(m);
    if (!boundary) {
        t2 = rmk_slots_take_triangle(m);
    }
    m->xy[2u * (size_t)v] = p[0];
    m->xy[2u * (size_t)v + 1u] = p[1];
    m->h[v] = RMK_R(0.5) * (m->h[a] + m->h[b]);
    m->vflag[v] = (uint8_t)(boundary ? RMK_VF_BOUNDARY : 0u);
    m->vtri[v] = (rmk_index)(3u * (size_t)t1);

    {
        rmk_index f1 = (rmk_index)(3u * (size_t)t1);
        m->tri[en] = v;
        m->tri[f1] = v;
        m->tri[f1 + 1u] = b;
        m->tri[f1 + 2u] = c;
        m->adj[f1 + 1u] = x_bc;
        if (x_bc != RMK_NONE) {
            m->adj[x_bc] = (rmk_index)(f1 + 1u);
        }
        m->adj[en] = (rmk_index)(f1 + 2u);
        m->adj[f1 + 2u] = en;
        if (m->vtri[b] == en) {
            m->vtri[b] = (rmk_index)(f1 + 1u);
        }
        if (boundary) {
            m->adj[f1] = RMK_NONE;
        } else {
            rmk_index f2 = (rmk_index)(3u * (size_t)t2);
            m->tri[on] = v;
            m->tri[f2] = v;
            m->tri[f2 + 1u] = a;
            m->tri[f2 + 2u] = d;
            m->adj[f2 + 1u] = x_ad;
            if (x_ad != RMK_NONE) {
                m->adj[x_ad] = (rmk_index)(f2 + 1u);
            }
            m->adj[on] = (rmk_index)(f2 + 2u);
            m->adj[f2 + 2u] = on;
            m->adj[e] = f2;
            m->adj[f2] = e;
            m->adj[o] = f1;
            m->adj[f1] = o;
            if (m->vtri[a] == on) {
                m->vtri[a] = (rmk_index)(f2 + 1u);
            }
        }
    }
    if (new_vertex != NULL) {
        *new_vertex = v;
    }
    return rmk_slots_result(why, RMK_WHY_NONE, RMK_OK);
}
