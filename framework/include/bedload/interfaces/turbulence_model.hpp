// Turbulence model interface (kind `turbulence_model`): a mixing length on the
// faces of the fluid grid, from which the 1-D fluid stage takes the eddy viscosity
//     nu_t = l_m^2 |du/dz|.
// One call for the whole grid (no virtual call per face) per fluid step, not
// per iteration of its solve: the solid fraction is fixed within a step.
#pragma once

#include <span>

#include "bedload/core/component.hpp"
#include "bedload/core/export.hpp"
#include "bedload/data/grid_1d.hpp"

namespace bedload {

class BEDLOAD_API TurbulenceModel : public Closure {
 public:
  static constexpr Kind kind = Kind::TurbulenceModel;

  // l_m at each face of `grid`, given the solid fraction of its cells (0 in clear water).
  virtual void mixingLength(const Grid1D& grid, std::span<const double> cell_solid_fraction,
                            std::span<double> mixing_length) const = 0;
};

}  // namespace bedload
