"""scipy.optimize.differential_evolution and dual_annealing as trajbench algorithms.

Each is a function minimise(problem, budget, rng_seed) that calls the problem; the budget is
trajbench's: the evaluation past it raises trajbench.BudgetExhausted out of scipy, and the
harness ends the trial there with exactly `budget` evaluations.

    PYTHONPATH=build/release/python /usr/bin/python3 python/examples/scipy_de.py OUT
"""
import sys

from scipy.optimize import differential_evolution, dual_annealing

import trajbench


def scipy_de(problem, budget, rng_seed):
    bounds = list(zip(problem.lower, problem.upper))
    # maxiter so large that the budget, not scipy, ends the run; no polishing (L-BFGS-B).
    differential_evolution(problem, bounds, maxiter=10**9, popsize=15, tol=0, polish=False,
                           seed=rng_seed)


def scipy_dual_annealing(problem, budget, rng_seed):
    bounds = list(zip(problem.lower, problem.upper))
    dual_annealing(problem, bounds, maxiter=10**9, maxfun=10**12, seed=rng_seed)


if __name__ == "__main__":
    out = sys.argv[1] if len(sys.argv) > 1 else "out/python-scipy"
    spec = {"problems": ["delta2d"], "trials": 3, "budget": 20000, "algorithms": ["random"]}
    print(trajbench.run(spec, output=out,
                        algorithms={"scipy-de": scipy_de, "scipy-da": scipy_dual_annealing}))
    print(trajbench.report(out))
