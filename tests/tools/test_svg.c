/*
 * test_svg.c - `rmk svg`: pictures coloured by quality (the default, the
 * same file as `rmk convert IN OUT.svg`) or by a node / triangle field,
 * linear or log10, and its errors.
 */
#include "rmk_cli.h"
#include "tt_util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DATA "tests/tools/data/"
#define SAMPLE "data/square_hole.msh"

typedef tt_run svg_run;
#define svg_cli tt_cli

/* Three separate triangles, each with one value at its three corners:
 * 1, 10 and 100 (field "s"), and a field "z" with a 0 on the last one. */
static const char *write_three(void)
{
    const char *path = tt_tmp("svg_three.msh");
    FILE *f = fopen(path, "w");
    int k, c;
    static const double val[3] = {1.0, 10.0, 100.0};
    if (f == NULL) return NULL;
    fputs("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n9\n", f);
    for (k = 0; k < 3; k++) {
        fprintf(f, "%d %d 0 0\n", 3 * k + 1, 2 * k);
        fprintf(f, "%d %d 0 0\n", 3 * k + 2, 2 * k + 1);
        fprintf(f, "%d %d 1 0\n", 3 * k + 3, 2 * k);
    }
    fputs("$EndNodes\n$Elements\n3\n", f);
    for (k = 0; k < 3; k++) fprintf(f, "%d 2 2 1 1 %d %d %d\n", k + 1, 3 * k + 1, 3 * k + 2, 3 * k + 3);
    fputs("$EndElements\n$NodeData\n1\n\"s\"\n1\n0\n3\n0\n1\n9\n", f);
    for (k = 0; k < 3; k++)
        for (c = 0; c < 3; c++) fprintf(f, "%d %g\n", 3 * k + c + 1, val[k]);
    fputs("$EndNodeData\n$NodeData\n1\n\"z\"\n1\n0\n3\n0\n1\n9\n", f);
    for (k = 0; k < 9; k++) fprintf(f, "%d %g\n", k + 1, k == 8 ? 0.0 : 1.0 + k);
    fputs("$EndNodeData\n", f);
    fclose(f);
    return path;
}

static void test_svg_quality_default(rmk_test *t)
{
    const char *a = tt_tmp("svg_q.svg"), *b = tt_tmp("svg_conv.svg");
    const char *args1[] = {"svg", SAMPLE, NULL, NULL};
    const char *args2[] = {"convert", SAMPLE, NULL, NULL};
    char *s1, *s2;
    svg_run *r;
    args1[2] = a;
    args2[2] = b;
    r = svg_cli(args1);
    RMK_CHECK_INT(t, r->rc, 0);
    r = svg_cli(args2);
    RMK_CHECK_INT(t, r->rc, 0);
    s1 = tt_slurp(a);
    s2 = tt_slurp(b);
    RMK_CHECK(t, s1 != NULL && s2 != NULL && strcmp(s1, s2) == 0);
    RMK_CHECK(t, s1 != NULL && tt_count(s1, "<polygon") == 384 && strstr(s1, ">quality<") != NULL);
    free(s1);
    free(s2);
}

static void test_svg_field_colours(rmk_test *t)
{
    const char *in = write_three(), *o = tt_tmp("svg_s.svg");
    const char *lin[] = {"svg", NULL, NULL, "--field", "s", "--title", "a <b> & c", NULL};
    const char *lg[] = {"svg", NULL, NULL, "--field", "s", "--log", NULL};
    svg_run *r;
    char *s;
    if (!RMK_CHECK(t, in != NULL)) return;
    lin[1] = lg[1] = in;
    lin[2] = lg[2] = o;
    r = svg_cli(lin);
    RMK_CHECK_INT(t, r->rc, 0);
    s = tt_slurp(o);
    if (!RMK_CHECK(t, s != NULL)) return;
    RMK_CHECK_INT(t, tt_count(s, "<polygon"), 3);
    /* linear: 1 -> the ramp's start, 100 -> its end, 10 -> 9/99 of the way */
    RMK_CHECK(t, strstr(s, "fill=\"#440154\"") != NULL);
    RMK_CHECK(t, strstr(s, "fill=\"#fde725\"") != NULL);
    RMK_CHECK(t, strstr(s, "fill=\"#462070\"") != NULL);
    RMK_CHECK(t, strstr(s, ">min: 1<") != NULL && strstr(s, ">max: 100<") != NULL);
    RMK_CHECK(t, strstr(s, "a &lt;b&gt; &amp; c") != NULL);
    RMK_CHECK(t, strstr(s, "(log scale)") == NULL);
    free(s);
    r = svg_cli(lg);
    RMK_CHECK_INT(t, r->rc, 0);
    s = tt_slurp(o);
    if (!RMK_CHECK(t, s != NULL)) return;
    /* log: 10 is half way, the ramp's middle stop */
    RMK_CHECK(t, strstr(s, "fill=\"#440154\"") != NULL);
    RMK_CHECK(t, strstr(s, "fill=\"#21908d\"") != NULL);
    RMK_CHECK(t, strstr(s, "fill=\"#fde725\"") != NULL);
    RMK_CHECK(t, strstr(s, "s (log scale)") != NULL);
    RMK_CHECK(t, strstr(s, ">10</text>") != NULL); /* a decade tick */
    free(s);
}

static void test_svg_log_nonpositive_and_efield(rmk_test *t)
{
    const char *in = write_three(), *o = tt_tmp("svg_z.svg");
    const char *z[] = {"svg", NULL, NULL, "--field", "z", "--log", NULL};
    const char *ed[] = {"svg", DATA "ed22.msh", NULL, "--field", "err", NULL};
    svg_run *r;
    char *s;
    if (!RMK_CHECK(t, in != NULL)) return;
    z[1] = in;
    z[2] = ed[2] = o;
    r = svg_cli(z);
    RMK_CHECK_INT(t, r->rc, 0);
    s = tt_slurp(o);
    RMK_CHECK(t, s != NULL && tt_count(s, "fill=\"#a0a0a0\"") == 1 && strstr(s, "grey: 1") != NULL);
    free(s);
    /* a per-triangle field: -0.2 the minimum, 0.3 the maximum */
    r = svg_cli(ed);
    RMK_CHECK_INT(t, r->rc, 0);
    s = tt_slurp(o);
    RMK_CHECK(t, s != NULL && tt_count(s, "<polygon") == 4);
    RMK_CHECK(t, s != NULL && strstr(s, "fill=\"#440154\"") != NULL && strstr(s, "fill=\"#fde725\"") != NULL);
    free(s);
}

static void test_svg_errors(rmk_test *t)
{
    const char *o = tt_tmp("svg_err.svg");
    const char *missing[] = {"svg", DATA "small22.msh", NULL, "--field", "nope", NULL};
    const char *vec[] = {"svg", DATA "small22.msh", NULL, "--field", "vel field", NULL};
    const char *nolog[] = {"svg", DATA "small22.msh", NULL, "--log", NULL};
    const char *notsvg[] = {"svg", DATA "small22.msh", "x.vtk", NULL};
    const char *noout[] = {"svg", DATA "small22.msh", NULL};
    const char *help[] = {"help", "svg", NULL};
    svg_run *r;
    missing[2] = vec[2] = nolog[2] = o;
    r = svg_cli(missing);
    RMK_CHECK_INT(t, r->rc, 1);
    RMK_CHECK(t, strstr(r->err, "small22.msh: no node or triangle field \"nope\"") != NULL);
    RMK_CHECK(t, strstr(r->err, "\"h0\"") != NULL);
    r = svg_cli(vec);
    RMK_CHECK_INT(t, r->rc, 1);
    RMK_CHECK(t, strstr(r->err, "2 components") != NULL);
    r = svg_cli(nolog);
    RMK_CHECK_INT(t, r->rc, 2);
    r = svg_cli(notsvg);
    RMK_CHECK_INT(t, r->rc, 2);
    r = svg_cli(noout);
    RMK_CHECK_INT(t, r->rc, 2);
    r = svg_cli(help);
    RMK_CHECK_INT(t, r->rc, 0);
    RMK_CHECK(t, strstr(r->out, "usage: rmk svg") != NULL);
}

void suite_tools_svg(rmk_test *t)
{
    RMK_TEST_RUN(t, test_svg_quality_default);
    RMK_TEST_RUN(t, test_svg_field_colours);
    RMK_TEST_RUN(t, test_svg_log_nonpositive_and_efield);
    RMK_TEST_RUN(t, test_svg_errors);
}
