"""Property test: on random rational curves (degrees 1-6, 2-D and 3-D, weights 1/20 ... 20) every method
returns a polyline that the independent check accepts (exact vertices, every piece within eps, the error
ball reaching the sampled and the refined maximum)."""
from __future__ import annotations

from fractions import Fraction

import mpmath
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from certify import RationalBezier, flatten

from flatten_reference import check_flattening

coord = st.integers(-40, 40).map(lambda k: Fraction(k, 8))
weight = st.integers(-6, 6).map(lambda k: Fraction(3, 2) ** k)


@st.composite
def curves(draw):
    n = draw(st.integers(1, 6))
    dim = draw(st.sampled_from([2, 2, 3]))
    pts = [[draw(coord) for _ in range(dim)] for _ in range(n + 1)]
    polynomial = draw(st.booleans())
    ws = None if polynomial else [draw(weight) for _ in range(n + 1)]
    return RationalBezier(pts, ws)


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(curve=curves(), method=st.sampled_from(["greedy", "adaptive", "uniform"]),
       criterion=st.sampled_from(["best", "true", "general_n", "lane_riesenfeld"]))
def test_random_curves_are_certified(curve, method, criterion):
    size = max(max(abs(Fraction(int(c.p), int(c.q))) for c in p) for p in curve.points) or Fraction(1)
    eps = size / 12 if method != "uniform" else size / 4
    f = flatten(curve, eps, method=method, criterion=criterion)
    rep = check_flattening(curve, f, samples=8)
    assert rep.vertices_exact and not rep.violations
    lo, hi = (mpmath.mpf(int(x.p)) / int(x.q) for x in f.error_bounds)
    assert hi <= mpmath.mpf(eps.numerator) / eps.denominator
    assert rep.sampled_max2 <= Fraction(int(f.error_bounds[1].p), int(f.error_bounds[1].q)) ** 2
    assert lo <= rep.true_max * (1 + mpmath.mpf(10) ** -15) + mpmath.mpf(10) ** -40
