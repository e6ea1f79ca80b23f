// dallavalle_richardson_zaki (drag_closure): Dallavalle's drag coefficient
// with a Richardson-Zaki hindrance, the closure of the paper:
//
//     C_D = (a + b / Re_p) (1 - phi)^(-n),   Re_p = |u - v| d / nu_f
//     beta = 0.5 rho_f (pi d^2 / 4) C_D |u - v|
//          = (pi d^2 / 8) rho_f (a |u - v| + b nu_f / d) (1 - phi)^(-n)
//
// Defaults a = 0.4, b = 24.4, n = 3.1 (Chassagne et al., PRF 2020, eq. 2;
// Dallavalle 1948; Richardson & Zaki 1954). YADE's code uses a = 0.44.
// Valid for Re_p up to ~1e4 and phi below random close packing.
#pragma once

#include "bedload/core/registry.hpp"
#include "bedload/interfaces/drag_closure.hpp"

namespace bedload::plugins {

class DallavalleDrag : public DragClosure {
 public:
  static constexpr const char* type_name = "dallavalle_richardson_zaki";
  static ParamDecl validParams();
  explicit DallavalleDrag(const ParamSet& params);

  void dragFactors(std::span<const double> relative_speed, std::span<const double> diameter,
                   std::span<const double> solid_fraction, const FluidProperties& fluid,
                   std::span<double> beta) const override;

 private:
  double a_, b_, n_;
};

void registerDragDallavalle(Registrar& registrar);

}  // namespace bedload::plugins
