#include "trajbench/results/suite_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "trajbench/core/error.h"
#include "trial_fixture.h"

namespace trajbench {
namespace {

using fixture::MakeTracedTrial;

// Three instances of two families: fa (a1, a2, both with a reference of UB 10) and fb (b1,
// without). Algorithm "x" has values 10, 10.5, ..., "y" 11, 11.5, ... on a1; on a2 "y" wins.
ResultFolder Folder() {
  ResultFolder folder;
  folder.path = "suite-folder";
  folder.info.spec_name = "unit-suite@quick";
  folder.problems = {"a1", "a2", "b1"};
  folder.algorithms = {"x", "y", "z"};
  ReferenceInfo reference;
  reference.lb = 9.9;
  reference.ub = 10.0;
  reference.gap = 0.01;
  reference.certified = true;
  for (const char* label : {"a1", "a2"}) {
    folder.info.problem_info[label].name = "fa";
    folder.info.problem_info[label].dimension = 4;
    folder.info.problem_info[label].reference = reference;
  }
  folder.info.problem_info["b1"].name = "fb";
  folder.info.problem_info["b1"].dimension = 9;
  for (int t = 0; t < 5; ++t) {
    folder.trials.push_back(MakeTracedTrial("a1", "x", t, 10.0 + 0.5 * t));  // median 11, best 10
    folder.trials.push_back(MakeTracedTrial("a1", "y", t, 11.0 + 0.5 * t));  // median 12
    folder.trials.push_back(MakeTracedTrial("a1", "z", t, 13.0 + 0.5 * t));  // median 14
    folder.trials.push_back(MakeTracedTrial("a2", "x", t, 12.0 + 0.5 * t));  // median 13
    folder.trials.push_back(MakeTracedTrial("a2", "y", t, 10.0 + 0.5 * t));  // median 11, best 10
    folder.trials.push_back(MakeTracedTrial("a2", "z", t, 14.0 + 0.5 * t));  // median 15
    folder.trials.push_back(MakeTracedTrial("b1", "x", t, 1.0 + t));         // median 3
    folder.trials.push_back(MakeTracedTrial("b1", "y", t, 2.0 + t));         // median 4
    folder.trials.push_back(MakeTracedTrial("b1", "z", t, 0.5 + t));         // median 2.5
  }
  return folder;
}

TEST(BuildSuiteReport, RanksOverAllInstancesAndPerFamily) {
  const ResultFolder folder = Folder();
  const SuiteReport suite = BuildSuiteReport(BuildReport(folder), folder);
  EXPECT_EQ(suite.spec_name, "unit-suite@quick");
  ASSERT_EQ(suite.algorithms, (std::vector<std::string>{"x", "y", "z"}));
  ASSERT_EQ(suite.instances.size(), 3u);
  EXPECT_EQ(suite.instances[0].family, "fa");
  EXPECT_EQ(suite.instances[2].family, "fb");
  EXPECT_EQ(suite.instances[2].dimension, 9);
  EXPECT_EQ(suite.instances[0].best_algorithm, "x");
  EXPECT_NEAR(suite.instances[0].best_gap_median, 0.1, 1e-12);  // (11 - 10) / 10
  EXPECT_TRUE(std::isnan(suite.instances[2].best_gap_median));
  // Ranks by median: a1 x1 y2 z3, a2 y1 x2 z3, b1 z1 x2 y3: means 5/3, 2, 7/3.
  ASSERT_TRUE(suite.overall.tested);
  EXPECT_EQ(suite.overall.friedman.blocks, 3);
  EXPECT_NEAR(suite.overall.friedman.mean_ranks[0], 5.0 / 3.0, 1e-12);
  EXPECT_NEAR(suite.overall.friedman.mean_ranks[1], 2.0, 1e-12);
  EXPECT_NEAR(suite.overall.friedman.mean_ranks[2], 7.0 / 3.0, 1e-12);
  EXPECT_EQ(suite.overall.referenced, 2);
  ASSERT_EQ(suite.families.size(), 2u);
  const SuiteGroup& fa = suite.families[0];
  EXPECT_EQ(fa.family, "fa");
  EXPECT_EQ(fa.instances, (std::vector<std::string>{"a1", "a2"}));
  EXPECT_NEAR(fa.friedman.mean_ranks[0], 1.5, 1e-12);
  EXPECT_NEAR(fa.friedman.mean_ranks[2], 3.0, 1e-12);
  EXPECT_TRUE(std::isfinite(fa.critical_difference));
  // Median gaps over a1 and a2: x (0.1, 0.3) -> 0.2; z (0.4, 0.5) -> 0.45. Solved: x on a1 only.
  EXPECT_NEAR(fa.median_gap[0], 0.2, 1e-12);
  EXPECT_NEAR(fa.median_gap[2], 0.45, 1e-12);
  EXPECT_EQ(fa.solved, (std::vector<int>{1, 1, 0}));
  // One instance: its ranks, no test, and no reference.
  const SuiteGroup& fb = suite.families[1];
  EXPECT_FALSE(fb.tested);
  EXPECT_EQ(fb.friedman.mean_ranks, (std::vector<double>{2, 3, 1}));
  EXPECT_EQ(fb.referenced, 0);
  EXPECT_TRUE(std::isnan(fb.median_gap[0]));
  // The anytime analysis' aggregate is carried over, one entry per algorithm.
  EXPECT_EQ(suite.aggregated.size(), 3u);
  for (double auc : suite.overall.mean_auc) EXPECT_TRUE(auc >= 0.0 && auc <= 1.0);
}

TEST(BuildSuiteReport, WithoutAnytimeSaysSo) {
  const ResultFolder folder = Folder();
  ReportOptions options;
  options.anytime.reset();
  const SuiteReport suite = BuildSuiteReport(BuildReport(folder, options), folder);
  EXPECT_TRUE(suite.aggregated.empty());
  EXPECT_TRUE(std::isnan(suite.overall.mean_auc[0]));
  EXPECT_NE(suite.note.find("--no-anytime"), std::string::npos);
}

TEST(BuildSuiteReport, NeedsTwoAlgorithmsOnEveryInstance) {
  ResultFolder folder = Folder();
  std::erase_if(folder.trials, [](const TrialRecord& r) { return r.algorithm != "x"; });
  folder.algorithms = {"x"};
  const Report report = BuildReport(folder);
  EXPECT_THROW(BuildSuiteReport(report, folder), InputError);
}

TEST(FormatSuiteMarkdown, HasTheInstancesTheOverallAndEachFamily) {
  const ResultFolder folder = Folder();
  const std::string md = FormatSuiteMarkdown(BuildSuiteReport(BuildReport(folder), folder));
  EXPECT_NE(md.find("# Suite unit-suite@quick"), std::string::npos);
  EXPECT_NE(md.find("| a1 | fa | 4 | 10.000000 | 1.0e-02 | x | 1.00e-01 |"), std::string::npos);
  EXPECT_NE(md.find("| b1 | fb | 9 | none yet |"), std::string::npos);
  EXPECT_NE(md.find("### fa (2 instances: a1, a2)"), std::string::npos);
  EXPECT_NE(md.find("Friedman over 3 instances"), std::string::npos);
  EXPECT_NE(md.find("One instance: its ranks, no test."), std::string::npos);
  EXPECT_NE(md.find("| x | 1.50 |"), std::string::npos);
}

TEST(SuiteReportJson, CarriesGroupsAndWritesFiles) {
  const ResultFolder folder = Folder();
  const SuiteReport suite = BuildSuiteReport(BuildReport(folder), folder);
  const auto json = ToJson(suite);
  EXPECT_EQ(json["families"].size(), 2u);
  EXPECT_EQ(json["families"][1]["family"], "fb");
  EXPECT_TRUE(json["families"][1]["algorithms"][0]["median_gap"].is_null());
  EXPECT_EQ(json["instances"][0]["reference"]["ub"], 10.0);
  EXPECT_FALSE(json["instances"][2].contains("reference"));
  const auto dir = std::filesystem::temp_directory_path() / "trajbench-suite-report-test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto written = WriteSuiteReportFiles(suite, dir);
  ASSERT_EQ(written.size(), 2u);
  std::ifstream in(dir / "suite.json");
  EXPECT_EQ(nlohmann::json::parse(in)["overall"]["instances"].size(), 3u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace trajbench
