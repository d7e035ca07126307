/*
 * rmk_bgmesh.c - the size field of an old mesh; see rmk_bgmesh.h and
 * docs/bgmesh.md.
 *
 * Vocabulary as in rmk_mesh2.h: half-edge e = 3t + i runs from tri[e] to
 * tri[next(e)], the triangle is on its left, adj[e] is the half-edge of
 * the neighbour across it (running the other way) or RMK_NONE.
 *
 * The walk keeps two corners of the edge it is about to cross: r on the
 * right of (or on) the line from the start point g to p, l strictly on its
 * left; crossing that edge, the third corner s of the next triangle takes
 * the place of l (s left of the line) or of r (otherwise). Every test is
 * rmk_orient2d, exact, so the walk never loses its way by rounding.
 */
#include "rmk_bgmesh.h"
#include "rmk_math.h"
#include "rmk_predicates.h"

#define R0 RMK_R(0.0)
#define R1 RMK_R(1.0)

static const rmk_real *bg_pt(const rmk_bgmesh *bg, rmk_index v)
{
    return &bg->xy[2u * (size_t)v];
}

static bool bg_live(const rmk_bgmesh *bg, size_t t)
{
    return bg->tri[3u * t] != RMK_NONE;
}

/* The rounded centroid of triangle t (the start of a walk from t). */
static void bg_centroid(const rmk_bgmesh *bg, size_t t, rmk_real g[2])
{
    const rmk_real *a = bg_pt(bg, bg->tri[3u * t]);
    const rmk_real *b = bg_pt(bg, bg->tri[3u * t + 1u]);
    const rmk_real *c = bg_pt(bg, bg->tri[3u * t + 2u]);
    g[0] = ((a[0] + b[0]) + c[0]) / RMK_R(3.0);
    g[1] = ((a[1] + b[1]) + c[1]) / RMK_R(3.0);
}

/* The exact side of p against each edge of triangle t: o[i] for the edge
 * opposite corner i (> 0: p on the triangle's side of it). */
static void bg_sides(const rmk_bgmesh *bg, size_t t, const rmk_real p[2], int o[3])
{
    const rmk_real *a = bg_pt(bg, bg->tri[3u * t]);
    const rmk_real *b = bg_pt(bg, bg->tri[3u * t + 1u]);
    const rmk_real *c = bg_pt(bg, bg->tri[3u * t + 2u]);
    o[0] = rmk_orient2d(b, c, p);
    o[1] = rmk_orient2d(c, a, p);
    o[2] = rmk_orient2d(a, b, p);
}

static bool bg_all_nonneg(const int o[3])
{
    return o[0] >= 0 && o[1] >= 0 && o[2] >= 0;
}

/* A walk may start from live triangle t: its rounded centroid lies
 * strictly inside it (exact). */
static bool bg_seedable(const rmk_bgmesh *bg, size_t t)
{
    rmk_real g[2];
    int o[3];
    if (!bg_live(bg, t)) {
        return false;
    }
    bg_centroid(bg, t, g);
    bg_sides(bg, t, g, o);
    return o[0] > 0 && o[1] > 0 && o[2] > 0;
}

/* The size at p on the old edge (u, v), p projected onto it: the
 * parameter s from the lower-numbered end, clamped to [0, 1], and
 * (1 - s) h_a + s h_b (h_a exactly at s = 0, h_b exactly at s = 1). The
 * same bits from both triangles of the edge. */
static rmk_real bg_edge_value(const rmk_bgmesh *bg, rmk_index u, rmk_index v, const rmk_real p[2])
{
    rmk_index a = u < v ? u : v;
    rmk_index b = u < v ? v : u;
    const rmk_real *pa = bg_pt(bg, a);
    const rmk_real *pb = bg_pt(bg, b);
    rmk_real dx = pb[0] - pa[0];
    rmk_real dy = pb[1] - pa[1];
    rmk_real dd = dx * dx + dy * dy;
    rmk_real s = R0;
    if (dd > R0) {
        s = ((p[0] - pa[0]) * dx + (p[1] - pa[1]) * dy) / dd;
    }
    if (!(s > R0)) {
        s = R0; /* also NaN */
    } else if (s > R1) {
        s = R1;
    } else {
        /* s in (0, 1] as computed */
    }
    return (R1 - s) * bg->h[a] + s * bg->h[b];
}

/* The size at p in triangle t, whose closed region contains p; o are the
 * exact sides of bg_sides (all >= 0). */
static rmk_real bg_triangle_value(const rmk_bgmesh *bg, size_t t, const rmk_real p[2],
                                  const int o[3], rmk_bgmesh_how *how)
{
    const rmk_index *v = &bg->tri[3u * t];
    unsigned zeros = 0u;
    unsigned zi = 0u;
    unsigned nzi = 0u;
    unsigned i;
    rmk_real value;
    for (i = 0u; i < 3u; i++) { /* bound: 3 edges */
        if (o[i] == 0) {
            zeros++;
            zi = i;
        } else {
            nzi = i;
        }
    }
    if (zeros >= 2u) {
        /* On the lines of the two edges at corner nzi: p is that corner. */
        *how = RMK_BGMESH_VERTEX;
        value = bg->h[v[nzi]];
    } else if (zeros == 1u) {
        *how = RMK_BGMESH_EDGE;
        value = bg_edge_value(bg, v[(zi + 1u) % 3u], v[(zi + 2u) % 3u], p);
    } else {
        const rmk_real *a = bg_pt(bg, v[0]);
        const rmk_real *b = bg_pt(bg, v[1]);
        const rmk_real *c = bg_pt(bg, v[2]);
        rmk_real ax = a[0] - p[0];
        rmk_real ay = a[1] - p[1];
        rmk_real bx = b[0] - p[0];
        rmk_real by = b[1] - p[1];
        rmk_real cx = c[0] - p[0];
        rmk_real cy = c[1] - p[1];
        rmk_real ha = bg->h[v[0]];
        rmk_real hb = bg->h[v[1]];
        rmk_real hc = bg->h[v[2]];
        rmk_real w0 = rmk_max(R0, bx * cy - by * cx);
        rmk_real w1 = rmk_max(R0, cx * ay - cy * ax);
        rmk_real w2 = rmk_max(R0, ax * by - ay * bx);
        rmk_real sum = (w0 + w1) + w2;
        rmk_real lo = rmk_min(rmk_min(ha, hb), hc);
        rmk_real hi = rmk_max(rmk_max(ha, hb), hc);
        *how = RMK_BGMESH_INTERIOR;
        value = ha;
        if (sum > R0) {
            value = ((w0 * ha + w1 * hb) + w2 * hc) / sum;
        }
        /* A convex combination: keep it one, whatever the rounding did. */
        value = rmk_min(rmk_max(value, lo), hi);
    }
    return value;
}

/* Straight walk from the rounded centroid g of triangle t0 (bg_seedable)
 * to p. Returns the triangle whose closed region contains p, or RMK_NONE
 * with *blocked = the boundary half-edge through which the segment g -> p
 * leaves the old mesh (RMK_NONE if the step bound ran out, which an intact
 * mesh does not reach: the line meets every triangle at most once).
 * *steps counts the triangles entered. */
static rmk_index bg_walk(const rmk_bgmesh *bg, size_t t0, const rmk_real p[2], rmk_index *blocked,
                         uint32_t *steps)
{
    rmk_real g[2];
    int o[3];
    size_t i;
    size_t k;
    rmk_index e = RMK_NONE;
    rmk_index r;
    rmk_index l;
    *blocked = RMK_NONE;
    bg_sides(bg, t0, p, o);
    if (bg_all_nonneg(o)) {
        return (rmk_index)t0;
    }
    bg_centroid(bg, t0, g);
    for (i = 0u; i < 3u; i++) { /* bound: 3 corners */
        o[i] = rmk_orient2d(g, p, bg_pt(bg, bg->tri[3u * t0 + i]));
    }
    /* g is strictly inside and p != g (p is outside t0), so exactly one
     * edge has its start right of (or on) the line and its end left: the
     * one the segment leaves t0 through. */
    for (i = 0u; i < 3u; i++) { /* bound: 3 edges */
        if (o[i] <= 0 && o[(i + 1u) % 3u] > 0) {
            e = (rmk_index)(3u * t0 + i);
        }
    }
    if (e == RMK_NONE) {
        return RMK_NONE;
    }
    r = bg->tri[e];
    l = bg->tri[rmk_edge_next(e)];
    /* Here p lies strictly beyond edge e = (r, l) of the current triangle. */
    for (k = 0u; k < bg->nt; k++) { /* bound: nt steps, a new triangle each */
        rmk_index n = bg->adj[e];
        rmk_index s;
        if (n == RMK_NONE) {
            *blocked = e;
            return RMK_NONE;
        }
        (*steps)++;
        s = bg->tri[rmk_edge_prev(n)];
        if (rmk_orient2d(g, p, bg_pt(bg, s)) > 0) {
            e = rmk_edge_next(n); /* r -> s */
            l = s;
        } else {
            e = rmk_edge_prev(n); /* s -> l */
            r = s;
        }
        if (rmk_orient2d(bg_pt(bg, r), bg_pt(bg, l), p) >= 0) {
            return rmk_edge_tri(n);
        }
    }
    return RMK_NONE;
}

/* The clamp of p onto the old boundary edge nearest to it (bh from
 * rmk_bsdf_query). A p exactly on that edge (reached this way when the
 * walk was blocked before it) is reported as on it: the value is the
 * same either way. */
static void bg_clamp(const rmk_bgmesh *bg, const rmk_real p[2], const rmk_bsdf_hit *bh,
                     rmk_bgmesh_hit *r)
{
    rmk_index e = bg->bnd[bh->segment];
    rmk_index u = bg->tri[e];
    rmk_index v = bg->tri[rmk_edge_next(e)];
    const rmk_real *a = bg_pt(bg, u);
    const rmk_real *b = bg_pt(bg, v);
    r->h = bg_edge_value(bg, u, v, p);
    r->how = RMK_BGMESH_OUTSIDE;
    r->triangle = rmk_edge_tri(e);
    if (rmk_orient2d(a, b, p) == 0 && p[0] >= rmk_min(a[0], b[0]) &&
        p[0] <= rmk_max(a[0], b[0]) && p[1] >= rmk_min(a[1], b[1]) &&
        p[1] <= rmk_max(a[1], b[1])) {
        bool at_a = p[0] == a[0] && p[1] == a[1];
        bool at_b = p[0] == b[0] && p[1] == b[1];
        r->how = (at_a || at_b) ? RMK_BGMESH_VERTEX : RMK_BGMESH_EDGE;
    }
}

static size_t bg_cell(const rmk_bgmesh *bg, const rmk_real p[2])
{
    uint32_t i = (uint32_t)rmk_cell_index(p[0], bg->x0, bg->sx, bg->nx);
    uint32_t j = (uint32_t)rmk_cell_index(p[1], bg->y0, bg->sy, bg->ny);
    return (size_t)j * bg->nx + i;
}

int rmk_bgmesh_locate(const rmk_bgmesh *bg, const rmk_real p[2], rmk_bgmesh_hit *hit)
{
    rmk_bgmesh_hit r;
    rmk_bsdf_hit bh;
    rmk_index t;
    rmk_index blocked;
    bool have_bh = false;
    if (bg == NULL || p == NULL || hit == NULL || bg->seed == NULL || bg->bsdf == NULL) {
        return RMK_E_ARG;
    }
    if (!rmk_isfinite(p[0]) || !rmk_isfinite(p[1])) {
        return RMK_E_NONFINITE;
    }
    r.h = R0;
    r.triangle = RMK_NONE;
    r.how = RMK_BGMESH_INTERIOR;
    r.steps = 0u;
    r.walks = 1u;
    r.boundary = 0u;
    r.scanned = 0u;
    bh.segment = RMK_NONE;
    bh.phi = R0;
    t = bg_walk(bg, bg->seed[bg_cell(bg, p)], p, &blocked, &r.steps);
    if (t == RMK_NONE && blocked != RMK_NONE) {
        /* The line left the old mesh: outside, or behind a hole or a bay. */
        have_bh = rmk_bsdf_query(bg->bsdf, p, &bh) == RMK_OK && (size_t)bh.segment < bg->nb;
        r.boundary = 1u;
        if (have_bh && bh.phi < R0) {
            size_t t1 = rmk_edge_tri(bg->bnd[bh.segment]);
            if (bg_seedable(bg, t1)) {
                r.walks = 2u;
                t = bg_walk(bg, t1, p, &blocked, &r.steps);
            }
        }
    }
    if (t == RMK_NONE && !(have_bh && bh.phi >= R0)) {
        /* The exact fallback: the first triangle (by index) that contains p. */
        size_t k;
        int o[3];
        for (k = 0u; k < bg->nt; k++) { /* bound: nt triangle slots */
            if (bg_live(bg, k)) {
                r.scanned++;
                bg_sides(bg, k, p, o);
                if (bg_all_nonneg(o)) {
                    t = (rmk_index)k;
                    break;
                }
            }
        }
    }
    if (t != RMK_NONE) {
        int o[3];
        bg_sides(bg, t, p, o);
        r.h = bg_triangle_value(bg, t, p, o, &r.how);
        r.triangle = t;
    } else {
        if (!have_bh) {
            have_bh = rmk_bsdf_query(bg->bsdf, p, &bh) == RMK_OK && (size_t)bh.segment < bg->nb;
            r.boundary++;
        }
        if (!have_bh) {
            return RMK_E_ARG; /* a bsdf that no longer answers */
        }
        bg_clamp(bg, p, &bh, &r);
    }
    /* Member-wise (a struct assignment may become a memcpy call). */
    hit->h = r.h;
    hit->triangle = r.triangle;
    hit->how = r.how;
    hit->steps = r.steps;
    hit->walks = r.walks;
    hit->boundary = r.boundary;
    hit->scanned = r.scanned;
    return RMK_OK;
}

rmk_real rmk_bgmesh_size(const rmk_real p[2], void *ctx)
{
    const rmk_bgmesh *bg = (const rmk_bgmesh *)ctx;
    rmk_bgmesh_hit hit;
    rmk_real value = R0;
    if (bg != NULL && p != NULL) {
        if (!rmk_isfinite(p[0]) || !rmk_isfinite(p[1])) {
            value = (p[0] - p[0]) + (p[1] - p[1]); /* NaN */
        } else if (rmk_bgmesh_locate(bg, p, &hit) == RMK_OK) {
            value = hit.h;
        } else {
            value = R0;
        }
    }
    return value;
}

int rmk_bgmesh_size_fn(rmk_bgmesh *bg, rmk_density_size *size)
{
    if (bg == NULL || size == NULL) {
        return RMK_E_ARG;
    }
    size->fn = rmk_bgmesh_size;
    size->ctx = bg;
    return RMK_OK;
}

/* ------------------------------------------------------------------ init */

static bool bg_boundary_half_edge(const rmk_mesh2 *m, size_t e)
{
    return m->adj[e] == RMK_NONE && rmk_mesh2_triangle_live(m, rmk_edge_tri((rmk_index)e));
}

/* Is bsdf the boundary of m, segment k = the k-th boundary half-edge? */
static bool bg_bsdf_matches(const rmk_mesh2 *m, const rmk_bsdf *bsdf, size_t nb)
{
    size_t e;
    size_t k = 0u;
    if (bsdf->ne != nb || bsdf->xy == NULL || bsdf->next == NULL) {
        return false;
    }
    for (e = 0u; e < 3u * (size_t)m->nt; e++) { /* bound: 3 nt half-edges */
        if (bg_boundary_half_edge(m, e)) {
            const rmk_real *a = &m->xy[2u * (size_t)m->tri[e]];
            const rmk_real *b = &m->xy[2u * (size_t)rmk_edge_dest(m, (rmk_index)e)];
            const rmk_real *q;
            const rmk_real *q2;
            if (k >= nb || (size_t)bsdf->next[k] >= nb) {
                return false;
            }
            q = &bsdf->xy[2u * k];
            q2 = &bsdf->xy[2u * (size_t)bsdf->next[k]];
            if (q[0] != a[0] || q[1] != a[1] || q2[0] != b[0] || q2[1] != b[1]) {
                return false;
            }
            k++;
        }
    }
    return k == nb;
}

/* Checks the live vertices' coordinates and sizes (the statuses of init). */
static int bg_check_vertices(const rmk_mesh2 *m, const rmk_real *h)
{
    size_t v;
    for (v = 0u; v < (size_t)m->nv; v++) { /* bound: nv vertex slots */
        if (rmk_mesh2_vertex_live(m, (rmk_index)v)) {
            rmk_real x = m->xy[2u * v];
            rmk_real y = m->xy[2u * v + 1u];
            if (!rmk_isfinite(x) || !rmk_isfinite(y) || !rmk_isfinite(h[v])) {
                return RMK_E_NONFINITE;
            }
            if (rmk_abs(x) > (rmk_real)RMK_MESH2_COORD_MAX ||
                rmk_abs(y) > (rmk_real)RMK_MESH2_COORD_MAX) {
                return RMK_E_RANGE;
            }
            if (!(h[v] > R0)) {
                return RMK_E_HRANGE;
            }
        }
    }
    return RMK_OK;
}

/* Fills the empty (RMK_NONE) entries of the line a[0], a[stride], ...,
 * a[(n - 1) stride] from the nearest filled entry of the line (the lower
 * one on a tie); a line without any filled entry stays empty. */
static void bg_fill_line(rmk_index *a, size_t n, size_t stride)
{
    size_t last = n; /* the last filled entry seen, n = none yet */
    size_t i;
    size_t k;
    for (i = 0u; i < n; i++) { /* bound: n entries */
        rmk_index here = a[i * stride];
        if (here != RMK_NONE) {
            size_t from = last == n ? 0u : last + 1u;
            /* bound: the run of empty entries before i; all runs together n */
            for (k = from; k < i; k++) {
                a[k * stride] = (last != n && k - last <= i - k) ? a[last * stride] : here;
            }
            last = i;
        }
    }
    if (last != n) {
        for (k = last + 1u; k < n; k++) { /* bound: the entries after the last filled one */
            a[k * stride] = a[last * stride];
        }
    }
}

size_t rmk_bgmesh_cells_within(const rmk_mesh2 *old, size_t bytes)
{
    size_t nb = 0u;
    size_t arrays;
    size_t cells;
    if (old == NULL || rmk_bsdf_boundary_edges(old, &nb) != RMK_OK) {
        return 0u;
    }
    arrays = RMK_BGMESH_ARRAYS_BYTES(old->nv, old->nt, nb);
    if (bytes < arrays) {
        return 0u;
    }
    cells = ((bytes - arrays) / RMK_ARENA_ALIGN) * RMK_ARENA_ALIGN / sizeof(rmk_index);
    return cells > RMK_BGMESH_MAX_CELLS ? RMK_BGMESH_MAX_CELLS : cells;
}

int rmk_bgmesh_init(rmk_bgmesh *bg, rmk_arena *arena, const rmk_mesh2 *old, const rmk_real *h,
                    const rmk_bsdf *bsdf, size_t max_cells)
{
    rmk_bgmesh b;
    const rmk_real *hs;
    size_t nb = 0u;
    size_t arrays;
    size_t left;
    size_t cells;
    size_t fit;
    size_t mark;
    size_t v;
    size_t t;
    size_t e;
    size_t k;
    size_t seeded = 0u;
    size_t nx;
    rmk_real box[4];
    rmk_real w;
    rmk_real ht;
    rmk_real fx;
    bool first = true;
    int st;
    if (bg == NULL || arena == NULL || old == NULL || bsdf == NULL ||
        max_cells > RMK_BGMESH_MAX_CELLS) {
        return RMK_E_ARG;
    }
    if (old->nv == 0u || old->nt == 0u || old->xy == NULL || old->tri == NULL ||
        old->adj == NULL || old->vflag == NULL) {
        return RMK_E_ARG;
    }
    if (old->nv > old->max_vertices || old->nt > old->max_triangles) {
        return RMK_E_INVALID;
    }
    hs = h != NULL ? h : old->h;
    if (hs == NULL) {
        return RMK_E_ARG;
    }
    st = bg_check_vertices(old, hs);
    if (st != RMK_OK) {
        return st;
    }
    if (rmk_mesh2_check(old, NULL) != RMK_OK) {
        return RMK_E_INVALID;
    }
    (void)rmk_bsdf_boundary_edges(old, &nb);
    if (!bg_bsdf_matches(old, bsdf, nb)) {
        return RMK_E_ARG;
    }
    /* Memory: the arrays and at least one cell. */
    arrays = RMK_BGMESH_ARRAYS_BYTES(old->nv, old->nt, nb);
    left = rmk_arena_left(arena);
    if (left < arrays || left - arrays < RMK_ARENA_ARRAY_BYTES(1u, sizeof(rmk_index))) {
        return RMK_E_NOMEM;
    }
    fit = ((left - arrays) / RMK_ARENA_ALIGN) * RMK_ARENA_ALIGN / sizeof(rmk_index);
    cells = max_cells != 0u ? max_cells : RMK_BGMESH_DEFAULT_CELLS(old->nt);
    cells = cells < fit ? cells : fit;
    cells = cells > 0u ? cells : 1u;

    /* The box of the live vertices (not empty: a live triangle has area). */
    box[0] = R0;
    box[1] = R0;
    box[2] = R0;
    box[3] = R0;
    for (v = 0u; v < (size_t)old->nv; v++) { /* bound: nv vertex slots */
        if (rmk_mesh2_vertex_live(old, (rmk_index)v)) {
            rmk_real x = old->xy[2u * v];
            rmk_real y = old->xy[2u * v + 1u];
            if (first) {
                box[0] = x;
                box[2] = x;
                box[1] = y;
                box[3] = y;
                first = false;
            } else {
                box[0] = rmk_min(box[0], x);
                box[1] = rmk_min(box[1], y);
                box[2] = rmk_max(box[2], x);
                box[3] = rmk_max(box[3], y);
            }
        }
    }
    w = box[2] - box[0];
    ht = box[3] - box[1];
    if (!(w > R0) || !(ht > R0)) {
        return RMK_E_INVALID; /* cannot happen after the mesh check */
    }
    /* nx ny <= cells, cells about square: nx = sqrt(cells w / h). */
    fx = rmk_sqrt((rmk_real)cells * (w / ht));
    if (!(fx < (rmk_real)cells)) {
        nx = cells;
    } else if (fx < R1) {
        nx = 1u;
    } else {
        nx = (size_t)fx;
        nx = nx < cells ? nx : cells;
    }
    nx = nx > 0u ? nx : 1u;
    b.nx = (uint32_t)nx;
    b.ny = (uint32_t)(cells / nx);
    b.x0 = box[0];
    b.y0 = box[1];
    b.sx = (rmk_real)b.nx / w;
    b.sy = (rmk_real)b.ny / ht;
    b.nv = old->nv;
    b.nt = old->nt;
    b.nb = nb;
    b.bsdf = bsdf;

    mark = rmk_arena_mark(arena);
    b.xy = (rmk_real *)rmk_arena_alloc(arena, 2u * b.nv * sizeof(rmk_real), sizeof(rmk_real));
    b.h = (rmk_real *)rmk_arena_alloc(arena, b.nv * sizeof(rmk_real), sizeof(rmk_real));
    b.tri = (rmk_index *)rmk_arena_alloc(arena, 3u * b.nt * sizeof(rmk_index), sizeof(rmk_index));
    b.adj = (rmk_index *)rmk_arena_alloc(arena, 3u * b.nt * sizeof(rmk_index), sizeof(rmk_index));
    b.bnd = (nb > 0u) ? (rmk_index *)rmk_arena_alloc(arena, nb * sizeof(rmk_index),
                                                      sizeof(rmk_index))
                      : NULL;
    b.seed = (rmk_index *)rmk_arena_alloc(arena, (size_t)b.nx * b.ny * sizeof(rmk_index),
                                          sizeof(rmk_index));
    if (b.xy == NULL || b.h == NULL || b.tri == NULL || b.adj == NULL || b.seed == NULL ||
        (nb > 0u && b.bnd == NULL)) {
        (void)rmk_arena_rollback(arena, mark);
        return RMK_E_NOMEM; /* not reached: the bytes were counted above */
    }
    for (v = 0u; v < b.nv; v++) { /* bound: nv vertex slots */
        bool live = rmk_mesh2_vertex_live(old, (rmk_index)v);
        b.xy[2u * v] = old->xy[2u * v];
        b.xy[2u * v + 1u] = old->xy[2u * v + 1u];
        b.h[v] = live ? hs[v] : R0;
    }
    k = 0u;
    for (e = 0u; e < 3u * b.nt; e++) { /* bound: 3 nt half-edges */
        b.tri[e] = old->tri[e];
        b.adj[e] = old->adj[e];
        if (bg_boundary_half_edge(old, e)) {
            b.bnd[k] = (rmk_index)e;
            k++;
        }
    }
    /* Seeds: the first triangle (by index) whose rounded centroid falls in
     * the cell and lies strictly inside it; empty cells take the nearest
     * seed of their row, empty rows the nearest filled row. */
    for (k = 0u; k < (size_t)b.nx * b.ny; k++) { /* bound: nx ny cells */
        b.seed[k] = RMK_NONE;
    }
    for (t = 0u; t < b.nt; t++) { /* bound: nt triangle slots */
        if (bg_seedable(&b, t)) {
            rmk_real g[2];
            size_t c;
            bg_centroid(&b, t, g);
            c = bg_cell(&b, g);
            if (b.seed[c] == RMK_NONE) {
                b.seed[c] = (rmk_index)t;
            }
            seeded++;
        }
    }
    if (seeded == 0u) {
        (void)rmk_arena_rollback(arena, mark);
        return RMK_E_DEGENERATE;
    }
    for (k = 0u; k < (size_t)b.ny; k++) { /* bound: ny rows */
        bg_fill_line(&b.seed[k * (size_t)b.nx], b.nx, 1u);
    }
    for (k = 0u; k < (size_t)b.nx; k++) { /* bound: nx columns */
        bg_fill_line(&b.seed[k], b.ny, b.nx);
    }
    /* Member-wise (a struct assignment may become a memcpy call). */
    bg->nv = b.nv;
    bg->nt = b.nt;
    bg->nb = b.nb;
    bg->nx = b.nx;
    bg->ny = b.ny;
    bg->x0 = b.x0;
    bg->y0 = b.y0;
    bg->sx = b.sx;
    bg->sy = b.sy;
    bg->xy = b.xy;
    bg->h = b.h;
    bg->tri = b.tri;
    bg->adj = b.adj;
    bg->bnd = b.bnd;
    bg->seed = b.seed;
    bg->bsdf = b.bsdf;
    return RMK_OK;
}
