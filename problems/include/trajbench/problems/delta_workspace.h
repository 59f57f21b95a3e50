#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>

#include "trajbench/problems/cell_grid.h"
#include "trajbench/problems/delta_robot.h"

namespace trajbench {

// A closed axis-aligned box.
struct Box3 {
  Eigen::Vector3d lower;
  Eigen::Vector3d upper;

  bool Contains(const Eigen::Vector3d& p) const {
    return (p.array() >= lower.array()).all() && (p.array() <= upper.array()).all();
  }
  // Whether the interiors of this box and [low, high] overlap.
  bool OverlapsInterior(const Eigen::Vector3d& low, const Eigen::Vector3d& high) const {
    return (low.array() < upper.array()).all() && (high.array() > lower.array()).all();
  }
  std::string ToString() const;  // "[x0, x1] x [y0, y1] x [z0, z1]"
};

// Why a platform position is, or is not, in the free output workspace A'_P; the constraints in
// the order they are tested.
enum class PoseStatus {
  kFree,           // in A'_P
  kOutsideBox,     // outside the modelled box (its top face keeps the platform below the base)
  kUnreachable,    // eq. (1) has no real root for some leg
  kOtherAssembly,  // the platform above the knees: the forward kinematics' other solution
  kDriveLimit,     // a drive angle outside [theta_min, theta_max]
  kNearSingular,   // the singularity measure below the threshold
  kInObstacle,     // inside the obstacle C: in A_P but not in A'_P
};
std::string_view ToString(PoseStatus status);
std::optional<PoseStatus> PoseStatusFromString(std::string_view text);

// Why a drive configuration is, or is not, in the joint workspace A_theta.
enum class JointStatus {
  kFree,              // its FK point's cell is in A'_P
  kNoAssembly,        // the three spheres do not meet: no forward kinematics
  kOtherWorkingMode,  // the IK of its FK point is another root: a knee points inward
  kPoseNotFree,       // its FK point's cell is not in A'_P
};
std::string_view ToString(JointStatus status);
std::optional<JointStatus> JointStatusFromString(std::string_view text);

// Which drive configurations a transfer into joint space keeps.
enum class JointSet {
  kWorkspace,      // A_theta: the FK point's cell is in A'_P
  kObstacleImage,  // the obstacle's image: the FK point's cell is in A_P but not in A'_P
};

// The constraints that define the workspace, with the values chosen for the paper's tasks.
struct DeltaWorkspaceSpec {
  DeltaGeometry geometry;
  // The output-space box that is modelled (mm). x and y hold every pose the drive limits
  // allow; the top, z = -100, keeps the platform at least 100 mm below the base plane, clear of
  // the base plate and the motors.
  Box3 output_box{{-700.0, -700.0, -1000.0}, {700.0, 700.0, -100.0}};
  double cell_size = 10.0;  // mm, the resolution of A_P and A'_P
  // Drive range (deg): -80 lifts an upper arm nearly upright, 100 lowers it just past vertical.
  double theta_min = -80.0;
  double theta_max = 100.0;
  // DeltaJacobian::SingularityMeasure must stay at or above this: 0.15 = sin(8.6 deg) keeps
  // every forearm at least 8.6 deg from lining up with its upper arm (serial singularity) and
  // the forearms that far from coplanar (parallel singularity); 91 % of the poses within the
  // drive limits pass.
  double min_singularity = 0.15;
  // The obstacle C (mm): a block standing on the floor of the modelled space under the robot,
  // 450 x 450 x 700 mm. It blocks the straight joint-space line of both tasks; the platform
  // gets past by lifting over its top (z = -300) or going round its sides.
  Box3 obstacle{{-200.0, -250.0, -1000.0}, {250.0, 200.0, -300.0}};
};

// The output workspace A_P and A'_P = A_P \ C as cell sets (cell centres tested), and the
// transfer into joint space.
class DeltaWorkspace {
 public:
  // Builds A_P and A'_P on up to `threads` threads. Throws InputError for an invalid spec.
  explicit DeltaWorkspace(const DeltaWorkspaceSpec& spec, int threads = 1);

  const DeltaWorkspaceSpec& spec() const { return spec_; }
  const DeltaRobot& robot() const { return robot_; }
  const CellGrid<3>& reachable() const { return reachable_; }  // A_P
  const CellGrid<3>& free() const { return free_; }            // A'_P

  // The constraints at one position (not its cell); with `angles`, the IK found (if any).
  PoseStatus Classify(const Eigen::Vector3d& position, Eigen::Vector3d* angles = nullptr) const;
  // A sentence on why `position` fails, e.g. "inside the obstacle C = [...]".
  std::string Explain(const Eigen::Vector3d& position) const;
  // Whether the cell of `position` is in A'_P.
  bool InFreeCell(const Eigen::Vector3d& position) const;

  // The transfer A'_P -> A_theta at one drive configuration (radians).
  JointStatus ClassifyJoints(const Eigen::Vector3d& angles,
                             Eigen::Vector3d* position = nullptr) const;
  std::string ExplainJoints(const Eigen::Vector3d& angles) const;

  // A_theta over [theta_min, theta_max]^3 in cells of `resolution` degrees (offset
  // k_j = -theta_min, eq. (4)): a cell belongs when ClassifyJoints of its centre is kFree.
  // With JointSet::kObstacleImage, the cells whose FK point lies in a cell of A_P that touches
  // C instead (for figures: disjoint from A_theta, which it would join without the obstacle).
  CellGrid<3> JointWorkspace(double resolution, int threads = 1,
                             JointSet set = JointSet::kWorkspace) const;
  // The slice theta_1 = `theta1` (deg) of A_theta (or of the obstacle's image), over
  // (theta_2, theta_3).
  CellGrid<2> JointSlice(double theta1, double resolution, int threads = 1,
                         JointSet set = JointSet::kWorkspace) const;

 private:
  // ClassifyJoints from each leg's knee A_i and knee velocity dA_i/dtheta_i, which depend on
  // theta_i alone (so the transfer can tabulate them per cell index).
  JointStatus ClassifyKnees(const Eigen::Vector3d knee[3], const Eigen::Vector3d velocity[3],
                            Eigen::Vector3d* position) const;
  // Whether a transfer that keeps `set` keeps a configuration with this status and FK point.
  bool Keeps(JointSet set, JointStatus status, const Eigen::Vector3d& position) const;

  DeltaWorkspaceSpec spec_;
  DeltaRobot robot_;
  CellGrid<3> reachable_;
  CellGrid<3> free_;
};

}  // namespace trajbench
