#include "trajbench/harness/experiment.h"

#include <memory>
#include <set>

#include <fmt/format.h>

#include "trajbench/core/error.h"
#include "trajbench/core/rng.h"

namespace trajbench {
namespace {

template <typename Spec, typename Registry>
void ResolveEntries(std::vector<Spec>& specs, const Registry& registry, const char* field) {
  if (specs.empty()) throw InputError(fmt::format("{}: the experiment needs at least one", field));
  std::set<std::string> labels;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    Spec& spec = specs[i];
    registry.Get(spec.name);  // throws for an unknown name, listing the valid ones
    if (spec.label.empty()) spec.label = spec.name;
    if (!labels.insert(spec.label).second) {
      throw InputError(fmt::format("{}[{}]: label '{}' is used twice; give each a distinct label",
                                   field, i, spec.label));
    }
  }
}

}  // namespace

void ExperimentSpec::Resolve(const Registries& registries) {
  if (trials < 1) throw InputError(fmt::format("trials = {}: must be >= 1", trials));
  if (budget < 1) throw InputError(fmt::format("budget = {}: must be >= 1", budget));
  if (threads < 1) throw InputError(fmt::format("threads = {}: must be >= 1", threads));
  ResolveEntries(problems, registries.problems, "problems");
  ResolveEntries(algorithms, registries.algorithms, "algorithms");
  // Options are checked now, before any work: creating an algorithm is cheap.
  for (auto& algorithm : algorithms) {
    nlohmann::json resolved;
    registries.algorithms.Create(algorithm.name, algorithm.options, &resolved);
    algorithm.options = resolved;
  }
}

std::vector<TrialRecord> RunExperiment(ExperimentSpec spec, const Registries& registries,
                                       const std::function<void(const TrialRecord&)>& on_trial) {
  spec.Resolve(registries);
  std::vector<TrialRecord> records;
  for (const auto& problem_spec : spec.problems) {
    nlohmann::json resolved;
    const std::unique_ptr<Problem> problem =
        registries.problems.Create(problem_spec.name, problem_spec.options, &resolved);
    for (const auto& algorithm_spec : spec.algorithms) {
      for (int trial = 0; trial < spec.trials; ++trial) {
        TrialRecord record{problem_spec.label, algorithm_spec.label, trial,
                           DeriveSeed(spec.seed, problem_spec.label, algorithm_spec.label,
                                      static_cast<std::uint64_t>(trial)),
                           {}};
        Rng rng(record.seed);
        auto algorithm = registries.algorithms.Create(algorithm_spec.name, algorithm_spec.options);
        record.result = algorithm->Run(*problem, {.budget = spec.budget, .threads = spec.threads}, rng);
        if (on_trial) on_trial(record);
        records.push_back(std::move(record));
      }
    }
  }
  return records;
}

}  // namespace trajbench
