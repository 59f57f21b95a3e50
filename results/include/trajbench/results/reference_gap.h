#pragma once

#include <string>
#include <vector>

#include "trajbench/results/report.h"
#include "trajbench/results/trial_record.h"

namespace trajbench {

// One problem x algorithm cell against the problem's certified reference (issue #10): the
// relative gap (f - UB) / UB of the median and of the best final value of its trials.
struct ReferenceGapRow {
  std::string problem;
  std::string algorithm;
  double lb = 0, ub = 0;  // the reference bracket of the problem
  double median_gap = 0;
  double best_gap = 0;
};

// The rows of every problem whose manifest entry carries a `reference` (problem_info[label]);
// a problem without one has no row.
std::vector<ReferenceGapRow> ReferenceGaps(const Report& report, const ResultFolder& folder);

// A "Gap to the certified optimum" section for report.md: per problem the bracket and its
// source, per algorithm the median and best gap; or a line saying that no problem of the
// folder has a reference (the success rates are then against the best value found).
std::string FormatReferenceGapsMarkdown(const Report& report, const ResultFolder& folder);

}  // namespace trajbench
