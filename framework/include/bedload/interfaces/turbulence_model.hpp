// Turbulence model interface (kind `turbulence_model`): a mixing length on the
// faces of the fluid grid, from which the 1-D fluid stage takes the eddy viscosity
//     nu_t = l_m^2 |du/dz|.
// One call per solver iteration for the whole grid (no virtual call per face).
#pragma once

#include <span>

#include "bedload/core/component.hpp"
#include "bedload/core/export.hpp"
#include "bedload/data/grid_1d.hpp"

namespace bedload {

class BEDLOAD_API TurbulenceModel : public Closure {
 public:
  static constexpr Kind kind = Kind::TurbulenceModel;

  // l_m at each face of `grid`, given the solid fraction at the faces (0 in clear water).
  virtual void mixingLength(const Grid1D& grid, std::span<const double> solid_fraction,
                            std::span<double> mixing_length) const = 0;
  // nu_t = l_m^2 |du/dz| at the faces, from du/dz at the faces.
  void eddyViscosity(const Grid1D& grid, std::span<const double> solid_fraction, std::span<const double> shear_rate,
                     std::span<double> eddy_viscosity) const;
};

}  // namespace bedload
