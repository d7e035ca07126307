/*
 * bench_gradlimit.c - how fast rmk_gradlimit limits a steep size field on
 * 10^3 .. 10^6 vertices, against the edge-sweep relaxation that mmg uses
 * (100 sweeps over every edge: h_i = min(h_i, h_j + g l_ij) both ways).
 * Prints one JSON object per size. Host only (libc for timing and memory).
 */
#define _ISOC11_SOURCE
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <time.h>
#include "rmk.h"
#include "rmk_gradlimit.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* A jittered (n+1)^2 grid of the unit square, alternating diagonals. */
static void grid(unsigned n, rmk_real *xy, rmk_index *tri)
{
    unsigned i, j;
    size_t t = 0;
    unsigned s = 12345u;
    for (j = 0; j <= n; j++)
        for (i = 0; i <= n; i++) {
            size_t v = (size_t)j * (n + 1) + i;
            double x = i, y = j;
            if (i > 0 && i < n && j > 0 && j < n) {
                s = s * 1103515245u + 12345u;
                x += ((double)((s >> 8) & 0xffffff) / 16777216.0 * 2.0 - 1.0) * 0.25;
                s = s * 1103515245u + 12345u;
                y += ((double)((s >> 8) & 0xffffff) / 16777216.0 * 2.0 - 1.0) * 0.25;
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

/* The steep case of the tests: 0.002 in a disk, 0.2 outside, a ramp of
 * width 0.02 between. */
static void band(const rmk_mesh2 *m, rmk_real *h0)
{
    size_t v;
    for (v = 0; v < m->nv; v++) {
        double dx = m->xy[2 * v] - 0.43, dy = m->xy[2 * v + 1] - 0.52;
        double f = (sqrt(dx * dx + dy * dy) - 0.15) / 0.02;
        f = f < 0 ? 0 : (f > 1 ? 1 : f);
        h0[v] = (rmk_real)(0.002 + 0.198 * f);
    }
}

/* The baseline: every edge once per sweep (interior edges through the
 * half-edge with e < adj[e]), lengths precomputed (in its favour). */
typedef struct edge { rmk_index a, b; rmk_real l; } edge;

static size_t edges(const rmk_mesh2 *m, edge *out)
{
    size_t e, n = 0;
    for (e = 0; e < 3 * (size_t)m->nt; e++) {
        rmk_index o = m->adj[e];
        if (o == RMK_NONE || (size_t)o > e) {
            rmk_index a = m->tri[e], b = m->tri[rmk_edge_next((rmk_index)e)];
            double dx = m->xy[2 * (size_t)a] - m->xy[2 * (size_t)b];
            double dy = m->xy[2 * (size_t)a + 1] - m->xy[2 * (size_t)b + 1];
            out[n].a = a;
            out[n].b = b;
            out[n].l = (rmk_real)sqrt(dx * dx + dy * dy);
            n++;
        }
    }
    return n;
}

static int sweeps(const edge *ed, size_t ne, rmk_real g, rmk_real *h, int max_sweeps)
{
    int s, last_change = 0;
    for (s = 0; s < max_sweeps; s++) {
        size_t k;
        int changed = 0;
        for (k = 0; k < ne; k++) {
            rmk_real ha = h[ed[k].a], hb = h[ed[k].b], gl = g * ed[k].l;
            if (hb + gl < ha) { h[ed[k].a] = hb + gl; changed = 1; }
            else if (ha + gl < hb) { h[ed[k].b] = ha + gl; changed = 1; }
        }
        if (changed) last_change = s + 1;
    }
    return last_change;
}

/* The same 100 sweeps the way mmg's gradation loop runs them: over the
 * triangles, each of the 3 edges, the length computed on the way. */
static void sweeps_mmg(const rmk_mesh2 *m, rmk_real g, rmk_real *h, int max_sweeps)
{
    int s;
    for (s = 0; s < max_sweeps; s++) {
        size_t t;
        int changed = 0;
        for (t = 0; t < m->nt; t++) {
            int i;
            for (i = 0; i < 3; i++) {
                rmk_index a = m->tri[3 * t + i], b = m->tri[3 * t + (i + 1) % 3];
                rmk_real dx = m->xy[2 * (size_t)a] - m->xy[2 * (size_t)b];
                rmk_real dy = m->xy[2 * (size_t)a + 1] - m->xy[2 * (size_t)b + 1];
                rmk_real gl = g * (rmk_real)sqrt(dx * dx + dy * dy);
                if (h[b] + gl < h[a]) { h[a] = h[b] + gl; changed = 1; }
                else if (h[a] + gl < h[b]) { h[b] = h[a] + gl; changed = 1; }
            }
        }
        if (!changed) break;
    }
}

int main(void)
{
    static const unsigned sizes[] = { 31, 99, 316, 999 };
    size_t k;
    const rmk_real g = (rmk_real)0.3;
    for (k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
        unsigned n = sizes[k];
        size_t nv = (size_t)(n + 1) * (n + 1), nt = 2 * (size_t)n * n;
        size_t mesh_bytes = RMK_MESH2_BYTES(nv, nt);
        size_t bytes = mesh_bytes + RMK_MESH2_IMPORT_SCRATCH_BYTES(nv, nt);
        rmk_real *xy = malloc(2 * nv * sizeof *xy);
        rmk_index *tri = malloc(3 * nt * sizeof *tri);
        rmk_real *h0 = malloc(nv * sizeof *h0), *h = malloc(nv * sizeof *h), *hs = malloc(nv * sizeof *hs);
        edge *ed = malloc(3 * nt * sizeof *ed);
        void *buf;
        rmk_arena arena;
        rmk_mesh2 mesh;
        rmk_gradlimit_report rep;
        int rep_i, reps = nv < 200000 ? 10 : 3, last_change = 0;
        double best = 1e30, best_sw = 1e30, best_mmg = 1e30, maxdiff = 0;
        size_t ne, v;
        if (bytes < RMK_GRADLIMIT_SCRATCH_BYTES(nv)) bytes = RMK_GRADLIMIT_SCRATCH_BYTES(nv);
        bytes += RMK_GRADLIMIT_SCRATCH_BYTES(nv);
        buf = aligned_alloc(64, (bytes + 63) / 64 * 64);
        if (!xy || !tri || !h0 || !h || !hs || !ed || !buf) return 1;
        grid(n, xy, tri);
        if (rmk_arena_init(&arena, buf, bytes) != RMK_OK) return 1;
        if (rmk_mesh2_init(&mesh, &arena, nv, nt) != RMK_OK) return 1;
        if (rmk_mesh2_import(&mesh, &arena, xy, nv, tri, nt, NULL) != RMK_OK) return 1;
        band(&mesh, h0);
        ne = edges(&mesh, ed);
        for (rep_i = 0; rep_i < reps; rep_i++) {
            double t0 = now(), t1;
            if (rmk_gradlimit(&mesh, &arena, g, h0, h, &rep) != RMK_OK) return 1;
            t1 = now();
            if (t1 - t0 < best) best = t1 - t0;
        }
        for (rep_i = 0; rep_i < (reps > 3 ? 3 : reps); rep_i++) {
            double t0, t1;
            for (v = 0; v < nv; v++) hs[v] = h0[v];
            t0 = now();
            last_change = sweeps(ed, ne, g, hs, 100);
            t1 = now();
            if (t1 - t0 < best_sw) best_sw = t1 - t0;
        }
        for (rep_i = 0; rep_i < (reps > 3 ? 3 : reps); rep_i++) {
            double t0, t1;
            for (v = 0; v < nv; v++) hs[v] = h0[v];
            t0 = now();
            sweeps_mmg(&mesh, g, hs, 100);
            t1 = now();
            if (t1 - t0 < best_mmg) best_mmg = t1 - t0;
        }
        for (v = 0; v < nv; v++) {
            double d = (double)(hs[v] - h[v]) / (double)h[v];
            if (d > maxdiff) maxdiff = d;
        }
        printf("{\"bench\":\"gradlimit\",\"real\":\"%s\",\"index_bits\":%d,\"vertices\":%zu,"
               "\"triangles\":%zu,\"rmk_s\":%.6f,\"vertices_per_s\":%.0f,\"ns_per_vertex\":%.1f,"
               "\"ns_per_vertex_log2v\":%.2f,\"pops\":%zu,\"reopened\":%zu,"
               "\"scratch_bytes\":%zu,\"sweep100_mmg_s\":%.6f,\"speedup_vs_sweep100_mmg\":%.1f,"
               "\"sweep100_edgelist_s\":%.6f,\"speedup_vs_sweep100_edgelist\":%.1f,"
               "\"sweeps_until_settled\":%d,\"sweep_max_above_rmk\":%.4f}\n",
               RMK_REAL_NAME, RMK_INDEX_BITS, nv, nt, best, (double)nv / best, 1e9 * best / (double)nv,
               1e9 * best / ((double)nv * log2((double)nv)), rep.pops, rep.reopened,
               (size_t)RMK_GRADLIMIT_SCRATCH_BYTES(nv), best_mmg, best_mmg / best, best_sw, best_sw / best, last_change, maxdiff);
        fflush(stdout);
        free(xy); free(tri); free(h0); free(h); free(hs); free(ed); free(buf);
    }
    return 0;
}
