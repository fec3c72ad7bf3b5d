"""Every binding against the Rust API (reference values of examples/reference_values.rs),
to 1e-12: the thesis mechanisms and described mechanisms (Delta, 3-PRR, wrist, Gough-Stewart),
and the design families of described mechanisms (3-RRR, Orthoglide).
"""

import numpy as np
import pytest

import pkm
from conftest import ROOT, load_reference


def mechanism(entry):
    if entry["path"]:
        return pkm.Mechanism.from_file(ROOT / entry["path"])
    return {
        "prr3": pkm.Mechanism.prr3,
        "orthoglide_3axis": pkm.Mechanism.orthoglide_3axis,
        "wrist": pkm.Mechanism.wrist,
    }[entry["name"]]()


def close(actual, expected, scale=1.0):
    np.testing.assert_allclose(actual, expected, rtol=1e-12, atol=1e-12 * scale)


def mechanism_entries():
    data = load_reference()
    return [pytest.param(i, id=f'{e["name"]}-mode{e["mode"]}') for i, e in enumerate(data["mechanisms"])]


@pytest.mark.parametrize("index", mechanism_entries())
def test_kinematics_equal_the_rust_api(reference, index):
    entry = reference["mechanisms"][index]
    m = mechanism(entry)
    poses = np.array(entry["poses"])
    out = m.kinematics(poses, mode=entry["mode"])
    ok = [r["ok"] for r in entry["rows"]]
    np.testing.assert_array_equal(out["ok"], ok)
    assert any(ok)
    for i, r in enumerate(entry["rows"]):
        if r["ok"]:
            close(out["q"][i], r["q"])
            close(out["jacobian"][i], r["jacobian"], np.abs(r["jacobian"]).max())
            close(out["inverse_condition"][i], r["inverse_condition"])
        else:
            assert not out["q"][i].any() and not out["jacobian"][i].any()
            assert out["inverse_condition"][i] == 0.0
    # the single-purpose calls give the same arrays as the combined one
    q, ok_q = m.inverse_kinematics(poses, mode=entry["mode"])
    j, ok_j = m.jacobian(poses, mode=entry["mode"])
    ic, ok_ic = m.inverse_condition(poses, mode=entry["mode"])
    np.testing.assert_array_equal(q, out["q"])
    np.testing.assert_array_equal(j, out["jacobian"])
    np.testing.assert_array_equal(ic, out["inverse_condition"])
    np.testing.assert_array_equal(ok_j, out["ok"])
    np.testing.assert_array_equal(ok_ic, out["ok"])
    # inverse kinematics alone fails only where the pose is unreachable (not where J is)
    assert all(ok_q[out["ok"]])


@pytest.mark.parametrize("index", mechanism_entries())
def test_strict_raises_the_rust_message_of_the_first_failure(reference, index):
    entry = reference["mechanisms"][index]
    failed = [i for i, r in enumerate(entry["rows"]) if not r["ok"]]
    m = mechanism(entry)
    poses = np.array(entry["poses"])
    if not failed:
        assert m.kinematics(poses, mode=entry["mode"], strict=True)["ok"].all()
        return
    first = failed[0]
    with pytest.raises(pkm.KinematicsError) as info:
        m.jacobian(poses, mode=entry["mode"], strict=True)
    assert str(info.value) == f'row {first}: {entry["rows"][first]["error"]}'


def test_stiffness_equals_the_rust_api(reference):
    entry = reference["stiffness"]
    model = pkm.Prr3Stiffness()
    k, ok = model.stiffness(entry["poses"], mode=entry["mode"])
    acc = model.accuracy(entry["poses"], mode=entry["mode"])
    np.testing.assert_array_equal(ok, [r["ok"] for r in entry["rows"]])
    np.testing.assert_array_equal(acc["ok"], ok)
    for i, r in enumerate(entry["rows"]):
        if not r["ok"]:
            assert not k[i].any() and acc["k_xy_min"][i] == 0.0
            continue
        close(k[i], r["K"], np.abs(r["K"]).max())
        for name in ("k_xy_min", "k_z", "k_phi_z"):
            close(acc[name][i], r[name])


@pytest.mark.parametrize(
    "name,model",
    [("prr3", pkm.Dynamics.prr3), ("orthoglide_3axis", pkm.Dynamics.orthoglide_3axis)],
)
def test_dynamics_equals_the_rust_api(reference, name, model):
    entry = reference["dynamics"][name]
    samples = np.array(entry["samples"])
    out = model().inverse_dynamics(samples[:, 0], samples[:, 1], samples[:, 2], mode=entry["mode"])
    for key in entry["rows"][0]:
        expected = np.array([r[key] for r in entry["rows"]])
        close(out[key], expected, max(np.abs(expected).max(), 1.0))


def test_design_assessment_equals_the_rust_api(reference):
    entry = reference["design"]
    study = pkm.Prr3Study()
    a = study.assess(entry["population"])
    e = study.evaluate(entry["population"])
    for i, r in enumerate(entry["rows"]):
        assert a["assessed"][i] == bool(r["objectives"])
        if r["objectives"]:
            close(a["objectives"][i], r["objectives"])
            close(a["constraints"][i], r["constraints"])
        assert a["feasible"][i] == r["feasible"]
        assert a["infeasibility"][i] == r["infeasibility"]
        assert e["has_mass"][i] == (r["moving_mass"] is not None)
        close(e["moving_mass"][i], r["moving_mass"] or 0.0)
        assert e["has_workspace"][i] == (r["workspace_radius"] is not None)
        close(e["workspace_radius"][i], r["workspace_radius"] or 0.0)
        close(e["home"][i], r["home"] or [0.0, 0.0, 0.0])
        if r["evaluate_constraints"]:
            close(e["constraints"][i], r["evaluate_constraints"])
        assert e["feasible"][i] == r["evaluate_feasible"]


def test_placement_evaluation_equals_the_rust_api(reference):
    entry = reference["placement"]
    out = pkm.OrthoglidePlacement().evaluate(entry["population"])
    for i, r in enumerate(entry["rows"]):
        assert out["ok"][i] == r["ok"]
        if r["ok"]:
            close(out["objectives"][i], r["objectives"])
            close(out["constraints"][i], r["constraints"])
            close(out["placement"][i], r["placement"])
            assert out["feasible"][i] == r["feasible"]
            assert out["errors"][i] is None
        else:
            assert out["errors"][i] == r["error"]
            assert not out["feasible"][i] and not out["objectives"][i].any()


def described_family_entries():
    data = load_reference()
    return [pytest.param(i, id=e["file"].rsplit("/", 1)[-1]) for i, e in enumerate(data["described_families"])]


@pytest.mark.parametrize("index", described_family_entries())
def test_described_family_equals_the_rust_api(reference, index):
    entry = reference["described_families"][index]
    family = pkm.DescribedFamily(
        ROOT / entry["file"], [tuple(p) for p in entry["parameters"]], entry["poses"], entry["mode"]
    )
    population = entry["population"]
    e = family.evaluate(population)
    a = family.assess(population)
    rows = entry["rows"]
    np.testing.assert_array_equal(e["ok"], [r["ok"] for r in rows])
    # the population holds evaluated designs, one with a pose out of reach and one that fails
    assert all(e["ok"][:3]) and not all(e["ok"])
    for i, r in enumerate(rows):
        if r["ok"]:
            close(e["objectives"][i], r["objectives"], max(r["objectives"]))
            assert e["unreached"][i] == r["unreached"] and e["errors"][i] is None
        else:
            assert e["errors"][i] == r["error"]
            assert not e["objectives"][i].any() and e["unreached"][i] == 0
        expected = r["assess"]
        assert a["assessed"][i] == bool(expected["objectives"])
        if expected["objectives"]:
            close(a["objectives"][i], expected["objectives"], max(expected["objectives"]))
            close(a["constraints"][i], expected["constraints"])
        assert a["feasible"][i] == expected["feasible"]
        assert a["infeasibility"][i] == expected["infeasibility"]
    failed = [i for i, r in enumerate(rows) if not r["ok"]]
    with pytest.raises(pkm.DesignError) as info:
        family.evaluate(population, strict=True)
    assert str(info.value) == f'row {failed[0]}: {rows[failed[0]]["error"]}'
    with pytest.raises(pkm.DesignError, match=f"row {failed[0]}: "):
        family.assess(population, strict=True)


def test_the_described_reference_has_a_design_short_of_its_poses(reference):
    # the 3-RRR's forearms of 0.12 m do not reach two of its three poses: g = 2/3
    rows = [r for e in reference["described_families"] for r in e["rows"]]
    assert any(r["ok"] and r["unreached"] > 0 and not r["assess"]["feasible"] for r in rows)
