"""The engine's options and the record a claim gets about each claim it uses (light: no solver imports)."""
from __future__ import annotations

import time
from dataclasses import dataclass

from .language.claims import Claim


@dataclass
class Options:
    """Engine options."""

    all_methods: bool = False  # run every method even after the claim is decided
    samples: int = 200  # random-search sample count (0: off)
    timeout: float | None = None  # override every claim's time limit (seconds for the whole claim)
    bnb_boxes: int | None = None
    bnb_seconds: float | None = None


@dataclass
class LemmaInfo:
    """What a claim needs to know about a claim it uses."""

    verdict: str
    claim: Claim


def claim_limit(claim: Claim, opts: Options) -> float:
    """The time limit of ``claim`` in seconds: parsing, every method, sampling, correction and condition."""
    return float(opts.timeout or claim.timeout)


#: a claim may take at most WALL_FACTOR x its limit (+ 10 s) in wall time; solver calls, whose own timeouts
#: count wall time, are given WALL_FACTOR x their CPU share and interrupted when the share is used up.  10: a
#: process then keeps its verdicts while it gets at least a tenth of a core (a load of 20 on 2 cores)
WALL_FACTOR = 10


class Budget:
    """A claim's time limit, counted in CPU seconds of the process checking it (``time.process_time``), so
    that a busy machine slows a claim down without changing its verdict.  Solver calls receive what is
    :meth:`left` as their (wall-clock) timeout."""

    def __init__(self, limit: float, clock=time.process_time):
        self.limit = float(limit)
        self.clock = clock
        self.start = clock()

    def used(self) -> float:
        return self.clock() - self.start

    def left(self) -> float:
        return self.limit - self.used()
