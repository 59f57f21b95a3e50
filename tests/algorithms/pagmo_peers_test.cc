// The pagmo2 peers (algorithms/src/pagmo_*.cc) beyond the conformance suite: the start point,
// NaN, exceptions, the budget in the middle of a generation, pagmo's ranges and a population
// larger than the budget.
#include "trajbench/algorithms/pagmo_peers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "trajbench/algorithms/register.h"
#include "trajbench/core/error.h"
#include "trajbench/problems/benchmark_functions.h"

namespace trajbench {
namespace {

const AlgorithmRegistry& Peers() {
  static const AlgorithmRegistry registry = [] {
    AlgorithmRegistry r("algorithm");
    RegisterPagmoPeers(r);
    return r;
  }();
  return registry;
}

// A sphere that counts its calls, can throw at a given call and returns NaN on a half-space.
class ScriptedSphere final : public Problem {
 public:
  explicit ScriptedSphere(std::int64_t throw_at = -1, bool nan_left = false)
      : Problem("scripted", {std::vector<double>(4, -5), std::vector<double>(4, 5)}),
        throw_at_(throw_at),
        nan_left_(nan_left) {}
  double Evaluate(std::span<const double> x) const override {
    const std::int64_t call = calls_.fetch_add(1) + 1;
    if (call == throw_at_)
      throw std::runtime_error("the cost broke at call " + std::to_string(call));
    if (nan_left_ && x[0] < 0) return std::numeric_limits<double>::quiet_NaN();
    double sum = 0;
    for (double v : x) sum += (v - 1) * (v - 1);
    return sum;
  }
  std::int64_t calls() const { return calls_.load(); }

 private:
  std::int64_t throw_at_;
  bool nan_left_;
  mutable std::atomic<std::int64_t> calls_{0};
};

TEST(PagmoPeers, RegistersThirteenAlgorithms) {
  const std::vector<std::string> expected = {
      "pagmo-bee_colony", "pagmo-cmaes", "pagmo-de",  "pagmo-de1220",
      "pagmo-gwo",        "pagmo-ihs",   "pagmo-pso", "pagmo-pso_gen",
      "pagmo-sade",       "pagmo-sea",   "pagmo-sga", "pagmo-simulated_annealing",
      "pagmo-xnes"};
  auto names = Peers().Names();
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, expected);
  AlgorithmRegistry builtin("algorithm");
  RegisterBuiltinAlgorithms(builtin);
  for (const auto& name : expected) EXPECT_NO_THROW(builtin.Get(name)) << name;
}

TEST(PagmoPeers, StopAtTheBudgetInTheMiddleOfAGeneration) {
  // 20 + 20 k + 7 evaluations: the budget ends 7 individuals into a generation.
  const nlohmann::json no_tolerance = {{"ftol", 0}, {"xtol", 0}};
  for (const auto& [name, options] : {std::pair{"pagmo-cmaes", no_tolerance},
                                      {"pagmo-de", no_tolerance},
                                      {"pagmo-pso", nlohmann::json::object()},
                                      {"pagmo-sga", nlohmann::json::object()},
                                      {"pagmo-gwo", nlohmann::json::object()}}) {
    const ScriptedSphere sphere;
    auto algorithm = Peers().Create(name, options);
    Rng rng(1);
    const RunResult result = algorithm->Run(sphere, {.budget = 20 + 20 * 13 + 7}, rng);
    EXPECT_EQ(result.termination, Termination::kBudgetExhausted) << name << ": " << result.message;
    EXPECT_EQ(result.evaluations, 287) << name;
    EXPECT_EQ(sphere.calls(), 287) << name;
  }
}

TEST(PagmoPeers, PutTheStartPointInTheFirstPopulation) {
  // The start point is the optimum: it is the first evaluation, and the best of the run.
  const ScriptedSphere sphere;
  const std::vector<double> optimum(4, 1.0);
  for (const auto& name : Peers().Names()) {
    auto algorithm = Peers().Create(name);
    Evaluator evaluator(sphere, 500);
    Rng rng(2);
    SearchContext context{evaluator, sphere.bounds(), rng, optimum};
    try {
      algorithm->Minimize(context);
    } catch (const BudgetExhausted&) {
    }
    ASSERT_FALSE(evaluator.trace().empty()) << name;
    EXPECT_EQ(evaluator.trace().front().evaluations, 1) << name;
    EXPECT_EQ(evaluator.best_value(), 0.0) << name;
    EXPECT_EQ(evaluator.best_point(), optimum) << name;
  }
}

TEST(PagmoPeers, NanCostsNeverBecomeTheBest) {
  for (const auto& name : Peers().Names()) {
    const ScriptedSphere sphere(-1, /*nan_left=*/true);
    auto algorithm = Peers().Create(name);
    Rng rng(3);
    const RunResult result = algorithm->Run(sphere, {.budget = 2000}, rng);
    ASSERT_NE(result.termination, Termination::kFailed) << name << ": " << result.message;
    EXPECT_TRUE(std::isfinite(result.best_value)) << name;
    EXPECT_GE(result.best_point[0], 0.0) << name;
  }
}

TEST(PagmoPeers, NeverLoseTheProblemsException) {
  for (const auto& name : Peers().Names()) {
    const ScriptedSphere sphere(/*throw_at=*/57);
    auto algorithm = Peers().Create(name);
    Rng rng(4);
    const RunResult result = algorithm->Run(sphere, {.budget = 2000}, rng);
    EXPECT_EQ(result.termination, Termination::kFailed) << name;
    EXPECT_EQ(result.message, "the cost broke at call 57") << name;
    EXPECT_EQ(result.evaluations, 56) << name;
  }
}

TEST(PagmoPeers, StopWhenAskedToStop) {
  // The stop flag (Ctrl-C) is set during the 30th evaluation: the run ends there, as stopped.
  std::atomic<bool> stop{false};
  class StoppingSphere final : public Problem {
   public:
    explicit StoppingSphere(std::atomic<bool>& flag)
        : Problem("stopping", {std::vector<double>(3, -1), std::vector<double>(3, 1)}),
          flag_(flag) {}
    double Evaluate(std::span<const double> x) const override {
      if (++calls_ == 30) flag_ = true;
      return x[0] * x[0];
    }

   private:
    std::atomic<bool>& flag_;
    mutable std::atomic<int> calls_{0};
  } sphere(stop);
  auto algorithm = Peers().Create("pagmo-de");
  Rng rng(5);
  const RunResult result = algorithm->Run(sphere, {.budget = 2000, .stop = &stop}, rng);
  EXPECT_EQ(result.termination, Termination::kStopped) << result.message;
  EXPECT_EQ(result.evaluations, 30);
}

TEST(PagmoPeers, SayWhenThePopulationIsLargerThanTheBudget) {
  const ScriptedSphere sphere;
  auto algorithm = Peers().Create("pagmo-sade", {{"population", 50}});
  Rng rng(6);
  const RunResult result = algorithm->Run(sphere, {.budget = 30}, rng);
  EXPECT_EQ(result.termination, Termination::kFailed);
  EXPECT_EQ(result.message,
            "pagmo-sade: population = 50 is larger than the budget (30 evaluations left): pagmo "
            "evaluates a whole population before its first generation; lower the population or "
            "raise the budget");
  EXPECT_EQ(sphere.calls(), 0);
}

// The same refusal before any trial (the harness calls ValidateBudget with each problem's
// budget), for every peer: a population of 8 needs a budget of 8.
TEST(PagmoPeers, RefuseAPopulationLargerThanTheBudgetBeforeTheRun) {
  const ScriptedSphere sphere;
  for (const auto& name : Peers().Names()) {
    auto algorithm = Peers().Create(name, {{"population", 8}});
    EXPECT_NO_THROW(algorithm->ValidateBudget(sphere, 8)) << name;
    try {
      algorithm->ValidateBudget(sphere, 7);
      ADD_FAILURE() << name << ": accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()),
                name +
                    ".population = 8: needs a budget of at least 8 evaluations, and the "
                    "budget is 7: pagmo evaluates the whole population before its first "
                    "generation; lower the population or raise the budget");
    }
  }
  EXPECT_EQ(sphere.calls(), 0);
}

// pagmo's own ranges, refused by trajbench's rules with the option and the range.
TEST(PagmoPeers, RefuseOptionsOutsidePagmosRanges) {
  const struct {
    const char* name;
    nlohmann::json options;
    const char* message;
  } refused[] = {
      {"pagmo-cmaes", {{"population", 4}}, "pagmo-cmaes.population = 4: must be >= 5"},
      {"pagmo-cmaes",
       {{"cc", -0.5}},
       "pagmo-cmaes: cc = -0.5: must be -1 (pagmo's automatic value) or in [0, 1]"},
      {"pagmo-xnes",
       {{"sigma0", 0}},
       "pagmo-xnes: sigma0 = 0: must be -1 (pagmo's automatic value) or in (0, 1]"},
      {"pagmo-de", {{"F", 1.5}}, "pagmo-de.F = 1.5: must be in [0, 1]"},
      {"pagmo-de", {{"variant", 11}}, "pagmo-de.variant = 11: must be in [1, 10]"},
      {"pagmo-sade", {{"population", 6}}, "pagmo-sade.population = 6: must be >= 7"},
      {"pagmo-de1220",
       {{"allowed_variants", {2, 19}}},
       "pagmo-de1220: allowed_variants = [2, 19]: each must be an integer in [1, 18]"},
      {"pagmo-pso", {{"eta1", 4.5}}, "pagmo-pso.eta1 = 4.5: must be in [0, 4]"},
      {"pagmo-gwo", {{"population", 2}}, "pagmo-gwo.population = 2: must be >= 3"},
      {"pagmo-sga", {{"param_s", 30}}, "pagmo-sga: param_s = 30: must be <= population (20)"},
      {"pagmo-sga",
       {{"crossover", "sbx"}, {"population", 21}},
       "pagmo-sga: population = 21: must be even with sbx crossover"},
      {"pagmo-sga",
       {{"mutation", "gaussian"}, {"param_m", 2}},
       "pagmo-sga: param_m = 2: must be in [0, 1] with gaussian mutation"},
      {"pagmo-simulated_annealing",
       {{"Tf", 20}},
       "pagmo-simulated_annealing: Tf = 20: must be <= Ts (10)"},
      {"pagmo-ihs",
       {{"ppar_min", 0.995}},
       "pagmo-ihs: ppar_min = 0.995: must be <= ppar_max (0.99)"},
  };
  for (const auto& c : refused) {
    try {
      Peers().Create(c.name, c.options);
      ADD_FAILURE() << c.name << " " << c.options.dump() << " was accepted";
    } catch (const InputError& error) {
      EXPECT_EQ(std::string(error.what()), c.message);
    }
  }
}

}  // namespace
}  // namespace trajbench
