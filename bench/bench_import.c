/*
 * bench_import.c - how fast the mesh core imports, checks and measures a
 * mesh, and how many bytes it takes. Prints one JSON object per size.
 * Host only (uses libc for timing and the input arrays).
 */
#define _ISOC11_SOURCE
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "rmk.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void grid(unsigned n, rmk_real *xy, rmk_index *tri)
{
    unsigned i, j;
    size_t t = 0;
    for (j = 0; j <= n; j++)
        for (i = 0; i <= n; i++) {
            size_t v = (size_t)j * (n + 1) + i;
            /* A sheared grid, so the triangles are not all alike. */
            xy[2 * v] = (rmk_real)i + (rmk_real)0.3 * (rmk_real)j / (rmk_real)n;
            xy[2 * v + 1] = (rmk_real)j;
        }
    for (j = 0; j < n; j++)
        for (i = 0; i < n; i++) {
            rmk_index a = (rmk_index)(j * (n + 1) + i), b = (rmk_index)(a + 1);
            rmk_index c = (rmk_index)(a + n + 1), d = (rmk_index)(c + 1);
            tri[3 * t] = a; tri[3 * t + 1] = b; tri[3 * t + 2] = d; t++;
            tri[3 * t] = a; tri[3 * t + 1] = d; tri[3 * t + 2] = c; t++;
        }
}

int main(void)
{
    static const unsigned sizes[] = { 100, 300, 700 };
    size_t k;
    for (k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
        unsigned n = sizes[k];
        size_t nv = (size_t)(n + 1) * (n + 1), nt = 2 * (size_t)n * n;
        size_t bytes, mesh_bytes;
        rmk_real *xy;
        rmk_index *tri;
        void *buf;
        rmk_arena arena;
        rmk_mesh2 mesh;
        rmk_mesh2_stats st;
        double t0, t1, t2, t3;
        int rc;
        int rep, reps = n < 500 ? 20 : 5;
        double best_import = 1e30, best_check = 1e30, best_stats = 1e30;
        if (nv > RMK_MESH2_MAX_VERTICES || nt > RMK_MESH2_MAX_TRIANGLES) continue;
        xy = malloc(2 * nv * sizeof *xy);
        tri = malloc(3 * nt * sizeof *tri);
        mesh_bytes = RMK_MESH2_BYTES(nv, nt);
        bytes = mesh_bytes + RMK_MESH2_IMPORT_SCRATCH_BYTES(nv, nt);
        buf = aligned_alloc(64, (bytes + 63) / 64 * 64);
        if (!xy || !tri || !buf) return 1;
        grid(n, xy, tri);
        for (rep = 0; rep < reps; rep++) {
            if (rmk_arena_init(&arena, buf, bytes) != RMK_OK) return 1;
            if (rmk_mesh2_init(&mesh, &arena, nv, nt) != RMK_OK) return 1;
            t0 = now();
            rc = rmk_mesh2_import(&mesh, &arena, xy, nv, tri, nt, NULL);
            t1 = now();
            if (rc != RMK_OK || rmk_mesh2_check(&mesh, NULL) != RMK_OK) return 1;
            t2 = now();
            rmk_mesh2_stats_compute(&mesh, &st);
            t3 = now();
            if (t1 - t0 < best_import) best_import = t1 - t0;
            if (t2 - t1 < best_check) best_check = t2 - t1;
            if (t3 - t2 < best_stats) best_stats = t3 - t2;
        }
        printf("{\"bench\":\"mesh2_import\",\"real\":\"%s\",\"index_bits\":%d,\"vertices\":%zu,"
               "\"triangles\":%zu,\"import_s\":%.6f,\"import_tri_per_s\":%.0f,\"check_s\":%.6f,"
               "\"stats_s\":%.6f,\"mesh_bytes\":%zu,\"mesh_bytes_per_vertex\":%.2f,"
               "\"import_peak_bytes\":%zu,\"min_q\":%.4f,\"mean_q\":%.4f}\n",
               RMK_REAL_NAME, RMK_INDEX_BITS, nv, nt, best_import, (double)nt / best_import,
               best_check, best_stats, mesh_bytes, (double)mesh_bytes / (double)nv,
               rmk_arena_peak(&arena), (double)st.min_q, (double)st.mean_q);
        free(xy);
        free(tri);
        free(buf);
    }
    return 0;
}
