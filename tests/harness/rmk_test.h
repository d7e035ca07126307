/*
 * rmk_test.h - rmk's own test harness. It runs unchanged on the host and on
 * bare-metal targets: no libc, output through rmk_test_write(), numbers
 * formatted by the harness itself.
 *
 * A test is a function `static void test_name(rmk_test *t)`. A suite is a
 * function `void suite_name(rmk_test *t)` that calls RMK_TEST_RUN(t, fn) for
 * each of its tests; tests/test_main.c lists the suites. A test passes when
 * none of its checks failed. The run ends with the line
 * "N passed, N failed" (N counts tests, not checks).
 */
#ifndef RMK_TEST_H
#define RMK_TEST_H

#include <stdint.h>
#include <stddef.h>

typedef struct rmk_test {
    unsigned passed;        /* tests that passed */
    unsigned failed;        /* tests that failed */
    unsigned checks;        /* checks evaluated, for the summary */
    unsigned test_failures; /* failed checks in the running test */
    const char *test_name;  /* the running test */
    int quick;              /* nonzero on slow targets: tests may run fewer iterations */
} rmk_test;

/* Provided by the platform (tests/host_main.c, targets/common/). */
void rmk_test_write(const char *text);

/* Output helpers (no printf on the targets). */
void rmk_test_puts(const char *s);
void rmk_test_putu(uint64_t v);
void rmk_test_puti(int64_t v);
void rmk_test_putx(uint64_t v);            /* 0x-prefixed hexadecimal */
void rmk_test_putd(double v, int digits);  /* decimal, `digits` after the point */

/* Runs one test and counts it. */
void rmk_test_run(rmk_test *t, void (*fn)(rmk_test *), const char *name);
#define RMK_TEST_RUN(t, fn) rmk_test_run((t), (fn), #fn)

/* Records one check; prints file:line and the expression when it fails.
 * Returns cond so a test can stop early: if (!RMK_CHECK(...)) return; */
int rmk_test_check(rmk_test *t, int cond, const char *expr, const char *file, int line);
#define RMK_CHECK(t, cond) rmk_test_check((t), (cond) ? 1 : 0, #cond, __FILE__, __LINE__)
/* Integer equality that prints both values when it fails. */
int rmk_test_check_int(rmk_test *t, int64_t got, int64_t want, const char *expr,
                       const char *file, int line);
#define RMK_CHECK_INT(t, got, want) \
    rmk_test_check_int((t), (int64_t)(got), (int64_t)(want), #got " == " #want, __FILE__, __LINE__)
/* |got - want| <= tol, printing both when it fails. */
int rmk_test_check_near(rmk_test *t, double got, double want, double tol, const char *expr,
                        const char *file, int line);
#define RMK_CHECK_NEAR(t, got, want, tol) \
    rmk_test_check_near((t), (double)(got), (double)(want), (double)(tol), #got " ~ " #want, \
                        __FILE__, __LINE__)

/* Prints "bits NAME 0x..." for a hash of computed results. `make check`
 * compares these lines between the host and the targets that share a real
 * type (scripts/compare-bits.sh): the same code must give the same bits
 * everywhere, without a hand-copied expected value in the test. */
void rmk_test_bits(const char *name, uint32_t hash);

/* Seeded generator (xoshiro128**-like, 32-bit ops only): the same sequence
 * on every target. */
typedef struct rmk_rng { uint32_t s[4]; } rmk_rng;
void rmk_rng_seed(rmk_rng *r, uint32_t seed);
uint32_t rmk_rng_u32(rmk_rng *r);
uint32_t rmk_rng_below(rmk_rng *r, uint32_t n);   /* uniform in [0, n), n > 0 */
double rmk_rng_unit(rmk_rng *r);                  /* uniform in [0, 1) */

/* Runs every suite, prints the summary line, returns the number of failed
 * tests (0 = all passed). `quick` is passed to the tests. */
int rmk_tests_run(int quick);

#endif /* RMK_TEST_H */
