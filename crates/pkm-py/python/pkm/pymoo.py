"""pymoo interop: a ``pymoo.core.problem.Problem`` around a pkm design or placement problem.

pymoo is an optional dependency (``pip install pymoo``, or the extra ``pkm[pymoo]``): ``import
pkm`` never imports it; importing this module does, and raises ImportError without it.

``PkmProblem(evaluator)`` wraps ``pkm.Prr3Study`` (the 3-PRR synthesis 2.55: objectives as the
study declares them, constraints g1-g6/g7), ``pkm.DescribedFamily`` (the mass of a described
mechanism against its worst translational stiffness, constraint: poses reached) or
``pkm.OrthoglidePlacement`` (the placement 4.29-4.30: E_t, I_delta_f, I_f, tau_max and the 12
constraints of 4.20). ``_evaluate`` sends the whole population to one vectorized Rust call.
pymoo minimizes: maximized objectives (the workspace radius R_w, the stiffness k_t_min) are
negated in ``F``; ``physical(F)`` undoes it. Constraints are the normalized ``g <= 0`` of pkm,
pymoo's convention. A design or placement that cannot be evaluated at all gets ``F = G =
UNEVALUATED`` (a huge finite value: infeasible, ranked last), as pkm-moo ranks a failed
individual last.
"""

import numpy as np

try:
    from pymoo.core.problem import Problem
except ImportError as e:  # pragma: no cover - exercised without pymoo only
    raise ImportError(
        "pkm.pymoo needs pymoo: pip install pymoo (or the extra pkm[pymoo])"
    ) from e

from ._pkm import DescribedFamily, OrthoglidePlacement, Prr3Study

#: ``F`` and ``G`` of a row that could not be evaluated.
UNEVALUATED = 1e30

#: The objectives of ``OrthoglidePlacement.evaluate`` (all minimized), eq. (4.30).
PLACEMENT_OBJECTIVES = [
    ("E_t", "J", "minimize"),
    ("I_delta_f", "N", "minimize"),
    ("I_f", "N", "minimize"),
    ("tau_max", "N m", "minimize"),
]


class PkmProblem(Problem):
    """pymoo problem of a ``Prr3Study``, a ``DescribedFamily`` or an
    ``OrthoglidePlacement``, vectorized.

    ``objectives`` selects objective columns of a placement (default: all four).
    """

    def __init__(self, evaluator, objectives=None):
        if isinstance(evaluator, (Prr3Study, DescribedFamily)):
            specs = evaluator.objectives
            n_constr = len(evaluator.constraint_names)
            columns = list(range(len(specs)))
        elif isinstance(evaluator, OrthoglidePlacement):
            columns = list(objectives) if objectives is not None else [0, 1, 2, 3]
            specs = [PLACEMENT_OBJECTIVES[k] for k in columns]
            n_constr = evaluator.constraint_count
        else:
            raise TypeError(
                "PkmProblem wraps pkm.Prr3Study, pkm.DescribedFamily or pkm.OrthoglidePlacement, "
                f"not {type(evaluator)!r}"
            )
        self.evaluator = evaluator
        self.specs = specs
        self.columns = columns
        self.signs = np.array([-1.0 if s[2] == "maximize" else 1.0 for s in specs])
        lower, upper = evaluator.bounds
        super().__init__(
            n_var=len(lower), n_obj=len(specs), n_ieq_constr=n_constr, xl=lower, xu=upper
        )

    def _evaluate(self, x, out, *args, **kwargs):
        x = np.atleast_2d(np.asarray(x, dtype=float))
        if isinstance(self.evaluator, (Prr3Study, DescribedFamily)):
            r = self.evaluator.assess(x)
            valid = r["assessed"]
        else:
            r = self.evaluator.evaluate(x)
            valid = r["ok"]
        f = r["objectives"][:, self.columns] * self.signs
        g = r["constraints"].copy()
        f[~valid] = UNEVALUATED
        g[~valid] = UNEVALUATED
        out["F"] = f
        out["G"] = g

    def physical(self, f):
        """The physical objective values of pymoo's (minimized) ``F``."""
        return np.asarray(f) * self.signs
