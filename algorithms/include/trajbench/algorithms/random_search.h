#pragma once

#include <memory>

#include "trajbench/core/algorithm.h"
#include "trajbench/core/options.h"

namespace trajbench {

// Uniform random sampling of the box until the budget is spent: the floor every algorithm
// has to beat.
struct RandomSearchOptions {
  int batch = 100;  // points drawn and evaluated together (one parallel batch)

  void Bind(OptionList& list) {
    list.Add("batch", &batch, "points sampled and evaluated per batch", Rule::Between(1, 1000000));
  }
};

// The algorithm above with `options`, checked first by their rules (throws InputError naming
// the option: "random.batch = 0: ..."). The registry's "random" entry builds the same.
std::unique_ptr<Algorithm> MakeRandomSearch(const RandomSearchOptions& options);

}  // namespace trajbench
