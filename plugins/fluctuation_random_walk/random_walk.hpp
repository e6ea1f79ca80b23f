// velocity_fluctuation closures: `none`, and `yade_random_walk`, the discrete
// random walk of YADE's HydroForceEngine (its turbulentFluctuation, by the
// authors of the coupled model, Maurin et al. 2015), an eddy-interaction model in the manner of
// Gosman & Ioannides (1983).
//
// yade_random_walk: a grain above the bed (z > `bed_elevation`) and below the
// free surface, in a cell whose Reynolds shear stress R_xz is positive, gets
//     u* = sqrt(R_xz / rho_f),
//     u'_z = r1 u*,  u'_y = r2 u*,  u'_x = (r3 - r1) u*,   r1, r2, r3 ~ N(0, 1),
// so that <u'_x u'_z> = -u*^2 = -R_xz / rho_f (the model's Reynolds stress),
// <u'_z^2> = <u'_y^2> = u*^2 and <u'_x^2> = 2 u*^2; the eddy lives
//     T = min(0.33 kappa max(z - z_bed, 11.6 nu / u*) / u*, T_max),
// kappa = 0.41, T_max = `max_lifetime` (10 s, YADE's cap): the turnover time of
// an eddy of the mixing-length size kappa (z - z_bed), no smaller than the
// viscous sublayer 11.6 nu / u*. Elsewhere the grain sees no fluctuation and is
// looked at again at the next step (YADE keeps a zero for a lifetime).
//
// Validity: a model of the fluctuations' one-point statistics with no
// spatial correlation between grains; the 1-D fluid does not feel them.
#pragma once

#include "bedload/core/registry.hpp"
#include "bedload/interfaces/velocity_fluctuation.hpp"

namespace bedload::plugins {

class NoFluctuation : public VelocityFluctuation {
 public:
  static constexpr const char* type_name = "none";
  static ParamDecl validParams();
  explicit NoFluctuation(const ParamSet&) {}

  bool fluctuates() const override { return false; }
  bool inFlow(const Site&) const override { return false; }
  Eddy draw(const Site&, const FluidProperties&, const std::array<double, 3>&) const override { return {}; }
};

class YadeRandomWalk : public VelocityFluctuation {
 public:
  static constexpr const char* type_name = "yade_random_walk";
  static constexpr double kKarman = 0.41, kTurnover = 0.33, kSublayer = 11.6;
  static ParamDecl validParams();
  explicit YadeRandomWalk(const ParamSet& params);

  bool inFlow(const Site& site) const override;
  Eddy draw(const Site& site, const FluidProperties& fluid, const std::array<double, 3>& normals) const override;

 private:
  double bed_elevation_, max_lifetime_;
};

void registerFluctuationRandomWalk(Registrar& registrar);

}  // namespace bedload::plugins
