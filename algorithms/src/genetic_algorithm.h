#pragma once

// Private to trajbench_algorithms (not installed): the class behind MakeGeneticAlgorithm in
// trajbench/algorithms/ga.h, for its source and its tests. Users build it through the
// factory or the registry.

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "population.h"
#include "trajbench/algorithms/ga.h"

namespace trajbench {

class GeneticAlgorithm final : public IterativeAlgorithm {
 public:
  explicit GeneticAlgorithm(const GaOptions& options);
  std::string_view name() const override { return "ga"; }
  std::optional<std::int64_t> EvaluationsPerRun(int dimension) const override;

 protected:
  void Initialize(SearchContext& context) override;
  bool Step(SearchContext& context, std::int64_t iteration) override;

 private:
  using GeneMatrix = Eigen::Matrix<std::uint64_t, Eigen::Dynamic, Eigen::Dynamic>;

  Eigen::Index Select(Rng& rng) const;
  // Parameter i of the point that the Gray-coded `gene` stands for.
  double DecodeOne(const Bounds& box, std::uint64_t gene, Eigen::Index i) const;
  void Decode(const Bounds& box, const GeneMatrix& genes, Eigen::Index column,
              Eigen::Ref<Eigen::MatrixXd> points) const;

  GaOptions options_;
  GeneMatrix genes_;            // dimension x H, Gray code
  double top_level_ = 0;        // g - 1
  Eigen::MatrixXd population_;  // dimension x H, decoded (but the start point when evaluated)
  Eigen::VectorXd values_;      // H
  GeneMatrix offspring_genes_;  // dimension x 2S
  Eigen::MatrixXd offspring_;   // dimension x 2S
  Eigen::VectorXd offspring_values_;
  detail::WorstTracker worst_;
};

// Gray code of the integer `level`, and back (exposed for tests; inline: the GA decodes a
// gene or two per child).
inline std::uint64_t ToGray(std::uint64_t level) { return level ^ (level >> 1); }
inline std::uint64_t FromGray(std::uint64_t gray) {
  // Each binary bit is the XOR of all Gray bits at and above it.
  for (int shift = 1; shift < 64; shift <<= 1) gray ^= gray >> shift;
  return gray;
}

}  // namespace trajbench
