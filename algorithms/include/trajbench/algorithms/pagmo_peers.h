#pragma once

#include "trajbench/core/registry.h"

namespace trajbench {

// Registers pagmo2's single-objective, box-constrained algorithms as `pagmo-NAME` (cmaes, xnes,
// de, sade, de1220, pso, pso_gen, gwo, sga, bee_colony, sea, simulated_annealing, ihs). Every
// evaluation goes through the run's Evaluator; pagmo runs until the budget is spent (or one of
// its own stopping rules fires), seeded from the run's Rng, in the trial's thread.
void RegisterPagmoPeers(AlgorithmRegistry& registry);

}  // namespace trajbench
