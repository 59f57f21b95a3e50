#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include "trajbench/core/algorithm.h"
#include "trajbench/core/options.h"

namespace trajbench {

// The paper's grey wolf optimiser (section 3.3): Mirjalili, Mirjalili & Lewis (2014) with the
// modification of Diveev & Konstantinov (2018) that the paper cites. Each iteration t draws S
// new individuals: a wolf X picked uniformly from the pack moves toward the three leaders
// alpha, beta, delta (the pack's three best) by Mirjalili's update, per component
//   D_L = |C_L L - X|,  X_L = L - A_L D_L  (L = alpha, beta, delta),  X' = (X_a + X_b + X_d) / 3
// with A_L = 2 a r1 - a, C_L = 2 r2, r1 and r2 uniform on [0, 1) per component and per leader,
// and a = 2 (1 - t / W) falling linearly from 2 toward 0 (Mirjalili's schedule). Following
// Diveev & Konstantinov, X itself stays; the S new points are evaluated as one parallel batch
// and each replaces the pack's current worst when strictly better. The leaders are fixed for
// the iteration. Points are clamped to the box. Defaults: the paper's 2D case (section 4.1).
// One run costs H + S W evaluations.
struct GwoOptions {
  int population = 1000;  // H (wolves): paper 4.1
  int iterations = 250;   // W (iterations): paper 4.1
  int offspring = 1000;   // S (new individuals per iteration): paper 4.1

  void Bind(OptionList& list) {
    list.Add("population", &population, "H: wolves in the pack (at least the three leaders)",
             Rule::AtLeast(3));
    list.Add("iterations", &iterations, "W: iterations; a falls from 2 to 0 over them",
             Rule::AtLeast(1));
    list.Add("offspring", &offspring, "S: new individuals per iteration", Rule::AtLeast(1));
  }
};

// The algorithm above with `options`, checked first by their rules (throws InputError naming
// the option: "gwo.population = 0: ..."). The registry's "gwo" entry builds the same.
std::unique_ptr<Algorithm> MakeGreyWolf(const GwoOptions& options);

}  // namespace trajbench
