"""Every height bound of the paper, as Arb balls enclosing the bound's exact value.

Notation (paper, section 1): w_i* are the standard-form weights (10), d_i the distances (2) of the
control points to the chord line, d = max_{1<=i<=n-1} d_i (6), m = min_{1<=i<=n-1} w_i*.

* :mod:`.data` — :class:`CurveData`, the one form of the data: of a whole curve (exact, as balls) or of a
  piece (balls);
* :mod:`.formulas` — one function per bound, on data: eqs (2), (5), (7), (12)-(18), and this project's
  ``general_n`` and ``optimal`` (proved in ``proofs/claims/beyond.toml``);
* :mod:`.registry` — one record per bound (name, equation, theorem, when it applies, formula, ledger
  claims), and the one "which bounds apply, take the smallest";
* :mod:`.curves` — on a whole curve: :func:`all_bounds`, :func:`bound`, ``bound_<name>``.
"""
from __future__ import annotations

from .curves import ON_CURVE, all_bounds, bound
from .data import ONE_THIRD, SEVEN_THIRDS, CurveData, curve_data, piece_data
from .formulas import eq7, eq12, eq13, eq14, eq15, eq16, eq17, eq18, general_n, lane_riesenfeld, optimal, wang_xu
from .registry import PAPER_BOUNDS, PROJECT_BOUNDS, REGISTRY, SMALLEST, Bound, applicable

#: name -> formula (a function of :class:`CurveData`; ``optimal`` also takes ``prec``), in registry order
BOUNDS = {b.name: b.formula for b in REGISTRY}

bound_lane_riesenfeld = ON_CURVE["bound_lane_riesenfeld"]
bound_wang_xu = ON_CURVE["bound_wang_xu"]
bound_eq7 = ON_CURVE["bound_eq7"]
bound_eq12 = ON_CURVE["bound_eq12"]
bound_eq13 = ON_CURVE["bound_eq13"]
bound_eq14 = ON_CURVE["bound_eq14"]
bound_eq15 = ON_CURVE["bound_eq15"]
bound_eq16 = ON_CURVE["bound_eq16"]
bound_eq17 = ON_CURVE["bound_eq17"]
bound_eq18 = ON_CURVE["bound_eq18"]
bound_general_n = ON_CURVE["bound_general_n"]
bound_optimal = ON_CURVE["bound_optimal"]
bound_zhang_wang = ON_CURVE["bound_zhang_wang"]
bound_best = ON_CURVE["bound_best"]

__all__ = ["CurveData", "curve_data", "piece_data", "SEVEN_THIRDS", "ONE_THIRD", "BOUNDS", "REGISTRY", "SMALLEST",
           "Bound", "PAPER_BOUNDS", "PROJECT_BOUNDS", "applicable", "all_bounds", "bound",
           "lane_riesenfeld", "wang_xu", "eq7", "eq12", "eq13", "eq14", "eq15", "eq16", "eq17", "eq18", "general_n",
           "optimal", *ON_CURVE]
