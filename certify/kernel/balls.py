"""Arb balls: exact endpoints, exact (de)serialisation, outward conversions to floats and to decimal text,
and the powers and roots that Arb leaves undefined on balls holding 0.

Every function states what its output encloses. An arb ball's midpoint and radius are dyadic numbers, so
its endpoints are exact rationals (:func:`endpoints`), independent of the working precision.
"""
from __future__ import annotations

import math
from fractions import Fraction

from flint import arb, fmpq

BallState = tuple  # (mid mantissa, mid exponent, rad mantissa, rad exponent), Python ints


def exact(x: arb) -> fmpq:
    """The exact value of an exact ball (a dyadic rational), e.g. ``x.mid()`` or ``x.upper()``."""
    man, exp = x.man_exp()
    man, exp = int(man), int(exp)
    return fmpq(man << exp) if exp >= 0 else fmpq(man, 1 << -exp)


def exact_fraction(x: arb) -> Fraction:
    """:func:`exact` as a ``fractions.Fraction``."""
    q = exact(x)
    return Fraction(int(q.p), int(q.q))


def endpoints(x: arb) -> tuple[fmpq, fmpq]:
    """The exact rational endpoints mid - rad, mid + rad of a finite ball."""
    m, r = exact(x.mid()), exact(x.rad())
    return m - r, m + r


def between(lo, hi) -> arb:
    """A ball containing the rational interval [lo, hi]."""
    return arb(lo).union(arb(hi))


def state(x: arb) -> BallState:
    """The ball exactly, as four Python ints (python-flint's arb does not pickle)."""
    m, e = x.mid().man_exp()
    r, f = x.rad().man_exp()
    return int(m), int(e), int(r), int(f)


def from_state(s: BallState) -> arb:
    """The ball of :func:`state`: the midpoint exactly, the radius exactly or rounded up (Arb's 30-bit radius
    mantissa), so the ball contains the original."""
    m, e, r, f = s
    if r == 0:
        return arb((m, e))
    return arb((m, e), (r, f))


def float_down(x: arb) -> float:
    """A float <= every point of the ball x."""
    return math.nextafter(float(x.lower()), -math.inf)


def float_up(x: arb) -> float:
    """A float >= every point of the ball x."""
    return math.nextafter(float(x.upper()), math.inf)


# -- decimal text -----------------------------------------------------------------------------------------
def _digits10(n: int) -> int:
    return len(str(abs(n)))


def _magnitude(q: Fraction) -> int:
    """floor(log10(q)) for q > 0."""
    e = _digits10(q.numerator) - _digits10(q.denominator)
    while Fraction(10) ** e > q:
        e -= 1
    while Fraction(10) ** (e + 1) <= q:
        e += 1
    return e


def decimal_string(q, digits: int, up: bool) -> str:
    """The rational ``q`` rounded to ``digits`` significant decimal digits, toward +inf if ``up`` else toward
    -inf (plain notation for exponents -6..20, else ``1.5e-30``)."""
    q = Fraction(q) if not hasattr(q, "p") else Fraction(int(q.p), int(q.q))
    if q == 0:
        return "0"
    shift = digits - 1 - _magnitude(abs(q))
    scaled = q * Fraction(10) ** shift
    n = scaled.numerator // scaled.denominator  # floor
    if up and Fraction(n) != scaled:
        n += 1
    sign = "-" if n < 0 else ""
    s = str(abs(n))
    exp = -shift  # value = n * 10^exp
    point = len(s) + exp  # position of the decimal point within s
    if -6 <= point - 1 < 21:
        if point <= 0:
            body = "0." + "0" * (-point) + s
        elif point >= len(s):
            body = s + "0" * (point - len(s))
        else:
            body = s[:point] + "." + s[point:]
        if "." in body:
            body = body.rstrip("0").rstrip(".")
        return sign + body
    mant = s[0] + ("." + s[1:].rstrip("0") if s[1:].rstrip("0") else "")
    return f"{sign}{mant}e{point - 1}"


def interval(x: arb, digits: int = 20) -> list[str]:
    """``[lo, hi]``: decimal strings with lo <= every point of the ball ``x`` <= hi."""
    if not x.is_finite():
        raise ValueError("ball is not finite")
    lo, hi = endpoints(x)
    return [decimal_string(lo, digits, up=False), decimal_string(hi, digits, up=True)]


def interval_of_rational(q, digits: int = 20) -> list[str]:
    """``[lo, hi]`` decimal strings with lo <= q <= hi."""
    return [decimal_string(q, digits, up=False), decimal_string(q, digits, up=True)]


def _nearest(q: Fraction, digits: int) -> Fraction:
    if q == 0:
        return q
    shift = digits - 1 - _magnitude(abs(q))
    scale = Fraction(10) ** shift
    return Fraction(round(q * scale)) / scale


def ball_repr(x, digits: int = 10) -> str:
    """A readable, rigorous text for a ball: ``"[0.3333333333 ± 3.4e-11]"``, or ``"0.5"`` when exact.

    The midpoint is printed with at most ``digits`` significant digits (fewer when the ball is wide), and the
    printed radius is rounded up so that the printed interval [mid - rad, mid + rad] contains the whole ball.
    Exact values that fit in 30 digits are printed alone. Accepts an arb or an fmpq."""
    if isinstance(x, fmpq):
        lo = hi = Fraction(int(x.p), int(x.q))
    else:
        x = arb(x)
        if x.is_nan():
            return "[nan]"
        if not x.is_finite():
            return "[± inf]"
        a, b = endpoints(x)
        lo, hi = Fraction(int(a.p), int(a.q)), Fraction(int(b.p), int(b.q))
    mid = (lo + hi) / 2
    width = hi - lo
    if width == 0:
        text = decimal_string(mid, 30, up=True)
        if Fraction(text) == mid:
            return text
    if width and mid:  # no digits beyond the ball's accuracy
        digits = max(1, min(digits, _magnitude(abs(mid) / width) + 2))
    m = _nearest(mid, digits)
    rad = max(hi - m, m - lo)
    if rad == 0:
        return decimal_string(m, digits + 1, up=True)
    return f"[{decimal_string(m, digits + 1, up=True)} ± {decimal_string(rad, 2, up=True)}]"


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

