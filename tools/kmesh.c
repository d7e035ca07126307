/* kmesh.c - see kmesh.h. */
#define _DEFAULT_SOURCE /* madvise's MADV_HUGEPAGE (Linux) beside _POSIX_C_SOURCE */
#include "kmesh.h"

#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

/* Arenas from 8 MiB up are aligned to 2 MiB and offered to the kernel as
 * transparent huge pages: the 225 MB arena of the 1.16M-triangle disc
 * otherwise takes ~43,000 first-touch page faults (docs/formats.md). */
#define BIG_ARENA ((size_t)8 << 20)
#define HUGE_PAGE ((size_t)2 << 20)

void *tool_arena_alloc(size_t bytes)
{
    void *p = NULL;
    if (bytes < BIG_ARENA) return malloc(bytes); /* malloc's alignment covers RMK_ARENA_ALIGN */
    bytes = (bytes + HUGE_PAGE - 1) / HUGE_PAGE * HUGE_PAGE;
    if (posix_memalign(&p, HUGE_PAGE, bytes) != 0) return NULL;
#ifdef MADV_HUGEPAGE
    (void)madvise(p, bytes, MADV_HUGEPAGE); /* advice only: without it, small pages */
#endif
    return p;
}

static int is_vertex_status(int st)
{
    return st == RMK_E_NONFINITE || st == RMK_E_RANGE || st == RMK_E_NONMANIFOLD_VERTEX ||
           st == RMK_E_ISOLATED;
}

int tool_kmesh_load(tool_kmesh *k, const meshio_mesh *m, size_t scratch_bytes, const char *path, FILE *err)
{
    return tool_kmesh_load_cap(k, m, m->nv, m->nt, scratch_bytes, path, err);
}

int tool_kmesh_load_cap(tool_kmesh *k, const meshio_mesh *m, size_t max_v, size_t max_t,
                        size_t scratch_bytes, const char *path, FILE *err)
{
    size_t bytes, i;
    rmk_real *xy;
    rmk_index *tri;
    int st;
    memset(k, 0, sizeof *k);
    if (max_v < m->nv) max_v = m->nv;
    if (max_t < m->nt) max_t = m->nt;
    if (max_v > RMK_MESH2_MAX_VERTICES) max_v = RMK_MESH2_MAX_VERTICES;
    if (max_t > RMK_MESH2_MAX_TRIANGLES) max_t = RMK_MESH2_MAX_TRIANGLES;
    if (m->nv > RMK_MESH2_MAX_VERTICES || m->nt > RMK_MESH2_MAX_TRIANGLES) {
        fprintf(err, "rmk: %s: mesh too large for the kernel (%zu vertices, %zu triangles)\n", path, m->nv, m->nt);
        return RMK_E_CAPACITY;
    }
    bytes = RMK_MESH2_BYTES(max_v, max_t) + RMK_MESH2_IMPORT_SCRATCH_BYTES(m->nv, m->nt) + scratch_bytes;
    k->buffer = tool_arena_alloc(bytes);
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
    if (st == RMK_OK) st = rmk_mesh2_init(&k->mesh, &k->arena, max_v, max_t);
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

int tool_kmesh_export(const rmk_mesh2 *mesh, meshio_mesh *out)
{
    size_t v, t, nv = 0, nt = 0;
    uint32_t *map = malloc(((size_t)mesh->nv + 1u) * sizeof *map);
    meshio_field *h;
    meshio_init(out);
    if (map == NULL) return -1;
    for (v = 0; v < mesh->nv; v++) map[v] = rmk_mesh2_vertex_live(mesh, (rmk_index)v) ? (uint32_t)nv++ : UINT32_MAX;
    for (t = 0; t < mesh->nt; t++) nt += rmk_mesh2_triangle_live(mesh, (rmk_index)t) ? 1u : 0u;
    out->nv = nv;
    out->nt = nt;
    out->xy = malloc((2 * nv + 1) * sizeof *out->xy);
    out->tri = malloc((3 * nt + 1) * sizeof *out->tri);
    if (out->xy == NULL || out->tri == NULL) { free(map); meshio_free(out); return -1; }
    for (v = 0; v < mesh->nv; v++)
        if (map[v] != UINT32_MAX) {
            out->xy[2 * map[v]] = (double)mesh->xy[2 * v];
            out->xy[2 * map[v] + 1] = (double)mesh->xy[2 * v + 1];
        }
    nt = 0;
    for (t = 0; t < mesh->nt; t++) {
        int c;
        if (!rmk_mesh2_triangle_live(mesh, (rmk_index)t)) continue;
        for (c = 0; c < 3; c++) out->tri[3 * nt + (size_t)c] = map[mesh->tri[3 * t + (size_t)c]];
        nt++;
    }
    h = meshio_add_field(out, "h", 1, NULL);
    if (h == NULL) { free(map); meshio_free(out); return -1; }
    for (v = 0; v < mesh->nv; v++)
        if (map[v] != UINT32_MAX) h->values[map[v]] = (double)mesh->h[v];
    free(map);
    return 0;
}

int tool_kmesh_write(const rmk_mesh2 *mesh, const char *path, FILE *err)
{
    meshio_mesh o;
    meshio_error e;
    int rc;
    if (tool_kmesh_export(mesh, &o) != 0) {
        fprintf(err, "rmk: out of memory\n");
        return -1;
    }
    rc = meshio_write(path, &o, &e);
    if (rc != 0) fprintf(err, "rmk: %s\n", e.msg);
    meshio_free(&o);
    return rc != 0 ? -1 : 0;
}
