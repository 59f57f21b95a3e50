// One test body over every algorithm that RegisterBuiltinAlgorithms registers, each also
// wrapped in staged refinement (after OMPL's TestPlanner): registering an algorithm adds it
// here with no new test code. The table below may give an algorithm smaller populations so
// the suite stays fast; an algorithm without an entry runs with its defaults.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "tests/support/test_support.h"
#include "trajbench/algorithms/register.h"
#include "trajbench/algorithms/staged.h"
#include "trajbench/core/error.h"
#include "trajbench/problems/benchmark_functions.h"

// Counts heap allocations, to show that the steady state allocates nothing. Replacing malloc
// in the test program catches both operator new and Eigen's aligned_malloc. Not under
// AddressSanitizer or ThreadSanitizer, which own malloc (clang 14 names TSan by __has_feature
// only; replacing malloc under it crashes the runtime's start).
#if !defined(__SANITIZE_ADDRESS__) && !defined(TRAJBENCH_TSAN_BUILD)
#define TRAJBENCH_COUNT_ALLOCATIONS 1
namespace {
std::atomic<bool> counting_allocations{false};
std::atomic<long> allocations{0};
}  // namespace
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) {
  if (counting_allocations.load(std::memory_order_relaxed)) {
    allocations.fetch_add(1, std::memory_order_relaxed);
  }
  return __libc_malloc(size);
}
#endif

namespace trajbench {
namespace {

// Per-algorithm settings for the suite. `options` shrink the populations (H, S) so that runs
// of a few thousand evaluations go through many generations, and bound W so that a staged
// run (4 stages of one inner run each) fits the budgets below.
struct Tuning {
  nlohmann::json options = nlohmann::json::object();
  // Whether the algorithm should get within 1e-6 of the sphere's optimum in kSphereBudget
  // evaluations. Random search is the floor, not an optimiser: it would need ~1e14 samples.
  bool solves_sphere = true;
  // Whether it needs staged refinement for that: ESCH's Cauchy mutation spans the whole box,
  // which stalls near 1e-4 on the full bounds; a narrowed stage gets it there.
  bool sphere_needs_stages = false;
  // Why it does not solve the sphere (printed when the check is skipped).
  std::string why_not_sphere = "it is not expected to";
  // The first population of a pagmo peer: pagmo evaluates a whole population before its first
  // generation, so a run refuses, naming both, a budget (or a stage's share) below it.
  int first_population = 0;
  // Whether the algorithm allocates nothing once running; pagmo's fitness interface returns a
  // new std::vector per evaluation (and copies the decision vector), which is pagmo's memory.
  bool allocation_free = true;
};

// A pagmo peer with its default population (20; 1 for simulated annealing).
Tuning Pagmo(int population = 20, bool solves_sphere = true, std::string why_not_sphere = {},
             bool sphere_needs_stages = false) {
  Tuning tuning;
  tuning.solves_sphere = solves_sphere;
  tuning.sphere_needs_stages = sphere_needs_stages;
  tuning.why_not_sphere = std::move(why_not_sphere);
  tuning.first_population = population;
  tuning.allocation_free = false;
  return tuning;
}

const std::map<std::string, Tuning>& TuningTable() {
  static const std::map<std::string, Tuning> table = {
      {"random", {{}, false, false, "random search is the floor: it would need ~1e14 samples"}},
      {"ga", {{{"population", 50}, {"crossovers", 25}, {"generations", 250}}}},  // 12550 per run
      {"pso", {{{"population", 30}, {"iterations", 150}}}},                      // 4530 per run
      {"gwo", {{{"population", 20}, {"offspring", 20}, {"iterations", 250}}}},   // 5020 per run
      {"isres", {{{"population", 20}}}},
      {"esch", {{}, true, true}},
      {"pagmo-cmaes", Pagmo()},
      {"pagmo-xnes", Pagmo()},
      {"pagmo-de", Pagmo()},
      {"pagmo-sade", Pagmo()},
      {"pagmo-de1220", Pagmo()},
      {"pagmo-pso", Pagmo()},
      {"pagmo-pso_gen", Pagmo()},
      {"pagmo-gwo", Pagmo()},
      // Polynomial mutation of 2 % of the genes with distribution index 1 (pagmo's defaults)
      // takes wide steps: the best stalls near 1e-4 in 30 000 evaluations, staged or not.
      {"pagmo-sga", Pagmo(20, false, "pagmo's default sga (m 0.02, param_m 1) stalls near 1e-4")},
      {"pagmo-bee_colony", Pagmo()},
      // One gene redrawn uniformly in the whole box per generation: ~1e-5 on the full bounds;
      // a narrowed stage gets it to 1e-6.
      {"pagmo-sea", Pagmo(20, true, {}, true)},
      // Each evolve() is one schedule from Ts = 10 with steps of the whole range: re-annealing
      // every 1200 evaluations keeps it near 1e-2.
      {"pagmo-simulated_annealing",
       Pagmo(1, false, "each annealing schedule restarts hot (Ts 10, full-range steps): ~1e-2")},
      {"pagmo-ihs", Pagmo()},
  };
  return table;
}

Tuning TuningFor(const std::string& name) {
  const auto found = TuningTable().find(name);
  return found == TuningTable().end() ? Tuning{} : found->second;
}

constexpr std::int64_t kSphereBudget = 30000;    // evaluations; staged or not
constexpr std::int64_t kRastriginBudget = 5000;  // evaluations per trial
constexpr double kSphereTolerance = 1e-6;

// One entry of the suite: a registered algorithm, alone or inside staged refinement.
struct Subject {
  std::string name;
  bool staged = false;
  // A test name may hold letters, digits and '_' only: "pagmo-de" is shown as "pagmo_de".
  std::string Label() const {
    std::string label = staged ? "staged_" + name : name;
    std::replace(label.begin(), label.end(), '-', '_');
    return label;
  }
};
void PrintTo(const Subject& subject, std::ostream* out) { *out << subject.Label(); }

std::vector<Subject> AllSubjects() {
  AlgorithmRegistry registry("algorithm");
  RegisterBuiltinAlgorithms(registry);
  std::vector<Subject> subjects;
  for (const auto& name : registry.Names()) {
    subjects.push_back({name, false});
    subjects.push_back({name, true});
  }
  return subjects;
}

const AlgorithmRegistry& Builtin() {
  static const AlgorithmRegistry registry = [] {
    AlgorithmRegistry r("algorithm");
    RegisterBuiltinAlgorithms(r);
    return r;
  }();
  return registry;
}

std::unique_ptr<Algorithm> Create(const Subject& subject, bool staged) {
  auto algorithm = Builtin().Create(subject.name, TuningFor(subject.name).options);
  if (staged) algorithm = MakeStaged(std::move(algorithm), StagedOptions{});
  return algorithm;
}

// Forwards to another problem and checks every point it is asked for.
class CheckedProblem final : public Problem {
 public:
  explicit CheckedProblem(const Problem& inner)
      : Problem(inner.name(), inner.bounds()), inner_(inner) {}
  double Evaluate(std::span<const double> x) const override {
    calls_.fetch_add(1, std::memory_order_relaxed);
    if (!bounds().Contains(x)) outside_.fetch_add(1, std::memory_order_relaxed);
    return inner_.Evaluate(x);
  }
  std::int64_t calls() const { return calls_.load(); }
  std::int64_t outside() const { return outside_.load(); }

 private:
  const Problem& inner_;
  mutable std::atomic<std::int64_t> calls_{0};
  mutable std::atomic<std::int64_t> outside_{0};
};

// A sphere whose optimum lies outside its box, on an asymmetric box, so that algorithms press
// against the bounds.
class OffsetSphere final : public Problem {
 public:
  OffsetSphere() : Problem("offset", {{-1, 0, 2, -3}, {1, 4, 2.5, -2}}) {}
  double Evaluate(std::span<const double> x) const override {
    double sum = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
      sum += (x[i] - 7.0 * (i % 2 ? -1 : 1)) * (x[i] - 7.0 * (i % 2 ? -1 : 1));
    return sum;
  }
};

// A cost of 1 everywhere: nothing ever improves, so the trace and the best point are fixed
// and any allocation during the run belongs to the algorithm.
class ConstantProblem final : public Problem {
 public:
  ConstantProblem()
      : Problem("constant", {std::vector<double>(6, -1), std::vector<double>(6, 1)}) {}
  double Evaluate(std::span<const double>) const override { return 1.0; }
};

class Conformance : public testing::TestWithParam<Subject> {
 protected:
  const Subject& subject() const { return GetParam(); }
  std::unique_ptr<Algorithm> Make() const { return Create(subject(), subject().staged); }
  RunResult RunOn(const Problem& problem, std::int64_t budget, std::uint64_t seed,
                  int threads = 1) const {
    auto algorithm = Make();
    Rng rng(seed);
    return algorithm->Run(problem, {.budget = budget, .threads = threads}, rng);
  }
};

TEST_P(Conformance, NeverExceedsTheBudget) {
  const TestFunctionProblem sphere(TestFunction::kSphere, 6);
  for (const std::int64_t budget : {1, 37, 1001, 4999}) {
    const CheckedProblem checked(sphere);
    const RunResult result = RunOn(checked, budget, 3);
    const int population = TuningFor(subject().name).first_population;
    // A staged run's first stage gets an equal share (at least 1) of the budget.
    const std::int64_t first_share =
        subject().staged ? std::max<std::int64_t>(budget / StagedOptions{}.stages, 1) : budget;
    if (first_share < population) {
      // A pagmo peer cannot run a generation in this budget: it refuses before any evaluation.
      EXPECT_EQ(result.termination, Termination::kFailed);
      EXPECT_NE(result.message.find("population = " + std::to_string(population) +
                                    " is larger than the budget"),
                std::string::npos)
          << result.message;
      EXPECT_EQ(checked.calls(), 0);
      continue;
    }
    ASSERT_NE(result.termination, Termination::kFailed) << result.message;
    EXPECT_LE(result.evaluations, budget);
    EXPECT_EQ(checked.calls(), result.evaluations) << "an evaluation bypassed the Evaluator";
    if (result.termination == Termination::kBudgetExhausted) {
      EXPECT_EQ(result.evaluations, budget);
    }
  }
}

TEST_P(Conformance, EvaluatesOnlyInsideTheBounds) {
  const OffsetSphere offset;
  const TestFunctionProblem rosenbrock(TestFunction::kRosenbrock, 5);
  for (const Problem* problem :
       {static_cast<const Problem*>(&offset), static_cast<const Problem*>(&rosenbrock)}) {
    const CheckedProblem checked(*problem);
    const RunResult result = RunOn(checked, 6000, 4);
    ASSERT_NE(result.termination, Termination::kFailed) << result.message;
    EXPECT_GT(checked.calls(), 0);
    EXPECT_EQ(checked.outside(), 0) << problem->name() << ": points outside the bounds";
  }
}

TEST_P(Conformance, IsReproducibleForASeedWhateverTheThreadCount) {
  const TestFunctionProblem rastrigin(TestFunction::kRastrigin, 6);
  const RunResult one = RunOn(rastrigin, 3000, 7, 1);
  const RunResult two = RunOn(rastrigin, 3000, 7, 2);
  EXPECT_EQ(one.best_value, two.best_value);
  EXPECT_EQ(one.best_point, two.best_point);
  EXPECT_EQ(one.trace, two.trace);
  EXPECT_EQ(one.evaluations, two.evaluations);
  EXPECT_EQ(one.termination, two.termination);
  // The same object, run again, forgets its last run (a staged wrapper reruns its inner one).
  auto algorithm = Make();
  Rng first_rng(7), second_rng(7);
  const RunResult first = algorithm->Run(rastrigin, {.budget = 3000}, first_rng);
  const RunResult second = algorithm->Run(rastrigin, {.budget = 3000}, second_rng);
  EXPECT_EQ(first.trace, one.trace);
  EXPECT_EQ(second.trace, one.trace);
  EXPECT_EQ(second.best_point, one.best_point);
}

TEST_P(Conformance, AnotherSeedGivesAnotherTrace) {
  const TestFunctionProblem rastrigin(TestFunction::kRastrigin, 6);
  const RunResult a = RunOn(rastrigin, 3000, 7);
  const RunResult b = RunOn(rastrigin, 3000, 8);
  EXPECT_NE(a.trace, b.trace);
  EXPECT_NE(a.best_point, b.best_point);
}

TEST_P(Conformance, ReportsTheValueOfItsBestPoint) {
  const TestFunctionProblem rastrigin(TestFunction::kRastrigin, 6);
  const RunResult result = RunOn(rastrigin, 3000, 9);
  ASSERT_EQ(result.best_point.size(), 6u);
  EXPECT_TRUE(rastrigin.bounds().Contains(result.best_point));
  EXPECT_EQ(rastrigin.Evaluate(result.best_point), result.best_value);
  ASSERT_FALSE(result.trace.empty());
  EXPECT_EQ(result.trace.back().best_value, result.best_value);
  EXPECT_LE(result.trace.back().evaluations, result.evaluations);
}

TEST_P(Conformance, SolvesTheSphere) {
  const Tuning tuning = TuningFor(subject().name);
  if (!tuning.solves_sphere) GTEST_SKIP() << subject().name << ": " << tuning.why_not_sphere;
  if (tuning.sphere_needs_stages && !subject().staged) {
    GTEST_SKIP() << subject().name << " reaches 1e-6 only with staged refinement";
  }
  const TestFunctionProblem sphere(TestFunction::kSphere, 6);
  const RunResult result = RunOn(sphere, kSphereBudget, 11);
  ASSERT_NE(result.termination, Termination::kFailed) << result.message;
  EXPECT_LE(result.best_value - *sphere.best_known_value(), kSphereTolerance)
      << "after " << result.evaluations << " evaluations";
}

TEST_P(Conformance, BeatsRandomSearchOnRastrigin) {
  // Random search is the baseline; narrowing its box around a random best does not make it
  // an optimiser either.
  if (subject().name == "random") GTEST_SKIP() << "the baseline itself";
  const TestFunctionProblem rastrigin(TestFunction::kRastrigin, 6);
  const auto median_over_seeds = [&](const std::function<std::unique_ptr<Algorithm>()>& make) {
    std::vector<double> values;
    for (std::uint64_t seed = 100; seed < 111; ++seed) {
      auto algorithm = make();
      Rng rng(seed);
      values.push_back(algorithm->Run(rastrigin, {.budget = kRastriginBudget}, rng).best_value);
    }
    std::nth_element(values.begin(), values.begin() + 5, values.end());
    return values[5];
  };
  const double mine = median_over_seeds([&] { return Make(); });
  const double random = median_over_seeds([] { return Builtin().Create("random"); });
  EXPECT_LT(mine, random);
}

TEST_P(Conformance, RefusesOptionsOutOfRangeNamingThem) {
  if (subject().staged) {
    for (const auto& [options, named] :
         {std::pair{StagedOptions{.stages = 0}, "staged.stages = 0"},
          std::pair{StagedOptions{.shrink = 0.5}, "staged.shrink = 0.5"}}) {
      try {
        MakeStaged(Builtin().Create(subject().name), options);
        ADD_FAILURE() << named << " was accepted";
      } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find(named), std::string::npos) << error.what();
      }
    }
    return;
  }
  const auto& entry = Builtin().Get(subject().name);
  EXPECT_THROW(entry.create({{"no_such_option", 1}}, nullptr), InputError);
  // Every numeric option with a rule refuses a value far outside it, in a message that names
  // the algorithm and the option.
  for (const OptionInfo& option : entry.describe_options()) {
    if (option.rule.empty() || (option.type != "int" && option.type != "real")) continue;
    int refused = 0;
    for (const double value : {-1e9, 1e9}) {
      try {
        entry.create({{option.name, value}}, nullptr);
      } catch (const InputError& error) {
        ++refused;
        // "ga.mutation = 1.5: must be in [0, 1]", or from a check between options,
        // "pso: groups = 2000: must be <= population (1000)".
        const std::string message = error.what();
        EXPECT_TRUE(message.find(entry.name + "." + option.name + " = ") != std::string::npos ||
                    message.find(entry.name + ": " + option.name + " = ") != std::string::npos)
            << message;
      }
    }
    EXPECT_GE(refused, 1) << entry.name << "." << option.name << " refuses nothing";
  }
}

TEST_P(Conformance, AllocatesNothingInTheSteadyState) {
#if defined(TRAJBENCH_COUNT_ALLOCATIONS)
  const std::string& name = subject().name;
  // NLopt's algorithms are outside our control (CRS2 keeps its population in a tree).
  if (name == "crs2" || name == "isres" || name == "esch") GTEST_SKIP() << "NLopt's own memory";
  if (!TuningFor(name).allocation_free) {
    GTEST_SKIP() << name << ": pagmo allocates per evaluation (a std::vector per fitness)";
  }
  const ConstantProblem constant;
  const auto count = [&](std::int64_t budget) {
    auto algorithm = Make();
    Rng rng(5);
    allocations = 0;
    counting_allocations = true;
    const RunResult result = algorithm->Run(constant, {.budget = budget}, rng);
    counting_allocations = false;
    EXPECT_EQ(result.evaluations, budget);
    return allocations.load();
  };
  // Twice the evaluations, many more generations; the same allocations (those of the setup and
  // of the result). A first run pays the one-time ones (OpenMP's first parallel region).
  count(500);
  const long shorter = count(1500);
  const long longer = count(3000);
  EXPECT_GT(shorter, 0) << "the counter counts nothing";
  EXPECT_EQ(shorter, longer);
#else
  GTEST_SKIP() << "allocation counting is off under AddressSanitizer";
#endif
}

INSTANTIATE_TEST_SUITE_P(Builtin, Conformance, testing::ValuesIn(AllSubjects()),
                         [](const testing::TestParamInfo<Subject>& subject_info) {
                           return subject_info.param.Label();
                         });

}  // namespace
}  // namespace trajbench
