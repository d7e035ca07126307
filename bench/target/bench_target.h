/*
 * bench_target.h - the target-side benchmark harness (QEMU, -icount shift=0).
 *
 * A benchmark is one file bench/target/bench_<name>_target.c that defines
 *     void bench_<name>(void);
 * mk/bench.mk finds the file by its name and lists it in the generated
 * bench_list.h; bench_main.c runs every listed benchmark in name order.
 * A benchmark measures with bench_start()/bench_stop(), prints one JSON
 * object per line with bench_json_*(), and reports a failure with
 * bench_fail() (the run then exits non-zero). See docs/targets.md,
 * "Benchmarks on targets".
 *
 * Instruction counter (bench_start/bench_stop):
 *   rv32imac  minstret (csrr), which QEMU under -icount counts exactly;
 *   Cortex-M  CMSDK APB timer 0 of the MPS2 board (0x40000000, 32-bit down
 *             counter, 25 MHz = one tick per 40 instructions under
 *             -icount shift=0). Start and stop each wait for the next tick
 *             edge and locate it to the instruction with four back-to-back
 *             reads, so the count is exact, not a multiple of 40.
 * The fixed cost of a bench_start()/bench_stop() pair is measured once and
 * subtracted: what remains is the instructions executed between the return
 * of bench_start() and the call of bench_stop() (the measured call, its
 * argument set-up and the handling of its result).
 */
#ifndef RMK_BENCH_TARGET_H
#define RMK_BENCH_TARGET_H

#include <stdint.h>
#include "rmk_config.h"

/* The target's name, set per target by mk/bench.mk. */
#ifndef BENCH_TARGET
#define BENCH_TARGET "unknown"
#endif

/* ---- instruction counter ---- */

/* Sets the counter up, measures the overhead of a start/stop pair, checks
 * exactness (bench_spin() for 41 consecutive lengths must cost exactly 2
 * more per step) and prints the "counter" JSON line; main() calls it once.
 * Returns -1 if the exact counter failed that check (no benchmark runs),
 * else 0 (also with the port-cycles fallback, which is not exact). */
int bench_counter_init(void);
/* Instructions per count of rmk_port_cycles() (BENCH_PORT_FACTOR: 1 where
 * the port reads an instruction counter, 40 for the cortex-m port's
 * SysTick under QEMU -icount shift=0). */
uint32_t bench_port_factor(void);
/* "minstret", "cmsdk-timer0-edge" or "port-cycles" (fallback, not exact). */
const char *bench_counter_name(void);
/* 1 if counts are exact instruction counts. */
int bench_counter_exact(void);

/* Starts a measurement. */
void bench_start(void);
/* Instructions since bench_start() returned (overhead subtracted). */
uint32_t bench_stop(void);

/* ---- JSON output: one object per line, written with one semihosting call ---- */

/* Starts the object: {"bench":"<bench>","target":"<t>","real":"float",
 * "index_bits":16,"counter":"...". */
void bench_json_begin(const char *bench);
void bench_json_str(const char *key, const char *value);
void bench_json_u32(const char *key, uint32_t value);
void bench_json_bool(const char *key, int value);
/* num / den with two decimals (rounded half up); den 0 prints null. */
void bench_json_ratio(const char *key, uint64_t num, uint64_t den);
/* Ends the object and writes the line. */
void bench_json_end(void);

/* Prints {"bench":"<bench>","target":...,"error":"<what>"} and marks the
 * run failed. */
void bench_fail(const char *bench, const char *what);
/* Number of bench_fail() calls so far. */
unsigned bench_failures(void);

/* A loop of exactly 2 * n + 1 instructions (n >= 1), for self-checks. */
void bench_spin(uint32_t n);

/* A jittered (n+1)^2 grid of the unit square, 2 n^2 counter-clockwise
 * triangles with alternating diagonals; interior vertices moved by up to
 * 0.25 cells by an LCG started at `seed` (the same bits on every target).
 * xy needs 2 (n+1)^2 reals, tri 6 n^2 indices. */
void bench_jittered_grid(uint32_t n, uint32_t seed, rmk_real *xy, rmk_index *tri);

#endif /* RMK_BENCH_TARGET_H */
