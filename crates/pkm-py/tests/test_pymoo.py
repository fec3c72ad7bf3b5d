"""The pymoo adapter (pkm.pymoo.PkmProblem) and pkm-moo's NSGA-II through the bindings."""

import numpy as np
import pytest

import pkm

pymoo = pytest.importorskip("pymoo")
from pkm.pymoo import UNEVALUATED, PkmProblem  # noqa: E402

DESIGNS = np.array(
    [
        [1.412, 0.319, 0.620, 0.026, 0.023],  # design I, Table 2.4
        [1.0, 0.3, 0.6, 0.02, 0.02],
        [2.0, 0.2, 0.3, 0.01, 0.01],  # not assemblable: assessed, g1 > 0
    ]
)


def test_design_problem_is_the_study_with_maximized_objectives_negated():
    study = pkm.Prr3Study()
    problem = PkmProblem(study)
    assert (problem.n_var, problem.n_obj, problem.n_ieq_constr) == (5, 2, 6)
    np.testing.assert_array_equal(problem.xl, study.bounds[0])
    out = problem.evaluate(DESIGNS, return_as_dictionary=True)
    a = study.assess(DESIGNS)
    # m_t minimized as is, R_w maximized: negated
    np.testing.assert_array_equal(out["F"], a["objectives"] * [1.0, -1.0])
    np.testing.assert_array_equal(out["G"], a["constraints"])
    np.testing.assert_array_equal(problem.physical(out["F"]), a["objectives"])
    assert (out["G"][2] > 0).any() and (out["G"][0] <= 0).all()


def test_described_family_problem_negates_the_stiffness(root):
    family = pkm.DescribedFamily(
        root / "examples/mechanisms/rrr3_stiffness.toml",
        [("l2", 0.25, 0.35), ("r_1", 0.006, 0.014)],
        [[0.0, 0.0, 0.0], [0.03, -0.02, 0.1]],
    )
    problem = PkmProblem(family)
    assert (problem.n_var, problem.n_obj, problem.n_ieq_constr) == (2, 2, 1)
    # the shipped design, and one whose forearms are too short for the poses (unreached)
    x = np.array([[0.3, 0.010], [0.12, 0.010]])
    out = problem.evaluate(x, return_as_dictionary=True)
    a = family.assess(x)
    np.testing.assert_array_equal(out["F"], a["objectives"] * [1.0, -1.0])
    np.testing.assert_array_equal(out["G"], a["constraints"])
    assert out["G"][0, 0] <= 0 < out["G"][1, 0]


def test_rows_that_cannot_be_evaluated_are_infeasible_and_last():
    problem = PkmProblem(pkm.OrthoglidePlacement(), objectives=[0, 3])
    assert (problem.n_var, problem.n_obj, problem.n_ieq_constr) == (4, 2, 12)
    x = np.array([[0.0, 0.0, 0.0, 0.3], [0.5, 0.5, 0.5, 0.0]])  # the second out of reach
    out = problem.evaluate(x, return_as_dictionary=True)
    r = pkm.OrthoglidePlacement().evaluate(x)
    np.testing.assert_array_equal(out["F"][0], r["objectives"][0, [0, 3]])
    assert (out["F"][1] == UNEVALUATED).all() and (out["G"][1] == UNEVALUATED).all()


def test_pymoo_nsga2_runs_on_the_study():
    from pymoo.algorithms.moo.nsga2 import NSGA2
    from pymoo.optimize import minimize

    problem = PkmProblem(pkm.Prr3Study())
    res = minimize(problem, NSGA2(pop_size=8), ("n_gen", 2), seed=1, verbose=False)
    assert res.F is not None and np.isfinite(res.F).all()


def test_wrapping_something_else_raises():
    with pytest.raises(TypeError, match="Prr3Study, pkm.DescribedFamily or pkm.OrthoglidePlacement"):
        PkmProblem(pkm.Mechanism.prr3())


def test_pkm_moo_nsga2_is_deterministic_and_its_front_is_feasible():
    study = pkm.Prr3Study()
    a = study.run_nsga2(8, 3, 42)
    b = study.run_nsga2(8, 3, 42)
    np.testing.assert_array_equal(a["front_x"], b["front_x"])
    np.testing.assert_array_equal(a["front_objectives"], b["front_objectives"])
    assert a["n_evaluations"] == 24 and len(a["front_x"]) > 0
    assert (a["front_constraints"] <= 0).all()
    # the front's values are those of a direct assessment
    np.testing.assert_array_equal(study.assess(a["front_x"])["objectives"], a["front_objectives"])
    with pytest.raises(pkm.DesignError):
        study.run_nsga2(0, 3, 1)
