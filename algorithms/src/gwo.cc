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
  // values_ change only by the tracker's offers from now on, so it is built once.
  worst_.Build(values_);
}

bool GreyWolf::Step(SearchContext& context, std::int64_t iteration) {
  const Bounds& box = context.bounds;
  // A copy of the engine for the loop, written back after it: the same draws in the same
  // order, but a local object's state can stay in registers, whereas the stores into
  // candidates_ might alias context.rng's and force it through memory at every draw.
  Rng rng = context.rng;
  const double a = 2.0 * (1.0 - static_cast<double>(iteration) / options_.iterations);
  // A = 2 a r1 - a and C = 2 r2 with r = k 2^-53 (Rng::Uniform, k the draw's 53 bits): scaling
  // by a power of two is exact here (no overflow, no subnormal), so (2 a) r1 = (2 a 2^-53) k
  // and 2 r2 = 2^-52 k round the same real numbers: one product per draw instead of two.
  const double two_a_unit = (2.0 * a) * 0x1.0p-53;
  detail::BestIndices(values_, leaders_);
  const Eigen::Index dimension = pack_.rows();
  const double* alpha = pack_.col(leaders_[0]).data();
  const double* beta = pack_.col(leaders_[1]).data();
  const double* delta = pack_.col(leaders_[2]).data();

  for (Eigen::Index s = 0; s < candidates_.cols(); ++s) {
    const auto wolf = static_cast<Eigen::Index>(rng.UniformInt(std::uint64_t(pack_.cols())));
    const double* position = pack_.col(wolf).data();
    double* candidate = candidates_.col(s).data();
    for (Eigen::Index i = 0; i < dimension; ++i) {
      const double x = position[i];
      double sum = 0;
      for (const double l : {alpha[i], beta[i], delta[i]}) {
        const double big_a = two_a_unit * rng.UniformBits53() - a;
        const double big_c = 0x1.0p-52 * rng.UniformBits53();
        sum += l - big_a * std::abs(big_c * l - x);
      }
      candidate[i] = std::clamp(sum / 3.0, box.lower[i], box.upper[i]);
    }
  }
  context.rng = rng;

  context.evaluator.EvaluateBatch(candidates_, candidate_values_);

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
