#include "trajbench/results/report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/support/test_support.h"
#include "trajbench/core/error.h"
#include "trial_fixture.h"

namespace trajbench {
namespace {

TrialRecord Trial(const std::string& problem, const std::string& algorithm, int trial, double value,
                  bool feasible = true) {
  TrialRecord record = fixture::MakeTracedTrial(problem, algorithm, trial, value, feasible);
  record.result.wall_seconds = 0.25;
  return record;
}

// Two problems; "good" beats "bad" on both, clearly on p1.
ResultFolder Folder() {
  ResultFolder folder;
  folder.path = "test-folder";
  folder.manifest = {{"spec", {{"name", "unit"}}}};
  folder.info.spec_name = "unit";
  folder.problems = {"p1", "p2"};
  folder.algorithms = {"bad", "good"};
  folder.best_known["p2"] = 0.0;
  for (int t = 0; t < 10; ++t) {
    folder.trials.push_back(Trial("p1", "good", t, 1.0 + 0.01 * t));
    folder.trials.push_back(Trial("p1", "bad", t, 2.0 + 0.01 * t, t < 5));
    folder.trials.push_back(Trial("p2", "good", t, t == 0 ? 0.0 : 0.5 * t));
    folder.trials.push_back(Trial("p2", "bad", t, 0.6 * t + 0.1));
  }
  return folder;
}

TEST(BuildReport, DescribesEachCell) {
  const Report report = BuildReport(Folder());
  EXPECT_EQ(report.name, "unit");
  EXPECT_EQ(report.trials, 40);
  ASSERT_EQ(report.problems.size(), 2u);
  const ProblemReport& p1 = report.problems[0];
  ASSERT_EQ(p1.cells.size(), 2u);
  const CellReport& bad = p1.cells[0];
  EXPECT_EQ(bad.algorithm, "bad");
  EXPECT_EQ(bad.values.n, 10);
  EXPECT_DOUBLE_EQ(bad.values.mean, 2.045);
  EXPECT_DOUBLE_EQ(bad.values.min, 2.0);
  EXPECT_EQ(bad.feasible, 5);
  EXPECT_DOUBLE_EQ(bad.feasibility_rate, 0.5);
  EXPECT_DOUBLE_EQ(bad.mean_evaluations, 1000);
  EXPECT_DOUBLE_EQ(bad.mean_seconds, 0.25);
}

TEST(BuildReport, KeepsEachTrialsFinalValueAndTheConvergenceCurves) {
  const ResultFolder folder = Folder();
  const Report report = BuildReport(folder);
  const CellReport& good = report.problems[0].cells[1];
  ASSERT_EQ(good.final_values.size(), 10u);
  for (int t = 0; t < 10; ++t) EXPECT_DOUBLE_EQ(good.final_values[t], 1.0 + 0.01 * t);
  // One curve per cell, the same as convergence.csv's rows.
  ASSERT_EQ(report.convergence.size(), 4u);
  EXPECT_EQ(report.convergence[0].problem, "p1");
  EXPECT_EQ(report.convergence[0].algorithm, "bad");
  EXPECT_EQ(FormatConvergenceCsv(report.convergence), FormatConvergenceCsv(folder));
  const auto json = ToJson(report);
  EXPECT_DOUBLE_EQ(json["problems"][0]["cells"][1]["final_values"][3].get<double>(), 1.03);
  EXPECT_EQ(json["convergence"].size(), 4u);
  EXPECT_EQ(json["convergence"][1]["evaluations"], report.convergence[1].evaluations);
}

TEST(BuildReport, SuccessIsMeasuredAgainstTheReferenceValue) {
  const Report report = BuildReport(Folder());
  // p1 has no best-known value: the reference is the best found, 1.0; within 0.1% means
  // <= 1.001, which only good's first trial is.
  const ProblemReport& p1 = report.problems[0];
  EXPECT_EQ(p1.reference_source, ReferenceSource::kBestFound);
  EXPECT_DOUBLE_EQ(p1.reference_value, 1.0);
  EXPECT_EQ(p1.cells[1].successes, 1);
  EXPECT_EQ(p1.cells[0].successes, 0);
  // p2 has a best-known 0: the absolute tolerance applies.
  const ProblemReport& p2 = report.problems[1];
  EXPECT_EQ(p2.reference_source, ReferenceSource::kBestKnown);
  EXPECT_EQ(p2.cells[1].successes, 1);
  ReportOptions loose;
  loose.success.absolute = 1.0;
  EXPECT_EQ(BuildReport(Folder(), loose).problems[1].cells[1].successes, 3);  // 0, 0.5, 1.0
}

TEST(BuildReport, MarksTheBestAndTheSignificantlyWorse) {
  const Report report = BuildReport(Folder());
  const ProblemReport& p1 = report.problems[0];
  EXPECT_EQ(p1.best_algorithm, "good");
  EXPECT_EQ(p1.cells[1].versus_best, VersusBest::kBest);
  EXPECT_EQ(p1.cells[0].versus_best, VersusBest::kWorse);
  ASSERT_EQ(p1.comparisons.size(), 1u);
  const PairComparison& pair = p1.comparisons[0];
  EXPECT_EQ(pair.first, "bad");
  EXPECT_EQ(pair.second, "good");
  EXPECT_DOUBLE_EQ(pair.effect.a12, 1.0);  // every bad value is larger
  EXPECT_EQ(pair.test.u, 100.0);
  EXPECT_LT(pair.p_holm, 0.05);
  // p2 overlaps: bad's values 0.1 .. 5.5 against good's 0 .. 4.5.
  EXPECT_EQ(report.problems[1].cells[0].versus_best, VersusBest::kNotSignificant);
}

TEST(BuildReport, ComparesAcrossProblems) {
  const Report report = BuildReport(Folder());
  ASSERT_TRUE(report.across.has_value());
  EXPECT_EQ(report.across->algorithms, (std::vector<std::string>{"bad", "good"}));
  EXPECT_EQ(report.across->friedman.mean_ranks, (std::vector<double>{2.0, 1.0}));
  EXPECT_EQ(report.across->friedman.blocks, 2);
  // k = 2, N = 2: CD = q_0.05 sqrt(2 * 3 / 12), q_0.05 = 1.959964 as tabulated (7 digits).
  EXPECT_NEAR(report.across->critical_difference, 1.959964 * std::sqrt(0.5), 1e-6);
  ResultFolder one = Folder();
  one.problems = {"p1"};
  EXPECT_FALSE(BuildReport(one).across.has_value());
  EXPECT_FALSE(BuildReport(one).across_note.empty());
}

TEST(VersusBest, NamesAreTheReportJsons) {
  test_support::ExpectNames<VersusBest>({{VersusBest::kBest, "best"},
                                         {VersusBest::kNotSignificant, "not_significant"},
                                         {VersusBest::kWorse, "worse"}});
}

TEST(BuildReport, RefusesAnEmptyFolder) {
  ResultFolder empty;
  empty.path = "nowhere";
  EXPECT_THROW(BuildReport(empty), InputError);
}

TEST(FormatMarkdown, HasATablePerProblemBoldBestAndALegend) {
  const std::string md = FormatMarkdown(BuildReport(Folder()));
  EXPECT_NE(md.find("## p1"), std::string::npos);
  EXPECT_NE(md.find("## p2"), std::string::npos);
  EXPECT_NE(md.find("| good | 10 | **1.045** |"), std::string::npos) << md;
  EXPECT_NE(md.find("| worse |"), std::string::npos);
  EXPECT_NE(md.find("### Legend"), std::string::npos);
  EXPECT_NE(md.find("Nemenyi critical difference"), std::string::npos);
}

TEST(FormatMarkdown, SaysIfImanDavenportIsUndefined) {
  // "good" beats "bad" on both problems: chi2 = N (k - 1) = 2, F's denominator is 0.
  const Report report = BuildReport(Folder());
  ASSERT_TRUE(report.across.has_value());
  EXPECT_DOUBLE_EQ(report.across->friedman.chi_square, 2.0);
  const std::string md = FormatMarkdown(report);
  EXPECT_NE(md.find("Friedman chi2 = 2.0000, p = 0.1573; Iman-Davenport F undefined (every "
                    "problem ranks the algorithms alike); Nemenyi"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("F = inf"), std::string::npos) << md;
  const auto json = ToJson(report);
  EXPECT_TRUE(json["across"]["iman_davenport_f"].is_null());
  EXPECT_TRUE(json["across"]["iman_davenport_p_value"].is_null());
}

TEST(FormatCsv, IsTidyLongForm) {
  ReportOptions quality_only;
  quality_only.anytime.reset();  // the anytime rows: tests/results/anytime_test.cc
  const std::string csv = FormatCsv(BuildReport(Folder(), quality_only));
  EXPECT_EQ(csv.rfind("problem,algorithm,statistic,value\n", 0), 0u);
  EXPECT_NE(csv.find("p1,bad,mean,2.045\n"), std::string::npos);
  EXPECT_NE(csv.find("p1,bad,feasibility_rate,0.5\n"), std::string::npos);
  EXPECT_NE(csv.find("p1,bad,failed,0\n"), std::string::npos);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 4 * 13);
}

TEST(ReportJson, CarriesCellsComparisonsAndRanks) {
  const auto json = ToJson(BuildReport(Folder()));
  EXPECT_EQ(json["problems"][0]["cells"][1]["versus_best"], "best");
  EXPECT_EQ(json["problems"][0]["comparisons"][0]["a12"], 1.0);
  EXPECT_EQ(json["across"]["mean_ranks"][1], 1.0);
}

// p1 with a certified bracket LB 0.95 <= F'* <= UB 1.0: its trials are judged against UB.
ResultFolder FolderWithReference() {
  ResultFolder folder = Folder();
  ReferenceInfo r;
  r.lb = 0.95;
  r.ub = 1.0;
  r.gap = 0.05;
  r.certified = true;
  r.source = "unit.json";
  folder.info.problem_info["p1"].reference = r;
  return folder;
}

TEST(BuildReport, GivesEachCellsGapToTheReference) {
  const Report report = BuildReport(FolderWithReference());
  const ProblemReport& p1 = report.problems[0];
  EXPECT_EQ(p1.reference_source, ReferenceSource::kReference);
  EXPECT_EQ(p1.reference_value, 1.0);
  ASSERT_TRUE(p1.reference.has_value());
  // good: median of 1.00 .. 1.09 is 1.045, best 1.0; bad: median 2.045, best 2.0.
  EXPECT_NEAR(p1.cells[1].gap_median, 0.045, 1e-12);
  EXPECT_DOUBLE_EQ(p1.cells[1].gap_best, 0.0);
  EXPECT_NEAR(p1.cells[0].gap_median, 1.045, 1e-12);
  EXPECT_DOUBLE_EQ(p1.cells[0].gap_best, 1.0);
  // p2 has none: NaN, and null in report.json.
  EXPECT_TRUE(std::isnan(report.problems[1].cells[0].gap_median));
  const auto json = ToJson(report);
  EXPECT_EQ(json["problems"][0]["reference"]["lb"], 0.95);
  EXPECT_EQ(json["problems"][0]["reference_source"], "reference");
  EXPECT_NEAR(json["problems"][0]["cells"][1]["gap_median"].get<double>(), 0.045, 1e-12);
  EXPECT_TRUE(json["problems"][1]["reference"].is_null());
  EXPECT_TRUE(json["problems"][1]["cells"][0]["gap_best"].is_null());
}

TEST(FormatCsv, AddsTheBracketAndTheGapsWhereThereIsAReference) {
  ReportOptions quality_only;
  quality_only.anytime.reset();
  const std::string csv = FormatCsv(BuildReport(FolderWithReference(), quality_only));
  EXPECT_NE(csv.find("p1,good,reference_lb,0.95\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("p1,good,reference_ub,1\n"), std::string::npos);
  EXPECT_NE(csv.find("p1,bad,gap_best,1\n"), std::string::npos);
  EXPECT_EQ(csv.find("p2,good,gap_median"), std::string::npos);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 4 * 13 + 2 * 4);
}

TEST(FormatMarkdown, EndsWithTheGapToTheCertifiedOptimum) {
  const std::string md = FormatMarkdown(BuildReport(FolderWithReference()));
  EXPECT_NE(md.find("Reference value 1 (the UB of the problem's certified reference)"),
            std::string::npos);
  const auto section = md.find("## Gap to the certified optimum");
  ASSERT_NE(section, std::string::npos);
  EXPECT_NE(md.find("| good | 4.500e-02 | 0.000e+00 |", section), std::string::npos) << md;
  EXPECT_NE(md.find("p2: no certified reference; its success rate is against the problem's "
                    "best-known value.",
                    section),
            std::string::npos);
}

TEST(FormatConvergenceCsv, GivesQuartilesOfBestSoFarAtLogSpacedCounts) {
  const std::string csv = FormatConvergenceCsv(Folder(), 4);  // counts 1, 10, 100, 1000
  EXPECT_NE(csv.find("p1,good,1,10,101.045,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("p1,good,10,10,2.045,"), std::string::npos);
  EXPECT_NE(csv.find("p1,good,100,10,2.045,"), std::string::npos);
  EXPECT_NE(csv.find("p1,good,1000,10,1.045,"), std::string::npos);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 2 * 4);
}

// Two of "bad"'s trials on p1 failed: one after some evaluations, one with no point at all.
ResultFolder FolderWithFailures() {
  ResultFolder folder = Folder();
  for (auto& record : folder.trials) {
    if (record.problem != "p1" || record.algorithm != "bad" || record.trial > 2) continue;
    record.result.termination = Termination::kFailed;
    record.result.message = record.trial == 0 ? "isolated trial: its process was killed by signal "
                                                "11 (SIGSEGV: Segmentation fault)"
                                              : "evaluation 6: the point has 1 coordinate";
    if (record.trial == 2) {  // the same message again: shown once
      record.result.message = "evaluation 6: the point has 1 coordinate";
    }
    if (record.trial == 0) {
      record.result.best_value = std::numeric_limits<double>::infinity();
      record.result.best_point.clear();
      record.result.trace.clear();
      record.result.evaluations = 0;
    }
  }
  return folder;
}

TEST(BuildReport, CountsEachCellsFailedTrialsWithTheirFirstMessages) {
  const Report report = BuildReport(FolderWithFailures());
  const CellReport& bad = report.problems[0].cells[0];
  ASSERT_EQ(bad.algorithm, "bad");
  EXPECT_EQ(bad.failed, 3);
  EXPECT_EQ(bad.failure_messages,
            (std::vector<std::string>{
                "isolated trial: its process was killed by signal 11 (SIGSEGV: Segmentation fault)",
                "evaluation 6: the point has 1 coordinate"}));
  EXPECT_EQ(bad.values.n, 10);  // failed trials stay in the statistics ...
  EXPECT_EQ(bad.values.max, std::numeric_limits<double>::infinity());  // ... at +inf without a point
  EXPECT_EQ(report.problems[0].cells[1].failed, 0);
  EXPECT_EQ(report.problems[1].cells[0].failed, 0);
}

TEST(FormatMarkdown, MarksAFailedCellAndSaysHowItsTrialsCount) {
  const std::string md = FormatMarkdown(BuildReport(FolderWithFailures()));
  EXPECT_NE(md.find("| bad ⚠ 3 failed | 10 |"), std::string::npos) << md;
  EXPECT_NE(md.find("**Failed trials: 3 of 10 of bad**"), std::string::npos) << md;
  EXPECT_NE(md.find("- `evaluation 6: the point has 1 coordinate`"), std::string::npos) << md;
  EXPECT_NE(md.find("they are included in every statistic"), std::string::npos) << md;
  EXPECT_EQ(FormatMarkdown(BuildReport(Folder())).find("⚠"), std::string::npos);
}

TEST(FailedTrials, AreInTheCsvTheJsonAndTheTerminalTable) {
  ReportOptions quality_only;
  quality_only.anytime.reset();
  const Report report = BuildReport(FolderWithFailures(), quality_only);
  EXPECT_NE(FormatCsv(report).find("p1,bad,failed,3\n"), std::string::npos);
  const auto json = ToJson(report);
  EXPECT_EQ(json["problems"][0]["cells"][0]["failed"], 3);
  EXPECT_EQ(json["problems"][0]["cells"][0]["failure_messages"].size(), 2u);
  EXPECT_EQ(json["problems"][0]["cells"][1]["failed"], 0);
  EXPECT_NE(FormatTerminalTable(report).find(
                "failed: 3 trials of bad on p1 (in the statistics, +inf without a point); first: "
                "isolated trial: its process was killed by signal 11"),
            std::string::npos)
      << FormatTerminalTable(report);
}

TEST(BuildReport, AFolderWhoseEveryTrialFailedWithoutATraceIsReported) {
  ResultFolder folder = Folder();
  for (auto& record : folder.trials) {
    record.result.termination = Termination::kFailed;
    record.result.message = "external client: closed its stdout";
    record.result.trace.clear();
  }
  const Report report = BuildReport(folder);
  EXPECT_FALSE(report.anytime);
  EXPECT_NE(report.anytime_note.find("No anytime analysis"), std::string::npos);
  EXPECT_NE(FormatMarkdown(report).find("No anytime analysis"), std::string::npos);
  EXPECT_EQ(report.problems[0].cells[0].failed, 10);
}

}  // namespace
}  // namespace trajbench
