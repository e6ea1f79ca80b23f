// linear_spring_dashpot (contact_law): the contact law of Chassagne et al. (PRF 2020).
//
// Normal:      f_n = max(0, k_n delta + c_n d(delta)/dt),  F_n = -f_n n  (never pulls)
//              c_n = 2 zeta sqrt(k_n m_eff), m_eff = m_i m_j / (m_i + m_j),
//              zeta chosen so that the clipped collision has restitution e_n
//              (Schwager & Poschel 2007; see restitution.hpp): by default at
//              the run's step, on average over the impact phases, for each
//              pair of classes at its own w0 dt (`damping_calibration:
//              time_step`); `continuous` takes the continuous-time zeta, whose
//              collisions at 0.2 t_c restitute 0.45 on average for e_n = 0.5.
// Tangential:  s += v_t dt (v_t from the step's displacement), s kept in the
//              contact plane (projected onto it and rescaled each step as the
//              normal turns), F_t = -k_s s, capped |F_t| <= mu_g f_n by
//              shortening s (Coulomb sliding); no tangential dashpot. s is 0
//              while the pair is apart.
// Stiffness:   `stiffness_rule: rigid_grain` (default) sets
//                  k_n = R P_max d_ij,   d_ij = 2 d_i d_j / (d_i + d_j),
//              P_max the static pressure under the bed: `max_pressure`, or by
//              default the buoyant weight of the scene's mobile grains per unit
//              area, sum_c N_c (rho_c - rho_f) (pi d_c^3 / 6) |g| cos(a) / (L_x L_y),
//              N_c the count each class is declared with (the paper's
//              (rho_p - rho_f) phi_max |g| cos(a) H for a bed built by the layer rule)
//              (the series combination of sphere stiffnesses 2 R P_max d), so that
//              k_n / (P_max d) = R for equal spheres (Roux & Combe 2002; R = 1e4
//              by default; YADE's scripts run at an effective 5e3); a flat wall
//              counts as d_j -> infinity, k_n = 2 R P_max d_i.
//              `stiffness_rule: constant` uses `normal_stiffness` for every pair.
//              k_s = (tangential_ratio) k_n, 0.5 by default.
// Binary contact time: t_c = (w0 t_c)(zeta) / w0, w0 = sqrt(k_n / m_eff).
// k_n, c_n and k_s depend only on the two classes: the contact-law kernel
// (pairwise_contact_law.hpp) tabulates them per pair of classes (and per class
// against a wall), so the force does no division or square root for them.
//
// Validity: quasi-rigid grains (delta << d); e_n in (0, 1].
#pragma once

#include <algorithm>
#include <cmath>

#include "bedload/core/registry.hpp"
#include "bedload/interfaces/pairwise_contact_law.hpp"

namespace bedload::plugins {

// What the force needs of a pair of classes (or of a class and a wall).
struct SpringDashpotConstants {
  double stiffness = 0.0, damping = 0.0, shear_stiffness = 0.0;  // k_n, c_n, k_s
};

class LinearSpringDashpot : public PairwiseContactLaw<LinearSpringDashpot, SpringDashpotConstants> {
 public:
  static constexpr const char* type_name = "linear_spring_dashpot";
  static ParamDecl validParams();
  explicit LinearSpringDashpot(const ParamSet& params);

  // The duration does not depend on the impact velocity.
  double binaryContactTime(double radius_i, double mass_i, double radius_j, double mass_j,
                           double impact_velocity) const override;
  // P_max of the rigid-grain rule once prepared (Pa); 0 for the constant rule.
  double maxPressure() const { return max_pressure_; }
  std::vector<std::pair<std::string, double>> resolvedConstants() const override;
  // k_n for spheres of radii r_i, r_j (r_j infinite: a wall).
  double normalStiffness(double radius_i, double radius_j) const;

  // The kernel's side of the law (see pairwise_contact_law.hpp).
  static constexpr int history_size = 3;  // the tangential spring s (m)
  using Constants = SpringDashpotConstants;
  void prepareScene(const Particles& scene);
  Constants constantsOf(const ClassPair& pair) const;
  Vec3 contactForce(const ContactPoint& contact, const Constants& k, double dt, ContactHistory<history_size>& spring,
                    double& elastic_energy) const;

 private:
  double restitution_, damping_ratio_, friction_, tangential_ratio_;  // damping_ratio_: continuous time
  bool rigid_grain_rule_, damping_at_step_;
  double stiffness_ratio_, given_max_pressure_;
  double normal_gravity_, fluid_density_;  // |g| cos(a), rho_f: to weigh the grains
  double max_pressure_ = 0.0;
  double stiffness_scale_ = 0.0;  // R P_max (rule) or k_n (constant)

  double bedWeightPressure(const Particles& scene) const;
};

// The force of the linear law, inlined into the kernel's loops (no branch: it
// vectorises, see pairwise_contact_law.hpp).
[[gnu::always_inline]] inline Vec3 LinearSpringDashpot::contactForce(const ContactPoint& c, const Constants& k,
                                                                     double dt, ContactHistory<history_size>& spring,
                                                                     double& elastic_energy) const {
  const Vec3& n = c.normal;
  const double normal_force = std::max(0.0, k.stiffness * c.overlap + k.damping * dot(c.velocity, n));
  const Vec3 s = cappedAtCoulomb(advancedSpring(spring.vector(), c, dt), k.shear_stiffness, friction_ * normal_force);
  spring.setVector(s);
  elastic_energy = 0.5 * (k.stiffness * c.overlap * c.overlap + k.shear_stiffness * squaredNorm(s));
  return -normal_force * n - k.shear_stiffness * s;
}

void registerContactSpringDashpot(Registrar& registrar);

}  // namespace bedload::plugins
