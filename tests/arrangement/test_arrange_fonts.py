"""certify arrange on a font: a small TrueType font built here (fontTools FontBuilder) with a glyph whose
contours cross, a clean ring, and a glyph with a duplicated contour; read with certify.io.read_glyphs."""
from __future__ import annotations

import json

import pytest

import certify.io
from certify import arrange
from certify.cli import main

fontTools = pytest.importorskip("fontTools")
pytestmark = pytest.mark.skipif(getattr(certify.io, "read_glyphs", None) is None,
                                reason="certify.io.read_glyphs is not available")


def _rect(pen, x0, y0, x1, y1):
    pen.moveTo((x0, y0))
    pen.lineTo((x0, y1))
    pen.lineTo((x1, y1))
    pen.lineTo((x1, y0))
    pen.closePath()


def _ring(pen, cx, cy, r):
    # a TrueType-style circle: four off-curve points, implied on-curve midpoints (quadratic splines)
    pen.qCurveTo((cx + r, cy), (cx + r, cy + r), (cx - r, cy + r), (cx - r, cy - r), (cx + r, cy - r), None)
    pen.closePath()


@pytest.fixture(scope="module")
def font_file(tmp_path_factory):
    from fontTools.fontBuilder import FontBuilder
    from fontTools.pens.ttGlyphPen import TTGlyphPen

    glyphs = {}
    pen = TTGlyphPen(None)
    glyphs[".notdef"] = pen.glyph()
    pen = TTGlyphPen(None)
    _rect(pen, 100, 0, 300, 700)      # X: a bar
    _rect(pen, 0, 300, 400, 400)      # and a cross-bar through it: 4 crossings
    glyphs["X"] = pen.glyph()
    pen = TTGlyphPen(None)
    _ring(pen, 300, 300, 250)
    _ring(pen, 300, 300, 120)
    glyphs["O"] = pen.glyph()
    pen = TTGlyphPen(None)
    _rect(pen, 100, 0, 200, 100)
    _rect(pen, 100, 0, 200, 100)      # the same square twice (coincident contours)
    glyphs["D"] = pen.glyph()
    fb = FontBuilder(1000, isTTF=True)
    fb.setupGlyphOrder(list(glyphs))
    fb.setupCharacterMap({ord("X"): "X", ord("O"): "O", ord("D"): "D"})
    fb.setupGlyf(glyphs)
    fb.setupHorizontalMetrics({name: (700, 0) for name in glyphs})
    fb.setupHorizontalHeader(ascent=800, descent=-200)
    fb.setupNameTable({"familyName": "CertifyTest", "styleName": "Regular"})
    fb.setupOS2()
    fb.setupPost()
    path = tmp_path_factory.mktemp("font") / "test.ttf"
    fb.save(str(path))
    return path


def _by_glyph(font_file, text):
    d = certify.io.read_glyphs(str(font_file), text)
    res = arrange(d)
    return d, res


def test_crossing_contours(font_file):
    d, res = _by_glyph(font_file, "X")
    assert res.complete
    assert len(res.joins) == len(d.joins()) == 8 and all(j.status == "unique" for j in res.joins)
    assert len(res.crossings) == 4 and all(x.status == "unique" for x in res.crossings)
    assert {round(float(x.point[1].mid())) for x in res.crossings} == {300, 400}


def test_clean_ring(font_file):
    d, res = _by_glyph(font_file, "O")
    assert res.complete and res.crossings == [] and res.overlaps == []
    assert len(res.joins) == len(d.joins()) > 0 and all(j.status == "unique" for j in res.joins)


def test_duplicated_contour_is_an_overlap(font_file):
    _, res = _by_glyph(font_file, "D")
    assert res.overlaps  # the four sides coincide with their copies
    assert all(o.a != o.b for o in res.overlaps)


def test_cli_font_text(font_file, capsys):
    assert main(["arrange", str(font_file), "--text", "XO", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    crossing = [x for x in out["intersections"] if not x["join"]]
    assert len(crossing) == 4
    paths = {c["id"]: c["path"] for c in out["curves"]}
    assert len(set(paths.values())) == 4  # two contours of X, two of O
