#!/usr/bin/env python3
"""The table of docs/planners.md: per problem and algorithm of the result folders given, the
trials, the median gap (f - UB) / UB of the final values, the success rate (gap <= 1e-3, the
report's rule) and, for a planner, the median of its path as found against the any-path lower
bound, (F - LB) / LB, and the median wall time. UB and LB from each folder's manifest (the
committed reference of the instance).

usage: scripts/planners_table.py [--spec SPEC] FOLDER [FOLDER ...]
(--spec: rows in the order of that spec's algorithm labels)
"""
import json
import statistics
import sys
from pathlib import Path


def main(folders, labels=None):
    rows = {}
    order = []
    refs = {}  # the first folder's reference of each problem that has one
    for folder in folders:
        manifest = json.loads((Path(folder) / "manifest.json").read_text())
        for label, info in manifest["problem_info"].items():
            if info.get("reference") and not refs.get(label):
                refs[label] = info["reference"]
    for folder in folders:
        for line in (Path(folder) / "trials.jsonl").read_text().splitlines():
            record = json.loads(line)
            key = (record["problem"], record["algorithm"])
            if key not in rows:
                rows[key] = {"ref": refs.get(record["problem"]), "trials": []}
                order.append(key)
            rows[key]["trials"].append(record)
    print("| problem | algorithm | trials | median gap | success | path as found vs LB | median s |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    def rank(key):
        if labels and key[1] in labels:
            return (key[0], labels.index(key[1]))
        return (key[0], len(labels or []) + order.index(key))

    for key in sorted(order, key=rank):
        ref = rows[key]["ref"]
        trials = rows[key]["trials"]
        if not ref:
            print(f"| {key[0]} | {key[1]} | {len(trials)} | no reference | - | - | - |")
            continue
        ub, lb = ref["ub"], ref["lb"]
        gaps = [((t["best_value"] if t["best_value"] is not None else float("inf")) - ub) / ub
                for t in trials]
        success = sum(g <= 1e-3 for g in gaps) / len(gaps)
        found = [(t["path"]["cost"] - lb) / lb for t in trials
                 if "path" in t and t["path"]["cost"] is not None]
        path = f"{statistics.median(found):.2e} ({len(found)}/{len(trials)} found)" if found else (
            "-" if not any("path" in t for t in trials) else "none found")
        seconds = statistics.median(t["wall_seconds"] for t in trials)
        print(f"| {key[0]} | {key[1]} | {len(trials)} | {statistics.median(gaps):.2e} | "
              f"{success:.0%} | {path} | {seconds:.2f} |")


if __name__ == "__main__":
    args = sys.argv[1:]
    labels = None
    if args[:1] == ["--spec"] and len(args) >= 2:
        spec = json.loads(Path(args[1]).read_text())
        labels = [a.get("label", a["name"]) for a in spec["algorithms"]]
        args = args[2:]
    if not args:
        sys.exit(__doc__)
    main(args, labels)
