/*
 * meshio_cli.c - the commands of the host tool `rmk` (see rmk_cli.h).
 */
#include "rmk_cli.h"
#include "cli_size.h"
#include "cli_svg.h"
#include "meshio.h"
#include "rmk_mesh2.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define EXIT_USAGE 2

static const char usage_main[] =
    "usage: rmk COMMAND [ARGS]\n"
    "\n"
    "commands:\n"
    "  convert IN OUT   convert a mesh; formats by extension:\n"
    "                   .msh  (read Gmsh MSH 2.2/4.1 ASCII, write 2.2 ASCII)\n"
    "                   .mesh (read/write Medit; sizes in the .sol beside it)\n"
    "                   .vtk  (write legacy VTK ASCII)\n"
    "                   .svg  (write a picture coloured by quality)\n"
    "  svg IN OUT.svg [--field NAME [--log]]\n"
    "                   a picture coloured by quality or by a node field\n"
    "  quality FILE     print the quality statistics of a mesh as one JSON object\n"
    "  gradlimit IN -g G -o OUT\n"
    "                   limit the gradient of a node size field to G\n"
    "  sizefield IN --error FIELD -p P --hmin A --hmax B --tol T -o OUT\n"
    "                   a size field from an error indicator, gradient-limited\n"
    "  mesh CASE -o OUT generate a mesh of a benchmark case (rmk mesh --help lists them)\n"
    "  remesh IN -o OUT remesh a mesh to its size field, boundary from the mesh itself\n"
    "  move CASE --steps N -o DIR\n"
    "                   a moving-mesh demo: SVG frames, one JSON line per period\n"
    "  help [COMMAND]   show this help, or the help of one command\n"
    "\n"
    "exit status: 0 success, 1 I/O, format or mesh error, 2 usage error\n";

static const char usage_convert[] =
    "usage: rmk convert IN OUT\n"
    "\n"
    "Reads IN (.msh: MSH 2.2 or 4.1 ASCII; .mesh: Medit, with IN's .sol if present,\n"
    "as field \"h\") and writes OUT (.msh: MSH 2.2 ASCII with every node field as\n"
    "$NodeData; .mesh: Medit, the first scalar field into OUT's .sol; .vtk: legacy\n"
    "VTK with point data for each field and cell data \"quality\"; .svg: the\n"
    "triangles coloured by quality, red (0) -> yellow -> green (1), with a legend).\n";

static const char usage_quality[] =
    "usage: rmk quality FILE\n"
    "\n"
    "Reads FILE (.msh or .mesh), removes unused nodes, imports it into the rmk\n"
    "kernel and prints one JSON object on stdout:\n"
    "  {\"file\":..., \"vertices\":N, \"triangles\":N, \"min_q\":Q, \"mean_q\":Q,\n"
    "   \"histogram\":[10 counts, bin k = q in [k/10,(k+1)/10)], \"boundary_edges\":N,\n"
    "   \"inverted\":N, \"degenerate\":N, \"reoriented\":N}\n"
    "inverted = triangles clockwise as stored in the file, degenerate = zero\n"
    "area; q = 2 r_in / r_out.\n";

static const char usage_help[] = "usage: rmk help [COMMAND]\n";

typedef int (*cmd_fn)(int nargs, char **args, const char *prog, FILE *out, FILE *err);

static int usage_error(FILE *err, const char *usage, const char *fmt, const char *arg)
{
    fputs("rmk: ", err);
    fprintf(err, fmt, arg);
    fputs("\n", err);
    fputs(usage, err);
    return EXIT_USAGE;
}

/* Splits the arguments of a command into positionals; handles --help.
 * Returns -1 when help was printed (exit 0), -2 on a usage error. */
static int positionals(int argc, char **argv, char **pos, int maxpos, int *npos, const char *usage,
                       FILE *out, FILE *err)
{
    int i, only_pos = 0;
    *npos = 0;
    for (i = 0; i < argc; i++) {
        const char *a = argv[i];
        if (!only_pos && strcmp(a, "--") == 0) { only_pos = 1; continue; }
        if (!only_pos && a[0] == '-' && a[1] != '\0') {
            if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) { fputs(usage, out); return -1; }
            usage_error(err, usage, "unknown option '%s'", a);
            return -2;
        }
        if (*npos >= maxpos) { usage_error(err, usage, "too many arguments (extra '%s')", a); return -2; }
        pos[(*npos)++] = argv[i];
    }
    return 0;
}

static void notes(const char *path, const meshio_mesh *m, FILE *err)
{
    if (m->skipped_other > 0)
        fprintf(err, "rmk: note: %s: skipped %zu elements of unsupported types (kept only 3-node triangles)\n",
                path, m->skipped_other);
}

static int cmd_convert(int argc, char **argv, const char *prog, FILE *out, FILE *err)
{
    char *pos[2];
    int npos, rc;
    meshio_mesh m;
    meshio_error e;
    meshio_format fin, fout;
    (void)prog;
    rc = positionals(argc, argv, pos, 2, &npos, usage_convert, out, err);
    if (rc == -1) return 0;
    if (rc == -2) return EXIT_USAGE;
    if (npos != 2) return usage_error(err, usage_convert, "%s", "convert needs IN and OUT");
    fin = meshio_format_of(pos[0]);
    fout = meshio_format_of(pos[1]);
    if (!meshio_can_read(fin))
        return usage_error(err, usage_convert, "cannot read '%s' (input must be .msh or .mesh)", pos[0]);
    if (!meshio_can_write(fout))
        return usage_error(err, usage_convert, "cannot write '%s' (output must be .msh, .mesh, .vtk or .svg)", pos[1]);
    meshio_init(&m);
    if (meshio_read(pos[0], &m, &e) != 0) {
        fprintf(err, "rmk: %s\n", e.msg);
        return 1;
    }
    notes(pos[0], &m, err);
    rc = meshio_write(pos[1], &m, &e);
    meshio_free(&m);
    if (rc != 0) {
        fprintf(err, "rmk: %s\n", e.msg);
        return 1;
    }
    return 0;
}

static void json_string(FILE *out, const char *s)
{
    fputc('"', out);
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\') { fputc('\\', out); fputc((int)c, out); }
        else if (c < 0x20) fprintf(out, "\\u%04x", c);
        else fputc((int)c, out);
    }
    fputc('"', out);
}

static int is_vertex_status(int st)
{
    return st == RMK_E_NONFINITE || st == RMK_E_NONMANIFOLD_VERTEX || st == RMK_E_ISOLATED;
}

/* Statistics straight from the file's arrays, for a mesh the kernel
 * refuses (degenerate, folded, non-manifold ...): quality per triangle,
 * and boundary edges as the undirected edges used exactly once. */
typedef struct raw_edge { uint32_t lo, hi; } raw_edge;

static int raw_edge_cmp(const void *a, const void *b)
{
    const raw_edge *x = (const raw_edge *)a, *y = (const raw_edge *)b;
    if (x->lo != y->lo) return x->lo < y->lo ? -1 : 1;
    if (x->hi != y->hi) return x->hi < y->hi ? -1 : 1;
    return 0;
}

static int raw_stats(const meshio_mesh *m, rmk_mesh2_stats *st)
{
    size_t t, k, i;
    raw_edge *edges = malloc(3 * m->nt * sizeof *edges);
    double sum = 0.0;
    if (edges == NULL) return -1;
    memset(st, 0, sizeof *st);
    st->vertices = m->nv;
    st->triangles = m->nt;
    for (t = 0; t < m->nt; t++) {
        const uint32_t *c = &m->tri[3 * t];
        double q = meshio_tri_quality(&m->xy[2 * c[0]], &m->xy[2 * c[1]], &m->xy[2 * c[2]]);
        size_t bin = (size_t)(q * 10.0);
        if (bin >= RMK_QUALITY_BINS) bin = RMK_QUALITY_BINS - 1;
        st->histogram[bin]++;
        if (t == 0 || q < (double)st->min_q) st->min_q = (rmk_real)q;
        sum += q;
        for (k = 0; k < 3; k++) {
            uint32_t a = c[k], b = c[(k + 1) % 3];
            edges[3 * t + k].lo = a < b ? a : b;
            edges[3 * t + k].hi = a < b ? b : a;
        }
    }
    if (m->nt > 0) st->mean_q = (rmk_real)(sum / (double)m->nt);
    qsort(edges, 3 * m->nt, sizeof *edges, raw_edge_cmp);
    for (i = 0; i < 3 * m->nt;) {
        size_t run = 1;
        while (i + run < 3 * m->nt && raw_edge_cmp(&edges[i], &edges[i + run]) == 0) run++;
        if (run == 1) st->boundary_edges++;
        i += run;
    }
    free(edges);
    return 0;
}

static void print_quality_json(FILE *out, const char *file, const rmk_mesh2_stats *stats, size_t inverted,
                               size_t degenerate, size_t reoriented, const char *error)
{
    int k;
    fputs("{\"file\":", out);
    json_string(out, file);
    fprintf(out, ",\"valid\":%s", error == NULL ? "true" : "false");
    if (error != NULL) {
        fputs(",\"error\":", out);
        json_string(out, error);
    }
    fprintf(out, ",\"vertices\":%zu,\"triangles\":%zu,\"min_q\":%.6f,\"mean_q\":%.6f,\"histogram\":[",
            stats->vertices, stats->triangles, (double)stats->min_q, (double)stats->mean_q);
    for (k = 0; k < RMK_QUALITY_BINS; k++) fprintf(out, "%s%zu", k ? "," : "", stats->histogram[k]);
    fprintf(out, "],\"boundary_edges\":%zu,\"inverted\":%zu,\"degenerate\":%zu,\"reoriented\":%zu}\n",
            stats->boundary_edges, inverted, degenerate, reoriented);
}

static int cmd_quality(int argc, char **argv, const char *prog, FILE *out, FILE *err)
{
    char *pos[1];
    int npos, rc, st, ret = 1;
    meshio_mesh m;
    meshio_error e;
    size_t t, removed, inverted = 0, degenerate = 0, bytes;
    void *buf = NULL;
    rmk_real *xy = NULL;
    rmk_index *tri = NULL;
    rmk_arena arena;
    rmk_mesh2 mesh;
    rmk_mesh2_import_info info;
    rmk_mesh2_stats stats;
    (void)prog;
    rc = positionals(argc, argv, pos, 1, &npos, usage_quality, out, err);
    if (rc == -1) return 0;
    if (rc == -2) return EXIT_USAGE;
    if (npos != 1) return usage_error(err, usage_quality, "%s", "quality needs FILE");
    if (!meshio_can_read(meshio_format_of(pos[0])))
        return usage_error(err, usage_quality, "cannot read '%s' (input must be .msh or .mesh)", pos[0]);
    meshio_init(&m);
    if (meshio_read(pos[0], &m, &e) != 0) {
        fprintf(err, "rmk: %s\n", e.msg);
        return 1;
    }
    notes(pos[0], &m, err);
    /* Orientation as stored in the file, on the raw arrays. */
    for (t = 0; t < m.nt; t++) {
        const uint32_t *c = &m.tri[3 * t];
        double a2;
        if (c[0] == c[1] || c[1] == c[2] || c[2] == c[0]) { degenerate++; continue; }
        a2 = meshio_tri_area2(&m.xy[2 * c[0]], &m.xy[2 * c[1]], &m.xy[2 * c[2]]);
        if (a2 == 0.0) degenerate++;
        else if (a2 < 0.0) inverted++;
    }
    removed = meshio_compact(&m);
    if (removed == (size_t)-1) {
        fprintf(err, "rmk: %s: out of memory\n", pos[0]);
        goto done;
    }
    if (removed > 0) fprintf(err, "rmk: note: %s: removed %zu unused nodes\n", pos[0], removed);
    if (m.nv > RMK_MESH2_MAX_VERTICES || m.nt > RMK_MESH2_MAX_TRIANGLES) {
        fprintf(err, "rmk: %s: mesh too large for the kernel (%zu vertices, %zu triangles)\n", pos[0], m.nv, m.nt);
        goto done;
    }
    bytes = RMK_MESH2_BYTES(m.nv, m.nt) + RMK_MESH2_IMPORT_SCRATCH_BYTES(m.nv, m.nt) + 64u;
    buf = malloc(bytes);
    xy = malloc(2 * m.nv * sizeof *xy);
    tri = malloc(3 * m.nt * sizeof *tri);
    if (buf == NULL || xy == NULL || tri == NULL) {
        fprintf(err, "rmk: %s: out of memory\n", pos[0]);
        goto done;
    }
    for (t = 0; t < 2 * m.nv; t++) xy[t] = (rmk_real)m.xy[t];
    for (t = 0; t < 3 * m.nt; t++) tri[t] = (rmk_index)m.tri[t];
    {
        uintptr_t p = (uintptr_t)buf, al = (p + (RMK_ARENA_ALIGN - 1u)) & ~(uintptr_t)(RMK_ARENA_ALIGN - 1u);
        st = rmk_arena_init(&arena, (void *)al, bytes - (size_t)(al - p));
    }
    if (st == RMK_OK) st = rmk_mesh2_init(&mesh, &arena, m.nv, m.nt);
    if (st != RMK_OK) {
        fprintf(err, "rmk: %s: kernel setup failed: %s\n", pos[0], rmk_status_str(st));
        goto done;
    }
    memset(&info, 0, sizeof info);
    st = rmk_mesh2_import(&mesh, &arena, xy, m.nv, tri, m.nt, &info);
    if (st != RMK_OK) {
        if (is_vertex_status(st)) {
            unsigned long long tag = (info.index < m.nv) ? (m.vtag ? (unsigned long long)m.vtag[info.index]
                                                                  : (unsigned long long)info.index + 1u)
                                                         : 0ull;
            fprintf(err, "rmk: %s: kernel import failed: %s at vertex %llu (node %zu after compaction, 0-based)\n",
                    pos[0], rmk_status_str(st), tag, info.index);
        } else {
            unsigned long long tag = (info.index < m.nt) ? (m.ttag ? (unsigned long long)m.ttag[info.index]
                                                                  : (unsigned long long)info.index + 1u)
                                                         : 0ull;
            fprintf(err, "rmk: %s: kernel import failed: %s at triangle element %llu (triangle %zu, 0-based)\n",
                    pos[0], rmk_status_str(st), tag, info.index);
        }
        /* The mesh is invalid, but its quality can still be measured: print
         * the figures from the raw arrays, flagged invalid, and exit 1. */
        if (st != RMK_E_NOMEM && st != RMK_E_ARG && st != RMK_E_CAPACITY && raw_stats(&m, &stats) == 0) {
            char what[160];
            const char *name = rmk_status_str(st);
            size_t n = strcspn(name, ":");
            snprintf(what, sizeof what, "%.*s", (int)n, name);
            print_quality_json(out, pos[0], &stats, inverted, degenerate, 0u, what);
        }
        goto done;
    }
    st = rmk_mesh2_stats_compute(&mesh, &stats);
    if (st != RMK_OK) {
        fprintf(err, "rmk: %s: kernel statistics failed: %s\n", pos[0], rmk_status_str(st));
        goto done;
    }
    print_quality_json(out, pos[0], &stats, inverted, degenerate, info.reoriented, NULL);
    ret = 0;
done:
    free(buf);
    free(xy);
    free(tri);
    meshio_free(&m);
    return ret;
}

static int cmd_help(int argc, char **argv, const char *prog, FILE *out, FILE *err);

static const struct {
    const char *name;
    cmd_fn fn;
    const char *usage;
} commands[] = {
    {"convert", cmd_convert, usage_convert},
    {"quality", cmd_quality, usage_quality},
    {"svg", rmk_cmd_svg, rmk_usage_svg},
    {"gradlimit", rmk_cmd_gradlimit, rmk_usage_gradlimit},
    {"sizefield", rmk_cmd_sizefield, rmk_usage_sizefield},
    {"mesh", rmk_cmd_mesh, rmk_usage_mesh},
    {"remesh", rmk_cmd_remesh, rmk_usage_remesh},
    {"move", rmk_cmd_move, rmk_usage_move},
    {"help", cmd_help, usage_help},
};
#define NCOMMANDS (sizeof commands / sizeof commands[0])

static int cmd_help(int argc, char **argv, const char *prog, FILE *out, FILE *err)
{
    size_t i;
    (void)prog;
    if (argc == 0) { fputs(usage_main, out); return 0; }
    if (argc > 1) return usage_error(err, usage_help, "%s", "help takes at most one COMMAND");
    if (strcmp(argv[0], "--help") == 0 || strcmp(argv[0], "-h") == 0) { fputs(usage_help, out); return 0; }
    for (i = 0; i < NCOMMANDS; i++)
        if (strcmp(argv[0], commands[i].name) == 0) { fputs(commands[i].usage, out); return 0; }
    return usage_error(err, usage_main, "unknown command '%s'", argv[0]);
}

int rmk_cli(int argc, char **argv, FILE *out, FILE *err)
{
    size_t i;
    const char *cmd;
    if (argc < 2) return usage_error(err, usage_main, "%s", "missing COMMAND");
    cmd = argv[1];
    if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0) { fputs(usage_main, out); return 0; }
    for (i = 0; i < NCOMMANDS; i++)
        if (strcmp(cmd, commands[i].name) == 0) return commands[i].fn(argc - 2, argv + 2, argv[0], out, err);
    if (cmd[0] == '-') return usage_error(err, usage_main, "unknown option '%s'", cmd);
    return usage_error(err, usage_main, "unknown command '%s'", cmd);
}
