#include <algorithm>
#include <cmath>

#include "genetic_algorithm.h"

namespace trajbench {

GeneticAlgorithm::GeneticAlgorithm(const GaOptions& options)
    : IterativeAlgorithm(options.generations), options_(options) {}

std::optional<std::int64_t> GeneticAlgorithm::EvaluationsPerRun(int /*dimension*/) const {
  return std::int64_t{options_.population} +
         2 * std::int64_t{options_.crossovers} * options_.generations;
}

// Inlined into Step (GCC would call it, once or twice per child).
[[gnu::always_inline]] inline double GeneticAlgorithm::DecodeOne(const Bounds& box,
                                                                 std::uint64_t gene,
                                                                 Eigen::Index i) const {
  // bits <= 52: the level is exact as a signed integer too, whose conversion is one
  // instruction (the unsigned one branches on the top bit).
  const auto level = static_cast<std::int64_t>(FromGray(gene));
  const double fraction = static_cast<double>(level) / top_level_;
  return box.lower[i] + (box.upper[i] - box.lower[i]) * fraction;
}

void GeneticAlgorithm::Decode(const Bounds& box, const GeneMatrix& genes, Eigen::Index column,
                              Eigen::Ref<Eigen::MatrixXd> points) const {
  for (Eigen::Index i = 0; i < genes.rows(); ++i)
    points(i, column) = DecodeOne(box, genes(i, column), i);
}

void GeneticAlgorithm::Initialize(SearchContext& context) {
  const Bounds& box = context.bounds;
  const Eigen::Index dimension = box.dimension();
  const Eigen::Index size = options_.population;
  const Eigen::Index offspring = 2 * Eigen::Index{options_.crossovers};
  genes_.resize(dimension, size);
  population_.resize(dimension, size);
  values_.resize(size);
  offspring_genes_.resize(dimension, offspring);
  offspring_.resize(dimension, offspring);
  offspring_values_.resize(offspring);
  worst_.Reserve(size);
  top_level_ = std::ldexp(1.0, options_.bits) - 1.0;  // g - 1

  // A uniform Gray code is a uniform level: the code is a bijection on [0, g).
  const int drop = 64 - options_.bits;
  for (Eigen::Index j = 0; j < size; ++j) {
    for (Eigen::Index i = 0; i < dimension; ++i) genes_(i, j) = context.rng.NextU64() >> drop;
    Decode(box, genes_, j, population_);
  }
  if (!context.start_point.empty()) {
    // The carried-over best enters as itself; its genes are the nearest level, so its
    // offspring inherit it up to half a level.
    for (Eigen::Index i = 0; i < dimension; ++i) {
      const double width = box.upper[i] - box.lower[i];
      const double fraction =
          width > 0 ? std::clamp((context.start_point[i] - box.lower[i]) / width, 0.0, 1.0) : 0.0;
      genes_(i, 0) = ToGray(static_cast<std::uint64_t>(std::llround(fraction * top_level_)));
      population_(i, 0) = context.start_point[i];
    }
  }
  context.evaluator.EvaluateBatch(population_, values_);
  // From here on population_ is the decode of genes_, which the children copy from.
  if (!context.start_point.empty()) Decode(box, genes_, 0, population_);
  // values_ change only by the tracker's offers from now on, so it is built once.
  worst_.Build(values_);
}

// Inlined into Step, where GCC would otherwise call it (two calls per crossover).
[[gnu::always_inline]] inline Eigen::Index GeneticAlgorithm::Select(Rng& rng) const {
  const auto size = static_cast<std::uint64_t>(population_.cols());
  auto winner = static_cast<Eigen::Index>(rng.UniformInt(size));
  for (int round = 1; round < options_.tournament; ++round) {
    const auto rival = static_cast<Eigen::Index>(rng.UniformInt(size));
    if (values_[rival] < values_[winner]) winner = rival;
  }
  return winner;
}

bool GeneticAlgorithm::Step(SearchContext& context, std::int64_t /*iteration*/) {
  const Bounds& box = context.bounds;
  // A copy of the engine for the loop, written back after it (as GWO and PSO do): the same
  // draws in the same order, with the state in registers rather than in memory that the
  // stores into the offspring might alias.
  Rng rng = context.rng;
  const Eigen::Index dimension = genes_.rows();
  const int bits = options_.bits;
  const std::uint64_t chromosome_bits = static_cast<std::uint64_t>(dimension) * bits;
  const std::uint64_t all_ones = (std::uint64_t{1} << bits) - 1;

  for (Eigen::Index s = 0; s < options_.crossovers; ++s) {
    const Eigen::Index first = Select(rng);
    const Eigen::Index second = Select(rng);
    const Eigen::Index child = 2 * s;
    // Crossover point p in [1, L - 1]: the first p bits from one parent, the rest from the
    // other. With a one-bit chromosome there is no point: the children copy the parents.
    const std::uint64_t point =
        chromosome_bits > 1 ? 1 + rng.UniformInt(chromosome_bits - 1) : chromosome_bits;
    const auto split = static_cast<Eigen::Index>(point / bits);  // the parameter it falls in
    const int head_bits = static_cast<int>(point % bits);        // its bits from the first
    // A parameter copied whole from a parent decodes to the parent's point (Decode is a pure
    // function of the gene): only the split parameter and a mutated one are decoded again.
    for (Eigen::Index i = 0; i < dimension; ++i) {
      const std::uint64_t a = genes_(i, first);
      const std::uint64_t b = genes_(i, second);
      if (i < split) {
        offspring_genes_(i, child) = a;
        offspring_genes_(i, child + 1) = b;
        offspring_(i, child) = population_(i, first);
        offspring_(i, child + 1) = population_(i, second);
      } else if (i > split) {
        offspring_genes_(i, child) = b;
        offspring_genes_(i, child + 1) = a;
        offspring_(i, child) = population_(i, second);
        offspring_(i, child + 1) = population_(i, first);
      } else {
        // Bits are numbered from the most significant: the head is the high bits.
        const std::uint64_t tail_mask = all_ones >> head_bits;
        offspring_genes_(i, child) = (a & ~tail_mask) | (b & tail_mask);
        offspring_genes_(i, child + 1) = (b & ~tail_mask) | (a & tail_mask);
      }
    }
    for (Eigen::Index c = child; c < child + 2; ++c) {
      if (split < dimension)
        offspring_(split, c) = DecodeOne(box, offspring_genes_(split, c), split);
      if (rng.Bernoulli(options_.mutation)) {
        const std::uint64_t bit = rng.UniformInt(chromosome_bits);
        const auto mutated = static_cast<Eigen::Index>(bit / bits);
        offspring_genes_(mutated, c) ^= std::uint64_t{1} << (bit % bits);
        offspring_(mutated, c) = DecodeOne(box, offspring_genes_(mutated, c), mutated);
      }
    }
  }
  context.rng = rng;

  context.evaluator.EvaluateBatch(offspring_, offspring_values_);

  for (Eigen::Index c = 0; c < offspring_.cols(); ++c) {
    const Eigen::Index replaced = worst_.Offer(offspring_values_[c]);
    if (replaced < 0) continue;
    genes_.col(replaced) = offspring_genes_.col(c);
    population_.col(replaced) = offspring_.col(c);
    values_[replaced] = offspring_values_[c];
  }
  return true;
}

std::unique_ptr<Algorithm> MakeGeneticAlgorithm(const GaOptions& options) {
  ValidateOptions("ga", options);
  return std::make_unique<GeneticAlgorithm>(options);
}

}  // namespace trajbench
