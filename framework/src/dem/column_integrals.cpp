#include "bedload/dem/column_integrals.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bedload {

namespace {

// int_a^b zeta^j dzeta
double segmentMoment(double a, double b, int j) {
  switch (j) {
    case 0: return b - a;
    case 1: return 0.5 * (b * b - a * a);
    default: return (b * b * b - a * a * a) / 3.0;
  }
}


// The part of a sphere (centre zeta0, radius r) between relative heights a < b,
// by the exact cap formula of slice_volumes.hpp in the sphere's own coordinate.
double capPart(double zeta0, double r, double a, double b) {
  const double lo = a - zeta0, hi = b - zeta0;
  return hi <= lo ? 0.0 : std::numbers::pi * (r * r * (hi - lo) - (hi * hi * hi - lo * lo * lo) / 3.0);
}

}  // namespace

ColumnIntegrals::ColumnIntegrals(const Grid1D& grid)
    : middle_(0.5 * (grid.bottom() + grid.top())) {
  for (const double face : grid.faces()) faces_.push_back(face - middle_);
  const std::size_t cells = grid.cells();
  const double height = grid.height(0);
  uniform_ = true;
  for (std::size_t k = 0; k < cells; ++k) uniform_ = uniform_ && std::abs(grid.height(k) - height) <= 1e-12 * height;
  inverse_height_ = 1.0 / height;
  for (int j = 0; j < 3; ++j) {
    cell_moments_[static_cast<std::size_t>(j)].resize(cells);
    for (std::size_t k = 0; k < cells; ++k)
      cell_moments_[static_cast<std::size_t>(j)][k] = segmentMoment(faces_[k], faces_[k + 1], j);
  }
}

std::size_t ColumnIntegrals::cellOf(double zeta) const {
  const std::size_t last = faces_.size() - 2;
  if (uniform_) {
    const double k = std::floor((zeta - faces_.front()) * inverse_height_);
    return static_cast<std::size_t>(std::clamp(k, 0.0, static_cast<double>(last)));
  }
  const auto above = std::upper_bound(faces_.begin(), faces_.end(), zeta);
  const auto k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(above - faces_.begin() - 1, 0));
  return std::min(k, last);
}

ColumnIntegrals::Placement ColumnIntegrals::place(double z0, double r) const {
  Placement sphere;
  const double zeta0 = z0 - middle_;
  const double lo = std::max(zeta0 - r, faces_.front()), hi = std::min(zeta0 + r, faces_.back());
  if (hi <= lo) return sphere;
  constexpr double pi = std::numbers::pi;
  sphere.c = {pi * (r * r - zeta0 * zeta0), 2.0 * pi * zeta0, -pi};
  sphere.first = cellOf(lo);
  sphere.last = cellOf(hi);
  sphere.volume = capPart(zeta0, r, lo, hi);
  sphere.first_part = capPart(zeta0, r, lo, std::min(hi, faces_[sphere.first + 1]));
  sphere.last_part = sphere.last == sphere.first ? 0.0 : capPart(zeta0, r, faces_[sphere.last], hi);
  return sphere;
}

ColumnIntegrals::Moments ColumnIntegrals::moments(const std::vector<double>& profile) const {
  Moments out;
  moments(profile, out);
  return out;
}

void ColumnIntegrals::moments(const std::vector<double>& profile, Moments& out) const {
  out.value = profile;
  for (std::size_t j = 0; j < 3; ++j) {
    auto& prefix = out.prefix[j];
    prefix.assign(profile.size() + 1, 0.0);
    for (std::size_t k = 0; k < profile.size(); ++k) prefix[k + 1] = prefix[k] + profile[k] * cell_moments_[j][k];
  }
}

double ColumnIntegrals::integrate(const Moments& moments, const Placement& sphere) const {
  if (sphere.volume <= 0.0) return 0.0;
  double sum = moments.value[sphere.first] * sphere.first_part + moments.value[sphere.last] * sphere.last_part;
  if (sphere.last > sphere.first + 1)  // the cells wholly inside, from the prefix moments
    for (std::size_t j = 0; j < 3; ++j)
      sum += sphere.c[j] * (moments.prefix[j][sphere.last] - moments.prefix[j][sphere.first + 1]);
  return sum;
}

ColumnIntegrals::Deposit::Deposit(const ColumnIntegrals& column)
    : column_(column), direct_(column.faces_.size() - 1, 0.0) {
  for (auto& steps : coefficient_steps_) steps.assign(column.faces_.size(), 0.0);
  covering_steps_.assign(column.faces_.size(), 0);
}

void ColumnIntegrals::Deposit::add(const Placement& sphere, double weight) {
  if (sphere.volume <= 0.0) return;
  direct_[sphere.first] += weight * sphere.first_part;
  direct_[sphere.last] += weight * sphere.last_part;
  if (sphere.last <= sphere.first + 1) return;
  for (std::size_t j = 0; j < 3; ++j) {
    coefficient_steps_[j][sphere.first + 1] += weight * sphere.c[j];
    coefficient_steps_[j][sphere.last] -= weight * sphere.c[j];
  }
  ++covering_steps_[sphere.first + 1];
  --covering_steps_[sphere.last];
}

void ColumnIntegrals::Deposit::finish(std::vector<double>& out) {
  std::array<double, 3> coefficient = {0.0, 0.0, 0.0};
  int covering = 0;
  for (std::size_t k = 0; k < direct_.size(); ++k) {
    covering += covering_steps_[k];
    double inner = 0.0;
    for (std::size_t j = 0; j < 3; ++j) {
      coefficient[j] = covering == 0 ? 0.0 : coefficient[j] + coefficient_steps_[j][k];
      inner += coefficient[j] * column_.cell_moments_[j][k];
    }
    out[k] += direct_[k] + inner;
  }
  for (auto& steps : coefficient_steps_) std::fill(steps.begin(), steps.end(), 0.0);
  std::fill(covering_steps_.begin(), covering_steps_.end(), 0);
  std::fill(direct_.begin(), direct_.end(), 0.0);
}

}  // namespace bedload
