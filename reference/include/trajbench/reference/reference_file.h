#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "trajbench/problems/trajectory_problem.h"
#include "trajbench/reference/bracket.h"

namespace trajbench {

// The version of the reference file format (problems/references/*.json).
inline constexpr int kReferenceFormatVersion = 1;

// A reference as JSON, tied to the exact instance: the bracket (lb, ub, gap, certified,
// methods, seconds, x, the vertices of the UB trajectory), the problem's registry name, its
// resolved options, its self-description (the spec) and the trajbench version.
nlohmann::json ReferenceToJson(const ReferenceBracket& bracket, const TrajectoryProblem& problem,
                               const std::string& problem_name,
                               const nlohmann::json& resolved_options);

// The bracket back from such JSON (its `x`, bounds, methods); throws InputError naming the
// missing field.
ReferenceBracket ReferenceFromJson(const nlohmann::json& json);

}  // namespace trajbench
