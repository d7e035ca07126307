/*
 * rmk_config.h - compile-time configuration of rmk.
 *
 * A build picks its configuration in one of two ways:
 *   1. -DRMK_CONFIG_HEADER="my_rmk_config.h": that header is included first
 *      and may define any of the macros below;
 *   2. -DRMK_REAL_DOUBLE=0/1 and -DRMK_INDEX_BITS=16/32 on the command line.
 * What is left undefined gets the default: double reals, 32-bit indices (the
 * desktop configuration). config/rmk_config_f16.h and config/rmk_config_d32.h
 * are the two configurations that the tests cover on every target.
 *
 * RMK_REAL_DOUBLE  0: rmk_real is float; 1: rmk_real is double.
 * RMK_INDEX_BITS   16: rmk_index is uint16_t; 32: rmk_index is uint32_t.
 */
#ifndef RMK_CONFIG_H
#define RMK_CONFIG_H

#ifdef RMK_CONFIG_HEADER
#include RMK_CONFIG_HEADER
#endif

#include <stdint.h>
#include <stddef.h>
#include <float.h>

#ifndef RMK_REAL_DOUBLE
#define RMK_REAL_DOUBLE 1
#endif

#ifndef RMK_INDEX_BITS
#define RMK_INDEX_BITS 32
#endif

#if RMK_REAL_DOUBLE == 1
typedef double rmk_real;
#define RMK_REAL_EPSILON DBL_EPSILON
#define RMK_REAL_MAX DBL_MAX
#define RMK_REAL_MIN DBL_MIN
#define RMK_REAL_NAME "double"
/* Literal of type rmk_real, so -Wdouble-promotion stays quiet for float. */
#define RMK_R(x) (x)
#elif RMK_REAL_DOUBLE == 0
typedef float rmk_real;
#define RMK_REAL_EPSILON FLT_EPSILON
#define RMK_REAL_MAX FLT_MAX
#define RMK_REAL_MIN FLT_MIN
#define RMK_REAL_NAME "float"
/* cppcheck-suppress misra-c2012-20.10 ; pastes the f suffix so that literals are float in the
 * float configuration (-Wdouble-promotion) */
#define RMK_R(x) (x##f)
#else
#error "RMK_REAL_DOUBLE must be 0 (float) or 1 (double)"
#endif

#if RMK_INDEX_BITS == 16
typedef uint16_t rmk_index;
#define RMK_INDEX_MAX UINT16_MAX
#elif RMK_INDEX_BITS == 32
typedef uint32_t rmk_index;
#define RMK_INDEX_MAX UINT32_MAX
#else
#error "RMK_INDEX_BITS must be 16 or 32"
#endif

/* The "no vertex / no triangle / no neighbour" value of every index array. */
#define RMK_NONE ((rmk_index)RMK_INDEX_MAX)

#endif /* RMK_CONFIG_H */
