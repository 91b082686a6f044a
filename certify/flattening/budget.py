"""How many segments a flattening will take, before it starts: the limit ``max_segments`` checks this.

* ``uniform``: the a priori count of :mod:`.apriori` (a certified count: the method takes at least that many
  pieces, more when a count fails).
* ``greedy`` (and ``adaptive``, times 1.5 for its powers of two): an estimate from the curvature. A piece
  of length l of an arc of curvature k lies within about k l^2 / 8 of its chord, so the fewest pieces within
  eps number about the integral of sqrt(k / (8 eps)) ds. On the polyline through 257 curve points (floats,
  equal parameter steps) this is the sum over its inner vertices of sqrt(theta_i s_i / (8 eps)), theta_i
  the turning angle and s_i the mean length of the two sides. An estimate, not a bound (a sharp turn
  between two samples is missed): the run itself stops when the count passes the limit.

Computed on the prepared curve (translated, scaled by a power of two when huge or tiny), so no float
overflows.
"""
from __future__ import annotations

import math

from .methods import SegmentLimit

SAMPLES = 256


def estimate(prep, method: str, samples: int = SAMPLES) -> int:
    """The estimated number of segments of ``method`` for the prepared curve at its tolerance ``prep.eps``."""
    if prep.n == 1:
        return 1
    if method == "uniform":
        from . import apriori
        from ..curve import RationalBezier

        work = RationalBezier(prep.translated_points, prep.curve.weights)
        try:
            return apriori.count(work, prep.eps).k
        except (OverflowError, ValueError):
            return _curvature(prep, samples)
    k = _curvature(prep, samples)
    return math.ceil(k * 1.5) if method == "adaptive" else k


def _curvature(prep, samples: int = SAMPLES) -> int:
    import numpy as np

    from ..kernel.bernstein import basis_matrix

    pts = np.array([[float(x) for x in p] for p in prep.translated_points])
    w = np.array([float(x) for x in prep.data.hom_float[-1]]) if not prep.polynomial else np.ones(prep.n + 1)
    basis = basis_matrix(prep.n, np.linspace(0.0, 1.0, samples + 1)) * w
    with np.errstate(all="ignore"):
        xy = (basis @ pts) / basis.sum(axis=1, keepdims=True)
        d = np.diff(xy, axis=0)
        lengths = np.sqrt((d * d).sum(axis=1))
        u, v = d[:-1], d[1:]
        cos = (u * v).sum(axis=1) / (lengths[:-1] * lengths[1:])
        theta = np.arccos(np.clip(cos, -1.0, 1.0))
        s = (lengths[:-1] + lengths[1:]) / 2
        terms = np.sqrt(theta * s / (8 * float(prep.eps)))
    total = float(np.nansum(np.where(np.isfinite(terms), terms, 0.0)))
    return max(1, math.ceil(total))


def check_budget(prep, method: str, limit: int, text: str) -> int:
    """The estimate; :class:`SegmentLimit` when it exceeds ``limit``."""
    k = estimate(prep, method)
    if k > limit:
        raise SegmentLimit(f"eps = {text} needs about {k:,} segments ({'a priori count' if method == 'uniform' else 'estimate'}), "
                           f"more than the limit of {limit:,}; raise the limit or eps", k, limit)
    return k
