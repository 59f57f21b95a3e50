// The conformance kit (trajbench/testing/conformance.h) over every algorithm that
// RegisterBuiltinAlgorithms registers, each also wrapped in staged refinement: registering an
// algorithm adds it here with no new test code. The table below gives some algorithms smaller
// populations so the suite stays fast, and says which checks cannot apply to which, and why;
// an algorithm without an entry runs every check with its defaults.
#include "trajbench/testing/conformance.h"

#include <map>
#include <string>

#include "trajbench/algorithms/register.h"

namespace trajbench {
namespace {

using conformance::Settings;

// Polynomial mutation, pagmo-sga's default: see the table.
Settings Pagmo(int population = 20) {
  Settings settings;
  settings.first_population = population;
  // pagmo's fitness interface returns a new std::vector per evaluation (and copies the
  // decision vector), which is pagmo's memory.
  settings.skip["AllocatesNothingInTheSteadyState"] =
      "pagmo allocates per evaluation (a std::vector per fitness)";
  return settings;
}
Settings With(Settings settings, std::string check, std::string reason,
              bool unstaged_only = false) {
  (unstaged_only ? settings.skip_unstaged : settings.skip)[check] = std::move(reason);
  return settings;
}

// A sampling-based planner plans on a trajectory task's planning view, which the suite's test
// functions do not have (it refuses them before any trial): the checks that run on them are
// made on delta2d for every planner in ompl_planners_test.cc (budget in segment checks, bounds,
// repeatability whatever the thread count and trial order, the best point's value). Its
// options' rules apply here as for any algorithm.
Settings Planner() {
  Settings settings;
  settings.staged = false;  // a planner searches the task's whole vertex box
  const std::string reason =
      "a sampling-based planner needs a planning view, which the test functions lack: checked "
      "on delta2d in ompl_planners_test.cc";
  for (const std::string& check : conformance::CheckNames()) {
    if (check != "RefusesOptionsOutOfRangeNamingThem") settings.skip[check] = reason;
  }
  return settings;
}

const std::map<std::string, Settings>& TuningTable() {
  const std::string nlopt_memory = "NLopt's own memory";
  static const std::map<std::string, Settings> table = {
      {"random",
       {.skip = {{"SolvesTheSphere", "random search is the floor: it would need ~1e14 samples"},
                 {"BeatsRandomSearchOnRastrigin", "the baseline itself"}}}},
      {"ga", {.options = {{"population", 50}, {"crossovers", 25}, {"generations", 250}}}},  // 12550
      {"pso", {.options = {{"population", 30}, {"iterations", 150}}}},                      // 4530
      {"gwo", {.options = {{"population", 20}, {"offspring", 20}, {"iterations", 250}}}},   // 5020
      // NLopt's algorithms are outside our control (CRS2 keeps its population in a tree).
      {"crs2", {.skip = {{"AllocatesNothingInTheSteadyState", nlopt_memory}}}},
      {"isres",
       {.options = {{"population", 20}},
        .skip = {{"AllocatesNothingInTheSteadyState", nlopt_memory}}}},
      // ESCH's Cauchy mutation spans the whole box, which stalls near 1e-4 on the full bounds;
      // a narrowed stage gets it there.
      {"esch",
       {.skip = {{"AllocatesNothingInTheSteadyState", nlopt_memory}},
        .skip_unstaged = {{"SolvesTheSphere", "reaches 1e-6 only with staged refinement"}}}},
      {"pagmo-cmaes", Pagmo()},
      {"pagmo-xnes", Pagmo()},
      {"pagmo-de", Pagmo()},
      {"pagmo-sade", Pagmo()},
      {"pagmo-de1220", Pagmo()},
      {"pagmo-pso", Pagmo()},
      {"pagmo-pso_gen", Pagmo()},
      {"pagmo-gwo", Pagmo()},
      // Polynomial mutation of 2 % of the genes with distribution index 1 (pagmo's defaults)
      // takes wide steps: the best stalls near 1e-4 in 30 000 evaluations, staged or not.
      {"pagmo-sga", With(Pagmo(), "SolvesTheSphere",
                         "pagmo's default sga (m 0.02, param_m 1) stalls near 1e-4")},
      {"pagmo-bee_colony", Pagmo()},
      // One gene redrawn uniformly in the whole box per generation: ~1e-5 on the full bounds;
      // a narrowed stage gets it to 1e-6.
      {"pagmo-sea", With(Pagmo(), "SolvesTheSphere", "reaches 1e-6 only with staged refinement",
                         /*unstaged_only=*/true)},
      // Each evolve() is one schedule from Ts = 10 with steps of the whole range: re-annealing
      // every 1200 evaluations keeps it near 1e-2.
      {"pagmo-simulated_annealing",
       With(Pagmo(1), "SolvesTheSphere",
            "each annealing schedule restarts hot (Ts 10, full-range steps): ~1e-2")},
      {"pagmo-ihs", Pagmo()},
      {"ompl-rrtstar", Planner()},
      {"ompl-informed-rrtstar", Planner()},
      {"ompl-bitstar", Planner()},
      {"ompl-prmstar", Planner()},
      {"ompl-lazyprmstar", Planner()},
      {"ompl-fmtstar", Planner()},
      {"ompl-rrtconnect", Planner()},
  };
  return table;
}

std::vector<conformance::Subject> BuiltinSubjects() {
  AlgorithmRegistry registry("algorithm");
  RegisterBuiltinAlgorithms(registry);
  return conformance::Subjects(registry, TuningTable());
}

TRAJBENCH_CONFORMANCE_SUITE(Builtin, BuiltinSubjects());

}  // namespace
}  // namespace trajbench
