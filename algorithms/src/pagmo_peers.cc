#include "trajbench/algorithms/pagmo_peers.h"

#include "pagmo_bridge.h"

namespace trajbench {

void RegisterPagmoPeers(AlgorithmRegistry& registry) {
  detail::RegisterPagmoEvolutionStrategies(registry);
  detail::RegisterPagmoDifferentialEvolution(registry);
  detail::RegisterPagmoSwarms(registry);
  detail::RegisterPagmoGenetic(registry);
  detail::RegisterPagmoLocal(registry);
}

}  // namespace trajbench
