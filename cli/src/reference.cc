#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "trajbench/core/error.h"
#include "trajbench/core/options.h"
#include "trajbench/problems/trajectory_problem.h"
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
};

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
    command->add_option("--time-limit", args.time_limit, "wall-clock limit, s")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    command->add_option("--threads", args.threads, "threads of the lower bound's DP")
        ->capture_default_str()
        ->check(CLI::Range(1, 256));
    command->add_option("-o,--output", args.output, "write the reference as JSON to this file");
    command->add_flag("--quiet", args.quiet, "no progress line on stderr");
  };
  return AddProblemCommand<ReferenceArguments>(
      app, registries, "reference",
      "bracket a trajectory task's optimum: certified LB <= F'* <= UB (a trajectory)",
      "trajectory task", declare, SolveCommand);
}

}  // namespace trajbench::cli
