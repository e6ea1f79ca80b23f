// Drag closure interface (kind `drag_closure`).
//
// The drag on a sphere of diameter d moving at v in a fluid at u is
//     f_D = beta (u - v),   beta = 0.5 rho_f (pi d^2 / 4) C_D(Re_p, phi) |u - v|,
//     Re_p = |u - v| d / nu_f,
// with C_D the closure's drag coefficient and phi the local solid fraction
// (hindrance). Closures return beta, which stays finite as |u - v| -> 0 where
// C_D does not. One call per batch of particles (no virtual call per particle).
#pragma once

#include <span>

#include "bedload/core/component.hpp"
#include "bedload/core/export.hpp"

namespace bedload {

struct BEDLOAD_API FluidProperties {
  double density = 1000.0;               // rho_f, kg/m^3
  double kinematic_viscosity = 1.0e-6;   // nu_f, m^2/s
};

class BEDLOAD_API DragClosure : public Closure {
 public:
  static constexpr Kind kind = Kind::DragClosure;

  // beta_i for relative speeds |u - v|_i >= 0, diameters d_i and solid fractions phi_i in [0, 1).
  virtual void dragFactors(std::span<const double> relative_speed, std::span<const double> diameter,
                           std::span<const double> solid_fraction, const FluidProperties& fluid,
                           std::span<double> beta) const = 0;

  // Convenience for one particle (tests, diagnostics); not for inner loops.
  double dragFactor(double relative_speed, double diameter, double solid_fraction, const FluidProperties& fluid) const;
};

}  // namespace bedload
