"""Rational Bezier curves with exact rational data.

A curve of degree n is P(t) = sum_i B_i^n(t) w_i P_i / sum_i B_i^n(t) w_i (eq (4) of the paper), with
control points P_i in R^2 or R^3 and weights w_i > 0, all stored exactly as python-flint ``fmpq``.
"""
from __future__ import annotations

import math
from collections.abc import Sequence

from flint import arb, fmpq, fmpq_poly

from .errors import CurveTypeError, InvalidCurveError
from .kernel import bernstein
from .kernel.balls import ball_min
from .kernel.bernstein import lists_to_rows, rows_to_lists
from .kernel.numbers import exact_root, short_repr, to_fmpq

Point = tuple  # a tuple of fmpq (exact) or arb (enclosure)
_ONE = fmpq(1)


class RationalBezier:
    """A rational Bezier curve with exact rational control points and positive weights.

    ``points``: n+1 points, each 2 or 3 numbers — a list/tuple of lists/tuples, or a numpy array of shape
    (n+1, dim); with ``layout="nodes"``, one row per axis instead (shape (dim, n+1), the ``bezier`` package's
    layout; :meth:`from_bezier`). A numpy array without ``layout`` that may be in bezier's layout is refused
    rather than guessed: 2 or 3 rows of more than 3 numbers, or a Fortran-ordered array with 2 or 3 rows
    (bezier's nodes are Fortran-ordered); a C-ordered array of shape (2, 2), (2, 3), (3, 2) or (3, 3) is read as
    points, as it always was (``layout="points"`` says so explicitly). ``weights``: n+1 positive numbers (a list, tuple or numpy array of shape (n+1,); default all 1,
    a polynomial curve). Numbers are anything :func:`certify.kernel.numbers.to_fmpq` takes: ints, floats and numpy
    floats at their exact binary value, Fractions, exact decimal strings ... Nothing is rounded.

    Raises :class:`~certify.errors.InvalidCurveError` on bad data (NaN, infinities, weights <= 0, ragged
    points) and :class:`~certify.errors.CurveTypeError` (also a TypeError) on wrong types.
    """

    __slots__ = ("points", "weights")

    def __init__(self, points, weights=None, *, layout: str | None = None):
        if layout not in LAYOUTS:
            raise InvalidCurveError(f"layout must be one of {', '.join(map(repr, LAYOUTS))}, got {short_repr(layout)}")
        rows = _rows(points, "points", 2, _POINTS_MESSAGE)
        if _is_array(points):
            if layout == "nodes":
                rows = [list(r) for r in zip(*rows)]
            elif layout is None:
                _check_layout(points)
        elif layout == "nodes":
            rows = [list(r) for r in zip(*(_rows(p, f"row {i} of the nodes", 1, _POINTS_MESSAGE)
                                           for i, p in enumerate(rows)))]
        if len(rows) < 2:
            raise InvalidCurveError(f"a curve needs at least 2 control points, got {len(rows)}")
        pts = []
        dim = None
        for i, p in enumerate(rows):
            if type(p) is not list and type(p) is not tuple:
                p = _rows(p, f"control point {i}", 1, None)
            if dim is None:
                dim = len(p)
            elif len(p) != dim:
                raise InvalidCurveError(f"control points have mixed dimensions {sorted({dim, len(p)})}")
            try:
                pts.append(tuple(map(to_fmpq, p)))
            except (InvalidCurveError, CurveTypeError):  # name the coordinate (only now: no message built before)
                for j, c in enumerate(p):
                    to_fmpq(c, f"coordinate {j} of control point {i}")
                raise
        if dim not in (2, 3):
            raise InvalidCurveError(f"control points must be 2-D or 3-D, got dimension {dim}" + _layout_hint(rows))
        if weights is None:
            one = fmpq(1)
            ws = (one,) * len(pts)
        else:
            weights = _rows(weights, "weights", 1, "weights must be a list (or 1-D numpy array) of positive numbers")
            if len(weights) != len(pts):
                raise InvalidCurveError(f"{len(weights)} weights given for {len(pts)} control points")
            try:
                ws = tuple(map(to_fmpq, weights))
            except (InvalidCurveError, CurveTypeError):
                for i, w in enumerate(weights):
                    to_fmpq(w, f"weight {i}")
                raise
            if min(ws) <= 0:
                i = next(i for i, w in enumerate(ws) if w <= 0)
                raise InvalidCurveError(f"weight {i} must be > 0, got {ws[i]}")
        self.points: tuple[Point, ...] = tuple(pts)
        self.weights: tuple[fmpq, ...] = ws

    @classmethod
    def _exact(cls, points: tuple, weights: tuple | None = None) -> "RationalBezier":
        """The curve of data a reader has already made exact and checked (no validation): ``points`` a tuple
        of at least two tuples of ``fmpq`` of one dimension (2 or 3), ``weights`` a tuple of positive ``fmpq``
        (default all 1). The same object as ``RationalBezier(points, weights)``."""
        c = object.__new__(cls)
        c.points = points
        c.weights = weights if weights is not None else (_ONE,) * len(points)
        return c

    @classmethod
    def from_bezier(cls, nodes, weights=None) -> "RationalBezier":
        """A curve from control points in the ``bezier`` package's layout: an array (or list of rows) of shape
        (dim, n+1), one row per axis — a ``bezier.Curve``'s ``nodes`` (a ``bezier.Curve`` itself is taken
        too, see :func:`certify.io.from_bezier`). The same as ``RationalBezier(nodes, weights, layout="nodes")``."""
        nodes = getattr(nodes, "nodes", nodes)
        return cls(nodes, weights, layout="nodes")

    # -- basic data ---------------------------------------------------------------------------------
    @property
    def degree(self) -> int:
        return len(self.points) - 1

    @property
    def dimension(self) -> int:
        return len(self.points[0])

    @property
    def is_polynomial(self) -> bool:
        """True when all weights are equal (the curve is a polynomial Bezier curve, eq (1))."""
        return all(w == self.weights[0] for w in self.weights)

    def __repr__(self) -> str:
        pts = ", ".join("(" + ", ".join(str(c) for c in p) + ")" for p in self.points)
        return f"RationalBezier([{pts}], weights=[{', '.join(str(w) for w in self.weights)}])"

    def __eq__(self, other) -> bool:
        return isinstance(other, RationalBezier) and self.points == other.points and self.weights == other.weights

    def __hash__(self) -> int:
        return hash((self.points, self.weights))

    def _homogeneous(self) -> list[tuple]:
        return [tuple(w * c for c in p) + (w,) for p, w in zip(self.points, self.weights)]

    # -- evaluation ---------------------------------------------------------------------------------
    def evaluate(self, t):
        """The exact point P(t) (a tuple of ``fmpq``) at a rational ``t`` (homogeneous de Casteljau).

        Given an array of parameters (a numpy array with at least one axis, a list or a tuple), a float64
        numpy array of shape ``t.shape + (dim,)`` instead: float *approximations* of the points (Bernstein
        basis in float64, weights scaled by the largest; not certified — use :meth:`evaluate` on each
        rational t, or :meth:`evaluate_arb`, for exact values or enclosures)."""
        if isinstance(t, (list, tuple)) or (_is_array(t) and t.ndim >= 1):
            return self._evaluate_floats(t)
        t = to_fmpq(t, "t")
        row = [bernstein.evaluate(c, t) for c in rows_to_lists(self._homogeneous())]
        return tuple(c / row[-1] for c in row[:-1])

    def _evaluate_floats(self, t):
        import numpy as np

        try:
            ts = np.asarray(t, dtype=float)
        except (TypeError, ValueError) as exc:
            raise CurveTypeError(f"t must be a number or an array of numbers, got {short_repr(t)}") from exc
        top = max(self.weights)
        w = np.array([_float(x / top) for x in self.weights])
        P = np.array([[_float(c) for c in p] for p in self.points])
        B = bernstein.basis_matrix(self.degree, ts.reshape(-1))
        with np.errstate(all="ignore"):
            out = (B @ (w[:, None] * P)) / (B @ w)[:, None]
        return out.reshape(ts.shape + (self.dimension,))

    def evaluate_arb(self, t: arb) -> tuple[arb, ...]:
        """An enclosure of {P(t) : t in the ball ``t``} (meaningful for t within [0, 1])."""
        t = arb(t)
        row = [bernstein.evaluate([arb(x) for x in c], t) for c in rows_to_lists(self._homogeneous())]
        return tuple(c / row[-1] for c in row[:-1])

    def subdivide(self, t=fmpq(1, 2)) -> tuple["RationalBezier", "RationalBezier"]:
        """Exact split at rational ``t`` in (0, 1): curves on [0, t] and [t, 1], each reparametrised to [0, 1]."""
        t = to_fmpq(t, "t")
        if not 0 < t < 1:
            raise InvalidCurveError(f"subdivision parameter must lie in (0, 1), got {t}")
        left, right = bernstein.split_lists(rows_to_lists(self._homogeneous()), t)
        return _from_homogeneous(lists_to_rows(left)), _from_homogeneous(lists_to_rows(right))

    def restrict(self, a, b) -> "RationalBezier":
        """The exact curve on [a, b] (rational 0 <= a < b <= 1), reparametrised to [0, 1]: its control points
        and weights are those of the de Casteljau splits at b and then at a / b."""
        a, b = to_fmpq(a, "a"), to_fmpq(b, "b")
        if not 0 <= a < b <= 1:
            raise InvalidCurveError(f"restriction needs 0 <= a < b <= 1, got a = {a}, b = {b}")
        return _from_homogeneous(lists_to_rows(bernstein.restrict_lists(rows_to_lists(self._homogeneous()), a, b)))

    def polynomials(self) -> tuple[list[fmpq_poly], fmpq_poly]:
        """Exact monomial-basis polynomials (X_1(t), ..., X_d(t)), w(t) with P(t) = X(t) / w(t)."""
        n = self.degree
        basis = bernstein.basis(n)
        hom = self._homogeneous()
        coords = [sum((basis[i] * hom[i][k] for i in range(n + 1)), fmpq_poly([])) for k in range(self.dimension)]
        weight = sum((basis[i] * hom[i][-1] for i in range(n + 1)), fmpq_poly([]))
        return coords, weight

    # -- the quantities of the paper ----------------------------------------------------------------
    def chord(self) -> tuple[fmpq, ...]:
        """Pn - P0; raises InvalidCurveError when P0 == Pn (the chord has no direction)."""
        v = tuple(b - a for a, b in zip(self.points[0], self.points[-1]))
        if all(c == 0 for c in v):
            raise InvalidCurveError("P0 == Pn: the chord P0Pn has no direction, so the height is undefined")
        return v

    def distances_squared(self) -> list[fmpq]:
        """Exact d_i^2, i = 0..n, where d_i is the distance from P_i to the line P0Pn (eq (2))."""
        v = self.chord()
        vv = _dot(v, v)
        out = []
        for p in self.points:
            r = tuple(a - b for a, b in zip(p, self.points[0]))
            out.append(_cross_norm2(r, v) / vv)
        return out

    def distances(self) -> list[arb]:
        """Balls containing d_i, i = 0..n, the distances of eq (2) to the chord line (d_0 = d_n = 0)."""
        return [arb(q).sqrt() for q in self.distances_squared()]

    def standard_weights_powers(self) -> list[fmpq]:
        """Exact (w_i*)^n, i = 0..n: (w_i*)^n = w_i^n / (w_0^(n-i) w_n^i), from eq (10)."""
        n, w = self.degree, self.weights
        return [w[i] ** n / (w[0] ** (n - i) * w[-1] ** i) for i in range(n + 1)]

    def standard_weights_exact(self) -> list[fmpq] | None:
        """The standard weights w_i* of eq (10) as exact rationals when (w_0/w_n)^(1/n) is rational, else None."""
        n, w = self.degree, self.weights
        rho = exact_root(w[0] / w[-1], n)
        if rho is None:
            return None
        return [w[i] / w[0] * rho ** i for i in range(n + 1)]

    def standard_weights(self) -> list[arb]:
        """Balls containing the standard-form weights w_i* of eqs (9)-(10), with w_0* = w_n* = 1.

        The standard form is the same curve (same point set, same orientation): the Moebius
        reparametrisation t = u / (u + (w_n/w_0)^(1/n) (1 - u)) maps [0, 1] onto [0, 1] monotonically
        (see :meth:`standard_parameter`), so heights and the paper's bounds may be computed from it.
        """
        exact = self.standard_weights_exact()
        if exact is not None:
            return [arb(q) for q in exact]
        n, w = self.degree, self.weights
        rho = arb(w[0] / w[-1]).root(n)
        inner = [arb(w[i] / w[0]) * rho ** i for i in range(1, n)]
        return [arb(1)] + inner + [arb(1)]

    def standard_parameter(self, u: arb) -> arb:
        """The original parameter t at which the standard form's parameter is ``u`` (section 1)."""
        n, w = self.degree, self.weights
        c = arb(w[-1] / w[0]).root(n)
        u = arb(u)
        return u / (u + c * (1 - u))

    def standard_form(self) -> list[arb]:
        """Alias of :meth:`standard_weights` (the weights of the standard form (9))."""
        return self.standard_weights()

    def m(self) -> arb:
        """A ball containing m = min_{1<=i<=n-1} w_i* (Theorems 3 and 4); needs degree >= 2."""
        if self.degree < 2:
            raise InvalidCurveError("m = min of the inner standard weights needs degree >= 2")
        return ball_min(self.standard_weights()[1:-1])

    def compare_m(self, q) -> int:
        """Exact sign of m - q for rational q > 0 (m^n is compared through the rational (w_i*)^n)."""
        q = to_fmpq(q, "q")
        if self.degree < 2:
            raise InvalidCurveError("m needs degree >= 2")
        qn = q ** self.degree
        least = min(self.standard_weights_powers()[1:-1])
        return (least > qn) - (least < qn)


def as_curve(curve, what: str = "curve") -> "RationalBezier":
    """``curve`` if it is a :class:`RationalBezier`; a list or numpy array of points is turned into one
    (weights 1). Anything else raises :class:`CurveTypeError` naming ``what``."""
    if isinstance(curve, RationalBezier):
        return curve
    if _is_array(curve) or (isinstance(curve, Sequence) and not isinstance(curve, (str, bytes))):
        return RationalBezier(curve)
    raise CurveTypeError(f"{what} must be a RationalBezier (or a list of control points), "
                         f"got {type(curve).__name__} {short_repr(curve)}")


_NUMERIC_KINDS = "iufO"  # numpy dtype kinds taken: signed/unsigned integers, floats, objects (e.g. Fractions)


def _is_array(x) -> bool:
    t = type(x)
    return t.__module__ == "numpy" and hasattr(x, "shape") and hasattr(x, "dtype") and hasattr(x, "tolist")


LAYOUTS = (None, "points", "nodes")
_POINTS_MESSAGE = ("points must be a list (or numpy array of shape (n+1, dim)) of points, each a list of 2 or 3 "
                   "numbers")
_FROM_BEZIER = ("use RationalBezier.from_bezier(nodes) or RationalBezier(nodes, layout=\"nodes\") for one row per "
                "axis (the bezier package's layout), layout=\"points\" for one row per point")


def _check_layout(x) -> None:
    """Refuse a numpy array that is (or may be) in the ``bezier`` package's layout (dim, n+1): a Fortran-ordered
    array with 2 or 3 rows (bezier's nodes are Fortran-ordered; a C-ordered (n+1, dim) array is read as points)."""
    r, c = x.shape
    if r in (2, 3) and c not in (2, 3):
        raise InvalidCurveError(f"points: a numpy array of shape {(r, c)} is read as {r} points of dimension {c}, "
                                f"which is not 2 or 3; it looks like one row per axis: {_FROM_BEZIER}")
    if r in (2, 3) and x.flags.f_contiguous and not x.flags.c_contiguous:
        raise InvalidCurveError(f"points: a Fortran-ordered numpy array of shape {(r, c)} is ambiguous ({r} points "
                                f"of dimension {c}, or the bezier package's layout: {c} points of dimension {r}); "
                                f"{_FROM_BEZIER}")


def _layout_hint(rows) -> str:
    if len(rows) in (2, 3) and all(len(r) > 3 for r in rows):
        return f"; {len(rows)} rows of {len(rows[0])} numbers look like one row per axis: {_FROM_BEZIER}"
    return ""


def _rows(x, what: str, ndim: int, message: str | None) -> list:
    """``x`` as a list (one level), from a list/tuple or a numpy array with ``ndim`` axes of a numeric dtype;
    ``message`` (None: "<what> must be a list of 2 or 3 numbers, got ...") for a value of another type."""
    if _is_array(x):
        if x.ndim != ndim:
            shape = "(n+1, dim)" if ndim == 2 else "(n+1,)"
            raise InvalidCurveError(f"{what}: a numpy array of shape {shape} is needed, got shape {tuple(x.shape)}")
        if x.dtype.kind not in _NUMERIC_KINDS:
            raise CurveTypeError(f"{what}: numpy dtype {x.dtype} is not a real number type "
                                 "(use integers, floats or an object array of Fractions)")
        return x.tolist()
    if isinstance(x, (str, bytes)) or not isinstance(x, Sequence):
        raise CurveTypeError(message or f"{what} must be a list of 2 or 3 numbers, got {short_repr(x)}")
    return list(x)


def _float(q) -> float:
    """The float nearest to the rational q, +-inf beyond the float range."""
    try:
        return int(q.p) / int(q.q)
    except OverflowError:
        return math.copysign(math.inf, int(q.p))


def _dot(a, b):
    return sum((x * y for x, y in zip(a, b)), fmpq(0))


def _cross_norm2(a, b):
    if len(a) == 2:
        c = a[0] * b[1] - a[1] * b[0]
        return c * c
    c = (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
    return _dot(c, c)


def _from_homogeneous(hom: list[tuple]) -> RationalBezier:
    pts = [tuple(c / h[-1] for c in h[:-1]) for h in hom]
    return RationalBezier(pts, [h[-1] for h in hom])
