"""The Python path's overhead, printed as figures (docs/python.md, "Overhead"):

1. evaluate_batch of 1000 delta2d points from Python against the same batch timed in C++
   (Problem::EvaluateBatch in a C++ loop), one thread, CPU time of the calling thread,
   interleaved rounds;
2. the ask/tell protocol's cost per evaluation in batches of 100: `external` with the minimal
   client (bench/external_client.cc) against the in-process random search, both on the 6-D
   sphere (a ~10 ns cost), so that the difference is the protocol: CPU time of trajbench and
   the client together, and the trials' wall time.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_overhead.py \
        --client build/release/bench/trajbench_external_client
"""
import argparse
import resource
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
        start = time.thread_time()  # CPU time: a loaded machine moves it far less than wall time
        for _ in range(repeats):
            problem.evaluate_batch(points)
        python_seconds = (time.thread_time() - start) / repeats
        cpp_seconds = _trajbench._batch_seconds(problem, points, repeats, 1) / repeats
        python_times.append(python_seconds)
        cpp_times.append(cpp_seconds)
        ratios.append(python_seconds / cpp_seconds)
    print(f"delta2d batch of 1000, one thread, CPU time: Python {statistics.median(python_times) * 1e3:.3f} ms, "
          f"C++ {statistics.median(cpp_times) * 1e3:.3f} ms per batch; "
          f"ratio Python/C++ median {statistics.median(ratios):.3f} "
          f"(min {min(ratios):.3f}, max {max(ratios):.3f}) over {rounds} rounds of {repeats}")


def cpu_seconds():
    """CPU time of this process and of its reaped children (the protocol's clients)."""
    own = resource.getrusage(resource.RUSAGE_SELF)
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def timed_run(algorithm, budget, trials):
    spec = {"problems": [{"name": "sphere", "options": {"dimension": 6}}], "trials": trials,
            "budget": budget, "algorithms": [algorithm]}
    with tempfile.TemporaryDirectory() as out:
        start = cpu_seconds()
        trajbench.run(spec, output=out)
        cpu = cpu_seconds() - start
        records = trajbench.load(out)
    for record in records:
        assert record["evaluations"] == budget and record["termination"] == "budget_exhausted", record
    wall = statistics.median(r["wall_seconds"] for r in records)
    return cpu / (budget * trials), wall / budget


def protocol_overhead(client, budget, trials):
    external = {"name": "external", "options": {"command": f"{client} 100"}}
    random = {"name": "random", "options": {"batch": 100}}
    external_cpu, external_wall = timed_run(external, budget, trials)
    random_cpu, random_wall = timed_run(random, budget, trials)
    print(f"ask/tell protocol, batches of 100, 6-D sphere, {budget} evaluations x {trials} trials, "
          f"per evaluation: CPU (trajbench + client) external {external_cpu * 1e6:.3f} us, "
          f"in-process random {random_cpu * 1e6:.3f} us, overhead "
          f"{(external_cpu - random_cpu) * 1e6:.3f} us; wall (median trial) external "
          f"{external_wall * 1e6:.3f} us, random {random_wall * 1e6:.3f} us, overhead "
          f"{(external_wall - random_wall) * 1e6:.3f} us")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--client", help="the minimal protocol client (trajbench_external_client)")
    parser.add_argument("--rounds", type=int, default=21)
    parser.add_argument("--repeats", type=int, default=20)
    parser.add_argument("--budget", type=int, default=200000)
    parser.add_argument("--trials", type=int, default=5)
    args = parser.parse_args()
    batch_overhead(args.rounds, args.repeats)
    if args.client:
        protocol_overhead(args.client, args.budget, args.trials)


if __name__ == "__main__":
    main()
