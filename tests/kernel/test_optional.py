"""certify.kernel.optional: matplotlib on the Agg backend, or one error naming the install."""
from __future__ import annotations

import builtins

import pytest

from certify.errors import CertifyError, MissingDependency
from certify.kernel.optional import pyplot


def test_pyplot_on_agg():
    pytest.importorskip("matplotlib")
    import matplotlib

    plt = pyplot()
    assert matplotlib.get_backend().lower() == "agg" and hasattr(plt, "subplots")


def test_missing_matplotlib(monkeypatch):
    real = builtins.__import__

    def fake(name, *a, **k):
        if name == "matplotlib" or name.startswith("matplotlib."):
            raise ImportError("no matplotlib")
        return real(name, *a, **k)

    monkeypatch.setattr(builtins, "__import__", fake)
    with pytest.raises(MissingDependency, match="--plot needs matplotlib: pip install matplotlib") as info:
        pyplot("--plot")
    assert isinstance(info.value, CertifyError) and isinstance(info.value, ImportError)
