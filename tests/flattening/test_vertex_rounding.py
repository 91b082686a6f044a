"""The float vertices of the C kernel (``vertices``): the double-double fast path and the exact path give,
bit for bit, the double nearest to the exact coordinate (ties to even), here rounded independently from
Fractions; the fast path leaves ties and unresolved near-ties to the exact path."""
from __future__ import annotations

import math
import random
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from certify import RationalBezier, flatten
from certify.flattening.prepared import curve_data
from certify.kernel.backend import flatten_kernel as K

pytestmark = pytest.mark.skipif(K is None, reason="the C flattening kernel is not built")

DEFAULT, EXACT, FAST = 0, 1, 2


def nearest_double(x: Fraction) -> float:
    """The double nearest to x, ties to the even significand, +-inf from 2^1024 on (after rounding)."""
    if x == 0:
        return 0.0
    sign, a = (-1.0 if x < 0 else 1.0), abs(x)
    p, q = a.numerator, a.denominator
    e = p.bit_length() - q.bit_length()  # 2^(e-1) < a < 2^(e+1)
    if Fraction(p, q) < Fraction(2) ** e:
        e -= 1  # now 2^e <= a < 2^(e+1)
    shift = max(e, -1022) - 52  # the quantum of the binade (subnormal below 2^-1022)
    scaled = a / Fraction(2) ** shift
    m = scaled.numerator // scaled.denominator
    rest = scaled - m
    if rest > Fraction(1, 2) or (rest == Fraction(1, 2) and m % 2 == 1):
        m += 1
    if m * Fraction(2) ** shift >= Fraction(2) ** 1024:
        return sign * math.inf
    return sign * math.ldexp(m, shift)


def exact_point(curve: RationalBezier, t: float) -> list:
    """P(t) in Fractions from the Bernstein form of the curve as given."""
    T, n = Fraction(t), curve.degree
    basis = [math.comb(n, i) * T ** i * (1 - T) ** (n - i) for i in range(n + 1)]
    ws = [Fraction(int(w.p), int(w.q)) for w in map(_fmpq, curve.weights)]
    den = sum(b * w for b, w in zip(basis, ws))
    pts = [[Fraction(int(x.p), int(x.q)) for x in map(_fmpq, p)] for p in curve.points]
    return [sum(b * w * p[k] for b, w, p in zip(basis, ws, pts)) / den for k in range(len(pts[0]))]


def _fmpq(x):
    from flint import fmpq

    return fmpq(x) if not isinstance(x, fmpq) else x


def expected(curve, ts) -> np.ndarray:
    return np.array([[nearest_double(x) for x in exact_point(curve, t)] for t in ts], dtype=float)


def kernel(curve, ts, mode=DEFAULT) -> np.ndarray:
    d = curve_data(curve)
    raw = K.vertices(d.power_orig, list(ts), d.n, mode)
    return np.frombuffer(raw, dtype=float).reshape(len(ts), d.dim)


def bits(a) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=float).view(np.uint64)


def assert_same(curve, ts):
    want = expected(curve, ts)
    got, exact, fast = kernel(curve, ts), kernel(curve, ts, EXACT), kernel(curve, ts, FAST)
    assert np.array_equal(bits(got), bits(want))
    assert np.array_equal(bits(exact), bits(want))
    settled = ~np.isnan(fast)
    assert np.array_equal(bits(fast[settled]), bits(want[settled]))
    return fast


def random_curve(rng: random.Random, scale: Fraction = Fraction(1), rational: bool = True, dim: int = 2):
    n = rng.randint(1, 7)
    pts = [[Fraction(rng.randint(-10 ** 9, 10 ** 9), rng.randint(1, 10 ** 6)) * scale for _ in range(dim)]
           for _ in range(n + 1)]
    if rational and rng.random() < 0.7:
        ws = [Fraction(rng.randint(1, 10 ** 6), rng.randint(1, 10 ** 4)) for _ in range(n + 1)]
        return RationalBezier(pts, ws)
    return RationalBezier(pts)


def random_ts(rng: random.Random, k: int = 24) -> list:
    ts = [0.0, 1.0, 0.5]
    ts += [rng.random() for _ in range(k)]
    ts += [rng.randint(0, 1024) / 1024 for _ in range(k // 3)]
    ts += [math.ldexp(rng.random(), -rng.randint(1, 60)) for _ in range(k // 3)]
    return ts


@pytest.mark.parametrize("seed", [pytest.param(k, marks=() if k < 4 else pytest.mark.slow) for k in range(12)])
def test_fast_path_is_the_nearest_double_on_random_curves(seed):
    rng = random.Random(seed)
    settled = total = 0
    for _ in range(12):
        c = random_curve(rng, dim=rng.choice([2, 2, 3]))
        fast = assert_same(c, random_ts(rng))
        settled += int((~np.isnan(fast)).sum())
        total += fast.size
    assert settled >= 0.9 * total  # the fast path does settle (almost) every coordinate of these curves


@pytest.mark.parametrize("scale", [Fraction(2) ** 600, Fraction(2) ** -600, Fraction(10) ** 300,
                                   Fraction(10) ** -300, Fraction(2) ** 1000, Fraction(2) ** -1070,
                                   Fraction(3) ** 700, Fraction(1, 3) ** 700])
def test_huge_and_tiny_coordinates(scale):
    rng = random.Random(str(scale)[:20])
    for _ in range(6):
        assert_same(random_curve(rng, scale), random_ts(rng, 12))


@pytest.mark.parametrize("weights", [[1e300, 1, 1e-300], [1e-300, 1, 1e300], [1, 1e300, 1], [1, 1e-300, 1],
                                     [1e-300, 2, 3, 1e300], [2 ** -900, 1, 2 ** 900]])
def test_extreme_weights(weights):
    rng = random.Random(7)
    pts = [[rng.randint(-9, 9), rng.randint(-9, 9)] for _ in weights]
    assert_same(RationalBezier(pts, [Fraction(w) for w in weights]), random_ts(rng, 12))


MIDPOINTS = [1 + Fraction(1, 2 ** 53), 1 + Fraction(3, 2 ** 53), -(1 + Fraction(1, 2 ** 53)),
             Fraction(2) ** 700 * (1 + Fraction(5, 2 ** 53)), Fraction(2) ** -700 * (3 + Fraction(1, 2 ** 52))]


@pytest.mark.parametrize("m", MIDPOINTS)
@pytest.mark.parametrize("weights", [None, [1, 3, 2, 5], [Fraction(1, 3), 7, Fraction(2, 7), 1]])
def test_exact_midpoints_go_to_the_exact_path(m, weights):
    """A coordinate constant at a midpoint between two doubles (X / W = m at every t, X and W not constant
    for rational weights): the fast path must not settle it (NaN in FAST mode), the result is the even
    neighbour. A fast path without its guard would return one of the two neighbours in FAST mode."""
    f = float(m)
    other = math.nextafter(f, math.inf if Fraction(f) < m else -math.inf)
    assert 2 * m == Fraction(f) + Fraction(other)  # m is the midpoint of two neighbouring doubles
    pts = [[m, Fraction(k, 7)] for k in range(4)]
    c = RationalBezier(pts, weights) if weights else RationalBezier(pts)
    ts = [0.0, 0.25, 0.5, 0.3, 1.0, 1 / 3]
    fast = assert_same(c, ts)
    assert np.isnan(fast[:, 0]).all()
    want = f if math.frexp(f)[0] * 2 ** 53 % 2 == 0 else other  # the even significand
    assert (kernel(c, ts)[:, 0] == want).all()


@pytest.mark.parametrize("k", [1, 10, 20, 30, 45, 60, 90, 200])
@pytest.mark.parametrize("side", [1, -1])
def test_near_midpoints(k, side):
    """m + side 2^-k ulp, m a midpoint: the fast path may settle it only with the right neighbour; within
    the double-double's resolution (k <= 30: 2^-83 relative) it does settle it."""
    m = 1 + Fraction(1, 2 ** 53) + side * Fraction(1, 2 ** (52 + k))
    pts = [[m, 1], [m, 2], [m, 0]]
    for weights in (None, [1, 3, 2], [Fraction(2, 3), 5, Fraction(1, 9)]):
        c = RationalBezier(pts, weights) if weights else RationalBezier(pts)
        fast = assert_same(c, [0.0, 0.5, 0.75, 1.0, 0.1])
        if k <= 30:
            assert not np.isnan(fast[:, 0]).any()


def test_constructed_tie_of_a_moving_coordinate():
    """x(t) = 2 m t passes through the midpoint m at t = 1/2 only: that vertex alone goes to the exact
    path."""
    m = 1 + Fraction(1, 2 ** 53)
    c = RationalBezier([[0, 0], [m, 1], [2 * m, 0]])
    ts = [0.0, 0.3, 0.5, 0.7, 0.1]  # (at t = 2^-j too: 2 m t is a midpoint)
    fast = assert_same(c, ts)
    assert np.isnan(fast[2, 0]) and not np.isnan(fast[[0, 1, 3, 4], 0]).any()
    assert kernel(c, ts)[2, 0] == 1.0


def test_zero_coordinates_and_overflow():
    big = Fraction(2) ** 1100
    c = RationalBezier([[0, 0], [big, -big], [2 * big, 0]])
    ts = [0.0, 0.5, 1.0, 0.125]
    got = kernel(c, ts)
    assert np.array_equal(bits(got), bits(expected(c, ts)))
    assert np.isinf(got[1:]).any() and bits(got[0]).tolist() == [0, 0]  # +0.0, as 0 / W in Python
    c = RationalBezier([[0, -1], [0, 1], [0, 0]], [1, 2, 1])
    assert_same(c, [0.0, 0.5, 0.25, 1.0])


def test_flatten_float_view_equals_the_independent_rounding():
    rng = random.Random(11)
    for _ in range(10):
        c = random_curve(rng, dim=2)
        f = flatten(c, "1e-3")
        want = np.array([[nearest_double(Fraction(int(x.p), int(x.q))) for x in p] for p in f.points])
        assert np.array_equal(bits(f.to_numpy()), bits(want))


coord = st.fractions(min_value=-10 ** 6, max_value=10 ** 6, max_denominator=10 ** 6)
weight = st.fractions(min_value=Fraction(1, 10 ** 4), max_value=10 ** 4, max_denominator=10 ** 4)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(1, 6).flatmap(lambda n: st.tuples(
    st.lists(st.tuples(coord, coord), min_size=n + 1, max_size=n + 1),
    st.one_of(st.none(), st.lists(weight, min_size=n + 1, max_size=n + 1)),
    st.lists(st.floats(0, 1), min_size=1, max_size=8))))
def test_property_fast_path_equals_the_exact_rounding(data):
    pts, ws, ts = data
    c = RationalBezier([list(p) for p in pts], ws) if ws else RationalBezier([list(p) for p in pts])
    assert_same(c, ts)


@pytest.mark.parametrize("seed", range(4))
def test_near_midpoints_with_inexact_coefficients(seed):
    """Coefficients of ~200 bits (not held exactly by a double-double) and a coordinate within 2^-100 ..
    2^-115 of a midpoint: the rounding of the coefficients and of every Horner step must be carried to the
    end for the fast path to stay on the right side."""
    rng = random.Random(seed)
    for _ in range(40):
        k = rng.randint(45, 62)
        m = (1 + Fraction(1, 2 ** 53)) * Fraction(3, 2) ** rng.randint(-3, 3)
        f = float(m)
        half = abs(Fraction(math.nextafter(f, math.inf)) - Fraction(f)) / 2
        mid = Fraction(f) + (half if Fraction(f) < m else -half)
        m = mid + rng.choice([1, -1]) * half / 2 ** k
        n = rng.randint(2, 5)
        ws = [Fraction(rng.getrandbits(200) | 1, rng.getrandbits(120) | 1) for _ in range(n + 1)]
        pts = [[m, Fraction(rng.getrandbits(150), rng.getrandbits(90) | 1)] for _ in range(n + 1)]
        ts = [rng.random() for _ in range(6)] + [0.5, 1.0]
        assert_same(RationalBezier(pts, ws), ts)
