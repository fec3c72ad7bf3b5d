"""The distributed sweep on a 2-worker Dask LocalCluster equals the single-process run."""

import json

import numpy as np
import pytest

from pkm import sweep

distributed = pytest.importorskip("distributed")


def test_working_mode_families_are_the_eight_modes():
    families = sweep.working_mode_families()
    assert [json.loads(f)["working_mode"]["Fixed"] for f in families] == list(range(8))


def test_dask_sweep_equals_the_single_process_run():
    task_list = sweep.tasks(sweep.working_mode_families()[:4], seeds=[1, 2], pop_size=8, generations=3)
    local = sweep.run_local(task_list)
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster, distributed.Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        remote = sweep.run_dask(task_list, client)
    assert len(remote) == len(local) == 8
    for a, b in zip(local, remote):
        assert (a["family"], a["seed"]) == (b["family"], b["seed"])
        np.testing.assert_array_equal(a["front_x"], b["front_x"])
        np.testing.assert_array_equal(a["front_objectives"], b["front_objectives"])
        assert a["n_evaluations"] == 24
    # the families differ: not every working mode gives the same front
    fronts = {r["front_objectives"].tobytes() for r in local if r["seed"] == 1}
    assert len(fronts) > 1
