#pragma once

// Private to results/: the gap to a problem's reference bracket as report.md, the
// comparison and report.json show it.

#include <nlohmann/json.hpp>
#include <string>

#include "trajbench/results/report.h"

namespace trajbench::detail {

// "LB = ..., UB = ..., gap (UB - LB) / UB = ..., certified (source)": one line for Markdown.
std::string DescribeBracket(const ReferenceInfo& reference);

// report.md's last section, "Gap to the certified optimum": per problem with a bracket, the
// bracket and per algorithm the median and best gap (f - UB) / UB; a line for each problem
// without one (its success rate is then against the best value found), or one line when no
// problem has a bracket.
std::string FormatReferenceGapsMarkdown(const Report& report);

}  // namespace trajbench::detail
