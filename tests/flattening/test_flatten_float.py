"""The float filter of the default flattening (certify/flattening/floatfilter.py, _kernel.c): it never accepts a
piece that is not within eps of its segment (against the certified Arb enclosure of the piece's true
deviation and exact rational samples), it defers near-ties to Arb, and flattening with it matches the Arb
path."""
from __future__ import annotations

import math
import random
from fractions import Fraction

import pytest
from flint import fmpq
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from certify import RationalBezier, flatten
from certify.flattening import floatfilter as FF
from certify.flattening.prepared import Prepared

from flatten_reference import _argmax, _float_dist, _point_q, check_flattening, seg_dist2

needs_kernel = pytest.mark.skipif(FF._kernel is None, reason="the C kernel certify.kernel._cflatten is not built")


def _q(x) -> fmpq:
    x = Fraction(x)
    return fmpq(x.numerator, x.denominator)


def lower_deviation2(curve, prep: Prepared, a: float, b: float) -> fmpq:
    """An exact lower bound of the squared largest distance of the arc [a, b] from the segment [P(a), P(b)]
    (independent of the float filter): the exact squared distance, in rationals, at 16 samples and at the
    maximiser found by a float golden-section search (in the translated frame, so well scaled); it is within
    about 1e-16 relative of the true maximum at a smooth peak."""
    pts_f = [tuple(float(c) for c in p) for p in prep.translated_points]
    ws_f = [float(w) for w in curve.weights]
    A, B = (_float_point(pts_f, ws_f, t) for t in (a, b))
    t_star = _argmax(lambda t: _float_dist(pts_f, ws_f, t, A, B), a, b, True)
    pts = [tuple(c for c in p) for p in prep.translated_points]
    ws = list(curve.weights)
    qa, qb = _q(a), _q(b)
    Aq, Bq = _point_q(pts, ws, qa), _point_q(pts, ws, qb)
    ts = [qa + (qb - qa) * fmpq(i, 16) for i in range(17)] + [_q(t_star)]
    return max(seg_dist2(_point_q(pts, ws, t), Aq, Bq) for t in ts)


def _float_point(pts, ws, t):
    n = len(pts) - 1
    basis = [math.comb(n, i) * t ** i * (1 - t) ** (n - i) * ws[i] for i in range(n + 1)]
    den = sum(basis)
    return [sum(bb * p[k] for bb, p in zip(basis, pts)) / den for k in range(len(pts[0]))]


def below(x2: fmpq, rel: float) -> float:
    """A float eps with eps^2 < x2 (1 + rel)^2 ... as close as floats allow: sqrt(x2) (1 + rel) rounded
    down, checked exactly (rel < 0: strictly below sqrt(x2))."""
    e = math.sqrt(float(x2)) * (1 + rel)
    while fmpq(*e.as_integer_ratio()) ** 2 >= x2 and rel < 0:
        e = math.nextafter(e, 0)
    return e


@st.composite
def pieces(draw):
    n = draw(st.integers(2, 6))
    dim = draw(st.sampled_from([2, 3]))
    scale = draw(st.sampled_from([Fraction(1, 10 ** 6), Fraction(1), Fraction(10 ** 6)]))
    offset = draw(st.sampled_from([0, 10 ** 6, -10 ** 6, 3]))
    pts = [[offset + scale * Fraction(draw(st.integers(-1024, 1024)), 1024) for _ in range(dim)]
           for _ in range(n + 1)]
    polynomial = draw(st.booleans())
    ws = None if polynomial else [Fraction(10 ** draw(st.floats(-2, 2))).limit_denominator(1000)
                                  for _ in range(n + 1)]
    curve = RationalBezier(pts, ws)
    k = draw(st.integers(1, 24))  # width 2^-k
    width = 2.0 ** -k
    a = math.ldexp(draw(st.integers(0, 2 ** 12)), -12) * (1 - width)
    a = math.floor(a / width) * width if draw(st.booleans()) else a
    b = min(1.0, a + width)
    hint = draw(st.sampled_from([-1.0, 0.5, 0.37, 0.9]))
    delta = draw(st.sampled_from([-1e-15, -1e-9, 1e-15, 1e-9, 1e-6, 1e-4, 1e-2, 1.0]))
    return curve, a, b, hint, delta


@needs_kernel
@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(case=pieces())
def test_float_filter_never_accepts_a_piece_beyond_eps(case):
    """eps within delta (down to 1e-15 relative) of the true deviation: below it the filter must refuse;
    above it an accepted bound U must be >= the true deviation and <= eps."""
    curve, a, b, hint, delta = case
    prep = Prepared(curve, fmpq(1, 10 ** 12))
    low2 = lower_deviation2(curve, prep, a, b)
    if not low2 > 0:
        return
    eps = below(low2, delta)
    U = FF.certify_piece(prep, eps, a, b, hint)
    if delta < 0:  # eps below a deviation the arc attains: the filter must not accept
        assert U is None, (U, eps, float(low2))
        return
    if U is not None:
        assert U <= eps and fmpq(*U.as_integer_ratio()) ** 2 >= low2


@needs_kernel
@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(case=pieces(), k=st.integers(1, 12))
def test_float_filter_at_eps_down_to_1e_12_of_the_size(case, k):
    """eps = 10^-k of the curve's size: an accepted piece is within eps by exact rational samples and the
    exact value at the maximiser."""
    curve, a, b, hint, _ = case
    prep = Prepared(curve, fmpq(1, 10 ** 12))
    eps = prep.size * 10.0 ** -k
    U = FF.certify_piece(prep, eps, a, b, hint)
    if U is not None:
        assert U <= eps and fmpq(*U.as_integer_ratio()) ** 2 >= lower_deviation2(curve, prep, a, b)


@needs_kernel
def test_adversarial_pieces_within_1e_15_of_eps_are_deferred():
    """Pieces whose deviation is within 1e-15 relative of eps: below it the filter must refuse (and the
    flattening defers them to Arb); an acceptance just above it must still be true."""
    rng = random.Random(8)
    refused = 0
    for trial in range(40):
        n = rng.randint(2, 6)
        dim = 2 + trial % 2
        pts = [[Fraction(rng.randint(-1000, 1000), 1000) for _ in range(dim)] for _ in range(n + 1)]
        ws = [Fraction(10 ** rng.uniform(-2, 2)).limit_denominator(1000) for _ in range(n + 1)]
        curve = RationalBezier(pts, ws)
        prep = Prepared(curve, fmpq(1, 10 ** 12))
        a, b = 0.25, 0.25 + 2.0 ** -rng.randint(3, 12)
        low2 = lower_deviation2(curve, prep, a, b)
        for rel in (-1e-15, -2.0 ** -52):
            assert FF.certify_piece(prep, below(low2, rel), a, b, 0.5) is None
            refused += 1
        U = FF.certify_piece(prep, below(low2, 1e-15), a, b, 0.5)
        if U is not None:
            assert fmpq(*U.as_integer_ratio()) ** 2 >= low2
    assert refused == 80


@needs_kernel
@pytest.mark.parametrize("seed", range(6))
def test_float_path_matches_the_arb_path(seed, monkeypatch):
    """The default flattening with the float filter against the Arb path (kernel hidden): segments within
    1 % (+1), both certified by the independent check."""
    rng = random.Random(seed)
    n = 2 + seed % 5
    dim = 3 if seed % 3 == 2 else 2
    pts = [[Fraction(rng.randint(0, 1024), 1024) for _ in range(dim)] for _ in range(n + 1)]
    ws = [Fraction(10 ** rng.uniform(-2, 2)).limit_denominator(1000) for _ in range(n + 1)]
    curve = RationalBezier(pts, ws)
    eps = Fraction(1, 10 ** 4)
    fast = flatten(curve, eps)
    assert fast.stats["certified_by"].get(FF.BY, 0) >= fast.segments * 0.9
    monkeypatch.setattr(FF, "_kernel", None)
    slow = flatten(curve, eps)
    assert FF.BY not in slow.stats["certified_by"]
    assert abs(fast.segments - slow.segments) <= 1 + 0.01 * slow.segments
    for f in (fast, slow):
        rep = check_flattening(curve, f, samples=6)
        assert rep.vertices_exact and not rep.violations


@needs_kernel
def test_coordinates_near_1e6_at_tiny_eps_defer_to_arb_and_stay_certified():
    """eps = 1e-14 of the size is below the filter's margin: the pieces go to the Arb path, which certifies
    them (the answer stays right, only slower). The curve bulges by about 1e-12 of its size, so that a few
    segments do."""
    bulge = Fraction(1, 10 ** 12)
    curve = RationalBezier([[10 ** 6, 10 ** 6], [10 ** 6 + Fraction(1, 3), 10 ** 6 + bulge],
                            [10 ** 6 + Fraction(2, 3), 10 ** 6 - bulge], [10 ** 6 + 1, 10 ** 6]],
                           [1, Fraction(1, 3), 2, 1])
    f = flatten(curve, Fraction(1, 10 ** 14))
    assert 2 <= f.segments <= 40
    assert f.stats.get("float_filter_deferred", 0) > 0
    rep = check_flattening(curve, f, samples=4)
    assert rep.vertices_exact and not rep.violations
    g = flatten(curve, Fraction(1, 10 ** 12) / 8)
    assert g.stats["certified_by"].get(FF.BY, 0) == g.segments
    rep = check_flattening(curve, g, samples=4)
    assert rep.vertices_exact and not rep.violations


def test_batched_vertices_equal_the_exact_points():
    rng = random.Random(3)
    for dim in (2, 3):
        pts = [[Fraction(rng.randint(-99, 99), rng.randint(1, 9)) for _ in range(dim)] for _ in range(5)]
        curve = RationalBezier(pts, [Fraction(rng.randint(1, 50), rng.randint(1, 7)) for _ in range(5)])
        prep = Prepared(curve, fmpq(1, 1000))
        ts = [fmpq(0), fmpq(1), fmpq(1, 3)] + [fmpq(rng.randint(1, 2 ** 40 - 1), 2 ** 40) for _ in range(20)]
        ref = [_point_q([tuple(p) for p in curve.points], list(curve.weights), t) for t in ts]
        assert prep.vertices(ts, translated=False) == ref
        assert prep.vertices(ts) == [prep.vertex(t) for t in ts]
