"""Property tests of the SymPy -> python-flint evaluator used by the ledger engine: every enclosure computed
on a box contains the exact value at every rational point of the box (soundness of bnb and the checkers)."""
from __future__ import annotations

import sympy
from flint import arb, fmpq
from hypothesis import given, settings, strategies as st

from certify.ledger.language.arbeval import compile_expr, compile_formula, interval, precision
from certify.ledger.language.parsing import real_symbol

X, Y = real_symbol("x"), real_symbol("y")

leaves = st.one_of(
    st.just(X), st.just(Y),
    st.fractions(min_value=-3, max_value=3, max_denominator=7).map(lambda f: sympy.Rational(f.numerator,
                                                                                            f.denominator)),
)


def _safe(fn):
    """SymPy may refuse to build a node (e.g. Max of a non-real number): fall back to the first argument."""
    def build(args):
        try:
            return fn(*args)
        except (ValueError, TypeError):
            return args[0]
    return build


def extend(children):
    return st.one_of(
        st.tuples(children, children).map(lambda ab: ab[0] + ab[1]),
        st.tuples(children, children).map(lambda ab: ab[0] - ab[1]),
        st.tuples(children, children).map(lambda ab: ab[0] * ab[1]),
        st.tuples(children, children).map(_safe(lambda a, b: a / b if b != 0 else a)),
        st.tuples(children, st.integers(2, 4)).map(_safe(lambda a, k: a ** k)),
        children.map(lambda a: sympy.sqrt(a * a + 1)),
        children.map(lambda a: sympy.sqrt(a)),
        children.map(sympy.Abs),
        st.tuples(children, children).map(_safe(sympy.Max)),
        st.tuples(children, children).map(_safe(sympy.Min)),
    )


exprs = st.recursive(leaves, extend, max_leaves=8)
rat = st.fractions(min_value=-2, max_value=2, max_denominator=16)


def exact_in(enc, exact) -> bool:
    """Is the exact SymPy number inside the enclosure?"""
    if isinstance(enc, fmpq):
        return exact.is_Rational and fmpq(int(exact.p), int(exact.q)) == enc
    if enc.is_nan():
        return True  # NaN claims nothing
    with precision(300):
        if exact.is_Rational:
            return enc.contains(arb(fmpq(int(exact.p), int(exact.q))))
        approx = sympy.N(exact, 80)
        return enc.overlaps(arb(str(approx), "1e-70"))


@settings(max_examples=int(__import__("os").environ.get("LEDGER_HYPOTHESIS_EXAMPLES", "150")), deadline=None)
@given(exprs, rat, rat, rat, rat, st.floats(0, 1), st.floats(0, 1))
def test_enclosure_contains_exact_values(expr, a, b, c, d, sx, sy):
    if not isinstance(expr, sympy.Expr) or expr.has(sympy.zoo, sympy.nan, sympy.I):
        return
    xlo, xhi = sorted((fmpq(a.numerator, a.denominator), fmpq(b.numerator, b.denominator)))
    ylo, yhi = sorted((fmpq(c.numerator, c.denominator), fmpq(d.numerator, d.denominator)))
    px = sympy.Rational(str(xlo)) + (sympy.Rational(str(xhi)) - sympy.Rational(str(xlo))) * sympy.Rational(
        round(sx * 16), 16)
    py = sympy.Rational(str(ylo)) + (sympy.Rational(str(yhi)) - sympy.Rational(str(ylo))) * sympy.Rational(
        round(sy * 16), 16)
    try:
        exact = expr.xreplace({X: px, Y: py})
    except (ValueError, TypeError):  # e.g. Max of a non-real number: nothing to compare
        return
    if exact.has(sympy.zoo, sympy.nan, sympy.I, sympy.oo, -sympy.oo) or not exact.is_real:
        return
    fn = compile_expr(expr)
    with precision(64):
        box_val = fn({"x": interval(xlo, xhi), "y": interval(ylo, yhi)})
        point_val = fn({"x": fmpq(int(px.p), int(px.q)), "y": fmpq(int(py.p), int(py.q))})
    assert exact_in(box_val, exact), (expr, px, py, box_val)
    assert exact_in(point_val, exact), (expr, px, py, point_val)


@settings(max_examples=100, deadline=None)
@given(exprs, rat, rat)
def test_three_valued_relations_never_lie(expr, a, b):
    if not isinstance(expr, sympy.Expr):
        return
    point = {X: sympy.Rational(a.numerator, a.denominator), Y: sympy.Rational(b.numerator, b.denominator)}
    try:
        exact = expr.xreplace(point)
    except (ValueError, TypeError):
        return
    if exact.has(sympy.zoo, sympy.nan, sympy.I) or not exact.is_real:
        return
    env = {"x": fmpq(a.numerator, a.denominator), "y": fmpq(b.numerator, b.denominator)}
    for rel in (sympy.GreaterThan(expr, 0), sympy.StrictLessThan(expr, 1)):
        truth = rel.xreplace(point)
        if truth not in (sympy.true, sympy.false):
            truth = sympy.true if bool(type(rel)(sympy.N(exact, 80), rel.rhs)) else sympy.false
        v = compile_formula(rel)(env)
        assert v is None or v == bool(truth), (rel, point, v)


def test_rationals_stay_exact():
    fn = compile_expr(sympy.Rational(1, 3) * X + sympy.sqrt(sympy.Rational(9, 4)))
    v = fn({"x": fmpq(3)})
    assert isinstance(v, fmpq) and v == fmpq(5, 2)


def test_wide_products_and_powers_are_tight():
    fn = compile_expr((3 * X - 3 * Y + 1) ** 3 * (3 * X + 1) ** 3)
    with precision(64):
        v = fn({"x": interval(fmpq(1), fmpq(2)), "y": interval(fmpq(3, 16), fmpq(1, 4))})
    assert v > 0  # mid-rad ball arithmetic alone would straddle 0 here
