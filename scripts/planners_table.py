#!/usr/bin/env python3
"""The tables of docs/planners.md: per problem and algorithm of the result folders given, the
trials, the median gap (f - UB) / UB of the final values, the success rate (gap <= 1e-3, the
report's rule) and, for a planner, the median of its path as found against the any-path lower
bound, (F - LB) / LB, and the median wall time. UB and LB from each folder's manifest (the
committed reference of the instance). A folder may be an archive (trials.jsonl.gz).

usage: scripts/planners_table.py [--spec SPEC] FOLDER [FOLDER ...]
       scripts/planners_table.py --suite FOLDER [FOLDER ...]
       scripts/planners_table.py --speedup LINEAR_FOLDER GRID_FOLDER
(--spec: rows in the order of that spec's algorithm labels; --suite: a summary over the
suite's instances, one per family, then one row per instance with every algorithm's median gap
and success rate; --speedup: per problem and algorithm of two runs that differ only in the planners' option
neighbours, linear and grid, the median wall time of a trial of each, their ratio, and
whether the trials' values are the same)
"""
import gzip
import json
import statistics
import sys
from pathlib import Path

SUCCESS = 1e-3


def read_trials(folder):
    folder = Path(folder)
    plain = folder / "trials.jsonl"
    if plain.exists():
        text = plain.read_text()
    else:
        with gzip.open(folder / "trials.jsonl.gz", "rt") as f:
            text = f.read()
    return [json.loads(line) for line in text.splitlines() if line.strip()]


def load(folders):
    """(cells {(problem, algorithm): [records]}, order of the cells, references, family)."""
    cells, order, refs, family = {}, [], {}, {}
    for folder in folders:
        manifest = json.loads((Path(folder) / "manifest.json").read_text())
        for label, info in manifest["problem_info"].items():
            if info.get("reference") and not refs.get(label):
                refs[label] = info["reference"]
            family.setdefault(label, info.get("name", label))
    for folder in folders:
        for record in read_trials(folder):
            key = (record["problem"], record["algorithm"])
            if key not in cells:
                cells[key] = []
                order.append(key)
            cells[key].append(record)
    return cells, order, refs, family


def gaps(trials, ref):
    ub = ref["ub"]
    return [((t["best_value"] if t["best_value"] is not None else float("inf")) - ub) / ub
            for t in trials]


def path_gaps(trials, ref):
    return [(t["path"]["cost"] - ref["lb"]) / ref["lb"] for t in trials
            if "path" in t and t["path"]["cost"] is not None]


def cell_table(folders, labels=None):
    cells, order, refs, _ = load(folders)
    print("| problem | algorithm | trials | median gap | success | path as found vs LB | median s |")
    print("| --- | --- | --- | --- | --- | --- | --- |")

    def rank(key):
        if labels and key[1] in labels:
            return (key[0], labels.index(key[1]))
        return (key[0], len(labels or []) + order.index(key))

    for key in sorted(order, key=rank):
        ref = refs.get(key[0])
        trials = cells[key]
        if not ref:
            print(f"| {key[0]} | {key[1]} | {len(trials)} | no reference | - | - | - |")
            continue
        g = gaps(trials, ref)
        success = sum(x <= SUCCESS for x in g) / len(g)
        found = path_gaps(trials, ref)
        path = f"{statistics.median(found):.2e} ({len(found)}/{len(trials)} found)" if found else (
            "-" if not any("path" in t for t in trials) else "none found")
        seconds = statistics.median(t["wall_seconds"] for t in trials)
        print(f"| {key[0]} | {key[1]} | {len(trials)} | {statistics.median(g):.2e} | "
              f"{success:.0%} | {path} | {seconds:.2f} |")


def suite_tables(folders):
    cells, order, refs, family = load(folders)
    algorithms = list(dict.fromkeys(key[1] for key in order))
    instances = list(dict.fromkeys(key[0] for key in order))
    families = list(dict.fromkeys(family[i] for i in instances))

    def scored(scope, algorithm):
        """(trials, reference, gaps) of each instance of scope that has both."""
        for instance in scope:
            trials = cells.get((instance, algorithm))
            ref = refs.get(instance)
            if trials and ref:
                yield trials, ref, gaps(trials, ref)

    def summary(scope):
        """Per algorithm: trials per cell, median of the cells' median gaps, mean success rate,
        instances solved (best trial within the tolerance), median path gap, median seconds."""
        rows = []
        for algorithm in algorithms:
            medians, rates, path_medians, seconds, counts, solved = [], [], [], [], set(), 0
            for trials, ref, g in scored(scope, algorithm):
                medians.append(statistics.median(g))
                rates.append(sum(x <= SUCCESS for x in g) / len(g))
                solved += min(g) <= SUCCESS
                found = path_gaps(trials, ref)
                if found:
                    path_medians.append(statistics.median(found))
                seconds += [t["wall_seconds"] for t in trials]
                counts.add(len(trials))
            if not medians:
                continue
            path = f"{statistics.median(path_medians):.2e}" if path_medians else "-"
            rows.append(f"| {algorithm} | {'/'.join(map(str, sorted(counts)))} | "
                        f"{statistics.median(medians):.2e} | {statistics.mean(rates):.0%} | "
                        f"{solved} of {len(medians)} | {path} | {statistics.median(seconds):.2f} |")
        return rows

    header = ("| algorithm | trials | median gap | success | solved | path as found vs LB | "
              "median s |\n| --- | --- | --- | --- | --- | --- | --- |")
    print(f"All {len(instances)} instances\n")
    print(header)
    print("\n".join(summary(instances)))
    print("\nPer family: median of the instances' median gaps (mean success rate)\n")
    scopes = {name: [i for i in instances if family[i] == name] for name in families}
    print("| algorithm | " + " | ".join(f"{name} ({len(scope)})" for name, scope in scopes.items())
          + " |")
    print("| --- |" + " --- |" * len(scopes))
    for algorithm in algorithms:
        row = []
        for scope in scopes.values():
            medians, rates = [], []
            for _, _, g in scored(scope, algorithm):
                medians.append(statistics.median(g))
                rates.append(sum(x <= SUCCESS for x in g) / len(g))
            row.append(f"{statistics.median(medians):.1e} ({statistics.mean(rates):.0%})"
                       if medians else "-")
        print(f"| {algorithm} | " + " | ".join(row) + " |")
    print("\nPer instance: median gap (success rate)\n")
    print("| instance | " + " | ".join(algorithms) + " |")
    print("| --- |" + " --- |" * len(algorithms))
    for instance in instances:
        ref = refs.get(instance)
        row = []
        for algorithm in algorithms:
            trials = cells.get((instance, algorithm))
            if not trials or not ref:
                row.append("-")
                continue
            g = gaps(trials, ref)
            row.append(f"{statistics.median(g):.1e} ({sum(x <= SUCCESS for x in g) / len(g):.0%})")
        print(f"| {instance} | " + " | ".join(row) + " |")


def speedup_table(linear_folder, grid_folder):
    linear_cells, order, _, _ = load([linear_folder])
    grid_cells, _, _, _ = load([grid_folder])
    print("| problem | algorithm | trials | median s, linear | median s, grid | ratio | same values |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for key in order:
        linear, grid = linear_cells[key], grid_cells.get(key)
        if not grid:
            continue
        slow = statistics.median(t["wall_seconds"] for t in linear)
        fast = statistics.median(t["wall_seconds"] for t in grid)
        same = ([(t["trial"], t["best_value"]) for t in sorted(grid, key=lambda t: t["trial"])] ==
                [(t["trial"], t["best_value"]) for t in sorted(linear, key=lambda t: t["trial"])])
        print(f"| {key[0]} | {key[1]} | {len(grid)} | {slow:.2f} | {fast:.2f} | {slow / fast:.1f} | "
              f"{'yes' if same else 'no'} |")


if __name__ == "__main__":
    args = sys.argv[1:]
    if args[:1] == ["--speedup"] and len(args) == 3:
        speedup_table(args[1], args[2])
        sys.exit(0)
    if args[:1] == ["--suite"]:
        if len(args) < 2:
            sys.exit(__doc__)
        suite_tables(args[1:])
        sys.exit(0)
    labels = None
    if args[:1] == ["--spec"] and len(args) >= 2:
        spec = json.loads(Path(args[1]).read_text())
        labels = [a.get("label", a["name"]) for a in spec["algorithms"]]
        args = args[2:]
    if not args:
        sys.exit(__doc__)
    cell_table(args, labels)
