#include "trajbench/algorithms/nlopt_baselines.h"

#include <fmt/format.h>

#include <cmath>
#include <exception>
#include <limits>
#include <nlopt.hpp>
#include <vector>

#include "trajbench/core/error.h"

namespace trajbench {
namespace {

// What a NaN or infinite cost becomes for NLopt: large enough to lose to any real cost, small
// enough that NLopt's arithmetic on it (differences, squares) stays finite.
constexpr double kLargeCost = 1e100;

struct MethodInfo {
  NloptMethod method;
  const char* name;
  nlopt::algorithm algorithm;
  const char* description;
};

constexpr MethodInfo kMethods[] = {
    {NloptMethod::kCrs2, "crs2", nlopt::GN_CRS2_LM,
     "NLopt GN_CRS2_LM: controlled random search with local mutation (baseline)"},
    {NloptMethod::kIsres, "isres", nlopt::GN_ISRES,
     "NLopt GN_ISRES: improved stochastic ranking evolution strategy (baseline)"},
    {NloptMethod::kEsch, "esch", nlopt::GN_ESCH, "NLopt GN_ESCH: evolutionary strategy (baseline)"},
};

const MethodInfo& Info(NloptMethod method) {
  for (const auto& info : kMethods) {
    if (info.method == method) return info;
  }
  std::terminate();  // every enumerator is in the table
}

// NLopt's result, when optimize() returned rather than threw, as a termination reason.
Termination FromNlopt(nlopt::result result) {
  switch (result) {
    case nlopt::MAXEVAL_REACHED:
      return Termination::kBudgetExhausted;
    case nlopt::MAXTIME_REACHED:
      return Termination::kStopped;
    case nlopt::SUCCESS:
    case nlopt::STOPVAL_REACHED:
    case nlopt::FTOL_REACHED:
    case nlopt::XTOL_REACHED:
      return Termination::kConverged;
    default:
      return Termination::kFailed;
  }
}

class NloptBaseline final : public Algorithm {
 public:
  NloptBaseline(NloptMethod method, const NloptOptions& options)
      : info_(Info(method)), options_(options) {}

  std::string_view name() const override { return info_.name; }

  void Validate(const Problem& problem) const override {
    // NLopt's CRS2 refuses a population below n + 1 only once it runs ("population 1 should be
    // >= dimension + 1"); say so before the first trial.
    const int needed = problem.dimension() + 1;
    if (info_.method == NloptMethod::kCrs2 && options_.population > 0 &&
        options_.population < needed) {
      throw InputError(
          fmt::format("{}.population = {}: must be 0 (NLopt's default) or >= "
                      "dimension + 1 = {} on {}",
                      info_.name, options_.population, needed, problem.name()));
    }
  }

 protected:
  Termination Search(SearchContext& context) override {
    Evaluator& evaluator = context.evaluator;
    if (evaluator.exhausted()) throw BudgetExhausted{};
    const Bounds& box = context.bounds;
    const auto dimension = static_cast<unsigned>(box.dimension());

    std::vector<double> x(dimension);
    if (!context.start_point.empty()) {
      x.assign(context.start_point.begin(), context.start_point.end());
    } else {
      for (unsigned i = 0; i < dimension; ++i)
        x[i] = context.rng.Uniform(box.lower[i], box.upper[i]);
    }

    // One nlopt::opt per run, built here and never copied: it holds a pointer to `objective`.
    nlopt::opt optimizer(info_.algorithm, dimension);
    optimizer.set_lower_bounds(box.lower);
    optimizer.set_upper_bounds(box.upper);
    if (options_.population > 0)
      optimizer.set_population(static_cast<unsigned>(options_.population));
    optimizer.set_xtol_rel(options_.xtol_rel);
    optimizer.set_ftol_rel(options_.ftol_rel);
    // NLopt's own cap, a backstop: the objective below stops it exactly at the budget.
    optimizer.set_maxeval(static_cast<int>(
        std::min<std::int64_t>(evaluator.remaining(), std::numeric_limits<int>::max())));

    Objective objective{&evaluator};
    optimizer.set_min_objective(&Objective::Call, &objective);
    // Seeded in this thread, right before optimize(): NLopt's generator is thread-local.
    nlopt::srand(static_cast<unsigned long>(context.rng.NextU64()));
    double best = 0;
    try {
      return FromNlopt(optimizer.optimize(x, best));
    } catch (const nlopt::forced_stop&) {
      if (objective.error) std::rethrow_exception(objective.error);
      if (objective.budget_hit) throw BudgetExhausted{};
      throw;
    } catch (const nlopt::roundoff_limited&) {
      return Termination::kConverged;  // NLopt: "roundoff errors limited progress"
    }
  }

 private:
  // The objective NLopt calls. No exception may unwind through NLopt's C code: nlopt.hpp's
  // trampoline catches whatever is thrown here, force-stops and rethrows its own exception
  // from optimize(). So this throws only nlopt::forced_stop, and keeps the real reason.
  struct Objective {
    Evaluator* evaluator;
    bool budget_hit = false;
    std::exception_ptr error;

    static double Call(unsigned n, const double* x, double* /*gradient*/, void* data) {
      auto& self = *static_cast<Objective*>(data);
      if (self.evaluator->exhausted()) {
        self.budget_hit = true;  // CRS2 asks for more than maxeval: refuse the one past
        throw nlopt::forced_stop();
      }
      double value = 0;
      try {
        value = self.evaluator->Evaluate(std::span<const double>(x, n));
      } catch (...) {
        self.error = std::current_exception();
        throw nlopt::forced_stop();
      }
      if (std::isnan(value) || value == std::numeric_limits<double>::infinity()) return kLargeCost;
      if (value == -std::numeric_limits<double>::infinity()) return -kLargeCost;
      return value;
    }
  };

  const MethodInfo& info_;
  NloptOptions options_;
};

}  // namespace

std::unique_ptr<Algorithm> MakeNloptBaseline(NloptMethod method, const NloptOptions& options) {
  return std::make_unique<NloptBaseline>(method, options);
}

void RegisterNloptBaselines(AlgorithmRegistry& registry) {
  for (const auto& info : kMethods) {
    const NloptMethod method = info.method;
    registry.Add(MakeEntry<Algorithm, NloptOptions>(
        info.name, info.description,
        [method](const NloptOptions& options) { return MakeNloptBaseline(method, options); }));
  }
}

}  // namespace trajbench
