"""The C kernel and the Python float path compute the same floats (per-curve data, float proofs, the segment
filter), and the float error bounds they rest on hold against exact rational arithmetic."""
from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
from flint import fmpq

from certify import RationalBezier
from certify.intersection import floatsearch as F, line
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


def test_per_curve_floats_are_within_their_bounds():
    """Every float of FloatCurve (fast and exact path) lies within exy / ew of the exact scaled rational."""
    for a, b in _pairs()[::3]:
        for c in (a, b):
            fc = FloatCurve(c, "numpy")
            scale = Fraction(2) ** -fc.e
            if fc.polynomial:
                exact = [(_exact(p[0]) * scale, _exact(p[1]) * scale, None) for p in c.points]
            else:
                ws = Fraction(2) ** -fc.f
                exact = [(_exact(w * p[0]) * scale * ws, _exact(w * p[1]) * scale * ws, _exact(w) * ws)
                         for p, w in zip(c.points, c.weights)]
            for i, (x, y, w) in enumerate(exact):
                assert abs(Fraction(fc.xl[i]) - x) <= Fraction(fc.exy)
                assert abs(Fraction(fc.yl[i]) - y) <= Fraction(fc.exy)
                if w is not None:
                    assert abs(Fraction(fc.wl[i]) - w) <= Fraction(fc.ew)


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
