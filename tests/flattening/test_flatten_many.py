"""flatten_many: every curve of a drawing, one polyline per subpath, equal to flatten() curve by curve."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from flint import fmpq

import certify
from certify import RationalBezier, flatten, flatten_many
from certify.errors import CurveTypeError
from certify.flattening import SegmentLimit
from certify.io import Drawing, PathCurve, read

from flatten_reference import check_flattening

SQUARE_SVG = b"""<svg xmlns="http://www.w3.org/2000/svg">
  <path d="M 0 0 C 10 0 10 10 10 10 C 0 10 0 0 0 0"/>
  <path d="M 20 0 Q 30 10 40 0 L 20 0 Z M 50 0 Q 55 5 60 0"/>
</svg>"""


def dejavu():
    matplotlib = pytest.importorskip("matplotlib")
    return str(Path(matplotlib.get_data_path()) / "fonts" / "ttf" / "DejaVuSans.ttf")


def test_exported_lazily():
    assert "flatten_many" in certify.__all__ and certify.flatten_many is flatten_many


def test_equals_flatten_curve_by_curve_on_a_glyph():
    d = read(dejavu(), text="g&")
    res = flatten_many(d, "1/2")
    assert len(res.flattenings) == len(d)
    for it, f in zip(d, res.flattenings):
        g = flatten(it.curve, "1/2")
        assert f.params == g.params and f.points == g.points and f.error_bounds == g.error_bounds
    assert res.segments == sum(f.segments for f in res.flattenings)
    lo, hi = res.error_bounds
    assert hi == max(f.error_bounds[1] for f in res.flattenings) <= fmpq(1, 2)
    # one closed polyline per contour, a shared endpoint once
    contours = {(it.element, it.path, it.subpath) for it in d}
    assert len(res.polylines) == len(contours)
    for p in res.polylines:
        assert p.closed and p.points[0] == p.points[-1]
        assert len(p.points) == p.segments + 1
        assert np.array_equal(p.to_numpy()[0], p.to_numpy()[-1])
        ids = list(p.curves)
        assert ids == list(range(ids[0], ids[-1] + 1))
        for a, b in zip(ids, ids[1:]):
            assert d[a].curve.points[-1] == d[b].curve.points[0]


def test_subpaths_closed_when_their_ends_coincide():
    from certify.io.svg import read_svg

    d = read_svg(SQUARE_SVG)
    res = flatten_many(d, "0.01")
    by_path = [(p.path, p.subpath, p.closed) for p in res.polylines]
    # path 0 has no z but ends where it starts: closed, as SVG fill reads it; path 1: a closed subpath with z
    # and an open one
    assert by_path == [(0, 0, True), (1, 0, True), (1, 1, False)]
    for p in res.polylines:
        for f, i in zip(p.flattenings, p.curves):
            rep = check_flattening(d[i].curve, f)
            assert rep.vertices_exact and not rep.violations


def test_list_of_curves_and_records():
    curves = [RationalBezier([[0, 0], [1, 2], [2, 0]]), RationalBezier([[2, 0], [3, -1], [4, 0], [2, 0]])]
    res = flatten_many(curves, 1e-3)
    assert [p.closed for p in res.polylines] == [False, True]  # each curve its own path; the cubic is closed
    assert [f.points for f in res.flattenings] == [flatten(c, 1e-3).points for c in curves]
    recs = [PathCurve(c, path=0, segment=i) for i, c in enumerate(curves)]
    joined = flatten_many(recs, 1e-3)
    assert len(joined.polylines) == 1 and not joined.polylines[0].closed
    assert joined.polylines[0].points == res.flattenings[0].points + res.flattenings[1].points[1:]
    assert isinstance(flatten_many(Drawing(recs), 1e-3), type(joined))
    with pytest.raises(CurveTypeError):
        flatten_many(curves[0], 1e-3)
    with pytest.raises(CurveTypeError):
        flatten_many([curves[0], "x"], 1e-3)


def test_limit_and_progress():
    d = read(dejavu(), text="g")
    seen = []
    res = flatten_many(d, "1", progress=seen.append)
    assert seen == sorted(seen) and seen[-1] == 1.0
    with pytest.raises(SegmentLimit) as info:
        flatten_many(d, "1", max_segments=res.segments // 3)
    assert info.value.limit == res.segments // 3
    assert flatten_many(d, "1", max_segments=res.segments).segments == res.segments


def test_to_dict():
    d = read(dejavu(), text="o")
    out = flatten_many(d, "2").to_dict()
    assert list(out) == ["eps", "method", "criterion", "source", "curves", "segments", "polylines", "error", "stats"]
    assert out["eps"] == "2" and out["curves"] == len(d)
    assert sum(p["segments"] for p in out["polylines"]) == out["segments"]
    assert all(p["closed"] and p["points"][0] == p["points"][-1] for p in out["polylines"])
