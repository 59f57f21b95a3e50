// The full 3D reference solve of delta3d, run by hand (docs/references.md): too slow
// for the unit tests. Prints a progress line whenever a bound moves, then LB, UB, the relative
// gap, the time and the UB trajectory.
//   build/release/bench/trajbench_reference3d [TIME_LIMIT_S] [--threads T] [--x v1,...,v9]
//                                             [--options PROBLEM_OPTIONS_JSON]
//                                             [--geodesic-subdivision S] [--euclidean-hops K]
//                                             [--target-gap G] [--problem NAME]
//                                             [--debug-lb-path]
// --x starts the UB from a known feasible trajectory (e.g. an earlier run's), to study the LB;
// the last two set Reference3dSettings' geodesic_subdivision (0: no geodesic bound) and
// euclidean_hops; --target-gap sets the gap the branch and bound runs for (and aims 5 % below);
// --problem solves another 3D grid task (maze3d); --debug-lb-path prints the branch and bound's
// last box path (solve3d.h).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include "trajbench/core/error.h"
#include "trajbench/core/json.h"
#include "trajbench/core/parse.h"
#include "trajbench/problems/register.h"
#include "trajbench/reference/solve3d.h"

namespace {

constexpr const char* kUsage =
    "usage: trajbench_reference3d [TIME_LIMIT_S] [--threads T] [--x v1,...,v9]\n"
    "                             [--options PROBLEM_OPTIONS_JSON]\n"
    "                             [--geodesic-subdivision S] [--euclidean-hops K]\n"
    "                             [--target-gap G] [--problem NAME] [--debug-lb-path]\n"
    "  the certified-bracket solve of delta3d (or another 3D grid task): LB <= F'* <= UB, with "
    "progress on stderr\n";

double RealArgument(const std::string& name, const std::string& text) {
  const auto value = trajbench::ParseFiniteReal(text);
  if (!value) {
    throw trajbench::InputError(fmt::format("{} = \"{}\": must be a finite number", name, text));
  }
  return *value;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace trajbench;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      fmt::print("{}", kUsage);
      return 0;
    }
  }
  try {
    ReferenceOptions options;
    Reference3dSettings settings;
    nlohmann::json problem_options = nlohmann::json::object();
    std::string problem_name = "delta3d";
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      const auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw InputError(fmt::format("{}: needs a value", arg));
        return argv[++i];
      };
      if (arg == "--threads") {
        const std::string text = value();
        const auto threads = ParseInteger<int>(text);
        if (!threads || *threads < 1 || *threads > 1024) {  // trajbench's bound (kMaxThreads)
          throw InputError(
              fmt::format("--threads = \"{}\": must be an integer in [1, 1024]", text));
        }
        options.threads = *threads;
      } else if (arg == "--x") {
        ReferenceStart start{{}, "the trajectory given by --x"};
        for (const std::string& item : SplitListText(value()))
          start.x.push_back(RealArgument("--x", item));
        options.starts.push_back(std::move(start));
      } else if (arg == "--geodesic-subdivision" || arg == "--euclidean-hops" ||
                 arg == "--euclidean-subdivision") {
        const std::string text = value();
        const auto count = ParseInteger<int>(text);
        // sub-cells per cell side (0: no geodesic bound; memory grows with its cube) or hop
        // lengths tried
        const int most = arg == "--euclidean-hops" ? 256 : 8;
        if (!count || *count < 0 || *count > most) {
          throw InputError(
              fmt::format("{} = \"{}\": must be an integer in [0, {}]", arg, text, most));
        }
        (arg == "--geodesic-subdivision" ? settings.geodesic_subdivision
         : arg == "--euclidean-hops"     ? settings.euclidean_hops
                                         : settings.euclidean_subdivision) = *count;
      } else if (arg == "--target-gap") {
        const std::string text = value();
        const double gap = RealArgument("--target-gap", text);
        if (!(gap > 0.0 && gap < 1.0))
          throw InputError(fmt::format("--target-gap = \"{}\": must be in (0, 1)", text));
        settings.target_gap = gap;
        settings.aim_gap = 0.95 * gap;
      } else if (arg == "--problem") {
        problem_name = value();
      } else if (arg == "--debug-lb-path") {
        settings.debug = [](const std::string& text) { fmt::print(stderr, "{}", text); };
      } else if (arg == "--options") {
        problem_options = ParseJson(value(), "--options");
      } else if (arg.starts_with("-") && !ParseFiniteReal(arg)) {
        throw InputError(fmt::format(
            "unknown option '{}'; valid: TIME_LIMIT_S, --threads, --x, --options, "
            "--geodesic-subdivision, --euclidean-hops, --euclidean-subdivision, --target-gap, "
            "--problem, --debug-lb-path, --help",
            arg));
      } else {
        options.time_limit_seconds = RealArgument("TIME_LIMIT_S", arg);
        if (options.time_limit_seconds <= 0) {
          throw InputError(fmt::format("TIME_LIMIT_S = \"{}\": must be > 0", arg));
        }
      }
    }
    ProblemRegistry registry("problem");
    RegisterBuiltinProblems(registry);
    const auto problem = registry.Create(problem_name, problem_options);
    const auto* grid_task = dynamic_cast<const GridTrajectoryProblem<3>*>(problem.get());
    if (!grid_task)
      throw InputError(fmt::format("--problem {}: not a 3D grid trajectory task", problem_name));
    const auto& task = *grid_task;
    options.progress = [](const ReferenceBracket& b) {
      fmt::print(stderr, "{:8.1f} s  LB {:.4f}  UB {:.4f}  gap {:.4f}  {}\n", b.seconds,
                 b.lower_bound, b.upper_bound, b.relative_gap(), b.lower_method);
    };
    const ReferenceBracket b = SolveReference3d(task, options, settings);
    fmt::print("problem      {} {}\n", problem_name, problem_options.dump());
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
    fmt::print(stderr, "internal error: {}\n", e.what());
    return 70;
  }
}
