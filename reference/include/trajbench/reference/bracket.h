#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace trajbench {

class TrajectoryProblem;

// What a reference solver proves about a trajectory task: LB <= F'* <= UB.
//
// The upper bound is a real trajectory: `x` has exactly the task's n free vertices, its value
// is what Problem::Evaluate returns for it, and it is feasible by the task's own segment test.
// The lower bound is a value no feasible trajectory with n free vertices can beat; the
// argument is written in docs/references.md, for each method that computes it.
struct ReferenceBracket {
  double lower_bound = 0.0;  // certified LB of F' over feasible trajectories (+inf: none exists)
  double upper_bound = std::numeric_limits<double>::infinity();  // F'(x)
  std::vector<double> x;     // the UB trajectory's decision vector (n * m coordinates)
  bool certified = false;    // the LB's argument ran to completion (not cut by a time limit)
  std::string upper_method;  // how x was found, one line
  std::string lower_method;  // how the LB was proven, one line
  double seconds = 0.0;      // CPU time of the solve (clock.h), its threads together

  // (UB - LB) / UB; 0 when both are equal, +inf when no UB is known.
  double relative_gap() const;
};

// A feasible trajectory known beforehand (e.g. a trial's best point) and where it came from.
struct ReferenceStart {
  std::vector<double> x;  // the task's decision vector, n * m coordinates
  std::string origin;     // one line for upper_method, e.g. "trial 3 of de in DIR"
};

// A start's origin followed by what polished it (`how`, e.g. ", pattern-search polished"),
// unless it ends so already: a start polished by an earlier reference is not described twice.
std::string PolishedOrigin(const std::string& origin, const std::string& how);

struct ReferenceOptions {
  // CPU time (clock.h); past it the bounds so far, not certified.
  double time_limit_seconds = 600.0;
  int threads = 2;  // OpenMP threads the solver may use
  // Called now and then with the bounds so far (for a progress line); may be empty.
  std::function<void(const ReferenceBracket&)> progress;
  // Trajectories to start the UB from: each is re-evaluated by the task (an infeasible one is
  // dropped), offered as it is and polished like the solver's own candidates, so the UB is at
  // most the best of them.
  std::vector<ReferenceStart> starts;
};

}  // namespace trajbench
