#include "trajbench/harness/spec.h"

#include <fmt/format.h>
#include <fmt/std.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <stdexcept>

#include "trajbench/algorithms/restart.h"
#include "trajbench/algorithms/staged.h"
#include "trajbench/core/error.h"
#include "trajbench/core/json.h"
#include "trajbench/core/options.h"
#include "trajbench/core/parse.h"
#include "trajbench/core/rng.h"

namespace trajbench {
namespace {

// ">= 1" or "in [1, 1024]": the rule of Reader::Integer, with no 20-digit bound.
template <typename Int>
std::string RangeText(Int min, Int max) {
  if (max == std::numeric_limits<Int>::max()) return fmt::format(">= {}", min);
  return fmt::format("in [{}, {}]", min, max);
}

// Reads JSON fields with errors that say where: "spec.json: algorithms[2].staged.stages: ...".
class Reader {
 public:
  Reader(const nlohmann::json& json, std::string where) : json_(json), where_(std::move(where)) {}

  [[noreturn]] void Fail(const std::string& field, const std::string& rule) const {
    throw InputError(fmt::format("{}{}: {}", where_, field.empty() ? "" : "." + field, rule));
  }
  void RequireObject(const std::set<std::string>& allowed) const {
    if (!json_.is_object()) Fail("", fmt::format("must be an object, got {}", JsonExcerpt(json_)));
    for (const auto& [key, value] : json_.items()) {
      if (!allowed.count(key)) {
        Fail(key, fmt::format("unknown field; valid fields: {}", fmt::join(allowed, ", ")));
      }
    }
  }
  bool Has(const std::string& key) const { return json_.contains(key); }
  const nlohmann::json& operator[](const std::string& key) const { return json_.at(key); }
  std::string Sub(const std::string& key) const { return where_ + "." + key; }

  std::string String(const std::string& key, std::string fallback) const {
    if (!Has(key)) return fallback;
    if (!json_[key].is_string()) Fail(key, "must be a string");
    return json_[key].get<std::string>();
  }
  template <typename Int>
  Int Integer(const std::string& key, Int fallback, Int min,
              Int max = std::numeric_limits<Int>::max()) const {
    if (!Has(key)) return fallback;
    const auto& value = json_[key];
    const auto parsed = JsonInteger<Int>(value);
    if (!parsed || *parsed < min || *parsed > max) {
      Fail(key, fmt::format("{} must be an integer {}", JsonExcerpt(value), RangeText(min, max)));
    }
    return *parsed;
  }
  nlohmann::json Object(const std::string& key) const {
    if (!Has(key)) return nlohmann::json::object();
    if (!json_[key].is_object()) Fail(key, "must be an object of name: value");
    return json_[key];
  }

 private:
  const nlohmann::json& json_;
  std::string where_;
};

// Staged refinement's options, checked by their own rules ("staged.stages = 0: ..."), with
// every option given.
nlohmann::json ReadStaged(const nlohmann::json& json, const std::string& where) {
  try {
    return ToJson(StagedOptionsFromJson(json));
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", where, e.what()));
  }
}

// The list `list` of a spec: a string entry is a name alone; an object entry, with no field
// but `fields` and with a name, is read by `read` from a Reader that says where
// ("spec.json: problems[2]").
template <typename Entry, typename Read>
std::vector<Entry> ReadEntries(const Reader& root, const char* list, const std::string& source,
                               const std::set<std::string>& fields, const Read& read) {
  std::vector<Entry> entries;
  const auto& json = root[list];
  for (std::size_t i = 0; i < json.size(); ++i) {
    if (json[i].is_string()) {
      entries.push_back({json[i].get<std::string>()});
      continue;
    }
    Reader r(json[i], fmt::format("{}: {}[{}]", source, list, i));
    r.RequireObject(fields);
    if (!r.Has("name")) r.Fail("name", "is required");
    entries.push_back(read(r));
  }
  return entries;
}

template <typename Spec>
void ResolveLabels(std::vector<Spec>& specs, const char* field) {
  if (specs.empty()) throw InputError(fmt::format("{}: the experiment needs at least one", field));
  std::set<std::string> labels;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (specs[i].label.empty()) specs[i].label = specs[i].name;
    // Labels are CSV fields, Markdown table cells and file names in the reports: refused here
    // rather than escaped in every format.
    const auto bad = std::find_if(specs[i].label.begin(), specs[i].label.end(), [](char c) {
      return c == ',' || c == '|' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
    });
    if (bad != specs[i].label.end()) {
      throw InputError(
          fmt::format("{}[{}]: label {}: must not hold ',', '|' or a control character "
                      "such as a newline",
                      field, i, nlohmann::json(specs[i].label).dump()));
    }
    // Every output writes a label whole: JSON needs UTF-8, and export-ioh puts labels in file
    // names (at most 255 bytes with the rest of the name).
    if (!IsValidUtf8(specs[i].label)) {
      throw InputError(fmt::format("{}[{}]: label is not valid UTF-8", field, i));
    }
    if (specs[i].label.size() > kMaxLabelBytes) {
      throw InputError(fmt::format("{}[{}]: label '{}...' has {} bytes: must have at most {}",
                                   field, i, specs[i].label.substr(0, 20), specs[i].label.size(),
                                   kMaxLabelBytes));
    }
    if (!labels.insert(specs[i].label).second) {
      throw InputError(fmt::format("{}[{}]: label '{}' is used twice; give each a distinct label",
                                   field, i, specs[i].label));
    }
  }
}

// The fields SpecObjects lists for the object at `path`.
std::set<std::string> FieldSet(std::string_view path) {
  const std::vector<std::string> names = SpecFieldNames(path);
  return {names.begin(), names.end()};
}

// "name" or "name:k=v,...".
template <typename Spec>
Spec ParseArgument(const std::string& text) {
  Spec spec;
  const auto colon = text.find(':');
  spec.name = text.substr(0, colon);
  if (spec.name.empty()) throw InputError(fmt::format("'{}': expected name or name:k=v,...", text));
  if (colon != std::string::npos) spec.options = ParseOptionText(text.substr(colon + 1));
  spec.options_as_text = true;
  return spec;
}

// In a JSON object of options every value has its option's JSON type: "50" where an integer is
// due is refused, as "trials": "8" is. Only k=v text is read from strings (OptionList::Set).
void RefuseStringNumbers(const nlohmann::json& options, const std::vector<OptionInfo>& infos,
                         const std::string& owner) {
  for (const auto& item : options.items()) {
    const std::string& name = item.key();
    const nlohmann::json& value = item.value();
    if (!value.is_string()) continue;
    const auto info = std::find_if(infos.begin(), infos.end(),
                                   [&](const OptionInfo& o) { return o.name == name; });
    if (info == infos.end() || info->type == "string") continue;  // unknown: SetAll names it
    const std::string expected = info->type == "int"    ? "an integer"
                                 : info->type == "real" ? "a finite number"
                                 : info->type == "bool" ? "true or false"
                                                        : "a list of finite numbers";
    throw InputError(fmt::format("{}.{} = {}: must be {} (a JSON {}, not a string)", owner, name,
                                 JsonExcerpt(value), expected,
                                 info->type == "bool"   ? "boolean"
                                 : info->type == "list" ? "array"
                                                        : "number"));
  }
}

nlohmann::json ReadRestart(const nlohmann::json& json, const std::string& where) {
  try {
    return ToJson(RestartOptionsFromJson(json));
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", where, e.what()));
  }
}

}  // namespace

nlohmann::json AlgorithmSpec::OptionsFor(const std::string& problem) const {
  nlohmann::json merged = options;
  if (const auto it = per_problem.find(problem); it != per_problem.end()) {
    merged.update(it->second.options);
  }
  return merged;
}

nlohmann::json AlgorithmSpec::StagedFor(const std::string& problem) const {
  if (const auto it = per_problem.find(problem);
      it != per_problem.end() && !it->second.staged.is_null()) {
    return it->second.staged;
  }
  return staged;
}

void ExperimentSpec::Resolve(const Registries& registries) {
  if (trials < 1) throw InputError(fmt::format("trials = {}: must be >= 1", trials));
  if (budget < 1) throw InputError(fmt::format("budget = {}: must be >= 1", budget));
  if (threads < 1 || threads > kMaxThreads) {
    throw InputError(fmt::format("threads = {}: must be in [1, {}]", threads, kMaxThreads));
  }
  ResolveLabels(problems, "problems");
  ResolveLabels(algorithms, "algorithms");
  // Errors from the registries name the entry: "algorithms[1] (PSO): pso.groups = 0: ...".
  const auto in_entry = [](const char* field, std::size_t i, const std::string& label,
                           const auto& check) {
    try {
      check();
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}[{}] ({}): {}", field, i, label, e.what()));
    }
  };
  std::set<std::string> problem_labels;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    auto& problem = problems[i];
    if (problem.budget < 0) {
      throw InputError(fmt::format("problems[{}].budget = {}: must be >= 1", i, problem.budget));
    }
    // An unknown name lists the valid ones; options are checked without building the problem.
    in_entry("problems", i, problem.label, [&] {
      const auto& entry = registries.problems.Get(problem.name);
      if (!problem.options_as_text) {
        RefuseStringNumbers(problem.options, entry.describe_options(), problem.name);
      }
      problem.options = entry.resolve_options(problem.options);
    });
    problem_labels.insert(problem.label);
  }
  if (!budget_from.empty() &&
      std::none_of(algorithms.begin(), algorithms.end(),
                   [&](const AlgorithmSpec& a) { return a.label == budget_from; })) {
    throw InputError(fmt::format("budget_from: no algorithm is labelled '{}'", budget_from));
  }
  for (std::size_t i = 0; i < algorithms.size(); ++i) {
    auto& algorithm = algorithms[i];
    for (const auto& entry : algorithm.per_problem) {
      if (!problem_labels.count(entry.first)) {
        throw InputError(
            fmt::format("algorithms[{}].per_problem: no problem is labelled '{}'", i, entry.first));
      }
    }
    in_entry("algorithms", i, algorithm.label, [&] {
      if (!algorithm.staged.is_null()) algorithm.staged = ReadStaged(algorithm.staged, "staged");
      if (!algorithm.restart.is_null()) {
        algorithm.restart = ReadRestart(algorithm.restart, "restart");
      }
      for (auto& [label, override_] : algorithm.per_problem) {
        if (!override_.staged.is_null()) {
          override_.staged = ReadStaged(override_.staged, "per_problem." + label + ".staged");
        }
      }
      const auto& entry = registries.algorithms.Get(algorithm.name);
      const std::vector<OptionInfo> infos = entry.describe_options();
      if (!algorithm.options_as_text) RefuseStringNumbers(algorithm.options, infos, entry.name);
      for (const auto& [label, override_] : algorithm.per_problem) {
        RefuseStringNumbers(override_.options, infos, entry.name);
      }
      const nlohmann::json resolved = entry.resolve_options(algorithm.options);
      // Keep in each override only what differs from the entry's own options.
      for (auto& [label, override_] : algorithm.per_problem) {
        const nlohmann::json on_problem = entry.resolve_options(algorithm.OptionsFor(label));
        nlohmann::json changed = nlohmann::json::object();
        for (const auto& [key, value] : on_problem.items()) {
          if (resolved[key] != value) changed[key] = value;
        }
        override_.options = changed;
      }
      algorithm.options = resolved;
      // A growing population needs one to grow, in every problem's options.
      if (!algorithm.restart.is_null() && algorithm.restart["population_factor"] != 1.0) {
        for (const auto& problem : problems) {
          const nlohmann::json on_problem = algorithm.OptionsFor(problem.label);
          if (!on_problem.contains("population") || !on_problem["population"].is_number_integer()) {
            throw InputError(fmt::format(
                "restart.population_factor = {}: '{}' has no integer option `population` to "
                "grow; use 1",
                algorithm.restart["population_factor"].dump(), algorithm.name));
          }
        }
      }
    });
  }
}

namespace {

// The spec object of an options struct (staged, restart): its fields are the struct's own
// options, with their rules, defaults and descriptions, so the table cannot drift from them.
template <typename Options>
SpecObject OptionsObject(std::string path, std::string meaning) {
  SpecObject object{path, std::move(meaning), {}};
  Options defaults;
  OptionList options(path);
  defaults.Bind(options);
  for (const OptionInfo& option : options.Describe()) {
    object.fields.push_back({option.name, option.type == "int" ? "integer" : "number",
                             option.rule, option.value, option.description});
  }
  return object;
}

}  // namespace

const std::vector<SpecObject>& SpecObjects() {
  static const std::vector<SpecObject> objects = [] {
    const ExperimentSpec defaults;
    const auto text = [](const auto& value) { return nlohmann::json(value).dump(); };
    std::vector<SpecObject> list = {
        {"(top level)",
         "the experiment: problems x algorithms x trials",
         {{"name", "string", "", text(defaults.name),
           "the experiment's name, shown in reports and the manifest"},
          {"seed", "integer",
           fmt::format("must be in [0, {}]", std::numeric_limits<std::uint64_t>::max()),
           text(defaults.seed),
           "master seed; each trial's seed derives from it and the trial's labels"},
          {"trials", "integer", "must be >= 1", text(defaults.trials),
           "independent runs of every algorithm on every problem"},
          {"budget", "integer", "must be >= 1", text(defaults.budget),
           "evaluations per trial, unless a problem sets its own"},
          {"budget_from", "string", "must be an algorithm's label", "none: each problem's budget",
           "that algorithm's own evaluation count on each problem becomes the problem's budget "
           "for every algorithm (equal budgets)"},
          {"threads", "integer", "must be " + RangeText(1, kMaxThreads), text(defaults.threads),
           "at most this many cores busy; never changes a result"},
          {"isolate", "string", "must be one of auto, always, never", "auto",
           "where trials run: auto isolates plugin and external algorithms in worker processes, "
           "always every algorithm, never none; never changes a result"},
          {"trial_timeout", "number", "must be in [0, 1e9]", "0: no limit",
           "wall-clock seconds an isolated trial may take before it is stopped and recorded "
           "failed"},
          {"problems", "list", "must hold at least one; labels distinct", "required",
           "the problems: a registry name, or an object (problems[i])"},
          {"algorithms", "list", "must hold at least one; labels distinct", "required",
           "the algorithms: a registry name, or an object (algorithms[i])"}}},
        {"problems[i]",
         "one problem; a string \"name\" is short for {\"name\": \"name\"}",
         {{"name", "string", "must be a registered problem", "required",
           "the registry name (trajbench list problems)"},
          {"label", "string", "distinct; must not hold ',', '|' or a control character", "the name",
           "names the problem in results and reports; seeds derive from it"},
          {"options", "object", "each by the problem's rule for it", "{}",
           "the problem's options by name; the others keep their defaults"},
          {"budget", "integer", "must be >= 1", "the experiment's budget",
           "evaluations per trial on this problem"}}},
        {"algorithms[i]",
         "one algorithm; a string \"name\" is short for {\"name\": \"name\"}",
         {{"name", "string", "must be a registered algorithm", "required",
           "the registry name (trajbench list algorithms)"},
          {"label", "string", "distinct; must not hold ',', '|' or a control character", "the name",
           "names the algorithm in results and reports; seeds derive from it"},
          {"options", "object", "each by the algorithm's rule for it", "{}",
           "the algorithm's options by name; the others keep their defaults"},
          {"staged", "object", "the fields of staged", "not staged",
           "run the algorithm as staged refinement (paper 4.1)"},
          {"restart", "object", "the fields of restart", "no restarts",
           "start the algorithm again on the evaluations left whenever it ends before the budget"},
          {"per_problem", "object", "keys must be problem labels", "{}",
           "what changes on one problem: {label: per_problem.<label>}"}}},
        {"algorithms[i].per_problem.<label>",
         "what an algorithm changes on the problem labelled <label>",
         {{"options", "object", "each by the algorithm's rule for it", "{}",
           "merged over the entry's options on this problem"},
          {"staged", "object", "the fields of staged", "the entry's staging",
           "replaces the entry's staging on this problem"}}},
    };
    list.push_back(OptionsObject<StagedOptions>(
        "staged",
        "staged refinement's options (algorithms[i].staged, "
        "algorithms[i].per_problem.<label>.staged)"));
    list.push_back(OptionsObject<RestartOptions>(
        "restart", "restarts until the budget is spent (algorithms[i].restart)"));
    return list;
  }();
  return objects;
}

std::vector<std::string> SpecFieldNames(std::string_view path) {
  for (const SpecObject& object : SpecObjects()) {
    if (object.path != path) continue;
    std::vector<std::string> names;
    for (const SpecField& field : object.fields) names.push_back(field.name);
    return names;
  }
  throw std::logic_error(fmt::format("SpecFieldNames: no spec object '{}'", path));
}

ExperimentSpec SpecFromJson(const nlohmann::json& json, const std::string& source) {
  Reader root(json, source);
  root.RequireObject(FieldSet("(top level)"));
  ExperimentSpec spec;
  spec.name = root.String("name", spec.name);
  spec.seed = root.Integer<std::uint64_t>("seed", spec.seed, 0);
  spec.trials = root.Integer<int>("trials", spec.trials, 1);
  spec.budget = root.Integer<std::int64_t>("budget", spec.budget, 1);
  spec.threads = root.Integer<int>("threads", spec.threads, 1, kMaxThreads);
  spec.budget_from = root.String("budget_from", "");
  spec.isolate = root.String("isolate", "");
  if (!spec.isolate.empty() && spec.isolate != "auto" && spec.isolate != "always" &&
      spec.isolate != "never") {
    root.Fail("isolate", fmt::format("\"{}\": must be one of auto, always, never", spec.isolate));
  }
  if (root.Has("trial_timeout")) {
    const nlohmann::json& value = root["trial_timeout"];
    // A JSON number only ("30" is refused, as every number of a spec is).
    if (!value.is_number() || !(value.get<double>() >= 0.0) || value.get<double>() > 1e9) {
      root.Fail("trial_timeout",
                fmt::format("{} must be a number of seconds in [0, 1e9] (0: no limit)",
                            JsonExcerpt(value)));
    }
    spec.trial_timeout = value.get<double>();
  }
  for (const char* list : {"problems", "algorithms"}) {
    if (!root.Has(list) || !root[list].is_array()) root.Fail(list, "must be a list");
  }
  spec.problems = ReadEntries<ProblemSpec>(
      root, "problems", source, FieldSet("problems[i]"), [](const Reader& r) {
        return ProblemSpec{r.String("name", ""), r.String("label", ""), r.Object("options"),
                           r.Integer<std::int64_t>("budget", 0, 1)};
      });
  spec.algorithms = ReadEntries<AlgorithmSpec>(
      root, "algorithms", source, FieldSet("algorithms[i]"), [](const Reader& r) {
        AlgorithmSpec algorithm{r.String("name", ""), r.String("label", ""), r.Object("options")};
        if (r.Has("staged")) algorithm.staged = ReadStaged(r["staged"], r.Sub("staged"));
        if (r.Has("restart")) algorithm.restart = ReadRestart(r["restart"], r.Sub("restart"));
        const nlohmann::json per_problem = r.Object("per_problem");
        for (const auto& [label, value] : per_problem.items()) {
          Reader o(value, r.Sub("per_problem." + label));
          o.RequireObject(FieldSet("algorithms[i].per_problem.<label>"));
          AlgorithmOverride override_{o.Object("options")};
          if (o.Has("staged")) override_.staged = ReadStaged(o["staged"], o.Sub("staged"));
          algorithm.per_problem[label] = override_;
        }
        return algorithm;
      });
  return spec;
}

std::string ReadSpecFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::error_code error;
  if (!in || std::filesystem::is_directory(path, error)) {
    throw InputError(fmt::format("cannot read spec file {}", path));
  }
  std::string text(kMaxSpecFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxSpecFileBytes) {
    throw InputError(fmt::format("{}: more than {} MiB: not a spec file (nothing was run)",
                                 path.string(), kMaxSpecFileBytes >> 20));
  }
  return text;
}

ExperimentSpec LoadSpec(const std::filesystem::path& path) {
  const std::string text = ReadSpecFile(path);
  ExperimentSpec spec = SpecFromJson(ParseJson(text, path.string()), path.string());
  spec.source = path.string();
  return spec;
}

nlohmann::json ToJson(const ExperimentSpec& spec) {
  nlohmann::json problems = nlohmann::json::array();
  for (const auto& p : spec.problems) {
    problems.push_back({{"name", p.name},
                        {"label", p.label},
                        {"options", p.options},
                        {"budget", spec.BudgetFor(p)}});
  }
  nlohmann::json algorithms = nlohmann::json::array();
  for (const auto& a : spec.algorithms) {
    nlohmann::json entry = {{"name", a.name}, {"label", a.label}, {"options", a.options}};
    if (!a.staged.is_null()) entry["staged"] = a.staged;
    if (!a.restart.is_null()) entry["restart"] = a.restart;
    if (!a.per_problem.empty()) {
      nlohmann::json per_problem = nlohmann::json::object();
      for (const auto& [label, o] : a.per_problem) {
        per_problem[label] = {{"options", o.options}};
        if (!o.staged.is_null()) per_problem[label]["staged"] = o.staged;
      }
      entry["per_problem"] = per_problem;
    }
    algorithms.push_back(entry);
  }
  nlohmann::json json = {{"name", spec.name},       {"seed", spec.seed},
                         {"trials", spec.trials},   {"budget", spec.budget},
                         {"threads", spec.threads}, {"problems", problems},
                         {"algorithms", algorithms}};
  if (!spec.budget_from.empty()) json["budget_from"] = spec.budget_from;
  // Only when given, so that the manifests of folders that never set them read as before.
  if (!spec.isolate.empty()) json["isolate"] = spec.isolate;
  if (spec.trial_timeout > 0) json["trial_timeout"] = spec.trial_timeout;
  return json;
}

std::string SpecHash(const ExperimentSpec& spec) {
  nlohmann::json json = ToJson(spec);
  json.erase("threads");  // never changes a result
  json.erase("isolate");
  json.erase("trial_timeout");
  json.erase("name");
  return fmt::format("{:016x}", StableHash(json.dump()));
}

ProblemSpec ParseProblemArgument(const std::string& text) {
  return ParseArgument<ProblemSpec>(text);
}
AlgorithmSpec ParseAlgorithmArgument(const std::string& text) {
  const auto equals = text.find('=');
  const auto colon = text.find(':');
  if (equals == std::string::npos || (colon != std::string::npos && colon < equals)) {
    return ParseArgument<AlgorithmSpec>(text);
  }
  const std::string label = text.substr(0, equals);
  if (label.empty()) {
    throw InputError(
        fmt::format("'{}': expected label=name or label=name:k=v,... (an empty label)", text));
  }
  AlgorithmSpec spec = ParseArgument<AlgorithmSpec>(text.substr(equals + 1));
  spec.label = label;
  return spec;
}

}  // namespace trajbench
