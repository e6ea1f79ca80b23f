// hertz_mindlin (contact_law): elastic spheres of one material, Hertz in the
// normal direction and Mindlin's no-slip stiffness in the tangential one.
//
// Effective radius and modulus of a pair (a wall or a fixed sphere is of the grains' material):
//     R* = r_i r_j / (r_i + r_j)  (wall: r_i),  m* = m_i m_j / (m_i + m_j)  (fixed: m_i),
//     E* = E / (2 (1 - nu^2)),  G* = G / (2 (2 - nu)),  G = E / (2 (1 + nu)).
// Normal (Hertz 1882; damping of Tsuji, Tanaka & Ishida 1992):
//     f_n = max(0, k_n delta^(3/2) + alpha(e) sqrt(m* k_n) delta^(1/4) d(delta)/dt),
//     k_n = 4/3 E* sqrt(R*),  F_n = -f_n n  (never pulls);
//     alpha(e) makes the measured restitution of a binary collision e at every
//     impact speed, with the clipping of the force (tsuji_damping.hpp).
// Tangential (Mindlin 1949, as in the no-slip Hertz-Mindlin of common DEM codes):
//     s += v_t dt kept in the contact plane (as the linear law's spring),
//     F_t = -k_t s,  k_t = 8 G* sqrt(R* delta),  |F_t| <= mu f_n (Coulomb sliding);
//     no tangential dashpot.
// Stored energy: 2/5 k_n delta^(5/2) + 1/2 k_t |s|^2.
// Binary contact time at impact speed v: t_c = s_c(alpha) (m* / k_n)^(2/5) v^(-1/5),
// s_c(0) = 3.2180, i.e. 2.8683 (m*^2 / (E*^2 R* v))^(1/5) elastic; a faster impact
// is shorter, so the time step is sized at the scene's fastest (the dem stage's
// `impact_velocity`).
//
// Validity: small elastic strains (delta << R*), no plastic yield, no adhesion.
#pragma once

#include <algorithm>
#include <cmath>

#include "bedload/core/registry.hpp"
#include "bedload/interfaces/pairwise_contact_law.hpp"

namespace bedload::plugins {

// What the force needs of a pair of classes (or of a class and a wall).
struct HertzMindlinConstants {
  double normal_stiffness = 0.0;  // k_n = 4/3 E* sqrt(R*)  (N / m^(3/2))
  double damping = 0.0;           // alpha sqrt(m* k_n)
  double shear_stiffness = 0.0;   // 8 G* sqrt(R*): k_t = this * sqrt(delta)  (N / m^(3/2))
};

class HertzMindlin : public PairwiseContactLaw<HertzMindlin, HertzMindlinConstants> {
 public:
  static constexpr const char* type_name = "hertz_mindlin";
  static ParamDecl validParams();
  explicit HertzMindlin(const ParamSet& params);

  double binaryContactTime(double radius_i, double mass_i, double radius_j, double mass_j,
                           double impact_velocity) const override;

  // The kernel's side of the law (see pairwise_contact_law.hpp).
  static constexpr int history_size = 3;  // the tangential spring s (m)
  using Constants = HertzMindlinConstants;
  void prepareScene(const Particles&) {}
  Constants constantsOf(const ClassPair& pair) const;
  Vec3 contactForce(const ContactPoint& contact, const Constants& k, double dt, ContactHistory<history_size>& spring,
                    double& elastic_energy) const;

 private:
  double effective_modulus_, effective_shear_modulus_, friction_, alpha_, duration_factor_;
  double normalStiffness(double radius_i, double radius_j) const;
};

[[gnu::always_inline]] inline Vec3 HertzMindlin::contactForce(const ContactPoint& c, const Constants& k, double dt,
                                                              ContactHistory<history_size>& spring,
                                                              double& elastic_energy) const {
  const Vec3& n = c.normal;
  const double root = std::sqrt(c.overlap), quarter = std::sqrt(root);
  const double normal_force =
      std::max(0.0, k.normal_stiffness * c.overlap * root + k.damping * quarter * dot(c.velocity, n));
  const double shear_stiffness = k.shear_stiffness * root;
  const Vec3 s = cappedAtCoulomb(advancedSpring(spring.vector(), c, dt), shear_stiffness, friction_ * normal_force);
  spring.setVector(s);
  elastic_energy = 0.4 * k.normal_stiffness * c.overlap * c.overlap * root + 0.5 * shear_stiffness * squaredNorm(s);
  return -normal_force * n - shear_stiffness * s;
}

void registerContactHertzMindlin(Registrar& registrar);

}  // namespace bedload::plugins
