#pragma once

// The conformance suite that every built-in algorithm passes, for your own algorithms too
// (target trajbench::testing, GoogleTest). In a test source of your own:
//
//   #include "trajbench/testing/conformance.h"
//   TRAJBENCH_CONFORMANCE_SUITE(Mine, trajbench::conformance::Subjects(MyRegistry()));
//
// and link it with trajbench::testing and GTest::gtest_main. Each registered algorithm runs
// every check alone and inside staged refinement; Settings give it smaller populations or skip
// a check that cannot apply, by name (kCheckNames), with the reason printed.

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "trajbench/core/algorithm.h"
#include "trajbench/core/registry.h"

namespace trajbench::conformance {

// The checks, as the test names show them:
//   NeverExceedsTheBudget, EvaluatesOnlyInsideTheBounds,
//   IsReproducibleForASeedWhateverTheThreadCount, AnotherSeedGivesAnotherTrace,
//   ReportsTheValueOfItsBestPoint, SolvesTheSphere (within 1e-6 of the 6-D sphere's optimum in
//   30 000 evaluations), BeatsRandomSearchOnRastrigin (median of 11 seeds, 6-D, 5000
//   evaluations), RefusesOptionsOutOfRangeNamingThem, AllocatesNothingInTheSteadyState.
const std::vector<std::string>& CheckNames();

// How the suite runs one algorithm.
struct Settings {
  // Options for every run of the suite (JSON object), e.g. populations small enough for runs of
  // a few thousand evaluations to go through many generations.
  nlohmann::json options = nlohmann::json::object();
  // Checks that cannot apply, by name, and why (printed as the skip message).
  std::map<std::string, std::string> skip;
  // Checks that apply only inside staged refinement: skipped when the algorithm runs alone.
  std::map<std::string, std::string> skip_unstaged;
  // Evaluations the algorithm spends before its first generation when it cannot do with fewer
  // (a pagmo population): a budget below it must fail the run with "population = N is larger
  // than the budget" and no evaluation.
  int first_population = 0;
  // Also run every check with the algorithm inside staged refinement (StagedOptions{}).
  bool staged = true;
};

// One entry of the suite: a registered algorithm, alone or inside staged refinement.
struct Subject {
  RegistryEntry<Algorithm> entry;
  Settings settings;
  bool staged = false;
  std::string error;  // a bad Settings (an unknown check name); every check then fails with it

  // The test's name: letters, digits and '_' ("pagmo-de" staged is "staged_pagmo_de").
  std::string Label() const;
  std::unique_ptr<Algorithm> Create() const;
};
void PrintTo(const Subject& subject, std::ostream* out);
std::string TestName(const ::testing::TestParamInfo<Subject>& info);

// Every algorithm of `registry`, with its Settings from `settings` by name (defaults for the
// others), alone and staged.
std::vector<Subject> Subjects(const AlgorithmRegistry& registry,
                              const std::map<std::string, Settings>& settings = {});
// One algorithm, from its registry entry (MakeEntry<Algorithm, Options>(...)).
std::vector<Subject> Subjects(const RegistryEntry<Algorithm>& entry, const Settings& settings = {});

// The heap allocations `action` makes (malloc is counted, so operator new and Eigen's buffers
// too), where this build can count them: not under AddressSanitizer or ThreadSanitizer, whose
// runtimes own malloc. One counter for the suite and for any test of "allocates nothing".
std::optional<long> CountAllocations(const std::function<void()>& action);

class Conformance : public ::testing::TestWithParam<Subject> {
 protected:
  void SetUp() override;
  const Subject& subject() const { return GetParam(); }
  // Why the subject's Settings skip `check` (the current test's name), if they do.
  std::optional<std::string> SkipReason() const;
  RunResult RunOn(const Problem& problem, std::int64_t budget, std::uint64_t seed,
                  int threads = 1) const;
};

}  // namespace trajbench::conformance

// Instantiates every check over `subjects` (a std::vector<Subject>) as
// SUITE/Conformance.CHECK/LABEL. GoogleTest pastes the fixture's name into identifiers, so it
// is brought in unqualified.
#define TRAJBENCH_CONFORMANCE_SUITE(suite, subjects)                          \
  using ::trajbench::conformance::Conformance;                                \
  INSTANTIATE_TEST_SUITE_P(suite, Conformance, ::testing::ValuesIn(subjects), \
                           ::trajbench::conformance::TestName)
