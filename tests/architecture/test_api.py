"""The public API: ``__all__`` is the contract, every documented name works, no function shadows a module,
and ``import certify`` is cheap (PEP 562)."""
from __future__ import annotations

import importlib
import pkgutil
import subprocess
import sys
import types

import certify


def test_every_public_name_resolves():
    for name in certify.__all__:
        assert getattr(certify, name) is not None, name
    assert set(certify.__all__) <= set(dir(certify))


def test_documented_names():
    from certify.bounds import bound_eq16
    from certify.io import read, read_glyphs, read_svg

    assert callable(bound_eq16) and callable(read) and callable(read_glyphs) and callable(read_svg)
    for name in ("intersect", "flatten", "arrange", "max_height", "all_bounds", "bound", "load_curve", "read"):
        assert callable(getattr(certify, name)), name


def test_no_function_shadows_a_module():
    """For every submodule m of a package p, the attribute p.m is the module m itself."""
    for info in pkgutil.walk_packages(certify.__path__, "certify."):
        if info.name.endswith("__main__"):
            continue
        module = importlib.import_module(info.name)
        parent_name, _, last = info.name.rpartition(".")
        parent = sys.modules[parent_name]
        assert getattr(parent, last) is module, f"{parent_name}.{last} is {getattr(parent, last)!r}, not the module"
        assert isinstance(module, types.ModuleType)


def test_import_certify_loads_nothing_heavy():
    code = ("import sys, certify; "
            "print(sorted(m for m in sys.modules if m.startswith('certify') or m in "
            "('numpy', 'flint', 'sympy', 'z3')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "['certify']"


def test_a_name_loads_only_its_layer():
    code = ("import sys, certify; certify.RationalBezier; "
            "print(sorted(m for m in ('numpy', 'sympy', 'z3', 'certify.intersection', 'certify.ledger') "
            "if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def test_a_command_line_call_loads_only_its_command():
    """`certify --version` and `certify --help` load no numerics; `certify verify --help` neither numpy nor the
    intersector; `certify intersect --help` not the ledger (each subcommand's parser is built only when named)."""
    code = ("import sys, contextlib, io\n"
            "from certify.cli import main\n"
            "with contextlib.redirect_stdout(io.StringIO()):\n"
            "    try:\n"
            "        main(sys.argv[1:])\n"
            "    except SystemExit:\n"
            "        pass\n"
            "print(sorted(m for m in ('numpy', 'flint', 'sympy', 'z3', 'certify.intersection', 'certify.flattening',"
            " 'certify.ledger', 'certify.bounds') if m in sys.modules))")
    expect = {("--version",): [], ("--help",): [], ("verify", "--help"): [],
              ("intersect", "--help"): ["certify.bounds", "certify.intersection", "flint", "numpy"]}
    for argv, loaded in expect.items():
        out = subprocess.run([sys.executable, "-c", code, *argv], capture_output=True, text=True, check=True).stdout
        assert out.strip().splitlines()[-1] == repr(loaded), argv
