#include "trajbench/problems/maze.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "trajbench/core/error.h"
#include "trajbench/core/rng.h"
#include "trajbench/problems/committed_reference.h"
#include "trajbench/problems/delta_tasks.h"
#include "trajbench/problems/detail/segment_cells.h"

namespace trajbench {
namespace {

// What maze2d and maze3d name and count differently; everything else is one code.
template <int Dim>
struct MazeKind;

template <>
struct MazeKind<2> {
  static constexpr const char* kName = "maze2d";
  static constexpr const char* kUnit = "mm";
  static constexpr int kMaxAttempts = 1000;
  static constexpr const char* kObstacle = "rectangle";
  static constexpr const char* kObstacles = "rectangles";
  static constexpr const char* kMeasure = "area";
  // The option texts and ranges that are the kind's own (BindMaze words the rest alike).
  static constexpr const char* kSeedText = "the instance; 1 is the canonical one";
  static constexpr const char* kObstaclesText = "rectangles per instance";
  static constexpr const char* kHalfWidthText = "mm, the domain is [-half_width, half_width]^2";
  static constexpr double kMaxHalfWidth = 10000;
  static constexpr const char* kResolutionText = "mm, cell size";
  static constexpr double kMinResolution = 0.05, kMaxResolution = 100;
  static constexpr const char* kVertexOf = "";  // start and end: "mm, the first vertex"
  static constexpr int kMaxCellsASide = 4096;
  static NamedGrid FreeGrid(const CellGrid<2>& free) {
    return {"free", "mm", "free cells of the domain", &free};
  }
};

template <>
struct MazeKind<3> {
  static constexpr const char* kName = "maze3d";
  static constexpr const char* kUnit = "deg";
  static constexpr int kMaxAttempts = 200;  // each draw is a flood fill of up to 16.7 M cells
  static constexpr const char* kObstacle = "box";
  static constexpr const char* kObstacles = "boxes";
  static constexpr const char* kMeasure = "volume";
  static constexpr const char* kSeedText = "the instance";
  static constexpr const char* kObstaclesText = "boxes of blocked drive angles per instance";
  static constexpr const char* kHalfWidthText =
      "deg, the domain of (theta1, theta2, theta3) is [-hw, hw]^3";
  static constexpr double kMaxHalfWidth = 180;
  static constexpr const char* kResolutionText = "deg, Delta_j: cell size (eq. (4))";
  static constexpr double kMinResolution = 0.25, kMaxResolution = 20;
  static constexpr const char* kVertexOf = "(theta1, theta2, theta3) of ";
  static constexpr int kMaxCellsASide = 256;
  // A_theta, as delta3d's: the maze is a workspace of drive angles (the figures draw it so).
  static NamedGrid FreeGrid(const CellGrid<3>& free) {
    return {"A_theta", "deg", "joint workspace: the free cells of the maze", &free};
  }
};

template <int Dim>
std::array<double, Dim> ToPoint(const std::vector<double>& v) {
  std::array<double, Dim> p{};
  std::copy_n(v.begin(), Dim, p.begin());
  return p;
}

// The Euclidean distance from p to the closed box (0 inside).
template <int Dim>
double Distance(const MazeBox<Dim>& box, const std::array<double, Dim>& p) {
  std::array<double, Dim> d{};
  for (int axis = 0; axis < Dim; ++axis)
    d[axis] = std::max({box.low[axis] - p[axis], 0.0, p[axis] - box.high[axis]});
  // maze2d has always measured with hypot: kept, so that its instances stay the same bit for bit.
  if constexpr (Dim == 2) {
    return std::hypot(d[0], d[1]);
  } else {
    double sum = 0.0;
    for (double v : d) sum += v * v;
    return std::sqrt(sum);
  }
}

template <int Dim>
bool StraightLineBlocked(const CellGrid<Dim>& grid, const std::array<double, Dim>& start,
                         const std::array<double, Dim>& end) {
  std::array<double, Dim> from{}, to{};
  for (int axis = 0; axis < Dim; ++axis) {
    from[axis] = grid.ToGrid(axis, start[axis]);
    to[axis] = grid.ToGrid(axis, end[axis]);
  }
  return !TraverseSegment<Dim>(from, to,
                               [&](const Cell<Dim>& cell) { return grid.Contains(cell); });
}

// Blocks the cells whose interior meets the box's.
template <int Dim>
void Block(CellGrid<Dim>& grid, const MazeBox<Dim>& box) {
  Cell<Dim> first = grid.CellOf(box.low), last = grid.CellOf(box.high);
  for (int axis = 0; axis < Dim; ++axis) {
    first[axis] = std::max(0, first[axis]);
    last[axis] = std::min(last[axis], grid.size()[axis]);
    if (first[axis] >= last[axis]) return;
  }
  for (Cell<Dim> cell = first;;) {
    grid.Set(cell, false);
    int axis = 0;
    for (; axis < Dim; ++axis) {  // the next cell of [first, last), axis 0 fastest
      if (++cell[axis] < last[axis]) break;
      cell[axis] = first[axis];
    }
    if (axis == Dim) return;
  }
}

template <int Dim, typename Options>
Maze<Dim> Generate(const Options& options) {
  using Kind = MazeKind<Dim>;
  const double hw = options.half_width, res = options.resolution;
  for (const auto& [point, field] : {std::pair{&options.start, "start"}, {&options.end, "end"}}) {
    for (double v : *point) {
      if (!(v > -hw && v < hw)) {
        throw InputError(fmt::format("{}.{} = ({}) {}: outside the domain [{}, {}]^{}", Kind::kName,
                                     field, fmt::join(*point, ", "), Kind::kUnit, -hw, hw, Dim));
      }
    }
  }
  const auto start = ToPoint<Dim>(options.start), end = ToPoint<Dim>(options.end);
  Rng rng(static_cast<std::uint64_t>(options.seed));
  const auto snap = [res](double v) { return std::round(v / res) * res; };
  std::array<double, Dim> lower{}, upper{}, resolution{};
  lower.fill(-hw);
  upper.fill(hw);
  resolution.fill(res);
  for (int attempt = 1; attempt <= Kind::kMaxAttempts; ++attempt) {
    Maze<Dim> maze;
    maze.attempts = attempt;
    maze.free = CellGrid<Dim>::Covering(lower, upper, resolution);
    maze.free.Fill([](const Cell<Dim>&) { return true; }, 1);
    // Draw until `obstacles` boxes are placed (a bounded number of tries, since the clearance
    // may refuse some).
    for (int tries = 0; static_cast<int>(maze.obstacles.size()) < options.obstacles &&
                        tries < 100 * std::max(options.obstacles, 1);
         ++tries) {
      // The draws' order (every side, then every centre coordinate) fixes the instances.
      std::array<double, Dim> side{};
      for (int axis = 0; axis < Dim; ++axis)
        side[axis] = std::max(res, snap(rng.Uniform(options.min_size, options.max_size)));
      MazeBox<Dim> box;
      for (int axis = 0; axis < Dim; ++axis) {
        const double centre = rng.Uniform(-hw, hw);
        box.low[axis] = snap(centre - side[axis] / 2);
        box.high[axis] = std::min(hw, box.low[axis] + side[axis]);
        box.low[axis] = std::max(-hw, box.low[axis]);
      }
      if (Distance<Dim>(box, start) <= options.clearance ||
          Distance<Dim>(box, end) <= options.clearance)
        continue;
      maze.obstacles.push_back(box);
      Block<Dim>(maze.free, box);
    }
    if (!StraightLineBlocked<Dim>(maze.free, start, end)) continue;  // the cheap test first
    if (!Connected<Dim>(maze.free, maze.free.CellOf(start), maze.free.CellOf(end))) continue;
    return maze;
  }
  throw InputError(
      fmt::format("{}.seed = {}: no instance with a free path and a blocked straight line in {} "
                  "draws; change the seed or the obstacles",
                  Kind::kName, options.seed, Kind::kMaxAttempts));
}

// One option list for both kinds, in the same order: the words and ranges that differ are
// the kind's (MazeKind), the rest is worded alike with its unit and obstacle.
template <int Dim, typename Options>
void BindMaze(OptionList& list, Options& o) {
  using Kind = MazeKind<Dim>;
  const std::string unit = Kind::kUnit;
  list.Add("n", &o.n, fmt::format("free vertices of the polyline (p = {}n parameters)", Dim),
           Rule::Between(1, 100));
  list.Add("seed", &o.seed, Kind::kSeedText, Rule::AtLeast(0));
  list.Add("obstacles", &o.obstacles, Kind::kObstaclesText, Rule::Between(0, 1000));
  list.Add("min_size", &o.min_size, fmt::format("{}, least side of a {}", unit, Kind::kObstacle),
           Rule::Above(0));
  list.Add("max_size", &o.max_size, fmt::format("{}, largest side of a {}", unit, Kind::kObstacle),
           Rule::Above(0));
  list.Add("clearance", &o.clearance, unit + ", kept free around the start and the end",
           Rule::AtLeast(0));
  list.Add("half_width", &o.half_width, Kind::kHalfWidthText,
           Rule::Between(1, Kind::kMaxHalfWidth));
  list.Add("resolution", &o.resolution, Kind::kResolutionText,
           Rule::Between(Kind::kMinResolution, Kind::kMaxResolution));
  list.Add("start", &o.start, fmt::format("{}, {}the first vertex", unit, Kind::kVertexOf),
           Rule::Size(Dim));
  list.Add("end", &o.end, fmt::format("{}, {}the last vertex", unit, Kind::kVertexOf),
           Rule::Size(Dim));
  list.Add("epsilon", &o.epsilon, "weight of the Euclidean length, eq. (3)", Rule::AtLeast(0));
  list.Add("p1", &o.p1, "penalty per unit length of a segment outside, eq. (6)", Rule::AtLeast(0));
  list.Add("p2", &o.p2, "penalty per segment outside, eq. (6)", Rule::AtLeast(0));
  list.AddCheck([&o]() -> std::optional<std::string> {
    if (o.min_size <= o.max_size) return std::nullopt;
    return fmt::format("min_size = {} must not exceed max_size = {}", o.min_size, o.max_size);
  });
  list.AddCheck([&o]() -> std::optional<std::string> {
    if (2.0 * o.half_width / o.resolution <= Kind::kMaxCellsASide) return std::nullopt;
    return fmt::format("half_width = {} at resolution = {}: more than {} cells a side",
                       o.half_width, o.resolution, Kind::kMaxCellsASide);
  });
}

}  // namespace

void MazeOptions::Bind(OptionList& list) { BindMaze<2>(list, *this); }
void Maze3dOptions::Bind(OptionList& list) { BindMaze<3>(list, *this); }

Maze<2> GenerateMaze(const MazeOptions& options) { return Generate<2>(options); }
Maze<3> GenerateMaze(const Maze3dOptions& options) { return Generate<3>(options); }

template <int Dim>
std::unique_ptr<MazeProblem<Dim>> MazeProblem<Dim>::Create(const Options& options) {
  using Kind = MazeKind<Dim>;
  Maze<Dim> maze = GenerateMaze(options);
  const auto explain = [&](const std::array<double, Dim>& q) {
    for (std::size_t k = 0; k < maze.obstacles.size(); ++k) {
      const MazeBox<Dim>& box = maze.obstacles[k];
      if (Distance<Dim>(box, q) != 0.0) continue;
      std::vector<std::string> sides;
      for (int axis = 0; axis < Dim; ++axis)
        sides.push_back(fmt::format("[{}, {}]", box.low[axis], box.high[axis]));
      return fmt::format("inside obstacle {} {} {}", k, fmt::join(sides, " x "), Kind::kUnit);
    }
    return std::string("not in a free cell");
  };
  for (const auto& [point, field] : {std::pair{&options.start, "start"}, {&options.end, "end"}})
    RequireInside<Dim>(maze.free, ToPoint<Dim>(*point), Kind::kName, field, Kind::kUnit, explain);
  auto problem = std::unique_ptr<MazeProblem>(new MazeProblem(std::move(maze), options));
  if (const auto reference =
          FindCommittedReference(Kind::kName, OptionsToJson(Kind::kName, options)))
    problem->set_best_known_value(reference->ub);
  return problem;
}

template <int Dim>
MazeProblem<Dim>::MazeProblem(Maze<Dim> maze, const Options& options)
    : GridTrajectoryProblem<Dim>(MazeKind<Dim>::kName, std::move(maze.free),
                                 ToPoint<Dim>(options.start), ToPoint<Dim>(options.end), options.n,
                                 {options.epsilon, options.p1, options.p2},
                                 Bounds{std::vector<double>(Dim * options.n, -options.half_width),
                                        std::vector<double>(Dim * options.n, options.half_width)},
                                 MazeKind<Dim>::kUnit),
      obstacles_(std::move(maze.obstacles)),
      seed_(options.seed),
      attempts_(maze.attempts) {}

template <int Dim>
std::vector<NamedGrid> MazeProblem<Dim>::Grids() const {
  return {MazeKind<Dim>::FreeGrid(this->workspace())};
}

template <int Dim>
std::vector<ProblemParameter> MazeProblem<Dim>::Describe() const {
  auto parameters = GridTrajectoryProblem<Dim>::Describe();
  const double blocked = 1.0 - static_cast<double>(this->workspace().Count()) /
                                   static_cast<double>(this->workspace().cell_count());
  parameters.push_back(
      {"seed", std::to_string(seed_), "-",
       fmt::format("instance (drawn {} time(s) to meet the guarantees)", attempts_)});
  parameters.push_back({"obstacles", std::to_string(obstacles_.size()), "-",
                        fmt::format("{}, {:.1f} % of the {} blocked", MazeKind<Dim>::kObstacles,
                                    100.0 * blocked, MazeKind<Dim>::kMeasure)});
  return parameters;
}

template class MazeProblem<2>;
template class MazeProblem<3>;

void RegisterMaze(ProblemRegistry& registry) {
  registry.Add(MakeEntry<Problem, MazeOptions>(
      "maze2d",
      "2D domain [-100, 100]^2 mm with tens of random rectangles (seeded): from (-95, -95) to "
      "(85, 85) mm, n = 7 (paper, Section 4.3)",
      &MazeProblem<2>::Create));
  registry.Add(MakeEntry<Problem, Maze3dOptions>(
      "maze3d",
      "3D joint-space domain [-50, 50]^3 deg with tens of random boxes (seeded): from (-45, -45, "
      "-45) to (40, 40, 40) deg, n = 3 (the maze of Section 4.3 in 3D)",
      &MazeProblem<3>::Create));
}

}  // namespace trajbench
