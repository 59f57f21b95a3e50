#include <fmt/format.h>

#include "commands.h"
#include "trajbench/harness/suite.h"

namespace trajbench::cli {
namespace {

template <typename Product>
void PrintEntries(const Registry<Product>& registry) {
  for (const auto& entry : registry.entries()) {
    fmt::print("{}\n    {}\n", entry.name, entry.description);
    for (const auto& option : entry.describe_options()) {
      fmt::print("    --  {} ({}, default {}){}{}\n        {}\n", option.name, option.type,
                 option.value, option.rule.empty() ? "" : ": ", option.rule, option.description);
    }
  }
}

// "CMA-ES = pagmo-cmaes {"population": 13} restart {"population_factor": 2}": one algorithm
// of a scale as `-a` would add it.
std::string DescribeAlgorithm(const AlgorithmSpec& algorithm) {
  std::string text = fmt::format("{} = {}", algorithm.label, algorithm.name);
  if (!algorithm.options.empty()) text += " " + algorithm.options.dump();
  if (!algorithm.staged.is_null()) text += " staged " + algorithm.staged.dump();
  if (!algorithm.restart.is_null()) text += " restart " + algorithm.restart.dump();
  return text;
}

// Each embedded suite: its name, version, scales with their algorithms, and instances with the
// reason for each.
void PrintSuites() {
  for (const auto& name : SuiteNames()) {
    const Suite suite = LoadSuite(name);
    std::string scales;
    for (const auto& [scale, patch] : suite.scales) {
      const ExperimentSpec spec = suite.Spec(scale);
      scales += fmt::format("{}{} ({} trials, budget {})", scales.empty() ? "" : ", ", scale,
                            spec.trials, spec.budget);
    }
    fmt::print("{} (version {}, {} instances, hash {})\n    {}\n    scales: {}\n", suite.name,
               suite.version, suite.instances.size(), suite.instances_hash, suite.description,
               scales);
    for (const auto& [scale, patch] : suite.scales) {
      const ExperimentSpec spec = suite.Spec(scale);
      fmt::print("    scale {}: {} trials, budget {}; algorithms (-a LABEL):\n", scale, spec.trials,
                 spec.budget);
      for (const auto& algorithm : spec.algorithms)
        fmt::print("    --  {}\n", DescribeAlgorithm(algorithm));
      const nlohmann::json& added = suite.added_restart.at(scale);
      fmt::print("        an algorithm added with -a runs {}\n",
                 added.is_null() ? std::string("as given")
                                 : "with restart " + added.dump() + " (until its budget is spent)");
    }
    fmt::print("    instances:\n");
    for (const auto& instance : suite.instances) {
      fmt::print("    --  {} = {}{}{}{}\n        {}\n", instance.label, instance.name,
                 instance.options.empty() ? "" : ":",
                 instance.options.empty() ? "" : instance.options.dump(),
                 instance.awaiting_reference ? " (awaiting a certified reference)" : "",
                 instance.why);
    }
  }
}

}  // namespace

Command AddListCommand(CLI::App& app, const Registries& registries) {
  auto* command =
      app.add_subcommand("list", "list the registered problems or algorithms, or the suites");
  auto what = std::make_shared<std::string>();
  command->add_option("what", *what, "problems, algorithms or suites")
      ->required()
      ->check(CLI::IsMember({"problems", "algorithms", "suites"}));
  return {command, [what, &registries] {
            if (*what == "suites") {
              PrintSuites();
            } else if (*what == "problems") {
              PrintEntries(registries.problems);
            } else {
              PrintEntries(registries.algorithms);
            }
            return 0;
          }};
}

}  // namespace trajbench::cli
