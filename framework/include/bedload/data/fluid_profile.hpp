// The state of the 1-D fluid (port type "fluid_profile"): the streamwise
// velocity at the cell centres of a vertical grid, the solid fraction it
// sees, and the eddy viscosity and Reynolds stress at the faces.
#pragma once

#include <string_view>
#include <vector>

#include "bedload/core/component.hpp"
#include "bedload/core/export.hpp"
#include "bedload/data/grid_1d.hpp"

namespace bedload {

class BEDLOAD_API FluidProfile : public PortData {
 public:
  static constexpr std::string_view type_name = "fluid_profile";
  std::string_view typeName() const override { return type_name; }

  Grid1D grid;
  double density = 1000.0;              // rho_f (kg/m^3)
  double kinematic_viscosity = 1.0e-6;  // nu_f (m^2/s)
  std::vector<double> velocity;         // u at the centres (m/s)
  std::vector<double> solid_fraction;   // phi at the centres
  std::vector<double> eddy_viscosity;   // nu_t at the faces (m^2/s)
  std::vector<double> reynolds_stress;  // rho_f (1 - phi) nu_t du/dz at the faces (Pa)
  std::vector<double> shear_stress;     // rho_f (1 - phi) (nu + nu_t) du/dz at the faces (Pa)

  void saveState(const StateWriter& out) const override;
  void restoreState(const StateReader& in) override;
};

}  // namespace bedload
