#include "trajbench/results/ioh_export.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

namespace trajbench {
namespace {

TrialRecord Trial(const std::string& problem, const std::string& algorithm, int trial) {
  TrialRecord record;
  record.problem = problem;
  record.algorithm = algorithm;
  record.trial = trial;
  record.seed = 1000 + trial;
  record.result.best_point = {0.5, 0.25};
  record.result.best_value = 2.0 - trial;
  record.result.evaluations = 100;
  record.result.trace = {{1, 10.0}, {40, 2.0 - trial}};
  return record;
}

std::vector<std::string> ReadLines(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(ExportIoh, WritesMetaDataAndDataFilesPerAlgorithmAndProblem) {
  ResultFolder folder;
  folder.problems = {"delta2d", "maze 2d"};
  folder.algorithms = {"GA", "PSO"};
  folder.manifest = {{"spec_hash", "abc"}};
  folder.info.spec_hash = "abc";
  for (int t = 0; t < 2; ++t) {
    folder.trials.push_back(Trial("delta2d", "GA", t));
    folder.trials.push_back(Trial("maze 2d", "PSO", t));
  }
  const auto out =
      std::filesystem::temp_directory_path() / ("trajbench_ioh_" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  EXPECT_EQ(ExportIoh(folder, out), 4);

  const auto meta_path = out / "PSO" / "IOHprofiler_f2_maze_2d.json";
  ASSERT_TRUE(std::filesystem::exists(meta_path));
  EXPECT_FALSE(std::filesystem::exists(out / "PSO" / "IOHprofiler_f1_delta2d.json"));
  const auto meta = nlohmann::json::parse(std::ifstream(meta_path));
  EXPECT_EQ(meta["function_id"], 2);
  EXPECT_EQ(meta["maximization"], false);
  EXPECT_EQ(meta["algorithm"]["name"], "PSO");
  const auto& scenario = meta["scenarios"][0];
  EXPECT_EQ(scenario["dimension"], 2);
  ASSERT_EQ(scenario["runs"].size(), 2u);
  EXPECT_EQ(scenario["runs"][1]["seed"], 1001);
  EXPECT_EQ(scenario["runs"][1]["best"]["y"], 1.0);
  EXPECT_EQ(scenario["runs"][1]["best"]["evals"], 40);
  EXPECT_EQ(scenario["runs"][1]["evals"], 100);

  const auto lines = ReadLines(out / "PSO" / scenario["path"].get<std::string>());
  // Per run: a header, two improvements, and the final evaluation count.
  ASSERT_EQ(lines.size(), 8u);
  EXPECT_EQ(lines[0].rfind("\"function evaluation\"", 0), 0u);
  EXPECT_EQ(lines[1], "1 10 10 10 10");
  EXPECT_EQ(lines[3], "100 2 2 2 2");
  EXPECT_EQ(lines[6], "40 1 1 1 1");
  // No reference: no gap attribute.
  EXPECT_EQ(meta["experiment_attributes"].size(), 1u);
  EXPECT_EQ(meta["run_attributes"], nlohmann::json::array({"seed", "trial"}));
  std::filesystem::remove_all(out);
}

TEST(ExportIoh, CarriesTheReferenceBracketAndEachRunsGap) {
  ResultFolder folder;
  folder.problems = {"delta2d"};
  folder.algorithms = {"GA"};
  folder.info.spec_hash = "abc";
  ReferenceInfo r;
  r.lb = 0.5;
  r.ub = 0.8;
  r.certified = true;
  folder.info.problem_info["delta2d"].reference = r;
  for (int t = 0; t < 2; ++t) folder.trials.push_back(Trial("delta2d", "GA", t));  // 2, 1
  const auto out =
      std::filesystem::temp_directory_path() / ("trajbench_ioh_gap_" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  ASSERT_EQ(ExportIoh(folder, out), 2);
  const auto meta =
      nlohmann::json::parse(std::ifstream(out / "GA" / "IOHprofiler_f1_delta2d.json"));
  const auto& attributes = meta["experiment_attributes"];
  ASSERT_EQ(attributes.size(), 4u);
  EXPECT_EQ(attributes[1]["reference_lb"], 0.5);
  EXPECT_EQ(attributes[2]["reference_ub"], 0.8);
  EXPECT_EQ(attributes[3]["reference_certified"], true);
  EXPECT_EQ(meta["run_attributes"], nlohmann::json::array({"seed", "trial", "gap"}));
  const auto& runs = meta["scenarios"][0]["runs"];
  EXPECT_DOUBLE_EQ(runs[0]["gap"].get<double>(), (2.0 - 0.8) / 0.8);
  EXPECT_DOUBLE_EQ(runs[1]["gap"].get<double>(), (1.0 - 0.8) / 0.8);
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace trajbench
