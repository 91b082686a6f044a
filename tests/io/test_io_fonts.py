"""read_glyphs: TrueType (DejaVu Sans, shipped inside matplotlib) and CFF (built here with fontTools'
FontBuilder) outlines, exact, checked against the raw glyf points and an independent decomposition."""
from __future__ import annotations

import io
import os
from collections import Counter
from fractions import Fraction

import pytest
from flint import fmpq

from certify import InvalidCurveError
from certify.io import read_glyphs

matplotlib = pytest.importorskip("matplotlib")
fontTools = pytest.importorskip("fontTools")
from fontTools.ttLib import TTFont  # noqa: E402

DEJAVU = os.path.join(matplotlib.get_data_path(), "fonts", "ttf", "DejaVuSans.ttf")


def _seg(points):
    return tuple((Fraction(int(p[0].p), int(p[0].q)), Fraction(int(p[1].p), int(p[1].q))) for p in points)


def _segments_from_glyf(font, name, dx=0):
    """Quadratic segments of a simple TrueType glyph from its raw points and on-curve flags (my own walk)."""
    glyf = font["glyf"]
    coords, ends, flags = glyf[name].getCoordinates(glyf)
    out = []
    start = 0
    for end in ends:
        pts = [(Fraction(x + dx), Fraction(y)) for x, y in coords[start:end + 1]]
        on = [bool(f & 1) for f in flags[start:end + 1]]
        start = end + 1
        n = len(pts)
        # the on-curve sequence with implied midpoints between consecutive off-curve points
        seq = []
        for i in range(n):
            seq.append((pts[i], on[i]))
            if not on[i] and not on[(i + 1) % n]:
                a, b = pts[i], pts[(i + 1) % n]
                seq.append((((a[0] + b[0]) / 2, (a[1] + b[1]) / 2), True))
        k = next(i for i, (_, o) in enumerate(seq) if o)
        seq = seq[k:] + seq[:k] + [seq[k]]
        i = 0
        while i < len(seq) - 1:
            if seq[i + 1][1]:
                if seq[i + 1][0] != seq[i][0]:
                    out.append((seq[i][0], seq[i + 1][0]))
                i += 1
            else:
                out.append((seq[i][0], seq[i + 1][0], seq[i + 2][0]))
                i += 2
    return out


@pytest.mark.parametrize("char", ["g", "O", "a", "8", "@"])
def test_truetype_glyph_matches_raw_points(char):
    font = TTFont(DEJAVU)
    name = font.getBestCmap()[ord(char)]
    d = read_glyphs(DEJAVU, char)
    ours = Counter(_seg(x.curve.points) for x in d)
    ref = Counter(_segments_from_glyf(font, name))
    assert ours == ref
    assert {x.curve.degree for x in d} <= {1, 2} and all(x.exact and x.closed for x in d)
    contours = font["glyf"][name].numberOfContours
    assert sorted({x.path for x in d}) == list(range(contours))
    assert len(d.joins()) == len(d)  # every contour is a closed chain of exactly shared endpoints


def test_composite_glyph_decomposed_exactly():
    from fontTools.pens.recordingPen import DecomposingRecordingPen

    font = TTFont(DEJAVU)
    d = read_glyphs(DEJAVU, glyphs=["Aacute"])
    gs = font.getGlyphSet()
    pen = DecomposingRecordingPen(gs)
    gs["Aacute"].draw(pen)
    oncurve = Counter()
    for op, args in pen.value:
        for p in args:
            if p is not None:
                oncurve[(Fraction(p[0]), Fraction(p[1]))] += 1
    ours = {pt for x in d for pt in _seg(x.curve.points)}
    # every point of every segment is a point fontTools' own decomposition visits, or an implied midpoint
    mids = {((a[0] + b[0]) / 2, (a[1] + b[1]) / 2) for a in oncurve for b in oncurve}
    assert ours <= set(oncurve) | mids
    assert {x.path for x in d} == {0, 1, 2}  # A has 2 contours, the acute 1


def test_text_layout_by_advance():
    font = TTFont(DEJAVU)
    adv = font["hmtx"]["g"][0]
    d = read_glyphs(DEJAVU, "gg")
    first = [x for x in d if x.element == 0]
    second = [x for x in d if x.element == 1]
    assert len(first) == len(second) and {x.name for x in d} == {"g"}
    for a, b in zip(first, second):
        assert b.curve.points == tuple((p[0] + adv, p[1]) for p in a.curve.points)
    assert min(x.path for x in second) == max(x.path for x in first) + 1


def _cff_font():
    from fontTools.fontBuilder import FontBuilder
    from fontTools.pens.t2CharStringPen import T2CharStringPen

    fb = FontBuilder(1000, isTTF=False)
    fb.setupGlyphOrder([".notdef", "o"])
    fb.setupCharacterMap({ord("o"): "o"})
    pen = T2CharStringPen(600, None)
    pen.moveTo((100, 0))
    pen.lineTo((500, 0))
    pen.curveTo((550, 100), (550, 600), (500, 700))
    pen.lineTo((100, 700))
    pen.closePath()
    pen.moveTo((200, 100))
    pen.curveTo((250, 200), (300, 250), (400, 300))
    pen.lineTo((200, 300))
    pen.closePath()
    empty = T2CharStringPen(600, None)
    fb.setupCFF("TestCFF", {"FullName": "Test CFF"}, {".notdef": empty.getCharString(), "o": pen.getCharString()}, {})
    fb.setupHorizontalMetrics({".notdef": (600, 0), "o": (600, 100)})
    fb.setupHorizontalHeader(ascent=800, descent=-200)
    fb.setupNameTable({"familyName": "TestCFF", "styleName": "Regular"})
    fb.setupOS2()
    fb.setupPost()
    buf = io.BytesIO()
    fb.save(buf)
    return buf.getvalue()


def test_cff_cubic_outline():
    data = _cff_font()
    assert data[:4] == b"OTTO"
    d = read_glyphs(data, "o")
    segs = [_seg(x.curve.points) for x in d]
    F = Fraction
    assert segs == [
        ((F(100), F(0)), (F(500), F(0))),
        ((F(500), F(0)), (F(550), F(100)), (F(550), F(600)), (F(500), F(700))),
        ((F(500), F(700)), (F(100), F(700))),
        ((F(100), F(700)), (F(100), F(0))),  # the closing line
        ((F(200), F(100)), (F(250), F(200)), (F(300), F(250)), (F(400), F(300))),
        ((F(400), F(300)), (F(200), F(300))),
        ((F(200), F(300)), (F(200), F(100))),
    ]
    assert [(x.path, x.segment) for x in d] == [(0, 0), (0, 1), (0, 2), (0, 3), (1, 0), (1, 1), (1, 2)]
    assert d.joins() == [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 4)]


def test_font_errors(tmp_path):
    with pytest.raises(InvalidCurveError, match="maps no glyph"):
        read_glyphs(DEJAVU, "\U0010FFFD")
    with pytest.raises(InvalidCurveError, match="no glyph named"):
        read_glyphs(DEJAVU, glyphs=["no-such-glyph"])
    bad = tmp_path / "bad.ttf"
    bad.write_bytes(b"not a font at all")
    with pytest.raises(InvalidCurveError, match="not a font"):
        read_glyphs(bad, "a")
    with pytest.raises(InvalidCurveError, match="cannot read"):
        read_glyphs(tmp_path / "missing.ttf", "a")
    with pytest.raises(TypeError):
        read_glyphs(DEJAVU, 5)
    assert fmpq(0) == read_glyphs(DEJAVU, "a").error


def test_glyph_items_are_the_dataclass_items():
    """The reader's PathCurve objects (made without the dataclass constructor) are the ones PathCurve(...) makes:
    equal, same hash, same fields, frozen."""
    import dataclasses

    from certify.io.drawing import PathCurve

    drawing = read_glyphs(DEJAVU, "aB%")
    assert len(drawing.items) > 20
    for it in drawing.items:
        fields = {f.name: getattr(it, f.name) for f in dataclasses.fields(PathCurve)}
        same = PathCurve(**fields)
        assert it == same and hash(it) == hash(same) and vars(it) == vars(same)
        with pytest.raises(dataclasses.FrozenInstanceError):
            it.path = 0
