/*
 * test_elementdata.c - per-triangle fields (meshio efields) and the MSH
 * $ElementData sections, plus their VTK CELL_DATA output.
 * Expected values are read off by hand from tests/tools/data/ed22.msh and
 * ed41.msh (tables below, by element tag).
 */
#include "meshio.h"
#include "rmk_cli.h"
#include "tt_util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DATA "tests/tools/data/"

/* ed22.msh: the triangles 11..14 (in this order in the file); a point (1),
 * a line (2) and a quadrangle (3) are skipped but carry values. */
typedef struct tagval { uint64_t tag; double v[2]; } tagval;
static const tagval ed22_err[4] = {
    {13, {0.30000000000000004, 0}}, {11, {0.1, 0}}, {14, {1.2345678901234567e-300, 0}}, {12, {-0.2, 0}},
};
static const tagval ed22_grad[4] = {
    {12, {2, -2}}, {14, {4, -4e-7}}, {11, {1, -1}}, {13, {3.0000000000000001, -3}},
};
/* ed41.msh: triangles 101..104; the second "err" section replaces 103. */
static const tagval ed41_err[4] = {{104, {4.4, 0}}, {101, {1.1, 0}}, {102, {2.2, 0}}, {103, {-3.75, 0}}};

static long tri_of_tag(const meshio_mesh *m, uint64_t tag)
{
    size_t i;
    if (m->ttag == NULL) return -1;
    for (i = 0; i < m->nt; i++)
        if (m->ttag[i] == tag) return (long)i;
    return -1;
}

/* The field `name` of m holds want[] (n entries of ncomp values), by tag. */
static int check_efield(rmk_test *t, const meshio_mesh *m, const char *name, int ncomp, const tagval *want,
                        size_t n)
{
    const meshio_field *f = meshio_find_efield(m, name);
    size_t i;
    int c;
    if (!RMK_CHECK(t, f != NULL)) return 0;
    if (!RMK_CHECK_INT(t, f->ncomp, ncomp)) return 0;
    for (i = 0; i < n; i++) {
        long k = tri_of_tag(m, want[i].tag);
        if (!RMK_CHECK(t, k >= 0)) return 0;
        for (c = 0; c < ncomp; c++)
            if (!RMK_CHECK(t, f->values[(size_t)ncomp * (size_t)k + (size_t)c] == want[i].v[c])) return 0;
    }
    return 1;
}

static void test_ed22_read(rmk_test *t)
{
    meshio_mesh m;
    meshio_error e;
    if (!RMK_CHECK_INT(t, meshio_read(DATA "ed22.msh", &m, &e), 0)) { rmk_test_puts(e.msg); return; }
    RMK_CHECK_INT(t, m.nv, 6);
    RMK_CHECK_INT(t, m.nt, 4);
    RMK_CHECK_INT(t, m.nfields, 1);
    RMK_CHECK_INT(t, m.nefields, 2);
    RMK_CHECK_INT(t, m.skipped_points_lines, 2);
    RMK_CHECK_INT(t, m.skipped_other, 1);
    /* err: tags 2 (line) and 3 (quad); grad: tag 1 (point) */
    RMK_CHECK_INT(t, m.skipped_element_values, 3);
    check_efield(t, &m, "err", 1, ed22_err, 4);
    check_efield(t, &m, "grad", 2, ed22_grad, 4);
    /* node and element fields live in separate name spaces */
    RMK_CHECK(t, meshio_find_field(&m, "err") == NULL);
    RMK_CHECK(t, meshio_find_efield(&m, "h0") == NULL);
    meshio_free(&m);
    RMK_CHECK(t, m.nefields == 0 && m.efields == NULL && m.skipped_element_values == 0);
}

static void test_ed41_read(rmk_test *t)
{
    meshio_mesh m;
    meshio_error e;
    if (!RMK_CHECK_INT(t, meshio_read(DATA "ed41.msh", &m, &e), 0)) { rmk_test_puts(e.msg); return; }
    RMK_CHECK_INT(t, m.nv, 5);
    RMK_CHECK_INT(t, m.nt, 4);
    RMK_CHECK_INT(t, m.nefields, 1);
    RMK_CHECK_INT(t, m.skipped_points_lines, 2);
    RMK_CHECK_INT(t, m.skipped_element_values, 2);
    check_efield(t, &m, "err", 1, ed41_err, 4);
    meshio_free(&m);
}

static int same_efields(rmk_test *t, const meshio_mesh *a, const meshio_mesh *b)
{
    size_t k;
    if (!RMK_CHECK_INT(t, a->nt, b->nt) || !RMK_CHECK_INT(t, a->nefields, b->nefields)) return 0;
    for (k = 0; k < a->nefields; k++) {
        const meshio_field *fa = &a->efields[k], *fb = meshio_find_efield(b, fa->name);
        if (!RMK_CHECK(t, fb != NULL) || !RMK_CHECK_INT(t, fa->ncomp, fb->ncomp)) return 0;
        /* bit for bit */
        if (!RMK_CHECK(t, memcmp(fa->values, fb->values, a->nt * (size_t)fa->ncomp * sizeof(double)) == 0))
            return 0;
    }
    return 1;
}

static void test_roundtrip(rmk_test *t)
{
    const char *files[2] = {DATA "ed22.msh", DATA "ed41.msh"};
    int f;
    for (f = 0; f < 2; f++) {
        meshio_mesh a, b;
        meshio_error e;
        const char *out = tt_tmp("ed_rt.msh");
        size_t i;
        if (!RMK_CHECK_INT(t, meshio_read(files[f], &a, &e), 0)) return;
        if (!RMK_CHECK_INT(t, meshio_write(out, &a, &e), 0)) { meshio_free(&a); return; }
        {
            char *s = tt_slurp(out);
            if (RMK_CHECK(t, s != NULL)) {
                RMK_CHECK_INT(t, tt_count(s, "$ElementData\n"), a.nefields);
                RMK_CHECK_INT(t, tt_count(s, "$EndElementData\n"), a.nefields);
            }
            free(s);
        }
        if (RMK_CHECK_INT(t, meshio_read(out, &b, &e), 0)) {
            same_efields(t, &a, &b);
            RMK_CHECK_INT(t, b.skipped_element_values, 0);
            /* the writer numbers the triangles 1..nt */
            for (i = 0; i < b.nt; i++) if (!RMK_CHECK_INT(t, b.ttag[i], i + 1)) break;
            if (f == 0) {
                /* and again: a written file reads back the same */
                {
                    meshio_mesh c;
                    const char *out2 = tt_tmp("ed_rt2.msh");
                    if (RMK_CHECK_INT(t, meshio_write(out2, &b, &e), 0) && RMK_CHECK_INT(t, meshio_read(out2, &c, &e), 0)) {
                        same_efields(t, &b, &c);
                        meshio_free(&c);
                    }
                }
            }
            meshio_free(&b);
        }
        meshio_free(&a);
    }
}

/* The command line carries element fields through convert. */
static void test_cli_convert(rmk_test *t)
{
    const char *out = tt_tmp("ed_cli.msh");
    char *argv[4];
    FILE *o = tmpfile(), *er = tmpfile();
    meshio_mesh a, b;
    meshio_error e;
    int rc;
    argv[0] = (char *)"rmk";
    argv[1] = (char *)"convert";
    argv[2] = (char *)DATA "ed22.msh";
    argv[3] = (char *)out;
    remove(out);
    rc = rmk_cli(4, argv, o, er);
    fclose(o);
    fclose(er);
    if (!RMK_CHECK_INT(t, rc, 0)) return;
    if (!RMK_CHECK_INT(t, meshio_read(DATA "ed22.msh", &a, &e), 0)) return;
    if (RMK_CHECK_INT(t, meshio_read(out, &b, &e), 0)) {
        same_efields(t, &a, &b);
        meshio_free(&b);
    }
    meshio_free(&a);
}

static void test_api(rmk_test *t)
{
    meshio_mesh m;
    meshio_error e;
    static const double v[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    meshio_field *f;
    size_t i;
    if (!RMK_CHECK_INT(t, meshio_read(DATA "ed22.msh", &m, &e), 0)) return;
    f = meshio_add_efield(&m, "pair", 2, v);
    if (RMK_CHECK(t, f != NULL)) {
        RMK_CHECK_INT(t, m.nefields, 3);
        RMK_CHECK(t, meshio_find_efield(&m, "pair") == &m.efields[2]);
        for (i = 0; i < 8; i++) if (!RMK_CHECK(t, m.efields[2].values[i] == v[i])) break;
    }
    f = meshio_add_efield(&m, "zeros", 1, NULL);
    if (RMK_CHECK(t, f != NULL)) for (i = 0; i < 4; i++) if (!RMK_CHECK(t, f->values[i] == 0.0)) break;
    RMK_CHECK(t, meshio_add_efield(&m, "bad", 0, NULL) == NULL);
    RMK_CHECK(t, meshio_find_efield(&m, "nope") == NULL);
    /* compaction removes the unused node 77 and leaves the element fields */
    RMK_CHECK_INT(t, meshio_compact(&m), 1);
    RMK_CHECK_INT(t, m.nt, 4);
    check_efield(t, &m, "err", 1, ed22_err, 4);
    check_efield(t, &m, "grad", 2, ed22_grad, 4);
    meshio_free(&m);
}

/* The text after the first hdr in s, or NULL. */
static const char *after(const char *s, const char *hdr)
{
    const char *p = s ? strstr(s, hdr) : NULL;
    return p ? p + strlen(hdr) : NULL;
}

static void test_vtk(rmk_test *t)
{
    meshio_mesh m;
    meshio_error e;
    const char *out = tt_tmp("ed.vtk");
    char *s;
    const char *cd, *p;
    size_t i;
    if (!RMK_CHECK_INT(t, meshio_read(DATA "ed22.msh", &m, &e), 0)) return;
    {
        double w[20];
        for (i = 0; i < 20; i++) w[i] = (double)i * 0.5;
        RMK_CHECK(t, meshio_add_efield(&m, "wide field", 5, w) != NULL);
    }
    if (!RMK_CHECK_INT(t, meshio_write(out, &m, &e), 0)) { meshio_free(&m); return; }
    s = tt_slurp(out);
    cd = after(s, "\nCELL_DATA 4\nSCALARS quality double 1\nLOOKUP_TABLE default\n");
    if (RMK_CHECK(t, cd != NULL)) {
        const meshio_field *err = meshio_find_efield(&m, "err"), *grad = meshio_find_efield(&m, "grad");
        RMK_CHECK_INT(t, tt_count(s, "CELL_DATA"), 1);
        /* scalar: 4 values, one per line, equal to the stored ones */
        p = after(cd, "\nSCALARS err double 1\nLOOKUP_TABLE default\n");
        if (RMK_CHECK(t, p != NULL && err != NULL)) {
            char *q;
            for (i = 0; i < 4; i++) {
                double d = strtod(p, &q);
                if (!RMK_CHECK(t, q != p && *q == '\n' && d == err->values[i])) break;
                p = q + 1;
            }
            RMK_CHECK(t, strncmp(p, "SCALARS grad double 2\n", 22) == 0);
        }
        /* 2 components: 4 lines of 2 */
        p = after(cd, "\nSCALARS grad double 2\nLOOKUP_TABLE default\n");
        if (RMK_CHECK(t, p != NULL && grad != NULL)) {
            char *q;
            for (i = 0; i < 8; i++) {
                double d = strtod(p, &q);
                if (!RMK_CHECK(t, q != p && *q == (i % 2 ? '\n' : ' ') && d == grad->values[i])) break;
                p = q + 1;
            }
        }
        /* more than 4 components: a FIELD array of 4 tuples */
        p = after(cd, "\nFIELD FieldData 1\nwide_field 5 4 double\n");
        if (RMK_CHECK(t, p != NULL)) {
            char *q;
            for (i = 0; i < 20; i++) {
                double d = strtod(p, &q);
                if (!RMK_CHECK(t, q != p && d == (double)i * 0.5)) break;
                p = q;
            }
            RMK_CHECK(t, strcmp(p, "\n") == 0);
        }
    }
    free(s);
    meshio_free(&m);
}

/* Each malformed file fails with its line number in the message. */
static const struct {
    const char *file;
    long line;
    const char *what;
} bad_files[] = {
    {"bad_ed_undefined_tag.msh", 28, "$ElementData references undefined element tag 9"},
    {"bad_ed_count.msh", 25, "$ElementData count 4 exceeds the 3 elements"},
    {"bad_ed_truncated.msh", 27, "end of file"},
    {"bad_ed_before_elements.msh", 11, "$ElementData before $Elements"},
    {"bad_ed_ncomp.msh", 30, "has 2 components, an earlier one had 1"},
    {"bad_ed_ncomp_range.msh", 24, "component count 65 out of range"},
    {"bad_ed_duplicate_tag.msh", 11, "duplicate element tag 2"},
    {"bad41_ed_undefined_tag.msh", 31, "undefined element tag 4"},
};

static void test_malformed(rmk_test *t)
{
    size_t i;
    for (i = 0; i < sizeof bad_files / sizeof bad_files[0]; i++) {
        meshio_mesh m;
        meshio_error e;
        char path[256], where[300];
        int rc, ok;
        snprintf(path, sizeof path, DATA "%s", bad_files[i].file);
        snprintf(where, sizeof where, "%s:%ld:", path, bad_files[i].line);
        memset(&e, 0, sizeof e);
        rc = meshio_read(path, &m, &e);
        ok = RMK_CHECK_INT(t, rc, -1);
        ok = RMK_CHECK(t, strstr(e.msg, where) == e.msg) && ok;
        ok = RMK_CHECK(t, strstr(e.msg, bad_files[i].what) != NULL) && ok;
        RMK_CHECK(t, m.nv == 0 && m.xy == NULL && m.efields == NULL && m.nefields == 0);
        if (!ok) {
            rmk_test_puts("  file ");
            rmk_test_puts(path);
            rmk_test_puts(": ");
            rmk_test_puts(e.msg);
            rmk_test_puts("\n");
        }
        if (rc == 0) meshio_free(&m);
    }
}

/* Every truncation fails cleanly or reads a complete mesh; never crashes
 * or leaks (run under valgrind). */
static void test_truncations(rmk_test *t)
{
    const char *files[2] = {DATA "ed22.msh", DATA "ed41.msh"};
    int f;
    for (f = 0; f < 2; f++) {
        char *s = tt_slurp(files[f]);
        size_t n, len;
        const char *out = tt_tmp("ed_trunc.msh");
        unsigned fails = 0;
        if (!RMK_CHECK(t, s != NULL)) return;
        len = strlen(s);
        for (n = 0; n < len; n++) {
            FILE *o = fopen(out, "wb");
            meshio_mesh m;
            meshio_error e;
            fwrite(s, 1, n, o);
            fclose(o);
            if (meshio_read(out, &m, &e) == 0) meshio_free(&m);
            else {
                fails++;
                if (!RMK_CHECK(t, strncmp(e.msg, out, strlen(out)) == 0)) break;
            }
        }
        RMK_CHECK(t, fails > len / 2);
        free(s);
    }
}

void suite_tools_elementdata(rmk_test *t)
{
    RMK_TEST_RUN(t, test_ed22_read);
    RMK_TEST_RUN(t, test_ed41_read);
    RMK_TEST_RUN(t, test_roundtrip);
    RMK_TEST_RUN(t, test_cli_convert);
    RMK_TEST_RUN(t, test_api);
    RMK_TEST_RUN(t, test_vtk);
    RMK_TEST_RUN(t, test_malformed);
    RMK_TEST_RUN(t, test_truncations);
}
