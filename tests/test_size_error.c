/* test_size_error.c - size from error: closed forms, equidistribution,
 * the tol that meets a target, clamps, vertex transfer, error statuses
 * that leave every output untouched. */
#include "fixtures.h"
#include "rmk_elem.h"
#include "rmk_size_error.h"

#if RMK_REAL_DOUBLE
#define REL 1e-12
#define REL_TARGET 1e-10
#else
#define REL 2e-5
#define REL_TARGET 1e-4
#endif

#define SE_GUARD 4u
static rmk_real se_eta[FX_MAX_T + SE_GUARD];
static rmk_real se_hold[FX_MAX_T + SE_GUARD];
static rmk_real se_ht[FX_MAX_T + SE_GUARD];
static rmk_real se_hv[FX_MAX_V + SE_GUARD];
static rmk_real se_copy_t[FX_MAX_T + SE_GUARD];
static rmk_real se_copy_v[FX_MAX_V + SE_GUARD];
static rmk_real se_etav[FX_MAX_V];

static double dabs(double x) { return x < 0 ? -x : x; }
static int rel_near(double got, double want, double rel) { return dabs(got - want) <= rel * dabs(want); }

/* The old size by the documented definition, in double, from the area. */
static double ref_h_old(const rmk_mesh2 *m, size_t t)
{
    const rmk_index *c = &m->tri[3u * t];
    double x0 = (double)m->xy[2u * c[0]], y0 = (double)m->xy[2u * c[0] + 1u];
    double x1 = (double)m->xy[2u * c[1]], y1 = (double)m->xy[2u * c[1] + 1u];
    double x2 = (double)m->xy[2u * c[2]], y2 = (double)m->xy[2u * c[2] + 1u];
    double area = 0.5 * ((x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0));
    return rmk_sqrtd(4.0 * area / rmk_sqrtd(3.0));
}

static double ref_area(const rmk_mesh2 *m, size_t t) { double h = ref_h_old(m, t); return h * h; }

static int build(rmk_arena *arena, rmk_mesh2 *m, unsigned nx, unsigned ny, unsigned seed)
{
    rmk_rng rng;
    fx_grid(&fx_a, nx, ny);
    if (seed != 0u) {
        rmk_rng_seed(&rng, seed);
        fx_jitter(&fx_a, nx, ny, &rng, 0.12);
    }
    return fx_mesh_from(arena, m, &fx_a, FX_MAX_V, FX_MAX_T);
}

static void fill_guards(size_t nt, size_t nv)
{
    size_t i;
    for (i = 0u; i < FX_MAX_T + SE_GUARD; i++) {
        se_ht[i] = (rmk_real)(-7.0 - (double)i);
    }
    for (i = 0u; i < FX_MAX_V + SE_GUARD; i++) {
        se_hv[i] = (rmk_real)(-3.0 - (double)i);
    }
    (void)nt;
    (void)nv;
}

static int guards_intact(size_t nt, size_t nv)
{
    size_t i;
    int ok = 1;
    for (i = nt; i < nt + SE_GUARD; i++) {
        ok &= se_ht[i] == (rmk_real)(-7.0 - (double)i);
    }
    for (i = nv; i < nv + SE_GUARD; i++) {
        ok &= se_hv[i] == (rmk_real)(-3.0 - (double)i);
    }
    return ok;
}

static void random_eta(size_t nt, unsigned seed, double lo_exp, double hi_exp)
{
    rmk_rng rng;
    size_t t;
    rmk_rng_seed(&rng, seed);
    for (t = 0u; t < nt; t++) { /* eta = 10^u, u uniform in [lo_exp, hi_exp] via exp2 in double */
        double u = lo_exp + (hi_exp - lo_exp) * rmk_rng_unit(&rng);
        se_eta[t] = (rmk_real)(double)rmk_exp2((rmk_real)(u * 3.321928094887362));
    }
}

static void test_uniform_grid_and_uniform_error_give_the_closed_form(rmk_test *t)
{
    rmk_arena arena;
    rmk_mesh2 m;
    rmk_size_error_params p;
    rmk_size_error_report rep;
    size_t i;
    unsigned bad = 0u;
    double want;
    if (!RMK_CHECK_INT(t, build(&arena, &m, 8u, 6u, 0u), RMK_OK)) return;
    RMK_CHECK_INT(t, rmk_size_error_params_default(&p), RMK_OK);
    for (i = 0u; i < m.nt; i++) {
        se_eta[i] = RMK_R(0.01);
    }
    p.tol = RMK_R(0.0025);               /* (tol / eta)^(1/2) = 1/2 */
    fill_guards(m.nt, m.nv);
    RMK_CHECK_INT(t, rmk_size_from_error(&m, se_eta, NULL, &p, se_ht, se_hv, &rep), RMK_OK);
    want = 0.5 * rmk_sqrtd(4.0 * 0.5 / rmk_sqrtd(3.0)); /* half the equilateral side of area 1/2 */
    for (i = 0u; i < m.nt; i++) {
        bad += rel_near((double)se_ht[i], want, REL) ? 0u : 1u;
    }
    for (i = 0u; i < m.nv; i++) {
        bad += (se_hv[i] == se_ht[0]) ? 0u : 1u;   /* uniform, so every minimum is the same */
    }
    RMK_CHECK_INT(t, bad, 0);
    RMK_CHECK(t, guards_intact(m.nt, m.nv));
    RMK_CHECK_INT(t, rep.result, RMK_SIZE_TOL_GIVEN);
    RMK_CHECK_INT(t, rep.triangles, m.nt);
    RMK_CHECK_INT(t, rep.clamped_low + rep.clamped_high, 0);
    /* Predicted RSS total: 4 new elements of error tol per old one. */
    RMK_CHECK(t, rel_near((double)rep.predicted, rmk_sqrtd(4.0 * (double)m.nt) * 0.0025, 10 * REL));
    /* Order 1 and a factor-2 coarsening: h = 2 h_old (inside the x4 limit). */
    p.order = RMK_R(1.0);
    p.tol = RMK_R(0.02);
    RMK_CHECK_INT(t, rmk_size_from_error(&m, se_eta, NULL, &p, se_ht, NULL, &rep), RMK_OK);
    RMK_CHECK(t, rel_near((double)se_ht[3], 4.0 * want, REL));
}

/* eta (h_new / h_old)^p = tol wherever no clamp applies, for p = 2 and 3. */
static void test_unclamped_elements_are_equidistributed(rmk_test *t)
{
    rmk_arena arena;
    rmk_mesh2 m;
    rmk_size_error_params p;
    rmk_size_error_report rep;
    unsigned order;
    if (!RMK_CHECK_INT(t, build(&arena, &m, 12u, 10u, 9u), RMK_OK)) return;
    random_eta(m.nt, 3u, -4.0, -1.0);
    for (order = 2u; order <= 3u; order++) {
        size_t i;
        unsigned bad = 0u, free_count = 0u;
        double tol = 1e-3;
        rmk_size_error_params_default(&p);
        p.order = (rmk_real)order;
        p.tol = (rmk_real)tol;
        RMK_CHECK_INT(t, rmk_size_from_error(&m, se_eta, NULL, &p, se_ht, NULL, &rep), RMK_OK);
        for (i = 0u; i < m.nt; i++) {
            double h0 = ref_h_old(&m, i);
            double r = (double)se_ht[i] / h0;
            double e = (double)se_eta[i] * (order == 2u ? r * r : r * r * r);
            int free_h = r > 1.0 / 8.0 * (1.0 + 1e-4) && r < 4.0 * (1.0 - 1e-4);
            if (free_h) {
                free_count++;
                bad += rel_near(e, tol, 20 * REL) ? 0u : 1u;
            } else {
                /* held at a change limit: the free size would lie beyond it */
                bad += (r < 1.0 ? (double)se_eta[i] / 64.0 > tol * 0.99 || order == 3u
                                : (double)se_eta[i] * 16.0 < tol * 1.01 || order == 3u) ? 0u : 1u;
            }
        }
        RMK_CHECK_INT(t, bad, 0);
        RMK_CHECK(t, free_count > m.nt / 2u);
        RMK_CHECK_INT(t, rep.triangles - rep.clamped_low - rep.clamped_high, free_count);
    }
}

/* The predicted total of the documented model, in double, from the outputs. */
static double ref_total(const rmk_mesh2 *m, double order, unsigned q)
{
    size_t i;
    double s = 0.0;
    for (i = 0u; i < m->nt; i++) {
        double r = (double)se_ht[i] / ref_h_old(m, i);
        double e = (double)se_eta[i] * (double)rmk_pow((rmk_real)r, (rmk_real)order);
        s += (q == 2u ? e * e : e) / (r * r);
    }
    return q == 2u ? rmk_sqrtd(s) : s;
}

static void test_tol_chosen_for_a_target_meets_it(rmk_test *t)
{
    rmk_arena arena;
    rmk_mesh2 m;
    rmk_size_error_params p;
    rmk_size_error_report rep;
    double sum_eta = 0.0, rss = 0.0;
    size_t i;
    if (!RMK_CHECK_INT(t, build(&arena, &m, 10u, 10u, 4u), RMK_OK)) return;
    random_eta(m.nt, 8u, -5.0, -1.0);
    for (i = 0u; i < m.nt; i++) {
        sum_eta += (double)se_eta[i];
        rss += (double)se_eta[i] * (double)se_eta[i];
    }
    rss = rmk_sqrtd(rss);
    /* 1. No clamp reached: the closed form tol = E^2 / sum eta (p = q = 2). */
    rmk_size_error_params_default(&p);
    p.max_grow = RMK_R(1e6);
    p.max_shrink = RMK_R(1e6);
    p.target = (rmk_real)(0.5 * rss);
    RMK_CHECK_INT(t, rmk_size_from_error(&m, se_eta, NULL, &p, se_ht, NULL, &rep), RMK_OK);
    RMK_CHECK_INT(t, rep.result, RMK_SIZE_TARGET_MET);
    RMK_CHECK(t, rel_near((double)rep.tol, 0.25 * rss * rss / sum_eta, REL_TARGET));
    RMK_CHECK(t, rel_near(ref_total(&m, 2.0, 2u), 0.5 * rss, REL_TARGET));
    RMK_CHECK(t, rel_near((double)rep.predicted, 0.5 * rss, REL_TARGET));
    RMK_CHECK(t, rep.iterations <= 3u);
    /* 2. The default change limits bind for part of the mesh. */
    rmk_size_error_params_default(&p);
    p.target = (rmk_real)(0.3 * rss);
    RMK_CHECK_INT(t, rmk_size_from_error(&m, se_eta, NULL, &p, se_ht, NULL, &rep), RMK_OK);
    RMK_CHECK_INT(t, rep.result, RMK_SIZE_TARGET_MET);
    RMK_CHECK(t, rep.clamped_low + rep.clamped_high > 0u);
    RMK_CHECK(t, rel_near(ref_total(&m, 2.0, 2u), 0.3 * rss, REL_TARGET));
    RMK_CHECK(t, rep.iterations <= 20u);
    /* 3. Sum of errors (q = 1) with order 3, and hmin/hmax binding. */
    rmk_size_error_params_default(&p);
    p.order = RMK_R(3.0);
    p.norm = RMK_R(1.0);
    p.hmin = RMK_R(0.3);
    p.hmax = RMK_R(1.5);
    p.target = (rmk_real)(0.8 * sum_eta);
    RMK_CHECK_INT(t, rmk_size_from_error(&m, se_eta, NULL, &p, se_ht, NULL, &rep), RMK_OK);
    RMK_CHECK_INT(t, rep.result, RMK_SIZE_TARGET_MET);
    RMK_CHECK(t, rel_near(ref_total(&m, 3.0, 1u), 0.8 * sum_eta, REL_TARGET));
    /* 4. Unreachable targets: every triangle at its lower / upper bound. */
    rmk_size_error_params_default(&p);
    p.target = (rmk_real)(1e-6 * rss);
    RMK_CHECK_INT(t, rmk_size_from_error(&m, se_eta, NULL, &p, se_ht, NULL, &rep), RMK_OK);
    RMK_CHECK_INT(t, rep.result, RMK_SIZE_TARGET_FLOOR);
    RMK_CHECK_INT(t, rep.clamped_low, m.nt);
    p.target = (rmk_real)(1e6 * rss);
    RMK_CHECK_INT(t, rmk_size_from_error(&m, se_eta, NULL, &p, se_ht, NULL, &rep), RMK_OK);
    RMK_CHECK_INT(t, rep.result, RMK_SIZE_TARGET_CEILING);
    RMK_CHECK_INT(t, rep.clamped_high, m.nt);
    /* 5. max_iter = 1 is honoured. */
    p.target = (rmk_real)(0.3 * rss);
    p.max_iter = 1u;
    RMK_CHECK_INT(t, rmk_size_from_error(&m, se_eta, NULL, &p, se_ht, NULL, &rep), RMK_OK);
    RMK_CHECK(t, rep.iterations == 1u);
}

static void test_clamps_and_change_limits_are_honoured(rmk_test *t)
{
    rmk_arena arena;
    rmk_mesh2 m;
    rmk_size_error_params p;
    rmk_size_error_report rep;
    size_t i;
    unsigned bad = 0u, at_low = 0u, at_high = 0u, at_grow = 0u, at_shrink = 0u;
    rmk_rng rng;
    if (!RMK_CHECK_INT(t, build(&arena, &m, 12u, 12u, 21u), RMK_OK)) return;
    random_eta(m.nt, 5u, -8.0, 0.0);     /* eight decades: every bound is reached */
    rmk_rng_seed(&rng, 55u);
    for (i = 0u; i < m.nt; i++) {         /* old sizes in [0.2, 2] */
        se_hold[i] = (rmk_real)(0.2 + 1.8 * rmk_rng_unit(&rng));
    }
    rmk_size_error_params_default(&p);
    p.tol = RMK_R(1e-4);
    p.max_grow = RMK_R(2.0);
    p.max_shrink = RMK_R(3.0);
    p.hmin = RMK_R(0.5);
    p.hmax = RMK_R(1.8);
    RMK_CHECK_INT(t, rmk_size_from_error(&m, se_eta, se_hold, &p, se_ht, NULL, &rep), RMK_OK);
    for (i = 0u; i < m.nt; i++) {
        double h = (double)se_ht[i];
        double h0 = (double)se_hold[i];
        /* the change limits, then [hmin, hmax], which wins where they disagree */
        double lo = h0 / 3.0 > 0.5 ? (h0 / 3.0 < 1.8 ? h0 / 3.0 : 1.8) : 0.5;
        double hi = h0 * 2.0 < 1.8 ? (h0 * 2.0 > 0.5 ? h0 * 2.0 : 0.5) : 1.8;
        bad += (h >= (double)p.hmin && h <= (double)p.hmax) ? 0u : 1u;
        bad += (h >= lo * (1.0 - REL) && h <= hi * (1.0 + REL)) ? 0u : 1u;
        at_low += (h == (double)p.hmin) ? 1u : 0u;
        at_high += (h == (double)p.hmax) ? 1u : 0u;
        at_grow += rel_near(h, h0 * 2.0, REL) ? 1u : 0u;
        at_shrink += rel_near(h, h0 / 3.0, REL) ? 1u : 0u;
    }
    RMK_CHECK_INT(t, bad, 0);
    RMK_CHECK(t, at_low > 0u && at_high > 0u && at_grow > 0u && at_shrink > 0u);
    RMK_CHECK_INT(t, rep.clamped_low + rep.clamped_high, at_low + at_high + at_grow + at_shrink);
    RMK_CHECK(t, (double)rep.h_min >= 0.5 && (double)rep.h_max <= 1.8);
    /* hmin == hmax: every size is that value. */
    p.hmin = RMK_R(0.75);
    p.hmax = RMK_R(0.75);
    RMK_CHECK_INT(t, rmk_size_from_error(&m, se_eta, se_hold, &p, se_ht, NULL, &rep), RMK_OK);
    RMK_CHECK(t, rep.h_min == RMK_R(0.75) && rep.h_max == RMK_R(0.75));
}

static void test_vertex_sizes_are_the_min_or_area_mean_of_incident_triangles(rmk_test *t)
{
    rmk_arena arena;
    rmk_mesh2 m;
    rmk_size_error_params p;
    size_t i, v;
    unsigned bad = 0u;
    static double wsum[FX_MAX_V], whsum[FX_MAX_V];
    if (!RMK_CHECK_INT(t, build(&arena, &m, 9u, 7u, 13u), RMK_OK)) return;
    random_eta(m.nt, 17u, -4.0, -1.0);
    rmk_size_error_params_default(&p);
    p.tol = RMK_R(1e-3);
    fill_guards(m.nt, m.nv);
    RMK_CHECK_INT(t, rmk_size_from_error(&m, se_eta, NULL, &p, se_ht, se_hv, NULL), RMK_OK);
    for (v = 0u; v < m.nv; v++) {
        se_copy_v[v] = RMK_REAL_MAX;
        wsum[v] = 0.0;
        whsum[v] = 0.0;
    }
    for (i = 0u; i < m.nt; i++) {         /* independent: over triangles, not fans */
        unsigned k;
        for (k = 0u; k < 3u; k++) {
            rmk_index c = m.tri[3u * i + k];
            se_copy_v[c] = se_ht[i] < se_copy_v[c] ? se_ht[i] : se_copy_v[c];
            wsum[c] += ref_area(&m, i);
            whsum[c] += ref_area(&m, i) * (double)se_ht[i];
        }
    }
    for (v = 0u; v < m.nv; v++) {
        bad += (se_hv[v] == se_copy_v[v]) ? 0u : 1u;
    }
    RMK_CHECK_INT(t, bad, 0);
    RMK_CHECK(t, guards_intact(m.nt, m.nv));
    /* Area-weighted mean, with and without the triangle output. */
    p.vertex_rule = RMK_SIZE_VERTEX_AREA_MEAN;
    RMK_CHECK_INT(t, rmk_size_from_error(&m, se_eta, NULL, &p, se_ht, se_hv, NULL), RMK_OK);
    for (v = 0u; v < m.nv; v++) {
        bad += rel_near((double)se_hv[v], whsum[v] / wsum[v], 20 * REL) ? 0u : 1u;
        se_copy_v[v] = se_hv[v];
    }
    RMK_CHECK_INT(t, bad, 0);
    RMK_CHECK_INT(t, rmk_size_from_error(&m, se_eta, NULL, &p, NULL, se_hv, NULL), RMK_OK);
    for (v = 0u; v < m.nv; v++) {
        bad += (se_hv[v] == se_copy_v[v]) ? 0u : 1u;
    }
    RMK_CHECK_INT(t, bad, 0);
    /* Into the mesh's own sizes. */
    RMK_CHECK_INT(t, rmk_size_from_error(&m, se_eta, NULL, &p, NULL, m.h, NULL), RMK_OK);
    RMK_CHECK(t, m.h[5] == se_copy_v[5]);
}

static void test_caller_old_sizes_and_vertex_errors(rmk_test *t)
{
    rmk_arena arena;
    rmk_mesh2 m;
    rmk_size_error_params p;
    size_t i;
    unsigned bad = 0u;
    rmk_rng rng;
    if (!RMK_CHECK_INT(t, build(&arena, &m, 6u, 6u, 2u), RMK_OK)) return;
    rmk_rng_seed(&rng, 99u);
    for (i = 0u; i < m.nv; i++) {
        se_etav[i] = (rmk_real)(1e-3 + 1e-2 * rmk_rng_unit(&rng));
    }
    for (i = 0u; i < m.nt; i++) {         /* the documented corner mean */
        const rmk_index *c = &m.tri[3u * i];
        se_eta[i] = se_etav[c[0]] / RMK_R(3.0) + se_etav[c[1]] / RMK_R(3.0) + se_etav[c[2]] / RMK_R(3.0);
        se_hold[i] = (rmk_real)(0.5 + rmk_rng_unit(&rng));
    }
    rmk_size_error_params_default(&p);
    p.tol = RMK_R(2e-3);
    RMK_CHECK_INT(t, rmk_size_from_error(&m, se_eta, se_hold, &p, se_copy_t, NULL, NULL), RMK_OK);
    RMK_CHECK_INT(t, rmk_size_from_vertex_error(&m, se_etav, se_hold, &p, se_ht, NULL, NULL), RMK_OK);
    for (i = 0u; i < m.nt; i++) {
        bad += (se_ht[i] == se_copy_t[i]) ? 0u : 1u;   /* bit for bit */
        bad += rel_near((double)se_ht[i],
                        (double)se_hold[i] * rmk_sqrtd((double)p.tol / (double)se_eta[i]), 4 * REL) ? 0u : 1u;
    }
    RMK_CHECK_INT(t, bad, 0);
    /* A zero vertex is fine while its triangles' means are positive. */
    se_etav[0] = RMK_R(0.0);
    RMK_CHECK_INT(t, rmk_size_from_vertex_error(&m, se_etav, se_hold, &p, se_ht, NULL, NULL), RMK_OK);
}

static void test_dead_slots_are_neither_read_nor_written(rmk_test *t)
{
    rmk_arena arena;
    rmk_mesh2 m;
    rmk_size_error_params p;
    size_t i;
    size_t nt, nv;
    if (!RMK_CHECK_INT(t, build(&arena, &m, 5u, 5u, 0u), RMK_OK)) return;
    nt = m.nt;
    nv = m.nv;
    /* One dead triangle slot and one deleted vertex slot at the end. */
    m.tri[3u * nt] = RMK_NONE;
    m.tri[3u * nt + 1u] = RMK_NONE;
    m.tri[3u * nt + 2u] = RMK_NONE;
    m.vflag[nv] = RMK_VF_DELETED;
    m.nt = (rmk_index)(nt + 1u);
    m.nv = (rmk_index)(nv + 1u);
    for (i = 0u; i < nt; i++) {
        se_eta[i] = RMK_R(0.01);
    }
    se_eta[nt] = -RMK_R(1.0);             /* would be an error if it were read */
    fill_guards(nt, nv);
    rmk_size_error_params_default(&p);
    p.tol = RMK_R(0.01);
    RMK_CHECK_INT(t, rmk_size_from_error(&m, se_eta, NULL, &p, se_ht, se_hv, NULL), RMK_OK);
    RMK_CHECK(t, guards_intact(nt, nv));
    p.vertex_rule = RMK_SIZE_VERTEX_AREA_MEAN;
    RMK_CHECK_INT(t, rmk_size_from_error(&m, se_eta, NULL, &p, se_ht, se_hv, NULL), RMK_OK);
    RMK_CHECK(t, guards_intact(nt, nv));
}

static int outputs_unchanged(size_t nt, size_t nv)
{
    size_t i;
    int ok = 1;
    for (i = 0u; i < nt + SE_GUARD; i++) {
        ok &= se_ht[i] == se_copy_t[i];
    }
    for (i = 0u; i < nv + SE_GUARD; i++) {
        ok &= se_hv[i] == se_copy_v[i];
    }
    return ok;
}

/* One failing call: status, report index, outputs and report untouched. */
static void expect_error(rmk_test *t, const rmk_mesh2 *m, const rmk_size_error_params *p,
                         const rmk_real *hold, int want, size_t want_index, int line)
{
    rmk_size_error_report rep;
    int st;
    rep.tol = RMK_R(-5.0);
    rep.index = 12345u;
    st = rmk_size_from_error(m, se_eta, hold, p, se_ht, se_hv, &rep);
    if (!RMK_CHECK_INT(t, st, want) || !RMK_CHECK(t, outputs_unchanged(m->nt, m->nv)) ||
        !RMK_CHECK(t, rep.tol == RMK_R(-5.0)) ||
        !RMK_CHECK(t, want_index == (size_t)-1 || rep.index == want_index)) {
        rmk_test_puts("  (expect_error called at line ");
        rmk_test_putu((uint64_t)line);
        rmk_test_puts(")\n");
    }
}
#define EXPECT_ERROR(p, hold, want, idx) expect_error(t, &m, (p), (hold), (want), (idx), __LINE__)

static void test_every_error_has_its_status_and_leaves_outputs_untouched(rmk_test *t)
{
    rmk_arena arena;
    rmk_mesh2 m;
    rmk_size_error_params p, d;
    rmk_real zero = RMK_R(0.0);
    rmk_real nan = zero / zero;
    rmk_real inf = RMK_R(1.0) / zero;
    size_t i;
    if (!RMK_CHECK_INT(t, build(&arena, &m, 4u, 4u, 6u), RMK_OK)) return;
    for (i = 0u; i < m.nt; i++) {
        se_eta[i] = (rmk_real)(0.001 * (double)(i + 1u));
        se_hold[i] = RMK_R(1.0);
    }
    fill_guards(m.nt, m.nv);
    for (i = 0u; i < FX_MAX_T + SE_GUARD; i++) se_copy_t[i] = se_ht[i];
    for (i = 0u; i < FX_MAX_V + SE_GUARD; i++) se_copy_v[i] = se_hv[i];
    rmk_size_error_params_default(&d);
    d.tol = RMK_R(0.01);
    /* NULL arguments */
    RMK_CHECK_INT(t, rmk_size_from_error(NULL, se_eta, NULL, &d, se_ht, se_hv, NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_size_from_error(&m, NULL, NULL, &d, se_ht, se_hv, NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_size_from_error(&m, se_eta, NULL, NULL, se_ht, se_hv, NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_size_from_vertex_error(&m, NULL, NULL, &d, se_ht, se_hv, NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_size_error_params_default(NULL), RMK_E_ARG);
    RMK_CHECK(t, outputs_unchanged(m.nt, m.nv));
    /* the indicator */
    se_eta[5] = RMK_R(0.0);
    EXPECT_ERROR(&d, NULL, RMK_E_ERROR_ZERO, 5u);
    se_eta[5] = -RMK_R(1e-3);
    EXPECT_ERROR(&d, NULL, RMK_E_ERROR_NEGATIVE, 5u);
    se_eta[5] = nan;
    EXPECT_ERROR(&d, NULL, RMK_E_NONFINITE, 5u);
    se_eta[5] = inf;
    EXPECT_ERROR(&d, NULL, RMK_E_NONFINITE, 5u);
    se_eta[5] = RMK_R(0.0);
    p = d;
    p.eta_floor = RMK_R(1e-4);            /* the floor makes 0 acceptable ... */
    RMK_CHECK_INT(t, rmk_size_from_error(&m, se_eta, NULL, &p, se_copy_t, NULL, NULL), RMK_OK);
    RMK_CHECK(t, se_copy_t[5] > se_copy_t[4]); /* eta 1e-4 < eta[4]: a larger size */
    for (i = 0u; i < FX_MAX_T + SE_GUARD; i++) se_copy_t[i] = se_ht[i];
    se_eta[5] = -RMK_R(1e-5);             /* ... but never a negative value */
    EXPECT_ERROR(&p, NULL, RMK_E_ERROR_NEGATIVE, 5u);
    se_eta[5] = RMK_R(0.006);
    /* the order */
    p = d; p.order = RMK_R(0.0);  EXPECT_ERROR(&p, NULL, RMK_E_ORDER, (size_t)-1);
    p = d; p.order = -RMK_R(2.0); EXPECT_ERROR(&p, NULL, RMK_E_ORDER, (size_t)-1);
    p = d; p.order = nan;         EXPECT_ERROR(&p, NULL, RMK_E_ORDER, (size_t)-1);
    p = d; p.order = inf;         EXPECT_ERROR(&p, NULL, RMK_E_ORDER, (size_t)-1);
    p = d; p.tol = zero; p.target = RMK_R(0.1); p.order = RMK_R(1.0); /* p q = 2 */
    EXPECT_ERROR(&p, NULL, RMK_E_ORDER, (size_t)-1);
    /* the size range and old sizes */
    p = d; p.hmin = RMK_R(2.0); p.hmax = RMK_R(1.0); EXPECT_ERROR(&p, NULL, RMK_E_HRANGE, (size_t)-1);
    p = d; p.hmin = -RMK_R(1.0);  EXPECT_ERROR(&p, NULL, RMK_E_HRANGE, (size_t)-1);
    p = d; p.hmin = nan;          EXPECT_ERROR(&p, NULL, RMK_E_HRANGE, (size_t)-1);
    p = d; p.hmax = RMK_R(0.0);   EXPECT_ERROR(&p, NULL, RMK_E_HRANGE, (size_t)-1);
    p = d; p.hmax = nan;          EXPECT_ERROR(&p, NULL, RMK_E_HRANGE, (size_t)-1);
    se_hold[7] = RMK_R(0.0);      EXPECT_ERROR(&d, se_hold, RMK_E_HRANGE, 7u);
    se_hold[7] = -RMK_R(1.0);     EXPECT_ERROR(&d, se_hold, RMK_E_HRANGE, 7u);
    se_hold[7] = nan;             EXPECT_ERROR(&d, se_hold, RMK_E_NONFINITE, 7u);
    se_hold[7] = RMK_R(1.0);
    /* everything else is RMK_E_ARG */
    p = d; p.tol = zero;                      EXPECT_ERROR(&p, NULL, RMK_E_ARG, (size_t)-1);
    p = d; p.target = RMK_R(1.0);             EXPECT_ERROR(&p, NULL, RMK_E_ARG, (size_t)-1);
    p = d; p.tol = -RMK_R(1.0);               EXPECT_ERROR(&p, NULL, RMK_E_ARG, (size_t)-1);
    p = d; p.tol = inf;                       EXPECT_ERROR(&p, NULL, RMK_E_ARG, (size_t)-1);
    p = d; p.norm = zero;                     EXPECT_ERROR(&p, NULL, RMK_E_ARG, (size_t)-1);
    p = d; p.max_grow = RMK_R(0.5);           EXPECT_ERROR(&p, NULL, RMK_E_ARG, (size_t)-1);
    p = d; p.max_shrink = nan;                EXPECT_ERROR(&p, NULL, RMK_E_ARG, (size_t)-1);
    p = d; p.eta_floor = -RMK_R(1.0);         EXPECT_ERROR(&p, NULL, RMK_E_ARG, (size_t)-1);
    p = d; p.max_iter = 0u;                   EXPECT_ERROR(&p, NULL, RMK_E_ARG, (size_t)-1);
    p = d; p.vertex_rule = (rmk_size_vertex_rule)7; EXPECT_ERROR(&p, NULL, RMK_E_ARG, (size_t)-1);
    /* per-vertex indicators name the vertex; an all-zero triangle names the triangle */
    for (i = 0u; i < m.nv; i++) se_etav[i] = RMK_R(0.01);
    se_etav[3] = -RMK_R(1.0);
    RMK_CHECK_INT(t, rmk_size_from_vertex_error(&m, se_etav, NULL, &d, se_ht, se_hv, NULL),
                  RMK_E_ERROR_NEGATIVE);
    for (i = 0u; i < m.nv; i++) se_etav[i] = RMK_R(0.0);
    RMK_CHECK_INT(t, rmk_size_from_vertex_error(&m, se_etav, NULL, &d, se_ht, se_hv, NULL),
                  RMK_E_ERROR_ZERO);
    RMK_CHECK(t, outputs_unchanged(m.nt, m.nv));
    /* the names */
    RMK_CHECK(t, rmk_status_str(RMK_E_ERROR_ZERO)[6] == 'E');
    RMK_CHECK(t, rmk_status_str(RMK_E_HRANGE)[6] == 'H');
}

void suite_size_error(rmk_test *t)
{
    RMK_TEST_RUN(t, test_uniform_grid_and_uniform_error_give_the_closed_form);
    RMK_TEST_RUN(t, test_unclamped_elements_are_equidistributed);
    RMK_TEST_RUN(t, test_tol_chosen_for_a_target_meets_it);
    RMK_TEST_RUN(t, test_clamps_and_change_limits_are_honoured);
    RMK_TEST_RUN(t, test_vertex_sizes_are_the_min_or_area_mean_of_incident_triangles);
    RMK_TEST_RUN(t, test_caller_old_sizes_and_vertex_errors);
    RMK_TEST_RUN(t, test_dead_slots_are_neither_read_nor_written);
    RMK_TEST_RUN(t, test_every_error_has_its_status_and_leaves_outputs_untouched);
}
