#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "trajbench/core/algorithm.h"
#include "trajbench/core/error.h"
#include "trajbench/core/options.h"
#include "trajbench/core/problem.h"

namespace trajbench {

// A named factory: what `trajbench list` prints and what a spec names.
template <typename Product>
struct RegistryEntry {
  std::string name;
  std::string description;
  // The options with their defaults.
  std::function<std::vector<OptionInfo>()> describe_options;
  // Checks option values and returns every option's final value (defaults filled in),
  // without creating anything. Throws InputError for a bad option.
  std::function<nlohmann::json(const nlohmann::json& values)> resolve_options;
  // Creates a product from option values (a JSON object, possibly empty); if `resolved` is
  // given, stores every option's final value there. Throws InputError for a bad option.
  std::function<std::unique_ptr<Product>(const nlohmann::json& values, nlohmann::json* resolved)>
      create;
};

// Builds an entry from an options struct with `void Bind(OptionList&)` and a factory
// taking the validated options.
template <typename Product, typename Options, typename Factory>
RegistryEntry<Product> MakeEntry(std::string name, std::string description, Factory factory) {
  RegistryEntry<Product> entry;
  entry.name = name;
  entry.description = std::move(description);
  entry.describe_options = [name] {
    Options options;
    OptionList list(name);
    options.Bind(list);
    return list.Describe();
  };
  entry.resolve_options = [name](const nlohmann::json& values) {
    Options options;
    OptionList list(name);
    options.Bind(list);
    list.SetAll(values);
    list.Validate();
    return list.ToJson();
  };
  entry.create = [name, factory](const nlohmann::json& values, nlohmann::json* resolved) {
    Options options;
    OptionList list(name);
    options.Bind(list);
    list.SetAll(values);
    list.Validate();
    if (resolved) *resolved = list.ToJson();
    return std::unique_ptr<Product>(factory(options));
  };
  return entry;
}

// Entries in registration order, filled by explicit calls such as
// RegisterBuiltinAlgorithms(registry): no static-initialisation tricks that a linker can drop.
template <typename Product>
class Registry {
 public:
  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

  void Add(RegistryEntry<Product> entry) {
    if (Find(entry.name)) throw std::logic_error(kind_ + " registered twice: " + entry.name);
    entries_.push_back(std::move(entry));
  }

  const RegistryEntry<Product>* Find(const std::string& name) const {
    for (const auto& entry : entries_) {
      if (entry.name == name) return &entry;
    }
    return nullptr;
  }

  // Throws InputError naming the unknown name and listing the valid ones.
  const RegistryEntry<Product>& Get(const std::string& name) const {
    if (const auto* entry = Find(name)) return *entry;
    throw InputError(fmt::format("unknown {} '{}'; valid {}s: {}", kind_, name, kind_,
                                 fmt::join(Names(), ", ")));
  }

  std::unique_ptr<Product> Create(const std::string& name,
                                  const nlohmann::json& values = nlohmann::json::object(),
                                  nlohmann::json* resolved = nullptr) const {
    return Get(name).create(values, resolved);
  }

  std::vector<std::string> Names() const {
    std::vector<std::string> names;
    for (const auto& entry : entries_) names.push_back(entry.name);
    return names;
  }
  const std::vector<RegistryEntry<Product>>& entries() const { return entries_; }
  const std::string& kind() const { return kind_; }

 private:
  std::string kind_;
  std::vector<RegistryEntry<Product>> entries_;
};

using ProblemRegistry = Registry<Problem>;
using AlgorithmRegistry = Registry<Algorithm>;

}  // namespace trajbench
