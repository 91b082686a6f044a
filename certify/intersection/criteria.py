"""Flatness criteria: a rigorous upper bound of the height of a piece (a curve given by Arb balls).

The height of a piece is the largest distance of the piece from its chord line P0Pn. Each criterion is
one of the bounds of :mod:`certify.bounds`, evaluated with Arb on the ball data (d_i, w_i*) of the piece
(:func:`certify.bounds.piece_data`), so the result bounds the height of every curve whose data lie in the
balls — in particular of the exact piece. The criteria are the bounds that apply to every piece
(:func:`certify.bounds.registry.criteria_names`), each where the paper states it:

* ``lane_riesenfeld`` — eq (2), d = max d_i (what the convex hull alone gives);
* ``wang_xu`` — eq (5), Theorem A;
* ``zhang_wang`` — the smallest of the paper's own bounds (12)-(18) for the piece's degree ((15) where
  m <= 7/3, (16) where m >= 7/3, each decided for every m the piece's balls allow). The paper has none for
  n = 1 (a line, height 0) or n >= 5: there it falls back to ``wang_xu`` (reported in the stats);
* ``general_n`` — this project's (2^(n-1)-1)/(1+(2^(n-1)-1)m) max w_i* d_i, any n >= 2;
* ``optimal`` — this project's max of the right side of (11), by Arb branch-and-bound (tightest, slowest);
* ``best`` — the smallest of the closed forms (eq (2), (5), (7), (12)-(18), general_n) for the piece.
  ``optimal`` is left out of ``best`` because its branch-and-bound costs ~100x a closed form per piece.
"""
from __future__ import annotations

from flint import arb

from ..bounds import CurveData, optimal, piece_data
from ..bounds.registry import BY_NAME, CLOSED_FORMS, PAPER_BOUNDS, criteria_names, smallest

CRITERIA = criteria_names(every_curve_only=True)
_OPTIMAL_PREC = 40

#: the piece data of the intersector: ``d`` the distance balls, ``weights`` the weight balls (None when
#: polynomial)
ball_curve_data = piece_data


def effective_criterion(name: str, n: int) -> str:
    """The criterion actually used on a degree-n curve (``zhang_wang`` falls back to ``wang_xu``)."""
    if name == "zhang_wang" and not 2 <= n <= 4:
        return "wang_xu"
    return name


def height_bound(c: CurveData, name: str) -> arb | None:
    """A ball whose upper endpoint bounds the height of the piece, by criterion ``name`` (None when no
    candidate of ``zhang_wang`` / ``best`` is finite). On polynomial pieces ``zhang_wang`` and ``best`` take
    the one formula proved smallest (:data:`certify.bounds.registry.POLYNOMIAL_SMALLEST`)."""
    if c.n == 1:
        return arb(0)  # a segment is its chord
    if name == "zhang_wang":
        names = PAPER_BOUNDS if 2 <= c.n <= 4 else (effective_criterion(name, c.n),)
        return smallest(c, names, polynomial_shortcut=True)[0]
    if name == "best":
        return smallest(c, CLOSED_FORMS, polynomial_shortcut=True)[0]
    if name == "optimal" and c.dmax().upper() <= 0:
        return arb(0)
    if name == "optimal":
        return optimal(c, prec=_OPTIMAL_PREC)
    if name not in CRITERIA:
        raise ValueError(name)
    return BY_NAME[name].formula(c)
