"""JUnit XML of a verification run (``certify verify --junit FILE``), for CI systems that show test reports.

One ``<testsuite>`` per claims file, one ``<testcase>`` per claim (``classname`` = the claims file, ``name`` =
the claim id, ``time`` = seconds).  A claim whose verdict differs from ``expected`` (or, without
``expected``, is refuted or open) has a ``<failure>`` whose message gives verdict, expected and the
counterexample; one stopped by its time limit or a crashed worker has an ``<error>`` instead; one that did
not run (the run was interrupted) is ``<skipped>``.  The layout follows the common JUnit schema used by
Jenkins, GitLab and GitHub reporters (``testsuites``/``testsuite`` with ``tests``, ``failures``, ``errors``,
``skipped``, ``time``).
"""
from __future__ import annotations

import socket
import time
import xml.etree.ElementTree as ET
from pathlib import Path

from .report import failing, failure_text, point_text, why_open
from ..results import ClaimResult
from ..run.verdict import stop_reason


def _case(r: ClaimResult, classname: str) -> tuple[ET.Element, str]:
    """The ``<testcase>`` of one claim and its outcome: ``pass``, ``failure``, ``error`` or ``skipped``."""
    case = ET.Element("testcase", classname=classname, name=r.id, time=f"{r.seconds:.3f}")
    reason = stop_reason(r)
    if reason in ("not run", "interrupted") and r.verdict == "open":
        ET.SubElement(case, "skipped", message=f"{reason}: the run was interrupted")
        return case, "skipped"
    detail = [f"verdict: {r.verdict}", f"expected: {r.expected or '-'}", f"decided by: {r.decided_by or '-'}"]
    if r.verdict == "open":
        detail.append(f"open because: {why_open(r)}")
    cex = r.counterexample or (r.claim.counterexample if r.claim is not None else None)
    if cex:
        detail.append(f"counterexample: {point_text(cex)}")
    if r.claim is not None:
        detail.append(f"formula: {r.claim.formula}")
        detail.append(f"domain: {', '.join(r.claim.domain)}")
    for m in r.methods:
        extra = m.details.get("error") or m.details.get("reason") or ""
        detail.append(f"  {m.name}: {m.status} ({m.seconds:.3f} s){' — ' + str(extra) if extra else ''}")
    outcome = "pass"
    if failing(r):
        if reason in ("timeout", "worker died", "error"):
            outcome = "error"
            el = ET.SubElement(case, "error", message=failure_text(r), type=reason.replace(" ", "-"))
        else:
            outcome = "failure"
            el = ET.SubElement(case, "failure", message=failure_text(r), type="verdict-mismatch")
        el.text = "\n".join(detail)
    out = ET.SubElement(case, "system-out")
    out.text = "\n".join(detail)
    return case, outcome


def junit_xml(results: list[ClaimResult], seconds: float, name: str = "certify verify") -> ET.ElementTree:
    """The JUnit document of ``results`` (``seconds``: wall time of the whole run)."""
    stamp = time.strftime("%Y-%m-%dT%H:%M:%S")
    host = socket.gethostname() or "localhost"
    root = ET.Element("testsuites", name=name)
    suites: dict[str, tuple[ET.Element, dict]] = {}
    totals = {"tests": 0, "failures": 0, "errors": 0, "skipped": 0}
    for r in results:
        source = (r.claim.source if r.claim is not None else "") or "claims"
        if source not in suites:
            el = ET.SubElement(root, "testsuite", name=source, timestamp=stamp, hostname=host)
            suites[source] = (el, {"tests": 0, "failures": 0, "errors": 0, "skipped": 0, "time": 0.0})
        el, counts = suites[source]
        case, outcome = _case(r, source)
        el.append(case)
        counts["tests"] += 1
        counts["time"] += r.seconds
        totals["tests"] += 1
        if outcome != "pass":
            key = {"failure": "failures", "error": "errors", "skipped": "skipped"}[outcome]
            counts[key] += 1
            totals[key] += 1
    for k, (el, counts) in enumerate(suites.values()):
        el.set("id", str(k))
        for key in ("tests", "failures", "errors", "skipped"):
            el.set(key, str(counts[key]))
        el.set("time", f"{counts['time']:.3f}")
    for key in ("tests", "failures", "errors", "skipped"):
        root.set(key, str(totals[key]))
    root.set("time", f"{seconds:.3f}")
    ET.indent(root)
    return ET.ElementTree(root)


def write_junit(results: list[ClaimResult], seconds: float, path) -> Path:
    """Write the JUnit XML of ``results`` to ``path`` (UTF-8, with an XML declaration)."""
    p = Path(path)
    junit_xml(results, seconds).write(p, encoding="utf-8", xml_declaration=True)
    return p
