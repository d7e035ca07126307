#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L
#endif
#include "tt_util.h"
#include "rmk_cli.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

void tt_free(tt_mesh *m)
{
    free(m->xy);
    free(m->tag);
    free(m->tri);
    free(m->h0);
    memset(m, 0, sizeof *m);
}

static long find_tag(const tt_mesh *m, unsigned long tag)
{
    size_t i;
    for (i = 0; i < m->nv; i++)
        if (m->tag[i] == tag) return (long)i;
    return -1;
}

int tt_read_msh22(const char *path, tt_mesh *m)
{
    FILE *f = fopen(path, "r");
    char line[1024];
    int rc = -1;
    memset(m, 0, sizeof *m);
    if (f == NULL) return -1;
    while (fgets(line, sizeof line, f)) {
        if (strncmp(line, "$Nodes", 6) == 0) {
            size_t n, i;
            if (!fgets(line, sizeof line, f) || sscanf(line, "%zu", &n) != 1) goto out;
            m->xy = malloc(2 * n * sizeof *m->xy);
            m->tag = malloc(n * sizeof *m->tag);
            for (i = 0; i < n; i++) {
                double z;
                if (!fgets(line, sizeof line, f) ||
                    sscanf(line, "%lu %lf %lf %lf", &m->tag[i], &m->xy[2 * i], &m->xy[2 * i + 1], &z) != 4)
                    goto out;
            }
            m->nv = n;
        } else if (strncmp(line, "$Elements", 9) == 0) {
            size_t n, i;
            if (!fgets(line, sizeof line, f) || sscanf(line, "%zu", &n) != 1) goto out;
            m->tri = malloc(3 * n * sizeof *m->tri);
            for (i = 0; i < n; i++) {
                unsigned long id, type, ntags, v[3];
                int off, k;
                char *p;
                if (!fgets(line, sizeof line, f)) goto out;
                if (sscanf(line, "%lu %lu %lu%n", &id, &type, &ntags, &off) != 3) goto out;
                if (type != 2) continue;
                p = line + off;
                for (k = 0; k < (int)ntags; k++) strtol(p, &p, 10);
                if (sscanf(p, "%lu %lu %lu", &v[0], &v[1], &v[2]) != 3) goto out;
                for (k = 0; k < 3; k++) {
                    long idx = find_tag(m, v[k]);
                    if (idx < 0) goto out;
                    m->tri[3 * m->nt + (size_t)k] = (size_t)idx;
                }
                m->nt++;
            }
        } else if (strncmp(line, "$NodeData", 9) == 0) {
            size_t i, count;
            int is_h0;
            if (!fgets(line, sizeof line, f)) goto out; /* 1 string tag */
            if (!fgets(line, sizeof line, f)) goto out; /* name */
            is_h0 = strncmp(line, "\"h0\"", 4) == 0;
            for (i = 0; i < 5; i++)
                if (!fgets(line, sizeof line, f)) goto out; /* 1, time, 3, step, ncomp */
            if (!fgets(line, sizeof line, f) || sscanf(line, "%zu", &count) != 1) goto out;
            if (is_h0) m->h0 = calloc(m->nv ? m->nv : 1, sizeof *m->h0);
            for (i = 0; i < count; i++) {
                unsigned long tag;
                double v;
                if (!fgets(line, sizeof line, f) || sscanf(line, "%lu %lf", &tag, &v) != 2) goto out;
                if (is_h0 && find_tag(m, tag) >= 0) m->h0[find_tag(m, tag)] = v;
            }
        }
    }
    rc = 0;
out:
    fclose(f);
    if (rc != 0) tt_free(m);
    return rc;
}

double tt_quality(const double *p, const double *q, const double *r)
{
    double a = sqrt((q[0] - r[0]) * (q[0] - r[0]) + (q[1] - r[1]) * (q[1] - r[1]));
    double b = sqrt((p[0] - r[0]) * (p[0] - r[0]) + (p[1] - r[1]) * (p[1] - r[1]));
    double c = sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]));
    double area = 0.5 * fabs((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]));
    double s = 0.5 * (a + b + c);
    if (s * a * b * c == 0.0) return 0.0;
    return 8.0 * area * area / (s * a * b * c);
}

static int cmp_edge(const void *x, const void *y)
{
    const size_t *a = x, *b = y;
    if (a[0] != b[0]) return a[0] < b[0] ? -1 : 1;
    if (a[1] != b[1]) return a[1] < b[1] ? -1 : 1;
    return 0;
}

size_t tt_boundary_edges(const tt_mesh *m)
{
    size_t *e = malloc(6 * m->nt * sizeof *e), i, n = 3 * m->nt, count = 0;
    for (i = 0; i < m->nt; i++) {
        int k;
        for (k = 0; k < 3; k++) {
            size_t a = m->tri[3 * i + (size_t)k], b = m->tri[3 * i + (size_t)((k + 1) % 3)];
            e[2 * (3 * i + (size_t)k)] = a < b ? a : b;
            e[2 * (3 * i + (size_t)k) + 1] = a < b ? b : a;
        }
    }
    qsort(e, n, 2 * sizeof *e, cmp_edge);
    for (i = 0; i < n;) {
        size_t j = i + 1;
        while (j < n && cmp_edge(&e[2 * i], &e[2 * j]) == 0) j++;
        if (j - i == 1) count++;
        i = j;
    }
    free(e);
    return count;
}

char *tt_slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    char *buf;
    long n;
    if (f == NULL) return NULL;
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    buf = malloc((size_t)n + 1);
    if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) { free(buf); buf = NULL; }
    if (buf) buf[n] = '\0';
    fclose(f);
    return buf;
}

size_t tt_count(const char *hay, const char *needle)
{
    size_t n = 0, l = strlen(needle);
    const char *p = hay;
    while ((p = strstr(p, needle)) != NULL) { n++; p += l; }
    return n;
}

const char *tt_tmp(const char *name)
{
    static char bufs[4][512];
    static int k;
    char *b = bufs[k++ & 3];
    mkdir("build", 0777);
    mkdir("build/tmp", 0777);
    snprintf(b, sizeof bufs[0], "build/tmp/%s", name);
    return b;
}

tt_run *tt_cli(const char **args)
{
    static tt_run r;
    char *argv[32];
    int argc = 0;
    FILE *o = tmpfile(), *e = tmpfile();
    size_t got;
    argv[argc++] = (char *)"rmk";
    while (args[argc - 1] != NULL && argc < 31) {
        argv[argc] = (char *)args[argc - 1];
        argc++;
    }
    r.rc = rmk_cli(argc, argv, o, e);
    rewind(o);
    got = fread(r.out, 1, sizeof r.out - 1, o);
    r.out[got] = '\0';
    rewind(e);
    got = fread(r.err, 1, sizeof r.err - 1, e);
    r.err[got] = '\0';
    fclose(o);
    fclose(e);
    return &r;
}
