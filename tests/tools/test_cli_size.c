/*
 * test_cli_size.c - `rmk gradlimit` end to end: files in, files out,
 * compared with the brute-force limit computed here.
 */
#include "rmk_cli.h"
#include "meshio.h"
#include "tt_util.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef tt_run runv;
#define cliv tt_cli

#define N 24 /* cells per side of the test mesh */

/* A jittered (N+1)^2 grid of the unit square, h0 = 0.2 but 0.004 at one
 * vertex near the middle: a point source, where the limit is a cone. */
static int write_point_source(const char *path, double zero_at_node)
{
    meshio_mesh m;
    meshio_error e;
    meshio_field *f;
    size_t i, j, t = 0;
    unsigned seed = 12345u;
    int rc;
    meshio_init(&m);
    m.nv = (N + 1) * (N + 1);
    m.nt = 2 * N * N;
    m.xy = malloc(2 * m.nv * sizeof *m.xy);
    m.tri = malloc(3 * m.nt * sizeof *m.tri);
    if (m.xy == NULL || m.tri == NULL) return -1;
    for (j = 0; j <= N; j++)
        for (i = 0; i <= N; i++) {
            size_t v = j * (N + 1) + i;
            double dx = 0.0, dy = 0.0;
            if (i > 0 && i < N && j > 0 && j < N) {
                seed = seed * 1103515245u + 12345u;
                dx = ((double)((seed >> 8) & 1023u) / 1023.0 - 0.5) * 0.25;
                seed = seed * 1103515245u + 12345u;
                dy = ((double)((seed >> 8) & 1023u) / 1023.0 - 0.5) * 0.25;
            }
            m.xy[2 * v] = ((double)i + dx) / N;
            m.xy[2 * v + 1] = ((double)j + dy) / N;
        }
    for (j = 0; j < N; j++)
        for (i = 0; i < N; i++) {
            uint32_t a = (uint32_t)(j * (N + 1) + i), b = a + 1, c = a + N + 1, d = c + 1;
            m.tri[3 * t] = a; m.tri[3 * t + 1] = b; m.tri[3 * t + 2] = d; t++;
            m.tri[3 * t] = a; m.tri[3 * t + 1] = d; m.tri[3 * t + 2] = c; t++;
        }
    f = meshio_add_field(&m, "h0", 1, NULL);
    if (f == NULL) return -1;
    for (i = 0; i < m.nv; i++) f->values[i] = 0.2;
    f->values[(N / 2) * (N + 1) + N / 2 - 3] = 0.004;
    if (zero_at_node >= 0.0) f->values[(size_t)zero_at_node] = 0.0;
    rc = meshio_write(path, &m, &e);
    meshio_free(&m);
    return rc;
}

static double field_at(const meshio_mesh *m, const char *name, size_t v)
{
    const meshio_field *f = meshio_find_field(m, name);
    return f != NULL ? f->values[v] : NAN;
}

static void test_gradlimit_limits_a_point_source_like_brute_force(rmk_test *t)
{
    const char *in = tt_tmp("gl_point.msh");
    const char *out = tt_tmp("gl_point_out.msh");
    const char *args[] = { "gradlimit", in, "-g", "0.3", "-o", out, NULL };
    meshio_mesh m;
    meshio_error e;
    runv *r;
    size_t i, j, above_h0 = 0;
    double worst = 0.0, g = 0.3;
    if (!RMK_CHECK_INT(t, write_point_source(in, -1.0), 0)) return;
    r = cliv(args);
    RMK_CHECK_INT(t, r->rc, 0);
    RMK_CHECK(t, strstr(r->out, "\"command\":\"gradlimit\"") != NULL);
    meshio_init(&m);
    if (!RMK_CHECK_INT(t, meshio_read(out, &m, &e), 0)) return;
    RMK_CHECK(t, meshio_find_field(&m, "h") != NULL && meshio_find_field(&m, "h0") != NULL);
    for (i = 0; i < m.nv; i++) {
        double bf = 1e300, h = field_at(&m, "h", i), h0 = field_at(&m, "h0", i);
        for (j = 0; j < m.nv; j++) {
            double dx = m.xy[2 * i] - m.xy[2 * j], dy = m.xy[2 * i + 1] - m.xy[2 * j + 1];
            double c = field_at(&m, "h0", j) + g * sqrt(dx * dx + dy * dy);
            if (c < bf) bf = c;
        }
        above_h0 += (h > h0) ? 1u : 0u;
        if (fabs(h - bf) / bf > worst) worst = fabs(h - bf) / bf;
    }
    RMK_CHECK_INT(t, above_h0, 0);
    /* A single point source is an exact cone: 0.1% (issue 3's bar). */
    if (!RMK_CHECK(t, worst <= 1e-3)) fprintf(stdout, "    worst relative deviation %g\n", worst);
    meshio_free(&m);
}

static void test_gradlimit_hgrad_is_mmgs_log_ratio(rmk_test *t)
{
    const char *in = tt_tmp("gl_point.msh");
    const char *o1 = tt_tmp("gl_hg1.msh");
    const char *o2 = tt_tmp("gl_hg2.msh");
    char g[64];
    const char *a1[] = { "gradlimit", in, "--hgrad", "1.35", "-o", o1, NULL };
    const char *a2[] = { "gradlimit", in, "-g", g, "-o", o2, NULL };
    meshio_mesh m1, m2;
    meshio_error e;
    size_t i, diff = 0;
    snprintf(g, sizeof g, "%.17g", log(1.35));
    if (!RMK_CHECK_INT(t, write_point_source(in, -1.0), 0)) return;
    RMK_CHECK_INT(t, cliv(a1)->rc, 0);
    RMK_CHECK_INT(t, cliv(a2)->rc, 0);
    meshio_init(&m1);
    meshio_init(&m2);
    if (!RMK_CHECK_INT(t, meshio_read(o1, &m1, &e), 0) || !RMK_CHECK_INT(t, meshio_read(o2, &m2, &e), 0)) return;
    for (i = 0; i < m1.nv; i++) diff += field_at(&m1, "h", i) != field_at(&m2, "h", i);
    RMK_CHECK_INT(t, diff, 0);
    meshio_free(&m1);
    meshio_free(&m2);
}

/* .mesh output carries h in its .sol; limiting that again with --sol
 * changes nothing (the limiter is idempotent). */
static void test_gradlimit_sol_round_trip_is_idempotent(rmk_test *t)
{
    const char *in = tt_tmp("gl_point.msh");
    const char *om = tt_tmp("gl_sol.mesh");
    const char *sol = tt_tmp("gl_sol.sol");
    const char *o2 = tt_tmp("gl_sol2.msh");
    const char *a1[] = { "gradlimit", in, "-g", "0.3", "-o", om, NULL };
    const char *a2[] = { "gradlimit", in, "-g", "0.3", "--sol", sol, "-o", o2, NULL };
    meshio_mesh m1, m2;
    meshio_error e;
    size_t i;
    double worst = 0.0;
    if (!RMK_CHECK_INT(t, write_point_source(in, -1.0), 0)) return;
    RMK_CHECK_INT(t, cliv(a1)->rc, 0);
    RMK_CHECK_INT(t, cliv(a2)->rc, 0);
    meshio_init(&m1);
    meshio_init(&m2);
    if (!RMK_CHECK_INT(t, meshio_read(om, &m1, &e), 0) || !RMK_CHECK_INT(t, meshio_read(o2, &m2, &e), 0)) return;
    RMK_CHECK_INT(t, m1.nv, m2.nv);
    for (i = 0; i < m1.nv && i < m2.nv; i++) {
        double d = fabs(field_at(&m1, "h", i) - field_at(&m2, "h", i));
        if (d > worst) worst = d;
    }
    RMK_CHECK(t, worst <= 1e-12);
    meshio_free(&m1);
    meshio_free(&m2);
}

static void test_gradlimit_reports_bad_input(rmk_test *t)
{
    const char *in = tt_tmp("gl_zero.msh");
    const char *out = tt_tmp("gl_zero_out.msh");
    const char *zero[] = { "gradlimit", in, "-g", "0.3", "-o", out, NULL };
    const char *nofield[] = { "gradlimit", in, "-g", "0.3", "--field", "nope", "-o", out, NULL };
    const char *nog[] = { "gradlimit", in, "-o", out, NULL };
    const char *both[] = { "gradlimit", in, "-g", "0.3", "--hgrad", "1.3", "-o", out, NULL };
    const char *badr[] = { "gradlimit", in, "--hgrad", "0.9", "-o", out, NULL };
    const char *badg[] = { "gradlimit", in, "-g", "-1", "-o", out, NULL };
    runv *r;
    if (!RMK_CHECK_INT(t, write_point_source(in, 7.0), 0)) return; /* h0 = 0 at node tag 8 */
    remove(out);
    r = cliv(zero);
    RMK_CHECK_INT(t, r->rc, 1);
    RMK_CHECK(t, strstr(r->err, "RMK_E_ARG") != NULL && strstr(r->err, "node 8 ") != NULL);
    RMK_CHECK(t, tt_slurp(out) == NULL); /* nothing written */
    r = cliv(nofield);
    RMK_CHECK_INT(t, r->rc, 1);
    RMK_CHECK(t, strstr(r->err, "no node field \"nope\"") != NULL);
    RMK_CHECK_INT(t, cliv(nog)->rc, 2);
    RMK_CHECK_INT(t, cliv(both)->rc, 2);
    RMK_CHECK_INT(t, cliv(badr)->rc, 2);
    RMK_CHECK_INT(t, cliv(badg)->rc, 2);
}

/* Adds an element field "err" to the point-source mesh file: large near
 * the middle. Returns 0 on success. */
static int write_with_error(const char *path, int zero_one)
{
    meshio_mesh m;
    meshio_error e;
    meshio_field *f;
    size_t t;
    int rc;
    if (write_point_source(path, -1.0) != 0) return -1;
    meshio_init(&m);
    if (meshio_read(path, &m, &e) != 0) return -1;
    f = meshio_add_efield(&m, "err", 1, NULL);
    if (f == NULL) return -1;
    for (t = 0; t < m.nt; t++) {
        const uint32_t *c = &m.tri[3 * t];
        double cx = (m.xy[2 * c[0]] + m.xy[2 * c[1]] + m.xy[2 * c[2]]) / 3.0 - 0.5;
        double cy = (m.xy[2 * c[0] + 1] + m.xy[2 * c[1] + 1] + m.xy[2 * c[2] + 1]) / 3.0 - 0.5;
        f->values[t] = 1e-3 * (1.0 + 50.0 * exp(-40.0 * (cx * cx + cy * cy)));
    }
    if (zero_one) f->values[5] = 0.0;
    rc = meshio_write(path, &m, &e);
    meshio_free(&m);
    return rc;
}

/* h0 at the nodes = min over the incident triangles of
 * clamp(h_old (tol/eta)^(1/p), h_old/8, 4 h_old, [hmin, hmax]), recomputed
 * here with libm; with --no-limit h = h0, with the limit h <= h0. */
static void test_sizefield_equidistributes_then_limits(rmk_test *t)
{
    const char *in = tt_tmp("sf_in.msh");
    const char *o1 = tt_tmp("sf_nolimit.msh");
    const char *o2 = tt_tmp("sf_limit.msh");
    const char *a1[] = { "sizefield", in, "--error", "err", "-p", "2", "--hmin", "0.005", "--hmax", "0.3",
                         "--tol", "2e-4", "--no-limit", "-o", o1, NULL };
    const char *a2[] = { "sizefield", in, "--error", "err", "-p", "2", "--hmin", "0.005", "--hmax", "0.3",
                         "--tol", "2e-4", "-g", "0.05", "-o", o2, NULL };
    meshio_mesh m1, m2;
    meshio_error e;
    double *want;
    size_t v, tt, bad = 0, above = 0, lowered = 0;
    runv *r;
    if (!RMK_CHECK_INT(t, write_with_error(in, 0), 0)) return;
    r = cliv(a1);
    if (!RMK_CHECK_INT(t, r->rc, 0)) fprintf(stdout, "%s", r->err);
    RMK_CHECK(t, strstr(r->out, "\"error_on\":\"elements\"") != NULL);
    RMK_CHECK_INT(t, cliv(a2)->rc, 0);
    meshio_init(&m1);
    meshio_init(&m2);
    if (!RMK_CHECK_INT(t, meshio_read(o1, &m1, &e), 0) || !RMK_CHECK_INT(t, meshio_read(o2, &m2, &e), 0)) return;
    want = malloc(m1.nv * sizeof *want);
    for (v = 0; v < m1.nv; v++) want[v] = 1e300;
    for (tt = 0; tt < m1.nt; tt++) {
        const uint32_t *c = &m1.tri[3 * tt];
        double area2 = fabs(meshio_tri_area2(&m1.xy[2 * c[0]], &m1.xy[2 * c[1]], &m1.xy[2 * c[2]]));
        double hold = sqrt(2.0 * area2 / sqrt(3.0)); /* equilateral side of area area2/2 */
        double eta = meshio_find_efield(&m1, "err")->values[tt];
        double h = hold * sqrt(2e-4 / eta);
        int k;
        if (h > 4.0 * hold) h = 4.0 * hold;
        if (h < hold / 8.0) h = hold / 8.0;
        if (h < 0.005) h = 0.005;
        if (h > 0.3) h = 0.3;
        for (k = 0; k < 3; k++) if (h < want[c[k]]) want[c[k]] = h;
    }
    for (v = 0; v < m1.nv; v++) {
        double h0 = field_at(&m1, "h0", v);
        bad += fabs(h0 - want[v]) > 1e-9 * want[v];
        bad += field_at(&m1, "h", v) != h0;
        above += field_at(&m2, "h", v) > field_at(&m2, "h0", v);
        lowered += field_at(&m2, "h", v) < field_at(&m2, "h0", v);
    }
    RMK_CHECK_INT(t, bad, 0);
    RMK_CHECK_INT(t, above, 0);
    RMK_CHECK(t, lowered > 0); /* the limit did act on this steep field */
    free(want);
    meshio_free(&m1);
    meshio_free(&m2);
}

static void test_sizefield_reports_bad_input(rmk_test *t)
{
    const char *in = tt_tmp("sf_zero.msh");
    const char *out = tt_tmp("sf_zero_out.msh");
    const char *zero[] = { "sizefield", in, "--error", "err", "-p", "2", "--hmin", "0.01", "--hmax", "0.3",
                           "--tol", "1e-4", "-o", out, NULL };
    const char *floor_[] = { "sizefield", in, "--error", "err", "-p", "2", "--hmin", "0.01", "--hmax", "0.3",
                             "--tol", "1e-4", "--eta-floor", "1e-9", "-o", out, NULL };
    const char *notol[] = { "sizefield", in, "--error", "err", "-p", "2", "--hmin", "0.01", "--hmax", "0.3",
                            "-o", out, NULL };
    const char *badh[] = { "sizefield", in, "--error", "err", "-p", "2", "--hmin", "0.5", "--hmax", "0.3",
                           "--tol", "1e-4", "-o", out, NULL };
    const char *nop[] = { "sizefield", in, "--error", "err", "--hmin", "0.01", "--hmax", "0.3",
                          "--tol", "1e-4", "-o", out, NULL };
    runv *r;
    if (!RMK_CHECK_INT(t, write_with_error(in, 1), 0)) return;
    r = cliv(zero);
    RMK_CHECK_INT(t, r->rc, 1);
    RMK_CHECK(t, strstr(r->err, "RMK_E_ERROR_ZERO") != NULL && strstr(r->err, "triangle 6") != NULL);
    RMK_CHECK_INT(t, cliv(floor_)->rc, 0); /* an explicit floor accepts it */
    RMK_CHECK_INT(t, cliv(notol)->rc, 2);
    RMK_CHECK_INT(t, cliv(badh)->rc, 2);
    RMK_CHECK_INT(t, cliv(nop)->rc, 2);
}

void suite_tools_cli_size(rmk_test *t)
{
    RMK_TEST_RUN(t, test_sizefield_equidistributes_then_limits);
    RMK_TEST_RUN(t, test_sizefield_reports_bad_input);
    RMK_TEST_RUN(t, test_gradlimit_limits_a_point_source_like_brute_force);
    RMK_TEST_RUN(t, test_gradlimit_hgrad_is_mmgs_log_ratio);
    RMK_TEST_RUN(t, test_gradlimit_sol_round_trip_is_idempotent);
    RMK_TEST_RUN(t, test_gradlimit_reports_bad_input);
}
