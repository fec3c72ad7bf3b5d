"""Bad input raises a Python exception naming the problem; it never crashes the interpreter."""

import numpy as np
import pytest

import pkm
from conftest import ROOT


def test_exceptions_are_value_errors():
    for e in (pkm.InputError, pkm.KinematicsError, pkm.StiffnessError, pkm.DynamicsError,
              pkm.DesignError, pkm.PlacementError):
        assert issubclass(e, pkm.PkmError) and issubclass(e, ValueError)


@pytest.mark.parametrize(
    "poses,message",
    [
        (np.zeros(3), "2-D array of shape (n, 3), got shape [3]"),
        (np.zeros((2, 3, 1)), "2-D array"),
        (np.zeros((4, 2)), "must have shape (n, 3), got shape [4, 2]"),
        (np.zeros((4, 0)), "must have shape (n, 3)"),
        ([[0.0, np.nan, 1.0]], "poses[0, 1] is NaN"),
        ([[0.0, 0.0, 1.0], [0.0, 0.0, np.inf]], "poses[1, 2] is inf"),
    ],
)
def test_wrong_arrays_raise_input_error(poses, message):
    m = pkm.Mechanism.prr3()
    for call in (m.inverse_kinematics, m.jacobian, m.inverse_condition, m.kinematics,
                 pkm.Prr3Stiffness().stiffness, pkm.Prr3Stiffness().accuracy):
        with pytest.raises(pkm.InputError) as info:
            call(poses)
        assert message in str(info.value)


def test_non_numeric_input_raises():
    with pytest.raises((TypeError, ValueError)):
        pkm.Mechanism.prr3().kinematics([["a", "b", "c"]])
    with pytest.raises(pkm.InputError, match="got shape"):
        pkm.Mechanism.prr3().kinematics(None)


def test_empty_population_gives_empty_arrays():
    out = pkm.Mechanism.prr3().kinematics(np.zeros((0, 3)))
    assert out["q"].shape == (0, 3) and out["jacobian"].shape == (0, 3, 3)
    assert pkm.Prr3Study().assess(np.zeros((0, 5)))["objectives"].shape == (0, 2)


def test_lists_and_integer_arrays_are_accepted():
    m = pkm.Mechanism.orthoglide_3axis()
    a = m.kinematics([[0, 0, 0]])
    b = m.kinematics(np.zeros((1, 3), dtype=np.int32))
    np.testing.assert_array_equal(a["q"], b["q"])


def test_invalid_mode_raises_kinematics_error():
    with pytest.raises(pkm.KinematicsError, match="mode 8 does not exist"):
        pkm.Mechanism.prr3().inverse_kinematics([[0.0, 0.0, 1.0]], mode=8)
    with pytest.raises(OverflowError):
        pkm.Mechanism.prr3().inverse_kinematics([[0.0, 0.0, 1.0]], mode=-1)


def test_unknown_and_invalid_files_raise_kinematics_error(tmp_path):
    with pytest.raises(pkm.KinematicsError, match="nowhere.toml"):
        pkm.Mechanism.from_file(tmp_path / "nowhere.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text("name = 'x'\n[operational]\nspace = 'planar'\n")
    with pytest.raises(pkm.KinematicsError, match="bad.toml"):
        pkm.Mechanism.from_file(bad)
    with pytest.raises(pkm.KinematicsError):
        pkm.Mechanism.from_file(ROOT / "README.md")


def test_invalid_parameters_raise_with_the_rust_message():
    with pytest.raises(pkm.KinematicsError):
        pkm.Mechanism.prr3(base_radius=-1.0)
    with pytest.raises(pkm.StiffnessError):
        pkm.Prr3Stiffness(leg_radius=0.0)
    with pytest.raises(pkm.DynamicsError):
        pkm.Dynamics.prr3(density=-5.0)
    with pytest.raises(pkm.DynamicsError):
        pkm.Dynamics.orthoglide_3axis(gravity=[0.0, np.nan, 0.0])
    with pytest.raises(pkm.DesignError, match="slider_mass"):
        pkm.Prr3Study('{"slider_mass": -1.0}')
    with pytest.raises(pkm.DesignError, match="params_json"):
        pkm.Prr3Study("not json")
    with pytest.raises(pkm.DesignError, match="unknown field"):
        pkm.Prr3Study('{"no_such_parameter": 1}')
    with pytest.raises(pkm.DesignError, match="JSON object"):
        pkm.Prr3Study("[1, 2]")
    with pytest.raises(pkm.PlacementError):
        pkm.OrthoglidePlacement(width=-0.03)


def test_design_and_placement_populations_are_checked():
    with pytest.raises(pkm.InputError, match=r"population must have shape \(n, 5\)"):
        pkm.Prr3Study().assess(np.zeros((2, 4)))
    with pytest.raises(pkm.InputError, match=r"population\[0, 0\] is NaN"):
        pkm.Prr3Study().evaluate([[np.nan, 0.3, 0.6, 0.02, 0.02]])
    with pytest.raises(pkm.InputError, match=r"population must have shape \(n, 4\)"):
        pkm.OrthoglidePlacement().evaluate(np.zeros((1, 6)))


def test_dynamics_input_is_checked():
    d = pkm.Dynamics.prr3()
    x = np.array([[0.05, -0.02, 1.0], [0.0, 0.0, 0.7]])
    with pytest.raises(pkm.InputError, match="xdot has 1 rows but x has 2"):
        d.inverse_dynamics(x, np.zeros((1, 3)), np.zeros((2, 3)))
    with pytest.raises(pkm.InputError, match=r"xddot\[1, 0\] is inf"):
        d.inverse_dynamics(x, np.zeros((2, 3)), [[0, 0, 0], [np.inf, 0, 0]])
    # a trajectory is evaluated whole: an unreachable sample raises, naming it
    with pytest.raises(pkm.DynamicsError, match="sample 1: .*unreachable"):
        d.inverse_dynamics([[0.05, -0.02, 1.0], [0.0, 0.0, 0.0]], np.zeros((2, 3)), np.zeros((2, 3)))


RRR3 = ROOT / "examples/mechanisms/rrr3_stiffness.toml"
RRR3_POSES = [[0.0, 0.0, 0.0], [0.03, -0.02, 0.1]]


def described(parameters=(("l2", 0.25, 0.35),), poses=RRR3_POSES, mode=0, path=RRR3):
    return pkm.DescribedFamily(path, list(parameters), poses, mode)


def test_described_family_input_is_checked(tmp_path):
    # parameters the description does not have, and bounds it rejects: the Rust message
    with pytest.raises(pkm.DesignError, match="parameters.no_such: unknown parameter"):
        described([("no_such", 0.0, 1.0)])
    with pytest.raises(pkm.DesignError, match="`design parameters` = 0: at least one is needed"):
        described([])
    # a description without sections: the stiffness names the leg, joint and body
    with pytest.raises(pkm.DesignError, match="leg 0, joint 0: link needs beams"):
        described(path=ROOT / "examples/mechanisms/rrr3.toml")
    with pytest.raises(pkm.DesignError, match="mode 8 does not exist"):
        described(mode=8)
    # bounds: finite, in order, each parameter once, named
    with pytest.raises(pkm.InputError, match=r'parameters\[0\] \("l2"\): bounds \(NaN, 0.35\) must be finite'):
        described([("l2", np.nan, 0.35)])
    with pytest.raises(pkm.InputError, match=r'parameters\[1\] \("r_1"\): lower bound 0.02 above'):
        described([("l2", 0.25, 0.35), ("r_1", 0.02, 0.01)])
    with pytest.raises(pkm.InputError, match=r'parameters\[1\] \("l2"\): given twice'):
        described([("l2", 0.25, 0.35), ("l2", 0.2, 0.3)])
    for bad in (("l2", 0.25), "l2", (0.25, 0.3, 0.35), ("l2", "a", 0.3)):
        with pytest.raises(pkm.InputError, match=r"parameters\[0\] must be \(name, lower, upper\)"):
            described([bad])
    # lists serve as well as tuples (JSON gives lists)
    assert described([["l2", 0.25, 0.35]]).parameter_names == ["l2"]
    # poses: the description's dof, finite, at least one
    with pytest.raises(pkm.InputError, match=r"poses must have shape \(n, 3\), got shape \[2, 2\]"):
        described(poses=np.zeros((2, 2)))
    with pytest.raises(pkm.InputError, match=r"poses\[1, 2\] is NaN"):
        described(poses=[[0.0, 0.0, 0.0], [0.0, 0.0, np.nan]])
    with pytest.raises(pkm.DesignError, match="`poses` = 0: at least one is needed"):
        described(poses=np.zeros((0, 3)))
    # files and texts
    with pytest.raises(pkm.KinematicsError, match="nowhere.toml"):
        described(path=tmp_path / "nowhere.toml")
    with pytest.raises(pkm.KinematicsError):
        pkm.DescribedFamily.from_toml("name = 'x'\n", [("l2", 0.25, 0.35)], RRR3_POSES)
    with pytest.raises(pkm.KinematicsError, match="larger than"):
        pkm.DescribedFamily.from_toml("#" * (1 << 21), [("l2", 0.25, 0.35)], RRR3_POSES)
    # populations and runs
    family = described()
    with pytest.raises(pkm.InputError, match=r"population must have shape \(n, 1\)"):
        family.evaluate(np.zeros((2, 3)))
    with pytest.raises(pkm.InputError, match=r"population\[0, 0\] is inf"):
        family.assess([[np.inf]])
    with pytest.raises(pkm.DesignError):
        family.run_nsga2(0, 3, 1)
    # an empty population is empty arrays
    assert family.evaluate(np.zeros((0, 1)))["objectives"].shape == (0, 2)
