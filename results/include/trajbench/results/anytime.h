#pragma once

// Anytime performance of a result folder, from the trials' improvement traces alone (so it works
// on merged or imported folders): fixed-target expected running times (ERT), runtime ECDFs and
// their area on a log budget axis, and fixed-budget quantiles of the best-so-far value, as COCO
// (Hansen et al., "COCO: performance assessment", 2021) and IOHanalyzer (Wang et al., 2022)
// define them. docs/coco-ioh.md says where the definitions match theirs and where they differ
// (IOHanalyzer's ERT counts an unsuccessful trial as the longest trial, not as its own E).
//
// Definitions, for a trial with trace [(e_1, f_1), ...] (best-so-far f_i after e_i evaluations)
// and `evaluations` E in all:
// - Its runtime to a target t is the first e_i with f_i <= t; the target is unreached when no
//   f_i is <= t.
// - ERT(t) = (sum over the trials of their runtime when reached, E when not) / successes;
//   +inf when no trial reached t.
// - The ECDF at budget b is the fraction of (trial, target) pairs whose runtime is <= b.
// - AUC: the area under the ECDF over log10(b) for b in [1, B], divided by log10(B), with B the
//   problem's budget (the most evaluations any trial of the problem used): 1 when every target
//   is reached at the first evaluation, 0 when none is reached.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "trajbench/results/trial_record.h"

namespace trajbench {

// The targets of every problem: relative deltas (target f_ref + delta |f_ref|, or f_ref + delta
// when f_ref is 0) or absolute values.
struct TargetSpec {
  enum class Kind { kRelative, kAbsolute };
  Kind kind = Kind::kRelative;
  std::vector<double> values;  // deltas (> 0) or target values; finite, not empty

  // InputError naming the list and the bad value.
  void Validate() const;
};
std::string_view ToString(TargetSpec::Kind kind);  // "relative", "absolute"

// trajbench's default: 51 relative deltas 10^1, 10^0.9, ..., 10^-4.
TargetSpec DefaultTargets();
// COCO's bbob targets of its runtime ECDFs (cocopp's pprldmany_target_values): 51 deltas 10^2,
// 10^1.8, ..., 10^-8, as relative deltas. Where f_ref is 0 they are COCO's f_opt + delta.
TargetSpec BbobTargets();

// The --targets syntax: "bbob" (BbobTargets), or "rel:" or "abs:" followed by either a
// comma-separated list of numbers ("rel:1,0.1,1e-3", "abs:170,165.5") or a log-spaced range
// FROM..TO:COUNT ("rel:10..1e-4:51", COUNT >= 2, FROM and TO > 0). InputError naming the text and the rule when it cannot be read.
TargetSpec ParseTargets(std::string_view text);

struct AnytimeOptions {
  TargetSpec targets = DefaultTargets();
  int bootstrap_samples = 1000;       // resamples of the trials for ERT's confidence interval
  std::uint64_t bootstrap_seed = 15;  // the resampling's seed (mixed with the cell's labels)
  double confidence = 0.95;           // of the bootstrap percentile interval
  int ecdf_points = 51;               // budgets of each ECDF curve, log-spaced
  std::vector<double> budget_fractions = {0.01, 0.1, 1.0};  // fixed-budget table, of B

  // InputError naming the option when a value is out of range.
  void Validate() const;
};

// One target of one problem x algorithm.
struct TargetErt {
  double target = 0;  // the absolute value to reach
  double delta = 0;   // its relative delta; NaN for absolute targets
  int successes = 0;  // trials that reached it
  int trials = 0;
  double evaluations = 0;          // spent by all trials until they reached it (or in all)
  double ert = 0;                  // evaluations / successes; +inf when 0 successes
  double ci_low = 0, ci_high = 0;  // bootstrap percentile interval (+inf where no success)
};

struct EcdfPoint {
  double budget = 0;    // evaluations (per problem) or evaluations / dimension (aggregated)
  double fraction = 0;  // of (trial, target) pairs reached within `budget`
};

// Best-so-far quantiles over the trials after a fraction of the problem's budget B.
struct FixedBudgetRow {
  double fraction = 0;
  std::int64_t evaluations = 0;       // floor(fraction * B), at least 1
  double median = 0, q1 = 0, q3 = 0;  // +inf for trials with no trace point yet
};

struct AnytimeCell {
  std::string algorithm;
  int trials = 0;
  std::vector<TargetErt> ert;     // in the problem's target order
  std::vector<EcdfPoint> ecdf;    // at the problem's budget grid
  double auc = 0;                 // mean of trial_auc
  std::vector<double> trial_auc;  // each trial's own AUC, in trial order
  // Each trial's runtime to each target (the evaluations when it first reached it; -1 when it
  // never did), in trial order: what the ECDF over any subset of the targets is made of.
  std::vector<std::vector<std::int64_t>> runtimes;
  std::vector<FixedBudgetRow> fixed_budget;
};

struct AnytimeProblem {
  std::string label;
  int dimension = 0;  // manifest's problem_info dimension, else the best point's size
  double reference_value = 0;
  // ToString(ReferenceSource) of success.h: "reference" (the UB of the manifest's bracket),
  // "best_known" (the manifest's best-known value) or "best_found" (this folder).
  std::string reference_source;
  std::int64_t budget = 0;         // B: the most evaluations a trial of the problem used
  std::vector<double> targets;     // absolute, from the easiest (largest) on
  std::vector<AnytimeCell> cells;  // in the spec's algorithm order
};

// Per algorithm, over the problems it ran on: the mean over those problems of their ECDFs at
// budget x * dimension, on a log grid of x = evaluations / dimension from min(1 / dimension) to
// max(B / dimension); its AUC over log10(x) on that range (normalised to [0, 1]); the rank by
// AUC (1 = largest area).
struct AggregatedEcdf {
  std::string algorithm;
  int problems = 0;
  std::vector<EcdfPoint> ecdf;
  double auc = 0;
  int rank = 0;
};

struct AnytimeReport {
  AnytimeOptions options;
  std::vector<AnytimeProblem> problems;
  std::vector<AggregatedEcdf> aggregated;  // by rank
  double budget_per_dimension_low = 0, budget_per_dimension_high = 0;
};

// Checks every trace (evaluations increasing, within the trial's evaluations, best values not
// increasing, none NaN) and the targets, then computes. InputError naming the folder, the trial
// and the field when a trace is broken, when no trial has a trace, or when a problem's reference
// value is not finite. Reads nothing but `folder`.
AnytimeReport BuildAnytime(const ResultFolder& folder, const AnytimeOptions& options = {});

// The trials' own AUCs (as AnytimeCell::trial_auc) of one problem x algorithm, for given
// absolute targets and budget B; the comparison's anytime check. Traces must be valid.
std::vector<double> TrialAucs(const std::vector<const TrialRecord*>& trials,
                              const std::vector<double>& targets, std::int64_t budget);
// Absolute targets from a spec and a reference value.
std::vector<double> AbsoluteTargets(const TargetSpec& spec, double reference_value);
// The dimension of `problem`: the manifest's problem_info dimension, else the size of the first
// non-empty best point of `trials`, else 1.
int DimensionOf(const ResultFolder& folder, const std::string& problem,
                const std::vector<const TrialRecord*>& trials);

// The report's sections: Markdown (ERT table per problem, AUC ranking), tidy CSV rows in
// summary.csv's columns (problem,algorithm,statistic,value; the target or budget in the
// statistic's name, e.g. `ert[delta=0.01]`), and report.json's "anytime" object.
std::string FormatAnytimeMarkdown(const AnytimeReport& report);
std::string FormatAnytimeCsvRows(const AnytimeReport& report);
nlohmann::json ToJson(const AnytimeReport& report);

}  // namespace trajbench
