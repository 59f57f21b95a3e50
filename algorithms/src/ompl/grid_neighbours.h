// Exact nearest neighbours on a uniform grid over the vertex box, for the planners' trees and
// roadmaps (included by ompl_planners.cc alone).
//
// OMPL's default structure, GNAT, picks its pivots from the process-wide generator, and the
// exhaustive NearestNeighborsLinear costs a distance per element per query (most of a
// planner's time once its tree holds thousands of states). Here the elements sit in the cells
// of a grid over the box; a query visits rings of cells around the query's cell until every
// cell further out is farther than the answers found (the distance from the query to the
// ring's faces bounds it), so its answers are exactly the exhaustive search's. Ties of equal
// distance go to the element added first, so the answers do not depend on anything but the
// sequence of insertions and removals. The grid refines itself (twice the cells per axis) as
// the elements outnumber the cells.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/Exception.h>
#include <unordered_map>
#include <utility>
#include <vector>

namespace trajbench::detail {

template <typename T>
class GridNeighbours final : public ompl::NearestNeighbors<T> {
 public:
  // The coordinates of an element (m of them): the state the planner's distance function
  // measures, which must be the Euclidean distance of these coordinates.
  using Coordinates = std::function<const double*(const T&)>;

  GridNeighbours(std::vector<double> lower, std::vector<double> upper, Coordinates coordinates)
      : lower_(std::move(lower)), upper_(std::move(upper)), coordinates_(std::move(coordinates)),
        m_(static_cast<int>(lower_.size())) {
    Resize(kInitialCellsPerAxis);
  }

  bool reportsSortedResults() const override { return true; }
  void clear() override {
    order_.clear();
    where_.clear();
    Resize(kInitialCellsPerAxis);
  }
  void add(const T& data) override {
    const std::uint64_t seq = next_seq_++;
    const std::size_t cell = CellOf(coordinates_(data));
    cells_[cell].push_back({data, seq});
    where_[data] = {cell, seq};
    order_.emplace(seq, data);
    if (order_.size() > kLoad * cells_.size() && per_axis_ * 2 <= MaxCellsPerAxis())
      Resize(per_axis_ * 2);
  }
  bool remove(const T& data) override {
    const auto it = where_.find(data);
    if (it == where_.end()) return false;
    auto& cell = cells_[it->second.first];
    const std::uint64_t seq = it->second.second;
    cell.erase(std::find_if(cell.begin(), cell.end(),
                            [seq](const Entry& e) { return e.seq == seq; }));
    order_.erase(seq);
    where_.erase(it);
    return true;
  }
  T nearest(const T& data) const override {
    std::vector<T> nbh;
    nearestK(data, 1, nbh);
    if (nbh.empty()) throw ompl::Exception("No elements found in nearest neighbors data structure");
    return nbh.front();
  }
  void nearestK(const T& data, std::size_t k, std::vector<T>& nbh) const override {
    nbh.clear();
    if (k == 0 || order_.empty()) return;
    std::vector<Found> best;  // a max-heap of the k best so far, by (distance, seq)
    Search(data, [&](const Entry& e, double d) {
      const Found f{d, e.seq, e.value};
      if (best.size() < k) {
        best.push_back(f);
        std::push_heap(best.begin(), best.end());
      } else if (f < best.front()) {
        std::pop_heap(best.begin(), best.end());
        best.back() = f;
        std::push_heap(best.begin(), best.end());
      }
    }, [&](double bound) {
      return best.size() == k && best.front().distance < bound * kBoundSafety;
    });
    std::sort(best.begin(), best.end());
    for (const Found& f : best) nbh.push_back(f.value);
  }
  void nearestR(const T& data, double radius, std::vector<T>& nbh) const override {
    nbh.clear();
    std::vector<Found> found;
    Search(data, [&](const Entry& e, double d) {
      if (d <= radius) found.push_back({d, e.seq, e.value});
    }, [&](double bound) { return radius < bound * kBoundSafety; });
    std::sort(found.begin(), found.end());
    for (const Found& f : found) nbh.push_back(f.value);
  }
  std::size_t size() const override { return order_.size(); }
  void list(std::vector<T>& data) const override {
    data.clear();
    for (const auto& [seq, value] : order_) data.push_back(value);
  }

 private:
  struct Entry {
    T value;
    std::uint64_t seq;
  };
  struct Found {
    double distance;
    std::uint64_t seq;
    T value;
    bool operator<(const Found& o) const {
      return distance < o.distance || (distance == o.distance && seq < o.seq);
    }
  };

  static constexpr int kInitialCellsPerAxis = 4;
  static constexpr std::size_t kLoad = 4;  // elements per cell before the grid refines
  // A bound from the coordinates is compared with the distance function's values, which may
  // differ from it in the last bits: a cell is skipped only when clearly farther.
  static constexpr double kBoundSafety = 1.0 - 1e-9;

  std::size_t MaxCellsPerAxis() const {
    return m_ <= 1 ? (1u << 20) : m_ == 2 ? (1u << 10) : m_ == 3 ? (1u << 7) : 8u;
  }

  void Resize(std::size_t per_axis) {
    per_axis_ = per_axis;
    width_.assign(static_cast<std::size_t>(m_), 0.0);
    std::size_t count = 1;
    for (int a = 0; a < m_; ++a) {
      width_[static_cast<std::size_t>(a)] =
          (upper_[static_cast<std::size_t>(a)] - lower_[static_cast<std::size_t>(a)]) /
          static_cast<double>(per_axis_);
      count *= per_axis_;
    }
    cells_.assign(count, {});
    for (const auto& [seq, value] : order_) {
      const std::size_t cell = CellOf(coordinates_(value));
      cells_[cell].push_back({value, seq});
      where_[value] = {cell, seq};
    }
  }

  std::size_t AxisCell(int a, double x) const {
    const auto s = static_cast<std::size_t>(a);
    const double t = width_[s] > 0 ? (x - lower_[s]) / width_[s] : 0.0;
    if (!(t > 0)) return 0;
    return std::min(static_cast<std::size_t>(t), per_axis_ - 1);
  }
  std::size_t CellOf(const double* q) const {
    std::size_t cell = 0;
    for (int a = m_ - 1; a >= 0; --a) cell = cell * per_axis_ + AxisCell(a, q[a]);
    return cell;
  }

  // Visits the cells ring by ring around the query's cell (ring r: the cells at Chebyshev
  // distance r), calling visit on each element, until done(bound) with bound the least
  // distance from the query to any element outside the rings visited.
  template <typename Visit, typename Done>
  void Search(const T& data, Visit visit, Done done) const {
    const double* q = coordinates_(data);
    std::vector<std::ptrdiff_t> centre(static_cast<std::size_t>(m_));
    for (int a = 0; a < m_; ++a)
      centre[static_cast<std::size_t>(a)] = static_cast<std::ptrdiff_t>(AxisCell(a, q[a]));
    const auto n = static_cast<std::ptrdiff_t>(per_axis_);
    std::vector<std::ptrdiff_t> index(static_cast<std::size_t>(m_));
    for (std::ptrdiff_t ring = 0;; ++ring) {
      // Every cell of the cube [centre - ring, centre + ring] (clipped) on its surface.
      std::vector<std::ptrdiff_t> low(static_cast<std::size_t>(m_)), high(low);
      for (int a = 0; a < m_; ++a) {
        const auto s = static_cast<std::size_t>(a);
        low[s] = std::max<std::ptrdiff_t>(centre[s] - ring, 0);
        high[s] = std::min<std::ptrdiff_t>(centre[s] + ring, n - 1);
      }
      index = low;
      while (true) {
        bool surface = false;
        std::size_t cell = 0;
        for (int a = m_ - 1; a >= 0; --a) {
          const auto s = static_cast<std::size_t>(a);
          const std::ptrdiff_t off = index[s] - centre[s];
          if (off == ring || off == -ring) surface = true;
          cell = cell * per_axis_ + static_cast<std::size_t>(index[s]);
        }
        if (surface) {
          for (const Entry& e : cells_[cell]) visit(e, this->distFun_(e.value, data));
        }
        int a = 0;
        for (; a < m_; ++a) {
          const auto s = static_cast<std::size_t>(a);
          if (++index[s] <= high[s]) break;
          index[s] = low[s];
        }
        if (a == m_) break;
      }
      // The least distance from q to a point outside the cube: to its nearest face that is
      // not the grid's edge (beyond an edge face there are no cells).
      double bound = std::numeric_limits<double>::infinity();
      for (int a = 0; a < m_; ++a) {
        const auto s = static_cast<std::size_t>(a);
        if (centre[s] - ring > 0)
          bound = std::min(bound, q[a] - (lower_[s] + static_cast<double>(low[s]) * width_[s]));
        if (centre[s] + ring < n - 1)
          bound = std::min(bound,
                           lower_[s] + static_cast<double>(high[s] + 1) * width_[s] - q[a]);
      }
      if (bound == std::numeric_limits<double>::infinity()) return;
      if (done(std::max(bound, 0.0))) return;
    }
  }

  std::vector<double> lower_, upper_;
  Coordinates coordinates_;
  int m_;
  std::size_t per_axis_ = 0;
  std::vector<double> width_;
  std::vector<std::vector<Entry>> cells_;
  std::unordered_map<T, std::pair<std::size_t, std::uint64_t>> where_;
  std::map<std::uint64_t, T> order_;  // the elements in the order they were added
  std::uint64_t next_seq_ = 0;
};

}  // namespace trajbench::detail
