"""max_height: the certified true maximum height, against mpmath, an Arb branch-and-bound and exact values."""
from __future__ import annotations

import random
from fractions import Fraction
from math import comb

import pytest
from flint import arb, ctx, fmpq
from hypothesis import given

import reference as R  # noqa: E402

from certify import HeightEnclosure, RationalBezier, max_height  # noqa: E402
from certify.height import height_at  # noqa: E402
from certify.kernel.maximize import maximize  # noqa: E402


def _curves(seed, count, degrees=(2, 3, 4)):
    rng = random.Random(seed)
    return [R.random_curve(rng, rng.choice(degrees)) for _ in range(count)]


@pytest.mark.parametrize("prec", [64, 128, 256, 512])
def test_relative_radius(prec):
    for pts, ws, fam in _curves(prec, 40):
        hb = max_height(RationalBezier(pts, ws), prec)
        if hb.value == 0:
            assert R.Exact(pts, ws).on_chord()
            continue
        assert hb.value.rad() < abs(hb.value.mid()) * 2.0 ** -(prec - 16), (prec, fam, pts, ws, hb.value)
        assert hb.value.lower() > 0


def test_against_mpmath_and_exact_argmax():
    for pts, ws, fam in _curves(11, 120, degrees=(1, 2, 3, 4, 5)):
        curve = RationalBezier(pts, ws)
        hb = max_height(curve, 128)
        ref = R.MP(pts, ws).true_max()
        where = (fam, pts, ws)
        assert R.contains(hb.value, ref), (hb.value, ref, where)
        ex = R.Exact(pts, ws)
        # the argmax encloses a maximiser: at its midpoint (exact) h is the max, when the ball is narrow
        assert hb.argmax.lower() >= -1e-8 and hb.argmax.upper() <= 1 + 1e-8  # arb radii are 30-bit
        mid = min(max(R.arb_exact(hb.argmax.mid()), fmpq(0)), fmpq(1))
        h2 = ex.h2(mid)
        up = R.upper(hb.value)
        assert h2 <= up * up, where
        if hb.argmax.rad() < 1e-20 and hb.value != 0:
            lo = R.lower(hb.value)
            assert h2 >= lo * lo * (1 - fmpq(1, 10**15)), where
        else:
            # a wide argmax is a union of candidates: one of them, within it, attains the max
            inside = [h for t, h in hb.candidates if hb.argmax.contains(t)]
            assert any(h.overlaps(hb.value) for h in inside) or hb.value == 0, where


def _arb_h2_functions(pts, ws):
    """h^2 and its derivative on Arb balls, from the exact data by my own Bernstein sums."""
    ex = R.Exact(pts, ws)
    n = ex.n
    w = [arb(x) for x in ex.w]
    c = [[arb(x) for x in ci] for ci in ex.c]
    vv = arb(ex.vv)
    k = len(c[0])

    def parts(t):
        s = 1 - t
        B = [comb(n, i) * t**i * s ** (n - i) for i in range(n + 1)]
        dB = [comb(n, i) * ((i * t ** (i - 1) if i else 0) * s ** (n - i) - t**i * ((n - i) * s ** (n - i - 1) if n - i else 0)) for i in range(n + 1)]
        D = sum((B[i] * w[i] for i in range(n + 1)), arb(0))
        dD = sum((dB[i] * w[i] for i in range(n + 1)), arb(0))
        N = [sum((B[i] * w[i] * c[i][j] for i in range(n + 1)), arb(0)) for j in range(k)]
        dN = [sum((dB[i] * w[i] * c[i][j] for i in range(n + 1)), arb(0)) for j in range(k)]
        return N, dN, D, dD

    def f(t):
        N, _, D, _ = parts(t)
        return sum((x * x for x in N), arb(0)) / (vv * D * D)

    def df(t):
        N, dN, D, dD = parts(t)
        nn = sum((x * x for x in N), arb(0))
        ndn = sum((x * y for x, y in zip(N, dN)), arb(0))
        return (2 * ndn * D - 2 * nn * dD) / (vv * D * D * D)

    return f, df


def test_agrees_with_branch_and_bound():
    """An independent method: certify.maximize (Arb branch-and-bound) on my own h^2."""
    rng = random.Random(5)
    for _ in range(30):
        n = rng.choice((2, 3, 4))
        pts, _, fam = R.random_curve(rng, n, family=rng.choice(["generic", "same_side", "close_ends"]))
        ws = [R.log_uniform_rational(rng, 0.1, 10) for _ in range(n + 1)]  # moderate: B&B converges
        hb = max_height(RationalBezier(pts, ws), 128)
        f, df = _arb_h2_functions(pts, ws)
        with ctx.workprec(100):
            got = maximize(f, df, prec=64, rel_tol=1e-12, max_boxes=3000)
            assert got.value.is_finite() and got.value.rad() < 1e-9 * got.value.mid()
            assert (hb.value * hb.value).overlaps(got.value), (fam, pts, ws, hb.value, got.value.sqrt())


def test_3d_curve_known_value():
    # a planar curve, rotated into 3-D: the max height is the same as in 2-D
    pts2 = [(0, 0), (1, 2), (3, 1), (4, 0)]
    ws = [1, 2, 3, "1/2"]
    h2 = max_height(RationalBezier(pts2, ws), 200).value
    # rotation (x, y) -> (x, 3y/5, 4y/5) is an isometry onto a plane containing the chord
    pts3 = [(x, Fraction(3 * y, 5), Fraction(4 * y, 5)) for x, y in pts2]
    h3 = max_height(RationalBezier(pts3, ws), 200).value
    assert h2.overlaps(h3) and h3.rad() < 1e-50
    # and a twisted 3-D quartic against mpmath
    pts = [(0, 0, 0), (1, 2, 0), (2, 3, 1), (3, 1, 2), (4, 0, 0)]
    ws = [1, 2, "1/2", 3, 1]
    hb = max_height(RationalBezier(pts, ws), 128)
    assert R.contains(hb.value, R.MP(pts, ws).true_max())


def test_degree_1_height_zero():
    for pts, ws in [([(0, 0), (3, 4)], None), ([(1, 2, 3), (4, 5, 7)], [1, 5]), ([("1/3", 0), (0, "0x1p-60")], [2, "1e-6"])]:
        hb = max_height(RationalBezier(pts, ws))
        assert hb.value == 0
        assert hb.argmax.contains(arb(0)) or hb.argmax.contains(arb(1)) or hb.argmax.lower() >= 0


@pytest.mark.parametrize("n", [2, 3, 4, 5])
def test_curve_on_chord_height_zero(n):
    rng = random.Random(n)
    for dim in (2, 3):
        pts, ws, _ = R.random_curve(rng, n, dim=dim, family="on_chord")
        assert R.Exact(pts, ws).on_chord()
        hb = max_height(RationalBezier(pts, ws))
        assert hb.value == 0


def test_symmetric_two_peaks_argmax_contains_a_maximiser():
    # S-shaped symmetric cubic: two equal peaks at t and 1 - t
    curve = RationalBezier([(0, 0), (1, 1), (2, -1), (3, 0)])
    hb = max_height(curve, 128)
    ref = R.MP([(0, 0), (1, 1), (2, -1), (3, 0)], [1, 1, 1, 1]).true_max()
    assert R.contains(hb.value, ref)
    inside = [(t, h) for t, h in hb.candidates if hb.argmax.contains(t) and h.overlaps(hb.value)]
    assert len(inside) >= 2  # both peaks
    for t, _ in inside:
        tm = R.arb_exact(t.mid())
        assert R.Exact([(0, 0), (1, 1), (2, -1), (3, 0)], [1] * 4).h2(tm) <= R.upper(hb.value) ** 2


def test_height_at_encloses_exact():
    pts, ws = [(0, 0), (1, 2), (3, 1), (4, 0)], [1, 2, 3, Fraction(1, 2)]
    curve = RationalBezier(pts, ws)
    ex = R.Exact(pts, ws)
    for t in (fmpq(0), fmpq(1, 3), fmpq(1, 2), fmpq(9, 10), fmpq(1)):
        with ctx.workprec(120):
            h = height_at(curve, arb(t))
            h2 = ex.h2(t)
            assert R.lower(h * h) <= h2 <= R.upper(h * h)


def test_enclosure_object():
    hb = max_height(RationalBezier([(0, 0), (1, 2), (2, 0)]))
    assert isinstance(hb, HeightEnclosure)
    assert abs(float(hb) - 1.0) < 1e-15  # polynomial parabola: max height 1 at t = 1/2
    assert hb.argmax.contains(arb(fmpq(1, 2)))
    ts = [t for t, _ in hb.candidates]
    assert any(t == 0 for t in ts) and any(t == 1 for t in ts)


@R.PROFILE
@given(R.curves(degrees=(2, 3, 4, 5)))
def test_property_max_height_brackets_reference(data):
    pts, ws = data
    hb = max_height(RationalBezier(pts, ws), 96)
    ex = R.Exact(pts, ws)
    t, h2 = R.reference_max(ex, ws)
    up, lo = R.upper(hb.value), R.lower(hb.value)
    assert h2 <= up * up
    assert lo <= 0 or lo * lo <= h2 * fmpq(1000001, 1000000) ** 2
    if hb.value != 0:
        assert hb.value.rad() < abs(hb.value.mid()) * 2.0**-80
    # h at sampled points (exact) never exceeds the max
    for k in range(1, 8):
        assert ex.h2(fmpq(k, 8)) <= up * up
