#include "trajbench/problems/delta_workspace.h"

#include <gtest/gtest.h>

#include "tests/support/test_support.h"
#include "trajbench/core/error.h"

namespace trajbench {
namespace {

const DeltaWorkspace& Default() {
  static const DeltaWorkspace workspace(DeltaWorkspaceSpec{}, 2);
  return workspace;
}

Eigen::Vector3d Radians(double a, double b, double c) {
  return {DegreesToRadians(a), DegreesToRadians(b), DegreesToRadians(c)};
}

TEST(DeltaWorkspace, ClassifiesEachConstraint) {
  const DeltaWorkspace& ws = Default();
  EXPECT_EQ(ws.Classify({250, 250, -500}), PoseStatus::kFree);
  EXPECT_EQ(ws.Classify({-270, -270, -450}), PoseStatus::kFree);
  EXPECT_EQ(ws.Classify({0, 0, -50}), PoseStatus::kOutsideBox);  // above z = -100
  EXPECT_EQ(ws.Classify({800, 0, -500}), PoseStatus::kOutsideBox);
  EXPECT_EQ(ws.Classify({0, 0, -200}), PoseStatus::kUnreachable);
  EXPECT_EQ(ws.Classify({-690, -275.3, -990}), PoseStatus::kUnreachable);
  EXPECT_EQ(ws.Classify({-390, -164.3, -870}), PoseStatus::kDriveLimit);  // theta2 = 109.6 deg
  EXPECT_EQ(ws.Classify({-30, -31.1, -990}), PoseStatus::kNearSingular);  // parallel 0.0465
  EXPECT_EQ(ws.Classify({0, 0, -600}), PoseStatus::kInObstacle);
  EXPECT_NE(ws.Explain({-390, -164.3, -870}).find("outside [-80, 100] deg"), std::string::npos);
  EXPECT_NE(ws.Explain({-30, -31.1, -990}).find("measure 0.0465 < 0.15"), std::string::npos);
  EXPECT_NE(ws.Explain({0, 0, -600}).find("obstacle"), std::string::npos);
}

// Above the base plane the IK still has roots, but the platform would sit at the forward
// kinematics' upper solution: another assembly, refused.
TEST(DeltaWorkspace, RefusesTheOtherAssembly) {
  DeltaWorkspaceSpec spec;
  spec.output_box.upper.z() = 800;
  spec.cell_size = 50;  // coarse: only Classify is tested
  const DeltaWorkspace ws(spec);
  ASSERT_TRUE(ws.robot().InverseKinematics({0, 0, 600}));
  EXPECT_EQ(ws.Classify({0, 0, 600}), PoseStatus::kOtherAssembly);
  EXPECT_EQ(ws.Classify({0, 0, -600}), PoseStatus::kInObstacle);
}

TEST(DeltaWorkspace, FreeSetIsTheReachableSetMinusTheObstacleCells) {
  const DeltaWorkspace& ws = Default();
  const Box3& c = ws.spec().obstacle;
  std::int64_t expected = 0, on_sides = 0;
  const auto& grid = ws.reachable();
  grid.ForEachMember([&](const Cell<3>& cell) {
    bool overlaps = true;
    for (int axis = 0; axis < 3; ++axis) {
      const double low = grid.FromGrid(axis, cell[axis]),
                   high = grid.FromGrid(axis, cell[axis] + 1);
      overlaps = overlaps && low < c.upper[axis] && high > c.lower[axis];
    }
    expected += overlaps ? 0 : 1;
    EXPECT_EQ(ws.free().Contains(cell), !overlaps);
    // The modelled box holds the workspace: no member on its sides or bottom.
    if (cell[0] == 0 || cell[1] == 0 || cell[2] == 0 || cell[0] == grid.size()[0] - 1 ||
        cell[1] == grid.size()[1] - 1)
      ++on_sides;
  });
  EXPECT_EQ(ws.free().Count(), expected);
  EXPECT_LT(expected, grid.Count());  // the obstacle does remove cells
  EXPECT_EQ(on_sides, 0);
  // 140 x 140 x 90 cells of 10 mm, one bit each.
  EXPECT_EQ(grid.size(), (Cell<3>{140, 140, 90}));
  EXPECT_EQ(grid.MemoryBytes(), 220504u);
}

TEST(DeltaWorkspace, ClassifiesDriveConfigurations) {
  const DeltaWorkspace& ws = Default();
  Eigen::Vector3d p;
  EXPECT_EQ(ws.ClassifyJoints(Radians(0, 0, 0), &p), JointStatus::kPoseNotFree);  // under C
  EXPECT_NEAR(p.z(), -601.686, 1e-3);
  EXPECT_EQ(ws.ClassifyJoints(Radians(32.7823, -39.7793, 14.5876)), JointStatus::kFree);
  EXPECT_EQ(ws.ClassifyJoints({1.7, 1.7, 1.7}), JointStatus::kOtherWorkingMode);
  int no_assembly = 0;
  for (double a = -170; a <= 170; a += 40)
    for (double b = -170; b <= 170; b += 40)
      for (double c = -170; c <= 170; c += 40) {
        if (ws.ClassifyJoints(Radians(a, b, c)) != JointStatus::kNoAssembly) continue;
        ++no_assembly;
        EXPECT_FALSE(ws.robot().ForwardKinematics(Radians(a, b, c)));
      }
  EXPECT_GT(no_assembly, 0);
}

// The transfer's tabulated knees give what ClassifyJoints gives at every cell centre.
TEST(DeltaWorkspace, JointTransferMatchesTheDefinitionCellByCell) {
  const DeltaWorkspace& ws = Default();
  const CellGrid<3> joint = ws.JointWorkspace(5.0, 2);
  EXPECT_EQ(joint.size(), (Cell<3>{36, 36, 36}));
  std::int64_t members = 0;
  for (int k = 0; k < 36; ++k)
    for (int j = 0; j < 36; ++j)
      for (int i = 0; i < 36; ++i) {
        const bool expected =
            ws.ClassifyJoints(Radians(joint.CellCentre(0, i), joint.CellCentre(1, j),
                                      joint.CellCentre(2, k))) == JointStatus::kFree;
        ASSERT_EQ(joint.Contains({i, j, k}), expected) << i << " " << j << " " << k;
        members += expected;
      }
  EXPECT_GT(members, 36 * 36 * 36 / 2);
  EXPECT_LT(members, 36 * 36 * 36);
  const CellGrid<2> slice = ws.JointSlice(0.0, 5.0, 1);
  for (int j = 0; j < 36; ++j)
    for (int i = 0; i < 36; ++i) {
      EXPECT_EQ(slice.Contains({i, j}),
                ws.ClassifyJoints(Radians(0, slice.CellCentre(0, i), slice.CellCentre(1, j))) ==
                    JointStatus::kFree);
    }
}

// The obstacle's image and A_theta are disjoint and together make A_theta of the same robot
// with the obstacle moved out of A_P (to a corner of the modelled box, which no A_P cell
// reaches); every image cell's FK point is in a cell of A_P that touches C.
TEST(DeltaWorkspace, ObstacleImageIsWhatTheObstacleTakesFromJointSpace) {
  const DeltaWorkspace& ws = Default();
  DeltaWorkspaceSpec spec;
  spec.obstacle = {{-700.0, -700.0, -1000.0}, {-690.0, -690.0, -990.0}};
  const DeltaWorkspace open(spec, 2);
  for (const double resolution : {5.0, 3.0}) {
    const CellGrid<3> joint = ws.JointWorkspace(resolution, 2);
    const CellGrid<3> image = ws.JointWorkspace(resolution, 2, JointSet::kObstacleImage);
    const CellGrid<3> without = open.JointWorkspace(resolution, 2);
    std::int64_t in_image = 0;
    without.ForEachMember([&](const Cell<3>& cell) {
      ASSERT_NE(joint.Contains(cell), image.Contains(cell)) << cell[0] << " " << cell[1];
    });
    image.ForEachMember([&](const Cell<3>& cell) {
      ++in_image;
      ASSERT_TRUE(without.Contains(cell));
      Eigen::Vector3d p;
      ws.ClassifyJoints(Radians(image.CellCentre(0, cell[0]), image.CellCentre(1, cell[1]),
                                image.CellCentre(2, cell[2])),
                        &p);
      const auto& c = ws.spec().obstacle;
      const double h = ws.spec().cell_size;  // the FK point's cell touches C
      ASSERT_TRUE((p.array() > c.lower.array() - h).all() &&
                  (p.array() < c.upper.array() + h).all());
    });
    EXPECT_EQ(joint.Count() + image.Count(), without.Count());
    EXPECT_GT(in_image, without.Count() / 20);  // the block takes a visible share
  }
  const CellGrid<2> slice = ws.JointSlice(0.0, 2.0, 2);
  const CellGrid<2> slice_image = ws.JointSlice(0.0, 2.0, 2, JointSet::kObstacleImage);
  const CellGrid<2> slice_without = open.JointSlice(0.0, 2.0, 2);
  EXPECT_EQ(slice.Count() + slice_image.Count(), slice_without.Count());
  EXPECT_GT(slice_image.Count(), 0);
}

TEST(DeltaWorkspace, StatusNamesRoundTrip) {
  test_support::ExpectNames<PoseStatus>({{PoseStatus::kFree, "free"},
                                         {PoseStatus::kOutsideBox, "outside_box"},
                                         {PoseStatus::kUnreachable, "unreachable"},
                                         {PoseStatus::kOtherAssembly, "other_assembly"},
                                         {PoseStatus::kDriveLimit, "drive_limit"},
                                         {PoseStatus::kNearSingular, "near_singular"},
                                         {PoseStatus::kInObstacle, "in_obstacle"}},
                                        PoseStatusFromString);
  test_support::ExpectNames<JointStatus>({{JointStatus::kFree, "free"},
                                          {JointStatus::kNoAssembly, "no_assembly"},
                                          {JointStatus::kOtherWorkingMode, "other_working_mode"},
                                          {JointStatus::kPoseNotFree, "pose_not_free"}},
                                         JointStatusFromString);
  EXPECT_FALSE(PoseStatusFromString("nowhere"));
}

TEST(DeltaWorkspace, RefusesAnInvalidSpec) {
  DeltaWorkspaceSpec spec;
  spec.cell_size = 0;
  EXPECT_THROW(DeltaWorkspace{spec}, InputError);
  spec = {};
  spec.obstacle.upper.x() = spec.obstacle.lower.x();
  EXPECT_THROW(DeltaWorkspace{spec}, InputError);
  spec = {};
  spec.theta_min = 100;
  spec.theta_max = 0;
  EXPECT_THROW(DeltaWorkspace{spec}, InputError);
}

}  // namespace
}  // namespace trajbench
