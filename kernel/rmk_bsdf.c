/* rmk_bsdf.c - signed distance to a mesh's own boundary (see rmk_bsdf.h). */
#include "rmk_bsdf.h"
#include "rmk_geom.h"
#include "rmk_math.h"
#include "rmk_predicates.h"

#define R0 RMK_R(0.0)

static bool boundary_half_edge(const rmk_mesh2 *m, size_t e)
{
    return m->adj[e] == RMK_NONE && rmk_mesh2_triangle_live(m, rmk_edge_tri((rmk_index)e));
}

int rmk_bsdf_boundary_edges(const rmk_mesh2 *mesh, size_t *ne)
{
    size_t e;
    size_t n = 0u;
    if (mesh == NULL || ne == NULL || mesh->adj == NULL || mesh->tri == NULL ||
        mesh->nt > mesh->max_triangles) {
        return RMK_E_ARG;
    }
    for (e = 0u; e < 3u * (size_t)mesh->nt; e++) { /* bound: 3 nt half-edges */
        n += boundary_half_edge(mesh, e) ? 1u : 0u;
    }
    *ne = n;
    return RMK_OK;
}

/* Position of half-edge e in the ascending list he[0, n), or RMK_NONE. */
static rmk_index find_edge(const rmk_index *he, size_t n, rmk_index e)
{
    size_t lo = 0u;
    size_t hi = n;
    while (lo < hi) { /* binary search: at most log2(n) + 1 steps */
        size_t mid = lo + (hi - lo) / 2u;
        if (he[mid] < e) {
            lo = mid + 1u;
        } else {
            hi = mid;
        }
    }
    return (lo < n && he[lo] == e) ? (rmk_index)lo : RMK_NONE;
}

/* Unit outward normal of the segment a -> b (the mesh is on its left). */
static void outward_normal(const rmk_real *a, const rmk_real *b, rmk_real n[2])
{
    rmk_real ex = b[0] - a[0];
    rmk_real ey = b[1] - a[1];
    rmk_real len = rmk_sqrt(ex * ex + ey * ey);
    if (len > R0) {
        n[0] = ey / len;
        n[1] = -ex / len;
    } else {
        n[0] = R0;
        n[1] = R0;
    }
}

static int build_fail(rmk_arena *arena, size_t mark, int st)
{
    (void)rmk_arena_rollback(arena, mark);
    return st;
}

int rmk_bsdf_build(rmk_bsdf *bsdf, const rmk_mesh2 *mesh, rmk_arena *arena, size_t n_cells)
{
    rmk_bsdf b;
    size_t ne;
    size_t k;
    size_t e;
    size_t mark;
    size_t ncell;
    rmk_real total = R0;
    rmk_real longest = R0;
    rmk_real w;
    rmk_real h;
    unsigned grow;
    int st;
    if (bsdf == NULL || arena == NULL || n_cells == 0u || n_cells > RMK_BSDF_MAX_CELLS) {
        return RMK_E_ARG;
    }
    st = rmk_bsdf_boundary_edges(mesh, &ne);
    if (st != RMK_OK) {
        return st;
    }
    if (ne == 0u || mesh->xy == NULL || mesh->vtri == NULL || ne >= (size_t)RMK_NONE) {
        return RMK_E_ARG;
    }
    if (rmk_arena_left(arena) < RMK_BSDF_BYTES(ne, n_cells)) {
        return RMK_E_NOMEM;
    }
    mark = rmk_arena_mark(arena);
    b.ne = ne;
    b.xy = (rmk_real *)rmk_arena_alloc(arena, 2u * ne * sizeof(rmk_real), sizeof(rmk_real));
    b.vn = (rmk_real *)rmk_arena_alloc(arena, 2u * ne * sizeof(rmk_real), sizeof(rmk_real));
    b.next = (rmk_index *)rmk_arena_alloc(arena, ne * sizeof(rmk_index), sizeof(rmk_index));
    b.prev = (rmk_index *)rmk_arena_alloc(arena, ne * sizeof(rmk_index), sizeof(rmk_index));
    b.items = (rmk_index *)rmk_arena_alloc(arena, ne * sizeof(rmk_index), sizeof(rmk_index));
    b.cell_start = (uint32_t *)rmk_arena_alloc(arena, (n_cells + 1u) * sizeof(uint32_t),
                                               sizeof(uint32_t));
    if (b.xy == NULL || b.vn == NULL || b.next == NULL || b.prev == NULL || b.items == NULL ||
        b.cell_start == NULL) {
        return build_fail(arena, mark, RMK_E_NOMEM);
    }

    /* 1. Segments in ascending half-edge order; items[] holds the ids for
     *    now. Copy the start points. */
    k = 0u;
    for (e = 0u; e < 3u * (size_t)mesh->nt; e++) { /* bound: 3 nt half-edges */
        if (boundary_half_edge(mesh, e)) {
            rmk_index v = mesh->tri[e];
            rmk_real x;
            rmk_real y;
            if (v >= mesh->nv) {
                return build_fail(arena, mark, RMK_E_INVALID);
            }
            x = mesh->xy[2u * (size_t)v];
            y = mesh->xy[2u * (size_t)v + 1u];
            if (!rmk_isfinite(x) || !rmk_isfinite(y)) {
                return build_fail(arena, mark, RMK_E_NONFINITE);
            }
            b.items[k] = (rmk_index)e;
            b.xy[2u * k] = x;
            b.xy[2u * k + 1u] = y;
            b.prev[k] = RMK_NONE;
            k++;
        }
    }
    /* 2. Links: the boundary half-edge after e leaves dest(e), and that is
     *    vtri[dest(e)] by the mesh invariant. */
    for (k = 0u; k < ne; k++) { /* bound: ne segments, each a binary search */
        rmk_index he = b.items[k];
        rmk_index wv = rmk_edge_dest(mesh, he);
        rmk_index f;
        rmk_index nk;
        if (wv >= mesh->nv) {
            return build_fail(arena, mark, RMK_E_INVALID);
        }
        f = mesh->vtri[wv];
        nk = (f == RMK_NONE) ? RMK_NONE : find_edge(b.items, ne, f);
        if (nk == RMK_NONE || mesh->tri[f] != wv || b.prev[nk] != RMK_NONE) {
            return build_fail(arena, mark, RMK_E_INVALID);
        }
        b.next[k] = nk;
        b.prev[nk] = (rmk_index)k;
    }
    /* 3. Pseudo-normals, bounding box, lengths. */
    b.box[0] = b.xy[0];
    b.box[2] = b.xy[0];
    b.box[1] = b.xy[1];
    b.box[3] = b.xy[1];
    for (k = 0u; k < ne; k++) { /* bound: ne segments */
        const rmk_real *p = b.xy + 2u * k;
        const rmk_real *q = b.xy + 2u * (size_t)b.next[k];
        const rmk_real *o = b.xy + 2u * (size_t)b.prev[k];
        rmk_real n1[2];
        rmk_real n2[2];
        rmk_real dx = q[0] - p[0];
        rmk_real dy = q[1] - p[1];
        rmk_real len = rmk_sqrt(dx * dx + dy * dy);
        outward_normal(o, p, n1);
        outward_normal(p, q, n2);
        b.vn[2u * k] = n1[0] + n2[0];
        b.vn[2u * k + 1u] = n1[1] + n2[1];
        total += len;
        longest = rmk_max(longest, len);
        b.box[0] = rmk_min(b.box[0], p[0]);
        b.box[1] = rmk_min(b.box[1], p[1]);
        b.box[2] = rmk_max(b.box[2], p[0]);
        b.box[3] = rmk_max(b.box[3], p[1]);
    }
    if (!rmk_isfinite(total)) {
        return build_fail(arena, mark, RMK_E_NONFINITE);
    }
    /* 4. Grid: square cells about the mean segment length, at most n_cells. */
    w = b.box[2] - b.box[0];
    h = b.box[3] - b.box[1];
    b.cs = rmk_max(total / (rmk_real)ne, rmk_sqrt(w * h / (rmk_real)n_cells));
    if (!(b.cs > R0)) {
        b.cs = rmk_max(rmk_max(w, h), RMK_R(1.0));
    }
    b.nx = 1u;
    b.ny = 1u;
    for (grow = 0u; grow < 64u; grow++) { /* at most 64 growths by 1.25 */
        rmk_real fx = w / b.cs;
        rmk_real fy = h / b.cs;
        if (fx < (rmk_real)n_cells && fy < (rmk_real)n_cells) {
            uint32_t nx = (uint32_t)fx + 1u;
            uint32_t ny = (uint32_t)fy + 1u;
            if ((size_t)nx <= n_cells / ny) { /* nx ny <= n_cells without overflow */
                b.nx = nx;
                b.ny = ny;
                break;
            }
        }
        b.cs *= RMK_R(1.25);
    }
    if (grow == 64u) {
        b.nx = 1u; /* one cell: every query scans all segments, still exact */
        b.ny = 1u;
    }
    b.inv_cs = RMK_R(1.0) / b.cs;
    b.x0 = b.box[0];
    b.y0 = b.box[1];
    b.slack = RMK_R(0.5) * longest + RMK_R(0.01) * b.cs;
    /* 5. Counting sort of the segments by the cell of their midpoint. */
    ncell = (size_t)b.nx * b.ny;
    for (k = 0u; k <= ncell; k++) { /* bound: ncell + 1 <= n_cells + 1 entries */
        b.cell_start[k] = 0u;
    }
    for (k = 0u; k < ne; k++) { /* count; bound: ne segments */
        const rmk_real *p = b.xy + 2u * k;
        const rmk_real *q = b.xy + 2u * (size_t)b.next[k];
        uint32_t ci = (uint32_t)rmk_cell_index(RMK_R(0.5) * (p[0] + q[0]), b.x0, b.inv_cs, b.nx);
        uint32_t cj = (uint32_t)rmk_cell_index(RMK_R(0.5) * (p[1] + q[1]), b.y0, b.inv_cs, b.ny);
        b.cell_start[(size_t)cj * b.nx + ci + 1u]++;
    }
    for (k = 0u; k < ncell; k++) { /* bound: ncell; prefix sums: cell_start[c] = first entry of c */
        b.cell_start[k + 1u] += b.cell_start[k];
    }
    for (k = 0u; k < ne; k++) { /* bound: ne; place; cell_start[c] moves to the end of c */
        const rmk_real *p = b.xy + 2u * k;
        const rmk_real *q = b.xy + 2u * (size_t)b.next[k];
        uint32_t ci = (uint32_t)rmk_cell_index(RMK_R(0.5) * (p[0] + q[0]), b.x0, b.inv_cs, b.nx);
        uint32_t cj = (uint32_t)rmk_cell_index(RMK_R(0.5) * (p[1] + q[1]), b.y0, b.inv_cs, b.ny);
        b.items[b.cell_start[(size_t)cj * b.nx + ci]++] = (rmk_index)k;
    }
    for (k = ncell; k > 0u; k--) { /* bound: ncell; shift back: cell_start[c] = start of c */
        b.cell_start[k] = b.cell_start[k - 1u];
    }
    b.cell_start[0] = 0u;
    /* Member-wise (a struct assignment may become a memcpy call). */
    bsdf->ne = b.ne;
    bsdf->nx = b.nx;
    bsdf->ny = b.ny;
    bsdf->x0 = b.x0;
    bsdf->y0 = b.y0;
    bsdf->cs = b.cs;
    bsdf->inv_cs = b.inv_cs;
    bsdf->slack = b.slack;
    for (k = 0u; k < 4u; k++) { /* bound: 4 box coordinates */
        bsdf->box[k] = b.box[k];
    }
    bsdf->xy = b.xy;
    bsdf->vn = b.vn;
    bsdf->next = b.next;
    bsdf->prev = b.prev;
    bsdf->items = b.items;
    bsdf->cell_start = b.cell_start;
    bsdf->stats.queries = 0u;
    bsdf->stats.cells_visited = 0u;
    bsdf->stats.segments_examined = 0u;
    bsdf->stats.max_segments = 0u;
    return RMK_OK;
}

/* Examines the segments of cell (i, j). */
static void scan_cell(const rmk_bsdf *b, const rmk_real p[2], uint32_t i, uint32_t j,
                      rmk_real *best2, rmk_index *best, unsigned *feature, rmk_bsdf_hit *hit)
{
    size_t c = (size_t)j * b->nx + i;
    uint32_t s;
    hit->cells++;
    for (s = b->cell_start[c]; s < b->cell_start[c + 1u]; s++) { /* bound: the cell's entries */
        rmk_index k = b->items[s];
        unsigned f;
        rmk_real d2 = rmk_geom_seg_dist2(p, b->xy + 2u * (size_t)k,
                                         b->xy + 2u * (size_t)b->next[k], &f);
        hit->segments++;
        if (d2 < *best2 || *best == RMK_NONE) {
            *best2 = d2;
            *best = k;
            *feature = f;
        }
    }
}

int rmk_bsdf_query(const rmk_bsdf *b, const rmk_real p[2], rmk_bsdf_hit *hit)
{
    rmk_bsdf_hit r;
    rmk_real best2 = RMK_REAL_MAX;
    rmk_index best = RMK_NONE;
    unsigned feature = 0u;
    uint32_t ci;
    uint32_t cj;
    uint32_t k;
    uint32_t kmax;
    rmk_real d;
    if (b == NULL || p == NULL || hit == NULL || b->xy == NULL) {
        return RMK_E_ARG;
    }
    if (!rmk_isfinite(p[0]) || !rmk_isfinite(p[1])) {
        return RMK_E_NONFINITE;
    }
    r.cells = 0u;
    r.segments = 0u;
    ci = (uint32_t)rmk_cell_index(p[0], b->x0, b->inv_cs, b->nx);
    cj = (uint32_t)rmk_cell_index(p[1], b->y0, b->inv_cs, b->ny);
    kmax = b->nx > b->ny ? b->nx : b->ny;
    for (k = 0u; k <= kmax; k++) { /* bound: max(nx, ny) + 1 rings, no cells beyond */
        uint32_t i;
        uint32_t j;
        uint32_t ilo;
        uint32_t ihi;
        uint32_t jlo;
        uint32_t jhi;
        if (k > 0u) {
            /* Every cell not yet visited lies beyond one side of the block
             * of rings < k that still has cells behind it. */
            rmk_real lb = RMK_REAL_MAX;
            bool any = false;
            if (ci + k < b->nx) {
                /* cppcheck-suppress misra-c2012-10.8 ; the cell index is summed exactly in
                 * integers (ci + k < nx) and rounded once */
                lb = rmk_min(lb, rmk_max(R0, b->x0 + (rmk_real)(ci + k) * b->cs - p[0]));
                any = true;
            }
            if (ci >= k) {
                /* cppcheck-suppress misra-c2012-10.8 ; the cell index is formed exactly in
                 * integers (k <= ci) and rounded once */
                lb = rmk_min(lb, rmk_max(R0, p[0] - (b->x0 + (rmk_real)(ci - k + 1u) * b->cs)));
                any = true;
            }
            if (cj + k < b->ny) {
                /* cppcheck-suppress misra-c2012-10.8 ; the cell index is summed exactly in
                 * integers (cj + k < ny) and rounded once */
                lb = rmk_min(lb, rmk_max(R0, b->y0 + (rmk_real)(cj + k) * b->cs - p[1]));
                any = true;
            }
            if (cj >= k) {
                /* cppcheck-suppress misra-c2012-10.8 ; the cell index is formed exactly in
                 * integers (k <= cj) and rounded once */
                lb = rmk_min(lb, rmk_max(R0, p[1] - (b->y0 + (rmk_real)(cj - k + 1u) * b->cs)));
                any = true;
            }
            if (!any) {
                break;
            }
            lb -= b->slack;
            if (best != RMK_NONE && lb > R0 && lb * lb >= best2) {
                break;
            }
        }
        ilo = ci >= k ? ci - k : 0u;
        ihi = ci + k < b->nx ? ci + k : b->nx - 1u;
        jlo = cj >= k ? cj - k : 0u;
        jhi = cj + k < b->ny ? cj + k : b->ny - 1u;
        for (j = jlo; j <= jhi; j++) { /* rows of the ring: at most 2k + 1 */
            bool edge_row = (j + k == cj) || (j == cj + k);
            if (edge_row) {
                for (i = ilo; i <= ihi; i++) { /* at most 2k + 1 cells */
                    scan_cell(b, p, i, j, &best2, &best, &feature, &r);
                }
            } else {
                if (ci >= k) {
                    scan_cell(b, p, ci - k, j, &best2, &best, &feature, &r);
                }
                if (k > 0u && ci + k < b->nx) {
                    scan_cell(b, p, ci + k, j, &best2, &best, &feature, &r);
                }
            }
        }
    }
    d = rmk_sqrt(best2);
    {
        const rmk_real *a = b->xy + 2u * (size_t)best;
        const rmk_real *q = b->xy + 2u * (size_t)b->next[best];
        bool inside;
        if (feature == 1u) {
            inside = rmk_orient2d(a, q, p) > 0;
        } else {
            const rmk_real *v = feature == 0u ? a : q;
            const rmk_real *n = b->vn + 2u * (size_t)(feature == 0u ? best : b->next[best]);
            if (n[0] == R0 && n[1] == R0) {
                inside = rmk_orient2d(a, q, p) > 0; /* a boundary folding back on itself */
            } else {
                inside = (p[0] - v[0]) * n[0] + (p[1] - v[1]) * n[1] < R0;
            }
        }
        r.phi = inside ? -d : d;
    }
    hit->phi = r.phi;
    hit->segment = best;
    hit->feature = feature;
    hit->cells = r.cells;
    hit->segments = r.segments;
    return RMK_OK;
}

rmk_real rmk_bsdf_phi(const rmk_real p[2], void *ctx)
{
    rmk_bsdf *b = (rmk_bsdf *)ctx;
    rmk_bsdf_hit hit;
    if (rmk_bsdf_query(b, p, &hit) != RMK_OK) {
        return RMK_REAL_MAX;
    }
    if (b->stats.queries < UINT32_MAX) {
        b->stats.queries++;
    }
    b->stats.cells_visited = (b->stats.cells_visited > UINT32_MAX - hit.cells)
                                 ? UINT32_MAX : b->stats.cells_visited + hit.cells;
    b->stats.segments_examined = (b->stats.segments_examined > UINT32_MAX - hit.segments)
                                     ? UINT32_MAX : b->stats.segments_examined + hit.segments;
    if (hit.segments > b->stats.max_segments) {
        b->stats.max_segments = hit.segments;
    }
    return hit.phi;
}

int rmk_bsdf_sdf(rmk_bsdf *bsdf, rmk_sdf *sdf)
{
    if (bsdf == NULL || sdf == NULL || bsdf->xy == NULL) {
        return RMK_E_ARG;
    }
    sdf->phi = rmk_bsdf_phi;
    sdf->ctx = bsdf;
    return RMK_OK;
}

/* ------------------------------------------------------------ corners */

/* For boundary vertex v: the previous boundary vertex u and the next w.
 * Returns RMK_E_INVALID if the fan does not end at a boundary edge. */
static int boundary_neighbours(const rmk_mesh2 *m, rmk_index v, rmk_index *u, rmk_index *w)
{
    rmk_index e = m->vtri[v];
    size_t steps;
    if (e == RMK_NONE || (size_t)e >= 3u * (size_t)m->nt || m->adj[e] != RMK_NONE ||
        m->tri[e] != v) {
        return RMK_E_INVALID;
    }
    *w = rmk_edge_dest(m, e);
    for (steps = 0u; steps < (size_t)m->nt; steps++) { /* a fan has at most nt triangles */
        rmk_index f = rmk_edge_turn_ccw(m, e);
        if (f == RMK_NONE) {
            *u = rmk_edge_org(m, rmk_edge_prev(e));
            return (*u < m->nv && *w < m->nv) ? RMK_OK : RMK_E_INVALID;
        }
        if ((size_t)f >= 3u * (size_t)m->nt) {
            return RMK_E_INVALID;
        }
        e = f;
    }
    return RMK_E_INVALID;
}

static bool sharp(const rmk_mesh2 *m, rmk_index u, rmk_index v, rmk_index w, rmk_real cos_max)
{
    const rmk_real *pu = m->xy + 2u * (size_t)u;
    const rmk_real *pv = m->xy + 2u * (size_t)v;
    const rmk_real *pw = m->xy + 2u * (size_t)w;
    rmk_real ax = pv[0] - pu[0];
    rmk_real ay = pv[1] - pu[1];
    rmk_real bx = pw[0] - pv[0];
    rmk_real by = pw[1] - pv[1];
    rmk_real la = rmk_sqrt(ax * ax + ay * ay);
    rmk_real lb = rmk_sqrt(bx * bx + by * by);
    /* turn > max_turn  <=>  cos(turn) < cos(max_turn) */
    return ax * bx + ay * by < cos_max * la * lb;
}

int rmk_bsdf_flag_corners(rmk_mesh2 *mesh, rmk_real max_turn, size_t *n_corners)
{
    rmk_real s;
    rmk_real c;
    size_t v;
    size_t count = 0u;
    unsigned pass;
    if (mesh == NULL || mesh->vflag == NULL || mesh->vtri == NULL || mesh->adj == NULL ||
        mesh->xy == NULL || mesh->nv > mesh->max_vertices || mesh->nt > mesh->max_triangles) {
        return RMK_E_ARG;
    }
    if (!(max_turn > R0) || !(max_turn < RMK_R(3.14159265))) {
        return RMK_E_ARG;
    }
    if (rmk_geom_sincos(max_turn, &s, &c) != RMK_OK) {
        return RMK_E_ARG;
    }
    for (pass = 0u; pass < 2u; pass++) { /* bound: 2 passes; 0: check and count, 1: write */
        for (v = 0u; v < (size_t)mesh->nv; v++) { /* bound: nv vertices */
            rmk_index u;
            rmk_index w;
            uint8_t fl = mesh->vflag[v];
            if ((fl & RMK_VF_DELETED) != 0u || (fl & RMK_VF_BOUNDARY) == 0u) {
                continue;
            }
            if (boundary_neighbours(mesh, (rmk_index)v, &u, &w) != RMK_OK) {
                return RMK_E_INVALID; /* only in pass 0: pass 1 sees the same mesh */
            }
            if (sharp(mesh, u, (rmk_index)v, w, c)) {
                if (pass == 0u) {
                    count++;
                } else {
                    mesh->vflag[v] = (uint8_t)(fl | RMK_VF_CORNER);
                }
            }
        }
    }
    if (n_corners != NULL) {
        *n_corners = count;
    }
    return RMK_OK;
}
