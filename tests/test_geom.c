/* test_geom.c - implicit geometry: every primitive against a reference
 * computed here in double by other means (brute-force segments, crossing
 * numbers, a densely sampled ellipse), CSG by definition, run-time
 * parameter changes, distinct builder errors, bounding boxes, sin/cos and
 * the Newton projection onto phi = 0. */
#include "fixtures.h"
#include "rmk_geom.h"
#include "rmk_project.h"
#include "rmk_move.h"

/* Set to 1 to print the measured errors (docs/geometry.md). */
#ifndef TG_VERBOSE
#define TG_VERBOSE 0
#endif

#define TG_PI 3.14159265358979323846

#if RMK_REAL_DOUBLE
#define TG_TOL 1e-12 /* per unit of coordinate magnitude */
#else
#define TG_TOL 3e-6
#endif

/* ------------------------------------------------------------ helpers */

static double tg_abs(double x) { return x < 0.0 ? -x : x; }

static double tg_sqrt(double x) /* Newton, for the references only */
{
    double r = x > 1.0 ? x : 1.0;
    int k;
    if (x <= 0.0) {
        return 0.0;
    }
    for (k = 0; k < 200; k++) {
        double n = 0.5 * (r + x / r);
        if (n >= r) {
            break;
        }
        r = n;
    }
    return r;
}

/* sin, cos by their series after reduction to [-pi, pi]. */
static void tg_sincos(double x, double *s, double *c)
{
    double ts;
    double tc = 1.0;
    double ss;
    double cc = 1.0;
    int k;
    while (x > TG_PI) {
        x -= 2.0 * TG_PI;
    }
    while (x < -TG_PI) {
        x += 2.0 * TG_PI;
    }
    ts = x;
    ss = x;
    for (k = 1; k <= 30; k++) {
        ts *= -x * x / ((2.0 * k) * (2.0 * k + 1.0));
        tc *= -x * x / ((2.0 * k - 1.0) * (2.0 * k));
        ss += ts;
        cc += tc;
    }
    *s = ss;
    *c = cc;
}

/* Squared distance from (px, py) to the segment a-b, by projecting onto
 * the line and clamping. */
static double tg_seg2(double px, double py, double ax, double ay, double bx, double by)
{
    double ex = bx - ax, ey = by - ay;
    double l2 = ex * ex + ey * ey;
    double t = l2 > 0.0 ? ((px - ax) * ex + (py - ay) * ey) / l2 : 0.0;
    double qx, qy;
    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    qx = ax + t * ex - px;
    qy = ay + t * ey - py;
    return qx * qx + qy * qy;
}

/* Distance to a closed polygon (closed = 1) or open polyline of n points. */
static double tg_poly_dist(const double *xy, size_t n, int closed, double px, double py)
{
    double best = 1e300;
    size_t i;
    size_t m = closed ? n : n - 1u;
    for (i = 0u; i < m; i++) {
        size_t j = (i + 1u) % n;
        double d = tg_seg2(px, py, xy[2 * i], xy[2 * i + 1], xy[2 * j], xy[2 * j + 1]);
        best = d < best ? d : best;
    }
    return tg_sqrt(best);
}

/* Crossing number with the intersection abscissa by division. */
static int tg_poly_inside(const double *xy, size_t n, double px, double py)
{
    int in = 0;
    size_t i;
    for (i = 0u; i < n; i++) {
        size_t j = (i + 1u) % n;
        double ax = xy[2 * i], ay = xy[2 * i + 1], bx = xy[2 * j], by = xy[2 * j + 1];
        if ((ay > py) != (by > py)) {
            double x = ax + (py - ay) * (bx - ax) / (by - ay);
            if (px < x) {
                in = !in;
            }
        }
    }
    return in;
}

static double tg_signed_poly(const double *xy, size_t n, double px, double py)
{
    double d = tg_poly_dist(xy, n, 1, px, py);
    return tg_poly_inside(xy, n, px, py) ? -d : d;
}

/* Signed distance to the ellipse (x/a)^2 + (y/b)^2 = 1: the best of 720
 * samples, refined by golden-section search over the neighbouring arcs. */
static double tg_ellipse(double a, double b, double x, double y)
{
    const unsigned n = 720u;
    double dc, ds, c = 1.0, s = 0.0;
    double best = 1e300;
    unsigned k, kbest = 0u;
    double lo, hi, g = 0.5 * (tg_sqrt(5.0) - 1.0);
    double in = (x / a) * (x / a) + (y / b) * (y / b) - 1.0;
    tg_sincos(2.0 * TG_PI / n, &ds, &dc);
    for (k = 0u; k < n; k++) {
        double ex = a * c - x, ey = b * s - y;
        double d = ex * ex + ey * ey;
        double c2 = c * dc - s * ds;
        if (d < best) {
            best = d;
            kbest = k;
        }
        s = s * dc + c * ds;
        c = c2;
    }
    lo = 2.0 * TG_PI * ((double)kbest - 1.0) / n;
    hi = 2.0 * TG_PI * ((double)kbest + 1.0) / n;
    for (k = 0u; k < 80u; k++) {
        double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
        double s1, c1, s2, c2, f1, f2;
        tg_sincos(m1, &s1, &c1);
        tg_sincos(m2, &s2, &c2);
        f1 = (a * c1 - x) * (a * c1 - x) + (b * s1 - y) * (b * s1 - y);
        f2 = (a * c2 - x) * (a * c2 - x) + (b * s2 - y) * (b * s2 - y);
        if (f1 < f2) {
            hi = m2;
        } else {
            lo = m1;
        }
        best = f1 < best ? f1 : best;
        best = f2 < best ? f2 : best;
    }
    best = tg_sqrt(best);
    return in < 0.0 ? -best : best;
}

static double tg_uniform(rmk_rng *r, double lo, double hi)
{
    return lo + (hi - lo) * rmk_rng_unit(r);
}

/* A one-node geometry. */
static rmk_geom_node tg_nodes[2u * RMK_GEOM_MAX_DEPTH + 8u];
static rmk_geom tg_g;

static rmk_real tg_phi(double x, double y)
{
    rmk_real p[2];
    p[0] = (rmk_real)x;
    p[1] = (rmk_real)y;
    return rmk_geom_eval(&tg_g, p);
}

/* The CASES polygon. */
static const double tg_cases_poly[20] = {
    -0.4, -0.5, 0.4, -0.2, 0.4, -0.7, 1.5, -0.4, 0.9, 0.1,
    1.6, 0.8, 0.5, 0.5, 0.2, 1.0, 0.1, 0.4, -0.7, 0.7 };

static unsigned tg_samples(const rmk_test *t, unsigned full) { return t->quick ? full / 10u : full; }

/* ------------------------------------------------------------ primitives */

static void test_circle_phi_is_distance_to_the_circle(rmk_test *t)
{
    rmk_rng rng;
    unsigned i, n = tg_samples(t, 20000u), bad = 0u;
    double worst = 0.0;
    rmk_rng_seed(&rng, 1u);
    RMK_CHECK_INT(t, rmk_geom_init(&tg_g, tg_nodes, 4u), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_circle(&tg_g, RMK_R(0.25), RMK_R(-0.5), RMK_R(1.5)), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_finish(&tg_g, NULL), RMK_OK);
    for (i = 0u; i < n; i++) {
        double x = (double)(rmk_real)tg_uniform(&rng, -3.0, 3.0);
        double y = (double)(rmk_real)tg_uniform(&rng, -3.0, 3.0);
        double dx = x - 0.25, dy = y + 0.5;
        double want = tg_sqrt(dx * dx + dy * dy) - 1.5;
        double err = tg_abs((double)tg_phi(x, y) - want);
        worst = err > worst ? err : worst;
        bad += err > 4.0 * TG_TOL ? 1u : 0u;
    }
    RMK_CHECK_INT(t, bad, 0);
    if (TG_VERBOSE) { rmk_test_puts("circle max err "); rmk_test_putd(worst * 1e12, 3); rmk_test_puts("e-12\n"); }
}

/* Axis-aligned and rotated boxes against the distance to their four
 * edges with a crossing-number sign. */
static void test_box_phi_matches_distance_to_its_edges(rmk_test *t)
{
    rmk_rng rng;
    unsigned pass, i, n = tg_samples(t, 10000u), bad = 0u, inside = 0u;
    rmk_rng_seed(&rng, 2u);
    for (pass = 0u; pass < 2u; pass++) {
        double cx = 0.5, cy = -0.25, hx = 1.0, hy = 0.4;
        double c = pass ? 0.6 : 1.0, s = pass ? 0.8 : 0.0;
        double xy[8];
        const double ux[4] = { -1, 1, 1, -1 }, uy[4] = { -1, -1, 1, 1 };
        unsigned k;
        RMK_CHECK_INT(t, rmk_geom_init(&tg_g, tg_nodes, 4u), RMK_OK);
        if (pass == 0u) {
            RMK_CHECK_INT(t, rmk_geom_add_box(&tg_g, RMK_R(-0.5), RMK_R(-0.65), RMK_R(1.5), RMK_R(0.15)), RMK_OK);
        } else {
            RMK_CHECK_INT(t, rmk_geom_add_rotated_box(&tg_g, (rmk_real)cx, (rmk_real)cy, (rmk_real)hx,
                                                      (rmk_real)hy, RMK_R(0.6), RMK_R(0.8)), RMK_OK);
            c = (double)tg_g.node[0].u.box.c;
            s = (double)tg_g.node[0].u.box.s;
        }
        RMK_CHECK_INT(t, rmk_geom_finish(&tg_g, NULL), RMK_OK);
        for (k = 0u; k < 4u; k++) {
            double lx = ux[k] * hx, ly = uy[k] * hy;
            xy[2 * k] = cx + c * lx - s * ly;
            xy[2 * k + 1] = cy + s * lx + c * ly;
        }
        for (i = 0u; i < n; i++) {
            double x = (double)(rmk_real)tg_uniform(&rng, -2.0, 3.0);
            double y = (double)(rmk_real)tg_uniform(&rng, -2.5, 2.0);
            double want = tg_signed_poly(xy, 4u, x, y);
            double got = (double)tg_phi(x, y);
            bad += tg_abs(got - want) > 8.0 * TG_TOL ? 1u : 0u;
            inside += got < 0.0 ? 1u : 0u;
        }
    }
    RMK_CHECK_INT(t, bad, 0);
    RMK_CHECK(t, inside > n / 20u);
}

static void test_polygon_phi_matches_brute_force_distance_and_crossing_sign(rmk_test *t)
{
    rmk_real xy[20];
    double ref[20];
    rmk_rng rng;
    unsigned i, n = tg_samples(t, 20000u), bad = 0u, wrong_sign = 0u, inside = 0u, pass;
    rmk_rng_seed(&rng, 3u);
    for (pass = 0u; pass < 2u; pass++) { /* both orientations */
        for (i = 0u; i < 10u; i++) {
            unsigned k = pass ? 9u - i : i;
            xy[2 * i] = (rmk_real)tg_cases_poly[2 * k];
            xy[2 * i + 1] = (rmk_real)tg_cases_poly[2 * k + 1];
            ref[2 * i] = (double)xy[2 * i];
            ref[2 * i + 1] = (double)xy[2 * i + 1];
        }
        RMK_CHECK_INT(t, rmk_geom_init(&tg_g, tg_nodes, 4u), RMK_OK);
        RMK_CHECK_INT(t, rmk_geom_add_polygon(&tg_g, xy, 10u), RMK_OK);
        RMK_CHECK_INT(t, rmk_geom_finish(&tg_g, NULL), RMK_OK);
        for (i = 0u; i < n; i++) {
            double x = (double)(rmk_real)tg_uniform(&rng, -1.0, 2.0);
            double y = (double)(rmk_real)tg_uniform(&rng, -1.0, 1.3);
            double want = tg_signed_poly(ref, 10u, x, y);
            double got = (double)tg_phi(x, y);
            bad += tg_abs(tg_abs(got) - tg_abs(want)) > 4.0 * TG_TOL ? 1u : 0u;
            if (tg_abs(want) > 16.0 * TG_TOL) {
                wrong_sign += ((got < 0.0) != (want < 0.0)) ? 1u : 0u;
            }
            inside += want < 0.0 ? 1u : 0u;
        }
        /* Points exactly on vertices have phi = 0. */
        for (i = 0u; i < 10u; i++) {
            bad += tg_phi(ref[2 * i], ref[2 * i + 1]) != RMK_R(0.0) ? 1u : 0u;
        }
    }
    RMK_CHECK_INT(t, bad, 0);
    RMK_CHECK_INT(t, wrong_sign, 0);
    RMK_CHECK(t, inside > n / 10u && inside < 2u * n - n / 10u);
}

static void test_capsule_phi_is_polyline_distance_minus_radius(rmk_test *t)
{
    static const double pts[8] = { 0.0, 0.0, 1.0, 0.5, 1.5, -0.5, 2.5, -0.4 };
    rmk_real xy[8];
    rmk_rng rng;
    unsigned i, n = tg_samples(t, 10000u), bad = 0u, inside = 0u;
    rmk_rng_seed(&rng, 4u);
    for (i = 0u; i < 8u; i++) {
        xy[i] = (rmk_real)pts[i];
    }
    RMK_CHECK_INT(t, rmk_geom_init(&tg_g, tg_nodes, 4u), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_capsule(&tg_g, xy, 4u, RMK_R(0.2)), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_finish(&tg_g, NULL), RMK_OK);
    for (i = 0u; i < n; i++) {
        double x = (double)(rmk_real)tg_uniform(&rng, -1.0, 3.5);
        double y = (double)(rmk_real)tg_uniform(&rng, -1.5, 1.5);
        double want = tg_poly_dist(pts, 4u, 0, x, y) - 0.2;
        double got = (double)tg_phi(x, y);
        bad += tg_abs(got - want) > 4.0 * TG_TOL ? 1u : 0u;
        inside += got < 0.0 ? 1u : 0u;
    }
    RMK_CHECK_INT(t, bad, 0);
    RMK_CHECK(t, inside > 0u);
    /* r = 0: the unsigned distance, zero on the polyline. */
    tg_g.node[0].u.capsule.r = RMK_R(0.0);
    RMK_CHECK_INT(t, rmk_geom_validate(&tg_g, NULL), RMK_OK);
    RMK_CHECK(t, tg_phi(0.5, 0.25) == RMK_R(0.0) || tg_abs((double)tg_phi(0.5, 0.25)) < 4.0 * TG_TOL);
    RMK_CHECK(t, tg_phi(0.0, -1.0) > RMK_R(0.99));
}

static void test_ellipse_phi_matches_a_densely_sampled_ellipse(rmk_test *t)
{
    rmk_rng rng;
    unsigned pass, i, n = tg_samples(t, 3000u), bad = 0u, inside = 0u;
    double worst = 0.0;
#if RMK_REAL_DOUBLE
    const double tol = 1e-8;
#else
    const double tol = 2e-5;
#endif
    rmk_rng_seed(&rng, 5u);
    for (pass = 0u; pass < 3u; pass++) {
        /* CASES ellipse x^2/4 + y^2 < 1; a rotated one with a < b; a
         * nearly circular one. */
        double cx = pass == 1u ? 0.3 : 0.0, cy = pass == 1u ? -0.2 : 0.0;
        double a = pass == 0u ? 2.0 : (pass == 1u ? 0.5 : 1.0);
        double b = pass == 0u ? 1.0 : (pass == 1u ? 1.5 : 0.999);
        double c, s;
        RMK_CHECK_INT(t, rmk_geom_init(&tg_g, tg_nodes, 4u), RMK_OK);
        RMK_CHECK_INT(t, rmk_geom_add_ellipse(&tg_g, (rmk_real)cx, (rmk_real)cy, (rmk_real)a,
                                              (rmk_real)b, pass == 1u ? RMK_R(0.6) : RMK_R(1.0),
                                              pass == 1u ? RMK_R(0.8) : RMK_R(0.0)), RMK_OK);
        RMK_CHECK_INT(t, rmk_geom_finish(&tg_g, NULL), RMK_OK);
        a = (double)tg_g.node[0].u.ellipse.a;
        b = (double)tg_g.node[0].u.ellipse.b;
        c = (double)tg_g.node[0].u.ellipse.c;
        s = (double)tg_g.node[0].u.ellipse.s;
        for (i = 0u; i < n; i++) {
            double lx, ly, x, y, want, got, err;
            if (i % 10u == 0u) { /* on an axis: the special cases */
                lx = (i % 20u == 0u) ? tg_uniform(&rng, -3.0, 3.0) : 0.0;
                ly = (i % 20u == 0u) ? 0.0 : tg_uniform(&rng, -3.0, 3.0);
            } else if (i % 3u == 0u) { /* near the boundary */
                double sn, cs;
                tg_sincos(tg_uniform(&rng, -TG_PI, TG_PI), &sn, &cs);
                lx = a * cs * tg_uniform(&rng, 0.95, 1.05);
                ly = b * sn * tg_uniform(&rng, 0.95, 1.05);
            } else {
                lx = tg_uniform(&rng, -3.0, 3.0);
                ly = tg_uniform(&rng, -3.0, 3.0);
            }
            x = (double)(rmk_real)(cx + c * lx - s * ly);
            y = (double)(rmk_real)(cy + s * lx + c * ly);
            /* Reference from the rounded point, in the node's frame. */
            lx = c * (x - (double)(rmk_real)cx) + s * (y - (double)(rmk_real)cy);
            ly = c * (y - (double)(rmk_real)cy) - s * (x - (double)(rmk_real)cx);
            want = tg_ellipse(a, b, lx, ly);
            got = (double)tg_phi(x, y);
            err = tg_abs(got - want);
            worst = err > worst ? err : worst;
            bad += err > tol ? 1u : 0u;
            inside += got < 0.0 ? 1u : 0u;
        }
    }
    RMK_CHECK_INT(t, bad, 0);
    RMK_CHECK(t, inside > n / 10u);
    if (TG_VERBOSE) { rmk_test_puts("ellipse max err "); rmk_test_putd(worst * 1e12, 3); rmk_test_puts("e-12\n"); }
}

/* High-accuracy reference for the ellipse (first quadrant, a >= b): the
 * root w of G(w) = (r0 z0 / (w + r0 - 1))^2 + (z1 / w)^2 - 1 by plain
 * bisection in double until the bracket stops shrinking (G decreases on
 * w > 0; G(0+) = +inf, G <= 0 at |(r0 z0, z1)| + 1), then the distance
 * (w - 1) |(x / (w + r0 - 1), y / w)|. */
static double tg_ellipse_bisect(double a, double b, double x, double y)
{
    double z0 = x / a, z1 = y / b, r0 = (a / b) * (a / b), c = r0 - 1.0;
    double lo = 0.0, hi = tg_sqrt(r0 * z0 * r0 * z0 + z1 * z1) + 1.0, w = hi, u, v;
    int k;
    for (k = 0; k < 2200; k++) {
        double n0, n1;
        w = 0.5 * (lo + hi);
        if (!(w > lo && w < hi)) {
            break;
        }
        n0 = r0 * z0 / (w + c);
        n1 = z1 / w;
        if (n0 * n0 + n1 * n1 > 1.0) {
            lo = w;
        } else {
            hi = w;
        }
    }
    u = x / (w + c);
    v = y / w;
    return (w - 1.0) * tg_sqrt(u * u + v * v);
}

/* The Newton iteration against the bisection reference at points near
 * the boundary (within 2%), inside and outside (up to 4x the size), for
 * axis ratios 1, 2, 10 and 100, both orientations. Tolerance: 8 ulp of
 * the scale max(a, b, |x|, |y|) everywhere (measured against a long double
 * reference: at most 2.6 ulp). Also the iteration counts: mean at most 4
 * steps, none above 16 (measured: mean 1.9-3.3, max 10). */
static void test_ellipse_newton_matches_bisection_reference_for_axis_ratios(rmk_test *t)
{
    static const double ratio[4] = { 1.0, 2.0, 10.0, 100.0 };
    rmk_rng rng;
    unsigned r, i, n = tg_samples(t, 1500u), bad = 0u, steps_max = 0u, calls = 0u;
    double worst = 0.0, steps_sum = 0.0;
    rmk_rng_seed(&rng, 41u);
    for (r = 0u; r < 8u; r++) {
        /* a >= b for even r, a < b (the swapped frame) for odd r */
        double big = ratio[r / 2u] * 0.75, small = 0.75;
        rmk_real a = (rmk_real)((r & 1u) ? small : big), b = (rmk_real)((r & 1u) ? big : small);
        double da = (double)a, db = (double)b;
        for (i = 0u; i < n; i++) {
            double sn, cs, f, x, y, want, got, scale;
            unsigned steps;
            rmk_real rx, ry;
            tg_sincos(tg_uniform(&rng, -TG_PI, TG_PI), &sn, &cs);
            f = (i % 3u == 0u) ? tg_uniform(&rng, 0.98, 1.02)
                               : (i % 3u == 1u ? tg_uniform(&rng, 0.0, 1.0) : tg_uniform(&rng, 1.0, 4.0));
            rx = (rmk_real)(da * cs * f);
            ry = (rmk_real)(db * sn * f);
            x = tg_abs((double)rx);
            y = tg_abs((double)ry);
            got = (double)rmk_geom_ellipse_dist(a, b, rx, ry, &steps);
            if (x == 0.0 || y == 0.0) {
                continue; /* the closed forms: test_ellipse_phi_matches_a_densely_sampled_ellipse */
            }
            want = da >= db ? tg_ellipse_bisect(da, db, x, y) : tg_ellipse_bisect(db, da, y, x);
            scale = da > db ? da : db;
            scale = x > scale ? x : scale;
            scale = y > scale ? y : scale;
            worst = tg_abs(got - want) / scale > worst ? tg_abs(got - want) / scale : worst;
            bad += tg_abs(got - want) > 8.0 * (double)RMK_REAL_EPSILON * scale ? 1u : 0u;
            steps_max = steps > steps_max ? steps : steps_max;
            steps_sum += (double)steps;
            calls++;
        }
    }
    RMK_CHECK_INT(t, bad, 0);
    RMK_CHECK(t, calls > 7u * n);
    RMK_CHECK(t, steps_sum <= 4.0 * (double)calls);
    RMK_CHECK(t, steps_max <= 16u);
    if (TG_VERBOSE) {
        rmk_test_puts("ellipse newton: max err ");
        rmk_test_putd(worst / (double)RMK_REAL_EPSILON, 2);
        rmk_test_puts(" ulp of the scale, mean steps ");
        rmk_test_putd(steps_sum / (double)calls, 2);
        rmk_test_puts(", max ");
        rmk_test_putu(steps_max);
        rmk_test_puts("\n");
    }
}

/* The special cases keep their values: the centre (-b), points on the
 * axes (closed forms), a circle (|p| - r), and a very flat ellipse near
 * its tip, where the nearest point is off the axis. */
static void test_ellipse_special_cases_keep_their_closed_forms(rmk_test *t)
{
    rmk_rng rng;
    unsigned i, steps = 99u;
    const double tol = 8.0 * (double)RMK_REAL_EPSILON;
    rmk_rng_seed(&rng, 43u);
    RMK_CHECK_NEAR(t, rmk_geom_ellipse_dist(2, 1, 0, 0, &steps), -1.0, 0.0);
    RMK_CHECK_INT(t, steps, 0);
    RMK_CHECK_NEAR(t, rmk_geom_ellipse_dist(1, 3, 0, 0, NULL), -1.0, 0.0);
    RMK_CHECK_NEAR(t, rmk_geom_ellipse_dist(2, 1, 0, RMK_R(1.5), NULL), 0.5, 2.0 * tol);
    RMK_CHECK_NEAR(t, rmk_geom_ellipse_dist(2, 1, RMK_R(-3.0), 0, NULL), 1.0, 4.0 * tol);
    for (i = 0u; i < tg_samples(t, 400u); i++) {
        rmk_real x = (rmk_real)tg_uniform(&rng, -3.0, 3.0);
        rmk_real y = (rmk_real)tg_uniform(&rng, -3.0, 3.0);
        double want = tg_sqrt((double)x * (double)x + (double)y * (double)y) - 1.25;
        RMK_CHECK_NEAR(t, rmk_geom_ellipse_dist(RMK_R(1.25), RMK_R(1.25), x, y, &steps), want, 3.0 * tol);
        RMK_CHECK(t, steps <= 2u);
    }
    for (i = 0u; i < tg_samples(t, 200u); i++) {
        /* a / b = 1000: inside near the tip, and just off the axis */
        rmk_real x = (rmk_real)tg_uniform(&rng, 990.0, 1000.0);
        rmk_real y = (rmk_real)tg_uniform(&rng, 0.0, 0.01);
        double want = tg_ellipse_bisect(1000.0, 1.0, (double)x, (double)y);
        if (y == RMK_R(0.0)) {
            continue;
        }
        RMK_CHECK_NEAR(t, rmk_geom_ellipse_dist(1000, 1, x, y, &steps), want, 1000.0 * tol);
        RMK_CHECK(t, steps <= 16u);
    }
}

/* The airfoil node is DistMesh's function; NACA0012 at chord 1 from the
 * origin, and a scaled, rotated copy (value scales by the chord). */
static void test_naca4_is_distmesh_airfoil_function(rmk_test *t)
{
    rmk_rng rng;
    unsigned i, n = tg_samples(t, 5000u), bad = 0u;
    rmk_rng_seed(&rng, 6u);
    RMK_CHECK_INT(t, rmk_geom_init(&tg_g, tg_nodes, 4u), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_naca4(&tg_g, RMK_R(0.0), RMK_R(0.0), RMK_R(1.0), RMK_R(0.12),
                                        RMK_R(1.0), RMK_R(0.0)), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_finish(&tg_g, NULL), RMK_OK);
    for (i = 0u; i < n; i++) {
        double x = (double)(rmk_real)tg_uniform(&rng, -0.5, 1.5);
        double y = (double)(rmk_real)tg_uniform(&rng, -0.3, 0.3);
        double ay = y < 0.0 ? -y : y;
        double poly = 0.6 * (-0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x - 0.1036 * x * x * x * x);
        double want = (ay - poly) * (ay - poly) - 0.2969 * 0.2969 * 0.36 * x;
        bad += tg_abs((double)tg_phi(x, y) - want) > 16.0 * TG_TOL ? 1u : 0u;
    }
    RMK_CHECK_INT(t, bad, 0);
    RMK_CHECK(t, tg_phi(0.3, 0.0) < RMK_R(0.0));   /* inside the profile */
    RMK_CHECK(t, tg_phi(0.3, 0.055) < RMK_R(0.0)); /* half thickness 0.06 at 30% */
    RMK_CHECK(t, tg_phi(0.3, 0.065) > RMK_R(0.0));
    RMK_CHECK(t, tg_phi(-0.01, 0.0) > RMK_R(0.0)); /* ahead of the leading edge */
    RMK_CHECK(t, tg_phi(1.01, 0.0) > RMK_R(0.0));  /* behind the trailing edge */
    /* Chord 2 at 90 degrees from (1, 1): the point 0.6 chords along it. */
    tg_g.node[0].u.naca4.x0 = RMK_R(1.0);
    tg_g.node[0].u.naca4.y0 = RMK_R(1.0);
    tg_g.node[0].u.naca4.chord = RMK_R(2.0);
    tg_g.node[0].u.naca4.c = RMK_R(0.0);
    tg_g.node[0].u.naca4.s = RMK_R(1.0);
    RMK_CHECK_INT(t, rmk_geom_validate(&tg_g, NULL), RMK_OK);
    {
        double x = 0.6, ay = 0.02;
        double poly = 0.6 * (-0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x - 0.1036 * x * x * x * x);
        double want = 2.0 * ((ay - poly) * (ay - poly) - 0.2969 * 0.2969 * 0.36 * x);
        RMK_CHECK_NEAR(t, tg_phi(1.04, 2.2), want, 32.0 * TG_TOL);
    }
}

/* ------------------------------------------------------------ CSG */

static void test_csg_values_are_min_max_by_definition_and_signs_follow_sets(rmk_test *t)
{
    rmk_geom_node box_n[1], disc_n[1];
    rmk_geom box_g, disc_g;
    rmk_rng rng;
    unsigned op, i, n = tg_samples(t, 10000u), bad = 0u, wrong_sign = 0u;
    rmk_rng_seed(&rng, 7u);
    /* CASES rect_hole: [-1,1]^2 minus the disc r = 0.5; and union,
     * intersection of the same two. */
    RMK_CHECK_INT(t, rmk_geom_init(&box_g, box_n, 1u), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_box(&box_g, RMK_R(-1.0), RMK_R(-1.0), RMK_R(1.0), RMK_R(1.0)), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_finish(&box_g, NULL), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_init(&disc_g, disc_n, 1u), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_circle(&disc_g, RMK_R(0.0), RMK_R(0.0), RMK_R(0.5)), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_finish(&disc_g, NULL), RMK_OK);
    for (op = 0u; op < 3u; op++) {
        rmk_geom_kind k = op == 0u ? RMK_GEOM_DIFFERENCE : (op == 1u ? RMK_GEOM_UNION : RMK_GEOM_INTERSECTION);
        RMK_CHECK_INT(t, rmk_geom_init(&tg_g, tg_nodes, 3u), RMK_OK);
        RMK_CHECK_INT(t, rmk_geom_add_box(&tg_g, RMK_R(-1.0), RMK_R(-1.0), RMK_R(1.0), RMK_R(1.0)), RMK_OK);
        RMK_CHECK_INT(t, rmk_geom_add_circle(&tg_g, RMK_R(0.0), RMK_R(0.0), RMK_R(0.5)), RMK_OK);
        RMK_CHECK_INT(t, rmk_geom_add_op(&tg_g, k), RMK_OK);
        RMK_CHECK_INT(t, rmk_geom_finish(&tg_g, NULL), RMK_OK);
        for (i = 0u; i < n; i++) {
            rmk_real p[2];
            rmk_real a, b, want, got;
            double x, y, r;
            int in_box, in_disc, in;
            p[0] = (rmk_real)tg_uniform(&rng, -1.5, 1.5);
            p[1] = (rmk_real)tg_uniform(&rng, -1.5, 1.5);
            a = rmk_geom_eval(&box_g, p);
            b = rmk_geom_eval(&disc_g, p);
            want = op == 0u ? rmk_max(a, -b) : (op == 1u ? rmk_min(a, b) : rmk_max(a, b));
            got = rmk_geom_eval(&tg_g, p);
            bad += got != want ? 1u : 0u;
            x = (double)p[0];
            y = (double)p[1];
            r = tg_sqrt(x * x + y * y);
            if (tg_abs(r - 0.5) < 1e-4 || tg_abs(tg_abs(x) - 1.0) < 1e-4 || tg_abs(tg_abs(y) - 1.0) < 1e-4) {
                continue;
            }
            in_box = tg_abs(x) < 1.0 && tg_abs(y) < 1.0;
            in_disc = r < 0.5;
            in = op == 0u ? (in_box && !in_disc) : (op == 1u ? (in_box || in_disc) : (in_box && in_disc));
            wrong_sign += ((got < RMK_R(0.0)) != (in != 0)) ? 1u : 0u;
        }
    }
    RMK_CHECK_INT(t, bad, 0);
    RMK_CHECK_INT(t, wrong_sign, 0);
    /* Outside the square, the difference is the exact distance to it. */
    RMK_CHECK_INT(t, rmk_geom_init(&tg_g, tg_nodes, 3u), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_box(&tg_g, RMK_R(-1.0), RMK_R(-1.0), RMK_R(1.0), RMK_R(1.0)), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_circle(&tg_g, RMK_R(0.0), RMK_R(0.0), RMK_R(0.5)), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_op(&tg_g, RMK_GEOM_DIFFERENCE), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_finish(&tg_g, NULL), RMK_OK);
    RMK_CHECK_NEAR(t, tg_phi(2.0, 2.0), 1.4142135623730951, 4.0 * TG_TOL);
    RMK_CHECK_NEAR(t, tg_phi(0.0, 0.0), 0.5, 4.0 * TG_TOL);   /* inside the hole: distance to its rim */
    RMK_CHECK_NEAR(t, tg_phi(0.75, 0.0), -0.25, 4.0 * TG_TOL); /* in the domain, midway */
}

/* The NACA case: the disc centre (2, 0) r = 4 minus the airfoil. */
static void test_csg_naca_domain_has_the_airfoil_as_a_hole(rmk_test *t)
{
    RMK_CHECK_INT(t, rmk_geom_init(&tg_g, tg_nodes, 3u), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_circle(&tg_g, RMK_R(2.0), RMK_R(0.0), RMK_R(4.0)), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_naca4(&tg_g, RMK_R(0.0), RMK_R(0.0), RMK_R(1.0), RMK_R(0.12),
                                        RMK_R(1.0), RMK_R(0.0)), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_op(&tg_g, RMK_GEOM_DIFFERENCE), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_finish(&tg_g, NULL), RMK_OK);
    RMK_CHECK(t, tg_phi(0.3, 0.0) > RMK_R(0.0));  /* in the airfoil: outside the domain */
    RMK_CHECK(t, tg_phi(0.3, 0.2) < RMK_R(0.0));  /* in the flow */
    RMK_CHECK(t, tg_phi(-1.0, 0.0) < RMK_R(0.0));
    RMK_CHECK(t, tg_phi(6.5, 0.0) > RMK_R(0.0));  /* beyond the far-field circle */
    RMK_CHECK_NEAR(t, tg_phi(6.5, 0.0), 0.5, 4.0 * TG_TOL);
}

/* ------------------------------------------------------------ run time */

static void test_moving_a_part_changes_phi_without_rebuilding(rmk_test *t)
{
    rmk_real poly[6] = { 0, 0, 1, 0, 0, 1 };
    rmk_real p[2] = { RMK_R(3.0), RMK_R(0.0) };
    unsigned step;
    RMK_CHECK_INT(t, rmk_geom_init(&tg_g, tg_nodes, 3u), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_circle(&tg_g, RMK_R(0.0), RMK_R(0.0), RMK_R(1.0)), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_polygon(&tg_g, poly, 3u), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_op(&tg_g, RMK_GEOM_UNION), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_finish(&tg_g, NULL), RMK_OK);
    RMK_CHECK_NEAR(t, rmk_geom_eval(&tg_g, p), 2.0, 4.0 * TG_TOL);
    for (step = 1u; step <= 4u; step++) { /* the circle moves right */
        tg_g.node[0].u.circle.cx = (rmk_real)(0.5 * step);
        RMK_CHECK_NEAR(t, rmk_geom_eval(&tg_g, p), 2.0 - 0.5 * step, 4.0 * TG_TOL);
    }
    tg_g.node[0].u.circle.r = RMK_R(0.25); /* and shrinks */
    RMK_CHECK_NEAR(t, rmk_geom_eval(&tg_g, p), 0.75, 4.0 * TG_TOL);
    /* The polygon's vertex array is the caller's: moving a vertex moves phi. */
    p[1] = RMK_R(0.1);
    RMK_CHECK(t, rmk_geom_eval(&tg_g, p) > RMK_R(0.0));
    poly[2] = RMK_R(4.0);
    RMK_CHECK_INT(t, rmk_geom_validate(&tg_g, NULL), RMK_OK);
    RMK_CHECK(t, rmk_geom_eval(&tg_g, p) < RMK_R(0.0)); /* (3, 0.1) is now in the triangle */
    /* A change that breaks the rules is found by validate. */
    tg_g.node[0].u.circle.r = RMK_R(-1.0);
    {
        size_t bad = 99u;
        RMK_CHECK_INT(t, rmk_geom_validate(&tg_g, &bad), RMK_E_GEOM_PARAM);
        RMK_CHECK_INT(t, bad, 0);
    }
}

static void test_builder_rejects_each_fault_with_its_own_status(rmk_test *t)
{
    static const rmk_real tri3[6] = { 0, 0, 1, 0, 0, 1 };
    static const rmk_real bowtie[8] = { 0, 0, 1, 1, 1, 0, 0, 1 };
    static const rmk_real repeated[8] = { 0, 0, 1, 0, 1, 0, 0, 1 };
    static const rmk_real folded[8] = { 0, 0, 2, 0, 1, 0, 0, 1 }; /* edge runs back on itself */
    rmk_real nan_pt[6] = { 0, 0, 1, 0, 0, 1 };
    volatile rmk_real zero = RMK_R(0.0);
    rmk_real nan = zero / zero;
    rmk_real inf = RMK_R(1.0) / zero;
    size_t bad;
    unsigned k;
    rmk_sdf sdf;
    rmk_real box[4];
    nan_pt[3] = nan;
    RMK_CHECK_INT(t, rmk_geom_init(NULL, tg_nodes, 4u), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_geom_init(&tg_g, NULL, 4u), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_geom_init(&tg_g, tg_nodes, 0u), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_geom_init(&tg_g, tg_nodes, 2u), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_circle(NULL, 0, 0, 1), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_geom_add_circle(&tg_g, 0, 0, 0), RMK_E_GEOM_PARAM);
    RMK_CHECK_INT(t, rmk_geom_add_circle(&tg_g, 0, 0, -1), RMK_E_GEOM_PARAM);
    RMK_CHECK_INT(t, rmk_geom_add_circle(&tg_g, nan, 0, 1), RMK_E_NONFINITE);
    RMK_CHECK_INT(t, rmk_geom_add_circle(&tg_g, 0, 0, inf), RMK_E_NONFINITE);
    RMK_CHECK_INT(t, rmk_geom_add_ellipse(&tg_g, 0, 0, 1, 0, 1, 0), RMK_E_GEOM_PARAM);
    RMK_CHECK_INT(t, rmk_geom_add_ellipse(&tg_g, 0, 0, 1, 1, RMK_R(0.7), RMK_R(0.7)), RMK_E_GEOM_PARAM);
    RMK_CHECK_INT(t, rmk_geom_add_box(&tg_g, 1, 0, 0, 1), RMK_E_GEOM_PARAM);
    RMK_CHECK_INT(t, rmk_geom_add_box(&tg_g, 0, 0, 1, nan), RMK_E_NONFINITE);
    RMK_CHECK_INT(t, rmk_geom_add_rotated_box(&tg_g, 0, 0, 1, 1, 2, 0), RMK_E_GEOM_PARAM);
    RMK_CHECK_INT(t, rmk_geom_add_polygon(&tg_g, NULL, 3u), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_geom_add_polygon(&tg_g, tri3, 2u), RMK_E_GEOM_VERTICES);
    RMK_CHECK_INT(t, rmk_geom_add_polygon(&tg_g, bowtie, 4u), RMK_E_DEGENERATE);
    RMK_CHECK_INT(t, rmk_geom_add_polygon(&tg_g, repeated, 4u), RMK_E_DEGENERATE);
    RMK_CHECK_INT(t, rmk_geom_add_polygon(&tg_g, folded, 4u), RMK_E_DEGENERATE);
    RMK_CHECK_INT(t, rmk_geom_add_polygon(&tg_g, nan_pt, 3u), RMK_E_NONFINITE);
    RMK_CHECK_INT(t, rmk_geom_add_capsule(&tg_g, tri3, 1u, 1), RMK_E_GEOM_VERTICES);
    RMK_CHECK_INT(t, rmk_geom_add_capsule(&tg_g, tri3, 3u, -1), RMK_E_GEOM_PARAM);
    RMK_CHECK_INT(t, rmk_geom_add_capsule(&tg_g, repeated, 3u, 1), RMK_E_DEGENERATE);
    RMK_CHECK_INT(t, rmk_geom_add_naca4(&tg_g, 0, 0, 1, 0, 1, 0), RMK_E_GEOM_PARAM);
    RMK_CHECK_INT(t, rmk_geom_add_naca4(&tg_g, 0, 0, 0, RMK_R(0.12), 1, 0), RMK_E_GEOM_PARAM);
    RMK_CHECK_INT(t, rmk_geom_add_op(&tg_g, RMK_GEOM_CIRCLE), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_geom_add_op(&tg_g, RMK_GEOM_UNION), RMK_E_GEOM_TREE); /* no operands */
    RMK_CHECK_INT(t, (int)tg_g.n, 0); /* every refusal left the geometry as it was */
    RMK_CHECK_INT(t, rmk_geom_sdf(&tg_g, &sdf), RMK_E_GEOM_TREE);  /* not finished */
    RMK_CHECK_INT(t, rmk_geom_bbox(&tg_g, box), RMK_E_GEOM_TREE);
    RMK_CHECK_INT(t, rmk_geom_add_circle(&tg_g, 0, 0, 1), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_op(&tg_g, RMK_GEOM_UNION), RMK_E_GEOM_TREE); /* one operand */
    RMK_CHECK_INT(t, rmk_geom_add_circle(&tg_g, 1, 0, 1), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_circle(&tg_g, 2, 0, 1), RMK_E_CAPACITY);
    bad = 99u;
    RMK_CHECK_INT(t, rmk_geom_finish(&tg_g, &bad), RMK_E_GEOM_TREE); /* two values left */
    RMK_CHECK_INT(t, bad, 2);
    RMK_CHECK(t, !tg_g.ready);
    /* Depth: RMK_GEOM_MAX_DEPTH primitives in a row fit, one more not. */
    RMK_CHECK_INT(t, rmk_geom_init(&tg_g, tg_nodes, 2u * RMK_GEOM_MAX_DEPTH + 8u), RMK_OK);
    for (k = 0u; k < RMK_GEOM_MAX_DEPTH; k++) {
        RMK_CHECK_INT(t, rmk_geom_add_circle(&tg_g, (rmk_real)k, 0, 1), RMK_OK);
    }
    RMK_CHECK_INT(t, rmk_geom_add_circle(&tg_g, 0, 0, 1), RMK_E_GEOM_TREE);
    for (k = 1u; k < RMK_GEOM_MAX_DEPTH; k++) {
        RMK_CHECK_INT(t, rmk_geom_add_op(&tg_g, RMK_GEOM_UNION), RMK_OK);
    }
    RMK_CHECK_INT(t, rmk_geom_finish(&tg_g, NULL), RMK_OK);
    if (!RMK_CHECK_INT(t, rmk_geom_sdf(&tg_g, &sdf), RMK_OK)) {
        return;
    }
    {
        rmk_real p[2] = { RMK_R(20.0), RMK_R(0.0) };
        RMK_CHECK(t, sdf.phi(p, sdf.ctx) == rmk_geom_eval(&tg_g, p));
        RMK_CHECK_NEAR(t, sdf.phi(p, sdf.ctx), 20.0 - 15.0 - 1.0, 4.0 * TG_TOL);
    }
    /* A hand-filled array that breaks the stack discipline. */
    tg_nodes[0].kind = RMK_GEOM_UNION;
    bad = 99u;
    RMK_CHECK_INT(t, rmk_geom_finish(&tg_g, &bad), RMK_E_GEOM_TREE);
    RMK_CHECK_INT(t, bad, 0);
}

/* ------------------------------------------------------------ boxes */

static void bbox_check(rmk_test *t, rmk_rng *rng, unsigned n, const double *region, int expect_inside)
{
    rmk_real box[4];
    unsigned i, outside_box = 0u, inside = 0u;
    if (!RMK_CHECK_INT(t, rmk_geom_bbox(&tg_g, box), RMK_OK)) {
        return;
    }
    for (i = 0u; i < n; i++) {
        rmk_real p[2];
        p[0] = (rmk_real)tg_uniform(rng, region[0], region[2]);
        p[1] = (rmk_real)tg_uniform(rng, region[1], region[3]);
        if (rmk_geom_eval(&tg_g, p) < RMK_R(0.0)) {
            inside++;
            outside_box += (p[0] < box[0] || p[0] > box[2] || p[1] < box[1] || p[1] > box[3]) ? 1u : 0u;
        }
    }
    RMK_CHECK_INT(t, outside_box, 0);
    RMK_CHECK(t, expect_inside ? inside > 0u : inside == 0u);
}

static void test_bbox_contains_every_cases_domain(rmk_test *t)
{
    static const double region[4] = { -7.0, -7.0, 9.0, 7.0 };
    rmk_real poly[20];
    rmk_real seg[4] = { RMK_R(0.3), RMK_R(0.7), RMK_R(0.7), RMK_R(0.5) };
    rmk_real box[4];
    rmk_rng rng;
    unsigned i, n = tg_samples(t, 20000u);
    rmk_rng_seed(&rng, 8u);
    for (i = 0u; i < 20u; i++) {
        poly[i] = (rmk_real)tg_cases_poly[i];
    }
    /* circle */
    rmk_geom_init(&tg_g, tg_nodes, 8u);
    rmk_geom_add_circle(&tg_g, 0, 0, 1);
    rmk_geom_finish(&tg_g, NULL);
    bbox_check(t, &rng, n, region, 1);
    RMK_CHECK_INT(t, rmk_geom_bbox(&tg_g, box), RMK_OK);
    RMK_CHECK(t, box[0] == RMK_R(-1.0) && box[1] == RMK_R(-1.0) && box[2] == RMK_R(1.0) && box[3] == RMK_R(1.0));
    /* rect_hole: difference keeps the square's box */
    rmk_geom_init(&tg_g, tg_nodes, 8u);
    rmk_geom_add_box(&tg_g, -1, -1, 1, 1);
    rmk_geom_add_circle(&tg_g, 0, 0, RMK_R(0.5));
    rmk_geom_add_op(&tg_g, RMK_GEOM_DIFFERENCE);
    rmk_geom_finish(&tg_g, NULL);
    bbox_check(t, &rng, n, region, 1);
    RMK_CHECK_INT(t, rmk_geom_bbox(&tg_g, box), RMK_OK);
    RMK_CHECK(t, box[0] == RMK_R(-1.0) && box[3] == RMK_R(1.0));
    /* polygon */
    rmk_geom_init(&tg_g, tg_nodes, 8u);
    rmk_geom_add_polygon(&tg_g, poly, 10u);
    rmk_geom_finish(&tg_g, NULL);
    bbox_check(t, &rng, n, region, 1);
    RMK_CHECK_INT(t, rmk_geom_bbox(&tg_g, box), RMK_OK);
    RMK_CHECK(t, box[0] == poly[18] && box[2] == poly[10] && box[1] == poly[5] && box[3] == poly[15]);
    /* ellipse, rotated */
    rmk_geom_init(&tg_g, tg_nodes, 8u);
    rmk_geom_add_ellipse(&tg_g, RMK_R(0.5), 0, 2, 1, RMK_R(0.6), RMK_R(0.8));
    rmk_geom_finish(&tg_g, NULL);
    bbox_check(t, &rng, n, region, 1);
    RMK_CHECK_INT(t, rmk_geom_bbox(&tg_g, box), RMK_OK);
    /* half-width sqrt(a^2 c^2 + b^2 s^2) = sqrt(1.44 + 0.64) */
    RMK_CHECK_NEAR(t, box[2] - 0.5, 1.4422205101855958, 4.0 * TG_TOL);
    /* unit square with the size source capsule in union */
    rmk_geom_init(&tg_g, tg_nodes, 8u);
    rmk_geom_add_box(&tg_g, 0, 0, 1, 1);
    rmk_geom_add_capsule(&tg_g, seg, 2u, RMK_R(0.05));
    rmk_geom_add_op(&tg_g, RMK_GEOM_UNION);
    rmk_geom_finish(&tg_g, NULL);
    bbox_check(t, &rng, n, region, 1);
    /* naca: disc minus airfoil, and the airfoil alone (rotated 30 deg) */
    rmk_geom_init(&tg_g, tg_nodes, 8u);
    rmk_geom_add_circle(&tg_g, 2, 0, 4);
    rmk_geom_add_naca4(&tg_g, 0, 0, 1, RMK_R(0.12), 1, 0);
    rmk_geom_add_op(&tg_g, RMK_GEOM_DIFFERENCE);
    rmk_geom_finish(&tg_g, NULL);
    bbox_check(t, &rng, n, region, 1);
    {
        static const double near_foil[4] = { -0.5, -1.0, 1.5, 1.5 };
        rmk_real s, c;
        RMK_CHECK_INT(t, rmk_geom_sincos(RMK_R(0.5235987755982988), &s, &c), RMK_OK);
        rmk_geom_init(&tg_g, tg_nodes, 8u);
        rmk_geom_add_naca4(&tg_g, 0, 0, 1, RMK_R(0.12), c, s);
        RMK_CHECK_INT(t, rmk_geom_finish(&tg_g, NULL), RMK_OK);
        bbox_check(t, &rng, 4u * n, near_foil, 1);
    }
    /* disjoint intersection: empty box, empty domain */
    rmk_geom_init(&tg_g, tg_nodes, 8u);
    rmk_geom_add_circle(&tg_g, 0, 0, 1);
    rmk_geom_add_circle(&tg_g, 5, 0, 1);
    rmk_geom_add_op(&tg_g, RMK_GEOM_INTERSECTION);
    rmk_geom_finish(&tg_g, NULL);
    bbox_check(t, &rng, n, region, 0);
    RMK_CHECK_INT(t, rmk_geom_bbox(&tg_g, box), RMK_OK);
    RMK_CHECK(t, box[0] > box[2]);
}

/* ------------------------------------------------------------ sin, cos */

static void test_sincos_is_accurate_and_periodic(rmk_test *t)
{
    rmk_rng rng;
    rmk_real s, c;
    unsigned i, n = tg_samples(t, 20000u), bad = 0u;
    double worst = 0.0;
#if RMK_REAL_DOUBLE
    const double tol = 1e-15;
#else
    const double tol = 2.4e-7;
#endif
    rmk_rng_seed(&rng, 9u);
    for (i = 0u; i < n; i++) {
        double x = (double)(rmk_real)tg_uniform(&rng, -7.0, 7.0);
        double ws, wc, e;
        if (!RMK_CHECK_INT(t, rmk_geom_sincos((rmk_real)x, &s, &c), RMK_OK)) {
            return;
        }
        tg_sincos(x, &ws, &wc);
        e = tg_abs((double)s - ws);
        e = tg_abs((double)c - wc) > e ? tg_abs((double)c - wc) : e;
        worst = e > worst ? e : worst;
        bad += e > tol ? 1u : 0u;
    }
    RMK_CHECK_INT(t, bad, 0);
    RMK_CHECK_INT(t, rmk_geom_sincos(RMK_R(0.0), &s, &c), RMK_OK);
    RMK_CHECK(t, s == RMK_R(0.0) && c == RMK_R(1.0));
    RMK_CHECK_INT(t, rmk_geom_sincos((rmk_real)(TG_PI / 6.0), &s, &c), RMK_OK);
    RMK_CHECK_NEAR(t, s, 0.5, tol);
    RMK_CHECK_INT(t, rmk_geom_sincos(RMK_R(1000.0), &s, &c), RMK_OK);
    RMK_CHECK_NEAR(t, s, 0.82687954053200256, 600.0 * tol); /* sin 1000: reduction error grows with |x| */
    RMK_CHECK_INT(t, rmk_geom_sincos(RMK_R(2000.0), &s, &c), RMK_E_RANGE);
    RMK_CHECK_INT(t, rmk_geom_sincos(RMK_R(1.0), NULL, &c), RMK_E_ARG);
    if (TG_VERBOSE) { rmk_test_puts("sincos max err "); rmk_test_putd(worst * 1e17, 3); rmk_test_puts("e-17\n"); }
}

/* ------------------------------------------------------------ projection */

static rmk_real tg_flat(const rmk_real p[2], void *ctx) { (void)p; (void)ctx; return RMK_R(1.0); }
static rmk_real tg_nan(const rmk_real p[2], void *ctx)
{
    volatile rmk_real z = RMK_R(0.0);
    (void)ctx;
    return p[0] > RMK_R(0.5) ? z / z : p[0] - RMK_R(1.0);
}

/* ------------------------------------------------------------ corners */

static uint32_t tg_hash(uint32_t h, rmk_real v)
{
    const unsigned char *b = (const unsigned char *)&v;
    size_t i;
    for (i = 0u; i < sizeof v; i++) {
        h = (h ^ b[i]) * 16777619u;
    }
    return h;
}

/* The same ellipse distances on every target of one real type: a fixed
 * set of points (independent of t->quick) for the four axis ratios. */
static void test_ellipse_distance_bits_are_the_same_everywhere(rmk_test *t)
{
    static const rmk_real ratio[4] = { 1, 2, 10, 100 };
    rmk_rng rng;
    uint32_t h = 2166136261u;
    unsigned r, i;
    rmk_rng_seed(&rng, 47u);
    for (r = 0u; r < 4u; r++) {
        for (i = 0u; i < 64u; i++) {
            rmk_real x = (rmk_real)(tg_uniform(&rng, -2.0, 2.0) * (double)ratio[r]);
            rmk_real y = (rmk_real)tg_uniform(&rng, -2.0, 2.0);
            rmk_real d = rmk_geom_ellipse_dist(ratio[r], RMK_R(1.0), x, y, NULL);
            RMK_CHECK(t, rmk_isfinite(d));
            h = tg_hash(h, d);
        }
    }
    rmk_test_bits("geom_ellipse", h);
}

/* Calls the corner function through the rmk_corner_fn type of rmk_move.h
 * (so its signature is checked by the compiler). */
static int tg_corner(const rmk_geom *g, double x, double y, double radius, rmk_real out[2],
                     bool *found)
{
    rmk_corner_fn fn = rmk_geom_corner_fn;
    rmk_real p[2];
    p[0] = (rmk_real)x;
    p[1] = (rmk_real)y;
    return fn(p, (rmk_real)radius, out, found, (void *)g);
}

#define TG_CTOL (16.0 * (double)RMK_REAL_EPSILON)

/* A box's corners are found from points near them, none beyond the
 * radius, the radius itself counts; moving the box moves its corners. */
static void test_corner_fn_finds_box_corners_within_the_radius(rmk_test *t)
{
    static const double cx[4] = { 0.0, 2.0, 2.0, 0.0 }, cy[4] = { 0.0, 0.0, 1.0, 1.0 };
    rmk_real out[2];
    bool found = false;
    unsigned k;
    RMK_CHECK_INT(t, rmk_geom_init(&tg_g, tg_nodes, 4u), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_box(&tg_g, 0, 0, 2, 1), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_finish(&tg_g, NULL), RMK_OK);
    for (k = 0u; k < 4u; k++) {
        /* from inside and from outside, 0.1 and 0.05 away */
        double dx = (cx[k] > 0.0 ? -0.1 : 0.1), dy = (cy[k] > 0.0 ? 0.05 : -0.05);
        out[0] = RMK_R(7.0);
        out[1] = RMK_R(7.0);
        RMK_CHECK_INT(t, tg_corner(&tg_g, cx[k] + dx, cy[k] + dy, 0.3, out, &found), RMK_OK);
        RMK_CHECK(t, found);
        RMK_CHECK_NEAR(t, out[0], cx[k], 2.0 * TG_CTOL);
        RMK_CHECK_NEAR(t, out[1], cy[k], 2.0 * TG_CTOL);
    }
    /* The middle of an edge: nearest corners 0.5 and 1 away. */
    out[0] = RMK_R(7.0);
    out[1] = RMK_R(7.0);
    RMK_CHECK_INT(t, tg_corner(&tg_g, 1.0, 1.0, 0.99, out, &found), RMK_OK);
    RMK_CHECK(t, !found);
    RMK_CHECK(t, out[0] == RMK_R(7.0) && out[1] == RMK_R(7.0)); /* untouched */
    RMK_CHECK_INT(t, tg_corner(&tg_g, 2.5, 0.5, 0.4, out, &found), RMK_OK);
    RMK_CHECK(t, !found);
    /* Exactly at the radius (0.25 = 2^-2: exact in rmk_real). */
    RMK_CHECK_INT(t, tg_corner(&tg_g, 2.0, 1.25, 0.25, out, &found), RMK_OK);
    RMK_CHECK(t, found && out[0] == RMK_R(2.0) && out[1] == RMK_R(1.0));
    /* Equally near two corners: the first in node order, (0, 0) before (2, 0). */
    RMK_CHECK_INT(t, tg_corner(&tg_g, 1.0, -0.5, 2.0, out, &found), RMK_OK);
    RMK_CHECK(t, found && out[0] == RMK_R(0.0) && out[1] == RMK_R(0.0));
    /* The moved box: edit the node and finish again. */
    tg_g.node[0].u.box.cx = RMK_R(1.5);
    RMK_CHECK_INT(t, rmk_geom_finish(&tg_g, NULL), RMK_OK);
    RMK_CHECK_INT(t, tg_corner(&tg_g, 2.4, 1.1, 0.3, out, &found), RMK_OK);
    RMK_CHECK(t, found);
    RMK_CHECK_NEAR(t, out[0], 1.5 + 1.0, 2.0 * TG_CTOL);
    RMK_CHECK_NEAR(t, out[1], 1.0, 2.0 * TG_CTOL);
    RMK_CHECK_INT(t, tg_corner(&tg_g, 2.0, 1.0, 0.3, out, &found), RMK_OK);
    RMK_CHECK(t, !found); /* the old place is no corner any more */
}

/* Corners of a rotated box, against the rotation done here in double. */
static void test_corner_fn_finds_rotated_box_corners(rmk_test *t)
{
    static const double ux[4] = { -1, 1, 1, -1 }, uy[4] = { -1, -1, 1, 1 };
    rmk_real out[2];
    bool found;
    unsigned k;
    double c, s;
    RMK_CHECK_INT(t, rmk_geom_init(&tg_g, tg_nodes, 4u), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_rotated_box(&tg_g, RMK_R(0.5), RMK_R(-0.25), 1, RMK_R(0.4),
                                              RMK_R(0.6), RMK_R(0.8)), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_finish(&tg_g, NULL), RMK_OK);
    c = (double)tg_g.node[0].u.box.c;
    s = (double)tg_g.node[0].u.box.s;
    for (k = 0u; k < 4u; k++) {
        double lx = ux[k] * 1.0, ly = uy[k] * (double)RMK_R(0.4);
        double x = (double)RMK_R(0.5) + c * lx - s * ly, y = (double)RMK_R(-0.25) + s * lx + c * ly;
        found = false;
        RMK_CHECK_INT(t, tg_corner(&tg_g, x + 0.07, y - 0.05, 0.2, out, &found), RMK_OK);
        RMK_CHECK(t, found);
        RMK_CHECK_NEAR(t, out[0], x, 4.0 * TG_CTOL);
        RMK_CHECK_NEAR(t, out[1], y, 4.0 * TG_CTOL);
    }
    /* The centre of an edge is 0.4 from both its ends: nothing within 0.35. */
    RMK_CHECK_INT(t, tg_corner(&tg_g, 0.5 + c * 1.0, -0.25 + s * 1.0, 0.35, out, &found), RMK_OK);
    RMK_CHECK(t, !found);
}

/* A corner inside another shape is no corner of the union; a hole's
 * corners are corners of the difference; a corner cut away by the
 * difference is not. */
static void test_corner_fn_ignores_corners_hidden_by_csg(rmk_test *t)
{
    rmk_real out[2];
    bool found;
    /* A = [0, 2] x [0, 1] union B = [1.5, 3] x [0.5, 2]: A's (2, 1) is inside B. */
    RMK_CHECK_INT(t, rmk_geom_init(&tg_g, tg_nodes, 8u), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_box(&tg_g, 0, 0, 2, 1), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_box(&tg_g, RMK_R(1.5), RMK_R(0.5), 3, 2), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_op(&tg_g, RMK_GEOM_UNION), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_finish(&tg_g, NULL), RMK_OK);
    RMK_CHECK(t, tg_phi(2.0, 1.0) < RMK_R(-0.1)); /* the premise */
    RMK_CHECK_INT(t, tg_corner(&tg_g, 2.0, 1.0, 0.3, out, &found), RMK_OK);
    RMK_CHECK(t, !found);
    /* With a larger radius the nearest visible corner is A's (2, 0), 1
     * away; B's (1.5, 0.5) is 0.71 away but inside A. */
    RMK_CHECK_INT(t, tg_corner(&tg_g, 2.0, 1.0, 1.2, out, &found), RMK_OK);
    RMK_CHECK(t, found && out[0] == RMK_R(2.0) && out[1] == RMK_R(0.0));
    /* Outer [0, 4] x [0, 3] minus the hole [1, 2] x [1, 2] (corners on the
     * boundary) minus B' = [3, 5] x [2, 4], which cuts the corner (4, 3) away. */
    RMK_CHECK_INT(t, rmk_geom_init(&tg_g, tg_nodes, 8u), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_box(&tg_g, 0, 0, 4, 3), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_box(&tg_g, 1, 1, 2, 2), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_op(&tg_g, RMK_GEOM_DIFFERENCE), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_box(&tg_g, 3, 2, 5, 4), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_op(&tg_g, RMK_GEOM_DIFFERENCE), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_finish(&tg_g, NULL), RMK_OK);
    RMK_CHECK_INT(t, tg_corner(&tg_g, 1.9, 1.1, 0.2, out, &found), RMK_OK);
    RMK_CHECK(t, found && out[0] == RMK_R(2.0) && out[1] == RMK_R(1.0));
    RMK_CHECK_INT(t, tg_corner(&tg_g, 3.9, 2.9, 0.5, out, &found), RMK_OK);
    RMK_CHECK(t, !found); /* (4, 3) is cut away; B''s corners (3, 2), (5, 2)... are 1+ away */
    RMK_CHECK_INT(t, tg_corner(&tg_g, 3.1, 2.1, 0.5, out, &found), RMK_OK);
    RMK_CHECK(t, found && out[0] == RMK_R(3.0) && out[1] == RMK_R(2.0)); /* B''s corner is one */
}

/* Polygon vertices are corners where the turn exceeds 10 degrees, decided
 * here by the angle between the edges (cos from a square root, against
 * cos 10 degrees from the series); the trailing edge of an airfoil. */
static void test_corner_fn_finds_polygon_vertices_and_the_trailing_edge(rmk_test *t)
{
    /* The vertex (2, 0) turns by 8.0 degrees, (4, 0.28) by 12.0, the
     * others by 70 and 90. */
    static const rmk_real poly[12] = { 0, 0, 2, 0, 4, RMK_R(0.28), 6, RMK_R(1.008), 6, 3, 0, 3 };
    rmk_real out[2];
    bool found;
    unsigned k, corners = 0u, smooth = 0u;
    double s10, c10;
    tg_sincos(10.0 * TG_PI / 180.0, &s10, &c10);
    RMK_CHECK_INT(t, rmk_geom_init(&tg_g, tg_nodes, 4u), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_polygon(&tg_g, poly, 6u), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_finish(&tg_g, NULL), RMK_OK);
    for (k = 0u; k < 6u; k++) {
        const rmk_real *a = poly + 2u * ((k + 5u) % 6u), *b = poly + 2u * k, *c = poly + 2u * ((k + 1u) % 6u);
        double e1x = (double)b[0] - (double)a[0], e1y = (double)b[1] - (double)a[1];
        double e2x = (double)c[0] - (double)b[0], e2y = (double)c[1] - (double)b[1];
        double cosang = (e1x * e2x + e1y * e2y) /
                        (tg_sqrt(e1x * e1x + e1y * e1y) * tg_sqrt(e2x * e2x + e2y * e2y));
        int want = cosang < c10;
        RMK_CHECK_INT(t, tg_corner(&tg_g, (double)b[0] + 0.03, (double)b[1] - 0.04, 0.2, out, &found),
                      RMK_OK);
        RMK_CHECK_INT(t, found, want);
        if (found) {
            RMK_CHECK(t, out[0] == b[0] && out[1] == b[1]);
        }
        corners += want ? 1u : 0u;
        smooth += want ? 0u : 1u;
    }
    RMK_CHECK_INT(t, corners, 5); /* the premise: one smooth vertex */
    RMK_CHECK_INT(t, smooth, 1);
    /* NACA0012 of chord 2 at (1, 1) rotated by (0.6, 0.8), in a disc: the
     * trailing edge (1, 1) + 2 (0.6, 0.8). */
    RMK_CHECK_INT(t, rmk_geom_init(&tg_g, tg_nodes, 4u), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_circle(&tg_g, 1, 1, 5), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_naca4(&tg_g, 1, 1, 2, RMK_R(0.12), RMK_R(0.6), RMK_R(0.8)), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_op(&tg_g, RMK_GEOM_DIFFERENCE), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_finish(&tg_g, NULL), RMK_OK);
    RMK_CHECK_INT(t, tg_corner(&tg_g, 2.3, 2.5, 0.3, out, &found), RMK_OK);
    RMK_CHECK(t, found);
    RMK_CHECK_NEAR(t, out[0], 1.0 + 2.0 * (double)RMK_R(0.6), 4.0 * TG_CTOL);
    RMK_CHECK_NEAR(t, out[1], 1.0 + 2.0 * (double)RMK_R(0.8), 4.0 * TG_CTOL);
    RMK_CHECK_INT(t, tg_corner(&tg_g, 1.0, 1.0, 0.3, out, &found), RMK_OK);
    RMK_CHECK(t, !found); /* the round leading edge is none */
}

static void test_corner_fn_refuses_bad_arguments_and_writes_nothing(rmk_test *t)
{
    rmk_real out[2] = { RMK_R(7.0), RMK_R(7.0) };
    rmk_real p[2] = { RMK_R(0.1), RMK_R(0.1) };
    bool found = true;
    rmk_real z = RMK_R(0.0);
    RMK_CHECK_INT(t, rmk_geom_init(&tg_g, tg_nodes, 4u), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_box(&tg_g, 0, 0, 2, 1), RMK_OK);
    /* not finished */
    RMK_CHECK_INT(t, rmk_geom_corner_fn(p, RMK_R(0.5), out, &found, &tg_g), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_geom_finish(&tg_g, NULL), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_corner_fn(NULL, RMK_R(0.5), out, &found, &tg_g), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_geom_corner_fn(p, RMK_R(0.5), NULL, &found, &tg_g), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_geom_corner_fn(p, RMK_R(0.5), out, NULL, &tg_g), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_geom_corner_fn(p, RMK_R(0.5), out, &found, NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_geom_corner_fn(p, RMK_R(0.0), out, &found, &tg_g), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_geom_corner_fn(p, RMK_R(-1.0), out, &found, &tg_g), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_geom_corner_fn(p, z / z, out, &found, &tg_g), RMK_E_NONFINITE);
    RMK_CHECK_INT(t, rmk_geom_corner_fn(p, RMK_R(1.0) / z, out, &found, &tg_g), RMK_E_NONFINITE);
    p[1] = z / z;
    RMK_CHECK_INT(t, rmk_geom_corner_fn(p, RMK_R(0.5), out, &found, &tg_g), RMK_E_NONFINITE);
    p[1] = RMK_R(-1.0) / z;
    RMK_CHECK_INT(t, rmk_geom_corner_fn(p, RMK_R(0.5), out, &found, &tg_g), RMK_E_NONFINITE);
    RMK_CHECK(t, found && out[0] == RMK_R(7.0) && out[1] == RMK_R(7.0));
    /* and the corner is found once the arguments are right */
    p[1] = RMK_R(0.1);
    RMK_CHECK_INT(t, rmk_geom_corner_fn(p, RMK_R(0.5), out, &found, &tg_g), RMK_OK);
    RMK_CHECK(t, found && out[0] == RMK_R(0.0) && out[1] == RMK_R(0.0));
}

/* The corner outputs are the same bits on every target. */
static void test_corner_fn_bits_are_the_same_everywhere(rmk_test *t)
{
    static rmk_real poly[20];
    rmk_rng rng;
    rmk_real out[2];
    bool found;
    uint32_t h = 2166136261u;
    unsigned i, nfound = 0u;
    RMK_CHECK_INT(t, rmk_geom_init(&tg_g, tg_nodes, 8u), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_rotated_box(&tg_g, RMK_R(0.5), RMK_R(-0.25), 1, RMK_R(0.4),
                                              RMK_R(0.6), RMK_R(0.8)), RMK_OK);
    for (i = 0u; i < 20u; i++) {
        poly[i] = (rmk_real)tg_cases_poly[i];
    }
    RMK_CHECK_INT(t, rmk_geom_add_polygon(&tg_g, poly, 10u), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_op(&tg_g, RMK_GEOM_UNION), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_finish(&tg_g, NULL), RMK_OK);
    rmk_rng_seed(&rng, 53u);
    for (i = 0u; i < 64u; i++) {
        double x = tg_uniform(&rng, -1.0, 2.0);
        double y = tg_uniform(&rng, -1.5, 1.5);
        RMK_CHECK_INT(t, tg_corner(&tg_g, x, y, 0.4, out, &found), RMK_OK);
        if (found) {
            nfound++;
            h = tg_hash(tg_hash(h, out[0]), out[1]);
        }
    }
    RMK_CHECK(t, nfound > 8u);
    rmk_test_bits("geom_corners", h);
}

static void test_project_point_lands_on_the_boundary_in_few_steps(rmk_test *t)
{
    rmk_rng rng;
    rmk_sdf sdf;
    rmk_project_params prm;
    unsigned pass, i, n = tg_samples(t, 2000u), failed = 0u, max_steps[3] = { 0, 0, 0 };
#if RMK_REAL_DOUBLE
    const rmk_real tol = RMK_R(1e-12);
#else
    const rmk_real tol = RMK_R(2e-6);
#endif
    rmk_rng_seed(&rng, 10u);
    prm.h = RMK_R(0.1);
    prm.tol = tol;
    prm.max_iter = 6u;
    for (pass = 0u; pass < 3u; pass++) { /* circle, CASES ellipse, NACA0012 */
        rmk_geom_init(&tg_g, tg_nodes, 2u);
        if (pass == 0u) {
            rmk_geom_add_circle(&tg_g, RMK_R(0.5), RMK_R(0.25), RMK_R(1.0));
        } else if (pass == 1u) {
            rmk_geom_add_ellipse(&tg_g, 0, 0, 2, 1, 1, 0);
        } else {
            rmk_geom_add_naca4(&tg_g, 0, 0, 1, RMK_R(0.12), 1, 0);
        }
        rmk_geom_finish(&tg_g, NULL);
        rmk_geom_sdf(&tg_g, &sdf);
        for (i = 0u; i < n; i++) {
            double sn, cs, r = tg_uniform(&rng, 0.8, 1.2);
            rmk_real p[2], q[2];
            rmk_project_result res;
            tg_sincos(tg_uniform(&rng, -TG_PI, TG_PI), &sn, &cs);
            if (pass == 0u) {
                p[0] = (rmk_real)(0.5 + r * cs);
                p[1] = (rmk_real)(0.25 + r * sn);
            } else if (pass == 1u) {
                p[0] = (rmk_real)(2.0 * r * cs);
                p[1] = (rmk_real)(r * sn);
            } else { /* off the profile by up to 1% of the chord */
                double x = tg_uniform(&rng, 0.05, 0.95);
                double yt = 0.6 * (0.2969 * tg_sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x - 0.1036 * x * x * x * x);
                p[0] = (rmk_real)x;
                p[1] = (rmk_real)((sn < 0.0 ? -1.0 : 1.0) * (yt + tg_uniform(&rng, -0.01, 0.01)));
            }
            if (rmk_project_point(&sdf, p, &prm, q, &res) != RMK_OK || !res.converged) {
                failed++;
                continue;
            }
            max_steps[pass] = res.steps > max_steps[pass] ? res.steps : max_steps[pass];
            failed += rmk_abs(rmk_geom_eval(&tg_g, q)) > tol ? 1u : 0u;
        }
    }
    RMK_CHECK_INT(t, failed, 0);
    RMK_CHECK(t, max_steps[0] <= 2u); /* exact distance: one step up to the difference error */
    RMK_CHECK(t, max_steps[1] <= 3u);
    RMK_CHECK(t, max_steps[2] <= 6u);
    if (TG_VERBOSE) {
        rmk_test_puts("projection steps circle/ellipse/naca: ");
        rmk_test_putu(max_steps[0]); rmk_test_puts(" "); rmk_test_putu(max_steps[1]);
        rmk_test_puts(" "); rmk_test_putu(max_steps[2]); rmk_test_puts("\n");
    }
}

static void test_project_point_refuses_bad_input_and_leaves_output(rmk_test *t)
{
    rmk_sdf flat = { tg_flat, NULL }, nanf = { tg_nan, NULL }, none = { NULL, NULL };
    rmk_project_params prm = { RMK_R(0.1), RMK_R(1e-6), 4u };
    rmk_real p[2] = { RMK_R(0.25), RMK_R(0.0) };
    rmk_real q[2] = { RMK_R(7.0), RMK_R(7.0) };
    RMK_CHECK_INT(t, rmk_project_point(&flat, p, &prm, q, NULL), RMK_E_GRADIENT);
    RMK_CHECK_INT(t, rmk_project_point(&nanf, p, &prm, q, NULL), RMK_E_NONFINITE); /* steps to x = 1 */
    p[0] = RMK_R(0.75);
    RMK_CHECK_INT(t, rmk_project_point(&nanf, p, &prm, q, NULL), RMK_E_NONFINITE);
    RMK_CHECK_INT(t, rmk_project_point(&none, p, &prm, q, NULL), RMK_E_ARG);
    prm.max_iter = 0u;
    RMK_CHECK_INT(t, rmk_project_point(&flat, p, &prm, q, NULL), RMK_E_ARG);
    prm.max_iter = RMK_PROJECT_MAX_ITER + 1u;
    RMK_CHECK_INT(t, rmk_project_point(&flat, p, &prm, q, NULL), RMK_E_ARG);
    prm.max_iter = 4u;
    prm.h = RMK_R(0.0);
    RMK_CHECK_INT(t, rmk_project_point(&flat, p, &prm, q, NULL), RMK_E_ARG);
    RMK_CHECK(t, q[0] == RMK_R(7.0) && q[1] == RMK_R(7.0));
}

/* ------------------------------------------------------------ phi and gradient */

/* Central-difference step and the tolerances of the gradient tests: the
 * step about eps^(1/3) (the error of a central difference is then about
 * eps^(2/3) times the derivatives), the tolerance some hundred times that. */
#if RMK_REAL_DOUBLE
#define TG_FD_H 7.62939453125e-06 /* 2^-17 */
#define TG_FD_TOL 1e-8
#define TG_UNIT_TOL 1e-14
#else
#define TG_FD_H 3.90625e-03 /* 2^-8 */
#define TG_FD_TOL 2e-4
#define TG_UNIT_TOL 1e-6
#endif
/* The gradient at a point of the stencil differs from the centre's by
 * more than this: a kink (medial axis, corner, CSG seam) is near, skip. */
#define TG_KINK 0.1

#define TG_GRAD_CASES 14u

static rmk_real tg_gpoly[20];
static rmk_real tg_gpoly_cw[20];
static rmk_real tg_gline[6];

/* Geometry number k of the gradient tests in tg_g; *distance = its phi is
 * a true distance near its boundary (|grad| = 1, Newton lands in a step). */
static int tg_grad_case(unsigned k, int *distance)
{
    rmk_real s = RMK_R(0.0), c = RMK_R(1.0);
    rmk_geom *g = &tg_g;
    unsigned i;
    int st = rmk_geom_init(g, tg_nodes, 16u);
    for (i = 0u; i < 20u; i++) {
        tg_gpoly[i] = (rmk_real)tg_cases_poly[i];
        tg_gpoly_cw[i] = (rmk_real)tg_cases_poly[(i % 2u == 0u) ? 18u - i : 20u - i];
    }
    tg_gline[0] = RMK_R(-1.0); tg_gline[1] = RMK_R(0.0); tg_gline[2] = RMK_R(0.0);
    tg_gline[3] = RMK_R(0.5); tg_gline[4] = RMK_R(1.0); tg_gline[5] = RMK_R(0.0);
    *distance = 1;
    st = st == RMK_OK ? rmk_geom_sincos(RMK_R(0.7), &s, &c) : st;
    switch (k) {
    case 0u: st = st == RMK_OK ? rmk_geom_add_circle(g, RMK_R(0.25), RMK_R(-0.5), RMK_R(1.5)) : st; break;
    case 1u: st = st == RMK_OK ? rmk_geom_add_ellipse(g, RMK_R(0.3), RMK_R(-0.2), 2, 1, RMK_R(0.6), RMK_R(0.8)) : st; break;
    case 2u: st = st == RMK_OK ? rmk_geom_add_ellipse(g, RMK_R(-0.1), RMK_R(0.2), RMK_R(0.4), RMK_R(1.2), c, s) : st; break;
    case 3u: st = st == RMK_OK ? rmk_geom_add_box(g, RMK_R(-0.5), RMK_R(-0.65), RMK_R(1.5), RMK_R(0.15)) : st; break;
    case 4u: st = st == RMK_OK ? rmk_geom_add_rotated_box(g, RMK_R(0.5), RMK_R(-0.25), 1, RMK_R(0.4), RMK_R(0.6), RMK_R(0.8)) : st; break;
    case 5u: st = st == RMK_OK ? rmk_geom_add_polygon(g, tg_gpoly, 10u) : st; break;
    case 6u: st = st == RMK_OK ? rmk_geom_add_polygon(g, tg_gpoly_cw, 10u) : st; break;
    case 7u: st = st == RMK_OK ? rmk_geom_add_capsule(g, tg_gline, 3u, RMK_R(0.2)) : st; break;
    case 8u: st = st == RMK_OK ? rmk_geom_add_capsule(g, tg_gline, 3u, RMK_R(0.0)) : st; break;
    case 9u:
        *distance = 0;
        st = st == RMK_OK ? rmk_geom_add_naca4(g, RMK_R(-0.2), RMK_R(0.1), RMK_R(1.5), RMK_R(0.12), c, s) : st;
        break;
    case 10u: /* the rotating-ellipse domain of demo/rmk_demo_move.c */
        st = st == RMK_OK ? rmk_geom_add_box(g, RMK_R(-1.0), RMK_R(-1.0), RMK_R(1.0), RMK_R(1.0)) : st;
        st = st == RMK_OK ? rmk_geom_add_ellipse(g, RMK_R(0.0), RMK_R(0.0), RMK_R(0.5), RMK_R(0.2), c, s) : st;
        st = st == RMK_OK ? rmk_geom_add_op(g, RMK_GEOM_DIFFERENCE) : st;
        break;
    case 11u: /* (box | circle) & polygon, right-deep: depth 3 */
        st = st == RMK_OK ? rmk_geom_add_polygon(g, tg_gpoly, 10u) : st;
        st = st == RMK_OK ? rmk_geom_add_box(g, RMK_R(-0.5), RMK_R(-0.65), RMK_R(1.5), RMK_R(0.15)) : st;
        st = st == RMK_OK ? rmk_geom_add_circle(g, RMK_R(0.2), RMK_R(0.5), RMK_R(0.6)) : st;
        st = st == RMK_OK ? rmk_geom_add_op(g, RMK_GEOM_UNION) : st;
        st = st == RMK_OK ? rmk_geom_add_op(g, RMK_GEOM_INTERSECTION) : st;
        break;
    case 12u: /* the NACA case: a far-field disc minus the airfoil */
        *distance = 0;
        st = st == RMK_OK ? rmk_geom_add_circle(g, RMK_R(2.0), RMK_R(0.0), RMK_R(4.0)) : st;
        st = st == RMK_OK ? rmk_geom_add_naca4(g, RMK_R(0.0), RMK_R(0.0), RMK_R(1.0), RMK_R(0.12), RMK_R(1.0), RMK_R(0.0)) : st;
        st = st == RMK_OK ? rmk_geom_add_op(g, RMK_GEOM_DIFFERENCE) : st;
        break;
    default: /* ((rotated box \ ellipse) | capsule) \ circle */
        st = st == RMK_OK ? rmk_geom_add_rotated_box(g, RMK_R(0.5), RMK_R(-0.25), 1, RMK_R(0.4), RMK_R(0.6), RMK_R(0.8)) : st;
        st = st == RMK_OK ? rmk_geom_add_ellipse(g, RMK_R(0.6), RMK_R(-0.3), RMK_R(0.3), RMK_R(0.15), c, s) : st;
        st = st == RMK_OK ? rmk_geom_add_op(g, RMK_GEOM_DIFFERENCE) : st;
        st = st == RMK_OK ? rmk_geom_add_capsule(g, tg_gline, 3u, RMK_R(0.1)) : st;
        st = st == RMK_OK ? rmk_geom_add_op(g, RMK_GEOM_UNION) : st;
        st = st == RMK_OK ? rmk_geom_add_circle(g, RMK_R(-0.6), RMK_R(0.1), RMK_R(0.25)) : st;
        st = st == RMK_OK ? rmk_geom_add_op(g, RMK_GEOM_DIFFERENCE) : st;
        break;
    }
    return st == RMK_OK ? rmk_geom_finish(g, NULL) : st;
}

/* Do a and b have the same bits (NaNs and signed zeros included)? */
static int tg_same_bits(rmk_real a, rmk_real b)
{
    const unsigned char *x = (const unsigned char *)&a;
    const unsigned char *y = (const unsigned char *)&b;
    size_t i;
    for (i = 0u; i < sizeof a; i++) {
        if (x[i] != y[i]) {
            return 0;
        }
    }
    return 1;
}

/* A point of the bounding box of tg_g grown by half its size. */
static void tg_grad_point(rmk_rng *rng, const rmk_real box[4], rmk_real p[2])
{
    double w = (double)(box[2] - box[0]), h = (double)(box[3] - box[1]);
    p[0] = (rmk_real)tg_uniform(rng, (double)box[0] - 0.5 * w, (double)box[2] + 0.5 * w);
    p[1] = (rmk_real)tg_uniform(rng, (double)box[1] - 0.5 * h, (double)box[3] + 0.5 * h);
}

static int tg_grad_finite(const rmk_real g[2]) { return rmk_isfinite(g[0]) && rmk_isfinite(g[1]); }

static double tg_grad_len(const rmk_real g[2])
{
    return tg_sqrt((double)g[0] * (double)g[0] + (double)g[1] * (double)g[1]);
}

static void test_geom_grad_value_is_phi_bit_for_bit(rmk_test *t)
{
    rmk_sdf_grad_fn fn = rmk_geom_phi_grad; /* the signature of rmk_sdf.h */
    rmk_rng rng;
    unsigned k, i, j, n = tg_samples(t, 4000u), bad = 0u, bad_node = 0u, nonfinite = 0u, calls = 0u;
    rmk_real box[4];
    rmk_real p[2], g[2], gn[2];
    int dist;
    rmk_rng_seed(&rng, 91u);
    for (k = 0u; k < TG_GRAD_CASES; k++) {
        RMK_CHECK_INT(t, tg_grad_case(k, &dist), RMK_OK);
        RMK_CHECK_INT(t, rmk_geom_bbox(&tg_g, box), RMK_OK);
        for (i = 0u; i < n + tg_g.n; i++) {
            if (i < n) {
                tg_grad_point(&rng, box, p);
                if (i % 4u == 1u) { /* on the grid of the parameters: ties, axes, centres */
                    p[0] = (rmk_real)(0.05 * (double)(int)(20.0 * (double)p[0]));
                    p[1] = (rmk_real)(0.05 * (double)(int)(20.0 * (double)p[1]));
                }
            } else { /* the nodes' own centres and first points */
                const rmk_geom_node *nd = &tg_g.node[i - n];
                p[0] = RMK_R(0.0);
                p[1] = RMK_R(0.0);
                if (nd->kind == RMK_GEOM_CIRCLE) { p[0] = nd->u.circle.cx; p[1] = nd->u.circle.cy; }
                if (nd->kind == RMK_GEOM_ELLIPSE) { p[0] = nd->u.ellipse.cx; p[1] = nd->u.ellipse.cy; }
                if (nd->kind == RMK_GEOM_BOX) { p[0] = nd->u.box.cx; p[1] = nd->u.box.cy; }
                if (nd->kind == RMK_GEOM_POLYGON) { p[0] = nd->u.polygon.xy[0]; p[1] = nd->u.polygon.xy[1]; }
                if (nd->kind == RMK_GEOM_CAPSULE) { p[0] = nd->u.capsule.xy[2]; p[1] = nd->u.capsule.xy[3]; }
                if (nd->kind == RMK_GEOM_NACA4) { p[0] = nd->u.naca4.x0; p[1] = nd->u.naca4.y0; }
            }
            g[0] = g[1] = RMK_R(-7.0);
            bad += tg_same_bits(rmk_geom_eval_grad(&tg_g, p, g), rmk_geom_eval(&tg_g, p)) ? 0u : 1u;
            nonfinite += tg_grad_finite(g) ? 0u : 1u;
            bad += tg_same_bits(fn(p, gn, &tg_g), rmk_geom_phi(p, &tg_g)) ? 0u : 1u;
            bad += (tg_same_bits(gn[0], g[0]) && tg_same_bits(gn[1], g[1])) ? 0u : 1u;
            for (j = 0u; j < tg_g.n; j++) { /* bound: nodes */
                if (!(tg_g.node[j].kind >= RMK_GEOM_UNION)) {
                    bad_node += tg_same_bits(rmk_geom_node_phi_grad(&tg_g.node[j], p, gn),
                                             rmk_geom_node_phi(&tg_g.node[j], p)) ? 0u : 1u;
                    nonfinite += tg_grad_finite(gn) ? 0u : 1u;
                }
            }
            calls++;
        }
    }
    RMK_CHECK_INT(t, bad, 0);
    RMK_CHECK_INT(t, bad_node, 0);
    RMK_CHECK_INT(t, nonfinite, 0);
    RMK_CHECK(t, calls >= TG_GRAD_CASES * n);
    /* an operator node: RMK_REAL_MAX and (1, 0), as documented */
    RMK_CHECK(t, rmk_geom_node_phi_grad(&tg_g.node[tg_g.n - 1u], p, g) == RMK_REAL_MAX);
    RMK_CHECK(t, g[0] == RMK_R(1.0) && g[1] == RMK_R(0.0));
}

/* The gradient against central differences of rmk_geom_eval at points
 * whose stencil has no kink (the gradients at the four stencil points
 * within TG_KINK of the centre's); |grad| = 1 for the distances. */
static void test_geom_grad_matches_differences_of_phi(rmk_test *t)
{
    rmk_rng rng;
    unsigned k, i, n = tg_samples(t, 3000u), compared, not_unit = 0u, bad = 0u, caught = 0u, all = 0u;
    double worst = 0.0, worst_unit = 0.0;
    rmk_real box[4];
    int dist;
    rmk_rng_seed(&rng, 92u);
    for (k = 0u; k < TG_GRAD_CASES; k++) {
        double size;
        RMK_CHECK_INT(t, tg_grad_case(k, &dist), RMK_OK);
        RMK_CHECK_INT(t, rmk_geom_bbox(&tg_g, box), RMK_OK);
        size = (double)rmk_max(box[2] - box[0], box[3] - box[1]);
        compared = 0u;
        for (i = 0u; i < n; i++) {
            rmk_real p[2], g[2], q[2], gq[2];
            rmk_real h = (rmk_real)(TG_FD_H * size);
            double fd[2], kink = 0.0, tol, err, glen;
            rmk_real phi;
            unsigned d;
            tg_grad_point(&rng, box, p);
            phi = rmk_geom_eval_grad(&tg_g, p, g);
            if (dist) {
                double e = tg_abs(tg_grad_len(g) - 1.0);
                worst_unit = e > worst_unit ? e : worst_unit;
                not_unit += e > TG_UNIT_TOL ? 1u : 0u;
            }
            for (d = 0u; d < 2u; d++) {
                rmk_real lo, hi;
                double fl, fh;
                q[0] = p[0];
                q[1] = p[1];
                q[d] = p[d] + h;
                hi = q[d];
                fh = (double)rmk_geom_eval_grad(&tg_g, q, gq);
                kink = tg_abs((double)(gq[0] - g[0])) + tg_abs((double)(gq[1] - g[1])) > kink ?
                       tg_abs((double)(gq[0] - g[0])) + tg_abs((double)(gq[1] - g[1])) : kink;
                q[d] = p[d] - h;
                lo = q[d];
                fl = (double)rmk_geom_eval_grad(&tg_g, q, gq);
                kink = tg_abs((double)(gq[0] - g[0])) + tg_abs((double)(gq[1] - g[1])) > kink ?
                       tg_abs((double)(gq[0] - g[0])) + tg_abs((double)(gq[1] - g[1])) : kink;
                fd[d] = (fh - fl) / (double)(hi - lo);
            }
            /* a kink near: the gradient changes across the stencil by much
             * more than the curvature explains (relative: the airfoil's
             * gradients are small near its leading edge) */
            glen = tg_grad_len(g);
            if (kink > TG_KINK * glen) {
                continue;
            }
            compared++;
            /* a central difference of a C1 function is off by up to about
             * half the gradient's change across the stencil; rounding adds
             * eps |phi| / h */
            tol = TG_FD_TOL * (glen + tg_abs((double)phi) / size) + 0.5 * kink;
            err = tg_abs(fd[0] - (double)g[0]) + tg_abs(fd[1] - (double)g[1]);
            { /* the test's power: a gradient turned by 1 degree must fail it */
                double tx = 0.99984769515639 * (double)g[0] - 0.01745240643728 * (double)g[1];
                double ty = 0.01745240643728 * (double)g[0] + 0.99984769515639 * (double)g[1];
                caught += tg_abs(fd[0] - tx) + tg_abs(fd[1] - ty) > tol ? 1u : 0u;
            }
            worst = err / tol > worst ? err / tol : worst;
            bad += err > tol ? 1u : 0u;
            if (TG_VERBOSE && err > tol) {
                rmk_test_puts("grad vs differences fails: case ");
                rmk_test_putu(k);
                rmk_test_puts(" err/tol ");
                rmk_test_putd(err / tol, 3);
                rmk_test_puts(" kink ");
                rmk_test_putd(kink, 6);
                rmk_test_puts(" at ");
                rmk_test_putd((double)p[0], 6);
                rmk_test_puts(" ");
                rmk_test_putd((double)p[1], 6);
                rmk_test_puts("\n");
            }
        }
        RMK_CHECK(t, compared > n / 2u); /* most points are away from kinks */
        all += compared;
    }
    RMK_CHECK(t, caught > all - all / 20u);
    RMK_CHECK_INT(t, bad, 0);
    RMK_CHECK_INT(t, not_unit, 0);
    if (TG_VERBOSE) {
        rmk_test_puts("grad vs differences: worst err/tol ");
        rmk_test_putd(worst, 3);
        rmk_test_puts(", worst ||g| - 1| ");
        rmk_test_putd(worst_unit * 1e9, 3);
        rmk_test_puts("e-9, a 1-degree error caught at ");
        rmk_test_putu(caught);
        rmk_test_puts(" of ");
        rmk_test_putu(all);
        rmk_test_puts("\n");
    }
}

/* x <- x - phi g / |g|^2 from points within 5% of the size of the
 * boundary: on phi = 0 (to rounding) in 1-2 steps for the distances. */
static void test_geom_grad_newton_lands_on_the_boundary(rmk_test *t)
{
    rmk_rng rng;
    unsigned k, i, n = tg_samples(t, 2000u), tried, failed = 0u, steps_max[TG_GRAD_CASES];
    unsigned one_step = 0u, total = 0u;
    rmk_real box[4];
    int dist;
    rmk_rng_seed(&rng, 93u);
    for (k = 0u; k < TG_GRAD_CASES; k++) {
        double size;
        rmk_real tol;
        steps_max[k] = 0u;
        if (k == 11u || k == 13u) {
            continue; /* unions and intersections: near a seam a step can land inside the other operand */
        }
        RMK_CHECK_INT(t, tg_grad_case(k, &dist), RMK_OK);
        RMK_CHECK_INT(t, rmk_geom_bbox(&tg_g, box), RMK_OK);
        size = (double)rmk_max(box[2] - box[0], box[3] - box[1]);
        tol = (rmk_real)(64.0 * (double)RMK_REAL_EPSILON * (size + 4.0));
        tried = 0u;
        for (i = 0u; i < 40u * n && tried < n; i++) { /* rejection: near the boundary */
            rmk_real p[2], g[2], phi;
            unsigned s;
            if (dist) {
                tg_grad_point(&rng, box, p);
            } else { /* the airfoil's function is no distance: start within 1% of the chord of the profile */
                const rmk_geom_naca4 *a = &tg_g.node[k == 9u ? 0u : 1u].u.naca4;
                double x = tg_uniform(&rng, 0.05, 0.95);
                double yt = 0.6 * (0.2969 * tg_sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
                                   0.1036 * x * x * x * x);
                double y = (i % 2u == 0u ? 1.0 : -1.0) * (yt + tg_uniform(&rng, -0.01, 0.01));
                double ch = (double)a->chord;
                p[0] = (rmk_real)((double)a->x0 + ch * ((double)a->c * x - (double)a->s * y));
                p[1] = (rmk_real)((double)a->y0 + ch * ((double)a->s * x + (double)a->c * y));
            }
            phi = rmk_geom_eval_grad(&tg_g, p, g);
            if (!(tg_abs((double)phi) < 0.05 * size) || phi == RMK_R(0.0) || k == 8u) {
                continue; /* (the capsule of radius 0 has no zero set to land on but itself) */
            }
            tried++;
            for (s = 1u; s <= 8u; s++) {
                rmk_real g2 = g[0] * g[0] + g[1] * g[1];
                p[0] = p[0] - phi * g[0] / g2;
                p[1] = p[1] - phi * g[1] / g2;
                phi = rmk_geom_eval_grad(&tg_g, p, g);
                if (rmk_abs(phi) <= tol) {
                    break;
                }
            }
            if (s > 8u || (dist && s > 2u)) {
                failed++;
                if (TG_VERBOSE) {
                    rmk_test_puts("grad Newton fails: case ");
                    rmk_test_putu(k);
                    rmk_test_puts(" phi ");
                    rmk_test_putd((double)phi * 1e12, 3);
                    rmk_test_puts("e-12 at ");
                    rmk_test_putd((double)p[0], 6);
                    rmk_test_puts(" ");
                    rmk_test_putd((double)p[1], 6);
                    rmk_test_puts("\n");
                }
                continue;
            }
            steps_max[k] = s > steps_max[k] ? s : steps_max[k];
            one_step += s == 1u ? 1u : 0u;
            total++;
        }
        RMK_CHECK(t, k == 8u || tried == n);
    }
    RMK_CHECK_INT(t, failed, 0);
    RMK_CHECK(t, one_step > total / 2u);
    RMK_CHECK(t, steps_max[9] <= 6u && steps_max[12] <= 6u); /* the airfoil: Newton on a polynomial */
    if (TG_VERBOSE) {
        rmk_test_puts("grad Newton max steps per case:");
        for (k = 0u; k < TG_GRAD_CASES; k++) {
            rmk_test_puts(" ");
            rmk_test_putu(steps_max[k]);
        }
        rmk_test_puts(", one step ");
        rmk_test_putu(one_step);
        rmk_test_puts(" of ");
        rmk_test_putu(total);
        rmk_test_puts("\n");
    }
}

/* The documented choices where phi has no gradient, and NaN input. */
static void test_geom_grad_kinks_centres_and_nan_are_defined(rmk_test *t)
{
    volatile rmk_real zero = RMK_R(0.0);
    rmk_real nan = zero / zero;
    rmk_real p[2], g[2];
    unsigned k, j;
    int dist;
    /* circle centre: (1, 0) */
    RMK_CHECK_INT(t, tg_grad_case(0u, &dist), RMK_OK);
    p[0] = tg_g.node[0].u.circle.cx;
    p[1] = tg_g.node[0].u.circle.cy;
    (void)rmk_geom_eval_grad(&tg_g, p, g);
    RMK_CHECK(t, g[0] == RMK_R(1.0) && g[1] == RMK_R(0.0));
    /* the box [-1, 3] x [-1, 1]: at the centre the nearer (y) side; on the
     * diagonal, where the sides tie, the x side; outside a corner, the
     * direction from it */
    RMK_CHECK_INT(t, rmk_geom_init(&tg_g, tg_nodes, 1u), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_add_box(&tg_g, RMK_R(-1.0), RMK_R(-1.0), RMK_R(3.0), RMK_R(1.0)), RMK_OK);
    RMK_CHECK_INT(t, rmk_geom_finish(&tg_g, NULL), RMK_OK);
    p[0] = RMK_R(1.0);
    p[1] = RMK_R(0.0);
    (void)rmk_geom_eval_grad(&tg_g, p, g);
    RMK_CHECK(t, g[0] == RMK_R(0.0) && g[1] == RMK_R(1.0));
    p[0] = RMK_R(2.5);
    p[1] = RMK_R(-0.5);
    (void)rmk_geom_eval_grad(&tg_g, p, g);
    RMK_CHECK(t, g[0] == RMK_R(1.0) && g[1] == RMK_R(0.0));
    p[0] = RMK_R(-0.5);
    (void)rmk_geom_eval_grad(&tg_g, p, g);
    RMK_CHECK(t, g[0] == RMK_R(-1.0) && g[1] == RMK_R(0.0));
    p[0] = RMK_R(4.0);
    p[1] = RMK_R(2.0);
    RMK_CHECK_NEAR(t, rmk_geom_eval_grad(&tg_g, p, g), 1.4142135623730951, 4.0 * TG_TOL);
    RMK_CHECK_NEAR(t, g[0], 0.70710678118654752, TG_UNIT_TOL);
    RMK_CHECK_NEAR(t, g[1], 0.70710678118654752, TG_UNIT_TOL);
    /* rotated ellipse centre: towards the nearer vertex, the minor axis, rotated */
    RMK_CHECK_INT(t, tg_grad_case(1u, &dist), RMK_OK);
    p[0] = tg_g.node[0].u.ellipse.cx;
    p[1] = tg_g.node[0].u.ellipse.cy;
    (void)rmk_geom_eval_grad(&tg_g, p, g);
    RMK_CHECK_NEAR(t, g[0], -(double)tg_g.node[0].u.ellipse.s, 1e-6);
    RMK_CHECK_NEAR(t, g[1], (double)tg_g.node[0].u.ellipse.c, 1e-6);
    /* on the boundary of a polygon: the outward normal, both orientations */
    for (k = 5u; k <= 6u; k++) {
        const rmk_real *v;
        RMK_CHECK_INT(t, tg_grad_case(k, &dist), RMK_OK);
        v = tg_g.node[0].u.polygon.xy;
        for (j = 0u; j < 10u; j++) { /* each vertex and each edge's midpoint */
            const rmk_real *a = v + 2u * j, *b = v + 2u * ((j + 1u) % 10u);
            rmk_real q[2], phi_out;
            RMK_CHECK(t, rmk_geom_eval_grad(&tg_g, a, g) == RMK_R(0.0));
            RMK_CHECK(t, tg_abs(tg_grad_len(g) - 1.0) < TG_UNIT_TOL);
            /* a small step along it leaves the polygon */
            q[0] = a[0] + RMK_R(0.01) * g[0];
            q[1] = a[1] + RMK_R(0.01) * g[1];
            RMK_CHECK(t, rmk_geom_eval(&tg_g, q) > RMK_R(0.0));
            p[0] = RMK_R(0.5) * (a[0] + b[0]);
            p[1] = RMK_R(0.5) * (a[1] + b[1]);
            phi_out = rmk_geom_eval_grad(&tg_g, p, g);
            q[0] = p[0] + RMK_R(0.01) * g[0];
            q[1] = p[1] + RMK_R(0.01) * g[1];
            RMK_CHECK(t, tg_abs((double)phi_out) < 1e-5);
            RMK_CHECK(t, rmk_geom_eval(&tg_g, q) > RMK_R(0.009));
        }
    }
    /* CSG ties: the left operand's gradient. Discs at (-1, 0) and (1, 0)
     * of radius 0.5 tie at the origin (union, intersection); the unit disc
     * minus the disc of radius 0.5 ties at (0.75, 0). */
    for (k = 0u; k < 3u; k++) {
        rmk_geom_kind op = k == 0u ? RMK_GEOM_UNION : (k == 1u ? RMK_GEOM_INTERSECTION : RMK_GEOM_DIFFERENCE);
        RMK_CHECK_INT(t, rmk_geom_init(&tg_g, tg_nodes, 3u), RMK_OK);
        RMK_CHECK_INT(t, rmk_geom_add_circle(&tg_g, k < 2u ? RMK_R(-1.0) : RMK_R(0.0), RMK_R(0.0),
                                             k < 2u ? RMK_R(0.5) : RMK_R(1.0)), RMK_OK);
        RMK_CHECK_INT(t, rmk_geom_add_circle(&tg_g, k < 2u ? RMK_R(1.0) : RMK_R(0.0), RMK_R(0.0), RMK_R(0.5)), RMK_OK);
        RMK_CHECK_INT(t, rmk_geom_add_op(&tg_g, op), RMK_OK);
        RMK_CHECK_INT(t, rmk_geom_finish(&tg_g, NULL), RMK_OK);
        p[0] = k < 2u ? RMK_R(0.0) : RMK_R(0.75);
        p[1] = RMK_R(0.0);
        RMK_CHECK(t, tg_abs((double)rmk_geom_node_phi(&tg_g.node[0], p)) ==
                     tg_abs((double)rmk_geom_node_phi(&tg_g.node[1], p))); /* the premise */
        (void)rmk_geom_eval_grad(&tg_g, p, g);
        RMK_CHECK(t, g[0] == RMK_R(1.0) && g[1] == RMK_R(0.0));
    }
    /* on the polyline of a capsule: a unit normal of the segment */
    RMK_CHECK_INT(t, tg_grad_case(7u, &dist), RMK_OK);
    p[0] = RMK_R(0.5);
    p[1] = RMK_R(0.25);
    (void)rmk_geom_eval_grad(&tg_g, p, g);
    RMK_CHECK(t, tg_abs(tg_grad_len(g) - 1.0) < TG_UNIT_TOL);
    RMK_CHECK(t, tg_abs((double)(g[0] * RMK_R(1.0) + g[1] * RMK_R(-0.5))) < 1e-6); /* orthogonal to (1, -0.5) */
    /* NaN coordinates: rmk_geom_phi's value, a finite unit vector */
    for (k = 0u; k < TG_GRAD_CASES; k++) {
        RMK_CHECK_INT(t, tg_grad_case(k, &dist), RMK_OK);
        for (j = 0u; j < 3u; j++) {
            p[0] = j != 1u ? nan : RMK_R(0.1);
            p[1] = j != 0u ? nan : RMK_R(0.1);
            g[0] = g[1] = nan;
            RMK_CHECK(t, tg_same_bits(rmk_geom_eval_grad(&tg_g, p, g), rmk_geom_eval(&tg_g, p)));
            RMK_CHECK(t, tg_grad_finite(g));
            RMK_CHECK(t, tg_abs(tg_grad_len(g) - 1.0) < TG_UNIT_TOL);
        }
        /* far away: still finite */
        p[0] = (rmk_real)1e15;
        p[1] = (rmk_real)-3e14;
        (void)rmk_geom_eval_grad(&tg_g, p, g);
        RMK_CHECK(t, tg_grad_finite(g));
    }
}

/* The same phi and gradients on every target of one real type. */
static void test_geom_grad_bits_are_the_same_everywhere(rmk_test *t)
{
    rmk_rng rng;
    uint32_t h = 2166136261u;
    unsigned k, i;
    rmk_real box[4];
    int dist;
    rmk_rng_seed(&rng, 94u);
    for (k = 0u; k < TG_GRAD_CASES; k++) {
        RMK_CHECK_INT(t, tg_grad_case(k, &dist), RMK_OK);
        RMK_CHECK_INT(t, rmk_geom_bbox(&tg_g, box), RMK_OK);
        for (i = 0u; i < 32u; i++) {
            rmk_real p[2], g[2];
            tg_grad_point(&rng, box, p);
            h = tg_hash(h, rmk_geom_eval_grad(&tg_g, p, g));
            h = tg_hash(h, g[0]);
            h = tg_hash(h, g[1]);
        }
    }
    rmk_test_bits("geom_grad", h);
}

void suite_geom(rmk_test *t)
{
    RMK_TEST_RUN(t, test_circle_phi_is_distance_to_the_circle);
    RMK_TEST_RUN(t, test_box_phi_matches_distance_to_its_edges);
    RMK_TEST_RUN(t, test_polygon_phi_matches_brute_force_distance_and_crossing_sign);
    RMK_TEST_RUN(t, test_capsule_phi_is_polyline_distance_minus_radius);
    RMK_TEST_RUN(t, test_ellipse_phi_matches_a_densely_sampled_ellipse);
    RMK_TEST_RUN(t, test_ellipse_newton_matches_bisection_reference_for_axis_ratios);
    RMK_TEST_RUN(t, test_ellipse_special_cases_keep_their_closed_forms);
    RMK_TEST_RUN(t, test_ellipse_distance_bits_are_the_same_everywhere);
    RMK_TEST_RUN(t, test_naca4_is_distmesh_airfoil_function);
    RMK_TEST_RUN(t, test_csg_values_are_min_max_by_definition_and_signs_follow_sets);
    RMK_TEST_RUN(t, test_csg_naca_domain_has_the_airfoil_as_a_hole);
    RMK_TEST_RUN(t, test_moving_a_part_changes_phi_without_rebuilding);
    RMK_TEST_RUN(t, test_builder_rejects_each_fault_with_its_own_status);
    RMK_TEST_RUN(t, test_bbox_contains_every_cases_domain);
    RMK_TEST_RUN(t, test_sincos_is_accurate_and_periodic);
    RMK_TEST_RUN(t, test_corner_fn_finds_box_corners_within_the_radius);
    RMK_TEST_RUN(t, test_corner_fn_finds_rotated_box_corners);
    RMK_TEST_RUN(t, test_corner_fn_ignores_corners_hidden_by_csg);
    RMK_TEST_RUN(t, test_corner_fn_finds_polygon_vertices_and_the_trailing_edge);
    RMK_TEST_RUN(t, test_corner_fn_refuses_bad_arguments_and_writes_nothing);
    RMK_TEST_RUN(t, test_corner_fn_bits_are_the_same_everywhere);
    RMK_TEST_RUN(t, test_project_point_lands_on_the_boundary_in_few_steps);
    RMK_TEST_RUN(t, test_project_point_refuses_bad_input_and_leaves_output);
    RMK_TEST_RUN(t, test_geom_grad_value_is_phi_bit_for_bit);
    RMK_TEST_RUN(t, test_geom_grad_matches_differences_of_phi);
    RMK_TEST_RUN(t, test_geom_grad_newton_lands_on_the_boundary);
    RMK_TEST_RUN(t, test_geom_grad_kinks_centres_and_nan_are_defined);
    RMK_TEST_RUN(t, test_geom_grad_bits_are_the_same_everywhere);
}
