#include "trajbench/results/suite_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "text_files.h"
#include "trajbench/core/error.h"

namespace trajbench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const CellReport* FindCell(const ProblemReport& problem, const std::string& algorithm) {
  for (const auto& cell : problem.cells) {
    if (cell.algorithm == algorithm) return &cell;
  }
  return nullptr;
}

const AnytimeCell* FindAnytimeCell(const Report& report, const std::string& problem,
                                   const std::string& algorithm) {
  if (!report.anytime) return nullptr;
  for (const auto& p : report.anytime->problems) {
    if (p.label != problem) continue;
    for (const auto& cell : p.cells) {
      if (cell.algorithm == algorithm) return &cell;
    }
  }
  return nullptr;
}

double Median(std::vector<double> values) {
  if (values.empty()) return kNaN;
  return Quantile(values, 0.5);
}

// The instances `members` (indices into report.problems) as blocks.
SuiteGroup BuildGroup(const Report& report, const std::vector<std::string>& algorithms,
                      const std::vector<std::size_t>& members, const std::string& family) {
  SuiteGroup group;
  group.family = family;
  Eigen::MatrixXd medians(static_cast<Eigen::Index>(members.size()),
                          static_cast<Eigen::Index>(algorithms.size()));
  for (std::size_t i = 0; i < members.size(); ++i) {
    const ProblemReport& problem = report.problems[members[i]];
    group.instances.push_back(problem.label);
    if (problem.reference) ++group.referenced;
    for (std::size_t a = 0; a < algorithms.size(); ++a)
      medians(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(a)) =
          FindCell(problem, algorithms[a])->values.median;
  }
  if (members.size() >= 2) {
    group.friedman = FriedmanTest(medians);
    group.tested = true;
    group.critical_difference =
        algorithms.size() <= 20
            ? NemenyiCriticalDifference(static_cast<int>(algorithms.size()),
                                        static_cast<int>(members.size()), report.options.alpha)
            : kNaN;
  } else {
    const std::vector<double> row(medians.data(), medians.data() + medians.size());
    group.friedman.blocks = 1;
    group.friedman.treatments = static_cast<int>(algorithms.size());
    group.friedman.mean_ranks = AverageRanks(row);
    group.friedman.p_value = kNaN;
    group.friedman.chi_square = kNaN;
    group.critical_difference = kNaN;
  }
  for (const auto& algorithm : algorithms) {
    double auc_sum = 0;
    int auc_count = 0;
    std::vector<double> gaps;
    int solved = 0;
    double success_sum = 0;
    for (std::size_t index : members) {
      const ProblemReport& problem = report.problems[index];
      const CellReport* cell = FindCell(problem, algorithm);
      if (const AnytimeCell* any = FindAnytimeCell(report, problem.label, algorithm)) {
        auc_sum += any->auc;
        ++auc_count;
      }
      if (problem.reference) {
        gaps.push_back(cell->gap_median);
        if (cell->gap_best <= report.options.success.relative) ++solved;
        success_sum += cell->success_rate;
      }
    }
    group.mean_auc.push_back(auc_count > 0 ? auc_sum / auc_count : kNaN);
    group.median_gap.push_back(Median(gaps));
    group.solved.push_back(solved);
    group.success_rate.push_back(group.referenced > 0 ? success_sum / group.referenced : kNaN);
  }
  return group;
}

// An algorithm's label as the tables show it: the user's marked.
std::string Shown(const SuiteReport& suite, const std::string& algorithm) {
  return std::find(suite.marked.begin(), suite.marked.end(), algorithm) != suite.marked.end()
             ? algorithm + " (yours)"
             : algorithm;
}

std::string Number(double value, const char* format = "{:.3g}") {
  if (std::isnan(value)) return "-";
  return fmt::format(fmt::runtime(format), value);
}

// What each column of the ranking tables is, one line each.
std::string GroupLegend(const SuiteReport& suite) {
  return fmt::format(
      "- mean rank: the algorithm's rank (1 = best) by median final value on each instance, "
      "averaged over the instances (Friedman).\n"
      "- mean trial AUC: per instance, the mean over its trials of each trial's area under its "
      "ECDF of targets reached against log evaluations (0 to 1, larger is better), averaged "
      "over the instances.\n"
      "- median gap: over the instances with a reference, the median of the cell's median "
      "(f - UB) / UB.\n"
      "- success rate: over those instances, the mean share of trials whose final value is "
      "within {:g} (relative) of the UB.\n"
      "- solved: on how many of those instances the best of the trials is within {:g} of the "
      "UB (one lucky trial is enough; the success rate counts them all).\n",
      suite.tolerance, suite.tolerance);
}

void FormatGroupTable(std::string& out, const SuiteReport& suite, const SuiteGroup& group) {
  out += "| algorithm | mean rank | mean trial AUC | median gap | success rate | solved |\n";
  out += "| --- | --- | --- | --- | --- | --- |\n";
  for (std::size_t a = 0; a < suite.algorithms.size(); ++a) {
    out += fmt::format("| {} | {:.2f} | {} | {} | {} | {} |\n", Shown(suite, suite.algorithms[a]),
                       group.friedman.mean_ranks[a], Number(group.mean_auc[a], "{:.3f}"),
                       Number(group.median_gap[a], "{:.2e}"),
                       group.referenced > 0 ? fmt::format("{:.0f} %", 100 * group.success_rate[a])
                                            : std::string("-"),
                       group.referenced > 0
                           ? fmt::format("{} of {}", group.solved[a], group.referenced)
                           : std::string("-"));
  }
  if (group.tested) {
    out += fmt::format(
        "\nFriedman over {} instances: chi2 = {:.3f}, p = {:.3g}; Iman-Davenport F = {}, p = "
        "{}; Nemenyi critical difference {} (alpha {}).\n",
        group.instances.size(), group.friedman.chi_square, group.friedman.p_value,
        Number(group.friedman.iman_davenport_f), Number(group.friedman.iman_davenport_p_value),
        Number(group.critical_difference, "{:.2f}"), suite.alpha);
  } else {
    out += "\nOne instance: its ranks, no test.\n";
  }
}

nlohmann::json GroupJson(const SuiteReport& suite, const SuiteGroup& group) {
  nlohmann::json json = {{"family", group.family},
                         {"instances", group.instances},
                         {"referenced", group.referenced},
                         {"tested", group.tested}};
  const auto finite = [](double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
  };
  if (group.tested) {
    json["friedman"] = {{"chi_square", group.friedman.chi_square},
                        {"p_value", group.friedman.p_value},
                        {"iman_davenport_f", finite(group.friedman.iman_davenport_f)},
                        {"iman_davenport_p_value", finite(group.friedman.iman_davenport_p_value)},
                        {"critical_difference", finite(group.critical_difference)}};
  }
  json["algorithms"] = nlohmann::json::array();
  for (std::size_t a = 0; a < suite.algorithms.size(); ++a) {
    json["algorithms"].push_back({{"algorithm", suite.algorithms[a]},
                                  {"mean_rank", group.friedman.mean_ranks[a]},
                                  {"mean_auc", finite(group.mean_auc[a])},
                                  {"median_gap", finite(group.median_gap[a])},
                                  {"success_rate", finite(group.success_rate[a])},
                                  {"solved", group.solved[a]}});
  }
  return json;
}

}  // namespace

SuiteReport BuildSuiteReport(const Report& report, const ResultFolder& folder) {
  SuiteReport suite;
  suite.spec_name = folder.info.spec_name;
  suite.alpha = report.options.alpha;
  if (report.problems.empty())
    throw InputError(fmt::format("{}: no instances", folder.path.string()));
  for (const auto& cell : report.problems.front().cells) {
    const bool everywhere =
        std::all_of(report.problems.begin(), report.problems.end(),
                    [&](const ProblemReport& p) { return FindCell(p, cell.algorithm) != nullptr; });
    if (everywhere) suite.algorithms.push_back(cell.algorithm);
  }
  if (suite.algorithms.size() < 2) {
    throw InputError(
        fmt::format("{}: a suite report needs two algorithms that ran on every instance",
                    folder.path.string()));
  }
  std::vector<std::size_t> all;
  std::vector<std::string> family_order;
  std::map<std::string, std::vector<std::size_t>> by_family;
  for (std::size_t i = 0; i < report.problems.size(); ++i) {
    const ProblemReport& problem = report.problems[i];
    SuiteInstanceRow row;
    row.label = problem.label;
    const auto info = folder.info.problem_info.find(problem.label);
    if (info != folder.info.problem_info.end()) {
      row.family = info->second.name;
      row.dimension = info->second.dimension;
    }
    row.reference = problem.reference;
    row.best_algorithm = problem.best_algorithm;
    const CellReport* best = FindCell(problem, problem.best_algorithm);
    row.best_gap_median = best && problem.reference ? best->gap_median : kNaN;
    suite.instances.push_back(row);
    all.push_back(i);
    if (!by_family.contains(row.family)) family_order.push_back(row.family);
    by_family[row.family].push_back(i);
  }
  suite.tolerance = report.options.success.relative;
  for (const ProblemReport& problem : report.problems) {
    for (const auto& algorithm : suite.algorithms) {
      const CellReport* cell = FindCell(problem, algorithm);
      SuiteCellRow row{problem.label,
                       algorithm,
                       problem.reference ? cell->gap_median : kNaN,
                       cell->success_rate,
                       {}};
      const AnytimeCell* any = FindAnytimeCell(report, problem.label, algorithm);
      for (const double delta : kNamedDeltas) {
        double ert = kNaN;
        if (any) {
          for (const auto& target : any->ert) {
            if (std::isfinite(target.delta) &&
                std::abs(std::log10(target.delta) - std::log10(delta)) < 1e-9)
              ert = target.ert;
          }
        }
        row.ert.push_back(ert);
      }
      suite.cells.push_back(std::move(row));
    }
  }
  suite.overall = BuildGroup(report, suite.algorithms, all, "all");
  for (const auto& family : family_order)
    suite.families.push_back(BuildGroup(report, suite.algorithms, by_family[family], family));
  if (report.anytime) {
    suite.aggregated = report.anytime->aggregated;
  } else {
    suite.note = "no anytime analysis (--no-anytime): no AUC, no aggregated ECDF";
  }
  return suite;
}

std::string FormatSuiteMarkdown(const SuiteReport& suite) {
  std::string out = fmt::format("# Suite {}\n\n", suite.spec_name);
  out += fmt::format(
      "{} instances ({} with a certified reference), {} algorithms that ran on every one. Gaps "
      "are (f - UB) / UB to each instance's reference; \"solved\": the best trial within the "
      "report's tolerance of the UB, over the instances with a reference.\n\n",
      suite.instances.size(), suite.overall.referenced, suite.algorithms.size());
  out += "## Instances\n\n";
  out += "| instance | family | dimension | reference UB | bracket gap | best median | its gap |\n";
  out += "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& row : suite.instances) {
    out +=
        fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", row.label, row.family, row.dimension,
                    row.reference ? fmt::format("{:.6f}", row.reference->ub) : "none yet",
                    row.reference ? fmt::format("{:.1e}", row.reference->gap) : "-",
                    Shown(suite, row.best_algorithm), Number(row.best_gap_median, "{:.2e}"));
  }
  out += "\n## Over all instances\n\n";
  FormatGroupTable(out, suite, suite.overall);
  out += "\n" + GroupLegend(suite);
  if (!suite.aggregated.empty()) {
    out +=
        "\nAggregated ECDF (targets relative to each instance's reference UB, or its "
        "folder best where it has none; each instance weighted equally). Its AUC is the area "
        "under that one curve against log(evaluations / dimension), normalised to 0 to 1: not "
        "the mean trial AUC above, which is per instance at its own budget scale.\n\n";
    out += "| rank | algorithm | instances | aggregated ECDF AUC |\n| --- | --- | --- | --- |\n";
    for (const auto& ecdf : suite.aggregated)
      out += fmt::format("| {} | {} | {} | {:.3f} |\n", ecdf.rank, Shown(suite, ecdf.algorithm),
                         ecdf.problems, ecdf.auc);
  }
  out += "\n## By family\n";
  for (const auto& group : suite.families) {
    out += fmt::format("\n### {} ({} instances: {})\n\n", group.family, group.instances.size(),
                       fmt::join(group.instances, ", "));
    FormatGroupTable(out, suite, group);
  }
  out += fmt::format(
      "\n## Per instance\n\nmedian gap: (median f - UB) / UB; success: the share of trials "
      "within {:g} of the UB; ERT at UB (1 + delta): the evaluations all trials spent until "
      "they reached that target (or in all, when they did not), divided by the trials that "
      "reached it (inf: none did).\n\n",
      suite.tolerance);
  out += "| instance | algorithm | median gap | success | ERT 1e-1 | ERT 1e-2 | ERT 1e-3 |\n";
  out += "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& row : suite.cells) {
    std::string erts;
    for (const double ert : row.ert)
      erts += " " + (std::isinf(ert) ? std::string("inf") : Number(ert, "{:.3g}")) + " |";
    out += fmt::format("| {} | {} | {} | {:.0f} % |{}\n", row.instance, Shown(suite, row.algorithm),
                       Number(row.gap_median, "{:.2e}"), 100 * row.success_rate, erts);
  }
  if (!suite.note.empty()) out += fmt::format("\nNote: {}\n", suite.note);
  return out;
}

nlohmann::json ToJson(const SuiteReport& suite) {
  nlohmann::json json = {
      {"spec_name", suite.spec_name}, {"alpha", suite.alpha}, {"algorithms", suite.algorithms}};
  json["instances"] = nlohmann::json::array();
  for (const auto& row : suite.instances) {
    nlohmann::json item = {{"label", row.label},
                           {"family", row.family},
                           {"dimension", row.dimension},
                           {"best_algorithm", row.best_algorithm}};
    if (row.reference) {
      item["reference"] = {{"lb", row.reference->lb},
                           {"ub", row.reference->ub},
                           {"gap", row.reference->gap},
                           {"certified", row.reference->certified}};
      item["best_gap_median"] = row.best_gap_median;
    }
    json["instances"].push_back(item);
  }
  json["overall"] = GroupJson(suite, suite.overall);
  json["families"] = nlohmann::json::array();
  for (const auto& group : suite.families) json["families"].push_back(GroupJson(suite, group));
  json["aggregated_ecdf"] = nlohmann::json::array();
  for (const auto& ecdf : suite.aggregated)
    json["aggregated_ecdf"].push_back({{"algorithm", ecdf.algorithm},
                                       {"rank", ecdf.rank},
                                       {"problems", ecdf.problems},
                                       {"auc", ecdf.auc}});
  if (!suite.note.empty()) json["note"] = suite.note;
  if (!suite.marked.empty()) json["yours"] = suite.marked;
  json["tolerance"] = suite.tolerance;
  json["cells"] = nlohmann::json::array();
  for (const auto& row : suite.cells) {
    nlohmann::json ert = nlohmann::json::object();
    for (std::size_t k = 0; k < row.ert.size(); ++k) {
      const double value = row.ert[k];
      ert[fmt::format("{:g}", kNamedDeltas[k])] = std::isnan(value)   ? nlohmann::json()
                                                  : std::isinf(value) ? nlohmann::json("inf")
                                                                      : nlohmann::json(value);
    }
    json["cells"].push_back(
        {{"instance", row.instance},
         {"algorithm", row.algorithm},
         {"gap_median",
          std::isfinite(row.gap_median) ? nlohmann::json(row.gap_median) : nlohmann::json()},
         {"success_rate", row.success_rate},
         {"ert", ert}});
  }
  return json;
}

std::vector<std::filesystem::path> WriteSuiteReportFiles(const SuiteReport& suite,
                                                         const std::filesystem::path& dir) {
  return detail::WriteTextFiles(dir, {{"suite.md", FormatSuiteMarkdown(suite)},
                                      {"suite.json", ToJson(suite).dump(2) + "\n"}});
}

}  // namespace trajbench
