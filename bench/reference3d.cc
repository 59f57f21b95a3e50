// The full 3D reference solve of delta3d (issue #10), for the lead to run by hand: too slow
// for the unit tests. Prints a progress line whenever a bound moves, then LB, UB, the relative
// gap, the time and the UB trajectory.
//   build/release/bench/trajbench_reference3d [TIME_LIMIT_S] [--threads T] [--x v1,...,v9]
//                                             [--options PROBLEM_OPTIONS_JSON]
//                                             [--geodesic-subdivision S] [--euclidean-hops K]
//                                             [--debug-lb-path]
// --x starts the UB from a known feasible trajectory (e.g. an earlier run's), to study the LB;
// the last two set Reference3dSettings' geodesic_subdivision (0: no geodesic bound) and
// euclidean_hops; --debug-lb-path prints the branch and bound's last box path (solve3d.h).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cstdlib>
#include <exception>
#include <sstream>
#include <string>

#include "trajbench/core/error.h"
#include "trajbench/problems/register.h"
#include "trajbench/reference/solve3d.h"

int main(int argc, char** argv) {
  using namespace trajbench;
  try {
    ReferenceOptions options;
    Reference3dSettings settings;
    nlohmann::json problem_options = nlohmann::json::object();
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      const auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw InputError(fmt::format("{}: needs a value", arg));
        return argv[++i];
      };
      if (arg == "--threads") {
        options.threads = std::stoi(value());
      } else if (arg == "--x") {
        std::stringstream items(value());
        for (std::string item; std::getline(items, item, ',');)
          settings.initial_x.push_back(std::stod(item));
      } else if (arg == "--geodesic-subdivision") {
        settings.geodesic_subdivision = std::stoi(value());
      } else if (arg == "--euclidean-hops") {
        settings.euclidean_hops = std::stoi(value());
      } else if (arg == "--debug-lb-path") {
        settings.debug = [](const std::string& text) { fmt::print(stderr, "{}", text); };
      } else if (arg == "--options") {
        problem_options = nlohmann::json::parse(value());
      } else {
        options.time_limit_seconds = std::stod(arg);
      }
    }
    ProblemRegistry registry("problem");
    RegisterBuiltinProblems(registry);
    const auto problem = registry.Create("delta3d", problem_options);
    const auto& task = dynamic_cast<const GridTrajectoryProblem<3>&>(*problem);
    options.progress = [](const ReferenceBracket& b) {
      fmt::print(stderr, "{:8.1f} s  LB {:.4f}  UB {:.4f}  gap {:.4f}  {}\n", b.seconds,
                 b.lower_bound, b.upper_bound, b.relative_gap(), b.lower_method);
    };
    const ReferenceBracket b = SolveReference3d(task, options, settings);
    fmt::print("problem      delta3d {}\n", problem_options.dump());
    fmt::print("lower bound  {:.6f}  ({})\n", b.lower_bound, b.lower_method);
    fmt::print("upper bound  {:.6f}  ({})\n", b.upper_bound, b.upper_method);
    fmt::print("gap          {:.6f}\n", b.relative_gap());
    fmt::print("certified    {}\n", b.certified ? "yes" : "no");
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
