// The paper's predictive model of the additional mobility of a bidisperse bed
// (Chassagne et al. 2020, sec. IV and appendix), with the appendix's signs and
// the integral from z_1 (the plugin README: "Where the paper's text differs").
//
// Idealised bed: phi = phi_max for z <= 0, water depth h_w above z = 0 from
// theta = rho_f h_w sin(a) / ((rho_p - rho_f) d_l). With B = (rho_p - rho_f)
// phi_max g cos(a), A = [rho_p phi_max + (1 - phi_max) rho_f] g sin(a) and
// a = rho_f g sin(a) h_w:
//     P^p(z) = -B z,   tau^p(z) = a - A z,   mu^p(z) = tau^p / P^p,
// mu^p falls with depth from +inf at z = 0 to A / B; z_k solves mu^p(z_k) = mu_k:
//     z_k = -a / (mu_k B - A)      (z_1 the creeping depth, z_2 where mu(I) stops inverting).
// Inverting mu(I) = mu_1 + (mu_2 - mu_1) / (I_0 / I + 1) with I = d_l v' / sqrt(P / rho_p):
//     v_m(z) = integral_{z_1}^{z} sqrt(P^p / rho_p) (I_0 / d_l) (mu^p - mu_1) / (mu_2 - mu^p) dz'
// for z_1 <= z < z_2 (zero below z_1). With r = d_l / d_s and z_i = -N_l d_l:
//     Delta v  = (r - 1) v_m(z_i),
//     Delta Q1 = (r - 1) phi_max integral_{z_1}^{z_i} v_m dz = (r - 1) phi_max integral_{z_1}^{z_i} (z_i - z) v_m'(z) dz,
//     Delta Q2 = Delta v phi_max N_l d_l,   Delta Q = Delta Q1 + Delta Q2,
//     Delta Q* = Delta Q / sqrt((rho_p / rho_f - 1) g d_l^3).
// Applicable while mu^p(z_i) < mu_2 (z_i below z_2); no additional transport when
// z_i <= z_1. Integrals by adaptive Gauss-Kronrod to a relative `tolerance`.
#pragma once

#include <string>

#include "bedload/core/params.hpp"

namespace bedload::plugins {

struct MobilityScene {
  double theta = 0.45, n_large_layers = 2.0;
  double d_small = 3.0e-3, d_large = 6.0e-3;
  double slope = 0.1;  // tan(a)
  double density = 2500.0, fluid_density = 1000.0, gravity = 9.81;
};

struct MobilityRheology {
  double mu_1 = 0.35, mu_2 = 0.97, inertial_0 = 0.69, phi_max = 0.61;
};

struct MobilityPrediction {
  double water_depth = 0.0, z_1 = 0.0, z_2 = 0.0, z_i = 0.0, mu_at_interface = 0.0;
  bool applicable = false;
  std::string reason;  // why the model does not apply, or why it predicts nothing
  double delta_v = 0.0, delta_v_over_sqrt_g_dl = 0.0;
  double delta_q1 = 0.0, delta_q2 = 0.0, delta_q = 0.0, delta_q_star = 0.0;
  int evaluations = 0;  // integrand calls of the quadrature
};

// The parameters mu_1, mu_2, inertial_0, phi_max and tolerance (the paper's defaults), and their values.
void declareModelParams(ParamDecl& decl);
MobilityRheology rheologyOf(const ParamSet& params);

class MobilityModel {
 public:
  MobilityModel(const MobilityScene& scene, const MobilityRheology& rheology);

  double pressure(double z) const;     // P^p (Pa), z <= 0
  double shearStress(double z) const;  // tau^p (Pa)
  double friction(double z) const;     // mu^p
  double depthOfFriction(double mu) const;  // z where mu^p = mu (mu > A / B)
  double velocityGradient(double z) const;  // v_m'(z), zero outside [z_1, z_2)
  double velocity(double z, double tolerance) const;  // v_m(z)
  MobilityPrediction predict(double tolerance) const;

 private:
  MobilityScene scene_;
  MobilityRheology rheology_;
  double water_depth_;                      // h_w
  double weight_, drive_, surface_stress_;  // B, A, a of the header
};

}  // namespace bedload::plugins
