"""An independent reference for the tests of certify's core (and the corpus of the benchmark).

Nothing here calls certify's code for a quantity under test. Curves are plain data: ``points`` (a list
of tuples of ``Fraction``) and ``weights`` (a list of positive ``Fraction``). Three tools:

* exact rational arithmetic (python-flint ``fmpq``), straight from the Bernstein form (4) of the paper:
  h(t)^2 = |sum_i B_i(t) w_i c_i|^2 / (|v|^2 (sum_i B_i(t) w_i)^2), c_i = (P_i - P0) x v, v = Pn - P0;
* a float search (numpy) that locates the maxima of h, done in the standard-form parameter so that the
  extreme weights (1e-6 ... 1e6) do not squeeze a peak into a 1e-6 wide sliver of [0, 1];
* mpmath at 60 digits: w_i*, d_i, m, every bound's formula, the true max height, and the max of (11).

Plus seeded curve generators (generic, near-degenerate chords, control points nearly on the chord,
same-side planar, on the chord, m = 7/3) and a derandomised hypothesis profile.
"""
from __future__ import annotations

import math
import random
from fractions import Fraction
from math import comb

import mpmath
import numpy as np
from flint import arb, ctx, fmpq

DPS = 60

# ------------------------------------------------------------------------------------------------------
# exact arithmetic
# ------------------------------------------------------------------------------------------------------


def q(x) -> fmpq:
    """An exact fmpq from an int / Fraction / fmpq."""
    if isinstance(x, fmpq):
        return x
    x = Fraction(x)
    return fmpq(x.numerator, x.denominator)


def frac(x) -> Fraction:
    if isinstance(x, fmpq):
        return Fraction(int(x.p), int(x.q))
    return Fraction(x)


def arb_exact(a: arb) -> fmpq:
    """The exact dyadic value of an exact arb (e.g. ``ball.upper()``)."""
    man, exp = a.man_exp()
    man, exp = int(man), int(exp)
    return fmpq(man * 2**exp) if exp >= 0 else fmpq(man, 2**-exp)


def upper(ball: arb) -> fmpq:
    """The ball's upper endpoint exactly (taken at a precision high enough not to round it)."""
    with ctx.workprec(max(ctx.prec, 4096)):
        return arb_exact(ball.upper())


def lower(ball: arb) -> fmpq:
    with ctx.workprec(max(ctx.prec, 4096)):
        return arb_exact(ball.lower())


def cross(a, b):
    """a x b: a scalar (2-D) or a 3-vector (3-D), as a tuple."""
    if len(a) == 2:
        return (a[0] * b[1] - a[1] * b[0],)
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


class Exact:
    """Exact data of a curve for repeated exact evaluation of h^2."""

    def __init__(self, points, weights):
        self.n = len(points) - 1
        self.P = [tuple(q(c) for c in p) for p in points]
        self.w = [q(x) for x in weights]
        self.v = tuple(b - a for a, b in zip(self.P[0], self.P[-1]))
        self.vv = sum((x * x for x in self.v), fmpq(0))
        self.c = [cross(tuple(a - b for a, b in zip(p, self.P[0])), self.v) for p in self.P]

    def point(self, t) -> tuple:
        """P(t) exactly (Bernstein sum, not de Casteljau)."""
        t = q(t)
        B = [comb(self.n, i) * t**i * (1 - t) ** (self.n - i) for i in range(self.n + 1)]
        den = sum((B[i] * self.w[i] for i in range(self.n + 1)), fmpq(0))
        dim = len(self.P[0])
        return tuple(sum((B[i] * self.w[i] * self.P[i][k] for i in range(self.n + 1)), fmpq(0)) / den for k in range(dim))

    def h2(self, t) -> fmpq:
        """h(t)^2 exactly at a rational t."""
        t = q(t)
        s = 1 - t
        B = [comb(self.n, i) * t**i * s ** (self.n - i) * self.w[i] for i in range(self.n + 1)]
        den = sum(B, fmpq(0))
        num = [sum((B[i] * self.c[i][k] for i in range(self.n + 1)), fmpq(0)) for k in range(len(self.c[0]))]
        return sum((x * x for x in num), fmpq(0)) / (self.vv * den * den)

    def d2(self) -> list:
        """d_i^2 exactly (eq (2))."""
        return [sum((x * x for x in ci), fmpq(0)) / self.vv for ci in self.c]

    def std_pow(self) -> list:
        """(w_i*)^n exactly, from eq (10): w_i^n / (w_0^(n-i) w_n^i)."""
        n, w = self.n, self.w
        return [w[i] ** n / (w[0] ** (n - i) * w[-1] ** i) for i in range(n + 1)]

    def m_sign(self, r: Fraction) -> int:
        """Exact sign of m - r, m = min inner w_i*."""
        least = min(self.std_pow()[1:-1])
        rn = q(r) ** self.n
        return (least > rn) - (least < rn)

    def on_chord(self) -> bool:
        return all(all(x == 0 for x in ci) for ci in self.c)


def ratio_of_roots(a: fmpq, n: int):
    """The rational n-th root of a > 0 if rational, else None (by integer roots, independently)."""
    a = frac(a)

    def iroot(k):
        r = round(k ** (1.0 / n)) if k < 2**1000 else int(mpmath.root(k, n))
        for cand in (r - 1, r, r + 1):
            if cand >= 0 and cand**n == k:
                return cand
        return None

    p, d = iroot(a.numerator), iroot(a.denominator)
    return None if p is None or d is None else Fraction(p, d)


# ------------------------------------------------------------------------------------------------------
# float search for the maxima (in the standard-form parameter u)
# ------------------------------------------------------------------------------------------------------

_GRID = np.unique(
    np.concatenate([np.linspace(0.0, 1.0, 1601), np.logspace(-16, -0.5, 300), 1.0 - np.logspace(-16, -0.5, 300)])
)


def std_weights_float(weights) -> np.ndarray:
    """w_i* in floats via logs (eq (10))."""
    n = len(weights) - 1
    lw = [math.log(Fraction(w).numerator) - math.log(Fraction(w).denominator) for w in weights]
    return np.array([math.exp(lw[i] - (n - i) / n * lw[0] - i / n * lw[-1]) for i in range(n + 1)])


def std_to_t(u: float, weights) -> Fraction:
    """The original parameter t (as an exact rational of the float) for the standard-form parameter u."""
    n = len(weights) - 1
    lc = (math.log(Fraction(weights[-1])) - math.log(Fraction(weights[0]))) / n
    c = math.exp(lc)
    if u <= 0:
        return Fraction(0)
    if u >= 1:
        return Fraction(1)
    t = u / (u + c * (1 - u))
    return Fraction(min(max(t, 0.0), 1.0))


def _bern_matrix(n: int, u: np.ndarray) -> np.ndarray:
    return np.stack([comb(n, i) * u**i * (1 - u) ** (n - i) for i in range(n + 1)])


def float_ratio(A: np.ndarray, b: np.ndarray, u: np.ndarray) -> np.ndarray:
    """|sum B_i(u) b_i A_i| / sum B_i(u) b_i, A of shape (n+1, k)."""
    n = len(b) - 1
    Bm = _bern_matrix(n, u) * b[:, None]
    num = Bm.T @ A
    return np.sqrt((num * num).sum(axis=1)) / Bm.sum(axis=0)


def float_peaks(A: np.ndarray, b: np.ndarray, k: int = 3, rounds: int = 5) -> list:
    """The k best local maxima of float_ratio on [0, 1], each refined by zooming: [(u, value)], best first."""
    g = _GRID
    f = float_ratio(A, b, g)
    if not np.all(np.isfinite(f)):
        f = np.nan_to_num(f, nan=-1.0)
    left = np.concatenate([[-np.inf], f[:-1]])
    right = np.concatenate([f[1:], [-np.inf]])
    idx = np.nonzero((f >= left) & (f >= right))[0]
    idx = idx[np.argsort(-f[idx])][:k]
    out = []
    for i in idx:
        lo = g[max(i - 1, 0)]
        hi = g[min(i + 1, len(g) - 1)]
        best_u, best_f = g[i], f[i]
        for _ in range(rounds):
            uu = np.linspace(lo, hi, 41)
            ff = float_ratio(A, b, uu)
            j = int(np.argmax(ff))
            if ff[j] >= best_f:
                best_u, best_f = uu[j], ff[j]
            step = (hi - lo) / 40
            lo, hi = max(best_u - step, 0.0), min(best_u + step, 1.0)
        out.append((float(best_u), float(best_f)))
    out.sort(key=lambda p: -p[1])
    return out


def height_arrays(ex: Exact, weights):
    """(A, b): float_ratio(A, b, u) = h at the standard-form parameter u."""
    norm = math.sqrt(float(frac(ex.vv))) if ex.vv < 2**1000 else float(mpmath.sqrt(mpmath.mpf(frac(ex.vv))))
    A = np.array([[float(frac(x)) / norm for x in ci] for ci in ex.c])
    return A, std_weights_float(weights)


def reference_max(ex: Exact, weights, k: int = 3):
    """A lower estimate of max h^2, exactly: (t, h2(t)) at the best of the refined float peaks."""
    if ex.on_chord():
        return Fraction(1, 2), fmpq(0)
    A, b = height_arrays(ex, weights)
    best = (Fraction(1, 2), ex.h2(Fraction(1, 2)))
    for u, _ in float_peaks(A, b, k):
        t = std_to_t(u, weights)
        h2 = ex.h2(t)
        if h2 > best[1]:
            best = (t, h2)
    return best


# ------------------------------------------------------------------------------------------------------
# mpmath at DPS digits
# ------------------------------------------------------------------------------------------------------


def mpq(x):
    x = frac(x)
    return mpmath.mpf(x.numerator) / x.denominator


class MP:
    """w_i*, d_i, m and the bounds' formulas in mpmath, from the exact data (independent of certify)."""

    def __init__(self, points, weights, dps: int = DPS):
        self.dps = dps
        with mpmath.workdps(dps):
            ex = Exact(points, weights)
            self.ex = ex
            n = self.n = ex.n
            w = [mpq(x) for x in weights]
            self.w_orig = w
            self.ws = [w[i] / w[0] * (w[0] / w[-1]) ** (mpmath.mpf(i) / n) for i in range(n + 1)]
            self.ws[0] = self.ws[-1] = mpmath.mpf(1)
            self.d = [mpmath.sqrt(mpq(x)) for x in ex.d2()]
            self.m = min(self.ws[1:-1]) if n >= 2 else None
            self.dmax = max(self.d[1:-1]) if n >= 2 else mpmath.mpf(0)
            self.vnorm = mpmath.sqrt(mpq(ex.vv))
            self.c = [[mpq(x) / self.vnorm for x in ci] for ci in ex.c]

    def bounds(self) -> dict:
        """name -> mpf of every bound's formula that applies (the paper's conditions, decided exactly)."""
        n, ws, d, wo = self.n, self.ws, self.d, self.w_orig
        out = {}
        with mpmath.workdps(self.dps):
            out["lane_riesenfeld"] = self.dmax
            if n >= 2:
                K = max(wo[0], wo[-1]) * max(wo[1:-1]) / (wo[0] * wo[-1]) * (2 ** (n - 1) - 1)
                out["wang_xu"] = (1 - 1 / (1 + K)) * self.dmax
            else:
                out["wang_xu"] = mpmath.mpf(0)
            if all(x == self.ex.w[0] for x in self.ex.w):
                out["eq7"] = self.dmax * (2**n - 2) / 2**n
            if n >= 2:
                m = self.m
                wd = [ws[i] * d[i] for i in range(1, n)]
                k = 2 ** (n - 1) - 1
                out["general_n"] = k / (1 + k * m) * max(wd)
            if n == 2:
                out["eq12"] = ws[1] * d[1] / (1 + ws[1])
            if n == 3:
                S = ws[1] ** 2 + ws[2] ** 2
                A2 = wd[0] ** 2 + wd[1] ** 2
                out["eq13"] = 3 / (1 + 3 * m) * max(wd)
                out["eq14"] = 3 * mpmath.sqrt(S) / (mpmath.sqrt(2) + 3 * mpmath.sqrt(S)) * max(d[1], d[2])
                sign = self.ex.m_sign(Fraction(7, 3))
                if sign <= 0:
                    out["eq15"] = 3 / (1 + 3 * m) * mpmath.sqrt(A2 / 2)
                if sign >= 0:
                    s = mpmath.sqrt(12 * m - 3)
                    out["eq16"] = 6 / (6 * m + s - 3) * mpmath.sqrt((s - 1) / (s + 3)) * mpmath.sqrt(A2)
            if n == 4:
                Q = 14 * ws[1] ** 2 + 21 * ws[2] ** 2 + 14 * ws[3] ** 2
                out["eq17"] = 7 / (1 + 7 * m) * max(wd)
                out["eq18"] = mpmath.sqrt(Q) / (1 + mpmath.sqrt(Q)) * max(d[1], d[2], d[3])
        return out

    # --- maxima of |sum B_i b_i a_i| / sum B_i b_i in mpmath, started from the float peaks --------------
    def _ratio_parts(self, a, u):
        n, b = self.n, self.ws
        B = [comb(n, i) * u**i * (1 - u) ** (n - i) for i in range(n + 1)]
        # derivative of the Bernstein polynomials
        dB = [comb(n, i) * ((i * u ** (i - 1) if i else 0) * (1 - u) ** (n - i) - (u**i) * ((n - i) * (1 - u) ** (n - i - 1) if n - i else 0)) for i in range(n + 1)]
        D = sum(B[i] * b[i] for i in range(n + 1))
        dD = sum(dB[i] * b[i] for i in range(n + 1))
        N = [sum(B[i] * b[i] * a[i][k] for i in range(n + 1)) for k in range(len(a[0]))]
        dN = [sum(dB[i] * b[i] * a[i][k] for i in range(n + 1)) for k in range(len(a[0]))]
        return N, dN, D, dD

    def _value(self, a, u):
        N, _, D, _ = self._ratio_parts(a, u)
        return mpmath.sqrt(sum(x * x for x in N)) / D

    def _crit(self, a, u):
        N, dN, D, dD = self._ratio_parts(a, u)
        return sum(x * y for x, y in zip(N, dN)) * D - sum(x * x for x in N) * dD

    def _maximize(self, a, peaks):
        """The max over the endpoints and the critical points near the float peaks: each critical point is
        bracketed (the sign of (|N|^2/D^2)' changes from + to -) and found by a bracketing solver."""
        with mpmath.workdps(self.dps):
            best = max(self._value(a, mpmath.mpf(0)), self._value(a, mpmath.mpf(1)))
            top = max((v for _, v in peaks), default=0.0)
            for u0, v in peaks:
                if v < 0.999 * top:  # far below the best peak: cannot be the max
                    continue
                u0 = mpmath.mpf(u0)
                best = max(best, self._value(a, u0))
                root = self._bracketed_root(a, u0)
                if root is not None:
                    best = max(best, self._value(a, root))
            return best

    def _bracketed_root(self, a, u0):
        crit = lambda u: self._crit(a, u)  # noqa: E731
        delta = mpmath.mpf(10) ** -12
        for _ in range(40):
            lo, hi = max(u0 - delta, mpmath.mpf(0)), min(u0 + delta, mpmath.mpf(1))
            flo, fhi = crit(lo), crit(hi)
            if flo == 0:
                return lo
            if fhi == 0:
                return hi
            if flo > 0 > fhi:
                break
            delta *= 4
        else:
            return None
        try:  # a superlinear bracketing solver first
            r = mpmath.findroot(crit, (lo, hi), solver="anderson", verify=False, maxsteps=200)
            if lo <= r <= hi:
                return r
        except (ValueError, ZeroDivisionError):
            pass
        for _ in range(4 * self.dps):  # bisection on the sign of the derivative
            mid = (lo + hi) / 2
            fm = crit(mid)
            if fm == 0:
                return mid
            if fm > 0:
                lo = mid
            else:
                hi = mid
            if hi - lo < mpmath.mpf(10) ** (-self.dps + 5) * (1 + abs(lo)):
                break
        return (lo + hi) / 2

    def true_max(self, k: int = 3):
        """max_t h(t) to about DPS digits."""
        if self.ex.on_chord():
            return mpmath.mpf(0)
        A = np.array([[float(x) for x in ci] for ci in self.c])
        peaks = float_peaks(A, std_weights_float_mp(self.ws), k)
        return self._maximize(self.c, peaks)

    def optimal(self, k: int = 3):
        """max_t of the right side of (11)."""
        if self.n < 2:
            return mpmath.mpf(0)
        a = [[mpmath.mpf(0)]] + [[self.d[i]] for i in range(1, self.n)] + [[mpmath.mpf(0)]]
        A = np.array([[float(x[0])] for x in a])
        peaks = float_peaks(A, std_weights_float_mp(self.ws), k)
        return self._maximize(a, peaks)


def std_weights_float_mp(ws) -> np.ndarray:
    return np.array([float(x) for x in ws])


def contains(ball: arb, x, rel: float = 1e-45, abs_: float = 1e-55) -> bool:
    """Does the ball contain the mpmath value x, up to the reference's own error?"""
    with mpmath.workdps(DPS):
        lo, hi = mpq(frac(lower(ball))), mpq(frac(upper(ball)))
        tol = abs(x) * rel + abs_
        return lo - tol <= x <= hi + tol


# ------------------------------------------------------------------------------------------------------
# seeded curve generators
# ------------------------------------------------------------------------------------------------------

FAMILIES = ("generic", "generic", "generic", "close_ends", "near_chord", "same_side", "polynomial", "on_chord", "m_boundary")


def log_uniform_rational(rng: random.Random, lo: float = 1e-6, hi: float = 1e6) -> Fraction:
    """A positive rational, log-uniform in [lo, hi] (non-dyadic denominators as well as dyadic ones)."""
    x = math.exp(rng.uniform(math.log(lo), math.log(hi)))
    kind = rng.random()
    if kind < 0.3:
        return Fraction(x)  # the exact binary value of a double
    den = rng.choice([3, 7, 97, 1024, 999983]) * 10 ** max(0, math.ceil(-math.log10(x)) + 3)
    return Fraction(max(1, round(x * den)), den)


def _coord(rng: random.Random, scale: float = 1.0) -> Fraction:
    kind = rng.random()
    if kind < 0.4:
        return Fraction(rng.randint(-(10**6), 10**6), rng.choice([1, 7, 1000, 2**20, 999983])) * Fraction(scale).limit_denominator(10**6) / 10
    if kind < 0.7:
        return Fraction(rng.uniform(-scale, scale))
    return Fraction(rng.randint(-50, 50), rng.randint(1, 20))


def _point(rng, dim, scale=1.0):
    return tuple(_coord(rng, scale) for _ in range(dim))


def _nonzero_point(rng, dim):
    while True:
        p = _point(rng, dim)
        if any(p):
            return p


def random_weights(rng: random.Random, n: int) -> list:
    return [log_uniform_rational(rng) for _ in range(n + 1)]


def random_curve(rng: random.Random, n: int, dim: int | None = None, family: str | None = None):
    """(points, weights, family): exact rational data."""
    dim = dim or rng.choice((2, 3))
    family = family or rng.choice(FAMILIES)
    if family == "m_boundary" and n < 2:
        family = "generic"
    weights = random_weights(rng, n)
    if family == "polynomial":
        w = log_uniform_rational(rng)
        weights = [w] * (n + 1)
    while True:
        P0 = _point(rng, dim)
        if family == "close_ends":
            delta = Fraction(10.0 ** rng.uniform(-12, -4))
            Pn = tuple(a + delta * b for a, b in zip(P0, _nonzero_point(rng, dim)))
        else:
            Pn = _point(rng, dim)
        if Pn != P0:
            break
    v = tuple(b - a for a, b in zip(P0, Pn))
    inner = []
    for _ in range(n - 1):
        if family in ("near_chord", "on_chord"):
            s = Fraction(rng.uniform(-0.5, 1.5))
            base = tuple(a + s * c for a, c in zip(P0, v))
            if family == "on_chord" or rng.random() < 0.1:
                inner.append(base)
            else:
                eps = Fraction(10.0 ** rng.uniform(-15, -3))
                inner.append(tuple(a + eps * b for a, b in zip(base, _point(rng, dim))))
        elif family == "same_side" and dim == 2:
            s = Fraction(rng.uniform(-0.5, 1.5))
            hgt = Fraction(rng.uniform(0.01, 2.0))
            nrm = (-v[1], v[0])  # a normal, left side
            inner.append((P0[0] + s * v[0] + hgt * nrm[0], P0[1] + s * v[1] + hgt * nrm[1]))
        else:
            inner.append(_point(rng, dim))
    if family == "m_boundary":
        # inner standard weights >= 7/3 with min exactly 7/3: w0 = w_n = w, w_i* = w_i / w
        w = log_uniform_rational(rng, 1e-3, 1e3)
        inner_w = [Fraction(7, 3) * w] + [Fraction(7, 3) * w * (1 + Fraction(rng.randint(0, 100), 50)) for _ in range(n - 2)]
        rng.shuffle(inner_w)
        weights = [w] + inner_w + [w]
    return [P0] + inner + [Pn], weights, family


def corpus(seed: int, n: int, count: int):
    rng = random.Random(seed * 1000 + n)
    return [random_curve(rng, n) for _ in range(count)]


def expected_keys(points, weights) -> set:
    """The bound names that apply, from the paper's conditions (decided independently)."""
    ex = Exact(points, weights)
    n = ex.n
    keys = {"lane_riesenfeld", "wang_xu", "optimal", "best"}
    if all(x == ex.w[0] for x in ex.w):
        keys.add("eq7")
    if n >= 2:
        keys |= {"general_n"}
    if 2 <= n <= 4:
        keys.add("zhang_wang")
    if n == 2:
        keys.add("eq12")
    if n == 3:
        keys |= {"eq13", "eq14"}
        s = ex.m_sign(Fraction(7, 3))
        if s <= 0:
            keys.add("eq15")
        if s >= 0:
            keys.add("eq16")
    if n == 4:
        keys |= {"eq17", "eq18"}
    return keys


# ------------------------------------------------------------------------------------------------------
# hypothesis: a fixed, derandomised profile
# ------------------------------------------------------------------------------------------------------
try:
    from hypothesis import HealthCheck, Phase, settings
    from hypothesis import strategies as st

    PROFILE = settings(
        derandomize=True,
        database=None,
        deadline=None,
        max_examples=150,
        suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large, HealthCheck.filter_too_much],
        print_blob=False,
        phases=(Phase.explicit, Phase.reuse, Phase.generate, Phase.shrink),  # no explain phase, no patch files
    )

    def rationals(lo: int = -(10**6), hi: int = 10**6, max_den: int = 10**6):
        return st.builds(Fraction, st.integers(lo, hi), st.integers(1, max_den))

    def positive_weights():
        """Log-uniform-ish positive rationals in [1e-6, 1e6]."""
        return st.builds(
            lambda e, mant, den: Fraction(mant, den) * Fraction(10) ** e,
            st.integers(-6, 5),
            st.integers(1, 9999),
            st.sampled_from([1, 3, 7, 1000, 1024]),
        )

    @st.composite
    def curves(draw, degrees=(2, 3, 4), dims=(2, 3), polynomial=None):
        n = draw(st.sampled_from(degrees))
        d = draw(st.sampled_from(dims))
        pts = draw(st.lists(st.tuples(*[rationals()] * d), min_size=n + 1, max_size=n + 1))
        if pts[0] == pts[-1]:
            pts[-1] = tuple(c + 1 for c in pts[-1])
        poly = draw(st.booleans()) if polynomial is None else polynomial
        if poly:
            w = draw(positive_weights())
            ws = [w] * (n + 1)
        else:
            ws = draw(st.lists(positive_weights(), min_size=n + 1, max_size=n + 1))
        return pts, ws
except ImportError:  # pragma: no cover - the benchmark does not need hypothesis
    PROFILE = None
