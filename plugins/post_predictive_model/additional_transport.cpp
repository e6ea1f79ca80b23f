#include "additional_transport.hpp"

#include <algorithm>
#include <stdexcept>

namespace bedload::plugins {

namespace {

double linearAt(const std::vector<double>& z, const std::vector<double>& values, double at) {
  if (at <= z.front()) return values.front();
  if (at >= z.back()) return values.back();
  const auto upper = static_cast<std::size_t>(std::upper_bound(z.begin(), z.end(), at) - z.begin());
  const double t = (at - z[upper - 1]) / (z[upper] - z[upper - 1]);
  return (1.0 - t) * values[upper - 1] + t * values[upper];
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
  std::vector<double> slip_flux(n), flux(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double mixture_velocity = linearAt(mixture.z, mixture.vx, reference.z[k]);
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
