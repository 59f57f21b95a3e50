#include "trajbench/core/problem.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "trajbench/core/error.h"

namespace trajbench {

nlohmann::json ToJson(const std::vector<ProblemParameter>& parameters) {
  nlohmann::json json = nlohmann::json::array();
  for (const auto& p : parameters) {
    json.push_back(
        {{"name", p.name}, {"value", p.value}, {"unit", p.unit}, {"description", p.description}});
  }
  return json;
}

bool Bounds::Contains(std::span<const double> x) const {
  if (x.size() != lower.size()) return false;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] >= lower[i] && x[i] <= upper[i])) return false;
  }
  return true;
}

void Bounds::Validate(const std::string& owner) const {
  if (lower.empty() || lower.size() != upper.size()) {
    throw InputError(
        fmt::format("{}: bounds need as many lower as upper values, at least one "
                    "(got {} and {})",
                    owner, lower.size(), upper.size()));
  }
  for (std::size_t i = 0; i < lower.size(); ++i) {
    if (!std::isfinite(lower[i]) || !std::isfinite(upper[i]) || lower[i] > upper[i]) {
      throw InputError(fmt::format("{}: bound {} = [{}, {}] must be finite with lower <= upper",
                                   owner, i, lower[i], upper[i]));
    }
  }
}

Problem::Problem(std::string name, Bounds bounds)
    : name_(std::move(name)), bounds_(std::move(bounds)) {
  bounds_.Validate(name_);
}

void Problem::EvaluateBatch(const Eigen::Ref<const Eigen::MatrixXd>& population,
                            Eigen::Ref<Eigen::VectorXd> values, int threads) const {
  const Eigen::Index count = population.cols();
  // No more threads than columns: a run may ask for 1024 threads on a batch of 10.
  const auto team =
      static_cast<int>(std::max<Eigen::Index>(1, std::min<Eigen::Index>(threads, count)));
  double* out = values.data();
  // One contiguous share per thread; each value is a pure function of its column, so the
  // split does not change any of them.
#pragma omp parallel for num_threads(team) schedule(static) if (team > 1)
  for (int share = 0; share < team; ++share) {
    const Eigen::Index begin = count * share / team;
    const Eigen::Index end = count * (share + 1) / team;
    if (begin < end) EvaluateColumns(population, begin, end, out);
  }
}

void Problem::EvaluateColumns(const Eigen::Ref<const Eigen::MatrixXd>& population,
                              Eigen::Index begin, Eigen::Index end, double* values) const {
  const std::size_t dim = static_cast<std::size_t>(population.rows());
  // Columns of a column-major matrix are contiguous; Eigen::Ref guarantees an inner stride of 1.
  for (Eigen::Index i = begin; i < end; ++i) {
    values[i] = Evaluate(std::span<const double>(population.col(i).data(), dim));
  }
}

}  // namespace trajbench
