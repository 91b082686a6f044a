"""Arb balls as machine-readable intervals: ``["lo", "hi"]`` decimal strings, rounded outward."""
from __future__ import annotations

from fractions import Fraction

from flint import arb, fmpq


def _exact(x: arb) -> Fraction:
    man, exp = x.man_exp()
    man, exp = int(man), int(exp)
    return Fraction(man * 2 ** exp) if exp >= 0 else Fraction(man, 2 ** -exp)


def _digits10(n: int) -> int:
    return len(str(abs(n)))


def decimal_string(q: Fraction, digits: int, up: bool) -> str:
    """``q`` rounded to ``digits`` significant decimal digits, toward +inf if ``up`` else toward -inf."""
    if q == 0:
        return "0"
    a = abs(q)
    e10 = _digits10(a.numerator) - _digits10(a.denominator)
    if Fraction(10) ** e10 > a:
        e10 -= 1
    while Fraction(10) ** (e10 + 1) <= a:
        e10 += 1
    shift = digits - 1 - e10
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
    return [decimal_string(_exact(x.lower()), digits, up=False), decimal_string(_exact(x.upper()), digits, up=True)]


def interval_of_rational(q: fmpq, digits: int = 20) -> list[str]:
    f = Fraction(int(q.p), int(q.q))
    return [decimal_string(f, digits, up=False), decimal_string(f, digits, up=True)]
