#include "trajbench/algorithms/planning.h"

#include <cstddef>
#include <limits>

#include "trajbench/core/error.h"

namespace trajbench {

std::optional<bool> SegmentMemo::Verdict(std::span<const double> a, std::span<const double> b) {
  Key key{std::vector<double>(a.begin(), a.end()), std::vector<double>(b.begin(), b.end())};
  if (const auto it = verdicts_.find(key); it != verdicts_.end()) return it->second;
  if (budget_.left() - 1 < reserve_ || !budget_.TrySpend(1)) return std::nullopt;
  const bool valid = view_.SegmentValid(a, b);
  verdicts_.emplace(std::move(key), valid);
  return valid;
}

void SegmentMemo::Remember(std::span<const double> a, std::span<const double> b, bool valid) {
  verdicts_.insert_or_assign(
      Key{std::vector<double>(a.begin(), a.end()), std::vector<double>(b.begin(), b.end())},
      valid);
}

double PathCost(const PlanningView& view, const std::vector<std::vector<double>>& path) {
  double total = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) total += view.SegmentCost(path[i - 1], path[i]);
  return total;
}

std::vector<double> ReducePath(const PlanningView& view,
                               const std::vector<std::vector<double>>& path, SegmentMemo& memo) {
  const int n = view.free_vertices();
  const int m = view.space_dimension();
  const int count = static_cast<int>(path.size());
  if (count < 2) throw std::logic_error("ReducePath: a path has at least its start and goal");
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  const int max_segments = std::min(n + 1, count - 1);
  // best[k][j]: the least penalised cost from the start to vertex j in k segments; from[k][j]:
  // the vertex before j on it.
  std::vector<std::vector<double>> best(static_cast<std::size_t>(max_segments) + 1,
                                        std::vector<double>(static_cast<std::size_t>(count),
                                                            kInfinity));
  std::vector<std::vector<int>> from(best.size(),
                                     std::vector<int>(static_cast<std::size_t>(count), -1));
  best[0][0] = 0.0;
  for (int k = 1; k <= max_segments; ++k) {
    for (int j = 1; j < count; ++j) {
      for (int i = 0; i < j; ++i) {
        const double before = best[static_cast<std::size_t>(k - 1)][static_cast<std::size_t>(i)];
        if (before == kInfinity) continue;
        const double cost = view.SegmentCost(path[static_cast<std::size_t>(i)],
                                             path[static_cast<std::size_t>(j)]);
        double& here = best[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)];
        if (!(before + cost < here)) continue;  // the check could not help: spare it
        const std::optional<bool> valid =
            memo.Verdict(path[static_cast<std::size_t>(i)], path[static_cast<std::size_t>(j)]);
        const double total =
            before + cost +
            (valid.value_or(false)
                 ? 0.0
                 : view.SegmentPenalty(path[static_cast<std::size_t>(i)],
                                       path[static_cast<std::size_t>(j)]));
        if (total < here) {
          here = total;
          from[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)] = i;
        }
      }
    }
  }
  int segments = 1;
  for (int k = 1; k <= max_segments; ++k) {
    if (best[static_cast<std::size_t>(k)][static_cast<std::size_t>(count - 1)] <
        best[static_cast<std::size_t>(segments)][static_cast<std::size_t>(count - 1)])
      segments = k;
  }
  std::vector<std::vector<double>> chosen;
  for (int j = count - 1, k = segments; j >= 0; j = from[static_cast<std::size_t>(k)]
                                                       [static_cast<std::size_t>(j)],
           --k) {
    chosen.insert(chosen.begin(), path[static_cast<std::size_t>(j)]);
    if (j == 0) break;
  }
  // Padding to n free vertices: halve the costliest segment known to be valid whose halves are
  // valid too, else repeat a vertex (a zero-length segment at a valid vertex is valid).
  std::vector<bool> splittable(chosen.size() - 1, true);
  while (static_cast<int>(chosen.size()) < n + 2) {
    int pick = -1;
    double pick_cost = -1.0;
    for (std::size_t s = 0; s + 1 < chosen.size(); ++s) {
      if (!splittable[s]) continue;
      const double cost = view.SegmentCost(chosen[s], chosen[s + 1]);
      if (cost > pick_cost) pick = static_cast<int>(s), pick_cost = cost;
    }
    if (pick >= 0) {
      const auto s = static_cast<std::size_t>(pick);
      std::vector<double> middle(static_cast<std::size_t>(m));
      for (int axis = 0; axis < m; ++axis) {
        const auto a = static_cast<std::size_t>(axis);
        middle[a] = 0.5 * (chosen[s][a] + chosen[s + 1][a]);
      }
      const bool whole = memo.Verdict(chosen[s], chosen[s + 1]).value_or(false);
      if (whole && pick_cost > 0.0 && memo.Verdict(chosen[s], middle).value_or(false) &&
          memo.Verdict(middle, chosen[s + 1]).value_or(false)) {
        chosen.insert(chosen.begin() + pick + 1, std::move(middle));
        splittable.insert(splittable.begin() + pick + 1, true);
        continue;
      }
      splittable[s] = false;
      continue;
    }
    // Nothing to halve: repeat the vertex before the goal.
    chosen.insert(chosen.end() - 1, chosen[chosen.size() - 2]);
    splittable.insert(splittable.end() - 1, false);
  }
  std::vector<double> x;
  x.reserve(static_cast<std::size_t>(n * m));
  for (std::size_t v = 1; v + 1 < chosen.size(); ++v) x.insert(x.end(), chosen[v].begin(),
                                                              chosen[v].end());
  return x;
}

std::optional<PlannedPath> PlannedPathOf(const Algorithm& algorithm) {
  if (const auto* planner = dynamic_cast<const PathPlanner*>(&algorithm))
    return planner->planned_path();
  return std::nullopt;
}

}  // namespace trajbench
