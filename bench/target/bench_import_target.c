/*
 * bench_import_target.c - instructions per triangle of rmk_mesh2_import,
 * rmk_mesh2_check and rmk_mesh2_stats_compute on a structured grid of
 * n x n cells (2 n^2 triangles, (n+1)^2 vertices), the target-side
 * counterpart of bench/bench_import.c. Everything lives in static arrays
 * sized for the largest grid. One JSON line per grid size.
 */
#include "bench_target.h"
#include "rmk.h"

#define BENCH_IMPORT_NMAX 80u
#define BENCH_IMPORT_VMAX ((BENCH_IMPORT_NMAX + 1u) * (BENCH_IMPORT_NMAX + 1u))
#define BENCH_IMPORT_TMAX (2u * BENCH_IMPORT_NMAX * BENCH_IMPORT_NMAX)
#define BENCH_IMPORT_ARENA \
    (RMK_MESH2_BYTES(BENCH_IMPORT_VMAX, BENCH_IMPORT_TMAX) + \
     RMK_MESH2_IMPORT_SCRATCH_BYTES(BENCH_IMPORT_VMAX, BENCH_IMPORT_TMAX))

static rmk_real bench_import_xy[2u * BENCH_IMPORT_VMAX];
static rmk_index bench_import_tri[3u * BENCH_IMPORT_TMAX];
static uint64_t bench_import_buf[(BENCH_IMPORT_ARENA + 7u) / 8u];

/* A sheared grid (as bench/bench_import.c), so the triangles differ. */
static void bench_import_grid(uint32_t n)
{
    uint32_t i, j, t = 0u;
    for (j = 0u; j <= n; j++) {
        for (i = 0u; i <= n; i++) {
            uint32_t v = j * (n + 1u) + i;
            bench_import_xy[2u * v] =
                (rmk_real)i + RMK_R(0.3) * (rmk_real)j / (rmk_real)n;
            bench_import_xy[2u * v + 1u] = (rmk_real)j;
        }
    }
    for (j = 0u; j < n; j++) {
        for (i = 0u; i < n; i++) {
            rmk_index a = (rmk_index)(j * (n + 1u) + i), b = (rmk_index)(a + 1u);
            rmk_index c = (rmk_index)(a + n + 1u), d = (rmk_index)(c + 1u);
            bench_import_tri[3u * t] = a;
            bench_import_tri[3u * t + 1u] = b;
            bench_import_tri[3u * t + 2u] = d;
            t++;
            bench_import_tri[3u * t] = a;
            bench_import_tri[3u * t + 1u] = d;
            bench_import_tri[3u * t + 2u] = c;
            t++;
        }
    }
}

static void bench_import_one(uint32_t n)
{
    uint32_t nv = (n + 1u) * (n + 1u), nt = 2u * n * n;
    uint32_t t_import, t_check, t_stats;
    size_t mesh_bytes = RMK_MESH2_BYTES(nv, nt);
    size_t bytes = mesh_bytes + RMK_MESH2_IMPORT_SCRATCH_BYTES(nv, nt);
    rmk_arena arena;
    rmk_mesh2 mesh;
    rmk_mesh2_stats st;
    int rc_import, rc_check, rc_stats;

    bench_import_grid(n);
    if (rmk_arena_init(&arena, bench_import_buf, bytes) != RMK_OK ||
        rmk_mesh2_init(&mesh, &arena, nv, nt) != RMK_OK) {
        bench_fail("mesh2_import", "arena or mesh init failed");
        return;
    }
    bench_start();
    rc_import = rmk_mesh2_import(&mesh, &arena, bench_import_xy, nv, bench_import_tri, nt, NULL);
    t_import = bench_stop();
    bench_start();
    rc_check = rmk_mesh2_check(&mesh, NULL);
    t_check = bench_stop();
    bench_start();
    rc_stats = rmk_mesh2_stats_compute(&mesh, &st);
    t_stats = bench_stop();
    if (rc_import != RMK_OK || rc_check != RMK_OK || rc_stats != RMK_OK ||
        st.triangles != nt || st.vertices != nv) {
        bench_fail("mesh2_import", "import, check or stats failed");
        return;
    }

    bench_json_begin("mesh2_import");
    bench_json_u32("grid", n);
    bench_json_u32("vertices", nv);
    bench_json_u32("triangles", nt);
    bench_json_u32("import_instr", t_import);
    bench_json_ratio("import_instr_per_tri", t_import, nt);
    bench_json_u32("check_instr", t_check);
    bench_json_ratio("check_instr_per_tri", t_check, nt);
    bench_json_u32("stats_instr", t_stats);
    bench_json_ratio("stats_instr_per_tri", t_stats, nt);
    bench_json_u32("mesh_bytes", (uint32_t)mesh_bytes);
    bench_json_u32("import_peak_bytes", (uint32_t)rmk_arena_peak(&arena));
    bench_json_end();
}

void bench_import(void)
{
    static const uint32_t sizes[] = { 20u, 40u, BENCH_IMPORT_NMAX };
    unsigned k;
    for (k = 0u; k < sizeof sizes / sizeof sizes[0]; k++) {
        bench_import_one(sizes[k]);
    }
}
