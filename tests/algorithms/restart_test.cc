#include "trajbench/algorithms/restart.h"

#include <gtest/gtest.h>

#include <vector>

#include "trajbench/core/error.h"
#include "trajbench/problems/benchmark_functions.h"

namespace trajbench {
namespace {

// Evaluates `points` uniform random points of the box (or until the budget ends), then stops
// as converged; records the population it was built with and the evaluations left at its start.
class StopsEarly final : public Algorithm {
 public:
  StopsEarly(std::int64_t points, std::int64_t population, std::vector<std::int64_t>* populations,
             std::vector<std::int64_t>* starts)
      : points_(points), population_(population), populations_(populations), starts_(starts) {}
  std::string_view name() const override { return "stops-early"; }

 protected:
  Termination Search(SearchContext& context) override {
    if (populations_) populations_->push_back(population_);
    if (starts_) starts_->push_back(context.evaluator.used());
    std::vector<double> x(context.bounds.dimension());
    for (std::int64_t k = 0; k < points_; ++k) {
      for (int i = 0; i < context.bounds.dimension(); ++i)
        x[i] = context.rng.Uniform(context.bounds.lower[i], context.bounds.upper[i]);
      context.evaluator.Evaluate(x);
    }
    return Termination::kConverged;
  }

 private:
  std::int64_t points_, population_;
  std::vector<std::int64_t>* populations_;
  std::vector<std::int64_t>* starts_;
};

const TestFunctionProblem kSphere(TestFunction::kSphere, 3);

TEST(Restart, RestartsUntilTheBudgetIsSpentInOneTrace) {
  std::vector<std::int64_t> starts;
  auto restarting = MakeRestarting(
      [&](int, std::int64_t) { return std::make_unique<StopsEarly>(150, 10, nullptr, &starts); },
      {});
  Rng rng(7);
  const RunResult result = restarting->Run(kSphere, {.budget = 1000}, rng);
  EXPECT_EQ(result.evaluations, 1000);
  EXPECT_EQ(result.termination, Termination::kBudgetExhausted);
  EXPECT_EQ(RestartsOf(*restarting), 6);  // 7 runs of 150, the last cut at 100
  EXPECT_EQ(starts, (std::vector<std::int64_t>{0, 150, 300, 450, 600, 750, 900}));
  // One trace over every run: improvements only, in order, its last point the best.
  ASSERT_FALSE(result.trace.empty());
  for (std::size_t i = 1; i < result.trace.size(); ++i) {
    EXPECT_GT(result.trace[i].evaluations, result.trace[i - 1].evaluations);
    EXPECT_LT(result.trace[i].best_value, result.trace[i - 1].best_value);
  }
  EXPECT_EQ(result.trace.back().best_value, result.best_value);

  // The first run is the unwrapped algorithm's own: the same stream, the same trace.
  StopsEarly alone(150, 10, nullptr, nullptr);
  Rng same(7);
  const RunResult unwrapped = alone.Run(kSphere, {.budget = 1000}, same);
  EXPECT_EQ(unwrapped.evaluations, 150);
  std::vector<TracePoint> prefix;
  for (const auto& point : result.trace)
    if (point.evaluations <= 150) prefix.push_back(point);
  EXPECT_EQ(prefix, unwrapped.trace);
  EXPECT_LE(result.best_value, unwrapped.best_value);
}

TEST(Restart, IsDeterministicAndChangesNothingOfARunThatSpendsItsBudget) {
  const auto make = [](std::int64_t points) {
    return MakeRestarting(
        [points](int, std::int64_t) {
          return std::make_unique<StopsEarly>(points, 10, nullptr, nullptr);
        },
        {});
  };
  Rng a(3), b(3);
  const RunResult first = make(150)->Run(kSphere, {.budget = 1000}, a);
  const RunResult second = make(150)->Run(kSphere, {.budget = 1000}, b);
  EXPECT_EQ(first.trace, second.trace);
  EXPECT_EQ(first.best_point, second.best_point);

  // 2000 points never fit in 1000: the one run is cut by the budget, no restart.
  auto whole = make(2000);
  Rng c(3), d(3);
  const RunResult wrapped = whole->Run(kSphere, {.budget = 1000}, c);
  StopsEarly alone(2000, 10, nullptr, nullptr);
  const RunResult unwrapped = alone.Run(kSphere, {.budget = 1000}, d);
  EXPECT_EQ(RestartsOf(*whole), 0);
  EXPECT_EQ(wrapped.trace, unwrapped.trace);
  EXPECT_EQ(wrapped.best_point, unwrapped.best_point);
  EXPECT_EQ(wrapped.termination, unwrapped.termination);
}

TEST(Restart, GrowsThePopulationByItsFactorUpToWhatIsLeft) {
  EXPECT_EQ(RestartPopulation(13, 2, 0, 1000), 13);
  EXPECT_EQ(RestartPopulation(13, 2, 3, 1000), 104);
  EXPECT_EQ(RestartPopulation(13, 1.5, 1, 1000), 19);
  EXPECT_EQ(RestartPopulation(13, 2, 10, 1000), 1000);    // 13312 > what is left
  EXPECT_EQ(RestartPopulation(13, 2, 5000, 1000), 1000);  // 2^5000 overflows to inf

  std::vector<std::int64_t> populations;
  const RestartOptions ipop{.population_factor = 2};
  auto restarting = MakeRestarting(
      [&](int k, std::int64_t remaining) {
        const std::int64_t population =
            RestartPopulation(10, ipop.population_factor, k, remaining < 0 ? 10 : remaining);
        return std::make_unique<StopsEarly>(population * 5, population, &populations, nullptr);
      },
      ipop);
  Rng rng(1);
  const RunResult result = restarting->Run(kSphere, {.budget = 1000}, rng);
  EXPECT_EQ(result.evaluations, 1000);
  // Runs of 50, 100, 200 and 400 evaluations, then a fifth (population 160) cut by the budget.
  EXPECT_EQ(populations, (std::vector<std::int64_t>{10, 20, 40, 80, 160}));
  EXPECT_EQ(RestartsOf(*restarting), 4);
}

TEST(Restart, AnAlgorithmThatEvaluatesNothingDoesNotLoop) {
  auto restarting = MakeRestarting(
      [](int, std::int64_t) { return std::make_unique<StopsEarly>(0, 1, nullptr, nullptr); }, {});
  Rng rng(1);
  const RunResult result = restarting->Run(kSphere, {.budget = 100}, rng);
  EXPECT_EQ(result.evaluations, 0);
  EXPECT_EQ(RestartsOf(*restarting), 0);
}

TEST(Restart, OptionsAreCheckedAndRoundTrip) {
  EXPECT_EQ(ToJson(RestartOptionsFromJson(nlohmann::json::object())),
            (nlohmann::json{{"population_factor", 1.0}}));
  EXPECT_EQ(RestartOptionsFromJson({{"population_factor", 2}}).population_factor, 2.0);
  try {
    RestartOptionsFromJson({{"population_factor", 0.5}});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("restart.population_factor = 0.5"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(RestartOptionsFromJson({{"factor", 2}}), InputError);
}

}  // namespace
}  // namespace trajbench
