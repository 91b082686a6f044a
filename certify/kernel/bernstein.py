"""Bernstein coefficient lists: the one home of de Casteljau, evaluation, basis change, degree elevation
and the hodograph, for every number type certify computes with.

A *coefficient list* ``c`` holds the n + 1 Bernstein coefficients of one polynomial of degree n on [0, 1],
p(t) = sum_i c_i B_i^n(t), B_i^n(t) = C(n, i) t^i (1 - t)^(n - i) (a coordinate of homogeneous control
points, a weight list, ...). The functions use only ``+``, ``-`` and ``*`` (and ``/`` by integers in
:func:`elevate` and :func:`from_power`), so one code serves python-flint ``fmpq`` (exact), ``arb`` balls
(every output ball contains the exact value for every choice of the inputs in their balls) and floats
(estimates: float outputs carry no guarantee unless an error bound is stated). :func:`split_batch` is the
numpy form, many lists at once.

De Casteljau is unrolled per degree (straight-line code generated once per degree from a fixed template):
in CPython that is 2-3x faster than the loop. Each step is the convex combination (1 - t) x + t y; on balls
its radius is the combination of the radii (x + t (y - x) would multiply them by 1 + 2t per step).
"""
from __future__ import annotations

from fractions import Fraction
from functools import lru_cache
from math import comb


def _split_source(n: int) -> str:
    lines = ["def split_one(c, t):", f"    {', '.join(f'a0_{i}' for i in range(n + 1))}, = c", "    s = 1 - t"]
    for k in range(1, n + 1):
        for i in range(n + 1 - k):
            lines.append(f"    a{k}_{i} = s * a{k - 1}_{i} + t * a{k - 1}_{i + 1}")
    left = ", ".join(f"a{k}_0" for k in range(n + 1))
    right = ", ".join(f"a{n - k}_{k}" for k in range(n + 1))
    lines.append(f"    return [{left}], [{right}]")
    return "\n".join(lines)


def _loop_split(c, t):
    s = 1 - t
    left, right, row = [c[0]], [c[-1]], list(c)
    for _ in range(len(c) - 1):
        row = [s * row[i] + t * row[i + 1] for i in range(len(row) - 1)]
        left.append(row[0])
        right.append(row[-1])
    right.reverse()
    return left, right


_UNROLL = 24  # straight-line code up to this degree; a loop beyond (the generated code grows as n^2)


@lru_cache(maxsize=None)
def _kernel(n: int):
    if n == 0:
        return lambda c, t: (list(c), list(c))
    if n > _UNROLL:
        return _loop_split
    namespace: dict = {}
    exec(_split_source(n), namespace)  # generated from the fixed template above, never from input
    return namespace["split_one"]


def split(c, t):
    """``(left, right)``: the coefficient lists of p restricted to [0, t] and to [t, 1], each reparametrised
    to [0, 1] (de Casteljau at t)."""
    return _kernel(len(c) - 1)(c, t)


def halves(c):
    """:func:`split` at t = 1/2 with each step computed as (a + b) * 1/2: one rounding (the sum) per entry,
    the halving exact (exact for fmpq, Fraction and int lists)."""
    x = c[0]
    if isinstance(x, (int, Fraction)):
        half = Fraction(1, 2)
    elif hasattr(x, "p"):  # fmpq
        half = type(x)(1, 2)
    else:  # float, arb (converted once)
        half = type(x)(0.5)
    left, right, row = [c[0]], [c[-1]], c
    for _ in range(len(c) - 1):
        row = [(row[i] + row[i + 1]) * half for i in range(len(row) - 1)]
        left.append(row[0])
        right.append(row[-1])
    right.reverse()
    return left, right


def split_lists(lists, t):
    """:func:`split` of each list (all of one degree): ``(lefts, rights)``."""
    kernel = _kernel(len(lists[0]) - 1)
    lefts, rights = [], []
    for c in lists:
        left, right = kernel(c, t)
        lefts.append(left)
        rights.append(right)
    return lefts, rights


def evaluate(c, t):
    """p(t) (de Casteljau)."""
    return _kernel(len(c) - 1)(c, t)[0][-1]


def restrict(c, a, b):
    """The coefficient list of p on [a, b] (0 <= a < b <= 1), reparametrised to [0, 1]: de Casteljau at b,
    then the right part of that at a / b."""
    kernel = _kernel(len(c) - 1)
    if b != 1:
        c = kernel(c, b)[0]
    if a != 0:
        c = kernel(c, a / b)[1]
    return list(c)


def restrict_lists(lists, a, b):
    """:func:`restrict` of each list."""
    return [restrict(c, a, b) for c in lists]


def rows_to_lists(rows) -> list[list]:
    """Control points as rows (one tuple per point) -> one coefficient list per coordinate."""
    return [list(col) for col in zip(*rows)]


def lists_to_rows(lists) -> list[tuple]:
    return list(zip(*lists))


def elevate(c, r: int = 1) -> list:
    """The coefficients of the same polynomial in degree n + r (degree elevation)."""
    c = list(c)
    for _ in range(r):
        n = len(c) - 1
        c = [c[0]] + [(c[i - 1] * i + c[i] * (n + 1 - i)) / (n + 1) for i in range(1, n + 1)] + [c[-1]]
    return c


def hodograph(c) -> list:
    """The Bernstein coefficients (degree n - 1) of p': n (c_{i+1} - c_i)."""
    n = len(c) - 1
    return [(c[i + 1] - c[i]) * n for i in range(n)]


def second_differences(c) -> list:
    """The Bernstein coefficients (degree n - 2) of p'': n (n - 1) (c_{i+2} - 2 c_{i+1} + c_i)."""
    n = len(c) - 1
    return [((c[i + 2] - c[i + 1]) - (c[i + 1] - c[i])) * (n * (n - 1)) for i in range(n - 1)]


def to_power(c) -> list:
    """Monomial coefficients a_0..a_n of p (p(t) = sum_k a_k t^k): a_k = C(n, k) sum_{i <= k} (-1)^(k-i)
    C(k, i) c_i. Exact for exact inputs."""
    n = len(c) - 1
    out = []
    for k in range(n + 1):
        acc = 0
        for i in range(k + 1):
            term = c[i] * (comb(k, i) * comb(n, k))
            acc = acc + term if (k - i) % 2 == 0 else acc - term
        out.append(acc)
    return out


def from_power(a) -> list:
    """Bernstein coefficients of p(t) = sum_k a_k t^k in degree n = len(a) - 1: c_i = sum_{k <= i} C(i, k) /
    C(n, k) a_k."""
    n = len(a) - 1
    out = []
    for i in range(n + 1):
        acc = 0
        for k in range(i + 1):
            acc = acc + a[k] * comb(i, k) / comb(n, k)
        out.append(acc)
    return out


@lru_cache(maxsize=128)
def basis(n: int) -> tuple:
    """The Bernstein basis B_0^n, ..., B_n^n as python-flint ``fmpq_poly`` (exact; cached, a tuple)."""
    from flint import fmpq_poly

    t, s = fmpq_poly([0, 1]), fmpq_poly([1, -1])
    return tuple(fmpq_poly([comb(n, i)]) * t ** i * s ** (n - i) for i in range(n + 1))


def basis_terms(n: int, t, s=None, power=pow) -> list:
    """The values C(n, i) t^i s^(n - i), i = 0..n, of the Bernstein basis at t (s = 1 - t unless given,
    e.g. clipped to [0, 1]), for sums term by term: every term is >= 0 for 0 <= t <= 1, so a sum of
    nonnegative coefficients does not cancel, as de Casteljau's differences or the monomial form may on
    balls. ``power(x, k)``: the power taken (:func:`certify.kernel.balls.pow_ball` for balls that may hold
    0, whose ``**`` python-flint leaves NaN)."""
    if s is None:
        s = 1 - t
    return [comb(n, i) * power(t, i) * power(s, n - i) for i in range(n + 1)]


def to_fmpq_poly(c):
    """p as a python-flint ``fmpq_poly`` (exact; ``c`` of fmpq, Fraction or int): sum_i c_i B_i^n over the
    cached :func:`basis`."""
    from flint import fmpq, fmpq_poly

    acc = fmpq_poly([])
    for x, B in zip(c, basis(len(c) - 1)):
        if x != 0:
            acc += B * (x if hasattr(x, "p") else fmpq(x.numerator, x.denominator))
    return acc


def evaluate_power(a, t):
    """sum_k a_k t^k (Horner's rule on monomial coefficients a_0..a_n, e.g. from :func:`to_power`); exact
    for exact inputs, an estimate for floats."""
    v = 0
    for c in reversed(a):
        v = v * t + c
    return v


def prove_on_boxes(c, decide, split, half, max_boxes: int, first=None) -> tuple[bool | None, int]:
    """Decide a property of [0, 1] box by box: ``decide(box)`` of the coefficients of a box is True (holds
    on the box), False (fails there: the whole claim fails) or None (split the box at ``half`` and decide
    both halves). The boxes are first cut at the parameters ``first`` (a sorted tuple in (0, 1)), if given;
    ``split(c, t)`` is :func:`split` or :func:`split_lists`, as ``c`` is one list or several.

    Returns ``(True, boxes)`` (proved on every box), ``(False, boxes)`` or ``(None, boxes)`` (the budget
    ``max_boxes`` ran out: not proved)."""
    stack = []
    if first:
        rest, prev = c, None
        for u in first:  # split at first[0], then the right part at the image of first[1], ...
            local = u if prev is None else (u - prev) / (1 - prev)
            left, rest = split(rest, local)
            stack.append(left)
            prev = u
        stack.append(rest)
    else:
        stack.append(c)
    boxes = 0
    while stack:
        box = stack.pop()
        boxes += 1
        verdict = decide(box)
        if verdict:
            continue
        if verdict is False:
            return False, boxes
        if boxes >= max_boxes:
            return None, boxes
        left, right = split(box, half)
        stack.append(right)
        stack.append(left)
    return True, boxes


def _nonpositive_box(box) -> bool | None:
    if all(x <= 0 for x in box):
        return True
    if box[0] > 0 or box[-1] > 0:
        return False
    return None


def nonpositive(c, half, max_boxes: int = 64, first=None) -> tuple[bool | None, int]:
    """Certify sum_i c_i B_i^n(t) <= 0 for every t in [0, 1], for a list of Arb balls ``c``.

    On a box the polynomial lies in the convex hull of its Bernstein coefficients (they are the control
    values of the restriction), so a box whose coefficients are all certainly <= 0 is done; an endpoint
    coefficient certainly > 0 is a value of the polynomial, a certified failure. Other boxes are split at
    ``half`` (the ball 1/2), or first at the parameters in ``first`` (a sorted tuple of Arb balls in (0, 1),
    e.g. just around the float estimate of the maximiser, where the coefficients converge fastest).

    Returns ``(True, boxes)`` (proved), ``(False, boxes)`` (a certified positive value) or
    ``(None, boxes)`` (the budget ran out: not proved).
    """
    return prove_on_boxes(c, _nonpositive_box, split, half, max_boxes, first)


# -- numpy -----------------------------------------------------------------------------------------------
def split_batch(C, sig):
    """De Casteljau of many float lists at once: ``C`` of shape (k, n + 1), ``sig`` of shape (k,) (one
    parameter per row); returns the left and right coefficient arrays, each (k, n + 1)."""
    import numpy as np

    r, s = (1.0 - sig)[:, None], sig[:, None]
    left, right, row = [C[:, 0]], [C[:, -1]], C
    for _ in range(C.shape[1] - 1):
        row = r * row[:, :-1] + s * row[:, 1:]
        left.append(row[:, 0])
        right.append(row[:, -1])
    right.reverse()
    return np.stack(left, axis=1), np.stack(right, axis=1)


def basis_matrix(n: int, ts):
    """The float matrix B[j, i] = B_i^n(ts[j]) (numpy), for sampling many lists at many parameters."""
    import numpy as np

    ts = np.asarray(ts, dtype=float)
    i = np.arange(n + 1)
    binom = np.array([comb(n, k) for k in range(n + 1)], dtype=float)
    return binom * ts[:, None] ** i * (1.0 - ts[:, None]) ** (n - i)


# -- float evaluation for seeds ------------------------------------------------------------------------
@lru_cache(maxsize=256)
def float_binomials(n: int) -> tuple[tuple, tuple]:
    """((C(n, i)), (n C(n-1, i))) as floats (nearest; exact below 2^53)."""
    return (tuple(float(comb(n, i)) for i in range(n + 1)), tuple(float(n * comb(n - 1, i)) for i in range(n)))


def float_basis(n: int, t: float) -> list:
    """B_i^n(t), i = 0..n, for a float t: C(n, i) times t^i times (1 - t)^(n - i), the powers by repeated
    multiplication. An estimate."""
    s = 1 - t
    out = list(float_binomials(n)[0])
    p = 1.0
    for j in range(n + 1):  # t^j
        out[j] *= p
        p *= t
    p = 1.0
    for j in range(n, -1, -1):  # s^(n-j)
        out[j] *= p
        p *= s
    return out


def horner_tables(c) -> tuple[list, list]:
    """Coefficients for :func:`horner`: C(n, i) c_i, and n C(n-1, i) (c_{i+1} - c_i) for the derivative."""
    if not isinstance(c, list):
        c = c.tolist()
    bv, bd = float_binomials(len(c) - 1)
    return [k * v for k, v in zip(bv, c)], [k * (c[i + 1] - c[i]) for i, k in enumerate(bd)]


def horner(coeffs, t: float) -> float:
    """sum_i coeffs[i] t^i (1-t)^(m-i), m = len(coeffs) - 1 (``coeffs`` already times the binomials, from
    :func:`horner_tables`): Horner in t/(1-t) times (1-t)^m for t <= 1/2, in (1-t)/t times t^m otherwise
    (Volk-Schumaker; the power by repeated multiplication, as the C kernel computes it). An estimate."""
    m = len(coeffs) - 1
    if m == 0:
        return coeffs[0]
    r = 1.0 - t
    if t <= 0.5:
        u = t / r
        acc = coeffs[m]
        for i in range(1, m + 1):
            acc = acc * u + coeffs[m - i]
        base = r
    else:
        u = r / t
        acc = coeffs[0]
        for i in range(1, m + 1):
            acc = acc * u + coeffs[i]
        base = t
    p = base
    for _ in range(m - 1):
        p = p * base
    return acc * p
