/* fixtures.c - see fixtures.h. */
#include "fixtures.h"

static uint64_t arena_storage[FX_ARENA_BYTES / sizeof(uint64_t)];
fx_arrays fx_a;
fx_arrays fx_b;

unsigned char *fx_arena_buffer(void) { return (unsigned char *)arena_storage; }

void fx_grid(fx_arrays *a, unsigned nx, unsigned ny)
{
    unsigned i;
    unsigned j;
    size_t t = 0u;
    a->nv = (size_t)(nx + 1u) * (ny + 1u);
    for (j = 0u; j <= ny; j++) {
        for (i = 0u; i <= nx; i++) {
            size_t v = (size_t)j * (nx + 1u) + i;
            a->xy[2u * v] = (rmk_real)i;
            a->xy[2u * v + 1u] = (rmk_real)j;
        }
    }
    for (j = 0u; j < ny; j++) {
        for (i = 0u; i < nx; i++) {
            rmk_index v00 = (rmk_index)(j * (nx + 1u) + i);
            rmk_index v10 = (rmk_index)(v00 + 1u);
            rmk_index v01 = (rmk_index)(v00 + nx + 1u);
            rmk_index v11 = (rmk_index)(v01 + 1u);
            if (((i + j) & 1u) == 0u) {
                a->tri[3u * t] = v00; a->tri[3u * t + 1u] = v10; a->tri[3u * t + 2u] = v11; t++;
                a->tri[3u * t] = v00; a->tri[3u * t + 1u] = v11; a->tri[3u * t + 2u] = v01; t++;
            } else {
                a->tri[3u * t] = v00; a->tri[3u * t + 1u] = v10; a->tri[3u * t + 2u] = v01; t++;
                a->tri[3u * t] = v10; a->tri[3u * t + 1u] = v11; a->tri[3u * t + 2u] = v01; t++;
            }
        }
    }
    a->nt = t;
}

void fx_jitter(fx_arrays *a, unsigned nx, unsigned ny, rmk_rng *rng, double amount)
{
    unsigned i;
    unsigned j;
    for (j = 1u; j < ny; j++) {
        for (i = 1u; i < nx; i++) {
            size_t v = (size_t)j * (nx + 1u) + i;
            a->xy[2u * v] += (rmk_real)((rmk_rng_unit(rng) * 2.0 - 1.0) * amount);
            a->xy[2u * v + 1u] += (rmk_real)((rmk_rng_unit(rng) * 2.0 - 1.0) * amount);
        }
    }
}

void fx_shuffle(fx_arrays *a, rmk_rng *rng)
{
    static rmk_index perm[FX_MAX_V];
    static rmk_real xy[2u * FX_MAX_V];
    size_t i;
    for (i = 0u; i < a->nv; i++) {
        perm[i] = (rmk_index)i;
    }
    for (i = a->nv; i > 1u; i--) { /* Fisher-Yates */
        size_t k = rmk_rng_below(rng, (uint32_t)i);
        rmk_index tmp = perm[i - 1u];
        perm[i - 1u] = perm[k];
        perm[k] = tmp;
    }
    for (i = 0u; i < a->nv; i++) { /* old vertex i becomes perm[i] */
        xy[2u * (size_t)perm[i]] = a->xy[2u * i];
        xy[2u * (size_t)perm[i] + 1u] = a->xy[2u * i + 1u];
    }
    for (i = 0u; i < 2u * a->nv; i++) {
        a->xy[i] = xy[i];
    }
    for (i = 0u; i < 3u * a->nt; i++) {
        a->tri[i] = perm[a->tri[i]];
    }
    for (i = a->nt; i > 1u; i--) {
        size_t k = rmk_rng_below(rng, (uint32_t)i);
        unsigned c;
        for (c = 0u; c < 3u; c++) {
            rmk_index tmp = a->tri[3u * (i - 1u) + c];
            a->tri[3u * (i - 1u) + c] = a->tri[3u * k + c];
            a->tri[3u * k + c] = tmp;
        }
    }
    for (i = 0u; i < a->nt; i++) { /* rotate corners, keeps orientation */
        unsigned r = rmk_rng_below(rng, 3u);
        while (r-- > 0u) {
            rmk_index tmp = a->tri[3u * i];
            a->tri[3u * i] = a->tri[3u * i + 1u];
            a->tri[3u * i + 1u] = a->tri[3u * i + 2u];
            a->tri[3u * i + 2u] = tmp;
        }
    }
}

static uint32_t fnv(uint32_t h, const void *p, size_t n)
{
    const unsigned char *b = (const unsigned char *)p;
    size_t i;
    for (i = 0u; i < n; i++) {
        h ^= b[i];
        h *= 16777619u;
    }
    return h;
}

uint32_t fx_mesh_hash(const rmk_mesh2 *m)
{
    uint32_t h = 2166136261u;
    h = fnv(h, &m->nv, sizeof m->nv);
    h = fnv(h, &m->nt, sizeof m->nt);
    h = fnv(h, &m->free_vertex, sizeof m->free_vertex);
    h = fnv(h, &m->free_triangle, sizeof m->free_triangle);
    h = fnv(h, m->xy, 2u * (size_t)m->max_vertices * sizeof(rmk_real));
    h = fnv(h, m->h, (size_t)m->max_vertices * sizeof(rmk_real));
    h = fnv(h, m->vtri, (size_t)m->max_vertices * sizeof(rmk_index));
    h = fnv(h, m->vflag, (size_t)m->max_vertices);
    h = fnv(h, m->tri, 3u * (size_t)m->max_triangles * sizeof(rmk_index));
    h = fnv(h, m->adj, 3u * (size_t)m->max_triangles * sizeof(rmk_index));
    return h;
}

int fx_mesh_from(rmk_arena *arena, rmk_mesh2 *m, const fx_arrays *a, size_t max_v, size_t max_t)
{
    int st = rmk_arena_init(arena, fx_arena_buffer(), FX_ARENA_BYTES);
    if (st != RMK_OK) {
        return st;
    }
    st = rmk_mesh2_init(m, arena, max_v, max_t);
    if (st != RMK_OK) {
        return st;
    }
    return rmk_mesh2_import(m, arena, a->xy, a->nv, a->tri, a->nt, NULL);
}
