#include "trajbench/harness/paper.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "trajbench/core/json.h"
#include "trajbench/results/statistics.h"
#include "trajbench/results/success.h"

namespace trajbench {
namespace detail {
// Generated from experiments/*.json by harness/CMakeLists.txt.
extern const char kPaperSpecJson[];
extern const char kPaperQuickSpecJson[];
extern const char kPagmoPeersSpecJson[];
}  // namespace detail
namespace {

// The labels of the paper's tables' columns (the same three in both tables).
constexpr const auto& kColumns = kPaperTable1.columns;

// Values of one problem x algorithm by trial index.
std::map<int, const TrialRecord*> ByTrial(const ResultFolder& folder, const std::string& problem,
                                          const std::string& algorithm) {
  std::map<int, const TrialRecord*> trials;
  for (const auto* record : folder.TrialsOf(problem, algorithm)) trials[record->trial] = record;
  return trials;
}

// The mean final value of each column of `paper` that ran, by label.
std::map<std::string, double> Averages(const ResultFolder& folder, const PaperTable& paper) {
  std::map<std::string, double> averages;
  for (const auto& [algorithm, paper_average] : paper.columns) {
    std::vector<double> values;
    for (const auto& [trial, record] : ByTrial(folder, paper.problem, algorithm))
      values.push_back(record->result.best_value);
    if (!values.empty()) averages[algorithm] = Describe(values).mean;
  }
  return averages;
}

std::string PaperLayout(const ResultFolder& folder, const PaperTable& paper, int number) {
  std::string out =
      fmt::format("Table {}: {} (final criterion F' per trial)\n\n", number, paper.problem);
  out += fmt::format("{:>6}", "trial");
  for (const auto& column : paper.columns) out += fmt::format("  {:>10}", column.label);
  out += "\n";
  std::map<std::string, std::map<int, const TrialRecord*>> columns;
  int trials = 0;
  for (const auto& [algorithm, paper_average] : paper.columns) {
    columns[algorithm] = ByTrial(folder, paper.problem, algorithm);
    if (!columns[algorithm].empty())
      trials = std::max(trials, columns[algorithm].rbegin()->first + 1);
  }
  if (trials == 0) return out + "  (no trials of this experiment in the folder)\n";
  for (int t = 0; t < trials; ++t) {
    out += fmt::format("{:>6}", t + 1);
    for (const auto& [algorithm, paper_average] : paper.columns) {
      const auto it = columns[algorithm].find(t);
      if (it == columns[algorithm].end()) {
        out += fmt::format("  {:>10}", "-");
      } else {
        out += fmt::format("  {:>10.3f}", it->second->result.best_value);
      }
    }
    out += "\n";
  }
  const std::map<std::string, double> averages = Averages(folder, paper);
  out += fmt::format("{:>6}", "avg");
  for (const auto& column : paper.columns) {
    const auto it = averages.find(column.label);
    out += fmt::format("  {:>10.3f}", it == averages.end() ? 0.0 : it->second);
  }
  out += fmt::format("\n{:>6}", "paper");
  for (const auto& column : paper.columns) out += fmt::format("  {:>10.3f}", column.average);
  out += "\n";
  // Beside the averages, their gap to the certified reference (success.h), where there is one.
  const ProblemReference reference = ReferenceOf(folder, paper.problem);
  if (reference.bracket) {
    out += fmt::format("{:>6}", "gap");
    for (const auto& column : paper.columns) {
      const auto it = averages.find(column.label);
      out += fmt::format("  {:>10}", it == averages.end()
                                         ? "-"
                                         : fmt::format("{:.2e}", reference.GapOf(it->second)));
    }
    out += fmt::format(
        "\n  (gap: (avg - UB) / UB, UB = {:.7g} of the certified reference, LB = {:.7g})\n",
        reference.bracket->ub, reference.bracket->lb);
  } else {
    out +=
        "  (no certified reference for this task, so no gap: `trajbench reference` computes one)\n";
  }
  return out + "\n";
}

// The paper's algorithm (a column of `paper`) with the lowest average, or "" when none ran.
std::string BestAverage(const ResultFolder& folder, const PaperTable& paper) {
  std::string best;
  double best_average = INFINITY;
  const std::map<std::string, double> averages = Averages(folder, paper);
  for (const auto& [algorithm, paper_average] : paper.columns) {
    const auto it = averages.find(algorithm);
    if (it != averages.end() && it->second < best_average) {
      best_average = it->second;
      best = algorithm;
    }
  }
  return best;
}

}  // namespace

std::string_view PaperSpecText(bool quick) {
  return quick ? detail::kPaperQuickSpecJson : detail::kPaperSpecJson;
}

std::string_view PagmoPeersSpecText() { return detail::kPagmoPeersSpecJson; }

ExperimentSpec PaperSpec(bool quick, bool peers) {
  const std::string source = quick ? "experiments/paper-quick.json" : "experiments/paper.json";
  ExperimentSpec spec = SpecFromJson(ParseJson(PaperSpecText(quick), source), source);
  if (peers) {
    const std::string peers_source = "experiments/pagmo-peers.json";
    const ExperimentSpec peer_spec =
        SpecFromJson(ParseJson(PagmoPeersSpecText(), peers_source), peers_source);
    spec.algorithms.insert(spec.algorithms.end(), peer_spec.algorithms.begin(),
                           peer_spec.algorithms.end());
    spec.name += "+peers";
  }
  return spec;
}

std::string FormatPaperComparison(const ResultFolder& folder) {
  std::string out =
      "Comparison with the paper (Rybak, Malyshev et al., OPTIMA 2022). Our robot dimensions, "
      "workspace and obstacles are our own (the paper gives none), so the values differ from "
      "the paper's; compare the findings.\n\n";
  out += PaperLayout(folder, kPaperTable1, 1);
  out += PaperLayout(folder, kPaperTable2, 2);
  out += fmt::format("{:<8}  {:<30}  {}\n", "task", "paper", "trajbench");
  for (const PaperTable* paper : {&kPaperTable1, &kPaperTable2}) {
    const std::string best = BestAverage(folder, *paper);
    out += fmt::format("{:<8}  {:<30}  {}\n", paper->problem, paper->finding,
                       best.empty() ? "not run" : best + " gives the best average");
  }
  // Section 4.3: GA cleared every obstacle in all trials, GWO in 4, PSO in 1 (of 10).
  std::vector<std::string> cleared;
  for (const auto& [algorithm, paper_average] : kColumns) {
    int feasible = 0, total = 0;
    for (const auto& [trial, record] : ByTrial(folder, "maze2d", algorithm)) {
      ++total;
      feasible += record->feasible ? 1 : 0;
    }
    if (total > 0) cleared.push_back(fmt::format("{} {}/{}", algorithm, feasible, total));
  }
  out += fmt::format(
      "{:<8}  {:<30}  {}\n", "maze2d", "clear paths: GA 10, GWO 4, PSO 1",
      cleared.empty() ? "not run" : "clear paths: " + fmt::format("{}", fmt::join(cleared, ", ")));
  return out;
}

}  // namespace trajbench
