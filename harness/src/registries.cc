#include "trajbench/harness/registries.h"

#include "trajbench/algorithms/register.h"
#include "trajbench/problems/register.h"

namespace trajbench {

const Registries& Registries::Builtin() {
  static const Registries registries = [] {
    Registries r;
    RegisterBuiltinProblems(r.problems);
    RegisterBuiltinAlgorithms(r.algorithms);
    return r;
  }();
  return registries;
}

}  // namespace trajbench
