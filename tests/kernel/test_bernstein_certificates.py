"""The Bernstein basis term by term, its float form, and the box-by-box certificates of certify.kernel.bernstein,
against exact rational computations (SymPy polynomials, fmpq)."""
from __future__ import annotations

import random
from fractions import Fraction
from math import comb

import pytest
import sympy
from flint import arb, ctx, fmpq
from hypothesis import given, strategies as st

from certify.kernel import bernstein as B
from certify.kernel.balls import pow_ball

T = sympy.Symbol("t")
params = st.fractions(min_value=0, max_value=1, max_denominator=128)


def q(x) -> fmpq:
    return fmpq(x.numerator, x.denominator)


@given(st.integers(0, 12), params)
def test_basis_terms_exact(n, t):
    got = B.basis_terms(n, q(t))
    assert got == [q(Fraction(comb(n, i)) * t ** i * (1 - t) ** (n - i)) for i in range(n + 1)]
    assert sum(got, fmpq(0)) == 1


@given(st.integers(0, 9), params, st.fractions(min_value=0, max_value=Fraction(1, 8), max_denominator=64))
def test_basis_terms_on_balls_contain_the_values(n, t, r):
    ball = arb(q(t), q(r))  # may reach below 0 or above 1: the powers of pow_ball hold every point's
    terms = B.basis_terms(n, ball, power=pow_ball)
    with ctx.workprec(600):
        for x in (t - r, t, t + r):
            for i, b in enumerate(terms):
                assert b.contains(arb(q(Fraction(comb(n, i)) * x ** i * (1 - x) ** (n - i))))


@given(st.integers(0, 20), st.floats(0, 1))
def test_float_basis_is_the_basis(n, t):
    got = B.float_basis(n, t)
    exact = [Fraction(comb(n, i)) * Fraction(t) ** i * (1 - Fraction(t)) ** (n - i) for i in range(n + 1)]
    for g, e in zip(got, exact):  # 2n + 2 roundings at most, each relative 2^-53 (1 - t rounds once)
        assert abs(Fraction(g) - e) <= (e + Fraction(1, 2 ** 1000)) * (4 * n + 8) * Fraction(1, 2 ** 53)


def _poly(c) -> sympy.Expr:
    n = len(c) - 1
    return sum(sympy.Rational(x.numerator, x.denominator) * comb(n, i) * T ** i * (1 - T) ** (n - i)
               for i, x in enumerate(c))


def _max_on_unit_interval(p: sympy.Expr) -> sympy.Expr:
    candidates = [p.subs(T, 0), p.subs(T, 1)]
    for r in sympy.real_roots(sympy.Poly(sympy.diff(p, T), T)) if sympy.diff(p, T) != 0 else []:
        if 0 <= r <= 1:
            candidates.append(p.subs(T, r))
    return max(candidates, key=lambda v: sympy.N(v, 50))


@pytest.mark.parametrize("count", [20, pytest.param(150, marks=pytest.mark.slow)])
def test_nonpositive_against_the_exact_maximum(count):
    rng = random.Random(5)
    half = arb(fmpq(1, 2))
    decided = 0
    for _ in range(count):
        n = rng.randint(1, 6)
        c = [Fraction(rng.randint(-40, 10), rng.randint(1, 9)) for _ in range(n + 1)]
        top = _max_on_unit_interval(sympy.expand(_poly(c)))
        ok, boxes = B.nonpositive([arb(q(x)) for x in c], half, 64)
        assert boxes >= 1
        if ok is True:
            assert top <= 0, (c, top)
        elif ok is False:
            assert top > 0, (c, top)
        decided += ok is not None
        if ok is None:
            assert boxes >= 64
    assert decided > 0.8 * count


def test_nonpositive_splits_first_at_the_hint():
    # -(t - 1/3)^2 <= 0 touches 0 at 1/3: no finite subdivision at 1/2 proves it, the split at 1/3 does
    p = sympy.expand(-(T - sympy.Rational(1, 3)) ** 2)
    poly = sympy.Poly(p, T)
    a = [fmpq(int(sympy.fraction(x)[0]), int(sympy.fraction(x)[1])) for x in reversed(poly.all_coeffs())]
    c = B.from_power(a)  # exact coefficients, split at exact parameters
    assert B.nonpositive(c, fmpq(1, 2), 30)[0] is None
    assert B.nonpositive(c, fmpq(1, 2), 30, first=(fmpq(1, 3),)) == (True, 2)


def test_prove_on_boxes_counts_and_stops():
    calls = []

    def decide(box):
        calls.append(tuple(box))
        return True if max(box) - min(box) <= fmpq(1, 4) else None

    ok, boxes = B.prove_on_boxes([fmpq(0), fmpq(1)], decide, B.split, fmpq(1, 2), 100)
    assert ok is True and boxes == len(calls) == 7  # [0, 1] -> halves -> quarters (4 leaves, 3 inner boxes)
    ok, boxes = B.prove_on_boxes([fmpq(0), fmpq(1)], decide, B.split, fmpq(1, 2), 2)
    assert ok is None and boxes == 2
    ok, boxes = B.prove_on_boxes([[fmpq(0), fmpq(1)]], lambda lists: False, B.split_lists, fmpq(1, 2), 10)
    assert (ok, boxes) == (False, 1)
