"""Design sweeps: many design families, each with its own NSGA-II run (pkm-moo), farmed out
by an existing distributed engine (Dask distributed) or run in this process.

A task is ``(family, seed, pop_size, generations)``, with ``family`` the JSON parameters of a
``pkm.Prr3Study`` (its overrides of the default study); ``run_task`` is a pure function of
it (pkm-moo's result depends only on the seed, not on threads or processes), so a sweep gives
the same fronts wherever its tasks run. This module imports no engine: ``run_dask`` takes a
``distributed.Client`` made by the caller (a ``LocalCluster`` here, a SLURM or Kubernetes
cluster elsewhere).

The families of ``working_mode_families()`` are the eight working modes of the 3-PRR (bit
``i`` the branch of leg ``i``), each a synthesis of its own.
"""

import json

import numpy as np

from ._pkm import Prr3Study


def working_mode_families():
    """The 3-PRR study with each of its 8 working modes fixed: JSON parameters."""
    return [json.dumps({"working_mode": {"Fixed": mode}}) for mode in range(8)]


def tasks(families, seeds, pop_size, generations):
    """Every ``(family, seed)`` pair as a task."""
    return [(f, int(s), int(pop_size), int(generations)) for f in families for s in seeds]


def run_task(task):
    """pkm-moo's NSGA-II on one family: a dict of the task and its front (numpy arrays)."""
    family, seed, pop_size, generations = task
    result = Prr3Study(family).run_nsga2(pop_size, generations, seed)
    return {
        "family": family,
        "seed": seed,
        "front_x": np.asarray(result["front_x"]),
        "front_objectives": np.asarray(result["front_objectives"]),
        "n_evaluations": result["n_evaluations"],
    }


def run_local(task_list):
    """The sweep in this process, task after task."""
    return [run_task(t) for t in task_list]


def run_dask(task_list, client):
    """The sweep on the workers of the Dask ``client``, results in the order of the tasks."""
    futures = client.map(run_task, task_list, pure=False)
    return client.gather(futures)
