/*
 * tt_util.h - helpers of the host tool tests: an independent, deliberately
 * simple MSH 2.2 reader (fgets + sscanf, no code shared with tools/), an
 * independent quality formula, file helpers.
 */
#ifndef TT_UTIL_H
#define TT_UTIL_H

#include <stddef.h>
#include <stdint.h>
#include "rmk_test.h"

typedef struct tt_mesh {
    size_t nv, nt;
    double *xy;          /* in file order */
    unsigned long *tag;  /* node tags */
    size_t *tri;         /* 0-based, in file order */
    double *h0;          /* the $NodeData "h0" by node, or NULL */
} tt_mesh;

/* Reads a well-formed MSH 2.2 file. Returns 0 on success. */
int tt_read_msh22(const char *path, tt_mesh *m);
void tt_free(tt_mesh *m);

/* q = 2 r_in / r_out = 8 A^2 / (s a b c), s the half perimeter. */
double tt_quality(const double *p, const double *q, const double *r);
/* Edges used by exactly one triangle. */
size_t tt_boundary_edges(const tt_mesh *m);

/* The whole file as a NUL-terminated string (malloc'ed) or NULL. */
char *tt_slurp(const char *path);
size_t tt_count(const char *hay, const char *needle);
/* Creates build/tmp and returns "build/tmp/<name>" in a static buffer
 * (one of 4 rotating). */
const char *tt_tmp(const char *name);

/* What one in-process run of the rmk command line printed. */
typedef struct tt_run {
    int rc;
    char out[4096];
    char err[4096];
} tt_run;

/* Runs `rmk ARGS...` (NULL-terminated, at most 30 arguments) through
 * rmk_cli with its output captured; the result lives until the next call. */
tt_run *tt_cli(const char **args);

#endif
