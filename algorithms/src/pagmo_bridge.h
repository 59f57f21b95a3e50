#pragma once
// The bridge between trajbench's run and pagmo2 (libpagmo 2.18), shared by the pagmo_*.cc
// files. Private to the algorithms target: nothing outside includes pagmo.
//
// How a pagmo run goes through trajbench:
// - pagmo sees the run's Evaluator as a user-defined problem (EvaluatorProblem) whose
//   fitness is one Evaluator::Evaluate call: the budget, the best point, the trace, NaN and
//   Ctrl-C are the Evaluator's. pagmo's algorithms are plain C++ that catch nothing, so
//   BudgetExhausted, StopRequested and the problem's own exceptions unwind through evolve()
//   untouched and reach Algorithm::Run: an exception is never lost.
// - The first population is drawn from the run's Rng (the staged start point first) and
//   pushed in one point at a time; pagmo's seeds (the algorithm's and the population's) are
//   two draws of the same Rng, so a trial repeats bit for bit.
// - Everything runs in the trial's thread: no bfe, and the problem says
//   thread_safety::none, so pagmo never calls it from another thread; the thread count
//   changes nothing.
// - The generation count covers the remaining budget (GenerationsFor: ceil(remaining /
//   population) for sga, whose every generation evaluates the population, else the remaining
//   budget, as every generation costs at least one evaluation), so the budget is the cap that stops
//   the run, exactly at its last evaluation; evolve() returning before that means a pagmo
//   stopping rule fired (ftol, xtol).

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/threading.hpp>
#include <pagmo/types.hpp>
#include <string>
#include <utility>
#include <vector>

#include "trajbench/core/algorithm.h"
#include "trajbench/core/error.h"
#include "trajbench/core/options.h"
#include "trajbench/core/registry.h"

namespace trajbench::detail {

// What a NaN or infinite cost becomes for pagmo, as for the NLopt wrappers: it loses to any
// real cost and keeps pagmo's arithmetic (differences, weighted means) finite.
inline constexpr double kPagmoLargeCost = 1e100;

// The run's Evaluator as a pagmo user-defined problem. pagmo copies problems freely (into
// each population): the copies share the Evaluator through the pointer.
class EvaluatorProblem {
 public:
  EvaluatorProblem() = default;  // pagmo requires it; never evaluated
  EvaluatorProblem(Evaluator* evaluator, const Bounds& box)
      : evaluator_(evaluator), bounds_(box.lower, box.upper) {}

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    double value = evaluator_->Evaluate(x);  // NaN is already +infinity here
    if (value == std::numeric_limits<double>::infinity()) value = kPagmoLargeCost;
    if (value == -std::numeric_limits<double>::infinity()) value = -kPagmoLargeCost;
    return {value};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return bounds_; }
  std::string get_name() const { return "trajbench evaluator"; }
  // The Evaluator is not thread-safe: pagmo must call it from one thread only.
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::none; }

 private:
  Evaluator* evaluator_ = nullptr;
  std::pair<pagmo::vector_double, pagmo::vector_double> bounds_;
};

// pagmo takes 32-bit seeds; each is a draw of the run's Rng.
inline unsigned PagmoSeed(Rng& rng) { return static_cast<unsigned>(rng.NextU64() >> 32); }

// Builds the first population through the Evaluator: the start point (if any) first, then
// uniform draws of the box from the run's Rng. Refuses, before any evaluation, a population
// that the evaluations left cannot fill: pagmo evaluates a whole population before its first
// generation, so such a run would be random sampling under pagmo's name.
inline pagmo::population FirstPopulation(const std::string& name, int size,
                                         SearchContext& context) {
  Evaluator& evaluator = context.evaluator;
  if (evaluator.exhausted()) throw BudgetExhausted{};
  if (evaluator.remaining() < size) {
    throw InputError(fmt::format(
        "{}: population = {} is larger than the budget ({} evaluations left): pagmo evaluates a "
        "whole population before its first generation; lower the population or raise the budget",
        name, size, evaluator.remaining()));
  }
  const Bounds& box = context.bounds;
  pagmo::population population(pagmo::problem(EvaluatorProblem(&evaluator, box)), 0u,
                               PagmoSeed(context.rng));
  std::vector<double> x(box.lower.size());
  for (int i = 0; i < size; ++i) {
    if (i == 0 && !context.start_point.empty()) {
      x.assign(context.start_point.begin(), context.start_point.end());
    } else {
      for (std::size_t d = 0; d < x.size(); ++d)
        x[d] = context.rng.Uniform(box.lower[d], box.upper[d]);
    }
    population.push_back(x);
  }
  return population;
}

// The generation count that covers the rest of the budget. `per_generation` > 0: every
// generation evaluates exactly that many points (sga: the population), so the count is
// ceil(remaining / per_generation): the last generation ends at the budget's last evaluation or
// is cut inside, and pagmo never runs the selection and variation of a generation that cannot
// be evaluated. 0: only "each generation costs >= 1" is known, so the count is the remaining
// budget. (gwo also evaluates its pack once per generation, but its `a` falls from 2 to 0 over
// `gen`: giving it ceil(...) would change its results: docs/algorithms.md, pagmo2 peers.)
inline unsigned GenerationsFor(std::int64_t remaining, std::int64_t per_generation) {
  const std::int64_t count =
      per_generation > 0 ? (remaining + per_generation - 1) / per_generation : remaining;
  return static_cast<unsigned>(
      std::clamp<std::int64_t>(count, 1, std::numeric_limits<unsigned>::max()));
}

// How a peer's evolve() spends evaluations, for its generation count and its loop.
struct PagmoPacing {
  // evolve() is one fixed-length pass (simulated annealing: one annealing schedule): call it
  // again until the budget is spent.
  bool repeat = false;
  // Every generation evaluates exactly the population (sga): GenerationsFor's per_generation.
  bool population_per_generation = false;
};

// One pagmo algorithm as a trajbench Algorithm. `Options` has `population` and Bind();
// `make(options, generations, seed)` builds the pagmo algorithm (a UDA with evolve()).
template <typename Options, typename Make>
class PagmoPeer final : public Algorithm {
 public:
  PagmoPeer(std::string name, const Options& options, Make make, PagmoPacing pacing)
      : name_(std::move(name)), options_(options), make_(std::move(make)), pacing_(pacing) {}

  std::string_view name() const override { return name_; }

  // FirstPopulation's refusal, before any trial: the whole population is evaluated first.
  void ValidateBudget(const Problem& /*problem*/, std::int64_t budget) const override {
    if (options_.population <= budget) return;
    throw InputError(fmt::format(
        "{}.population = {}: needs a budget of at least {} evaluations, and the budget is {}: "
        "pagmo evaluates the whole population before its first generation; lower the "
        "population or raise the budget",
        name_, options_.population, options_.population, budget));
  }

 protected:
  Termination Search(SearchContext& context) override {
    pagmo::population population = FirstPopulation(name_, options_.population, context);
    const unsigned algorithm_seed = PagmoSeed(context.rng);
    const std::int64_t per_generation = pacing_.population_per_generation ? options_.population : 0;
    auto algorithm = make_(options_, GenerationsFor(context.evaluator.remaining(), per_generation),
                           algorithm_seed);
    do {
      const std::int64_t before = context.evaluator.used();
      population = algorithm.evolve(std::move(population));
      if (context.evaluator.used() == before) break;  // nothing more to do
    } while (pacing_.repeat && !context.evaluator.exhausted());
    // evolve() returned before the budget ran out: one of pagmo's stopping rules fired.
    return context.evaluator.exhausted() ? Termination::kBudgetExhausted : Termination::kConverged;
  }

 private:
  std::string name_;
  Options options_;
  Make make_;
  PagmoPacing pacing_;
};

// Registers one pagmo peer: `name` ("pagmo-de"), a one-line description, and the builder.
template <typename Options, typename Make>
void AddPagmoPeer(AlgorithmRegistry& registry, const std::string& name, std::string description,
                  Make make, PagmoPacing pacing = {}) {
  registry.Add(MakeEntry<Algorithm, Options>(
      name, std::move(description), [name, make, pacing](const Options& options) {
        return std::make_unique<PagmoPeer<Options, Make>>(name, options, make, pacing);
      }));
}

// Rules shared by several peers, with messages that name the option and the range.
inline std::optional<std::string> AutoOrIn(const char* option, double value, double lo, double hi,
                                           bool lo_open) {
  if (value == -1.0) return {};
  if ((lo_open ? value > lo : value >= lo) && value <= hi) return {};
  return fmt::format("{} = {}: must be -1 (pagmo's automatic value) or in {}{}, {}]", option, value,
                     lo_open ? "(" : "[", lo, hi);
}

// The registration of each family (pagmo_es.cc, pagmo_de.cc, pagmo_swarm.cc, pagmo_ga.cc,
// pagmo_local.cc).
void RegisterPagmoEvolutionStrategies(AlgorithmRegistry& registry);
void RegisterPagmoDifferentialEvolution(AlgorithmRegistry& registry);
void RegisterPagmoSwarms(AlgorithmRegistry& registry);
void RegisterPagmoGenetic(AlgorithmRegistry& registry);
void RegisterPagmoLocal(AlgorithmRegistry& registry);

}  // namespace trajbench::detail
