// linear_spring_dashpot (contact_law): the contact law of Chassagne et al. (PRF 2020).
//
// Normal:      f_n = max(0, k_n delta + c_n d(delta)/dt),  F_n = -f_n n  (never pulls)
//              c_n = 2 zeta sqrt(k_n m_eff), m_eff = m_i m_j / (m_i + m_j),
//              zeta chosen so that the clipped collision has restitution e_n
//              exactly (Schwager & Poschel 2007; see restitution.hpp).
// Tangential:  s += v_t dt (v_t from the step's displacement), s kept in the
//              contact plane (projected onto it and rescaled each step as the
//              normal turns), F_t = -k_s s, capped |F_t| <= mu_g f_n by
//              shortening s (Coulomb sliding); no tangential dashpot. s is 0
//              while the pair is apart.
// Stiffness:   `stiffness_rule: rigid_grain` (default) sets
//                  k_n = R P_max d_ij,   d_ij = 2 d_i d_j / (d_i + d_j)
//              (the series combination of sphere stiffnesses 2 R P_max d), so that
//              k_n / (P_max d) = R for equal spheres (Roux & Combe 2002; R = 1e4
//              by default; YADE's scripts run at an effective 5e3); a flat wall
//              counts as d_j -> infinity, k_n = 2 R P_max d_i.
//              `stiffness_rule: constant` uses `normal_stiffness` for every pair.
//              k_s = (tangential_ratio) k_n, 0.5 by default.
// Binary contact time: t_c = (w0 t_c)(zeta) / w0, w0 = sqrt(k_n / m_eff).
// k_n, c_n, k_s and 1 / min(d_i, d_j) depend only on the two classes: `prepare`
// tabulates them per pair of classes (and per class against a wall), so the
// kernel does no division or square root for them.
//
// Validity: quasi-rigid grains (delta << d); e_n in (0, 1].
#pragma once

#include "bedload/core/registry.hpp"
#include "bedload/interfaces/contact_law.hpp"

namespace bedload::plugins {

class LinearSpringDashpot : public ContactLaw {
 public:
  static constexpr const char* type_name = "linear_spring_dashpot";
  static ParamDecl validParams();
  explicit LinearSpringDashpot(const ParamSet& params);

  void prepare(const Particles& scene) override;
  double binaryContactTime(double radius_i, double mass_i, double radius_j, double mass_j) const override;
  void addPairForces(const ContactKinematics& state, ContactPairs& pairs, std::size_t begin, std::size_t end,
                     ContactAccumulator& out) const override;
  void addWallForces(const ContactKinematics& state, WallContacts& contacts, std::size_t begin, std::size_t end,
                     ContactAccumulator& out) const override;

  double dampingRatio() const { return damping_ratio_; }
  // What the kernel needs of a pair of classes (or of a class and a wall).
  struct PairConstants {
    double stiffness = 0.0, damping = 0.0, shear_stiffness = 0.0, inverse_min_diameter = 0.0;
  };
  // k_n for spheres of radii r_i, r_j (r_j infinite: a wall).
  double normalStiffness(double radius_i, double radius_j) const;

 private:
  double damping_ratio_, friction_, tangential_ratio_;
  bool rigid_grain_rule_;
  double stiffness_ratio_, given_max_pressure_;
  double stiffness_scale_ = 0.0;  // R P_max (rule) or k_n (constant)
  PairConstants constantsOf(const ParticleClass& a, const ParticleClass* b) const;  // b null: a wall
  void requirePrepared(const Particles& scene) const;
  std::size_t class_count_ = 0;
  std::vector<PairConstants> pair_constants_;  // [class_i * class_count_ + class_j]
  std::vector<PairConstants> wall_constants_;  // [class]
};

void registerContactSpringDashpot(Registrar& registrar);

}  // namespace bedload::plugins
