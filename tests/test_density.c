/* test_density.c - density control: splits of long edges, collapses of
 * short ones, convergence to a 100x graded size field, every capacity,
 * every arena size, every work budget, and bad sizes. */
#include "fixtures.h"
#include "rmk_ops.h"
#include "rmk_density.h"

/* ------------------------------------------------------------- helpers */

/* An n x n grid of the unit square (fx_grid scaled by 1/n), corners flagged. */
static int dn_square(rmk_arena *a, rmk_mesh2 *m, unsigned n, size_t max_v, size_t max_t)
{
    size_t i;
    int st;
    fx_grid(&fx_a, n, n);
    for (i = 0u; i < 2u * fx_a.nv; i++) {
        fx_a.xy[i] = fx_a.xy[i] / (rmk_real)n;
    }
    st = fx_mesh_from(a, m, &fx_a, max_v, max_t);
    if (st == RMK_OK) {
        m->vflag[0] |= RMK_VF_CORNER;
        m->vflag[n] |= RMK_VF_CORNER;
        m->vflag[(size_t)n * (n + 1u)] |= RMK_VF_CORNER;
        m->vflag[fx_a.nv - 1u] |= RMK_VF_CORNER;
    }
    return st;
}

static void dn_fill_h(rmk_mesh2 *m, rmk_real h)
{
    size_t v;
    for (v = 0u; v < m->nv; v++) {
        m->h[v] = h;
    }
}

static uint32_t dn_fnv(uint32_t h, const void *p, size_t n)
{
    const unsigned char *b = (const unsigned char *)p;
    size_t i;
    for (i = 0u; i < n; i++) {
        h ^= b[i];
        h *= 16777619u;
    }
    return h;
}

/* A hash of the used part of a mesh (independent of its capacities). */
static uint32_t dn_hash(const rmk_mesh2 *m)
{
    uint32_t h = 2166136261u;
    h = dn_fnv(h, &m->nv, sizeof m->nv);
    h = dn_fnv(h, &m->nt, sizeof m->nt);
    h = dn_fnv(h, &m->free_vertex, sizeof m->free_vertex);
    h = dn_fnv(h, &m->free_triangle, sizeof m->free_triangle);
    h = dn_fnv(h, m->xy, 2u * (size_t)m->nv * sizeof(rmk_real));
    h = dn_fnv(h, m->h, (size_t)m->nv * sizeof(rmk_real));
    h = dn_fnv(h, m->vtri, (size_t)m->nv * sizeof(rmk_index));
    h = dn_fnv(h, m->vflag, (size_t)m->nv);
    h = dn_fnv(h, m->tri, 3u * (size_t)m->nt * sizeof(rmk_index));
    h = dn_fnv(h, m->adj, 3u * (size_t)m->nt * sizeof(rmk_index));
    return h;
}

static size_t dn_live_triangles(const rmk_mesh2 *m)
{
    size_t t;
    size_t n = 0u;
    for (t = 0u; t < m->nt; t++) {
        n += rmk_mesh2_triangle_live(m, (rmk_index)t) ? 1u : 0u;
    }
    return n;
}

static bool dn_corners_alive(const rmk_mesh2 *m, unsigned n)
{
    size_t c[4];
    unsigned i;
    c[0] = 0u;
    c[1] = n;
    c[2] = (size_t)n * (n + 1u);
    c[3] = (size_t)(n + 1u) * (n + 1u) - 1u;
    for (i = 0u; i < 4u; i++) {
        if (!rmk_mesh2_vertex_live(m, (rmk_index)c[i]) || (m->vflag[c[i]] & RMK_VF_CORNER) == 0u) {
            return false;
        }
    }
    return true;
}

/* The graded field of the issue: h(x) = min(hmax, h0 + g |x - c|). */
typedef struct dn_ramp {
    rmk_real cx, cy, h0, g, hmax;
    unsigned calls;     /* counted, for the bad-value test */
    unsigned bad_after; /* 0: never; else return NaN from that call on */
} dn_ramp;

static rmk_real dn_ramp_h(const rmk_real p[2], void *ctx)
{
    dn_ramp *r = (dn_ramp *)ctx;
    rmk_real dx = p[0] - r->cx;
    rmk_real dy = p[1] - r->cy;
    rmk_real h = r->h0 + r->g * rmk_sqrt(dx * dx + dy * dy);
    r->calls++;
    if (r->bad_after != 0u && r->calls >= r->bad_after) {
        rmk_real z = RMK_R(0.0);
        return z / z;
    }
    return h < r->hmax ? h : r->hmax;
}

static void dn_ramp_init(dn_ramp *r, rmk_real h0, rmk_real g, rmk_real hmax)
{
    r->cx = RMK_R(0.37);
    r->cy = RMK_R(0.41);
    r->h0 = h0;
    r->g = g;
    r->hmax = hmax;
    r->calls = 0u;
    r->bad_after = 0u;
}

/* Runs passes until one does nothing (at most max_passes); checks the mesh
 * after every pass. Returns the number of passes that did something, or
 * max_passes + 1 if it did not settle. */
static unsigned dn_settle(rmk_test *t, rmk_mesh2 *m, rmk_arena *a, const rmk_density_options *o,
                          unsigned max_passes, rmk_density_report *last)
{
    unsigned p;
    for (p = 0u; p <= max_passes; p++) { /* at most max_passes + 1 passes */
        rmk_density_report r;
        if (!RMK_CHECK_INT(t, rmk_density_pass(m, a, o, &r), RMK_OK) ||
            !RMK_CHECK_INT(t, rmk_mesh2_check(m, NULL), RMK_OK)) {
            return max_passes + 1u;
        }
        if (last != NULL) {
            *last = r;
        }
        if (r.splits == 0u && r.collapses == 0u) {
            return p;
        }
    }
    return max_passes + 1u;
}

/* --------------------------------------------------------------- tests */

static void test_bad_options_and_sizes_change_nothing(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_density d;
    rmk_density_options o;
    rmk_density_report r;
    rmk_density_stats s;
    uint32_t h0;
    size_t used;
    RMK_CHECK_INT(t, rmk_density_defaults(NULL), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_density_defaults(&o), RMK_OK);
    RMK_CHECK(t, o.alpha == RMK_DENSITY_ALPHA && o.beta == RMK_DENSITY_BETA && o.size.fn == NULL);
    if (!RMK_CHECK_INT(t, dn_square(&a, &m, 3u, 40u, 60u), RMK_OK)) {
        return;
    }
    dn_fill_h(&m, RMK_R(0.1));
    h0 = fx_mesh_hash(&m);
    used = rmk_arena_used(&a);
    RMK_CHECK_INT(t, rmk_density_pass(NULL, &a, &o, &r), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_density_pass(&m, NULL, &o, &r), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_density_pass(&m, &a, NULL, &r), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_density_begin(NULL, &m, &a, &o), RMK_E_ARG);
    o.beta = RMK_R(0.0);
    RMK_CHECK_INT(t, rmk_density_pass(&m, &a, &o, &r), RMK_E_ARG);
    o.beta = RMK_R(0.8); /* alpha < 2 beta: halves of a split would be short */
    RMK_CHECK_INT(t, rmk_density_pass(&m, &a, &o, &r), RMK_E_ARG);
    o.beta = RMK_R(0.5);
    o.alpha = RMK_R(0.0) / RMK_R(0.0);
    RMK_CHECK_INT(t, rmk_density_pass(&m, &a, &o, &r), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_density_measure(&m, &o, &s), RMK_E_ARG);
    o.alpha = RMK_R(1.5);
    m.h[5] = RMK_R(0.0);
    RMK_CHECK_INT(t, rmk_density_pass(&m, &a, &o, &r), RMK_E_HRANGE);
    RMK_CHECK_INT(t, r.index, 5);
    m.h[5] = RMK_R(0.0) / RMK_R(0.0);
    RMK_CHECK_INT(t, rmk_density_pass(&m, &a, &o, &r), RMK_E_NONFINITE);
    RMK_CHECK_INT(t, r.index, 5);
    RMK_CHECK_INT(t, rmk_density_measure(&m, &o, &s), RMK_E_NONFINITE);
    m.h[5] = RMK_R(0.1);
    /* A step on a state that was never begun. */
    d.phase = -7;
    RMK_CHECK_INT(t, rmk_density_step(&d, 10u, &r), RMK_E_ARG);
    RMK_CHECK_INT(t, rmk_density_end(&d, &a), RMK_E_ARG);
    RMK_CHECK_INT(t, fx_mesh_hash(&m), h0);
    RMK_CHECK_INT(t, rmk_arena_used(&a), used);
}

/* Begin takes exactly RMK_DENSITY_BYTES; with one allocation unit less it
 * fails with RMK_E_NOMEM and takes nothing; end gives everything back. */
static void test_arena_takes_the_documented_bytes_and_no_more(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_density d;
    rmk_density_options o;
    size_t need;
    size_t used;
    size_t cap;
    if (!RMK_CHECK_INT(t, dn_square(&a, &m, 4u, 60u, 100u), RMK_OK)) {
        return;
    }
    dn_fill_h(&m, RMK_R(0.1));
    (void)rmk_density_defaults(&o);
    for (cap = 0u; cap <= 40u; cap += 8u) {
        size_t left;
        o.max_candidates = cap;
        need = RMK_DENSITY_BYTES(m.max_vertices, cap != 0u ? cap : m.max_triangles);
        used = rmk_arena_used(&a);
        /* Every arena size from 0 up to the need, one allocation unit at a time. */
        for (left = 0u; left <= need; left += RMK_ARENA_ALIGN) {
            rmk_arena small;
            int st;
            RMK_CHECK_INT(t, rmk_arena_init(&small, fx_arena_buffer() + used,
                                            left != 0u ? left : RMK_ARENA_ALIGN), RMK_OK);
            if (left == 0u) {
                (void)rmk_arena_alloc(&small, RMK_ARENA_ALIGN, RMK_ARENA_ALIGN); /* empty */
            }
            st = rmk_density_begin(&d, &m, &small, &o);
            if (left < need) {
                RMK_CHECK_INT(t, st, RMK_E_NOMEM);
                RMK_CHECK_INT(t, rmk_arena_used(&small), left == 0u ? RMK_ARENA_ALIGN : 0u);
            } else {
                RMK_CHECK_INT(t, st, RMK_OK);
                RMK_CHECK_INT(t, rmk_arena_used(&small), need);
                RMK_CHECK_INT(t, rmk_density_step(&d, RMK_DENSITY_NO_BUDGET, NULL), RMK_OK);
                RMK_CHECK_INT(t, rmk_density_end(&d, &small), RMK_OK);
                RMK_CHECK_INT(t, rmk_arena_used(&small), 0u);
                RMK_CHECK_INT(t, rmk_mesh2_check(&m, NULL), RMK_OK);
            }
        }
        RMK_CHECK_INT(t, rmk_arena_used(&a), used);
    }
}

/* Five edges, all too long for h = 0.6 (alpha h = 0.9): the diagonal (the
 * longest) is split first, so the first new vertex is its midpoint. */
static void test_longest_relative_edge_is_split_first(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_density_options o;
    rmk_density_report r;
    size_t nv0;
    rmk_index first;
    if (!RMK_CHECK_INT(t, dn_square(&a, &m, 1u, 20u, 20u), RMK_OK)) {
        return;
    }
    dn_fill_h(&m, RMK_R(0.6));
    nv0 = m.nv;
    (void)rmk_density_defaults(&o);
    RMK_CHECK_INT(t, rmk_density_pass(&m, &a, &o, &r), RMK_OK);
    RMK_CHECK_INT(t, rmk_mesh2_check(&m, NULL), RMK_OK);
    RMK_CHECK_INT(t, r.split_candidates, 5);
    RMK_CHECK_INT(t, r.splits, 5);
    RMK_CHECK_INT(t, r.visited, 5);
    RMK_CHECK_INT(t, r.collapses, 0);
    RMK_CHECK(t, r.done && !r.capacity_full);
    first = (rmk_index)nv0;
    RMK_CHECK(t, m.xy[2u * first] == RMK_R(0.5) && m.xy[2u * first + 1u] == RMK_R(0.5));
    RMK_CHECK(t, m.h[first] == RMK_R(0.6)); /* interpolated by the split */
    RMK_CHECK_INT(t, dn_live_triangles(&m), 8); /* 4 from the diagonal, +1 per side */
}

/* A pass never collapses what it created: all its new vertices survive it,
 * and after the field is met another pass changes nothing (a fixed point,
 * no split-collapse cycle). */
static void test_pass_keeps_its_new_vertices_and_settles(rmk_test *t)
{
    static uint8_t was_live[FX_MAX_V];
    rmk_arena a;
    rmk_mesh2 m;
    rmk_density_options o;
    dn_ramp ramp;
    unsigned pass;
    unsigned passes_done = 0u;
    if (!RMK_CHECK_INT(t, dn_square(&a, &m, 6u, FX_MAX_V, 2u * FX_MAX_V), RMK_OK)) {
        return;
    }
    dn_fill_h(&m, RMK_R(1.0));
    (void)rmk_density_defaults(&o);
    dn_ramp_init(&ramp, RMK_R(0.04), RMK_R(0.5), RMK_R(0.6)); /* fine at c, coarse far */
    o.size.fn = dn_ramp_h;
    o.size.ctx = &ramp;
    for (pass = 0u; pass < 20u; pass++) {
        rmk_density_report r;
        size_t v;
        size_t created = 0u;
        size_t n0 = m.nv;
        for (v = 0u; v < m.nv; v++) {
            was_live[v] = rmk_mesh2_vertex_live(&m, (rmk_index)v) ? 1u : 0u;
        }
        if (!RMK_CHECK_INT(t, rmk_density_pass(&m, &a, &o, &r), RMK_OK) ||
            !RMK_CHECK_INT(t, rmk_mesh2_check(&m, NULL), RMK_OK)) {
            return;
        }
        for (v = 0u; v < m.nv; v++) {
            bool before = v < n0 && was_live[v] != 0u;
            created += (!before && rmk_mesh2_vertex_live(&m, (rmk_index)v)) ? 1u : 0u;
        }
        RMK_CHECK_INT(t, created, r.splits);
        RMK_CHECK(t, r.done);
        RMK_CHECK(t, dn_corners_alive(&m, 6u));
        if (r.splits == 0u && r.collapses == 0u) {
            break;
        }
        passes_done++;
    }
    RMK_CHECK(t, passes_done >= 3u && passes_done <= 10u);
    {
        uint32_t h = dn_hash(&m);
        rmk_density_report r;
        RMK_CHECK_INT(t, rmk_density_pass(&m, &a, &o, &r), RMK_OK);
        RMK_CHECK_INT(t, r.splits + r.collapses, 0);
        RMK_CHECK_INT(t, dn_hash(&m), h);
    }
}

/* A fine grid against a coarse field only collapses, and no collapse makes
 * an edge longer than alpha h. */
static void test_coarsening_collapses_without_long_edges(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_density_options o;
    rmk_density_stats s;
    rmk_density_report r;
    size_t t0;
    unsigned n = t->quick ? 8u : 16u;
    unsigned passes;
    if (!RMK_CHECK_INT(t, dn_square(&a, &m, n, FX_MAX_V, FX_MAX_T), RMK_OK)) {
        return;
    }
    dn_fill_h(&m, RMK_R(0.3));
    t0 = dn_live_triangles(&m);
    (void)rmk_density_defaults(&o);
    RMK_CHECK_INT(t, rmk_density_pass(&m, &a, &o, &r), RMK_OK);
    RMK_CHECK_INT(t, r.splits, 0);
    RMK_CHECK(t, r.collapses > 0u);
    RMK_CHECK_INT(t, rmk_density_measure(&m, &o, &s), RMK_OK);
    RMK_CHECK_INT(t, s.long_edges, 0);
    passes = dn_settle(t, &m, &a, &o, 20u, &r);
    RMK_CHECK(t, passes <= 3u);
    RMK_CHECK_INT(t, rmk_density_measure(&m, &o, &s), RMK_OK);
    RMK_CHECK_INT(t, s.long_edges, 0);
    /* Measured: 2 of 73 edges short on 16 x 16 (44 triangles left of 512),
     * 3 of 51 on 8 x 8: what stays short touches a corner or is a chord. */
    RMK_CHECK(t, s.short_edges * 10u <= s.edges);
    RMK_CHECK(t, dn_live_triangles(&m) * 4u < t0);
    RMK_CHECK(t, dn_corners_alive(&m, n));
}

/* The convergence case: a 4 x 4 grid of the unit square and
 * h = min(0.25, 0.0025 + g |x - c|), 100 times finer at c. Measured
 * (docs/density.md): g = 0.3 settles after 9 passes with 99.7 % of the
 * edges in [beta, alpha] h; g = 0.1 (host only) after 9 passes, 99.96 %. */
static void dn_converge(rmk_test *t, rmk_real g, size_t max_t, size_t want_tris_min,
                        size_t want_tris_max, const char *bits)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_density_options o;
    rmk_density_stats s;
    rmk_density_report r;
    dn_ramp ramp;
    unsigned passes;
    size_t v;
    size_t tris;
    if (!RMK_CHECK_INT(t, dn_square(&a, &m, 4u, max_t / 2u + 2u, max_t), RMK_OK)) {
        return;
    }
    dn_ramp_init(&ramp, RMK_R(0.0025), g, RMK_R(0.25));
    (void)rmk_density_defaults(&o);
    o.size.fn = dn_ramp_h;
    o.size.ctx = &ramp;
    for (v = 0u; v < m.nv; v++) {
        m.h[v] = dn_ramp_h(&m.xy[2u * v], &ramp);
    }
    passes = dn_settle(t, &m, &a, &o, 30u, &r);
    RMK_CHECK(t, passes <= 11u);
    RMK_CHECK(t, !r.capacity_full);
    RMK_CHECK_INT(t, rmk_density_measure(&m, &o, &s), RMK_OK);
    RMK_CHECK(t, s.long_edges == 0u);
    RMK_CHECK(t, (s.short_edges + s.long_edges) * 100u <= s.edges); /* >= 99 % in range */
    RMK_CHECK(t, s.min_ratio >= RMK_R(0.25) && s.max_ratio <= o.alpha);
    tris = dn_live_triangles(&m);
    RMK_CHECK(t, tris >= want_tris_min && tris <= want_tris_max);
    RMK_CHECK(t, dn_corners_alive(&m, 4u));
    /* Every boundary vertex is still on the square's boundary. */
    for (v = 0u; v < m.nv; v++) {
        if (rmk_mesh2_vertex_live(&m, (rmk_index)v) && (m.vflag[v] & RMK_VF_BOUNDARY) != 0u) {
            rmk_real x = m.xy[2u * v];
            rmk_real y = m.xy[2u * v + 1u];
            RMK_CHECK(t, x == RMK_R(0.0) || x == RMK_R(1.0) || y == RMK_R(0.0) || y == RMK_R(1.0));
        }
    }
    /* New vertices got the field's value at their position. */
    for (v = 25u; v < m.nv; v++) {
        if (rmk_mesh2_vertex_live(&m, (rmk_index)v)) {
            RMK_CHECK(t, m.h[v] == dn_ramp_h(&m.xy[2u * v], &ramp));
        }
    }
    if (bits != NULL) {
        rmk_test_bits(bits, dn_hash(&m));
    }
}

static void test_graded_field_converges_in_few_passes(rmk_test *t)
{
    dn_converge(t, RMK_R(0.3), 1500u, 450u, 800u, "density_converge");
    if (!t->quick) {
        dn_converge(t, RMK_R(0.1), 6000u, 3000u, 4500u, NULL);
    }
}

/* Every triangle (and vertex) capacity from the start to what the
 * unbounded run needs: every run ends valid, a full mesh is reported, and
 * from the needed capacity on the result is the unbounded one. */
static void test_every_capacity_ends_valid_and_reports_full(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_density_options o;
    rmk_density_report r;
    dn_ramp ramp;
    uint32_t want;
    size_t need_t;
    size_t need_v;
    size_t c;
    unsigned kind;
    size_t step = t->quick ? 7u : 1u;
    (void)rmk_density_defaults(&o);
    dn_ramp_init(&ramp, RMK_R(0.01), RMK_R(0.3), RMK_R(0.25));
    o.size.fn = dn_ramp_h;
    o.size.ctx = &ramp;
    if (!RMK_CHECK_INT(t, dn_square(&a, &m, 4u, 1000u, 2000u), RMK_OK)) {
        return;
    }
    dn_fill_h(&m, RMK_R(0.1));
    RMK_CHECK(t, dn_settle(t, &m, &a, &o, 30u, &r) <= 12u);
    want = dn_hash(&m);
    need_t = m.nt;
    need_v = m.nv;
    RMK_CHECK(t, need_t > 100u);
    for (kind = 0u; kind < 2u; kind++) { /* triangles limited, then vertices */
        size_t lo = kind == 0u ? 32u : 25u;
        size_t hi = kind == 0u ? need_t : need_v;
        for (c = lo; c <= hi + step; c += step) {
            size_t max_t = kind == 0u ? c : 2000u;
            size_t max_v = kind == 0u ? 1000u : c;
            unsigned p;
            bool full = false;
            if (!RMK_CHECK_INT(t, dn_square(&a, &m, 4u, max_v, max_t), RMK_OK)) {
                return;
            }
            dn_fill_h(&m, RMK_R(0.1));
            for (p = 0u; p < 40u; p++) { /* the loop ends: asserted below */
                if (!RMK_CHECK_INT(t, rmk_density_pass(&m, &a, &o, &r), RMK_OK) ||
                    !RMK_CHECK_INT(t, rmk_mesh2_check(&m, NULL), RMK_OK)) {
                    return;
                }
                if (r.capacity_full) {
                    full = true;
                    RMK_CHECK(t, r.why[RMK_WHY_NO_TRIANGLE_SLOT] + r.why[RMK_WHY_NO_VERTEX_SLOT] == 1u);
                }
                if (r.splits == 0u && r.collapses == 0u) {
                    break;
                }
            }
            RMK_CHECK(t, p < 40u);
            RMK_CHECK(t, dn_corners_alive(&m, 4u));
            if (c >= hi) {
                RMK_CHECK(t, !full);
                RMK_CHECK_INT(t, dn_hash(&m), want);
            } else {
                RMK_CHECK(t, full);
            }
        }
    }
}

/* A small candidate list only delays work: every capacity from 1 reaches a
 * valid mesh that meets the field, and drops are reported. */
static void test_small_candidate_lists_still_converge(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_density_options o;
    rmk_density_report r;
    rmk_density_stats s;
    size_t cap;
    (void)rmk_density_defaults(&o);
    for (cap = 1u; cap <= 64u; cap = cap * 2u + (t->quick ? 5u : 1u)) {
        unsigned p;
        bool dropped = false;
        if (!RMK_CHECK_INT(t, dn_square(&a, &m, 2u, 400u, 800u), RMK_OK)) {
            return;
        }
        dn_fill_h(&m, RMK_R(0.15));
        o.max_candidates = cap;
        for (p = 0u; p < 200u; p++) { /* settles: asserted below */
            if (!RMK_CHECK_INT(t, rmk_density_pass(&m, &a, &o, &r), RMK_OK) ||
                !RMK_CHECK_INT(t, rmk_mesh2_check(&m, NULL), RMK_OK)) {
                return;
            }
            RMK_CHECK(t, r.split_candidates <= cap && r.collapse_candidates <= cap);
            dropped = dropped || r.dropped > 0u;
            if (r.splits == 0u && r.collapses == 0u) {
                break;
            }
        }
        RMK_CHECK(t, p < 200u);
        RMK_CHECK(t, dropped || cap >= 16u); /* the 2 x 2 grid has 16 edges, all long */
        RMK_CHECK_INT(t, rmk_density_measure(&m, &o, &s), RMK_OK);
        RMK_CHECK_INT(t, s.long_edges, 0);
    }
}

/* Every work budget from 0 to what one pass needs: each step returns with
 * a valid mesh and at most `budget` visits (so operations), and the steps
 * together end exactly where one unbounded step does, for two passes. */
static void test_every_budget_resumes_to_the_same_result(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_density d;
    rmk_density_options o;
    rmk_density_report r;
    dn_ramp ramp;
    uint32_t want[2];
    size_t visits[2];
    size_t ops[2];
    size_t budget;
    unsigned pass;
    (void)rmk_density_defaults(&o);
    dn_ramp_init(&ramp, RMK_R(0.03), RMK_R(0.5), RMK_R(0.5));
    o.size.fn = dn_ramp_h;
    o.size.ctx = &ramp;
    /* The unbounded reference. */
    if (!RMK_CHECK_INT(t, dn_square(&a, &m, 10u, 600u, 1200u), RMK_OK)) {
        return;
    }
    dn_fill_h(&m, RMK_R(0.1));
    for (pass = 0u; pass < 2u; pass++) {
        RMK_CHECK_INT(t, rmk_density_pass(&m, &a, &o, &r), RMK_OK);
        want[pass] = dn_hash(&m);
        visits[pass] = r.visited;
        ops[pass] = r.splits + r.collapses;
        if (pass == 0u) {
            RMK_CHECK(t, r.splits > 0u && r.collapses > 0u); /* both phases are exercised */
        }
    }
    for (budget = 0u; budget <= visits[0] + 1u; budget += (t->quick ? 9u : 1u)) {
        if (!RMK_CHECK_INT(t, dn_square(&a, &m, 10u, 600u, 1200u), RMK_OK)) {
            return;
        }
        dn_fill_h(&m, RMK_R(0.1));
        for (pass = 0u; pass < 2u; pass++) {
            size_t calls = 0u;
            size_t before_visits = 0u;
            size_t before_ops = 0u;
            int st;
            uint32_t h_before = dn_hash(&m);
            if (!RMK_CHECK_INT(t, rmk_density_begin(&d, &m, &a, &o), RMK_OK)) {
                return;
            }
            if (budget == 0u) {
                RMK_CHECK_INT(t, rmk_density_step(&d, 0u, &r), RMK_E_BUDGET);
                RMK_CHECK_INT(t, r.visited, 0);
                RMK_CHECK_INT(t, dn_hash(&m), h_before);
                RMK_CHECK_INT(t, rmk_density_end(&d, &a), RMK_OK);
                break;
            }
            do { /* at most visits / budget + 2 calls: asserted */
                st = rmk_density_step(&d, budget, &r);
                RMK_CHECK(t, st == RMK_OK || st == RMK_E_BUDGET);
                RMK_CHECK(t, r.visited - before_visits <= budget);
                RMK_CHECK(t, r.splits + r.collapses - before_ops <= budget);
                RMK_CHECK_INT(t, rmk_mesh2_check(&m, NULL), RMK_OK);
                before_visits = r.visited;
                before_ops = r.splits + r.collapses;
                calls++;
            } while (st == RMK_E_BUDGET && calls <= visits[pass] + 3u);
            RMK_CHECK_INT(t, st, RMK_OK);
            RMK_CHECK(t, r.done);
            RMK_CHECK_INT(t, r.visited, visits[pass]);
            RMK_CHECK_INT(t, r.splits + r.collapses, ops[pass]);
            RMK_CHECK_INT(t, dn_hash(&m), want[pass]);
            RMK_CHECK_INT(t, rmk_density_end(&d, &a), RMK_OK);
        }
        /* The one-call form with the same budget stops within it. */
        if (budget > 0u && budget < visits[0]) {
            if (!RMK_CHECK_INT(t, dn_square(&a, &m, 10u, 600u, 1200u), RMK_OK)) {
                return;
            }
            dn_fill_h(&m, RMK_R(0.1));
            o.max_visits = budget;
            RMK_CHECK_INT(t, rmk_density_pass(&m, &a, &o, &r), RMK_E_BUDGET);
            RMK_CHECK_INT(t, r.visited, budget);
            RMK_CHECK(t, !r.done);
            RMK_CHECK_INT(t, rmk_mesh2_check(&m, NULL), RMK_OK);
            o.max_visits = 0u;
        }
    }
}

/* Boundary split vertices go onto the domain given as an sdf (a disc from
 * an octagon fan), and stay there. */
typedef struct dn_circle { rmk_real r; } dn_circle;

static rmk_real dn_circle_phi(const rmk_real p[2], void *ctx)
{
    const dn_circle *c = (const dn_circle *)ctx;
    return rmk_sqrt(p[0] * p[0] + p[1] * p[1]) - c->r;
}

static void test_boundary_splits_land_on_the_sdf(rmk_test *t)
{
    /* cos/sin of k * 45 degrees */
    static const double cs[8][2] = { { 1.0, 0.0 }, { 0.70710678118654752, 0.70710678118654752 },
                                     { 0.0, 1.0 }, { -0.70710678118654752, 0.70710678118654752 },
                                     { -1.0, 0.0 }, { -0.70710678118654752, -0.70710678118654752 },
                                     { 0.0, -1.0 }, { 0.70710678118654752, -0.70710678118654752 } };
    rmk_arena a;
    rmk_mesh2 m;
    rmk_sdf sdf;
    dn_circle circle;
    rmk_density_options o;
    rmk_density_report r;
    size_t k;
    size_t v;
    size_t nb = 0u;
    fx_a.nv = 9u;
    fx_a.nt = 8u;
    fx_a.xy[0] = RMK_R(0.0);
    fx_a.xy[1] = RMK_R(0.0);
    for (k = 0u; k < 8u; k++) {
        fx_a.xy[2u * (k + 1u)] = (rmk_real)cs[k][0];
        fx_a.xy[2u * (k + 1u) + 1u] = (rmk_real)cs[k][1];
        fx_a.tri[3u * k] = 0u;
        fx_a.tri[3u * k + 1u] = (rmk_index)(k + 1u);
        fx_a.tri[3u * k + 2u] = (rmk_index)((k + 1u) % 8u + 1u);
    }
    if (!RMK_CHECK_INT(t, fx_mesh_from(&a, &m, &fx_a, 400u, 800u), RMK_OK)) {
        return;
    }
    dn_fill_h(&m, RMK_R(0.25));
    circle.r = RMK_R(1.0);
    sdf.phi = dn_circle_phi;
    sdf.ctx = &circle;
    (void)rmk_density_defaults(&o);
    o.sdf = &sdf;
    RMK_CHECK(t, dn_settle(t, &m, &a, &o, 20u, &r) <= 8u);
    for (v = 0u; v < m.nv; v++) {
        if (rmk_mesh2_vertex_live(&m, (rmk_index)v) && (m.vflag[v] & RMK_VF_BOUNDARY) != 0u) {
            rmk_real phi = dn_circle_phi(&m.xy[2u * v], &circle);
            nb++;
            RMK_CHECK(t, rmk_abs(phi) <= RMK_R(1e-5));
        }
    }
    RMK_CHECK(t, nb >= 16u); /* 2 pi / (1.5 * 0.25) boundary edges at least */
}

/* A size function that goes bad mid-pass: the step reports it, the pass
 * ends, the mesh is valid and the operations done so far are counted. */
static void test_bad_size_function_ends_the_pass_with_a_valid_mesh(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_density_options o;
    rmk_density_report r;
    dn_ramp ramp;
    uint32_t h0;
    size_t used;
    (void)rmk_density_defaults(&o);
    dn_ramp_init(&ramp, RMK_R(0.05), RMK_R(0.3), RMK_R(0.25));
    o.size.fn = dn_ramp_h;
    o.size.ctx = &ramp;
    if (!RMK_CHECK_INT(t, dn_square(&a, &m, 4u, 400u, 800u), RMK_OK)) {
        return;
    }
    dn_fill_h(&m, RMK_R(0.1));
    h0 = fx_mesh_hash(&m);
    used = rmk_arena_used(&a);
    ramp.bad_after = 3u; /* during the first list: nothing is changed */
    RMK_CHECK_INT(t, rmk_density_pass(&m, &a, &o, &r), RMK_E_NONFINITE);
    RMK_CHECK_INT(t, fx_mesh_hash(&m), h0);
    RMK_CHECK_INT(t, rmk_arena_used(&a), used);
    /* The listing evaluates the size once per edge (56) and once more per
     * split candidate, which it then places (build_list in rmk_density.c);
     * a pass that is only begun changes nothing. */
    ramp.calls = 0u;
    ramp.bad_after = 0u;
    {
        rmk_density d;
        size_t listed;
        if (!RMK_CHECK_INT(t, rmk_density_begin(&d, &m, &a, &o), RMK_OK)) {
            return;
        }
        listed = d.report.split_candidates;
        RMK_CHECK(t, listed > 2u);
        RMK_CHECK_INT(t, ramp.calls, 56u + listed);
        RMK_CHECK_INT(t, rmk_density_end(&d, &a), RMK_OK);
        RMK_CHECK_INT(t, fx_mesh_hash(&m), h0);
        ramp.bad_after = (unsigned)(56u + listed + 3u); /* the third split fails */
    }
    ramp.calls = 0u;
    RMK_CHECK_INT(t, rmk_density_pass(&m, &a, &o, &r), RMK_E_NONFINITE);
    RMK_CHECK_INT(t, r.splits, 2);
    RMK_CHECK(t, !r.done);
    RMK_CHECK_INT(t, rmk_mesh2_check(&m, NULL), RMK_OK);
    RMK_CHECK_INT(t, rmk_arena_used(&a), used);
}

/* The measure on the unit square of two triangles with h = 1: four sides
 * of ratio 1 and a diagonal of sqrt 2, all within [0.5, 1.5]. */
static void test_measure_counts_against_the_thresholds(rmk_test *t)
{
    rmk_arena a;
    rmk_mesh2 m;
    rmk_density_options o;
    rmk_density_stats s;
    if (!RMK_CHECK_INT(t, dn_square(&a, &m, 1u, 4u, 2u), RMK_OK)) {
        return;
    }
    dn_fill_h(&m, RMK_R(1.0));
    (void)rmk_density_defaults(&o);
    RMK_CHECK_INT(t, rmk_density_measure(&m, &o, &s), RMK_OK);
    RMK_CHECK_INT(t, s.edges, 5);
    RMK_CHECK_INT(t, s.short_edges, 0);
    RMK_CHECK_INT(t, s.long_edges, 0);
    RMK_CHECK(t, s.min_ratio == RMK_R(1.0));
    RMK_CHECK_NEAR(t, s.max_ratio, 1.41421356, 1e-6);
    dn_fill_h(&m, RMK_R(0.9)); /* the diagonal becomes long (1.414 > 1.35) */
    RMK_CHECK_INT(t, rmk_density_measure(&m, &o, &s), RMK_OK);
    RMK_CHECK_INT(t, s.long_edges, 1);
    dn_fill_h(&m, RMK_R(2.5)); /* the sides become short (1 < 1.25) */
    RMK_CHECK_INT(t, rmk_density_measure(&m, &o, &s), RMK_OK);
    RMK_CHECK_INT(t, s.short_edges, 4);
    RMK_CHECK_INT(t, s.long_edges, 0);
}

void suite_density(rmk_test *t)
{
    RMK_TEST_RUN(t, test_bad_options_and_sizes_change_nothing);
    RMK_TEST_RUN(t, test_arena_takes_the_documented_bytes_and_no_more);
    RMK_TEST_RUN(t, test_longest_relative_edge_is_split_first);
    RMK_TEST_RUN(t, test_pass_keeps_its_new_vertices_and_settles);
    RMK_TEST_RUN(t, test_coarsening_collapses_without_long_edges);
    RMK_TEST_RUN(t, test_graded_field_converges_in_few_passes);
    RMK_TEST_RUN(t, test_every_capacity_ends_valid_and_reports_full);
    RMK_TEST_RUN(t, test_small_candidate_lists_still_converge);
    RMK_TEST_RUN(t, test_every_budget_resumes_to_the_same_result);
    RMK_TEST_RUN(t, test_boundary_splits_land_on_the_sdf);
    RMK_TEST_RUN(t, test_bad_size_function_ends_the_pass_with_a_valid_mesh);
    RMK_TEST_RUN(t, test_measure_counts_against_the_thresholds);
}
