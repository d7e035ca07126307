/*
 * test_formats.c - the readers and writers of tools/meshio*.c.
 * Expected values come from the hand-written files in tests/tools/data (read
 * off by hand below) or from the independent reader of tt_util.c.
 */
#include "meshio.h"
#include "tt_util.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DATA "tests/tools/data/"
#define SAMPLE "data/square_hole.msh"
#define SAMPLE41 "data/square_hole_41.msh"

/* The mesh of small22.msh / small41.msh, by hand: the unit square split
 * into 4 around its centre, plus the unused node 77 at (5, 5). */
static const double small_xy[12] = {0, 0, 1, 0, 1, 1, 0, 1, 0.5, 0.5, 5, 5};
static const uint32_t small_tri[12] = {0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 4, 0};
static const uint64_t small_tags[6] = {10, 20, 30, 40, 99, 77};
static const double small_h0[6] = {0.10, 0.20, 0.30, 0.40, 0.99, 0.77};

static int check_small(rmk_test *t, const meshio_mesh *m)
{
    size_t i;
    const meshio_field *h0;
    if (!RMK_CHECK_INT(t, m->nv, 6) || !RMK_CHECK_INT(t, m->nt, 4)) return 0;
    for (i = 0; i < 12; i++) if (!RMK_CHECK(t, m->xy[i] == small_xy[i])) break;
    for (i = 0; i < 12; i++) if (!RMK_CHECK_INT(t, m->tri[i], small_tri[i])) break;
    if (RMK_CHECK(t, m->vtag != NULL))
        for (i = 0; i < 6; i++) if (!RMK_CHECK_INT(t, m->vtag[i], small_tags[i])) break;
    h0 = meshio_find_field(m, "h0");
    if (!RMK_CHECK(t, h0 != NULL)) return 0;
    RMK_CHECK_INT(t, h0->ncomp, 1);
    for (i = 0; i < 6; i++) if (!RMK_CHECK(t, h0->values[i] == small_h0[i])) break;
    return 1;
}

static void test_msh22_small(rmk_test *t)
{
    meshio_mesh m;
    meshio_error e;
    const meshio_field *vel;
    size_t i;
    if (!RMK_CHECK_INT(t, meshio_read(DATA "small22.msh", &m, &e), 0)) { rmk_test_puts(e.msg); return; }
    check_small(t, &m);
    RMK_CHECK_INT(t, m.skipped_points_lines, 2);
    RMK_CHECK_INT(t, m.skipped_other, 1);
    RMK_CHECK_INT(t, m.nfields, 2);
    vel = meshio_find_field(&m, "vel field");
    if (RMK_CHECK(t, vel != NULL) && RMK_CHECK_INT(t, vel->ncomp, 2)) {
        static const double want[12] = {1, -1, 2, -2, 3, -3, 4, -4, 9, -9, 7, -7};
        for (i = 0; i < 12; i++) if (!RMK_CHECK(t, vel->values[i] == want[i])) break;
    }
    if (RMK_CHECK(t, m.tref != NULL)) for (i = 0; i < 4; i++) if (!RMK_CHECK_INT(t, m.tref[i], 1)) break;
    meshio_free(&m);
}

static void test_msh41_small(rmk_test *t)
{
    meshio_mesh m;
    meshio_error e;
    if (!RMK_CHECK_INT(t, meshio_read(DATA "small41.msh", &m, &e), 0)) { rmk_test_puts(e.msg); return; }
    check_small(t, &m);
    RMK_CHECK_INT(t, m.skipped_points_lines, 2);
    RMK_CHECK_INT(t, m.skipped_other, 0);
    RMK_CHECK_INT(t, m.nfields, 1);
    meshio_free(&m);
}

static int same_mesh(rmk_test *t, const meshio_mesh *a, const meshio_mesh *b)
{
    size_t i, k;
    if (!RMK_CHECK_INT(t, a->nv, b->nv) || !RMK_CHECK_INT(t, a->nt, b->nt)) return 0;
    for (i = 0; i < 2 * a->nv; i++)
        if (!RMK_CHECK(t, a->xy[i] == b->xy[i])) return 0;
    for (i = 0; i < 3 * a->nt; i++)
        if (!RMK_CHECK_INT(t, a->tri[i], b->tri[i])) return 0;
    if (!RMK_CHECK_INT(t, a->nfields, b->nfields)) return 0;
    for (k = 0; k < a->nfields; k++) {
        const meshio_field *fa = &a->fields[k], *fb = &b->fields[k];
        RMK_CHECK(t, strcmp(fa->name, fb->name) == 0);
        if (!RMK_CHECK_INT(t, fa->ncomp, fb->ncomp)) return 0;
        for (i = 0; i < a->nv * (size_t)fa->ncomp; i++)
            if (!RMK_CHECK(t, fa->values[i] == fb->values[i])) return 0;
    }
    return 1;
}

static void test_msh_roundtrip_small(rmk_test *t)
{
    meshio_mesh a, b;
    meshio_error e;
    const char *out = tt_tmp("rt_small.msh");
    size_t i;
    if (!RMK_CHECK_INT(t, meshio_read(DATA "small22.msh", &a, &e), 0)) return;
    if (!RMK_CHECK_INT(t, meshio_write(out, &a, &e), 0)) { meshio_free(&a); return; }
    if (RMK_CHECK_INT(t, meshio_read(out, &b, &e), 0)) {
        same_mesh(t, &a, &b);
        if (RMK_CHECK(t, b.tref != NULL)) for (i = 0; i < 4; i++) if (!RMK_CHECK_INT(t, b.tref[i], a.tref[i])) break;
        meshio_free(&b);
    }
    meshio_free(&a);
}

/* The sample: meshio agrees with the independent reader, then survives
 * msh -> msh and msh -> mesh + sol -> msh. */
static void test_sample_roundtrips(rmk_test *t)
{
    tt_mesh ref;
    meshio_mesh a, b, c;
    meshio_error e;
    const char *o1 = tt_tmp("rt_sample.msh"), *o2 = tt_tmp("rt_sample.mesh"), *o3 = tt_tmp("rt_sample2.msh");
    const char *sol = tt_tmp("rt_sample.sol");
    size_t i;
    const meshio_field *h;
    if (!RMK_CHECK_INT(t, tt_read_msh22(SAMPLE, &ref), 0)) return;
    RMK_CHECK(t, ref.nt > 100 && ref.h0 != NULL);
    if (!RMK_CHECK_INT(t, meshio_read(SAMPLE, &a, &e), 0)) { tt_free(&ref); return; }
    RMK_CHECK_INT(t, a.nv, ref.nv);
    RMK_CHECK_INT(t, a.nt, ref.nt);
    if (a.nv == ref.nv && a.nt == ref.nt) {
        for (i = 0; i < 2 * a.nv; i++) if (!RMK_CHECK(t, a.xy[i] == ref.xy[i])) break;
        for (i = 0; i < 3 * a.nt; i++) if (!RMK_CHECK_INT(t, a.tri[i], ref.tri[i])) break;
        h = meshio_find_field(&a, "h0");
        if (RMK_CHECK(t, h != NULL && ref.h0 != NULL))
            for (i = 0; i < a.nv; i++) if (!RMK_CHECK(t, h->values[i] == ref.h0[i])) break;
    }
    /* msh -> msh */
    RMK_CHECK_INT(t, meshio_write(o1, &a, &e), 0);
    if (RMK_CHECK_INT(t, meshio_read(o1, &b, &e), 0)) {
        same_mesh(t, &a, &b);
        meshio_free(&b);
    }
    /* msh -> mesh + sol -> msh: the field comes back as "h" */
    remove(sol);
    RMK_CHECK_INT(t, meshio_write(o2, &a, &e), 0);
    {
        char *s = tt_slurp(sol);
        RMK_CHECK(t, s != NULL && strstr(s, "SolAtVertices") != NULL);
        free(s);
    }
    if (RMK_CHECK_INT(t, meshio_read(o2, &b, &e), 0)) {
        RMK_CHECK_INT(t, meshio_write(o3, &b, &e), 0);
        if (RMK_CHECK_INT(t, meshio_read(o3, &c, &e), 0)) {
            if (RMK_CHECK_INT(t, c.nv, a.nv) && RMK_CHECK_INT(t, c.nt, a.nt)) {
                for (i = 0; i < 2 * a.nv; i++) if (!RMK_CHECK(t, c.xy[i] == a.xy[i])) break;
                for (i = 0; i < 3 * a.nt; i++) if (!RMK_CHECK_INT(t, c.tri[i], a.tri[i])) break;
                h = meshio_find_field(&c, "h");
                if (RMK_CHECK(t, h != NULL && ref.h0 != NULL))
                    for (i = 0; i < a.nv; i++) if (!RMK_CHECK(t, h->values[i] == ref.h0[i])) break;
            }
            meshio_free(&c);
        }
        meshio_free(&b);
    }
    meshio_free(&a);
    tt_free(&ref);
}

/* MSH 4.1 of the sample (nodes in another order): same mesh by node tag. */
static void test_sample41(rmk_test *t)
{
    tt_mesh ref;
    meshio_mesh m;
    meshio_error e;
    size_t i, k;
    uint32_t *by_tag;
    const meshio_field *h;
    if (!RMK_CHECK_INT(t, tt_read_msh22(SAMPLE, &ref), 0)) return;
    if (!RMK_CHECK_INT(t, meshio_read(SAMPLE41, &m, &e), 0)) { rmk_test_puts(e.msg); tt_free(&ref); return; }
    if (RMK_CHECK_INT(t, m.nv, ref.nv) && RMK_CHECK_INT(t, m.nt, ref.nt) && RMK_CHECK(t, m.vtag != NULL)) {
        /* the sample's tags are 1..nv */
        by_tag = calloc(m.nv + 1, sizeof *by_tag);
        for (i = 0; i < m.nv; i++) {
            if (!RMK_CHECK(t, m.vtag[i] >= 1 && m.vtag[i] <= m.nv)) break;
            by_tag[m.vtag[i]] = (uint32_t)i;
        }
        h = meshio_find_field(&m, "h0");
        RMK_CHECK(t, h != NULL);
        for (i = 0; i < ref.nv; i++) {
            uint32_t j = by_tag[ref.tag[i]];
            RMK_CHECK(t, m.xy[2 * j] == ref.xy[2 * i] && m.xy[2 * j + 1] == ref.xy[2 * i + 1]);
            if (h && ref.h0) RMK_CHECK(t, h->values[j] == ref.h0[i]);
        }
        for (i = 0; i < ref.nt; i++)
            for (k = 0; k < 3; k++)
                RMK_CHECK_INT(t, m.tri[3 * i + k], by_tag[ref.tag[ref.tri[3 * i + k]]]);
        free(by_tag);
    }
    meshio_free(&m);
    tt_free(&ref);
}

static void test_medit_read(rmk_test *t)
{
    meshio_mesh m;
    meshio_error e;
    static const double xy[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    static const uint32_t tri[6] = {0, 1, 2, 0, 2, 3};
    static const double hv[4] = {0.5, 0.25, 0.125, 0.0625};
    const meshio_field *h;
    size_t i;
    if (!RMK_CHECK_INT(t, meshio_read(DATA "medit3d.mesh", &m, &e), 0)) { rmk_test_puts(e.msg); return; }
    if (RMK_CHECK_INT(t, m.nv, 4) && RMK_CHECK_INT(t, m.nt, 2)) {
        for (i = 0; i < 8; i++) if (!RMK_CHECK(t, m.xy[i] == xy[i])) break;
        for (i = 0; i < 6; i++) if (!RMK_CHECK_INT(t, m.tri[i], tri[i])) break;
        for (i = 0; i < 4; i++) if (!RMK_CHECK_INT(t, m.vref[i], i + 1)) break;
        RMK_CHECK_INT(t, m.tref[0], 10);
        RMK_CHECK_INT(t, m.tref[1], 11);
        h = meshio_find_field(&m, "h");
        if (RMK_CHECK(t, h != NULL)) for (i = 0; i < 4; i++) if (!RMK_CHECK(t, h->values[i] == hv[i])) break;
    }
    meshio_free(&m);
}

static void test_compact(rmk_test *t)
{
    meshio_mesh m;
    meshio_error e;
    size_t i;
    const meshio_field *h0;
    if (!RMK_CHECK_INT(t, meshio_read(DATA "small22.msh", &m, &e), 0)) return;
    RMK_CHECK_INT(t, meshio_compact(&m), 1);
    RMK_CHECK_INT(t, m.nv, 5);
    for (i = 0; i < 10; i++) if (!RMK_CHECK(t, m.xy[i] == small_xy[i])) break;
    for (i = 0; i < 12; i++) if (!RMK_CHECK_INT(t, m.tri[i], small_tri[i])) break;
    h0 = meshio_find_field(&m, "h0");
    for (i = 0; i < 5; i++) if (!RMK_CHECK(t, h0->values[i] == small_h0[i])) break;
    RMK_CHECK_INT(t, meshio_compact(&m), 0);
    meshio_free(&m);
}

/* Each malformed file fails with its line number in the message. */
static const struct {
    const char *file;
    long line;
    const char *what;
} bad_files[] = {
    {"bad_missing_end.msh", 8, "$EndNodes"},
    {"bad_number.msh", 7, "1.0x"},
    {"bad_undefined_tag.msh", 13, "undefined node tag 9"},
    {"bad_count_too_large.msh", 9, "$EndNodes"},
    {"bad_negative_count.msh", 5, "negative"},
    {"bad_absurd_count.msh", 5, "too large"},
    {"bad_huge_count.msh", 5, "exceeds the data present"},
    {"bad_overflow_count.msh", 11, "too large"},
    {"bad_binary.msh", 2, "binary MSH is not supported"},
    {"bad_version.msh", 2, "version"},
    {"bad_no_triangles.msh", 10, "no triangles"},
    {"bad_nodedata_tag.msh", 24, "undefined node tag 7"},
    {"bad_duplicate_tag.msh", 4, "duplicate node tag 1"},
    {"bad_unclosed_section.msh", 8, "$EndPhysicalNames"},
    {"bad_short_element.msh", 13, "$EndElements"},
    {"bad_nonfinite.msh", 7, "not finite"},
    {"bad41_truncated.msh", 11, "end of file"},
    {"bad41_block_overflow.msh", 6, "exceeds"},
    {"bad41_undefined_tag.msh", 17, "undefined node tag 4"},
    {"bad_medit_index.mesh", 10, "out of range"},
    {"bad_medit_nonplanar.mesh", 7, "not planar"},
    {"bad_medit_sol.mesh", 4, "SolAtVertices count 4"},
    {"bad_medit_truncated.mesh", 9, "exceeds the data present"},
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
        if (strstr(path, "bad_medit_sol") != NULL) snprintf(where, sizeof where, DATA "bad_medit_sol.sol:%ld:", bad_files[i].line);
        else snprintf(where, sizeof where, "%s:%ld:", path, bad_files[i].line);
        memset(&e, 0, sizeof e);
        rc = meshio_read(path, &m, &e);
        ok = RMK_CHECK_INT(t, rc, -1);
        ok = RMK_CHECK(t, strstr(e.msg, where) == e.msg) && ok;
        ok = RMK_CHECK(t, strstr(e.msg, bad_files[i].what) != NULL) && ok;
        RMK_CHECK(t, m.nv == 0 && m.xy == NULL && m.fields == NULL);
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

static void test_missing_file(rmk_test *t)
{
    meshio_mesh m;
    meshio_error e;
    meshio_init(&m);
    RMK_CHECK_INT(t, meshio_read(DATA "no_such_file.msh", &m, &e), -1);
    RMK_CHECK(t, strstr(e.msg, "no_such_file.msh: cannot open") != NULL);
    RMK_CHECK_INT(t, meshio_read(DATA "small22.vtk", &m, &e), -1);
    RMK_CHECK_INT(t, meshio_write("build/tmp/no_such_dir/x.msh", &m, &e), -1);
}

/* Every truncation of a valid file fails cleanly (or reads a prefix that
 * is itself a complete mesh); never crashes. */
static void test_truncations(rmk_test *t)
{
    const char *files[2] = {DATA "small22.msh", DATA "small41.msh"};
    int f;
    for (f = 0; f < 2; f++) {
        char *s = tt_slurp(files[f]);
        size_t n, len;
        const char *out = tt_tmp("trunc.msh");
        unsigned fails = 0, oks = 0;
        if (!RMK_CHECK(t, s != NULL)) return;
        len = strlen(s);
        for (n = 0; n < len; n++) {
            FILE *o = fopen(out, "wb");
            meshio_mesh m;
            meshio_error e;
            fwrite(s, 1, n, o);
            fclose(o);
            if (meshio_read(out, &m, &e) == 0) { oks++; meshio_free(&m); }
            else {
                fails++;
                if (!RMK_CHECK(t, strncmp(e.msg, out, strlen(out)) == 0)) break;
            }
        }
        /* only prefixes that end after the elements (inside or before the
         * node data) can be complete meshes */
        RMK_CHECK(t, fails > len / 2);
        free(s);
    }
}

static void test_vtk(rmk_test *t)
{
    tt_mesh ref;
    meshio_mesh m;
    meshio_error e;
    const char *out = tt_tmp("sample.vtk");
    char *s, *p, hdr[64];
    size_t i;
    if (!RMK_CHECK_INT(t, tt_read_msh22(SAMPLE, &ref), 0)) return;
    if (!RMK_CHECK_INT(t, meshio_read(SAMPLE, &m, &e), 0)) { tt_free(&ref); return; }
    RMK_CHECK_INT(t, meshio_write(out, &m, &e), 0);
    s = tt_slurp(out);
    if (RMK_CHECK(t, s != NULL)) {
        RMK_CHECK(t, strncmp(s, "# vtk DataFile Version", 22) == 0);
        RMK_CHECK(t, strstr(s, "DATASET UNSTRUCTURED_GRID\n") != NULL);
        snprintf(hdr, sizeof hdr, "\nPOINTS %zu double\n", ref.nv);
        RMK_CHECK(t, strstr(s, hdr) != NULL);
        snprintf(hdr, sizeof hdr, "\nCELLS %zu %zu\n", ref.nt, 4 * ref.nt);
        RMK_CHECK(t, strstr(s, hdr) != NULL);
        snprintf(hdr, sizeof hdr, "\nCELL_TYPES %zu\n", ref.nt);
        p = strstr(s, hdr);
        if (RMK_CHECK(t, p != NULL)) {
            p += strlen(hdr);
            for (i = 0; i < ref.nt; i++, p += 2)
                if (!RMK_CHECK(t, p[0] == '5' && p[1] == '\n')) break;
        }
        snprintf(hdr, sizeof hdr, "\nPOINT_DATA %zu\nSCALARS h0 double 1\n", ref.nv);
        RMK_CHECK(t, strstr(s, hdr) != NULL);
        snprintf(hdr, sizeof hdr, "\nCELL_DATA %zu\nSCALARS quality double 1\nLOOKUP_TABLE default\n", ref.nt);
        p = strstr(s, hdr);
        if (RMK_CHECK(t, p != NULL)) {
            p += strlen(hdr);
            for (i = 0; i < ref.nt; i++) {
                const size_t *c = &ref.tri[3 * i];
                double q = strtod(p, &p);
                if (!RMK_CHECK_NEAR(t, q, tt_quality(&ref.xy[2 * c[0]], &ref.xy[2 * c[1]], &ref.xy[2 * c[2]]), 1e-7))
                    break;
            }
        }
        /* the connectivity of the first cell */
        snprintf(hdr, sizeof hdr, "\n3 %zu %zu %zu\n", ref.tri[0], ref.tri[1], ref.tri[2]);
        RMK_CHECK(t, strstr(s, hdr) != NULL);
    }
    free(s);
    meshio_free(&m);
    tt_free(&ref);
}

static void test_svg(rmk_test *t)
{
    tt_mesh ref;
    meshio_mesh m;
    meshio_error e;
    const char *out = tt_tmp("sample.svg"), *out2 = tt_tmp("small.svg");
    char *s, text[64];
    if (!RMK_CHECK_INT(t, tt_read_msh22(SAMPLE, &ref), 0)) return;
    if (!RMK_CHECK_INT(t, meshio_read(SAMPLE, &m, &e), 0)) { tt_free(&ref); return; }
    RMK_CHECK_INT(t, meshio_write(out, &m, &e), 0);
    s = tt_slurp(out);
    if (RMK_CHECK(t, s != NULL)) {
        RMK_CHECK(t, strstr(s, "<svg") != NULL && strstr(s, "</svg>") != NULL);
        RMK_CHECK_INT(t, tt_count(s, "<polygon"), ref.nt);
        snprintf(text, sizeof text, "triangles: %zu<", ref.nt);
        RMK_CHECK(t, strstr(s, text) != NULL);
        snprintf(text, sizeof text, "vertices: %zu<", ref.nv);
        RMK_CHECK(t, strstr(s, text) != NULL);
        RMK_CHECK(t, strstr(s, "min q:") != NULL && strstr(s, "mean q:") != NULL);
        RMK_CHECK(t, strstr(s, ">0.0<") != NULL && strstr(s, ">1.0<") != NULL);
    }
    free(s);
    meshio_free(&m);
    tt_free(&ref);
    /* y up: in small22 the first triangle (0,0) (1,0) (0.5,0.5) has its
     * apex above (smaller SVG y than) its base; x grows to the right. */
    if (!RMK_CHECK_INT(t, meshio_read(DATA "small22.msh", &m, &e), 0)) return;
    meshio_compact(&m);
    RMK_CHECK_INT(t, meshio_write(out2, &m, &e), 0);
    s = tt_slurp(out2);
    if (RMK_CHECK(t, s != NULL)) {
        const char *p = strstr(s, "<polygon points=\"");
        double x[3], y[3];
        if (RMK_CHECK(t, p != NULL) &&
            RMK_CHECK_INT(t, sscanf(p + 17, "%lf,%lf %lf,%lf %lf,%lf", &x[0], &y[0], &x[1], &y[1], &x[2], &y[2]), 6)) {
            RMK_CHECK_NEAR(t, y[0], y[1], 1e-9);
            RMK_CHECK(t, y[2] < y[0]);
            RMK_CHECK(t, x[1] > x[0]);
            RMK_CHECK(t, x[0] >= 0.0 && x[1] <= 800.0);
            /* q = 2(sqrt 2 - 1) = 0.83: between yellow and green */
            RMK_CHECK(t, strstr(p, "fill=\"#") != NULL);
        }
        RMK_CHECK_INT(t, tt_count(s, "<polygon"), 4);
    }
    free(s);
    meshio_free(&m);
}

void suite_tools_formats(rmk_test *t)
{
    RMK_TEST_RUN(t, test_msh22_small);
    RMK_TEST_RUN(t, test_msh41_small);
    RMK_TEST_RUN(t, test_msh_roundtrip_small);
    RMK_TEST_RUN(t, test_sample_roundtrips);
    RMK_TEST_RUN(t, test_sample41);
    RMK_TEST_RUN(t, test_medit_read);
    RMK_TEST_RUN(t, test_compact);
    RMK_TEST_RUN(t, test_malformed);
    RMK_TEST_RUN(t, test_missing_file);
    RMK_TEST_RUN(t, test_truncations);
    RMK_TEST_RUN(t, test_vtk);
    RMK_TEST_RUN(t, test_svg);
}
