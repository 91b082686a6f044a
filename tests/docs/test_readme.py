"""The README's examples as tests.

* Every ```python block of README.md is a doctest (``>>>`` lines with the output they print) and runs as one,
  with ELLIPSIS (``[1.31354221517... +/- ...]``: the digits that matter, not an Arb radius) and
  NORMALIZE_WHITESPACE.  A ```python block without ``>>>`` fails: it would check nothing.
* Every shown CLI transcript (a plain block starting ``$ certify ...``) is run as written (``--plot``/``--svg``
  files go to a temporary folder) and its figures are compared with the README's: every number the README
  shows (timings aside) must be printed by the command, a number the README cuts short (``0.6098011687…``)
  being a prefix of the printed one.  Numbers, not borders: the check does not depend on the table layout.
  ``certify verify`` transcripts are compared by claim: id, verdict, expected, decided by, and the summary
  counts.
* The whole-ledger transcript (``$ certify verify``) is compared with the ledger's recorded verdicts here;
  that every verdict equals its record is tests/ledger/test_paper_ledger.py (marker ``slow``), and the
  command itself runs under ``slow`` below.
"""
from __future__ import annotations

import doctest
import re
import shlex
import subprocess
from collections import Counter
from pathlib import Path

import pytest
from cli_runner import completed

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "README.md"


def fenced_blocks(text: str):
    """(line number of the first line inside, language, body) of every fenced block of ``text``."""
    out, lang, start, body = [], None, 0, []
    for k, line in enumerate(text.splitlines(), 1):
        if lang is None:
            m = re.match(r"^```(\S*)\s*$", line)
            if m:
                lang, start, body = m.group(1), k + 1, []
        elif line.startswith("```"):
            out.append((start, lang, "\n".join(body) + "\n"))
            lang = None
        else:
            body.append(line)
    assert lang is None, "README.md: a fenced block is not closed"
    return out


BLOCKS = fenced_blocks(README.read_text(encoding="utf-8"))
PYTHON = [(line, body) for line, lang, body in BLOCKS if lang == "python"]
TRANSCRIPTS = [(line, body) for line, lang, body in BLOCKS if lang == "" and body.startswith("$ certify ")]


def test_the_readme_has_examples():
    assert len(PYTHON) >= 4 and len(TRANSCRIPTS) >= 5


# --- ```python blocks: doctests ------------------------------------------------------------------------------

@pytest.mark.parametrize("line, body", PYTHON, ids=[f"README.md:{line}" for line, _ in PYTHON])
def test_python_block_runs_as_doctest(line, body):
    test = doctest.DocTestParser().get_doctest(body, {"__name__": "README"}, f"README.md:{line}", str(README),
                                               line - 1)
    assert test.examples, f"README.md:{line}: a python block without >>> examples checks nothing"
    report = []
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    runner.run(test, out=report.append)
    assert runner.failures == 0, "".join(report)


# --- CLI transcripts: run, compare the figures ----------------------------------------------------------------

#: a number as the CLI prints it: 2, 0.75, 2.8e-14, 1/1000, 0.6098011687… (cut short by a table column)
NUMBER = re.compile(r"(?<![\w.])[-+]?\d+(?:\.\d+)?(?:e[-+]?\d+)?(?:/\d+)?…?(?!\w)")
#: a measured time (1.9 ms, 0.50 s): differs on every run, not compared
TIMING = re.compile(r"(?<![\w.])\d+(?:\.\d+)?\s*(?:ms|s|us|µs)\b")
#: words that carry a result, counted like numbers
WORDS = re.compile(r"\b(?:unique|cluster|self|complete: true|complete: false)\b")


def figures(text: str) -> list[str]:
    text = TIMING.sub(" ", text)
    return NUMBER.findall(text) + WORDS.findall(text)


def missing_figures(shown: list[str], printed: list[str]) -> list[str]:
    """The figures of ``shown`` that ``printed`` lacks (each printed figure matches one shown figure)."""
    left = Counter(printed)
    missing = []
    for f in sorted(shown, key=lambda f: f.endswith("…")):  # exact ones first
        if not f.endswith("…"):
            if left[f] > 0:
                left[f] -= 1
                continue
        else:
            hit = next((p for p in sorted(left) if left[p] > 0 and p.startswith(f[:-1])), None)
            if hit is not None:
                left[hit] -= 1
                continue
        missing.append(f)
    return missing


def command(body: str) -> list[str]:
    """The argv of a transcript's first line (``$ certify ARGS  # comment``)."""
    first = body.splitlines()[0]
    return shlex.split(first[len("$ certify "):], comments=True)


def run_certify(argv: list[str], tmp_path: Path) -> subprocess.CompletedProcess:
    argv = list(argv)
    for k, a in enumerate(argv[:-1]):
        if a in ("--plot", "--svg"):  # written files go to tmp_path, not into examples/
            argv[k + 1] = str(tmp_path / Path(argv[k + 1]).name)
    return completed(argv, env={"COLUMNS": "200"})  # wide: rich neither wraps nor cuts a number


def summary_counts(text: str) -> tuple[int, dict[str, int]] | None:
    """``208 claims: proved 197, refuted 2, erratum 8, conditional 1; ...`` -> (208, {"proved": 197, ...})."""
    m = re.search(r"^(\d+) claims: ([^;\n]*)", text, re.M)
    if m is None:
        return None
    return int(m.group(1)), {w: int(n) for w, n in re.findall(r"(\w+) (\d+)", m.group(2))}


def claim_rows(text: str) -> dict[str, list[str]]:
    """Table rows of ``certify verify`` by claim id: the words of each row, the seconds column left out."""
    rows = {}
    for line in text.splitlines():
        words = re.findall(r"[\w.]+", line)
        if len(words) >= 4 and "." in words[0] and not NUMBER.fullmatch(words[0]):
            rows[words[0]] = [w for w in words[1:] if not NUMBER.fullmatch(w)]
    return rows


def check_verify_transcript(body: str, out: str):
    assert summary_counts(out) == summary_counts(body), out
    shown, printed = claim_rows(body), claim_rows(out)
    assert shown, "the transcript shows claim rows"
    for cid, words in shown.items():
        assert printed.get(cid) == words, (cid, words, printed.get(cid))
    for line in body.splitlines():
        if line.startswith("OK:"):
            assert line in out.splitlines()


ONE_COMMAND = [(line, body) for line, body in TRANSCRIPTS if command(body) != ["verify"]]


def _transcript_param(line: int, body: str):
    # `certify check` of the shipped certificates: the same check runs by default in
    # tests/check/test_certificates.py (the standalone checker's JSON); its transcript under -m slow
    marks = pytest.mark.slow if command(body)[0] == "check" else ()
    return pytest.param(line, body, id=f"README.md:{line}", marks=marks)


@pytest.mark.parametrize("line, body", [_transcript_param(line, body) for line, body in ONE_COMMAND])
def test_cli_transcript(line, body, tmp_path):
    argv = command(body)
    p = run_certify(argv, tmp_path)
    assert p.returncode == 0, p.stderr
    shown = "\n".join(body.splitlines()[1:])
    if argv[0] == "verify":
        check_verify_transcript(shown, p.stdout)
        return
    assert figures(shown), f"README.md:{line}: the transcript shows no figures"
    missing = missing_figures(figures(shown), figures(p.stdout))
    assert not missing, f"README.md:{line}: shown but not printed by `certify {' '.join(argv)}`: {missing}\n{p.stdout}"


def test_cli_transcripts_write_their_plots(tmp_path):
    plots = [a for _, body in ONE_COMMAND for k, a in enumerate(command(body)) if command(body)[k - 1] == "--plot"]
    for name in plots:  # the README shows each of them as a picture
        assert (ROOT / name).is_file(), name


# --- the whole ledger: `certify verify` ------------------------------------------------------------------------

LEDGER = [(line, body) for line, body in TRANSCRIPTS if command(body) == ["verify"]]


def test_ledger_transcript_counts_are_the_recorded_verdicts():
    from certify.ledger import load_claims

    assert len(LEDGER) == 1
    (line, body), = LEDGER
    expected = Counter(c.expected for c in load_claims(parse=False))
    total, counts = summary_counts(body)
    assert total == sum(expected.values()), f"README.md:{line}: {total} claims, the ledger has {sum(expected.values())}"
    assert counts == {v: n for v, n in expected.items() if n}, (counts, dict(expected))


@pytest.mark.slow
def test_ledger_transcript_runs(tmp_path):
    (line, body), = LEDGER
    p = run_certify(["verify"], tmp_path)
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    assert summary_counts(p.stdout) == summary_counts(body), p.stdout[-3000:]
    assert "OK: every verdict as expected" in p.stdout.splitlines()


def test_ci_runs_the_readme_s_test_commands():
    """`.ci/run` runs the Quick start's test command exactly as written, and the slow run the README names."""
    text = (ROOT / "README.md").read_text()
    quick = text[text.index("## Quick start"):text.index("\n## ", text.index("## Quick start") + 1)]
    commands = [line.strip() for line in quick.splitlines() if line.startswith("    ")]
    test_command = next(c for c in commands if "pytest" in c)
    ci = [line.strip() for line in (ROOT / ".ci" / "run").read_text().splitlines()]
    assert test_command in ci, test_command
    assert "python -m pytest -q -m slow" in text and "python -m pytest -q -m slow" in ci
