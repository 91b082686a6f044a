"""Arb balls: exact endpoints, exact (de)serialisation, outward conversions to floats, and the powers and
roots that Arb leaves undefined on balls holding 0 (decimal text: :mod:`.decimals`).

Every function states what its output encloses. An arb ball's midpoint and radius are dyadic numbers, so
its endpoints are exact rationals (:func:`endpoints`), independent of the working precision.
"""
from __future__ import annotations

import math
from fractions import Fraction

from flint import arb, ctx, fmpq

BallState = tuple  # (mid mantissa, mid exponent, rad mantissa, rad exponent), Python ints


def dyadic(man: int, exp: int) -> fmpq:
    """man 2^exp, exactly."""
    man, exp = int(man), int(exp)
    return fmpq(man << exp) if exp >= 0 else fmpq(man, 1 << -exp)


def exact(x: arb) -> fmpq:
    """The exact value of an exact ball (a dyadic rational), e.g. ``x.mid()`` or ``x.upper()``."""
    return dyadic(*x.man_exp())


def exact_fraction(x: arb) -> Fraction:
    """:func:`exact` as a ``fractions.Fraction``."""
    q = exact(x)
    return Fraction(int(q.p), int(q.q))


def endpoints(x: arb) -> tuple[fmpq, fmpq]:
    """The exact rational endpoints mid - rad, mid + rad of a finite ball."""
    m, r = exact(x.mid()), exact(x.rad())
    return m - r, m + r


def round_to_bits(q: fmpq, up: bool, bits: int = 53) -> fmpq:
    """``q`` rounded outward (toward +inf if ``up``, else toward -inf) to a dyadic rational with ``bits``
    significant bits."""
    with ctx.workprec(bits):
        x = arb(q)
        return exact(x.upper() if up else x.lower())


def ball_max(xs) -> arb:
    """A ball containing max(x_0, x_1, ...) for every choice of the x_i in their balls (left to right)."""
    out = xs[0]
    for x in xs[1:]:
        out = out.max(x)
    return out


def ball_min(xs) -> arb:
    """A ball containing min(x_0, x_1, ...) for every choice of the x_i in their balls (left to right)."""
    out = xs[0]
    for x in xs[1:]:
        out = out.min(x)
    return out


def between(lo, hi) -> arb:
    """A ball containing the rational interval [lo, hi]."""
    return arb(lo).union(arb(hi))


def state(x: arb) -> BallState:
    """The ball exactly, as four Python ints (python-flint's arb does not pickle)."""
    m, e = x.mid().man_exp()
    r, f = x.rad().man_exp()
    return int(m), int(e), int(r), int(f)


_M53 = 1 << 53


def _odd(man: int, exp: int) -> tuple[int, int]:
    """man 2^exp with man odd (0, 0 for 0), as Arb normalises a dyadic number."""
    if man == 0:
        return 0, 0
    v = (man & -man).bit_length() - 1
    return man >> v, exp + v


def rational_state(x: fmpq) -> BallState:
    """``state(arb(x))`` at 53 bits. A dyadic rational whose numerator has at most 53 bits is exact there
    (radius 0): its state comes from the integers alone (the odd mantissa and its exponent, as Arb
    normalises them); any other ``x`` is the ball arb(x) at 53 bits."""
    p, q = int(x.p), int(x.q)
    if not q & (q - 1) and -_M53 <= p <= _M53:
        return _odd(p, 1 - q.bit_length()) + (0, 0)
    with ctx.workprec(53):
        return state(arb(x))


_frexp, _ldexp = math.frexp, math.ldexp
_RAD_BITS = 29  # below Arb's 30-bit radius mantissa: such a radius converts exactly (see :func:`stable`)


def float_state(m: float, r: float) -> BallState:
    """The state of a ball that holds [m - r, m + r] (m, r finite floats, r >= 0): midpoint m exactly, radius
    r rounded up to 29 significant bits — so :func:`from_state` rebuilds it exactly and :func:`stable` keeps it
    (its radius is within a factor 1 + 2^-28 of r)."""
    a, b = m.as_integer_ratio()  # lowest terms: a is odd when b > 1
    mid = (a, 1 - b.bit_length()) if b > 1 else _odd(a, 0)
    if r == 0.0:
        return mid + (0, 0)
    f, k = _frexp(r)  # r = f 2^k, 1/2 <= f < 1
    x = _ldexp(f, _RAD_BITS)  # exact: a float times a power of two
    man = int(x)
    if man != x:
        man += 1
    return mid + _odd(man, k - _RAD_BITS)


def float_ball(m: float, r: float) -> arb:
    """The ball of :func:`float_state` (for finite m, r >= 0; otherwise ``arb(m, r)``)."""
    if m - m == 0.0 and r - r == 0.0 and r >= 0.0:
        return from_state(float_state(m, r))
    return arb(m, r)


def from_state(s: BallState) -> arb:
    """The ball of :func:`state`: the midpoint exactly, the radius exactly or rounded up (Arb's 30-bit radius
    mantissa), so the ball contains the original."""
    m, e, r, f = s
    if r == 0:
        if -_M53 < m < _M53 and -1000 < e < 900:  # m 2^e is a float exactly, and arb(float) is exact
            return arb(math.ldexp(m, e))
        return arb((m, e))
    return arb((m, e), (r, f))


def float_down(x: arb) -> float:
    """A float <= every point of the ball x."""
    return math.nextafter(float(x.lower()), -math.inf)


def float_up(x: arb) -> float:
    """A float >= every point of the ball x."""
    return math.nextafter(float(x.upper()), math.inf)


def stable(x: arb) -> arb:
    """The ball a pickle of x rebuilds (:func:`from_state` rounds a radius with a 30-bit mantissa up by one
    unit of its last bit; anything else comes back exactly, and so does the result): x itself, or x with that
    larger radius. Boxes are compared for meeting in this form."""
    r, _f = x.rad().man_exp()
    if int(r).bit_length() < 30:
        return x
    return from_state(state(x))


def bits_below_point(x: arb) -> int:
    """How far below the binary point the ball's midpoint and radius reach (0 if not at all): a working
    precision that many bits above the ball's magnitude keeps arithmetic with it exact to its last bit."""
    out = -int(x.mid().man_exp()[1])
    if x.rad() != 0:
        out = max(out, -int(x.rad().man_exp()[1]))
    return max(out, 0)


def arb_poly_of(p) -> "arb_poly":
    """The rational polynomial ``p`` (an ``fmpq_poly``) as an ``arb_poly``, each coefficient a ball containing
    it at the working precision."""
    from flint import arb_poly

    return arb_poly([arb(p[i]) for i in range(p.degree() + 1)])


def holding_precision(x: arb) -> int:
    """A working precision at which the ball's midpoint is exact (for printing without re-rounding)."""
    m, _e = x.mid().man_exp()
    return max(256, abs(int(m)).bit_length() + 64)


# -- powers and roots of balls holding 0 ------------------------------------------------------------------
def sqrt_nonnegative(x: arb) -> arb:
    """A ball containing sqrt(y) for every y >= 0 in the ball ``x`` (the part of x below 0 is ignored).

    Arb's sqrt of a ball that reaches 0 or below is NaN; this gives [0, sqrt(upper)] there instead. A NaN or
    infinite ``x`` (nothing known) gives NaN, never 0."""
    if not x.is_finite():
        return arb.nan()
    if x.lower() > 0:
        return x.sqrt()
    top = x.upper()
    if not top > 0:
        return arb(0)
    return arb(0).union(top.sqrt().upper())


def pow_ball(x, k: int):
    """A ball containing y**k for every y in the ball ``x`` (k an integer >= 0; exact numbers pass through).

    python-flint's ``arb ** int`` is NaN for a ball whose midpoint is exactly 0 and whose radius is not
    (python-flint issues #8, #426): ``arb(0, 1) ** 1`` is NaN. For a ball that may contain 0 the power is
    taken from the endpoints instead (y**k is monotone on each side of 0), which also keeps an even power
    nonnegative up to rounding."""
    if not isinstance(x, arb):
        return x ** k
    if k < 0:
        raise ValueError(f"pow_ball: exponent {k} < 0")
    if k == 0:
        return arb(1)
    if not x.is_finite():
        return arb.nan()
    lo, hi = x.lower(), x.upper()
    if lo > 0 or hi < 0:
        return x ** k
    if k % 2:
        return (lo ** k).union(hi ** k)
    return arb(0).union(abs(lo).max(abs(hi)) ** k)

