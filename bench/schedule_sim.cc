// The scale-out schedules simulated on a real result folder's trial times (docs/scale-out.md):
//   trajbench_schedule_sim DIR [--repeat R] [--scale-to FOLDER] [RANKS...]
// For each rank count N (default 8 64 512) the makespan of
//   - dynamic: `mpirun -np N trajbench run`: rank 0 hands trials out, longest expected first
//     (budget x dimension), to N - 1 workers as each finishes one (and, as "dynamic+1", to N
//     workers: rank 0 started as one more process);
//   - static: `run --shard K/N` for K = 0..N-1, the fixed assignment of harness/shard.h, each
//     shard on one rank; the slowest shard ends the job;
// against the lower bound max(longest trial, total / N). --repeat R takes the folder's trials R
// times over, as R instances (maze seeds) of the same tasks; --scale-to FOLDER scales them to
// FOLDER's budgets (below). The times are the trials'
// wall_seconds; messages and start-up are left out (docs/scale-out.md has the MPI overhead).

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <functional>
#include <map>
#include <queue>
#include <string>
#include <vector>

#include "trajbench/core/error.h"
#include "trajbench/core/parse.h"
#include "trajbench/harness/shard.h"
#include "trajbench/results/result_folder.h"

namespace {

struct Trial {
  double expected = 0;  // budget x dimension
  double seconds = 0;   // measured
};

double DynamicMakespan(const std::vector<Trial>& trials, int workers) {
  std::vector<std::size_t> order(trials.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return trials[a].expected > trials[b].expected;
  });
  std::priority_queue<double, std::vector<double>, std::greater<double>> free_at;
  for (int w = 0; w < workers; ++w) free_at.push(0.0);
  double makespan = 0;
  for (const std::size_t i : order) {
    const double start = free_at.top();
    free_at.pop();
    const double end = start + trials[i].seconds;
    makespan = std::max(makespan, end);
    free_at.push(end);
  }
  return makespan;
}

double StaticMakespan(const std::vector<Trial>& trials, int shards) {
  std::vector<double> expected;
  for (const Trial& t : trials) expected.push_back(t.expected);
  const std::vector<int> shard = trajbench::AssignShards(expected, shards);
  std::vector<double> load(static_cast<std::size_t>(shards), 0.0);
  for (std::size_t i = 0; i < trials.size(); ++i) {
    load[static_cast<std::size_t>(shard[i])] += trials[i].seconds;
  }
  return *std::max_element(load.begin(), load.end());
}

constexpr const char* kUsage =
    "usage: trajbench_schedule_sim RESULT_FOLDER [--repeat R] [--scale-to FOLDER] [RANKS...]\n"
    "  simulates the dynamic MPI scheduler and the static shards on the folder's trial times;\n"
    "  R >= 1 copies of the trials (default 1), RANKS each >= 2 (default 8 64 512)\n";

// A whole number in [min, 1000000] as given on the command line, or InputError naming it.
int CountArgument(const std::string& name, const std::string& text, int min) {
  const auto value = trajbench::ParseInteger<int>(text);
  if (!value || *value < min || *value > 1000000) {
    throw trajbench::InputError(
        fmt::format("{} = \"{}\": must be an integer in [{}, 1000000]", name, text, min));
  }
  return *value;
}

int Simulate(int argc, char** argv) {
  int repeat = 1;
  std::string scale_to;
  std::vector<int> ranks;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw trajbench::InputError(fmt::format("{} needs a value", arg));
      return argv[++i];
    };
    if (arg == "--repeat") {
      repeat = CountArgument("--repeat", value(), 1);
    } else if (arg == "--scale-to") {
      scale_to = value();
    } else if (arg.starts_with("-") && !trajbench::ParseInteger<int>(arg)) {
      throw trajbench::InputError(
          fmt::format("unknown option '{}'; valid: --repeat R, --scale-to FOLDER, --help", arg));
    } else {
      ranks.push_back(CountArgument("rank count", arg, 2));
    }
  }
  if (ranks.empty()) ranks = {8, 64, 512};
  const trajbench::ResultFolder folder = trajbench::LoadResultFolder(argv[1]);
  std::map<std::string, double> cost_of;  // per problem label: budget x dimension
  for (std::size_t p = 0; p < folder.info.problems.size(); ++p) {
    const auto& label = folder.info.problems[p];
    cost_of[label] =
        static_cast<double>(folder.info.budgets[p]) * folder.info.problem_info.at(label).dimension;
  }
  // --scale-to OTHER: each trial's time x OTHER's budget / this folder's, per problem: the
  // times of a larger run of the same tasks (the full reproduction from the quick one),
  // estimated as linear in the budget.
  std::map<std::string, double> scale;
  for (std::size_t p = 0; p < folder.info.problems.size(); ++p) scale[folder.info.problems[p]] = 1;
  if (!scale_to.empty()) {
    const trajbench::ResultFolder other = trajbench::LoadResultFolder(scale_to);
    for (std::size_t p = 0; p < other.info.problems.size(); ++p) {
      const auto& label = other.info.problems[p];
      const auto mine = std::find(folder.info.problems.begin(), folder.info.problems.end(), label);
      if (mine == folder.info.problems.end()) continue;
      const auto index = static_cast<std::size_t>(mine - folder.info.problems.begin());
      scale[label] = static_cast<double>(other.info.budgets[p]) /
                     static_cast<double>(folder.info.budgets[index]);
      cost_of[label] *= scale[label];
    }
  }
  std::vector<Trial> trials;
  double total = 0, longest = 0;
  for (int r = 0; r < repeat; ++r) {
    for (const auto& problem : folder.problems) {
      for (const auto& algorithm : folder.algorithms) {
        for (const auto* record : folder.TrialsOf(problem, algorithm)) {
          const double seconds = record->result.wall_seconds * scale.at(problem);
          trials.push_back({cost_of.at(problem), seconds});
          total += seconds;
          longest = std::max(longest, seconds);
        }
      }
    }
  }
  fmt::print("{}: {} trials x {} = {}, {:.1f} s in all, longest {:.3f} s\n", argv[1],
             folder.trials.size(), repeat, trials.size(), total, longest);
  // "dynamic+1": N workers, rank 0 an extra process on a worker's core (mpirun -np N+1
  // --oversubscribe; it sleeps between 20 us polls).
  fmt::print("{:>6} {:>10} {:>12} {:>8} {:>12} {:>8} {:>12} {:>8}\n", "ranks", "bound s",
             "dynamic s", "eff", "dynamic+1 s", "eff", "static s", "eff");
  for (const int n : ranks) {
    const double bound = std::max(longest, total / n);
    const double dynamic = DynamicMakespan(trials, n - 1);
    const double extra = DynamicMakespan(trials, n);
    const double fixed = StaticMakespan(trials, n);
    fmt::print("{:>6} {:>10.2f} {:>12.2f} {:>7.1f}% {:>12.2f} {:>7.1f}% {:>12.2f} {:>7.1f}%\n", n,
               bound, dynamic, 100 * bound / dynamic, extra, 100 * bound / extra, fixed,
               100 * bound / fixed);
  }
  return 0;
}

}  // namespace

// Exit codes as trajbench's: 0 done, 2 bad input, 3 a folder that cannot be read, 70 a bug.
int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      fmt::print("{}", kUsage);
      return 0;
    }
  }
  if (argc < 2) {
    fmt::print(stderr, "{}", kUsage);
    return 2;
  }
  try {
    return Simulate(argc, argv);
  } catch (const trajbench::InputError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  } catch (const trajbench::IoError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    fmt::print(stderr, "internal error: {}\n", e.what());
    return 70;
  }
}
