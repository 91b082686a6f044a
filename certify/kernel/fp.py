"""The float64 error model that every float certificate of certify rests on, in one place.

**Model** (IEEE 754 binary64, round to nearest, no fused multiply-add; Higham, *Accuracy and Stability of
Numerical Algorithms*, 2nd ed., sect. 2.1): for floats x, y and an operation o in {+, -, *, /},

    fl(x o y) = (x o y)(1 + d) + e,   |d| <= U,   |e| <= ETA / 2,   e = 0 for + and -,

with U = 2^-53 (unit roundoff) and ETA = 2^-1074 (the smallest subnormal; the absolute error of an operation
that underflows). A product of k factors (1 + d_i), |d_i| <= U, is 1 + theta with |theta| <= gamma_k =
k U / (1 - k U) (Higham, Lemma 3.1): :func:`gamma` returns a float >= gamma_k.

**Outward rounding without rounding modes.** For a single rounded operation, |fl(z) - z| <= U |fl(z)| +
ETA / 2, so the neighbouring float in the outward direction (``nextafter``) bounds z (:func:`next_up`,
:func:`next_down`). A nonnegative *radius expression* computed in round to nearest (sums and products of at
most 12 nonnegative floats) is bounded above by :func:`up`: up(x) = fl(fl(x + UP_C) UP_K), UP_C = 2^-1060,
UP_K = 1 + 2^-48. *Lemma:* if x is the round-to-nearest value of an expression E that adds and multiplies at
most 12 nonnegative floats (or absolute values of one rounded difference), each product used only in sums,
then up(x) >= E. Proof: each sum is >= (1 - U) times its exact value, each product >= (1 - U) times its
exact value minus ETA/2, so x >= (1 - U)^12 E - 3 ETA, i.e. E <= (x + 3 ETA)(1 + 13 U); and up(x) >=
(x + UP_C)(1 - U)^2 UP_K - ETA/2 >= (x + UP_C)(1 + 29 U) - ETA/2 >= (x + 3 ETA)(1 + 13 U) since UP_C =
2^14 ETA (ledger claims ``intersect.fp.up.*``). Error bounds computed in float are
multiplied by SAFE = 1 + 2^-40, which covers their own relative rounding (O(10 U)).

**Balls.** A float ball (m, r) stands for [m - r, m + r]; :func:`badd`, :func:`bsub`, :func:`bmul` enclose
the exact sum, difference and product of any two points of two balls.

The C kernels (:mod:`certify.kernel.backend`) read these constants from the header written by
:func:`c_header` (``certify/kernel/c/fp.h``; a test checks that the committed header is this output).
"""
from __future__ import annotations

import math
from fractions import Fraction

U = 2.0 ** -53
ETA = 2.0 ** -1074
SAFE = 1.0 + 2.0 ** -40
UP_C = 2.0 ** -1060
UP_K = 1.0 + 2.0 ** -48
MAX_FLOAT = 1.7976931348623157e308

_INF = math.inf
_nextafter = math.nextafter


def gamma(k: int) -> float:
    """The smallest float >= gamma_k = k U / (1 - k U) (k >= 0, k U < 1), computed exactly."""
    if k < 0 or k * U >= 1:
        raise ValueError(f"gamma_k needs 0 <= k < 2^53, got {k}")
    u = Fraction(1, 2 ** 53)
    return float_up(k * u / (1 - k * u))


def up(x: float) -> float:
    """An upper bound of the exact value of a nonnegative radius expression evaluated in round to nearest."""
    return (x + UP_C) * UP_K


def next_up(x: float) -> float:
    return _nextafter(x, _INF)


def next_down(x: float) -> float:
    return _nextafter(x, -_INF)


# -- exact rationals and floats ---------------------------------------------------------------------------
def ratio(q) -> tuple[int, int]:
    """(p, d), d > 0, for an fmpq, Fraction or int."""
    if isinstance(q, int):
        return q, 1
    p = getattr(q, "p", None)
    if p is not None:  # fmpq
        return int(p), int(q.q)
    return q.numerator, q.denominator


def exact_ratio(p: int, d: int, max_den: int) -> bool:
    """p / d (d > 0) is a float exactly, judged from the integers: |p| <= 2^53 and d a power of two at most
    ``max_den`` (<= 2^1000, so that the quotient is a normal float or 0)."""
    return -_M53 <= p <= _M53 and d <= max_den and not d & (d - 1)


_M53 = 1 << 53


def nearest(q) -> float:
    """The float nearest to the rational q (Python's int / int is correctly rounded); raises OverflowError
    beyond the float range."""
    p, d = ratio(q)
    return p / d


def _le(x: float, p: int, d: int) -> bool:
    """x <= p / d exactly (x finite, d > 0)."""
    a, b = x.as_integer_ratio()
    return a * d <= p * b


def float_down(q) -> float:
    """The largest float <= the rational q (-inf below the float range)."""
    p, d = ratio(q)
    try:
        x = p / d
    except OverflowError:
        return MAX_FLOAT if p > 0 else -_INF
    return x if _le(x, p, d) else next_down(x)


def float_up(q) -> float:
    """The smallest float >= the rational q (+inf above the float range)."""
    p, d = ratio(q)
    try:
        x = p / d
    except OverflowError:
        return _INF if p > 0 else -MAX_FLOAT
    return x if _le(-x, -p, d) else next_up(x)


def scaled_nearest(q, e: int) -> float:
    """The float nearest to q * 2^-e (exact integer arithmetic, one rounding); OverflowError beyond the float
    range."""
    p, d = ratio(q)
    if e >= 0:
        d <<= e
    else:
        p <<= -e
    return p / d


def exponent(q) -> int:
    """An integer e with |q| < 2^e (q != 0), from the exact integer sizes."""
    p, d = ratio(q)
    return abs(p).bit_length() - d.bit_length() + 1


# -- float balls ---------------------------------------------------------------------------------------
ONE = (1.0, 0.0)
ZERO = (0.0, 0.0)


def badd(a, b):
    """The ball sum: m = fl(a.m + b.m), r = up(a.r + b.r + U |m|) (holds x + y for x in a, y in b)."""
    m = a[0] + b[0]
    return m, up((a[1] + b[1]) + U * abs(m))


def bsub(a, b):
    """The ball difference: m = fl(a.m - b.m), r = up(a.r + b.r + U |m|)."""
    m = a[0] - b[0]
    return m, up((a[1] + b[1]) + U * abs(m))


def bmul(a, b):
    """The ball product: m = fl(a.m b.m), r = up(|a.m| b.r + a.r |b.m| + a.r b.r + U |m| + ETA)."""
    m = a[0] * b[0]
    return m, up(((abs(a[0]) * b[1] + a[1] * abs(b[0])) + a[1] * b[1]) + (U * abs(m) + ETA))


def ball_lo(b) -> float:
    """A float <= every point of the ball b."""
    return _nextafter(b[0] - b[1], -_INF)


def ball_hi(b) -> float:
    """A float >= every point of the ball b."""
    return _nextafter(b[0] + b[1], _INF)


def ball_of(lo: float, hi: float):
    """A ball containing [lo, hi]."""
    m = 0.5 * lo + 0.5 * hi
    a, b = hi - m, m - lo
    return m, up(a if a > b else b)


# -- the C header ---------------------------------------------------------------------------------------
MAX_DEGREE = 64  # the degree cap of the C kernels (:mod:`.backend`; beyond it the Python paths run)

GAMMA2 = gamma(2)  # the rounding of one de Casteljau step r a + s b (two products and a sum)
#: de Casteljau levels an error bound e0 + L (GAMMA2 M + 2 ETA), times SAFE, covers: the exact error after L
#: levels is at most (1 + GAMMA2)^L (e0 + L (GAMMA2 M + 2 ETA)), and (1 + GAMMA2)^L <= 1 / (1 - L GAMMA2)
#: <= SAFE for L <= MAX_LEVELS (ledger claims ``intersect.floatsearch.levels*``)
MAX_LEVELS = 4000

_C_CONSTANTS = (("CERTIFY_U", U), ("CERTIFY_ETA", ETA), ("CERTIFY_SAFE", SAFE), ("CERTIFY_UP_C", UP_C),
                ("CERTIFY_UP_K", UP_K), ("CERTIFY_GAMMA2", GAMMA2))
_C_INTEGERS = (("CERTIFY_MAX_DEGREE", MAX_DEGREE), ("CERTIFY_MAX_LEVELS", MAX_LEVELS))


def c_header() -> str:
    """The text of ``certify/kernel/c/fp.h``: the constants above as exact C99 hex floats."""
    lines = ["/* Generated by certify.kernel.fp.c_header(): the float64 error model of certify/kernel/fp.py. */",
             "#ifndef CERTIFY_FP_H", "#define CERTIFY_FP_H"]
    lines += [f"#define {name} {value.hex()}" for name, value in _C_CONSTANTS]
    lines += [f"#define {name} {value}" for name, value in _C_INTEGERS]
    lines += ["#endif", ""]
    return "\n".join(lines)
