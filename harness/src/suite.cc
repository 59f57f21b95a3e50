#include "trajbench/harness/suite.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "trajbench/algorithms/restart.h"
#include "trajbench/core/error.h"
#include "trajbench/core/json.h"
#include "trajbench/core/rng.h"

namespace trajbench {
namespace detail {
// Generated from experiments/suites/*.json by harness/CMakeLists.txt.
extern const char kSuiteTrajbenchV1Json[];
}  // namespace detail
namespace {

struct EmbeddedSuite {
  const char* name;
  const char* text;
};
const EmbeddedSuite kEmbeddedSuites[] = {{"trajbench-v1", detail::kSuiteTrajbenchV1Json}};

// The names of the fields of SuiteObjects' object at `path`.
std::vector<std::string> SuiteFieldNames(std::string_view path) {
  for (const SpecObject& object : SuiteObjects()) {
    if (object.path != path) continue;
    std::vector<std::string> names;
    for (const SpecField& field : object.fields) names.push_back(field.name);
    return names;
  }
  throw std::logic_error(fmt::format("SuiteFieldNames: no suite object '{}'", path));
}

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

[[noreturn]] void Fail(const std::string& source, const std::string& field,
                       const std::string& why) {
  throw InputError(fmt::format("{}: {}: {}", source, field, why));
}

std::string RequireString(const nlohmann::json& object, const char* field,
                          const std::string& source, const std::string& where) {
  if (!object.contains(field) || !object[field].is_string() ||
      object[field].get<std::string>().empty())
    Fail(source, where + field, "must be a non-empty string");
  return object[field].get<std::string>();
}

}  // namespace

const std::vector<SpecObject>& SuiteObjects() {
  static const std::vector<SpecObject> objects = {
      {"(top level)",
       "a suite: a spec's top-level fields (but name) and these",
       {{"suite", "string", "must not be empty", "required",
         "the suite's name; its specs are named <suite>@<scale>"},
        {"version", "integer", "must be in [1, 1000000]", "required",
         "the suite's version; a changed instance is a new version"},
        {"instances_hash", "string", "must be the instances' hash", "required",
         "16 hex digits over every instance's label, name and options: freezes the instances"},
        {"description", "string", "", "\"\"", "one line, shown by trajbench list suites"},
        {"scales", "object", "must hold at least one; none may set problems or name", "required",
         "named JSON merge patches (RFC 7386) of the spec's fields, e.g. {\"quick\": {}}, and "
         "each scale's \"restart\" (the fields of restart), the restart policy of the "
         "algorithms a user adds to the scale"}}},
      {"problems[i]",
       "one instance of a suite (an object; a suite's problems are not names alone)",
       {{"label", "string", "must not be empty", "required", "names the instance in results"},
        {"name", "string", "must be a registered problem", "required",
         "the registry name: the instance's family"},
        {"options", "object", "each by the problem's rule for it", "{}",
         "the problem's options by name"},
        {"why", "string", "must not be empty", "required", "why the instance is in the suite"},
        {"awaiting_reference", "boolean", "", "false",
         "no certified reference optimum yet; the report says so"}}},
  };
  return objects;
}

std::string InstancesHash(const std::vector<SuiteInstance>& instances) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& instance : instances)
    list.push_back(
        {{"label", instance.label}, {"name", instance.name}, {"options", instance.options}});
  return fmt::format("{:016x}", StableHash(list.dump()));
}

Suite SuiteFromJson(const nlohmann::json& json, const std::string& source) {
  if (!json.is_object()) throw InputError(fmt::format("{}: a suite must be a JSON object", source));
  Suite suite;
  suite.source = source;
  const std::vector<std::string> suite_fields = SuiteFieldNames("(top level)");
  const std::vector<std::string> spec_fields = SpecFieldNames("(top level)");
  const std::vector<std::string> instance_fields = SuiteFieldNames("problems[i]");
  for (const auto& [key, value] : json.items()) {
    if (!Contains(suite_fields, key) && !Contains(spec_fields, key)) {
      std::vector<std::string> valid = suite_fields;
      valid.insert(valid.end(), spec_fields.begin(), spec_fields.end());
      std::sort(valid.begin(), valid.end());
      Fail(source, key, fmt::format("unknown field; valid fields: {}", fmt::join(valid, ", ")));
    }
  }
  suite.name = RequireString(json, "suite", source, "");
  if (!json.contains("version") || !json["version"].is_number_integer() ||
      json["version"].get<std::int64_t>() < 1 || json["version"].get<std::int64_t>() > 1000000)
    Fail(source, "version", "must be an integer >= 1");
  suite.version = json["version"].get<int>();
  suite.instances_hash = RequireString(json, "instances_hash", source, "");
  if (json.contains("description")) {
    if (!json["description"].is_string()) Fail(source, "description", "must be a string");
    suite.description = json["description"].get<std::string>();
  }
  if (json.contains("name")) Fail(source, "name", "a suite's specs are named <suite>@<scale>");
  if (!json.contains("problems") || !json["problems"].is_array() || json["problems"].empty())
    Fail(source, "problems", "must be a non-empty list");
  suite.spec = nlohmann::json::object();
  for (const std::string& field : spec_fields) {
    if (json.contains(field)) suite.spec[field] = json[field];
  }
  suite.spec["problems"] = nlohmann::json::array();
  for (std::size_t i = 0; i < json["problems"].size(); ++i) {
    const auto& entry = json["problems"][i];
    const std::string where = fmt::format("problems[{}].", i);
    if (!entry.is_object()) Fail(source, fmt::format("problems[{}]", i), "must be an object");
    for (const auto& [key, value] : entry.items()) {
      if (!Contains(instance_fields, key))
        Fail(source, where + key,
             fmt::format("unknown field; valid fields: {}", fmt::join(instance_fields, ", ")));
    }
    SuiteInstance instance;
    instance.label = RequireString(entry, "label", source, where);
    instance.name = RequireString(entry, "name", source, where);
    instance.why = RequireString(entry, "why", source, where);
    if (entry.contains("options")) {
      if (!entry["options"].is_object()) Fail(source, where + "options", "must be an object");
      instance.options = entry["options"];
    }
    if (entry.contains("awaiting_reference")) {
      if (!entry["awaiting_reference"].is_boolean())
        Fail(source, where + "awaiting_reference", "must be true or false");
      instance.awaiting_reference = entry["awaiting_reference"].get<bool>();
    }
    suite.spec["problems"].push_back(
        {{"name", instance.name}, {"label", instance.label}, {"options", instance.options}});
    suite.instances.push_back(std::move(instance));
  }
  const std::string hash = InstancesHash(suite.instances);
  if (hash != suite.instances_hash) {
    Fail(source, "instances_hash",
         fmt::format("is {} but the instances hash to {}: an instance changed; a changed "
                     "instance is a new suite version (bump `version`, set the new hash)",
                     suite.instances_hash, hash));
  }
  if (!json.contains("scales") || !json["scales"].is_object() || json["scales"].empty())
    Fail(source, "scales", "must be an object of named merge patches, e.g. {\"quick\": {}}");
  for (const auto& [scale, patch] : json["scales"].items()) {
    if (!patch.is_object()) Fail(source, "scales." + scale, "must be an object");
    for (const char* fixed : {"problems", "name"}) {
      if (patch.contains(fixed))
        Fail(source, fmt::format("scales.{}.{}", scale, fixed),
             "a scale may not change the suite's instances or name");
    }
    nlohmann::json spec_patch = patch;
    suite.added_restart[scale] = nullptr;
    if (spec_patch.contains("restart")) {
      suite.added_restart[scale] = spec_patch["restart"];
      spec_patch.erase("restart");
    }
    suite.scales[scale] = spec_patch;
  }
  // Every scale must give a valid spec (its fields as `trajbench run` reads them), and a valid
  // restart policy for the algorithms added to it.
  for (const auto& [scale, patch] : suite.scales) {
    suite.Spec(scale);
    const nlohmann::json& restart = suite.added_restart[scale];
    if (!restart.is_null()) {
      try {
        suite.added_restart[scale] = ToJson(RestartOptionsFromJson(restart));
      } catch (const InputError& e) {
        Fail(source, fmt::format("scales.{}.restart", scale), e.what());
      }
    }
  }
  return suite;
}

ExperimentSpec Suite::Spec(const std::string& scale) const {
  const auto it = scales.find(scale);
  if (it == scales.end()) {
    std::vector<std::string> valid;
    for (const auto& [name_, patch] : scales) valid.push_back(name_);
    throw InputError(
        fmt::format("{}: no scale '{}'; valid scales: {}", source, scale, fmt::join(valid, ", ")));
  }
  nlohmann::json json = spec;
  json.merge_patch(it->second);
  json["name"] = fmt::format("{}@{}", name, scale);
  return SpecFromJson(json, fmt::format("{} (scale {})", source, scale));
}

std::vector<std::string> SuiteNames() {
  std::vector<std::string> names;
  for (const auto& suite : kEmbeddedSuites) names.emplace_back(suite.name);
  return names;
}

std::string_view SuiteText(const std::string& name) {
  for (const auto& suite : kEmbeddedSuites) {
    if (name == suite.name) return suite.text;
  }
  throw InputError(
      fmt::format("--suite = \"{}\": no such suite; valid suites: {} (or a suite "
                  "file's path)",
                  name, fmt::join(SuiteNames(), ", ")));
}

Suite LoadSuite(const std::string& name_or_path) {
  const bool is_path =
      name_or_path.find('/') != std::string::npos || name_or_path.ends_with(".json");
  if (!is_path) {
    const std::string source = fmt::format("experiments/suites/{}.json", name_or_path);
    return SuiteFromJson(ParseJson(SuiteText(name_or_path), source), source);
  }
  std::ifstream in(name_or_path);
  if (!in) throw IoError(fmt::format("{}: cannot read the suite file", name_or_path));
  in.close();
  return SuiteFromJson(ParseJson(ReadSpecFile(name_or_path), name_or_path), name_or_path);
}

bool IsSuiteFile(const std::filesystem::path& path) {
  try {
    const nlohmann::json json = ParseJson(ReadSpecFile(path), path.string());
    return json.is_object() && json.contains("suite");
  } catch (const InputError&) {
    return false;
  }
}

std::string SuiteOfSpecName(const std::string& spec_name) {
  const auto at = spec_name.find('@');
  if (at == std::string::npos) return "";
  const std::string name = spec_name.substr(0, at);
  for (const auto& suite : kEmbeddedSuites) {
    if (name == suite.name) return name;
  }
  return "";
}

void SelectAlgorithms(ExperimentSpec& spec, const std::vector<std::string>& arguments,
                      const Registries& registries, const nlohmann::json& restart) {
  std::vector<std::string> own;
  for (const auto& a : spec.algorithms) own.push_back(a.label);
  const auto is_own = [&](const std::string& label) {
    return std::find(own.begin(), own.end(), label) != own.end();
  };
  std::vector<AlgorithmSpec> kept;
  std::set<std::string> labels;
  for (const auto& argument : arguments) {
    AlgorithmSpec chosen;
    const bool bare = argument.find_first_of("=:") == std::string::npos;
    if (bare && is_own(argument)) {
      chosen = *std::find_if(spec.algorithms.begin(), spec.algorithms.end(),
                             [&](const AlgorithmSpec& a) { return a.label == argument; });
    } else {
      if (bare && !registries.algorithms.Find(argument)) {
        std::vector<std::string> names;
        for (const auto& entry : registries.algorithms.entries()) names.push_back(entry.name);
        throw InputError(fmt::format(
            "-a {}: neither an algorithm of {} (its labels: {}) nor a registered algorithm "
            "(names: {})",
            argument, spec.name, fmt::join(own, ", "), fmt::join(names, ", ")));
      }
      try {
        chosen = ParseAlgorithmArgument(argument);
      } catch (const InputError& e) {
        throw InputError(fmt::format("-a {}: {}", argument, e.what()));
      }
      // What follows an explicit label: the suggestion relabels that, not the whole argument.
      const std::string unlabelled =
          chosen.label.empty() ? argument : argument.substr(chosen.label.size() + 1);
      if (chosen.label.empty()) chosen.label = chosen.name;
      if (is_own(chosen.label)) {
        throw InputError(
            fmt::format("-a {}: '{}' is the label of {}'s own algorithm; give yours another, e.g. "
                        "-a 'mine={}'",
                        argument, chosen.label, spec.name, unlabelled));
      }
      chosen.restart = restart;
    }
    if (!labels.insert(chosen.label).second) {
      throw InputError(
          fmt::format("-a {}: the label '{}' is used twice; give each a distinct "
                      "label, as -a 'LABEL=name:k=v,...'",
                      argument, chosen.label));
    }
    kept.push_back(std::move(chosen));
  }
  spec.algorithms = std::move(kept);
}

}  // namespace trajbench
