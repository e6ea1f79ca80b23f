#include "random_walk.hpp"

#include <algorithm>
#include <cmath>

namespace bedload::plugins {

ParamDecl NoFluctuation::validParams() {
  return ParamDecl("No velocity fluctuation: the grains see the mean flow alone");
}

ParamDecl YadeRandomWalk::validParams() {
  ParamDecl decl("Random walk of discrete eddies of YADE's HydroForceEngine: u' ~ u* N(0, 1), living an eddy turnover time");
  decl.addDouble("bed_elevation", "z_bed: grains at or below it see no fluctuation; the mixing length counts from it")
      .unit("m").defaultValue(0.0);
  decl.addDouble("max_lifetime", "upper bound of an eddy's lifetime").unit("s").defaultValue(10.0).greaterThan(0.0);
  return decl;
}

YadeRandomWalk::YadeRandomWalk(const ParamSet& params)
    : bed_elevation_(params.getDouble("bed_elevation")), max_lifetime_(params.getDouble("max_lifetime")) {}

bool YadeRandomWalk::inFlow(const Site& site) const {
  return site.height > bed_elevation_ && site.height < site.free_surface && site.reynolds_stress > 0.0;
}

VelocityFluctuation::Eddy YadeRandomWalk::draw(const Site& site, const FluidProperties& fluid,
                                               const std::array<double, 3>& normals) const {
  const double friction_velocity = std::sqrt(site.reynolds_stress / fluid.density);
  const auto& [r1, r2, r3] = normals;
  Eddy eddy;
  eddy.velocity = friction_velocity * Eigen::Vector3d(r3 - r1, r2, r1);
  const double eddy_size = std::max(site.height - bed_elevation_, kSublayer * fluid.kinematic_viscosity / friction_velocity);
  eddy.lifetime = std::min(kTurnover * kKarman * eddy_size / friction_velocity, max_lifetime_);
  return eddy;
}

void registerFluctuationRandomWalk(Registrar& registrar) {
  registerType<NoFluctuation>(registrar);
  registerType<YadeRandomWalk>(registrar);
}

}  // namespace bedload::plugins
