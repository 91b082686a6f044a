"""Reading curves from JSON.

A curve is one of two shapes:

* certify's own: ``{"points": [[x, y], ...], "weights": [w0, ...]}`` (weights optional, 2-D or 3-D);
* the ``bezier`` package's fixtures: ``{"control_points": [[x0, x1, ...], [y0, y1, ...]]}`` (one row per axis).

A file holds one curve, or several as ``{"curves": [curve, ...]}`` (read by :func:`read_json`; curve k is
path k, segment 0). Numbers may be JSON numbers or strings (``"3/7"``, ``"0.125"``, ``"0x1.8p-3"``); all are
kept exact: the JSON number 12.34 is the decimal 1234/100, as in an SVG file.
"""
from __future__ import annotations

import json
import os
from pathlib import Path

from ..curve import RationalBezier
from ..errors import CurveTypeError, InvalidCurveError
from ..kernel.numbers import parse_integer, short_repr
from .drawing import Drawing, single

MAX_DEPTH = 64  # deeper JSON than this cannot be a curve file (a curve nests 3 levels)


def curve_from_dict(data) -> RationalBezier:
    """Build a curve from a parsed JSON object of either accepted shape."""
    if not isinstance(data, dict):
        raise CurveTypeError("curve JSON must be an object with a 'points' (or 'control_points') list, "
                             f"got {type(data).__name__} {short_repr(data)}")
    if "points" in data:
        return RationalBezier(data["points"], data.get("weights"))
    if "control_points" in data:
        rows = data["control_points"]
        if not isinstance(rows, list) or not rows or not all(isinstance(r, list) for r in rows):
            raise InvalidCurveError("'control_points' must be a list of rows, one per axis")
        if len({len(r) for r in rows}) != 1:
            raise InvalidCurveError("'control_points' rows have different lengths (ragged input)")
        return RationalBezier([list(p) for p in zip(*rows)], data.get("weights"))
    raise InvalidCurveError("curve JSON needs a 'points' list (or 'control_points', one row per axis)")


def parse_json(text: str, name: str = "<json>"):
    """Parse JSON text exactly (numbers as exact decimals); InvalidCurveError naming ``name`` on bad JSON,
    including nesting too deep for a curve file (checked before parsing, so 100 000 brackets are an error
    message, not a RecursionError)."""
    depth = _max_depth(text)
    if depth > MAX_DEPTH:
        raise InvalidCurveError(f"{name}: JSON nested {depth} levels deep; a curve file needs at most 4 "
                                f"(limit {MAX_DEPTH})")
    try:
        return json.loads(text, parse_float=str, parse_int=lambda digits: parse_integer(digits, name))
    except json.JSONDecodeError as exc:
        raise InvalidCurveError(f"{name}: not valid JSON ({exc.msg} at line {exc.lineno})") from None
    except RecursionError:  # pragma: no cover - _max_depth rules it out
        raise InvalidCurveError(f"{name}: JSON nested too deeply") from None


def _max_depth(text: str) -> int:
    """The bracket nesting depth of JSON text, outside strings (linear scan, no recursion)."""
    depth = top = 0
    in_string = escape = False
    for ch in text:
        if in_string:
            if escape:
                escape = False
            elif ch == "\\":
                escape = True
            elif ch == '"':
                in_string = False
        elif ch == '"':
            in_string = True
        elif ch in "[{":
            depth += 1
            top = max(top, depth)
        elif ch in "]}":
            depth -= 1
    return top


def _read_text(path) -> tuple[str, str]:
    if isinstance(path, bool) or not isinstance(path, (str, os.PathLike)):
        raise CurveTypeError(f"a file name (str or os.PathLike) is needed, got {type(path).__name__} "
                             f"{short_repr(path)}")
    p = Path(path)
    try:
        return p.read_text(), str(p)
    except UnicodeDecodeError:
        raise InvalidCurveError(f"{p}: not a text file (JSON must be UTF-8)") from None
    except OSError as exc:
        raise InvalidCurveError(f"cannot read {p}: {exc.strerror or exc}") from None


def load_curve(path) -> RationalBezier:
    """Read a one-curve JSON file; InvalidCurveError (naming the file) on any problem. A ``{"curves": [...]}``
    file with exactly one curve is accepted too (use :func:`read_json` for several)."""
    text, name = _read_text(path)
    drawing = drawing_from_json(parse_json(text, name), name)
    if len(drawing) != 1:
        raise InvalidCurveError(f"{name}: holds {len(drawing)} curves, one is needed here "
                                "(certify.io.read_json reads them all)")
    return drawing[0].curve


def read_json(path) -> Drawing:
    """Read a JSON file of one curve or ``{"curves": [curve, ...]}`` as a :class:`Drawing` (curve k is path k,
    segment 0)."""
    text, name = _read_text(path)
    return drawing_from_json(parse_json(text, name), name)


def drawing_from_json(data, name: str = "<json>") -> Drawing:
    """A :class:`Drawing` from parsed JSON: one curve object, or ``{"curves": [curve, ...]}``."""
    try:
        if isinstance(data, dict) and "curves" in data:
            items = data["curves"]
            if not isinstance(items, list) or not items:
                raise InvalidCurveError("'curves' must be a non-empty list of curve objects")
            curves = []
            for k, item in enumerate(items):
                try:
                    curves.append(curve_from_dict(item))
                except InvalidCurveError as exc:
                    raise type(exc)(f"curve {k}: {exc}") from None
            return single(curves, name)
        return single([curve_from_dict(data)], name)
    except InvalidCurveError as exc:
        raise type(exc)(f"{name}: {exc}") from None
