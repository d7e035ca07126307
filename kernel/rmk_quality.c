/*
 * rmk_quality.c - triangle quality and mesh statistics.
 */
#include "rmk_mesh2.h"
#include "rmk_math.h"
#include "rmk_predicates.h"

rmk_real rmk_tri_area2(const rmk_real *p0, const rmk_real *p1, const rmk_real *p2)
{
    return (p1[0] - p0[0]) * (p2[1] - p0[1]) - (p1[1] - p0[1]) * (p2[0] - p0[0]);
}

rmk_real rmk_tri_quality(const rmk_real *p0, const rmk_real *p1, const rmk_real *p2)
{
    return rmk_tri_quality_inline(p0, p1, p2);
}

rmk_real rmk_tri_quality_sides(rmk_real a, rmk_real b, rmk_real c)
{
    return rmk_tri_quality_sides_inline(a, b, c);
}

int rmk_mesh2_stats_compute(const rmk_mesh2 *mesh, rmk_mesh2_stats *stats)
{
    size_t t;
    size_t v;
    size_t k;
    rmk_real sum = RMK_R(0.0); /* Kahan sum of at most nt terms in [0,1] */
    rmk_real carry = RMK_R(0.0);
    if (mesh == NULL || stats == NULL || mesh->xy == NULL || mesh->tri == NULL) {
        return RMK_E_ARG;
    }
    stats->vertices = 0u;
    stats->triangles = 0u;
    stats->boundary_edges = 0u;
    stats->inverted = 0u;
    stats->degenerate = 0u;
    stats->min_q = RMK_R(0.0);
    stats->mean_q = RMK_R(0.0);
    for (k = 0u; k < RMK_QUALITY_BINS; k++) { /* bound: RMK_QUALITY_BINS */
        stats->histogram[k] = 0u;
    }
    for (v = 0u; v < (size_t)mesh->nv; v++) { /* bound: nv vertices */
        if (rmk_mesh2_vertex_live(mesh, (rmk_index)v)) {
            stats->vertices++;
        }
    }
    for (t = 0u; t < (size_t)mesh->nt; t++) { /* bound: nt triangles */
        const rmk_index *c = &mesh->tri[3u * t];
        const rmk_real *p0;
        const rmk_real *p1;
        const rmk_real *p2;
        rmk_real q;
        int turn;
        size_t bin;
        if (c[0] == RMK_NONE) {
            continue;
        }
        p0 = &mesh->xy[2u * (size_t)c[0]];
        p1 = &mesh->xy[2u * (size_t)c[1]];
        p2 = &mesh->xy[2u * (size_t)c[2]];
        turn = rmk_orient2d(p0, p1, p2); /* exact sign */
        if (turn < 0) {
            stats->inverted++;
        } else if (turn == 0) {
            stats->degenerate++;
        } else {
            /* counter-clockwise: a valid triangle */
        }
        for (k = 0u; k < 3u; k++) { /* bound: 3 sides */
            if (mesh->adj[3u * t + k] == RMK_NONE) {
                stats->boundary_edges++;
            }
        }
        q = rmk_tri_quality(p0, p1, p2);
        bin = (size_t)(q * RMK_R(10.0));
        if (bin >= RMK_QUALITY_BINS) {
            bin = RMK_QUALITY_BINS - 1u;
        }
        stats->histogram[bin]++;
        if (stats->triangles == 0u || q < stats->min_q) {
            stats->min_q = q;
        }
        {
            rmk_real y = q - carry;
            rmk_real t2 = sum + y;
            carry = (t2 - sum) - y;
            sum = t2;
        }
        stats->triangles++;
    }
    if (stats->triangles > 0u) {
        stats->mean_q = sum / (rmk_real)stats->triangles;
    }
    return RMK_OK;
}
