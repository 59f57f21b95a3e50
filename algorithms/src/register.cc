#include "trajbench/algorithms/register.h"

#include "trajbench/algorithms/random_search.h"

namespace trajbench {

void RegisterBuiltinAlgorithms(AlgorithmRegistry& registry) {
  registry.Add(MakeEntry<Algorithm, RandomSearchOptions>(
      "random", "uniform random sampling of the box (the baseline to beat)",
      [](const RandomSearchOptions& options) { return std::make_unique<RandomSearch>(options); }));
}

}  // namespace trajbench
