#include "trajbench/harness/registries.h"

#include "trajbench/algorithms/external.h"
#include "trajbench/algorithms/register.h"
#include "trajbench/problems/register.h"

namespace trajbench {

const Registries& Registries::Builtin() {
  static const Registries registries = [] {
    Registries r;
    RegisterBuiltinProblems(r.problems);
    RegisterBuiltinAlgorithms(r.algorithms);
    RegisterExternalAlgorithm(r.algorithms);  // needs a client program: not in conformance
    return r;
  }();
  return registries;
}

}  // namespace trajbench
