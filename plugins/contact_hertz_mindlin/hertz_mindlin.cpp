#include "hertz_mindlin.hpp"

#include <limits>

#include "tsuji_damping.hpp"

namespace bedload::plugins {

ParamDecl HertzMindlin::validParams() {
  ParamDecl decl("Hertz normal force with Tsuji's damping (restitution exact at every impact speed), Mindlin's "
                 "tangential stiffness and Coulomb friction, for spheres of one elastic material");
  decl.addDouble("young_modulus", "Young's modulus E of the grains (and of fixed spheres and walls)").unit("Pa")
      .defaultValue(1.0e9).greaterThan(0.0);
  decl.addDouble("poisson_ratio", "Poisson's ratio nu").unit("1").defaultValue(0.3).atLeast(0.0).lessThan(0.5);
  decl.addDouble("restitution", "normal restitution coefficient e_n of a binary collision").unit("1")
      .defaultValue(0.5).greaterThan(0.0).atMost(1.0);
  decl.addDouble("friction", "Coulomb friction coefficient mu_g").unit("1").defaultValue(0.4).atLeast(0.0);
  return decl;
}

HertzMindlin::HertzMindlin(const ParamSet& params) : friction_(params.getDouble("friction")) {
  const double young = params.getDouble("young_modulus"), nu = params.getDouble("poisson_ratio");
  effective_modulus_ = young / (2.0 * (1.0 - nu * nu));
  effective_shear_modulus_ = young / (2.0 * (1.0 + nu)) / (2.0 * (2.0 - nu));
  alpha_ = tsujiDampingForRestitution(params.getDouble("restitution"));
  duration_factor_ = tsujiCollision(alpha_).duration;
}

double HertzMindlin::normalStiffness(double radius_i, double radius_j) const {
  const double radius = std::isinf(radius_j) ? radius_i : radius_i * radius_j / (radius_i + radius_j);
  return 4.0 / 3.0 * effective_modulus_ * std::sqrt(radius);
}

HertzMindlin::Constants HertzMindlin::constantsOf(const ClassPair& pair) const {
  Constants k;
  k.normal_stiffness = normalStiffness(pair.radius_i, pair.radius_j);
  k.damping = pair.inverse_mass > 0.0 ? alpha_ * std::sqrt(k.normal_stiffness / pair.inverse_mass) : 0.0;
  k.shear_stiffness = 6.0 * effective_shear_modulus_ / effective_modulus_ * k.normal_stiffness;  // 8 G* sqrt(R*)
  return k;
}

double HertzMindlin::binaryContactTime(double radius_i, double mass_i, double radius_j, double mass_j,
                                       double impact_velocity) const {
  const double inverse_mass = inverseMassSum(mass_i, mass_j);
  if (inverse_mass == 0.0) return std::numeric_limits<double>::infinity();
  const double mass_over_stiffness = 1.0 / (inverse_mass * normalStiffness(radius_i, radius_j));
  return duration_factor_ * std::pow(mass_over_stiffness, 0.4) * std::pow(impact_velocity, -0.2);
}

void registerContactHertzMindlin(Registrar& registrar) { registerType<HertzMindlin>(registrar); }

}  // namespace bedload::plugins
