#include "trajbench/problems/maze.h"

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

constexpr int kMaxAttempts = 1000;

// The distance from p to the closed rectangle (0 inside).
double Distance(const Rect& rect, double x, double y) {
  const double dx = std::max({rect.x0 - x, 0.0, x - rect.x1});
  const double dy = std::max({rect.y0 - y, 0.0, y - rect.y1});
  return std::hypot(dx, dy);
}

bool StraightLineBlocked(const CellGrid<2>& grid, const std::array<double, 2>& start,
                         const std::array<double, 2>& end) {
  const std::array<double, 2> from{grid.ToGrid(0, start[0]), grid.ToGrid(1, start[1])};
  const std::array<double, 2> to{grid.ToGrid(0, end[0]), grid.ToGrid(1, end[1])};
  return !TraverseSegment<2>(from, to, [&](const Cell<2>& cell) { return grid.Contains(cell); });
}

}  // namespace

void MazeOptions::Bind(OptionList& list) {
  list.Add("n", &n, "free vertices of the polyline (p = 2n parameters)", Rule::Between(1, 100));
  list.Add("seed", &seed, "the instance; 1 is the canonical one", Rule::AtLeast(0));
  list.Add("obstacles", &obstacles, "rectangles per instance", Rule::Between(0, 1000));
  list.Add("min_size", &min_size, "mm, least side of a rectangle", Rule::Above(0));
  list.Add("max_size", &max_size, "mm, largest side of a rectangle", Rule::Above(0));
  list.Add("clearance", &clearance, "mm, kept free around the start and the end", Rule::AtLeast(0));
  list.Add("half_width", &half_width, "mm, the domain is [-half_width, half_width]^2",
           Rule::Between(1, 10000));
  list.Add("resolution", &resolution, "mm, cell size", Rule::Between(0.05, 100));
  list.Add("start", &start, "mm, the first vertex", Rule::Size(2));
  list.Add("end", &end, "mm, the last vertex", Rule::Size(2));
  list.Add("epsilon", &epsilon, "weight of the Euclidean length, eq. (3)", Rule::AtLeast(0));
  list.Add("p1", &p1, "penalty per unit length of a segment outside, eq. (6)", Rule::AtLeast(0));
  list.Add("p2", &p2, "penalty per segment outside, eq. (6)", Rule::AtLeast(0));
  list.AddCheck([this]() -> std::optional<std::string> {
    if (min_size <= max_size) return std::nullopt;
    return fmt::format("min_size = {} must not exceed max_size = {}", min_size, max_size);
  });
  list.AddCheck([this]() -> std::optional<std::string> {
    if (2.0 * half_width / resolution <= 4096.0) return std::nullopt;
    return fmt::format("half_width = {} at resolution = {}: more than 4096 cells a side",
                       half_width, resolution);
  });
}

Maze GenerateMaze(const MazeOptions& options) {
  const double hw = options.half_width, res = options.resolution;
  for (const auto& [point, field] : {std::pair{&options.start, "start"}, {&options.end, "end"}}) {
    for (double v : *point) {
      if (!(v > -hw && v < hw)) {
        throw InputError(fmt::format("maze2d.{} = ({}, {}) mm: outside the domain [{}, {}]^2",
                                     field, (*point)[0], (*point)[1], -hw, hw));
      }
    }
  }
  const std::array<double, 2> start{options.start[0], options.start[1]};
  const std::array<double, 2> end{options.end[0], options.end[1]};
  Rng rng(static_cast<std::uint64_t>(options.seed));
  const auto snap = [res](double v) { return std::round(v / res) * res; };
  for (int attempt = 1; attempt <= kMaxAttempts; ++attempt) {
    Maze maze;
    maze.attempts = attempt;
    maze.free = CellGrid<2>::Covering({-hw, -hw}, {hw, hw}, {res, res});
    maze.free.Fill([](const Cell<2>&) { return true; }, 1);
    // Draw until `obstacles` rectangles are placed (a bounded number of tries, since the
    // clearance may refuse some).
    for (int tries = 0; static_cast<int>(maze.obstacles.size()) < options.obstacles &&
                        tries < 100 * std::max(options.obstacles, 1);
         ++tries) {
      const double width = std::max(res, snap(rng.Uniform(options.min_size, options.max_size)));
      const double height = std::max(res, snap(rng.Uniform(options.min_size, options.max_size)));
      const double cx = rng.Uniform(-hw, hw), cy = rng.Uniform(-hw, hw);
      Rect rect{snap(cx - width / 2), snap(cy - height / 2), 0.0, 0.0};
      rect.x1 = std::min(hw, rect.x0 + width);
      rect.y1 = std::min(hw, rect.y0 + height);
      rect.x0 = std::max(-hw, rect.x0);
      rect.y0 = std::max(-hw, rect.y0);
      if (Distance(rect, start[0], start[1]) <= options.clearance ||
          Distance(rect, end[0], end[1]) <= options.clearance)
        continue;
      maze.obstacles.push_back(rect);
      // The cells whose interior meets the rectangle's.
      const Cell<2> low = maze.free.CellOf({rect.x0, rect.y0});
      const Cell<2> high = maze.free.CellOf({rect.x1, rect.y1});
      for (int j = std::max(0, low[1]); j < std::min(high[1], maze.free.size()[1]); ++j) {
        for (int i = std::max(0, low[0]); i < std::min(high[0], maze.free.size()[0]); ++i)
          maze.free.Set({i, j}, false);
      }
    }
    if (!StraightLineBlocked(maze.free, start, end)) continue;  // the cheap test first
    if (!Connected<2>(maze.free, maze.free.CellOf(start), maze.free.CellOf(end))) continue;
    return maze;
  }
  throw InputError(
      fmt::format("maze2d.seed = {}: no instance with a free path and a blocked "
                  "straight line in {} draws; change the seed or the obstacles",
                  options.seed, kMaxAttempts));
}

std::unique_ptr<MazeProblem> MazeProblem::Create(const MazeOptions& options) {
  Maze maze = GenerateMaze(options);
  const auto explain = [&](const std::array<double, 2>& q) {
    for (std::size_t k = 0; k < maze.obstacles.size(); ++k) {
      const Rect& r = maze.obstacles[k];
      if (Distance(r, q[0], q[1]) == 0.0)
        return fmt::format("inside obstacle {} [{}, {}] x [{}, {}] mm", k, r.x0, r.x1, r.y0, r.y1);
    }
    return std::string("not in a free cell");
  };
  RequireInside<2>(maze.free, {options.start[0], options.start[1]}, "maze2d", "start", "mm",
                   explain);
  RequireInside<2>(maze.free, {options.end[0], options.end[1]}, "maze2d", "end", "mm", explain);
  auto problem = std::unique_ptr<MazeProblem>(new MazeProblem(std::move(maze), options));
  if (const auto reference = FindCommittedReference("maze2d", OptionsToJson("maze2d", options)))
    problem->set_best_known_value(reference->ub);
  return problem;
}

MazeProblem::MazeProblem(Maze maze, const MazeOptions& options)
    : GridTrajectoryProblem<2>("maze2d", maze.free, {options.start[0], options.start[1]},
                               {options.end[0], options.end[1]}, options.n,
                               {options.epsilon, options.p1, options.p2},
                               Bounds{std::vector<double>(2 * options.n, -options.half_width),
                                      std::vector<double>(2 * options.n, options.half_width)},
                               "mm"),
      obstacles_(std::move(maze.obstacles)),
      seed_(options.seed),
      attempts_(maze.attempts) {}

std::vector<NamedGrid> MazeProblem::Grids() const {
  return {{"free", "mm", "free cells of the domain", &workspace()}};
}

std::vector<ProblemParameter> MazeProblem::Describe() const {
  auto parameters = GridTrajectoryProblem<2>::Describe();
  const double blocked = 1.0 - static_cast<double>(workspace().Count()) /
                                   static_cast<double>(workspace().cell_count());
  parameters.push_back(
      {"seed", std::to_string(seed_), "-",
       fmt::format("instance (drawn {} time(s) to meet the guarantees)", attempts_)});
  parameters.push_back({"obstacles", std::to_string(obstacles_.size()), "-",
                        fmt::format("rectangles, {:.1f} % of the area blocked", 100.0 * blocked)});
  return parameters;
}

void RegisterMaze(ProblemRegistry& registry) {
  registry.Add(MakeEntry<Problem, MazeOptions>(
      "maze2d",
      "2D domain [-100, 100]^2 mm with tens of random rectangles (seeded): from (-95, -95) to "
      "(85, 85) mm, n = 7 (paper, Section 4.3)",
      [](const MazeOptions& options) { return MazeProblem::Create(options); }));
}

}  // namespace trajbench
