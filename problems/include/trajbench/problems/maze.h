#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "trajbench/core/options.h"
#include "trajbench/core/registry.h"
#include "trajbench/problems/trajectory_problem.h"

namespace trajbench {

// An axis-aligned rectangle [x0, x1] x [y0, y1], mm.
struct Rect {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  friend bool operator==(const Rect&, const Rect&) = default;
};

// Section 4.3: a 2D domain with many random rectangular obstacles. The default seed gives the
// canonical instance; other seeds give a family of instances of the same kind.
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

// A generated instance: the free cells and the rectangles that block the others.
struct Maze {
  CellGrid<2> free;
  std::vector<Rect> obstacles;
  int attempts = 0;  // instances drawn until one met every guarantee
};

// Draws rectangles (centres uniform in the domain, sides uniform in [min_size, max_size],
// snapped to the cells) from an Rng seeded with `seed`, skipping any that comes within
// `clearance` of the start or the end. An instance is kept when (1) the free cells connect
// the start's cell to the end's, and (2) the straight segment from start to end touches a
// blocked cell; otherwise the next instance is drawn from the same stream. Throws InputError
// when no instance qualifies within 1000 draws, or the start or end is outside the domain.
Maze GenerateMaze(const MazeOptions& options);

class MazeProblem final : public GridTrajectoryProblem<2> {
 public:
  static std::unique_ptr<MazeProblem> Create(const MazeOptions& options);

  const std::vector<Rect>& obstacles() const { return obstacles_; }
  std::int64_t seed() const { return seed_; }
  std::vector<NamedGrid> Grids() const override;
  std::vector<ProblemParameter> Describe() const override;

 private:
  MazeProblem(Maze maze, const MazeOptions& options);
  std::vector<Rect> obstacles_;
  std::int64_t seed_;
  int attempts_;
};

void RegisterMaze(ProblemRegistry& registry);

}  // namespace trajbench
