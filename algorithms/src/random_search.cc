#include "trajbench/algorithms/random_search.h"

#include <limits>

#include "population.h"

namespace trajbench {
namespace {

// A batch of uniform points and their values; nothing is carried from one batch to the next.
struct RandomSearch {
  Eigen::MatrixXd points;
  Eigen::VectorXd values;

  void Initialize(const RandomSearchOptions& options, SearchContext& context) {
    points.resize(context.bounds.dimension(), options.batch);
    values.resize(options.batch);
    // A start point (from a previous stage) is evaluated first, so it is never lost.
    if (!context.start_point.empty()) context.evaluator.Evaluate(context.start_point);
  }

  bool Step(const RandomSearchOptions& /*options*/, SearchContext& context,
            std::int64_t /*iteration*/) {
    detail::SampleUniform(context.bounds, context.rng, points);
    context.evaluator.EvaluateBatch(points, values);
    return true;
  }
};

}  // namespace

std::unique_ptr<Algorithm> MakeRandomSearch(const RandomSearchOptions& options) {
  // No iteration limit and no count of its own: a run goes on until the budget is spent.
  return detail::MakeInHouse<RandomSearch>("random", options,
                                           std::numeric_limits<std::int64_t>::max(), {});
}

}  // namespace trajbench
