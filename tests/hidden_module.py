"""Tests of what happens when an optional dependency is missing: ``hide(monkeypatch, "matplotlib")`` makes every
import of it (and of its submodules) fail for the rest of the test."""
from __future__ import annotations

import builtins


def hide(monkeypatch, module: str) -> None:
    real = builtins.__import__

    def fake(name, *args, **kw):
        if name == module or name.startswith(module + "."):
            raise ImportError(f"no {module}")
        return real(name, *args, **kw)

    monkeypatch.setattr(builtins, "__import__", fake)
