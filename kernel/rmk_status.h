/*
 * rmk_status.h - the status codes every public rmk call returns.
 *
 * 0 is success; every error is a distinct negative value, so a caller can
 * switch on it. The values are part of the ABI: new codes are appended,
 * never renumbered.
 */
#ifndef RMK_STATUS_H
#define RMK_STATUS_H

/* cppcheck-suppress misra-c2012-2.4 ; the tag is API: callers may write enum rmk_status.
 * A whole-program finding: listed in tools/cppcheck/misra-deviations.txt too. */
typedef enum rmk_status {
    RMK_OK = 0,
    RMK_E_ARG = -1,          /* NULL pointer or an argument out of its range */
    RMK_E_NOMEM = -2,        /* the arena has too few bytes left */
    RMK_E_ALIGN = -3,        /* a buffer is not aligned as documented */
    RMK_E_CAPACITY = -4,     /* mesh capacity too small, or too large for rmk_index */
    RMK_E_NONFINITE = -5,    /* NaN or infinite coordinate or value */
    RMK_E_INDEX = -6,        /* vertex index out of range */
    RMK_E_REPEATED = -7,     /* a triangle names the same vertex twice */
    RMK_E_DEGENERATE = -8,   /* a triangle has zero area */
    RMK_E_NONMANIFOLD = -9,  /* an edge shared by more than two triangles */
    RMK_E_FOLDED = -10,      /* two triangles overlap across an edge (or a duplicate triangle) */
    RMK_E_NONMANIFOLD_VERTEX = -11, /* the triangles at a vertex are not one fan */
    RMK_E_ISOLATED = -12,    /* a vertex belongs to no triangle */
    RMK_E_INVALID = -13,     /* a mesh invariant is broken (see rmk_mesh2_check) */
    RMK_E_RANGE = -14,       /* a coordinate too large for the predicates */
    RMK_E_BUDGET = -15,      /* the work budget ran out (the mesh is valid) */
    RMK_E_REFUSED = -16,     /* a local operation would break a rule (invert, non-manifold, corner, boundary); mesh unchanged */
    RMK_E_ERROR_ZERO = -17,  /* an error indicator is 0 (floor it, or set eta_floor) */
    RMK_E_ERROR_NEGATIVE = -18, /* an error indicator is negative */
    RMK_E_ORDER = -19,       /* convergence order p <= 0 or not finite (or p q <= 2 for a target) */
    RMK_E_HRANGE = -20,      /* size range: hmin < 0, hmax <= 0, hmin > hmax, or an old size <= 0 */
    RMK_E_GEOM_PARAM = -21,  /* a shape parameter out of range (size <= 0, empty box, rotation not unit) */
    RMK_E_GEOM_VERTICES = -22, /* a polygon with < 3 or a polyline with < 2 vertices */
    RMK_E_GEOM_TREE = -23,   /* CSG structure: an operator lacks operands, not one result, too deep, or not finished */
    RMK_E_GRADIENT = -24,    /* the gradient of phi vanishes or is not finite where a projection needs it */
    RMK_E_FOLDED_VERTEX = -25 /* the triangles around a vertex wind around it more than once */
} rmk_status;

/* A short English name of a status, for logs ("RMK_E_INDEX: ..."). Never NULL. */
const char *rmk_status_str(int status);

#endif /* RMK_STATUS_H */
