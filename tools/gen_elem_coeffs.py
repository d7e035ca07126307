#!/usr/bin/env python3
"""gen_elem_coeffs.py - tables and constants of kernel/rmk_elem.c and the
reference values of tests/test_elem.c, computed with Python's exact
rationals (fractions) and 80-digit decimal arithmetic (no libm, no numpy).

    python3 tools/gen_elem_coeffs.py kernel > kernel_tables.txt
    python3 tools/gen_elem_coeffs.py tests  > test_tables.txt

The output is pasted between the "generated" markers of the two files.
Every constant is printed as a C99 hexadecimal literal: the exact bits,
rounded to nearest-even from a value with 80 significant decimal digits.
"""
import sys
from decimal import Decimal, getcontext
from fractions import Fraction

getcontext().prec = 80
LN2 = Decimal(2).ln()

# (significand bits, least normal exponent, C suffix)
TYPES = {"d": (53, -1022, ""), "f": (24, -126, "f")}


def round_bin(v, kind):
    """v (Fraction) rounded to nearest-even in the binary format `kind`."""
    p, emin, _ = TYPES[kind]
    if v == 0:
        return Fraction(0)
    neg = v < 0
    a = -v if neg else v
    e = a.numerator.bit_length() - a.denominator.bit_length()
    if Fraction(2) ** e > a:
        e -= 1
    while Fraction(2) ** (e + 1) <= a:
        e += 1
    e = max(e, emin)  # subnormals keep the exponent of the least normal
    scale = Fraction(2) ** (p - 1 - e)
    m = a * scale
    q, r = divmod(m.numerator, m.denominator)
    r2 = 2 * r
    if r2 > m.denominator or (r2 == m.denominator and (q & 1)):
        q += 1
    res = Fraction(q) / scale
    return -res if neg else res


def lit(v, kind):
    """C literal of an exactly representable value."""
    suffix = TYPES[kind][2]
    f = float(v)  # exact: float and double values are doubles
    assert Fraction(f) == v
    if f == 0.0:
        return "0.0" + suffix
    return f.hex() + suffix


def dlog2(x):
    return Decimal(x.numerator) / Decimal(x.denominator)


def frac(d):
    return Fraction(d)


def log2_exact(x):  # x: Fraction > 0 -> Fraction (80 digits)
    return frac(dlog2(x).ln() / LN2)


def exp2_exact(t):  # t: Fraction -> Fraction (80 digits)
    return frac((dlog2(t) * LN2).exp())


def hi_lo(v, kind):
    hi = round_bin(v, kind)
    lo = round_bin(v - hi, kind)
    return hi, lo


def kernel(kind):
    out = []
    sfx = "D" if kind == "d" else "F"
    out.append("/* log2(1 + i/64), i = 0..64, as hi + lo. */")
    out.append("static const rmk_real elem_log2_tab[65][2] = {")
    for i in range(65):
        v = log2_exact(1 + Fraction(i, 64))
        if i == 0:
            v = Fraction(0)
        if i == 64:
            v = Fraction(1)
        hi, lo = hi_lo(v, kind)
        out.append("    {%s, %s}," % (lit(hi, kind), lit(lo, kind)))
    out.append("};")
    out.append("/* 2^(j/32), j = 0..31, as hi + lo. */")
    out.append("static const rmk_real elem_exp2_tab[32][2] = {")
    for j in range(32):
        v = exp2_exact(Fraction(j, 32)) if j else Fraction(1)
        hi, lo = hi_lo(v, kind)
        out.append("    {%s, %s}," % (lit(hi, kind), lit(lo, kind)))
    out.append("};")
    inv = frac(1 / LN2)
    hi, lo = hi_lo(inv, kind)
    out.append("#define ELEM_INVLN2_HI %s /* 1/ln 2 */" % lit(hi, kind))
    out.append("#define ELEM_INVLN2_LO %s" % lit(lo, kind))
    # 2 atanh(s) = 2s (1 + z/3 + z^2/5 + ...), z = s^2
    nat = 4 if kind == "d" else 2
    for k in range(1, nat + 1):
        out.append("#define ELEM_ATANH_C%d %s /* 1/%d */" % (k, lit(round_bin(Fraction(1, 2 * k + 1), kind), kind), 2 * k + 1))
    # 2^u - 1 = sum_k (u ln 2)^k / k!
    nex = 7 if kind == "d" else 4
    fact = 1
    ln2 = frac(LN2)
    for k in range(1, nex + 1):
        fact *= k
        out.append("#define ELEM_EXP2_C%d %s /* ln(2)^%d / %d! */" % (k, lit(round_bin(ln2 ** k / fact, kind), kind), k, k))
    return "\n".join(out)


class Lcg:
    """A fixed 64-bit LCG (Knuth MMIX constants) for the test inputs."""
    def __init__(self, seed):
        self.s = seed

    def next(self):
        self.s = (self.s * 6364136223846793005 + 1442695040888963407) % 2 ** 64
        return self.s >> 11  # 53 bits

    def unit(self):
        return Fraction(self.next(), 2 ** 53)


def tests(kind):
    rng = Lcg(2024 if kind == "d" else 1977)
    rows = []

    def val(v):
        return round_bin(v, kind)
    # log2 on x = 2^e * m, e in [-100, 100] (float: [-120, 120]), m in [0.5, 2)
    emax = 100 if kind == "d" else 120
    for _ in range(48):
        e = int(rng.unit() * (2 * emax + 1)) - emax
        x = val((Fraction(1, 2) + rng.unit() * Fraction(3, 2)) * Fraction(2) ** e)
        rows.append(("ELEM_REF_LOG2", x, 0, val(log2_exact(x))))
    # log2 close to 1 (the hard region for relative error)
    for _ in range(16):
        x = val(1 + (rng.unit() - Fraction(1, 2)) * Fraction(1, 2 ** 20 if kind == "d" else 2 ** 10))
        if x == 1:
            continue
        rows.append(("ELEM_REF_LOG2", x, 0, val(log2_exact(x))))
    # exp2 on t in [-tmax, tmax]
    tmax = 1000 if kind == "d" else 120
    for _ in range(48):
        t = val((2 * rng.unit() - 1) * tmax)
        rows.append(("ELEM_REF_EXP2", t, 0, val(exp2_exact(t))))
    for _ in range(16):  # small arguments
        t = val((2 * rng.unit() - 1) * Fraction(1, 64))
        rows.append(("ELEM_REF_EXP2", t, 0, val(exp2_exact(t))))
    # pow: x in [2^-30, 2^30], y in [-8, 8], plus large |y| near 1
    xe = 30 if kind == "d" else 14  # keeps |y log2 x| <= 8 (xe + 1) in range
    for i in range(64):
        if i < 48:
            x = val(Fraction(2) ** int(rng.unit() * (2 * xe + 1) - xe) * (1 + rng.unit()))
            y = val((2 * rng.unit() - 1) * 8)
        else:
            x = val(1 + (rng.unit() - Fraction(1, 2)) * Fraction(1, 2 ** 12))
            y = val((2 * rng.unit() - 1) * (2 ** 16 if kind == "d" else 2 ** 8))
        t = dlog2(x).ln() * dlog2(y)
        r = frac(t.exp())
        p_bits, emin, _ = TYPES[kind]
        assert Fraction(2) ** emin <= r < Fraction(2) ** (-emin), (x, y)
        rows.append(("ELEM_REF_POW", x, y, val(r)))
    lines = ["static const elem_ref elem_ref_tab[] = {"]
    for op, x, y, r in rows:
        lines.append("    {%s, %s, %s, %s}," % (op, lit(x, kind), lit(y, kind), lit(r, kind)))
    lines.append("};")
    return "\n".join(lines)


def main():
    what = sys.argv[1] if len(sys.argv) > 1 else "kernel"
    gen = kernel if what == "kernel" else tests
    print("#if RMK_REAL_DOUBLE")
    print(gen("d"))
    print("#else")
    print(gen("f"))
    print("#endif")


if __name__ == "__main__":
    main()
