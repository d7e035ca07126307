/* test_predicates.c - orientation is exact, its inline filter never wrong
 * when it answers; in-circle is never wrong when it answers. References
 * are exact integer determinants. */
#include "fixtures.h"

/* Integer coordinates scaled by 2^-SHIFT are exact in rmk_real. Their
 * magnitudes stay below 2^BITS so int64 holds the exact determinants. */
#if RMK_REAL_DOUBLE
#define BITS 30
#else
#define BITS 23
#endif
#define SHIFT 20

static rmk_real to_real(int64_t v)
{
    rmk_real s = RMK_R(1.0);
    int k;
    for (k = 0; k < SHIFT; k++) {
        s *= RMK_R(0.5);
    }
    return (rmk_real)v * s;
}

static int sign64(int64_t v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }

static int exact_orient(const int64_t *a, const int64_t *b, const int64_t *c)
{
    return sign64((a[0] - c[0]) * (b[1] - c[1]) - (a[1] - c[1]) * (b[0] - c[0]));
}

/* Naive floating-point orientation, for showing the test has teeth. */
static int naive_orient(const rmk_real *a, const rmk_real *b, const rmk_real *c)
{
    rmk_real d = (a[0] - c[0]) * (b[1] - c[1]) - (a[1] - c[1]) * (b[0] - c[0]);
    return d > RMK_R(0.0) ? 1 : (d < RMK_R(0.0) ? -1 : 0);
}

static void test_orient2d_is_exact_on_nearly_collinear_points(rmk_test *t)
{
    rmk_rng rng;
    unsigned i;
    unsigned wrong = 0u;
    unsigned zeros = 0u;
    unsigned n = t->quick ? 20000u : 200000u;
    rmk_rng_seed(&rng, 31u);
    for (i = 0u; i < n; i++) {
        /* Points near the line through p and q, far from the origin so
         * the coordinates carry all their bits. */
        int64_t base = (int64_t)1 << (BITS - 1);
        int64_t span = (int64_t)1 << (BITS - 3);
        int64_t dx = (int64_t)rmk_rng_below(&rng, (uint32_t)span) + 1;
        int64_t dy = (int64_t)rmk_rng_below(&rng, (uint32_t)span) + 1;
        int64_t p[2], q[2], r[2];
        int64_t k = (int64_t)rmk_rng_below(&rng, 3u) + 2; /* r = p + k (q - p) + tiny */
        rmk_real pr[2], qr[2], rr[2];
        p[0] = base - (int64_t)rmk_rng_below(&rng, 1024u);
        p[1] = base - (int64_t)rmk_rng_below(&rng, 1024u);
        q[0] = p[0] - dx / 4;
        q[1] = p[1] - dy / 4;
        r[0] = p[0] + (q[0] - p[0]) * k + (int64_t)rmk_rng_below(&rng, 3u) - 1;
        r[1] = p[1] + (q[1] - p[1]) * k + (int64_t)rmk_rng_below(&rng, 3u) - 1;
        pr[0] = to_real(p[0]); pr[1] = to_real(p[1]);
        qr[0] = to_real(q[0]); qr[1] = to_real(q[1]);
        rr[0] = to_real(r[0]); rr[1] = to_real(r[1]);
        {
            int want = exact_orient(p, q, r);
            wrong += (rmk_orient2d(pr, qr, rr) != want) ? 1u : 0u;
            wrong += (rmk_orient2d(qr, rr, pr) != want) ? 1u : 0u;  /* rotation */
            wrong += (rmk_orient2d(qr, pr, rr) != -want) ? 1u : 0u; /* reflection */
            zeros += (want == 0) ? 1u : 0u;
        }
    }
    RMK_CHECK_INT(t, wrong, 0);
    RMK_CHECK(t, zeros > 0u); /* the inputs include exactly collinear ones */
}

/* Signed 128-bit arithmetic (two's complement in two words) for exact
 * determinants of coordinates up to 2^58 units. */
typedef struct i128 { uint64_t hi, lo; } i128;

static i128 umul(uint64_t a, uint64_t b)
{
    uint64_t a0 = a & 0xFFFFFFFFu, a1 = a >> 32, b0 = b & 0xFFFFFFFFu, b1 = b >> 32;
    uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
    uint64_t mid = (p00 >> 32) + (p01 & 0xFFFFFFFFu) + (p10 & 0xFFFFFFFFu);
    i128 r;
    r.lo = (mid << 32) | (p00 & 0xFFFFFFFFu);
    r.hi = p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
    return r;
}

static i128 neg(i128 x)
{
    i128 r;
    r.lo = ~x.lo + 1u;
    r.hi = ~x.hi + (r.lo == 0u ? 1u : 0u);
    return r;
}

static i128 smul(int64_t a, int64_t b)
{
    uint64_t ua = a < 0 ? (uint64_t)0 - (uint64_t)a : (uint64_t)a;
    uint64_t ub = b < 0 ? (uint64_t)0 - (uint64_t)b : (uint64_t)b;
    i128 r = umul(ua, ub);
    return ((a < 0) != (b < 0)) ? neg(r) : r;
}

static int sign_of_difference(i128 x, i128 y) /* sign of x - y */
{
    i128 d;
    d.lo = x.lo - y.lo;
    d.hi = x.hi - y.hi - (x.lo < y.lo ? 1u : 0u);
    if (d.hi == 0u && d.lo == 0u) {
        return 0;
    }
    return (d.hi >> 63) != 0u ? -1 : 1;
}

/* The classic failure of floating-point orientation: p on a grid of
 * single ulps around (0.5, 0.5), q = (12, 12), r = (24, 24). In units of
 * u = ulp(0.5) every coordinate is an integer, so the reference is exact. */
static void test_orient2d_is_exact_on_an_ulp_grid(rmk_test *t)
{
#if RMK_REAL_DOUBLE
    const unsigned s = 53u;
#else
    const unsigned s = 24u;
#endif
    rmk_real u = RMK_R(1.0);
    unsigned k;
    unsigned i, j;
    unsigned wrong = 0u;
    unsigned naive_wrong = 0u;
    unsigned naive_flipped = 0u;
    unsigned filter_wrong = 0u;
    unsigned filter_deferred = 0u;
    int64_t unit = (int64_t)1 << s; /* 1.0 in units of u */
    for (k = 0u; k < s; k++) {
        u *= RMK_R(0.5);
    }
    for (i = 0u; i < 64u; i++) {
        for (j = 0u; j < 64u; j++) {
            rmk_real p[2], q[2] = { 12, 12 }, r[2] = { 24, 24 };
            int64_t pi[2], qi[2], ri[2];
            int want;
            p[0] = RMK_R(0.5) + (rmk_real)i * u;
            p[1] = RMK_R(0.5) + (rmk_real)j * u;
            pi[0] = unit / 2 + (int64_t)i;
            pi[1] = unit / 2 + (int64_t)j;
            qi[0] = qi[1] = 12 * unit;
            ri[0] = ri[1] = 24 * unit;
            want = sign_of_difference(smul(pi[0] - ri[0], qi[1] - ri[1]),
                                      smul(pi[1] - ri[1], qi[0] - ri[0]));
            wrong += (rmk_orient2d(p, q, r) != want) ? 1u : 0u;
            wrong += (rmk_orient2d(r, p, q) != want) ? 1u : 0u;
            wrong += (rmk_orient2d(q, r, p) != want) ? 1u : 0u;
            {
                /* the inline filter answers only with the exact sign */
                int f = rmk_orient2d_filter(q[0] - p[0], q[1] - p[1], r[0] - p[0], r[1] - p[1]);
                filter_wrong += (f != 0 && f != want) ? 1u : 0u;
                filter_deferred += f == 0 ? 1u : 0u;
            }
            /* Plain rounding says "collinear" or even the wrong side here. */
            naive_wrong += (naive_orient(p, q, r) != want) ? 1u : 0u;
            naive_flipped += (naive_orient(q, r, p) == -want && want != 0) ? 1u : 0u;
        }
    }
    RMK_CHECK_INT(t, wrong, 0);
    RMK_CHECK(t, naive_wrong > 100u); /* plain rounding gets many of them wrong */
    RMK_CHECK(t, naive_flipped > 0u);  /* some with the opposite sign */
    RMK_CHECK_INT(t, filter_wrong, 0);
    RMK_CHECK(t, filter_deferred > 0u); /* it leaves the hard ones to the exact path */
}

/* rmk_orient2d_filter (the inline first stage that fan walks use): when it
 * answers +1 / -1 that is the exact sign, for the differences to any of
 * the three points (every rotation); near-collinear points it says 0 and
 * leaves them to rmk_orient2d; points in general position it answers. */
static void test_orient2d_filter_is_never_wrong_and_usually_answers(rmk_test *t)
{
    rmk_rng rng;
    unsigned i;
    unsigned wrong = 0u;
    unsigned deferred = 0u;
    unsigned answered = 0u;
    unsigned n = t->quick ? 20000u : 200000u;
    rmk_rng_seed(&rng, 47u);
    for (i = 0u; i < n; i++) {
        int64_t base = (int64_t)1 << (BITS - 1);
        int64_t span = (int64_t)1 << (BITS - 3);
        int64_t p[2], q[2], r[2];
        rmk_real pr[2], qr[2], rr[2];
        const rmk_real *pt[3];
        unsigned k;
        int want;
        p[0] = base - (int64_t)rmk_rng_below(&rng, 1024u);
        p[1] = base - (int64_t)rmk_rng_below(&rng, 1024u);
        q[0] = p[0] - (int64_t)rmk_rng_below(&rng, (uint32_t)span) - 1;
        q[1] = p[1] - (int64_t)rmk_rng_below(&rng, (uint32_t)span) - 1;
        if ((i & 1u) == 0u) { /* near the line through p and q */
            r[0] = p[0] + (q[0] - p[0]) * 2 + (int64_t)rmk_rng_below(&rng, 3u) - 1;
            r[1] = p[1] + (q[1] - p[1]) * 2 + (int64_t)rmk_rng_below(&rng, 3u) - 1;
        } else { /* anywhere */
            r[0] = p[0] - (int64_t)rmk_rng_below(&rng, (uint32_t)span);
            r[1] = p[1] - (int64_t)rmk_rng_below(&rng, (uint32_t)span);
        }
        pr[0] = to_real(p[0]); pr[1] = to_real(p[1]);
        qr[0] = to_real(q[0]); qr[1] = to_real(q[1]);
        rr[0] = to_real(r[0]); rr[1] = to_real(r[1]);
        pt[0] = pr;
        pt[1] = qr;
        pt[2] = rr;
        want = exact_orient(p, q, r);
        for (k = 0u; k < 3u; k++) { /* the three rotations (a, b, c) */
            const rmk_real *a = pt[k];
            const rmk_real *b = pt[(k + 1u) % 3u];
            const rmk_real *c = pt[(k + 2u) % 3u];
            int got = rmk_orient2d_filter(a[0] - c[0], a[1] - c[1], b[0] - c[0], b[1] - c[1]);
            if (got == 0) {
                deferred++;
            } else {
                answered += (i & 1u) != 0u ? 1u : 0u;
                wrong += got != want ? 1u : 0u;
            }
        }
    }
    RMK_CHECK_INT(t, wrong, 0);
    RMK_CHECK(t, deferred > 0u);                 /* the hard ones go to the exact path */
    RMK_CHECK(t, answered > 3u * (n / 2u) * 9u / 10u); /* general position: nearly all */
}

static void test_orient2d_on_simple_cases(rmk_test *t)
{
    const rmk_real a[2] = { 0, 0 }, b[2] = { 1, 0 }, c[2] = { 0, 1 }, d[2] = { 2, 0 };
    RMK_CHECK_INT(t, rmk_orient2d(a, b, c), 1);
    RMK_CHECK_INT(t, rmk_orient2d(a, c, b), -1);
    RMK_CHECK_INT(t, rmk_orient2d(a, b, d), 0);
    RMK_CHECK_INT(t, rmk_orient2d(a, a, c), 0);
    {
        /* Extreme but accepted coordinates stay finite and exact. */
        const rmk_real big = RMK_MESH2_COORD_MAX;
        const rmk_real p[2] = { -big, -big }, q[2] = { big, -big }, r[2] = { big, big };
        const rmk_real s[2] = { 0, 0 };
        RMK_CHECK_INT(t, rmk_orient2d(p, q, r), 1);
        RMK_CHECK_INT(t, rmk_orient2d(p, s, r), 0);
        RMK_CHECK_INT(t, rmk_incircle_certain(p, q, r, s), 1);
    }
}

static int exact_incircle(const int64_t *a, const int64_t *b, const int64_t *c, const int64_t *d)
{
    int64_t adx = a[0] - d[0], ady = a[1] - d[1];
    int64_t bdx = b[0] - d[0], bdy = b[1] - d[1];
    int64_t cdx = c[0] - d[0], cdy = c[1] - d[1];
    int64_t det = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
                  (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                  (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
    return sign64(det);
}

/* Near-cocircular quadruples: integer points near a circle. The certain
 * answer is never wrong, and it does answer for clear cases. */
static void test_incircle_is_never_wrong_and_usually_answers(rmk_test *t)
{
    rmk_rng rng;
    unsigned i;
    unsigned wrong = 0u;
    unsigned answered = 0u;
    unsigned silent = 0u;
    unsigned n = t->quick ? 20000u : 200000u;
    rmk_rng_seed(&rng, 77u);
    for (i = 0u; i < n; i++) {
        int64_t pts[4][2];
        rmk_real rp[4][2];
        unsigned k;
        int64_t r = 200 + (int64_t)rmk_rng_below(&rng, 800u);
        int64_t cx = (int64_t)rmk_rng_below(&rng, 1000u), cy = (int64_t)rmk_rng_below(&rng, 1000u);
        for (k = 0u; k < 4u; k++) {
            /* A point on the circle by a rational parametrisation, rounded. */
            int64_t m = (int64_t)rmk_rng_below(&rng, 64u) - 32;
            int64_t den = m * m + 32 * 32;
            int64_t x = (r * (32 * 32 - m * m)) / den;
            int64_t y = (r * 2 * 32 * m) / den;
            if (k == 3u && (i & 1u) != 0u) {
                x += (int64_t)rmk_rng_below(&rng, 3u) - 1; /* nudge half of the cases */
            }
            pts[k][0] = cx + x;
            pts[k][1] = cy + y;
            rp[k][0] = (rmk_real)pts[k][0];
            rp[k][1] = (rmk_real)pts[k][1];
        }
        if (exact_orient(pts[0], pts[1], pts[2]) <= 0) {
            continue; /* the predicate wants a counter-clockwise triangle */
        }
        {
            int want = exact_incircle(pts[0], pts[1], pts[2], pts[3]);
            int got = rmk_incircle_certain(rp[0], rp[1], rp[2], rp[3]);
            if (got != 0) {
                answered++;
                wrong += (got != want) ? 1u : 0u;
            } else {
                silent++;
            }
        }
    }
    RMK_CHECK_INT(t, wrong, 0);
    RMK_CHECK(t, answered > 0u);
}

/* Clear configurations always get an answer. */
static void test_incircle_answers_clear_cases(rmk_test *t)
{
    const rmk_real a[2] = { 0, 0 }, b[2] = { 1, 0 }, c[2] = { 0, 1 };
    const rmk_real in[2] = { RMK_R(0.4), RMK_R(0.4) }, out[2] = { 2, 2 }, on[2] = { 1, 1 };
    RMK_CHECK_INT(t, rmk_incircle_certain(a, b, c, in), 1);
    RMK_CHECK_INT(t, rmk_incircle_certain(a, b, c, out), -1);
    RMK_CHECK_INT(t, rmk_incircle_certain(a, b, c, on), 0); /* exactly cocircular */
}

void suite_predicates(rmk_test *t)
{
    RMK_TEST_RUN(t, test_orient2d_is_exact_on_nearly_collinear_points);
    RMK_TEST_RUN(t, test_orient2d_is_exact_on_an_ulp_grid);
    RMK_TEST_RUN(t, test_orient2d_filter_is_never_wrong_and_usually_answers);
    RMK_TEST_RUN(t, test_orient2d_on_simple_cases);
    RMK_TEST_RUN(t, test_incircle_is_never_wrong_and_usually_answers);
    RMK_TEST_RUN(t, test_incircle_answers_clear_cases);
}
