"""The Python path's overhead, printed as figures (README, "Python"):

1. evaluate_batch of 1000 delta2d points from Python against the same batch timed in C++
   (Problem::EvaluateBatch in a C++ loop), interleaved rounds, one thread;
2. the ask/tell protocol's cost per evaluation in batches of 100: `external` with the minimal
   client (bench/external_client.cc) against the in-process random search, both on the 6-D
   sphere (a ~10 ns cost), so that the difference is the protocol.

    PYTHONPATH=build/release/python /usr/bin/python3 python/benchmark.py \
        --client build/release/bench/trajbench_external_client
"""
import argparse
import statistics
import tempfile
import time

import numpy as np

import trajbench
from trajbench import _trajbench


def batch_overhead(rounds, repeats):
    problem = trajbench.problem("delta2d")
    lower, upper = problem.bounds
    points = np.random.default_rng(1).uniform(lower, upper, (1000, problem.dimension))
    problem.evaluate_batch(points)  # warm up
    ratios, python_times, cpp_times = [], [], []
    for _ in range(rounds):
        start = time.perf_counter()
        for _ in range(repeats):
            problem.evaluate_batch(points)
        python_seconds = (time.perf_counter() - start) / repeats
        cpp_seconds = _trajbench._batch_seconds(problem, points, repeats, 1) / repeats
        python_times.append(python_seconds)
        cpp_times.append(cpp_seconds)
        ratios.append(python_seconds / cpp_seconds)
    print(f"delta2d batch of 1000, one thread: Python {statistics.median(python_times) * 1e3:.3f} ms, "
          f"C++ {statistics.median(cpp_times) * 1e3:.3f} ms per batch; "
          f"ratio Python/C++ median {statistics.median(ratios):.3f} "
          f"(min {min(ratios):.3f}, max {max(ratios):.3f}) over {rounds} rounds of {repeats}")


def protocol_overhead(client, budget, trials):
    spec = {"problems": [{"name": "sphere", "options": {"dimension": 6}}], "trials": trials,
            "budget": budget, "algorithms": [
                {"name": "external", "label": "external",
                 "options": {"command": f"{client} 100"}},
                {"name": "random", "label": "random", "options": {"batch": 100}}]}
    with tempfile.TemporaryDirectory() as out:
        trajbench.run(spec, output=out)
        records = trajbench.load(out)
    wall = {label: statistics.median(r["wall_seconds"] for r in records if r["algorithm"] == label)
            for label in ("external", "random")}
    for record in records:
        assert record["evaluations"] == budget, record
    per_evaluation = (wall["external"] - wall["random"]) / budget
    print(f"ask/tell protocol, batches of 100, 6-D sphere, {budget} evaluations x {trials} trials: "
          f"external {wall['external'] / budget * 1e6:.3f} us, in-process random "
          f"{wall['random'] / budget * 1e6:.3f} us per evaluation (medians); "
          f"overhead {per_evaluation * 1e6:.3f} us per evaluation")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--client", help="the minimal protocol client (trajbench_external_client)")
    parser.add_argument("--rounds", type=int, default=11)
    parser.add_argument("--repeats", type=int, default=20)
    parser.add_argument("--budget", type=int, default=200000)
    parser.add_argument("--trials", type=int, default=5)
    args = parser.parse_args()
    batch_overhead(args.rounds, args.repeats)
    if args.client:
        protocol_overhead(args.client, args.budget, args.trials)


if __name__ == "__main__":
    main()
