"""The batched arrange pipeline: the float screens (certify.arrangement.screen) give exactly the answer of the
exact per-pair path (``screen=False``) on random and real inputs, each screen's proof implies the exact
test it replaces, the stream of candidate pairs is the full set, max_crossings stops and reports, and the
numpy / float-mid exports match the certified balls."""
from __future__ import annotations

import math
import random
from concurrent.futures import ProcessPoolExecutor
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from flint import fmpq

from certify import InvalidCurveError, RationalBezier, arrange
from certify.arrangement.broad import brute_pairs, control_box, hulls_disjoint, sweep_chunks
from certify.arrangement.monotone import Hodograph
from certify.arrangement.pairs import prove_join
from certify.arrangement.screen import CurveArrays, apart, hulls_meet, joins_h1, monotone
from certify.arrangement import selfx
from certify.arrangement.selfx import self_intersections
from certify.kernel.balls import exact
from processes import cpu_seconds

DATA = Path(__file__).resolve().parents[1] / "data" / "arrange"
TOL = 2.0 ** -40


def short_cubics(n: int, seed: int, rational: float = 0.0) -> list:
    """n cubics of extent ~2/sqrt(n) in the unit square (6-decimal coordinates, exact)."""
    rnd = random.Random(seed)
    size = 1 / n ** 0.5
    out = []
    for _ in range(n):
        x, y = rnd.random(), rnd.random()
        pts = [[Fraction(f"{x + rnd.uniform(-size, size):.6f}"), Fraction(f"{y + rnd.uniform(-size, size):.6f}")]
               for _ in range(4)]
        ws = [1, Fraction(rnd.randint(1, 8), 4), Fraction(rnd.randint(1, 8), 4), 1] if rnd.random() < rational else None
        out.append(RationalBezier(pts, ws))
    return out


def mixed(n: int, seed: int) -> list:
    """Degree 1-3 curves on a small integer grid: many touchings, shared end points, collinear data."""
    rnd = random.Random(seed)
    out = []
    while len(out) < n:
        deg = rnd.choice((1, 2, 3))
        pts = [[rnd.randint(0, 6), rnd.randint(0, 6)] for _ in range(deg + 1)]
        if len({tuple(p) for p in pts}) > 1:
            out.append(RationalBezier(pts))
    return out


def _answer(res) -> tuple:
    d = res.to_dict()
    return d["intersections"], d["overlaps"], d["complete"]


def _ring(n, seed):
    """A smooth closed contour of n quadratics (control points outside a circle, jittered), integer data."""
    import math

    rnd = random.Random(seed)
    on = [(round(1000 * math.cos(2 * math.pi * k / n)), round(1000 * math.sin(2 * math.pi * k / n))) for k in range(n)]
    segs = []
    for k in range(n):
        p, q = on[k], on[(k + 1) % n]
        c = (round(1.02 * (p[0] + q[0]) / 2) + rnd.randint(-5, 5), round(1.02 * (p[1] + q[1]) / 2) + rnd.randint(-5, 5))
        segs.append(RationalBezier([p, c, q]))
    return segs


def _polyline(n, seed):
    rnd = random.Random(seed)
    pts = [[rnd.randint(0, 20), rnd.randint(0, 20)] for _ in range(n + 1)]
    segs = [RationalBezier([pts[k], [rnd.randint(0, 20), rnd.randint(0, 20)], pts[k + 1]])
            for k in range(n) if pts[k] != pts[k + 1]]
    return segs


@pytest.mark.parametrize("curves", [short_cubics(60, 1), short_cubics(60, 2, rational=0.3), mixed(40, 3),
                                    pytest.param(mixed(40, 4), marks=pytest.mark.slow)],
                         ids=["cubics", "rational cubics", "grid", "grid2"])
def test_screens_give_the_exact_path_s_answer(curves):
    fast, slow = arrange(curves), arrange(curves, screen=False)
    assert _answer(fast) == _answer(slow)
    assert fast.stats["candidate_pairs"] == slow.stats["candidate_pairs"]
    assert sum(fast.stats["screened"].values()) > 0 and sum(slow.stats["screened"].values()) == 0
    assert fast.stats["intersect_calls"] <= slow.stats["intersect_calls"]


def test_the_no_loop_screen_in_a_job_gives_the_exact_path_s_answer(monkeypatch):
    """A job beyond the small-job size screens cubics with the float closed form (screen.no_loop): the same
    self-intersections as the exact path, and the curves it settles counted as closed-form ones."""
    rng = np.random.default_rng(5)
    curves = [RationalBezier(c) for c in rng.random((150, 1, 2)) + rng.uniform(-0.08, 0.08, (150, 4, 2))]
    fast, slow = arrange(curves), arrange(curves, screen=False)
    assert _answer(fast) == _answer(slow) and fast.self_intersections
    assert fast.stats["screened"]["no_loop"] > 20
    assert fast.stats["self_closed_form"] + fast.stats["screened"]["injective"] == slow.stats["self_closed_form"]
    monkeypatch.setattr(selfx, "CLOSED_FORM", False)  # the general path only: no closed form, in floats either
    general = arrange(curves)
    assert general.stats["screened"]["no_loop"] == 0 == general.stats["self_closed_form"]


def test_screens_on_contours_with_joins():
    segs = _polyline(30, 5)
    contour = [(list(range(len(segs))), segs[-1].points[-1] == segs[0].points[0])]
    fast, slow = arrange(segs, contours=contour), arrange(segs, contours=contour, screen=False)
    assert _answer(fast) == _answer(slow)
    assert fast.stats["joins_proved"] == slow.stats["joins_proved"]


@pytest.mark.parametrize("name", ["shapes.svg", "knot.svg", "tangent.svg"])
def test_screens_on_the_svg_drawings(name):
    import certify.io

    d = certify.io.read(str(DATA / name))
    assert _answer(arrange(d)) == _answer(arrange(d, screen=False))


def test_screens_on_font_glyphs():
    pytest.importorskip("fontTools")
    matplotlib = pytest.importorskip("matplotlib")
    import certify.io

    font = Path(matplotlib.get_data_path()) / "fonts" / "ttf" / "DejaVuSans.ttf"
    d = certify.io.read_glyphs(str(font), "g&@B8S%Qx")
    fast, slow = arrange(d), arrange(d, screen=False)
    assert _answer(fast) == _answer(slow) and fast.stats["screened"]["joins"] > 0


def test_each_proof_implies_the_exact_test_it_replaces():
    curves = short_cubics(200, 7) + mixed(60, 8)
    ca = CurveArrays(curves)
    pairs = np.array(brute_pairs([control_box(c) for c in curves]), dtype=np.int64)
    sep = apart(ca, pairs[:, 0], pairs[:, 1])
    assert sep.sum() > 20
    for (i, j), s in zip(pairs.tolist(), sep.tolist()):
        if s:
            assert hulls_disjoint(curves[i].points, curves[j].points)
    meet = hulls_meet(ca, pairs[:, 0], pairs[:, 1])
    assert meet.sum() > 20 and not (meet & sep).any()
    for (i, j), m in zip(pairs.tolist(), meet.tolist()):
        if m:
            assert not hulls_disjoint(curves[i].points, curves[j].points)
    idx = np.arange(len(curves))
    mono = monotone(ca, idx)
    assert mono.sum() > 20
    for i in np.flatnonzero(mono)[:40]:
        boxes, overlaps, ok = self_intersections(curves[i], TOL)
        assert boxes == [] and overlaps == [] and ok
    segs = _polyline(40, 9) + _ring(24, 10)
    a = np.arange(len(segs) - 1)
    h1 = joins_h1(CurveArrays(segs), a, a + 1)
    assert h1.sum() > 10
    wmin = fmpq(1, 2 ** 42)
    for k, ok in enumerate(h1.tolist()):
        if ok and segs[k].points[-1] == segs[k + 1].points[0]:
            assert prove_join(segs[k], segs[k + 1], Hodograph(segs[k]), Hodograph(segs[k + 1]), wmin) == 1


def test_screens_refuse_out_of_range_data():
    big = RationalBezier([[0, 0], [10 ** 400, 1], [2, 3]])
    ca = CurveArrays([big, RationalBezier([[5, 5], [6, 5]])])
    assert not apart(ca, np.array([0]), np.array([1]))[0]
    assert not monotone(ca, np.array([0]))[0]


def test_the_stream_of_pairs_is_the_full_set():
    rnd = random.Random(3)
    boxes = []
    for _ in range(400):
        x, y = rnd.uniform(0, 10), rnd.uniform(0, 10)
        boxes.append((x, y, x + rnd.uniform(0, 2), y + rnd.uniform(0, 2)))
    for chunk in (1, 7, 1 << 20):
        got = sorted((int(a), int(b)) for pa, pb in sweep_chunks(boxes, chunk) for a, b in zip(pa, pb))
        assert got == brute_pairs(boxes)


def test_process_pool_agrees_with_the_screens():
    curves = short_cubics(80, 11)
    seq = arrange(curves)
    with ProcessPoolExecutor(2) as ex:
        par = arrange(curves, executor=ex)
    assert _answer(seq) == _answer(par)


def test_max_crossings_stops_and_reports():
    curves = short_cubics(150, 12)
    full = arrange(curves)
    assert full.complete and full.reason is None and "stopped" not in full.stats
    n = len(full.crossings)
    assert n > 10
    part = arrange(curves, max_crossings=5)
    assert not part.complete and part.reason and "max_crossings" in part.reason
    assert part.stats["stopped"] == part.reason and part.to_dict()["reason"] == part.reason
    assert 5 <= len(part.crossings) < n
    whole = {repr(x.to_dict()) for x in full.intersections}
    assert all(repr(x.to_dict()) in whole for x in part.intersections)  # what was found, as in the full answer
    assert arrange(curves, max_crossings=n).complete  # the limit reached with nothing left: complete
    for bad in (-1, 1.5, True, "3"):
        with pytest.raises(InvalidCurveError):
            arrange(curves, max_crossings=bad)


def test_progress_reaches_the_total():
    curves = short_cubics(50, 13)
    seen = []
    arrange(curves, progress=lambda done, total: seen.append((done, total)))
    assert seen and seen[-1][0] == seen[-1][1] and all(d <= t for d, t in seen)
    assert [d for d, _ in seen] == sorted(d for d, _ in seen)


def test_to_numpy_and_mid():
    curves = short_cubics(60, 14)
    res = arrange(curves)
    arr = res.to_numpy()
    assert len(arr["t"]) == len(res.intersections) > 0 and arr["t"].dtype == np.float64
    for k, x in enumerate(res.intersections):
        for key, ball in (("t", x.t), ("s", x.s), ("x", x.point[0]), ("y", x.point[1])):
            v = float(arr[key][k])  # the float nearest to the ball's midpoint
            mid = Fraction(int(exact(ball.mid()).p), int(exact(ball.mid()).q))
            assert abs(Fraction(v) - mid) <= Fraction(math.ulp(v)) / 2
        assert arr["t_rad"][k] >= float(x.t.rad())
        d = x.to_dict()
        assert d["mid"]["t"] == arr["t"][k] and d["mid"]["point"] == [arr["x"][k], arr["y"][k]]
        lo, hi = (Fraction(v) for v in d["t"])
        assert lo - Fraction(math.ulp(hi)) <= Fraction(d["mid"]["t"]) <= hi + Fraction(math.ulp(hi))


def test_ctrl_c_stops_the_cli_with_one_line_and_130(tmp_path):
    """SIGINT during a long arrange: exit 130 and one line on stderr (no traceback). The time it takes is
    measured nowhere; the generous timeout only guards the test run."""
    import signal
    import subprocess
    import sys
    import time

    rnd = random.Random(17)
    d = ["M 0 0"] + ["C " + " ".join(str(rnd.randint(0, 1000)) for _ in range(6)) for _ in range(600)]
    svg = tmp_path / "many.svg"
    svg.write_text(f'<svg xmlns="http://www.w3.org/2000/svg"><path d="{" ".join(d)}"/></svg>')
    proc = subprocess.Popen([sys.executable, "-m", "certify", "arrange", str(svg), "--json"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60  # a safety net only: wait for one CPU second of the command's own work
    while time.monotonic() < deadline and proc.poll() is None and cpu_seconds(proc.pid) < 1.0:
        time.sleep(0.05)
    if proc.poll() is not None:
        pytest.skip("the run finished before the signal")
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 130
    assert "Traceback" not in err and [x for x in err.splitlines() if "interrupted" in x] == [
        "certify arrange: interrupted by SIGINT"], err[-2000:]


def test_the_float_batch_gives_the_per_pair_answer(monkeypatch):
    """Pairs decided by the batched float search (.floatpairs) get the per-pair path's records, exactly."""
    from certify.arrangement import job

    curves = short_cubics(120, 11)
    fast = arrange(curves)
    monkeypatch.setattr(job, "FLOAT_BATCH", False)
    slow = arrange(curves)
    assert _answer(fast) == _answer(slow)
    assert fast.stats["screened"]["float_apart"] > 20 and fast.stats["screened"]["float_crossings"] > 5
    assert slow.stats["screened"]["float_apart"] == 0
    assert fast.stats["intersect_calls"] < slow.stats["intersect_calls"]


def test_float_batch_eligibility_from_the_arrays_is_the_curves():
    """FloatPairs reads eligibility (polynomial, degree 2 or 3) from the job's CurveArrays: the same as
    batch.eligible on each curve, for lines, quartics, rational and equal-but-not-1 weights."""
    from certify.arrangement.floatpairs import FloatPairs
    from certify.intersection.batch import eligible

    rnd = random.Random(3)
    curves = []
    for _ in range(80):
        d = rnd.choice([1, 2, 3, 4])
        w = rnd.choice([None, "same", "mixed"])
        ws = None if w is None else ([2] * (d + 1) if w == "same" else [rnd.choice([1, 2]) for _ in range(d + 1)])
        curves.append(RationalBezier([[rnd.randint(-9, 9), rnd.randint(-9, 9)] for _ in range(d + 1)], weights=ws))
    got = FloatPairs(curves, TOL, CurveArrays(curves)).eligible().tolist()
    assert got == [eligible(c) for c in curves] == FloatPairs(curves, TOL).eligible().tolist()
    assert 10 < sum(got) < 70
