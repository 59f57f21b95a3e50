// The full 3D reference solve of delta3d at its default options (issue #10), for the lead to
// run by hand: too slow for the unit tests. Prints a progress line per branch-and-bound round,
// then LB, UB, the relative gap, the time and the UB trajectory.
//   build/release/bench/trajbench_reference3d [TIME_LIMIT_S] [PROBLEM_OPTIONS_JSON]
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cstdlib>
#include <exception>
#include <string>

#include "trajbench/core/error.h"
#include "trajbench/problems/register.h"
#include "trajbench/reference/solve3d.h"

int main(int argc, char** argv) {
  using namespace trajbench;
  try {
    ReferenceOptions options;
    if (argc > 1) options.time_limit_seconds = std::stod(argv[1]);
    const nlohmann::json problem_options =
        argc > 2 ? nlohmann::json::parse(argv[2]) : nlohmann::json::object();
    ProblemRegistry registry("problem");
    RegisterBuiltinProblems(registry);
    const auto problem = registry.Create("delta3d", problem_options);
    const auto& task = dynamic_cast<const GridTrajectoryProblem<3>&>(*problem);
    options.progress = [](const ReferenceBracket& b) {
      fmt::print(stderr, "{:8.1f} s  LB {:.4f}  UB {:.4f}  gap {:.4f}\n", b.seconds, b.lower_bound,
                 b.upper_bound, b.relative_gap());
    };
    const ReferenceBracket b = SolveReference3d(task, options);
    fmt::print("problem      delta3d {}\n", problem_options.dump());
    fmt::print("lower bound  {:.6f}  ({})\n", b.lower_bound, b.lower_method);
    fmt::print("upper bound  {:.6f}  ({})\n", b.upper_bound, b.upper_method);
    fmt::print("gap          {:.6f}\n", b.relative_gap());
    fmt::print("certified    {}\n", b.certified ? "yes" : "no (time limit)");
    fmt::print("seconds      {:.1f}\n", b.seconds);
    fmt::print("x            {:.9f}\n", fmt::join(b.x, ","));
    fmt::print("Evaluate(x)  {:.6f}, feasible {}\n", task.Evaluate(b.x), task.IsFeasible(b.x));
    return 0;
  } catch (const InputError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
}
