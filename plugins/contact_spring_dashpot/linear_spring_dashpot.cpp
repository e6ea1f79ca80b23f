#include "linear_spring_dashpot.hpp"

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
  decl.addChoice("damping_calibration", {"time_step", "continuous"},
                 "time_step: the damping whose collisions at the run's step restitute e_n on average over impact "
                 "phases; continuous: the continuous-time damping (e_n falls with the step: 0.45 at 0.2 t_c for 0.5)")
      .defaultValue(std::string("time_step"));
  decl.addDouble("friction", "Coulomb friction coefficient mu_g").unit("1").defaultValue(0.4).atLeast(0.0);
  decl.addChoice("stiffness_rule", {"rigid_grain", "constant"},
                 "rigid_grain: k_n = stiffness_ratio * P_max * d_ij; constant: k_n = normal_stiffness")
      .defaultValue(std::string("rigid_grain"));
  decl.addDouble("stiffness_ratio", "k_n / (P_max d) of the rigid-grain rule").unit("1").defaultValue(1.0e4)
      .greaterThan(0.0);
  decl.addDouble("max_pressure", "P_max of the rigid-grain rule; 0: the buoyant weight of the scene's mobile grains "
                                 "per unit area of the box").unit("Pa")
      .defaultValue(0.0).atLeast(0.0);
  decl.addDouble("gravity", "|g|, to weigh the grains for P_max").unit("m/s^2").defaultValue(9.81).atLeast(0.0)
      .sceneConstant("gravity");
  decl.addDouble("slope", "tan(a), to weigh the grains for P_max").unit("1").defaultValue(0.0).atLeast(0.0)
      .sceneConstant("slope");
  decl.addDouble("fluid_density", "rho_f, to weigh the grains for P_max (0: dry)").unit("kg/m^3")
      .defaultValue(1000.0).atLeast(0.0).sceneConstant("fluid_density");
  decl.addDouble("normal_stiffness", "k_n of the constant rule").unit("N/m").defaultValue(1.0e4).greaterThan(0.0);
  decl.addDouble("tangential_ratio", "k_s / k_n").unit("1").defaultValue(0.5).atLeast(0.0);
  return decl;
}

LinearSpringDashpot::LinearSpringDashpot(const ParamSet& params)
    : restitution_(params.getDouble("restitution")),
      damping_ratio_(dampingRatioForRestitution(restitution_)),
      friction_(params.getDouble("friction")),
      tangential_ratio_(params.getDouble("tangential_ratio")),
      rigid_grain_rule_(params.getString("stiffness_rule") == "rigid_grain"),
      damping_at_step_(params.getString("damping_calibration") == "time_step"),
      stiffness_ratio_(params.getDouble("stiffness_ratio")),
      given_max_pressure_(params.getDouble("max_pressure")),
      normal_gravity_(params.getDouble("gravity") * std::cos(std::atan(params.getDouble("slope")))),
      fluid_density_(params.getDouble("fluid_density")) {
  if (!rigid_grain_rule_) stiffness_scale_ = params.getDouble("normal_stiffness");
}

double LinearSpringDashpot::bedWeightPressure(const Particles& scene) const {
  if (!(scene.box.area() > 0.0)) return 0.0;
  double buoyant_mass = 0.0;
  for (const auto& particle_class : scene.classes)
    if (!particle_class.fixed)
      buoyant_mass += static_cast<double>(particle_class.planned_count) * (particle_class.density - fluid_density_) *
                      particle_class.volume();
  return buoyant_mass * normal_gravity_ / scene.box.area();
}

void LinearSpringDashpot::prepareScene(const Particles& scene) {
  if (!rigid_grain_rule_) return;
  const double pressure = given_max_pressure_ > 0.0 ? given_max_pressure_ : bedWeightPressure(scene);
  if (!(pressure > 0.0))
    throw std::invalid_argument(
        "contact law '" + name() +
        "': the rigid-grain stiffness rule needs P_max, and this scene's mobile grains weigh nothing on its floor "
        "(no grains planned, gravity 0, or grains no denser than the fluid); set `max_pressure` or use "
        "`stiffness_rule: constant` with `normal_stiffness`");
  max_pressure_ = pressure;
  stiffness_scale_ = stiffness_ratio_ * pressure;
}

std::vector<std::pair<std::string, double>> LinearSpringDashpot::resolvedConstants() const {
  std::vector<std::pair<std::string, double>> constants{{"damping_calibrated_for_step", damping_at_step_ ? 1.0 : 0.0}};
  if (rigid_grain_rule_) constants.emplace_back("max_pressure", max_pressure_);
  return constants;
}

LinearSpringDashpot::Constants LinearSpringDashpot::constantsOf(const ClassPair& pair) const {
  Constants k;
  k.stiffness = normalStiffness(pair.radius_i, pair.radius_j);
  if (pair.inverse_mass > 0.0) {
    const double w0 = std::sqrt(k.stiffness * pair.inverse_mass);
    const double zeta = damping_at_step_ && pair.time_step > 0.0
                            ? dampingRatioForRestitutionAtStep(restitution_, w0 * pair.time_step)
                            : damping_ratio_;
    k.damping = 2.0 * zeta * std::sqrt(k.stiffness / pair.inverse_mass);
  }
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
