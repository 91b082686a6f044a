"""The bounds of a whole curve: :func:`all_bounds`, :func:`bound` and one ``bound_<name>`` per bound."""
from __future__ import annotations

from flint import arb, ctx

from ..curve import RationalBezier, as_curve
from ..errors import CurveTypeError, InvalidCurveError
from ..height import check_prec
from .data import CurveData, curve_data
from .registry import BY_NAME, PAPER_BOUNDS, REGISTRY, SMALLEST_BY_NAME, applicable, enclose_min, evaluate

_ALL = tuple(b.name for b in REGISTRY)


def all_bounds(curve: RationalBezier, prec: int = 128) -> dict[str, arb]:
    """Every applicable bound (keys as in :data:`certify.bounds.BOUNDS`) plus ``zhang_wang`` (the smallest of
    the paper's (12)-(18)) and ``best`` (the smallest of all). Each value encloses the exact bound."""
    curve, prec = as_curve(curve), check_prec(prec)
    with ctx.workprec(prec + 16):
        return _all_bounds(curve_data(curve), prec)


def _all_bounds(c: CurveData, prec: int) -> dict[str, arb]:
    out = evaluate(c, _ALL, prec=prec)
    zw = enclose_min(out[k] for k in PAPER_BOUNDS if k in out)
    if zw is not None:
        out["zhang_wang"] = zw
    out["best"] = enclose_min(out[k] for k in _ALL if k in out)
    return out


def bound(curve: RationalBezier, name: str, prec: int = 128) -> arb:
    """One bound by name (a key of :data:`certify.bounds.BOUNDS`, or ``zhang_wang`` / ``best``);
    InvalidCurveError if it does not apply to this curve."""
    curve, prec = as_curve(curve), check_prec(prec)
    if not isinstance(name, str):
        raise CurveTypeError(f"the bound's name must be a string, got {type(name).__name__} {name!r}")
    with ctx.workprec(prec + 16):
        c = curve_data(curve)
        if name == "zhang_wang":  # the paper's (12)-(18) only: no need for the costly optimal
            chosen = enclose_min(evaluate(c, PAPER_BOUNDS).values())
            if chosen is None:
                raise InvalidCurveError(f"zhang_wang ((12)-(18)) does not apply to a degree {c.n} curve")
            return chosen
        if name == "best":
            return _all_bounds(c, prec)["best"]
        if name not in BY_NAME:
            raise InvalidCurveError(f"unknown bound {name!r}; known: {', '.join(_ALL + ('zhang_wang', 'best'))}")
        if name not in applicable(c):
            raise InvalidCurveError(f"bound {name} does not apply to this curve (degree {c.n})")
        return evaluate(c, (name,), prec=prec)[name]


def _on_curve(name: str):
    def fn(curve: RationalBezier, prec: int = 128) -> arb:
        return bound(curve, name, prec)

    fn.__name__ = fn.__qualname__ = f"bound_{name}"
    if name in BY_NAME:
        doc = BY_NAME[name].formula.__doc__
    else:
        doc = f"``{name}``: {SMALLEST_BY_NAME[name].summary}."
    fn.__doc__ = doc + ("\n\nOn a curve: returns a ball enclosing the bound's exact value at ``prec`` bits; raises "
                        "InvalidCurveError when the bound does not apply to the curve.")
    return fn


#: ``bound_<name>`` for every bound of the registry and for ``zhang_wang`` / ``best``
ON_CURVE = {f"bound_{name}": _on_curve(name) for name in _ALL + tuple(SMALLEST_BY_NAME)}
