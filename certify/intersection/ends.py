"""End points and overlaps of one search: the exact endpoint hits (:mod:`.endpoints`) and the exact overlap
analysis (:mod:`.overlap`), each computed on first use, and the Krawczyk certificates of the hits."""
from __future__ import annotations

from flint import arb

from .endpoints import end_hits
from .overlap import analyse
from .regions import holds, point_in, region_ends, touching
from .stats import phase

HIT_RADII = (2.0 ** -8, 2.0 ** -16, 2.0 ** -26, 2.0 ** -40)  # Krawczyk boxes tried around an endpoint hit


class Ends:
    def __init__(self, search):
        self.s = search
        self.cpu = search.cpu
        self.stats = search.stats
        self._ends: dict = {}
        self._hits = None
        self.analysed = None  # the overlap analysis once computed (:attr:`coincidence`)

    def end_hits(self, key: tuple) -> tuple:
        """Exact hits at one end point (:func:`.endpoints.end_hits`), computed on first use."""
        got = self._ends.get(key)
        if got is None:
            s = self.s
            self.cpu.enter("exact")
            try:
                got = self._ends[key] = end_hits(key[0], key[1], s.a, s.b, s.system.a, s.system.b)
            finally:
                self.cpu.leave()
        return got

    @property
    def hits(self):
        """Every exact endpoint hit (:mod:`.endpoints`), computed on first use."""
        if self._hits is None:
            out, seen, complete = [], set(), True
            for key in (("a", 0), ("a", 1), ("b", 0), ("b", 1)):
                hs, ok = self.end_hits(key)
                complete &= ok
                for h in hs:
                    k = h.key()
                    if k not in seen:
                        seen.add(k)
                        out.append(h)
            self._hits = (out, complete)
            self.stats.endpoint_hits = len(out)
        return self._hits[0]

    @property
    def coincidence(self):
        """The exact overlap analysis (:mod:`.overlap`), computed on first use."""
        if self.analysed is None:
            s = self.s
            self.cpu.enter("exact")
            try:
                self.analysed = analyse(s.system.a, s.system.b)
            finally:
                self.cpu.leave()
        return self.analysed

    def on_overlap(self, t: arb, s: arb) -> bool:
        """The box lies in the (closed) parameter rectangle of a reported overlap."""
        for o in self.coincidence.overlaps:
            (tl, th), (sl, sh) = o.t_interval(), o.s_interval()
            if tl.lower() <= t.lower() and t.upper() <= th.upper() and sl.lower() <= s.lower() \
                    and s.upper() <= sh.upper():
                return True
        return False

    def hit_in(self, T: arb, S: arb, reg: tuple):
        """The exact endpoint hit in the proved region ``reg`` (within T x S), if any (only the end points
        the box touches are looked at)."""
        for key in touching(T, S):
            for h in self.end_hits(key)[0]:
                t, s = h.t, h.s
                if h.t_exact is not None and h.s_exact is not None:  # the point itself, not its ball
                    t, s = arb(h.t_exact), arb(h.s_exact)
                    if t.rad() != 0 or s.rad() != 0:
                        r = region_ends(reg)
                        if r[0] <= h.t_exact <= r[1] and r[2] <= h.s_exact <= r[3]:
                            return h
                        continue
                if holds(reg, t, s):
                    return h
        return None

    @phase("krawczyk")
    def certify_hits(self) -> None:
        """A Krawczyk certificate for each endpoint hit not yet in a unique box (boxes of the radii
        :data:`HIT_RADII` around it, the first proved is recorded)."""
        proved = self.s.proved
        for h in self.hits:
            if any(point_in(h.t, h.s, box) for _, box, _, _ in proved.unique):
                continue
            for r in HIT_RADII:
                T, S = proved.fit(h.t + arb(0, r), h.s + arb(0, r))
                if proved.try_box(T, S):
                    break
