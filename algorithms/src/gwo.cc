#include "trajbench/algorithms/gwo.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "population.h"

namespace trajbench {
namespace {

// The pack between iterations: the wolves and their offspring (the steady state), and the
// three leaders.
struct GreyWolf {
  detail::SteadyState pack;
  std::array<Eigen::Index, 3> leaders{};  // alpha, beta, delta

  void Initialize(const GwoOptions& options, SearchContext& context) {
    const Eigen::Index dimension = context.bounds.dimension();
    pack.Resize(dimension, options.population, options.offspring);
    detail::SampleUniform(context.bounds, context.rng, pack.population);
    if (!context.start_point.empty()) {
      pack.population.col(0) =
          Eigen::Map<const Eigen::VectorXd>(context.start_point.data(), dimension);
    }
    pack.EvaluatePopulation(context.evaluator);
  }

  bool Step(const GwoOptions& options, SearchContext& context, std::int64_t iteration) {
    const Bounds& box = context.bounds;
    // A copy of the engine for the loop, written back after it: the same draws in the same
    // order, but a local object's state can stay in registers, whereas the stores into the
    // candidates might alias context.rng's and force it through memory at every draw.
    Rng rng = context.rng;
    const double a = 2.0 * (1.0 - static_cast<double>(iteration) / options.iterations);
    // A = 2 a r1 - a and C = 2 r2 with r = k 2^-53 (Rng::Uniform, k the draw's 53 bits):
    // scaling by a power of two is exact here (no overflow, no subnormal), so (2 a) r1 =
    // (2 a 2^-53) k and 2 r2 = 2^-52 k round the same real numbers: one product per draw
    // instead of two.
    const double two_a_unit = (2.0 * a) * 0x1.0p-53;
    detail::BestIndices(pack.values, leaders);
    const Eigen::Index dimension = pack.population.rows();
    const double* alpha = pack.population.col(leaders[0]).data();
    const double* beta = pack.population.col(leaders[1]).data();
    const double* delta = pack.population.col(leaders[2]).data();

    for (Eigen::Index s = 0; s < pack.candidates.cols(); ++s) {
      const auto wolf =
          static_cast<Eigen::Index>(rng.UniformInt(std::uint64_t(pack.population.cols())));
      const double* position = pack.population.col(wolf).data();
      double* candidate = pack.candidates.col(s).data();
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
    pack.EvaluateCandidates(context.evaluator, [](Eigen::Index, Eigen::Index) {});
    return true;
  }
};

}  // namespace

std::unique_ptr<Algorithm> MakeGreyWolf(const GwoOptions& options) {
  return detail::MakeInHouse<GreyWolf>(
      "gwo", options, options.iterations,
      std::int64_t{options.population} + std::int64_t{options.offspring} * options.iterations);
}

}  // namespace trajbench
