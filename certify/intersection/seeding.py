"""Float seeding: the float search of one pair (:mod:`.floatsearch`, in C when built) and its rounds.

The float search prunes pairs of pieces only by rigorous float enclosures, proposes Krawczyk boxes
(*claims*) and proves each in float64 ball arithmetic (:mod:`.floatproof`); :meth:`Seeding.rounds` hands
the proofs to :class:`.proved.Proved` and searches again with smaller boxes while some are too large to
prove. It also gives Arb's Krawczyk tests their preconditioner from the scaled float data.
"""
from __future__ import annotations

import math

from flint import arb

from .floats import float_curve
from .floatsearch import _jacobian as float_jacobian, pair_data, search as float_search
from .krawczyk import _inverse
from .stats import phase

FLOAT_ROUNDS = 3  # float searches (with smaller boxes each time) before failed boxes go to the Arb search
ELIMINATE_FLOAT_ALIVE = 256  # the float search's pair budget per level when elimination is affordable
NEAR_SINGULAR = 1e-4  # a failed claim with |det J| <= this (|J00| + |J10|)(|J01| + |J11|) at its seed


class Seeding:
    def __init__(self, search, eliminable: bool):
        self.s = search
        self.cpu = search.cpu
        self.stats = search.stats
        self.eliminable = eliminable
        # elimination settles what the floats leave (tangencies, close zeros): stop the floats early
        self.max_alive = ELIMINATE_FLOAT_ALIVE if eliminable else None
        self._pd = None
        self._scale_exp = 0
        self.point_exponent = 0  # the float data's points are the curves' scaled by 2^-point_exponent

    def precond(self, t: float, s: float):
        """Krawczyk's preconditioner from the scaled float data of the pair (no overflow whatever the
        coordinates): the inverse of the scaled Jacobian, rescaled exactly in Arb."""
        if self._pd is None:
            self.float_data()
        Y = _inverse(float_jacobian(self._pd.bern, t, s))
        if Y is None or not all(math.isfinite(v) for v in Y):
            return None
        c = arb(2) ** -self._scale_exp  # J = J_scaled 2^k, so J^-1 = J_scaled^-1 2^-k
        return tuple(arb(v) * c for v in Y)

    def float_data(self, exclude=(), claim_scale: float = 1.0):
        s = self.s
        fa, fb = float_curve(s.a), float_curve(s.b)
        pd = pair_data(fa, fb, s.ia.criterion, s.ib.criterion, 2.0 ** -s.leaf_depth, s.max_depth, exclude,
                       claim_scale)
        if self._pd is None:
            self._pd = pd
            self.point_exponent = max(fa.e, fb.e)  # points are scaled by 2^-e
            self._scale_exp = max(fa.e, fb.e) + fa.f + fb.f  # F_scaled = F 2^-k, k = e + f_a + f_b
        return pd

    @phase("float")
    def search(self, exclude=(), claim_scale: float = 1.0):
        """One float search with the parameter rectangles ``exclude`` excluded, claim boxes ``claim_scale``
        times the pieces' widths; every claim proved in float64 (``Outcome.proofs``)."""
        pd = self.float_data(exclude, claim_scale)
        out = float_search(pd, self.s.backend, prove=True, max_alive=self.max_alive)
        if out.budget:
            self.stats.bump("float_budget_hit")
        self.stats.add_float(out.stats)
        return out

    def near_singular(self, claim) -> bool:
        """A failed claim at a (nearly) singular Jacobian: a tangency or zeros close together, which
        smaller float boxes or Arb Krawczyk would not prove (only a choice of method, not a verdict)."""
        a, b, c, d = float_jacobian(self._pd.bern, claim[0], claim[1])
        return not abs(a * d - b * c) > NEAR_SINGULAR * (abs(a) + abs(c)) * (abs(b) + abs(d))

    def rounds(self) -> tuple:
        """The float rounds: (the last float search's Outcome, its claims whose float proof failed, those of
        them at a near-singular Jacobian). Proved claims are recorded (:meth:`.proved.Proved.take_proof`)."""
        s = self.s
        ends, take = s.ends, s.proved.take_proof
        st = self.stats
        out = self.search()
        if out.budget or out.stubborn:
            # many live pairs: coincident stretches are the usual cause; know them, then search again
            # with their parameter rectangles excluded (exact, cheap: a gcd)
            if ends.coincidence.rects:
                out = self.search(ends.coincidence.rects)
                st.float_rerun = True
            if out.budget and self.max_alive is not None and not s.elimination.resultant_filter().ok:
                # the small budget counted on elimination, which cannot be used here: on in floats
                self.max_alive = None
                out = self.search(ends.coincidence.rects)
                st.float_rerun = True
        failed, singular = [], []
        for rnd in range(FLOAT_ROUNDS):
            # every claim was proved (or not) in float64 ball arithmetic by the search itself
            failed = [c for c, pr in zip(out.claims, out.proofs) if not take(c, pr)]
            if not failed:
                break
            # a tangency or close zeros: elimination settles them, smaller boxes would not
            singular = [c for c in failed if self.near_singular(c)] if self.eliminable else []
            if singular or rnd == FLOAT_ROUNDS - 1:
                break
            # some boxes were too large to prove: search again in floats, with every proved box (and
            # overlap) excluded and smaller boxes (cheap; the Arb search would be costly)
            st.float_rounds = rnd + 2
            s.rects = []
            excl = list(s.boxes) + (ends.analysed.rects if ends.analysed is not None else [])
            out = self.search(excl, 0.125 ** (rnd + 1))
        st.near_singular = len(singular)
        return out, failed, singular
