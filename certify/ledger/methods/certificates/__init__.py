"""Certificate files for decided claims (``proofs/CERTIFICATES.md``): the claim as written, the checker's
reduction of it, and for each case a proof found here — then re-checked by :mod:`certify.check`, the only
code that has to be trusted.  ``certify verify --certificates DIR`` writes them (:func:`write_all`).
"""
from __future__ import annotations

import json
import os
import random
import time
from fractions import Fraction

from .... import check as C
from .search import OutOfTime, Search

__all__ = ["build", "prove_text", "domain_point", "write_all"]


def claim_header(raw: dict, verdict: str) -> dict:
    t = C.sub_texts(raw)["claim"]
    head = {"id": raw["id"], "kind": t["kind"], "formula": t["formula"], "domain": t["domain"],
            "sha256": C.entry_hash(raw)}
    return {"format": C.FORMAT, "version": C.VERSION, "claim": head, "verdict": verdict}


def domain_point(text: dict, tries: int = 400, seed: str = "") -> dict | None:
    """A rational point where every constraint and definedness condition of the claim holds (checked by
    the checker), for the non-vacuity part of a proof."""
    cons, conds, form, _ = C.resolve(text["formula"], text["domain"], text.get("kind", "forall"))
    free = sorted(set().union(*(C.names(t) for t in cons + conds + [form])))
    rng = random.Random(seed or text["formula"])
    values = [Fraction(0), Fraction(1), Fraction(1, 2), Fraction(2), Fraction(1, 3), Fraction(3), Fraction(1, 4),
              Fraction(7, 3), Fraction(5, 2), Fraction(10), Fraction(-1), Fraction(-1, 2)]
    for k in range(tries):
        if k == 0:
            point = {v: Fraction(1, 2) for v in free}
        elif k < 12:
            point = {v: values[k] for v in free}
        else:
            point = {v: rng.choice(values) if rng.random() < 0.6 else Fraction(rng.randint(-20, 40), rng.randint(1, 12))
                     for v in free}
        pt = {v: str(q) for v, q in point.items()}
        try:
            C.at_point(pt, cons, conds, form, None)
            return pt
        except C.Reject:
            continue
    return _climb(free, cons + conds, form, values)


def _climb(free, hyps, form, values, rounds: int = 6, seconds: float = 5.0) -> dict | None:
    """A domain point by coordinate search from 0: change one variable at a time to the value that makes the
    most hypotheses hold (domains whose constraints couple many variables, which random points miss); at
    most ``seconds`` of CPU time."""
    stop = time.process_time() + seconds

    def score(point):
        pt = {v: str(q) for v, q in point.items()}
        ok = 0
        for t in hyps:
            try:
                C.at_point(pt, [t], [], form, None)
                ok += 1
            except C.Reject:
                pass
        return ok, pt

    point = {v: Fraction(0) for v in free}
    best, pt = score(point)
    for _ in range(rounds):
        if best == len(hyps):
            return pt
        moved = False
        for v in free:
            if time.process_time() > stop:
                return None
            for q in values:
                if q != point[v]:
                    got, cand = score(point | {v: q})
                    if got > best:
                        best, pt, point, moved = got, cand, point | {v: q}, True
        if not moved:
            break
    return pt if best == len(hyps) else None


def _coordinate(v: Fraction) -> str:
    """``v`` in the formula language, short: ``p*2**-k`` for a dyadic with a long denominator."""
    q = v.denominator
    if q > 10 ** 40 and q & (q - 1) == 0:
        return f"{v.numerator}*2**-{q.bit_length() - 1}"
    return str(v)


def solver_domain_point(text: dict, seconds: float = 5.0) -> dict | None:
    """A domain point from a Z3 model of the claim's hypotheses (domain and definedness), for domains that
    the sample points miss (tiny widths such as 2**-1060); nothing trusted: the checker checks the point."""
    try:
        import z3

        from ...language.claims import claim_from_dict
        from ...language.resolved import resolve
        from ..z3check import _encode, _solver, model_candidates, model_points
    except ImportError:
        return None
    raw = {"id": "certificate.domain", "where": "-", "statement": "-", "formula": text["formula"],
           "domain": list(text["domain"]), "kind": text.get("kind", "forall"), "expected": "proved"}
    try:
        res = resolve(claim_from_dict(raw))
        enc, dom, _, defined, _ = _encode(res, None, False)
        s = _solver(seconds)
        s.add(*(dom + defined + enc.guards))
        if s.check() != z3.sat:
            return None
        cons, conds, form, _ = C.resolve(text["formula"], text["domain"], text.get("kind", "forall"))
        for point in model_points(model_candidates(s.model(), enc, res), res, exact=False):
            pt = {str(k): _coordinate(Fraction(int(v.p), int(v.q))) for k, v in point.items()}
            try:
                C.at_point(pt, cons, conds, form, None)
                return pt
            except C.Reject:
                continue
    except Exception:  # an encoding or solver failure only means no point from here
        return None
    return None


def prove_text(text: dict, lemmas: dict, seconds: float, negate: bool = False) -> tuple[dict | None, list, str]:
    """``(proof, used lemma ids, reason)`` for a forall claim text (``negate``: its formula fails everywhere)."""
    search = Search(seconds)
    proof: dict = {}
    if not negate:
        pt = domain_point(text) or solver_domain_point(text, min(5.0, seconds / 4))
        if pt is None:
            return None, [], "no point of the domain found (non-vacuity)"
        proof["nonempty"] = pt
    tried = []
    try:
        for use in (sorted(lemmas), []) if lemmas else ([],):  # the lemmas first: see Search.prove_case
            _, _, _, cases = C.reduce_claim(text, {k: lemmas[k] for k in use}, negate)
            shape = [[f[:3] for f in st.facts] for _, st, _ in cases]
            if shape in tried:  # without lemmas, the same cases: prove_case already tried them directly
                continue
            tried.append(shape)
            proofs = []
            for aux, state, lem in cases:
                pr = search.prove_case(aux, state, lem)
                if pr is None:
                    break
                proofs.append(pr)
            if len(proofs) == len(cases):
                used = sorted(_used(proofs))
                if set(used) != set(use):  # declare only the lemmas used, if the cases stay the same
                    _, _, _, again = C.reduce_claim(text, {k: lemmas[k] for k in used}, negate)
                    same = len(again) == len(cases) and all(
                        [f[:3] for f in a[1].facts] == [f[:3] for f in b[1].facts] for a, b in zip(again, cases))
                    used = used if same else list(use)
                proof["cases"] = proofs
                return proof, used, ""
        return None, [], f"no proof found for case {len(proofs) + 1} of {len(cases)}"
    except OutOfTime:
        return None, [], "time limit of the certificate search"


def _used(proofs) -> set:
    out = set()
    stack = list(proofs)
    while stack:
        p = stack.pop()
        if isinstance(p, dict):
            if "lemma" in p:
                out.add(p["lemma"])
            stack.extend(v for v in p.values() if isinstance(v, (dict, list)))
        elif isinstance(p, list):
            stack.extend(p)
    return out


def build(raw: dict, verdict: str, counterexample=None, witness=None, lemma_raws=None, seconds: float = 60.0):
    """A checked certificate for a ledger entry ``raw`` (its TOML table) with ``verdict``, or ``(None, why)``.

    ``lemma_raws``: entries of the claims it may use (their certificates must be checked for the checker to
    accept this one)."""
    texts = C.sub_texts(raw)
    cert = claim_header(raw, verdict)
    kind = texts["claim"]["kind"]
    lemmas = {k: C.sub_texts(v)["claim"] for k, v in (lemma_raws or {}).items()}
    t0 = time.process_time()

    def left():
        return max(1.0, seconds - (time.process_time() - t0))

    if verdict == "proved" and kind == "exists":
        pt = witness or raw.get("witness")
        if not pt:
            return None, "no witness"
        cert["witness"] = dict(pt)
    elif verdict == "proved":
        pr, used, why = prove_text(texts["claim"], {k: lemmas[k] for k in raw.get("uses", []) if k in lemmas}, left())
        if pr is None:
            return None, why
        cert["proof"] = pr
        if used:
            cert["uses"] = used
    elif kind == "exists":
        pr, used, why = prove_text(texts["claim"], {}, left(), negate=True)
        if pr is None:
            return None, why
        cert["proof"] = pr
    else:
        cx = counterexample or raw.get("counterexample")
        if not cx:
            return None, "no counterexample"
        cert["counterexample"] = dict(cx)
        role = {"erratum": "correction", "conditional": "condition"}.get(verdict)
        if role:
            sub = texts[role]
            entry = raw.get(role, {})
            uses = entry.get("uses", raw.get("uses", []))
            pr, used, why = prove_text(sub, {k: lemmas[k] for k in uses if k in lemmas}, left())
            if pr is None:
                return None, f"{role}: {why}"
            cert[role] = {"formula": sub["formula"], "domain": sub["domain"], "proof": pr}
            if used:
                cert[role]["uses"] = used
    try:
        C.check_certificate(json.loads(json.dumps(cert)), lemmas)
    except C.Reject as exc:
        return None, f"the checker rejects the found certificate: {exc}"
    return cert, ""


def write(cert: dict, directory: str) -> str:
    os.makedirs(directory, exist_ok=True)
    path = os.path.join(directory, cert["claim"]["id"] + ".json")
    with open(path, "w", encoding="utf-8") as fh:
        json.dump(cert, fh, separators=(",", ":"), ensure_ascii=True)
        fh.write("\n")
    return path


def write_all(*args, **kwargs):
    from .run import write_all as _w

    return _w(*args, **kwargs)
