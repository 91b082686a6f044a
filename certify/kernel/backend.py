"""The one place that picks a compiled C kernel or its Python fallback, and the one degree limit.

The C kernels (``certify/kernel/c/``) are optional extensions: built by ``pip install`` when a compiler is
present, otherwise absent, and then every caller runs its Python path, with the same guarantees (and, for
the intersector's float filter and the arrangement's screens, operation for operation the same floats). The
intersection and flattening kernels take curves of degree at most :data:`MAX_DEGREE`; beyond it the Python
paths run (the screens' rows hold degree <= 3).
"""
from __future__ import annotations

from .fp import MAX_DEGREE

try:
    from . import _cintersect as intersect_kernel  # type: ignore[attr-defined]
except ImportError:  # pragma: no cover - depends on the build
    intersect_kernel = None

try:
    from . import _cflatten as flatten_kernel  # type: ignore[attr-defined]
except ImportError:  # pragma: no cover - depends on the build
    flatten_kernel = None

try:
    from . import _cscreen as screen_kernel  # type: ignore[attr-defined]
except ImportError:  # pragma: no cover - depends on the build
    screen_kernel = None

__all__ = ["MAX_DEGREE", "intersect_kernel", "flatten_kernel", "screen_kernel", "available"]


def available(kernel, degree: int) -> bool:
    """Whether ``kernel`` (one of the two above) is built and takes a curve of this degree."""
    return kernel is not None and degree <= MAX_DEGREE
