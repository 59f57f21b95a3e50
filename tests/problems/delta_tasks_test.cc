#include "trajbench/problems/delta_tasks.h"

#include <gtest/gtest.h>

#include "trajbench/core/error.h"
#include "trajbench/core/rng.h"
#include "trajbench/problems/detail/reference_cost.h"
#include "trajbench/problems/register.h"

namespace trajbench {
namespace {

std::unique_ptr<Problem> Create(const std::string& name, const nlohmann::json& options = {}) {
  ProblemRegistry registry("problem");
  RegisterBuiltinProblems(registry);
  return registry.Create(name, options.is_null() ? nlohmann::json::object() : options);
}

// The error of creating a task; coarse cells keep the workspace builds before the check quick.
std::string ErrorOf(const std::string& name, nlohmann::json options) {
  if (name != "maze2d") {
    if (!options.contains("cell_mm")) options["cell_mm"] = 20;
    if (!options.contains("resolution")) options["resolution"] = 3;
  }
  try {
    Create(name, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

template <int Dim>
void ExpectBlockedStraightLineAndAPathAround(const GridTrajectoryProblem<Dim>& problem,
                                             const std::vector<double>& detour) {
  std::array<double, Dim> start{}, end{};
  std::copy_n(problem.start().begin(), Dim, start.begin());
  std::copy_n(problem.end().begin(), Dim, end.begin());
  // The straight joint-space line from start to end meets the obstacle...
  EXPECT_FALSE(problem.SegmentInside(start, end));
  // ... while the free cells connect the two ends, and a 3-vertex detour is feasible, costed
  // without penalty.
  const CellGrid<Dim>& grid = problem.workspace();
  EXPECT_TRUE(Connected<Dim>(grid, grid.CellOf(start), grid.CellOf(end)));
  EXPECT_TRUE(problem.IsFeasible(detour));
  const TrajectoryReport report = problem.EvaluateDetailed(detour);
  EXPECT_TRUE(report.feasible);
  EXPECT_DOUBLE_EQ(problem.Evaluate(detour), report.cost);
}

// The fast cost and the paper-style reference (std::set of cells) agree on random candidates
// and on perturbations of a feasible one (which cross the workspace boundary often).
template <int Dim>
void ExpectReferenceAgrees(const GridTrajectoryProblem<Dim>& problem,
                           const std::vector<double>& detour) {
  Rng rng(21);
  const Bounds& b = problem.bounds();
  for (int i = 0; i < 200; ++i) {
    std::vector<double> x(detour.size());
    for (std::size_t j = 0; j < x.size(); ++j)
      x[j] = i % 2 ? rng.Uniform(b.lower[j], b.upper[j]) : detour[j] + rng.Normal(0.0, 4.0);
    EXPECT_DOUBLE_EQ(problem.Evaluate(x), detail::ReferencePenalisedCost<Dim>(problem, x));
  }
}

// Detours around the obstacle, the best of a random local search (400 000 evaluations; F' =
// 159.46 and 126.97): they graze the workspace's edge, as optima do.
const std::vector<double> kDetour2d = {-6.501907, 45.315199, 17.219431,
                                       55.795003, 51.779122, 21.221652};
const std::vector<double> kDetour3d = {22.975743,  8.183786,   -34.214390, -12.620108, 30.363402,
                                       -30.071009, -15.822687, 30.716564,  -30.319654};

TEST(Delta2d, PaperTaskWithObstacle) {
  const auto problem = Create("delta2d");
  const auto& task = dynamic_cast<const Delta2dProblem&>(*problem);
  EXPECT_EQ(task.dimension(), 6);
  EXPECT_EQ(task.start(), (std::vector<double>{-70, 20}));
  EXPECT_EQ(task.end(), (std::vector<double>{50, 0}));
  EXPECT_EQ(task.bounds().lower, std::vector<double>(6, -80.0));
  EXPECT_EQ(task.bounds().upper, std::vector<double>(6, 100.0));
  EXPECT_EQ(task.workspace().size(), (Cell<2>{180, 180}));
  ExpectBlockedStraightLineAndAPathAround<2>(task, kDetour2d);
  // The straight polyline pays p2 for each of its four segments.
  std::vector<double> straight;
  for (int i = 1; i <= 3; ++i) straight.insert(straight.end(), {-70 + 30.0 * i, 20 - 5.0 * i});
  const TrajectoryReport report = task.EvaluateDetailed(straight);
  EXPECT_FALSE(report.feasible);
  EXPECT_NEAR(report.cost, 120 + 0.1 * std::sqrt(120 * 120 + 20 * 20), 1e-9);
  ExpectReferenceAgrees<2>(task, kDetour2d);
}

TEST(Delta3d, PaperTaskWithObstacle) {
  const auto problem = Create("delta3d");
  const auto& task = dynamic_cast<const Delta3dProblem&>(*problem);
  EXPECT_EQ(task.dimension(), 9);
  EXPECT_NEAR(task.start()[0], 32.782341651754244, 1e-9);  // the IK of (250, 250, -500)
  EXPECT_NEAR(task.end()[1], 42.578413869172465, 1e-9);    // the IK of (-270, -270, -450)
  EXPECT_EQ(task.workspace().size(), (Cell<3>{180, 180, 180}));
  EXPECT_EQ(task.workspace().MemoryBytes(), 729000u);  // 180^3 bits
  ExpectBlockedStraightLineAndAPathAround<3>(task, kDetour3d);
  ExpectReferenceAgrees<3>(task, kDetour3d);
  // Batches are thread-count independent.
  Eigen::MatrixXd population(9, 64);
  Rng rng(2);
  for (Eigen::Index j = 0; j < 64; ++j)
    for (int i = 0; i < 9; ++i) population(i, j) = kDetour3d[i] + rng.Normal(0.0, 10.0);
  Eigen::VectorXd one(64), two(64);
  task.EvaluateBatch(population, one, 1);
  task.EvaluateBatch(population, two, 2);
  EXPECT_EQ(one, two);
}

TEST(DeltaTasks, RefuseEndpointsOutsideTheWorkspace) {
  EXPECT_EQ(ErrorOf("delta3d", {{"start", "0,0,-600"}}),
            "delta3d.start = (0, 0, -600) mm: inside the obstacle C = [-200, 250] x [-250, 200] "
            "x [-1000, -300] mm");
  EXPECT_EQ(ErrorOf("delta3d", {{"end", "0,0,-50"}}),
            "delta3d.end = (0, 0, -50) mm: outside the modelled output box [-700, 700] x [-700, "
            "700] x [-1000, -100] mm");
  EXPECT_NE(ErrorOf("delta3d", {{"end", "0,0,-200"}}).find("unreachable"), std::string::npos);
  const std::string in_band = ErrorOf("delta2d", {{"start", "0,0"}});
  EXPECT_NE(in_band.find("delta2d.start = (0, 0) deg: "), std::string::npos) << in_band;
  EXPECT_NE(in_band.find("inside the obstacle C"), std::string::npos) << in_band;
  const std::string beyond = ErrorOf("delta2d", {{"end", "50,120"}});
  EXPECT_NE(beyond.find("delta2d.end = (50, 120) deg: outside the grid"), std::string::npos)
      << beyond;
}

TEST(DeltaTasks, ValidateOptions) {
  EXPECT_EQ(ErrorOf("delta3d", {{"n", 0}}), "delta3d.n = 0: must be in [1, 100]");
  EXPECT_EQ(ErrorOf("delta2d", {{"obstacle", "1,2,3"}}),
            "delta2d.obstacle = [1, 2, 3]: must have 6 values");
  EXPECT_EQ(ErrorOf("delta2d", {{"obstacle", "0,0,0,-1,1,1"}}),
            "delta2d: obstacle = [0, 0, 0, -1, 1, 1]: needs x_min < x_max, y_min < y_max, "
            "z_min < z_max (mm)");
  EXPECT_EQ(ErrorOf("delta2d", {{"theta1", 120}}),
            "delta2d: theta1 = 120: must be in the drive range [-80, 100] deg");
  EXPECT_EQ(ErrorOf("delta3d", {{"epsilon", -1}}), "delta3d.epsilon = -1: must be >= 0");
}

TEST(DeltaTasks, OptionsReachTheProblem) {
  const auto problem =
      Create("delta2d", {{"n", 5}, {"resolution", 2}, {"epsilon", 0.5}, {"p1", 1}, {"p2", 100}});
  const auto& task = dynamic_cast<const Delta2dProblem&>(*problem);
  EXPECT_EQ(task.dimension(), 10);
  EXPECT_EQ(task.workspace().size(), (Cell<2>{90, 90}));
  EXPECT_DOUBLE_EQ(task.weights().epsilon, 0.5);
  EXPECT_DOUBLE_EQ(task.weights().p2, 100);
}

// An instance must need a detour and have one; both are refused before any trial,
// naming the option.
TEST(DeltaTasks, RefuseInstancesWithoutADetourOrWithoutAPath) {
  // The obstacle moved out of the way: the straight line is free.
  EXPECT_EQ(ErrorOf("delta2d", {{"obstacle", "600,600,-1000,700,700,-900"}}),
            "delta2d.obstacle = [600, 600, -1000, 700, 700, -900] (in the slice theta1 = 0 deg): "
            "the straight line from the start (-70.00, 20.00) to the end (50.00, 0.00) (deg) is "
            "free, so the task needs no detour; move the obstacle onto it or change an endpoint");
  const std::string low = ErrorOf("delta3d", {{"obstacle", "-700,-700,-1000,700,700,-650"}});
  EXPECT_NE(low.find("delta3d.obstacle = [-700, -700, -1000, 700, 700, -650]: the straight line "
                     "from the start (32.78, -39.78, 14.59)"),
            std::string::npos)
      << low;
  // A wall across the whole modelled box between the endpoints: no free path.
  EXPECT_EQ(ErrorOf("delta2d", {{"obstacle", "-20,-700,-1000,20,700,-100"}}),
            "delta2d.obstacle = [-20, -700, -1000, 20, 700, -100] (in the slice theta1 = 0 deg): "
            "no free path: the free cells do not connect the start (-70.00, 20.00) to the end "
            "(50.00, 0.00) (deg); move an endpoint or the obstacle");
  EXPECT_NE(ErrorOf("delta3d", {{"obstacle", "-20,-700,-1000,20,700,-100"}}).find("no free path"),
            std::string::npos);
}

}  // namespace
}  // namespace trajbench
