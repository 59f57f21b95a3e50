#include "trajbench/results/success.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "trajbench/core/error.h"
#include "trial_fixture.h"

namespace trajbench {
namespace {

ResultFolder FolderWithValues(const std::string& problem, std::vector<double> values) {
  ResultFolder folder;
  folder.problems = {problem};
  folder.algorithms = {"A"};
  for (std::size_t t = 0; t < values.size(); ++t) {
    folder.trials.push_back(fixture::MakeTrial(problem, "A", static_cast<int>(t), values[t]));
  }
  return folder;
}

ReferenceInfo Bracket(double lb, double ub) {
  ReferenceInfo r;
  r.lb = lb;
  r.ub = ub;
  r.gap = (ub - lb) / ub;
  r.certified = true;
  r.source = "problems/references/p.json";
  return r;
}

TEST(ReferenceOf, PrefersTheBracketThenTheBestKnownValueThenTheBestFound) {
  ResultFolder folder = FolderWithValues("p", {5.0, 4.0, 6.0});
  ProblemReference r = ReferenceOf(folder, "p");
  EXPECT_EQ(r.source, ReferenceSource::kBestFound);
  EXPECT_EQ(r.value, 4.0);
  EXPECT_FALSE(r.bracket.has_value());

  folder.best_known["p"] = 3.5;
  r = ReferenceOf(folder, "p");
  EXPECT_EQ(r.source, ReferenceSource::kBestKnown);
  EXPECT_EQ(r.value, 3.5);

  folder.info.problem_info["p"].reference = Bracket(3.0, 3.25);
  r = ReferenceOf(folder, "p");
  EXPECT_EQ(r.source, ReferenceSource::kReference);
  EXPECT_EQ(r.value, 3.25);
  ASSERT_TRUE(r.bracket.has_value());
  EXPECT_EQ(r.bracket->lb, 3.0);
  EXPECT_EQ(ToString(r.source), "reference");
}

TEST(ReferenceOf, OverTwoFoldersTakesTheFirstBracketAndTheBestOfAllTrials) {
  ResultFolder base = FolderWithValues("p", {5.0});
  ResultFolder candidate = FolderWithValues("p", {2.0});
  const ResultFolder* both[] = {&base, &candidate};
  EXPECT_EQ(ReferenceOf(both, "p").value, 2.0);  // best found over both
  candidate.best_known["p"] = 1.0;
  EXPECT_EQ(ReferenceOf(both, "p").value, 1.0);
  candidate.info.problem_info["p"].reference = Bracket(0.5, 0.75);
  base.best_known["p"] = 1.5;  // a bracket in either folder beats a best-known value
  EXPECT_EQ(ReferenceOf(both, "p").value, 0.75);
  base.info.problem_info["p"].reference = Bracket(0.5, 0.8);
  EXPECT_EQ(ReferenceOf(both, "p").value, 0.8);  // BASE's first
  // A problem no folder has a trial of: +inf.
  EXPECT_TRUE(std::isinf(ReferenceOf(both, "q").value));
}

TEST(ProblemReference, GapIsRelativeToTheReferenceValue) {
  ProblemReference r;
  EXPECT_TRUE(std::isnan(r.GapOf(1.0)));  // no bracket
  r.bracket = Bracket(150.0, 160.0);
  r.value = 160.0;
  EXPECT_DOUBLE_EQ(r.GapOf(168.0), 0.05);
  EXPECT_DOUBLE_EQ(r.GapOf(160.0), 0.0);
  EXPECT_TRUE(std::isinf(r.GapOf(std::numeric_limits<double>::infinity())));
}

TEST(ReferenceOf, ATrialBelowTheUpperBoundIsTheNewBestKnownValueAndNoGapIsNegative) {
  ResultFolder folder = FolderWithValues("p", {3.3, 3.2, 3.25});
  folder.path = "runs/mine";
  folder.info.problem_info["p"].reference = Bracket(3.0, 3.25);
  const ProblemReference r = ReferenceOf(folder, "p");
  EXPECT_EQ(r.source, ReferenceSource::kReference);
  EXPECT_EQ(r.value, 3.2);
  ASSERT_TRUE(r.below_ub.has_value());
  EXPECT_EQ(r.below_ub->value, 3.2);
  EXPECT_EQ(r.below_ub->trial, 1);
  EXPECT_EQ(r.below_ub->algorithm, "A");
  EXPECT_EQ(r.below_ub->folder, "runs/mine");
  EXPECT_TRUE(r.refused.empty());
  for (const auto& record : folder.trials) EXPECT_GE(r.GapOf(record.result.best_value), 0.0);
  EXPECT_NEAR(r.GapOf(3.3), 0.1 / 3.2, 1e-14);
  // At the UB itself: no new best-known point.
  folder.trials.erase(folder.trials.begin() + 1);
  EXPECT_FALSE(ReferenceOf(folder, "p").below_ub.has_value());
  EXPECT_EQ(ReferenceOf(folder, "p").value, 3.25);
}

TEST(ReferenceOf, ATrialBelowTheLowerBoundRefusesTheBracketNamingTheTrial) {
  ResultFolder folder = FolderWithValues("p", {3.3, 2.9});
  folder.path = "runs/mine";
  folder.best_known["p"] = 3.25;  // the task's best-known value is the same UB: not used either
  folder.info.problem_info["p"].reference = Bracket(3.0, 3.25);
  const ProblemReference r = ReferenceOf(folder, "p");
  EXPECT_EQ(r.source, ReferenceSource::kBestFound);
  EXPECT_EQ(r.value, 2.9);
  EXPECT_FALSE(r.bracket.has_value());
  EXPECT_NE(r.refused.find("trial 1 of A in runs/mine has 2.9, below the reference's LB 3 by "
                           "0.0333 (relative)"),
            std::string::npos)
      << r.refused;
  EXPECT_NE(r.refused.find("problems/references/p.json"), std::string::npos) << r.refused;
}

TEST(SuccessCriterion, ToleranceIsRelativeWithAnAbsoluteFloor) {
  ProblemReference r;
  r.value = 200.0;
  const SuccessCriterion relative(r, {});
  EXPECT_DOUBLE_EQ(relative.tolerance, 0.2);
  EXPECT_TRUE(relative.Succeeds(200.2));
  EXPECT_FALSE(relative.Succeeds(200.21));
  r.value = 0.0;
  const SuccessCriterion absolute(r, {.relative = 1e-3, .absolute = 0.5});
  EXPECT_DOUBLE_EQ(absolute.tolerance, 0.5);
  EXPECT_TRUE(absolute.Succeeds(0.5));
  EXPECT_FALSE(absolute.Succeeds(0.51));
}

TEST(SuccessOptions, RefusesNegativeOrNaNTolerancesNamingThem) {
  EXPECT_NO_THROW(SuccessOptions{}.Validate());
  try {
    SuccessOptions{.relative = -1}.Validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("success.relative = -1"), std::string::npos);
  }
  EXPECT_THROW(SuccessOptions{.absolute = std::nan("")}.Validate(), InputError);
}

}  // namespace
}  // namespace trajbench
