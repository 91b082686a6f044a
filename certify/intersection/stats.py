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


@dataclass(slots=True)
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
        """Add the counters of one float search (:data:`FLOAT_COUNTERS`)."""
        got = self.float_counts
        if got is None:
            self.float_counts = dict(counts)
            return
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
        """The ``stats`` dict: every field in order, those that are None left out, the float counters flat."""
        return _to_dict(self)


_ALWAYS = ("criterion", "criterion_used", "subdivisions", "pieces_examined", "pairs_examined", "pairs_pruned",
           "pairs_excluded", "krawczyk_calls", "krawczyk_proved", "pairs_eliminated", "endpoint_hits", "depth_reached",
           "max_depth", "truncated")  # fields that are never None


def _to_dict_source() -> str:
    """:meth:`SearchStats.to_dict` as straight-line code (generated once from the field list)."""
    names = [f.name for f in fields(SearchStats)]
    assert list(_ALWAYS) == names[:len(_ALWAYS)]
    lines = ["def to_dict(self):", "    out = {" + ", ".join(f"{n!r}: self.{n}" for n in _ALWAYS) + "}"]
    for n in names[len(_ALWAYS):]:
        lines.append(f"    v = self.{n}")
        lines.append("    if v is not None:")
        lines.append("        out.update(v)" if n == "float_counts" else f"        out[{n!r}] = v")
    lines.append("    return out")
    return "\n".join(lines)


_namespace: dict = {}
exec(_to_dict_source(), _namespace)  # generated from the dataclass's own field names, never from input
_to_dict = _namespace["to_dict"]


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
