/*
 * rmk_sqrt.c - correctly rounded square roots without an FPU.
 *
 * x = m * 2^e with an integer significand m (the implicit bit included).
 * Choose a shift s so that e - s is even and M = m * 2^s has 2n bits, with
 * n the significand width (24 or 53). Then sqrt(x) = sqrt(M) * 2^((e-s)/2)
 * and q = floor(sqrt(M)) has exactly n bits. The digit-by-digit method finds
 * q one bit per step, two bits of M at a time, keeping the remainder
 * M' - q^2 (< 2q + 1 < 2^(n+1)) so everything fits in 64 bits even for
 * double. Round to nearest: sqrt(M) > q + 1/2 iff rem > q (no ties exist,
 * an integer's root is never a half-integer).
 */
#include "rmk_math.h"

/* floor(sqrt(m * 2^s)) for a significand of n bits (m < 2^n, m >= 2^(n-1)),
 * s in {n-1, n}; *round_up tells whether the exact root is nearer to q+1.
 * Loop bound: exactly n iterations. */
static uint64_t root_digits(uint64_t m, unsigned s, unsigned n, int *round_up)
{
    uint64_t q = 0u;
    uint64_t r = 0u;
    unsigned i;
    /* cppcheck-suppress misra-c2012-14.2 ; count-down idiom over an unsigned counter: exactly n
     * iterations (bound), i = n-1 .. 0 */
    for (i = n; i-- > 0u;) {
        /* Bits 2i+1 and 2i of M = m << s. */
        unsigned j = 2u * i;
        uint64_t pair = 0u;
        if (j + 1u >= s) {
            /* cppcheck-suppress misra-c2012-10.7 ; one bit of the uint64_t m, masked and
             * shifted: no value is lost */
            pair |= ((m >> (j + 1u - s)) & 1u) << 1;
        }
        if (j >= s) {
            /* cppcheck-suppress misra-c2012-10.7 ; one bit of the uint64_t m, masked: no value
             * is lost */
            pair |= (m >> (j - s)) & 1u;
        }
        r = (r << 2) | pair;
        if (r >= ((q << 2) | 1u)) {
            r -= (q << 2) | 1u;
            q = (q << 1) | 1u;
        } else {
            q <<= 1;
        }
    }
    *round_up = r > q;
    return q;
}

float rmk_sqrtf_soft(float x)
{
    /* cppcheck-suppress misra-c2012-19.2 ; IEEE-754 bit access; reading another member is
     * defined in C99 (6.5.2.3, TC3) and needs no memcpy (freestanding) */
    union { float f; uint32_t u; } v;
    uint32_t exp_bits;
    uint64_t m;
    int e;
    unsigned s;
    int up;
    uint64_t q;
    int k;
    v.f = x;
    exp_bits = (v.u >> 23) & 0xFFu;
    if (exp_bits == 0xFFu) {           /* NaN stays NaN; +inf -> +inf; -inf -> NaN */
        if ((v.u & 0x007FFFFFu) != 0u || (v.u >> 31) == 0u) {
            return x;
        }
        v.u = 0x7FC00000u;
        return v.f;
    }
    if ((v.u & 0x7FFFFFFFu) == 0u) {   /* +-0 */
        return x;
    }
    if ((v.u >> 31) != 0u) {           /* negative */
        v.u = 0x7FC00000u;
        return v.f;
    }
    m = v.u & 0x007FFFFFu;
    if (exp_bits == 0u) {              /* subnormal: normalise, at most 23 shifts */
        e = -126 - 23;
        while ((m & 0x00800000u) == 0u) { /* bound: 23 shifts (m != 0) */
            m <<= 1;
            e--;
        }
    } else {
        m |= 0x00800000u;
        e = (int)exp_bits - 127 - 23;
    }
    /* e - s must be even; s = 23 or 24 gives M of 47 or 48 bits. */
    /* cppcheck-suppress misra-c2012-10.6 ; two unsigned constants; the addon types them as
     * unsigned char */
    s = ((e - 23) % 2 == 0) ? 23u : 24u;
    q = root_digits(m, s, 24u, &up);
    k = (e - (int)s) / 2;
    if (up != 0) {
        q++;
        if (q == ((uint64_t)1u << 24)) {         /* carried into a new bit */
            q >>= 1;
            k++;
        }
    }
    /* q in [2^23, 2^24): value q * 2^k; sqrt of a positive float is normal. */
    /* cppcheck-suppress misra-c2012-10.8 ; k + 23 + 127 is the biased exponent of a normal float
     * result, in [1, 254] */
    v.u = ((uint32_t)(k + 23 + 127) << 23) | ((uint32_t)q & 0x007FFFFFu);
    return v.f;
}

double rmk_sqrtd_soft(double x)
{
    /* cppcheck-suppress misra-c2012-19.2 ; IEEE-754 bit access; reading another member is
     * defined in C99 (6.5.2.3, TC3) and needs no memcpy (freestanding) */
    union { double f; uint64_t u; } v;
    uint64_t exp_bits;
    uint64_t m;
    int e;
    unsigned s;
    int up;
    uint64_t q;
    int k;
    const uint64_t frac_mask = 0x000FFFFFFFFFFFFFu;
    const uint64_t implicit = 0x0010000000000000u;
    const uint64_t qnan = 0x7FF8000000000000u;
    v.f = x;
    exp_bits = (v.u >> 52) & 0x7FFu;
    if (exp_bits == 0x7FFu) {
        if ((v.u & frac_mask) != 0u || (v.u >> 63) == 0u) {
            return x;
        }
        v.u = qnan;
        return v.f;
    }
    if ((v.u & 0x7FFFFFFFFFFFFFFFu) == 0u) {
        return x;
    }
    if ((v.u >> 63) != 0u) {
        v.u = qnan;
        return v.f;
    }
    m = v.u & frac_mask;
    if (exp_bits == 0u) {              /* subnormal: at most 52 shifts */
        e = -1022 - 52;
        while ((m & implicit) == 0u) { /* bound: 52 shifts (m != 0) */
            m <<= 1;
            e--;
        }
    } else {
        m |= implicit;
        e = (int)exp_bits - 1023 - 52;
    }
    /* cppcheck-suppress misra-c2012-10.6 ; two unsigned constants; the addon types them as
     * unsigned char */
    s = ((e - 52) % 2 == 0) ? 52u : 53u;
    q = root_digits(m, s, 53u, &up);
    k = (e - (int)s) / 2;
    if (up != 0) {
        q++;
        if (q == ((uint64_t)1u << 53)) {
            q >>= 1;
            k++;
        }
    }
    /* cppcheck-suppress misra-c2012-10.8 ; k + 52 + 1023 is the biased exponent of a normal
     * double result, in [1, 2046] */
    v.u = ((uint64_t)(k + 52 + 1023) << 52) | (q & frac_mask);
    return v.f;
}
