// The conformance suite that every built-in algorithm passes, over es11 (alone and staged).
#include "es11.h"

#include "trajbench/testing/conformance.h"

namespace {

std::vector<trajbench::conformance::Subject> MySubjects() {
  trajbench::Registries registries;  // only mine
  my::RegisterMyAlgorithms(registries);
  return trajbench::conformance::Subjects(registries.algorithms);
}

TRAJBENCH_CONFORMANCE_SUITE(Mine, MySubjects());

}  // namespace
