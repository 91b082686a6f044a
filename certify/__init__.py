"""certify: certified height bounds and intersections of rational Bezier curves.

Built on Zhang & Wang, "Improvement of the termination criterion for subdivision of the rational
Bezier curves", Journal of Software 14(10), 2003.

The names below are imported on first use, so that ``certify check`` (the certificate checker, standard
library only) runs without the numeric dependencies installed.
"""
import importlib
import sys
import types

from .errors import CertifyError, InvalidClaimError, InvalidCurveError

__version__ = "0.1.0"

_EXPORTS = {
    "RationalBezier": "curve", "HeightEnclosure": "height", "max_height": "height", "all_bounds": "bounds",
    "bound": "bounds", "load_curve": "io", "intersect": "intersect", "IntersectionResult": "intersect",
    "Intersection": "intersect", "Overlap": "intersect", "arrange": "arrange", "Arrangement": "arrange",
    "flatten": "flatten", "Flattening": "flatten",
}

__all__ = ["CertifyError", "InvalidClaimError", "InvalidCurveError"] + list(_EXPORTS)


class _Package(types.ModuleType):
    """``certify`` with its exports imported on first use.  ``intersect``, ``arrange`` and ``flatten`` are
    both subpackages and exported functions: as before, the package attribute is the function."""

    def __getattr__(self, name):
        if name in _EXPORTS:
            value = getattr(importlib.import_module(f".{_EXPORTS[name]}", __name__), name)
            types.ModuleType.__setattr__(self, name, value)
            return value
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

    def __setattr__(self, name, value):
        if name in _EXPORTS and isinstance(value, types.ModuleType) and value.__name__ == f"{__name__}.{name}":
            value = getattr(value, name)  # the import system binding the subpackage: bind the function instead
        super().__setattr__(name, value)

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(_EXPORTS))


sys.modules[__name__].__class__ = _Package
