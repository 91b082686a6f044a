"""certify.arrange on a Dask distributed cluster (two worker processes) gives the sequential answer."""
from __future__ import annotations

import random

import pytest

from certify import arrange
from certify.cli import main

distributed = pytest.importorskip("distributed")

from test_arrange import random_curve  # noqa: E402


@pytest.fixture(scope="module")
def cluster():
    with distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None,
                                  silence_logs=50) as c:
        yield c


def test_dask_equals_sequential(cluster):
    rng = random.Random(2024)
    curves = [random_curve(rng) for _ in range(14)]
    seq = arrange(curves)
    with distributed.Client(cluster) as client:
        par = arrange(curves, executor=client.get_executor())
    d0, d1 = seq.to_dict(), par.to_dict()
    # deterministic computation, exact ball states shipped back: the decimal intervals are identical
    for key in ("curves", "intersections", "overlaps", "complete"):
        assert d0[key] == d1[key]
    assert par.stats["executor"] == "ClientExecutor" and len(par.intersections) > 0


def test_cli_scheduler(cluster, tmp_path, capsys):
    import json

    rng = random.Random(5)
    curves = [random_curve(rng) for _ in range(6)]
    path = tmp_path / "c.json"
    path.write_text(json.dumps({"curves": [{"points": [[str(x) for x in p] for p in c.points],
                                            "weights": [str(w) for w in c.weights]} for c in curves]}))
    assert main(["arrange", str(path), "--json"]) == 0
    seq = json.loads(capsys.readouterr().out)
    assert main(["arrange", str(path), "--json", "--scheduler", cluster.scheduler_address]) == 0
    par = json.loads(capsys.readouterr().out)
    assert seq["intersections"] == par["intersections"] and par["stats"]["scheduler"] == cluster.scheduler_address
