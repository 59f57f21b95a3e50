#include <algorithm>
#include <cmath>

#include "grey_wolf.h"

namespace trajbench {

GreyWolf::GreyWolf(const GwoOptions& options)
    : IterativeAlgorithm(options.iterations), options_(options) {}

std::optional<std::int64_t> GreyWolf::EvaluationsPerRun(int /*dimension*/) const {
  return std::int64_t{options_.population} + std::int64_t{options_.offspring} * options_.iterations;
}

void GreyWolf::Initialize(SearchContext& context) {
  const Eigen::Index dimension = context.bounds.dimension();
  pack_.resize(dimension, options_.population);
  values_.resize(options_.population);
  candidates_.resize(dimension, options_.offspring);
  candidate_values_.resize(options_.offspring);
  worst_.Reserve(options_.population);

  detail::SampleUniform(context.bounds, context.rng, pack_);
  if (!context.start_point.empty()) {
    pack_.col(0) = Eigen::Map<const Eigen::VectorXd>(context.start_point.data(), dimension);
  }
  context.evaluator.EvaluateBatch(pack_, values_);
}

bool GreyWolf::Step(SearchContext& context, std::int64_t iteration) {
  const Bounds& box = context.bounds;
  Rng& rng = context.rng;
  const double a = 2.0 * (1.0 - static_cast<double>(iteration) / options_.iterations);
  detail::BestIndices(values_, leaders_);

  for (Eigen::Index s = 0; s < candidates_.cols(); ++s) {
    const auto wolf = static_cast<Eigen::Index>(rng.UniformInt(std::uint64_t(pack_.cols())));
    for (Eigen::Index i = 0; i < pack_.rows(); ++i) {
      const double x = pack_(i, wolf);
      double sum = 0;
      for (const Eigen::Index leader : leaders_) {
        const double l = pack_(i, leader);
        const double big_a = 2.0 * a * rng.Uniform() - a;
        const double big_c = 2.0 * rng.Uniform();
        sum += l - big_a * std::abs(big_c * l - x);
      }
      candidates_(i, s) = std::clamp(sum / 3.0, box.lower[i], box.upper[i]);
    }
  }

  context.evaluator.EvaluateBatch(candidates_, candidate_values_);

  worst_.Build(values_);
  for (Eigen::Index s = 0; s < candidates_.cols(); ++s) {
    const Eigen::Index replaced = worst_.Offer(candidate_values_[s]);
    if (replaced < 0) continue;
    pack_.col(replaced) = candidates_.col(s);
    values_[replaced] = candidate_values_[s];
  }
  return true;
}

std::unique_ptr<Algorithm> MakeGreyWolf(const GwoOptions& options) {
  ValidateOptions("gwo", options);
  return std::make_unique<GreyWolf>(options);
}

}  // namespace trajbench
