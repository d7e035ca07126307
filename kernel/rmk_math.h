/*
 * rmk_math.h - the elementary functions the kernel needs, without libc.
 *
 * rmk_sqrt is correctly rounded (IEEE 754 round-to-nearest) on every target:
 * where the FPU has a square-root instruction for rmk_real it is used,
 * elsewhere rmk's own integer digit-by-digit root. Both give the same bits,
 * so results stay bit-identical across targets.
 */
#ifndef RMK_MATH_H
#define RMK_MATH_H

#include <stdbool.h>
#include "rmk_config.h"

/* A static inline function whose inlining a measured hot loop relies on.
 * GCC and clang otherwise decide by the caller's size, so that an edit
 * elsewhere in a large caller can move such a loop out of line at a cost
 * of thousands of instructions a call (docs/move.md, round 17). Other
 * compilers: plain inline. */
#if defined(__GNUC__)
#define RMK_INLINE_ALWAYS __attribute__((always_inline)) inline
#else
#define RMK_INLINE_ALWAYS inline
#endif

/* Correctly rounded square roots in software. Exact for every input:
 * sqrt(-0) = -0, sqrt(+inf) = +inf, sqrt(x < 0) = sqrt(NaN) = NaN.
 * Time: 24 (float) / 53 (double) iterations of shifts and adds. */
float rmk_sqrtf_soft(float x);
double rmk_sqrtd_soft(double x);

/* Does the compiler have a hardware square root for this type here? */
#if defined(RMK_FORCE_SOFT_SQRT)
#define RMK_HW_SQRTF 0
#define RMK_HW_SQRTD 0
#elif defined(__ARM_FP)
#define RMK_HW_SQRTF ((__ARM_FP & 0x4) != 0)
#define RMK_HW_SQRTD ((__ARM_FP & 0x8) != 0)
#elif defined(__riscv_flen)
#define RMK_HW_SQRTF (__riscv_flen >= 32)
#define RMK_HW_SQRTD (__riscv_flen >= 64)
#elif defined(__x86_64__) || defined(__aarch64__) || defined(__SSE2_MATH__)
#define RMK_HW_SQRTF 1
#define RMK_HW_SQRTD 1
#else
#define RMK_HW_SQRTF 0
#define RMK_HW_SQRTD 0
#endif

static inline float rmk_sqrtf(float x)
{
#if RMK_HW_SQRTF
    return __builtin_sqrtf(x); /* one instruction with -fno-math-errno */
#else
    return rmk_sqrtf_soft(x);
#endif
}

static inline double rmk_sqrtd(double x)
{
#if RMK_HW_SQRTD
    return __builtin_sqrt(x);
#else
    return rmk_sqrtd_soft(x);
#endif
}

static inline rmk_real rmk_sqrt(rmk_real x)
{
#if RMK_REAL_DOUBLE
    return rmk_sqrtd(x);
#else
    return rmk_sqrtf(x);
#endif
}

/* True iff x is neither NaN nor infinite (x - x is NaN exactly then). */
static inline bool rmk_isfinite(rmk_real x)
{
    rmk_real d = x - x;
    return d == d;
}

/* The cell of coordinate v in a row of n >= 1 cells from origin, inv the
 * inverse of the cell side: floor((v - origin) inv), clamped to
 * [0, n - 1]; NaN goes to cell 0. The bucket grids' shared index
 * (rmk_bsdf, rmk_bgmesh, rmk_bgrid). */
static inline size_t rmk_cell_index(rmk_real v, rmk_real origin, rmk_real inv, size_t n)
{
    rmk_real f = (v - origin) * inv;
    if (!(f >= RMK_R(0.0))) {
        return 0u; /* also NaN */
    }
    if (f >= (rmk_real)n) {
        return n - 1u;
    }
    return (size_t)f;
}

static inline rmk_real rmk_abs(rmk_real x) { return x < RMK_R(0.0) ? -x : x; }
static inline rmk_real rmk_min(rmk_real a, rmk_real b) { return b < a ? b : a; }
static inline rmk_real rmk_max(rmk_real a, rmk_real b) { return b > a ? b : a; }

#endif /* RMK_MATH_H */
