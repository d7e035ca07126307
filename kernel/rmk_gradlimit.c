/*
 * rmk_gradlimit.c - the ordered gradient limiter; see rmk_gradlimit.h and
 * docs/gradlimit.md.
 *
 * State per vertex slot v (all in the caller's scratch arena):
 *   h[v]   the current value (starts at h0[v], only ever decreases);
 *   src[v] the vertex whose cone h0[src] + g |x - x_src| the value came
 *          from (src[v] = v at the start);
 *   pos[v] GL_STATIC while v is trial with h == h0 (in the static queue),
 *          its slot in the heap once lowered or re-opened, RMK_NONE when
 *          frozen.
 * Trial vertices are taken in the order (h, index): a strict total order,
 * so the pop sequence, and with it every result bit, depends only on the
 * input values and the vertex numbering, never on the platform or on how
 * the queue is organised (see "the queue").
 *
 * Speed without changing a bit: every shortcut below either reuses a value
 * computed with exactly the same operations (spokes and cones per fan
 * walk, cones per relaxation) or skips work whose outcome is known from an
 * exact lower bound (a cone is >= its h0, an edge candidate >= h_j, ...).
 * docs/gradlimit.md, "Speed", lists them.
 */
#include "rmk_gradlimit.h"
#include "rmk_math.h"

#if RMK_REAL_DOUBLE
#define GL_REOPEN_TOL_DEFAULT RMK_R(1e-6)
#else
#define GL_REOPEN_TOL_DEFAULT RMK_R(1e-5)
#endif

typedef struct gl_state {
    const rmk_mesh2 *m;
    const rmk_real *h0;
    rmk_real *h;
    rmk_index *src;
    rmk_real *h2;       /* the cone of src2 at the vertex, RMK_REAL_MAX if none */
    rmk_index *src2;    /* the best other source seen, RMK_NONE if none */
    rmk_index *heap;    /* the heap of lowered trial vertices, key h[] */
    rmk_index *pos;     /* slot in heap; GL_STATIC: in the static queue; RMK_NONE: frozen */
    rmk_index *sq;      /* the static queue: live vertices sorted by (h0, index) */
    size_t n;           /* entries in the heap */
    size_t nsq;         /* entries in the static queue */
    size_t sq_next;     /* its first entry not yet consumed */
    rmk_real g;
    rmk_real tol;
    size_t reopen_left; /* re-openings still allowed */
    size_t reopened;
    rmk_gradlimit_method method;
} gl_state;

/* ------------------------------------------------------------ the queue */

/* Trial vertices are ordered by (h, vertex index), a strict total order,
 * so the pop sequence depends only on the values, never on how the queue
 * is organised: any correct priority queue gives the same result bits.
 * This one has two parts:
 *   - the static queue sq: every live vertex, sorted once by (h0, index)
 *     (a stable LSD radix sort of the bit patterns of h0, which order like
 *     the values since h0 > 0). A vertex is "static" (pos == GL_STATIC)
 *     while h == h0; its entry is consumed in order, or skipped once the
 *     vertex has left (each entry is passed once: <= live steps in all);
 *   - a 4-ary heap of the lowered trial vertices (the front), keyed by h:
 *     a vertex moves there when its value first drops, or when it is
 *     re-opened. The children of slot k are 4k+1 .. 4k+4.
 * The next vertex is the smaller of the two heads. */
#define GL_ARITY 4u
#define GL_STATIC ((rmk_index)(RMK_NONE - 1u)) /* > every heap slot: nv <= RMK_NONE - 1 */

static bool gl_before(rmk_real ha, rmk_index a, rmk_real hb, rmk_index b)
{
    return ha < hb || (ha == hb && a < b);
}

static void gl_place(gl_state *s, size_t i, rmk_index v)
{
    s->heap[i] = v;
    s->pos[v] = (rmk_index)i;
}

/* Moves vertex v (key h[v]) from slot i up to its place. At most
 * log4(n) + 1 steps: every step divides i by 4. */
static void gl_sift_up(gl_state *s, size_t i, rmk_index v)
{
    rmk_real key = s->h[v];
    while (i > 0u) { /* bound: log4(n) divisions */
        size_t parent = (i - 1u) / GL_ARITY;
        rmk_index pv = s->heap[parent];
        if (!gl_before(key, v, s->h[pv], pv)) {
            break;
        }
        gl_place(s, i, pv);
        /* cppcheck-suppress misra-c2012-17.8 ; i is the sift position, moved up in place; the
         * caller passes it by value */
        i = parent;
    }
    gl_place(s, i, v);
}

/* Removes the top of the heap. Bottom-up: the hole at the root follows
 * the smaller children down to a leaf (at most log4(n) + 1 levels, up to
 * 3 comparisons each), then the last entry is sifted up from there. */
static rmk_index gl_heap_pop(gl_state *s)
{
    rmk_index v = s->heap[0];
    s->n--;
    if (s->n > 0u) {
        const size_t n = s->n;
        size_t i = 0u;
        for (;;) { /* bound: log4(n) levels */
            size_t c = GL_ARITY * i + 1u;
            size_t end;
            size_t best;
            rmk_index bv;
            rmk_real bk;
            if (c >= n) {
                break;
            }
            end = n - c < GL_ARITY ? n : c + GL_ARITY;
            best = c;
            bv = s->heap[c];
            bk = s->h[bv];
            for (c = c + 1u; c < end; c++) { /* bound: 3 more children */
                rmk_index cv = s->heap[c];
                rmk_real ck = s->h[cv];
                /* Written without branches (the outcome is a coin toss). */
                bool lt = (ck < bk) | ((ck == bk) & (cv < bv));
                best = lt ? c : best;
                bk = lt ? ck : bk;
                bv = lt ? cv : bv;
            }
            gl_place(s, i, bv);
            i = best;
        }
        gl_sift_up(s, i, s->heap[n]);
    }
    return v;
}

/* Puts trial vertex v (static, or frozen being re-opened) into the heap. */
static void gl_push(gl_state *s, rmk_index v)
{
    s->n++;
    gl_sift_up(s, s->n - 1u, v);
}

/* Skips the static queue's entries of vertices that left it; then says
 * whether any trial vertex is left. */
static bool gl_any_trial(gl_state *s)
{
    /* bound: nsq entries over the whole run (sq_next only grows) */
    while (s->sq_next < s->nsq && s->pos[s->sq[s->sq_next]] != GL_STATIC) {
        s->sq_next++;
    }
    return s->n > 0u || s->sq_next < s->nsq;
}

/* The next vertex to freeze (marked frozen); gl_any_trial() must have
 * returned true just before. */
static rmk_index gl_next(gl_state *s)
{
    rmk_index v;
    if (s->sq_next < s->nsq) {
        v = s->sq[s->sq_next];
        if (s->n > 0u && gl_before(s->h[s->heap[0]], s->heap[0], s->h[v], v)) {
            v = gl_heap_pop(s);
        } else {
            s->sq_next++;
        }
    } else {
        v = gl_heap_pop(s);
    }
    s->pos[v] = RMK_NONE;
    return v;
}

/* Sorts the live vertices by (h0, index) into s->sq: a stable LSD radix
 * sort on the bit patterns of h0 (positive finite reals order like their
 * bit patterns), starting from index order, with ka/kb (nv reals) as key
 * buffers, ib (nv indices) as index buffer and s->pos (not yet in use) as
 * the 2^rb counters, rb = min(8, floor(log2 n)) bits per digit. A digit
 * equal in every key costs a counting pass only. Bound: ceil(bits / rb)
 * <= 64 passes of 2 n + 2^rb steps (4 or 8 passes once n >= 256). */
#if RMK_REAL_DOUBLE
typedef uint64_t gl_bits;
#else
typedef uint32_t gl_bits;
#endif

/* cppcheck-suppress misra-c2012-19.2 ; IEEE-754 bit access for the radix sort keys; defined in
 * C99 (6.5.2.3, TC3), no memcpy (freestanding) */
typedef union gl_pun {
    rmk_real r;
    gl_bits u;
} gl_pun;

static size_t gl_digit(rmk_real x, unsigned shift, gl_bits mask)
{
    /* cppcheck-suppress misra-c2012-19.2 ; see gl_pun */
    gl_pun p;
    p.r = x;
    return (size_t)((p.u >> shift) & mask);
}

static void gl_sort_static(gl_state *s, rmk_real *ka, rmk_real *kb, rmk_index *ib)
{
    rmk_index *cnt = s->pos;
    rmk_index *isrc = s->sq;
    rmk_index *idst = ib;
    rmk_real *ksrc = ka;
    rmk_real *kdst = kb;
    const size_t n = s->nsq;
    unsigned rb = 8u;
    size_t nd;
    gl_bits mask;
    unsigned shift;
    size_t k;
    if (n < 2u) {
        return;
    }
    while (((size_t)1u << rb) > n) { /* bound: 7 steps */
        rb--;
    }
    nd = (size_t)1u << rb;
    mask = (gl_bits)(nd - 1u);
    for (shift = 0u; shift < 8u * (unsigned)sizeof(gl_bits); shift += rb) { /* bound: <= 64 */
        size_t d;
        rmk_index sum = 0u;
        bool trivial = false;
        for (d = 0u; d < nd; d++) { /* bound: 2^rb <= 256 */
            cnt[d] = 0u;
        }
        for (k = 0u; k < n; k++) { /* bound: n */
            cnt[gl_digit(ksrc[k], shift, mask)]++;
        }
        for (d = 0u; d < nd; d++) { /* bound: 2^rb */
            rmk_index c = cnt[d];
            trivial = trivial || (size_t)c == n;
            cnt[d] = sum;
            sum = (rmk_index)(sum + c);
        }
        if (trivial) {
            continue; /* every key has this digit: the order stays */
        }
        for (k = 0u; k < n; k++) { /* bound: n */
            size_t d2 = gl_digit(ksrc[k], shift, mask);
            rmk_index at = cnt[d2];
            cnt[d2] = (rmk_index)(at + 1u);
            kdst[at] = ksrc[k];
            idst[at] = isrc[k];
        }
        {
            rmk_index *ti = isrc;
            rmk_real *tk = ksrc;
            isrc = idst;
            idst = ti;
            ksrc = kdst;
            kdst = tk;
        }
    }
    if (isrc != s->sq) {
        for (k = 0u; k < n; k++) { /* bound: n */
            s->sq[k] = isrc[k];
        }
    }
}

/* ------------------------------------------------------------ geometry */

static rmk_real gl_dist(const rmk_real *p, const rmk_real *q)
{
    rmk_real dx = q[0] - p[0];
    rmk_real dy = q[1] - p[1];
    return rmk_sqrt(dx * dx + dy * dy);
}

/* The angle of the counter-clockwise triangle (xi, xp, xq) at xi, as its
 * two edge vectors from xi (computed once per relaxation). */
typedef struct gl_sector {
    const rmk_real *xi;
    rmk_real ax, ay; /* xp - xi */
    rmk_real bx, by; /* xq - xi */
} gl_sector;

static void gl_sector_init(gl_sector *sc, const rmk_real *xi, const rmk_real *xp, const rmk_real *xq)
{
    sc->xi = xi;
    sc->ax = xp[0] - xi[0];
    sc->ay = xp[1] - xi[1];
    sc->bx = xq[0] - xi[0];
    sc->by = xq[1] - xi[1];
}

/* Does the direction from xi to xs lie in the closed angle? Both tests
 * are exact antisymmetric cross products, so the sectors of the triangles
 * around a vertex cover every direction once (a direction on a shared
 * edge passes in both triangles). */
static bool gl_in_sector(const gl_sector *sc, const rmk_real *xs)
{
    rmk_real wx = xs[0] - sc->xi[0], wy = xs[1] - sc->xi[1];
    return sc->ax * wy - sc->ay * wx >= RMK_R(0.0) && wx * sc->by - wy * sc->bx >= RMK_R(0.0);
}

/* The triangle update: the least of f(t) = hj + t (hk - hj) + g |xj + t (xk - xj) - xi|
 * over t in (0, 1) (DESIGN step 2). ee = |xk - xj|^2 and le = its root
 * are passed in (the fan walk computes each spoke once). Returns false
 * when the minimum is at an end point (those are the edge candidates) or
 * the edge is degenerate; else the value in *out and the parameter in
 * *t_out. */
static bool gl_tri_update(const rmk_real *xi, const rmk_real *xj, const rmk_real *xk, rmk_real ee,
                          rmk_real le, rmk_real hj, rmk_real hk, rmk_real g, rmk_real *out,
                          rmk_real *t_out)
{
    rmk_real dx = xj[0] - xi[0], dy = xj[1] - xi[1];
    rmk_real ex = xk[0] - xj[0], ey = xk[1] - xj[1];
    rmk_real sl;
    rmk_real dh = hk - hj;
    rmk_real delta;
    rmk_real t;
    rmk_real px, py;
    if (!(ee > RMK_R(0.0))) {
        return false;
    }
    sl = dh / (g * le);
    if (!(sl > RMK_R(-1.0) && sl < RMK_R(1.0))) {
        return false; /* |dh| >= g |e|: the best point is an end */
    }
    delta = rmk_abs(dx * ey - dy * ex) / le; /* distance from xi to the line */
    t = -(dx * ex + dy * ey) / ee - sl * delta / (le * rmk_sqrt(RMK_R(1.0) - sl * sl));
    if (!(t > RMK_R(0.0) && t < RMK_R(1.0))) {
        return false;
    }
    px = dx + t * ex;
    py = dy + t * ey;
    *out = hj + t * dh + g * rmk_sqrt(px * px + py * py);
    *t_out = t;
    return true;
}

/* ------------------------------------------------------------ relaxation */

/* The two best candidates for one vertex with distinct sources. */
typedef struct gl_pair {
    rmk_real c1;
    rmk_index s1;
    rmk_real c2; /* RMK_REAL_MAX when there is none */
    rmk_index s2;
} gl_pair;

static void gl_pair_add(gl_pair *b, rmk_real c, rmk_index sv)
{
    if (c < b->c1) {
        if (sv != b->s1) {
            b->c2 = b->c1;
            b->s2 = b->s1;
        }
        b->c1 = c;
        b->s1 = sv;
    } else if (sv != b->s1 && c < b->c2) {
        b->c2 = c;
        b->s2 = sv;
    } else {
        /* c improves neither of the two best candidates */
    }
}

/* Merges the candidates b into vertex i. A trial vertex takes any lower
 * value (and moves up the heap); a frozen one is re-opened only when the
 * drop exceeds tol * h and the cap allows, else the candidate is dropped.
 * The second source of a vertex is a hint for its neighbours only, so it
 * is kept up to date for trial vertices alone. */
static void gl_offer(gl_state *s, rmk_index i, const gl_pair *b)
{
    rmk_real hi = s->h[i];
    bool trial = s->pos[i] != RMK_NONE;
    gl_pair cur;
    if (!trial) {
        if (!(b->c1 < hi - s->tol * hi) || s->reopen_left == 0u) {
            return;
        }
        s->reopen_left--;
        s->reopened++;
    } else if (!(b->c1 < hi) && !(b->c1 < s->h2[i] || b->c2 < s->h2[i])) {
        return;
    } else {
        /* a trial vertex whose best or second best value drops: update it */
    }
    cur.c1 = hi;
    cur.s1 = s->src[i];
    cur.c2 = s->h2[i];
    cur.s2 = s->src2[i];
    gl_pair_add(&cur, b->c1, b->s1);
    if (b->c2 < cur.c2) {
        gl_pair_add(&cur, b->c2, b->s2);
    }
    s->h[i] = cur.c1;
    s->src[i] = cur.s1;
    s->h2[i] = cur.c2;
    s->src2[i] = cur.s2;
    if (!trial || (cur.c1 < hi && s->pos[i] == GL_STATIC)) {
        gl_push(s, i); /* re-opened, or lowered for the first time */
    } else if (cur.c1 < hi) {
        gl_sift_up(s, s->pos[i], i);
    } else {
        /* a trial vertex that did not drop keeps its heap position */
    }
}

/* The vertex v just frozen, read once per pop: no relaxation of its fan
 * changes v's fields (the corners relaxed are the other two of each
 * triangle). */
typedef struct gl_pop {
    rmk_index v;
    const rmk_real *xv;
    rmk_real hv;
    rmk_index sv;  /* src[v] */
    rmk_index s2v; /* src2[v] */
} gl_popped;

/* What the fan walk of v knows about one neighbour i: the spoke
 * |x_i - x_v| (squared and its root) and the cones of v's two sources at
 * x_i, each computed on first use with exactly the operations a fresh
 * evaluation would do, so reusing them changes no bit. */
#define GL_HAVE_LEN 1u
#define GL_HAVE_CJ 2u
#define GL_HAVE_C2 4u

typedef struct gl_nb {
    rmk_index i; /* RMK_NONE: empty */
    unsigned have;
    rmk_real ee;
    rmk_real len;
    rmk_real cj; /* h0[sv] + g |x_i - x_sv| */
    rmk_real c2; /* h0[s2v] + g |x_i - x_s2v| */
} gl_nb;

static void gl_nb_reset(gl_nb *nb, rmk_index i)
{
    nb->i = i;
    nb->have = 0u;
}

static inline rmk_real gl_nb_len(const gl_popped *P, gl_nb *nb, const rmk_real *xi)
{
    if ((nb->have & GL_HAVE_LEN) == 0u) {
        rmk_real dx = P->xv[0] - xi[0];
        rmk_real dy = P->xv[1] - xi[1];
        nb->ee = dx * dx + dy * dy; /* = |x_i - x_v|^2 either way round */
        nb->len = rmk_sqrt(nb->ee);
        nb->have |= GL_HAVE_LEN;
    }
    return nb->len;
}

static inline rmk_real gl_nb_cj(const gl_state *s, const gl_popped *P, gl_nb *nb, const rmk_real *xi)
{
    if ((nb->have & GL_HAVE_CJ) == 0u) {
        rmk_real d = P->sv == P->v ? gl_nb_len(P, nb, xi) : gl_dist(xi, &s->m->xy[2u * (size_t)P->sv]);
        nb->cj = s->h0[P->sv] + s->g * d;
        nb->have |= GL_HAVE_CJ;
    }
    return nb->cj;
}

/* Cones h0[sv] + g |x_i - x_sv| met in one relaxation, so a source seen
 * twice (the source of j, of k and of the apex are often the same) costs
 * one root. Bound: at most GL_MEMO entries, further ones are recomputed. */
#define GL_MEMO 6u

typedef struct gl_memo {
    rmk_index s[GL_MEMO];
    rmk_real c[GL_MEMO];
    unsigned n;
} gl_memo;

static inline rmk_real gl_cone(const gl_state *s, const gl_popped *P, gl_nb *nb, gl_memo *mo,
                        const rmk_real *xi, rmk_index sv)
{
    unsigned k;
    rmk_real c;
    if (sv == P->sv) {
        return gl_nb_cj(s, P, nb, xi);
    }
    if (sv == P->s2v) {
        if ((nb->have & GL_HAVE_C2) == 0u) {
            nb->c2 = s->h0[sv] + s->g * gl_dist(xi, &s->m->xy[2u * (size_t)sv]);
            nb->have |= GL_HAVE_C2;
        }
        return nb->c2;
    }
    for (k = 0u; k < mo->n; k++) { /* bound: GL_MEMO */
        if (mo->s[k] == sv) {
            return mo->c[k];
        }
    }
    c = s->h0[sv] + s->g * gl_dist(xi, &s->m->xy[2u * (size_t)sv]);
    if (mo->n < GL_MEMO) {
        mo->s[mo->n] = sv;
        mo->c[mo->n] = c;
        mo->n++;
    }
    return c;
}

/* The triangle update of corner xi across the spoke (v, k), k's record
 * nk giving |x_k - x_v| (its root first, then the square: the root fills
 * the record). */
static bool gl_tri_update_nb(const gl_state *s, const gl_popped *P, gl_nb *nk, const rmk_real *xi,
                             const rmk_real *xk, rmk_real *out, rmk_real *t_out)
{
    rmk_real le = gl_nb_len(P, nk, xk);
    return gl_tri_update(xi, P->xv, xk, nk->ee, le, P->hv, s->h[nk->i], s->g, out, t_out);
}

/* Offers the cone of source sv at xi to b if it is lower than what b has
 * and the straight line from sv reaches xi through the triangle
 * (xi, xp, xq): sector test at xi. The cheap exact tests come first: the
 * cone is >= h0[sv], and the sector test needs no root. */
static inline void gl_try_cone(const gl_state *s, const gl_popped *P, gl_nb *nb, gl_memo *mo, gl_pair *b,
                        const gl_sector *sc, rmk_index sv)
{
    rmk_real c;
    if (sv == RMK_NONE || sv == b->s1 || sv == b->s2 || !(s->h0[sv] < b->c2) ||
        !gl_in_sector(sc, &s->m->xy[2u * (size_t)sv])) {
        return;
    }
    c = gl_cone(s, P, nb, mo, sc->xi, sv);
    if (c < b->c2) {
        gl_pair_add(b, c, sv);
    }
}

/* The twin of half-edge e, or RMK_NONE on the boundary (also for a twin
 * out of range, so an invalid adjacency cannot make the solver read
 * outside the arrays). */
static inline rmk_index gl_twin(const rmk_mesh2 *m, rmk_index e)
{
    rmk_index o = m->adj[e];
    if (o == RMK_NONE || (size_t)o >= 3u * (size_t)m->nt || m->tri[rmk_edge_prev(o)] >= m->nv) {
        return RMK_NONE;
    }
    return o;
}

/* Relaxes corner i of the counter-clockwise triangle (i, p, q) from the
 * vertex just frozen, j = P->v, which is p or q; k is the
 * other. ni and nk are the fan walk's records of i and k. opp_e is the
 * half-edge (p, q) opposite i; its twin opp is RMK_NONE on the boundary: a
 * straight line from a source can only reach i through this triangle
 * across an interior edge. */
static void gl_relax(gl_state *s, const gl_popped *P, gl_nb *ni, gl_nb *nk, rmk_index p, rmk_index q,
                     rmk_index opp_e)
{
    const rmk_real *xy = s->m->xy;
    rmk_index i = ni->i;
    rmk_index j = P->v;
    rmk_index k = nk->i;
    const rmk_real *xi = &xy[2u * (size_t)i];
    const rmk_real *xk = &xy[2u * (size_t)k];
    bool k_frozen = s->pos[k] == RMK_NONE;
    bool i_frozen = s->pos[i] == RMK_NONE;
    rmk_index sj = P->sv;
    gl_memo mo;
    gl_pair b;
    rmk_real c;
    rmk_real t;
    mo.n = 0u;
    if (i_frozen) {
        /* A frozen corner changes only if some candidate is below
         * thr = h - tol h (gl_offer). Every candidate has a cheap exact
         * lower bound: the edge h_j + g l >= h_j, a cone >= its h0, and
         * the floored triangle update >= min(cone of src j, cone of src k).
         * When all of them are >= thr, nothing can happen: return without
         * the triangle update (exact: the same outcome as evaluating). */
        rmk_real hi = s->h[i];
        rmk_real thr;
        if (s->reopen_left == 0u) {
            return; /* nothing could change it */
        }
        thr = hi - s->tol * hi;
        if (s->method != RMK_GRADLIMIT_TRIANGLE &&
            (!(P->hv < thr) || !(P->hv + s->g * gl_nb_len(P, ni, xi) < thr))) {
            if (s->method == RMK_GRADLIMIT_EDGE) {
                return;
            }
            if ((!(s->h0[sj] < thr) || !(gl_nb_cj(s, P, ni, xi) < thr))) {
                rmk_index sk;
                if (!k_frozen) {
                    return;
                }
                sk = s->src[k];
                if (!(s->h0[sk] < thr) || !(gl_cone(s, P, ni, &mo, xi, sk) < thr)) {
                    return;
                }
            }
        }
    }
    b.c1 = P->hv + s->g * gl_nb_len(P, ni, xi);
    b.s1 = sj;
    b.c2 = RMK_REAL_MAX;
    b.s2 = RMK_NONE;
    if (s->method == RMK_GRADLIMIT_CONE) {
        rmk_real cj = gl_nb_cj(s, P, ni, xi);
        rmk_index opp = gl_twin(s->m, opp_e);
        gl_sector sc;
        bool cj_seen = false; /* the cone of src j passes through this triangle */
        if (opp != RMK_NONE) {
            gl_sector_init(&sc, xi, &xy[2u * (size_t)p], &xy[2u * (size_t)q]);
            cj_seen = gl_in_sector(&sc, &xy[2u * (size_t)sj]);
        }
        /* The triangle update, floored by the lower of the cones of the
         * sources of j and k (seen through this triangle or not), so it
         * never goes below the brute-force value. It is skipped when it
         * cannot matter: if the floor is the cone of src j (ck >= cj) and
         * that cone is taken below anyway (cj_seen), the update is a value
         * >= cj with the source of the edge candidate, so after the cone
         * b is {min(edge, cj), src j} with or without it. */
        if (k_frozen && !(cj_seen && !(gl_cone(s, P, ni, &mo, xi, s->src[k]) < cj)) &&
            gl_tri_update_nb(s, P, nk, xi, xk, &c, &t)) {
            rmk_index sk = s->src[k];
            rmk_real ck = gl_cone(s, P, ni, &mo, xi, sk);
            rmk_real low = cj;
            rmk_index lsrc = sj;
            if (ck < cj) {
                low = ck;
                lsrc = sk;
            }
            gl_pair_add(&b, c < low ? low : c, lsrc);
        }
        if (opp != RMK_NONE) {
            rmk_index o = s->m->tri[rmk_edge_prev(opp)];
            if (cj < b.c2 && cj_seen) {
                gl_pair_add(&b, cj, sj);
            }
            /* A frozen corner is re-opened by what changed: j's value and
             * source and the triangle update; the other candidates were
             * offered before it froze. */
            if (i_frozen) {
                gl_offer(s, i, &b);
                return;
            }
            gl_try_cone(s, P, ni, &mo, &b, &sc, P->s2v);
            if (k_frozen) {
                gl_try_cone(s, P, ni, &mo, &b, &sc, s->src[k]);
                gl_try_cone(s, P, ni, &mo, &b, &sc, s->src2[k]);
            }
            /* One triangle further: the apex o across (p, q). A line from
             * o (or its sources) that passes the sector test crosses (p, q)
             * and stays inside the two triangles. */
            if (s->pos[o] == RMK_NONE) {
                const rmk_real *xo = &xy[2u * (size_t)o];
                rmk_real ho = s->h[o];
                if (ho < b.c2 && gl_in_sector(&sc, xo)) {
                    c = ho + s->g * gl_dist(xi, xo);
                    if (c < b.c2) {
                        gl_pair_add(&b, c, s->src[o]);
                    }
                }
                gl_try_cone(s, P, ni, &mo, &b, &sc, s->src[o]);
                gl_try_cone(s, P, ni, &mo, &b, &sc, s->src2[o]);
            }
        }
    } else if (s->method == RMK_GRADLIMIT_TRIANGLE && k_frozen &&
               gl_tri_update_nb(s, P, nk, xi, xk, &c, &t) && c < b.c1) {
        b.c1 = c;
        b.s1 = t < RMK_R(0.5) ? s->src[j] : s->src[k];
    } else {
        /* no better candidate from this neighbour: b stays */
    }
    gl_offer(s, i, &b);
}

/* Walks the fan of v (frozen just now) and relaxes the two other corners
 * of each triangle. Consecutive triangles (v, a, b), (v, b, c) share b, so
 * the record of b (spoke, cones of v's sources) carries over; the first
 * neighbour's record is kept for the closing triangle. At most nt + 1
 * steps; a walk that does not end is an invalid mesh. */
static int gl_relax_fan(gl_state *s, rmk_index v)
{
    const rmk_mesh2 *m = s->m;
    size_t ne = 3u * (size_t)m->nt;
    rmk_index e0 = m->vtri[v];
    rmk_index e = e0;
    size_t steps;
    gl_popped P;
    gl_nb nb[3]; /* nb[0] the first neighbour; nb[1], nb[2] rotate */
    unsigned prev = 0u; /* the record of last step's b (0: none yet) */
    P.v = v;
    P.xv = &m->xy[2u * (size_t)v];
    P.hv = s->h[v];
    P.sv = s->src[v];
    P.s2v = s->src2[v];
    gl_nb_reset(&nb[0], RMK_NONE);
    for (steps = 0u; steps <= (size_t)m->nt; steps++) { /* bound: a fan has <= nt triangles */
        rmk_index en;
        rmk_index ep;
        rmk_index a;
        rmk_index b;
        unsigned ia;
        unsigned ib;
        if ((size_t)e >= ne || m->tri[e] != v || !rmk_mesh2_triangle_live(m, rmk_edge_tri(e))) {
            return RMK_E_INVALID;
        }
        en = rmk_edge_next(e);
        ep = rmk_edge_prev(e);
        a = m->tri[en];
        b = m->tri[ep];
        if (a >= m->nv || b >= m->nv) {
            return RMK_E_INVALID;
        }
        /* a's record: the first neighbour's at step 0, else last step's b
         * (on a valid mesh always), else a fresh one. */
        if (steps == 0u) {
            ia = 0u;
            gl_nb_reset(&nb[0], a);
        } else if (prev != 0u && nb[prev].i == a) {
            ia = prev;
        } else {
            /* cppcheck-suppress misra-c2012-10.6 ; two unsigned constants; the addon types them
             * as unsigned char */
            ia = prev == 1u ? 2u : 1u;
            gl_nb_reset(&nb[ia], a);
        }
        /* b's record: the first neighbour's when the fan closes, else a
         * fresh one other than a's. */
        if (ia != 0u && nb[0].i == b) {
            ib = 0u;
        } else {
            /* cppcheck-suppress misra-c2012-10.6 ; two unsigned constants; the addon types them
             * as unsigned char */
            ib = ia == 1u ? 2u : 1u;
            gl_nb_reset(&nb[ib], b);
        }
        prev = ib;
        /* Triangle (v, a, b): a sees (a, b, v), opposite edge b->v = ep;
         * b sees (b, v, a), opposite edge v->a = e. */
        gl_relax(s, &P, &nb[ia], &nb[ib], b, v, ep);
        gl_relax(s, &P, &nb[ib], &nb[ia], v, a, e);
        e = rmk_edge_turn_ccw(m, e);
        if (e == RMK_NONE || e == e0) {
            return RMK_OK;
        }
    }
    return RMK_E_INVALID;
}

/* ------------------------------------------------------------ public */

int rmk_gradlimit_defaults(rmk_gradlimit_options *opt, rmk_real g)
{
    if (opt == NULL) {
        return RMK_E_ARG;
    }
    opt->g = g;
    opt->method = RMK_GRADLIMIT_CONE;
    opt->max_reopen = RMK_GRADLIMIT_REOPEN_AUTO;
    opt->reopen_tol = GL_REOPEN_TOL_DEFAULT;
    opt->max_pops = 0u;
    return RMK_OK;
}

static void gl_report_clear(rmk_gradlimit_report *r)
{
    if (r != NULL) {
        r->pops = 0u;
        r->reopened = 0u;
        r->lowered = 0u;
        r->from_cone = 0u;
        r->index = 0u;
    }
}

int rmk_gradlimit_run(const rmk_mesh2 *mesh, rmk_arena *scratch, const rmk_gradlimit_options *opt,
                      const rmk_real *h0, rmk_real *h_out, rmk_gradlimit_report *report)
{
    gl_state s;
    size_t nv;
    size_t v;
    size_t live = 0u;
    size_t pops = 0u;
    size_t mark;
    int st = RMK_OK;
    gl_report_clear(report);
    if (mesh == NULL || scratch == NULL || opt == NULL || h0 == NULL || h_out == NULL) {
        return RMK_E_ARG;
    }
    if (!rmk_isfinite(opt->g) || !(opt->g > RMK_R(0.0)) || !rmk_isfinite(opt->reopen_tol) ||
        !(opt->reopen_tol >= RMK_R(0.0)) ||
        (opt->method != RMK_GRADLIMIT_CONE && opt->method != RMK_GRADLIMIT_TRIANGLE &&
         opt->method != RMK_GRADLIMIT_EDGE)) {
        return RMK_E_ARG;
    }
    if (mesh->nv > mesh->max_vertices || mesh->nt > mesh->max_triangles) {
        return RMK_E_INVALID;
    }
    nv = (size_t)mesh->nv;
    /* Check everything before any work: h0 at the live vertices, and that
     * each live vertex starts a live triangle. */
    for (v = 0u; v < nv; v++) { /* bound: nv */
        rmk_index e;
        if (!rmk_mesh2_vertex_live(mesh, (rmk_index)v)) {
            continue;
        }
        if (!rmk_isfinite(h0[v]) || !(h0[v] > RMK_R(0.0))) {
            if (report != NULL) {
                report->index = v;
            }
            return rmk_isfinite(h0[v]) ? RMK_E_ARG : RMK_E_NONFINITE;
        }
        e = mesh->vtri[v];
        if ((size_t)e >= 3u * (size_t)mesh->nt || mesh->tri[e] != (rmk_index)v ||
            !rmk_mesh2_triangle_live(mesh, rmk_edge_tri(e))) {
            return RMK_E_INVALID;
        }
        live++;
    }
    if (live == 0u) {
        return RMK_OK; /* nothing to limit, nothing to write */
    }
    mark = rmk_arena_mark(scratch);
    s.h = (rmk_real *)rmk_arena_alloc(scratch, nv * sizeof(rmk_real), RMK_ARENA_ALIGN);
    s.src = (rmk_index *)rmk_arena_alloc(scratch, nv * sizeof(rmk_index), RMK_ARENA_ALIGN);
    s.heap = (rmk_index *)rmk_arena_alloc(scratch, nv * sizeof(rmk_index), RMK_ARENA_ALIGN);
    s.pos = (rmk_index *)rmk_arena_alloc(scratch, nv * sizeof(rmk_index), RMK_ARENA_ALIGN);
    /* The static queue takes the third real array's bytes (a real is at
     * least as wide as an index), so the total stays
     * RMK_GRADLIMIT_SCRATCH_BYTES. */
    s.sq = (rmk_index *)rmk_arena_alloc(scratch, nv * sizeof(rmk_real), RMK_ARENA_ALIGN);
    s.h2 = (rmk_real *)rmk_arena_alloc(scratch, nv * sizeof(rmk_real), RMK_ARENA_ALIGN);
    s.src2 = (rmk_index *)rmk_arena_alloc(scratch, nv * sizeof(rmk_index), RMK_ARENA_ALIGN);
    if (s.h == NULL || s.src == NULL || s.heap == NULL || s.pos == NULL || s.sq == NULL || s.h2 == NULL ||
        s.src2 == NULL) {
        (void)rmk_arena_rollback(scratch, mark);
        return RMK_E_NOMEM;
    }
    s.m = mesh;
    s.h0 = h0;
    s.g = opt->g;
    s.tol = opt->reopen_tol;
    s.method = opt->method;
    s.reopen_left = opt->max_reopen == RMK_GRADLIMIT_REOPEN_AUTO ? live : opt->max_reopen;
    s.reopened = 0u;
    s.n = 0u;
    s.nsq = 0u;
    s.sq_next = 0u;
    /* The static queue, sorted with h and h2 as key buffers, src2 as index
     * buffer and pos as counters (all four are set afterwards). */
    for (v = 0u; v < nv; v++) { /* bound: nv */
        if (rmk_mesh2_vertex_live(mesh, (rmk_index)v)) {
            s.sq[s.nsq] = (rmk_index)v;
            s.h[s.nsq] = h0[v];
            s.nsq++;
        }
    }
    gl_sort_static(&s, s.h, s.h2, s.src2);
    for (v = 0u; v < nv; v++) { /* bound: nv */
        s.pos[v] = RMK_NONE;
        s.src[v] = (rmk_index)v;
        s.h2[v] = RMK_REAL_MAX;
        s.src2[v] = RMK_NONE;
        if (rmk_mesh2_vertex_live(mesh, (rmk_index)v)) {
            s.h[v] = h0[v];
            s.pos[v] = GL_STATIC;
        }
    }
    /* Each pop freezes one vertex; a vertex comes back only through a
     * re-opening, so pops <= live + max_reopen. */
    while (gl_any_trial(&s)) { /* bound: live + reopen cap pops */
        rmk_index u;
        if (opt->max_pops != 0u && pops >= opt->max_pops) {
            st = RMK_E_BUDGET;
            break;
        }
        u = gl_next(&s);
        pops++;
        st = gl_relax_fan(&s, u);
        if (st != RMK_OK) {
            break;
        }
    }
    if (st == RMK_OK) {
        size_t lowered = 0u;
        size_t from_cone = 0u;
        /* Count first, write second: h_out may be h0. */
        for (v = 0u; v < nv; v++) { /* bound: nv */
            rmk_index sv = s.src[v];
            if (rmk_mesh2_vertex_live(mesh, (rmk_index)v)) {
                lowered += s.h[v] < h0[v] ? 1u : 0u;
                from_cone += (s.h[v] == h0[sv] + s.g * gl_dist(&mesh->xy[2u * v],
                                                                 &mesh->xy[2u * (size_t)sv])) ? 1u : 0u;
            }
        }
        for (v = 0u; v < nv; v++) { /* bound: nv */
            if (rmk_mesh2_vertex_live(mesh, (rmk_index)v)) {
                h_out[v] = s.h[v];
            }
        }
        if (report != NULL) {
            report->lowered = lowered;
            report->from_cone = from_cone;
        }
    }
    if (report != NULL) {
        report->pops = pops;
        report->reopened = s.reopened;
    }
    (void)rmk_arena_rollback(scratch, mark);
    return st;
}

int rmk_gradlimit(const rmk_mesh2 *mesh, rmk_arena *scratch, rmk_real g, const rmk_real *h0,
                  rmk_real *h_out, rmk_gradlimit_report *report)
{
    rmk_gradlimit_options opt;
    (void)rmk_gradlimit_defaults(&opt, g);
    return rmk_gradlimit_run(mesh, scratch, &opt, h0, h_out, report);
}
