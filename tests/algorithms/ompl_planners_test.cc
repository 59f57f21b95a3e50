// The sampling-based planners (ompl_planners.h) and what they share (planning.h): the path
// reduction, the budget in segment checks, the two answers of a trial, the refusal of problems
// without a planning view, and repeatability whatever the thread count and trial order.
#include "trajbench/algorithms/ompl_planners.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "trajbench/algorithms/planning.h"
#include "trajbench/algorithms/register.h"
#include "trajbench/algorithms/restart.h"
#include "trajbench/core/error.h"
#include "trajbench/harness/registries.h"
#include "trajbench/harness/runner.h"
#include "trajbench/problems/benchmark_functions.h"
#include "trajbench/problems/committed_reference.h"
#include "trajbench/problems/register.h"

namespace trajbench {
namespace {

const std::vector<std::string>& PlannerNames() {
  static const std::vector<std::string> names = {
      "ompl-rrtstar",     "ompl-informed-rrtstar", "ompl-bitstar",   "ompl-prmstar",
      "ompl-lazyprmstar", "ompl-fmtstar",          "ompl-rrtconnect"};
  return names;
}

// A 10 x 10 box with a wall at x = 5 from y = 0 to y = 8.5: a segment is valid when it does
// not cross the wall; the segment cost is the Euclidean length, the penalty 100.
class WallView final : public PlanningView {
 public:
  explicit WallView(int n) : n_(n) {}
  int space_dimension() const override { return 2; }
  int free_vertices() const override { return n_; }
  const Bounds& space_box() const override { return box_; }
  std::span<const double> start_point() const override { return start_; }
  std::span<const double> goal_point() const override { return goal_; }
  bool PointValid(std::span<const double> q) const override { return q[0] != 5 || q[1] > 8.5; }
  bool SegmentValid(std::span<const double> a, std::span<const double> b) const override {
    ++checks;
    if ((a[0] - 5) * (b[0] - 5) > 0) return true;  // both on one side
    if (a[0] == b[0]) return PointValid(a) && PointValid(b);
    const double t = (5 - a[0]) / (b[0] - a[0]);
    return a[1] + t * (b[1] - a[1]) > 8.5;
  }
  double SegmentCost(std::span<const double> a, std::span<const double> b) const override {
    return std::hypot(b[0] - a[0], b[1] - a[1]);
  }
  double SegmentPenalty(std::span<const double>, std::span<const double>) const override {
    return 100;
  }
  mutable int checks = 0;

 private:
  int n_;
  Bounds box_{{0, 0}, {10, 10}};
  std::vector<double> start_{0, 0}, goal_{10, 0};
};

const std::vector<std::vector<double>> kWallPath = {{0, 0}, {1, 1}, {2, 2}, {4, 9},
                                                    {6, 9}, {8, 5}, {10, 0}};

TEST(ReducePath, KeepsTheCheapestValidSubsequenceOfAtMostNPlusOneSegments) {
  const WallView view(2);
  SegmentBudget budget(3, 1000);
  SegmentMemo memo(view, budget);
  // (0,0)-(4,9) is valid and cheaper than through (1,1), (2,2); (4,9)-(10,0) and
  // (4,9)-(8,5) cross the wall; (6,9)-(10,0) is valid.
  EXPECT_EQ(ReducePath(view, kWallPath, memo), (std::vector<double>{4, 9, 6, 9}));
  EXPECT_EQ(budget.used(), view.checks);  // every check was counted
  EXPECT_GT(budget.used(), 0);
  // A second reduction of the same path checks nothing again.
  const int before = view.checks;
  ReducePath(view, kWallPath, memo);
  EXPECT_EQ(view.checks, before);
}

TEST(ReducePath, PadsWithMidpointsOfTheCostliestValidSegments) {
  const WallView view(4);
  SegmentBudget budget(5, 1000);
  SegmentMemo memo(view, budget);
  // Three segments found; two midpoints: the first of the two longest, then the other.
  EXPECT_EQ(ReducePath(view, kWallPath, memo),
            (std::vector<double>{2, 4.5, 4, 9, 6, 9, 8, 4.5}));
}

TEST(ReducePath, CountsAnUnaffordableSegmentAsLeavingTheWorkspace) {
  const WallView view(2);
  SegmentBudget budget(3, 0);  // no check affordable
  SegmentMemo memo(view, budget);
  // Only the path's own segments are known valid: too many for n + 1 = 3, so the cheapest
  // penalised choice is taken, and nothing is checked.
  for (std::size_t i = 1; i < kWallPath.size(); ++i)
    memo.Remember(kWallPath[i - 1], kWallPath[i], true);
  const std::vector<double> x = ReducePath(view, kWallPath, memo);
  EXPECT_EQ(x.size(), 4u);
  EXPECT_EQ(view.checks, 0);
}

// A built-in problem with its defaults, and the lower bound committed for it.
std::unique_ptr<Problem> MakeProblem(const std::string& name,
                                     std::optional<CommittedReference>* reference = nullptr) {
  ProblemRegistry registry("problem");
  RegisterBuiltinProblems(registry);
  nlohmann::json resolved;
  auto problem = registry.Create(name, nlohmann::json::object(), &resolved);
  if (reference) *reference = FindCommittedReference(name, resolved);
  return problem;
}

TEST(OmplPlanners, RefuseAProblemWithoutAPlanningViewNamingBoth) {
  AlgorithmRegistry registry("algorithm");
  RegisterBuiltinAlgorithms(registry);
  const TestFunctionProblem sphere(TestFunction::kSphere, 6);
  for (const std::string& name : PlannerNames()) {
    const auto planner = registry.Create(name);
    try {
      planner->Validate(sphere);
      ADD_FAILURE() << name << " accepted the sphere";
    } catch (const InputError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find(name), std::string::npos) << message;
      EXPECT_NE(message.find("sphere"), std::string::npos) << message;
    }
  }
}

TEST(OmplPlanners, RefuseOptionsOutOfRange) {
  AlgorithmRegistry registry("algorithm");
  RegisterBuiltinAlgorithms(registry);
  EXPECT_THROW(registry.Create("ompl-rrtstar", {{"goal_bias", 1.5}}), InputError);
  EXPECT_THROW(registry.Create("ompl-bitstar", {{"samples_per_batch", 0}}), InputError);
  EXPECT_THROW(registry.Create("ompl-fmtstar", {{"samples", 1}}), InputError);
  EXPECT_THROW(registry.Create("ompl-rrtconnect", {{"range", -1}}), InputError);
  EXPECT_THROW(registry.Create("ompl-prmstar", {{"batch", 0}}), InputError);
  EXPECT_THROW(registry.Create("ompl-bitstar", {{"max_samples", -1}}), InputError);
  EXPECT_THROW(registry.Create("ompl-lazyprmstar", {{"milestones", 1}}), InputError);
  EXPECT_THROW(registry.Create("ompl-rrtstar", {{"neighbours", "kd"}}), InputError);
  EXPECT_THROW(registry.Create("ompl-bitstar", {{"neighbours", "linear"}}), InputError);
}

// One trial of every planner on delta2d: within the budget, in the box, the best point's value
// its F', the path as found not below the any-path lower bound, and the same result from a
// second run of the same object, from a run on 2 threads and from a run beside another trial
// in another thread.
TEST(OmplPlanners, KeepTheBudgetInSegmentChecksAndRepeatBitForBit) {
  std::optional<CommittedReference> reference;
  const auto problem = MakeProblem("delta2d", &reference);
  const PlanningView* view = PlanningViewOf(*problem);
  ASSERT_NE(view, nullptr);
  ASSERT_TRUE(reference.has_value());
  AlgorithmRegistry registry("algorithm");
  RegisterBuiltinAlgorithms(registry);
  constexpr std::int64_t kBudget = 600;
  const std::int64_t per = view->free_vertices() + 1;
  for (const std::string& name : PlannerNames()) {
    SCOPED_TRACE(name);
    const auto run = [&](int threads, std::uint64_t seed, std::optional<PlannedPath>* path) {
      const auto planner = registry.Create(name);
      Rng rng(seed);
      RunResult result = planner->Run(*problem, {.budget = kBudget, .threads = threads}, rng);
      *path = PlannedPathOf(*planner);
      return result;
    };
    std::optional<PlannedPath> path, path_two, path_beside;
    const RunResult one = run(1, 11, &path);
    ASSERT_NE(one.termination, Termination::kFailed) << one.message;
    ASSERT_TRUE(path.has_value());
    EXPECT_LE(one.evaluations, kBudget);
    EXPECT_LE(path->segment_checks, kBudget * per);
    EXPECT_GE(path->segment_checks / per, one.evaluations);
    // Every planner works until the budget is used (those that end on their own start
    // again): it stops with the final reduction's twentieth and one evaluation left.
    EXPECT_EQ(one.termination, Termination::kBudgetExhausted);
    EXPECT_GE(path->segment_checks, kBudget * per * 19 / 20 - per);
    EXPECT_TRUE(problem->bounds().Contains(one.best_point));
    EXPECT_EQ(one.best_value, problem->Evaluate(one.best_point));
    if (path->vertices > 0) {
      EXPECT_GE(path->cost, reference->lb);
    }
    // Another trial runs in another thread meanwhile: OMPL's process-wide seeding must not
    // reach this trial's draws.
    RunResult beside_other;
    std::thread other([&] {
      std::optional<PlannedPath> ignored;
      beside_other = run(1, 12, &ignored);
    });
    const RunResult two = run(2, 11, &path_two);
    other.join();
    const RunResult beside = run(1, 11, &path_beside);
    for (const RunResult* again : {&two, &beside}) {
      EXPECT_EQ(again->best_point, one.best_point);
      EXPECT_EQ(again->best_value, one.best_value);
      EXPECT_EQ(again->trace, one.trace);
      EXPECT_EQ(again->evaluations, one.evaluations);
    }
    EXPECT_EQ(path_two, path);
    EXPECT_EQ(path_beside, path);
  }
}

// The planners that end on their own (LazyPRM* at its roadmap size, FMT* after its search,
// RRT-Connect at its first path, BIT* at max_samples) start again until the budget is used,
// and their traces record the improvements of the later passes; bit for bit again.
TEST(OmplPlanners, PlannersThatEndOnTheirOwnStartAgainUntilTheBudgetIsUsed) {
  const auto problem = MakeProblem("delta2d");
  const PlanningView* view = PlanningViewOf(*problem);
  ASSERT_NE(view, nullptr);
  AlgorithmRegistry registry("algorithm");
  RegisterBuiltinAlgorithms(registry);
  constexpr std::int64_t kBudget = 3000;
  const std::int64_t per = view->free_vertices() + 1;
  const std::vector<std::pair<std::string, nlohmann::json>> planners = {
      {"ompl-lazyprmstar", {{"milestones", 200}}},
      {"ompl-fmtstar", {{"samples", 100}}},
      {"ompl-rrtconnect", nlohmann::json::object()},
      {"ompl-bitstar", {{"max_samples", 300}}}};
  for (const auto& [name, options] : planners) {
    SCOPED_TRACE(name);
    const auto run = [&](int threads, std::optional<PlannedPath>* path) {
      const auto planner = registry.Create(name, options);
      Rng rng(5);
      RunResult result = planner->Run(*problem, {.budget = kBudget, .threads = threads}, rng);
      *path = PlannedPathOf(*planner);
      return result;
    };
    std::optional<PlannedPath> path, path_two;
    const RunResult one = run(1, &path);
    ASSERT_TRUE(path.has_value());
    EXPECT_EQ(one.termination, Termination::kBudgetExhausted);
    EXPECT_GE(path->segment_checks, kBudget * per * 19 / 20 - per);
    EXPECT_GE(one.evaluations, kBudget * 9 / 10);
    // The straight line, the first pass's path and at least one later improvement, each
    // better than the one before; the last is the best point's value.
    ASSERT_GE(one.trace.size(), 3u);
    for (std::size_t i = 1; i < one.trace.size(); ++i) {
      EXPECT_LT(one.trace[i].best_value, one.trace[i - 1].best_value);
      EXPECT_GT(one.trace[i].evaluations, one.trace[i - 1].evaluations);
    }
    EXPECT_EQ(one.trace.back().best_value, one.best_value);
    EXPECT_EQ(one.best_value, problem->Evaluate(one.best_point));
    const RunResult two = run(2, &path_two);
    EXPECT_EQ(two.best_point, one.best_point);
    EXPECT_EQ(two.trace, one.trace);
    EXPECT_EQ(path_two, path);
  }
}

// Under a restart policy (a suite's, for an added algorithm) a planner, which spends its
// budget, runs once: its path as found is the wrapper's.
TEST(OmplPlanners, ARestartPolicyKeepsThePlannersPathAsFound) {
  const auto problem = MakeProblem("delta2d");
  AlgorithmRegistry registry("algorithm");
  RegisterBuiltinAlgorithms(registry);
  const auto wrapped = MakeRestarting(
      [&](int, std::int64_t) { return registry.Create("ompl-rrtstar"); }, RestartOptions{});
  const auto alone = registry.Create("ompl-rrtstar");
  Rng rng_wrapped(9), rng_alone(9);
  const RunResult a = wrapped->Run(*problem, {.budget = 400, .threads = 1}, rng_wrapped);
  const RunResult b = alone->Run(*problem, {.budget = 400, .threads = 1}, rng_alone);
  EXPECT_EQ(a.best_value, b.best_value);
  EXPECT_EQ(RestartsOf(*wrapped), 0);
  ASSERT_TRUE(PlannedPathOf(*wrapped).has_value());
  EXPECT_EQ(PlannedPathOf(*wrapped), PlannedPathOf(*alone));
}

// The grid's nearest neighbours are exact: every planner that can choose gives the same
// trial with the exhaustive search.
TEST(OmplPlanners, GridAndExhaustiveNeighboursGiveTheSameTrial) {
  const auto problem = MakeProblem("maze2d");
  AlgorithmRegistry registry("algorithm");
  RegisterBuiltinAlgorithms(registry);
  for (const char* name :
       {"ompl-rrtstar", "ompl-informed-rrtstar", "ompl-prmstar", "ompl-lazyprmstar",
        "ompl-fmtstar", "ompl-rrtconnect"}) {
    SCOPED_TRACE(name);
    const auto run = [&](const std::string& neighbours, std::optional<PlannedPath>* path) {
      const auto planner = registry.Create(name, {{"neighbours", neighbours}});
      Rng rng(3);
      RunResult result = planner->Run(*problem, {.budget = 400, .threads = 1}, rng);
      *path = PlannedPathOf(*planner);
      return result;
    };
    std::optional<PlannedPath> grid_path, linear_path;
    const RunResult grid = run("grid", &grid_path);
    const RunResult linear = run("linear", &linear_path);
    EXPECT_EQ(grid.best_point, linear.best_point);
    EXPECT_EQ(grid.trace, linear.trace);
    EXPECT_EQ(grid_path, linear_path);
    ASSERT_TRUE(grid_path.has_value());
    EXPECT_GT(grid_path->vertices, 0);  // a path was found: the comparison says something
  }
}

// Every planner trial of a run: the recorded best point's value is its F' (what `trajbench
// eval` computes), the path as found is never below the task's any-path lower bound, and the
// records are the same on 1 and 2 threads.
TEST(OmplPlanners, EveryTrialOfARunMeetsTheLowerBoundAndRepeatsOnTwoThreads) {
  ExperimentSpec spec;
  spec.trials = 2;
  spec.budget = 500;
  spec.problems = {{"delta2d"}, {"maze2d"}};
  for (const std::string& name : PlannerNames()) spec.algorithms.push_back({name});
  const auto one = RunExperiment(spec, Registries::Builtin());
  spec.threads = 2;
  const auto two = RunExperiment(spec, Registries::Builtin());
  ASSERT_EQ(one.size(), two.size());
  ASSERT_EQ(one.size(), 2u * 2u * PlannerNames().size());
  int found = 0;
  for (std::size_t i = 0; i < one.size(); ++i) {
    const TrialRecord& record = one[i];
    SCOPED_TRACE(record.problem + " " + record.algorithm + " " + std::to_string(record.trial));
    ASSERT_TRUE(record.path.has_value());
    std::optional<CommittedReference> reference;
    const auto problem = MakeProblem(record.problem_name, &reference);
    EXPECT_EQ(record.result.best_value, problem->Evaluate(record.result.best_point));
    ASSERT_TRUE(reference.has_value());
    if (record.path->vertices > 0) {
      ++found;
      EXPECT_GE(record.path->cost, reference->lb);
    }
    auto a = ToJson(record);
    auto b = ToJson(two[i]);
    a.erase("wall_seconds");
    b.erase("wall_seconds");
    EXPECT_EQ(a, b);
  }
  EXPECT_GT(found, 0);
}

}  // namespace
}  // namespace trajbench
