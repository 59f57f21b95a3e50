#include <map>

#include <fmt/format.h>

#include "commands.h"
#include "trajbench/core/error.h"
#include "trajbench/core/options.h"
#include "trajbench/harness/experiment.h"
#include "trajbench/results/summary.h"

namespace trajbench::cli {
namespace {

// "name" or "name:key=value,key=value" (options as on the command line).
template <typename Spec>
std::vector<Spec> ParseEntries(const std::vector<std::string>& items) {
  std::vector<Spec> specs;
  for (const auto& item : items) {
    Spec spec;
    const auto colon = item.find(':');
    spec.name = item.substr(0, colon);
    if (colon != std::string::npos) spec.options = ParseOptionText(item.substr(colon + 1));
    specs.push_back(std::move(spec));
  }
  return specs;
}

void AddSpecOptions(CLI::App* command, ExperimentSpec& spec, std::vector<std::string>& problems,
                    std::vector<std::string>& algorithms) {
  command->add_option("--problems,-p", problems, "problems, as name or name:key=value,...")
      ->delimiter(' ');
  command->add_option("--algorithms,-a", algorithms, "algorithms, as name or name:key=value,...")
      ->delimiter(' ');
  command->add_option("--trials", spec.trials, "trials per problem and algorithm")
      ->capture_default_str();
  command->add_option("--seed", spec.seed, "master seed")->capture_default_str();
  command->add_option("--budget", spec.budget, "evaluations per trial")->capture_default_str();
  command->add_option("--threads", spec.threads, "threads")->capture_default_str();
}

int RunAndPrint(ExperimentSpec spec, const Registries& registries) {
  const std::vector<TrialRecord> records = RunExperiment(spec, registries);
  // Group by problem x algorithm in the order of the spec.
  std::vector<CellSummary> cells;
  std::map<std::pair<std::string, std::string>, std::vector<const TrialRecord*>> groups;
  std::vector<std::pair<std::string, std::string>> order;
  for (const auto& record : records) {
    auto key = std::make_pair(record.problem, record.algorithm);
    if (groups[key].empty()) order.push_back(key);
    groups[key].push_back(&record);
  }
  for (const auto& key : order) {
    std::vector<double> values;
    double evaluations = 0, seconds = 0;
    for (const auto* record : groups[key]) {
      values.push_back(record->result.best_value);
      evaluations += static_cast<double>(record->result.evaluations);
      seconds += record->result.wall_seconds;
    }
    const double n = static_cast<double>(values.size());
    cells.push_back(Summarize(key.first, key.second, values, evaluations / n, seconds / n));
  }
  fmt::print("{}", FormatSummaryTable(cells));
  return 0;
}

}  // namespace

Command AddRunCommand(CLI::App& app, const Registries& registries) {
  auto* command = app.add_subcommand("run", "run problems x algorithms x trials and print a table");
  auto spec = std::make_shared<ExperimentSpec>();
  auto problems = std::make_shared<std::vector<std::string>>();
  auto algorithms = std::make_shared<std::vector<std::string>>();
  AddSpecOptions(command, *spec, *problems, *algorithms);
  return {command, [=, &registries] {
            spec->problems = ParseEntries<ProblemSpec>(*problems);
            spec->algorithms = ParseEntries<AlgorithmSpec>(*algorithms);
            return RunAndPrint(*spec, registries);
          }};
}

Command AddDemoCommand(CLI::App& app, const Registries& registries) {
  auto* command =
      app.add_subcommand("demo", "the built-in default: every algorithm on every problem, briefly");
  return {command, [&registries] {
            ExperimentSpec spec;
            spec.name = "demo";
            spec.trials = 3;
            spec.budget = 20000;
            for (const auto& name : registries.problems.Names()) spec.problems.push_back({name});
            for (const auto& name : registries.algorithms.Names())
              spec.algorithms.push_back({name});
            fmt::print("trajbench demo: {} problems x {} algorithms x {} trials, {} evaluations each\n\n",
                       spec.problems.size(), spec.algorithms.size(), spec.trials, spec.budget);
            return RunAndPrint(spec, registries);
          }};
}

}  // namespace trajbench::cli
