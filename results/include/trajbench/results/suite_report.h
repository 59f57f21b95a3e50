#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "trajbench/results/report.h"

namespace trajbench {

// The report of a benchmark suite's run (trajbench run --suite), over its instances
// as blocks. A layer over Report: the per-instance cells and the anytime analysis are the
// report's own; this adds what a suite is for, the view across instances and families.

// One instance of the suite: what it is and how the algorithms did on it.
struct SuiteInstanceRow {
  std::string label;
  std::string family;  // the problem's registry name (delta2d, maze2d, ...)
  int dimension = 0;
  std::optional<ReferenceInfo> reference;  // the certified bracket, where the manifest has one
  std::string best_algorithm;              // the lowest median
  double best_gap_median = 0;              // its median's gap (f - UB) / UB; NaN without reference
};

// The instances of one family (or of the whole suite) as blocks, the algorithms as treatments.
struct SuiteGroup {
  std::string family;  // "all" for the whole suite
  std::vector<std::string> instances;
  // Friedman over the instances (mean ranks of the medians, rank 1 = lowest); with a single
  // instance, its ranks and no test.
  FriedmanResult friedman;
  bool tested = false;             // >= 2 instances: friedman's chi2 and p are meaningful
  double critical_difference = 0;  // Nemenyi at the report's alpha; NaN when not tested
  // Per algorithm (SuiteReport::algorithms order): the mean over the instances of the cell's
  // mean trial AUC (NaN without the anytime analysis); the median over the instances with a
  // reference of the cell's median gap (NaN when none has one); how many of those instances it
  // solved (its best trial within the report's tolerance of the UB); the mean over those
  // instances of its success rate (the share of its trials within the tolerance).
  std::vector<double> mean_auc;
  std::vector<double> median_gap;
  std::vector<int> solved;
  std::vector<double> success_rate;
  int referenced = 0;  // instances with a reference
};

// One algorithm on one instance, for the per-instance table: beside the gaps, what COCO and
// IOHanalyzer users look at first.
struct SuiteCellRow {
  std::string instance, algorithm;
  double gap_median = 0;    // (median f - UB) / UB; NaN without a reference
  double success_rate = 0;  // trials whose final value is within the report's tolerance
  // ERT (evaluations / successes, +inf with none) at the named targets UB (1 + delta) for
  // kNamedDeltas; NaN where the anytime analysis lacks that target.
  std::vector<double> ert;
};
// The targets the per-instance table names: 10 %, 1 % and 0.1 % above the reference.
inline constexpr double kNamedDeltas[] = {1e-1, 1e-2, 1e-3};

struct SuiteReport {
  std::string spec_name;                // "trajbench-v1@quick"
  double alpha = 0.05;                  // of the Nemenyi critical differences
  std::vector<std::string> algorithms;  // those that ran on every instance, in the spec's order
  std::vector<SuiteInstanceRow> instances;
  std::vector<SuiteCellRow> cells;  // per instance, per algorithm
  double tolerance = 0;             // of success rates and "solved"
  SuiteGroup overall;
  std::vector<SuiteGroup> families;  // in the order of first appearance
  // The anytime analysis' aggregated ECDF (targets relative to each instance's reference UB,
  // else its best-known value, else the folder's best), as in Report::anytime; empty without it.
  std::vector<AggregatedEcdf> aggregated;
  std::string note;  // why something is missing
  // Algorithms to mark as the user's in every table ("es11 (yours)"): a report against an
  // archive (trajbench report DIR --archive) marks the folder's own among the archived ones.
  std::vector<std::string> marked;
};

// Throws InputError when fewer than two algorithms ran on every instance.
SuiteReport BuildSuiteReport(const Report& report, const ResultFolder& folder);

std::string FormatSuiteMarkdown(const SuiteReport& suite);
nlohmann::json ToJson(const SuiteReport& suite);

// Writes suite.md and suite.json into `dir`; returns their paths.
std::vector<std::filesystem::path> WriteSuiteReportFiles(const SuiteReport& suite,
                                                         const std::filesystem::path& dir);

}  // namespace trajbench
