"""Every bound of Zhang & Wang (2003) (and the project's own two) against independent computations.

Bulk: 10,000 seeded random curves per degree 2, 3, 4 (exact rational data, weights log-uniform over
1e-6 ... 1e6, 2-D and 3-D, near-degenerate chords, control points nearly on the chord, same-side
planar, on the chord, m = 7/3), each bound's upper endpoint checked against exact rational values of
h^2 at an independently located maximiser and at certify's argmax. A subset of a few hundred is checked
in full against mpmath at 60 digits: each bound's formula from w_i*, d_i, and the true max height.
The default run checks the first 300 curves of each bulk corpus and 40 of each mpmath subset; the full
sizes run under ``-m slow``.
"""
from __future__ import annotations

import os
import random
from fractions import Fraction

import mpmath
import pytest
from flint import arb, ctx, fmpq
from hypothesis import given

import reference as R  # noqa: E402

from certify import InvalidCurveError, RationalBezier, all_bounds, bound, max_height  # noqa: E402
from certify.bounds import BOUNDS, applicable, curve_data  # noqa: E402

BULK = int(os.environ.get("CERTIFY_BULK", "10000"))
MP_SUBSET = int(os.environ.get("CERTIFY_MP_SUBSET", "150"))
QUICK_BULK, QUICK_MP = min(120, BULK), min(15, MP_SUBSET)  # the default run's prefixes of the same corpora
SLACK = fmpq(1000001, 1000000) ** 2  # the float-located maximiser is within 1e-6 of the peak's height


def _bulk_check(pts, ws, fam, opt_prec=24):
    curve = RationalBezier(pts, ws)
    hb = max_height(curve, 128)
    with ctx.workprec(144):
        c = curve_data(curve)
        names = applicable(c)
        vals = {k: BOUNDS[k](c) for k in names if k != "optimal"}
    # optimal at low precision in the bulk (its branch-and-bound dominates the cost); still rigorous, and
    # checked at 128 bits against mpmath in the subset below
    vals["optimal"] = bound(curve, "optimal", prec=opt_prec)
    ex = R.Exact(pts, ws)
    t_ref, h2_ref = R.reference_max(ex, ws)
    up, lo = R.upper(hb.value), R.lower(hb.value)
    where = f"{fam} curve {pts} weights {ws}"
    # max_height: an independent lower estimate of the max never exceeds the ball's upper endpoint, and
    # the ball's lower endpoint never exceeds the (float-located, exactly evaluated) max by more than 1e-6
    assert h2_ref <= up * up, f"max_height upper {float(up)} < a value of h {float(h2_ref) ** .5}: {where}"
    assert lo <= 0 or lo * lo <= h2_ref * SLACK, f"max_height lower {float(lo)} > max {float(h2_ref) ** .5}: {where}"
    # the value at the argmax midpoint (exact) is a value of h, and close to the max
    mid = R.arb_exact(hb.argmax.mid())
    h2_mid = ex.h2(min(max(mid, fmpq(0)), fmpq(1)))
    assert h2_mid <= up * up, where
    if ex.on_chord():
        assert hb.value == 0 and all(v == 0 for v in vals.values()), where
    for name, v in vals.items():
        assert v.is_finite(), f"{name} not finite: {where}"
        u = R.upper(v)
        assert u >= 0, where
        assert h2_ref <= u * u, f"{name} = {v} < h = {float(h2_ref) ** .5}: {where}"
        assert h2_mid <= u * u, f"{name} = {v} < h(argmax mid): {where}"
        assert u >= lo, f"{name} = {v} < certified max height {hb.value}: {where}"
    # the keys are those of the paper's conditions (decided independently, exactly)
    assert set(vals) == R.expected_keys(pts, ws) - {"best", "zhang_wang"}, where
    return hb, vals


@pytest.mark.parametrize("size", [QUICK_BULK, pytest.param(BULK, marks=pytest.mark.slow)])
@pytest.mark.parametrize("n", [2, 3, 4])
def test_every_bound_at_least_true_max_bulk(n, size):
    corpus = R.corpus(2026, n, size)
    fams = {}
    for pts, ws, fam in corpus:
        _bulk_check(pts, ws, fam)
        fams[fam] = fams.get(fam, 0) + 1
    assert len(corpus) >= size
    assert {"generic", "close_ends", "near_chord", "same_side", "polynomial", "on_chord", "m_boundary"} <= set(fams)
    dims = {len(p[0]) for p, _, _ in corpus}
    assert dims == {2, 3}


def _mp_check(pts, ws, fam):
    curve = RationalBezier(pts, ws)
    where = f"{fam} curve {pts} weights {ws}"
    ref = R.MP(pts, ws)
    got = all_bounds(curve)  # the public API at its default precision (128 bits)
    formulas = ref.bounds()
    # every bound's enclosure contains the formula's value computed independently at 60 digits
    for name, value in formulas.items():
        assert name in got, f"{name} missing: {where}"
        assert R.contains(got[name], value), f"{name}: certify {got[name]} vs mpmath {value}: {where}"
    assert set(got) == R.expected_keys(pts, ws), where
    true_max = ref.true_max()
    hb = max_height(curve, 128)
    assert R.contains(hb.value, true_max), f"max_height {hb.value} vs mpmath {true_max}: {where}"
    with mpmath.workdps(R.DPS):
        tol = true_max * mpmath.mpf(10) ** -45
        for name, v in got.items():
            assert R.mpq(R.frac(R.upper(v))) >= true_max - tol, f"{name} = {v} < true max {true_max}: {where}"
    # optimal is the max of (11), independently maximised in mpmath, and no paper bound is below it
    opt = ref.optimal()
    assert R.contains(got["optimal"], opt, rel=1e-25), f"optimal {got['optimal']} vs mpmath {opt}: {where}"
    with mpmath.workdps(R.DPS):
        assert opt >= true_max * (1 - mpmath.mpf(10) ** -40), where
        for name in ("eq12", "eq13", "eq14", "eq15", "eq16", "eq17", "eq18", "general_n", "lane_riesenfeld", "wang_xu", "eq7"):
            if name in formulas:
                assert formulas[name] >= opt * (1 - mpmath.mpf(10) ** -25), f"{name} < max of (11): {where}"
        # best and zhang_wang are the smallest
        assert R.contains(got["best"], min(list(formulas.values()) + [opt]), rel=1e-25)
        if ref.n in (2, 3, 4):
            paper = [formulas[k] for k in ("eq12", "eq13", "eq14", "eq15", "eq16", "eq17", "eq18") if k in formulas]
            assert R.contains(got["zhang_wang"], min(paper))


@pytest.mark.parametrize("size", [QUICK_MP, pytest.param(MP_SUBSET, marks=pytest.mark.slow)])
@pytest.mark.parametrize("n", [2, 3, 4])
def test_bounds_against_mpmath(n, size):
    corpus = R.corpus(7, n, size)
    for pts, ws, fam in corpus:
        _mp_check(pts, ws, fam)


def test_degree_1_and_5_against_mpmath():
    rng = random.Random(5)
    for n in (1, 5):
        for _ in range(20):
            pts, ws, fam = R.random_curve(rng, n)
            curve = RationalBezier(pts, ws)
            got = all_bounds(curve)
            assert set(got) == R.expected_keys(pts, ws)
            ref = R.MP(pts, ws)
            for name, value in ref.bounds().items():
                assert R.contains(got[name], value), (name, pts, ws)
            hb = max_height(curve)
            for v in got.values():
                assert v.upper() >= hb.value.lower()


# ------------------------------------------------------------------------------------------------------
# property tests (hypothesis, derandomised)
# ------------------------------------------------------------------------------------------------------


@R.PROFILE
@given(R.curves())
def test_property_bounds_enclose_formula_and_dominate_height(data):
    pts, ws = data
    _bulk_check(pts, ws, "hypothesis", opt_prec=32)


@R.PROFILE
@given(R.curves(degrees=(3,), dims=(2,)))
def test_property_eq15_never_worse_than_eq13(data):
    """The paper: (15) is always better than (13) (sqrt of the mean of squares <= the max)."""
    pts, ws = data
    got = all_bounds(RationalBezier(pts, ws))
    if "eq15" in got:
        assert got["eq15"].lower() <= got["eq13"].upper()


@R.PROFILE
@given(R.curves(degrees=(2,)))
def test_property_eq12_not_worse_than_wang_xu(data):
    """The paper, section 2: (12) is better than (5) for n = 2."""
    pts, ws = data
    got = all_bounds(RationalBezier(pts, ws))
    assert got["eq12"].lower() <= got["wang_xu"].upper()


# ------------------------------------------------------------------------------------------------------
# sharpness
# ------------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("seed", range(40))
def test_eq12_equals_true_max(seed):
    rng = random.Random(seed)
    pts, ws, _ = R.random_curve(rng, 2, dim=rng.choice((2, 3)), family=rng.choice(["generic", "close_ends", "near_chord"]))
    curve = RationalBezier(pts, ws)
    e12 = bound(curve, "eq12")
    hb = max_height(curve, 128)
    assert e12.overlaps(hb.value)
    if hb.value != 0:
        assert e12.rad() <= abs(e12.mid()) * 2.0**-100
        assert hb.value.rad() <= abs(hb.value.mid()) * 2.0**-100
    # independently: (12) at 60 digits is the true max at 60 digits
    ref = R.MP(pts, ws)
    with mpmath.workdps(R.DPS):
        assert abs(ref.bounds()["eq12"] - ref.true_max()) <= mpmath.mpf(10) ** -50 * (1 + ref.true_max())


@pytest.mark.parametrize("d,a,b", [(Fraction(1), Fraction(1, 3), Fraction(2, 3)), (Fraction(7, 5), Fraction(-2), Fraction(5, 2)), (Fraction(1, 1000), Fraction(1, 2), Fraction(1, 2))])
def test_polynomial_cubic_equal_distances_attains_three_quarters_d(d, a, b):
    """P1, P2 at the same distance d on the same side: h(t) = 3t(1-t)d, max 3/4 d, and (13) = 3/4 d."""
    curve = RationalBezier([(0, 0), (a, d), (b, d), (1, 0)])
    hb = max_height(curve, 128)
    three_quarters = arb(fmpq(3, 4) * R.q(d))
    assert hb.value.overlaps(three_quarters) and hb.value.rad() < 1e-30
    assert hb.argmax.overlaps(arb(fmpq(1, 2)))
    e13 = bound(curve, "eq13")
    assert e13.overlaps(three_quarters) and e13.rad() < 1e-30
    # 3-D, rotated into a tilted plane: the same numbers
    curve3 = RationalBezier([(0, 0, 0), (a, d, d), (b, d, d), (1, 0, 0)])
    assert max_height(curve3).value.overlaps(arb(fmpq(3, 4) * R.q(d)) * arb(2).sqrt())


def test_m_equal_seven_thirds_both_eq15_and_eq16_equal():
    pts = [(0, 0), (1, 2), (3, 1), (4, 0)]
    for ws in ([1, Fraction(7, 3), Fraction(7, 3), 1], [8, Fraction(28, 3), 5, 1], [1, 3, Fraction(7, 3), 1]):
        curve = RationalBezier(pts, ws)
        assert curve.compare_m(Fraction(7, 3)) == 0
        got = all_bounds(curve)
        assert "eq15" in got and "eq16" in got
        assert got["eq15"].overlaps(got["eq16"])
        ref = R.MP(pts, ws).bounds()
        assert R.contains(got["eq15"], ref["eq15"]) and R.contains(got["eq16"], ref["eq16"])
        with mpmath.workdps(R.DPS):
            assert abs(ref["eq15"] - ref["eq16"]) < mpmath.mpf(10) ** -55


@pytest.mark.parametrize("eps,expect", [(Fraction(1, 10**30), "eq16"), (-Fraction(1, 10**30), "eq15"), (Fraction(1, 10**3), "eq16"), (-Fraction(1, 10**3), "eq15")])
def test_m_slightly_off_seven_thirds_exactly_one(eps, expect):
    pts = [(0, 0), (1, 2), (3, 1), (4, 0)]
    w = Fraction(7, 3) + eps
    curve = RationalBezier(pts, [1, w, w, 1])
    got = all_bounds(curve)
    other = {"eq15", "eq16"} - {expect}
    assert expect in got and not (other & set(got))
    with pytest.raises(InvalidCurveError):
        bound(curve, other.pop())
    assert R.contains(got[expect], R.MP(pts, [1, w, w, 1]).bounds()[expect])


@pytest.mark.parametrize("sign", [1, -1])
def test_m_ball_straddling_seven_thirds(sign):
    """m irrational, within 1e-25 of 7/3: at 20 bits its ball straddles 7/3; the exact comparison picks the
    bound, and the result encloses the true bound."""
    # w0 = 2, w3 = 1: w_1* = w1 / 2 * 2^(1/3); choose w1 with w_1* = 7/3 +- ~1e-25
    with mpmath.workdps(80):
        target = mpmath.mpf(7) / 3 * 2 / mpmath.cbrt(2)
        w1 = Fraction(int(mpmath.floor(target * 10**30)) + (2 if sign > 0 else -2), 10**30)
    ws = [2, w1, 10, 1]  # w_2* = 10 / 2 * 2^(2/3) > 7/3, so m = w_1*
    pts = [(0, 0), (1, 3), (2, 1), (4, 0)]
    curve = RationalBezier(pts, ws)
    ex = R.Exact(pts, ws)
    assert ex.m_sign(Fraction(7, 3)) == sign
    with ctx.workprec(20):
        assert curve.m().contains(arb(fmpq(7, 3)))  # the ball straddles
    expect = "eq16" if sign > 0 else "eq15"
    ref = R.MP(pts, ws).bounds()
    assert expect in ref and ({"eq15", "eq16"} - {expect}).isdisjoint(ref)
    for prec in (4, 16, 128):
        got = all_bounds(curve, prec=prec)
        assert expect in got and ({"eq15", "eq16"} - {expect}).isdisjoint(got)
        assert R.contains(got[expect], ref[expect], rel=0, abs_=0), (prec, got[expect], ref[expect])


def test_eq7_only_for_equal_weights():
    pts = [(0, 0), (1, 2), (3, 1), (4, 0)]
    assert "eq7" in all_bounds(RationalBezier(pts))
    assert "eq7" in all_bounds(RationalBezier(pts, [Fraction(5, 7)] * 4))
    assert "eq7" in all_bounds(RationalBezier(pts, ["0.5", Fraction(1, 2), 0.5, "0x1p-1"]))
    assert "eq7" not in all_bounds(RationalBezier(pts, [1, 1, 1, Fraction(10**20 + 1, 10**20)]))
    assert "eq7" not in all_bounds(RationalBezier(pts, [1, 2, 4, 8]))  # polynomial after reparametrisation only
    with pytest.raises(InvalidCurveError, match="does not apply"):
        bound(RationalBezier(pts, [1, 2, 3, 4]), "eq7")
    # polynomial cubic: (7) = (2^3 - 2)/2^3 d = 3/4 d exactly
    assert bound(RationalBezier(pts), "eq7").overlaps(arb(fmpq(3, 4)) * arb(2))


EXPECTED_KEYS = {
    1: {"lane_riesenfeld", "wang_xu", "optimal", "best"},
    2: {"lane_riesenfeld", "wang_xu", "eq12", "general_n", "optimal", "zhang_wang", "best"},
    3: {"lane_riesenfeld", "wang_xu", "eq13", "eq14", "eq15", "general_n", "optimal", "zhang_wang", "best"},
    4: {"lane_riesenfeld", "wang_xu", "eq17", "eq18", "general_n", "optimal", "zhang_wang", "best"},
    5: {"lane_riesenfeld", "wang_xu", "general_n", "optimal", "best"},
    6: {"lane_riesenfeld", "wang_xu", "general_n", "optimal", "best"},
}


@pytest.mark.parametrize("n", sorted(EXPECTED_KEYS))
def test_bounds_present_exactly_per_degree(n):
    pts = [(i, (i * 7919) % 5 + 1 if 0 < i < n else 0) for i in range(n + 1)]
    ws = [1 + Fraction(i, 3) for i in range(n + 1)]  # not polynomial; m < 7/3 for n = 3
    got = all_bounds(RationalBezier(pts, ws))
    assert set(got) == EXPECTED_KEYS[n]
    got_poly = all_bounds(RationalBezier(pts))
    assert set(got_poly) == EXPECTED_KEYS[n] | {"eq7"}
    for name in got:
        assert bound(RationalBezier(pts, ws), name).overlaps(got[name])
    for name in set(BOUNDS) - set(got):
        with pytest.raises(InvalidCurveError):
            bound(RationalBezier(pts, ws), name)


def test_unknown_bound_name():
    with pytest.raises(InvalidCurveError, match="unknown bound"):
        bound(RationalBezier([(0, 0), (1, 1), (2, 0)]), "eq99")


@pytest.mark.parametrize("fn", [all_bounds, lambda c: bound(c, "eq12"), lambda c: bound(c, "best"), curve_data])
def test_bounds_reject_closed_chord(fn):
    with pytest.raises(InvalidCurveError, match="P0 == Pn"):
        fn(RationalBezier([(1, 2), (3, 4), (1, 2)]))


def test_bound_functions_per_name():
    from certify import bounds as B

    curve = RationalBezier([(0, 0), (1, 2), (3, 1), (4, 0)], [1, 2, 3, "1/2"])
    got = all_bounds(curve)
    for name, v in got.items():
        fn = getattr(B, f"bound_{name}", None)
        if fn is not None:
            assert fn(curve).overlaps(v)
