#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "trajbench/core/options.h"
#include "trajbench/core/registry.h"
#include "trajbench/problems/trajectory_problem.h"

namespace trajbench {

// An axis-aligned box [low[0], high[0]] x ... x [low[Dim-1], high[Dim-1]]: maze2d's rectangles
// (mm), maze3d's boxes of drive angles (deg).
template <int Dim>
struct MazeBox {
  std::array<double, Dim> low{}, high{};
  friend bool operator==(const MazeBox&, const MazeBox&) = default;
};

// maze2d, Section 4.3: a 2D domain with many random rectangular obstacles. The default seed
// gives the canonical instance; other seeds give a family of instances of the same kind.
struct MazeOptions {
  int n = 7;                                   // free vertices (the paper's n = 7, p = 14)
  std::int64_t seed = 1;                       // the instance; 1 is the canonical one
  int obstacles = 40;                          // rectangles per instance ("tens")
  double min_size = 8.0;                       // mm, least side of a rectangle
  double max_size = 30.0;                      // mm, largest side
  double clearance = 4.0;                      // mm, kept free around start and end
  double half_width = 100.0;                   // mm, the domain is [-half_width, half_width]^2
  double resolution = 1.0;                     // mm, cell size (eq. (4), k = half_width)
  std::vector<double> start = {-95.0, -95.0};  // mm
  std::vector<double> end = {85.0, 85.0};      // mm
  double epsilon = 0.1;                        // eq. (3)
  double p1 = 5.0;                             // eq. (6)
  double p2 = 500.0;                           // eq. (6)

  void Bind(OptionList& list);
};

// maze3d: Section 4.3's maze lifted to the joint space of Section 4.2. The domain is
// a cube of drive angles (theta1, theta2, theta3), cells of `resolution` deg (eq. (4)), and the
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
template <int Dim>
struct Maze {
  CellGrid<Dim> free;
  std::vector<MazeBox<Dim>> obstacles;
  int attempts = 0;  // instances drawn until one met every guarantee
};

// Draws boxes (centres uniform in the domain, sides uniform in [min_size, max_size], snapped
// to the cells) from an Rng seeded with `seed`, skipping any that comes within `clearance` of
// the start or the end. An instance is kept when (1) the straight segment from start to end
// touches a blocked cell, and (2) the free cells (axis neighbours) connect the start's cell to
// the end's; otherwise the next instance is drawn from the same stream. Throws InputError when
// no instance qualifies within 1000 draws (2D) or 200 (3D), or the start or end is outside the
// domain.
Maze<2> GenerateMaze(const MazeOptions& options);
Maze<3> GenerateMaze(const Maze3dOptions& options);

// maze2d (Dim 2, mm) and maze3d (Dim 3, deg): a generated instance as a trajectory task, its
// free cells the workspace.
template <int Dim>
class MazeProblem final : public GridTrajectoryProblem<Dim> {
 public:
  static_assert(Dim == 2 || Dim == 3);
  using Options = std::conditional_t<Dim == 2, MazeOptions, Maze3dOptions>;

  // Throws InputError as GenerateMaze does, or for a start or end in a blocked cell.
  static std::unique_ptr<MazeProblem> Create(const Options& options);

  const std::vector<MazeBox<Dim>>& obstacles() const { return obstacles_; }
  std::int64_t seed() const { return seed_; }
  std::vector<NamedGrid> Grids() const override;
  std::vector<ProblemParameter> Describe() const override;

 private:
  MazeProblem(Maze<Dim> maze, const Options& options);
  std::vector<MazeBox<Dim>> obstacles_;
  std::int64_t seed_;
  int attempts_;
};

extern template class MazeProblem<2>;
extern template class MazeProblem<3>;

// Registers maze2d and maze3d.
void RegisterMaze(ProblemRegistry& registry);

}  // namespace trajbench
