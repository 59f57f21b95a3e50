#include "trajbench/algorithms/register.h"

#include "trajbench/algorithms/ga.h"
#include "trajbench/algorithms/gwo.h"
#include "trajbench/algorithms/nlopt_baselines.h"
#include "trajbench/algorithms/ompl_planners.h"
#include "trajbench/algorithms/pagmo_peers.h"
#include "trajbench/algorithms/pso.h"
#include "trajbench/algorithms/random_search.h"

namespace trajbench {

namespace {

// An in-house algorithm, its options type read off its factory's argument.
template <typename Options>
void Add(AlgorithmRegistry& registry, std::string name, std::string description,
         std::unique_ptr<Algorithm> (*make)(const Options&)) {
  registry.Add(MakeEntry<Algorithm, Options>(std::move(name), std::move(description), make));
}

}  // namespace

void RegisterBuiltinAlgorithms(AlgorithmRegistry& registry) {
  Add(registry, "random", "uniform random sampling of the box (the baseline to beat)",
      MakeRandomSearch);
  Add(registry, "ga", "genetic algorithm, Gray-coded, steady-state replacement (paper 3.1)",
      MakeGeneticAlgorithm);
  Add(registry, "pso", "particle swarm in G groups, eqs. (8)-(9) (paper 3.2)", MakeParticleSwarm);
  Add(registry, "gwo", "grey wolf optimiser, Diveev & Konstantinov's steady-state form (paper 3.3)",
      MakeGreyWolf);
  RegisterNloptBaselines(registry);
  RegisterPagmoPeers(registry);
  RegisterOmplPlanners(registry);
}

}  // namespace trajbench
