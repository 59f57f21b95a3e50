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
  if (!bracket || bracket->ub == 0) return std::numeric_limits<double>::quiet_NaN();
  return (f - bracket->ub) / std::fabs(bracket->ub);
}

ProblemReference ReferenceOf(std::span<const ResultFolder* const> folders,
                             const std::string& problem) {
  ProblemReference reference;
  for (const ResultFolder* folder : folders) {
    const auto it = folder->info.problem_info.find(problem);
    if (it != folder->info.problem_info.end() && it->second.reference) {
      reference.value = it->second.reference->ub;
      reference.source = ReferenceSource::kReference;
      reference.bracket = it->second.reference;
      return reference;
    }
  }
  for (const ResultFolder* folder : folders) {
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
