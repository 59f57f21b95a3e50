#include "trajbench/harness/experiment.h"

#include <gtest/gtest.h>

#include "trajbench/core/error.h"

namespace trajbench {
namespace {

ExperimentSpec SmallSpec() {
  ExperimentSpec spec;
  spec.trials = 3;
  spec.budget = 500;
  spec.problems = {{"sphere"}, {"rastrigin", "rastrigin3", {{"dimension", 3}}}};
  spec.algorithms = {{"random"}};
  return spec;
}

TEST(Experiment, RunsEveryTrialWithDerivedSeeds) {
  const auto records = RunExperiment(SmallSpec(), Registries::Builtin());
  ASSERT_EQ(records.size(), 6u);
  EXPECT_EQ(records[3].problem, "rastrigin3");
  EXPECT_EQ(records[3].result.best_point.size(), 3u);
  EXPECT_EQ(records[4].seed, DeriveSeed(1, "rastrigin3", "random", 1));
  for (const auto& record : records) EXPECT_EQ(record.result.evaluations, 500);
}

TEST(Experiment, AddingAnEntryLeavesOtherResultsUnchanged) {
  const auto before = RunExperiment(SmallSpec(), Registries::Builtin());
  ExperimentSpec bigger = SmallSpec();
  bigger.problems.insert(bigger.problems.begin(), ProblemSpec{"ackley"});
  const auto after = RunExperiment(bigger, Registries::Builtin());
  ASSERT_EQ(after.size(), 9u);
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_EQ(before[i].result.best_value, after[i + 3].result.best_value);
  }
}

TEST(Experiment, RefusesBadSpecsBeforeAnyWork) {
  auto spec = SmallSpec();
  spec.algorithms = {{"simulated-annealing"}};
  EXPECT_THROW(RunExperiment(spec, Registries::Builtin()), InputError);
  spec = SmallSpec();
  spec.problems.push_back({"sphere"});
  EXPECT_THROW(RunExperiment(spec, Registries::Builtin()), InputError);
  spec = SmallSpec();
  spec.trials = 0;
  EXPECT_THROW(RunExperiment(spec, Registries::Builtin()), InputError);
  spec = SmallSpec();
  spec.algorithms[0].options = {{"batch", -3}};
  EXPECT_THROW(RunExperiment(spec, Registries::Builtin()), InputError);
}

}  // namespace
}  // namespace trajbench
