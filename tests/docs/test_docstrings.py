"""The docstring examples of the package run as doctests: every ``>>>`` in a module of ``certify`` (its
docstrings, those of its classes and functions) is checked, with ELLIPSIS and NORMALIZE_WHITESPACE as for the
README.  Each module is one test, so a new example is picked up without listing it here."""
from __future__ import annotations

import doctest
import importlib
import pkgutil

import pytest

import certify

#: modules that are entry points (importing them runs the command), not libraries
ENTRY_POINTS = {"certify.__main__", "certify.cli.__main__"}


def _modules() -> list[str]:
    names = ["certify"]
    for info in pkgutil.walk_packages(certify.__path__, "certify."):
        if info.name not in ENTRY_POINTS:
            names.append(info.name)
    return sorted(names)


MODULES = _modules()


def test_every_module_is_walked():
    assert len(MODULES) >= 50
    assert {"certify.curve", "certify.bounds", "certify.ledger.run.engine", "certify.kernel.bernstein"} <= set(MODULES)


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    module = importlib.import_module(name)
    finder = doctest.DocTestFinder(exclude_empty=True)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    report = []
    for test in finder.find(module, name):
        if test.examples:
            runner.run(test, out=report.append)
    assert runner.failures == 0, "".join(report)
