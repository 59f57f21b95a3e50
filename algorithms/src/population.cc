#include "population.h"

#include <algorithm>
#include <limits>

namespace trajbench::detail {
namespace {

// (value, index) pairs in lexicographic order, as std::less on pairs, but evaluated without
// short-circuit branches.
bool Worse(const std::pair<double, Eigen::Index>& a, const std::pair<double, Eigen::Index>& b) {
  return (a.first > b.first) | ((a.first == b.first) & (a.second > b.second));
}

}  // namespace

void SampleUniform(const Bounds& box, Rng& rng, Eigen::Ref<Eigen::MatrixXd> points) {
  for (Eigen::Index j = 0; j < points.cols(); ++j) {
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
      points(i, j) = rng.Uniform(box.lower[i], box.upper[i]);
    }
  }
}

// A 4-ary max-heap under Worse: node h's children are 4h + 1 .. 4h + 4. Half the depth of a
// binary heap (5 levels for 1000 individuals), and the worst of four children is found by
// three independent comparisons, so a sift-down waits on half as many dependent loads.
// (value, index) pairs are all distinct (indices are), so Worse is a strict total order and
// the top is the one worst pair whatever the heap's shape: the replaced index of every offer
// is the naive rule's.
void WorstTracker::SiftDown(std::size_t hole, const std::pair<double, Eigen::Index> entry) {
  const std::size_t size = heap_.size();
  while (true) {
    const std::size_t first = 4 * hole + 1;
    if (first >= size) break;
    std::size_t worst = first;
    if (first + 3 < size) {
      // Without branches: their outcome is unpredictable, and mispredictions were most of
      // the cost.
      const std::size_t left =
          first + static_cast<std::size_t>(Worse(heap_[first + 1], heap_[first]));
      const std::size_t right =
          first + 2 + static_cast<std::size_t>(Worse(heap_[first + 3], heap_[first + 2]));
      worst = Worse(heap_[right], heap_[left]) ? right : left;
    } else {
      for (std::size_t child = first + 1; child < size; ++child)
        if (Worse(heap_[child], heap_[worst])) worst = child;
    }
    if (!Worse(heap_[worst], entry)) break;
    heap_[hole] = heap_[worst];
    hole = worst;
  }
  heap_[hole] = entry;
}

void WorstTracker::Build(const Eigen::Ref<const Eigen::VectorXd>& values) {
  heap_.clear();
  for (Eigen::Index i = 0; i < values.size(); ++i) heap_.emplace_back(values[i], i);
  // Bottom-up: every node from the last parent to the root sifted down into its subtree.
  for (std::size_t node = heap_.size() / 4 + 1; node-- > 0;) {
    if (4 * node + 1 < heap_.size()) SiftDown(node, heap_[node]);
  }
}

Eigen::Index WorstTracker::Offer(double value) {
  if (heap_.empty() || !(value < heap_.front().first)) return -1;
  const Eigen::Index replaced = heap_.front().second;
  // Replace the top and sift it down: one pass, about half the work of a pop and a push.
  SiftDown(0, {value, replaced});
  return replaced;
}

void BestIndices(const Eigen::Ref<const Eigen::VectorXd>& values, std::span<Eigen::Index> best) {
  const auto better = [&](Eigen::Index a, Eigen::Index b) {
    return values[a] < values[b] || (values[a] == values[b] && a < b);
  };
  const std::size_t count = std::min<std::size_t>(best.size(), values.size());
  std::size_t filled = 0;
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    // Insertion into the short sorted list `best[0, filled)`.
    std::size_t position = filled;
    while (position > 0 && better(i, best[position - 1])) --position;
    if (position >= count) continue;
    for (std::size_t k = std::min(filled, count - 1); k > position; --k) best[k] = best[k - 1];
    best[position] = i;
    if (filled < count) ++filled;
  }
  // Fewer individuals than leaders: repeat the best (GWO with H < 3).
  for (std::size_t k = filled; k < best.size(); ++k) best[k] = best[0];
}

}  // namespace trajbench::detail
