#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace trajbench {

// The constraint an option's value must meet, printed in listings and error messages.
struct Rule {
  std::optional<double> min;
  std::optional<double> max;
  bool min_exclusive = false;
  bool max_exclusive = false;
  std::vector<std::string> choices;  // for string options; empty: any string
  std::optional<std::size_t> size;   // for list options; empty: any length

  static Rule Any() { return {}; }
  static Rule AtLeast(double v) {
    Rule rule;
    rule.min = v;
    return rule;
  }
  static Rule Above(double v) {
    Rule rule = AtLeast(v);
    rule.min_exclusive = true;
    return rule;
  }
  static Rule Between(double lo, double hi) {
    Rule rule = AtLeast(lo);
    rule.max = hi;
    return rule;
  }
  static Rule OneOf(std::vector<std::string> values) {
    Rule rule;
    rule.choices = std::move(values);
    return rule;
  }
  static Rule Size(std::size_t n) {
    Rule rule;
    rule.size = n;
    return rule;
  }

  // "must be >= 1", "must be in [0, 1]", ...; empty when anything goes.
  std::string Describe() const;
};

// What `trajbench list` prints for one option.
struct OptionInfo {
  std::string name;
  std::string type;   // int, real, bool, string, list
  std::string value;  // the current (default, before any Set) value
  std::string description;
  std::string rule;
};

// Binds named, typed, validated options to the fields of an options struct. An options struct
// exposes them through `void Bind(OptionList&)`, so its field initialisers are the defaults:
//
//   struct PsoOptions {
//     int population = 1000;  // H
//     void Bind(OptionList& list) {
//       list.Add("population", &population, "H: particles in the swarm", Rule::AtLeast(1));
//     }
//   };
//
// Errors name the owner, the option, the value and the rule: "pso.groups = 0: must be >= 1".
class OptionList {
 public:
  using Field =
      std::variant<int*, std::int64_t*, double*, bool*, std::string*, std::vector<double>*>;

  explicit OptionList(std::string owner) : owner_(std::move(owner)) {}
  OptionList(const OptionList&) = delete;
  OptionList& operator=(const OptionList&) = delete;

  template <typename T>
  OptionList& Add(std::string name, T* field, std::string description, Rule rule = Rule::Any()) {
    return AddField(std::move(name), Field(field), std::move(description), std::move(rule));
  }
  // A constraint between options, checked by Validate(): returns an error text or nothing.
  OptionList& AddCheck(std::function<std::optional<std::string>()> check);

  // Sets one option from JSON (a number, bool, string or array) or from its text form.
  void Set(const std::string& name, const nlohmann::json& value);
  void SetFromText(const std::string& name, const std::string& text);
  // Sets every member of a JSON object; an unknown name is an error that lists the valid ones.
  void SetAll(const nlohmann::json& values);
  // Checks every option against its rule, then the cross-option checks. Throws InputError.
  void Validate() const;

  std::vector<OptionInfo> Describe() const;
  nlohmann::json ToJson() const;  // {name: value} with the current values
  const std::string& owner() const { return owner_; }

 private:
  struct Entry {
    std::string name;
    Field field;
    std::string description;
    Rule rule;
  };
  OptionList& AddField(std::string name, Field field, std::string description, Rule rule);
  const Entry& Find(const std::string& name) const;
  void Check(const Entry& entry) const;

  std::string owner_;
  std::vector<Entry> entries_;
  std::vector<std::function<std::optional<std::string>()>> checks_;
};

// Checks an options struct's values by its own Bind rules, with errors named after `owner`
// ("ga.population = 1: must be >= 2"): what a factory does before building. Throws InputError.
template <typename Options>
void ValidateOptions(std::string owner, Options options) {
  OptionList list(std::move(owner));
  options.Bind(list);
  list.Validate();
}

// An options struct from JSON ({} for its defaults), each field set and checked by its Bind
// rules, errors named after `owner` ("staged.stages = 0: must be >= 1"). Throws InputError.
template <typename Options>
Options OptionsFromJson(std::string owner, const nlohmann::json& json) {
  Options options;
  OptionList list(std::move(owner));
  options.Bind(list);
  list.SetAll(json);
  list.Validate();
  return options;
}

// Parses "k=v,k=v" (as given on the command line) into a JSON object of strings.
nlohmann::json ParseOptionText(const std::string& text);

}  // namespace trajbench
