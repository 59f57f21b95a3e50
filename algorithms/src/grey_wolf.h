#pragma once

// Private to trajbench_algorithms (not installed): the class behind MakeGreyWolf in
// trajbench/algorithms/gwo.h, for its source and its tests. Users build it through the
// factory or the registry.

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "population.h"
#include "trajbench/algorithms/gwo.h"

namespace trajbench {

class GreyWolf final : public IterativeAlgorithm {
 public:
  explicit GreyWolf(const GwoOptions& options);
  std::string_view name() const override { return "gwo"; }
  std::optional<std::int64_t> EvaluationsPerRun(int dimension) const override;

 protected:
  void Initialize(SearchContext& context) override;
  bool Step(SearchContext& context, std::int64_t iteration) override;

 private:
  GwoOptions options_;
  Eigen::MatrixXd pack_;        // dimension x H
  Eigen::VectorXd values_;      // H
  Eigen::MatrixXd candidates_;  // dimension x S
  Eigen::VectorXd candidate_values_;
  std::array<Eigen::Index, 3> leaders_{};  // alpha, beta, delta
  detail::WorstTracker worst_;
};

}  // namespace trajbench
