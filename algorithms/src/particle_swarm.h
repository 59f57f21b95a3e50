#pragma once

// Private to trajbench_algorithms (not installed): the class behind MakeParticleSwarm in
// trajbench/algorithms/pso.h, for its source and its tests. Users build it through the
// factory or the registry.

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "trajbench/algorithms/pso.h"

namespace trajbench {

class ParticleSwarm final : public IterativeAlgorithm {
 public:
  explicit ParticleSwarm(const PsoOptions& options);
  std::string_view name() const override { return "pso"; }
  std::optional<std::int64_t> EvaluationsPerRun(int dimension) const override;

 protected:
  void Initialize(SearchContext& context) override;
  bool Step(SearchContext& context, std::int64_t iteration) override;

 private:
  Eigen::Index FirstOf(Eigen::Index group) const;  // the group's first particle
  void UpdateBests();

  PsoOptions options_;
  Eigen::MatrixXd positions_;   // dimension x H
  Eigen::MatrixXd velocities_;  // dimension x H
  Eigen::VectorXd values_;      // H
  Eigen::MatrixXd group_best_;  // dimension x G
  Eigen::VectorXd group_best_values_;
  Eigen::VectorXd swarm_best_;  // dimension
  double swarm_best_value_ = 0;
};

}  // namespace trajbench
