#include "population.h"

#include <algorithm>

namespace trajbench::detail {
void SampleUniform(const Bounds& box, Rng& rng, Eigen::Ref<Eigen::MatrixXd> points) {
  for (Eigen::Index j = 0; j < points.cols(); ++j) {
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
      points(i, j) = rng.Uniform(box.lower[i], box.upper[i]);
    }
  }
}

// (value, index) pairs are all distinct (indices are), so their order is a strict total order
// and the worst is the one largest pair however the matches are grouped: the replaced index of
// every offer is the naive rule's.
double WorstTracker::ValueOf(Entry entry) {
  const auto key = static_cast<std::uint64_t>(entry >> 64);
  return std::bit_cast<double>(key >> 63 ? key & ~(std::uint64_t{1} << 63) : ~key);
}

void WorstTracker::Reserve(Eigen::Index size) {
  size_ = size;
  leaves_ = 1;
  while (leaves_ < static_cast<std::size_t>(size)) leaves_ *= 2;
  losers_.resize(leaves_);
}

void WorstTracker::Build(const Eigen::Ref<const Eigen::VectorXd>& values) {
  if (values.size() != size_ || losers_.empty()) Reserve(values.size());
  // The winner of every node, leaves included, bottom up; the tree keeps the losers.
  std::vector<Entry> winners(2 * leaves_);
  for (std::size_t i = 0; i < leaves_; ++i) {
    const auto index = static_cast<Eigen::Index>(i);
    winners[leaves_ + i] = index < size_ ? (static_cast<Entry>(KeyOf(values[index])) << 64) |
                                               static_cast<std::uint64_t>(index + 1)
                                         : Entry{0};
  }
  for (std::size_t node = leaves_ - 1; node > 0; --node) {
    winners[node] = std::max(winners[2 * node], winners[2 * node + 1]);
    losers_[node] = std::min(winners[2 * node], winners[2 * node + 1]);
  }
  worst_ = winners[1];
}

void SteadyState::Resize(Eigen::Index dimension, Eigen::Index size, Eigen::Index batch) {
  population.resize(dimension, size);
  values.resize(size);
  candidates.resize(dimension, batch);
  candidate_values.resize(batch);
  worst_.Reserve(size);
}

void SteadyState::EvaluatePopulation(Evaluator& evaluator) {
  evaluator.EvaluateBatch(population, values);
  worst_.Build(values);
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
