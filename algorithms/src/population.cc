#include "trajbench/algorithms/detail/population.h"

#include <algorithm>
#include <limits>

namespace trajbench::detail {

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
  std::pop_heap(heap_.begin(), heap_.end());
  heap_.back().first = value;
  std::push_heap(heap_.begin(), heap_.end());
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
