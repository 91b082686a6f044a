"""numpy conventions of RationalBezier: bezier's layout refused or read on request, vectorised evaluation."""
from __future__ import annotations

import random
from fractions import Fraction

import numpy as np
import pytest

from certify.curve import RationalBezier
from certify.errors import CurveTypeError, InvalidCurveError
from certify.kernel.numbers import to_fmpq

QUAD_NODES = [[0.0, 0.5, 1.0], [0.0, 1.0, 0.0]]  # bezier's layout: one row per axis


def test_fortran_nodes_refused_with_a_pointer_to_from_bezier():
    with pytest.raises(InvalidCurveError, match="from_bezier"):
        RationalBezier(np.asfortranarray(QUAD_NODES))


@pytest.mark.parametrize("shape", [(2, 4), (3, 5), (2, 9)])
def test_rows_of_axes_refused_in_any_order(shape):
    x = np.arange(shape[0] * shape[1], dtype=float).reshape(shape)
    for arr in (x, np.asfortranarray(x)):
        with pytest.raises(InvalidCurveError, match="from_bezier"):
            RationalBezier(arr)


@pytest.mark.parametrize("shape", [(2, 2), (3, 2), (3, 3), (2, 3)])
def test_ambiguous_fortran_arrays_refused_c_arrays_are_points(shape):
    x = np.arange(shape[0] * shape[1], dtype=float).reshape(shape) / 7
    with pytest.raises(InvalidCurveError, match="ambiguous"):
        RationalBezier(np.asfortranarray(x))
    c = RationalBezier(x)  # C order: one row per point, as documented
    assert c.points == tuple(tuple(to_fmpq(v) for v in row) for row in x.tolist())
    assert RationalBezier(np.asfortranarray(x), layout="points") == c


def test_layout_nodes_reads_one_row_per_axis():
    nodes = np.asfortranarray(QUAD_NODES)
    c = RationalBezier(nodes, layout="nodes")
    assert c.points == tuple(tuple(to_fmpq(v) for v in p) for p in ((0, 0), (Fraction(1, 2), 1), (1, 0)))
    assert RationalBezier.from_bezier(nodes) == c
    assert RationalBezier(QUAD_NODES, layout="nodes") == c  # lists too
    assert RationalBezier(nodes, [1, 2, 1], layout="nodes").weights == tuple(map(to_fmpq, (1, 2, 1)))
    with pytest.raises(InvalidCurveError, match="layout"):
        RationalBezier(nodes, layout="columns")


def test_from_bezier_package_curve_matches_layout():
    bezier = pytest.importorskip("bezier")
    from certify.io import from_bezier

    nodes = np.asfortranarray([[0.0, 0.25, 1.0, 2.0], [0.0, 2.0, -1.0, 0.5]])
    assert from_bezier(bezier.Curve(nodes, degree=3)) == RationalBezier.from_bezier(nodes)


def test_list_of_axis_rows_hint():
    with pytest.raises(InvalidCurveError, match="dimension 4.*from_bezier"):
        RationalBezier([[0, 1, 2, 3], [0, 1, 0, 1]])


def test_messages_still_name_the_coordinate_and_weight():
    with pytest.raises(InvalidCurveError, match="coordinate 1 of control point 2"):
        RationalBezier([[0, 0], [1, 1], [2, float("nan")]])
    with pytest.raises(CurveTypeError, match="coordinate 0 of control point 1"):
        RationalBezier([[0, 0], [None, 1]])
    with pytest.raises(InvalidCurveError, match="weight 2 must be > 0"):
        RationalBezier([[0, 0], [1, 1], [2, 0]], [1, 1, 0])
    with pytest.raises(InvalidCurveError, match="weight 1"):
        RationalBezier([[0, 0], [1, 1]], [1, float("inf")])
    with pytest.raises(CurveTypeError, match="control point 1 must be a list"):
        RationalBezier([[0, 0], 5])


def test_vectorised_evaluate_approximates_the_exact_points():
    rng = random.Random(3)
    for _ in range(20):
        n = rng.randint(1, 7)
        pts = [[rng.uniform(-5, 5), rng.uniform(-5, 5)] for _ in range(n + 1)]
        ws = [rng.uniform(0.1, 10) for _ in range(n + 1)]
        c = RationalBezier(pts, ws)
        ts = np.linspace(0, 1, 9)
        got = c.evaluate(ts)
        assert got.shape == (9, 2) and got.dtype == np.float64
        for t, row in zip(ts, got):
            exact = c.evaluate(Fraction(float(t)))  # the exact path, independent of the float one
            assert np.allclose(row, [float(v) for v in exact], rtol=1e-12, atol=1e-12)
    assert c.evaluate([0.0, 1.0]).shape == (2, 2)
    assert c.evaluate(np.zeros((2, 3))).shape == (2, 3, 2)
    assert isinstance(c.evaluate(np.float64(0.5))[0], type(c.points[0][0]))  # a numpy scalar stays exact


def test_vectorised_evaluate_extreme_weights_and_coordinates():
    c = RationalBezier([[0, 0], [1e308, -1e308], [1, 0]], [1, 1e-300, 1])
    got = c.evaluate(np.array([0.0, 0.5, 1.0]))
    assert np.all(np.isfinite(got))
    assert np.allclose(got[[0, 2]], [[0, 0], [1, 0]])
    mid = c.evaluate(Fraction(1, 2))
    assert np.allclose(got[1], [float(v) for v in mid], rtol=1e-12)
    big = RationalBezier([[0, 0], [1, 1], [2, 0]], [1, 1e300, 1])
    assert np.allclose(big.evaluate([0.5])[0], [float(v) for v in big.evaluate(Fraction(1, 2))], rtol=1e-12)
    with pytest.raises(CurveTypeError):
        c.evaluate(["a", "b"])
