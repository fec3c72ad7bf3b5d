"""pymoo's NSGA-II on pkm's 3-PRR study (through ``pkm.pymoo.PkmProblem``) against pkm-moo's
NSGA-II on the same study, with the same small budget (population 30, 20 generations: 600
designs each), a few seeds each.

    python crates/pkm-py/examples/pymoo_vs_pkm_moo.py [generations] [seeds]

Both fronts are compared by their hypervolume in the normalized objective plane
(m_t / 100 kg minimized, -R_w / 1 m), reference point (1, 0), the larger the better, and by
their best m_t and R_w. The initial populations differ (pymoo: random sampling; pkm-moo: a
scrambled Sobol sequence), as do the operators' details, so this is a comparison of two
implementations on one problem, not a test that they agree.
"""

import sys
import time

import numpy as np
from pymoo.algorithms.moo.nsga2 import NSGA2
from pymoo.indicators.hv import HV
from pymoo.optimize import minimize

import pkm
from pkm.pymoo import PkmProblem

POP = 30
SCALE = np.array([100.0, 1.0])  # m_t (kg), -R_w (m)
HYPERVOLUME = HV(ref_point=np.array([1.0, 0.0]))


def hypervolume(physical):
    if len(physical) == 0:
        return 0.0
    f = np.column_stack([physical[:, 0], -physical[:, 1]]) / SCALE
    return float(HYPERVOLUME(f))


def main():
    generations = int(sys.argv[1]) if len(sys.argv) > 1 else 20
    seeds = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    study = pkm.Prr3Study()
    problem = PkmProblem(study)
    print(f"3-PRR study, population {POP}, {generations} generations, seeds 1..{seeds}")
    print("run      seed  front  hypervolume  best m_t (kg)  best R_w (m)  time (s)")
    for seed in range(1, seeds + 1):
        start = time.perf_counter()
        res = minimize(problem, NSGA2(pop_size=POP), ("n_gen", generations), seed=seed, verbose=False)
        elapsed = time.perf_counter() - start
        feasible = res.F is not None and res.G is not None
        front = problem.physical(np.atleast_2d(res.F)) if feasible else np.zeros((0, 2))
        if feasible:
            front = front[(np.atleast_2d(res.G) <= 0).all(axis=1)]
        report("pymoo", seed, front, elapsed)

        start = time.perf_counter()
        ours = study.run_nsga2(POP, generations, seed)
        report("pkm-moo", seed, ours["front_objectives"], time.perf_counter() - start)


def report(name, seed, front, elapsed):
    hv = hypervolume(front)
    best_m = front[:, 0].min() if len(front) else float("nan")
    best_r = front[:, 1].max() if len(front) else float("nan")
    print(f"{name:8} {seed:4}  {len(front):5}  {hv:11.4f}  {best_m:13.2f}  {best_r:12.3f}  {elapsed:8.1f}")


if __name__ == "__main__":
    main()
