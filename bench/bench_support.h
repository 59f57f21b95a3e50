#pragma once

// What the benchmarks of whole algorithm runs share: one seeded run per iteration, and the
// evaluations reported as items and as a per-evaluation time.

#include <benchmark/benchmark.h>

#include <cstdint>

#include "trajbench/core/algorithm.h"
#include "trajbench/core/rng.h"

namespace trajbench {

// Items processed = `evaluations`, and the counter "per_evaluation": seconds per evaluation
// (shown with an SI prefix: "25n" is 25 ns).
inline void ReportPerEvaluation(benchmark::State& state, std::int64_t evaluations) {
  state.SetItemsProcessed(evaluations);
  state.counters["per_evaluation"] = benchmark::Counter(
      static_cast<double>(evaluations), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Runs `algorithm` on `problem` once per benchmark iteration, seeded 1, 2, ..., and reports
// the evaluations as ReportPerEvaluation does.
inline void RunPerIteration(benchmark::State& state, Algorithm& algorithm, const Problem& problem,
                            const RunSettings& settings) {
  std::int64_t evaluations = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    Rng rng(seed++);
    const RunResult result = algorithm.Run(problem, settings, rng);
    evaluations += result.evaluations;
    benchmark::DoNotOptimize(result.best_value);
  }
  ReportPerEvaluation(state, evaluations);
}

}  // namespace trajbench
