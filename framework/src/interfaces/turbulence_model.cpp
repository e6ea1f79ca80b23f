#include "bedload/interfaces/turbulence_model.hpp"

#include <cmath>

namespace bedload {

void TurbulenceModel::eddyViscosity(const Grid1D& grid, std::span<const double> solid_fraction,
                                    std::span<const double> shear_rate, std::span<double> eddy_viscosity) const {
  mixingLength(grid, solid_fraction, eddy_viscosity);
  for (std::size_t f = 0; f < eddy_viscosity.size(); ++f)
    eddy_viscosity[f] = eddy_viscosity[f] * eddy_viscosity[f] * std::abs(shear_rate[f]);
}

}  // namespace bedload
