"""The fast paths of small arrange jobs (``certify.arrangement.job.FAST``): the C screens of
:class:`certify.arrangement.screen.SmallScreens` answer exactly what the numpy screens answer (on glyphs, random
curves, arbitrary float balls and at the eta terms' edge), the C rows are the float arrays built coordinate by
coordinate, the small sweep gives the numpy sweep's pairs in its order, and arrange gives the same answer and
the same counts with the fast paths on and off, on glyphs of the fonts matplotlib ships and on random small
inputs."""
from __future__ import annotations

import json
import math
import random
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from flint import fmpq
from hypothesis import example, given
from hypothesis import strategies as st

import reference as R  # noqa: E402

from certify import RationalBezier, arrange
from certify.arrangement import job as job_module
from certify.arrangement.broad import brute_pairs, control_box, sweep_chunks, sweep_small
from certify.arrangement.screen import ETA, U, CurveArrays, SmallScreens, apart, joins_h1, monotone, up
from certify.kernel.backend import screen_kernel
from certify.kernel.balls import rational_state

matplotlib = pytest.importorskip("matplotlib")
pytest.importorskip("fontTools")
import certify.io  # noqa: E402

FONTS = Path(matplotlib.get_data_path()) / "fonts" / "ttf"
TIMES = ("seconds", "broad_seconds", "task_cpu_seconds")


def _font(name):
    from fontTools.ttLib import TTFont

    return TTFont(str(FONTS / f"{name}.ttf"), lazy=True)


def _glyphs(name: str, step: int) -> list:
    font = _font(name)
    out = []
    for g in font.getGlyphOrder()[::step]:
        d = certify.io.read_glyphs(font, glyphs=[g])
        if d.curves:
            out.append(d)
    return out


needs_c = pytest.mark.skipif(screen_kernel is None, reason="the C screens are not built")


def _same_screens(curves) -> int:
    """Every screen of SmallScreens (C) against the numpy one on all curves, all consecutive pairs and all
    pairs whose boxes meet; returns how many answers were proved (0 without the C kernel)."""
    if screen_kernel is None:
        return 0
    ca = CurveArrays(curves)
    return _same_screens_by(curves, ca, SmallScreens(ca))


def _same_screens_by(curves, ca, small) -> int:
    n = len(curves)
    idx = np.arange(n)
    got = small.monotone(idx.tolist())
    assert got == monotone(ca, idx).tolist()
    proved = sum(got)
    if n > 1:
        a = np.arange(n - 1)
        got = small.joins_h1(a.tolist(), (a + 1).tolist())
        assert got == joins_h1(ca, a, a + 1).tolist()
        proved += sum(got)
    pairs = brute_pairs([control_box(c) for c in curves]) or [(i, j) for i in range(n) for j in range(i + 1, n)]
    if pairs:
        pa, pb = (np.array(x, dtype=np.int64) for x in zip(*pairs))
        got = small.apart(pa.tolist(), pb.tolist())
        assert got == apart(ca, pa, pb).tolist()
        got2 = small.joins_h1(pa.tolist(), pb.tolist())
        assert got2 == joins_h1(ca, pa, pb).tolist()
        proved += sum(got) + sum(got2)
    return proved


def _arrays_one_by_one(curves) -> dict:
    """The float arrays of CurveArrays built the plain way: each coordinate as the nearest float of
    its exact value, exact when n / d is (d a power of two), radius up(u |m| + eta) otherwise."""
    n = len(curves)
    xm, ym = np.full((n, 4), np.nan), np.full((n, 4), np.nan)
    exact = np.zeros(n, dtype=bool)
    for i, c in enumerate(curves):
        if c.degree > 3:
            continue
        vals, ok = [], True
        for p in c.points:
            for v in p:
                num, den = int(v.p), int(v.q)
                try:
                    vals.append(num / den)
                except OverflowError:
                    vals.append(math.nan)
                ok &= abs(num) <= 2 ** 53 and den & (den - 1) == 0 and den <= 2 ** 900
        exact[i] = ok
        k = len(c.points)
        xm[i, :k], ym[i, :k] = vals[0::2], vals[1::2]
        xm[i, k:], ym[i, k:] = vals[-2], vals[-1]
    with np.errstate(all="ignore"):
        xr = np.where(exact[:, None], 0.0, up(U * np.abs(xm) + ETA))
        yr = np.where(exact[:, None], 0.0, up(U * np.abs(ym) + ETA))
    return {"xm": xm, "ym": ym, "xr": xr, "yr": yr, "exact": exact}


def _same_arrays(curves) -> None:
    ref = _arrays_one_by_one(curves)
    for kernel in (False, screen_kernel) if screen_kernel is not None else (False,):
        ca = CurveArrays(curves, kernel=kernel)
        for key, want in ref.items():
            assert getattr(ca, key).tobytes() == want.tobytes(), (key, kernel)
        assert ca.deg.tolist() == [c.degree for c in curves]
        assert ca.poly.tolist() == [len(set(c.weights)) == 1 and c.degree <= 3 for c in curves]
        ends = ca.end_states()
        if kernel:  # the end points' ball states of the exact curves: rational_state (arb at 53 bits) of each
            assert ends == [tuple(rational_state(v) for v in c.points[0] + c.points[-1]) if ex else None
                            for c, ex in zip(curves, ref["exact"].tolist())]
        else:
            assert ends is None


def _arrange_json(d, fast: bool, monkeypatch) -> str:
    monkeypatch.setattr(job_module, "FAST", fast)
    out = arrange(d).to_dict()
    for key in TIMES:
        out["stats"].pop(key)
    return json.dumps(out, sort_keys=True)


@pytest.mark.parametrize("font,step,least", [("DejaVuSans", 61, 60),
                                             pytest.param("DejaVuSans", 20, 180, marks=pytest.mark.slow),
                                             pytest.param("STIXGeneral", 16, 180, marks=pytest.mark.slow)])
def test_fast_paths_give_the_same_arrangement_on_glyphs(font, step, least, monkeypatch):
    glyphs = _glyphs(font, step)
    assert len(glyphs) > least
    screened = 0
    for d in glyphs:
        fast = _arrange_json(d, True, monkeypatch)
        assert fast == _arrange_json(d, False, monkeypatch), d.items[0].name
        screened += json.loads(fast)["stats"]["screened"]["joins"]
    assert screened > 11 * least  # the glyphs' joins were settled by the screens


@pytest.mark.parametrize("font,step,least", [("DejaVuSans", 53, 200),
                                             pytest.param("DejaVuSans", 13, 1000, marks=pytest.mark.slow),
                                             ("STIXGeneral", 47, 200),
                                             pytest.param("STIXGeneral", 11, 1000, marks=pytest.mark.slow)])
def test_small_screens_and_arrays_agree_on_glyphs(font, step, least):
    proved = 0
    for d in _glyphs(font, step):
        _same_arrays(d.curves)
        if len(d.curves) <= 80:
            proved += _same_screens(d.curves)
    assert proved > least


@st.composite
def numbers(draw):
    kind = draw(st.sampled_from(["int", "half", "small", "rational", "dyadic", "huge", "big"]))
    if kind == "int":
        return draw(st.integers(-1000, 1000))
    if kind == "half":
        return Fraction(draw(st.integers(-2 ** 54, 2 ** 54)), 2)
    if kind == "small":
        return Fraction(draw(st.integers(-9, 9)), draw(st.sampled_from([1, 2, 4])))
    if kind == "rational":
        return Fraction(draw(st.integers(-10 ** 6, 10 ** 6)), draw(st.integers(1, 10 ** 4)))
    if kind == "dyadic":
        return Fraction(draw(st.integers(-2 ** 55, 2 ** 55)), 2 ** draw(st.integers(0, 1100)))
    if kind == "huge":
        return draw(st.sampled_from([1, -1])) * 10 ** draw(st.integers(300, 330))
    return draw(st.integers(-2 ** 60, 2 ** 60))


@st.composite
def small_inputs(draw):
    """A few curves of degree 1-4 on a shared pool of numbers (so that points repeat, hulls touch and
    joins exist), some rational, some beyond the float range."""
    pool = draw(st.lists(numbers(), min_size=3, max_size=8))
    out = []
    for _ in range(draw(st.integers(1, 7))):
        deg = draw(st.sampled_from([1, 2, 2, 3, 3, 4]))
        pts = [[draw(st.sampled_from(pool)), draw(st.sampled_from(pool))] for _ in range(deg + 1)]
        if all(p == pts[0] for p in pts):
            continue
        ws = None
        if draw(st.integers(0, 4)) == 0:
            ws = [draw(st.sampled_from([1, 2, Fraction(1, 3)])) for _ in range(deg + 1)]
        out.append(RationalBezier(pts, ws))
    return out


@R.PROFILE
@given(small_inputs())
def test_small_screens_and_arrays_agree_on_random_curves(curves):
    if curves:
        _same_arrays(curves)
        _same_screens(curves)


def _polyline_contours(seed: int) -> list:
    """Closed contours of integer and half points (a glyph's kind of data), some turning back."""
    rnd = random.Random(seed)
    curves = []
    for _ in range(rnd.randint(1, 3)):
        k = rnd.randint(2, 6)
        pts = [(Fraction(rnd.randint(0, 40), rnd.choice([1, 2])), Fraction(rnd.randint(0, 40), rnd.choice([1, 2])))
               for _ in range(k)]
        for a in range(k):
            b = pts[(a + 1) % k]
            if pts[a] == b:
                continue
            mid = [(pts[a][0] + b[0]) / 2 + rnd.randint(-5, 5), (pts[a][1] + b[1]) / 2 + rnd.randint(-5, 5)]
            curves.append(RationalBezier([list(pts[a]), mid, list(b)] if rnd.random() < 0.7 else [list(pts[a]), list(b)]))
    return curves


@pytest.mark.parametrize("seed", range(40))
def test_fast_paths_give_the_same_arrangement_on_random_contours(seed, monkeypatch):
    curves = _polyline_contours(seed)
    joins = [(i, i + 1) for i in range(len(curves) - 1) if curves[i].points[-1] == curves[i + 1].points[0]]
    out = []
    for fast in (True, False):
        monkeypatch.setattr(job_module, "FAST", fast)
        d = arrange(curves, joins=joins).to_dict()
        for key in TIMES:
            d["stats"].pop(key)
        out.append(json.dumps(d, sort_keys=True))
    assert out[0] == out[1]


def _sweep_chunk_pairs(boxes) -> list:
    return [(int(a), int(b)) for pa, pb in sweep_chunks(boxes, 1 << 20) for a, b in zip(pa, pb)]


@R.PROFILE
@given(st.lists(st.tuples(st.integers(-6, 6), st.integers(-6, 6), st.integers(0, 4), st.integers(0, 4),
                          st.sampled_from([1.0, 0.5, 1e300])), max_size=40))
def test_small_sweep_is_the_numpy_sweep_in_its_order(raw):
    boxes = [(x * s, y * s, (x + w) * s, (y + h) * s) for x, y, w, h, s in raw]
    if len(boxes) > 2:
        boxes[0] = (-math.inf, boxes[0][1], boxes[0][2], math.inf)
    got = sweep_small(boxes)
    assert got == _sweep_chunk_pairs(boxes)
    assert sorted(got) == brute_pairs(boxes)


def test_reader_curves_are_the_checked_constructors_curves():
    """RationalBezier._exact, as the font reader uses it, gives the curve the validating constructor
    gives from the same points, on every glyph of a sample with components and implied points."""
    d = certify.io.read_glyphs(_font("DejaVuSans"), "Åç&@ỆǺ%g")
    assert len(d.curves) > 100
    for c in d.curves:
        ref = RationalBezier([list(p) for p in c.points])
        assert c == ref and type(c.points) is tuple and all(type(p) is tuple for p in c.points)
        assert all(type(v) is fmpq for p in c.points for v in p) and c.weights == ref.weights


_FLOATS = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.floats(-1e6, 1e6),
                    st.integers(-2 ** 20, 2 ** 20).map(float), st.sampled_from([0.0, -0.0, 5e-324, 1e308, -1e308]))
_RADII = st.one_of(st.just(0.0), st.floats(0, 1e300), st.sampled_from([5e-324, math.inf, math.nan]))


def _arrays_of(rows, degs, polys) -> CurveArrays:
    """A CurveArrays holding the given float balls as they are (rows: per curve 4 points (xm, xr, ym, yr))."""
    ca = object.__new__(CurveArrays)
    ca.n = len(rows)
    ca.xm, ca.xr, ca.ym, ca.yr = (np.array([[p[k] for p in row] for row in rows], dtype=float) for k in range(4))
    ca.deg = np.array(degs, dtype=np.int64)
    ca.ok = ca.deg <= 3
    ca.poly = np.array(polys, dtype=bool)
    ca.exact = np.zeros(ca.n, dtype=bool)
    return ca


@needs_c
@R.PROFILE
@given(st.lists(st.tuples(st.lists(st.tuples(_FLOATS, _RADII, _FLOATS, _RADII), min_size=4, max_size=4),
                          st.sampled_from([1, 2, 3, 3, 4]), st.booleans()), min_size=2, max_size=5))
@example([([(1.0, 0.0, 5e-324, 0.0), (-2.0, 0.0, 1e-310, 0.0), (3.0, 0.0, 0.0, 0.0), (0.0, 0.0, 1.0, 0.0)], 3, True),
          ([(5e-324, 0.0, 1.0, 0.0), (1e-310, 0.0, -2.0, 0.0), (0.0, 0.0, 3.0, 0.0), (1.0, 0.0, 0.0, 0.0)], 3, True)])
def test_c_screens_are_the_array_screens_on_any_floats(curves):
    """The C screens against the array screens on arbitrary float balls — NaN, infinities, subnormals (where
    the eta terms show), huge radii — every curve and every ordered pair: the same answers."""
    rows, degs, polys = zip(*curves)
    ca = _arrays_of(rows, degs, polys)
    small = SmallScreens(ca)
    n = ca.n
    idx = np.arange(n)
    with np.errstate(all="ignore"):
        assert small.monotone(idx.tolist()) == monotone(ca, idx).tolist()
        ii, jj = (np.array(x, dtype=np.int64) for x in zip(*[(i, j) for i in range(n) for j in range(n) if i != j]))
        assert small.apart(ii.tolist(), jj.tolist()) == apart(ca, ii, jj).tolist()
        assert small.joins_h1(ii.tolist(), jj.tolist()) == joins_h1(ca, ii, jj).tolist()


@pytest.mark.parametrize("scale", [10 ** 300, 10 ** 307, 2 ** 1020, 10 ** 400])
def test_small_screens_agree_near_the_float_range(scale):
    """Coordinates whose differences overflow: projections of inf and NaN, which prove nothing."""
    s = Fraction(scale)
    curves = [RationalBezier([[-s, 0], [0, s], [s, 0]]), RationalBezier([[-s, 3 * s], [s, 2 * s]]),
              RationalBezier([[s, -s], [-s, -s / 2], [0, -s], [s / 3, -2 * s]]),
              RationalBezier([[-s, 0], [s, s], [-s, -s], [s, 0]])]
    _same_arrays(curves)
    _same_screens(curves)


@needs_c
def test_c_rows_reuse_a_shared_joint_point_with_its_own_exactness():
    """Consecutive segments sharing their joint point object (as the readers make them): the C rows read it
    once and keep its floats and exactness; the next segment's own points still count. Against the Python
    rows, field by field, for every pattern of exact (dyadic) and inexact (1/3, 10^400) joint points."""
    values = [fmpq(3), fmpq(5, 2), fmpq(1, 3), fmpq(10) ** 400, fmpq(-7, 1024)]
    rnd = random.Random(5)
    for _ in range(60):
        pts = [(rnd.choice(values), rnd.choice(values)) for _ in range(7)]
        curves, k = [], 0
        while k + 1 < len(pts):
            d = rnd.choice([1, 2, 3])
            seg = tuple(pts[k:k + d + 1])
            if len(seg) < 2:
                break
            curves.append(RationalBezier._exact(seg))
            k += len(seg) - 1
        c_rows, py_rows = CurveArrays(curves, kernel=screen_kernel), CurveArrays(curves, kernel=False)
        for key in ("xm", "ym", "xr", "yr", "exact", "poly", "deg"):
            assert getattr(c_rows, key).tobytes() == getattr(py_rows, key).tobytes(), key


def test_a_drawings_joins_are_the_joins_found_from_its_curves():
    """arrange(drawing) takes the joins the Drawing checked; the same glyphs given as curves with explicit
    contours (every join checked by find_joins) give the same joins, records and counts."""
    font = _font("DejaVuSans")
    for g in ("a", "B", "percent", "uni0431"):
        d = certify.io.read_glyphs(font, glyphs=[g])
        groups: dict = {}
        for k, it in enumerate(d.items):
            groups.setdefault((it.path, it.subpath), []).append(k)
        contours = [(ids, d.items[ids[0]].closed) for ids in groups.values()]
        got, want = arrange(d), arrange(d.curves, contours=contours, labels=[(it.path, it.segment) for it in d.items])
        assert got.to_dict()["intersections"] == want.to_dict()["intersections"]
        assert got.stats["joins"] == want.stats["joins"] == len(d.joins()) > 3
        assert got.stats["joins_proved"] == want.stats["joins_proved"]


@needs_c
def test_c_screens_keep_every_eta_term_at_the_edge_of_the_subnormals():
    """Hodographs of a few units of 2^-1074 around 2^-1058 (where the radii's eta terms decide whether a
    projection is proved positive): the C screens against the array screens, vector by vector."""
    from certify.arrangement.screen import UP_C

    eta = 2.0 ** -1074
    rows, degs = [], []
    for k in range(-24, 25):
        for c in (2, 3, 4, 5, 6):
            x = c * UP_C + k * eta
            rows.append([(0.0, 0.0, 0.0, 0.0), (x, 0.0, 0.0, 0.0), (2 * x, 0.0, x, 0.0), (2 * x, 0.0, x, 0.0)])
            degs.append(2)
            rows.append([(0.0, 0.0, 0.0, 0.0), (x, 0.0, 0.0, 0.0), (x, 0.0, x, 0.0), (x, 0.0, x, 0.0)])
            degs.append(2)
    ca = _arrays_of(rows, degs, [True] * len(rows))
    idx = np.arange(ca.n)
    want = monotone(ca, idx).tolist()
    assert SmallScreens(ca).monotone(idx.tolist()) == want
    assert 0 < sum(want) < len(want)  # the edge is inside the range
    ii, jj = idx[:-1], idx[1:]
    assert SmallScreens(ca).joins_h1(ii.tolist(), jj.tolist()) == joins_h1(ca, ii, jj).tolist()


def test_without_the_c_screens_small_jobs_give_the_same_answer(monkeypatch):
    """No compiled screen kernel (a machine without a C compiler): small jobs run the array screens and Python
    rows, with the same answers and counts."""
    from certify.kernel import backend

    glyphs = _glyphs("DejaVuSans", 97)
    want = [arrange(d) for d in glyphs]
    monkeypatch.setattr(backend, "screen_kernel", None)
    for d, w in zip(glyphs, want):
        got = arrange(d)
        assert got.to_dict()["intersections"] == w.to_dict()["intersections"]
        assert got.stats["screened"] == w.stats["screened"]
