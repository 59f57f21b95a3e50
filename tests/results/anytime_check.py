"""An independent computation of trajbench's anytime measures, to check report.json against.

Usage: anytime_check.py TRIALS_JSONL REPORT_JSON

Reads the trials from TRIALS_JSONL alone (f_ref is the best value in the file, the dimension the
length of a best point: the crafted and baseline folders have no best-known value), computes
ERT per target, the ECDF at the budget grid, the AUC by integrating the ECDF's steps, the
aggregated ECDF and AUC and the fixed-budget quantiles with numpy, and compares them with the
"anytime" object of REPORT_JSON (written by `trajbench report`). Exit 0 when all agree, 1 with
the differences listed, 77 when numpy is missing (ctest counts it as skipped).
"""

import json
import math
import sys

try:
    import numpy as np
except ImportError:
    print(f"skipped: {sys.executable} has no numpy")
    sys.exit(77)


def load(path):
    trials = {}
    with open(path) as f:
        for line in f:
            if line.strip():
                r = json.loads(line)
                trials.setdefault(r["problem"], {}).setdefault(r["algorithm"], []).append(r)
    for cells in trials.values():
        for runs in cells.values():
            runs.sort(key=lambda r: r["trial"])
    return trials


def value(v):
    return math.inf if v is None else float(v)


def runtime(trace, target):
    """Evaluations at the first trace point at or below the target; None when unreached."""
    if not trace:
        return None
    f = np.array([value(p[1]) for p in trace])
    hit = np.nonzero(f <= target)[0]
    return int(trace[hit[0]][0]) if hit.size else None


def step_area(runtimes, pairs, lo, hi):
    """Area under the step function #(runtimes <= x) / pairs over log10 x in [lo, hi],
    normalised by the range; summed interval by interval."""
    if hi <= lo:
        return len(runtimes) / pairs
    logs = np.sort(np.log10(np.asarray(runtimes, dtype=float)))
    edges = np.unique(np.append(logs, math.log10(hi)))
    reached = np.searchsorted(logs, edges[:-1], side="right")
    area = float(np.sum(reached / pairs * np.diff(edges)))
    return area / (math.log10(hi) - math.log10(lo))


def main():
    trials = load(sys.argv[1])
    report = json.load(open(sys.argv[2]))["anytime"]
    deltas = 10.0 ** (1.0 - 0.1 * np.arange(51))
    errors = []

    def close(what, got, want, tol=1e-9):
        if got is None:
            got = math.inf
        if (math.isinf(want) and got == want) or abs(got - want) <= tol * max(1.0, abs(want)):
            return
        errors.append(f"{what}: trajbench {got}, numpy {want}")

    per_problem_x = {}
    for p in report["problems"]:
        label = p["label"]
        cells = trials[label]
        runs_all = [r for runs in cells.values() for r in runs]
        fref = min(value(r["best_value"]) for r in runs_all)
        dim = len(runs_all[0]["best_point"])
        budget = max(r["evaluations"] for r in runs_all)
        targets = np.sort(fref + deltas * (abs(fref) if fref != 0 else 1.0))[::-1]
        close(f"{label} reference", p["reference_value"], fref, 1e-15)
        close(f"{label} budget", p["budget"], budget, 0)
        grid = np.unique(np.floor(float(budget) ** (np.arange(51) / 50.0) + 0.5))
        grid[-1] = budget
        for c in p["cells"]:
            runs = cells[c["algorithm"]]
            rt = [[runtime(r["trace"], t) for t in targets] for r in runs]
            where = f"{label}/{c['algorithm']}"
            for k, t in enumerate(targets):
                hits = [x[k] for x in rt]
                succ = sum(h is not None for h in hits)
                spent = sum(h if h is not None else r["evaluations"] for h, r in zip(hits, runs))
                ert = spent / succ if succ else math.inf
                e = c["ert"][k]
                close(f"{where} target {t} value", e["target"], t, 1e-15)
                close(f"{where} target {t} successes", e["successes"], succ, 0)
                close(f"{where} target {t} ERT", e["ert"], ert, 1e-12)
            reached = np.array([h for x in rt for h in x if h is not None], dtype=float)
            pairs = len(runs) * len(targets)
            want = [float(np.sum(reached <= b)) / pairs for b in grid]
            got = [point for point in c["ecdf"]]
            if len(got) != len(grid):
                errors.append(f"{where}: {len(got)} ECDF budgets, numpy {len(grid)}")
            else:
                for (b, frac), wb, wf in zip(got, grid, want):
                    close(f"{where} ECDF budget", b, wb, 0)
                    close(f"{where} ECDF at {wb}", frac, wf, 1e-12)
            auc = step_area(list(reached), pairs, 1.0, float(budget))
            close(f"{where} AUC", c["auc"], auc, 1e-9)
            for row in c["fixed_budget"]:
                b = max(1, math.floor(row["fraction"] * budget))
                best = []
                for r in runs:
                    seen = [value(q[1]) for q in r["trace"] if q[0] <= b]
                    best.append(seen[-1] if seen else math.inf)
                finite = np.array(best)
                if np.all(np.isfinite(finite)):
                    for key, q in (("median", 50), ("q1", 25), ("q3", 75)):
                        close(f"{where} fixed budget {b} {key}", row[key],
                              float(np.percentile(finite, q)), 1e-12)
            per_problem_x.setdefault(c["algorithm"], []).append(
                (reached / dim, pairs, dim, budget))

    lo = min(1.0 / len(trials[p["label"]][next(iter(trials[p["label"]]))][0]["best_point"])
             for p in report["problems"])
    hi = max(p["budget"] / len(trials[p["label"]][next(iter(trials[p["label"]]))][0]["best_point"])
             for p in report["problems"])
    xgrid = np.logspace(math.log10(lo), math.log10(hi), 51) if hi > lo else np.array([lo])
    xgrid[0], xgrid[-1] = lo, hi
    for agg in report["aggregated"]:
        parts = per_problem_x[agg["algorithm"]]
        close(f"aggregated {agg['algorithm']} problems", agg["problems"], len(parts), 0)
        want = [np.mean([np.sum(x <= g) / pairs for x, pairs, _, _ in parts]) for g in xgrid]
        for (g, frac), wg, wf in zip(agg["ecdf"], xgrid, want):
            close(f"aggregated {agg['algorithm']} x", g, wg, 1e-12)
            close(f"aggregated {agg['algorithm']} ECDF at {wg:.4g}", frac, wf, 1e-12)
        auc = np.mean([step_area(list(x), pairs, lo, hi) for x, pairs, _, _ in parts])
        close(f"aggregated {agg['algorithm']} AUC", agg["auc"], auc, 1e-9)
    ranks = [a["algorithm"] for a in sorted(report["aggregated"], key=lambda a: a["rank"])]
    by_auc = [a["algorithm"] for a in sorted(report["aggregated"], key=lambda a: -a["auc"])]
    if ranks != by_auc:
        errors.append(f"ranking {ranks} is not by AUC {by_auc}")

    if errors:
        print(f"{len(errors)} differences:")
        for e in errors[:50]:
            print("  " + e)
        return 1
    cells = sum(len(p["cells"]) for p in report["problems"])
    print(f"ok: {len(report['problems'])} problems, {cells} cells, {len(deltas)} targets: ERT, "
          "successes, ECDF, AUC, aggregated ECDF and AUC, fixed budget agree")
    return 0


if __name__ == "__main__":
    sys.exit(main())
