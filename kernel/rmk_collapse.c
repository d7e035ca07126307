/*
 * rmk_collapse.c - edge collapse: the removed vertex u merges into the kept
 * vertex w; the edge's triangles disappear. See rmk_ops.h for the contract
 * and docs/local_ops.md for why the rules below keep a manifold disc.
 *
 * Two phases: plan() reads the mesh, walks the fans of u and w once
 * (at most RMK_OPS_MAX_DEGREE half-edges each, kept in the plan) and checks
 * every rule; apply() writes. Nothing is written before plan() succeeded.
 *
 * For each triangle T of the edge let eT be its half-edge between u and w
 * (either direction), nT = next(eT), pT = prev(eT), and x = org(pT) its
 * opposite vertex. Removing T glues the outer twins of nT and pT to each
 * other (they share x and, after u is renamed w, the same two vertices).
 * x's own half-edge in T is pT; its replacement is adj[nT], which leaves x
 * in both directions of eT (x -> w, or x -> u renamed x -> w) and, when pT
 * was x's boundary half-edge, becomes the new boundary half-edge.
 */
#include "rmk_ops.h"
#include "rmk_slots.h"
#include "rmk_predicates.h"

typedef struct collapse_plan {
    rmk_index u;                         /* removed */
    rmk_index w;                         /* kept */
    rmk_index et[2];                     /* the edge's half-edge in each of its triangles */
    unsigned n_tri;                      /* 1 (boundary edge) or 2 */
    rmk_index fan_u[RMK_OPS_MAX_DEGREE]; /* half-edges leaving u, counter-clockwise */
    rmk_index fan_w[RMK_OPS_MAX_DEGREE]; /* half-edges leaving w */
    unsigned nu;
    unsigned nw;
    bool open_u;                         /* the fan of u ends at the boundary */
    bool open_w;
} collapse_plan;

/* The half-edges leaving v, counter-clockwise from vtri[v] (for a boundary
 * vertex the walk starts at its boundary half-edge and ends at the other
 * boundary). False when there are more than RMK_OPS_MAX_DEGREE. */
static bool walk_fan(const rmk_mesh2 *m, rmk_index v, rmk_index *out, unsigned *n, bool *open)
{
    rmk_index start = m->vtri[v];
    rmk_index h = start;
    unsigned k;
    *open = false;
    for (k = 0u; k < RMK_OPS_MAX_DEGREE; k++) { /* at most RMK_OPS_MAX_DEGREE steps */
        out[k] = h;
        h = rmk_edge_turn_ccw(m, h);
        if (h == RMK_NONE || h == start) {
            *open = (h == RMK_NONE);
            *n = k + 1u;
            return true;
        }
    }
    return false;
}

/* The i-th neighbour of a fan: dest of each half-edge, and for an open fan
 * also the origin of the last triangle's incoming boundary side. */
static rmk_index fan_neighbour(const rmk_mesh2 *m, const rmk_index *fan, unsigned n, unsigned i)
{
    if (i < n) {
        return rmk_edge_dest(m, fan[i]);
    }
    return m->tri[rmk_edge_prev(fan[n - 1u])];
}

static bool in_edge_triangles(const collapse_plan *p, rmk_index h)
{
    rmk_index t = rmk_edge_tri(h);
    return t == rmk_edge_tri(p->et[0]) || (p->n_tri == 2u && t == rmk_edge_tri(p->et[1]));
}

/* The far end z of a boundary edge of u, whose corner (z, a, b) in a kept
 * triangle of u's fan has u as a or b: with u renamed w (at w's place)
 * that corner turns; z's count changes by the corner's after - before,
 * and only a corner turning on costs a walk of z's fan. */
static bool end_ok(const rmk_mesh2 *m, const collapse_plan *p, rmk_index z, rmk_index a,
                   rmk_index b)
{
    const rmk_real *pz = &m->xy[2u * (size_t)z];
    const rmk_real *pw = &m->xy[2u * (size_t)p->w];
    const rmk_real *pa = &m->xy[2u * (size_t)a];
    const rmk_real *pb = &m->xy[2u * (size_t)b];
    unsigned before = rmk_slots_corner_east(pz, pa, pb);
    unsigned after = rmk_slots_corner_east(pz, a == p->u ? pw : pa, b == p->u ? pw : pb);
    return after <= before || rmk_slots_fan_wraps(m, z) + after - before <= 1u;
}

/* Which fans can change their winding (as for a vertex move,
 * rmk_slots_move_ok): w's merged fan, counted over its kept triangles and
 * u's kept triangles with w at the apex (once if it is closed, at most
 * once if open); a neighbour joined to u by an interior edge keeps its
 * count (the kept corners at it still cover the one sector, of less than
 * 2 pi, they covered before; so do the opposite vertices of the removed
 * triangles); only the far ends of u's boundary edges need a test.
 * bound: the two fans of the plan, two corner tests, at most two walks. */
static bool windings_ok(const rmk_mesh2 *m, const collapse_plan *p)
{
    const rmk_real *pw = &m->xy[2u * (size_t)p->w];
    unsigned wraps = 0u;
    unsigned i;
    bool open = (m->vflag[p->w] & RMK_VF_BOUNDARY) != 0u;
    for (i = 0u; i < p->nw; i++) { /* bound: nw <= RMK_OPS_MAX_DEGREE */
        rmk_index h = p->fan_w[i];
        if (!in_edge_triangles(p, h)) {
            wraps += rmk_slots_corner_east(pw, &m->xy[2u * (size_t)rmk_edge_dest(m, h)],
                                           &m->xy[2u * (size_t)m->tri[rmk_edge_prev(h)]]);
        }
    }
    for (i = 0u; i < p->nu; i++) { /* bound: nu <= RMK_OPS_MAX_DEGREE */
        rmk_index h = p->fan_u[i];
        if (!in_edge_triangles(p, h)) {
            wraps += rmk_slots_corner_east(pw, &m->xy[2u * (size_t)rmk_edge_dest(m, h)],
                                           &m->xy[2u * (size_t)m->tri[rmk_edge_prev(h)]]);
        }
    }
    if (open ? wraps > 1u : wraps != 1u) {
        return false;
    }
    if (p->open_u) {
        rmk_index h0 = p->fan_u[0];               /* u -> b1, a boundary edge */
        rmk_index hl = p->fan_u[p->nu - 1u];      /* u -> bl; cl -> u is the boundary */
        rmk_index b1 = rmk_edge_dest(m, h0);
        rmk_index c1 = m->tri[rmk_edge_prev(h0)];
        rmk_index bl = rmk_edge_dest(m, hl);
        rmk_index cl = m->tri[rmk_edge_prev(hl)];
        if (b1 != p->w && !in_edge_triangles(p, h0) && !end_ok(m, p, b1, c1, p->u)) {
            return false;
        }
        if (cl != p->w && !in_edge_triangles(p, hl) && !end_ok(m, p, cl, p->u, bl)) {
            return false;
        }
    }
    return true;
}

static int plan(const rmk_mesh2 *m, rmk_index e, bool remove_org, collapse_plan *p, rmk_op_why *why)
{
    rmk_index o;
    rmk_index x;
    rmk_index y = RMK_NONE;
    bool ub;
    bool wb;
    unsigned i;
    unsigned j;
    unsigned n_nu;
    unsigned n_nw;

    o = m->adj[e];
    p->u = remove_org ? rmk_edge_org(m, e) : rmk_edge_dest(m, e);
    p->w = remove_org ? rmk_edge_dest(m, e) : rmk_edge_org(m, e);
    p->et[0] = e;
    p->et[1] = o;
    /* cppcheck-suppress misra-c2012-10.6 ; two unsigned constants; the addon types them as
     * unsigned char */
    p->n_tri = (o == RMK_NONE) ? 1u : 2u;

    /* 1. Vertices that never go. */
    if ((m->vflag[p->u] & RMK_VF_CORNER) != 0u) {
        return rmk_slots_result(why, RMK_WHY_CORNER, RMK_E_REFUSED);
    }
    if ((m->vflag[p->u] & RMK_VF_FIXED) != 0u) {
        return rmk_slots_result(why, RMK_WHY_FIXED, RMK_E_REFUSED);
    }
    /* 2. Boundary rules. A boundary edge has both ends on the boundary. */
    ub = (m->vflag[p->u] & RMK_VF_BOUNDARY) != 0u;
    wb = (m->vflag[p->w] & RMK_VF_BOUNDARY) != 0u;
    if (o != RMK_NONE && ub && wb) {
        return rmk_slots_result(why, RMK_WHY_BOUNDARY_CHORD, RMK_E_REFUSED);
    }
    if (o != RMK_NONE && ub) {
        return rmk_slots_result(why, RMK_WHY_OFF_BOUNDARY, RMK_E_REFUSED);
    }
    /* 3. Link condition, the O(1) parts: two distinct opposite vertices;
     * a boundary edge's triangle must not be an ear (both other edges on
     * the boundary: the collapse would leave a dangling edge or nothing). */
    x = m->tri[rmk_edge_prev(e)];
    if (o != RMK_NONE) {
        y = m->tri[rmk_edge_prev(o)];
        if (x == y) {
            return rmk_slots_result(why, RMK_WHY_LINK, RMK_E_REFUSED);
        }
    } else if (m->adj[rmk_edge_next(e)] == RMK_NONE && m->adj[rmk_edge_prev(e)] == RMK_NONE) {
        return rmk_slots_result(why, RMK_WHY_LINK, RMK_E_REFUSED);
    } else {
        /* an interior edge with distinct opposite vertices, or a boundary edge with a neighbour on
         * one side: no link failure */
    }
    /* 4. The fans, bounded. */
    if (!walk_fan(m, p->u, p->fan_u, &p->nu, &p->open_u) ||
        !walk_fan(m, p->w, p->fan_w, &p->nw, &p->open_w)) {
        return rmk_slots_result(why, RMK_WHY_DEGREE, RMK_E_REFUSED);
    }
    if (p->nu + p->nw - 2u * p->n_tri > RMK_OPS_MAX_DEGREE) {
        return rmk_slots_result(why, RMK_WHY_DEGREE, RMK_E_REFUSED);
    }
    /* 5. Link condition: the only common neighbours of u and w are x and y.
     * At most (RMK_OPS_MAX_DEGREE + 1)^2 comparisons. */
    n_nu = p->nu + (p->open_u ? 1u : 0u);
    n_nw = p->nw + (p->open_w ? 1u : 0u);
    for (i = 0u; i < n_nw; i++) { /* bound: n_nw <= RMK_OPS_MAX_DEGREE + 1 */
        rmk_index q = fan_neighbour(m, p->fan_w, p->nw, i);
        if (q == x || q == y) {
            continue;
        }
        for (j = 0u; j < n_nu; j++) { /* bound: n_nu <= RMK_OPS_MAX_DEGREE + 1 */
            if (fan_neighbour(m, p->fan_u, p->nu, j) == q) {
                return rmk_slots_result(why, RMK_WHY_LINK, RMK_E_REFUSED);
            }
        }
    }
    /* 6. Every triangle that keeps u, with u moved onto w, stays exactly
     * counter-clockwise. */
    for (i = 0u; i < p->nu; i++) { /* bound: nu <= RMK_OPS_MAX_DEGREE */
        rmk_index h = p->fan_u[i];
        if (in_edge_triangles(p, h)) {
            continue;
        }
        if (rmk_orient2d(&m->xy[2u * (size_t)p->w], &m->xy[2u * (size_t)rmk_edge_dest(m, h)],
                         &m->xy[2u * (size_t)m->tri[rmk_edge_prev(h)]]) <= 0) {
            return rmk_slots_result(why, RMK_WHY_INVERTS, RMK_E_REFUSED);
        }
    }
    /* 7. No fan folds: every triangle counter-clockwise does not rule out
     * a fan that winds twice (found by the mover under a small work
     * budget). */
    if (!windings_ok(m, p)) {
        return rmk_slots_result(why, RMK_WHY_INVERTS, RMK_E_REFUSED);
    }
    return rmk_slots_result(why, RMK_WHY_NONE, RMK_OK);
}

static void apply(rmk_mesh2 *m, const collapse_plan *p)
{
    /* Initialised although the first loop writes every k < n_tri <= 2, so
     * that no path reads an indeterminate index (cppcheck uninitvar). */
    rmk_index out_n[2] = {RMK_NONE, RMK_NONE};
    rmk_index out_p[2] = {RMK_NONE, RMK_NONE};
    rmk_index xs[2] = {0u, 0u};
    rmk_index tris[2] = {RMK_NONE, RMK_NONE};
    rmk_index link = RMK_NONE;
    bool wb = (m->vflag[p->w] & RMK_VF_BOUNDARY) != 0u;
    unsigned k;
    unsigned i;

    for (k = 0u; k < p->n_tri; k++) { /* bound: n_tri <= 2; read before anything moves */
        rmk_index eT = p->et[k];
        out_n[k] = m->adj[rmk_edge_next(eT)];
        out_p[k] = m->adj[rmk_edge_prev(eT)];
        xs[k] = m->tri[rmk_edge_prev(eT)];
        tris[k] = rmk_edge_tri(eT);
    }
    /* Rename u to w in the triangles that stay. */
    for (i = 0u; i < p->nu; i++) { /* bound: nu <= RMK_OPS_MAX_DEGREE */
        if (!in_edge_triangles(p, p->fan_u[i])) {
            m->tri[p->fan_u[i]] = p->w;
        }
    }
    /* Glue the outer twins of each removed triangle; fix the opposite vertex. */
    for (k = 0u; k < p->n_tri; k++) { /* bound: n_tri <= 2 */
        if (out_n[k] != RMK_NONE) {
            m->adj[out_n[k]] = out_p[k];
        }
        if (out_p[k] != RMK_NONE) {
            m->adj[out_p[k]] = out_n[k];
        }
        if (m->vtri[xs[k]] == rmk_edge_prev(p->et[k])) {
            m->vtri[xs[k]] = out_n[k];
        }
    }
    /* w's link: any surviving half-edge leaving it, the boundary one if w is
     * on the boundary. At most nw + nu candidates. */
    for (i = 0u; i < p->nw + p->nu && link == RMK_NONE; i++) {
        rmk_index h = (i < p->nw) ? p->fan_w[i] : p->fan_u[i - p->nw];
        if (!in_edge_triangles(p, h) && (!wb || m->adj[h] == RMK_NONE)) {
            link = h;
        }
    }
    m->vtri[p->w] = link;
    for (k = 0u; k < p->n_tri; k++) { /* bound: n_tri <= 2 */
        rmk_slots_release_triangle(m, tris[k]);
    }
    rmk_slots_release_vertex(m, p->u);
}

static int collapse(const rmk_mesh2 *m, rmk_index e, rmk_collapse_dir dir, collapse_plan *p,
                    rmk_op_why *why)
{
    int st;
    rmk_op_why first;
    if (m == NULL || (dir != RMK_COLLAPSE_ORG && dir != RMK_COLLAPSE_DEST && dir != RMK_COLLAPSE_EITHER)) {
        return rmk_slots_result(why, RMK_WHY_ARG, RMK_E_ARG);
    }
    if (!rmk_slots_edge_live(m, e)) {
        return rmk_slots_result(why, RMK_WHY_BAD_EDGE, RMK_E_INDEX);
    }
    st = plan(m, e, dir != RMK_COLLAPSE_DEST, p, &first);
    if (st == RMK_OK || dir != RMK_COLLAPSE_EITHER) {
        return rmk_slots_result(why, first, st);
    }
    if (plan(m, e, false, p, NULL) == RMK_OK) {
        return rmk_slots_result(why, RMK_WHY_NONE, RMK_OK);
    }
    return rmk_slots_result(why, first, st);
}

int rmk_mesh2_collapse_check(const rmk_mesh2 *m, rmk_index e, rmk_collapse_dir dir,
                             rmk_index *kept, rmk_op_why *why)
{
    collapse_plan p;
    int st = collapse(m, e, dir, &p, why);
    if (st == RMK_OK && kept != NULL) {
        *kept = p.w;
    }
    return st;
}

int rmk_mesh2_collapse(rmk_mesh2 *m, rmk_index e, rmk_collapse_dir dir, rmk_index *kept,
                       rmk_op_why *why)
{
    collapse_plan p;
    int st = collapse(m, e, dir, &p, why);
    if (st != RMK_OK) {
        return st;
    }
    if (kept != NULL) {
        *kept = p.w;
    }
    apply(m, &p);
    return RMK_OK;
}
