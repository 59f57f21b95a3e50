#include "trajbench/harness/catalogue.h"

#include "trajbench/core/error.h"
#include "trajbench/harness/spec.h"
#include "trajbench/harness/suite.h"

namespace trajbench {
namespace {

template <typename Product>
nlohmann::json Catalogue(const Registry<Product>& registry) {
  nlohmann::json entries = nlohmann::json::array();
  for (const auto& entry : registry.entries()) {
    nlohmann::json defaults = nlohmann::json::object();
    try {
      defaults = entry.resolve_options(nlohmann::json::object());
    } catch (const InputError&) {  // an option without a usable default (external.command)
    }
    nlohmann::json options = nlohmann::json::array();
    for (const OptionInfo& option : entry.describe_options()) {
      // Without a resolved default: the text as `trajbench list` prints it, as JSON where it
      // reads as a number.
      nlohmann::json fallback = nlohmann::json::parse(option.value, nullptr, false);
      if (fallback.is_discarded() || !fallback.is_number()) fallback = option.value;
      options.push_back(
          {{"name", option.name},
           {"type", option.type},
           {"default", defaults.contains(option.name) ? defaults[option.name] : fallback},
           {"rule", option.rule},
           {"description", option.description}});
    }
    entries.push_back(
        {{"name", entry.name}, {"description", entry.description}, {"options", options}});
  }
  return entries;
}

nlohmann::json ObjectsJson(const std::vector<SpecObject>& objects) {
  nlohmann::json list = nlohmann::json::array();
  for (const SpecObject& object : objects) {
    nlohmann::json fields = nlohmann::json::array();
    for (const SpecField& field : object.fields) {
      fields.push_back({{"name", field.name},
                        {"type", field.type},
                        {"rule", field.rule},
                        {"default", field.fallback},
                        {"meaning", field.meaning}});
    }
    list.push_back({{"path", object.path}, {"meaning", object.meaning}, {"fields", fields}});
  }
  return list;
}

}  // namespace

nlohmann::json CatalogueJson(const ProblemRegistry& registry) { return Catalogue(registry); }
nlohmann::json CatalogueJson(const AlgorithmRegistry& registry) { return Catalogue(registry); }

nlohmann::json SpecFieldsJson() {
  return {{"spec", ObjectsJson(SpecObjects())}, {"suite", ObjectsJson(SuiteObjects())}};
}

}  // namespace trajbench
