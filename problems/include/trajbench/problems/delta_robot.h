#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <optional>
#include <string>

namespace trajbench {

// The dimensions of a delta robot, in the notation of R. L. Williams II, "The Delta Parallel
// Robot: Kinematics Solutions", and of the paper's eq. (1) (a, c, d, e). All in mm.
struct DeltaGeometry {
  double base_side = 400.0;      // a = s_B: side of the base triangle of the drive joints
  double platform_side = 100.0;  // c = s_P: side of the platform triangle of the ball joints
  double upper_arm = 300.0;      // d = L: drive joint to knee
  double forearm = 700.0;        // e = l: knee to platform joint (the parallelogram's length)

  // The ABB FlexPicker IRB 340 of Williams' numeric examples.
  static DeltaGeometry Irb340() { return {567.0, 76.0, 524.0, 1244.0}; }
  // Throws InputError unless every length is positive and finite.
  void Validate(const std::string& owner) const;
};

// The velocity relation of the three loop closures |P + P_i - A_i(theta_i)| = l:
// forearms * dP = diag(drives) * dtheta, with row i of `forearms` the forearm vector
// s_i = P + P_i - A_i (mm) and drives_i = s_i . dA_i/dtheta_i (mm^2/rad).
struct DeltaJacobian {
  Eigen::Matrix3d forearms;
  Eigen::Matrix3d knee_velocities;  // row i: dA_i/dtheta_i (mm/rad)
  Eigen::Vector3d drives;

  // dP/dtheta (mm/rad), or nothing where the forearms are (numerically) coplanar.
  std::optional<Eigen::Matrix3d> Forward() const;
  // Distance from a serial (type 1) singularity: min_i |cos| of the angle between forearm i
  // and its knee's velocity, drives_i / (|s_i| |dA_i/dtheta_i|). In [0, 1]; 0 where a forearm
  // lines up with its upper arm (the edge of the reach: the drive loses control of P).
  double SerialMeasure() const;
  // Distance from a parallel (type 2) singularity: |u_1 . (u_2 x u_3)| of the unit forearms.
  // In [0, 1]; 0 where the forearms are coplanar (the platform gains a free motion).
  double ParallelMeasure() const;
  // sigma_min / sigma_max of dP/dtheta, in [0, 1] (dimensionless: one unit, mm/rad): 0 at both
  // kinds of singularity, but blind to a serial one that all three legs reach together.
  double Conditioning() const;
  // The workspace's singularity measure: min(SerialMeasure(), ParallelMeasure()).
  double SingularityMeasure() const { return std::min(SerialMeasure(), ParallelMeasure()); }
  // Whether every knee points outward, the working mode of the IK's root: drives_i > 0. (The
  // loop-closure function of leg i has derivative -2 drives_i in theta_i; its two roots have
  // derivatives of opposite signs, and the knee-out one the positive drives_i.)
  bool KneesOut() const { return (drives.array() > 0.0).all(); }
};

// The lower of the two points at distance `radius` from three centres (the platform centre of
// the three-sphere forward kinematics), or nothing when the spheres do not meet or the centres
// are (nearly) collinear. `scale` is the size below which distances count as zero, divided by
// 1e-12.
std::optional<Eigen::Vector3d> LowerSphereIntersection(const Eigen::Vector3d& c0,
                                                       const Eigen::Vector3d& c1,
                                                       const Eigen::Vector3d& c2, double radius,
                                                       double scale);

// Kinematics in Williams' frame: origin at the centre of the base triangle, z up, the
// platform below (z < 0); leg 1 points along -y, legs 2 and 3 at +-120 degrees from it.
// Drive angles theta_i are in radians, measured from the base plane, positive downward:
// theta = 0 is an upper arm lying horizontally outward, theta > 0 lowers the knee.
class DeltaRobot {
 public:
  explicit DeltaRobot(const DeltaGeometry& geometry = {});

  const DeltaGeometry& geometry() const { return geometry_; }

  // Eq. (1). Of the two roots of the half-angle quadratic, the one with the minus sign: the
  // knee-out solution (the knee outside the circle of the drive joints), the one used by
  // Williams. Nothing when a leg cannot reach p (negative discriminant): never a NaN.
  std::optional<Eigen::Vector3d> InverseKinematics(const Eigen::Vector3d& position) const;
  // Leg `leg` (0, 1, 2) of eq. (1); `other_root` gives the knee-in (plus-sign) root.
  std::optional<double> LegAngle(int leg, const Eigen::Vector3d& position,
                                 bool other_root = false) const;

  // The three-sphere intersection in closed form: the platform centre lies at distance l from
  // each knee shifted by its platform offset, A_i - P_i. Of the two intersections, the lower
  // one (below the knees, as the robot is assembled). Nothing when the spheres do not meet.
  std::optional<Eigen::Vector3d> ForwardKinematics(const Eigen::Vector3d& angles) const;

  // The knee A_i (mm) of leg `leg` at drive angle theta (rad), and dA_i/dtheta_i (mm/rad).
  Eigen::Vector3d Knee(int leg, double theta) const;
  Eigen::Vector3d KneeVelocity(int leg, double theta) const;
  // The drive joint B_i and the platform offset P_i (mm) of leg `leg`.
  Eigen::Vector3d DriveJoint(int leg) const { return drive_joint_[leg]; }
  Eigen::Vector3d PlatformOffset(int leg) const { return platform_offset_[leg]; }

  // The Jacobian at a consistent pair (angles, position).
  DeltaJacobian Jacobian(const Eigen::Vector3d& angles, const Eigen::Vector3d& position) const;

 private:
  DeltaGeometry geometry_;
  Eigen::Vector3d drive_joint_[3];      // B_i in the base frame
  Eigen::Vector3d platform_offset_[3];  // P_i in the platform frame (parallel to the base)
  Eigen::Vector3d leg_direction_[3];    // unit, horizontal, outward from the centre
};

double DegreesToRadians(double degrees);
double RadiansToDegrees(double radians);

}  // namespace trajbench
