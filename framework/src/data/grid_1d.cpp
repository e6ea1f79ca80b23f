#include "bedload/data/grid_1d.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bedload {

Grid1D::Grid1D(std::vector<double> faces) : faces_(std::move(faces)) {
  for (std::size_t k = 0; k + 1 < faces_.size(); ++k) centres_.push_back(0.5 * (faces_[k] + faces_[k + 1]));
}

Grid1D::Grid1D(std::vector<double> faces, std::vector<double> centres)
    : faces_(std::move(faces)), centres_(std::move(centres)) {}

Grid1D Grid1D::slices(double bottom, double thickness, std::size_t count) {
  if (!(thickness > 0.0) || count == 0)
    throw std::invalid_argument("slices need a positive thickness and at least one slice");
  std::vector<double> faces(count + 1), centres(count);
  for (std::size_t k = 0; k <= count; ++k) faces[k] = bottom + static_cast<double>(k) * thickness;
  for (std::size_t k = 0; k < count; ++k) centres[k] = bottom + (static_cast<double>(k) + 0.5) * thickness;
  return Grid1D(std::move(faces), std::move(centres));
}

Grid1D Grid1D::uniform(double bottom, double top, std::size_t cells) { return stretched(bottom, top, cells, 1.0); }

Grid1D Grid1D::stretched(double bottom, double top, std::size_t cells, double ratio) {
  if (!(top > bottom) || cells == 0 || !(ratio > 0.0))
    throw std::invalid_argument("a 1-D grid needs top > bottom, at least one cell and a positive stretching ratio");
  const auto n = static_cast<double>(cells);
  const double first = ratio == 1.0 ? (top - bottom) / n : (top - bottom) * (ratio - 1.0) / (std::pow(ratio, n) - 1.0);
  std::vector<double> faces{bottom};
  double height = first;
  for (std::size_t k = 0; k < cells; ++k, height *= ratio) faces.push_back(faces.back() + height);
  faces.back() = top;
  return Grid1D(std::move(faces));
}

std::pair<std::size_t, std::size_t> Grid1D::cellsOverlapping(double lo, double hi) const {
  const auto above_lo = std::upper_bound(faces_.begin(), faces_.end(), lo);
  const std::size_t first = above_lo == faces_.begin() ? 0 : static_cast<std::size_t>(above_lo - faces_.begin()) - 1;
  const auto from_hi = std::lower_bound(faces_.begin(), faces_.end(), hi);
  const std::size_t end = std::min(static_cast<std::size_t>(from_hi - faces_.begin()), cells());
  return {first, std::max(first, end)};
}

std::size_t Grid1D::cellOf(double z) const {
  if (!(z >= faces_.front() && z < faces_.back())) return cells();
  return static_cast<std::size_t>(std::upper_bound(faces_.begin(), faces_.end(), z) - faces_.begin()) - 1;
}

double Grid1D::interpolate(const std::vector<double>& centred, double z) const {
  if (z <= centres_.front()) return centred.front();
  if (z >= centres_.back()) return centred.back();
  const auto upper = static_cast<std::size_t>(std::upper_bound(centres_.begin(), centres_.end(), z) - centres_.begin());
  const double t = (z - centres_[upper - 1]) / (centres_[upper] - centres_[upper - 1]);
  return centred[upper - 1] + t * (centred[upper] - centred[upper - 1]);
}

}  // namespace bedload
