"""The certified search behind :func:`certify.intersect`.

1. The float filter (:mod:`.floatsearch`, in C when built) subdivides both curves in float64 with
   rigorous rounding-error bounds: pairs of pieces are pruned only when their float enclosures are
   certainly disjoint; flat pairs get a Newton seed and a tentative Krawczyk box (a *claim*).
2. Every claim is proved in Arb (:mod:`.krawczyk`, centred-form Jacobian). A proved box holds exactly one
   zero of F; its enclosure is classified against the domain (endpoint hits, computed exactly only when a
   box touches t or s in {0, 1}: :mod:`.endpoints`). Boxes too large to prove get up to two more float
   rounds with smaller boxes; what still fails is searched rigorously (step 4). When elimination is
   affordable (step 4), a failed claim at a near-singular float Jacobian (a tangency, zeros close
   together: no smaller box would be proved) goes to step 4 at once, and the float search stops at 256
   live pairs per level instead of 4096 (a tangency's pairs multiply); if the resultant filter then
   turns out unusable, the floats search on with the full budget.
3. Only when regions are left (float resolution reached, too many live pairs, failed proofs, leaf
   rectangles) is the exact overlap analysis run (:mod:`.overlap`); its parameter rectangles are then
   excluded (the float search is re-run once when the pair budget was hit).
4. Each connected region left is settled by local elimination when affordable (deg a * deg b <= 25:
   :mod:`.resultants`, Descartes' rule and root isolation inside the region only), else by the Arb
   subdivision (pieces as Arb balls, hull and fat-strip enclosures, Krawczyk on flat pairs, elimination on
   failed flat pairs and crowded levels), down to tol/4; what stays is merged into ``cluster`` boxes.
A region is dropped only by a rigorous argument (float enclosures with error bounds, Arb enclosures, a
Krawczyk box, an exact overlap range, exact root isolation), so every common point ends in a returned box
or overlap: the result is complete by construction. ``stats["cpu"]`` is the per-thread CPU time by phase.
"""
from __future__ import annotations

import math
import time
from math import inf as _INF, nextafter as _nextafter

from flint import arb, ctx, fmpq

from .clusters import Rect, components, merge
from .endpoints import UNKNOWN, end_hits, hit_in
from ..kernel.balls import endpoints
from .krawczyk import _inverse, arb_preconditioner, krawczyk, krawczyk_step
from .overlap import analyse
from .floats import float_curve
from .floatproof import ball_of, up as float_up
from .floatsearch import _jacobian as float_jacobian, pair_data, search as float_search
from .piece import CurveInfo, depth_of, down, up
from .resultants import MAX_DEGREE_PRODUCT, ROOT_PREC, ResultantFilter
from ..kernel.roots import unit_roots
from .result import CLUSTER, UNIQUE, Intersection, IntersectionResult, boxes_meet, float_hull, stable
from .system import System

FLOAT_ROUNDS = 3  # float searches (with smaller boxes each time) before failed boxes go to the Arb search
FLOAT_BOX = 2.0 ** -4  # a float-proved unique box is kept when at most tol * FLOAT_BOX wide (else Arb)
MAX_ALIVE = 1024  # pairs per level before the search stops and returns the region as clusters
ELIMINATE_PAIRS = 256  # the pairs of an Arb level with more live pairs than this are settled by elimination
ELIMINATE_FLOAT_ALIVE = 256  # the float search's pair budget per level when elimination is affordable
NEAR_SINGULAR = 1e-4  # a failed claim with |det J| <= this (|J00| + |J10|)(|J01| + |J11|) at its seed
_HIT_RADII = (2.0 ** -8, 2.0 ** -16, 2.0 ** -26, 2.0 ** -40)


class CPU:
    """Exclusive time by phase (the profile in ``stats["cpu"]``, seconds): time is charged to the innermost
    phase running. The clock is ``perf_counter`` (the per-thread CPU clock costs 25 us a reading on this
    kind of machine, more than some phases); benchmarks take per-thread CPU time around whole calls."""

    PHASES = ("float", "krawczyk", "exact", "arb_search")

    def __init__(self):
        self.acc = dict.fromkeys(self.PHASES, 0.0)
        self.stack: list[str] = []
        self.t = time.perf_counter()

    def enter(self, phase: str) -> None:
        now = time.perf_counter()
        if self.stack:
            self.acc[self.stack[-1]] += now - self.t
        self.stack.append(phase)
        self.t = now

    def leave(self) -> None:
        now = time.perf_counter()
        self.acc[self.stack.pop()] += now - self.t
        self.t = now


def _phase(name: str):
    def wrap(fn):
        def inner(self, *args, **kw):
            self.cpu.enter(name)
            try:
                return fn(self, *args, **kw)
            finally:
                self.cpu.leave()
        inner.__name__, inner.__doc__ = fn.__name__, fn.__doc__
        return inner
    return wrap


def _wide(r: Rect, tol: float) -> bool:
    if r.balls is not None:
        return bool(2 * r.balls[0].rad() > tol or 2 * r.balls[1].rad() > tol)
    return r.t1 - r.t0 > tol or r.s1 - r.s0 > tol


def _in01(x: arb) -> bool:
    return bool(x.lower() >= 0 and x.upper() <= 1)


def _out01(x: arb) -> bool:
    return bool(x.upper() < 0 or x.lower() > 1)


def _touching_floats(elo: float, ehi: float, flo: float, fhi: float) -> list:
    out = []
    if elo <= 0.0:
        out.append(("a", 0))
    if ehi >= 1.0:
        out.append(("a", 1))
    if flo <= 0.0:
        out.append(("b", 0))
    if fhi >= 1.0:
        out.append(("b", 1))
    return out


def _region(box: tuple, T: arb | None = None, S: arb | None = None, claim=None) -> tuple:
    """A box proved to hold exactly one zero: ``box``, inward floats inside it (empty when the box is below
    float resolution), and what gives its exact ends (:func:`_region_ends`): the balls T x S, or a float
    claim as :func:`.floatproof.prove` tests it."""
    return box, T, S, claim


def _region_ends(region: tuple) -> tuple:
    """The exact rational ends (t_lo, t_hi, s_lo, s_hi) of a :func:`_region`."""
    _box, T, S, claim = region
    if claim is None:
        return endpoints(T) + endpoints(S)
    t, s, tlo, thi, slo, shi = claim
    a1, a2 = t - tlo, thi - t
    rt = float_up(a1 if a1 > a2 else a2)
    a1, a2 = s - slo, shi - s
    rs = float_up(a1 if a1 > a2 else a2)
    t, s, rt, rs = (fmpq(*v.as_integer_ratio()) for v in (t, s, rt, rs))
    return t - rt, t + rt, s - rs, s + rs


def _holds(region: tuple, t: arb, s: arb, enc: tuple | None = None) -> bool:
    """The ball box t x s lies in the region (``enc``: floats around it, if known)."""
    b = region[0]
    if enc is None:
        enc = (down(t), up(t), down(s), up(s))
    if b[0] <= enc[0] and enc[1] <= b[1] and b[2] <= enc[2] and enc[3] <= b[3]:
        return True
    r = _region_ends(region)
    tl, th = endpoints(t)
    if tl < r[0] or th > r[1]:
        return False
    sl, sh = endpoints(s)
    return r[2] <= sl and sh <= r[3]


def _shrink(system, kt: arb, ks: arb) -> tuple[arb, arb]:
    """kt x ks intersected with its Krawczyk image (every zero of F in the box stays), the preconditioner
    from the Jacobian at the midpoint in Arb (no float inverse: the box may be far below float
    resolution). The box itself when no step can be made."""
    Y = arb_preconditioner(system, kt.mid(), ks.mid())
    if Y is None:
        return kt, ks
    step = krawczyk_step(system, kt, ks, Y)
    if step is None or not (kt.overlaps(step[1]) and ks.overlaps(step[2])):
        return kt, ks
    return kt.intersection(step[1]), ks.intersection(step[2])


_MAG = 1.0 + 2.0 ** -25
CLOSE = 2.0 ** -20  # root balls whose midpoints are closer than this are close roots


def _crowded(balls: list, others: list) -> bool:
    """Some ball of ``balls`` has a different ball of ``others`` within CLOSE of its midpoint."""
    for x in balls:
        for y in others:
            if y is not x and abs(float((x.mid() - y.mid()).mid())) < CLOSE:
                return True
    return False


def _isolated(p, lo: fmpq, hi: fmpq, bits: int) -> tuple | None:
    """(roots, precision): the real roots of p in [0, 1] that may lie in [lo, hi], as (ball, g): balls
    (python-flint's root isolation of the factors over Q, :func:`.roots.unit_roots`) at least 2^20 times
    narrower than g, a float below the distance to the nearest other root ball (inf for a single root); at
    a precision (from ``bits`` on) raised until so. None when some root stays undecided or the roots are
    closer than about 2^-(2^14)."""
    bits = max(bits, 2)
    while bits <= 1 << 14:
        with ctx.workprec(bits):
            roots, undecided = unit_roots(p)
        if undecided:
            return None
        ends = sorted((endpoints(z), z) for z, _q in roots)
        gaps = [math.inf] * len(ends)
        ok = True
        for k in range(len(ends) - 1):
            (xlo, xhi), (ylo, yhi) = ends[k][0], ends[k + 1][0]
            d = ylo - xhi
            if not d > 2 ** 20 * max(xhi - xlo, yhi - ylo):
                ok = False
                break
            g = math.nextafter(float(d), 0.0)
            gaps[k], gaps[k + 1] = min(gaps[k], g), g
        if ok and all(g > 0.0 for g in gaps):
            return [(z, g) for ((zlo, zhi), z), g in zip(ends, gaps) if zlo <= hi and lo <= zhi], bits
        bits *= 2
    return None


def _meeting(inters: list, hulls: list) -> tuple | None:
    """Two Intersections whose boxes meet (:func:`.result.boxes_meet`), or None; ``hulls``: floats around
    each (compared first, by a sweep in t)."""
    n = len(inters)
    if n <= 8:
        for j in range(n):
            hj = hulls[j]
            for k in range(j + 1, n):
                hk = hulls[k]
                if hj[0] <= hk[1] and hk[0] <= hj[1] and hj[2] <= hk[3] and hk[2] <= hj[3] and \
                        boxes_meet(inters[j], inters[k]):
                    return j, k
        return None
    order = sorted(range(n), key=lambda k: hulls[k][0])
    active: list[int] = []
    for k in order:
        hk = hulls[k]
        active = [j for j in active if hulls[j][1] >= hk[0]]
        for j in active:
            hj = hulls[j]
            if hj[2] <= hk[3] and hk[2] <= hj[3] and boxes_meet(inters[j], inters[k]):
                return j, k
        active.append(k)
    return None


def _point_in(t: arb, s: arb, box: tuple) -> bool:
    return bool(box[0] <= t.lower() and t.upper() <= box[1] and box[2] <= s.lower() and s.upper() <= box[3])


class Search:
    def __init__(self, a, b, tol: float, criterion: str, leaf_depth: int, max_depth: int,
                 backend: str | None = None):
        self.a, self.b = a, b
        self.backend = backend
        self.box_target = tol * 2.0 ** -30  # unique boxes tightened in Arb go to about this radius
        self.float_box = tol * FLOAT_BOX  # float-proved boxes at most this wide are kept as they are
        self.tol, self.leaf_depth, self.max_depth = tol, leaf_depth, max_depth
        self.stats = {
            "criterion": criterion,
            "criterion_used": {},
            "subdivisions": 0,
            "pieces_examined": 0,
            "pairs_examined": 0,
            "pairs_pruned": 0,
            "pairs_excluded": 0,
            "krawczyk_calls": 0,
            "krawczyk_proved": 0,
            "pairs_eliminated": 0,
            "endpoint_hits": 0,
            "depth_reached": 0,
            "max_depth": max_depth,
            "truncated": False,
        }
        self.ia = CurveInfo(a, criterion, self.stats)
        self.ib = CurveInfo(b, criterion, self.stats)
        for key, info in (("a", self.ia), ("b", self.ib)):
            used = info.criterion
            if used != criterion:
                used += f" (fallback: the paper has no bound for degree {info.n})"
            self.stats["criterion_used"][key] = used
        self.eliminable = self.ia.n * self.ib.n <= MAX_DEGREE_PRODUCT
        # elimination settles what the floats leave (tangencies, close zeros): stop the floats early
        self._max_alive = ELIMINATE_FLOAT_ALIVE if self.eliminable else None
        self._system = None
        # (intersection, its proved Krawczyk box X as inward floats, its enclosure as outward floats)
        self.unique: list[tuple[Intersection, tuple, tuple]] = []
        self.boxes: list[tuple[float, float, float, float]] = []  # inward float boxes, each fully handled
        self.rects: list[Rect] = []
        self.filter = None
        self.settled: set = set()
        self._hits = None
        self._ends: dict = {}
        self._coincidence = None
        self._pd = None
        self._scale_exp = 0
        self._pd_exponent = 0
        self._point_scale = None
        self.cpu = CPU()

    @property
    def system(self) -> System:
        """The equations in Arb (:mod:`.system`), built on first use (a float proof needs none)."""
        if self._system is None:
            self._system = System(self.a, self.b)
        return self._system

    # -- lazily computed exact analyses ----------------------------------------------------------------
    def _end_hits(self, key: tuple) -> tuple:
        """Exact hits at one end point (:func:`.endpoints.end_hits`), computed on first use."""
        got = self._ends.get(key)
        if got is None:
            self.cpu.enter("exact")
            try:
                got = self._ends[key] = end_hits(key[0], key[1], self.a, self.b, self.system.a, self.system.b)
            finally:
                self.cpu.leave()
        return got

    @staticmethod
    def _touching(T: arb, S: arb) -> list:
        """The end points a box may touch: ("a", 0) when T reaches t <= 0, and so on."""
        out = []
        if T.lower() <= 0:
            out.append(("a", 0))
        if T.upper() >= 1:
            out.append(("a", 1))
        if S.lower() <= 0:
            out.append(("b", 0))
        if S.upper() >= 1:
            out.append(("b", 1))
        return out

    @property
    def hits(self):
        """Every exact endpoint hit (:mod:`.endpoints`), computed on first use."""
        if self._hits is None:
            out, seen, complete = [], set(), True
            for key in (("a", 0), ("a", 1), ("b", 0), ("b", 1)):
                hs, ok = self._end_hits(key)
                complete &= ok
                for h in hs:
                    k = h.key()
                    if k not in seen:
                        seen.add(k)
                        out.append(h)
            self._hits = (out, complete)
            self.stats["endpoint_hits"] = len(out)
        return self._hits[0]

    @property
    def hits_complete(self) -> bool:
        self.hits
        return self._hits[1]

    @property
    def coincidence(self):
        """The exact overlap analysis (:mod:`.overlap`), computed on first use."""
        if self._coincidence is None:
            self.cpu.enter("exact")
            try:
                self._coincidence = analyse(self.system.a, self.system.b)
            finally:
                self.cpu.leave()
        return self._coincidence

    # -- bookkeeping ---------------------------------------------------------------------------------
    def _box(self, T: arb, S: arb) -> tuple[float, float, float, float]:
        return up(T.lower()), down(T.upper()), up(S.lower()), down(S.upper())

    def _excluded(self, p, q) -> bool:
        for t0, t1, s0, s1 in self.boxes:
            if t0 <= p.t0 and p.t1 <= t1 and s0 <= q.t0 and q.t1 <= s1:
                return True
        return False

    def _point(self, t: arb, s: arb) -> tuple:
        pa, pb = self.system.a.point(t), self.system.b.point(s)
        out = []
        for u, v in zip(pa, pb):
            out.append(u.intersection(v) if u.overlaps(v) else u)
        return tuple(out)

    def _rect(self, t0, t1, s0, s1, xlo, xhi, ylo, yhi, balls=None):
        self.rects.append(Rect(t0, t1, s0, s1, xlo, xhi, ylo, yhi, balls))

    def _cluster_box(self, kt: arb, ks: arb):
        """A cluster rectangle from a ball box (clipped to [0, 1]^2)."""
        t0, t1 = max(0.0, down(kt)), min(1.0, up(kt))
        s0, s1 = max(0.0, down(ks)), min(1.0, up(ks))
        tb = kt if _in01(kt) else arb(t0).union(arb(t1))
        sb = ks if _in01(ks) else arb(s0).union(arb(s1))
        pt = self._point(tb, sb)
        self._rect(t0, t1, s0, s1, down(pt[0]), up(pt[0]), down(pt[1]), up(pt[1]), (tb, sb) + tuple(pt))

    def _on_overlap(self, t: arb, s: arb) -> bool:
        """The box lies in the (closed) parameter rectangle of a reported overlap."""
        for o in self.coincidence.overlaps:
            (tl, th), (sl, sh) = o.t_interval(), o.s_interval()
            if tl.lower() <= t.lower() and t.upper() <= th.upper() and sl.lower() <= s.lower() \
                    and s.upper() <= sh.upper():
                return True
        return False

    # -- certification ------------------------------------------------------------------------------
    def _fit(self, T: arb, S: arb) -> tuple[arb, arb]:
        """The box T x S, with its parts beyond [0, 1] shrunk (by 1/16 steps, at last cut off) until both
        weights are certainly positive on it: F = 0 means a(t) = b(s) only where they are."""
        if self.system.weights_positive(T, S):
            return T, S
        return self._fit1(T, self.system.a), self._fit1(S, self.system.b)

    @staticmethod
    def _fit1(X: arb, polys) -> arb:
        if polys.polynomial or polys.weight(X) > 0:
            return X
        lo, hi = X.lower(), X.upper()
        zero, one = arb(0), arb(1)
        for k in range(5):
            f = arb(2) ** (-4 * (k + 1))
            a = lo if lo >= 0 else lo * f
            b = hi if hi <= 1 else one + (hi - one) * f
            Y = a.union(b)
            if k == 4:
                Y = (lo.max(zero)).union(hi.min(one))
            if polys.weight(Y) > 0:
                return Y
        return Y

    def _hit_in(self, T: arb, S: arb, region: tuple):
        """The exact endpoint hit in the proved ``region`` (within T x S), if any (only the end points the
        box touches are looked at)."""
        for key in self._touching(T, S):
            for h in self._end_hits(key)[0]:
                t, s = h.t, h.s
                if h.t_exact is not None and h.s_exact is not None:  # the point itself, not its ball
                    t, s = arb(h.t_exact), arb(h.s_exact)
                    if t.rad() != 0 or s.rad() != 0:
                        r = _region_ends(region)
                        if r[0] <= h.t_exact <= r[1] and r[2] <= h.s_exact <= r[3]:
                            return h
                        continue
                if _holds(region, t, s):
                    return h
        return None

    def _record(self, T: arb, S: arb, kt: arb, ks: arb, region: tuple | None = None) -> Intersection | None:
        """Krawczyk proved exactly one zero of F in ``region`` (default the ball box T x S), lying in kt x ks.
        Classify it against the domain [0, 1]^2 and the unique zeros already recorded; the new unique
        Intersection, if one is added."""
        self.stats["krawczyk_proved"] += 1
        box = self._box(T, S)
        if region is None:
            region = _region(box, T, S)
        hit = self._hit_in(T, S, region)
        if hit is not None:  # the zero is this exact endpoint hit
            kt = hit.t if hit.t_exact is not None and hit.t.rad() == 0 else hit.t.intersection(kt)
            ks = hit.s if hit.s_exact is not None and hit.s.rad() == 0 else hit.s.intersection(ks)
        elif not (_in01(kt) and _in01(ks)) and not (_out01(kt) or _out01(ks)):
            kt, ks = self._refine(kt, ks)
        self.boxes.append(box)
        if _out01(kt) or _out01(ks):
            return None  # the single zero of X lies outside the domain: X holds no intersection
        if not (_in01(kt) and _in01(ks)):
            self._cluster_box(kt, ks)  # the zero may or may not be inside the domain
            return None
        enc = float_hull(kt, ks)
        if not _holds(region, kt, ks, enc):  # an outward rounding left the proved box: return the box itself
            kt, ks, enc = T, S, None
        return self._add_unique(kt, ks, region, box, enc=enc)

    def _add_unique(self, kt: arb, ks: arb, region: tuple, box: tuple, point=None,
                    enc: tuple | None = None) -> Intersection | None:
        """Record the zero enclosed by kt x ks (``enc``: floats around it and around its pickled form,
        :func:`.result.float_hull`, if known), the only zero of the
        proved ``region``, unless it is one already recorded (its enclosure lies in the other's region, or
        the other's in this one). Enclosures that meet otherwise are tightened at a higher precision until
        they are apart or shown to be of one zero; if neither, both stay and the final check of the answer
        (:meth:`_apart`) merges them into a cluster."""
        if enc is None:
            enc = float_hull(kt, ks)
        for k, (ox, _obox, oenc, oregion) in enumerate(self.unique):
            if enc[1] < oenc[0] or oenc[1] < enc[0] or enc[3] < oenc[2] or oenc[3] < enc[2]:
                continue  # certainly two zeros
            if _holds(oregion, kt, ks, enc) or _holds(region, ox.t, ox.s, oenc):
                return None  # the same zero (each region holds only one)
            told = self._tell_apart(kt, ks, region, k)
            if told is None:
                return None
            if told is not False:
                kt, ks = told
                point = None
                enc = float_hull(kt, ks)
        x = Intersection(t=kt, s=ks, point=point if point is not None else self._point(kt, ks), status=UNIQUE)
        self.unique.append((x, box, enc, region))
        return x

    def _tell_apart(self, kt: arb, ks: arb, region: tuple, k: int):
        """Two proved zeros whose enclosures meet (the new kt x ks in ``region``, and unique[k]): each is
        tightened by Krawczyk steps (every zero of a box stays in K(box)) at rising precision. Returns the
        new enclosure when the two are apart (unique[k] tightened too), None when they are one zero, False
        when undecided."""
        ox, obox, _oenc, oregion = self.unique[k]
        okt, oks = ox.t, ox.s
        base = ctx.prec
        try:
            for scale in (2, 4, 8, 16, 32):
                with ctx.workprec(base * scale):
                    for _ in range(4):
                        kt, ks = _shrink(self.system, kt, ks)
                        okt, oks = _shrink(self.system, okt, oks)
                        if not (stable(kt).overlaps(stable(okt)) and stable(ks).overlaps(stable(oks))):
                            x = Intersection(t=okt, s=oks, point=self._point(okt, oks), status=UNIQUE)
                            self.unique[k] = (x, obox, float_hull(okt, oks), oregion)
                            return kt, ks
                        if _holds(oregion, kt, ks) or _holds(region, okt, oks):
                            return None
        finally:
            self.system.reset()
        return False

    def _take_proof(self, claim, proof) -> bool:
        """Use a float proof (:func:`.floatproof.prove`) of a claim: True when the claim box is settled
        (its single zero recorded, or shown to lie outside the domain); False when the proof failed."""
        if proof is None:
            return False
        self.stats["float_proved"] = self.stats.get("float_proved", 0) + 1
        t, s, tlo, thi, slo, shi = claim
        elo, ehi, flo, fhi = proof[:4]
        box = (tlo, thi, slo, shi)  # inside the proved box: its pairs were all dropped by the search
        region = (box, None, None, claim)  # the float Krawczyk test proved one zero in it (see _region)
        if elo > 0.0 and ehi < 1.0 and flo > 0.0 and fhi < 1.0:
            self.stats["krawczyk_proved"] += 1
            self.boxes.append(box)
            enc = (elo, ehi, flo, fhi)
            if ehi - elo > self.float_box or fhi - flo > self.float_box:
                return self._tighten(box, enc, region)
            (mt, rt), (ms, rs) = ball_of(elo, ehi), ball_of(flo, fhi)
            kt, ks = arb(mt, rt), arb(ms, rs)
            # floats around the balls (an Arb radius is the float rounded up to 30 bits) and their pickled
            # form (:func:`.result.float_hull`)
            wt, ws = rt * _MAG, rs * _MAG
            outer = (_nextafter(mt - wt, -_INF), _nextafter(mt + wt, _INF), _nextafter(ms - ws, -_INF),
                     _nextafter(ms + ws, _INF))
            if not _holds(region, kt, ks, outer):
                return self._tighten(box, enc, region)
            self._add_unique(kt, ks, region, box, self._float_point(proof), enc=outer)
            return True
        if ehi < 0.0 or elo > 1.0 or fhi < 0.0 or flo > 1.0:
            self.stats["krawczyk_proved"] += 1
            self.boxes.append(box)
            return True  # the zero of the box lies outside the domain
        # the zero may sit on the domain's boundary: an exact test at the end points the box touches,
        # inside the claim box (which lies in the proved box, so a hit there is its only zero)
        look = (max(elo, tlo), min(ehi, thi), max(flo, slo), min(fhi, shi))
        self.cpu.enter("exact")
        try:
            undecided = False
            for key in _touching_floats(elo, ehi, flo, fhi):
                h = hit_in(key[0], key[1], self.a, self.b, look, self.float_box)
                if h is UNKNOWN:
                    undecided = True
                elif h is not None:
                    self.stats["krawczyk_proved"] += 1
                    self.stats["endpoint_hits"] += 1
                    self.boxes.append(box)
                    P = self.a.points[-1 if h.t_exact == 1 else 0] if h.t_exact in (0, 1) and h.t.rad() == 0 \
                        else self.b.points[-1 if h.s_exact == 1 else 0]
                    self._add_unique(h.t, h.s, region, box, (arb(P[0]), arb(P[1])))
                    return True
        finally:
            self.cpu.leave()
        # no end point there (or undecided): the exact endpoint analysis and refinement in Arb decide
        self.cpu.enter("krawczyk")
        try:
            T, S = arb(tlo).union(arb(thi)), arb(slo).union(arb(shi))
            self._record(T, S, arb(elo).union(arb(ehi)), arb(flo).union(arb(fhi)), region)
        finally:
            self.cpu.leave()
        return True

    def _tighten(self, box: tuple, enc: tuple, region: tuple) -> bool:
        """A float-proved enclosure wider than wanted (small tol, or an ill-conditioned zero): tighten it
        in Arb (Krawczyk on the enclosure, which holds exactly the one zero of the proved ``region``)."""
        self.cpu.enter("krawczyk")
        try:
            T, S = arb(enc[0]).union(arb(enc[1])), arb(enc[2]).union(arb(enc[3]))
            self.stats["krawczyk_calls"] += 1
            res = krawczyk(self.system, T, S, target=self.box_target, precond=self._precond)
            if res is not None:  # T x S is proved to hold exactly one zero as well
                kt, ks = res.t, res.s
                enc = float_hull(kt, ks)
                if _holds(region, kt, ks, enc):
                    self._add_unique(kt, ks, region, box, enc=enc)
                else:
                    own = _region(self._box(T, S), T, S)
                    if not _holds(own, kt, ks, enc):
                        kt, ks, enc = T, S, None
                    self._add_unique(kt, ks, own, box, enc=enc)
            else:
                self._add_unique(T, S, region, box)
        finally:
            self.cpu.leave()
        return True

    def _float_point(self, proof) -> tuple:
        """The point enclosure from a float proof's balls of X, Y, W (scaled: x = X / W 2^e): per
        coordinate a's or b's (the narrower, judged in floats; either encloses the point)."""
        scale = self._point_scale
        if scale is None:
            e = self._pd_exponent
            scale = self._point_scale = arb(2.0 ** e) if -1000 < e < 1000 else arb(2) ** e
        out = []
        for k in (0, 2):
            best = None
            for p in (proof[4:10], proof[10:16]):
                m, r, wm, wr = p[k], p[k + 1], p[4], p[5]
                if wm > wr:
                    width = (r + abs(m) * wr / (wm - wr)) / (wm - wr)  # about the width of X / W
                    if best is None or width < best[0]:
                        best = (width, m, r, wm, wr)
            if best is None:  # cannot happen: proved boxes have positive weights
                raise AssertionError("a float proof without positive weights")
            _, m, r, wm, wr = best
            v = arb(m, r)
            if wr != 0.0 or wm != 1.0:
                v = v / arb(wm, wr)
            out.append(v * scale)
        return tuple(out)

    def _refine(self, kt: arb, ks: arb):
        """Shrink the enclosure of a zero that straddles the domain boundary, at higher precision."""
        if not all(self._end_hits(key)[1] for key in self._touching(kt, ks)):
            return kt, ks
        base = ctx.prec
        try:
            for scale in (2, 4, 8):
                with ctx.workprec(base * scale):
                    self.system.reset()
                    for _ in range(6):  # every zero in the box lies in K(box): intersect, no proof needed
                        step = krawczyk_step(self.system, kt, ks)
                        if step is None or not (kt.overlaps(step[1]) and ks.overlaps(step[2])):
                            break
                        kt, ks = kt.intersection(step[1]), ks.intersection(step[2])
                if (_in01(kt) and _in01(ks)) or _out01(kt) or _out01(ks):
                    break
        finally:
            self.system.reset()
        return kt, ks

    @_phase("krawczyk")
    def _certify_hits(self) -> None:
        for h in self.hits:
            if any(_point_in(h.t, h.s, box) for _, box, _, _ in self.unique):
                continue
            for r in _HIT_RADII:
                T, S = self._fit(h.t + arb(0, r), h.s + arb(0, r))
                self.stats["krawczyk_calls"] += 1
                res = krawczyk(self.system, T, S, precond=self._precond)
                if res is not None:
                    self._record(T, S, res.t, res.s)
                    break

    def _seed(self, p, q):
        """A Newton-refined float guess (t, s) for a pair of flat pieces, or None (near-singular)."""
        gp, gq = p.geo().strip_ready(), q.geo().strip_ready()
        ax, ay = float(gp.x0.mid()), float(gp.y0.mid())
        avx, avy = float(gp.vx.mid()), float(gp.vy.mid())
        bx, by = float(gq.x0.mid()), float(gq.y0.mid())
        bvx, bvy = float(gq.vx.mid()), float(gq.vy.mid())
        det = bvx * avy - avx * bvy
        u = v = 0.5
        if abs(det) > 1e-12 * math.hypot(avx, avy) * math.hypot(bvx, bvy):
            rx, ry = bx - ax, by - ay
            u = (bvx * ry - bvy * rx) / det
            v = (avx * ry - avy * rx) / det
            u, v = min(max(u, -0.5), 1.5), min(max(v, -0.5), 1.5)
        t, s = p.t0 + u * p.width, q.t0 + v * q.width
        et, es = 1e-14 + 1e-9 * p.width, 1e-14 + 1e-9 * q.width
        last = math.inf
        for k in range(10):
            f, j = self.system.fFJ(t, s)
            Y = _inverse(j)
            if Y is None:
                return None
            dt = Y[0] * f[0] + Y[1] * f[1]
            ds = Y[2] * f[0] + Y[3] * f[1]
            t, s = t - dt, s - ds
            if not (math.isfinite(t) and math.isfinite(s)):
                return None
            if abs(dt) <= et and abs(ds) <= es:
                break
            size = abs(dt) / p.width + abs(ds) / q.width
            if k >= 2 and size > 0.25 * last:
                return None  # linear convergence: likely a tangency, leave it to subdivision
            last = size
        else:
            return None
        if not (p.t0 - p.width <= t <= p.t1 + p.width and q.t0 - q.width <= s <= q.t1 + q.width):
            return None
        return t, s

    @staticmethod
    def _scale(polys, t: float, width: float) -> float:
        """Krawczyk box radius: the piece width, capped by a quarter of the weight's own scale W/|W'| (a
        rational parametrisation with very unequal weights moves fast where W is small)."""
        if polys.polynomial:
            return width
        _, _, w, _, _, dw = polys.fvalues(t)
        if dw and w > 0:
            return min(width, 0.25 * w / abs(dw))
        return width

    @_phase("krawczyk")
    def _try_certify(self, p, q) -> None:
        seed = self._seed(p, q)
        if seed is None:
            return
        t, s = seed
        for t0, t1, s0, s1 in self.boxes:
            if t0 <= t <= t1 and s0 <= s <= s1:
                return  # this zero is already handled
        rt, rs = self._scale(self.system.a, t, p.width), self._scale(self.system.b, s, q.width)
        for factor in (1.0, 0.0625):
            T, S = self._fit(arb(t, rt * factor), arb(s, rs * factor))
            self.stats["krawczyk_calls"] += 1
            res = krawczyk(self.system, T, S, precond=self._precond)
            if res is not None:
                self._record(T, S, res.t, res.s)
                return

    def _eliminate(self, p, q) -> bool:
        return self._eliminate_rect(p.t0, p.t1, q.t0, q.t1)

    @_phase("exact")
    def _eliminate_rect(self, t0: float, t1: float, s0: float, s1: float) -> bool:
        """Settle a stubborn rectangle exactly (:mod:`.resultants`): True when done. Every intersection in
        it has t among the root balls of Rt and s among those of Rs it contains; each such product box
        that may hold a zero (0 in F(box), Arb) is tested by Krawczyk, else returned as a (tiny) cluster."""
        if not self.eliminable:
            return False  # the resultants would be too costly (degree up to 2 n_a n_b, huge coefficients)
        f = self._resultant_filter()
        if not f.ok:
            return False
        cands = f.candidates(t0, t1, s0, s1)
        if cands is None:
            return False
        self.stats["pairs_eliminated"] += 1
        failed = []
        for rt, rs in cands:
            key = (id(rt), id(rs))
            if key in self.settled:
                continue
            self.settled.add(key)
            if self._on_overlap(rt, rs):
                continue  # covered by the overlap (e.g. its end points)
            if not self.system.weights_positive(rt, rs):
                self._cluster_box(rt, rs)
                continue
            f1, f2 = self.system.F(rt, rs)
            if not (f1.contains(0) and f2.contains(0)):
                continue  # no zero in this product of root balls
            for r in (2.0 ** -60, 2.0 ** -30):
                T, S = self._fit(rt + arb(0, r), rs + arb(0, r))
                self.stats["krawczyk_calls"] += 1
                res = krawczyk(self.system, T, S, precond=self._precond)
                if res is not None:
                    self._record(T, S, res.t, res.s)
                    break
            else:
                failed.append((rt, rs))
        if failed:
            self._cands = cands
            for rt, rs in self._close_roots(f, (t0, t1, s0, s1), failed):
                self._cluster_box(rt, rs)
        return True

    def _close_roots(self, f: ResultantFilter, rect: tuple, failed: list) -> list:
        """Products of root balls (rt, rs) where Krawczyk failed, next to other roots (closer than 2^-20):
        zeros closer than the fixed Krawczyk boxes, which the working precision cannot tell apart. The
        roots of Rt and Rs are isolated again until every ball is far narrower than its distance g to the
        next; each product that may hold a zero is settled by :meth:`_close_pair`. Returns the failed
        products it did not settle (for the caller's clusters)."""
        if f.rt is None:
            return failed
        breaks = {id(b) for _lo, _hi, b in f.t_breaks} | {id(b) for _lo, _hi, b in f.s_breaks}
        keep = [(rt, rs) for rt, rs in failed if id(rt) in breaks or id(rs) in breaks]  # zeros of G
        failed = [(rt, rs) for rt, rs in failed if id(rt) not in breaks and id(rs) not in breaks]
        ts0 = {id(rt): rt for rt, _ in failed}
        ss0 = {id(rs): rs for _, rs in failed}
        near = _crowded(list(ts0.values()), [rt for rt, _ in self._cands]) or \
            _crowded(list(ss0.values()), [rs for _, rs in self._cands])
        if not near:
            return keep + failed
        q = [fmpq(*x.as_integer_ratio()) for x in rect]
        self.stats["close_roots"] = self.stats.get("close_roots", 0) + 1
        bits_t = bits_s = f.prec
        self.system.centered = True
        try:
            for _level in range(4):  # narrower balls and more precision when Krawczyk still fails
                got_t, got_s = _isolated(f.rt, q[0], q[1], bits_t), _isolated(f.rs, q[2], q[3], bits_s)
                if got_t is None or got_s is None:
                    break
                (ts, bits_t), (ss, bits_s) = got_t, got_s
                left, done = [], set()
                for rt, rs in failed:
                    for t, gt in ts:
                        if not t.overlaps(rt):
                            continue
                        for s, gs in ss:
                            if s.overlaps(rs) and (id(t), id(s)) not in done:
                                done.add((id(t), id(s)))
                                if not self._close_pair(t, s, gt, gs, max(bits_t, bits_s)):
                                    left.append((t, s))
                if not left:
                    return keep
                failed = left
                bits_t, bits_s = 4 * bits_t, 4 * bits_s
        finally:
            self.system.centered = False
            self.system.reset()
        return keep + failed

    def _close_pair(self, t: arb, s: arb, gt: float, gs: float, ball_bits: int) -> bool:
        """Settle the product t x s of isolated root balls (gt, gs: their distances to the next roots, far
        above the balls' radii): no zero there (F in Arb, or the product's Krawczyk image misses it), or one
        zero proved by Krawczyk on the product inflated 16 or 256 times (a box far inside the gaps, where J
        varies little; the zero of the product lies in it), else on a box of radius g/64. The precision
        covers det J, as small as g^2 (three zeros within g), and the balls' own precision ``ball_bits``."""
        bits = int(-math.log2(min(gt, gs, 2.0 ** -30))) + 8
        base = max(ctx.prec, 3 * bits + 64, 2 * ball_bits + 64)
        for prec in (base, 2 * base):
            with ctx.workprec(prec):
                f1, f2 = self.system.F(t, s)
                if not (f1.contains(0) and f2.contains(0)):
                    return True  # no zero in this product
                mt, ms = arb(t.mid()), arb(s.mid())
                Y = arb_preconditioner(self.system, mt, ms)
                if Y is not None:
                    step = krawczyk_step(self.system, t, s, Y)
                    if step is not None and not (step[1].overlaps(t) and step[2].overlaps(s)):
                        return True  # every zero of the product lies in K(product), which misses it: none
                floor = arb(2) ** -ball_bits  # an exact (rational) root has a ball of radius 0
                radii = [(arb(t.rad()).max(floor) * k, arb(s.rad()).max(floor) * k) for k in (16, 256)]
                radii.append((arb(min(gt, 2.0 ** -30) / 64), arb(min(gs, 2.0 ** -30) / 64)))
                for rt, rs in radii:
                    T, S = mt + arb(0, rt), ms + arb(0, rs)
                    if not (T.contains(t) and S.contains(s)):
                        continue
                    if Y is None:
                        break
                    self.stats["krawczyk_calls"] += 1
                    res = krawczyk(self.system, T, S, precond=lambda _t, _s: Y)
                    if res is not None:
                        self._record(T, S, res.t, res.s)
                        return True
        return False

    def _resultant_filter(self) -> ResultantFilter:
        if self.filter is None:
            prec = max(ROOT_PREC, math.ceil(-math.log2(self.tol)) + 40)
            self.filter = ResultantFilter(self.coincidence, prec)
            self.stats["resultant_filter"] = self.filter.ok
        return self.filter

    def _near_singular(self, claim) -> bool:
        """A failed claim at a (nearly) singular Jacobian: a tangency or zeros close together, which
        smaller float boxes or Arb Krawczyk would not prove (only a choice of method, not a verdict)."""
        a, b, c, d = float_jacobian(self._pd.bern, claim[0], claim[1])
        return not abs(a * d - b * c) > NEAR_SINGULAR * (abs(a) + abs(c)) * (abs(b) + abs(d))

    # -- the search ---------------------------------------------------------------------------------
    def _leftover(self, p, q) -> None:
        gp, gq = p.geo(), q.geo()
        self._rect(p.t0, p.t1, q.t0, q.t1, max(gp.xlo, gq.xlo), min(gp.xhi, gq.xhi),
                   max(gp.ylo, gq.ylo), min(gp.yhi, gq.yhi))

    def _disjoint(self, p, q) -> bool:
        gp, gq = p.geo(), q.geo()
        if gp.xhi < gq.xlo or gq.xhi < gp.xlo or gp.yhi < gq.ylo or gq.yhi < gp.ylo:
            return True
        return gp.beyond(gq) or gq.beyond(gp)

    @_phase("arb_search")
    def _subdivide(self, rects) -> None:
        """The Arb search, from the parameter rectangles ``rects`` (t0, t1, s0, s1) (dyadic floats)."""
        st = self.stats
        level = [(self.ia.piece(t0, t1), self.ib.piece(s0, s1)) for t0, t1, s0, s1 in rects]
        leaf_w, cap = 2.0 ** -self.leaf_depth, self.max_depth
        while level:
            nxt, split = [], []
            crowded = len(level) > ELIMINATE_PAIRS
            for p, q in level:
                st["pairs_examined"] += 1
                if self._excluded(p, q):
                    st["pairs_excluded"] += 1
                    continue
                if self._disjoint(p, q):
                    st["pairs_pruned"] += 1
                    continue
                failed = False
                if p._geo.strip_ready().flat and q._geo.strip_ready().flat:
                    self._try_certify(p, q)
                    if self._excluded(p, q):
                        st["pairs_excluded"] += 1
                        continue
                    failed = True  # a flat pair without a certificate: a tangency, a cluster of zeros
                if (crowded or failed) and self._eliminate(p, q):
                    continue
                st["depth_reached"] = max(st["depth_reached"], p.depth, q.depth)
                kp = p.children() if p.width > leaf_w and p.depth < cap else None
                kq = q.children() if q.width > leaf_w and q.depth < cap else None
                if kp is None and kq is None:
                    self._leftover(p, q)
                    continue
                split.append((p, q))
                kp = kp or (p,)
                kq = kq or (q,)
                nxt.extend((x, y) for x in kp for y in kq)
            if len(nxt) > MAX_ALIVE:  # too many live pairs (e.g. a high-order tangency): stop here
                st["truncated"] = True
                for p, q in split:
                    if not self._excluded(p, q):
                        self._leftover(p, q)
                break
            level = nxt
        if any(_wide(r, self.tol) for r in self.rects):
            st["truncated"] = True  # max_depth, the pair budget or float resolution stopped the work

    @_phase("krawczyk")
    def _promote(self, clusters: list) -> list:
        """Try Krawczyk once more on each cluster box (inflated): a near-tangent but transversal crossing
        is often provable there although the float Newton seed could not converge. A cluster is replaced
        only when the proved box contains it (so it holds exactly the one zero found)."""
        out = []
        for c in clusters:
            done = False
            for grow in (2.0, 1.25):
                T = arb(c.t.mid(), float(c.t.rad()) * grow + 2.0 ** -1000)
                S = arb(c.s.mid(), float(c.s.rad()) * grow + 2.0 ** -1000)
                self.stats["krawczyk_calls"] += 1
                res = krawczyk(self.system, T, S, precond=self._precond)
                if res is None or not (T.contains(c.t) and S.contains(c.s)):
                    continue
                self.rects = []
                got = self._record(T, S, res.t, res.s)
                if self.rects:  # still undecided at the domain boundary
                    break
                done = True
                if got is not None:
                    out.append(got)
                break
            if not done:
                out.append(c)
        return out

    def _apart(self, clusters: list) -> list:
        """The unique boxes and ``clusters``, no two meeting as they are or as rebuilt from a pickle (each
        zero then lies in one box only, and a unique box holds no zero of another box): a cluster inside a
        unique box's proved region is dropped (its zeros are that one zero); other boxes that meet are
        merged into a cluster holding both. Boxes are compared in floats first (:func:`.result.float_hull`)."""
        uniq = self.unique
        inters = [u[0] for u in uniq] + clusters
        if len(inters) < 2:
            return inters
        hulls = [u[2] for u in uniq] + [float_hull(c.t, c.s) for c in clusters]
        while True:
            pair = _meeting(inters, hulls)
            if pair is None:
                return inters
            x, y = inters[pair[0]], inters[pair[1]]
            regions = {id(u): region for u, _box, _enc, region in self.unique}
            keep = None
            for u, c in ((x, y), (y, x)):
                if u.status == UNIQUE and c.status == CLUSTER and _holds(regions[id(u)], c.t, c.s):
                    keep = u
            if keep is None:
                point = tuple(p.union(q) for p, q in zip(x.point, y.point))
                keep = Intersection(t=x.t.union(y.t), s=x.s.union(y.s), point=point, status=CLUSTER)
                self.stats["merged"] = self.stats.get("merged", 0) + 1
            rest = [k for k in range(len(inters)) if k not in pair]
            inters = [inters[k] for k in rest] + [keep]
            hulls = [hulls[k] for k in rest] + [float_hull(keep.t, keep.s)]

    # -- the fast path: float filter, then Arb certificates -----------------------------------------
    def _precond(self, t: float, s: float):
        """Krawczyk's preconditioner from the scaled float data of the pair (no overflow whatever the
        coordinates): the inverse of the scaled Jacobian, rescaled exactly in Arb."""
        if self._pd is None:
            self._float_data()
        Y = _inverse(float_jacobian(self._pd.bern, t, s))
        if Y is None or not all(math.isfinite(v) for v in Y):
            return None
        c = arb(2) ** -self._scale_exp  # J = J_scaled 2^k, so J^-1 = J_scaled^-1 2^-k
        return tuple(arb(v) * c for v in Y)

    def _float_data(self, exclude=(), claim_scale: float = 1.0):
        fa, fb = float_curve(self.a), float_curve(self.b)
        pd = pair_data(fa, fb, self.ia.criterion, self.ib.criterion, 2.0 ** -self.leaf_depth, self.max_depth,
                       exclude, claim_scale)
        if self._pd is None:
            self._pd = pd
            self._pd_exponent = max(fa.e, fb.e)  # points are scaled by 2^-e
            self._scale_exp = max(fa.e, fb.e) + fa.f + fb.f  # F_scaled = F 2^-k, k = e + f_a + f_b
        return pd

    @_phase("float")
    def _float_search(self, exclude=(), claim_scale: float = 1.0):
        pd = self._float_data(exclude, claim_scale)
        out = float_search(pd, self.backend, prove=True, max_alive=self._max_alive)
        if out.budget:
            self.stats["float_budget_hit"] = self.stats.get("float_budget_hit", 0) + 1
        for k, v in out.stats.items():
            self.stats[k] = self.stats.get(k, 0) + v
        return out

    @_phase("krawczyk")
    def _certify_claim(self, claim) -> bool:
        """Prove a claim of the float search (a Krawczyk box) in Arb. True when the whole claim box is
        settled (proved: its single zero is recorded, or it holds none in the domain)."""
        t, s, tlo, thi, slo, shi = claim
        T, S = self._fit(arb(tlo).union(arb(thi)), arb(slo).union(arb(shi)))
        self.stats["krawczyk_calls"] += 1
        res = krawczyk(self.system, T, S, target=self.box_target, seed=(t, s), precond=self._precond)
        if res is not None:
            self._record(T, S, res.t, res.s)
            return True
        rt, rs = (thi - tlo) / 32, (shi - slo) / 32  # a box 16 times smaller around the seed
        T, S = self._fit(arb(t, rt), arb(s, rs))
        self.stats["krawczyk_calls"] += 1
        res = krawczyk(self.system, T, S, target=self.box_target, seed=(t, s), precond=self._precond)
        if res is not None:
            self._record(T, S, res.t, res.s)
        return False

    @staticmethod
    def _grid_rect(tlo, thi, slo, shi):
        """The rectangle clipped to [0, 1]^2 and widened to a dyadic grid about a quarter of its size
        (so the Arb search can split its pieces exactly)."""
        out = []
        for lo, hi in ((tlo, thi), (slo, shi)):
            lo, hi = max(lo, 0.0), min(hi, 1.0)
            k = depth_of(max(hi - lo, 2.0 ** -60)) + 2
            g = 2.0 ** k
            lo, hi = math.floor(lo * g) / g, math.ceil(hi * g) / g
            out += [max(lo, 0.0), min(hi, 1.0)]
        return tuple(out)

    def run(self) -> IntersectionResult:
        t_start = time.perf_counter()
        out = self._float_search()
        if out.budget or out.stubborn:
            # many live pairs: coincident stretches are the usual cause; know them, then search again
            # with their parameter rectangles excluded (exact, cheap: a gcd)
            if self.coincidence.rects:
                out = self._float_search(self.coincidence.rects)
                self.stats["float_rerun"] = True
            if out.budget and self._max_alive is not None and not self._resultant_filter().ok:
                # the small budget counted on elimination, which cannot be used here: on in floats
                self._max_alive = None
                out = self._float_search(self.coincidence.rects)
                self.stats["float_rerun"] = True
        failed, singular = [], []
        for rnd in range(FLOAT_ROUNDS):
            # every claim was proved (or not) in float64 ball arithmetic by the search itself
            failed = [c for c, pr in zip(out.claims, out.proofs) if not self._take_proof(c, pr)]
            if not failed:
                break
            # a tangency or close zeros: elimination settles them, smaller boxes would not
            singular = [c for c in failed if self._near_singular(c)] if self.eliminable else []
            if singular or rnd == FLOAT_ROUNDS - 1:
                break
            # some boxes were too large to prove: search again in floats, with every proved box (and
            # overlap) excluded and smaller boxes (cheap; the Arb search would be costly)
            self.stats["float_rounds"] = rnd + 2
            self.rects = []
            excl = list(self.boxes) + (self._coincidence.rects if self._coincidence is not None else [])
            out = self._float_search(excl, 0.125 ** (rnd + 1))
        self.stats["near_singular"] = len(singular)
        # last resort: Arb on what is left, except where elimination will settle it
        failed = singular + [c for c in failed if c not in singular and not self._certify_claim(c)]
        unresolved = list(out.stubborn) + [self._grid_rect(*c[2:]) for c in failed]
        for r in out.leftovers:
            self._rect(*r)
        if unresolved or out.leftovers:
            self.coincidence  # needed: the regions left may hold coincident stretches
        # without the analysis no overlap of positive length exists: every region was pruned or lies in
        # a box proved to hold a single solution
        overlaps = self._coincidence.overlaps if self._coincidence is not None else []
        if self._coincidence is not None:
            self.boxes += self._coincidence.rects  # solutions there are all on the reported overlaps
        if unresolved:
            self._certify_hits()
            left = []
            # settle each connected region at once when affordable (many rectangles: their hull)
            comps = components(unresolved) if len(unresolved) <= 64 else [unresolved]
            for comp in comps:
                box = (min(r[0] for r in comp), max(r[1] for r in comp), min(r[2] for r in comp),
                       max(r[3] for r in comp))
                if not self._eliminate_rect(*box):
                    left += comp
            if left:
                self._subdivide(left)
        elif self.rects and any(_wide(r, self.tol) for r in self.rects):
            self.stats["truncated"] = True
        clusters = self._promote(merge(self.rects)) if self.rects else []
        inters = self._apart([c for c in clusters if c.status == CLUSTER])
        if len(inters) > 1:
            inters.sort(key=lambda x: (float(x.t.mid()), float(x.s.mid())))
        n_clusters = sum(1 for x in inters if x.status == CLUSTER)
        self.stats["unique"] = len(inters) - n_clusters
        self.stats["clusters"] = n_clusters
        self.stats["overlaps"] = len(overlaps)
        # what was reached: the widest cluster box (parameter width), <= tol unless stats["truncated"]
        self.stats["widest_cluster"] = max((float(2 * max(x.t.rad(), x.s.rad())) for x in inters
                                            if x.status == CLUSTER), default=0.0) if n_clusters else 0.0
        self.stats["seconds"] = time.perf_counter() - t_start
        self.stats["cpu"] = dict(self.cpu.acc)
        return IntersectionResult(intersections=inters, overlaps=overlaps, complete=True, stats=self.stats)
