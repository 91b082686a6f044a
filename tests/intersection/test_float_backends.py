"""The C kernel and the Python float path compute the same floats (per-curve data, float proofs, the segment
filter), and the float error bounds they rest on hold against exact rational arithmetic."""
from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
from flint import fmpq

from certify import RationalBezier
from certify.intersection import floatproof, floatsearch as F, line
from certify.intersection.floats import FloatCurve, _fast_data, fast_data
from certify.kernel import fp
from certify.kernel.backend import intersect_kernel

from intersect_helpers import load_peer, random_pairs

needs_kernel = pytest.mark.skipif(intersect_kernel is None, reason="the C kernel is not built")


def _pairs():
    curves, cases = load_peer()
    return [(curves[c["curve1"]], curves[c["curve2"]]) for c in cases] + random_pairs(30, seed=99)


def _exact(q) -> Fraction:
    return Fraction(int(q.p), int(q.q))


@needs_kernel
def test_per_curve_floats_are_the_same_in_c_and_python():
    seen = 0
    for a, b in _pairs():
        for c in (a, b):
            py = _fast_data(c)
            assert fast_data(c) == py
            seen += py is not None
    assert seen > 100


def _scaled_exact(c, fc) -> list:
    """The exact scaled homogeneous coefficients (X_i, Y_i, W_i or None) FloatCurve approximates."""
    scale = Fraction(2) ** -fc.e
    if fc.polynomial:
        return [(_exact(p[0]) * scale, _exact(p[1]) * scale, None) for p in c.points]
    ws = Fraction(2) ** -fc.f
    return [(_exact(w * p[0]) * scale * ws, _exact(w * p[1]) * scale * ws, _exact(w) * ws)
            for p, w in zip(c.points, c.weights)]


def _within_bounds(c, backend="numpy") -> None:
    fc = FloatCurve(c, backend)
    for i, (x, y, w) in enumerate(_scaled_exact(c, fc)):
        assert abs(Fraction(fc.xl[i]) - x) <= Fraction(fc.exy)
        assert abs(Fraction(fc.yl[i]) - y) <= Fraction(fc.exy)
        if w is not None:
            assert abs(Fraction(fc.wl[i]) - w) <= Fraction(fc.ew)


def test_per_curve_floats_are_within_their_bounds():
    """Every float of FloatCurve (fast and exact path) lies within exy / ew of the exact scaled rational."""
    for a, b in _pairs()[::3]:
        for c in (a, b):
            _within_bounds(c)


EDGES = [  # (curve, all its coordinates floats)
    (RationalBezier([[0.1, 0.7], [0.3, -2.5], [2.0 ** -60, 3.0]]), True),
    (RationalBezier([[2 ** 53, -(2 ** 53)], [1, 2], [0.5, 0.25]]), True),
    (RationalBezier([[fmpq(1, 3), 0.7], [0.3, -2.5], [1, 3]]), False),  # 1/3 is not a float
    (RationalBezier([[2 ** 53 + 1, 0], [1, 2], [3, 4]]), False),  # 54 significant bits
    (RationalBezier([[fmpq(3, 2 ** 63), 1], [1, 2], [3, 4]]), False),  # a float, beyond the test's 2^62: inexact
    (RationalBezier([[0.1, 0.7], [0.3, -2.5], [0.5, 3.0]], [1, 2, 1]), False),  # rational: products round
]


@pytest.mark.parametrize("curve, floats", EDGES)
def test_float_coordinates_convert_without_error(curve, floats):
    """A polynomial curve whose coordinates are all floats is held exactly (exy only the 2 eta of the bound);
    every other keeps its rounding bound; C and Python agree, and the bounds hold against the exact data."""
    data = _fast_data(curve)
    top = max(max(map(abs, data[4])), max(map(abs, data[5])))
    assert (data[7] <= 3 * fp.ETA) == floats
    if not floats:
        assert data[7] >= 4 * fp.U * top
    if intersect_kernel is not None:
        assert fast_data(curve) == data
        _within_bounds(curve, None)
    _within_bounds(curve)


def test_moved_balls_hold_the_exact_moved_coefficients():
    """BallCurve.moved(cx, cy): the balls of X_i - cx W_i, Y_i - cy W_i and of their second differences hold
    the exact values (exact scaled coefficients from the rational data)."""
    checked = 0
    for a, b in _pairs()[::4] + [(c, c) for c, _ in EDGES]:
        for c in (a, b):
            fc = FloatCurve(c, "numpy")
            bc = floatproof.BallCurve(fc.xl, fc.yl, fc.wl, fc.exy, fc.ew)
            cx, cy = fc.xl[1] + 2.0 ** -20, fc.yl[-1] / 3
            moved = bc.moved(cx, cy)
            rows = _scaled_exact(c, fc)
            for k, shift in ((0, cx), (1, cy)):
                want = [r[k] - Fraction(shift) * (1 if r[2] is None else r[2]) for r in rows]
                poly = moved.polys[k]
                n = len(want) - 1
                dd = [n * (n - 1) * (want[i + 2] - 2 * want[i + 1] + want[i]) for i in range(n - 1)]
                for (m, r), v in zip(poly.c + poly.dd, want + dd):
                    assert abs(Fraction(m) - v) <= Fraction(r), (c, k)
                    checked += 1
    assert checked > 400


@needs_kernel
def test_float_proofs_are_the_same_in_c_and_python():
    proofs = 0
    for a, b in _pairs()[::2]:
        pd = F.pair_data(FloatCurve(a), FloatCurve(b), "best", "best", 2.0 ** -42, 42)
        o1, o2 = F.search(pd, "numpy", prove=True), F.search(pd, "c", prove=True)
        assert o1.claims == o2.claims
        assert [None if p is None else tuple(p) for p in o1.proofs] == \
            [None if p is None else tuple(p) for p in o2.proofs]
        proofs += sum(p is not None for p in o1.proofs)
    assert proofs > 20


@needs_kernel
def test_segment_filter_is_the_same_in_c_and_python():
    pairs = _pairs()
    agree = 0
    for a, b in pairs:
        for seg, cur in ((a, b), (b, a)):
            if seg.degree == 1 and cur.degree <= 2:
                assert line.separated(seg, cur) == line.separated(seg, cur, "numpy")
                agree += 1
    assert agree > 5


def test_pieces_beyond_the_level_limit_decide_nothing():
    """A piece whose generation times degree exceeds MAX_LEVELS has no valid enclosure (its error bound is not
    covered by SAFE): never pruned, never flat, never resolved."""
    c = RationalBezier([(fmpq(0), fmpq(0)), (fmpq(1, 3), fmpq(1)), (fmpq(1), fmpq(0))])
    pd = F.pair_data(FloatCurve(c), FloatCurve(c), "best", "best", 2.0 ** -42, 42)
    n = pd.n[0]
    gen = np.array([fp.MAX_LEVELS // n, fp.MAX_LEVELS // n + 1], dtype=float)
    X, Y = np.vstack([pd.X[0]] * 2), np.vstack([pd.Y[0]] * 2)
    P = F.Pieces(np.zeros(2), np.ones(2), gen, X, Y, None)
    g = F.Geometry(P, pd, 0)
    assert list(g.valid) == [True, False]
    assert np.isfinite(g.ex[0]) and g.ex[1] == np.inf and g.xlo[1] == -np.inf
    assert not g.flat[1] and not g.resolved[1]
