#pragma once

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "trajbench/harness/registries.h"
#include "trajbench/harness/runner.h"
#include "trajbench/harness/spec.h"
#include "trajbench/problems/trajectory_problem.h"

namespace trajbench::cli {

// Each command adds its subcommand and options to the app and returns the action to run
// when that subcommand is chosen; the action returns the process exit code.
using Action = std::function<int()>;

struct Command {
  CLI::App* app;
  Action action;
};

Command AddArchiveCommand(CLI::App& app, const Registries& registries);
Command AddListCommand(CLI::App& app, const Registries& registries);
// `isolation` holds the worker program and what --isolate auto contains; the command sets the
// mode and the time limit from its flags.
Command AddRunCommand(CLI::App& app, const Registries& registries,
                      const std::vector<PluginRecord>& plugins, const IsolationControl& isolation);
// The hidden `trial-worker` command that serves isolated trials (ServeTrialWorker on fd 3).
Command AddTrialWorkerCommand(CLI::App& app, const Registries& registries);
Command AddReproduceCommand(CLI::App& app, const Registries& registries);
Command AddCompareCommand(CLI::App& app);
Command AddMergeCommand(CLI::App& app);
Command AddExportIohCommand(CLI::App& app);
Command AddReportCommand(CLI::App& app, const Registries& registries);
Command AddEvalCommand(CLI::App& app, const Registries& registries);
Command AddRobotCommand(CLI::App& app);
Command AddExportCommand(CLI::App& app, const Registries& registries);
Command AddReferenceCommand(CLI::App& app, const Registries& registries);

// The one problem that eval, export and reference take: the positional `name` or
// `name:k=v,...`, plus the options of --set "k=v,..." (which win).
struct ProblemArgument {
  std::string text;
  std::string set;
};
void AddProblemArgument(CLI::App* command, ProblemArgument& argument, const std::string& what);
// A command on one problem (eval, export, reference): its arguments are one struct with a
// ProblemArgument `problem`, the first argument (`what` in the help); `declare(command, args)`
// adds the command's own flags, and `run(args, registries)` is its action (exit code 0; a
// failure throws, as everywhere in the CLI).
template <typename Arguments, typename Declare>
Command AddProblemCommand(CLI::App& app, const Registries& registries, const std::string& name,
                          const std::string& description, const std::string& what, Declare declare,
                          void (*run)(const Arguments&, const Registries&)) {
  auto* command = app.add_subcommand(name, description);
  auto args = std::make_shared<Arguments>();
  AddProblemArgument(command, args->problem, what);
  declare(command, *args);
  return {command, [args, &registries, run] {
            run(*args, registries);
            return 0;
          }};
}
// Name and merged options; InputError for a malformed text or option.
ProblemSpec ResolveProblemArgument(const ProblemArgument& argument);
std::unique_ptr<Problem> CreateProblem(const Registries& registries,
                                       const ProblemArgument& argument,
                                       nlohmann::json* resolved = nullptr);
// `problem` as a trajectory task; InputError with `refusal` when it is another kind.
const TrajectoryProblem& RequireTrajectory(const Problem& problem, const std::string& refusal);
// "v1,v2,..." as numbers; InputError naming `what` for anything else.
std::vector<double> ParseNumbers(const std::string& text, const std::string& what);

}  // namespace trajbench::cli
