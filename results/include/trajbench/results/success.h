#pragma once

// What a problem's results are judged against, the same in the report, the comparison and the
// anytime analysis: the reference value, where it comes from, and when a trial succeeds.
//
// The reference value of a problem is, in this order:
// 1. the UB of its reference bracket (manifest problem_info[label].reference: the
//    value of a real trajectory, LB <= F'* <= UB), in the first folder that has one, or the
//    best value of a trial below that UB (a new best-known point, named); a bracket that a
//    trial beats below its LB is refused (the task or the bound is wrong) and the rules below
//    apply;
// 2. else its best-known value (problem_info[label].best_known_value), in the first folder that
//    has one (the test functions' known optima);
// 3. else the best value any trial of the folders found (+inf when none has a finite one).
// A trial succeeds when its best value is within max(relative |reference|, absolute) of it.

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "trajbench/results/result_folder.h"

namespace trajbench {

// The one set of success options (report --tolerance; CompareOptions, ReportOptions).
struct SuccessOptions {
  double relative = 1e-3;  // 0.1% of |reference|: the paper's tasks' values are ~100-300
  double absolute = 1e-8;  // the floor, for a reference of 0 (the test functions)

  // InputError naming the option when a value is negative or not a number.
  void Validate() const;
};

// Where a problem's reference value comes from: "reference", "best_known", "best_found".
enum class ReferenceSource { kReference, kBestKnown, kBestFound };
std::string_view ToString(ReferenceSource source);

// A trial's best point: its value and where it is.
struct TrialPoint {
  double value = 0;
  std::string folder;     // the result folder's path
  std::string algorithm;  // its label
  int trial = 0;
};

struct ProblemReference {
  double value = 0;
  ReferenceSource source = ReferenceSource::kBestFound;
  std::optional<ReferenceInfo> bracket;  // set when source is kReference
  // The best trial, when it is below the bracket's UB: a new best-known point, and `value`.
  std::optional<TrialPoint> below_ub;
  // Set when a trial is below the folder's bracket's LB: the bracket is not used (an error in
  // the task or in the bound), and this says which trial and by how much.
  std::string refused;

  // (f - value) / |value|, the relative gap to the best known value (the UB, or the trial
  // below it), never negative for a trial of the folders; NaN without a bracket (or at 0).
  double GapOf(double value) const;
};

// The reference of `problem` over `folders`, by the rule above.
ProblemReference ReferenceOf(std::span<const ResultFolder* const> folders,
                             const std::string& problem);
// The same for one folder.
ProblemReference ReferenceOf(const ResultFolder& folder, const std::string& problem);

struct SuccessCriterion {
  ProblemReference reference;
  double tolerance = 0;  // max(relative |reference|, absolute)

  SuccessCriterion(ProblemReference reference, const SuccessOptions& options);
  bool Succeeds(double best_value) const { return best_value <= reference.value + tolerance; }
};

}  // namespace trajbench
