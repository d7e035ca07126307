/*
 * rmk_size_geom.c - curvature and feature-size limits of h from phi.
 * See rmk_size_geom.h and docs/size_geometric.md.
 *
 * Passes (each with its bound):
 *   1. triangles: validate the corners, shortest squared edge per vertex;
 *   2. vertices: the 5-point stencil, the curvature limit, the unit gradient;
 *   3. half-edges: the feature test, each undirected edge once;
 *   4. vertices: min with h_in, counts, write.
 * Only pass 4 writes to h_inout and it cannot fail.
 */
#include "rmk_size_geom.h"
#include "rmk_math.h"

/* Markers in the per-vertex limit arrays (every real limit is >= 0):
 * SG_NONE "no limit (yet)", SG_INACTIVE "the vertex takes no part"
 * (deleted, in no live triangle, or skipped by its flags). */
#define SG_NONE RMK_R(-1.0)
#define SG_INACTIVE RMK_R(-2.0)

int rmk_size_geom_params_default(rmk_size_geom_params *p)
{
    if (p == NULL) {
        return RMK_E_ARG;
    }
    p->n_per_radian = RMK_R(4.0);
    p->n_layers = RMK_R(2.0);
    p->hmin = RMK_REAL_MIN;
    p->hmax = RMK_REAL_MAX;
    p->fd_frac = RMK_SIZE_GEOM_FD_FRAC_DEFAULT;
    p->cos_medial = RMK_R(-0.5);
    p->grad_min = RMK_R(0.5);
    p->limits = RMK_SIZE_GEOM_CURVATURE | RMK_SIZE_GEOM_FEATURE;
    p->skip_flags = (uint8_t)(RMK_VF_CORNER | RMK_VF_FIXED);
    return RMK_OK;
}

/* The stencil; the caller has checked sdf, p and eps. Returns a status and
 * fills *out on success. Five calls of phi, in a fixed order. */
static int sg_stencil(const rmk_sdf *sdf, rmk_real x, rmk_real y, rmk_real eps,
                      rmk_size_geom_point *out)
{
    rmk_real q[2];
    rmk_real xp = x + eps;
    rmk_real xm = x - eps;
    rmk_real yp = y + eps;
    rmk_real ym = y - eps;
    /* The steps as they are after rounding; exact differences when
     * eps <= |x| (Sterbenz / Fast2Sum), so the divisions below use the
     * distances phi was really evaluated at. */
    rmk_real hxp = xp - x;
    rmk_real hxm = x - xm;
    rmk_real hyp = yp - y;
    rmk_real hym = y - ym;
    rmk_real f0, fxp, fxm, fyp, fym;
    rmk_real gx, gy, lx, ly, lap;

    if (!(hxp > RMK_R(0.0)) || !(hxm > RMK_R(0.0)) || !(hyp > RMK_R(0.0)) || !(hym > RMK_R(0.0))) {
        return RMK_E_RANGE;
    }
    q[0] = x; q[1] = y;
    f0 = sdf->phi(q, sdf->ctx);
    q[0] = xp;
    fxp = sdf->phi(q, sdf->ctx);
    q[0] = xm;
    fxm = sdf->phi(q, sdf->ctx);
    q[0] = x; q[1] = yp;
    fyp = sdf->phi(q, sdf->ctx);
    q[1] = ym;
    fym = sdf->phi(q, sdf->ctx);
    if (!rmk_isfinite(f0) || !rmk_isfinite(fxp) || !rmk_isfinite(fxm) || !rmk_isfinite(fyp) ||
        !rmk_isfinite(fym)) {
        return RMK_E_NONFINITE;
    }
    gx = (fxp - fxm) / (hxp + hxm);
    gy = (fyp - fym) / (hyp + hym);
    /* Second difference with unequal steps: 2 (df+/h+ + df-/h-) / (h+ + h-). */
    lx = RMK_R(2.0) * ((fxp - f0) / hxp + (fxm - f0) / hxm) / (hxp + hxm);
    ly = RMK_R(2.0) * ((fyp - f0) / hyp + (fym - f0) / hym) / (hyp + hym);
    lap = lx + ly;
    if (!rmk_isfinite(gx) || !rmk_isfinite(gy) || !rmk_isfinite(lap)) {
        return RMK_E_NONFINITE;
    }
    out->phi = f0;
    out->grad[0] = gx;
    out->grad[1] = gy;
    out->laplacian = lap;
    return RMK_OK;
}

int rmk_size_geom_stencil(const rmk_sdf *sdf, const rmk_real p[2], rmk_real eps,
                          rmk_size_geom_point *out)
{
    rmk_size_geom_point pt;
    int st;
    if (sdf == NULL || sdf->phi == NULL || p == NULL || out == NULL || !(eps > RMK_R(0.0)) ||
        !rmk_isfinite(eps) || !rmk_isfinite(p[0]) || !rmk_isfinite(p[1])) {
        return RMK_E_ARG;
    }
    st = sg_stencil(sdf, p[0], p[1], eps, &pt);
    if (st == RMK_OK) { /* field by field: a struct copy may become memcpy */
        out->phi = pt.phi;
        out->grad[0] = pt.grad[0];
        out->grad[1] = pt.grad[1];
        out->laplacian = pt.laplacian;
    }
    return st;
}

static rmk_size_geom_fault sg_check_params(const rmk_size_geom_params *p)
{
    if (!(p->n_per_radian > RMK_R(0.0)) || !rmk_isfinite(p->n_per_radian)) {
        return RMK_SGF_N_PER_RADIAN;
    }
    if (!(p->n_layers > RMK_R(0.0)) || !rmk_isfinite(p->n_layers)) {
        return RMK_SGF_N_LAYERS;
    }
    if (!(p->hmin > RMK_R(0.0)) || !rmk_isfinite(p->hmin)) {
        return RMK_SGF_HMIN;
    }
    if (!(p->hmax >= p->hmin)) { /* also NaN */
        return RMK_SGF_HMAX;
    }
    if (!(p->fd_frac > RMK_R(0.0) && p->fd_frac <= RMK_R(0.5))) {
        return RMK_SGF_FD_FRAC;
    }
    if (!(p->cos_medial >= RMK_R(-1.0) && p->cos_medial < RMK_R(1.0))) {
        return RMK_SGF_COS_MEDIAL;
    }
    if (!(p->grad_min >= RMK_R(0.0) && p->grad_min <= RMK_R(1.0))) {
        return RMK_SGF_GRAD_MIN;
    }
    if (p->limits == 0u || (p->limits & ~(RMK_SIZE_GEOM_CURVATURE | RMK_SIZE_GEOM_FEATURE)) != 0u) {
        return RMK_SGF_LIMITS;
    }
    return RMK_SGF_NONE;
}

static void sg_report(rmk_size_geom_report *rep, rmk_size_geom_fault fault, size_t where)
{
    if (rep != NULL) {
        rep->fault = fault;
        rep->vertex = where;
        rep->lowered = 0u;
        rep->lowered_curvature = 0u;
        rep->lowered_feature = 0u;
        rep->clamped = 0u;
        rep->kinks = 0u;
        rep->skipped = 0u;
        rep->medial_vertices = 0u;
        rep->medial_edges = 0u;
        rep->phi_evals = 0u;
    }
}

/* Lowers the limit lim[v] to cand when cand is a limit (<= hmax). */
static void sg_lower(rmk_real *lim, size_t v, rmk_real cand, rmk_real hmax)
{
    if (cand <= hmax && (lim[v] < RMK_R(0.0) || cand < lim[v])) {
        lim[v] = cand;
    }
}

static bool sg_inactive(const rmk_real *hc, size_t v) { return hc[v] < RMK_R(-1.5); }

int rmk_size_geometric(const rmk_mesh2 *m, const rmk_sdf *sdf, const rmk_size_geom_params *p,
                       rmk_arena *scratch, rmk_real *h_inout, rmk_size_geom_report *rep)
{
    size_t nv;
    size_t nt;
    size_t v;
    size_t t;
    size_t e;
    size_t mark;
    rmk_size_geom_fault fault;
    rmk_real *hc;   /* pass 1: shortest squared edge (lmin2); from pass 2: curvature limit */
    rmk_real *lmin2;
    rmk_real *hf;   /* feature limit */
    rmk_real *ux;   /* unit gradient; (0, 0) on the medial axis */
    rmk_real *uy;
    rmk_real *ph;   /* phi at the vertex */
    size_t kinks = 0u;
    size_t skipped = 0u;
    size_t medial_v = 0u;
    size_t medial_e = 0u;
    size_t evals = 0u;
    size_t lowered = 0u;
    size_t low_c = 0u;
    size_t low_f = 0u;
    size_t clamped = 0u;
    uint8_t skip;
    bool want_c;
    bool want_f;
    rmk_real noise_k;

    if (m == NULL || sdf == NULL || sdf->phi == NULL || p == NULL || scratch == NULL || h_inout == NULL) {
        sg_report(rep, RMK_SGF_NULL, 0u);
        return RMK_E_ARG;
    }
    fault = sg_check_params(p);
    if (fault != RMK_SGF_NONE) {
        sg_report(rep, fault, 0u);
        return RMK_E_ARG;
    }
    nv = (size_t)m->nv;
    nt = (size_t)m->nt;
    if (nv > (size_t)m->max_vertices || nt > (size_t)m->max_triangles ||
        (nv > 0u && (m->xy == NULL || m->vflag == NULL)) ||
        (nt > 0u && (m->tri == NULL || m->adj == NULL))) {
        sg_report(rep, RMK_SGF_MESH, 0u);
        return RMK_E_INVALID;
    }
    for (t = 0u; t < nt; t++) { /* at most nt triangles, 3 corners each */
        unsigned i;
        if (m->tri[3u * t] == RMK_NONE) {
            continue;
        }
        for (i = 0u; i < 3u; i++) { /* bound: 3 corners */
            rmk_index c = m->tri[3u * t + i];
            rmk_index a = m->adj[3u * t + i];
            if ((size_t)c >= nv || (m->vflag[c] & RMK_VF_DELETED) != 0u ||
                (a != RMK_NONE && ((size_t)a >= 3u * nt || m->tri[3u * (size_t)rmk_edge_tri(a)] == RMK_NONE))) {
                sg_report(rep, RMK_SGF_MESH, t);
                return RMK_E_INVALID;
            }
        }
    }
    if (nv == 0u) {
        sg_report(rep, RMK_SGF_NONE, 0u);
        return RMK_OK;
    }
    if (rmk_arena_left(scratch) < RMK_SIZE_GEOM_SCRATCH_BYTES(nv)) {
        sg_report(rep, RMK_SGF_NONE, 0u);
        return RMK_E_NOMEM;
    }
    mark = rmk_arena_mark(scratch);
    hc = (rmk_real *)rmk_arena_alloc(scratch, nv * sizeof(rmk_real), RMK_ARENA_ALIGN);
    hf = (rmk_real *)rmk_arena_alloc(scratch, nv * sizeof(rmk_real), RMK_ARENA_ALIGN);
    ux = (rmk_real *)rmk_arena_alloc(scratch, nv * sizeof(rmk_real), RMK_ARENA_ALIGN);
    uy = (rmk_real *)rmk_arena_alloc(scratch, nv * sizeof(rmk_real), RMK_ARENA_ALIGN);
    ph = (rmk_real *)rmk_arena_alloc(scratch, nv * sizeof(rmk_real), RMK_ARENA_ALIGN);
    if (hc == NULL || hf == NULL || ux == NULL || uy == NULL || ph == NULL) {
        (void)rmk_arena_rollback(scratch, mark); /* cannot happen after the check above */
        sg_report(rep, RMK_SGF_NONE, 0u);
        return RMK_E_NOMEM;
    }
    lmin2 = hc;

    /* h_in: NaN or <= 0 at a live vertex is an error; +inf means "no size yet". */
    for (v = 0u; v < nv; v++) { /* bound: nv vertices */
        rmk_real h = h_inout[v];
        if ((m->vflag[v] & RMK_VF_DELETED) != 0u) {
            continue;
        }
        if (h != h || !(h > RMK_R(0.0))) {
            (void)rmk_arena_rollback(scratch, mark);
            sg_report(rep, RMK_SGF_H_IN, v);
            return h != h ? RMK_E_NONFINITE : RMK_E_ARG;
        }
    }

    /* Pass 1: shortest squared edge at each vertex of a live triangle. */
    for (v = 0u; v < nv; v++) { /* bound: nv vertices */
        lmin2[v] = SG_NONE;
        hf[v] = SG_NONE;
    }
    for (t = 0u; t < nt; t++) { /* bound: nt triangles, 3 edges each */
        unsigned i;
        if (m->tri[3u * t] == RMK_NONE) {
            continue;
        }
        for (i = 0u; i < 3u; i++) { /* bound: 3 edges */
            size_t a = (size_t)m->tri[3u * t + i];
            size_t b = (size_t)m->tri[3u * t + ((size_t)i + 1u) % 3u];
            rmk_real dx = m->xy[2u * b] - m->xy[2u * a];
            rmk_real dy = m->xy[2u * b + 1u] - m->xy[2u * a + 1u];
            rmk_real l2 = dx * dx + dy * dy;
            if (lmin2[a] < RMK_R(0.0) || l2 < lmin2[a]) {
                lmin2[a] = l2;
            }
            if (lmin2[b] < RMK_R(0.0) || l2 < lmin2[b]) {
                lmin2[b] = l2;
            }
        }
    }


    /* Pass 2: stencils, in vertex order (the first failing vertex is the
     * lowest index). lmin2[v] is read before hc[v] (the same slot) is set. */
    want_c = (p->limits & RMK_SIZE_GEOM_CURVATURE) != 0u;
    want_f = (p->limits & RMK_SIZE_GEOM_FEATURE) != 0u;
    skip = p->skip_flags;
    /* 16 rounding errors of u S in the two second differences (u = EPS/2),
     * divided by eps^2: below this |Laplacian| is not told from 0. */
    noise_k = RMK_R(32.0) * RMK_REAL_EPSILON;
    for (v = 0u; v < nv; v++) { /* bound: nv vertices, 5 phi calls each */
        rmk_size_geom_point pt;
        rmk_real x;
        rmk_real y;
        rmk_real lmin;
        rmk_real eps;
        rmk_real g;
        int st;
        ux[v] = RMK_R(0.0);
        uy[v] = RMK_R(0.0);
        ph[v] = RMK_R(0.0);
        if ((m->vflag[v] & RMK_VF_DELETED) != 0u || lmin2[v] < RMK_R(0.0)) {
            hc[v] = SG_INACTIVE;
            continue;
        }
        if ((m->vflag[v] & skip) != 0u) {
            skipped++;
            hc[v] = SG_INACTIVE;
            continue;
        }
        x = m->xy[2u * v];
        y = m->xy[2u * v + 1u];
        lmin = rmk_sqrt(lmin2[v]);
        eps = p->fd_frac * lmin;
        if (!(eps > RMK_R(0.0))) {
            (void)rmk_arena_rollback(scratch, mark);
            sg_report(rep, RMK_SGF_STEP, v);
            return RMK_E_RANGE;
        }
        st = sg_stencil(sdf, x, y, eps, &pt);
        evals += (st == RMK_E_RANGE) ? 0u : RMK_SIZE_GEOM_PHI_PER_VERTEX;
        if (st != RMK_OK) {
            (void)rmk_arena_rollback(scratch, mark);
            sg_report(rep, st == RMK_E_RANGE ? RMK_SGF_STEP : RMK_SGF_PHI, v);
            return st;
        }
        ph[v] = pt.phi;
        g = rmk_sqrt(pt.grad[0] * pt.grad[0] + pt.grad[1] * pt.grad[1]);
        if (g >= p->grad_min && g > RMK_R(0.0)) {
            ux[v] = pt.grad[0] / g;
            uy[v] = pt.grad[1] / g;
        } else {
            medial_v++; /* unit gradient left (0, 0): the stencil straddles the medial axis */
        }
        hc[v] = SG_NONE;
        /* Curvature of the zero level, read where the boundary vertex lies
         * on it (|phi| within an edge length); a mesh boundary away from
         * phi = 0 (a cut) gets no curvature limit. */
        if (want_c && (m->vflag[v] & RMK_VF_BOUNDARY) != 0u && rmk_abs(pt.phi) <= lmin) {
            rmk_real kappa = rmk_abs(pt.laplacian);
            rmk_real s = rmk_max(rmk_max(rmk_abs(x), rmk_abs(y)), rmk_abs(pt.phi));
            rmk_real noise = noise_k * s / eps / eps;
            if (kappa * eps >= RMK_R(1.0)) {
                kinks++; /* a radius below the step: a corner, not a curve */
                hc[v] = p->hmin;
            } else if (kappa > noise) {
                rmk_real hcurv = RMK_R(1.0) / (kappa * p->n_per_radian);
                if (hcurv <= p->hmax) {
                    hc[v] = hcurv;
                }
            } else {
                /* curvature below the noise level: no curvature limit */
            }
        }
    }

    /* Pass 3: the feature test on each undirected edge once (the half-edge
     * with the larger twin id, or a boundary half-edge): at most 3 nt. */
    for (e = 0u; want_f && e < 3u * nt; e++) {
        size_t a;
        size_t b;
        rmk_index o = m->adj[e];
        rmk_real cand;
        if (m->tri[3u * (e / 3u)] == RMK_NONE || (o != RMK_NONE && (size_t)o < e)) {
            continue;
        }
        a = (size_t)m->tri[e];
        b = (size_t)m->tri[rmk_edge_next((rmk_index)e)];
        if (sg_inactive(hc, a) || sg_inactive(hc, b)) {
            continue;
        }
        if (ux[a] == RMK_R(0.0) && uy[a] == RMK_R(0.0)) { /* a on the medial axis */
            cand = RMK_R(2.0) * rmk_abs(ph[a]) / p->n_layers;
            sg_lower(hf, a, cand, p->hmax);
            sg_lower(hf, b, cand, p->hmax);
        }
        if (ux[b] == RMK_R(0.0) && uy[b] == RMK_R(0.0)) {
            cand = RMK_R(2.0) * rmk_abs(ph[b]) / p->n_layers;
            sg_lower(hf, a, cand, p->hmax);
            sg_lower(hf, b, cand, p->hmax);
        }
        if ((ux[a] != RMK_R(0.0) || uy[a] != RMK_R(0.0)) && (ux[b] != RMK_R(0.0) || uy[b] != RMK_R(0.0)) &&
            ux[a] * ux[b] + uy[a] * uy[b] < p->cos_medial) {
            /* The ends lie on either side of the medial axis; for two
             * parallel walls T is their distance exactly. */
            rmk_real proj = ((m->xy[2u * a] - m->xy[2u * b]) * (ux[a] - ux[b]) +
                             (m->xy[2u * a + 1u] - m->xy[2u * b + 1u]) * (uy[a] - uy[b])) * RMK_R(0.5);
            rmk_real thick = rmk_abs(ph[a]) + rmk_abs(ph[b]) + rmk_max(proj, RMK_R(0.0));
            medial_e++;
            cand = thick / p->n_layers;
            sg_lower(hf, a, cand, p->hmax);
            sg_lower(hf, b, cand, p->hmax);
        }
    }

    /* Pass 4: nothing can fail from here on; write. */
    for (v = 0u; v < nv; v++) { /* bound: nv vertices */
        rmk_real lc = hc[v];
        rmk_real lf = hf[v];
        rmk_real h = h_inout[v];
        rmk_real g;
        rmk_real lim;
        if (sg_inactive(hc, v) || (lc < RMK_R(0.0) && lf < RMK_R(0.0))) {
            continue;
        }
        g = lc < RMK_R(0.0) ? lf : (lf < RMK_R(0.0) ? lc : rmk_min(lc, lf));
        lim = rmk_max(p->hmin, g);
        if (lc >= RMK_R(0.0) && rmk_max(p->hmin, lc) < h) {
            low_c++;
        }
        if (lf >= RMK_R(0.0) && rmk_max(p->hmin, lf) < h) {
            low_f++;
        }
        if (lim < h) {
            lowered++;
            if (g < p->hmin) {
                clamped++;
            }
            h_inout[v] = lim;
        }
    }
    (void)rmk_arena_rollback(scratch, mark);
    if (rep != NULL) {
        sg_report(rep, RMK_SGF_NONE, 0u);
        rep->lowered = lowered;
        rep->lowered_curvature = low_c;
        rep->lowered_feature = low_f;
        rep->clamped = clamped;
        rep->kinks = kinks;
        rep->skipped = skipped;
        rep->medial_vertices = medial_v;
        rep->medial_edges = medial_e;
        rep->phi_evals = evals;
    }
    return RMK_OK;
}
