#include "trajbench/problems/delta_tasks.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <limits>

#include "trajbench/core/error.h"
#include "trajbench/problems/committed_reference.h"
#include "trajbench/problems/detail/segment_cells.h"

namespace trajbench {
namespace {

Box3 ToBox(const std::vector<double>& v) {
  return {Eigen::Vector3d(v[0], v[1], v[2]), Eigen::Vector3d(v[3], v[4], v[5])};
}

// "lower < upper on every axis" for a 6-value box option.
std::optional<std::string> CheckBox(const std::vector<double>& box, const char* name) {
  if (box.size() != 6) return std::nullopt;  // the size rule reports it
  for (int axis = 0; axis < 3; ++axis) {
    if (!(box[axis] < box[axis + 3])) {
      return fmt::format("{} = [{}]: needs x_min < x_max, y_min < y_max, z_min < z_max (mm)", name,
                         fmt::join(box, ", "));
    }
  }
  return std::nullopt;
}

template <int Dim>
std::string FormatPoint(const std::array<double, Dim>& p) {
  return fmt::format("({})", fmt::join(p, ", "));
}

// An instance must be solvable and need a detour, or it is no benchmark. Refuses
// (InputError naming `field`, before any trial) a task whose free cells (axis neighbours, as a
// segment may not pass a blocked corner) do not connect the start's cell to the end's, and one
// whose straight line from start to end touches no blocked cell (its optimum would be that
// line: nothing to plan).
template <int Dim>
void RequireDetourTask(const CellGrid<Dim>& grid, const std::array<double, Dim>& start,
                       const std::array<double, Dim>& end, const std::string& owner,
                       const std::string& field, const std::string& value) {
  const auto show = [](const std::array<double, Dim>& p) {
    return fmt::format("({:.2f})", fmt::join(p, ", "));
  };
  if (!Connected<Dim>(grid, grid.CellOf(start), grid.CellOf(end))) {
    throw InputError(fmt::format(
        "{}.{} = {}: no free path: the free cells do not connect the start {} to the end {} "
        "(deg); move an endpoint or the obstacle",
        owner, field, value, show(start), show(end)));
  }
  std::array<double, Dim> from{}, to{};
  for (int axis = 0; axis < Dim; ++axis) {
    from[axis] = grid.ToGrid(axis, start[axis]);
    to[axis] = grid.ToGrid(axis, end[axis]);
  }
  if (TraverseSegment<Dim>(from, to, [&](const Cell<Dim>& cell) { return grid.Contains(cell); })) {
    throw InputError(fmt::format(
        "{}.{} = {}: the straight line from the start {} to the end {} (deg) is free, so the "
        "task needs no detour; move the obstacle onto it or change an endpoint",
        owner, field, value, show(start), show(end)));
  }
}

}  // namespace

void DeltaCommonOptions::Bind(OptionList& list) {
  list.Add("base_side", &base_side, "mm, a = s_B: side of the base triangle", Rule::Above(0));
  list.Add("platform_side", &platform_side, "mm, c = s_P: side of the platform triangle",
           Rule::Above(0));
  list.Add("upper_arm", &upper_arm, "mm, d = L: upper arm length", Rule::Above(0));
  list.Add("forearm", &forearm, "mm, e = l: forearm length", Rule::Above(0));
  list.Add("theta_min", &theta_min, "deg, lower drive limit", Rule::Between(-179, 179));
  list.Add("theta_max", &theta_max, "deg, upper drive limit", Rule::Between(-179, 180));
  list.Add("min_singularity", &min_singularity,
           "least singularity measure min(serial, parallel) of a pose", Rule::Between(0, 0.99));
  list.Add("cell_mm", &cell_mm, "mm, cell size of A_P and A'_P", Rule::Between(2, 100));
  list.Add("output_box", &output_box,
           "mm, x_min,y_min,z_min,x_max,y_max,z_max of the modelled output space", Rule::Size(6));
  list.Add("obstacle", &obstacle, "mm, x_min,y_min,z_min,x_max,y_max,z_max of the obstacle C",
           Rule::Size(6));
  list.Add("resolution", &resolution, "deg, Delta_j: cell size of A_theta (eq. (4))",
           Rule::Between(0.5, 20));
  list.Add("epsilon", &epsilon, "weight of the Euclidean length, eq. (3)", Rule::AtLeast(0));
  list.Add("p1", &p1, "penalty per unit length of a segment outside, eq. (6)", Rule::AtLeast(0));
  list.Add("p2", &p2, "penalty per segment outside, eq. (6)", Rule::AtLeast(0));
  list.Add("threads", &threads, "threads building the cell sets (same result for any)",
           Rule::Between(1, 256));
  list.AddCheck([this] { return CheckBox(output_box, "output_box"); });
  list.AddCheck([this] { return CheckBox(obstacle, "obstacle"); });
  list.AddCheck([this]() -> std::optional<std::string> {
    if (theta_min < theta_max) return std::nullopt;
    return fmt::format("theta_min = {} must be below theta_max = {}", theta_min, theta_max);
  });
}

DeltaWorkspaceSpec DeltaCommonOptions::ToSpec() const {
  DeltaWorkspaceSpec spec;
  spec.geometry = {base_side, platform_side, upper_arm, forearm};
  spec.output_box = ToBox(output_box);
  spec.cell_size = cell_mm;
  spec.theta_min = theta_min;
  spec.theta_max = theta_max;
  spec.min_singularity = min_singularity;
  spec.obstacle = ToBox(obstacle);
  return spec;
}

void Delta2dOptions::Bind(OptionList& list) {
  list.Add("n", &n, "free vertices of the polyline (p = 2n parameters)", Rule::Between(1, 100));
  list.Add("start", &start, "deg, (theta2, theta3) of the first vertex", Rule::Size(2));
  list.Add("end", &end, "deg, (theta2, theta3) of the last vertex", Rule::Size(2));
  list.Add("theta1", &theta1, "deg, the slice theta1 = const", Rule::Between(-179, 180));
  DeltaCommonOptions::Bind(list);
  list.AddCheck([this]() -> std::optional<std::string> {
    if (theta1 >= theta_min && theta1 <= theta_max) return std::nullopt;
    return fmt::format("theta1 = {}: must be in the drive range [{}, {}] deg", theta1, theta_min,
                       theta_max);
  });
}

void Delta3dOptions::Bind(OptionList& list) {
  list.Add("n", &n, "free vertices of the polyline (p = 3n parameters)", Rule::Between(1, 100));
  list.Add("start", &start, "mm, platform position of the first vertex", Rule::Size(3));
  list.Add("end", &end, "mm, platform position of the last vertex", Rule::Size(3));
  DeltaCommonOptions::Bind(list);
}

template <int Dim>
Bounds MemberBounds(const CellGrid<Dim>& grid, int n) {
  std::array<int, Dim> low, high;
  low.fill(std::numeric_limits<int>::max());
  high.fill(std::numeric_limits<int>::min());
  grid.ForEachMember([&](const Cell<Dim>& cell) {
    for (int axis = 0; axis < Dim; ++axis) {
      low[axis] = std::min(low[axis], cell[axis]);
      high[axis] = std::max(high[axis], cell[axis]);
    }
  });
  if (low[0] > high[0]) throw InputError("the workspace has no cells: nothing to plan in");
  Bounds bounds;
  for (int vertex = 0; vertex < n; ++vertex) {
    for (int axis = 0; axis < Dim; ++axis) {
      bounds.lower.push_back(grid.FromGrid(axis, low[axis]));
      bounds.upper.push_back(grid.FromGrid(axis, high[axis] + 1));
    }
  }
  return bounds;
}

template <int Dim>
void RequireInside(const CellGrid<Dim>& grid, const std::array<double, Dim>& point,
                   const std::string& owner, const std::string& field, const std::string& unit,
                   const std::function<std::string(const std::array<double, Dim>&)>& explain) {
  std::array<double, Dim> u{};
  for (int axis = 0; axis < Dim; ++axis) u[axis] = grid.ToGrid(axis, point[axis]);
  std::optional<Cell<Dim>> outside;
  // The cells a zero-length segment at the point touches: all of them must be free, or every
  // trajectory through the point would be refused.
  TraverseSegment<Dim>(u, u, [&](const Cell<Dim>& cell) {
    if (grid.Contains(cell)) return true;
    outside = cell;
    return false;
  });
  if (!outside) return;
  std::string why;
  if (!grid.InRange(*outside)) {
    why = fmt::format("outside the grid {} to {} {}", FormatPoint<Dim>(grid.lower()),
                      FormatPoint<Dim>(grid.upper()), unit);
  } else {
    std::array<double, Dim> centre{};
    for (int axis = 0; axis < Dim; ++axis) centre[axis] = grid.CellCentre(axis, (*outside)[axis]);
    why = fmt::format("it touches a cell outside the workspace, centre {} {}: {}",
                      FormatPoint<Dim>(centre), unit, explain(centre));
  }
  throw InputError(
      fmt::format("{}.{} = {} {}: {}", owner, field, FormatPoint<Dim>(point), unit, why));
}

template Bounds MemberBounds<2>(const CellGrid<2>&, int);
template Bounds MemberBounds<3>(const CellGrid<3>&, int);
template void RequireInside<2>(const CellGrid<2>&, const std::array<double, 2>&, const std::string&,
                               const std::string&, const std::string&,
                               const std::function<std::string(const std::array<double, 2>&)>&);
template void RequireInside<3>(const CellGrid<3>&, const std::array<double, 3>&, const std::string&,
                               const std::string&, const std::string&,
                               const std::function<std::string(const std::array<double, 3>&)>&);

// What delta2d and delta3d share

template <int Dim>
DeltaTask<Dim>::DeltaTask(std::string name, std::string joint_description,
                          std::unique_ptr<DeltaWorkspace> output, CellGrid<Dim> joint,
                          const Point& start, const Point& end, int free_vertices,
                          const CostWeights& weights, Bounds bounds)
    : GridTrajectoryProblem<Dim>(std::move(name), std::move(joint), start, end, free_vertices,
                                 weights, std::move(bounds), "deg"),
      output_(std::move(output)),
      joint_description_(std::move(joint_description)) {}

template <int Dim>
std::vector<NamedGrid> DeltaTask<Dim>::Grids() const {
  return {{"A_theta", "deg", joint_description_, &this->workspace()},
          {"A_P", "mm", "output workspace without the obstacle", &output_->reachable()},
          {"A_P_free", "mm", "A'_P = A_P minus the obstacle C", &output_->free()}};
}

template <int Dim>
std::vector<ProblemParameter> DeltaTask<Dim>::DescribeWith(
    std::vector<ProblemParameter> own) const {
  auto parameters = GridTrajectoryProblem<Dim>::Describe();
  parameters.insert(parameters.end(), own.begin(), own.end());
  parameters.push_back({"obstacle", output_->spec().obstacle.ToString(), "mm", "the obstacle C"});
  return parameters;
}

template <int Dim>
void DeltaTask<Dim>::UseCommittedReference(const nlohmann::json& options) {
  if (const auto reference = FindCommittedReference(this->name(), options))
    this->set_best_known_value(reference->ub);
}

template class DeltaTask<2>;
template class DeltaTask<3>;

// C_theta's description in task.json.
constexpr const char* kObstacleImageDescription =
    "the obstacle's image: drive angles that put the platform in a cell of A_P touching C (not in "
    "the cost's workspace)";

// delta2d

std::unique_ptr<Delta2dProblem> Delta2dProblem::Create(const Delta2dOptions& options) {
  auto output = std::make_unique<DeltaWorkspace>(options.ToSpec(), options.threads);
  CellGrid<2> joint = output->JointSlice(options.theta1, options.resolution, options.threads);
  const Point start{options.start[0], options.start[1]};
  const Point end{options.end[0], options.end[1]};
  const DeltaWorkspace& workspace = *output;
  const auto explain = [&](const Point& q) {
    return workspace.ExplainJoints(Eigen::Vector3d(DegreesToRadians(options.theta1),
                                                   DegreesToRadians(q[0]), DegreesToRadians(q[1])));
  };
  RequireInside<2>(joint, start, "delta2d", "start", "deg", explain);
  RequireInside<2>(joint, end, "delta2d", "end", "deg", explain);
  RequireDetourTask<2>(joint, start, end, "delta2d", "obstacle",
                       fmt::format("[{}] (in the slice theta1 = {} deg)",
                                   fmt::join(options.obstacle, ", "), options.theta1));
  Bounds bounds = MemberBounds(joint, options.n);
  auto problem = std::unique_ptr<Delta2dProblem>(new Delta2dProblem(
      "delta2d", fmt::format("joint workspace, slice theta1 = {} deg", options.theta1),
      std::move(output), std::move(joint), start, end, options.n, options.Weights(),
      std::move(bounds)));
  problem->theta1_ = options.theta1;
  problem->UseCommittedReference(OptionsToJson("delta2d", options));
  return problem;
}

std::vector<ExportGrid> Delta2dProblem::ExportOnlyGrids(int threads) const {
  return {{"C_theta", "deg", kObstacleImageDescription,
           output_->JointSlice(theta1_, workspace().resolution()[0], threads,
                               JointSet::kObstacleImage)}};
}

std::vector<ProblemParameter> Delta2dProblem::Describe() const {
  return DescribeWith({{"theta1", fmt::format("{}", theta1_), "deg", "the slice"}});
}

// delta3d

std::unique_ptr<Delta3dProblem> Delta3dProblem::Create(const Delta3dOptions& options) {
  auto output = std::make_unique<DeltaWorkspace>(options.ToSpec(), options.threads);
  const DeltaWorkspace& workspace = *output;
  // The endpoints are platform positions: each must be in A'_P, and its IK in A_theta.
  const auto to_angles = [&](const std::vector<double>& p, const char* field) {
    const Eigen::Vector3d position(p[0], p[1], p[2]);
    Eigen::Vector3d angles;
    if (workspace.Classify(position, &angles) != PoseStatus::kFree ||
        !workspace.InFreeCell(position)) {
      throw InputError(fmt::format("delta3d.{} = ({}, {}, {}) mm: {}", field, p[0], p[1], p[2],
                                   workspace.Explain(position)));
    }
    return Point{RadiansToDegrees(angles[0]), RadiansToDegrees(angles[1]),
                 RadiansToDegrees(angles[2])};
  };
  const Point start = to_angles(options.start, "start");
  const Point end = to_angles(options.end, "end");
  CellGrid<3> joint = workspace.JointWorkspace(options.resolution, options.threads);
  const auto explain = [&](const Point& q) {
    return workspace.ExplainJoints(
        Eigen::Vector3d(DegreesToRadians(q[0]), DegreesToRadians(q[1]), DegreesToRadians(q[2])));
  };
  RequireInside<3>(joint, start, "delta3d", "start (as drive angles)", "deg", explain);
  RequireInside<3>(joint, end, "delta3d", "end (as drive angles)", "deg", explain);
  RequireDetourTask<3>(joint, start, end, "delta3d", "obstacle",
                       fmt::format("[{}]", fmt::join(options.obstacle, ", ")));
  Bounds bounds = MemberBounds(joint, options.n);
  auto problem = std::unique_ptr<Delta3dProblem>(new Delta3dProblem(
      "delta3d", "joint workspace (theta1, theta2, theta3)", std::move(output), std::move(joint),
      start, end, options.n, options.Weights(), std::move(bounds)));
  problem->start_position_ = {options.start[0], options.start[1], options.start[2]};
  problem->end_position_ = {options.end[0], options.end[1], options.end[2]};
  problem->UseCommittedReference(OptionsToJson("delta3d", options));
  return problem;
}

std::vector<ExportGrid> Delta3dProblem::ExportOnlyGrids(int threads) const {
  return {
      {"C_theta", "deg", kObstacleImageDescription,
       output_->JointWorkspace(workspace().resolution()[0], threads, JointSet::kObstacleImage)}};
}

std::vector<ProblemParameter> Delta3dProblem::Describe() const {
  const auto position = [](const Eigen::Vector3d& p) {
    return FormatPoint<3>({p.x(), p.y(), p.z()});
  };
  return DescribeWith(
      {{"start_position", position(start_position_), "mm", "platform position at the start"},
       {"end_position", position(end_position_), "mm", "platform position at the end"}});
}

void RegisterDeltaTasks(ProblemRegistry& registry) {
  registry.Add(MakeEntry<Problem, Delta2dOptions>(
      "delta2d",
      "delta robot, slice theta1 = 0 of the joint workspace with an obstacle: (theta2, theta3) "
      "from (-70, 20) to (50, 0) deg, n = 3 (paper, Section 4.1)",
      &Delta2dProblem::Create));
  registry.Add(MakeEntry<Problem, Delta3dOptions>(
      "delta3d",
      "delta robot, 3D joint workspace with an obstacle: from the IK of (250, 250, -500) to that "
      "of (-270, -270, -450) mm, n = 3 (paper, Section 4.2)",
      &Delta3dProblem::Create));
}

}  // namespace trajbench
