/*
 * bench_ops.c - how fast the local operators (split, collapse, flip) and
 * the density pass run on a ~10^5-triangle mesh, and the alpha/beta
 * measurement of docs/density.md. Host only (libc for timing and memory);
 * prints one JSON object per line.
 */
#define _ISOC11_SOURCE
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <time.h>
#include "rmk.h"
#include "rmk_ops.h"
#include "rmk_density.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* n x n grid of cells of size s, sheared by `shear` cells over its height,
 * alternating diagonals. */
static void grid(unsigned n, double s, double shear, rmk_real *xy, rmk_index *tri)
{
    unsigned i, j;
    size_t t = 0;
    for (j = 0; j <= n; j++)
        for (i = 0; i <= n; i++) {
            size_t v = (size_t)j * (n + 1) + i;
            xy[2 * v] = (rmk_real)(s * ((double)i + shear * (double)j / (double)n));
            xy[2 * v + 1] = (rmk_real)(s * (double)j);
        }
    for (j = 0; j < n; j++)
        for (i = 0; i < n; i++) {
            rmk_index a = (rmk_index)(j * (n + 1) + i), b = (rmk_index)(a + 1);
            rmk_index c = (rmk_index)(a + n + 1), d = (rmk_index)(c + 1);
            if (((i + j) & 1u) == 0u) {
                tri[3 * t] = a; tri[3 * t + 1] = b; tri[3 * t + 2] = d; t++;
                tri[3 * t] = a; tri[3 * t + 1] = d; tri[3 * t + 2] = c; t++;
            } else {
                tri[3 * t] = a; tri[3 * t + 1] = b; tri[3 * t + 2] = c; t++;
                tri[3 * t] = b; tri[3 * t + 1] = d; tri[3 * t + 2] = c; t++;
            }
        }
}

typedef struct fixture {
    void *buf;
    size_t bytes;
    rmk_arena arena;
    rmk_mesh2 mesh;
} fixture;

static int setup(fixture *f, unsigned n, double s, double shear, size_t max_v, size_t max_t,
                 rmk_real h)
{
    size_t nv = (size_t)(n + 1) * (n + 1), nt = 2 * (size_t)n * n, v;
    rmk_real *xy = malloc(2 * nv * sizeof *xy);
    rmk_index *tri = malloc(3 * nt * sizeof *tri);
    int rc;
    f->bytes = RMK_MESH2_BYTES(max_v, max_t) + RMK_MESH2_IMPORT_SCRATCH_BYTES(nv, nt) +
               RMK_DENSITY_BYTES(max_v, max_t) + 4096;
    f->buf = aligned_alloc(64, (f->bytes + 63) / 64 * 64);
    if (!xy || !tri || !f->buf) return -1;
    grid(n, s, shear, xy, tri);
    if (rmk_arena_init(&f->arena, f->buf, f->bytes) != RMK_OK) return -1;
    if (rmk_mesh2_init(&f->mesh, &f->arena, max_v, max_t) != RMK_OK) return -1;
    rc = rmk_mesh2_import(&f->mesh, &f->arena, xy, nv, tri, nt, NULL);
    free(xy);
    free(tri);
    for (v = 0; v < f->mesh.nv; v++) f->mesh.h[v] = h;
    f->mesh.vflag[0] |= RMK_VF_CORNER;
    f->mesh.vflag[n] |= RMK_VF_CORNER;
    f->mesh.vflag[(size_t)n * (n + 1)] |= RMK_VF_CORNER;
    f->mesh.vflag[nv - 1] |= RMK_VF_CORNER;
    return rc;
}

/* Split, collapse and flip throughput on an n x n grid (2 n^2 triangles). */
static int bench_operators(unsigned n)
{
    fixture f;
    size_t nt0 = 2 * (size_t)n * n, nv0 = (size_t)(n + 1) * (n + 1);
    size_t k = nt0 / 4; /* splits, then as many collapses */
    size_t max_t = nt0 + 2 * k + 16, max_v = nv0 + k + 16;
    size_t e, done = 0, refused = 0, flips = 0, flip_calls = 0;
    rmk_index *newv = malloc(k * sizeof *newv);
    double t0, t_split, t_coll, t_flip, t_del;
    size_t del_calls = 0, del_flips = 0;
    if (!newv || setup(&f, n, 1.0, 0.3, max_v, max_t, (rmk_real)1) != RMK_OK) return 1;
    /* Splits: every 4th half-edge of the original triangles (interior or
     * boundary, whichever it is). */
    t0 = now();
    for (e = 0; e < 3 * nt0 && done < k; e += 12) {
        rmk_index v;
        if (rmk_mesh2_split(&f.mesh, (rmk_index)e, NULL, &v, NULL) == RMK_OK) newv[done++] = v;
        else refused++;
    }
    t_split = now() - t0;
    if (rmk_mesh2_check(&f.mesh, NULL) != RMK_OK) return 1;
    /* Collapses: each new vertex back into a neighbour (m -> b, remove m). */
    {
        size_t i, cdone = 0, crefused = 0;
        t0 = now();
        for (i = 0; i < done; i++) {
            rmk_index he = f.mesh.vtri[newv[i]];
            if (rmk_mesh2_collapse(&f.mesh, he, RMK_COLLAPSE_ORG, NULL, NULL) == RMK_OK) cdone++;
            else crefused++;
        }
        t_coll = now() - t0;
        if (rmk_mesh2_check(&f.mesh, NULL) != RMK_OK) return 1;
        /* Flips: every half-edge slot in turn, unconditional. */
        t0 = now();
        for (e = 0; e < 3 * (size_t)f.mesh.nt; e++) {
            if (!rmk_mesh2_triangle_live(&f.mesh, (rmk_index)(e / 3))) continue;
            flip_calls++;
            if (rmk_mesh2_flip(&f.mesh, (rmk_index)e, NULL) == RMK_OK) flips++;
        }
        t_flip = now() - t0;
        if (rmk_mesh2_check(&f.mesh, NULL) != RMK_OK) return 1;
        /* Delaunay flip_if sweep (mostly "not wanted" after the above). */
        t0 = now();
        for (e = 0; e < 3 * (size_t)f.mesh.nt; e++) {
            bool fl = false;
            if (!rmk_mesh2_triangle_live(&f.mesh, (rmk_index)(e / 3))) continue;
            del_calls++;
            if (rmk_mesh2_flip_if(&f.mesh, (rmk_index)e, RMK_FLIP_DELAUNAY, 0, &fl, NULL) == RMK_OK && fl)
                del_flips++;
        }
        t_del = now() - t0;
        if (rmk_mesh2_check(&f.mesh, NULL) != RMK_OK) return 1;
        printf("{\"bench\":\"ops\",\"real\":\"%s\",\"index_bits\":%d,\"triangles\":%zu,"
               "\"splits\":%zu,\"split_refused\":%zu,\"split_per_s\":%.0f,\"split_ns\":%.1f,"
               "\"collapses\":%zu,\"collapse_refused\":%zu,\"collapse_per_s\":%.0f,\"collapse_ns\":%.1f,"
               "\"flip_calls\":%zu,\"flips\":%zu,\"flip_per_s\":%.0f,\"flip_ns\":%.1f,"
               "\"delaunay_calls\":%zu,\"delaunay_flips\":%zu,\"delaunay_call_ns\":%.1f}\n",
               RMK_REAL_NAME, RMK_INDEX_BITS, nt0, done, refused, (double)done / t_split,
               1e9 * t_split / (double)(done + refused), cdone, crefused, (double)cdone / t_coll,
               1e9 * t_coll / (double)(cdone + crefused), flip_calls, flips,
               (double)flip_calls / t_flip, 1e9 * t_flip / (double)flip_calls, del_calls, del_flips,
               1e9 * t_del / (double)del_calls);
    }
    free(newv);
    free(f.buf);
    return 0;
}

typedef struct ramp { double cx, cy, h0, g, hmax; } ramp;

static rmk_real ramp_h(const rmk_real p[2], void *ctx)
{
    const ramp *r = ctx;
    double dx = (double)p[0] - r->cx, dy = (double)p[1] - r->cy;
    double h = r->h0 + r->g * sqrt(dx * dx + dy * dy);
    return (rmk_real)(h < r->hmax ? h : r->hmax);
}

/* Density passes on an n x n grid of the unit square against a ramp that
 * refines around c and coarsens far from it: operations per second. */
static int bench_density(unsigned n, double h0, double g, double hmax, size_t max_t)
{
    fixture f;
    ramp r = { 0.37, 0.41, h0, g, hmax };
    rmk_density_options o;
    size_t splits = 0, coll = 0, visits = 0, passes = 0, t_start;
    double t0, t = 0, tmeasure;
    rmk_density_stats s;
    rmk_mesh2_stats ms;
    if (setup(&f, n, 1.0 / n, 0.0, max_t / 2 + 16, max_t, (rmk_real)1) != RMK_OK) return 1;
    t_start = 2 * (size_t)n * n;
    rmk_density_defaults(&o);
    o.size.fn = ramp_h;
    o.size.ctx = &r;
    for (passes = 0; passes < 30; passes++) {
        rmk_density_report rep;
        int st;
        t0 = now();
        st = rmk_density_pass(&f.mesh, &f.arena, &o, &rep);
        t += now() - t0;
        if (st != RMK_OK || rmk_mesh2_check(&f.mesh, NULL) != RMK_OK) return 1;
        splits += rep.splits;
        coll += rep.collapses;
        visits += rep.visited;
        if (rep.splits + rep.collapses == 0) break;
    }
    t0 = now();
    rmk_density_measure(&f.mesh, &o, &s);
    tmeasure = now() - t0;
    rmk_mesh2_stats_compute(&f.mesh, &ms);
    printf("{\"bench\":\"density\",\"real\":\"%s\",\"index_bits\":%d,\"start_triangles\":%zu,"
           "\"end_triangles\":%zu,\"passes\":%zu,\"splits\":%zu,\"collapses\":%zu,\"visits\":%zu,"
           "\"seconds\":%.4f,\"ops_per_s\":%.0f,\"visits_per_s\":%.0f,\"in_range\":%.4f,"
           "\"measure_s\":%.5f,\"min_q\":%.3f,\"mean_q\":%.3f}\n",
           RMK_REAL_NAME, RMK_INDEX_BITS, t_start, ms.triangles, passes, splits, coll, visits, t,
           (double)(splits + coll) / t, (double)visits / t,
           1.0 - (double)(s.short_edges + s.long_edges) / (double)s.edges, tmeasure,
           (double)ms.min_q, (double)ms.mean_q);
    free(f.buf);
    return 0;
}

/* The alpha / beta measurement: the case (4 x 4 grid of the unit
 * square, h = min(0.25, 0.0025 + g |x - c|)), passes until nothing changes. */
static int sweep(double alpha, double beta, double g)
{
    fixture f;
    ramp r = { 0.37, 0.41, 0.0025, g, 0.25 };
    rmk_density_options o;
    rmk_density_stats s;
    rmk_mesh2_stats ms;
    size_t passes, nedges = 0;
    double sum = 0;
    size_t e;
    if (setup(&f, 4, 0.25, 0.0, 40000, 80000, (rmk_real)1) != RMK_OK) return 1;
    rmk_density_defaults(&o);
    o.alpha = (rmk_real)alpha;
    o.beta = (rmk_real)beta;
    o.size.fn = ramp_h;
    o.size.ctx = &r;
    for (passes = 0; passes < 40; passes++) {
        rmk_density_report rep;
        if (rmk_density_pass(&f.mesh, &f.arena, &o, &rep) != RMK_OK) return 1;
        if (rmk_mesh2_check(&f.mesh, NULL) != RMK_OK) return 1;
        if (rep.splits + rep.collapses == 0) break;
    }
    rmk_density_measure(&f.mesh, &o, &s);
    rmk_mesh2_stats_compute(&f.mesh, &ms);
    for (e = 0; e < 3 * (size_t)f.mesh.nt; e++) { /* mean l/h */
        rmk_index he = (rmk_index)e, tw = f.mesh.adj[he], a, b;
        rmk_real p[2];
        double dx, dy;
        if (!rmk_mesh2_triangle_live(&f.mesh, (rmk_index)(e / 3)) || (tw != RMK_NONE && tw < he)) continue;
        a = f.mesh.tri[he];
        b = f.mesh.tri[rmk_edge_next(he)];
        p[0] = (rmk_real)0.5 * (f.mesh.xy[2 * a] + f.mesh.xy[2 * b]);
        p[1] = (rmk_real)0.5 * (f.mesh.xy[2 * a + 1] + f.mesh.xy[2 * b + 1]);
        dx = (double)(f.mesh.xy[2 * a] - f.mesh.xy[2 * b]);
        dy = (double)(f.mesh.xy[2 * a + 1] - f.mesh.xy[2 * b + 1]);
        sum += sqrt(dx * dx + dy * dy) / (double)ramp_h(p, &r);
        nedges++;
    }
    printf("{\"bench\":\"density_sweep\",\"real\":\"%s\",\"g\":%.2f,\"alpha\":%.2f,\"beta\":%.2f,"
           "\"passes\":%zu,\"triangles\":%zu,\"edges\":%zu,\"short\":%zu,\"long\":%zu,"
           "\"in_range\":%.4f,\"mean_ratio\":%.3f,\"min_q\":%.3f,\"mean_q\":%.3f}\n",
           RMK_REAL_NAME, g, alpha, beta, passes, ms.triangles, s.edges, s.short_edges,
           s.long_edges, 1.0 - (double)(s.short_edges + s.long_edges) / (double)s.edges,
           sum / (double)nedges, (double)ms.min_q, (double)ms.mean_q);
    free(f.buf);
    return 0;
}

int main(void)
{
    static const double ab[][2] = { { 1.2, 0.5 },  { 1.33, 0.5 }, { 1.41, 0.5 }, { 1.5, 0.4 },
                                    { 1.5, 0.5 },  { 1.5, 0.6 },  { 1.5, 0.75 }, { 1.7, 0.5 },
                                    { 2.0, 0.5 },  { 2.0, 0.7 },  { 2.0, 1.0 } };
    static const double gs[] = { 0.3, 0.1 };
    size_t i, j;
    if (bench_operators(224)) return 1; /* 100352 triangles */
    /* Coarse start refined toward c: 100 x finer, ~10^5 triangles. */
    if (bench_density(16, 0.0004, 0.05, 0.06, 400000)) return 1;
    /* A 10^5-triangle start that mostly coarsens and refines around c. */
    if (bench_density(224, 0.001, 0.2, 0.05, 400000)) return 1;
    for (j = 0; j < sizeof gs / sizeof gs[0]; j++)
        for (i = 0; i < sizeof ab / sizeof ab[0]; i++)
            if (sweep(ab[i][0], ab[i][1], gs[j])) return 1;
    return 0;
}
