/*
 * bench_target.c - instruction counter and JSON output of the target-side
 * benchmarks (see bench_target.h and docs/targets.md).
 */
#include <stddef.h>
#include "bench_target.h"
#include "rmk_config.h"
#include "rmk_port.h"
#include "semihost.h"

enum { BENCH_SRC_NONE = 0, BENCH_SRC_EXACT = 1, BENCH_SRC_PORT = 2 };

static uint32_t bench_src;
static uint32_t bench_overhead; /* instructions of an empty start/stop pair */
static unsigned bench_nfail;
static int bench_edge_error; /* Cortex-M: an edge search saw an impossible pattern */
static int bench_exact_ok;   /* the self-check of bench_counter_init() passed */

/* ------------------------------------------------------------------ spin */
#if defined(__arm__)
__asm__(
    "    .section .text.bench_spin, \"ax\", %progbits\n"
    "    .global bench_spin\n"
    "    .type bench_spin, %function\n"
    "    .thumb_func\n"
    "bench_spin:\n"
    "1:  subs r0, r0, #1\n"
    "    bne 1b\n"
    "    bx lr\n"
    "    .size bench_spin, . - bench_spin\n"
    "    .text\n");
#elif defined(__riscv)
__asm__(
    "    .section .text.bench_spin, \"ax\", @progbits\n"
    "    .global bench_spin\n"
    "    .type bench_spin, @function\n"
    "bench_spin:\n"
    "1:  addi a0, a0, -1\n"
    "    bnez a0, 1b\n"
    "    ret\n"
    "    .size bench_spin, . - bench_spin\n"
    "    .text\n");
#else
#error "bench_target.c: unknown architecture"
#endif

/* ------------------------------------------------------- the raw counter */
#if defined(__riscv)

/* minstret: under -icount QEMU derives it from the instruction count, so
 * it advances by exactly one per instruction. */
static uint32_t bench_rv_instret(void)
{
    uint32_t c;
    __asm__ volatile(".option push\n\t.option arch, +zicsr\n\tcsrr %0, minstret\n\t.option pop"
                     : "=r"(c));
    return c;
}

static uint32_t bench_t0;

static int bench_raw_init(void)
{
    uint32_t a = bench_rv_instret();
    bench_spin(100u);
    return bench_rv_instret() != a ? BENCH_SRC_EXACT : BENCH_SRC_PORT;
}

__attribute__((noinline)) static void bench_exact_start(void)
{
    bench_t0 = bench_rv_instret();
}

__attribute__((noinline)) static uint32_t bench_exact_stop(void)
{
    uint32_t t1 = bench_rv_instret();
    return t1 - bench_t0;
}

#define BENCH_PORT_FACTOR 1u /* rmk_port_cycles = mcycle = instructions */
#define BENCH_EXACT_NAME "minstret"

#elif defined(__arm__)

/* CMSDK APB timer 0 of the MPS2 boards (AN385, AN386, AN500): 32-bit down
 * counter on the 25 MHz peripheral clock. */
#define BENCH_TIMER0_CTRL (*(volatile uint32_t *)0x40000000u)
#define BENCH_TIMER0_VALUE (*(volatile uint32_t *)0x40000004u)
#define BENCH_TIMER0_RELOAD (*(volatile uint32_t *)0x40000008u)
#define BENCH_TICK 40u /* instructions per tick under -icount shift=0 */

/* What one edge search saw: k = loop iterations, s[0] = the timer value
 * just after the edge, s[1..4] = four reads one instruction apart around
 * the following edge. */
typedef struct bench_cm_edge {
    uint32_t k;
    uint32_t s[5];
} bench_cm_edge;

void bench_cm_edge_find(const volatile uint32_t *value, bench_cm_edge *out);

/* Instruction numbers relative to the entry `a` (each instruction, 16- or
 * 32-bit, executed or skipped, counts one under -icount):
 *   a+0 push, a+1 first read v0, a+2 k = 0,
 *   loop j = 0, 1, ...: read at a+3+4j, k++, cmp, beq.
 * The loop leaves after the read at i = a + 4k - 1 that first differs from
 * v0, so the edge E (the first instruction whose read shows the new value)
 * is in [i - 3, i]. The next edge is E + 40 in [i + 37, i + 40]: after
 * 33 nops, four reads sit exactly at i+37 .. i+40. If e of them still show
 * s[0], E + 40 = i + 37 + e, so E = a + 4k - 4 + e, and the search returns
 * a fixed number of instructions after i = E + 3 - e. */
__asm__(
    "    .section .text.bench_cm_edge_find, \"ax\", %progbits\n"
    "    .global bench_cm_edge_find\n"
    "    .type bench_cm_edge_find, %function\n"
    "    .thumb_func\n"
    "bench_cm_edge_find:\n"
    "    push {r4-r7}\n"
    "    ldr r2, [r0]\n"
    "    movs r3, #0\n"
    "1:  ldr r4, [r0]\n"
    "    adds r3, r3, #1\n"
    "    cmp r4, r2\n"
    "    beq 1b\n"
    "    .rept 33\n"
    "    nop\n"
    "    .endr\n"
    "    ldr r5, [r0]\n"
    "    ldr r6, [r0]\n"
    "    ldr r7, [r0]\n"
    "    ldr r2, [r0]\n"
    "    str r3, [r1, #0]\n"
    "    str r4, [r1, #4]\n"
    "    str r5, [r1, #8]\n"
    "    str r6, [r1, #12]\n"
    "    str r7, [r1, #16]\n"
    "    str r2, [r1, #20]\n"
    "    pop {r4-r7}\n"
    "    bx lr\n"
    "    .size bench_cm_edge_find, . - bench_cm_edge_find\n"
    "    .text\n");

static bench_cm_edge bench_e0, bench_e1;

/* Checks the four fine reads (s[0]...s[0], then s[0]-1...: the edge must
 * fall inside them) and returns e, the number still showing s[0]. */
static uint32_t bench_cm_edge_fine(const bench_cm_edge *e)
{
    uint32_t n = 0u;
    unsigned i;
    for (i = 1u; i < 5u; i++) {
        if (e->s[i] == e->s[0]) {
            if (n + 1u != i) {
                bench_edge_error = 1; /* s[0] after s[0]-1 */
            }
            n++;
        } else if (e->s[i] != e->s[0] - 1u) {
            bench_edge_error = 1;
        }
    }
    if (n == 4u || e->k == 0u) {
        bench_edge_error = 1;
    }
    return n;
}

static int bench_raw_init(void)
{
    uint32_t a;
    BENCH_TIMER0_CTRL = 0u;
    BENCH_TIMER0_RELOAD = 0xFFFFFFFFu;
    BENCH_TIMER0_VALUE = 0xFFFFFFFFu;
    BENCH_TIMER0_CTRL = 1u; /* enable, system clock, no interrupt */
    a = BENCH_TIMER0_VALUE;
    bench_spin(200u);
    return BENCH_TIMER0_VALUE != a ? BENCH_SRC_EXACT : BENCH_SRC_PORT;
}

__attribute__((noinline)) static void bench_exact_start(void)
{
    bench_cm_edge_find(&BENCH_TIMER0_VALUE, &bench_e0);
}

__attribute__((noinline)) static uint32_t bench_exact_stop(void)
{
    uint32_t ticks, ret0, entry1;
    bench_cm_edge_find(&BENCH_TIMER0_VALUE, &bench_e1);
    /* With E0, E1 the two edges (E1 - E0 = 40 ticks; the timer counts
     * down): the first search returns at E0 + 3 - e0 + const, the second
     * was entered at E1 - (4 k1 - 4 + e1). Their difference, up to the
     * constant that bench_overhead removes: */
    ticks = bench_e0.s[0] - bench_e1.s[0];
    ret0 = 3u - bench_cm_edge_fine(&bench_e0);
    entry1 = BENCH_TICK * ticks - (4u * bench_e1.k - 4u + bench_cm_edge_fine(&bench_e1));
    return entry1 - ret0;
}

#define BENCH_PORT_FACTOR 40u /* SysTick (no DWT in QEMU) at 25 MHz */
#define BENCH_EXACT_NAME "cmsdk-timer0-edge"

#endif

/* Fallback: the port's cycle counter times the documented factor. */
static uint32_t bench_p0;

__attribute__((noinline)) static void bench_port_start(void)
{
    bench_p0 = rmk_port_cycles();
}

__attribute__((noinline)) static uint32_t bench_port_stop(void)
{
    uint32_t p1 = rmk_port_cycles();
    return BENCH_PORT_FACTOR * (p1 - bench_p0);
}

/* ------------------------------------------------------------ public API */
/* noinline: the self-check below must call them exactly as a benchmark in
 * another file does, so that the overhead it measures is the same. */
__attribute__((noinline)) void bench_start(void)
{
    if (bench_src == BENCH_SRC_EXACT) {
        bench_exact_start();
    } else {
        bench_port_start();
    }
}

__attribute__((noinline)) uint32_t bench_stop(void)
{
    uint32_t n = bench_src == BENCH_SRC_EXACT ? bench_exact_stop() : bench_port_stop();
    return n - bench_overhead;
}

uint32_t bench_port_factor(void)
{
    return BENCH_PORT_FACTOR;
}

const char *bench_counter_name(void)
{
    return bench_src == BENCH_SRC_EXACT ? BENCH_EXACT_NAME : "port-cycles";
}

int bench_counter_exact(void)
{
    return bench_exact_ok && !bench_edge_error;
}

/* Measures bench_spin(n); the result is 2n + 1 + the call's own set-up. */
__attribute__((noinline)) static uint32_t bench_measure_spin(uint32_t n)
{
    bench_start();
    bench_spin(n);
    return bench_stop();
}

int bench_counter_init(void)
{
    uint32_t o, base, n, m, p;
    int ok = 1;
    (void)rmk_port_cycles(); /* let the port pick and start its source */
    bench_src = (uint32_t)bench_raw_init();
    bench_overhead = 0u;
    bench_start();
    o = bench_stop();
    /* An empty pair must cost the same every time (exact counter). */
    for (n = 0u; n < 8u; n++) {
        bench_start();
        if (bench_stop() != o) {
            ok = 0;
        }
    }
    bench_overhead = o;
    /* bench_spin(n) for 41 consecutive n (every phase of a 40-instruction
     * tick) must cost exactly 2 instructions more per step. */
    base = bench_measure_spin(1000u);
    for (n = 1u; n <= 41u; n++) {
        m = bench_measure_spin(1000u + n);
        if (m != base + 2u * n) {
            ok = 0;
        }
    }
    if (bench_edge_error || bench_src != BENCH_SRC_EXACT) {
        ok = 0;
    }
    bench_exact_ok = ok;
    /* The port's counter, for comparison. */
    p = rmk_port_cycles();
    bench_spin(100000u);
    p = BENCH_PORT_FACTOR * (rmk_port_cycles() - p);

    bench_json_begin("counter");
    bench_json_bool("exact", ok);
    bench_json_u32("overhead_instr", o);
    bench_json_u32("spin1000_instr", base);
    bench_json_u32("spin100000_port_cycles_instr", p);
    bench_json_u32("port_cycles_factor", BENCH_PORT_FACTOR);
    bench_json_end();
    if (bench_src != BENCH_SRC_EXACT) {
        /* No exact counter: the figures are port cycles x factor, within
         * +-BENCH_PORT_FACTOR of the truth; reported, not a failure. */
        return 0;
    }
    if (!ok) {
        bench_fail("counter", "the instruction counter failed its self-check");
        return -1;
    }
    return 0;
}

/* ------------------------------------------------------------------ JSON */
#define BENCH_LINE_MAX 1024u
static char bench_line[BENCH_LINE_MAX];
static size_t bench_len;
static int bench_first;

static void bench_put(const char *s)
{
    while (*s != '\0' && bench_len + 2u < BENCH_LINE_MAX) {
        bench_line[bench_len++] = *s++;
    }
    bench_line[bench_len] = '\0';
}

static void bench_put_u64(uint64_t v)
{
    char buf[21];
    unsigned i = 20u;
    buf[20] = '\0';
    do {
        buf[--i] = (char)('0' + (int)(v % 10u));
        v /= 10u;
    } while (v != 0u && i > 0u);
    bench_put(&buf[i]);
}

static void bench_key(const char *key)
{
    bench_put(bench_first ? "\"" : ",\"");
    bench_first = 0;
    bench_put(key);
    bench_put("\":");
}

void bench_json_str(const char *key, const char *value)
{
    bench_key(key);
    bench_put("\"");
    bench_put(value);
    bench_put("\"");
}

void bench_json_u32(const char *key, uint32_t value)
{
    bench_key(key);
    bench_put_u64(value);
}

void bench_json_bool(const char *key, int value)
{
    bench_key(key);
    bench_put(value ? "true" : "false");
}

void bench_json_ratio(const char *key, uint64_t num, uint64_t den)
{
    uint64_t q;
    bench_key(key);
    if (den == 0u) {
        bench_put("null");
        return;
    }
    q = (num * 100u + den / 2u) / den;
    bench_put_u64(q / 100u);
    bench_put(q % 100u < 10u ? ".0" : ".");
    bench_put_u64(q % 100u);
}

void bench_json_begin(const char *bench)
{
    bench_len = 0u;
    bench_line[0] = '\0';
    bench_first = 1;
    bench_put("{");
    bench_json_str("bench", bench);
    bench_json_str("target", BENCH_TARGET);
    bench_json_str("real", RMK_REAL_NAME);
    bench_json_u32("index_bits", RMK_INDEX_BITS);
    bench_json_str("counter", bench_counter_name());
}

void bench_json_end(void)
{
    bench_put("}");
    bench_line[bench_len++] = '\n';
    bench_line[bench_len] = '\0';
    rmk_target_write0(bench_line);
    bench_len = 0u;
}

void bench_fail(const char *bench, const char *what)
{
    bench_nfail++;
    bench_json_begin(bench);
    bench_json_str("error", what);
    bench_json_end();
}

unsigned bench_failures(void)
{
    return bench_nfail;
}

static rmk_real grid_jitter(uint32_t *seed)
{
    *seed = *seed * 1103515245u + 12345u;
    return ((rmk_real)((*seed >> 8) & 0xffffu) / RMK_R(65536.0) * RMK_R(2.0) - RMK_R(1.0)) *
           RMK_R(0.25);
}

void bench_jittered_grid(uint32_t n, uint32_t seed, rmk_real *xy, rmk_index *tri)
{
    uint32_t i, j, t = 0u;
    for (j = 0u; j <= n; j++) { /* (n+1)^2 vertices */
        for (i = 0u; i <= n; i++) {
            uint32_t v = j * (n + 1u) + i;
            rmk_real x = (rmk_real)i;
            rmk_real y = (rmk_real)j;
            if (i > 0u && i < n && j > 0u && j < n) {
                x += grid_jitter(&seed);
                y += grid_jitter(&seed);
            }
            xy[2u * v] = x / (rmk_real)n;
            xy[2u * v + 1u] = y / (rmk_real)n;
        }
    }
    for (j = 0u; j < n; j++) { /* n^2 cells, two triangles each */
        for (i = 0u; i < n; i++) {
            rmk_index a = (rmk_index)(j * (n + 1u) + i), b = (rmk_index)(a + 1u);
            rmk_index c = (rmk_index)(a + n + 1u), d = (rmk_index)(c + 1u);
            rmk_index *p = &tri[3u * t];
            if (((i + j) & 1u) == 0u) {
                p[0] = a; p[1] = b; p[2] = d;
                p[3] = a; p[4] = d; p[5] = c;
            } else {
                p[0] = a; p[1] = b; p[2] = c;
                p[3] = b; p[4] = d; p[5] = c;
            }
            t += 2u;
        }
    }
}
