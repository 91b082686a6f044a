"""The ``witness`` method for ``kind = "exists"``: check the given exact point satisfies domain and formula.

Evaluation is exact (``fmpq``) wherever the operations are rational and Arb at 128 then 512 bits otherwise;
``proved`` only if every domain constraint and the formula certainly hold at the witness.
"""
from __future__ import annotations

import time

from ...errors import InvalidClaimError
from .cex import PointEvaluator, point_to_strings
from ..results import MethodResult
from ..language.resolved import Resolved


def check_witness(res: Resolved) -> MethodResult:
    """Check ``res.claim.witness``; ``proved`` iff certainly a witness, ``refuted`` for a forall claim..."""
    t0 = time.monotonic()
    if not res.claim.witness:
        raise InvalidClaimError(f"claim {res.claim.id!r}: method 'witness' needs a witness")
    point = res.point(res.claim.witness, "witness")
    pc = PointEvaluator(res).check(point)
    details = {"witness": point_to_strings(point), "domain_holds": pc.domain, "formula_holds": pc.formula,
               "bits": pc.bits}
    if pc.witness:
        status = "proved"
    else:
        status = "undecided"
        if pc.domain is False:
            details["reason"] = "a domain constraint fails at the witness"
        elif pc.formula is False:
            details["reason"] = "the formula fails at the witness"
        else:
            details["reason"] = "could not decide at 512 bits"
    scope = "domain" if res.claim.kind == "exists" else "point"
    if res.claim.kind != "exists" and status == "proved":
        status = "undecided"  # a single point never proves a forall claim
        details["reason"] = "witness holds, but a point does not prove a forall claim"
    return MethodResult("witness", status, time.monotonic() - t0, details, scope=scope)
