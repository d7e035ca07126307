/*
 * bench_geom_target.c - instructions per phi call of each rmk_geom
 * primitive on the targets (the counterpart of bench/bench_geom.c), and of
 * rmk_geom_corner_fn.
 *
 * Each primitive is a one-node geometry; its phi (rmk_geom_node_phi) is
 * measured call by call at BG_NPTS points: a third near the boundary
 * (a point of the box around the shape projected onto phi = 0 with
 * rmk_project_point, then moved by up to 2% of the shape's size), the rest
 * uniform in that box grown by half its size on every side (inside and
 * outside). The ellipse is also measured with a frozen copy of the
 * pre-Newton code (bisection, RMK_GEOM_ELLIPSE_ITERS = 40 / 72 steps)
 * on the same points, and the largest difference between the two is
 * printed. Points come from a 32-bit LCG and basic IEEE operations, so
 * they are the same bits on every target of one real type. One JSON line
 * per primitive: mean instructions near / away from the boundary, mean
 * and max over all points.
 *
 * The same points also go through rmk_geom_phi and rmk_geom_phi_grad of
 * the one-node geometry (phi_instr_*, grad_instr_*: the whole entry point,
 * the CSG pass included), with grad_same_phi = 1 if the two returned the
 * same bits everywhere; and both are measured on the rotating-ellipse
 * domain of demo/rmk_demo_move.c ([-1, 1]^2 minus the ellipse 0.5 x 0.2,
 * at 8 angles of its turn, 96 points each).
 */
#include "bench_target.h"
#include "rmk_geom.h"
#include "rmk_math.h"
#include "rmk_project.h"

#define BG_NPTS 96u

static rmk_real bg_pts[2u * BG_NPTS];
static rmk_geom_node bg_nodes[8];
static rmk_geom bg_g;
static volatile rmk_real bg_sink;

/* The CASES polygon (10 vertices) and a 3-point polyline. */
static const rmk_real bg_poly[20] = {
    RMK_R(-0.4), RMK_R(-0.5), RMK_R(0.4), RMK_R(-0.2), RMK_R(0.4), RMK_R(-0.7),
    RMK_R(1.5), RMK_R(-0.4), RMK_R(0.9), RMK_R(0.1), RMK_R(1.6), RMK_R(0.8),
    RMK_R(0.5), RMK_R(0.5), RMK_R(0.2), RMK_R(1.0), RMK_R(0.1), RMK_R(0.4),
    RMK_R(-0.7), RMK_R(0.7) };
static const rmk_real bg_line[6] = { RMK_R(-1.0), RMK_R(0.0), RMK_R(0.0), RMK_R(0.5),
                                     RMK_R(1.0), RMK_R(0.0) };

/* ------------------------------------------------------------------ the old ellipse */

/* Frozen copy of the ellipse distance before the Newton iteration:
 * bisection on w for G(w) = (r0 z0 / (w + r0 - 1))^2 + (z1 / w)^2 - 1,
 * geometric midpoints while the bracket spans more than a factor 4. */
static rmk_real bg_old_quadrant(rmk_real a, rmk_real b, rmk_real x0, rmk_real y0)
{
    rmk_real z0, z1, r0, rm1, lo, hi, w, u, v;
    unsigned k;
    if (y0 == RMK_R(0.0)) {
        rmk_real a2b2 = a * a - b * b;
        if (x0 * a < a2b2) {
            rmk_real xe = a * a * x0 / a2b2;
            rmk_real q = xe / a;
            rmk_real ye = b * rmk_sqrt(rmk_max(RMK_R(0.0), RMK_R(1.0) - q * q));
            rmk_real dx = xe - x0;
            return -rmk_sqrt(dx * dx + ye * ye);
        }
        return x0 - a;
    }
    if (x0 == RMK_R(0.0)) {
        return y0 - b;
    }
    z0 = x0 / a;
    z1 = y0 / b;
    r0 = (a / b) * (a / b);
    rm1 = r0 - RMK_R(1.0);
    lo = rmk_max(z1, r0 * (z0 - RMK_R(1.0)) + RMK_R(1.0));
    {
        rmk_real g = z0 * z0 + z1 * z1 - RMK_R(1.0);
        if (g == RMK_R(0.0)) {
            return RMK_R(0.0);
        }
        if (g < RMK_R(0.0)) {
            hi = RMK_R(1.0);
        } else {
            rmk_real w0 = r0 * z0;
            hi = rmk_sqrt(w0 * w0 + z1 * z1);
        }
    }
    w = lo;
    for (k = 0u; k < RMK_GEOM_ELLIPSE_ITERS; k++) { /* bound: RMK_GEOM_ELLIPSE_ITERS */
        rmk_real n0, n1, gw;
        w = (hi > RMK_R(4.0) * lo) ? rmk_sqrt(lo) * rmk_sqrt(hi) : RMK_R(0.5) * (lo + hi);
        if (!(w > lo && w < hi)) {
            break;
        }
        n0 = r0 * z0 / (w + rm1);
        n1 = z1 / w;
        gw = (n0 * n0 + n1 * n1) - RMK_R(1.0);
        if (gw > RMK_R(0.0)) {
            lo = w;
        } else if (gw < RMK_R(0.0)) {
            hi = w;
        } else {
            break;
        }
    }
    u = x0 / (w + rm1);
    v = y0 / w;
    return (w - RMK_R(1.0)) * rmk_sqrt(u * u + v * v);
}

static rmk_real bg_old_ellipse(const rmk_geom_ellipse *e, const rmk_real p[2])
{
    rmk_real dx = p[0] - e->cx;
    rmk_real dy = p[1] - e->cy;
    rmk_real lx = rmk_abs(e->c * dx + e->s * dy);
    rmk_real ly = rmk_abs(e->c * dy - e->s * dx);
    return e->a >= e->b ? bg_old_quadrant(e->a, e->b, lx, ly) : bg_old_quadrant(e->b, e->a, ly, lx);
}

/* ------------------------------------------------------------------ points */

static uint32_t bg_seed;

/* Uniform in [0, 1) with 16 bits (exact in every real type). */
static rmk_real bg_unit(void)
{
    bg_seed = bg_seed * 1664525u + 1013904223u;
    return (rmk_real)(bg_seed >> 16) * RMK_R(1.52587890625e-05);
}

/* The measurement points of the finished one-node geometry bg_g. */
static int bg_points(void)
{
    rmk_real box[4];
    rmk_real w, h, size;
    rmk_sdf sdf;
    rmk_project_params prm;
    uint32_t i;
    if (rmk_geom_bbox(&bg_g, box) != RMK_OK || rmk_geom_sdf(&bg_g, &sdf) != RMK_OK) {
        return -1;
    }
    w = box[2] - box[0];
    h = box[3] - box[1];
    size = rmk_max(w, h);
    prm.h = size / RMK_R(8.0);
    prm.tol = size * RMK_R(1e-5);
    prm.max_iter = 8u;
    bg_seed = 2024u;
    for (i = 0u; i < BG_NPTS; i++) {
        rmk_real p[2];
        p[0] = box[0] - RMK_R(0.5) * w + RMK_R(2.0) * w * bg_unit();
        p[1] = box[1] - RMK_R(0.5) * h + RMK_R(2.0) * h * bg_unit();
        if (i % 3u == 0u) {
            rmk_real q[2];
            if (rmk_project_point(&sdf, p, &prm, q, NULL) == RMK_OK) {
                p[0] = q[0] + RMK_R(0.04) * size * (bg_unit() - RMK_R(0.5));
                p[1] = q[1] + RMK_R(0.04) * size * (bg_unit() - RMK_R(0.5));
            }
        }
        bg_pts[2u * i] = p[0];
        bg_pts[2u * i + 1u] = p[1];
    }
    return 0;
}

/* ------------------------------------------------------------------ measurement */

typedef struct bg_stats {
    uint64_t near_sum, far_sum;
    uint32_t near_n, far_n, max;
} bg_stats;

static void bg_add(bg_stats *s, uint32_t i, uint32_t instr)
{
    if (i % 3u == 0u) {
        s->near_sum += instr;
        s->near_n++;
    } else {
        s->far_sum += instr;
        s->far_n++;
    }
    s->max = instr > s->max ? instr : s->max;
}

/* What bg_measure times. */
enum { BG_NODE_PHI = 0, BG_OLD_ELLIPSE = 1, BG_PHI = 2, BG_PHI_GRAD = 3 };

static void bg_measure(bg_stats *s, int what)
{
    uint32_t i;
    const rmk_geom_node *nd = &bg_g.node[0];
    s->near_sum = 0u;
    s->far_sum = 0u;
    s->near_n = 0u;
    s->far_n = 0u;
    s->max = 0u;
    for (i = 0u; i < BG_NPTS; i++) {
        const rmk_real *p = bg_pts + 2u * i;
        uint32_t instr;
        rmk_real phi;
        if (what == BG_OLD_ELLIPSE) {
            bench_start();
            phi = bg_old_ellipse(&nd->u.ellipse, p);
            instr = bench_stop();
        } else if (what == BG_PHI) {
            bench_start();
            phi = rmk_geom_phi(p, &bg_g);
            instr = bench_stop();
        } else if (what == BG_PHI_GRAD) {
            rmk_real g[2];
            bench_start();
            phi = rmk_geom_phi_grad(p, g, &bg_g);
            instr = bench_stop();
            bg_sink = g[0] + g[1];
        } else {
            bench_start();
            phi = rmk_geom_node_phi(nd, p);
            instr = bench_stop();
        }
        bg_sink = phi;
        bg_add(s, i, instr);
    }
}

static void bg_json_stats(const char *prefix, const bg_stats *s)
{
    char key[32];
    const char *suffix[4] = { "near_mean", "far_mean", "mean", "max" };
    unsigned k;
    for (k = 0u; k < 4u; k++) {
        unsigned n = 0u;
        const char *c;
        for (c = prefix; *c != '\0' && n < 12u; c++) { /* bound: 12 characters */
            key[n++] = *c;
        }
        for (c = suffix[k]; *c != '\0' && n < 31u; c++) { /* bound: 31 characters */
            key[n++] = *c;
        }
        key[n] = '\0';
        if (k == 0u) {
            bench_json_ratio(key, s->near_sum, s->near_n);
        } else if (k == 1u) {
            bench_json_ratio(key, s->far_sum, s->far_n);
        } else if (k == 2u) {
            bench_json_ratio(key, s->near_sum + s->far_sum, (uint64_t)s->near_n + s->far_n);
        } else {
            bench_json_u32(key, s->max);
        }
    }
}

/* 1 if rmk_geom_phi_grad returns rmk_geom_phi's bits at every point. */
static uint32_t bg_grad_same(void)
{
    uint32_t i;
    for (i = 0u; i < BG_NPTS; i++) {
        rmk_real g[2];
        volatile rmk_real a = rmk_geom_phi(bg_pts + 2u * i, &bg_g);
        volatile rmk_real b = rmk_geom_phi_grad(bg_pts + 2u * i, g, &bg_g);
        const volatile unsigned char *x = (const volatile unsigned char *)&a;
        const volatile unsigned char *y = (const volatile unsigned char *)&b;
        uint32_t k;
        for (k = 0u; k < sizeof(rmk_real); k++) { /* bound: the bytes of a real */
            if (x[k] != y[k]) {
                return 0u;
            }
        }
    }
    return 1u;
}

/* Largest |new - old| of the ellipse over the points, in units of
 * RMK_REAL_EPSILON times the larger semi-axis (rounded up). */
static uint32_t bg_ellipse_diff(void)
{
    const rmk_geom_ellipse *e = &bg_g.node[0].u.ellipse;
    rmk_real worst = RMK_R(0.0);
    rmk_real unit = RMK_REAL_EPSILON * rmk_max(e->a, e->b);
    uint32_t i;
    for (i = 0u; i < BG_NPTS; i++) {
        rmk_real d = rmk_geom_node_phi(&bg_g.node[0], bg_pts + 2u * i) -
                     bg_old_ellipse(e, bg_pts + 2u * i);
        worst = rmk_max(worst, rmk_abs(d));
    }
    return (uint32_t)(worst / unit) + 1u;
}

static void bg_case(const char *name, int st)
{
    bg_stats s;
    bg_stats old;
    if (st != RMK_OK || rmk_geom_finish(&bg_g, NULL) != RMK_OK || bg_points() != 0) {
        bench_fail("geom", name);
        return;
    }
    bg_measure(&s, BG_NODE_PHI);
    bench_json_begin("geom");
    bench_json_str("prim", name);
    bench_json_u32("points", BG_NPTS);
    bg_json_stats("instr_", &s);
    bg_measure(&s, BG_PHI);
    bg_json_stats("phi_instr_", &s);
    bg_measure(&s, BG_PHI_GRAD);
    bg_json_stats("grad_instr_", &s);
    bench_json_u32("grad_same_phi", bg_grad_same());
    if (bg_g.node[0].kind == RMK_GEOM_ELLIPSE) {
        bg_measure(&old, BG_OLD_ELLIPSE);
        bg_json_stats("old_instr_", &old);
        bench_json_u32("max_diff_eps_a", bg_ellipse_diff());
    }
    bench_json_end();
}

/* rmk_geom_corner_fn on a rect with two holes, the polygon and a rotated
 * box (4 + 10 + 4 corners, all on the boundary), from two sets of points:
 * "near": within 0.05 of a polygon vertex or an outer corner, radius 0.25
 * (as the mover asks for a corner's new place near its old one); "random":
 * uniform in the bounding box, radius 0.5. */
static void bg_corner_case(void)
{
    static const rmk_real outer[8] = { RMK_R(-1.5), RMK_R(-1.5), RMK_R(2.5), RMK_R(-1.5),
                                       RMK_R(2.5), 2, RMK_R(-1.5), 2 };
    rmk_real box[4];
    unsigned set;
    int st = rmk_geom_init(&bg_g, bg_nodes, 8u);
    st = st == RMK_OK ? rmk_geom_add_box(&bg_g, outer[0], outer[1], outer[4], outer[5]) : st;
    st = st == RMK_OK ? rmk_geom_add_polygon(&bg_g, bg_poly, 10u) : st;
    st = st == RMK_OK ? rmk_geom_add_op(&bg_g, RMK_GEOM_DIFFERENCE) : st;
    st = st == RMK_OK ? rmk_geom_add_rotated_box(&bg_g, RMK_R(1.8), RMK_R(1.4), RMK_R(0.3),
                                                 RMK_R(0.2), RMK_R(0.6), RMK_R(0.8)) : st;
    st = st == RMK_OK ? rmk_geom_add_op(&bg_g, RMK_GEOM_DIFFERENCE) : st;
    if (st != RMK_OK || rmk_geom_finish(&bg_g, NULL) != RMK_OK ||
        rmk_geom_bbox(&bg_g, box) != RMK_OK) {
        bench_fail("geom_corner", "set-up failed");
        return;
    }
    for (set = 0u; set < 2u; set++) {
        uint64_t sum = 0u;
        uint32_t i, max = 0u, found_n = 0u;
        bg_seed = 77u;
        for (i = 0u; i < BG_NPTS; i++) {
            rmk_real p[2];
            rmk_real out[2];
            bool found = false;
            uint32_t instr;
            if (set == 0u) {
                uint32_t k = i % 14u;
                const rmk_real *c = (k < 10u) ? bg_poly + 2u * k : outer + 2u * (k - 10u);
                p[0] = c[0] + RMK_R(0.1) * (bg_unit() - RMK_R(0.5));
                p[1] = c[1] + RMK_R(0.1) * (bg_unit() - RMK_R(0.5));
            } else {
                p[0] = box[0] + (box[2] - box[0]) * bg_unit();
                p[1] = box[1] + (box[3] - box[1]) * bg_unit();
            }
            bench_start();
            st = rmk_geom_corner_fn(p, set == 0u ? RMK_R(0.25) : RMK_R(0.5), out, &found, &bg_g);
            instr = bench_stop();
            if (st != RMK_OK) {
                bench_fail("geom_corner", "rmk_geom_corner_fn failed");
                return;
            }
            found_n += found ? 1u : 0u;
            sum += instr;
            max = instr > max ? instr : max;
        }
        bench_json_begin("geom_corner");
        bench_json_str("points_set", set == 0u ? "near" : "random");
        bench_json_u32("nodes", (uint32_t)bg_g.n);
        bench_json_u32("points", BG_NPTS);
        bench_json_u32("found", found_n);
        bench_json_ratio("instr_mean", sum, BG_NPTS);
        bench_json_u32("instr_max", max);
        bench_json_end();
    }
}

/* rmk_geom_phi and rmk_geom_phi_grad on the rotating-ellipse domain of
 * demo/rmk_demo_move.c at 8 angles (k / 8 of a half turn; the ellipse is
 * symmetric), the points as for the primitives (from the domain's
 * bounding box, a third projected near its boundary, outer or hole). */
static void bg_demo_case(void)
{
    bg_stats phi_s;
    bg_stats grad_s;
    bg_stats s;
    uint32_t k;
    uint32_t same = 1u;
    phi_s.near_sum = phi_s.far_sum = grad_s.near_sum = grad_s.far_sum = 0u;
    phi_s.near_n = phi_s.far_n = grad_s.near_n = grad_s.far_n = 0u;
    phi_s.max = grad_s.max = 0u;
    for (k = 0u; k < 8u; k++) { /* bound: 8 angles */
        rmk_real sn;
        rmk_real cs;
        int st = rmk_geom_sincos(RMK_R(0.39269908169872414) * (rmk_real)k, &sn, &cs); /* k pi / 8 */
        st = st == RMK_OK ? rmk_geom_init(&bg_g, bg_nodes, 8u) : st;
        st = st == RMK_OK ? rmk_geom_add_box(&bg_g, RMK_R(-1.0), RMK_R(-1.0), RMK_R(1.0), RMK_R(1.0)) : st;
        st = st == RMK_OK ? rmk_geom_add_ellipse(&bg_g, RMK_R(0.0), RMK_R(0.0), RMK_R(0.5), RMK_R(0.2),
                                                 cs, sn) : st;
        st = st == RMK_OK ? rmk_geom_add_op(&bg_g, RMK_GEOM_DIFFERENCE) : st;
        if (st != RMK_OK || rmk_geom_finish(&bg_g, NULL) != RMK_OK || bg_points() != 0) {
            bench_fail("geom_grad", "demo domain set-up failed");
            return;
        }
        bg_measure(&s, BG_PHI);
        phi_s.near_sum += s.near_sum;
        phi_s.far_sum += s.far_sum;
        phi_s.near_n += s.near_n;
        phi_s.far_n += s.far_n;
        phi_s.max = s.max > phi_s.max ? s.max : phi_s.max;
        bg_measure(&s, BG_PHI_GRAD);
        grad_s.near_sum += s.near_sum;
        grad_s.far_sum += s.far_sum;
        grad_s.near_n += s.near_n;
        grad_s.far_n += s.far_n;
        grad_s.max = s.max > grad_s.max ? s.max : grad_s.max;
        same = bg_grad_same() != 0u ? same : 0u;
    }
    bench_json_begin("geom_grad");
    bench_json_str("domain", "rotating_ellipse");
    bench_json_u32("nodes", (uint32_t)bg_g.n);
    bench_json_u32("points", 8u * BG_NPTS);
    bg_json_stats("phi_instr_", &phi_s);
    bg_json_stats("grad_instr_", &grad_s);
    bench_json_u32("grad_same_phi", same);
    bench_json_end();
}

void bench_geom(void)
{
    rmk_geom *g = &bg_g;
    int st;
    st = rmk_geom_init(g, bg_nodes, 8u);
    bg_case("circle", st == RMK_OK ? rmk_geom_add_circle(g, RMK_R(0.25), RMK_R(-0.5), RMK_R(1.5)) : st);
    st = rmk_geom_init(g, bg_nodes, 8u);
    bg_case("ellipse_1.001", st == RMK_OK ? rmk_geom_add_ellipse(g, 0, 0, RMK_R(1.001), 1, 1, 0) : st);
    st = rmk_geom_init(g, bg_nodes, 8u);
    bg_case("ellipse_2", st == RMK_OK ? rmk_geom_add_ellipse(g, 0, 0, 2, 1, 1, 0) : st);
    st = rmk_geom_init(g, bg_nodes, 8u);
    bg_case("ellipse_2_rot", st == RMK_OK ? rmk_geom_add_ellipse(g, RMK_R(0.3), RMK_R(-0.2), 2, 1,
                                                                 RMK_R(0.6), RMK_R(0.8)) : st);
    st = rmk_geom_init(g, bg_nodes, 8u);
    bg_case("ellipse_10", st == RMK_OK ? rmk_geom_add_ellipse(g, 0, 0, 10, 1, 1, 0) : st);
    st = rmk_geom_init(g, bg_nodes, 8u);
    bg_case("ellipse_100", st == RMK_OK ? rmk_geom_add_ellipse(g, 0, 0, 100, 1, 1, 0) : st);
    st = rmk_geom_init(g, bg_nodes, 8u);
    bg_case("box", st == RMK_OK ? rmk_geom_add_box(g, RMK_R(-0.5), RMK_R(-0.65), RMK_R(1.5), RMK_R(0.15)) : st);
    st = rmk_geom_init(g, bg_nodes, 8u);
    bg_case("box_rot", st == RMK_OK ? rmk_geom_add_rotated_box(g, RMK_R(0.5), RMK_R(-0.25), 1, RMK_R(0.4),
                                                               RMK_R(0.6), RMK_R(0.8)) : st);
    st = rmk_geom_init(g, bg_nodes, 8u);
    bg_case("polygon_10", st == RMK_OK ? rmk_geom_add_polygon(g, bg_poly, 10u) : st);
    st = rmk_geom_init(g, bg_nodes, 8u);
    bg_case("capsule_3", st == RMK_OK ? rmk_geom_add_capsule(g, bg_line, 3u, RMK_R(0.2)) : st);
    st = rmk_geom_init(g, bg_nodes, 8u);
    bg_case("naca0012", st == RMK_OK ? rmk_geom_add_naca4(g, 0, 0, 1, RMK_R(0.12), 1, 0) : st);
    bg_corner_case();
    bg_demo_case();
}
