#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "trajbench/results/anytime.h"
#include "trajbench/results/statistics.h"
#include "trajbench/results/success.h"
#include "trajbench/results/trial_record.h"

namespace trajbench {

struct ReportOptions {
  // When a trial succeeds, against which reference value (success.h).
  SuccessOptions success;
  double alpha = 0.05;  // significance level of the marks, after Holm's adjustment
  // The anytime analysis (anytime.h); none when not wanted. With it, the folder must have traces.
  std::optional<AnytimeOptions> anytime = AnytimeOptions{};
};

// How an algorithm compares with the problem's best one (lowest median), by the Holm-adjusted
// two-sided Mann-Whitney test.
enum class VersusBest { kBest, kNotSignificant, kWorse };
std::string_view ToString(VersusBest versus);

// One problem x algorithm cell: the final best values of its trials.
struct CellReport {
  std::string algorithm;
  Descriptive values;
  std::vector<double> final_values;  // each trial's final best value, in trial order
  int feasible = 0;
  int successes = 0;
  double feasibility_rate = 0;
  double success_rate = 0;
  double mean_evaluations = 0;
  double mean_seconds = 0;
  // The relative gap (f - UB) / |UB| of the median and of the best final value to the problem's
  // reference bracket; NaN when the problem has none.
  double gap_median = 0, gap_best = 0;
  VersusBest versus_best = VersusBest::kNotSignificant;
  // Trials that ended as failed (a crash, a time-out, a broken point contract, an exception).
  // They stay in every statistic above with the best value they reached before failing (+inf,
  // the worst, when they evaluated no point), so a failing algorithm is never flattered.
  int failed = 0;
  std::vector<std::string> failure_messages;  // the first distinct ones (kFailureMessagesShown)
};
inline constexpr std::size_t kFailureMessagesShown = 3;

// Keeps `message` among a cell's first distinct failure messages: added when it is new and
// fewer than kFailureMessagesShown are kept.
void KeepFailureMessage(std::vector<std::string>& messages, const std::string& message);

// A two-sided Mann-Whitney test between two algorithms on one problem.
struct PairComparison {
  std::string first, second;
  MannWhitneyResult test;
  double p_holm = 1;  // adjusted over all pairs of the problem
  EffectSize effect;  // A12(first, second): > 0.5 means `first` tends to be worse
};

struct ProblemReport {
  std::string label;
  double reference_value = 0;  // what success is measured against (SuccessCriterion)
  ReferenceSource reference_source = ReferenceSource::kBestFound;
  std::optional<ReferenceInfo> reference;  // the bracket LB <= F'* <= UB, where the folder has one
  std::optional<TrialPoint> below_ub;      // the best trial, when below the bracket's UB
  std::string reference_refused;           // why the folder's bracket is not used (success.h)
  std::vector<CellReport> cells;           // in the spec's algorithm order
  std::vector<PairComparison> comparisons;
  std::string best_algorithm;  // the lowest median
};

// Friedman over problems (blocks) x algorithms (treatments) on the median final values.
struct AcrossProblemsReport {
  std::vector<std::string> algorithms;
  FriedmanResult friedman;
  double critical_difference = 0;  // Nemenyi, at `alpha`
  double alpha = 0.05;
};

// The best-so-far value of a problem x algorithm over its trials at log-spaced evaluation
// counts from 1 to the problem's longest run: median and quartiles (+inf while a trial has no
// trace point yet).
struct ConvergenceCurve {
  std::string problem, algorithm;
  int trials = 0;
  std::vector<std::int64_t> evaluations;
  std::vector<double> median, q1, q3;
};

struct Report {
  std::string name;
  std::string folder;
  int trials = 0;           // finished trials read
  int expected_trials = 0;  // trials the spec asks for
  std::string partial;      // which trials are missing (DescribeMissing), "" when complete
  ReportOptions options;
  std::vector<ProblemReport> problems;
  std::optional<AcrossProblemsReport> across;  // when there are >= 2 problems and algorithms
  std::string across_note;                     // why `across` is missing, when it is
  std::vector<ConvergenceCurve> convergence;   // per problem, then algorithm (spec order)
  std::optional<AnytimeReport> anytime;        // when options.anytime is set
  std::string anytime_note;  // why `anytime` is missing although asked for (every trial failed)
};

// Throws InputError when the folder has no finished trial.
Report BuildReport(const ResultFolder& folder, const ReportOptions& options = {});

// report.md: the tables, the anytime section and "Gap to the certified optimum" last.
std::string FormatMarkdown(const Report& report);
// One row per (problem, algorithm, statistic): problem,algorithm,statistic,value.
std::string FormatCsv(const Report& report);
nlohmann::json ToJson(const Report& report);
// A compact table for a terminal: one row per problem x algorithm.
std::string FormatTerminalTable(const Report& report);

// The convergence curves of every problem x algorithm with trials, at `points` counts at most.
std::vector<ConvergenceCurve> BuildConvergence(const ResultFolder& folder, int points = 25);
// Median and quartiles of the best-so-far value over trials at log-spaced evaluation counts,
// per problem and algorithm: problem,algorithm,evaluations,trials,median,q1,q3.
std::string FormatConvergenceCsv(const std::vector<ConvergenceCurve>& curves);
std::string FormatConvergenceCsv(const ResultFolder& folder, int points = 25);

// Writes report.md, summary.csv, report.json and convergence.csv (from report.convergence)
// into `dir`; returns their paths.
std::vector<std::filesystem::path> WriteReportFiles(const Report& report,
                                                    const std::filesystem::path& dir);

}  // namespace trajbench
