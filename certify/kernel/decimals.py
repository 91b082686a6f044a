"""Exact decimal text of rationals and Arb balls: every printed number is rounded outward (an interval
``["lo", "hi"]`` contains the ball), and integers of any size are written without Python's 4300-digit limit.

The one home of decimal formatting in certify: ``--json`` intervals, table cells, SVG numbers, error
messages. Nothing here decides anything.
"""
from __future__ import annotations

from fractions import Fraction

from flint import arb, fmpq

from .balls import exact_fraction as _exact


def _digits10(n: int) -> int:
    """The number of decimal digits of |n| (1 for 0), for integers of any size."""
    n = abs(n)
    if n.bit_length() < 13000:
        return len(str(n))
    k = int(n.bit_length() * 0.30102999566398120)  # log10(2); exact up to a correction of one digit
    while 10 ** k <= n:
        k += 1
    while k > 1 and 10 ** (k - 1) > n:
        k -= 1
    return k

def int_str(n: int) -> str:
    """str(n) for integers of any size (Python refuses more than 4300 digits by default)."""
    if n < 0:
        return "-" + int_str(-n)
    if n.bit_length() < 13000:
        return str(n)
    half = _digits10(n) // 2
    hi, lo = divmod(n, 10 ** half)
    return int_str(hi) + int_str(lo).rjust(half, "0")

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
    s = int_str(abs(n))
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

def ends(x: arb) -> tuple[Fraction, Fraction]:
    """The exact ends mid - rad, mid + rad of a finite ball (independent of ctx.prec)."""
    if not x.is_finite():
        raise ValueError("ball is not finite")
    m, r = _exact(x.mid()), _exact(x.rad())
    return m - r, m + r

def rounded(q: Fraction, digits: int | None, up: bool) -> Fraction:
    """``q`` rounded to ``digits`` significant decimal digits toward +inf (``up``) or -inf; ``digits``
    None: q itself (for printing a dyadic number exactly)."""
    if digits is None or q == 0:
        return q
    shift = digits - 1 - _magnitude(abs(q))
    scale = Fraction(10) ** shift
    scaled = q * scale
    n = scaled.numerator // scaled.denominator
    if up and n != scaled:
        n += 1
    return Fraction(n) / scale

def _decimal_scale(q: Fraction) -> tuple[int, int]:
    """(k, r): q's denominator is 2^a 5^b r with r free of 2 and 5, k = max(a, b) (q 10^k is an integer
    when r = 1)."""
    den, k = q.denominator, 0
    for p in (2, 5):
        e = 0
        while den % p == 0:
            den //= p
            e += 1
        k = max(k, e)
    return k, den


def terminates(q: Fraction) -> bool:
    """Whether the rational ``q`` has a finite decimal expansion."""
    return _decimal_scale(q)[1] == 1


def decimal_nearest(q: Fraction, digits: int) -> str:
    """``q`` rounded to the nearest decimal with ``digits`` significant digits (the lower one on a tie)."""
    lo = decimal_string(q, digits, up=False)
    hi = decimal_string(q, digits, up=True)
    return lo if abs(Fraction(lo) - q) <= abs(Fraction(hi) - q) else hi


def exact_decimal(q: Fraction) -> str:
    """A number with a finite decimal expansion (a dyadic rational: every arb end point), written exactly."""
    if q == 0:
        return "0"
    k, den = _decimal_scale(q)
    if den != 1:
        raise ValueError(f"{q} has no finite decimal expansion")
    n = abs(q) * 10 ** k  # an integer
    return decimal_string(q, _digits10(int(n)), up=True)

def interval(x: arb, digits: int | None = 20) -> list[str]:
    """``[lo, hi]``: decimal strings with lo <= every point of the ball ``x`` <= hi, each with at most
    ``digits`` significant digits (``None``: the ball's own ends, exactly)."""
    lo, hi = ends(x)
    if digits is None:
        return [exact_decimal(lo), exact_decimal(hi)]
    return [decimal_string(lo, digits, up=False), decimal_string(hi, digits, up=True)]

def separating_digits(items: list, digits: int = 20, exact=frozenset()) -> list:
    """Significant digits per item for printing it rounded outward (:func:`interval`) without making it
    meet an item it does not meet. An item is ``(kind, ranges)``: ``ranges`` one (lo, hi) pair of balls
    per coordinate, the range [lower end of lo, upper end of hi] (a ball x is (x, x)); ``kind`` "box" or
    "range" — two "range" items are never compared. Every item starts at ``digits`` (those whose index
    is in ``exact``: printed exactly, ``None``); both items of a pair whose printed boxes meet while
    their exact boxes do not get twice the digits, up to their exact value (``None``). The printed boxes
    of the result meet exactly when the exact ones do."""
    boxes = [[(ends(lo)[0], ends(hi)[1]) for lo, hi in ranges] for _kind, ranges in items]
    kinds = [kind for kind, _ranges in items]
    n = len(boxes)
    dig = [None if k in exact else digits for k in range(n)]

    def printed(k):
        d = dig[k]
        return [(rounded(lo, d, False), rounded(hi, d, True)) for lo, hi in boxes[k]]

    def apart(p, q):
        return any(a[1] < b[0] or b[1] < a[0] for a, b in zip(p, q))

    def more(k) -> bool:
        if dig[k] is None:
            return False
        if printed(k) == boxes[k]:
            dig[k] = None  # exact already: say so
        else:
            dig[k] *= 2
        return True

    while True:
        shown = [printed(k) for k in range(n)]
        order = sorted(range(n), key=lambda k: shown[k][0][0])
        changed = False
        active: list[int] = []
        for k in order:
            active = [j for j in active if shown[j][0][1] >= shown[k][0][0]]
            for j in active:
                if kinds[j] == kinds[k] == "range" or apart(shown[j], shown[k]) or not apart(boxes[j], boxes[k]):
                    continue
                for m in (j, k):
                    changed |= more(m)
            active.append(k)
        if not changed:
            return dig

def decimal_up_within(q, bound, digits: int = 20) -> str:
    """A decimal string >= q and <= bound (rationals, q <= bound), with ``digits`` significant digits or as
    many more as that needs (doubling, up to 4000 and then the last rounding up)."""
    f, b = _fraction(q), _fraction(bound)
    while True:
        s = decimal_string(f, digits, up=True)
        if Fraction(s) <= b or digits > 4000:
            return s
        digits *= 2


def _fraction(q) -> Fraction:
    return Fraction(int(q.p), int(q.q)) if hasattr(q, "p") else Fraction(q)


def interval_of_rational(q, digits: int = 20) -> list[str]:
    """``[lo, hi]`` decimal strings with lo <= q <= hi (q an fmpq or Fraction)."""
    f = _fraction(q)
    return [decimal_string(f, digits, up=False), decimal_string(f, digits, up=True)]

def ball_repr(x, digits: int = 10) -> str:
    """A readable, rigorous text for a ball: ``"[0.3333333333 ± 3.4e-11]"``, or ``"0.5"`` when exact.

    The midpoint is printed with at most ``digits`` significant digits (fewer when the ball is wide), and the
    printed radius is rounded up so that the printed interval [mid - rad, mid + rad] contains the whole
    ball (rounding the midpoint is paid for in the radius). Exact values that fit in ``digits`` digits are
    printed alone. Accepts an arb or an fmpq."""
    if isinstance(x, fmpq):
        lo = hi = Fraction(int(x.p), int(x.q))
    else:
        x = arb(x)
        if x.is_nan():
            return "[nan]"
        if not x.is_finite():
            return "[± inf]"
        lo, hi = _exact(x.lower()), _exact(x.upper())
    mid = (lo + hi) / 2
    width = hi - lo
    if width == 0:
        text = decimal_string(mid, 30, up=True)
        if Fraction(text) == mid:  # an exact short decimal (an integer, 0.5, 1.25e-7): print it as it is
            return text
    if width and mid:  # no digits beyond the ball's accuracy
        digits = max(1, min(digits, _magnitude(abs(mid) / width) + 2))
    m = _nearest(mid, digits)
    rad = max(hi - m, m - lo)
    if rad == 0:
        return decimal_string(m, digits + 1, up=True)
    return f"[{decimal_string(m, digits + 1, up=True)} ± {decimal_string(rad, 2, up=True)}]"

def _magnitude(q: Fraction) -> int:
    """floor(log10(q)) for q > 0."""
    e = _digits10(q.numerator) - _digits10(q.denominator)
    while Fraction(10) ** e > q:
        e -= 1
    while Fraction(10) ** (e + 1) <= q:
        e += 1
    return e

def _nearest(q: Fraction, digits: int) -> Fraction:
    """``q`` rounded to the nearest number with ``digits`` significant decimal digits."""
    if q == 0:
        return q
    shift = digits - 1 - _magnitude(abs(q))
    scale = Fraction(10) ** shift
    return Fraction(round(q * scale)) / scale
