/* test_arena.c - the arena's contracts: init iff preconditions, alignment,
 * exhaustion, marks, diagnostics. */
#include "fixtures.h"

static void test_init_fails_iff_preconditions_fail(rmk_test *t)
{
    rmk_arena a;
    rmk_arena before;
    unsigned char *buf = fx_arena_buffer();
    a.base = NULL;
    a.size = 123u;
    a.used = 7u;
    a.peak = 9u;
    a.failures = 3u;
    before = a;
    RMK_CHECK_INT(t, rmk_arena_init(NULL, buf, 64u), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_arena_init(&a, NULL, 64u), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_arena_init(&a, buf + 1, 64u), RMK_E_ALIGN);
    RMK_CHECK_INT(t, rmk_arena_init(&a, buf + 4, 64u), RMK_E_ALIGN);
    RMK_CHECK_INT(t, rmk_arena_init(&a, buf, 0u), RMK_E_NOMEM);
    /* A buffer that would wrap the address space (never dereferenced). */
    RMK_CHECK_INT(t, rmk_arena_init(&a, (void *)(~(uintptr_t)0 - 7u), 64u), RMK_E_ARG);
    RMK_CHECK(t, a.size == before.size && a.used == before.used && a.peak == before.peak &&
                 a.failures == before.failures && a.base == before.base);
    RMK_CHECK_INT(t, rmk_arena_init(&a, buf + 8, 1u), RMK_OK);
    RMK_CHECK_INT(t, rmk_arena_init(&a, buf, 64u), RMK_OK);
    RMK_CHECK(t, rmk_arena_used(&a) == 0u && rmk_arena_left(&a) == 64u && rmk_arena_peak(&a) == 0u &&
                 rmk_arena_failures(&a) == 0u);
}

static void test_alloc_honours_alignment(rmk_test *t)
{
    rmk_arena a;
    size_t align;
    RMK_CHECK_INT(t, rmk_arena_init(&a, fx_arena_buffer(), 4096u), RMK_OK);
    for (align = 1u; align <= RMK_ARENA_MAX_ALIGN; align *= 2u) {
        unsigned char *p1 = (unsigned char *)rmk_arena_alloc(&a, 3u, 1u); /* leaves used at 8k */
        unsigned char *p = (unsigned char *)rmk_arena_alloc(&a, 5u, align);
        RMK_CHECK(t, p1 != NULL && p != NULL);
        RMK_CHECK(t, ((uintptr_t)p % align) == 0u);
        RMK_CHECK(t, p >= p1 + 3);
    }
    RMK_CHECK_INT(t, rmk_arena_used(&a) % RMK_ARENA_ALIGN, 0);
}

static void test_alloc_refuses_bad_requests_and_counts_them(rmk_test *t)
{
    rmk_arena a;
    RMK_CHECK_INT(t, rmk_arena_init(&a, fx_arena_buffer(), 256u), RMK_OK);
    RMK_CHECK(t, rmk_arena_alloc(NULL, 8u, 8u) == NULL);
    RMK_CHECK(t, rmk_arena_alloc(&a, 0u, 8u) == NULL);
    RMK_CHECK(t, rmk_arena_alloc(&a, 8u, 0u) == NULL);
    RMK_CHECK(t, rmk_arena_alloc(&a, 8u, 3u) == NULL);
    RMK_CHECK(t, rmk_arena_alloc(&a, 8u, 2u * RMK_ARENA_MAX_ALIGN) == NULL);
    RMK_CHECK(t, rmk_arena_alloc(&a, ~(size_t)0, 8u) == NULL);
    RMK_CHECK(t, rmk_arena_alloc(&a, 257u, 8u) == NULL);
    RMK_CHECK_INT(t, rmk_arena_failures(&a), 6);
    RMK_CHECK_INT(t, rmk_arena_used(&a), 0);
}

static void test_alloc_fills_exactly_and_then_fails(rmk_test *t)
{
    rmk_arena a;
    void *p;
    RMK_CHECK_INT(t, rmk_arena_init(&a, fx_arena_buffer(), 100u), RMK_OK);
    p = rmk_arena_alloc(&a, 96u, 8u);
    RMK_CHECK(t, p == (void *)fx_arena_buffer());
    RMK_CHECK_INT(t, rmk_arena_left(&a), 4);
    RMK_CHECK(t, rmk_arena_alloc(&a, 5u, 1u) == NULL); /* 5 rounds to 8 > 4 */
    RMK_CHECK(t, rmk_arena_alloc(&a, 1u, 1u) == NULL);  /* 1 rounds to 8 too */
    RMK_CHECK_INT(t, rmk_arena_failures(&a), 2);
    RMK_CHECK_INT(t, rmk_arena_used(&a), 96);
    RMK_CHECK_INT(t, rmk_arena_peak(&a), 96);
}

static void test_rollback_returns_every_byte_and_keeps_peak(rmk_test *t)
{
    rmk_arena a;
    size_t m0;
    size_t m1;
    RMK_CHECK_INT(t, rmk_arena_init(&a, fx_arena_buffer(), 1024u), RMK_OK);
    RMK_CHECK(t, rmk_arena_alloc(&a, 16u, 8u) != NULL);
    m0 = rmk_arena_mark(&a);
    RMK_CHECK(t, rmk_arena_alloc(&a, 100u, 8u) != NULL);
    m1 = rmk_arena_mark(&a);
    RMK_CHECK(t, rmk_arena_alloc(&a, 200u, 64u) != NULL);
    RMK_CHECK_INT(t, rmk_arena_rollback(&a, m1 + 8u + 1024u), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_arena_rollback(NULL, 0u), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_arena_rollback(&a, m0), RMK_OK);
    RMK_CHECK_INT(t, rmk_arena_used(&a), 16);
    RMK_CHECK(t, rmk_arena_peak(&a) >= m1 + 200u);
    RMK_CHECK_INT(t, rmk_arena_rollback(&a, m1), RMK_E_ARG); /* beyond used now */
    RMK_CHECK_INT(t, rmk_arena_mark(NULL), 0);
    RMK_CHECK_INT(t, rmk_arena_used(NULL) + rmk_arena_left(NULL) + rmk_arena_peak(NULL) +
                     rmk_arena_failures(NULL), 0);
}

/* Random allocations and rollbacks against a model: blocks never overlap,
 * stay inside the buffer, and every diagnostic matches the model. */
static void test_random_sequence_matches_model(rmk_test *t)
{
    enum { SIZE = 2048, STEPS = 4000 };
    rmk_arena a;
    rmk_rng rng;
    size_t marks[32];
    unsigned char tag[32];
    unsigned char *blocks[32];
    size_t lens[32];
    unsigned depth = 0u;
    unsigned step;
    size_t peak = 0u;
    uint32_t fails = 0u;
    unsigned char *buf = fx_arena_buffer();
    unsigned bad = 0u;
    rmk_rng_seed(&rng, 42u);
    RMK_CHECK_INT(t, rmk_arena_init(&a, buf, SIZE), RMK_OK);
    for (step = 0u; step < (t->quick ? STEPS / 4u : STEPS); step++) {
        uint32_t op = rmk_rng_below(&rng, 3u);
        if (op < 2u && depth < 32u) {
            size_t len = 1u + rmk_rng_below(&rng, 700u);
            size_t align = (size_t)1u << rmk_rng_below(&rng, 7u);
            size_t m = rmk_arena_mark(&a);
            unsigned char *p = (unsigned char *)rmk_arena_alloc(&a, len, align);
            /* Alignment is of the address, not of the offset. */
            uintptr_t addr = (uintptr_t)(buf + m);
            size_t start = m + (size_t)((align - (addr & (align - 1u))) & (align - 1u));
            size_t need = start + ((len + 7u) & ~(size_t)7u);
            if (need <= SIZE) {
                size_t k;
                if (p != buf + start) {
                    bad++;
                    continue;
                }
                marks[depth] = m;
                tag[depth] = (unsigned char)(step & 0xFFu);
                blocks[depth] = p;
                lens[depth] = len;
                for (k = 0u; k < len; k++) {
                    p[k] = tag[depth];
                }
                depth++;
                if (need > peak) {
                    peak = need;
                }
            } else {
                fails++;
                bad += (p != NULL) ? 1u : 0u;
            }
        } else if (depth > 0u) {
            unsigned k = rmk_rng_below(&rng, depth);
            bad += (rmk_arena_rollback(&a, marks[k]) == RMK_OK) ? 0u : 1u;
            depth = k;
        }
        {
            unsigned d;
            for (d = 0u; d < depth; d++) { /* the live blocks keep their bytes */
                size_t k;
                for (k = 0u; k < lens[d]; k++) {
                    bad += (blocks[d][k] != tag[d]) ? 1u : 0u;
                }
            }
        }
        bad += (rmk_arena_peak(&a) != peak) ? 1u : 0u;
        bad += (rmk_arena_failures(&a) != fails) ? 1u : 0u;
        bad += (rmk_arena_used(&a) + rmk_arena_left(&a) != SIZE) ? 1u : 0u;
    }
    RMK_CHECK_INT(t, bad, 0);
    RMK_CHECK(t, fails > 0u); /* the sequence did reach exhaustion */
}

void suite_arena(rmk_test *t)
{
    RMK_TEST_RUN(t, test_init_fails_iff_preconditions_fail);
    RMK_TEST_RUN(t, test_alloc_honours_alignment);
    RMK_TEST_RUN(t, test_alloc_refuses_bad_requests_and_counts_them);
    RMK_TEST_RUN(t, test_alloc_fills_exactly_and_then_fails);
    RMK_TEST_RUN(t, test_rollback_returns_every_byte_and_keeps_peak);
    RMK_TEST_RUN(t, test_random_sequence_matches_model);
}
