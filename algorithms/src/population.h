#pragma once

// Building blocks shared by the population algorithms. Private to trajbench_algorithms (not
// installed, included from src/ and the tests):
// names and behaviour may change without notice.

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "trajbench/core/problem.h"
#include "trajbench/core/rng.h"

namespace trajbench::detail {

// Fills every column of `points` with a uniform point of `box`, column by column (the draw
// order is part of the result, so it is fixed).
void SampleUniform(const Bounds& box, Rng& rng, Eigen::Ref<Eigen::MatrixXd> points);

// The steady-state rule of the paper's GA and GWO: "a candidate replaces the worst individual
// when it is better". A 4-ary max-heap over (value, index) finds the worst in O(log H), so
// offering 2S candidates to H individuals costs O(H + S log H) rather than O(S H). Ties are
// broken by index, so the worst is one definite individual whatever the heap's layout.
class WorstTracker {
 public:
  // Reserves room for `size` individuals (call once, before the steady state).
  void Reserve(Eigen::Index size) { heap_.reserve(static_cast<std::size_t>(size)); }

  // Builds the heap over the current values.
  void Build(const Eigen::Ref<const Eigen::VectorXd>& values);

  // The index of the worst individual.
  Eigen::Index worst() const { return heap_.front().second; }
  double worst_value() const { return heap_.front().first; }

  // Offers a candidate of cost `value`: returns the index it replaces (the worst, whose new
  // value is now `value`), or -1 when it is not strictly better than the worst.
  Eigen::Index Offer(double value);

 private:
  // Puts `entry` at `hole` and moves it down to where the heap order holds. By value: it may
  // be a copy of an element that the sift overwrites.
  void SiftDown(std::size_t hole, std::pair<double, Eigen::Index> entry);

  std::vector<std::pair<double, Eigen::Index>> heap_;
};

// The indices of the `count` best values (count <= 3 in practice), best first; ties by index.
// Fills `best` (preallocated to `count`) without allocating.
void BestIndices(const Eigen::Ref<const Eigen::VectorXd>& values, std::span<Eigen::Index> best);

}  // namespace trajbench::detail
