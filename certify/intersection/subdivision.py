"""The Arb subdivision: what the floats and elimination leave, searched with pieces as Arb balls
(:mod:`.piece`: hull and fat-strip enclosures), Krawczyk on flat pairs, elimination on failed flat pairs
and crowded levels, down to the leaf width; what stays becomes cluster rectangles."""
from __future__ import annotations

import math

from flint import arb

from .clusters import wide
from .krawczyk import _inverse
from .stats import phase

MAX_ALIVE = 1024  # pairs per level before the search stops and returns the region as clusters
ELIMINATE_PAIRS = 256  # the pairs of an Arb level with more live pairs than this are settled by elimination


def disjoint(p, q) -> bool:
    """The enclosures of two pieces are certainly disjoint (boxes, then fat strips)."""
    gp, gq = p.geo(), q.geo()
    if gp.xhi < gq.xlo or gq.xhi < gp.xlo or gp.yhi < gq.ylo or gq.yhi < gp.ylo:
        return True
    return gp.beyond(gq) or gq.beyond(gp)


def seed(system, p, q):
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
        f, j = system.fFJ(t, s)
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


def box_radius(polys, t: float, width: float) -> float:
    """Krawczyk box radius: the piece width, capped by a quarter of the weight's own scale W/|W'| (a
    rational parametrisation with very unequal weights moves fast where W is small)."""
    if polys.polynomial:
        return width
    _, _, w, _, _, dw = polys.fvalues(t)
    if dw and w > 0:
        return min(width, 0.25 * w / abs(dw))
    return width


class Subdivision:
    def __init__(self, search):
        self.s = search
        self.cpu = search.cpu
        self.stats = search.stats

    def leftover(self, p, q) -> None:
        """A pair of leaf pieces, kept as a cluster rectangle (its point box: the meet of their boxes)."""
        gp, gq = p.geo(), q.geo()
        self.s.rect(p.t0, p.t1, q.t0, q.t1, max(gp.xlo, gq.xlo), min(gp.xhi, gq.xhi),
                    max(gp.ylo, gq.ylo), min(gp.yhi, gq.yhi))

    @phase("krawczyk")
    def try_certify(self, p, q) -> None:
        """Krawczyk on a flat pair: a box around its Newton seed (the pieces' widths, then 1/16 of them),
        unless the seed lies in a box already handled."""
        s = self.s
        system = s.system
        z = seed(system, p, q)
        if z is None:
            return
        t, u = z
        for t0, t1, s0, s1 in s.boxes:
            if t0 <= t <= t1 and s0 <= u <= s1:
                return  # this zero is already handled
        rt, rs = box_radius(system.a, t, p.width), box_radius(system.b, u, q.width)
        proved = s.proved
        for factor in (1.0, 0.0625):
            T, S = proved.fit(arb(t, rt * factor), arb(u, rs * factor))
            if proved.try_box(T, S):
                return

    @phase("arb_search")
    def run(self, rects) -> None:
        """The Arb search, from the parameter rectangles ``rects`` (t0, t1, s0, s1) (dyadic floats)."""
        s = self.s
        st = self.stats
        excluded, eliminate = s.excluded, s.elimination.pair
        level = [(s.ia.piece(t0, t1), s.ib.piece(s0, s1)) for t0, t1, s0, s1 in rects]
        leaf_w, cap = 2.0 ** -s.leaf_depth, s.max_depth
        while level:
            nxt, split = [], []
            crowded = len(level) > ELIMINATE_PAIRS
            for p, q in level:
                st.pairs_examined += 1
                if excluded(p, q):
                    st.pairs_excluded += 1
                    continue
                if disjoint(p, q):
                    st.pairs_pruned += 1
                    continue
                failed = False
                if p._geo.strip_ready().flat and q._geo.strip_ready().flat:
                    self.try_certify(p, q)
                    if excluded(p, q):
                        st.pairs_excluded += 1
                        continue
                    failed = True  # a flat pair without a certificate: a tangency, a cluster of zeros
                if (crowded or failed) and eliminate(p, q):
                    continue
                st.depth_reached = max(st.depth_reached, p.depth, q.depth)
                kp = p.children() if p.width > leaf_w and p.depth < cap else None
                kq = q.children() if q.width > leaf_w and q.depth < cap else None
                if kp is None and kq is None:
                    self.leftover(p, q)
                    continue
                split.append((p, q))
                kp = kp or (p,)
                kq = kq or (q,)
                nxt.extend((x, y) for x in kp for y in kq)
            if len(nxt) > MAX_ALIVE:  # too many live pairs (e.g. a high-order tangency): stop here
                st.truncated = True
                for p, q in split:
                    if not excluded(p, q):
                        self.leftover(p, q)
                break
            level = nxt
        if any(wide(r, s.tol) for r in s.rects):
            st.truncated = True  # max_depth, the pair budget or float resolution stopped the work
