/*
 * kmesh.h - a host mesh (meshio) inside an rmk kernel mesh, for the
 * commands that run kernel algorithms. Host only: the arena buffer is
 * malloc'ed here, sized by the kernel's own formulas.
 */
#ifndef RMK_TOOL_KMESH_H
#define RMK_TOOL_KMESH_H

#include <stdio.h>
#include "meshio.h"
#include "rmk.h"

typedef struct tool_kmesh {
    void *buffer;     /* the arena's memory (malloc) */
    rmk_arena arena;  /* the mesh arrays, then `scratch_bytes` for algorithms */
    rmk_mesh2 mesh;
    rmk_mesh2_import_info info;
} tool_kmesh;

/* Imports m (compacted by the caller: no unused nodes) into k with room for
 * scratch_bytes more in k->arena. On failure prints "rmk: PATH: ..." to err
 * (with the kernel status and where) and returns the rmk status (< 0), or
 * RMK_E_NOMEM when malloc fails; k owns nothing then. */
int tool_kmesh_load(tool_kmesh *k, const meshio_mesh *m, size_t scratch_bytes, const char *path,
                    FILE *err);
/* As tool_kmesh_load, with vertex and triangle capacities of at least
 * max_v, max_t (for commands that refine the mesh). */
int tool_kmesh_load_cap(tool_kmesh *k, const meshio_mesh *m, size_t max_v, size_t max_t,
                        size_t scratch_bytes, const char *path, FILE *err);
void tool_kmesh_free(tool_kmesh *k);
/* A buffer for an arena, freed with free(): from 8 MiB up aligned to
 * 2 MiB and marked for transparent huge pages. NULL when out of memory. */
void *tool_arena_alloc(size_t bytes);

/* The live vertices and triangles of a kernel mesh, renumbered densely,
 * into a fresh meshio mesh, with the sizes mesh->h as the node field "h".
 * Returns 0, or -1 when out of memory (out freed). */
int tool_kmesh_export(const rmk_mesh2 *mesh, meshio_mesh *out);
/* tool_kmesh_export, then meshio_write to path (the format its extension
 * names). Returns 0, or -1 with "rmk: ..." on err. */
int tool_kmesh_write(const rmk_mesh2 *mesh, const char *path, FILE *err);

#endif
