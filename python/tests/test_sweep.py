"""Sweeps: in order, with their edits, equal to the serial results; failed cases reported."""

import pytest

import whirl
from conftest import EXAMPLES

BASE = EXAMPLES / "bearing.toml"
# Six vertical loads on the example bearing, N (its own load is 2000 N).
LOADS = [500.0, 1000.0, 2000.0, 4000.0, 8000.0, 16000.0]
CHANGES = [{"operating.load": [0.0, -w]} for w in LOADS]


def _serial():
    base = whirl.load_case(BASE)
    return [whirl.bearing(whirl.apply_edits(base, c)) for c in CHANGES]


@pytest.fixture(scope="module")
def serial():
    return _serial()


def _check(results, serial):
    assert [r["edits"] for r in results] == CHANGES
    assert all("error" not in r for r in results), results
    eps = [r["result"]["eccentricity_ratio"] for r in results]
    assert all(a < b for a, b in zip(eps, eps[1:])), eps
    assert [r["result"] for r in results] == serial
    # The load is carried: the film force balances each case's load.
    for r, w in zip(results, LOADS):
        fy = r["result"]["force_N"][1]
        assert fy == pytest.approx(w, rel=1e-3)


def test_sweep_on_a_local_dask_cluster(serial):
    distributed = pytest.importorskip("dask.distributed")
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster, distributed.Client(cluster) as client:
        results = whirl.sweep(BASE, CHANGES, client=client)
    _check(results, serial)


def test_sweep_on_a_process_pool_keeps_the_good_cases(serial):
    changes = CHANGES[:2] + [{"geometry.clearance": -1.0}] + CHANGES[2:3]
    results = whirl.sweep(BASE, changes, max_workers=2)
    assert [r["edits"] for r in results] == changes
    assert "geometry.clearance" in results[2]["error"]
    assert results[2]["error"].startswith("WhirlError")
    assert [results[i]["result"] for i in (0, 1, 3)] == serial[:3]
