/*
 * rmk_port_host.c - the rmk port hooks for a hosted (POSIX) build:
 * nanoseconds of CLOCK_MONOTONIC (modulo 2^32) and stderr.
 */
#if !defined(_POSIX_C_SOURCE) || _POSIX_C_SOURCE < 199309L
#undef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 199309L
#endif

#include <stdio.h>
#include <time.h>

#include "rmk_port.h"

uint32_t rmk_port_cycles(void)
{
    struct timespec ts;
    if (clock_gettime(CLOCK_MONOTONIC, &ts) != 0) {
        return 0u;
    }
    /* Wraps every 4.29 s; rmk only uses differences modulo 2^32. */
    return (uint32_t)((uint64_t)ts.tv_sec * 1000000000u + (uint64_t)ts.tv_nsec);
}

void rmk_port_log(const char *text)
{
    if (text != NULL) {
        (void)fputs(text, stderr);
    }
}
