"""The batched narrow phase: candidate pairs of polynomial curves of degree 2 or 3 decided by one float search
with proofs per pair, all in one call (:func:`certify.intersection.batch.decide`), before any pair becomes a
task.

A pair decided there gets exactly the records the per-pair path (:func:`.pairs.pair_intersections`, one
:func:`certify.intersect` call) would give it: none for "apart"; for "crossings" the balls intersect returns,
mapped as :func:`.pieces.solve` maps them (on the whole curves, [0, 1] is the piece itself) and recorded as
:func:`.tasks._records` records them, at the precision :func:`.tasks.run_task` uses. Where solve would do more
(a box wider than tol, a point not finite, boxes that meet) the pair stays undecided, and every undecided pair
goes on to the per-pair path.
"""
from __future__ import annotations

import numpy as np
from flint import ctx

from ..intersection.batch import APART, CROSSINGS, decide_floats, eligible, zeros_of
from ..intersection.proved import float_enclosure, point_floats
from ..intersection.regions import disjoint, inside
from ..kernel.balls import float_state
from .pieces import Box
from .result import UNIQUE
from .tasks import _records


class FloatPairs:
    """The batch for the curves of one job (``tol`` checked)."""

    def __init__(self, curves: list, tol: float, arrays=None):
        self.curves, self.tol = curves, tol
        self._eligible = None
        self.arrays = arrays  # the job's CurveArrays, if built: eligibility from its degrees and weights

    def eligible(self) -> np.ndarray:
        """:func:`certify.intersection.batch.eligible` of every curve."""
        if self._eligible is None:
            ca = self.arrays
            if ca is not None:  # poly: all weights equal, for degree <= 3 (CurveArrays)
                self._eligible = ca.poly & (ca.deg >= 2) & (ca.deg <= 3)
            else:
                self._eligible = np.array([eligible(c) for c in self.curves], dtype=bool)
        return self._eligible

    def settle(self, a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, list, int, int]:
        """For candidate pairs (a[k], b[k]), a < b, without joins: (undecided mask, records of the decided
        pairs (states), number apart, number with crossings)."""
        ok = self.eligible()
        m = ok[a] & ok[b]
        rest = np.ones(len(a), dtype=bool)
        if not m.any():
            return rest, [], 0, 0
        km = np.flatnonzero(m)
        idx, inv = np.unique(np.concatenate([a[km], b[km]]), return_inverse=True)
        la, lb = inv[:len(km)], inv[len(km):]
        tol = self.tol
        status, found, es, direct = decide_floats([self.curves[i] for i in idx.tolist()], la, lb, tol)
        records: list = []
        n_apart = n_cross = 0
        with ctx.workprec(53):  # as run_task
            for pos, (k, st) in enumerate(zip(km.tolist(), status.tolist())):
                if st == APART:
                    rest[k] = False
                    n_apart += 1
                elif st == CROSSINGS:
                    i, j, (claims, proofs), e = int(a[k]), int(b[k]), found[pos], int(es[pos])
                    if pos in direct:  # the C kernel's direct_records
                        states = direct[pos] if e == 0 else None
                        recs = None if states is None else [(i, j) + z + (UNIQUE, False) for z in states]
                    else:
                        recs = direct_records(i, j, claims, proofs, e, tol)
                    if recs is None:
                        zeros = zeros_of(claims, proofs, e, tol)
                        recs = None if zeros is None else self._records(i, j, zeros)
                    if recs is not None:
                        rest[k] = False
                        n_cross += 1
                        records += recs
        return rest, records, n_apart, n_cross

    def _records(self, i: int, j: int, zeros: list) -> list | None:
        """The records of pieces.solve then pairs.pair_intersections for these zeros, or None where they
        would do more than map the balls (a unique box wider than tol is tightened there, a point that is
        not finite replaced, boxes that meet merged)."""
        tol = self.tol
        boxes = []
        for t, s, point in zeros:
            if 2 * t.rad() > tol or 2 * s.rad() > tol or not all(c.is_finite() for c in point):
                return None
            boxes.append(Box(t, s, point, UNIQUE))
        for n, x in enumerate(boxes):
            if any(x.meets(y) for y in boxes[n + 1:]):
                return None
        return _records(i, j, boxes, [])[0]


_UNIT = (0.0, 1.0, 0.0, 1.0)
_TWICE = 2.0000001  # 2 (1 + 2^-27) rounded up, and more: a float ball's radius is below the float radius times
# 1 + 2^-28 (certify.kernel.balls.float_state)


def direct_records(i: int, j: int, claims, proofs, e: int, tol: float) -> list | None:
    """The records :meth:`FloatPairs._records` makes of :func:`certify.intersection.batch.zeros_of` for a
    CROSSINGS pair — the same states — from the proof floats alone (the balls are
    :func:`certify.kernel.balls.float_state`'s, as :func:`.proved.float_balls` and ``float_point`` build them);
    None where deciding that takes the Arb path: a point exponent e != 0 (the point is scaled in Arb), weights
    other than exactly 1, a ball box the float test of :func:`.regions.holds` does not place in its claim box,
    enclosures whose floats meet, a parameter ball not inside [0, 1] by its floats (``tasks._clip`` would cut
    it), a radius near or above tol / 2, a point that is not finite."""
    if e != 0:
        return None
    out, outs = [], []
    for claim, proof in zip(claims, proofs):
        elo, ehi, flo, fhi = proof[:4]
        if not (elo > 0.0 and ehi < 1.0 and flo > 0.0 and fhi < 1.0):
            continue  # its zero lies outside the domain
        (mt, rt), (ms, rs), outer = float_enclosure(proof)
        if not (inside(outer, claim[2:]) and inside(outer, _UNIT)):
            return None
        if not (rt * _TWICE < tol and rs * _TWICE < tol):
            return None
        if not all(disjoint(outer, o) for o in outs):
            return None
        outs.append(outer)
        point = []
        for m, r, wm, wr in point_floats(proof):
            if not (wm == 1.0 and wr == 0.0 and m - m == 0.0 and r - r == 0.0):
                return None
            point.append(float_state(m, r))
        out.append((i, j, float_state(mt, rt), float_state(ms, rs), point[0], point[1], UNIQUE, False))
    return out
