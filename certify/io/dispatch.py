"""One entry point for files: :func:`read` picks the reader by suffix, or by content for bytes (stdin)."""
from __future__ import annotations

import os
from pathlib import Path

from ..errors import CurveTypeError, InvalidCurveError
from ..kernel.numbers import short_repr
from .drawing import Drawing

FONT_SUFFIXES = (".ttf", ".otf", ".ttc", ".otc", ".woff", ".woff2")
_FONT_MAGIC = (b"\x00\x01\x00\x00", b"OTTO", b"true", b"ttcf", b"wOFF", b"wOF2", b"typ1")


def kind_of(name: str | None, data: bytes | None = None) -> str:
    """"json", "svg" or "font", from a file name's suffix or else from the first bytes of its content."""
    if name:
        suffix = Path(name).suffix.lower()
        if suffix == ".json":
            return "json"
        if suffix in (".svg",):
            return "svg"
        if suffix in FONT_SUFFIXES:
            return "font"
    if data is not None:
        if data[:4] in _FONT_MAGIC:
            return "font"
        head = data.lstrip(b"\xef\xbb\xbf \t\r\n")[:1]
        if head in (b"{", b"["):
            return "json"
        if head == b"<":
            return "svg"
    raise InvalidCurveError(f"{name or 'input'}: cannot tell the format (use a .json, .svg, .ttf or .otf file)")


def read(source, *, text: str | None = None, glyphs=None, tolerance=None, name: str | None = None) -> Drawing:
    """Read a curve file — JSON (one curve or ``{"curves": [...]}``), SVG, or a font (with ``text`` or
    ``glyphs``) — as a :class:`Drawing`. ``source``: a file name, or the file's bytes (then ``name`` labels
    it). ``tolerance``: for SVG data that cannot be exact (see :mod:`certify.io.svg`; default its default)."""
    from .fonts import read_glyphs
    from .json_file import drawing_from_json, parse_json, read_json
    from .svg import DEFAULT_TOLERANCE, read_svg

    tol = DEFAULT_TOLERANCE if tolerance is None else tolerance
    if isinstance(source, (bytes, bytearray)):
        data = bytes(source)
        kind = kind_of(name, data)
        label = name or "<stdin>"
        if kind == "json":
            try:
                textdata = data.decode("utf-8-sig")
            except UnicodeDecodeError:
                raise InvalidCurveError(f"{label}: not UTF-8 text") from None
            return drawing_from_json(parse_json(textdata, label), label)
        if kind == "svg":
            out = read_svg(data, tolerance=tol)
        else:
            out = read_glyphs(data, text, glyphs=glyphs)
        out.source = label
        return out
    if isinstance(source, bool) or not isinstance(source, (str, os.PathLike)):
        raise CurveTypeError(f"read needs a file name or bytes, got {type(source).__name__} {short_repr(source)}")
    kind = kind_of(os.fspath(source))
    if kind == "json":
        return read_json(source)
    if kind == "svg":
        return read_svg(source, tolerance=tol)
    return read_glyphs(source, text, glyphs=glyphs)
