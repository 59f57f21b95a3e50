#pragma once

// Statistics for comparing optimisers: descriptive summaries, Mann-Whitney U, Vargha-Delaney
// A12, Holm's adjustment, the Friedman test with Iman-Davenport's F and Nemenyi's critical
// difference, and Fisher's exact test. Each test matches the scipy 1.10 function named beside
// it (tests/results/statistics_test.cc checks them against scipy's values).
//
// Conventions, for every function here:
// - Values are costs: lower is better. Rank 1 is the smallest value; ties get average ranks.
// - +inf and -inf are valid values (an infeasible trial may record +inf as its worst value):
//   rank-based statistics order them like any other value. NaN is refused with InputError.
// - An empty sample is refused with InputError, as is any other input the statistic cannot
//   take (the message names the function, the argument and the rule).

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace trajbench {

// ---------------------------------------------------------------------------------------------
// Descriptive statistics.

struct Descriptive {
  int n = 0;
  double mean = 0;
  double stddev = 0;  // sample standard deviation (n - 1 in the denominator); 0 when n = 1
  double min = 0;
  double q1 = 0;  // quartiles and median: Quantile() below
  double median = 0;
  double q3 = 0;
  double max = 0;
};

// n, mean, standard deviation, quartiles, min and max of a non-empty sample. With an infinite
// value the mean and standard deviation follow IEEE arithmetic (mean inf, stddev NaN, as numpy);
// min, max and the quartiles stay meaningful (see Quantile).
Descriptive Describe(std::span<const double> values);

// The q-quantile (0 <= q <= 1) with numpy's default definition (method="linear", Hyndman and
// Fan type 7): position (n - 1) q in the sorted sample, linear interpolation between its two
// neighbours, numpy's interpolation formula. One difference: where numpy gives NaN because a
// neighbour is infinite (inf * 0), this returns the limit: the lower neighbour at weight 0, the
// common value of equal neighbours, otherwise the interpolation (the infinite neighbour when one
// is infinite).
double Quantile(std::span<const double> values, double q);
// Quantile(values, q) for each of `qs`, from one sort of the sample: the same numbers, in
// O(n log n) for all of them.
std::vector<double> Quantiles(std::span<const double> values, std::span<const double> qs);

// Ranks 1..n of `values` (smallest first), ties given the average of their ranks, as
// scipy.stats.rankdata(values, method="average").
std::vector<double> AverageRanks(std::span<const double> values);

// ---------------------------------------------------------------------------------------------
// Two samples.

// The alternative hypothesis of a test, in scipy's terms: kLess means the first sample is
// stochastically smaller (for costs: better) than the second.
enum class Alternative { kTwoSided, kLess, kGreater };
std::string_view ToString(Alternative alternative);        // "two-sided", "less", "greater"
Alternative AlternativeFromString(std::string_view text);  // InputError when unknown

enum class MannWhitneyMethod { kAuto, kExact, kAsymptotic };
std::string_view ToString(MannWhitneyMethod method);  // "auto", "exact", "asymptotic"
MannWhitneyMethod MannWhitneyMethodFromString(std::string_view text);

struct MannWhitneyResult {
  double u = 0;        // U of the first sample: R1 - n1 (n1 + 1) / 2, as scipy's `statistic`
  double p_value = 1;  // for the requested alternative, clipped to [0, 1]
  MannWhitneyMethod method = MannWhitneyMethod::kExact;  // kExact or kAsymptotic, never kAuto
};

// The Mann-Whitney U test, as scipy.stats.mannwhitneyu(x, y, use_continuity=True,
// alternative, method) in scipy 1.10. kAuto uses the exact null distribution when the pooled
// sample has no ties and at least one sample has 8 values or fewer (scipy's _mwu_choose_method),
// otherwise the normal approximation with tie and continuity correction. As in scipy, kExact
// asked for with ties ignores them and truncates U to an integer. When every value is equal
// the p-value is 1 (the normal approximation's variance is zero; scipy gives 1 too).
MannWhitneyResult MannWhitneyU(std::span<const double> x, std::span<const double> y,
                               Alternative alternative = Alternative::kTwoSided,
                               MannWhitneyMethod method = MannWhitneyMethod::kAuto);

// Magnitude of an A12 effect, after Vargha and Delaney (2000), on max(A12, 1 - A12):
// negligible < 0.56 <= small < 0.64 <= medium < 0.71 <= large.
enum class EffectMagnitude { kNegligible, kSmall, kMedium, kLarge };
std::string_view ToString(EffectMagnitude magnitude);  // "negligible", "small", ...
EffectMagnitude EffectMagnitudeFromString(std::string_view text);
EffectMagnitude ClassifyA12(double a12);

struct EffectSize {
  double a12 = 0.5;
  EffectMagnitude magnitude = EffectMagnitude::kNegligible;
};

// Vargha-Delaney A12 = P(X > Y) + 0.5 P(X = Y) over all pairs (x in `x`, y in `y`); equals
// MannWhitneyU(x, y).u / (n1 n2). We minimise, so A12 > 0.5 means `x` tends to be WORSE
// (larger) than `y`, and A12 < 0.5 means `x` tends to be better. To ask "is NEW worse than
// BASE?", look at VarghaDelaneyA12(new, base) >= threshold.
EffectSize VarghaDelaneyA12(std::span<const double> x, std::span<const double> y);

// ---------------------------------------------------------------------------------------------
// Multiple comparisons.

// Holm's step-down adjustment, as statsmodels.stats.multitest.multipletests(p, method="holm"):
// sorted ascending, p_(i) (m - i + 1), made monotone by a running maximum, capped at 1; returned
// in the input's order. Each p must be in [0, 1]. An empty family gives an empty result.
std::vector<double> HolmAdjust(std::span<const double> p_values);

// ---------------------------------------------------------------------------------------------
// Many algorithms over many problems.

struct FriedmanResult {
  int blocks = 0;                  // N: problems (rows)
  int treatments = 0;              // k: algorithms (columns)
  std::vector<double> mean_ranks;  // per treatment, rank 1 = lowest value in a block
  double chi_square = 0;           // tie-corrected Friedman statistic, k - 1 df
  double p_value = 1;
  double iman_davenport_f = 0;  // (N - 1) chi2 / (N (k - 1) - chi2), Iman and Davenport (1980)
  double iman_davenport_p_value = 1;  // F distribution, (k - 1, (k - 1)(N - 1)) df; NaN with F
};

// The Friedman test on a blocks x treatments matrix (problems x algorithms, lower is better),
// as scipy.stats.friedmanchisquare(*columns) with its tie correction. Needs N >= 2 blocks and
// k >= 2 treatments (scipy refuses k = 2; the statistic is the same formula). When every block
// is wholly tied scipy returns NaN (0/0); this returns chi2 = F = 0 and p = 1 (no evidence of
// any difference). When every block ranks the treatments the same way (chi2 = N (k - 1)),
// Iman-Davenport's F divides by zero: F and its p are NaN, "undefined"; chi2 and p still hold.
FriedmanResult FriedmanTest(const Eigen::Ref<const Eigen::MatrixXd>& values);

// Nemenyi's critical difference of mean ranks, Demšar (2006) eq. (5):
// CD = q_alpha sqrt(k (k + 1) / (6 N)), with q_alpha the studentized range quantile over
// sqrt(2) at infinite df. Two algorithms whose mean ranks differ by at least CD differ at level
// alpha. alpha is 0.05 or 0.10; 2 <= treatments <= 20; blocks >= 1. Otherwise InputError.
double NemenyiCriticalDifference(int treatments, int blocks, double alpha = 0.05);

// ---------------------------------------------------------------------------------------------
// Rates.

// A 2x2 table of counts, scipy's [[a, b], [c, d]]: rows are groups, columns are outcomes.
struct Table2x2 {
  std::int64_t a = 0, b = 0;
  std::int64_t c = 0, d = 0;
};

struct FisherExactResult {
  double odds_ratio = 0;  // a d / (b c); +inf when b c = 0; NaN when a row or column is empty
  double p_value = 1;
};

// Fisher's exact test, as scipy.stats.fisher_exact(table, alternative) in scipy 1.10.
// kGreater tests odds ratio > 1 (a is large), kLess odds ratio < 1. Two-sided sums the
// probabilities of all tables no more likely than the observed one, with scipy's relative
// tolerance 1e-14 for "as likely". A table with an empty row or column gives p = 1.
// Counts must be >= 0.
FisherExactResult FisherExact(const Table2x2& table,
                              Alternative alternative = Alternative::kTwoSided);

// Did the success (or feasibility) rate drop from BASE to NEW? One-sided Fisher's exact test on
// {{base_successes, base_failures}, {new_successes, new_failures}} with kGreater: a small p
// means BASE's odds of success are higher than NEW's. Needs 0 <= successes <= trials.
FisherExactResult RateDropTest(std::int64_t base_successes, std::int64_t base_trials,
                               std::int64_t new_successes, std::int64_t new_trials);

}  // namespace trajbench
