/*
 * test_cli.c - the rmk command line (tools/meshio_cli.c), run in-process
 * with its output captured in temporary files.
 */
#include "rmk_cli.h"
#include "tt_util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DATA "tests/tools/data/"
#define SAMPLE "data/square_hole.msh"

typedef struct run {
    int rc;
    char out[8192];
    char err[8192];
} run;

static void read_all(FILE *f, char *buf, size_t n)
{
    size_t got;
    rewind(f);
    got = fread(buf, 1, n - 1, f);
    buf[got] = '\0';
}

static run *cli(int argc, const char *a0, const char *a1, const char *a2, const char *a3)
{
    static run r;
    char *argv[5];
    FILE *o = tmpfile(), *e = tmpfile();
    argv[0] = (char *)"rmk";
    argv[1] = (char *)a0;
    argv[2] = (char *)a1;
    argv[3] = (char *)a2;
    argv[4] = (char *)a3;
    (void)argc;
    r.rc = rmk_cli(argc, argv, o, e);
    read_all(o, r.out, sizeof r.out);
    read_all(e, r.err, sizeof r.err);
    fclose(o);
    fclose(e);
    return &r;
}

static void test_cli_help(rmk_test *t)
{
    run *r;
    r = cli(2, "--help", NULL, NULL, NULL);
    RMK_CHECK_INT(t, r->rc, 0);
    RMK_CHECK(t, strstr(r->out, "convert") && strstr(r->out, "quality") && strstr(r->out, "help"));
    r = cli(2, "help", NULL, NULL, NULL);
    RMK_CHECK_INT(t, r->rc, 0);
    RMK_CHECK(t, strstr(r->out, "convert") && strstr(r->out, "quality"));
    r = cli(3, "help", "quality", NULL, NULL);
    RMK_CHECK_INT(t, r->rc, 0);
    RMK_CHECK(t, strstr(r->out, "usage: rmk quality") != NULL);
    r = cli(3, "convert", "--help", NULL, NULL);
    RMK_CHECK_INT(t, r->rc, 0);
    RMK_CHECK(t, strstr(r->out, "usage: rmk convert") != NULL);
    r = cli(3, "quality", "-h", NULL, NULL);
    RMK_CHECK_INT(t, r->rc, 0);
    RMK_CHECK(t, strstr(r->out, "usage: rmk quality") != NULL);
}

static void test_cli_usage_errors(rmk_test *t)
{
    run *r;
    r = cli(1, NULL, NULL, NULL, NULL);
    RMK_CHECK_INT(t, r->rc, 2);
    r = cli(2, "frobnicate", NULL, NULL, NULL);
    RMK_CHECK_INT(t, r->rc, 2);
    RMK_CHECK(t, strstr(r->err, "unknown command 'frobnicate'") != NULL);
    RMK_CHECK(t, r->out[0] == '\0');
    r = cli(2, "--frob", NULL, NULL, NULL);
    RMK_CHECK_INT(t, r->rc, 2);
    r = cli(4, "convert", "--frob", SAMPLE, "build/tmp/x.msh");
    RMK_CHECK_INT(t, r->rc, 2);
    RMK_CHECK(t, strstr(r->err, "unknown option '--frob'") != NULL);
    r = cli(3, "convert", SAMPLE, NULL, NULL);
    RMK_CHECK_INT(t, r->rc, 2);
    r = cli(5, "convert", SAMPLE, "build/tmp/a.msh", "build/tmp/b.msh");
    RMK_CHECK_INT(t, r->rc, 2);
    r = cli(4, "convert", SAMPLE, "build/tmp/x.obj", NULL);
    RMK_CHECK_INT(t, r->rc, 2);
    r = cli(2, "quality", NULL, NULL, NULL);
    RMK_CHECK_INT(t, r->rc, 2);
    r = cli(3, "help", "nope", NULL, NULL);
    RMK_CHECK_INT(t, r->rc, 2);
}

static void test_cli_io_errors(rmk_test *t)
{
    run *r;
    r = cli(3, "quality", DATA "no_such.msh", NULL, NULL);
    RMK_CHECK_INT(t, r->rc, 1);
    RMK_CHECK(t, strstr(r->err, "rmk: " DATA "no_such.msh: cannot open") == r->err);
    r = cli(4, "convert", DATA "bad_undefined_tag.msh", "build/tmp/x.msh", NULL);
    RMK_CHECK_INT(t, r->rc, 1);
    RMK_CHECK(t, strstr(r->err, "rmk: " DATA "bad_undefined_tag.msh:13: ") == r->err);
    r = cli(3, "quality", DATA "bad_binary.msh", NULL, NULL);
    RMK_CHECK_INT(t, r->rc, 1);
    RMK_CHECK(t, strstr(r->err, "rmk: " DATA "bad_binary.msh:2: binary MSH is not supported") == r->err);
    RMK_CHECK(t, r->out[0] == '\0');
    /* the kernel refuses a zero-area triangle: its status name and where */
    r = cli(3, "quality", DATA "degenerate.msh", NULL, NULL);
    RMK_CHECK_INT(t, r->rc, 1);
    RMK_CHECK(t, strstr(r->err, "RMK_E_DEGENERATE") != NULL);
    RMK_CHECK(t, strstr(r->err, "triangle 1") != NULL);
    /* ... and still measures it from the file's arrays, flagged invalid:
     * one of the two triangles is flat (q = 0), the other a right
     * isosceles one (q = 2 sqrt 2 - 2, bin 8), four boundary edges. */
    RMK_CHECK(t, strstr(r->out, "\"valid\":false,\"error\":\"RMK_E_DEGENERATE\"") != NULL);
    RMK_CHECK(t, strstr(r->out, "\"degenerate\":1") != NULL);
    RMK_CHECK(t, strstr(r->out, "\"histogram\":[1,0,0,0,0,0,0,0,1,0]") != NULL);
    RMK_CHECK(t, strstr(r->out, "\"boundary_edges\":4") != NULL);
}

/* Minimal JSON field extraction: the number after "key": */
static double json_num(const char *s, const char *key, int *found)
{
    char pat[64];
    const char *p;
    snprintf(pat, sizeof pat, "\"%s\":", key);
    p = strstr(s, pat);
    *found = p != NULL;
    return p ? strtod(p + strlen(pat), NULL) : 0.0;
}

static void test_cli_quality_sample(rmk_test *t)
{
    tt_mesh ref;
    run *r;
    size_t i, hist[10] = {0}, sum = 0;
    double minq = 1.0, meanq = 0.0;
    int f;
    const char *p;
    if (!RMK_CHECK_INT(t, tt_read_msh22(SAMPLE, &ref), 0)) return;
    for (i = 0; i < ref.nt; i++) {
        const size_t *c = &ref.tri[3 * i];
        double q = tt_quality(&ref.xy[2 * c[0]], &ref.xy[2 * c[1]], &ref.xy[2 * c[2]]);
        int b = (int)(q * 10.0);
        if (b > 9) b = 9;
        hist[b]++;
        if (q < minq) minq = q;
        meanq += q;
    }
    meanq /= (double)ref.nt;
    r = cli(3, "quality", SAMPLE, NULL, NULL);
    RMK_CHECK_INT(t, r->rc, 0);
    /* exactly one JSON object on one line */
    RMK_CHECK(t, r->out[0] == '{');
    RMK_CHECK(t, strchr(r->out, '\n') == r->out + strlen(r->out) - 1);
    RMK_CHECK(t, r->out[strlen(r->out) - 2] == '}');
    RMK_CHECK(t, strstr(r->out, "\"file\":\"" SAMPLE "\"") != NULL);
    RMK_CHECK_INT(t, json_num(r->out, "triangles", &f), ref.nt);
    RMK_CHECK(t, f);
    RMK_CHECK_INT(t, json_num(r->out, "vertices", &f), ref.nv);
    RMK_CHECK_NEAR(t, json_num(r->out, "min_q", &f), minq, 2e-6);
    RMK_CHECK_NEAR(t, json_num(r->out, "mean_q", &f), meanq, 2e-6);
    RMK_CHECK_INT(t, json_num(r->out, "boundary_edges", &f), tt_boundary_edges(&ref));
    RMK_CHECK_INT(t, json_num(r->out, "inverted", &f), 0);
    RMK_CHECK_INT(t, json_num(r->out, "degenerate", &f), 0);
    RMK_CHECK_INT(t, json_num(r->out, "reoriented", &f), 0);
    p = strstr(r->out, "\"histogram\":[");
    if (RMK_CHECK(t, p != NULL)) {
        char *q = (char *)p + 13;
        for (i = 0; i < 10; i++) {
            unsigned long v = strtoul(q, &q, 10);
            sum += v;
            /* bins can differ only for q within rounding of a bin edge */
            RMK_CHECK(t, v + 2 >= hist[i] && v <= hist[i] + 2);
            if (i < 9) RMK_CHECK(t, *q++ == ',');
        }
        RMK_CHECK(t, *q == ']');
        RMK_CHECK_INT(t, sum, ref.nt);
    }
    tt_free(&ref);
}

/* small22: one clockwise triangle (inverted as stored, reoriented by the
 * kernel), one unused node removed with a note. */
static void test_cli_quality_small(rmk_test *t)
{
    run *r;
    int f;
    r = cli(3, "quality", DATA "small22.msh", NULL, NULL);
    RMK_CHECK_INT(t, r->rc, 0);
    RMK_CHECK_INT(t, json_num(r->out, "vertices", &f), 5);
    RMK_CHECK_INT(t, json_num(r->out, "triangles", &f), 4);
    RMK_CHECK_INT(t, json_num(r->out, "inverted", &f), 1);
    RMK_CHECK_INT(t, json_num(r->out, "reoriented", &f), 1);
    RMK_CHECK_INT(t, json_num(r->out, "boundary_edges", &f), 4);
    /* four right isosceles triangles: q = 2 (sqrt 2 - 1) */
    RMK_CHECK_NEAR(t, json_num(r->out, "min_q", &f), 0.828427, 1e-6);
    RMK_CHECK_NEAR(t, json_num(r->out, "mean_q", &f), 0.828427, 1e-6);
    RMK_CHECK(t, strstr(r->out, "\"histogram\":[0,0,0,0,0,0,0,0,4,0]") != NULL);
    RMK_CHECK(t, strstr(r->err, "removed 1 unused node") != NULL);
    r = cli(3, "quality", DATA "medit3d.mesh", NULL, NULL);
    RMK_CHECK_INT(t, r->rc, 0);
    RMK_CHECK_INT(t, json_num(r->out, "triangles", &f), 2);
    RMK_CHECK_INT(t, json_num(r->out, "vertices", &f), 4);
}

static void test_cli_convert(rmk_test *t)
{
    run *r;
    char *s;
    const char *svg = tt_tmp("cli.svg"), *vtk = tt_tmp("cli.vtk"), *mesh = tt_tmp("cli.mesh"),
               *msh = tt_tmp("cli.msh");
    r = cli(4, "convert", SAMPLE, svg, NULL);
    RMK_CHECK_INT(t, r->rc, 0);
    s = tt_slurp(svg);
    RMK_CHECK(t, s != NULL && tt_count(s, "<polygon") == 384);
    free(s);
    r = cli(4, "convert", DATA "small41.msh", vtk, NULL);
    RMK_CHECK_INT(t, r->rc, 0);
    s = tt_slurp(vtk);
    RMK_CHECK(t, s != NULL && strstr(s, "\nCELLS 4 16\n") != NULL && strstr(s, "\nPOINTS 6 double\n") != NULL);
    free(s);
    r = cli(4, "convert", SAMPLE, mesh, NULL);
    RMK_CHECK_INT(t, r->rc, 0);
    r = cli(4, "convert", mesh, msh, NULL);
    RMK_CHECK_INT(t, r->rc, 0);
    s = tt_slurp(msh);
    RMK_CHECK(t, s != NULL && strstr(s, "\n\"h\"\n") != NULL && strstr(s, "$Elements\n384\n") != NULL);
    free(s);
    r = cli(4, "convert", DATA "bad_medit_sol.mesh", msh, NULL);
    RMK_CHECK_INT(t, r->rc, 1);
    RMK_CHECK(t, strstr(r->err, "bad_medit_sol.sol:4:") != NULL);
}

/* rmk remesh --background: the sizes come from the old mesh kept as a
 * background (rmk_bgmesh); the result is as good as with vertex sizes and
 * the background stays within the bytes per old vertex of its bar. */
static void test_cli_remesh_background(rmk_test *t)
{
    const char *outp = tt_tmp("remesh_bg.msh");
    const char *args[] = { "remesh", SAMPLE, "-g", "0.3", "--background", "--quiet", "-o", outp, NULL };
    tt_run *r = tt_cli(args);
    const char *p;
    int f;
    double per;
    RMK_CHECK_INT(t, r->rc, 0);
    RMK_CHECK(t, json_num(r->out, "min_q", &f) > 0.6 && f);
    RMK_CHECK(t, json_num(r->out, "mean_q", &f) > 0.95 && f);
    p = strstr(r->err, "bytes, ");
    RMK_CHECK(t, p != NULL);
    if (p == NULL) {
        return;
    }
    per = strtod(p + 7, NULL);
    RMK_CHECK(t, per > 0.0 && per <= (RMK_REAL_DOUBLE ? 72.0 : 40.0));
}

void suite_tools_cli(rmk_test *t)
{
    RMK_TEST_RUN(t, test_cli_help);
    RMK_TEST_RUN(t, test_cli_usage_errors);
    RMK_TEST_RUN(t, test_cli_io_errors);
    RMK_TEST_RUN(t, test_cli_quality_sample);
    RMK_TEST_RUN(t, test_cli_quality_small);
    RMK_TEST_RUN(t, test_cli_convert);
    RMK_TEST_RUN(t, test_cli_remesh_background);
}
