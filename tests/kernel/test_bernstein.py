"""certify.kernel.bernstein against independent computations (SymPy polynomials, exact rationals)."""
from fractions import Fraction
from math import comb

import numpy as np
import sympy
from flint import arb, fmpq, fmpq_poly
from hypothesis import given, settings, strategies as st

from certify.kernel import bernstein as B
from certify.kernel.balls import endpoints

T = sympy.Symbol("t")
rationals = st.fractions(min_value=-50, max_value=50, max_denominator=64)
coeff_lists = st.lists(rationals, min_size=1, max_size=9)
params = st.fractions(min_value=0, max_value=1, max_denominator=128)


def poly_of(c) -> sympy.Expr:
    n = len(c) - 1
    return sympy.expand(sum(sympy.Rational(x) * comb(n, i) * T ** i * (1 - T) ** (n - i) for i, x in enumerate(c)))


def q(x) -> fmpq:
    return fmpq(x.numerator, x.denominator)


@given(coeff_lists, params)
def test_evaluate_is_the_polynomial(c, t):
    assert B.evaluate([q(x) for x in c], q(t)) == q(Fraction(str(poly_of(c).subs(T, sympy.Rational(t)))))


@given(coeff_lists, params.filter(lambda t: 0 < t < 1))
def test_split_gives_the_restrictions(c, t):
    left, right = B.split([q(x) for x in c], q(t))
    p, tq = poly_of(c), sympy.Rational(t)
    assert sympy.expand(poly_of([Fraction(str(x)) for x in left]) - p.subs(T, tq * T)) == 0
    assert sympy.expand(poly_of([Fraction(str(x)) for x in right]) - p.subs(T, tq + (1 - tq) * T)) == 0


@given(coeff_lists, params, params)
def test_restrict(c, a, b):
    if a >= b:
        a, b = b, a
    if a == b:
        return
    got = B.restrict([q(x) for x in c], q(a), q(b))
    p = poly_of(c).subs(T, sympy.Rational(a) + (sympy.Rational(b) - sympy.Rational(a)) * T)
    assert sympy.expand(poly_of([Fraction(str(x)) for x in got]) - p) == 0


@given(coeff_lists, st.integers(0, 3))
def test_elevate_keeps_the_polynomial(c, r):
    got = B.elevate([q(x) for x in c], r)
    assert len(got) == len(c) + r
    assert sympy.expand(poly_of([Fraction(str(x)) for x in got]) - poly_of(c)) == 0


@given(coeff_lists)
def test_power_basis_round_trip(c):
    a = B.to_power([q(x) for x in c])
    expected = sympy.Poly(poly_of(c), T).all_coeffs()[::-1] if len(c) > 1 or c[0] != 0 else [0]
    expected += [0] * (len(c) - len(expected))
    assert [Fraction(str(x)) for x in a] == [Fraction(str(x)) for x in expected]
    assert B.from_power(a) == [q(x) for x in c]
    assert B.to_fmpq_poly([q(x) for x in c]) == fmpq_poly([q(Fraction(str(x))) for x in expected])


@given(st.lists(rationals, min_size=2, max_size=9))
def test_hodograph_and_second_differences(c):
    p = poly_of(c)
    d1 = poly_of([Fraction(str(x)) for x in B.hodograph([q(x) for x in c])])
    assert sympy.expand(d1 - sympy.diff(p, T)) == 0
    if len(c) >= 3:
        d2 = poly_of([Fraction(str(x)) for x in B.second_differences([q(x) for x in c])])
        assert sympy.expand(d2 - sympy.diff(p, T, 2)) == 0


@given(coeff_lists, params, st.integers(24, 80))
def test_balls_contain_the_exact_values(c, t, prec):
    from flint import ctx

    exact_l, exact_r = B.split([q(x) for x in c], q(t))
    with ctx.workprec(prec):
        balls_l, balls_r = B.split([arb(q(x)) / 3 for x in c], arb(q(t)))
    for e, b in zip(exact_l + exact_r, balls_l + balls_r):
        lo, hi = endpoints(b)
        assert lo <= e / 3 <= hi


def test_the_loop_and_the_unrolled_code_agree_beyond_the_unroll_limit():
    c = [fmpq(i * i - 7, i + 1) for i in range(40)]
    t = fmpq(3, 7)
    left, right = B.split(c, t)
    assert B.evaluate(c, t) == left[-1] == right[0]
    assert B.to_fmpq_poly(c)(t) == left[-1]
    assert B.split(c[:20], t) == B._loop_split(c[:20], t)


@settings(max_examples=50)
@given(st.lists(st.lists(st.floats(-1e3, 1e3), min_size=5, max_size=5), min_size=1, max_size=6),
       st.lists(st.floats(0, 1), min_size=6, max_size=6))
def test_split_batch_is_split_row_by_row(rows, ts):
    C = np.array(rows)
    sig = np.array(ts[:len(rows)])
    L, R = B.split_batch(C, sig)
    for i, row in enumerate(rows):
        left, right = B.split(row, ts[i])
        assert np.allclose(L[i], left, rtol=1e-12, atol=1e-9) and np.allclose(R[i], right, rtol=1e-12, atol=1e-9)


@given(coeff_lists, st.floats(0, 1))
def test_horner_estimates_the_value(c, t):
    val, der = B.horner_tables([float(x) for x in c])
    exact = Fraction(str(poly_of(c).subs(T, sympy.Rational(Fraction(t)))))
    scale = sum(abs(x) for x in c) + 1
    assert abs(Fraction(B.horner(val, t)) - exact) <= Fraction(1, 10 ** 9) * scale
    if len(c) > 1:
        d = Fraction(str(sympy.diff(poly_of(c), T).subs(T, sympy.Rational(Fraction(t)))))
        assert abs(Fraction(B.horner(der, t)) - d) <= Fraction(1, 10 ** 8) * scale * len(c)


def test_basis_matrix_is_the_basis():
    n, ts = 4, [0.0, 0.25, 0.5, 1.0]
    M = B.basis_matrix(n, ts)
    polys = B.basis(n)
    for j, t in enumerate(ts):
        for i in range(n + 1):
            assert M[j, i] == float(polys[i](fmpq(Fraction(t).numerator, Fraction(t).denominator)))


@given(coeff_lists)
def test_halves_is_the_split_at_one_half(c):
    exact = [q(x) for x in c]
    assert B.halves(exact) == B.split(exact, fmpq(1, 2))
    assert B.halves(list(c)) == B.split(list(c), Fraction(1, 2))


@given(coeff_lists, st.integers(24, 80))
def test_halves_of_balls_contain_the_exact_values(c, prec):
    from flint import ctx

    exact_l, exact_r = B.split([q(x) for x in c], fmpq(1, 2))
    with ctx.workprec(prec):
        balls_l, balls_r = B.halves([arb(q(x)) / 3 for x in c])
    for e, b in zip(exact_l + exact_r, balls_l + balls_r):
        lo, hi = endpoints(b)
        assert lo <= e / 3 <= hi


@given(coeff_lists, params)
def test_evaluate_power_is_the_polynomial(c, t):
    a = [q(x) for x in c]
    assert B.evaluate_power(a, q(t)) == fmpq_poly(a)(q(t))
    assert B.evaluate_power(B.to_power(a), q(t)) == B.evaluate(a, q(t))


def test_evaluate_power_in_floats_is_horner_left_to_right():
    a, t = [0.1, -2.5, 3.25, 1e-3], 0.37
    assert B.evaluate_power(a, t) == ((a[3] * t + a[2]) * t + a[1]) * t + a[0]
