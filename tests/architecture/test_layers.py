"""The package's architecture, checked: layers import only downward, no import cycle between modules, and
the exact oracle shares no code with the subdivision intersector."""
from __future__ import annotations

import ast
import functools
import sys
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[2] / "certify"

#: layer of each part of the package: a module may import modules of its own part, or of a lower layer
LAYERS = {
    "certify": -1,  # the facade: its names are imported on first use (importlib), never at import time
    "certify.errors": 0,
    "certify.check": 0,  # the certificate checker: the standard library only
    "certify.kernel": 1,
    "certify.ledger": 1,
    "certify.curve": 2,
    "certify.height": 3,
    "certify.io": 3,
    "certify.bounds": 4,
    "certify.oracle": 5,
    "certify.intersection": 6,
    "certify.flattening": 7,
    "certify.arrangement": 7,
    "certify.cli": 9,
    "certify.__main__": 10,
}
#: what the exact oracle may import from certify (it has its own root isolation and equations)
ORACLE_MAY_IMPORT = {"certify.errors", "certify.kernel.balls", "certify.kernel.decimals"}
#: the one module of the intersector that calls the oracle (``intersect(..., method="exact")``)
ORACLE_CALLERS = {"certify.intersection.exact_method"}


def module_name(path: Path) -> str:
    rel = path.relative_to(PACKAGE.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def imports(path: Path) -> set[str]:
    """Every certify module ``path`` imports, at any depth of the file (function-level imports count)."""
    name = module_name(path)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            subs = [mod + "." + a.name for a in node.names if _exists(mod + "." + a.name)]
            out |= set(subs)
            if len(subs) < len(node.names):  # some names are attributes of mod itself
                out.add(mod)
    return {m for m in out if m == "certify" or m.startswith("certify.")}


def _exists(module: str) -> bool:
    path = PACKAGE.parent / module.replace(".", "/")
    return path.with_suffix(".py").exists() or (path / "__init__.py").exists()


def part(module: str) -> str:
    for key in sorted(LAYERS, key=len, reverse=True):
        if module == key or module.startswith(key + "."):
            return key
    raise AssertionError(f"{module} belongs to no layer: add it to LAYERS")


@functools.lru_cache(maxsize=1)
def _graph() -> tuple:
    return tuple((module_name(p), frozenset(imports(p))) for p in sorted(PACKAGE.rglob("*.py")))


def graph() -> dict[str, set[str]]:
    """module -> the certify modules it imports (the files are read once per test run)."""
    return {m: set(deps) for m, deps in _graph()}


def test_every_module_is_in_a_layer():
    for module in graph():
        part(module)


def test_imports_go_only_downward():
    bad = []
    for module, deps in graph().items():
        here = part(module)
        for dep in deps:
            there = part(dep)
            if there != here and LAYERS[there] >= LAYERS[here]:
                bad.append(f"{module} imports {dep} ({there} is not below {here})")
    assert not bad, "\n".join(bad)


def test_no_import_cycle():
    g = graph()
    known = set(g)

    def target(dep):  # `from .x import y` names the package x's __init__ or module x
        return dep if dep in known else None

    state: dict[str, int] = {}
    stack: list[str] = []
    cycles = []

    def visit(m):
        state[m] = 1
        stack.append(m)
        for d in sorted(g[m]):
            d = target(d)
            if d is None or d == m or (m.startswith(d + ".") and d in known and _is_package(d)):
                continue  # a module importing its own package's __init__ (re-exports) is not a cycle
            if state.get(d) == 1:
                cycles.append(stack[stack.index(d):] + [d])
            elif d not in state:
                visit(d)
        stack.pop()
        state[m] = 2

    for m in sorted(g):
        if m not in state:
            visit(m)
    assert not cycles, "\n".join(" -> ".join(c) for c in cycles)


def _is_package(module: str) -> bool:
    return (PACKAGE.parent / module.replace(".", "/") / "__init__.py").exists()


def test_the_oracle_imports_only_what_it_may():
    stdlib = set(sys.stdlib_module_names)
    for path in sorted((PACKAGE / "oracle").rglob("*.py")):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                names = [] if node.level else [node.module]
            else:
                continue
            for n in names:
                assert n.split(".")[0] in stdlib | {"flint"}, f"{path.name} imports {n}"
        deps = imports(path)
        assert {d for d in deps if not d.startswith("certify.oracle")} <= ORACLE_MAY_IMPORT, (path.name, deps)


def test_only_the_exact_method_calls_the_oracle():
    for module, deps in graph().items():
        if part(module) == "certify.intersection" and any(d.startswith("certify.oracle") for d in deps):
            assert module in ORACLE_CALLERS, f"{module} imports the oracle"
    for module, deps in graph().items():
        if part(module) == "certify.oracle":
            assert not any(part(d) == "certify.intersection" for d in deps), module


# inside the ledger: the language, then the records every method returns, the methods, running, output
LEDGER_ROLES = {"certify.ledger.language": 0, "certify.ledger.options": 1, "certify.ledger.results": 1,
                "certify.ledger.methods": 2, "certify.ledger.run": 3, "certify.ledger.output": 4}


def _role(module: str) -> str | None:
    for key in LEDGER_ROLES:
        if module == key or module.startswith(key + "."):
            return key
    return None


def test_the_ledger_s_roles_import_only_downward():
    bad = []
    for module, deps in graph().items():
        if not module.startswith("certify.ledger."):
            continue
        here = _role(module)
        assert here is not None, f"{module}: not in one of the ledger's roles {sorted(LEDGER_ROLES)}"
        for dep in deps:
            there = _role(dep)
            if there is not None and there != here and LEDGER_ROLES[there] >= LEDGER_ROLES[here]:
                bad.append(f"{module} imports {dep} ({there} is not below {here})")
    assert not bad, "\n".join(bad)
