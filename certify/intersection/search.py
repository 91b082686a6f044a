"""The certified search behind :func:`certify.intersect`, coordinating its phases.

1. Float seeding (:mod:`.seeding`; the float filter :mod:`.floatsearch`, in C when built) subdivides both
   curves in float64 with rigorous rounding-error bounds: pairs of pieces are pruned only when their float
   enclosures are certainly disjoint; flat pairs get a Newton seed and a tentative Krawczyk box (a
   *claim*), proved in float64 ball arithmetic (:mod:`.floatproof`).
2. Proved boxes (:mod:`.proved`): a proved claim holds exactly one zero of F; its enclosure is classified
   against the domain (endpoint hits, computed exactly only when a box touches t or s in {0, 1}:
   :mod:`.ends`) and against the zeros already recorded. Boxes too large to prove get up to two more float
   rounds with smaller boxes; what still fails is proved in Arb (:mod:`.krawczyk`) or searched rigorously
   (step 4). When elimination is affordable, a failed claim at a near-singular float Jacobian (a tangency,
   zeros close together: no smaller box would be proved) goes to step 4 at once, and the float search stops
   at 256 live pairs per level instead of 4096 (a tangency's pairs multiply); if the resultant filter then
   turns out unusable, the floats search on with the full budget.
3. Ends and overlaps (:mod:`.ends`): only when regions are left (float resolution reached, too many live
   pairs, failed proofs, leaf rectangles) is the exact overlap analysis run (:mod:`.overlap`); its
   parameter rectangles are then excluded (the float search is re-run once when the pair budget was hit).
4. Each connected region left is settled by local elimination when affordable (deg a * deg b <= 25:
   :mod:`.elimination`, Descartes' rule and root isolation inside the region only), else by the Arb
   subdivision (:mod:`.subdivision`: pieces as Arb balls, hull and fat-strip enclosures, Krawczyk on flat
   pairs, elimination on failed flat pairs and crowded levels), down to tol/4; what stays is merged into
   ``cluster`` boxes.
A region is dropped only by a rigorous argument (float enclosures with error bounds, Arb enclosures, a
Krawczyk box, an exact overlap range, exact root isolation), so every common point ends in a returned box
or overlap: the result is complete by construction. ``stats["cpu"]`` is the per-thread CPU time by phase.
"""
from __future__ import annotations

import math
import time

from flint import arb

from ..kernel.balls import float_down, float_up
from .clusters import Rect, components, merge, wide
from .elimination import Elimination, eliminable
from .ends import Ends
from .piece import CurveInfo, depth_of
from .proved import Proved
from .regions import in01
from .result import CLUSTER, IntersectionResult
from .seeding import Seeding
from .stats import CPU, SearchStats, criterion_used
from .subdivision import Subdivision
from .system import System


def grid_rect(tlo, thi, slo, shi):
    """The rectangle clipped to [0, 1]^2 and widened to a dyadic grid about a quarter of its size (so the
    Arb search can split its pieces exactly)."""
    out = []
    for lo, hi in ((tlo, thi), (slo, shi)):
        lo, hi = max(lo, 0.0), min(hi, 1.0)
        k = depth_of(max(hi - lo, 2.0 ** -60)) + 2
        g = 2.0 ** k
        lo, hi = math.floor(lo * g) / g, math.ceil(hi * g) / g
        out += [max(lo, 0.0), min(hi, 1.0)]
    return tuple(out)


class Search:
    """One search for the intersections of the curves ``a`` and ``b``: the shared state (the equations,
    the handled boxes, the cluster rectangles, the stats) and the phases working on it."""

    def __init__(self, a, b, tol: float, criterion: str, leaf_depth: int, max_depth: int,
                 backend: str | None = None):
        self.a, self.b = a, b
        self.backend = backend
        self.tol, self.leaf_depth, self.max_depth = tol, leaf_depth, max_depth
        self.stats = st = SearchStats(criterion=criterion, criterion_used={}, max_depth=max_depth)
        self.ia = CurveInfo(a, criterion, st)
        self.ib = CurveInfo(b, criterion, st)
        for key, info in (("a", self.ia), ("b", self.ib)):
            st.criterion_used[key] = criterion_used(criterion, info.criterion, info.n)
        self._system = None
        self.boxes: list[tuple[float, float, float, float]] = []  # inward float boxes, each fully handled
        self.rects: list[Rect] = []  # cluster rectangles
        self.cpu = CPU()
        can_eliminate = eliminable(self.ia.n, self.ib.n)
        self.seeding = Seeding(self, can_eliminate)
        self.proved = Proved(self)
        self.ends = Ends(self)
        self.elimination = Elimination(self, can_eliminate)
        self.subdivision = Subdivision(self)

    @property
    def system(self) -> System:
        """The equations in Arb (:mod:`.system`), built on first use (a float proof needs none)."""
        if self._system is None:
            self._system = System(self.a, self.b)
        return self._system

    # -- shared bookkeeping ---------------------------------------------------------------------------
    def excluded(self, p, q) -> bool:
        """The pair of pieces lies in a box already handled."""
        for t0, t1, s0, s1 in self.boxes:
            if t0 <= p.t0 and p.t1 <= t1 and s0 <= q.t0 and q.t1 <= s1:
                return True
        return False

    def point(self, t: arb, s: arb) -> tuple:
        """An enclosure of the common point of the ball box t x s (a's enclosure met with b's)."""
        pa, pb = self.system.a.point(t), self.system.b.point(s)
        out = []
        for u, v in zip(pa, pb):
            out.append(u.intersection(v) if u.overlaps(v) else u)
        return tuple(out)

    def rect(self, t0, t1, s0, s1, xlo, xhi, ylo, yhi, balls=None) -> None:
        self.rects.append(Rect(t0, t1, s0, s1, xlo, xhi, ylo, yhi, balls))

    def cluster_box(self, kt: arb, ks: arb) -> None:
        """A cluster rectangle from a ball box (clipped to [0, 1]^2)."""
        t0, t1 = max(0.0, float_down(kt)), min(1.0, float_up(kt))
        s0, s1 = max(0.0, float_down(ks)), min(1.0, float_up(ks))
        tb = kt if in01(kt) else arb(t0).union(arb(t1))
        sb = ks if in01(ks) else arb(s0).union(arb(s1))
        pt = self.point(tb, sb)
        self.rect(t0, t1, s0, s1, float_down(pt[0]), float_up(pt[0]), float_down(pt[1]), float_up(pt[1]),
                  (tb, sb) + tuple(pt))

    # -- the search ---------------------------------------------------------------------------------
    def run(self) -> IntersectionResult:
        """The search, once: the answer (the phases are released afterwards, so that no reference cycle
        keeps this search's data alive)."""
        try:
            return self._run()
        finally:
            self.seeding = self.proved = self.ends = self.elimination = self.subdivision = None

    def _run(self) -> IntersectionResult:
        t_start = time.perf_counter()
        st, ends, proved = self.stats, self.ends, self.proved
        out, failed, singular = self.seeding.rounds()
        # last resort: Arb on what is left, except where elimination will settle it
        failed = singular + [c for c in failed if c not in singular and not proved.certify_claim(c)]
        unresolved = list(out.stubborn) + [grid_rect(*c[2:]) for c in failed]
        for r in out.leftovers:
            self.rect(*r)
        if unresolved or out.leftovers:
            ends.coincidence  # needed: the regions left may hold coincident stretches
        # without the analysis no overlap of positive length exists: every region was pruned or lies in
        # a box proved to hold a single solution
        analysed = ends.analysed
        overlaps = analysed.overlaps if analysed is not None else []
        if analysed is not None:
            self.boxes += analysed.rects  # solutions there are all on the reported overlaps
        if unresolved:
            ends.certify_hits()
            left = []
            # settle each connected region at once when affordable (many rectangles: their hull)
            comps = components(unresolved) if len(unresolved) <= 64 else [unresolved]
            for comp in comps:
                box = (min(r[0] for r in comp), max(r[1] for r in comp), min(r[2] for r in comp),
                       max(r[3] for r in comp))
                if not self.elimination.rect(*box):
                    left += comp
            if left:
                self.subdivision.run(left)
        elif self.rects and any(wide(r, self.tol) for r in self.rects):
            st.truncated = True
        clusters = proved.promote(merge(self.rects)) if self.rects else []
        inters = proved.apart([c for c in clusters if c.status == CLUSTER])
        if len(inters) > 1:
            inters.sort(key=lambda x: (float(x.t.mid()), float(x.s.mid())))
        st.summarise(inters, len(overlaps), CLUSTER)
        st.seconds = time.perf_counter() - t_start
        st.cpu = dict(self.cpu.acc)
        return IntersectionResult(intersections=inters, overlaps=overlaps, complete=True, stats=st.to_dict())
