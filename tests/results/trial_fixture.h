#pragma once

// A finished trial for the results tests: its labels, index, final value and feasibility; each
// test fills in the rest (point, evaluations, trace) as it needs.

#include <string>

#include "trajbench/results/trial_record.h"

namespace trajbench::fixture {

inline TrialRecord MakeTrial(const std::string& problem, const std::string& algorithm, int trial,
                             double value, bool feasible = true) {
  TrialRecord record;
  record.problem = problem;
  record.algorithm = algorithm;
  record.trial = trial;
  record.feasible = feasible;
  record.result.best_value = value;
  return record;
}

}  // namespace trajbench::fixture
