/* rmk_project.c - Newton projection onto phi = 0 (see rmk_project.h). */
#include "rmk_project.h"
#include "rmk_math.h"
#include "rmk_predicates.h"

#define R0 RMK_R(0.0)

static bool params_ok(const rmk_project_params *prm)
{
    return prm != NULL && rmk_isfinite(prm->h) && prm->h > R0 && rmk_isfinite(prm->tol) &&
           prm->tol >= R0 && prm->max_iter >= 1u && prm->max_iter <= RMK_PROJECT_MAX_ITER;
}

/* The projection proper; the arguments are checked by the callers. */
static int project(const rmk_sdf *sdf, const rmk_real p[2], const rmk_project_params *prm,
                   rmk_real delta, rmk_real out[2], rmk_project_result *res)
{
    rmk_real x[2];
    rmk_real d;
    unsigned steps = 0u;
    unsigned evals = 1u;
    x[0] = p[0];
    x[1] = p[1];
    if (!rmk_isfinite(x[0]) || !rmk_isfinite(x[1])) {
        return RMK_E_NONFINITE;
    }
    d = sdf->phi(x, sdf->ctx);
    if (!rmk_isfinite(d)) {
        return RMK_E_NONFINITE;
    }
    while (steps < prm->max_iter && rmk_abs(d) > prm->tol) { /* bound: max_iter steps */
        rmk_real q[2];
        rmk_real g[2];
        rmk_real g2;
        unsigned axis;
        for (axis = 0u; axis < 2u; axis++) { /* bound: 2; central differences in x and y */
            rmk_real hi;
            rmk_real lo;
            rmk_real fp;
            rmk_real fm;
            rmk_real span;
            q[0] = x[0];
            q[1] = x[1];
            hi = x[axis] + delta;
            lo = x[axis] - delta;
            q[axis] = hi;
            fp = sdf->phi(q, sdf->ctx);
            q[axis] = lo;
            fm = sdf->phi(q, sdf->ctx);
            evals += 2u;
            if (!rmk_isfinite(fp) || !rmk_isfinite(fm)) {
                return RMK_E_NONFINITE;
            }
            span = hi - lo; /* the real distance of the two points */
            if (!(span > R0)) {
                return RMK_E_GRADIENT;
            }
            g[axis] = (fp - fm) / span;
        }
        g2 = g[0] * g[0] + g[1] * g[1];
        if (!(g2 > R0) || !rmk_isfinite(g2)) {
            return RMK_E_GRADIENT;
        }
        x[0] -= d * g[0] / g2;
        x[1] -= d * g[1] / g2;
        steps++;
        if (!rmk_isfinite(x[0]) || !rmk_isfinite(x[1])) {
            return RMK_E_NONFINITE;
        }
        d = sdf->phi(x, sdf->ctx);
        evals++;
        if (!rmk_isfinite(d)) {
            return RMK_E_NONFINITE;
        }
    }
    out[0] = x[0];
    out[1] = x[1];
    res->phi = d;
    res->steps = steps;
    res->evaluations = evals;
    res->converged = rmk_abs(d) <= prm->tol;
    return RMK_OK;
}

static rmk_real step_of(const rmk_project_params *prm)
{
    return rmk_sqrt(RMK_REAL_EPSILON) * prm->h;
}

int rmk_project_point(const rmk_sdf *sdf, const rmk_real p[2], const rmk_project_params *prm,
                      rmk_real out[2], rmk_project_result *res)
{
    rmk_project_result r;
    rmk_real o[2];
    int st;
    if (sdf == NULL || sdf->phi == NULL || p == NULL || out == NULL || !params_ok(prm)) {
        return RMK_E_ARG;
    }
    st = project(sdf, p, prm, step_of(prm), o, &r);
    if (st != RMK_OK) {
        return st;
    }
    out[0] = o[0];
    out[1] = o[1];
    if (res != NULL) {
        res->phi = r.phi;
        res->steps = r.steps;
        res->evaluations = r.evaluations;
        res->converged = r.converged;
    }
    return RMK_OK;
}

int rmk_project_mesh(rmk_mesh2 *mesh, const rmk_sdf *sdf, const rmk_project_params *prm,
                     rmk_arena *arena, rmk_project_mesh_report *rep)
{
    rmk_project_mesh_report r;
    rmk_real *nxy;
    rmk_real delta;
    size_t mark;
    size_t v;
    size_t t;
    int st = RMK_OK;
    if (mesh == NULL || sdf == NULL || sdf->phi == NULL || arena == NULL || !params_ok(prm) ||
        mesh->xy == NULL || mesh->tri == NULL || mesh->vflag == NULL) {
        return RMK_E_ARG;
    }
    if (mesh->nv > mesh->max_vertices || mesh->nt > mesh->max_triangles) {
        return RMK_E_INVALID; /* counts above the capacity: a corrupt mesh, as the checker says */
    }
    if (mesh->nv == 0u) {
        return RMK_E_ARG;
    }
    mark = rmk_arena_mark(arena);
    nxy = (rmk_real *)rmk_arena_alloc(arena, 2u * (size_t)mesh->nv * sizeof(rmk_real),
                                      sizeof(rmk_real));
    if (nxy == NULL) {
        return RMK_E_NOMEM;
    }
    delta = step_of(prm);
    r.boundary_moved = 0u;
    r.boundary_on = 0u;
    r.interior_moved = 0u;
    r.skipped = 0u;
    r.not_converged = 0u;
    r.evaluations = 0u;
    r.max_abs_phi = R0;
    /* 1. New positions into scratch. */
    for (v = 0u; v < (size_t)mesh->nv && st == RMK_OK; v++) { /* bound: nv vertices */
        const rmk_real *p = mesh->xy + 2u * v;
        uint8_t fl = mesh->vflag[v];
        rmk_project_result res;
        nxy[2u * v] = p[0];
        nxy[2u * v + 1u] = p[1];
        if ((fl & RMK_VF_DELETED) != 0u) {
            continue;
        }
        if ((fl & RMK_VF_FIXED) != 0u ||
            ((fl & RMK_VF_BOUNDARY) != 0u && (fl & RMK_VF_CORNER) != 0u)) {
            r.skipped++;
            continue;
        }
        if ((fl & RMK_VF_BOUNDARY) != 0u) {
            st = project(sdf, p, prm, delta, nxy + 2u * v, &res);
            if (st != RMK_OK) {
                break;
            }
            if (res.steps == 0u) {
                r.boundary_on++;
            } else {
                r.boundary_moved++;
            }
        } else {
            rmk_real d = sdf->phi(p, sdf->ctx);
            r.evaluations++;
            if (!rmk_isfinite(d)) {
                st = RMK_E_NONFINITE;
                break;
            }
            if (d <= prm->tol) {
                continue; /* inside (or on the boundary within tol) */
            }
            st = project(sdf, p, prm, delta, nxy + 2u * v, &res);
            if (st != RMK_OK) {
                break;
            }
            r.interior_moved++;
        }
        r.evaluations += res.evaluations;
        r.not_converged += res.converged ? 0u : 1u;
        r.max_abs_phi = rmk_max(r.max_abs_phi, rmk_abs(res.phi));
        if (rmk_abs(nxy[2u * v]) > RMK_MESH2_COORD_MAX ||
            rmk_abs(nxy[2u * v + 1u]) > RMK_MESH2_COORD_MAX) {
            st = RMK_E_RANGE;
        }
    }
    /* 2. No triangle with a moved corner may turn over or flatten. */
    for (t = 0u; t < (size_t)mesh->nt && st == RMK_OK; t++) { /* bound: nt triangles */
        const rmk_index *c = mesh->tri + 3u * t;
        unsigned i;
        bool moved = false;
        if (c[0] == RMK_NONE) {
            continue;
        }
        for (i = 0u; i < 3u; i++) { /* bound: 3 corners */
            size_t w = (size_t)c[i];
            if (w >= (size_t)mesh->nv) {
                st = RMK_E_INVALID;
                break;
            }
            moved = moved || nxy[2u * w] != mesh->xy[2u * w] ||
                    nxy[2u * w + 1u] != mesh->xy[2u * w + 1u];
        }
        if (st == RMK_OK && moved &&
            rmk_orient2d(nxy + 2u * (size_t)c[0], nxy + 2u * (size_t)c[1],
                         nxy + 2u * (size_t)c[2]) <= 0) {
            st = RMK_E_REFUSED;
        }
    }
    /* 3. Write. */
    if (st == RMK_OK) {
        for (v = 0u; v < 2u * (size_t)mesh->nv; v++) { /* bound: 2 nv coordinates */
            mesh->xy[v] = nxy[v];
        }
        if (rep != NULL) { /* member-wise: a struct assignment may become memcpy */
            rep->boundary_moved = r.boundary_moved;
            rep->boundary_on = r.boundary_on;
            rep->interior_moved = r.interior_moved;
            rep->skipped = r.skipped;
            rep->not_converged = r.not_converged;
            rep->evaluations = r.evaluations;
            rep->max_abs_phi = r.max_abs_phi;
        }
    }
    (void)rmk_arena_rollback(arena, mark);
    return st;
}
