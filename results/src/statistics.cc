#include "trajbench/results/statistics.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/hypergeometric.hpp>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "trajbench/core/detail/enum_names.h"
#include "trajbench/core/error.h"

namespace trajbench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Refuses an empty sample or a NaN, naming the function and the argument.
void CheckSample(std::span<const double> values, std::string_view function,
                 std::string_view argument) {
  if (values.empty())
    throw InputError(fmt::format("{}: {} is empty: needs at least one value", function, argument));
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (std::isnan(values[i]))
      throw InputError(fmt::format("{}: {}[{}] is NaN: values must be numbers (+-inf is allowed)",
                                   function, argument, i));
  }
}

// Average ranks of `values` and the tie term sum(t^3 - t) over groups of t equal values.
struct Ranking {
  std::vector<double> ranks;
  double tie_term = 0;
};

Ranking RankWithTies(std::span<const double> values) {
  const std::size_t n = values.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t i, std::size_t j) { return values[i] < values[j]; });
  Ranking ranking{std::vector<double>(n)};
  for (std::size_t begin = 0; begin < n;) {
    std::size_t end = begin + 1;
    while (end < n && values[order[end]] == values[order[begin]]) ++end;
    // Positions begin..end-1 hold ranks begin+1..end; each gets their mean.
    const double rank = 0.5 * static_cast<double>(begin + 1 + end);
    for (std::size_t i = begin; i < end; ++i) ranking.ranks[order[i]] = rank;
    const double t = static_cast<double>(end - begin);
    ranking.tie_term += t * t * t - t;
    begin = end;
  }
  return ranking;
}

// numpy 1.24 _lerp, plus the limit where numpy's formula meets inf * 0 or inf - inf.
double Interpolate(double a, double b, double t) {
  if (t == 0 || a == b) return a;
  if (std::isinf(a)) return a;
  if (std::isinf(b)) return b;
  const double difference = b - a;
  return t >= 0.5 ? b - difference * (1 - t) : a + difference * t;
}

// numpy's "linear" quantile of an already sorted, non-empty sample.
double SortedQuantile(const std::vector<double>& sorted, double q) {
  const std::size_t n = sorted.size();
  const double position = static_cast<double>(n - 1) * q;
  if (position >= static_cast<double>(n - 1)) return sorted.back();
  const double lower = std::floor(position);
  const auto index = static_cast<std::size_t>(lower);
  return Interpolate(sorted[index], sorted[index + 1], position - lower);
}

// P(U <= k) for the Mann-Whitney U of samples of sizes m and n with no ties. The generating
// function of U's counts is the Gaussian binomial [m + n choose m]_q, built factor by factor:
// [n + i choose i]_q = [n + i - 1 choose i - 1]_q (1 - q^(n + i)) / (1 - q^i) (Andrews 1976,
// ch. 3), scaled by i / (n + i) at each step so the coefficients stay probabilities (no
// overflow). Coefficient j depends only on lower ones, so the series stops at degree k.
// O(min(m, n) k) time, O(k) memory.
double ExactMannWhitneyCdf(std::int64_t k, std::int64_t m, std::int64_t n) {
  if (k < 0) return 0;
  if (k >= m * n) return 1;
  const std::int64_t small = std::min(m, n), large = std::max(m, n);
  std::vector<double> coefficients(static_cast<std::size_t>(k + 1), 0.0);
  coefficients[0] = 1;
  for (std::int64_t i = 1; i <= small; ++i) {
    for (std::int64_t j = k; j >= large + i; --j) coefficients[j] -= coefficients[j - large - i];
    for (std::int64_t j = i; j <= k; ++j) coefficients[j] += coefficients[j - i];
    const double scale = static_cast<double>(i) / static_cast<double>(large + i);
    for (double& c : coefficients) c *= scale;
  }
  double cdf = 0;
  for (double c : coefficients) cdf += c;
  return cdf;
}

double NormalSf(double z) {
  return boost::math::cdf(boost::math::complement(boost::math::normal_distribution<double>(), z));
}

}  // namespace

// ---------------------------------------------------------------------------------------------

Descriptive Describe(std::span<const double> values) {
  CheckSample(values, "Describe", "values");
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  Descriptive d;
  d.n = static_cast<int>(sorted.size());
  double sum = 0;
  for (double v : sorted) sum += v;
  d.mean = sum / d.n;
  double squares = 0;
  for (double v : sorted) squares += (v - d.mean) * (v - d.mean);
  d.stddev = d.n > 1 ? std::sqrt(squares / (d.n - 1)) : 0.0;
  d.min = sorted.front();
  d.q1 = SortedQuantile(sorted, 0.25);
  d.median = SortedQuantile(sorted, 0.5);
  d.q3 = SortedQuantile(sorted, 0.75);
  d.max = sorted.back();
  return d;
}

double Quantile(std::span<const double> values, double q) {
  CheckSample(values, "Quantile", "values");
  if (!(q >= 0 && q <= 1)) throw InputError(fmt::format("Quantile: q = {}: must be in [0, 1]", q));
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  return SortedQuantile(sorted, q);
}

std::vector<double> Quantiles(std::span<const double> values, std::span<const double> qs) {
  CheckSample(values, "Quantiles", "values");
  for (const double q : qs) {
    if (!(q >= 0 && q <= 1))
      throw InputError(fmt::format("Quantiles: q = {}: must be in [0, 1]", q));
  }
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  std::vector<double> quantiles;
  quantiles.reserve(qs.size());
  for (const double q : qs) quantiles.push_back(SortedQuantile(sorted, q));
  return quantiles;
}

std::vector<double> AverageRanks(std::span<const double> values) {
  CheckSample(values, "AverageRanks", "values");
  return RankWithTies(values).ranks;
}

// ---------------------------------------------------------------------------------------------

constexpr auto kAlternativeNames = detail::EnumNames<Alternative>("two-sided", "less", "greater");
constexpr auto kMethodNames = detail::EnumNames<MannWhitneyMethod>("auto", "exact", "asymptotic");
constexpr auto kMagnitudeNames =
    detail::EnumNames<EffectMagnitude>("negligible", "small", "medium", "large");

// The value named `text`; InputError "FIELD = 'text': must be one of a, b, c" otherwise.
template <typename Table>
auto ValueOrRefuse(const Table& names, std::string_view text, std::string_view field) {
  if (const auto value = names.ValueOf(text)) return *value;
  throw InputError(fmt::format("{} = '{}': must be one of {}", field, text, names.NameList()));
}

std::string_view ToString(Alternative alternative) {
  return kAlternativeNames.NameOf(alternative, "?");
}
Alternative AlternativeFromString(std::string_view text) {
  return ValueOrRefuse(kAlternativeNames, text, "alternative");
}

std::string_view ToString(MannWhitneyMethod method) { return kMethodNames.NameOf(method, "?"); }
MannWhitneyMethod MannWhitneyMethodFromString(std::string_view text) {
  return ValueOrRefuse(kMethodNames, text, "method");
}

std::string_view ToString(EffectMagnitude magnitude) {
  return kMagnitudeNames.NameOf(magnitude, "?");
}
EffectMagnitude EffectMagnitudeFromString(std::string_view text) {
  return ValueOrRefuse(kMagnitudeNames, text, "effect magnitude");
}

MannWhitneyResult MannWhitneyU(std::span<const double> x, std::span<const double> y,
                               Alternative alternative, MannWhitneyMethod method) {
  CheckSample(x, "MannWhitneyU", "x");
  CheckSample(y, "MannWhitneyU", "y");
  const auto n1 = static_cast<std::int64_t>(x.size());
  const auto n2 = static_cast<std::int64_t>(y.size());
  std::vector<double> pooled(x.begin(), x.end());
  pooled.insert(pooled.end(), y.begin(), y.end());
  const Ranking ranking = RankWithTies(pooled);

  // scipy 1.10 _mannwhitneyu.py: _mwu_choose_method.
  if (method == MannWhitneyMethod::kAuto) {
    method = (n1 > 8 && n2 > 8) || ranking.tie_term > 0 ? MannWhitneyMethod::kAsymptotic
                                                        : MannWhitneyMethod::kExact;
  }
  double r1 = 0;
  for (std::int64_t i = 0; i < n1; ++i) r1 += ranking.ranks[i];
  const double mn = static_cast<double>(n1) * static_cast<double>(n2);
  const double u1 = r1 - static_cast<double>(n1) * static_cast<double>(n1 + 1) / 2;
  const double u2 = mn - u1;

  // The p-value is always an upper tail; "less" uses U2 by symmetry, as scipy does.
  double u = std::max(u1, u2), factor = 2;
  if (alternative == Alternative::kGreater) u = u1, factor = 1;
  if (alternative == Alternative::kLess) u = u2, factor = 1;

  double p = 1;
  if (method == MannWhitneyMethod::kExact) {
    // P(U >= u) = P(U <= mn - u) by symmetry; scipy truncates u to an integer (ties).
    const auto k = static_cast<std::int64_t>(u);
    p = ExactMannWhitneyCdf(n1 * n2 - k, n1, n2);
  } else {
    // Normal approximation with tie correction (scipy _get_mwu_z) and continuity correction.
    const double n = static_cast<double>(n1 + n2);
    const double variance = mn / 12 * ((n + 1) - ranking.tie_term / (n * (n - 1)));
    // Zero variance means every value is tied: z = -inf in scipy, so p = 1.
    if (variance > 0) p = NormalSf((u - mn / 2 - 0.5) / std::sqrt(variance));
  }
  return {u1, std::clamp(p * factor, 0.0, 1.0), method};
}

EffectMagnitude ClassifyA12(double a12) {
  if (!(a12 >= 0 && a12 <= 1))
    throw InputError(fmt::format("ClassifyA12: a12 = {}: must be in [0, 1]", a12));
  // Vargha and Delaney (2000), p. 106; symmetric about 0.5.
  const double distance = std::max(a12, 1 - a12);
  if (distance < 0.56) return EffectMagnitude::kNegligible;
  if (distance < 0.64) return EffectMagnitude::kSmall;
  if (distance < 0.71) return EffectMagnitude::kMedium;
  return EffectMagnitude::kLarge;
}

EffectSize VarghaDelaneyA12(std::span<const double> x, std::span<const double> y) {
  CheckSample(x, "VarghaDelaneyA12", "x");
  CheckSample(y, "VarghaDelaneyA12", "y");
  std::vector<double> pooled(x.begin(), x.end());
  pooled.insert(pooled.end(), y.begin(), y.end());
  const std::vector<double> ranks = RankWithTies(pooled).ranks;
  double r1 = 0;
  for (std::size_t i = 0; i < x.size(); ++i) r1 += ranks[i];
  const auto n1 = static_cast<double>(x.size()), n2 = static_cast<double>(y.size());
  // Vargha and Delaney (2000) eq. (14): A = (R1 / n1 - (n1 + 1) / 2) / n2 = U1 / (n1 n2).
  const double a12 = (r1 - n1 * (n1 + 1) / 2) / (n1 * n2);
  return {a12, ClassifyA12(a12)};
}

// ---------------------------------------------------------------------------------------------

std::vector<double> HolmAdjust(std::span<const double> p_values) {
  const std::size_t m = p_values.size();
  for (std::size_t i = 0; i < m; ++i) {
    if (!(p_values[i] >= 0 && p_values[i] <= 1))
      throw InputError(
          fmt::format("HolmAdjust: p_values[{}] = {}: must be in [0, 1]", i, p_values[i]));
  }
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t i, std::size_t j) { return p_values[i] < p_values[j]; });
  std::vector<double> adjusted(m);
  double running_max = 0;
  for (std::size_t rank = 0; rank < m; ++rank) {
    const double scaled = p_values[order[rank]] * static_cast<double>(m - rank);
    running_max = std::max(running_max, scaled);
    adjusted[order[rank]] = std::min(running_max, 1.0);
  }
  return adjusted;
}

// ---------------------------------------------------------------------------------------------

FriedmanResult FriedmanTest(const Eigen::Ref<const Eigen::MatrixXd>& values) {
  const auto blocks = static_cast<int>(values.rows());
  const auto treatments = static_cast<int>(values.cols());
  if (blocks < 2)
    throw InputError(
        fmt::format("FriedmanTest: {} block(s) (rows, problems): needs at least 2", blocks));
  if (treatments < 2)
    throw InputError(fmt::format(
        "FriedmanTest: {} treatment(s) (columns, algorithms): needs at least 2", treatments));
  for (int i = 0; i < blocks; ++i) {
    for (int j = 0; j < treatments; ++j) {
      if (std::isnan(values(i, j)))
        throw InputError(fmt::format(
            "FriedmanTest: values({}, {}) is NaN: values must be numbers (+-inf is allowed)", i,
            j));
    }
  }
  const double n = blocks, k = treatments;
  std::vector<double> rank_sums(treatments, 0.0);
  std::vector<double> row(treatments);
  double ties = 0;  // sum over blocks and tie groups of t (t^2 - 1)
  for (int i = 0; i < blocks; ++i) {
    for (int j = 0; j < treatments; ++j) row[j] = values(i, j);
    const Ranking ranking = RankWithTies(row);
    for (int j = 0; j < treatments; ++j) rank_sums[j] += ranking.ranks[j];
    ties += ranking.tie_term;
  }
  FriedmanResult result{blocks, treatments};
  for (double sum : rank_sums) result.mean_ranks.push_back(sum / n);
  const double wholly_tied = k * (k * k - 1) * n;
  if (ties == wholly_tied) return result;  // every block tied: scipy's 0/0, see the header

  // scipy 1.10 _stats_py.py friedmanchisquare; Conover (1999) for the tie correction.
  const double correction = 1 - ties / wholly_tied;
  double ssbn = 0;
  for (double sum : rank_sums) ssbn += sum * sum;
  result.chi_square = (12.0 / (k * n * (k + 1)) * ssbn - 3 * n * (k + 1)) / correction;
  result.p_value = boost::math::cdf(boost::math::complement(
      boost::math::chi_squared_distribution<double>(k - 1), std::max(result.chi_square, 0.0)));

  // Iman and Davenport (1980); Demšar (2006) eq. (4). chi2 reaches N (k - 1) when every block
  // ranks the treatments alike (always so with N = 2 blocks of k = 2): F's denominator is 0 and
  // F is undefined there (NaN), not an infinitely strong result; allow for rounding.
  const double denominator = n * (k - 1) - result.chi_square;
  if (denominator <= 1e-12 * n * (k - 1)) {
    result.iman_davenport_f = std::numeric_limits<double>::quiet_NaN();
    result.iman_davenport_p_value = std::numeric_limits<double>::quiet_NaN();
  } else {
    result.iman_davenport_f = std::max((n - 1) * result.chi_square / denominator, 0.0);
    result.iman_davenport_p_value = boost::math::cdf(boost::math::complement(
        boost::math::fisher_f_distribution<double>(k - 1, (k - 1) * (n - 1)),
        result.iman_davenport_f));
  }
  return result;
}

namespace {

// q_alpha = studentized range quantile (infinite df) / sqrt(2), for k = 2..20 treatments:
// /usr/bin/python3 -c "from scipy.stats import studentized_range; import numpy as np;
//   [print(a, ', '.join('%.6f' % (studentized_range.ppf(1-a, k, np.inf)/np.sqrt(2))
//   for k in range(2,21))) for a in [0.05, 0.10]]"   (scipy 1.10.1)
// Agrees with Demšar (2006) Table 5 to its 3 decimals for k = 2..10, except k = 7 at 0.05
// (2.948320 here, 2.949 there: the table rounds up).
constexpr std::array<double, 19> kNemenyiQ05 = {1.959964, 2.343701, 2.569032, 2.727774, 2.849705,
                                                2.948320, 3.030878, 3.101730, 3.163684, 3.218654,
                                                3.268004, 3.312739, 3.353618, 3.391230, 3.426041,
                                                3.458425, 3.488685, 3.517073, 3.543799};
constexpr std::array<double, 19> kNemenyiQ10 = {1.644854, 2.052293, 2.291341, 2.459516, 2.588521,
                                                2.692732, 2.779884, 2.854606, 2.919889, 2.977768,
                                                3.029694, 3.076733, 3.119693, 3.159199, 3.195743,
                                                3.229723, 3.261461, 3.291224, 3.319233};

}  // namespace

double NemenyiCriticalDifference(int treatments, int blocks, double alpha) {
  if (treatments < 2 || treatments > 20)
    throw InputError(
        fmt::format("NemenyiCriticalDifference: treatments = {}: must be in [2, 20] (the embedded "
                    "studentized range table)",
                    treatments));
  if (blocks < 1)
    throw InputError(fmt::format("NemenyiCriticalDifference: blocks = {}: must be >= 1", blocks));
  const std::array<double, 19>* table = nullptr;
  if (alpha == 0.05) table = &kNemenyiQ05;
  if (alpha == 0.10) table = &kNemenyiQ10;
  if (table == nullptr)
    throw InputError(
        fmt::format("NemenyiCriticalDifference: alpha = {}: must be 0.05 or 0.10", alpha));
  const double k = treatments;
  return (*table)[treatments - 2] * std::sqrt(k * (k + 1) / (6.0 * blocks));
}

// ---------------------------------------------------------------------------------------------

namespace {

// The hypergeometric law of the table's a given its margins, with scipy's conventions outside
// the support (pmf 0, cdf 0 or 1), on Boost.Math, which scipy 1.10 wraps too.
class Hypergeometric {
 public:
  Hypergeometric(std::int64_t total, std::int64_t good, std::int64_t draws)
      : distribution_(static_cast<unsigned>(good), static_cast<unsigned>(draws),
                      static_cast<unsigned>(total)),
        lowest_(std::max<std::int64_t>(0, draws - (total - good))),
        highest_(std::min(good, draws)) {}

  double Pmf(std::int64_t x) const {
    if (x < lowest_ || x > highest_) return 0;
    return boost::math::pdf(distribution_, static_cast<unsigned>(x));
  }
  double Cdf(std::int64_t x) const {  // P(X <= x)
    if (x < lowest_) return 0;
    if (x >= highest_) return 1;
    return boost::math::cdf(distribution_, static_cast<unsigned>(x));
  }
  double Sf(std::int64_t x) const {  // P(X > x)
    if (x < lowest_) return 1;
    if (x >= highest_) return 0;
    return boost::math::cdf(boost::math::complement(distribution_, static_cast<unsigned>(x)));
  }

 private:
  boost::math::hypergeometric_distribution<double> distribution_;
  std::int64_t lowest_, highest_;
};

}  // namespace

FisherExactResult FisherExact(const Table2x2& table, Alternative alternative) {
  const auto [a, b, c, d] = table;
  if (a < 0 || b < 0 || c < 0 || d < 0)
    throw InputError(fmt::format(
        "FisherExact: table {{{{{}, {}}}, {{{}, {}}}}}: counts must be >= 0", a, b, c, d));
  const std::int64_t row1 = a + b, row2 = c + d, column1 = a + c, column2 = b + d;
  if (row1 == 0 || row2 == 0 || column1 == 0 || column2 == 0)
    return {std::numeric_limits<double>::quiet_NaN(), 1.0};
  const double odds_ratio =
      (b > 0 && c > 0) ? static_cast<double>(a * d) / static_cast<double>(c * b) : kInf;
  const std::int64_t total = row1 + row2;
  const Hypergeometric law(total, row1, column1);
  double p = 1;
  switch (alternative) {
    case Alternative::kLess:
      p = law.Cdf(a);
      break;
    case Alternative::kGreater:
      // P(A >= a) written as scipy does: b's lower tail with the second column drawn.
      p = Hypergeometric(total, row1, column2).Cdf(b);
      break;
    case Alternative::kTwoSided: {
      // scipy 1.10 fisher_exact: the observed tail plus the tables on the other side of the
      // mode that are no more likely, "as likely" up to a relative 1e-14.
      const auto mode = static_cast<std::int64_t>(static_cast<double>((column1 + 1) * (row1 + 1)) /
                                                  static_cast<double>(total + 2));
      const double p_exact = law.Pmf(a), p_mode = law.Pmf(mode);
      constexpr double kEpsilon = 1e-14;
      const double threshold = p_exact * (1 + kEpsilon);
      if (std::abs(p_exact - p_mode) / std::max(p_exact, p_mode) <= kEpsilon)
        return {odds_ratio, 1.0};
      if (a < mode) {
        p = law.Cdf(a);
        if (law.Pmf(column1) > threshold) break;
        // The pmf falls on [mode, column1]: find the last x with pmf(x) >= threshold.
        std::int64_t lo = mode, hi = column1;
        while (lo < hi) {
          const std::int64_t mid = lo + (hi - lo + 1) / 2;
          if (law.Pmf(mid) >= threshold)
            lo = mid;
          else
            hi = mid - 1;
        }
        p += law.Sf(lo);
      } else {
        p = law.Sf(a - 1);
        if (law.Pmf(0) > threshold) break;
        // The pmf rises on [0, mode]: find the last x with pmf(x) <= threshold.
        std::int64_t lo = 0, hi = mode;
        while (lo < hi) {
          const std::int64_t mid = lo + (hi - lo + 1) / 2;
          if (law.Pmf(mid) <= threshold)
            lo = mid;
          else
            hi = mid - 1;
        }
        p += law.Cdf(lo);
      }
      break;
    }
  }
  return {odds_ratio, std::min(p, 1.0)};
}

FisherExactResult RateDropTest(std::int64_t base_successes, std::int64_t base_trials,
                               std::int64_t new_successes, std::int64_t new_trials) {
  if (base_successes < 0 || base_successes > base_trials)
    throw InputError(
        fmt::format("RateDropTest: base successes = {} of {} trials: must be in "
                    "[0, trials]",
                    base_successes, base_trials));
  if (new_successes < 0 || new_successes > new_trials)
    throw InputError(
        fmt::format("RateDropTest: new successes = {} of {} trials: must be in "
                    "[0, trials]",
                    new_successes, new_trials));
  return FisherExact(
      {base_successes, base_trials - base_successes, new_successes, new_trials - new_successes},
      Alternative::kGreater);
}

}  // namespace trajbench
