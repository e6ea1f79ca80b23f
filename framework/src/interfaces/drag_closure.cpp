#include "bedload/interfaces/drag_closure.hpp"

namespace bedload {

double DragClosure::dragFactor(double relative_speed, double diameter, double solid_fraction,
                               const FluidProperties& fluid) const {
  double beta = 0.0;
  dragFactors({&relative_speed, 1}, {&diameter, 1}, {&solid_fraction, 1}, fluid, {&beta, 1});
  return beta;
}

}  // namespace bedload
