/*
 * rmk_mesh2_import.c - a mesh from plain arrays, validated before written.
 *
 * Steps (each a loop over the input, so the whole is O(nv + nt)):
 *   1. coordinates finite and in range;
 *   2. triangles: indices in range, distinct, non-zero area; clockwise ones
 *      are reoriented in a scratch copy;
 *   3. the 3 nt half-edges sorted by their undirected key (lo, hi) with two
 *      stable counting sorts (by hi, then by lo), O(nt + nv);
 *   4. runs of equal keys pair the half-edges: 1 = boundary, 2 = neighbours
 *      (must run opposite ways, else the triangles fold over each other),
 *      3 or more = non-manifold edge;
 *   5. per vertex: a half-edge leaving it (the boundary one if any), at most
 *      one boundary half-edge leaving it, and one fan covering all its
 *      triangles;
 *   6. only then the mesh arrays are written.
 * All scratch comes from the arena and goes back to it before returning.
 */
#include "rmk_mesh2.h"
#include "rmk_math.h"
#include "rmk_predicates.h"
#include "rmk_slots.h"

/* Scratch vertex bits. */
#define SV_USED 0x01u
#define SV_BOUNDARY 0x02u

typedef struct import_scratch {
    rmk_index *tri;   /* [3 nt] oriented corners */
    rmk_index *adj;   /* [3 nt] */
    rmk_index *vtri;  /* [nv] */
    uint8_t *vbits;   /* [nv] SV_* */
    uint32_t *perm_a; /* [3 nt] */
    uint32_t *perm_b; /* [3 nt] */
    uint32_t *count;  /* [nv + 1] buckets, later vertex degrees */
} import_scratch;

static int take_scratch(import_scratch *s, rmk_arena *arena, size_t nv, size_t nt)
{
    if (rmk_arena_left(arena) < RMK_MESH2_IMPORT_SCRATCH_BYTES(nv, nt)) {
        arena->failures += (arena->failures != UINT32_MAX) ? 1u : 0u;
        return RMK_E_NOMEM;
    }
    s->tri = (rmk_index *)rmk_arena_alloc(arena, 3u * nt * sizeof(rmk_index), RMK_ARENA_ALIGN);
    s->adj = (rmk_index *)rmk_arena_alloc(arena, 3u * nt * sizeof(rmk_index), RMK_ARENA_ALIGN);
    s->vtri = (rmk_index *)rmk_arena_alloc(arena, nv * sizeof(rmk_index), RMK_ARENA_ALIGN);
    s->vbits = (uint8_t *)rmk_arena_alloc(arena, nv, RMK_ARENA_ALIGN);
    s->perm_a = (uint32_t *)rmk_arena_alloc(arena, 3u * nt * sizeof(uint32_t), RMK_ARENA_ALIGN);
    s->perm_b = (uint32_t *)rmk_arena_alloc(arena, 3u * nt * sizeof(uint32_t), RMK_ARENA_ALIGN);
    s->count = (uint32_t *)rmk_arena_alloc(arena, (nv + 1u) * sizeof(uint32_t), RMK_ARENA_ALIGN);
    if (s->tri == NULL || s->adj == NULL || s->vtri == NULL || s->vbits == NULL ||
        s->perm_a == NULL || s->perm_b == NULL || s->count == NULL) {
        return RMK_E_NOMEM; /* not reached: the room was checked above */
    }
    return RMK_OK;
}

static rmk_index key_lo(const rmk_index *tri, uint32_t e)
{
    rmk_index a = tri[e];
    rmk_index b = tri[rmk_edge_next((rmk_index)e)];
    return a < b ? a : b;
}

static rmk_index key_hi(const rmk_index *tri, uint32_t e)
{
    rmk_index a = tri[e];
    rmk_index b = tri[rmk_edge_next((rmk_index)e)];
    return a < b ? b : a;
}

/* Stable counting sort of `in` (n half-edges) by key (hi when by_hi, else
 * lo) into `out`. count has nv + 1 entries. O(n + nv). */
static void counting_sort(const rmk_index *tri, const uint32_t *in, uint32_t *out, size_t n,
                          uint32_t *count, size_t nv, int by_hi)
{
    size_t i;
    uint32_t sum = 0u;
    for (i = 0u; i <= nv; i++) { /* bound: nv + 1 iterations */
        count[i] = 0u;
    }
    for (i = 0u; i < n; i++) { /* bound: n half-edges */
        rmk_index k = by_hi ? key_hi(tri, in[i]) : key_lo(tri, in[i]);
        count[k]++;
    }
    for (i = 0u; i <= nv; i++) { /* bound: nv + 1; exclusive prefix sums */
        uint32_t c = count[i];
        count[i] = sum;
        sum += c;
    }
    for (i = 0u; i < n; i++) { /* bound: n half-edges */
        rmk_index k = by_hi ? key_hi(tri, in[i]) : key_lo(tri, in[i]);
        out[count[k]++] = in[i];
    }
}

static int fail(rmk_arena *arena, size_t mark, rmk_mesh2_import_info *info, int status, size_t where)
{
    (void)rmk_arena_rollback(arena, mark);
    if (info != NULL) {
        info->index = where;
    }
    return status;
}

int rmk_mesh2_import(rmk_mesh2 *mesh, rmk_arena *arena, const rmk_real *xy, size_t nv,
                     const rmk_index *tri, size_t nt, rmk_mesh2_import_info *info)
{
    import_scratch s;
    size_t mark;
    size_t i;
    size_t ne = 3u * nt;
    size_t reoriented = 0u;
    size_t boundary_edges = 0u;
    int st;

    if (info != NULL) {
        info->reoriented = 0u;
        info->boundary_edges = 0u;
        info->index = 0u;
    }
    if (mesh == NULL || arena == NULL || xy == NULL || tri == NULL || nv == 0u || nt == 0u) {
        return RMK_E_ARG;
    }
    if (nv > (size_t)mesh->max_vertices || nt > (size_t)mesh->max_triangles) {
        return RMK_E_CAPACITY;
    }
    mark = rmk_arena_mark(arena);
    st = take_scratch(&s, arena, nv, nt);
    if (st != RMK_OK) {
        return fail(arena, mark, info, st, 0u);
    }

    /* 1. Coordinates. */
    for (i = 0u; i < nv; i++) { /* bound: nv vertices */
        rmk_real x = xy[2u * i];
        rmk_real y = xy[2u * i + 1u];
        if (!rmk_isfinite(x) || !rmk_isfinite(y)) {
            return fail(arena, mark, info, RMK_E_NONFINITE, i);
        }
        if (rmk_abs(x) > RMK_MESH2_COORD_MAX || rmk_abs(y) > RMK_MESH2_COORD_MAX) {
            return fail(arena, mark, info, RMK_E_RANGE, i);
        }
        s.vbits[i] = 0u;
    }

    /* 2. Triangles, oriented counter-clockwise into the scratch copy. */
    for (i = 0u; i < nt; i++) { /* bound: nt triangles */
        rmk_index a = tri[3u * i];
        rmk_index b = tri[3u * i + 1u];
        rmk_index c = tri[3u * i + 2u];
        int turn;
        if ((size_t)a >= nv || (size_t)b >= nv || (size_t)c >= nv) {
            return fail(arena, mark, info, RMK_E_INDEX, i);
        }
        if (a == b || b == c || c == a) {
            return fail(arena, mark, info, RMK_E_REPEATED, i);
        }
        turn = rmk_orient2d(&xy[2u * (size_t)a], &xy[2u * (size_t)b], &xy[2u * (size_t)c]);
        if (turn == 0) { /* exactly collinear */
            return fail(arena, mark, info, RMK_E_DEGENERATE, i);
        }
        if (turn < 0) {
            rmk_index t = b;
            b = c;
            c = t;
            reoriented++;
        }
        s.tri[3u * i] = a;
        s.tri[3u * i + 1u] = b;
        s.tri[3u * i + 2u] = c;
        s.vbits[a] |= SV_USED;
        s.vbits[b] |= SV_USED;
        s.vbits[c] |= SV_USED;
    }
    for (i = 0u; i < nv; i++) { /* bound: nv vertices */
        if ((s.vbits[i] & SV_USED) == 0u) {
            return fail(arena, mark, info, RMK_E_ISOLATED, i);
        }
    }

    /* 3. Sort the half-edges by (lo, hi): by hi first, then stably by lo. */
    for (i = 0u; i < ne; i++) { /* bound: ne = 3 nt half-edges */
        s.perm_b[i] = (uint32_t)i;
    }
    counting_sort(s.tri, s.perm_b, s.perm_a, ne, s.count, nv, 1);
    counting_sort(s.tri, s.perm_a, s.perm_b, ne, s.count, nv, 0);

    /* 4. Pair equal keys. Each half-edge is looked at once or twice. */
    i = 0u;
    while (i < ne) { /* bound: ne half-edges, i grows by run >= 1 */
        uint32_t e1 = s.perm_b[i];
        rmk_index lo = key_lo(s.tri, e1);
        rmk_index hi = key_hi(s.tri, e1);
        size_t run = 1u;
        /* bound: 2 steps (a third equal key fails) */
        while (i + run < ne && key_lo(s.tri, s.perm_b[i + run]) == lo &&
               key_hi(s.tri, s.perm_b[i + run]) == hi) {
            run++;
            if (run > 2u) {
                return fail(arena, mark, info, RMK_E_NONMANIFOLD, s.perm_b[i + run - 1u] / 3u);
            }
        }
        if (run == 1u) {
            s.adj[e1] = RMK_NONE;
            boundary_edges++;
        } else {
            uint32_t e2 = s.perm_b[i + 1u];
            if (s.tri[e1] == s.tri[e2]) { /* same direction: the triangles overlap */
                return fail(arena, mark, info, RMK_E_FOLDED, (e1 > e2 ? e1 : e2) / 3u);
            }
            s.adj[e1] = (rmk_index)e2;
            s.adj[e2] = (rmk_index)e1;
        }
        i += run;
    }

    /* 5. Vertex links and degrees; count[] is reused for the degrees. */
    for (i = 0u; i < nv; i++) { /* bound: nv vertices */
        s.count[i] = 0u;
        s.vtri[i] = RMK_NONE;
    }
    for (i = 0u; i < ne; i++) { /* bound: ne half-edges */
        rmk_index v = s.tri[i];
        s.count[v]++;
        if (s.adj[i] == RMK_NONE) {
            if ((s.vbits[v] & SV_BOUNDARY) != 0u) { /* two boundary edges leave v: a pinch */
                return fail(arena, mark, info, RMK_E_NONMANIFOLD_VERTEX, v);
            }
            s.vbits[v] |= SV_BOUNDARY;
            s.vtri[v] = (rmk_index)i;
        } else if (s.vtri[v] == RMK_NONE) {
            s.vtri[v] = (rmk_index)i;
        } else {
            /* an interior half-edge and v already has one: keep it */
        }
    }
    /* A fan walk per vertex: e -> adj[prev(e)] turns counter-clockwise. It
     * must meet all count[v] half-edges leaving v; at most count[v] + 1 steps. */
    for (i = 0u; i < nv; i++) { /* bound: nv vertices */
        rmk_index start;
        rmk_index e;
        uint32_t steps = 0u;
        unsigned wraps;
        if ((s.vbits[i] & SV_BOUNDARY) != 0u && s.vtri[i] != RMK_NONE &&
            s.adj[s.vtri[i]] != RMK_NONE) {
            return fail(arena, mark, info, RMK_E_NONMANIFOLD_VERTEX, i);
        }
        start = s.vtri[i];
        e = start;
        wraps = 0u;
        do { /* bound: count[i] + 1 steps */
            wraps += rmk_slots_corner_east(&xy[2u * i], &xy[2u * (size_t)s.tri[rmk_edge_next(e)]],
                                           &xy[2u * (size_t)s.tri[rmk_edge_prev(e)]]);
            steps++;
            e = s.adj[rmk_edge_prev(e)];
        } while (e != RMK_NONE && e != start && steps <= s.count[i]);
        if (steps != s.count[i] || (e == RMK_NONE) != ((s.vbits[i] & SV_BOUNDARY) != 0u)) {
            return fail(arena, mark, info, RMK_E_NONMANIFOLD_VERTEX, i);
        }
        if (wraps > 1u || (e != RMK_NONE && wraps != 1u)) {
            /* The triangles wind around this vertex twice: folded over. */
            return fail(arena, mark, info, RMK_E_FOLDED_VERTEX, i);
        }
    }

    /* 6. Everything is valid: write the mesh. */
    for (i = 0u; i < nv; i++) { /* bound: nv vertices */
        mesh->xy[2u * i] = xy[2u * i];
        mesh->xy[2u * i + 1u] = xy[2u * i + 1u];
        mesh->h[i] = RMK_R(0.0);
        mesh->vtri[i] = s.vtri[i];
        mesh->vflag[i] = (uint8_t)(((s.vbits[i] & SV_BOUNDARY) != 0u) ? RMK_VF_BOUNDARY : 0u);
    }
    for (i = 0u; i < ne; i++) { /* bound: ne half-edges */
        mesh->tri[i] = s.tri[i];
        mesh->adj[i] = s.adj[i];
    }
    mesh->nv = (rmk_index)nv;
    mesh->nt = (rmk_index)nt;
    mesh->free_vertex = RMK_NONE;
    mesh->free_triangle = RMK_NONE;
    (void)rmk_arena_rollback(arena, mark);
    if (info != NULL) {
        info->reoriented = reoriented;
        info->boundary_edges = boundary_edges;
    }
    return RMK_OK;
}
