/*
 * cli_size.c - the size-field commands of `rmk`: gradlimit (and sizefield).
 */
#define _POSIX_C_SOURCE 200809L
#include "cli_size.h"
#include "kmesh.h"
#include "meshio.h"
#include "rmk_gradlimit.h"
#include "rmk_size_error.h"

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
const meshio_field *tool_size_field(meshio_mesh *m, const char *in, const char *name, const char *sol,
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
    f = tool_size_field(&m, in, field, sol, err);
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

const char rmk_usage_sizefield[] =
    "usage: rmk sizefield IN --error FIELD -p P --hmin A --hmax B (--tol T | --target E)\n"
    "                     [-g G | --hgrad R | --no-limit] [--norm Q] [--grow X] [--shrink Y]\n"
    "                     [--eta-floor F] [--vertex min|area] -o OUT\n"
    "\n"
    "A new size field from an error indicator (rmk_size_from_error,\n"
    "docs/size_from_error.md): per triangle h_new = h_old (tol / eta)^(1/P), h_old\n"
    "the side of the equilateral triangle of the same area, the change limited to\n"
    "x4 larger and /8 smaller per cycle, clamped to [A, B], carried to the nodes\n"
    "(minimum over the incident triangles, or area-weighted mean), then\n"
    "gradient-limited (default G = 0.3).\n"
    "FIELD is an $ElementData field (one value per triangle) or, if there is none\n"
    "of that name, a $NodeData field (a triangle takes the mean of its nodes).\n"
    "--tol T gives the error wanted per new element; --target E instead picks tol so\n"
    "that the predicted total error (root-sum-square, or --norm Q) is E.\n"
    "OUT gets IN's fields plus \"h0\" (the sizes from the error) and \"h\" (limited);\n"
    "for a .mesh OUT, h goes to its .sol. Prints one JSON line.\n";

int rmk_cmd_sizefield(int argc, char **argv, const char *prog, FILE *out, FILE *err)
{
    const char *in = NULL, *outp = NULL, *field = NULL;
    double p = -1.0, hmin = -1.0, hmax = -1.0, tol = 0.0, target = 0.0, g = 0.3, hgrad = -1.0;
    double norm = 2.0, grow = 4.0, shrink = 8.0, floor_ = 0.0;
    int have_g = 0, no_limit = 0, area_rule = 0;
    int i, st, ret = 1;
    meshio_mesh m;
    meshio_error e;
    const meshio_field *fe = NULL, *fn = NULL;
    tool_kmesh k;
    rmk_real *eta = NULL, *hv = NULL, *hl = NULL;
    rmk_size_error_params sp;
    rmk_size_error_report srep;
    rmk_gradlimit_report grep_;
    size_t v, n, removed;
    double t0, t1;
    (void)prog;
    for (i = 0; i < argc; i++) {
        const char *a = argv[i];
        int has_next = i + 1 < argc;
        double *num = NULL;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) { fputs(rmk_usage_sizefield, out); return 0; }
        else if (strcmp(a, "--error") == 0 && has_next) { field = argv[++i]; continue; }
        else if (strcmp(a, "-o") == 0 && has_next) { outp = argv[++i]; continue; }
        else if (strcmp(a, "--no-limit") == 0) { no_limit = 1; continue; }
        else if (strcmp(a, "--vertex") == 0 && has_next) {
            const char *r = argv[++i];
            if (strcmp(r, "min") == 0) area_rule = 0;
            else if (strcmp(r, "area") == 0) area_rule = 1;
            else return usage(err, rmk_usage_sizefield, "--vertex takes min or area, not", r);
            continue;
        }
        else if (strcmp(a, "-p") == 0) num = &p;
        else if (strcmp(a, "--hmin") == 0) num = &hmin;
        else if (strcmp(a, "--hmax") == 0) num = &hmax;
        else if (strcmp(a, "--tol") == 0) num = &tol;
        else if (strcmp(a, "--target") == 0) num = &target;
        else if (strcmp(a, "-g") == 0) { num = &g; have_g = 1; }
        else if (strcmp(a, "--hgrad") == 0) num = &hgrad;
        else if (strcmp(a, "--norm") == 0) num = &norm;
        else if (strcmp(a, "--grow") == 0) num = &grow;
        else if (strcmp(a, "--shrink") == 0) num = &shrink;
        else if (strcmp(a, "--eta-floor") == 0) num = &floor_;
        else if (a[0] == '-') return usage(err, rmk_usage_sizefield, "unknown option", a);
        else if (in == NULL) { in = a; continue; }
        else return usage(err, rmk_usage_sizefield, "unexpected argument", a);
        if (!has_next || !parse_real(argv[i + 1], num))
            return usage(err, rmk_usage_sizefield, "option needs a number:", a);
        i++;
    }
    if (in == NULL || outp == NULL || field == NULL)
        return usage(err, rmk_usage_sizefield, "sizefield needs IN, --error FIELD and -o OUT", NULL);
    if (p <= 0.0) return usage(err, rmk_usage_sizefield, "-p P (the convergence order, > 0) is required", NULL);
    if (hmin <= 0.0 || hmax < hmin)
        return usage(err, rmk_usage_sizefield, "--hmin A and --hmax B with 0 < A <= B are required", NULL);
    if ((tol > 0.0) == (target > 0.0))
        return usage(err, rmk_usage_sizefield, "give exactly one of --tol T and --target E (> 0)", NULL);
    if (have_g + (hgrad > 0.0) + no_limit > 1)
        return usage(err, rmk_usage_sizefield, "give at most one of -g, --hgrad and --no-limit", NULL);
    if (hgrad > 0.0) {
        if (hgrad <= 1.0) return usage(err, rmk_usage_sizefield, "--hgrad needs a ratio > 1", NULL);
        g = log(hgrad);
    }
    if (g <= 0.0) return usage(err, rmk_usage_sizefield, "-g needs a number > 0", NULL);
    if (!meshio_can_read(meshio_format_of(in))) return usage(err, rmk_usage_sizefield, "cannot read", in);
    if (!meshio_can_write(meshio_format_of(outp))) return usage(err, rmk_usage_sizefield, "cannot write", outp);

    meshio_init(&m);
    if (meshio_read(in, &m, &e) != 0) {
        fprintf(err, "rmk: %s\n", e.msg);
        return 1;
    }
    removed = meshio_compact(&m);
    if (removed == (size_t)-1) { fprintf(err, "rmk: out of memory\n"); goto done; }
    if (removed > 0) fprintf(err, "rmk: note: %s: removed %zu unused nodes\n", in, removed);
    fe = meshio_find_efield(&m, field);
    if (fe == NULL) fn = meshio_find_field(&m, field);
    if (fe == NULL && fn == NULL) {
        fprintf(err, "rmk: %s: no element or node field \"%s\"\n", in, field);
        goto done;
    }
    if ((fe != NULL ? fe : fn)->ncomp != 1) {
        fprintf(err, "rmk: %s: field \"%s\" has %d components, an error indicator needs 1\n", in, field,
                (fe != NULL ? fe : fn)->ncomp);
        goto done;
    }
    st = tool_kmesh_load(&k, &m, no_limit ? 0u : RMK_GRADLIMIT_SCRATCH_BYTES(m.nv), in, err);
    if (st != RMK_OK) goto done;
    n = fe != NULL ? m.nt : m.nv;
    eta = malloc(n * sizeof *eta);
    hv = malloc(m.nv * sizeof *hv);
    hl = malloc(m.nv * sizeof *hl);
    if (eta == NULL || hv == NULL || hl == NULL) { fprintf(err, "rmk: out of memory\n"); goto done_k; }
    for (v = 0; v < n; v++) eta[v] = (rmk_real)(fe != NULL ? fe : fn)->values[v];
    rmk_size_error_params_default(&sp);
    sp.order = (rmk_real)p;
    sp.tol = (rmk_real)tol;
    sp.target = (rmk_real)target;
    sp.norm = (rmk_real)norm;
    sp.hmin = (rmk_real)hmin;
    sp.hmax = (rmk_real)hmax;
    sp.max_grow = (rmk_real)grow;
    sp.max_shrink = (rmk_real)shrink;
    sp.eta_floor = (rmk_real)floor_;
    sp.vertex_rule = area_rule ? RMK_SIZE_VERTEX_AREA_MEAN : RMK_SIZE_VERTEX_MIN;
    t0 = seconds();
    st = fe != NULL ? rmk_size_from_error(&k.mesh, eta, NULL, &sp, NULL, hv, &srep)
                    : rmk_size_from_vertex_error(&k.mesh, eta, NULL, &sp, NULL, hv, &srep);
    if (st != RMK_OK) {
        fprintf(err, "rmk: %s: size from error failed: %s at %s %zu\n", in, rmk_status_str(st),
                fe != NULL ? "triangle" : "node", srep.index + 1u);
        goto done_k;
    }
    if (no_limit) {
        for (v = 0; v < m.nv; v++) hl[v] = hv[v];
        memset(&grep_, 0, sizeof grep_);
    } else {
        st = rmk_gradlimit(&k.mesh, &k.arena, (rmk_real)g, hv, hl, &grep_);
        if (st != RMK_OK) {
            fprintf(err, "rmk: %s: gradient limiting failed: %s\n", in, rmk_status_str(st));
            goto done_k;
        }
    }
    t1 = seconds();
    {
        static const char *names[2] = { "h0", "h" };
        int w;
        for (w = 0; w < 2; w++) {
            meshio_field *f = meshio_find_field(&m, names[w]);
            if (f != NULL && f->ncomp != 1) f = NULL;
            if (f == NULL) f = meshio_add_field(&m, names[w], 1, NULL);
            if (f == NULL) { fprintf(err, "rmk: out of memory\n"); goto done_k; }
            for (v = 0; v < m.nv; v++) f->values[v] = (double)(w == 0 ? hv[v] : hl[v]);
        }
    }
    if (meshio_write(outp, &m, &e) != 0) {
        fprintf(err, "rmk: %s\n", e.msg);
        goto done_k;
    }
    fprintf(out,
            "{\"command\":\"sizefield\",\"vertices\":%zu,\"triangles\":%zu,\"error_on\":\"%s\","
            "\"tol\":%.6g,\"predicted\":%.6g,\"target_result\":%d,\"clamped_low\":%zu,"
            "\"clamped_high\":%zu,\"iterations\":%u,\"g\":%.6g,\"lowered_by_limit\":%zu,\"time_s\":%.6f}\n",
            m.nv, m.nt, fe != NULL ? "elements" : "nodes", (double)srep.tol, (double)srep.predicted,
            (int)srep.result, srep.clamped_low, srep.clamped_high, srep.iterations, no_limit ? 0.0 : g,
            grep_.lowered, t1 - t0);
    ret = 0;
done_k:
    tool_kmesh_free(&k);
done:
    free(eta);
    free(hv);
    free(hl);
    meshio_free(&m);
    return ret;
}
