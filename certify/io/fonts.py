"""Glyph outlines of fonts as exact rational Bezier curves (fontTools; extra ``[fonts]``).

TrueType (``glyf``) outlines are quadratic B-splines with implied on-curve points; fontTools' pen protocol
decomposes them (``BasePen.qCurveTo``: the implied points are midpoints of consecutive off-curve points, exact
halves of integers) into quadratic Bezier segments. CFF/CFF2 outlines are cubic. Coordinates are font units:
integers for TrueType, the charstring's numbers (exact binary fractions) for CFF; components are decomposed
with their transforms applied exactly (F2Dot14 scales are exact binary fractions). Nothing is rounded.

Layout: glyph k is shifted right by the advance widths (``hmtx``) of the glyphs before it; kerning and
shaping (GPOS, GSUB) are not applied. Each contour is one path (``path`` counts contours over the whole text,
``element`` is the glyph's index in the text, ``name`` its glyph name), closed unless the font leaves it open.
"""
from __future__ import annotations

import io
import os
from fractions import Fraction

from flint import fmpq

from ..curve import RationalBezier
from ..errors import CurveTypeError, InvalidCurveError
from ..kernel.numbers import short_repr
from .drawing import Drawing, PathCurve

_MAX_COMPONENT_DEPTH = 32


def _load(font, font_number: int):
    try:
        from fontTools.ttLib import TTFont, TTLibError
    except ImportError:
        from ..kernel.optional import install_hint

        raise InvalidCurveError(f"reading fonts needs fontTools: {install_hint('fonts')}") from None
    if isinstance(font, TTFont):
        return font, "<font>"
    if isinstance(font, (bytes, bytearray)):
        src, name = io.BytesIO(bytes(font)), "<font>"
    elif hasattr(font, "read"):
        src, name = font, getattr(font, "name", "<font>")
    elif isinstance(font, (str, os.PathLike)) and not isinstance(font, bool):
        src, name = os.fspath(font), str(font)
        if not os.path.exists(src):
            raise InvalidCurveError(f"cannot read {name}: no such file")
    else:
        raise CurveTypeError(f"a font file name, bytes or a fontTools TTFont is needed, got {type(font).__name__} "
                             f"{short_repr(font)}")
    try:
        return TTFont(src, fontNumber=font_number, lazy=True), name
    except (TTLibError, OSError, ValueError, AssertionError, KeyError, IndexError, EOFError) as exc:  # fontTools' ways of saying "bad file"
        raise InvalidCurveError(f"{name}: not a font fontTools can read ({type(exc).__name__}: {exc})") from None


def read_glyphs(font, text: str | None = None, *, glyphs=None, font_number: int = 0) -> Drawing:
    """The outlines of the glyphs of ``text`` (looked up in the font's cmap) or of the glyph names ``glyphs``
    (a list; default with no ``text``: every glyph of the font), as a :class:`Drawing` in font units.

    ``font``: a .ttf/.otf/.ttc/.woff file name, its bytes, or a fontTools ``TTFont``. Raises
    InvalidCurveError on a character the font does not map or an unknown glyph name."""
    tt, name = _load(font, font_number)
    if text is not None and glyphs is not None:
        raise CurveTypeError("give text or glyphs, not both")
    if text is not None:
        if not isinstance(text, str):
            raise CurveTypeError(f"text must be a string, got {type(text).__name__} {short_repr(text)}")
        cmap = tt.getBestCmap() or {}
        missing = sorted({ch for ch in text if ord(ch) not in cmap})
        if missing:
            raise InvalidCurveError(f"{name}: the font maps no glyph to {', '.join(repr(c) for c in missing)}")
        names = [cmap[ord(ch)] for ch in text]
    elif glyphs is not None:
        if isinstance(glyphs, str) or not all(isinstance(g, str) for g in glyphs):
            raise CurveTypeError("glyphs must be a list of glyph names (strings)")
        names = list(glyphs)
    else:
        names = list(tt.getGlyphOrder())
    try:
        gs = tt.getGlyphSet()
    except Exception as exc:  # noqa: BLE001 - fontTools raises many types on broken tables
        raise InvalidCurveError(f"{name}: cannot read its outlines ({type(exc).__name__}: {exc})") from None
    unknown = [g for g in names if g not in gs]
    if unknown:
        raise InvalidCurveError(f"{name}: no glyph named {', '.join(map(repr, unknown[:5]))}")
    sink = _Sink()
    x = fmpq(0)
    pen_class = _pen_class()
    for k, g in enumerate(names):
        sink.begin_glyph(k, g)
        glyph = gs[g]
        pen = pen_class(gs, (_ONE, _ZERO, _ZERO, _ONE, x, _ZERO), sink, 0)
        try:
            glyph.draw(pen)
        except InvalidCurveError:
            raise
        except Exception as exc:  # noqa: BLE001 - a broken glyph program
            raise InvalidCurveError(f"{name}: glyph {g!r} cannot be drawn ({type(exc).__name__}: {exc})") from None
        x += _q(glyph.width or 0)
    return Drawing(sink.items, name, sink.dropped)


_ONE, _ZERO = fmpq(1), fmpq(0)


def _q(v) -> fmpq:
    t = type(v)
    if t is int:
        return fmpq(v)
    if t is float:  # fontTools' implied on-curve points are float halves: their exact value
        return fmpq(*v.as_integer_ratio())
    f = Fraction(v)
    return fmpq(f.numerator, f.denominator)


class _Sink:
    def __init__(self):
        self.items, self.dropped = [], []
        self.contour = -1
        self.glyph, self.glyph_name = 0, ""
        self.segs = []

    def begin_glyph(self, k, name):
        self.glyph, self.glyph_name = k, name

    def start(self):
        self.contour += 1
        self.segs = []
        self.count = 0

    def add(self, pts: tuple):
        index = self.count
        self.count += 1
        if pts.count(pts[0]) == len(pts):  # every point equal (count: identity, then ==)
            self.dropped.append(f"contour {self.contour} ({self.glyph_name}) segment {index}: zero length, no curve")
            return
        self.segs.append((index, RationalBezier._exact(pts)))  # exact 2-D fmpq points, checked here

    def end(self, closed: bool):
        items, path, glyph, glyph_name = self.items, self.contour, self.glyph, self.glyph_name
        for index, curve in self.segs:
            items.append(PathCurve._of(curve, path, index, 0, closed, _ZERO, glyph, glyph_name))
        self.segs = []


_PEN = []


def _pen_class():
    """The pen class (made once: fontTools is imported only when a font is read)."""
    if _PEN:
        return _PEN[0]
    from fontTools.pens.basePen import BasePen

    class ExactPen(BasePen):
        """Records segments with exact coordinates; components drawn through an exact composed transform
        (a, b, c, d, e, f): (x, y) -> (a x + c y + e, b x + d y + f)."""

        def __init__(self, glyphset, transform, sink, depth):
            super().__init__(glyphset)
            self.transform, self.sink, self.depth = transform, sink, depth
            a, b, c, d, e, f = transform
            # a translation (the common case): no products; by 0 (the first glyph): no sums
            self.plain = a == 1 and d == 1 and b == 0 and c == 0
            self.origin = self.plain and e == 0 and f == 0
            self.start = self.cur = None

        def _map(self, pt):
            x, y = _q(pt[0]), _q(pt[1])
            if self.origin:
                return (x, y)
            a, b, c, d, e, f = self.transform
            if self.plain:
                return (x + e, y + f)
            return (a * x + c * y + e, b * x + d * y + f)

        def _moveTo(self, pt):
            self.sink.start()
            self.start = self.cur = self._map(pt)

        def _lineTo(self, pt):
            p = self._map(pt)
            self.sink.add((self.cur, p))
            self.cur = p

        def _qCurveToOne(self, pt1, pt2):
            p1, p2 = self._map(pt1), self._map(pt2)
            self.sink.add((self.cur, p1, p2))
            self.cur = p2

        def _curveToOne(self, pt1, pt2, pt3):
            p1, p2, p3 = self._map(pt1), self._map(pt2), self._map(pt3)
            self.sink.add((self.cur, p1, p2, p3))
            self.cur = p3

        def _closePath(self):
            if self.cur is not None and self.cur != self.start:
                self.sink.add((self.cur, self.start))
            self.sink.end(True)
            self.start = self.cur = None

        def _endPath(self):
            self.sink.end(False)
            self.start = self.cur = None

        def addComponent(self, glyphName, transformation):
            glyphset, depth = self.glyphSet, self.depth
            if glyphName not in glyphset:
                raise InvalidCurveError(f"a component names the missing glyph {glyphName!r}")
            if depth >= _MAX_COMPONENT_DEPTH:
                raise InvalidCurveError(f"components nest deeper than {_MAX_COMPONENT_DEPTH} (a cycle?)")
            A = tuple(_q(v) for v in transformation)  # (xx, xy, yx, yy, dx, dy), exact binary fractions
            a, b, c, d, e, f = self.transform
            composed = (a * A[0] + c * A[1], b * A[0] + d * A[1], a * A[2] + c * A[3], b * A[2] + d * A[3],
                        a * A[4] + c * A[5] + e, b * A[4] + d * A[5] + f)
            glyphset[glyphName].draw(ExactPen(glyphset, composed, self.sink, depth + 1))

    _PEN.append(ExactPen)
    return ExactPen
