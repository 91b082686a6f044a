"""Proved boxes: Krawczyk certificates (float64 proofs of the float search, Arb proofs), their tightening,
and the bookkeeping that keeps every zero in one unique box.

A box enters :attr:`Proved.unique` only when a Krawczyk test proved that it holds exactly one zero of F
(:mod:`.floatproof` in float64 ball arithmetic, or :mod:`.krawczyk` in Arb) and the zero lies certainly in
[0, 1]^2 (else it is an exact endpoint hit, a cluster box across the boundary, or no intersection). Two
recorded enclosures that meet (found through a grid index of the enclosures, :mod:`.boxindex`, not by a
scan of all) are tightened until apart or shown to be of one zero; :meth:`Proved.apart` merges what is still
undecided into clusters, so no two returned boxes meet (also as rebuilt from a pickle).
"""
from __future__ import annotations

from math import inf as _INF, nextafter as _nextafter

from flint import arb, ctx

from ..kernel.balls import float_ball, float_down, float_up
from ..kernel.fp import ball_of
from .boxindex import BoxIndex
from .endpoints import UNKNOWN, hit_in
from .krawczyk import arb_preconditioner, krawczyk, krawczyk_step
from .regions import holds, in01, out01, region, touching, touching_floats
from .result import CLUSTER, UNIQUE, Intersection, boxes_meet, float_hull, stable
from .stats import phase

FLOAT_BOX = 2.0 ** -4  # a float-proved unique box is kept when at most tol * FLOAT_BOX wide (else Arb)
_MAG = 1.0 + 2.0 ** -25  # a float ball's radius is the float radius rounded up to 29 bits: at most this factor
_UNSET = object()


def shrink(system, kt: arb, ks: arb) -> tuple[arb, arb]:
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


def meeting(inters: list, hulls: list) -> tuple | None:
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


def fit1(X: arb, polys) -> arb:
    """X with its parts beyond [0, 1] shrunk (by 1/16 steps, at last cut off) until the weight is certainly
    positive on it (or the last try)."""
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


def float_balls(proof) -> tuple:
    """The Arb balls kt, ks of a float proof's enclosure (:func:`.floatproof.prove`: its first four floats; as
    :func:`certify.kernel.balls.float_ball`, which a pickle rebuilds exactly) and floats around them (their
    radii are the float radii rounded up to 29 bits; :func:`.result.float_hull`)."""
    (mt, rt), (ms, rs), outer = float_enclosure(proof)
    return float_ball(mt, rt), float_ball(ms, rs), outer


def float_enclosure(proof) -> tuple:
    """((mt, rt), (ms, rs), outer): the float balls of :func:`float_balls` and the floats around them."""
    elo, ehi, flo, fhi = proof[:4]
    (mt, rt), (ms, rs) = ball_of(elo, ehi), ball_of(flo, fhi)
    wt, ws = rt * _MAG, rs * _MAG
    outer = (_nextafter(mt - wt, -_INF), _nextafter(mt + wt, _INF), _nextafter(ms - ws, -_INF),
             _nextafter(ms + ws, _INF))
    return (mt, rt), (ms, rs), outer


def point_scale(e: int) -> arb | None:
    """2^e as an Arb number (points of the float data are the curves' scaled by 2^-e); None for e = 0 (Arb's
    product with an exact 1 would widen a radius by its last bit)."""
    if e == 0:
        return None
    return arb(2.0 ** e) if -1000 < e < 1000 else arb(2) ** e


def float_point(proof, scale: arb | None) -> tuple:
    """The point enclosure from a float proof's balls of X, Y, W (scaled: x = X / W 2^e, ``scale`` = 2^e, None
    for 1): per coordinate a's or b's (the narrower, judged in floats; either encloses the point)."""
    out = []
    for m, r, wm, wr in point_floats(proof):
        v = float_ball(m, r)
        if wr != 0.0 or wm != 1.0:
            v = v / arb(wm, wr)
        out.append(v if scale is None else v * scale)
    return tuple(out)


def point_floats(proof) -> tuple:
    """Per coordinate the balls (m, r) of X and (wm, wr) of W that :func:`float_point` divides: a's or b's, the
    narrower judged in floats."""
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
        out.append(best[1:])
    return tuple(out)


class Proved:
    """The proved boxes of one search (``search``: the :class:`.search.Search` they belong to)."""

    def __init__(self, search):
        self.s = search
        self.cpu = search.cpu
        self.stats = search.stats
        self.box_target = search.tol * 2.0 ** -30  # unique boxes tightened in Arb go to about this radius
        self.float_box = search.tol * FLOAT_BOX
        # (intersection, its proved Krawczyk box as inward floats, its enclosure as outward floats, its region)
        self.unique: list[tuple[Intersection, tuple, tuple, tuple]] = []
        self.index = BoxIndex()  # the enclosures of :attr:`unique` (key: position)
        self._point_scale = _UNSET

    # -- Krawczyk boxes ---------------------------------------------------------------------------------
    @staticmethod
    def box(T: arb, S: arb) -> tuple[float, float, float, float]:
        """Inward floats inside the ball box T x S."""
        return float_up(T.lower()), float_down(T.upper()), float_up(S.lower()), float_down(S.upper())

    def fit(self, T: arb, S: arb) -> tuple[arb, arb]:
        """The box T x S, with its parts beyond [0, 1] shrunk (by 1/16 steps, at last cut off) until both
        weights are certainly positive on it: F = 0 means a(t) = b(s) only where they are."""
        system = self.s.system
        if system.weights_positive(T, S):
            return T, S
        return fit1(T, system.a), fit1(S, system.b)

    def try_box(self, T: arb, S: arb, **kw) -> bool:
        """Krawczyk in Arb on T x S (``kw``: :func:`.krawczyk.krawczyk`'s options); the zero recorded when
        proved."""
        self.stats.krawczyk_calls += 1
        res = krawczyk(self.s.system, T, S, precond=self.s.seeding.precond, **kw)
        if res is None:
            return False
        self.record(T, S, res.t, res.s)
        return True

    @phase("krawczyk")
    def certify_claim(self, claim) -> bool:
        """Prove a claim of the float search (a Krawczyk box) in Arb. True when the whole claim box is
        settled (proved: its single zero is recorded, or it holds none in the domain)."""
        t, s, tlo, thi, slo, shi = claim
        T, S = self.fit(arb(tlo).union(arb(thi)), arb(slo).union(arb(shi)))
        if self.try_box(T, S, target=self.box_target, seed=(t, s)):
            return True
        rt, rs = (thi - tlo) / 32, (shi - slo) / 32  # a box 16 times smaller around the seed
        T, S = self.fit(arb(t, rt), arb(s, rs))
        self.try_box(T, S, target=self.box_target, seed=(t, s))
        return False

    # -- recording a proved zero ----------------------------------------------------------------------
    def record(self, T: arb, S: arb, kt: arb, ks: arb, reg: tuple | None = None) -> Intersection | None:
        """Krawczyk proved exactly one zero of F in ``reg`` (default the ball box T x S), lying in kt x ks.
        Classify it against the domain [0, 1]^2 and the unique zeros already recorded; the new unique
        Intersection, if one is added."""
        self.stats.krawczyk_proved += 1
        box = self.box(T, S)
        if reg is None:
            reg = region(box, T, S)
        hit = self.s.ends.hit_in(T, S, reg)
        if hit is not None:  # the zero is this exact endpoint hit
            kt = hit.t if hit.t_exact is not None and hit.t.rad() == 0 else hit.t.intersection(kt)
            ks = hit.s if hit.s_exact is not None and hit.s.rad() == 0 else hit.s.intersection(ks)
        elif not (in01(kt) and in01(ks)) and not (out01(kt) or out01(ks)):
            kt, ks = self.refine(kt, ks)
        self.s.boxes.append(box)
        if out01(kt) or out01(ks):
            return None  # the single zero of X lies outside the domain: X holds no intersection
        if not (in01(kt) and in01(ks)):
            self.s.cluster_box(kt, ks)  # the zero may or may not be inside the domain
            return None
        enc = float_hull(kt, ks)
        if not holds(reg, kt, ks, enc):  # an outward rounding left the proved box: return the box itself
            kt, ks, enc = T, S, None
        return self.add_unique(kt, ks, reg, box, enc=enc)

    def add_unique(self, kt: arb, ks: arb, reg: tuple, box: tuple, point=None,
                   enc: tuple | None = None) -> Intersection | None:
        """Record the zero enclosed by kt x ks (``enc``: floats around it and around its pickled form,
        :func:`.result.float_hull`, if known), the only zero of the proved region ``reg``, unless it is one
        already recorded (its enclosure lies in the other's region, or the other's in this one). Enclosures
        that meet otherwise are tightened at a higher precision until they are apart or shown to be of one
        zero; if neither, both stay and the final check of the answer (:meth:`apart`) merges them into a
        cluster."""
        if enc is None:
            enc = float_hull(kt, ks)
        done = -1  # the recorded zeros are compared in order; those not near enc (:attr:`index`) are apart
        again = True
        while again:
            again = False
            for k in self.index.near(enc):
                if k <= done:
                    continue
                done = k
                ox, _obox, oenc, oregion = self.unique[k]
                if enc[1] < oenc[0] or oenc[1] < enc[0] or enc[3] < oenc[2] or oenc[3] < enc[2]:
                    continue  # certainly two zeros
                if holds(oregion, kt, ks, enc) or holds(reg, ox.t, ox.s, oenc):
                    return None  # the same zero (each region holds only one)
                told = self.tell_apart(kt, ks, reg, k)
                if told is None:
                    return None
                if told is not False:
                    kt, ks = told
                    point = None
                    enc = float_hull(kt, ks)
                    again = True  # the later zeros near the new enclosure
                    break
        x = Intersection(t=kt, s=ks, point=point if point is not None else self.s.point(kt, ks), status=UNIQUE)
        self.index.add(len(self.unique), enc)
        self.unique.append((x, box, enc, reg))
        return x

    def tell_apart(self, kt: arb, ks: arb, reg: tuple, k: int):
        """Two proved zeros whose enclosures meet (the new kt x ks in ``reg``, and unique[k]): each is
        tightened by Krawczyk steps (every zero of a box stays in K(box)) at rising precision. Returns the
        new enclosure when the two are apart (unique[k] tightened too), None when they are one zero, False
        when undecided."""
        ox, obox, _oenc, oregion = self.unique[k]
        okt, oks = ox.t, ox.s
        system = self.s.system
        base = ctx.prec
        for scale in (2, 4, 8, 16, 32):
            with ctx.workprec(base * scale):
                for _ in range(4):
                    kt, ks = shrink(system, kt, ks)
                    okt, oks = shrink(system, okt, oks)
                    if not (stable(kt).overlaps(stable(okt)) and stable(ks).overlaps(stable(oks))):
                        x = Intersection(t=okt, s=oks, point=self.s.point(okt, oks), status=UNIQUE)
                        self.unique[k] = (x, obox, float_hull(okt, oks), oregion)
                        self.index.add(k, self.unique[k][2])
                        return kt, ks
                    if holds(oregion, kt, ks) or holds(reg, okt, oks):
                        return None
        return False

    def refine(self, kt: arb, ks: arb):
        """Shrink the enclosure of a zero that straddles the domain boundary, at higher precision."""
        ends = self.s.ends
        if not all(ends.end_hits(key)[1] for key in touching(kt, ks)):
            return kt, ks
        system = self.s.system
        base = ctx.prec
        for scale in (2, 4, 8):
            with ctx.workprec(base * scale):
                for _ in range(6):  # every zero in the box lies in K(box): intersect, no proof needed
                    step = krawczyk_step(system, kt, ks)
                    if step is None or not (kt.overlaps(step[1]) and ks.overlaps(step[2])):
                        break
                    kt, ks = kt.intersection(step[1]), ks.intersection(step[2])
            if (in01(kt) and in01(ks)) or out01(kt) or out01(ks):
                break
        return kt, ks

    # -- float proofs ---------------------------------------------------------------------------------
    def take_proof(self, claim, proof) -> bool:
        """Use a float proof (:func:`.floatproof.prove`) of a claim: True when the claim box is settled
        (its single zero recorded, or shown to lie outside the domain); False when the proof failed."""
        if proof is None:
            return False
        st = self.stats
        st.bump("float_proved")
        t, s, tlo, thi, slo, shi = claim
        elo, ehi, flo, fhi = proof[:4]
        box = (tlo, thi, slo, shi)  # inside the proved box: its pairs were all dropped by the search
        reg = (box, None, None, claim)  # the float Krawczyk test proved one zero in it (see regions.region)
        if elo > 0.0 and ehi < 1.0 and flo > 0.0 and fhi < 1.0:
            st.krawczyk_proved += 1
            self.s.boxes.append(box)
            enc = (elo, ehi, flo, fhi)
            if ehi - elo > self.float_box or fhi - flo > self.float_box:
                return self.tighten(box, enc, reg)
            kt, ks, outer = float_balls(proof)
            if not holds(reg, kt, ks, outer):
                return self.tighten(box, enc, reg)
            self.add_unique(kt, ks, reg, box, self.float_point(proof), enc=outer)
            return True
        if ehi < 0.0 or elo > 1.0 or fhi < 0.0 or flo > 1.0:
            st.krawczyk_proved += 1
            self.s.boxes.append(box)
            return True  # the zero of the box lies outside the domain
        # the zero may sit on the domain's boundary: an exact test at the end points the box touches,
        # inside the claim box (which lies in the proved box, so a hit there is its only zero)
        look = (max(elo, tlo), min(ehi, thi), max(flo, slo), min(fhi, shi))
        a, b = self.s.a, self.s.b
        self.cpu.enter("exact")
        try:
            for key in touching_floats(elo, ehi, flo, fhi):
                h = hit_in(key[0], key[1], a, b, look, self.float_box)
                if h is not UNKNOWN and h is not None:
                    st.krawczyk_proved += 1
                    st.endpoint_hits += 1
                    self.s.boxes.append(box)
                    P = a.points[-1 if h.t_exact == 1 else 0] if h.t_exact in (0, 1) and h.t.rad() == 0 \
                        else b.points[-1 if h.s_exact == 1 else 0]
                    self.add_unique(h.t, h.s, reg, box, (arb(P[0]), arb(P[1])))
                    return True
        finally:
            self.cpu.leave()
        # no end point there (or undecided): the exact endpoint analysis and refinement in Arb decide
        self.cpu.enter("krawczyk")
        try:
            T, S = arb(tlo).union(arb(thi)), arb(slo).union(arb(shi))
            self.record(T, S, arb(elo).union(arb(ehi)), arb(flo).union(arb(fhi)), reg)
        finally:
            self.cpu.leave()
        return True

    def tighten(self, box: tuple, enc: tuple, reg: tuple) -> bool:
        """A float-proved enclosure wider than wanted (small tol, or an ill-conditioned zero): tighten it
        in Arb (Krawczyk on the enclosure, which holds exactly the one zero of the proved region ``reg``)."""
        self.cpu.enter("krawczyk")
        try:
            T, S = arb(enc[0]).union(arb(enc[1])), arb(enc[2]).union(arb(enc[3]))
            self.stats.krawczyk_calls += 1
            res = krawczyk(self.s.system, T, S, target=self.box_target, precond=self.s.seeding.precond)
            if res is not None:  # T x S is proved to hold exactly one zero as well
                kt, ks = res.t, res.s
                enc = float_hull(kt, ks)
                if holds(reg, kt, ks, enc):
                    self.add_unique(kt, ks, reg, box, enc=enc)
                else:
                    own = region(self.box(T, S), T, S)
                    if not holds(own, kt, ks, enc):
                        kt, ks, enc = T, S, None
                    self.add_unique(kt, ks, own, box, enc=enc)
            else:
                self.add_unique(T, S, reg, box)
        finally:
            self.cpu.leave()
        return True

    def float_point(self, proof) -> tuple:
        """:func:`float_point` at the pair's point exponent."""
        scale = self._point_scale
        if scale is _UNSET:
            scale = self._point_scale = point_scale(self.s.seeding.point_exponent)
        return float_point(proof, scale)

    # -- the answer's boxes ---------------------------------------------------------------------------
    @phase("krawczyk")
    def promote(self, clusters: list) -> list:
        """Try Krawczyk once more on each cluster box (inflated): a near-tangent but transversal crossing
        is often provable there although the float Newton seed could not converge. A cluster is replaced
        only when the proved box contains it (so it holds exactly the one zero found)."""
        out = []
        for c in clusters:
            done = False
            for grow in (2.0, 1.25):
                T = arb(c.t.mid(), float(c.t.rad()) * grow + 2.0 ** -1000)
                S = arb(c.s.mid(), float(c.s.rad()) * grow + 2.0 ** -1000)
                self.stats.krawczyk_calls += 1
                res = krawczyk(self.s.system, T, S, precond=self.s.seeding.precond)
                if res is None or not (T.contains(c.t) and S.contains(c.s)):
                    continue
                self.s.rects = []
                got = self.record(T, S, res.t, res.s)
                if self.s.rects:  # still undecided at the domain boundary
                    break
                done = True
                if got is not None:
                    out.append(got)
                break
            if not done:
                out.append(c)
        return out

    def apart(self, clusters: list) -> list:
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
            pair = meeting(inters, hulls)
            if pair is None:
                return inters
            x, y = inters[pair[0]], inters[pair[1]]
            regions = {id(u): reg for u, _box, _enc, reg in self.unique}
            keep = None
            for u, c in ((x, y), (y, x)):
                if u.status == UNIQUE and c.status == CLUSTER and holds(regions[id(u)], c.t, c.s):
                    keep = u
            if keep is None:
                point = tuple(p.union(q) for p, q in zip(x.point, y.point))
                keep = Intersection(t=x.t.union(y.t), s=x.s.union(y.s), point=point, status=CLUSTER)
                self.stats.bump("merged")
            rest = [k for k in range(len(inters)) if k not in pair]
            inters = [inters[k] for k in rest] + [keep]
            hulls = [hulls[k] for k in rest] + [float_hull(keep.t, keep.s)]
