// Exact volume of a sphere inside horizontal slices (spherical caps and
// zones), the weight of every slice average: for a sphere of radius r at
// height z0, the part between heights a < b is
//     V(a, b) = pi [ r^2 u - u^3 / 3 ]_{u = max(a, z0 - r) - z0}^{min(b, z0 + r) - z0},
// so the parts over all slices sum to 4/3 pi r^3 (to rounding) when the
// slices cover the sphere.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "bedload/data/grid_1d.hpp"
#include "bedload/data/profiles.hpp"

namespace bedload {

inline double sphereVolumeBetween(double z0, double r, double a, double b) {
  const double lo = std::max(a, z0 - r) - z0, hi = std::min(b, z0 + r) - z0;
  if (hi <= lo) return 0.0;
  return std::numbers::pi * (r * r * (hi - lo) - (hi * hi * hi - lo * lo * lo) / 3.0);
}

// Calls visit(k, volume) for every slice k of `grid` that the sphere reaches.
template <class Visit>
void forEachSliceOfSphere(const SliceGrid& grid, double z0, double r, Visit&& visit) {
  const double first = std::floor((z0 - r - grid.bottom) / grid.thickness);
  const double last = std::floor((z0 + r - grid.bottom) / grid.thickness);
  const auto count = static_cast<double>(grid.count);
  for (double k = std::max(first, 0.0); k <= std::min(last, count - 1.0); k += 1.0) {
    const double a = grid.bottom + k * grid.thickness;
    const double volume = sphereVolumeBetween(z0, r, a, a + grid.thickness);
    if (volume > 0.0) visit(static_cast<std::size_t>(k), volume);
  }
}

// Calls visit(k, volume) for every cell k of a (possibly stretched) fluid grid
// that the sphere reaches.
template <class Visit>
void forEachCellOfSphere(const Grid1D& grid, double z0, double r, Visit&& visit) {
  const auto& faces = grid.faces();
  const auto first = std::upper_bound(faces.begin(), faces.end(), z0 - r);
  std::size_t k = first == faces.begin() ? 0 : static_cast<std::size_t>(first - faces.begin()) - 1;
  for (; k < grid.cells() && faces[k] < z0 + r; ++k) {
    const double volume = sphereVolumeBetween(z0, r, faces[k], faces[k + 1]);
    if (volume > 0.0) visit(k, volume);
  }
}

// Calls visit(k, fraction) for every slice k that the vertical segment [z_a, z_b]
// crosses, with the fraction of its height inside; a horizontal segment counts
// wholly in its slice.
template <class Visit>
void forEachSliceOfSegment(const SliceGrid& grid, double z_a, double z_b, Visit&& visit) {
  const double lo = std::min(z_a, z_b), hi = std::max(z_a, z_b);
  const double first = std::floor((lo - grid.bottom) / grid.thickness);
  const double last = std::floor((hi - grid.bottom) / grid.thickness);
  const auto count = static_cast<double>(grid.count);
  if (hi - lo <= 0.0) {
    if (first >= 0.0 && first < count) visit(static_cast<std::size_t>(first), 1.0);
    return;
  }
  for (double k = std::max(first, 0.0); k <= std::min(last, count - 1.0); k += 1.0) {
    const double a = grid.bottom + k * grid.thickness;
    const double inside = std::min(hi, a + grid.thickness) - std::max(lo, a);
    if (inside > 0.0) visit(static_cast<std::size_t>(k), inside / (hi - lo));
  }
}

}  // namespace bedload
