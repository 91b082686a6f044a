"""The output conventions shared by `certify bound`, `intersect` and `arrange` (certify/cli/output.py):
plain uncut tables off a terminal, one line for an empty result, option names, errors naming the file,
Ctrl-C / SIGTERM, the degree guard of `bound`, and extreme numbers (1e±308, weights 1e±300, 10 000 digits)
as regression tests of the crashes of issue 17."""
from __future__ import annotations

import json
import os
import random
import re
import signal
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import pytest

from certify.cli.output import Output, plain_table
from cli_runner import run_cli

ROOT = Path(__file__).resolve().parents[2]
BIG = "9" * 10_000  # a 10 000-digit integer: beyond Python's default 4300-digit str/int limit


def run(args, stdin: bytes | None = None, env=None):
    return run_cli(args, stdin=stdin, env=env)


def write(tmp_path, name: str, data) -> str:
    p = tmp_path / name
    p.write_text(data if isinstance(data, str) else json.dumps(data))
    return str(p)


def one_line_error(code: int, err: str, *names: str) -> str:
    """Exit 2 with exactly one line on stderr (notes aside), no traceback, naming every one of ``names``."""
    assert code == 2, err
    assert "Traceback" not in err, err
    lines = [ln for ln in err.splitlines() if not ln.startswith("note:")]
    assert len(lines) == 1, err
    for n in names:
        assert n in lines[0], (n, lines[0])
    return lines[0]


# --- the output layer itself ---------------------------------------------------------------------------------

def test_plain_table_pads_and_never_cuts():
    long = "0." + "1" * 70
    text = plain_table("a title that is longer than eighty columns " + "x" * 60, [("#", "right"), ("value", "left")],
                       [["1", long], ["10", ("short", "red")]])
    lines = text.splitlines()
    assert lines[0].endswith("x" * 60)  # the title on one line
    assert long in lines[3] and "…" not in text
    assert lines[3].index(long) == lines[4].index("short")  # one column start for every row
    assert lines[3].startswith(" 1") and lines[4].startswith("10")  # right-justified


def test_empty_result_is_one_line(capsys):
    Output(terminal=False).table("t", [("a", "left")], [], empty="no intersections")
    assert capsys.readouterr().out == "no intersections\n"


def test_intersect_empty_result_line(tmp_path):
    a = write(tmp_path, "a.json", {"points": [[0, 0], [1, 0]]})
    b = write(tmp_path, "b.json", {"points": [[0, 1], [1, 1]]})
    code, out, err = run(["intersect", a, b])
    assert code == 0, err
    lines = out.splitlines()
    assert lines[0] == "no intersections" and "complete: true" in lines[1] and len(lines) == 2


def test_arrange_empty_result_line(tmp_path):
    f = write(tmp_path, "c.json", {"curves": [{"points": [[0, 0], [1, 0]]}, {"points": [[0, 1], [1, 1]]}]})
    code, out, err = run(["arrange", f])
    assert code == 0, err
    assert out.splitlines()[0] == "no intersections other than joins"


# --- off a terminal: plain, uncut ---------------------------------------------------------------------------

def _midpoint_cells(line: str) -> list[str]:
    return re.findall(r"(-?\d+(?:\.\d+)?(?:e[-+]?\d+)?) ± ", line)


def test_intersect_table_off_a_terminal_is_uncut_and_agrees_with_json():
    """COLUMNS=40 (as a narrow CI log): still one row per intersection, every midpoint whole, inside the
    rigorous --json interval of the same run."""
    args = ["intersect", "examples/quarter_circle.json", "examples/wave.json"]
    code, out, err = run(args, env={"COLUMNS": "40"})
    assert code == 0, err
    assert "…" not in out and "┃" not in out and "│" not in out
    assert out.splitlines()[0] == "intersections of examples/quarter_circle.json (t) and examples/wave.json (s)"
    rows = [ln for ln in out.splitlines() if re.match(r"^\d+\s+(unique|cluster)", ln)]
    doc = json.loads(run(args + ["--json"])[1])
    assert len(rows) == len(doc["intersections"]) == 3
    for row, x in zip(rows, doc["intersections"]):
        mids = _midpoint_cells(row)
        assert len(mids) == 4  # t, s, x, y in one line
        for mid, iv in zip(mids, [x["t"], x["s"], *x["point"]]):
            lo, hi = Fraction(iv[0]), Fraction(iv[1])
            assert lo - Fraction(1, 10**11) <= Fraction(mid) <= hi + Fraction(1, 10**11)


def test_bound_table_off_a_terminal_is_uncut():
    code, out, err = run(["bound", "examples/cubic.json"], env={"COLUMNS": "40"})
    assert code == 0, err
    assert "…" not in out and "┃" not in out
    assert "height bounds: h(t) <= value for all t in [0, 1]" in out.splitlines()
    assert any(ln.startswith("eq16 ") and "(16) Thm 3c, m>=7/3" in ln for ln in out.splitlines())
    best = json.loads(run(["bound", "examples/cubic.json", "--json"])[1])["bounds"]["best"]
    shown = next(ln for ln in out.splitlines() if ln.startswith("best ")).split()[2]
    assert Fraction(best[0]) <= Fraction(shown) + Fraction(1, 10**10)  # rounded up, 12 digits


def test_arrange_font_table_off_a_terminal():
    """A real font (DejaVu Sans, shipped with matplotlib): labels 'id (path:seg)' kept whole off a terminal."""
    matplotlib = pytest.importorskip("matplotlib")
    font = os.path.join(matplotlib.get_data_path(), "fonts", "ttf", "DejaVuSans.ttf")
    code, out, err = run(["arrange", font, "--text", "Ag", "--all"], env={"COLUMNS": "40"})
    assert code == 0, err
    assert "…" not in out and "join" in out
    rows = [ln for ln in out.splitlines() if re.match(r"^\s*\d+\s+\d+ \(\d+:\d+\)", ln)]
    assert rows and all(len(re.findall(r"\d+ \(\d+:\d+\)", r)) == 2 for r in rows)


# --- option names and messages ------------------------------------------------------------------------------

SVG_ARC = ('<svg xmlns="http://www.w3.org/2000/svg"><path d="M 0 0 A 5 3 30 0 1 8 2"/>'
           '<path d="M 0 1 L 9 1"/></svg>')


def test_svg_error_and_its_old_spelling_agree(tmp_path):
    f = write(tmp_path, "arc.svg", SVG_ARC)
    new = run(["bound", f, "--json", "--svg-error", "1e-20"])
    old = run(["bound", f, "--json", "--tolerance", "1e-20"])
    assert new[0] == 0 and old[0] == 0, (new[2], old[2])
    assert json.loads(new[1]) == json.loads(old[1])
    one_line_error(*run(["bound", f, "--svg-error", "exact"])[::2], "arc.svg")
    help_text = run(["bound", "--help"])[1]
    assert "--svg-error" in help_text and "--tolerance" not in help_text


def test_tol_everywhere_and_quoted_as_typed(tmp_path):
    f = write(tmp_path, "a.json", {"points": [[0, 0], [1, 1]]})
    for cmd in (["intersect", f, f], ["arrange", f]):
        line = one_line_error(*run(cmd + ["--tol", "1e-400"])[::2], "--tol", "1e-400")
        assert "0.0" not in line
        one_line_error(*run(cmd + ["--tol", "2"])[::2], "got 2")
        assert "--tol" in run([cmd[0], "--help"])[1]


def test_selector_that_is_not_a_number(tmp_path):
    f = write(tmp_path, "d.json", {"curves": [{"points": [[0, 0], [1, 1]]}, {"points": [[0, 1], [1, 0]]}]})
    line = one_line_error(*run(["bound", f + "#abc"])[::2], "d.json#abc", "'abc'")
    assert "cannot tell the format" not in line


# --- bound: the degree guard, Ctrl-C ------------------------------------------------------------------------

def _high_degree(tmp_path, n: int = 200) -> str:
    rnd = random.Random(2)
    return write(tmp_path, f"d{n}.json", {"points": [[rnd.randint(0, 1000), rnd.randint(0, 1000)] for _ in range(n + 1)]})


def test_bound_refuses_a_high_degree_naming_the_limit(tmp_path):
    f = _high_degree(tmp_path)
    line = one_line_error(*run(["bound", f])[::2], "d200.json", "degree 200", "--max-degree 100")
    assert "--max-degree 200" in line  # how to lift it
    assert "--max-degree" in run(["bound", "--help"])[1]


def test_bound_prec_limit_is_named(tmp_path):
    f = write(tmp_path, "q.json", {"points": [[0, 0], [1, 1], [2, 0]]})
    one_line_error(*run(["bound", f, "--prec", "100000"])[::2], "--prec", "8192")
    one_line_error(*run(["bound", f, "--prec", "8"])[::2], "--prec", "16")


def test_bound_max_degree_lifts_the_limit(tmp_path):
    """A degree-30 curve under --max-degree 29 is refused; with the default it runs (in a child process,
    degree > 24) and gives the same answer as the API."""
    from certify import RationalBezier
    from certify.cli.bound import report

    f = _high_degree(tmp_path, 30)
    one_line_error(*run(["bound", f, "--max-degree", "29"])[::2], "--max-degree 29")
    code, out, err = run(["bound", f, "--json"])
    assert code == 0, err
    pts = json.loads(Path(f).read_text())["points"]
    assert json.loads(out) == report(RationalBezier(pts))


def _interrupt(args, sig, wait_for: str, timeout: float = 120, ignored: bool = False):
    """Start the command, wait until stderr shows ``wait_for`` (its progress line: the work has begun), send
    ``sig``; (exit code, stderr). The command must still be running then. ``ignored``: start it with SIGINT
    ignored, as a shell starts a background job of a script."""
    pre = (lambda: signal.signal(signal.SIGINT, signal.SIG_IGN)) if ignored else None
    env = {**os.environ, "CERTIFY_PROGRESS_DELAY": "0"}  # the first progress line at once: the work has begun
    proc = subprocess.Popen([sys.executable, "-m", "certify", *args], cwd=ROOT, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True, preexec_fn=pre, env=env)
    seen = []
    try:
        for line in proc.stderr:
            seen.append(line)
            if wait_for in line:
                break
        assert proc.poll() is None, ("the command ended before it could be interrupted", "".join(seen))
        proc.send_signal(sig)
        rest = proc.communicate(timeout=timeout)[1]  # a generous net: the test checks codes, not seconds
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    return proc.returncode, "".join(seen) + rest


def test_ctrl_c_stops_bound_inside_the_root_isolation(tmp_path):
    """Degree 200: minutes in one C call of python-flint; SIGINT ends it with one line and exit 130."""
    f = _high_degree(tmp_path)
    code, err = _interrupt(["bound", f, "--max-degree", "200"], signal.SIGINT, "degree 200")
    assert code == 130, err
    assert "Traceback" not in err
    assert err.strip().splitlines()[-1] == "certify bound: interrupted by SIGINT"


def _many_cubics(tmp_path, n: int) -> str:
    rnd = random.Random(1)
    return write(tmp_path, f"c{n}.json",
                 {"curves": [{"points": [[rnd.randint(0, 1000), rnd.randint(0, 1000)] for _ in range(4)]}
                             for _ in range(n)]})


@pytest.mark.parametrize("sig,code,name", [(signal.SIGINT, 130, "SIGINT"), (signal.SIGTERM, 143, "SIGTERM")])
def test_ctrl_c_and_sigterm_stop_arrange(tmp_path, sig, code, name):
    """500 random cubics (~100 000 crossings, minutes): stopped after the first progress line, which is a
    plain line on stderr off a terminal (no bar, no terminal codes) with a count and the seconds so far."""
    f = _many_cubics(tmp_path, 500)
    got, err = _interrupt(["arrange", f], sig, "arrange:")
    assert got == code, err
    assert "Traceback" not in err
    assert err.strip().splitlines()[-1] == f"certify arrange: interrupted by {name}"
    first = err.splitlines()[0]
    assert re.match(r"(certify )?arrange: .*\d+.*\d+ s\)?$", first), first
    assert "\r" not in err and "\x1b[" not in err


@pytest.mark.slow
def test_sigint_stops_a_command_started_with_sigint_ignored(tmp_path):
    """A background job of a shell script inherits an ignored SIGINT; ``kill -INT`` still stops every command
    with one line and exit 130, as it stops ``certify verify``. (By default the same handler is checked in
    process: test_sigint_handler_is_installed_when_sigint_was_ignored.)"""
    f = _many_cubics(tmp_path, 500)
    got, err = _interrupt(["arrange", f], signal.SIGINT, "arrange:", ignored=True)
    assert got == 130, err
    assert err.strip().splitlines()[-1] == "certify arrange: interrupted by SIGINT"


def test_progress_waits_two_seconds_unless_told(capsys, monkeypatch):
    """Off a terminal: quick work prints no progress; with CERTIFY_PROGRESS_DELAY=0 the first update prints
    a line at once; a delay that is not a number >= 0 is an error naming the variable."""
    from certify.cli.output import progress
    from certify.errors import CertifyError

    monkeypatch.delenv("CERTIFY_PROGRESS_DELAY", raising=False)
    with progress("arrange", "pairs", 10) as update:
        update(done=3)
    assert capsys.readouterr().err == ""
    monkeypatch.setenv("CERTIFY_PROGRESS_DELAY", "0")
    with progress("arrange", "pairs", 10) as update:
        update(done=3)
    err = capsys.readouterr().err.splitlines()
    assert re.match(r"certify arrange: pairs 3/10 \(0 s\)$", err[0]), err
    assert err[-1].startswith("certify arrange: pairs") and "done" in err[-1], err
    for bad in ("-1", "soon", "nan", "inf"):
        monkeypatch.setenv("CERTIFY_PROGRESS_DELAY", bad)
        with pytest.raises(CertifyError, match="CERTIFY_PROGRESS_DELAY"):
            with progress("arrange", "pairs", 10):
                pass
    code, out, err = run(["arrange", "examples/cubic.json"], env={"CERTIFY_PROGRESS_DELAY": "soon"})
    one_line_error(code, err, "CERTIFY_PROGRESS_DELAY", "'soon'")


def test_sigint_handler_is_installed_when_sigint_was_ignored():
    """handle_signals installs Ctrl-C's handler also where SIGINT was ignored (a shell's background job), and
    restores what was there."""
    from certify.cli.signals import Terminated, handle_signals

    old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        with handle_signals():
            assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
            with pytest.raises(KeyboardInterrupt):
                signal.raise_signal(signal.SIGINT)
            with pytest.raises(Terminated):
                signal.raise_signal(signal.SIGTERM)
        assert signal.getsignal(signal.SIGINT) is signal.SIG_IGN
    finally:
        signal.signal(signal.SIGINT, old)


# --- extreme numbers: a correct answer, or one line naming the limit -----------------------------------------

EXTREME = {
    "c308": {"points": [[0, 0], [1e308, 1e308], [2, 0]]},
    "c308neg": {"points": [[0, 0], [1e308, -1e308], [1.7e308, 0]]},
    "cm308": {"points": [[0, 0], [1e-308, 1e-308], [2e-308, 0]]},
    "w300": {"points": [[0, 0], [1, 1], [2, 0]], "weights": [1, 1e300, 1]},
    "wm300": {"points": [[0, 0], [1, 1], [2, 0]], "weights": [1, 1e-300, 1]},
    "big": '{"points": [[0, 0], [' + BIG + ', 1], [2, 0]]}',  # a JSON integer of 10 000 digits
    "bigs": {"points": [[0, 0], [BIG, "1"], ["2", 0]]},  # the same as an exact string
}
LINE = {"points": [[0, 1], [2, -1]]}


def _check_clean(code: int, out: str, err: str, name: str) -> None:
    assert "Traceback" not in err, err
    assert "4300" not in err and "set_int_max_str_digits" not in err, err
    if code == 2:
        one_line_error(code, err, name)
    else:
        assert code == 0, err
        assert not re.search(r"\bnan\b|\binf\b", out), out


def _true_max_height(name: str) -> Fraction:
    """Independently: max_t h(t) of a quadratic with P0, P2 on y = 0 is w1 d1 / (w1 + sqrt(w0 w2)) (eq (12),
    exact for n = 2), d1 = |y1| (P1's distance from the chord), w0 = w2 = 1."""
    d = EXTREME[name]
    if isinstance(d, str):
        d = {"points": [[0, 0], [BIG, 1], [2, 0]]}
    y1 = abs(_exact(d["points"][1][1]))
    w1 = _exact(d.get("weights", [1, 1, 1])[1])
    return w1 * y1 / (w1 + 1)


def _exact(v) -> Fraction:
    """A JSON number as the CLI reads it: the decimal it is written as (1e308 is 10^308 exactly)."""
    return Fraction(json.dumps(v)) if isinstance(v, float) else Fraction(v)


@pytest.mark.parametrize("name", list(EXTREME))
def test_bound_extreme_numbers(tmp_path, name):
    f = write(tmp_path, f"{name}.json", EXTREME[name])
    code, out, err = run(["bound", f, "--json"])
    _check_clean(code, out, err, f"{name}.json")
    assert code == 0, err  # every one of these has a certified answer
    digits = sys.get_int_max_str_digits()
    sys.set_int_max_str_digits(0)  # this test's own exact arithmetic on the 10 000-digit numbers
    try:
        lo, hi = (Fraction(v) for v in json.loads(out)["max_height"])
        assert lo <= _true_max_height(name) <= hi
    finally:
        sys.set_int_max_str_digits(digits)
    code, out, err = run(["bound", f])
    _check_clean(code, out, err, f"{name}.json")
    assert code == 0 and "true max height" in out


def _matrix(modes, quick: str):
    """(name, mode) for every input and mode: by default every input with --json and every mode on ``quick``;
    the rest under -m slow."""
    return [pytest.param(n, m, marks=() if m == "--json" or n == quick else pytest.mark.slow)
            for n in EXTREME for m in modes]


@pytest.mark.parametrize("name, mode", _matrix(["table", "--json", "--exact", "--plot"], quick="w300"))
def test_intersect_extreme_numbers(tmp_path, name, mode):
    if mode == "--plot":
        pytest.importorskip("matplotlib")
    f = write(tmp_path, f"{name}.json", EXTREME[name])
    g = write(tmp_path, "line.json", LINE)
    extra = {"table": [], "--json": ["--json"], "--exact": ["--exact"], "--plot": ["--plot", str(tmp_path / "p.png")]}
    code, out, err = run(["intersect", f, g, *extra[mode]])
    _check_clean(code, out, err, f"{name}.json")
    if mode == "--json" and code == 0:
        doc = json.loads(out)
        for x in doc["intersections"]:
            for iv in (x["t"], x["s"], *x["point"]):
                assert Fraction(iv[0]) <= Fraction(iv[1])
    if mode == "--plot" and code == 0:
        assert (tmp_path / "p.png").stat().st_size > 1000
    if code == 2:  # the one refusal allowed: a plot of points beyond the float range, saying so
        assert mode == "--plot" and "float range" in err and name in ("big", "bigs", "c308", "c308neg"), err


@pytest.mark.parametrize("name, mode", _matrix(["table", "--json", "--plot"], quick="c308"))
def test_arrange_extreme_numbers(tmp_path, name, mode):
    if mode == "--plot":
        pytest.importorskip("matplotlib")
    d = EXTREME[name]
    d = json.loads(d) if isinstance(d, str) and len(d) < 4000 else d
    if isinstance(d, str):
        data = '{"curves": [' + d + ", " + json.dumps(LINE) + "]}"
    else:
        data = {"curves": [d, LINE]}
    f = write(tmp_path, f"{name}.json", data)
    extra = {"table": [], "--json": ["--json"], "--plot": ["--plot", str(tmp_path / "p.png")]}
    code, out, err = run(["arrange", f, *extra[mode]])
    _check_clean(code, out, err, f"{name}.json")
    if code == 2:  # the one refusal allowed: a plot of coordinates beyond the float range, saying so
        assert mode == "--plot" and "float range" in err and name in ("big", "bigs", "c308", "c308neg"), err


def test_a_number_beyond_the_command_lines_digit_limit(tmp_path):
    """Beyond 100 000 digits: one line naming the limit and the file, not Python's message."""
    f = write(tmp_path, "huge.json", '{"points": [[0, 0], [' + "7" * 100_001 + ', 1], [2, 0]]}')
    line = one_line_error(*run(["bound", f])[::2], "huge.json", "100000 digits")
    assert "sys.set_int_max_str_digits" not in line
