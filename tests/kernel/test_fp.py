"""certify.kernel.fp: the float64 error model, checked in exact rational arithmetic."""
import math
from fractions import Fraction
from pathlib import Path

from flint import fmpq
from hypothesis import given, strategies as st

from certify.kernel import fp

HEADER = Path(__file__).resolve().parents[2] / "certify" / "kernel" / "c" / "fp.h"


def test_gamma_is_the_smallest_float_above_gamma_k():
    u = Fraction(1, 2 ** 53)
    for k in (0, 1, 2, 3, 7, 50, 194, 10 ** 6):
        g = fp.gamma(k)
        exact = k * u / (1 - k * u)
        assert Fraction(g) >= exact
        assert k == 0 or Fraction(math.nextafter(g, 0)) < exact


rat = st.fractions(min_value=Fraction(-10 ** 300), max_value=Fraction(10 ** 300), max_denominator=10 ** 30)


@given(rat)
def test_outward_conversions(x):
    lo, hi = fp.float_down(x), fp.float_up(x)
    assert Fraction(lo) <= x <= Fraction(hi)
    assert math.nextafter(lo, math.inf) > x or Fraction(lo) == x
    assert math.nextafter(hi, -math.inf) < x or Fraction(hi) == x
    assert lo == fp.float_down(fmpq(x.numerator, x.denominator))


def test_outward_conversions_beyond_the_float_range():
    big = Fraction(10 ** 400)
    assert fp.float_up(big) == math.inf and fp.float_down(big) == fp.MAX_FLOAT
    assert fp.float_down(-big) == -math.inf and fp.float_up(-big) == -fp.MAX_FLOAT


@given(rat, st.integers(-2000, 2000))
def test_scaled_nearest_is_one_rounding(x, e):
    exact = x / Fraction(2) ** e
    if abs(exact) >= Fraction(fp.MAX_FLOAT):
        return
    y = fp.scaled_nearest(x, e)
    exact = x / Fraction(2) ** e
    if math.isfinite(y) and y != 0:
        assert abs(Fraction(y) - exact) <= abs(Fraction(y)) * Fraction(1, 2 ** 53) + Fraction(1, 2 ** 1075)


@given(st.fractions(max_denominator=10 ** 9).filter(lambda x: x != 0))
def test_exponent_bounds_the_magnitude(x):
    assert abs(x) < Fraction(2) ** fp.exponent(x)


finite = st.floats(-1e150, 1e150)
radius = st.floats(0, 1e100)


@given(finite, radius, finite, radius, st.floats(-1, 1), st.floats(-1, 1))
def test_ball_operations_enclose(am, ar, bm, br, sa, sb):
    x = Fraction(am) + Fraction(ar) * Fraction(sa)
    y = Fraction(bm) + Fraction(br) * Fraction(sb)
    for op, exact in ((fp.badd, x + y), (fp.bsub, x - y), (fp.bmul, x * y)):
        m, r = op((am, ar), (bm, br))
        if math.isfinite(m) and math.isfinite(r):
            assert abs(exact - Fraction(m)) <= Fraction(r)


def test_the_c_header_is_generated_from_the_model():
    assert HEADER.read_text() == fp.c_header()


def test_max_levels_keep_the_compounding_below_safe():
    g = Fraction(fp.GAMMA2)
    assert g >= Fraction(2, 2 ** 53) / (1 - Fraction(2, 2 ** 53))  # gamma_2, rounded up
    L = fp.MAX_LEVELS
    assert L * g < 1 and 1 / (1 - L * g) <= Fraction(fp.SAFE) * (1 - Fraction(1, 2 ** 53)) ** 3
    assert (1 + g) ** L <= Fraction(fp.SAFE)
