#include "trajbench/problems/maze3d.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "trajbench/core/error.h"
#include "trajbench/core/rng.h"
#include "trajbench/problems/committed_reference.h"
#include "trajbench/problems/delta_tasks.h"
#include "trajbench/problems/detail/segment_cells.h"

namespace trajbench {
namespace {

constexpr int kMaxAttempts = 200;  // each draw is a flood fill of up to 16.7 M cells

// The Euclidean distance from p to the closed box (0 inside).
double Distance(const Box3d& box, const std::array<double, 3>& p) {
  const double dx = std::max({box.x0 - p[0], 0.0, p[0] - box.x1});
  const double dy = std::max({box.y0 - p[1], 0.0, p[1] - box.y1});
  const double dz = std::max({box.z0 - p[2], 0.0, p[2] - box.z1});
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

bool StraightLineBlocked(const CellGrid<3>& grid, const std::array<double, 3>& start,
                         const std::array<double, 3>& end) {
  std::array<double, 3> from{}, to{};
  for (int axis = 0; axis < 3; ++axis) {
    from[axis] = grid.ToGrid(axis, start[axis]);
    to[axis] = grid.ToGrid(axis, end[axis]);
  }
  return !TraverseSegment<3>(from, to, [&](const Cell<3>& cell) { return grid.Contains(cell); });
}

}  // namespace

void Maze3dOptions::Bind(OptionList& list) {
  list.Add("n", &n, "free vertices of the polyline (p = 3n parameters)", Rule::Between(1, 100));
  list.Add("seed", &seed, "the instance", Rule::AtLeast(0));
  list.Add("obstacles", &obstacles, "boxes of blocked drive angles per instance",
           Rule::Between(0, 1000));
  list.Add("min_size", &min_size, "deg, least side of a box", Rule::Above(0));
  list.Add("max_size", &max_size, "deg, largest side of a box", Rule::Above(0));
  list.Add("clearance", &clearance, "deg, kept free around the start and the end",
           Rule::AtLeast(0));
  list.Add("half_width", &half_width, "deg, the domain of (theta1, theta2, theta3) is [-hw, hw]^3",
           Rule::Between(1, 180));
  list.Add("resolution", &resolution, "deg, Delta_j: cell size (eq. (4))", Rule::Between(0.25, 20));
  list.Add("start", &start, "deg, (theta1, theta2, theta3) of the first vertex", Rule::Size(3));
  list.Add("end", &end, "deg, (theta1, theta2, theta3) of the last vertex", Rule::Size(3));
  list.Add("epsilon", &epsilon, "weight of the Euclidean length, eq. (3)", Rule::AtLeast(0));
  list.Add("p1", &p1, "penalty per unit length of a segment outside, eq. (6)", Rule::AtLeast(0));
  list.Add("p2", &p2, "penalty per segment outside, eq. (6)", Rule::AtLeast(0));
  list.AddCheck([this]() -> std::optional<std::string> {
    if (min_size <= max_size) return std::nullopt;
    return fmt::format("min_size = {} must not exceed max_size = {}", min_size, max_size);
  });
  list.AddCheck([this]() -> std::optional<std::string> {
    if (2.0 * half_width / resolution <= 256.0) return std::nullopt;
    return fmt::format("half_width = {} at resolution = {}: more than 256 cells a side", half_width,
                       resolution);
  });
}

Maze3d GenerateMaze3d(const Maze3dOptions& options) {
  const double hw = options.half_width, res = options.resolution;
  for (const auto& [point, field] : {std::pair{&options.start, "start"}, {&options.end, "end"}}) {
    for (double v : *point) {
      if (!(v > -hw && v < hw)) {
        throw InputError(fmt::format("maze3d.{} = ({}, {}, {}) deg: outside the domain [{}, {}]^3",
                                     field, (*point)[0], (*point)[1], (*point)[2], -hw, hw));
      }
    }
  }
  const std::array<double, 3> start{options.start[0], options.start[1], options.start[2]};
  const std::array<double, 3> end{options.end[0], options.end[1], options.end[2]};
  Rng rng(static_cast<std::uint64_t>(options.seed));
  const auto snap = [res](double v) { return std::round(v / res) * res; };
  for (int attempt = 1; attempt <= kMaxAttempts; ++attempt) {
    Maze3d maze;
    maze.attempts = attempt;
    maze.free = CellGrid<3>::Covering({-hw, -hw, -hw}, {hw, hw, hw}, {res, res, res});
    maze.free.Fill([](const Cell<3>&) { return true; }, 1);
    for (int tries = 0; static_cast<int>(maze.obstacles.size()) < options.obstacles &&
                        tries < 100 * std::max(options.obstacles, 1);
         ++tries) {
      std::array<double, 3> side{}, low{}, high{};
      for (int axis = 0; axis < 3; ++axis)
        side[axis] = std::max(res, snap(rng.Uniform(options.min_size, options.max_size)));
      for (int axis = 0; axis < 3; ++axis) {
        const double centre = rng.Uniform(-hw, hw);
        low[axis] = snap(centre - side[axis] / 2);
        high[axis] = std::min(hw, low[axis] + side[axis]);
        low[axis] = std::max(-hw, low[axis]);
      }
      const Box3d box{low[0], low[1], low[2], high[0], high[1], high[2]};
      if (Distance(box, start) <= options.clearance || Distance(box, end) <= options.clearance)
        continue;
      maze.obstacles.push_back(box);
      // The cells whose interior meets the box's.
      const Cell<3> first = maze.free.CellOf(low);
      const Cell<3> last = maze.free.CellOf(high);
      const auto& size = maze.free.size();
      for (int k = std::max(0, first[2]); k < std::min(last[2], size[2]); ++k) {
        for (int j = std::max(0, first[1]); j < std::min(last[1], size[1]); ++j) {
          for (int i = std::max(0, first[0]); i < std::min(last[0], size[0]); ++i)
            maze.free.Set({i, j, k}, false);
        }
      }
    }
    if (!StraightLineBlocked(maze.free, start, end)) continue;  // the cheap test first
    if (!Connected<3>(maze.free, maze.free.CellOf(start), maze.free.CellOf(end))) continue;
    return maze;
  }
  throw InputError(
      fmt::format("maze3d.seed = {}: no instance with a free path and a blocked straight line in "
                  "{} draws; change the seed or the obstacles",
                  options.seed, kMaxAttempts));
}

std::unique_ptr<Maze3dProblem> Maze3dProblem::Create(const Maze3dOptions& options) {
  Maze3d maze = GenerateMaze3d(options);
  const auto explain = [&](const std::array<double, 3>& q) {
    for (std::size_t k = 0; k < maze.obstacles.size(); ++k) {
      const Box3d& b = maze.obstacles[k];
      if (Distance(b, q) == 0.0) {
        return fmt::format("inside obstacle {} [{}, {}] x [{}, {}] x [{}, {}] deg", k, b.x0, b.x1,
                           b.y0, b.y1, b.z0, b.z1);
      }
    }
    return std::string("not in a free cell");
  };
  const std::array<double, 3> start{options.start[0], options.start[1], options.start[2]};
  const std::array<double, 3> end{options.end[0], options.end[1], options.end[2]};
  RequireInside<3>(maze.free, start, "maze3d", "start", "deg", explain);
  RequireInside<3>(maze.free, end, "maze3d", "end", "deg", explain);
  auto problem = std::unique_ptr<Maze3dProblem>(new Maze3dProblem(std::move(maze), options));
  if (const auto reference = FindCommittedReference("maze3d", OptionsToJson("maze3d", options)))
    problem->set_best_known_value(reference->ub);
  return problem;
}

Maze3dProblem::Maze3dProblem(Maze3d maze, const Maze3dOptions& options)
    : GridTrajectoryProblem<3>("maze3d", maze.free,
                               {options.start[0], options.start[1], options.start[2]},
                               {options.end[0], options.end[1], options.end[2]}, options.n,
                               {options.epsilon, options.p1, options.p2},
                               Bounds{std::vector<double>(3 * options.n, -options.half_width),
                                      std::vector<double>(3 * options.n, options.half_width)},
                               "deg"),
      obstacles_(std::move(maze.obstacles)),
      seed_(options.seed),
      attempts_(maze.attempts) {}

std::vector<NamedGrid> Maze3dProblem::Grids() const {
  // A_theta, as delta3d's: the maze is a workspace of drive angles (the figures draw it so).
  return {{"A_theta", "deg", "joint workspace: the free cells of the maze", &workspace()}};
}

std::vector<ProblemParameter> Maze3dProblem::Describe() const {
  auto parameters = GridTrajectoryProblem<3>::Describe();
  const double blocked = 1.0 - static_cast<double>(workspace().Count()) /
                                   static_cast<double>(workspace().cell_count());
  parameters.push_back(
      {"seed", std::to_string(seed_), "-",
       fmt::format("instance (drawn {} time(s) to meet the guarantees)", attempts_)});
  parameters.push_back({"obstacles", std::to_string(obstacles_.size()), "-",
                        fmt::format("boxes, {:.1f} % of the volume blocked", 100.0 * blocked)});
  return parameters;
}

void RegisterMaze3d(ProblemRegistry& registry) {
  registry.Add(MakeEntry<Problem, Maze3dOptions>(
      "maze3d",
      "3D joint-space domain [-50, 50]^3 deg with tens of random boxes (seeded): from (-45, -45, "
      "-45) to (40, 40, 40) deg, n = 3 (issue 18: the maze of Section 4.3 in 3D)",
      [](const Maze3dOptions& options) { return Maze3dProblem::Create(options); }));
}

}  // namespace trajbench
