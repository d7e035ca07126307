/* rmk_generate.c - a mesh from nothing (see rmk_generate.h). */
#include "rmk_generate.h"
#include "rmk_slots.h"
#include "rmk_math.h"
#include "rmk_predicates.h"
#include "rmk_smooth.h"

#define R0 RMK_R(0.0)
#define SQRT3_2 RMK_R(0.86602540378443864676)
#define NO_TRI ((size_t)-1)
#ifndef RMK_GENERATE_VLIM
#define RMK_GENERATE_VLIM RMK_R(1e-3)
#endif

/* The lattice: nx points per row, ny rows; point (j, i) at
 * (ox + (i + (j odd ? 1/2 : 0)) s, oy + j s sqrt(3)/2). Row pair j (rows j
 * and j + 1) has 2 (nx - 1) triangles: "up" d = 0 and "down" d = 1 for
 * each i < nx - 1, id = 2 (j (nx - 1) + i) + d. */
typedef struct lattice {
    size_t nx, ny;
    rmk_real ox, oy, s;
} lattice;

static size_t lat_nt(const lattice *L) { return 2u * (L->nx - 1u) * (L->ny - 1u); }

static void lat_point(const lattice *L, size_t j, size_t i, rmk_real p[2])
{
    rmk_real fi = (rmk_real)i + ((j & 1u) != 0u ? RMK_R(0.5) : R0);
    p[0] = L->ox + fi * L->s;
    p[1] = L->oy + (rmk_real)j * (L->s * SQRT3_2);
}

static size_t lat_tri(const lattice *L, size_t j, size_t i, size_t d)
{
    return 2u * (j * (L->nx - 1u) + i) + d;
}

/* Lattice vertex ids of triangle id, counter-clockwise. */
static void lat_corners(const lattice *L, size_t id, size_t c[3])
{
    size_t d = id & 1u;
    size_t cell = id >> 1u;
    size_t j = cell / (L->nx - 1u);
    size_t i = cell % (L->nx - 1u);
    size_t lo = j * L->nx;      /* first point of row j */
    size_t hi = lo + L->nx;     /* first point of row j + 1 */
    if ((j & 1u) == 0u) {
        if (d == 0u) {
            c[0] = lo + i; c[1] = lo + i + 1u; c[2] = hi + i;
        } else {
            c[0] = lo + i + 1u; c[1] = hi + i + 1u; c[2] = hi + i;
        }
    } else {
        if (d == 0u) {
            c[0] = lo + i; c[1] = hi + i + 1u; c[2] = hi + i;
        } else {
            c[0] = lo + i; c[1] = lo + i + 1u; c[2] = hi + i + 1u;
        }
    }
}

/* The up-to-six triangles around point (j, i), counter-clockwise from the
 * +x direction; NO_TRI where the lattice ends. */
static void lat_around(const lattice *L, size_t j, size_t i, size_t k[6])
{
    size_t n;
    size_t ci = L->nx - 1u; /* cells per row pair */
    for (n = 0u; n < 6u; n++) { /* bound: 6 triangles around a point */
        k[n] = NO_TRI;
    }
    if (j + 1u < L->ny) {           /* row pair j, above */
        if ((j & 1u) == 0u) {
            if (i < ci) { k[0] = lat_tri(L, j, i, 0u); }
            if (i >= 1u) { k[1] = lat_tri(L, j, i - 1u, 1u); k[2] = lat_tri(L, j, i - 1u, 0u); }
        } else {
            if (i < ci) { k[0] = lat_tri(L, j, i, 1u); k[1] = lat_tri(L, j, i, 0u); }
            if (i >= 1u) { k[2] = lat_tri(L, j, i - 1u, 1u); }
        }
    }
    if (j >= 1u) {                  /* row pair j - 1, below */
        size_t jb = j - 1u;
        if ((jb & 1u) == 0u) {
            if (i >= 1u) { k[3] = lat_tri(L, jb, i - 1u, 1u); }
            if (i < ci) { k[4] = lat_tri(L, jb, i, 0u); k[5] = lat_tri(L, jb, i, 1u); }
        } else {
            if (i >= 1u) { k[3] = lat_tri(L, jb, i - 1u, 0u); k[4] = lat_tri(L, jb, i - 1u, 1u); }
            if (i < ci) { k[5] = lat_tri(L, jb, i, 0u); }
        }
    }
}

static int size_ok(rmk_real h)
{
    if (!rmk_isfinite(h)) {
        return RMK_E_NONFINITE;
    }
    return h > R0 ? RMK_OK : RMK_E_HRANGE;
}

/* The smallest size over the sample grid (inside points if there are any). */
static int smallest_size(const rmk_generate_params *gp, rmk_real *hmin)
{
    size_t a;
    size_t b;
    rmk_real best_in = R0;
    rmk_real best_all = R0;
    bool any_in = false;
    bool any = false;
    if (gp->size.fn == NULL) {
        *hmin = gp->h0;
        return RMK_OK;
    }
    for (a = 0u; a < RMK_GENERATE_SAMPLES; a++) {     /* bound: 17 x 17 samples */
        for (b = 0u; b < RMK_GENERATE_SAMPLES; b++) { /* bound: RMK_GENERATE_SAMPLES */
            rmk_real p[2];
            rmk_real h;
            rmk_real d;
            int st;
            rmk_real fa = (rmk_real)a / (rmk_real)(RMK_GENERATE_SAMPLES - 1u);
            rmk_real fb = (rmk_real)b / (rmk_real)(RMK_GENERATE_SAMPLES - 1u);
            p[0] = gp->box[0] + fa * (gp->box[2] - gp->box[0]);
            p[1] = gp->box[1] + fb * (gp->box[3] - gp->box[1]);
            h = gp->size.fn(p, gp->size.ctx);
            st = size_ok(h);
            if (st != RMK_OK) {
                return st;
            }
            d = gp->sdf->phi(p, gp->sdf->ctx);
            if (!any || h < best_all) {
                best_all = h;
                any = true;
            }
            if (d <= R0 && (!any_in || h < best_in)) {
                best_in = h;
                any_in = true;
            }
        }
    }
    *hmin = any_in ? best_in : best_all;
    return RMK_OK;
}

static bool lattice_for(const rmk_generate_params *gp, rmk_real s, size_t max_lattice, lattice *L)
{
    rmk_real w = gp->box[2] - gp->box[0];
    rmk_real hgt = gp->box[3] - gp->box[1];
    rmk_real cx = w / s;
    rmk_real cy = hgt / (s * SQRT3_2);
    if (!(cx < (rmk_real)max_lattice) || !(cy < (rmk_real)max_lattice)) {
        return false;
    }
    L->nx = (size_t)cx + 4u;
    L->ny = (size_t)cy + 4u;
    if (L->nx > max_lattice / L->ny) {
        return false;
    }
    L->s = s;
    L->ox = gp->box[0] - s;
    L->oy = gp->box[1] - s * SQRT3_2;
    return true;
}

/* Step 3: which lattice triangles are inside. Returns the count.
 * The centroid first: every point of a lattice triangle is within
 * s / sqrt(3) of it, so when phi(centroid) < -RMK_GENERATE_DEEP s the
 * corners and edge points are inside for any phi whose slope is below
 * RMK_GENERATE_DEEP sqrt(3) (3.5; a distance has 1) and are not
 * evaluated: most of a large domain's triangles cost one phi call instead
 * of 13 (docs/remesh.md, "Round 5"). */
#ifndef RMK_GENERATE_DEEP
#define RMK_GENERATE_DEEP RMK_R(2.0)
#endif
static int keep_inside(const rmk_generate_params *gp, const lattice *L, uint8_t *keep,
                       size_t *kept, size_t *centred)
{
    size_t t;
    size_t n = 0u;
    size_t nc = 0u;
    rmk_real geps = RMK_R(1e-3) * L->s;
    rmk_real vlim = RMK_GENERATE_VLIM * L->s;
    rmk_real deep = -RMK_GENERATE_DEEP * L->s;
    for (t = 0u; t < lat_nt(L); t++) { /* bound: every lattice triangle once */
        size_t c[3];
        rmk_real p[3][2];
        rmk_real g[2];
        rmk_real dc;
        unsigned k;
        bool in = true;
        lat_corners(L, t, c);
        for (k = 0u; k < 3u; k++) { /* bound: 3 corners */
            lat_point(L, c[k] / L->nx, c[k] % L->nx, p[k]);
        }
        g[0] = (p[0][0] + p[1][0] + p[2][0]) / RMK_R(3.0);
        g[1] = (p[0][1] + p[1][1] + p[2][1]) / RMK_R(3.0);
        dc = gp->sdf->phi(g, gp->sdf->ctx);
        if (!rmk_isfinite(dc)) {
            return RMK_E_NONFINITE;
        }
        if (dc < R0) {
            nc++; /* the area estimate of the domain */
        }
        in = dc < -geps;
        for (k = 0u; k < 3u && in && !(dc < deep); k++) { /* bound: 3 corners */
            rmk_real d = gp->sdf->phi(p[k], gp->sdf->ctx);
            if (!rmk_isfinite(d)) {
                return RMK_E_NONFINITE;
            }
            if (!(d < vlim)) {
                in = false;
            }
        }
        for (k = 0u; k < 9u && in && !(dc < deep); k++) { /* bound: 9, 3 points on each edge */
            rmk_real w = RMK_R(0.25) * (rmk_real)(k % 3u + 1u);
            const rmk_real *a = p[k / 3u];
            const rmk_real *b = p[(k / 3u + 1u) % 3u];
            rmk_real d;
            g[0] = a[0] + w * (b[0] - a[0]);
            g[1] = a[1] + w * (b[1] - a[1]);
            d = gp->sdf->phi(g, gp->sdf->ctx);
            if (!rmk_isfinite(d)) {
                return RMK_E_NONFINITE;
            }
            if (!(d < vlim)) {
                in = false;
            }
        }
        keep[t] = in ? 1u : 0u;
        if (in) {
            n++;
        }
    }
    *kept = n;
    *centred = nc;
    return RMK_OK;
}

/* Step 4 for one point: keep only its largest fan. Returns triangles dropped. */
static size_t one_fan(const lattice *L, uint8_t *keep, size_t j, size_t i)
{
    size_t k[6];
    bool b[6];
    size_t n;
    size_t runs = 0u;
    size_t best_start = 0u;
    size_t best_len = 0u;
    size_t dropped = 0u;
    lat_around(L, j, i, k);
    for (n = 0u; n < 6u; n++) { /* bound: 6 */
        b[n] = k[n] != NO_TRI && keep[k[n]] != 0u;
    }
    for (n = 0u; n < 6u; n++) { /* bound: 6; runs of kept triangles, cyclically */
        if (b[n] && !b[(n + 5u) % 6u]) {
            size_t len = 0u;
            while (len < 6u && b[(n + len) % 6u]) { /* at most 6 */
                len++;
            }
            runs++;
            if (len > best_len) {
                best_len = len;
                best_start = n;
            }
        }
    }
    if (runs <= 1u) {
        return 0u;
    }
    for (n = 0u; n < 6u; n++) { /* bound: 6 */
        size_t off = (n + 6u - best_start) % 6u;
        if (b[n] && off >= best_len) {
            keep[k[n]] = 0u;
            dropped++;
        }
    }
    return dropped;
}

static int snap_fixed(rmk_mesh2 *m, const rmk_generate_params *gp, rmk_real s,
                      rmk_generate_info *info, size_t first)
{
    size_t f;
    for (f = first; f < gp->n_fixed; f++) { /* bound: n_fixed points, one scan of nv each */
        const rmk_real *q = &gp->fixed[2u * f];
        rmk_real d;
        bool on_boundary;
        size_t v;
        rmk_index best = RMK_NONE;
        rmk_real best_d2 = R0;
        if (!rmk_isfinite(q[0]) || !rmk_isfinite(q[1])) {
            info->index = f;
            return RMK_E_NONFINITE;
        }
        d = gp->sdf->phi(q, gp->sdf->ctx);
        on_boundary = rmk_abs(d) <= RMK_R(1e-2) * s;
        for (v = 0u; v < (size_t)m->nv; v++) { /* bound: nv vertex slots */
            rmk_real dx;
            rmk_real dy;
            rmk_real d2;
            uint8_t fl = m->vflag[v];
            if ((fl & (RMK_VF_DELETED | RMK_VF_FIXED)) != 0u) {
                continue;
            }
            if (on_boundary && (fl & RMK_VF_BOUNDARY) == 0u) {
                continue;
            }
            dx = m->xy[2u * v] - q[0];
            dy = m->xy[2u * v + 1u] - q[1];
            d2 = dx * dx + dy * dy;
            /* the nearest vertex whose snap inverts and folds nothing */
            if ((best == RMK_NONE || d2 < best_d2) && rmk_slots_move_ok(m, (rmk_index)v, q)) {
                best = (rmk_index)v;
                best_d2 = d2;
            }
        }
        if (best == RMK_NONE) {
            info->index = f;
            return RMK_E_REFUSED;
        }
        m->xy[2u * (size_t)best] = q[0];
        m->xy[2u * (size_t)best + 1u] = q[1];
        m->vflag[best] = (uint8_t)(m->vflag[best] | RMK_VF_FIXED);
    }
    return RMK_OK;
}

/* A snap was refused: the lattice is too coarse for the boundary near the
 * point (a thin part: the airfoil's trailing edge). Fit the mesh first,
 * with the points so far fixed: rounds of one density pass and
 * RMK_GENERATE_PREFIT_SPRINGS spring iterations (boundary vertices
 * projected onto phi = 0), then the snaps are tried again from the
 * refused point on; at most RMK_GENERATE_PREFIT_ROUNDS rounds. Uses
 * RMK_DENSITY_BYTES + RMK_SMOOTH_BYTES of the arena while it runs. */
static int prefit(rmk_mesh2 *mesh, rmk_arena *arena, const rmk_generate_params *gp, rmk_real s,
                  rmk_generate_info *info)
{
    rmk_density_options dopt;
    rmk_smooth_params sp;
    unsigned round;
    int st = RMK_E_REFUSED;
    (void)rmk_density_defaults(&dopt);
    (void)rmk_smooth_defaults(&sp);
    dopt.size.fn = gp->size.fn;
    dopt.size.ctx = gp->size.ctx;
    dopt.sdf = gp->sdf;
    sp.size.fn = gp->size.fn;
    sp.size.ctx = gp->size.ctx;
    sp.sdf = gp->sdf;
    /* bound: RMK_GENERATE_PREFIT_ROUNDS rounds */
    for (round = 0u; round < RMK_GENERATE_PREFIT_ROUNDS && st == RMK_E_REFUSED; round++) {
        unsigned k;
        int dst = rmk_density_pass(mesh, arena, &dopt, NULL);
        if (dst != RMK_OK) {
            return dst;
        }
        for (k = 0u; k < RMK_GENERATE_PREFIT_SPRINGS; k++) { /* bound: PREFIT_SPRINGS */
            dst = rmk_smooth_iteration(mesh, arena, &sp, NULL);
            if (dst != RMK_OK) {
                return dst;
            }
        }
        st = snap_fixed(mesh, gp, s, info, info->index);
    }
    return st;
}

/* The domain of the refinement before the cut: everything is inside, so
 * interior vertices move freely (guarded) and the projection of a boundary
 * vertex fails (no gradient): the lattice's outline stays where it is. */
static rmk_real phi_everywhere_inside(const rmk_real p[2], void *ctx)
{
    (void)p;
    (void)ctx;
    return RMK_R(-1.0);
}

/* Delaunay flip sweeps over the live interior edges until one flips
 * nothing; at most RMK_GENERATE_REFINE_FLIPS sweeps of 3 nt slots. */
static void flip_sweeps(rmk_mesh2 *m)
{
    unsigned pass;
    for (pass = 0u; pass < RMK_GENERATE_REFINE_FLIPS; pass++) { /* bound: REFINE_FLIPS sweeps */
        size_t e;
        size_t flips = 0u;
        for (e = 0u; e < 3u * (size_t)m->nt; e++) { /* bound: 3 nt half-edge slots */
            rmk_index he = (rmk_index)e;
            bool flipped = false;
            if (rmk_mesh2_triangle_live(m, rmk_edge_tri(he)) && m->adj[he] != RMK_NONE &&
                he < m->adj[he]) {
                (void)rmk_mesh2_flip_if(m, he, RMK_FLIP_DELAUNAY, R0, &flipped, NULL);
                flips += flipped ? 1u : 0u;
            }
        }
        if (flips == 0u) {
            break;
        }
    }
}

/* Graded start, step 1: the uncut box lattice is refined to the size
 * field (rounds of a density pass, Delaunay flips and spring iterations
 * that hold the lattice's outline), so that the cut of step 2 sees the
 * domain at the local size: a thin part (the airfoil) is resolved. At most
 * RMK_GENERATE_REFINE_ROUNDS rounds; stops after a round without a split
 * or collapse. Uses RMK_DENSITY_BYTES, then RMK_SMOOTH_BYTES. */
static int refine_box(rmk_mesh2 *mesh, rmk_arena *arena, const rmk_generate_params *gp)
{
    rmk_density_options dopt;
    rmk_smooth_params sp;
    rmk_sdf inside;
    unsigned round;
    (void)rmk_density_defaults(&dopt);
    (void)rmk_smooth_defaults(&sp);
    inside.phi = phi_everywhere_inside;
    inside.ctx = NULL;
    dopt.size.fn = gp->size.fn;
    dopt.size.ctx = gp->size.ctx;
    dopt.sdf = NULL;
    sp.size.fn = gp->size.fn;
    sp.size.ctx = gp->size.ctx;
    sp.sdf = &inside;
    sp.project_steps = 1u;
    for (round = 0u; round < RMK_GENERATE_REFINE_ROUNDS; round++) { /* bound: REFINE_ROUNDS */
        rmk_density_report dr;
        unsigned k;
        int st = rmk_density_pass(mesh, arena, &dopt, &dr);
        if (st != RMK_OK) {
            return st;
        }
        flip_sweeps(mesh);
        for (k = 0u; k < RMK_GENERATE_REFINE_SPRINGS; k++) { /* bound: REFINE_SPRINGS */
            st = rmk_smooth_iteration(mesh, arena, &sp, NULL);
            if (st != RMK_OK) {
                return st;
            }
        }
        if (dr.splits + dr.collapses == 0u) {
            break;
        }
    }
    return RMK_OK;
}

/* The cut's rule for live triangle t of the refined box mesh (DistMesh's,
 * as keep_inside, with geps relative to t's longest edge). */
static int keep_triangle(const rmk_mesh2 *m, const rmk_sdf *sdf, size_t t, uint8_t *keep)
{
    const rmk_index *c = &m->tri[3u * t];
    const rmk_real *p[3];
    rmk_real g[2];
    rmk_real lmax = R0;
    rmk_real geps;
    rmk_real d;
    unsigned k;
    bool in = true;
    for (k = 0u; k < 3u; k++) { /* bound: 3 corners */
        p[k] = &m->xy[2u * (size_t)c[k]];
    }
    for (k = 0u; k < 3u; k++) { /* bound: 3 edges */
        rmk_real dx = p[(k + 1u) % 3u][0] - p[k][0];
        rmk_real dy = p[(k + 1u) % 3u][1] - p[k][1];
        lmax = rmk_max(lmax, dx * dx + dy * dy);
    }
    geps = RMK_R(1e-3) * rmk_sqrt(lmax);
    for (k = 0u; k < 12u && in; k++) { /* bound: 3 corners + 3 points on each edge */
        const rmk_real *a = p[k / 4u];
        const rmk_real *b = p[(k / 4u + 1u) % 3u];
        rmk_real w = RMK_R(0.25) * (rmk_real)(k % 4u);
        g[0] = a[0] + w * (b[0] - a[0]);
        g[1] = a[1] + w * (b[1] - a[1]);
        d = sdf->phi(g, sdf->ctx);
        if (!rmk_isfinite(d)) {
            return RMK_E_NONFINITE;
        }
        in = d < geps;
    }
    g[0] = (p[0][0] + p[1][0] + p[2][0]) / RMK_R(3.0);
    g[1] = (p[0][1] + p[1][1] + p[2][1]) / RMK_R(3.0);
    d = in ? sdf->phi(g, sdf->ctx) : R0;
    if (!rmk_isfinite(d)) {
        return RMK_E_NONFINITE;
    }
    keep[t] = (in && d < -geps) ? 1u : 0u;
    return RMK_OK;
}

/* Fix-up of the cut for vertex v (as one_fan on the lattice): if the kept
 * triangles around v form more than one run, only the longest stays (the
 * first in the walk on a tie). Two walks of v's fan (at most nt steps
 * each); a closed fan is walked from a dropped triangle so that no run
 * wraps. Returns the triangles dropped. */
static size_t mesh_one_fan(const rmk_mesh2 *m, uint8_t *keep, rmk_index v)
{
    rmk_index e0 = m->vtri[v];
    rmk_index e = e0;
    rmk_index start = e0;
    bool closed = false;
    bool found_out = false;
    size_t k;
    size_t n;
    size_t runs = 0u;
    size_t best = 0u;
    size_t best_len = 0u;
    size_t len = 0u;
    size_t dropped = 0u;
    for (k = 0u; k < (size_t)m->nt; k++) { /* bound: a fan has at most nt triangles */
        if (!found_out && keep[rmk_edge_tri(e)] == 0u) {
            start = e;
            found_out = true;
        }
        e = rmk_edge_turn_ccw(m, e);
        if (e == RMK_NONE) {
            break;
        }
        if (e == e0) {
            closed = true;
            break;
        }
    }
    if (closed && !found_out) {
        return 0u;
    }
    if (!closed) {
        start = e0;
    }
    e = start;
    for (n = 0u; n < (size_t)m->nt; n++) { /* bound: the same fan */
        if (keep[rmk_edge_tri(e)] != 0u) {
            if (len == 0u) {
                runs++;
            }
            len++;
            if (len > best_len) {
                best_len = len;
                best = n + 1u - len;
            }
        } else {
            len = 0u;
        }
        e = rmk_edge_turn_ccw(m, e);
        if (e == RMK_NONE || e == start) {
            break;
        }
    }
    if (runs <= 1u) {
        return 0u;
    }
    e = start;
    for (n = 0u; n < (size_t)m->nt; n++) { /* bound: the same fan */
        size_t t = rmk_edge_tri(e);
        if (keep[t] != 0u && (n < best || n >= best + best_len)) {
            keep[t] = 0u;
            dropped++;
        }
        e = rmk_edge_turn_ccw(m, e);
        if (e == RMK_NONE || e == start) {
            break;
        }
    }
    return dropped;
}

/* Graded start, step 2: the refined box mesh is cut to the domain (the
 * keep rule per triangle, the fan fix-up, unused vertices dropped) and
 * the rest imported again into the same mesh. keep: [max_triangles]
 * bytes, vmap: [max_vertices] indices, xy and tri: the import arrays. */
static int cut_refined(rmk_mesh2 *mesh, rmk_arena *arena, const rmk_generate_params *gp,
                       uint8_t *keep, rmk_index *vmap, rmk_real *xy, rmk_index *tri,
                       rmk_generate_info *info)
{
    size_t t;
    size_t v;
    size_t sweeps;
    size_t changed = 1u;
    size_t nv = 0u;
    size_t nt = 0u;
    size_t kept = 0u;
    int st;
    for (t = 0u; t < (size_t)mesh->nt; t++) { /* bound: nt triangle slots */
        keep[t] = 0u;
        if (rmk_mesh2_triangle_live(mesh, (rmk_index)t)) {
            st = keep_triangle(mesh, gp->sdf, t, keep);
            if (st != RMK_OK) {
                return st;
            }
            kept += keep[t];
        }
    }
    info->kept = kept;
    info->dropped = 0u;
    /* bound: kept + 1 sweeps: each that changes something drops >= 1 triangle. */
    for (sweeps = 0u; sweeps <= kept && changed != 0u; sweeps++) {
        changed = 0u;
        for (v = 0u; v < (size_t)mesh->nv; v++) { /* bound: nv vertex slots */
            if (rmk_mesh2_vertex_live(mesh, (rmk_index)v)) {
                changed += mesh_one_fan(mesh, keep, (rmk_index)v);
            }
        }
        info->dropped += changed;
    }
    for (v = 0u; v < (size_t)mesh->nv; v++) { /* bound: nv vertex slots */
        vmap[v] = RMK_NONE;
    }
    for (t = 0u; t < (size_t)mesh->nt; t++) { /* bound: nt triangle slots */
        unsigned k;
        if (keep[t] == 0u) {
            continue;
        }
        for (k = 0u; k < 3u; k++) { /* bound: 3 corners */
            rmk_index c = mesh->tri[3u * t + k];
            if (vmap[c] == RMK_NONE) {
                vmap[c] = (rmk_index)nv;
                xy[2u * nv] = mesh->xy[2u * (size_t)c];
                xy[2u * nv + 1u] = mesh->xy[2u * (size_t)c + 1u];
                nv++;
            }
            tri[3u * nt + k] = vmap[c];
        }
        nt++;
    }
    if (nt == 0u) {
        return RMK_E_CAPACITY;
    }
    st = rmk_mesh2_import(mesh, arena, xy, nv, tri, nt, NULL);
    if (st != RMK_OK) {
        return st;
    }
    info->vertices = nv;
    info->triangles = nt;
    return RMK_OK;
}

/* Field by field: no memcpy. */
static void info_copy(rmk_generate_info *d, const rmk_generate_info *s)
{
    d->spacing = s->spacing;
    d->lattice_vertices = s->lattice_vertices;
    d->lattice_triangles = s->lattice_triangles;
    d->kept = s->kept;
    d->dropped = s->dropped;
    d->vertices = s->vertices;
    d->triangles = s->triangles;
    d->index = s->index;
    d->graded = s->graded;
}

static void info_clear(rmk_generate_info *info)
{
    info->spacing = R0;
    info->lattice_vertices = 0u;
    info->lattice_triangles = 0u;
    info->kept = 0u;
    info->dropped = 0u;
    info->vertices = 0u;
    info->triangles = 0u;
    info->index = 0u;
    info->graded = false;
}

/* The start's arrays (RMK_GENERATE_ARRAY_BYTES): keep flags, numbering,
 * the import's coordinates and triangles. false: the arena is short. */
static bool take_arrays(rmk_arena *arena, size_t max_lat, const rmk_mesh2 *mesh, uint8_t **keep,
                        rmk_index **vmap, rmk_real **xy, rmk_index **tri)
{
    *keep = (uint8_t *)rmk_arena_alloc(
        arena, RMK_ARENA_ARRAY_BYTES(RMK_GENERATE_KEEP_BYTES(max_lat, mesh->max_triangles), 1u),
        RMK_ARENA_ALIGN);
    *vmap = (rmk_index *)rmk_arena_alloc(
        arena,
        RMK_ARENA_ARRAY_BYTES(RMK_GENERATE_VMAP_COUNT(max_lat, mesh->max_vertices), sizeof(rmk_index)),
        RMK_ARENA_ALIGN);
    *xy = (rmk_real *)rmk_arena_alloc(
        arena, RMK_ARENA_ARRAY_BYTES(2u * (size_t)mesh->max_vertices, sizeof(rmk_real)),
        RMK_ARENA_ALIGN);
    *tri = (rmk_index *)rmk_arena_alloc(
        arena, RMK_ARENA_ARRAY_BYTES(3u * (size_t)mesh->max_triangles, sizeof(rmk_index)),
        RMK_ARENA_ALIGN);
    return *keep != NULL && *vmap != NULL && *xy != NULL && *tri != NULL;
}

/* One try of the start (steps 1-6 of rmk_generate.h): the lattice cut to
 * the domain, or with `graded` the box lattice refined to the size field
 * and then cut; the fixed points snapped. Returns the status of the snap
 * (RMK_E_REFUSED: info->index) or an earlier error; *sp gets the spacing. */
static int start_once(rmk_mesh2 *mesh, rmk_arena *arena, const rmk_generate_params *gp,
                      bool graded, rmk_generate_info *ip, rmk_real *sp)
{
    rmk_generate_info info;
    size_t mark;
    size_t max_lat;
    rmk_real s;
    lattice L;
    uint8_t *keep = NULL;
    rmk_index *vmap;
    rmk_real *xy;
    rmk_index *tri;
    size_t kept = 0u;
    size_t nv = 0u;
    size_t nt = 0u;
    size_t t;
    size_t v;
    unsigned grow;
    size_t centred = 0u;
    bool calibrated = false;
    bool recal = false;
    bool fits = false;
    int st = RMK_OK;
    info_clear(&info);
    if (mesh == NULL || arena == NULL || gp == NULL || gp->sdf == NULL || gp->sdf->phi == NULL ||
        (gp->fixed == NULL && gp->n_fixed > 0u)) {
        return RMK_E_ARG;
    }
    for (v = 0u; v < 4u; v++) { /* bound: 4 box coordinates */
        if (!rmk_isfinite(gp->box[v])) {
            return RMK_E_ARG;
        }
    }
    if (!(gp->box[2] > gp->box[0]) || !(gp->box[3] > gp->box[1])) {
        return RMK_E_ARG;
    }
    if (gp->size.fn == NULL && size_ok(gp->h0) != RMK_OK) {
        return RMK_E_ARG;
    }
    max_lat = gp->max_lattice != 0u ? gp->max_lattice : 4u * (size_t)mesh->max_vertices;
    st = smallest_size(gp, &s);
    if (st != RMK_OK) {
        return st;
    }
    if (graded) {
        /* a coarse box lattice: about max_vertices / REFINE_COARSE points */
        rmk_real area = (gp->box[2] - gp->box[0]) * (gp->box[3] - gp->box[1]);
        rmk_real nc = (rmk_real)mesh->max_vertices / (rmk_real)RMK_GENERATE_REFINE_COARSE;
        rmk_real sc = rmk_sqrt(area / (SQRT3_2 * rmk_max(nc, RMK_R(1.0))));
        s = rmk_max(s, sc);
    }
    if (graded && rmk_arena_left(arena) < RMK_GENERATE_MAXZ(RMK_DENSITY_BYTES(mesh->max_vertices,
                                                                            mesh->max_triangles),
                                                          RMK_SMOOTH_BYTES(mesh->max_vertices))) {
        return RMK_E_NOMEM; /* the refinement's room, before the mesh is touched */
    }
    mark = rmk_arena_mark(arena);
    if (!take_arrays(arena, max_lat, mesh, &keep, &vmap, &xy, &tri)) {
        (void)rmk_arena_rollback(arena, mark);
        return RMK_E_NOMEM;
    }
    /* At most RMK_GENERATE_GROW growths and one calibration. */
    for (grow = 0u; grow <= RMK_GENERATE_GROW + 1u && !fits; grow++) {
        size_t sweeps;
        size_t changed = 1u;
        size_t dropped = 0u;
        if (grow > 0u && !recal) {
            s *= RMK_R(1.25);
        }
        recal = false;
        if (!lattice_for(gp, s, max_lat, &L)) {
            continue;
        }
        if (graded) {
            kept = lat_nt(&L); /* the whole box: the cut comes after the refinement */
            for (t = 0u; t < kept; t++) { /* bound: the lattice's triangles */
                keep[t] = 1u;
            }
            centred = kept;
        } else {
            st = keep_inside(gp, &L, keep, &kept, &centred);
        }
        if (st != RMK_OK) {
            (void)rmk_arena_rollback(arena, mark);
            return st;
        }
        if (!calibrated && gp->size.fn == NULL && kept > 0u && kept < centred) {
            /* The kept triangles miss a strip along the boundary that the
             * springs will stretch the mesh over: shrink the spacing by the
             * square root of the area ratio (estimated by the triangles
             * whose centroid is inside), once, so that the node count
             * matches h. */
            s *= rmk_sqrt((rmk_real)kept / (rmk_real)centred);
            calibrated = true;
            recal = true; /* the next try keeps this spacing */
            continue;
        }
        calibrated = true;
        /* Fix-up sweeps, bound: kept + 1 (each that changes something drops
         * >= 1 triangle). */
        for (sweeps = 0u; sweeps <= kept && changed != 0u; sweeps++) {
            size_t j;
            size_t i;
            changed = 0u;
            for (j = 0u; j < L.ny; j++) {     /* bound: ny lattice rows */
                for (i = 0u; i < L.nx; i++) { /* bound: nx points per row */
                    changed += one_fan(&L, keep, j, i);
                }
            }
            dropped += changed;
        }
        /* Count what is left and number the used points. */
        for (v = 0u; v < L.nx * L.ny; v++) { /* bound: nx ny lattice points */
            vmap[v] = RMK_NONE;
        }
        nv = 0u;
        nt = 0u;
        fits = true;
        for (t = 0u; t < lat_nt(&L) && fits; t++) { /* bound: the lattice triangles */
            size_t c[3];
            unsigned k;
            if (keep[t] == 0u) {
                continue;
            }
            if (nt >= (size_t)mesh->max_triangles) {
                fits = false;
                break;
            }
            lat_corners(&L, t, c);
            for (k = 0u; k < 3u; k++) { /* bound: 3 corners */
                if (vmap[c[k]] == RMK_NONE) {
                    if (nv >= (size_t)mesh->max_vertices) {
                        fits = false;
                        break;
                    }
                    vmap[c[k]] = (rmk_index)nv;
                    lat_point(&L, c[k] / L.nx, c[k] % L.nx, &xy[2u * nv]);
                    nv++;
                }
                tri[3u * nt + k] = vmap[c[k]];
            }
            nt++;
        }
        info.spacing = s;
        info.lattice_vertices = L.nx * L.ny;
        info.lattice_triangles = lat_nt(&L);
        info.kept = kept;
        info.dropped = dropped;
    }
    if (!fits || nt == 0u) {
        (void)rmk_arena_rollback(arena, mark);
        return RMK_E_CAPACITY;
    }
    if (gp->size.fn != NULL) {
        for (v = 0u; v < nv; v++) { /* bound: nv; the sizes before the mesh is written */
            st = size_ok(gp->size.fn(&xy[2u * v], gp->size.ctx));
            if (st != RMK_OK) {
                (void)rmk_arena_rollback(arena, mark);
                return st;
            }
        }
    }
    st = rmk_mesh2_import(mesh, arena, xy, nv, tri, nt, NULL);
    if (st == RMK_OK && graded) {
        for (v = 0u; v < nv; v++) { /* bound: nv vertices; sizes checked above */
            mesh->h[v] = gp->size.fn(&mesh->xy[2u * v], gp->size.ctx);
        }
        /* the refinement has the scratch to itself; the cut takes the
         * arrays again (the same bytes) */
        (void)rmk_arena_rollback(arena, mark);
        st = refine_box(mesh, arena, gp);
        if (st == RMK_OK && !take_arrays(arena, max_lat, mesh, &keep, &vmap, &xy, &tri)) {
            st = RMK_E_NOMEM;
        }
        if (st == RMK_OK) {
            st = cut_refined(mesh, arena, gp, keep, vmap, xy, tri, &info);
        }
        nv = info.vertices;
    } else {
        info.vertices = nv;
        info.triangles = nt;
    }
    (void)rmk_arena_rollback(arena, mark);
    if (st != RMK_OK) {
        return st;
    }
    for (v = 0u; v < nv; v++) { /* bound: nv; sizes at the vertices */
        mesh->h[v] = gp->size.fn == NULL ? gp->h0 : gp->size.fn(&mesh->xy[2u * v], gp->size.ctx);
    }
    info.graded = graded;
    st = snap_fixed(mesh, gp, s, &info, 0u);
    *sp = s;
    info_copy(ip, &info);
    return st;
}

int rmk_generate_start(rmk_mesh2 *mesh, rmk_arena *arena, const rmk_generate_params *gp,
                       rmk_generate_info *info_out)
{
    rmk_generate_info info;
    rmk_real s = R0;
    int st;
    info_clear(&info);
    /* a size function: the graded start, which resolves the small sizes
     * (a uniform lattice at the capacity's spacing misses thin parts) */
    st = start_once(mesh, arena, gp, gp != NULL && gp->size.fn != NULL, &info, &s);
    if (st == RMK_E_REFUSED) {
        st = prefit(mesh, arena, gp, s, &info);
    }
    if (info_out != NULL) {
        info_copy(info_out, &info);
    }
    return st;
}

int rmk_generate(rmk_mesh2 *mesh, rmk_arena *arena, const rmk_generate_params *gp,
                 const rmk_remesh_params *rp, rmk_generate_info *info,
                 rmk_remesh_report *report)
{
    rmk_remesh_params p;
    int st;
    if (gp == NULL) {
        return RMK_E_ARG;
    }
    st = rmk_generate_start(mesh, arena, gp, info);
    if (st != RMK_OK) {
        return st;
    }
    (void)rmk_remesh_defaults(&p, gp->sdf);
    if (rp != NULL) { /* field by field: no memcpy */
        p.max_iter = rp->max_iter;
        p.dptol = rp->dptol;
        p.density_every = rp->density_every;
        p.density_until = rp->density_until;
        p.alpha = rp->alpha;
        p.beta = rp->beta;
        p.flip_passes = rp->flip_passes;
        p.flip_rule = rp->flip_rule;
        p.flip_margin = rp->flip_margin;
        p.q_min_goal = rp->q_min_goal;
        p.q_mean_goal = rp->q_mean_goal;
        p.fscale = rp->fscale;
        p.dt = rp->dt;
        p.halvings = rp->halvings;
        p.polish_rounds = rp->polish_rounds;
        p.mean_sweeps = rp->mean_sweeps;
        p.valence_every = rp->valence_every;
    }
    p.sdf = gp->sdf;
    p.size.fn = gp->size.fn;
    p.size.ctx = gp->size.ctx;
    return rmk_remesh_run(mesh, arena, &p, report);
}
