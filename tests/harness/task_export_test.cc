#include "trajbench/harness/task_export.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "tests/support/test_support.h"
#include "trajbench/harness/runner.h"

namespace trajbench {
namespace {

using ::trajbench::test_support::ScratchDir;

nlohmann::json ReadJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// Each algorithm's best trial is exported as its trajectory, in the spec's order; problems
// that are not trajectories are skipped; a label that is no file name is made one.
TEST(ExportFolderTasks, ExportsEachAlgorithmsBestTrialOfEachTrajectoryTask) {
  ScratchDir scratch;
  ExperimentSpec spec;
  spec.trials = 4;
  spec.budget = 300;
  spec.problems = {{"maze2d", "maze/../a b"}, {"sphere"}};
  spec.algorithms = {{"random", "R2", {{"batch", 10}}}, {"random", "R1", {{"batch", 50}}}};
  RunExperimentToFolder(spec, Registries::Builtin(), scratch.path / "run", {.quiet = true});
  const ResultFolder folder = LoadResultFolder(scratch.path / "run");

  const auto exports = ExportFolderTasks(folder, Registries::Builtin(), scratch.path / "export");
  ASSERT_EQ(exports.size(), 1u);
  EXPECT_EQ(exports[0].problem, "maze/../a b");
  EXPECT_EQ(exports[0].directory, scratch.path / "export" / "maze_.._a_b");
  EXPECT_EQ(exports[0].trajectories, 2);
  const auto tasks = ReadJson(scratch.path / "export" / "tasks.json");
  ASSERT_EQ(tasks.size(), 1u);
  EXPECT_EQ(tasks[0]["directory"], "maze_.._a_b");

  const auto best = ReadJson(exports[0].directory / "best.json");
  ASSERT_EQ(best.size(), 2u);
  const std::vector<std::string> order = {"R2", "R1"};
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(best[k]["algorithm"], order[k]);
    const TrialRecord* lowest = nullptr;
    for (const auto& r : folder.trials) {
      if (r.problem == "maze/../a b" && r.algorithm == order[k] &&
          (!lowest || r.result.best_value < lowest->result.best_value))
        lowest = &r;
    }
    ASSERT_NE(lowest, nullptr);
    EXPECT_EQ(best[k]["trial"], lowest->trial);
    EXPECT_EQ(best[k]["seed"], lowest->seed);
    EXPECT_DOUBLE_EQ(best[k]["best_value"].get<double>(), lowest->result.best_value);
    const auto trajectory = ReadJson(exports[0].directory / best[k]["file"].get<std::string>());
    EXPECT_EQ(trajectory["x"].get<std::vector<double>>(), lowest->result.best_point);
    EXPECT_DOUBLE_EQ(trajectory["penalised_cost"].get<double>(), lowest->result.best_value);
  }
  for (const char* file : {"task.json", "free.json"})
    EXPECT_TRUE(std::filesystem::is_regular_file(exports[0].directory / file)) << file;

  // The maze at its default options has a committed reference: its UB trajectory
  // is exported beside the best ones, and evaluates to the manifest's UB.
  const auto& info = folder.info.problem_info.at("maze/../a b");
  ASSERT_TRUE(info.reference.has_value());
  const auto reference = ReadJson(exports[0].directory / "reference.json");
  EXPECT_EQ(reference["ub"].get<double>(), info.reference->ub);
  EXPECT_EQ(reference["file"], "trajectory_2.json");
  const auto trajectory = ReadJson(exports[0].directory / reference["file"].get<std::string>());
  EXPECT_NEAR(trajectory["penalised_cost"].get<double>(), info.reference->ub,
              1e-9 * info.reference->ub);
}

}  // namespace
}  // namespace trajbench
