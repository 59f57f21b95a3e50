#pragma once

#include <string>
#include <vector>

#include "trajbench/results/trial_record.h"

namespace trajbench {

// The final values of one problem x algorithm cell of an experiment.
struct CellSummary {
  std::string problem;
  std::string algorithm;
  int n = 0;
  double mean = 0, stddev = 0, median = 0, best = 0, worst = 0;
  double mean_evaluations = 0;
  double mean_seconds = 0;
};

// Sample statistics of `values`, from Describe() in statistics.h (NaN is refused there); an
// empty `values` gives n = 0 and zeros.
CellSummary Summarize(std::string problem, std::string algorithm, std::vector<double> values,
                      double mean_evaluations, double mean_seconds);

// One cell per problem x algorithm of `trials`, in the order of `problems` and `algorithms`
// (cells without trials are left out).
std::vector<CellSummary> SummarizeTrials(const std::vector<TrialRecord>& trials,
                                         const std::vector<std::string>& problems,
                                         const std::vector<std::string>& algorithms);

// A plain-text table, one row per cell, for a terminal.
std::string FormatSummaryTable(const std::vector<CellSummary>& cells);

}  // namespace trajbench
