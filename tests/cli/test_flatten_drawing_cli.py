"""`certify flatten` on whole drawings (SVG, font --text, JSON lists), the orientation of --svg, the segment
limit, extreme numbers (the crash inputs of issue 17 as regression tests), Ctrl-C."""
from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import xml.etree.ElementTree as ET
from fractions import Fraction
from pathlib import Path

import pytest

from certify import RationalBezier
from certify.cli import main

from flatten_reference import check

NS = "{http://www.w3.org/2000/svg}"
SVG = b"""<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
  <path d="M 10 10 C 40 0 60 0 90 10 L 90 90 Q 50 60 10 90 Z"/>
  <path d="M 20 30 Q 50 60 80 30"/>
</svg>"""


def run(argv, capsys):
    code = main(argv)
    out, err = capsys.readouterr()
    return code, out, err


def one_line_error(code, out, err):
    return code == 2 and out == "" and err.count("\n") == 1 and "Traceback" not in err


def dejavu():
    matplotlib = pytest.importorskip("matplotlib")
    return str(Path(matplotlib.get_data_path()) / "fonts" / "ttf" / "DejaVuSans.ttf")


@pytest.fixture
def drawing(tmp_path):
    p = tmp_path / "d.svg"
    p.write_bytes(SVG)
    return p


@pytest.mark.parametrize("big", ["1e308", "1e200"])
def test_huge_points_are_one_line_or_certified(tmp_path, capsys, big):
    p = tmp_path / "big.json"
    p.write_text(f'{{"points": [[0, 0], [{big}, {big}], [2, 0]]}}')
    code, out, err = run(["flatten", str(p), "--eps", "1e-3"], capsys)
    assert one_line_error(code, out, err) and "eps = 1e-3" in err
    eps = str(float(big) / 1000)
    code, out, err = run(["flatten", str(p), "--eps", eps, "--json"], capsys)
    assert code == 0 and err == ""
    d = json.loads(out)
    curve = RationalBezier([[0, 0], [big, big], [2, 0]])  # the JSON number read exactly, as the reader does
    rep = check(curve, [Fraction(t) for t in d["params"]], [tuple(Fraction(x) for x in q) for q in d["points"]],
                Fraction(eps))
    assert rep.vertices_exact and not rep.violations
    for extra in (["--svg", str(tmp_path / "o.svg")], []):
        code, out, err = run(["flatten", str(p), "--eps", eps] + extra, capsys)
        assert code == 0 and "Traceback" not in err


def test_extreme_weights_and_digits(tmp_path, capsys):
    p = tmp_path / "w.json"
    p.write_text('{"points": [[0, 0], [1, 1], [2, 0]], "weights": [1e300, 1, 1e-300]}')
    code, out, err = run(["flatten", str(p), "--eps", "1e-3", "--json"], capsys)
    assert code == 0 and json.loads(out)["segments"] >= 1
    # 4 000-digit numbers (the JSON reader takes up to Python's 4 300 digits; 10 000-digit integers are
    # checked through the API in tests/flattening/test_flatten_lazy.py)
    q = tmp_path / "digits.json"
    big = "1" + "0" * 4000
    q.write_text(json.dumps({"points": [[0, 0], ["1/" + big, "1/" + big], ["2/" + big, 0]]}))
    code, out, err = run(["flatten", str(q), "--eps", "1/" + big + "000", "--json"], capsys)
    assert code == 0 and "Traceback" not in err
    assert Fraction(json.loads(out)["error"][1]) <= Fraction(1, 10 ** 4003)


def test_tiny_eps_quotes_eps_and_says_why(capsys):
    code, out, err = run(["flatten", "examples/cubic.json", "--eps", "1e-30"], capsys)
    assert one_line_error(code, out, err)
    assert "eps = 1e-30" in err and "noise" in err and "2854495385411919" not in err


def test_segment_limit_refuses_with_the_estimate(capsys):
    code, out, err = run(["flatten", "examples/cubic.json", "--eps", "1e-12"], capsys)
    assert one_line_error(code, out, err)
    assert "about" in err and "--max-segments" in err and "1,000,000" in err
    code, out, err = run(["flatten", "examples/cubic.json", "--eps", "1e-4", "--max-segments", "20"], capsys)
    assert one_line_error(code, out, err) and "20" in err
    code, out, err = run(["flatten", "examples/cubic.json", "--eps", "1e-4", "--max-segments", "0", "--json"], capsys)
    assert code == 0 and json.loads(out)["segments"] > 20
    code, out, err = run(["flatten", "examples/cubic.json", "--eps", "1e-4", "--max-segments", "-1"], capsys)
    assert one_line_error(code, out, err)


def test_svg_drawing_every_curve(drawing, tmp_path, capsys):
    code, out, err = run(["flatten", str(drawing), "--eps", "0.05", "--json"], capsys)
    assert code == 0 and err == ""
    d = json.loads(out)
    assert [(p["path"], p["closed"]) for p in d["polylines"]] == [(0, True), (1, False)]
    assert d["segments"] == sum(p["segments"] for p in d["polylines"])
    # the table, and one curve of it as before
    code, out, _ = run(["flatten", str(drawing), "--eps", "0.05"], capsys)
    assert code == 0 and "polylines" in out
    code, out, _ = run(["flatten", f"{drawing}#0", "--eps", "0.05", "--json"], capsys)
    assert code == 0 and list(json.loads(out))[:4] == ["eps", "method", "criterion", "segments"]


def test_svg_output_overlays_svg_input_unflipped(drawing, tmp_path, capsys):
    out_svg = tmp_path / "flat.svg"
    code, _, _ = run(["flatten", str(drawing), "--eps", "0.05", "--svg", str(out_svg)], capsys)
    assert code == 0
    root = ET.parse(out_svg).getroot()
    assert "scale" not in ET.tostring(root).decode()
    paths = root.findall(f".//{NS}path")
    assert len(paths) == 2 and paths[0].get("d").startswith("M 10 10 L") and paths[0].get("d").endswith("Z")
    ys = [float(y) for y in re.findall(r"[-\d.]+ ([-\d.]+)", paths[0].get("d"))]
    assert min(ys) >= 0 and max(ys) == 90  # the source's coordinates, y down
    x0, y0, w, h = (float(v) for v in root.get("viewBox").split())
    assert y0 < 10 and y0 + h > 90  # the frame holds the drawing as it is


def test_font_text_whole_glyph(tmp_path, capsys):
    font = dejavu()
    code, out, err = run(["flatten", font, "--text", "g", "--eps", "1", "--json"], capsys)
    assert code == 0 and err == ""
    d = json.loads(out)
    assert d["curves"] > 1 and len(d["polylines"]) == 2 and all(p["closed"] for p in d["polylines"])
    out_svg = tmp_path / "g.svg"
    code, _, _ = run(["flatten", font, "--text", "g", "--eps", "1", "--svg", str(out_svg)], capsys)
    root = ET.parse(out_svg).getroot()
    assert root.find(f"{NS}g").get("transform") == "scale(1 -1)"  # font units have y up
    assert len(root.findall(f".//{NS}path")) == 2


def test_json_list_and_stdin_svg(tmp_path, capsys, monkeypatch):
    import io

    p = tmp_path / "many.json"
    p.write_text(json.dumps({"curves": [{"points": [[0, 0], [1, 1], [2, 0]]}, {"points": [[0, 0], [1, 2], [2, 0], [0, 0]]}]}))
    code, out, _ = run(["flatten", str(p), "--eps", "1e-2", "--json"], capsys)
    d = json.loads(out)
    assert code == 0 and [q["closed"] for q in d["polylines"]] == [False, True]

    class Stdin:
        buffer = io.BytesIO(SVG)

    monkeypatch.setattr(sys, "stdin", Stdin)
    out_svg = tmp_path / "s.svg"
    code, out, _ = run(["flatten", "-", "--eps", "0.05", "--svg", str(out_svg)], capsys)
    assert code == 0 and "scale" not in out_svg.read_text()


def test_plot_orientation(drawing, tmp_path, capsys, monkeypatch):
    pytest.importorskip("matplotlib")
    from certify.flattening import output

    seen = []
    real = output.plot_many

    def spy(result, path, title=None, y_down=False):
        seen.append(y_down)
        return real(result, path, title, y_down)

    monkeypatch.setattr(output, "plot_many", spy)
    code, out, _ = run(["flatten", str(drawing), "--eps", "0.05", "--plot", str(tmp_path / "p.png")], capsys)
    assert code == 0 and seen == [True] and (tmp_path / "p.png").read_bytes()[:4] == b"\x89PNG"
    code, out, _ = run(["flatten", dejavu(), "--text", "o", "--eps", "2", "--plot", str(tmp_path / "f.png")], capsys)
    assert code == 0 and seen == [True, False]


def test_ctrl_c_stops_with_one_line_and_130(tmp_path):
    env = dict(os.environ, PYTHONUNBUFFERED="1", CERTIFY_PROGRESS_DELAY="0")  # the first line at once
    proc = subprocess.Popen([sys.executable, "-m", "certify", "flatten", "examples/cubic.json", "--eps", "1e-11",
                             "--max-segments", "0", "--json"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            env=env, cwd=str(Path(__file__).resolve().parents[2]))
    first = proc.stderr.readline().decode()  # the first plain progress line: the run is under way
    assert first.startswith("certify flatten: ") and "percent done" in first
    proc.send_signal(signal.SIGINT)
    try:
        out, err = proc.communicate(timeout=30)  # generous: the run checks between batches of ~10 ms
    except subprocess.TimeoutExpired:
        proc.kill()
        pytest.fail("certify flatten ignored Ctrl-C")
    text = err.decode()
    assert proc.returncode == 130 and text.count("\n") == 1 and "interrupted" in text and "Traceback" not in text
    assert out == b""
