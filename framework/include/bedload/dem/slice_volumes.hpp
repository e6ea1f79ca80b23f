// Exact volume of a sphere inside the cells of a vertical grid (spherical caps
// and zones), the weight of every slice average: for a sphere of radius r at
// height z0, the part between heights a < b is
//     V(a, b) = pi [ r^2 u - u^3 / 3 ]_{u = max(a, z0 - r) - z0}^{min(b, z0 + r) - z0},
// so the parts over all cells sum to 4/3 pi r^3 (to rounding) when the
// cells cover the sphere.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "bedload/data/grid_1d.hpp"

namespace bedload {

inline double sphereVolumeBetween(double z0, double r, double a, double b) {
  const double lo = std::max(a, z0 - r) - z0, hi = std::min(b, z0 + r) - z0;
  if (hi <= lo) return 0.0;
  return std::numbers::pi * (r * r * (hi - lo) - (hi * hi * hi - lo * lo * lo) / 3.0);
}

// Calls visit(k, volume) for every cell k of `grid` that the sphere reaches.
template <class Visit>
void forEachCellOfSphere(const Grid1D& grid, double z0, double r, Visit&& visit) {
  const auto& faces = grid.faces();
  const auto [first, end] = grid.cellsOverlapping(z0 - r, z0 + r);
  for (std::size_t k = first; k < end; ++k) {
    const double volume = sphereVolumeBetween(z0, r, faces[k], faces[k + 1]);
    if (volume > 0.0) visit(k, volume);
  }
}

// Calls visit(k, fraction) for every cell k that the vertical segment [z_a, z_b]
// crosses, with the fraction of its height inside; a horizontal segment counts
// wholly in its cell.
template <class Visit>
void forEachCellOfSegment(const Grid1D& grid, double z_a, double z_b, Visit&& visit) {
  const double lo = std::min(z_a, z_b), hi = std::max(z_a, z_b);
  if (hi - lo <= 0.0) {
    if (const std::size_t k = grid.cellOf(lo); k < grid.cells()) visit(k, 1.0);
    return;
  }
  const auto& faces = grid.faces();
  const auto [first, end] = grid.cellsOverlapping(lo, hi);
  for (std::size_t k = first; k < end; ++k) {
    const double inside = std::min(hi, faces[k + 1]) - std::max(lo, faces[k]);
    if (inside > 0.0) visit(k, inside / (hi - lo));
  }
}

}  // namespace bedload
