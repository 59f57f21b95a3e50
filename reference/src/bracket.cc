#include "trajbench/reference/bracket.h"

#include <cmath>
#include <limits>

namespace trajbench {

double ReferenceBracket::relative_gap() const {
  if (!std::isfinite(upper_bound)) return std::numeric_limits<double>::infinity();
  if (lower_bound >= upper_bound) return 0.0;
  return (upper_bound - lower_bound) / std::abs(upper_bound);
}

std::string PolishedOrigin(const std::string& origin, const std::string& how) {
  return origin.ends_with(how) ? origin : origin + how;
}

}  // namespace trajbench
