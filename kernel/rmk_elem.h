/*
 * rmk_elem.h - base-2 logarithm, base-2 exponential and power for rmk_real,
 * without libm.
 *
 * These are pure functions of their arguments, like rmk_sqrt: they return
 * the value, not a status (a deliberate deviation from "every public call
 * returns a status": they cannot fail, special inputs give IEEE special
 * values as listed below). They use only rmk_real arithmetic (+ - * /, no
 * fused multiply-add) and integer operations on the IEEE bits, so a given
 * real type gives the same bits on the host and on every target.
 *
 * Method (docs/size_from_error.md has the derivation and the measured
 * accuracy): log2 reduces x = 2^e m to m / c with c = 1 + i/64 and sums
 * log2(c) (table) + 2 atanh((m-c)/(m+c)) / ln 2 in double-word arithmetic;
 * exp2 splits t = n + j/32 + u, |u| <= 1/64, and multiplies 2^(j/32)
 * (table) by a Taylor polynomial of 2^u; pow = exp2(y log2 x) with log2 x
 * and the product kept as double-words, so |y log2 x| up to the overflow
 * threshold loses no accuracy. The tables and constants come from
 * tools/gen_elem_coeffs.py.
 *
 * Accuracy (max error against a correctly rounded result, measured on
 * 10^6 random inputs per function against the host's long double libm,
 * and checked on every target against a generated table): below 1 ulp
 * for every finite normal result (see docs/size_from_error.md for the
 * figures); subnormal results of exp2 and pow are within 1 ulp of the
 * subnormal grid. Exact cases: log2(2^k) = k, exp2(k) = 2^k for integers
 * k, pow(x, 1) = x, pow(x, 0) = 1, pow(1, y) = 1.
 *
 * Work: constant, no loop; tables: 65 + 32 pairs of rmk_real (1552 bytes
 * for double, 776 for float) in read-only memory.
 */
#ifndef RMK_ELEM_H
#define RMK_ELEM_H

#include "rmk_config.h"

/* log2(x). x > 0 finite: below 1 ulp; log2(+inf) = +inf; log2(+-0) = -inf;
 * log2(x < 0) = log2(-inf) = NaN; log2(NaN) = NaN. */
rmk_real rmk_log2(rmk_real x);

/* 2^t. Overflow (t >= 1024 for double, >= 128 for float, up to rounding)
 * gives +inf, exp2(+inf) = +inf; underflow below half the least subnormal
 * gives +0, exp2(-inf) = +0; exp2(NaN) = NaN. */
rmk_real rmk_exp2(rmk_real t);

/* x^y. For x > 0 finite and y finite: exp2(y log2 x), below 1 ulp, with
 * overflow to +inf and underflow to +0 as exp2. Special values follow
 * C99 Annex F: pow(x, +-0) = 1 for every x (even NaN); pow(1, y) = 1
 * for every y (even NaN); otherwise a NaN argument gives NaN;
 * pow(x < 0, y) = NaN unless y is an integer, then pow(-x, y) with the
 * sign of x when y is odd; pow(+-0, y > 0) = +0 (-0 for x = -0 and odd y),
 * pow(+-0, y < 0) = +inf (-inf for x = -0 and odd y); pow(+inf, y) = +inf
 * for y > 0, +0 for y < 0; pow(x, +-inf) = +0 or +inf by |x| < 1 or
 * |x| > 1, and 1 for x = -1. The size functions only use x > 0. */
rmk_real rmk_pow(rmk_real x, rmk_real y);

#endif /* RMK_ELEM_H */
