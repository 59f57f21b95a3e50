#pragma once

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace trajbench {

// An axis-aligned box: the search domain of a problem, or a sub-box of it.
struct Bounds {
  std::vector<double> lower;
  std::vector<double> upper;

  int dimension() const { return static_cast<int>(lower.size()); }
  bool Contains(std::span<const double> x) const;
  // Throws InputError unless lower.size() == upper.size() > 0 and lower <= upper, all finite.
  void Validate(const std::string& owner) const;
};

// One line of a problem's self-description: "epsilon = 0.1 (-): weight of the Euclidean term".
struct ProblemParameter {
  std::string name;
  std::string value;
  std::string unit;
  std::string description;
};
// [{"name", "value", "unit", "description"}]: the form of the manifest, task.json and the
// reference files.
nlohmann::json ToJson(const std::vector<ProblemParameter>& parameters);

// A black-box cost to minimise over a box. Evaluate() is pure, const and thread-safe, and
// allocates nothing: the harness evaluates one Problem object from many threads at once.
class Problem {
 public:
  Problem(std::string name, Bounds bounds);
  virtual ~Problem() = default;

  const std::string& name() const { return name_; }
  int dimension() const { return bounds_.dimension(); }
  const Bounds& bounds() const { return bounds_; }

  // The cost of x, x.size() == dimension().
  virtual double Evaluate(std::span<const double> x) const = 0;

  // Evaluates each column of `population` (dimension x count) into `values` (count), with up
  // to `threads` OpenMP threads, each given one contiguous share (EvaluateColumns). The
  // result does not depend on the thread count.
  void EvaluateBatch(const Eigen::Ref<const Eigen::MatrixXd>& population,
                     Eigen::Ref<Eigen::VectorXd> values, int threads) const;

  // Whether x meets the problem's constraints (for the trajectory tasks: every segment stays
  // in the workspace, eq. (5)). Reports count feasible trials; unconstrained problems keep
  // the default.
  virtual bool IsFeasible(std::span<const double> x) const { return bounds_.Contains(x); }

  // The problem's parameters with units, for reports and `trajbench list`.
  virtual std::vector<ProblemParameter> Describe() const { return {}; }

  // The optimum value where it is known (test functions) or the best value found so far.
  std::optional<double> best_known_value() const { return best_known_value_; }
  // The point of the known optimum, where there is one.
  const std::optional<std::vector<double>>& known_optimum() const { return known_optimum_; }

 protected:
  // One thread's share of EvaluateBatch: columns [begin, end) of `population` into
  // values[begin, end). The default calls Evaluate on each column. A problem whose cost is a
  // few instructions overrides it with its own loop (one virtual call per share rather than
  // per point); each value must be exactly Evaluate's.
  virtual void EvaluateColumns(const Eigen::Ref<const Eigen::MatrixXd>& population,
                               Eigen::Index begin, Eigen::Index end, double* values) const;

  void set_best_known_value(double value) { best_known_value_ = value; }
  void set_known_optimum(std::vector<double> point, double value) {
    known_optimum_ = std::move(point);
    best_known_value_ = value;
  }

 private:
  std::string name_;
  Bounds bounds_;
  std::optional<double> best_known_value_;
  std::optional<std::vector<double>> known_optimum_;
};

}  // namespace trajbench
