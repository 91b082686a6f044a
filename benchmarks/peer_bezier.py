"""Harness for the peer package `bezier` (dhermes/bezier, `pip install bezier`, the `bench` extra).

Three ways to run its curve-curve intersection, all on float64 control points:

* ``fortran``   — the default path: ``bezier._geometric_intersection.all_intersections``, the compiled
                  (Fortran via Cython) ``_speedup.curve_intersections`` when the extension imports;
* ``python``    — the pure-Python implementation of the same geometric algorithm,
                  ``bezier.hazmat.geometric_intersection.all_intersections``. The package has no switch
                  (no environment variable) to disable its extension; the hazmat module *is* the Python
                  fallback it would use without ``_speedup``;
* ``algebraic`` — ``bezier.hazmat.algebraic_intersection.all_intersections`` (implicitization + numpy
                  eigenvalues), the ``IntersectionStrategy.ALGEBRAIC`` path.

Each returns ``(st_vals 2 x N, coincident flag)`` with ``st_vals[0]`` the parameters on the first curve
(our ``t``) and ``st_vals[1]`` on the second (our ``s``). Polynomial (non-rational) curves only.

Upstream's own expectations (from its tests/functional/test_curve_curve.py, restated in our NOTICE.md):
the geometric method raises NotImplementedError on fixtures 42 and 45; the algebraic method on the 13
tangent cases, the 4 coincident cases and case 53.
"""
from __future__ import annotations

import time
from fractions import Fraction

try:
    import numpy as np
    import bezier  # noqa: F401
    from bezier import _geometric_intersection as _default
    from bezier.hazmat import algebraic_intersection as _alg
    from bezier.hazmat import geometric_intersection as _py

    AVAILABLE = True
    VERSION = bezier.__version__
    HAS_SPEEDUP = _default.all_intersections is not _py.all_intersections
except ImportError:  # pragma: no cover
    AVAILABLE = False
    VERSION = None
    HAS_SPEEDUP = False

EXPECTED_RAISES = {
    "fortran": {42, 45},
    "python": {42, 45},
    "algebraic": {4, 11, 14, 19, 24, 31, 41, 42, 43, 44, 45, 46, 47, 20, 33, 34, 35, 53},
}

METHODS = ("fortran", "python", "algebraic")


def method(name: str):
    return {"fortran": _default.all_intersections, "python": _py.all_intersections,
            "algebraic": _alg.all_intersections}[name]


def nodes(curve):
    """2 x (n+1) Fortran-ordered float64 array of a polynomial curve's control points (nearest doubles;
    exact for the peer fixtures, whose numbers are dyadic or small fractions)."""
    if not curve.is_polynomial:
        raise ValueError("the bezier package handles polynomial (non-rational) curves only")
    return np.asfortranarray([[float(Fraction(int(p[k].p), int(p[k].q))) for p in curve.points] for k in (0, 1)])


def run(name: str, a, b, min_time: float = 0.02, max_reps: int = 50):
    """(pairs [(t, s)], coincident, error-name or None, seconds per call (best of repeats))."""
    fn = method(name)
    n1, n2 = nodes(a), nodes(b)
    try:
        st, coincident = fn(n1, n2)
    except Exception as exc:  # noqa: BLE001 - the peer's failures are data here
        t0 = time.perf_counter()
        try:
            fn(n1, n2)
        except Exception:  # noqa: BLE001
            pass
        return [], False, f"{type(exc).__name__}: {str(exc)[:80]}", time.perf_counter() - t0
    best = float("inf")
    total, reps = 0.0, 0
    while reps < 3 or (total < min_time and reps < max_reps):
        t0 = time.perf_counter()
        fn(n1, n2)
        dt = time.perf_counter() - t0
        best, total, reps = min(best, dt), total + dt, reps + 1
    pairs = [(float(st[0, k]), float(st[1, k])) for k in range(st.shape[1])]
    return pairs, bool(coincident), None, best


def matches(pairs, truth, tol: float = 1e-8) -> bool:
    """One-to-one match of float (t, s) pairs with truth (t, s) floats, within tol in both."""
    left = list(truth)
    for t, s in pairs:
        k = next((i for i, (tt, ss) in enumerate(left) if abs(tt - t) <= tol and abs(ss - s) <= tol), None)
        if k is None:
            return False
        left.pop(k)
    return not left
