/* rmk_status.c - names of the status codes. */
#include "rmk_status.h"

const char *rmk_status_str(int status)
{
    switch (status) {
    case RMK_OK: return "RMK_OK";
    case RMK_E_ARG: return "RMK_E_ARG: NULL pointer or argument out of range";
    case RMK_E_NOMEM: return "RMK_E_NOMEM: arena too small";
    case RMK_E_ALIGN: return "RMK_E_ALIGN: buffer misaligned";
    case RMK_E_CAPACITY: return "RMK_E_CAPACITY: mesh capacity too small or too large";
    case RMK_E_NONFINITE: return "RMK_E_NONFINITE: NaN or infinite value";
    case RMK_E_INDEX: return "RMK_E_INDEX: vertex index out of range";
    case RMK_E_REPEATED: return "RMK_E_REPEATED: triangle repeats a vertex";
    case RMK_E_DEGENERATE: return "RMK_E_DEGENERATE: zero-area triangle";
    case RMK_E_NONMANIFOLD: return "RMK_E_NONMANIFOLD: edge shared by more than two triangles";
    case RMK_E_FOLDED: return "RMK_E_FOLDED: triangles overlap across an edge";
    case RMK_E_NONMANIFOLD_VERTEX: return "RMK_E_NONMANIFOLD_VERTEX: triangles at a vertex are not one fan";
    case RMK_E_ISOLATED: return "RMK_E_ISOLATED: vertex in no triangle";
    case RMK_E_INVALID: return "RMK_E_INVALID: mesh invariant broken";
    case RMK_E_RANGE: return "RMK_E_RANGE: coordinate too large";
    case RMK_E_BUDGET: return "RMK_E_BUDGET: work budget spent";
    case RMK_E_REFUSED: return "RMK_E_REFUSED: local operation refused by a rule";
    case RMK_E_ERROR_ZERO: return "RMK_E_ERROR_ZERO: error indicator is 0";
    case RMK_E_ERROR_NEGATIVE: return "RMK_E_ERROR_NEGATIVE: error indicator is negative";
    case RMK_E_ORDER: return "RMK_E_ORDER: convergence order out of range";
    case RMK_E_HRANGE: return "RMK_E_HRANGE: size range invalid (hmin, hmax or an old size)";
    case RMK_E_GEOM_PARAM: return "RMK_E_GEOM_PARAM: shape parameter out of range";
    case RMK_E_GEOM_VERTICES: return "RMK_E_GEOM_VERTICES: too few polygon or polyline vertices";
    case RMK_E_GEOM_TREE: return "RMK_E_GEOM_TREE: CSG structure invalid or geometry not finished";
    case RMK_E_GRADIENT: return "RMK_E_GRADIENT: gradient of phi vanishes or is not finite";
    case RMK_E_FOLDED_VERTEX: return "RMK_E_FOLDED_VERTEX: triangles wind twice around a vertex";
    default: return "unknown rmk status";
    }
}
