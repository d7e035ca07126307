/*
 * bench_gradlimit.c - how fast rmk_gradlimit limits a steep size field on
 * 10^3 .. 10^6 vertices, against the edge-sweep relaxation that mmg uses
 * (sweeps over the edges: if h_b > h_a + g l then h_b = h_a + g l, and the
 * other way round; at most 100 sweeps, or until a sweep changes nothing),
 * in two forms:
 *   "mmg":  as mmg's gradation loop (MMG5_gradsiz_iso) runs it: over the
 *           triangles, each of the 3 edges (interior edges twice), the
 *           length computed each time, an edge skipped when neither end
 *           changed since the sweep before (mmg's point flags), early exit
 *           after a sweep that changed nothing, at most 100 sweeps;
 *   "list": full sweeps over a precomputed list of the edges (each once,
 *           its length stored: its best case), early exit after a sweep
 *           that changed nothing, at most 100 sweeps.
 * For each: the time, the sweeps it ran, how many sweeps it needs to
 * converge (an untimed run without the cap, up to 5000), and the error of
 * the capped result against rmk's (max and mean of (h_sweep - h_rmk) /
 * h_rmk). And a floor for any ordered solver: "dijkstra", the plain
 * edge-only Dijkstra (what the sweeps converge to) over a precomputed
 * adjacency list with stored lengths, with rmk's queue (the vertices
 * sorted once by h0, a 4-ary heap for the lowered ones); its result is
 * checked against the converged sweeps. Times are process CPU time, the
 * best of several runs. Prints one JSON object per size. Host only (libc
 * for timing and memory).
 */
#define _ISOC11_SOURCE
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <string.h>
#include <stdint.h>
#include <time.h>
#include "rmk.h"
#include "bench_grid.h"
#include "rmk_gradlimit.h"

/* Process CPU time: the machine may be shared, and every contender is
 * single-threaded. */
static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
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

/* The edge-list baseline: every edge once per sweep (interior edges
 * through the half-edge with e < adj[e]), lengths precomputed (in its
 * favour). */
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

/* Full sweeps over the edge list, at most max_sweeps, stopping after the
 * first sweep without a change. Returns the sweeps run and in *last the
 * last one that changed something. */
static int sweeps(const edge *ed, size_t ne, rmk_real g, rmk_real *h, int max_sweeps, int *last)
{
    int s;
    *last = 0;
    for (s = 0; s < max_sweeps; s++) {
        size_t k;
        int changed = 0;
        for (k = 0; k < ne; k++) {
            rmk_real ha = h[ed[k].a], hb = h[ed[k].b], gl = g * ed[k].l;
            if (hb + gl < ha) { h[ed[k].a] = hb + gl; changed = 1; }
            else if (ha + gl < hb) { h[ed[k].b] = ha + gl; changed = 1; }
        }
        if (!changed) return s + 1;
        *last = s + 1;
    }
    return max_sweeps;
}

/* The same sweeps the way mmg's gradation loop runs them: over the
 * triangles, each of the 3 edges, skipped when neither end changed in
 * this sweep or the one before (flag[v] = the last sweep that changed v),
 * the length computed on the way, early exit after a sweep without
 * change. Returns the sweeps run (the last one changed nothing, unless
 * the cap was reached) and in *converged whether it ended by the early
 * exit. */
static int sweeps_mmg(const rmk_mesh2 *m, rmk_real g, rmk_real *h, int *flag, int max_sweeps,
                      int *converged)
{
    int s;
    size_t v;
    *converged = 0;
    for (v = 0; v < m->nv; v++) flag[v] = 0;
    for (s = 1; s <= max_sweeps; s++) {
        size_t t;
        int changed = 0;
        for (t = 0; t < m->nt; t++) {
            int i;
            for (i = 0; i < 3; i++) {
                rmk_index a = m->tri[3 * t + i], b = m->tri[3 * t + (i + 1) % 3];
                rmk_real dx, dy, gl;
                if (flag[a] < s - 1 && flag[b] < s - 1) continue;
                dx = m->xy[2 * (size_t)a] - m->xy[2 * (size_t)b];
                dy = m->xy[2 * (size_t)a + 1] - m->xy[2 * (size_t)b + 1];
                gl = g * (rmk_real)sqrt(dx * dx + dy * dy);
                if (h[b] + gl < h[a]) { h[a] = h[b] + gl; flag[a] = s; changed = 1; }
                else if (h[a] + gl < h[b]) { h[b] = h[a] + gl; flag[b] = s; changed = 1; }
            }
        }
        if (!changed) { *converged = 1; return s; }
    }
    return max_sweeps;
}

/* ---------------------------------------------------------------- floor */

/* The edge graph as adjacency lists (CSR), lengths stored. */
typedef struct csr { size_t *off; rmk_index *to; rmk_real *l; } csr;

static void csr_build(const edge *ed, size_t ne, size_t nv, csr *c)
{
    size_t k, v, *fill = calloc(nv + 1, sizeof *fill);
    c->off = calloc(nv + 1, sizeof *c->off);
    c->to = malloc(2 * ne * sizeof *c->to);
    c->l = malloc(2 * ne * sizeof *c->l);
    for (k = 0; k < ne; k++) { c->off[ed[k].a + 1]++; c->off[ed[k].b + 1]++; }
    for (v = 0; v < nv; v++) c->off[v + 1] += c->off[v];
    for (k = 0; k < ne; k++) {
        size_t pa = c->off[ed[k].a] + fill[ed[k].a]++, pb = c->off[ed[k].b] + fill[ed[k].b]++;
        c->to[pa] = ed[k].b; c->l[pa] = ed[k].l;
        c->to[pb] = ed[k].a; c->l[pb] = ed[k].l;
    }
    free(fill);
}

/* The plain Dijkstra on the edge graph with rmk's queue: all vertices
 * sorted by (h0, index) once (LSD radix sort on the bit patterns, 8-bit
 * digits), lowered ones in a 4-ary heap keyed by (h, index); pos[v] = heap
 * slot, STAT while in the sorted queue, DONE when frozen. Buffers: h, the
 * result; work: 4 index arrays and 2 key arrays of nv. */
#define D_STAT ((uint32_t)-2)
#define D_DONE ((uint32_t)-1)
typedef struct dwork { uint32_t *heap, *pos, *sq, *tmp; uint64_t *ka, *kb; } dwork;

static int d_before(const rmk_real *h, uint32_t a, uint32_t b)
{
    return h[a] < h[b] || (h[a] == h[b] && a < b);
}

static void d_up(const rmk_real *h, dwork *w, size_t i, uint32_t v)
{
    while (i > 0) {
        size_t p = (i - 1) / 4;
        if (!d_before(h, v, w->heap[p])) break;
        w->heap[i] = w->heap[p]; w->pos[w->heap[i]] = (uint32_t)i; i = p;
    }
    w->heap[i] = v; w->pos[v] = (uint32_t)i;
}

static uint32_t d_pop(const rmk_real *h, dwork *w, size_t *n)
{
    uint32_t v = w->heap[0], last;
    size_t i = 0;
    (*n)--;
    last = w->heap[*n];
    if (*n > 0) {
        for (;;) {
            size_t c = 4 * i + 1, e, b, k;
            if (c >= *n) break;
            e = c + 4 < *n ? c + 4 : *n;
            for (b = c, k = c + 1; k < e; k++) if (d_before(h, w->heap[k], w->heap[b])) b = k;
            if (!d_before(h, w->heap[b], last)) break;
            w->heap[i] = w->heap[b]; w->pos[w->heap[i]] = (uint32_t)i; i = b;
        }
        w->heap[i] = last; w->pos[last] = (uint32_t)i;
    }
    w->pos[v] = D_DONE;
    return v;
}

static void dijkstra(const csr *c, size_t nv, rmk_real g, const rmk_real *h0, rmk_real *h, dwork *w)
{
    size_t v, n = 0, next = 0;
    int sh;
    for (v = 0; v < nv; v++) {
        double d = (double)h0[v]; /* the bits of a positive double order like it */
        memcpy(&w->ka[v], &d, sizeof d);
        w->sq[v] = (uint32_t)v;
        h[v] = h0[v];
        w->pos[v] = D_STAT;
    }
    for (sh = 0; sh < 64; sh += 8) {
        size_t cnt[256] = { 0 }, sum = 0, k, d;
        int trivial = 0;
        uint64_t *tk;
        uint32_t *ti;
        for (k = 0; k < nv; k++) cnt[(w->ka[k] >> sh) & 255u]++;
        for (d = 0; d < 256; d++) { size_t x = cnt[d]; trivial |= x == nv; cnt[d] = sum; sum += x; }
        if (trivial) continue;
        for (k = 0; k < nv; k++) {
            size_t at = cnt[(w->ka[k] >> sh) & 255u]++;
            w->kb[at] = w->ka[k]; w->tmp[at] = w->sq[k];
        }
        tk = w->ka; w->ka = w->kb; w->kb = tk;
        ti = w->sq; w->sq = w->tmp; w->tmp = ti;
    }
    for (;;) {
        uint32_t u;
        size_t e;
        while (next < nv && w->pos[w->sq[next]] != D_STAT) next++;
        if (next < nv && (n == 0 || !d_before(h, w->heap[0], w->sq[next]))) {
            u = w->sq[next++];
            w->pos[u] = D_DONE;
        } else if (n > 0) {
            u = d_pop(h, w, &n);
        } else {
            break;
        }
        for (e = c->off[u]; e < c->off[u + 1]; e++) {
            uint32_t t = c->to[e];
            rmk_real cand = h[u] + g * c->l[e];
            if (w->pos[t] != D_DONE && cand < h[t]) {
                h[t] = cand;
                if (w->pos[t] == D_STAT) { n++; d_up(h, w, n - 1, t); }
                else d_up(h, w, w->pos[t], t);
            }
        }
    }
}

/* max and mean of (h - ref) / ref */
static void above(const rmk_real *h, const rmk_real *ref, size_t n, double *max, double *mean)
{
    size_t v;
    double sum = 0.0;
    *max = 0.0;
    for (v = 0; v < n; v++) {
        double d = ((double)h[v] - (double)ref[v]) / (double)ref[v];
        if (d > *max) *max = d;
        sum += d;
    }
    *mean = sum / (double)n;
}

#define CONVERGE_CAP 5000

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
        rmk_real *hd = malloc(nv * sizeof *hd);
        int *flag = malloc(nv * sizeof *flag);
        edge *ed = malloc(3 * nt * sizeof *ed);
        csr gr;
        dwork dw;
        void *buf;
        rmk_arena arena;
        rmk_mesh2 mesh;
        rmk_gradlimit_report rep;
        int rep_i, reps = nv < 200000 ? 10 : 3;
        int list_run = 0, list_last = 0, list_conv = 0, mmg_run = 0, mmg_conv_flag = 0, mmg_conv = 0, dummy;
        double best = 1e30, best_sw = 1e30, best_mmg = 1e30, best_dij = 1e30;
        double mmg_max, mmg_mean, list_max, list_mean, mmgc_max, mmgc_mean;
        size_t ne, v, dij_differ = 0;
        if (bytes < RMK_GRADLIMIT_SCRATCH_BYTES(nv)) bytes = RMK_GRADLIMIT_SCRATCH_BYTES(nv);
        bytes += RMK_GRADLIMIT_SCRATCH_BYTES(nv);
        buf = aligned_alloc(64, (bytes + 63) / 64 * 64);
        if (!xy || !tri || !h0 || !h || !hs || !hd || !flag || !ed || !buf) return 1;
        bench_grid(n, xy, tri);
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
        /* Edge list: at most 100 sweeps, timed; then the error of that result. */
        for (rep_i = 0; rep_i < (reps > 3 ? 3 : reps); rep_i++) {
            double t0, t1;
            for (v = 0; v < nv; v++) hs[v] = h0[v];
            t0 = now();
            list_run = sweeps(ed, ne, g, hs, 100, &list_last);
            t1 = now();
            if (t1 - t0 < best_sw) best_sw = t1 - t0;
        }
        above(hs, h, nv, &list_max, &list_mean);
        /* mmg-style: at most 100 sweeps with its flags and early exit, timed. */
        for (rep_i = 0; rep_i < (reps > 3 ? 3 : reps); rep_i++) {
            double t0, t1;
            for (v = 0; v < nv; v++) hs[v] = h0[v];
            t0 = now();
            mmg_run = sweeps_mmg(&mesh, g, hs, flag, 100, &mmg_conv_flag);
            t1 = now();
            if (t1 - t0 < best_mmg) best_mmg = t1 - t0;
        }
        above(hs, h, nv, &mmg_max, &mmg_mean);
        /* The floor: the edge-only Dijkstra (adjacency built untimed, like
         * the edge list). */
        csr_build(ed, ne, nv, &gr);
        dw.heap = malloc(nv * sizeof *dw.heap); dw.pos = malloc(nv * sizeof *dw.pos);
        dw.sq = malloc(nv * sizeof *dw.sq); dw.tmp = malloc(nv * sizeof *dw.tmp);
        dw.ka = malloc(nv * sizeof *dw.ka); dw.kb = malloc(nv * sizeof *dw.kb);
        if (!gr.off || !gr.to || !gr.l || !dw.heap || !dw.pos || !dw.sq || !dw.tmp || !dw.ka || !dw.kb) return 1;
        for (rep_i = 0; rep_i < reps; rep_i++) {
            double t0 = now(), t1;
            dijkstra(&gr, nv, g, h0, hd, &dw);
            t1 = now();
            if (t1 - t0 < best_dij) best_dij = t1 - t0;
        }
        /* Untimed: how many sweeps each needs to converge (a sweep that
         * changes nothing ends it; the count is the last sweep with a
         * change), and the converged error against rmk; the Dijkstra
         * result must be the converged one. */
        for (v = 0; v < nv; v++) hs[v] = h0[v];
        (void)sweeps(ed, ne, g, hs, CONVERGE_CAP, &list_conv);
        for (v = 0; v < nv; v++) dij_differ += hs[v] != hd[v];
        for (v = 0; v < nv; v++) hs[v] = h0[v];
        mmg_conv = sweeps_mmg(&mesh, g, hs, flag, CONVERGE_CAP, &dummy);
        mmg_conv = dummy ? mmg_conv - 1 : -1; /* the last sweep changed nothing */
        above(hs, h, nv, &mmgc_max, &mmgc_mean);
        if (list_conv == CONVERGE_CAP) list_conv = -1;
        printf("{\"bench\":\"gradlimit\",\"real\":\"%s\",\"index_bits\":%d,\"vertices\":%zu,"
               "\"triangles\":%zu,\"rmk_s\":%.6f,\"vertices_per_s\":%.0f,\"ns_per_vertex\":%.1f,"
               "\"ns_per_vertex_log2v\":%.2f,\"pops\":%zu,\"reopened\":%zu,\"scratch_bytes\":%zu,"
               "\"mmg100_s\":%.6f,\"mmg100_sweeps_run\":%d,\"mmg100_converged\":%s,"
               "\"speedup_vs_mmg100\":%.2f,\"mmg100_max_above_rmk\":%.4f,\"mmg100_mean_above_rmk\":%.4f,"
               "\"mmg_sweeps_to_converge\":%d,\"mmg_converged_max_above_rmk\":%.4f,"
               "\"mmg_converged_mean_above_rmk\":%.4f,"
               "\"list100_s\":%.6f,\"list100_sweeps_run\":%d,\"speedup_vs_list100\":%.2f,"
               "\"list100_last_changing_sweep\":%d,"
               "\"list100_max_above_rmk\":%.4f,\"list100_mean_above_rmk\":%.4f,"
               "\"list_sweeps_to_converge\":%d,\"dijkstra_s\":%.6f,\"dijkstra_ns_per_vertex\":%.1f,"
               "\"dijkstra_equals_converged_sweeps\":%s,\"rmk_over_dijkstra\":%.2f,"
               "\"list100_over_dijkstra\":%.2f}\n",
               RMK_REAL_NAME, RMK_INDEX_BITS, nv, nt, best, (double)nv / best, 1e9 * best / (double)nv,
               1e9 * best / ((double)nv * log2((double)nv)), rep.pops, rep.reopened,
               (size_t)RMK_GRADLIMIT_SCRATCH_BYTES(nv), best_mmg, mmg_run, mmg_conv_flag ? "true" : "false",
               best_mmg / best, mmg_max, mmg_mean, mmg_conv, mmgc_max, mmgc_mean,
               best_sw, list_run, best_sw / best, list_last, list_max, list_mean, list_conv, best_dij,
               1e9 * best_dij / (double)nv, dij_differ == 0 ? "true" : "false", best / best_dij,
               best_sw / best_dij);
        fflush(stdout);
        free(xy); free(tri); free(h0); free(h); free(hs); free(hd); free(flag); free(ed); free(buf);
        free(gr.off); free(gr.to); free(gr.l);
        free(dw.heap); free(dw.pos); free(dw.sq); free(dw.tmp); free(dw.ka); free(dw.kb);
    }
    return 0;
}
