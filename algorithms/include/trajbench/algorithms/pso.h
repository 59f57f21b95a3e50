#pragma once

#include <cstdint>
#include <memory>

#include "trajbench/core/algorithm.h"
#include "trajbench/core/options.h"

namespace trajbench {

// The paper's particle swarm (section 3.2), eqs. (8)-(9):
//   v_i <- alpha v_i + P_n[0, beta] x (q_G - q_i) + P_n[0, gamma] x (q_B - q_i),  q_i <- q_i + v_i
// with x the component-wise product and P_n[0, b] a vector of independent uniform draws on
// [0, b]. The swarm is split into G groups of consecutive particles (particle i is in group
// floor(i G / H)); q_G is the best point the particle's group has found, q_B the best the
// whole swarm has found (Kennedy & Eberhart's usual best-so-far form; eq. (9) has no
// personal-best term, so none is kept). Defaults: the paper's 2D case (section 4.1).
// Where the paper is silent:
// - particles start uniformly in the box with zero velocity;
// - each velocity component is clamped to +-(the box's width on that axis), and each position
//   to the box: a particle that would leave stops on the boundary.
// One run costs H (W + 1) evaluations.
struct PsoOptions {
  int population = 1000;  // H (particles): paper 4.1
  int iterations = 250;   // W (iterations): paper 4.1
  int groups = 2;         // G (groups of particles): paper 4.1
  double alpha = 0.7;     // inertia (-): paper eq. (9), after Diveev & Konstantinov
  double beta = 1.4;      // pull toward the group's best (-): paper eq. (9)
  double gamma = 1.4;     // pull toward the swarm's best (-): paper eq. (9)

  void Bind(OptionList& list) {
    list.Add("population", &population, "H: particles in the swarm", Rule::AtLeast(1));
    list.Add("iterations", &iterations, "W: iterations (each moves every particle)",
             Rule::AtLeast(1));
    list.Add("groups", &groups, "G: groups the swarm is split into", Rule::AtLeast(1));
    list.Add("alpha", &alpha, "inertia of the velocity, eq. (9)", Rule::Between(0, 2));
    list.Add("beta", &beta, "upper end of the pull toward the group's best, eq. (9)",
             Rule::Between(0, 10));
    list.Add("gamma", &gamma, "upper end of the pull toward the swarm's best, eq. (9)",
             Rule::Between(0, 10));
    list.AddCheck([this]() -> std::optional<std::string> {
      if (groups > population) {
        return "groups = " + std::to_string(groups) + ": must be <= population (" +
               std::to_string(population) + ")";
      }
      return {};
    });
  }
};

// The algorithm above with `options`, checked first by their rules (throws InputError naming
// the option: "pso.population = 0: ..."). The registry's "pso" entry builds the same.
std::unique_ptr<Algorithm> MakeParticleSwarm(const PsoOptions& options);

}  // namespace trajbench
