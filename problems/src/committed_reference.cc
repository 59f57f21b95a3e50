#include "trajbench/problems/committed_reference.h"

#include "committed_reference_files.h"

namespace trajbench {

bool SameInstance(nlohmann::json a, nlohmann::json b) {
  a.erase("threads");
  b.erase("threads");
  return a == b;
}

const std::vector<std::pair<std::string, nlohmann::json>>& CommittedReferenceFiles() {
  static const auto* files = [] {
    auto* parsed = new std::vector<std::pair<std::string, nlohmann::json>>();
    for (const auto& [source, text] : detail::kCommittedReferenceTexts) {
      if (std::string(source).empty()) continue;  // the placeholder of an empty folder
      parsed->emplace_back(source, nlohmann::json::parse(text));
    }
    return parsed;
  }();
  return *files;
}

std::optional<CommittedReference> FindCommittedReference(const std::string& name,
                                                         const nlohmann::json& options) {
  for (const auto& [source, json] : CommittedReferenceFiles()) {
    if (json.value("problem", std::string()) != name) continue;
    if (!SameInstance(json.value("options", nlohmann::json::object()), options)) continue;
    if (!json.contains("ub") || !json["ub"].is_number()) continue;
    CommittedReference reference;
    reference.ub = json["ub"].get<double>();
    reference.lb = json.contains("lb") && json["lb"].is_number() ? json["lb"].get<double>() : 0.0;
    reference.gap =
        json.contains("gap") && json["gap"].is_number() ? json["gap"].get<double>() : 0.0;
    reference.certified = json.value("certified", false);
    reference.upper_method = json.value("upper_method", std::string());
    reference.lower_method = json.value("lower_method", std::string());
    reference.source = source;
    reference.x = json.value("x", std::vector<double>{});
    return reference;
  }
  return std::nullopt;
}

}  // namespace trajbench
