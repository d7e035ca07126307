/* test_sqrt.c - rmk's square roots are correctly rounded, everywhere. */
#include "fixtures.h"

static float f_from(uint32_t u) { union { uint32_t u; float f; } v; v.u = u; return v.f; }
static uint32_t f_bits(float f) { union { uint32_t u; float f; } v; v.f = f; return v.u; }
static double d_from(uint64_t u) { union { uint64_t u; double f; } v; v.u = u; return v.f; }
static uint64_t d_bits(double f) { union { uint64_t u; double f; } v; v.f = f; return v.u; }

/* r is the correctly rounded root of x (positive, finite) iff x lies
 * strictly between the squares of the midpoints to r's neighbours. The
 * midpoints have 25 significant bits, so their squares are exact in double. */
static int float_root_is_correct(float x, float r)
{
    uint32_t rb = f_bits(r);
    double lo = ((double)f_from(rb - 1u) + (double)r) * 0.5;
    double hi = ((double)f_from(rb + 1u) + (double)r) * 0.5;
    double xd = (double)x;
    return lo * lo < xd && xd < hi * hi;
}

static void test_sqrtf_special_values(rmk_test *t)
{
    float inf = f_from(0x7F800000u);
    RMK_CHECK_INT(t, f_bits(rmk_sqrtf_soft(0.0f)), 0);
    RMK_CHECK_INT(t, f_bits(rmk_sqrtf_soft(-0.0f)), 0x80000000u);
    RMK_CHECK_INT(t, f_bits(rmk_sqrtf_soft(inf)), 0x7F800000u);
    RMK_CHECK(t, rmk_sqrtf_soft(-inf) != rmk_sqrtf_soft(-inf)); /* NaN */
    RMK_CHECK(t, rmk_sqrtf_soft(-1.0f) != rmk_sqrtf_soft(-1.0f));
    RMK_CHECK(t, rmk_sqrtf_soft(f_from(0x7FC00001u)) != rmk_sqrtf_soft(f_from(0x7FC00001u)));
    RMK_CHECK(t, rmk_sqrtf_soft(4.0f) == 2.0f);
    RMK_CHECK(t, rmk_sqrtf_soft(0.25f) == 0.5f);
    RMK_CHECK(t, float_root_is_correct(f_from(1u), rmk_sqrtf_soft(f_from(1u))));          /* least subnormal */
    RMK_CHECK(t, float_root_is_correct(f_from(0x007FFFFFu), rmk_sqrtf_soft(f_from(0x007FFFFFu))));
    RMK_CHECK(t, float_root_is_correct(f_from(0x7F7FFFFFu), rmk_sqrtf_soft(f_from(0x7F7FFFFFu)))); /* FLT_MAX */
}

static void test_sqrtf_exact_on_perfect_squares(rmk_test *t)
{
    uint32_t k;
    unsigned bad = 0u;
    for (k = 1u; k <= 4096u; k++) {
        float x = (float)(k * k);
        bad += (rmk_sqrtf_soft(x) != (float)k) ? 1u : 0u;
    }
    RMK_CHECK_INT(t, bad, 0);
}

static void test_sqrtf_correctly_rounded_on_random_inputs(rmk_test *t)
{
    rmk_rng rng;
    unsigned i;
    unsigned bad = 0u;
    unsigned hw_diff = 0u;
    unsigned n = t->quick ? 20000u : 400000u;
    rmk_rng_seed(&rng, 7u);
    for (i = 0u; i < n; i++) {
        uint32_t u = rmk_rng_u32(&rng) & 0x7FFFFFFFu;
        float x;
        float r;
        if (u >= 0x7F800000u) {
            continue;
        }
        x = f_from(u);
        r = rmk_sqrtf_soft(x);
        if (u == 0u) {
            bad += (r != 0.0f) ? 1u : 0u;
            continue;
        }
        bad += float_root_is_correct(x, r) ? 0u : 1u;
        hw_diff += (f_bits(r) != f_bits(rmk_sqrtf(x))) ? 1u : 0u;
    }
    RMK_CHECK_INT(t, bad, 0);
    RMK_CHECK_INT(t, hw_diff, 0); /* rmk_sqrtf (hardware where there is one) agrees */
}

static void test_sqrtd_special_values_and_squares(rmk_test *t)
{
    uint32_t k;
    unsigned bad = 0u;
    RMK_CHECK(t, d_bits(rmk_sqrtd_soft(0.0)) == 0u);
    RMK_CHECK(t, d_bits(rmk_sqrtd_soft(-0.0)) == 0x8000000000000000u);
    RMK_CHECK(t, d_bits(rmk_sqrtd_soft(d_from(0x7FF0000000000000u))) == 0x7FF0000000000000u);
    RMK_CHECK(t, rmk_sqrtd_soft(-2.0) != rmk_sqrtd_soft(-2.0));
    RMK_CHECK(t, rmk_sqrtd_soft(d_from(0xFFF0000000000000u)) != rmk_sqrtd_soft(d_from(0xFFF0000000000000u)));
    for (k = 1u; k <= 4096u; k++) {
        double r = (double)k * 1234567.0;
        bad += (rmk_sqrtd_soft(r * r) != r) ? 1u : 0u;
    }
    RMK_CHECK_INT(t, bad, 0);
    /* The least subnormal: 2^-1074 has root 2^-537 exactly. */
    RMK_CHECK(t, rmk_sqrtd_soft(d_from(1u)) == d_from((uint64_t)(1023 - 537) << 52));
}

/* 128-bit unsigned arithmetic for an exact check of double roots. */
typedef struct u128 { uint64_t hi, lo; } u128;

static u128 mul64(uint64_t a, uint64_t b)
{
    uint64_t a0 = a & 0xFFFFFFFFu, a1 = a >> 32, b0 = b & 0xFFFFFFFFu, b1 = b >> 32;
    uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
    uint64_t mid = (p00 >> 32) + (p01 & 0xFFFFFFFFu) + (p10 & 0xFFFFFFFFu);
    u128 r;
    r.lo = (mid << 32) | (p00 & 0xFFFFFFFFu);
    r.hi = p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
    return r;
}

static u128 shl128(uint64_t x, unsigned s) /* s < 128, x << s must fit */
{
    u128 r;
    if (s == 0u) { r.hi = 0u; r.lo = x; }
    else if (s < 64u) { r.hi = x >> (64u - s); r.lo = x << s; }
    else { r.hi = x << (s - 64u); r.lo = 0u; }
    return r;
}

static int cmp128(u128 a, u128 b)
{
    if (a.hi != b.hi) return a.hi < b.hi ? -1 : 1;
    if (a.lo != b.lo) return a.lo < b.lo ? -1 : 1;
    return 0;
}

/* For positive normal x and r: x = X 2^j, r = R 2^k with 53-bit X, R.
 * r is the correctly rounded root iff (2R-1)^2 < X 2^(j-2k+2) < (2R+1)^2
 * (the squares of the midpoints to r's neighbours, scaled by 2^(2-2k));
 * when R = 2^52 the lower neighbour is half an ulp away: (4R-1)^2 / 4. */
static int double_root_is_correct(double x, double r)
{
    uint64_t xb = d_bits(x), rb = d_bits(r);
    uint64_t X = (xb & 0x000FFFFFFFFFFFFFu) | 0x0010000000000000u;
    uint64_t R = (rb & 0x000FFFFFFFFFFFFFu) | 0x0010000000000000u;
    int j = (int)((xb >> 52) & 0x7FFu) - 1075;
    int k = (int)((rb >> 52) & 0x7FFu) - 1075;
    int s = j - 2 * k + 4; /* compare 4X 2^(j-2k) with the squares of 2(2R+-1) / 2 */
    u128 lhs, lo, hi;
    if (s < 0 || s > 70) {
        return 0;
    }
    lhs = shl128(X, (unsigned)s);          /* X 2^(j-2k+4) */
    hi = mul64(4u * R + 2u, 4u * R + 2u);   /* (2(2R+1))^2 = 4 (2R+1)^2 */
    if (R == 0x0010000000000000u) {
        lo = mul64(4u * R - 1u, 4u * R - 1u);
    } else {
        lo = mul64(4u * R - 2u, 4u * R - 2u);
    }
    return cmp128(lo, lhs) < 0 && cmp128(lhs, hi) < 0;
}

static void test_sqrtd_correctly_rounded_on_random_inputs(rmk_test *t)
{
    rmk_rng rng;
    unsigned i;
    unsigned bad = 0u;
    unsigned hw_diff = 0u;
    unsigned n = t->quick ? 3000u : 200000u;
    rmk_rng_seed(&rng, 11u);
    for (i = 0u; i < n; i++) {
        /* Exponents in [2^-200, 2^200] keep the exact comparison in range. */
        uint64_t frac = ((uint64_t)rmk_rng_u32(&rng) << 20) ^ (uint64_t)rmk_rng_u32(&rng);
        uint64_t ex = 823u + rmk_rng_below(&rng, 400u);
        double x = d_from((ex << 52) | (frac & 0x000FFFFFFFFFFFFFu));
        double r = rmk_sqrtd_soft(x);
        uint64_t rb = d_bits(r);
        bad += double_root_is_correct(x, r) ? 0u : 1u;
        hw_diff += (d_bits(rmk_sqrtd(x)) != rb) ? 1u : 0u;
    }
    RMK_CHECK_INT(t, bad, 0);
    RMK_CHECK_INT(t, hw_diff, 0);
}

void suite_sqrt(rmk_test *t)
{
    RMK_TEST_RUN(t, test_sqrtf_special_values);
    RMK_TEST_RUN(t, test_sqrtf_exact_on_perfect_squares);
    RMK_TEST_RUN(t, test_sqrtf_correctly_rounded_on_random_inputs);
    RMK_TEST_RUN(t, test_sqrtd_special_values_and_squares);
    RMK_TEST_RUN(t, test_sqrtd_correctly_rounded_on_random_inputs);
}
