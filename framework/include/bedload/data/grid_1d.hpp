// A vertical 1-D grid for the fluid: faces z_0 < z_1 < ... < z_N, cells between
// them with centres at the midpoints. Uniform, or stretched geometrically so
// that each cell is `ratio` times the one below (fine near the bed).
#pragma once

#include <vector>

#include "bedload/core/export.hpp"

namespace bedload {

class BEDLOAD_API Grid1D {
 public:
  Grid1D() = default;
  static Grid1D uniform(double bottom, double top, std::size_t cells);
  // Cell k has height h_0 ratio^k; ratio 1 is uniform.
  static Grid1D stretched(double bottom, double top, std::size_t cells, double ratio);

  std::size_t cells() const { return centres_.size(); }
  const std::vector<double>& faces() const { return faces_; }
  const std::vector<double>& centres() const { return centres_; }
  double height(std::size_t cell) const { return faces_[cell + 1] - faces_[cell]; }
  double bottom() const { return faces_.front(); }
  double top() const { return faces_.back(); }
  // Linear interpolation of cell-centred values at z (constant beyond the outer centres).
  double interpolate(const std::vector<double>& centred, double z) const;

 private:
  explicit Grid1D(std::vector<double> faces);
  std::vector<double> faces_, centres_;
};

}  // namespace bedload
