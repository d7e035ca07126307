/*
 * meshio_fmt.c - "%.17g" without printf, and a block-buffered writer.
 *
 * A finite double is |x| = m 2^e with an integer m < 2^53. Its 17
 * significant digits are N = round(|x| 10^p), p = 16 - X, X the decimal
 * exponent, i.e. N = round(m 5^p 2^(e+p)): for 0 <= p <= 27 (5^27 < 2^63,
 * so m 5^p < 2^116) that is one exact 128-bit product and a shift with
 * round-half-even on the bits shifted out, which is the rounding printf
 * does on the exact binary value. p in that range means 1e-11 <= |x| <
 * 1e17, where mesh coordinates and sizes live; everything else (and inf,
 * nan, compilers without a 128-bit integer) goes to snprintf. The layout
 * rules are C's for %g with precision 17: exponent form when X < -4 or
 * X >= 17, trailing zeros and a bare decimal point removed.
 */
#include "meshio_fmt.h"

#include <math.h>
#include <string.h>

#define DIGITS 17

/* "00" .. "99": two digits per division. */
static const char pairs[201] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/* The last n digits of v (leading zeros kept) into d[0 .. n-1]. */
static void put_digits(char *d, uint64_t v, int n)
{
    while (n >= 2) { /* bound: n / 2 <= 10 */
        unsigned r = (unsigned)(v % 100u);
        v /= 100u;
        n -= 2;
        d[n] = pairs[2u * r];
        d[n + 1] = pairs[2u * r + 1u];
    }
    if (n == 1) d[0] = (char)('0' + (int)(v % 10u));
}

static size_t fmt_slow(char *buf, double x)
{
    int n = snprintf(buf, MESHIO_FMT_MAX, "%.17g", x);
    return n > 0 ? (size_t)n : 0;
}

#if defined(__SIZEOF_INT128__)
__extension__ typedef unsigned __int128 u128;

/* N = round-half-even(m 5^p 2^s) for 0 <= p <= 27; 0 when out of reach. */
static uint64_t scaled(uint64_t m, int p, int s)
{
    static const uint64_t pow5[28] = {
        1ull, 5ull, 25ull, 125ull,
        625ull, 3125ull, 15625ull, 78125ull,
        390625ull, 1953125ull, 9765625ull, 48828125ull,
        244140625ull, 1220703125ull, 6103515625ull, 30517578125ull,
        152587890625ull, 762939453125ull, 3814697265625ull, 19073486328125ull,
        95367431640625ull, 476837158203125ull, 2384185791015625ull, 11920928955078125ull,
        59604644775390625ull, 298023223876953125ull, 1490116119384765625ull, 7450580596923828125ull,
    };
    u128 a = (u128)m * pow5[p];
    if (s >= 0) {
        if (s > 60) return 0;
        return (uint64_t)(a << s);
    }
    {
        int sh = -s;
        u128 q, r, half;
        if (sh >= 127) return 0;
        q = a >> sh;
        r = a - (q << sh);
        half = (u128)1 << (sh - 1);
        if (r > half || (r == half && (q & 1u) != 0u)) q++;
        return (uint64_t)q;
    }
}
#endif

size_t meshio_fmt_g17(char *buf, double x)
{
#if defined(__SIZEOF_INT128__)
    static const uint64_t lo = 10000000000000000ull, hi = 100000000000000000ull; /* 10^16, 10^17 */
    uint64_t bits, frac, m, n;
    int neg, ex, e, k, X, p, i, len, last;
    char d[DIGITS];
    char *o = buf;
    if (!isfinite(x)) return fmt_slow(buf, x);
    memcpy(&bits, &x, sizeof bits);
    neg = (int)(bits >> 63);
    ex = (int)((bits >> 52) & 0x7ffu);
    frac = bits & ((1ull << 52) - 1u);
    if (ex == 0 && frac == 0) {
        if (neg) *o++ = '-';
        *o++ = '0';
        *o = '\0';
        return (size_t)(o - buf);
    }
    if (ex == 0) return fmt_slow(buf, x); /* subnormal: far below 1e-11 */
    m = frac | (1ull << 52);
    e = ex - 1075;
    /* floor(log10 |x|) is X or X + 1 for X = floor(log10 2^(52 + e)). */
    k = 52 + e;
    X = (int)floor((double)k * 0.30102999566398119521);
    p = DIGITS - 1 - X;
    if (p < 0 || p > 27) return fmt_slow(buf, x);
    n = scaled(m, p, e + p);
    if (n >= hi) { /* the value or its rounding reached 10^(X+1) */
        X++;
        p--;
        if (p < 0) return fmt_slow(buf, x);
        n = scaled(m, p, e + p);
    }
    if (n < lo || n >= hi) return fmt_slow(buf, x); /* cannot happen; stay exact anyway */
    put_digits(d, n, DIGITS);
    last = DIGITS - 1; /* the last digit kept: trailing zeros go */
    while (last > 0 && d[last] == '0') last--; /* bound: 16 */
    if (neg) *o++ = '-';
    if (X < -4 || X >= DIGITS) {
        *o++ = d[0];
        if (last > 0) {
            *o++ = '.';
            for (i = 1; i <= last; i++) *o++ = d[i]; /* bound: 16 */
        }
        *o++ = 'e';
        *o++ = X < 0 ? '-' : '+';
        len = X < 0 ? -X : X;
        if (len >= 100) *o++ = (char)('0' + len / 100);
        *o++ = (char)('0' + len / 10 % 10);
        *o++ = (char)('0' + len % 10);
    } else if (X >= 0) {
        for (i = 0; i <= X; i++) *o++ = d[i]; /* bound: X + 1 <= 17 */
        if (last > X) {
            *o++ = '.';
            for (i = X + 1; i <= last; i++) *o++ = d[i]; /* bound: 16 */
        }
    } else {
        *o++ = '0';
        *o++ = '.';
        for (i = 0; i < -X - 1; i++) *o++ = '0'; /* bound: 3 */
        for (i = 0; i <= last; i++) *o++ = d[i]; /* bound: 17 */
    }
    *o = '\0';
    return (size_t)(o - buf);
#else
    return fmt_slow(buf, x);
#endif
}

size_t meshio_fmt_u64(char *buf, uint64_t v)
{
    int n = 1;
    uint64_t t = v;
    while (t >= 10u) { /* bound: 20 digits */
        t /= 10u;
        n++;
    }
    put_digits(buf, v, n);
    buf[n] = '\0';
    return (size_t)n;
}

size_t meshio_fmt_i64(char *buf, int64_t v)
{
    if (v < 0) {
        buf[0] = '-';
        return 1 + meshio_fmt_u64(buf + 1, (uint64_t)0 - (uint64_t)v);
    }
    return meshio_fmt_u64(buf, (uint64_t)v);
}

void meshio_out_init(meshio_out *o, FILE *f)
{
    o->f = f;
    o->n = 0;
    o->bad = 0;
}

static void out_drain(meshio_out *o)
{
    if (o->n > 0 && fwrite(o->buf, 1, o->n, o->f) != o->n) o->bad = 1;
    o->n = 0;
}

/* Room for one number (or a short string) without a drain in between. */
static char *out_room(meshio_out *o, size_t len)
{
    if (o->n + len > sizeof o->buf) out_drain(o);
    return o->buf + o->n;
}

void meshio_out_str(meshio_out *o, const char *s)
{
    size_t len = strlen(s);
    if (len > sizeof o->buf / 2) {
        out_drain(o);
        if (fwrite(s, 1, len, o->f) != len) o->bad = 1;
        return;
    }
    memcpy(out_room(o, len), s, len);
    o->n += len;
}

void meshio_out_char(meshio_out *o, char c)
{
    *out_room(o, 1) = c;
    o->n++;
}

void meshio_out_g17(meshio_out *o, double x)
{
    o->n += meshio_fmt_g17(out_room(o, MESHIO_FMT_MAX), x);
}

void meshio_out_u64(meshio_out *o, uint64_t v)
{
    o->n += meshio_fmt_u64(out_room(o, MESHIO_FMT_MAX), v);
}

void meshio_out_i64(meshio_out *o, int64_t v)
{
    o->n += meshio_fmt_i64(out_room(o, MESHIO_FMT_MAX), v);
}

void meshio_out_xy0(meshio_out *o, double x, double y)
{
    meshio_out_g17(o, x);
    meshio_out_char(o, ' ');
    meshio_out_g17(o, y);
    meshio_out_str(o, " 0\n");
}

int meshio_out_flush(meshio_out *o)
{
    out_drain(o);
    return o->bad ? -1 : 0;
}
