#include "trajbench/algorithms/ga.h"

#include <algorithm>
#include <cmath>

#include "gray_code.h"
#include "population.h"

namespace trajbench {
namespace {

// The population between generations: Gray-coded genes and their decoded points (the steady
// state's population, but the start point while it is evaluated), the offspring likewise
// (its candidates).
struct GeneticAlgorithm {
  using GeneMatrix = Eigen::Matrix<std::uint64_t, Eigen::Dynamic, Eigen::Dynamic>;

  detail::SteadyState state;
  GeneMatrix genes;            // dimension x H, Gray code
  GeneMatrix offspring_genes;  // dimension x 2S
  double top_level = 0;        // g - 1

  void Initialize(const GaOptions& options, SearchContext& context) {
    const Bounds& box = context.bounds;
    const Eigen::Index dimension = box.dimension();
    const Eigen::Index size = options.population;
    const Eigen::Index offspring = 2 * Eigen::Index{options.crossovers};
    state.Resize(dimension, size, offspring);
    genes.resize(dimension, size);
    offspring_genes.resize(dimension, offspring);
    top_level = std::ldexp(1.0, options.bits) - 1.0;  // g - 1

    // A uniform Gray code is a uniform level: the code is a bijection on [0, g).
    const int drop = 64 - options.bits;
    for (Eigen::Index j = 0; j < size; ++j) {
      for (Eigen::Index i = 0; i < dimension; ++i) genes(i, j) = context.rng.NextU64() >> drop;
      Decode(box, j);
    }
    if (!context.start_point.empty()) {
      // The carried-over best enters as itself; its genes are the nearest level, so its
      // offspring inherit it up to half a level.
      for (Eigen::Index i = 0; i < dimension; ++i) {
        const double width = box.upper[i] - box.lower[i];
        const double fraction =
            width > 0 ? std::clamp((context.start_point[i] - box.lower[i]) / width, 0.0, 1.0) : 0.0;
        genes(i, 0) = ToGray(static_cast<std::uint64_t>(std::llround(fraction * top_level)));
        state.population(i, 0) = context.start_point[i];
      }
    }
    state.EvaluatePopulation(context.evaluator);
    // From here on the population is the decode of the genes, which the children copy from.
    if (!context.start_point.empty()) Decode(box, 0);
  }

  bool Step(const GaOptions& options, SearchContext& context, std::int64_t /*iteration*/) {
    const Bounds& box = context.bounds;
    // A copy of the engine for the loop, written back after it (as GWO and PSO do): the same
    // draws in the same order, with the state in registers rather than in memory that the
    // stores into the offspring might alias.
    Rng rng = context.rng;
    const Eigen::Index dimension = genes.rows();
    const int bits = options.bits;
    const std::uint64_t chromosome_bits = static_cast<std::uint64_t>(dimension) * bits;
    const std::uint64_t all_ones = (std::uint64_t{1} << bits) - 1;
    Eigen::MatrixXd& population = state.population;
    Eigen::MatrixXd& offspring = state.candidates;

    for (Eigen::Index s = 0; s < options.crossovers; ++s) {
      const Eigen::Index first = Select(options.tournament, rng);
      const Eigen::Index second = Select(options.tournament, rng);
      const Eigen::Index child = 2 * s;
      // Crossover point p in [1, L - 1]: the first p bits from one parent, the rest from the
      // other. With a one-bit chromosome there is no point: the children copy the parents.
      const std::uint64_t point =
          chromosome_bits > 1 ? 1 + rng.UniformInt(chromosome_bits - 1) : chromosome_bits;
      const auto split = static_cast<Eigen::Index>(point / bits);  // the parameter it falls in
      const int head_bits = static_cast<int>(point % bits);        // its bits from the first
      // A parameter copied whole from a parent decodes to the parent's point (decoding is a
      // pure function of the gene): only the split parameter and a mutated one are decoded.
      // Through column pointers: with the matrices' element access GCC reloads their data
      // pointers and strides after every store (a store might alias them).
      const std::uint64_t* genes_a = genes.col(first).data();
      const std::uint64_t* genes_b = genes.col(second).data();
      const double* point_a = population.col(first).data();
      const double* point_b = population.col(second).data();
      std::uint64_t* genes_0 = offspring_genes.col(child).data();
      std::uint64_t* genes_1 = offspring_genes.col(child + 1).data();
      double* point_0 = offspring.col(child).data();
      double* point_1 = offspring.col(child + 1).data();
      for (Eigen::Index i = 0; i < dimension; ++i) {
        const std::uint64_t a = genes_a[i];
        const std::uint64_t b = genes_b[i];
        if (i < split) {
          genes_0[i] = a;
          genes_1[i] = b;
          point_0[i] = point_a[i];
          point_1[i] = point_b[i];
        } else if (i > split) {
          genes_0[i] = b;
          genes_1[i] = a;
          point_0[i] = point_b[i];
          point_1[i] = point_a[i];
        } else {
          // Bits are numbered from the most significant: the head is the high bits.
          const std::uint64_t tail_mask = all_ones >> head_bits;
          genes_0[i] = (a & ~tail_mask) | (b & tail_mask);
          genes_1[i] = (b & ~tail_mask) | (a & tail_mask);
        }
      }
      for (Eigen::Index c = child; c < child + 2; ++c) {
        if (split < dimension)
          offspring(split, c) = DecodeOne(box, offspring_genes(split, c), split);
        if (rng.Bernoulli(options.mutation)) {
          const std::uint64_t bit = rng.UniformInt(chromosome_bits);
          const auto mutated = static_cast<Eigen::Index>(bit / bits);
          offspring_genes(mutated, c) ^= std::uint64_t{1} << (bit % bits);
          offspring(mutated, c) = DecodeOne(box, offspring_genes(mutated, c), mutated);
        }
      }
    }
    context.rng = rng;
    state.EvaluateCandidates(context.evaluator, [this](Eigen::Index individual, Eigen::Index c) {
      genes.col(individual) = offspring_genes.col(c);
    });
    return true;
  }

  // Tournament selection: the best of `tournament` uniform draws, the first among equals.
  // Inlined into Step, where GCC would otherwise call it (two calls per crossover).
  [[gnu::always_inline]] Eigen::Index Select(int tournament, Rng& rng) const {
    const auto size = static_cast<std::uint64_t>(state.population.cols());
    auto winner = static_cast<Eigen::Index>(rng.UniformInt(size));
    for (int round = 1; round < tournament; ++round) {
      const auto rival = static_cast<Eigen::Index>(rng.UniformInt(size));
      if (state.values[rival] < state.values[winner]) winner = rival;
    }
    return winner;
  }

  // Parameter i of the point that the Gray-coded `gene` stands for. Inlined into Step too.
  [[gnu::always_inline]] double DecodeOne(const Bounds& box, std::uint64_t gene,
                                          Eigen::Index i) const {
    // bits <= 52: the level is exact as a signed integer too, whose conversion is one
    // instruction (the unsigned one branches on the top bit).
    const auto level = static_cast<std::int64_t>(FromGray(gene));
    const double fraction = static_cast<double>(level) / top_level;
    return box.lower[i] + (box.upper[i] - box.lower[i]) * fraction;
  }

  // Decodes column j of the genes into the population.
  void Decode(const Bounds& box, Eigen::Index j) {
    for (Eigen::Index i = 0; i < genes.rows(); ++i)
      state.population(i, j) = DecodeOne(box, genes(i, j), i);
  }
};

}  // namespace

std::unique_ptr<Algorithm> MakeGeneticAlgorithm(const GaOptions& options) {
  return detail::MakeInHouse<GeneticAlgorithm>(
      "ga", options, options.generations,
      std::int64_t{options.population} +
          2 * std::int64_t{options.crossovers} * options.generations);
}

}  // namespace trajbench
