/* consumer.c - links rmk as a library user would; prints one test line. */
#include <stdio.h>
#include "rmk.h"

int main(void)
{
    static uint64_t buffer[4096];
    static const rmk_real xy[8] = { 0, 0, 1, 0, 1, 1, 0, 1 };
    static const rmk_index tri[6] = { 0, 1, 2, 0, 2, 3 };
    rmk_arena arena;
    rmk_mesh2 mesh;
    rmk_mesh2_stats st;
    int ok = rmk_arena_init(&arena, buffer, sizeof buffer) == RMK_OK &&
             rmk_mesh2_init(&mesh, &arena, 4u, 2u) == RMK_OK &&
             rmk_mesh2_import(&mesh, &arena, xy, 4u, tri, 2u, NULL) == RMK_OK &&
             rmk_mesh2_check(&mesh, NULL) == RMK_OK &&
             rmk_mesh2_stats_compute(&mesh, &st) == RMK_OK && st.triangles == 2u &&
             st.boundary_edges == 4u && sizeof(rmk_real) == sizeof(float) &&
             sizeof(rmk_index) == 2u;
    printf("%d passed, %d failed\n", ok ? 1 : 0, ok ? 0 : 1);
    return ok ? 0 : 1;
}
