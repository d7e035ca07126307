/*
 * rmk_predicates.c - exact orientation, certain-or-silent in-circle.
 *
 * Error-free transformations (valid for round-to-nearest, no overflow):
 *   two_sum(a, b)     = x + y exactly, x = fl(a + b)          (Knuth)
 *   two_product(a, b) = x + y exactly, x = fl(a * b)          (Dekker, with
 *                       Veltkamp's split by 2^ceil(p/2) + 1)
 * An expansion is a sum of non-overlapping components in increasing
 * magnitude; its sign is the sign of its largest non-zero component.
 * -ffp-contract=off keeps the compiler from fusing the products, which
 * these identities rely on.
 */
#include "rmk_predicates.h"
#include "rmk_math.h"

#define EPS RMK_PRED_EPS /* half an ulp of 1 (rmk_predicates.h) */
#if RMK_REAL_DOUBLE
#define SPLITTER RMK_R(134217729.0)        /* 2^27 + 1 */
#else
#define SPLITTER RMK_R(4097.0)             /* 2^12 + 1 */
#endif
/* Shewchuk's first-stage error bound of the in-circle determinant (that of
 * the orientation, RMK_ORIENT2D_ERRBOUND, is in the header). */
#define ICC_ERRBOUND ((RMK_R(10.0) + RMK_R(96.0) * EPS) * EPS)

static void two_sum(rmk_real a, rmk_real b, rmk_real *x, rmk_real *y)
{
    rmk_real s = a + b;
    rmk_real bv = s - a;
    rmk_real av = s - bv;
    *x = s;
    *y = (a - av) + (b - bv);
}

static void two_diff(rmk_real a, rmk_real b, rmk_real *x, rmk_real *y)
{
    rmk_real d = a - b;
    rmk_real bv = a - d;
    rmk_real av = d + bv;
    *x = d;
    *y = (a - av) + (bv - b);
}

static void split(rmk_real a, rmk_real *hi, rmk_real *lo)
{
    rmk_real c = SPLITTER * a;
    rmk_real big = c - a;
    *hi = c - big;
    *lo = a - *hi;
}

static void two_product(rmk_real a, rmk_real b, rmk_real *x, rmk_real *y)
{
    rmk_real p = a * b;
    rmk_real ah, al, bh, bl;
    split(a, &ah, &al);
    split(b, &bh, &bl);
    *x = p;
    *y = al * bl - (((p - ah * bh) - al * bh) - ah * bl);
}

/* Adds b to the expansion e[0..n) in place (grow-expansion with zero
 * elimination); returns the new length, at most n + 1. */
static unsigned grow(rmk_real *e, unsigned n, rmk_real b)
{
    rmk_real q = b;
    unsigned i;
    unsigned k = 0u;
    for (i = 0u; i < n; i++) { /* bound: n <= 16 expansion terms */
        rmk_real hi, lo;
        two_sum(q, e[i], &hi, &lo);
        q = hi;
        if (lo != RMK_R(0.0)) {
            e[k++] = lo;
        }
    }
    if (q != RMK_R(0.0)) {
        e[k++] = q;
    }
    return k;
}

/* Sign of the exact value of (a0 + a1)(b0 + b1) - (c0 + c1)(d0 + d1). */
static int exact_det2(const rmk_real a[2], const rmk_real b[2], const rmk_real c[2],
                      const rmk_real d[2])
{
    rmk_real e[17]; /* 16 product terms, the expansion never exceeds 16 + 1 */
    unsigned n = 0u;
    unsigned i;
    unsigned j;
    for (i = 0u; i < 2u; i++) {     /* bound: 2 x 2 x 2 products, 2 terms each */
        for (j = 0u; j < 2u; j++) { /* bound: 2 */
            rmk_real x, y;
            two_product(a[i], b[j], &x, &y);
            n = grow(e, n, y);
            n = grow(e, n, x);
            two_product(c[i], d[j], &x, &y);
            n = grow(e, n, -y);
            n = grow(e, n, -x);
        }
    }
    if (n == 0u) {
        return 0;
    }
    return e[n - 1u] > RMK_R(0.0) ? 1 : -1;
}

int rmk_orient2d(const rmk_real *a, const rmk_real *b, const rmk_real *c)
{
    int sign = rmk_orient2d_filter(a[0] - c[0], a[1] - c[1], b[0] - c[0], b[1] - c[1]);
    rmk_real acx[2], bcy[2], acy[2], bcx[2];
    if (sign != 0) {
        return sign;
    }
    /* Exact: (a - c) and (b - c) as two-term expansions. */
    two_diff(a[0], c[0], &acx[1], &acx[0]);
    two_diff(b[1], c[1], &bcy[1], &bcy[0]);
    two_diff(a[1], c[1], &acy[1], &acy[0]);
    two_diff(b[0], c[0], &bcx[1], &bcx[0]);
    return exact_det2(acx, bcy, acy, bcx);
}

int rmk_incircle_certain(const rmk_real *a, const rmk_real *b, const rmk_real *c, const rmk_real *d)
{
    rmk_real adx = a[0] - d[0], ady = a[1] - d[1];
    rmk_real bdx = b[0] - d[0], bdy = b[1] - d[1];
    rmk_real cdx = c[0] - d[0], cdy = c[1] - d[1];
    rmk_real bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
    rmk_real cdxady = cdx * ady, adxcdy = adx * cdy;
    rmk_real adxbdy = adx * bdy, bdxady = bdx * ady;
    rmk_real alift = adx * adx + ady * ady;
    rmk_real blift = bdx * bdx + bdy * bdy;
    rmk_real clift = cdx * cdx + cdy * cdy;
    rmk_real det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
    rmk_real permanent = (rmk_abs(bdxcdy) + rmk_abs(cdxbdy)) * alift +
                         (rmk_abs(cdxady) + rmk_abs(adxcdy)) * blift +
                         (rmk_abs(adxbdy) + rmk_abs(bdxady)) * clift;
    rmk_real bound = ICC_ERRBOUND * permanent;
    if (det > bound) {
        return 1;
    }
    if (-det > bound) {
        return -1;
    }
    return 0;
}

/* Do the closed intervals [a0, a1] and [b0, b1] (either order) meet? */
static bool spans_meet(rmk_real a0, rmk_real a1, rmk_real b0, rmk_real b1)
{
    rmk_real alo = rmk_min(a0, a1);
    rmk_real ahi = rmk_max(a0, a1);
    rmk_real blo = rmk_min(b0, b1);
    rmk_real bhi = rmk_max(b0, b1);
    return !(ahi < blo) && !(bhi < alo);
}

bool rmk_segments_meet(const rmk_real *a, const rmk_real *b, const rmk_real *c, const rmk_real *d)
{
    int o1;
    int o2;
    int o3;
    int o4;
    if (!spans_meet(a[0], b[0], c[0], d[0]) || !spans_meet(a[1], b[1], c[1], d[1])) {
        return false;
    }
    o1 = rmk_orient2d(a, b, c);
    o2 = rmk_orient2d(a, b, d);
    if (o1 == 0 && o2 == 0) {
        return true; /* on one line, and the boxes meet: they overlap */
    }
    o3 = rmk_orient2d(c, d, a);
    o4 = rmk_orient2d(c, d, b);
    return o1 * o2 <= 0 && o3 * o4 <= 0;
}
