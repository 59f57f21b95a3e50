#include "trajbench/algorithms/register.h"

#include "trajbench/algorithms/ga.h"
#include "trajbench/algorithms/gwo.h"
#include "trajbench/algorithms/nlopt_baselines.h"
#include "trajbench/algorithms/pagmo_peers.h"
#include "trajbench/algorithms/pso.h"
#include "trajbench/algorithms/random_search.h"

namespace trajbench {

void RegisterBuiltinAlgorithms(AlgorithmRegistry& registry) {
  registry.Add(MakeEntry<Algorithm, RandomSearchOptions>(
      "random", "uniform random sampling of the box (the baseline to beat)",
      [](const RandomSearchOptions& options) { return MakeRandomSearch(options); }));
  registry.Add(MakeEntry<Algorithm, GaOptions>(
      "ga", "genetic algorithm, Gray-coded, steady-state replacement (paper 3.1)",
      [](const GaOptions& options) { return MakeGeneticAlgorithm(options); }));
  registry.Add(MakeEntry<Algorithm, PsoOptions>(
      "pso", "particle swarm in G groups, eqs. (8)-(9) (paper 3.2)",
      [](const PsoOptions& options) { return MakeParticleSwarm(options); }));
  registry.Add(MakeEntry<Algorithm, GwoOptions>(
      "gwo", "grey wolf optimiser, Diveev & Konstantinov's steady-state form (paper 3.3)",
      [](const GwoOptions& options) { return MakeGreyWolf(options); }));
  RegisterNloptBaselines(registry);
  RegisterPagmoPeers(registry);
}

}  // namespace trajbench
