#include "stokes_drag.hpp"

#include <cmath>
#include <numbers>

namespace bedload::plugins {

ParamDecl StokesDrag::validParams() {
  ParamDecl decl("Stokes drag C_D = 24/Re_p (1 - phi)^-n, for creeping flow");
  decl.addDouble("hindrance_exponent", "hindrance exponent n (0: a single sphere)").unit("1").defaultValue(0.0)
      .atLeast(0.0);
  return decl;
}

StokesDrag::StokesDrag(const ParamSet& params) : n_(params.getDouble("hindrance_exponent")) {}

void StokesDrag::dragFactors(std::span<const double>, std::span<const double> diameter,
                             std::span<const double> solid_fraction, const FluidProperties& fluid,
                             std::span<double> beta) const {
  const double mu = fluid.density * fluid.kinematic_viscosity;
  for (std::size_t i = 0; i < beta.size(); ++i)
    beta[i] = 3.0 * std::numbers::pi * mu * diameter[i] * std::pow(1.0 - solid_fraction[i], -n_);
}

void registerDragStokes(Registrar& registrar) { registerType<StokesDrag>(registrar); }

}  // namespace bedload::plugins
