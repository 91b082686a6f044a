"""Certified flattening: a polyline within eps of a rational Bezier curve, its vertices exact points of the
curve — the job the termination criterion of Zhang & Wang (2003) is for.

Modules: ``bernstein`` (de Casteljau on coefficient lists, the Bernstein sign certificate), ``prepared``
(the curve translated and scaled, as exact / Arb / float lists), ``frame`` (a piece in the frame of its
chord: the d_i, w_i*, projections), ``criteria`` (the certified tests, and why they are sound),
``deviation`` (the true distance of a piece from its segment), ``estimate`` (float estimates that steer
the search), ``apriori`` (Wang, Zheng-Sederberg and this project's a priori counts), ``floatfilter`` and
``_kernel.c`` (the rigorous float64 filter of the default flattening, in C), ``methods`` (adaptive, greedy,
uniform), ``error`` (the error ball), ``result`` (:class:`Flattening`), ``core``.
"""
from __future__ import annotations

from .core import METHODS, check_eps, flatten_curve
from .criteria import CRITERIA
from .methods import FlattenFailure
from .result import Flattening

__all__ = ["flatten", "Flattening", "METHODS", "CRITERIA", "FlattenFailure", "check_eps"]


def flatten(curve, eps, *, method: str = "greedy", criterion: str = "best") -> Flattening:
    """A polyline within ``eps`` of ``curve`` (a :class:`certify.RationalBezier`, 2-D or 3-D, any degree >= 1,
    positive weights, closed curves included), certified.

    The vertices are the exact curve points P(t_i) at exact rational parameters 0 = t_0 < ... < t_k = 1, and
    every arc P([t_i, t_i+1]) lies within ``eps`` of the segment [P(t_i), P(t_i+1)], so the Hausdorff
    distance between curve and polyline is at most ``eps``. ``eps``: a positive number (int, float, Fraction,
    fmpq or a string such as "1e-6" or "1/1000"), kept exact.

    **Why the test is sound.** A height bound (eqs (2), (5), (7), (12)-(18) of the paper, this project's
    ``general_n`` and ``optimal``) bounds the distance h of the arc from the chord *line*. The distance to
    the *segment* also needs the arc's projection on the chord to stay within the segment: writing a point
    as A + s v + y (v = B - A, y perpendicular to v), |y| <= h and 0 <= s <= 1 give dist <= h. The
    projection of the arc is a convex combination of those of its control points (positive weights, so a
    rational Bezier curve lies in the convex hull of its control points): if every control point of the
    sub-curve projects into [0, |v|], so does the arc. Otherwise the overshoot o (how far the control
    points project beyond the ends) is bounded too and dist^2 <= h^2 + o^2. A piece is kept when that is
    <= eps^2, decided with Arb balls (exact rationals where possible). The ledger proves these steps
    (``proofs/claims/flatten.toml``). A piece whose chord degenerates to a point (a closed curve, P0 = Pn)
    is tested by the radius of the convex hull of its control points about that point.

    For the default (``greedy``, ``best``) the search and the test of each piece run first in a compiled
    float64 filter (:mod:`certify.flattening.floatfilter`): it splits the piece into a few boxes, bounds the
    offsets c_j and projections p_j of their control points with proved forward error bounds, and accepts
    only when the resulting upper bound sqrt(h^2 + o^2) is <= eps (ledger ``flatten.float.*``); a piece it
    cannot decide goes to the Arb test above. ``stats["certified_by"]["float_filter"]`` counts its pieces.

    ``method``: ``"greedy"`` (default; each next vertex as far along as the criterion allows, by a search
    on the split parameter over dyadic rationals), ``"adaptive"`` (midpoint subdivision until the criterion
    passes: the classic scheme the paper improves) or ``"uniform"`` (an a priori count: Wang's formula for
    polynomial curves, Zheng-Sederberg for rational quadratics, this project's count for rational curves of
    degree >= 3; each piece then certified after the fact, and a failure of the count reported in
    ``stats["apriori_failures"]`` and repaired by subdivision).

    ``criterion``: ``"lane_riesenfeld"`` (2), ``"wang_xu"`` (5), ``"eq7"`` (7), ``"eq12"`` ... ``"eq18"``,
    ``"zhang_wang"`` (the paper's best of (12)-(18)), ``"general_n"``, ``"optimal"`` (max of (11)),
    ``"best"`` (default: the smallest of them all) or ``"true"`` (the certified distance itself). A criterion
    that cannot apply (wrong degree, eq7 with unequal weights) raises :class:`certify.InvalidCurveError` up
    front; degree 1 needs none (one segment, error 0).

    Returns a :class:`Flattening` (``params``, ``points``, ``error`` — an Arb ball enclosing the largest
    deviation, upper end <= eps — ``segments``, ``stats``, ``to_numpy()``, ``to_dict()``). Raises
    InvalidCurveError on bad input, :class:`FlattenFailure` if a piece cannot be certified.
    """
    return flatten_curve(curve, eps, method, criterion)
