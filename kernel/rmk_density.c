/*
 * rmk_density.c - density control by splits and collapses. See
 * rmk_density.h for the contract and docs/density.md for the method.
 *
 * The candidate list of a phase holds vertex pairs, not half-edges: the
 * operators move half-edges between slots, the two vertices of an edge
 * stay. A pair is turned back into a half-edge by a walk around its first
 * vertex (at most RMK_OPS_MAX_DEGREE steps). Within a pass the split phase
 * only adds vertices and the collapse phase only removes them, so a pair
 * whose vertices are both live names the same points as when it was listed.
 */
#include "rmk_density.h"
#include "rmk_math.h"

/* cppcheck-suppress [misra-c2012-2.4, misra-c2012-5.7] ; an enum without a tag; the addon takes
 * all untagged enums of the program for one (unused) tag. A whole-program finding: listed in
 * tools/cppcheck/misra-deviations.txt too (cppcheck 2.10 ignores this mark for those). */
enum { PHASE_SPLIT = 0, PHASE_COLLAPSE = 1, PHASE_DONE = 2 };

static bool options_ok(const rmk_density_options *opt)
{
    if (!rmk_isfinite(opt->alpha) || !rmk_isfinite(opt->beta) || !(opt->beta > RMK_R(0.0)) ||
        !(opt->alpha >= RMK_R(2.0) * opt->beta)) {
        return false;
    }
    return opt->sdf == NULL || opt->sdf->phi != NULL;
}

static int size_status(rmk_real h)
{
    if (!rmk_isfinite(h)) {
        return RMK_E_NONFINITE;
    }
    return h > RMK_R(0.0) ? RMK_OK : RMK_E_HRANGE;
}

/* rmk_density_size_mid, inline for the sweeps over every edge (the
 * listing, the length test of a collapse). */
static inline int size_mid(const rmk_mesh2 *m, const rmk_density_size *size, rmk_index a,
                           rmk_index b, rmk_real *h)
{
    if (size->fn == NULL) {
        *h = RMK_R(0.5) * (m->h[a] + m->h[b]); /* the split operator's formula */
    } else {
        rmk_real p[2];
        p[0] = RMK_R(0.5) * (m->xy[2u * (size_t)a] + m->xy[2u * (size_t)b]);
        p[1] = RMK_R(0.5) * (m->xy[2u * (size_t)a + 1u] + m->xy[2u * (size_t)b + 1u]);
        *h = size->fn(p, size->ctx);
    }
    return size_status(*h);
}

int rmk_density_size_mid(const rmk_mesh2 *m, const rmk_density_size *size, rmk_index a,
                         rmk_index b, rmk_real *h)
{
    return size_mid(m, size, a, b, h);
}

static rmk_real dist2(const rmk_mesh2 *m, rmk_index a, rmk_index b)
{
    rmk_real dx = m->xy[2u * (size_t)b] - m->xy[2u * (size_t)a];
    rmk_real dy = m->xy[2u * (size_t)b + 1u] - m->xy[2u * (size_t)a + 1u];
    return dx * dx + dy * dy;
}

/* Bin of an edge with squared length q against the squared threshold s:
 * for a split (q > s) the largest k < RMK_DENSITY_BINS with q >= s 2^k,
 * for a collapse (q < s) the largest k with q 2^k <= s. Doublings are
 * exact, so the bin is the same on every target. At most
 * RMK_DENSITY_BINS - 1 steps. */
static unsigned bin_of(rmk_real q, rmk_real s, bool split)
{
    unsigned k = 0u;
    if (split) {
        rmk_real t = s;
        while (k + 1u < RMK_DENSITY_BINS && q >= RMK_R(2.0) * t) { /* bound: BINS - 1 */
            t *= RMK_R(2.0);
            k++;
        }
    } else {
        rmk_real t = q;
        while (k + 1u < RMK_DENSITY_BINS && RMK_R(2.0) * t <= s) { /* bound: BINS - 1 */
            t *= RMK_R(2.0);
            k++;
        }
    }
    return k;
}

/* Is the edge of canonical half-edge e a candidate of the phase? Sets *bin. */
static inline int classify(const rmk_density *d, rmk_index e, bool split, bool *cand, unsigned *bin)
{
    const rmk_mesh2 *m = d->mesh;
    rmk_index a = m->tri[e];
    rmk_index b = m->tri[rmk_edge_next(e)];
    rmk_real h;
    rmk_real q;
    rmk_real s;
    int st;
    *cand = false;
    if (!split && (d->fresh[a] != 0u || d->fresh[b] != 0u)) {
        return RMK_OK; /* never collapse what this pass created */
    }
    st = size_mid(m, &d->opt.size, a, b, &h);
    if (st != RMK_OK) {
        return st;
    }
    q = dist2(m, a, b);
    s = (split ? d->opt.alpha : d->opt.beta) * h;
    s = s * s;
    if (split ? (q > s) : (q < s)) {
        *cand = true;
        *bin = bin_of(q, s, split);
    }
    return RMK_OK;
}

/* The candidate of half-edge he (bin `bin`) at its place in the list, if
 * its bin has room left (the lowest bins are dropped beyond d->cap). */
static void place(rmk_density *d, rmk_index he, unsigned bin, size_t *pos, const size_t *end)
{
    const rmk_mesh2 *m = d->mesh;
    if (pos[bin] < end[bin]) {
        d->pairs[2u * pos[bin]] = m->tri[he];
        d->pairs[2u * pos[bin] + 1u] = m->tri[rmk_edge_next(he)];
        pos[bin]++;
    }
}

/* Is half-edge slot he the one that names its edge in a sweep: of a live
 * triangle, and the smaller of the edge's two half-edges? */
static inline bool names_edge(const rmk_mesh2 *m, rmk_index he)
{
    rmk_index o = m->adj[he];
    return rmk_mesh2_triangle_live(m, rmk_edge_tri(he)) && (o == RMK_NONE || o > he);
}

/* Lists the candidates of the phase (counting sort: highest bin first,
 * half-edge order inside a bin, at most d->cap kept). A first sweep over
 * the 3 nt half-edges classifies each edge once (one size and one length),
 * counts per bin and keeps the candidates' half-edges, in half-edge order,
 * at the top of the pairs array (up to 2 cap / 3 of them, so that the
 * list's 2 entries per candidate at the bottom never reach them); a second
 * pass places them, classifying only the kept ones again (a pass after the
 * first few lists a few hundred candidates of ~100k edges). With more
 * candidates than that the second pass sweeps every half-edge again. The
 * same list either way. */
static int build_list(rmk_density *d, bool split)
{
    const rmk_mesh2 *m = d->mesh;
    size_t count[RMK_DENSITY_BINS];
    size_t pos[RMK_DENSITY_BINS];
    size_t end[RMK_DENSITY_BINS];
    size_t listed = 0u; /* candidates found by the first sweep */
    size_t nh = 3u * (size_t)m->nt;
    size_t keep_cap = 2u * d->cap / 3u;
    rmk_index *kept = &d->pairs[2u * d->cap - keep_cap];
    size_t at = 0u;
    size_t e;
    unsigned k;
    for (k = 0u; k < RMK_DENSITY_BINS; k++) { /* bound: RMK_DENSITY_BINS */
        count[k] = 0u;
    }
    for (e = 0u; e < nh; e++) { /* bound: 3 nt half-edges */
        rmk_index he = (rmk_index)e;
        bool cand;
        unsigned bin = 0u;
        int st;
        if (!names_edge(m, he)) {
            continue;
        }
        st = classify(d, he, split, &cand, &bin);
        if (st != RMK_OK) {
            d->report.index = e;
            return st;
        }
        if (cand) {
            count[bin]++;
            if (listed < keep_cap) {
                kept[listed] = he;
            }
            listed++;
        }
    }
    /* cppcheck-suppress misra-c2012-14.2 ; count-down idiom over an unsigned counter:
     * exactly RMK_DENSITY_BINS iterations */
    for (k = RMK_DENSITY_BINS; k-- > 0u;) { /* bound: RMK_DENSITY_BINS steps */
        size_t room = d->cap - at;
        pos[k] = at;
        at += count[k] < room ? count[k] : room;
        end[k] = at;
    }
    d->count = at;
    d->report.dropped += listed - at;
    if (listed <= keep_cap) {
        size_t i;
        for (i = 0u; i < listed; i++) { /* bound: listed <= 2 cap / 3 kept candidates */
            bool cand;
            unsigned bin = 0u;
            /* the same edge, the same mesh: the same bin, RMK_OK */
            (void)classify(d, kept[i], split, &cand, &bin);
            place(d, kept[i], bin, pos, end);
        }
    } else {
        for (e = 0u; e < nh; e++) { /* bound: 3 nt half-edges */
            rmk_index he = (rmk_index)e;
            bool cand;
            unsigned bin = 0u;
            if (!names_edge(m, he)) {
                continue;
            }
            /* classified in the first sweep: RMK_OK */
            (void)classify(d, he, split, &cand, &bin);
            if (cand) {
                place(d, he, bin, pos, end);
            }
        }
    }
    d->cursor = 0u;
    if (split) {
        d->report.split_candidates += d->count;
    } else {
        d->report.collapse_candidates += d->count;
    }
    return RMK_OK;
}

/* A half-edge of the edge (a, b), or RMK_NONE: walks a's fan, at most
 * RMK_OPS_MAX_DEGREE triangles. */
static rmk_index find_edge(const rmk_mesh2 *m, rmk_index a, rmk_index b)
{
    rmk_index e = m->vtri[a];
    rmk_index start = e;
    size_t nh = 3u * (size_t)m->nt;
    unsigned k;
    for (k = 0u; k < RMK_OPS_MAX_DEGREE; k++) { /* bound: RMK_OPS_MAX_DEGREE steps, fan of a */
        rmk_index p;
        if ((size_t)e >= nh) {
            return RMK_NONE;
        }
        if (m->tri[rmk_edge_next(e)] == b) {
            return e;
        }
        p = rmk_edge_prev(e); /* runs into a */
        if (m->tri[p] == b) {
            return p;
        }
        e = m->adj[p];
        if (e == RMK_NONE || e == start) {
            return RMK_NONE;
        }
    }
    return RMK_NONE;
}

/* See rmk_density.h; shared with the mover (rmk_move.c). */
int rmk_density_collapse_makes_long(const rmk_mesh2 *m, const rmk_density_size *size,
                                    rmk_real alpha, rmk_index e, rmk_index u, rmk_index w,
                                    bool *too_long)
{
    rmk_index c = m->tri[rmk_edge_prev(e)];
    rmk_index o = m->adj[e];
    rmk_index dd = (o == RMK_NONE) ? RMK_NONE : m->tri[rmk_edge_prev(o)];
    rmk_index f = m->vtri[u];
    rmk_index start = f;
    unsigned k;
    *too_long = true;
    for (k = 0u; k < RMK_OPS_MAX_DEGREE; k++) { /* bound: RMK_OPS_MAX_DEGREE steps, fan of u */
        rmk_index x[2];
        rmk_index p = rmk_edge_prev(f);
        rmk_index next = m->adj[p];
        unsigned n = 1u;
        unsigned i;
        x[0] = m->tri[rmk_edge_next(f)];
        if (next == RMK_NONE) {
            x[1] = m->tri[p]; /* the last neighbour of a boundary vertex */
            n = 2u;
        }
        for (i = 0u; i < n; i++) { /* bound: n <= 2 neighbours */
            rmk_real h;
            rmk_real s;
            int st;
            if (x[i] == w || x[i] == c || x[i] == dd) {
                continue;
            }
            st = size_mid(m, size, w, x[i], &h);
            if (st != RMK_OK) {
                return st;
            }
            s = alpha * h;
            if (dist2(m, w, x[i]) > s * s) {
                return RMK_OK;
            }
        }
        if (next == RMK_NONE || next == start) {
            *too_long = false;
            return RMK_OK;
        }
        f = next;
    }
    return RMK_OK;
}

static void count_why(rmk_density_report *r, rmk_op_why why)
{
    if ((unsigned)why <= (unsigned)RMK_WHY_NOT_WANTED) {
        r->why[why]++;
    }
}

/* mark_bits on v and its neighbours (at most RMK_OPS_MAX_DEGREE + 1), when
 * the caller asked for marks. */
static void mark_star(const rmk_density *d, rmk_index v)
{
    const rmk_mesh2 *m = d->mesh;
    uint8_t *mk = d->opt.mark;
    rmk_index e0;
    rmk_index e;
    unsigned k;
    if (mk == NULL || v == RMK_NONE || !rmk_mesh2_vertex_live(m, v)) {
        return;
    }
    e0 = m->vtri[v];
    e = e0;
    mk[v] = (uint8_t)(mk[v] | d->opt.mark_bits);
    for (k = 0u; k < RMK_OPS_MAX_DEGREE; k++) { /* bound: RMK_OPS_MAX_DEGREE triangles */
        rmk_index n = rmk_edge_turn_ccw(m, e);
        rmk_index w = rmk_edge_dest(m, e);
        mk[w] = (uint8_t)(mk[w] | d->opt.mark_bits);
        if (n == RMK_NONE) {
            w = m->tri[rmk_edge_prev(e)]; /* a boundary fan's last neighbour */
            mk[w] = (uint8_t)(mk[w] | d->opt.mark_bits);
            return;
        }
        if (n == e0) {
            return;
        }
        e = n;
    }
}

static int visit_split(rmk_density *d, rmk_index a, rmk_index b)
{
    rmk_mesh2 *m = d->mesh;
    rmk_index e = find_edge(m, a, b);
    rmk_index v = RMK_NONE;
    rmk_op_why why = RMK_WHY_NONE;
    rmk_real h;
    int st;
    if (e == RMK_NONE) {
        d->report.stale++;
        return RMK_OK;
    }
    st = rmk_density_size_mid(m, &d->opt.size, a, b, &h);
    if (st != RMK_OK) {
        d->report.index = e;
        return st;
    }
    st = rmk_mesh2_split(m, e, d->opt.sdf, &v, &why);
    if (st == RMK_OK) {
        d->fresh[v] = 1u;
        if (d->opt.size.fn != NULL) {
            m->h[v] = h;
        }
        mark_star(d, v);
        d->report.splits++;
        return RMK_OK;
    }
    count_why(&d->report, why);
    if (st == RMK_E_CAPACITY) {
        d->report.capacity_full = true;
        d->report.skipped_full += d->count - d->cursor;
        d->cursor = d->count; /* no more splits in this pass */
        return RMK_OK;
    }
    if (st == RMK_E_REFUSED || st == RMK_E_NONFINITE || st == RMK_E_RANGE) {
        d->report.split_refused++;
        d->report.refused++;
        return RMK_OK;
    }
    return st; /* RMK_E_ARG / RMK_E_INDEX: the mesh was not valid */
}

static int visit_collapse(rmk_density *d, rmk_index a, rmk_index b)
{
    rmk_mesh2 *m = d->mesh;
    rmk_index e;
    rmk_op_why first = RMK_WHY_NONE;
    unsigned side;
    if (!rmk_mesh2_vertex_live(m, a) || !rmk_mesh2_vertex_live(m, b)) {
        d->report.stale++;
        return RMK_OK;
    }
    e = find_edge(m, a, b);
    if (e == RMK_NONE) {
        d->report.stale++;
        return RMK_OK;
    }
    for (side = 0u; side < 2u; side++) { /* bound: 2; remove a, then b */
        rmk_index u = side == 0u ? a : b;
        rmk_index w = side == 0u ? b : a;
        rmk_collapse_dir dir = (m->tri[e] == u) ? RMK_COLLAPSE_ORG : RMK_COLLAPSE_DEST;
        rmk_op_why why = RMK_WHY_NONE;
        rmk_index kept = RMK_NONE;
        bool too_long;
        int st;
        /* The length test first (it reads only), then the collapse with
         * its own checks: one plan of the operator per collapse instead of
         * a check and the collapse (each walks both fans). A direction the
         * length test refuses is checked by the operator too, so the
         * refusals are counted as before: the operator's reason first. */
        st = rmk_density_collapse_makes_long(m, &d->opt.size, d->opt.alpha, e, u, w, &too_long);
        if (st != RMK_OK) {
            d->report.index = e;
            return st;
        }
        if (!too_long) {
            st = rmk_mesh2_collapse(m, e, dir, &kept, &why);
            if (st == RMK_OK) {
                mark_star(d, kept);
                d->report.collapses++;
                return RMK_OK;
            }
        } else {
            st = rmk_mesh2_collapse_check(m, e, dir, NULL, &why);
            if (st == RMK_OK) {
                d->report.collapse_long++;
                continue;
            }
        }
        if (st != RMK_E_REFUSED) {
            return st; /* RMK_E_ARG / RMK_E_INDEX: the mesh was not valid */
        }
        if (first == RMK_WHY_NONE) {
            first = why;
        }
    }
    if (first != RMK_WHY_NONE) {
        count_why(&d->report, first);
    }
    d->report.collapse_refused++;
    d->report.refused++;
    return RMK_OK;
}

int rmk_density_defaults(rmk_density_options *opt)
{
    if (opt == NULL) {
        return RMK_E_ARG;
    }
    opt->alpha = RMK_DENSITY_ALPHA;
    opt->beta = RMK_DENSITY_BETA;
    opt->size.fn = NULL;
    opt->size.ctx = NULL;
    opt->sdf = NULL;
    opt->max_candidates = 0u;
    opt->max_visits = 0u;
    opt->mark = NULL;
    opt->mark_bits = 0u;
    return RMK_OK;
}

/* Field by field: a struct assignment may become a memcpy call, and the
 * kernel links no libc. */
static void report_copy(rmk_density_report *to, const rmk_density_report *from)
{
    unsigned i;
    to->visited = from->visited;
    to->splits = from->splits;
    to->collapses = from->collapses;
    to->refused = from->refused;
    to->split_refused = from->split_refused;
    to->collapse_refused = from->collapse_refused;
    to->collapse_long = from->collapse_long;
    to->stale = from->stale;
    to->split_candidates = from->split_candidates;
    to->collapse_candidates = from->collapse_candidates;
    to->dropped = from->dropped;
    to->skipped_full = from->skipped_full;
    for (i = 0u; i <= (unsigned)RMK_WHY_NOT_WANTED; i++) { /* bound: the reasons */
        to->why[i] = from->why[i];
    }
    to->index = from->index;
    to->capacity_full = from->capacity_full;
    to->done = from->done;
}

static void report_clear(rmk_density_report *r)
{
    unsigned i;
    r->visited = 0u;
    r->splits = 0u;
    r->collapses = 0u;
    r->refused = 0u;
    r->split_refused = 0u;
    r->collapse_refused = 0u;
    r->collapse_long = 0u;
    r->stale = 0u;
    r->split_candidates = 0u;
    r->collapse_candidates = 0u;
    r->dropped = 0u;
    r->skipped_full = 0u;
    for (i = 0u; i <= (unsigned)RMK_WHY_NOT_WANTED; i++) { /* bound: the reasons */
        r->why[i] = 0u;
    }
    r->index = 0u;
    r->capacity_full = false;
    r->done = false;
}

int rmk_density_begin(rmk_density *d, rmk_mesh2 *mesh, rmk_arena *arena,
                      const rmk_density_options *opt)
{
    size_t cap;
    size_t mark;
    size_t v;
    int st;
    if (d == NULL) {
        return RMK_E_ARG;
    }
    d->phase = PHASE_DONE + 1; /* "not begun" until this succeeds */
    report_clear(&d->report);
    if (mesh == NULL || arena == NULL || opt == NULL || !options_ok(opt)) {
        return RMK_E_ARG;
    }
    if (mesh->nv > mesh->max_vertices || mesh->nt > mesh->max_triangles) {
        return RMK_E_INVALID;
    }
    if (opt->size.fn == NULL) {
        for (v = 0u; v < (size_t)mesh->nv; v++) { /* bound: nv vertices */
            if (rmk_mesh2_vertex_live(mesh, (rmk_index)v)) {
                st = size_status(mesh->h[v]);
                if (st != RMK_OK) {
                    d->report.index = v;
                    return st;
                }
            }
        }
    }
    cap = opt->max_candidates != 0u ? opt->max_candidates : (size_t)mesh->max_triangles;
    if (cap > ((size_t)-1) / (4u * sizeof(rmk_index))) {
        return RMK_E_ARG;
    }
    mark = rmk_arena_mark(arena);
    d->pairs = (rmk_index *)rmk_arena_alloc(arena, 2u * cap * sizeof(rmk_index), RMK_ARENA_ALIGN);
    d->fresh = (uint8_t *)rmk_arena_alloc(arena, (size_t)mesh->max_vertices, RMK_ARENA_ALIGN);
    if (d->pairs == NULL || d->fresh == NULL) {
        (void)rmk_arena_rollback(arena, mark);
        return RMK_E_NOMEM;
    }
    for (v = 0u; v < (size_t)mesh->max_vertices; v++) { /* bound: max_vertices slots */
        d->fresh[v] = 0u;
    }
    d->mesh = mesh;
    d->opt.alpha = opt->alpha;
    d->opt.beta = opt->beta;
    d->opt.size.fn = opt->size.fn;
    d->opt.size.ctx = opt->size.ctx;
    d->opt.sdf = opt->sdf;
    d->opt.max_candidates = opt->max_candidates;
    d->opt.max_visits = opt->max_visits;
    d->opt.mark = opt->mark;
    d->opt.mark_bits = opt->mark_bits;
    d->cap = cap;
    d->count = 0u;
    d->cursor = 0u;
    d->arena_mark = mark;
    st = build_list(d, true);
    if (st != RMK_OK) {
        (void)rmk_arena_rollback(arena, mark);
        return st;
    }
    d->phase = PHASE_SPLIT;
    return RMK_OK;
}

int rmk_density_step(rmk_density *d, size_t budget, rmk_density_report *report)
{
    size_t left = budget;
    int st = RMK_OK;
    if (d == NULL || d->phase < PHASE_SPLIT || d->phase > PHASE_DONE) {
        return RMK_E_ARG;
    }
    /* Each round visits one candidate (at most `budget` rounds) or changes
     * the phase (at most two rounds). */
    for (;;) {
        if (d->phase == PHASE_DONE) {
            d->report.done = true;
            break;
        }
        if (d->cursor >= d->count) {
            if (d->phase == PHASE_COLLAPSE) {
                d->phase = PHASE_DONE;
                continue;
            }
            if (left == 0u) {
                st = RMK_E_BUDGET; /* the list rebuild waits for a call with budget */
                break;
            }
            st = build_list(d, false);
            if (st != RMK_OK) {
                d->phase = PHASE_DONE;
                break;
            }
            d->phase = PHASE_COLLAPSE;
            continue;
        }
        if (left == 0u) {
            st = RMK_E_BUDGET;
            break;
        }
        left--;
        d->report.visited++;
        {
            rmk_index a = d->pairs[2u * d->cursor];
            rmk_index b = d->pairs[2u * d->cursor + 1u];
            d->cursor++;
            st = d->phase == PHASE_SPLIT ? visit_split(d, a, b) : visit_collapse(d, a, b);
        }
        if (st != RMK_OK) {
            d->phase = PHASE_DONE; /* the pass ends at a bad size */
            break;
        }
    }
    if (report != NULL) {
        report_copy(report, &d->report);
    }
    return st;
}

int rmk_density_end(rmk_density *d, rmk_arena *arena)
{
    int st;
    if (d == NULL || arena == NULL || d->phase < PHASE_SPLIT || d->phase > PHASE_DONE) {
        return RMK_E_ARG;
    }
    st = rmk_arena_rollback(arena, d->arena_mark);
    if (st == RMK_OK) {
        d->phase = PHASE_DONE + 1;
    }
    return st;
}

int rmk_density_pass(rmk_mesh2 *mesh, rmk_arena *arena, const rmk_density_options *opt,
                     rmk_density_report *report)
{
    rmk_density d;
    int st = rmk_density_begin(&d, mesh, arena, opt);
    int st_end;
    if (st != RMK_OK) {
        if (report != NULL) {
            report_copy(report, &d.report);
        }
        return st;
    }
    st = rmk_density_step(&d, opt->max_visits != 0u ? opt->max_visits : RMK_DENSITY_NO_BUDGET,
                          report);
    st_end = rmk_density_end(&d, arena);
    return st != RMK_OK ? st : st_end;
}

int rmk_density_measure(const rmk_mesh2 *mesh, const rmk_density_options *opt,
                        rmk_density_stats *stats)
{
    size_t nh;
    size_t e;
    bool first = true;
    if (mesh == NULL || opt == NULL || stats == NULL || !options_ok(opt) ||
        mesh->nt > mesh->max_triangles) {
        return RMK_E_ARG;
    }
    stats->edges = 0u;
    stats->short_edges = 0u;
    stats->long_edges = 0u;
    stats->min_ratio = RMK_R(0.0);
    stats->max_ratio = RMK_R(0.0);
    nh = 3u * (size_t)mesh->nt;
    for (e = 0u; e < nh; e++) { /* bound: 3 nt half-edges */
        rmk_index he = (rmk_index)e;
        rmk_index o = mesh->adj[he];
        rmk_index a;
        rmk_index b;
        rmk_real h;
        rmk_real r;
        rmk_real q;
        rmk_real sa;
        rmk_real sb;
        int st;
        if (!rmk_mesh2_triangle_live(mesh, rmk_edge_tri(he)) || (o != RMK_NONE && o < he)) {
            continue;
        }
        a = mesh->tri[he];
        b = mesh->tri[rmk_edge_next(he)];
        st = rmk_density_size_mid(mesh, &opt->size, a, b, &h);
        if (st != RMK_OK) {
            return st;
        }
        q = dist2(mesh, a, b);
        r = rmk_sqrt(q) / h;
        stats->edges++;
        /* The same squared comparisons as the pass, so "short" and "long"
         * mean exactly what the pass acts on. */
        sa = opt->alpha * h;
        sb = opt->beta * h;
        if (q < sb * sb) {
            stats->short_edges++;
        } else if (q > sa * sa) {
            stats->long_edges++;
        } else {
            /* neither short nor long */
        }
        if (first || r < stats->min_ratio) {
            stats->min_ratio = r;
        }
        if (first || r > stats->max_ratio) {
            stats->max_ratio = r;
        }
        first = false;
    }
    return RMK_OK;
}
