#include "population.h"

#include <algorithm>
#include <bit>

namespace trajbench::detail {
namespace {}  // namespace

void SampleUniform(const Bounds& box, Rng& rng, Eigen::Ref<Eigen::MatrixXd> points) {
  for (Eigen::Index j = 0; j < points.cols(); ++j) {
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
      points(i, j) = rng.Uniform(box.lower[i], box.upper[i]);
    }
  }
}

// (value, index) pairs are all distinct (indices are), so their order is a strict total order
// and the root is the one worst pair however the comparisons are grouped: the replaced index
// of every offer is the naive rule's.
WorstTracker::Entry WorstTracker::MakeEntry(double value, Eigen::Index index) {
  // + 0.0 turns -0 into +0 and leaves every other value as it is. Positive values keep their
  // bits' order with the top bit set; negative ones (top bit set) reverse it when negated.
  const auto bits = std::bit_cast<std::uint64_t>(value + 0.0);
  const std::uint64_t key = bits >> 63 ? ~bits : bits | (std::uint64_t{1} << 63);
  return (static_cast<Entry>(key) << 64) | static_cast<std::uint64_t>(index + 1);
}

double WorstTracker::ValueOf(Entry entry) {
  const auto key = static_cast<std::uint64_t>(entry >> 64);
  return std::bit_cast<double>(key >> 63 ? key & ~(std::uint64_t{1} << 63) : ~key);
}

void WorstTracker::Reserve(Eigen::Index size) {
  size_ = size;
  levels_ = 0;
  std::size_t leaves = 1;
  while (leaves < static_cast<std::size_t>(size)) {
    leaves *= 4;
    ++levels_;
  }
  // 4^L + 4^(L-1) + ... + 1 nodes.
  nodes_.resize((4 * leaves - 1) / 3);
}

void WorstTracker::Build(const Eigen::Ref<const Eigen::VectorXd>& values) {
  if (values.size() != size_ || nodes_.empty()) Reserve(values.size());
  std::size_t width = std::size_t{1} << (2 * levels_);
  for (std::size_t i = 0; i < width; ++i) {
    const auto index = static_cast<Eigen::Index>(i);
    // Padding leaves are 0: below every individual, even one of cost -inf.
    nodes_[i] = index < size_ ? MakeEntry(values[index], index) : Entry{0};
  }
  for (std::size_t below = 0; width > 1; below += width, width /= 4) {
    Entry* children = &nodes_[below];
    Entry* parents = children + width;
    for (std::size_t p = 0; p < width / 4; ++p) {
      const Entry* c = children + 4 * p;
      parents[p] = std::max(std::max(c[0], c[1]), std::max(c[2], c[3]));
    }
  }
}

Eigen::Index WorstTracker::Offer(double value) {
  if (size_ == 0 || !(value < worst_value())) return -1;
  const Eigen::Index replaced = worst();
  // The new leaf climbs the replaced one's path: at each level the node becomes the worse of
  // it and the worst of its three siblings. The siblings are not on the path, so their
  // comparisons do not wait on the climb; only the one per level with the climbing entry does.
  Entry climbing = MakeEntry(value, replaced);
  auto pos = static_cast<std::size_t>(replaced);
  Entry* level = nodes_.data();
  std::size_t width = std::size_t{1} << (2 * levels_);
  level[pos] = climbing;
  for (int l = 0; l < levels_; ++l) {
    const std::size_t base = pos & ~std::size_t{3}, j = pos & 3;
    const Entry others =
        std::max(level[base + (j ^ 1)], std::max(level[base + (j ^ 2)], level[base + (j ^ 3)]));
    climbing = std::max(climbing, others);
    level += width;
    width /= 4;
    pos /= 4;
    level[pos] = climbing;
  }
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
