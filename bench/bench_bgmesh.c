/*
 * bench_bgmesh.c - how fast the background size field (rmk_bgmesh)
 * answers on old meshes of 10^4 .. 10^6 vertices, and what it costs in
 * bytes per old vertex. The old mesh is a jittered (n+1)^2 grid of the
 * unit square with a size field that varies 100x (a disc of small sizes in
 * a coarse field). For two grids of seeds:
 *   "bar":     the most cells that keep everything within 72 B per old
 *              vertex (rmk_bgmesh_cells_within; the double/uint32
 *              bar), what the rmk tool uses;
 *   "default": RMK_BGMESH_DEFAULT_CELLS (one cell per two triangles);
 * three query sets of 10^6 points each:
 *   "inside":  uniform in the square, in random order;
 *   "mixed":   uniform in [-0.05, 1.05]^2 (17% outside: the clamp path);
 *   "sweep":   the same inside points sorted by cell (what a remesh's edge
 *              sweeps look like more closely: nearby points in a row).
 * Prints one JSON object per size and grid: queries per second, mean walk
 * steps, restarts at the boundary, exact scans, bytes and bytes per old
 * vertex (the bsdf of the old boundary, which the remesh has as its domain
 * anyway, is printed separately). Host only (libc for timing and memory).
 */
#define _ISOC11_SOURCE
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <time.h>
#include "rmk.h"
#include "bench_grid.h"
#include "rmk_bgmesh.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* 0.002 in a disc, 0.2 outside, a ramp of width 0.02 between. */
static rmk_real size_at(const rmk_real *p)
{
    double dx = p[0] - 0.43, dy = p[1] - 0.52;
    double f = (sqrt(dx * dx + dy * dy) - 0.15) / 0.02;
    f = f < 0 ? 0 : (f > 1 ? 1 : f);
    return (rmk_real)(0.002 + 0.198 * f);
}

typedef struct run {
    double qps;
    double steps;
    size_t restarts, scans, outside;
    double checksum;
} run;

static run query(const rmk_bgmesh *bg, const rmk_real *pts, size_t n)
{
    run r = {0};
    double best = 1e30;
    int rep;
    for (rep = 0; rep < 3; rep++) {
        double t0 = now(), t1, sum = 0.0;
        size_t k;
        for (k = 0; k < n; k++) sum += (double)rmk_bgmesh_size(&pts[2 * k], (void *)bg);
        t1 = now();
        if (t1 - t0 < best) best = t1 - t0;
        r.checksum = sum;
    }
    r.qps = (double)n / best;
    {
        size_t k, steps = 0;
        for (k = 0; k < n; k++) {
            rmk_bgmesh_hit hit;
            if (rmk_bgmesh_locate(bg, &pts[2 * k], &hit) != RMK_OK) exit(1);
            steps += hit.steps;
            r.restarts += hit.walks > 1;
            r.scans += hit.scanned > 0;
            r.outside += hit.how == RMK_BGMESH_OUTSIDE;
        }
        r.steps = (double)steps / (double)n;
    }
    return r;
}

static const rmk_bgmesh *sort_bg;
static int by_cell(const void *a, const void *b)
{
    const rmk_real *p = a, *q = b;
    long ia = (long)((p[1] - sort_bg->y0) * sort_bg->sy) * 100000 + (long)((p[0] - sort_bg->x0) * sort_bg->sx);
    long ib = (long)((q[1] - sort_bg->y0) * sort_bg->sy) * 100000 + (long)((q[0] - sort_bg->x0) * sort_bg->sx);
    return ia < ib ? -1 : ia > ib;
}

#define NQ 1000000u

int main(void)
{
    static const unsigned sizes[] = { 99, 316, 999 };
    size_t k;
    rmk_real *inside = malloc(2 * NQ * sizeof *inside);
    rmk_real *mixed = malloc(2 * NQ * sizeof *mixed);
    rmk_real *sweep = malloc(2 * NQ * sizeof *sweep);
    unsigned s = 777u;
    if (!inside || !mixed || !sweep) return 1;
    for (k = 0; k < NQ; k++) {
        inside[2 * k] = (rmk_real)bench_unit(&s);
        inside[2 * k + 1] = (rmk_real)bench_unit(&s);
        mixed[2 * k] = (rmk_real)(-0.05 + 1.1 * bench_unit(&s));
        mixed[2 * k + 1] = (rmk_real)(-0.05 + 1.1 * bench_unit(&s));
    }
    for (k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
        unsigned n = sizes[k];
        size_t nv = (size_t)(n + 1) * (n + 1), nt = 2 * (size_t)n * n, ne = 0, v;
        size_t mesh_bytes = RMK_MESH2_BYTES(nv, nt) + RMK_MESH2_IMPORT_SCRATCH_BYTES(nv, nt);
        size_t bsdf_bytes = RMK_BSDF_BYTES(4 * (size_t)n, 4 * (size_t)n);
        size_t bg_room = RMK_BGMESH_BYTES(nv, nt, 4 * (size_t)n, RMK_BGMESH_DEFAULT_CELLS(nt));
        size_t bytes = mesh_bytes + bsdf_bytes + bg_room + 64;
        rmk_real *xy = malloc(2 * nv * sizeof *xy);
        rmk_index *tri = malloc(3 * nt * sizeof *tri);
        void *buf = aligned_alloc(64, (bytes + 63) / 64 * 64);
        rmk_arena arena;
        rmk_mesh2 mesh;
        rmk_bsdf bsdf;
        int g;
        if (!xy || !tri || !buf) return 1;
        bench_grid(n, xy, tri);
        if (rmk_arena_init(&arena, buf, bytes) != RMK_OK) return 1;
        if (rmk_mesh2_init(&mesh, &arena, nv, nt) != RMK_OK) return 1;
        if (rmk_mesh2_import(&mesh, &arena, xy, nv, tri, nt, NULL) != RMK_OK) return 1;
        for (v = 0; v < nv; v++) mesh.h[v] = size_at(&mesh.xy[2 * v]);
        if (rmk_bsdf_boundary_edges(&mesh, &ne) != RMK_OK) return 1;
        if (rmk_bsdf_build(&bsdf, &mesh, &arena, ne < 64 ? 64 : ne) != RMK_OK) return 1;
        for (g = 0; g < 2; g++) {
            rmk_bgmesh bg;
            size_t mark = rmk_arena_mark(&arena), used, cells;
            double t0, t_init;
            run ri, rm, rs;
            cells = g == 0 ? rmk_bgmesh_cells_within(&mesh, 72 * nv) : 0;
            t0 = now();
            if (rmk_bgmesh_init(&bg, &arena, &mesh, NULL, &bsdf, cells) != RMK_OK) return 1;
            t_init = now() - t0;
            used = rmk_arena_used(&arena) - mark;
            ri = query(&bg, inside, NQ);
            rm = query(&bg, mixed, NQ);
            for (v = 0; v < 2 * NQ; v++) sweep[v] = inside[v];
            sort_bg = &bg;
            qsort(sweep, NQ, 2 * sizeof *sweep, by_cell);
            rs = query(&bg, sweep, NQ);
            printf("{\"bench\":\"bgmesh\",\"real\":\"%s\",\"index_bits\":%d,\"grid\":\"%s\","
                   "\"old_vertices\":%zu,\"old_triangles\":%zu,\"boundary_edges\":%zu,\"cells\":%zu,"
                   "\"triangles_per_cell\":%.2f,\"init_s\":%.4f,"
                   "\"bytes\":%zu,\"bytes_per_old_vertex\":%.2f,\"formula_bytes\":%zu,"
                   "\"bsdf_bytes_per_old_vertex\":%.3f,"
                   "\"inside_qps\":%.0f,\"inside_ns\":%.1f,\"inside_mean_steps\":%.2f,\"inside_restarts\":%zu,"
                   "\"inside_scans\":%zu,"
                   "\"mixed_qps\":%.0f,\"mixed_outside\":%zu,\"mixed_mean_steps\":%.2f,\"mixed_restarts\":%zu,"
                   "\"mixed_scans\":%zu,"
                   "\"sweep_qps\":%.0f,\"sweep_mean_steps\":%.2f}\n",
                   RMK_REAL_NAME, RMK_INDEX_BITS, g == 0 ? "bar" : "default", nv, nt, ne,
                   (size_t)bg.nx * bg.ny, (double)nt / ((double)bg.nx * bg.ny), t_init, used,
                   (double)used / (double)nv,
                   (size_t)RMK_BGMESH_BYTES(nv, nt, ne, (size_t)bg.nx * bg.ny),
                   (double)RMK_BSDF_BYTES(ne, ne < 64 ? 64 : ne) / (double)nv,
                   ri.qps, 1e9 / ri.qps, ri.steps, ri.restarts, ri.scans,
                   rm.qps, rm.outside, rm.steps, rm.restarts, rm.scans,
                   rs.qps, rs.steps);
            fflush(stdout);
            if (rmk_arena_rollback(&arena, mark) != RMK_OK) return 1;
        }
        free(xy); free(tri); free(buf);
    }
    free(inside); free(mixed); free(sweep);
    return 0;
}
