/* kmesh.c - see kmesh.h. */
#include "kmesh.h"

#include <stdlib.h>
#include <string.h>

static int is_vertex_status(int st)
{
    return st == RMK_E_NONFINITE || st == RMK_E_RANGE || st == RMK_E_NONMANIFOLD_VERTEX ||
           st == RMK_E_ISOLATED;
}

int tool_kmesh_load(tool_kmesh *k, const meshio_mesh *m, size_t scratch_bytes, const char *path, FILE *err)
{
    size_t bytes, i;
    rmk_real *xy;
    rmk_index *tri;
    int st;
    memset(k, 0, sizeof *k);
    if (m->nv > RMK_MESH2_MAX_VERTICES || m->nt > RMK_MESH2_MAX_TRIANGLES) {
        fprintf(err, "rmk: %s: mesh too large for the kernel (%zu vertices, %zu triangles)\n", path, m->nv, m->nt);
        return RMK_E_CAPACITY;
    }
    bytes = RMK_MESH2_BYTES(m->nv, m->nt) + RMK_MESH2_IMPORT_SCRATCH_BYTES(m->nv, m->nt) + scratch_bytes;
    k->buffer = malloc(bytes); /* malloc's alignment covers RMK_ARENA_ALIGN */
    xy = malloc(2 * m->nv * sizeof *xy);
    tri = malloc(3 * m->nt * sizeof *tri);
    if (k->buffer == NULL || xy == NULL || tri == NULL) {
        fprintf(err, "rmk: %s: out of memory\n", path);
        free(xy);
        free(tri);
        tool_kmesh_free(k);
        return RMK_E_NOMEM;
    }
    for (i = 0; i < 2 * m->nv; i++) xy[i] = (rmk_real)m->xy[i];
    for (i = 0; i < 3 * m->nt; i++) tri[i] = (rmk_index)m->tri[i];
    st = rmk_arena_init(&k->arena, k->buffer, bytes);
    if (st == RMK_OK) st = rmk_mesh2_init(&k->mesh, &k->arena, m->nv, m->nt);
    if (st == RMK_OK) st = rmk_mesh2_import(&k->mesh, &k->arena, xy, m->nv, tri, m->nt, &k->info);
    free(xy);
    free(tri);
    if (st != RMK_OK) {
        size_t at = k->info.index;
        if (is_vertex_status(st))
            fprintf(err, "rmk: %s: kernel import failed: %s at node %llu\n", path, rmk_status_str(st),
                    at < m->nv && m->vtag ? (unsigned long long)m->vtag[at] : (unsigned long long)at + 1u);
        else
            fprintf(err, "rmk: %s: kernel import failed: %s at element %llu\n", path, rmk_status_str(st),
                    at < m->nt && m->ttag ? (unsigned long long)m->ttag[at] : (unsigned long long)at + 1u);
        tool_kmesh_free(k);
    }
    return st;
}

void tool_kmesh_free(tool_kmesh *k)
{
    free(k->buffer);
    memset(k, 0, sizeof *k);
}
