// The paper's spec (experiments/*.json, read by harness/src/paper.cc): the same spec as the
// committed baseline ran, the paper's parameters, its peers, and the peers' trials whatever the
// thread count.
#include "trajbench/harness/paper.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "trajbench/core/json.h"
#include "trajbench/harness/registries.h"
#include "trajbench/harness/runner.h"

namespace trajbench {
namespace {

std::vector<std::string> Labels(const ExperimentSpec& spec) {
  std::vector<std::string> labels;
  for (const auto& algorithm : spec.algorithms) labels.push_back(algorithm.label);
  return labels;
}

nlohmann::json BaselineManifest() {
  const std::string path =
      std::string(TRAJBENCH_TEST_SOURCE_DIR) + "/../experiments/baselines/paper-quick/manifest.json";
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return ParseJson(text, path);
}

TEST(PaperSpec, QuickFileResolvesToTheSpecOfTheCommittedBaseline) {
  // The exact gate compares trial for trial only between folders of one spec hash: the
  // spec file must resolve to the spec the baseline ran (its problems' budgets are filled by
  // the runner from budget_from; taken here from the manifest).
  const nlohmann::json manifest = BaselineManifest();
  ExperimentSpec spec = PaperSpec(/*quick=*/true);
  spec.Resolve(Registries::Builtin());
  ASSERT_EQ(spec.problems.size(), manifest["spec"]["problems"].size());
  for (std::size_t i = 0; i < spec.problems.size(); ++i) {
    spec.problems[i].budget = manifest["spec"]["problems"][i]["budget"].get<std::int64_t>();
  }
  EXPECT_EQ(ToJson(spec), manifest["spec"]);
  EXPECT_EQ(SpecHash(spec), manifest["spec_hash"].get<std::string>());
}

TEST(PaperSpec, FullScaleHasThePapersParametersPerExperiment) {
  ExperimentSpec spec = PaperSpec(/*quick=*/false);
  EXPECT_EQ(spec.name, "paper");
  EXPECT_EQ(spec.seed, 2022u);
  EXPECT_EQ(spec.trials, 10);
  spec.Resolve(Registries::Builtin());
  const AlgorithmSpec& ga = spec.algorithms[0];
  ASSERT_EQ(ga.label, "GA");
  // Section 4.1 (2D) is the GA's default; 4.2 (3D) H 250, W 200, S 125; 4.3 (maze) H 2000,
  // W 1000, S 1000, p_m 0.9, two stages.
  EXPECT_EQ(ga.OptionsFor("delta2d")["population"], 1000);
  EXPECT_EQ(ga.OptionsFor("delta3d")["population"], 250);
  EXPECT_EQ(ga.OptionsFor("delta3d")["generations"], 200);
  EXPECT_EQ(ga.OptionsFor("delta3d")["crossovers"], 125);
  EXPECT_EQ(ga.OptionsFor("maze2d")["population"], 2000);
  EXPECT_EQ(ga.OptionsFor("maze2d")["mutation"], 0.9);
  EXPECT_EQ(ga.StagedFor("delta2d")["stages"], 4);
  EXPECT_EQ(ga.StagedFor("maze2d")["stages"], 2);
  EXPECT_EQ(ga.StagedFor("maze2d")["shrink"], 100.0);
  const AlgorithmSpec& gwo = spec.algorithms[1];
  ASSERT_EQ(gwo.label, "GWO");
  EXPECT_EQ(gwo.OptionsFor("delta3d")["offspring"], 250);
  EXPECT_EQ(gwo.OptionsFor("maze2d")["offspring"], 2000);
}

TEST(PaperSpec, PeersAddCmaesDeAndSadeAtTheSameBudget) {
  const ExperimentSpec plain = PaperSpec(/*quick=*/true);
  const ExperimentSpec peers = PaperSpec(/*quick=*/true, /*peers=*/true);
  EXPECT_EQ(Labels(plain), (std::vector<std::string>{"GA", "GWO", "PSO", "CRS2", "ISRES", "ESCH"}));
  EXPECT_EQ(Labels(peers), (std::vector<std::string>{"GA", "GWO", "PSO", "CRS2", "ISRES", "ESCH",
                                                     "CMA-ES", "DE", "SaDE"}));
  EXPECT_EQ(peers.algorithms[6].name, "pagmo-cmaes");
  EXPECT_EQ(peers.algorithms[7].name, "pagmo-de");
  EXPECT_EQ(peers.algorithms[8].name, "pagmo-sade");
  EXPECT_EQ(peers.budget_from, "GA");
  EXPECT_EQ(plain.name, "paper-quick");
  EXPECT_EQ(peers.name, "paper-quick+peers");
}

TEST(PaperSpec, PeersTrialsAreIdenticalOnOneAndTwoThreads) {
  // The three peers on delta2d (the paper's first task), 2 trials each, at a small budget.
  ExperimentSpec spec = PaperSpec(/*quick=*/true, /*peers=*/true);
  spec.problems = {{"delta2d"}};
  spec.algorithms.erase(spec.algorithms.begin(), spec.algorithms.begin() + 6);
  spec.budget_from.clear();
  spec.budget = 1500;
  spec.trials = 2;
  spec.threads = 1;
  const auto one = RunExperiment(spec, Registries::Builtin());
  spec.threads = 2;
  const auto two = RunExperiment(spec, Registries::Builtin());
  ASSERT_EQ(one.size(), 6u);
  ASSERT_EQ(two.size(), one.size());
  const auto key = [](const TrialRecord& r) { return r.algorithm + "/" + std::to_string(r.trial); };
  auto sorted = [&](std::vector<TrialRecord> records) {
    std::sort(records.begin(), records.end(),
              [&](const TrialRecord& a, const TrialRecord& b) { return key(a) < key(b); });
    return records;
  };
  const auto a = sorted(one), b = sorted(two);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(key(a[i]), key(b[i]));
    EXPECT_EQ(a[i].result.termination, b[i].result.termination) << key(a[i]);
    EXPECT_EQ(a[i].result.best_value, b[i].result.best_value) << key(a[i]);
    EXPECT_EQ(a[i].result.best_point, b[i].result.best_point) << key(a[i]);
    EXPECT_EQ(a[i].result.trace, b[i].result.trace) << key(a[i]);
    EXPECT_EQ(a[i].result.evaluations, 1500) << key(a[i]);
  }
}

// Tables 1 and 2 give each in-house algorithm's gap of its average to the certified UB where
// the folder's manifest has a reference, and no gap row where it has none.
TEST(FormatPaperComparison, GivesTheGapOfEachAverageBesideTable1) {
  ResultFolder folder;
  folder.problems = {"delta2d", "delta3d"};
  folder.algorithms = {"GA", "GWO", "PSO"};
  ReferenceInfo r;
  r.lb = 150.0;
  r.ub = 160.0;
  folder.info.problem_info["delta2d"].reference = r;
  for (const char* problem : {"delta2d", "delta3d"}) {
    for (int t = 0; t < 2; ++t) {
      TrialRecord record;
      record.problem = problem;
      record.algorithm = "GA";
      record.trial = t;
      record.result.best_value = t == 0 ? 160.0 : 168.0;  // average 164: gap 0.025
      folder.trials.push_back(record);
    }
  }
  const std::string text = FormatPaperComparison(folder);
  EXPECT_NE(text.find("   gap    2.50e-02           -           -\n"), std::string::npos) << text;
  EXPECT_NE(text.find("UB = 160 of the certified reference, LB = 150"), std::string::npos);
  // delta3d (Table 2) has no reference: one gap row in all.
  EXPECT_EQ(text.find("gap ", text.find("gap ") + 1), std::string::npos) << text;
}

}  // namespace
}  // namespace trajbench
