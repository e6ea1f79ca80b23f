// Mixing-length turbulence models (turbulence_model) for the 1-D fluid.
//
// li_sawamoto: the paper's (Li & Sawamoto 1995; Chassagne et al. 2020, eq. 4),
//     l_m(z) = kappa * integral_{z_b}^{z} (phi_max - phi(z')) / phi_max dz',
//   from the bottom z_b of the fluid domain (phi clipped to phi_max, so the
//   length grows only where the bed is not packed); kappa = 0.41, phi_max = 0.61.
// prandtl: clear water over a wall, l_m = kappa (z - z_b + z_0), with the
//   Nikuradse roughness length z_0 = k_s / 30 for a rough wall (0: smooth).
//   kappa = 0 gives laminar flow.
// The integral is the trapezoidal rule on the grid faces.
#pragma once

#include "bedload/core/registry.hpp"
#include "bedload/interfaces/turbulence_model.hpp"

namespace bedload::plugins {

class LiSawamoto : public TurbulenceModel {
 public:
  static constexpr const char* type_name = "li_sawamoto";
  static ParamDecl validParams();
  explicit LiSawamoto(const ParamSet& params);
  void mixingLength(const Grid1D& grid, std::span<const double> solid_fraction,
                    std::span<double> mixing_length) const override;

 private:
  double kappa_, phi_max_;
};

class Prandtl : public TurbulenceModel {
 public:
  static constexpr const char* type_name = "prandtl";
  static ParamDecl validParams();
  explicit Prandtl(const ParamSet& params);
  void mixingLength(const Grid1D& grid, std::span<const double> solid_fraction,
                    std::span<double> mixing_length) const override;

 private:
  double kappa_, roughness_length_;
};

void registerMixingLengthModels(Registrar& registrar);

}  // namespace bedload::plugins
