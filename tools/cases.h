/*
 * cases.h - the public benchmark cases of CASES.md (DistMesh's examples):
 * domain as an rmk geometry, size function, fixed points, and the quality
 * the anchors reach. Host only.
 */
#ifndef RMK_TOOL_CASES_H
#define RMK_TOOL_CASES_H

#include "rmk.h"
#include "rmk_geom.h"

#define TOOL_CASE_MAX_NODES 8
#define TOOL_CASE_MAX_FIXED 24
#define TOOL_CASE_MAX_POLY 16

typedef struct tool_case {
    const char *name;
    const char *what;                       /* one line for --help */
    rmk_geom geom;
    rmk_geom_node nodes[TOOL_CASE_MAX_NODES];
    rmk_real poly[2 * TOOL_CASE_MAX_POLY];  /* polygon vertices, when the domain has one */
    size_t nfixed;
    rmk_real fixed[2 * TOOL_CASE_MAX_FIXED];
    double scale;                           /* multiplies h (rmk mesh -s) */
    int kind;                               /* which size function */
    double uniform_h;                       /* > 0 when h is constant (scaled) */
    /* The better of DistMesh and Gmsh per metric (CASES.md): rmk's bar. */
    double bar_min_q, bar_mean_q;
} tool_case;

/* Sets up case `name` with h scaled by `scale`. Returns 0, or -1 for an
 * unknown name. */
int tool_case_setup(tool_case *c, const char *name, double scale);
/* The wanted size at p (the rmk size callback; ctx = the tool_case). */
rmk_real tool_case_h(const rmk_real p[2], void *ctx);
/* The names, for --help: NULL-terminated. */
extern const char *const tool_case_names[];
const char *tool_case_what(const char *name);

#endif
