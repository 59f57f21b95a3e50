"""trajbench for Python: the problems, the harness and the result folders of the C++ library.

    import trajbench
    p = trajbench.problem("delta2d")
    p(x); p.evaluate_batch(X)                      # X: (n, d) float64, not copied
    trajbench.run({"problems": ["delta2d"], "trials": 5, "budget": 2000},
                  output="out/mine", algorithms={"mine": my_algorithm})
    trajbench.load("out/mine"); trajbench.report("out/mine")

A Python algorithm is a callable taking (problem, budget, rng_seed): either a function that
minimises by calling `problem` (a TrialProblem: every evaluation counts against the budget and
the one past it raises BudgetExhausted, which the harness catches), or a class whose instances
have ask() -> (n, d) array (None when done) and tell(X, values). Python trials run one at a
time, holding the GIL; C++ trials of the same run go on in parallel. See docs/python.md.
"""
import json as _json
import os as _os

from ._trajbench import (  # noqa: F401
    BudgetExhausted,
    InputError,
    Problem,
    TrialProblem,
    algorithms,
    problems,
)
from . import _trajbench

__all__ = [
    "BudgetExhausted", "InputError", "Problem", "TrialProblem", "algorithms", "problems",
    "problem", "run", "load", "manifest", "report",
]


def problem(name, **options):
    """The registered problem `name` with its options set, e.g. problem("maze2d", seed=7).

    Raises InputError (a ValueError) with the command line's message for an unknown name or
    a bad option."""
    return Problem(name, options)


def run(spec=None, output=None, algorithms=None, resume=False, quiet=True, suite=None,
        scale="quick", include=None):
    """Runs an experiment into the result folder `output`, as `trajbench run` does.

    `spec` is a dict in the spec format (docs/experiments.md) or the path of a spec file.
    `algorithms` maps labels to Python algorithms; the spec may name them in its "algorithms"
    list (as "label" or {"name": "label", ...}); those it does not name are appended.

    With `suite` (a suite's name or file) instead of a spec, the run is the suite's at `scale`
    (`trajbench run --suite SUITE --scale SCALE`): its instances, trials, budget and seed; the
    Python algorithms run with the restart policy the scale gives an added algorithm, and
    `include` lists the suite's own algorithms to run beside them, by label (none by default).
    Returns {"total", "already_done", "finished", "failed", "stopped"}."""
    algorithms = dict(algorithms or {})
    if output is None:
        raise InputError("trajbench.run: give the result folder, output=...")
    if suite is not None:
        if spec is not None:
            raise InputError("trajbench.run: give a spec or a suite, not both")
        text, restart = _trajbench._suite_spec(str(suite), str(scale), list(include or []))
        spec = _json.loads(text)
        restart = _json.loads(restart)
        source = f"{suite}@{scale}"
        for label in algorithms:
            entry = {"name": label, "label": label}
            if restart is not None:
                entry["restart"] = restart
            spec["algorithms"].append(entry)
        return _trajbench._run(_json.dumps(spec), source, str(output), algorithms, bool(resume),
                               bool(quiet))
    if spec is None:
        raise InputError("trajbench.run: give a spec (a dict or a file) or a suite")
    if isinstance(spec, (str, _os.PathLike)):
        source = str(spec)
        with open(spec) as handle:
            spec = _json.load(handle)
    else:
        source = "spec"
        spec = _json.loads(_json.dumps(spec))  # a deep copy that must be JSON
    if not isinstance(spec, dict):
        raise InputError(f"{source}: a spec is a JSON object")
    entries = list(spec.get("algorithms", []))
    named = {entry if isinstance(entry, str) else entry.get("name") for entry in entries
             if isinstance(entry, (str, dict))}
    entries += [label for label in algorithms if label not in named]
    spec["algorithms"] = entries
    return _trajbench._run(_json.dumps(spec), source, str(output), algorithms, bool(resume),
                           bool(quiet))


def load(directory, frame=False):
    """The trials of a result folder as a list of dicts (one per line of trials.jsonl; see
    results/FORMAT.md), or with frame=True as a pandas DataFrame (needs pandas; the best point
    and the trace stay lists in their cells)."""
    records = _trajbench._load(str(directory))["trials"]
    if not frame:
        return records
    try:
        import pandas
    except ImportError as error:
        raise ImportError("trajbench.load(frame=True) needs pandas (Debian: python3-pandas)") from error
    return pandas.DataFrame.from_records(records)


def manifest(directory):
    """The manifest.json of a result folder, as a dict."""
    return _trajbench._load(str(directory))["manifest"]


def report(directory, out=None, tolerance=1e-3, alpha=0.05):
    """Writes report.md, summary.csv, report.json and convergence.csv into `out` (default: the
    folder), as `trajbench report` does, and returns the Markdown."""
    return _trajbench._report(str(directory), "" if out is None else str(out), float(tolerance),
                              float(alpha))
