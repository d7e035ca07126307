/* rmk_remesh.c - the resumable remeshing driver (see rmk_remesh.h). */
#include "rmk_remesh.h"
#include "rmk_math.h"
#include "rmk_predicates.h"
#include "rmk_project.h"
#include "rmk_slots.h"

#define R0 RMK_R(0.0)

/* Sweeps of vertex moves over the quad after a polish flip (flip_relax):
 * one sweep kept 1 of 20 flips on the circle, 4 sweeps raised min q on
 * five of the six CASES.md cases (docs/remesh.md); 10 gave the same; 2
 * (with 2 polish rounds) the same q on the six cases to 0.002 and on the
 * band remesh, 20 % less time in the degree clean-up ("Round 6"). */
#ifndef RMK_REMESH_FLIP_RELAX_SWEEPS
#define RMK_REMESH_FLIP_RELAX_SWEEPS 2u
#endif

/* Rounds of the compass search at the worst fans (worst_search), each after
 * a sweep that measures the mesh's min q; the band above that min q in which
 * a fan is searched; the step sizes (halved each time, the first an eighth
 * of the fan's shortest edge) and the moves per step size. square_sources
 * ends at min q 0.792 without the search, 0.819 with 1 round, 0.828 (its
 * corners' right isosceles triangles) with 2-5; docs/remesh.md, "Round 4". */
#ifndef RMK_REMESH_WORST_ROUNDS
#define RMK_REMESH_WORST_ROUNDS 3u
#endif
#ifndef RMK_REMESH_WORST_BAND
#define RMK_REMESH_WORST_BAND RMK_R(0.02)
#endif
#define RMK_REMESH_WORST_LEVELS 6u
#define RMK_REMESH_WORST_TRIES 4u

/* The mean sweeps leave a vertex whose fan's min q is at least this alone:
 * on the disc of 290k triangles that skipped most of them (the sweeps
 * cost 0.2 s there before), and the six CASES.md cases kept their mean q
 * within 0.001. */
#ifndef RMK_REMESH_MEAN_SKIP
#define RMK_REMESH_MEAN_SKIP RMK_R(0.99)
#ifndef RMK_REMESH_LOW_BAND
#define RMK_REMESH_LOW_BAND RMK_R(0.15)
#endif
#endif
/* ... with this margin in the first marks of the mean sweeps (a superset:
 * q of a triangle with its corners in another order may round apart) */
#define RMK_REMESH_MEAN_MARGIN RMK_R(1e-4)

/* The polish moves (ST_POPT) leave a vertex whose fan's min q is at
 * least this alone (rmk_smooth_vertex_opt_below), and their first round
 * tries only the corners of triangles below it. */
#ifndef RMK_REMESH_OPT_BAND
#define RMK_REMESH_OPT_BAND RMK_R(0.99)
#endif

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
    ST_PQ = 9,      /* polish: the final quality sweep */
    ST_PFLOOR = 10, /* mean sweeps: the min q they keep (a sweep over the triangles) */
    ST_PMEAN = 11,  /* mean sweeps: fan-sum moves above that floor */
    ST_PWORST = 12, /* compass search at the fans near the floor */
    ST_PINIT = 13,  /* polish: the first marks (a sweep over the triangles) */
    ST_PLOW = 14    /* polish: the worst triangles' region for the later rounds (two sweeps) */
};

/* ------------------------------------------------------- the active set
 *
 * One byte per vertex slot (r->act, taken at init): the RMK_SMOOTH_ACT_*
 * bits of the spring iterations (rmk_smooth_set_active) and ACT_FLIP, a
 * vertex whose spokes and link edges the flip sweep tests again (part of
 * a flip in this sweep). A topology change marks the fans it touched:
 * NEXT (their springs change) and MOVED (their edges are tested). */
#define ACT_FLIP 16u /* above rmk_smooth's bits (RMK_SMOOTH_ACT_*, the low four) */
#define ACT_TOPO (RMK_SMOOTH_ACT_NEXT | RMK_SMOOTH_ACT_MOVED)

static bool act_on(const rmk_remesh *r)
{
    return r->act != NULL && r->prm.active_tol > R0;
}

static void act_mark(rmk_remesh *r, rmk_index v, unsigned bits)
{
    if (r->act != NULL && v != RMK_NONE) {
        r->act[v] = (uint8_t)(r->act[v] | bits);
    }
}

/* v and its neighbours (at most RMK_OPS_MAX_DEGREE + 1). */
static void act_star(rmk_remesh *r, rmk_index v, unsigned bits)
{
    if (r->act == NULL || v == RMK_NONE || !rmk_mesh2_vertex_live(r->mesh, v)) {
        return;
    }
    rmk_slots_mark_star(r->mesh, v, r->act, bits);
}

/* The domain a polish move of v must ask: none for an interior vertex
 * whose neighbours are all interior. A move is taken only where v's fan
 * stays counter-clockwise, i.e. inside the polygon of its neighbours, so
 * inside the mesh's interior triangles, which are inside the domain (the
 * springs' RMK_SMOOTH_INSIDE_NEAR, rmk_smooth.h step 4): phi < 0 there is
 * known and costs no call (near the boundary of rmk_bsdf a call scans
 * segments). A boundary vertex, one with a boundary neighbour and a fan
 * longer than RMK_OPS_MAX_DEGREE get the domain. */
static const rmk_sdf *move_sdf(const rmk_remesh *r, rmk_index v)
{
    const rmk_mesh2 *m = r->mesh;
    rmk_index e0 = m->vtri[v];
    rmk_index e = e0;
    unsigned k;
    if (r->prm.sdf == NULL || (m->vflag[v] & RMK_VF_BOUNDARY) != 0u) {
        return r->prm.sdf;
    }
    for (k = 0u; k < RMK_OPS_MAX_DEGREE; k++) { /* bound: RMK_OPS_MAX_DEGREE triangles */
        if ((m->vflag[rmk_edge_dest(m, e)] & RMK_VF_BOUNDARY) != 0u) {
            return r->prm.sdf;
        }
        e = rmk_edge_turn_ccw(m, e);
        if (e == RMK_NONE) {
            return r->prm.sdf; /* an open fan at an interior vertex: not expected */
        }
        if (e == e0) {
            return NULL;
        }
    }
    return r->prm.sdf;
}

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
        act_star(r, a, ACT_TOPO); /* those still live */
        act_star(r, b, ACT_TOPO);
        act_star(r, c, ACT_TOPO);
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
        act_star(r, mid, ACT_TOPO);
        return RMK_OK;
    }
    if (rmk_mesh2_collapse(m, e, RMK_COLLAPSE_DEST, NULL, NULL) == RMK_OK) {
        r->report.splits--;
    }
    act_star(r, a, ACT_TOPO); /* undone or not: a's fan may have changed */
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
            act_star(r, kept, ACT_TOPO);
            r->report.collapses++;
            r->report.repairs++;
            acc -= RMK_R(1.0);
        }
    }
}

/* Does the boundary turn by less than 20 degrees at v, the middle of
 * n2 -> v -> n0 (a right turn, a reflex corner, counts too;
 * RMK_REMESH_VALENCE_COS2 is cos^2 of that turn)? Then v's interior angle
 * exceeds 160 degrees and wants three triangles. */
static bool valence_flat(const rmk_real *n2, const rmk_real *v, const rmk_real *n0)
{
    rmk_real ix = v[0] - n2[0];
    rmk_real iy = v[1] - n2[1];
    rmk_real ox = n0[0] - v[0];
    rmk_real oy = n0[1] - v[1];
    rmk_real cross = ix * oy - iy * ox;
    rmk_real dot = ix * ox + iy * oy;
    if (!(cross > R0)) {
        return true; /* straight, or turning away from the inside */
    }
    return dot > R0 &&
           dot * dot > RMK_REMESH_VALENCE_COS2 * (ix * ix + iy * iy) * (ox * ox + oy * oy);
}

/* Lawson's legalisation around a new vertex v: after an insertion only an
 * edge opposite v can break the Delaunay rule, and flipping it makes the
 * new edge one of v's, so the walk restarts after each flip; at most
 * RMK_OPS_MAX_DEGREE flips (each adds a triangle to v's fan) and walks of
 * at most RMK_OPS_MAX_DEGREE triangles. Returns the number of flips. */
static size_t legalize_around(rmk_mesh2 *m, rmk_index v)
{
    size_t flips = 0u;
    unsigned round;
    for (round = 0u; round < RMK_OPS_MAX_DEGREE; round++) { /* bound: RMK_OPS_MAX_DEGREE flips */
        rmk_index e0 = m->vtri[v];
        rmk_index e = e0;
        unsigned k;
        bool flipped = false;
        for (k = 0u; k < RMK_OPS_MAX_DEGREE && !flipped; k++) { /* bound: RMK_OPS_MAX_DEGREE */
            rmk_index o = rmk_edge_next(e); /* the edge opposite v */
            if (m->adj[o] != RMK_NONE && !delaunay_kept(m, o)) {
                (void)rmk_mesh2_flip_if(m, o, RMK_FLIP_DELAUNAY, R0, &flipped, NULL);
            }
            e = rmk_edge_turn_ccw(m, e);
            if (e == RMK_NONE || e == e0) {
                break;
            }
        }
        if (!flipped) {
            break;
        }
        flips++;
    }
    return flips;
}

/* Boundary valence insertion (after the density phase, every
 * valence_every iterations): a boundary vertex v (not fixed, not a corner)
 * with two triangles (v, n0, x), (v, x, n2) whose interior neighbour x is
 * not on the boundary, where the boundary is nearly straight
 * (valence_flat), has both its angles near 90 degrees (q <= 0.83 on a
 * straight side, <= 0.89 on the CASES.md disc). Counting the triangles
 * between the boundary and the layer of vertices inside it shows that
 * such a vertex appears exactly where that layer has one vertex fewer
 * than the boundary (on a convex curve the inner layer is shorter, and the
 * springs let it keep its spacing). The longer of the link edges n0 -> x,
 * x -> n2 is split at its midpoint: v gets its third triangle and the
 * layer the vertex it lacks; Delaunay flips around the new vertex
 * (legalize_around) connect it to the next layer and the springs spread
 * the layer. The springs and flips can push a defect back to the boundary, so
 * this repeats. Returns the number of insertions; one sweep over the
 * vertex slots, at most one split each (new vertices are interior and
 * not visited). */
static size_t valence_insert(rmk_remesh *r)
{
    rmk_mesh2 *m = r->mesh;
    size_t nv = (size_t)m->nv;
    size_t v;
    size_t n = 0u;
    for (v = 0u; v < nv; v++) { /* bound: nv vertex slots (those before the sweep) */
        rmk_index e0;
        rmk_index e1;
        rmk_index x;
        rmk_index l;
        rmk_index mid = RMK_NONE;
        const rmk_real *px;
        const rmk_real *p0;
        const rmk_real *p2;
        rmk_real d0;
        rmk_real d2;
        if (!rmk_mesh2_vertex_live(m, (rmk_index)v) || (m->vflag[v] & RMK_VF_BOUNDARY) == 0u ||
            (m->vflag[v] & (RMK_VF_FIXED | RMK_VF_CORNER)) != 0u) {
            continue;
        }
        e0 = m->vtri[v]; /* v -> n0, its boundary half-edge */
        e1 = rmk_edge_turn_ccw(m, e0);
        if (e1 == RMK_NONE || rmk_edge_turn_ccw(m, e1) != RMK_NONE) {
            continue; /* one triangle, or three and more */
        }
        x = rmk_edge_dest(m, e1);
        if ((m->vflag[x] & RMK_VF_BOUNDARY) != 0u) {
            continue; /* a thin part: no layer inside */
        }
        px = &m->xy[2u * (size_t)x];
        p0 = &m->xy[2u * (size_t)rmk_edge_dest(m, e0)];
        p2 = &m->xy[2u * (size_t)m->tri[rmk_edge_prev(e1)]];
        if (!valence_flat(p2, &m->xy[2u * v], p0)) {
            continue;
        }
        d0 = (px[0] - p0[0]) * (px[0] - p0[0]) + (px[1] - p0[1]) * (px[1] - p0[1]);
        d2 = (px[0] - p2[0]) * (px[0] - p2[0]) + (px[1] - p2[1]) * (px[1] - p2[1]);
        l = d0 >= d2 ? rmk_edge_next(e0) : rmk_edge_next(e1); /* n0 -> x or x -> n2 */
        if (rmk_mesh2_split(m, l, NULL, &mid, NULL) == RMK_OK) {
            r->report.splits++;
            r->report.inserted++;
            r->report.flips += legalize_around(m, mid);
            act_star(r, mid, ACT_TOPO);
            n++;
        }
    }
    return n;
}

/* min q and sum of q over the triangles of v's fan (at most
 * RMK_OPS_MAX_DEGREE; a longer fan counts as q = 0 and returns false:
 * its min and sum are of its first RMK_OPS_MAX_DEGREE triangles only). */
static bool fan_q(const rmk_mesh2 *m, rmk_index v, rmk_real *qmin, rmk_real *qsum)
{
    rmk_index e0 = m->vtri[v];
    rmk_index e = e0;
    unsigned k;
    for (k = 0u; k < RMK_OPS_MAX_DEGREE; k++) { /* bound: RMK_OPS_MAX_DEGREE triangles */
        rmk_real q = rmk_mesh2_triangle_quality(m, rmk_edge_tri(e));
        *qmin = rmk_min(*qmin, q);
        *qsum += q;
        e = rmk_edge_turn_ccw(m, e);
        if (e == RMK_NONE || e == e0) {
            return true;
        }
    }
    *qmin = R0;
    return false;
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
 * full sweeps, without the tries that cannot succeed. The degree clean-up
 * (DIRTY_TOPO) and the mean sweeps (DIRTY_MEAN) skip a vertex the same
 * way; their tries also read the second ring (a link edge's far side, a
 * boundary neighbour's fan), so there the skip is a heuristic, a change two
 * edges away is not seen. No buffer: every test says "dirty". */
#define DIRTY_OPT 1u
#define DIRTY_FLIP_A 2u
#define DIRTY_FLIP_B 4u
#define DIRTY_TOPO 8u  /* the degree clean-up: tried again after a change nearby */
#define DIRTY_MEAN 16u /* the mean sweeps: tried again after a neighbour moved */
#define DIRTY_MEANQ 32u /* the last floor sweep: a corner of a triangle below RMK_REMESH_MEAN_SKIP */
#define DIRTY_LOW 64u  /* polish rounds after the first: near a triangle within RMK_REMESH_LOW_BAND of the min */
#define DIRTY_FLIPS (DIRTY_FLIP_A | DIRTY_FLIP_B)
#define DIRTY_ALL (DIRTY_OPT | DIRTY_FLIPS | DIRTY_TOPO | DIRTY_MEAN)

static void mark(rmk_remesh *r, rmk_index v, unsigned bits)
{
    if (r->dirty != NULL) {
        r->dirty[v] = (uint8_t)(r->dirty[v] | bits);
    }
}

/* v and its neighbours (at most RMK_OPS_MAX_DEGREE + 1). */
static void mark_star(rmk_remesh *r, rmk_index v, unsigned bits)
{
    if (r->dirty == NULL) {
        return;
    }
    rmk_slots_mark_star(r->mesh, v, r->dirty, bits);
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

/* Does the polish round work at v? The first at every vertex, the later
 * ones only near the worst triangles (DIRTY_LOW, ST_PLOW). */
static bool round_at(const rmk_remesh *r, rmk_index v)
{
    return r->polish_round == 0u || r->dirty == NULL || (r->dirty[v] & DIRTY_LOW) != 0u;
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
        if ((r->dirty[q4[k]] & DIRTY_FLIP_A) != 0u && round_at(r, q4[k])) {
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
        d = (d & (DIRTY_OPT | DIRTY_TOPO | DIRTY_MEAN | DIRTY_LOW)) |
            ((d & DIRTY_FLIP_B) != 0u ? DIRTY_FLIP_A : 0u);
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
        r->dirty[v] = (uint8_t)(DIRTY_TOPO | DIRTY_MEAN); /* the rest: ST_PINIT */
    }
}

/* The first mean sweep (ST_PMEAN) tries the vertices marked DIRTY_MEAN,
 * until then every vertex (dirty_take_buffer; nothing takes the bit
 * before). mean_move leaves a vertex whose fan's min q is at least
 * RMK_REMESH_MEAN_SKIP alone, so only a corner of a triangle below it
 * (marked by the last floor sweep; the margin covers the rounding of q
 * with the corners in another order) can move, or a vertex whose
 * neighbour moved in the sweep, which that move marks: the same moves.
 * One slot per vertex. */
static size_t mean_marks_take(rmk_remesh *r)
{
    size_t v;
    size_t n = (size_t)r->mesh->nv;
    if (r->dirty == NULL) {
        return 0u; /* no marks: every vertex is tried */
    }
    for (v = 0u; v < n; v++) { /* bound: nv vertex slots */
        unsigned d = r->dirty[v];
        d = (d & ~(DIRTY_MEAN | DIRTY_MEANQ)) | ((d & DIRTY_MEANQ) != 0u ? DIRTY_MEAN : 0u);
        r->dirty[v] = (uint8_t)d;
    }
    return n;
}

/* The first marks of the polish (ST_PINIT, one triangle slot): the
 * corners of a triangle with q < 1 - flip_margin / 2 get DIRTY_FLIP_B
 * (an edge whose two triangles are both above cannot pass the quality
 * flip rule, after > before + margin with after <= 1, so leaving it out
 * of the first flip pass changes nothing), those of one with q <
 * RMK_REMESH_OPT_BAND DIRTY_OPT (a vertex whose fan is that good is left
 * to its neighbours' moves; docs/remesh.md, "Round 5"). */
static void dirty_first(rmk_remesh *r, size_t t)
{
    const rmk_mesh2 *m = r->mesh;
    const rmk_index *c = &m->tri[3u * t];
    rmk_real q;
    unsigned bits = 0u;
    unsigned k;
    if (c[0] == RMK_NONE) {
        return;
    }
    q = rmk_mesh2_triangle_quality(m, (rmk_index)t);
    if (q < RMK_R(1.0) - RMK_R(0.5) * r->prm.flip_margin) {
        bits |= DIRTY_FLIP_B;
    }
    if (q < RMK_REMESH_OPT_BAND) {
        bits |= DIRTY_OPT;
    }
    for (k = 0u; k < 3u && bits != 0u; k++) { /* bound: 3 corners */
        mark(r, c[k], bits);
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
        (void)fan_q(m, v, &qmin, &qsum); /* a valence-3 fan: always whole */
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
 * change with the flip or the moves, so the sums before and after compare.
 * False when a fan is longer than RMK_OPS_MAX_DEGREE (its min and sum are
 * then not its own: no decision may rest on them). */
static bool quad_q(const rmk_mesh2 *m, const rmk_index q4[4], rmk_real *qmin, rmk_real *qsum)
{
    unsigned k;
    bool whole = true;
    *qmin = RMK_R(1.0);
    *qsum = R0;
    for (k = 0u; k < 4u; k++) { /* bound: 4 vertices */
        if (!fan_q(m, q4[k], qmin, qsum)) {
            whole = false;
        }
    }
    return whole;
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
    if (!quad_q(m, q4, &min0, &sum0)) {
        return false; /* a fan above the cap: its quality cannot be judged */
    }
    for (k = 0u; k < 4u; k++) { /* bound: 4 vertices */
        save[2u * (size_t)k] = m->xy[2u * (size_t)q4[k]];
        save[2u * (size_t)k + 1u] = m->xy[2u * (size_t)q4[k] + 1u];
    }
    if (rmk_mesh2_flip(m, e, NULL) != RMK_OK) {
        return false;
    }
    {
        /* a sweep of the four that moves nothing leaves the same state, so
         * every later sweep would move nothing either: stop there */
        unsigned since = 0u; /* tries since the last move */
        for (k = 0u; k < 4u * RMK_REMESH_FLIP_RELAX_SWEEPS && since < 4u; k++) { /* bound: 4 vertices x SWEEPS */
            bool moved = false;
            (void)rmk_smooth_vertex_opt(m, move_sdf(r, q4[k % 4u]), q4[k % 4u], &moved);
            since = moved ? 0u : since + 1u;
        }
    }
    if (quad_q(m, q4, &min1, &sum1) && (min1 > min0 || (!(min1 < min0) && sum1 > sum0))) {
        for (k = 0u; k < 4u; k++) { /* bound: 4 vertices */
            mark_star(r, q4[k], DIRTY_ALL);
        }
        r->report.flips++;
        return true;
    }
    for (k = 0u; k < 4u; k++) { /* bound: 4 vertices; undone: the same geometry */
        mark_star(r, q4[k], DIRTY_ALL & ~DIRTY_TOPO);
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

/* Polish clean-up of an interior vertex v (not fixed) with four
 * triangles (every angle at v near 90 degrees; the boundary insertion and
 * density control can leave one): collapsed into the neighbour w whose
 * two resulting triangles (v's two triangles away from w, with v replaced
 * by w) have the largest min q, if that is no worse than the worst of the
 * four (the collapse does not move w, so this is the exact result);
 * otherwise flip_relax on its link edges, the first kept. Returns whether
 * something changed. */
static bool polish_vertex4(rmk_remesh *r, rmk_index v)
{
    rmk_mesh2 *m = r->mesh;
    rmk_index f[4];
    rmk_index nb[4];
    rmk_real qk[4];
    rmk_real qmin = RMK_R(1.0);
    rmk_real qsum = R0;
    rmk_index e;
    unsigned n = 0u;
    unsigned k;
    unsigned tries;
    if (!rmk_mesh2_vertex_live(m, v) ||
        (m->vflag[v] & (RMK_VF_BOUNDARY | RMK_VF_FIXED | RMK_VF_CORNER)) != 0u) {
        return false;
    }
    e = m->vtri[v];
    for (k = 0u; k < 5u; k++) { /* bound: 5; a degree-4 fan closes after 4 turns */
        if (n >= 4u) {
            if (e != f[0]) {
                return false; /* degree 5 or more */
            }
            break;
        }
        f[n] = e;
        nb[n] = rmk_edge_dest(m, e);
        n++;
        e = rmk_edge_turn_ccw(m, e);
        if (e == RMK_NONE) {
            return false;
        }
    }
    if (n != 4u || e != f[0]) {
        return false;
    }
    (void)fan_q(m, v, &qmin, &qsum); /* a valence-4 fan: always whole */
    for (k = 0u; k < 4u; k++) { /* bound: 4 neighbours */
        const rmk_real *w = &m->xy[2u * (size_t)nb[k]];
        const rmk_real *b = &m->xy[2u * (size_t)nb[(k + 1u) % 4u]];
        const rmk_real *c = &m->xy[2u * (size_t)nb[(k + 2u) % 4u]];
        const rmk_real *d = &m->xy[2u * (size_t)nb[(k + 3u) % 4u]];
        if (rmk_orient2d(w, b, c) > 0 && rmk_orient2d(w, c, d) > 0) {
            qk[k] = rmk_min(rmk_tri_quality(w, b, c), rmk_tri_quality(w, c, d));
        } else {
            qk[k] = RMK_R(-1.0);
        }
    }
    for (tries = 0u; tries < 4u; tries++) { /* bound: 4 neighbours, best first */
        unsigned best = 4u;
        for (k = 0u; k < 4u; k++) { /* bound: 4 */
            if (qk[k] >= qmin && (best == 4u || qk[k] > qk[best])) {
                best = k;
            }
        }
        if (best == 4u) {
            break;
        }
        if (rmk_mesh2_collapse(m, f[best], RMK_COLLAPSE_ORG, NULL, NULL) == RMK_OK) {
            r->report.collapses++;
            mark_star(r, nb[best], DIRTY_ALL);
            return true;
        }
        qk[best] = RMK_R(-1.0);
    }
    for (k = 0u; k < 4u; k++) { /* bound: 4 link edges */
        rmk_index l = RMK_NONE;
        rmk_index e0 = m->vtri[v];
        unsigned j;
        e = e0;
        /* find the k-th fan edge again: an undone flip_relax may have
         * restored the triangles in other slots */
        for (j = 0u; j < k; j++) { /* bound: 4 */
            e = rmk_edge_turn_ccw(m, e);
            if (e == RMK_NONE) {
                return false;
            }
        }
        l = rmk_edge_next(e);
        if (flip_relax(r, l)) {
            return true;
        }
    }
    return false;
}

/* ------------------------------------------------------ the mean sweeps
 *
 * After the polish rounds (whose moves raise the fans' min q), moves that
 * raise the sum of q over a vertex's fan while every triangle of the fan
 * stays at or above `floor`, the mesh's min q when the sweeps start: so
 * the min q never drops, and the mean q rises with every move (a move
 * changes only the triangles of its fan). The polish rounds judge a move
 * by its fan's min first, which leaves most of the mean on the table
 * (docs/remesh.md, "Round 4"). */

/* min q and sum of q over v's fan with v at p (the fan as it is; the
 * guard rmk_slots_move_ok has said the fan stays counter-clockwise). The
 * walk stops at the first triangle below floor (*qmin is then that q, *qsum
 * partial): every caller refuses a min below its floor. */
static void fan_q_at(const rmk_mesh2 *m, rmk_index v, const rmk_real p[2], rmk_real floor,
                     rmk_real *qmin, rmk_real *qsum)
{
    rmk_index e0 = m->vtri[v];
    rmk_index e = e0;
    unsigned k;
    /* the spoke p -> c of one triangle is the spoke p -> b of the next
     * (rmk_edge_turn_ccw): each spoke's length is formed once. The q are
     * rmk_tri_quality(p, b, c) = rmk_tri_quality_sides_inline(|c - b|, |p - c|,
     * |b - p|) bit for bit (a difference's sign does not change its
     * square), as in rmk_smooth.c's fan_quality. */
    const rmk_real *b0 = &m->xy[2u * (size_t)rmk_edge_dest(m, e0)];
    rmk_real bx = b0[0] - p[0];
    rmk_real by = b0[1] - p[1];
    rmk_real sb = rmk_sqrt(bx * bx + by * by); /* |b - p| */
    *qmin = RMK_R(1.0);
    *qsum = R0;
    for (k = 0u; k < RMK_OPS_MAX_DEGREE; k++) { /* bound: RMK_OPS_MAX_DEGREE triangles */
        const rmk_real *bp = &m->xy[2u * (size_t)rmk_edge_dest(m, e)];
        const rmk_real *cp = &m->xy[2u * (size_t)m->tri[rmk_edge_prev(e)]];
        rmk_real cx = cp[0] - p[0];
        rmk_real cy = cp[1] - p[1];
        rmk_real ex = cp[0] - bp[0];
        rmk_real ey = cp[1] - bp[1];
        rmk_real sc = rmk_sqrt(cx * cx + cy * cy); /* |p - c|: the next triangle's |b - p| */
        rmk_real q = rmk_tri_quality_sides_inline(rmk_sqrt(ex * ex + ey * ey), sc, sb);
        *qmin = rmk_min(*qmin, q);
        *qsum += q;
        if (q < floor) {
            return;
        }
        sb = sc;
        e = rmk_edge_turn_ccw(m, e);
        if (e == RMK_NONE || e == e0) {
            return;
        }
    }
    *qmin = R0; /* a longer fan: never moved */
}

static bool coord_in_range(rmk_real x)
{
    return x <= RMK_MESH2_COORD_MAX && x >= -RMK_MESH2_COORD_MAX;
}

/* One mean move of v: the candidates of rmk_smooth_vertex_opt (the ideal
 * point, the neighbours' mean, the halfway points to both; a boundary
 * vertex's projected onto phi = 0); the first that the move guard allows
 * (rmk_slots_move_ok; an interior vertex strictly inside), with every fan
 * triangle at or above floor and a larger fan sum of q, is taken. Work:
 * 5 fan walks for the quality and 4 guards, 4 projections. */
static bool mean_move(rmk_remesh *r, rmk_index v, rmk_real floor)
{
    rmk_mesh2 *m = r->mesh;
    const rmk_sdf *sdf = move_sdf(r, v);
    rmk_real *p = &m->xy[2u * (size_t)v];
    rmk_real tg[4][2];
    rmk_real min0;
    rmk_real sum0;
    bool boundary;
    unsigned k;
    if ((m->vflag[v] & (RMK_VF_FIXED | RMK_VF_CORNER)) != 0u) {
        return false;
    }
    boundary = (m->vflag[v] & RMK_VF_BOUNDARY) != 0u;
    if (boundary && (sdf == NULL || sdf->phi == NULL)) {
        return false;
    }
    fan_q_at(m, v, p, RMK_R(-1.0), &min0, &sum0);
    if (!(min0 < RMK_REMESH_MEAN_SKIP) || !rmk_smooth_opt_targets(m, v, tg)) {
        return false; /* a fan this good has too little to gain */
    }
    for (k = 0u; k < 4u; k++) { /* bound: four candidates */
        rmk_real c[2];
        rmk_real min1;
        rmk_real sum1;
        if (!rmk_smooth_opt_candidate(m, sdf, v, tg, k, c)) {
            continue;
        }
        fan_q_at(m, v, c, floor, &min1, &sum1);
        if (!(min1 >= floor) || !(sum1 > sum0) || !rmk_slots_move_ok(m, v, c)) {
            continue;
        }
        p[0] = c[0];
        p[1] = c[1];
        return true;
    }
    return false;
}

/* Triangles around v (at most RMK_OPS_MAX_DEGREE + 1); *boundary says
 * whether the fan is open. */
static unsigned fan_degree(const rmk_mesh2 *m, rmk_index v, bool *boundary)
{
    rmk_index e0 = m->vtri[v];
    rmk_index e = e0;
    unsigned k;
    for (k = 1u; k <= RMK_OPS_MAX_DEGREE; k++) { /* bound: RMK_OPS_MAX_DEGREE triangles */
        e = rmk_edge_turn_ccw(m, e);
        if (e == RMK_NONE) {
            *boundary = true;
            return k;
        }
        if (e == e0) {
            *boundary = false;
            return k;
        }
    }
    *boundary = false;
    return RMK_OPS_MAX_DEGREE + 1u;
}

/* Polish: an interior vertex v with seven or more triangles: each interior
 * edge v -> w whose flip lowers the valence energy (sum of (d - 6)^2 over
 * the quad's four vertices, all interior) gets flip_relax; the first kept. */
static bool polish_valence(rmk_remesh *r, rmk_index v)
{
    rmk_mesh2 *m = r->mesh;
    bool bv;
    unsigned dv;
    unsigned k;
    if (!rmk_mesh2_vertex_live(m, v) ||
        (m->vflag[v] & (RMK_VF_BOUNDARY | RMK_VF_FIXED | RMK_VF_CORNER)) != 0u) {
        return false;
    }
    dv = fan_degree(m, v, &bv);
    if (bv || dv < 7u || dv > RMK_OPS_MAX_DEGREE) {
        return false;
    }
    for (k = 0u; k < dv; k++) { /* bound: dv <= RMK_OPS_MAX_DEGREE edges */
        rmk_index e = m->vtri[v];
        rmk_index q4[4];
        unsigned d[4];
        bool b[4];
        unsigned j;
        int before = 0;
        int after = 0;
        for (j = 0u; j < k; j++) { /* bound: dv */
            e = rmk_edge_turn_ccw(m, e);
        }
        if (m->adj[e] == RMK_NONE) {
            continue;
        }
        quad_of(m, e, q4); /* c, d, a = v, b = w */
        for (j = 0u; j < 4u; j++) { /* bound: 4 */
            d[j] = fan_degree(m, q4[j], &b[j]);
            if (b[j]) {
                break;
            }
        }
        if (j < 4u) {
            continue;
        }
        for (j = 0u; j < 4u; j++) { /* bound: 4 */
            int dj = (int)d[j] - 6;
            int nj = (int)d[j] + (j < 2u ? 1 : -1) - 6;
            before += dj * dj;
            after += nj * nj;
        }
        if (after < before && flip_relax(r, e)) {
            return true;
        }
    }
    return false;
}

/* ------------------------------------------------- the worst-fan search
 *
 * The polish rounds' moves try four candidate points; at the worst
 * triangles that leaves q below what the vertex positions allow (a
 * boundary vertex with two triangles on a straight side reaches the
 * right isosceles 0.828 only by sliding along the side). So after them,
 * each vertex whose fan's min q is within RMK_REMESH_WORST_BAND of the
 * mesh's min q gets a compass search on its fan's min q: steps along 8
 * directions (a boundary vertex: both ways along its boundary chord, the
 * point projected onto phi = 0), the first that raises the fan's min q
 * (and that the move guard allows; an interior vertex stays strictly
 * inside) is taken and tried again, else the step is halved; at most
 * RMK_REMESH_WORST_LEVELS step sizes, RMK_REMESH_WORST_TRIES moves per
 * size. The fan's min only rises, so the mesh's min q never drops. */

/* Can v go to c? The guard of every move, an interior vertex strictly
 * inside, coordinates in range. */
static bool worst_ok(const rmk_remesh *r, rmk_index v, const rmk_real c[2], bool boundary)
{
    const rmk_sdf *sdf = move_sdf(r, v);
    if (!coord_in_range(c[0]) || !coord_in_range(c[1])) {
        return false;
    }
    if (!boundary && sdf != NULL && sdf->phi != NULL && !(sdf->phi(c, sdf->ctx) < R0)) {
        return false;
    }
    return rmk_slots_move_ok(r->mesh, v, c);
}

/* The compass search of v (see above). Returns the number of fan
 * evaluations (the work units). */
static size_t worst_search(rmk_remesh *r, rmk_index v, rmk_real floor, bool *moved)
{
    /* the compass directions of an interior vertex */
    static const rmk_real worst_dirs[8][2] = {
        { RMK_R(1.0), RMK_R(0.0) },
        { RMK_R(0.70710678118654752), RMK_R(0.70710678118654752) },
        { RMK_R(0.0), RMK_R(1.0) },
        { RMK_R(-0.70710678118654752), RMK_R(0.70710678118654752) },
        { RMK_R(-1.0), RMK_R(0.0) },
        { RMK_R(-0.70710678118654752), RMK_R(-0.70710678118654752) },
        { RMK_R(0.0), RMK_R(-1.0) },
        { RMK_R(0.70710678118654752), RMK_R(-0.70710678118654752) }
    };
    rmk_mesh2 *m = r->mesh;
    const rmk_sdf *sdf = r->prm.sdf;
    rmk_real *p = &m->xy[2u * (size_t)v];
    rmk_real q0;
    rmk_real s0;
    rmk_real step;
    rmk_real dir[8][2];
    unsigned ndir;
    unsigned lev;
    bool boundary;
    size_t evals = 1u;
    *moved = false;
    if ((m->vflag[v] & (RMK_VF_FIXED | RMK_VF_CORNER)) != 0u) {
        return 0u;
    }
    boundary = (m->vflag[v] & RMK_VF_BOUNDARY) != 0u;
    if (boundary && (sdf == NULL || sdf->phi == NULL)) {
        return 0u;
    }
    fan_q_at(m, v, p, RMK_R(-1.0), &q0, &s0);
    if (!(q0 < floor + RMK_REMESH_WORST_BAND) || !(q0 > R0)) {
        return evals;
    }
    {
        /* the step: an eighth of the shortest edge from v; the boundary
         * chord n2 -> n0 for a boundary vertex */
        rmk_index e0 = m->vtri[v];
        rmk_index e = e0;
        rmk_index last = e0;
        unsigned k;
        rmk_real lmin = R0;
        for (k = 0u; k < RMK_OPS_MAX_DEGREE; k++) { /* bound: RMK_OPS_MAX_DEGREE triangles */
            const rmk_real *b = &m->xy[2u * (size_t)rmk_edge_dest(m, e)];
            rmk_real dx = b[0] - p[0];
            rmk_real dy = b[1] - p[1];
            rmk_real l2 = dx * dx + dy * dy;
            if (k == 0u || l2 < lmin) {
                lmin = l2;
            }
            last = e;
            e = rmk_edge_turn_ccw(m, e);
            if (e == RMK_NONE || e == e0) {
                break;
            }
        }
        s0 = rmk_sqrt(lmin) * RMK_R(0.125);
        if (boundary) {
            const rmk_real *n0 = &m->xy[2u * (size_t)rmk_edge_dest(m, e0)];
            const rmk_real *n2 = &m->xy[2u * (size_t)m->tri[rmk_edge_prev(last)]];
            rmk_real tx = n0[0] - n2[0];
            rmk_real ty = n0[1] - n2[1];
            rmk_real tl = rmk_sqrt(tx * tx + ty * ty);
            if (!(tl > R0)) {
                return evals;
            }
            dir[0][0] = tx / tl;
            dir[0][1] = ty / tl;
            dir[1][0] = -dir[0][0];
            dir[1][1] = -dir[0][1];
            ndir = 2u;
        } else {
            for (k = 0u; k < 8u; k++) { /* bound: 8 directions */
                dir[k][0] = worst_dirs[k][0];
                dir[k][1] = worst_dirs[k][1];
            }
            ndir = 8u;
        }
    }
    if (!(s0 > R0)) {
        return evals;
    }
    step = s0;
    for (lev = 0u; lev < RMK_REMESH_WORST_LEVELS; lev++) { /* bound: LEVELS step sizes */
        unsigned tries;
        for (tries = 0u; tries < RMK_REMESH_WORST_TRIES; tries++) { /* bound: TRIES moves */
            unsigned k;
            bool better = false;
            for (k = 0u; k < ndir && !better; k++) { /* bound: 8 directions */
                rmk_real c[2];
                rmk_real q1;
                rmk_real s1;
                c[0] = p[0] + step * dir[k][0];
                c[1] = p[1] + step * dir[k][1];
                if (boundary) {
                    rmk_project_params pp;
                    pp.h = step;
                    pp.tol = RMK_R(16.0) * RMK_REAL_EPSILON * (step + rmk_abs(c[0]) + rmk_abs(c[1]));
                    pp.max_iter = RMK_SMOOTH_PROJECT_STEPS;
                    if (rmk_project_point(sdf, c, &pp, c, NULL) != RMK_OK) {
                        continue;
                    }
                }
                if (c[0] == p[0] && c[1] == p[1]) {
                    continue;
                }
                evals++;
                fan_q_at(m, v, c, q0, &q1, &s1);
                if (q1 > q0 && worst_ok(r, v, c, boundary)) {
                    p[0] = c[0];
                    p[1] = c[1];
                    q0 = q1;
                    better = true;
                    *moved = true;
                }
            }
            if (!better) {
                break;
            }
        }
        step *= RMK_R(0.5);
    }
    return evals;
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

/* The four vertices of flipped edge e's quad: NEXT and ACT_FLIP. */
static void mark_act_quad(rmk_remesh *r, rmk_index e)
{
    rmk_index q4[4];
    unsigned k;
    quad_of(r->mesh, e, q4);
    for (k = 0u; k < 4u; k++) { /* bound: 4 vertices */
        act_mark(r, q4[k], RMK_SMOOTH_ACT_NEXT | ACT_FLIP);
    }
}

/* The flip test of one interior edge in an iteration's flip sweep: the
 * Delaunay pre-test, then rmk_mesh2_flip_if; a flip marks its quad's
 * vertices (their springs change; ACT_FLIP: their edges are tested again). */
static int flip_test(rmk_remesh *r, rmk_index e, bool *flipped)
{
    rmk_mesh2 *m = r->mesh;
    rmk_index q4[4];
    unsigned k;
    int st;
    *flipped = false;
    if (m->adj[e] == RMK_NONE ||
        (r->prm.flip_rule == RMK_FLIP_DELAUNAY && delaunay_kept(m, e))) {
        return RMK_OK;
    }
    quad_of(m, e, q4);
    st = rmk_mesh2_flip_if(m, e, r->prm.flip_rule, r->prm.flip_margin, flipped, NULL);
    if (*flipped) {
        r->flips_in_pass++;
        r->report.flips++;
        for (k = 0u; k < 4u; k++) { /* bound: 4 vertices */
            act_mark(r, q4[k], RMK_SMOOTH_ACT_NEXT | ACT_FLIP);
        }
    }
    return st;
}

/* Will the active-set flip pass visit b after v in this pass? A marked
 * vertex of a higher slot: it tests its spokes then (the positions do not
 * move during a sweep, and a flip in between marks its quad), so v leaves
 * the edges that b's walk covers (v -> b, and the link edges at b) to it. */
static bool flip_later(const rmk_remesh *r, rmk_index v, rmk_index b)
{
    return b > v && (r->act[b] & (RMK_SMOOTH_ACT_MOVED | ACT_FLIP)) != 0u;
}

/* The flip sweep at vertex v (active set): its spokes and the link edges
 * opposite it, i.e. every edge whose quad has v; the walk starts again
 * after a flip (v's fan changed), at most RMK_OPS_MAX_DEGREE times; a walk
 * is at most RMK_OPS_MAX_DEGREE triangles with two tests each. When the
 * last walk flipped nothing, v's ACT_FLIP mark (from its own flips) goes. */
static int flip_vertex(rmk_remesh *r, rmk_index v)
{
    rmk_mesh2 *m = r->mesh;
    unsigned walk;
    int st = RMK_OK;
    r->act[v] = (uint8_t)(r->act[v] & ~(RMK_SMOOTH_ACT_MOVED | ACT_FLIP));
    /* bound: RMK_OPS_MAX_DEGREE walks */
    for (walk = 0u; walk < RMK_OPS_MAX_DEGREE && st == RMK_OK; walk++) {
        rmk_index e0 = m->vtri[v];
        rmk_index e = e0;
        unsigned k;
        bool flipped = false;
        /* bound: RMK_OPS_MAX_DEGREE triangles */
        for (k = 0u; k < RMK_OPS_MAX_DEGREE && !flipped && st == RMK_OK; k++) {
            rmk_index en = rmk_edge_next(e);
            bool later_b = flip_later(r, v, m->tri[en]);
            if (!later_b) {
                st = flip_test(r, e, &flipped); /* the spoke v -> b */
            }
            if (!flipped && st == RMK_OK && !later_b && !flip_later(r, v, m->tri[rmk_edge_prev(e)])) {
                st = flip_test(r, en, &flipped); /* the link edge b -> c */
            }
            if (!flipped) {
                e = rmk_edge_turn_ccw(m, e);
                if (e == RMK_NONE || e == e0) {
                    break;
                }
            }
        }
        if (!flipped) {
            r->act[v] = (uint8_t)(r->act[v] & ~ACT_FLIP); /* every edge at v tested since */
            break;
        }
    }
    return st;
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
    prm->mean_sweeps = RMK_REMESH_MEAN_SWEEPS;
    prm->valence_every = RMK_REMESH_VALENCE_EVERY;
    prm->active_tol = RMK_REMESH_ACTIVE_TOL;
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
           rmk_isfinite(p->active_tol) && p->active_tol >= R0 &&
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
    d->inserted = s->inserted;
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
    r->dopt.mark = NULL; /* set once the active-set bytes are taken */
    r->dopt.mark_bits = ACT_TOPO;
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
    /* an interior vertex without a boundary neighbour moves inside the
     * polygon of its neighbours, so inside the domain: no phi call for it
     * (rmk_smooth.h, step 4; docs/remesh.md, "Round 5") */
    sp.inside = RMK_SMOOTH_INSIDE_NEAR;
    /* forward differences in the boundary projection: 1 + 3 steps phi
     * calls instead of 1 + 5 (exact on a straight side; on the six
     * CASES.md cases the same or better q, docs/remesh.md, "Round 5") */
    sp.project_diff = RMK_SMOOTH_DIFF_FORWARD;
    st = rmk_smooth_begin(&r->smooth, mesh, arena, &sp);
    if (st != RMK_OK) {
        return st;
    }
    /* after the spring buffer: rmk_smooth_end's rollback returns both */
    r->act = (uint8_t *)rmk_arena_alloc(
        arena, RMK_ARENA_ARRAY_BYTES((size_t)mesh->max_vertices, 1u), RMK_ARENA_ALIGN);
    if (r->act == NULL) {
        (void)rmk_smooth_end(&r->smooth, arena);
        return RMK_E_NOMEM;
    }
    for (v = 0u; v < (size_t)mesh->max_vertices; v++) { /* bound: max_vertices slots */
        r->act[v] = (uint8_t)ACT_TOPO; /* everything moves and is tested at first */
    }
    r->flip_full = true;
    r->act_all_next = false;
    r->dopt.mark = r->act;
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
    r->prm.mean_sweeps = prm->mean_sweeps;
    r->prm.valence_every = prm->valence_every;
    r->prm.active_tol = prm->active_tol;
    r->valence_next = 0u;
    r->floor_q = R0;
    r->low_q = R0;
    r->low_marking = false;
    r->worst_round = 0u;
    r->polish_round = 0u;
    r->dirty = NULL;
    r->dirty_mark = 0u;
    r->moved_acc = RMK_REMESH_FLIP_TTOL; /* the first iteration sweeps */
    r->stall_q = RMK_R(-1.0);
    r->stop_why = RMK_REMESH_RUNNING;
    r->bfix_done = false;
    r->dens_ended = false;
    r->density_next = 0u;
    r->density_soon = false;
    r->density_big = false;
    r->early_q = R0;
    r->early_at = 0u;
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
    r->report.inserted = 0u;
    return RMK_OK;
}

/* Starts a spring iteration (lagged: no edge changed since the last one).
 * q is measured only when something reads it: a quality goal, the stall
 * check (every RMK_REMESH_STALL_EVERY iterations) or the last iteration. */
static int smooth_start(rmk_remesh *r, bool lagged, size_t *used)
{
    size_t next = r->report.iterations + 1u;
    int st = lagged ? rmk_smooth_restart_lagged(&r->smooth) : rmk_smooth_restart(&r->smooth);
    if (st == RMK_OK && act_on(r)) {
        /* every vertex while density passes come (partial springs between
         * them cost the 93k-triangle band min q 0.828 -> 0.800 for 12 %
         * fewer instructions, docs/remesh.md, "Round 5"), after a stop
         * test in a partial iteration, and when more than half would move:
         * gathering the forces at a vertex evaluates an edge from both
         * ends, the whole sweep once. A density pass marks the fans it
         * changed (the last one may come at density_until). */
        bool all = r->density_on || r->act_all_next;
        r->act_all_next = false;
        if (!all) {
            size_t v;
            size_t n = 0u;
            for (v = 0u; v < (size_t)r->mesh->nv; v++) { /* bound: nv vertex slots */
                n += (r->act[v] & RMK_SMOOTH_ACT_NEXT) != 0u ? 1u : 0u;
            }
            *used += (size_t)r->mesh->nv;
            all = n > (size_t)r->mesh->nv / 2u;
        }
        st = rmk_smooth_set_active(&r->smooth, r->act, r->prm.active_tol, all);
    }
    if (st == RMK_OK && !(r->prm.q_min_goal > R0) && !(r->prm.q_mean_goal > R0) &&
        next % RMK_REMESH_STALL_EVERY != 0u && next < r->prm.max_iter &&
        !(r->dens_ended && r->bfix_done && r->early_at == 0u) && next != r->early_at) {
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
        if (r->dirty != NULL) {
            r->stage = ST_PINIT;
        }
    }
}

/* The decision after a completed spring iteration. */
static void after_iteration(rmk_remesh *r, const rmk_smooth_report *sr)
{
    rmk_remesh_report *rep = &r->report;
    bool stalled = false;
    bool settled;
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
        rmk_real gain = rmk_max(RMK_REMESH_STALL_GAIN,
                                RMK_REMESH_STALL_REL * (RMK_R(1.0) - sr->mean_q));
        stalled = r->stall_q >= R0 && sr->mean_q - r->stall_q < gain;
        r->stall_q = sr->mean_q;
    }
    if (r->early_at > 0u && rep->iterations == r->early_at) {
        /* the early test after a density phase with a big pass, again
         * every RMK_REMESH_STALL_EARLY_GAP iterations before
         * RMK_REMESH_STALL_FROM while the mean still gains */
        rmk_real gain = rmk_max(RMK_REMESH_STALL_GAIN,
                                RMK_REMESH_STALL_REL * (RMK_R(1.0) - sr->mean_q));
        stalled = stalled || sr->mean_q - r->early_q < gain;
        if (!stalled && rep->iterations + RMK_REMESH_STALL_EARLY_GAP < RMK_REMESH_STALL_FROM) {
            r->early_q = sr->mean_q;
            r->early_at = rep->iterations + RMK_REMESH_STALL_EARLY_GAP;
        }
    } else if (r->dens_ended && r->bfix_done && r->early_at == 0u) {
        /* the first iteration after the boundary count correction that
         * follows a density phase with a big pass: the
         * reference of the early test, RMK_REMESH_STALL_EARLY_GAP later */
        r->dens_ended = false;
        r->early_q = sr->mean_q;
        r->early_at = rep->iterations + RMK_REMESH_STALL_EARLY_GAP;
    } else {
        /* no early test here */
    }
    settled = sr->max_move < r->prm.dptol && sr->max_boundary < r->prm.dptol;
    if (settled && r->smooth.act != NULL && !r->smooth.act_all) {
        /* the moves of an active-set iteration are of its ON part: the
         * next iteration moves every vertex and decides */
        settled = false;
        r->act_all_next = true;
    }
    if (!r->density_on && (stalled || settled)) {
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
    size_t slots = (size_t)r->mesh->nv;
    size_t changed = dr->splits + dr->collapses;
    bool soon = r->density_soon; /* this pass came RMK_REMESH_DENSITY_SOON after a big one */
    int st = rmk_density_end(&r->dens, r->arena);
    r->dens_active = false;
    r->report.density_passes++;
    r->report.splits += dr->splits;
    r->report.collapses += dr->collapses;
    if (dr->capacity_full) {
        r->report.capacity_full = true;
    }
    r->density_soon = changed > slots / RMK_REMESH_DENSITY_BIG &&
                      RMK_REMESH_DENSITY_SOON < r->prm.density_every;
    if (r->density_soon) {
        /* much left to do: the next pass sooner (RMK_REMESH_DENSITY_SOON) */
        r->density_big = true;
        r->density_next = r->report.iterations + RMK_REMESH_DENSITY_SOON;
    }
    if (changed == 0u || (RMK_REMESH_DENSITY_QUIET > 0u && !soon &&
                          changed <= slots / RMK_REMESH_DENSITY_QUIET)) {
        /* nothing changed, or next to nothing (RMK_REMESH_DENSITY_QUIET)
         * in a pass that came density_every iterations after the last */
        r->density_on = false;
        /* a density phase with a big pass (the mesh was far from its
         * sizes): the early stall test (after_iteration) */
        r->dens_ended = r->density_big;
    }
    r->flip_full = true; /* the pass changed fans everywhere: every edge */
    r->stage = ST_FLIP;
    r->flip_cursor = 0u;
    r->flip_pass = 0u;
    r->flips_in_pass = 0u;
    return st;
}

/* The polish's sweeps over the triangle slots (ST_PLOW, ST_PFLOOR, ST_PQ):
 * the next live triangle from flip_cursor while the budget lasts, one unit
 * per slot; *t and *q are its slot and its quality. False at the end of the
 * slots or of the budget. */
static bool next_quality(rmk_remesh *r, size_t budget, size_t *used, size_t *t, rmk_real *q)
{
    const rmk_mesh2 *m = r->mesh;
    while (r->flip_cursor < (size_t)m->nt && *used < budget) { /* bound: nt slots */
        size_t s = r->flip_cursor;
        r->flip_cursor++;
        (*used)++;
        if (m->tri[3u * s] != RMK_NONE) {
            *t = s;
            *q = rmk_mesh2_triangle_quality(m, (rmk_index)s);
            return true;
        }
    }
    return false;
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
            if (r->density_on && r->report.iterations >= r->density_next) {
                r->density_next = r->report.iterations + r->prm.density_every;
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
                if (r->prm.valence_every > 0u && r->prm.sdf != NULL) {
                    used += (size_t)m->nv;
                    (void)valence_insert(r);
                    r->valence_next = r->report.iterations + r->prm.valence_every;
                }
                r->moved_acc = RMK_REMESH_FLIP_TTOL; /* sweep the flips now */
            } else if (r->valence_next > 0u && r->report.iterations >= r->valence_next) {
                r->valence_next = r->report.iterations + r->prm.valence_every;
                used += (size_t)m->nv;
                (void)valence_insert(r); /* flips around each insertion: no sweep needed */
            } else if (r->moved_acc < RMK_REMESH_FLIP_TTOL) {
                st = smooth_start(r, true, &used); /* no edge has changed since the last one */
            } else {
                r->stage = ST_FLIP;
                r->flip_cursor = 0u;
                r->flip_pass = 0u;
                r->flips_in_pass = 0u;
                if (act_on(r) && !r->flip_full) {
                    /* a vertex's test covers ~12 edges, a whole sweep ~3
                     * per vertex: with more than a quarter marked, whole */
                    size_t v;
                    size_t n = 0u;
                    for (v = 0u; v < (size_t)m->nv; v++) { /* bound: nv vertex slots */
                        n += (r->act[v] & (RMK_SMOOTH_ACT_MOVED | ACT_FLIP)) != 0u ? 1u : 0u;
                    }
                    used += (size_t)m->nv;
                    r->flip_full = n > (size_t)m->nv / 4u;
                }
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
            if (act_on(r) && !r->flip_full) {
                /* active set: the vertex slots with a mark, their edges;
                 * a tight loop over the slots the budget allows */
                size_t v0 = r->flip_cursor;
                size_t end = (size_t)m->nv;
                size_t i;
                if (end - v0 > budget - used) {
                    end = v0 + (budget - used);
                }
                /* bound: nv slots */
                for (i = v0; i < end && st == RMK_OK; i++) {
                    if ((r->act[i] & (RMK_SMOOTH_ACT_MOVED | ACT_FLIP)) != 0u &&
                        rmk_mesh2_vertex_live(m, (rmk_index)i)) {
                        st = flip_vertex(r, (rmk_index)i);
                    }
                }
                used += i - v0;
                r->flip_cursor = i;
                if (r->flip_cursor >= (size_t)m->nv && st == RMK_OK) {
                    r->flip_pass++;
                    r->flip_cursor = 0u;
                    if (r->flips_in_pass == 0u || r->flip_pass >= r->prm.flip_passes) {
                        r->stage = ST_REPAIR;
                    }
                    r->flips_in_pass = 0u;
                }
            } else if (r->flip_cursor < 3u * (size_t)m->nt) {
                /* a whole pass: a tight loop over the half-edge slots the
                 * budget allows (the same order and units as one per round) */
                /* (local cursor and end: the slots this call may visit) */
                size_t e0 = r->flip_cursor;
                size_t end = 3u * (size_t)m->nt;
                size_t i;
                size_t t3 = e0 - e0 % 3u; /* the first half-edge of i's triangle */
                bool delaunay = r->prm.flip_rule == RMK_FLIP_DELAUNAY;
                if (end - e0 > budget - used) {
                    end = e0 + (budget - used);
                }
                /* bound: 3 nt half-edge slots */
                for (i = e0; i < end && st == RMK_OK; i++) {
                    rmk_index e = (rmk_index)i;
                    if (i - t3 == 3u) {
                        t3 = i;
                    }
                    if (m->tri[t3] != RMK_NONE && m->adj[i] != RMK_NONE &&
                        e < m->adj[i] && !(delaunay && delaunay_kept(m, e))) {
                        bool flipped = false;
                        st = rmk_mesh2_flip_if(m, e, r->prm.flip_rule, r->prm.flip_margin,
                                               &flipped, NULL);
                        if (flipped) {
                            r->flips_in_pass++;
                            r->report.flips++;
                            if (r->act != NULL) {
                                mark_act_quad(r, e);
                            }
                        }
                    }
                }
                used += i - e0;
                r->flip_cursor = i;
            } else {
                r->flip_pass++;
                r->flip_cursor = 0u;
                if (act_on(r)) {
                    /* every edge was tested: the moves are seen (MOVED
                     * goes); only an edge near a flip of this pass, whose
                     * quad it marked ACT_FLIP, can have changed, so the
                     * next passes test only around those (vertex slots) */
                    unsigned drop = RMK_SMOOTH_ACT_MOVED;
                    unsigned keep;
                    size_t v;
                    if (r->flips_in_pass == 0u) {
                        drop |= ACT_FLIP;
                    }
                    keep = ~drop;
                    for (v = 0u; v < (size_t)m->nv; v++) { /* bound: nv vertex slots */
                        r->act[v] = (uint8_t)(r->act[v] & keep);
                    }
                    used += (size_t)m->nv;
                    r->flip_full = false;
                }
                if (r->flips_in_pass == 0u || r->flip_pass >= r->prm.flip_passes) {
                    r->stage = ST_REPAIR;
                    r->flip_full = false;
                }
                r->flips_in_pass = 0u;
            }
            break;
        case ST_REPAIR:
            /* over the vertex slots: a boundary vertex's vtri is its
             * outgoing boundary half-edge, so each boundary edge once */
            /* bound: nv slots */
            while (r->flip_cursor < (size_t)m->nv && used < budget && st == RMK_OK) {
                rmk_index v = (rmk_index)r->flip_cursor;
                r->flip_cursor++;
                used++;
                if ((m->vflag[v] & (RMK_VF_BOUNDARY | RMK_VF_DELETED)) == RMK_VF_BOUNDARY &&
                    r->prm.sdf != NULL && m->adj[m->vtri[v]] == RMK_NONE) {
                    st = repair_edge(r, m->vtri[v]);
                }
            }
            if (r->flip_cursor >= (size_t)m->nv && st == RMK_OK) {
                st = smooth_start(r, false, &used);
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
        case ST_PINIT:
            while (r->flip_cursor < (size_t)m->nt && used < budget) { /* bound: nt slots */
                dirty_first(r, r->flip_cursor);
                r->flip_cursor++;
                used++;
            }
            if (r->flip_cursor >= (size_t)m->nt) {
                r->flip_cursor = 0u;
                r->stage = ST_PTOPO;
            }
            break;
        case ST_PTOPO:
            if (r->flip_cursor < (size_t)m->nv) {
                rmk_index v = (rmk_index)r->flip_cursor;
                r->flip_cursor++;
                used++;
                if (rmk_mesh2_vertex_live(m, v) && round_at(r, v) && dirty_take(r, v, DIRTY_TOPO) &&
                    !polish_vertex(r, v) && !polish_vertex4(r, v)) {
                    if (!polish_valence(r, v)) {
                        (void)polish_boundary(r, v);
                    }
                }
            } else {
                r->stage = ST_PFLIP;
                r->flip_cursor = 0u;
                r->flip_pass = 0u;
                r->flips_in_pass = 0u;
            }
            break;
        case ST_PFLIP:
            /* a tight loop over the half-edge slots the budget allows */
            {
                size_t e0 = r->flip_cursor;
                size_t end = 3u * (size_t)m->nt;
                size_t i;
                size_t t3 = e0 - e0 % 3u; /* the first half-edge of i's triangle */
                if (end - e0 > budget - used) {
                    end = e0 + (budget - used);
                }
                if (e0 == 0u && end > 0u) {
                    dirty_next_pass(r);
                }
                /* bound: 3 nt slots */
                for (i = e0; i < end && st == RMK_OK; i++) {
                    rmk_index e = (rmk_index)i;
                    if (i - t3 == 3u) {
                        t3 = i;
                    }
                    if (m->tri[t3] != RMK_NONE && m->adj[i] != RMK_NONE &&
                        e < m->adj[i] && quad_dirty(r, e)) {
                        bool flipped = false;
                        st = rmk_mesh2_flip_if(m, e, RMK_FLIP_QUALITY, r->prm.flip_margin,
                                               &flipped, NULL);
                        if (flipped) {
                            r->flips_in_pass++;
                            r->report.flips++;
                            mark_quad(r, e, DIRTY_OPT | DIRTY_FLIPS | DIRTY_TOPO);
                        }
                    }
                }
                used += i - e0;
                r->flip_cursor = i;
            }
            if (r->flip_cursor >= 3u * (size_t)m->nt && st == RMK_OK) {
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
                if (rmk_mesh2_vertex_live(m, v) && round_at(r, v) && dirty_take(r, v, DIRTY_OPT)) {
                    st = rmk_smooth_vertex_opt_below(m, move_sdf(r, v), v, RMK_REMESH_OPT_BAND,
                                                     &moved);
                    if (moved) {
                        r->report.polish_moves++;
                        mark_star(r, v, DIRTY_OPT | DIRTY_TOPO);
                        mark(r, v, DIRTY_FLIPS);
                    }
                }
            } else {
                r->polish_round++;
                r->flip_cursor = 0u;
                if (r->polish_round >= r->prm.polish_rounds) {
                    r->stage = ST_PFLOOR;
                    r->worst_round = 0u;
                    r->sum_q = R0;
                    r->nq = 0u;
                } else if (r->polish_round == 1u && r->dirty != NULL) {
                    r->stage = ST_PLOW;
                    r->nq = 0u;
                    r->low_marking = false;
                } else {
                    r->stage = ST_PTOPO;
                }
            }
            break;
        case ST_PLOW: {
            /* two sweeps over the triangle slots: the min q, then the
             * corners of the triangles within RMK_REMESH_LOW_BAND of it and
             * their neighbours get DIRTY_LOW */
            size_t t;
            rmk_real q;
            while (next_quality(r, budget, &used, &t, &q)) { /* bound: nt slots (one per call) */
                if (!r->low_marking) {
                    if (r->nq == 0u || q < r->low_q) {
                        r->low_q = q;
                    }
                    r->nq++;
                } else if (q < r->low_q + RMK_REMESH_LOW_BAND) {
                    const rmk_index *c = &m->tri[3u * t];
                    mark_star(r, c[0], DIRTY_LOW);
                    mark_star(r, c[1], DIRTY_LOW);
                    mark_star(r, c[2], DIRTY_LOW);
                } else {
                    /* not near the worst */
                }
            }
            if (r->flip_cursor >= (size_t)m->nt) {
                r->flip_cursor = 0u;
                if (r->low_marking) {
                    r->stage = ST_PTOPO;
                    r->nq = 0u;
                }
                r->low_marking = true;
            }
            break;
        }
        case ST_PFLOOR: {
            /* the last floor sweep before the mean sweeps also marks their
             * first tries (mean_marks_take) */
            bool mean_marks = r->dirty != NULL && r->prm.mean_sweeps > 0u &&
                              r->worst_round + 1u > (unsigned)RMK_REMESH_WORST_ROUNDS;
            size_t t;
            rmk_real q;
            while (next_quality(r, budget, &used, &t, &q)) { /* bound: nt slots (one per call) */
                if (r->nq == 0u || q < r->floor_q) {
                    r->floor_q = q;
                }
                r->nq++;
                if (mean_marks && q < RMK_REMESH_MEAN_SKIP + RMK_REMESH_MEAN_MARGIN) {
                    const rmk_index *c = &m->tri[3u * t];
                    mark(r, c[0], DIRTY_MEANQ);
                    mark(r, c[1], DIRTY_MEANQ);
                    mark(r, c[2], DIRTY_MEANQ);
                }
            }
            if (r->flip_cursor >= (size_t)m->nt) {
                r->flip_cursor = 0u;
                r->nq = 0u;
                if (r->worst_round + 1u <= (unsigned)RMK_REMESH_WORST_ROUNDS) {
                    r->stage = ST_PWORST;
                    r->worst_round++;
                } else if (r->prm.mean_sweeps > 0u) {
                    r->stage = ST_PMEAN;
                    r->polish_round = 0u;
                    used += mean_marks_take(r);
                } else {
                    r->stage = ST_PQ;
                    r->sum_q = R0;
                }
            }
            break;
        }
        case ST_PWORST:
            /* over the triangles: the corners of one within the band of
             * the floor are searched (a vertex with several such triangles
             * more than once; the later searches start from its new place) */
            if (r->flip_cursor < (size_t)m->nt) {
                size_t t = r->flip_cursor;
                r->flip_cursor++;
                used++;
                if (m->tri[3u * t] != RMK_NONE) {
                    const rmk_index *c = &m->tri[3u * t];
                    rmk_real q = rmk_mesh2_triangle_quality(m, (rmk_index)t);
                    unsigned k;
                    bool bad = q < r->floor_q + RMK_REMESH_WORST_BAND;
                    for (k = 0u; bad && k < 3u; k++) { /* bound: 3 corners */
                        bool moved = false;
                        used += worst_search(r, c[k], r->floor_q, &moved);
                        if (moved) {
                            r->report.polish_moves++;
                            mark_star(r, c[k], DIRTY_MEAN);
                        }
                    }
                }
            } else {
                r->stage = ST_PFLOOR;
                r->flip_cursor = 0u;
                r->nq = 0u;
            }
            break;
        case ST_PMEAN:
            if (r->flip_cursor < (size_t)m->nv) {
                rmk_index v = (rmk_index)r->flip_cursor;
                r->flip_cursor++;
                used++;
                if (rmk_mesh2_vertex_live(m, v) && dirty_take(r, v, DIRTY_MEAN) &&
                    mean_move(r, v, r->floor_q)) {
                    r->report.polish_moves++;
                    mark_star(r, v, DIRTY_MEAN);
                }
            } else {
                r->polish_round++;
                r->flip_cursor = 0u;
                if (r->polish_round >= r->prm.mean_sweeps) {
                    r->stage = ST_PQ;
                    r->sum_q = R0;
                    r->nq = 0u;
                }
            }
            break;
        case ST_PQ: {
            size_t t;
            rmk_real q;
            while (next_quality(r, budget, &used, &t, &q)) { /* bound: nt slots (one per call) */
                if (r->nq == 0u || q < r->report.min_q) {
                    r->report.min_q = q;
                }
                r->sum_q += q;
                r->nq++;
            }
            if (r->flip_cursor >= (size_t)m->nt) {
                if (r->nq > 0u) {
                    r->report.mean_q = r->sum_q / (rmk_real)r->nq;
                }
                r->report.stop = r->stop_why; /* published when all is done */
                dirty_release(r);
                r->stage = ST_DONE;
            }
            break;
        }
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
