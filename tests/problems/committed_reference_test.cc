#include "trajbench/problems/committed_reference.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "trajbench/core/rng.h"
#include "trajbench/problems/delta_tasks.h"
#include "trajbench/problems/maze.h"
#include "trajbench/problems/register.h"
#include "trajbench/problems/trajectory_problem.h"

namespace trajbench {
namespace {

constexpr const char* kRegenerate =
    "the committed reference is stale (the task's geometry or cost changed): regenerate it "
    "with `make references` (trajbench reference TASK -o problems/references/TASK.json) and "
    "commit the new JSON";

ProblemRegistry Builtin() {
  ProblemRegistry registry("problem");
  RegisterBuiltinProblems(registry);
  return registry;
}

class CommittedReferenceTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    nlohmann::json resolved;
    problem_ = Builtin().Create(GetParam(), nlohmann::json::object(), &resolved);
    trajectory_ = dynamic_cast<const TrajectoryProblem*>(problem_.get());
    ASSERT_NE(trajectory_, nullptr);
    reference_ = FindCommittedReference(GetParam(), resolved);
    ASSERT_TRUE(reference_.has_value()) << "no committed reference for " << GetParam();
  }
  std::unique_ptr<Problem> problem_;
  const TrajectoryProblem* trajectory_ = nullptr;
  std::optional<CommittedReference> reference_;
};

TEST_P(CommittedReferenceTest, TrajectoryEvaluatesToTheCommittedUpperBound) {
  ASSERT_EQ(static_cast<int>(reference_->x.size()), problem_->dimension()) << kRegenerate;
  EXPECT_TRUE(problem_->IsFeasible(reference_->x)) << kRegenerate;
  EXPECT_EQ(problem_->Evaluate(reference_->x), reference_->ub) << kRegenerate;
  EXPECT_LE(reference_->lb, reference_->ub);
  EXPECT_TRUE(reference_->certified);
  ASSERT_TRUE(problem_->best_known_value().has_value());
  EXPECT_EQ(*problem_->best_known_value(), reference_->ub);
}

TEST_P(CommittedReferenceTest, SpecMatchesTheTask) {
  // The reference records the task's self-description; a change of geometry or cost shows.
  for (const auto& [source, json] : CommittedReferenceFiles()) {
    if (source != reference_->source) continue;
    const auto parameters = problem_->Describe();
    ASSERT_EQ(json["spec"].size(), parameters.size()) << kRegenerate;
    for (std::size_t i = 0; i < parameters.size(); ++i) {
      EXPECT_EQ(json["spec"][i]["name"], parameters[i].name) << kRegenerate;
      EXPECT_EQ(json["spec"][i]["value"], parameters[i].value) << kRegenerate;
    }
  }
}

// No feasible trajectory goes below the certified LB: thousands of random perturbations of
// the reference trajectory, at scales from a hair to the whole domain.
TEST_P(CommittedReferenceTest, RandomFeasibleTrajectoriesAreNotBelowTheLowerBound) {
  Rng rng(20261215);
  const auto& bounds = problem_->bounds();
  int feasible = 0;
  for (int trial = 0; trial < 200000 && feasible < 3000; ++trial) {
    const double scale = std::pow(10.0, -4.0 + 6.0 * rng.Uniform());
    std::vector<double> x = reference_->x;
    for (std::size_t k = 0; k < x.size(); ++k) {
      x[k] += scale * (2.0 * rng.Uniform() - 1.0);
      x[k] = std::clamp(x[k], bounds.lower[k], bounds.upper[k]);
    }
    if (!problem_->IsFeasible(x)) continue;
    ++feasible;
    ASSERT_GE(problem_->Evaluate(x), reference_->lb) << "trial " << trial;
  }
  EXPECT_GE(feasible, 2000);
}

// Every trial's best point of the committed quick baseline is not below the LB.
TEST_P(CommittedReferenceTest, BaselineBestPointsAreNotBelowTheLowerBound) {
  std::ifstream in(std::string(TRAJBENCH_SOURCE_DIR) +
                   "/experiments/baselines/paper-quick/trials.jsonl");
  ASSERT_TRUE(in);
  int checked = 0;
  for (std::string line; std::getline(in, line);) {
    const auto trial = nlohmann::json::parse(line);
    if (trial.value("problem_name", std::string()) != GetParam()) continue;
    const auto x = trial.value("best_point", std::vector<double>{});
    if (static_cast<int>(x.size()) != problem_->dimension() || !problem_->IsFeasible(x)) continue;
    EXPECT_GE(problem_->Evaluate(x), reference_->lb);
    EXPECT_GE(problem_->Evaluate(x), reference_->ub * (1.0 - reference_->gap) - 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

INSTANTIATE_TEST_SUITE_P(TrajectoryTasks, CommittedReferenceTest,
                         ::testing::Values("delta2d", "maze2d", "delta3d"));

TEST(CommittedReferenceLookupTest, ChangedInstanceHasNone) {
  const auto registry = Builtin();
  nlohmann::json resolved;
  const auto maze =
      registry.Create("maze2d", {{"seed", 7}}, &resolved);  // seed 2 is in trajbench-v1
  EXPECT_FALSE(FindCommittedReference("maze2d", resolved).has_value());
  EXPECT_FALSE(maze->best_known_value().has_value());
  EXPECT_FALSE(FindCommittedReference("no-such-task", nlohmann::json::object()).has_value());
}

TEST(CommittedReferenceLookupTest, ThreadsDoNotChangeTheInstance) {
  const auto registry = Builtin();
  nlohmann::json resolved;
  registry.Create("delta2d", {{"threads", 1}}, &resolved);
  EXPECT_TRUE(FindCommittedReference("delta2d", resolved).has_value());
}

}  // namespace
}  // namespace trajbench
