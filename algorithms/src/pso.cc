#include <algorithm>
#include <limits>

#include "particle_swarm.h"
#include "population.h"

namespace trajbench {

ParticleSwarm::ParticleSwarm(const PsoOptions& options)
    : IterativeAlgorithm(options.iterations), options_(options) {}

std::optional<std::int64_t> ParticleSwarm::EvaluationsPerRun(int /*dimension*/) const {
  return std::int64_t{options_.population} * (std::int64_t{options_.iterations} + 1);
}

// Particle p is in group floor(p G / H), so group g starts at the first p with p G >= g H.
// Loops walk the groups' ranges in particle order rather than divide per particle.
Eigen::Index ParticleSwarm::FirstOf(Eigen::Index group) const {
  return (group * positions_.cols() + options_.groups - 1) / options_.groups;
}

void ParticleSwarm::Initialize(SearchContext& context) {
  const Eigen::Index dimension = context.bounds.dimension();
  const Eigen::Index size = options_.population;
  positions_.resize(dimension, size);
  velocities_.setZero(dimension, size);
  values_.resize(size);
  group_best_.resize(dimension, options_.groups);
  group_best_values_.setConstant(options_.groups, std::numeric_limits<double>::infinity());
  swarm_best_.resize(dimension);
  swarm_best_value_ = std::numeric_limits<double>::infinity();

  detail::SampleUniform(context.bounds, context.rng, positions_);
  if (!context.start_point.empty()) {
    positions_.col(0) = Eigen::Map<const Eigen::VectorXd>(context.start_point.data(), dimension);
  }
  // Every group gets a best before the first move, even if the budget ends mid-batch.
  swarm_best_ = positions_.col(0);
  for (Eigen::Index g = 0; g < options_.groups; ++g) {
    group_best_.col(g) = positions_.col(g * size / options_.groups);
  }
  context.evaluator.EvaluateBatch(positions_, values_);
  UpdateBests();
}

void ParticleSwarm::UpdateBests() {
  // In particle order, after the parallel batch: the result does not depend on threads.
  for (Eigen::Index group = 0; group < options_.groups; ++group) {
    const Eigen::Index end = FirstOf(group + 1);
    for (Eigen::Index i = FirstOf(group); i < end; ++i) {
      if (values_[i] < group_best_values_[group]) {
        group_best_values_[group] = values_[i];
        group_best_.col(group) = positions_.col(i);
      }
      if (values_[i] < swarm_best_value_) {
        swarm_best_value_ = values_[i];
        swarm_best_ = positions_.col(i);
      }
    }
  }
}

bool ParticleSwarm::Step(SearchContext& context, std::int64_t /*iteration*/) {
  const Bounds& box = context.bounds;
  // A copy of the engine for the loop, written back after it: the same draws in the same
  // order, but a local object's state can stay in registers rather than go through memory
  // at every draw (the stores into the swarm's matrices might alias context.rng's).
  Rng rng = context.rng;
  // Uniform(0, b) is 0 + b r: for b >= 0 (validated) b r >= +0, so adding 0 changes nothing
  // but the sign of a zero, which (b + 0) r also makes +0. One addition less per draw.
  const double alpha = options_.alpha, beta = options_.beta + 0.0, gamma = options_.gamma + 0.0;
  const Eigen::Index dimension = positions_.rows();
  for (Eigen::Index group = 0; group < options_.groups; ++group) {
    const double* group_best = group_best_.col(group).data();
    const Eigen::Index end = FirstOf(group + 1);
    for (Eigen::Index p = FirstOf(group); p < end; ++p) {
      double* position = positions_.col(p).data();
      double* velocity = velocities_.col(p).data();
      for (Eigen::Index i = 0; i < dimension; ++i) {
        const double width = box.upper[i] - box.lower[i];
        const double q = position[i];
        // Eq. (9), then (8).
        double v = alpha * velocity[i] + beta * rng.Uniform() * (group_best[i] - q) +
                   gamma * rng.Uniform() * (swarm_best_[i] - q);
        v = std::clamp(v, -width, width);
        velocity[i] = v;
        position[i] = std::clamp(q + v, box.lower[i], box.upper[i]);
      }
    }
  }
  context.rng = rng;
  context.evaluator.EvaluateBatch(positions_, values_);
  UpdateBests();
  return true;
}

std::unique_ptr<Algorithm> MakeParticleSwarm(const PsoOptions& options) {
  ValidateOptions("pso", options);
  return std::make_unique<ParticleSwarm>(options);
}

}  // namespace trajbench
