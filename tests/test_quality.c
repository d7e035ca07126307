/* test_quality.c - q = 2 r_in / r_out, and the mesh statistics. */
#include "fixtures.h"

/* Reference in double from a different formula: r_in = 2A / perimeter,
 * r_out = abc / (4A), with A from the cross product. */
static double ref_quality(const rmk_real *p, const rmk_real *q, const rmk_real *r)
{
    double ax = (double)p[0], ay = (double)p[1], bx = (double)q[0], by = (double)q[1];
    double cx = (double)r[0], cy = (double)r[1];
    double area = 0.5 * ((bx - ax) * (cy - ay) - (by - ay) * (cx - ax));
    double a = rmk_sqrtd((bx - cx) * (bx - cx) + (by - cy) * (by - cy));
    double b = rmk_sqrtd((cx - ax) * (cx - ax) + (cy - ay) * (cy - ay));
    double c = rmk_sqrtd((ax - bx) * (ax - bx) + (ay - by) * (ay - by));
    double rin;
    double rout;
    if (area < 0.0) {
        area = -area;
    }
    rin = 2.0 * area / (a + b + c);
    rout = a * b * c / (4.0 * area);
    return 2.0 * rin / rout;
}

static void test_quality_of_known_triangles(rmk_test *t)
{
    const rmk_real eq[6] = { 0, 0, 1, 0, RMK_R(0.5), RMK_R(0.8660254037844386) };
    const rmk_real right[6] = { 0, 0, 1, 0, 0, 1 };
    const rmk_real flat[6] = { 0, 0, 1, 0, 2, 0 };
    const rmk_real point[6] = { 1, 1, 1, 1, 1, 1 };
    double tol = (double)RMK_REAL_EPSILON * 16.0;
    RMK_CHECK_NEAR(t, rmk_tri_quality(&eq[0], &eq[2], &eq[4]), 1.0, tol);
    /* Right isosceles: 2 r/R = 2 sqrt 2 - 2. */
    RMK_CHECK_NEAR(t, rmk_tri_quality(&right[0], &right[2], &right[4]), 0.8284271247461903, tol);
    /* Orientation does not matter. */
    RMK_CHECK(t, rmk_tri_quality(&right[0], &right[4], &right[2]) ==
                 rmk_tri_quality(&right[0], &right[2], &right[4]));
    RMK_CHECK(t, rmk_tri_quality(&flat[0], &flat[2], &flat[4]) == RMK_R(0.0));
    RMK_CHECK(t, rmk_tri_quality(&point[0], &point[2], &point[4]) == RMK_R(0.0));
    RMK_CHECK(t, rmk_tri_area2(&right[0], &right[2], &right[4]) == RMK_R(1.0));
    RMK_CHECK(t, rmk_tri_area2(&right[0], &right[4], &right[2]) == RMK_R(-1.0));
}

static void test_quality_matches_reference_on_random_triangles(rmk_test *t)
{
    rmk_rng rng;
    unsigned i;
    unsigned bad = 0u;
    double worst = 0.0;
    rmk_rng_seed(&rng, 99u);
    for (i = 0u; i < (t->quick ? 2000u : 50000u); i++) {
        rmk_real p[6];
        unsigned k;
        double ref;
        double got;
        double err;
        for (k = 0u; k < 6u; k++) {
            p[k] = (rmk_real)(rmk_rng_unit(&rng) * 10.0 - 5.0);
        }
        ref = ref_quality(&p[0], &p[2], &p[4]);
        if (ref < 0.01) {
            continue; /* near-flat: both formulas lose relative accuracy */
        }
        got = (double)rmk_tri_quality(&p[0], &p[2], &p[4]);
        err = got > ref ? got - ref : ref - got;
        if (err > worst) {
            worst = err;
        }
        bad += (err > 2e-4 * (RMK_REAL_DOUBLE ? 1e-8 : 1.0)) ? 1u : 0u;
    }
    if (!RMK_CHECK_INT(t, bad, 0)) {
        rmk_test_puts("    worst error ");
        rmk_test_putd(worst, 12);
        rmk_test_puts("\n");
    }
}

static void test_stats_match_a_direct_computation(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_mesh2_stats st;
    rmk_rng rng;
    size_t i;
    size_t hist[RMK_QUALITY_BINS] = { 0 };
    size_t total = 0u;
    double minq = 2.0;
    double sum = 0.0;
    rmk_rng_seed(&rng, 5u);
    fx_grid(&fx_a, 20u, 15u);
    fx_jitter(&fx_a, 20u, 15u, &rng, 0.14);
    RMK_CHECK_INT(t, fx_mesh_from(&a, &m, &fx_a, fx_a.nv, fx_a.nt), RMK_OK);
    RMK_CHECK_INT(t, rmk_mesh2_stats_compute(&m, &st), RMK_OK);
    for (i = 0u; i < fx_a.nt; i++) {
        double q = ref_quality(&fx_a.xy[2u * fx_a.tri[3u * i]], &fx_a.xy[2u * fx_a.tri[3u * i + 1u]],
                               &fx_a.xy[2u * fx_a.tri[3u * i + 2u]]);
        unsigned bin = (unsigned)(q * 10.0);
        if (q < minq) {
            minq = q;
        }
        sum += q;
        hist[bin > 9u ? 9u : bin]++;
    }
    RMK_CHECK_INT(t, st.triangles, fx_a.nt);
    RMK_CHECK_INT(t, st.vertices, fx_a.nv);
    RMK_CHECK_INT(t, st.boundary_edges, 2u * (20u + 15u));
    RMK_CHECK_INT(t, st.inverted, 0);
    RMK_CHECK_INT(t, st.degenerate, 0);
    RMK_CHECK_NEAR(t, st.min_q, minq, 1e-5);
    RMK_CHECK_NEAR(t, st.mean_q, sum / (double)fx_a.nt, 1e-5);
    for (i = 0u; i < RMK_QUALITY_BINS; i++) {
        total += st.histogram[i];
        /* A q within rounding of a bin edge may land either side. */
        RMK_CHECK(t, st.histogram[i] + 2u >= hist[i] && hist[i] + 2u >= st.histogram[i]);
    }
    RMK_CHECK_INT(t, total, fx_a.nt);
    RMK_CHECK(t, st.min_q > RMK_R(0.0) && st.min_q < RMK_R(0.9));
}

static void test_stats_count_inverted_and_degenerate(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_mesh2_stats st;
    fx_grid(&fx_a, 3u, 3u);
    RMK_CHECK_INT(t, fx_mesh_from(&a, &m, &fx_a, fx_a.nv, fx_a.nt), RMK_OK);
    /* Move interior vertex 5 = (1,1) onto vertex 6 = (2,1)'s side: some of
     * its triangles flatten or turn over. */
    m.xy[2u * 5u] = RMK_R(2.0);
    m.xy[2u * 5u + 1u] = RMK_R(1.0);
    RMK_CHECK_INT(t, rmk_mesh2_stats_compute(&m, &st), RMK_OK);
    RMK_CHECK(t, st.degenerate + st.inverted > 0u);
    RMK_CHECK(t, st.min_q == RMK_R(0.0));
    RMK_CHECK_INT(t, rmk_mesh2_stats_compute(NULL, &st), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_mesh2_stats_compute(&m, NULL), RMK_E_ARG);
}

void suite_quality(rmk_test *t)
{
    RMK_TEST_RUN(t, test_quality_of_known_triangles);
    RMK_TEST_RUN(t, test_quality_matches_reference_on_random_triangles);
    RMK_TEST_RUN(t, test_stats_match_a_direct_computation);
    RMK_TEST_RUN(t, test_stats_count_inverted_and_degenerate);
}
