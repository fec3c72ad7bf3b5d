"""The distributed sweep on a 2-worker Dask LocalCluster equals the single-process run, for
the 3-PRR working modes and for the described families (each shipped description with
bodies and sections, each with its own NSGA-II run)."""

import json
import pathlib
import re

import numpy as np
import pytest

import pkm
from pkm import sweep

distributed = pytest.importorskip("distributed")


@pytest.fixture(scope="module")
def client():
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0"
    ) as cluster, distributed.Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        yield client


@pytest.fixture(scope="module")
def described(root):
    return sweep.described_families(root / "examples" / "mechanisms")


def assert_same_sweep(local, remote, evaluations):
    assert len(remote) == len(local)
    for a, b in zip(local, remote):
        assert (a["family"], a["seed"]) == (b["family"], b["seed"])
        np.testing.assert_array_equal(a["front_x"], b["front_x"])
        np.testing.assert_array_equal(a["front_objectives"], b["front_objectives"])
        assert a["n_evaluations"] == evaluations


def test_working_mode_families_are_the_eight_modes():
    families = sweep.working_mode_families()
    assert [json.loads(f)["working_mode"]["Fixed"] for f in families] == list(range(8))


def test_dask_sweep_equals_the_single_process_run(client):
    task_list = sweep.tasks(sweep.working_mode_families()[:4], seeds=[1, 2], pop_size=8, generations=3)
    local = sweep.run_local(task_list)
    remote = sweep.run_dask(task_list, client)
    assert len(local) == 8
    assert_same_sweep(local, remote, 24)
    # the families differ: not every working mode gives the same front
    fronts = {r["front_objectives"].tobytes() for r in local if r["seed"] == 1}
    assert len(fronts) > 1


def test_described_families_are_the_shipped_descriptions_with_sections(described):
    assert [f["name"] for f in described] == ["prr3", "orthoglide", "rrr3"]
    for spec in described:
        family = sweep.described_family(spec)
        assert family.parameter_names == [p[0] for p in spec["parameters"]]
        # the bounds are around the shipped values, and the shipped design reaches every pose
        lower, upper = family.bounds
        x0 = family.description_values
        assert ((lower < x0) & (x0 < upper)).all(), spec["name"]
        e = family.evaluate([x0], strict=True)
        assert e["unreached"][0] == 0 and e["ok"][0]
        assert (e["objectives"][0] > 0).all()
        assert family.assess([x0])["feasible"][0]


def test_every_shipped_description_the_stiffness_reads_is_swept_or_excluded(root, described):
    """A description qualifies if ChainStiffness and described_mass accept it (the family's
    constructor checks both): the qualifying files are those swept and those excluded with a
    reason."""
    accepted = set()
    for path in sorted((root / "examples" / "mechanisms").glob("*.toml")):
        # the first parameter and its value (the descriptions use TOML 1.1's multi-line
        # inline tables, which Python's tomllib does not read)
        table = path.read_text().split("[parameters]", 1)[1]
        name, value = re.search(r"^(\w+)\s*=\s*([-+0-9.eE]+)", table, re.MULTILINE).groups()
        value = float(value)
        dof = pkm.Mechanism.from_file(path).dof
        try:
            pkm.DescribedFamily(path, [(name, value, value)], np.zeros((1, dof)))
        except pkm.DesignError:
            continue
        accepted.add(path.name)
    swept = {pathlib.Path(spec["file"]).name for spec in described}
    assert accepted == swept | set(sweep.EXCLUDED), accepted
    assert not swept & set(sweep.EXCLUDED)


def test_the_examples_folder_comes_from_the_argument_or_the_environment(root, monkeypatch, tmp_path):
    folder = root / "examples" / "mechanisms"
    monkeypatch.delenv(sweep.EXAMPLES_ENV, raising=False)
    with pytest.raises(ValueError, match=sweep.EXAMPLES_ENV):
        sweep.described_families()
    with pytest.raises(FileNotFoundError, match="nowhere"):
        sweep.described_families(tmp_path / "nowhere")
    monkeypatch.setenv(sweep.EXAMPLES_ENV, str(folder))
    assert sweep.described_families() == sweep.described_families(folder)


def test_a_task_is_the_same_from_the_text_or_the_file(described):
    spec = described[2]
    from_file = {k: v for k, v in spec.items() if k != "toml"}
    a = sweep.run_task((spec, 3, 6, 2))
    b = sweep.run_task((from_file, 3, 6, 2))
    np.testing.assert_array_equal(a["front_x"], b["front_x"])
    np.testing.assert_array_equal(a["front_objectives"], b["front_objectives"])


def test_bad_family_specs_raise_naming_the_problem(described):
    with pytest.raises(ValueError, match="unknown keys.*'param'"):
        sweep.described_family({**described[0], "param": 1})
    spec = {k: v for k, v in described[0].items() if k != "poses"}
    with pytest.raises(ValueError, match="missing: \\['poses'\\]"):
        sweep.described_family(spec)
    spec = {k: v for k, v in described[0].items() if k not in ("toml", "file")}
    with pytest.raises(ValueError, match="toml or file"):
        sweep.described_family(spec)
    with pytest.raises(TypeError, match="not int"):
        sweep.run_task((7, 1, 8, 3))


def test_dask_sweep_over_the_described_families_equals_the_single_process_run(described, client):
    task_list = sweep.tasks(described, seeds=[1, 2], pop_size=8, generations=3)
    local = sweep.run_local(task_list)
    remote = sweep.run_dask(task_list, client)
    assert len(local) == 6
    assert_same_sweep(local, remote, 24)
    for r in local:
        # every family gives a feasible front, and its values are direct evaluations
        assert len(r["front_x"]) > 0
        family = sweep.family_of(r["family"])
        np.testing.assert_array_equal(family.assess(r["front_x"])["objectives"], r["front_objectives"])
    # the seeds differ, and so do the families
    by_family = {}
    for r in local:
        by_family.setdefault(r["family"]["name"], []).append(r["front_x"].tobytes())
    assert all(len(set(fronts)) == 2 for fronts in by_family.values())


def test_the_snippet_of_the_guide_runs(root, monkeypatch, capsys):
    text = (root / "docs" / "guide" / "distributed.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.DOTALL)
    (snippet,) = [b for b in blocks if "described_families(" in b and "run_dask(" in b]
    monkeypatch.chdir(root)
    monkeypatch.delenv(sweep.EXAMPLES_ENV, raising=False)
    exec(compile(snippet, "docs/guide/distributed.md", "exec"), {"__name__": "__main__"})
    lines = capsys.readouterr().out.splitlines()
    # 3 described families, 2 seeds each, every front non-empty
    assert len(lines) == 6, lines
    assert all(line.endswith("designs on the front") and " 0 designs" not in line for line in lines)
