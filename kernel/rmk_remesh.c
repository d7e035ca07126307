/* rmk_remesh.c - the resumable remeshing driver (see rmk_remesh.h). */
#include "rmk_remesh.h"
#include "rmk_math.h"

#define R0 RMK_R(0.0)

/* Sweeps of vertex moves over the quad after a polish flip (flip_relax):
 * one sweep kept 1 of 20 flips on the circle, 4 sweeps raised min q on
 * five of the six CASES.md cases (docs/remesh.md); 10 gave the same. */
#define RMK_REMESH_FLIP_RELAX_SWEEPS 4u

enum {
    ST_ITER = 0,    /* start an iteration: density pass or not */
    ST_DENSITY = 1, /* a density pass is running */
    ST_FLIP = 2,    /* flip sweeps */
    ST_SMOOTH = 3,  /* a spring iteration is running */
    ST_DONE = 4,
    ST_REPAIR = 5,  /* boundary repair sweep (after the flips) */
    ST_PTOPO = 6,   /* polish: degree clean-up sweep over the vertices */
    ST_PFLIP = 7,   /* polish: quality flip sweeps */
    ST_POPT = 8,    /* polish: quality-guarded vertex moves */
    ST_PQ = 9       /* polish: the final quality sweep */
};

/* Boundary repair: an interior vertex c that the springs press against a
 * boundary edge (a, b) (triangle quality below RMK_REMESH_REPAIR_Q) takes
 * the boundary's place: the edge is split at m (projected onto phi = 0)
 * and c is collapsed into m. This is what DistMesh's re-triangulation does
 * when a node reaches the boundary, done with the two local operators. If
 * the collapse is refused the split is undone by collapsing m into a
 * (which restores the old triangles) when that is allowed. */
/* A flat ear: e = a -> b and next(e) = b -> c both on the boundary, the
 * triangle's q below RMK_REMESH_REPAIR_Q (the springs projected b onto
 * the line a c, or a vertex near a corner onto the wrong side). The
 * middle vertex b goes (into a, else into c); if b is fixed or a corner,
 * a goes into b, else c into b. One collapse at most. */
static void repair_ear(rmk_remesh *r, rmk_index e)
{
    rmk_mesh2 *m = r->mesh;
    rmk_index n = rmk_edge_next(e);
    rmk_index a = rmk_edge_org(m, e);
    rmk_index b = rmk_edge_dest(m, e);
    rmk_index c = rmk_edge_dest(m, n);
    rmk_real q = rmk_tri_quality(&m->xy[2u * (size_t)a], &m->xy[2u * (size_t)b],
                                 &m->xy[2u * (size_t)c]);
    bool done;
    if (!(q < RMK_REMESH_REPAIR_Q)) {
        return;
    }
    if ((m->vflag[b] & (RMK_VF_FIXED | RMK_VF_CORNER)) == 0u) {
        done = rmk_mesh2_collapse(m, e, RMK_COLLAPSE_DEST, NULL, NULL) == RMK_OK ||
               rmk_mesh2_collapse(m, n, RMK_COLLAPSE_ORG, NULL, NULL) == RMK_OK;
    } else {
        done = rmk_mesh2_collapse(m, e, RMK_COLLAPSE_ORG, NULL, NULL) == RMK_OK ||
               rmk_mesh2_collapse(m, n, RMK_COLLAPSE_DEST, NULL, NULL) == RMK_OK;
    }
    if (done) {
        r->report.collapses++;
        r->report.repairs++;
    }
}

static int repair_edge(rmk_remesh *r, rmk_index e)
{
    rmk_mesh2 *m = r->mesh;
    rmk_index c = m->tri[rmk_edge_prev(e)];
    rmk_index a = rmk_edge_org(m, e);
    rmk_index b = rmk_edge_dest(m, e);
    rmk_index mid;
    rmk_real q;
    int st;
    if (m->adj[rmk_edge_next(e)] == RMK_NONE) {
        repair_ear(r, e);
        return RMK_OK;
    }
    if ((m->vflag[c] & (RMK_VF_BOUNDARY | RMK_VF_FIXED | RMK_VF_CORNER)) != 0u) {
        return RMK_OK;
    }
    q = rmk_tri_quality(&m->xy[2u * (size_t)a], &m->xy[2u * (size_t)b], &m->xy[2u * (size_t)c]);
    if (!(q < RMK_REMESH_REPAIR_Q)) {
        return RMK_OK;
    }
    st = rmk_mesh2_split(m, e, r->prm.sdf, &mid, NULL);
    if (st != RMK_OK) {
        return RMK_OK; /* refused or full: leave it */
    }
    r->report.splits++;
    /* e now runs a -> mid in (a, mid, c); next(e) runs mid -> c. */
    st = rmk_mesh2_collapse(m, rmk_edge_next(e), RMK_COLLAPSE_DEST, NULL, NULL);
    if (st == RMK_OK) {
        r->report.collapses++;
        r->report.repairs++;
        return RMK_OK;
    }
    if (rmk_mesh2_collapse(m, e, RMK_COLLAPSE_DEST, NULL, NULL) == RMK_OK) {
        r->report.splits--;
    }
    return RMK_OK;
}

/* Is the angle at c between c -> a and c -> b certainly below 90 degrees
 * (the dot product positive by far more than its rounding error)? */
static bool acute_at(const rmk_real *c, const rmk_real *a, const rmk_real *b)
{
    rmk_real ax = a[0] - c[0];
    rmk_real ay = a[1] - c[1];
    rmk_real bx = b[0] - c[0];
    rmk_real by = b[1] - c[1];
    return ax * bx + ay * by > RMK_R(1e-4) * (ax * ax + ay * ay + bx * bx + by * by);
}

/* Can the Delaunay rule not want interior edge e = (a, b) of (a, b, c) |
 * (b, a, d)? If both angles opposite the edge are acute, their sum is
 * below 180 degrees and d is strictly outside the circle through a, b, c,
 * so rmk_incircle_certain cannot answer +1: the same decision as
 * rmk_mesh2_flip_if(RMK_FLIP_DELAUNAY), from two dot products. Most edges
 * of a near-equilateral mesh end here (the flip sweeps were a third of a
 * large remesh). */
static bool delaunay_kept(const rmk_mesh2 *m, rmk_index e)
{
    const rmk_real *a = &m->xy[2u * (size_t)rmk_edge_org(m, e)];
    const rmk_real *b = &m->xy[2u * (size_t)rmk_edge_dest(m, e)];
    const rmk_real *c = &m->xy[2u * (size_t)m->tri[rmk_edge_prev(e)]];
    const rmk_real *d = &m->xy[2u * (size_t)m->tri[rmk_edge_prev(m->adj[e])]];
    return acute_at(c, a, b) && acute_at(d, a, b);
}

/* The size at the midpoint of (a, b); false for a bad size. */
static bool bfix_size(const rmk_remesh *r, rmk_index a, rmk_index b, rmk_real *h)
{
    const rmk_mesh2 *m = r->mesh;
    rmk_real v;
    if (r->prm.size.fn == NULL) {
        v = (m->h[a] + m->h[b]) * RMK_R(0.5);
    } else {
        rmk_real p[2];
        p[0] = (m->xy[2u * (size_t)a] + m->xy[2u * (size_t)b]) * RMK_R(0.5);
        p[1] = (m->xy[2u * (size_t)a + 1u] + m->xy[2u * (size_t)b + 1u]) * RMK_R(0.5);
        v = r->prm.size.fn(p, r->prm.size.ctx);
    }
    *h = v;
    return rmk_isfinite(v) && v > R0;
}

/* l / h of half-edge e; < 0 for a bad size. */
static rmk_real bfix_ratio(const rmk_remesh *r, rmk_index e)
{
    const rmk_mesh2 *m = r->mesh;
    rmk_index a = rmk_edge_org(m, e);
    rmk_index b = rmk_edge_dest(m, e);
    rmk_real dx = m->xy[2u * (size_t)b] - m->xy[2u * (size_t)a];
    rmk_real dy = m->xy[2u * (size_t)b + 1u] - m->xy[2u * (size_t)a + 1u];
    rmk_real h;
    if (!bfix_size(r, a, b, &h)) {
        return RMK_R(-1.0);
    }
    return rmk_sqrt(dx * dx + dy * dy) / h;
}

/* Boundary count correction (once, when the density phase has ended):
 * rho = the mean l / h of the interior edges; the boundary would want
 * n* = sum over the boundary edges of l / (rho h) vertices; if it has
 * more than RMK_REMESH_BFIX_EXCESS n*, a share (1 - n* / nb) of its
 * removable vertices (not fixed, not corner) goes, spread by an
 * accumulator over the boundary half-edges in slot order: vertex b of the
 * boundary edge a -> b -> c is collapsed into a when the accumulator
 * reaches 1 and neither edge is already longer than
 * RMK_REMESH_BFIX_LONG rho h (a neighbour has gone). The springs then
 * spread the rest along the boundary. Two sweeps over the half-edges
 * (charged 6 nt units), at most one collapse per boundary half-edge. */
static void boundary_fix(rmk_remesh *r)
{
    rmk_mesh2 *m = r->mesh;
    size_t n = 3u * (size_t)m->nt;
    size_t e;
    rmk_real sum_i = R0;
    rmk_real sum_b = R0;
    size_t ni = 0u;
    size_t nb = 0u;
    rmk_real rho;
    rmk_real share;
    rmk_real acc = R0;
    for (e = 0u; e < n; e++) { /* bound: 3 nt half-edge slots */
        rmk_index he = (rmk_index)e;
        rmk_real q;
        if (!rmk_mesh2_triangle_live(m, rmk_edge_tri(he))) {
            continue;
        }
        if (m->adj[he] != RMK_NONE && he > m->adj[he]) {
            continue;
        }
        q = bfix_ratio(r, he);
        if (q < R0) {
            return; /* a bad size: leave it to the springs to report */
        }
        if (m->adj[he] == RMK_NONE) {
            sum_b += q;
            nb++;
        } else {
            sum_i += q;
            ni++;
        }
    }
    if (ni == 0u || nb == 0u) {
        return;
    }
    rho = sum_i / (rmk_real)ni;
    if (!(rho > R0) || !((rmk_real)nb > RMK_REMESH_BFIX_EXCESS * (sum_b / rho))) {
        return;
    }
    share = RMK_R(1.0) - (sum_b / rho) / (rmk_real)nb;
    for (e = 0u; e < n; e++) { /* 3 nt half-edge slots, one collapse each at most */
        rmk_index he = (rmk_index)e;
        rmk_index b;
        rmk_index out;
        rmk_index kept = RMK_NONE;
        rmk_real q1;
        rmk_real q2;
        if (!rmk_mesh2_triangle_live(m, rmk_edge_tri(he)) || m->adj[he] != RMK_NONE) {
            continue;
        }
        b = rmk_edge_dest(m, he);
        if ((m->vflag[b] & (RMK_VF_FIXED | RMK_VF_CORNER)) != 0u) {
            continue;
        }
        acc += share;
        if (acc < RMK_R(1.0)) {
            continue;
        }
        out = m->vtri[b];
        q1 = bfix_ratio(r, he);
        q2 = bfix_ratio(r, out);
        if (q1 < R0 || q2 < R0 || q1 > RMK_REMESH_BFIX_LONG * rho ||
            q2 > RMK_REMESH_BFIX_LONG * rho) {
            continue;
        }
        if (rmk_mesh2_collapse(m, he, RMK_COLLAPSE_DEST, &kept, NULL) == RMK_OK ||
            rmk_mesh2_collapse(m, out, RMK_COLLAPSE_ORG, &kept, NULL) == RMK_OK) {
            bool moved = false;
            (void)rmk_smooth_vertex_opt(m, r->prm.sdf, kept, &moved);
            r->report.collapses++;
            r->report.repairs++;
            acc -= RMK_R(1.0);
        }
    }
}

/* min q and sum of q over the triangles of v's fan (at most
 * RMK_OPS_MAX_DEGREE; a longer fan counts as q = 0). */
static void fan_q(const rmk_mesh2 *m, rmk_index v, rmk_real *qmin, rmk_real *qsum)
{
    rmk_index e0 = m->vtri[v];
    rmk_index e = e0;
    unsigned k;
    for (k = 0u; k < RMK_OPS_MAX_DEGREE; k++) { /* bound: RMK_OPS_MAX_DEGREE triangles */
        const rmk_index *c = &m->tri[3u * (size_t)rmk_edge_tri(e)];
        rmk_real q = rmk_tri_quality(&m->xy[2u * (size_t)c[0]], &m->xy[2u * (size_t)c[1]],
                                     &m->xy[2u * (size_t)c[2]]);
        *qmin = rmk_min(*qmin, q);
        *qsum += q;
        e = rmk_edge_turn_ccw(m, e);
        if (e == RMK_NONE || e == e0) {
            return;
        }
    }
    *qmin = R0;
}

/* The polish's dirty marks (one byte per vertex slot, taken from the
 * arena when the polish starts, inside RMK_REMESH_BYTES: the density
 * pass's room is free then). A vertex move or a flip is decided from the
 * positions and the fans near it only, so one that was refused stays
 * refused until something there changes: a vertex is tried again only if
 * it or a neighbour moved or its fan changed since its last try
 * (DIRTY_OPT), an edge only if a vertex of its quad changed since the start
 * of the previous flip pass (DIRTY_FLIP_A; DIRTY_FLIP_B collects the
 * changes for the next pass). The polish then does the same operations as
 * full sweeps, without the tries that cannot succeed. No buffer: every
 * test says "dirty". */
#define DIRTY_OPT 1u
#define DIRTY_FLIP_A 2u
#define DIRTY_FLIP_B 4u
#define DIRTY_FLIPS (DIRTY_FLIP_A | DIRTY_FLIP_B)
#define DIRTY_ALL (DIRTY_OPT | DIRTY_FLIPS)

static void mark(rmk_remesh *r, rmk_index v, unsigned bits)
{
    if (r->dirty != NULL) {
        r->dirty[v] = (uint8_t)(r->dirty[v] | bits);
    }
}

/* v and its neighbours (at most RMK_OPS_MAX_DEGREE + 1). */
static void mark_star(rmk_remesh *r, rmk_index v, unsigned bits)
{
    const rmk_mesh2 *m = r->mesh;
    rmk_index e0 = m->vtri[v];
    rmk_index e = e0;
    unsigned k;
    if (r->dirty == NULL) {
        return;
    }
    mark(r, v, bits);
    for (k = 0u; k < RMK_OPS_MAX_DEGREE; k++) { /* bound: RMK_OPS_MAX_DEGREE triangles */
        rmk_index next = rmk_edge_turn_ccw(m, e);
        mark(r, rmk_edge_dest(m, e), bits);
        if (next == RMK_NONE) {
            mark(r, m->tri[rmk_edge_prev(e)], bits); /* a boundary fan's last neighbour */
            return;
        }
        if (next == e0) {
            return;
        }
        e = next;
    }
}

/* The four vertices of interior edge e's quad. */
static void quad_of(const rmk_mesh2 *m, rmk_index e, rmk_index q4[4])
{
    q4[0] = m->tri[rmk_edge_prev(e)];
    q4[1] = m->tri[rmk_edge_prev(m->adj[e])];
    q4[2] = rmk_edge_org(m, e);
    q4[3] = rmk_edge_dest(m, e);
}

static void mark_quad(rmk_remesh *r, rmk_index e, unsigned bits)
{
    rmk_index q4[4];
    unsigned k;
    quad_of(r->mesh, e, q4);
    for (k = 0u; k < 4u; k++) { /* bound: 4 vertices */
        mark(r, q4[k], bits);
    }
}

static bool quad_dirty(const rmk_remesh *r, rmk_index e)
{
    rmk_index q4[4];
    unsigned k;
    if (r->dirty == NULL) {
        return true;
    }
    quad_of(r->mesh, e, q4);
    for (k = 0u; k < 4u; k++) { /* bound: 4 vertices */
        if ((r->dirty[q4[k]] & DIRTY_FLIP_A) != 0u) {
            return true;
        }
    }
    return false;
}

/* Is v dirty for `bit`? Clears it (v is tried now). */
static bool dirty_take(rmk_remesh *r, rmk_index v, unsigned bit)
{
    bool d;
    if (r->dirty == NULL) {
        return true;
    }
    d = (r->dirty[v] & bit) != 0u;
    r->dirty[v] = (uint8_t)(r->dirty[v] & ~bit);
    return d;
}

/* The start of a flip pass: A = the changes since the last pass started. */
static void dirty_next_pass(rmk_remesh *r)
{
    size_t v;
    if (r->dirty == NULL) {
        return;
    }
    for (v = 0u; v < (size_t)r->mesh->nv; v++) { /* bound: nv vertex slots */
        unsigned d = r->dirty[v];
        d = (d & DIRTY_OPT) | ((d & DIRTY_FLIP_B) != 0u ? DIRTY_FLIP_A : 0u);
        r->dirty[v] = (uint8_t)d;
    }
}

static void dirty_take_buffer(rmk_remesh *r)
{
    size_t v;
    size_t n = (size_t)r->mesh->max_vertices;
    r->dirty_mark = rmk_arena_mark(r->arena);
    r->dirty = (uint8_t *)rmk_arena_alloc(r->arena, RMK_ARENA_ARRAY_BYTES(n, 1u), RMK_ARENA_ALIGN);
    if (r->dirty == NULL) {
        return; /* polish without marks: full sweeps */
    }
    for (v = 0u; v < n; v++) { /* bound: max_vertices slots */
        r->dirty[v] = (uint8_t)DIRTY_ALL;
    }
}

static void dirty_release(rmk_remesh *r)
{
    if (r->dirty != NULL) {
        (void)rmk_arena_rollback(r->arena, r->dirty_mark);
        r->dirty = NULL;
    }
}

/* Polish clean-up of vertex v: an interior vertex (not fixed) with only
 * three triangles is collapsed into one of its neighbours (the three
 * triangles become one); the first of its edges whose collapse the
 * operator allows. Returns whether it collapsed. */
static bool polish_vertex(rmk_remesh *r, rmk_index v)
{
    rmk_mesh2 *m = r->mesh;
    rmk_index e0;
    rmk_index e;
    rmk_index fan[3];
    unsigned n = 0u;
    unsigned k;
    if (!rmk_mesh2_vertex_live(m, v) ||
        (m->vflag[v] & (RMK_VF_BOUNDARY | RMK_VF_FIXED | RMK_VF_CORNER)) != 0u) {
        return false;
    }
    e0 = m->vtri[v];
    e = e0;
    for (k = 0u; k < 4u; k++) { /* bound: 4; a degree-3 fan closes after 3 turns */
        if (n >= 3u) {
            return false; /* degree 4 or more */
        }
        fan[n++] = e;
        e = rmk_edge_turn_ccw(m, e);
        if (e == RMK_NONE) {
            return false;
        }
        if (e == e0) {
            break;
        }
    }
    if (e != e0 || n != 3u) {
        return false;
    }
    {
        /* the three triangles become the one of v's neighbours: only if
         * that one is no worse than the worst of them (min q never drops) */
        rmk_real qmin = RMK_R(1.0);
        rmk_real qsum = R0;
        rmk_real qn;
        fan_q(m, v, &qmin, &qsum);
        qn = rmk_tri_quality(&m->xy[2u * (size_t)rmk_edge_dest(m, fan[0])],
                             &m->xy[2u * (size_t)rmk_edge_dest(m, fan[1])],
                             &m->xy[2u * (size_t)rmk_edge_dest(m, fan[2])]);
        if (qn < qmin) {
            return false;
        }
    }
    for (k = 0u; k < 3u; k++) { /* bound: the 3 edges of the fan */
        rmk_index kept = RMK_NONE;
        if (rmk_mesh2_collapse(m, fan[k], RMK_COLLAPSE_ORG, &kept, NULL) == RMK_OK) {
            r->report.collapses++;
            if (kept != RMK_NONE) {
                mark_star(r, kept, DIRTY_ALL);
            }
            return true;
        }
    }
    return false;
}

/* The quality of the fans of the four vertices of a flip's quad. A
 * triangle with several of them counts once per fan: the weights do not
 * change with the flip or the moves, so the sums before and after compare. */
static void quad_q(const rmk_mesh2 *m, const rmk_index q4[4], rmk_real *qmin, rmk_real *qsum)
{
    unsigned k;
    *qmin = RMK_R(1.0);
    *qsum = R0;
    for (k = 0u; k < 4u; k++) { /* bound: 4 vertices */
        fan_q(m, q4[k], qmin, qsum);
    }
}

/* Polish: flip the interior edge e = (a -> b) of (a, b, c) | (b, a, d) to
 * (c, d) and move c, d, a, b once each by rmk_smooth_vertex_opt; kept iff
 * the four fans' min q rose (or stayed and their sum of q rose), else
 * undone exactly (positions restored, the edge flipped back). A flip the
 * quality rule refuses on the old positions can pay off once the vertices
 * move: a boundary vertex with one or two triangles (angles near 90 degrees
 * at best) gets one more. Returns whether it was kept. O(RMK_OPS_MAX_DEGREE)
 * work: 4 moves, 8 fan walks, 2 flips. */
static bool flip_relax(rmk_remesh *r, rmk_index e)
{
    rmk_mesh2 *m = r->mesh;
    rmk_index q4[4];
    rmk_real save[8];
    rmk_real min0;
    rmk_real sum0;
    rmk_real min1;
    rmk_real sum1;
    unsigned k;
    rmk_index o = m->adj[e];
    if (o == RMK_NONE) {
        return false;
    }
    quad_of(m, e, q4); /* c, d, a, b */
    quad_q(m, q4, &min0, &sum0);
    for (k = 0u; k < 4u; k++) { /* bound: 4 vertices */
        save[2u * (size_t)k] = m->xy[2u * (size_t)q4[k]];
        save[2u * (size_t)k + 1u] = m->xy[2u * (size_t)q4[k] + 1u];
    }
    if (rmk_mesh2_flip(m, e, NULL) != RMK_OK) {
        return false;
    }
    for (k = 0u; k < 4u * RMK_REMESH_FLIP_RELAX_SWEEPS; k++) { /* bound: 4 vertices x SWEEPS */
        bool moved = false;
        (void)rmk_smooth_vertex_opt(m, r->prm.sdf, q4[k % 4u], &moved);
    }
    quad_q(m, q4, &min1, &sum1);
    for (k = 0u; k < 4u; k++) { /* bound: 4 vertices; kept or undone, the polish looks again */
        mark_star(r, q4[k], DIRTY_ALL);
    }
    if (min1 > min0 || (!(min1 < min0) && sum1 > sum0)) {
        r->report.flips++;
        return true;
    }
    /* The flipped edge at the old positions was valid (the flip was made
     * there), so restoring them and flipping e (now d -> c) back restores
     * the old triangles. */
    for (k = 0u; k < 4u; k++) { /* bound: 4 vertices */
        m->xy[2u * (size_t)q4[k]] = save[2u * (size_t)k];
        m->xy[2u * (size_t)q4[k] + 1u] = save[2u * (size_t)k + 1u];
    }
    (void)rmk_mesh2_flip(m, e, NULL);
    return false;
}

/* Polish of a boundary vertex v with one or two triangles: flip_relax on
 * the interior edges opposite v (its link), the first that is kept. */
static bool polish_boundary(rmk_remesh *r, rmk_index v)
{
    rmk_mesh2 *m = r->mesh;
    rmk_index e0;
    rmk_index e1;
    if (!rmk_mesh2_vertex_live(m, v) || (m->vflag[v] & RMK_VF_BOUNDARY) == 0u) {
        return false;
    }
    e0 = m->vtri[v];
    e1 = rmk_edge_turn_ccw(m, e0);
    if (e1 != RMK_NONE && rmk_edge_turn_ccw(m, e1) != RMK_NONE) {
        return false; /* three triangles or more */
    }
    if (flip_relax(r, rmk_edge_next(e0))) {
        return true;
    }
    return e1 != RMK_NONE && flip_relax(r, rmk_edge_next(e1));
}

int rmk_remesh_defaults(rmk_remesh_params *prm, const rmk_sdf *sdf)
{
    if (prm == NULL) {
        return RMK_E_ARG;
    }
    prm->sdf = sdf;
    prm->size.fn = NULL;
    prm->size.ctx = NULL;
    prm->max_iter = 200u;
    prm->dptol = RMK_R(1e-3);
    prm->density_every = 4u;
    prm->density_until = 40u;
    prm->alpha = RMK_DENSITY_ALPHA;
    prm->beta = RMK_REMESH_BETA;
    prm->flip_passes = 8u;
    prm->flip_rule = RMK_FLIP_DELAUNAY;
    prm->flip_margin = RMK_R(0.01);
    prm->q_min_goal = R0;
    prm->q_mean_goal = R0;
    prm->fscale = RMK_SMOOTH_FSCALE;
    prm->dt = RMK_SMOOTH_DT;
    prm->halvings = RMK_SMOOTH_HALVINGS;
    prm->polish_rounds = RMK_REMESH_POLISH_ROUNDS;
    return RMK_OK;
}

const char *rmk_remesh_stop_str(rmk_remesh_stop stop)
{
    switch (stop) {
    case RMK_REMESH_RUNNING: return "running";
    case RMK_REMESH_CONVERGED: return "converged";
    case RMK_REMESH_SETTLED: return "settled below the quality goal";
    case RMK_REMESH_ITER_CAP: return "iteration cap";
    default: return "unknown";
    }
}

static bool params_ok(const rmk_remesh_params *p)
{
    return p->max_iter >= 1u && rmk_isfinite(p->dptol) && p->dptol > R0 &&
           p->density_every >= 1u && p->flip_passes >= 1u &&
           (p->flip_rule == RMK_FLIP_DELAUNAY || p->flip_rule == RMK_FLIP_QUALITY) &&
           rmk_isfinite(p->flip_margin) && p->flip_margin >= R0 &&
           rmk_isfinite(p->q_min_goal) && rmk_isfinite(p->q_mean_goal) &&
           (p->sdf == NULL || p->sdf->phi != NULL);
}

static void report_copy(rmk_remesh_report *d, const rmk_remesh_report *s)
{
    d->stop = s->stop;
    d->iterations = s->iterations;
    d->density_passes = s->density_passes;
    d->splits = s->splits;
    d->collapses = s->collapses;
    d->flips = s->flips;
    d->held = s->held;
    d->shortened = s->shortened;
    d->units = s->units;
    d->capacity_full = s->capacity_full;
    d->max_move = s->max_move;
    d->min_q = s->min_q;
    d->mean_q = s->mean_q;
    d->index = s->index;
    d->repairs = s->repairs;
    d->polish_moves = s->polish_moves;
}

int rmk_remesh_init(rmk_remesh *r, rmk_mesh2 *mesh, rmk_arena *arena,
                    const rmk_remesh_params *prm)
{
    rmk_smooth_params sp;
    size_t v;
    int st;
    if (r == NULL || mesh == NULL || arena == NULL || prm == NULL || !params_ok(prm)) {
        return RMK_E_ARG;
    }
    st = rmk_density_defaults(&r->dopt);
    if (st != RMK_OK) {
        return st;
    }
    r->dopt.alpha = prm->alpha;
    r->dopt.beta = prm->beta;
    r->dopt.size.fn = prm->size.fn;
    r->dopt.size.ctx = prm->size.ctx;
    r->dopt.sdf = prm->sdf;
    r->dopt.max_candidates = 0u;
    r->dopt.max_visits = 0u;
    if (!(rmk_isfinite(prm->alpha) && rmk_isfinite(prm->beta) && prm->beta > R0 &&
          prm->alpha >= RMK_R(2.0) * prm->beta)) {
        return RMK_E_ARG;
    }
    {
        rmk_mesh2_check_report crep;
        if (rmk_mesh2_check(mesh, &crep) != RMK_OK) {
            /* A NaN or infinite size or coordinate is bad input, not a broken mesh. */
            return crep.fault == RMK_MF_NONFINITE ? RMK_E_NONFINITE : RMK_E_INVALID;
        }
    }
    if (prm->size.fn == NULL) {
        for (v = 0u; v < (size_t)mesh->nv; v++) { /* bound: nv vertex slots */
            rmk_real h = mesh->h[v];
            if (!rmk_mesh2_vertex_live(mesh, (rmk_index)v)) {
                continue;
            }
            if (!rmk_isfinite(h)) {
                return RMK_E_NONFINITE;
            }
            if (!(h > R0)) {
                return RMK_E_HRANGE;
            }
        }
    }
    if (rmk_arena_left(arena) < RMK_REMESH_BYTES(mesh->max_vertices, mesh->max_triangles)) {
        return RMK_E_NOMEM;
    }
    st = rmk_smooth_defaults(&sp);
    if (st != RMK_OK) {
        return st;
    }
    sp.fscale = prm->fscale;
    sp.dt = prm->dt;
    sp.halvings = prm->halvings;
    sp.size.fn = prm->size.fn;
    sp.size.ctx = prm->size.ctx;
    sp.sdf = prm->sdf;
    st = rmk_smooth_begin(&r->smooth, mesh, arena, &sp);
    if (st != RMK_OK) {
        return st;
    }
    r->mesh = mesh;
    r->arena = arena;
    r->prm.sdf = prm->sdf;
    r->prm.size.fn = prm->size.fn;
    r->prm.size.ctx = prm->size.ctx;
    r->prm.max_iter = prm->max_iter;
    r->prm.dptol = prm->dptol;
    r->prm.density_every = prm->density_every;
    r->prm.density_until = prm->density_until;
    r->prm.alpha = prm->alpha;
    r->prm.beta = prm->beta;
    r->prm.flip_passes = prm->flip_passes;
    r->prm.flip_rule = prm->flip_rule;
    r->prm.flip_margin = prm->flip_margin;
    r->prm.q_min_goal = prm->q_min_goal;
    r->prm.q_mean_goal = prm->q_mean_goal;
    r->prm.fscale = prm->fscale;
    r->prm.dt = prm->dt;
    r->prm.halvings = prm->halvings;
    r->prm.polish_rounds = prm->polish_rounds;
    r->polish_round = 0u;
    r->dirty = NULL;
    r->dirty_mark = 0u;
    r->moved_acc = RMK_REMESH_FLIP_TTOL; /* the first iteration sweeps */
    r->stall_q = RMK_R(-1.0);
    r->stop_why = RMK_REMESH_RUNNING;
    r->stall_min = R0;
    r->bfix_done = false;
    r->sum_q = R0;
    r->nq = 0u;
    r->stage = ST_ITER;
    r->error = RMK_OK;
    r->density_on = prm->density_until > 0u;
    r->dens_active = false;
    r->flip_cursor = 0u;
    r->flip_pass = 0u;
    r->flips_in_pass = 0u;
    r->report.stop = RMK_REMESH_RUNNING;
    r->report.iterations = 0u;
    r->report.density_passes = 0u;
    r->report.splits = 0u;
    r->report.collapses = 0u;
    r->report.flips = 0u;
    r->report.held = 0u;
    r->report.shortened = 0u;
    r->report.units = 0u;
    r->report.capacity_full = false;
    r->report.max_move = R0;
    r->report.min_q = R0;
    r->report.mean_q = R0;
    r->report.index = 0u;
    r->report.repairs = 0u;
    r->report.polish_moves = 0u;
    return RMK_OK;
}

/* Starts a spring iteration (lagged: no edge changed since the last one).
 * q is measured only when something reads it: a quality goal, the stall
 * check (every RMK_REMESH_STALL_EVERY iterations) or the last iteration. */
static int smooth_start(rmk_remesh *r, bool lagged)
{
    size_t next = r->report.iterations + 1u;
    int st = lagged ? rmk_smooth_restart_lagged(&r->smooth) : rmk_smooth_restart(&r->smooth);
    if (st == RMK_OK && !(r->prm.q_min_goal > R0) && !(r->prm.q_mean_goal > R0) &&
        next % RMK_REMESH_STALL_EVERY != 0u && next < r->prm.max_iter) {
        st = rmk_smooth_skip_quality(&r->smooth);
    }
    r->stage = ST_SMOOTH;
    return st;
}

/* The driver has stopped: polish, if asked for, then done. */
static void stop_now(rmk_remesh *r)
{
    r->flip_cursor = 0u;
    r->polish_round = 0u;
    r->sum_q = R0;
    r->nq = 0u;
    r->stage = r->prm.polish_rounds > 0u ? ST_PTOPO : ST_PQ; /* PQ: q of the result */
    if (r->prm.polish_rounds > 0u) {
        dirty_take_buffer(r);
    }
}

/* The decision after a completed spring iteration. */
static void after_iteration(rmk_remesh *r, const rmk_smooth_report *sr)
{
    rmk_remesh_report *rep = &r->report;
    bool stalled = false;
    rep->iterations++;
    rep->held += sr->held;
    rep->shortened += sr->shortened;
    rep->max_move = sr->max_move;
    if (sr->triangles > 0u) {
        rep->min_q = sr->min_q;
        rep->mean_q = sr->mean_q;
    }
    r->moved_acc += sr->max_moved + sr->max_boundary;
    if (rep->iterations >= r->prm.density_until) {
        r->density_on = false;
    }
    if (!r->density_on && rep->iterations % RMK_REMESH_STALL_EVERY == 0u &&
        rep->iterations + RMK_REMESH_STALL_EVERY >= RMK_REMESH_STALL_FROM) {
        stalled = r->stall_q >= R0 && sr->mean_q - r->stall_q < RMK_REMESH_STALL_GAIN &&
                  sr->min_q - r->stall_min < RMK_REMESH_STALL_MIN_GAIN;
        r->stall_q = sr->mean_q;
        r->stall_min = sr->min_q;
    }
    if (!r->density_on && (stalled || (sr->max_move < r->prm.dptol &&
                                       sr->max_boundary < r->prm.dptol))) {
        /* with a goal, q is measured every iteration (smooth_start) */
        bool good = rep->min_q >= r->prm.q_min_goal && rep->mean_q >= r->prm.q_mean_goal;
        r->stop_why = good ? RMK_REMESH_CONVERGED : RMK_REMESH_SETTLED;
        stop_now(r);
    } else if (rep->iterations >= r->prm.max_iter) {
        r->stop_why = RMK_REMESH_ITER_CAP;
        stop_now(r);
    } else {
        r->stage = ST_ITER;
    }
}

/* The end of a density pass: count, decide whether the density phase goes on. */
static int density_finish(rmk_remesh *r, const rmk_density_report *dr)
{
    int st = rmk_density_end(&r->dens, r->arena);
    r->dens_active = false;
    r->report.density_passes++;
    r->report.splits += dr->splits;
    r->report.collapses += dr->collapses;
    if (dr->capacity_full) {
        r->report.capacity_full = true;
    }
    if (dr->splits + dr->collapses == 0u) {
        r->density_on = false;
    }
    r->stage = ST_FLIP;
    r->flip_cursor = 0u;
    r->flip_pass = 0u;
    r->flips_in_pass = 0u;
    return st;
}

int rmk_remesh_step(rmk_remesh *r, size_t budget, rmk_remesh_report *report)
{
    size_t used = 0u;
    int st = RMK_OK;
    if (r == NULL || r->mesh == NULL) {
        return RMK_E_ARG;
    }
    if (r->error != RMK_OK) {
        st = r->error;
    }
    /* Each round spends at least one unit or moves to the next stage; the
     * stages of one iteration are finite (bounded passes and sweeps), and
     * the iterations are capped by max_iter. */
    while (st == RMK_OK && r->stage != ST_DONE && used < budget) {
        rmk_mesh2 *m = r->mesh;
        switch (r->stage) {
        case ST_ITER:
            if (r->density_on && r->report.iterations % r->prm.density_every == 0u) {
                st = rmk_density_begin(&r->dens, m, r->arena, &r->dopt);
                if (st != RMK_OK) {
                    r->report.index = r->dens.report.index;
                    break;
                }
                r->dens_active = true;
                used += 6u * (size_t)m->nt; /* the candidate listing */
                r->stage = ST_DENSITY;
            } else if (!r->density_on && !r->bfix_done) {
                r->bfix_done = true;
                boundary_fix(r);
                used += 6u * (size_t)m->nt;
                r->moved_acc = RMK_REMESH_FLIP_TTOL; /* sweep the flips now */
            } else if (r->moved_acc < RMK_REMESH_FLIP_TTOL) {
                st = smooth_start(r, true); /* no edge has changed since the last one */
            } else {
                r->stage = ST_FLIP;
                r->flip_cursor = 0u;
                r->flip_pass = 0u;
                r->flips_in_pass = 0u;
            }
            break;
        case ST_DENSITY: {
            rmk_density_report dr;
            size_t before = r->dens.report.visited;
            int phase0 = r->dens.phase;
            int dst = rmk_density_step(&r->dens, budget - used, &dr);
            used += dr.visited - before;
            if (r->dens.phase != phase0 && phase0 == 0) {
                used += 6u * (size_t)m->nt; /* the collapse listing */
            }
            if (dst == RMK_OK) {
                st = density_finish(r, &dr);
            } else if (dst != RMK_E_BUDGET) {
                r->report.index = dr.index;
                (void)rmk_density_end(&r->dens, r->arena);
                r->dens_active = false;
                st = dst;
            }
            break;
        }
        case ST_FLIP:
            if (r->flip_cursor == 0u) {
                r->moved_acc = R0;
            }
            if (r->flip_cursor < 3u * (size_t)m->nt) {
                rmk_index e = (rmk_index)r->flip_cursor;
                bool flipped = false;
                r->flip_cursor++;
                used++;
                if (rmk_mesh2_triangle_live(m, rmk_edge_tri(e)) && m->adj[e] != RMK_NONE &&
                    e < m->adj[e] &&
                    !(r->prm.flip_rule == RMK_FLIP_DELAUNAY && delaunay_kept(m, e))) {
                    st = rmk_mesh2_flip_if(m, e, r->prm.flip_rule, r->prm.flip_margin,
                                           &flipped, NULL);
                    if (flipped) {
                        r->flips_in_pass++;
                        r->report.flips++;
                    }
                }
            } else {
                r->flip_pass++;
                if (r->flips_in_pass == 0u || r->flip_pass >= r->prm.flip_passes) {
                    r->stage = ST_REPAIR;
                    r->flip_cursor = 0u;
                } else {
                    r->flip_cursor = 0u;
                    r->flips_in_pass = 0u;
                }
            }
            break;
        case ST_REPAIR:
            if (r->flip_cursor < 3u * (size_t)m->nt) {
                rmk_index e = (rmk_index)r->flip_cursor;
                r->flip_cursor++;
                used++;
                if (r->prm.sdf != NULL && rmk_mesh2_triangle_live(m, rmk_edge_tri(e)) &&
                    m->adj[e] == RMK_NONE) {
                    st = repair_edge(r, e);
                }
            } else {
                st = smooth_start(r, false);
            }
            break;
        case ST_SMOOTH: {
            rmk_smooth_report sr;
            size_t before = r->smooth.report.units;
            int sst = rmk_smooth_step(&r->smooth, budget - used, &sr);
            used += sr.units - before;
            if (sst == RMK_OK) {
                after_iteration(r, &sr);
            } else if (sst != RMK_E_BUDGET) {
                r->report.index = sr.index;
                st = sst;
            }
            break;
        }
        case ST_PTOPO:
            if (r->flip_cursor < (size_t)m->nv) {
                rmk_index v = (rmk_index)r->flip_cursor;
                r->flip_cursor++;
                used++;
                if (!polish_vertex(r, v)) {
                    (void)polish_boundary(r, v);
                }
            } else {
                r->stage = ST_PFLIP;
                r->flip_cursor = 0u;
                r->flip_pass = 0u;
                r->flips_in_pass = 0u;
            }
            break;
        case ST_PFLIP:
            if (r->flip_cursor < 3u * (size_t)m->nt) {
                rmk_index e = (rmk_index)r->flip_cursor;
                bool flipped = false;
                r->flip_cursor++;
                used++;
                if (r->flip_cursor == 1u) {
                    dirty_next_pass(r);
                }
                if (rmk_mesh2_triangle_live(m, rmk_edge_tri(e)) && m->adj[e] != RMK_NONE &&
                    e < m->adj[e] && quad_dirty(r, e)) {
                    st = rmk_mesh2_flip_if(m, e, RMK_FLIP_QUALITY, r->prm.flip_margin,
                                           &flipped, NULL);
                    if (flipped) {
                        r->flips_in_pass++;
                        r->report.flips++;
                        mark_quad(r, e, DIRTY_OPT | DIRTY_FLIPS);
                    }
                }
            } else {
                r->flip_pass++;
                r->flip_cursor = 0u;
                if (r->flips_in_pass == 0u || r->flip_pass >= r->prm.flip_passes) {
                    r->stage = ST_POPT;
                }
                r->flips_in_pass = 0u;
            }
            break;
        case ST_POPT:
            if (r->flip_cursor < (size_t)m->nv) {
                rmk_index v = (rmk_index)r->flip_cursor;
                bool moved = false;
                r->flip_cursor++;
                used++;
                if (rmk_mesh2_vertex_live(m, v) && dirty_take(r, v, DIRTY_OPT)) {
                    st = rmk_smooth_vertex_opt(m, r->prm.sdf, v, &moved);
                    if (moved) {
                        r->report.polish_moves++;
                        mark_star(r, v, DIRTY_OPT);
                        mark(r, v, DIRTY_FLIPS);
                    }
                }
            } else {
                r->polish_round++;
                r->flip_cursor = 0u;
                if (r->polish_round >= r->prm.polish_rounds) {
                    r->stage = ST_PQ;
                    r->sum_q = R0;
                    r->nq = 0u;
                } else {
                    r->stage = ST_PTOPO;
                }
            }
            break;
        case ST_PQ:
            if (r->flip_cursor < (size_t)m->nt) {
                size_t t = r->flip_cursor;
                r->flip_cursor++;
                used++;
                if (m->tri[3u * t] != RMK_NONE) {
                    const rmk_index *c = &m->tri[3u * t];
                    rmk_real q = rmk_tri_quality(&m->xy[2u * (size_t)c[0]],
                                                 &m->xy[2u * (size_t)c[1]],
                                                 &m->xy[2u * (size_t)c[2]]);
                    if (r->nq == 0u || q < r->report.min_q) {
                        r->report.min_q = q;
                    }
                    r->sum_q += q;
                    r->nq++;
                }
            } else {
                if (r->nq > 0u) {
                    r->report.mean_q = r->sum_q / (rmk_real)r->nq;
                }
                r->report.stop = r->stop_why; /* published when all is done */
                dirty_release(r);
                r->stage = ST_DONE;
            }
            break;
        default:
            r->stage = ST_DONE;
            break;
        }
    }
    r->report.units += used;
    if (st != RMK_OK) {
        r->error = st;
    }
    if (report != NULL) {
        report_copy(report, &r->report);
    }
    if (st != RMK_OK) {
        return st;
    }
    return r->stage == ST_DONE ? RMK_OK : RMK_E_BUDGET;
}

int rmk_remesh_end(rmk_remesh *r)
{
    int st = RMK_OK;
    if (r == NULL || r->mesh == NULL || r->arena == NULL) {
        return RMK_E_ARG;
    }
    if (r->dens_active) {
        (void)rmk_density_end(&r->dens, r->arena);
        r->dens_active = false;
    }
    dirty_release(r);
    st = rmk_smooth_end(&r->smooth, r->arena);
    r->mesh = NULL;
    return st;
}

int rmk_remesh_run(rmk_mesh2 *mesh, rmk_arena *arena, const rmk_remesh_params *prm,
                   rmk_remesh_report *report)
{
    rmk_remesh r;
    int st = rmk_remesh_init(&r, mesh, arena, prm);
    int st2;
    if (st != RMK_OK) {
        return st;
    }
    st = rmk_remesh_step(&r, RMK_REMESH_NO_BUDGET, report);
    st2 = rmk_remesh_end(&r);
    return st != RMK_OK ? st : st2;
}
