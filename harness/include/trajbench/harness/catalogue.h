#pragma once

// The registries and the spec format as data: what `trajbench list ... --json` prints and the
// Python package's trajbench.problems() and algorithms() return, and what the reference pages
// (docs/reference/) are generated from.

#include <nlohmann/json.hpp>

#include "trajbench/harness/registries.h"

namespace trajbench {

// Every entry in registration order: [{"name", "description", "options": [{"name", "type",
// "default", "rule", "description"}]}]. "default" is the value the entry resolves the option
// to when none is given (typed JSON); for an option that has no usable default (the external
// algorithm's command), its text as `trajbench list` prints it.
nlohmann::json CatalogueJson(const ProblemRegistry& registry);
nlohmann::json CatalogueJson(const AlgorithmRegistry& registry);

// The spec file's objects (SpecObjects) and the fields a suite file adds (SuiteObjects):
// {"spec": [OBJECT...], "suite": [OBJECT...]}, OBJECT = {"path", "meaning", "fields":
// [{"name", "type", "rule", "default", "meaning"}]}.
nlohmann::json SpecFieldsJson();

}  // namespace trajbench
