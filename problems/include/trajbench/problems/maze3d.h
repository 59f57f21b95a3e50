#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "trajbench/core/options.h"
#include "trajbench/core/registry.h"
#include "trajbench/problems/trajectory_problem.h"

namespace trajbench {

// An axis-aligned box [x0, x1] x [y0, y1] x [z0, z1], deg.
struct Box3d {
  double x0 = 0.0, y0 = 0.0, z0 = 0.0, x1 = 0.0, y1 = 0.0, z1 = 0.0;
  friend bool operator==(const Box3d&, const Box3d&) = default;
};

// Issue #18: Section 4.3's maze lifted to the joint space of Section 4.2. The domain is a cube
// of drive angles (theta1, theta2, theta3), cells of `resolution` deg (eq. (4)), and the
// obstacles are random boxes of blocked angle cells, as maze2d's rectangles. A trajectory is a
// polyline with n free vertices in that cube, costed by eqs. (3) and (6) with the paper's
// epsilon, p1 and p2: the same cost as delta3d, on a workspace built to be hard (many
// obstacles, narrow gaps between them) rather than derived from the robot's geometry.
struct Maze3dOptions {
  int n = 3;                                          // free vertices (p = 3n parameters)
  std::int64_t seed = 1;                              // the instance
  int obstacles = 30;                                 // boxes per instance
  double min_size = 10.0;                             // deg, least side of a box
  double max_size = 35.0;                             // deg, largest side
  double clearance = 4.0;                             // deg, kept free around start and end
  double half_width = 50.0;                           // deg, the domain is [-hw, hw]^3
  double resolution = 1.0;                            // deg, cell size Delta_j (eq. (4))
  std::vector<double> start = {-45.0, -45.0, -45.0};  // deg
  std::vector<double> end = {40.0, 40.0, 40.0};       // deg
  double epsilon = 0.1;                               // eq. (3)
  double p1 = 5.0;                                    // eq. (6)
  double p2 = 500.0;                                  // eq. (6)

  void Bind(OptionList& list);
};

// A generated instance: the free cells and the boxes that block the others.
struct Maze3d {
  CellGrid<3> free;
  std::vector<Box3d> obstacles;
  int attempts = 0;  // instances drawn until one met every guarantee
};

// Draws boxes (centres uniform in the domain, sides uniform in [min_size, max_size], snapped
// to the cells) from an Rng seeded with `seed`, skipping any within `clearance` of the start
// or the end. An instance is kept when the straight segment from start to end touches a
// blocked cell and the free cells (axis neighbours) connect the start's cell to the end's;
// otherwise the next instance is drawn from the same stream. Throws InputError when no instance
// qualifies within 200 draws, or the start or end is outside the domain.
Maze3d GenerateMaze3d(const Maze3dOptions& options);

class Maze3dProblem final : public GridTrajectoryProblem<3> {
 public:
  static std::unique_ptr<Maze3dProblem> Create(const Maze3dOptions& options);

  const std::vector<Box3d>& obstacles() const { return obstacles_; }
  std::vector<NamedGrid> Grids() const override;
  std::vector<ProblemParameter> Describe() const override;

 private:
  Maze3dProblem(Maze3d maze, const Maze3dOptions& options);
  std::vector<Box3d> obstacles_;
  std::int64_t seed_;
  int attempts_;
};

void RegisterMaze3d(ProblemRegistry& registry);

}  // namespace trajbench
