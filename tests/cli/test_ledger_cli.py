"""`certify verify` as a CI step (issue 7, Build 6): a plain table that never cuts text off a terminal, JUnit
XML, --quiet, a closed pipe, progress lines on stderr."""
from __future__ import annotations

import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from certify.ledger import claim_from_dict
from certify.ledger.output.junit import junit_xml
from certify.ledger.results import MethodResult
from certify.ledger.run.verdict import decide, partial
from cli_runner import completed

ROOT = Path(__file__).resolve().parents[2]
LONG_ID = "user.a_claim_with_a_deliberately_very_long_identifier_that_a_terminal_table_would_cut.part_two.x"

CLAIMS = f'''
[[claim]]
id = "{LONG_ID}"
where = "test"
statement = "true"
formula = "t*(1-t) <= 1/4"
domain = ["t >= 0", "t <= 1"]
expected = "proved"

[[claim]]
id = "wrong.expectation"
where = "test"
statement = "false, but expected proved"
formula = "t*(1-t) <= 1/5"
domain = ["t >= 0", "t <= 1"]
expected = "proved"

[[claim]]
id = "known.false"
where = "test"
statement = "false and expected refuted"
formula = "t <= 1/2"
domain = ["t >= 0", "t <= 1"]
expected = "refuted"
'''

GOOD = "\n".join(block for block in CLAIMS.split("\n\n") if "wrong.expectation" not in block)


def cli(*args, env=None):
    return completed(["verify", *map(str, args)], env=env)


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("cli")
    (d / "mixed.toml").write_text(CLAIMS)
    (d / "good.toml").write_text(GOOD)
    return d


def test_off_a_terminal_the_table_is_plain_and_complete(files):
    p = cli(files / "mixed.toml")
    assert p.returncode == 1
    lines = p.stdout.splitlines()
    assert lines[0].split() == ["id", "verdict", "expected", "decided", "by", "s"]
    row = next(x for x in lines if x.startswith(LONG_ID))
    assert row.split()[:3] == [LONG_ID, "proved", "proved"]
    assert "…" not in p.stdout and "┃" not in p.stdout  # no ellipsis, no box drawing
    fail = next(x for x in lines if x.startswith("FAIL wrong.expectation"))
    assert "verdict refuted, expected proved" in fail and "counterexample {" in fail
    cex = json.loads(fail.split("counterexample ", 1)[1])
    t = cex["t"]
    from fractions import Fraction
    assert Fraction(t) * (1 - Fraction(t)) > Fraction(1, 5)  # the printed counterexample is real and complete
    assert "verdict != expected: wrong.expectation" in p.stdout and lines[-1] == "FAIL"


def test_progress_lines_on_stderr_off_a_terminal(files):
    p = cli(files / "good.toml")
    assert p.returncode == 0, p.stderr
    prog = [x for x in p.stderr.splitlines() if x.startswith("certify verify: [")]
    assert len(prog) == 2 and prog[-1].startswith("certify verify: [2/2] ")
    assert any(LONG_ID in x for x in prog)


def test_quiet_is_one_line_on_success_and_names_failures(files):
    p = cli(files / "good.toml", "--quiet")
    assert p.returncode == 0
    assert len(p.stdout.splitlines()) <= 3 and p.stdout.startswith("certify verify: OK: 2 claims")
    assert p.stderr == ""
    p = cli(files / "mixed.toml", "-q")
    assert p.returncode == 1
    lines = p.stdout.splitlines()
    assert lines[0].startswith("certify verify: FAIL: 3 claims")
    assert len(lines) == 2 and lines[1].startswith("wrong.expectation: verdict refuted, expected proved")


def _check_junit_schema(root: ET.Element) -> None:
    """The structure of the common JUnit schema (Jenkins junit-10.xsd): element names, required attributes,
    integer counts that add up, numeric times."""
    assert root.tag == "testsuites"
    totals = {k: 0 for k in ("tests", "failures", "errors", "skipped")}
    for suite in root:
        assert suite.tag == "testsuite"
        assert suite.get("name") and suite.get("timestamp") and suite.get("hostname")
        float(suite.get("time"))
        counts = {k: 0 for k in totals}
        for case in suite:
            assert case.tag == "testcase" and case.get("name") and case.get("classname")
            float(case.get("time"))
            counts["tests"] += 1
            kinds = [c.tag for c in case]
            assert set(kinds) <= {"failure", "error", "skipped", "system-out", "system-err"}
            assert sum(k in ("failure", "error", "skipped") for k in kinds) <= 1
            for tag, key in (("failure", "failures"), ("error", "errors"), ("skipped", "skipped")):
                counts[key] += tag in kinds
        for k in counts:
            assert int(suite.get(k)) == counts[k], k
            totals[k] += counts[k]
    for k in totals:
        assert int(root.get(k)) == totals[k], k
    float(root.get("time"))


def test_junit_report(files, tmp_path):
    report = tmp_path / "junit.xml"
    p = cli(files / "mixed.toml", files / "good.toml", "--junit", report, "--only", "wrong.expectation",
            "known.false", LONG_ID)
    assert p.returncode == 2  # duplicate ids across the two files: bad input, no report
    assert not report.exists()
    p = cli(files / "mixed.toml", "--junit", report, "--quiet")
    assert p.returncode == 1
    root = ET.parse(report).getroot()
    _check_junit_schema(root)
    assert root.get("tests") == "3" and root.get("failures") == "1" and root.get("errors") == "0"
    (suite,) = root
    assert suite.get("name") == "mixed.toml"
    cases = {c.get("name"): c for c in suite}
    assert set(cases) == {LONG_ID, "wrong.expectation", "known.false"}
    assert all(c.get("classname") == "mixed.toml" for c in cases.values())
    fail = cases["wrong.expectation"].find("failure")
    assert fail is not None and "verdict refuted, expected proved" in fail.get("message")
    assert "counterexample" in fail.get("message") and "formula: t*(1-t) <= 1/5" in fail.text
    assert cases["known.false"].find("failure") is None


def _claim(cid, **kw):
    return claim_from_dict({"id": cid, "where": "w", "statement": "s", "formula": "t <= 1", "domain": ["t >= 0"],
                            "expected": "proved", **kw}, "unit.toml")


def test_junit_error_and_skipped_for_timeouts_and_interrupts():
    c1, c2, c3, c4 = (_claim(x) for x in ("timed.out", "not.run", "ok", "algebraic"))
    r1 = partial(c1, [], ("", "z3"), 2.0, "timeout", limit=2.0, during="z3")
    r2 = partial(c2, [], None, 0.0, "not run")
    r3 = decide(c3, [MethodResult("z3", "proved", 0.1)], None, None, 0.1)
    # a nested (algebraic) counterexample is printed as JSON, not as a Python repr
    alg = {"t": {"root_of": "t**2 - 2", "interval": ["1.41421", "1.41422"]}}
    r4 = decide(c4, [MethodResult("z3", "refuted", 0.1, counterexample=alg)], None, None, 0.1)
    root = junit_xml([r1, r2, r3, r4], 3.0).getroot()
    _check_junit_schema(root)
    cases = {c.get("name"): c for c in root.iter("testcase")}
    assert cases["timed.out"].find("error").get("type") == "timeout"
    assert "timeout during z3" in cases["timed.out"].find("error").get("message")
    assert cases["not.run"].find("skipped") is not None
    assert [x.tag for x in cases["ok"]] == ["system-out"]
    msg = cases["algebraic"].find("failure").get("message")
    assert json.loads(msg.split("counterexample ", 1)[1]) == alg
    assert root.get("errors") == "1" and root.get("skipped") == "1" and root.get("failures") == "1"


def _closed_pipe_run(*args):
    r, w = os.pipe()
    os.close(r)  # the reader is gone before anything is written: every write fails with EPIPE
    try:
        proc = subprocess.run([sys.executable, "-m", "certify.cli", "verify", *map(str, args)], stdout=w,
                              stderr=subprocess.PIPE, text=True, cwd=ROOT, timeout=300)
    finally:
        os.close(w)
    return proc


@pytest.mark.parametrize("extra", [[], ["--json"], pytest.param(["--markdown"], marks=pytest.mark.slow),
                                   pytest.param(["--quiet"], marks=pytest.mark.slow)])
def test_closed_pipe_is_not_an_error(files, extra):
    p = _closed_pipe_run(files / "good.toml", *extra)
    assert p.returncode == 0, p.stderr
    assert "Traceback" not in p.stderr and "BrokenPipe" not in p.stderr and "Exception ignored" not in p.stderr
    p = _closed_pipe_run(files / "mixed.toml", *extra)
    assert p.returncode == 1 and "Traceback" not in p.stderr and "BrokenPipe" not in p.stderr


def test_pipe_into_head(files):
    script = f'set -o pipefail; "{sys.executable}" -m certify.cli verify "{files / "mixed.toml"}" | head -n 1'
    p = subprocess.run(["bash", "-c", script], capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert p.returncode == 1  # the verdicts' exit code, not a pipe error
    assert p.stdout.split() == ["id", "verdict", "expected", "decided", "by", "s"]
    assert "Traceback" not in p.stderr and "BrokenPipe" not in p.stderr


@pytest.mark.skipif(not hasattr(os, "openpty"), reason="needs a pty")
def test_on_a_terminal_a_rich_table(files):
    import pty
    import select

    master, slave = pty.openpty()
    proc = subprocess.Popen([sys.executable, "-m", "certify.cli", "verify", str(files / "good.toml")], stdout=slave,
                            stderr=subprocess.DEVNULL, cwd=ROOT, env={**os.environ, "COLUMNS": "200"})
    os.close(slave)
    chunks = []
    while True:
        ready, _, _ = select.select([master], [], [], 120)
        if not ready:
            break
        try:
            data = os.read(master, 65536)
        except OSError:
            break
        if not data:
            break
        chunks.append(data)
    proc.wait(60)
    os.close(master)
    text = b"".join(chunks).decode("utf-8", "replace")
    assert proc.returncode == 0
    assert "┃" in text or "│" in text  # rich's box drawing
    assert "OK: every verdict as expected" in text
