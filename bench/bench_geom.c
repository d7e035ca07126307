/*
 * bench_geom.c - how long one phi call of each rmk_geom primitive takes on
 * the host (the counterpart of bench/target/bench_geom_target.c, which
 * counts instructions on the targets), and what the ellipse's Newton
 * iteration gains over the bisection it replaced.
 *
 * Each primitive is a one-node geometry; rmk_geom_node_phi runs over
 * NPTS points, a third near the boundary (a random point of the grown
 * bounding box projected onto phi = 0 with rmk_project_point, then moved
 * by up to 2% of the size), the rest uniform in the bounding box grown by
 * half its size on every side; the loop over the points is repeated until
 * it has run for at least 0.2 s, the best of 5 such runs counts. For the
 * ellipses the same points also go through a frozen copy of the old
 * bisection (old_ns_per_call) and through rmk_geom_ellipse_dist for the
 * iteration counts, and the largest |new - old| is given in units of
 * eps * max(a, b). The same points also go through rmk_geom_phi and
 * rmk_geom_phi_grad of the one-node geometry (phi_ns_per_call,
 * grad_ns_per_call: the whole entry point). One JSON object per
 * primitive, then one for rmk_geom_corner_fn. Host only (libc for timing); the real type is the
 * tool's (double).
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "rmk_geom.h"
#include "rmk_math.h"
#include "rmk_project.h"

#define NPTS 4096u

static rmk_real pts[2u * NPTS];
static rmk_geom_node nodes[8];
static rmk_geom geom;
static volatile rmk_real sink;

static const rmk_real cases_poly[20] = {
    -0.4, -0.5, 0.4, -0.2, 0.4, -0.7, 1.5, -0.4, 0.9, 0.1,
    1.6, 0.8, 0.5, 0.5, 0.2, 1.0, 0.1, 0.4, -0.7, 0.7 };
static const rmk_real line3[6] = { -1.0, 0.0, 0.0, 0.5, 1.0, 0.0 };

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ------------------------------------------------------------ the old ellipse */

/* Frozen copy of the ellipse distance before the Newton iteration (the
 * same code as in bench/target/bench_geom_target.c). */
static rmk_real old_quadrant(rmk_real a, rmk_real b, rmk_real x0, rmk_real y0)
{
    rmk_real z0, z1, r0, rm1, lo, hi, w, u, v;
    unsigned k;
    if (y0 == 0) {
        rmk_real a2b2 = a * a - b * b;
        if (x0 * a < a2b2) {
            rmk_real xe = a * a * x0 / a2b2;
            rmk_real q = xe / a;
            rmk_real ye = b * rmk_sqrt(rmk_max(0, 1 - q * q));
            rmk_real dx = xe - x0;
            return -rmk_sqrt(dx * dx + ye * ye);
        }
        return x0 - a;
    }
    if (x0 == 0) {
        return y0 - b;
    }
    z0 = x0 / a;
    z1 = y0 / b;
    r0 = (a / b) * (a / b);
    rm1 = r0 - 1;
    lo = rmk_max(z1, r0 * (z0 - 1) + 1);
    {
        rmk_real g = z0 * z0 + z1 * z1 - 1;
        if (g == 0) {
            return 0;
        }
        if (g < 0) {
            hi = 1;
        } else {
            rmk_real w0 = r0 * z0;
            hi = rmk_sqrt(w0 * w0 + z1 * z1);
        }
    }
    w = lo;
    for (k = 0u; k < RMK_GEOM_ELLIPSE_ITERS; k++) {
        rmk_real n0, n1, gw;
        w = (hi > 4 * lo) ? rmk_sqrt(lo) * rmk_sqrt(hi) : (rmk_real)0.5 * (lo + hi);
        if (!(w > lo && w < hi)) {
            break;
        }
        n0 = r0 * z0 / (w + rm1);
        n1 = z1 / w;
        gw = (n0 * n0 + n1 * n1) - 1;
        if (gw > 0) {
            lo = w;
        } else if (gw < 0) {
            hi = w;
        } else {
            break;
        }
    }
    u = x0 / (w + rm1);
    v = y0 / w;
    return (w - 1) * rmk_sqrt(u * u + v * v);
}

static rmk_real old_ellipse(const rmk_geom_ellipse *e, const rmk_real p[2])
{
    rmk_real dx = p[0] - e->cx, dy = p[1] - e->cy;
    rmk_real lx = rmk_abs(e->c * dx + e->s * dy), ly = rmk_abs(e->c * dy - e->s * dx);
    return e->a >= e->b ? old_quadrant(e->a, e->b, lx, ly) : old_quadrant(e->b, e->a, ly, lx);
}

/* ------------------------------------------------------------ points, timing */

static double unit(void) { return (double)rand() / ((double)RAND_MAX + 1.0); }

static int make_points(void)
{
    rmk_real box[4];
    rmk_sdf sdf;
    rmk_project_params prm;
    double w, h, size;
    unsigned i;
    if (rmk_geom_bbox(&geom, box) != RMK_OK || rmk_geom_sdf(&geom, &sdf) != RMK_OK) {
        return -1;
    }
    w = box[2] - box[0];
    h = box[3] - box[1];
    size = w > h ? w : h;
    prm.h = (rmk_real)(size / 8.0);
    prm.tol = (rmk_real)(size * 1e-9);
    prm.max_iter = 8u;
    srand(2024u);
    for (i = 0u; i < NPTS; i++) {
        rmk_real p[2];
        p[0] = (rmk_real)(box[0] - 0.5 * w + 2.0 * w * unit());
        p[1] = (rmk_real)(box[1] - 0.5 * h + 2.0 * h * unit());
        if (i % 3u == 0u) {
            rmk_real q[2];
            if (rmk_project_point(&sdf, p, &prm, q, NULL) == RMK_OK) {
                p[0] = (rmk_real)(q[0] + 0.04 * size * (unit() - 0.5));
                p[1] = (rmk_real)(q[1] + 0.04 * size * (unit() - 0.5));
            }
        }
        pts[2u * i] = p[0];
        pts[2u * i + 1u] = p[1];
    }
    return 0;
}

/* ns per call of phi over the points: best of 5 runs of >= 0.2 s.
 * what: 0 rmk_geom_node_phi, 1 the old ellipse, 2 rmk_geom_phi,
 * 3 rmk_geom_phi_grad. */
static double time_calls(int what)
{
    const rmk_geom_node *nd = &geom.node[0];
    double best = 1e30;
    int run;
    for (run = 0; run < 5; run++) {
        double t0 = now(), t;
        unsigned long calls = 0u;
        do {
            unsigned i;
            rmk_real acc = 0;
            for (i = 0u; i < NPTS; i++) {
                rmk_real g[2];
                if (what == 1) {
                    acc += old_ellipse(&nd->u.ellipse, pts + 2u * i);
                } else if (what == 2) {
                    acc += rmk_geom_phi(pts + 2u * i, &geom);
                } else if (what == 3) {
                    acc += rmk_geom_phi_grad(pts + 2u * i, g, &geom) + g[0];
                } else {
                    acc += rmk_geom_node_phi(nd, pts + 2u * i);
                }
            }
            sink = acc;
            calls += NPTS;
            t = now() - t0;
        } while (t < 0.2);
        if (t / (double)calls < best) {
            best = t / (double)calls;
        }
    }
    return best * 1e9;
}

static void one(const char *name, int st)
{
    const rmk_geom_node *nd = &geom.node[0];
    if (st != RMK_OK || rmk_geom_finish(&geom, NULL) != RMK_OK || make_points() != 0) {
        printf("{\"bench\":\"geom\",\"prim\":\"%s\",\"error\":\"set-up failed\"}\n", name);
        return;
    }
    printf("{\"bench\":\"geom\",\"prim\":\"%s\",\"real\":\"%s\",\"points\":%u,\"ns_per_call\":%.1f",
           name, RMK_REAL_DOUBLE ? "double" : "float", NPTS, time_calls(0));
    printf(",\"phi_ns_per_call\":%.1f,\"grad_ns_per_call\":%.1f", time_calls(2), time_calls(3));
    if (nd->kind == RMK_GEOM_ELLIPSE) {
        const rmk_geom_ellipse *e = &nd->u.ellipse;
        double worst = 0.0, sum = 0.0, unit_err = (double)RMK_REAL_EPSILON * (double)rmk_max(e->a, e->b);
        unsigned i, smax = 0u, hist[8] = { 0 };
        for (i = 0u; i < NPTS; i++) {
            const rmk_real *p = pts + 2u * i;
            rmk_real dx = p[0] - e->cx, dy = p[1] - e->cy;
            unsigned steps;
            double d = (double)(rmk_geom_node_phi(nd, p) - old_ellipse(e, p));
            (void)rmk_geom_ellipse_dist(e->a, e->b, e->c * dx + e->s * dy, e->c * dy - e->s * dx, &steps);
            d = d < 0 ? -d : d;
            worst = d > worst ? d : worst;
            sum += steps;
            smax = steps > smax ? steps : smax;
            hist[steps < 7u ? steps : 7u]++;
        }
        printf(",\"old_ns_per_call\":%.1f,\"steps_mean\":%.2f,\"steps_max\":%u,"
               "\"steps_hist_0_to_7plus\":[%u,%u,%u,%u,%u,%u,%u,%u],\"max_diff_eps_a\":%.2f",
               time_calls(1), sum / NPTS, smax, hist[0], hist[1], hist[2], hist[3], hist[4], hist[5],
               hist[6], hist[7], worst / unit_err);
    }
    printf("}\n");
}

static void corners(void)
{
    int st = rmk_geom_init(&geom, nodes, 8u);
    rmk_real box[4];
    double t0, t;
    unsigned long calls = 0u, nfound = 0u;
    /* a rect with two holes: the polygon and a rotated box (18 corners) */
    st = st == RMK_OK ? rmk_geom_add_box(&geom, -1.5, -1.5, 2.5, 2) : st;
    st = st == RMK_OK ? rmk_geom_add_polygon(&geom, cases_poly, 10u) : st;
    st = st == RMK_OK ? rmk_geom_add_op(&geom, RMK_GEOM_DIFFERENCE) : st;
    st = st == RMK_OK ? rmk_geom_add_rotated_box(&geom, 1.8, 1.4, 0.3, 0.2, 0.6, 0.8) : st;
    st = st == RMK_OK ? rmk_geom_add_op(&geom, RMK_GEOM_DIFFERENCE) : st;
    if (st != RMK_OK || rmk_geom_finish(&geom, NULL) != RMK_OK || rmk_geom_bbox(&geom, box) != RMK_OK) {
        printf("{\"bench\":\"geom_corner\",\"error\":\"set-up failed\"}\n");
        return;
    }
    srand(77u);
    t0 = now();
    do {
        rmk_real p[2], out[2];
        bool found;
        p[0] = (rmk_real)(box[0] + (box[2] - box[0]) * unit());
        p[1] = (rmk_real)(box[1] + (box[3] - box[1]) * unit());
        if (rmk_geom_corner_fn(p, 0.5, out, &found, &geom) != RMK_OK) {
            printf("{\"bench\":\"geom_corner\",\"error\":\"rmk_geom_corner_fn failed\"}\n");
            return;
        }
        nfound += found ? 1u : 0u;
        calls++;
        t = now() - t0;
    } while (t < 0.5);
    printf("{\"bench\":\"geom_corner\",\"nodes\":%u,\"radius\":0.5,\"calls\":%lu,\"found_fraction\":%.3f,"
           "\"ns_per_call\":%.1f}\n", (unsigned)geom.n, calls, (double)nfound / (double)calls,
           1e9 * t / (double)calls);
}

int main(void)
{
    rmk_geom *g = &geom;
    rmk_geom_init(g, nodes, 8u);
    one("circle", rmk_geom_add_circle(g, 0.25, -0.5, 1.5));
    rmk_geom_init(g, nodes, 8u);
    one("ellipse_1.001", rmk_geom_add_ellipse(g, 0, 0, 1.001, 1, 1, 0));
    rmk_geom_init(g, nodes, 8u);
    one("ellipse_2", rmk_geom_add_ellipse(g, 0, 0, 2, 1, 1, 0));
    rmk_geom_init(g, nodes, 8u);
    one("ellipse_2_rot", rmk_geom_add_ellipse(g, 0.3, -0.2, 2, 1, 0.6, 0.8));
    rmk_geom_init(g, nodes, 8u);
    one("ellipse_10", rmk_geom_add_ellipse(g, 0, 0, 10, 1, 1, 0));
    rmk_geom_init(g, nodes, 8u);
    one("ellipse_100", rmk_geom_add_ellipse(g, 0, 0, 100, 1, 1, 0));
    rmk_geom_init(g, nodes, 8u);
    one("box", rmk_geom_add_box(g, -0.5, -0.65, 1.5, 0.15));
    rmk_geom_init(g, nodes, 8u);
    one("box_rot", rmk_geom_add_rotated_box(g, 0.5, -0.25, 1, 0.4, 0.6, 0.8));
    rmk_geom_init(g, nodes, 8u);
    one("polygon_10", rmk_geom_add_polygon(g, cases_poly, 10u));
    rmk_geom_init(g, nodes, 8u);
    one("capsule_3", rmk_geom_add_capsule(g, line3, 3u, 0.2));
    rmk_geom_init(g, nodes, 8u);
    one("naca0012", rmk_geom_add_naca4(g, 0, 0, 1, 0.12, 1, 0));
    corners();
    return 0;
}
