// The conformance checks (trajbench/testing/conformance.h), after OMPL's TestPlanner: one test
// body over every algorithm a registry holds, each also wrapped in staged refinement.
#include "trajbench/testing/conformance.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "trajbench/algorithms/register.h"
#include "trajbench/algorithms/staged.h"
#include "trajbench/core/error.h"
#include "trajbench/problems/benchmark_functions.h"

// Counts heap allocations (CountAllocations). Replacing malloc in the test program catches both
// operator new and Eigen's aligned_malloc; this object file is in every program that
// instantiates the suite (Subjects() lives here). Not under AddressSanitizer or
// ThreadSanitizer, which own malloc (GCC names TSan by a macro, clang 14 by __has_feature only;
// replacing malloc under it crashes the runtime's start).
#if defined(__SANITIZE_THREAD__)
#define TRAJBENCH_TSAN_BUILD 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define TRAJBENCH_TSAN_BUILD 1
#endif
#endif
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

namespace trajbench::conformance {

std::optional<long> CountAllocations(const std::function<void()>& action) {
#if defined(TRAJBENCH_COUNT_ALLOCATIONS)
  allocations = 0;
  counting_allocations = true;
  try {
    action();
  } catch (...) {
    counting_allocations = false;
    throw;
  }
  counting_allocations = false;
  return allocations.load();
#else
  action();
  return std::nullopt;
#endif
}

const std::vector<std::string>& CheckNames() {
  static const std::vector<std::string> names = {
      "NeverExceedsTheBudget",
      "EvaluatesOnlyInsideTheBounds",
      "IsReproducibleForASeedWhateverTheThreadCount",
      "AnotherSeedGivesAnotherTrace",
      "ReportsTheValueOfItsBestPoint",
      "SolvesTheSphere",
      "BeatsRandomSearchOnRastrigin",
      "RefusesOptionsOutOfRangeNamingThem",
      "AllocatesNothingInTheSteadyState",
  };
  return names;
}

std::string Subject::Label() const {
  std::string label = staged ? "staged_" + entry.name : entry.name;
  for (char& c : label) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return label;
}

std::unique_ptr<Algorithm> Subject::Create() const {
  auto algorithm = entry.create(settings.options, nullptr);
  if (staged) algorithm = MakeStaged(std::move(algorithm), StagedOptions{});
  return algorithm;
}

void PrintTo(const Subject& subject, std::ostream* out) { *out << subject.Label(); }
std::string TestName(const ::testing::TestParamInfo<Subject>& info) { return info.param.Label(); }

std::vector<Subject> Subjects(const RegistryEntry<Algorithm>& entry, const Settings& settings) {
  std::string error;
  for (const auto* skips : {&settings.skip, &settings.skip_unstaged}) {
    for (const auto& [check, reason] : *skips) {
      if (std::find(CheckNames().begin(), CheckNames().end(), check) == CheckNames().end()) {
        error += "conformance settings of '" + entry.name + "' skip '" + check +
                 "', which is not a check; the checks: ";
        for (const auto& name : CheckNames()) error += name + " ";
      }
    }
  }
  std::vector<Subject> subjects = {{entry, settings, false, error}};
  if (settings.staged) subjects.push_back({entry, settings, true, error});
  return subjects;
}

std::vector<Subject> Subjects(const AlgorithmRegistry& registry,
                              const std::map<std::string, Settings>& settings) {
  std::vector<Subject> subjects;
  for (const auto& entry : registry.entries()) {
    const auto found = settings.find(entry.name);
    auto more = Subjects(entry, found == settings.end() ? Settings{} : found->second);
    subjects.insert(subjects.end(), more.begin(), more.end());
  }
  for (const auto& [name, ignored] : settings) {
    if (!registry.Find(name)) {
      for (auto& subject : subjects) {
        subject.error += "conformance settings name '" + name + "', which is not registered; ";
      }
    }
  }
  return subjects;
}

void Conformance::SetUp() {
  if (!subject().error.empty()) FAIL() << subject().error;
}

std::optional<std::string> Conformance::SkipReason() const {
  // "NeverExceedsTheBudget/es11": the check's name is the part before the parameter's.
  std::string check = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  check = check.substr(0, check.find('/'));
  const Settings& settings = subject().settings;
  if (const auto found = settings.skip.find(check); found != settings.skip.end()) {
    return subject().entry.name + ": " + found->second;
  }
  if (!subject().staged) {
    if (const auto found = settings.skip_unstaged.find(check);
        found != settings.skip_unstaged.end()) {
      return subject().entry.name + " (alone, not staged): " + found->second;
    }
  }
  return std::nullopt;
}

RunResult Conformance::RunOn(const Problem& problem, std::int64_t budget, std::uint64_t seed,
                             int threads) const {
  auto algorithm = subject().Create();
  Rng rng(seed);
  return algorithm->Run(problem, {.budget = budget, .threads = threads}, rng);
}

namespace {

#define TRAJBENCH_SKIP_IF_ASKED() \
  if (const auto reason = SkipReason()) GTEST_SKIP() << *reason

constexpr std::int64_t kSphereBudget = 30000;    // evaluations; staged or not
constexpr std::int64_t kRastriginBudget = 5000;  // evaluations per trial
constexpr std::int64_t kShortBudget = 3000;      // the reproducibility and seed checks' runs
constexpr double kSphereTolerance = 1e-6;

// The 6-D Rastrigin the run checks share: many local minima, so runs from other seeds part ways.
const Problem& Rastrigin() {
  static const TestFunctionProblem rastrigin(TestFunction::kRastrigin, 6);
  return rastrigin;
}

std::unique_ptr<Algorithm> RandomSearch() {
  static const AlgorithmRegistry registry = [] {
    AlgorithmRegistry r("algorithm");
    RegisterBuiltinAlgorithms(r);
    return r;
  }();
  return registry.Create("random");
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

}  // namespace

TEST_P(Conformance, NeverExceedsTheBudget) {
  TRAJBENCH_SKIP_IF_ASKED();
  const TestFunctionProblem sphere(TestFunction::kSphere, 6);
  for (const std::int64_t budget : {1, 37, 1001, 4999}) {
    const CheckedProblem checked(sphere);
    const RunResult result = RunOn(checked, budget, 3);
    const int population = subject().settings.first_population;
    // A staged run's first stage gets an equal share (at least 1) of the budget.
    const std::int64_t first_share =
        subject().staged ? std::max<std::int64_t>(budget / StagedOptions{}.stages, 1) : budget;
    if (first_share < population) {
      // The algorithm cannot run a generation in this budget: it refuses before any evaluation.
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
  TRAJBENCH_SKIP_IF_ASKED();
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
  TRAJBENCH_SKIP_IF_ASKED();
  const RunResult one = RunOn(Rastrigin(), kShortBudget, 7, 1);
  const RunResult two = RunOn(Rastrigin(), kShortBudget, 7, 2);
  EXPECT_EQ(one.best_value, two.best_value);
  EXPECT_EQ(one.best_point, two.best_point);
  EXPECT_EQ(one.trace, two.trace);
  EXPECT_EQ(one.evaluations, two.evaluations);
  EXPECT_EQ(one.termination, two.termination);
  // The same object, run again, forgets its last run (a staged wrapper reruns its inner one).
  auto algorithm = subject().Create();
  Rng first_rng(7), second_rng(7);
  const RunResult first = algorithm->Run(Rastrigin(), {.budget = kShortBudget}, first_rng);
  const RunResult second = algorithm->Run(Rastrigin(), {.budget = kShortBudget}, second_rng);
  EXPECT_EQ(first.trace, one.trace);
  EXPECT_EQ(second.trace, one.trace);
  EXPECT_EQ(second.best_point, one.best_point);
}

TEST_P(Conformance, AnotherSeedGivesAnotherTrace) {
  TRAJBENCH_SKIP_IF_ASKED();
  const RunResult a = RunOn(Rastrigin(), kShortBudget, 7);
  const RunResult b = RunOn(Rastrigin(), kShortBudget, 8);
  EXPECT_NE(a.trace, b.trace);
  EXPECT_NE(a.best_point, b.best_point);
}

TEST_P(Conformance, ReportsTheValueOfItsBestPoint) {
  TRAJBENCH_SKIP_IF_ASKED();
  const RunResult result = RunOn(Rastrigin(), kShortBudget, 9);
  ASSERT_EQ(result.best_point.size(), 6u);
  EXPECT_TRUE(Rastrigin().bounds().Contains(result.best_point));
  EXPECT_EQ(Rastrigin().Evaluate(result.best_point), result.best_value);
  ASSERT_FALSE(result.trace.empty());
  EXPECT_EQ(result.trace.back().best_value, result.best_value);
  EXPECT_LE(result.trace.back().evaluations, result.evaluations);
}

TEST_P(Conformance, SolvesTheSphere) {
  TRAJBENCH_SKIP_IF_ASKED();
  const TestFunctionProblem sphere(TestFunction::kSphere, 6);
  const RunResult result = RunOn(sphere, kSphereBudget, 11);
  ASSERT_NE(result.termination, Termination::kFailed) << result.message;
  EXPECT_LE(result.best_value - *sphere.best_known_value(), kSphereTolerance)
      << "after " << result.evaluations << " evaluations";
}

TEST_P(Conformance, BeatsRandomSearchOnRastrigin) {
  TRAJBENCH_SKIP_IF_ASKED();
  const auto median_over_seeds = [&](const std::function<std::unique_ptr<Algorithm>()>& make) {
    std::vector<double> values;
    for (std::uint64_t seed = 100; seed < 111; ++seed) {
      auto algorithm = make();
      Rng rng(seed);
      values.push_back(algorithm->Run(Rastrigin(), {.budget = kRastriginBudget}, rng).best_value);
    }
    std::nth_element(values.begin(), values.begin() + 5, values.end());
    return values[5];
  };
  const double mine = median_over_seeds([&] { return subject().Create(); });
  const double random = median_over_seeds([] { return RandomSearch(); });
  EXPECT_LT(mine, random);
}

TEST_P(Conformance, RefusesOptionsOutOfRangeNamingThem) {
  TRAJBENCH_SKIP_IF_ASKED();
  const auto& entry = subject().entry;
  if (subject().staged) {
    for (const auto& [options, named] :
         {std::pair{StagedOptions{.stages = 0}, "staged.stages = 0"},
          std::pair{StagedOptions{.shrink = 0.5}, "staged.shrink = 0.5"}}) {
      try {
        MakeStaged(entry.create(nlohmann::json::object(), nullptr), options);
        ADD_FAILURE() << named << " was accepted";
      } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find(named), std::string::npos) << error.what();
      }
    }
    return;
  }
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
  TRAJBENCH_SKIP_IF_ASKED();
  const ConstantProblem constant;
  const auto count = [&](std::int64_t budget) {
    auto algorithm = subject().Create();
    Rng rng(5);
    RunResult result;
    const auto counted =
        CountAllocations([&] { result = algorithm->Run(constant, {.budget = budget}, rng); });
    EXPECT_EQ(result.evaluations, budget);
    return counted;
  };
  // Twice the evaluations, many more generations; the same allocations (those of the setup and
  // of the result). A first run pays the one-time ones (OpenMP's first parallel region).
  if (!count(500)) {
    GTEST_SKIP() << "allocation counting is off under AddressSanitizer and ThreadSanitizer";
  }
  const long shorter = *count(1500);
  const long longer = *count(3000);
  EXPECT_GT(shorter, 0) << "the counter counts nothing";
  EXPECT_EQ(shorter, longer);
}

}  // namespace trajbench::conformance
