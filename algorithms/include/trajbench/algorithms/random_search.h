#pragma once

#include <Eigen/Core>

#include "trajbench/core/algorithm.h"
#include "trajbench/core/options.h"

namespace trajbench {

struct RandomSearchOptions {
  int batch = 100;  // points drawn and evaluated together (one parallel batch)

  void Bind(OptionList& list) {
    list.Add("batch", &batch, "points sampled and evaluated per batch", Rule::Between(1, 1000000));
  }
};

// Uniform random sampling of the box until the budget is spent: the floor every algorithm
// has to beat.
class RandomSearch final : public IterativeAlgorithm {
 public:
  explicit RandomSearch(const RandomSearchOptions& options);
  std::string_view name() const override { return "random"; }

 protected:
  void Initialize(SearchContext& context) override;
  bool Step(SearchContext& context, std::int64_t iteration) override;

 private:
  RandomSearchOptions options_;
  Eigen::MatrixXd points_;
  Eigen::VectorXd values_;
};

}  // namespace trajbench
