#include "linear_spring_dashpot.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "restitution.hpp"

namespace bedload::plugins {

ParamDecl LinearSpringDashpot::validParams() {
  ParamDecl decl("Linear spring-dashpot normal force (never pulling, restitution exact with the clipping) and a "
                 "tangential spring with Coulomb friction (Chassagne et al. 2020)");
  decl.addDouble("restitution", "normal restitution coefficient e_n of a binary collision").unit("1")
      .defaultValue(0.5).greaterThan(0.0).atMost(1.0);
  decl.addDouble("friction", "Coulomb friction coefficient mu_g").unit("1").defaultValue(0.4).atLeast(0.0);
  decl.addChoice("stiffness_rule", {"rigid_grain", "constant"},
                 "rigid_grain: k_n = stiffness_ratio * P_max * d_ij; constant: k_n = normal_stiffness")
      .defaultValue(std::string("rigid_grain"));
  decl.addDouble("stiffness_ratio", "k_n / (P_max d) of the rigid-grain rule").unit("1").defaultValue(1.0e4)
      .greaterThan(0.0);
  decl.addDouble("max_pressure", "P_max of the rigid-grain rule; 0 takes the scene's (bed) value").unit("Pa")
      .defaultValue(0.0).atLeast(0.0);
  decl.addDouble("normal_stiffness", "k_n of the constant rule").unit("N/m").defaultValue(1.0e4).greaterThan(0.0);
  decl.addDouble("tangential_ratio", "k_s / k_n").unit("1").defaultValue(0.5).atLeast(0.0);
  return decl;
}

LinearSpringDashpot::LinearSpringDashpot(const ParamSet& params)
    : damping_ratio_(dampingRatioForRestitution(params.getDouble("restitution"))),
      friction_(params.getDouble("friction")),
      tangential_ratio_(params.getDouble("tangential_ratio")),
      rigid_grain_rule_(params.getString("stiffness_rule") == "rigid_grain"),
      stiffness_ratio_(params.getDouble("stiffness_ratio")),
      given_max_pressure_(params.getDouble("max_pressure")) {
  if (!rigid_grain_rule_) stiffness_scale_ = params.getDouble("normal_stiffness");
}

void LinearSpringDashpot::prepareScene(const Particles& scene) {
  if (rigid_grain_rule_) {
    const double pressure = given_max_pressure_ > 0.0 ? given_max_pressure_ : scene.max_pressure;
    if (!(pressure > 0.0))
      throw std::invalid_argument("contact law '" + name() +
                                  "': the rigid-grain stiffness rule needs P_max, and this scene states none; set "
                                  "`max_pressure` or use `stiffness_rule: constant` with `normal_stiffness`");
    stiffness_scale_ = stiffness_ratio_ * pressure;
  }
}

LinearSpringDashpot::Constants LinearSpringDashpot::constantsOf(const ClassPair& pair) const {
  Constants k;
  k.stiffness = normalStiffness(pair.radius_i, pair.radius_j);
  k.damping = pair.inverse_mass > 0.0 ? 2.0 * damping_ratio_ * std::sqrt(k.stiffness / pair.inverse_mass) : 0.0;
  k.shear_stiffness = tangential_ratio_ * k.stiffness;
  return k;
}

double LinearSpringDashpot::normalStiffness(double radius_i, double radius_j) const {
  if (!rigid_grain_rule_) return stiffness_scale_;
  if (std::isinf(radius_j)) return stiffness_scale_ * 4.0 * radius_i;
  return stiffness_scale_ * 4.0 * radius_i * radius_j / (radius_i + radius_j);
}

double LinearSpringDashpot::binaryContactTime(double radius_i, double mass_i, double radius_j, double mass_j,
                                              double /*impact_velocity*/) const {
  const double inverse_mass = inverseMassSum(mass_i, mass_j);
  if (inverse_mass == 0.0) return std::numeric_limits<double>::infinity();
  const double w0 = std::sqrt(normalStiffness(radius_i, radius_j) * inverse_mass);
  return clippedCollision(damping_ratio_).duration_times_w0 / w0;
}

void registerContactSpringDashpot(Registrar& registrar) { registerType<LinearSpringDashpot>(registrar); }

}  // namespace bedload::plugins
