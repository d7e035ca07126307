/*
 * rmk_gradlimit.c - the ordered gradient limiter; see rmk_gradlimit.h and
 * docs/gradlimit.md.
 *
 * State per vertex slot v (all in the caller's scratch arena, one gl_vert
 * per slot so that a relaxation touches one cache line per vertex):
 *   h    the current value (starts at h0[v], only ever decreases);
 *   src  the vertex whose cone h0[src] + g |x - x_src| the value came
 *        from (src = v at the start);
 *   h2, src2  the best cone from another source, a hint for neighbours;
 *   pos  GL_STATIC while v is trial with h == h0 (in the static queue),
 *        its slot in the heap once lowered or re-opened, RMK_NONE when
 *        frozen.
 * Trial vertices are taken in the order (h, index): a strict total order,
 * so the pop sequence, and with it every result bit, depends only on the
 * input values and the vertex numbering, never on the platform or on how
 * the queue is organised (see "the queue").
 *
 * Speed: every shortcut below either reuses a value computed with exactly
 * the same operations (the spoke and the cones per relaxation; a vertex's
 * own value when it is exactly the cone of its source) or skips work whose
 * outcome is known from an exact lower bound (a cone is >= its h0, an edge
 * candidate >= h_j, ...). Each neighbour of a popped vertex is relaxed
 * once over both its triangles of the fan. docs/gradlimit.md, "Speed",
 * lists them and how often the results differ from the solver before.
 */
#include "rmk_gradlimit.h"
#include "rmk_math.h"

#if RMK_REAL_DOUBLE
#define GL_REOPEN_TOL_DEFAULT RMK_R(1e-6)
#else
#define GL_REOPEN_TOL_DEFAULT RMK_R(1e-5)
#endif

/* The state of one vertex slot (RMK_GRADLIMIT_VERT_BYTES: two reals,
 * three indices and a flag, padded to the alignment of a real). */
typedef struct gl_vert {
    rmk_real h;     /* the current value */
    rmk_real h2;    /* the cone of src2 at the vertex, RMK_REAL_MAX if none */
    rmk_index src;  /* the source of h */
    rmk_index src2; /* the best other source seen, RMK_NONE if none */
    rmk_index pos;  /* slot in heap; GL_STATIC: in the static queue; RMK_NONE: frozen */
    /* h is exactly the cone h0[src] + g |x - x_src| as a relaxation at
     * this vertex computes it (so that value is never computed again). */
    bool exact;
} gl_vert;

typedef struct gl_state {
    const rmk_mesh2 *m;
    const rmk_real *h0;
    gl_vert *vx;        /* [nv] the state of each vertex slot */
    rmk_index *heap;    /* the heap of lowered trial vertices, key vx[].h */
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
    s->vx[v].pos = (rmk_index)i;
}

/* Moves vertex v (key h[v]) from slot i up to its place. At most
 * log4(n) + 1 steps: every step divides i by 4. */
static void gl_sift_up(gl_state *s, size_t i, rmk_index v)
{
    rmk_real key = s->vx[v].h;
    while (i > 0u) { /* bound: log4(n) divisions */
        size_t parent = (i - 1u) / GL_ARITY;
        rmk_index pv = s->heap[parent];
        if (!gl_before(key, v, s->vx[pv].h, pv)) {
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
            bk = s->vx[bv].h;
            for (c = c + 1u; c < end; c++) { /* bound: 3 more children */
                rmk_index cv = s->heap[c];
                rmk_real ck = s->vx[cv].h;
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
    /* bound: nsq steps over the whole run (sq_next only grows) */
    while (s->sq_next < s->nsq && s->vx[s->sq[s->sq_next]].pos != GL_STATIC) {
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
        if (s->n > 0u && gl_before(s->vx[s->heap[0]].h, s->heap[0], s->vx[v].h, v)) {
            v = gl_heap_pop(s);
        } else {
            s->sq_next++;
        }
    } else {
        v = gl_heap_pop(s);
    }
    s->vx[v].pos = RMK_NONE;
    return v;
}

/* Sorts the live vertices by (h0, index) into s->sq: a stable LSD radix
 * sort on the bit patterns of h0 (positive finite reals order like their
 * bit patterns), starting from index order, with ka/kb (nv reals) as key
 * buffers, ib (nv indices) as index buffer (all three in the bytes of the
 * vertex states, not yet in use) and s->heap (not yet in use) as the 2^rb
 * counters, rb = min(11, floor(log2 n)) bits per digit. A digit equal in
 * every key costs a counting pass only. Bound: ceil(bits / rb) <= 64
 * passes of 2 n + 2^rb steps (3 passes for float and 6 for double once
 * n >= 2048). */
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

#define GL_DIGIT_BITS 11u

static void gl_sort_static(gl_state *s, rmk_real *ka, rmk_real *kb, rmk_index *ib)
{
    rmk_index *cnt = s->heap;
    rmk_index *isrc = s->sq;
    rmk_index *idst = ib;
    rmk_real *ksrc = ka;
    rmk_real *kdst = kb;
    const size_t n = s->nsq;
    unsigned rb = GL_DIGIT_BITS;
    size_t nd;
    gl_bits mask;
    unsigned shift;
    size_t k;
    if (n < 2u) {
        return;
    }
    while (((size_t)1u << rb) > n) { /* bound: GL_DIGIT_BITS - 1 steps (n >= 2) */
        rb--;
    }
    nd = (size_t)1u << rb;
    mask = (gl_bits)(nd - 1u);
    for (shift = 0u; shift < 8u * (unsigned)sizeof(gl_bits); shift += rb) { /* bound: <= 64 */
        size_t d;
        rmk_index sum = 0u;
        bool trivial = false;
        for (d = 0u; d < nd; d++) { /* bound: 2^rb <= 2048 */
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
    /* Both sides evaluated and combined without a branch (the outcome is
     * data dependent). */
    bool left = sc->ax * wy - sc->ay * wx >= RMK_R(0.0);
    bool right = wx * sc->by - wy * sc->bx >= RMK_R(0.0);
    return left & right;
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
    bool e1;     /* c1 is exactly the cone of s1 */
    rmk_real c2; /* RMK_REAL_MAX when there is none */
    rmk_index s2;
} gl_pair;

static void gl_pair_add(gl_pair *b, rmk_real c, rmk_index sv, bool exact)
{
    if (c < b->c1) {
        if (sv != b->s1) {
            b->c2 = b->c1;
            b->s2 = b->s1;
        }
        b->c1 = c;
        b->s1 = sv;
        b->e1 = exact;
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
 * is kept up to date for trial vertices alone. The exact flag follows the
 * value: a new h is an exact cone iff b's best candidate was one. */
static void gl_offer(gl_state *s, rmk_index i, const gl_pair *b)
{
    rmk_real hi = s->vx[i].h;
    bool trial = s->vx[i].pos != RMK_NONE;
    gl_pair cur;
    if (!trial) {
        if (!(b->c1 < hi - s->tol * hi) || s->reopen_left == 0u) {
            return;
        }
        s->reopen_left--;
        s->reopened++;
    } else if (!(b->c1 < hi) && !(b->c1 < s->vx[i].h2 || b->c2 < s->vx[i].h2)) {
        return;
    } else {
        /* a trial vertex whose best or second best value drops: update it */
    }
    cur.c1 = hi;
    cur.s1 = s->vx[i].src;
    cur.c2 = s->vx[i].h2;
    cur.s2 = s->vx[i].src2;
    cur.e1 = s->vx[i].exact;
    gl_pair_add(&cur, b->c1, b->s1, b->e1);
    if (b->c2 < cur.c2) {
        gl_pair_add(&cur, b->c2, b->s2, false); /* never below cur.c1 <= b->c1 */
    }
    s->vx[i].exact = cur.e1;
    s->vx[i].h = cur.c1;
    s->vx[i].src = cur.s1;
    s->vx[i].h2 = cur.c2;
    s->vx[i].src2 = cur.s2;
    if (!trial || (cur.c1 < hi && s->vx[i].pos == GL_STATIC)) {
        gl_push(s, i); /* re-opened, or lowered for the first time */
    } else if (cur.c1 < hi) {
        gl_sift_up(s, s->vx[i].pos, i);
    } else {
        /* a trial vertex that did not drop keeps its heap position */
    }
}

/* The vertex v just frozen, read once per pop: no relaxation of its fan
 * changes v's fields (the corners relaxed are the other vertices of each
 * triangle). */
typedef struct gl_pop {
    rmk_index v;
    const rmk_real *xv;
    rmk_real hv;
    rmk_index sv;  /* src[v] */
    rmk_index s2v; /* src2[v] */
} gl_popped;

/* What the relaxation of the neighbour i knows: i's value, source and
 * exact flag, the spoke |x_i - x_v| (squared and its root) and the cones
 * of v's two sources at x_i, each computed on first use with exactly the
 * operations a fresh evaluation would do (or, for i's own source when the
 * flag is set, read from i's value, which those operations gave), so
 * reusing them changes no bit. */
#define GL_HAVE_LEN 1u
#define GL_HAVE_CJ 2u
#define GL_HAVE_C2 4u

typedef struct gl_nb {
    rmk_real h;      /* the vertex's value, source and exact flag at the start */
    rmk_index src;
    bool exact;
    unsigned have;
    rmk_real ee;
    rmk_real len;
    rmk_real cj; /* h0[sv] + g |x_i - x_sv| */
    rmk_real c2; /* h0[s2v] + g |x_i - x_s2v| */
} gl_nb;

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
        if (nb->exact && nb->src == P->sv) {
            nb->cj = nb->h; /* the same operations gave the vertex its value */
        } else {
            rmk_real d = P->sv == P->v ? gl_nb_len(P, nb, xi) : gl_dist(xi, &s->m->xy[2u * (size_t)P->sv]);
            nb->cj = s->h0[P->sv] + s->g * d;
        }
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
    if (nb->exact && sv == nb->src) {
        return nb->h; /* the vertex's own value is this cone */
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

/* The triangle update of corner xi across the spoke (v, k) (the spoke's
 * length computed as gl_nb_len would). */
static bool gl_tri_update_k(const gl_state *s, const gl_popped *P, rmk_index k, const rmk_real *xi,
                            rmk_real *out, rmk_real *t_out)
{
    const rmk_real *xk = &s->m->xy[2u * (size_t)k];
    rmk_real dx = P->xv[0] - xk[0];
    rmk_real dy = P->xv[1] - xk[1];
    rmk_real ee = dx * dx + dy * dy;
    return gl_tri_update(xi, P->xv, xk, ee, rmk_sqrt(ee), P->hv, s->vx[k].h, s->g, out, t_out);
}

/* ------------------------------------------------------------ the fan */

/* The neighbours n_0, n_1, ... of the popped vertex v in the order of the
 * counter-clockwise fan walk (triangle t_k = (v, n_k, n_{k+1})). Corner
 * n_k is relaxed once per pop, over both its triangles t_{k-1} and t_k,
 * which needs its window n_{k-2} .. n_{k+2} (the apex across the spoke
 * (v, n_{k+1}) of t_k is n_{k+2}). The walk pushes the neighbours into a
 * ring of GL_RING slots: around a closed fan n_0 .. n_{nn-1} and then
 * n_0 .. n_3 again (from head, wrapping when nn = 3), so every window
 * lies in the ring without wrapping; on an open fan two empty slots
 * (RMK_NONE) before n_0 and two after the last. Each push at position
 * p >= 4 relaxes the corner at p - 2, whose window p - 4 .. p is in the
 * ring: every neighbour once, in the order n_2 .. n_{nn-1}, n_0, n_1
 * (closed) or n_0 .. n_{nn-1} (open). */
#define GL_HEAD 4u
#define GL_RING 8u

typedef struct gl_fan {
    rmk_index head[GL_HEAD]; /* n_0 .. n_3 */
    /* Position p in slots p % GL_RING and p % GL_RING + GL_RING, so that
     * the window p - 4 .. p is 5 consecutive slots from (p - 4) % GL_RING. */
    rmk_index ring[2u * GL_RING];
    bool ring_in[2u * GL_RING]; /* the spoke (v, n) is an interior edge */
    size_t np;                  /* positions pushed */
    size_t nn;                  /* neighbours met */
} gl_fan;

/* One of the two triangles of v's fan that have the neighbour i as a
 * corner: side 0 is t_{k-1} = (v, n_{k-1}, i), side 1 is t_k = (v, i, n_{k+1}). */
typedef struct gl_side {
    rmk_index k;  /* the third corner; RMK_NONE: no such triangle */
    bool k_frozen;
    bool open;    /* the edge opposite i (the spoke (v, k)) is interior */
    rmk_index o;  /* then: the apex of the triangle across it */
    gl_sector sc; /* then: the angle of this triangle at i (counter-clockwise) */
    bool cj_seen; /* then: the cone of src v passes through this triangle */
} gl_side;

static void gl_side_init(const gl_state *s, gl_side *sd, rmk_index k, bool spoke_in, rmk_index apex)
{
    /* An interior spoke (v, k) has the apex beyond it on the fan, so open
     * needs no test of the apex; an empty slot has spoke_in false. */
    sd->k = k;
    sd->k_frozen = k != RMK_NONE && s->vx[k].pos == RMK_NONE;
    sd->open = spoke_in;
    sd->o = apex;
    sd->cj_seen = false;
}

/* Is the direction from xi to xs in the angle of either open side? */
static bool gl_sides_see(const gl_side *sd, const rmk_real *xs)
{
    return (sd[0].open && gl_in_sector(&sd[0].sc, xs)) || (sd[1].open && gl_in_sector(&sd[1].sc, xs));
}

/* Offers the cone of source sv at xi to b if it is lower than what b has
 * and the straight line from sv reaches xi through a triangle whose edge
 * opposite xi is interior: the sector test at xi, in one side (sd1 NULL)
 * or either of two. The cheap exact tests come first: the cone is
 * >= h0[sv], and the sector test needs no root. */
static inline void gl_try_cone(const gl_state *s, const gl_popped *P, gl_nb *nb, gl_memo *mo, gl_pair *b,
                               const gl_side *sd, size_t nsd, const rmk_real *xi, rmk_index sv)
{
    rmk_real c;
    const rmk_real *xs;
    if (sv == RMK_NONE || sv == b->s1 || sv == b->s2 || !(s->h0[sv] < b->c2)) {
        return;
    }
    xs = &s->m->xy[2u * (size_t)sv];
    if (nsd == 2u ? !gl_sides_see(sd, xs) : !gl_in_sector(&sd->sc, xs)) {
        return;
    }
    c = gl_cone(s, P, nb, mo, xi, sv);
    if (c < b->c2) {
        gl_pair_add(b, c, sv, true);
    }
}

/* A frozen corner changes only if some candidate is below
 * thr = h - tol h (gl_offer). Every candidate has a cheap exact lower
 * bound: the edge h_j + g l >= h_j, a cone >= its h0, and the floored
 * triangle update >= min(cone of src j, cone of src k). When all of them
 * are >= thr nothing can happen (the same outcome as evaluating). */
static bool gl_may_reopen(const gl_state *s, const gl_popped *P, const rmk_index *wn, gl_nb *ni,
                          gl_memo *mo, const rmk_real *xi)
{
    rmk_real hi = ni->h;
    rmk_real thr;
    unsigned w;
    if (s->reopen_left == 0u) {
        return false; /* nothing could change it */
    }
    if (s->method == RMK_GRADLIMIT_TRIANGLE) {
        return true;
    }
    thr = hi - s->tol * hi;
    if (P->hv < thr && P->hv + s->g * gl_nb_len(P, ni, xi) < thr) {
        return true;
    }
    if (s->method == RMK_GRADLIMIT_EDGE) {
        return false;
    }
    if (s->h0[P->sv] < thr && gl_nb_cj(s, P, ni, xi) < thr) {
        return true;
    }
    for (w = 1u; w < 5u; w += 2u) { /* bound: 2 sides (their corners wn[1], wn[3]) */
        rmk_index k = wn[w];
        if (k != RMK_NONE && s->vx[k].pos == RMK_NONE) {
            rmk_index sk = s->vx[k].src;
            if (s->h0[sk] < thr && gl_cone(s, P, ni, mo, xi, sk) < thr) {
                return true;
            }
        }
    }
    return false;
}

/* Relaxes neighbour n_k = i = wn[2] of the vertex just frozen, j = P->v,
 * over its two triangles of the fan (fewer at an end of an open fan);
 * wn[0..4] is its window n_{k-2} .. n_{k+2} and win[d] tells whether the
 * spoke (v, wn[d]) is interior. A straight line from a source can only
 * reach i through a triangle across its edge opposite i, and only if that
 * edge is interior. */
static void gl_relax_nb(gl_state *s, const gl_popped *P, const rmk_index *wn, const bool *win)
{
    const rmk_real *xy = s->m->xy;
    gl_nb nbi;
    gl_nb *ni = &nbi;
    rmk_index i = wn[2];
    const rmk_real *xi = &xy[2u * (size_t)i];
    bool i_frozen = s->vx[i].pos == RMK_NONE;
    rmk_index sj = P->sv;
    gl_side sd[2];
    gl_memo mo;
    gl_pair b;
    rmk_real c;
    rmk_real t;
    unsigned w;
    mo.n = 0u;
    ni->h = s->vx[i].h;
    ni->src = s->vx[i].src;
    ni->exact = s->vx[i].exact;
    ni->have = 0u;
    ni->ee = RMK_R(0.0);
    ni->len = RMK_R(0.0);
    ni->cj = RMK_R(0.0);
    ni->c2 = RMK_R(0.0);
    if (i_frozen && !gl_may_reopen(s, P, wn, ni, &mo, xi)) {
        return;
    }
    gl_side_init(s, &sd[0], wn[1], win[1], wn[0]);
    gl_side_init(s, &sd[1], wn[3], win[3], wn[4]);
    b.c1 = P->hv + s->g * gl_nb_len(P, ni, xi);
    b.s1 = sj;
    /* From the source itself the edge is its cone, by the same operations. */
    b.e1 = sj == P->v && P->hv == s->h0[sj];
    b.c2 = RMK_REAL_MAX;
    b.s2 = RMK_NONE;
    if (s->method == RMK_GRADLIMIT_CONE) {
        rmk_real cj = gl_nb_cj(s, P, ni, xi);
        bool seen = false;
        if (sd[0].open) { /* (i, v, n_{k-1}) */
            gl_sector_init(&sd[0].sc, xi, P->xv, &xy[2u * (size_t)sd[0].k]);
            sd[0].cj_seen = gl_in_sector(&sd[0].sc, &xy[2u * (size_t)sj]);
        }
        if (sd[1].open) { /* (i, n_{k+1}, v) */
            gl_sector_init(&sd[1].sc, xi, &xy[2u * (size_t)sd[1].k], P->xv);
            sd[1].cj_seen = gl_in_sector(&sd[1].sc, &xy[2u * (size_t)sj]);
        }
        seen = sd[0].cj_seen || sd[1].cj_seen;
        /* The triangle updates, floored by the lower of the cones of the
         * sources of j and k (seen through the triangle or not), so they
         * never go below the brute-force value. One is skipped when it
         * cannot matter: if the floor is the cone of src j (ck >= cj) and
         * that cone is taken below anyway (seen), the update is a value
         * >= cj with the source of the edge candidate, so after the cone
         * b is {min(edge, cj), src j} with or without it. */
        for (w = 0u; w < 2u; w++) { /* bound: 2 sides */
            if (sd[w].k_frozen && !(seen && !(gl_cone(s, P, ni, &mo, xi, s->vx[sd[w].k].src) < cj)) &&
                gl_tri_update_k(s, P, sd[w].k, xi, &c, &t)) {
                rmk_index sk = s->vx[sd[w].k].src;
                rmk_real ck = gl_cone(s, P, ni, &mo, xi, sk);
                rmk_real low = cj;
                rmk_index lsrc = sj;
                if (ck < cj) {
                    low = ck;
                    lsrc = sk;
                }
                c = c < low ? low : c; /* at the floor it is that cone exactly */
                gl_pair_add(&b, c, lsrc, c == low);
            }
        }
        if (seen && cj < b.c2) {
            gl_pair_add(&b, cj, sj, true);
        }
        /* A frozen corner is re-opened by what changed: j's value and
         * source and the triangle updates; the other candidates were
         * offered before it froze. */
        if (!i_frozen) {
            gl_try_cone(s, P, ni, &mo, &b, sd, 2u, xi, P->s2v);
            /* One triangle further: the apex o across the spoke (v, k).
             * A line from o (or its sources) that passes the sector test
             * crosses that spoke and stays inside the two triangles. (The
             * sources of k itself need no test here: k offered them to i
             * through this very triangle when it froze.) */
            for (w = 0u; w < 2u; w++) { /* bound: 2 sides */
                rmk_index o = sd[w].o;
                if (sd[w].open && s->vx[o].pos == RMK_NONE) {
                    const rmk_real *xo = &xy[2u * (size_t)o];
                    rmk_real ho = s->vx[o].h;
                    if (ho < b.c2 && gl_in_sector(&sd[w].sc, xo)) {
                        c = ho + s->g * gl_dist(xi, xo);
                        if (c < b.c2) {
                            gl_pair_add(&b, c, s->vx[o].src, false);
                        }
                    }
                    gl_try_cone(s, P, ni, &mo, &b, &sd[w], 1u, xi, s->vx[o].src);
                    gl_try_cone(s, P, ni, &mo, &b, &sd[w], 1u, xi, s->vx[o].src2);
                }
            }
        }
    } else if (s->method == RMK_GRADLIMIT_TRIANGLE) {
        for (w = 0u; w < 2u; w++) { /* bound: 2 sides */
            if (sd[w].k_frozen && gl_tri_update_k(s, P, sd[w].k, xi, &c, &t) && c < b.c1) {
                b.c1 = c;
                b.s1 = t < RMK_R(0.5) ? sj : s->vx[sd[w].k].src;
                b.e1 = false;
            }
        }
    } else {
        /* edges only: b is the edge candidate */
    }
    gl_offer(s, i, &b);
}

/* Puts n (RMK_NONE: an empty slot) at the next position of the ring and
 * relaxes the corner two positions back once its window is complete. */
static void gl_fan_push(gl_state *s, const gl_popped *P, gl_fan *f, rmk_index n, bool spoke_in)
{
    size_t p = f->np;
    size_t slot = p % GL_RING;
    f->ring[slot] = n;
    f->ring[slot + GL_RING] = n;
    f->ring_in[slot] = spoke_in;
    f->ring_in[slot + GL_RING] = spoke_in;
    f->np++;
    if (p >= 4u) {
        slot = (p - 4u) % GL_RING;
        gl_relax_nb(s, P, &f->ring[slot], &f->ring_in[slot]);
    }
}

/* Puts the neighbour n_{nn} met by the walk. */
static void gl_fan_meet(gl_state *s, const gl_popped *P, gl_fan *f, rmk_index n, bool spoke_in)
{
    if (f->nn < GL_HEAD) {
        f->head[f->nn] = n;
    }
    f->nn++;
    gl_fan_push(s, P, f, n, spoke_in);
}

/* Walks the fan of v (frozen just now) and relaxes each neighbour once
 * (see "the fan"). The fan is open iff vtri[v] is a boundary half-edge.
 * At most nt + 1 steps; a walk that does not end as it started (closed or
 * open), or whose triangles do not chain, is an invalid mesh. */
static int gl_relax_fan(gl_state *s, rmk_index v)
{
    const rmk_mesh2 *m = s->m;
    size_t ne = 3u * (size_t)m->nt;
    rmk_index e0 = m->vtri[v];
    rmk_index e = e0;
    rmk_index last = RMK_NONE; /* the neighbour met last */
    size_t steps;
    bool open;
    bool ended = false;
    gl_popped P;
    gl_fan f;
    if ((size_t)e0 >= ne) {
        return RMK_E_INVALID;
    }
    open = m->adj[e0] == RMK_NONE;
    P.v = v;
    P.xv = &m->xy[2u * (size_t)v];
    P.hv = s->vx[v].h;
    P.sv = s->vx[v].src;
    P.s2v = s->vx[v].src2;
    f.np = 0u;
    f.nn = 0u;
    if (open) {
        gl_fan_push(s, &P, &f, RMK_NONE, false);
        gl_fan_push(s, &P, &f, RMK_NONE, false);
    }
    for (steps = 0u; steps <= (size_t)m->nt && !ended; steps++) { /* bound: a fan has <= nt triangles */
        rmk_index ep;
        rmk_index a;
        rmk_index b;
        rmk_index en;
        if ((size_t)e >= ne || m->tri[e] != v || !rmk_mesh2_triangle_live(m, rmk_edge_tri(e))) {
            return RMK_E_INVALID;
        }
        ep = rmk_edge_prev(e);
        a = m->tri[rmk_edge_next(e)];
        b = m->tri[ep];
        if (a >= m->nv || b >= m->nv) {
            return RMK_E_INVALID;
        }
        if (steps == 0u) {
            gl_fan_meet(s, &P, &f, a, !open);
        } else if (a != last) {
            return RMK_E_INVALID; /* t_k does not start where t_{k-1} ended */
        } else {
            /* the triangle continues the fan */
        }
        en = m->adj[ep]; /* rmk_edge_turn_ccw(m, e) */
        if (en == e0) {
            if (open || b != f.head[0] || f.nn < 3u) {
                return RMK_E_INVALID;
            }
            ended = true;
        } else if (en == RMK_NONE) {
            if (!open) {
                return RMK_E_INVALID;
            }
            gl_fan_meet(s, &P, &f, b, false);
            ended = true;
        } else {
            gl_fan_meet(s, &P, &f, b, true);
        }
        last = b;
        e = en;
    }
    if (!ended) {
        return RMK_E_INVALID;
    }
    if (open) {
        gl_fan_push(s, &P, &f, RMK_NONE, false);
        gl_fan_push(s, &P, &f, RMK_NONE, false);
    } else {
        size_t t;
        for (t = 0u; t < GL_HEAD; t++) { /* bound: 4 (n_0 .. n_3 again; nn >= 3) */
            gl_fan_push(s, &P, &f, f.head[t < f.nn ? t : t - f.nn], true);
        }
    }
    return RMK_OK;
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
    void *blk;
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
    blk = rmk_arena_alloc(scratch, nv * sizeof(gl_vert), RMK_ARENA_ALIGN);
    s.heap = (rmk_index *)rmk_arena_alloc(scratch, nv * sizeof(rmk_index), RMK_ARENA_ALIGN);
    s.sq = (rmk_index *)rmk_arena_alloc(scratch, nv * sizeof(rmk_index), RMK_ARENA_ALIGN);
    if (blk == NULL || s.heap == NULL || s.sq == NULL) {
        (void)rmk_arena_rollback(scratch, mark);
        return RMK_E_NOMEM;
    }
    s.vx = (gl_vert *)blk;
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
    /* The static queue, sorted with two key buffers and an index buffer
     * in the bytes of the vertex states (2 reals + 1 index of the 2 reals
     * + 3 indices each has) and the heap as counters (all are set
     * afterwards). */
    {
        rmk_real *ka = (rmk_real *)blk;
        rmk_real *kb = &ka[nv];
        rmk_index *ib = (rmk_index *)(void *)&kb[nv];
        for (v = 0u; v < nv; v++) { /* bound: nv */
            if (rmk_mesh2_vertex_live(mesh, (rmk_index)v)) {
                s.sq[s.nsq] = (rmk_index)v;
                ka[s.nsq] = h0[v];
                s.nsq++;
            }
        }
        gl_sort_static(&s, ka, kb, ib);
    }
    for (v = 0u; v < nv; v++) { /* bound: nv */
        s.vx[v].pos = RMK_NONE;
        s.vx[v].src = (rmk_index)v;
        s.vx[v].h2 = RMK_REAL_MAX;
        s.vx[v].src2 = RMK_NONE;
        s.vx[v].exact = true; /* h0[v] + g |x_v - x_v| = h0[v] */
        if (rmk_mesh2_vertex_live(mesh, (rmk_index)v)) {
            s.vx[v].h = h0[v];
            s.vx[v].pos = GL_STATIC;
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
            rmk_index sv = s.vx[v].src;
            if (rmk_mesh2_vertex_live(mesh, (rmk_index)v)) {
                lowered += s.vx[v].h < h0[v] ? 1u : 0u;
                from_cone += (s.vx[v].h == h0[sv] + s.g * gl_dist(&mesh->xy[2u * v],
                                                                 &mesh->xy[2u * (size_t)sv])) ? 1u : 0u;
            }
        }
        for (v = 0u; v < nv; v++) { /* bound: nv */
            if (rmk_mesh2_vertex_live(mesh, (rmk_index)v)) {
                h_out[v] = s.vx[v].h;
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
