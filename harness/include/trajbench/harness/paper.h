#pragma once

#include <string>

#include "trajbench/harness/spec.h"
#include "trajbench/results/trial_record.h"

namespace trajbench {

// The paper's three experiments (Rybak, Malyshev et al., OPTIMA 2022, section 4) as one spec:
// delta2d, delta3d and maze2d, each with GA, GWO and PSO at the paper's parameters for that
// experiment (H, W, S, p_m, G, alpha, beta, gamma; staged refinement with 4 stages, 2 for the
// maze, shrink 10^2), and CRS2, ISRES and ESCH at the same evaluation budget; 10 trials.
// `quick` keeps the structure at a reduced scale (smaller H, W and S; the same 10 trials) for CI
// and the quick start. `peers` adds pagmo2's CMA-ES, DE and SaDE (labels CMA-ES, DE, SaDE) at
// the same budget.
ExperimentSpec PaperSpec(bool quick, bool peers = false);

// The paper's published figures, for comparison.
struct PaperTable {
  const char* problem;
  double ga, gwo, pso;  // average criterion over 10 trials
  const char* finding;  // the paper's conclusion for the experiment
};
inline constexpr PaperTable kPaperTable1{"delta2d", 160.227, 160.261, 160.044,
                                         "PSO gives the best average"};
inline constexpr PaperTable kPaperTable2{"delta3d", 143.679, 144.272, 144.000,
                                         "GA gives the best average"};

// Tables 1 and 2 in the paper's layout (trials x GA, GWO, PSO, with averages), the paper's
// averages beside ours, and the findings of all three experiments side by side (which
// algorithm wins where; how often each cleared every obstacle of the maze).
std::string FormatPaperComparison(const ResultFolder& folder);

}  // namespace trajbench
