"""A curve prepared for flattening: translated, weights normalised, as exact, Arb and float coefficient lists.

Translating the control points by the centre C of their bounding box and dividing the weights by their
largest do not change the curve (exact rational operations), and make the Arb and float data well scaled:
distances of size eps are then computed from coordinates of size |P - C|, not |P|, so the working
precision needs log2(size / eps) bits plus a margin, not log2(max |P| / eps).

A curve whose translated coordinates are beyond 2^+-400 (coordinates near 1e308, 1e-300, integers of
thousands of digits) is also divided by a power of two 2^e (``scale`` = 2^-e, exact): distances scale with
it, so the flattening of the scaled curve within eps 2^-e is the flattening of the curve within eps, with
the same parameters; floats then never overflow or underflow. Other curves are not scaled (their float
computations are those of an unscaled run, bit for bit).

What does not depend on eps is computed once per curve and kept in a small cache (:func:`prepare`); the
integer data of the exact vertices and the Arb lists are built only when asked for.
"""
from __future__ import annotations

import math
from collections import OrderedDict
from functools import cached_property

from flint import arb, ctx, fmpq, fmpz

from ..curve import RationalBezier  # noqa: F401 (the type prepared)
from ..kernel.backend import flatten_kernel as _kernel
from ..kernel.bernstein import to_power
from ..kernel.fp import exponent
from ..kernel.numbers import exact_float

GUARD_BITS = 48
SCALE_LIMIT = 400  # translated coordinates beyond 2^+-SCALE_LIMIT are scaled by a power of two
CACHE_SIZE = 256
RESOLUTION = 2.0 ** -60  # below eps / size = 2^-60 the float estimates that steer every method are noise


class CurveData:
    """What flattening needs of a curve whatever eps (see the module docstring); attributes computed on
    first use."""

    def __init__(self, curve: RationalBezier):
        self.curve = curve
        self.n, self.dim = curve.degree, curve.dimension
        self.polynomial = curve.is_polynomial
        pts = curve.points
        lo = [min(p[k] for p in pts) for k in range(self.dim)]
        hi = [max(p[k] for p in pts) for k in range(self.dim)]
        self.center = tuple((a + b) / 2 for a, b in zip(lo, hi))
        rel = [tuple(x - c for x, c in zip(p, self.center)) for p in pts]
        big = max((abs(x) for p in rel for x in p), default=fmpq(0))
        e = exponent(big) - 1 if big != 0 else 0  # |x| < 2^(e + 1) for every coordinate
        self.scale_exponent = e if abs(e) > SCALE_LIMIT else 0
        self.scale = fmpq(1) if not self.scale_exponent else (
            fmpq(1, 2 ** e) if e > 0 else fmpq(2 ** -e))  # coordinates are multiplied by it
        if self.scale_exponent:
            rel = [tuple(x * self.scale for x in p) for p in rel]
        self.translated_points = rel
        wmax = max(curve.weights)
        ws = [w / wmax for w in curve.weights]
        if self.polynomial:
            self.hom_exact = [[p[k] for p in rel] for k in range(self.dim)]
        else:
            self.hom_exact = [[w * p[k] for p, w in zip(rel, ws)] for k in range(self.dim)] + [ws]
        self.size = max(math.sqrt(sum(float(x) ** 2 for x in p)) for p in rel)  # of the scaled curve

    @cached_property
    def standardising_c(self):
        """c of :func:`standardising_c` (None for most curves)."""
        return standardising_c(self.curve)

    @cached_property
    def resolution_floor(self) -> fmpq:
        """RESOLUTION * size as an exact rational (scaled): eps below it cannot be resolved."""
        return exact_float(RESOLUTION * self.size)

    @cached_property
    def hom_float(self) -> list:
        return [[float(x) for x in row] for row in self.hom_exact]

    @cached_property
    def filter_data(self):
        """The float filter's data (:class:`.floatfilter.FilterData`)."""
        from .floatfilter import FilterData

        return FilterData(self)

    @cached_property
    def _ints(self) -> tuple:
        """Integer Bernstein data of the (scaled, translated) curve for :meth:`Prepared.vertex`, and its
        power-basis rows (D X_k, D W with D a common denominator)."""
        exact = self.hom_exact
        den = 1
        for row in exact:
            for c in row:
                den = math.lcm(den, int(c.q))
        binom = [math.comb(self.n, i) for i in range(self.n + 1)]
        ints = [[fmpz(int(c * den) * b) for c, b in zip(row, binom)] for row in exact]
        weight = None if self.polynomial else ints[self.dim]
        one = [fmpz(den * b) for b in binom]
        plain = [[int(c * den) for c in row] for row in exact]
        if self.polynomial:
            plain.append([den] * (self.n + 1))
        return ints[:self.dim], weight, one, [to_power(row) for row in plain]

    @cached_property
    def power_orig(self) -> list:
        """Power-basis rows [D w_i x_k,i ..., D w_i] of the curve as given (not translated, not scaled), in
        integers: P_k(t) = sum_m e_km t^m / sum_m e_Wm t^m (for a polynomial curve the weights 1 and the
        last row [D, 0, ..., 0])."""
        c = self.curve
        if self.polynomial:
            hom = [[p[k] for p in c.points] for k in range(self.dim)]
        else:
            hom = [[w * p[k] for p, w in zip(c.points, c.weights)] for k in range(self.dim)] + [list(c.weights)]
        den = 1
        for row in hom:
            for x in row:
                if x.q != 1:
                    den = math.lcm(den, int(x.q))
        ints = [[int(x.p) * (den // int(x.q)) for x in row] for row in hom]
        rows = [_power_rows(self.n, row) for row in ints]
        if self.polynomial:
            rows.append([den] + [0] * self.n)
        return rows


def _power_rows(n: int, c: list) -> list:
    """Monomial coefficients of the Bernstein coefficients ``c`` (integers), as :func:`to_power`, with the
    integer matrix of the degree cached."""
    M = _POWER.get(n)
    if M is None:
        M = _POWER[n] = [[(-1) ** (k - i) * math.comb(k, i) * math.comb(n, k) for i in range(k + 1)]
                         for k in range(n + 1)]
    return [sum(m * x for m, x in zip(row, c)) for row in M]


_POWER: dict = {}


WEIGHT_SPREAD = 200  # end weights more than 2^200 apart are brought together by a reparametrisation


def standardising_c(curve) -> fmpq | None:
    """A power of two c close to (w_n / w_0)^(1/n) when the end weights of ``curve`` are more than
    2^WEIGHT_SPREAD apart, else None. With u in [0, 1] and t = u / (u + c (1 - u)), the curve Q with weights
    w_i c^(n-i) is the same point set: Q(u) = P(t(u)) (the reparametrisation of the paper's section 1), so
    a polyline of Q with vertices Q(u_i) is one of P with vertices P(t(u_i)), arc for arc."""
    w = curve.weights
    n = curve.degree
    if n < 2:
        return None
    spread = _log2(w[-1]) - _log2(w[0])
    if abs(spread) <= WEIGHT_SPREAD:
        return None
    e = round(spread / n)
    return fmpq(2) ** e if e >= 0 else fmpq(1, 2 ** -e)


def _log2(q) -> int:
    return int(q.p).bit_length() - int(q.q).bit_length()


_CACHE: OrderedDict = OrderedDict()


def curve_data(curve: RationalBezier) -> CurveData:
    """The :class:`CurveData` of ``curve``, from a cache of the last CACHE_SIZE curves flattened. An entry
    is used only for the very same curve object holding the very same (immutable) tuples of points and
    weights, so a curve whose data were replaced never meets its old entry (and hashing the exact data
    is not needed)."""
    key = id(curve)
    entry = _CACHE.get(key)
    if entry is not None and entry[0] is curve and entry[1] is curve.points and entry[2] is curve.weights:
        return entry[3]
    data = CurveData(curve)
    _CACHE[key] = (curve, curve.points, curve.weights, data)
    if len(_CACHE) > CACHE_SIZE:
        _CACHE.popitem(last=False)
    return data


def working_precision(size: float, eps_scaled: fmpq) -> int:
    """Bits for tolerance eps (already scaled) on a curve of (scaled) size ``size``."""
    try:
        ratio = size / float(eps_scaled)
    except (OverflowError, ZeroDivisionError):
        ratio = math.inf
    if not math.isfinite(ratio):
        bits = max(0, exponent(exact_float(size) / eps_scaled) if size > 0 else 0)
    else:
        bits = max(0, math.ceil(math.log2(max(ratio, 1.0))))
    return max(64, GUARD_BITS + bits)


class Prepared:
    """``curve`` prepared for tolerance ``eps``: ``center`` (exact), ``scale`` (a power of two, 1 unless the
    curve is huge or tiny), ``hom_arb`` / ``hom_float`` the coefficient lists [X_1, .., X_d, W] of the
    translated, scaled homogeneous control points (W left out for a polynomial curve, whose weights are then
    all 1), ``size`` = max |P_i - C| scale (float), ``eps`` = eps scale and ``prec`` the working precision
    for it."""

    def __init__(self, curve: RationalBezier, eps: fmpq, data: CurveData | None = None):
        d = data if data is not None else CurveData(curve)
        self.data = d
        self.curve, self.n, self.dim, self.polynomial = curve, d.n, d.dim, d.polynomial
        self.center, self.scale, self.size = d.center, d.scale, d.size
        self.translated_points, self.hom_exact = d.translated_points, d.hom_exact
        self.eps = eps * d.scale if d.scale_exponent else eps
        self.prec = working_precision(d.size, self.eps) if eps > 0 else 64
        self._hom_arb = None

    @property
    def hom_float(self) -> list:
        return self.data.hom_float

    @property
    def hom_arb(self) -> list:
        """The homogeneous coefficient lists as Arb balls at the working precision (built on first use)."""
        if self._hom_arb is None:
            with ctx.workprec(self.prec):
                self._hom_arb = [[arb(x) for x in row] for row in self.hom_exact]
        return self._hom_arb

    def arb_lists(self) -> list:
        return self.hom_arb

    def vertex(self, t: fmpq) -> tuple:
        """The exact point (P(t) - C) scale (translated, scaled coordinates), from the Bernstein form in
        integers: with t = p/q, P_k(t) = sum_i C(n,i) p^i (q-p)^(n-i) X_k,i / sum_i C(n,i) p^i (q-p)^(n-i) W_i
        (cheaper than rational arithmetic on growing denominators)."""
        coords, weight, one, _ = self.data._ints
        p, q = t.p, t.q
        r = q - p
        n = self.n
        terms = [fmpz(1)] * (n + 1)
        pp = fmpz(1)
        for i in range(n + 1):  # p^i
            terms[i] = pp
            pp *= p
        rr = fmpz(1)
        for i in range(n, -1, -1):  # (q - p)^(n - i)
            terms[i] *= rr
            rr *= r
        w = _dot(one if weight is None else weight, terms)
        return tuple(fmpq(_dot(c, terms), w) for c in coords)

    def vertices(self, ts, translated: bool = True) -> list:
        """The exact points (P(t) - C) scale for the rationals (or floats) ``ts`` (``translated=False``: the
        points P(t) of the curve as given), as :meth:`vertex` gives them, all at once (:func:`_horner`)."""
        if not ts:
            return []
        rows = self.data._ints[3] if translated else self.data.power_orig
        vals = _horner(rows, ts, self.n)
        return [tuple(fmpq(x, w) for x in xs) for *xs, w in zip(*vals)]

    def vertex_floats(self, ts):
        """The points P(t) of the curve as given, each coordinate the float nearest to the exact value
        (int / int is correctly rounded in Python; +-inf beyond the float range), as a numpy array of shape
        (len(ts), dim)."""
        import numpy as np

        if not len(ts):
            return np.empty((0, self.dim))
        dyadic = all(isinstance(t, float) for t in ts)
        if dyadic and _kernel is not None:  # double-double where it proves the rounding, else these integers
            raw = _kernel.vertices(self.data.power_orig, ts, self.n)
            return np.frombuffer(raw, dtype=float).reshape(len(ts), self.dim).copy()
        if dyadic:
            vals = _horner_dyadic(self.data.power_orig, ts, self.n)
        else:
            vals = _horner(self.data.power_orig, ts, self.n)
        w = vals[-1]
        cols = []
        for k in range(self.dim):
            try:
                cols.append([x / y for x, y in zip(vals[k], w)])
            except OverflowError:
                cols.append([_divide(x, y) for x, y in zip(vals[k], w)])
        return np.array(cols, dtype=float).T.copy()

    def untranslate(self, point: tuple) -> tuple:
        """A point of the translated, scaled frame back in the curve's coordinates."""
        if self.data.scale_exponent:
            return tuple(x / self.scale + c for x, c in zip(point, self.center))
        return tuple(x + c for x, c in zip(point, self.center))


def prepare(curve: RationalBezier, eps: fmpq) -> Prepared:
    """:class:`Prepared` with the cached per-curve data."""
    return Prepared(curve, eps, curve_data(curve))


def _ratio(t) -> tuple[int, int]:
    if isinstance(t, float):
        return t.as_integer_ratio()
    return int(t.p), int(t.q)


def _horner(rows, ts, n: int) -> list:
    """For each row e (power-basis integer coefficients) the integers q^n sum_m e_m (p/q)^m at t = p/q, for
    every t of ``ts``: Horner in Python integers, held in numpy object arrays for many points (each operation
    a C call on exact integers). Returns one list per row."""
    k = len(ts)
    pq = [_ratio(t) for t in ts]
    if k < 8:  # numpy's fixed cost exceeds the loop's
        out = [[0] * k for _ in rows]
        for i, (p, q) in enumerate(pq):
            for r, e in enumerate(rows):
                acc, qq = e[n], 1
                for m in range(n - 1, -1, -1):
                    qq *= q
                    acc = acc * p + e[m] * qq
                out[r][i] = acc
        return out
    import numpy as np

    p = np.array([a for a, _ in pq], dtype=object)
    q = np.array([b for _, b in pq], dtype=object)
    qs = [None, q]
    for _ in range(n - 1):
        qs.append(qs[-1] * q)
    out = []
    for e in rows:
        acc = np.full(k, e[n], dtype=object)
        for m in range(n - 1, -1, -1):
            acc = acc * p + qs[n - m] * e[m]
        out.append(acc.tolist())
    return out


def _horner_dyadic(rows, ts, n: int) -> list:
    """As :func:`_horner` for dyadic floats t_i = p_i / 2^s_i, over the common denominator 2^S (S the
    largest s_i): the integers 2^(nS) sum_m e_m t^m = sum_m (e_m 2^(S(n-m))) P^m at the integers
    P = t 2^S, by Horner (two integer operations a step)."""
    import numpy as np

    pq = [t.as_integer_ratio() for t in ts]
    S = max(q for _, q in pq).bit_length() - 1
    P = [p << (S - q.bit_length() + 1) for p, q in pq]
    small = len(ts) < 16
    if not small:
        P = np.array(P, dtype=object)
    out = []
    for e in rows:
        cs = [e[m] << (S * (n - m)) for m in range(n + 1)]
        if small:
            col = []
            for x in P:
                acc = cs[n]
                for m in range(n - 1, -1, -1):
                    acc = acc * x + cs[m]
                col.append(acc)
            out.append(col)
        else:
            acc = P * cs[n] + cs[n - 1]
            for m in range(n - 2, -1, -1):
                acc = acc * P + cs[m]
            out.append(acc.tolist())
    return out


def _divide(x: int, y: int) -> float:
    try:
        return x / y
    except OverflowError:
        return math.inf if (x > 0) == (y > 0) else -math.inf


def _dot(a: list, b: list) -> fmpz:
    acc = a[0] * b[0]
    for x, y in zip(a[1:], b[1:]):
        acc += x * y
    return acc
