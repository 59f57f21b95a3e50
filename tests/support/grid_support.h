#pragma once

// Cell grids shared by the test files (header-only; tests include it as
// "tests/support/grid_support.h").

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "trajbench/core/rng.h"
#include "trajbench/problems/cell_grid.h"

namespace trajbench::test_support {

using CellBox3 = std::array<int, 6>;  // blocked cells [x0, x1) x [y0, y1) x [z0, z1)

// A size^3 grid of cells of `resolution` from the origin, every cell free except those of the
// `blocked` boxes and, when random_blocked > 0, each cell with that probability (draws of
// Rng(seed), one per cell, axis 0 fastest).
inline CellGrid<3> BoxedGrid(int size, const std::vector<CellBox3>& blocked,
                             double resolution = 1.0, double random_blocked = 0.0,
                             std::uint64_t seed = 1) {
  CellGrid<3> grid({size, size, size}, {0.0, 0.0, 0.0}, {resolution, resolution, resolution});
  Rng rng(seed);
  std::vector<char> noise(static_cast<std::size_t>(size * size * size));
  for (char& c : noise) c = rng.Uniform() < random_blocked;
  grid.Fill(
      [&](const Cell<3>& c) {
        if (noise[static_cast<std::size_t>((c[2] * size + c[1]) * size + c[0])]) return false;
        for (const CellBox3& b : blocked)
          if (c[0] >= b[0] && c[0] < b[1] && c[1] >= b[2] && c[1] < b[3] && c[2] >= b[4] &&
              c[2] < b[5])
            return false;
        return true;
      },
      1);
  return grid;
}

}  // namespace trajbench::test_support
