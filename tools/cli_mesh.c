/*
 * cli_mesh.c - `rmk mesh CASE` (a mesh from nothing for the CASES.md cases)
 * and `rmk remesh IN` (an existing mesh to its size field).
 */
#define _POSIX_C_SOURCE 200809L
#include "cases.h"
#include "cli_size.h"
#include "kmesh.h"
#include "meshio.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define EXIT_USAGE 2

const char rmk_usage_mesh[] =
    "usage: rmk mesh CASE [-s SCALE] [--max-iter N] [--quiet] -o OUT\n"
    "\n"
    "Generates a mesh of a public benchmark case (../shared/docs/CASES.md) from its\n"
    "domain and size function alone: a coarse lattice cut to the domain, then\n"
    "density control, springs, projection and flips (rmk_generate). SCALE\n"
    "multiplies h. Prints a progress line on stderr during long runs and one JSON\n"
    "summary on stdout (with the bar: the better of DistMesh and Gmsh).\n"
    "\n"
    "cases:\n";

const char rmk_usage_remesh[] =
    "usage: rmk remesh IN [--field NAME | --sol FILE] [-g G | --hgrad R | --no-limit]\n"
    "                  [--max-iter N] [--background] [--quiet] -o OUT\n"
    "\n"
    "Remeshes IN to its per-node size field (default field \"h0\"; see gradlimit),\n"
    "gradient-limited first (default G = 0.3). The domain is IN's own boundary\n"
    "(rmk_bsdf), with corners sharper than 30 degrees kept fixed. OUT gets the\n"
    "new mesh with its sizes as field \"h\". Progress on stderr, one JSON line on\n"
    "stdout.\n"
    "  --background  the size at any point is interpolated on the old mesh, kept\n"
    "                as a background (rmk_bgmesh, at most 40 / 72 bytes per old\n"
    "                vertex for float / double; docs/bgmesh.md); without it the\n"
    "                sizes travel with the vertices (a split takes the mean).\n"
    "                The summary then has background_bytes and its per-vertex value.\n";

static double seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int usage(FILE *err, const char *text, const char *what, const char *arg)
{
    fprintf(err, "rmk: %s%s%s\n", what, arg ? " " : "", arg ? arg : "");
    fputs(text, err);
    return EXIT_USAGE;
}

static int parse_num(const char *s, double *out)
{
    char *end;
    errno = 0;
    *out = strtod(s, &end);
    return end != s && *end == '\0' && errno == 0 && isfinite(*out);
}

/* Mean of l / h over the edges, h from the size source at the midpoint. */
static double mean_l_over_h(const rmk_mesh2 *m, const rmk_density_size *size)
{
    size_t e, n = 0;
    double sum = 0.0;
    for (e = 0; e < 3u * (size_t)m->nt; e++) {
        rmk_index o = m->adj[e];
        const rmk_real *a, *b;
        rmk_real mid[2], h;
        double dx, dy;
        if (!rmk_mesh2_triangle_live(m, rmk_edge_tri((rmk_index)e))) continue;
        if (o != RMK_NONE && o < e) continue; /* each edge once */
        a = &m->xy[2 * (size_t)m->tri[e]];
        b = &m->xy[2 * (size_t)m->tri[rmk_edge_next((rmk_index)e)]];
        mid[0] = (a[0] + b[0]) / 2;
        mid[1] = (a[1] + b[1]) / 2;
        if (size->fn != NULL) h = size->fn(mid, size->ctx);
        else h = (m->h[m->tri[e]] + m->h[m->tri[rmk_edge_next((rmk_index)e)]]) / 2;
        dx = (double)(b[0] - a[0]);
        dy = (double)(b[1] - a[1]);
        sum += sqrt(dx * dx + dy * dy) / (double)h;
        n++;
    }
    return n ? sum / (double)n : 0.0;
}

/* Runs the driver to its end in slices, with a progress line per second. */
static int drive(rmk_remesh *r, rmk_remesh_report *rep, int quiet, FILE *err, double t0)
{
    double last = t0;
    int st;
    for (;;) {
        st = rmk_remesh_step(r, 200000u, rep);
        if (st == RMK_E_BUDGET) st = RMK_OK; /* a slice spent: the mesh is valid, go on */
        if (st != RMK_OK || rep->stop != RMK_REMESH_RUNNING) return st;
        if (!quiet && seconds() - last > 1.0) {
            last = seconds();
            fprintf(err, "rmk: %.1f s: iteration %zu, %zu splits, %zu collapses, %zu flips, min q %.3f\n",
                    last - t0, rep->iterations, rep->splits, rep->collapses, rep->flips, (double)rep->min_q);
        }
    }
}

/* A far-field shortcut for an expensive domain (the mesh's own boundary,
 * rmk_bsdf: a query far inside scans every segment within its distance).
 * The box is cut into cells of side cs; the first query in a cell asks the
 * exact phi at its centre c once; if |phi(c)| > FAR_CELLS * cs, every point
 * of the cell is at distance > |phi(c)| - cs/sqrt(2) > 0 with the same
 * sign (phi is 1-Lipschitz), and the cell answers phi(c) moved by cs/sqrt(2)
 * towards 0: the right sign, a bound on the distance. Elsewhere (near the
 * boundary, where projections and their gradients are taken) and outside
 * the box the exact phi is returned. The answer depends on p only, not on
 * the order of the queries. The kernel asks phi far from the boundary only
 * for its sign (an interior vertex stays inside). */
#define FAR_CELLS 3.0
typedef struct far_sdf {
    rmk_sdf exact;
    double x0, y0, cs;
    size_t nx, ny;
    double *cell; /* [nx ny]: NAN = not asked yet, 0 = near, else the bound */
} far_sdf;

static rmk_real far_phi(const rmk_real p[2], void *ctx)
{
    far_sdf *f = (far_sdf *)ctx;
    double fx = ((double)p[0] - f->x0) / f->cs, fy = ((double)p[1] - f->y0) / f->cs;
    size_t i, j, k;
    double v;
    if (!(fx >= 0.0 && fy >= 0.0 && fx < (double)f->nx && fy < (double)f->ny)) return f->exact.phi(p, f->exact.ctx);
    i = (size_t)fx;
    j = (size_t)fy;
    k = j * f->nx + i;
    v = f->cell[k];
    if (isnan(v)) {
        rmk_real c[2];
        double d, hd = f->cs * 0.70710678118654752;
        c[0] = (rmk_real)(f->x0 + ((double)i + 0.5) * f->cs);
        c[1] = (rmk_real)(f->y0 + ((double)j + 0.5) * f->cs);
        d = (double)f->exact.phi(c, f->exact.ctx);
        v = fabs(d) > FAR_CELLS * f->cs ? (d > 0.0 ? d - hd : d + hd) : 0.0;
        f->cell[k] = v;
    }
    return v != 0.0 ? (rmk_real)v : f->exact.phi(p, f->exact.ctx);
}

/* Cells over the mesh's box (one cell of margin), side about the mean
 * boundary edge, at most 512 per side. Returns -1 without memory. */
static int far_init(far_sdf *f, const rmk_sdf *exact, const rmk_mesh2 *m, size_t nbe)
{
    double b[4], per = 0.0, cs;
    size_t v, e, n;
    f->exact = *exact;
    f->cell = NULL;
    b[0] = b[2] = (double)m->xy[0];
    b[1] = b[3] = (double)m->xy[1];
    for (v = 0; v < m->nv; v++) {
        double x = (double)m->xy[2 * v], y = (double)m->xy[2 * v + 1];
        if (!rmk_mesh2_vertex_live(m, (rmk_index)v)) continue;
        if (x < b[0]) b[0] = x;
        if (x > b[2]) b[2] = x;
        if (y < b[1]) b[1] = y;
        if (y > b[3]) b[3] = y;
    }
    for (e = 0; e < 3u * (size_t)m->nt; e++) {
        const rmk_real *a, *c;
        if (!rmk_mesh2_triangle_live(m, rmk_edge_tri((rmk_index)e)) || m->adj[e] != RMK_NONE) continue;
        a = &m->xy[2 * (size_t)m->tri[e]];
        c = &m->xy[2 * (size_t)m->tri[rmk_edge_next((rmk_index)e)]];
        per += hypot((double)(c[0] - a[0]), (double)(c[1] - a[1]));
    }
    cs = nbe > 0 ? per / (double)nbe : 0.0;
    if ((b[2] - b[0]) / 512.0 > cs) cs = (b[2] - b[0]) / 512.0;
    if ((b[3] - b[1]) / 512.0 > cs) cs = (b[3] - b[1]) / 512.0;
    if (!(cs > 0.0)) return -1;
    f->cs = cs;
    f->x0 = b[0] - cs;
    f->y0 = b[1] - cs;
    f->nx = (size_t)((b[2] - b[0]) / cs) + 3;
    f->ny = (size_t)((b[3] - b[1]) / cs) + 3;
    n = f->nx * f->ny;
    f->cell = malloc(n * sizeof *f->cell);
    if (f->cell == NULL) return -1;
    for (v = 0; v < n; v++) f->cell[v] = NAN;
    return 0;
}

static void print_summary(FILE *out, const char *command, const char *name, const rmk_mesh2 *m,
                          const rmk_remesh_report *rep, double lh, double secs, size_t arena_peak,
                          const tool_case *c)
{
    rmk_mesh2_stats st;
    rmk_mesh2_stats_compute(m, &st);
    fprintf(out,
            "{\"command\":\"%s\",\"case\":\"%s\",\"vertices\":%zu,\"triangles\":%zu,\"min_q\":%.4f,"
            "\"mean_q\":%.4f,\"mean_l_over_h\":%.4f,\"stop\":\"%s\",\"iterations\":%zu,\"splits\":%zu,"
            "\"collapses\":%zu,\"flips\":%zu,\"time_s\":%.3f,\"arena_peak_bytes\":%zu,"
            "\"bytes_per_vertex\":%.1f",
            command, name, st.vertices, st.triangles, (double)st.min_q, (double)st.mean_q, lh,
            rmk_remesh_stop_str(rep->stop), rep->iterations, rep->splits, rep->collapses, rep->flips, secs,
            arena_peak, st.vertices ? (double)arena_peak / (double)st.vertices : 0.0);
    if (c != NULL)
        fprintf(out, ",\"bar_min_q\":%.3f,\"bar_mean_q\":%.3f,\"meets_bar\":%s", c->bar_min_q, c->bar_mean_q,
                ((double)st.min_q >= c->bar_min_q && (double)st.mean_q >= c->bar_mean_q && lh >= 0.9 && lh <= 1.1)
                    ? "true" : "false");
    fputs("}\n", out);
}

int rmk_cmd_mesh(int argc, char **argv, const char *prog, FILE *out, FILE *err)
{
    const char *name = NULL, *outp = NULL;
    double scale = 1.0, max_iter = 0.0, t0, secs;
    int i, quiet = 0, st, ret = 1;
    tool_case c;
    rmk_sdf sdf;
    rmk_real box[4];
    size_t est = 0, max_v, max_t, bytes, gx, gy;
    void *buf = NULL;
    rmk_arena arena;
    rmk_mesh2 mesh;
    rmk_generate_params gp;
    rmk_generate_info gi;
    rmk_remesh_params rp;
    rmk_remesh r;
    rmk_remesh_report rep;
    (void)prog;
    for (i = 0; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            int k;
            fputs(rmk_usage_mesh, out);
            for (k = 0; tool_case_names[k] != NULL; k++)
                fprintf(out, "  %-15s %s\n", tool_case_names[k], tool_case_what(tool_case_names[k]));
            return 0;
        } else if (strcmp(a, "-s") == 0 && i + 1 < argc) {
            if (!parse_num(argv[++i], &scale) || scale <= 0.0) return usage(err, rmk_usage_mesh, "-s needs a number > 0, not", argv[i]);
        } else if (strcmp(a, "--max-iter") == 0 && i + 1 < argc) {
            if (!parse_num(argv[++i], &max_iter) || max_iter < 1.0) return usage(err, rmk_usage_mesh, "--max-iter needs N >= 1, not", argv[i]);
        } else if (strcmp(a, "--quiet") == 0) quiet = 1;
        else if (strcmp(a, "-o") == 0 && i + 1 < argc) outp = argv[++i];
        else if (a[0] == '-') return usage(err, rmk_usage_mesh, "unknown or incomplete option", a);
        else if (name == NULL) name = a;
        else return usage(err, rmk_usage_mesh, "unexpected argument", a);
    }
    if (name == NULL || outp == NULL) return usage(err, rmk_usage_mesh, "mesh needs CASE and -o OUT", NULL);
    if (tool_case_setup(&c, name, scale) != 0) return usage(err, rmk_usage_mesh, "unknown case", name);
    if (!meshio_can_write(meshio_format_of(outp))) return usage(err, rmk_usage_mesh, "cannot write", outp);
    rmk_geom_sdf(&c.geom, &sdf);
    rmk_geom_bbox(&c.geom, box);
    /* Capacity from the area and h: triangles ~ integral of 1 / (sqrt(3)/4 h^2). */
    {
        double ex = 0.0;
        const size_t n = 256;
        double cw = (double)(box[2] - box[0]) / (double)n, ch = (double)(box[3] - box[1]) / (double)n;
        for (gy = 0; gy < n; gy++)
            for (gx = 0; gx < n; gx++) {
                rmk_real p[2];
                double h;
                p[0] = box[0] + (rmk_real)(((double)gx + 0.5) * cw);
                p[1] = box[1] + (rmk_real)(((double)gy + 0.5) * ch);
                if (sdf.phi(p, sdf.ctx) > 0) continue;
                h = (double)tool_case_h(p, &c);
                ex += cw * ch / (0.4330127 * h * h);
            }
        est = (size_t)ex;
    }
    max_t = 2 * est + 400;
    max_v = max_t / 2 + 400;
    if (max_t > RMK_MESH2_MAX_TRIANGLES || max_v > RMK_MESH2_MAX_VERTICES) {
        fprintf(err, "rmk: %s at scale %g needs about %zu triangles: too many for this build\n", name, scale, est);
        return 1;
    }
    bytes = RMK_MESH2_BYTES(max_v, max_t) + RMK_GENERATE_SCRATCH_BYTES(4 * max_v, max_v, max_t) +
            RMK_REMESH_BYTES(max_v, max_t) + 4096;
    buf = tool_arena_alloc(bytes);
    if (buf == NULL) { fprintf(err, "rmk: out of memory\n"); return 1; }
    t0 = seconds();
    st = rmk_arena_init(&arena, buf, bytes);
    if (st == RMK_OK) st = rmk_mesh2_init(&mesh, &arena, max_v, max_t);
    memset(&gp, 0, sizeof gp);
    gp.sdf = &sdf;
    gp.box[0] = box[0]; gp.box[1] = box[1]; gp.box[2] = box[2]; gp.box[3] = box[3];
    if (c.uniform_h > 0.0) { /* a uniform size: the generator calibrates its lattice */
        gp.size.fn = NULL;
        gp.h0 = (rmk_real)c.uniform_h;
    } else {
        gp.size.fn = tool_case_h;
        gp.size.ctx = &c;
    }
    gp.fixed = c.nfixed ? c.fixed : NULL;
    gp.n_fixed = c.nfixed;
    gp.max_lattice = 4 * max_v;
    if (st == RMK_OK) st = rmk_generate_start(&mesh, &arena, &gp, &gi);
    if (st != RMK_OK) {
        fprintf(err, "rmk: %s: generating the start mesh failed: %s\n", name, rmk_status_str(st));
        goto done;
    }
    rmk_remesh_defaults(&rp, &sdf);
    rp.size = gp.size;
    if (max_iter >= 1.0) rp.max_iter = (size_t)max_iter;
    st = rmk_remesh_init(&r, &mesh, &arena, &rp);
    if (st == RMK_OK) st = drive(&r, &rep, quiet, err, t0);
    if (st != RMK_OK) {
        fprintf(err, "rmk: %s: remeshing failed: %s\n", name, rmk_status_str(st));
        goto done;
    }
    secs = seconds() - t0;
    if (rmk_mesh2_check(&mesh, NULL) != RMK_OK) {
        fprintf(err, "rmk: %s: internal error: the mesh fails its check\n", name);
        goto done;
    }
    if (tool_kmesh_write(&mesh, outp, err) != 0) goto done;
    print_summary(out, "mesh", name, &mesh, &rep, mean_l_over_h(&mesh, &rp.size), secs, rmk_arena_peak(&arena), &c);
    rmk_remesh_end(&r);
    ret = 0;
done:
    free(buf);
    return ret;
}

int rmk_cmd_remesh(int argc, char **argv, const char *prog, FILE *out, FILE *err)
{
    const char *in = NULL, *outp = NULL, *field = "h0", *sol = NULL;
    double g = 0.3, hgrad = -1.0, max_iter = 0.0, t0, secs, est = 0.0;
    int i, quiet = 0, no_limit = 0, have_g = 0, background = 0, st, ret = 1;
    rmk_bgmesh bg;
    size_t bg_bytes = 0, bg_nv = 0;
    meshio_mesh m;
    meshio_error e;
    const meshio_field *f;
    tool_kmesh k;
    size_t v, t, removed, max_v, max_t, ne, cells, corners;
    rmk_bsdf bsdf;
    rmk_sdf sdf, exact_sdf;
    far_sdf far;
    rmk_remesh_params rp;
    rmk_remesh r;
    rmk_remesh_report rep;
    rmk_real *h0 = NULL;
    (void)prog;
    far.cell = NULL;
    for (i = 0; i < argc; i++) {
        const char *a = argv[i];
        int nx = i + 1 < argc;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) { fputs(rmk_usage_remesh, out); return 0; }
        else if (strcmp(a, "--field") == 0 && nx) field = argv[++i];
        else if (strcmp(a, "--sol") == 0 && nx) sol = argv[++i];
        else if (strcmp(a, "-o") == 0 && nx) outp = argv[++i];
        else if (strcmp(a, "--quiet") == 0) quiet = 1;
        else if (strcmp(a, "--no-limit") == 0) no_limit = 1;
        else if (strcmp(a, "--background") == 0) background = 1;
        else if (strcmp(a, "-g") == 0 && nx) {
            have_g = 1;
            if (!parse_num(argv[++i], &g) || g <= 0.0) return usage(err, rmk_usage_remesh, "-g needs a number > 0, not", argv[i]);
        } else if (strcmp(a, "--hgrad") == 0 && nx) {
            if (!parse_num(argv[++i], &hgrad) || hgrad <= 1.0) return usage(err, rmk_usage_remesh, "--hgrad needs a ratio > 1, not", argv[i]);
            g = log(hgrad);
        } else if (strcmp(a, "--max-iter") == 0 && nx) {
            if (!parse_num(argv[++i], &max_iter) || max_iter < 1.0) return usage(err, rmk_usage_remesh, "--max-iter needs N >= 1, not", argv[i]);
        } else if (a[0] == '-') return usage(err, rmk_usage_remesh, "unknown or incomplete option", a);
        else if (in == NULL) in = a;
        else return usage(err, rmk_usage_remesh, "unexpected argument", a);
    }
    if (in == NULL || outp == NULL) return usage(err, rmk_usage_remesh, "remesh needs IN and -o OUT", NULL);
    if (have_g + (hgrad > 0.0) + no_limit > 1) return usage(err, rmk_usage_remesh, "give at most one of -g, --hgrad, --no-limit", NULL);
    if (!meshio_can_read(meshio_format_of(in))) return usage(err, rmk_usage_remesh, "cannot read", in);
    if (!meshio_can_write(meshio_format_of(outp))) return usage(err, rmk_usage_remesh, "cannot write", outp);
    meshio_init(&m);
    if (meshio_read(in, &m, &e) != 0) { fprintf(err, "rmk: %s\n", e.msg); return 1; }
    removed = meshio_compact(&m);
    if (removed == (size_t)-1) { fprintf(err, "rmk: out of memory\n"); goto done; }
    f = tool_size_field(&m, in, field, sol, err);
    if (f == NULL) goto done;
    for (v = 0; v < m.nv; v++)
        if (!(f->values[v] > 0.0) || !isfinite(f->values[v])) {
            fprintf(err, "rmk: %s: size %g at node %zu: sizes must be finite and > 0\n", in, f->values[v], v + 1);
            goto done;
        }
    /* Capacity: the new triangle count ~ sum of area / (sqrt(3)/4 h^2). */
    for (t = 0; t < m.nt; t++) {
        const uint32_t *c = &m.tri[3 * t];
        double hm = (f->values[c[0]] + f->values[c[1]] + f->values[c[2]]) / 3.0;
        est += fabs(meshio_tri_area2(&m.xy[2 * c[0]], &m.xy[2 * c[1]], &m.xy[2 * c[2]])) / 2.0 / (0.4330127 * hm * hm);
    }
    max_t = (size_t)(2.0 * est) + m.nt + 400;
    max_v = max_t / 2 + m.nv + 400;
    if (max_t > RMK_MESH2_MAX_TRIANGLES) max_t = RMK_MESH2_MAX_TRIANGLES;
    if (max_v > RMK_MESH2_MAX_VERTICES) max_v = RMK_MESH2_MAX_VERTICES;
    ne = 3 * m.nt; /* at most; the real count is known after the import */
    cells = ne < 64 ? 64 : ne;
    t0 = seconds();
    st = tool_kmesh_load_cap(&k, &m, max_v, max_t,
                             RMK_GRADLIMIT_SCRATCH_BYTES(max_v) + RMK_BSDF_BYTES(ne, cells) +
                                 RMK_REMESH_BYTES(max_v, max_t) + 4096 +
                                 (background ? 72u * m.nv + 64u : 0u),
                             in, err);
    if (st != RMK_OK) goto done;
    h0 = malloc(m.nv * sizeof *h0);
    if (h0 == NULL) { fprintf(err, "rmk: out of memory\n"); goto done_k; }
    for (v = 0; v < m.nv; v++) h0[v] = (rmk_real)f->values[v];
    if (no_limit) {
        for (v = 0; v < m.nv; v++) k.mesh.h[v] = h0[v];
    } else if ((st = rmk_gradlimit(&k.mesh, &k.arena, (rmk_real)g, h0, k.mesh.h, NULL)) != RMK_OK) {
        fprintf(err, "rmk: %s: gradient limiting failed: %s\n", in, rmk_status_str(st));
        goto done_k;
    }
    if ((st = rmk_bsdf_boundary_edges(&k.mesh, &ne)) == RMK_OK &&
        (st = rmk_bsdf_build(&bsdf, &k.mesh, &k.arena, ne < 64 ? 64 : ne)) == RMK_OK &&
        (st = rmk_bsdf_sdf(&bsdf, &exact_sdf)) == RMK_OK)
        st = rmk_bsdf_flag_corners(&k.mesh, (rmk_real)0.5235987755982988, &corners);
    if (st != RMK_OK) {
        fprintf(err, "rmk: %s: boundary distance failed: %s\n", in, rmk_status_str(st));
        goto done_k;
    }
    if (far_init(&far, &exact_sdf, &k.mesh, ne) != 0) {
        fprintf(err, "rmk: out of memory\n");
        goto done_k;
    }
    sdf.phi = far_phi;
    sdf.ctx = &far;
    rmk_remesh_defaults(&rp, &sdf);
    rp.size.fn = NULL; /* the vertex sizes mesh->h */
    if (background) {
        /* the old mesh with its (limited) sizes, copied before it changes;
         * its grid sized to keep the bar of bytes per old vertex */
        size_t bg_mark = rmk_arena_mark(&k.arena);
        size_t bg_cells = rmk_bgmesh_cells_within(&k.mesh, (RMK_REAL_DOUBLE ? 72u : 40u) * (size_t)k.mesh.nv);
        if (bg_cells == 0u) bg_cells = 1u;
        st = rmk_bgmesh_init(&bg, &k.arena, &k.mesh, k.mesh.h, &bsdf, bg_cells);
        if (st == RMK_OK) st = rmk_bgmesh_size_fn(&bg, &rp.size);
        if (st != RMK_OK) {
            fprintf(err, "rmk: %s: background mesh failed: %s\n", in, rmk_status_str(st));
            goto done_k;
        }
        bg_bytes = rmk_arena_used(&k.arena) - bg_mark;
        bg_nv = (size_t)k.mesh.nv;
    }
    if (max_iter >= 1.0) rp.max_iter = (size_t)max_iter;
    st = rmk_remesh_init(&r, &k.mesh, &k.arena, &rp);
    if (st == RMK_OK) st = drive(&r, &rep, quiet, err, t0);
    if (st != RMK_OK) {
        fprintf(err, "rmk: %s: remeshing failed: %s\n", in, rmk_status_str(st));
        goto done_k;
    }
    secs = seconds() - t0;
    if (rmk_mesh2_check(&k.mesh, NULL) != RMK_OK) {
        fprintf(err, "rmk: %s: internal error: the mesh fails its check\n", in);
        goto done_k;
    }
    if (background) {
        /* the output field "h": the background's size where each vertex is now */
        for (v = 0; v < (size_t)k.mesh.nv; v++)
            if (rmk_mesh2_vertex_live(&k.mesh, (rmk_index)v))
                k.mesh.h[v] = rmk_bgmesh_size(&k.mesh.xy[2 * v], &bg);
        fprintf(err, "rmk: background mesh: %zu bytes, %.2f per old vertex\n", bg_bytes,
                (double)bg_bytes / (double)bg_nv);
    }
    if (tool_kmesh_write(&k.mesh, outp, err) != 0) goto done_k;
    print_summary(out, "remesh", in, &k.mesh, &rep, mean_l_over_h(&k.mesh, &rp.size), secs,
                  rmk_arena_peak(&k.arena), NULL);
    rmk_remesh_end(&r);
    ret = 0;
done_k:
    tool_kmesh_free(&k);
done:
    free(far.cell);
    free(h0);
    meshio_free(&m);
    return ret;
}
