#include "mobility_model.hpp"

#include <cmath>
#include <fmt/format.h>

#include "bedload/beds/bed_scene.hpp"
#include "quadrature.hpp"

namespace bedload::plugins {

void declareModelParams(ParamDecl& decl) {
  decl.addDouble("mu_1", "mu(I) static friction").unit("1").defaultValue(0.35).greaterThan(0.0);
  decl.addDouble("mu_2", "mu(I) friction at large I").unit("1").defaultValue(0.97).greaterThan(0.0);
  decl.addDouble("inertial_0", "mu(I) constant I_0").unit("1").defaultValue(0.69).greaterThan(0.0);
  decl.addDouble("phi_max", "solid fraction of the idealised bed").unit("1").defaultValue(0.61).greaterThan(0.0)
      .lessThan(0.75);
  decl.addDouble("tolerance", "relative tolerance of the quadrature").unit("1").defaultValue(1.0e-10).greaterThan(0.0)
      .lessThan(1.0e-2);
}

MobilityRheology rheologyOf(const ParamSet& params) {
  return {params.getDouble("mu_1"), params.getDouble("mu_2"), params.getDouble("inertial_0"), params.getDouble("phi_max")};
}

MobilityModel::MobilityModel(const MobilityScene& scene, const MobilityRheology& rheology)
    : scene_(scene), rheology_(rheology) {
  const double angle = std::atan(scene.slope), g = scene.gravity, phi = rheology.phi_max;
  weight_ = (scene.density - scene.fluid_density) * phi * g * std::cos(angle);
  drive_ = (scene.density * phi + (1.0 - phi) * scene.fluid_density) * g * std::sin(angle);
  water_depth_ = BedScene::waterDepth(scene.theta, scene.density / scene.fluid_density, scene.d_large, scene.slope);
  surface_stress_ = scene.fluid_density * g * std::sin(angle) * water_depth_;
}

double MobilityModel::pressure(double z) const { return -weight_ * z; }
double MobilityModel::shearStress(double z) const { return surface_stress_ - drive_ * z; }
double MobilityModel::friction(double z) const { return shearStress(z) / pressure(z); }
double MobilityModel::depthOfFriction(double mu) const { return -surface_stress_ / (mu * weight_ - drive_); }

double MobilityModel::velocityGradient(double z) const {
  const double mu = friction(z);
  if (!(mu > rheology_.mu_1) || !(mu < rheology_.mu_2)) return 0.0;
  return std::sqrt(pressure(z) / scene_.density) * rheology_.inertial_0 / scene_.d_large * (mu - rheology_.mu_1) /
         (rheology_.mu_2 - mu);
}

double MobilityModel::velocity(double z, double tolerance) const {
  const double z_1 = depthOfFriction(rheology_.mu_1);
  if (z <= z_1) return 0.0;
  return integrateAdaptive([this](double s) { return velocityGradient(s); }, z_1, z, tolerance).value;
}

MobilityPrediction MobilityModel::predict(double tolerance) const {
  MobilityPrediction p;
  p.water_depth = water_depth_;
  p.z_1 = depthOfFriction(rheology_.mu_1);
  p.z_2 = depthOfFriction(rheology_.mu_2);
  p.z_i = -scene_.n_large_layers * scene_.d_large;
  p.mu_at_interface = p.z_i < 0.0 ? friction(p.z_i) : INFINITY;
  if (!(rheology_.mu_1 * weight_ > drive_)) {
    p.reason = fmt::format("mu^p never falls to mu_1 = {:.3g} (its deep limit is {:.3g}): no creeping depth", rheology_.mu_1,
                           drive_ / weight_);
    return p;
  }
  if (!(p.mu_at_interface < rheology_.mu_2)) {
    p.reason = fmt::format("mu^p(z_i) = {:.4g} >= mu_2 = {:.3g}: the interface z_i = {:.4g} m lies above z_2 = {:.4g} m, "
                           "where mu(I) has no inverse",
                           p.mu_at_interface, rheology_.mu_2, p.z_i, p.z_2);
    return p;
  }
  p.applicable = true;
  if (p.z_i <= p.z_1) {
    p.reason = "the interface lies at or below z_1: no additional transport";
    return p;
  }
  const double excess = scene_.d_large / scene_.d_small - 1.0;
  const auto gradient = [this](double z) { return velocityGradient(z); };
  const auto velocity_at_interface = integrateAdaptive(gradient, p.z_1, p.z_i, tolerance);
  const double z_i = p.z_i;
  const auto area = integrateAdaptive([&](double z) { return (z_i - z) * gradient(z); }, p.z_1, p.z_i, tolerance);
  p.evaluations = velocity_at_interface.evaluations + area.evaluations;
  p.delta_v = excess * velocity_at_interface.value;
  p.delta_v_over_sqrt_g_dl = p.delta_v / std::sqrt(scene_.gravity * scene_.d_large);
  p.delta_q1 = excess * rheology_.phi_max * area.value;
  p.delta_q2 = p.delta_v * rheology_.phi_max * scene_.n_large_layers * scene_.d_large;
  p.delta_q = p.delta_q1 + p.delta_q2;
  p.delta_q_star =
      p.delta_q / std::sqrt((scene_.density / scene_.fluid_density - 1.0) * scene_.gravity * std::pow(scene_.d_large, 3));
  return p;
}

}  // namespace bedload::plugins
