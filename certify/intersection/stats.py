"""What one run of :func:`certify.intersect` did: the typed record behind ``IntersectionResult.stats``, and
the CPU profile by phase.

:meth:`SearchStats.to_dict` gives the JSON shape of ``stats`` (``--json``): the counters always, each
optional entry only once it was set (``None`` means "did not happen"), then the summary of the answer.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field, fields

#: the float search's counters (:func:`.floatsearch.search`), summed over its runs
FLOAT_COUNTERS = ("float_pairs", "float_pruned_box", "float_pruned_strip", "float_excluded", "float_newton",
                  "float_claims", "float_subdivisions", "float_levels")

PHASES = ("float", "krawczyk", "exact", "arb_search")


def criterion_used(criterion: str, effective: str, degree: int) -> str:
    """The criterion a curve of this degree is subdivided by (``effective``), as ``stats["criterion_used"]``
    shows it."""
    if effective == criterion:
        return effective
    return effective + f" (fallback: the paper has no bound for degree {degree})"


@dataclass
class SearchStats:
    criterion: str
    criterion_used: dict
    subdivisions: int = 0  # Arb pieces split
    pieces_examined: int = 0  # Arb pieces whose enclosure was computed
    pairs_examined: int = 0  # pairs of Arb pieces looked at
    pairs_pruned: int = 0  # ... found disjoint
    pairs_excluded: int = 0  # ... inside a settled box
    krawczyk_calls: int = 0  # Krawczyk tests in Arb
    krawczyk_proved: int = 0  # boxes proved to hold exactly one zero (float or Arb)
    pairs_eliminated: int = 0  # rectangles settled by local elimination
    endpoint_hits: int = 0
    depth_reached: int = 0
    max_depth: int = 0
    truncated: bool = False  # max_depth, a pair budget or float resolution left boxes wider than tol
    path: str | None = None  # a closed-form path answered (no search)
    float_filtered: bool | None = None  # a float filter proved the curves apart
    float_counts: dict | None = None  # FLOAT_COUNTERS, once the float search ran
    float_budget_hit: int | None = None
    float_rerun: bool | None = None
    float_proved: int | None = None  # claims proved in float64 ball arithmetic
    float_rounds: int | None = None
    near_singular: int | None = None
    resultant_filter: bool | None = None  # whether local elimination was usable
    merged: int | None = None  # boxes merged into clusters by the final check
    close_roots: int | None = None
    unique: int | None = None
    clusters: int | None = None
    overlaps: int | None = None
    widest_cluster: float | None = None
    seconds: float | None = None
    cpu: dict | None = field(default=None)

    def add_float(self, counts: dict) -> None:
        """Add the counters of one float search."""
        if self.float_counts is None:
            self.float_counts = dict.fromkeys(FLOAT_COUNTERS, 0)
        got = self.float_counts
        for k, v in counts.items():
            got[k] = got.get(k, 0) + v

    def bump(self, name: str) -> None:
        """Count one more of an optional counter."""
        setattr(self, name, (getattr(self, name) or 0) + 1)

    def summarise(self, inters: list, n_overlaps: int, cluster: str) -> None:
        """The answer's counts: unique and cluster boxes, overlaps, the widest cluster's parameter width."""
        n_clusters = sum(1 for x in inters if x.status == cluster)
        self.unique = len(inters) - n_clusters
        self.clusters = n_clusters
        self.overlaps = n_overlaps
        self.widest_cluster = max((float(2 * max(x.t.rad(), x.s.rad())) for x in inters if x.status == cluster),
                                  default=0.0)

    def to_dict(self) -> dict:
        out = {}
        for f in fields(self):
            v = getattr(self, f.name)
            if f.name == "float_counts":
                if v is not None:
                    out.update(v)
            elif v is not None:
                out[f.name] = v
        return out


class CPU:
    """Exclusive time by phase (the profile in ``stats["cpu"]``, seconds): time is charged to the innermost
    phase running. The clock is ``perf_counter`` (the per-thread CPU clock costs 25 us a reading on this
    kind of machine, more than some phases); benchmarks take per-thread CPU time around whole calls."""

    def __init__(self):
        self.acc = dict.fromkeys(PHASES, 0.0)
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


def phase(name: str):
    """Charge a method's time to the phase ``name`` (of ``self.cpu``)."""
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
