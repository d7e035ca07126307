/* test_gradlimit.c - the gradient limiter: h <= h0, h0 kept where it obeys
 * the limit, idempotence, no leak through a slit, accuracy against the
 * brute-force formula bf_i = min_j h0_j + g |x_i - x_j| (and against the
 * continuous solution under refinement), refusals that change nothing,
 * exact scratch, determinism under renumbering. */
#include "fixtures.h"
#include "rmk_gradlimit.h"

/* Own jittered grids of the unit square, bigger than FX_MAX_V. */
#define GL_MAX_N 45u
#define GL_MAX_V ((GL_MAX_N + 1u) * (GL_MAX_N + 1u))
#define GL_MAX_T (2u * GL_MAX_N * GL_MAX_N)

static rmk_real gl_xy[2u * GL_MAX_V];
static rmk_index gl_tri[3u * GL_MAX_T];
static rmk_real gl_h0[GL_MAX_V + 1u];
static rmk_real gl_h[GL_MAX_V + 1u];
static rmk_real gl_h2[GL_MAX_V + 1u];
static double gl_ref[GL_MAX_V];

/* (n+1)^2 vertices on [0,1]^2, 2 n^2 triangles with alternating diagonals;
 * interior vertices moved by up to 0.25 / n (no triangle turns over). */
static void gl_grid(unsigned n, uint32_t seed, size_t *nv, size_t *nt)
{
    rmk_rng rng;
    unsigned i;
    unsigned j;
    size_t t = 0u;
    rmk_rng_seed(&rng, seed);
    for (j = 0u; j <= n; j++) {
        for (i = 0u; i <= n; i++) {
            size_t v = (size_t)j * (n + 1u) + i;
            double x = (double)i;
            double y = (double)j;
            if (i > 0u && i < n && j > 0u && j < n) {
                x += (rmk_rng_unit(&rng) * 2.0 - 1.0) * 0.25;
                y += (rmk_rng_unit(&rng) * 2.0 - 1.0) * 0.25;
            }
            gl_xy[2u * v] = (rmk_real)(x / (double)n);
            gl_xy[2u * v + 1u] = (rmk_real)(y / (double)n);
        }
    }
    for (j = 0u; j < n; j++) {
        for (i = 0u; i < n; i++) {
            rmk_index a = (rmk_index)(j * (n + 1u) + i);
            rmk_index b = (rmk_index)(a + 1u);
            rmk_index c = (rmk_index)(a + n + 1u);
            rmk_index d = (rmk_index)(c + 1u);
            if (((i + j) & 1u) == 0u) {
                gl_tri[3u * t] = a; gl_tri[3u * t + 1u] = b; gl_tri[3u * t + 2u] = d; t++;
                gl_tri[3u * t] = a; gl_tri[3u * t + 1u] = d; gl_tri[3u * t + 2u] = c; t++;
            } else {
                gl_tri[3u * t] = a; gl_tri[3u * t + 1u] = b; gl_tri[3u * t + 2u] = c; t++;
                gl_tri[3u * t] = b; gl_tri[3u * t + 1u] = d; gl_tri[3u * t + 2u] = c; t++;
            }
        }
    }
    *nv = (size_t)(n + 1u) * (n + 1u);
    *nt = t;
}

/* Arena on the shared buffer, a mesh with one spare slot of each kind, the
 * grid imported. */
static int gl_mesh(rmk_arena *a, rmk_mesh2 *m, unsigned n, uint32_t seed)
{
    size_t nv;
    size_t nt;
    int st;
    gl_grid(n, seed, &nv, &nt);
    st = rmk_arena_init(a, fx_arena_buffer(), FX_ARENA_BYTES);
    if (st == RMK_OK) {
        st = rmk_mesh2_init(m, a, nv + 1u, nt + 1u);
    }
    if (st == RMK_OK) {
        st = rmk_mesh2_import(m, a, gl_xy, nv, gl_tri, nt, NULL);
    }
    return st;
}

static double gl_dist(const rmk_mesh2 *m, size_t i, size_t j)
{
    double dx = (double)m->xy[2u * i] - (double)m->xy[2u * j];
    double dy = (double)m->xy[2u * i + 1u] - (double)m->xy[2u * j + 1u];
    return rmk_sqrtd(dx * dx + dy * dy);
}

/* bf_i = min_j h0_j + g |x_i - x_j|, by brute force (O(nv^2)). */
static void gl_brute_force(const rmk_mesh2 *m, const rmk_real *h0, double g, double *bf)
{
    size_t i;
    size_t j;
    for (i = 0u; i < m->nv; i++) {
        double b = (double)h0[i];
        for (j = 0u; j < m->nv; j++) {
            double c = (double)h0[j] + g * gl_dist(m, i, j);
            if (c < b) {
                b = c;
            }
        }
        bf[i] = b;
    }
}

typedef struct gl_dev {
    double max_above; /* max (h - ref) / ref */
    double max_below; /* max (ref - h) / ref */
    double mean_abs;  /* mean |h - ref| / ref */
} gl_dev;

static gl_dev gl_deviation(const rmk_real *h, const double *ref, size_t nv)
{
    gl_dev d;
    size_t i;
    double sum = 0.0;
    d.max_above = 0.0;
    d.max_below = 0.0;
    for (i = 0u; i < nv; i++) {
        double r = ((double)h[i] - ref[i]) / ref[i];
        if (r > d.max_above) {
            d.max_above = r;
        }
        if (-r > d.max_below) {
            d.max_below = -r;
        }
        sum += r < 0.0 ? -r : r;
    }
    d.mean_abs = sum / (double)nv;
    return d;
}

static void gl_print_dev(const char *what, unsigned nv, gl_dev d)
{
    rmk_test_puts("    ");
    rmk_test_puts(what);
    rmk_test_puts(" nv=");
    rmk_test_putu(nv);
    rmk_test_puts(" above bf max ");
    rmk_test_putd(100.0 * d.max_above, 4);
    rmk_test_puts("% mean |dev| ");
    rmk_test_putd(100.0 * d.mean_abs, 4);
    rmk_test_puts("% below max ");
    rmk_test_putd(100.0 * d.max_below, 4);
    rmk_test_puts("%\n");
}

static int gl_run(const rmk_mesh2 *m, rmk_arena *a, rmk_gradlimit_method method, rmk_real g,
                  const rmk_real *h0, rmk_real *h, rmk_gradlimit_report *r)
{
    rmk_gradlimit_options o;
    (void)rmk_gradlimit_defaults(&o, g);
    o.method = method;
    return rmk_gradlimit_run(m, a, &o, h0, h, r);
}

/* The steep case: h0 = 0.002 in a disk of radius 0.15 around c, rising
 * linearly to 0.2 across a band of width 0.02 (slope ~10 >> g). */
#define GL_CX 0.43
#define GL_CY 0.52
#define GL_R0 0.15
#define GL_W 0.02
#define GL_HF 0.002
#define GL_HC 0.2

static double gl_radius(double x, double y)
{
    double dx = x - GL_CX;
    double dy = y - GL_CY;
    return rmk_sqrtd(dx * dx + dy * dy);
}

static void gl_band_h0(const rmk_mesh2 *m, rmk_real *h0)
{
    size_t v;
    for (v = 0u; v < m->nv; v++) {
        double f = (gl_radius((double)m->xy[2u * v], (double)m->xy[2u * v + 1u]) - GL_R0) / GL_W;
        f = f < 0.0 ? 0.0 : (f > 1.0 ? 1.0 : f);
        h0[v] = (rmk_real)(GL_HF + (GL_HC - GL_HF) * f);
    }
}

/* The continuous solution for gl_band_h0: min(h0, h_f + g (r - r0)+). */
static void gl_band_exact(const rmk_mesh2 *m, double g, double *ex)
{
    size_t v;
    for (v = 0u; v < m->nv; v++) {
        double x = (double)m->xy[2u * v];
        double y = (double)m->xy[2u * v + 1u];
        double r = gl_radius(x, y) - GL_R0;
        double f = r / GL_W;
        double h0 = GL_HF + (GL_HC - GL_HF) * (f < 0.0 ? 0.0 : (f > 1.0 ? 1.0 : f));
        double c = GL_HF + g * (r > 0.0 ? r : 0.0);
        ex[v] = c < h0 ? c : h0;
    }
}

static void test_gradlimit_never_exceeds_h0(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_rng rng;
    int method;
    size_t v;
    if (!RMK_CHECK_INT(t, gl_mesh(&a, &m, t->quick ? 12u : 30u, 5u), RMK_OK)) {
        return;
    }
    rmk_rng_seed(&rng, 77u);
    for (v = 0u; v < m.nv; v++) { /* wild random sizes over 4 decades */
        double u = rmk_rng_unit(&rng);
        gl_h0[v] = (rmk_real)(1e-4 + u * u * u * u * 1.0);
    }
    for (method = 0; method < 3; method++) {
        size_t bad = 0u;
        rmk_gradlimit_report r;
        RMK_CHECK_INT(t, gl_run(&m, &a, (rmk_gradlimit_method)method, RMK_R(0.25), gl_h0, gl_h, &r),
                      RMK_OK);
        for (v = 0u; v < m.nv; v++) {
            bad += (gl_h[v] <= gl_h0[v] && gl_h[v] > RMK_R(0.0)) ? 0u : 1u;
        }
        RMK_CHECK_INT(t, bad, 0);
        RMK_CHECK(t, r.lowered > m.nv / 2u); /* the case is not trivial */
        RMK_CHECK(t, r.pops <= (size_t)m.nv + r.reopened);
    }
}

/* A field whose P1 gradient is below g on every triangle comes back bit
 * for bit: a linear one (slope 0.5 g) and a bowl (|grad| < 0.4 g). */
static void test_gradlimit_keeps_h0_that_obeys_the_limit(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    int round;
    const rmk_real g = RMK_R(0.3);
    if (!RMK_CHECK_INT(t, gl_mesh(&a, &m, t->quick ? 12u : 30u, 6u), RMK_OK)) {
        return;
    }
    for (round = 0; round < 2; round++) {
        int method;
        size_t v;
        for (v = 0u; v < m.nv; v++) {
            double x = (double)m.xy[2u * v];
            double y = (double)m.xy[2u * v + 1u];
            if (round == 0) {
                gl_h0[v] = (rmk_real)(0.05 + 0.15 * (0.6 * x + 0.8 * y)); /* slope 0.15 */
            } else { /* 0.05 + 0.06 |x - c|^2: |grad| <= 0.12 * 1.42 < 0.8 g */
                gl_h0[v] = (rmk_real)(0.05 + 0.06 * ((x - 0.3) * (x - 0.3) + (y - 0.6) * (y - 0.6)));
            }
        }
        for (method = 0; method < 3; method++) {
            rmk_gradlimit_report r;
            size_t differ = 0u;
            RMK_CHECK_INT(t, gl_run(&m, &a, (rmk_gradlimit_method)method, g, gl_h0, gl_h, &r), RMK_OK);
            for (v = 0u; v < m.nv; v++) {
                differ += gl_h[v] == gl_h0[v] ? 0u : 1u;
            }
            RMK_CHECK_INT(t, differ, 0);
            RMK_CHECK_INT(t, r.lowered, 0);
            RMK_CHECK_INT(t, r.pops, m.nv); /* one pop per vertex */
        }
    }
}

/* Limiting the limited field changes nothing (bit for bit) on the steep
 * case, and in place (h_out == h0) gives the same as out of place. */
static void test_gradlimit_is_idempotent(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    size_t v;
    size_t differ = 0u;
    size_t differ_inplace = 0u;
    const rmk_real g = RMK_R(0.3);
    if (!RMK_CHECK_INT(t, gl_mesh(&a, &m, t->quick ? 20u : 45u, 7u), RMK_OK)) {
        return;
    }
    gl_band_h0(&m, gl_h0);
    RMK_CHECK_INT(t, rmk_gradlimit(&m, &a, g, gl_h0, gl_h, NULL), RMK_OK);
    RMK_CHECK_INT(t, rmk_gradlimit(&m, &a, g, gl_h, gl_h2, NULL), RMK_OK);
    for (v = 0u; v < m.nv; v++) {
        differ += gl_h2[v] == gl_h[v] ? 0u : 1u;
    }
    RMK_CHECK_INT(t, differ, 0);
    RMK_CHECK_INT(t, rmk_gradlimit(&m, &a, g, gl_h0, gl_h0, NULL), RMK_OK); /* in place */
    for (v = 0u; v < m.nv; v++) {
        differ_inplace += gl_h0[v] == gl_h[v] ? 0u : 1u;
    }
    RMK_CHECK_INT(t, differ_inplace, 0);
}

/* The steep band: rmk's method is at most 1% above bf anywhere, 0.1% mean
 * absolute deviation, never above h0; the classic methods are far worse
 * (printed for docs/gradlimit.md). */
static void test_gradlimit_matches_brute_force_on_steep_band(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    int method;
    const rmk_real g = RMK_R(0.3);
    static const char *const names[3] = { "cone    ", "triangle", "edge    " };
    if (!RMK_CHECK_INT(t, gl_mesh(&a, &m, t->quick ? 20u : 45u, 8u), RMK_OK)) {
        return;
    }
    gl_band_h0(&m, gl_h0);
    gl_brute_force(&m, gl_h0, (double)g, gl_ref);
    for (method = 0; method < 3; method++) {
        gl_dev d;
        size_t v;
        size_t above_h0 = 0u;
        RMK_CHECK_INT(t, gl_run(&m, &a, (rmk_gradlimit_method)method, g, gl_h0, gl_h, NULL), RMK_OK);
        for (v = 0u; v < m.nv; v++) {
            above_h0 += gl_h[v] > gl_h0[v] ? 1u : 0u;
        }
        RMK_CHECK_INT(t, above_h0, 0);
        d = gl_deviation(gl_h, gl_ref, m.nv);
        gl_print_dev(names[method], (unsigned)m.nv, d);
        if (method == RMK_GRADLIMIT_CONE) {
            RMK_CHECK(t, d.max_above <= 0.01);
            RMK_CHECK(t, d.mean_abs <= 0.001);
        } else {
            RMK_CHECK(t, d.max_above > 0.05); /* the comparison shows a difference */
        }
    }
}

/* One fine vertex: the result is the cone from it, within 0.1%. */
static void test_gradlimit_point_source_within_a_tenth_of_a_percent(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    size_t v;
    size_t src = 0u;
    double best = 1e30;
    gl_dev d;
    const rmk_real g = RMK_R(0.3);
    if (!RMK_CHECK_INT(t, gl_mesh(&a, &m, t->quick ? 20u : 45u, 9u), RMK_OK)) {
        return;
    }
    for (v = 0u; v < m.nv; v++) {
        double dx = (double)m.xy[2u * v] - 0.37;
        double dy = (double)m.xy[2u * v + 1u] - 0.61;
        gl_h0[v] = RMK_R(0.5);
        if (dx * dx + dy * dy < best) {
            best = dx * dx + dy * dy;
            src = v;
        }
    }
    gl_h0[src] = RMK_R(0.002);
    for (v = 0u; v < m.nv; v++) {
        gl_ref[v] = 0.002 + (double)g * gl_dist(&m, v, src);
        gl_ref[v] = gl_ref[v] < 0.5 ? gl_ref[v] : 0.5;
    }
    RMK_CHECK_INT(t, rmk_gradlimit(&m, &a, g, gl_h0, gl_h, NULL), RMK_OK);
    d = gl_deviation(gl_h, gl_ref, m.nv);
    gl_print_dev("point   ", (unsigned)m.nv, d);
    RMK_CHECK(t, d.max_above <= 0.001);
    RMK_CHECK(t, d.max_below <= 0.001);
}

/* Against the continuous solution of the steep band the error falls as
 * the mesh is refined (the vertices come closer to the true front), and
 * rmk's method stays within the bf tolerances at every level. */
static void test_gradlimit_error_shrinks_under_refinement(rmk_test *t)
{
    static const unsigned full[3] = { 15u, 30u, 45u };
    static const unsigned quick[3] = { 8u, 14u, 20u };
    const unsigned *levels = t->quick ? quick : full;
    const rmk_real g = RMK_R(0.3);
    double prev = 1e30;
    unsigned k;
    for (k = 0u; k < 3u; k++) {
        rmk_arena a;
        rmk_mesh2 m;
        gl_dev d;
        gl_dev e;
        if (!RMK_CHECK_INT(t, gl_mesh(&a, &m, levels[k], 10u + k), RMK_OK)) {
            return;
        }
        gl_band_h0(&m, gl_h0);
        RMK_CHECK_INT(t, rmk_gradlimit(&m, &a, g, gl_h0, gl_h, NULL), RMK_OK);
        gl_brute_force(&m, gl_h0, (double)g, gl_ref);
        d = gl_deviation(gl_h, gl_ref, m.nv);
        RMK_CHECK(t, d.max_above <= 0.01);
        RMK_CHECK(t, d.mean_abs <= 0.001);
        gl_band_exact(&m, (double)g, gl_ref);
        e = gl_deviation(gl_h, gl_ref, m.nv);
        rmk_test_puts("    refinement nv=");
        rmk_test_putu(m.nv);
        rmk_test_puts(" mean |h - exact| / exact ");
        rmk_test_putd(100.0 * e.mean_abs, 3);
        rmk_test_puts("%\n");
        RMK_CHECK(t, e.mean_abs < prev);
        prev = e.mean_abs;
    }
}

/* ------------------------------------------------------------ the slit */

/* [0,2] x [0,1] with a slit on x = 1 from the tip (1, 0.4) up to the top:
 * an nx by ny grid whose column x = 1 is doubled above the tip; the right
 * cells use the copies. Returns the index of the tip vertex. */
#define SL_NX 40u
#define SL_NY 20u
#define SL_TIP_ROW 8u

static size_t sl_build(fx_arrays *a, rmk_index *copy)
{
    unsigned i;
    unsigned j;
    size_t t = 0u;
    size_t nv = (size_t)(SL_NX + 1u) * (SL_NY + 1u);
    const unsigned mid = SL_NX / 2u;
    for (j = 0u; j <= SL_NY; j++) {
        for (i = 0u; i <= SL_NX; i++) {
            size_t v = (size_t)j * (SL_NX + 1u) + i;
            a->xy[2u * v] = (rmk_real)((double)i * 2.0 / (double)SL_NX);
            a->xy[2u * v + 1u] = (rmk_real)((double)j / (double)SL_NY);
        }
    }
    for (j = 0u; j <= SL_NY; j++) {
        copy[j] = (rmk_index)((size_t)j * (SL_NX + 1u) + mid);
        if (j > SL_TIP_ROW) {
            copy[j] = (rmk_index)nv;
            a->xy[2u * nv] = a->xy[2u * ((size_t)j * (SL_NX + 1u) + mid)];
            a->xy[2u * nv + 1u] = a->xy[2u * ((size_t)j * (SL_NX + 1u) + mid) + 1u];
            nv++;
        }
    }
    for (j = 0u; j < SL_NY; j++) {
        for (i = 0u; i < SL_NX; i++) {
            rmk_index v00 = (rmk_index)(j * (SL_NX + 1u) + i);
            rmk_index v10 = (rmk_index)(v00 + 1u);
            rmk_index v01 = (rmk_index)(v00 + SL_NX + 1u);
            rmk_index v11 = (rmk_index)(v01 + 1u);
            if (i == mid) { /* right of the slit: its left corners are the copies */
                v00 = copy[j];
                v01 = copy[j + 1u];
            }
            if (((i + j) & 1u) == 0u) {
                a->tri[3u * t] = v00; a->tri[3u * t + 1u] = v10; a->tri[3u * t + 2u] = v11; t++;
                a->tri[3u * t] = v00; a->tri[3u * t + 1u] = v11; a->tri[3u * t + 2u] = v01; t++;
            } else {
                a->tri[3u * t] = v00; a->tri[3u * t + 1u] = v10; a->tri[3u * t + 2u] = v01; t++;
                a->tri[3u * t] = v10; a->tri[3u * t + 1u] = v11; a->tri[3u * t + 2u] = v01; t++;
            }
        }
    }
    a->nv = nv;
    a->nt = t;
    return (size_t)SL_TIP_ROW * (SL_NX + 1u) + mid;
}

/* The left face of the slit is fine (h_f); to reach the right face the
 * size must go around the tip: expected h = min(H, h_f + g |x - tip|) on
 * the right of the slit, min(H, h_f + g * (straight distance)) on the left.
 * A leak would give h_f + g (x - 1) on the right. Tolerance 0.5%. */
static void test_gradlimit_slit_does_not_leak(rmk_test *t)
{
    static rmk_index copy[SL_NY + 1u];
    rmk_arena a;
    rmk_mesh2 m;
    size_t tip;
    size_t v;
    size_t w;
    size_t far_right = 0u;
    double worst = 0.0;
    double worst_right = 0.0;
    const double g = 0.3;
    const double hf = 0.002;
    const double hc = 0.3;
    const unsigned mid = SL_NX / 2u;
    tip = sl_build(&fx_a, copy);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&a, &m, &fx_a, fx_a.nv, fx_a.nt), RMK_OK)) {
        return;
    }
    RMK_CHECK_INT(t, rmk_mesh2_check(&m, NULL), RMK_OK);
    for (v = 0u; v < m.nv; v++) {
        gl_h0[v] = (rmk_real)hc;
    }
    for (w = SL_TIP_ROW; w <= SL_NY; w++) { /* the left face, tip included */
        gl_h0[(size_t)w * (SL_NX + 1u) + mid] = (rmk_real)hf;
    }
    RMK_CHECK_INT(t, rmk_gradlimit(&m, &a, (rmk_real)g, gl_h0, gl_h, NULL), RMK_OK);
    for (v = 0u; v < m.nv; v++) {
        double x = (double)m.xy[2u * v];
        double y = (double)m.xy[2u * v + 1u];
        bool right = x > 1.0 || v >= (size_t)(SL_NX + 1u) * (SL_NY + 1u);
        double d;
        double e;
        double r;
        if (right) {
            d = gl_dist(&m, v, tip); /* around the tip */
        } else {
            d = 1e30;
            for (w = SL_TIP_ROW; w <= SL_NY; w++) {
                double dw = gl_dist(&m, v, (size_t)w * (SL_NX + 1u) + mid);
                d = dw < d ? dw : d;
            }
        }
        e = hf + g * d;
        e = e < hc ? e : hc;
        r = ((double)gl_h[v] - e) / e;
        r = r < 0.0 ? -r : r;
        worst = r > worst ? r : worst;
        if (right && y >= 0.6 && x <= 1.3) { /* near the right face, above the tip */
            double leak = hf + g * (x - 1.0);
            far_right++;
            worst_right = r > worst_right ? r : worst_right;
            /* Nearer the geodesic value than the leaked one. */
            RMK_CHECK(t, (double)gl_h[v] - leak > 0.5 * (e - leak));
        }
    }
    rmk_test_puts("    slit: max |h - geodesic| / geodesic ");
    rmk_test_putd(100.0 * worst, 4);
    rmk_test_puts("% (right face ");
    rmk_test_putd(100.0 * worst_right, 4);
    rmk_test_puts("%)\n");
    RMK_CHECK(t, far_right > 20u);
    RMK_CHECK(t, worst <= 0.005);
}

/* ------------------------------------------------------------ fans */

/* Point k of n (k <= n) on the arc of radius r around (cx, cy) from angle
 * 0 to 2 atan(tmax), by the rational parametrisation of the circle (no
 * trigonometry, the same on every target): t = -t0 + (tmax + t0) k / n. */
static void gl_arc_point(fx_arrays *a, size_t v, double cx, double cy, double r, double t0, double tmax,
                         unsigned k, unsigned n)
{
    double t = -t0 + (tmax + t0) * (double)k / (double)n;
    a->xy[2u * v] = (rmk_real)(cx + r * (1.0 - t * t) / (1.0 + t * t));
    a->xy[2u * v + 1u] = (rmk_real)(cy + r * 2.0 * t / (1.0 + t * t));
}

/* A wheel: vertex 0 in the middle of a convex polygon of d rim vertices,
 * triangles (0, r_k, r_{k+1}): vertex 0 has a closed fan of degree d, each
 * rim vertex an open one of 2 triangles. Or (half) a half wheel: vertex 0
 * a corner of the polygon, d triangles, an open fan of d + 1 neighbours. */
static void gl_wheel(fx_arrays *a, unsigned d, bool half)
{
    unsigned k;
    size_t t = 0u;
    unsigned rim = half ? d + 1u : d;
    a->xy[0] = RMK_R(0.5);
    a->xy[1] = (rmk_real)(half ? 0.1 : 0.5);
    for (k = 0u; k < rim; k++) {
        if (half) { /* angles 0 .. 2 atan(4) = 152 deg */
            gl_arc_point(a, 1u + k, 0.5, 0.1, 0.4, 0.0, 4.0, k, d);
        } else { /* angles -136 .. 136 deg: the largest gap is below 180 */
            gl_arc_point(a, 1u + k, 0.5, 0.5, 0.4, 2.5, 2.5, k, d);
        }
    }
    for (k = 0u; k < d; k++) {
        a->tri[3u * t] = 0u;
        a->tri[3u * t + 1u] = (rmk_index)(1u + k);
        a->tri[3u * t + 2u] = (rmk_index)(1u + (k + 1u) % rim);
        t++;
    }
    a->nv = 1u + rim;
    a->nt = t;
}

/* The edge-graph distance field min_j h0_j + g (shortest path i..j along
 * edges), by sweeps to convergence (at most nv of them). */
static void gl_edge_distance(const rmk_mesh2 *m, const rmk_real *h0, double g, double *d)
{
    size_t v;
    size_t sweep;
    bool changed = true;
    for (v = 0u; v < m->nv; v++) {
        d[v] = (double)h0[v];
    }
    for (sweep = 0u; sweep < m->nv && changed; sweep++) {
        size_t e;
        changed = false;
        for (e = 0u; e < 3u * (size_t)m->nt; e++) {
            size_t a = m->tri[e];
            size_t b = m->tri[rmk_edge_next((rmk_index)e)];
            double l = g * gl_dist(m, a, b);
            if (d[a] + l < d[b]) { /* both ways: a boundary edge has one half-edge */
                d[b] = d[a] + l;
                changed = true;
            } else if (d[b] + l < d[a]) {
                d[a] = d[b] + l;
                changed = true;
            } else {
                /* the edge obeys the limit */
            }
        }
    }
}

/* Fans of every size, closed (an interior vertex of degree 3 .. 30) and
 * open (a corner with 1 .. 20 triangles), with the fine size at the
 * centre or on the rim: the limited field is the brute-force one (the
 * polygons are convex), and the edge-only method gives the edge-graph
 * distance, which it would miss if a neighbour of some fan were not
 * relaxed from it. */
static void test_gradlimit_fans_of_any_degree(rmk_test *t)
{
    static const unsigned closed[8] = { 3u, 4u, 5u, 7u, 8u, 9u, 13u, 30u };
    static const unsigned open[7] = { 1u, 2u, 3u, 4u, 6u, 9u, 20u };
    const rmk_real g = RMK_R(0.3);
    double worst_above = 0.0;
    double worst_below = 0.0;
    double worst_edge = 0.0;
    unsigned c;
    for (c = 0u; c < 15u; c++) {
        bool half = c >= 8u;
        unsigned d = half ? open[c - 8u] : closed[c];
        unsigned at;
        gl_wheel(&fx_a, d, half);
        for (at = 0u; at < 3u; at++) { /* the fine size at the centre, the first and a middle rim vertex */
            rmk_arena a;
            rmk_mesh2 m;
            rmk_gradlimit_report r;
            size_t v;
            size_t src = at == 0u ? 0u : (at == 1u ? 1u : 1u + (fx_a.nv - 1u) / 2u);
            gl_dev dv;
            if (!RMK_CHECK_INT(t, fx_mesh_from(&a, &m, &fx_a, fx_a.nv, fx_a.nt), RMK_OK)) {
                return;
            }
            for (v = 0u; v < m.nv; v++) {
                gl_h0[v] = RMK_R(0.5);
            }
            gl_h0[src] = RMK_R(0.002);
            gl_brute_force(&m, gl_h0, (double)g, gl_ref);
            RMK_CHECK_INT(t, rmk_gradlimit(&m, &a, g, gl_h0, gl_h, &r), RMK_OK);
            RMK_CHECK(t, r.pops >= m.nv && r.pops <= (size_t)m.nv + r.reopened);
            dv = gl_deviation(gl_h, gl_ref, m.nv);
            worst_above = dv.max_above > worst_above ? dv.max_above : worst_above;
            worst_below = dv.max_below > worst_below ? dv.max_below : worst_below;
            gl_edge_distance(&m, gl_h0, (double)g, gl_ref);
            RMK_CHECK_INT(t, gl_run(&m, &a, RMK_GRADLIMIT_EDGE, g, gl_h0, gl_h, &r), RMK_OK);
            dv = gl_deviation(gl_h, gl_ref, m.nv);
            worst_edge = dv.max_above > worst_edge ? dv.max_above : worst_edge;
            worst_edge = dv.max_below > worst_edge ? dv.max_below : worst_edge;
        }
    }
    rmk_test_puts("    fans: above bf max ");
    rmk_test_putd(100.0 * worst_above, 4);
    rmk_test_puts("% below max ");
    rmk_test_putd(100.0 * worst_below, 4);
    rmk_test_puts("%; edge method against the edge-graph distance ");
    rmk_test_putd(100.0 * worst_edge, 4);
    rmk_test_puts("%\n");
    RMK_CHECK(t, worst_above <= 0.001);
    RMK_CHECK(t, worst_below <= 1e-5);
    RMK_CHECK(t, worst_edge <= 1e-5);
}

/* ------------------------------------------------------------ contracts */

static uint32_t gl_hash(const rmk_real *h, size_t n)
{
    const unsigned char *b = (const unsigned char *)h;
    uint32_t x = 2166136261u;
    size_t i;
    for (i = 0u; i < n * sizeof(rmk_real); i++) {
        x ^= b[i];
        x *= 16777619u;
    }
    return x;
}

static void test_gradlimit_refusals_leave_outputs_untouched(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_gradlimit_options o;
    rmk_gradlimit_report r;
    rmk_real zero = RMK_R(0.0);
    rmk_real nan_v;
    rmk_real inf_v;
    uint32_t mesh_before;
    uint32_t out_before;
    size_t used;
    size_t v;
    if (!RMK_CHECK_INT(t, gl_mesh(&a, &m, 10u, 11u), RMK_OK)) {
        return;
    }
    nan_v = zero / zero;
    inf_v = RMK_R(1.0) / zero;
    gl_band_h0(&m, gl_h0);
    for (v = 0u; v < m.nv; v++) {
        gl_h[v] = RMK_R(-7.0); /* a marker the refusals must leave */
    }
    mesh_before = fx_mesh_hash(&m);
    out_before = gl_hash(gl_h, m.nv);
    used = rmk_arena_used(&a);
    RMK_CHECK_INT(t, rmk_gradlimit(NULL, &a, RMK_R(0.3), gl_h0, gl_h, &r), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_gradlimit(&m, NULL, RMK_R(0.3), gl_h0, gl_h, &r), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_gradlimit(&m, &a, RMK_R(0.3), NULL, gl_h, &r), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_gradlimit(&m, &a, RMK_R(0.3), gl_h0, NULL, &r), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_gradlimit_run(&m, &a, NULL, gl_h0, gl_h, &r), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_gradlimit_defaults(NULL, RMK_R(0.3)), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_gradlimit(&m, &a, RMK_R(0.0), gl_h0, gl_h, &r), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_gradlimit(&m, &a, RMK_R(-0.3), gl_h0, gl_h, &r), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_gradlimit(&m, &a, nan_v, gl_h0, gl_h, &r), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_gradlimit(&m, &a, inf_v, gl_h0, gl_h, &r), RMK_E_ARG);
    (void)rmk_gradlimit_defaults(&o, RMK_R(0.3));
    o.method = (rmk_gradlimit_method)7;
    RMK_CHECK_INT(t, rmk_gradlimit_run(&m, &a, &o, gl_h0, gl_h, &r), RMK_E_ARG);
    (void)rmk_gradlimit_defaults(&o, RMK_R(0.3));
    o.reopen_tol = RMK_R(-1.0);
    RMK_CHECK_INT(t, rmk_gradlimit_run(&m, &a, &o, gl_h0, gl_h, &r), RMK_E_ARG);
    o.reopen_tol = nan_v;
    RMK_CHECK_INT(t, rmk_gradlimit_run(&m, &a, &o, gl_h0, gl_h, &r), RMK_E_ARG);
    /* Bad sizes name their vertex. */
    {
        static const size_t at[4] = { 0u, 17u, 60u, 120u };
        rmk_real bad[4];
        static const int want[4] = { RMK_E_ARG, RMK_E_ARG, RMK_E_NONFINITE, RMK_E_NONFINITE };
        unsigned k;
        bad[0] = RMK_R(0.0);
        bad[1] = RMK_R(-0.01);
        bad[2] = nan_v;
        bad[3] = -inf_v;
        for (k = 0u; k < 4u; k++) {
            rmk_real keep = gl_h0[at[k]];
            gl_h0[at[k]] = bad[k];
            RMK_CHECK_INT(t, rmk_gradlimit(&m, &a, RMK_R(0.3), gl_h0, gl_h, &r), want[k]);
            RMK_CHECK_INT(t, r.index, at[k]);
            gl_h0[at[k]] = keep;
        }
    }
    /* Arena one allocation unit short. */
    {
        rmk_arena small;
        RMK_CHECK_INT(t, rmk_arena_init(&small, fx_arena_buffer() + rmk_arena_used(&a),
                                        RMK_GRADLIMIT_SCRATCH_BYTES(m.nv) - RMK_ARENA_ALIGN), RMK_OK);
        RMK_CHECK_INT(t, rmk_gradlimit(&m, &small, RMK_R(0.3), gl_h0, gl_h, &r), RMK_E_NOMEM);
        RMK_CHECK_INT(t, rmk_arena_used(&small), 0);
        RMK_CHECK_INT(t, rmk_arena_init(&small, fx_arena_buffer() + rmk_arena_used(&a),
                                        RMK_GRADLIMIT_SCRATCH_BYTES(m.nv)), RMK_OK);
        RMK_CHECK_INT(t, rmk_gradlimit(&m, &small, RMK_R(0.3), gl_h0, gl_h2, &r), RMK_OK);
        RMK_CHECK_INT(t, rmk_arena_used(&small), 0);
    }
    /* A budget too small for the work. */
    (void)rmk_gradlimit_defaults(&o, RMK_R(0.3));
    o.max_pops = m.nv / 2u;
    RMK_CHECK_INT(t, rmk_gradlimit_run(&m, &a, &o, gl_h0, gl_h, &r), RMK_E_BUDGET);
    RMK_CHECK_INT(t, r.pops, m.nv / 2u);
    o.max_pops = 2u * (size_t)m.nv;
    RMK_CHECK_INT(t, rmk_gradlimit_run(&m, &a, &o, gl_h0, gl_h2, &r), RMK_OK);
    /* A broken mesh is refused, not walked forever. */
    {
        rmk_index keep = m.vtri[5];
        m.vtri[5] = (rmk_index)(3u * m.nt + 3u);
        RMK_CHECK_INT(t, rmk_gradlimit(&m, &a, RMK_R(0.3), gl_h0, gl_h, &r), RMK_E_INVALID);
        m.vtri[5] = keep;
    }
    RMK_CHECK(t, gl_hash(gl_h, m.nv) == out_before);
    RMK_CHECK(t, fx_mesh_hash(&m) == mesh_before);
    RMK_CHECK_INT(t, rmk_arena_used(&a), used);
}

static void test_gradlimit_scratch_is_exact_and_returned(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    size_t before;
    if (!RMK_CHECK_INT(t, gl_mesh(&a, &m, 17u, 12u), RMK_OK)) {
        return;
    }
    gl_band_h0(&m, gl_h0);
    before = rmk_arena_used(&a);
    RMK_CHECK(t, rmk_arena_peak(&a) >= before);
    /* A fresh arena on the rest of the buffer, so its peak is this call's. */
    {
        rmk_arena s;
        RMK_CHECK_INT(t, rmk_arena_init(&s, fx_arena_buffer() + before, FX_ARENA_BYTES - before), RMK_OK);
        RMK_CHECK_INT(t, rmk_gradlimit(&m, &s, RMK_R(0.3), gl_h0, gl_h, NULL), RMK_OK);
        RMK_CHECK_INT(t, rmk_arena_peak(&s), RMK_GRADLIMIT_SCRATCH_BYTES(m.nv));
        RMK_CHECK_INT(t, rmk_arena_used(&s), 0);
    }
}

/* Deleted vertex slots are neither read nor written; dead triangle slots
 * are not walked. */
static void test_gradlimit_skips_deleted_vertices_and_dead_triangles(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_gradlimit_report r;
    rmk_real zero = RMK_R(0.0);
    size_t v;
    size_t differ = 0u;
    rmk_index dv;
    rmk_index dt;
    if (!RMK_CHECK_INT(t, gl_mesh(&a, &m, 12u, 13u), RMK_OK)) {
        return;
    }
    gl_band_h0(&m, gl_h0);
    RMK_CHECK_INT(t, rmk_gradlimit(&m, &a, RMK_R(0.3), gl_h0, gl_h2, NULL), RMK_OK);
    /* One free vertex slot and one free triangle slot at the end. */
    dv = m.nv;
    dt = m.nt;
    m.xy[2u * dv] = zero / zero;
    m.xy[2u * dv + 1u] = zero / zero;
    m.vflag[dv] = RMK_VF_DELETED;
    m.vtri[dv] = RMK_NONE;
    m.free_vertex = dv;
    m.nv++;
    m.tri[3u * dt] = RMK_NONE;
    m.tri[3u * dt + 1u] = RMK_NONE;
    m.tri[3u * dt + 2u] = RMK_NONE;
    m.adj[3u * dt] = RMK_NONE;
    m.free_triangle = dt;
    m.nt++;
    RMK_CHECK_INT(t, rmk_mesh2_check(&m, NULL), RMK_OK);
    gl_h0[dv] = zero / zero; /* would be refused if it were read */
    gl_h[dv] = RMK_R(-3.0);
    RMK_CHECK_INT(t, rmk_gradlimit(&m, &a, RMK_R(0.3), gl_h0, gl_h, &r), RMK_OK);
    RMK_CHECK(t, gl_h[dv] == RMK_R(-3.0));
    for (v = 0u; v < dv; v++) {
        differ += gl_h[v] == gl_h2[v] ? 0u : 1u;
    }
    RMK_CHECK_INT(t, differ, 0);
    RMK_CHECK_INT(t, r.pops, dv);
}

/* Without re-openings the solver still keeps h <= h0 and pops each vertex
 * once; with the default cap the pops stay within live + reopened. */
static void test_gradlimit_reopen_cap_bounds_the_work(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_gradlimit_options o;
    rmk_gradlimit_report r;
    int method;
    size_t v;
    if (!RMK_CHECK_INT(t, gl_mesh(&a, &m, t->quick ? 16u : 30u, 14u), RMK_OK)) {
        return;
    }
    gl_band_h0(&m, gl_h0);
    for (method = 0; method < 3; method++) {
        size_t bad = 0u;
        (void)rmk_gradlimit_defaults(&o, RMK_R(0.3));
        o.method = (rmk_gradlimit_method)method;
        o.max_reopen = 0u;
        RMK_CHECK_INT(t, rmk_gradlimit_run(&m, &a, &o, gl_h0, gl_h, &r), RMK_OK);
        RMK_CHECK_INT(t, r.pops, m.nv);
        RMK_CHECK_INT(t, r.reopened, 0);
        for (v = 0u; v < m.nv; v++) {
            bad += gl_h[v] <= gl_h0[v] ? 0u : 1u;
        }
        RMK_CHECK_INT(t, bad, 0);
        o.max_reopen = 3u;
        RMK_CHECK_INT(t, rmk_gradlimit_run(&m, &a, &o, gl_h0, gl_h, &r), RMK_OK);
        RMK_CHECK(t, r.reopened <= 3u);
        RMK_CHECK_INT(t, r.pops, m.nv + r.reopened);
    }
}

/* Renumbering the vertices (and reordering the triangles and their
 * corners) gives the same field, matched by position. */
static void test_gradlimit_same_field_under_renumbering(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_rng rng;
    size_t v;
    size_t w;
    size_t unmatched = 0u;
    double worst = 0.0;
    const unsigned nx = t->quick ? 14u : 30u;
    const unsigned ny = t->quick ? 12u : 26u;
    rmk_rng_seed(&rng, 99u);
    fx_grid(&fx_a, nx, ny);
    fx_jitter(&fx_a, nx, ny, &rng, 0.12);
    for (v = 0u; v < 2u * fx_a.nv; v++) {
        fx_a.xy[v] = (rmk_real)((double)fx_a.xy[v] / (double)nx);
    }
    fx_b.nv = fx_a.nv;
    fx_b.nt = fx_a.nt;
    for (v = 0u; v < 2u * fx_a.nv; v++) {
        fx_b.xy[v] = fx_a.xy[v];
    }
    for (v = 0u; v < 3u * fx_a.nt; v++) {
        fx_b.tri[v] = fx_a.tri[v];
    }
    fx_shuffle(&fx_b, &rng);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&a, &m, &fx_a, fx_a.nv, fx_a.nt), RMK_OK)) {
        return;
    }
    gl_band_h0(&m, gl_h0);
    RMK_CHECK_INT(t, rmk_gradlimit(&m, &a, RMK_R(0.3), gl_h0, gl_h2, NULL), RMK_OK);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&a, &m, &fx_b, fx_b.nv, fx_b.nt), RMK_OK)) {
        return;
    }
    gl_band_h0(&m, gl_h0);
    RMK_CHECK_INT(t, rmk_gradlimit(&m, &a, RMK_R(0.3), gl_h0, gl_h, NULL), RMK_OK);
    for (v = 0u; v < fx_b.nv; v++) {
        bool found = false;
        for (w = 0u; w < fx_a.nv && !found; w++) {
            if (fx_a.xy[2u * w] == fx_b.xy[2u * v] && fx_a.xy[2u * w + 1u] == fx_b.xy[2u * v + 1u]) {
                double d = ((double)gl_h[v] - (double)gl_h2[w]) / (double)gl_h2[w];
                d = d < 0.0 ? -d : d;
                worst = d > worst ? d : worst;
                found = true;
            }
        }
        unmatched += found ? 0u : 1u;
    }
    RMK_CHECK_INT(t, unmatched, 0);
    RMK_CHECK(t, worst == 0.0);
}

void suite_gradlimit(rmk_test *t)
{
    RMK_TEST_RUN(t, test_gradlimit_never_exceeds_h0);
    RMK_TEST_RUN(t, test_gradlimit_keeps_h0_that_obeys_the_limit);
    RMK_TEST_RUN(t, test_gradlimit_is_idempotent);
    RMK_TEST_RUN(t, test_gradlimit_matches_brute_force_on_steep_band);
    RMK_TEST_RUN(t, test_gradlimit_point_source_within_a_tenth_of_a_percent);
    RMK_TEST_RUN(t, test_gradlimit_error_shrinks_under_refinement);
    RMK_TEST_RUN(t, test_gradlimit_slit_does_not_leak);
    RMK_TEST_RUN(t, test_gradlimit_fans_of_any_degree);
    RMK_TEST_RUN(t, test_gradlimit_refusals_leave_outputs_untouched);
    RMK_TEST_RUN(t, test_gradlimit_scratch_is_exact_and_returned);
    RMK_TEST_RUN(t, test_gradlimit_skips_deleted_vertices_and_dead_triangles);
    RMK_TEST_RUN(t, test_gradlimit_reopen_cap_bounds_the_work);
    RMK_TEST_RUN(t, test_gradlimit_same_field_under_renumbering);
}
