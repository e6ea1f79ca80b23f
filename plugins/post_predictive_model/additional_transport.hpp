// The additional transport of a bidisperse bed measured against its
// monodisperse reference, and its prediction from the reference's profiles
// (Chassagne et al. 2020, sec. IV A):
//
//   measured:   Delta Q = Q_b - Q_m;
//               Delta v = integral_{z_i}^{inf} phi_m (v_b - v_m) dz / integral_{z_i}^{inf} phi_m dz
//               (the slip of the bidisperse velocity profile above the interface,
//               weighted by the reference's solid fraction);
//   predicted:  Delta Q1 = (d_l/d_s - 1) integral_{-inf}^{z_i} v_m phi_m dz,
//               Delta Q2 = Delta v integral_{z_i}^{inf} phi_m dz,
//
// with phi_m, v_m the time-averaged monodisperse profiles and v_b the
// bidisperse one (interpolated linearly onto the reference's slices).
// Slice integrals count the slice that straddles z_i by its part on each side.
#pragma once

#include <vector>

namespace bedload::plugins {

// Time-averaged profiles on uniform slices (centres z).
struct TransportProfiles {
  std::vector<double> z, phi, vx;
};

struct ProfileTransport {
  double delta_v = 0.0;
  double delta_q1 = 0.0, delta_q2 = 0.0, delta_q = 0.0;
};

// integral over [lower, upper] of slice values (each slice constant).
double sliceIntegral(const std::vector<double>& z, const std::vector<double>& values, double lower, double upper);

ProfileTransport additionalTransportFromProfiles(const TransportProfiles& reference, const TransportProfiles& mixture,
                                                 double z_i, double size_ratio);

}  // namespace bedload::plugins
