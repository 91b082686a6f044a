"""The engine's options and the record a claim gets about each claim it uses (light: no solver imports)."""
from __future__ import annotations

from dataclasses import dataclass

from .claims import Claim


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
