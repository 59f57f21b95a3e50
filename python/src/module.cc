// The extension module trajbench._trajbench: problems, registries, the harness and the result
// folders for Python (python/trajbench/__init__.py is the documented front; see
// docs/python.md). Python algorithms run inside the C++ harness as PythonAlgorithm below.
#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <time.h>

#include <Eigen/Core>
#include <atomic>
#include <chrono>
#include <cmath>
#include <future>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "trajbench/core/error.h"
#include "trajbench/harness/catalogue.h"
#include "trajbench/harness/runner.h"
#include "trajbench/harness/spec.h"
#include "trajbench/harness/suite.h"
#include "trajbench/problems/export.h"
#include "trajbench/problems/trajectory_problem.h"
#include "trajbench/results/report.h"
#include "trajbench/results/trial_record.h"

namespace py = pybind11;

namespace trajbench::python {
namespace {

using PointArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

PyObject* budget_exhausted_type = nullptr;  // trajbench.BudgetExhausted
PyObject* input_error_type = nullptr;       // trajbench.InputError (a ValueError)

py::object JsonToPython(const nlohmann::json& json) {
  return py::module_::import("json").attr("loads")(json.dump());
}
nlohmann::json PythonToJson(const py::handle& object) {
  return nlohmann::json::parse(
      py::module_::import("json").attr("dumps")(object).cast<std::string>());
}

py::array_t<double> ToArray(const std::vector<double>& values) {
  return py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
}

// One point as a span over the array's own memory (no copy for a contiguous float64 array).
std::span<const double> AsPoint(const PointArray& x, int dimension, const std::string& owner) {
  if (x.ndim() != 1 || x.shape(0) != dimension) {
    std::string shape = "(";
    for (py::ssize_t i = 0; i < x.ndim(); ++i)
      shape += (i ? ", " : "") + std::to_string(x.shape(i));
    shape += x.ndim() == 1 ? ",)" : ")";
    throw InputError(fmt::format("{}: x has shape {}; expected ({},)", owner, shape, dimension));
  }
  return {x.data(), static_cast<std::size_t>(dimension)};
}

// A batch (n, d) C-ordered float64 array is, as it lies in memory, the d x n column-major
// matrix that Problem::EvaluateBatch takes: mapped, not copied.
Eigen::Map<const Eigen::MatrixXd> AsBatch(const PointArray& points, int dimension,
                                          const std::string& owner) {
  if (points.ndim() != 2 || points.shape(1) != dimension || points.shape(0) < 1) {
    std::string shape = "(";
    for (py::ssize_t i = 0; i < points.ndim(); ++i)
      shape += (i ? ", " : "") + std::to_string(points.shape(i));
    shape += points.ndim() == 1 ? ",)" : ")";
    throw InputError(fmt::format("{}: points of shape {}; expected (n, {}) with n >= 1", owner,
                                 shape, dimension));
  }
  return {points.data(), dimension, static_cast<Eigen::Index>(points.shape(0))};
}

// trajbench.problem(name, **options): one problem, evaluated directly (no budget).
class PyProblem {
 public:
  PyProblem(const std::string& name, const py::dict& options) {
    nlohmann::json values = PythonToJson(options);
    problem_ = Registries::Builtin().problems.Create(name, values, &resolved_);
  }

  const Problem& get() const { return *problem_; }
  const nlohmann::json& resolved() const { return resolved_; }

  double Call(const PointArray& x) const {
    return problem_->Evaluate(AsPoint(x, problem_->dimension(), problem_->name()));
  }

  py::array_t<double> EvaluateBatch(const PointArray& points, int threads) const {
    if (threads < 1) throw InputError(fmt::format("threads = {}: must be >= 1", threads));
    const auto batch = AsBatch(points, problem_->dimension(), problem_->name());
    py::array_t<double> values(batch.cols());
    Eigen::Map<Eigen::VectorXd> out(values.mutable_data(), batch.cols());
    {
      py::gil_scoped_release release;
      problem_->EvaluateBatch(batch, out, threads);
    }
    return values;
  }

  py::object Detailed(const PointArray& x) const {
    const auto point = AsPoint(x, problem_->dimension(), problem_->name());
    if (const auto* trajectory = dynamic_cast<const TrajectoryProblem*>(problem_.get())) {
      return JsonToPython(TrajectoryToJson(*trajectory, point));
    }
    // What `trajbench eval --json` gives for a problem that is not a trajectory task.
    return JsonToPython({{"problem", problem_->name()},
                         {"value", problem_->Evaluate(point)},
                         {"feasible", problem_->IsFeasible(point)}});
  }

 private:
  std::unique_ptr<Problem> problem_;
  nlohmann::json resolved_;
};

// The problem as a Python algorithm sees it during one trial: every evaluation goes through
// the trial's Evaluator (budget, best, trace). Valid only while its trial runs.
class TrialProblem {
 public:
  explicit TrialProblem(SearchContext& context) : context_(&context) {}

  void Close() { context_ = nullptr; }
  bool budget_hit() const { return budget_hit_; }

  SearchContext& context() const {
    if (!context_)
      throw std::runtime_error("this trial is over: its problem can no longer be evaluated");
    return *context_;
  }
  const std::string& name() const { return context().evaluator.problem().name(); }
  int dimension() const { return context().bounds.dimension(); }

  double Call(const PointArray& x) {
    const auto point = AsPoint(x, dimension(), name());
    try {
      return context().evaluator.Evaluate(point);
    } catch (const BudgetExhausted&) {
      budget_hit_ = true;
      throw;
    }
  }

  py::array_t<double> EvaluateBatch(const PointArray& points) {
    const auto batch = AsBatch(points, dimension(), name());
    py::array_t<double> values(batch.cols());
    Eigen::Map<Eigen::VectorXd> out(values.mutable_data(), batch.cols());
    try {
      py::gil_scoped_release release;
      context().evaluator.EvaluateBatch(batch, out);
    } catch (const BudgetExhausted&) {
      budget_hit_ = true;
      throw;
    }
    return values;
  }

 private:
  SearchContext* context_;
  bool budget_hit_ = false;
};

// Python trials run one at a time (they hold the GIL anyway); C++ trials of the same run go
// on in parallel beside them.
std::mutex python_trials;

// "ValueError: the message" of the Python exception in flight.
std::string Describe(const py::error_already_set& error) {
  std::string type = "Exception";
  try {
    type = py::str(error.type().attr("__name__")).cast<std::string>();
  } catch (...) {
  }
  std::string message;
  try {
    message = py::str(error.value()).cast<std::string>();
  } catch (...) {
  }
  return message.empty() ? type : type + ": " + message;
}

// A Python algorithm in the harness. `factory` is called as factory(problem, budget,
// rng_seed): a function that minimises by calling the problem (and returns anything), or a
// class (any callable) whose result has ask() and tell(X, values), which this loop drives.
class PythonAlgorithm final : public Algorithm {
 public:
  PythonAlgorithm(std::string label, PyObject* factory)
      : label_(std::move(label)), factory_(factory) {}
  std::string_view name() const override { return label_; }

 protected:
  Termination Search(SearchContext& context) override {
    // The seed: 32 bits, which numpy's RandomState and scipy's `seed=` accept.
    const std::uint64_t seed = context.rng.NextU64() >> 32;
    std::lock_guard serial(python_trials);
    py::gil_scoped_acquire gil;
    auto problem = std::make_shared<TrialProblem>(context);
    struct CloseAtExit {
      TrialProblem& problem;
      ~CloseAtExit() { problem.Close(); }
    } close{*problem};
    try {
      py::object factory = py::reinterpret_borrow<py::object>(factory_);
      py::object made = factory(py::cast(problem), context.evaluator.remaining(), seed);
      if (!py::hasattr(made, "ask") || !py::hasattr(made, "tell")) {
        if (problem->budget_hit()) throw BudgetExhausted{};
        return Termination::kIterationLimit;  // the function returned by itself
      }
      return AskTell(made, *problem, context);
    } catch (py::error_already_set& error) {
      if (error.matches(budget_exhausted_type)) throw BudgetExhausted{};
      if (error.matches(PyExc_KeyboardInterrupt)) throw StopRequested{};
      throw std::runtime_error(fmt::format("python: {}", Describe(error)));
    }
  }

 private:
  Termination AskTell(py::object& algorithm, TrialProblem& problem, SearchContext& context) {
    const int dimension = context.bounds.dimension();
    py::module_ numpy = py::module_::import("numpy");
    for (std::int64_t round = 1;; ++round) {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      py::object asked = algorithm.attr("ask")();
      if (asked.is_none()) return Termination::kIterationLimit;  // the algorithm is done
      PointArray points = numpy.attr("array")(asked, py::arg("dtype") = "float64");
      if (points.ndim() == 1) points = points.attr("reshape")(1, -1);
      if (points.ndim() != 2 || points.shape(1) != dimension || points.shape(0) < 1) {
        throw std::runtime_error(fmt::format(
            "python: ask() #{} returned an array of shape {}; expected (n, {}) with n >= 1", round,
            py::str(points.attr("shape")).cast<std::string>(), dimension));
      }
      if (!numpy.attr("isfinite")(points).attr("all")().cast<bool>()) {
        throw std::runtime_error(
            fmt::format("python: ask() #{} returned NaN or infinite coordinates", round));
      }
      py::array_t<double> values = problem.EvaluateBatch(points);
      algorithm.attr("tell")(points, values);
    }
  }

  std::string label_;
  PyObject* factory_;  // borrowed: run() keeps it alive
};

// Runs RunExperimentToFolder with the GIL released, checking for Ctrl-C meanwhile; a
// KeyboardInterrupt stops the run at the next evaluation (finished trials are kept).
py::dict RunToFolder(const std::string& spec_text, const std::string& source,
                     const std::string& output, const py::dict& algorithms, bool resume,
                     bool quiet) {
  Registries registries = Registries::Builtin();
  for (const auto& [key, value] : algorithms) {
    const std::string label = py::str(key).cast<std::string>();
    if (!PyCallable_Check(value.ptr())) {
      throw InputError(
          fmt::format("algorithms[\"{}\"]: not callable; give a function "
                      "minimise(problem, budget, rng_seed) or an ask/tell class",
                      label));
    }
    if (registries.algorithms.Find(label)) {
      throw InputError(
          fmt::format("algorithms[\"{}\"]: the name of a built-in algorithm; choose "
                      "another label",
                      label));
    }
    RegistryEntry<Algorithm> entry;
    entry.name = label;
    entry.description = "a Python algorithm";
    entry.describe_options = [] { return std::vector<OptionInfo>{}; };
    PyObject* factory = value.ptr();
    const auto check = [label](const nlohmann::json& values) {
      if (!values.is_object() || !values.empty()) {
        throw InputError(
            fmt::format("{}: a Python algorithm takes no options; got {}", label, values.dump()));
      }
      return nlohmann::json::object();
    };
    entry.resolve_options = check;
    entry.create = [label, factory, check](const nlohmann::json& values, nlohmann::json* resolved) {
      const auto result = check(values);
      if (resolved) *resolved = result;
      return std::unique_ptr<Algorithm>(std::make_unique<PythonAlgorithm>(label, factory));
    };
    registries.algorithms.Add(std::move(entry));
  }
  ExperimentSpec spec = SpecFromJson(nlohmann::json::parse(spec_text), source);
  RunControl control;
  control.resume = resume;
  control.quiet = quiet;
  std::atomic<bool> stop{false};
  control.stop = &stop;
  RunOutcome outcome;
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    auto done = std::async(std::launch::async, [&] {
      return RunExperimentToFolder(spec, registries, output, control);
    });
    while (done.wait_for(std::chrono::milliseconds(50)) != std::future_status::ready) {
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) {
        PyErr_Clear();
        interrupted = true;
        stop = true;
      }
    }
    outcome = done.get();  // rethrows an InputError of the spec or the folder
  }
  if (interrupted) {
    PyErr_SetString(PyExc_KeyboardInterrupt, "trajbench.run stopped; finished trials are kept");
    throw py::error_already_set();
  }
  py::dict result;
  result["total"] = outcome.total;
  result["already_done"] = outcome.already_done;
  result["finished"] = outcome.finished;
  result["failed"] = outcome.failed;
  result["stopped"] = outcome.stopped;
  return result;
}

// The catalogue (trajbench/harness/catalogue.h) keyed by name, and each entry's options by name.
template <typename Product>
py::dict DescribeRegistry(const Registry<Product>& registry) {
  py::dict out;
  for (const nlohmann::json& entry : CatalogueJson(registry)) {
    nlohmann::json options = nlohmann::json::object();
    for (const nlohmann::json& option : entry["options"]) {
      options[option["name"].get<std::string>()] = {
          {"type", option["type"]},
          {"default", option["default"]},
          {"description", option["description"]},
          {"rule", option["rule"]},
      };
    }
    out[py::str(entry["name"].get<std::string>())] =
        JsonToPython({{"description", entry["description"]}, {"options", options}});
  }
  return out;
}

}  // namespace
}  // namespace trajbench::python

PYBIND11_MODULE(_trajbench, m) {
  using namespace trajbench;
  using namespace trajbench::python;
  m.doc() = "trajbench's C++ core: problems, registries, harness, result folders";

  input_error_type = PyErr_NewExceptionWithDoc(
      "trajbench.InputError",
      "Bad input (a name, an option, a spec, a point): the message is the command line's.",
      PyExc_ValueError, nullptr);
  budget_exhausted_type = PyErr_NewExceptionWithDoc(
      "trajbench.BudgetExhausted",
      "Raised by a trial's problem when an evaluation is asked for past the budget. The "
      "harness catches it and ends the trial as budget_exhausted; an algorithm may let it "
      "propagate.",
      PyExc_Exception, nullptr);
  m.attr("InputError") = py::handle(input_error_type);
  m.attr("BudgetExhausted") = py::handle(budget_exhausted_type);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(input_error_type, e.what());
    } catch (const BudgetExhausted&) {
      PyErr_SetString(budget_exhausted_type, "the trial's evaluation budget is spent");
    } catch (const StopRequested&) {
      PyErr_SetString(PyExc_KeyboardInterrupt, "the run was stopped");
    }
  });

  py::class_<PyProblem>(m, "Problem", "A registered problem, evaluated directly (no budget).")
      .def(py::init<const std::string&, const py::dict&>(), py::arg("name"),
           py::arg("options") = py::dict())
      .def_property_readonly("name", [](const PyProblem& p) { return p.get().name(); })
      .def_property_readonly("dimension", [](const PyProblem& p) { return p.get().dimension(); })
      .def_property_readonly("lower",
                             [](const PyProblem& p) { return ToArray(p.get().bounds().lower); })
      .def_property_readonly("upper",
                             [](const PyProblem& p) { return ToArray(p.get().bounds().upper); })
      .def_property_readonly("bounds",
                             [](const PyProblem& p) {
                               return py::make_tuple(ToArray(p.get().bounds().lower),
                                                     ToArray(p.get().bounds().upper));
                             })
      .def_property_readonly("best_known_value",
                             [](const PyProblem& p) { return p.get().best_known_value(); })
      .def_property_readonly("known_optimum",
                             [](const PyProblem& p) -> py::object {
                               if (!p.get().known_optimum()) return py::none();
                               return ToArray(*p.get().known_optimum());
                             })
      .def_property_readonly("options",
                             [](const PyProblem& p) { return JsonToPython(p.resolved()); })
      .def_property_readonly("parameters",
                             [](const PyProblem& p) {
                               py::list out;
                               for (const auto& parameter : p.get().Describe()) {
                                 py::dict item;
                                 item["name"] = parameter.name;
                                 item["value"] = parameter.value;
                                 item["unit"] = parameter.unit;
                                 item["description"] = parameter.description;
                                 out.append(item);
                               }
                               return out;
                             })
      .def("__call__", &PyProblem::Call, py::arg("x"), "The cost of one point (d,).")
      .def("evaluate_batch", &PyProblem::EvaluateBatch, py::arg("points"), py::arg("threads") = 1,
           "Costs of the rows of an (n, d) array; a C-ordered float64 array is not copied. The GIL "
           "is released while C++ evaluates, on up to `threads` OpenMP threads.")
      .def(
          "is_feasible",
          [](const PyProblem& p, const PointArray& x) {
            return p.get().IsFeasible(AsPoint(x, p.get().dimension(), p.get().name()));
          },
          py::arg("x"))
      .def("evaluate_detailed", &PyProblem::Detailed, py::arg("x"),
           "What `trajbench eval --json` prints: F', F, the segments (trajectory tasks).")
      .def("__repr__", [](const PyProblem& p) {
        return fmt::format("<trajbench.Problem {} dimension={}>", p.get().name(),
                           p.get().dimension());
      });

  py::class_<TrialProblem, std::shared_ptr<TrialProblem>>(
      m, "TrialProblem",
      "The problem of one trial, as a Python algorithm gets it: every evaluation counts against "
      "the budget; past it, BudgetExhausted.")
      .def_property_readonly("name", &TrialProblem::name)
      .def_property_readonly("dimension", &TrialProblem::dimension)
      .def_property_readonly(
          "lower", [](const TrialProblem& p) { return ToArray(p.context().bounds.lower); })
      .def_property_readonly(
          "upper", [](const TrialProblem& p) { return ToArray(p.context().bounds.upper); })
      .def_property_readonly("bounds",
                             [](const TrialProblem& p) {
                               return py::make_tuple(ToArray(p.context().bounds.lower),
                                                     ToArray(p.context().bounds.upper));
                             })
      .def_property_readonly("budget",
                             [](const TrialProblem& p) { return p.context().evaluator.budget(); })
      .def_property_readonly("evaluations",
                             [](const TrialProblem& p) { return p.context().evaluator.used(); })
      .def_property_readonly(
          "remaining", [](const TrialProblem& p) { return p.context().evaluator.remaining(); })
      .def_property_readonly("best_value",
                             [](const TrialProblem& p) -> py::object {
                               if (!p.context().evaluator.has_best()) return py::none();
                               return py::float_(p.context().evaluator.best_value());
                             })
      .def("__call__", &TrialProblem::Call, py::arg("x"))
      .def("evaluate_batch", &TrialProblem::EvaluateBatch, py::arg("points"))
      .def(
          "is_feasible",
          [](const TrialProblem& p, const PointArray& x) {
            return p.context().evaluator.problem().IsFeasible(AsPoint(x, p.dimension(), p.name()));
          },
          py::arg("x"));

  m.def("problem_names", [] { return Registries::Builtin().problems.Names(); });
  m.def("algorithm_names", [] { return Registries::Builtin().algorithms.Names(); });
  m.def(
      "problems", [] { return DescribeRegistry(Registries::Builtin().problems); },
      "Every registered problem: description and options with defaults and rules.");
  m.def(
      "algorithms", [] { return DescribeRegistry(Registries::Builtin().algorithms); },
      "Every registered algorithm: description and options with defaults and rules.");
  m.def("_run", &RunToFolder, py::arg("spec"), py::arg("source"), py::arg("output"),
        py::arg("algorithms"), py::arg("resume"), py::arg("quiet"));
  // A suite's scale as a spec (JSON text) with the suite's algorithms of `labels` only, and the
  // restart policy of the algorithms added to it (JSON text, "null" for none).
  m.def("_suite_spec", [](const std::string& suite, const std::string& scale,
                          const std::vector<std::string>& labels) {
    const Suite loaded = LoadSuite(suite);
    ExperimentSpec spec = loaded.Spec(scale);
    const nlohmann::json& restart = loaded.added_restart.at(scale);
    if (labels.empty()) {
      spec.algorithms.clear();
    } else {
      SelectAlgorithms(spec, labels, Registries::Builtin(), restart);
    }
    return py::make_tuple(ToJson(spec).dump(), restart.dump());
  });
  m.def("_load", [](const std::string& dir) {
    const ResultFolder folder = LoadResultFolder(dir);
    nlohmann::json records = nlohmann::json::array();
    for (const auto& record : folder.trials) records.push_back(ToJson(record));
    return JsonToPython({{"manifest", folder.manifest}, {"trials", records}});
  });
  m.def("_report",
        [](const std::string& dir, const std::string& out, double tolerance, double alpha) {
          const ResultFolder folder = LoadResultFolder(dir);
          ReportOptions options;
          options.success.relative = tolerance;
          options.alpha = alpha;
          const Report report = BuildReport(folder, options);
          WriteReportFiles(report, out.empty() ? dir : out);
          return FormatMarkdown(report);
        });
  m.def("_batch_seconds",
        [](const PyProblem& p, const PointArray& points, int repeats, int threads) {
          // The C++ side of the overhead measurement: `repeats` batch evaluations timed in C++.
          const auto batch = AsBatch(points, p.get().dimension(), p.get().name());
          Eigen::VectorXd values(batch.cols());
          // CPU time of this thread, as time.thread_time() on the Python side: on a loaded
          // machine it varies far less than wall time.
          py::gil_scoped_release release;
          const auto now = [] {
            timespec t{};
            clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
            return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
          };
          const double start = now();
          for (int r = 0; r < repeats; ++r) p.get().EvaluateBatch(batch, values, threads);
          return now() - start;
        });
}
