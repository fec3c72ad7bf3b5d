"""Checks of the bindings by independent computations: finite differences, identities of
the models, and reference numbers of the thesis that the Rust tests also use.
"""

import numpy as np
import pytest

import pkm
from conftest import ROOT


def central_difference_jacobian(m, poses, mode, h=1e-6):
    """dq/dx by central differences of the inverse kinematics, (n, dof, dof)."""
    n, d = poses.shape
    jac = np.empty((n, d, d))
    for k in range(d):
        step = np.zeros(d)
        step[k] = h
        qp, okp = m.inverse_kinematics(poses + step, mode)
        qm, okm = m.inverse_kinematics(poses - step, mode)
        assert okp.all() and okm.all()
        jac[:, :, k] = (qp - qm) / (2 * h)
    return jac


@pytest.mark.parametrize(
    "make,poses",
    [
        (pkm.Mechanism.prr3, [[0.05, -0.02, 1.0], [0.1, 0.05, 1.2], [0.0, 0.0, 0.7]]),
        (pkm.Mechanism.orthoglide_3axis, [[0.01, 0.02, -0.03], [0.05, -0.04, 0.06]]),
        (pkm.Mechanism.wrist, [[0.1, 0.2], [-0.4, 0.3]]),
        (lambda: pkm.Mechanism.from_file(ROOT / "examples/mechanisms/delta.toml"),
         [[0.0, 0.0, -0.45], [0.05, -0.03, -0.5]]),
    ],
)
def test_jacobian_is_the_derivative_of_the_inverse_kinematics(make, poses):
    # qdot = J xdot (eq. 2.29): J = dq/dx along the working mode's branch
    m = make()
    poses = np.array(poses)
    j, ok = m.jacobian(poses, 0)
    assert ok.all()
    fd = central_difference_jacobian(m, poses, 0)
    np.testing.assert_allclose(j, fd, rtol=1e-6, atol=1e-6 * np.abs(j).max())


def test_vectorized_rows_equal_one_row_calls():
    # row i of a call does not depend on the other rows (nor on the number of threads)
    m = pkm.Mechanism.prr3()
    rng = np.random.default_rng(7)
    poses = np.column_stack(
        [rng.uniform(-0.2, 0.2, 200), rng.uniform(-0.2, 0.2, 200), rng.uniform(0.0, 2.0, 200)]
    )
    batch = m.kinematics(poses, mode=3)
    assert batch["ok"].any() and not batch["ok"].all()
    for i in range(0, 200, 17):
        one = m.kinematics(poses[i : i + 1], mode=3)
        for key in batch:
            np.testing.assert_array_equal(one[key][0], batch[key][i])


def test_orthoglide_is_isotropic_at_its_home_pose():
    # at the origin the legs are along the actuators: J = I and 1/kappa = 1 (Table 4.1 design)
    out = pkm.Mechanism.orthoglide_3axis().kinematics([[0.0, 0.0, 0.0]])
    np.testing.assert_allclose(out["jacobian"][0], np.eye(3), atol=1e-12)
    assert abs(out["inverse_condition"][0] - 1.0) < 1e-12


def test_inverse_condition_is_that_of_the_normalized_jacobian():
    # eq. (2.31): the orientation column of the 3-PRR Jacobian divided by l_ch
    m = pkm.Mechanism.prr3()
    poses = np.array([[0.05, -0.02, 1.0], [0.1, 0.05, 1.2]])
    out = m.kinematics(poses)
    jn = out["jacobian"].copy()
    jn[:, :, 2] /= m.characteristic_length
    s = np.linalg.svd(jn, compute_uv=False)
    np.testing.assert_allclose(out["inverse_condition"], s[:, -1] / s[:, 0], rtol=1e-12)


def test_accuracy_indices_are_those_of_the_compliance_matrix():
    # eq. (2.54): k_xy_min = 1 / sigma_max(C_xy), k_z = 1 / C_zz, k_phi_z = 1 / C_phiz,phiz,
    # with the rows and columns of K ordered (rot_x, rot_y, rot_z, x, y, z)
    model = pkm.Prr3Stiffness()
    poses = [[0.05, -0.02, 1.0], [0.0, 0.0, 0.7], [0.1, 0.05, 1.2]]
    k, ok = model.stiffness(poses)
    acc = model.accuracy(poses)
    assert ok.all()
    np.testing.assert_allclose(k, np.transpose(k, (0, 2, 1)), rtol=1e-12, atol=1e-6)
    c = np.linalg.inv(k)
    np.testing.assert_allclose(acc["k_xy_min"], 1 / np.linalg.eigvalsh(c[:, 3:5, 3:5])[:, -1], rtol=1e-9)
    np.testing.assert_allclose(acc["k_z"], 1 / c[:, 5, 5], rtol=1e-9)
    np.testing.assert_allclose(acc["k_phi_z"], 1 / c[:, 2, 2], rtol=1e-9)


@pytest.mark.parametrize(
    "model,samples",
    [
        (pkm.Dynamics.prr3, [[0.05, -0.02, 1.0], [0.1, 0.05, 1.2]]),
        (pkm.Dynamics.orthoglide_3axis, [[0.01, 0.02, -0.03], [0.05, -0.04, 0.06]]),
    ],
)
def test_dynamics_power_balance(model, samples):
    # tau . qdot = d(T + V)/dt - P_ext (no external wrench here), and T = 0 at rest
    x = np.array(samples)
    rng = np.random.default_rng(3)
    xdot, xddot = rng.normal(0, 0.3, x.shape), rng.normal(0, 2.0, x.shape)
    out = model().inverse_dynamics(x, xdot, xddot)
    np.testing.assert_allclose(
        np.einsum("ij,ij->i", out["actuator_forces"], out["qdot"]), out["actuator_power"], rtol=1e-12
    )
    np.testing.assert_allclose(
        out["actuator_power"], out["energy_rate"] - out["external_power"], rtol=1e-9, atol=1e-9
    )
    rest = model().inverse_dynamics(x, np.zeros_like(x), np.zeros_like(x))
    assert (rest["kinetic_energy"] == 0).all() and (rest["qdot"] == 0).all()


def test_design_i_moving_mass_of_table_2_4():
    # Table 2.4, design I: m_t = 44.5 kg (the slider mass of the study was chosen from it)
    e = pkm.Prr3Study().evaluate([[1.412, 0.319, 0.620, 0.026, 0.023]])
    assert e["feasible"][0]
    assert abs(e["moving_mass"][0] - 44.5) < 0.5


def test_study_parameters_from_json():
    # the working mode as a sixth variable (the thesis' future work) widens the population
    study = pkm.Prr3Study('{"working_mode": "DesignVariable"}')
    assert study.dimension == 6
    lower, upper = study.bounds
    assert upper[5] == 7
    a = study.assess([[1.412, 0.319, 0.620, 0.026, 0.023, 0.0]])
    b = pkm.Prr3Study().assess([[1.412, 0.319, 0.620, 0.026, 0.023]])
    np.testing.assert_array_equal(a["objectives"], b["objectives"])
