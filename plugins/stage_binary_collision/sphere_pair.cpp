#include "sphere_pair.hpp"

#include <cmath>
#include <numbers>

namespace bedload::plugins {

ParamDecl SpherePair::validParams() {
  ParamDecl decl("Binary-collision scene: a sphere meeting an equal sphere, a fixed sphere or a flat wall");
  decl.addDouble("diameter", "sphere diameter d").unit("m").defaultValue(3.0e-3).greaterThan(0.0);
  decl.addDouble("density", "sphere density rho_p").unit("kg/m^3").defaultValue(2500.0).greaterThan(0.0)
      .sceneConstant("grain_density");
  decl.addChoice("partner", {"sphere", "fixed_sphere", "wall"}, "what sphere 0 collides with")
      .defaultValue(std::string("sphere"));
  decl.addDouble("impact_velocity", "speed V of sphere 0 relative to the partner").unit("m/s").defaultValue(0.5)
      .greaterThan(0.0);
  decl.addDouble("impact_angle_deg", "angle between the velocity and the line of centres").unit("deg")
      .defaultValue(0.0).atLeast(0.0).lessThan(90.0);
  decl.addDouble("initial_gap", "surface gap at t = 0 (0: touching, contact starts at t = 0)").unit("m")
      .defaultValue(0.0).atLeast(0.0);
  decl.retire("pressure_scale", "a pair has no bed to weigh: state the rigid-grain rule's P_max as the contact "
                                "law's `max_pressure` (or use `stiffness_rule: constant`)");
  return decl;
}

Ports SpherePair::ports() { return Ports().output<Particles>("particles", "sphere 0 and its partner"); }

SpherePair::SpherePair(const ParamSet& params)
    : partner_(params.getString("partner")),
      diameter_(params.getDouble("diameter")),
      impact_velocity_(params.getDouble("impact_velocity")),
      impact_angle_(params.getDouble("impact_angle_deg") * std::numbers::pi / 180.0),
      gap_(params.getDouble("initial_gap")) {
  particles_ = provide<Particles>("particles");
  particles_->box = {20.0 * diameter_, 20.0 * diameter_};
  const double density = params.getDouble("density");
  particles_->addClass({"sphere", diameter_, density, false, partner_ == "sphere" ? 2u : 1u});
  if (partner_ == "fixed_sphere") particles_->addClass({"fixed", diameter_, density, true, 1});
}

void SpherePair::initialize(RunContext&) {
  // Coordinates chosen so that the touching distance is exact in floating point.
  const double middle = 10.0 * diameter_;
  const Eigen::Vector3d velocity =
      impact_velocity_ * Eigen::Vector3d(std::sin(impact_angle_), 0.0, -std::cos(impact_angle_));
  if (partner_ == "wall") {
    particles_->walls.push_back({Eigen::Vector3d(middle, middle, 0.0), Eigen::Vector3d::UnitZ()});
    particles_->add(0, Eigen::Vector3d(middle, middle, 0.5 * diameter_ + gap_), velocity);
    return;
  }
  particles_->add(0, Eigen::Vector3d(middle, middle, diameter_ + gap_), velocity);
  particles_->add(partner_ == "sphere" ? 0 : 1, Eigen::Vector3d(middle, middle, 0.0));
}

void registerSpherePair(Registrar& registrar) { registerType<SpherePair>(registrar); }

}  // namespace bedload::plugins
