/* test_size_geom.c - geometric size limits: curvature of analytic
 * boundaries (disc, ellipse, square), thickness of thin parts (slab,
 * eccentric annulus), h never rising, and every refusal leaving h as it was.
 * Each geometry is an exact signed distance written here. */
#include "fixtures.h"
#include "rmk_size_geom.h"
#include "rmk_sdf.h"

/* Set to 1 to print the measured errors (docs/size_geometric.md). */
#ifndef SG_VERBOSE
#define SG_VERBOSE 0
#endif

#define SG_PI 3.14159265358979323846

static rmk_real sg_h[FX_MAX_V];
static rmk_real sg_h0[FX_MAX_V];

/* ------------------------------------------------------------ helpers */

/* sin and cos for |x| <= pi by their series (no libc on the targets). */
static void sg_sincos(double x, double *s, double *c)
{
    double ts = x;
    double tc = 1.0;
    double ss = x;
    double cc = 1.0;
    int k;
    for (k = 1; k <= 30; k++) {
        ts *= -x * x / ((2.0 * k) * (2.0 * k + 1.0));
        tc *= -x * x / ((2.0 * k - 1.0) * (2.0 * k));
        ss += ts;
        cc += tc;
    }
    *s = ss;
    *c = cc;
}

/* Angle 2 pi j / n reduced to [-pi, pi]. */
static void sg_turn(unsigned j, unsigned n, double *s, double *c)
{
    double a = 2.0 * SG_PI * (double)j / (double)n;
    if (a > SG_PI) {
        a -= 2.0 * SG_PI;
    }
    sg_sincos(a, s, c);
}

static double sg_absd(double x) { return x < 0.0 ? -x : x; }

static void sg_add_tri(fx_arrays *a, size_t p, size_t q, size_t r)
{
    a->tri[3u * a->nt] = (rmk_index)p;
    a->tri[3u * a->nt + 1u] = (rmk_index)q;
    a->tri[3u * a->nt + 2u] = (rmk_index)r;
    a->nt++;
}

/* A disc of rings: the centre, then ring k = 1..nr with 6k vertices at
 * radius k/nr, angles 2 pi j / (6k); consecutive rings zipped by angle.
 * Scaled by (sx, sy): an ellipse of semi-axes sx, sy. nr = 10: 331
 * vertices, 600 triangles, boundary spacing 2 pi / 60. Counter-clockwise. */
static void sg_disc_mesh(fx_arrays *a, unsigned nr, double sx, double sy)
{
    unsigned k;
    a->nv = 1u;
    a->nt = 0u;
    a->xy[0] = 0;
    a->xy[1] = 0;
    for (k = 1u; k <= nr; k++) {
        unsigned j;
        for (j = 0u; j < 6u * k; j++) {
            double s;
            double c;
            sg_turn(j, 6u * k, &s, &c);
            a->xy[2u * a->nv] = (rmk_real)(sx * c * (double)k / (double)nr);
            a->xy[2u * a->nv + 1u] = (rmk_real)(sy * s * (double)k / (double)nr);
            a->nv++;
        }
    }
    for (k = 1u; k <= 6u; k++) { /* the centre fan */
        sg_add_tri(a, 0u, k, k % 6u + 1u);
    }
    for (k = 2u; k <= nr; k++) {
        size_t sa = 1u + 3u * (size_t)(k - 1u) * (k - 2u); /* first vertex of ring k-1 */
        size_t sb = 1u + 3u * (size_t)k * (k - 1u);        /* first vertex of ring k */
        unsigned na = 6u * (k - 1u);
        unsigned nb = 6u * k;
        unsigned i = 0u;
        unsigned j = 0u;
        while (i < na || j < nb) { /* na + nb steps */
            /* next angles in turns: (i+1)/na against (j+1)/nb */
            if (j < nb && (i == na || (unsigned long)(j + 1u) * na <= (unsigned long)(i + 1u) * nb)) {
                sg_add_tri(a, sa + i % na, sb + j, sb + (j + 1u) % nb);
                j++;
            } else {
                sg_add_tri(a, sa + i, sb + j % nb, sa + (i + 1u) % na);
                i++;
            }
        }
    }
}

/* Grid (nx+1) x (ny+1) on [x0, x0 + nx dx] x [y0, y0 + ny dy]. */
static void sg_grid_mesh(fx_arrays *a, unsigned nx, unsigned ny, double x0, double dx, double y0,
                         double dy)
{
    size_t v;
    fx_grid(a, nx, ny);
    for (v = 0u; v < a->nv; v++) {
        a->xy[2u * v] = (rmk_real)(x0 + dx * (double)(v % (nx + 1u)));
        a->xy[2u * v + 1u] = (rmk_real)(y0 + dy * (double)(v / (nx + 1u)));
    }
}

/* Between the circle of radius r1 centred at (c, 0) (inside) and the
 * circle of radius r2 at the origin: ring i = 0..nr (0 inner, nr outer),
 * nth vertices per ring, vertex i * nth + j. */
static void sg_annulus_mesh(fx_arrays *a, unsigned nr, unsigned nth, double r1, double c, double r2)
{
    unsigned i;
    unsigned j;
    a->nv = 0u;
    a->nt = 0u;
    for (i = 0u; i <= nr; i++) {
        double s = (double)i / (double)nr;
        for (j = 0u; j < nth; j++) {
            double sn;
            double cs;
            sg_turn(j, nth, &sn, &cs);
            a->xy[2u * a->nv] = (rmk_real)((1.0 - s) * (c + r1 * cs) + s * r2 * cs);
            a->xy[2u * a->nv + 1u] = (rmk_real)((1.0 - s) * r1 * sn + s * r2 * sn);
            a->nv++;
        }
    }
    for (i = 0u; i < nr; i++) {
        for (j = 0u; j < nth; j++) {
            size_t p00 = (size_t)i * nth + j;
            size_t p01 = (size_t)i * nth + (j + 1u) % nth;
            size_t p10 = p00 + nth;
            size_t p11 = p01 + nth;
            sg_add_tri(a, p00, p10, p11);
            sg_add_tri(a, p00, p11, p01);
        }
    }
}

/* Imports `a` (which must need no reorientation: a check that the mesh
 * is not folded) and returns the import status. */
static int sg_mesh(rmk_test *t, rmk_arena *ar, rmk_mesh2 *m, const fx_arrays *a)
{
    rmk_mesh2_import_info info;
    int st;
    RMK_CHECK_INT(t, rmk_arena_init(ar, fx_arena_buffer(), FX_ARENA_BYTES), RMK_OK);
    RMK_CHECK_INT(t, rmk_mesh2_init(m, ar, a->nv, a->nt), RMK_OK);
    st = rmk_mesh2_import(m, ar, a->xy, a->nv, a->tri, a->nt, &info);
    RMK_CHECK_INT(t, st, RMK_OK);
    RMK_CHECK_INT(t, info.reoriented, 0);
    RMK_CHECK_INT(t, rmk_mesh2_check(m, NULL), RMK_OK);
    return st;
}

static void sg_fill(rmk_real *h, size_t n, rmk_real value)
{
    size_t i;
    for (i = 0u; i < n; i++) {
        h[i] = value;
        sg_h0[i] = value;
    }
}

static rmk_real sg_inf(void)
{
    volatile rmk_real zero = RMK_R(0.0);
    return RMK_R(1.0) / zero;
}

static rmk_real sg_nan(void)
{
    volatile rmk_real zero = RMK_R(0.0);
    return zero / zero;
}

static void sg_print(const char *what, double value)
{
#if SG_VERBOSE
    rmk_test_puts("    [");
    rmk_test_puts(RMK_REAL_NAME);
    rmk_test_puts("] ");
    rmk_test_puts(what);
    rmk_test_puts(": ");
    rmk_test_putd(value, 9);
    rmk_test_puts("\n");
#else
    (void)what;
    (void)value;
#endif
}

/* Tolerances per real type, about twice the measured error (see
 * docs/size_geometric.md for the error model). */
#if RMK_REAL_DOUBLE
#define SG_TOL_DISC 5e-5     /* relative, kappa on a circle (measured 2.5e-5) */
#define SG_TOL_ELLIPSE 2e-4  /* relative, kappa on the ellipse (measured 7.5e-5) */
#define SG_TOL_THICK 1e-9    /* relative, slab and gap thickness (measured 0) */
#else
#define SG_TOL_DISC 1e-3     /* measured 5.0e-4 */
#define SG_TOL_ELLIPSE 3e-3  /* measured 1.2e-3 */
#define SG_TOL_THICK 2e-5    /* measured 1.3e-7 */
#endif

/* ------------------------------------------------------------ geometries */

typedef struct sg_disc { rmk_real cx, cy, r; } sg_disc;
/* |p - c| - r, in rmk_real as a firmware would evaluate it. */
static rmk_real sg_phi_disc(const rmk_real p[2], void *ctx)
{
    const sg_disc *d = (const sg_disc *)ctx;
    rmk_real dx = p[0] - d->cx;
    rmk_real dy = p[1] - d->cy;
    return rmk_sqrt(dx * dx + dy * dy) - d->r;
}

typedef struct sg_ellipse { double a, b; } sg_ellipse;
/* Exact distance to the ellipse (x/a)^2 + (y/b)^2 = 1 near it: Newton on
 * the foot point's parameter, the point kept as a unit vector (c, s)
 * turned by each step. In double. */
static rmk_real sg_phi_ellipse(const rmk_real p[2], void *ctx)
{
    const sg_ellipse *e = (const sg_ellipse *)ctx;
    double px = (double)p[0];
    double py = (double)p[1];
    double c = px / e->a;
    double s = py / e->b;
    double n = rmk_sqrtd(c * c + s * s);
    double dx;
    double dy;
    double d;
    int it;
    if (n == 0.0) {
        c = 1.0;
        s = 0.0;
    } else {
        c /= n;
        s /= n;
    }
    for (it = 0; it < 12; it++) { /* quadratic convergence: 12 is plenty */
        double ab = e->a * e->a - e->b * e->b;
        double f = ab * s * c - px * e->a * s + py * e->b * c;
        double fp = ab * (c * c - s * s) - px * e->a * c - py * e->b * s;
        double dt;
        double sd;
        double cd;
        double c2;
        if (fp == 0.0) {
            break;
        }
        dt = -f / fp;
        if (dt > 0.5) {
            dt = 0.5;
        } else if (dt < -0.5) {
            dt = -0.5;
        }
        sg_sincos(dt, &sd, &cd);
        c2 = c * cd - s * sd;
        s = s * cd + c * sd;
        c = c2;
        n = rmk_sqrtd(c * c + s * s);
        c /= n;
        s /= n;
    }
    dx = px - e->a * c;
    dy = py - e->b * s;
    d = rmk_sqrtd(dx * dx + dy * dy);
    return (rmk_real)((px / e->a) * (px / e->a) + (py / e->b) * (py / e->b) < 1.0 ? -d : d);
}

/* The square [-a, a]^2, exact inside and out. */
static rmk_real sg_phi_box(const rmk_real p[2], void *ctx)
{
    rmk_real a = *(const rmk_real *)ctx;
    rmk_real qx = rmk_abs(p[0]) - a;
    rmk_real qy = rmk_abs(p[1]) - a;
    rmk_real ox = rmk_max(qx, RMK_R(0.0));
    rmk_real oy = rmk_max(qy, RMK_R(0.0));
    return rmk_sqrt(ox * ox + oy * oy) + rmk_min(rmk_max(qx, qy), RMK_R(0.0));
}

/* The slab |y| < t/2. */
static rmk_real sg_phi_slab(const rmk_real p[2], void *ctx)
{
    rmk_real half = *(const rmk_real *)ctx;
    return rmk_abs(p[1]) - half;
}

typedef struct sg_annulus { rmk_real r1, c, r2; } sg_annulus;
/* Inside the circle r2 at the origin, outside the circle r1 at (c, 0):
 * max of the two distances, exact inside the domain. */
static rmk_real sg_phi_annulus(const rmk_real p[2], void *ctx)
{
    const sg_annulus *g = (const sg_annulus *)ctx;
    rmk_real r = rmk_sqrt(p[0] * p[0] + p[1] * p[1]);
    rmk_real dx = p[0] - g->c;
    rmk_real ri = rmk_sqrt(dx * dx + p[1] * p[1]);
    return rmk_max(r - g->r2, g->r1 - ri);
}

/* Wraps another sdf: counts the calls, records calls near a point, and
 * returns `bad` at one exact point. */
typedef struct sg_spy {
    rmk_sdf inner;
    size_t calls;
    rmk_real watch[2];   /* calls within `radius` of this point are counted in `near` */
    rmk_real radius;
    size_t near;
    int poison;          /* return `bad` at exactly `at` */
    rmk_real at[2];
    rmk_real bad;
} sg_spy;
static rmk_real sg_phi_spy(const rmk_real p[2], void *ctx)
{
    sg_spy *s = (sg_spy *)ctx;
    s->calls++;
    if (rmk_abs(p[0] - s->watch[0]) <= s->radius && rmk_abs(p[1] - s->watch[1]) <= s->radius) {
        s->near++;
    }
    if (s->poison && p[0] == s->at[0] && p[1] == s->at[1]) {
        return s->bad;
    }
    return s->inner.phi(p, s->inner.ctx);
}

static void sg_params(rmk_size_geom_params *p, unsigned limits, rmk_real n_per_radian,
                      rmk_real n_layers, rmk_real hmin)
{
    (void)rmk_size_geom_params_default(p);
    p->limits = limits;
    p->n_per_radian = n_per_radian;
    p->n_layers = n_layers;
    p->hmin = hmin;
    p->hmax = sg_inf();
}

/* ------------------------------------------------------------ curvature */

static void test_stencil_laplacian_of_circle_is_its_curvature(rmk_test *t)
{
    sg_disc d = { RMK_R(0.0), RMK_R(0.0), RMK_R(2.0) };
    rmk_sdf sdf;
    unsigned j;
    double worst = 0.0;
    sdf.phi = sg_phi_disc;
    sdf.ctx = &d;
    for (j = 0u; j < 48u; j++) {
        double s;
        double c;
        rmk_real p[2];
        rmk_size_geom_point pt;
        /* the step a mesh of boundary spacing 2 pi R / 48 gets */
        rmk_real eps = RMK_SIZE_GEOM_FD_FRAC_DEFAULT * (rmk_real)(2.0 * SG_PI * 2.0 / 48.0);
        double err;
        sg_turn(j, 48u, &s, &c);
        p[0] = (rmk_real)(2.0 * c);
        p[1] = (rmk_real)(2.0 * s);
        if (!RMK_CHECK_INT(t, rmk_size_geom_stencil(&sdf, p, eps, &pt), RMK_OK)) {
            return;
        }
        err = sg_absd((double)pt.laplacian * 2.0 - 1.0);
        worst = err > worst ? err : worst;
        /* the unit outward normal */
        RMK_CHECK_NEAR(t, pt.grad[0], c, 10.0 * SG_TOL_DISC);
        RMK_CHECK_NEAR(t, pt.grad[1], s, 10.0 * SG_TOL_DISC);
    }
    sg_print("circle R=2: max relative error of kappa (stencil)", worst);
    RMK_CHECK(t, worst <= SG_TOL_DISC);
}

/* Disc of radius R: every boundary vertex gets h = R / n_per_radian, the
 * interior keeps its h. */
static void test_disc_boundary_gets_R_over_n_per_radian(rmk_test *t)
{
    static const double radii[] = { 1.0, 3.0 };
    unsigned r;
    for (r = 0u; r < 2u; r++) {
        rmk_arena a;
        rmk_mesh2 m;
        sg_disc d;
        rmk_sdf sdf;
        rmk_size_geom_params p;
        rmk_size_geom_report rep;
        size_t v;
        size_t nb = 0u;
        double worst = 0.0;
        double R = radii[r];
        d.cx = RMK_R(0.0);
        d.cy = RMK_R(0.0);
        d.r = (rmk_real)R;
        sdf.phi = sg_phi_disc;
        sdf.ctx = &d;
        sg_disc_mesh(&fx_a, 10u, R, R);
        if (sg_mesh(t, &a, &m, &fx_a) != RMK_OK) {
            return;
        }
        sg_params(&p, RMK_SIZE_GEOM_CURVATURE, RMK_R(5.0), RMK_R(2.0), RMK_R(1e-3));
        sg_fill(sg_h, m.nv, RMK_R(10.0));
        RMK_CHECK_INT(t, rmk_size_geometric(&m, &sdf, &p, &a, sg_h, &rep), RMK_OK);
        for (v = 0u; v < m.nv; v++) {
            if ((m.vflag[v] & RMK_VF_BOUNDARY) != 0u) {
                double kappa = 1.0 / ((double)sg_h[v] * 5.0);
                double err = sg_absd(kappa * R - 1.0);
                worst = err > worst ? err : worst;
                nb++;
            } else {
                RMK_CHECK(t, sg_h[v] == RMK_R(10.0));
            }
        }
        sg_print(R == 1.0 ? "disc R=1: max relative error of kappa" : "disc R=3: max relative error of kappa",
                 worst);
        RMK_CHECK(t, worst <= SG_TOL_DISC);
        RMK_CHECK_INT(t, nb, 60);
        RMK_CHECK_INT(t, rep.lowered, 60);
        RMK_CHECK_INT(t, rep.lowered_curvature, 60);
        RMK_CHECK_INT(t, rep.lowered_feature, 0);
        RMK_CHECK_INT(t, rep.kinks, 0);
        RMK_CHECK_INT(t, rep.phi_evals, 5u * m.nv);
    }
}

/* Ellipse a = 2, b = 1: kappa = a / b^2 = 2 at (a, 0), b / a^2 = 1/4 at (0, b). */
static void test_ellipse_curvature_at_the_axis_ends(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    sg_ellipse el = { 2.0, 1.0 };
    rmk_sdf sdf;
    rmk_size_geom_params p;
    size_t v;
    unsigned found = 0u;
    double worst = 0.0;
    double worst_any = 0.0;
    sdf.phi = sg_phi_ellipse;
    sdf.ctx = &el;
    sg_disc_mesh(&fx_a, 10u, 2.0, 1.0);
    if (sg_mesh(t, &a, &m, &fx_a) != RMK_OK) {
        return;
    }
    sg_params(&p, RMK_SIZE_GEOM_CURVATURE, RMK_R(4.0), RMK_R(2.0), RMK_R(1e-4));
    sg_fill(sg_h, m.nv, sg_inf()); /* no size yet */
    RMK_CHECK_INT(t, rmk_size_geometric(&m, &sdf, &p, &a, sg_h, NULL), RMK_OK);
    for (v = 0u; v < m.nv; v++) {
        double x = (double)m.xy[2u * v];
        double y = (double)m.xy[2u * v + 1u];
        double kappa;
        double want;
        double err;
        if ((m.vflag[v] & RMK_VF_BOUNDARY) == 0u) {
            RMK_CHECK(t, sg_h[v] == sg_inf());
            continue;
        }
        kappa = 1.0 / ((double)sg_h[v] * 4.0);
        /* kappa of the ellipse at (x, y): a b / (b^2 x^2 / a^2 + a^2 y^2 / b^2)^(3/2) */
        {
            double q = 1.0 * x * x / 4.0 + 4.0 * y * y / 1.0;
            want = 2.0 / (q * rmk_sqrtd(q));
        }
        err = sg_absd(kappa / want - 1.0);
        worst_any = err > worst_any ? err : worst_any;
        if ((sg_absd(y) < 1e-6 || sg_absd(x) < 1e-6)) {
            found++;
            worst = err > worst ? err : worst;
            if (sg_absd(y) < 1e-6) {
                RMK_CHECK_NEAR(t, kappa, 2.0, 2.0 * SG_TOL_ELLIPSE); /* relative tolerance */
            } else {
                RMK_CHECK_NEAR(t, kappa, 0.25, 0.25 * SG_TOL_ELLIPSE);
            }
        }
    }
    sg_print("ellipse 2x1: max relative error of kappa at the axis ends", worst);
    sg_print("ellipse 2x1: max relative error of kappa, all boundary vertices", worst_any);
    RMK_CHECK_INT(t, found, 4);
    RMK_CHECK(t, worst <= SG_TOL_ELLIPSE);
    RMK_CHECK(t, worst_any <= SG_TOL_ELLIPSE);
}

/* Square [-1, 1]^2: the straight edges give no curvature limit. Corners
 * flagged RMK_VF_CORNER are skipped; unflagged, each is a kink and gets
 * hmin. The only medial-axis point that triggers is the centre (the
 * diagonals are 90-degree creases, below the 120-degree threshold): the
 * centre and its 8 neighbours get 2 * 1 / n_layers, nothing else. */
static void test_square_limits_only_at_corners_and_centre(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_real half = RMK_R(1.0);
    rmk_sdf sdf;
    rmk_size_geom_params p;
    rmk_size_geom_report rep;
    size_t v;
    unsigned pass;
    sdf.phi = sg_phi_box;
    sdf.ctx = &half;
    sg_grid_mesh(&fx_a, 8u, 8u, -1.0, 0.25, -1.0, 0.25);
    if (sg_mesh(t, &a, &m, &fx_a) != RMK_OK) {
        return;
    }
    for (pass = 0u; pass < 2u; pass++) {
        size_t corners[4] = { 0u, 8u, 72u, 80u };
        unsigned k;
        for (k = 0u; k < 4u; k++) {
            m.vflag[corners[k]] = (uint8_t)(pass == 0u ? (m.vflag[corners[k]] | RMK_VF_CORNER)
                                                       : (m.vflag[corners[k]] & ~RMK_VF_CORNER));
        }
        sg_params(&p, RMK_SIZE_GEOM_CURVATURE | RMK_SIZE_GEOM_FEATURE, RMK_R(4.0), RMK_R(8.0), RMK_R(0.01));
        sg_fill(sg_h, m.nv, RMK_R(0.5));
        if (!RMK_CHECK_INT(t, rmk_size_geometric(&m, &sdf, &p, &a, sg_h, &rep), RMK_OK)) {
            return;
        }
        for (v = 0u; v < m.nv; v++) {
            unsigned i = (unsigned)(v % 9u);
            unsigned j = (unsigned)(v / 9u);
            int centre = (i >= 3u && i <= 5u && j >= 3u && j <= 5u);
            int corner = (i == 0u || i == 8u) && (j == 0u || j == 8u);
            rmk_real want = centre ? RMK_R(0.25) : (corner && pass == 1u ? RMK_R(0.01) : RMK_R(0.5));
            RMK_CHECK(t, sg_h[v] == want);
        }
        RMK_CHECK_INT(t, rep.lowered_curvature, pass == 0u ? 0u : 4u);
        RMK_CHECK_INT(t, rep.kinks, pass == 0u ? 0u : 4u);
        RMK_CHECK_INT(t, rep.skipped, pass == 0u ? 4u : 0u);
        RMK_CHECK_INT(t, rep.lowered_feature, 9);
        RMK_CHECK_INT(t, rep.medial_vertices, 1);
        RMK_CHECK_INT(t, rep.medial_edges, 0);
        RMK_CHECK_INT(t, rep.phi_evals, 5u * (m.nv - rep.skipped));
    }
}

/* A square turned by 30 degrees and moved off the origin: its edges are
 * straight, but the Laplacian is no longer exactly 0 (rounding of the
 * rotation). Below the noise floor it gives no limit, even when h is +inf. */
typedef struct sg_turned { rmk_real cx, cy, c, s, half; } sg_turned;
static rmk_real sg_phi_turned(const rmk_real p[2], void *ctx)
{
    const sg_turned *g = (const sg_turned *)ctx;
    rmk_real dx = p[0] - g->cx;
    rmk_real dy = p[1] - g->cy;
    rmk_real q[2];
    q[0] = g->c * dx + g->s * dy;
    q[1] = g->c * dy - g->s * dx;
    return sg_phi_box(q, (void *)&g->half);
}

static void test_slanted_straight_edges_give_no_limit_from_rounding_noise(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    sg_turned g;
    rmk_sdf sdf;
    rmk_size_geom_params p;
    rmk_size_geom_report rep;
    size_t v;
    double sn;
    double cs;
    sg_sincos(SG_PI / 6.0, &sn, &cs);
    g.cx = RMK_R(3.7);
    g.cy = RMK_R(-1.2);
    g.c = (rmk_real)cs;
    g.s = (rmk_real)sn;
    g.half = RMK_R(1.0);
    sdf.phi = sg_phi_turned;
    sdf.ctx = &g;
    sg_grid_mesh(&fx_a, 8u, 8u, -1.0, 0.25, -1.0, 0.25);
    for (v = 0u; v < fx_a.nv; v++) { /* turn the mesh the same way (phi = 0 on its boundary to rounding) */
        double x = (double)fx_a.xy[2u * v];
        double y = (double)fx_a.xy[2u * v + 1u];
        fx_a.xy[2u * v] = (rmk_real)(3.7 + cs * x - sn * y);
        fx_a.xy[2u * v + 1u] = (rmk_real)(-1.2 + sn * x + cs * y);
    }
    if (sg_mesh(t, &a, &m, &fx_a) != RMK_OK) {
        return;
    }
    m.vflag[0] = (uint8_t)(m.vflag[0] | RMK_VF_CORNER);
    m.vflag[8] = (uint8_t)(m.vflag[8] | RMK_VF_CORNER);
    m.vflag[72] = (uint8_t)(m.vflag[72] | RMK_VF_CORNER);
    m.vflag[80] = (uint8_t)(m.vflag[80] | RMK_VF_CORNER);
    sg_params(&p, RMK_SIZE_GEOM_CURVATURE, RMK_R(4.0), RMK_R(2.0), RMK_R(1e-3));
    sg_fill(sg_h, m.nv, sg_inf());
    RMK_CHECK_INT(t, rmk_size_geometric(&m, &sdf, &p, &a, sg_h, &rep), RMK_OK);
    RMK_CHECK_INT(t, rep.lowered, 0);
    RMK_CHECK_INT(t, rep.kinks, 0);
    RMK_CHECK_INT(t, rep.skipped, 4);
    for (v = 0u; v < m.nv; v++) {
        RMK_CHECK(t, sg_h[v] == sg_inf());
    }
}

/* 7 x 7 cells on the square: now grid edges cross the anti-diagonal, where
 * the gradient turns by 90 degrees. Only the edge through the centre (its
 * ends' gradients are opposite) counts as crossing the medial axis. */
static void test_square_creases_of_90_degrees_are_not_thin(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_real half = RMK_R(1.0);
    rmk_sdf sdf;
    rmk_size_geom_params p;
    rmk_size_geom_report rep;
    size_t v;
    sdf.phi = sg_phi_box;
    sdf.ctx = &half;
    sg_grid_mesh(&fx_a, 7u, 7u, -1.0, 2.0 / 7.0, -1.0, 2.0 / 7.0);
    if (sg_mesh(t, &a, &m, &fx_a) != RMK_OK) {
        return;
    }
    sg_params(&p, RMK_SIZE_GEOM_FEATURE, RMK_R(4.0), RMK_R(8.0), RMK_R(0.01));
    sg_fill(sg_h, m.nv, RMK_R(0.5));
    RMK_CHECK_INT(t, rmk_size_geometric(&m, &sdf, &p, &a, sg_h, &rep), RMK_OK);
    RMK_CHECK_INT(t, rep.medial_edges, 1);
    RMK_CHECK_INT(t, rep.medial_vertices, 0);
    RMK_CHECK_INT(t, rep.lowered_feature, 2);
    for (v = 0u; v < m.nv; v++) {
        int centre = (v == 3u * 8u + 3u || v == 4u * 8u + 4u);
        RMK_CHECK(t, centre ? sg_h[v] < RMK_R(0.5) : sg_h[v] == RMK_R(0.5));
    }
}

/* ------------------------------------------------------------ feature size */

/* Slab |y| < t/2 meshed by a grid 20 x ny: the vertices strictly inside
 * get t / n_layers (the whole slab is near its medial axis), the walls
 * keep h. ny = 4: a row on the axis (|grad| = 0 there); ny = 3: no row on
 * it, the axis is crossed by the edges between the two middle rows. */
static void test_slab_thickness_over_n_layers(rmk_test *t)
{
    unsigned ny;
    for (ny = 3u; ny <= 4u; ny++) {
        rmk_arena a;
        rmk_mesh2 m;
        rmk_real half = RMK_R(0.1);
        rmk_sdf sdf;
        rmk_size_geom_params p;
        rmk_size_geom_report rep;
        size_t v;
        double worst = 0.0;
        sdf.phi = sg_phi_slab;
        sdf.ctx = &half;
        sg_grid_mesh(&fx_a, 20u, ny, 0.0, 0.05, -0.1, 0.2 / (double)ny);
        if (sg_mesh(t, &a, &m, &fx_a) != RMK_OK) {
            return;
        }
        sg_params(&p, RMK_SIZE_GEOM_CURVATURE | RMK_SIZE_GEOM_FEATURE, RMK_R(4.0), RMK_R(2.0), RMK_R(1e-3));
        sg_fill(sg_h, m.nv, RMK_R(0.5));
        if (!RMK_CHECK_INT(t, rmk_size_geometric(&m, &sdf, &p, &a, sg_h, &rep), RMK_OK)) {
            return;
        }
        for (v = 0u; v < m.nv; v++) {
            unsigned j = (unsigned)(v / 21u);
            if (j == 0u || j == ny) {
                RMK_CHECK(t, sg_h[v] == RMK_R(0.5));
            } else {
                double err = sg_absd((double)sg_h[v] / 0.1 - 1.0);
                worst = err > worst ? err : worst;
            }
        }
        sg_print(ny == 3u ? "slab, 3 rows: max relative error of t/n_layers"
                          : "slab, 4 rows: max relative error of t/n_layers", worst);
        RMK_CHECK(t, worst <= SG_TOL_THICK);
        RMK_CHECK_INT(t, rep.lowered, 21u * (ny - 1u));
        RMK_CHECK_INT(t, rep.lowered_feature, 21u * (ny - 1u));
        RMK_CHECK_INT(t, rep.lowered_curvature, 0); /* straight walls; the cut ends are off phi = 0 */
        RMK_CHECK_INT(t, rep.medial_vertices, ny == 4u ? 21u : 0u);
        RMK_CHECK_INT(t, rep.medial_edges, ny == 4u ? 0u : 21u + 20u);
    }
}

/* Eccentric annulus: outer circle r2 = 1 at the origin, hole r1 = 0.5 at
 * (0.35, 0): the gap is 0.15 at angle 0 and 0.85 at angle pi. With
 * h_in = 0.1 and n_layers = 3, the thin side is lowered to ~ gap / 3 and
 * the wide side (0.85 / 3 > 0.1) is left alone. */
static void test_annulus_thin_side_refined_wide_side_not(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    sg_annulus g = { RMK_R(0.5), RMK_R(0.35), RMK_R(1.0) };
    rmk_sdf sdf;
    rmk_size_geom_params p;
    rmk_size_geom_report rep;
    size_t v;
    unsigned i;
    double worst = 0.0;
    sdf.phi = sg_phi_annulus;
    sdf.ctx = &g;
    sg_annulus_mesh(&fx_a, 4u, 64u, 0.5, 0.35, 1.0);
    if (sg_mesh(t, &a, &m, &fx_a) != RMK_OK) {
        return;
    }
    sg_params(&p, RMK_SIZE_GEOM_FEATURE, RMK_R(4.0), RMK_R(3.0), RMK_R(1e-3));
    sg_fill(sg_h, m.nv, RMK_R(0.1));
    if (!RMK_CHECK_INT(t, rmk_size_geometric(&m, &sdf, &p, &a, sg_h, &rep), RMK_OK)) {
        return;
    }
    for (i = 1u; i < 4u; i++) { /* the interior vertices on the ray at angle 0 */
        double err = sg_absd((double)sg_h[i * 64u] / 0.05 - 1.0);
        worst = err > worst ? err : worst;
    }
    sg_print("annulus gap 0.15: max relative error of gap/n_layers at angle 0", worst);
    RMK_CHECK(t, worst <= SG_TOL_THICK);
    for (v = 0u; v < m.nv; v++) {
        RMK_CHECK(t, sg_h[v] <= RMK_R(0.1));
        /* nothing finer than the thinnest gap asks for */
        RMK_CHECK(t, (double)sg_h[v] >= 0.05 * (1.0 - SG_TOL_THICK));
        if (m.xy[2u * v] < RMK_R(0.0)) { /* the wide half */
            RMK_CHECK(t, sg_h[v] == RMK_R(0.1));
        }
    }
    RMK_CHECK(t, rep.lowered_feature > 0u && rep.lowered_curvature == 0u);
}

/* ------------------------------------------------------------ contract */

/* Random h (some below hmin, some +inf): never raised, and a lowered value
 * is never below hmin. */
static void test_h_never_increases(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    sg_disc d = { RMK_R(0.0), RMK_R(0.0), RMK_R(1.0) };
    rmk_sdf sdf;
    rmk_size_geom_params p;
    rmk_size_geom_report rep;
    rmk_rng rng;
    size_t v;
    size_t lowered = 0u;
    sdf.phi = sg_phi_disc;
    sdf.ctx = &d;
    sg_disc_mesh(&fx_a, 10u, 1.0, 1.0);
    if (sg_mesh(t, &a, &m, &fx_a) != RMK_OK) {
        return;
    }
    rmk_rng_seed(&rng, 7u);
    for (v = 0u; v < m.nv; v++) {
        uint32_t k = rmk_rng_below(&rng, 10u);
        sg_h[v] = k == 0u ? sg_inf() : (rmk_real)(0.001 + 0.6 * rmk_rng_unit(&rng));
        sg_h0[v] = sg_h[v];
    }
    sg_params(&p, RMK_SIZE_GEOM_CURVATURE | RMK_SIZE_GEOM_FEATURE, RMK_R(5.0), RMK_R(4.0), RMK_R(0.05));
    RMK_CHECK_INT(t, rmk_size_geometric(&m, &sdf, &p, &a, sg_h, &rep), RMK_OK);
    for (v = 0u; v < m.nv; v++) {
        RMK_CHECK(t, sg_h[v] <= sg_h0[v]);
        RMK_CHECK(t, sg_h[v] == sg_h0[v] || sg_h[v] >= RMK_R(0.05));
        lowered += sg_h[v] < sg_h0[v] ? 1u : 0u;
    }
    RMK_CHECK_INT(t, rep.lowered, lowered);
    RMK_CHECK(t, lowered > 0u);
    /* The centre is the disc's medial axis: 2 R / n_layers. */
    RMK_CHECK(t, rep.medial_vertices >= 1u);
    RMK_CHECK(t, sg_h[0] == rmk_min(sg_h0[0], RMK_R(0.5)));
}

/* Deleted vertices and dead triangles are neither evaluated nor written,
 * even when their h is NaN. */
static void test_deleted_vertices_and_dead_triangles_are_skipped(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_real half = RMK_R(1.0);
    sg_spy spy;
    rmk_sdf sdf;
    rmk_size_geom_params p;
    rmk_size_geom_report rep;
    size_t e;
    size_t v;
    sg_grid_mesh(&fx_a, 8u, 8u, -1.0, 0.25, -1.0, 0.25);
    if (sg_mesh(t, &a, &m, &fx_a) != RMK_OK) {
        return;
    }
    /* Vertex 0 lies in triangles 0 and 1 only: kill them and it. */
    for (e = 0u; e < 6u; e++) {
        rmk_index o = m.adj[e];
        if (o != RMK_NONE && o >= 6u) {
            m.adj[o] = RMK_NONE;
        }
    }
    m.tri[0] = RMK_NONE;
    m.tri[3] = RMK_NONE;
    m.vflag[0] = (uint8_t)(m.vflag[0] | RMK_VF_DELETED);
    spy.inner.phi = sg_phi_box;
    spy.inner.ctx = &half;
    spy.calls = 0u;
    spy.watch[0] = RMK_R(-1.0);
    spy.watch[1] = RMK_R(-1.0);
    spy.radius = RMK_R(0.1);
    spy.near = 0u;
    spy.poison = 0;
    sdf.phi = sg_phi_spy;
    sdf.ctx = &spy;
    sg_params(&p, RMK_SIZE_GEOM_CURVATURE | RMK_SIZE_GEOM_FEATURE, RMK_R(4.0), RMK_R(8.0), RMK_R(0.01));
    sg_fill(sg_h, m.nv, RMK_R(0.5));
    sg_h[0] = sg_nan();
    RMK_CHECK_INT(t, rmk_size_geometric(&m, &sdf, &p, &a, sg_h, &rep), RMK_OK);
    RMK_CHECK(t, sg_h[0] != sg_h[0]); /* still NaN: untouched */
    RMK_CHECK_INT(t, spy.near, 0);
    RMK_CHECK_INT(t, spy.calls, 5u * (m.nv - 1u));
    RMK_CHECK_INT(t, rep.phi_evals, spy.calls);
    RMK_CHECK_INT(t, rep.kinks, 3);
    for (v = 1u; v < m.nv; v++) {
        /* the three corners left are unflagged kinks: hmin */
        int corner = (v == 8u || v == 72u || v == 80u);
        RMK_CHECK(t, corner ? sg_h[v] == RMK_R(0.01) : (sg_h[v] == RMK_R(0.5) || sg_h[v] == RMK_R(0.25)));
    }
}

static void test_scratch_is_the_documented_bytes_and_comes_back(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    sg_disc d = { RMK_R(0.0), RMK_R(0.0), RMK_R(1.0) };
    rmk_sdf sdf;
    rmk_size_geom_params p;
    size_t before;
    size_t v;
    sdf.phi = sg_phi_disc;
    sdf.ctx = &d;
    sg_disc_mesh(&fx_a, 6u, 1.0, 1.0);
    if (sg_mesh(t, &a, &m, &fx_a) != RMK_OK) {
        return;
    }
    sg_params(&p, RMK_SIZE_GEOM_CURVATURE | RMK_SIZE_GEOM_FEATURE, RMK_R(4.0), RMK_R(2.0), RMK_R(1e-3));
    /* A fresh arena of exactly the documented size works ... */
    {
        rmk_arena s;
        static uint64_t buf[(RMK_SIZE_GEOM_SCRATCH_BYTES(FX_MAX_V) + 7u) / 8u + 1u];
        size_t need = RMK_SIZE_GEOM_SCRATCH_BYTES(m.nv);
        RMK_CHECK_INT(t, rmk_arena_init(&s, buf, need), RMK_OK);
        sg_fill(sg_h, m.nv, RMK_R(1.0));
        RMK_CHECK_INT(t, rmk_size_geometric(&m, &sdf, &p, &s, sg_h, NULL), RMK_OK);
        RMK_CHECK_INT(t, rmk_arena_used(&s), 0);
        RMK_CHECK_INT(t, rmk_arena_peak(&s), need);
        /* ... and 8 bytes fewer is refused with nothing taken or written. */
        RMK_CHECK_INT(t, rmk_arena_init(&s, buf, need - 8u), RMK_OK);
        sg_fill(sg_h, m.nv, RMK_R(1.0));
        RMK_CHECK_INT(t, rmk_size_geometric(&m, &sdf, &p, &s, sg_h, NULL), RMK_E_NOMEM);
        RMK_CHECK_INT(t, rmk_arena_peak(&s), 0);
        for (v = 0u; v < m.nv; v++) {
            RMK_CHECK(t, sg_h[v] == RMK_R(1.0));
        }
    }
    /* m->h itself may be the array; the scratch comes back. */
    before = rmk_arena_used(&a);
    for (v = 0u; v < m.nv; v++) {
        m.h[v] = RMK_R(1.0);
    }
    RMK_CHECK_INT(t, rmk_size_geometric(&m, &sdf, &p, &a, m.h, NULL), RMK_OK);
    RMK_CHECK_INT(t, rmk_arena_used(&a), before);
    RMK_CHECK(t, m.h[m.nv - 1u] < RMK_R(1.0)); /* a boundary vertex: 1 / (4 kappa) = 0.25 */
    RMK_CHECK_INT(t, rmk_mesh2_check(&m, NULL), RMK_OK);
}

/* Runs a call expected to fail; h and the arena must be as before. */
static void sg_expect(rmk_test *t, const rmk_mesh2 *m, const rmk_sdf *sdf, const rmk_size_geom_params *p,
                      rmk_arena *a, int status, rmk_size_geom_fault fault, size_t where, const char *name)
{
    rmk_size_geom_report rep;
    size_t used = rmk_arena_used(a);
    size_t v;
    int same = 1;
    int st = rmk_size_geometric(m, sdf, p, a, sg_h, &rep);
    if (!RMK_CHECK_INT(t, st, status) || !RMK_CHECK_INT(t, rep.fault, fault) ||
        !RMK_CHECK_INT(t, rep.vertex, where)) {
        rmk_test_puts("    case: ");
        rmk_test_puts(name);
        rmk_test_puts("\n");
    }
    for (v = 0u; v < m->nv; v++) {
        /* bit-for-bit, NaN included */
        if (!(sg_h[v] == sg_h0[v] || (sg_h[v] != sg_h[v] && sg_h0[v] != sg_h0[v]))) {
            same = 0;
        }
    }
    RMK_CHECK(t, same);
    RMK_CHECK_INT(t, rmk_arena_used(a), used);
    RMK_CHECK_INT(t, rep.lowered, 0);
}

static void test_bad_parameters_are_refused_and_name_the_field(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_real half = RMK_R(0.1);
    rmk_sdf sdf;
    rmk_sdf nosdf;
    rmk_size_geom_params good;
    rmk_size_geom_params p;
    rmk_size_geom_report rep;
    sdf.phi = sg_phi_slab;
    sdf.ctx = &half;
    nosdf.phi = NULL;
    nosdf.ctx = NULL;
    sg_grid_mesh(&fx_a, 10u, 4u, 0.0, 0.05, -0.1, 0.05);
    if (sg_mesh(t, &a, &m, &fx_a) != RMK_OK) {
        return;
    }
    sg_params(&good, RMK_SIZE_GEOM_CURVATURE | RMK_SIZE_GEOM_FEATURE, RMK_R(4.0), RMK_R(2.0), RMK_R(1e-3));
    sg_fill(sg_h, m.nv, RMK_R(0.5));
    RMK_CHECK_INT(t, rmk_size_geom_params_default(NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_size_geometric(NULL, &sdf, &good, &a, sg_h, &rep), RMK_E_ARG);
    RMK_CHECK_INT(t, rep.fault, RMK_SGF_NULL);
    RMK_CHECK_INT(t, rmk_size_geometric(&m, NULL, &good, &a, sg_h, NULL), RMK_E_ARG);
    sg_expect(t, &m, &nosdf, &good, &a, RMK_E_ARG, RMK_SGF_NULL, 0u, "sdf->phi NULL");
    RMK_CHECK_INT(t, rmk_size_geometric(&m, &sdf, NULL, &a, sg_h, NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_size_geometric(&m, &sdf, &good, NULL, sg_h, NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_size_geometric(&m, &sdf, &good, &a, NULL, NULL), RMK_E_ARG);

#define SG_BAD(field, value, fault) \
    do { p = good; p.field = (value); \
         sg_expect(t, &m, &sdf, &p, &a, RMK_E_ARG, (fault), 0u, #field " = " #value); } while (0)
    SG_BAD(n_per_radian, RMK_R(0.0), RMK_SGF_N_PER_RADIAN);
    SG_BAD(n_per_radian, RMK_R(-1.0), RMK_SGF_N_PER_RADIAN);
    SG_BAD(n_per_radian, sg_nan(), RMK_SGF_N_PER_RADIAN);
    SG_BAD(n_per_radian, sg_inf(), RMK_SGF_N_PER_RADIAN);
    SG_BAD(n_layers, RMK_R(0.0), RMK_SGF_N_LAYERS);
    SG_BAD(n_layers, -sg_inf(), RMK_SGF_N_LAYERS);
    SG_BAD(n_layers, sg_nan(), RMK_SGF_N_LAYERS);
    SG_BAD(hmin, RMK_R(0.0), RMK_SGF_HMIN);
    SG_BAD(hmin, RMK_R(-1e-3), RMK_SGF_HMIN);
    SG_BAD(hmin, sg_nan(), RMK_SGF_HMIN);
    SG_BAD(hmin, sg_inf(), RMK_SGF_HMIN);
    SG_BAD(hmax, RMK_R(1e-4), RMK_SGF_HMAX); /* below hmin */
    SG_BAD(hmax, sg_nan(), RMK_SGF_HMAX);
    SG_BAD(fd_frac, RMK_R(0.0), RMK_SGF_FD_FRAC);
    SG_BAD(fd_frac, RMK_R(0.75), RMK_SGF_FD_FRAC);
    SG_BAD(fd_frac, sg_nan(), RMK_SGF_FD_FRAC);
    SG_BAD(cos_medial, RMK_R(1.0), RMK_SGF_COS_MEDIAL);
    SG_BAD(cos_medial, RMK_R(-1.5), RMK_SGF_COS_MEDIAL);
    SG_BAD(cos_medial, sg_nan(), RMK_SGF_COS_MEDIAL);
    SG_BAD(grad_min, RMK_R(-0.1), RMK_SGF_GRAD_MIN);
    SG_BAD(grad_min, RMK_R(1.5), RMK_SGF_GRAD_MIN);
    SG_BAD(grad_min, sg_nan(), RMK_SGF_GRAD_MIN);
    SG_BAD(limits, 0u, RMK_SGF_LIMITS);
    SG_BAD(limits, 4u, RMK_SGF_LIMITS);
#undef SG_BAD
    /* hmax = hmin, hmax = +inf, cos_medial = -1, grad_min = 0 and 1 are valid. */
    p = good;
    p.hmax = p.hmin;
    p.cos_medial = RMK_R(-1.0);
    p.grad_min = RMK_R(1.0);
    RMK_CHECK_INT(t, rmk_size_geometric(&m, &sdf, &p, &a, sg_h, NULL), RMK_OK);
    p.grad_min = RMK_R(0.0);
    p.fd_frac = RMK_R(0.5);
    RMK_CHECK_INT(t, rmk_size_geometric(&m, &sdf, &p, &a, sg_h, NULL), RMK_OK);
}

static void test_bad_h_phi_and_mesh_are_refused_with_the_vertex(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_real half = RMK_R(0.1);
    sg_spy spy;
    rmk_sdf sdf;
    rmk_size_geom_params p;
    rmk_index keep;
    sg_grid_mesh(&fx_a, 10u, 4u, 0.0, 0.05, -0.1, 0.05);
    if (sg_mesh(t, &a, &m, &fx_a) != RMK_OK) {
        return;
    }
    spy.inner.phi = sg_phi_slab;
    spy.inner.ctx = &half;
    spy.calls = 0u;
    spy.watch[0] = RMK_R(0.0);
    spy.watch[1] = RMK_R(0.0);
    spy.radius = RMK_R(0.0);
    spy.near = 0u;
    spy.poison = 0;
    sdf.phi = sg_phi_spy;
    sdf.ctx = &spy;
    sg_params(&p, RMK_SIZE_GEOM_CURVATURE | RMK_SIZE_GEOM_FEATURE, RMK_R(4.0), RMK_R(2.0), RMK_R(1e-3));

    sg_fill(sg_h, m.nv, RMK_R(0.5));
    sg_h[7] = sg_nan();
    sg_h0[7] = sg_h[7];
    sg_h[9] = RMK_R(-1.0); /* the lower index wins */
    sg_h0[9] = sg_h[9];
    sg_expect(t, &m, &sdf, &p, &a, RMK_E_NONFINITE, RMK_SGF_H_IN, 7u, "h NaN");
    sg_fill(sg_h, m.nv, RMK_R(0.5));
    sg_h[5] = RMK_R(0.0);
    sg_h0[5] = sg_h[5];
    sg_expect(t, &m, &sdf, &p, &a, RMK_E_ARG, RMK_SGF_H_IN, 5u, "h = 0");
    RMK_CHECK_INT(t, spy.calls, 0); /* refused before any evaluation */

    /* phi NaN (then +inf) at vertex 23's own position. */
    sg_fill(sg_h, m.nv, RMK_R(0.5));
    spy.poison = 1;
    spy.at[0] = m.xy[2u * 23u];
    spy.at[1] = m.xy[2u * 23u + 1u];
    spy.bad = sg_nan();
    sg_expect(t, &m, &sdf, &p, &a, RMK_E_NONFINITE, RMK_SGF_PHI, 23u, "phi NaN");
    spy.bad = sg_inf();
    sg_expect(t, &m, &sdf, &p, &a, RMK_E_NONFINITE, RMK_SGF_PHI, 23u, "phi inf");
    spy.poison = 0;

    /* A live triangle naming a vertex out of range. */
    keep = m.tri[3u * 4u + 1u];
    m.tri[3u * 4u + 1u] = (rmk_index)m.nv;
    sg_expect(t, &m, &sdf, &p, &a, RMK_E_INVALID, RMK_SGF_MESH, 4u, "corner out of range");
    m.tri[3u * 4u + 1u] = keep;
    RMK_CHECK_INT(t, rmk_size_geometric(&m, &sdf, &p, &a, sg_h, NULL), RMK_OK);
}

static void test_stencil_refuses_bad_input_and_vanishing_steps(rmk_test *t)
{
    sg_disc d = { RMK_R(0.0), RMK_R(0.0), RMK_R(1.0) };
    rmk_sdf sdf;
    rmk_real p[2] = { RMK_R(1.0), RMK_R(0.0) };
    rmk_size_geom_point pt;
    rmk_size_geom_point keep;
    sg_spy spy;
    sdf.phi = sg_phi_disc;
    sdf.ctx = &d;
    keep.phi = RMK_R(42.0);
    pt = keep;
    RMK_CHECK_INT(t, rmk_size_geom_stencil(NULL, p, RMK_R(0.1), &pt), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_size_geom_stencil(&sdf, NULL, RMK_R(0.1), &pt), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_size_geom_stencil(&sdf, p, RMK_R(0.1), NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_size_geom_stencil(&sdf, p, RMK_R(0.0), &pt), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_size_geom_stencil(&sdf, p, sg_nan(), &pt), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_size_geom_stencil(&sdf, p, sg_inf(), &pt), RMK_E_ARG);
    /* eps below half an ulp of x: x + eps == x. */
#if RMK_REAL_DOUBLE
    p[0] = 1e15;
#else
    p[0] = 1e6f;
#endif
    RMK_CHECK_INT(t, rmk_size_geom_stencil(&sdf, p, RMK_R(1e-3), &pt), RMK_E_RANGE);
    p[0] = RMK_R(1.0);
    spy.inner = sdf;
    spy.calls = 0u;
    spy.radius = RMK_R(-1.0);
    spy.near = 0u;
    spy.watch[0] = spy.watch[1] = RMK_R(0.0);
    spy.poison = 1;
    spy.at[0] = RMK_R(1.0);
    spy.at[1] = RMK_R(0.1);
    spy.bad = sg_nan();
    sdf.phi = sg_phi_spy;
    sdf.ctx = &spy;
    RMK_CHECK_INT(t, rmk_size_geom_stencil(&sdf, p, RMK_R(0.1), &pt), RMK_E_NONFINITE);
    RMK_CHECK_INT(t, spy.calls, 5);
    RMK_CHECK(t, pt.phi == RMK_R(42.0));
}

/* The same bits on every target: a checksum of the disc and annulus
 * results, per real type, taken on the host. */
static uint32_t sg_hash(const rmk_real *h, size_t n, uint32_t x)
{
    size_t i;
    for (i = 0u; i < n; i++) {
        const unsigned char *b = (const unsigned char *)&h[i];
        size_t k;
        for (k = 0u; k < sizeof(rmk_real); k++) {
            x = (x ^ b[k]) * 16777619u;
        }
    }
    return x;
}

static void test_results_are_bit_identical_to_the_host(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    sg_disc d = { RMK_R(0.0), RMK_R(0.0), RMK_R(1.0) };
    sg_annulus g = { RMK_R(0.5), RMK_R(0.35), RMK_R(1.0) };
    rmk_sdf sdf;
    rmk_size_geom_params p;
    uint32_t x = 2166136261u;
    sdf.phi = sg_phi_disc;
    sdf.ctx = &d;
    sg_disc_mesh(&fx_a, 10u, 1.0, 1.0);
    if (sg_mesh(t, &a, &m, &fx_a) != RMK_OK) {
        return;
    }
    sg_params(&p, RMK_SIZE_GEOM_CURVATURE | RMK_SIZE_GEOM_FEATURE, RMK_R(5.0), RMK_R(4.0), RMK_R(1e-3));
    sg_fill(sg_h, m.nv, RMK_R(1.0));
    RMK_CHECK_INT(t, rmk_size_geometric(&m, &sdf, &p, &a, sg_h, NULL), RMK_OK);
    x = sg_hash(sg_h, m.nv, x);
    sdf.phi = sg_phi_annulus;
    sdf.ctx = &g;
    sg_annulus_mesh(&fx_a, 4u, 64u, 0.5, 0.35, 1.0);
    if (sg_mesh(t, &a, &m, &fx_a) != RMK_OK) {
        return;
    }
    sg_fill(sg_h, m.nv, RMK_R(1.0));
    RMK_CHECK_INT(t, rmk_size_geometric(&m, &sdf, &p, &a, sg_h, NULL), RMK_OK);
    x = sg_hash(sg_h, m.nv, x);
    /* Compared across the host and the targets by make check. */
    rmk_test_bits("size_geom", x);
}

void suite_size_geom(rmk_test *t)
{
    RMK_TEST_RUN(t, test_stencil_laplacian_of_circle_is_its_curvature);
    RMK_TEST_RUN(t, test_disc_boundary_gets_R_over_n_per_radian);
    RMK_TEST_RUN(t, test_ellipse_curvature_at_the_axis_ends);
    RMK_TEST_RUN(t, test_square_limits_only_at_corners_and_centre);
    RMK_TEST_RUN(t, test_slanted_straight_edges_give_no_limit_from_rounding_noise);
    RMK_TEST_RUN(t, test_square_creases_of_90_degrees_are_not_thin);
    RMK_TEST_RUN(t, test_slab_thickness_over_n_layers);
    RMK_TEST_RUN(t, test_annulus_thin_side_refined_wide_side_not);
    RMK_TEST_RUN(t, test_h_never_increases);
    RMK_TEST_RUN(t, test_deleted_vertices_and_dead_triangles_are_skipped);
    RMK_TEST_RUN(t, test_scratch_is_the_documented_bytes_and_comes_back);
    RMK_TEST_RUN(t, test_bad_parameters_are_refused_and_name_the_field);
    RMK_TEST_RUN(t, test_bad_h_phi_and_mesh_are_refused_with_the_vertex);
    RMK_TEST_RUN(t, test_stencil_refuses_bad_input_and_vanishing_steps);
    RMK_TEST_RUN(t, test_results_are_bit_identical_to_the_host);
}
