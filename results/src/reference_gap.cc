#include "trajbench/results/reference_gap.h"

#include <fmt/format.h>

#include <cmath>

namespace trajbench {
namespace {

const nlohmann::json* ReferenceOf(const ResultFolder& folder, const std::string& label) {
  if (!folder.manifest.contains("problem_info")) return nullptr;
  const auto& info = folder.manifest["problem_info"];
  if (!info.contains(label) || !info[label].contains("reference")) return nullptr;
  const auto& reference = info[label]["reference"];
  if (!reference.contains("ub") || !reference["ub"].is_number()) return nullptr;
  return &reference;
}

}  // namespace

std::vector<ReferenceGapRow> ReferenceGaps(const Report& report, const ResultFolder& folder) {
  std::vector<ReferenceGapRow> rows;
  for (const auto& problem : report.problems) {
    const nlohmann::json* reference = ReferenceOf(folder, problem.label);
    if (!reference) continue;
    const double ub = (*reference)["ub"].get<double>();
    const double lb = reference->value("lb", 0.0);
    for (const auto& cell : problem.cells) {
      rows.push_back({problem.label, cell.algorithm, lb, ub,
                      (cell.values.median - ub) / std::fabs(ub),
                      (cell.values.min - ub) / std::fabs(ub)});
    }
  }
  return rows;
}

std::string FormatReferenceGapsMarkdown(const Report& report, const ResultFolder& folder) {
  std::string out = "\n## Gap to the certified optimum\n\n";
  const auto rows = ReferenceGaps(report, folder);
  if (rows.empty()) {
    return out +
           "No problem of this folder has a certified reference (`trajbench reference`): "
           "success rates above are against the best value found in these trials.\n";
  }
  out +=
      "The relative gap (f - UB) / UB of the median and the best final value, UB the "
      "reference trajectory's value (LB <= F'* <= UB, problems/references/).\n\n";
  std::string current;
  for (const auto& row : rows) {
    if (row.problem != current) {
      current = row.problem;
      const nlohmann::json& reference = *ReferenceOf(folder, row.problem);
      out += fmt::format(
          "\n### {}\n\nLB = {:.9g}, UB = {:.9g}, gap (UB - LB) / UB = {:.2g}, {} "
          "(`{}`).\n\n| algorithm | median gap | best gap |\n|---|---:|---:|\n",
          row.problem, row.lb, row.ub, reference.value("gap", 0.0),
          reference.value("certified", false) ? "certified" : "not certified",
          reference.value("source", std::string()));
    }
    out += fmt::format("| {} | {:.3e} | {:.3e} |\n", row.algorithm, row.median_gap, row.best_gap);
  }
  for (const auto& problem : report.problems) {
    if (!ReferenceOf(folder, problem.label)) {
      out += fmt::format(
          "\n{}: no certified reference; its success rate is against the best "
          "value found in these trials.\n",
          problem.label);
    }
  }
  return out;
}

}  // namespace trajbench
