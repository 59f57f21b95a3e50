#pragma once

#include <array>
#include <string>
#include <string_view>

#include "trajbench/harness/spec.h"
#include "trajbench/results/trial_record.h"

namespace trajbench {

// The paper's three experiments (Rybak, Malyshev et al., OPTIMA 2022, section 4) are data:
// experiments/paper.json (the paper's scale) and experiments/paper-quick.json (the same
// structure at a few percent of the evaluations, for CI and the quick start), in the spec
// format of `trajbench run`, embedded in the library so that an installed trajbench needs no
// source tree. Both run delta2d, delta3d and maze2d, each with GA, GWO and PSO at the paper's
// parameters for that experiment (per_problem), and CRS2, ISRES and ESCH at the same
// evaluation budget (budget_from GA); 10 trials.
std::string_view PaperSpecText(bool quick);
// experiments/pagmo-peers.json: pagmo2's CMA-ES, DE and SaDE (labels CMA-ES, DE, SaDE) at
// pagmo's defaults, a spec of its own on delta2d.
std::string_view PagmoPeersSpecText();

// The paper's spec, read from PaperSpecText(quick); `peers` appends the algorithms of
// PagmoPeersSpecText() (they get the same budget through budget_from) and names the spec
// "<name>+peers".
ExperimentSpec PaperSpec(bool quick, bool peers = false);

// The paper's published figures, for comparison: one table per experiment, a column per
// algorithm (its label in the paper's spec) with the average criterion over 10 trials.
struct PaperColumn {
  const char* label;
  double average;
};
struct PaperTable {
  const char* problem;
  std::array<PaperColumn, 3> columns;
  const char* finding;  // the paper's conclusion for the experiment
};
inline constexpr PaperTable kPaperTable1{"delta2d",
                                         {{{"GA", 160.227}, {"GWO", 160.261}, {"PSO", 160.044}}},
                                         "PSO gives the best average"};
inline constexpr PaperTable kPaperTable2{"delta3d",
                                         {{{"GA", 143.679}, {"GWO", 144.272}, {"PSO", 144.000}}},
                                         "GA gives the best average"};

// Tables 1 and 2 in the paper's layout (trials x the paper's columns, with averages), the
// paper's averages beside ours, and the findings of all three experiments side by side (which
// algorithm wins where; how often each cleared every obstacle of the maze).
std::string FormatPaperComparison(const ResultFolder& folder);

}  // namespace trajbench
