#include "trajbench/algorithms/pso.h"

#include <algorithm>
#include <limits>

#include "population.h"

namespace trajbench {
namespace {

// The swarm between iterations: positions, velocities and values, each group's best and the
// swarm's best.
struct ParticleSwarm {
  Eigen::MatrixXd positions;   // dimension x H
  Eigen::MatrixXd velocities;  // dimension x H
  Eigen::VectorXd values;      // H
  Eigen::MatrixXd group_best;  // dimension x G
  Eigen::VectorXd group_best_values;
  Eigen::VectorXd swarm_best;  // dimension
  double swarm_best_value = 0;
  Eigen::Index groups = 0;  // G

  void Initialize(const PsoOptions& options, SearchContext& context) {
    const Eigen::Index dimension = context.bounds.dimension();
    const Eigen::Index size = options.population;
    groups = options.groups;
    positions.resize(dimension, size);
    velocities.setZero(dimension, size);
    values.resize(size);
    group_best.resize(dimension, groups);
    group_best_values.setConstant(groups, std::numeric_limits<double>::infinity());
    swarm_best.resize(dimension);
    swarm_best_value = std::numeric_limits<double>::infinity();

    detail::SampleUniform(context.bounds, context.rng, positions);
    if (!context.start_point.empty()) {
      positions.col(0) = Eigen::Map<const Eigen::VectorXd>(context.start_point.data(), dimension);
    }
    // Every group gets a best before the first move, even if the budget ends mid-batch.
    swarm_best = positions.col(0);
    for (Eigen::Index g = 0; g < groups; ++g) group_best.col(g) = positions.col(g * size / groups);
    context.evaluator.EvaluateBatch(positions, values);
    UpdateBests();
  }

  // Not inlined into InHouseAlgorithm::Step: there GCC 12 keeps the engine's state on the
  // stack in the loop below (+22 % instructions on run:pso-sphere).
  [[gnu::noinline]] bool Step(const PsoOptions& options, SearchContext& context,
                              std::int64_t /*iteration*/) {
    const Bounds& box = context.bounds;
    // A copy of the engine for the loop, written back after it: the same draws in the same
    // order, but a local object's state can stay in registers rather than go through memory
    // at every draw (the stores into the swarm's matrices might alias context.rng's).
    Rng rng = context.rng;
    const double alpha = options.alpha, beta = options.beta, gamma = options.gamma;
    const Eigen::Index dimension = positions.rows();
    for (Eigen::Index group = 0; group < groups; ++group) {
      const double* best = group_best.col(group).data();
      const Eigen::Index end = FirstOf(group + 1);
      for (Eigen::Index p = FirstOf(group); p < end; ++p) {
        double* position = positions.col(p).data();
        double* velocity = velocities.col(p).data();
        for (Eigen::Index i = 0; i < dimension; ++i) {
          const double width = box.upper[i] - box.lower[i];
          const double q = position[i];
          // Eq. (9), then (8).
          double v = alpha * velocity[i] + rng.Uniform(0, beta) * (best[i] - q) +
                     rng.Uniform(0, gamma) * (swarm_best[i] - q);
          v = std::clamp(v, -width, width);
          velocity[i] = v;
          position[i] = std::clamp(q + v, box.lower[i], box.upper[i]);
        }
      }
    }
    context.rng = rng;
    context.evaluator.EvaluateBatch(positions, values);
    UpdateBests();
    return true;
  }

  // Particle p is in group floor(p G / H), so group g starts at the first p with p G >= g H.
  // Loops walk the groups' ranges in particle order rather than divide per particle.
  Eigen::Index FirstOf(Eigen::Index group) const {
    return (group * positions.cols() + groups - 1) / groups;
  }

  void UpdateBests() {
    // In particle order, after the parallel batch: the result does not depend on threads.
    for (Eigen::Index group = 0; group < groups; ++group) {
      const Eigen::Index end = FirstOf(group + 1);
      for (Eigen::Index i = FirstOf(group); i < end; ++i) {
        if (values[i] < group_best_values[group]) {
          group_best_values[group] = values[i];
          group_best.col(group) = positions.col(i);
        }
        if (values[i] < swarm_best_value) {
          swarm_best_value = values[i];
          swarm_best = positions.col(i);
        }
      }
    }
  }
};

}  // namespace

std::unique_ptr<Algorithm> MakeParticleSwarm(const PsoOptions& options) {
  return detail::MakeInHouse<ParticleSwarm>(
      "pso", options, options.iterations,
      std::int64_t{options.population} * (std::int64_t{options.iterations} + 1));
}

}  // namespace trajbench
