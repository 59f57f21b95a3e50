#include "trajbench/results/compare.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>

#include "tests/support/test_support.h"
#include "trajbench/core/error.h"
#include "trial_fixture.h"

namespace trajbench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TrialRecord Trial(const std::string& problem, const std::string& algorithm, int trial, double value,
                  bool feasible = true) {
  TrialRecord record = fixture::MakeTrial(problem, algorithm, trial, value, feasible);
  record.seed = 1000 + trial;
  record.result.best_point = {value, -value};
  record.result.evaluations = 500;
  record.result.wall_seconds = 0.1;
  record.result.termination = Termination::kBudgetExhausted;
  record.result.trace = {{1, value + 1}, {500, value}};
  return record;
}

// A folder of one problem x algorithm cell per entry of `cells`, trial t with value(t).
struct CellSpec {
  std::string problem, algorithm;
  int trials;
  std::function<double(int)> value;
  std::function<bool(int)> feasible = [](int) { return true; };
};

ResultFolder Folder(const std::string& path, const std::string& hash,
                    const std::vector<CellSpec>& cells) {
  ResultFolder folder;
  folder.path = path;
  folder.manifest = {{"spec_hash", hash},
                     {"git_commit", "abcdef0123456789"},
                     {"host", path},
                     {"spec", {{"name", "unit"}}}};
  folder.info.spec_hash = hash;
  folder.info.git_commit = "abcdef0123456789";
  folder.info.spec_name = "unit";
  for (const auto& cell : cells) {
    if (std::find(folder.problems.begin(), folder.problems.end(), cell.problem) ==
        folder.problems.end()) {
      folder.problems.push_back(cell.problem);
    }
    if (std::find(folder.algorithms.begin(), folder.algorithms.end(), cell.algorithm) ==
        folder.algorithms.end()) {
      folder.algorithms.push_back(cell.algorithm);
    }
    for (int t = 0; t < cell.trials; ++t) {
      folder.trials.push_back(
          Trial(cell.problem, cell.algorithm, t, cell.value(t), cell.feasible(t)));
    }
  }
  return folder;
}

ResultFolder Baseline(const std::string& path = "base", const std::string& hash = "h1") {
  return Folder(path, hash,
                {{"p1", "A", 10, [](int t) { return 1.0 + 0.01 * t; }},
                 {"p1", "B", 10, [](int t) { return 2.0 + 0.01 * t; }},
                 {"p2", "A", 10, [](int t) { return 3.0 + 0.01 * t; }}});
}

// ---------------------------------------------------------------------------------------------
// Exact mode.

TEST(CompareExact, SameSpecAndSameResultsIsNoChange) {
  ResultFolder candidate = Baseline("new");
  // Time, host and trace are not results of the spec: they may differ.
  candidate.manifest["host"] = "elsewhere";
  for (auto& record : candidate.trials) {
    record.result.wall_seconds = 7.5;
    record.result.trace.clear();
  }
  const Comparison c = CompareFolders(Baseline(), candidate);
  EXPECT_EQ(c.mode, CompareMode::kExact);
  EXPECT_EQ(c.exact.identical, 30);
  EXPECT_TRUE(c.exact.changes.empty());
  EXPECT_FALSE(c.Failed());
  EXPECT_EQ(c.ExitCode(), 0);
  const std::string md = FormatMarkdown(c);
  EXPECT_NE(md.find("# trajbench compare: no behaviour change"), std::string::npos) << md;
  EXPECT_NE(md.find("30 identical, 0 changed, 0 only in base, 0 only in new."), std::string::npos);
}

TEST(CompareExact, ListsEveryChangedAndMissingTrial) {
  ResultFolder candidate = Baseline("new");
  for (auto& record : candidate.trials) {
    if (record.problem == "p1" && record.algorithm == "A" && record.trial == 3) {
      record.result.best_value = 1.25;
    }
    if (record.problem == "p1" && record.algorithm == "B" && record.trial == 0) {
      record.result.best_point[1] = std::nextafter(record.result.best_point[1], 0.0);
      record.result.evaluations = 499;
    }
  }
  // p2 / A trial 9 only in base; trial 10 only in new.
  candidate.trials.erase(
      std::find_if(candidate.trials.begin(), candidate.trials.end(),
                   [](const TrialRecord& r) { return r.problem == "p2" && r.trial == 9; }));
  candidate.trials.push_back(Trial("p2", "A", 10, 3.5));
  const Comparison c = CompareFolders(Baseline(), candidate);
  ASSERT_EQ(c.exact.changes.size(), 4u);
  EXPECT_EQ(c.exact.identical, 27);
  const TrialChange& a = c.exact.changes[0];
  EXPECT_EQ(a.problem, "p1");
  EXPECT_EQ(a.algorithm, "A");
  EXPECT_EQ(a.trial, 3);
  EXPECT_EQ(a.kind, TrialChangeKind::kChanged);
  EXPECT_EQ(a.fields, (std::vector<std::string>{"best_value"}));
  EXPECT_DOUBLE_EQ(a.base_value, 1.03);
  EXPECT_DOUBLE_EQ(a.new_value, 1.25);
  const TrialChange& b = c.exact.changes[1];
  EXPECT_EQ(b.algorithm, "B");
  EXPECT_EQ(b.fields, (std::vector<std::string>{"best_point", "evaluations"}));
  EXPECT_EQ(c.exact.changes[2].kind, TrialChangeKind::kOnlyInBase);
  EXPECT_EQ(c.exact.changes[2].trial, 9);
  EXPECT_TRUE(std::isnan(c.exact.changes[2].new_value));
  EXPECT_EQ(c.exact.changes[3].kind, TrialChangeKind::kOnlyInNew);
  EXPECT_EQ(c.exact.changes[3].trial, 10);
  EXPECT_TRUE(std::isnan(c.exact.changes[3].base_value));
  EXPECT_TRUE(c.Failed());
  EXPECT_EQ(c.ExitCode(), 1);
  const std::string md = FormatMarkdown(c);
  EXPECT_NE(md.find("# trajbench compare: BEHAVIOUR CHANGED"), std::string::npos) << md;
  EXPECT_NE(md.find("| p1 | A | 3 | changed | best_value | 1.03 | 1.25 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| p2 | A | 9 | only in base | - | 3.09 | - |"), std::string::npos) << md;
  EXPECT_NE(md.find("27 identical, 2 changed, 1 only in base, 1 only in new."), std::string::npos);
}

TEST(CompareExact, ForcedOnDifferentSpecsIsUnusableInput) {
  CompareOptions options;
  options.mode = CompareMode::kExact;
  try {
    CompareFolders(Baseline("base", "h1"), Baseline("new", "h2"), options);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("base/manifest.json has spec_hash h1"), std::string::npos) << message;
    EXPECT_NE(message.find("new/manifest.json has h2"), std::string::npos) << message;
  }
}

TEST(CompareExact, ATrialTwiceIsABrokenFolder) {
  ResultFolder broken = Baseline("new");
  broken.trials.push_back(broken.trials.front());
  EXPECT_THROW(CompareFolders(Baseline(), broken), InputError);
}

// ---------------------------------------------------------------------------------------------
// Statistical mode.

TEST(CompareStatistical, AutoChoosesItWhenTheSpecsDiffer) {
  const Comparison c = CompareFolders(Baseline("base", "h1"), Baseline("new", "h2"));
  EXPECT_EQ(c.mode, CompareMode::kStatistical);
  EXPECT_EQ(c.mode_reason, "the spec_hash differs: h1 against h2");
  ASSERT_EQ(c.statistical.cells.size(), 3u);
  for (const auto& cell : c.statistical.cells) {
    EXPECT_DOUBLE_EQ(cell.effect.a12, 0.5);
    EXPECT_EQ(cell.median_change, 0.0);
    EXPECT_EQ(cell.verdict, CellVerdict::kUnchanged);
  }
  EXPECT_EQ(c.statistical.cells[1].algorithm, "B");  // the spec's order
  EXPECT_FALSE(c.Failed());
}

TEST(CompareStatistical, FlagsAClearRegression) {
  const ResultFolder base =
      Folder("base", "h1", {{"p", "A", 8, [](int t) { return 1.0 + 0.01 * t; }}});
  const ResultFolder worse =
      Folder("new", "h2", {{"p", "A", 8, [](int t) { return 1.5 + 0.01 * t; }}});
  const Comparison c = CompareFolders(base, worse);
  ASSERT_EQ(c.statistical.cells.size(), 1u);
  const CellComparison& cell = c.statistical.cells[0];
  EXPECT_EQ(cell.worse_test.u, 64.0);
  // Exact null distribution, no ties: every new value above every base value, 1 / C(16, 8)
  // (scipy's auto method is exact with 8 values a side, no ties).
  EXPECT_NEAR(cell.worse_test.p_value, 1.0 / 12870, 1e-15);
  EXPECT_DOUBLE_EQ(cell.worse_p_holm, cell.worse_test.p_value);  // one cell
  EXPECT_DOUBLE_EQ(cell.effect.a12, 1.0);
  EXPECT_DOUBLE_EQ(cell.median_change, (1.535 - 1.035) / 1.035);
  EXPECT_NEAR(cell.min_p_value, 1.0 / 12870, 1e-15);
  EXPECT_TRUE(cell.quality_regression);
  EXPECT_FALSE(cell.feasibility.regression);
  EXPECT_EQ(cell.verdict, CellVerdict::kRegression);
  EXPECT_FALSE(c.statistical.underpowered);
  EXPECT_EQ(c.ExitCode(), 1);
  const std::string md = FormatMarkdown(c);
  EXPECT_NE(md.find("# trajbench compare: REGRESSION in 1 of 1 cells"), std::string::npos) << md;
  // NEW never comes as close to the reference, so its ECDF areas are smaller too.
  EXPECT_TRUE(cell.anytime.tested);
  EXPECT_TRUE(cell.anytime.regression);
  EXPECT_NE(md.find("| p | A | 8/8 | 1.035 | 1.535 | +48.31% | 1.000 | 7.8e-05 | 8/8 → 8/8 "
                    "| 1/8 → 0/8 | 0.199 → 0.176 (0.0001) | **REGRESSION**: quality, anytime |"),
            std::string::npos)
      << md;

  // The mirror image is an improvement, which does not fail.
  const Comparison back = CompareFolders(worse, base);
  EXPECT_EQ(back.statistical.cells[0].verdict, CellVerdict::kImprovement);
  EXPECT_FALSE(back.Failed());
}

TEST(CompareStatistical, SignificantButSmallIsNotARegressionUnlessTheThresholdsSaySo) {
  // 200 trials each; NEW shifted by 20 on values around 10100: significant, A12 0.595,
  // median 0.198% worse.
  ResultFolder base = Folder("base", "h1", {{"p", "A", 200, [](int t) { return 10000.0 + t; }}});
  const ResultFolder shifted =
      Folder("new", "h2", {{"p", "A", 200, [](int t) { return 10020.0 + t; }}});
  // Success is not the question here: best-known 0 is out of every trial's reach.
  base.best_known["p"] = 0.0;
  const Comparison c = CompareFolders(base, shifted);
  const CellComparison& cell = c.statistical.cells[0];
  EXPECT_LT(cell.worse_p_holm, 0.05);
  // Pairs with new > base: sum over i of min(i + 20, 200) = 23710; 180 ties count half.
  EXPECT_DOUBLE_EQ(cell.effect.a12, (23710 + 90) / 40000.0);
  EXPECT_DOUBLE_EQ(cell.median_change, 20 / 10099.5);
  EXPECT_FALSE(cell.quality_regression);
  EXPECT_FALSE(c.Failed());
  EXPECT_NE(FormatMarkdown(c).find("worse, below the practical thresholds"), std::string::npos);

  CompareOptions by_effect;
  by_effect.a12_threshold = 0.59;
  EXPECT_TRUE(CompareFolders(base, shifted, by_effect).Failed());
  CompareOptions by_median;
  by_median.median_loss = 0.001;
  EXPECT_TRUE(CompareFolders(base, shifted, by_median).Failed());
  CompareOptions strict;
  strict.alpha = 1e-6;
  strict.median_loss = 0.001;
  EXPECT_FALSE(CompareFolders(base, shifted, strict).Failed());
}

TEST(CompareStatistical, TheAnytimeCheckFlagsTheSameValuesReachedLater) {
  const ResultFolder base =
      Folder("base", "h1", {{"p", "A", 10, [](int t) { return 1.0 + 0.01 * t; }}});
  ResultFolder slow = Folder("new", "h2", {{"p", "A", 10, [](int t) { return 1.0 + 0.01 * t; }}});
  for (auto& record : slow.trials) record.result.trace.back().evaluations = 499;
  for (auto& record : slow.trials)
    record.result.trace.insert(record.result.trace.begin() + 1,
                               {400, record.result.best_value + 0.5});
  ResultFolder fast = base;
  fast.path = "fast";
  fast.manifest["spec_hash"] = "h3";
  for (auto& record : fast.trials) record.result.trace.back().evaluations = 5;
  const Comparison c = CompareFolders(fast, slow);
  const CellComparison& cell = c.statistical.cells[0];
  EXPECT_FALSE(cell.quality_regression);  // the same final values
  ASSERT_TRUE(cell.anytime.tested);
  EXPECT_GT(cell.anytime.base_auc.mean, cell.anytime.new_auc.mean);
  EXPECT_DOUBLE_EQ(cell.anytime.effect.a12, 0.0);
  EXPECT_LT(cell.anytime.p_holm, 0.05);
  EXPECT_TRUE(cell.anytime.regression);
  EXPECT_EQ(cell.verdict, CellVerdict::kRegression);
  // The other way round it is no regression.
  EXPECT_FALSE(CompareFolders(slow, fast).statistical.cells[0].anytime.regression);
}

TEST(CompareOutput, JsonAndJunitCarryEveryCell) {
  const ResultFolder base = Folder("base", "h1",
                                   {{"p", "A", 8, [](int t) { return 1.0 + 0.01 * t; }},
                                    {"p", "B", 8, [](int t) { return 1.0 + 0.01 * t; }}});
  const ResultFolder worse = Folder("new", "h2",
                                    {{"p", "A", 8, [](int t) { return 1.5 + 0.01 * t; }},
                                     {"p", "B", 8, [](int t) { return 1.0 + 0.01 * t; }}});
  const Comparison c = CompareFolders(base, worse);
  const nlohmann::json json = ToJson(c);
  EXPECT_EQ(json["verdict"], "regression");
  EXPECT_EQ(json["exit_code"], 1);
  ASSERT_EQ(json["statistical"]["cells"].size(), 2u);
  EXPECT_EQ(json["statistical"]["cells"][0]["verdict"], "regression");
  EXPECT_EQ(json["statistical"]["cells"][1]["verdict"], "unchanged");
  EXPECT_DOUBLE_EQ(json["statistical"]["cells"][0]["a12"].get<double>(), 1.0);
  EXPECT_TRUE(json["statistical"]["cells"][0]["anytime"]["regression"].get<bool>());
  const std::string xml = FormatJunit(c);
  EXPECT_NE(xml.find("<testsuites name=\"trajbench compare\" tests=\"2\" failures=\"1\">"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<testcase classname=\"trajbench.compare.p\" name=\"p / A\">\n      "
                     "<failure message=\"quality: median 1.035 -&gt; 1.535"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<testcase classname=\"trajbench.compare.p\" name=\"p / B\"/>"),
            std::string::npos)
      << xml;

  ResultFolder edited = Folder("same", "h1",
                               {{"p", "A", 8, [](int t) { return 1.0 + 0.01 * t; }},
                                {"p", "B", 8, [](int t) { return 1.0 + 0.01 * t; }}});
  edited.trials[8].result.best_value = 7;  // p / B trial 0
  const Comparison exact = CompareFolders(base, edited);
  ASSERT_EQ(exact.mode, CompareMode::kExact);
  EXPECT_EQ(ToJson(exact)["exact"]["changes"].size(), 1u);
  EXPECT_EQ(ToJson(exact)["verdict"], "behaviour_changed");
  const std::string exact_xml = FormatJunit(exact);
  EXPECT_NE(exact_xml.find("name=\"p / A\"/>"), std::string::npos) << exact_xml;
  EXPECT_NE(
      exact_xml.find("name=\"p / B\">\n      <failure message=\"trial 0: changed: best_value"),
      std::string::npos)
      << exact_xml;
}

TEST(CompareStatistical, FlagsADropInFeasibility) {
  const auto value = [](int t) { return 1.0 + 0.01 * t; };
  const ResultFolder base = Folder("base", "h1", {{"p", "A", 10, value}});
  const ResultFolder infeasible =
      Folder("new", "h2", {{"p", "A", 10, value, [](int) { return false; }}});
  const Comparison c = CompareFolders(base, infeasible);
  const CellComparison& cell = c.statistical.cells[0];
  EXPECT_FALSE(cell.quality_regression);
  EXPECT_EQ(cell.feasibility.base_count, 10);
  EXPECT_EQ(cell.feasibility.new_count, 0);
  // One-sided Fisher of [[10, 0], [0, 10]]: 1 / C(20, 10).
  EXPECT_NEAR(cell.feasibility.p_value, 1.0 / 184756, 1e-15);
  EXPECT_TRUE(cell.feasibility.regression);
  EXPECT_TRUE(c.Failed());
  // A rise is no regression.
  EXPECT_FALSE(CompareFolders(infeasible, base).Failed());
}

TEST(CompareStatistical, MeasuresSuccessAgainstOneReferenceForBothFolders) {
  ResultFolder base =
      Folder("base", "h1", {{"p", "A", 10, [](int t) { return t < 8 ? 0.0 : 1.0; }}});
  ResultFolder candidate = Folder("new", "h2", {{"p", "A", 10, [](int) { return 1.0; }}});
  candidate.best_known["p"] = 0.0;  // NEW's best-known value serves when BASE has none
  const Comparison c = CompareFolders(base, candidate);
  const CellComparison& cell = c.statistical.cells[0];
  EXPECT_EQ(cell.reference_value, 0.0);
  EXPECT_EQ(cell.success.base_count, 8);
  EXPECT_EQ(cell.success.new_count, 0);
  EXPECT_TRUE(cell.success.regression);
  EXPECT_TRUE(cell.quality_regression);
  EXPECT_NE(FormatMarkdown(c).find("**REGRESSION**: quality, success"), std::string::npos);
}

TEST(CompareFolders, ShowsEachSidesGapToItsOwnReference) {
  ResultFolder base = Baseline();
  ResultFolder candidate = Baseline("new", "h1");
  const Comparison none = CompareFolders(base, candidate);
  EXPECT_TRUE(none.gaps.empty());
  EXPECT_EQ(FormatMarkdown(none).find("Gap to the reference"), std::string::npos);
  ReferenceInfo r;
  r.lb = 0.9;
  r.ub = 1.0;
  candidate.info.problem_info["p1"].reference = r;  // only NEW's manifest has one
  const Comparison c = CompareFolders(base, candidate);
  EXPECT_EQ(c.mode, CompareMode::kExact);
  ASSERT_EQ(c.gaps.size(), 2u);  // p1 / A and p1 / B; p2 has no reference
  const CellGap& a = c.gaps[0];
  EXPECT_EQ(a.algorithm, "A");
  EXPECT_TRUE(std::isnan(a.base_ub));
  EXPECT_TRUE(std::isnan(a.base_gap_median));
  EXPECT_EQ(a.new_ub, 1.0);
  EXPECT_NEAR(a.new_gap_median, 0.045, 1e-12);  // median of 1.00 .. 1.09
  EXPECT_NEAR(a.new_gap_best, 0.0, 1e-12);
  EXPECT_NEAR(c.gaps[1].new_gap_best, 1.0, 1e-12);  // B's best is 2.0
  const std::string md = FormatMarkdown(c);
  EXPECT_NE(md.find("| p1 | A | - | 1 | - | 4.500e-02 | - | 0.000e+00 |"), std::string::npos) << md;
  const auto json = ToJson(c);
  EXPECT_TRUE(json["gaps"][0]["base_ub"].is_null());
  EXPECT_EQ(json["gaps"][1]["new_ub"], 1.0);
  // Success in statistical mode is then measured against NEW's UB for both sides.
  candidate.info.spec_hash = "h2";
  const Comparison s = CompareFolders(base, candidate);
  EXPECT_EQ(s.statistical.cells[0].reference_value, 1.0);
  EXPECT_EQ(s.statistical.cells[0].success.base_count, 1);  // 1.00 only, within 0.1%
}

TEST(CompareStatistical, AnInfiniteMedianIsAnInfiniteLoss) {
  const ResultFolder base = Folder("base", "h1", {{"p", "A", 6, [](int t) { return 1.0 + t; }}});
  const ResultFolder none = Folder("new", "h2", {{"p", "A", 6, [](int) { return kInf; }}});
  const Comparison c = CompareFolders(base, none);
  EXPECT_EQ(c.statistical.cells[0].median_change, kInf);
  EXPECT_TRUE(c.statistical.cells[0].quality_regression);
  EXPECT_NE(FormatMarkdown(c).find("| 3.5 | inf | +inf |"), std::string::npos);
}

TEST(CompareStatistical, AdjustsWithHolmAcrossCells) {
  const auto low = [](int t) { return 1.0 + 0.01 * t; };
  const auto high = [](int t) { return 2.0 + 0.01 * t; };
  const ResultFolder base = Folder("base", "h1", {{"p", "A", 6, low}, {"q", "A", 6, low}});
  const ResultFolder candidate = Folder("new", "h2", {{"p", "A", 6, high}, {"q", "A", 6, low}});
  const Comparison c = CompareFolders(base, candidate);
  ASSERT_EQ(c.statistical.cells.size(), 2u);
  const CellComparison& p = c.statistical.cells[0];
  EXPECT_NEAR(p.worse_test.p_value, 1.0 / 924, 1e-15);  // 1 / C(12, 6)
  EXPECT_NEAR(p.worse_p_holm, 2.0 / 924, 1e-15);
  EXPECT_TRUE(p.quality_regression);
  EXPECT_FALSE(c.statistical.cells[1].quality_regression);
}

TEST(CompareStatistical, SaysWhenItCannotDetectAnything) {
  // 5 trials a side: the smallest p is 1 / C(10, 5) = 1/252; over 18 cells Holm gives >= 0.071.
  std::vector<CellSpec> cells;
  for (int i = 0; i < 18; ++i) {
    cells.push_back({fmt::format("p{}", i), "A", 5, [](int t) { return 1.0 + t; }});
  }
  const Comparison c = CompareFolders(Folder("base", "h1", cells), Folder("new", "h2", cells));
  EXPECT_TRUE(c.statistical.underpowered);
  EXPECT_NE(FormatMarkdown(c).find("cannot detect a regression"), std::string::npos);
  cells.resize(12);  // 12 / 252 < 0.05
  EXPECT_FALSE(CompareFolders(Folder("base", "h1", cells), Folder("new", "h2", cells))
                   .statistical.underpowered);
}

TEST(CompareStatistical, ListsCellsOfOneFolderOnly) {
  ResultFolder candidate = Folder("new", "h2",
                                  {{"p1", "A", 10, [](int t) { return 1.0 + 0.01 * t; }},
                                   {"p3", "C", 10, [](int t) { return 1.0 + t; }}});
  const Comparison c = CompareFolders(Baseline(), candidate);
  ASSERT_EQ(c.statistical.cells.size(), 1u);
  EXPECT_EQ(c.statistical.only_in_base, (std::vector<std::string>{"p1 / B", "p2 / A"}));
  EXPECT_EQ(c.statistical.only_in_new, (std::vector<std::string>{"p3 / C"}));
  EXPECT_NE(FormatMarkdown(c).find("Only in base (not compared): p1 / B, p2 / A."),
            std::string::npos);
}

TEST(CompareStatistical, NothingInCommonIsUnusableInputNamingBothSides) {
  const ResultFolder other = Folder("new", "h2", {{"q", "Z", 3, [](int t) { return 1.0 + t; }}});
  try {
    CompareFolders(Baseline(), other);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("base/trials.jsonl has p1 / A, p1 / B, p2 / A"), std::string::npos)
        << message;
    EXPECT_NE(message.find("new/trials.jsonl has q / Z"), std::string::npos) << message;
  }
}

// ---------------------------------------------------------------------------------------------
// Input.

TEST(CompareFolders, RefusesAFolderWithoutTrialsAndBadOptions) {
  ResultFolder empty = Baseline("new");
  empty.trials.clear();
  EXPECT_THROW(CompareFolders(Baseline(), empty), InputError);
  CompareOptions options;
  options.a12_threshold = 0.4;
  EXPECT_THROW(CompareFolders(Baseline(), Baseline("new"), options), InputError);
  options = {};
  options.alpha = 0;
  EXPECT_THROW(options.Validate(), InputError);
  EXPECT_EQ(CompareModeFromString("statistical"), CompareMode::kStatistical);
  EXPECT_THROW(CompareModeFromString("fuzzy"), InputError);
}

TEST(CompareNames, AreTheOnesTheOutputPrints) {
  test_support::ExpectNames<CompareMode>({{CompareMode::kAuto, "auto"},
                                          {CompareMode::kExact, "exact"},
                                          {CompareMode::kStatistical, "statistical"}},
                                         CompareModeFromString);
  test_support::ExpectNames<TrialChangeKind>({{TrialChangeKind::kChanged, "changed"},
                                              {TrialChangeKind::kOnlyInBase, "only in base"},
                                              {TrialChangeKind::kOnlyInNew, "only in new"}});
  test_support::ExpectNames<CellVerdict>({{CellVerdict::kUnchanged, "unchanged"},
                                          {CellVerdict::kImprovement, "improvement"},
                                          {CellVerdict::kRegression, "regression"}});
}

TEST(CompareResultFolders, NamesTheMissingFile) {
  const std::filesystem::path dir =
      std::filesystem::path(testing::TempDir()) / "trajbench_compare_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "half");
  std::ofstream(dir / "half" / "manifest.json") << R"({"schema_version": 1, "spec_hash": "h",
             "spec": {"seed": 1, "trials": 1, "problems": [], "algorithms": []}})";
  const auto message = [](const std::filesystem::path& a, const std::filesystem::path& b) {
    try {
      CompareResultFolders(a, b);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(dir / "none", dir / "half").find("none: no such folder"), std::string::npos);
  EXPECT_NE(message(dir, dir / "half").find("it has no manifest.json"), std::string::npos);
  EXPECT_NE(message(dir / "half", dir / "half").find("half/trials.jsonl: missing"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace trajbench
