#include <fmt/format.h>

#include "commands.h"
#include "trajbench/core/error.h"
#include "trajbench/harness/catalogue.h"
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

// The spec file's fields, object by object, then the suite file's own.
void PrintSpecFields() {
  const auto print = [](const char* title, const std::vector<SpecObject>& objects) {
    fmt::print("{}\n", title);
    for (const SpecObject& object : objects) {
      fmt::print("{}\n    {}\n", object.path, object.meaning);
      for (const SpecField& field : object.fields) {
        fmt::print("    --  {} ({}, {}{}){}{}\n        {}\n", field.name, field.type,
                   field.fallback == "required" ? "" : "default ", field.fallback,
                   field.rule.empty() ? "" : ": ", field.rule, field.meaning);
      }
    }
  };
  print("spec file", SpecObjects());
  print("\nsuite file (a spec's fields and these)", SuiteObjects());
}

}  // namespace

Command AddListCommand(CLI::App& app, const Registries& registries) {
  auto* command = app.add_subcommand(
      "list", "list the registered problems or algorithms, the suites, or a spec file's fields");
  auto what = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  command->add_option("what", *what, "problems, algorithms, suites or spec-fields")
      ->required()
      ->check(CLI::IsMember({"problems", "algorithms", "suites", "spec-fields"}));
  command->add_flag("--json", *json,
                    "print problems, algorithms or spec-fields as one JSON document (every "
                    "option with its type, default, rule and description)");
  return {command, [what, json, &registries] {
            if (*json) {
              if (*what == "suites") {
                throw InputError(
                    "list suites --json: not available; list problems, algorithms "
                    "or spec-fields take --json");
              }
              const nlohmann::json document =
                  *what == "problems"     ? CatalogueJson(registries.problems)
                  : *what == "algorithms" ? CatalogueJson(registries.algorithms)
                                          : SpecFieldsJson();
              fmt::print("{}\n", document.dump(2));
            } else if (*what == "suites") {
              PrintSuites();
            } else if (*what == "problems") {
              PrintEntries(registries.problems);
            } else if (*what == "algorithms") {
              PrintEntries(registries.algorithms);
            } else {
              PrintSpecFields();
            }
            return 0;
          }};
}

}  // namespace trajbench::cli
