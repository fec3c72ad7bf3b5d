"""Design sweeps: many design families, each with its own NSGA-II run (pkm-moo), farmed out
by an existing distributed engine (Dask distributed) or run in this process.

A task is ``(family, seed, pop_size, generations)``. A family is either

* a string: the JSON parameters of a ``pkm.Prr3Study`` (its overrides of the default study),
  as ``working_mode_families()`` gives them; or
* a dict: a described family (``pkm.DescribedFamily``) with the keys ``name`` (a label),
  ``toml`` (the text of the description) or ``file`` (its path, which every worker must be
  able to read), ``parameters`` (a list of ``[name, lower, upper]``), ``poses`` (a list of
  poses, each ``dof`` operational coordinates in SI units) and ``mode`` (the working mode),
  as ``described_families()`` gives them.

``run_task`` is a pure function of the task: the families of ``described_families()`` carry
the text of their description, so a worker reads no file, and pkm-moo's result depends only
on the seed, not on threads or processes. A sweep therefore gives the same fronts wherever
its tasks run. This module imports no engine: ``run_dask`` takes a ``distributed.Client``
made by the caller (a ``LocalCluster`` here, a SLURM or Kubernetes cluster elsewhere).

The families of ``working_mode_families()`` are the eight working modes of the 3-PRR (bit
``i`` the branch of leg ``i``), each a synthesis of its own. Those of
``described_families()`` are the shipped descriptions that have bodies and sections
(``examples/mechanisms/*_stiffness.toml``: the 3-PRR, the Orthoglide 3-axis and the 3-RRR),
each varied over a few of its parameters around the shipped values (objectives: the mass of
its bodies, kg, against its worst translational stiffness over the poses, N/m).
"""

import json
import os
import pathlib

import numpy as np

from ._pkm import DescribedFamily, Prr3Study

#: The environment variable naming the folder of the shipped descriptions
#: (``examples/mechanisms`` of the repository), read when ``described_families`` is given none.
EXAMPLES_ENV = "PKM_EXAMPLES"

#: The described families of the sweep: the file in ``examples/mechanisms``, the design
#: parameters ``(name, lower, upper)`` around the shipped values (which every box contains),
#: poses reached at the shipped values in the working mode, and the mode.
DESCRIBED = [
    {
        # thesis sec. 2.3, design I of Table 2.4: bar length L_b and the radii of the bars
        # and platform links (m); poses (x_P, y_P, phi) (m, m, rad) around the home posture
        "name": "prr3",
        "file": "prr3_stiffness.toml",
        "parameters": [["L", 0.5, 0.75], ["r_j", 0.015, 0.035], ["r_p", 0.015, 0.03]],
        "poses": [[0.0, 0.0, 1.0], [0.05, -0.02, 1.0], [-0.05, 0.05, 1.1]],
        "mode": 0,
    },
    {
        # Table 4.3 geometry: parallelogram length L and width d (m), mass of a bar (kg, the
        # bar's section follows from it); poses (x, y, z) (m) around the isotropic point
        "name": "orthoglide",
        "file": "orthoglide_stiffness.toml",
        "parameters": [["L", 0.28, 0.36], ["d", 0.06, 0.10], ["m_bar", 0.08, 0.16]],
        "poses": [[0.0, 0.0, 0.0], [0.04, -0.03, 0.05], [-0.05, -0.05, -0.05]],
        "mode": 0,
    },
    {
        # the 3-RRR (ASSUMED bodies): forearm length l2 and the radii of the arms and
        # forearms (m); poses (x, y, phi) (m, m, rad) around the centre
        "name": "rrr3",
        "file": "rrr3_stiffness.toml",
        "parameters": [["l2", 0.25, 0.35], ["r_1", 0.006, 0.014], ["r_2", 0.005, 0.012]],
        "poses": [[0.0, 0.0, 0.0], [0.03, -0.02, 0.1], [-0.02, 0.03, -0.1]],
        "mode": 0,
    },
]

#: The shipped descriptions that ``ChainStiffness`` and ``described_mass`` accept but that are
#: not swept, and why.
EXCLUDED = {
    "prr3_dynamics.toml": "the 3-PRR of prr3_stiffness.toml with point-mass sliders: its family "
    "is prr3's with a constant mass (3 m_s) added to every design, the same trade-off",
    "wrist.toml": "no body and no spring at all: mass 0, and every design's stiffness fails "
    "(rigid legs, a singular compliance)",
}

_SPEC_KEYS = {"name", "toml", "file", "parameters", "poses", "mode"}


def working_mode_families():
    """The 3-PRR study with each of its 8 working modes fixed: JSON parameters."""
    return [json.dumps({"working_mode": {"Fixed": mode}}) for mode in range(8)]


def examples_folder(examples=None):
    """The folder of the shipped descriptions: ``examples``, else ``$PKM_EXAMPLES``.

    The wheel does not ship the descriptions: pass ``examples/mechanisms`` of a checkout of
    the repository, or set ``PKM_EXAMPLES`` to it. Raises ``FileNotFoundError`` naming the
    folder if it is not one, ``ValueError`` if neither is given.
    """
    folder = examples if examples is not None else os.environ.get(EXAMPLES_ENV)
    if folder is None:
        raise ValueError(
            "described_families needs the folder of the shipped descriptions "
            f"(examples/mechanisms of the repository): pass it, or set {EXAMPLES_ENV}"
        )
    folder = pathlib.Path(folder)
    if not folder.is_dir():
        raise FileNotFoundError(f"{folder}: not a folder of mechanism descriptions")
    return folder


def described_families(examples=None):
    """The shipped descriptions with bodies and sections as described families: one dict
    per entry of ``DESCRIBED``, with the text of the description under ``toml`` (read from
    ``examples_folder(examples)``) and its path under ``file``."""
    folder = examples_folder(examples)
    families = []
    for entry in DESCRIBED:
        path = folder / entry["file"]
        spec = json.loads(json.dumps(entry))  # a deep copy of plain lists
        spec["file"] = str(path)
        spec["toml"] = path.read_text()
        families.append(spec)
    return families


def described_family(spec):
    """The ``pkm.DescribedFamily`` of a family dict (keys as the module says).

    Raises ``ValueError`` for an unknown or missing key, and the errors of
    ``pkm.DescribedFamily`` for the values.
    """
    unknown = set(spec) - _SPEC_KEYS
    if unknown:
        raise ValueError(f"unknown keys of a described family: {sorted(unknown)}")
    missing = {"parameters", "poses"} - set(spec)
    if missing or ("toml" not in spec and "file" not in spec):
        raise ValueError(
            "a described family needs 'parameters', 'poses' and 'toml' or 'file'; "
            f"missing: {sorted(missing) or ['toml or file']}"
        )
    parameters = [(str(n), float(lo), float(hi)) for n, lo, hi in spec["parameters"]]
    poses = np.asarray(spec["poses"], dtype=float)
    mode = int(spec.get("mode", 0))
    if "toml" in spec:
        return DescribedFamily.from_toml(spec["toml"], parameters, poses, mode)
    return DescribedFamily(spec["file"], parameters, poses, mode)


def family_of(family):
    """The evaluator of a family: a ``pkm.Prr3Study`` for a JSON string, a
    ``pkm.DescribedFamily`` for a dict."""
    if isinstance(family, str):
        return Prr3Study(family)
    if isinstance(family, dict):
        return described_family(family)
    raise TypeError(
        "a family is the JSON parameters of a Prr3Study (str) or a described family (dict), "
        f"not {type(family).__name__}"
    )


def tasks(families, seeds, pop_size, generations):
    """Every ``(family, seed)`` pair as a task."""
    return [(f, int(s), int(pop_size), int(generations)) for f in families for s in seeds]


def run_task(task):
    """pkm-moo's NSGA-II on one family: a dict of the task and its front (numpy arrays)."""
    family, seed, pop_size, generations = task
    result = family_of(family).run_nsga2(pop_size, generations, seed)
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
