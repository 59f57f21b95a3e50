#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "trajbench/core/algorithm.h"
#include "trajbench/core/options.h"

namespace trajbench {

// Staged refinement (paper 4.1): the run is split into K stages. Stage 1 searches the full
// bounds; each next stage searches a box whose width on every axis is the previous stage's
// divided by `shrink`, centred on the best point found so far and clipped to the original
// bounds (intersected, so a best point near a wall gives a smaller box, never one outside).
// The best point carries over: each stage gets it as SearchContext::start_point, and the
// population algorithms put it into their first population. The paper uses K = 4 and a
// shrink of 10^2 (K = 2 for the maze of section 4.3).
struct StagedOptions {
  int stages = 4;         // K (stages): paper 4.1
  double shrink = 100.0;  // width ratio between consecutive stages (-): paper 4.1, 10^2

  void Bind(OptionList& list) {
    list.Add("stages", &stages, "K: stages, the first on the full bounds", Rule::Between(1, 100));
    list.Add("shrink", &shrink, "factor by which each stage's box is narrower than the last",
             Rule::AtLeast(1));
  }
  // Throws InputError naming the option ("staged.stages = 0: must be in [1, 100]").
  void Validate() const;
};

// Staging options from JSON ({"stages": 2}, the others at their defaults), checked by their
// rules (throws InputError naming the option); and back, every option given. A spec stores
// staging as this JSON, so that it needs nothing of this header.
StagedOptions StagedOptionsFromJson(const nlohmann::json& options);
nlohmann::json ToJson(const StagedOptions& options);

// Wraps `inner` in staged refinement. Each stage runs `inner` from its own Initialize. A
// stage's budget is the inner algorithm's EvaluationsPerRun() when it has one (so the whole
// run costs K times one inner run), otherwise an equal share of what is left of the budget.
// Validates `options` (throws InputError).
std::unique_ptr<Algorithm> MakeStaged(std::unique_ptr<Algorithm> inner,
                                      const StagedOptions& options);

}  // namespace trajbench
