#include "trajbench/algorithms/staged.h"

#include <gtest/gtest.h>

#include "trajbench/algorithms/ga.h"
#include "trajbench/algorithms/nlopt_baselines.h"
#include "trajbench/core/error.h"
#include "trajbench/problems/benchmark_functions.h"

namespace trajbench {
namespace {

// What one stage saw.
struct StageRecord {
  Bounds box;
  std::vector<double> start;
  std::int64_t allowed = 0;  // evaluations the stage was allowed
};

// A probe: records each stage's box, start point and share, then evaluates `points_per_run`
// points of a fixed pattern (the box's centre first), or until its share runs out when
// `points_per_run` is 0, reporting EvaluationsPerRun accordingly.
class Probe final : public Algorithm {
 public:
  explicit Probe(std::vector<StageRecord>* stages, std::int64_t points_per_run = 0)
      : stages_(stages), points_per_run_(points_per_run) {}
  std::string_view name() const override { return "probe"; }
  std::optional<std::int64_t> EvaluationsPerRun(int) const override {
    if (points_per_run_ == 0) return {};
    return points_per_run_;
  }
  // Needs 100 evaluations to start, as a pagmo peer with a population of 100.
  void ValidateBudget(const Problem&, std::int64_t budget) const override {
    if (budget < 100) throw InputError("probe needs 100, the budget is " + std::to_string(budget));
  }

 protected:
  Termination Search(SearchContext& context) override {
    stages_->push_back({context.bounds,
                        {context.start_point.begin(), context.start_point.end()},
                        context.evaluator.remaining()});
    const Bounds& box = context.bounds;
    std::vector<double> x(box.dimension());
    for (std::int64_t k = 0; points_per_run_ == 0 || k < points_per_run_; ++k) {
      // The centre, then points at fractions 0.1, 0.2, ... of each axis.
      const double fraction = k == 0 ? 0.5 : 0.1 * static_cast<double>(k % 10);
      for (int i = 0; i < box.dimension(); ++i) {
        x[i] = box.lower[i] + fraction * (box.upper[i] - box.lower[i]);
      }
      context.evaluator.Evaluate(x);
    }
    return Termination::kIterationLimit;
  }

 private:
  std::vector<StageRecord>* stages_;
  std::int64_t points_per_run_;
};

// A sphere centred at (1, 1), near the corner of its box, so that clipping shows.
class CornerSphere final : public Problem {
 public:
  CornerSphere() : Problem("corner", {{-4, -4}, {1.05, 1.05}}) {}
  double Evaluate(std::span<const double> x) const override {
    return (x[0] - 1) * (x[0] - 1) + (x[1] - 1) * (x[1] - 1);
  }
};

TEST(Staged, ShrinksTheBoxAroundTheBestAndCarriesItOver) {
  std::vector<StageRecord> stages;
  auto staged = MakeStaged(std::make_unique<Probe>(&stages, 20), {.stages = 3, .shrink = 10});
  const CornerSphere problem;
  Rng rng(1);
  const RunResult result = staged->Run(problem, {.budget = 1000}, rng);
  ASSERT_EQ(stages.size(), 3u);
  EXPECT_EQ(result.evaluations, 60);
  EXPECT_EQ(result.termination, Termination::kIterationLimit);
  EXPECT_EQ(staged->EvaluationsPerRun(2), 60);

  // Stage 1: the full bounds, no start point.
  EXPECT_EQ(stages[0].box.lower, problem.bounds().lower);
  EXPECT_EQ(stages[0].box.upper, problem.bounds().upper);
  EXPECT_TRUE(stages[0].start.empty());
  // The probe's points on the diagonal: the best of stage 1 is at fraction 0.9 (x = 0.545).
  for (std::size_t k = 1; k < stages.size(); ++k) {
    const StageRecord& stage = stages[k];
    ASSERT_EQ(stage.start.size(), 2u);
    const double width = 5.05 / std::pow(10.0, static_cast<double>(k));
    for (int i = 0; i < 2; ++i) {
      // Centred on the carried-over best, 10 times narrower each stage, clipped to the bounds.
      EXPECT_DOUBLE_EQ(stage.box.lower[i], std::max(-4.0, stage.start[i] - width / 2));
      EXPECT_DOUBLE_EQ(stage.box.upper[i], std::min(1.05, stage.start[i] + width / 2));
    }
  }
  EXPECT_DOUBLE_EQ(stages[1].start[0], -4 + 0.9 * 5.05);
  // Stage 2's box [0.29, 0.80] holds the best at its own 0.9 point; stage 3 is centred there.
  EXPECT_DOUBLE_EQ(stages[2].start[0], stages[1].box.lower[0] +
                                           0.9 * (stages[1].box.upper[0] - stages[1].box.lower[0]));
  // The start point of each stage is the best so far, which the result reports at the end.
  EXPECT_LE(result.best_value, problem.Evaluate(stages[2].start));
}

TEST(Staged, ClipsTheBoxToTheOriginalBounds) {
  std::vector<StageRecord> stages;
  // Shrink 1: each stage as wide as the full box, so clipping must cut it.
  auto staged = MakeStaged(std::make_unique<Probe>(&stages, 20), {.stages = 2, .shrink = 1});
  const CornerSphere problem;
  Rng rng(1);
  staged->Run(problem, {.budget = 1000}, rng);
  ASSERT_EQ(stages.size(), 2u);
  EXPECT_EQ(stages[1].box.upper, problem.bounds().upper);
  EXPECT_GT(stages[1].box.lower[0], problem.bounds().lower[0]);
}

TEST(Staged, SplitsTheBudgetEquallyForAnAlgorithmWithoutItsOwnCount) {
  std::vector<StageRecord> stages;
  auto staged = MakeStaged(std::make_unique<Probe>(&stages), {.stages = 4});
  const CornerSphere problem;
  Rng rng(1);
  const RunResult result = staged->Run(problem, {.budget = 1001}, rng);
  ASSERT_EQ(stages.size(), 4u);
  EXPECT_EQ(stages[0].allowed, 250);
  EXPECT_EQ(stages[1].allowed, 250);
  EXPECT_EQ(stages[2].allowed, 250);
  EXPECT_EQ(stages[3].allowed, 251);  // the rest
  EXPECT_EQ(result.evaluations, 1001);
  EXPECT_EQ(result.termination, Termination::kBudgetExhausted);
  EXPECT_FALSE(staged->EvaluationsPerRun(2).has_value());
}

TEST(Staged, ChecksTheFirstStagesShareAgainstTheWrappedAlgorithm) {
  std::vector<StageRecord> stages;
  const CornerSphere problem;
  auto staged = MakeStaged(std::make_unique<Probe>(&stages), {.stages = 4});
  EXPECT_NO_THROW(staged->ValidateBudget(problem, 400));  // 100 per stage
  try {
    staged->ValidateBudget(problem, 399);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "probe needs 100, the budget is 99 (staged.stages = 4: the first stage gets "
                 "budget / stages = 99 of the 399)");
  }
  // A wrapped algorithm with its own count gets that count per stage, whatever the budget.
  auto fixed = MakeStaged(std::make_unique<Probe>(&stages, 20), {.stages = 4});
  EXPECT_NO_THROW(fixed->ValidateBudget(problem, 10));
  EXPECT_TRUE(stages.empty());  // nothing ran
}

TEST(Staged, StopsAtTheBudgetEvenMidStage) {
  std::vector<StageRecord> stages;
  auto staged = MakeStaged(std::make_unique<Probe>(&stages, 400), {.stages = 4});
  const CornerSphere problem;
  Rng rng(1);
  const RunResult result = staged->Run(problem, {.budget = 1000}, rng);
  EXPECT_EQ(stages.size(), 3u);
  EXPECT_EQ(result.evaluations, 1000);
  EXPECT_EQ(result.termination, Termination::kBudgetExhausted);
}

TEST(Staged, NestsWithoutLosingTheOuterLimit) {
  std::vector<StageRecord> stages;
  auto inner = MakeStaged(std::make_unique<Probe>(&stages), {.stages = 2});
  auto outer = MakeStaged(std::move(inner), {.stages = 2});
  EXPECT_EQ(outer->name(), "staged(staged(probe))");
  const CornerSphere problem;
  Rng rng(1);
  const RunResult result = outer->Run(problem, {.budget = 400}, rng);
  ASSERT_EQ(stages.size(), 4u);
  for (const auto& stage : stages) EXPECT_EQ(stage.allowed, 100);
  EXPECT_EQ(result.evaluations, 400);
}

TEST(Staged, RunsKTimesTheInnerCountForTheGa) {
  const TestFunctionProblem sphere(TestFunction::kSphere, 6);
  const GaOptions options{.population = 20, .generations = 10, .crossovers = 10};
  auto staged = MakeStaged(MakeGeneticAlgorithm(options), {});
  const std::int64_t per_run = 20 + 2 * 10 * 10;
  EXPECT_EQ(staged->EvaluationsPerRun(6), 4 * per_run);
  Rng rng(1);
  const RunResult result = staged->Run(sphere, {.budget = 4 * per_run}, rng);
  EXPECT_EQ(result.evaluations, 4 * per_run);
  EXPECT_EQ(result.termination, Termination::kIterationLimit);
}

TEST(StagedOptions, AreValidatedByName) {
  const auto message = [](const StagedOptions& options) {
    try {
      MakeStaged(std::make_unique<Probe>(nullptr), options);
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message({.stages = 0}), "staged.stages = 0: must be in [1, 100]");
  EXPECT_EQ(message({.shrink = 0.5}), "staged.shrink = 0.5: must be >= 1");
  EXPECT_EQ(message({}), "accepted");
  EXPECT_EQ(StagedOptions{}.stages, 4);
  EXPECT_EQ(StagedOptions{}.shrink, 100.0);
}

TEST(EvaluationsPerRun, IsTheNaturalCountOrNothing) {
  // What budget_from reads (harness/src/runner.cc): one run's own count, or none for an
  // algorithm that runs until its budget is spent.
  const auto ga = MakeGeneticAlgorithm({.population = 10, .generations = 5, .crossovers = 3});
  EXPECT_EQ(ga->EvaluationsPerRun(6), 10 + 2 * 3 * 5);
  EXPECT_EQ(MakeStaged(MakeGeneticAlgorithm({.population = 10, .generations = 5, .crossovers = 3}),
                       {.stages = 3})
                ->EvaluationsPerRun(6),
            3 * (10 + 2 * 3 * 5));
  EXPECT_FALSE(MakeNloptBaseline(NloptMethod::kCrs2, {})->EvaluationsPerRun(6).has_value());
}

}  // namespace
}  // namespace trajbench
