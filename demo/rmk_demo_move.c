/*
 * rmk_demo_move.c - the moving-mesh demos (see rmk_demo_move.h).
 */
#include "rmk_demo_move.h"
#include "rmk_math.h"

#define DM_PI RMK_R(3.14159265358979323846)
#define DM_EQ_AREA RMK_R(0.4330127018922193) /* sqrt(3) / 4: an equilateral triangle of side 1 */

/* Rotating ellipse: the box [-1,1]^2, the ellipse's semi-axes, the size. */
#define DM_ELL_A RMK_R(0.5)
#define DM_ELL_B RMK_R(0.2)
#define DM_ELL_H RMK_R(0.1)
/* Piston: the channel's height, its longest and shortest length, the size. */
#define DM_PIS_LMAX RMK_R(3.0)
#define DM_PIS_LMID RMK_R(2.0)
#define DM_PIS_H RMK_R(0.0875)

static const char *const dm_names[RMK_DEMO_MOVE_NCASES] = { "rotating_ellipse", "piston" };
static const char *const dm_whats[RMK_DEMO_MOVE_NCASES] = {
    "[-1,1]^2 minus an ellipse (0.5 x 0.2) turning once about the centre over 80% of the steps, h = 0.1",
    "the channel [0,L] x [0,1], L = 2 + cos: 3 -> 1 -> 3 over 80% of the steps, h = 0.0875",
};

static bool dm_kind_ok(rmk_demo_move_case kind)
{
    return kind == RMK_DEMO_MOVE_ROTATING_ELLIPSE || kind == RMK_DEMO_MOVE_PISTON;
}

int rmk_demo_move_find(const char *name, rmk_demo_move_case *kind)
{
    unsigned k;
    if (name == NULL || kind == NULL) {
        return RMK_E_ARG;
    }
    for (k = 0u; k < RMK_DEMO_MOVE_NCASES; k++) { /* bound: RMK_DEMO_MOVE_NCASES cases */
        const char *a = name;
        const char *b = dm_names[k];
        size_t i;
        /* bound: the length of the case's name + 1 (the compare stops at its NUL) */
        for (i = 0u; a[i] != '\0' && a[i] == b[i]; i++) {
        }
        if (a[i] == '\0' && b[i] == '\0') {
            *kind = (rmk_demo_move_case)k;
            return RMK_OK;
        }
    }
    return RMK_E_ARG;
}

const char *rmk_demo_move_name(rmk_demo_move_case kind)
{
    return dm_kind_ok(kind) ? dm_names[kind] : NULL;
}

const char *rmk_demo_move_what(rmk_demo_move_case kind)
{
    return dm_kind_ok(kind) ? dm_whats[kind] : NULL;
}

static bool dm_scale_ok(rmk_real scale)
{
    return rmk_isfinite(scale) && scale >= RMK_DEMO_MOVE_SCALE_MIN && scale <= RMK_DEMO_MOVE_SCALE_MAX;
}

rmk_real rmk_demo_move_h(rmk_demo_move_case kind, rmk_real scale)
{
    if (!dm_kind_ok(kind) || !dm_scale_ok(scale)) {
        return RMK_R(0.0);
    }
    return (kind == RMK_DEMO_MOVE_PISTON ? DM_PIS_H : DM_ELL_H) * scale;
}

int rmk_demo_move_capacity(rmk_demo_move_case kind, rmk_real scale, size_t *max_v, size_t *max_t)
{
    rmk_real h = rmk_demo_move_h(kind, scale);
    rmk_real area;
    rmk_real perimeter;
    rmk_real nt;
    rmk_real nv;
    size_t mv;
    size_t mt;
    if (max_v == NULL || max_t == NULL || !(h > RMK_R(0.0))) {
        return RMK_E_ARG;
    }
    if (kind == RMK_DEMO_MOVE_PISTON) {
        area = DM_PIS_LMAX;                        /* 3 x 1 at the start */
        perimeter = RMK_R(2.0) * (DM_PIS_LMAX + RMK_R(1.0));
    } else {
        area = RMK_R(4.0) - DM_PI * DM_ELL_A * DM_ELL_B;
        perimeter = RMK_R(8.0) + RMK_R(2.0) * DM_PI * rmk_sqrt(RMK_R(0.5) * (DM_ELL_A * DM_ELL_A + DM_ELL_B * DM_ELL_B));
    }
    nt = area / (DM_EQ_AREA * h * h);
    nv = RMK_R(0.5) * nt + RMK_R(0.5) * perimeter / h;
    /* scale >= RMK_DEMO_MOVE_SCALE_MIN keeps nv far below the range of size_t */
    mv = (size_t)(RMK_R(1.5) * nv) + 32u;
    mt = 2u * mv + 32u;
    if (mv > RMK_MESH2_MAX_VERTICES || mt > RMK_MESH2_MAX_TRIANGLES) {
        return RMK_E_CAPACITY;
    }
    *max_v = mv;
    *max_t = mt;
    return RMK_OK;
}

size_t rmk_demo_move_bytes(rmk_demo_move_case kind, rmk_real scale)
{
    size_t mv;
    size_t mt;
    size_t work;
    size_t gen;
    size_t drv;
    size_t mov;
    if (rmk_demo_move_capacity(kind, scale, &mv, &mt) != RMK_OK) {
        return 0u;
    }
    /* rmk_generate: the start's scratch, given back before the driver
     * takes its bytes; the mover comes after both. */
    gen = RMK_GENERATE_SCRATCH_BYTES(4u * mv, mv, mt);
    drv = RMK_REMESH_BYTES(mv, mt);
    mov = RMK_MOVE_BYTES(mv, mt);
    work = gen > drv ? gen : drv;
    work = work > mov ? work : mov;
    return RMK_MESH2_BYTES(mv, mt) + work + 4u * RMK_ARENA_ALIGN;
}

/* The four corners of the axis-aligned box [x0, x1] x [y0, y1],
 * counter-clockwise from (x0, y0). */
static void dm_box_corners(rmk_real *xy, rmk_real x0, rmk_real y0, rmk_real x1, rmk_real y1)
{
    xy[0] = x0;
    xy[1] = y0;
    xy[2] = x1;
    xy[3] = y0;
    xy[4] = x1;
    xy[5] = y1;
    xy[6] = x0;
    xy[7] = y1;
}

/* u = min(k, M) / M, the fraction of the motion done at step k. */
static rmk_real dm_progress(const rmk_demo_move *d, size_t k)
{
    size_t kk = k < d->motion_steps ? k : d->motion_steps;
    return (rmk_real)kk / (rmk_real)d->motion_steps;
}

int rmk_demo_move_geometry(rmk_demo_move *d, size_t k)
{
    rmk_real u;
    rmk_real s;
    rmk_real c;
    int st;
    if (d == NULL || !dm_kind_ok(d->kind) || d->motion_steps == 0u) {
        return RMK_E_ARG;
    }
    u = dm_progress(d, k);
    st = rmk_geom_sincos(RMK_R(2.0) * DM_PI * u, &s, &c);
    if (st != RMK_OK) {
        return st;
    }
    if (d->kind == RMK_DEMO_MOVE_PISTON) {
        rmk_real len = DM_PIS_LMID + c; /* 3 at u = 0 and 1, 1 at u = 1/2 */
        rmk_geom_box *b = &d->nodes[0].u.box;
        b->cx = RMK_R(0.5) * len;
        b->hx = RMK_R(0.5) * len;
        dm_box_corners(d->corner_xy, RMK_R(0.0), RMK_R(0.0), len, RMK_R(1.0));
    } else {
        rmk_geom_ellipse *e = &d->nodes[1].u.ellipse;
        e->c = c;
        e->s = s;
    }
    st = rmk_geom_validate(&d->geom, NULL);
    if (st != RMK_OK) {
        return st;
    }
    d->step = k;
    return RMK_OK;
}

int rmk_demo_move_corner(const rmk_real p[2], rmk_real radius, rmk_real out[2], bool *found,
                         void *ctx)
{
    const rmk_demo_move *d = (const rmk_demo_move *)ctx;
    rmk_real best = RMK_R(0.0);
    size_t k;
    size_t at = RMK_DEMO_MOVE_CORNERS;
    if (d == NULL || p == NULL || out == NULL || found == NULL) {
        return RMK_E_ARG;
    }
    for (k = 0u; k < RMK_DEMO_MOVE_CORNERS; k++) { /* bound: RMK_DEMO_MOVE_CORNERS corners */
        rmk_real dx = d->corner_xy[2u * k] - p[0];
        rmk_real dy = d->corner_xy[2u * k + 1u] - p[1];
        rmk_real d2 = dx * dx + dy * dy;
        if (d2 <= radius * radius && (at == RMK_DEMO_MOVE_CORNERS || d2 < best)) {
            at = k;
            best = d2;
        }
    }
    *found = at < RMK_DEMO_MOVE_CORNERS;
    if (*found) {
        out[0] = d->corner_xy[2u * at];
        out[1] = d->corner_xy[2u * at + 1u];
    }
    return RMK_OK;
}

/* The geometry of the case at step 0, as data. */
static int dm_build_geometry(rmk_demo_move *d)
{
    int st = rmk_geom_init(&d->geom, d->nodes, RMK_DEMO_MOVE_NODES);
    if (st != RMK_OK) {
        return st;
    }
    if (d->kind == RMK_DEMO_MOVE_PISTON) {
        st = rmk_geom_add_box(&d->geom, RMK_R(0.0), RMK_R(0.0), DM_PIS_LMAX, RMK_R(1.0));
        dm_box_corners(d->corner_xy, RMK_R(0.0), RMK_R(0.0), DM_PIS_LMAX, RMK_R(1.0));
    } else {
        st = rmk_geom_add_box(&d->geom, RMK_R(-1.0), RMK_R(-1.0), RMK_R(1.0), RMK_R(1.0));
        if (st == RMK_OK) {
            st = rmk_geom_add_ellipse(&d->geom, RMK_R(0.0), RMK_R(0.0), DM_ELL_A, DM_ELL_B, RMK_R(1.0),
                                      RMK_R(0.0));
        }
        if (st == RMK_OK) {
            st = rmk_geom_add_op(&d->geom, RMK_GEOM_DIFFERENCE);
        }
        dm_box_corners(d->corner_xy, RMK_R(-1.0), RMK_R(-1.0), RMK_R(1.0), RMK_R(1.0));
    }
    if (st == RMK_OK) {
        st = rmk_geom_finish(&d->geom, NULL);
    }
    if (st == RMK_OK) {
        st = rmk_geom_sdf(&d->geom, &d->sdf);
    }
    return st;
}

int rmk_demo_move_setup(rmk_demo_move *d, rmk_demo_move_case kind, rmk_real scale, size_t steps,
                        const rmk_mover_params *prm, rmk_arena *arena)
{
    rmk_generate_params gp;
    rmk_real box[4];
    size_t v;
    int st;
    if (d == NULL || arena == NULL || steps == 0u || !dm_kind_ok(kind) || !dm_scale_ok(scale)) {
        return RMK_E_ARG;
    }
    d->kind = kind;
    d->h = rmk_demo_move_h(kind, scale);
    d->steps = steps;
    d->motion_steps = (4u * steps) / 5u;
    if (d->motion_steps == 0u) {
        d->motion_steps = 1u;
    }
    d->step = 0u;
    d->arena = arena;
    d->mover_on = false;
    d->moving_box = true;
    st = rmk_demo_move_capacity(kind, scale, &d->max_vertices, &d->max_triangles);
    if (st == RMK_OK) {
        st = dm_build_geometry(d);
    }
    if (st == RMK_OK) {
        st = rmk_demo_move_geometry(d, 0u);
    }
    if (st == RMK_OK) {
        st = rmk_geom_bbox(&d->geom, box);
    }
    if (st == RMK_OK) {
        st = rmk_mesh2_init(&d->mesh, arena, d->max_vertices, d->max_triangles);
    }
    if (st != RMK_OK) {
        return st;
    }
    gp.sdf = &d->sdf;
    gp.box[0] = box[0];
    gp.box[1] = box[1];
    gp.box[2] = box[2];
    gp.box[3] = box[3];
    gp.size.fn = NULL; /* uniform: the generator calibrates its lattice to h0 */
    gp.size.ctx = NULL;
    gp.h0 = d->h;
    gp.fixed = d->corner_xy;
    gp.n_fixed = RMK_DEMO_MOVE_CORNERS;
    gp.max_lattice = 0u;
    st = rmk_generate(&d->mesh, arena, &gp, NULL, &d->gen_info, &d->gen_report);
    if (st != RMK_OK) {
        return st;
    }
    /* The box corners follow the geometry: the mover moves RMK_VF_CORNER
     * vertices (to where rmk_demo_move_corner says), never RMK_VF_FIXED. */
    for (v = 0u; v < (size_t)d->mesh.nv; v++) { /* bound: nv vertex slots */
        uint8_t fl = d->mesh.vflag[v];
        if ((fl & RMK_VF_DELETED) == 0u && (fl & RMK_VF_FIXED) != 0u) {
            d->mesh.vflag[v] = (uint8_t)((fl & (uint8_t)~RMK_VF_FIXED) | RMK_VF_CORNER);
        }
    }
    if (prm != NULL) {
        d->prm = *prm;
    } else {
        st = rmk_mover_defaults(&d->prm, &d->sdf);
        if (st != RMK_OK) {
            return st;
        }
    }
    d->prm.sdf = &d->sdf;
    /* phi and its gradient in one call; the domain is a true distance, so
     * one Newton step p - phi grad phi lands on phi = 0 (the second step
     * never ran on the demos): one call per boundary vertex */
    d->prm.grad = rmk_geom_phi_grad;
    d->prm.project_steps = 1u;
    d->prm.size.fn = NULL; /* the vertex sizes: uniform h */
    d->prm.size.ctx = NULL;
    d->prm.corner = rmk_demo_move_corner;
    d->prm.corner_ctx = d;
    st = rmk_mover_init(&d->mover, &d->mesh, arena, &d->prm);
    if (st == RMK_OK) {
        d->mover_on = true;
    }
    return st;
}

/* Where the geometry moves from one step to the next, a margin of 2 h
 * around it: the piston's face between its two places (the walls and the
 * fixed end do not move), the disc the ellipse turns in (the box's walls
 * do not move). Outside, the boundary stays where it was. */
static void dm_moving_box(const rmk_demo_move *d, rmk_real len0, rmk_real box[4])
{
    rmk_real m = RMK_R(2.0) * d->h;
    if (d->kind == RMK_DEMO_MOVE_PISTON) {
        rmk_real len1 = RMK_R(2.0) * d->nodes[0].u.box.hx;
        box[0] = rmk_min(len0, len1) - m;
        box[1] = -m;
        box[2] = rmk_max(len0, len1) + m;
        box[3] = RMK_R(1.0) + m;
    } else {
        box[0] = -(DM_ELL_A + m);
        box[1] = -(DM_ELL_A + m);
        box[2] = DM_ELL_A + m;
        box[3] = DM_ELL_A + m;
    }
}

int rmk_demo_move_step(rmk_demo_move *d, size_t budget, rmk_mover_report *report)
{
    int st;
    rmk_real len0;
    rmk_real box[4];
    if (d == NULL || !d->mover_on) {
        return RMK_E_ARG;
    }
    len0 = RMK_R(2.0) * d->nodes[0].u.box.hx; /* the piston's length before the step */
    st = rmk_demo_move_geometry(d, d->step + 1u);
    if (st != RMK_OK) {
        return st;
    }
    dm_moving_box(d, len0, box);
    st = rmk_mover_set_moving_box(&d->mover, d->moving_box ? box : NULL);
    if (st != RMK_OK) {
        return st;
    }
    return rmk_mover_period(&d->mover, budget, report);
}

int rmk_demo_move_warm_up(rmk_demo_move *d, rmk_mover_report *report)
{
    rmk_mover_report r;
    size_t work = 0u;
    unsigned k;
    int st = RMK_OK;
    if (d == NULL || !d->mover_on || d->step != 0u) {
        return RMK_E_ARG;
    }
    /* bound: 1 + RMK_DEMO_MOVE_REST_PERIODS periods */
    for (k = 0u; k <= RMK_DEMO_MOVE_REST_PERIODS && st == RMK_OK; k++) {
        st = rmk_mover_period(&d->mover, RMK_MOVE_NO_BUDGET, &r);
        work += r.work;
    }
    r.work = work;
    if (report != NULL) {
        *report = r;
    }
    return st;
}

int rmk_demo_move_end(rmk_demo_move *d)
{
    int st;
    if (d == NULL || !d->mover_on) {
        return RMK_E_ARG;
    }
    st = rmk_mover_end(&d->mover);
    d->mover_on = false;
    return st;
}

static uint32_t dm_fnv(uint32_t h, const void *p, size_t n)
{
    const unsigned char *b = (const unsigned char *)p;
    size_t i;
    uint32_t x = h;
    for (i = 0u; i < n; i++) { /* bound: n bytes */
        x ^= (uint32_t)b[i];
        x *= 16777619u;
    }
    return x;
}

uint32_t rmk_demo_move_hash(const rmk_mesh2 *mesh)
{
    uint32_t h = 2166136261u;
    size_t nv;
    size_t nt;
    if (mesh == NULL) {
        return 0u;
    }
    nv = (size_t)mesh->nv;
    nt = (size_t)mesh->nt;
    h = dm_fnv(h, &mesh->nv, sizeof mesh->nv);
    h = dm_fnv(h, &mesh->nt, sizeof mesh->nt);
    h = dm_fnv(h, &mesh->free_vertex, sizeof mesh->free_vertex);
    h = dm_fnv(h, &mesh->free_triangle, sizeof mesh->free_triangle);
    h = dm_fnv(h, mesh->xy, 2u * nv * sizeof(rmk_real));
    h = dm_fnv(h, mesh->h, nv * sizeof(rmk_real));
    h = dm_fnv(h, mesh->vtri, nv * sizeof(rmk_index));
    h = dm_fnv(h, mesh->vflag, nv);
    h = dm_fnv(h, mesh->tri, 3u * nt * sizeof(rmk_index));
    h = dm_fnv(h, mesh->adj, 3u * nt * sizeof(rmk_index));
    return h;
}
