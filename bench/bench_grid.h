/*
 * bench_grid.h - the host benchmarks' test mesh: a jittered (n+1)^2 grid of
 * the unit square with alternating diagonals, interior points moved by up
 * to a quarter cell (a fixed LCG, so every run and every benchmark gets the
 * same mesh). Header-only: each host benchmark source is built on its own.
 */
#ifndef BENCH_GRID_H
#define BENCH_GRID_H

#include <stddef.h>
#include "rmk.h"

static unsigned bench_lcg(unsigned *s)
{
    *s = *s * 1103515245u + 12345u;
    return (*s >> 8) & 0xffffffu;
}

static double bench_unit(unsigned *s) { return (double)bench_lcg(s) / 16777216.0; }

/* xy: 2 (n+1)^2 reals, tri: 6 n^2 indices. */
static void bench_grid(unsigned n, rmk_real *xy, rmk_index *tri)
{
    unsigned i, j;
    size_t t = 0;
    unsigned s = 12345u;
    for (j = 0; j <= n; j++)
        for (i = 0; i <= n; i++) {
            size_t v = (size_t)j * (n + 1) + i;
            double x = i, y = j;
            if (i > 0 && i < n && j > 0 && j < n) {
                x += (bench_unit(&s) * 2.0 - 1.0) * 0.25;
                y += (bench_unit(&s) * 2.0 - 1.0) * 0.25;
            }
            xy[2 * v] = (rmk_real)(x / n);
            xy[2 * v + 1] = (rmk_real)(y / n);
        }
    for (j = 0; j < n; j++)
        for (i = 0; i < n; i++) {
            rmk_index a = (rmk_index)(j * (n + 1) + i), b = (rmk_index)(a + 1);
            rmk_index c = (rmk_index)(a + n + 1), d = (rmk_index)(c + 1);
            if (((i + j) & 1u) == 0) {
                tri[3 * t] = a; tri[3 * t + 1] = b; tri[3 * t + 2] = d; t++;
                tri[3 * t] = a; tri[3 * t + 1] = d; tri[3 * t + 2] = c; t++;
            } else {
                tri[3 * t] = a; tri[3 * t + 1] = b; tri[3 * t + 2] = c; t++;
                tri[3 * t] = b; tri[3 * t + 1] = d; tri[3 * t + 2] = c; t++;
            }
        }
}

#endif /* BENCH_GRID_H */
