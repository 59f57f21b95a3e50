#pragma once

// Private to trajbench_algorithms (not installed): the class behind MakeRandomSearch in
// trajbench/algorithms/random_search.h, for its source and its tests. Users build it through the
// factory or the registry.

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "trajbench/algorithms/random_search.h"

namespace trajbench {

class RandomSearch final : public IterativeAlgorithm {
 public:
  explicit RandomSearch(const RandomSearchOptions& options);
  std::string_view name() const override { return "random"; }

 protected:
  void Initialize(SearchContext& context) override;
  bool Step(SearchContext& context, std::int64_t iteration) override;

 private:
  RandomSearchOptions options_;
  Eigen::MatrixXd points_;
  Eigen::VectorXd values_;
};

}  // namespace trajbench
