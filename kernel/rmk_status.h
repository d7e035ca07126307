/*
 * rmk_status.h - the status codes every public rmk call returns.
 *
 * 0 is success; every error is a distinct negative value, so a caller can
 * switch on it. The values are part of the ABI: new codes are appended,
 * never renumbered.
 */
#ifndef RMK_STATUS_H
#define RMK_STATUS_H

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
    RMK_E_BUDGET = -15       /* the work budget ran out (the mesh is valid) */
} rmk_status;

/* A short English name of a status, for logs ("RMK_E_INDEX: ..."). Never NULL. */
const char *rmk_status_str(int status);

#endif /* RMK_STATUS_H */
