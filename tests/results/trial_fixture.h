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
  record.result.termination = Termination::kBudgetExhausted;  // a finished trial, not a failed one
  return record;
}

// The same, as the report tests read it: the point (value), 1000 evaluations and a trace that
// reaches the value at evaluation 500 (value + 100 at 1, value + 1 at 10).
inline TrialRecord MakeTracedTrial(const std::string& problem, const std::string& algorithm,
                                   int trial, double value, bool feasible = true) {
  TrialRecord record = MakeTrial(problem, algorithm, trial, value, feasible);
  record.result.best_point = {value};
  record.result.evaluations = 1000;
  record.result.trace = {{1, value + 100}, {10, value + 1}, {500, value}};
  return record;
}

}  // namespace trajbench::fixture
