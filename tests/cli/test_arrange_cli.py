"""`certify arrange`: the --json contract, the table, stdin, --plot, --jobs, errors."""
from __future__ import annotations

import io
import json
from fractions import Fraction

import pytest

from certify.cli import main

CURVES = {"curves": [
    {"points": [[0, 0], [3, 3], [-1, 3], [2, 0]]},          # a loop: one self-intersection
    {"points": [[0, 0], [1, 1], [0, 1], [1, 0]]},           # a cusp: a cluster
    {"points": [["-1", "0.5"], [3, "0.5"]]},                # a line across both
    {"points": [[0, 2], [1, 3], [2, 2]], "weights": [1, "1/2", 1]},
]}


@pytest.fixture()
def curves_file(tmp_path):
    p = tmp_path / "curves.json"
    p.write_text(json.dumps(CURVES))
    return p


def _run(capsys, *argv):
    code = main(["arrange", *argv])
    out = capsys.readouterr()
    return code, out.out, out.err


def _interval(x):
    assert isinstance(x, list) and len(x) == 2 and all(isinstance(v, str) for v in x)
    lo, hi = Fraction(x[0]), Fraction(x[1])
    assert lo <= hi
    return lo, hi


def test_json_contract(curves_file, capsys):
    code, out, _ = _run(capsys, str(curves_file), "--json")
    assert code == 0
    d = json.loads(out)
    assert set(d) == {"curves", "intersections", "overlaps", "complete", "stats"}
    assert d["curves"] == [{"id": i, "path": i, "segment": 0, "degree": deg} for i, deg in enumerate((3, 3, 1, 2))]
    assert d["complete"] is True and isinstance(d["stats"], dict)
    assert d["intersections"]
    for x in d["intersections"]:
        assert set(x) == {"a", "b", "t", "s", "point", "status", "join"}
        assert isinstance(x["a"], int) and isinstance(x["b"], int) and x["a"] <= x["b"]
        assert x["status"] in ("unique", "cluster") and x["join"] is False
        t, s = _interval(x["t"]), _interval(x["s"])
        assert len(x["point"]) == 2
        for c in x["point"]:
            _interval(c)
        if x["a"] == x["b"]:  # a self-intersection: t before s (a cusp cluster: the same interval)
            assert t[0] <= s[0] and t[1] <= s[1]
            if x["status"] == "unique":
                assert t[1] < s[0]
    for o in d["overlaps"]:
        assert set(o) == {"a", "b", "t", "s"}
    selfs = [x for x in d["intersections"] if x["a"] == x["b"]]
    assert {(x["a"], x["status"]) for x in selfs} == {(0, "unique"), (1, "cluster")}
    st = d["stats"]
    assert st["all_pairs"] == 6 and st["candidate_pairs"] <= 6 and st["curves"] == 4


def test_stdin_and_table(curves_file, capsys, monkeypatch):
    monkeypatch.setattr("sys.stdin", io.TextIOWrapper(io.BytesIO(curves_file.read_bytes())))
    code, out, _ = _run(capsys, "-", "--json")
    assert code == 0 and json.loads(out)["intersections"]
    code, out, _ = _run(capsys, str(curves_file))
    assert code == 0 and "complete: true" in out and "self" in out


def test_plot(curves_file, tmp_path, capsys):
    pytest.importorskip("matplotlib")
    png = tmp_path / "a.png"
    code, out, _ = _run(capsys, str(curves_file), "--plot", str(png))
    assert code == 0 and png.stat().st_size > 1000


def test_jobs_gives_the_same_json(curves_file, capsys):
    _, one, _ = _run(capsys, str(curves_file), "--json")
    code, two, _ = _run(capsys, str(curves_file), "--json", "--jobs", "2")
    assert code == 0
    a, b = json.loads(one), json.loads(two)
    assert a["intersections"] == b["intersections"] and b["stats"]["jobs"] == 2


@pytest.mark.parametrize("content, argv, message", [
    (None, [], "cannot read"),
    ("{", [], "not valid JSON"),
    ('[1, 2]', [], "in.json"),
    ('{"curves": [{"points": [[0, 0]]}]}', [], "in.json"),
    (json.dumps(CURVES), ["--tol", "abc"], "--tol"),
    (json.dumps(CURVES), ["--tol", "2"], "tol"),
    (json.dumps(CURVES), ["--jobs", "0"], "--jobs"),
    (json.dumps(CURVES), ["--text", "Hi"], "font"),
])
def test_bad_input_is_one_line(tmp_path, capsys, content, argv, message):
    p = tmp_path / "in.json"
    if content is not None:
        p.write_text(content)
    code, out, err = _run(capsys, str(p), *argv)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith("certify arrange: error:") and message in err


def test_scheduler_without_distributed_is_one_line(curves_file, capsys, monkeypatch):
    import sys

    monkeypatch.setitem(sys.modules, "distributed", None)  # import distributed -> ImportError
    code, out, err = _run(capsys, str(curves_file), "--scheduler", "tcp://127.0.0.1:8786")
    assert code == 2 and out == "" and err.count("\n") == 1 and "certify[dask]" in err


def test_jobs_and_scheduler_together_is_an_error(curves_file, capsys):
    code, _, err = _run(capsys, str(curves_file), "--jobs", "2", "--scheduler", "tcp://127.0.0.1:8786")
    assert code == 2 and "not both" in err
