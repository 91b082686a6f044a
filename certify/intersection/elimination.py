"""Local elimination: rectangles the floats and Arb leave (tangencies, close zeros) settled exactly by the
resultants' root balls (:mod:`.resultants`), Krawczyk on their products, and re-isolation of close roots."""
from __future__ import annotations

import math

from flint import arb, ctx

from ..kernel.balls import endpoints
from ..kernel.numbers import to_fmpq
from ..kernel.roots import unit_roots
from .krawczyk import arb_preconditioner, krawczyk, krawczyk_step
from .resultants import MAX_DEGREE_PRODUCT, ROOT_PREC, ResultantFilter
from .stats import phase

CLOSE = 2.0 ** -20  # root balls whose midpoints are closer than this are close roots


def crowded(balls: list, others: list) -> bool:
    """Some ball of ``balls`` has a different ball of ``others`` within CLOSE of its midpoint."""
    for x in balls:
        for y in others:
            if y is not x and abs(float((x.mid() - y.mid()).mid())) < CLOSE:
                return True
    return False


def isolated(p, lo, hi, bits: int) -> tuple | None:
    """(roots, precision): the real roots of p in [0, 1] that may lie in [lo, hi] (fmpq), as (ball, g):
    balls (python-flint's root isolation of the factors over Q, :func:`certify.kernel.roots.unit_roots`) at
    least 2^20 times narrower than g, a float below the distance to the nearest other root ball (inf for a
    single root); at a precision (from ``bits`` on) raised until so. None when some root stays undecided or
    the roots are closer than about 2^-(2^14)."""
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


class Elimination:
    def __init__(self, search, eliminable: bool):
        self.s = search
        self.cpu = search.cpu
        self.stats = search.stats
        self.eliminable = eliminable  # deg a * deg b small enough for the resultants
        self.filter = None
        self.settled: set = set()
        self._cands = None

    def resultant_filter(self) -> ResultantFilter:
        if self.filter is None:
            prec = max(ROOT_PREC, math.ceil(-math.log2(self.s.tol)) + 40)
            self.filter = ResultantFilter(self.s.ends.coincidence, prec)
            self.stats.resultant_filter = self.filter.ok
        return self.filter

    def pair(self, p, q) -> bool:
        """:meth:`rect` of the parameter rectangle of two pieces."""
        return self.rect(p.t0, p.t1, q.t0, q.t1)

    @phase("exact")
    def rect(self, t0: float, t1: float, s0: float, s1: float) -> bool:
        """Settle a stubborn rectangle exactly (:mod:`.resultants`): True when done. Every intersection in
        it has t among the root balls of Rt and s among those of Rs it contains; each such product box
        that may hold a zero (0 in F(box), Arb) is tested by Krawczyk, else returned as a (tiny) cluster."""
        if not self.eliminable:
            return False  # the resultants would be too costly (degree up to 2 n_a n_b, huge coefficients)
        f = self.resultant_filter()
        if not f.ok:
            return False
        cands = f.candidates(t0, t1, s0, s1)
        if cands is None:
            return False
        s = self.s
        system, proved = s.system, s.proved
        self.stats.pairs_eliminated += 1
        failed = []
        for rt, rs in cands:
            key = (id(rt), id(rs))
            if key in self.settled:
                continue
            self.settled.add(key)
            if s.ends.on_overlap(rt, rs):
                continue  # covered by the overlap (e.g. its end points)
            if not system.weights_positive(rt, rs):
                s.cluster_box(rt, rs)
                continue
            f1, f2 = system.F(rt, rs)
            if not (f1.contains(0) and f2.contains(0)):
                continue  # no zero in this product of root balls
            for r in (2.0 ** -60, 2.0 ** -30):
                T, S = proved.fit(rt + arb(0, r), rs + arb(0, r))
                if proved.try_box(T, S):
                    break
            else:
                failed.append((rt, rs))
        if failed:
            self._cands = cands
            for rt, rs in self.close_roots(f, (t0, t1, s0, s1), failed):
                s.cluster_box(rt, rs)
        return True

    def close_roots(self, f: ResultantFilter, rect: tuple, failed: list) -> list:
        """Products of root balls (rt, rs) where Krawczyk failed, next to other roots (closer than 2^-20):
        zeros closer than the fixed Krawczyk boxes, which the working precision cannot tell apart. The
        roots of Rt and Rs are isolated again until every ball is far narrower than its distance g to the
        next; each product that may hold a zero is settled by :meth:`close_pair`. Returns the failed
        products it did not settle (for the caller's clusters)."""
        if f.rt is None:
            return failed
        breaks = {id(b) for _lo, _hi, b in f.t_breaks} | {id(b) for _lo, _hi, b in f.s_breaks}
        keep = [(rt, rs) for rt, rs in failed if id(rt) in breaks or id(rs) in breaks]  # zeros of G
        failed = [(rt, rs) for rt, rs in failed if id(rt) not in breaks and id(rs) not in breaks]
        ts0 = {id(rt): rt for rt, _ in failed}
        ss0 = {id(rs): rs for _, rs in failed}
        near = crowded(list(ts0.values()), [rt for rt, _ in self._cands]) or \
            crowded(list(ss0.values()), [rs for _, rs in self._cands])
        if not near:
            return keep + failed
        q = [to_fmpq(x) for x in rect]
        self.stats.bump("close_roots")
        bits_t = bits_s = f.prec
        system = self.s.system
        system.centered = True
        try:
            for _level in range(4):  # narrower balls and more precision when Krawczyk still fails
                got_t, got_s = isolated(f.rt, q[0], q[1], bits_t), isolated(f.rs, q[2], q[3], bits_s)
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
                                if not self.close_pair(t, s, gt, gs, max(bits_t, bits_s)):
                                    left.append((t, s))
                if not left:
                    return keep
                failed = left
                bits_t, bits_s = 4 * bits_t, 4 * bits_s
        finally:
            system.centered = False
        return keep + failed

    def close_pair(self, t: arb, s: arb, gt: float, gs: float, ball_bits: int) -> bool:
        """Settle the product t x s of isolated root balls (gt, gs: their distances to the next roots, far
        above the balls' radii): no zero there (F in Arb, or the product's Krawczyk image misses it), or one
        zero proved by Krawczyk on the product inflated 16 or 256 times (a box far inside the gaps, where J
        varies little; the zero of the product lies in it), else on a box of radius g/64. The precision
        covers det J, as small as g^2 (three zeros within g), and the balls' own precision ``ball_bits``."""
        system, proved = self.s.system, self.s.proved
        bits = int(-math.log2(min(gt, gs, 2.0 ** -30))) + 8
        base = max(ctx.prec, 3 * bits + 64, 2 * ball_bits + 64)
        for prec in (base, 2 * base):
            with ctx.workprec(prec):
                f1, f2 = system.F(t, s)
                if not (f1.contains(0) and f2.contains(0)):
                    return True  # no zero in this product
                mt, ms = arb(t.mid()), arb(s.mid())
                Y = arb_preconditioner(system, mt, ms)
                if Y is not None:
                    step = krawczyk_step(system, t, s, Y)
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
                    self.stats.krawczyk_calls += 1
                    res = krawczyk(system, T, S, precond=lambda _t, _s: Y)
                    if res is not None:
                        proved.record(T, S, res.t, res.s)
                        return True
        return False


def eliminable(na: int, nb: int) -> bool:
    """Whether the resultants of two curves of degrees na, nb are affordable."""
    return na * nb <= MAX_DEGREE_PRODUCT
