#include <limits>

#include "random_search_algorithm.h"

namespace trajbench {

RandomSearch::RandomSearch(const RandomSearchOptions& options)
    : IterativeAlgorithm(std::numeric_limits<std::int64_t>::max()), options_(options) {}

void RandomSearch::Initialize(SearchContext& context) {
  points_.resize(context.bounds.dimension(), options_.batch);
  values_.resize(options_.batch);
  // A start point (from a previous stage) is evaluated first, so it is never lost.
  if (!context.start_point.empty()) context.evaluator.Evaluate(context.start_point);
}

bool RandomSearch::Step(SearchContext& context, std::int64_t /*iteration*/) {
  const Bounds& box = context.bounds;
  for (Eigen::Index j = 0; j < points_.cols(); ++j) {
    for (Eigen::Index i = 0; i < points_.rows(); ++i) {
      points_(i, j) = context.rng.Uniform(box.lower[i], box.upper[i]);
    }
  }
  context.evaluator.EvaluateBatch(points_, values_);
  return true;
}

std::unique_ptr<Algorithm> MakeRandomSearch(const RandomSearchOptions& options) {
  ValidateOptions("random", options);
  return std::make_unique<RandomSearch>(options);
}

}  // namespace trajbench
