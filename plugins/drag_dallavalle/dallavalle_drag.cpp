#include "dallavalle_drag.hpp"

#include <cmath>
#include <numbers>

namespace bedload::plugins {

ParamDecl DallavalleDrag::validParams() {
  ParamDecl decl("Dallavalle drag C_D = (a + b/Re_p)(1 - phi)^-n with Richardson-Zaki hindrance");
  decl.addDouble("a", "high-Reynolds drag coefficient (0.4 in the paper, 0.44 in YADE)").unit("1")
      .defaultValue(0.4).greaterThan(0.0);
  decl.addDouble("b", "low-Reynolds coefficient: C_D -> b/Re_p").unit("1").defaultValue(24.4).atLeast(0.0);
  decl.addDouble("hindrance_exponent", "Richardson-Zaki exponent n").unit("1").defaultValue(3.1).atLeast(0.0);
  return decl;
}

DallavalleDrag::DallavalleDrag(const ParamSet& params)
    : a_(params.getDouble("a")), b_(params.getDouble("b")), n_(params.getDouble("hindrance_exponent")) {}

void DallavalleDrag::dragFactors(std::span<const double> relative_speed, std::span<const double> diameter,
                                 std::span<const double> solid_fraction, const FluidProperties& fluid,
                                 std::span<double> beta) const {
  const double rho_nu = fluid.density * fluid.kinematic_viscosity;
  constexpr double kPiOverEight = std::numbers::pi / 8.0;
#pragma omp parallel for simd schedule(static)  // each particle on its own; pow vectorised (CMakeLists.txt)
  for (std::size_t i = 0; i < beta.size(); ++i) {
    const double d = diameter[i];
    const double hindrance = std::pow(1.0 - solid_fraction[i], -n_);
    beta[i] = kPiOverEight * d * (fluid.density * a_ * relative_speed[i] * d + b_ * rho_nu) * hindrance;
  }
}

void registerDragDallavalle(Registrar& registrar) { registerType<DallavalleDrag>(registrar); }

}  // namespace bedload::plugins
