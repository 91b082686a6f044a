"""The CLI reads every input kind: .json, .svg, fonts with --text, FILE#ID, stdin; --version; clear errors."""
from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from certify import __version__
from certify.cli import main
from cli_runner import run_cli

matplotlib = pytest.importorskip("matplotlib")
DEJAVU = os.path.join(matplotlib.get_data_path(), "fonts", "ttf", "DejaVuSans.ttf")
SVG = ('<svg xmlns="http://www.w3.org/2000/svg"><path d="M0 0 C 1 2 3 1 4 0"/>'
       '<path d="M0 1 L 4 1"/><circle cx="2" cy="0" r="1"/></svg>')


def run(args, stdin: bytes | None = None):
    return run_cli(args, stdin=stdin)


def test_version():
    rc, out, _ = run(["--version"])
    assert rc == 0 and out.strip() == f"certify {__version__}"


def test_bound_svg_each_curve_and_one(tmp_path, capsys):
    f = tmp_path / "d.svg"
    f.write_text(SVG)
    assert main(["bound", str(f), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert [c["id"] for c in data["curves"]] == list(range(6))
    assert [(c["path"], c["segment"], c["degree"]) for c in data["curves"]] == [
        (0, 0, 3), (1, 0, 1), (2, 0, 2), (2, 1, 2), (2, 2, 2), (2, 3, 2)]
    assert main(["bound", f"{f}#0", "--json"]) == 0
    one = json.loads(capsys.readouterr().out)
    assert main(["bound", str(f), "--curve", "0", "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == one == {k: v for k, v in data["curves"][0].items()
                                                          if k in one}
    j = tmp_path / "c.json"
    j.write_text('{"points": [[0, 0], [1, 2], [3, 1], [4, 0]]}')
    assert main(["bound", str(j), "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == one  # the SVG cubic is the JSON cubic


def test_bound_stdin_json_and_svg():
    rc, out, err = run(["bound", "-", "--json"], b'{"points": [[0, 0], [1, 2], [2, 0]]}')
    assert rc == 0, err
    assert json.loads(out)["degree"] == 2
    rc, out, err = run(["bound", "-", "--curve", "0", "--json"], SVG.encode())
    assert rc == 0, err
    assert json.loads(out)["degree"] == 3


def test_bound_font(capsys):
    assert main(["bound", DEJAVU, "--text", "o", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["curves"] and {c["degree"] for c in data["curves"]} <= {1, 2}


@pytest.mark.parametrize("args,stdin,message", [
    (["bound", DEJAVU], None, "--text"),
    (["bound", "missing.svg"], None, "cannot read"),
    (["bound", "-"], b"", "empty"),
    (["bound", "-"], b"hello", "cannot tell the format"),
    (["bound", "-"], b"<svg><path d='M 0 0 L'/></svg>", "a number was expected"),
    (["bound", "-", "--text", "a"], b'{"points": [[0, 0], [1, 1]]}', "for fonts"),
    (["bound", "-"], SVG.encode(), "choose one|holds 6 curves"),
    (["bound", "-", "--curve", "9"], SVG.encode(), "holds curves 0..5"),
    (["bound", "-", "--tolerance", "-1"], SVG.encode(), "--svg-error must be > 0"),
])
def test_errors_one_line(args, stdin, message):
    if args[1] == "-" and "--curve" not in args and "choose" in message:
        args = ["intersect", "-", "-"]  # intersect needs one curve per argument
    rc, out, err = run(args, stdin)
    assert rc == 2, (out, err)
    lines = [line for line in err.splitlines() if not line.startswith("note:")]
    assert len(lines) == 1 and "Traceback" not in err
    assert any(m in lines[0] for m in message.split("|")), lines


def test_intersect_reads_svg_curves(tmp_path):
    f = tmp_path / "d.svg"
    f.write_text(SVG)
    png = tmp_path / "x.png"
    rc, out, err = run(["intersect", f"{f}#0", f"{f}#1", "--json", "--plot", str(png)])
    assert rc == 0, err
    data = json.loads(out)
    assert len(data["intersections"]) == 2 and data["complete"] and png.stat().st_size > 1000


def test_plot_without_matplotlib(tmp_path, monkeypatch, capsys):
    from hidden_module import hide

    from certify.intersection import plot as plot_module

    hide(monkeypatch, "matplotlib")
    with pytest.raises(ImportError, match=r'pip install matplotlib \(in a clone of certify: pip install -e "\.\[plot\]"\)'):
        plot_module.pyplot()
    a = tmp_path / "a.json"
    a.write_text('{"points": [[0, 0], [1, 1]]}')
    b = tmp_path / "b.json"
    b.write_text('{"points": [[0, 1], [1, 0]]}')
    assert main(["intersect", str(a), str(b), "--plot", str(tmp_path / "p.png")]) == 2
    err = capsys.readouterr().err
    assert 'pip install matplotlib' in err and 'pip install -e ".[plot]"' in err and err.count("\n") == 1
    assert 'certify[plot]' not in err  # not on PyPI: fails for a user of a clone


@pytest.mark.parametrize("args", [
    pytest.param(["bound", "examples/arrange.json", "--json"], marks=pytest.mark.slow),
    ["bound", "examples/arrange.json"],
    pytest.param(["bound", "examples/cubic.json"], marks=pytest.mark.slow),
    ["intersect", "examples/quarter_circle.json", "examples/wave.json"],
    pytest.param(["arrange", "examples/arrange.json", "--json"], marks=pytest.mark.slow),
    ["verify", "--only", "eq12", "--samples", "0"],
    ["intersect", "examples/arrange.json#0", "examples/arrange.json#1", "--json"],
    ["flatten", "examples/cubic.json", "--eps", "1e-6", "--json"],
    ["arrange", "examples/arrange.json"],
])
def test_a_closed_pipe_ends_quietly(args):
    """`certify ... | head -c 0`: no traceback and no 'Broken pipe' message, and every command exits as
    `certify verify` does: with the code it would have had (0), the reader having taken what it wanted."""
    root = os.path.dirname(os.path.dirname(os.path.dirname(__file__)))
    r, w = os.pipe()
    os.close(r)  # the reader is gone before the first write: every write fails (EPIPE)
    try:
        proc = subprocess.run([sys.executable, "-m", "certify", *args], stdout=w, stderr=subprocess.PIPE,
                              cwd=root, timeout=600)
    finally:
        os.close(w)
    err = proc.stderr.decode()
    assert "Traceback" not in err and "Broken pipe" not in err and "BrokenPipe" not in err, err
    assert proc.returncode == 0, (proc.returncode, err)
