#pragma once

// Building blocks shared by the population algorithms. Private to trajbench_algorithms (not
// installed, included from src/ and the tests):
// names and behaviour may change without notice.

#include <Eigen/Core>
#include <bit>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "trajbench/core/algorithm.h"
#include "trajbench/core/evaluator.h"
#include "trajbench/core/options.h"
#include "trajbench/core/problem.h"
#include "trajbench/core/rng.h"

namespace trajbench::detail {

// Fills every column of `points` with a uniform point of `box`, column by column (the draw
// order is part of the result, so it is fixed).
void SampleUniform(const Bounds& box, Rng& rng, Eigen::Ref<Eigen::MatrixXd> points);

// The steady-state rule of the paper's GA and GWO: "a candidate replaces the worst individual
// when it is better". A tournament tree over (value, index) pairs, kept as a loser tree: each
// leaf is an individual, each inner node holds the better pair of the match played there (its
// loser), and the worst of all is kept apart. A replacement always hits the worst's leaf, which
// won every match on its path, so the new pair replays just those matches against the losers
// stored there: one comparison per level, no sibling to read. Offering 2S candidates to H
// individuals costs O(H + S log H) rather than O(S H). Ties are broken by index, so the worst
// is one definite individual.
class WorstTracker {
 public:
  // Reserves room for `size` individuals (call once, before the steady state).
  void Reserve(Eigen::Index size);

  // Builds the tree over the current values. It stays true to them as long as they change
  // only by Offer, so a steady state builds it once.
  void Build(const Eigen::Ref<const Eigen::VectorXd>& values);

  // The index of the worst individual.
  Eigen::Index worst() const { return IndexOf(worst_); }
  double worst_value() const { return ValueOf(worst_); }

  // Offers a candidate of cost `value`: returns the index it replaces (the worst, whose new
  // value is now `value`), or -1 when it is not strictly better than the worst. Inline: the
  // refusal is one comparison of keys, and the replay a short loop.
  Eigen::Index Offer(double value) {
    const std::uint64_t key = KeyOf(value);
    // key < the worst's key exactly when value < the worst value (the keys keep the order).
    if (!(key < static_cast<std::uint64_t>(worst_ >> 64))) return -1;
    const Eigen::Index replaced = worst();
    Entry climbing = (static_cast<Entry>(key) << 64) | static_cast<std::uint64_t>(replaced + 1);
    for (std::size_t node = (leaves_ + static_cast<std::size_t>(replaced)) / 2; node > 0;
         node /= 2) {
      // The worse pair goes on up, the better one stays as this match's loser.
      const Entry loser = losers_[node];
      const bool up = loser > climbing;
      losers_[node] = up ? climbing : loser;
      climbing = up ? loser : climbing;
    }
    worst_ = climbing;
    return replaced;
  }

 private:
  // (value, index) as one 128-bit integer whose order is theirs, so that a comparison is two
  // instructions: the high word the value's bits mapped to an unsigned integer in the same
  // order (-0 as +0: they compare equal), the low word index + 1 (0: a padding leaf).
  // Values are never NaN (the Evaluator makes NaN +inf).
  __extension__ using Entry = unsigned __int128;
  static std::uint64_t KeyOf(double value) {
    // + 0.0 turns -0 into +0 and leaves every other value as it is. Positive values keep
    // their bits' order with the top bit set; negative ones (top bit set) reverse it when
    // negated.
    const auto bits = std::bit_cast<std::uint64_t>(value + 0.0);
    return bits >> 63 ? ~bits : bits | (std::uint64_t{1} << 63);
  }
  static Eigen::Index IndexOf(Entry entry) {
    return static_cast<Eigen::Index>(static_cast<std::uint64_t>(entry)) - 1;
  }
  static double ValueOf(Entry entry);

  // Inner node k (1 <= k < leaves_) plays the winners of nodes 2k and 2k + 1; leaf i is node
  // leaves_ + i (not stored), padded to a power of two with pairs of 0, below every
  // individual (even one of cost -inf). losers_[0] is unused.
  std::vector<Entry> losers_;
  Entry worst_ = 0;
  std::size_t leaves_ = 1;
  Eigen::Index size_ = 0;
};

// The steady state of the paper's GA and GWO: H individuals and a batch of candidates that
// replace the worst individual one by one, in their order, when they are better.
class SteadyState {
 public:
  // Sizes the population (dimension x H), the candidates (dimension x batch) and the tracker.
  void Resize(Eigen::Index dimension, Eigen::Index size, Eigen::Index batch);

  // Evaluates the first population and builds the tracker over its values, which from then
  // on change only by EvaluateCandidates: a run builds it once.
  void EvaluatePopulation(Evaluator& evaluator);

  // Evaluates the candidates and offers them in column order: an accepted one takes the
  // worst's column and value, and `replaced(individual, candidate)` is told, for the caller's
  // own per-individual state (the GA's genes).
  template <typename Replaced>
  void EvaluateCandidates(Evaluator& evaluator, Replaced&& replaced) {
    evaluator.EvaluateBatch(candidates, candidate_values);
    for (Eigen::Index c = 0; c < candidates.cols(); ++c) {
      const Eigen::Index individual = worst_.Offer(candidate_values[c]);
      if (individual < 0) continue;
      population.col(individual) = candidates.col(c);
      values[individual] = candidate_values[c];
      replaced(individual, c);
    }
  }

  Eigen::MatrixXd population;  // dimension x H
  Eigen::VectorXd values;      // H
  Eigen::MatrixXd candidates;  // dimension x batch
  Eigen::VectorXd candidate_values;

 private:
  WorstTracker worst_;
};

// The frame every in-house algorithm (GA, GWO, PSO, random search) shares: its options, its
// name, the evaluations a run uses on its own, and the iterative driver's two hooks, which
// go to the algorithm's `State` (its state between generations):
//   void Initialize(const Options& options, SearchContext& context);
//   bool Step(const Options& options, SearchContext& context, std::int64_t iteration);
// So an algorithm writes only its state, its initialisation and one step.
template <typename Options, typename State>
class InHouseAlgorithm final : public IterativeAlgorithm {
 public:
  // `iterations`: the generations the driver runs; `evaluations_per_run`: none when a run
  // goes on until the budget is spent.
  InHouseAlgorithm(std::string_view name, const Options& options, std::int64_t iterations,
                   std::optional<std::int64_t> evaluations_per_run)
      : IterativeAlgorithm(iterations),
        name_(name),
        options_(options),
        evaluations_per_run_(evaluations_per_run) {}

  std::string_view name() const override { return name_; }
  std::optional<std::int64_t> EvaluationsPerRun(int /*dimension*/) const override {
    return evaluations_per_run_;
  }

 protected:
  void Initialize(SearchContext& context) override { state_.Initialize(options_, context); }
  bool Step(SearchContext& context, std::int64_t iteration) override {
    return state_.Step(options_, context, iteration);
  }

 private:
  std::string_view name_;
  Options options_;
  std::optional<std::int64_t> evaluations_per_run_;
  State state_;
};

// The factories' common body: validates `options` (an InputError naming the option) and
// builds the algorithm; the arguments are InHouseAlgorithm's.
template <typename State, typename Options>
std::unique_ptr<Algorithm> MakeInHouse(std::string_view name, const Options& options,
                                       std::int64_t iterations,
                                       std::optional<std::int64_t> evaluations_per_run) {
  ValidateOptions(std::string(name), options);
  return std::make_unique<InHouseAlgorithm<Options, State>>(name, options, iterations,
                                                            evaluations_per_run);
}

// The indices of the `count` best values (count <= 3 in practice), best first; ties by index.
// Fills `best` (preallocated to `count`) without allocating.
void BestIndices(const Eigen::Ref<const Eigen::VectorXd>& values, std::span<Eigen::Index> best);

}  // namespace trajbench::detail
