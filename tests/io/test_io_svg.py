"""read_svg: exact decimals, path grammar, arcs as exact rational quadratics, transforms, provenance, errors.

Independent references: exact rational algebra (points of an arc lie exactly on its ellipse), certify's own
JSON reader (the same curve read both ways), and svgelements (a float SVG library) for the geometry."""
from __future__ import annotations

import math
from fractions import Fraction

import pytest
from flint import fmpq

from certify import InvalidCurveError, RationalBezier
from certify.io import read_svg
from certify.io.json_file import drawing_from_json, parse_json

svgelements = pytest.importorskip("svgelements")


def svg(body: str, attrs: str = "") -> bytes:
    return f'<svg xmlns="http://www.w3.org/2000/svg" {attrs}>{body}</svg>'.encode()


def path(d: str, **kw) -> list:
    return read_svg(svg(f'<path d="{d}"/>'), **kw)


def pts(item):
    return [tuple(p) for p in item.curve.points]


def test_decimal_numbers_exact():
    (line,) = path("M 12.34 -0.5 L 1e-3 .5e2")
    assert line.curve.points[0] == (fmpq(1234, 100), fmpq(-1, 2))
    assert line.curve.points[1] == (fmpq(1, 1000), fmpq(50))
    (c,) = path("M0,0 C 0.1,0.2 0.3,0.4 1,1")
    assert c.curve.points[1] == (fmpq(1, 10), fmpq(1, 5))  # not the float 0.1


def test_svg_cubic_equals_json_cubic():
    text = '{"points": [[0, 0], [12.34, 5.5], ["3/2", 7], [10, -0.25]]}'
    ref = drawing_from_json(parse_json(text))[0].curve
    (c,) = path("M0 0C12.34 5.5 1.5 7 10-.25")
    assert c.curve == ref


def test_compact_grammar():
    # numbers run together, signs as separators, implicit repetition, flags without separators
    a = path("M1-2L3.5.5-1e1,2e0 4 4")
    assert [pts(x) for x in a] == [[(1, -2), (fmpq(7, 2), fmpq(1, 2))], [(fmpq(7, 2), fmpq(1, 2)), (-10, 2)],
                                    [(-10, 2), (4, 4)]]
    arc = path("M0 0a5 5 0 00.5.5")
    arc2 = path("M0 0 a 5,5 0 0,0 0.5,0.5")
    assert [pts(x) for x in arc] == [pts(x) for x in arc2]
    rel = path("m1 1 2 0 0 2z")  # pairs after m are relative linetos
    assert [pts(x) for x in rel] == [[(1, 1), (3, 1)], [(3, 1), (3, 3)], [(3, 3), (1, 1)]]


def test_relative_equals_absolute():
    absolute = path("M 10 20 L 30 20 H 40 V 50 C 45 55 50 60 40 70 S 20 80 10 70 Q 0 60 10 50 T 10 30 Z")
    relative = path("m 10 20 l 20 0 h 10 v 30 c 5 5 10 10 0 20 s -20 10 -30 0 q -10 -10 0 -20 t 0 -20 z")
    assert [pts(x) for x in absolute] == [pts(x) for x in relative]
    s_seg, t_seg = absolute[4], absolute[6]
    assert pts(s_seg)[1] == (40 + (40 - 50), 70 + (70 - 60))  # S reflects the previous cubic's 2nd control
    assert pts(t_seg)[1] == (10 + (10 - 0), 50 + (50 - 60))  # T reflects the previous quadratic's control
    assert all(x.closed and x.subpath == 0 for x in absolute)
    assert [x.segment for x in absolute] == list(range(8))


def test_s_and_t_without_a_previous_curve():
    s = path("M0 0 L 1 0 S 2 1 3 0")[1]
    assert pts(s)[1] == (1, 0)  # first control = current point
    t = path("M0 0 L 1 0 T 3 0")
    assert len(t) == 2 and pts(t[1])[1] == (1, 0)


def test_subpaths_closed_and_joins():
    d = read_svg(svg('<path d="M0 0 L1 0 L1 1 Z M5 5 L6 5 M7 7 L 8 8 L 7 9 z L 0 7"/>'))
    assert [(x.subpath, x.segment, x.closed) for x in d] == [
        (0, 0, True), (0, 1, True), (0, 2, True), (1, 3, False), (2, 4, True), (2, 5, True), (2, 6, True),
        (3, 7, False)]
    # after z a new subpath starts at the previous start point
    assert pts(d[7])[0] == (7, 7)
    assert d.joins() == [(0, 1), (1, 2), (2, 0), (4, 5), (5, 6), (6, 4)]


def _on_ellipse(curve, cx, cy, rx, ry):
    for k in range(9):
        x, y = curve.evaluate(fmpq(k, 8))
        assert ((x - cx) / rx) ** 2 + ((y - cy) / ry) ** 2 == 1, (k, x, y)


def test_circle_exact():
    d = read_svg(svg('<circle cx="1.5" cy="-2" r="2.5"/>'))
    assert len(d) == 4 and all(x.exact and x.curve.degree == 2 for x in d)
    for x in d:
        _on_ellipse(x.curve, fmpq(3, 2), fmpq(-2), fmpq(5, 2), fmpq(5, 2))
        assert x.curve.weights == (fmpq(1, 2), fmpq(1, 2), fmpq(1))  # ((1 + cos 90)/2, (1 + cos 90)/2, 1)
    assert pts(d[0])[0] == (4, -2) and pts(d[0])[-1] == (fmpq(3, 2), fmpq(1, 2))  # from +x towards +y
    assert d.joins() == [(0, 1), (1, 2), (2, 3), (3, 0)]


@pytest.mark.parametrize("d,centre,radii", [
    ("M 10 0 A 10 10 0 0 1 0 10", (0, 0), (10, 10)),  # quarter, centre (0, 0)
    ("M 10 0 A 10 10 0 1 0 0 10", (0, 0), (10, 10)),  # 270 degrees the other way
    ("M 10 0 A 10 10 0 1 1 0 10", (10, 10), (10, 10)),
    ("M 0 0 A 5 3 0 0 1 10 0", (5, 0), (5, 3)),  # half ellipse, exact radii
    ("M 0 0 A 1 1 0 0 1 10 0", (5, 0), (5, 5)),  # radii too small: scaled up exactly (lambda = 25)
    ("M 0 0 A 5 5 90 1 1 6 8", (3, 4), (5, 5)),  # rotation by 90: exact cos, sin
    ("M 3 0 A 5 5 0 0 1 0 4", None, (5, 5)),  # a 3-4-5 chord: centre irrational? checked below
    ("M 1 0 A 1 1 0 1 0 0.6 0.8", (0, 0), (1, 1)),  # a rational point of the circle, large arc
])
def test_arcs(d, centre, radii):
    items = path(d, tolerance=fmpq(1, 10 ** 20))
    ref = next(s for s in svgelements.Path(d) if isinstance(s, svgelements.Arc))
    for x in items:
        assert x.curve.degree == 2 and all(w > 0 for w in x.curve.weights)
        if centre is not None:
            assert x.exact
            _on_ellipse(x.curve, fmpq(centre[0]), fmpq(centre[1]), fmpq(radii[0]), fmpq(radii[1]))
        # against svgelements (floats): every point of every piece lies on its ellipse, on the swept part
        c, rx, ry, rot = ref.center, ref.rx, ref.ry, float(ref.get_rotation())
        for k in range(11):
            px, py = (float(v) for v in x.curve.evaluate(fmpq(k, 10)))
            dx, dy = px - c.x, py - c.y
            u = (dx * math.cos(rot) + dy * math.sin(rot)) / rx
            v = (-dx * math.sin(rot) + dy * math.cos(rot)) / ry
            assert abs(u * u + v * v - 1) < 1e-7  # svgelements' own float error
    # the union of the pieces is the arc svgelements draws: same length, same points in order
    ours = [tuple(float(v) for v in x.curve.evaluate(fmpq(k, 50))) for x in items for k in range(50)]
    theirs = [(ref.point(k / 400).x, ref.point(k / 400).y) for k in range(401)]
    for q in theirs:
        assert min(math.dist(q, p) for p in ours) < 0.05 * max(radii)
    assert math.dist(ours[0], theirs[0]) < 1e-12
    assert pts(items[0])[0] == items[0].curve.points[0] and items[-1].curve.points[-1] == (
        fmpq(*Fraction(str(ref.end.x)).limit_denominator(1000).as_integer_ratio()),
        fmpq(*Fraction(str(ref.end.y)).limit_denominator(1000).as_integer_ratio()))
    assert all(_angle(x) <= math.pi / 2 + 1e-12 for x in items)  # pieces of at most 90 degrees


def _angle(x):
    a, t, b = ((float(p[0]), float(p[1])) for p in x.curve.points)
    v1, v2 = (t[0] - a[0], t[1] - a[1]), (b[0] - t[0], b[1] - t[1])
    return math.acos(max(-1, min(1, (v1[0] * v2[0] + v1[1] * v2[1]) / math.hypot(*v1) / math.hypot(*v2))))


def test_rotated_arc_is_a_stated_approximation():
    d = "M 0 0 A 5 3 30 0 1 6 2"
    items = path(d)
    assert items and not any(x.exact for x in items)
    ref = next(s for s in svgelements.Path(d) if isinstance(s, svgelements.Arc))
    assert items[0].curve.points[0] == (0, 0) and items[-1].curve.points[-1] == (6, 2)  # endpoints exact
    for x in items:
        assert 0 < x.error <= fmpq(1, 2 ** 40)
        c, rot = ref.center, float(ref.get_rotation())
        for k in range(11):
            px, py = (float(v) for v in x.curve.evaluate(fmpq(k, 10)))
            dx, dy = px - c.x, py - c.y
            u = (dx * math.cos(rot) + dy * math.sin(rot)) / ref.rx
            v = (-dx * math.sin(rot) + dy * math.cos(rot)) / ref.ry
            assert abs(u * u + v * v - 1) < 1e-9
    coarse = path(d, tolerance="1e-3")
    assert max(x.error for x in coarse) <= fmpq(1, 1000)
    with pytest.raises(InvalidCurveError, match="irrational"):
        path(d, tolerance=None)


def test_arc_special_cases():
    assert len(path("M0 0 A 5 5 0 0 1 0 0")) == 0  # coinciding endpoints: nothing drawn
    d = read_svg(svg('<path d="M0 0 A 0 5 0 0 1 3 4"/>'))
    assert len(d) == 1 and d[0].curve.degree == 1  # a zero radius is a straight line
    neg = path("M 10 0 A -10 -10 0 0 1 0 10")
    assert [pts(x) for x in neg] == [pts(x) for x in path("M 10 0 A 10 10 0 0 1 0 10")]


def test_transforms_exact():
    body = ('<g transform="translate(10, 20) scale(2 0.5)"><g transform="matrix(1 0 0.5 1 0 0)">'
            '<path d="M 1 2 L 3 4" transform="rotate(90)"/></g></g>')
    (x,) = read_svg(svg(body))
    # rotate(90): (x, y) -> (-y, x); skew matrix: x + 0.5 y; then scale and translate
    def f(p):
        p = (-p[1], p[0])
        p = (p[0] + fmpq(1, 2) * p[1], p[1])
        return (2 * p[0] + 10, fmpq(1, 2) * p[1] + 20)
    assert pts(x) == [f((1, 2)), f((3, 4))] and x.exact
    (y,) = read_svg(svg('<line x1="1" y1="0" x2="0" y2="1" transform="rotate(180, 1, 1) skewX(45) skewY(-45)"/>'))
    assert y.exact


def test_transforms_irrational_with_bound():
    (x,) = read_svg(svg('<line x1="0" y1="0" x2="10" y2="0" transform="rotate(30)"/>'))
    assert not x.exact and 0 < x.error <= fmpq(1, 2 ** 40)
    ex, ey = (float(v) for v in x.curve.points[1])
    assert math.isclose(ex, 10 * math.cos(math.pi / 6), rel_tol=1e-14)
    assert abs(ex - 10 * math.sqrt(3) / 2) <= float(x.error) + 1e-15
    with pytest.raises(InvalidCurveError, match="irrational"):
        read_svg(svg('<line x1="0" y1="0" x2="10" y2="0" transform="rotate(30)"/>'), tolerance=None)
    # a shared endpoint stays shared after rounding
    d = read_svg(svg('<g transform="rotate(10)"><path d="M0 0 L 1 1 C 2 2 3 0 4 1 Q 5 5 6 0"/></g>'))
    assert d.joins() == [(0, 1), (1, 2)]


def test_shapes():
    d = read_svg(svg('<rect x="1" y="2" width="10" height="4"/><rect x="0" y="0" width="10" height="4" rx="1"/>'
                     '<ellipse cx="0" cy="0" rx="3" ry="2"/><line x1="0" y1="0" x2="1" y2="1"/>'
                     '<polyline points="0,0 1,0 1,1"/><polygon points="0 0 1 0 1 1"/>'))
    by_path = {}
    for x in d:
        by_path.setdefault(x.path, []).append(x)
    assert [len(by_path[k]) for k in range(6)] == [4, 8, 4, 1, 2, 3]
    assert pts(by_path[0][0]) == [(1, 2), (11, 2)]
    assert [x.curve.degree for x in by_path[1]] == [1, 2] * 4
    for x in by_path[2]:
        _on_ellipse(x.curve, 0, 0, 3, 2)
    assert by_path[5][-1].closed and not by_path[4][-1].closed
    assert all(x.exact for x in d)


def test_units_use_and_hidden():
    d = read_svg(svg('<defs><path id="p" d="M0 0 L1 0"/></defs>'
                     '<use href="#p" x="10" y="1"/><use href="#p" transform="scale(2)"/>'
                     '<line x1="1in" y1="0" x2="2.54cm" y2="1pt"/><g display="none"><line x2="5" y2="5"/></g>'
                     '<text>hi</text>'))
    assert [pts(x) for x in d] == [[(10, 1), (11, 1)], [(0, 0), (2, 0)], [(96, 0), (96, fmpq(4, 3))]]
    assert any("display none" in m for m in d.dropped) and any("<text>" in m for m in d.dropped)


@pytest.mark.parametrize("body,message", [
    ('<path d="L 1 1"/>', "before any moveto"),
    ('<path d="1 1"/>', "must start with a moveto"),
    ('<path d="M 0 0 L 1"/>', "a number was expected"),
    ('<path d="M 0 0 L 1 1 x"/>', "number was expected"),
    ('<path d="M 0 0 A 1 1 0 2 0 1 1"/>', "arc flag"),
    ('<path d="M 0 0 Z 1 2"/>', "after a closepath"),
    ('<path d="M 0 0 L 1e999999999 1"/>', "out of range"),
    ('<polygon points="0 0 1"/>', "odd count"),
    ('<rect width="-1" height="2"/>', "negative"),
    ('<line x1="10%" x2="1"/>', "not supported"),
    ('<path d="M0 0 L1 1" transform="rotate(30"/>', "cannot parse"),
    ('<path d="M0 0 L1 1" transform="scale(1 2 3)"/>', "takes 1 or 2"),
    ('<path d="M0 0 L1 1" transform="skewX(90)"/>', "infinite"),
    ('<use href="#nope"/>', "does not name"),
    ('<g id="a"><use href="#a"/></g>', "cycle"),
])
def test_errors(body, message):
    with pytest.raises(InvalidCurveError, match=message):
        read_svg(svg(body))


def test_bad_documents(tmp_path):
    with pytest.raises(InvalidCurveError, match="not valid XML"):
        read_svg(b"<svg><path></svg>")
    with pytest.raises(InvalidCurveError, match="not <svg>"):
        read_svg(b"<html/>")
    bomb = b'<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY a "aaaa"><!ENTITY b "&a;&a;&a;">]><svg>&b;</svg>'
    with pytest.raises(InvalidCurveError, match="unsafe XML"):
        read_svg(bomb)
    with pytest.raises(InvalidCurveError, match="cannot read"):
        read_svg(tmp_path / "missing.svg")
    deep = b"<svg>" + b"<g>" * 100_000 + b'<line x2="1" y2="1"/>' + b"</g>" * 100_000 + b"</svg>"
    try:
        d = read_svg(deep)
    except InvalidCurveError as exc:  # the XML parser may refuse such depth: a clear error is fine too
        assert "XML" in str(exc)
    else:
        assert len(d) == 1


def test_file_and_repr(tmp_path):
    f = tmp_path / "a.svg"
    f.write_bytes(svg('<path d="M0 0 C 1 1 2 1 3 0"/>'))
    d = read_svg(f)
    assert d.source == str(f) and len(d) == 1 and "1 curves in 1 paths" in repr(d)
    assert d.to_dict()["curves"] == [{"id": 0, "path": 0, "segment": 0, "degree": 3, "subpath": 0,
                                     "closed": False, "exact": True, "error": "0"}]
    assert d.curves == [RationalBezier([(0, 0), (1, 1), (2, 1), (3, 0)])]
