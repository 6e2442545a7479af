"""Runs spread over a Dask cluster (``batch``/``sweep`` with ``executor=``) give exactly the
local results; results and scenarios pickle bit for bit; random courses from Python."""

from __future__ import annotations

import pickle
from typing import Any, Iterator

import numpy as np
import pytest

import cpgwalk

STAIRS = [{"flat": 2.0}, {"stairs": 4, "rise": 0.12, "run": 0.3}]


def same_result(a: cpgwalk.Result, b: cpgwalk.Result) -> None:
    assert a.columns == b.columns
    assert a.data.shape == b.data.shape and a.data.tobytes() == b.data.tobytes()
    assert a.metrics == b.metrics
    assert a.scenario == b.scenario


def test_results_and_scenarios_pickle_bit_for_bit() -> None:
    s = cpgwalk.Scenario.walker(STAIRS, duration=3.0, c=1.6)
    assert pickle.loads(pickle.dumps(s)) == s
    r = cpgwalk.run(s)
    back = pickle.loads(pickle.dumps(r))
    same_result(r, back)
    assert not back.data.flags.writeable


def test_batch_through_a_plain_executor_equals_local() -> None:
    from concurrent.futures import ThreadPoolExecutor

    scs = [cpgwalk.Scenario.walker(STAIRS, duration=3.0, c=c) for c in (1.0, 1.4, 1.8)]
    with ThreadPoolExecutor(2) as ex:
        remote = cpgwalk.batch(scs, executor=ex, chunk_size=2)
    for a, b in zip(cpgwalk.batch(scs), remote):
        same_result(a, b)
    with pytest.raises(ValueError, match="chunk_size"):
        cpgwalk.batch(scs, executor=ThreadPoolExecutor(1), chunk_size=0)


def test_random_courses_from_python() -> None:
    a = cpgwalk.Scenario.walker({"random": {"seed": 7, "length": 10.0}}, duration=2.0, control="auto")
    b = cpgwalk.Scenario.walker({"random": {"seed": 7, "length": 10.0}}, duration=2.0, control="auto")
    c = cpgwalk.Scenario.walker({"random": {"seed": 8, "length": 10.0}}, duration=2.0, control="auto")
    ta, tc = a.terrain("l"), c.terrain("l")
    assert np.array_equal(ta, b.terrain("l"))
    assert ta.shape != tc.shape or not np.array_equal(ta, tc)
    assert np.ptp(ta[:, 1]) > 0.01, "a random course is not level"
    with pytest.raises(cpgwalk.ScenarioError, match="terrain.random"):
        cpgwalk.Scenario.walker({"random": {"seed": 7, "lenght": 10.0}})


distributed = pytest.importorskip("distributed")


@pytest.fixture(scope="module")
def client() -> Iterator[Any]:
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None)
    c = distributed.Client(cluster)
    try:
        yield c
    finally:
        c.close()
        cluster.close()


def test_batch_on_a_two_worker_local_cluster_equals_local(client: Any) -> None:
    assert len(client.scheduler_info()["workers"]) == 2
    scs = [cpgwalk.Scenario.walker(STAIRS, duration=3.0, c=c, k=k) for c in (1.0, 1.5, 2.0) for k in (5.0, 9.0)]
    seen: list[tuple[int, int]] = []
    remote = cpgwalk.batch(scs, executor=client, chunk_size=2, progress=lambda d, n: seen.append((d, n)))
    assert seen[-1] == (6, 6) and len(seen) == 3
    for a, b in zip(cpgwalk.batch(scs), remote):
        same_result(a, b)


def test_sweep_on_a_two_worker_local_cluster_equals_local(client: Any) -> None:
    base = cpgwalk.Scenario.walker(STAIRS, duration=3.0)
    local = cpgwalk.sweep(base, c=[1.0, 1.4, 1.8, 2.2], k=[5.0, 9.0])
    remote = cpgwalk.sweep(base, c=[1.0, 1.4, 1.8, 2.2], k=[5.0, 9.0], executor=client)
    assert list(local) == list(remote)
    for k in local:
        x, y = local[k], remote[k]
        if x.dtype == object:
            assert list(x) == list(y), k
        else:
            assert x.tobytes() == y.tobytes(), k
