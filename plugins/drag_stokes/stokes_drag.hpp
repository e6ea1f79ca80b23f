// stokes (drag_closure): creeping-flow drag with an optional hindrance,
// for laminar verification cases:
//
//     C_D = (24 / Re_p) (1 - phi)^(-n),   so   beta = 3 pi rho_f nu_f d (1 - phi)^(-n)
//
// Stokes (1851). Valid for Re_p << 1; n = 0 (default) is the single sphere.
#pragma once

#include "bedload/core/registry.hpp"
#include "bedload/interfaces/drag_closure.hpp"

namespace bedload::plugins {

class StokesDrag : public DragClosure {
 public:
  static constexpr const char* type_name = "stokes";
  static ParamDecl validParams();
  explicit StokesDrag(const ParamSet& params);

  void dragFactors(std::span<const double> relative_speed, std::span<const double> diameter,
                   std::span<const double> solid_fraction, const FluidProperties& fluid,
                   std::span<double> beta) const override;

 private:
  double n_;
};

void registerDragStokes(Registrar& registrar);

}  // namespace bedload::plugins
