/*
 * fixtures.h - meshes and helpers shared by the portable tests.
 */
#ifndef RMK_TEST_FIXTURES_H
#define RMK_TEST_FIXTURES_H

#include "rmk_test.h"
#include "rmk.h"

/* One static arena for the tests (the targets have 4 MiB of RAM). */
#define FX_ARENA_BYTES (512u * 1024u)
extern unsigned char *fx_arena_buffer(void);

/* Largest fixture. */
#define FX_MAX_V 1200u
#define FX_MAX_T 2400u

typedef struct fx_arrays {
    size_t nv;
    size_t nt;
    rmk_real xy[2u * FX_MAX_V];
    rmk_index tri[3u * FX_MAX_T];
} fx_arrays;

/* A structured (nx+1) x (ny+1) grid on [0,nx] x [0,ny] split into 2 nx ny
 * counter-clockwise triangles, diagonals alternating. (nx+1)(ny+1) <= FX_MAX_V. */
void fx_grid(fx_arrays *a, unsigned nx, unsigned ny);
/* Moves interior vertices by up to `amount` in x and y; below 0.15 no
 * triangle can turn over (the smallest height is 1/sqrt 2). */
void fx_jitter(fx_arrays *a, unsigned nx, unsigned ny, rmk_rng *rng, double amount);
/* Renumbers vertices and shuffles triangles and their corner order. */
void fx_shuffle(fx_arrays *a, rmk_rng *rng);

/* A checksum (FNV-1a) over every array of the mesh and its counts, to show
 * a failed call changed nothing. */
uint32_t fx_mesh_hash(const rmk_mesh2 *m);

/* Arena on the shared buffer, mesh of the given capacity, import of `a`.
 * Returns the import status. */
int fx_mesh_from(rmk_arena *arena, rmk_mesh2 *m, const fx_arrays *a, size_t max_v, size_t max_t);

/* Shared scratch for tests, so no test needs a big stack frame. */
extern fx_arrays fx_a;
extern fx_arrays fx_b;

#endif
