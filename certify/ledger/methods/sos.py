"""The ``sos`` method: a certificate (``proofs/CERTIFICATES.md``) found by sums of squares, linear
programming and the other searches of :mod:`.certificates.search`, and then checked by the exact checker
:mod:`certify.check` — only a certificate the checker accepts proves the claim; a rounded solution that
fails the exact check is never a proof (the claim stays undecided).  The certificate covers the whole
domain, including its non-vacuity (a checked domain point)."""
from __future__ import annotations

import time

from ..results import MethodResult
from ..language.resolved import Resolved


def sos_prove(res: Resolved, timeout: float) -> MethodResult:
    """Prove ``res``'s claim with a checked certificate, within ``timeout`` CPU seconds."""
    from ... import check

    try:
        from .certificates import prove_text
    except ImportError as exc:
        return MethodResult("sos", "undecided", 0.0, {"reason": f"{exc.name} is not installed: pip install -e "
                                                                f"\".[sos]\""})

    t0 = time.monotonic()
    claim = res.claim
    if claim.kind == "exists":
        return MethodResult("sos", "undecided", 0.0, {"reason": "sos proves forall claims only"})
    text = {"formula": claim.formula, "domain": list(claim.domain), "kind": claim.kind}
    try:
        proof, _, why = prove_text(text, {}, max(0.1, 0.8 * timeout - 0.2))
    except check.Reject as exc:
        return MethodResult("sos", "undecided", time.monotonic() - t0,
                            {"reason": f"the checker cannot read the claim: {exc}"})
    if proof is None:
        return MethodResult("sos", "undecided", time.monotonic() - t0, {"reason": why})
    cert = {"format": check.FORMAT, "version": check.VERSION, "verdict": "proved", "proof": proof,
            "claim": {"id": claim.id, **text}}
    try:
        check.check_certificate(cert, {})
    except check.Reject as exc:
        return MethodResult("sos", "undecided", time.monotonic() - t0,
                            {"reason": f"the exact checker rejects the found certificate: {exc}"})
    return MethodResult("sos", "proved", time.monotonic() - t0,
                        {"certificate": f"Positivstellensatz certificate, {len(proof['cases'])} case(s), "
                                        f"checked exactly by certify.check",
                         "domain_nonempty": f"checked point {proof['nonempty']}"})
