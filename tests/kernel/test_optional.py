"""certify.kernel.optional: matplotlib on the Agg backend, or one error naming the install."""
from __future__ import annotations

import pytest
from hidden_module import hide

from certify.errors import CertifyError, MissingDependency
from certify.kernel.optional import pyplot


def test_pyplot_on_agg():
    pytest.importorskip("matplotlib")
    import matplotlib

    plt = pyplot()
    assert matplotlib.get_backend().lower() == "agg" and hasattr(plt, "subplots")


def test_missing_matplotlib(monkeypatch):
    hide(monkeypatch, "matplotlib")
    with pytest.raises(MissingDependency, match="--plot needs matplotlib: pip install matplotlib") as info:
        pyplot("--plot")
    assert isinstance(info.value, CertifyError) and isinstance(info.value, ImportError)
