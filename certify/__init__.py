"""certify: certified height bounds and intersections of rational Bezier curves.

Built on Zhang & Wang, "Improvement of the termination criterion for subdivision of the rational
Bezier curves", Journal of Software 14(10), 2003.

The public API is :data:`__all__`; each name is imported on first use (PEP 562), so ``import certify`` is
cheap and a command or a worker pays only for what it uses. Layers, each importing only those below it:
:mod:`.kernel` (primitives) < :mod:`.curve` < :mod:`.height`, :mod:`.bounds` < :mod:`.intersection`,
:mod:`.oracle` < :mod:`.flattening`, :mod:`.arrangement` (readers: :mod:`.io`); :mod:`.ledger` and
:mod:`.check` (the claims) stand apart; :mod:`.cli` on top.
"""
from __future__ import annotations

import importlib

__version__ = "0.1.0"

_EXPORTS = {
    "CertifyError": "errors", "InvalidClaimError": "errors", "InvalidCurveError": "errors",
    "RationalBezier": "curve",
    "HeightEnclosure": "height", "max_height": "height",
    "all_bounds": "bounds", "bound": "bounds",
    "load_curve": "io", "read": "io",
    "intersect": "intersection", "IntersectionResult": "intersection", "Intersection": "intersection",
    "Overlap": "intersection",
    "arrange": "arrangement", "Arrangement": "arrangement",
    "flatten": "flattening", "Flattening": "flattening",
}

__all__ = list(_EXPORTS)


def __getattr__(name: str):
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'certify' has no attribute {name!r}")
    value = getattr(importlib.import_module(f".{module}", __name__), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(__all__))
