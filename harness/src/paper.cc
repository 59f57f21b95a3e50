#include "trajbench/harness/paper.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "trajbench/results/success.h"

namespace trajbench {
namespace {

// The in-house algorithms' parameters in one experiment of section 4.
struct Scale {
  int population;     // H
  int iterations;     // W
  int ga_crossovers;  // S_GA
  int gwo_offspring;  // S_GWO
  double mutation;    // p_m
  int stages;
};

// Section 4.1 (2D), 4.2 (3D: H 250, W 200, S_GA 125, S_GWO 250) and 4.3 (maze: H 2000,
// W 1000, S_GA 1000, S_GWO 2000, p_m 0.9, two stages); the rest as in 4.1.
constexpr Scale kPaper2d{1000, 250, 500, 1000, 0.7, 4};
constexpr Scale kPaper3d{250, 200, 125, 250, 0.7, 4};
constexpr Scale kPaperMaze{2000, 1000, 1000, 2000, 0.9, 2};
// The quick scale keeps each experiment's proportions (S_GA = H / 2, S_GWO = H) at a few
// percent of the evaluations.
constexpr Scale kQuick2d{100, 40, 50, 100, 0.7, 4};
constexpr Scale kQuick3d{60, 30, 30, 60, 0.7, 4};
constexpr Scale kQuickMaze{150, 60, 75, 150, 0.9, 2};

const char* const kInHouse[] = {"GA", "GWO", "PSO"};

double Average(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v;
  return values.empty() ? 0 : sum / values.size();
}

// Values of one problem x algorithm by trial index.
std::map<int, const TrialRecord*> ByTrial(const ResultFolder& folder, const std::string& problem,
                                          const std::string& algorithm) {
  std::map<int, const TrialRecord*> trials;
  for (const auto* record : folder.TrialsOf(problem, algorithm)) trials[record->trial] = record;
  return trials;
}

std::string PaperLayout(const ResultFolder& folder, const PaperTable& paper, int number) {
  std::string out =
      fmt::format("Table {}: {} (final criterion F' per trial)\n\n", number, paper.problem);
  out += fmt::format("{:>6}  {:>10}  {:>10}  {:>10}\n", "trial", "GA", "GWO", "PSO");
  std::map<std::string, std::map<int, const TrialRecord*>> columns;
  int trials = 0;
  for (const char* algorithm : kInHouse) {
    columns[algorithm] = ByTrial(folder, paper.problem, algorithm);
    if (!columns[algorithm].empty())
      trials = std::max(trials, columns[algorithm].rbegin()->first + 1);
  }
  if (trials == 0) return out + "  (no trials of this experiment in the folder)\n";
  std::map<std::string, std::vector<double>> values;
  for (int t = 0; t < trials; ++t) {
    out += fmt::format("{:>6}", t + 1);
    for (const char* algorithm : kInHouse) {
      const auto it = columns[algorithm].find(t);
      if (it == columns[algorithm].end()) {
        out += fmt::format("  {:>10}", "-");
      } else {
        values[algorithm].push_back(it->second->result.best_value);
        out += fmt::format("  {:>10.3f}", it->second->result.best_value);
      }
    }
    out += "\n";
  }
  out += fmt::format("{:>6}  {:>10.3f}  {:>10.3f}  {:>10.3f}\n", "avg", Average(values["GA"]),
                     Average(values["GWO"]), Average(values["PSO"]));
  out += fmt::format("{:>6}  {:>10.3f}  {:>10.3f}  {:>10.3f}\n", "paper", paper.ga, paper.gwo,
                     paper.pso);
  // Beside the averages, their gap to the certified reference (success.h), where there is one.
  const ProblemReference reference = ReferenceOf(folder, paper.problem);
  if (reference.bracket) {
    out += fmt::format("{:>6}", "gap");
    for (const char* algorithm : kInHouse) {
      const auto& v = values[algorithm];
      out += fmt::format("  {:>10}",
                         v.empty() ? "-" : fmt::format("{:.2e}", reference.GapOf(Average(v))));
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

// The in-house algorithm with the lowest average on `problem`, or "" when none ran.
std::string BestAverage(const ResultFolder& folder, const std::string& problem) {
  std::string best;
  double best_average = INFINITY;
  for (const char* algorithm : kInHouse) {
    std::vector<double> values;
    for (const auto& [trial, record] : ByTrial(folder, problem, algorithm))
      values.push_back(record->result.best_value);
    if (!values.empty() && Average(values) < best_average) {
      best_average = Average(values);
      best = algorithm;
    }
  }
  return best;
}

}  // namespace

ExperimentSpec PaperSpec(bool quick, bool peers) {
  ExperimentSpec spec;
  spec.name = std::string(quick ? "paper-quick" : "paper") + (peers ? "+peers" : "");
  spec.seed = 2022;
  spec.trials = 10;
  spec.threads = 2;
  spec.problems = {{"delta2d"}, {"delta3d"}, {"maze2d"}};
  AlgorithmSpec ga{"ga", "GA"}, gwo{"gwo", "GWO"}, pso{"pso", "PSO"};
  const std::pair<const char*, Scale> scales[] = {
      {"delta2d", quick ? kQuick2d : kPaper2d},
      {"delta3d", quick ? kQuick3d : kPaper3d},
      {"maze2d", quick ? kQuickMaze : kPaperMaze},
  };
  for (const auto& [problem, s] : scales) {
    const StagedOptions staged{.stages = s.stages, .shrink = 100.0};
    ga.per_problem[problem] = {{{"population", s.population},
                                {"generations", s.iterations},
                                {"crossovers", s.ga_crossovers},
                                {"mutation", s.mutation}},
                               staged};
    gwo.per_problem[problem] = {{{"population", s.population},
                                 {"iterations", s.iterations},
                                 {"offspring", s.gwo_offspring}},
                                staged};
    pso.per_problem[problem] = {{{"population", s.population}, {"iterations", s.iterations}},
                                staged};
  }
  spec.algorithms = {ga, gwo, pso, {"crs2", "CRS2"}, {"isres", "ISRES"}, {"esch", "ESCH"}};
  if (peers) {
    // The standard black-box baselines, with pagmo's defaults (population 20), run until the
    // same budget is spent.
    spec.algorithms.push_back({"pagmo-cmaes", "CMA-ES"});
    spec.algorithms.push_back({"pagmo-de", "DE"});
    spec.algorithms.push_back({"pagmo-sade", "SaDE"});
  }
  // Every algorithm of an experiment gets the evaluations of one staged GA run there (the
  // paper's GA, GWO and PSO all use H + W H per stage with these parameters).
  spec.budget_from = "GA";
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
    const std::string best = BestAverage(folder, paper->problem);
    out += fmt::format("{:<8}  {:<30}  {}\n", paper->problem, paper->finding,
                       best.empty() ? "not run" : best + " gives the best average");
  }
  // Section 4.3: GA cleared every obstacle in all trials, GWO in 4, PSO in 1 (of 10).
  std::vector<std::string> cleared;
  for (const char* algorithm : kInHouse) {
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
