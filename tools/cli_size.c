/*
 * cli_size.c - the size-field commands of `rmk`: gradlimit (and sizefield).
 */
#define _POSIX_C_SOURCE 200809L
#include "cli_size.h"
#include "kmesh.h"
#include "meshio.h"
#include "rmk_gradlimit.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define EXIT_USAGE 2

const char rmk_usage_gradlimit[] =
    "usage: rmk gradlimit IN (-g G | --hgrad R) [--field NAME | --sol FILE] -o OUT\n"
    "                     [--method cone|triangle|edge]\n"
    "\n"
    "Limits the size gradient of a per-node size field to |grad h| <= G on the\n"
    "mesh IN: h(x) = min_y h0(y) + G dist(x, y), with distances inside the\n"
    "domain (rmk_gradlimit, docs/gradlimit.md). The size h0 is the $NodeData\n"
    "field NAME of a .msh (default \"h0\"), the field \"h\" of a .mesh (its .sol),\n"
    "or the Medit .sol FILE. OUT gets every field of IN plus the limited field\n"
    "\"h\" (for a .mesh OUT: in its .sol). Prints one JSON line with what was done.\n"
    "\n"
    "  -g G          the gradient limit, G > 0 (typical 0.2 - 0.5)\n"
    "  --hgrad R     mmg's ratio instead: G = ln(R), the same growth per unit\n"
    "                length that mmg2d's gradation h2 <= h1 + ln(R) l allows\n"
    "                (R = 1.35 gives G = 0.300)\n"
    "  --method M    cone (default), triangle or edge (the classic solvers, for\n"
    "                comparison)\n";

static int usage(FILE *err, const char *text, const char *what, const char *arg)
{
    fprintf(err, "rmk: %s%s%s\n", what, arg ? " " : "", arg ? arg : "");
    fputs(text, err);
    return EXIT_USAGE;
}

static int parse_real(const char *s, double *out)
{
    char *end;
    errno = 0;
    *out = strtod(s, &end);
    return end != s && *end == '\0' && errno == 0 && isfinite(*out);
}

static double seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The per-node field to limit: --sol FILE, else the named field. */
static const meshio_field *size_field(meshio_mesh *m, const char *in, const char *name, const char *sol,
                                      FILE *err)
{
    const meshio_field *f;
    if (sol != NULL) {
        meshio_error e;
        if (meshio_read_sol(sol, m, "rmk-sol-input", &e) != 0) {
            fprintf(err, "rmk: %s\n", e.msg);
            return NULL;
        }
        name = "rmk-sol-input";
    }
    f = meshio_find_field(m, name);
    if (f == NULL && sol == NULL && strcmp(name, "h0") == 0 && meshio_find_field(m, "h") != NULL)
        f = meshio_find_field(m, "h"); /* a .mesh/.sol pair names its size "h" */
    if (f == NULL) {
        fprintf(err, "rmk: %s: no node field \"%s\"\n", in, name);
        return NULL;
    }
    if (f->ncomp != 1) {
        fprintf(err, "rmk: %s: field \"%s\" has %d components, a size needs 1\n", in, name, f->ncomp);
        return NULL;
    }
    return f;
}

int rmk_cmd_gradlimit(int argc, char **argv, const char *prog, FILE *out, FILE *err)
{
    const char *in = NULL, *outp = NULL, *field = "h0", *sol = NULL;
    double g = -1.0, hgrad = -1.0;
    rmk_gradlimit_method method = RMK_GRADLIMIT_CONE;
    int i, st, ret = 1;
    meshio_mesh m;
    meshio_error e;
    const meshio_field *f;
    tool_kmesh k;
    rmk_real *h0 = NULL, *h = NULL;
    rmk_gradlimit_options opt;
    rmk_gradlimit_report rep;
    size_t v, removed;
    double t0, t1, hmin = 0.0, hmax = 0.0;
    (void)prog;
    for (i = 0; i < argc; i++) {
        const char *a = argv[i];
        int has_next = i + 1 < argc;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) { fputs(rmk_usage_gradlimit, out); return 0; }
        else if (strcmp(a, "-g") == 0 && has_next) {
            if (!parse_real(argv[++i], &g) || g <= 0.0) return usage(err, rmk_usage_gradlimit, "-g needs a number > 0, not", argv[i]);
        } else if (strcmp(a, "--hgrad") == 0 && has_next) {
            if (!parse_real(argv[++i], &hgrad) || hgrad <= 1.0)
                return usage(err, rmk_usage_gradlimit, "--hgrad needs a ratio > 1, not", argv[i]);
        } else if (strcmp(a, "--field") == 0 && has_next) field = argv[++i];
        else if (strcmp(a, "--sol") == 0 && has_next) sol = argv[++i];
        else if (strcmp(a, "-o") == 0 && has_next) outp = argv[++i];
        else if (strcmp(a, "--method") == 0 && has_next) {
            const char *mname = argv[++i];
            if (strcmp(mname, "cone") == 0) method = RMK_GRADLIMIT_CONE;
            else if (strcmp(mname, "triangle") == 0) method = RMK_GRADLIMIT_TRIANGLE;
            else if (strcmp(mname, "edge") == 0) method = RMK_GRADLIMIT_EDGE;
            else return usage(err, rmk_usage_gradlimit, "unknown method", mname);
        } else if (a[0] == '-') return usage(err, rmk_usage_gradlimit, "unknown or incomplete option", a);
        else if (in == NULL) in = a;
        else return usage(err, rmk_usage_gradlimit, "unexpected argument", a);
    }
    if (in == NULL || outp == NULL) return usage(err, rmk_usage_gradlimit, "gradlimit needs IN and -o OUT", NULL);
    if ((g > 0.0) == (hgrad > 0.0)) return usage(err, rmk_usage_gradlimit, "give exactly one of -g and --hgrad", NULL);
    if (hgrad > 0.0) g = log(hgrad);
    if (!meshio_can_read(meshio_format_of(in))) return usage(err, rmk_usage_gradlimit, "cannot read", in);
    if (!meshio_can_write(meshio_format_of(outp))) return usage(err, rmk_usage_gradlimit, "cannot write", outp);

    meshio_init(&m);
    if (meshio_read(in, &m, &e) != 0) {
        fprintf(err, "rmk: %s\n", e.msg);
        return 1;
    }
    removed = meshio_compact(&m);
    if (removed == (size_t)-1) { fprintf(err, "rmk: out of memory\n"); goto done; }
    if (removed > 0) fprintf(err, "rmk: note: %s: removed %zu unused nodes\n", in, removed);
    f = size_field(&m, in, field, sol, err);
    if (f == NULL) goto done;
    st = tool_kmesh_load(&k, &m, RMK_GRADLIMIT_SCRATCH_BYTES(m.nv), in, err);
    if (st != RMK_OK) goto done;
    h0 = malloc(m.nv * sizeof *h0);
    h = malloc(m.nv * sizeof *h);
    if (h0 == NULL || h == NULL) { fprintf(err, "rmk: out of memory\n"); goto done_k; }
    for (v = 0; v < m.nv; v++) h0[v] = (rmk_real)f->values[v];
    rmk_gradlimit_defaults(&opt, (rmk_real)g);
    opt.method = method;
    t0 = seconds();
    st = rmk_gradlimit_run(&k.mesh, &k.arena, &opt, h0, h, &rep);
    t1 = seconds();
    if (st != RMK_OK) {
        if (st == RMK_E_ARG || st == RMK_E_NONFINITE)
            fprintf(err, "rmk: %s: size field: %s at node %llu (value %g)\n", in, rmk_status_str(st),
                    m.vtag ? (unsigned long long)m.vtag[rep.index] : (unsigned long long)rep.index + 1u,
                    f->values[rep.index]);
        else
            fprintf(err, "rmk: %s: gradient limiting failed: %s\n", in, rmk_status_str(st));
        goto done_k;
    }
    {
        meshio_field *fh = meshio_find_field(&m, "h");
        if (fh != NULL && fh->ncomp != 1) fh = NULL;
        if (fh == NULL) fh = meshio_add_field(&m, "h", 1, NULL);
        if (fh == NULL) { fprintf(err, "rmk: out of memory\n"); goto done_k; }
        for (v = 0; v < m.nv; v++) {
            fh->values[v] = (double)h[v];
            if (v == 0 || fh->values[v] < hmin) hmin = fh->values[v];
            if (v == 0 || fh->values[v] > hmax) hmax = fh->values[v];
        }
    }
    if (meshio_write(outp, &m, &e) != 0) {
        fprintf(err, "rmk: %s\n", e.msg);
        goto done_k;
    }
    fprintf(out,
            "{\"command\":\"gradlimit\",\"vertices\":%zu,\"g\":%.6g,\"method\":\"%s\",\"lowered\":%zu,"
            "\"pops\":%zu,\"reopened\":%zu,\"h_min\":%.6g,\"h_max\":%.6g,\"time_s\":%.6f}\n",
            m.nv, g, method == RMK_GRADLIMIT_CONE ? "cone" : method == RMK_GRADLIMIT_TRIANGLE ? "triangle" : "edge",
            rep.lowered, rep.pops, rep.reopened, hmin, hmax, t1 - t0);
    ret = 0;
done_k:
    tool_kmesh_free(&k);
done:
    free(h0);
    free(h);
    meshio_free(&m);
    return ret;
}
