#pragma once

#include <string>

#include "trajbench/core/algorithm.h"
#include "trajbench/core/options.h"
#include "trajbench/core/registry.h"

namespace trajbench {

// NLopt's derivative-free global optimisers, as baselines for the paper's three:
//   crs2   GN_CRS2_LM  controlled random search with local mutation (Kaelo & Ali 2006)
//   isres  GN_ISRES    improved stochastic ranking evolution strategy (Runarsson & Yao 2005)
//   esch   GN_ESCH     Santos's evolutionary strategy
// Budgets are equal by construction: every evaluation goes through the run's Evaluator and
// the wrapper stops NLopt (a forced stop) at the last one the budget allows, so CRS2's
// habit of overshooting maxeval never shows. NaN or infinite costs reach NLopt as +-1e100
// (the Evaluator still records NaN as +infinity). NLopt's random generator is per thread:
// the wrapper seeds it from the run's Rng in the calling thread right before optimize().
// The start point is the carried-over best when there is one, else a uniform point of the box
// (never the centre, where the test functions have their optimum).
struct NloptOptions {
  int population = 0;     // individuals; 0: NLopt's default (CRS2 10(n+1), ISRES 20(n+1), ESCH 40)
  double xtol_rel = 0.0;  // relative tolerance on x (-); 0: off, run the whole budget
  double ftol_rel = 0.0;  // relative tolerance on the cost (-); 0: off

  void Bind(OptionList& list) {
    list.Add("population", &population, "individuals (0: NLopt's default for the algorithm)",
             Rule::AtLeast(0));
    list.Add("xtol_rel", &xtol_rel, "stop when x moves less than this, relatively (0: off)",
             Rule::AtLeast(0));
    list.Add("ftol_rel", &ftol_rel,
             "stop when the cost improves less than this, relatively (0: off)", Rule::AtLeast(0));
  }
};

// Which NLopt algorithm; names as registered.
enum class NloptMethod { kCrs2, kIsres, kEsch };

std::unique_ptr<Algorithm> MakeNloptBaseline(NloptMethod method, const NloptOptions& options);

// Registers crs2, isres and esch.
void RegisterNloptBaselines(AlgorithmRegistry& registry);

}  // namespace trajbench
