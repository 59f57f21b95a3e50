#pragma once

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "trajbench/core/algorithm.h"
#include "trajbench/core/options.h"

namespace trajbench {

// Independent restarts until the budget is spent (COCO's practice for a comparison at equal
// budget; Auger & Hansen 2005, IPOP-CMA-ES, for the growing population). When a run ends
// before the budget (its own tolerance, an NLopt stop, a collapsed population), the algorithm
// starts again from scratch, with a fresh random stream drawn from the trial's, on the
// evaluations left. Every run shares the trial's Evaluator, so the best point is the best of
// all runs and the convergence trace is one continuous trace over them. A run that ends by
// spending the budget restarts nothing: wrapping an algorithm that always spends its budget
// changes none of its results.
struct RestartOptions {
  // Restart k (k = 1, 2, ...) runs with the algorithm's `population` option multiplied by
  // factor^k, rounded down (IPOP: 2). 1 keeps the population; above 1 the algorithm must have
  // an integer `population` option.
  double population_factor = 1.0;

  void Bind(OptionList& list) {
    list.Add("population_factor", &population_factor,
             "each restart's population is this many times the last one's (IPOP: 2; 1: the same)",
             Rule::Between(1, 10));
  }
  // Throws InputError naming the option ("restart.population_factor = 0: ...").
  void Validate() const;
};

// Restart options from JSON ({} for the defaults), checked by their rules (InputError naming
// the option); and back, every option given. A spec stores them as this JSON.
RestartOptions RestartOptionsFromJson(const nlohmann::json& options);
nlohmann::json ToJson(const RestartOptions& options);

// Builds the algorithm of run `restart` (0 for the first run, 1 for the first restart, ...),
// which has `remaining` evaluations left (the whole budget is not known before the first run:
// it gets -1).
using RestartFactory =
    std::function<std::unique_ptr<Algorithm>(int restart, std::int64_t remaining)>;

// Wraps the runs `make` builds in restarts. The first run draws from the trial's own stream,
// so that a trial that never restarts is the unwrapped algorithm's trial; restart k draws from
// an Rng seeded by the next number of that stream.
std::unique_ptr<Algorithm> MakeRestarting(RestartFactory make, const RestartOptions& options);

// How many times `algorithm`, made by MakeRestarting, restarted in its last run; nothing for
// any other algorithm.
std::optional<int> RestartsOf(const Algorithm& algorithm);

// The population of restart `restart` from the first run's: floor(population * factor^restart),
// at most `cap` (the evaluations left: a larger one would not be evaluated in full, and its
// memory would grow without bound).
std::int64_t RestartPopulation(std::int64_t population, double factor, int restart,
                               std::int64_t cap);

}  // namespace trajbench
