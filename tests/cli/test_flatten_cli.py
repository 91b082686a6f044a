"""`certify flatten`: the --json contract, the table, --svg, --plot, bad input (one line, exit 2), --help."""
from __future__ import annotations

import json
import re
import xml.etree.ElementTree as ET
from fractions import Fraction

import pytest

from certify import RationalBezier
from certify.cli import main

from flatten_reference import check

CUBIC = {"points": [[0, 0], [1, 2], [3, 1], [4, 0]], "weights": [1, 2, 3, "1/2"]}


def run(argv, capsys):
    code = main(argv)
    out, err = capsys.readouterr()
    return code, out, err


@pytest.fixture
def cubic(tmp_path):
    p = tmp_path / "cubic.json"
    p.write_text(json.dumps(CUBIC))
    return p


def test_json_contract(cubic, capsys):
    code, out, err = run(["flatten", str(cubic), "--eps", "0.01", "--json"], capsys)
    assert code == 0 and err == ""
    d = json.loads(out)
    assert list(d) == ["eps", "method", "criterion", "segments", "params", "points", "error", "stats"]
    assert d["eps"] == "1/100" and d["method"] == "greedy" and d["criterion"] == "best"
    assert d["segments"] == len(d["params"]) - 1 == len(d["points"]) - 1
    rational = re.compile(r"^-?\d+(/\d+)?$")
    assert all(rational.match(t) for t in d["params"])
    assert all(rational.match(x) for p in d["points"] for x in p)
    lo, hi = (Fraction(x) for x in d["error"])
    assert 0 < lo <= hi <= Fraction(1, 100)
    assert isinstance(d["stats"], dict) and d["stats"]["seconds"] >= 0
    # the printed polyline really is within eps (independent check)
    curve = RationalBezier(CUBIC["points"], CUBIC["weights"])
    rep = check(curve, [Fraction(t) for t in d["params"]], [tuple(Fraction(x) for x in p) for p in d["points"]],
                Fraction(1, 100))
    assert rep.vertices_exact and not rep.violations


@pytest.mark.parametrize("eps", ["1/300", "3e-3", "0.0025"])
def test_eps_is_read_exactly(cubic, capsys, eps):
    code, out, _ = run(["flatten", str(cubic), "--eps", eps, "--json", "--method", "adaptive",
                        "--criterion", "zhang_wang"], capsys)
    d = json.loads(out)
    assert code == 0 and Fraction(d["eps"]) == Fraction(eps)
    assert d["method"] == "adaptive" and d["criterion"] == "zhang_wang"
    assert Fraction(d["error"][1]) <= Fraction(eps)


def test_table(cubic, capsys):
    code, out, err = run(["flatten", str(cubic), "--eps", "1e-2"], capsys)
    assert code == 0 and err == ""
    for word in ("segments", "error", "time", "greedy", "best", "1/100"):
        assert word in out


@pytest.mark.parametrize("eps", ["0", "-1", "nan", "NaN", "inf", "abc", "1/0", ""])
def test_bad_eps_is_one_line_and_exit_2(cubic, capsys, eps):
    code, out, err = run(["flatten", str(cubic), "--eps", eps], capsys)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and "eps" in err and "Traceback" not in err


@pytest.mark.parametrize("args", [["--criterion", "eq12"], ["--criterion", "bogus"]])
def test_bad_criterion_is_one_line(cubic, capsys, args):
    code, out, err = run(["flatten", str(cubic), "--eps", "1e-2"] + args, capsys)
    assert code == 2 and err.count("\n") == 1 and "criterion" in err


def test_missing_file_and_3d_svg(tmp_path, capsys):
    code, _, err = run(["flatten", str(tmp_path / "none.json"), "--eps", "1e-2"], capsys)
    assert code == 2 and err.count("\n") == 1
    p = tmp_path / "space.json"
    p.write_text(json.dumps({"points": [[0, 0, 0], [1, 2, 1], [3, 1, 2]]}))
    code, _, err = run(["flatten", str(p), "--eps", "1e-2", "--svg", str(tmp_path / "x.svg")], capsys)
    assert code == 2 and "planar" in err and err.count("\n") == 1
    code, out, _ = run(["flatten", str(p), "--eps", "1e-2", "--json"], capsys)
    assert code == 0 and len(json.loads(out)["points"][0]) == 3


def test_svg(cubic, tmp_path, capsys):
    out_svg = tmp_path / "out.svg"
    code, _, _ = run(["flatten", str(cubic), "--eps", "1/50", "--svg", str(out_svg)], capsys)
    assert code == 0
    root = ET.parse(out_svg).getroot()
    path = root.find(".//{http://www.w3.org/2000/svg}path")
    nums = [float(x) for x in re.findall(r"-?[\d.]+(?:e-?\d+)?", path.get("d"))]
    code, out, _ = run(["flatten", str(cubic), "--eps", "1/50", "--json"], capsys)
    pts = [[float(Fraction(x)) for x in p] for p in json.loads(out)["points"]]
    assert len(nums) == 2 * len(pts)
    assert all(abs(a - b) <= 1e-15 * max(1.0, abs(b)) for a, b in zip(nums, [c for p in pts for c in p]))
    assert path.get("d").startswith("M 0 0 L")  # the first vertex (0, 0) is written exactly


def test_svg_numbers_are_exact_when_they_terminate():
    from certify.flattening.output import svg_number

    assert svg_number(Fraction(3, 8)) == "0.375"
    assert svg_number(Fraction(-5, 4)) == "-1.25"
    assert svg_number(Fraction(1, 3)) == "0.33333333333333333"
    assert Fraction(svg_number(Fraction(2, 3))) - Fraction(2, 3) < Fraction(1, 10 ** 16)


def test_plot(cubic, tmp_path, capsys):
    pytest.importorskip("matplotlib")
    png = tmp_path / "out.png"
    code, out, _ = run(["flatten", str(cubic), "--eps", "1/50", "--plot", str(png)], capsys)
    assert code == 0 and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and "plot written" in out


def test_plot_without_matplotlib_is_one_line(cubic, tmp_path, capsys, monkeypatch):
    from hidden_module import hide

    hide(monkeypatch, "matplotlib")
    code, out, err = run(["flatten", str(cubic), "--eps", "1/50", "--plot", str(tmp_path / "x.png")], capsys)
    assert code == 2 and err.count("\n") == 1 and "pip install matplotlib" in err


def test_help_teaches(capsys):
    with pytest.raises(SystemExit):
        main(["flatten", "--help"])
    out = capsys.readouterr().out
    for word in ("examples:", "certify flatten", "--eps", "greedy", "adaptive", "uniform", "zhang_wang", "true"):
        assert word in out
