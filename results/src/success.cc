#include "trajbench/results/success.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "trajbench/core/detail/enum_names.h"
#include "trajbench/core/error.h"

namespace trajbench {

void SuccessOptions::Validate() const {
  if (!(relative >= 0)) {
    throw InputError(fmt::format("success.relative = {}: must be >= 0", relative));
  }
  if (!(absolute >= 0)) {
    throw InputError(fmt::format("success.absolute = {}: must be >= 0", absolute));
  }
}

std::string_view ToString(ReferenceSource source) {
  constexpr auto kNames =
      detail::EnumNames<ReferenceSource>("reference", "best_known", "best_found");
  return kNames.NameOf(source);
}

double ProblemReference::GapOf(double f) const {
  if (!bracket || value == 0) return std::numeric_limits<double>::quiet_NaN();
  return (f - value) / std::fabs(value);
}

namespace {

// The trial of `problem` with the lowest finite best value over `folders` (the first of
// equals), or nothing.
std::optional<TrialPoint> BestTrial(std::span<const ResultFolder* const> folders,
                                    const std::string& problem) {
  std::optional<TrialPoint> best;
  for (const ResultFolder* folder : folders) {
    for (const auto& record : folder->trials) {
      const double value = record.result.best_value;
      if (record.problem != problem || !std::isfinite(value)) continue;
      if (!best || value < best->value)
        best = TrialPoint{value, folder->path.string(), record.algorithm, record.trial};
    }
  }
  return best;
}

}  // namespace

ProblemReference ReferenceOf(std::span<const ResultFolder* const> folders,
                             const std::string& problem) {
  ProblemReference reference;
  for (const ResultFolder* folder : folders) {
    const auto it = folder->info.problem_info.find(problem);
    if (it == folder->info.problem_info.end() || !it->second.reference) continue;
    const ReferenceInfo& bracket = *it->second.reference;
    const std::optional<TrialPoint> best = BestTrial(folders, problem);
    if (best && best->value < bracket.lb) {
      reference.refused = fmt::format(
          "trial {} of {} in {} has {:.12g}, below the reference's LB {:.12g} by {:.3g} "
          "(relative): the task or the bound is wrong (`{}`)",
          best->trial, best->algorithm, best->folder, best->value, bracket.lb,
          (bracket.lb - best->value) / std::max(std::fabs(bracket.lb), 1e-300), bracket.source);
      break;
    }
    reference.value = bracket.ub;
    reference.source = ReferenceSource::kReference;
    reference.bracket = bracket;
    if (best && best->value < bracket.ub) {
      reference.value = best->value;
      reference.below_ub = best;
    }
    return reference;
  }
  // A refused bracket's UB is the task's best-known value too: skip that as well.
  for (const ResultFolder* folder : reference.refused.empty() ? folders
                                                              : std::span<const ResultFolder* const>{}) {
    if (const auto it = folder->best_known.find(problem); it != folder->best_known.end()) {
      reference.value = it->second;
      reference.source = ReferenceSource::kBestKnown;
      return reference;
    }
  }
  reference.value = std::numeric_limits<double>::infinity();
  for (const ResultFolder* folder : folders) {
    for (const auto& record : folder->trials) {
      if (record.problem == problem) {
        reference.value = std::min(reference.value, record.result.best_value);
      }
    }
  }
  return reference;
}

ProblemReference ReferenceOf(const ResultFolder& folder, const std::string& problem) {
  const ResultFolder* folders[] = {&folder};
  return ReferenceOf(folders, problem);
}

SuccessCriterion::SuccessCriterion(ProblemReference reference_, const SuccessOptions& options)
    : reference(std::move(reference_)),
      tolerance(std::max(options.relative * std::fabs(reference.value), options.absolute)) {}

}  // namespace trajbench
