/* test_ops_random.c - long seeded random sequences of split, collapse and
 * flip on random edges of several meshes, with the full invariant checker
 * after every change and a byte-for-byte comparison with a snapshot after
 * every refusal (a copy is cheaper than fx_mesh_hash on every operation). */
#include "fixtures.h"
#include "rmk_ops.h"

static rmk_arena arena;
static rmk_mesh2 mesh;
static rmk_mesh2 shadow; /* same capacities as mesh, taken from the arena after it */

/* shadow := mesh, every array over its whole capacity. */
static void snapshot(void)
{
    size_t i;
    shadow.nv = mesh.nv;
    shadow.nt = mesh.nt;
    shadow.free_vertex = mesh.free_vertex;
    shadow.free_triangle = mesh.free_triangle;
    for (i = 0u; i < (size_t)mesh.max_vertices; i++) {
        shadow.xy[2u * i] = mesh.xy[2u * i];
        shadow.xy[2u * i + 1u] = mesh.xy[2u * i + 1u];
        shadow.h[i] = mesh.h[i];
        shadow.vtri[i] = mesh.vtri[i];
        shadow.vflag[i] = mesh.vflag[i];
    }
    for (i = 0u; i < 3u * (size_t)mesh.max_triangles; i++) {
        shadow.tri[i] = mesh.tri[i];
        shadow.adj[i] = mesh.adj[i];
    }
}

/* Is mesh byte for byte the snapshot? (Reals compared by bits, through
 * the same copy loop: a copy of a NaN would also be a NaN pattern.) */
static int unchanged(void)
{
    size_t i;
    int same = mesh.nv == shadow.nv && mesh.nt == shadow.nt &&
               mesh.free_vertex == shadow.free_vertex && mesh.free_triangle == shadow.free_triangle;
    const unsigned char *a = (const unsigned char *)mesh.xy;
    const unsigned char *b = (const unsigned char *)shadow.xy;
    for (i = 0u; i < 2u * (size_t)mesh.max_vertices * sizeof(rmk_real); i++) {
        same &= a[i] == b[i];
    }
    a = (const unsigned char *)mesh.h;
    b = (const unsigned char *)shadow.h;
    for (i = 0u; i < (size_t)mesh.max_vertices * sizeof(rmk_real); i++) {
        same &= a[i] == b[i];
    }
    for (i = 0u; i < (size_t)mesh.max_vertices; i++) {
        same &= mesh.vtri[i] == shadow.vtri[i] && mesh.vflag[i] == shadow.vflag[i];
    }
    for (i = 0u; i < 3u * (size_t)mesh.max_triangles; i++) {
        same &= mesh.tri[i] == shadow.tri[i] && mesh.adj[i] == shadow.adj[i];
    }
    return same;
}

enum { OP_SPLIT = 0, OP_COLLAPSE = 1, OP_FLIP = 2, OP_KINDS = 3 };
static const char *const op_name[OP_KINDS] = { "split", "collapse", "flip" };

typedef struct op_stats {
    uint32_t ok[OP_KINDS];
    uint32_t refused[OP_KINDS];  /* RMK_E_REFUSED, and flip_if's "not flipped" */
    uint32_t full[OP_KINDS];     /* RMK_E_CAPACITY */
    uint32_t why[RMK_WHY_NOT_WANTED + 1];
    uint32_t max_live_t;
    uint32_t min_live_t;
    size_t live_t;               /* live triangles as the operations say */
} op_stats;

typedef struct scenario {
    const char *name;
    uint32_t seed;
    unsigned ops;
    const rmk_sdf *sdf;
    int square;      /* boundary is the rectangle [0, nx] x [0, ny] */
    unsigned nx, ny; /* for square */
    rmk_real radius; /* for the disc */
} scenario;

static rmk_real disc_phi(const rmk_real p[2], void *ctx)
{
    rmk_real r = *(const rmk_real *)ctx;
    return rmk_sqrt(p[0] * p[0] + p[1] * p[1]) - r;
}

/* Signed distance to a rectangle [0, w] x [0, h] from inside (exact there),
 * an upper bound outside: enough for the projection of points near a side. */
static rmk_real box_phi(const rmk_real p[2], void *ctx)
{
    const rmk_real *wh = (const rmk_real *)ctx;
    rmk_real d = -p[0];
    d = rmk_max(d, p[0] - wh[0]);
    d = rmk_max(d, -p[1]);
    d = rmk_max(d, p[1] - wh[1]);
    return d;
}

/* A disc of radius R: centre, then rings k = 1..R of 6k vertices, the
 * hexagonal lattice pushed out onto the circles of radius k; 6 R^2
 * triangles, all counter-clockwise. */
static void build_disc(fx_arrays *a, unsigned R)
{
    static const double cx[7] = { 1.0, 0.5, -0.5, -1.0, -0.5, 0.5, 1.0 };
    static const double cy[7] = { 0.0, 0.86602540378443865, 0.86602540378443865, 0.0,
                                  -0.86602540378443865, -0.86602540378443865, 0.0 };
    unsigned k;
    size_t nt = 0u;
    a->xy[0] = RMK_R(0.0);
    a->xy[1] = RMK_R(0.0);
    for (k = 1u; k <= R; k++) {
        size_t base = 1u + 3u * (size_t)k * (k - 1u);
        size_t inner = (k == 1u) ? 0u : 1u + 3u * (size_t)(k - 1u) * (k - 2u);
        unsigned s;
        for (s = 0u; s < 6u; s++) {
            unsigned i;
            for (i = 0u; i < k; i++) {
                size_t v = base + (size_t)s * k + i;
                double x = k * cx[s] + i * (cx[s + 1u] - cx[s]);
                double y = k * cy[s] + i * (cy[s + 1u] - cy[s]);
                double r = rmk_sqrtd(x * x + y * y);
                a->xy[2u * v] = (rmk_real)(x * k / r);
                a->xy[2u * v + 1u] = (rmk_real)(y * k / r);
            }
            for (i = 0u; i < k; i++) { /* k "up" and k - 1 "down" triangles per sector */
                rmk_index in_i = (rmk_index)((k == 1u) ? 0u : inner + ((size_t)s * (k - 1u) + i) % (6u * (k - 1u)));
                rmk_index out_i = (rmk_index)(base + ((size_t)s * k + i) % (6u * k));
                rmk_index out_n = (rmk_index)(base + ((size_t)s * k + i + 1u) % (6u * k));
                a->tri[3u * nt] = in_i;
                a->tri[3u * nt + 1u] = out_i;
                a->tri[3u * nt + 2u] = out_n;
                nt++;
                if (i + 1u < k) {
                    rmk_index in_n = (rmk_index)(inner + ((size_t)s * (k - 1u) + i + 1u) % (6u * (k - 1u)));
                    a->tri[3u * nt] = in_i;
                    a->tri[3u * nt + 1u] = out_n;
                    a->tri[3u * nt + 2u] = in_n;
                    nt++;
                }
            }
        }
    }
    a->nv = 1u + 3u * (size_t)R * (R + 1u);
    a->nt = nt;
}

static rmk_index random_edge(rmk_rng *rng)
{
    unsigned k;
    size_t t;
    for (k = 0u; k < 64u; k++) {
        t = rmk_rng_below(rng, (uint32_t)mesh.nt);
        if (rmk_mesh2_triangle_live(&mesh, (rmk_index)t)) {
            return (rmk_index)(3u * t + rmk_rng_below(rng, 3u));
        }
    }
    for (t = 0u; t < (size_t)mesh.nt; t++) { /* the mesh always keeps a triangle */
        if (rmk_mesh2_triangle_live(&mesh, (rmk_index)t)) {
            break;
        }
    }
    return (rmk_index)(3u * t);
}

static size_t free_list_length(rmk_index head, int triangles)
{
    size_t n = 0u;
    while (head != RMK_NONE && n <= (size_t)mesh.nt + (size_t)mesh.nv) { /* bounded by the slots */
        n++;
        head = triangles ? mesh.adj[3u * (size_t)head] : mesh.vtri[head];
    }
    return n;
}

static void count_live(size_t *lv, size_t *lt, size_t *boundary_half_edges)
{
    size_t i;
    *lv = 0u;
    *lt = 0u;
    *boundary_half_edges = 0u;
    for (i = 0u; i < (size_t)mesh.nv; i++) {
        *lv += rmk_mesh2_vertex_live(&mesh, (rmk_index)i) ? 1u : 0u;
    }
    for (i = 0u; i < (size_t)mesh.nt; i++) {
        unsigned k;
        if (!rmk_mesh2_triangle_live(&mesh, (rmk_index)i)) continue;
        (*lt)++;
        for (k = 0u; k < 3u; k++) {
            *boundary_half_edges += mesh.adj[3u * i + k] == RMK_NONE ? 1u : 0u;
        }
    }
}

static void print_stats(const scenario *sc, const op_stats *s, size_t lv, size_t lt)
{
    unsigned k;
    rmk_test_puts("    ");
    rmk_test_puts(sc->name);
    rmk_test_puts(": ");
    rmk_test_putu(sc->ops);
    rmk_test_puts(" ops;");
    for (k = 0u; k < OP_KINDS; k++) {
        rmk_test_puts(" ");
        rmk_test_puts(op_name[k]);
        rmk_test_puts(" ");
        rmk_test_putu(s->ok[k]);
        rmk_test_puts(" ok/");
        rmk_test_putu(s->refused[k]);
        rmk_test_puts(" refused/");
        rmk_test_putu(s->full[k]);
        rmk_test_puts(" full;");
    }
    rmk_test_puts(" live triangles ");
    rmk_test_putu(s->min_live_t);
    rmk_test_puts("..");
    rmk_test_putu(s->max_live_t);
    rmk_test_puts(", end V=");
    rmk_test_putu(lv);
    rmk_test_puts(" F=");
    rmk_test_putu(lt);
    rmk_test_puts("\n    reasons:");
    for (k = 1u; k <= (unsigned)RMK_WHY_NOT_WANTED; k++) {
        if (s->why[k] != 0u) {
            rmk_test_puts(" ");
            rmk_test_puts(rmk_op_why_str((rmk_op_why)k));
            rmk_test_puts(" ");
            rmk_test_putu(s->why[k]);
            rmk_test_puts(";");
        }
    }
    rmk_test_puts("\n");
}

/* Runs the scenario on `mesh` (already loaded, flags set). Returns 0 after
 * the first broken property. */
static int run(rmk_test *t, const scenario *sc, op_stats *s)
{
    rmk_rng rng;
    unsigned op;
    size_t lv;
    size_t lb;
    size_t live_t;
    rmk_mesh2_check_report rep;
    rmk_rng_seed(&rng, sc->seed);
    count_live(&lv, &live_t, &lb);
    s->max_live_t = (uint32_t)live_t;
    s->min_live_t = (uint32_t)live_t;
    for (op = 0u; op < sc->ops; op++) {
        /* Phases of 2500 ops: growing (50% splits, 20% collapses), shrinking
         * (10% splits, 60% collapses); 30% flips. */
        int grow = ((op / 2500u) % 2u) == 0u;
        uint32_t r = rmk_rng_below(&rng, 100u);
        int kind = r < (grow ? 50u : 10u) ? OP_SPLIT : r < 70u ? OP_COLLAPSE : OP_FLIP;
        rmk_index e = random_edge(&rng);
        bool boundary_edge = mesh.adj[e] == RMK_NONE;
        snapshot();
        rmk_op_why why = RMK_WHY_ARG;
        int st;
        int changed;
        if (kind == OP_SPLIT) {
            rmk_index v = RMK_NONE;
            st = rmk_mesh2_split(&mesh, e, sc->sdf, &v, &why);
            changed = (st == RMK_OK);
            if (changed) {
                live_t += boundary_edge ? 1u : 2u;
                if (!RMK_CHECK(t, v < mesh.nv && rmk_mesh2_vertex_live(&mesh, v)) ||
                    !RMK_CHECK(t, ((mesh.vflag[v] & RMK_VF_BOUNDARY) != 0u) == boundary_edge)) {
                    return 0;
                }
            } else if (st == RMK_E_CAPACITY) {
                /* Refused as full only when it is full. */
                size_t need = boundary_edge ? 1u : 2u;
                size_t tri_room = free_list_length(mesh.free_triangle, 1) +
                                  ((size_t)mesh.max_triangles - (size_t)mesh.nt);
                int vfull = mesh.free_vertex == RMK_NONE && mesh.nv == mesh.max_vertices;
                if (!RMK_CHECK(t, vfull || tri_room < need)) return 0;
            }
        } else if (kind == OP_COLLAPSE) {
            rmk_collapse_dir dir = (rmk_collapse_dir)rmk_rng_below(&rng, 3u);
            rmk_index kept = RMK_NONE;
            st = rmk_mesh2_collapse(&mesh, e, dir, &kept, &why);
            changed = (st == RMK_OK);
            if (changed) {
                live_t -= boundary_edge ? 1u : 2u;
                if (!RMK_CHECK(t, rmk_mesh2_vertex_live(&mesh, kept))) return 0;
            }
        } else {
            uint32_t how = rmk_rng_below(&rng, 3u);
            bool flipped = false;
            if (how == 0u) {
                st = rmk_mesh2_flip(&mesh, e, &why);
                flipped = (st == RMK_OK);
            } else {
                st = rmk_mesh2_flip_if(&mesh, e, how == 1u ? RMK_FLIP_DELAUNAY : RMK_FLIP_QUALITY,
                                       RMK_R(0.02), &flipped, &why);
                if (!RMK_CHECK_INT(t, st, RMK_OK)) return 0;
                if (!flipped) {
                    st = RMK_E_REFUSED; /* counted as a refusal below */
                }
            }
            changed = flipped;
        }
        s->why[why]++;
        if (changed) {
            s->ok[kind]++;
            if (rmk_mesh2_check(&mesh, &rep) != RMK_OK) {
                RMK_CHECK(t, 0 == 1);
                rmk_test_puts("    after op ");
                rmk_test_putu(op);
                rmk_test_puts(" (");
                rmk_test_puts(op_name[kind]);
                rmk_test_puts("): ");
                rmk_test_puts(rmk_mesh2_fault_str(rep.fault));
                rmk_test_puts(" at ");
                rmk_test_putu(rep.where);
                rmk_test_puts("\n");
                return 0;
            }
        } else {
            if (st == RMK_E_CAPACITY) {
                s->full[kind]++;
            } else if (!RMK_CHECK_INT(t, st, RMK_E_REFUSED)) {
                return 0;
            } else {
                s->refused[kind]++;
            }
            if (!RMK_CHECK(t, unchanged())) return 0;
        }
        if (live_t > s->max_live_t) s->max_live_t = (uint32_t)live_t;
        if (live_t < s->min_live_t) s->min_live_t = (uint32_t)live_t;
    }
    s->live_t = live_t;
    return 1;
}

/* The end state: counts as tracked, Euler's formula for a disc, corners and
 * fixed vertices in place, every boundary vertex on the domain's boundary. */
static void check_end(rmk_test *t, const scenario *sc, const op_stats *s, const fx_arrays *start,
                      size_t nv0)
{
    size_t lv;
    size_t lt;
    size_t lb;
    size_t v;
    uint32_t k;
    int64_t euler;
    count_live(&lv, &lt, &lb);
    /* V - E + F = 1 with E = (3F + B) / 2. */
    RMK_CHECK_INT(t, (3u * lt + lb) % 2u, 0);
    euler = (int64_t)lv - (int64_t)((3u * lt + lb) / 2u) + (int64_t)lt;
    RMK_CHECK_INT(t, euler, 1);
    RMK_CHECK_INT(t, lt, s->live_t);
    RMK_CHECK_INT(t, lv, nv0 + s->ok[OP_SPLIT] - s->ok[OP_COLLAPSE]);
    for (v = 0u; v < (size_t)mesh.nv; v++) {
        uint8_t f = mesh.vflag[v];
        const rmk_real *p = &mesh.xy[2u * v];
        if ((f & RMK_VF_DELETED) != 0u) continue;
        if ((f & (RMK_VF_CORNER | RMK_VF_FIXED)) != 0u && v < start->nv) {
            RMK_CHECK(t, p[0] == start->xy[2u * v] && p[1] == start->xy[2u * v + 1u]);
        }
        if ((f & RMK_VF_BOUNDARY) != 0u) {
            if (sc->square) {
                RMK_CHECK(t, p[0] == RMK_R(0.0) || p[1] == RMK_R(0.0) || p[0] == (rmk_real)sc->nx ||
                             p[1] == (rmk_real)sc->ny);
            } else {
                RMK_CHECK_NEAR(t, disc_phi(p, (void *)&sc->radius), 0.0, 1e-4 * sc->radius);
            }
        }
    }
    /* Nothing passed vacuously. */
    for (k = 0u; k < OP_KINDS; k++) {
        RMK_CHECK(t, s->ok[k] >= sc->ops / 40u);
        RMK_CHECK(t, s->refused[k] > 0u);
    }
    RMK_CHECK(t, s->full[OP_SPLIT] > 0u);
}

/* Common driver: `mesh` is loaded from fx_b; flags the corners (square)
 * and a few interior vertices as fixed, sets h, runs, checks. */
static void drive(rmk_test *t, const scenario *sc)
{
    op_stats s;
    size_t v;
    size_t nfixed = 0u;
    size_t lv;
    size_t lt;
    size_t lb;
    unsigned k;
    uint8_t flags_before[FX_MAX_V];
    for (k = 0u; k < OP_KINDS; k++) {
        s.ok[k] = 0u;
        s.refused[k] = 0u;
        s.full[k] = 0u;
    }
    for (k = 0u; k <= (unsigned)RMK_WHY_NOT_WANTED; k++) {
        s.why[k] = 0u;
    }
    for (v = 0u; v < (size_t)mesh.nv; v++) {
        const rmk_real *p = &mesh.xy[2u * v];
        mesh.h[v] = RMK_R(1.0) + RMK_R(0.01) * p[0];
        if (sc->square && (p[0] == RMK_R(0.0) || p[0] == (rmk_real)sc->nx) &&
            (p[1] == RMK_R(0.0) || p[1] == (rmk_real)sc->ny)) {
            mesh.vflag[v] |= RMK_VF_CORNER;
        }
        if ((mesh.vflag[v] & RMK_VF_BOUNDARY) == 0u && v % 37u == 5u) {
            mesh.vflag[v] |= RMK_VF_FIXED;
            nfixed++;
        }
        flags_before[v] = mesh.vflag[v];
    }
    RMK_CHECK(t, nfixed > 0u);
    if (!RMK_CHECK_INT(t, rmk_mesh2_init(&shadow, &arena, mesh.max_vertices, mesh.max_triangles), RMK_OK)) return;
    count_live(&lv, &lt, &lb);
    if (!run(t, sc, &s)) {
        print_stats(sc, &s, 0u, 0u);
        return;
    }
    check_end(t, sc, &s, &fx_b, lv);
    for (v = 0u; v < fx_b.nv; v++) {
        if ((flags_before[v] & (RMK_VF_CORNER | RMK_VF_FIXED)) != 0u) {
            RMK_CHECK(t, mesh.vflag[v] == flags_before[v]); /* still there, same flags */
        }
    }
    count_live(&lv, &lt, &lb);
    print_stats(sc, &s, lv, lt);
}

static void test_random_ops_on_a_shuffled_jittered_grid(rmk_test *t)
{
    rmk_rng rng;
    scenario sc;
    unsigned n = t->quick ? 8u : 12u;
    rmk_rng_seed(&rng, 4242u);
    fx_grid(&fx_b, n, n);
    fx_jitter(&fx_b, n, n, &rng, 0.12);
    fx_shuffle(&fx_b, &rng);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&arena, &mesh, &fx_b, fx_b.nv + fx_b.nv / 3u, fx_b.nt + fx_b.nt / 3u), RMK_OK)) return;
    sc.name = "grid";
    sc.seed = 11u;
    sc.ops = t->quick ? 5000u : 100000u;
    sc.sdf = NULL;
    sc.square = 1;
    sc.nx = n;
    sc.ny = n;
    sc.radius = RMK_R(0.0);
    drive(t, &sc);
}

static void test_random_ops_on_a_wide_grid_with_a_box_distance(rmk_test *t)
{
    rmk_rng rng;
    scenario sc;
    rmk_sdf sdf;
    rmk_real wh[2];
    unsigned nx = t->quick ? 10u : 24u;
    unsigned ny = t->quick ? 6u : 14u;
    rmk_rng_seed(&rng, 99u);
    fx_grid(&fx_b, nx, ny);
    fx_jitter(&fx_b, nx, ny, &rng, 0.14);
    fx_shuffle(&fx_b, &rng);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&arena, &mesh, &fx_b, fx_b.nv + fx_b.nv / 4u, fx_b.nt + fx_b.nt / 4u), RMK_OK)) return;
    wh[0] = (rmk_real)nx;
    wh[1] = (rmk_real)ny;
    sdf.phi = box_phi;
    sdf.ctx = wh;
    sc.name = "wide grid";
    sc.seed = 12u;
    sc.ops = t->quick ? 5000u : 100000u;
    sc.sdf = &sdf;
    sc.square = 1;
    sc.nx = nx;
    sc.ny = ny;
    sc.radius = RMK_R(0.0);
    drive(t, &sc);
}

static void test_random_ops_on_a_disc_projecting_onto_the_circle(rmk_test *t)
{
    rmk_rng rng;
    scenario sc;
    rmk_sdf sdf;
    unsigned R = t->quick ? 5u : 10u;
    rmk_mesh2_import_info info;
    rmk_rng_seed(&rng, 7u);
    build_disc(&fx_b, R);
    fx_shuffle(&fx_b, &rng);
    if (!RMK_CHECK_INT(t, fx_mesh_from(&arena, &mesh, &fx_b, fx_b.nv + fx_b.nv / 3u, fx_b.nt + fx_b.nt / 3u), RMK_OK)) return;
    RMK_CHECK_INT(t, rmk_mesh2_import(&mesh, &arena, fx_b.xy, fx_b.nv, fx_b.tri, fx_b.nt, &info), RMK_OK);
    RMK_CHECK_INT(t, info.reoriented, 0);
    RMK_CHECK_INT(t, info.boundary_edges, 6u * R);
    sc.radius = (rmk_real)R;
    sdf.phi = disc_phi;
    sdf.ctx = &sc.radius;
    sc.name = "disc";
    sc.seed = 13u;
    sc.ops = t->quick ? 5000u : 100000u;
    sc.sdf = &sdf;
    sc.square = 0;
    sc.nx = 0u;
    sc.ny = 0u;
    drive(t, &sc);
}

void suite_ops_random(rmk_test *t)
{
    RMK_TEST_RUN(t, test_random_ops_on_a_shuffled_jittered_grid);
    RMK_TEST_RUN(t, test_random_ops_on_a_wide_grid_with_a_box_distance);
    RMK_TEST_RUN(t, test_random_ops_on_a_disc_projecting_onto_the_circle);
}
