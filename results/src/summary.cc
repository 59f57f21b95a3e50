#include "trajbench/results/summary.h"

#include <fmt/format.h>

#include <algorithm>

#include "trajbench/results/statistics.h"

namespace trajbench {

CellSummary Summarize(std::string problem, std::string algorithm, std::vector<double> values,
                      double mean_evaluations, double mean_seconds) {
  CellSummary cell{std::move(problem), std::move(algorithm)};
  cell.n = static_cast<int>(values.size());
  cell.mean_evaluations = mean_evaluations;
  cell.mean_seconds = mean_seconds;
  if (values.empty()) return cell;
  const Descriptive d = Describe(values);
  cell.mean = d.mean;
  cell.stddev = d.stddev;
  cell.median = d.median;
  cell.best = d.min;
  cell.worst = d.max;
  return cell;
}

std::vector<CellSummary> SummarizeTrials(const std::vector<TrialRecord>& trials,
                                         const std::vector<std::string>& problems,
                                         const std::vector<std::string>& algorithms) {
  std::vector<CellSummary> cells;
  for (const auto& problem : problems) {
    for (const auto& algorithm : algorithms) {
      std::vector<double> values;
      double evaluations = 0, seconds = 0;
      for (const auto& record : trials) {
        if (record.problem != problem || record.algorithm != algorithm) continue;
        values.push_back(record.result.best_value);
        evaluations += static_cast<double>(record.result.evaluations);
        seconds += record.result.wall_seconds;
      }
      if (values.empty()) continue;
      const double n = static_cast<double>(values.size());
      cells.push_back(Summarize(problem, algorithm, values, evaluations / n, seconds / n));
    }
  }
  return cells;
}

std::string FormatSummaryTable(const std::vector<CellSummary>& cells) {
  std::size_t problem_width = 7, algorithm_width = 9;
  for (const auto& cell : cells) {
    problem_width = std::max(problem_width, cell.problem.size());
    algorithm_width = std::max(algorithm_width, cell.algorithm.size());
  }
  std::string out = fmt::format("{:<{}}  {:<{}}  {:>3}  {:>12}  {:>10}  {:>12}  {:>12}  {:>10}  {:>8}\n",
                                "problem", problem_width, "algorithm", algorithm_width, "n",
                                "mean", "std", "median", "best", "evals", "seconds");
  for (const auto& c : cells) {
    out += fmt::format(
        "{:<{}}  {:<{}}  {:>3}  {:>12.6g}  {:>10.3g}  {:>12.6g}  {:>12.6g}  {:>10.0f}  {:>8.3f}\n",
        c.problem, problem_width, c.algorithm, algorithm_width, c.n, c.mean, c.stddev, c.median,
        c.best, c.mean_evaluations, c.mean_seconds);
  }
  return out;
}

}  // namespace trajbench
