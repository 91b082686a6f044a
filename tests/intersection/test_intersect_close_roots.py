"""Close roots: pairs of curves whose crossings are 1e-20 ... 1e-300 apart, for both methods, every fast path
(the segment closed form, elimination at low degree) and certify.arrange, checked against an independent
exact computation (:mod:`close_roots_truth`: sympy's Groebner basis and exact real root isolation).

Every solution must lie in exactly one returned box, every ``unique`` box must hold exactly one solution,
no two boxes may meet — for the Arb balls, for the balls rebuilt from a pickle, for the ``--json`` decimal
intervals and, with the exact method, for its t_exact x s_exact isolating intervals — and every crossing of
these pairs (all transversal) must come back ``unique``, so the number of solutions is right.
"""
from __future__ import annotations

import functools
from fractions import Fraction as F
from math import comb

import pytest
from flint import arb, ctx
from hypothesis import HealthCheck, given, settings, strategies as st

from close_roots_truth import ball_ends, check_arrangement, check_result, solutions

from certify import RationalBezier, arrange, intersect
from certify.intersection.result import UNIQUE, Intersection, IntersectionResult

METHODS = ("subdivision", "exact")
SEPARATIONS = (20, 50, 100, 150, 200, 300)  # crossings 10^-k apart


def quick(values, fast):
    """``values`` as parameters, those not in ``fast`` marked slow (the default run checks ``fast``)."""
    return [pytest.param(v, marks=() if v in fast else pytest.mark.slow) for v in values]


def _bernstein(coeffs, n):
    """Bernstein coefficients (degree n) of the polynomial with power coefficients ``coeffs``."""
    a = list(coeffs) + [0] * (n + 1 - len(coeffs))
    return [sum(F(comb(k, i), comb(n, i)) * a[i] for i in range(k + 1)) for k in range(n + 1)]


def _graph(ys, n):
    """The curve (2t - 1, y(t)) of degree n, y with power coefficients ``ys`` in t."""
    return list(zip(_bernstein([-1, 2], n), _bernstein(ys, n))), None


def _affine(curve, scale, shift):
    pts, ws = curve
    return [(F(p[0]) * scale + shift[0], F(p[1]) * scale + shift[1]) for p in pts], ws


def _reverse(curve):
    pts, ws = curve
    return pts[::-1], (None if ws is None else ws[::-1])


def _cubic(d, scale=1):
    """y = (x^3 - d^2 x) / scale, x = 2t - 1: zeros at x = 0, +-d."""
    return _graph([(-1 + d * d) / scale, (6 - 2 * d * d) / scale, F(-12, scale), F(8, scale)], 3)


def family(name: str, k: int):
    """(a, b) as (points, weights or None) with crossings about 10^-k apart (module docstring)."""
    d = F(1, 10 ** k)
    parabola = ([(-1, 1), (0, -1), (1, 1)], None)  # y = x^2, x = 2t - 1
    line = ([(-2, d * d), (2, d * d)], None)  # y = d^2: x = +-d
    big, shift = F(10) ** 150, (F(10) ** 150, 3)
    return {
        "parabola-segment": lambda: (parabola, line),
        "parabola-slanted-segment": lambda: (parabola, ([(-2, d * d - 2 * d), (2, d * d + 2 * d)], None)),
        "parabola-line-of-degree-2": lambda: (parabola, ([(-2, d * d), (0, d * d), (2, d * d)], None)),
        "parabola-parabola": lambda: (parabola, ([(-1, 2 * d * d - 1), (0, 2 * d * d + 1), (1, 2 * d * d - 1)], None)),
        # the line from the crossing x = -d on, as a curve of degree 2: a crossing at its end point s = 0
        "parabola-line-from-a-crossing": lambda: (parabola, ([(-d, d * d), ((2 - d) / 2, d * d), (2, d * d)], None)),
        "cubic-segment": lambda: (_cubic(d), ([(-2, 0), (2, 0)], None)),
        "cubic-cubic": lambda: (_cubic(d), _cubic(d, 2)),
        "rational-parabola-segment": lambda: (([(-1, 1), (0, -1), (1, 1)], [1, 3, 9]), (line[0], [1, F(1, 5)])),
        "huge-parabola-segment": lambda: (_affine(parabola, big, shift), _affine(line, big, shift)),
        "tiny-cubic-segment": lambda: (_affine(_cubic(d), 1 / big, (1, 0)),
                                       _affine(([(-2, 0), (2, 0)], None), 1 / big, (1, 0))),
    }[name]()


FAMILIES = ("parabola-segment", "parabola-slanted-segment", "parabola-line-of-degree-2", "parabola-parabola",
            "cubic-segment", "cubic-cubic", "rational-parabola-segment", "huge-parabola-segment",
            "tiny-cubic-segment")
SEGMENT_PATH = {"parabola-segment", "parabola-slanted-segment", "rational-parabola-segment",
                "huge-parabola-segment"}  # a segment against a curve of degree <= 2: the closed form
N_SOLUTIONS = {"cubic-segment": 3, "cubic-cubic": 3, "tiny-cubic-segment": 3}


def transformed(name: str, k: int, how: str):
    a, b = family(name, k)
    return {"as given": (a, b), "swapped": (b, a), "a reversed": (_reverse(a), b),
            "b reversed": (a, _reverse(b))}[how]


@functools.lru_cache(maxsize=None)
def truth(name: str, k: int, how: str):
    a, b = transformed(name, k, how)
    return a, b, solutions(a, b)


def _curves(a, b):
    return RationalBezier(*a), RationalBezier(*b)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("k", quick(SEPARATIONS, (20, 100)))
@pytest.mark.parametrize("name", FAMILIES)
def test_close_crossings(name, k, method):
    a, b, sols = truth(name, k, "as given")
    assert len(sols) == N_SOLUTIONS.get(name, 2)
    res = intersect(*_curves(a, b), method=method)
    check_result(res, sols, f"{name} 1e-{k} {method}", all_unique=True)
    if method == "subdivision" and name in SEGMENT_PATH:
        assert res.stats["path"] == "segment (exact closed form)"


HOWS = ("swapped", "a reversed", "b reversed")


def _family_and_how():
    """Every (family, transformation); by default each family once, the transformations taking turns."""
    return [pytest.param(name, how, marks=() if (i + j) % len(HOWS) == 0 else pytest.mark.slow)
            for i, name in enumerate(FAMILIES) for j, how in enumerate(HOWS)]


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("k", quick((40, 300), (40,)))
@pytest.mark.parametrize("name, how", _family_and_how())
def test_close_crossings_swapped_and_reversed(name, k, how, method):
    a, b, sols = truth(name, k, how)
    res = intersect(*_curves(a, b), method=method)
    check_result(res, sols, f"{name} 1e-{k} {how} {method}", all_unique=True)


@pytest.mark.parametrize("k", quick((30, 300), (30,)))
@pytest.mark.parametrize("name", FAMILIES)
def test_close_crossings_in_an_arrangement(name, k):
    a, b, sols = truth(name, k, "as given")
    check_arrangement(arrange(list(_curves(a, b))), sols, f"arrange {name} 1e-{k}", all_unique=True)


@pytest.mark.parametrize("how", ("as given", "swapped", "a reversed", "b reversed"))
@pytest.mark.parametrize("k", quick((20, 60, 150, 300), (20, 60)))
def test_close_crossing_at_an_end_point(k, how):
    """One of the two close crossings is an end point of one curve (an exact endpoint hit): the default
    method and arrange (the exact method and the segment closed form already told these apart)."""
    a, b, sols = truth("parabola-line-from-a-crossing", k, how)
    check_result(intersect(*_curves(a, b)), sols, f"end point 1e-{k} {how}", all_unique=True)
    check_arrangement(arrange(list(_curves(a, b))), sols, f"arrange end point 1e-{k} {how}", all_unique=True)


def test_oracle_keeps_close_points_apart():
    """The exact oracle (the other tests' truth) reports both crossings x = +-1e-100, with disjoint balls."""
    from certify.oracle import intersect as oracle

    a, b, sols = truth("parabola-segment", 100, "as given")
    o = oracle(*_curves(a, b))
    assert o.complete and len(o.points) == 2
    (t1, s1), (t2, s2) = (p.ball(400) for p in o.points)
    assert not (t1.overlaps(t2) and s1.overlaps(s2))


def test_printed_boxes_of_close_balls_stay_apart():
    """Two unique balls 2^-300 apart: the --json intervals get the digits that keep them apart."""
    with ctx.workprec(400):
        t1 = arb(0.5) + arb(0, 2.0 ** -320)
        t2 = arb(0.5) + arb(2) ** -300 + arb(0, 2.0 ** -320)
    xs = [Intersection(t=t, s=t, point=(t, t), status=UNIQUE) for t in (t1, t2)]
    d = IntersectionResult(intersections=xs).to_dict()
    (lo1, hi1), (lo2, hi2) = (tuple(map(F, x["t"])) for x in d["intersections"])
    (a1, b1), (a2, b2) = ball_ends(t1), ball_ends(t2)
    assert lo1 <= a1 and b1 <= hi1 and lo2 <= a2 and b2 <= hi2  # rounded outward
    assert hi1 < lo2  # and still apart


# ------------------------------------------------------------------------------------------------------
# property: random separations, scales, shifts, weights and orientations
# ------------------------------------------------------------------------------------------------------

def _moebius(curve, w):
    """The same curve with weights (1, w, w^2, ...) on top of its own: a rational reparametrisation."""
    pts, ws = curve
    ws = ws or [1] * len(pts)
    return pts, [F(x) * F(w) ** i for i, x in enumerate(ws)]


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(name=st.sampled_from(FAMILIES), k=st.integers(20, 300), e=st.integers(-150, 150),
       shift=st.tuples(st.fractions(-4, 4, max_denominator=7), st.fractions(-4, 4, max_denominator=7)),
       wa=st.sampled_from([1, 2, F(1, 3), 10]), wb=st.sampled_from([1, 5, F(1, 7)]),
       how=st.sampled_from(("as given", "swapped", "a reversed", "b reversed")), method=st.sampled_from(METHODS))
def test_close_crossings_property(name, k, e, shift, wa, wb, how, method):
    a, b = transformed(name, k, how)
    scale = F(10) ** e
    a, b = _moebius(_affine(a, scale, shift), wa), _moebius(_affine(b, scale, shift), wb)
    sols = solutions(a, b)
    assert len(sols) == N_SOLUTIONS.get(name, 2)
    res = intersect(*_curves(a, b), method=method)
    # every box sound against the exact solutions; all of them unique by the exact method (subdivision may
    # leave a sound cluster on some weighted shifts: test_known_cluster_on_weighted_close_crossings)
    check_result(res, sols, f"{name} 1e-{k} x 1e{e} {how} w=({wa}, {wb}) {method}", all_unique=method == "exact")


@pytest.mark.xfail(strict=True, reason="known gap: three crossings 1e-186 apart on a weighted, shifted cubic "
                                       "against a segment come back as one sound cluster from subdivision "
                                       "(exact: unique)")
def test_known_cluster_on_weighted_close_crossings():
    a, b = transformed("cubic-segment", 186, "as given")
    a, b = _moebius(_affine(a, F(1), (F(0), F(1))), 2), _moebius(_affine(b, F(1), (F(0), F(1))), 1)
    sols = solutions(a, b)
    res = intersect(*_curves(a, b), method="subdivision")
    check_result(res, sols, "cubic-segment 1e-186 shifted (0, 1), w = (2, 1), subdivision", all_unique=False)
    assert [x.status for x in res.intersections] == ["unique"] * len(sols)
