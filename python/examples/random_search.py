"""Random search in 20 lines against trajbench's ask/tell interface.

    PYTHONPATH=build/release/python /usr/bin/python3 python/examples/random_search.py OUT
"""
import sys

import numpy as np

import trajbench


class RandomSearch:
    """Uniform samples of the box, `batch` at a time, until the budget ends the trial."""

    def __init__(self, problem, budget, rng_seed, batch=100):
        self.lower, self.upper = problem.bounds
        self.rng = np.random.default_rng(rng_seed)
        self.batch = batch
        self.best = np.inf

    def ask(self):
        return self.rng.uniform(self.lower, self.upper, (self.batch, self.lower.size))

    def tell(self, points, values):
        self.best = min(self.best, values.min())


if __name__ == "__main__":
    out = sys.argv[1] if len(sys.argv) > 1 else "out/python-random"
    spec = {"problems": ["delta2d"], "trials": 3, "budget": 5000}
    print(trajbench.run(spec, output=out, algorithms={"py-random": RandomSearch}))
    print(trajbench.report(out))
