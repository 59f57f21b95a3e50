#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "trajbench/core/options.h"

namespace trajbench {

// A certified bracket of a task's optimum, committed in problems/references/ (written by
// `trajbench reference TASK -o problems/references/TASK.json`, `make references`) and built
// into the library, so that problems knows it without depending on the solver (reference/).
struct CommittedReference {
  double lb = 0.0;           // certified lower bound of F' over feasible trajectories
  double ub = 0.0;           // F' of the committed trajectory `x`: the best_known_value
  double gap = 0.0;          // (ub - lb) / ub
  bool certified = false;    // the solver reached its target gap within its time limit
  std::string upper_method;  // one line each
  std::string lower_method;
  std::string source;     // "problems/references/delta2d.json"
  std::vector<double> x;  // the UB trajectory's decision vector
};

// Every committed reference file: (source path, its JSON), in path order.
const std::vector<std::pair<std::string, nlohmann::json>>& CommittedReferenceFiles();

// Whether two resolved option sets describe the same instance (option `threads` aside: it does
// not change the instance).
bool SameInstance(nlohmann::json a, nlohmann::json b);

// The reference committed for problem `name` at exactly these resolved options (option
// `threads` aside: it does not change the instance), or nothing: a changed instance (other
// options, another maze seed) has no committed reference.
std::optional<CommittedReference> FindCommittedReference(const std::string& name,
                                                         const nlohmann::json& options);

// An options struct's values as the registry resolves them ({name: value}).
template <typename Options>
nlohmann::json OptionsToJson(const std::string& owner, Options options) {
  OptionList list(owner);
  options.Bind(list);
  return list.ToJson();
}

}  // namespace trajbench
