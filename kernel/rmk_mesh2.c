/*
 * rmk_mesh2.c - mesh storage: taking the arrays from the arena.
 */
#include "rmk_mesh2.h"

int rmk_mesh2_init(rmk_mesh2 *mesh, rmk_arena *arena, size_t max_vertices, size_t max_triangles)
{
    size_t mark;
    rmk_mesh2 m;
    if (mesh == NULL || arena == NULL) {
        return RMK_E_ARG;
    }
    if (max_vertices == 0u || max_triangles == 0u || max_vertices > RMK_MESH2_MAX_VERTICES ||
        max_triangles > RMK_MESH2_MAX_TRIANGLES) {
        return RMK_E_CAPACITY;
    }
    if (rmk_arena_left(arena) < RMK_MESH2_BYTES(max_vertices, max_triangles)) {
        arena->failures += (arena->failures != UINT32_MAX) ? 1u : 0u;
        return RMK_E_NOMEM;
    }
    mark = rmk_arena_mark(arena);
    /* Every array is a multiple of RMK_ARENA_ALIGN, so no padding arises and
     * the total is exactly RMK_MESH2_BYTES (the check above guarantees room). */
    m.xy = (rmk_real *)rmk_arena_alloc(arena, 2u * max_vertices * sizeof(rmk_real), RMK_ARENA_ALIGN);
    m.h = (rmk_real *)rmk_arena_alloc(arena, max_vertices * sizeof(rmk_real), RMK_ARENA_ALIGN);
    m.vtri = (rmk_index *)rmk_arena_alloc(arena, max_vertices * sizeof(rmk_index), RMK_ARENA_ALIGN);
    m.vflag = (uint8_t *)rmk_arena_alloc(arena, max_vertices, RMK_ARENA_ALIGN);
    m.tri = (rmk_index *)rmk_arena_alloc(arena, 3u * max_triangles * sizeof(rmk_index), RMK_ARENA_ALIGN);
    m.adj = (rmk_index *)rmk_arena_alloc(arena, 3u * max_triangles * sizeof(rmk_index), RMK_ARENA_ALIGN);
    if (m.xy == NULL || m.h == NULL || m.vtri == NULL || m.vflag == NULL || m.tri == NULL ||
        m.adj == NULL) {
        (void)rmk_arena_rollback(arena, mark); /* cannot happen after the check; kept for safety */
        return RMK_E_NOMEM;
    }
    m.max_vertices = (rmk_index)max_vertices;
    m.max_triangles = (rmk_index)max_triangles;
    m.nv = 0u;
    m.nt = 0u;
    m.free_vertex = RMK_NONE;
    m.free_triangle = RMK_NONE;
    *mesh = m;
    return RMK_OK;
}
