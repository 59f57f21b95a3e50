#pragma once
// OMPL's sampling-based planners (libompl 1.5) as algorithms: ompl-rrtstar,
// ompl-informed-rrtstar, ompl-bitstar, ompl-prmstar, ompl-lazyprmstar, ompl-fmtstar and
// ompl-rrtconnect. They plan on a problem's planning view (core/planning_view.h) and refuse
// problems without one. docs/planners.md says how a trial runs: the budget in segment checks,
// the two answers (the path as found, its reduction to n free vertices) and the seeds.
// OMPL's and Boost's headers stay inside the library that implements this.

#include "trajbench/core/registry.h"

namespace trajbench {

void RegisterOmplPlanners(AlgorithmRegistry& registry);

}  // namespace trajbench
