// Golden values from scipy 1.10.1 / numpy 1.24.2 at /usr/bin/python3 (Debian 12), each with the
// command that printed it. Shorthand in the commands: `from scipy.stats import *` and
// `import numpy as np` are assumed (write them first to rerun one).
#include "trajbench/results/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "tests/support/test_support.h"
#include "trajbench/core/error.h"

namespace trajbench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();

// Relative tolerance: the algorithms are scipy's, so they agree to a few ulps.
constexpr double kRelative = 1e-12;

void ExpectNear(double actual, double expected, double relative = kRelative) {
  EXPECT_NEAR(actual, expected, relative * std::abs(expected)) << "expected " << expected;
}

// Runs `f`, expects an InputError whose message contains `fragment`.
template <typename F>
void ExpectInputError(F f, const std::string& fragment) {
  try {
    f();
    ADD_FAILURE() << "no InputError; expected one mentioning '" << fragment << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

// U, the method and the p-values (two-sided, less, greater) of MannWhitneyU(x, y), against
// scipy's (the command beside each call).
struct PValues {
  double two_sided, less, greater;
};
void ExpectMannWhitney(const std::vector<double>& x, const std::vector<double>& y, double u,
                       MannWhitneyMethod method, const PValues& p) {
  const MannWhitneyResult two = MannWhitneyU(x, y);
  EXPECT_EQ(two.u, u);
  EXPECT_EQ(two.method, method);
  ExpectNear(two.p_value, p.two_sided);
  ExpectNear(MannWhitneyU(x, y, Alternative::kLess).p_value, p.less);
  ExpectNear(MannWhitneyU(x, y, Alternative::kGreater).p_value, p.greater);
}

// ---------------------------------------------------------------------------------------------
// Descriptive statistics

TEST(Describe, MatchesNumpy) {
  // v=[3.5, 1.25, 9.0, 4.75, 2.0, 7.5, 6.0, 0.125]; print(np.mean(v), np.std(v, ddof=1),
  //   np.quantile(v, [0.25, 0.5, 0.75]))
  // 4.265625 3.118520067390025 [1.8125 4.125 6.375]
  const std::vector<double> v = {3.5, 1.25, 9.0, 4.75, 2.0, 7.5, 6.0, 0.125};
  const Descriptive d = Describe(v);
  EXPECT_EQ(d.n, 8);
  ExpectNear(d.mean, 4.265625);
  ExpectNear(d.stddev, 3.118520067390025);
  EXPECT_EQ(d.q1, 1.8125);
  EXPECT_EQ(d.median, 4.125);
  EXPECT_EQ(d.q3, 6.375);
  EXPECT_EQ(d.min, 0.125);
  EXPECT_EQ(d.max, 9.0);
}

TEST(Describe, OneValue) {
  const Descriptive d = Describe(std::vector<double>{2.5});
  EXPECT_EQ(d.n, 1);
  EXPECT_EQ(d.mean, 2.5);
  EXPECT_EQ(d.stddev, 0);  // numpy gives NaN for ddof=1 with one value; 0 is more useful here
  EXPECT_EQ(d.q1, 2.5);
  EXPECT_EQ(d.median, 2.5);
  EXPECT_EQ(d.q3, 2.5);
}

TEST(Describe, InfinityIsTheWorstValue) {
  // numpy gives NaN for every quantile of [1, 2, inf] (inf * 0 in its interpolation); we give
  // the limit. Mean and standard deviation are numpy's: inf and NaN.
  const Descriptive d = Describe(std::vector<double>{2, kInf, 1});
  EXPECT_EQ(d.mean, kInf);
  EXPECT_TRUE(std::isnan(d.stddev));
  EXPECT_EQ(d.q1, 1.5);
  EXPECT_EQ(d.median, 2);
  EXPECT_EQ(d.q3, kInf);
  EXPECT_EQ(d.max, kInf);
  // np.median([1, 2, 3, inf]) -> 2.5
  EXPECT_EQ(Describe(std::vector<double>{1, 2, 3, kInf}).median, 2.5);
  EXPECT_EQ(Describe(std::vector<double>{1, kInf, kInf}).median, kInf);
}

TEST(Describe, RefusesEmptyAndNaN) {
  ExpectInputError([] { Describe(std::vector<double>{}); }, "Describe: values is empty");
  ExpectInputError([] { Describe(std::vector<double>{1, kNaN}); }, "values[1] is NaN");
}

TEST(Quantile, MatchesNumpyLinear) {
  // print(np.quantile([0.3, 2.7, 1.1, 5.9, 4.4, 3.3, 8.2, 6.5, 7.1, 0.9], [0.1, 0.33, 0.9, 0.99]))
  // [0.8400000000000001, 2.6520000000000006, 7.209999999999999, 8.100999999999999]
  const std::vector<double> v = {0.3, 2.7, 1.1, 5.9, 4.4, 3.3, 8.2, 6.5, 7.1, 0.9};
  EXPECT_EQ(Quantile(v, 0.1), 0.8400000000000001);  // numpy's formula, so bit for bit
  EXPECT_EQ(Quantile(v, 0.33), 2.6520000000000006);
  EXPECT_EQ(Quantile(v, 0.9), 7.209999999999999);
  EXPECT_EQ(Quantile(v, 0.99), 8.100999999999999);
  EXPECT_EQ(Quantile(v, 0), 0.3);
  EXPECT_EQ(Quantile(v, 1), 8.2);
  ExpectInputError([&] { Quantile(v, 1.5); }, "q = 1.5: must be in [0, 1]");
}

TEST(Quantiles, AreQuantileOfEachFromOneSort) {
  const std::vector<double> v = {0.3, 2.7, 1.1, 5.9, 4.4, 3.3, 8.2, 6.5, 7.1, 0.9, kInf};
  const std::vector<double> qs = {0.1, 0.33, 0.9, 0.99, 0, 1, 0.5};
  const std::vector<double> quantiles = Quantiles(v, qs);
  ASSERT_EQ(quantiles.size(), qs.size());
  for (std::size_t i = 0; i < qs.size(); ++i) EXPECT_EQ(quantiles[i], Quantile(v, qs[i])) << i;
  EXPECT_EQ(quantiles[3], kInf);
  ExpectInputError(
      [&] {
        Quantiles(v, std::vector<double>{0.5, -1});
      },
      "q = -1: must be in [0, 1]");
  ExpectInputError([] { Quantiles(std::vector<double>{}, std::vector<double>{0.5}); },
                   "Quantiles: values is empty");
}

TEST(AverageRanks, MatchesScipyRankdata) {
  // print(rankdata([3, 1, 4, 1, 5, 9, 2, 6, 5, 3, 5, np.inf]))
  // [4.5 1.5 6. 1.5 8. 11. 3. 10. 8. 4.5 8. 12.]
  const std::vector<double> expected = {4.5, 1.5, 6, 1.5, 8, 11, 3, 10, 8, 4.5, 8, 12};
  EXPECT_EQ(AverageRanks(std::vector<double>{3, 1, 4, 1, 5, 9, 2, 6, 5, 3, 5, kInf}), expected);
  EXPECT_EQ(AverageRanks(std::vector<double>{-kInf, 0, kInf, kInf}),
            (std::vector<double>{1, 2, 3.5, 3.5}));
}

// ---------------------------------------------------------------------------------------------
// Mann-Whitney U

TEST(MannWhitneyU, ExactSmallSamples) {
  // x=[19,22,16,29,24]; y=[20,11,17,12]
  // [print(mannwhitneyu(x, y, alternative=a)) for a in ['two-sided', 'less', 'greater']]
  // U 17.0, p 0.1111111111111111 / 0.9682539682539684 / 0.05555555555555555
  const std::vector<double> x = {19, 22, 16, 29, 24}, y = {20, 11, 17, 12};
  ExpectMannWhitney(x, y, 17, MannWhitneyMethod::kExact,
                    {0.1111111111111111, 0.9682539682539684, 0.05555555555555555});
}

TEST(MannWhitneyU, ExactWhenOneSampleHasEightOrFewer) {
  // x=[i*0.5 for i in range(8)]; y=[i*0.37+0.01 for i in range(40)]  (no ties)
  // [print(mannwhitneyu(x, y, alternative=a)) for a in ['two-sided', 'less', 'greater']]
  // U 42.0, p 0.0005115741742245111 / 0.00025578708711225556 / 0.9997772009430608
  std::vector<double> x, y;
  for (int i = 0; i < 8; ++i) x.push_back(i * 0.5);
  for (int i = 0; i < 40; ++i) y.push_back(i * 0.37 + 0.01);
  ExpectMannWhitney(x, y, 42, MannWhitneyMethod::kExact,
                    {0.0005115741742245111, 0.00025578708711225556, 0.9997772009430608});
  // Swapping the samples mirrors U and the one-sided alternatives.
  EXPECT_EQ(MannWhitneyU(y, x).u, 8 * 40 - 42);
  ExpectNear(MannWhitneyU(y, x, Alternative::kGreater).p_value, 0.00025578708711225556);

  // x=[i*1.5 for i in range(6)]; y=[i*0.071+2.003 for i in range(200)]  (no ties)
  // U 186.0, p 0.0022798814618298735 / 0.0011399407309149367 / 0.9988943747494199
  x.clear();
  y.clear();
  for (int i = 0; i < 6; ++i) x.push_back(i * 1.5);
  for (int i = 0; i < 200; ++i) y.push_back(i * 0.071 + 2.003);
  EXPECT_EQ(MannWhitneyU(x, y).u, 186);
  ExpectNear(MannWhitneyU(x, y).p_value, 0.0022798814618298735);
  ExpectNear(MannWhitneyU(x, y, Alternative::kLess).p_value, 0.0011399407309149367);
  ExpectNear(MannWhitneyU(x, y, Alternative::kGreater).p_value, 0.9988943747494199);
}

TEST(MannWhitneyU, NineAndNineIsAsymptotic) {
  // scipy's rule: asymptotic once both samples exceed 8 values.
  // x=[i*1.1 for i in range(9)]; y=[i*0.9+0.05 for i in range(9)]  (no ties)
  // print(mannwhitneyu(x, y), mannwhitneyu(x, y, method='exact'))
  // U 47.0, p 0.5962416305866567; exact p 0.6048128342245989
  std::vector<double> x, y;
  for (int i = 0; i < 9; ++i) x.push_back(i * 1.1), y.push_back(i * 0.9 + 0.05);
  const MannWhitneyResult r = MannWhitneyU(x, y);
  EXPECT_EQ(r.u, 47);
  EXPECT_EQ(r.method, MannWhitneyMethod::kAsymptotic);
  ExpectNear(r.p_value, 0.5962416305866567);
  ExpectNear(MannWhitneyU(x, y, Alternative::kTwoSided, MannWhitneyMethod::kExact).p_value,
             0.6048128342245989);
  x.pop_back();  // 8 and 9: exact
  EXPECT_EQ(MannWhitneyU(x, y).method, MannWhitneyMethod::kExact);
}

TEST(MannWhitneyU, TiesUseTheNormalApproximation) {
  // x=[1,2,2,3,4]; y=[2,3,3,5,6,7]
  // [print(mannwhitneyu(x, y, alternative=a)) for a in ['two-sided', 'less', 'greater']]
  // U 6.0, p 0.11390314458853068 / 0.05695157229426534 / 0.9613756091726351
  const std::vector<double> x = {1, 2, 2, 3, 4}, y = {2, 3, 3, 5, 6, 7};
  ExpectMannWhitney(x, y, 6, MannWhitneyMethod::kAsymptotic,
                    {0.11390314458853068, 0.05695157229426534, 0.9613756091726351});
}

TEST(MannWhitneyU, LargeSamplesUseTheNormalApproximation) {
  // x=[(i*37%101)/10 for i in range(30)]; y=[(i*53%103)/10+1 for i in range(25)]  (no ties)
  // [print(mannwhitneyu(x, y, alternative=a)) for a in ['two-sided', 'less', 'greater']]
  // U 343.0, p 0.594349797468928 / 0.297174898734464 / 0.7086514534097603
  std::vector<double> x, y;
  for (int i = 0; i < 30; ++i) x.push_back((i * 37 % 101) / 10.0);
  for (int i = 0; i < 25; ++i) y.push_back((i * 53 % 103) / 10.0 + 1);
  ExpectMannWhitney(x, y, 343, MannWhitneyMethod::kAsymptotic,
                    {0.594349797468928, 0.297174898734464, 0.7086514534097603});
}

TEST(MannWhitneyU, ForcedMethods) {
  // print(mannwhitneyu([1,2,2,3,4], [2,3,3,5,6,7], method='exact'))  -> U 6.0, p
  // 0.12554112554112554 print(mannwhitneyu([19,22,16,29,24], [20,11,17,12], method='asymptotic',
  // alternative='less'))
  //   -> U 17.0, p 0.9669037101389033
  const MannWhitneyResult exact =
      MannWhitneyU(std::vector<double>{1, 2, 2, 3, 4}, std::vector<double>{2, 3, 3, 5, 6, 7},
                   Alternative::kTwoSided, MannWhitneyMethod::kExact);
  EXPECT_EQ(exact.method, MannWhitneyMethod::kExact);
  ExpectNear(exact.p_value, 0.12554112554112554);
  const MannWhitneyResult asymptotic =
      MannWhitneyU(std::vector<double>{19, 22, 16, 29, 24}, std::vector<double>{20, 11, 17, 12},
                   Alternative::kLess, MannWhitneyMethod::kAsymptotic);
  EXPECT_EQ(asymptotic.method, MannWhitneyMethod::kAsymptotic);
  ExpectNear(asymptotic.p_value, 0.9669037101389033);
}

TEST(MannWhitneyU, EdgeCases) {
  // print(mannwhitneyu([1], [2]), mannwhitneyu([1], [2], alternative='less'))
  //   -> U 0.0 p 1.0; U 0.0 p 0.5
  const std::vector<double> one = {1}, two = {2};
  EXPECT_EQ(MannWhitneyU(one, two).u, 0);
  EXPECT_EQ(MannWhitneyU(one, two).p_value, 1);
  ExpectNear(MannWhitneyU(one, two, Alternative::kLess).p_value, 0.5);
  EXPECT_EQ(MannWhitneyU(one, two, Alternative::kGreater).p_value, 1);

  // All values equal: print(mannwhitneyu([3,3,3], [3,3]))  -> U 3.0, p 1.0
  const std::vector<double> threes = {3, 3, 3}, more_threes = {3, 3};
  for (Alternative a : {Alternative::kTwoSided, Alternative::kLess, Alternative::kGreater}) {
    const MannWhitneyResult r = MannWhitneyU(threes, more_threes, a);
    EXPECT_EQ(r.u, 3);
    EXPECT_EQ(r.p_value, 1) << ToString(a);
  }
  EXPECT_EQ(MannWhitneyU(one, one).p_value, 1);

  // +inf is a value like any other (ties with itself):
  // print(mannwhitneyu([1,2,np.inf], [3,np.inf,np.inf]),
  //       mannwhitneyu([1,2,np.inf], [3,np.inf,np.inf], alternative='less'))
  //   -> U 2.0, p 0.3536785173184648; p 0.1768392586592324
  const std::vector<double> x = {1, 2, kInf}, y = {3, kInf, kInf};
  EXPECT_EQ(MannWhitneyU(x, y).u, 2);
  ExpectNear(MannWhitneyU(x, y).p_value, 0.3536785173184648);
  ExpectNear(MannWhitneyU(x, y, Alternative::kLess).p_value, 0.1768392586592324);

  ExpectInputError([&] { MannWhitneyU(std::vector<double>{}, y); }, "MannWhitneyU: x is empty");
  ExpectInputError([&] { MannWhitneyU(x, std::vector<double>{kNaN}); }, "y[0] is NaN");
}

TEST(Alternative, StringsRoundTrip) {
  test_support::ExpectNames<Alternative>({{Alternative::kTwoSided, "two-sided"},
                                          {Alternative::kLess, "less"},
                                          {Alternative::kGreater, "greater"}},
                                         AlternativeFromString);
  test_support::ExpectNames<MannWhitneyMethod>({{MannWhitneyMethod::kAuto, "auto"},
                                                {MannWhitneyMethod::kExact, "exact"},
                                                {MannWhitneyMethod::kAsymptotic, "asymptotic"}},
                                               MannWhitneyMethodFromString);
  test_support::ExpectNames<EffectMagnitude>({{EffectMagnitude::kNegligible, "negligible"},
                                              {EffectMagnitude::kSmall, "small"},
                                              {EffectMagnitude::kMedium, "medium"},
                                              {EffectMagnitude::kLarge, "large"}},
                                             EffectMagnitudeFromString);
  ExpectInputError([] { AlternativeFromString("two_sided"); }, "two-sided, less, greater");
}

// ---------------------------------------------------------------------------------------------
// Vargha-Delaney A12

TEST(VarghaDelaneyA12, IsUOverTheNumberOfPairs) {
  // A12 = P(X > Y) + P(X = Y) / 2:
  // x=[1,2,2,3,4]; y=[2,3,3,5,6,7]; print(mannwhitneyu(x, y).statistic / 30,
  //   sum((a > b) + 0.5 * (a == b) for a in x for b in y) / 30)   -> 0.2 0.2
  const std::vector<double> x = {1, 2, 2, 3, 4}, y = {2, 3, 3, 5, 6, 7};
  const EffectSize xy = VarghaDelaneyA12(x, y);
  ExpectNear(xy.a12, 0.2);
  EXPECT_EQ(xy.magnitude, EffectMagnitude::kLarge);  // max(0.2, 0.8) >= 0.71
  ExpectNear(VarghaDelaneyA12(y, x).a12, 0.8);       // y's costs are higher: y is worse

  // x=[19,22,16,29,24]; y=[20,11,17,12]; print(mannwhitneyu(x, y).statistic / 20)  -> 0.85
  ExpectNear(
      VarghaDelaneyA12(std::vector<double>{19, 22, 16, 29, 24}, std::vector<double>{20, 11, 17, 12})
          .a12,
      0.85);
  // Ties and inf: [1,2,inf] vs [3,inf,inf]: U 2.0 / 9
  ExpectNear(
      VarghaDelaneyA12(std::vector<double>{1, 2, kInf}, std::vector<double>{3, kInf, kInf}).a12,
      2.0 / 9);
  const std::vector<double> same = {5, 5};
  EXPECT_EQ(VarghaDelaneyA12(same, same).a12, 0.5);
  EXPECT_EQ(VarghaDelaneyA12(same, same).magnitude, EffectMagnitude::kNegligible);
  ExpectInputError([&] { VarghaDelaneyA12(same, std::vector<double>{}); }, "y is empty");
}

TEST(VarghaDelaneyA12, MagnitudeThresholds) {
  EXPECT_EQ(ClassifyA12(0.5), EffectMagnitude::kNegligible);
  EXPECT_EQ(ClassifyA12(0.5599), EffectMagnitude::kNegligible);
  EXPECT_EQ(ClassifyA12(0.56), EffectMagnitude::kSmall);
  EXPECT_EQ(ClassifyA12(0.6399), EffectMagnitude::kSmall);
  EXPECT_EQ(ClassifyA12(0.64), EffectMagnitude::kMedium);
  EXPECT_EQ(ClassifyA12(0.7099), EffectMagnitude::kMedium);
  EXPECT_EQ(ClassifyA12(0.71), EffectMagnitude::kLarge);
  EXPECT_EQ(ClassifyA12(1.0), EffectMagnitude::kLarge);
  EXPECT_EQ(ClassifyA12(0.3), EffectMagnitude::kMedium);  // symmetric: 1 - 0.3 = 0.7
  EXPECT_EQ(ClassifyA12(0.0), EffectMagnitude::kLarge);
  ExpectInputError([] { ClassifyA12(1.2); }, "a12 = 1.2");
}

// ---------------------------------------------------------------------------------------------
// Holm

TEST(HolmAdjust, MatchesStatsmodels) {
  // statsmodels' multipletests(p, method='holm') algorithm (statsmodels is not installed):
  // p=np.array([0.01, 0.04, 0.03, 0.005, 0.5, 0.03]); o=np.argsort(p); a=np.empty_like(p);
  // a[o]=np.minimum(np.maximum.accumulate(p[o]*np.arange(len(p),0,-1)),1); print(a.tolist())
  // [0.05, 0.12, 0.12, 0.03, 0.5, 0.12]
  const std::vector<double> adjusted =
      HolmAdjust(std::vector<double>{0.01, 0.04, 0.03, 0.005, 0.5, 0.03});
  const std::vector<double> expected = {0.05, 0.12, 0.12, 0.03, 0.5, 0.12};
  ASSERT_EQ(adjusted.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) ExpectNear(adjusted[i], expected[i]);
  // The same with p=np.array([0.2, 0.9, 0.6])  ->  [0.6000000000000001, 1.0, 1.0] (capped)
  EXPECT_EQ(HolmAdjust(std::vector<double>{0.2, 0.9, 0.6}),
            (std::vector<double>{0.6000000000000001, 1.0, 1.0}));
  EXPECT_EQ(HolmAdjust(std::vector<double>{0.04}), (std::vector<double>{0.04}));
  EXPECT_TRUE(HolmAdjust(std::vector<double>{}).empty());
  ExpectInputError([] { HolmAdjust(std::vector<double>{0.1, kNaN}); }, "p_values[1] = nan");
  ExpectInputError([] { HolmAdjust(std::vector<double>{1.5}); }, "must be in [0, 1]");
}

// ---------------------------------------------------------------------------------------------
// Friedman, Iman-Davenport, Nemenyi

// Iman-Davenport's golden values use, after friedmanchisquare: c, p = friedmanchisquare(*M.T);
// N, k = M.shape; F = (N-1)*c/(N*(k-1)-c); print(c, p, F, f.sf(F, k-1, (k-1)*(N-1)),
// np.apply_along_axis(rankdata, 1, M).mean(axis=0))

TEST(FriedmanTest, WithTies) {
  // M=np.array([[1,2,3,4],[2,1,3,3],[1.5,1.5,2.5,4],[3,1,2,5],[1,3,2,4],[2,2,2,1]]), then the
  // commands above: 6.333333333333337 0.09647232237962768 2.714285714285716 0.08182021884133157
  // [1.9166666666666667, 1.9166666666666667, 2.75, 3.4166666666666665]
  Eigen::MatrixXd m(6, 4);
  m << 1, 2, 3, 4, 2, 1, 3, 3, 1.5, 1.5, 2.5, 4, 3, 1, 2, 5, 1, 3, 2, 4, 2, 2, 2, 1;
  const FriedmanResult r = FriedmanTest(m);
  EXPECT_EQ(r.blocks, 6);
  EXPECT_EQ(r.treatments, 4);
  ExpectNear(r.chi_square, 6.333333333333337);
  ExpectNear(r.p_value, 0.09647232237962768);
  ExpectNear(r.iman_davenport_f, 2.714285714285716);
  ExpectNear(r.iman_davenport_p_value, 0.08182021884133157);
  const std::vector<double> ranks = {1.9166666666666667, 1.9166666666666667, 2.75,
                                     3.4166666666666665};
  ASSERT_EQ(r.mean_ranks.size(), 4u);
  for (int j = 0; j < 4; ++j) ExpectNear(r.mean_ranks[j], ranks[j]);
}

TEST(FriedmanTest, WithoutTiesAndWithInfinity) {
  // M=[[(i*13+j*7)%17+j*0.1 for j in range(3)] for i in range(10)]; M[3][2]=np.inf;
  // M=np.array(M), then the commands above:
  // 0.8000000000000114 0.6703200460356356 0.37500000000000555 0.6925339958244765 [2.0, 1.8, 2.2]
  Eigen::MatrixXd m(10, 3);
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = (i * 13 + j * 7) % 17 + j * 0.1;
  m(3, 2) = kInf;
  const FriedmanResult r = FriedmanTest(m);
  // The statistic is a small difference of large terms (12/(kN(k+1)) ssbn - 3N(k+1)), so the
  // last digits depend on rounding order; 1e-12 of 0.8 is still far below any decision.
  EXPECT_NEAR(r.chi_square, 0.8000000000000114, 1e-12);
  EXPECT_NEAR(r.p_value, 0.6703200460356356, 1e-12);
  EXPECT_NEAR(r.iman_davenport_f, 0.37500000000000555, 1e-12);
  EXPECT_NEAR(r.iman_davenport_p_value, 0.6925339958244765, 1e-12);
  EXPECT_EQ(r.mean_ranks, (std::vector<double>{2.0, 1.8, 2.2}));
}

TEST(FriedmanTest, TwoTreatments) {
  // scipy refuses k = 2; the same formula by hand: M=np.array([[1,2],[3,1],[1,4],[2,5],[7,6]]);
  // R=np.apply_along_axis(rankdata,1,M).sum(axis=0); N,k=M.shape; c=12/(k*N*(k+1))*(R**2).sum()
  //   - 3*N*(k+1); print(c, chi2.sf(c, 1), (N-1)*c/(N*(k-1)-c), f.sf((N-1)*c/(N*(k-1)-c), 1, 4))
  // 0.20000000000000284 0.6547208460185746 0.16666666666666913 0.7039999999999982 [1.4 1.6]
  Eigen::MatrixXd m(5, 2);
  m << 1, 2, 3, 1, 1, 4, 2, 5, 7, 6;
  const FriedmanResult r = FriedmanTest(m);
  EXPECT_NEAR(r.chi_square, 0.2, 1e-12);
  EXPECT_NEAR(r.p_value, 0.6547208460185746, 1e-12);
  EXPECT_NEAR(r.iman_davenport_f, 1.0 / 6, 1e-12);
  EXPECT_NEAR(r.iman_davenport_p_value, 0.7039999999999982, 1e-12);
  EXPECT_EQ(r.mean_ranks, (std::vector<double>{1.4, 1.6}));
}

TEST(FriedmanTest, PerfectAgreementAndAllTied) {
  // Every block ranks alike: print(friedmanchisquare([1,2,3],[2,3,4],[3,4,5],[4,5,6]))
  //   -> statistic 9.0 = N (k - 1), p 0.02929088653488826; Iman-Davenport F = 9*2/0: undefined
  Eigen::MatrixXd alike(3, 4);
  alike << 1, 2, 3, 4, 2, 3, 4, 5, 3, 4, 5, 6;
  const FriedmanResult r = FriedmanTest(alike);
  ExpectNear(r.chi_square, 9.0);
  ExpectNear(r.p_value, 0.02929088653488826);
  EXPECT_TRUE(std::isnan(r.iman_davenport_f));
  EXPECT_TRUE(std::isnan(r.iman_davenport_p_value));
  EXPECT_EQ(r.mean_ranks, (std::vector<double>{1, 2, 3, 4}));

  // Every block wholly tied: scipy gives NaN (0/0); we say "no difference".
  const FriedmanResult tied = FriedmanTest(Eigen::MatrixXd::Constant(4, 3, 2.0));
  EXPECT_EQ(tied.chi_square, 0);
  EXPECT_EQ(tied.p_value, 1);
  EXPECT_EQ(tied.iman_davenport_f, 0);
  EXPECT_EQ(tied.iman_davenport_p_value, 1);
  EXPECT_EQ(tied.mean_ranks, (std::vector<double>{2, 2, 2}));
}

TEST(FriedmanTest, RefusesBadInput) {
  ExpectInputError([] { FriedmanTest(Eigen::MatrixXd::Zero(1, 3)); }, "1 block(s)");
  ExpectInputError([] { FriedmanTest(Eigen::MatrixXd::Zero(3, 1)); }, "1 treatment(s)");
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(3, 3);
  m(2, 1) = kNaN;
  ExpectInputError([&] { FriedmanTest(m); }, "values(2, 1) is NaN");
}

TEST(NemenyiCriticalDifference, DemsarExample) {
  // Demšar (2006), section 3.2.2: k = 4 classifiers, N = 14 data sets, CD = 1.25 at 0.05
  // (q = 2.569) and 1.12 at 0.10 (q = 2.291).
  EXPECT_NEAR(NemenyiCriticalDifference(4, 14), 1.25, 0.005);
  EXPECT_NEAR(NemenyiCriticalDifference(4, 14, 0.10), 1.12, 0.005);
  // print(studentized_range.ppf(0.95, 4, np.inf) / np.sqrt(2) * np.sqrt(4*5/(6*14)))
  //   -> 1.2535591471176057 (the table holds q to 6 decimals)
  EXPECT_NEAR(NemenyiCriticalDifference(4, 14), 1.2535591471176057, 1e-6);
}

TEST(NemenyiCriticalDifference, TableAgainstScipyAndDemsar) {
  // k = 2: q is the normal quantile, print(norm.ppf(0.975), norm.ppf(0.95))
  //   -> 1.959963984540054 1.6448536269514722
  EXPECT_NEAR(NemenyiCriticalDifference(2, 3) / std::sqrt(1.0 / 3), 1.959963984540054, 1e-6);
  EXPECT_NEAR(NemenyiCriticalDifference(2, 3, 0.10) / std::sqrt(1.0 / 3), 1.6448536269514722, 1e-6);
  // Demšar (2006) Table 5(a), k = 2..10 at alpha 0.05 (3 decimals; k = 7 reads 2.949 there,
  // scipy's quantile 2.948320 rounds to 2.948).
  const std::vector<double> demsar = {1.960, 2.344, 2.569, 2.728, 2.850,
                                      2.949, 3.031, 3.102, 3.164};
  for (int k = 2; k <= 10; ++k) {
    const double q = NemenyiCriticalDifference(k, 6) / std::sqrt(k * (k + 1) / 36.0);
    EXPECT_NEAR(q, demsar[k - 2], k == 7 ? 0.0011 : 0.0005) << "k = " << k;
  }
  // print(studentized_range.ppf(0.95, 20, np.inf) / np.sqrt(2))  -> 3.5437991315177815
  EXPECT_NEAR(NemenyiCriticalDifference(20, 6) / std::sqrt(20 * 21 / 36.0), 3.5437991315177815,
              1e-6);
  ExpectInputError([] { NemenyiCriticalDifference(21, 5); }, "treatments = 21: must be in [2, 20]");
  ExpectInputError([] { NemenyiCriticalDifference(1, 5); }, "treatments = 1");
  ExpectInputError([] { NemenyiCriticalDifference(3, 0); }, "blocks = 0");
  ExpectInputError([] { NemenyiCriticalDifference(3, 5, 0.01); }, "alpha = 0.01");
}

// ---------------------------------------------------------------------------------------------
// Fisher's exact test

struct FisherCase {
  Table2x2 table;
  double odds_ratio, two_sided, less, greater;
};

TEST(FisherExact, MatchesScipy) {
  // for t in [[[8,2],[1,5]], [[1,9],[11,3]], [[2,8],[8,2]], [[100,200],[150,120]], [[3,1],[1,3]],
  //           [[10,0],[5,5]]]:
  //     print(t, [fisher_exact(t, alternative=a) for a in ['two-sided', 'less', 'greater']])
  // [[2,8],[8,2]] is symmetric: the far tail has the same probabilities as the observed one, so
  // it counts only thanks to scipy's 1e-14 relative tolerance.
  const std::vector<FisherCase> cases = {
      {{8, 2, 1, 5}, 20.0, 0.034965034965034975, 0.9991258741258742, 0.024475524475524483},
      {{1, 9, 11, 3},
       0.030303030303030304,
       0.0027594561852200836,
       0.0013797280926100418,
       0.9999663480953022},
      {{2, 8, 8, 2}, 0.0625, 0.023014137565221155, 0.011507068782610578, 0.9994533330446643},
      {{100, 200, 150, 120}, 0.4, 9.654218494855555e-08, 6.774818945025899e-08, 0.9999999736951672},
      {{3, 1, 1, 3}, 9.0, 0.48571428571428565, 0.9857142857142858, 0.24285714285714283},
      {{10, 0, 5, 5}, kInf, 0.032507739938080496, 1.0, 0.016253869969040248},
  };
  for (const FisherCase& c : cases) {
    SCOPED_TRACE(testing::Message() << "table " << c.table.a << " " << c.table.b << " " << c.table.c
                                    << " " << c.table.d);
    const FisherExactResult two = FisherExact(c.table);
    if (std::isinf(c.odds_ratio)) {
      EXPECT_EQ(two.odds_ratio, kInf);
    } else {
      ExpectNear(two.odds_ratio, c.odds_ratio);
    }
    // Boost.Math, as scipy's, but Boost's default policy evaluates in long double where scipy
    // asks for double: a few ulps apart, well inside 1e-12.
    ExpectNear(two.p_value, c.two_sided);
    ExpectNear(FisherExact(c.table, Alternative::kLess).p_value, c.less);
    ExpectNear(FisherExact(c.table, Alternative::kGreater).p_value, c.greater);
  }
}

TEST(FisherExact, EdgeCases) {
  // print(fisher_exact([[0,10],[0,7]]))  -> statistic nan, pvalue 1.0 (an empty column)
  const FisherExactResult empty_column = FisherExact({0, 10, 0, 7});
  EXPECT_TRUE(std::isnan(empty_column.odds_ratio));
  EXPECT_EQ(empty_column.p_value, 1);
  EXPECT_EQ(FisherExact({0, 10, 0, 7}, Alternative::kGreater).p_value, 1);
  // The observed table is the mode: p = 1.  print(fisher_exact([[5,5],[5,5]]))  -> pvalue 1.0
  EXPECT_EQ(FisherExact({5, 5, 5, 5}).p_value, 1);
  ExpectInputError([] { FisherExact({1, -1, 2, 3}); }, "counts must be >= 0");
}

TEST(RateDropTest, OneSidedFisherOnSuccessesAndFailures) {
  // BASE 10/10 feasible, NEW 5/10: print(fisher_exact([[10,0],[5,5]], alternative='greater'))
  //   -> 0.016253869969040248
  ExpectNear(RateDropTest(10, 10, 5, 10).p_value, 0.016253869969040248);
  // A rise is no drop: print(fisher_exact([[5,5],[10,0]], alternative='greater'))  -> pvalue 1.0
  EXPECT_EQ(RateDropTest(5, 10, 10, 10).p_value, 1.0);
  // print(fisher_exact([[8,2],[1,5]], alternative='greater'))  -> 0.024475524475524483
  ExpectNear(RateDropTest(8, 10, 1, 6).p_value, 0.024475524475524483);
  ExpectInputError([] { RateDropTest(11, 10, 5, 10); }, "base successes = 11 of 10 trials");
  ExpectInputError([] { RateDropTest(1, 10, -1, 10); }, "new successes = -1");
}

}  // namespace
}  // namespace trajbench
