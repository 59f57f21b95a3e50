#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "trajbench/core/evaluator.h"
#include "trajbench/core/problem.h"
#include "trajbench/core/rng.h"

namespace trajbench {

// Why a run ended.
enum class Termination {
  kBudgetExhausted,  // the evaluation budget was used up
  kIterationLimit,   // the algorithm finished its own iteration count (W generations)
  kConverged,        // a tolerance was met (NLopt's xtol/ftol, a collapsed population)
  kStopped,          // stopped from outside (Ctrl-C)
  kFailed,           // an error; the message says which
};
std::string_view ToString(Termination termination);
// Throws InputError naming the text and the valid values.
Termination TerminationFromString(std::string_view text);

// The typed record of one run.
struct RunResult {
  std::vector<double> best_point;
  double best_value = 0.0;
  std::int64_t evaluations = 0;
  double wall_seconds = 0.0;
  Termination termination = Termination::kFailed;
  std::string message;  // why it failed, or extra detail; empty otherwise
  std::vector<TracePoint> trace;
};

// What one run (or one stage of a staged run) searches with.
struct SearchContext {
  Evaluator& evaluator;
  const Bounds& bounds;  // the box to search: the problem's, or a sub-box of it
  Rng& rng;
  // A point to start from or to put into the first population (the best of a previous
  // stage); empty when there is none. Lies inside `bounds`.
  std::span<const double> start_point = {};
};

struct RunSettings {
  std::int64_t budget = 10000;  // evaluations, a hard cap
  int threads = 1;              // OpenMP threads for batch evaluation
  Observer* observer = nullptr;
  const std::atomic<bool>* stop = nullptr;  // set it (from another thread) to end the run early
};

// An optimisation algorithm. One object serves one run at a time and may keep its state
// (population, velocities) in members: the registry creates a fresh one per trial.
// The base owns the run: the budget, the timing, the trace and the result.
class Algorithm {
 public:
  virtual ~Algorithm() = default;
  virtual std::string_view name() const = 0;

  // Minimises `problem` within `settings.budget` evaluations, drawing randomness from `rng`.
  RunResult Run(const Problem& problem, const RunSettings& settings, Rng& rng);

  // Searches within an existing context (wrappers such as staged refinement call this on
  // the algorithm they wrap). BudgetExhausted propagates to the caller.
  Termination Minimize(SearchContext& context) { return Search(context); }

  // The evaluations one run uses on its own in `dimension` variables (GA: H + W * 2S), so
  // that a harness can give every algorithm of a comparison the same budget; nothing when
  // the algorithm simply runs until the budget is spent (random search, NLopt).
  virtual std::optional<std::int64_t> EvaluationsPerRun(int /*dimension*/) const { return {}; }

  // Checks the options against `problem` before any trial runs, for the constraints an
  // option's own rule cannot express (CRS2 needs a population of at least dimension + 1):
  // throws InputError naming the option, its value and the constraint. The default accepts.
  virtual void Validate(const Problem& /*problem*/) const {}

  // Checks, before any trial runs, that a run within `budget` evaluations on `problem` can
  // take its first step, for algorithms that must evaluate several points first (a pagmo peer
  // evaluates its whole population before its first generation): throws InputError naming the
  // option, its value, the budget and the minimum. The harness calls it with each problem's
  // budget, after Validate. The default accepts.
  virtual void ValidateBudget(const Problem& /*problem*/, std::int64_t /*budget*/) const {}

 protected:
  virtual Termination Search(SearchContext& context) = 0;
};

// The base of population-based algorithms, which write only their initialisation and one
// generation; the loop lives here (after cppoptlib's Solver::Minimize).
class IterativeAlgorithm : public Algorithm {
 public:
  explicit IterativeAlgorithm(std::int64_t max_iterations) : max_iterations_(max_iterations) {}

 protected:
  virtual void Initialize(SearchContext& context) = 0;
  // One generation (iteration counts from 0). Returns false once converged.
  virtual bool Step(SearchContext& context, std::int64_t iteration) = 0;

  Termination Search(SearchContext& context) final;

 private:
  std::int64_t max_iterations_;
};

}  // namespace trajbench
