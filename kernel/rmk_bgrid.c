/* rmk_bgrid.c - a bucket grid over the boundary edges (see rmk_bgrid.h). */
#include "rmk_bgrid.h"
#include "rmk_ops.h"
#include "rmk_math.h"
#include "rmk_predicates.h"

#define R0 RMK_R(0.0)

int rmk_bgrid_init(rmk_bgrid *g, rmk_arena *arena, size_t max_v)
{
    size_t mark;
    size_t i;
    if (g == NULL || arena == NULL || max_v == 0u || max_v >= (size_t)RMK_NONE) {
        return RMK_E_ARG;
    }
    mark = rmk_arena_mark(arena);
    g->head = (rmk_index *)rmk_arena_alloc(arena, max_v * sizeof(rmk_index), sizeof(rmk_index));
    g->next = (rmk_index *)rmk_arena_alloc(arena, max_v * sizeof(rmk_index), sizeof(rmk_index));
    g->prev = (rmk_index *)rmk_arena_alloc(arena, max_v * sizeof(rmk_index), sizeof(rmk_index));
    g->cell = (rmk_index *)rmk_arena_alloc(arena, max_v * sizeof(rmk_index), sizeof(rmk_index));
    g->succ = (rmk_index *)rmk_arena_alloc(arena, max_v * sizeof(rmk_index), sizeof(rmk_index));
    g->pred = (rmk_index *)rmk_arena_alloc(arena, max_v * sizeof(rmk_index), sizeof(rmk_index));
    g->clr = (rmk_real *)rmk_arena_alloc(arena, max_v * sizeof(rmk_real), sizeof(rmk_real));
    if (g->head == NULL || g->next == NULL || g->prev == NULL || g->cell == NULL ||
        g->succ == NULL || g->pred == NULL || g->clr == NULL) {
        (void)rmk_arena_rollback(arena, mark);
        return RMK_E_NOMEM;
    }
    for (i = 0u; i < max_v; i++) { /* bound: max_v slots */
        g->head[i] = RMK_NONE;
        g->next[i] = RMK_NONE;
        g->prev[i] = RMK_NONE;
        g->cell[i] = RMK_NONE;
        g->succ[i] = RMK_NONE;
        g->pred[i] = RMK_NONE;
        g->clr[i] = -RMK_R(1.0);
    }
    g->max_v = max_v;
    g->nx = 0u;
    g->ny = 0u;
    g->long_id = (rmk_index)max_v;
    g->long_head = RMK_NONE;
    g->nlong = 0u;
    g->nlong_built = 0u;
    g->x0 = R0;
    g->y0 = R0;
    g->x1 = R0;
    g->y1 = R0;
    g->inv = R0;
    g->half = R0;
    g->cap = R0;
    g->visits = 0u;
    g->queries = 0u;
    g->free_moves = 0u;
    g->layouts = 0u;
    g->capped = 0u;
    rmk_bgrid_measure_begin(g);
    return RMK_OK;
}

void rmk_bgrid_measure_begin(rmk_bgrid *g)
{
    g->bx0 = RMK_REAL_MAX;
    g->by0 = RMK_REAL_MAX;
    g->bx1 = -RMK_REAL_MAX;
    g->by1 = -RMK_REAL_MAX;
    g->ext = R0;
    g->sum_ext = R0;
    g->nb = 0u;
}

/* Is v a live boundary vertex? Then *w = its boundary successor. */
static bool boundary_succ(const rmk_mesh2 *m, size_t v, rmk_index *w)
{
    if ((m->vflag[v] & (RMK_VF_BOUNDARY | RMK_VF_DELETED)) != RMK_VF_BOUNDARY) {
        return false;
    }
    *w = rmk_edge_dest(m, m->vtri[v]);
    return true;
}

void rmk_bgrid_measure(rmk_bgrid *g, const rmk_mesh2 *m, size_t from, size_t to)
{
    size_t v;
    for (v = from; v < to; v++) { /* bound: to - from vertex slots */
        rmk_index w;
        const rmk_real *p;
        const rmk_real *q;
        rmk_real dx;
        rmk_real dy;
        if (!boundary_succ(m, v, &w)) {
            continue;
        }
        p = &m->xy[2u * v];
        q = &m->xy[2u * (size_t)w];
        g->bx0 = rmk_min(g->bx0, p[0]);
        g->by0 = rmk_min(g->by0, p[1]);
        g->bx1 = rmk_max(g->bx1, p[0]);
        g->by1 = rmk_max(g->by1, p[1]);
        dx = rmk_abs(q[0] - p[0]);
        dy = rmk_abs(q[1] - p[1]);
        g->ext = rmk_max(g->ext, rmk_max(dx, dy));
        g->sum_ext += rmk_max(dx, dy);
        g->nb++;
    }
}

size_t rmk_bgrid_layout(rmk_bgrid *g, size_t nv)
{
    size_t cap = nv < g->max_v ? nv : g->max_v;
    rmk_real c;
    unsigned k;
    g->nx = 0u;
    g->ny = 0u;
    g->long_head = RMK_NONE;
    g->nlong = 0u;
    g->cap = R0;
    g->layouts++;
    if (cap == 0u) {
        cap = 1u;
    }
    if (g->nb == 0u || !(g->ext > R0) || !rmk_isfinite(g->ext) || !rmk_isfinite(g->bx0) ||
        !rmk_isfinite(g->bx1) || !rmk_isfinite(g->by0) || !rmk_isfinite(g->by1)) {
        return 0u; /* no cell: every edge in the long list */
    }
    /* the largest edge, but at most twice the mean one: a few stretched
     * edges go to the long list rather than make every cell crowded */
    c = RMK_BGRID_CELL *
        rmk_min(g->ext, RMK_R(2.0) * g->sum_ext / (rmk_real)g->nb);
    if (!(c > R0)) {
        return 0u;
    }
    /* bound: 64 doublings of c (each quarters the cell count) */
    for (k = 0u; k < 64u; k++) {
        rmk_real fx;
        rmk_real fy;
        rmk_real w;
        rmk_real h;
        /* the box with room for a cell of motion on each side */
        g->x0 = g->bx0 - c;
        g->y0 = g->by0 - c;
        w = g->bx1 + c - g->x0;
        h = g->by1 + c - g->y0;
        fx = w / c + RMK_R(1.0);
        fy = h / c + RMK_R(1.0);
        if (rmk_isfinite(fx) && rmk_isfinite(fy) && fx * fy <= (rmk_real)cap) {
            g->nx = (size_t)fx;
            g->ny = (size_t)fy;
            if (g->nx < 1u) {
                g->nx = 1u;
            }
            if (g->ny < 1u) {
                g->ny = 1u;
            }
            if (g->nx * g->ny > cap) {
                g->nx = 0u; /* not reached: fx fy <= cap */
                g->ny = 0u;
                return 0u;
            }
            g->inv = RMK_R(1.0) / c;
            g->half = RMK_R(0.5) * c;
            g->cap = RMK_BGRID_ZONE * c;
            g->x1 = g->x0 + (rmk_real)g->nx * c;
            g->y1 = g->y0 + (rmk_real)g->ny * c;
            return g->nx * g->ny;
        }
        c *= RMK_R(2.0);
    }
    return 0u;
}

void rmk_bgrid_clear_cells(rmk_bgrid *g, size_t from, size_t to)
{
    size_t i;
    size_t n = g->nx * g->ny;
    for (i = from; i < to && i < n; i++) { /* bound: to - from cells */
        g->head[i] = RMK_NONE;
    }
}

void rmk_bgrid_file_slots(rmk_bgrid *g, const rmk_mesh2 *m, size_t from, size_t to)
{
    size_t v;
    for (v = from; v < to; v++) { /* bound: to - from vertex slots */
        rmk_index w;
        g->cell[v] = RMK_NONE; /* the lists were emptied: file afresh */
        g->clr[v] = -RMK_R(1.0);
        g->next[v] = RMK_NONE;
        g->prev[v] = RMK_NONE;
        if (boundary_succ(m, v, &w)) {
            rmk_bgrid_file(g, (rmk_index)v, w, &m->xy[2u * v], &m->xy[2u * (size_t)w]);
        }
    }
}

void rmk_bgrid_build(rmk_bgrid *g, const rmk_mesh2 *m)
{
    size_t n;
    rmk_bgrid_measure_begin(g);
    rmk_bgrid_measure(g, m, 0u, (size_t)m->nv);
    n = rmk_bgrid_layout(g, (size_t)m->nv);
    rmk_bgrid_clear_cells(g, 0u, n);
    rmk_bgrid_file_slots(g, m, 0u, (size_t)m->nv);
    rmk_bgrid_zone_slots(g, m, 0u, (size_t)m->nv);
    rmk_bgrid_built(g);
}

void rmk_bgrid_built(rmk_bgrid *g)
{
    g->nlong_built = g->nlong;
}

bool rmk_bgrid_wants_rebuild(const rmk_bgrid *g)
{
    return g->nlong > g->nlong_built + RMK_BGRID_LONG_MAX;
}

/* The cell column of x and the cell row of y (rmk_cell_index: a monotone
 * floor of (x - x0) / c, clamped). */
/* The box [lo, hi] of the segment a b. */
static inline void seg_box(const rmk_real *a, const rmk_real *b, rmk_real lo[2], rmk_real hi[2])
{
    lo[0] = rmk_min(a[0], b[0]);
    lo[1] = rmk_min(a[1], b[1]);
    hi[0] = rmk_max(a[0], b[0]);
    hi[1] = rmk_max(a[1], b[1]);
}

static size_t cell_x(const rmk_bgrid *g, rmk_real x)
{
    return rmk_cell_index(x, g->x0, g->inv, g->nx);
}

static size_t cell_y(const rmk_bgrid *g, rmk_real y)
{
    return rmk_cell_index(y, g->y0, g->inv, g->ny);
}

/* The list head of cell id c (long_id: the long list). */
static rmk_index *list_head(rmk_bgrid *g, rmk_index c)
{
    return c == g->long_id ? &g->long_head : &g->head[c];
}

void rmk_bgrid_unfile(rmk_bgrid *g, rmk_index v)
{
    rmk_index c = g->cell[v];
    rmk_index n;
    rmk_index p;
    if (c == RMK_NONE) {
        return;
    }
    n = g->next[v];
    p = g->prev[v];
    if (p == RMK_NONE) {
        *list_head(g, c) = n;
    } else {
        g->next[p] = n;
    }
    if (n != RMK_NONE) {
        g->prev[n] = p;
    }
    if (c == g->long_id) {
        g->nlong--;
    }
    g->cell[v] = RMK_NONE;
    g->next[v] = RMK_NONE;
    g->prev[v] = RMK_NONE;
}

void rmk_bgrid_file(rmk_bgrid *g, rmk_index v, rmk_index w, const rmk_real pv[2],
                    const rmk_real pw[2])
{
    rmk_real lo[2];
    rmk_real hi[2];
    rmk_index c = g->long_id;
    rmk_index *hd;
    seg_box(pv, pw, lo, hi);
    /* in a cell: both box sides at most c / 2 and the low corner in the
     * grid's box (else the long list, which every query reads) */
    if (g->nx > 0u && hi[0] - lo[0] <= g->half && hi[1] - lo[1] <= g->half && lo[0] >= g->x0 &&
        lo[0] <= g->x1 && lo[1] >= g->y0 && lo[1] <= g->y1) {
        c = (rmk_index)(cell_y(g, lo[1]) * g->nx + cell_x(g, lo[0]));
    }
    g->succ[v] = w;
    g->pred[w] = v;
    if (g->cell[v] == c) {
        return;
    }
    rmk_bgrid_unfile(g, v);
    hd = list_head(g, c);
    g->next[v] = *hd;
    g->prev[v] = RMK_NONE;
    if (*hd != RMK_NONE) {
        g->prev[*hd] = v;
    }
    *hd = v;
    g->cell[v] = c;
    if (c == g->long_id) {
        g->nlong++;
    }
}

void rmk_bgrid_refile(rmk_bgrid *g, const rmk_mesh2 *m, rmk_index v)
{
    rmk_index w;
    if (v == RMK_NONE || (size_t)v >= (size_t)m->nv) {
        return;
    }
    g->clr[v] = -RMK_R(1.0);
    if (boundary_succ(m, (size_t)v, &w)) {
        rmk_bgrid_file(g, v, w, &m->xy[2u * (size_t)v], &m->xy[2u * (size_t)w]);
    } else {
        rmk_bgrid_unfile(g, v);
    }
}

bool rmk_bgrid_ends(const rmk_mesh2 *m, rmk_index v, rmk_index *a, rmk_index *b)
{
    rmk_index e;
    unsigned k;
    if ((m->vflag[v] & (RMK_VF_BOUNDARY | RMK_VF_DELETED)) != RMK_VF_BOUNDARY) {
        return false;
    }
    e = m->vtri[v]; /* the boundary half-edge v -> b */
    *b = rmk_edge_dest(m, e);
    for (k = 0u; k < RMK_OPS_MAX_DEGREE; k++) { /* bound: RMK_OPS_MAX_DEGREE triangles */
        rmk_index nx = rmk_edge_turn_ccw(m, e);
        if (nx == RMK_NONE) {
            *a = m->tri[rmk_edge_prev(e)]; /* the boundary half-edge a -> v */
            return true;
        }
        e = nx;
    }
    return false;
}

bool rmk_bgrid_filed_ends(const rmk_bgrid *g, const rmk_mesh2 *m, rmk_index v, rmk_index *a,
                          rmk_index *b)
{
    rmk_index p = g->pred[v];
    /* v's edge and the one into v as filed: the boundary is a manifold,
     * so the edge filed from p ends at v only when it is the edge into v */
    if (g->cell[v] != RMK_NONE && p != RMK_NONE && g->cell[p] != RMK_NONE && g->succ[p] == v) {
        *a = p;
        *b = g->succ[v];
        return true;
    }
    return rmk_bgrid_ends(m, v, a, b);
}

static bool has_end(rmk_index s, rmk_index t, rmk_index x)
{
    return x != RMK_NONE && (s == x || t == x);
}

/* The cells a query over the box [lo, hi] reads: columns *i0 .. *i1 and
 * rows *j0 .. *j1 (an edge filed one cell below lo may reach into the
 * box); false for NaN corners or a box of more than RMK_BGRID_VISIT
 * cells (the caller answers "not clear"). */
static bool query_cells(const rmk_bgrid *g, const rmk_real lo[2], const rmk_real hi[2], size_t *i0,
                        size_t *i1, size_t *j0, size_t *j1)
{
    *i0 = cell_x(g, lo[0]);
    *j0 = cell_y(g, lo[1]);
    *i1 = cell_x(g, hi[0]);
    *j1 = cell_y(g, hi[1]);
    if (*i0 > 0u) {
        (*i0)--;
    }
    if (*j0 > 0u) {
        (*j0)--;
    }
    return *i1 >= *i0 && *j1 >= *j0 && (*i1 - *i0 + 1u) * (*j1 - *j0 + 1u) <= RMK_BGRID_VISIT;
}

/* The L-infinity gap between the boxes [alo, ahi] and [blo, bhi]: > 0
 * when they are apart (exactly: a rounded difference of two reals has
 * the sign of the exact one), <= 0 when they meet. */
static inline rmk_real box_gap(const rmk_real alo[2], const rmk_real ahi[2], const rmk_real blo[2],
                               const rmk_real bhi[2])
{
    rmk_real d = rmk_max(blo[0] - ahi[0], alo[0] - bhi[0]);
    return rmk_max(d, rmk_max(blo[1] - ahi[1], alo[1] - bhi[1]));
}

/* Does the segment a b lie outside the box [lo, hi]: both ends beyond one
 * side of it? The same answer as box_gap(lo, hi, the segment's box) > 0
 * (each of its differences is positive exactly when its comparison
 * holds), without building the segment's box. */
static inline bool segment_outside(const rmk_real lo[2], const rmk_real hi[2], const rmk_real *a,
                                   const rmk_real *b)
{
    return (a[0] < lo[0] && b[0] < lo[0]) || (a[0] > hi[0] && b[0] > hi[0]) ||
           (a[1] < lo[1] && b[1] < lo[1]) || (a[1] > hi[1] && b[1] > hi[1]);
}

/* What a query tests: the path p0 p1 (p2) with its vertex names, or the
 * quadrilateral q; the boxes of its parts; the gaps to the zones. */
typedef struct {
    const rmk_real *p0, *p1, *p2;
    bool two;                    /* the path has its second segment p1 p2 */
    rmk_index v0, v1, v2, skip;
    rmk_real (*q)[2];
    rmk_real lo[2][2], hi[2][2]; /* the box of each segment (quad: [0] its box) */
    rmk_real gap[2];             /* each segment's least gap to another edge's zone */
    bool gap_only;               /* only the gap of p0 p1 to the other edges' boxes */
} query_what;

/* A real widened by far more than its rounding (2^-10 of it). */
static inline rmk_real wide(rmk_real x)
{
    return x + x * RMK_R(0.0009765625);
}

/* A zone that meets the box at gap d (L-infinity) shrinks to half of d,
 * or goes (d <= 0); the zone is tested widened (wide), so a rounded d
 * never lets one through. Returns the zone after it. */
static inline rmk_real zone_clear_of(rmk_bgrid *g, rmk_index s, rmk_real d)
{
    rmk_real z = g->clr[s];
    if (z >= R0 && d <= wide(z)) {
        z = d > R0 ? RMK_R(0.5) * d : -RMK_R(1.0);
        g->clr[s] = z;
    }
    return z;
}

/* One edge s -> t (box [elo, ehi]) against the query; false when it
 * meets the path or the quadrilateral. Zones it has are shrunk clear of
 * the query's boxes, the gaps of the path's segments taken. */
static bool edge_clear(rmk_bgrid *g, query_what *c, const rmk_real *ps, const rmk_real *pt,
                       rmk_index s, rmk_index t, const rmk_real elo[2], const rmk_real ehi[2])
{
    unsigned i;
    if (has_end(s, t, c->skip)) {
        return true;
    }
    if (c->q != NULL) {
        rmk_real d;
        unsigned k;
        bool inside = true;
        if (has_end(s, t, c->v0) || has_end(s, t, c->v2)) {
            return true;
        }
        d = box_gap(c->lo[0], c->hi[0], elo, ehi);
        if (zone_clear_of(g, s, d) >= R0 || d > R0) {
            return true; /* apart: a zone of it clear of the box, or the boxes apart */
        }
        for (k = 0u; k < 4u; k++) { /* bound: 4 sides */
            const rmk_real *qa = c->q[k];
            const rmk_real *qb = c->q[(k + 1u) & 3u];
            if (rmk_segments_meet(qa, qb, ps, pt)) {
                return false;
            }
            if (rmk_orient2d(qa, qb, ps) < 0) {
                inside = false;
            }
        }
        return !inside; /* no side met: the edge is all inside or all outside */
    }
    for (i = 0u; i < 2u; i++) { /* bound: the path's two segments */
        const rmk_real *a = i == 0u ? c->p0 : c->p1;
        const rmk_real *b = i == 0u ? c->p1 : c->p2;
        rmk_index va = i == 0u ? c->v0 : c->v1;
        rmk_index vb = i == 0u ? c->v1 : c->v2;
        rmk_real d;
        rmk_real z;
        if ((i == 1u && !c->two) || has_end(s, t, va) || has_end(s, t, vb)) {
            continue; /* no second segment, or one that shares a vertex with the edge */
        }
        d = box_gap(c->lo[i], c->hi[i], elo, ehi);
        if (c->gap_only) {
            c->gap[i] = rmk_min(c->gap[i], d);
            continue;
        }
        z = zone_clear_of(g, s, d);
        c->gap[i] = rmk_min(c->gap[i], d - wide(rmk_max(z, R0)));
        if (d <= R0 && z < R0 && rmk_segments_meet(a, b, ps, pt)) {
            return false;
        }
    }
    return true;
}

/* The edges of one list against the query; false when one meets it, or
 * past RMK_BGRID_VISIT edges in all (*seen). */
static bool list_clear(rmk_bgrid *g, const rmk_mesh2 *m, rmk_index first, size_t *seen,
                       query_what *c, const rmk_real rlo[2], const rmk_real rhi[2])
{
    const rmk_real *xy = m->xy;
    const rmk_index *next = g->next;
    const rmk_index *succ = g->succ;
    rmk_index s = first;
    size_t n = *seen;
    bool ok = true;
    /* bound: RMK_BGRID_VISIT edges over all lists of one query (n) */
    while (s != RMK_NONE && ok) {
        if (n >= RMK_BGRID_VISIT) {
            ok = false;
            g->capped++;
        } else {
            rmk_index t = succ[s];
            const rmk_real *ps = &xy[2u * (size_t)s];
            const rmk_real *pt = &xy[2u * (size_t)t];
            n++;
            /* an edge outside the region can neither meet the query's
             * boxes nor have a zone that reaches them (most edges read
             * are: the box only for the others) */
            if (!segment_outside(rlo, rhi, ps, pt)) {
                rmk_real elo[2];
                rmk_real ehi[2];
                seg_box(ps, pt, elo, ehi);
                ok = edge_clear(g, c, ps, pt, s, t, elo, ehi);
            }
            s = next[s];
        }
    }
    *seen = n;
    return ok;
}

/* Every edge whose zone or box may reach the query's boxes, or a zone
 * the query's new edges may take: the region is their box widened by a
 * little more than 3 cap (the new zone and the other's, each at most
 * cap, and the other edge may have drifted cap from where it was filed:
 * it moves without being filed again only within its zone). */
static bool query(rmk_bgrid *g, const rmk_mesh2 *m, query_what *c)
{
    size_t seen = 0u;
    bool ok = true;
    rmk_real lo[2];
    rmk_real hi[2];
    rmk_real w = wide(RMK_R(3.0) * g->cap);
    lo[0] = c->lo[0][0];
    lo[1] = c->lo[0][1];
    hi[0] = c->hi[0][0];
    hi[1] = c->hi[0][1];
    if (c->q == NULL && c->two) {
        lo[0] = rmk_min(lo[0], c->lo[1][0]);
        lo[1] = rmk_min(lo[1], c->lo[1][1]);
        hi[0] = rmk_max(hi[0], c->hi[1][0]);
        hi[1] = rmk_max(hi[1], c->hi[1][1]);
    }
    lo[0] -= w;
    lo[1] -= w;
    hi[0] += w;
    hi[1] += w;
    c->gap[0] = RMK_REAL_MAX;
    c->gap[1] = RMK_REAL_MAX;
    if (g->nx > 0u) {
        size_t i0;
        size_t i1;
        size_t j0;
        size_t j1;
        size_t i;
        size_t j;
        if (!query_cells(g, lo, hi, &i0, &i1, &j0, &j1)) {
            g->capped++;
            return false;
        }
        for (j = j0; j <= j1 && ok; j++) {     /* bound: RMK_BGRID_VISIT cells in all */
            for (i = i0; i <= i1 && ok; i++) { /* bound: as above */
                ok = list_clear(g, m, g->head[j * g->nx + i], &seen, c, lo, hi);
            }
        }
    }
    if (ok) {
        ok = list_clear(g, m, g->long_head, &seen, c, lo, hi);
    }
    g->visits += seen;
    g->queries++;
    return ok;
}

/* Every field of a query set (a path without its second segment). */
static void query_init(query_what *c)
{
    unsigned i;
    c->p0 = NULL;
    c->p1 = NULL;
    c->p2 = NULL;
    c->two = false;
    c->v0 = RMK_NONE;
    c->v1 = RMK_NONE;
    c->v2 = RMK_NONE;
    c->skip = RMK_NONE;
    c->q = NULL;
    for (i = 0u; i < 2u; i++) { /* bound: 2 boxes */
        c->lo[i][0] = R0;
        c->lo[i][1] = R0;
        c->hi[i][0] = R0;
        c->hi[i][1] = R0;
        c->gap[i] = R0;
    }
    c->gap_only = false;
}

/* The path p0 p1 (and p1 p2 when two) as a query. */
static bool path_query(rmk_bgrid *g, const rmk_mesh2 *m, query_what *c, const rmk_real p0[2],
                       const rmk_real p1[2], const rmk_real p2[2], bool two, rmk_index v0,
                       rmk_index v1, rmk_index v2, rmk_index skip)
{
    query_init(c);
    seg_box(p0, p1, c->lo[0], c->hi[0]);
    if (two) {
        seg_box(p1, p2, c->lo[1], c->hi[1]);
    }
    c->p0 = p0;
    c->p1 = p1;
    c->p2 = p2;
    c->two = two;
    c->v0 = v0;
    c->v1 = v1;
    c->v2 = v2;
    c->skip = skip;
    return query(g, m, c);
}

bool rmk_bgrid_path_clear(rmk_bgrid *g, const rmk_mesh2 *m, const rmk_real p0[2],
                          const rmk_real p1[2], const rmk_real p2[2], rmk_index v0, rmk_index v1,
                          rmk_index v2, rmk_index skip)
{
    query_what c;
    return path_query(g, m, &c, p0, p1, p2, p2 != NULL, v0, v1, v2, skip);
}

bool rmk_bgrid_quad_clear(rmk_bgrid *g, const rmk_mesh2 *m, rmk_real q[4][2], rmk_index v0,
                          rmk_index v2)
{
    query_what c;
    unsigned i;
    query_init(&c);
    c.lo[0][0] = q[0][0];
    c.lo[0][1] = q[0][1];
    c.hi[0][0] = q[0][0];
    c.hi[0][1] = q[0][1];
    for (i = 1u; i < 4u; i++) { /* bound: 4 corners */
        c.lo[0][0] = rmk_min(c.lo[0][0], q[i][0]);
        c.lo[0][1] = rmk_min(c.lo[0][1], q[i][1]);
        c.hi[0][0] = rmk_max(c.hi[0][0], q[i][0]);
        c.hi[0][1] = rmk_max(c.hi[0][1], q[i][1]);
    }
    c.v0 = v0;
    c.v2 = v2;
    c.q = q;
    return query(g, m, &c);
}

void rmk_bgrid_zone_slots(rmk_bgrid *g, const rmk_mesh2 *m, size_t from, size_t to)
{
    size_t v;
    for (v = from; v < to; v++) { /* bound: to - from vertex slots */
        query_what c;
        rmk_index s = (rmk_index)v;
        rmk_index t;
        if (g->cell[v] == RMK_NONE || !boundary_succ(m, v, &t)) {
            continue;
        }
        query_init(&c);
        seg_box(&m->xy[2u * v], &m->xy[2u * (size_t)t], c.lo[0], c.hi[0]);
        c.p0 = &m->xy[2u * v];
        c.p1 = &m->xy[2u * (size_t)t];
        c.v0 = s;
        c.v1 = t;
        c.gap_only = true;
        /* 0.4 of the gap to every other edge's box: two such zones fill
         * at most 0.8 of the gap between their edges, whatever the order */
        if (query(g, m, &c) && c.gap[0] > R0) {
            g->clr[v] = rmk_min(g->cap, RMK_R(0.4) * c.gap[0]);
        } else {
            g->clr[v] = -RMK_R(1.0);
        }
    }
}

void rmk_bgrid_drop_zone(rmk_bgrid *g, rmk_index v)
{
    g->clr[v] = -RMK_R(1.0);
}

/* The zone a new edge may take: half its least gap to the other zones,
 * at most cap; none when the gap is not positive. */
static rmk_real zone_from_gap(const rmk_bgrid *g, rmk_real gap)
{
    if (!(gap > R0)) {
        return -RMK_R(1.0);
    }
    return rmk_min(g->cap, RMK_R(0.5) * gap);
}

bool rmk_bgrid_move(rmk_bgrid *g, const rmk_mesh2 *m, rmk_index v, rmk_index a, rmk_index b,
                    const rmk_real c[2])
{
    const rmk_real *p = &m->xy[2u * (size_t)v];
    rmk_real d = rmk_max(rmk_abs(c[0] - p[0]), rmk_abs(c[1] - p[1]));
    rmk_real d2 = wide(d); /* the move at most, rounding included */
    query_what q;
    if (g->clr[a] > d2 && g->clr[v] > d2) {
        /* both edges stay in their zones (each point of a moved edge is
         * within d of the old one): no other edge can meet them */
        g->clr[a] -= d2;
        g->clr[v] -= d2;
        g->free_moves++;
        return true;
    }
    if (!path_query(g, m, &q, &m->xy[2u * (size_t)a], c, &m->xy[2u * (size_t)b], true, a, RMK_NONE,
                    b, v)) {
        return false;
    }
    rmk_bgrid_file(g, a, v, &m->xy[2u * (size_t)a], c);
    rmk_bgrid_file(g, v, b, c, &m->xy[2u * (size_t)b]);
    g->clr[a] = zone_from_gap(g, q.gap[0]);
    g->clr[v] = zone_from_gap(g, q.gap[1]);
    return true;
}
