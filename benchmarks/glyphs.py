"""Glyph outlines as exact certify curves, for the font benchmarks (fontTools pens; TrueType quadratic and
CFF cubic outlines). Coordinates are the font's numbers (integers, or halves for TrueType's implied
on-curve points), kept exact. Zero-length segments are skipped (their neighbours still join)."""
from __future__ import annotations

from fractions import Fraction

from fontTools.pens.basePen import BasePen

from certify import RationalBezier


def _exact(p):
    return (Fraction(p[0]), Fraction(p[1]))


class CurvePen(BasePen):
    """Collects (curves, contours): contours as (curve numbers, closed)."""

    def __init__(self, glyphset):
        super().__init__(glyphset)
        self.curves, self.contours, self._cur, self._start = [], [], None, None

    def _add(self, pts):
        pts = [_exact(p) for p in pts]
        if all(p == pts[0] for p in pts):
            return
        self._cur.append(len(self.curves))
        self.curves.append(RationalBezier([list(p) for p in pts]))

    def _moveTo(self, pt):
        self._cur, self._start = [], pt

    def _lineTo(self, pt):
        self._add([self._getCurrentPoint(), pt])

    def _qCurveToOne(self, pt1, pt2):
        self._add([self._getCurrentPoint(), pt1, pt2])

    def _curveToOne(self, pt1, pt2, pt3):
        self._add([self._getCurrentPoint(), pt1, pt2, pt3])

    def _closePath(self):
        cur = self._getCurrentPoint()
        if cur is not None and _exact(cur) != _exact(self._start):
            self._add([cur, self._start])
        if self._cur:
            self.contours.append((self._cur, True))
        self._cur = None

    def _endPath(self):
        if self._cur:
            self.contours.append((self._cur, False))
        self._cur = None


def glyph_curves(font, name: str):
    """(curves, contours) of the glyph ``name`` of a fontTools TTFont (components decomposed)."""
    gs = font.getGlyphSet()
    pen = CurvePen(gs)
    gs[name].draw(pen)
    return pen.curves, pen.contours
