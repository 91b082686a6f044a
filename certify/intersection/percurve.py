"""Per-curve data computed once: a small LRU cache keyed by the curve object itself."""
from __future__ import annotations

from collections import OrderedDict


def per_curve(build, size: int = 512):
    """``get(curve)`` returns ``build(curve)``, cached for the last ``size`` curves (many pairs share a curve).

    Keyed by ``id(curve)`` and checked by identity, so a new object at a recycled id is built afresh."""
    cache: OrderedDict = OrderedDict()

    def get(curve):
        key = id(curve)
        got = cache.get(key)
        if got is not None and got[0] is curve:
            cache.move_to_end(key)
            return got[1]
        value = build(curve)
        cache[key] = (curve, value)
        if len(cache) > size:
            cache.popitem(last=False)
        return value

    return get
