#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "trajbench/core/error.h"
#include "trajbench/core/options.h"
#include "trajbench/problems/committed_reference.h"
#include "trajbench/problems/trajectory_problem.h"
#include "trajbench/results/result_folder.h"
#include "trajbench/reference/reference_file.h"
#include "trajbench/reference/solve.h"

namespace trajbench::cli {
namespace {

struct ReferenceArguments {
  ProblemArgument problem;
  double time_limit = 600.0;
  int threads = 2;
  std::string output;
  bool quiet = false;
  std::vector<std::string> improve_from;  // result folders whose best points start the UB
};

// The polish of each start takes time, so only the best few distinct points are taken.
constexpr std::size_t kMostStarts = 8;

// The best points of the trials of this instance (problem `name` at the resolved options) in
// `folders`, the best kMostStarts by the task's own value, the infeasible dropped. A folder
// that has none is named on stderr; none in any folder is an InputError.
std::vector<ReferenceStart> StartsFrom(const std::vector<std::string>& folders,
                                       const std::string& name, const nlohmann::json& resolved,
                                       const TrajectoryProblem& problem) {
  struct Found {
    double value;
    ReferenceStart start;
  };
  std::vector<Found> found;
  std::size_t trials = 0, infeasible = 0;
  for (const std::string& dir : folders) {
    const ResultFolder folder = LoadResultFolder(dir);
    std::vector<std::string> labels;
    for (const auto& p : folder.manifest.at("spec").at("problems")) {
      if (p.at("name") == name && SameInstance(p.at("options"), resolved))
        labels.push_back(p.at("label").get<std::string>());
    }
    std::size_t here = 0;
    for (const TrialRecord& record : folder.trials) {
      if (std::find(labels.begin(), labels.end(), record.problem) == labels.end()) continue;
      if (record.result.termination == Termination::kFailed || record.result.best_point.empty())
        continue;
      ++trials, ++here;
      const std::vector<double>& x = record.result.best_point;
      if (!problem.IsFeasible(x)) {
        ++infeasible;
        continue;
      }
      found.push_back({problem.Evaluate(x),
                       {x, fmt::format("the best point of trial {} of {} on {} in {}",
                                       record.trial, record.algorithm, record.problem, dir)}});
    }
    if (here == 0)
      fmt::print(stderr, "--improve-from {}: no trial of this instance of {}\n", dir, name);
  }
  if (trials == 0) {
    throw InputError(fmt::format(
        "--improve-from: none of the {} folders holds a trial of {} at these options",
        folders.size(), name));
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const Found& a, const Found& b) { return a.value < b.value; });
  std::vector<ReferenceStart> starts;
  std::vector<double> taken;
  for (Found& f : found) {
    if (starts.size() == kMostStarts) break;
    if (std::find(taken.begin(), taken.end(), f.value) != taken.end()) continue;  // the same point
    taken.push_back(f.value);
    starts.push_back(std::move(f.start));
  }
  fmt::print(stderr, "--improve-from: {} trials of {}, {} infeasible; the best {} start the UB{}\n",
             trials, name, infeasible, starts.size(),
             starts.empty() ? "" : fmt::format(" (F' {:.9g} first)", found.front().value));
  return starts;
}

std::string Bound(double value) {
  if (std::isinf(value)) return value > 0 ? "+inf" : "-inf";
  return fmt::format("{:.6f}", value);
}

void SolveCommand(const ReferenceArguments& args, const Registries& registries) {
  const std::string name = ResolveProblemArgument(args.problem).name;
  nlohmann::json resolved;
  const auto problem = CreateProblem(registries, args.problem, &resolved);
  const TrajectoryProblem& trajectory = RequireTrajectory(
      *problem, fmt::format("'{}' is not a trajectory task; a reference brackets the "
                            "optimum of a trajectory task (delta2d, maze2d, ...)",
                            name));
  ReferenceOptions reference_options;
  reference_options.time_limit_seconds = args.time_limit;
  reference_options.threads = args.threads;
  if (!args.improve_from.empty())
    reference_options.starts = StartsFrom(args.improve_from, name, resolved, trajectory);
  // The committed reference's UB trajectory starts the UB too: a recomputed reference is never
  // worse than the one it replaces.
  const std::optional<CommittedReference> committed = FindCommittedReference(name, resolved);
  if (committed && !committed->x.empty()) {
    reference_options.starts.push_back(
        {committed->x, committed->upper_method.empty()
                           ? fmt::format("the UB trajectory of {}", committed->source)
                           : committed->upper_method});
  }
  if (!args.quiet) {
    reference_options.progress = [](const ReferenceBracket& b) {
      fmt::print(stderr, "\rreference: LB {} UB {} gap {:.3g} ({:.1f} s)   ", Bound(b.lower_bound),
                 Bound(b.upper_bound), b.relative_gap(), b.seconds);
    };
  }
  const ReferenceBracket bracket = SolveReference(trajectory, reference_options);
  if (!args.quiet) fmt::print(stderr, "\n");

  const bool infeasible = std::isinf(bracket.lower_bound) && bracket.lower_bound > 0;
  fmt::print("{}: LB = {}, UB = {}, gap (UB - LB) / UB = {:.3g}, {}\n", name,
             Bound(bracket.lower_bound), Bound(bracket.upper_bound), bracket.relative_gap(),
             infeasible          ? "proven infeasible (no feasible trajectory exists)"
             : bracket.certified ? "certified"
                                 : "not certified (the bounds so far: time limit or box limit)");
  fmt::print("lower bound: {}\n", bracket.lower_method);
  if (!bracket.x.empty()) {
    fmt::print("upper bound: {}\n", bracket.upper_method);
    std::vector<std::string> items;
    for (double v : bracket.x) items.push_back(fmt::format("{:.9g}", v));
    fmt::print("UB trajectory x = {} ({})\n", fmt::join(items, ","), trajectory.unit());
  } else {
    fmt::print("upper bound: no feasible trajectory found\n");
  }
  fmt::print("time: {:.2f} s\n", bracket.seconds);
  if (!args.output.empty()) {
    std::ofstream out(args.output);
    if (!out) throw InputError(fmt::format("-o {}: cannot write the file", args.output));
    out << ReferenceToJson(bracket, trajectory, name, resolved).dump(2) << "\n";
  }
}

}  // namespace

Command AddReferenceCommand(CLI::App& app, const Registries& registries) {
  const auto declare = [](CLI::App* command, ReferenceArguments& args) {
    command->add_option("--time-limit", args.time_limit, "CPU-time limit, s (the solver's threads together; on one thread its CPU seconds)")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    command->add_option("--threads", args.threads, "threads of the lower bound's DP")
        ->capture_default_str()
        ->check(CLI::Range(1, 256));
    command->add_option("-o,--output", args.output, "write the reference as JSON to this file");
    command->add_flag("--quiet", args.quiet, "no progress line on stderr");
    command->add_option("--improve-from", args.improve_from,
                        "result folders: the best points of this instance's trials there start "
                        "the UB too (re-evaluated, the infeasible dropped, each polished)");
  };
  return AddProblemCommand<ReferenceArguments>(
      app, registries, "reference",
      "bracket a trajectory task's optimum: certified LB <= F'* <= UB (a trajectory)",
      "trajectory task", declare, SolveCommand);
}

}  // namespace trajbench::cli
