"""Non-vacuity: evidence that a claim's domain is not empty, required before any method reports ``proved``
(an empty domain makes every formula "true")."""
from __future__ import annotations

import z3

from .cex import random_search_domain
from ..language.resolved import Resolved
from .z3enc import Encoder


def domain_nonempty(res: Resolved, timeout: float = 2.0) -> tuple[bool | None, str]:
    """``(True, how)`` if the domain (with the definedness conditions) certainly has a point, ``(False, how)``
    if Z3 shows it is empty, ``(None, why)`` otherwise."""
    pt = random_search_domain(res, 64)
    if pt is not None:
        return True, "sampled point"
    try:
        enc = Encoder()
        dom = [enc.formula(d) for d in res.domain]
        enc.formula(res.formula)
        defined = enc.take_defined()
    except (ValueError, TypeError, z3.Z3Exception) as exc:
        return None, f"cannot encode the domain: {exc}"
    s = z3.SolverFor("QF_NRA")
    s.set("timeout", max(1, int(timeout * 1000)))
    s.add(*(dom + defined + enc.guards))
    r = s.check()
    if r == z3.sat:
        return True, "z3 sat"
    if r == z3.unsat:
        return False, "z3 unsat: the domain is empty"
    return None, f"z3 {r}"
