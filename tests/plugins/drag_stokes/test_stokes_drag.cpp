// The Stokes drag against its closed form 3 pi mu d (1 - phi)^-n. The tolerance
// (1e-12 relative) fails for any perturbation of a coefficient beyond rounding.
#include <gtest/gtest.h>

#include <cmath>

#include "drag_stokes/stokes_drag.hpp"

namespace bedload {
namespace {

const FluidProperties kWater{1000.0, 1.0e-6};

TEST(StokesDrag, IsThreePiMuD) {
  ParamSet params;
  params.set("hindrance_exponent", 0.0);
  const plugins::StokesDrag drag(params);
  const double expected = 3.0 * M_PI * 1e-3 * 1e-4;
  EXPECT_NEAR(drag.dragFactor(0.5, 1e-4, 0.0, kWater), expected, 1e-12 * expected);
  params.set("hindrance_exponent", 2.0);
  EXPECT_NEAR(plugins::StokesDrag(params).dragFactor(0.5, 1e-4, 0.5, kWater), 4.0 * expected, 1e-12 * expected);
}

}  // namespace
}  // namespace bedload
