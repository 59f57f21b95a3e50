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
// when it is better". A 4-ary tournament tree over (value, index) pairs: each leaf is an
// individual, each inner node holds the worst of its four children, the root the worst of all,
// so offering 2S candidates to H individuals costs O(H + S log H) rather than O(S H). Ties are
// broken by index, so the worst is one definite individual.
class WorstTracker {
 public:
  // Reserves room for `size` individuals (call once, before the steady state).
  void Reserve(Eigen::Index size);

  // Builds the tree over the current values. It stays true to them as long as they change
  // only by Offer, so a steady state builds it once.
  void Build(const Eigen::Ref<const Eigen::VectorXd>& values);

  // The index of the worst individual.
  Eigen::Index worst() const { return IndexOf(nodes_.back()); }
  double worst_value() const { return ValueOf(nodes_.back()); }

  // Offers a candidate of cost `value`: returns the index it replaces (the worst, whose new
  // value is now `value`), or -1 when it is not strictly better than the worst.
  Eigen::Index Offer(double value);

 private:
  // (value, index) as one 128-bit integer whose order is theirs, so that a comparison is two
  // instructions: the high word the value's bits mapped to an unsigned integer in the same
  // order (-0 as +0: they compare equal), the low word index + 1 (0: a padding leaf).
  // Values are never NaN (the Evaluator makes NaN +inf).
  __extension__ using Entry = unsigned __int128;
  static Entry MakeEntry(double value, Eigen::Index index);
  static Eigen::Index IndexOf(Entry entry) {
    return static_cast<Eigen::Index>(static_cast<std::uint64_t>(entry)) - 1;
  }
  static double ValueOf(Entry entry);

  // Level 0 (the leaves, individual i at i, padded to 4^levels_) first, the root last.
  std::vector<Entry> nodes_;
  int levels_ = 0;
  Eigen::Index size_ = 0;
};

// The indices of the `count` best values (count <= 3 in practice), best first; ties by index.
// Fills `best` (preallocated to `count`) without allocating.
void BestIndices(const Eigen::Ref<const Eigen::VectorXd>& values, std::span<Eigen::Index> best);

}  // namespace trajbench::detail
