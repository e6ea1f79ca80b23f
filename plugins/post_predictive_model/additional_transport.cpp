#include "additional_transport.hpp"

#include "bedload/data/grid_1d.hpp"

#include <algorithm>
#include <stdexcept>

namespace bedload::plugins {

namespace {

// The uniform grid whose cell centres are the slice centres z.
Grid1D gridOfCentres(const std::vector<double>& z) {
  if (z.size() < 2) throw std::invalid_argument("profiles need at least two slices");
  const double h = z[1] - z[0];
  return Grid1D::uniform(z.front() - 0.5 * h, z.back() + 0.5 * h, z.size());
}

}  // namespace

double sliceIntegral(const std::vector<double>& z, const std::vector<double>& values, double lower, double upper) {
  if (z.size() < 2) throw std::invalid_argument("profiles need at least two slices");
  const double h = z[1] - z[0];
  double integral = 0.0;
  for (std::size_t k = 0; k < z.size(); ++k) {
    const double inside = std::min(upper, z[k] + 0.5 * h) - std::max(lower, z[k] - 0.5 * h);
    if (inside > 0.0) integral += values[k] * inside;
  }
  return integral;
}

ProfileTransport additionalTransportFromProfiles(const TransportProfiles& reference, const TransportProfiles& mixture,
                                                 double z_i, double size_ratio) {
  const std::size_t n = reference.z.size();
  const Grid1D mixture_grid = gridOfCentres(mixture.z);
  std::vector<double> slip_flux(n), flux(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double mixture_velocity = mixture_grid.interpolate(mixture.vx, reference.z[k]);
    slip_flux[k] = reference.phi[k] * (mixture_velocity - reference.vx[k]);
    flux[k] = reference.phi[k] * reference.vx[k];
  }
  constexpr double kAll = 1e300;
  const double grains_above = sliceIntegral(reference.z, reference.phi, z_i, kAll);
  ProfileTransport result;
  if (grains_above > 0.0) result.delta_v = sliceIntegral(reference.z, slip_flux, z_i, kAll) / grains_above;
  result.delta_q1 = (size_ratio - 1.0) * sliceIntegral(reference.z, flux, -kAll, z_i);
  result.delta_q2 = result.delta_v * grains_above;
  result.delta_q = result.delta_q1 + result.delta_q2;
  return result;
}

}  // namespace bedload::plugins
