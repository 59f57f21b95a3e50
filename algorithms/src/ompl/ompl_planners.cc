// OMPL's planners as trajbench algorithms (ompl_planners.h). The only file that includes OMPL.
//
// How a planner trial goes:
// - The state space is the task's vertex box (PlanningView::space_box); a state is valid when
//   PlanningView::PointValid, a motion when PlanningView::SegmentValid (the very test of the
//   penalised cost), and the optimisation objective sums PlanningView::SegmentCost (eq. (3)),
//   so the cost of a planner's path is F of that path.
// - Work is counted in segment checks (SegmentBudget): a budget of B evaluations is B (n + 1)
//   checks. Each motion check spends one, and so does each state check (the segment test of
//   the zero-length segment); each evaluation of a reduced path spends n + 1. Once only the
//   final evaluation's n + 1 and the final reduction's share are left, the validators refuse
//   without testing and the termination condition stops the planner. The evaluator is charged the checks in
//   evaluations (Evaluator::Charge), so traces share the optimisers' axis.
// - The trial's first evaluation is the straight line from start to goal (n collinear
//   vertices), so a trial always has a best point. Whenever the planner improves its path, the
//   path (as found) is reduced to n free vertices (ReducePath) and evaluated: the trace is the
//   reduced path's F'. The best path as found is reported beside (PathPlanner).
// - Seeds: OMPL seeds every RNG object from one process-wide generator, in the order the
//   objects are made, which the thread schedule decides. Here every generator a trial draws
//   from is reseeded with RNG::setLocalSeed from the trial's own Rng: the state samplers (the
//   space's sampler allocator makes SeededSampler), the informed sampler (the objective makes
//   SeededRejectionSampler on such a sampler), the planners' own RNG members (subclasses set
//   rng_), and the path simplifier's. Nearest neighbours are searched on an exact grid over
//   the box (grid_neighbours.h) where OMPL lets one choose: its default GNAT picks random
//   pivots from a globally seeded RNG (its answers are exact all the same: BIT* keeps it).
//   PRM* runs without its solution-checking thread (DrivenPrmStar): the thread's timing would
//   decide which roadmap the solution comes from.
// - A planner that ends on its own (LazyPRM* at its roadmap size, FMT* after its one search,
//   RRT-Connect at its first path, BIT* with max_samples at that many samples) starts again,
//   a new planner on fresh draws, until the budget is spent; the trial keeps the best path.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/samplers/InformedStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "grid_neighbours.h"
#include "trajbench/algorithms/ompl_planners.h"
#include "trajbench/algorithms/planning.h"
#include "trajbench/core/error.h"
#include "trajbench/core/options.h"
#include "trajbench/core/rng.h"

namespace trajbench {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

using Path = std::vector<std::vector<double>>;

std::span<const double> Coordinates(const ob::State* state, int m) {
  return {state->as<ob::RealVectorStateSpace::StateType>()->values, static_cast<std::size_t>(m)};
}

// The seeds of a trial's OMPL generators: draws of a generator seeded from the trial's Rng,
// in the (deterministic) order the trial asks for them.
class SeedSource {
 public:
  explicit SeedSource(std::uint64_t seed) : rng_(seed) {}
  std::uint_fast32_t Next() { return static_cast<std::uint_fast32_t>(rng_.NextU64() >> 32); }

 private:
  Rng rng_;
};

class SeededSampler final : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint_fast32_t seed)
      : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

// OMPL's RejectionInfSampler on a seeded sampler (OMPL's own takes the space's default
// sampler, which bypasses the allocator): uniform states of the box kept when the admissible
// heuristic says a path through them could beat the bound.
class SeededRejectionSampler final : public ob::InformedSampler {
 public:
  SeededRejectionSampler(const ob::ProblemDefinitionPtr& problem, unsigned int max_calls)
      : ob::InformedSampler(problem, max_calls), base_(space_->allocStateSampler()) {}

  bool sampleUniform(ob::State* state, const ob::Cost& max_cost) override {
    for (unsigned int i = 0; i < numIters_; ++i) {
      base_->sampleUniform(state);
      if (opt_->isCostBetterThan(heuristicSolnCost(state), max_cost)) return true;
    }
    return false;
  }
  bool sampleUniform(ob::State* state, const ob::Cost& min_cost,
                     const ob::Cost& max_cost) override {
    for (unsigned int i = 0; i < numIters_; ++i) {
      base_->sampleUniform(state);
      const ob::Cost cost = heuristicSolnCost(state);
      if (opt_->isCostBetterThan(cost, max_cost) && !opt_->isCostBetterThan(cost, min_cost))
        return true;
    }
    return false;
  }
  bool hasInformedMeasure() const override { return false; }
  double getInformedMeasure(const ob::Cost&) const override { return space_->getMeasure(); }

 private:
  ob::StateSamplerPtr base_;
};

// Eq. (3) summed over a path's segments, with the admissible heuristics the informed planners
// need; never satisfied, so the optimising planners use the whole budget.
class SegmentCostObjective final : public ob::OptimizationObjective {
 public:
  SegmentCostObjective(const ob::SpaceInformationPtr& si, const PlanningView& view)
      : ob::OptimizationObjective(si), view_(view), m_(view.space_dimension()) {
    description_ = "eq. (3) segment cost";
    setCostToGoHeuristic([this](const ob::State* state, const ob::Goal*) {
      return ob::Cost(view_.CostToGo(Coordinates(state, m_)));
    });
  }
  ob::Cost stateCost(const ob::State*) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* a, const ob::State* b) const override {
    return ob::Cost(view_.SegmentCost(Coordinates(a, m_), Coordinates(b, m_)));
  }
  // The straight segment is the cheapest path between two states (eq. (3) is a norm).
  ob::Cost motionCostHeuristic(const ob::State* a, const ob::State* b) const override {
    return motionCost(a, b);
  }
  ob::InformedSamplerPtr allocInformedStateSampler(const ob::ProblemDefinitionPtr& problem,
                                                   unsigned int max_calls) const override {
    return std::make_shared<SeededRejectionSampler>(problem, max_calls);
  }

 private:
  const PlanningView& view_;
  int m_;
};

// The task's point test, which is its segment test on the zero-length segment at the point: one
// unit of the budget per check, like a motion's (a lazy planner's samples cost work too);
// refuses, untested, once only `reserve` checks are left.
class CountingValidityChecker final : public ob::StateValidityChecker {
 public:
  CountingValidityChecker(const ob::SpaceInformationPtr& si, const PlanningView& view,
                          SegmentBudget& budget, std::int64_t reserve)
      : ob::StateValidityChecker(si), view_(view), budget_(budget), reserve_(reserve) {}
  bool isValid(const ob::State* state) const override {
    if (budget_.left() <= reserve_ || !budget_.TrySpend(1)) return false;
    return view_.PointValid(Coordinates(state, view_.space_dimension()));
  }

 private:
  const PlanningView& view_;
  SegmentBudget& budget_;
  std::int64_t reserve_;
};

// The task's segment test, one unit of the budget per check; refuses, untested, once only
// `reserve` checks are left (the final evaluation's).
class CountingMotionValidator final : public ob::MotionValidator {
 public:
  CountingMotionValidator(const ob::SpaceInformationPtr& si, const PlanningView& view,
                          SegmentBudget& budget, std::int64_t reserve)
      : ob::MotionValidator(si), view_(view), budget_(budget), reserve_(reserve) {}

  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    if (budget_.left() <= reserve_ || !budget_.TrySpend(1)) {
      ++invalid_;
      return false;
    }
    const int m = view_.space_dimension();
    const bool valid = view_.SegmentValid(Coordinates(a, m), Coordinates(b, m));
    valid ? ++valid_ : ++invalid_;
    return valid;
  }
  // No planner used here needs the last valid state of a refused motion beyond a safe answer:
  // the motion's start (time 0).
  bool checkMotion(const ob::State* a, const ob::State* b,
                   std::pair<ob::State*, double>& last_valid) const override {
    const bool valid = checkMotion(a, b);
    if (!valid) {
      if (last_valid.first != nullptr) si_->copyState(last_valid.first, a);
      last_valid.second = 0.0;
    }
    return valid;
  }

 private:
  const PlanningView& view_;
  SegmentBudget& budget_;
  std::int64_t reserve_;
};

const double* StateValues(const ob::State* state) {
  return state->as<ob::RealVectorStateSpace::StateType>()->values;
}

// The nearest-neighbour structure of a planner (the option `neighbours`): exact grid
// neighbours over the space's box (grid_neighbours.h) for elements whose state `values`
// gives, or the exhaustive search (`linear`), whose answers are the same but slower to get.
template <typename T, typename Values>
std::shared_ptr<ompl::NearestNeighbors<T>> MakeNeighbours(const ob::SpaceInformationPtr& si,
                                                          bool linear, Values values) {
  if (linear) return std::make_shared<ompl::NearestNeighborsLinear<T>>();
  const auto& box = si->getStateSpace()->as<ob::RealVectorStateSpace>()->getBounds();
  return std::make_shared<detail::GridNeighbours<T>>(box.low, box.high, std::move(values));
}

// A tree planner with its generator seeded and grid neighbours for its tree(s).
template <typename Base>
class SeededPlanner final : public Base {
 public:
  template <typename... Args>
  SeededPlanner(std::uint_fast32_t seed, bool linear, const ob::SpaceInformationPtr& si,
                Args&&... args)
      : Base(si, std::forward<Args>(args)...) {
    this->rng_.setLocalSeed(seed);
    const auto make = [&si, linear] {
      return MakeNeighbours<typename Base::Motion*>(
          si, linear, [](typename Base::Motion* const& m) { return StateValues(m->state); });
    };
    if constexpr (requires { this->tStart_; }) {
      this->tStart_ = make();
      this->tGoal_ = make();
    } else {
      this->nn_ = make();
    }
  }
};

class SeededSimplifier final : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, const ob::GoalPtr& goal,
                   const ob::OptimizationObjectivePtr& objective, std::uint_fast32_t seed)
      : og::PathSimplifier(si, goal, objective) {
    rng_.setLocalSeed(seed);
  }
};

// The neighbour structure of a roadmap planner, from its constructor (so protected members are
// reachable). PRM::setNearestNeighbors and LazyPRM's leave the structure without its distance
// function in OMPL 1.5 (setup sets it only for a structure it makes itself).
template <typename Roadmap>
void UseRoadmapNeighbours(Roadmap& planner, const ob::SpaceInformationPtr& si, bool linear) {
  using Vertex = typename Roadmap::Vertex;
  auto neighbours = MakeNeighbours<Vertex>(
      si, linear, [&planner](const Vertex& v) { return StateValues(planner.StateOf(v)); });
  neighbours->setDistanceFunction(
      [&planner](const Vertex a, const Vertex b) { return planner.Distance(a, b); });
  planner.SetNeighbours(std::move(neighbours));
}

// PRM* grown in the trial's thread: batches of `batch` milestones, then a search of the
// roadmap for its best path (reported through the intermediate-solution callback when it
// improves). OMPL's PRM::solve searches in a second thread while the roadmap grows, so which
// roadmap its answer comes from depends on timing. The roadmap's growth does not depend on the
// searches, which check no motion (PRM checks every edge as it adds it).
class DrivenPrmStar final : public og::PRM {
 public:
  DrivenPrmStar(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed, int batch,
                bool linear)
      : og::PRM(si, true), batch_(batch) {
    rng_.setLocalSeed(seed);
    UseRoadmapNeighbours(*this, si, linear);
  }

  double Distance(Vertex a, Vertex b) const { return distanceFunction(a, b); }
  const ob::State* StateOf(Vertex v) const { return stateProperty_[v]; }
  void SetNeighbours(std::shared_ptr<ompl::NearestNeighbors<Vertex>> neighbours) {
    nn_ = std::move(neighbours);
  }

  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    checkValidity();
    while (const ob::State* state = pis_.nextStart())
      startM_.push_back(addMilestone(si_->cloneState(state)));
    if (startM_.empty()) return ob::PlannerStatus::INVALID_START;
    if (goalM_.empty()) {
      if (const ob::State* state = pis_.nextGoal(ptc))
        goalM_.push_back(addMilestone(si_->cloneState(state)));
    }
    if (goalM_.empty()) return ob::PlannerStatus::INVALID_GOAL;
    bestCost_ = opt_->infiniteCost();
    ob::PathPtr best;
    ob::Cost best_cost = opt_->infiniteCost();
    while (!ptc) {
      const unsigned long target = milestoneCount() + static_cast<unsigned long>(batch_);
      growRoadmap(ob::PlannerTerminationCondition(
          [&ptc, this, target] { return ptc || milestoneCount() >= target; }));
      ob::PathPtr path;
      maybeConstructSolution(startM_, goalM_, path);
      if (!path) continue;
      const ob::Cost cost = path->cost(opt_);
      if (!opt_->isCostBetterThan(cost, best_cost)) continue;
      best = path;
      best_cost = cost;
      if (const auto& report = pdef_->getIntermediateSolutionCallback()) {
        const auto& states = static_cast<og::PathGeometric&>(*path).getStates();
        report(this, std::vector<const ob::State*>(states.begin(), states.end()), cost);
      }
    }
    if (!best) return ob::PlannerStatus::TIMEOUT;
    ob::PlannerSolution solution(best);
    solution.setPlannerName(getName());
    pdef_->addSolutionPath(solution);
    return ob::PlannerStatus::EXACT_SOLUTION;
  }

 private:
  int batch_;
};

// LazyPRM* with its neighbour structure chosen and a roadmap of at most `milestones` states:
// its samples are not checked (an edge is checked only once it lies on a candidate path), so
// the budget in checks alone would let the roadmap, and the time per iteration, grow without
// end once the best path's edges are all checked. A pass ends at that size and the trial
// starts another on a fresh roadmap (OmplPlanner::Search); a pass's time grows with the square
// of its roadmap (LazyPRM searches the whole roadmap after each milestone), hence 500.
class RestartingLazyPrmStar final : public og::LazyPRMstar {
 public:
  RestartingLazyPrmStar(const ob::SpaceInformationPtr& si, int milestones, bool linear)
      : og::LazyPRMstar(si), milestones_(static_cast<unsigned long>(milestones)) {
    UseRoadmapNeighbours(*this, si, linear);
  }
  // OMPL 1.5's LazyPRM frees its roadmap's states in clear() but not when it is destroyed; a
  // trial makes a roadmap per pass, so the states would otherwise pile up run after run.
  ~RestartingLazyPrmStar() override { clear(); }
  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    return og::LazyPRMstar::solve(ob::PlannerTerminationCondition(
        [&ptc, this] { return ptc || milestoneCount() >= milestones_; }));
  }
  double Distance(Vertex a, Vertex b) const { return distanceFunction(a, b); }
  const ob::State* StateOf(Vertex v) const { return stateProperty_[v]; }
  void SetNeighbours(std::shared_ptr<ompl::NearestNeighbors<Vertex>> neighbours) {
    nn_ = std::move(neighbours);
  }

 private:
  unsigned long milestones_;
};

// FMT* with its neighbour structure chosen (FMT has no setter: setup keeps an nn_ set before).
class ChosenNeighboursFmt final : public og::FMT {
 public:
  ChosenNeighboursFmt(const ob::SpaceInformationPtr& si, bool linear) : og::FMT(si) {
    nn_ = MakeNeighbours<Motion*>(
        si, linear, [](Motion* const& m) { return StateValues(m->getState()); });
  }
};

// BIT* whose pass ends once it has sampled `max_samples` states (0: never): its time and
// memory grow with the samples it holds, which a large budget in checks makes many.
class CappedBitStar final : public og::BITstar {
 public:
  CappedBitStar(const ob::SpaceInformationPtr& si, unsigned int samples_per_batch,
                int max_samples)
      : og::BITstar(si), samples_per_batch_(samples_per_batch), max_samples_(max_samples) {
    setSamplesPerBatch(samples_per_batch);
  }
  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    if (max_samples_ == 0) return og::BITstar::solve(ptc);
    return og::BITstar::solve(ob::PlannerTerminationCondition([&ptc, this] {
      return ptc || static_cast<long long>(numBatches()) * samples_per_batch_ >= max_samples_;
    }));
  }

 private:
  long long samples_per_batch_;
  long long max_samples_;
};

// What a planner needs besides the space: its seed source and the pass (0 for the first; a
// planner that ends on its own is made again for each later pass).
using MakePlanner =
    std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&, SeedSource&, int pass)>;

// 1 / kFinalReductionShare of a trial's checks is kept from the planner for the reduction of its
// last path: the shortcuts its dynamic programme tests (a path the planner reports only at
// its end, as LazyPRM* does, would otherwise be reduced with no check at all).
constexpr std::int64_t kFinalReductionShare = 20;

// One planner trial's bookkeeping: the budget, the memo, the path as found, the evaluations.
class PlannerTrial {
 public:
  PlannerTrial(const PlanningView& view, Evaluator& evaluator)
      : view_(view),
        evaluator_(evaluator),
        per_(view.free_vertices() + 1),
        budget_(per_, evaluator.remaining() * per_),
        memo_(view, budget_),
        planner_reserve_(per_ + budget_.limit() / kFinalReductionShare) {}

  SegmentBudget& budget() { return budget_; }
  // What the planner leaves: the final evaluation's checks and the final reduction's share.
  std::int64_t planner_reserve() const { return planner_reserve_; }
  bool exhausted() const { return budget_.left() <= planner_reserve_; }
  bool aborted() const { return static_cast<bool>(error_); }
  PlannedPath planned() const {
    return {.cost = found_cost_, .vertices = found_vertices_, .segment_checks = budget_.used()};
  }

  // The straight line from start to goal through n collinear vertices.
  void EvaluateStraightLine() {
    const int n = view_.free_vertices();
    const int m = view_.space_dimension();
    std::vector<double> x(static_cast<std::size_t>(n * m));
    for (int i = 1; i <= n; ++i) {
      const double t = static_cast<double>(i) / (n + 1);
      for (int axis = 0; axis < m; ++axis) {
        const auto a = static_cast<std::size_t>(axis);
        x[static_cast<std::size_t>((i - 1) * m + axis)] =
            view_.start_point()[a] + t * (view_.goal_point()[a] - view_.start_point()[a]);
      }
    }
    if (budget_.TrySpend(per_)) EvaluateSpent(x);
  }

  // A path from the planner (either direction): recorded as found when it improves, reduced
  // and evaluated when the budget affords it (else at the end). Exceptions (a stop request)
  // are kept for after the planner returns: they never unwind through OMPL.
  void Offer(const std::vector<const ob::State*>& states, bool final) {
    if (error_) return;
    try {
      Path path = ToPath(states);
      if (path.empty()) return;
      const double cost = PathCost(view_, path);
      if (cost < found_cost_) {
        found_cost_ = cost;
        found_vertices_ = static_cast<int>(path.size());
        for (std::size_t i = 1; i < path.size(); ++i) memo_.Remember(path[i - 1], path[i], true);
        pending_ = std::move(path);
      }
      if (!pending_.empty()) EvaluatePending(final);
    } catch (...) {
      error_ = std::current_exception();
    }
  }

  // The end of the trial: the pending reduction, the charge of the rest of the work, and any
  // exception kept from the planner's callbacks.
  void Finish() {
    if (error_) std::rethrow_exception(error_);
    if (!pending_.empty()) EvaluatePending(true);
    evaluator_.Charge(budget_.used() / per_ - evaluator_.used());
  }

 private:
  Path ToPath(const std::vector<const ob::State*>& states) const {
    const int m = view_.space_dimension();
    Path path;
    for (const ob::State* state : states) {
      const auto q = Coordinates(state, m);
      path.emplace_back(q.begin(), q.end());
    }
    const auto is = [](const std::vector<double>& q, std::span<const double> p) {
      return std::equal(q.begin(), q.end(), p.begin(), p.end());
    };
    if (path.size() >= 2 && is(path.front(), view_.goal_point()) &&
        is(path.back(), view_.start_point()))
      std::reverse(path.begin(), path.end());
    // RRT*'s intermediate solutions are the vertices between goal and start, from the goal's
    // end (RRTstar::solve): the path is the start, those reversed, and the goal.
    if (path.empty() || (!is(path.front(), view_.start_point()) &&
                         !is(path.back(), view_.goal_point()))) {
      std::reverse(path.begin(), path.end());
      path.emplace(path.begin(), view_.start_point().begin(), view_.start_point().end());
      path.emplace_back(view_.goal_point().begin(), view_.goal_point().end());
    }
    // Only a path from the very start to the very goal is an answer.
    if (path.size() < 2 || !is(path.front(), view_.start_point()) ||
        !is(path.back(), view_.goal_point()))
      return {};
    return path;
  }

  // Reduces and evaluates the pending path when its evaluation fits and leaves what the planner
  // leaves (not `final`: the final evaluation and reduction stay possible) or fits (final).
  void EvaluatePending(bool final) {
    const std::int64_t keep = final ? 0 : planner_reserve_;
    if (budget_.left() < per_ + keep) return;
    // The reduction's checks come out of the budget beyond the evaluations it keeps.
    memo_.set_reserve(per_ + keep);
    const std::vector<double> x = ReducePath(view_, pending_, memo_);
    pending_.clear();
    if (budget_.TrySpend(per_)) EvaluateSpent(x);
  }

  // Evaluates x, whose n + 1 checks are already spent, after charging the evaluator the
  // checks spent before them.
  void EvaluateSpent(std::span<const double> x) {
    evaluator_.Charge(budget_.used() / per_ - 1 - evaluator_.used());
    evaluator_.Evaluate(x);
  }

  const PlanningView& view_;
  Evaluator& evaluator_;
  std::int64_t per_;
  SegmentBudget budget_;
  SegmentMemo memo_;
  double found_cost_ = std::numeric_limits<double>::infinity();
  int found_vertices_ = 0;
  Path pending_;
  std::exception_ptr error_;
  std::int64_t planner_reserve_;
};


// One OMPL planner as a trajbench algorithm.
class OmplPlanner final : public Algorithm, public PathPlanner {
 public:
  OmplPlanner(std::string name, MakePlanner make, bool simplify, bool restarts)
      : name_(std::move(name)), make_(std::move(make)), simplify_(simplify),
        restarts_(restarts) {}

  std::string_view name() const override { return name_; }
  void Validate(const Problem& problem) const override {
    if (PlanningViewOf(problem) == nullptr) throw InputError(Refusal(problem));
  }
  std::optional<PlannedPath> planned_path() const override { return planned_; }

 protected:
  Termination Search(SearchContext& context) override {
    Evaluator& evaluator = context.evaluator;
    const PlanningView* view = PlanningViewOf(evaluator.problem());
    if (view == nullptr) throw InputError(Refusal(evaluator.problem()));
    planned_.reset();
    PlannerTrial trial(*view, evaluator);
    SeedSource seeds(context.rng.NextU64());
    const int m = view->space_dimension();

    auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned int>(m));
    ob::RealVectorBounds box(static_cast<unsigned int>(m));
    box.low = view->space_box().lower;
    box.high = view->space_box().upper;
    space->setBounds(box);
    space->setStateSamplerAllocator([&seeds](const ob::StateSpace* s) -> ob::StateSamplerPtr {
      return std::make_shared<SeededSampler>(s, seeds.Next());
    });
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<CountingValidityChecker>(
        si, *view, trial.budget(), trial.planner_reserve()));
    si->setMotionValidator(std::make_shared<CountingMotionValidator>(
        si, *view, trial.budget(), trial.planner_reserve()));
    si->setup();

    auto problem = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(space), goal(space);
    for (int axis = 0; axis < m; ++axis) {
      start[static_cast<unsigned int>(axis)] = view->start_point()[static_cast<std::size_t>(axis)];
      goal[static_cast<unsigned int>(axis)] = view->goal_point()[static_cast<std::size_t>(axis)];
    }
    problem->setStartAndGoalStates(start, goal);
    auto objective = std::make_shared<SegmentCostObjective>(si, *view);
    problem->setOptimizationObjective(objective);
    problem->setIntermediateSolutionCallback(
        [&trial](const ob::Planner*, const std::vector<const ob::State*>& states, const ob::Cost) {
          trial.Offer(states, false);
        });

    trial.EvaluateStraightLine();
    const ob::PlannerTerminationCondition ptc([&trial, &evaluator] {
      return trial.exhausted() || trial.aborted() || evaluator.stop_requested();
    });
    // A planner that ends on its own before the budget is spent starts again on fresh draws
    // of the trial's seeds (a new planner object, the next pass's size from `passes_`) until
    // the budget is used; the trial keeps the best path of all passes.
    for (int pass = 0; !ptc; ++pass) {
      const std::int64_t used_before = trial.budget().used();
      problem->clearSolutionPaths();
      ob::PlannerPtr planner = make_(si, seeds, pass);
      planner->setProblemDefinition(problem);
      planner->setup();
      planner->solve(ptc);
      const bool last = !restarts_;
      if (problem->hasExactSolution()) {
        auto& path = static_cast<og::PathGeometric&>(*problem->getSolutionPath());
        const auto as_const = [](const std::vector<ob::State*>& states) {
          return std::vector<const ob::State*>(states.begin(), states.end());
        };
        trial.Offer(as_const(path.getStates()), last && !simplify_);
        if (simplify_ && !ptc) {
          og::PathGeometric simplified(path);
          SeededSimplifier simplifier(si, problem->getGoal(), objective, seeds.Next());
          simplifier.simplify(simplified, ptc);
          trial.Offer(as_const(simplified.getStates()), last);
        }
      }
      // A pass that checked nothing would be repeated for ever.
      if (last || trial.budget().used() == used_before) break;
    }
    planned_ = trial.planned();
    trial.Finish();
    planned_ = trial.planned();
    if (evaluator.stop_requested()) throw StopRequested{};
    return trial.exhausted() ? Termination::kBudgetExhausted : Termination::kConverged;
  }

 private:
  std::string Refusal(const Problem& problem) const {
    return fmt::format(
        "{} cannot run on {}: {} is a sampling-based planner and plans on a task's planning "
        "view (its segment test and segment cost), which {} does not have; use it on the "
        "trajectory tasks (delta2d, delta3d, maze2d, ...)",
        name_, problem.name(), name_, problem.name());
  }

  std::string name_;
  MakePlanner make_;
  bool simplify_;
  bool restarts_;  // the planner ends on its own: restart it until the budget is spent
  std::optional<PlannedPath> planned_;
};

// The nearest-neighbour structure: `grid` (an exact grid over the box, the default) or
// `linear` (the exhaustive search, slower; the same answers up to ties of equal distance).
struct NeighboursOption {
  std::string neighbours = "grid";
  void Bind(OptionList& list) {
    list.Add("neighbours", &neighbours,
             "nearest-neighbour search: grid (exact, over the box) or linear (exhaustive)",
             Rule::OneOf({"grid", "linear"}));
  }
  bool Linear() const { return neighbours == "linear"; }
};

// A range of 0 is OMPL's automatic choice (SelfConfig: a fraction of the box's diagonal).
void BindRange(OptionList& list, double* range) {
  list.Add("range", range,
           "longest extension in the vertex box's units; 0: OMPL's automatic value",
           Rule::AtLeast(0));
}

struct RrtStarOptions : NeighboursOption {
  double range = 0.0;          // 0: OMPL's automatic value
  double goal_bias = 0.05;     // OMPL's default
  double rewire_factor = 1.1;  // OMPL's default
  bool k_nearest = true;       // OMPL's default: rewire the k nearest (else a radius)
  void Bind(OptionList& list) {
    BindRange(list, &range);
    list.Add("goal_bias", &goal_bias, "probability of sampling the goal", Rule::Between(0, 1));
    list.Add("rewire_factor", &rewire_factor,
             "multiplier of the rewiring radius or k (>= 1 keeps asymptotic optimality)",
             Rule::Between(1, 100));
    list.Add("k_nearest", &k_nearest, "rewire the k nearest states (false: a radius)");
    NeighboursOption::Bind(list);
  }
  bool Restarts() const { return false; }
};

struct BitStarOptions {
  int samples_per_batch = 100;  // OMPL's default
  double rewire_factor = 1.1;   // OMPL's default
  bool k_nearest = true;        // OMPL's default
  bool pruning = true;          // OMPL's default
  int max_samples = 0;          // 0: one pass over the whole budget
  void Bind(OptionList& list) {
    list.Add("samples_per_batch", &samples_per_batch, "states sampled per batch",
             Rule::Between(1, 1000000));
    list.Add("rewire_factor", &rewire_factor, "multiplier of the connection radius or k",
             Rule::Between(1, 100));
    list.Add("k_nearest", &k_nearest, "connect the k nearest states (false: a radius)");
    list.Add("pruning", &pruning, "prune states that cannot improve the solution");
    list.Add("max_samples", &max_samples,
             "states sampled in one pass, after which a fresh pass starts (0: no limit)",
             Rule::Between(0, 100000000));
  }
  bool Restarts() const { return max_samples > 0; }
};

struct PrmStarOptions : NeighboursOption {
  int batch = 32;  // milestones between searches of the roadmap: only the trace's resolution
  void Bind(OptionList& list) {
    list.Add("batch", &batch,
             "milestones added between two searches of the roadmap (the trace's resolution)",
             Rule::Between(1, 1000000));
    NeighboursOption::Bind(list);
  }
  bool Restarts() const { return false; }
};

struct LazyPrmStarOptions : NeighboursOption {
  double range = 0.0;
  int milestones = 500;  // the roadmap size at which a pass ends (see RestartingLazyPrmStar)
  void Bind(OptionList& list) {
    BindRange(list, &range);
    list.Add("milestones", &milestones,
             "roadmap states at which a pass ends and a fresh roadmap starts (its samples cost "
             "no check)",
             Rule::Between(2, 1000000));
    NeighboursOption::Bind(list);
  }
  bool Restarts() const { return true; }
};

struct FmtStarOptions : NeighboursOption {
  int samples = 1000;              // OMPL's default
  double radius_multiplier = 1.1;  // OMPL's default
  bool heuristics = false;         // OMPL's default
  void Bind(OptionList& list) {
    list.Add("samples", &samples,
             "states sampled before the first pass's search; each later pass samples twice the "
             "previous",
             Rule::Between(2, 10000000));
    list.Add("radius_multiplier", &radius_multiplier, "multiplier of the connection radius",
             Rule::Between(0.1, 100));
    list.Add("heuristics", &heuristics, "order the search by cost-to-come plus cost-to-go");
    NeighboursOption::Bind(list);
  }
  bool Restarts() const { return true; }
};

struct RrtConnectOptions : NeighboursOption {
  double range = 0.0;
  bool simplify = true;  // OMPL's PathSimplifier on the path found, within the budget
  void Bind(OptionList& list) {
    BindRange(list, &range);
    list.Add("simplify", &simplify, "simplify the path found (shortcuts, smoothing)");
    NeighboursOption::Bind(list);
  }
  bool Restarts() const { return true; }
};

template <typename Options, typename Make>
void Add(AlgorithmRegistry& registry, const std::string& name, std::string description,
         Make make) {
  registry.Add(MakeEntry<Algorithm, Options>(
      name, std::move(description), [name, make](const Options& options) {
        bool simplify = false;
        if constexpr (requires { options.simplify; }) simplify = options.simplify;
        return std::make_unique<OmplPlanner>(
            name,
            [options, make](const ob::SpaceInformationPtr& si, SeedSource& seeds, int pass) {
              return make(options, si, seeds, pass);
            },
            simplify, options.Restarts());
      }));
}

}  // namespace

void RegisterOmplPlanners(AlgorithmRegistry& registry) {
  // OMPL logs to the console; a benchmark's output is its records.
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  Add<RrtStarOptions>(
      registry, "ompl-rrtstar", "OMPL RRT*: an asymptotically optimal tree planner (Karaman-Frazzoli)",
      [](const RrtStarOptions& o, const ob::SpaceInformationPtr& si, SeedSource& seeds, int) {
        auto planner = std::make_shared<SeededPlanner<og::RRTstar>>(seeds.Next(), o.Linear(), si);
        planner->setRange(o.range);
        planner->setGoalBias(o.goal_bias);
        planner->setRewireFactor(o.rewire_factor);
        planner->setKNearest(o.k_nearest);
        return ob::PlannerPtr(planner);
      });
  Add<RrtStarOptions>(
      registry, "ompl-informed-rrtstar",
      "OMPL Informed RRT*: RRT* sampling only where a better path can lie (Gammell et al.)",
      [](const RrtStarOptions& o, const ob::SpaceInformationPtr& si, SeedSource& seeds, int) {
        auto planner = std::make_shared<SeededPlanner<og::InformedRRTstar>>(seeds.Next(), o.Linear(),
                                                                           si);
        planner->setRange(o.range);
        planner->setGoalBias(o.goal_bias);
        planner->setRewireFactor(o.rewire_factor);
        planner->setKNearest(o.k_nearest);
        return ob::PlannerPtr(planner);
      });
  Add<BitStarOptions>(
      registry, "ompl-bitstar", "OMPL BIT*: batch informed trees, a lazy ordered search (Gammell et al.)",
      [](const BitStarOptions& o, const ob::SpaceInformationPtr& si, SeedSource&, int) {
        // BIT*'s nearest neighbours stay OMPL's default, GNAT (libompl instantiates no other):
        // its pivots come from a process-wide seeded RNG, but its searches are exact, so their
        // answers do not depend on the pivots.
        auto planner = std::make_shared<CappedBitStar>(
            si, static_cast<unsigned int>(o.samples_per_batch), o.max_samples);
        planner->setSamplesPerBatch(static_cast<unsigned int>(o.samples_per_batch));
        planner->setRewireFactor(o.rewire_factor);
        planner->setUseKNearest(o.k_nearest);
        planner->setPruning(o.pruning);
        return ob::PlannerPtr(planner);
      });
  Add<PrmStarOptions>(
      registry, "ompl-prmstar", "OMPL PRM*: a roadmap of the k* nearest connections (Karaman-Frazzoli)",
      [](const PrmStarOptions& o, const ob::SpaceInformationPtr& si, SeedSource& seeds, int) {
        auto planner = std::make_shared<DrivenPrmStar>(si, seeds.Next(), o.batch, o.Linear());
        return ob::PlannerPtr(planner);
      });
  Add<LazyPrmStarOptions>(
      registry, "ompl-lazyprmstar", "OMPL LazyPRM*: PRM* checking edges only on candidate paths, on a fresh roadmap each pass",
      [](const LazyPrmStarOptions& o, const ob::SpaceInformationPtr& si, SeedSource&, int) {
        auto planner = std::make_shared<RestartingLazyPrmStar>(si, o.milestones, o.Linear());
        planner->setRange(o.range);
        return ob::PlannerPtr(planner);
      });
  Add<FmtStarOptions>(
      registry, "ompl-fmtstar", "OMPL FMT*: fast marching trees over a sample set, drawn anew and twice as large each pass (Janson et al.)",
      [](const FmtStarOptions& o, const ob::SpaceInformationPtr& si, SeedSource&, int pass) {
        auto planner = std::make_shared<ChosenNeighboursFmt>(si, o.Linear());
        // Pass p samples 2^p times the first pass's states (at most the option's maximum).
        const double samples = std::ldexp(static_cast<double>(o.samples), std::min(pass, 30));
        planner->setNumSamples(static_cast<unsigned int>(std::min(samples, 1e7)));
        planner->setRadiusMultiplier(o.radius_multiplier);
        planner->setHeuristics(o.heuristics);
        return ob::PlannerPtr(planner);
      });
  Add<RrtConnectOptions>(
      registry, "ompl-rrtconnect",
      "OMPL RRT-Connect: two trees grown towards each other, the path then simplified; again on fresh trees until the budget is used",
      [](const RrtConnectOptions& o, const ob::SpaceInformationPtr& si, SeedSource& seeds, int) {
        auto planner = std::make_shared<SeededPlanner<og::RRTConnect>>(seeds.Next(), o.Linear(), si,
                                                                      false);
        planner->setRange(o.range);
        return ob::PlannerPtr(planner);
      });
}

}  // namespace trajbench
