#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "trajbench/core/algorithm.h"
#include "trajbench/harness/registries.h"

namespace trajbench {

struct ProblemSpec {
  std::string name;   // registry name
  std::string label;  // unique within the experiment; the name when not given
  nlohmann::json options = nlohmann::json::object();
};

struct AlgorithmSpec {
  std::string name;
  std::string label;
  nlohmann::json options = nlohmann::json::object();
};

// Problems x algorithms x trials, each trial seeded by DeriveSeed(seed, problem label,
// algorithm label, trial).
struct ExperimentSpec {
  std::string name = "experiment";
  std::uint64_t seed = 1;
  int trials = 1;
  std::int64_t budget = 10000;  // evaluations per trial
  int threads = 1;
  std::vector<ProblemSpec> problems;
  std::vector<AlgorithmSpec> algorithms;

  // Fills empty labels and checks counts, names, labels and options against `registries`.
  // Throws InputError naming the field.
  void Resolve(const Registries& registries);
};

// One finished trial.
struct TrialRecord {
  std::string problem;    // label
  std::string algorithm;  // label
  int trial = 0;
  std::uint64_t seed = 0;
  RunResult result;
};

// Runs every trial of `spec` (resolved first) and calls `on_trial` as each one ends.
std::vector<TrialRecord> RunExperiment(ExperimentSpec spec, const Registries& registries,
                                       const std::function<void(const TrialRecord&)>& on_trial = {});

}  // namespace trajbench
