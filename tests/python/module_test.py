"""Tests of the Python package (python/src/module.cc, python/trajbench/__init__.py) and its
examples (python/examples/). ctest runs them with the interpreter of scripts/find_python.sh:

    PYTHONPATH=build/release/python TRAJBENCH_CLI=build/release/apps/trajbench \
        /usr/bin/python3 tests/python/module_test.py -v
"""
import json
import math
import os
import pathlib
import subprocess
import sys
import tempfile
import unittest

import numpy as np

import trajbench

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python" / "examples"))
import random_search  # noqa: E402
import scipy_de  # noqa: E402

CLI = os.environ.get("TRAJBENCH_CLI", str(ROOT / "build" / "release" / "apps" / "trajbench"))
CLIENT = ROOT / "tests" / "algorithms" / "external_client.py"
# A feasible delta2d trajectory from docs/tasks.md (`trajbench eval delta2d --x ...`).
DELTA2D_X = [-6.501907, 45.315199, 17.219431, 55.795003, 51.779122, 21.221652]

try:
    import scipy  # noqa: F401
    HAVE_SCIPY = True
except ImportError:
    HAVE_SCIPY = False


def cli(*arguments):
    return subprocess.run([CLI, *arguments], capture_output=True, text=True)


def trials_by_key(directory):
    return {(r["problem"], r["algorithm"], r["trial"]): r for r in trajbench.load(directory)}


class Scratch(unittest.TestCase):
    def setUp(self):
        self._scratch = tempfile.TemporaryDirectory()
        self.scratch = pathlib.Path(self._scratch.name)

    def tearDown(self):
        self._scratch.cleanup()


class Registries(unittest.TestCase):
    def test_lists_problems_and_algorithms_with_defaults(self):
        problems = trajbench.problems()
        self.assertIn("delta2d", problems)
        self.assertEqual(problems["rastrigin"]["options"]["dimension"]["default"], 6)
        algorithms = trajbench.algorithms()
        self.assertEqual(algorithms["ga"]["options"]["population"]["default"], 1000)
        self.assertEqual(algorithms["pso"]["options"]["alpha"]["default"], 0.7)
        self.assertIn("external", algorithms)
        self.assertEqual(algorithms["external"]["options"]["timeout"]["default"], 30)
        self.assertEqual(list(problems), json.loads(json.dumps(list(problems))))


class Problems(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.delta2d = trajbench.problem("delta2d")

    def test_describes_itself(self):
        p = self.delta2d
        self.assertEqual(p.name, "delta2d")
        self.assertEqual(p.dimension, 6)
        lower, upper = p.bounds
        self.assertEqual(lower.shape, (6,))
        self.assertTrue(np.all(lower < upper))
        # The UB of the committed certified reference (problems/references/delta2d.json).
        self.assertAlmostEqual(p.best_known_value, 159.3585, delta=1e-3)
        self.assertIsNone(trajbench.problem("delta2d", n=4).best_known_value)
        sphere = trajbench.problem("sphere", dimension=3)
        self.assertEqual(sphere.best_known_value, 0.0)
        self.assertEqual(list(sphere.known_optimum), [0.0, 0.0, 0.0])
        self.assertEqual(sphere.options["dimension"], 3)
        self.assertTrue(any(item["name"] == "epsilon" for item in p.parameters))

    def test_cost_is_the_command_lines_bit_for_bit(self):
        value = self.delta2d(DELTA2D_X)
        shown = cli("eval", "delta2d", "--x", ",".join(map(str, DELTA2D_X)), "--json")
        self.assertEqual(shown.returncode, 0, shown.stderr)
        expected = json.loads(shown.stdout)
        self.assertEqual(value, expected["penalised_cost"])
        detailed = self.delta2d.evaluate_detailed(DELTA2D_X)
        self.assertEqual(detailed["penalised_cost"], value)
        self.assertEqual(detailed["segments"], expected["segments"])
        self.assertAlmostEqual(value, 159.461640, places=5)
        self.assertTrue(self.delta2d.is_feasible(DELTA2D_X))
        self.assertFalse(self.delta2d.is_feasible([-70, 20, 0, 0, 50, 0]))

    def test_batch_equals_single_points_for_any_layout_and_thread_count(self):
        rng = np.random.default_rng(4)
        lower, upper = self.delta2d.bounds
        points = rng.uniform(lower, upper, (300, 6))
        single = np.array([self.delta2d(x) for x in points])
        for threads in (1, 2):
            np.testing.assert_array_equal(self.delta2d.evaluate_batch(points, threads=threads), single)
        np.testing.assert_array_equal(self.delta2d.evaluate_batch(np.asfortranarray(points)), single)
        np.testing.assert_array_equal(self.delta2d.evaluate_batch(points[::2]), single[::2])
        np.testing.assert_array_equal(self.delta2d.evaluate_batch(points.tolist()), single)

    def test_bad_input_raises_with_the_command_lines_message(self):
        with self.assertRaises(trajbench.InputError) as caught:
            trajbench.problem("nosuch")
        shown = cli("eval", "nosuch", "--x", "0")
        self.assertEqual(shown.returncode, 2)
        self.assertEqual(shown.stderr.strip(), "error: " + str(caught.exception))
        self.assertIn("unknown problem 'nosuch'; valid problems: ", str(caught.exception))
        with self.assertRaises(trajbench.InputError) as caught:
            trajbench.problem("maze2d", obstacels=3)
        shown = cli("eval", "maze2d", "--set", "obstacels=3", "--x", "0")
        self.assertEqual(shown.stderr.strip(), "error: " + str(caught.exception))
        self.assertIsInstance(caught.exception, ValueError)
        with self.assertRaisesRegex(trajbench.InputError, r"x has shape \(5,\); expected \(6,\)"):
            self.delta2d([0, 0, 0, 0, 0])
        with self.assertRaisesRegex(trajbench.InputError, r"shape \(4, 3\); expected \(n, 6\)"):
            self.delta2d.evaluate_batch(np.zeros((4, 3)))
        with self.assertRaisesRegex(trajbench.InputError, r"threads = 0: must be >= 1"):
            self.delta2d.evaluate_batch(np.zeros((4, 6)), threads=0)


SPHERE_SPEC = {"problems": [{"name": "sphere", "options": {"dimension": 4}}], "trials": 3,
               "budget": 1000, "seed": 5}


class AskTell(Scratch):
    def test_random_search_example_spends_the_exact_budget_and_repeats(self):
        outcome = trajbench.run(SPHERE_SPEC, output=self.scratch / "a",
                                algorithms={"py-random": random_search.RandomSearch})
        self.assertEqual(outcome, {"total": 3, "already_done": 0, "finished": 3, "failed": 0,
                                   "stopped": False})
        records = trajbench.load(self.scratch / "a")
        self.assertEqual(len(records), 3)
        for record in records:
            self.assertEqual(record["evaluations"], 1000)
            self.assertEqual(record["termination"], "budget_exhausted")
            self.assertEqual(record["algorithm_name"], "py-random")
            self.assertLess(record["best_value"], 5.0)
        self.assertEqual(len({r["best_value"] for r in records}), 3)  # three seeds
        trajbench.run(SPHERE_SPEC, output=self.scratch / "b",
                      algorithms={"py-random": random_search.RandomSearch})
        compared = cli("compare", str(self.scratch / "a"), str(self.scratch / "b"), "--mode", "exact")
        self.assertEqual(compared.returncode, 0, compared.stdout + compared.stderr)
        markdown = trajbench.report(self.scratch / "a")
        self.assertIn("py-random", markdown)
        self.assertTrue((self.scratch / "a" / "report.json").exists())
        self.assertEqual(trajbench.manifest(self.scratch / "a")["spec"]["budget"], 1000)

    def test_runs_beside_cpp_algorithms_on_two_threads(self):
        spec = dict(SPHERE_SPEC, threads=2, algorithms=["random", "py-random"])
        trajbench.run(spec, output=self.scratch / "a", algorithms={"py-random": random_search.RandomSearch})
        spec["threads"] = 1
        trajbench.run(spec, output=self.scratch / "b", algorithms={"py-random": random_search.RandomSearch})
        a, b = trials_by_key(self.scratch / "a"), trials_by_key(self.scratch / "b")
        self.assertEqual(len(a), 6)
        for key in a:
            self.assertEqual(a[key]["best_point"], b[key]["best_point"])

    def test_an_algorithm_that_never_stops_is_ended_by_the_budget(self):
        class Forever:
            def __init__(self, problem, budget, rng_seed):
                self.rng = np.random.default_rng(rng_seed)
                self.problem = problem

            def ask(self):
                return self.rng.uniform(self.problem.lower, self.problem.upper, (7, 4))

            def tell(self, points, values):
                pass

        trajbench.run(SPHERE_SPEC, output=self.scratch / "a", algorithms={"forever": Forever})
        for record in trajbench.load(self.scratch / "a"):
            self.assertEqual(record["evaluations"], 1000)  # the last batch of 7 cut at 1000
            self.assertEqual(record["termination"], "budget_exhausted")

    def test_ask_returning_none_ends_the_trial(self):
        class Once:
            def __init__(self, problem, budget, rng_seed):
                self.asked = False

            def ask(self):
                if self.asked:
                    return None
                self.asked = True
                return np.zeros((5, 4))

            def tell(self, points, values):
                assert values.shape == (5,) and values[0] == 0.0

        trajbench.run(SPHERE_SPEC, output=self.scratch / "a", algorithms={"once": Once})
        for record in trajbench.load(self.scratch / "a"):
            self.assertEqual(record["evaluations"], 5)
            self.assertEqual(record["termination"], "iteration_limit")
            self.assertEqual(record["best_value"], 0.0)


class Minimise(Scratch):
    def test_budget_exhausted_is_raised_past_the_budget_and_caught(self):
        seen = []

        def stubborn(problem, budget, rng_seed):
            seen.append(budget)
            for _ in range(budget):
                problem(np.ones(4))
            for _ in range(3):  # every call past the budget raises, even if swallowed
                try:
                    problem(np.ones(4))
                except trajbench.BudgetExhausted:
                    seen.append("raised")

        trajbench.run(SPHERE_SPEC, output=self.scratch / "a", algorithms={"stubborn": stubborn})
        self.assertEqual(seen, [1000, "raised", "raised", "raised"] * 3)
        for record in trajbench.load(self.scratch / "a"):
            self.assertEqual(record["evaluations"], 1000)
            self.assertEqual(record["termination"], "budget_exhausted")
            self.assertEqual(record["best_value"], 4.0)

    def test_a_function_that_returns_early_ends_as_iteration_limit(self):
        def three(problem, budget, rng_seed):
            values = problem.evaluate_batch(np.full((3, 4), 0.5))
            assert problem.evaluations == 3 and problem.remaining == budget - 3
            assert problem.best_value == values.min() == 1.0

        trajbench.run(SPHERE_SPEC, output=self.scratch / "a", algorithms={"three": three})
        for record in trajbench.load(self.scratch / "a"):
            self.assertEqual((record["evaluations"], record["termination"]), (3, "iteration_limit"))

    @unittest.skipUnless(HAVE_SCIPY, "scipy is not installed for this interpreter")
    def test_scipy_examples_on_delta2d_under_an_exact_budget_repeat_bit_for_bit(self):
        spec = {"problems": ["delta2d"], "trials": 2, "budget": 3000, "seed": 3,
                "algorithms": ["random"]}
        algorithms = {"scipy-de": scipy_de.scipy_de, "scipy-da": scipy_de.scipy_dual_annealing}
        trajbench.run(spec, output=self.scratch / "a", algorithms=algorithms)
        records = trajbench.load(self.scratch / "a")
        self.assertEqual(len(records), 6)
        for record in records:
            self.assertEqual(record["evaluations"], 3000, record)
            self.assertEqual(record["termination"], "budget_exhausted", record)
            self.assertLess(record["best_value"], 1000.0)
        trajbench.run(spec, output=self.scratch / "b", algorithms=algorithms)
        compared = cli("compare", str(self.scratch / "a"), str(self.scratch / "b"), "--mode", "exact")
        self.assertEqual(compared.returncode, 0, compared.stdout + compared.stderr)


class BadAlgorithms(Scratch):
    def run_failing(self, algorithm):
        spec = dict(SPHERE_SPEC, algorithms=["random", "bad"])
        outcome = trajbench.run(spec, output=self.scratch / "a", algorithms={"bad": algorithm})
        self.assertEqual((outcome["finished"], outcome["failed"]), (6, 3))
        records = trajbench.load(self.scratch / "a")
        for record in records:
            if record["algorithm"] == "random":
                self.assertEqual(record["termination"], "budget_exhausted")
        return [r["message"] for r in records if r["algorithm"] == "bad"]

    def test_an_exception_fails_the_trial_with_its_message_and_the_run_goes_on(self):
        def boom(problem, budget, rng_seed):
            problem(np.zeros(4))
            raise ValueError("boom")

        self.assertEqual(self.run_failing(boom), ["python: ValueError: boom"] * 3)

    def test_ask_with_the_wrong_shape_or_nan_fails_the_trial(self):
        def asking(result):
            class Asking:
                def __init__(self, problem, budget, rng_seed):
                    pass

                def ask(self):
                    return result

                def tell(self, points, values):
                    pass

            return Asking

        self.assertEqual(self.run_failing(asking(np.zeros((3, 5)))),
                         ["python: ask() #1 returned an array of shape (3, 5); expected (n, 4) with n >= 1"] * 3)
        self._scratch.cleanup()
        self.setUp()
        self.assertEqual(self.run_failing(asking(np.full((2, 4), np.nan))),
                         ["python: ask() #1 returned NaN or infinite coordinates"] * 3)

    def test_bad_specs_raise_before_any_folder_is_written(self):
        out = self.scratch / "never"

        def noop(problem, budget, rng_seed):
            pass

        cases = [
            ({"problems": ["nosuch"]}, "unknown problem 'nosuch'"),
            ({"problems": ["sphere"], "algorithms": [{"name": "noop", "options": {"x": 1}}]},
             "noop: a Python algorithm takes no options"),
            ({"problems": ["sphere"], "algorithms": [{"name": "random", "options": {"batch": 0}}]},
             "random.batch = 0: must be in [1, 1000000]"),
            ({"problems": ["sphere"], "trails": 3}, "trails: unknown field"),
        ]
        for spec, message in cases:
            with self.assertRaises(trajbench.InputError) as caught:
                trajbench.run(spec, output=out, algorithms={"noop": noop})
            self.assertIn(message, str(caught.exception))
            self.assertFalse(out.exists())
        with self.assertRaisesRegex(trajbench.InputError, "the name of a built-in algorithm"):
            trajbench.run({"problems": ["sphere"]}, output=out, algorithms={"ga": noop})
        with self.assertRaisesRegex(trajbench.InputError, "not callable"):
            trajbench.run({"problems": ["sphere"]}, output=out, algorithms={"x": 3})
        self.assertFalse(out.exists())


class Folders(Scratch):
    def test_resume_runs_only_the_missing_trials_after_a_cut_line(self):
        algorithms = {"py-random": random_search.RandomSearch}
        trajbench.run(SPHERE_SPEC, output=self.scratch / "a", algorithms=algorithms)
        trials = self.scratch / "a" / "trials.jsonl"
        lines = trials.read_text().splitlines(keepends=True)
        trials.write_text("".join(lines[:1]) + lines[1][:40])  # killed while writing line 2
        outcome = trajbench.run(SPHERE_SPEC, output=self.scratch / "a", algorithms=algorithms,
                                resume=True)
        self.assertEqual((outcome["already_done"], outcome["finished"]), (1, 2))
        trajbench.run(SPHERE_SPEC, output=self.scratch / "b", algorithms=algorithms)
        compared = cli("compare", str(self.scratch / "b"), str(self.scratch / "a"), "--mode", "exact")
        self.assertEqual(compared.returncode, 0, compared.stdout + compared.stderr)
        with self.assertRaisesRegex(trajbench.InputError, "already holds results"):
            trajbench.run(SPHERE_SPEC, output=self.scratch / "a", algorithms=algorithms)

    def test_load_as_frame_needs_pandas(self):
        trajbench.run(SPHERE_SPEC, output=self.scratch / "a", algorithms={"py": random_search.RandomSearch})
        try:
            import pandas  # noqa: F401
        except ImportError:
            with self.assertRaisesRegex(ImportError, "needs pandas"):
                trajbench.load(self.scratch / "a", frame=True)
            return
        frame = trajbench.load(self.scratch / "a", frame=True)
        self.assertEqual(list(frame["evaluations"]), [1000] * 3)

    def test_load_refuses_a_broken_folder_with_the_command_lines_message(self):
        trajbench.run(SPHERE_SPEC, output=self.scratch / "a", algorithms={"py": random_search.RandomSearch})
        trials = self.scratch / "a" / "trials.jsonl"
        lines = trials.read_text().splitlines(keepends=True)
        record = json.loads(lines[0])
        record["trace"] = [[1, 5.0], [2, 6.0]]
        trials.write_text(json.dumps(record) + "\n" + "".join(lines[1:]))
        with self.assertRaises(trajbench.InputError) as caught:
            trajbench.load(self.scratch / "a")
        self.assertIn(f"trials.jsonl line 1 (trial {record['trial']} of ", str(caught.exception))
        self.assertIn("field trace[1]: best value 6 not below the previous point's 5", str(caught.exception))
        reported = cli("report", str(self.scratch / "a"))
        self.assertEqual(reported.returncode, 2)
        self.assertIn(str(caught.exception), reported.stderr)

    def test_a_missing_folder_is_an_input_error(self):
        with self.assertRaises(trajbench.InputError):
            trajbench.load(self.scratch / "nothing")


class External(Scratch):
    def test_external_client_through_run_repeats_and_failures_are_recorded(self):
        command = f"{sys.executable} {CLIENT} 25"
        spec = dict(SPHERE_SPEC, algorithms=[
            {"name": "external", "label": "ext", "options": {"command": command}},
            {"name": "external", "label": "crash", "options": {"command": command + " crash"}}])
        outcome = trajbench.run(spec, output=self.scratch / "a")
        self.assertEqual(outcome["failed"], 3)
        trajbench.run(spec, output=self.scratch / "b")
        compared = cli("compare", str(self.scratch / "a"), str(self.scratch / "b"), "--mode", "exact")
        self.assertEqual(compared.returncode, 0, compared.stdout + compared.stderr)
        for record in trajbench.load(self.scratch / "a"):
            if record["algorithm"] == "ext":
                self.assertEqual((record["evaluations"], record["termination"]), (1000, "budget_exhausted"))
            else:
                self.assertIn("exited with status 3", record["message"])


ARCHIVE_QUICK = ROOT / "experiments" / "archive" / "trajbench-v1@quick"


class Suite(Scratch):
    @unittest.skipUnless((ARCHIVE_QUICK / "archive.json").exists(), "no quick archive")
    def test_a_python_algorithm_on_the_suite_is_reported_among_the_archived_ones(self):
        out = self.scratch / "mine"
        outcome = trajbench.run(suite="trajbench-v1", scale="quick", output=out,
                                algorithms={"py-random": random_search.RandomSearch})
        self.assertEqual(outcome["total"], 240)
        self.assertEqual(outcome["failed"], 0)
        manifest = trajbench.manifest(out)
        self.assertEqual(manifest["spec"]["name"], "trajbench-v1@quick")
        self.assertEqual([a["label"] for a in manifest["spec"]["algorithms"]], ["py-random"])
        self.assertEqual(manifest["spec"]["algorithms"][0]["restart"], {"population_factor": 1.0})
        records = trajbench.load(out)
        self.assertTrue(all(r["evaluations"] == 20000 for r in records))
        before = {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()}
        reported = cli("report", str(out), "--archive", "trajbench-v1@quick", "--no-anytime")
        self.assertEqual(reported.returncode, 0, reported.stderr)
        suite_md = (out / "vs-trajbench-v1@quick" / "suite.md").read_text()
        self.assertIn("| py-random (yours) |", suite_md)
        for label in ["GA", "PSO", "GWO", "CRS2", "ISRES", "ESCH", "CMA-ES", "DE", "SaDE"]:
            self.assertIn(f"| {label} |", suite_md)
        after = {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()}
        self.assertEqual(before, after)  # the folder itself is only read
        # The suite's own algorithms can run beside, by label; a label twice is refused.
        with self.assertRaises(trajbench.InputError):
            trajbench.run(suite="trajbench-v1", output=self.scratch / "twice",
                          algorithms={"py-random": random_search.RandomSearch},
                          include=["CRS2", "CRS2"])
        self.assertFalse((self.scratch / "twice").exists())


class Install(Scratch):
    @unittest.skipUnless(os.environ.get("TRAJBENCH_BUILD_DIR"), "TRAJBENCH_BUILD_DIR not set")
    def test_cmake_install_puts_an_importable_package_in_site_packages(self):
        cmake = os.environ.get("TRAJBENCH_CMAKE", "cmake")
        env = dict(os.environ, DESTDIR=str(self.scratch))
        subprocess.run([cmake, "--install", os.environ["TRAJBENCH_BUILD_DIR"], "--component", "python"],
                       check=True, env=env, capture_output=True)
        found = list(self.scratch.rglob("trajbench/__init__.py"))
        self.assertEqual(len(found), 1)
        site = found[0].parent.parent
        self.assertIn("-packages", site.name)
        shown = subprocess.run(
            [sys.executable, "-c", "import trajbench; print(trajbench.__file__, trajbench.problem('sphere')([0]*6))"],
            env=dict(os.environ, PYTHONPATH=str(site)), capture_output=True, text=True, check=True)
        self.assertTrue(shown.stdout.startswith(str(site)), shown.stdout)
        self.assertTrue(shown.stdout.strip().endswith(" 0.0"))


if __name__ == "__main__":
    unittest.main()
