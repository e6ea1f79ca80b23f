// The Dallavalle drag with Richardson-Zaki hindrance against its closed form. The tolerance (1e-12 relative)
// fails for any perturbation of a coefficient beyond rounding, e.g. a = 0.44.
#include <gtest/gtest.h>

#include <cmath>

#include "drag_dallavalle/dallavalle_drag.hpp"

namespace bedload {
namespace {

const FluidProperties kWater{1000.0, 1.0e-6};

ParamSet dallavalleParams(double a, double b, double n) {
  ParamSet params;
  params.set("a", a);
  params.set("b", b);
  params.set("hindrance_exponent", n);
  return params;
}

// beta = 0.5 rho_f (pi d^2/4) C_D |w| with C_D = (a + b/Re)(1 - phi)^-n.
double dallavalleClosedForm(double w, double d, double phi, double a, double b, double n) {
  const double reynolds = w * d / kWater.kinematic_viscosity;
  const double drag_coefficient = (a + b / reynolds) * std::pow(1.0 - phi, -n);
  return 0.5 * kWater.density * M_PI * d * d / 4.0 * drag_coefficient * w;
}

TEST(DallavalleDrag, DallavalleMatchesItsClosedForm) {
  const plugins::DallavalleDrag drag(dallavalleParams(0.4, 24.4, 3.1));
  for (const double w : {1e-4, 0.01, 0.3, 2.0})
    for (const double phi : {0.0, 0.1, 0.45}) {
      const double expected = dallavalleClosedForm(w, 3e-3, phi, 0.4, 24.4, 3.1);
      EXPECT_NEAR(drag.dragFactor(w, 3e-3, phi, kWater), expected, 1e-12 * expected) << w << " " << phi;
      EXPECT_GT(std::abs(dallavalleClosedForm(w, 3e-3, phi, 0.44, 24.4, 3.1) - expected), 1e-12 * expected)
          << "the test distinguishes YADE's a = 0.44 from the paper's 0.4";
    }
}

TEST(DallavalleDrag, DallavalleStaysFiniteAtZeroRelativeSpeed) {
  const plugins::DallavalleDrag drag(dallavalleParams(0.4, 24.4, 3.1));
  const double beta = drag.dragFactor(0.0, 3e-3, 0.0, kWater);
  EXPECT_NEAR(beta, M_PI / 8.0 * 3e-3 * 24.4 * 1e-3, 1e-15) << "Stokes-like limit b/Re";
}

// A batch (its hindrance through the vector pow of libmvec) gives the single
// calls (scalar pow) to a few ulp; a batch long enough for the vector loop and
// its remainder, so both paths are compared.
TEST(DallavalleDrag, BatchEqualsSingleCalls) {
  const plugins::DallavalleDrag drag(dallavalleParams(0.4, 24.4, 3.1));
  std::vector<double> speed, diameter, phi;
  for (int k = 0; k < 21; ++k) {
    speed.push_back(0.02 * k);
    diameter.push_back(k % 2 == 0 ? 3e-3 : 6e-3);
    phi.push_back(0.03 * k);
  }
  std::vector<double> beta(speed.size());
  drag.dragFactors(speed, diameter, phi, kWater, beta);
  for (std::size_t i = 0; i < beta.size(); ++i) {
    const double single = drag.dragFactor(speed[i], diameter[i], phi[i], kWater);
    EXPECT_NEAR(beta[i], single, 1e-15 * single) << "particle " << i;
  }
}

}  // namespace
}  // namespace bedload
