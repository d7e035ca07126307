/*
 * rmk_move.c - the mover: one bounded call per control period (see
 * rmk_move.h for the method, the work bound and the guarantees).
 */
#include "rmk_move.h"
#include "rmk_math.h"
#include "rmk_port.h"
#include "rmk_slots.h"
#include "rmk_predicates.h"

#define R0 RMK_R(0.0)
#define R1 RMK_R(1.0)

/* The stages of a cycle (rmk_move.h). */
#define ST_SAVE 0
#define ST_CORNERS 1
#define ST_CARRY 2
#define ST_SWEEP 3
#define ST_SPRING_START 4
#define ST_SPRINGS 5
#define ST_CHECK 6
#define ST_MOTION 7
#define ST_QUALITY 8
#define ST_BOUNDARY_MARK 9 /* active set: the boundary vertices into the next iteration */
#define ST_SWEEP_PREP 10   /* active set: which vertices changed since the last sweep */
#define ST_GRID 11         /* crossing guard: the grid rebuilt when wanted (cycle start) */
#define ST_QFIX 12         /* active set: the quality stage's short path (run_qfix) */
#if ST_QFIX >= RMK_MOVE_STAGES
#error "RMK_MOVE_STAGES must count the stages (stage_cycles)"
#endif

/* The sweep's qc of a slot it visited that is not in its sums: dead or
 * changed by the visit's own operation (QC_NONE), or changed after it was
 * counted and listed in qfix (QC_LISTED). Any q is >= 0. */
#define QC_NONE RMK_R(-1.0)
#define QC_LISTED RMK_R(-2.0)
/* low_th and low_bound before a list is full: above any q. */
#define QLOW_NONE RMK_R(2.0)

/* The mover's bits in its active-set bytes, next to rmk_smooth's ACT_*: */
#define ACT_MARK 16u  /* changed by the mover (corner, split, collapse, flip, polish) */
#define ACT_SWEEP 32u /* changed since the last sweep: its triangles are visited */
#define ACT_STALE 64u /* moved at all, or changed, since the last sweep
                         (RMK_SMOOTH_ACT_PLACED, ACT_SWEEP): its triangles' qc is stale */
#define ACT_HELD 128u /* a squeezing boundary move was held once (spring_boundary_ok) */

/* How a stage ended. */
#define RUN_DONE 0
#define RUN_CUT 1

/* The state of one call. */
typedef struct {
    rmk_mover *m;
    size_t budget;
    size_t used;
    size_t until;        /* units the call may reach before it reads the clock again
                            (budget without a deadline) */
    uint32_t t0;         /* deadline: the clock at the call's start */
    uint32_t last;       /* deadline: the clock at the last read */
    size_t last_used;    /* deadline: used at the last read */
    rmk_mover_report r;
    size_t ops;          /* splits + collapses of this call */
    size_t flips;        /* flips of this call */
    size_t polish;       /* rmk_smooth_vertex_opt calls of this call */
    bool op_short;       /* the sweep wanted an operation the call could not pay */
    bool out_of_time;    /* the last operation can_pay refused was the deadline's */
    bool op_open;        /* deadline: can_pay let an operation start since the last read */
    int rate_stage;      /* deadline: the stage whose units the stretch since the last read
                            counts (stage_cycles) */
    bool mend_kept;      /* a spring stretch of this call kept MEND_RESERVE for the mend */
} move_call;

static bool real_ok(rmk_real x)
{
    return rmk_isfinite(x);
}

static bool coord_ok(rmk_real x)
{
    return rmk_isfinite(x) && rmk_abs(x) <= RMK_MESH2_COORD_MAX;
}

/* The common case first: a value in (0, RMK_REAL_MAX] is finite and > 0
 * (NaN fails either comparison); only a bad value tells which status. */
static inline int size_status(rmk_real h)
{
    if (h > R0 && h <= RMK_REAL_MAX) {
        return RMK_OK;
    }
    if (!rmk_isfinite(h)) {
        return RMK_E_NONFINITE;
    }
    return RMK_E_HRANGE;
}

static int size_at(const rmk_mesh2 *mesh, const rmk_density_size *sz, rmk_index v, rmk_real *h)
{
    *h = sz->fn == NULL ? mesh->h[v] : sz->fn(&mesh->xy[2u * (size_t)v], sz->ctx);
    return size_status(*h);
}

/* Saturating arithmetic for the work bound. */
static size_t sat_add(size_t a, size_t b)
{
    return a > (size_t)-1 - b ? (size_t)-1 : a + b;
}

static size_t sat_mul(size_t a, size_t b)
{
    if (a != 0u && b > (size_t)-1 / a) {
        return (size_t)-1;
    }
    return a * b;
}

size_t rmk_mover_max_units(const rmk_mover_params *prm, size_t nc, size_t nv, size_t nt)
{
    size_t w;
    size_t sub;
    size_t total;
    if (prm == NULL) {
        return 0u;
    }
    /* an iteration (at most 2 nv + 7 nt units, 3 nv + nt with an active
     * set) and its boundary marks (nv) */
    w = sat_add(sat_mul(4u, nv), sat_mul(7u, nt));
    sub = sat_add(nc, sat_mul((size_t)prm->spring_iters, w));
    total = sat_mul((size_t)prm->max_substeps, sub);
    /* + 4 nv: a rebuild of the crossing guard's grid at the cycle's start */
    total = sat_add(total, sat_add(sat_mul(2u, nt), sat_mul(8u, nv)));
    return sat_add(total, sat_mul(3u * (size_t)RMK_MOVE_OP_UNITS, (size_t)prm->max_ops));
}

int rmk_mover_defaults(rmk_mover_params *prm, const rmk_sdf *sdf)
{
    if (prm == NULL) {
        return RMK_E_ARG;
    }
    prm->sdf = sdf;
    prm->grad = NULL;
    prm->size.fn = NULL;
    prm->size.ctx = NULL;
    prm->corner = NULL;
    prm->corner_ctx = NULL;
    prm->corner_radius = RMK_R(4.0);
    prm->carry = RMK_R(0.0);
    prm->max_substeps = 4u;
    prm->spring_iters = 1u;
    prm->max_step = RMK_R(0.25);
    prm->alpha = RMK_R(1.5);
    prm->beta = RMK_R(0.6);
    prm->flip_q = RMK_R(0.8);
    prm->squeeze_q = RMK_R(0.0); /* off: docs/move.md, round 11 */
    prm->mend_q = RMK_R(0.3);    /* docs/move.md, round 13 */
    prm->polish_q = RMK_R(0.65);
    prm->max_ops = 8u;
    prm->sweep_slots = 0u;
    prm->fscale = RMK_SMOOTH_FSCALE;
    prm->dt = RMK_SMOOTH_DT;
    prm->halvings = RMK_SMOOTH_HALVINGS;
    prm->project_steps = 2u;
    prm->deadline = 0u;
    prm->active_tol = RMK_R(0.05); /* docs/move.md, round 14 */
    prm->active_full = 16u;
    prm->crossing_guard = true;
    return RMK_OK;
}

/* Field by field: a struct assignment may become a memcpy call, which
 * the freestanding kernel must not make (scripts/check-freestanding.sh). */
static void params_copy(rmk_mover_params *to, const rmk_mover_params *from)
{
    to->sdf = from->sdf;
    to->grad = from->grad;
    to->size.fn = from->size.fn;
    to->size.ctx = from->size.ctx;
    to->corner = from->corner;
    to->corner_ctx = from->corner_ctx;
    to->corner_radius = from->corner_radius;
    to->carry = from->carry;
    to->max_substeps = from->max_substeps;
    to->spring_iters = from->spring_iters;
    to->max_step = from->max_step;
    to->alpha = from->alpha;
    to->beta = from->beta;
    to->flip_q = from->flip_q;
    to->squeeze_q = from->squeeze_q;
    to->mend_q = from->mend_q;
    to->polish_q = from->polish_q;
    to->max_ops = from->max_ops;
    to->sweep_slots = from->sweep_slots;
    to->fscale = from->fscale;
    to->dt = from->dt;
    to->halvings = from->halvings;
    to->project_steps = from->project_steps;
    to->deadline = from->deadline;
    to->active_tol = from->active_tol;
    to->active_full = from->active_full;
    to->crossing_guard = from->crossing_guard;
}

static void report_copy(rmk_mover_report *to, const rmk_mover_report *from)
{
    to->period = from->period;
    to->work = from->work;
    to->substeps = from->substeps;
    to->spring_iterations = from->spring_iterations;
    to->splits = from->splits;
    to->collapses = from->collapses;
    to->flips = from->flips;
    to->cycles = from->cycles;
    to->polished = from->polished;
    to->notches = from->notches;
    to->corners_lagging = from->corners_lagging;
    to->held = from->held;
    to->caught_up = from->caught_up;
    to->capacity_full = from->capacity_full;
    to->budget_out = from->budget_out;
    to->deadline_out = from->deadline_out;
    to->q_measured = from->q_measured;
    to->min_q = from->min_q;
    to->mean_q = from->mean_q;
    to->max_boundary = from->max_boundary;
    to->index = from->index;
    to->crossings_refused = from->crossings_refused;
    to->squeezes_held = from->squeezes_held;
    to->mends = from->mends;
    to->rests_passed = from->rests_passed;
    to->q_refreshed = from->q_refreshed;
}

static bool params_ok(const rmk_mover_params *p)
{
    return p->sdf != NULL && p->sdf->phi != NULL && p->max_substeps >= 1u &&
           p->max_substeps <= RMK_MOVE_MAX_SUBSTEPS && p->spring_iters >= 1u &&
           p->spring_iters <= RMK_MOVE_MAX_ITERS && real_ok(p->max_step) && p->max_step > R0 &&
           real_ok(p->corner_radius) && p->corner_radius > R0 && real_ok(p->carry) &&
           p->carry >= R0 && p->carry <= R1 && real_ok(p->alpha) &&
           real_ok(p->beta) && p->beta > R0 && p->alpha >= RMK_R(2.0) * p->beta &&
           real_ok(p->flip_q) && p->flip_q >= R0 && p->flip_q <= R1 && real_ok(p->squeeze_q) &&
           p->squeeze_q >= R0 && p->squeeze_q <= R1 && real_ok(p->mend_q) && p->mend_q >= R0 &&
           p->mend_q <= R1 && real_ok(p->polish_q) &&
           p->polish_q >= R0 && p->polish_q <= p->flip_q &&
           p->max_ops <= RMK_OPS_MAX_DEGREE * 64u && real_ok(p->fscale) && p->fscale > R1 &&
           real_ok(p->dt) && p->dt > R0 && p->dt <= R1 && real_ok(p->active_tol) &&
           p->active_tol >= R0 && p->active_full >= 1u;
}

/* ---- the crossing guard (docs/move.md "A mesh that lies over itself") ----
 * Every change of a boundary edge the mover makes is tested against the
 * boundary edges near it (rmk_bgrid) and refused when a new edge would
 * meet a boundary edge it shares no vertex with; an accepted change is
 * filed in the grid at once, so the grid always holds the boundary as it
 * is. */

/* The cosine of the angle at x between its boundary edges to p and n;
 * *sharp when the cosine is above `limit` (an angle below acos limit: the
 * boundary turns back on itself there). 0 (not sharp) for an angle of 90
 * degrees or more or a zero-length edge: no square root in the common
 * case. */
static rmk_real turn_cos(const rmk_real p[2], const rmk_real x[2], const rmk_real n[2],
                         rmk_real limit, bool *sharp)
{
    rmk_real ux = n[0] - x[0];
    rmk_real uy = n[1] - x[1];
    rmk_real wx = p[0] - x[0];
    rmk_real wy = p[1] - x[1];
    rmk_real dot = ux * wx + uy * wy;
    rmk_real uu = ux * ux + uy * uy;
    rmk_real ww = wx * wx + wy * wy;
    rmk_real cs;
    *sharp = false;
    if (dot <= R0 || uu <= R0 || ww <= R0) {
        return R0;
    }
    cs = dot / rmk_sqrt(uu * ww);
    *sharp = cs > limit;
    return cs;
}

/* Does the boundary fold at x (edges to p and n after a change; before
 * it, to p0 and n0)? A fold: a sharp angle that was not as sharp before
 * (a sharp corner the geometry has may open, not close further). */
static bool folds_at(const rmk_real p[2], const rmk_real x[2], const rmk_real n[2],
                     const rmk_real p0[2], const rmk_real x0[2], const rmk_real n0[2])
{
    bool sharp;
    bool was;
    rmk_real now = turn_cos(p, x, n, RMK_MOVE_FOLD_COS, &sharp);
    return sharp && now > turn_cos(p0, x0, n0, RMK_MOVE_FOLD_COS, &was);
}

/* Would boundary vertex v (boundary neighbours a -> v -> b) at c fold the
 * boundary at a, v or b? Two chains on top of each other do not cross
 * exactly (their coordinates differ by rounding), so the crossing test
 * alone let a lagging face fold onto a wall (docs/move.md, round 7). */
static bool move_folds(rmk_mover *m, rmk_index v, rmk_index a, rmk_index b, const rmk_real c[2])
{
    const rmk_mesh2 *mesh = m->mesh;
    const rmk_real *xy = mesh->xy;
    const rmk_real *pv = &xy[2u * (size_t)v];
    const rmk_real *pa = &xy[2u * (size_t)a];
    const rmk_real *pb = &xy[2u * (size_t)b];
    rmk_index z;
    rmk_index y;
    rmk_index other;
    if (folds_at(pa, c, pb, pa, pv, pb)) {
        return true;
    }
    if (rmk_bgrid_filed_ends(&m->grid, mesh, a, &z, &other) && z != v) {
        const rmk_real *pz = &xy[2u * (size_t)z];
        if (folds_at(pz, pa, c, pz, pa, pv)) {
            return true;
        }
    }
    if (rmk_bgrid_filed_ends(&m->grid, mesh, b, &other, &y) && y != v) {
        const rmk_real *py = &xy[2u * (size_t)y];
        if (folds_at(c, pb, py, pv, pb, py)) {
            return true;
        }
    }
    return false;
}

/* Would boundary vertex v at c keep the boundary from crossing itself?
 * When it would, the grid is updated for the move the caller then makes
 * (rmk_bgrid_move). */
static bool move_clear(rmk_mover *m, rmk_index v, const rmk_real c[2])
{
    const rmk_mesh2 *mesh = m->mesh;
    rmk_index a;
    rmk_index b;
    if (m->grid_stale || !rmk_bgrid_filed_ends(&m->grid, mesh, v, &a, &b)) {
        return false;
    }
    if (m->notch_cycles > 0u && move_folds(m, v, a, b, c)) {
        return false;
    }
    return rmk_bgrid_move(&m->grid, mesh, v, a, b, c);
}

/* Would v at c be refused by the guard? (true: refused; counted). A
 * vertex that is not on the boundary, or no guard: never. When it is
 * accepted, the grid is updated for the move the caller then makes. */
static bool move_refused(rmk_mover *m, rmk_index v, const rmk_real c[2])
{
    if (!m->prm.crossing_guard || (m->mesh->vflag[v] & RMK_VF_BOUNDARY) == 0u) {
        return false;
    }
    if (!move_clear(m, v, c)) {
        m->refused++;
        return true;
    }
    return false;
}

/* The mend (prm.mend_q): triangle slot t into the mover's list, unless it
 * is there; a note past RMK_MOVE_MEND_MAX is dropped (the sweep still
 * visits the triangle). */
static void mend_add(rmk_mover *m, rmk_index t)
{
    bool listed = false;
    unsigned i;
    for (i = 0u; i < m->nmend; i++) { /* bound: RMK_MOVE_MEND_MAX entries */
        listed = listed || m->mend[i] == t;
    }
    if (!listed && m->nmend < RMK_MOVE_MEND_MAX) {
        m->mend[m->nmend] = t;
        m->nmend++;
    }
}

/* The triangles (v, b, w) of v's fan that v at c leaves below floor_q and
 * lower than they are (c v's own place, a vertex just made: every one
 * below floor_q); with `flatter` only those whose doubled area with the
 * base b w c makes smaller (v nearer the line b w). Without a mover
 * (note NULL): is there one (the first ends the walk)? With one: each is
 * noted for the mend (mend_add); returns whether any was. */
static bool fan_worse(rmk_mover *note, const rmk_mesh2 *mesh, rmk_index v, const rmk_real c[2],
                      rmk_real floor_q, bool flatter)
{
    const rmk_real *xy = mesh->xy;
    const rmk_real *pv = &xy[2u * (size_t)v];
    rmk_index e0 = mesh->vtri[v];
    rmk_index e = e0;
    bool found = false;
    unsigned k;
    for (k = 0u; k < RMK_OPS_MAX_DEGREE; k++) { /* bound: RMK_OPS_MAX_DEGREE triangles */
        const rmk_real *pb = &xy[2u * (size_t)rmk_edge_dest(mesh, e)];
        const rmk_real *pw = &xy[2u * (size_t)mesh->tri[rmk_edge_prev(e)]];
        rmk_real qn = rmk_tri_quality_inline(c, pb, pw);
        rmk_index n = rmk_edge_turn_ccw(mesh, e);
        if (qn < floor_q && (c == pv || qn < rmk_tri_quality_inline(pv, pb, pw)) &&
            (!flatter || rmk_tri_area2(c, pb, pw) < rmk_tri_area2(pv, pb, pw))) {
            if (note == NULL) {
                return true;
            }
            mend_add(note, (rmk_index)((size_t)e / 3u));
            found = true;
        }
        if (n == RMK_NONE || n == e0) {
            return found;
        }
        e = n;
    }
    return found;
}

/* Would boundary vertex v at c squeeze a triangle (v, b, w) of its fan:
 * leave its q below squeeze_q, lower than it is, and the triangle flatter?
 * A move away from b w (the piston face pulling back) is never one. */
static bool squeezes(const rmk_mesh2 *mesh, rmk_index v, const rmk_real c[2], rmk_real floor_q)
{
    return fan_worse(NULL, mesh, v, c, floor_q, true);
}

/* The mend: notes the triangles of v's fan that v at c leaves below
 * mend_q (for a move, those it makes worse), for run_mends. */
static void mend_note(rmk_mover *m, rmk_index v, const rmk_real c[2])
{
    (void)fan_worse(m, m->mesh, v, c, m->prm.mend_q, false);
}

/* rmk_smooth's last test of a boundary move (rmk_smooth_params.boundary_ok):
 * while the mesh lags by a few periods, a move that squeezes is held once
 * (ACT_HELD; rmk_smooth then tries half of it, which passes): the tip of
 * the ellipse that runs into an interior vertex gives the springs and the
 * sweep one more try before it flattens a triangle (docs/move.md, round
 * 11). Then the crossing guard; a move it lets through, while the mesh
 * lags, is looked at by the mend (mend_note). */
static bool spring_boundary_ok(void *ctx, const rmk_mesh2 *mesh, rmk_index v, const rmk_real c[2])
{
    rmk_mover *m = (rmk_mover *)ctx;
    if (m->prm.squeeze_q > R0 && m->lag_cycles > 0u && m->span <= RMK_MOVE_SQUEEZE_SPAN) {
        uint8_t *act = m->act;
        if ((act[v] & ACT_HELD) == 0u && squeezes(mesh, v, c, m->prm.squeeze_q)) {
            act[v] = (uint8_t)(act[v] | ACT_HELD);
            m->squeezed++;
            return false;
        }
        act[v] = (uint8_t)(act[v] & (uint8_t)~ACT_HELD);
    }
    if (move_refused(m, v, c)) {
        return false;
    }
    if (m->prm.mend_q > R0 && m->lag_cycles > 0u) {
        mend_note(m, v, c);
    }
    return true;
}

/* May the boundary edge a -> b be split with the new vertex anywhere
 * within l/4 of its midpoint (l = |b - a|: where rmk_mesh2_split's
 * projection may put it)? Every such place of the new edges lies in the
 * rhombus a, m + k n, b, m - k n (n the normal of length l, k = 0.3: its
 * inscribed circle about m has radius 0.257 l > l/4), so the split is
 * clear when no boundary edge without an end at a or b meets the rhombus
 * and a's other boundary neighbour z (b's other one, y) lies outside the
 * rhombus's angle at a (at b): the edges z -> a and b -> y then meet it
 * only at a and b. Conservative. */
static bool split_lens_clear(rmk_mover *m, rmk_index a, rmk_index b)
{
    const rmk_mesh2 *mesh = m->mesh;
    const rmk_real *pa = &mesh->xy[2u * (size_t)a];
    const rmk_real *pb = &mesh->xy[2u * (size_t)b];
    rmk_real q[4][2];
    rmk_real mx = RMK_R(0.5) * (pa[0] + pb[0]);
    rmk_real my = RMK_R(0.5) * (pa[1] + pb[1]);
    rmk_real nx = RMK_R(0.3) * (pb[1] - pa[1]);
    rmk_real ny = RMK_R(0.3) * (pa[0] - pb[0]);
    rmk_index z;
    rmk_index y;
    rmk_index dummy;
    if (!rmk_bgrid_ends(mesh, a, &z, &dummy) || !rmk_bgrid_ends(mesh, b, &dummy, &y)) {
        return false;
    }
    q[0][0] = pa[0];
    q[0][1] = pa[1];
    q[1][0] = mx + nx; /* right of a -> b */
    q[1][1] = my + ny;
    q[2][0] = pb[0];
    q[2][1] = pb[1];
    q[3][0] = mx - nx;
    q[3][1] = my - ny;
    if (rmk_orient2d(pa, q[1], &mesh->xy[2u * (size_t)z]) >= 0 &&
        rmk_orient2d(pa, q[3], &mesh->xy[2u * (size_t)z]) <= 0) {
        return false;
    }
    if (rmk_orient2d(pb, q[3], &mesh->xy[2u * (size_t)y]) >= 0 &&
        rmk_orient2d(pb, q[1], &mesh->xy[2u * (size_t)y]) <= 0) {
        return false;
    }
    /* z -> a and b -> y were left out of the query (they meet the rhombus
     * at a and b only): their zones go, the new edges have none */
    rmk_bgrid_drop_zone(&m->grid, z);
    rmk_bgrid_drop_zone(&m->grid, b);
    return rmk_bgrid_quad_clear(&m->grid, mesh, q, a, b);
}

/* rmk_smooth_vertex_opt with the guard: a boundary vertex's new place is
 * tested after the move (from its old place) and undone (its old place
 * back: the mesh as before) when refused. */
static int polish_vertex(rmk_mover *m, rmk_index v, bool *moved)
{
    rmk_mesh2 *mesh = m->mesh;
    rmk_real *p = &mesh->xy[2u * (size_t)v];
    rmk_real old[2];
    rmk_real now[2];
    int st;
    old[0] = p[0];
    old[1] = p[1];
    st = rmk_smooth_vertex_opt_grad(mesh, m->prm.sdf, m->prm.grad, v, RMK_SMOOTH_OPT_ALWAYS,
                                    moved);
    if (st != RMK_OK || !*moved || !m->prm.crossing_guard ||
        (mesh->vflag[v] & RMK_VF_BOUNDARY) == 0u) {
        return st;
    }
    now[0] = p[0];
    now[1] = p[1];
    p[0] = old[0];
    p[1] = old[1];
    if (!move_clear(m, v, now)) {
        *moved = false;
        m->refused++;
        return RMK_OK;
    }
    p[0] = now[0];
    p[1] = now[1];
    return RMK_OK;
}

/* The mesh's slot counts and free-list heads: a change between two calls
 * is the caller's (the guard's grid is then stale). */
static void mesh_sig(const rmk_mesh2 *mesh, rmk_index sig[4])
{
    sig[0] = mesh->nv;
    sig[1] = mesh->nt;
    sig[2] = mesh->free_vertex;
    sig[3] = mesh->free_triangle;
}

static void smooth_params(const rmk_mover_params *p, rmk_smooth_params *sp, rmk_mover *m)
{
    (void)rmk_smooth_defaults(sp);
    sp->fscale = p->fscale;
    sp->dt = p->dt;
    sp->halvings = p->halvings;
    sp->project_steps = p->project_steps;
    /* forward differences: 1 + 3 steps phi calls per boundary vertex, not
     * 1 + 5 steps (measured on the demos: cheaper and no worse) */
    sp->project_diff = RMK_SMOOTH_DIFF_FORWARD;
    /* phi for the interior moves only next to the boundary (rmk_smooth.h) */
    sp->inside = RMK_SMOOTH_INSIDE_NEAR;
    sp->grad = p->grad;
    /* the boundary is followed as fast as the corners (max_step h per
     * iteration), so a mesh that lags behind the geometry stays one piece */
    sp->max_boundary_step = p->max_step;
    /* an interior move away from the boundary wakes the neighbours only
     * when it can move one by more than active_tol (docs/move.md, round
     * 9): the geometry's motion spreads from the boundary layer as before */
    sp->wake_by_reach = true;
    sp->size = p->size;
    sp->sdf = p->sdf;
    if (p->crossing_guard || p->squeeze_q > R0 || p->mend_q > R0) {
        sp->boundary_ok = spring_boundary_ok; /* the squeeze hold, the crossing guard, the mend */
        sp->boundary_ctx = m;
    }
}

/* The sweep's and the quality stage's sums, empty: min q, the sum and the
 * count, the sweep's lowest q and its list of what it changed after
 * counting (a sweep's start, a walk's start). */
static void sums_clear(rmk_mover *m)
{
    m->min_q = R1;
    m->sum_q = R0;
    m->nq = 0u;
    m->nlow = 0u;
    m->low_th = QLOW_NONE;
    m->low_bound = QLOW_NONE;
    m->nqfix = 0u;
    m->qfix_over = false;
}

int rmk_mover_init(rmk_mover *m, rmk_mesh2 *mesh, rmk_arena *arena, const rmk_mover_params *prm)
{
    rmk_smooth_params sp;
    size_t mark;
    size_t nc = 0u;
    size_t v;
    int st;
    if (m == NULL || mesh == NULL || arena == NULL || prm == NULL || !params_ok(prm)) {
        return RMK_E_ARG;
    }
    if (mesh->nv > mesh->max_vertices || mesh->xy == NULL || mesh->h == NULL ||
        mesh->vflag == NULL) {
        return RMK_E_INVALID;
    }
    for (v = 0u; v < (size_t)mesh->nv; v++) { /* bound: nv vertex slots */
        if (!rmk_mesh2_vertex_live(mesh, (rmk_index)v)) {
            continue;
        }
        if (prm->size.fn == NULL) {
            st = size_status(mesh->h[v]);
            if (st != RMK_OK) {
                return st;
            }
        }
        if ((mesh->vflag[v] & RMK_VF_CORNER) != 0u) {
            nc++;
        }
    }
    if (rmk_mesh2_check(mesh, NULL) != RMK_OK) {
        return RMK_E_INVALID;
    }
    smooth_params(prm, &sp, m);
    mark = rmk_arena_mark(arena);
    m->corners = (rmk_index *)rmk_arena_alloc(arena, (nc > 0u ? nc : 1u) * sizeof(rmk_index),
                                              sizeof(rmk_index));
    m->corner_at = (rmk_real *)rmk_arena_alloc(arena, 2u * (nc > 0u ? nc : 1u) * sizeof(rmk_real),
                                               sizeof(rmk_real));
    m->vel = (rmk_real *)rmk_arena_alloc(arena, 2u * (size_t)mesh->max_vertices * sizeof(rmk_real),
                                         sizeof(rmk_real));
    m->prev = (rmk_real *)rmk_arena_alloc(arena, 2u * (size_t)mesh->max_vertices * sizeof(rmk_real),
                                          sizeof(rmk_real));
    m->act = (uint8_t *)rmk_arena_alloc(arena, (size_t)mesh->max_vertices, 1u);
    m->qc = (rmk_real *)rmk_arena_alloc(arena, (size_t)mesh->max_triangles * sizeof(rmk_real),
                                        sizeof(rmk_real));
    m->qt = (uint8_t *)rmk_arena_alloc(arena, (size_t)mesh->max_triangles, 1u);
    m->on_list = (rmk_index *)rmk_arena_alloc(arena, (size_t)mesh->max_vertices * sizeof(rmk_index),
                                              sizeof(rmk_index));
    if (m->corners == NULL || m->corner_at == NULL || m->vel == NULL || m->prev == NULL || m->act == NULL ||
        m->qc == NULL || m->qt == NULL || m->on_list == NULL) {
        (void)rmk_arena_rollback(arena, mark);
        return RMK_E_NOMEM;
    }
    st = rmk_bgrid_init(&m->grid, arena, (size_t)mesh->max_vertices);
    if (st != RMK_OK) {
        (void)rmk_arena_rollback(arena, mark);
        return st;
    }
    for (v = 0u; v < 2u * (size_t)mesh->max_vertices; v++) { /* bound: 2 max_vertices */
        m->vel[v] = R0;
        m->prev[v] = v < 2u * (size_t)mesh->nv ? mesh->xy[v] : R0;
    }
    for (v = 0u; v < (size_t)mesh->max_vertices; v++) { /* bound: max_vertices */
        m->act[v] = (uint8_t)(RMK_SMOOTH_ACT_NEXT | ACT_MARK);
    }
    for (v = 0u; v < (size_t)mesh->max_triangles; v++) { /* bound: max_triangles */
        m->qt[v] = 1u;
    }
    st = rmk_smooth_begin(&m->smooth, mesh, arena, &sp);
    if (st != RMK_OK) {
        (void)rmk_arena_rollback(arena, mark);
        return st;
    }
    m->ncorners = 0u;
    for (v = 0u; v < (size_t)mesh->nv; v++) { /* bound: nv vertex slots */
        if (rmk_mesh2_vertex_live(mesh, (rmk_index)v) && (mesh->vflag[v] & RMK_VF_CORNER) != 0u) {
            m->corners[m->ncorners] = (rmk_index)v;
            m->corner_at[2u * m->ncorners] = mesh->xy[2u * v];
            m->corner_at[2u * m->ncorners + 1u] = mesh->xy[2u * v + 1u];
            m->ncorners++;
        }
    }
    m->mesh = mesh;
    m->arena = arena;
    m->arena_mark = mark;
    params_copy(&m->prm, prm);
    m->sweep_cursor = 0u;
    m->sweep_n = 0u;
    m->qc_use = false;
    m->qc_whole = false;
    m->qc_from = 0u;
    m->qc_wrap = 0u;
    m->stage = ST_GRID;
    m->cursor = 0u;
    m->sub = 0u;
    m->iter = 0u;
    m->lagging = 0u;
    m->caught_up = false;
    m->max_boundary = R0;
    sums_clear(m);
    m->smooth_started = true;
    m->unit_cycles = 0u;
    for (v = 0u; v < RMK_MOVE_STAGES; v++) { /* bound: RMK_MOVE_STAGES stages */
        m->stage_cycles[v] = 0u;
        m->stage_burst[v] = 0u;
    }
    m->op_cycles = 0u;
    m->periods = 0u;
    m->cycle_period = 0u;
    m->span = 1u;
    m->lag_cycles = 0u;
    m->notch_cycles = 0u;
    m->cycles = 0u;
    m->full = true;
    m->error = RMK_OK;
    m->grid_stale = false;
    m->gphase = 0u;
    m->gcells = 0u;
    m->refused = 0u;
    m->squeezed = 0u;
    m->nmend = 0u;
    m->mended = 0u;
    m->still_set = false;
    m->moved_all[0] = true;
    m->moved_all[1] = true;
    {
        unsigned i;
        for (i = 0u; i < 4u; i++) { /* bound: 4 coordinates */
            m->still_box[i] = R0;
            m->moved_box[0][i] = R0;
            m->moved_box[1][i] = R0;
        }
    }
    if (prm->crossing_guard) {
        rmk_bgrid_build(&m->grid, mesh);
    }
    mesh_sig(mesh, m->sig);
    return RMK_OK;
}

int rmk_mover_end(rmk_mover *m)
{
    int st;
    if (m == NULL || m->mesh == NULL || m->arena == NULL) {
        return RMK_E_ARG;
    }
    st = rmk_arena_rollback(m->arena, m->arena_mark);
    m->mesh = NULL;
    m->smooth_started = false;
    return st;
}

int rmk_mover_set_moving_box(rmk_mover *m, const rmk_real box[4])
{
    if (m == NULL || m->mesh == NULL || !m->smooth_started) {
        return RMK_E_ARG;
    }
    if (box == NULL) {
        m->still_set = false;
        return RMK_OK;
    }
    if (!real_ok(box[0]) || !real_ok(box[1]) || !real_ok(box[2]) || !real_ok(box[3]) ||
        !(box[0] <= box[2]) || !(box[1] <= box[3])) {
        return RMK_E_ARG;
    }
    m->still_box[0] = box[0];
    m->still_box[1] = box[1];
    m->still_box[2] = box[2];
    m->still_box[3] = box[3];
    m->still_set = true;
    return RMK_OK;
}

int rmk_mover_set_deadline(rmk_mover *m, uint32_t cycles)
{
    if (m == NULL || m->mesh == NULL || !m->smooth_started) {
        return RMK_E_ARG;
    }
    m->prm.deadline = cycles;
    return RMK_OK;
}

/* Deadline: reads the clock and measures what was done since the last
 * read: the cycles of an operation (c->op_open: can_pay let one start) go
 * to m->op_cycles, those of a stretch of units to m->unit_cycles (cycles
 * per unit, rounded up); each keeps its largest. Returns the cycles spent
 * in the call. */
static uint32_t deadline_read(move_call *c)
{
    rmk_mover *m = c->m;
    uint32_t now = rmk_port_cycles();
    uint32_t took = now - c->last;
    if (c->op_open) {
        if (took > m->op_cycles) {
            m->op_cycles = took;
        }
        c->op_open = false;
    } else if (c->used > c->last_used) {
        size_t units = c->used - c->last_used;
        size_t per = (size_t)took / units + ((size_t)took % units != 0u ? 1u : 0u);
        int s = c->rate_stage;
        if (per > (size_t)m->unit_cycles) {
            m->unit_cycles = (uint32_t)per; /* per <= took */
        }
        if (units >= RMK_MOVE_RATE_UNITS && per > (size_t)m->stage_cycles[s]) {
            m->stage_cycles[s] = (uint32_t)per;
        }
        if (m->stage_cycles[s] > 0u) {
            /* took <= burst + rate units from now on: the rate only grows */
            size_t rate = sat_mul((size_t)m->stage_cycles[s], units);
            if (rate < (size_t)took && (size_t)took - rate > (size_t)m->stage_burst[s]) {
                m->stage_burst[s] = (uint32_t)((size_t)took - rate);
            }
        }
    } else {
        /* nothing done since the last read */
    }
    c->last = now;
    c->last_used = c->used;
    return now - c->t0;
}

/* Deadline: the units that fit the cycles left, planned at
 * RMK_MOVE_RATE_MARGIN times the measured costs, so that their cycles end
 * strictly before the deadline: once the stage has a rate (stage_cycles),
 * n - 1 units at that rate, its burst (stage_burst) and one unit at the
 * most any unit has cost (unit_cycles, at least 1); before, every unit at
 * that most. */
static size_t deadline_fit(const move_call *c, uint32_t spent)
{
    const rmk_mover *m = c->m;
    size_t all = m->unit_cycles > 0u ? (size_t)m->unit_cycles : 1u;
    size_t own = (size_t)m->stage_cycles[c->rate_stage];
    size_t hand; /* kept in hand: the burst and the dearest unit */
    size_t left;
    size_t fit;
    if (spent >= m->prm.deadline) {
        return 0u;
    }
    left = (size_t)(m->prm.deadline - spent - 1u);
    all = sat_mul(all, RMK_MOVE_RATE_MARGIN);
    own = sat_mul(own, RMK_MOVE_RATE_MARGIN);
    hand = sat_add(sat_mul((size_t)m->stage_burst[c->rate_stage], RMK_MOVE_RATE_MARGIN), all);
    if (own > 0u && own < all && left > hand) {
        /* (n - 1) own + margin burst + all <= left */
        fit = (left - hand) / own + 1u;
    } else {
        fit = left / all;
    }
    return fit;
}

/* May the call start the next unit? Past `until`: at the budget, no; with
 * a deadline the clock decides, and the call goes on to `until` = the
 * units that fit (deadline_fit), at most RMK_MOVE_CHUNK on and never past
 * the budget. */
static bool may_start_slow(move_call *c)
{
    size_t fit;
    if (c->used >= c->budget) {
        c->r.budget_out = true;
        return false;
    }
    if (c->m->prm.deadline == 0u) {
        c->until = c->budget; /* not reached: without a deadline until is the budget */
        return true;
    }
    {
        uint32_t spent = deadline_read(c); /* counts the last stretch to its stage */
        c->rate_stage = c->m->stage;      /* the next is planned at this stage's cost */
        fit = deadline_fit(c, spent);
    }
    if (fit == 0u) {
        c->r.deadline_out = true;
        return false;
    }
    if (fit > RMK_MOVE_CHUNK) {
        fit = RMK_MOVE_CHUNK;
    }
    c->until = fit < c->budget - c->used ? c->used + fit : c->budget;
    return true;
}

/* The common case inline: within the stretch the call may go on to. */
static inline bool may_start(move_call *c)
{
    if (c->used < c->until) {
        return true;
    }
    return may_start_slow(c);
}

/* Can the call pay an operation of n units now? The budget, and with a
 * deadline the clock: the cycles left must exceed the most an operation
 * has taken (m->op_cycles; before the first, n units at the planned
 * rate). The operation is then timed alone: the stretch ends after its
 * units, and the next read measures it (deadline_read). */
static bool can_pay(move_call *c, size_t n)
{
    uint32_t spent;
    if (c->used + n > c->budget) {
        c->out_of_time = false;
        return false;
    }
    if (c->m->prm.deadline == 0u) {
        return true;
    }
    spent = deadline_read(c);
    if (c->m->op_cycles > 0u ? spent >= c->m->prm.deadline ||
                                   c->m->prm.deadline - spent <= c->m->op_cycles
                             : deadline_fit(c, spent) < n) {
        c->out_of_time = true;
        return false;
    }
    c->op_open = true;
    c->until = c->used + n; /* the next unit reads the clock first */
    return true;
}

static int run_mends(move_call *c, bool whole);

/* Units a spring stretch under a work budget leaves for the mend's visits
 * of the triangles it notes (while the mesh lags, mend on), when the rest
 * of the budget is more than twice this. Under a deadline the stretches
 * are shorter (RMK_MOVE_CHUNK) and the clock pays the visits. */
#define MEND_RESERVE ((size_t)RMK_MOVE_MEND_MAX * RMK_MOVE_OP_UNITS)

/* Goes on with the current spring iteration until it is complete or the
 * budget / deadline cuts it; after each stretch the mend's visits
 * (run_mends; between iterations with the density control). */
static int run_springs(move_call *c, int *how)
{
    rmk_mover *m = c->m;
    size_t k;
    /* bound: each pass spends at least one unit or completes the iteration,
     * and one iteration is at most 2 nv + 7 nt units (3 nv + nt with an
     * active set); the count cap is their sum plus one for the pass that
     * only changes phase. */
    for (k = 0u; k <= 5u * (size_t)m->mesh->nv + 8u * (size_t)m->mesh->nt + 1u; k++) {
        size_t before = m->smooth.report.units;
        size_t room;
        int st;
        int mst;
        if (!may_start(c)) {
            *how = RUN_CUT;
            return RMK_OK;
        }
        /* the stretch may_start allows: the rest of the budget, or with a
         * deadline what fits the cycles left (may_start_slow) */
        room = c->until - c->used;
        if (m->prm.mend_q > R0 && m->lag_cycles > 0u) {
            /* kept once the rest is more than twice the reserve; a later
             * stretch of the call gets only what lies beyond it (with too
             * little for a reserve ever, the stretch takes it all) */
            c->mend_kept = c->mend_kept || room > 2u * MEND_RESERVE;
            if (c->mend_kept) {
                if (room <= MEND_RESERVE) {
                    *how = RUN_CUT;
                    return RMK_OK;
                }
                room -= MEND_RESERVE;
            }
        }
        /* no report copy a stretch: the iteration's report is read at
         * its end, or at an error, from m->smooth.report */
        st = rmk_smooth_step(&m->smooth, room, NULL);
        c->used += m->smooth.report.units - before;
        /* the visits of what this stretch noted (none after an error) */
        mst = m->nmend > 0u && (st == RMK_OK || st == RMK_E_BUDGET) ? run_mends(c, st == RMK_OK)
                                                                    : RMK_OK;
        if (mst != RMK_OK) {
            return mst;
        }
        if (st == RMK_OK) {
            c->r.spring_iterations++;
            c->r.held = m->smooth.report.held;
            c->r.max_boundary = m->smooth.report.max_boundary;
            m->max_boundary = m->smooth.report.max_boundary;
            *how = RUN_DONE;
            return RMK_OK;
        }
        if (st != RMK_E_BUDGET) {
            c->r.index = m->smooth.report.index;
            return st;
        }
    }
    return RMK_E_INVALID; /* not reached: the iteration ends within its units */
}

/* Did the sweep visit slot t? It visited the slots from qc_from on, up
 * to sweep_cursor or, when it wrapped, up to qc_wrap and then from 0 up
 * to sweep_cursor (it visits at most the nt slots there were at its
 * start, so it wraps at most once and ends before qc_from). The same for
 * the sweep under way, with the wrap as it stands. */
static inline bool sweep_visited(size_t from, size_t wrap, size_t cursor, size_t t)
{
    if (wrap == 0u) {
        return t >= from && t < cursor;
    }
    return (t >= from && t < wrap) || t < cursor;
}

/* A counted q below low_th (slot t) into the ascending list low_q: the
 * largest entry leaves a full list. Returns the new low_th: the largest
 * entry of a full list, which low_bound then follows (every q not taken
 * from now on is at least that), else QLOW_NONE. */
static rmk_real low_add(rmk_mover *m, rmk_real q, size_t t)
{
    unsigned n = m->nlow < RMK_MOVE_QLOW ? m->nlow : RMK_MOVE_QLOW - 1u;
    /* bound: RMK_MOVE_QLOW entries moved up */
    while (n > 0u && m->low_q[n - 1u] > q) {
        m->low_q[n] = m->low_q[n - 1u];
        m->low_t[n] = m->low_t[n - 1u];
        n--;
    }
    m->low_q[n] = q;
    m->low_t[n] = (rmk_index)t;
    if (m->nlow < RMK_MOVE_QLOW) {
        m->nlow++;
    }
    if (m->nlow < RMK_MOVE_QLOW) {
        m->low_th = QLOW_NONE;
    } else {
        m->low_th = m->low_q[RMK_MOVE_QLOW - 1u];
        m->low_bound = rmk_min(m->low_bound, m->low_th);
    }
    return m->low_th;
}

/* Counted slot t leaves the sums: out of low_q too, if it is there (the
 * list is no longer full: the next counted q enter it; low_bound still
 * bounds the others). */
static void low_remove(rmk_mover *m, size_t t)
{
    unsigned i;
    unsigned n = m->nlow;
    for (i = 0u; i < n && (size_t)m->low_t[i] != t; i++) { /* bound: RMK_MOVE_QLOW entries */
    }
    if (i == n) {
        return;
    }
    for (; i + 1u < n; i++) { /* bound: RMK_MOVE_QLOW entries moved down */
        m->low_q[i] = m->low_q[i + 1u];
        m->low_t[i] = m->low_t[i + 1u];
    }
    m->nlow = n - 1u;
    m->low_th = QLOW_NONE;
}

/* The sweep changes triangle slot t (an operation made, changed or
 * removed the triangle there; outside the sweep, or without an active
 * set, nothing is done). A slot it has not visited yet needs
 * nothing: its corners carry ACT_MARK, so the visit measures it. One it
 * visited and counted (qc >= 0) leaves the sums again, and is listed for
 * the quality stage's short path (run_qfix) with any other visited one
 * (QC_NONE: dead at the visit, or the visit's own operation changed it);
 * one listed already stays as it is. Past RMK_MOVE_QFIX_MAX entries the
 * quality stage walks every slot (qfix_over). The subtraction leaves
 * sum_q a few ulps from the slot-order sum; a counted slot leaves low_q
 * too (low_remove), so the lowest q of those left is known (qfix_ok). */
static void qfix_slot(rmk_mover *m, size_t t)
{
    rmk_real q;
    /* (before its first visit, cursor 0, the sweep has visited nothing) */
    if (m->prm.active_tol <= R0 || m->stage != ST_SWEEP || m->cursor == 0u ||
        !sweep_visited(m->qc_from, m->qc_wrap, m->sweep_cursor, t)) {
        return;
    }
    q = m->qc[t];
    if (q == QC_LISTED) {
        return;
    }
    if (q >= R0) {
        m->sum_q -= q;
        m->nq--;
        if (m->nlow > 0u && !(q > m->low_q[m->nlow - 1u])) {
            low_remove(m, t); /* (a q above the list's largest is not in it) */
        }
    }
    if (m->nqfix < RMK_MOVE_QFIX_MAX) {
        m->qfix[m->nqfix] = (rmk_index)t;
        m->nqfix++;
        m->qc[t] = QC_LISTED;
    } else {
        m->qfix_over = true;
        m->qc[t] = QC_NONE;
    }
}

/* With an active set: v and its neighbours changed (the mover moved v or
 * changed its fan): into the next spring iteration and the next sweep,
 * and the triangles of v's fan into the quality stage's count (qt) and,
 * during the sweep, out of its sums (qfix_slot); one fan walk,
 * rmk_slots_mark_star_fan, which lists the fan's slots. Every triangle an
 * operation makes or changes is in the fan of the vertex it marks (the
 * new vertex of a split and its flips, the kept one of a collapse, the
 * moved one of a polish, both of a flip's new triangles at its diagonal's
 * ends, the vertex a notch fill takes in). */
static void mark_star(rmk_mover *m, rmk_index v)
{
    rmk_index fan[RMK_OPS_MAX_DEGREE];
    uint8_t *qt = m->qt;
    bool sweep = m->stage == ST_SWEEP;
    size_t n;
    size_t i;
    if (m->prm.active_tol <= R0) {
        return;
    }
    n = rmk_slots_mark_star_fan(m->mesh, v, m->act, RMK_SMOOTH_ACT_NEXT | ACT_MARK, fan);
    for (i = 0u; i < n; i++) { /* bound: RMK_OPS_MAX_DEGREE triangles */
        qt[fan[i]] = 1u;
        if (sweep) {
            qfix_slot(m, (size_t)fan[i]);
        }
    }
}

/* The periods a cycle spans, clamped to 1 .. RMK_MOVE_SPAN_MAX. */
#define SPAN_OF(k) ((k) < 1u ? 1u : (k) > RMK_MOVE_SPAN_MAX ? RMK_MOVE_SPAN_MAX : (unsigned)(k))

/* What max_step is multiplied by for the corners and the boundary in
 * this sub-step: the cycle's span in its first sub-step (the geometry
 * moved span periods' worth since the cycle before), else 1. */
static rmk_real step_span(const rmk_mover *m)
{
    return m->sub == 0u ? (rmk_real)m->span : R1;
}

/* One corner towards its place, by at most max_step h. Sets *lagging when
 * it is not there after the move. */
static int move_corner(move_call *c, size_t k_corner, bool *lagging)
{
    rmk_mover *m = c->m;
    rmk_mesh2 *mesh = m->mesh;
    rmk_index v = m->corners[k_corner];
    rmk_real *p = &mesh->xy[2u * (size_t)v];
    rmk_real *at = &m->corner_at[2u * k_corner];
    rmk_real h;
    rmk_real out[2];
    rmk_real dx;
    rmk_real dy;
    rmk_real dist;
    rmk_real lim;
    bool found = false;
    bool full = true;
    unsigned k;
    int st = size_at(mesh, &m->prm.size, v, &h);
    *lagging = false;
    if (st != RMK_OK) {
        c->r.index = (size_t)v;
        return st;
    }
    /* searched from where the place was last found, not from the vertex:
     * a corner that lags by more than the radius keeps its own place */
    st = m->prm.corner(at, m->prm.corner_radius * h, out, &found, m->prm.corner_ctx);
    if (st != RMK_OK) {
        return st;
    }
    if (!found) {
        return RMK_OK;
    }
    if (!coord_ok(out[0]) || !coord_ok(out[1])) {
        c->r.index = (size_t)v;
        return RMK_E_NONFINITE;
    }
    at[0] = out[0];
    at[1] = out[1];
    dx = out[0] - p[0];
    dy = out[1] - p[1];
    if (dx == R0 && dy == R0) {
        return RMK_OK;
    }
    dist = rmk_sqrt(dx * dx + dy * dy);
    lim = m->prm.max_step * h * step_span(m);
    if (dist > lim) {
        dx *= lim / dist;
        dy *= lim / dist;
        full = false;
    }
    for (k = 0u; k <= m->prm.halvings; k++) { /* bound: halvings + 1 tries */
        rmk_real q[2];
        q[0] = (full && k == 0u) ? out[0] : p[0] + dx;
        q[1] = (full && k == 0u) ? out[1] : p[1] + dy;
        if (rmk_slots_move_ok(mesh, v, q) && !move_refused(m, v, q)) {
            p[0] = q[0];
            p[1] = q[1];
            *lagging = !(full && k == 0u);
            mark_star(m, v);
            return RMK_OK;
        }
        dx *= RMK_R(0.5);
        dy *= RMK_R(0.5);
    }
    *lagging = true;
    return RMK_OK;
}

static int run_corners(move_call *c, int *how)
{
    rmk_mover *m = c->m;
    if (m->prm.corner == NULL) {
        *how = RUN_DONE;
        return RMK_OK;
    }
    /* bound: the corners listed at init, from the cursor on */
    while (m->cursor < m->ncorners) {
        bool lagging;
        int st;
        if (!may_start(c)) {
            *how = RUN_CUT;
            return RMK_OK;
        }
        c->used++;
        st = move_corner(c, m->cursor, &lagging);
        if (st != RMK_OK) {
            return st;
        }
        m->cursor++;
        if (lagging) {
            m->lagging++;
        }
    }
    *how = RUN_DONE;
    return RMK_OK;
}

/* After a split at v (or a collapse into v): the Delaunay flips of the edges opposite v (the
 * usual clean-up after an insertion), then v to a better place. bound:
 * at most RMK_MOVE_LEGALIZE flips, each followed by a new walk of v's fan
 * (at most RMK_OPS_MAX_DEGREE triangles). */
static int legalize(move_call *c, rmk_index v)
{
    rmk_mesh2 *mesh = c->m->mesh;
    unsigned flips = 0u;
    unsigned k;
    bool moved = false;
    /* bound: RMK_MOVE_LEGALIZE * RMK_OPS_MAX_DEGREE fan walks */
    for (k = 0u; k < RMK_MOVE_LEGALIZE * RMK_OPS_MAX_DEGREE && flips < RMK_MOVE_LEGALIZE; k++) {
        rmk_index e0 = mesh->vtri[v];
        rmk_index e = e0;
        bool flipped = false;
        unsigned j;
        for (j = 0u; j < RMK_OPS_MAX_DEGREE; j++) { /* bound: RMK_OPS_MAX_DEGREE triangles */
            rmk_index link = rmk_edge_next(e);
            if (mesh->adj[link] != RMK_NONE) {
                int st = rmk_mesh2_flip_if(mesh, link, RMK_FLIP_DELAUNAY, R0, &flipped, NULL);
                if (st != RMK_OK) {
                    return st;
                }
                if (flipped) {
                    flips++;
                    c->r.flips++;
                    break;
                }
            }
            e = rmk_edge_turn_ccw(mesh, e);
            if (e == RMK_NONE || e == e0) {
                break;
            }
        }
        if (!flipped) {
            break;
        }
    }
    return polish_vertex(c->m, v, &moved);
}

/* Would u's fan, with u at w's place, keep its quality? The triangles of
 * u's fan without w (those with w go) get w for u; true when their lowest
 * q is at least RMK_MOVE_COLLAPSE_Q, or at least the lowest q of u's fan
 * now (a collapse may not make the worst triangle there worse: measured,
 * `rmk move rotating_ellipse` in float had one collapse leave q 0.25). */
static bool collapse_keeps_quality(const rmk_mesh2 *m, rmk_index u, rmk_index w)
{
    const rmk_real *pu = &m->xy[2u * (size_t)u];
    const rmk_real *pw = &m->xy[2u * (size_t)w];
    rmk_index f = m->vtri[u];
    rmk_real before = R1;
    rmk_real after = R1;
    unsigned k;
    for (k = 0u; k < RMK_OPS_MAX_DEGREE; k++) { /* bound: RMK_OPS_MAX_DEGREE steps, fan of u */
        rmk_index a = rmk_edge_dest(m, f);
        rmk_index b = m->tri[rmk_edge_prev(f)];
        const rmk_real *pa = &m->xy[2u * (size_t)a];
        const rmk_real *pb = &m->xy[2u * (size_t)b];
        before = rmk_min(before, rmk_tri_quality(pu, pa, pb));
        if (a != w && b != w) {
            after = rmk_min(after, rmk_tri_quality(pw, pa, pb));
        }
        f = m->adj[rmk_edge_prev(f)];
        if (f == RMK_NONE || f == m->vtri[u]) {
            break;
        }
    }
    return after >= RMK_MOVE_COLLAPSE_Q || after >= before;
}

/* Collapses the short edge of e if one of its ends may go (u into w)
 * without making a long edge or a poor triangle. *done says whether it
 * did. */
/* May boundary vertex u go into w (the boundary edge between them
 * collapsed)? Its other boundary neighbour *x gets the edge w - x, which
 * must meet no boundary edge it shares no vertex with (u's edges go). */
static bool collapse_clear(rmk_mover *m, rmk_index u, rmk_index w, rmk_index *x)
{
    const rmk_mesh2 *mesh = m->mesh;
    rmk_index a;
    rmk_index b;
    if (m->grid_stale || !rmk_bgrid_ends(mesh, u, &a, &b)) {
        return false;
    }
    *x = a == w ? b : a;
    return rmk_bgrid_path_clear(&m->grid, mesh, &mesh->xy[2u * (size_t)w],
                                &mesh->xy[2u * (size_t)*x], NULL, w, *x, RMK_NONE, u);
}

static int try_collapse(move_call *c, rmk_index e, bool *done)
{
    rmk_mesh2 *mesh = c->m->mesh;
    bool guard = c->m->prm.crossing_guard;
    rmk_index x;
    rmk_index gone[2];
    unsigned side;
    *done = false;
    for (side = 0u; side < 2u; side++) { /* bound: the two ends */
        rmk_collapse_dir dir = side == 0u ? RMK_COLLAPSE_ORG : RMK_COLLAPSE_DEST;
        rmk_index u = side == 0u ? rmk_edge_org(mesh, e) : rmk_edge_dest(mesh, e);
        rmk_index w = side == 0u ? rmk_edge_dest(mesh, e) : rmk_edge_org(mesh, e);
        bool too_long;
        int st;
        /* The tests that only read first, then the collapse with the
         * operator's own checks: one plan of both fans per collapse (as
         * rmk_density's visit_collapse). A boundary vertex under the guard
         * is checked by the operator before the guard's query, as before:
         * a query shrinks the zones it meets, and the refusals count only
         * directions the operator allows. */
        st = rmk_density_collapse_makes_long(mesh, &c->m->prm.size, c->m->prm.alpha, e, u, w,
                                             &too_long);
        if (st != RMK_OK) {
            return st;
        }
        if (too_long || !collapse_keeps_quality(mesh, u, w)) {
            continue;
        }
        x = RMK_NONE;
        if (guard && (mesh->vflag[u] & RMK_VF_BOUNDARY) != 0u) {
            st = rmk_mesh2_collapse_check(mesh, e, dir, NULL, NULL);
            if (st == RMK_E_REFUSED) {
                continue;
            }
            if (st != RMK_OK) {
                return st;
            }
            if (!collapse_clear(c->m, u, w, &x)) {
                c->m->refused++;
                continue;
            }
        }
        gone[0] = rmk_edge_tri(e);
        gone[1] = mesh->adj[e] == RMK_NONE ? RMK_NONE : rmk_edge_tri(mesh->adj[e]);
        st = rmk_mesh2_collapse(mesh, e, dir, NULL, NULL);
        if (st == RMK_OK) {
            /* the two triangles of e are gone: in no fan mark_star walks */
            qfix_slot(c->m, (size_t)gone[0]);
            if (gone[1] != RMK_NONE) {
                qfix_slot(c->m, (size_t)gone[1]);
            }
            *done = true;
            c->r.collapses++;
            if (guard) {
                rmk_bgrid_unfile(&c->m->grid, u);
                rmk_bgrid_refile(&c->m->grid, mesh, w);
                rmk_bgrid_refile(&c->m->grid, mesh, x);
            }
            st = legalize(c, w);
            mark_star(c->m, w);
            return st;
        }
        if (st != RMK_E_REFUSED) {
            return st;
        }
    }
    return RMK_OK;
}

/* Splits the long edge of e (size h at its midpoint). */
static int try_split(move_call *c, rmk_index e, rmk_real h, bool *done)
{
    rmk_mover *m = c->m;
    rmk_index v = RMK_NONE;
    /* A boundary edge whose ends are on phi = 0 is split at the midpoint
     * projected onto phi = 0 (the split refuses what would not stay
     * counter-clockwise). While the ends lag behind the geometry the
     * projection could land far from the mesh and fold a fan (found by
     * `rmk move` with a small budget): then the midpoint itself, and the
     * springs take the new vertex onto phi = 0 with their guard. */
    const rmk_sdf *sdf = NULL;
    bool boundary = m->mesh->adj[e] == RMK_NONE;
    rmk_index a = m->mesh->tri[e];
    rmk_index b = rmk_edge_dest(m->mesh, e);
    int st;
    *done = false;
    if (boundary) {
        rmk_real lag = RMK_MOVE_SPLIT_LAG * h;
        rmk_real fa = m->prm.sdf->phi(&m->mesh->xy[2u * (size_t)a], m->prm.sdf->ctx);
        rmk_real fb = m->prm.sdf->phi(&m->mesh->xy[2u * (size_t)b], m->prm.sdf->ctx);
        if (!real_ok(fa) || !real_ok(fb)) {
            return RMK_E_NONFINITE;
        }
        if (rmk_abs(fa) <= lag && rmk_abs(fb) <= lag) {
            sdf = m->prm.sdf;
        }
    }
    if (boundary && m->prm.crossing_guard) {
        /* the crossing guard: a projected split where the rhombus about
         * the edge is clear, else one at the midpoint where its two
         * halves are, else none */
        if (sdf != NULL && (m->grid_stale || !split_lens_clear(m, a, b))) {
            sdf = NULL;
        }
        if (sdf == NULL) {
            const rmk_real *pa = &m->mesh->xy[2u * (size_t)a];
            const rmk_real *pb = &m->mesh->xy[2u * (size_t)b];
            rmk_real mid[2];
            mid[0] = RMK_R(0.5) * (pa[0] + pb[0]);
            mid[1] = RMK_R(0.5) * (pa[1] + pb[1]);
            if (m->grid_stale ||
                !rmk_bgrid_path_clear(&m->grid, m->mesh, pa, mid, pb, a, RMK_NONE, b, RMK_NONE)) {
                m->refused++;
                return RMK_OK;
            }
        }
    }
    st = rmk_mesh2_split(m->mesh, e, sdf, &v, NULL);
    if (st == RMK_OK) {
        if (boundary && m->prm.crossing_guard) {
            rmk_bgrid_refile(&m->grid, m->mesh, a);
            rmk_bgrid_refile(&m->grid, m->mesh, v);
        }
        if (m->prm.size.fn != NULL) {
            m->mesh->h[v] = h;
        }
        m->vel[2u * (size_t)v] = R0;
        m->vel[2u * (size_t)v + 1u] = R0;
        m->prev[2u * (size_t)v] = m->mesh->xy[2u * (size_t)v];
        m->prev[2u * (size_t)v + 1u] = m->mesh->xy[2u * (size_t)v + 1u];
        c->r.splits++;
        *done = true;
        m->act[v] = (uint8_t)(RMK_SMOOTH_ACT_NEXT | ACT_MARK);
        st = legalize(c, v);
        mark_star(m, v);
        if (sdf != NULL && m->prm.mend_q > R0 && m->lag_cycles > 0u) {
            /* a projected split of a lagging boundary: its point may land
             * next to the vertex across the edge */
            mend_note(m, v, &m->mesh->xy[2u * (size_t)v]);
        }
        return st;
    }
    if (st == RMK_E_CAPACITY) {
        c->r.capacity_full = true;
        return RMK_OK;
    }
    if (st == RMK_E_REFUSED || st == RMK_E_NONFINITE || st == RMK_E_RANGE) {
        return RMK_OK;
    }
    return st;
}

/* What the density control wants of an edge of length^2 l2 whose size is
 * h: a split (longer than alpha h), a collapse (shorter than beta h), or
 * for a boundary edge longer than 2 beta h the chord test (chord_too_far:
 * a split when it says so, else nothing). The one rule of sweep_density
 * and density_quiet. */
#define WANT_NONE 0
#define WANT_SPLIT 1
#define WANT_COLLAPSE 2
#define WANT_CHORD 3

static inline int edge_want(const rmk_mover *m, rmk_real l2, rmk_real h, bool boundary)
{
    rmk_real s = m->prm.alpha * h;
    if (l2 > s * s) {
        return WANT_SPLIT;
    }
    if (boundary) {
        s = RMK_R(2.0) * m->prm.beta * h;
        if (l2 > s * s) {
            return WANT_CHORD;
        }
    }
    s = m->prm.beta * h;
    return l2 < s * s ? WANT_COLLAPSE : WANT_NONE;
}

/* Is the boundary edge (a, b), of length^2 l2 above (2 beta h)^2
 * (edge_want), a poor chord of the boundary: its midpoint farther than
 * RMK_MOVE_CHORD l from phi = 0 (where the boundary bends more than the
 * size field resolves, e.g. an ellipse's tip)? Long enough, its halves
 * stay above 2 beta h / 2. One phi call. */
static bool chord_too_far(const move_call *c, rmk_index a, rmk_index b, rmk_real l2)
{
    const rmk_mover *m = c->m;
    const rmk_mesh2 *mesh = m->mesh;
    rmk_real p[2];
    rmk_real f;
    p[0] = RMK_R(0.5) * (mesh->xy[2u * (size_t)a] + mesh->xy[2u * (size_t)b]);
    p[1] = RMK_R(0.5) * (mesh->xy[2u * (size_t)a + 1u] + mesh->xy[2u * (size_t)b + 1u]);
    f = m->prm.sdf->phi(p, m->prm.sdf->ctx);
    return f * f > RMK_MOVE_CHORD * RMK_MOVE_CHORD * l2; /* false for NaN */
}

/* Is there a notch at t, the origin of boundary half-edge e = (t -> n)
 * (its boundary neighbours p -> t -> n): the boundary turns back outwards
 * by less than acos RMK_MOVE_NOTCH_COS, (t, p, n) is counter-clockwise
 * and its centroid inside the domain? Such a notch is a slit of the
 * domain that the mesh does not cover: a lagging face whose vertices
 * the springs projected onto a wall ahead of its corner folds the
 * boundary into one (docs/move.md, round 7). Then the notch is filled
 * (rmk_mesh2_fill_notch: t goes inside, p -> n is the new boundary edge;
 * the crossing guard tests p -> n first), and the short edge p -> n is
 * the density control's to collapse: so the slit is zipped shut from its
 * tip. Only with the guard (its grid names p and tests the edge).
 * Cheap when there is no notch: a dot product (turn_cos). */
static int try_fill(move_call *c, rmk_index e, bool *done)
{
    rmk_mover *m = c->m;
    rmk_mesh2 *mesh = m->mesh;
    rmk_index t = mesh->tri[e];
    rmk_index n = rmk_edge_dest(mesh, e);
    rmk_index p;
    rmk_index nn;
    const rmk_real *pt;
    const rmk_real *pp;
    const rmk_real *pn;
    bool sharp;
    rmk_real mid[2];
    rmk_real f;
    rmk_index tt = RMK_NONE;
    int st;
    *done = false;
    if (!m->prm.crossing_guard || m->grid_stale ||
        (mesh->vflag[t] & (RMK_VF_CORNER | RMK_VF_FIXED)) != 0u ||
        !rmk_bgrid_filed_ends(&m->grid, mesh, t, &p, &nn) || nn != n) {
        return RMK_OK;
    }
    pt = &mesh->xy[2u * (size_t)t];
    pp = &mesh->xy[2u * (size_t)p];
    pn = &mesh->xy[2u * (size_t)n];
    (void)turn_cos(pp, pt, pn, RMK_MOVE_NOTCH_COS, &sharp);
    if (!sharp) {
        return RMK_OK; /* no sharp turn at t */
    }
    if (rmk_orient2d(pt, pp, pn) <= 0) {
        return RMK_OK; /* a sharp spike of the mesh, not a notch of the outside */
    }
    if (!can_pay(c, RMK_MOVE_OP_UNITS)) {
        c->op_short = true; /* t waits for the next call (run_sweep) */
        return RMK_OK; /* (before the phi call: a fill the budget cannot pay needs none) */
    }
    mid[0] = (pt[0] + pp[0] + pn[0]) / RMK_R(3.0);
    mid[1] = (pt[1] + pp[1] + pn[1]) / RMK_R(3.0);
    f = m->prm.sdf->phi(mid, m->prm.sdf->ctx);
    if (!real_ok(f)) {
        return RMK_E_NONFINITE;
    }
    if (!(f < R0)) {
        return RMK_OK; /* the notch is outside the domain: the geometry's own */
    }
    c->used += RMK_MOVE_OP_UNITS;
    c->ops++;
    if (!rmk_bgrid_path_clear(&m->grid, mesh, pp, pn, NULL, p, n, RMK_NONE, t)) {
        m->refused++;
        return RMK_OK;
    }
    st = rmk_mesh2_fill_notch(mesh, e, &tt, NULL);
    if (st == RMK_E_REFUSED || st == RMK_E_CAPACITY) {
        if (st == RMK_E_CAPACITY) {
            c->r.capacity_full = true;
        }
        return RMK_OK;
    }
    if (st != RMK_OK) {
        return st;
    }
    rmk_bgrid_refile(&m->grid, mesh, t);
    rmk_bgrid_refile(&m->grid, mesh, p);
    c->r.notches++;
    *done = true;
    mark_star(m, t);
    return RMK_OK;
}

/* The notch test (try_fill) at the origin of each boundary edge of t;
 * *changed when one was filled. Only while the mesh lags far (the caller
 * tests notch_cycles): a separate function, so that the sweep's common path
 * stays as it was. bound: 3 edges. */
static int sweep_notches(move_call *c, rmk_index t, bool *changed)
{
    const rmk_index *adj = &c->m->mesh->adj[3u * (size_t)t];
    unsigned i;
    *changed = false;
    for (i = 0u; i < 3u && c->ops < c->m->prm.max_ops; i++) { /* bound: 3 edges */
        if (adj[i] == RMK_NONE) {
            int st = try_fill(c, (rmk_index)(3u * (size_t)t + i), changed);
            if (st != RMK_OK || *changed) {
                return st;
            }
        }
    }
    return RMK_OK;
}

/* Density control on the edges of triangle t, whose edge i (corner i to
 * corner i + 1) has length^2 l2[i]: at most one operation. *changed says
 * whether t changed (then its other edges wait). */
static int sweep_density(move_call *c, rmk_index t, const rmk_real l2s[3], bool *changed)
{
    rmk_mover *m = c->m;
    rmk_mesh2 *mesh = m->mesh;
    /* the arrays and parameters read once (an operation that changes the
     * mesh ends the loop; a refused one leaves it as it was) */
    const rmk_index *adj = &mesh->adj[3u * (size_t)t];
    const rmk_index *corner = &mesh->tri[3u * (size_t)t];
    const rmk_real *hv = mesh->h;
    bool vsize = m->prm.size.fn == NULL;
    unsigned i;
    *changed = false;
    for (i = 0u; i < 3u; i++) { /* bound: 3 edges */
        rmk_index e = (rmk_index)(3u * (size_t)t + i);
        rmk_index tw = adj[i];
        rmk_index a;
        rmk_index b;
        rmk_real h;
        rmk_real l2 = l2s[i];
        int want;
        int st;
        if (tw != RMK_NONE && tw < e) {
            continue; /* the twin's triangle names this edge */
        }
        a = corner[i];
        b = corner[i == 2u ? 0u : i + 1u];
        if (vsize) {
            /* rmk_density_size_mid's vertex-size formula, inline: the sweep
             * visits every edge of the mesh each cycle */
            h = RMK_R(0.5) * (hv[a] + hv[b]);
            st = size_status(h);
        } else {
            st = rmk_density_size_mid(mesh, &m->prm.size, a, b, &h);
        }
        if (st != RMK_OK) {
            c->r.index = (size_t)e;
            return st;
        }
        want = edge_want(m, l2, h, tw == RMK_NONE);
        if (want == WANT_CHORD) {
            want = chord_too_far(c, a, b, l2) ? WANT_SPLIT : WANT_NONE;
        }
        if (want == WANT_NONE) {
            continue;
        }
        if (want == WANT_SPLIT) {
            if (!can_pay(c, RMK_MOVE_OP_UNITS)) {
                c->op_short = true;
                return RMK_OK;
            }
            c->used += RMK_MOVE_OP_UNITS;
            c->ops++;
            st = try_split(c, e, h, changed);
        } else {
            if (!can_pay(c, RMK_MOVE_OP_UNITS)) {
                c->op_short = true;
                return RMK_OK;
            }
            c->used += RMK_MOVE_OP_UNITS;
            c->ops++;
            st = try_collapse(c, e, changed);
        }
        if (st != RMK_OK || *changed || c->ops >= m->prm.max_ops) {
            return st;
        }
    }
    return RMK_OK;
}

/* A poor triangle t (quality q): a Delaunay flip of one of its edges (at
 * most one), and if t is still there and poor, its corners to better
 * places. Sets m->sweep_changed when it changes the mesh. q0: t's q.
 * Sets bit i of *moved_corners when corner i of t (after the flip) moved. */
static int sweep_flip(move_call *c, rmk_index t, rmk_real q0, unsigned *moved_corners)
{
    rmk_mover *m = c->m;
    rmk_mesh2 *mesh = m->mesh;
    rmk_index *corner = &mesh->tri[3u * (size_t)t];
    rmk_real q = q0;
    unsigned i;
    if (q >= m->prm.flip_q) {
        return RMK_OK;
    }
    for (i = 0u; i < 3u && c->flips < m->prm.max_ops; i++) { /* bound: 3 edges */
        rmk_index e = (rmk_index)(3u * (size_t)t + i);
        bool flipped = false;
        int st;
        if (mesh->adj[e] == RMK_NONE) {
            continue;
        }
        if (!can_pay(c, RMK_MOVE_OP_UNITS)) {
            return RMK_OK;
        }
        st = rmk_mesh2_flip_if(mesh, e, RMK_FLIP_DELAUNAY, R0, &flipped, NULL);
        if (st != RMK_OK) {
            return st;
        }
        if (flipped) {
            c->used += RMK_MOVE_OP_UNITS;
            c->flips++;
            c->r.flips++;
            m->sweep_changed = true;
            /* t now holds one of the two new triangles */
            q = rmk_mesh2_triangle_quality(mesh, t);
            mark_star(m, corner[0]);
            mark_star(m, corner[1]);
            mark_star(m, corner[2]);
            break;
        }
    }
    if (q >= m->prm.polish_q) {
        return RMK_OK;
    }
    /* No flip made it good: move its corners to better places (quality-
     * guarded, rmk_smooth_vertex_opt). */
    for (i = 0u; i < 3u && c->polish < m->prm.max_ops; i++) { /* bound: 3 corners */
        bool moved = false;
        int st;
        if (!can_pay(c, RMK_MOVE_OP_UNITS)) {
            return RMK_OK;
        }
        c->used += RMK_MOVE_OP_UNITS;
        c->polish++;
        st = polish_vertex(m, corner[i], &moved);
        if (st != RMK_OK) {
            return st;
        }
        if (moved) {
            c->r.polished++;
            m->sweep_changed = true;
            mark_star(m, corner[i]);
            *moved_corners |= 1u << i;
        }
    }
    return RMK_OK;
}

/* l2[i] = the length^2 of edge i (corner i to corner i + 1) of triangle
 * slot t, with the differences and sums rmk_tri_quality and dist2 form
 * (the same bits). */
static inline void sweep_lengths(const rmk_mesh2 *mesh, rmk_index t, rmk_real l2[3])
{
    const rmk_index *c = &mesh->tri[3u * (size_t)t];
    const rmk_real *p0 = &mesh->xy[2u * (size_t)c[0]];
    const rmk_real *p1 = &mesh->xy[2u * (size_t)c[1]];
    const rmk_real *p2 = &mesh->xy[2u * (size_t)c[2]];
    rmk_real dx = p1[0] - p0[0];
    rmk_real dy = p1[1] - p0[1];
    l2[0] = dx * dx + dy * dy;
    dx = p2[0] - p1[0];
    dy = p2[1] - p1[1];
    l2[1] = dx * dx + dy * dy;
    dx = p0[0] - p2[0];
    dy = p0[1] - p2[1];
    l2[2] = dx * dx + dy * dy;
}

/* rmk_tri_quality's q from the lengths^2 of sweep_lengths (the same
 * bits). */
static inline rmk_real lengths_q(const rmk_real l2[3])
{
    return rmk_tri_quality_sides_inline(rmk_sqrt(l2[1]), rmk_sqrt(l2[2]), rmk_sqrt(l2[0]));
}

/* The q of triangle slot t none of whose corners changed by more than
 * active_tol since the last sweep (their bytes or'ed: a): the one that
 * sweep measured (qc) when none moved at all and the sweep may take it
 * (cached), else measured and kept in qc. */
static inline rmk_real clean_q(rmk_mover *m, size_t t, unsigned a, bool cached)
{
    rmk_real l2[3];
    rmk_real q;
    if (cached && (a & (ACT_STALE | ACT_MARK)) == 0u) {
        return m->qc[t];
    }
    sweep_lengths(m->mesh, (rmk_index)t, l2);
    q = lengths_q(l2);
    m->qc[t] = q;
    return q;
}

/* A visit of t taken back (sweep_wait): its qc as it was before the visit,
 * unless an operation of the visit listed t (qfix_slot). */
static inline void qc_back(rmk_mover *m, rmk_index t, rmk_real qc_old)
{
    if (m->qc[t] == QC_NONE) {
        m->qc[t] = qc_old;
    }
}

/* Triangle t, just visited, wants an operation the call cannot pay: the
 * visit is taken back (t is the sweep's next slot again, its unit given
 * back) and the call ends, so the next call starts at t with its whole
 * budget. The caller does this only when the call did not begin at t (a
 * call that began there goes on without the operation), so t waits at
 * most once per visit. At rest every cycle's work before the sweep is the
 * same, so the calls end at the same places cycle after cycle: passed
 * over, such a triangle was passed over for good. */
static void sweep_wait(move_call *c, rmk_index t, int *how)
{
    c->m->sweep_cursor = (size_t)t;
    c->m->cursor--;
    c->used--;
    if (c->out_of_time) {
        c->r.deadline_out = true; /* the deadline could not pay it */
    } else {
        c->r.budget_out = true;
    }
    *how = RUN_CUT;
}

/* Would sweep_density find nothing to do on triangle t (corners tc,
 * neighbours ta, edge lengths^2 l2; vertex sizes)? Its rule (edge_want)
 * on each edge it names, with the same size: WANT_NONE on all (a chord
 * test, with its phi call, and a bad size are left to sweep_density). */
static bool density_quiet(const rmk_mover *m, size_t t, const rmk_index *tc, const rmk_index *ta,
                          const rmk_real l2[3])
{
    const rmk_real *hv = m->mesh->h;
    unsigned i;
    for (i = 0u; i < 3u; i++) { /* bound: 3 edges */
        size_t e = 3u * t + i;
        rmk_index tw = ta[i];
        rmk_real h;
        if (tw != RMK_NONE && (size_t)tw < e) {
            continue; /* the twin's triangle names this edge */
        }
        h = RMK_R(0.5) * (hv[tc[i]] + hv[tc[i == 2u ? 0u : i + 1u]]);
        if (size_status(h) != RMK_OK || edge_want(m, l2[i], h, tw == RMK_NONE) != WANT_NONE) {
            return false;
        }
    }
    return true;
}

/* The end of the run of slots from t on, before end, that holds no slot
 * of the cycle's slice (slot mod full == slice): that slot, or end. */
static inline size_t slice_stop(size_t t, size_t end, size_t full, size_t slice)
{
    size_t gap = (slice + full - t % full) % full;
    return end - t > gap ? t + gap : end;
}

/* Has the triangle whose neighbours are ta an edge on the boundary? */
static inline bool has_boundary_edge(const rmk_index *ta)
{
    return ta[0] == RMK_NONE || ta[1] == RMK_NONE || ta[2] == RMK_NONE;
}

/* The clean slots from t on, before stop, of a quiet run (below): dead
 * ones passed, the q of each triangle no corner of which changed counted
 * into *lo, *sum, *nq as run_sweep's clean visit counts it (clean_q).
 * Returns the first slot not taken: stop, or one that wants the full
 * visit (a corner changed), or with `notch` one with a boundary edge (its
 * notch test is run_sweep's). */
static RMK_INLINE_ALWAYS size_t quiet_clean(rmk_mover *m, bool notch, size_t t, size_t stop,
                                            rmk_real *th, rmk_real *sum, size_t *nq)
{
    const rmk_index *tri = m->mesh->tri;
    const rmk_index *adj = m->mesh->adj;
    const uint8_t *act = m->act;
    rmk_real *qc = m->qc;
    /* without the cache every q is measured, as if a corner had moved */
    unsigned stale = m->qc_use ? 0u : ACT_STALE;
    for (; t < stop; t++) { /* bound: stop - t slots */
        const rmk_index *tc = &tri[3u * t];
        unsigned a;
        rmk_real q;
        if (tc[0] == RMK_NONE) {
            qc[t] = QC_NONE; /* visited, not counted (qfix_slot) */
            continue;
        }
        a = (unsigned)act[tc[0]] | act[tc[1]] | act[tc[2]] | stale;
        if ((a & (ACT_SWEEP | ACT_STALE | ACT_MARK)) == 0u && !notch) {
            q = qc[t]; /* clean_q's cached case: one test for the common slot */
        } else {
            if ((a & ACT_SWEEP) != 0u) {
                break; /* changed: the full visit */
            }
            if (notch && has_boundary_edge(&adj[3u * t])) {
                break;
            }
            q = clean_q(m, t, a, true);
        }
        if (q < *th) {
            *th = low_add(m, q, t);
        }
        *sum += q;
        (*nq)++;
    }
    return t;
}

/* A run of the sweep's slots from sweep_cursor on at which run_sweep
 * would do nothing but count the triangle's q: dead slots, triangles no
 * corner of which changed since the last sweep (run_sweep's clean ones),
 * and the others (changed, or of the cycle's slice, or all in a whole
 * cycle) when the density tests find nothing (density_quiet, or the
 * call's operations are spent) and q >= flip_q. At most `most` slots and
 * none past the last slot. A triangle no corner of which moved at all (no
 * ACT_STALE, no ACT_MARK) takes the q the last sweep measured (qc), the
 * others are measured (and qc kept up); the q are summed with the same
 * operations in the same order as run_sweep's, and the cursors, the units
 * and the sums go on: the same bits as run_sweep's own visits, in a loop
 * of locals. Returns the slots taken (0: sweep_cursor needs run_sweep's
 * visit). Only with vertex sizes; while the mesh lags far (notch_cycles)
 * a triangle with a boundary edge is left to run_sweep (its notch test:
 * sweep_notches does nothing on the others); with qc_use false every q is
 * measured. */
static size_t sweep_quiet_run(move_call *c, size_t most)
{
    rmk_mover *m = c->m;
    const rmk_mesh2 *mesh = m->mesh;
    const rmk_index *tri = mesh->tri;
    const rmk_index *adj = mesh->adj;
    rmk_real *qc = m->qc;
    bool whole = m->full;
    bool ops = c->ops < m->prm.max_ops;
    rmk_real flip_q = m->prm.flip_q;
    size_t full = (size_t)m->prm.active_full;
    size_t slice = m->slice;
    size_t t0 = m->sweep_cursor;
    size_t end = (size_t)mesh->nt - t0 < most ? (size_t)mesh->nt : t0 + most;
    bool notch = m->notch_cycles > 0u; /* a boundary edge then wants its notch test */
    rmk_real th = m->low_th;
    rmk_real sum = m->sum_q;
    size_t nq = m->nq;
    size_t t = t0;
    /* bound: a pass takes at least one slot (t grows) and t < end <= t0 +
     * most, so at most `most` passes */
    while (t < end) {
        const rmk_index *tc;
        if (!whole) {
            /* the clean slots up to the next one of the cycle's slice (t
             * mod full == slice), in a tight loop: as run_sweep's clean
             * visits, the same q in the same order */
            size_t stop = slice_stop(t, end, full, slice);
            /* two copies, so the loop without the boundary test keeps its
             * locals in registers */
            t = notch ? quiet_clean(m, true, t, stop, &th, &sum, &nq)
                      : quiet_clean(m, false, t, stop, &th, &sum, &nq);
            if (t == end) {
                break;
            }
        }
        /* slot t: of the slice, changed, any in a whole cycle, or (while
         * the mesh lags far) with a boundary edge: run_sweep's full visit, when
         * it would find nothing; a boundary triangle then is run_sweep's */
        tc = &tri[3u * t];
        if (tc[0] != RMK_NONE) {
            rmk_real l2[3];
            rmk_real q;
            if (notch && has_boundary_edge(&adj[3u * t])) {
                break;
            }
            sweep_lengths(mesh, (rmk_index)t, l2);
            if (ops && !density_quiet(m, t, tc, &adj[3u * t], l2)) {
                break;
            }
            q = lengths_q(l2);
            if (q < flip_q) {
                break;
            }
            qc[t] = q;
            if (q < th) {
                th = low_add(m, q, t);
            }
            sum += q;
            nq++;
        } else {
            qc[t] = QC_NONE; /* visited, not counted (qfix_slot) */
        }
        t++;
    }
    m->sum_q = sum;
    m->nq = nq;
    m->sweep_cursor = t;
    m->cursor += t - t0;
    c->used += t - t0;
    return t - t0;
}

/* The mend (prm.mend_q): the noted triangles (mend_note) visited as the
 * sweep visits a poor one: with `whole` (no spring iteration under way)
 * the density control of its edges first, then the flip and the polish
 * (sweep_flip). Each visit is RMK_MOVE_OP_UNITS units and one of the
 * call's max_ops vertex moves (c->polish), so rmk_mover_max_units holds;
 * when those are spent the notes are dropped (the sweep still visits the
 * triangles). A visit the call cannot pay waits in the list for the next
 * call. A vertex the polish moved moves no more in the spring iteration
 * under way (ON cleared: its force is of its old place); mark_star puts
 * it into the next one. */
static int run_mends(move_call *c, bool whole)
{
    rmk_mover *m = c->m;
    rmk_mesh2 *mesh = m->mesh;
    unsigned k;
    /* bound: a pass removes an entry; a visit may note up to
     * RMK_MOVE_MEND_MAX new ones (a split's fan), and at most max_ops
     * visits are paid, so (max_ops + 1) RMK_MOVE_MEND_MAX passes */
    for (k = 0u; k < (m->prm.max_ops + 1u) * RMK_MOVE_MEND_MAX && m->nmend > 0u; k++) {
        rmk_index t = m->mend[m->nmend - 1u];
        rmk_real l2[3];
        bool changed = false;
        int st = RMK_OK;
        if (c->polish >= m->prm.max_ops) {
            m->nmend = 0u;
            return RMK_OK;
        }
        if (!can_pay(c, RMK_MOVE_OP_UNITS)) {
            return RMK_OK;
        }
        m->nmend--;
        if ((size_t)t >= (size_t)mesh->nt || !rmk_mesh2_triangle_live(mesh, t)) {
            continue;
        }
        c->used += RMK_MOVE_OP_UNITS;
        c->polish++;
        m->mended++;
        sweep_lengths(mesh, t, l2);
        if (whole && c->ops < m->prm.max_ops) {
            st = sweep_density(c, t, l2, &changed);
            if (changed) {
                m->sweep_changed = true; /* as sweep_flip's: no sums of a sweep under way hold */
            }
        }
        if (st == RMK_OK && !changed && rmk_mesh2_triangle_live(mesh, t)) {
            unsigned moved = 0u;
            unsigned i;
            st = sweep_flip(c, t, lengths_q(l2), &moved);
            for (i = 0u; i < 3u; i++) { /* bound: 3 corners; a polished one stops */
                if ((moved & (1u << i)) != 0u) {
                    rmk_index v = mesh->tri[3u * (size_t)t + i];
                    m->act[v] = (uint8_t)(m->act[v] & (uint8_t)~RMK_SMOOTH_ACT_ON);
                }
            }
        }
        if (st != RMK_OK) {
            return st;
        }
    }
    m->nmend = 0u; /* not reached with entries left: the bound above */
    return RMK_OK;
}

/* The rolling sweep: the nt slots there were at its start, from the
 * rolling cursor on (m->cursor counts the slots visited). It also sums
 * the quality of each triangle it leaves unchanged: when the sweep saw
 * every slot and changed nothing (m->sweep_changed false), those sums are
 * the quality stage's, and the cycle skips that stage. */
static int run_sweep(move_call *c, int *how)
{
    rmk_mover *m = c->m;
    rmk_mesh2 *mesh = m->mesh;
    rmk_real l2[3];
    bool fast = m->prm.size.fn == NULL;
    /* bound: sweep_n slots (nt at the start of the sweep); a pass takes at
     * least one */
    while (m->cursor < m->sweep_n) {
        rmk_index t;
        bool began_here;
        bool changed = false;
        rmk_real qc_old;
        int st;
        if (!may_start(c)) {
            *how = RUN_CUT;
            return RMK_OK;
        }
        if (m->sweep_cursor >= (size_t)mesh->nt) {
            if (m->cursor > 0u) {
                m->qc_wrap = (size_t)mesh->nt; /* the slots visited so far end here */
            }
            m->sweep_cursor = 0u;
        }
        if (m->cursor == 0u) {
            m->qc_from = m->sweep_cursor;
            m->qc_wrap = 0u;
        }
        if (fast && c->until > c->used) {
            /* the slots with nothing to do but their cached q, in a run
             * of locals (most slots of a period's sweep) */
            size_t most = m->sweep_n - m->cursor;
            if (c->until - c->used < most) {
                most = c->until - c->used;
            }
            if (sweep_quiet_run(c, most) > 0u) {
                continue;
            }
        }
        t = (rmk_index)m->sweep_cursor;
        began_here = c->used == 0u; /* this call began at t */
        m->sweep_cursor++;
        m->cursor++;
        c->used++;
        if (!rmk_mesh2_triangle_live(mesh, t)) {
            m->qc[t] = QC_NONE; /* visited, not counted (qfix_slot) */
            continue;
        }
        if (!m->full && (size_t)t % (size_t)m->prm.active_full != m->slice) {
            const rmk_index *tc = &mesh->tri[3u * (size_t)t];
            unsigned a = (unsigned)m->act[tc[0]] | m->act[tc[1]] | m->act[tc[2]];
            if ((a & ACT_SWEEP) == 0u) {
                /* nothing of t changed since the last sweep looked at it:
                 * only its quality is counted (and while the mesh lags
                 * far, the notch test of its boundary edges). When no corner
                 * moved at all that is the q the last sweep measured
                 * (qc; every change of a place or of a triangle marks the
                 * vertices, ACT_STALE and ACT_MARK): the same bits. */
                rmk_real q0 = clean_q(m, (size_t)t, a, m->qc_use);
                if (m->notch_cycles > 0u) {
                    st = sweep_notches(c, t, &changed);
                    if (st != RMK_OK) {
                        return st;
                    }
                    if (changed) {
                        m->sweep_changed = true;
                    }
                }
                if (q0 < m->low_th) {
                    (void)low_add(m, q0, (size_t)t);
                }
                m->sum_q += q0;
                m->nq++;
                continue;
            }
        }
        sweep_lengths(mesh, t, l2);
        /* not counted while the visit's own operations run: one that
         * changes t lists it (qfix_slot) without taking anything out */
        qc_old = m->qc[t];
        m->qc[t] = QC_NONE;
        if (c->ops < m->prm.max_ops) {
            c->op_short = false;
            st = m->notch_cycles > 0u ? sweep_notches(c, t, &changed) : RMK_OK;
            if (st == RMK_OK && !changed && c->ops < m->prm.max_ops) {
                st = sweep_density(c, t, l2, &changed);
            }
            if (st == RMK_OK && c->op_short && !began_here) {
                /* t wants a fill, a split or a collapse that this call
                 * cannot pay */
                qc_back(m, t, qc_old);
                sweep_wait(c, t, how);
                return RMK_OK;
            }
            if (st == RMK_OK && m->nmend > 0u) {
                st = run_mends(c, true); /* what a split of t noted */
            }
            if (st != RMK_OK) {
                return st;
            }
            if (changed) {
                m->sweep_changed = true;
            }
        }
        if (!changed && rmk_mesh2_triangle_live(mesh, t)) {
            /* rmk_tri_quality's sides, from the lengths at hand */
            rmk_real q = lengths_q(l2);
            unsigned moved = 0u;
            if (q < m->prm.flip_q && c->flips < m->prm.max_ops &&
                !can_pay(c, RMK_MOVE_OP_UNITS) && !began_here) {
                /* a poor triangle whose flip or polish the call cannot
                 * pay */
                qc_back(m, t, qc_old);
                sweep_wait(c, t, how);
                return RMK_OK;
            }
            if (m->qc[t] != QC_LISTED) {
                /* (listed: a mend of the visit changed t; its q is
                 * measured at the end) */
                if (q < m->low_th) {
                    (void)low_add(m, q, (size_t)t);
                }
                m->sum_q += q;
                m->nq++;
                m->qc[t] = q;
            }
            st = sweep_flip(c, t, q, &moved);
            if (st != RMK_OK) {
                return st;
            }
        }
    }
    *how = RUN_DONE;
    return RMK_OK;
}

static void report_clear(rmk_mover_report *r)
{
    r->period = 0u;
    r->work = 0u;
    r->substeps = 0u;
    r->spring_iterations = 0u;
    r->splits = 0u;
    r->collapses = 0u;
    r->flips = 0u;
    r->cycles = 0u;
    r->polished = 0u;
    r->notches = 0u;
    r->corners_lagging = 0u;
    r->held = 0u;
    r->caught_up = false;
    r->capacity_full = false;
    r->budget_out = false;
    r->deadline_out = false;
    r->q_measured = false;
    r->min_q = R0;
    r->mean_q = R0;
    r->max_boundary = R0;
    r->index = 0u;
    r->crossings_refused = 0u;
    r->squeezes_held = 0u;
    r->mends = 0u;
    r->rests_passed = 0u;
    r->q_refreshed = 0u;
}

/* The positions at the start of the cycle (for the motion of the
 * boundary): one unit per vertex slot. */
/* The next run of slots of a stage that visits n slots from m->cursor on
 * and can be cut between any two: true with [*from, *to) = the run (its
 * units spent, the cursor past it): all the budget allows without a
 * deadline, one slot with one (may_start reads the clock before each);
 * false at the end (*how = RUN_DONE) or when the budget or the deadline
 * cuts the call (*how = RUN_CUT; the next call goes on at the cursor).
 * The same slots, units and cuts as one slot at a time. */
static inline bool next_slots(move_call *c, size_t n, size_t *from, size_t *to, int *how)
{
    rmk_mover *m = c->m;
    size_t k = m->cursor;
    size_t span;
    if (k >= n) {
        *how = RUN_DONE;
        return false;
    }
    if (!may_start(c)) {
        *how = RUN_CUT;
        return false;
    }
    span = n - k;
    if (span > c->until - c->used) {
        span = c->until - c->used; /* at least 1: may_start saw used < until */
    }
    c->used += span;
    m->cursor = k + span;
    *from = k;
    *to = k + span;
    return true;
}

static void run_save(move_call *c, int *how)
{
    rmk_mover *m = c->m;
    const rmk_mesh2 *mesh = m->mesh;
    if (m->prm.carry == R0) {
        *how = RUN_DONE; /* the positions are for the carry's motion only */
        return;
    }
    size_t v;
    size_t end;
    /* bound: nv vertex slots from the cursor, at least one per pass */
    while (next_slots(c, (size_t)mesh->nv, &v, &end, how)) {
        for (; v < end; v++) { /* bound: the run's end - v slots */
            m->prev[2u * v] = mesh->xy[2u * v];
            m->prev[2u * v + 1u] = mesh->xy[2u * v + 1u];
        }
    }
}

/* The unit-free tangent (b - a) of boundary vertex v from its two boundary
 * neighbours a and b; false when v has no second boundary neighbour
 * within RMK_OPS_MAX_DEGREE triangles. bound: one walk of v's fan. */
static bool boundary_tangent(const rmk_mesh2 *mesh, rmk_index v, rmk_index *a_out,
                             rmk_index *b_out, rmk_real t[2])
{
    rmk_index e = mesh->vtri[v]; /* the boundary half-edge v -> b */
    rmk_index b = rmk_edge_dest(mesh, e);
    unsigned k;
    for (k = 0u; k < RMK_OPS_MAX_DEGREE; k++) { /* bound: RMK_OPS_MAX_DEGREE triangles */
        rmk_index next = rmk_edge_turn_ccw(mesh, e);
        if (next == RMK_NONE) {
            rmk_index a = mesh->tri[rmk_edge_prev(e)]; /* the boundary half-edge a -> v */
            t[0] = mesh->xy[2u * (size_t)b] - mesh->xy[2u * (size_t)a];
            t[1] = mesh->xy[2u * (size_t)b + 1u] - mesh->xy[2u * (size_t)a + 1u];
            *a_out = a;
            *b_out = b;
            return t[0] * t[0] + t[1] * t[1] > R0;
        }
        e = next;
    }
    return false;
}

/* The motion of boundary vertex v over the cycle, as the next cycle's
 * carry sees it: a corner's whole motion; for the others the part across
 * the boundary (the tangent from the two boundary neighbours) plus the
 * slide run_carry gave it along the boundary, not the slide of the
 * springs: that is not the geometry's doing, and carried into the mesh it
 * would feed back into the springs. bound: one walk of v's fan. */
static void boundary_motion(rmk_mover *m, rmk_index v)
{
    const rmk_mesh2 *mesh = m->mesh;
    rmk_real *vel = &m->vel[2u * (size_t)v];
    rmk_real ux = mesh->xy[2u * (size_t)v] - m->prev[2u * (size_t)v];
    rmk_real uy = mesh->xy[2u * (size_t)v + 1u] - m->prev[2u * (size_t)v + 1u];
    rmk_index a;
    rmk_index b;
    rmk_real t[2];
    if ((mesh->vflag[v] & RMK_VF_CORNER) == 0u && boundary_tangent(mesh, v, &a, &b, t)) {
        rmk_real t2 = t[0] * t[0] + t[1] * t[1];
        rmk_real along = (ux * t[0] + uy * t[1]) / t2;
        rmk_real carried = (vel[0] * t[0] + vel[1] * t[1]) / t2;
        ux += (carried - along) * t[0];
        uy += (carried - along) * t[1];
    }
    vel[0] = ux;
    vel[1] = uy;
}

/* The motion of the cycle for the boundary vertices (what the geometry
 * and the springs did to them); one unit per vertex slot. Interior
 * motions come from run_carry. */
static void run_motion(move_call *c, int *how)
{
    rmk_mover *m = c->m;
    const rmk_mesh2 *mesh = m->mesh;
    if (m->prm.carry == R0) {
        *how = RUN_DONE; /* the motion is for the carry only */
        return;
    }
    size_t v;
    size_t end;
    /* bound: nv vertex slots from the cursor, at least one per pass */
    while (next_slots(c, (size_t)mesh->nv, &v, &end, how)) {
        for (; v < end; v++) { /* bound: the run's end - v slots */
            if ((mesh->vflag[v] & (RMK_VF_DELETED | RMK_VF_BOUNDARY)) == RMK_VF_BOUNDARY) {
                boundary_motion(m, (rmk_index)v);
            }
        }
    }
}

/* Moves v by (dx, dy) if the guard accepts it, else by the half, a
 * quarter, ... (halvings + 1 tries, bound: halvings + 1), else not. */
static void guarded_move(rmk_mover *m, rmk_index v, rmk_real dx0, rmk_real dy0)
{
    rmk_mesh2 *mesh = m->mesh;
    rmk_real *p = &mesh->xy[2u * (size_t)v];
    rmk_real dx = dx0;
    rmk_real dy = dy0;
    unsigned k;
    for (k = 0u; k <= m->prm.halvings; k++) { /* bound: halvings + 1 tries */
        rmk_real q[2];
        q[0] = p[0] + dx;
        q[1] = p[1] + dy;
        if (coord_ok(q[0]) && coord_ok(q[1]) && rmk_slots_move_ok(mesh, v, q) &&
            !move_refused(m, v, q)) {
            p[0] = q[0];
            p[1] = q[1];
            m->act[v] = (uint8_t)(m->act[v] | RMK_SMOOTH_ACT_PLACED); /* its q cache is stale */
            return;
        }
        dx *= RMK_R(0.5);
        dy *= RMK_R(0.5);
    }
}

/* One interior vertex's carry: carry times the mean motion of its
 * neighbours, stored as its motion (vel); the first spring iteration of
 * the cycle adds it to the vertex's candidate (rmk_smooth_set_drift), so
 * the carry and the springs share one guard. */
static void carry_vertex(rmk_mover *m, rmk_index v)
{
    rmk_mesh2 *mesh = m->mesh;
    rmk_index e0 = mesh->vtri[v];
    rmk_index e = e0;
    rmk_real sx = R0;
    rmk_real sy = R0;
    rmk_real dx;
    rmk_real dy;
    unsigned n = 0u;
    unsigned k;
    for (k = 0u; k < RMK_OPS_MAX_DEGREE; k++) { /* bound: RMK_OPS_MAX_DEGREE triangles */
        rmk_index w = rmk_edge_dest(mesh, e);
        sx += m->vel[2u * (size_t)w];
        sy += m->vel[2u * (size_t)w + 1u];
        n++;
        e = rmk_edge_turn_ccw(mesh, e);
        if (e == RMK_NONE || e == e0) {
            break;
        }
    }
    dx = m->prm.carry * sx / (rmk_real)n;
    dy = m->prm.carry * sy / (rmk_real)n;
    /* the next spring iteration adds it to v's candidate (drift): one guard */
    m->vel[2u * (size_t)v] = dx;
    m->vel[2u * (size_t)v + 1u] = dy;
}

/* A boundary vertex slides along the boundary by carry times the mean
 * slide of its two boundary neighbours in the last cycle (a corner's
 * whole motion counts): the wall ahead of a moving corner gives way
 * before the corner reaches it. The slide is the new motion stored for v
 * (run_motion adds the part across the boundary); the springs take v
 * back onto phi = 0. */
static void carry_boundary_vertex(rmk_mover *m, rmk_index v)
{
    const rmk_mesh2 *mesh = m->mesh;
    rmk_index a;
    rmk_index b;
    rmk_real t[2];
    rmk_real t2;
    rmk_real s;
    rmk_real dx;
    rmk_real dy;
    if (!boundary_tangent(mesh, v, &a, &b, t)) {
        return;
    }
    t2 = t[0] * t[0] + t[1] * t[1];
    s = (m->vel[2u * (size_t)a] * t[0] + m->vel[2u * (size_t)a + 1u] * t[1] +
         m->vel[2u * (size_t)b] * t[0] + m->vel[2u * (size_t)b + 1u] * t[1]) /
        (RMK_R(2.0) * t2);
    dx = m->prm.carry * s * t[0];
    dy = m->prm.carry * s * t[1];
    m->vel[2u * (size_t)v] = dx;
    m->vel[2u * (size_t)v + 1u] = dy;
    if (dx == R0 && dy == R0) {
        return;
    }
    guarded_move(m, v, dx, dy);
}

/* The motion of the boundary carried into the mesh: Gauss-Seidel in slot
 * order, so it spreads at least one ring per cycle, towards the harmonic
 * extension of the boundary's motion. One unit per vertex slot. */
static void run_carry(move_call *c, int *how)
{
    rmk_mover *m = c->m;
    const rmk_mesh2 *mesh = m->mesh;
    if (m->prm.carry == R0) {
        *how = RUN_DONE;
        return;
    }
    size_t v;
    size_t end;
    /* bound: nv vertex slots from the cursor, at least one per pass */
    while (next_slots(c, (size_t)mesh->nv, &v, &end, how)) {
        for (; v < end; v++) { /* bound: the run's end - v slots */
            if ((mesh->vflag[v] & (RMK_VF_DELETED | RMK_VF_BOUNDARY | RMK_VF_FIXED | RMK_VF_CORNER)) ==
                0u) {
                carry_vertex(m, (rmk_index)v);
            } else if ((mesh->vflag[v] & (RMK_VF_DELETED | RMK_VF_BOUNDARY | RMK_VF_FIXED |
                                          RMK_VF_CORNER)) == RMK_VF_BOUNDARY) {
                carry_boundary_vertex(m, (rmk_index)v);
            } else {
                /* fixed, corner or deleted: no carry */
            }
        }
    }
}

/* Active set: a boundary vertex (not a corner or fixed: those the springs
 * leave) that is off the moved phi = 0 by more than active_tol h goes into
 * the next spring iteration, since the geometry moves where it likes; one
 * on it rests like an interior vertex (it joins when it or a neighbour
 * moved, or in its slice). Most of a boundary does not move in a period
 * (a box around a turning ellipse, the walls of a channel), and its
 * vertices were the largest part of the set (docs/move.md, round 8). A
 * phi that is not finite, or a size that is not, lets the vertex join:
 * the springs report it. One unit per vertex slot (a boundary vertex's:
 * one phi call, one size call with a size function). */
static bool boundary_rests(const rmk_mover *m, size_t v)
{
    const rmk_mesh2 *mesh = m->mesh;
    rmk_real h;
    rmk_real f;
    rmk_real tol;
    if (size_at(mesh, &m->prm.size, (rmk_index)v, &h) != RMK_OK) {
        return false;
    }
    f = m->prm.sdf->phi(&mesh->xy[2u * v], m->prm.sdf->ctx);
    tol = m->prm.active_tol * h;
    return f <= tol && f >= -tol;
}

/* The union of the moving box (or "anywhere") into the boxes of the
 * calls since the boundary marks' pass began: every call, at its start. */
static void moved_add(rmk_mover *m, bool anywhere)
{
    unsigned i;
    if (anywhere || !m->still_set) {
        m->moved_all[0] = true;
        return;
    }
    if (m->moved_all[0]) {
        return;
    }
    for (i = 0u; i < 2u; i++) { /* bound: 2 axes */
        m->moved_box[0][i] = rmk_min(m->moved_box[0][i], m->still_box[i]);
        m->moved_box[0][2u + i] = rmk_max(m->moved_box[0][2u + i], m->still_box[2u + i]);
    }
}

/* At the start of a pass of the boundary marks: the calls since the last
 * pass began become "the pass before", and this call's box starts the
 * new one. */
static void moved_turn(rmk_mover *m)
{
    unsigned i;
    m->moved_all[1] = m->moved_all[0];
    for (i = 0u; i < 4u; i++) { /* bound: 4 coordinates */
        m->moved_box[1][i] = m->moved_box[0][i];
        m->moved_box[0][i] = m->still_box[i];
    }
    m->moved_all[0] = !m->still_set;
}

/* May the boundary marks pass boundary vertex v (act byte a) without its
 * rest test, when both moved_box are boxes (no moved_all)? It rested at
 * its last test (it was not in the last iteration's set, which every
 * vertex whose test failed joins), nothing moved or changed it since (no
 * mark of the mover's, not placed by the carry) and it lies outside every
 * box the caller gave since the pass before this one began, which is
 * before that test: there the boundary did not move
 * (rmk_mover_set_moving_box), so the test would find it at rest again. */
static bool rests_outside(const rmk_mover *m, size_t v, unsigned a)
{
    const rmk_real *p = &m->mesh->xy[2u * v];
    unsigned k;
    if ((a & (RMK_SMOOTH_ACT_ON | RMK_SMOOTH_ACT_PLACED | ACT_MARK)) != 0u) {
        return false;
    }
    for (k = 0u; k < 2u; k++) { /* bound: 2 boxes */
        const rmk_real *b = m->moved_box[k];
        if (p[0] >= b[0] && p[0] <= b[2] && p[1] >= b[1] && p[1] <= b[3]) {
            return false;
        }
    }
    return true;
}

static void run_boundary_mark(move_call *c, int *how)
{
    rmk_mover *m = c->m;
    const rmk_mesh2 *mesh = m->mesh;
    size_t v;
    size_t end;
    /* bound: nv vertex slots from the cursor, at least one per pass */
    while (next_slots(c, (size_t)mesh->nv, &v, &end, how)) {
        /* the loads out of the loop (a byte store may alias them) */
        const uint8_t *vflag = mesh->vflag;
        uint8_t *act = m->act;
        size_t full = (size_t)m->prm.active_full;
        size_t slice = m->slice;
        bool boxes = !m->moved_all[0] && !m->moved_all[1]; /* rests_outside may pass some */
        /* bound: a pass takes at least one slot of the run */
        while (v < end) {
            /* the slots up to the next one of the slice (v mod full ==
             * slice), then that one */
            size_t stop = slice_stop(v, end, full, slice);
            for (; v < stop; v++) { /* bound: stop - v slots */
                if ((vflag[v] & (RMK_VF_BOUNDARY | RMK_VF_DELETED | RMK_VF_CORNER |
                                 RMK_VF_FIXED)) == RMK_VF_BOUNDARY &&
                    (act[v] & RMK_SMOOTH_ACT_NEXT) == 0u) {
                    if (boxes && rests_outside(m, v, act[v])) {
                        c->r.rests_passed++;
                    } else if (!boundary_rests(m, v)) {
                        act[v] = (uint8_t)(act[v] | RMK_SMOOTH_ACT_NEXT);
                    } else {
                        /* at rest: tested */
                    }
                }
            }
            if (v < end) {
                act[v] = (uint8_t)(act[v] | RMK_SMOOTH_ACT_NEXT); /* the slice's */
                v++;
            }
        }
    }
}

/* Active set, before the sweep: ACT_SWEEP = the vertex moved by more than
 * active_tol h in a spring iteration (RMK_SMOOTH_ACT_MOVED) or was changed
 * by the mover (ACT_MARK) since the last sweep; ACT_STALE = that, or it
 * moved at all (RMK_SMOOTH_ACT_PLACED); all three cleared. PREP(a) is
 * that rule for the byte a, and prep_byte the rule for every byte (one
 * load instead of the tests: ~4 instructions a slot less on cortex-m4f).
 * One unit per vertex slot. */
#define PREP_CLEAR (RMK_SMOOTH_ACT_MOVED | RMK_SMOOTH_ACT_PLACED | ACT_MARK | ACT_SWEEP | ACT_STALE)
#define PREP(a) \
    ((uint8_t)(((a) & ~PREP_CLEAR & 255u) | \
               (((a) & (RMK_SMOOTH_ACT_MOVED | ACT_MARK)) != 0u   ? (ACT_SWEEP | ACT_STALE) \
                : ((a) & RMK_SMOOTH_ACT_PLACED) != 0u ? ACT_STALE \
                                                      : 0u)))
#define PREP4(a) PREP(a), PREP((a) + 1u), PREP((a) + 2u), PREP((a) + 3u)
#define PREP16(a) PREP4(a), PREP4((a) + 4u), PREP4((a) + 8u), PREP4((a) + 12u)
#define PREP64(a) PREP16(a), PREP16((a) + 16u), PREP16((a) + 32u), PREP16((a) + 48u)
static void run_sweep_prep(move_call *c, int *how)
{
    static const uint8_t prep_byte[256] = {PREP64(0u), PREP64(64u), PREP64(128u), PREP64(192u)};
    rmk_mover *m = c->m;
    const rmk_mesh2 *mesh = m->mesh;
    size_t v;
    size_t end;
    /* bound: nv vertex slots from the cursor, at least one per pass */
    while (next_slots(c, (size_t)mesh->nv, &v, &end, how)) {
        uint8_t *act = m->act; /* out of the loop: a byte store may alias it */
        for (; v < end; v++) { /* bound: the run's end - v slots */
            act[v] = prep_byte[act[v]];
        }
    }
}

/* Crossing guard, at the start of a cycle: the grid rebuilt when it was
 * made stale by the caller or its long list has grown (rmk_bgrid.h): the
 * boundary's box (nv slots), the cells emptied (at most nv), the edges
 * filed (nv slots), their zones (nv slots, one query per boundary edge);
 * one unit per slot or cell. */
static void run_grid(move_call *c, int *how)
{
    rmk_mover *m = c->m;
    const rmk_mesh2 *mesh = m->mesh;
    size_t v;
    size_t end;
    *how = RUN_DONE;
    if (!m->prm.crossing_guard) {
        return;
    }
    if (m->gphase == 0u) {
        if (!m->grid_stale && !rmk_bgrid_wants_rebuild(&m->grid)) {
            return;
        }
        rmk_bgrid_measure_begin(&m->grid);
        m->gphase = 1u;
        m->cursor = 0u;
    }
    if (m->gphase == 1u) {
        /* bound: nv vertex slots from the cursor, at least one per pass */
        while (next_slots(c, (size_t)mesh->nv, &v, &end, how)) {
            rmk_bgrid_measure(&m->grid, mesh, v, end);
        }
        if (*how == RUN_CUT) {
            return;
        }
        m->gcells = rmk_bgrid_layout(&m->grid, (size_t)mesh->nv);
        m->gphase = 2u;
        m->cursor = 0u;
    }
    if (m->gphase == 2u) {
        /* bound: gcells <= nv cells from the cursor, at least one per pass */
        while (next_slots(c, m->gcells, &v, &end, how)) {
            rmk_bgrid_clear_cells(&m->grid, v, end);
        }
        if (*how == RUN_CUT) {
            return;
        }
        m->gphase = 3u;
        m->cursor = 0u;
    }
    if (m->gphase == 3u) {
        /* bound: nv vertex slots from the cursor, at least one per pass */
        while (next_slots(c, (size_t)mesh->nv, &v, &end, how)) {
            rmk_bgrid_file_slots(&m->grid, mesh, v, end);
        }
        if (*how == RUN_CUT) {
            return;
        }
        m->gphase = 4u;
        m->cursor = 0u;
    }
    /* bound: nv vertex slots from the cursor, at least one per pass */
    while (next_slots(c, (size_t)mesh->nv, &v, &end, how)) {
        rmk_bgrid_zone_slots(&m->grid, mesh, v, end);
    }
    if (*how == RUN_CUT) {
        return;
    }
    rmk_bgrid_built(&m->grid);
    m->gphase = 0u;
    m->grid_stale = false;
}

/* The stage that starts a spring iteration: with an active set (and not a
 * whole cycle) the boundary marks first, whose pass begins here
 * (moved_turn). */
static void enter_springs(rmk_mover *m)
{
    if (m->full) {
        m->stage = ST_SPRING_START;
    } else {
        moved_turn(m);
        m->stage = ST_BOUNDARY_MARK;
    }
}

/* The report's min q and mean q from the sums m->min_q, sum_q, nq. */
static void quality_done(move_call *c)
{
    const rmk_mover *m = c->m;
    c->r.min_q = m->nq > 0u ? m->min_q : R0;
    c->r.mean_q = m->nq > 0u ? m->sum_q / (rmk_real)m->nq : R0;
    c->r.q_measured = true;
}

/* min q and mean q of the mesh at the end of the cycle (nothing moves
 * after this stage); one unit per triangle slot. Skipped when the sweep
 * measured them (run_sweep). With an active set a triangle the sweep
 * measured (its q in qc) and left as it was takes that q: every triangle
 * the sweep changed or made lies in the fan of a vertex it passed to
 * mark_star, which sets the slot's qt, so a slot without qt (cleared here
 * when measured) holds the triangle measured, at the same places (the
 * sweep visited it: it was whole, or sweep_visited). qc holds
 * rmk_tri_quality_sides of the lengths of sweep_lengths, rmk_tri_quality's
 * bits, and the sums run in slot order as before: the same min q and mean
 * q. */
static void run_quality(move_call *c, int *how)
{
    rmk_mover *m = c->m;
    const rmk_mesh2 *mesh = m->mesh;
    bool cached = m->prm.active_tol > R0;
    size_t slot;
    size_t end;
    /* bound: nt slots from the cursor, at least one per pass */
    while (next_slots(c, (size_t)mesh->nt, &slot, &end, how)) {
        /* the sums, the arrays and the sweep's extent in locals over the
         * run (a byte store to qt may alias any of them in memory): the
         * same operations in the same order as one slot at a time */
        const rmk_index *tri = mesh->tri;
        const rmk_real *qc = m->qc;
        uint8_t *qt = m->qt;
        bool all = cached && m->qc_whole; /* every slot's qc the sweep's */
        size_t from = m->qc_from;
        size_t wrap = m->qc_wrap;
        size_t cursor = m->sweep_cursor;
        rmk_real lo = m->min_q;
        rmk_real sum = m->sum_q;
        size_t nq = m->nq;
        for (; slot < end; slot++) { /* bound: the run's end - slot slots */
            rmk_real q;
            if (tri[3u * slot] == RMK_NONE) {
                continue;
            }
            if (qt[slot] == 0u && (all || (cached && sweep_visited(from, wrap, cursor, slot)))) {
                q = qc[slot]; /* the sweep measured it and it stayed */
            } else {
                q = rmk_mesh2_triangle_quality(mesh, (rmk_index)slot);
                qt[slot] = 0u;
            }
            if (q < lo) {
                lo = q;
            }
            sum += q;
            nq++;
        }
        m->min_q = lo;
        m->sum_q = sum;
        m->nq = nq;
    }
    if (*how == RUN_DONE) {
        quality_done(c);
    }
}

/* May the quality stage take the sweep's sums and measure only the slots
 * it listed (run_qfix)? With an active set (qc), when the sweep visited
 * every slot there is now (none was added past its reach, no sweep_slots
 * cut, the caller changed nothing), listed them all, and the slot of its
 * min q is still counted (else the next lowest is not known). */
static bool qfix_ok(const rmk_mover *m)
{
    if (m->prm.active_tol <= R0 || !m->qc_whole || m->qfix_over ||
        m->sweep_n != (size_t)m->mesh->nt || (size_t)m->nqfix > m->sweep_n) {
        return false;
    }
    return m->nlow > 0u ? m->low_q[0] <= m->low_bound : m->nq == 0u;
}

/* The quality stage's short path: the sweep's sums hold every triangle it
 * counted and left as it was (qfix_slot took the others out), so only the
 * listed slots are measured and added: min q exactly the walk's
 * (run_quality), mean q within a few ulps of it (the order of the sum
 * differs). The units are the walk's (nt, one per slot, entry k taken
 * with unit k; nqfix <= nt): a work budget sees the same stage, and the
 * same cuts, as before the short path (docs/move.md, round 16). An entry
 * counted since (revisited after sweep_wait, qc >= 0) or listed twice is
 * passed, a dead one is QC_NONE again. */
static void run_qfix(move_call *c, int *how)
{
    rmk_mover *m = c->m;
    const rmk_mesh2 *mesh = m->mesh;
    size_t k;
    size_t end;
    /* bound: nt units from the cursor, at least one per pass */
    while (next_slots(c, (size_t)mesh->nt, &k, &end, how)) {
        if (end > (size_t)m->nqfix) {
            end = (size_t)m->nqfix;
        }
        for (; k < end; k++) { /* bound: the run's end - k entries */
            size_t t = (size_t)m->qfix[k];
            rmk_real q;
            if (m->qc[t] != QC_LISTED) {
                continue;
            }
            if (!rmk_mesh2_triangle_live(mesh, (rmk_index)t)) {
                m->qc[t] = QC_NONE;
                continue;
            }
            q = rmk_mesh2_triangle_quality(mesh, (rmk_index)t);
            m->qc[t] = q;
            m->qt[t] = 0u;
            if (q < m->min_q) {
                m->min_q = q;
            }
            m->sum_q += q;
            m->nq++;
            c->r.q_refreshed++;
        }
    }
    if (*how == RUN_DONE) {
        quality_done(c);
    }
}

/* A lag counter at a cycle's start: RMK_MOVE_LAG_CYCLES when this cycle
 * lags (the one before spanned too many periods), else one less, down to
 * 0 (the mesh has followed for that many cycles). */
static unsigned lag_countdown(unsigned n, bool lags)
{
    if (lags) {
        return RMK_MOVE_LAG_CYCLES;
    }
    return n > 0u ? n - 1u : 0u;
}

/* Goes on with the cycle from the stage where the last call stopped, until
 * the cycle is complete (RUN_DONE) or the budget / deadline cuts it.
 * bound: each pass finishes a stage or returns; a cycle has at most
 * 6 + max_substeps (2 + 3 spring_iters) stages. */
static int run_cycle(move_call *c, int *how)
{
    rmk_mover *m = c->m;
    size_t k;
    size_t cap = 11u + (size_t)m->prm.max_substeps * (3u + 3u * (size_t)m->prm.spring_iters);
    for (k = 0u; k < cap; k++) { /* bound: cap stage passes, see above */
        int st = RMK_OK;
        if (m->prm.deadline != 0u && m->stage != c->rate_stage && c->until > c->used) {
            /* a deadline plans each stage's units at its own cost
             * (stage_cycles): the stretch ends here, and the next unit
             * reads the clock */
            c->until = c->used;
        }
        switch (m->stage) {
        case ST_GRID:
            run_grid(c, how);
            if (*how == RUN_CUT) {
                return RMK_OK;
            }
            m->stage = ST_SAVE;
            m->cursor = 0u;
            break;
        case ST_SAVE:
            run_save(c, how);
            if (*how == RUN_CUT) {
                return RMK_OK;
            }
            m->stage = ST_CORNERS;
            m->cursor = 0u;
            m->sub = 0u;
            m->lagging = 0u;
            /* a cycle spread over several periods (a budget below one
             * cycle) follows the geometry's motion of all of them: its
             * first sub-step moves the corners and the boundary span times
             * max_step, so the mesh does not fall behind for good */
            m->span = SPAN_OF(m->periods - m->cycle_period);
            m->cycle_period = m->periods;
            m->lag_cycles = lag_countdown(m->lag_cycles, m->span > 1u);
            m->notch_cycles = lag_countdown(m->notch_cycles, m->span > RMK_MOVE_NOTCH_SPAN);
            /* with an active set only the first cycle is a whole one; then
             * each cycle takes the slot slice cycles mod active_full of the
             * vertices and triangles in whole, so all are seen every
             * active_full cycles */
            m->full = m->prm.active_tol <= R0 || m->cycles == 0u;
            m->slice = m->cycles % (size_t)m->prm.active_full;
            m->cycles++;
            break;
        case ST_CORNERS:
            st = run_corners(c, how);
            if (st != RMK_OK || *how == RUN_CUT) {
                return st;
            }
            if (m->sub == 0u) {
                m->stage = ST_CARRY;
            } else {
                enter_springs(m);
            }
            m->cursor = 0u;
            m->iter = 0u;
            break;
        case ST_CARRY:
            run_carry(c, how);
            if (*how == RUN_CUT) {
                return RMK_OK;
            }
            enter_springs(m);
            m->cursor = 0u;
            break;
        case ST_BOUNDARY_MARK:
            run_boundary_mark(c, how);
            if (*how == RUN_CUT) {
                return RMK_OK;
            }
            m->stage = ST_SPRING_START;
            m->cursor = 0u;
            break;
        case ST_SPRING_START:
            /* the scale from the last iteration's force sweep: no sums sweep */
            st = rmk_smooth_restart_lagged(&m->smooth);
            m->smooth.prm.max_boundary_step = m->prm.max_step * step_span(m);
            if (st == RMK_OK) {
                st = rmk_smooth_skip_quality(&m->smooth); /* ST_QUALITY measures */
            }
            if (st == RMK_OK && m->sub == 0u && m->iter == 0u && m->prm.carry > R0) {
                /* the carry of the interior vertices (run_carry left it in vel) */
                st = rmk_smooth_set_drift(&m->smooth, m->vel);
            }
            if (st == RMK_OK && m->prm.active_tol > R0) {
                st = rmk_smooth_set_active(&m->smooth, m->act, m->prm.active_tol, m->full);
                if (st == RMK_OK && !m->full) {
                    st = rmk_smooth_set_active_list(&m->smooth, m->on_list);
                }
            }
            if (st != RMK_OK) {
                return st;
            }
            m->stage = ST_SPRINGS;
            break;
        case ST_SPRINGS:
            st = run_springs(c, how);
            if (st != RMK_OK || *how == RUN_CUT) {
                return st;
            }
            m->iter++;
            m->cursor = 0u;
            if (m->iter < m->prm.spring_iters) {
                enter_springs(m);
            } else {
                m->stage = ST_CHECK;
            }
            break;
        case ST_CHECK:
            m->caught_up = m->lagging == 0u &&
                           !(m->max_boundary > RMK_R(0.5) * m->prm.max_step);
            c->r.substeps++;
            m->sub++;
            m->cursor = 0u;
            /* a cycle that began in an earlier period does no further
             * sub-step: the geometry has moved on meanwhile, and the sweep
             * (the collapses a squeezed layer needs) would only come later;
             * the next cycle's span makes up the distance */
            if (m->caught_up || m->sub >= m->prm.max_substeps || m->periods != m->cycle_period) {
                if (m->prm.active_tol > R0) {
                    m->stage = ST_SWEEP_PREP;
                } else {
                    m->stage = ST_SWEEP;
                }
                m->sweep_n = (size_t)m->mesh->nt;
                if (m->prm.sweep_slots != 0u && m->prm.sweep_slots < m->sweep_n) {
                    m->sweep_n = m->prm.sweep_slots;
                }
                m->sweep_changed = false;
                m->qc_use = m->qc_whole; /* the last sweep measured every slot */
                m->qc_whole = m->sweep_n == (size_t)m->mesh->nt;
                sums_clear(m);
            } else {
                m->stage = ST_CORNERS;
                m->lagging = 0u;
            }
            break;
        case ST_SWEEP_PREP:
            run_sweep_prep(c, how);
            if (*how == RUN_CUT) {
                return RMK_OK;
            }
            m->stage = ST_SWEEP;
            m->cursor = 0u;
            break;
        case ST_SWEEP:
            st = run_sweep(c, how);
            if (st != RMK_OK || *how == RUN_CUT) {
                return st;
            }
            m->cursor = 0u;
            m->nmend = 0u; /* the mend's notes left: the next sweep visits what changed */
            m->min_q = m->nlow > 0u ? m->low_q[0] : R1; /* the lowest q it counted */
            if (!m->sweep_changed && m->sweep_n == (size_t)m->mesh->nt) {
                quality_done(c); /* the sweep measured every triangle as it is */
                m->stage = ST_MOTION;
            } else if (qfix_ok(m)) {
                m->stage = ST_QFIX; /* the sums less what changed: the rest */
            } else {
                m->stage = ST_QUALITY;
                sums_clear(m);
            }
            break;
        case ST_QFIX:
            run_qfix(c, how);
            if (*how == RUN_CUT) {
                return RMK_OK;
            }
            m->stage = ST_MOTION;
            m->cursor = 0u;
            break;
        case ST_QUALITY:
            run_quality(c, how);
            if (*how == RUN_CUT) {
                return RMK_OK;
            }
            m->stage = ST_MOTION;
            m->cursor = 0u;
            break;
        case ST_MOTION:
            run_motion(c, how);
            if (*how == RUN_CUT) {
                return RMK_OK;
            }
            m->stage = ST_GRID;
            m->cursor = 0u;
            *how = RUN_DONE;
            return RMK_OK;
        default:
            return RMK_E_INVALID; /* not reached: stage is one of the above */
        }
    }
    return RMK_E_INVALID; /* not reached: a cycle has fewer stages than cap */
}

int rmk_mover_period(rmk_mover *m, size_t budget, rmk_mover_report *report)
{
    move_call c;
    int how = RUN_DONE;
    int st = RMK_OK;
    if (m == NULL || m->mesh == NULL || !m->smooth_started) {
        return RMK_E_ARG;
    }
    c.m = m;
    c.budget = budget;
    c.used = 0u;
    c.until = m->prm.deadline != 0u ? 0u : budget; /* a deadline: the clock before the first unit */
    c.last_used = 0u;
    c.ops = 0u;
    c.flips = 0u;
    c.polish = 0u;
    c.op_short = false;
    c.out_of_time = false;
    c.op_open = false;
    c.mend_kept = false;
    report_clear(&c.r);
    m->periods++;
    c.r.period = m->periods;
    c.t0 = m->prm.deadline != 0u ? rmk_port_cycles() : 0u;
    c.last = c.t0;
    c.rate_stage = m->stage;
    m->refused = 0u;
    m->squeezed = 0u;
    m->mended = 0u;
    {
        rmk_index sig[4];
        bool changed;
        mesh_sig(m->mesh, sig);
        changed = sig[0] != m->sig[0] || sig[1] != m->sig[1] || sig[2] != m->sig[2] ||
                  sig[3] != m->sig[3];
        /* the geometry's motion since the last call: where the caller
         * says, or anywhere (the caller changed the mesh: every boundary
         * vertex is tested again) */
        moved_add(m, changed);
        if (changed) {
            /* the caller changed the mesh: no q of the sweep under way or
             * of the last one is taken as it was; with the crossing guard
             * the grid is rebuilt at the next cycle's start, and until
             * then no boundary change is made */
            m->qc_use = false;
            m->qc_whole = false;
            m->nmend = 0u; /* the noted slots may hold other triangles now */
            if (m->stage == ST_QFIX) {
                /* the sweep's sums are of the mesh as it was: the quality
                 * stage walks every slot */
                m->stage = ST_QUALITY;
                m->cursor = 0u;
                sums_clear(m);
            }
            if (m->prm.crossing_guard) {
                m->grid_stale = true;
                if (m->stage == ST_GRID) {
                    m->gphase = 0u;
                    m->cursor = 0u;
                }
            }
        }
    }
    if (m->error != RMK_OK) {
        st = m->error;
    } else {
        /* the mend's visits the last call could not pay, first */
        st = m->nmend > 0u ? run_mends(&c, m->stage != ST_SPRINGS) : RMK_OK;
        if (st == RMK_OK) {
            st = run_cycle(&c, &how);
        }
        if (st == RMK_OK && how == RUN_DONE) {
            c.r.cycles++;
            if (m->prm.deadline != 0u && m->cycle_period != m->periods) {
                /* a cycle begun in an earlier period is complete and the
                 * period's time is not spent: the next cycle starts now
                 * instead of idling until the next call (the geometry has
                 * moved on meanwhile), within the units one cycle may take,
                 * so the call's work stays within rmk_mover_max_units */
                size_t most = rmk_mover_max_units(&m->prm, m->ncorners, (size_t)m->mesh->nv,
                                                  (size_t)m->mesh->nt);
                if (c.used < most) {
                    c.budget = c.budget < most ? c.budget : most;
                    c.until = c.until < c.budget ? c.until : c.budget;
                    st = run_cycle(&c, &how);
                    if (st == RMK_OK && how == RUN_DONE) {
                        c.r.cycles++;
                    }
                }
            }
        }
        if (st != RMK_OK) {
            m->error = st;
        }
    }
    if (c.op_open) {
        (void)deadline_read(&c); /* the call's last operation measured too */
    }
    if (st == RMK_OK && how == RUN_CUT) {
        /* A cut cycle lags, whatever its span turns out to be: a cycle
         * begun late in a call (after the one before completed there)
         * spans one period, yet the cut leaves the mesh between its
         * springs and its sweep. So the mend is on for the rest of it and
         * for the cycles after it, until the count runs down at their
         * starts (lag_countdown; docs/move.md, round 17). */
        m->lag_cycles = RMK_MOVE_LAG_CYCLES;
    }
    c.r.work = c.used;
    c.r.crossings_refused = m->refused;
    c.r.squeezes_held = m->squeezed;
    c.r.mends = m->mended;
    mesh_sig(m->mesh, m->sig);
    c.r.corners_lagging = m->lagging;
    c.r.caught_up = st == RMK_OK && how == RUN_DONE && m->caught_up;
    if (report != NULL) {
        report_copy(report, &c.r);
    }
    if (st != RMK_OK) {
        return st;
    }
    return how == RUN_CUT ? RMK_E_BUDGET : RMK_OK;
}
