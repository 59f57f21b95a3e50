#include "reference_gap.h"

#include <fmt/format.h>

#include <algorithm>

namespace trajbench {

nlohmann::json ToJson(const ReferenceInfo& r) {
  return {{"lb", r.lb},
          {"ub", r.ub},
          {"gap", r.gap},
          {"certified", r.certified},
          {"upper_method", r.upper_method},
          {"lower_method", r.lower_method},
          {"source", r.source}};
}

namespace detail {

std::string DescribeBracket(const ReferenceInfo& r) {
  return fmt::format("LB = {:.9g}, UB = {:.9g}, gap (UB - LB) / UB = {:.2g}, {} (`{}`)", r.lb, r.ub,
                     r.gap, r.certified ? "certified" : "not certified", r.source);
}

std::string FormatReferenceGapsMarkdown(const Report& report) {
  std::string out = "\n## Gap to the certified optimum\n\n";
  for (const auto& problem : report.problems) {
    if (!problem.reference_refused.empty()) {
      out += fmt::format("**{}: the reference is refused**: {}.\n\n", problem.label,
                         problem.reference_refused);
    }
  }
  const bool any = std::any_of(report.problems.begin(), report.problems.end(),
                               [](const ProblemReport& p) { return p.reference.has_value(); });
  if (!any) {
    return out +
           "No problem of this folder has a certified reference (`trajbench reference`): "
           "success rates above are against the best value found in these trials.\n";
  }
  out +=
      "The relative gap (f - UB) / UB of the median and the best final value, UB the "
      "reference trajectory's value (LB <= F'* <= UB, problems/references/); where a trial "
      "is below the UB, it is the new best-known value and the gaps are to it.\n\n";
  for (const auto& problem : report.problems) {
    if (!problem.reference) continue;
    out += fmt::format("\n### {}\n\n{}.\n\n", problem.label, DescribeBracket(*problem.reference));
    if (const auto& best = problem.below_ub) {
      out += fmt::format(
          "**New best-known point**: trial {} of {} in `{}`, {:.12g}, below the UB by {:.3g} "
          "(relative). `trajbench reference NAME --improve-from {}` takes it into the "
          "reference.\n\n",
          best->trial, best->algorithm, best->folder, best->value,
          (problem.reference->ub - best->value) / std::fabs(problem.reference->ub), best->folder);
    }
    out += "| algorithm | median gap | best gap |\n|---|---:|---:|\n";
    for (const auto& cell : problem.cells) {
      out +=
          fmt::format("| {} | {:.3e} | {:.3e} |\n", cell.algorithm, cell.gap_median, cell.gap_best);
    }
  }
  for (const auto& problem : report.problems) {
    if (!problem.reference) {
      out += fmt::format("\n{}: no certified reference; its success rate is against {}.\n",
                         problem.label,
                         problem.reference_source == ReferenceSource::kBestKnown
                             ? "the problem's best-known value"
                             : "the best value found in these trials");
    }
  }
  return out;
}

}  // namespace detail
}  // namespace trajbench
