// A fixed, deterministic workload for the instruction-count gate (scripts/instruction_gate.sh):
// each section is a set amount of work, run one per invocation so that callgrind can count the
// instructions of that section alone (--toggle-collect=trajbench_measured_section).
// Under `valgrind --instr-atstart=no` the set-up runs uninstrumented (building a task's cell
// sets is most of the run time and is not measured): the program switches callgrind's
// instrumentation on just before the section and off after it.
//
//   trajbench_workload --list        the sections, one per line
//   trajbench_workload --compiler    the compiler that built it (counts depend on it)
//   trajbench_workload SECTION       runs it; prints the section and a checksum of its results
//
// Instruction counts do not depend on the machine's load, so unlike wall-clock timings they
// can gate CI without flaking. Everything a section needs (registries, problem, candidates,
// algorithm) is built before the measured function, so only the work itself is counted.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>  // from Debian's valgrind package
#define TRAJBENCH_CALLGRIND_START() CALLGRIND_START_INSTRUMENTATION
#define TRAJBENCH_CALLGRIND_STOP() CALLGRIND_STOP_INSTRUMENTATION
#else
#define TRAJBENCH_CALLGRIND_START() ((void)0)
#define TRAJBENCH_CALLGRIND_STOP() ((void)0)
#endif
#include <string>
#include <vector>

#include "trajbench/core/rng.h"
#include "trajbench/harness/registries.h"
#include "trajbench/problems/committed_reference.h"
#include "trajbench/problems/trajectory_problem.h"

namespace {

using trajbench::Algorithm;
using trajbench::Problem;
using trajbench::Registries;
using trajbench::Rng;

struct Section {
  std::string name;
  std::string problem;
  nlohmann::json problem_options;
  // Evaluation sections: `count` evaluations over `candidates` fixed points. Run sections
  // (algorithm set): one run of the algorithm with these options.
  std::string algorithm;
  nlohmann::json algorithm_options;
  int count = 0;
  int candidates = 64;
  // Evaluation sections: candidates around the task's committed reference trajectory (its
  // UB point plus N(0, 1 % of the range) noise, as good candidates late in a run) instead of
  // uniform in the box.
  bool near_reference = false;
};

// Sizes aim at 15 to 120 million instructions a section: a few seconds under callgrind,
// large enough that start-up noise is nothing. Runs use 6-D Rastrigin so that they measure the
// algorithm's own work (selection, moves, random draws, bookkeeping), which the evaluation
// sections do not.
std::vector<Section> Sections() {
  const nlohmann::json rastrigin6 = {{"dimension", 6}};
  const nlohmann::json defaults = nlohmann::json::object();
  const nlohmann::json coarse = {{"cell_mm", 20}, {"resolution", 2}, {"threads", 1}};
  // The paper's H = 1000 and per-generation sizes, 10 generations.
  const nlohmann::json paper_ga = {{"population", 1000}, {"generations", 10}, {"crossovers", 500}};
  const nlohmann::json paper_pso = {{"population", 1000}, {"iterations", 10}};
  const nlohmann::json paper_gwo = {{"population", 1000}, {"iterations", 10}, {"offspring", 1000}};
  return {
      // The paper's tasks on uniform candidates of the box (mostly infeasible, as in an
      // algorithm's first generations). Cells of 20 mm and 2 deg instead of 10 mm and 1 deg:
      // the same cost code on sets 8 times quicker to build, which valgrind would otherwise
      // spend most of a minute per task on.
      {"eval:delta2d", "delta2d", coarse, "", {}, 20000},
      {"eval:delta3d", "delta3d", coarse, "", {}, 10000},
      {"eval:maze2d", "maze2d", defaults, "", {}, 10000},
      // The maze's good candidates, where most segments are inside: their bounding box of
      // cells holds no obstacle for about two in three, which ClearanceGrid::BoxInside accepts
      // without a walk.
      {"eval:maze2d-near", "maze2d", defaults, "", {}, 10000, 64, true},
      // delta2d's good candidates, which run along the workspace's curved edge: most of their
      // segments are decided by rows (detail/segment_rows.h), the rest walk.
      {"eval:delta2d-near", "delta2d", defaults, "", {}, 10000, 64, true},
      {"eval:sphere", "sphere", rastrigin6, "", {}, 500000},
      {"eval:rastrigin", "rastrigin", rastrigin6, "", {}, 100000},
      {"run:ga",
       "rastrigin",
       rastrigin6,
       "ga",
       {{"population", 200}, {"generations", 50}, {"crossovers", 100}}},
      {"run:pso", "rastrigin", rastrigin6, "pso", {{"population", 200}, {"iterations", 50}}},
      {"run:gwo",
       "rastrigin",
       rastrigin6,
       "gwo",
       {{"population", 200}, {"iterations", 50}, {"offspring", 200}}},
      // BM_AlgorithmOnSphere's runs (the paper's H = 1000 and per-generation sizes on the 6-D
      // sphere, whose cost is a few instructions): the framework's overhead per evaluation,
      // heavy on the steady-state replacement of the GA and GWO.
      {"run:ga-sphere", "sphere", rastrigin6, "ga", paper_ga},
      {"run:pso-sphere", "sphere", rastrigin6, "pso", paper_pso},
      {"run:gwo-sphere", "sphere", rastrigin6, "gwo", paper_gwo},
      // The GA on the maze with the evaluation in: its children meet their parents' segments
      // again, which the trajectory tasks' verdict memo answers without a walk.
      {"run:ga-maze2d",
       "maze2d",
       defaults,
       "ga",
       {{"population", 200}, {"generations", 20}, {"crossovers", 100}}},
  };
}

// The measured work. Not inlined and with C linkage, so that callgrind's --toggle-collect
// finds it by this exact name.
extern "C" __attribute__((noinline)) double trajbench_measured_section(
    const std::function<double()>* work) {
  return (*work)();
}

std::function<double()> Prepare(const Section& section, const Registries& registries,
                                std::shared_ptr<Problem>& problem,
                                std::shared_ptr<Algorithm>& algorithm,
                                std::vector<std::vector<double>>& points) {
  nlohmann::json resolved;
  problem = registries.problems.Create(section.problem, section.problem_options, &resolved);
  if (!section.algorithm.empty()) {
    algorithm = registries.algorithms.Create(section.algorithm, section.algorithm_options);
    return [&problem, &algorithm] {
      Rng rng(2022);
      // One thread: OpenMP's worker start-up and spinning would add instructions that vary.
      const auto result = algorithm->Run(*problem, {.budget = 1000000000, .threads = 1}, rng);
      return result.best_value + static_cast<double>(result.evaluations);
    };
  }
  Rng rng(7);
  const auto& bounds = problem->bounds();
  std::vector<double> centre;
  if (section.near_reference) {
    const auto reference = trajbench::FindCommittedReference(section.problem, resolved);
    if (!reference) {
      std::fprintf(stderr, "error: %s: no committed reference for %s\n", section.name.c_str(),
                   section.problem.c_str());
      std::exit(2);
    }
    centre = reference->x;
  }
  for (int i = 0; i < section.candidates; ++i) {
    std::vector<double> x(problem->dimension());
    for (int d = 0; d < problem->dimension(); ++d) {
      const double span = bounds.upper[d] - bounds.lower[d];
      x[d] = centre.empty() ? rng.Uniform(bounds.lower[d], bounds.upper[d])
                            : centre[d] + rng.Normal(0.0, 0.01 * span);
    }
    points.push_back(std::move(x));
  }
  const int count = section.count;
  // The trajectory tasks without their verdict memo, which would answer every evaluation
  // after the first pass over the fixed candidates: these sections count the walk itself.
  const auto* grid2 = dynamic_cast<const trajbench::GridTrajectoryProblem<2>*>(problem.get());
  const auto* grid3 = dynamic_cast<const trajbench::GridTrajectoryProblem<3>*>(problem.get());
  return [&problem, &points, count, grid2, grid3] {
    double sum = 0;
    for (int i = 0; i < count; ++i) {
      const std::vector<double>& x = points[i % points.size()];
      sum += grid2   ? grid2->EvaluateWithoutMemo(x)
             : grid3 ? grid3->EvaluateWithoutMemo(x)
                     : problem->Evaluate(x);
    }
    return sum;
  };
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<Section> sections = Sections();
  constexpr const char* kUsage = "usage: trajbench_workload --list | --compiler | SECTION\n";
  if (argc == 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
    std::printf("%s", kUsage);
    return 0;
  }
  if (argc != 2) {
    std::fprintf(stderr, "%s", kUsage);
    return 2;
  }
  if (std::strcmp(argv[1], "--compiler") == 0) {
#if defined(__clang__)
    std::printf("clang %s\n", __clang_version__);
#elif defined(__GNUC__)
    std::printf("gcc %s\n", __VERSION__);
#else
    std::printf("unknown\n");
#endif
    return 0;
  }
  if (std::strcmp(argv[1], "--list") == 0) {
    for (const auto& section : sections) std::printf("%s\n", section.name.c_str());
    return 0;
  }
  for (const auto& section : sections) {
    if (section.name != argv[1]) continue;
    std::shared_ptr<Problem> problem;
    std::shared_ptr<Algorithm> algorithm;
    std::vector<std::vector<double>> points;
    const std::function<double()> work =
        Prepare(section, Registries::Builtin(), problem, algorithm, points);
    TRAJBENCH_CALLGRIND_START();
    const double checksum = trajbench_measured_section(&work);
    TRAJBENCH_CALLGRIND_STOP();
    std::printf("%s %.17g\n", section.name.c_str(), checksum);
    return 0;
  }
  std::fprintf(stderr, "error: unknown section '%s'; run trajbench_workload --list\n", argv[1]);
  return 2;
}
