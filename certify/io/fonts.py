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
        raise InvalidCurveError('reading fonts needs fontTools: pip install "certify[fonts]"') from None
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
    for k, g in enumerate(names):
        sink.begin_glyph(k, g)
        pen = _pen(gs, (fmpq(1), fmpq(0), fmpq(0), fmpq(1), x, fmpq(0)), sink, 0)
        try:
            gs[g].draw(pen)
        except InvalidCurveError:
            raise
        except Exception as exc:  # noqa: BLE001 - a broken glyph program
            raise InvalidCurveError(f"{name}: glyph {g!r} cannot be drawn ({type(exc).__name__}: {exc})") from None
        x += _q(gs[g].width or 0)
    return Drawing(sink.items, name, sink.dropped)


def _q(v) -> fmpq:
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

    def add(self, pts):
        index = self.count
        self.count += 1
        if all(p == pts[0] for p in pts):
            self.dropped.append(f"contour {self.contour} ({self.glyph_name}) segment {index}: zero length, no curve")
            return
        self.segs.append((index, RationalBezier(pts)))

    def end(self, closed: bool):
        for index, curve in self.segs:
            self.items.append(PathCurve(curve, path=self.contour, segment=index, closed=closed,
                                        element=self.glyph, name=self.glyph_name))
        self.segs = []


def _pen(glyphset, transform, sink, depth):
    from fontTools.pens.basePen import BasePen

    class ExactPen(BasePen):
        """Records segments with exact coordinates; components drawn through an exact composed transform."""

        def __init__(self):
            super().__init__(glyphset)
            self.start = self.cur = None

        def _map(self, pt):
            a, b, c, d, e, f = transform
            x, y = _q(pt[0]), _q(pt[1])
            return (a * x + c * y + e, b * x + d * y + f)

        def _moveTo(self, pt):
            sink.start()
            self.start = self.cur = self._map(pt)

        def _lineTo(self, pt):
            p = self._map(pt)
            sink.add([self.cur, p])
            self.cur = p

        def _qCurveToOne(self, pt1, pt2):
            p1, p2 = self._map(pt1), self._map(pt2)
            sink.add([self.cur, p1, p2])
            self.cur = p2

        def _curveToOne(self, pt1, pt2, pt3):
            p1, p2, p3 = self._map(pt1), self._map(pt2), self._map(pt3)
            sink.add([self.cur, p1, p2, p3])
            self.cur = p3

        def _closePath(self):
            if self.cur is not None and self.cur != self.start:
                sink.add([self.cur, self.start])
            sink.end(True)
            self.start = self.cur = None

        def _endPath(self):
            sink.end(False)
            self.start = self.cur = None

        def addComponent(self, glyphName, transformation):
            if glyphName not in glyphset:
                raise InvalidCurveError(f"a component names the missing glyph {glyphName!r}")
            if depth >= _MAX_COMPONENT_DEPTH:
                raise InvalidCurveError(f"components nest deeper than {_MAX_COMPONENT_DEPTH} (a cycle?)")
            A = tuple(_q(v) for v in transformation)  # (xx, xy, yx, yy, dx, dy), exact binary fractions
            a, b, c, d, e, f = transform
            composed = (a * A[0] + c * A[1], b * A[0] + d * A[1], a * A[2] + c * A[3], b * A[2] + d * A[3],
                        a * A[4] + c * A[5] + e, b * A[4] + d * A[5] + f)
            glyphset[glyphName].draw(_pen(glyphset, composed, sink, depth + 1))

    return ExactPen()
