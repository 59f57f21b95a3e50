#include "trajbench/problems/delta_robot.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "trajbench/core/error.h"
#include "trajbench/core/rng.h"

namespace trajbench {
namespace {

Eigen::Vector3d Degrees(const Eigen::Vector3d& radians) {
  return radians.unaryExpr([](double r) { return RadiansToDegrees(r); });
}
Eigen::Vector3d Radians(const Eigen::Vector3d& degrees) {
  return degrees.unaryExpr([](double d) { return DegreesToRadians(d); });
}

// Golden values: /usr/bin/python3 tests/problems/delta_kinematics_reference.py (scipy root
// finding on the loop-closure equations, independent of eq. (1) and of the closed-form FK).
TEST(DeltaRobot, ReproducesWilliamsIrb340Examples) {
  const DeltaRobot irb(DeltaGeometry::Irb340());
  // Williams' inverse example: P = (0, 0, -900) mm gives -20.5 deg on every leg.
  const auto centre = irb.InverseKinematics({0, 0, -900});
  ASSERT_TRUE(centre);
  for (int leg = 0; leg < 3; ++leg) EXPECT_NEAR(Degrees(*centre)[leg], -20.54727814878431, 1e-9);
  const auto off_axis = irb.InverseKinematics({300, -500, -1100});
  ASSERT_TRUE(off_axis);
  EXPECT_NEAR(Degrees(*off_axis)[0], -10.979705749851743, 1e-9);
  EXPECT_NEAR(Degrees(*off_axis)[1], 20.157330639847547, 1e-9);
  EXPECT_NEAR(Degrees(*off_axis)[2], 47.925387091682545, 1e-9);
  // Forward: theta = (10, 20, 30) deg.
  const auto pose = irb.ForwardKinematics(Radians({10, 20, 30}));
  ASSERT_TRUE(pose);
  EXPECT_NEAR(pose->x(), 108.13540753617004, 1e-9);
  EXPECT_NEAR(pose->y(), -180.34835231369783, 1e-9);
  EXPECT_NEAR(pose->z(), -1243.541253377258, 1e-9);
}

TEST(DeltaRobot, TaskEndpointsOfTheDefaultRobot) {
  const DeltaRobot robot;  // s_B 400, s_P 100, L 300, l 700
  const auto start = robot.InverseKinematics({250, 250, -500});
  const auto end = robot.InverseKinematics({-270, -270, -450});
  ASSERT_TRUE(start && end);
  EXPECT_NEAR(Degrees(*start)[0], 32.782341651754244, 1e-9);
  EXPECT_NEAR(Degrees(*start)[1], -39.77934432904626, 1e-9);
  EXPECT_NEAR(Degrees(*start)[2], 14.587569515006159, 1e-9);
  EXPECT_NEAR(Degrees(*end)[0], -40.70641786365528, 1e-9);
  EXPECT_NEAR(Degrees(*end)[1], 42.578413869172465, 1e-9);
  EXPECT_NEAR(Degrees(*end)[2], -17.9549338556111, 1e-9);
}

// FK(IK(p)) = p wherever the platform is below the plane of the knees (the assembly the forward
// kinematics picks); above it, FK returns the mirror image of p in that plane.
TEST(DeltaRobot, ForwardUndoesInverseOverAGrid) {
  for (const DeltaGeometry& geometry : {DeltaGeometry{}, DeltaGeometry::Irb340()}) {
    const DeltaRobot robot(geometry);
    const double reach = geometry.upper_arm + geometry.forearm;
    int below = 0, above = 0;
    for (double x = -0.6 * reach; x <= 0.6 * reach; x += 0.1 * reach) {
      for (double y = -0.6 * reach; y <= 0.6 * reach; y += 0.1 * reach) {
        for (double z = -1.2 * reach; z <= 0.6 * reach; z += 0.1 * reach) {
          const Eigen::Vector3d p(x, y, z);
          const auto angles = robot.InverseKinematics(p);
          if (!angles) continue;
          ASSERT_TRUE(angles->allFinite());
          const auto back = robot.ForwardKinematics(*angles);
          ASSERT_TRUE(back) << p.transpose();
          Eigen::Vector3d c[3];
          for (int leg = 0; leg < 3; ++leg)
            c[leg] = robot.Knee(leg, (*angles)[leg]) - robot.PlatformOffset(leg);
          Eigen::Vector3d normal = (c[1] - c[0]).cross(c[2] - c[0]).normalized();
          if (normal.z() < 0) normal = -normal;
          const double height = (p - c[0]).dot(normal);
          if (height < 0) {
            ++below;
            EXPECT_LT((*back - p).norm(), 1e-9) << p.transpose();
          } else {
            ++above;
            EXPECT_LT((*back - (p - 2 * height * normal)).norm(), 1e-9) << p.transpose();
          }
        }
      }
    }
    EXPECT_GT(below, 300);  // the grid does exercise the workspace
    EXPECT_GT(above, 10);
  }
}

TEST(DeltaRobot, InverseTakesTheKneeOutRoot) {
  const DeltaRobot robot;
  Rng rng(3);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p(rng.Uniform(-500, 500), rng.Uniform(-500, 500),
                            rng.Uniform(-950, -150));
    for (int leg = 0; leg < 3; ++leg) {
      const auto out = robot.LegAngle(leg, p);
      const auto in = robot.LegAngle(leg, p, /*other_root=*/true);
      if (!out) {
        EXPECT_FALSE(in);
        continue;
      }
      ASSERT_TRUE(in);
      ++checked;
      // Both roots close the loop; the chosen knee lies farther out along the leg.
      const Eigen::Vector3d direction = robot.DriveJoint(leg).normalized();
      for (double theta : {*out, *in}) {
        EXPECT_NEAR((p + robot.PlatformOffset(leg) - robot.Knee(leg, theta)).norm(), 700.0, 1e-9);
      }
      EXPECT_GE(robot.Knee(leg, *out).dot(direction), robot.Knee(leg, *in).dot(direction));
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(DeltaRobot, UnreachableIsAnExplicitAnswer) {
  const DeltaRobot robot;
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0, 0, -1500), Eigen::Vector3d(1500, 0, -500), Eigen::Vector3d(0, 0, -10)}) {
    EXPECT_FALSE(robot.InverseKinematics(p)) << p.transpose();
  }
  // Drive angles that cannot close the loops: every arm straight up with a short forearm.
  const DeltaRobot short_forearm(DeltaGeometry{400, 100, 300, 50});
  EXPECT_FALSE(short_forearm.ForwardKinematics(Radians({-90, 0, 90})));
  EXPECT_THROW(DeltaGeometry({400, -1, 300, 700}).Validate("robot"), InputError);
}

// dP/dtheta against central differences of the forward kinematics.
TEST(DeltaRobot, JacobianMatchesFiniteDifferences) {
  const DeltaRobot robot;
  Rng rng(4);
  int checked = 0;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d angles =
        Radians({rng.Uniform(-40, 60), rng.Uniform(-40, 60), rng.Uniform(-40, 60)});
    const auto p = robot.ForwardKinematics(angles);
    if (!p) continue;
    const auto forward = robot.Jacobian(angles, *p).Forward();
    ASSERT_TRUE(forward);
    constexpr double kStep = 1e-6;
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d plus = angles, minus = angles;
      plus[j] += kStep;
      minus[j] -= kStep;
      const Eigen::Vector3d column =
          (*robot.ForwardKinematics(plus) - *robot.ForwardKinematics(minus)) / (2 * kStep);
      EXPECT_LT((forward->col(j) - column).norm(), 1e-5 * (1.0 + column.norm()));
    }
    // The conditioning is sigma_min / sigma_max, here checked with a full SVD.
    const Eigen::Vector3d singular = Eigen::JacobiSVD<Eigen::Matrix3d>(*forward).singularValues();
    EXPECT_NEAR(robot.Jacobian(angles, *p).Conditioning(), singular[2] / singular[0], 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 150);
}

TEST(DeltaRobot, SingularityMeasuresVanishAtSingularities) {
  const DeltaRobot robot;
  // Serial: straight down the axis, bisect for the lowest reachable point, where every leg is
  // fully stretched (upper arm and forearm in line).
  double inside = -600, outside = -1100;
  ASSERT_TRUE(robot.InverseKinematics({0, 0, inside}));
  ASSERT_FALSE(robot.InverseKinematics({0, 0, outside}));
  for (int i = 0; i < 60; ++i) {
    const double middle = (inside + outside) / 2;
    (robot.InverseKinematics({0, 0, middle}) ? inside : outside) = middle;
  }
  const auto at = [&](const Eigen::Vector3d& p) {
    return robot.Jacobian(*robot.InverseKinematics(p), p);
  };
  const DeltaJacobian edge = at({0, 0, inside});
  EXPECT_LT(edge.SerialMeasure(), 1e-3);
  EXPECT_LT(edge.SingularityMeasure(), 1e-3);
  // All three legs stretch together, so dP/dtheta shrinks evenly: its conditioning misses it.
  EXPECT_GT(edge.Conditioning(), 0.01);
  const DeltaJacobian centre = at({0, 0, -600});
  EXPECT_GT(centre.SingularityMeasure(), 0.5);  // serial 0.857, parallel 0.583
  EXPECT_LE(centre.SingularityMeasure(), 1.0);
  // Parallel: along a line of drive angles from one that assembles to one that does not, the
  // last configuration that assembles has its platform in the plane of the knees.
  Eigen::Vector3d good = Radians({0, 0, 0}), bad = good;
  bool found = false;
  for (double a = -170; a <= 170 && !found; a += 20)
    for (double b = -170; b <= 170 && !found; b += 20)
      for (double c = -170; c <= 170 && !found; c += 20) {
        bad = Radians({a, b, c});
        found = !robot.ForwardKinematics(bad);
      }
  ASSERT_TRUE(found);
  for (int i = 0; i < 60; ++i) {
    const Eigen::Vector3d middle = (good + bad) / 2;
    (robot.ForwardKinematics(middle) ? good : bad) = middle;
  }
  const DeltaJacobian flat = robot.Jacobian(good, *robot.ForwardKinematics(good));
  EXPECT_LT(flat.ParallelMeasure(), 1e-3);
  EXPECT_LT(flat.Conditioning(), 1e-3);
}

// The working mode test (all drives_i > 0) agrees with the IK round trip.
TEST(DeltaRobot, KneesOutIsTheInverseKinematicsRoot) {
  const DeltaRobot robot;
  Rng rng(6);
  int out = 0, in = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d angles =
        Radians({rng.Uniform(-100, 130), rng.Uniform(-100, 130), rng.Uniform(-100, 130)});
    const auto p = robot.ForwardKinematics(angles);
    if (!p) continue;
    const auto back = robot.InverseKinematics(*p);
    const bool round_trip = back && (*back - angles).cwiseAbs().maxCoeff() < 1e-7;
    const bool knees_out = robot.Jacobian(angles, *p).KneesOut();
    EXPECT_EQ(round_trip, knees_out) << Degrees(angles).transpose();
    (knees_out ? out : in) += 1;
  }
  EXPECT_GT(out, 100);
  EXPECT_GT(in, 100);  // both modes occur in the sample
}

}  // namespace
}  // namespace trajbench
