// A vertical 1-D grid, the one axis of the fluid and of every profile: faces
// z_0 < z_1 < ... < z_N, cells between them with centres at the midpoints.
// Uniform, stretched geometrically so that each cell is `ratio` times the one
// below (fine near the bed), or slices of a given thickness from a bottom.
#pragma once

#include <utility>
#include <vector>

#include "bedload/core/export.hpp"

namespace bedload {

class BEDLOAD_API Grid1D {
 public:
  Grid1D() = default;
  static Grid1D uniform(double bottom, double top, std::size_t cells);
  // Cell k has height h_0 ratio^k; ratio 1 is uniform.
  static Grid1D stretched(double bottom, double top, std::size_t cells, double ratio);
  // `count` slices [bottom + k h, bottom + (k + 1) h), centres bottom + (k + 1/2) h.
  static Grid1D slices(double bottom, double thickness, std::size_t count);

  std::size_t cells() const { return centres_.size(); }
  const std::vector<double>& faces() const { return faces_; }
  const std::vector<double>& centres() const { return centres_; }
  double height(std::size_t cell) const { return faces_[cell + 1] - faces_[cell]; }
  double bottom() const { return faces_.front(); }
  double top() const { return faces_.back(); }
  // The cells [first, end) that overlap the interval (lo, hi).
  std::pair<std::size_t, std::size_t> cellsOverlapping(double lo, double hi) const;
  // The cell holding z (faces[k] <= z < faces[k + 1]), or cells() outside the grid.
  std::size_t cellOf(double z) const;
  // Linear interpolation of cell-centred values at z (constant beyond the outer centres).
  double interpolate(const std::vector<double>& centred, double z) const;

 private:
  explicit Grid1D(std::vector<double> faces);
  Grid1D(std::vector<double> faces, std::vector<double> centres);
  std::vector<double> faces_, centres_;
};

}  // namespace bedload
