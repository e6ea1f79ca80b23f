#include "mixing_length.hpp"

#include <algorithm>

namespace bedload::plugins {

ParamDecl LiSawamoto::validParams() {
  ParamDecl decl("Mixing length kappa * integral of (phi_max - phi) / phi_max from the bottom (Li & Sawamoto 1995)");
  decl.addDouble("kappa", "von Karman constant").unit("1").defaultValue(0.41).atLeast(0.0);
  decl.addDouble("phi_max", "solid fraction of the packed bed").unit("1").defaultValue(0.61).greaterThan(0.0)
      .lessThan(0.75);
  decl.addChoice("origin", {"fluid_bottom", "top_of_packing"},
                 "where the integral starts: the bottom of the fluid (phi clipped to phi_max), or the top of the "
                 "highest cell where phi reaches phi_max, with l_m = 0 below (YADE's HydroForceEngine)")
      .defaultValue(std::string("fluid_bottom"));
  return decl;
}

LiSawamoto::LiSawamoto(const ParamSet& params)
    : kappa_(params.getDouble("kappa")), phi_max_(params.getDouble("phi_max")),
      from_top_of_packing_(params.getString("origin") == "top_of_packing") {}

std::size_t LiSawamoto::firstOpenCell(std::span<const double> phi) const {
  if (!from_top_of_packing_) return 0;
  for (std::size_t k = phi.size(); k-- > 0;)
    if (phi[k] >= phi_max_) return k + 1;
  return 0;
}

void LiSawamoto::mixingLength(const Grid1D& grid, std::span<const double> phi, std::span<double> length) const {
  const std::size_t first_open = firstOpenCell(phi);
  std::fill(length.begin(), length.begin() + static_cast<std::ptrdiff_t>(first_open) + 1, 0.0);
  double integral = 0.0;
  for (std::size_t k = first_open; k < phi.size(); ++k) {
    integral += (phi_max_ - std::min(phi[k], phi_max_)) / phi_max_ * grid.height(k);
    length[k + 1] = kappa_ * integral;
  }
}

ParamDecl Prandtl::validParams() {
  ParamDecl decl("Prandtl's wall mixing length kappa (z - z_bottom + z_0)");
  decl.addDouble("kappa", "von Karman constant (0: laminar)").unit("1").defaultValue(0.41).atLeast(0.0);
  decl.addDouble("roughness_diameter", "Nikuradse roughness k_s of the wall (0: smooth); z_0 = k_s / 30").unit("m")
      .defaultValue(0.0).atLeast(0.0);
  return decl;
}

Prandtl::Prandtl(const ParamSet& params)
    : kappa_(params.getDouble("kappa")), roughness_length_(params.getDouble("roughness_diameter") / 30.0) {}

void Prandtl::mixingLength(const Grid1D& grid, std::span<const double>, std::span<double> length) const {
  const auto& z = grid.faces();
  for (std::size_t f = 0; f < z.size(); ++f) length[f] = kappa_ * (z[f] - grid.bottom() + roughness_length_);
}

void registerMixingLengthModels(Registrar& registrar) {
  registerType<LiSawamoto>(registrar);
  registerType<Prandtl>(registrar);
}

}  // namespace bedload::plugins
