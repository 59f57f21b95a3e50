#pragma once

#include <cstdint>
#include <memory>

#include "trajbench/core/algorithm.h"
#include "trajbench/core/options.h"

namespace trajbench {

// The paper's GA (section 3.1, after Diveev & Konstantinov 2017). Defaults: the paper's 2D
// case (section 4.1). Where the paper is silent, the choices are:
// - encoding: each parameter is a Gray-code integer of `bits` bits, i.e. g = 2^bits levels
//   spread evenly over the parameter's range, ends included;
// - parents: each picked by a tournament of `tournament` individuals drawn uniformly (with
//   replacement). Diveev & Konstantinov draw parents at random and accept a pair with a
//   probability from the best-to-parent cost ratio, which needs positive costs; a tournament
//   gives the same pull toward good parents for costs of any sign;
// - crossover: one point, uniform over the whole chromosome (all parameters' bits end to end),
//   the two offspring exchanging the tails;
// - mutation: with probability p_m an offspring has one uniformly chosen bit inverted (p_m is
//   per offspring, not per bit: 0.7 per bit would destroy every chromosome);
// - replacement: the 2S offspring of a generation are evaluated as one parallel batch (the
//   paper's Fig. 3), then offered in order, each replacing the current worst individual when
//   strictly better. Offspring do not become parents before the next generation.
// One run costs H + 2 S W evaluations.
struct GaOptions {
  int population = 1000;  // H (individuals): paper 4.1
  int generations = 250;  // W (generations): paper 4.1
  int crossovers = 500;   // S (crossovers per generation, two offspring each): paper 4.1
  int bits = 25;          // log2 g (bits per parameter): g = 2^25 values, paper 4.1
  double mutation = 0.7;  // p_m (probability per offspring): paper 4.1
  int tournament = 2;     // parents per tournament (individuals); 1 = uniformly at random

  void Bind(OptionList& list) {
    list.Add("population", &population, "H: individuals in the population", Rule::AtLeast(2));
    list.Add("generations", &generations, "W: generations", Rule::AtLeast(1));
    list.Add("crossovers", &crossovers, "S: crossovers per generation, two offspring each",
             Rule::AtLeast(1));
    list.Add("bits", &bits, "log2 g: Gray-code bits per parameter (g = 2^bits values)",
             Rule::Between(1, 52));
    list.Add("mutation", &mutation, "p_m: probability that an offspring has one bit inverted",
             Rule::Between(0, 1));
    list.Add("tournament", &tournament,
             "individuals per parent tournament (1: parents uniformly at random)",
             Rule::Between(1, 1000));
  }
};

// The algorithm above with `options`, checked first by their rules (throws InputError naming
// the option: "ga.population = 0: ..."). The registry's "ga" entry builds the same.
std::unique_ptr<Algorithm> MakeGeneticAlgorithm(const GaOptions& options);

}  // namespace trajbench
