#include <fmt/format.h>
#include <fmt/ranges.h>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "flags.h"
#include "trajbench/core/error.h"
#include "trajbench/core/options.h"
#include "trajbench/core/parse.h"
#include "trajbench/harness/spec.h"
#include "trajbench/problems/export.h"
#include "trajbench/problems/trajectory_problem.h"

namespace trajbench::cli {

void AddProblemArgument(CLI::App* command, ProblemArgument& argument, const std::string& what) {
  command->add_option("problem", argument.text, what + ", as name or name:key=value,...")
      ->required();
  command->add_option("--set", argument.set, "problem options, key=value,...");
}

ProblemSpec ResolveProblemArgument(const ProblemArgument& argument) {
  ProblemSpec problem = ParseProblemArgument(argument.text);
  problem.options.update(ParseOptionText(argument.set));
  return problem;
}

std::unique_ptr<Problem> CreateProblem(const Registries& registries,
                                       const ProblemArgument& argument, nlohmann::json* resolved) {
  const ProblemSpec problem = ResolveProblemArgument(argument);
  return registries.problems.Create(problem.name, problem.options, resolved);
}

const TrajectoryProblem& RequireTrajectory(const Problem& problem, const std::string& refusal) {
  const auto* trajectory = dynamic_cast<const TrajectoryProblem*>(&problem);
  if (!trajectory) throw InputError(refusal);
  return *trajectory;
}

std::vector<double> ParseNumbers(const std::string& text, const std::string& what) {
  const std::vector<std::string> items = SplitListText(text);
  if (items.empty()) throw InputError(fmt::format("{} = \"{}\": expected numbers", what, text));
  std::vector<double> values;
  for (const std::string& item : items) {
    const auto value = ParseFiniteReal(item);
    if (!value) {
      throw InputError(fmt::format("{} = \"{}\": '{}' is not a finite number", what, text, item));
    }
    values.push_back(*value);
  }
  return values;
}

namespace {

struct EvalArguments {
  ProblemArgument problem;
  std::string x;
  bool json = false;
  double omega_max = 100.0;  // units per second, for eq. (2)
};

std::string FormatVertex(const std::vector<double>& v) {
  std::vector<std::string> items;
  for (double value : v) items.push_back(fmt::format("{:.2f}", value));
  return fmt::format("({})", fmt::join(items, ", "));
}

void Evaluate(const EvalArguments& args, const Registries& registries) {
  const auto problem = CreateProblem(registries, args.problem);
  const std::vector<double> x = ParseNumbers(args.x, "--x");
  if (static_cast<int>(x.size()) != problem->dimension()) {
    throw InputError(fmt::format("--x has {} values; {} needs {}", x.size(), problem->name(),
                                 problem->dimension()));
  }
  const auto* trajectory = dynamic_cast<const TrajectoryProblem*>(problem.get());
  if (!trajectory) {
    const double value = problem->Evaluate(x);
    const bool feasible = problem->IsFeasible(x);
    if (args.json) {
      fmt::print(
          "{}\n",
          nlohmann::json{{"problem", problem->name()}, {"value", value}, {"feasible", feasible}}
              .dump(1));
    } else {
      fmt::print("{}: f = {:.10g}, {}\n", problem->name(), value,
                 feasible ? "feasible" : "infeasible");
    }
    return;
  }
  const TrajectoryReport report = trajectory->EvaluateDetailed(x);
  if (args.json) {
    nlohmann::json out = TrajectoryToJson(*trajectory, x);
    out["omega_max"] = args.omega_max;
    out["duration"] = report.Duration(args.omega_max);
    fmt::print("{}\n", out.dump(1));
    return;
  }
  int inside = 0;
  for (const auto& segment : report.segments) inside += segment.inside ? 1 : 0;
  fmt::print("{}: F' = {:.6f}, F = {:.6f}, {} ({} of {} segments inside)\n", problem->name(),
             report.penalised_cost, report.cost, report.feasible ? "feasible" : "infeasible",
             inside, report.segments.size());
  fmt::print("duration t = sum rho / omega_max = {:.4g} / {} = {:.4g} s (eq. (2))\n",
             report.chebyshev_sum, args.omega_max, report.Duration(args.omega_max));
  const std::string& unit = trajectory->unit();
  fmt::print("{:>3}  {:<28} {:<28} {:>10} {:>10} {:>6}  {}\n", "#", "from (" + unit + ")",
             "to (" + unit + ")", "rho", "length", "cells", "inside");
  for (std::size_t i = 0; i < report.segments.size(); ++i) {
    const auto& s = report.segments[i];
    fmt::print("{:>3}  {:<28} {:<28} {:>10.4f} {:>10.4f} {:>6}  {}\n", i + 1,
               FormatVertex(report.vertices[i]), FormatVertex(report.vertices[i + 1]), s.chebyshev,
               s.euclidean, s.cells, s.inside ? "yes" : "no");
  }
}

}  // namespace

Command AddEvalCommand(CLI::App& app, const Registries& registries) {
  const auto declare = [](CLI::App* command, EvalArguments& args) {
    command->add_option("--x", args.x, "the decision vector, v1,v2,... (the n free vertices)")
        ->required()
        ->allow_extra_args(false);
    command->add_flag("--json", args.json, "machine-readable output");
    AddRealFlag(command, "--omega-max", args.omega_max,
                "maximum drive speed for the duration of eq. (2), units per second", 0.0, true);
  };
  return AddProblemCommand<EvalArguments>(
      app, registries, "eval",
      "evaluate one decision vector: F', F, feasibility and the per-segment table", "problem",
      declare, Evaluate);
}

}  // namespace trajbench::cli
