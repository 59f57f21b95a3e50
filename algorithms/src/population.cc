#include "population.h"

#include <algorithm>
#include <limits>

namespace trajbench::detail {
namespace {

// (value, index) pairs in lexicographic order, as std::less on pairs, but evaluated without
// short-circuit branches.
template <typename E>
bool Worse(const E& a, const E& b) {
  return (a.value > b.value) | ((a.value == b.value) & (a.index > b.index));
}

// Padding leaves: never the worst of a group holding an individual, even one of cost -inf
// (the index breaks that tie).
constexpr double kNoValue = -std::numeric_limits<double>::infinity();

}  // namespace

void SampleUniform(const Bounds& box, Rng& rng, Eigen::Ref<Eigen::MatrixXd> points) {
  for (Eigen::Index j = 0; j < points.cols(); ++j) {
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
      points(i, j) = rng.Uniform(box.lower[i], box.upper[i]);
    }
  }
}

// (value, index) pairs are all distinct (indices are), so Worse is a strict total order and
// the root is the one worst pair however the comparisons are grouped: the replaced index of
// every offer is the naive rule's.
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
    nodes_[i] = i < static_cast<std::size_t>(size_)
                    ? Entry{values[static_cast<Eigen::Index>(i)], static_cast<Eigen::Index>(i)}
                    : Entry{kNoValue, -1};
  }
  for (std::size_t below = 0; width > 1; below += width, width /= 4) {
    Entry* children = &nodes_[below];
    Entry* parents = children + width;
    for (std::size_t p = 0; p < width / 4; ++p) {
      const Entry* c = children + 4 * p;
      const Entry& left = Worse(c[1], c[0]) ? c[1] : c[0];
      const Entry& right = Worse(c[3], c[2]) ? c[3] : c[2];
      parents[p] = Worse(right, left) ? right : left;
    }
  }
}

Eigen::Index WorstTracker::Offer(double value) {
  if (size_ == 0 || !(value < nodes_.back().value)) return -1;
  const Eigen::Index replaced = nodes_.back().index;
  // The new leaf climbs the replaced one's path: at each level the node becomes the worse of
  // it and the worst of its three siblings. The siblings are not on the path, so their
  // comparisons (index arithmetic, no branches: their outcome is unpredictable) do not wait
  // on the climb; only the one comparison per level with the climbing entry does.
  Entry climbing{value, replaced};
  auto pos = static_cast<std::size_t>(replaced);
  Entry* level = nodes_.data();
  std::size_t width = std::size_t{1} << (2 * levels_);
  level[pos] = climbing;
  for (int l = 0; l < levels_; ++l) {
    const std::size_t base = pos & ~std::size_t{3}, j = pos & 3;
    const std::size_t sibling = base + (j ^ 1);
    const std::size_t pair = base + ((j & 2) ^ 2);  // the other two children
    const std::size_t pair_worst =
        pair + static_cast<std::size_t>(Worse(level[pair + 1], level[pair]));
    // sibling or pair_worst by a mask: a conditional here compiles to a branch that
    // mispredicts about every other level.
    const std::size_t mask = 0 - static_cast<std::size_t>(Worse(level[pair_worst], level[sibling]));
    const Entry& others = level[sibling ^ ((sibling ^ pair_worst) & mask)];
    // Mostly the same outcome level after level (the new leaf is better than most): a branch.
    if (Worse(others, climbing)) climbing = others;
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
