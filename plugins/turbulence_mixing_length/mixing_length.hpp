// Mixing-length turbulence models (turbulence_model) for the 1-D fluid.
//
// li_sawamoto: the paper's (Li & Sawamoto 1995; Chassagne et al. 2020, eq. 4),
//     l_m(z) = kappa * integral_{z_b}^{z} (phi_max - phi(z')) / phi_max dz',
//   kappa = 0.41, phi_max = 0.61. `origin` says where the integral starts:
//   fluid_bottom: z_b is the bottom of the fluid domain and phi is clipped to
//     phi_max, so the length grows in every loose pocket of the bed;
//   top_of_packing: z_b is the top face of the highest cell whose phi reaches
//     phi_max, and l_m = 0 below it: all the bed under that cell counts as
//     packed. This is YADE's HydroForceEngine (ilm = 2), the code of the
//     paper's runs; one cell of a layered bed at phi_max is enough.
// prandtl: clear water over a wall, l_m = kappa (z - z_b + z_0), with the
//   Nikuradse roughness length z_0 = k_s / 30 for a rough wall (0: smooth).
//   kappa = 0 gives laminar flow.
// phi is the cells' solid fraction, constant in each cell: the integral is exact.
#pragma once

#include "bedload/core/registry.hpp"
#include "bedload/interfaces/turbulence_model.hpp"

namespace bedload::plugins {

class LiSawamoto : public TurbulenceModel {
 public:
  static constexpr const char* type_name = "li_sawamoto";
  static ParamDecl validParams();
  explicit LiSawamoto(const ParamSet& params);
  void mixingLength(const Grid1D& grid, std::span<const double> cell_solid_fraction,
                    std::span<double> mixing_length) const override;

 private:
  std::size_t firstOpenCell(std::span<const double> cell_solid_fraction) const;

  double kappa_, phi_max_;
  bool from_top_of_packing_;
};

class Prandtl : public TurbulenceModel {
 public:
  static constexpr const char* type_name = "prandtl";
  static ParamDecl validParams();
  explicit Prandtl(const ParamSet& params);
  void mixingLength(const Grid1D& grid, std::span<const double> cell_solid_fraction,
                    std::span<double> mixing_length) const override;

 private:
  double kappa_, roughness_length_;
};

void registerMixingLengthModels(Registrar& registrar);

}  // namespace bedload::plugins
