/*
 * rmk_test.c - the portable test harness: counting, messages, numbers,
 * and a seeded generator. No libc: output goes through rmk_test_write().
 */
#include "rmk_test.h"

void rmk_test_puts(const char *s) { rmk_test_write(s); }

void rmk_test_putu(uint64_t v)
{
    char buf[24];
    int i = 23;
    buf[i] = '\0';
    do { /* at most 20 digits */
        buf[--i] = (char)('0' + (int)(v % 10u));
        v /= 10u;
    } while (v != 0u && i > 0);
    rmk_test_write(&buf[i]);
}

void rmk_test_puti(int64_t v)
{
    if (v < 0) {
        rmk_test_write("-");
        rmk_test_putu((uint64_t)(-(v + 1)) + 1u);
    } else {
        rmk_test_putu((uint64_t)v);
    }
}

void rmk_test_putx(uint64_t v)
{
    char buf[19];
    int i;
    buf[0] = '0';
    buf[1] = 'x';
    for (i = 0; i < 16; i++) {
        unsigned d = (unsigned)((v >> (60 - 4 * i)) & 0xFu);
        buf[2 + i] = (char)(d < 10u ? '0' + (int)d : 'a' + (int)(d - 10u));
    }
    buf[18] = '\0';
    rmk_test_write(buf);
}

void rmk_test_putd(double v, int digits)
{
    double scale = 1.0;
    double r;
    uint64_t ip;
    uint64_t fp;
    int i;
    if (v != v) {
        rmk_test_write("nan");
        return;
    }
    if (v < 0.0) {
        rmk_test_write("-");
        v = -v;
    }
    if (v > 1.8e19) {
        rmk_test_write("inf-or-huge");
        return;
    }
    if (digits > 15) {
        digits = 15;
    }
    for (i = 0; i < digits; i++) {
        scale *= 10.0;
    }
    r = v * scale + 0.5;
    if (r > 1.8e19) { /* too many digits for the integer part: print it alone */
        rmk_test_putu((uint64_t)v);
        return;
    }
    ip = (uint64_t)(r / scale);
    fp = (uint64_t)r - (uint64_t)((double)ip * scale);
    rmk_test_putu(ip);
    if (digits > 0) {
        char buf[16];
        rmk_test_write(".");
        for (i = digits - 1; i >= 0; i--) {
            buf[i] = (char)('0' + (int)(fp % 10u));
            fp /= 10u;
        }
        buf[digits] = '\0';
        rmk_test_write(buf);
    }
}

static void fail_line(rmk_test *t, const char *file, int line, const char *expr)
{
    rmk_test_write("  FAIL ");
    rmk_test_write(t->test_name != NULL ? t->test_name : "?");
    rmk_test_write(" ");
    rmk_test_write(file);
    rmk_test_write(":");
    rmk_test_puti(line);
    rmk_test_write(": ");
    rmk_test_write(expr);
}

int rmk_test_check(rmk_test *t, int cond, const char *expr, const char *file, int line)
{
    t->checks++;
    if (!cond) {
        t->test_failures++;
        fail_line(t, file, line, expr);
        rmk_test_write("\n");
    }
    return cond;
}

int rmk_test_check_int(rmk_test *t, int64_t got, int64_t want, const char *expr, const char *file,
                       int line)
{
    t->checks++;
    if (got != want) {
        t->test_failures++;
        fail_line(t, file, line, expr);
        rmk_test_write(" (got ");
        rmk_test_puti(got);
        rmk_test_write(", want ");
        rmk_test_puti(want);
        rmk_test_write(")\n");
        return 0;
    }
    return 1;
}

int rmk_test_check_near(rmk_test *t, double got, double want, double tol, const char *expr,
                        const char *file, int line)
{
    double d = got - want;
    int ok;
    if (d < 0.0) {
        d = -d;
    }
    ok = (d <= tol); /* false for NaN */
    t->checks++;
    if (!ok) {
        t->test_failures++;
        fail_line(t, file, line, expr);
        rmk_test_write(" (got ");
        rmk_test_putd(got, 9);
        rmk_test_write(", want ");
        rmk_test_putd(want, 9);
        rmk_test_write(")\n");
    }
    return ok;
}

void rmk_test_run(rmk_test *t, void (*fn)(rmk_test *), const char *name)
{
    t->test_name = name;
    t->test_failures = 0u;
    fn(t);
    if (t->test_failures == 0u) {
        t->passed++;
    } else {
        t->failed++;
        rmk_test_write("FAILED ");
        rmk_test_write(name);
        rmk_test_write("\n");
    }
    t->test_name = NULL;
}

void rmk_test_bits(const char *name, uint32_t hash)
{
    rmk_test_write("bits ");
    rmk_test_write(name);
    rmk_test_write(" ");
    rmk_test_putx((uint64_t)hash);
    rmk_test_write("\n");
}

/* xoshiro128** (Blackman and Vigna), seeded through splitmix32-style mixing. */
static uint32_t rotl(uint32_t x, unsigned k) { return (x << k) | (x >> (32u - k)); }

void rmk_rng_seed(rmk_rng *r, uint32_t seed)
{
    unsigned i;
    uint32_t z = seed;
    for (i = 0u; i < 4u; i++) {
        z += 0x9E3779B9u;
        {
            uint32_t x = z;
            x = (x ^ (x >> 16)) * 0x85EBCA6Bu;
            x = (x ^ (x >> 13)) * 0xC2B2AE35u;
            r->s[i] = x ^ (x >> 16);
        }
    }
    if ((r->s[0] | r->s[1] | r->s[2] | r->s[3]) == 0u) {
        r->s[0] = 1u;
    }
}

uint32_t rmk_rng_u32(rmk_rng *r)
{
    uint32_t result = rotl(r->s[1] * 5u, 7u) * 9u;
    uint32_t t = r->s[1] << 9;
    r->s[2] ^= r->s[0];
    r->s[3] ^= r->s[1];
    r->s[1] ^= r->s[2];
    r->s[0] ^= r->s[3];
    r->s[2] ^= t;
    r->s[3] = rotl(r->s[3], 11u);
    return result;
}

uint32_t rmk_rng_below(rmk_rng *r, uint32_t n)
{
    /* Rejection keeps it uniform; expected < 2 draws, bounded by 64 here. */
    uint32_t limit = (uint32_t)(0u - n) % n; /* 2^32 mod n */
    unsigned tries;
    uint32_t x = rmk_rng_u32(r);
    for (tries = 0u; tries < 64u && x < limit; tries++) {
        x = rmk_rng_u32(r);
    }
    return x % n;
}

double rmk_rng_unit(rmk_rng *r)
{
    return (double)(rmk_rng_u32(r) >> 8) * (1.0 / 16777216.0);
}
