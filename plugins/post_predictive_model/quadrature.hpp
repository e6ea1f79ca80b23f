// Adaptive Gauss-Kronrod quadrature (7-point Gauss embedded in 15-point
// Kronrod; Piessens et al., QUADPACK 1983): an interval is accepted when
// |K15 - G7| is below its share of the tolerance, else it is halved. Exact for
// polynomials of degree 29 on each accepted interval; smooth integrands
// converge in a few levels, steep ones (near a singular end) refine locally.
#pragma once

#include <functional>

namespace bedload::plugins {

struct QuadratureResult {
  double value = 0.0;
  double error = 0.0;    // sum of |K15 - G7| over the accepted intervals
  int evaluations = 0;   // calls of the integrand
};

// integral_a^b f, to |error| <= max(absolute, relative |value|) (estimated).
QuadratureResult integrateAdaptive(const std::function<double(double)>& f, double a, double b, double relative,
                                   double absolute = 0.0);

}  // namespace bedload::plugins
