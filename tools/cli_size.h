/* cli_size.h - the size-field commands of `rmk` (cli_size.c). */
#ifndef RMK_TOOL_CLI_SIZE_H
#define RMK_TOOL_CLI_SIZE_H

#include <stdio.h>
#include "meshio.h"

/* The per-node size field of a mesh: --sol FILE, else the field NAME
 * (for "h0", a .mesh's "h" too). NULL with a message on err. */
const meshio_field *tool_size_field(meshio_mesh *m, const char *in, const char *name, const char *sol,
                                     FILE *err);

extern const char rmk_usage_gradlimit[];
int rmk_cmd_gradlimit(int argc, char **argv, const char *prog, FILE *out, FILE *err);
extern const char rmk_usage_sizefield[];
int rmk_cmd_sizefield(int argc, char **argv, const char *prog, FILE *out, FILE *err);

extern const char rmk_usage_mesh[];
int rmk_cmd_mesh(int argc, char **argv, const char *prog, FILE *out, FILE *err);
extern const char rmk_usage_remesh[];
int rmk_cmd_remesh(int argc, char **argv, const char *prog, FILE *out, FILE *err);

#endif
