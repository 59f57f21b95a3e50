#!/usr/bin/env python3
"""Compares two Google Benchmark JSON files, for a human looking at a performance change.

usage: scripts/compare_benchmarks.py BASE.json NEW.json [--alpha 0.05]

Write the files with repetitions, and keep them (no --benchmark_report_aggregates_only):

    build/release/bench/trajbench_bench --benchmark_format=json \\
        --benchmark_repetitions=10 > base.json

Per benchmark: the medians of real_time over the repetitions, their ratio new/base (above 1 is
slower) and the two-sided Mann-Whitney U test over the repetitions (scipy.stats.mannwhitneyu).
A file holding only aggregates gives the ratio of the "median" aggregates and no test.
Wall-clock times on a shared machine are noisy: this is for reading, not a CI gate (the gate
counts instructions: scripts/instruction_gate.sh).

The python3 first on PATH may lack scipy; the script then re-runs itself with the interpreter
scripts/find_python.sh names (Debian's /usr/bin/python3 with python3-scipy).
Exit: 0 compared, 2 unusable input or no Python with scipy.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
TO_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def ensure_scipy():
    try:
        import scipy.stats  # noqa: F401
        return
    except ImportError:
        pass
    if os.environ.get("TRAJBENCH_COMPARE_REEXEC"):
        sys.exit("compare_benchmarks: error: the interpreter find_python.sh named has no scipy")
    # Overridable so that the test can check the message below.
    finder = os.environ.get("TRAJBENCH_FIND_PYTHON", os.path.join(HERE, "find_python.sh"))
    found = subprocess.run(["bash", finder, "scipy"], capture_output=True, text=True)
    python = found.stdout.strip()
    if found.returncode != 0 or not python:
        sys.stderr.write(
            "compare_benchmarks: error: no Python 3 interpreter with scipy found (tried "
            "$TRAJBENCH_PYTHON, /usr/bin/python3 and python3 on PATH); install python3-scipy "
            "(Debian) or point TRAJBENCH_PYTHON at an interpreter that has scipy\n")
        sys.exit(2)
    os.environ["TRAJBENCH_COMPARE_REEXEC"] = "1"
    os.execv(python, [python] + sys.argv)


def load(path):
    """Per benchmark: {'samples': [ns per repetition], 'median': ns from an aggregate}."""
    try:
        with open(path) as f:
            data = json.load(f)
        entries = data["benchmarks"]
    except (OSError, ValueError, KeyError, TypeError) as e:
        sys.stderr.write(f"compare_benchmarks: error: {path}: not a Google Benchmark JSON "
                         f"file ({e})\n")
        sys.exit(2)
    runs = {}
    order = []
    for i, entry in enumerate(entries):
        try:
            if entry.get("error_occurred"):
                continue
            name = entry.get("run_name", entry["name"])
            ns = float(entry["real_time"]) * TO_NS[entry.get("time_unit", "ns")]
            run = runs.get(name)
            if run is None:
                run = runs[name] = {"samples": [], "median": None}
                order.append(name)
            if entry.get("run_type", "iteration") == "iteration":
                run["samples"].append(ns)
            elif entry.get("aggregate_name") == "median":
                run["median"] = ns
        except (KeyError, ValueError, TypeError) as e:
            sys.stderr.write(f"compare_benchmarks: error: {path}: benchmarks[{i}]: {e!r}\n")
            sys.exit(2)
    return runs, order


def median_of(run):
    return statistics.median(run["samples"]) if run["samples"] else run["median"]


def time_text(ns):
    for unit, scale in (("s", 1e9), ("ms", 1e6), ("us", 1e3)):
        if ns >= scale:
            return f"{ns / scale:.4g} {unit}"
    return f"{ns:.4g} ns"


def main(argv):
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("base", help="Google Benchmark JSON of the reference build")
    parser.add_argument("new", help="Google Benchmark JSON of the build to compare")
    parser.add_argument("--alpha", type=float, default=0.05,
                        help="level at which a difference is called slower or faster")
    args = parser.parse_args(argv)
    alpha = args.alpha
    ensure_scipy()
    from scipy.stats import mannwhitneyu

    base, base_order = load(args.base)
    new, _ = load(args.new)
    print(f"base: {args.base}\nnew:  {args.new}\n")
    print("| benchmark | n base/new | median base | median new | new/base | U p (two-sided) | |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for name in base_order:
        if name not in new:
            continue
        b, n = base[name], new[name]
        mb, mn = median_of(b), median_of(n)
        if mb is None or mn is None or mb <= 0:
            print(f"| {name} | - | - | - | - | - | no median time |")
            continue
        ratio = mn / mb
        if len(b["samples"]) >= 2 and len(n["samples"]) >= 2:
            p = mannwhitneyu(n["samples"], b["samples"], alternative="two-sided").pvalue
            p_text = f"{p:.4f}"
            note = ("slower" if ratio > 1 else "faster") if p < alpha else "no clear difference"
        else:
            p_text = "-"
            note = "no repetitions: rerun with --benchmark_repetitions=N, without aggregates only"
        print(f"| {name} | {len(b['samples'])}/{len(n['samples'])} | {time_text(mb)} | "
              f"{time_text(mn)} | {ratio:.3f} | {p_text} | {note} |")
    only_base = [x for x in base_order if x not in new]
    only_new = [x for x in new if x not in base]
    if only_base:
        print(f"\nonly in base: {', '.join(only_base)}")
    if only_new:
        print(f"\nonly in new: {', '.join(only_new)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
