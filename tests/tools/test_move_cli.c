/*
 * test_move_cli.c - `rmk move` end to end (host only): both demos for a
 * short run at a coarse scale, every period's JSON line checked against
 * the bars (valid mesh, min q >= 0.3, vertex count within the
 * capacity, min q back above 0.6 soon after the motion stops), the SVG
 * frames on disk, the budget obeyed, the same hash on a second run, the
 * help and the usage errors.
 */
#include "meshio.h"
#include "rmk_cli.h"
#include "tt_util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Short runs: 500 periods at scale 2 (~130 vertices): h is twice the
 * default and the motion per period too, so the motion per period relative
 * to h is that of the 1000-step default runs (bench/bench_move.sh). */
#define MV_STEPS 500
#define MV_SCALE "2"
#define MV_EVERY 100
#define MV_MIN_Q 0.3
#define MV_RECOVER_STEPS 20 /* "within a few steps": of the 40 steps at rest */

/* What one in-process run printed, without tt_cli's 4 KB limit. */
typedef struct mv_run {
    int rc;
    char *out;
    char err[4096];
} mv_run;

static char *mv_read_all(FILE *f)
{
    long n;
    char *s;
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    rewind(f);
    s = malloc((size_t)(n > 0 ? n : 0) + 1);
    if (s == NULL) return NULL;
    s[fread(s, 1, (size_t)(n > 0 ? n : 0), f)] = '\0';
    return s;
}

static void mv_run_free(mv_run *r)
{
    free(r->out);
    r->out = NULL;
}

/* Runs `rmk ARGS...` (NULL-terminated, at most 30). */
static void mv_cli(const char **args, mv_run *r)
{
    char *argv[32];
    int argc = 0;
    FILE *o = tmpfile(), *e = tmpfile();
    size_t got;
    argv[argc++] = (char *)"rmk";
    while (args[argc - 1] != NULL && argc < 31) {
        argv[argc] = (char *)args[argc - 1];
        argc++;
    }
    r->rc = rmk_cli(argc, argv, o, e);
    r->out = mv_read_all(o);
    rewind(e);
    got = fread(r->err, 1, sizeof r->err - 1, e);
    r->err[got] = '\0';
    fclose(o);
    fclose(e);
}

/* Ends the line at `line` (its newline becomes NUL) and returns where the
 * next one starts (the end of the text after the last). */
static char *mv_cut_line(char *line)
{
    char *next = strchr(line, '\n');
    if (next == NULL) return line + strlen(line);
    *next = '\0';
    return next + 1;
}

/* The number after "key": in the line (a JSON object on one line); -1 if
 * the key is missing or null. */
static double mv_num(const char *line, const char *key)
{
    char pat[64];
    const char *p;
    snprintf(pat, sizeof pat, "\"%s\":", key);
    p = strstr(line, pat);
    if (p == NULL) return -1.0;
    p += strlen(pat);
    if (strncmp(p, "null", 4) == 0) return -1.0;
    return strtod(p, NULL);
}

static int mv_true(const char *line, const char *key)
{
    char pat[64];
    snprintf(pat, sizeof pat, "\"%s\":true", key);
    return strstr(line, pat) != NULL;
}

/* The hash string of the summary line, into buf. */
static void mv_hash(const char *line, char *buf, size_t n)
{
    const char *p = strstr(line, "\"hash\":\"");
    size_t k = 0;
    buf[0] = '\0';
    if (p == NULL) return;
    for (p += 8; *p != '\0' && *p != '"' && k + 1 < n; p++) buf[k++] = *p;
    buf[k] = '\0';
}

static int mv_exists(const char *path)
{
    FILE *f = fopen(path, "r");
    char head[6] = {0};
    int ok;
    if (f == NULL) return 0;
    ok = fread(head, 1, 5, f) == 5 && strcmp(head, "<?xml") == 0;
    fclose(f);
    return ok;
}

/* Runs one demo and checks every line; returns the summary's hash in hash. */
static void mv_check_case(rmk_test *t, const char *name, char *hash, size_t nhash)
{
    char dir[512], path[600], steps[16], every[16];
    const char *args[] = { "move", name, "--steps", steps, "-s", MV_SCALE, "--every", every, "-o", dir, NULL };
    mv_run r;
    char *line, *next, *summary = NULL;
    long expect = 0;
    int k;
    double capacity, worst_q = 2.0;
    size_t bad_valid = 0, bad_q = 0, bad_v = 0;
    snprintf(dir, sizeof dir, "%s", tt_tmp(name));
    snprintf(steps, sizeof steps, "%d", MV_STEPS);
    snprintf(every, sizeof every, "%d", MV_EVERY);
    for (k = 0; k <= MV_STEPS; k++) { /* no frame left from an earlier run */
        snprintf(path, sizeof path, "%s/frame_%04d.svg", dir, k);
        remove(path);
    }
    mv_cli(args, &r);
    RMK_CHECK_INT(t, r.rc, 0);
    if (!RMK_CHECK(t, r.out != NULL)) return;
    /* the summary first: it has the capacity */
    for (line = r.out; line != NULL && *line != '\0'; line = next) {
        next = strchr(line, '\n');
        if (next != NULL) *next++ = '\0';
        if (strstr(line, "\"summary\":true") != NULL) summary = line;
    }
    if (!RMK_CHECK(t, summary != NULL)) { mv_run_free(&r); return; }
    capacity = mv_num(summary, "capacity");
    RMK_CHECK(t, capacity > 0.0);
    /* every step line, in order (the lines are NUL-separated now) */
    for (line = r.out; line < summary; line += strlen(line) + 1) {
        double q = mv_num(line, "min_q"), v = mv_num(line, "vertices");
        if (!RMK_CHECK_INT(t, (long)mv_num(line, "step"), expect)) break;
        expect++;
        if (!mv_true(line, "valid")) bad_valid++;
        if (!(q >= MV_MIN_Q)) bad_q++;
        if (q < worst_q) worst_q = q;
        if (!(v > 0.0 && v <= capacity)) bad_v++;
    }
    RMK_CHECK_INT(t, expect, MV_STEPS + 1);
    RMK_CHECK_INT(t, bad_valid, 0);
    RMK_CHECK_INT(t, bad_v, 0);
    if (!RMK_CHECK_INT(t, bad_q, 0))
        fprintf(stdout, "    %s: %zu steps with min q < %.1f, lowest %.4f\n", name, bad_q, MV_MIN_Q, worst_q);
    RMK_CHECK_INT(t, (long)mv_num(summary, "steps"), MV_STEPS);
    RMK_CHECK_INT(t, (long)mv_num(summary, "invalid"), 0);
    RMK_CHECK_INT(t, (long)mv_num(summary, "errors"), 0);
    RMK_CHECK(t, mv_num(summary, "max_vertices") <= capacity);
    RMK_CHECK(t, mv_num(summary, "max_work") <= mv_num(summary, "work_bound"));
    {
        double rec = mv_num(summary, "recovery_steps");
        if (!RMK_CHECK(t, rec >= 0.0 && rec <= MV_RECOVER_STEPS))
            fprintf(stdout, "    %s: recovery_steps %g (-1: never above 0.6)\n", name, rec);
    }
    /* frames: every MV_EVERY-th step, nothing in between */
    for (k = 0; k <= MV_STEPS; k++) {
        snprintf(path, sizeof path, "%s/frame_%04d.svg", dir, k);
        if (k % MV_EVERY == 0) {
            if (!RMK_CHECK(t, mv_exists(path))) fprintf(stdout, "    missing %s\n", path);
        } else if (!RMK_CHECK(t, !mv_exists(path))) {
            fprintf(stdout, "    unexpected %s\n", path);
        }
    }
    RMK_CHECK_INT(t, (long)mv_num(summary, "frames"), MV_STEPS / MV_EVERY + 1);
    mv_hash(summary, hash, nhash);
    RMK_CHECK(t, strncmp(hash, "0x", 2) == 0 && strlen(hash) == 10);
    mv_run_free(&r);
}

static void test_move_rotating_ellipse_stays_valid_and_good(rmk_test *t)
{
    char h1[32], h2[32];
    mv_check_case(t, "rotating_ellipse", h1, sizeof h1);
    /* the same run again gives the same mesh bits */
    mv_check_case(t, "rotating_ellipse", h2, sizeof h2);
    RMK_CHECK(t, strcmp(h1, h2) == 0);
}

static void test_move_piston_stays_valid_and_good(rmk_test *t)
{
    char h1[32];
    mv_check_case(t, "piston", h1, sizeof h1);
}

static void test_move_budget_is_obeyed(rmk_test *t)
{
    const char *dir = tt_tmp("move_budget");
    const char *args[] = { "move", "piston", "--steps", "30", "-s", "2", "--budget", "1500", "--every", "1000",
                           "-o", dir, NULL };
    mv_run r;
    char *line, *next;
    size_t lines = 0, over = 0, invalid = 0, cut = 0;
    mv_cli(args, &r);
    RMK_CHECK_INT(t, r.rc, 0);
    if (!RMK_CHECK(t, r.out != NULL)) return;
    for (line = r.out; *line != '\0'; line = next) {
        next = mv_cut_line(line);
        if (strstr(line, "\"step\":") == NULL) continue;
        lines++;
        if (mv_num(line, "work") > 1500.0) over++;
        if (!mv_true(line, "valid")) invalid++;
        if (strstr(line, "\"status\":\"budget\"") != NULL) cut++;
    }
    RMK_CHECK_INT(t, lines, 31);
    RMK_CHECK_INT(t, over, 0);
    RMK_CHECK_INT(t, invalid, 0);
    RMK_CHECK(t, cut > 0); /* 1500 units is less than one spring iteration here */
    mv_run_free(&r);
}

static void test_move_help_lists_the_cases(rmk_test *t)
{
    const char *a1[] = { "move", "--help", NULL };
    const char *a2[] = { "help", "move", NULL };
    tt_run *r = tt_cli(a1);
    RMK_CHECK_INT(t, r->rc, 0);
    RMK_CHECK(t, strstr(r->out, "usage: rmk move") != NULL);
    RMK_CHECK(t, strstr(r->out, "  rotating_ellipse ") != NULL);
    RMK_CHECK(t, strstr(r->out, "  piston ") != NULL);
    r = tt_cli(a2);
    RMK_CHECK_INT(t, r->rc, 0);
    RMK_CHECK(t, strstr(r->out, "usage: rmk move") != NULL);
}

static void test_move_bad_arguments_give_distinct_errors(rmk_test *t)
{
    const char *dir = tt_tmp("move_bad");
    const char *cases[][12] = {
        { "move", "--steps", "5", "-o", dir, NULL },
        { "move", "nope", "--steps", "5", "-o", dir, NULL },
        { "move", "piston", "-o", dir, NULL },
        { "move", "piston", "--steps", "0", "-o", dir, NULL },
        { "move", "piston", "--steps", "2.5", "-o", dir, NULL },
        { "move", "piston", "--steps", "5", "--budget", "0", "-o", dir, NULL },
        { "move", "piston", "--steps", "5", "-s", "100", "-o", dir, NULL },
        { "move", "piston", "--steps", "5", "--every", "0", "-o", dir, NULL },
        { "move", "piston", "--steps", "5", "--substeps", "65", "-o", dir, NULL },
        { "move", "piston", "--steps", "5", "--mend", "1.5", "-o", dir, NULL },
        { "move", "piston", "--steps", "5", NULL },
        { "move", "piston", "--steps", "5", "--bogus", "-o", dir, NULL },
        { "move", "piston", "extra", "--steps", "5", "-o", dir, NULL },
    };
    const size_t n = sizeof cases / sizeof cases[0];
    char first[sizeof cases / sizeof cases[0]][256];
    size_t i, j;
    for (i = 0; i < n; i++) {
        tt_run *r = tt_cli(cases[i]);
        size_t len = strcspn(r->err, "\n");
        RMK_CHECK_INT(t, r->rc, 2);
        RMK_CHECK(t, strncmp(r->err, "rmk: ", 5) == 0);
        RMK_CHECK(t, strstr(r->err, "usage: rmk move") != NULL);
        snprintf(first[i], sizeof first[i], "%.*s", (int)len, r->err);
    }
    for (i = 0; i < n; i++)
        for (j = i + 1; j < n; j++)
            if (!RMK_CHECK(t, strcmp(first[i], first[j]) != 0))
                fprintf(stdout, "    same message for cases %zu and %zu: %s\n", i, j, first[i]);
}

/* --mesh writes the last step's mesh: read back, it has the vertex and
 * triangle counts of the last JSON line; a format rmk cannot write is a
 * usage error (exit 2) before any step runs. */
static void test_move_writes_the_last_mesh(rmk_test *t)
{
    const char *dir = tt_tmp("move_mesh");
    char path[4096], bad[4096], *last = NULL, *line, *next;
    const char *args[] = { "move", "piston", "--steps", "5", "-s", "2", "--every", "1000", "--mesh", path,
                           "-o", dir, NULL };
    const char *bargs[] = { "move", "piston", "--steps", "2", "-s", "2", "--every", "1000", "--mesh", bad,
                            "-o", dir, NULL };
    meshio_mesh m;
    meshio_error e;
    mv_run r;
    tt_run *b;
    snprintf(path, sizeof path, "%s/last.mesh", dir);
    snprintf(bad, sizeof bad, "%s/last.xyz", dir);
    remove(path);
    mv_cli(args, &r);
    RMK_CHECK_INT(t, r.rc, 0);
    if (!RMK_CHECK(t, r.out != NULL)) return;
    for (line = r.out; *line != '\0'; line = next) {
        next = mv_cut_line(line);
        if (strstr(line, "\"step\":") != NULL) last = line;
    }
    if (RMK_CHECK(t, last != NULL) && RMK_CHECK_INT(t, meshio_read(path, &m, &e), 0)) {
        RMK_CHECK(t, (double)m.nv == mv_num(last, "vertices"));
        RMK_CHECK(t, (double)m.nt == mv_num(last, "triangles"));
        RMK_CHECK(t, m.nt > 100);
        meshio_free(&m);
    }
    mv_run_free(&r);
    b = tt_cli(bargs);
    RMK_CHECK_INT(t, b->rc, 2);
    RMK_CHECK(t, strstr(b->err, "last.xyz") != NULL);
    RMK_CHECK(t, strstr(b->err, "--mesh needs") != NULL);
}

void suite_tools_move(rmk_test *t)
{
    RMK_TEST_RUN(t, test_move_help_lists_the_cases);
    RMK_TEST_RUN(t, test_move_bad_arguments_give_distinct_errors);
    RMK_TEST_RUN(t, test_move_budget_is_obeyed);
    RMK_TEST_RUN(t, test_move_writes_the_last_mesh);
    RMK_TEST_RUN(t, test_move_rotating_ellipse_stays_valid_and_good);
    RMK_TEST_RUN(t, test_move_piston_stays_valid_and_good);
}
