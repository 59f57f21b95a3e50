#include "trajbench/problems/delta_robot.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "trajbench/core/error.h"

namespace trajbench {
namespace {

constexpr double kSqrt3 = std::numbers::sqrt3;

double WrapAngle(double radians) {
  // Into (-pi, pi]: 2 atan2 returns (-2 pi, 2 pi].
  if (radians > std::numbers::pi) return radians - 2.0 * std::numbers::pi;
  if (radians <= -std::numbers::pi) return radians + 2.0 * std::numbers::pi;
  return radians;
}

}  // namespace

double DegreesToRadians(double degrees) { return degrees * (std::numbers::pi / 180.0); }
double RadiansToDegrees(double radians) { return radians * (180.0 / std::numbers::pi); }

void DeltaGeometry::Validate(const std::string& owner) const {
  const std::pair<const char*, double> lengths[] = {{"base_side", base_side},
                                                    {"platform_side", platform_side},
                                                    {"upper_arm", upper_arm},
                                                    {"forearm", forearm}};
  for (const auto& [name, value] : lengths) {
    if (!(std::isfinite(value) && value > 0.0))
      throw InputError(fmt::format("{}.{} = {}: must be > 0 (mm)", owner, name, value));
  }
}

DeltaRobot::DeltaRobot(const DeltaGeometry& geometry) : geometry_(geometry) {
  // Williams: w_B = sqrt(3)/6 s_B (centre to side of the base), u_P = sqrt(3)/3 s_P (centre to
  // vertex of the platform). B_i = w_B u_i and P_i = u_P u_i along each leg's outward unit u_i.
  const double base_inradius = kSqrt3 / 6.0 * geometry.base_side;
  const double platform_circumradius = kSqrt3 / 3.0 * geometry.platform_side;
  leg_direction_[0] = {0.0, -1.0, 0.0};
  leg_direction_[1] = {kSqrt3 / 2.0, 0.5, 0.0};
  leg_direction_[2] = {-kSqrt3 / 2.0, 0.5, 0.0};
  for (int leg = 0; leg < 3; ++leg) {
    drive_joint_[leg] = base_inradius * leg_direction_[leg];
    platform_offset_[leg] = platform_circumradius * leg_direction_[leg];
  }
}

std::optional<double> DeltaRobot::LegAngle(int leg, const Eigen::Vector3d& position,
                                           bool other_root) const {
  const double a = geometry_.base_side, c = geometry_.platform_side;
  const double d = geometry_.upper_arm, e = geometry_.forearm;
  const double x = position.x(), y = position.y(), z = position.z();
  // Eq. (1) with the paper's (Williams') coefficients.
  const double q1 = (a - 2.0 * c) / (2.0 * kSqrt3);
  const double q2 = (2.0 * c - a) / 4.0;
  const double q3 = (2.0 * c - a) / (4.0 * kSqrt3);
  const double v = x * x + y * y + z * z + d * d;
  const double f = 2.0 * z * d;
  double E = 0.0, G = 0.0;
  switch (leg) {
    case 0:
      E = 2.0 * d * (y + q1);
      G = v + q1 * q1 + 2.0 * y * q1 - e * e;
      break;
    case 1:
      E = -d * (kSqrt3 * (x + q2) + y + q3);
      G = v + q2 * q2 + q3 * q3 + 2.0 * (x * q2 + y * q3) - e * e;
      break;
    default:
      E = d * (kSqrt3 * (x - q2) - y - q3);
      G = v + q2 * q2 + q3 * q3 + 2.0 * (y * q3 - x * q2) - e * e;
      break;
  }
  // E cos(theta) + F sin(theta) + G = 0; with t = tan(theta / 2) it is the quadratic
  // (G - E) t^2 + 2 F t + (G + E) = 0, t = (-F -+ sqrt(E^2 + F^2 - G^2)) / (G - E). (The
  // paper prints E^2 + F^2 + G^2 under the root, a typo: the discriminant has -G^2.)
  const double discriminant = E * E + f * f - G * G;
  if (!(discriminant >= 0.0)) return std::nullopt;
  const double root = std::sqrt(discriminant);
  // The same roots in the conjugate form t = (G + E) / (-F +- sqrt(...)), which has no
  // division by G - E (zero where the knee-in root passes through 180 degrees).
  const double denominator = other_root ? -f - root : root - f;
  if (denominator == 0.0 && G + E == 0.0) return std::nullopt;  // a degenerate 0/0
  return WrapAngle(2.0 * std::atan2(G + E, denominator));
}

std::optional<Eigen::Vector3d> DeltaRobot::InverseKinematics(
    const Eigen::Vector3d& position) const {
  Eigen::Vector3d angles;
  for (int leg = 0; leg < 3; ++leg) {
    const auto angle = LegAngle(leg, position);
    if (!angle) return std::nullopt;
    angles[leg] = *angle;
  }
  return angles;
}

Eigen::Vector3d DeltaRobot::Knee(int leg, double theta) const {
  const double arm = geometry_.upper_arm;
  return drive_joint_[leg] + arm * std::cos(theta) * leg_direction_[leg] -
         Eigen::Vector3d(0.0, 0.0, arm * std::sin(theta));
}

Eigen::Vector3d DeltaRobot::KneeVelocity(int leg, double theta) const {
  const double arm = geometry_.upper_arm;
  return arm *
         (-std::sin(theta) * leg_direction_[leg] - Eigen::Vector3d(0.0, 0.0, std::cos(theta)));
}

std::optional<Eigen::Vector3d> LowerSphereIntersection(const Eigen::Vector3d& c0,
                                                       const Eigen::Vector3d& c1,
                                                       const Eigen::Vector3d& c2, double radius,
                                                       double scale) {
  // Trilateration in the frame of the three centres: e_x towards c1, e_y in their plane, e_z
  // normal to it. With equal radii r the point is at x = |c1 - c0| / 2,
  // y = (i^2 + j^2) / (2 j) - i x / j, z = +-sqrt(r^2 - x^2 - y^2).
  const Eigen::Vector3d to_second = c1 - c0;
  const Eigen::Vector3d to_third = c2 - c0;
  const double separation = to_second.norm();
  if (!(separation > 1e-12 * scale)) return std::nullopt;
  const Eigen::Vector3d ex = to_second / separation;
  const double i = ex.dot(to_third);
  Eigen::Vector3d ey = to_third - i * ex;
  const double j = ey.norm();
  if (!(j > 1e-12 * scale)) return std::nullopt;  // collinear centres
  ey /= j;
  const Eigen::Vector3d ez = ex.cross(ey);
  const double px = separation / 2.0;
  const double py = (i * i + j * j) / (2.0 * j) - i * px / j;
  const double pz_squared = radius * radius - px * px - py * py;
  if (!(pz_squared >= 0.0)) return std::nullopt;
  const double pz = std::sqrt(pz_squared);
  const Eigen::Vector3d in_plane = c0 + px * ex + py * ey;
  // The lower of in_plane +- pz e_z.
  return ez.z() > 0.0 ? Eigen::Vector3d(in_plane - pz * ez) : Eigen::Vector3d(in_plane + pz * ez);
}

std::optional<Eigen::Vector3d> DeltaRobot::ForwardKinematics(const Eigen::Vector3d& angles) const {
  // The platform centre lies at distance l from each knee shifted by its platform offset.
  Eigen::Vector3d centre[3];
  for (int leg = 0; leg < 3; ++leg) centre[leg] = Knee(leg, angles[leg]) - platform_offset_[leg];
  return LowerSphereIntersection(centre[0], centre[1], centre[2], geometry_.forearm,
                                 geometry_.upper_arm + geometry_.forearm);
}

DeltaJacobian DeltaRobot::Jacobian(const Eigen::Vector3d& angles,
                                   const Eigen::Vector3d& position) const {
  DeltaJacobian jacobian;
  for (int leg = 0; leg < 3; ++leg) {
    const double theta = angles[leg];
    const Eigen::Vector3d forearm = position + platform_offset_[leg] - Knee(leg, theta);
    const Eigen::Vector3d knee_velocity = KneeVelocity(leg, theta);
    jacobian.forearms.row(leg) = forearm.transpose();
    jacobian.knee_velocities.row(leg) = knee_velocity.transpose();
    jacobian.drives[leg] = forearm.dot(knee_velocity);
  }
  return jacobian;
}

std::optional<Eigen::Matrix3d> DeltaJacobian::Forward() const {
  const double volume = forearms.row(0).norm() * forearms.row(1).norm() * forearms.row(2).norm();
  const double determinant = forearms.determinant();
  if (!(std::abs(determinant) > 1e-12 * volume)) return std::nullopt;
  return Eigen::Matrix3d(forearms.inverse() * drives.asDiagonal());
}

double DeltaJacobian::SerialMeasure() const {
  double measure = 1.0;
  for (int leg = 0; leg < 3; ++leg) {
    const double lengths = forearms.row(leg).norm() * knee_velocities.row(leg).norm();
    measure = std::min(measure, lengths > 0.0 ? std::abs(drives[leg]) / lengths : 0.0);
  }
  return measure;
}

double DeltaJacobian::ParallelMeasure() const {
  const double lengths = forearms.row(0).norm() * forearms.row(1).norm() * forearms.row(2).norm();
  return lengths > 0.0 ? std::abs(forearms.determinant()) / lengths : 0.0;
}

double DeltaJacobian::Conditioning() const {
  const auto forward = Forward();
  if (!forward) return 0.0;
  // The singular values are the square roots of the eigenvalues of J^T J (closed form for 3x3,
  // ascending).
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(forward->transpose() * *forward, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d eigenvalues = solver.eigenvalues();
  if (!(eigenvalues[2] > 0.0)) return 0.0;
  return std::sqrt(std::max(eigenvalues[0], 0.0) / eigenvalues[2]);
}

}  // namespace trajbench
