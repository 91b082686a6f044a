"""Bounded resources in `certify verify` (issue 7, Build 4): one time limit per claim for all of its checks,
enforced by killing its worker process; interrupts that leave no process behind and print the results so
far; `.py` claims files that call sys.exit.

Limits count CPU seconds of the worker (a busy machine slows claims down without changing verdicts), with
a wall-time backstop.  No test here compares a wall time: a limit is checked by structure (the claim is
open, its reason ``timeout``, the method that was running) and by CPU seconds (of the worker as it reports
them, of this process, or of a `certify verify` command and every process it waited for), with generous
margins.  Subprocess ``timeout=`` and the waits for workers to appear or exit are safety nets, so that a
hung run cannot block CI.
"""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest

from certify.ledger import claim_from_dict, verify_all
from certify.ledger.options import Options
from certify.ledger.run.verdict import stop_reason
from cli_runner import completed
from processes import cpu_seconds

ROOT = Path(__file__).resolve().parents[2]

# AM-GM is tight along the whole diagonal: Arb branch-and-bound cannot close it, so with an unbounded
# budget `bnb` runs until it is killed (a method that does not return, with legitimate input).
HANG = {"formula": "sqrt(x0*y0) <= (x0 + y0)/2", "domain": ["x0 >= 0", "x0 <= 1", "y0 >= 0", "y0 <= 1"],
        "box": {"x0": ["0", "1"], "y0": ["0", "1"]}, "methods": ["bnb"],
        "budget": {"boxes": 10 ** 9, "seconds": 10 ** 6}}


def claim(cid, **kw):
    d = {"id": cid, "where": "test", "statement": cid, "expected": "proved", **kw}
    return claim_from_dict(d, "test.toml")


def toml_claim(cid, formula, domain, **extra) -> str:
    lines = ["[[claim]]", f'id = "{cid}"', 'where = "test"', f'statement = "{cid}"', f"formula = {json.dumps(formula)}",
             f"domain = {json.dumps(domain)}"]
    for k, v in extra.items():
        if isinstance(v, dict):
            inner = ", ".join(f"{kk} = {json.dumps(vv)}" for kk, vv in v.items())
            lines.append(f"{k} = {{{inner}}}")
        else:
            lines.append(f"{k} = {json.dumps(v)}")
    return "\n".join(lines) + "\n\n"


def hang_toml(cid, timeout=None, **extra) -> str:
    kw = {"box": HANG["box"], "methods": HANG["methods"], "budget": HANG["budget"], **extra}
    if timeout is not None:
        kw["timeout"] = timeout
    return toml_claim(cid, HANG["formula"], HANG["domain"], **kw)


#: runs a command as the child of a subreaper (Linux), waits for it and for every process of its tree (the
#: forkserver and workers it leaves to exit on their own), and writes their CPU seconds to a file
_TREE_CPU = """
import ctypes, os, resource, subprocess, sys
try:
    ctypes.CDLL(None).prctl(36, 1, 0, 0, 0)  # PR_SET_CHILD_SUBREAPER: the command's orphans become ours
except (OSError, AttributeError):
    pass
rc = subprocess.call(sys.argv[2:])
while True:
    try:
        os.wait()
    except ChildProcessError:
        break
ru = resource.getrusage(resource.RUSAGE_CHILDREN)
with open(sys.argv[1], "w") as fh:
    fh.write(repr(ru.ru_utime + ru.ru_stime))
sys.exit(rc)
"""


def cli(*args, timeout=300, **kw):
    """Run `certify verify ARGS`; ``.cpu`` of the result is the CPU seconds of the command and of every
    process it started (its workers), the measure a limit is checked against here."""
    fd, out = tempfile.mkstemp(suffix=".cpu")
    os.close(fd)
    try:
        p = subprocess.run([sys.executable, "-c", _TREE_CPU, out, sys.executable, "-m", "certify.cli", "verify",
                            *map(str, args)], capture_output=True, text=True, cwd=ROOT, timeout=timeout, **kw)
        p.cpu = float(Path(out).read_text())
    finally:
        os.unlink(out)
    return p


# --- the time limit bounds the whole claim, with any number of jobs ----------------------------------------

@pytest.mark.parametrize("jobs", [pytest.param(1, marks=pytest.mark.slow), 2])
def test_a_method_that_does_not_return_is_killed_at_the_limit(jobs):
    claims = [claim("hang", timeout=1, **HANG), claim("quick", formula="t*(1-t) <= 1/4", domain=["t >= 0", "t <= 1"])]
    results = {r.id: r for r in verify_all(claims, Options(samples=0), jobs=jobs)}
    r = results["hang"]
    assert r.verdict == "open" and stop_reason(r) == "timeout", r.evidence
    assert r.evidence["stopped"]["during"] == "bnb" and r.evidence["stopped"]["limit"] == 1
    cpu = r.evidence["stopped"]["cpu_seconds"]
    assert cpu is None or 1 <= cpu < 1 + 1.5, cpu  # killed just after 1 CPU second of its worker
    assert results["quick"].verdict == "proved"


def test_cli_timeout_overrides_every_claim_and_is_reported_in_json(tmp_path):
    f = tmp_path / "h.toml"
    f.write_text(hang_toml("hang1") + hang_toml("hang2", timeout=100) +
                 toml_claim("ok", "t*(1-t) <= 1/4", ["t >= 0", "t <= 1"], expected="proved"))
    p = cli(f, "--timeout", "1", "--jobs", "2", "--json", "--samples", "0")
    assert p.returncode == 1, p.stderr  # two claims open without `expected`
    data = json.loads(p.stdout)
    by_id = {e["id"]: e for e in data["claims"]}
    for cid in ("hang1", "hang2"):
        assert by_id[cid]["verdict"] == "open" and by_id[cid]["reason"] == "timeout"
        stopped = by_id[cid]["stopped"]
        assert stopped["limit"] == 1.0 and stopped["during"] == "bnb", stopped
        assert stopped["cpu_seconds"] is None or stopped["cpu_seconds"] < 1 + 1.5, stopped
    # the quick claim is proved (unless a very loaded machine keeps even it past 1 s)
    assert by_id["ok"]["verdict"] == "proved" or by_id["ok"]["reason"] == "timeout"
    assert {"hang1", "hang2"} <= set(data["summary"]["timeouts"])
    # hang2's own limit (100 s) is overridden: the whole run, start-up included, is far below it in CPU
    assert p.cpu < 60, p.cpu


def test_a_decided_claim_keeps_its_verdict_when_a_later_method_is_killed():
    # z3 proves it at once; under --all-methods the hanging bnb then runs into the limit: still proved
    c = claim("proved_then_hang", timeout=1, **{**HANG, "methods": ["z3", "bnb"]})
    (r,) = verify_all([c], Options(samples=0, all_methods=True))
    assert r.verdict == "proved" and r.decided_by == "z3"
    assert stop_reason(r) == "timeout"
    assert [m.status for m in r.methods] == ["proved", "undecided"]
    # a refuted claim likewise: the counterexample found by sampling stands
    bad = claim("refuted_then_hang", timeout=1, **{**HANG, "formula": "sqrt(x0*y0) <= (x0 + y0)/3",
                                                   "methods": ["bnb"]})
    (r,) = verify_all([bad], Options(samples=50, all_methods=True))
    assert r.verdict == "refuted" and r.counterexample


def test_the_limit_holds_in_process_too_for_cooperative_methods():
    # without a worker (isolate=False) only cooperative limits apply: solver calls share what is left
    c = claim("eq15.direct", formula="h3 <= 3/(1 + 3*m)*sqrt(((w1*d1)**2 + (w2*d2)**2)/2)",
              domain=["t >= 0", "t <= 1", "w1 > 0", "w2 > 0", "d1 >= 0", "d2 >= 0", "Eq(m, Min(w1, w2))",
                      "m <= 7/3", "Eq(h3, (3*w1*d1*t*(1-t)**2 + 3*w2*d2*t**2*(1-t))"
                      "/((1-t)**3 + 3*w1*t*(1-t)**2 + 3*w2*t**2*(1-t) + t**3))"],
              methods=["z3", "z3"], timeout=1)
    c0 = time.process_time()  # this process's CPU, every thread (Z3's included)
    (r,) = verify_all([c], Options(samples=0), isolate=False)
    cpu = time.process_time() - c0
    assert r.verdict == "open" and cpu < 1 + 3, cpu
    assert all(m.status == "undecided" for m in r.methods)


# --- solver limits count CPU time: a wall clock that races (a loaded machine) changes nothing --------------

def _racing_wall_clock(monkeypatch):
    now = [time.monotonic()]

    def clock():
        now[0] += 1000.0
        return now[0]
    monkeypatch.setattr(time, "monotonic", clock)


def test_z3_limit_counts_cpu_time(monkeypatch):
    from certify.ledger import resolve
    from certify.ledger.methods.z3check import z3_exists, z3_prove

    c = claim("amgm3", formula="x*y*z <= ((x + y + z)/3)**3", domain=["x >= 0", "y >= 0", "z >= 0"])
    e = claim_from_dict({"id": "root2", "where": "test", "statement": "s", "kind": "exists", "formula": "Eq(x**2, 2)",
                         "domain": ["x >= 0"], "methods": ["z3"], "expected": "proved"}, "test")
    _racing_wall_clock(monkeypatch)
    assert z3_prove(resolve(c), 5.0).status == "proved"
    assert z3_exists(resolve(e), 5.0).status == "proved"


def test_claim_limit_counts_cpu_time(monkeypatch):
    c = claim("amgm3", formula="x*y*z <= ((x + y + z)/3)**3", domain=["x >= 0", "y >= 0", "z >= 0"], timeout=5)
    _racing_wall_clock(monkeypatch)
    [r] = verify_all([c], Options(), isolate=False)
    assert r.verdict == "proved" and r.decided_by == "z3", (r.verdict, r.evidence)


# hostile inputs of issue 7 (defect class 7): all true on [0, 1].  The parser's size limits refuse each of
# them before anything is computed (tests/ledger/test_ledger_soundness_parsing.py checks every one in-process);
# through the CLI a file of them is bad input: exit 2, one line, at once.
HOSTILE = {
    "pow2000": "t**2000 <= 1",
    "pow1e9": "t**1000000000 <= 1",
    "root1e6": "root(t, 1000000) <= 1",
    "frac_pow": "t**(1/1000000) <= 1",
    "diff": "diff(t**100000, t) >= 0",
    "nested": "sqrt(" * 150 + "t" + ")" * 150 + " <= 1",
    "rational": "t <= Rational(1, 10**10**8) + 1",
    "power": "t <= 2**10**10",
    "tower": "t <= 9**9**9**9",
}

# accepted (within the size limits) but expensive to decide: they must end at the limit, never be refuted
HEAVY = {
    "degree200": "(t + 1/3)**100*(t - 2/7)**100 <= 2**200",
    "nested_sqrt": "sqrt(t + sqrt(2*t + sqrt(3*t + sqrt(t**3 + sqrt(t**5 + sqrt(t**7)))))) <= t + 5",
}


def test_hostile_inputs_are_bad_input_in_one_line(tmp_path):
    f = tmp_path / "hostile.toml"
    f.write_text("".join(toml_claim(k, v, ["t >= 0", "t <= 1"]) for k, v in HOSTILE.items()))
    p = cli(f, "--timeout", "1", "--jobs", "2", "--json")
    assert p.cpu < 30, p.cpu  # refused before computing (t**1000000000 would not end)
    assert p.returncode == 2 and p.stdout == "", (p.returncode, p.stdout[-500:])
    assert p.stderr.count("\n") == 1 and "Traceback" not in p.stderr, p.stderr
    assert any(f"claim {k!r}" in p.stderr for k in HOSTILE), p.stderr


@pytest.mark.parametrize("jobs", [pytest.param(1, marks=pytest.mark.slow), 2])
def test_heavy_inputs_end_at_the_limit(tmp_path, jobs):
    f = tmp_path / "heavy.toml"
    f.write_text("".join(toml_claim(k, v, ["t >= 0", "t <= 1"]) for k, v in HEAVY.items()))
    p = cli(f, "--timeout", "1", "--jobs", jobs, "--json")
    # each claim: at most the limit (1 CPU s) to parse and as much to check, plus the grace before a kill;
    # start-up (imports, workers) on top
    assert p.cpu < len(HEAVY) * 2 * (1 + 1.5) + 30, p.cpu
    data = json.loads(p.stdout)
    assert [e["verdict"] for e in data["claims"] if e["verdict"] not in ("proved", "open")] == []
    assert {e["id"] for e in data["claims"] if e["verdict"] == "open"} <= set(data["summary"]["timeouts"])


# --- interrupts ----------------------------------------------------------------------------------------------

def _children(pid: int) -> set[int]:
    """All descendants of ``pid`` (from /proc)."""
    parents: dict[int, list[int]] = {}
    for d in os.listdir("/proc"):
        if not d.isdigit():
            continue
        try:
            with open(f"/proc/{d}/stat") as fh:
                stat = fh.read()
        except OSError:
            continue
        ppid = int(stat.rsplit(")", 1)[1].split()[1])
        parents.setdefault(ppid, []).append(int(d))
    out, stack = set(), [pid]
    while stack:
        for c in parents.get(stack.pop(), []):
            if c not in out:
                out.add(c)
                stack.append(c)
    return out


def _alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as fh:
            return fh.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


needs_proc = pytest.mark.skipif(not os.path.isdir("/proc/self"), reason="needs /proc (Linux)")


def _interrupt_run(tmp_path, jobs: int, sig: int, *extra):
    f = tmp_path / "run.toml"
    quick = "".join(toml_claim(f"quick{k}", f"t*(1-t) <= {k + 1}/4", ["t >= 0", "t <= 1"], expected="proved")
                    for k in range(3))
    f.write_text(quick + hang_toml("hang.a", timeout=120) + hang_toml("hang.b", timeout=120) +
                 toml_claim("after", "t**2 >= 0", ["t >= 0", "t <= 1"], expected="proved"))
    proc = subprocess.Popen([sys.executable, "-m", "certify.cli", "verify", str(f), "--jobs", str(jobs),
                             "--samples", "0", *extra], cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)
    seen = []
    if "--json" in extra:  # no progress lines: wait until the workers have done 4 CPU seconds of work (start-up,
        # parsing and the quick claims take less: a hanging claim runs), the wall clock only as a safety net
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and (len(_children(proc.pid)) < 2 + jobs or cpu_seconds(*_children(proc.pid)) < 4.0):
            time.sleep(0.2)
    else:  # wait until the quick claims are done and a hanging one runs (progress lines on stderr)
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:
            line = proc.stderr.readline()
            if not line:
                break
            seen.append(line)
            if sum("quick" in x for x in seen) == 3:
                break
        # then until the hanging claims run: the workers' CPU grows (a fixed sleep may end before a loaded
        # machine has dispatched them)
        start = cpu_seconds(*_children(proc.pid))
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and cpu_seconds(*_children(proc.pid)) < start + 0.5:
            time.sleep(0.1)
    family = _children(proc.pid)
    assert family, "the run has worker processes"
    proc.send_signal(sig)
    out, err = proc.communicate(timeout=120)  # a safety net: the run stops on the signal, not at a timeout
    end = time.monotonic() + 60  # a safety net: wait until the workers are gone (checked by the callers)
    while time.monotonic() < end and any(_alive(p) for p in family):
        time.sleep(0.1)
    left = [p for p in family if _alive(p)]
    return proc.returncode, out, "".join(seen) + err, left


@needs_proc
@pytest.mark.parametrize("jobs, sig, code", [(2, signal.SIGTERM, 143),
                                             pytest.param(1, signal.SIGINT, 130, marks=pytest.mark.slow),
                                             pytest.param(2, signal.SIGINT, 130, marks=pytest.mark.slow),
                                             pytest.param(1, signal.SIGTERM, 143, marks=pytest.mark.slow)])
def test_interrupt_prints_results_so_far_and_leaves_no_process(tmp_path, jobs, sig, code):
    rc, out, err, left = _interrupt_run(tmp_path, jobs, sig)
    assert rc == code, err
    assert not left, f"processes left behind: {left}"
    assert "Traceback" not in err
    rows = {line.split()[0]: line for line in out.splitlines() if line.strip()}
    for k in range(3):
        assert "proved" in rows[f"quick{k}"]
    # a worker takes the claims it parsed first, so "after" may have run before both hanging claims started
    assert any(w in rows["after"] for w in ("proved", "not run", "interrupted")), rows["after"]
    hangs = [rows["hang.a"], rows["hang.b"]]
    assert all("interrupted" in h or "not run" in h for h in hangs) and any("interrupted" in h for h in hangs)
    assert f"interrupted by {signal.Signals(sig).name}" in out


@needs_proc
@pytest.mark.slow
def test_interrupt_with_json_marks_the_rest_not_run(tmp_path):
    rc, out, err, left = _interrupt_run(tmp_path, 2, signal.SIGTERM, "--json")
    assert rc == 143 and not left
    data = json.loads(out)
    by_id = {e["id"]: e for e in data["claims"]}
    assert len(by_id) == 6
    for cid, e in by_id.items():  # finished claims have their verdicts, the others are open and say why
        assert (e["verdict"] == "proved" and "reason" not in e) or e["reason"] in ("not run", "interrupted"), e
    # "after" may have run before both hanging claims started (a worker takes the claims it parsed first)
    assert by_id["after"]["verdict"] == "proved" or by_id["after"]["reason"] in ("not run", "interrupted")
    assert {by_id[h]["verdict"] for h in ("hang.a", "hang.b")} == {"open"}
    assert "interrupted" in {by_id[h]["reason"] for h in ("hang.a", "hang.b")}
    assert data["summary"]["interrupted"] == "SIGTERM" and data["summary"]["ok"] is False
    assert set(data["summary"]["not_run"]) == {k for k, e in by_id.items()
                                               if e.get("reason") in ("not run", "interrupted")}
    assert data["summary"]["mismatches"] == []


@needs_proc
def test_killed_parent_takes_its_workers_along(tmp_path):
    # SIGKILL cannot be handled: the workers must notice on their own (parent-death signal)
    rc, out, err, left = _interrupt_run(tmp_path, 2, signal.SIGKILL)
    assert rc == -signal.SIGKILL
    assert not left, f"processes left behind: {left}"


# --- .py claims files are code -----------------------------------------------------------------------------

@pytest.mark.parametrize("body, needle", [
    ("import sys\nsys.exit(0)\n", "sys.exit(0)"),
    ("raise SystemExit(3)\n", "sys.exit(3)"),
    ("CLAIMS = []\nraise RuntimeError('boom')\n", "RuntimeError: boom"),
    ("import sys\nprint('noise')\nCLAIMS = 3\n", "CLAIMS"),
])
def test_python_claims_file_that_exits_or_raises_is_bad_input(tmp_path, body, needle):
    f = tmp_path / "c.py"
    f.write_text(body)
    p = completed(["verify", f, "--json"])  # in this process: the file is run (and refused) before any worker
    assert p.returncode == 2, (p.returncode, p.stdout, p.stderr)
    lines = [x for x in p.stderr.splitlines() if x != "noise"]
    assert len(lines) == 1 and needle in lines[0] and "Traceback" not in p.stderr
    assert p.stdout == ""


def test_python_claims_file_prints_do_not_spoil_json(tmp_path):
    f = tmp_path / "c.py"
    f.write_text("print('hello from the claims file')\n"
                 "CLAIMS = [{'id': 'a', 'where': 'w', 'statement': 's', 'formula': 't*(1-t) <= 1/4',\n"
                 "           'domain': ['t >= 0', 't <= 1'], 'expected': 'proved'}]\n")
    p = completed(["verify", f, "--json"])
    assert p.returncode == 0, p.stderr
    assert json.loads(p.stdout)["claims"][0]["verdict"] == "proved"
    assert "hello from the claims file" in p.stderr


def test_bad_input_anywhere_stops_the_run_before_any_check(tmp_path):
    # formulas are parsed in the workers first: a bad claim late in the file is reported before the hanging
    # claim ahead of it is checked (exit 2, one line naming the first bad claim in file order)
    f = tmp_path / "bad.toml"
    f.write_text(hang_toml("hang", timeout=100) + toml_claim("ok", "t >= 0", ["t >= 0"]) +
                 toml_claim("bad1", "t >= ((", ["t >= 0"]) + toml_claim("bad2", "t >= zz", ["t >= 0"]))
    p = cli(f, "--jobs", "2")
    assert p.returncode == 2, p.stdout
    assert p.cpu < 30, p.cpu  # checking the hanging claim first would take its 100 CPU seconds
    assert p.stderr.count("\n") == 1 and "'bad1'" in p.stderr and "Traceback" not in p.stderr
    assert p.stdout == ""
