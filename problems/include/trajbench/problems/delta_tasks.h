#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "trajbench/core/options.h"
#include "trajbench/core/registry.h"
#include "trajbench/problems/delta_workspace.h"
#include "trajbench/problems/trajectory_problem.h"

namespace trajbench {

// The robot, its workspace constraints and the cost weights, shared by delta2d and delta3d.
// Defaults are DeltaWorkspaceSpec's and CostWeights'.
struct DeltaCommonOptions {
  double base_side = 400.0;       // mm, a = s_B
  double platform_side = 100.0;   // mm, c = s_P
  double upper_arm = 300.0;       // mm, d = L
  double forearm = 700.0;         // mm, e = l
  double theta_min = -80.0;       // deg, drive range
  double theta_max = 100.0;       // deg
  double min_singularity = 0.15;  // threshold on min(serial, parallel) singularity measures
  double cell_mm = 10.0;          // mm, resolution of A_P and A'_P
  // mm, x_min, y_min, z_min, x_max, y_max, z_max of the modelled output box and the obstacle C.
  std::vector<double> output_box = {-700.0, -700.0, -1000.0, 700.0, 700.0, -100.0};
  std::vector<double> obstacle = {-200.0, -250.0, -1000.0, 250.0, 200.0, -300.0};
  double resolution = 1.0;  // deg, Delta_j of A_theta (eq. (4)); k_j = -theta_min
  double epsilon = 0.1;     // eq. (3)
  double p1 = 5.0;          // eq. (6)
  double p2 = 500.0;        // eq. (6)
  int threads = 2;          // threads that build the cell sets (the result does not depend on it)

  void Bind(OptionList& list);
  DeltaWorkspaceSpec ToSpec() const;
  CostWeights Weights() const { return {epsilon, p1, p2}; }
};

struct Delta2dOptions : DeltaCommonOptions {
  int n = 3;                                  // free vertices (the paper's n = 3, p = 2n = 6)
  std::vector<double> start = {-70.0, 20.0};  // deg, (theta2, theta3), Section 4.1
  std::vector<double> end = {50.0, 0.0};      // deg
  double theta1 = 0.0;                        // deg, the slice

  void Bind(OptionList& list);
};

struct Delta3dOptions : DeltaCommonOptions {
  int n = 3;                                           // free vertices (p = 3n = 9)
  std::vector<double> start = {250.0, 250.0, -500.0};  // mm, platform position, Section 4.2
  std::vector<double> end = {-270.0, -270.0, -450.0};  // mm

  void Bind(OptionList& list);
};

// What delta2d and delta3d share: a task in joint space built from the output workspace
// A_P, A'_P, which it keeps for the export (A_P and A_P_free beside A_theta) and Describe.
template <int Dim>
class DeltaTask : public GridTrajectoryProblem<Dim> {
 public:
  using typename GridTrajectoryProblem<Dim>::Point;

  const DeltaWorkspace& output_workspace() const { return *output_; }
  std::vector<NamedGrid> Grids() const override;

 protected:
  DeltaTask(std::string name, std::string joint_description, std::unique_ptr<DeltaWorkspace> output,
            CellGrid<Dim> joint, const Point& start, const Point& end, int free_vertices,
            const CostWeights& weights, Bounds bounds);
  // The grid task's parameters, then `own`, then the obstacle C.
  std::vector<ProblemParameter> DescribeWith(std::vector<ProblemParameter> own) const;
  // The committed reference of this task at these options, if there is one, as best known.
  void UseCommittedReference(const nlohmann::json& options);

  std::unique_ptr<DeltaWorkspace> output_;
  std::string joint_description_;  // of A_theta in the export
};

// Section 4.1: the slice theta_1 = const of A_theta, coordinates (theta_2, theta_3) in deg.
class Delta2dProblem final : public DeltaTask<2> {
 public:
  // Builds the workspace; throws InputError for a bad option or a start or end outside it.
  static std::unique_ptr<Delta2dProblem> Create(const Delta2dOptions& options);

  double theta1() const { return theta1_; }
  // C_theta: the obstacle's image in joint space, at the resolution of A_theta.
  std::vector<ExportGrid> ExportOnlyGrids(int threads) const override;
  std::vector<ProblemParameter> Describe() const override;

 private:
  using DeltaTask<2>::DeltaTask;
  double theta1_ = 0.0;
};

// Section 4.2: A_theta in 3D, coordinates (theta_1, theta_2, theta_3) in deg; the endpoints
// are given as platform positions and converted by the IK.
class Delta3dProblem final : public DeltaTask<3> {
 public:
  static std::unique_ptr<Delta3dProblem> Create(const Delta3dOptions& options);

  const Eigen::Vector3d& start_position() const { return start_position_; }
  const Eigen::Vector3d& end_position() const { return end_position_; }
  // C_theta: the obstacle's image in joint space, at the resolution of A_theta.
  std::vector<ExportGrid> ExportOnlyGrids(int threads) const override;
  std::vector<ProblemParameter> Describe() const override;

 private:
  using DeltaTask<3>::DeltaTask;
  Eigen::Vector3d start_position_, end_position_;
};

// The box of the member cells of `grid`, repeated for n vertices: the decision vector's bounds
// ("the overall dimensions of the workspace in the space of input coordinates").
template <int Dim>
Bounds MemberBounds(const CellGrid<Dim>& grid, int n);

// Throws InputError "<owner>.<field> = (..) <unit>: <why>" unless every cell that `point`
// touches is in `grid`; `explain` says why a point is outside.
template <int Dim>
void RequireInside(const CellGrid<Dim>& grid, const std::array<double, Dim>& point,
                   const std::string& owner, const std::string& field, const std::string& unit,
                   const std::function<std::string(const std::array<double, Dim>&)>& explain);

void RegisterDeltaTasks(ProblemRegistry& registry);

}  // namespace trajbench
