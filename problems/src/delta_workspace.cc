#include "trajbench/problems/delta_workspace.h"

#include <fmt/format.h>

#include <cmath>

#include "trajbench/core/detail/enum_names.h"
#include "trajbench/core/error.h"

namespace trajbench {
namespace {

constexpr auto kPoseNames =
    detail::EnumNames<PoseStatus>("free", "outside_box", "unreachable", "other_assembly",
                                  "drive_limit", "near_singular", "in_obstacle");
constexpr auto kJointNames =
    detail::EnumNames<JointStatus>("free", "no_assembly", "other_working_mode", "pose_not_free");

// A pose is the forward kinematics' own when FK(IK(p)) returns p (to rounding: 1e-9 reached).
constexpr double kAssemblyTolerance = 1e-6;  // mm

std::string FormatPoint(const Eigen::Vector3d& p) {
  return fmt::format("({:.6g}, {:.6g}, {:.6g})", p.x(), p.y(), p.z());
}

void ValidateBox(const Box3& box, const std::string& name) {
  for (int axis = 0; axis < 3; ++axis) {
    if (!(std::isfinite(box.lower[axis]) && std::isfinite(box.upper[axis]) &&
          box.lower[axis] < box.upper[axis])) {
      throw InputError(
          fmt::format("{} = {}: needs finite lower < upper on every axis", name, box.ToString()));
    }
  }
}

}  // namespace

std::string Box3::ToString() const {
  return fmt::format("[{:g}, {:g}] x [{:g}, {:g}] x [{:g}, {:g}]", lower.x(), upper.x(), lower.y(),
                     upper.y(), lower.z(), upper.z());
}

std::string_view ToString(PoseStatus status) { return kPoseNames.NameOf(status); }

std::optional<PoseStatus> PoseStatusFromString(std::string_view text) {
  return kPoseNames.ValueOf(text);
}

std::string_view ToString(JointStatus status) { return kJointNames.NameOf(status); }

std::optional<JointStatus> JointStatusFromString(std::string_view text) {
  return kJointNames.ValueOf(text);
}

DeltaWorkspace::DeltaWorkspace(const DeltaWorkspaceSpec& spec, int threads)
    : spec_(spec), robot_(spec.geometry) {
  spec.geometry.Validate("geometry");
  ValidateBox(spec.output_box, "output_box");
  ValidateBox(spec.obstacle, "obstacle");
  if (!(spec.cell_size > 0.0 && std::isfinite(spec.cell_size)))
    throw InputError(fmt::format("cell_mm = {}: must be > 0", spec.cell_size));
  if (!(spec.theta_min < spec.theta_max && spec.theta_min > -180.0 && spec.theta_max <= 180.0)) {
    throw InputError(
        fmt::format("theta_min = {}, theta_max = {}: need -180 < theta_min < "
                    "theta_max <= 180 (deg)",
                    spec.theta_min, spec.theta_max));
  }
  if (!(spec.min_singularity >= 0.0 && spec.min_singularity < 1.0))
    throw InputError(fmt::format("min_singularity = {}: must be in [0, 1)", spec.min_singularity));
  const double size = spec.cell_size;
  reachable_ = CellGrid<3>::Covering(
      {spec.output_box.lower.x(), spec.output_box.lower.y(), spec.output_box.lower.z()},
      {spec.output_box.upper.x(), spec.output_box.upper.y(), spec.output_box.upper.z()},
      {size, size, size});
  // A_P: the constraints at each cell's centre.
  reachable_.Fill(
      [&](const Cell<3>& cell) {
        const Eigen::Vector3d centre(reachable_.CellCentre(0, cell[0]),
                                     reachable_.CellCentre(1, cell[1]),
                                     reachable_.CellCentre(2, cell[2]));
        const PoseStatus status = Classify(centre);
        return status == PoseStatus::kFree || status == PoseStatus::kInObstacle;
      },
      threads);
  // A'_P = A_P \ C: every cell that shares interior with the obstacle is removed, so a cell
  // only partly inside C counts as blocked.
  free_ = reachable_;
  reachable_.ForEachMember([&](const Cell<3>& cell) {
    const Eigen::Vector3d low(reachable_.FromGrid(0, cell[0]), reachable_.FromGrid(1, cell[1]),
                              reachable_.FromGrid(2, cell[2]));
    const Eigen::Vector3d high = low + Eigen::Vector3d::Constant(size);
    if (spec_.obstacle.OverlapsInterior(low, high)) free_.Set(cell, false);
  });
}

PoseStatus DeltaWorkspace::Classify(const Eigen::Vector3d& position,
                                    Eigen::Vector3d* angles) const {
  if (!spec_.output_box.Contains(position)) return PoseStatus::kOutsideBox;
  const auto solution = robot_.InverseKinematics(position);
  if (!solution) return PoseStatus::kUnreachable;
  if (angles) *angles = *solution;
  // The forward kinematics takes the lower of its two solutions (the platform below the plane of
  // the knees); a pose at the upper one is another assembly, which A_theta cannot hold.
  const auto assembled = robot_.ForwardKinematics(*solution);
  if (!assembled || (*assembled - position).norm() > kAssemblyTolerance)
    return PoseStatus::kOtherAssembly;
  const double low = DegreesToRadians(spec_.theta_min), high = DegreesToRadians(spec_.theta_max);
  for (int leg = 0; leg < 3; ++leg) {
    if ((*solution)[leg] < low || (*solution)[leg] > high) return PoseStatus::kDriveLimit;
  }
  if (robot_.Jacobian(*solution, position).SingularityMeasure() < spec_.min_singularity)
    return PoseStatus::kNearSingular;
  if (spec_.obstacle.Contains(position)) return PoseStatus::kInObstacle;
  return PoseStatus::kFree;
}

std::string DeltaWorkspace::Explain(const Eigen::Vector3d& position) const {
  Eigen::Vector3d angles = Eigen::Vector3d::Zero();
  switch (Classify(position, &angles)) {
    case PoseStatus::kFree:
      return InFreeCell(position)
                 ? "in the free workspace A'_P"
                 : "in a cell of A_P that touches the obstacle C = " + spec_.obstacle.ToString();
    case PoseStatus::kOutsideBox:
      return "outside the modelled output box " + spec_.output_box.ToString() + " mm";
    case PoseStatus::kUnreachable:
      return "unreachable: the inverse kinematics (eq. (1)) has no real solution";
    case PoseStatus::kDriveLimit:
      return fmt::format("a drive angle of ({:.4g}, {:.4g}, {:.4g}) deg is outside [{}, {}] deg",
                         RadiansToDegrees(angles[0]), RadiansToDegrees(angles[1]),
                         RadiansToDegrees(angles[2]), spec_.theta_min, spec_.theta_max);
    case PoseStatus::kOtherAssembly:
      return "the platform is above the plane of the knees: the other assembly of the forward "
             "kinematics";
    case PoseStatus::kNearSingular: {
      const DeltaJacobian jacobian = robot_.Jacobian(angles, position);
      return fmt::format("near a singularity: measure {:.3g} < {} (serial {:.3g}, parallel {:.3g})",
                         jacobian.SingularityMeasure(), spec_.min_singularity,
                         jacobian.SerialMeasure(), jacobian.ParallelMeasure());
    }
    case PoseStatus::kInObstacle:
      return "inside the obstacle C = " + spec_.obstacle.ToString() + " mm";
  }
  return "unknown";
}

bool DeltaWorkspace::InFreeCell(const Eigen::Vector3d& position) const {
  if (!position.allFinite()) return false;
  return free_.Contains(free_.CellOf({position.x(), position.y(), position.z()}));
}

JointStatus DeltaWorkspace::ClassifyKnees(const Eigen::Vector3d knee[3],
                                          const Eigen::Vector3d velocity[3],
                                          Eigen::Vector3d* position) const {
  Eigen::Vector3d centre[3];
  for (int leg = 0; leg < 3; ++leg) centre[leg] = knee[leg] - robot_.PlatformOffset(leg);
  const DeltaGeometry& g = robot_.geometry();
  const auto pose =
      LowerSphereIntersection(centre[0], centre[1], centre[2], g.forearm, g.upper_arm + g.forearm);
  if (!pose) return JointStatus::kNoAssembly;
  if (position) *position = *pose;
  // The IK returns the knee-out root; a configuration with a knee inward is another working
  // mode, reachable only through a serial singularity (DeltaJacobian::KneesOut).
  for (int leg = 0; leg < 3; ++leg) {
    const Eigen::Vector3d forearm = *pose + robot_.PlatformOffset(leg) - knee[leg];
    if (!(forearm.dot(velocity[leg]) > 0.0)) return JointStatus::kOtherWorkingMode;
  }
  return InFreeCell(*pose) ? JointStatus::kFree : JointStatus::kPoseNotFree;
}

JointStatus DeltaWorkspace::ClassifyJoints(const Eigen::Vector3d& angles,
                                           Eigen::Vector3d* position) const {
  Eigen::Vector3d knee[3], velocity[3];
  for (int leg = 0; leg < 3; ++leg) {
    knee[leg] = robot_.Knee(leg, angles[leg]);
    velocity[leg] = robot_.KneeVelocity(leg, angles[leg]);
  }
  return ClassifyKnees(knee, velocity, position);
}

std::string DeltaWorkspace::ExplainJoints(const Eigen::Vector3d& angles) const {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  switch (ClassifyJoints(angles, &position)) {
    case JointStatus::kFree:
      return "in the joint workspace A_theta";
    case JointStatus::kNoAssembly:
      return "no forward kinematics: the forearms cannot close the loop";
    case JointStatus::kOtherWorkingMode:
      return "another working mode: a knee points inward at FK point " + FormatPoint(position) +
             " mm";
    case JointStatus::kPoseNotFree:
      return "its FK point " + FormatPoint(position) + " mm is " +
             (Classify(position) == PoseStatus::kFree ? std::string("in a cell outside A'_P")
                                                      : Explain(position));
  }
  return "unknown";
}

bool DeltaWorkspace::Keeps(JointSet set, JointStatus status,
                           const Eigen::Vector3d& position) const {
  if (set == JointSet::kWorkspace) return status == JointStatus::kFree;
  return status == JointStatus::kPoseNotFree && position.allFinite() &&
         reachable_.Contains(reachable_.CellOf({position.x(), position.y(), position.z()})) &&
         !InFreeCell(position);
}

CellGrid<3> DeltaWorkspace::JointWorkspace(double resolution, int threads, JointSet set) const {
  CellGrid<3> grid = CellGrid<3>::Covering({spec_.theta_min, spec_.theta_min, spec_.theta_min},
                                           {spec_.theta_max, spec_.theta_max, spec_.theta_max},
                                           {resolution, resolution, resolution});
  // A knee depends on its own drive angle only: tabulate knees and knee velocities per leg and
  // cell index, so that each cell costs one sphere intersection and no trigonometry.
  std::vector<Eigen::Vector3d> knees[3], velocities[3];
  for (int leg = 0; leg < 3; ++leg) {
    for (int i = 0; i < grid.size()[leg]; ++i) {
      const double theta = DegreesToRadians(grid.CellCentre(leg, i));
      knees[leg].push_back(robot_.Knee(leg, theta));
      velocities[leg].push_back(robot_.KneeVelocity(leg, theta));
    }
  }
  grid.Fill(
      [&](const Cell<3>& cell) {
        const Eigen::Vector3d knee[3] = {knees[0][cell[0]], knees[1][cell[1]], knees[2][cell[2]]};
        const Eigen::Vector3d velocity[3] = {velocities[0][cell[0]], velocities[1][cell[1]],
                                             velocities[2][cell[2]]};
        Eigen::Vector3d position = Eigen::Vector3d::Zero();
        const JointStatus status = ClassifyKnees(knee, velocity, &position);
        return Keeps(set, status, position);
      },
      threads);
  return grid;
}

CellGrid<2> DeltaWorkspace::JointSlice(double theta1, double resolution, int threads,
                                       JointSet set) const {
  CellGrid<2> grid =
      CellGrid<2>::Covering({spec_.theta_min, spec_.theta_min}, {spec_.theta_max, spec_.theta_max},
                            {resolution, resolution});
  const double theta1_radians = DegreesToRadians(theta1);
  grid.Fill(
      [&](const Cell<2>& cell) {
        const Eigen::Vector3d angles(theta1_radians, DegreesToRadians(grid.CellCentre(0, cell[0])),
                                     DegreesToRadians(grid.CellCentre(1, cell[1])));
        Eigen::Vector3d position = Eigen::Vector3d::Zero();
        const JointStatus status = ClassifyJoints(angles, &position);
        return Keeps(set, status, position);
      },
      threads);
  return grid;
}

}  // namespace trajbench
