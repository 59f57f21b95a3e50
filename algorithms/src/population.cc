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

void WorstTracker::Build(const Eigen::Ref<const Eigen::VectorXd>& values) {
  heap_.clear();
  for (Eigen::Index i = 0; i < values.size(); ++i) heap_.emplace_back(values[i], i);
  // std::less on pairs: the largest value (the worst) on top, the larger index among ties.
  std::make_heap(heap_.begin(), heap_.end());
}

Eigen::Index WorstTracker::Offer(double value) {
  if (heap_.empty() || !(value < heap_.front().first)) return -1;
  const Eigen::Index replaced = heap_.front().second;
  // Replace the top and sift it down: one pass, about half the work of pop_heap + push_heap.
  const std::pair<double, Eigen::Index> entry{value, replaced};
  const std::size_t size = heap_.size();
  std::size_t hole = 0;
  for (std::size_t child = 1; child < size; child = 2 * hole + 1) {
    // The worse child, without branches: their outcome is unpredictable, and mispredictions
    // were most of the cost.
    child += static_cast<std::size_t>(child + 1 < size && Worse(heap_[child + 1], heap_[child]));
    if (!Worse(heap_[child], entry)) break;
    heap_[hole] = heap_[child];
    hole = child;
  }
  heap_[hole] = entry;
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
