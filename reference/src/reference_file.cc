#include "trajbench/reference/reference_file.h"

#include <fmt/format.h>

#include <cmath>

#include "trajbench/core/error.h"
#include "trajbench/core/version.h"

namespace trajbench {
namespace {

// JSON has no infinity: an unknown or proven-infinite bound is written as null.
nlohmann::json Number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

double NumberOr(const nlohmann::json& json, const char* field, double missing) {
  if (!json.contains(field)) throw InputError(fmt::format("reference JSON: no '{}'", field));
  const auto& value = json.at(field);
  return value.is_null() ? missing : value.get<double>();
}

}  // namespace

nlohmann::json ReferenceToJson(const ReferenceBracket& bracket, const TrajectoryProblem& problem,
                               const std::string& problem_name,
                               const nlohmann::json& resolved_options) {
  const nlohmann::json spec = ToJson(problem.Describe());
  nlohmann::json vertices = nlohmann::json::array();
  if (!bracket.x.empty()) {
    for (const auto& vertex : problem.EvaluateDetailed(bracket.x).vertices)
      vertices.push_back(vertex);
  }
  const bool infeasible = std::isinf(bracket.lower_bound) && bracket.lower_bound > 0;
  return {
      {"format_version", kReferenceFormatVersion},
      {"problem", problem_name},
      {"options", resolved_options},
      {"spec", spec},
      {"trajbench_version", std::string(kVersion)},
      {"lb", Number(bracket.lower_bound)},
      {"ub", Number(bracket.upper_bound)},
      {"gap", Number(bracket.relative_gap())},
      {"certified", bracket.certified},
      {"proven_infeasible", infeasible},
      {"upper_method", bracket.upper_method},
      {"lower_method", bracket.lower_method},
      {"seconds", bracket.seconds},
      {"unit", problem.unit()},
      {"x", bracket.x},
      {"vertices", vertices},
  };
}

ReferenceBracket ReferenceFromJson(const nlohmann::json& json) {
  ReferenceBracket bracket;
  const bool infeasible = json.value("proven_infeasible", false);
  bracket.lower_bound =
      NumberOr(json, "lb", infeasible ? std::numeric_limits<double>::infinity() : 0.0);
  bracket.upper_bound = NumberOr(json, "ub", std::numeric_limits<double>::infinity());
  bracket.x = json.value("x", std::vector<double>{});
  bracket.certified = json.value("certified", false);
  bracket.upper_method = json.value("upper_method", std::string());
  bracket.lower_method = json.value("lower_method", std::string());
  bracket.seconds = json.value("seconds", 0.0);
  return bracket;
}

}  // namespace trajbench
