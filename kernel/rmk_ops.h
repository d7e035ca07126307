/*
 * rmk_ops.h - the only ways rmk changes a mesh's connectivity: edge split,
 * edge collapse, edge flip. One operator per file (rmk_split.c,
 * rmk_collapse.c, rmk_flip.c), shared slot management in rmk_slots.c.
 * docs/local_ops.md explains the rules and the bounds.
 *
 * Contract shared by every operator:
 *   - Precondition: the mesh passes rmk_mesh2_check (the operators verify
 *     their arguments, not the whole mesh).
 *   - Atomic: everything is checked before anything is written. When a call
 *     returns an error the mesh is byte for byte unchanged; after RMK_OK the
 *     mesh passes rmk_mesh2_check again (vtri, boundary flags, free lists
 *     included).
 *   - Geometry decisions use the exact rmk_orient2d; the Delaunay test uses
 *     rmk_incircle_certain (see docs/predicates.md). No rounding can make an
 *     operator write an inverted or flat triangle.
 *   - No arena, no scratch: at most a few hundred bytes of stack
 *     (two arrays of RMK_OPS_MAX_DEGREE indices in a collapse).
 *   - `why` (may be NULL) receives RMK_WHY_NONE on success, else the reason
 *     of the failure; the status says the class of the failure:
 *       RMK_E_ARG        mesh NULL, or an argument out of its range
 *       RMK_E_INDEX      the half-edge is out of range or its triangle is dead
 *       RMK_E_CAPACITY   no free vertex or triangle slot left (split)
 *       RMK_E_REFUSED    a rule forbids the operation (why says which)
 *       RMK_E_NONFINITE  the distance function gave NaN/inf (split)
 *       RMK_E_RANGE      the projected point is beyond RMK_MESH2_COORD_MAX
 *
 * Slots: a removed vertex gets vflag = RMK_VF_DELETED and links the next
 * free vertex through vtri[]; a removed triangle gets tri[3t..3t+2] =
 * RMK_NONE and links the next free triangle through adj[3t]. New elements
 * reuse the free lists first (most recently freed first), then the slots at
 * nv / nt, so nv and nt (the high-water marks) only grow when no freed slot
 * is left, and a mesh can be adapted indefinitely within its capacity.
 *
 * An edge is named by one of its half-edges e = 3t + i; org(e) = tri[e],
 * dest(e) = tri[next(e)]. An interior edge has two half-edges, either
 * names it; a boundary edge has only one, running counter-clockwise
 * around the domain.
 *
 * Degree: walks around a vertex stop after RMK_OPS_MAX_DEGREE triangles.
 * An operation that needs a longer walk is refused with RMK_WHY_DEGREE,
 * and a collapse that would leave a vertex with more triangles than that
 * is refused the same way. So every operator's work is O(1) or
 * O(RMK_OPS_MAX_DEGREE), whatever the size of the mesh.
 */
#ifndef RMK_OPS_H
#define RMK_OPS_H

#include <stdbool.h>
#include "rmk_mesh2.h"
#include "rmk_sdf.h"

/* Largest number of triangles around a vertex an operator walks. */
#define RMK_OPS_MAX_DEGREE 64u

/* Newton steps of the boundary projection in a split (each step evaluates
 * phi 5 times: the point and the central differences in x and y). */
#define RMK_SPLIT_PROJECT_STEPS 3u

/* Why an operator did not do what was asked. */
typedef enum rmk_op_why {
    RMK_WHY_NONE = 0,          /* done */
    RMK_WHY_ARG,               /* NULL mesh or bad argument (RMK_E_ARG) */
    RMK_WHY_BAD_EDGE,          /* half-edge out of range or dead (RMK_E_INDEX) */
    RMK_WHY_NO_VERTEX_SLOT,    /* no free vertex slot (RMK_E_CAPACITY) */
    RMK_WHY_NO_TRIANGLE_SLOT,  /* not enough free triangle slots (RMK_E_CAPACITY) */
    RMK_WHY_PROJECTION,        /* phi or its gradient not finite, gradient 0, or (split)
                                  the projected point farther than l/4 from the midpoint */
    RMK_WHY_INVERTS,           /* a triangle would be clockwise or flat (exact) */
    RMK_WHY_CORNER,            /* would remove a RMK_VF_CORNER vertex */
    RMK_WHY_FIXED,             /* would remove a RMK_VF_FIXED vertex */
    RMK_WHY_OFF_BOUNDARY,      /* a boundary vertex would leave the boundary */
    RMK_WHY_BOUNDARY_CHORD,    /* interior edge whose two ends are on the boundary */
    RMK_WHY_LINK,              /* link condition: the result would not be a manifold disc */
    RMK_WHY_DEGREE,            /* a fan longer than RMK_OPS_MAX_DEGREE */
    RMK_WHY_BOUNDARY_EDGE,     /* a boundary edge cannot flip */
    RMK_WHY_NOT_CONVEX,        /* the quad around the edge is not strictly convex */
    RMK_WHY_EDGE_EXISTS,       /* the flipped edge already exists */
    RMK_WHY_NOT_WANTED         /* flip_if: the rule does not ask for the flip */
} rmk_op_why;

/* A short English name, never NULL. */
const char *rmk_op_why_str(rmk_op_why why);

/* ------------------------------------------------------------------ split */

/* Splits the edge of half-edge e = (a -> b) by a new vertex m.
 * Interior edge: its two triangles (a, b, c), (b, a, d) become four,
 * (a, m, c), (m, b, c), (b, m, d), (m, a, d). Boundary edge: (a, b, c)
 * becomes (a, m, c), (m, b, c), and m gets RMK_VF_BOUNDARY.
 * Position: the midpoint of a and b. On a boundary edge with sdf != NULL
 * the midpoint is then projected onto phi = 0 by at most
 * RMK_SPLIT_PROJECT_STEPS Newton steps p <- p - phi grad phi / |grad phi|^2
 * (central differences, step sqrt(eps) |b - a| but at least 16 ulps of p;
 * stops early once |phi| <= eps (|b - a| + |p.x| + |p.y|)). A failed
 * projection (phi or its gradient not finite, gradient 0, point beyond
 * RMK_MESH2_COORD_MAX) is RMK_WHY_PROJECTION.
 * Size: h[m] = (h[a] + h[b]) / 2. Flags: only
 * RMK_VF_BOUNDARY (for a boundary edge).
 * The new triangles must be exactly counter-clockwise, else RMK_E_REFUSED
 * (RMK_WHY_INVERTS) and no change. Slots: one vertex and 2 (interior) or
 * 1 (boundary) triangles, free lists first.
 * *new_vertex (may be NULL) receives m. The half-edge e keeps running from
 * a, now to m. Work O(1) plus 5 * RMK_SPLIT_PROJECT_STEPS calls of phi.
 * Errors: RMK_E_ARG (NULL mesh, sdf with NULL phi), RMK_E_INDEX,
 * RMK_E_CAPACITY (RMK_WHY_NO_VERTEX_SLOT / _NO_TRIANGLE_SLOT),
 * RMK_E_REFUSED (RMK_WHY_INVERTS, or RMK_WHY_PROJECTION for a zero
 * gradient or a projected point farther than l/4 from the midpoint of an
 * edge of length l), RMK_E_NONFINITE (RMK_WHY_PROJECTION: phi or the projected
 * point NaN/inf), RMK_E_RANGE (RMK_WHY_PROJECTION: projected point beyond
 * RMK_MESH2_COORD_MAX). */
int rmk_mesh2_split(rmk_mesh2 *mesh, rmk_index e, const rmk_sdf *sdf, rmk_index *new_vertex,
                    rmk_op_why *why);

/* --------------------------------------------------------------- collapse */

/* Which end of the edge a collapse removes. */
typedef enum rmk_collapse_dir {
    RMK_COLLAPSE_ORG = 0,  /* org(e) is removed and merged into dest(e), which stays */
    RMK_COLLAPSE_DEST = 1, /* dest(e) is removed and merged into org(e), which stays */
    RMK_COLLAPSE_EITHER = 2 /* ORG if allowed, else DEST */
} rmk_collapse_dir;

/* Collapses the edge of half-edge e: the removed vertex u is merged into
 * the kept vertex w, which does not move (position, h and flags of w stay);
 * the edge's two (interior) or one (boundary) triangles disappear.
 * Refused (RMK_E_REFUSED, mesh unchanged) when:
 *   - u is a corner (RMK_WHY_CORNER) or fixed (RMK_WHY_FIXED);
 *   - the edge is interior and both ends are on the boundary
 *     (RMK_WHY_BOUNDARY_CHORD: the disc would pinch);
 *   - u is on the boundary and the edge is interior (RMK_WHY_OFF_BOUNDARY:
 *     a boundary vertex only slides along a boundary edge);
 *   - the link condition fails (RMK_WHY_LINK): u and w have a common
 *     neighbour other than the edge's opposite vertices, or (boundary edge)
 *     the edge's triangle has its two other edges on the boundary too;
 *     this also keeps at least one triangle and one fan per vertex;
 *   - a triangle around u would be clockwise or flat with u moved to w
 *     (exact rmk_orient2d, RMK_WHY_INVERTS);
 *   - a fan of u or w is longer than RMK_OPS_MAX_DEGREE, or w would get
 *     more triangles than that (RMK_WHY_DEGREE).
 * With RMK_COLLAPSE_EITHER the reason reported when both fail is the one
 * for removing org(e). *kept (may be NULL) receives w. u's slot and the
 * triangles' slots go to the free lists.
 * Work O(deg u * deg w) <= RMK_OPS_MAX_DEGREE^2 comparisons (link
 * condition) plus O(deg u + deg w) updates.
 * Errors: RMK_E_ARG (NULL mesh, bad dir), RMK_E_INDEX, RMK_E_REFUSED. */
int rmk_mesh2_collapse(rmk_mesh2 *mesh, rmk_index e, rmk_collapse_dir dir, rmk_index *kept,
                       rmk_op_why *why);

/* The checks of rmk_mesh2_collapse without the change: returns what the
 * collapse would return. Reads only. */
int rmk_mesh2_collapse_check(const rmk_mesh2 *mesh, rmk_index e, rmk_collapse_dir dir,
                             rmk_index *kept, rmk_op_why *why);

/* ------------------------------------------------------------ notch fill */

/* Fills the notch at t: e = (t -> n) is t's boundary half-edge (vtri[t])
 * and p -> t the boundary edge ending at t; the new triangle (t, p, n)
 * covers the outside wedge between them, t becomes interior (loses
 * RMK_VF_BOUNDARY) and p -> n is the new boundary edge. For a boundary
 * that folds back on itself (a slit of the domain the mesh does not
 * cover): repeated at the slit's tip, with a collapse of the short edge
 * p -> n after each, it zips the slit shut. Refused, no change:
 *   - t a corner (RMK_WHY_CORNER) or fixed (RMK_WHY_FIXED);
 *   - p == n, or p and n already joined by an edge (RMK_WHY_EDGE_EXISTS);
 *   - (t, p, n) not exactly counter-clockwise, or a fan of t, p or n that
 *     would wind around its vertex more than rmk_mesh2_check allows
 *     (RMK_WHY_INVERTS);
 *   - a fan of t, p or n already RMK_OPS_MAX_DEGREE long (RMK_WHY_DEGREE).
 * Whether the new triangle overlaps other parts of the mesh is the
 * caller's test (the mover's crossing guard tests the new edge p -> n).
 * Slots: one triangle, free list first; *new_triangle (may be NULL)
 * receives it. Work: three fan walks. Errors: RMK_E_ARG (NULL mesh, e not
 * the boundary half-edge of its origin, or t not on the boundary),
 * RMK_E_INDEX, RMK_E_REFUSED (above), RMK_E_CAPACITY
 * (RMK_WHY_NO_TRIANGLE_SLOT). */
int rmk_mesh2_fill_notch(rmk_mesh2 *mesh, rmk_index e, rmk_index *new_triangle, rmk_op_why *why);

/* ------------------------------------------------------------------- flip */

/* Flips the interior edge of e = (a -> b) between (a, b, c) and (b, a, d)
 * to the edge (c, d): the triangles become (c, a, d) and (d, b, c), in the
 * same two slots (e's triangle holds (d, c, a) with e = d -> c, the twin's
 * holds (c, d, b)). Unconditional but valid: refused (RMK_E_REFUSED) for a
 * boundary edge (RMK_WHY_BOUNDARY_EDGE), when a new triangle would not be
 * exactly counter-clockwise, i.e. the quad a d b c is not strictly convex
 * (RMK_WHY_NOT_CONVEX), when c and d are already joined by an edge
 * (RMK_WHY_EDGE_EXISTS), or when neither c's nor d's fan can be walked
 * within RMK_OPS_MAX_DEGREE (RMK_WHY_DEGREE).
 * Work O(min(deg c, deg d)) <= RMK_OPS_MAX_DEGREE.
 * Errors: RMK_E_ARG, RMK_E_INDEX, RMK_E_REFUSED. */
int rmk_mesh2_flip(rmk_mesh2 *mesh, rmk_index e, rmk_op_why *why);

/* Does the Delaunay rule ask to flip e? *wanted = true iff e is interior
 * and d is certainly inside the circumcircle of (a, b, c)
 * (rmk_incircle_certain == +1). A flip taken on this answer can never be
 * asked back, so Delaunay flipping terminates (docs/predicates.md).
 * Reads only, O(1). Errors: RMK_E_ARG, RMK_E_INDEX. */
int rmk_mesh2_flip_wanted_delaunay(const rmk_mesh2 *mesh, rmk_index e, bool *wanted);

/* Does the quality rule ask to flip e? *wanted = true iff e is interior and
 * min(q(c,a,d), q(d,b,c)) > min(q(a,b,c), q(b,a,d)) + margin (q of
 * rmk_tri_quality). margin >= 0; a positive margin makes flip-backs
 * impossible (each flip raises the pair's minimum by more than margin).
 * Whether the flip is valid is not asked here: rmk_mesh2_flip checks it.
 * Reads only, O(1). Errors: RMK_E_ARG (NULL, margin < 0 or NaN), RMK_E_INDEX. */
int rmk_mesh2_flip_wanted_quality(const rmk_mesh2 *mesh, rmk_index e, rmk_real margin, bool *wanted);

typedef enum rmk_flip_rule {
    RMK_FLIP_DELAUNAY = 0, /* rmk_mesh2_flip_wanted_delaunay */
    RMK_FLIP_QUALITY = 1   /* rmk_mesh2_flip_wanted_quality with `margin` */
} rmk_flip_rule;

/* For a pass over edges: flips e iff the rule wants it and the flip is
 * valid. Returns RMK_OK in both cases and tells in *flipped (may be NULL)
 * whether it flipped; *why is RMK_WHY_NONE (flipped), RMK_WHY_NOT_WANTED,
 * or the reason rmk_mesh2_flip refused. A boundary edge is "not wanted".
 * Errors (mesh unchanged): RMK_E_ARG (NULL mesh, bad rule or margin),
 * RMK_E_INDEX. */
int rmk_mesh2_flip_if(rmk_mesh2 *mesh, rmk_index e, rmk_flip_rule rule, rmk_real margin,
                      bool *flipped, rmk_op_why *why);

#endif /* RMK_OPS_H */
