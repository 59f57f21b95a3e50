#pragma once

// Regression comparison of two result folders (BASE, the reference, and NEW, the candidate),
// per problem x algorithm, for CI: `trajbench compare BASE NEW`.
//
// Two modes:
// - exact: both folders ran the same spec (the manifest's `spec_hash`), so every trial is
//   reproducible bit for bit and any difference in a trial's result is a change of behaviour.
//   Deterministic, so it cannot flake.
// - statistical: the specs differ (other seeds, more trials, an intended change). Per cell, a
//   one-sided Mann-Whitney U test of "NEW is worse", Holm-adjusted over all cells, counts as a
//   regression only when the effect is also practically large; drops of the feasibility and
//   success rates are tested with Fisher's exact test, Holm-adjusted over the cells too; and
//   the anytime check: a one-sided Mann-Whitney U test of "NEW's trials have smaller ECDF
//   areas" (anytime.h: each trial's own AUC over the 51 default targets relative to the
//   problem's reference and the larger budget of both folders), Holm-adjusted over the cells,
//   counts when also practically large (A12 or a drop of the mean AUC beyond `auc_loss`).

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "trajbench/results/statistics.h"
#include "trajbench/results/success.h"
#include "trajbench/results/trial_record.h"

namespace trajbench {

enum class CompareMode { kAuto, kExact, kStatistical };
std::string_view ToString(CompareMode mode);               // "auto", "exact", "statistical"
CompareMode CompareModeFromString(std::string_view text);  // InputError when unknown

struct CompareOptions {
  // kAuto: exact when both manifests have the same spec_hash, statistical otherwise.
  CompareMode mode = CompareMode::kAuto;
  // Significance level of every test, after Holm's adjustment.
  double alpha = 0.05;
  // Practical size of a quality regression, either of: A12(new, base) at least this (0.64 is
  // the lower edge of Vargha and Delaney's "medium"), or the median best value worse by more
  // than this fraction of |base median| (1%: well above the seed-to-seed noise of a median
  // over 10+ trials on the paper's tasks, well below a change a user would care about).
  double a12_threshold = 0.64;
  double median_loss = 0.01;
  // When a trial succeeds (success.h): the same options and rule as the report.
  SuccessOptions success;
  // Anytime check: a drop of the mean trial AUC (in [0, 1]) by more than this is practically
  // large, as is A12(new, base) <= 1 - a12_threshold on the trials' AUCs.
  double auc_loss = 0.01;

  // InputError naming the option when a value is out of range.
  void Validate() const;
};

// ---------------------------------------------------------------------------------------------
// Exact mode.

enum class TrialChangeKind { kChanged, kOnlyInBase, kOnlyInNew };
std::string_view ToString(TrialChangeKind kind);  // "changed", "only in base", "only in new"

// One trial whose result differs, or that only one folder has.
struct TrialChange {
  std::string problem, algorithm;
  int trial = 0;
  TrialChangeKind kind = TrialChangeKind::kChanged;
  // What differs, of: seed, best_value, best_point, evaluations, feasible, termination.
  std::vector<std::string> fields;
  double base_value = 0;  // best values (+inf for none); the absent side's is NaN
  double new_value = 0;
};

struct ExactComparison {
  int base_trials = 0, new_trials = 0;
  int identical = 0;                                       // trials in both with the same result
  std::vector<TrialChange> changes;                        // by problem, algorithm, trial
  std::vector<std::pair<std::string, std::string>> cells;  // (problem, algorithm) of either
};

// ---------------------------------------------------------------------------------------------
// Statistical mode.

// A rate (feasibility or success) in both folders, and the test of its drop.
struct RateComparison {
  int base_count = 0, base_trials = 0;
  int new_count = 0, new_trials = 0;
  double p_value = 1;  // RateDropTest, one-sided
  double p_holm = 1;   // adjusted over the cells
  bool regression = false;
};

// The anytime check of one cell: the trials' own ECDF areas in both folders.
struct AnytimeComparison {
  bool tested = false;  // false when a side's trials have no trace, or no finite reference
  std::string note;     // why not tested
  Descriptive base_auc, new_auc;
  MannWhitneyResult drop_test;  // MannWhitneyU(new AUCs, base AUCs, kLess)
  double p_holm = 1;            // adjusted over the tested cells
  EffectSize effect;            // A12(new AUCs, base AUCs): < 0.5 means NEW's areas are smaller
  bool regression = false;
};

enum class CellVerdict { kUnchanged, kImprovement, kRegression };
std::string_view ToString(CellVerdict verdict);  // "unchanged", "improvement", "regression"

// One problem x algorithm present in both folders.
struct CellComparison {
  std::string problem, algorithm;
  Descriptive base_values, new_values;  // of the trials' best values
  // (new median - base median) / |base median|: > 0 is a loss (NEW worse). +inf when the base
  // median is 0 (or finite while NEW's is +inf) and NEW's is larger; 0 when both are equal.
  double median_change = 0;
  MannWhitneyResult worse_test;   // MannWhitneyU(new, base, kGreater)
  double worse_p_holm = 1;        // adjusted over the cells
  MannWhitneyResult better_test;  // MannWhitneyU(new, base, kLess), for improvements
  double better_p_holm = 1;
  EffectSize effect;  // A12(new, base): > 0.5 means NEW tends to be worse
  // Significant and practically large (effect or median loss beyond the thresholds).
  bool quality_regression = false;
  bool quality_improvement = false;  // the mirror image; never fails a comparison
  // The smallest one-sided p a U test of these sample sizes can give (exact, no ties):
  // 1 / C(n1 + n2, n1). Holm over m cells cannot go below m times it.
  double min_p_value = 1;
  RateComparison feasibility, success;
  AnytimeComparison anytime;
  double reference_value = 0;  // what success is measured against (see CompareFolders)
  CellVerdict verdict = CellVerdict::kUnchanged;
  // Trials that ended as failed on each side (in the values above at their best before failing,
  // +inf without a point, as the report counts them), and NEW's first distinct messages.
  int base_failed = 0, new_failed = 0;
  std::vector<std::string> new_failure_messages;
};

struct StatisticalComparison {
  std::vector<CellComparison> cells;  // base's problem order, then base's algorithm order
  // "problem / algorithm" cells that only one folder has trials of; not compared.
  std::vector<std::string> only_in_base, only_in_new;
  // Set when no cell can reach significance at `alpha` after Holm with these sample sizes:
  // a comparison that cannot detect anything should say so rather than pass quietly.
  bool underpowered = false;
};

// ---------------------------------------------------------------------------------------------

// One problem x algorithm of either folder against the reference bracket of each side's own
// manifest (problem_info[label].reference): the relative gap (f - UB) / |UB| of its
// median and best final value. Listed for the problems that have a bracket in either manifest;
// NaN on a side without a bracket or without trials of the cell.
struct CellGap {
  std::string problem, algorithm;
  double base_ub = 0, new_ub = 0;  // NaN: no bracket on that side
  double base_gap_median = 0, new_gap_median = 0;
  double base_gap_best = 0, new_gap_best = 0;
};

// ---------------------------------------------------------------------------------------------

struct FolderSummary {
  std::string path;
  std::string spec_name, spec_hash, git_commit;
  int trials = 0;
};

struct Comparison {
  FolderSummary base, candidate;
  CompareOptions options;
  CompareMode mode = CompareMode::kExact;  // the mode used: kExact or kStatistical
  std::string mode_reason;                 // why that mode
  ExactComparison exact;                   // filled in exact mode
  StatisticalComparison statistical;       // filled in statistical mode
  std::vector<CellGap> gaps;               // in both modes; empty when no side has a bracket

  // Exact: a trial changed or is missing on one side. Statistical: a cell regressed.
  bool Failed() const;
  int ExitCode() const { return Failed() ? 1 : 0; }
};

// Compares two loaded folders. InputError (exit code 2 in the CLI) when the input is unusable:
// a folder without trials, a duplicate trial, exact mode forced on different spec hashes, or
// (statistical) no problem x algorithm cell with trials in both, naming each folder's cells.
//
// Success is measured against one reference per problem for both folders (success.h): the UB
// of BASE's reference bracket, else NEW's, else BASE's best-known value, else NEW's, else the
// best value any trial of either folder found.
Comparison CompareFolders(const ResultFolder& base, const ResultFolder& candidate,
                          const CompareOptions& options = {});

// Loads both folders (LoadResultFolder) and compares them. A folder without a trials.jsonl, or
// with one holding no finished trial, is refused with an InputError naming the file.
Comparison CompareResultFolders(const std::filesystem::path& base_dir,
                                const std::filesystem::path& new_dir,
                                const CompareOptions& options = {});

// A Markdown summary for a CI log: the verdict first, then what changed or regressed.
std::string FormatMarkdown(const Comparison& comparison);

// For machines (compare_output.cc): every cell's statistics and verdict (`compare --json`)...
nlohmann::json ToJson(const Comparison& comparison);
// ... and JUnit XML (`compare --junit`): one testsuite, one testcase per problem x algorithm
// (named "problem / algorithm", classname trajbench.compare.PROBLEM), a <failure> for a
// regression (statistical) or a changed or missing trial (exact).
std::string FormatJunit(const Comparison& comparison);

}  // namespace trajbench
