/*
 * test_fmt.c - tools/meshio_fmt.c: meshio_fmt_g17 must give exactly what
 * printf("%.17g") gives (the writers' files stay byte for byte and read
 * back to the same doubles), the integer formatters what "%llu"/"%lld"
 * give, and meshio_out must write every byte in order across its block
 * boundary. The reference is the C library's snprintf.
 */
#include "kmesh.h"
#include "meshio_fmt.h"
#include "tt_util.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* xorshift64: a fixed sequence, so a failure is reproducible. */
static uint64_t next_u64(uint64_t *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    return *s;
}

static int same_as_printf(rmk_test *t, double x)
{
    char got[MESHIO_FMT_MAX], want[64];
    size_t n = meshio_fmt_g17(got, x);
    snprintf(want, sizeof want, "%.17g", x);
    if (strcmp(got, want) != 0 || n != strlen(want)) {
        rmk_test_puts(got);
        rmk_test_puts(want);
        return RMK_CHECK(t, strcmp(got, want) == 0 && n == strlen(want));
    }
    return 1;
}

/* Edges of the fast path and of the %g layout: exact powers of ten and
 * their neighbours, the exponent-form switch at 1e-5 and 1e17, halfway
 * cases of the 17th digit, signed zeros, subnormals, inf and nan. */
static void test_g17_special_values(rmk_test *t)
{
    static const double v[] = {
        0.0, -0.0, 1.0, -1.0, 0.5, 0.1, 0.2, 0.3, 2.5, 1e-4, 9.9999999999999991e-5, 1e-5, 1e-11, 1e-12,
        1e16, 1e17, 99999999999999984.0, 123456789012345678.0, 0.30000000000000004, 1.0 / 3.0, 2.0 / 3.0,
        4.9406564584124654e-324, 2.2250738585072014e-308, 1.7976931348623157e308, 1e300, -1e-300,
        9007199254740993.0, 4503599627370497.5, 0.012499999999999999, 0.0125, 1e-7};
    size_t i;
    int ok = 1;
    for (i = 0; i < sizeof v / sizeof v[0] && ok; i++) {
        ok = same_as_printf(t, v[i]) && same_as_printf(t, -v[i]) && same_as_printf(t, nextafter(v[i], 1e308)) &&
             same_as_printf(t, nextafter(v[i], -1e308));
    }
    if (ok) ok = same_as_printf(t, INFINITY) && same_as_printf(t, -INFINITY) && same_as_printf(t, NAN);
    RMK_CHECK(t, ok);
}

/* Random bit patterns (every exponent), uniform values in [-1, 1] like
 * mesh coordinates, and short decimals like hand-written input. */
static void test_g17_random_values(rmk_test *t)
{
    uint64_t s = 0x9E3779B97F4A7C15ull;
    long i, bad = 0;
    for (i = 0; i < 300000 && bad == 0; i++) {
        uint64_t r = next_u64(&s);
        double x;
        switch (i % 3) {
        case 0: memcpy(&x, &r, sizeof x); break;
        case 1: x = (double)(r >> 11) / 9007199254740992.0 * 2.0 - 1.0; break;
        default: x = (double)(int64_t)(r % 2000001u) / 1000.0 - 1000.0; break;
        }
        if (!same_as_printf(t, x)) bad++;
    }
    RMK_CHECK_INT(t, bad, 0);
}

static void test_integers(rmk_test *t)
{
    static const int64_t v[] = {0, 1, -1, 9, 10, -10, 1234567, INT64_MAX, INT64_MIN, -999999999999LL};
    char got[MESHIO_FMT_MAX], want[64];
    size_t i;
    for (i = 0; i < sizeof v / sizeof v[0]; i++) {
        meshio_fmt_i64(got, v[i]);
        snprintf(want, sizeof want, "%lld", (long long)v[i]);
        if (!RMK_CHECK(t, strcmp(got, want) == 0)) rmk_test_puts(got);
        meshio_fmt_u64(got, (uint64_t)v[i]);
        snprintf(want, sizeof want, "%llu", (unsigned long long)(uint64_t)v[i]);
        if (!RMK_CHECK(t, strcmp(got, want) == 0)) rmk_test_puts(got);
    }
}

/* More than three blocks of numbers and a string longer than half a
 * block: the file must hold the same text as one long snprintf would. */
static void test_out_blocks(rmk_test *t)
{
    const char *path = tt_tmp("fmt_out.txt");
    size_t cap = 4u << 20, len = 0, i;
    char *want = malloc(cap), *big = malloc(50000), *got;
    meshio_out *o = malloc(sizeof *o);
    FILE *f = fopen(path, "w");
    if (!RMK_CHECK(t, want != NULL && big != NULL && o != NULL && f != NULL)) goto done;
    memset(big, 'x', 49999);
    big[49999] = '\0';
    meshio_out_init(o, f);
    for (i = 0; i < 20000; i++) {
        double x = (double)i * 0.7071067811865476 - 3000.0;
        meshio_out_u64(o, i);
        meshio_out_char(o, ' ');
        meshio_out_g17(o, x);
        meshio_out_str(o, i == 9000 ? big : "\n");
        len += (size_t)snprintf(want + len, cap - len, "%zu %.17g%s", i, x, i == 9000 ? big : "\n");
    }
    RMK_CHECK_INT(t, meshio_out_flush(o), 0);
    fclose(f);
    f = NULL;
    got = tt_slurp(path);
    if (RMK_CHECK(t, got != NULL)) {
        RMK_CHECK_INT(t, strlen(got), len);
        RMK_CHECK(t, strcmp(got, want) == 0);
        free(got);
    }
done:
    if (f != NULL) fclose(f);
    free(want);
    free(big);
    free(o);
}

/* The tool's arenas (kmesh.c tool_arena_alloc): from 8 MiB up aligned to
 * 2 MiB (the huge-page path), below that malloc's, both usable to the
 * last byte and freed with free(). */
static void test_arena_alloc(rmk_test *t)
{
    static const size_t sizes[3] = {4096u, (size_t)8 << 20, ((size_t)20 << 20) + 12345u};
    size_t i;
    for (i = 0; i < 3; i++) {
        unsigned char *p = tool_arena_alloc(sizes[i]);
        if (!RMK_CHECK(t, p != NULL)) continue;
        if (sizes[i] >= ((size_t)8 << 20)) RMK_CHECK_INT(t, (uint64_t)((uintptr_t)p % ((uintptr_t)2 << 20)), 0);
        RMK_CHECK_INT(t, (uint64_t)((uintptr_t)p % 16u), 0);
        p[0] = 1u;
        p[sizes[i] - 1u] = 2u;
        RMK_CHECK(t, p[0] == 1u && p[sizes[i] - 1u] == 2u);
        free(p);
    }
}

void suite_tools_fmt(rmk_test *t)
{
    RMK_TEST_RUN(t, test_g17_special_values);
    RMK_TEST_RUN(t, test_g17_random_values);
    RMK_TEST_RUN(t, test_integers);
    RMK_TEST_RUN(t, test_out_blocks);
    RMK_TEST_RUN(t, test_arena_alloc);
}
