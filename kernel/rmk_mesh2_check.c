/*
 * rmk_mesh2_check.c - verifies every invariant of a mesh; reads only.
 *
 * Work: one pass over vertices and triangles, then one fan walk per vertex.
 * The rotation e -> adj[prev(e)] is injective once adj is symmetric, so a
 * walk either comes back to its start or reaches the boundary, and the walks
 * of all vertices together visit each half-edge at most once: O(nv + nt).
 * Only when the fans miss a half-edge does a second, O(nt * max degree),
 * pass locate the vertex whose fan is split.
 */
#include "rmk_mesh2.h"
#include "rmk_math.h"
#include "rmk_predicates.h"
#include "rmk_slots.h"

static int report(rmk_mesh2_check_report *r, rmk_mesh2_fault fault, size_t where)
{
    if (r != NULL) {
        r->fault = fault;
        r->where = where;
    }
    return fault == RMK_MF_NONE ? RMK_OK : RMK_E_INVALID;
}

static bool edge_live(const rmk_mesh2 *m, rmk_index e)
{
    return (size_t)e < 3u * (size_t)m->nt && rmk_mesh2_triangle_live(m, rmk_edge_tri(e));
}

/* Walks the fan of v from vtri[v]. Returns the number of half-edges seen and
 * whether the walk ended at the boundary; stops after `cap` steps. When
 * `target` is met, *found is set. *wraps counts how often the fan's
 * corners cover the direction +x: 1 for an interior vertex of an embedded
 * mesh, at most 1 for a boundary vertex; 2 or more means the fan winds
 * around v more than once (a folded mesh whose triangles all turn
 * counter-clockwise). */
static size_t fan_walk(const rmk_mesh2 *m, rmk_index v, size_t cap, bool *at_boundary,
                       rmk_index target, bool *found, unsigned *wraps)
{
    rmk_index start = m->vtri[v];
    rmk_index e = start;
    size_t steps = 0u;
    const rmk_real *pv = &m->xy[2u * (size_t)v];
    *at_boundary = false;
    *wraps = 0u;
    do { /* bound: cap steps (the callers pass 3 nt) */
        if (e == target) {
            *found = true;
        }
        *wraps += rmk_slots_corner_east(pv, &m->xy[2u * (size_t)m->tri[rmk_edge_next(e)]],
                               &m->xy[2u * (size_t)m->tri[rmk_edge_prev(e)]]);
        steps++;
        e = rmk_edge_turn_ccw(m, e);
        if (e == RMK_NONE) {
            *at_boundary = true;
            break;
        }
        if (!edge_live(m, e) || m->tri[e] != v) {
            break; /* cannot happen once the adjacency checks passed */
        }
    } while (e != start && steps < cap);
    return steps;
}

int rmk_mesh2_check(const rmk_mesh2 *m, rmk_mesh2_check_report *r)
{
    size_t v;
    size_t t;
    size_t k;
    size_t live_edges = 0u;
    size_t fan_edges = 0u;
    size_t dead_v = 0u;
    size_t dead_t = 0u;
    size_t ne;

    if (m == NULL || m->xy == NULL || m->h == NULL || m->tri == NULL || m->adj == NULL ||
        m->vtri == NULL || m->vflag == NULL) {
        return RMK_E_ARG;
    }
    if (m->nv > m->max_vertices || m->nt > m->max_triangles ||
        (size_t)m->max_triangles > RMK_MESH2_MAX_TRIANGLES) {
        return report(r, RMK_MF_COUNTS, 0u);
    }
    ne = 3u * (size_t)m->nt;

    for (v = 0u; v < (size_t)m->nv; v++) { /* bound: nv vertices */
        if (!rmk_mesh2_vertex_live(m, (rmk_index)v)) {
            dead_v++;
            continue;
        }
        if (!rmk_isfinite(m->xy[2u * v]) || !rmk_isfinite(m->xy[2u * v + 1u]) ||
            !rmk_isfinite(m->h[v])) {
            return report(r, RMK_MF_NONFINITE, v);
        }
    }

    for (t = 0u; t < (size_t)m->nt; t++) { /* bound: nt triangles */
        const rmk_index *c = &m->tri[3u * t];
        if (c[0] == RMK_NONE) {
            dead_t++;
            continue;
        }
        for (k = 0u; k < 3u; k++) { /* bound: 3 corners */
            if ((size_t)c[k] >= (size_t)m->nv || !rmk_mesh2_vertex_live(m, c[k])) {
                return report(r, RMK_MF_VERTEX_INDEX, t);
            }
        }
        if (c[0] == c[1] || c[1] == c[2] || c[2] == c[0]) {
            return report(r, RMK_MF_REPEATED, t);
        }
        if (rmk_orient2d(&m->xy[2u * (size_t)c[0]], &m->xy[2u * (size_t)c[1]],
                         &m->xy[2u * (size_t)c[2]]) <= 0) { /* exact */
            return report(r, RMK_MF_ORIENTATION, t);
        }
        live_edges += 3u;
    }

    for (t = 0u; t < (size_t)m->nt; t++) { /* bound: nt triangles */
        if (!rmk_mesh2_triangle_live(m, (rmk_index)t)) {
            continue;
        }
        for (k = 0u; k < 3u; k++) { /* bound: 3 sides */
            rmk_index e = (rmk_index)(3u * t + k);
            rmk_index o = m->adj[e];
            if (o == RMK_NONE) {
                continue;
            }
            if (!edge_live(m, o) || rmk_edge_tri(o) == (rmk_index)t) {
                return report(r, RMK_MF_ADJ_RANGE, e);
            }
            if (m->adj[o] != e) {
                return report(r, RMK_MF_ADJ_SYMMETRY, e);
            }
            if (rmk_edge_org(m, o) != rmk_edge_dest(m, e) || rmk_edge_dest(m, o) != rmk_edge_org(m, e)) {
                return report(r, RMK_MF_ADJ_VERTICES, e);
            }
        }
    }

    for (v = 0u; v < (size_t)m->nv; v++) { /* bound: nv vertices, fan walks of <= 3 nt steps */
        rmk_index e;
        bool at_boundary;
        bool unused = false;
        bool flagged;
        unsigned wraps;
        if (!rmk_mesh2_vertex_live(m, (rmk_index)v)) {
            continue;
        }
        e = m->vtri[v];
        if (e == RMK_NONE || !edge_live(m, e) || m->tri[e] != (rmk_index)v) {
            return report(r, RMK_MF_VTRI, v);
        }
        fan_edges += fan_walk(m, (rmk_index)v, ne, &at_boundary, RMK_NONE, &unused, &wraps);
        flagged = (m->vflag[v] & RMK_VF_BOUNDARY) != 0u;
        if (wraps > 1u || (!at_boundary && wraps != 1u)) {
            return report(r, RMK_MF_WINDING, v);
        }
        if (at_boundary && m->adj[e] != RMK_NONE) {
            return report(r, RMK_MF_VTRI_BOUNDARY, v);
        }
        if (at_boundary != flagged) {
            return report(r, RMK_MF_BOUNDARY_FLAG, v);
        }
    }
    if (fan_edges != live_edges) {
        /* Some half-edge lies in no walked fan: find the first one. */
        for (k = 0u; k < ne; k++) { /* bound: 3 nt half-edges, each a fan walk */
            bool found = false;
            bool at_boundary;
            unsigned wraps;
            rmk_index e = (rmk_index)k;
            if (!edge_live(m, e)) {
                continue;
            }
            (void)fan_walk(m, m->tri[e], ne, &at_boundary, e, &found, &wraps);
            if (!found) {
                return report(r, RMK_MF_FAN, m->tri[e]);
            }
        }
        return report(r, RMK_MF_FAN, 0u);
    }

    /* Free lists: every listed slot is dead, and every dead slot is listed.
     * A dead vertex links the next through vtri, a dead triangle through adj[3t]. */
    {
        size_t n = 0u;
        rmk_index x = m->free_vertex;
        while (x != RMK_NONE) { /* at most dead_v + 1 steps */
            if ((size_t)x >= (size_t)m->nv || rmk_mesh2_vertex_live(m, x) || n > dead_v) {
                return report(r, RMK_MF_FREE_LIST, x);
            }
            n++;
            x = m->vtri[x];
        }
        if (n != dead_v) {
            return report(r, RMK_MF_FREE_LIST, n);
        }
    }
    if (m->free_triangle != RMK_NONE || dead_t != 0u) {
        size_t n = 0u;
        rmk_index x = m->free_triangle;
        while (x != RMK_NONE) { /* at most dead_t + 1 steps */
            if ((size_t)x >= (size_t)m->nt || rmk_mesh2_triangle_live(m, x) || n > dead_t) {
                return report(r, RMK_MF_FREE_LIST, x);
            }
            n++;
            x = m->adj[3u * (size_t)x];
        }
        if (n != dead_t) {
            return report(r, RMK_MF_FREE_LIST, n);
        }
    }
    return report(r, RMK_MF_NONE, 0u);
}

const char *rmk_mesh2_fault_str(rmk_mesh2_fault fault)
{
    switch (fault) {
    case RMK_MF_NONE: return "none";
    case RMK_MF_COUNTS: return "counts above capacity";
    case RMK_MF_VERTEX_INDEX: return "triangle names a bad vertex";
    case RMK_MF_REPEATED: return "triangle repeats a vertex";
    case RMK_MF_ORIENTATION: return "triangle not counter-clockwise";
    case RMK_MF_ADJ_RANGE: return "neighbour out of range";
    case RMK_MF_ADJ_SYMMETRY: return "adjacency not symmetric";
    case RMK_MF_ADJ_VERTICES: return "neighbours do not share the edge";
    case RMK_MF_VTRI: return "vertex link does not leave the vertex";
    case RMK_MF_VTRI_BOUNDARY: return "boundary vertex link not on the boundary";
    case RMK_MF_FAN: return "triangles at a vertex not one fan";
    case RMK_MF_BOUNDARY_FLAG: return "boundary flag disagrees with adjacency";
    case RMK_MF_NONFINITE: return "coordinate or size not finite";
    case RMK_MF_FREE_LIST: return "free list broken";
    case RMK_MF_WINDING: return "triangles wind around a vertex more than once (folded)";
    default: return "unknown fault";
    }
}

/* Is half-edge slot e a boundary half-edge (no twin) of a live triangle?
 * Then *a -> *b are its vertices. */
static bool boundary_half_edge(const rmk_mesh2 *m, size_t e, rmk_index *a, rmk_index *b)
{
    rmk_index he = (rmk_index)e;
    if (m->adj[e] != RMK_NONE || !rmk_mesh2_triangle_live(m, rmk_edge_tri(he))) {
        return false;
    }
    *a = m->tri[e];
    *b = rmk_edge_dest(m, he);
    return true;
}

int rmk_mesh2_boundary_crossings(const rmk_mesh2 *m, size_t *pairs)
{
    size_t ne;
    size_t i;
    size_t n = 0u;
    if (m == NULL || pairs == NULL || m->tri == NULL || m->adj == NULL || m->xy == NULL ||
        m->nt > m->max_triangles || m->nv > m->max_vertices) {
        return RMK_E_ARG;
    }
    ne = 3u * (size_t)m->nt;
    for (i = 0u; i < ne; i++) { /* bound: 3 nt half-edge slots */
        rmk_index a;
        rmk_index b;
        size_t j;
        if (!boundary_half_edge(m, i, &a, &b)) {
            continue;
        }
        for (j = i + 1u; j < ne; j++) { /* bound: 3 nt half-edge slots */
            rmk_index c;
            rmk_index d;
            if (!boundary_half_edge(m, j, &c, &d)) {
                continue;
            }
            if (c == a || c == b || d == a || d == b) {
                continue; /* neighbours along the boundary meet at their vertex */
            }
            if (rmk_segments_meet(&m->xy[2u * (size_t)a], &m->xy[2u * (size_t)b],
                              &m->xy[2u * (size_t)c], &m->xy[2u * (size_t)d])) {
                n++;
            }
        }
    }
    *pairs = n;
    return RMK_OK;
}
