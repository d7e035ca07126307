/* cli_svg.h - `rmk svg` (cli_svg.c) and the SVG writer with options
 * (meshio_svg.c). */
#ifndef RMK_TOOL_CLI_SVG_H
#define RMK_TOOL_CLI_SVG_H

#include <stdio.h>
#include "meshio.h"

/* What the triangles of the picture are coloured by. */
typedef struct meshio_svg_opts {
    const char *field; /* NULL: quality (red 0 -> yellow -> green 1); else a scalar
                          node field (each triangle: the mean of its corners) or,
                          if no node field has that name, a triangle field */
    int log_scale;     /* field colours on a log10 scale (values must be > 0);
                          the corner mean is then taken of the logs */
    const char *title; /* a caption above the legend, or NULL */
    int edges;         /* draw the triangle edges (1, the default of meshio_write_svg) */
} meshio_svg_opts;

/* meshio_write_svg with options; opts NULL = the quality picture.
 * Fails (-1, message in err) when the field is missing, not scalar, or
 * has no value > 0 on a log scale. */
int meshio_write_svg_opts(const char *path, const meshio_mesh *m, const meshio_svg_opts *opts,
                          meshio_error *err);

extern const char rmk_usage_svg[];
int rmk_cmd_svg(int argc, char **argv, const char *prog, FILE *out, FILE *err);

#endif
